// Small geometric fixtures shared by the tests (meshes, temporary files).
#pragma once

#include <filesystem>
#include <string>

namespace grasp::test {

// voxel helpers

// Writes `contents` to a fresh file named `name` in GoogleTest's temporary directory (made unique
// by the process id) and returns its path; the caller removes it when done.
[[nodiscard]] std::filesystem::path write_temp_file(const std::string& name,
                                                    const std::string& contents);

}  // namespace grasp::test
