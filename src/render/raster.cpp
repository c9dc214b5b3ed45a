// The software rasteriser of grasp render (docs/render.md): triangles into a supersampled
// z-buffer, then shading, outlines, rims and lines per sample, then a box filter down to pixels.
// One thread, double precision, no libm transcendental: the same scene gives the same bytes.
#include "grasp/render/raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "grasp/model/error.h"
#include "grasp/report/animation.h"

namespace grasp::render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kMaxSamples = std::int64_t{1} << 25;  // ~0.6 GB of buffers
constexpr double kAmbient = 0.35;
constexpr double kCreaseCos = 0.8660254037844386;  // faces meeting at more than 30°
constexpr double kEdgeDarken = 0.4;

// The camera's frame and projection, for a raster of w × h samples.
struct View3 {
  Vec3 eye, r, u, f;
  bool perspective = true;
  double sx = 1.0, sy = 1.0;  // perspective: slopes; orthographic: half extents
  double near = 0.0;
  double w = 1.0, h = 1.0;

  View3(const Camera& c, double width, double height) : w(width), h(height) {
    eye = c.eye;
    f = c.target - c.eye;
    const double fn = f.norm();
    if (!(fn > 0.0) || !std::isfinite(fn)) throw Error("render: the camera's eye is its target");
    f /= fn;
    r = f.cross(c.up);
    if (!(r.norm() > 1e-12 * std::max(1.0, c.up.norm()))) r = any_perpendicular(f);
    r.normalize();
    u = r.cross(f);
    perspective = c.projection == Projection::perspective;
    const double aspect = width / height;
    if (perspective) {
      if (!(c.fov_slope > 0.0)) throw Error("render: the field of view must be positive");
      sy = c.fov_slope;
      sx = c.fov_slope * aspect;
      near = 1e-3 * fn;
    } else {
      if (!(c.ortho_height > 0.0)) throw Error("render: the view height must be positive");
      sy = 0.5 * c.ortho_height;
      sx = sy * aspect;
    }
  }

  [[nodiscard]] Vec3 to_view(const Vec3& p) const {
    const Vec3 d = p - eye;
    return {d.dot(r), d.dot(u), d.dot(f)};
  }
  // Raster coordinates and depth of a view-space point (in front of the near plane).
  [[nodiscard]] Vec3 to_raster(const Vec3& v) const {
    const double nx = perspective ? v.x() / (v.z() * sx) : v.x() / sx;
    const double ny = perspective ? v.y() / (v.z() * sy) : v.y() / sy;
    return {(nx + 1.0) * 0.5 * w, (1.0 - ny) * 0.5 * h, v.z()};
  }
};

// A point on screen with the quantity that interpolates linearly there: 1/depth in perspective,
// depth in an orthographic view.
struct ScreenPoint {
  double x, y, q;
};

double edge(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::floor(v + 0.5), 0.0, 255.0));
}

// The samples whose centres i + 0.5 lie in [lo, hi], clamped to [0, n) (NaN: all of them).
struct Span {
  int first, last;
};
Span sample_span(double lo, double hi, int n) {
  const double a = std::ceil(lo - 0.5), b = std::floor(hi - 0.5);
  return {static_cast<int>(a >= 0.0 ? a : 0.0), static_cast<int>(b <= n - 1.0 ? b : n - 1.0)};
}

double length2d(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

Rgb scale(Rgb c, double k) { return {to_byte(c.r * k), to_byte(c.g * k), to_byte(c.b * k)}; }

Rgb mix(Rgb a, Rgb b, double t) {
  return {to_byte(a.r + (b.r - a.r) * t), to_byte(a.g + (b.g - a.g) * t),
          to_byte(a.b + (b.b - a.b) * t)};
}

// Clips a view-space polygon to z >= near (Sutherland–Hodgman against one plane).
std::vector<Vec3> clip_near(const std::vector<Vec3>& poly, double near) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % poly.size()];
    const bool ain = a.z() >= near, bin = b.z() >= near;
    if (ain) out.push_back(a);
    if (ain != bin) out.push_back(a + (b - a) * ((near - a.z()) / (b.z() - a.z())));
  }
  return out;
}

