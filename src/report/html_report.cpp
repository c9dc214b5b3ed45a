#include "grasp/report/html_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "grasp/render/raster.h"
#include "grasp/report/animation.h"
#include "grasp/report/connection_graph_report.h"
#include "report/detail/numbers.h"
#include "report_assets.h"

namespace grasp {
namespace {

using nlohmann::ordered_json;
using report_detail::direction;
using report_detail::indices;
using report_detail::number;
using report_detail::vec;

std::string hex_colour(int index) {
  // The palette of the still images (docs/render.md, "Colours"): a part looks the same in both.
  const render::Rgb c = render::part_colour(index);
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for (const std::uint8_t v : {c.r, c.g, c.b}) {
    s += digits[v >> 4];
    s += digits[v & 15];
  }
  return s;
}

template <class T>
std::string base64_of(const std::vector<T>& v) {
  return base64(reinterpret_cast<const unsigned char*>(v.data()), v.size() * sizeof(T));
}

// Little-endian bytes of the values (the page reads them with DataView-free typed arrays, which
// are little-endian on every platform browsers run on; we write them explicitly).
template <class T>
std::vector<unsigned char> little_endian(const std::vector<T>& v) {
  std::vector<unsigned char> bytes;
  bytes.reserve(v.size() * sizeof(T));
  for (T x : v)
    for (std::size_t b = 0; b < sizeof(T); ++b)
      bytes.push_back(
          static_cast<unsigned char>((static_cast<std::uint64_t>(x) >> (8 * b)) & 255U));
  return bytes;
}

ordered_json part_json(const Part& part, int index, const Quantisation& q) {
  const QuantisedMesh m = quantise_mesh(part.mesh, q);
  ordered_json j;
  j["name"] = part.name;
  j["colour"] = hex_colour(index);
  j["vertices"] = m.positions.size() / 3;
  j["triangles"] = m.indices.size() / 3;
  const auto pos = little_endian(m.positions);
  j["positions"] = base64(pos.data(), pos.size());
  const bool small = m.positions.size() / 3 <= 65536;
  if (small) {
    std::vector<std::uint16_t> narrow(m.indices.begin(), m.indices.end());
    const auto idx = little_endian(narrow);
    j["indices"] = base64(idx.data(), idx.size());
  } else {
    const auto idx = little_endian(m.indices);
    j["indices"] = base64(idx.data(), idx.size());
  }
  j["index_bytes"] = small ? 2 : 4;
  return j;
}

ordered_json common_data(const Assembly& assembly, const char* kind, const HtmlInputs& inputs,
                         std::optional<UpAxis> up_choice) {
  const double scale = report_detail::output_scale(assembly);
  ordered_json d;
  d["format"] = "grasp-report/1";
  d["kind"] = kind;
  d["title"] = assembly.name;
  d["inputs"] = {{"file", inputs.file}, {"command", inputs.command}, {"version", inputs.version}};
  const UpAxis up = up_choice.value_or(assembly.up.value_or(UpAxis::plus_z));
  const ViewFrame f = view_frame(up);
  d["up"] = std::string(to_string(up));
  d["frame"] = {
      {"right", direction(f.right)}, {"back", direction(f.back)}, {"up", direction(f.up)}};
  Box3 box;
  for (const Part& p : assembly.parts)
    box.extend(p.mesh.vertices.empty() ? Box3{} : [&] {
      Box3 b;
      for (const Vec3& v : p.mesh.vertices) b.extend(v);
      return b;
    }());
  if (box.empty()) box.extend(Vec3::Zero());
  d["bbox"] = {{"min", vec(box.lo, scale)}, {"max", vec(box.hi, scale)}};
  const Quantisation q = report_quantisation(assembly);
  // The grid is written exactly (not tidied): positions are decoded from it.
  d["quantisation"] = {{"origin", {q.origin.x(), q.origin.y(), q.origin.z()}},
                       {"step", {q.step.x(), q.step.y(), q.step.z()}}};
  ordered_json parts = ordered_json::array();
  for (int i = 0; i < static_cast<int>(assembly.parts.size()); ++i)
    parts.push_back(part_json(assembly.parts[i], i, q));
  d["parts"] = std::move(parts);
  return d;
}

// How far the step travels, along what, and the point whose path is drawn (animation.h).
void add_travel(ordered_json& j, const AnimationStep& s, double scale) {
  j["travel"] = number(s.travel, scale);
  j["direction"] = direction(s.direction);
  j["marker"] = vec(s.marker, scale);
}

// The words split per step: "  N. text" lines are steps; the lines before a step that announce
// a subassembly or a turn are its notes.
struct StepWords {
  std::vector<std::string> words;
  std::vector<std::vector<std::string>> notes;
};
StepWords split_words(const std::string& text) {
  StepWords w;
  std::vector<std::string> pending;
  std::istringstream in(text);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {  // the header line
      first = false;
      continue;
    }
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos || start == 0) continue;  // summary lines are not indented
    line = line.substr(start);
    const std::size_t dot = line.find(". ");
    const bool numbered = dot != std::string::npos && dot > 0 &&
                          std::all_of(line.begin(), line.begin() + static_cast<long>(dot),
                                      [](char c) { return c >= '0' && c <= '9'; });
    if (numbered) {
      w.words.push_back(line.substr(dot + 2));
      w.notes.push_back(std::move(pending));
      pending.clear();
    } else {
      pending.push_back(line);
    }
  }
  return w;
}

}  // namespace

