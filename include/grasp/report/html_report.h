// The self-contained HTML report of `grasp plan --html` and `grasp contacts --html`
// (docs/report.md): one file holding the viewer's script and style (three.js bundled at build
// time, web/), the parts' meshes (quantised to 16 bits per coordinate on the assembly's box,
// vertices deduplicated, base64) and the data the viewer draws — the connection graph and plan
// JSON exactly as --json writes them, the animation of the chosen sequence (animation.h), the
// plan in words, warnings and inputs. Opens offline from file:// in any current browser.
//
//   grasp::HtmlInputs in{"data/assemblies/crate.grasp.json", "grasp plan … --html r.html",
//                        "grasp 0.1.0"};
//   std::string page = grasp::plan_html(assembly, result, context, in, warnings);
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"
#include "grasp/plan/planner.h"
#include "grasp/report/plan_report.h"

namespace grasp {

struct HtmlInputs {
  std::string file;     // the input file as given
  std::string command;  // the command line that made the report
  std::string version;  // "grasp 0.1.0"
};

// The viewer's data (docs/report.md "The report's data"): kind "plan".
[[nodiscard]] nlohmann::ordered_json plan_report_data(const Assembly& assembly,
                                                      const PlanResult& result,
                                                      const PlanReportContext& context,
                                                      const HtmlInputs& inputs,
                                                      const std::vector<std::string>& warnings);
// Kind "contacts": the parts and the connection graph only.
[[nodiscard]] nlohmann::ordered_json contacts_report_data(const Assembly& assembly,
                                                          const ConnectionGraph& graph,
                                                          const HtmlInputs& inputs,
                                                          const std::vector<std::string>& warnings);

// The page around the data: style, data, script.
[[nodiscard]] std::string report_html(const nlohmann::ordered_json& data);

// The meshes as the report stores them: all parts' vertices on one 16-bit grid over the
// assembly's box (position = origin + q * step), each part's vertices deduplicated after
// quantisation and triangles that collapse dropped. Exposed for tests.
struct QuantisedMesh {
  std::vector<std::uint16_t> positions;  // x, y, z per vertex
  std::vector<std::uint32_t> indices;    // three per triangle
};
struct Quantisation {
  Vec3 origin = Vec3::Zero();
  Vec3 step = Vec3::Ones();
};
[[nodiscard]] Quantisation report_quantisation(const Assembly& assembly);
[[nodiscard]] QuantisedMesh quantise_mesh(const TriangleMesh& mesh, const Quantisation& q);
// RFC 4648 base64 with padding.
[[nodiscard]] std::string base64(const unsigned char* data, std::size_t size);

}  // namespace grasp
