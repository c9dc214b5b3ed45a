// `grasp directions FILE --moving A,B [--still C,...]`: every direction along which the moving
// parts, translating together to infinity, leave the still ones (thesis §5.5, Thm 5.3), from the
// extended NDBG (docs/extended.md): single directions (vertices of the arrangement), arcs (edges)
// and open regions (faces, with their boundaries), in words and as JSON.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/extended/extended_ndbg.h"
#include "grasp/model/error.h"

namespace grasp::cli {
namespace {

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

PartSet parts_named(const Assembly& a, const std::vector<std::string>& names,
                    const std::string& option, const std::string& file) {
  PartSet s(static_cast<int>(a.parts.size()));
  for (const std::string& n : names) {
    const int k = a.find_part(n);
    if (k < 0) {
      std::string known;
      for (const Part& p : a.parts) known += (known.empty() ? "" : ", ") + ("'" + p.name + "'");
      throw UsageError(option + ": no part '" + n + "' in " + file + " (parts: " + known + ")");
    }
    s.insert(k);
  }
  return s;
}

nlohmann::json vec(const Vec3& v) {
  auto r = [](double x) { return std::abs(x) < 1e-15 ? 0.0 : x; };
  return nlohmann::json::array({r(v.x()), r(v.y()), r(v.z())});
}

// "+x" for an axis, else three decimals.
std::string words(const Vec3& d) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(d[k]) - 1.0) < 1e-12) return std::string(d[k] > 0 ? "+" : "-") + "xyz"[k];
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", d.x(), d.y(), d.z());
  return buf;
}

std::string names(const Assembly& a, const PartSet& s) {
  std::string out;
  s.for_each(
      [&](int i) { out += (out.empty() ? "" : ", ") + a.parts[static_cast<std::size_t>(i)].name; });
  return out;
}

}  // namespace

void add_directions_command(CLI::App& app, DirectionsArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "directions",
      "Every direction along which some parts leave the others by one translation (thesis ch. 5)");
  add_input_file_option(*cmd, args.input);
  cmd->add_option("--moving", args.moving, "The parts that move together (names, comma-separated)")
      ->required()
      ->type_name("A,B");
  cmd->add_option("--still", args.still, "The parts that stay (names; default: every other part)")
      ->type_name("C,D");
  cmd->add_option("--json", args.json,
                  "Write the directions as JSON to OUT ('-': standard output, the words then go to "
                  "standard error)")
      ->type_name("OUT");
  add_contact_options(*cmd, args.contact);
  cmd->add_flag("-q,--quiet", args.input.quiet,
                "No progress line, and no words on standard error with --json -");
}

