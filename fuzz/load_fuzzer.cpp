// libFuzzer target for one input format (docs/robustness.md, "Fuzzing"): the input is written to
// a file with the format's extension and loaded as the CLI loads it — the third-party readers
// isolated in a child, ours in process. Any outcome but a LoadResult or a grasp::Error is a bug:
// a crash or sanitizer report in this process, another exception, a hang (libFuzzer's -timeout).
//
// Built once per format with GRASP_FUZZ_SUFFIX (".ply", ".grasp.json", ...) by fuzz/CMakeLists.txt.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "grasp/io/load.h"
#include "grasp/model/error.h"

#ifndef GRASP_FUZZ_SUFFIX
#error "GRASP_FUZZ_SUFFIX must name the format's extension"
#endif

namespace {

// One file per fuzzing process, in memory where the system has /dev/shm.
const std::filesystem::path& input_path() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path dir =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    return dir / ("grasp-fuzz-" + std::to_string(::getpid()) + GRASP_FUZZ_SUFFIX);
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  grasp::LoadOptions options;
  options.isolation.enabled = true;
  options.isolation.seconds = 4.0;  // under libFuzzer's -timeout of 5 s
  options.isolation.memory_bytes = 0;
  try {
    (void)grasp::load_assembly(input_path(), options);
  } catch (const grasp::Error&) {
    // bad input, reported: the expected outcome for most mutations
  }
  return 0;
}
