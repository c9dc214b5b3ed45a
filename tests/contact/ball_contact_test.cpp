// A ball against curved faces (src/contact/revolution.cpp): positive and negative cases in the
// manner of the thesis' fig. A.3 — the exact surfaces touch, or they do not although their boxes,
// axes or radii suggest it. Expectations come from the numbers of each model, worked out below.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "contact/contact_test_util.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/motion/local_freedom.h"
#include "support/files.h"
#include "support/solids.h"

namespace grasp {
namespace {

// Parts given as .grasp.json shapes, loaded through OpenCASCADE so the faces are exact.
Assembly load(const std::string& parts_json) {
  const test::TempDir dir("grasp_ball_contact");
  const std::string file =
      dir.file("m.grasp.json", R"({"name": "m", "units": "mm", "parts": [)" + parts_json + "]}");
  return load_assembly(file).assembly;
}

const Contact* curved(const ConnectionGraph& g, int i, int j) {
  const Link* l = g.find(i, j);
  if (l == nullptr) return nullptr;
  for (const Contact& c : l->contacts)
    if (c.type == ContactType::curved) return &c;
  return nullptr;
}

ContactOptions no_clearance() {
  ContactOptions o;
  o.clearance = 0.0;
  return o;
}

PartSet just(int n, int i) { return PartSet::of(n, {i}); }

const std::string kBall5 = R"({"name": "ball", "shape": {"type": "sphere", "radius": 5,
                              "translation": [0, 0, 10]}})";

// A 40 × 40 × 20 block (z 0..20) with a through bore of radius 5 on the z axis; a ball of radius
// 5 centred on the axis at z = 10 touches the bore along its equator: a ring of 24 samples, every
// normal (the bore's outward normal, towards the axis) horizontal. The ball may slide along the
// axis both ways and nowhere else: a line.
TEST(BallContact, BallInABoreOfItsRadiusTouchesAlongARing) {
  const Assembly a = load(R"({"name": "block", "shape": {"type": "difference", "of": [
      {"type": "box", "size": [40, 40, 20], "translation": [-20, -20, 0]},
      {"type": "cylinder", "radius": 5, "height": 20}]}}, )" +
                          kBall5);
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->surfaces[0], SurfaceType::cylinder);
  EXPECT_EQ(c->surfaces[1], SurfaceType::sphere);
  ASSERT_EQ(c->points.size(), 24u);
  for (std::size_t i = 0; i < c->points.size(); ++i) {
    const Vec3& p = c->points[i];
    EXPECT_NEAR(p.z(), 10.0, 1e-9);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 5.0, 1e-9);
    // The block's outward normal at the bore points to the axis.
    EXPECT_NEAR(c->normals[i].dot(Vec3(-p.x(), -p.y(), 0).normalized()), 1.0, 1e-9);
  }
  const TranslationCone t = translational_freedom(g, just(2, 1));
  EXPECT_EQ(t.kind, TranslationCone::Kind::line) << to_string(t.kind);
  EXPECT_TRUE(t.contains({0, 0, 1}));
  EXPECT_TRUE(t.contains({0, 0, -1}));
  EXPECT_FALSE(t.contains({1, 0, 0}));
}

// The same ball 2 above the block's top (centre at z = 22): its equator is above the bore and the
// bore's rim is √(5² + 2²) ≈ 5.39 from its centre. The radii and the axis agree, the faces do not
// meet: no contact (the analogue of fig. A.3a).
TEST(BallContact, BallAboveTheBoreDoesNotTouchIt) {
  const Assembly a = load(R"({"name": "block", "shape": {"type": "difference", "of": [
      {"type": "box", "size": [40, 40, 20], "translation": [-20, -20, 0]},
      {"type": "cylinder", "radius": 5, "height": 20}]}},
      {"name": "ball", "shape": {"type": "sphere", "radius": 5, "translation": [0, 0, 22]}})");
  const ConnectionGraph g = complete_assembly(a, no_clearance());
  EXPECT_EQ(curved(g, 0, 1), nullptr);
}