class Raster {
 public:
  Raster(const Scene& scene, const View3& view, int w, int h, const RenderOptions& options)
      : scene_(scene), view_(view), w_(w), h_(h), options_(options) {
    const std::size_t n = static_cast<std::size_t>(w) * h;
    depth_.assign(n, kInf);
    tri_.assign(n, -1);
    const Box3 box = scene_box(scene);
    scale_ = box.empty() ? 1.0 : std::max(box.diagonal(), 1e-300);
    // The light: from above the viewer's left shoulder.
    light_ = (-view.f + 0.5 * view.u - 0.15 * view.r).normalized();
  }

  void draw_meshes() {
    for (std::size_t item = 0; item < scene_.meshes.size(); ++item) {
      const MeshItem& m = scene_.meshes[item];
      if (m.mesh == nullptr) continue;
      std::vector<Vec3> placed(m.mesh->vertices.size());
      for (std::size_t v = 0; v < placed.size(); ++v) placed[v] = m.placement * m.mesh->vertices[v];
      for (const std::array<int, 3>& t : m.mesh->triangles)
        draw_triangle(static_cast<int>(item), placed[t[0]], placed[t[1]], placed[t[2]]);
    }
  }

  // Shades every covered sample; outlines and creases darkened, highlighted rims coloured.
  void resolve() {
    colour_.assign(depth_.size(), scene_.background);
    for (std::size_t s = 0; s < tri_.size(); ++s) {
      if (tri_[s] >= 0) colour_[s] = tri_colour_[tri_[s]];
    }
    if (options_.edges) mark_edges();
    mark_rims();
  }

  void draw_lines() {
    if (scene_.lines.empty()) return;
    stamp_.assign(depth_.size(), 0);
    for (std::size_t i = 0; i < scene_.lines.size(); ++i)
      draw_polyline(scene_.lines[i], static_cast<std::uint32_t>(i + 1));
  }

