// A LoadResult as bytes, for the isolated loader (io/isolated_load.cpp): the child process that
// ran a third-party reader sends what it read to the parent over a pipe. Our own format:
// little-endian, a magic word and a version first, every count checked against the bytes left
// before anything is allocated, so that a truncated message is an error and never a crash.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "grasp/io/load.h"

namespace grasp::detail {

[[nodiscard]] std::string serialise(const LoadResult& result);
// Throws grasp::Error(file, ...) when the bytes are not a whole message of this version.
[[nodiscard]] LoadResult deserialise(std::string_view bytes, const std::string& file);

}  // namespace grasp::detail