// A ball of radius 4 in the same bore, off the axis by 1 (centre (1, 0, 10)): it touches the
// wall at the one point (5, 0, 10), normal (−1, 0, 0). A ball of radius 3.9 there touches nothing.
TEST(BallContact, SmallerBallAgainstTheBoreWallTouchesAtAPoint) {
  const std::string block = R"({"name": "block", "shape": {"type": "difference", "of": [
      {"type": "box", "size": [40, 40, 20], "translation": [-20, -20, 0]},
      {"type": "cylinder", "radius": 5, "height": 20}]}}, )";
  const Assembly a = load(block + R"({"name": "ball", "shape": {"type": "sphere", "radius": 4,
                                      "translation": [1, 0, 10]}})");
  const ConnectionGraph g = complete_assembly(a, no_clearance());
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->points.size(), 1u);
  EXPECT_LT((c->points[0] - Vec3(5, 0, 10)).norm(), 1e-9);
  EXPECT_LT((c->normals[0] - Vec3(-1, 0, 0)).norm(), 1e-9);
  const Assembly b = load(block + R"({"name": "ball", "shape": {"type": "sphere", "radius": 3.9,
                                      "translation": [1, 0, 10]}})");
  EXPECT_EQ(curved(complete_assembly(b, no_clearance()), 0, 1), nullptr);
}

// A 45° conical seat: a block (z 0..20) minus a cone from radius 0 at z = 10 to radius 10 at
// z = 20 (apex on the axis at z = 10). A ball of radius 5 on the axis touches the seat where its
// distance to the generator is 5: centre at z = 10 + 5√2, contact ring of radius 5·cos 45° =
// 3.54 at z = 10 + 5√2 − 5 sin 45° = 10 + 2.5√2. The seat's normals point up and in at 45°, so
// the ball may leave within the 45° cone about +z (24 facets of it): up yes, sideways no.
TEST(BallContact, BallInAConicalSeatTouchesAlongARing) {
  const double zc = 10.0 + 5.0 * std::sqrt(2.0);
  const Assembly a = load(R"({"name": "block", "shape": {"type": "difference", "of": [
      {"type": "box", "size": [40, 40, 20], "translation": [-20, -20, 0]},
      {"type": "cone", "radius1": 0, "radius2": 10, "height": 10, "translation": [0, 0, 10]}]}},
      {"name": "ball", "shape": {"type": "sphere", "radius": 5, "translation": [0, 0, )" +
                          std::to_string(zc) + "]}}");
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->surfaces[0], SurfaceType::cone);
  ASSERT_EQ(c->points.size(), 24u);
  for (const Vec3& p : c->points) {
    EXPECT_NEAR(p.z(), 10.0 + 2.5 * std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 2.5 * std::sqrt(2.0), 1e-6);
  }
  const TranslationCone t = translational_freedom(g, just(2, 1));
  EXPECT_EQ(t.kind, TranslationCone::Kind::pointed) << to_string(t.kind);
  EXPECT_TRUE(t.contains({0, 0, 1}));
  EXPECT_TRUE(t.contains(Vec3(0.5, 0, 1).normalized()));
  EXPECT_FALSE(t.contains({1, 0, 0}));
  EXPECT_FALSE(t.contains({0, 0, -1}));
}

// An inner race: the ring 10 ≤ r ≤ 14, |z| ≤ 4, minus a torus of centre-circle radius 16 and
// tube radius 3 (a groove 1 deep in the ring's outer face). A ball of radius 3 centred on the
// groove's centre circle at (16, 0, 0) lies in the groove conformally: it touches the arc of the
// tube circle inside the ring, 16 + 3 cos φ ≤ 14, i.e. φ from 131.8° to 228.2° — samples at
// 135°, 150°, …, 225°: 7 points, each normal pointing at the ball's centre. The ball may leave
// outwards (+x) and roll along the groove (±y, first order), not move along the axis or inwards.
TEST(BallContact, BallInAConformalGrooveTouchesAlongAnArc) {
  const Assembly a = load(R"({"name": "race", "shape": {"type": "difference", "of": [
      {"type": "revolve", "points": [[10, -4], [14, -4], [14, 4], [10, 4]]},
      {"type": "torus", "major_radius": 16, "minor_radius": 3}]}},
      {"name": "ball", "shape": {"type": "sphere", "radius": 3, "translation": [16, 0, 0]}})");
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->surfaces[0], SurfaceType::torus);
  ASSERT_EQ(c->points.size(), 7u);
  for (std::size_t i = 0; i < c->points.size(); ++i) {
    EXPECT_NEAR((c->points[i] - Vec3(16, 0, 0)).norm(), 3.0, 1e-9);
    EXPECT_LE(c->points[i].x(), 14.0 + 1e-9);
    EXPECT_NEAR(c->normals[i].dot((Vec3(16, 0, 0) - c->points[i]).normalized()), 1.0, 1e-9);
  }
  const TranslationCone t = translational_freedom(g, just(2, 1));
  EXPECT_TRUE(t.contains({1, 0, 0}));
  EXPECT_TRUE(t.contains({0, 1, 0}));
  EXPECT_FALSE(t.contains({0, 0, 1}));
  EXPECT_FALSE(t.contains({0, 0, -1}));
  EXPECT_FALSE(t.contains({-1, 0, 0}));
}