  [[nodiscard]] Image downsample(int s) const {
    const int width = w_ / s, height = h_ / s;
    Image image(width, height);
    const int n = s * s;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        int r = 0, g = 0, b = 0;
        for (int j = 0; j < s; ++j) {
          for (int i = 0; i < s; ++i) {
            const Rgb c = colour_[index(x * s + i, y * s + j)];
            r += c.r;
            g += c.g;
            b += c.b;
          }
        }
        image.set(
            x, y,
            {static_cast<std::uint8_t>((r + n / 2) / n), static_cast<std::uint8_t>((g + n / 2) / n),
             static_cast<std::uint8_t>((b + n / 2) / n)});
      }
    }
    return image;
  }

 private:
  const Scene& scene_;
  const View3& view_;
  int w_, h_;
  RenderOptions options_;
  double scale_ = 1.0;
  Vec3 light_;
  std::vector<double> depth_;
  std::vector<std::int32_t> tri_;  // per sample: the triangle seen (index into tri_*), -1: none
  std::vector<Rgb> colour_;
  std::vector<std::uint32_t> stamp_;  // per sample: the last polyline drawn there (1-based)
  std::vector<std::int32_t> tri_item_;
  std::vector<Vec3> tri_normal_;  // facing the viewer
  std::vector<Rgb> tri_colour_;

  [[nodiscard]] std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * w_ + x;
  }

  [[nodiscard]] ScreenPoint screen(const Vec3& v) const {
    const Vec3 p = view_.to_raster(v);
    return {p.x(), p.y(), view_.perspective ? 1.0 / p.z() : p.z()};
  }
  [[nodiscard]] double depth_of(double q) const { return view_.perspective ? 1.0 / q : q; }

  void draw_triangle(int item, const Vec3& a, const Vec3& b, const Vec3& c) {
    Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 0.0) || !std::isfinite(len)) return;
    n /= len;
    const Vec3 to_viewer = view_.perspective ? Vec3(view_.eye - (a + b + c) / 3.0) : -view_.f;
    if (n.dot(to_viewer) < 0.0) n = -n;
    const MeshItem& m = scene_.meshes[item];
    const double light = kAmbient + (1.0 - kAmbient) * std::max(0.0, n.dot(light_));
    Rgb shaded = scale(m.colour, light);
    if (m.fade > 0.0) shaded = mix(shaded, scene_.background, std::min(m.fade, 1.0));

    std::vector<Vec3> poly = {view_.to_view(a), view_.to_view(b), view_.to_view(c)};
    if (view_.perspective) {
      poly = clip_near(poly, view_.near);
      if (poly.size() < 3) return;
    }
    const auto id = static_cast<std::int32_t>(tri_item_.size());
    tri_item_.push_back(item);
    tri_normal_.push_back(n);
    tri_colour_.push_back(shaded);
    const ScreenPoint p0 = screen(poly[0]);
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      fill(id, p0, screen(poly[k]), screen(poly[k + 1]));
  }

  // Covers the samples whose centres lie in the triangle (edges included: neighbours sharing an
  // edge leave no gap, and the z-buffer settles the overlap).
  void fill(std::int32_t id, const ScreenPoint& a, const ScreenPoint& b, const ScreenPoint& c) {
    const double area = edge(a.x, a.y, b.x, b.y, c.x, c.y);
    if (!(std::abs(area) > 0.0) || !std::isfinite(area)) return;
    const double sign = area > 0.0 ? 1.0 : -1.0;
    const double inv = 1.0 / std::abs(area);
    const Span xs = sample_span(std::min({a.x, b.x, c.x}), std::max({a.x, b.x, c.x}), w_);
    const Span ys = sample_span(std::min({a.y, b.y, c.y}), std::max({a.y, b.y, c.y}), h_);
    for (int y = ys.first; y <= ys.last; ++y) {
      const double py = y + 0.5;
      for (int x = xs.first; x <= xs.last; ++x) {
        const double px = x + 0.5;
        const double w0 = sign * edge(b.x, b.y, c.x, c.y, px, py);
        const double w1 = sign * edge(c.x, c.y, a.x, a.y, px, py);
        const double w2 = sign * edge(a.x, a.y, b.x, b.y, px, py);
        if (!(w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0)) continue;
        const double z = depth_of((w0 * a.q + w1 * b.q + w2 * c.q) * inv);
        const std::size_t s = index(x, y);
        if (z < depth_[s]) {
          depth_[s] = z;
          tri_[s] = id;
        }
      }
    }
  }

  // A sample is on an outline when a nearby sample (along the axes, up to two thirds of a pixel
  // away) shows the background, another mesh, a face at a crease or something far behind, and
  // this sample is the nearer of the two: the line lies on the occluding side.
  void mark_edges() {
    const int reach = std::max(1, (2 * options_.supersample) / 3);
    const double jump = 0.02 * scale_;
    std::vector<char> edge_sample(tri_.size(), 0);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        const std::size_t s = index(x, y);
        const int t = tri_[s];
        if (t < 0) continue;
        bool on_edge = false;
        for (int k = 1; k <= reach && !on_edge; ++k) {
          const std::array<std::array<int, 2>, 4> offsets = {
              {{{k, 0}}, {{-k, 0}}, {{0, k}}, {{0, -k}}}};
          for (const auto& o : offsets) {
            const int qx = x + o[0], qy = y + o[1];
            if (qx < 0 || qy < 0 || qx >= w_ || qy >= h_) continue;
            const std::size_t q = index(qx, qy);
            const int tq = tri_[q];
            if (tq == t || depth_[s] > depth_[q]) continue;
            if (tq < 0 || tri_item_[tq] != tri_item_[t] ||
                tri_normal_[tq].dot(tri_normal_[t]) < kCreaseCos || depth_[q] - depth_[s] > jump) {
              on_edge = true;
              break;
            }
          }
        }
        edge_sample[s] = on_edge ? 1 : 0;
      }
    }
    for (std::size_t s = 0; s < tri_.size(); ++s) {
      if (edge_sample[s]) colour_[s] = scale(colour_[s], kEdgeDarken);
    }
  }

  [[nodiscard]] bool highlighted(std::size_t s) const {
    return tri_[s] >= 0 && scene_.meshes[tri_item_[tri_[s]]].highlight;
  }

  // Highlighted samples within rim_width of a sample that is not highlighted: a square dilation
  // of the "not highlighted" mask, one axis at a time with running counts.
  void mark_rims() {
    const bool any = std::any_of(scene_.meshes.begin(), scene_.meshes.end(),
                                 [](const MeshItem& m) { return m.highlight; });
    const int reach = static_cast<int>(std::floor(options_.rim_width * options_.supersample + 0.5));
    if (!any || reach <= 0) return;
    std::vector<std::uint8_t> other(tri_.size()), near_x(tri_.size()), near(tri_.size());
    for (std::size_t s = 0; s < tri_.size(); ++s) other[s] = highlighted(s) ? 0 : 1;
    auto dilate = [&](const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out,
                      int lines, int length, bool along_x) {
      for (int l = 0; l < lines; ++l) {
        auto at = [&](int i) { return along_x ? index(i, l) : index(l, i); };
        int count = 0;  // members of `in` in the window [i - reach, i + reach]
        for (int i = 0; i < std::min(reach, length); ++i) count += in[at(i)];
        for (int i = 0; i < length; ++i) {
          if (i + reach < length) count += in[at(i + reach)];
          if (i - reach - 1 >= 0) count -= in[at(i - reach - 1)];
          out[at(i)] = count > 0 ? 1 : 0;
        }
      }
    };
    dilate(other, near_x, h_, w_, true);
    dilate(near_x, near, w_, h_, false);
    for (std::size_t s = 0; s < tri_.size(); ++s) {
      if (!other[s] && near[s]) colour_[s] = scene_.highlight;
    }
  }

  void plot_line_sample(int x, int y, double q, const Polyline& line, std::uint32_t id) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    const std::size_t s = index(x, y);
    if (stamp_[s] == id) return;
    stamp_[s] = id;
    const double bias = options_.line_depth_bias * scale_;
    if (depth_of(q) - bias <= depth_[s]) {
      colour_[s] = line.colour;
    } else if (line.occluded_alpha > 0.0) {
      colour_[s] = mix(colour_[s], line.colour, std::min(line.occluded_alpha, 1.0));
    }
  }

  // A segment `radius` samples wide around its axis, with round ends.
  void draw_segment(const ScreenPoint& a, const ScreenPoint& b, double radius, const Polyline& line,
                    std::uint32_t id) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const Span xs = sample_span(std::min(a.x, b.x) - radius, std::max(a.x, b.x) + radius, w_);
    const Span ys = sample_span(std::min(a.y, b.y) - radius, std::max(a.y, b.y) + radius, h_);
    for (int y = ys.first; y <= ys.last; ++y) {
      for (int x = xs.first; x <= xs.last; ++x) {
        const double px = x + 0.5 - a.x, py = y + 0.5 - a.y;
        const double t = len2 > 0.0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
        const double ex = px - t * dx, ey = py - t * dy;
        if (ex * ex + ey * ey > radius * radius) continue;
        plot_line_sample(x, y, a.q + t * (b.q - a.q), line, id);
      }
    }
  }

  void draw_head(const ScreenPoint& tip, const ScreenPoint& base, double half_width,
                 const Polyline& line, std::uint32_t id) {
    const double dx = tip.x - base.x, dy = tip.y - base.y;
    const double len = length2d(dx, dy);
    const double nx = -dy / len * half_width, ny = dx / len * half_width;
    const ScreenPoint c1{base.x + nx, base.y + ny, base.q}, c2{base.x - nx, base.y - ny, base.q};
    const double area = edge(tip.x, tip.y, c1.x, c1.y, c2.x, c2.y);
    const double sign = area > 0.0 ? 1.0 : -1.0;
    const Span xs = sample_span(std::min({tip.x, c1.x, c2.x}), std::max({tip.x, c1.x, c2.x}), w_);
    const Span ys = sample_span(std::min({tip.y, c1.y, c2.y}), std::max({tip.y, c1.y, c2.y}), h_);
    for (int y = ys.first; y <= ys.last; ++y) {
      for (int x = xs.first; x <= xs.last; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        if (!(sign * edge(c1.x, c1.y, c2.x, c2.y, px, py) >= 0.0 &&
              sign * edge(c2.x, c2.y, tip.x, tip.y, px, py) >= 0.0 &&
              sign * edge(tip.x, tip.y, c1.x, c1.y, px, py) >= 0.0))
          continue;
        const double t =
            std::clamp(((px - base.x) * dx + (py - base.y) * dy) / (len * len), 0.0, 1.0);
        plot_line_sample(x, y, base.q + t * (tip.q - base.q), line, id);
      }
    }
  }

  void draw_polyline(const Polyline& line, std::uint32_t id) {
    const double ss = options_.supersample;
    const double radius = 0.5 * line.width * ss;
    // Runs of screen points, split where the line passes behind the near plane.
    std::vector<std::vector<ScreenPoint>> runs(1);
    bool tip_visible = false;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      const Vec3 v = view_.to_view(line.points[i]);
      const bool in = !view_.perspective || v.z() >= view_.near;
      if (i > 0) {
        const Vec3 prev = view_.to_view(line.points[i - 1]);
        const bool prev_in = !view_.perspective || prev.z() >= view_.near;
        if (prev_in && !in) {
          runs.back().push_back(
              screen(prev + (v - prev) * ((view_.near - prev.z()) / (v.z() - prev.z()))));
          runs.emplace_back();
        } else if (!prev_in && in) {
          runs.back().push_back(
              screen(prev + (v - prev) * ((view_.near - prev.z()) / (v.z() - prev.z()))));
        }
      }
      if (in) runs.back().push_back(screen(v));
      tip_visible = in;
    }
    std::vector<ScreenPoint>& last = runs.back();
    if (line.arrow && tip_visible && last.size() >= 2) {
      // The head: as long as four line widths plus four pixels, along the direction from where
      // the line is that far from the tip; the line stops under the head.
      const double head = (4.0 * line.width + 4.0) * ss;
      const ScreenPoint tip = last.back();
      double along = 0.0;
      ScreenPoint base = last.front();
      std::size_t cut = 0;  // the line keeps points [0, cut] and the point where it is cut
      ScreenPoint cut_point = last.front();
      const double trim = 0.7 * head;
      bool trimmed = false, based = false;
      for (std::size_t i = last.size() - 1; i > 0; --i) {
        const ScreenPoint& p = last[i];
        const ScreenPoint& q = last[i - 1];
        const double seg = length2d(p.x - q.x, p.y - q.y);
        const auto at = [&](double d) {  // the point on p→q at distance d from the tip
          const double t = seg > 0.0 ? (d - along) / seg : 0.0;
          return ScreenPoint{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.q + t * (q.q - p.q)};
        };
        if (!trimmed && along + seg >= trim) {
          cut_point = at(trim);
          cut = i - 1;
          trimmed = true;
        }
        if (along + seg >= head) {
          base = at(head);
          based = true;
          break;
        }
        along += seg;
      }
      const double length = length2d(tip.x - base.x, tip.y - base.y);
      if (length > 1e-9 * ss) {
        const double half_width = 0.45 * (based ? head : length);
        // Only shrinks: the points past the cut go, the cut point ends the line.
        last.erase(last.begin() + static_cast<std::ptrdiff_t>(trimmed ? cut + 1 : 1), last.end());
        if (trimmed) last.push_back(cut_point);
        draw_head(tip, base, half_width, line, id);
      }
    }
    for (const std::vector<ScreenPoint>& run : runs) {
      for (std::size_t i = 0; i + 1 < run.size(); ++i)
        draw_segment(run[i], run[i + 1], radius, line, id);
      if (run.size() == 1) draw_segment(run[0], run[0], radius, line, id);
    }
  }
};

