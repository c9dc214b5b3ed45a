// The HTML report's page and data (report/html_report.h, docs/report.md): base64 against RFC 4648's
// test vectors, the 16-bit mesh grid within half a step of every vertex, the page's escaping, and
// the data the viewer reads on a planned box stack (steps, arcs and words checked by hand).
#include "grasp/report/html_report.h"

#include <gtest/gtest.h>

#include <string>

#include "grasp/contact/connection_graph.h"
#include "grasp/plan/planner.h"
#include "support/solids.h"

namespace grasp {
namespace {

std::string b64(const std::string& s) {
  return base64(reinterpret_cast<const unsigned char*>(s.data()), s.size());
}

TEST(HtmlReport, Base64MatchesRfc4648) {
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

Assembly stack() {
  Assembly a;
  a.name = "stack";
  a.parts.push_back(test::make_box("base", {0, 0, 0}, {4, 2, 1}));
  a.parts.push_back(test::make_box("cap", {1, 0.5, 1}, {3, 1.5, 2}));
  return a;
}

TEST(HtmlReport, QuantisedVerticesLieWithinHalfAStep) {
  const Assembly a = stack();
  const Quantisation q = report_quantisation(a);
  // The grid spans the assembly's box, 65535 steps per axis.
  EXPECT_DOUBLE_EQ(q.step.x(), 4.0 / 65535);
  EXPECT_DOUBLE_EQ(q.step.z(), 2.0 / 65535);
  for (const Part& p : a.parts) {
    const QuantisedMesh m = quantise_mesh(p.mesh, q);
    // A box's 8 corners stay 8 distinct vertices (the mesh may hold more before merging), and
    // every triangle survives.
    EXPECT_EQ(m.positions.size(), 24U);
    EXPECT_EQ(m.indices.size(), 3 * p.mesh.triangles.size());
    for (std::size_t t = 0; t < p.mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const Vec3 v = p.mesh.corner(static_cast<int>(t), k);
        const std::uint32_t i = m.indices[3 * t + k];
        for (int ax = 0; ax < 3; ++ax)
          EXPECT_LE(std::abs(q.origin[ax] + m.positions[3 * i + ax] * q.step[ax] - v[ax]),
                    0.5 * q.step[ax] + 1e-15);
      }
  }
}

TEST(HtmlReport, PlanDataHoldsTheStepsArcsAndWords) {
  Assembly a = stack();
  a.parts[1].name = "</script><b>cap";  // must not end the page's script element
  const ConnectionGraph graph = complete_assembly(a);
  PlanRequest request;
  request.separable.motions = MotionModel::translations;
  const PlanResult result = plan(a, graph, request);
  ASSERT_EQ(result.sequence.size(), 1U);
  PlanReportContext context;
  context.contacts = &graph;
  const auto d = plan_report_data(a, result, context, {"stack.json", "grasp plan stack.json", "v"},
                                  {"a warning"});
  EXPECT_EQ(d["kind"], "plan");
  EXPECT_EQ(d["parts"].size(), 2U);
  EXPECT_EQ(d["parts"][1]["index_bytes"], 2);
  // One step, the reverse of the sequence's one removal; its arc is the root's arc with the same
  // moving side.
  const auto& steps = d["animation"]["steps"];
  ASSERT_EQ(steps.size(), 1U);
  EXPECT_EQ(steps[0]["operation"], 0);
  EXPECT_EQ(steps[0]["moving"], nlohmann::ordered_json::array({result.sequence[0].moving.first()}));
  EXPECT_EQ(steps[0]["motion"]["type"], "translation");
  const int arc = steps[0]["arc"];
  ASSERT_GE(arc, 0);
  EXPECT_EQ(d["plan"]["graph"]["arcs"][arc]["node"], 0);
  EXPECT_EQ(d["plan"]["graph"]["arcs"][arc]["moving"], steps[0]["moving"]);
  EXPECT_EQ(d["arc_animation"].size(), d["plan"]["graph"]["arcs"].size());
  EXPECT_EQ(d["animation"]["first_step"], nlohmann::ordered_json::array({0, 0}));
  // The words of step 1 without their number.
  const std::string words = steps[0]["words"];
  EXPECT_EQ(words.rfind("Add ", 0), 0U) << words;
  EXPECT_NE(words.find("</script><b>cap"), std::string::npos) << words;
  EXPECT_EQ(d["warnings"], nlohmann::ordered_json::array({"a warning"}));

  const std::string page = report_html(d);
  // The data's "</" is written "<\/", so the only closing script tags are the page's own two.
  std::size_t closes = 0;
  for (std::size_t i = page.find("</script"); i != std::string::npos;
       i = page.find("</script", i + 1))
    ++closes;
  EXPECT_EQ(closes, 2U);
  EXPECT_NE(page.find("<\\/script><b>cap"), std::string::npos);
  EXPECT_NE(page.find("<title>stack — GRASP</title>"), std::string::npos);
}

}  // namespace
}  // namespace grasp