// The same race with a ball of radius 2.5 at (15.5, 0, 0): not conformal; its centre is 0.5 =
// 3 − 2.5 from the tube's centre (16, 0, 0), so it touches the groove at the one point where the
// line from the tube's centre through the ball's meets the tube: (13, 0, 0), normal +x. A ball of
// radius 2.5 centred at (16, 0, 0) touches nothing (0.5 from the groove all round).
// Mesh-only parts: a faceted inner ring (make_grooved_ring: groove of centre circle 16 and tube
// 3 about z, 48 × 8 facets, fitted exactly) and a UV ball centred on the groove's centre circle
// at (16, 0, 0) whose vertices alternate between radii 3 − δ/2 + δ and 3 − δ/2 − δ (δ = 0.001,
// under a tenth of its chord height 3 (1 − cos(π/16)) ≈ 0.058): fitted radius 3 − δ/2, fit error
// δ. The radii differ by δ/2 = 5e-4, more than the length tolerance (1e-6 of the diagonal, about
// 4e-5) but within it plus the fit error: the ball sits in the groove conformally and touches it
// at the 7 samples every 15° of φ in [131.8°, 228.2°], as in the exact bearing. With the fit
// error cleared the radii are too far apart, and the ball touches nothing.
TEST(BallContact, FittedBallInAFittedGrooveIsComparedWithinTheFitErrors) {
  const double delta = 1e-3;
  Part ring = test::make_grooved_ring(48, 8, Vec3::Zero(), Vec3::UnitZ());
  Part ball = test::make_ball("ball", Vec3(16, 0, 0), 3.0, 16, /*analytic=*/false);
  for (std::size_t i = 0; i < ball.mesh.vertices.size(); ++i) {
    Vec3& v = ball.mesh.vertices[i];
    const Vec3 dir = (v - Vec3(16, 0, 0)).normalized();
    v = Vec3(16, 0, 0) + (3.0 - 0.5 * delta + (i % 2 == 0 ? delta : -delta)) * dir;
  }
  ball = test::as_mesh(std::move(ball));
  const double tol = 1e-6 * test::make_assembly({ring, ball}).bounding_box().diagonal();
  ASSERT_EQ(fit_curved_faces(ring, tol), 4);
  ASSERT_EQ(fit_curved_faces(ball, tol), 1);
  ASSERT_EQ(ball.faces.size(), 1u);
  const auto* s = std::get_if<SphericalSurface>(&ball.faces[0].surface);
  ASSERT_NE(s, nullptr);
  EXPECT_NEAR(s->radius, 3.0 - 0.5 * delta, 0.1 * delta);
  EXPECT_NEAR(ball.faces[0].fit_error, delta, 0.1 * delta);
  const ConnectionGraph g = test::graph_of({ring, ball});
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->surfaces[0], SurfaceType::torus);
  EXPECT_EQ(c->surfaces[1], SurfaceType::sphere);
  ASSERT_EQ(c->points.size(), 7u);
  for (const Vec3& p : c->points) EXPECT_NEAR((p - Vec3(16, 0, 0)).norm(), 3.0, delta);
  for (AnalyticFace& f : ball.faces) f.fit_error = 0.0;
  EXPECT_EQ(curved(test::graph_of({ring, ball}), 0, 1), nullptr);
}

TEST(BallContact, SmallerBallInTheGrooveTouchesAtItsBottom) {
  const std::string race = R"({"name": "race", "shape": {"type": "difference", "of": [
      {"type": "revolve", "points": [[10, -4], [14, -4], [14, 4], [10, 4]]},
      {"type": "torus", "major_radius": 16, "minor_radius": 3}]}}, )";
  const Assembly a = load(race + R"({"name": "ball", "shape": {"type": "sphere", "radius": 2.5,
                                     "translation": [15.5, 0, 0]}})");
  const ConnectionGraph g = complete_assembly(a, no_clearance());
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->points.size(), 1u);
  EXPECT_LT((c->points[0] - Vec3(13, 0, 0)).norm(), 1e-9);
  EXPECT_LT((c->normals[0] - Vec3(1, 0, 0)).norm(), 1e-9);
  const Assembly b = load(race + R"({"name": "ball", "shape": {"type": "sphere", "radius": 2.5,
                                     "translation": [16, 0, 0]}})");
  EXPECT_EQ(curved(complete_assembly(b, no_clearance()), 0, 1), nullptr);
}