// The camera's frame for a view: the direction it looks from (target towards eye) and its up.
struct ViewAxes {
  Vec3 from, up;
};
ViewAxes view_axes(View view, const ViewFrame& frame) {
  switch (view) {
    case View::front:
      return {-frame.back, frame.up};
    case View::back:
      return {frame.back, frame.up};
    case View::left:
      return {-frame.right, frame.up};
    case View::right:
      return {frame.right, frame.up};
    case View::top:
      return {frame.up, frame.back};
    case View::bottom:
      return {-frame.up, -frame.back};
    case View::iso:
      break;
  }
  return {(frame.right - frame.back + frame.up).normalized(), frame.up};
}

void check_size(int width, int height, int supersample) {
  if (supersample < 1 || supersample > 8)
    throw Error("render: supersampling must be 1 to 8 samples per axis, got " +
                std::to_string(supersample));
  if (width < 1 || height < 1 || width > 4096 || height > 4096 ||
      std::int64_t{width} * height * supersample * supersample > kMaxSamples)
    throw Error("render: image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1..4096 on a side or too large");
}

}  // namespace

Image::Image(int w, int h, Rgb fill) : width(w), height(h) {
  pixels.resize(3 * static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill.r;
    pixels[i + 1] = fill.g;
    pixels[i + 2] = fill.b;
  }
}

