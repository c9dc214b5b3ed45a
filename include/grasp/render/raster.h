// Still images of an assembly without a GPU: a small software rasteriser (docs/render.md), so that
// the same scene gives the same pixels on every machine and the README's pictures can be checked
// by the test suite.
//
//   grasp::render::Scene scene;
//   scene.meshes.push_back({&part.mesh, Eigen::Isometry3d::Identity(),
//                           grasp::render::part_colour(0)});
//   scene.lines.push_back({trajectory, {230, 0, 126}, 3.0, /*arrow=*/true});
//   const grasp::render::Camera camera = grasp::render::fit_camera(
//       grasp::render::scene_points(scene), grasp::render::View::iso, frame, 800, 600);
//   grasp::render::Image image = grasp::render::render(scene, camera, 800, 600);
//
// Conventions: image x runs right, y down, pixel (x, y) covers [x, x + 1] × [y, y + 1] in image
// coordinates and the view's centre is (width / 2, height / 2). Colours are 8-bit sRGB, shaded
// and averaged as stored (no gamma conversion: no transcendental function touches a pixel).
// Everything is double precision and single-threaded, so results do not depend on the machine.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string_view>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/geom/types.h"

namespace grasp {
struct ViewFrame;  // grasp/report/animation.h: the product's right, back and up
}

namespace grasp::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// An 8-bit RGB image, rows top to bottom, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});
  [[nodiscard]] Rgb at(int x, int y) const {
    const std::uint8_t* p = &pixels[3 * (static_cast<std::size_t>(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb c) {
    std::uint8_t* p = &pixels[3 * (static_cast<std::size_t>(y) * width + x)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
};

// The categorical palette of parts, shared with the HTML report (docs/render.md lists it):
// twelve colours of distinct hue and similar lightness, cycling (index 12 is index 0 again).
[[nodiscard]] Rgb part_colour(int index);
// The colour that marks what moves in a step (rim and trajectory); not in the palette.
inline constexpr Rgb kHighlightColour{230, 0, 126};

enum class Projection { perspective, orthographic };

struct Camera {
  Vec3 eye = Vec3(0, -1, 0), target = Vec3::Zero(), up = Vec3::UnitZ();
  Projection projection = Projection::perspective;
  // Perspective: tan of half the vertical field of view (0.268: 30°). Stored as a slope so that
  // no tan() of a libm enters the pixels.
  double fov_slope = 0.2679491924311227;
  // Orthographic: the height of the view in world units (the width follows the aspect).
  double ortho_height = 1.0;
};

// Views named relative to the product's frame (ViewFrame): `front` looks along +back from the
// front, `top` down along -up with back at the top of the image, `bottom` up along +up with front
// at the top (as a drawing's views unfold about `right`), `iso` from front-right-above.
enum class View { iso, front, back, left, right, top, bottom };
[[nodiscard]] std::string_view to_string(View view);
// Throws grasp::Error naming the choices for an unknown name.
[[nodiscard]] View parse_view(std::string_view name);

// A camera looking from `view` that shows all the points in a width × height image, as large as
// fits: their projection at most 1 / (1 + 2·margin) of the half-width and half-height from the
// image's centre (margin 0.05: a twentieth of the image free on each side of the tighter axis),
// centred on the tighter axis. No points, or all at one place, are taken as a unit cube there.
[[nodiscard]] Camera fit_camera(const std::vector<Vec3>& points, View view, const ViewFrame& frame,
                                int width, int height,
                                Projection projection = Projection::perspective,
                                double margin = 0.05);
// The same for the 8 corners of a box.
[[nodiscard]] Camera fit_camera(const Box3& box, View view, const ViewFrame& frame, int width,
                                int height, Projection projection = Projection::perspective,
                                double margin = 0.05);

// A mesh drawn at `placement` (applied to its vertices). `fade` blends its colour towards the
// scene's background (0: as is, 1: invisible in colour, still hiding what is behind); a
// highlighted mesh gets a rim of the scene's highlight colour inside its outline wherever it
// borders something not highlighted.
struct MeshItem {
  const TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  Rgb colour;
  bool highlight = false;
  double fade = 0.0;
};

// A polyline `width` pixels wide with round joints, depth-tested against the meshes (with a
// small bias, so that a line on a surface stays visible). Where a mesh hides it, it is drawn
// blended with weight `occluded_alpha` over what hides it (0: not at all). With `arrow`, it ends
// in an arrow head whose tip is the last point.
struct Polyline {
  std::vector<Vec3> points;
  Rgb colour;
  double width = 2.0;
  bool arrow = false;
  double occluded_alpha = 0.0;
};

struct Scene {
  std::vector<MeshItem> meshes;
  std::vector<Polyline> lines;
  Rgb background{255, 255, 255};
  Rgb highlight = kHighlightColour;
};

struct RenderOptions {
  int supersample = 3;            // samples per pixel along each axis, box-filtered down
  bool edges = true;              // darken outlines and creases (faces meeting at over 30°)
  double rim_width = 2.0;         // pixels, for highlighted meshes
  double line_depth_bias = 0.01;  // fraction of the scene box's diagonal
};

// The bounding box of the placed meshes and the lines' points, and those points themselves (the
// meshes' vertices placed), for fit_camera.
[[nodiscard]] Box3 scene_box(const Scene& scene);
[[nodiscard]] std::vector<Vec3> scene_points(const Scene& scene);

// Renders the scene: a z-buffer over flat-shaded, two-sided triangles lit by a light from above
// the viewer's left shoulder plus ambient light, then edges, rims and lines. Throws grasp::Error
// for a size below 1 or above 4096 on a side or 2^22 pixels, or a supersample outside 1..8.
[[nodiscard]] Image render(const Scene& scene, const Camera& camera, int width, int height,
                           const RenderOptions& options = {});

// Where a world point lands: image coordinates (x, y) and the depth along the view direction from
// the eye. `visible` is false behind a perspective camera's near plane.
struct Projected {
  double x = 0.0, y = 0.0, depth = 0.0;
  bool visible = true;
};
[[nodiscard]] Projected project(const Camera& camera, int width, int height, const Vec3& point);

}  // namespace grasp::render
