// A small PNG encoder: 8-bit RGB, one IDAT chunk, compressed with libdeflate. Chosen for
// speed (bench/render_bench.cpp, real 1280x720 frames on 2 cores): libdeflate level 1
// takes ~5 ms per frame where zlib level 1 takes ~20 ms and vtkPNGWriter's default ~42 ms,
// and its files are smaller too. Filter "None" on every row: the rendered frames are
// flat background with sparse thin geometry, where the None filter both compresses best
// (180 kB vs 220-250 kB with Sub/Up) and costs nothing.
#include "mot3d/io/atomic_file.hpp"
#include "mot3d/media/encode.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace mot3d::viewer {

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                     static_cast<char>(v)};
  out.append(b, 4);
}

void put_chunk(std::string& out, const char type[4], const unsigned char* data, std::size_t n) {
  put_u32(out, static_cast<std::uint32_t>(n));
  const std::size_t start = out.size();
  out.append(type, 4);
  out.append(reinterpret_cast<const char*>(data), n);
  put_u32(out, libdeflate_crc32(0, out.data() + start, n + 4));
}

}  // namespace

struct PngEncoder::Buffers {
  std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor{nullptr, libdeflate_free_compressor};
  std::vector<unsigned char> raw, packed;
  std::string out;
};

PngEncoder::PngEncoder(int level) : b_(std::make_unique<Buffers>()) {
  b_->compressor.reset(libdeflate_alloc_compressor(std::clamp(level, 0, 12)));
  if (!b_->compressor) throw std::runtime_error("libdeflate: cannot allocate a compressor");
}

PngEncoder::~PngEncoder() = default;

const std::string& PngEncoder::encode(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("encode_png: image size and pixel buffer disagree");
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  // Scanlines each preceded by their filter type byte (0: None).
  std::vector<unsigned char>& raw = b_->raw;
  raw.resize((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    unsigned char* dst = raw.data() + y * (row + 1);
    dst[0] = 0;
    std::memcpy(dst + 1, image.rgb.data() + y * row, row);
  }
  libdeflate_compressor* zc = b_->compressor.get();
  std::vector<unsigned char>& packed = b_->packed;
  packed.resize(libdeflate_zlib_compress_bound(zc, raw.size()));
  const std::size_t packed_size = libdeflate_zlib_compress(zc, raw.data(), raw.size(), packed.data(), packed.size());
  if (packed_size == 0) throw std::runtime_error("libdeflate: compression failed");

  std::string& out = b_->out;
  out.assign("\x89PNG\r\n\x1a\n", 8);
  const std::uint32_t w = image.width, h = image.height;
  const unsigned char ihdr[13] = {static_cast<unsigned char>(w >> 24), static_cast<unsigned char>(w >> 16),
                                  static_cast<unsigned char>(w >> 8),  static_cast<unsigned char>(w),
                                  static_cast<unsigned char>(h >> 24), static_cast<unsigned char>(h >> 16),
                                  static_cast<unsigned char>(h >> 8),  static_cast<unsigned char>(h),
                                  8, 2, 0, 0, 0};  // 8-bit, truecolour, deflate, adaptive filters, no interlace
  put_chunk(out, "IHDR", ihdr, 13);
  put_chunk(out, "IDAT", packed.data(), packed_size);
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

void PngEncoder::write(const std::string& path, const Image& image) {
  io::AtomicFile f(path, /*binary=*/true);
  const std::string& bytes = encode(image);
  f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.commit();
}

std::string encode_png(const Image& image, int level) { return PngEncoder(level).encode(image); }

void write_png(const std::string& path, const Image& image, int level) { PngEncoder(level).write(path, image); }

}  // namespace mot3d::viewer