Rgb part_colour(int index) {
  // Keep in step with docs/render.md ("Colours").
  static constexpr std::array<Rgb, 12> kPalette = {{
      {66, 133, 194},   // blue
      {232, 142, 44},   // orange
      {84, 163, 84},    // green
      {204, 74, 72},    // red
      {148, 112, 192},  // violet
      {64, 176, 176},   // teal
      {214, 188, 60},   // ochre
      {158, 108, 76},   // brown
      {226, 128, 174},  // pink
      {122, 132, 144},  // slate
      {150, 192, 72},   // lime
      {92, 94, 172},    // indigo
  }};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<std::size_t>(((index % n) + n) % n)];
}

std::string_view to_string(View view) {
  switch (view) {
    case View::iso:
      return "iso";
    case View::front:
      return "front";
    case View::back:
      return "back";
    case View::left:
      return "left";
    case View::right:
      return "right";
    case View::top:
      return "top";
    case View::bottom:
      return "bottom";
  }
  return "iso";
}

View parse_view(std::string_view name) {
  for (View v :
       {View::iso, View::front, View::back, View::left, View::right, View::top, View::bottom}) {
    if (name == to_string(v)) return v;
  }
  throw Error("unknown view '" + std::string(name) +
              "' (expected iso, front, back, left, right, top or bottom)");
}

