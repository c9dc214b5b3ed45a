// What a process that runs an isolated reader does first (io/isolated_load.cpp's child, the
// fuzzers' worker, fuzz/load_fuzzer.cpp).
#pragma once

namespace grasp::detail {

// Dies with its parent, ends by its signal on a crash (no inherited handlers, no core file), and
// prints nothing (standard output and error to /dev/null).
void prepare_isolated_process();

}  // namespace grasp::detail