// Two balls of radius 5 and 3 with centres 8 apart touch at one point on the line of centres;
// 8.1 apart they do not.
TEST(BallContact, TwoBallsTouchAtOnePoint) {
  const Assembly a = load(R"({"name": "big", "shape": {"type": "sphere", "radius": 5}},
      {"name": "small", "shape": {"type": "sphere", "radius": 3, "translation": [0, 8, 0]}})");
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->points.size(), 1u);
  EXPECT_LT((c->points[0] - Vec3(0, 5, 0)).norm(), 1e-9);
  EXPECT_LT((c->normals[0] - Vec3(0, 1, 0)).norm(), 1e-9);  // the big ball's outward normal
  const Assembly b = load(R"({"name": "big", "shape": {"type": "sphere", "radius": 5}},
      {"name": "small", "shape": {"type": "sphere", "radius": 3, "translation": [0, 8.1, 0]}})");
  EXPECT_EQ(curved(complete_assembly(b, no_clearance()), 0, 1), nullptr);
}

// A ball of radius 5 sunk to its centre in a hemispherical socket of radius 5 cut into a block's
// top face (z 0..10, socket centre (0, 0, 10)): the socket's whole face touches; its samples'
// normals point at the centre, from every direction of the lower hemisphere, so the ball may
// leave only upwards — straight up, or tilted up to the socket's rim (the horizontal). A socket
// of radius 5.1 about the same centre does not touch the ball.
TEST(BallContact, BallInASocketOfItsRadiusTouchesTheWholeFace) {
  const auto model = [](double socket) {
    return load(R"({"name": "block", "shape": {"type": "difference", "of": [
        {"type": "box", "size": [40, 40, 10], "translation": [-20, -20, 0]},
        {"type": "sphere", "radius": )" +
                std::to_string(socket) +
                R"(, "translation": [0, 0, 10]}]}},
        {"name": "ball", "shape": {"type": "sphere", "radius": 5, "translation": [0, 0, 10]}})");
  };
  const Assembly a = model(5.0);
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved(g, 0, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->points.size(), 24u);
  for (std::size_t i = 0; i < c->points.size(); ++i) {
    EXPECT_NEAR((c->points[i] - Vec3(0, 0, 10)).norm(), 5.0, 1e-9);
    EXPECT_LE(c->points[i].z(), 10.0 + 1e-6);
  }
  const TranslationCone t = translational_freedom(g, just(2, 1));
  EXPECT_TRUE(t.contains({0, 0, 1}));
  EXPECT_FALSE(t.contains({0, 0, -1}));
  EXPECT_FALSE(t.contains(Vec3(1, 0, -0.2).normalized()));
  EXPECT_EQ(curved(complete_assembly(model(5.1), no_clearance()), 0, 1), nullptr);
}

// ---- Coaxial surfaces of revolution (coaxial_contact) ----------------------------------------

const Contact* curved_of(const ConnectionGraph& g) { return curved(g, 0, 1); }

// An O-ring (torus: centre circle 10, tube 2) lying on a plate's top face z = 0 with its centre at
// z = 2: they touch along the circle of radius 10 in z = 0, the plate's normal +z everywhere; the
// ring may rise and slide on the plate: a half-space. Centred at z = 2.1 it floats: no contact.
TEST(CoaxialContact, ORingOnAPlateTouchesAlongItsCentreCircle) {
  const auto model = [](double z) {
    return load(R"({"name": "plate", "shape": {"type": "box", "size": [40, 40, 5],
        "translation": [-20, -20, -5]}},
        {"name": "ring", "shape": {"type": "torus", "major_radius": 10, "minor_radius": 2,
        "translation": [0, 0, )" +
                std::to_string(z) + "]}}");
  };
  const Assembly a = model(2.0);
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved_of(g);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->surfaces[0], SurfaceType::plane);
  EXPECT_EQ(c->surfaces[1], SurfaceType::torus);
  ASSERT_EQ(c->points.size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_NEAR(c->points[i].z(), 0.0, 1e-9);
    EXPECT_NEAR(std::hypot(c->points[i].x(), c->points[i].y()), 10.0, 1e-9);
    EXPECT_LT((c->normals[i] - Vec3(0, 0, 1)).norm(), 1e-9);
  }
  const TranslationCone t = translational_freedom(g, just(2, 1));
  EXPECT_EQ(t.kind, TranslationCone::Kind::half_space) << to_string(t.kind);
  EXPECT_EQ(curved_of(complete_assembly(model(2.1), no_clearance())), nullptr);
}