Camera fit_camera(const std::vector<Vec3>& points_in, View view, const ViewFrame& frame, int width,
                  int height, Projection projection, double margin) {
  Box3 box;
  for (const Vec3& p : points_in) box.extend(p);
  std::vector<Vec3> fallback;
  if (box.empty() || !(box.diagonal() > 0.0)) {
    box = box.empty() ? Box3{Vec3::Constant(-0.5), Vec3::Constant(0.5)} : box.inflated(0.5);
    for (int k = 0; k < 8; ++k)
      fallback.emplace_back((k & 1) ? box.hi.x() : box.lo.x(), (k & 2) ? box.hi.y() : box.lo.y(),
                            (k & 4) ? box.hi.z() : box.lo.z());
  }
  const std::vector<Vec3>& points = fallback.empty() ? points_in : fallback;
  const Vec3 c = box.center();
  const double diagonal = box.diagonal();
  Camera camera;
  camera.projection = projection;
  const ViewAxes axes = view_axes(view, frame);
  camera.up = axes.up;
  // The camera's frame, as render() builds it.
  const Vec3 f = (-axes.from).normalized();
  const Vec3 r = f.cross(axes.up).normalized();
  const Vec3 u = r.cross(f);
  const double aspect = static_cast<double>(width) / height;
  const double limit = 1.0 / (1.0 + 2.0 * margin);
  // Points relative to c in the camera's frame: x right, y up, z along the view.
  double xlo = kInf, xhi = -kInf, ylo = kInf, yhi = -kInf, zmin = kInf;
  // Perspective: with the eye at distance d behind c (shifted by a, b sideways), a point is
  // inside when |x - a| ≤ kx·(d + z). For all points at once that needs
  // d ≥ (max(x/kx - z) + max(-x/kx - z)) / 2, and a = kx·(max(x/kx - z) - max(-x/kx - z)) / 2.
  const double kx = limit * camera.fov_slope * aspect, ky = limit * camera.fov_slope;
  double px = -kInf, nx = -kInf, py = -kInf, ny = -kInf;
  for (const Vec3& p : points) {
    const Vec3 d = p - c;
    const double x = d.dot(r), y = d.dot(u), z = d.dot(f);
    xlo = std::min(xlo, x), xhi = std::max(xhi, x);
    ylo = std::min(ylo, y), yhi = std::max(yhi, y);
    zmin = std::min(zmin, z);
    px = std::max(px, x / kx - z), nx = std::max(nx, -x / kx - z);
    py = std::max(py, y / ky - z), ny = std::max(ny, -y / ky - z);
  }
  double a = 0.0, b = 0.0, distance = 0.0;
  if (projection == Projection::orthographic) {
    a = 0.5 * (xlo + xhi);
    b = 0.5 * (ylo + yhi);
    const double hx = 0.5 * (xhi - xlo), hy = 0.5 * (yhi - ylo);
    camera.ortho_height = 2.0 * std::max({hy, hx / aspect, 1e-6 * diagonal}) / limit;
    distance = diagonal;
  } else {
    a = 0.5 * kx * (px - nx);
    b = 0.5 * ky * (py - ny);
    distance = std::max(0.5 * (px + nx), 0.5 * (py + ny));
  }
  // The nearest point at least twice as far as render()'s near plane (a thousandth of the
  // distance), and never an eye on the target.
  distance = std::max({distance, -zmin / (1.0 - 2e-3), 1e-6 * diagonal});
  camera.target = c + a * r + b * u;
  camera.eye = camera.target - f * distance;
  return camera;
}

