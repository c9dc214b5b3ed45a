// Writing GRASP's own assembly descriptions to CAD files, so that a designer can open a
// .grasp.json product in any CAD system (and GRASP can be run on the same product as STEP).
//
//   grasp::StepExport e = grasp::export_step("engine.grasp.json", "engine.step");
//   for (const std::string& w : e.warnings) std::cerr << "warning: " << w << '\n';
//
// The STEP file (AP214, written through OpenCASCADE XCAF) is one assembly named after the
// .grasp.json's "name": every part an instance named by the part's name, placed by its pose;
// parts with identical CSG trees share one product, as a CAD system stores a screw used 24
// times. Solids are the exact B-reps the loader builds (planes, cylinders, cones, spheres stay
// analytic), so load_assembly on the STEP file gives the same parts. The file's header carries a
// fixed time stamp, so that exporting the same input twice gives the same bytes.
// Cost: building every part's CSG (as loading does) plus the STEP translation, linear in faces.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grasp {

struct StepExport {
  int parts = 0;     // instances written
  int products = 0;  // distinct solids written
  // What STEP cannot carry: declared threads and fixed pairs (a reader of the STEP file sees
  // the screws' plain cylinders and no glue), with the counts.
  std::vector<std::string> warnings;
};

// Reads `input` (.grasp.json; parts included from other files must be .grasp.json too) and
// writes `output`. Throws grasp::Error naming the file (and part) for bad input, an included mesh
// or CAD file, or a file that cannot be written.
StepExport export_step(const std::filesystem::path& input, const std::filesystem::path& output);

}  // namespace grasp
