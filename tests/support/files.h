// Files written and read at test time: a fresh temporary directory removed with the test, and a
// whole file's bytes.
//
//   grasp::test::TempDir dir("grasp_cli_test");
//   const std::string input = dir.file("bad.grasp.json", "{");
//   EXPECT_EQ(grasp::test::read_bytes(dir.path() / "out.step"), expected);
#pragma once

#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>

namespace grasp::test {

// A new, uniquely named directory under the system's temporary directory (safe when ctest runs
// tests in parallel), removed with everything in it at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "grasp_test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `contents` to the file `name` in the directory; returns its path.
  [[nodiscard]] std::string file(const std::string& name, const std::string& contents) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << contents;
    return p.string();
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The whole file, byte for byte (empty when it cannot be read).
[[nodiscard]] inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace grasp::test