Camera fit_camera(const Box3& box, View view, const ViewFrame& frame, int width, int height,
                  Projection projection, double margin) {
  std::vector<Vec3> corners;
  if (!box.empty()) {
    for (int k = 0; k < 8; ++k)
      corners.emplace_back((k & 1) ? box.hi.x() : box.lo.x(), (k & 2) ? box.hi.y() : box.lo.y(),
                           (k & 4) ? box.hi.z() : box.lo.z());
  }
  return fit_camera(corners, view, frame, width, height, projection, margin);
}

std::vector<Vec3> scene_points(const Scene& scene) {
  std::vector<Vec3> points;
  for (const MeshItem& m : scene.meshes) {
    if (m.mesh == nullptr) continue;
    for (const Vec3& v : m.mesh->vertices) points.push_back(m.placement * v);
  }
  for (const Polyline& l : scene.lines)
    points.insert(points.end(), l.points.begin(), l.points.end());
  return points;
}

Box3 scene_box(const Scene& scene) {
  Box3 box;
  for (const MeshItem& m : scene.meshes) {
    if (m.mesh == nullptr) continue;
    for (const Vec3& v : m.mesh->vertices) box.extend(m.placement * v);
  }
  for (const Polyline& l : scene.lines) {
    for (const Vec3& p : l.points) box.extend(p);
  }
  return box;
}

Projected project(const Camera& camera, int width, int height, const Vec3& point) {
  const View3 view(camera, width, height);
  const Vec3 v = view.to_view(point);
  if (view.perspective && v.z() < view.near) return {0.0, 0.0, v.z(), false};
  const Vec3 p = view.to_raster(v);
  return {p.x(), p.y(), p.z(), true};
}

Image render(const Scene& scene, const Camera& camera, int width, int height,
             const RenderOptions& options) {
  check_size(width, height, options.supersample);
  const int s = options.supersample;
  const View3 view(camera, static_cast<double>(width) * s, static_cast<double>(height) * s);
  Raster raster(scene, view, width * s, height * s, options);
  raster.draw_meshes();
  raster.resolve();
  raster.draw_lines();
  return raster.downsample(s);
}

}  // namespace grasp::render
