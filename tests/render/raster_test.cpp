// The rasteriser against expectations worked out by hand: which pixels a box or a line covers
// under a known camera (from the sample positions, 3 × 3 per pixel at offsets 1/6, 1/2, 5/6),
// depth order, outlines and rims, camera fitting, the palette.
#include "grasp/render/raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "grasp/model/error.h"
#include "grasp/report/animation.h"

namespace {

using grasp::Box3;
using grasp::TriangleMesh;
using grasp::Vec3;
using namespace grasp::render;

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{220, 40, 40};
constexpr Rgb kBlue{40, 60, 220};
constexpr Rgb kBlack{0, 0, 0};

// An axis-aligned box as 12 outward triangles.
TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                            (k & 4) ? hi.z() : lo.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A square in the plane y = depth, x and z in [lo, hi].
TriangleMesh quad_mesh(double lo, double hi, double depth) {
  TriangleMesh m;
  m.vertices = {{lo, depth, lo}, {hi, depth, lo}, {hi, depth, hi}, {lo, depth, hi}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Looks along +y from y = -5, up +z; orthographic, 4 units high: in a 40 × 40 image, world x
// maps to image x = 20 + 10·x and world z to image y = 20 - 10·z.
Camera front_camera(Projection projection = Projection::orthographic) {
  Camera c;
  c.eye = Vec3(0, -5, 0);
  c.target = Vec3::Zero();
  c.up = Vec3::UnitZ();
  c.projection = projection;
  c.ortho_height = 4.0;
  c.fov_slope = 0.25;
  return c;
}

// How many of a pixel's 3 sample columns (or rows) have their centre in [lo, hi].
int samples_inside(int pixel, double lo, double hi) {
  int n = 0;
  for (double offset : {1.0 / 6.0, 0.5, 5.0 / 6.0}) {
    const double c = pixel + offset;
    if (c >= lo && c <= hi) ++n;
  }
  return n;
}

// Every pixel is background exactly when none of its samples falls in [x0, x1] × [y0, y1], and
// (when `uniform`) the pixels all of whose samples do have one colour.
void expect_rectangle(const Image& image, double x0, double x1, double y0, double y1, Rgb bg,
                      bool uniform = true) {
  bool have_inside = false;
  Rgb inside{};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const int n = samples_inside(x, x0, x1) * samples_inside(y, y0, y1);
      const Rgb c = image.at(x, y);
      if (n == 0) {
        EXPECT_EQ(c, bg) << "pixel " << x << ", " << y << " should be background";
      } else {
        EXPECT_NE(c, bg) << "pixel " << x << ", " << y << " should be covered";
      }
      if (n == 9 && uniform) {
        if (!have_inside) inside = c;
        have_inside = true;
        EXPECT_EQ(c, inside) << "pixel " << x << ", " << y;
      }
    }
  }
  EXPECT_TRUE(have_inside || !uniform);
}

TEST(Raster, UnitCubeFromTheFrontCoversItsRectangle) {
  const TriangleMesh cube = box_mesh(Vec3::Constant(-0.5), Vec3::Constant(0.5));
  Scene scene;
  scene.meshes.push_back({&cube, Eigen::Isometry3d::Identity(), kRed});
  RenderOptions plain;
  plain.edges = false;
  // Orthographic: the front face spans x, z in [-0.5, 0.5], i.e. pixels [15, 25) both ways.
  const Image ortho = render(scene, front_camera(), 40, 40, plain);
  expect_rectangle(ortho, 15.0, 25.0, 15.0, 25.0, kWhite);
  EXPECT_EQ(ortho.at(14, 20), kWhite);
  EXPECT_NE(ortho.at(15, 20), kWhite);
  EXPECT_NE(ortho.at(24, 24), kWhite);
  EXPECT_EQ(ortho.at(25, 24), kWhite);
  // Flat shading of a lit face: darker than the colour, brighter than the ambient third.
  const Rgb face = ortho.at(20, 20);
  EXPECT_LE(face.r, kRed.r);
  EXPECT_GT(face.r, 0.35 * kRed.r);

  // Shifted by a third of a unit (not on the pixel grid): [18.333, 28.333] × [11.667, 21.667].
  Scene shifted = scene;
  shifted.meshes[0].placement = Eigen::Translation3d(1.0 / 3.0, 0.0, 1.0 / 3.0);
  expect_rectangle(render(shifted, front_camera(), 40, 40, plain), 20.0 - 10.0 / 6.0,
                   20.0 + 50.0 / 6.0, 20.0 - 50.0 / 6.0, 20.0 + 10.0 / 6.0, kWhite);

  // Perspective (slope 0.25, eye 4.5 from the front face): x = 20 + 20·x / (4.5·0.25).
  const double half = 20.0 * 0.5 / (4.5 * 0.25);
  expect_rectangle(render(scene, front_camera(Projection::perspective), 40, 40, plain), 20.0 - half,
                   20.0 + half, 20.0 - half, 20.0 + half, kWhite);
}

TEST(Raster, OutlineDarkensTheBorderInsideTheSilhouette) {
  const TriangleMesh cube = box_mesh(Vec3::Constant(-0.5), Vec3::Constant(0.5));
  Scene scene;
  scene.meshes.push_back({&cube, Eigen::Isometry3d::Identity(), kRed});
  const Image image = render(scene, front_camera(), 40, 40);
  // Nothing outside the face changes; its border pixels are darker than its middle.
  expect_rectangle(image, 15.0, 25.0, 15.0, 25.0, kWhite, /*uniform=*/false);
  EXPECT_LT(image.at(15, 20).r, image.at(20, 20).r);
  EXPECT_LT(image.at(20, 24).r, image.at(20, 20).r);
  EXPECT_EQ(image.at(17, 20), image.at(20, 20));
}

TEST(Raster, NearerSurfaceWinsWhateverTheDrawingOrder) {
  const TriangleMesh near_quad = quad_mesh(-1.0, 0.5, -1.0);
  const TriangleMesh far_quad = quad_mesh(-0.5, 1.0, 1.0);
  const MeshItem a{&near_quad, Eigen::Isometry3d::Identity(), kRed};
  const MeshItem b{&far_quad, Eigen::Isometry3d::Identity(), kBlue};
  for (Projection projection : {Projection::orthographic, Projection::perspective}) {
    Scene near_first, far_first;
    near_first.meshes = {a, b};
    far_first.meshes = {b, a};
    const Image image = render(near_first, front_camera(projection), 40, 40);
    EXPECT_EQ(image.pixels, render(far_first, front_camera(projection), 40, 40).pixels);
    // The middle is in both squares and shows the near (red) one; blue shows beside it.
    EXPECT_GT(image.at(20, 20).r, image.at(20, 20).b);
    int blue = 0;
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 40; ++x) blue += image.at(x, y).b > image.at(x, y).r ? 1 : 0;
    }
    EXPECT_GT(blue, 20);
  }
}

