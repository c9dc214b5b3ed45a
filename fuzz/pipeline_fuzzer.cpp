// libFuzzer target for the whole pipeline on small inputs (docs/robustness.md, "Fuzzing"): an OBJ
// file (our own reader, in process, so that the fuzzer sees the coverage of everything after it)
// loaded, its contacts found, the interference check run, and one planning step — the root's
// first feasible split (--graph one) — taken. Any outcome but success or a grasp::Error is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "grasp/plan/planner.h"

namespace {

const std::filesystem::path& input_path() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path dir =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    return dir / ("grasp-fuzz-pipeline-" + std::to_string(::getpid()) + ".obj");
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16 * 1024) return 0;  // small inputs: the pipeline's cost grows with the mesh
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const grasp::LoadResult loaded = grasp::load_assembly(input_path());
    const grasp::Assembly& assembly = loaded.assembly;
    if (assembly.parts.size() > 6) return 0;
    grasp::AnalysisOptions analysis;
    analysis.contacts.threads = 1;
    // Refused by the CLI when parts interpenetrate (exit 3): analyse_assembly throws then.
    const grasp::AssemblyAnalysis a = grasp::analyse_assembly(assembly, analysis);
    grasp::PlanRequest request;
    request.graph = grasp::GraphMode::one;
    (void)grasp::plan(assembly, a.graph, request);
  } catch (const grasp::Error&) {
  }
  return 0;
}
