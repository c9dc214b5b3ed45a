// `grasp info FILE`: what the loader made of a file, part by part (docs/cli.md).
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "commands.h"
#include "grasp/contact/symmetry.h"
#include "grasp/model/tolerances.h"
#include "grasp/geom/surface.h"

namespace grasp::cli {
namespace {

std::string fmt(double x, double scale) {
  double t = tidy(x, scale);
  if (std::abs(t) < 1e-6 * scale) t = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

std::string fmt(const Vec3& v, double scale) {
  return "(" + fmt(v.x(), scale) + ", " + fmt(v.y(), scale) + ", " + fmt(v.z(), scale) + ")";
}

std::string box_text(const Box3& b, double scale) {
  if (b.empty()) return "empty";
  return fmt(b.lo, scale) + " to " + fmt(b.hi, scale);
}

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// "7 faces: 6 planar, 1 cylindrical" (types in a fixed order), plus how many come from facets.
std::string faces_text(const Part& part) {
  constexpr std::array<SurfaceType, 6> kOrder = {SurfaceType::plane, SurfaceType::cylinder,
                                                 SurfaceType::cone,  SurfaceType::sphere,
                                                 SurfaceType::torus, SurfaceType::freeform};
  std::array<std::size_t, 6> count{};
  std::size_t from_facets = 0;
  for (const AnalyticFace& f : part.faces) {
    const SurfaceType t = surface_type(f.surface);
    for (std::size_t k = 0; k < kOrder.size(); ++k) {
      if (kOrder[k] == t) ++count[k];
    }
    if (f.from_facets) ++from_facets;
  }
  std::string s = plural(part.faces.size(), "face");
  std::string kinds;
  for (std::size_t k = 0; k < kOrder.size(); ++k) {
    if (count[k] == 0) continue;
    kinds += (kinds.empty() ? "" : ", ") + std::to_string(count[k]) + " " +
             std::string(to_string(kOrder[k]));
  }
  if (!kinds.empty()) s += ": " + kinds;
  if (from_facets == part.faces.size() && from_facets > 0) {
    s += ", all from facets";
  } else if (from_facets > 0) {
    s += ", " + std::to_string(from_facets) + " from facets";
  }
  return s;
}

}  // namespace

void add_info_command(CLI::App& app, InfoArgs& args) {
  CLI::App* cmd = app.add_subcommand("info", "Describe the parts of an assembly file");
  add_input_file_option(*cmd, args.input);
  cmd->add_flag("-q,--quiet", args.input.quiet, "No progress line");
}

int run_info(const InfoArgs& args, const Console& console) {
  const LoadResult loaded = load_with_progress(args.input, console);
  const Assembly& a = loaded.assembly;
  const Box3 box = a.bounding_box();
  // A power of ten, so that tidy's grid is decimal (see connection_graph_report.cpp).
  const double scale = box.empty() || !(box.diagonal() > 0.0)
                           ? 1.0
                           : std::pow(10.0, std::ceil(std::log10(box.diagonal())));

  std::ostream& out = std::cout;
  out << a.name << " (" << a.source << "): " << plural(a.parts.size(), "part") << '\n';
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const Part& p = a.parts[i];
    out << "  " << p.name << " (part " << i << "): " << plural(p.mesh.triangles.size(), "triangle")
        << ", " << faces_text(p) << '\n';
    out << "    box " << box_text(p.mesh.bounding_box(), scale);
    if (p.from_cad) out << "; exact surfaces, mesh within " << fmt(p.mesh_deflection, scale);
    out << '\n';
    const PartSymmetry sym = part_symmetry(p, default_length_tolerance(a));
    if (sym.kind == PartSymmetry::Kind::axis) {
      out << "    symmetric about the axis " << fmt(sym.axis, 1.0) << " through "
          << fmt(sym.point, scale) << '\n';
    } else if (sym.kind == PartSymmetry::Kind::point) {
      out << "    symmetric about the point " << fmt(sym.point, scale) << '\n';
    }
  }
  out << "assembly box: " << box_text(box, scale) << ", diagonal " << fmt(box.diagonal(), scale)
      << '\n';

  out << "declarations:";
  if (a.threads.empty() && a.fixed.empty()) out << " none";
  out << '\n';
  for (const ThreadDeclaration& t : a.threads) {
    out << "  threaded contact through " << fmt(t.point, scale) << ", pitch " << fmt(t.pitch, scale)
        << (t.hand == Hand::right ? ", right-hand" : ", left-hand") << '\n';
  }
  for (const FixedPair& f : a.fixed) {
    const auto name = [&a](int k) {
      return k >= 0 && k < static_cast<int>(a.parts.size()) ? a.parts[k].name : "?";
    };
    out << "  " << to_string(f.kind) << ": " << name(f.a) << " and " << name(f.b) << '\n';
  }

  out << "warnings:";
  if (loaded.warnings.empty()) out << " none";
  out << '\n';
  for (const std::string& w : loaded.warnings) out << "  " << one_line(w) << '\n';
  out.flush();
  return 0;
}

}  // namespace grasp::cli