TEST(Raster, GeometryBehindThePerspectiveCameraIsNotDrawn) {
  const TriangleMesh behind = quad_mesh(-1.0, 1.0, -6.0);
  // A beam beside the eye, from behind it to 7 in front: its far end shows at x = 20 + 24 / 7
  // and it runs out of the picture on the right; nothing of it wraps around to the left.
  const TriangleMesh crossing = box_mesh(Vec3(0.3, -8.0, -0.2), Vec3(0.7, 2.0, 0.2));
  Scene scene;
  scene.meshes.push_back({&behind, Eigen::Isometry3d::Identity(), kRed});
  const Image empty = render(scene, front_camera(Projection::perspective), 40, 40);
  EXPECT_EQ(std::count(empty.pixels.begin(), empty.pixels.end(), 255),
            static_cast<std::ptrdiff_t>(empty.pixels.size()));
  scene.meshes = {{&crossing, Eigen::Isometry3d::Identity(), kBlue}};
  const Image cut = render(scene, front_camera(Projection::perspective), 40, 40);
  EXPECT_NE(cut.at(25, 20), kWhite);
  EXPECT_NE(cut.at(39, 20), kWhite);
  EXPECT_EQ(cut.at(22, 20), kWhite);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 20; ++x) EXPECT_EQ(cut.at(x, y), kWhite) << x << ", " << y;
  }
}