std::string base64(const unsigned char* data, std::size_t size) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const unsigned v = (data[i] << 16U) | (data[i + 1] << 8U) | data[i + 2];
    out += alphabet[(v >> 18U) & 63U];
    out += alphabet[(v >> 12U) & 63U];
    out += alphabet[(v >> 6U) & 63U];
    out += alphabet[v & 63U];
  }
  if (i < size) {
    const unsigned v = (data[i] << 16U) | (i + 1 < size ? data[i + 1] << 8U : 0U);
    out += alphabet[(v >> 18U) & 63U];
    out += alphabet[(v >> 12U) & 63U];
    out += i + 1 < size ? alphabet[(v >> 6U) & 63U] : '=';
    out += '=';
  }
  return out;
}

Quantisation report_quantisation(const Assembly& assembly) {
  Box3 box;
  for (const Part& p : assembly.parts)
    for (const Vec3& v : p.mesh.vertices) box.extend(v);
  Quantisation q;
  if (box.empty()) return q;
  q.origin = box.lo;
  const double floor_extent = std::max(box.diagonal(), 1.0) * 1e-12;
  for (int a = 0; a < 3; ++a) q.step[a] = std::max(box.hi[a] - box.lo[a], floor_extent) / 65535.0;
  return q;
}

QuantisedMesh quantise_mesh(const TriangleMesh& mesh, const Quantisation& q) {
  QuantisedMesh out;
  std::unordered_map<std::uint64_t, std::uint32_t> seen;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    std::array<std::uint16_t, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const double t = std::round((mesh.vertices[i][a] - q.origin[a]) / q.step[a]);
      c[a] = static_cast<std::uint16_t>(std::clamp(t, 0.0, 65535.0));
    }
    const std::uint64_t key = (static_cast<std::uint64_t>(c[0]) << 32U) |
                              (static_cast<std::uint64_t>(c[1]) << 16U) | c[2];
    auto [it, added] = seen.emplace(key, static_cast<std::uint32_t>(out.positions.size() / 3));
    if (added) out.positions.insert(out.positions.end(), c.begin(), c.end());
    remap[i] = it->second;
  }
  for (const auto& t : mesh.triangles) {
    const std::uint32_t a = remap[t[0]], b = remap[t[1]], c = remap[t[2]];
    if (a == b || b == c || a == c) continue;
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  return out;
}

