// Projection and clipping of scene layers for GL2PS vector export (see vector_overlay.hpp).
// Clipping happens in homogeneous clip space against the six planes -w <= x, y, z <= w, so
// segments crossing the near plane of a perspective camera and geometry outside the view
// are cut exactly as OpenGL would.
#include "vector_overlay.hpp"

#include "mot3d/scene/colormap.hpp"

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>

#include <Eigen/Core>

#include <cstdio>
#include <map>

namespace mot3d::viewer::detail {

vtkStandardNewMacro(VectorOverlay);

namespace {

using Vec4 = Eigen::Vector4d;

// Signed distance to clip plane i (inside >= 0): w + x, w - x, w + y, w - y, w + z, w - z.
double plane(const Vec4& p, int i) {
  const double c = p[i / 2];
  return i % 2 == 0 ? p[3] + c : p[3] - c;
}

bool clip_segment(Vec4& a, Vec4& b) {
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 6; ++i) {
    const double da = plane(a, i), db = plane(b, i);
    if (da < 0 && db < 0) return false;
    if (da < 0) t0 = std::max(t0, da / (da - db));
    else if (db < 0) t1 = std::min(t1, da / (da - db));
  }
  if (t0 > t1) return false;
  const Vec4 d = b - a;
  const Vec4 a2 = a + t0 * d, b2 = a + t1 * d;
  a = a2;
  b = b2;
  return true;
}

std::vector<Vec4> clip_polygon(std::vector<Vec4> poly) {
  for (int i = 0; i < 6 && !poly.empty(); ++i) {
    std::vector<Vec4> out;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec4& p = poly[k];
      const Vec4& q = poly[(k + 1) % poly.size()];
      const double dp = plane(p, i), dq = plane(q, i);
      if (dp >= 0) out.push_back(p);
      if ((dp >= 0) != (dq >= 0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    poly = std::move(out);
  }
  return poly;
}

std::uint32_t key(Rgb c) { return (std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | c.b; }

}  // namespace

void VectorOverlay::add_layer(Layer::Kind kind, const float* xyz, const std::uint8_t* rgb, std::size_t n,
                              float size_px, float opacity, vtkMatrix4x4* m, int width, int height, Rgb bg,
                              std::size_t step) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = m->GetElement(r, c);
  auto clip = [&](std::size_t v) {
    return Vec4(M * Vec4(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2], 1.0));
  };
  auto to_px = [&](const Vec4& p, std::vector<float>& xy) {
    xy.push_back(static_cast<float>((p[0] / p[3] + 1) * 0.5 * width));
    xy.push_back(static_cast<float>((p[1] / p[3] + 1) * 0.5 * height));
  };
  auto color = [&](std::size_t v) {
    const Rgb c{rgb[3 * v], rgb[3 * v + 1], rgb[3 * v + 2]};
    return opacity < 1 ? mix(bg, c, opacity) : c;
  };
  std::map<std::uint32_t, std::size_t> by_color;  // colour -> batch index, within this layer
  auto batch = [&](Rgb c) -> Batch& {
    auto [it, fresh] = by_color.try_emplace(key(c), batches_.size());
    if (fresh) batches_.push_back({kind, size_px, c, {}, {}});
    return batches_[it->second];
  };
  if (kind == Layer::Kind::Points) {
    for (std::size_t v = 0; v < n; v += std::max<std::size_t>(1, step)) {
      const Vec4 p = clip(v);
      bool inside = true;
      for (int i = 0; i < 6 && inside; ++i) inside = plane(p, i) >= 0;
      if (inside) to_px(p, batch(color(v)).xy);
    }
  } else if (kind == Layer::Kind::Lines) {
    for (std::size_t v = 0; v + 1 < n; v += 2) {
      Vec4 a = clip(v), b = clip(v + 1);
      if (!clip_segment(a, b)) continue;
      Batch& bt = batch(color(v));
      to_px(a, bt.xy);
      to_px(b, bt.xy);
    }
  } else {
    for (std::size_t v = 0; v + 2 < n; v += 3) {
      const auto poly = clip_polygon({clip(v), clip(v + 1), clip(v + 2)});
      if (poly.size() < 3) continue;
      Batch& bt = batch(color(v));
      for (const Vec4& p : poly) to_px(p, bt.xy);
      bt.polygon_size.push_back(static_cast<int>(poly.size()));
    }
  }
}

void VectorOverlay::set_color_bar(const ColorBar& bar, Rgb text, int width, int height, int origin_x, int origin_y) {
  bars_.push_back({bar, text, width, height, origin_x, origin_y});
}

std::size_t VectorOverlay::primitives() const {
  std::size_t n = 0;
  for (const auto& b : batches_)
    n += b.kind == Layer::Kind::Triangles ? b.polygon_size.size() : b.xy.size() / (b.kind == Layer::Kind::Lines ? 4 : 2);
  return n;
}

bool VectorOverlay::Paint(vtkContext2D* painter) {
  if (background_) {
    painter->GetPen()->SetLineType(vtkPen::NO_PEN);
    painter->GetBrush()->SetColor(background_->color.r, background_->color.g, background_->color.b, 255);
    painter->DrawRect(0, 0, static_cast<float>(background_->width), static_cast<float>(background_->height));
    painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  }
  for (Batch& b : batches_) {
    if (b.xy.empty()) continue;
    painter->GetPen()->SetColor(b.color.r, b.color.g, b.color.b, 255);
    painter->GetPen()->SetWidth(b.size_px);
    painter->GetBrush()->SetColor(b.color.r, b.color.g, b.color.b, 255);
    const int n = static_cast<int>(b.xy.size() / 2);
    if (b.kind == Layer::Kind::Points) painter->DrawPoints(b.xy.data(), n);
    else if (b.kind == Layer::Kind::Lines) painter->DrawLines(b.xy.data(), n);
    else {
      painter->GetPen()->SetLineType(vtkPen::NO_PEN);
      std::size_t at = 0;
      for (int k : b.polygon_size) {
        painter->DrawPolygon(b.xy.data() + at, k);
        at += 2 * static_cast<std::size_t>(k);
      }
      painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
    }
  }
  for (const Bar& b : bars_) {
    // Same place as the raster colour bar: x of the view, from 0.25 to 0.75 of its height.
    const auto& lut = Colormap::get(b.bar.colormap).table();
    const float x0 = static_cast<float>(b.bar.x) * b.width, w = 0.025f * b.width, y0 = 0.25f * b.height, h = 0.5f * b.height;
    const int steps = 32;
    painter->GetPen()->SetLineType(vtkPen::NO_PEN);
    for (int i = 0; i < steps; ++i) {
      const Rgb c = lut[(2 * i + 1) * 255 / (2 * steps)];
      painter->GetBrush()->SetColor(c.r, c.g, c.b, 255);
      // Slight overlap so that no hairline gap shows between the steps in viewers.
      painter->DrawRect(x0, y0 + h * i / steps, w, h / steps + 0.5f);
    }
    painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
    vtkTextProperty* tp = painter->GetTextProp();
    tp->SetFontFamilyToArial();
    tp->SetFontSize(b.bar.font_px);
    tp->SetColor(b.text.r / 255.0, b.text.g / 255.0, b.text.b / 255.0);
    tp->SetJustificationToLeft();
    tp->SetVerticalJustificationToCentered();
    tp->SetBold(false);
    for (int i = 0; i <= 5; ++i) {
      char lab[16];
      std::snprintf(lab, sizeof lab, "%.1f", b.bar.min + (b.bar.max - b.bar.min) * i / 5.0);
      painter->DrawString(b.origin_x + x0 + w + 3, b.origin_y + y0 + h * i / 5.0f, lab);
    }
    tp->SetBold(true);
    tp->SetJustificationToCentered();
    tp->SetVerticalJustificationToBottom();
    painter->DrawString(b.origin_x + x0 + w / 2, b.origin_y + y0 + h + 0.6f * b.bar.font_px,
                        vtkStdString(b.bar.title));
  }
  return true;
}

}  // namespace mot3d::viewer::detail