TEST(Raster, PolylineCoversItsWidthAndRoundEnds) {
  Scene scene;
  scene.lines.push_back({{Vec3(-1, 0, 0), Vec3(1, 0, 0)}, kBlack, 2.0});
  const Image image = render(scene, front_camera(), 40, 40);
  // From (10, 20) to (30, 20), radius 1: rows 19 and 20 entirely, ends rounded.
  for (int x = 0; x < 40; ++x) {
    for (int y = 0; y < 40; ++y) {
      const bool full = x >= 10 && x < 30 && (y == 19 || y == 20);
      const bool none = y < 19 || y > 20 || x < 9 || x > 30;
      if (full) {
        EXPECT_EQ(image.at(x, y), kBlack) << x << ", " << y;
      }
      if (none) {
        EXPECT_EQ(image.at(x, y), kWhite) << x << ", " << y;
      }
    }
  }
  EXPECT_NE(image.at(9, 19), kWhite);  // the round cap reaches a third of a pixel out
  EXPECT_NE(image.at(9, 19), kBlack);
}

TEST(Raster, ArrowHeadEndsAtTheLastPoint) {
  Scene scene;
  scene.lines.push_back({{Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)}, kBlack, 2.0, true});
  const Image image = render(scene, front_camera(), 40, 40);
  // Head: 4·2 + 4 = 12 pixels long, from x = 18 to the tip at 30, half as wide as 0.45 of that
  // at its base: at x = 24 it reaches 2.7 pixels from the axis (rows 18 and 21 covered).
  EXPECT_EQ(image.at(24, 18), kBlack);
  EXPECT_EQ(image.at(24, 21), kBlack);
  EXPECT_EQ(image.at(12, 18), kWhite);  // the line itself is 2 pixels wide
  EXPECT_NE(image.at(19, 16), kWhite);  // near the base: 5.4 · 11/12 pixels wide
  for (int y = 0; y < 40; ++y) EXPECT_EQ(image.at(30, y), kWhite) << y;  // nothing past the tip
}

TEST(Raster, LinesAreDepthTestedWithABias) {
  const TriangleMesh wall = quad_mesh(-2.0, 2.0, 0.0);
  Scene scene;
  scene.meshes.push_back({&wall, Eigen::Isometry3d::Identity(), kBlue});
  RenderOptions plain;
  plain.edges = false;
  const Rgb wall_colour = render(scene, front_camera(), 40, 40, plain).at(5, 5);
  // On the wall (same depth): visible. Behind it: hidden, or blended when asked to show through.
  scene.lines = {{{Vec3(-1, 0, 0), Vec3(1, 0, 0)}, kBlack, 2.0},
                 {{Vec3(-1, 1, 1), Vec3(1, 1, 1)}, kBlack, 2.0},
                 {{Vec3(-1, 1, -1), Vec3(1, 1, -1)}, kRed, 2.0, false, 0.5}};
  const Image image = render(scene, front_camera(), 40, 40, plain);
  EXPECT_EQ(image.at(20, 20), kBlack);
  EXPECT_EQ(image.at(20, 10), wall_colour);
  const Rgb through = image.at(20, 30);
  EXPECT_NEAR(through.r, (wall_colour.r + kRed.r) / 2.0, 1.0);
  EXPECT_NEAR(through.b, (wall_colour.b + kRed.b) / 2.0, 1.0);
}

TEST(Raster, HighlightedMeshGetsARimWhereItBordersOthers) {
  const TriangleMesh back_wall = quad_mesh(-2.0, 2.0, 1.0);
  const TriangleMesh front_quad = quad_mesh(-1.0, 1.0, 0.0);  // pixels [10, 30)
  Scene scene;
  scene.meshes.push_back({&back_wall, Eigen::Isometry3d::Identity(), kBlue});
  scene.meshes.push_back({&front_quad, Eigen::Isometry3d::Identity(), kRed, true});
  RenderOptions options;
  options.edges = false;
  options.rim_width = 2.0;
  const Image image = render(scene, front_camera(), 40, 40, options);
  EXPECT_EQ(image.at(10, 20), scene.highlight);
  EXPECT_EQ(image.at(11, 20), scene.highlight);
  EXPECT_EQ(image.at(29, 25), scene.highlight);
  EXPECT_NE(image.at(12, 20), scene.highlight);  // two pixels wide, inside the outline
  EXPECT_EQ(image.at(12, 20), image.at(20, 20));
  EXPECT_NE(image.at(9, 20), scene.highlight);
}