ordered_json plan_report_data(const Assembly& assembly, const PlanResult& result,
                              const PlanReportContext& context, const HtmlInputs& inputs,
                              const std::vector<std::string>& warnings) {
  const double scale = report_detail::output_scale(assembly);
  ordered_json d = common_data(assembly, "plan", inputs, context.up);
  d["contacts"] =
      context.contacts ? connection_graph_json(assembly, *context.contacts) : ordered_json(nullptr);
  d["plan"] = plan_json(assembly, result, context);

  const AndOrGraph& g = result.graph;
  ordered_json arcs = ordered_json::array();
  for (int i = 0; i < g.arc_count(); ++i) {
    const AndArc& arc = g.arc(i);
    ordered_json j = ordered_json::object();
    add_travel(j, animate_operation(assembly, {g.node(arc.moving), g.node(arc.still), arc.motion}),
               scale);
    arcs.push_back(std::move(j));
  }
  d["arc_animation"] = std::move(arcs);

  const SequenceAnimation animation = animate_sequence(assembly, result.sequence);
  std::ostringstream text;
  write_plan_text(text, assembly, result, context);
  const StepWords words = split_words(text.str());
  ordered_json steps = ordered_json::array();
  for (std::size_t k = 0; k < animation.steps.size(); ++k) {
    const AnimationStep& s = animation.steps[k];
    ordered_json j;
    j["operation"] = s.operation;
    j["moving"] = indices(s.moving);
    j["still"] = indices(s.still);
    j["motion"] = motion_json(s.motion, scale);
    add_travel(j, s, scale);
    // The AND-arc of the graph this step is (the node split into these two sides).
    int arc_index = -1;
    PartSet node = s.moving;
    node |= s.still;
    const int n = g.find(node);
    if (n >= 0)
      for (int a : g.arcs_of(n))
        if (g.node(g.arc(a).moving) == s.moving) arc_index = a;
    j["arc"] = arc_index;
    j["words"] = k < words.words.size() ? words.words[k] : std::string();
    j["notes"] = k < words.notes.size() ? words.notes[k] : std::vector<std::string>{};
    steps.push_back(std::move(j));
  }
  d["animation"] = {{"steps", std::move(steps)}, {"first_step", animation.first_step}};
  d["text"] = text.str();
  d["warnings"] = warnings;
  return d;
}

ordered_json contacts_report_data(const Assembly& assembly, const ConnectionGraph& graph,
                                  const HtmlInputs& inputs,
                                  const std::vector<std::string>& warnings) {
  ordered_json d = common_data(assembly, "contacts", inputs, std::nullopt);
  d["contacts"] = connection_graph_json(assembly, graph);
  d["plan"] = nullptr;
  d["arc_animation"] = ordered_json::array();
  d["animation"] = {{"steps", ordered_json::array()},
                    {"first_step", std::vector<int>(assembly.parts.size(), -1)}};
  std::ostringstream text;
  write_connection_graph_text(text, assembly, graph);
  d["text"] = text.str();
  d["warnings"] = warnings;
  return d;
}

std::string report_html(const ordered_json& data) {
  // "</" may not appear inside a script element: JSON allows "\/" for "/".
  std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string safe;
  safe.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += json[i];
    }
  }
  const std::string_view script = detail::report_script();
  if (script.find("</script") != std::string_view::npos)
    throw std::logic_error("the report's script holds '</script'");
  std::string title = data.value("title", std::string("GRASP report"));
  std::string escaped;
  for (char c : title) {
    if (c == '<')
      escaped += "&lt;";
    else if (c == '>')
      escaped += "&gt;";
    else if (c == '&')
      escaped += "&amp;";
    else
      escaped += c;
  }
  std::string page;
  page.reserve(safe.size() + script.size() + 4096);
  page += "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<title>" + escaped + " — GRASP</title>\n<style>\n";
  page += detail::report_style();
  page += "\n</style></head>\n<body>\n<script type=\"application/json\" id=\"grasp-data\">";
  page += safe;
  page += "</script>\n<script>\n";
  page += script;
  page += "\n</script>\n</body></html>\n";
  return page;
}

}  // namespace grasp
