// SVG output of the bird's-eye views, with the same orthographic projection as VTK's
// camera: right = direction x view_up, scale = viewport height / (2 * parallel scale).
#include "mot3d/viewer/svg.hpp"

#include "mot3d/io/atomic_file.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace mot3d::viewer {

namespace {

struct Projector {
  Eigen::Vector3d focal, right, up;
  double scale, cx, cy;
  Eigen::Vector2d operator()(const float* p) const {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - focal;
    return {cx + d.dot(right) * scale, cy - d.dot(up) * scale};
  }
  Eigen::Vector2d operator()(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - focal;
    return {cx + d.dot(right) * scale, cy - d.dot(up) * scale};
  }
};

std::string hex(Rgb c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
  return b;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else o += c;
  }
  return o;
}

Rgb vertex_color(const Layer& l, std::size_t v) { return {l.rgb[3 * v], l.rgb[3 * v + 1], l.rgb[3 * v + 2]}; }

void text_block(std::ostringstream& os, const std::string& text, double x, double y, int font_px, Rgb c,
                const char* anchor, bool bold) {
  os << "<text x='" << num(x) << "' y='" << num(y) << "' font-family='Arial,Helvetica,sans-serif' font-size='"
     << font_px << "' fill='" << hex(c) << "' text-anchor='" << anchor << "'" << (bold ? " font-weight='bold'" : "")
     << ">";
  std::size_t start = 0;
  bool first = true;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    os << "<tspan x='" << num(x) << "' dy='" << (first ? "0.9em" : "1.2em") << "'>"
       << escape(text.substr(start, end - start)) << "</tspan>";
    first = false;
    start = end + 1;
  }
  os << "</text>\n";
}

}  // namespace

