// A small PNG encoder on zlib: 8-bit RGB, one IDAT chunk. Written here rather than with
// vtkPNGWriter so that the filter and zlib strategy can be chosen for speed (see
// bench/render_bench.cpp): the "Up" filter turns the flat background and vertical
// structure into zero runs, and Z_RLE deflates those at a fraction of the default cost.
#include "mot3d/io/atomic_file.hpp"
#include "mot3d/viewer/encode.hpp"

#include <zlib.h>

#include <cstring>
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
  const auto crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start), static_cast<uInt>(n + 4));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::string encode_png(const Image& image, int level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("encode_png: image size and pixel buffer disagree");
  level = std::max(0, std::min(9, level));
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  // Filtered scanlines: filter byte then the row (filter 2 "Up": byte minus the byte above).
  std::vector<unsigned char> raw((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    unsigned char* dst = raw.data() + y * (row + 1);
    const unsigned char* cur = image.rgb.data() + y * row;
    if (level == 0 || y == 0) {
      dst[0] = 0;
      std::memcpy(dst + 1, cur, row);
    } else {
      dst[0] = 2;
      const unsigned char* up = cur - row;
      for (std::size_t i = 0; i < row; ++i) dst[1 + i] = static_cast<unsigned char>(cur[i] - up[i]);
    }
  }
  z_stream zs{};
  if (deflateInit2(&zs, level, Z_DEFLATED, 15, 8, level <= 3 ? Z_RLE : Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib deflateInit failed");
  std::vector<unsigned char> packed(deflateBound(&zs, static_cast<uLong>(raw.size())));
  zs.next_in = raw.data();
  zs.avail_in = static_cast<uInt>(raw.size());
  zs.next_out = packed.data();
  zs.avail_out = static_cast<uInt>(packed.size());
  const int rc = deflate(&zs, Z_FINISH);
  const std::size_t packed_size = zs.total_out;
  deflateEnd(&zs);
  if (rc != Z_STREAM_END) throw std::runtime_error("zlib deflate failed");

  std::string out("\x89PNG\r\n\x1a\n", 8);
  unsigned char ihdr[13];
  const std::uint32_t w = image.width, h = image.height;
  const unsigned char header[13] = {static_cast<unsigned char>(w >> 24), static_cast<unsigned char>(w >> 16),
                                    static_cast<unsigned char>(w >> 8),  static_cast<unsigned char>(w),
                                    static_cast<unsigned char>(h >> 24), static_cast<unsigned char>(h >> 16),
                                    static_cast<unsigned char>(h >> 8),  static_cast<unsigned char>(h),
                                    8, 2, 0, 0, 0};  // 8-bit, truecolour, deflate, adaptive filters, no interlace
  std::memcpy(ihdr, header, 13);
  put_chunk(out, "IHDR", ihdr, 13);
  put_chunk(out, "IDAT", packed.data(), packed_size);
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

void write_png(const std::string& path, const Image& image, int level) {
  io::AtomicFile f(path, /*binary=*/true);
  const std::string bytes = encode_png(image, level);
  f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.commit();
}

}  // namespace mot3d::viewer