// The O-ring in a bore of radius 12 = 10 + 2 (block z 0..20, ring centred at z = 10): the ring
// of contact at the ring's outer equator, the bore's normals pointing at the axis; the O-ring
// slides along the bore: a line. In a bore of 12.2 it touches nothing; on a shaft of radius
// 8 = 10 − 2 it touches the shaft along its inner equator, normals outwards.
TEST(CoaxialContact, ORingInABoreAndOnAShaft) {
  const auto bore = [](double r) {
    return load(R"({"name": "block", "shape": {"type": "difference", "of": [
        {"type": "box", "size": [40, 40, 20], "translation": [-20, -20, 0]},
        {"type": "cylinder", "radius": )" +
                std::to_string(r) + R"(, "height": 20}]}},
        {"name": "ring", "shape": {"type": "torus", "major_radius": 10, "minor_radius": 2,
        "translation": [0, 0, 10]}})");
  };
  const Assembly a = bore(12.0);
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved_of(g);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->points.size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    const Vec3& p = c->points[i];
    EXPECT_NEAR(p.z(), 10.0, 1e-9);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 12.0, 1e-9);
    EXPECT_NEAR(c->normals[i].dot(Vec3(-p.x(), -p.y(), 0).normalized()), 1.0, 1e-9);
  }
  const TranslationCone t = translational_freedom(g, just(2, 1));
  EXPECT_EQ(t.kind, TranslationCone::Kind::line) << to_string(t.kind);
  EXPECT_TRUE(t.contains({0, 0, 1}));
  EXPECT_EQ(curved_of(complete_assembly(bore(12.2), no_clearance())), nullptr);

  const Assembly s = load(R"({"name": "shaft", "shape": {"type": "cylinder", "radius": 8,
      "height": 20}},
      {"name": "ring", "shape": {"type": "torus", "major_radius": 10, "minor_radius": 2,
      "translation": [0, 0, 10]}})");
  const ConnectionGraph gs = complete_assembly(s);
  const Contact* on = curved_of(gs);
  ASSERT_NE(on, nullptr);
  ASSERT_EQ(on->points.size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    const Vec3& p = on->points[i];
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 8.0, 1e-9);
    EXPECT_NEAR(on->normals[i].dot(Vec3(p.x(), p.y(), 0).normalized()), 1.0, 1e-9);
  }
}

// A taper (cone from radius 5 at z = 0 to 10 at z = 10, half-angle atan ½) in a block of the same
// height with the same cone cut out: the faces coincide from t = 10 to t = 20 along the axis from
// the apex at z = −10; rings of contact at both ends. The seat's normals point up and in at the
// half-angle, so the plug leaves within the cone of half-angle atan ½ ≈ 26.6° about +z. A plug
// widening to 10.5 has another half-angle: no contact.
TEST(CoaxialContact, TaperInItsSeatTouchesAlongBothEndCircles) {
  const auto model = [](double top) {
    return load(R"({"name": "block", "shape": {"type": "difference", "of": [
        {"type": "box", "size": [40, 40, 10], "translation": [-20, -20, 0]},
        {"type": "cone", "radius1": 5, "radius2": 10, "height": 10}]}},
        {"name": "plug", "shape": {"type": "cone", "radius1": 5, "radius2": )" +
                std::to_string(top) + R"(, "height": 10}})");
  };
  const Assembly a = model(10.0);
  const ConnectionGraph g = complete_assembly(a);
  const Contact* c = curved_of(g);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->surfaces[0], SurfaceType::cone);
  ASSERT_EQ(c->points.size(), 48u);
  int bottom = 0, top = 0;
  for (const Vec3& p : c->points) {
    const double r = std::hypot(p.x(), p.y());
    if (std::abs(p.z()) < 1e-9 && std::abs(r - 5.0) < 1e-9) ++bottom;
    if (std::abs(p.z() - 10.0) < 1e-9 && std::abs(r - 10.0) < 1e-9) ++top;
  }
  EXPECT_EQ(bottom, 24);
  EXPECT_EQ(top, 24);
  const TranslationCone t = translational_freedom(g, just(2, 1));
  const double in = 20.0 * std::numbers::pi / 180.0, out = 35.0 * std::numbers::pi / 180.0;
  EXPECT_TRUE(t.contains({0, 0, 1}));
  EXPECT_TRUE(t.contains({std::sin(in), 0, std::cos(in)}));
  EXPECT_FALSE(t.contains({std::sin(out), 0, std::cos(out)}));
  EXPECT_FALSE(t.contains({0, 0, -1}));
  EXPECT_EQ(curved_of(complete_assembly(model(10.5), no_clearance())), nullptr);
}

}  // namespace
}  // namespace grasp