std::string drawing_to_svg(const FrameDrawing& d, std::size_t max_points) {
  std::ostringstream os;
  const double W = d.width, H = d.height;
  os << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" << d.width
     << "' height='" << d.height << "' viewBox='0 0 " << d.width << " " << d.height << "'>\n";
  os << "<rect width='100%' height='100%' fill='" << hex(d.background) << "'/>\n";
  for (std::size_t v = 0; v < d.views.size(); ++v) {
    const View& view = d.views[v];
    if (!view.bird_eye || !view.camera.orthographic) continue;
    const double x0 = view.viewport.x0 * W, x1 = view.viewport.x1 * W;
    const double yt = (1 - view.viewport.y1) * H, yb = (1 - view.viewport.y0) * H;
    const Camera& c = view.camera;
    const Eigen::Vector3d dir = (c.focal_point - c.position).normalized();
    const Eigen::Vector3d up = (c.view_up - c.view_up.dot(dir) * dir).normalized();
    const Projector P{c.focal_point, dir.cross(up), up, (yb - yt) / (2 * c.parallel_scale_m), 0.5 * (x0 + x1),
                      0.5 * (yt + yb)};
    os << "<clipPath id='v" << v << "'><rect x='" << num(x0) << "' y='" << num(yt) << "' width='" << num(x1 - x0)
       << "' height='" << num(yb - yt) << "'/></clipPath>\n<g clip-path='url(#v" << v << ")'>\n";
    for (const Layer& l : d.scene.layers) {
      std::map<std::uint32_t, std::string> paths;  // colour -> path data
      const std::size_t n = l.vertex_count();
      auto key = [](Rgb c) { return (std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | c.b; };
      if (l.kind == Layer::Kind::Points) {
        const std::size_t step = n > max_points && max_points > 0 ? (n + max_points - 1) / max_points : 1;
        const double s = std::max(1.0, double(l.size_px));
        for (std::size_t i = 0; i < n; i += step) {
          const auto q = P(&l.xyz[3 * i]);
          if (q.x() < x0 || q.x() > x1 || q.y() < yt || q.y() > yb) continue;
          paths[key(vertex_color(l, i))] += "M" + num(q.x() - s / 2) + " " + num(q.y() - s / 2) + "h" + num(s) +
                                            "v" + num(s) + "h-" + num(s) + "z";
        }
        for (const auto& [k, p] : paths)
          os << "<path fill='" << hex({std::uint8_t(k >> 16), std::uint8_t(k >> 8), std::uint8_t(k)}) << "' d='" << p
             << "'/>\n";
      } else if (l.kind == Layer::Kind::Lines) {
        for (std::size_t i = 0; i + 1 < n; i += 2) {
          const auto a = P(&l.xyz[3 * i]), b = P(&l.xyz[3 * i + 3]);
          paths[key(vertex_color(l, i))] += "M" + num(a.x()) + " " + num(a.y()) + "L" + num(b.x()) + " " + num(b.y());
        }
        for (const auto& [k, p] : paths)
          os << "<path fill='none' stroke-linecap='round' stroke='"
             << hex({std::uint8_t(k >> 16), std::uint8_t(k >> 8), std::uint8_t(k)}) << "' stroke-width='"
             << num(l.size_px) << "'" << (l.opacity < 1 ? " stroke-opacity='" + num(l.opacity) + "'" : "") << " d='"
             << p << "'/>\n";
      } else {
        for (std::size_t i = 0; i + 2 < n; i += 3) {
          const auto a = P(&l.xyz[3 * i]), b = P(&l.xyz[3 * i + 3]), e = P(&l.xyz[3 * i + 6]);
          paths[key(vertex_color(l, i))] += "M" + num(a.x()) + " " + num(a.y()) + "L" + num(b.x()) + " " +
                                            num(b.y()) + "L" + num(e.x()) + " " + num(e.y()) + "z";
        }
        for (const auto& [k, p] : paths)
          os << "<path stroke='none' fill='" << hex({std::uint8_t(k >> 16), std::uint8_t(k >> 8), std::uint8_t(k)})
             << "' fill-opacity='" << num(l.opacity) << "' d='" << p << "'/>\n";
      }
    }
    for (const Label& lb : d.scene.labels) {
      if (lb.perspective_only) continue;
      const auto q = P(lb.position);
      text_block(os, lb.text, q.x(), q.y() - lb.font_px, lb.font_px, lb.color, "middle", false);
    }
    os << "</g>\n";
    for (const HudText& h : d.hud) {
      if (h.view != v) continue;
      const double x = x0 + h.x * (x1 - x0), y = yt + h.y * (yb - yt);
      text_block(os, h.text, x, y, h.font_px, h.color, h.align_right ? "end" : "start", h.bold);
    }
    if (d.color_bar && d.color_bar->view == v) {
      const auto& cb = *d.color_bar;
      const auto& lut = Colormap::get(cb.colormap).table();
      const double bx = x0 + 0.9 * (x1 - x0), bw = 0.025 * (x1 - x0);
      const double by0 = yt + 0.25 * (yb - yt), bh = 0.5 * (yb - yt);
      os << "<defs><linearGradient id='cb" << v << "' x1='0' y1='1' x2='0' y2='0'>";
      for (int i = 0; i <= 16; ++i) os << "<stop offset='" << i / 16.0 << "' stop-color='" << hex(lut[i * 255 / 16]) << "'/>";
      os << "</linearGradient></defs>\n<rect x='" << num(bx) << "' y='" << num(by0) << "' width='" << num(bw)
         << "' height='" << num(bh) << "' fill='url(#cb" << v << ")'/>\n";
      const Rgb tc = d.hud.empty() ? Rgb{235, 235, 235} : d.hud.front().color;
      text_block(os, cb.title, bx + bw / 2, by0 - 2.2 * cb.font_px, cb.font_px, tc, "middle", true);
      for (int i = 0; i <= 5; ++i) {
        char lab[16];
        std::snprintf(lab, sizeof lab, "%.1f", cb.min + (cb.max - cb.min) * i / 5.0);
        text_block(os, lab, bx + bw + 4, by0 + bh * (1 - i / 5.0) - 0.5 * cb.font_px, cb.font_px, tc, "start", false);
      }
    }
  }
  os << "</svg>\n";
  return os.str();
}

void write_svg(const std::string& path, const FrameDrawing& drawing, std::size_t max_points) {
  io::write_file_atomic(path, drawing_to_svg(drawing, max_points));
}

}  // namespace mot3d::viewer
