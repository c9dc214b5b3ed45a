// libFuzzer target for the parent's side of isolation (docs/robustness.md, "Fuzzing"), in
// process and therefore fast: what the parent does with bytes it did not make. The first byte
// chooses:
//   0  the deserialiser, on a valid message (the serialised crate or blocks example, made at
//      start-up) damaged by the input: each further group of five bytes sets one byte (a 32-bit
//      offset, modulo the length, and the value); a first group with its top bit set cuts the
//      message at that length instead — what a child that dies mid-write or a corrupt pipe gives;
//   1  the PLY header check, 2 the GLB header check, 3 the text-BREP check, each on the rest of
//      the input as a file's beginning and whole size.
// A grasp::Error is the expected outcome; a crash, a sanitizer report, another exception or a
// hang is a finding. The isolated readers' own targets (grasp_fuzz_<format>) cover the child.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "io/detail/precheck.h"
#include "io/detail/serialise.h"

#ifndef GRASP_FUZZ_DATA_DIR
#error "GRASP_FUZZ_DATA_DIR must name data/assemblies"
#endif

namespace {

std::vector<std::string>& bases() {
  static std::vector<std::string> b;
  return b;
}

std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  grasp::LoadOptions options;
  options.isolation.enabled = false;  // trusted inputs, read once in process
  for (const char* name : {"crate.grasp.json", "blocks.obj"})
    bases().push_back(grasp::detail::serialise(
        grasp::load_assembly(std::string(GRASP_FUZZ_DATA_DIR "/") + name, options)));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 4) {
      case 0: {
        std::string message = bases()[data[1] % bases().size()];
        std::size_t at = 2;
        if (size - at >= 5 && (data[at + 3] & 0x80) != 0) {
          message.resize((u32(data + at) & 0x7fffffffU) % (message.size() + 1));
          at += 5;
        }
        for (; size - at >= 5 && !message.empty(); at += 5)
          message[u32(data + at) % message.size()] = static_cast<char>(data[at + 4]);
        (void)grasp::detail::deserialise(message, "child");
        break;
      }
      case 1:
        grasp::detail::check_ply_header(rest, rest.size(), "f.ply");
        break;
      case 2:
        grasp::detail::check_glb_header(rest, rest.size(), "f.glb");
        break;
      default:
        grasp::detail::check_brep_text(rest, "f.brep");
        break;
    }
  } catch (const grasp::Error&) {
    // refused, as it should be
  }
  return 0;
}