TEST(Raster, FadeBlendsTowardsTheBackground) {
  const TriangleMesh quad = quad_mesh(-1.0, 1.0, 0.0);
  Scene scene;
  scene.meshes.push_back({&quad, Eigen::Isometry3d::Identity(), kBlack});
  RenderOptions plain;
  plain.edges = false;
  scene.meshes[0].fade = 0.5;
  const Rgb faded = render(scene, front_camera(), 40, 40, plain).at(20, 20);
  EXPECT_NEAR(faded.r, 127.5, 0.5);
  scene.meshes[0].fade = 1.0;
  EXPECT_EQ(render(scene, front_camera(), 40, 40, plain).at(20, 20), kWhite);
}

// The 8 corners of the box, projected.
std::vector<Projected> corners(const Camera& camera, const Box3& box, int w, int h) {
  std::vector<Projected> out;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p((k & 1) ? box.hi.x() : box.lo.x(), (k & 2) ? box.hi.y() : box.lo.y(),
                 (k & 4) ? box.hi.z() : box.lo.z());
    out.push_back(project(camera, w, h, p));
  }
  return out;
}

TEST(FitCamera, KeepsEveryCornerInsideTheImageWithTheMargin) {
  const std::vector<Box3> boxes = {{Vec3(0, 0, 0), Vec3(1, 1, 1)},
                                   {Vec3(-50, -5, 10), Vec3(150, 5, 12)},
                                   {Vec3(3, -200, -1), Vec3(4, 300, 1)},
                                   {Vec3(0, 0, 0), Vec3(0, 2, 7)}};
  const std::vector<grasp::ViewFrame> frames = {
      {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()},    // z up
      {Vec3::UnitX(), -Vec3::UnitZ(), Vec3::UnitY()}};  // y up (glTF)
  const std::vector<std::pair<int, int>> sizes = {{800, 600}, {300, 500}, {64, 64}};
  const double margin = 0.05, limit = 1.0 / (1.0 + 2.0 * margin);
  for (const Box3& box : boxes) {
    for (const grasp::ViewFrame& frame : frames) {
      for (View view :
           {View::iso, View::front, View::back, View::left, View::right, View::top, View::bottom}) {
        for (Projection projection : {Projection::perspective, Projection::orthographic}) {
          for (const auto& [w, h] : sizes) {
            const Camera camera = fit_camera(box, view, frame, w, h, projection, margin);
            double widest = 0.0;
            for (const Projected& p : corners(camera, box, w, h)) {
              ASSERT_TRUE(p.visible);
              const double nx = std::abs(p.x - 0.5 * w) / (0.5 * w);
              const double ny = std::abs(p.y - 0.5 * h) / (0.5 * h);
              EXPECT_LE(nx, limit + 1e-9) << to_string(view) << " " << w << "x" << h;
              EXPECT_LE(ny, limit + 1e-9) << to_string(view) << " " << w << "x" << h;
              widest = std::max({widest, nx, ny});
            }
            EXPECT_NEAR(widest, limit, 1e-9) << "the fit is tight: " << to_string(view);
          }
        }
      }
    }
  }
}

