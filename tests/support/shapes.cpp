#include "support/shapes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace grasp::test {

// voxel helpers

std::filesystem::path write_temp_file(const std::string& name, const std::string& contents) {
  // ctest runs test cases as parallel processes: the pid keeps their files apart.
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("grasp-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  out.close();
  if (!out) throw std::runtime_error("cannot write temporary file " + path.string());
  return path;
}

}  // namespace grasp::test
