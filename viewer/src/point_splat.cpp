#include "mot3d/scene/point_splat.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "PointSplat packs RGBA bytes as a little-endian word");

namespace mot3d::viewer {

namespace {

// A pixel as one word: the depth's bits above the colour. Depths are in [0, 1], where IEEE
// floats order like their bits, so one load and one compare make the depth test, and a
// point's write touches one cache line instead of two (the clouds arrive in scan order,
// which is far from pixel order).
std::uint64_t pack(float depth, std::uint32_t rgb) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &depth, sizeof bits);
  return (std::uint64_t{bits} << 32) | rgb;
}

// R, G, B, A bytes in memory order (GL_RGBA, GL_UNSIGNED_BYTE) on a little-endian machine.
std::uint32_t rgba_word(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return 0xff000000u | (std::uint32_t{b} << 16) | (std::uint32_t{g} << 8) | r;
}

// ceil(a / 256) for any sign (arithmetic shift: floor division).
long ceil_div256(long a) { return (a + 255) >> 8; }

}  // namespace

void PointSplat::clear(int width, int height, Rgb background) {
  const std::uint64_t empty = pack(1.0f, rgba_word(background.r, background.g, background.b));
  const std::size_t n = static_cast<std::size_t>(std::max(0, width)) * std::max(0, height);
  if (width == width_ && height == height_ && empty == empty_ && cleared_) return;  // finish() left it so
  width_ = std::max(0, width);
  height_ = std::max(0, height);
  empty_ = empty;
  pixels_.assign(n, empty);
  cleared_ = true;
}

void PointSplat::draw(const Layer& layer, const Eigen::Matrix4d& world_to_clip, int x0, int y0, int w, int h) {
  if (layer.kind != Layer::Kind::Points || w <= 0 || h <= 0) return;
  cleared_ = false;
  // The rectangle, cut to the buffer.
  const long xa = std::max(0, x0), ya = std::max(0, y0);
  const long xb = std::min(width_, x0 + w), yb = std::min(height_, y0 + h);
  if (xa >= xb || ya >= yb) return;
  // Positions in 1/256 pixel. Half the point's side, at least half a pixel.
  const long half = std::lround(128.0 * std::max(1.0, static_cast<double>(layer.size_px)));
  // The matrix in float: the precision GL's vertex stage works in.
  const Eigen::Matrix4f m = world_to_clip.cast<float>();
  const float sx = 128.0f * static_cast<float>(w), sy = 128.0f * static_cast<float>(h);
  const float ox = 256.0f * static_cast<float>(x0), oy = 256.0f * static_cast<float>(y0);
  const std::size_t n = layer.vertex_count();
  const float* xyz = layer.xyz.data();
  const std::uint8_t* rgb = layer.rgb.data();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector4f c = m * Eigen::Vector4f(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], 1.0f);
    // Points are clipped by their centre: outside -w <= x, y, z <= w nothing is drawn.
    if (!(c.w() > 0) || std::abs(c.x()) > c.w() || std::abs(c.y()) > c.w() || std::abs(c.z()) > c.w()) continue;
    const float inv = 1.0f / c.w();
    // Window position snapped to 1/256 pixel (non-negative here: the centre is inside).
    const long px = static_cast<long>(ox + (c.x() * inv + 1.0f) * sx + 0.5f);
    const long py = static_cast<long>(oy + (c.y() * inv + 1.0f) * sy + 0.5f);
    const std::uint64_t value = pack(0.5f * (c.z() * inv) + 0.5f, rgba_word(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]));
    const std::uint64_t depth_bits = value >> 32;
    // Pixels i with centre 256 i + 128 in [p - half, p + half).
    const long i0 = std::max(xa, ceil_div256(px - half - 128)), i1 = std::min(xb, ceil_div256(px + half - 128));
    const long j0 = std::max(ya, ceil_div256(py - half - 128)), j1 = std::min(yb, ceil_div256(py + half - 128));
    const long nx = i1 - i0, ny = j1 - j0;
    if (nx <= 0 || ny <= 0) continue;
    // The later wins a tie (GL_LEQUAL).
    const auto put = [&](std::uint64_t* p) {
      const std::uint64_t old = *p;
      *p = depth_bits <= (old >> 32) ? value : old;
    };
    if (nx <= 2 && ny <= 2) {
      // Points of up to two pixels a side (the usual sizes) without loops, whose varying trip
      // counts the branch predictor cannot guess: a square of one pixel a side visits its
      // pixel more than once, to the same effect.
      std::uint64_t* r0 = pixels_.data() + j0 * width_;
      std::uint64_t* r1 = r0 + (ny - 1) * width_;
      const long xa2 = i0, xb2 = i0 + nx - 1;
      put(r0 + xa2), put(r0 + xb2), put(r1 + xa2), put(r1 + xb2);
      continue;
    }
    for (long y = j0; y < j1; ++y) {
      std::uint64_t* row = pixels_.data() + y * width_;
      for (long x = i0; x < i1; ++x) put(row + x);
    }
  }
}

void PointSplat::finish() {
  const std::size_t n = pixels_.size();
  rgba_.resize(n);
  depth_.resize(n);
  // Unpacked and cleared in one pass: the next frame's clear() has nothing left to do.
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t v = pixels_[k];
    pixels_[k] = empty_;
    rgba_[k] = static_cast<std::uint32_t>(v);
    const auto bits = static_cast<std::uint32_t>(v >> 32);
    std::memcpy(&depth_[k], &bits, sizeof bits);
  }
  cleared_ = true;
}

Rgb PointSplat::at(int x, int y) const {
  const std::uint32_t v = rgba_[static_cast<std::size_t>(y) * width_ + x];
  return {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v >> 16)};
}

}  // namespace mot3d::viewer