TEST(FitCamera, CentresScatteredPointsOnTheTighterAxis) {
  // Points of an L far from the origin: the view centres on them, not on their box's centre.
  std::vector<Vec3> points;
  for (int i = 0; i <= 20; ++i) {
    points.emplace_back(100.0 + i, 40.0, 7.0);
    points.emplace_back(100.0, 40.0 + 2 * i, 7.0 + 0.5 * i);
  }
  const grasp::ViewFrame z_up{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  const double limit = 1.0 / 1.1;
  for (View view : {View::iso, View::front, View::left, View::top, View::bottom}) {
    for (Projection projection : {Projection::perspective, Projection::orthographic}) {
      const int w = 400, h = 300;
      const Camera camera = fit_camera(points, view, z_up, w, h, projection);
      double xlo = 1.0, xhi = -1.0, ylo = 1.0, yhi = -1.0;
      for (const Vec3& p : points) {
        const Projected q = project(camera, w, h, p);
        ASSERT_TRUE(q.visible);
        xlo = std::min(xlo, (q.x - 0.5 * w) / (0.5 * w)),
        xhi = std::max(xhi, (q.x - 0.5 * w) / (0.5 * w));
        ylo = std::min(ylo, (q.y - 0.5 * h) / (0.5 * h)),
        yhi = std::max(yhi, (q.y - 0.5 * h) / (0.5 * h));
      }
      EXPECT_GE(xlo, -limit - 1e-9);
      EXPECT_LE(xhi, limit + 1e-9);
      EXPECT_GE(ylo, -limit - 1e-9);
      EXPECT_LE(yhi, limit + 1e-9);
      const bool x_tight = std::abs(xlo + limit) < 1e-9 && std::abs(xhi - limit) < 1e-9;
      const bool y_tight = std::abs(ylo + limit) < 1e-9 && std::abs(yhi - limit) < 1e-9;
      EXPECT_TRUE(x_tight || y_tight)
          << to_string(view) << ": x " << xlo << ".." << xhi << ", y " << ylo << ".." << yhi;
    }
  }
}

TEST(FitCamera, ViewsLookFromTheNamedSide) {
  const grasp::ViewFrame z_up{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  const Box3 box{Vec3::Constant(-1.0), Vec3::Constant(1.0)};
  auto eye_dir = [&](View v) {
    const Camera c = fit_camera(box, v, z_up, 100, 100);
    return Vec3((c.eye - c.target).normalized());
  };
  EXPECT_TRUE(eye_dir(View::front).isApprox(-Vec3::UnitY()));
  EXPECT_TRUE(eye_dir(View::back).isApprox(Vec3::UnitY()));
  EXPECT_TRUE(eye_dir(View::left).isApprox(-Vec3::UnitX()));
  EXPECT_TRUE(eye_dir(View::right).isApprox(Vec3::UnitX()));
  EXPECT_TRUE(eye_dir(View::top).isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(eye_dir(View::bottom).isApprox(-Vec3::UnitZ()));
  EXPECT_TRUE(eye_dir(View::iso).isApprox(Vec3(1, -1, 1).normalized()));
  // Image directions: right is +x from the front and from above; above, the back is at the top;
  // below, the front is (a drawing's views, unfolded about the right axis).
  auto image_of = [&](View v, const Vec3& p) {
    return project(fit_camera(box, v, z_up, 100, 100), 100, 100, p);
  };
  EXPECT_GT(image_of(View::front, Vec3::UnitX()).x, 50.0);
  EXPECT_LT(image_of(View::front, Vec3::UnitZ()).y, 50.0);
  EXPECT_GT(image_of(View::top, Vec3::UnitX()).x, 50.0);
  EXPECT_LT(image_of(View::top, Vec3::UnitY()).y, 50.0);
  EXPECT_GT(image_of(View::bottom, Vec3::UnitX()).x, 50.0);
  EXPECT_LT(image_of(View::bottom, -Vec3::UnitY()).y, 50.0);
  EXPECT_GT(image_of(View::left, -Vec3::UnitY()).x, 50.0);  // from the left, the front is right
  EXPECT_GT(image_of(View::iso, Vec3(1, 1, 0)).x, 50.0);
}

TEST(View, NamesRoundTrip) {
  for (View v :
       {View::iso, View::front, View::back, View::left, View::right, View::top, View::bottom})
    EXPECT_EQ(parse_view(to_string(v)), v);
  EXPECT_THROW((void)parse_view("sideways"), grasp::Error);
}

TEST(Palette, TwelveDistinctColoursCycling) {
  std::set<std::tuple<int, int, int>> seen;
  for (int i = 0; i < 12; ++i) {
    const Rgb c = part_colour(i);
    seen.insert({c.r, c.g, c.b});
    EXPECT_EQ(part_colour(i + 12), c);
    EXPECT_NE(c, kHighlightColour);
  }
  EXPECT_EQ(seen.size(), 12U);
  EXPECT_EQ(part_colour(-1), part_colour(11));
}

TEST(Raster, RefusesSizesOutOfRange) {
  Scene scene;
  EXPECT_THROW((void)render(scene, front_camera(), 0, 10), grasp::Error);
  EXPECT_THROW((void)render(scene, front_camera(), 5000, 10), grasp::Error);
  RenderOptions options;
  options.supersample = 0;
  EXPECT_THROW((void)render(scene, front_camera(), 10, 10, options), grasp::Error);
  const Image image = render(scene, front_camera(), 7, 5);
  EXPECT_EQ(image.width, 7);
  EXPECT_EQ(image.height, 5);
  EXPECT_EQ(image.pixels.size(), 7U * 5U * 3U);
}

}  // namespace