int run_directions(const DirectionsArgs& args, const Console& console) {
  ContactOptions options = contact_options(args.contact);
  // An unwritable output file is found before the (possibly long) computation, not after it.
  JsonOutput json(args.json);
  const LoadResult loaded = load_with_progress(args.input, console);
  const Assembly& a = loaded.assembly;
  const int n = static_cast<int>(a.parts.size());
  const PartSet moving = parts_named(a, split_names(args.moving), "--moving", args.input.file);
  PartSet still = args.still ? parts_named(a, split_names(*args.still), "--still", args.input.file)
                             : PartSet(n);
  if (!args.still)
    for (int i = 0; i < n; ++i)
      if (!moving.contains(i)) still.insert(i);
  if (moving.empty()) throw UsageError("--moving names no part");
  if (moving.intersects(still)) throw UsageError("--moving and --still share a part");
  if (still.empty()) throw UsageError("nothing stays: --moving names every part");

  ConnectionGraph graph;
  {
    Progress progress(console);
    options.progress = [&progress](double f) { progress.update("contacts", f); };
    graph = complete_assembly(a, options);
  }
  // Parts that interpenetrate collide along every direction: say so by name, or "cannot leave"
  // would read as a fact of the design.
  std::vector<Interference> found;
  {
    Progress progress(console);
    options.progress = [&progress](double f) { progress.update("interference", f); };
    found = unexplained_interferences(a, graph, find_interferences(a, options));
    options.progress = nullptr;
  }
  for (const Interference& i : found) {
    if (!(moving.contains(i.a) && still.contains(i.b)) &&
        !(moving.contains(i.b) && still.contains(i.a)))
      continue;
    console.warning("parts '" + a.parts[static_cast<std::size_t>(i.a)].name + "' and '" +
                    a.parts[static_cast<std::size_t>(i.b)].name + "' interpenetrate by about " +
                    short_number(i.depth) + " (more than the tolerance " +
                    short_number(graph.tolerance) +
                    "): they block each other along every direction");
  }
  PartSet node = moving;
  still.for_each([&](int i) { node.insert(i); });
  // The NDBG's parts are node's members in order.
  std::vector<int> member;
  node.for_each([&](int i) { member.push_back(i); });
  PartSet local_moving(static_cast<int>(member.size()));
  for (std::size_t k = 0; k < member.size(); ++k)
    if (moving.contains(member[k])) local_moving.insert(static_cast<int>(k));

  ExtendedNdbg ndbg = extended_ndbg(a, graph, node);
  const std::vector<SeparatingRegion> regions = ndbg.separating_regions(local_moving);

  nlohmann::json j;
  j["file"] = args.input.file;
  j["moving"] = nlohmann::json::array();
  moving.for_each([&](int i) { j["moving"].push_back(a.parts[static_cast<std::size_t>(i)].name); });
  j["still"] = nlohmann::json::array();
  still.for_each([&](int i) { j["still"].push_back(a.parts[static_cast<std::size_t>(i)].name); });
  j["separable"] = !regions.empty();
  j["regions"] = nlohmann::json::array();
  for (const SeparatingRegion& r : regions) {
    nlohmann::json arcs = nlohmann::json::array();
    for (const SeparatingRegion::Arc& arc : r.boundary)
      arcs.push_back({{"from", vec(arc.from)},
                      {"to", vec(arc.to)},
                      {"normal", vec(arc.normal)},
                      {"included", arc.included}});
    j["regions"].push_back(
        {{"dimension", r.dimension},
         {"direction", vec(r.direction)},
         {"checked", r.checked},
         {"cells", {{"faces", r.faces}, {"edges", r.edges}, {"vertices", r.vertices}}},
         {"boundary", arcs}});
  }
  const ExtendedNdbgStats& s = ndbg.stats();
  j["arrangement"] = {{"pieces", s.pieces}, {"regions", s.regions}, {"vertices", s.vertices},
                      {"edges", s.edges},   {"faces", s.faces},     {"seconds", s.build_seconds}};

  std::ostringstream w;
  if (regions.empty()) {
    w << names(a, moving) << " cannot leave " << names(a, still) << " by any single translation\n";
  } else {
    w << names(a, moving) << " can leave " << names(a, still) << " by one translation:\n";
    for (std::size_t k = 0; k < regions.size() && k < 12; ++k) {
      const SeparatingRegion& r = regions[k];
      if (r.dimension == 0) {
        w << "  along " << words(r.direction) << " exactly";
        if (r.vertices > 1)
          w << " (and " << r.vertices - 1 << " more single directions next to it)";
      } else if (r.dimension == 1) {
        w << "  along an arc of directions through " << words(r.direction);
      } else {
        w << "  in a region of directions around " << words(r.direction) << ", bounded by "
          << r.boundary.size() << (r.boundary.size() == 1 ? " arc" : " arcs");
      }
      w << (r.checked ? "" : " (direction rounded)") << "\n";
    }
    if (regions.size() > 12) w << "  and " << regions.size() - 12 << " more\n";
  }
  json.write(j.dump(2) + "\n");
  if (json.to_stdout()) {
    if (!console.quiet()) std::cerr << w.str() << std::flush;
  } else {
    std::cout << w.str() << std::flush;
  }
  if (!std::cout) throw Error("standard output", "write failed");
  return 0;
}

}  // namespace grasp::cli
