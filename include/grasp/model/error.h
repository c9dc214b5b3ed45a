// The one exception type of GRASP: misuse and bad input (thesis-independent).
//
//   throw grasp::Error("block.step", "no solid in the file");
//   // what(): "block.step: no solid in the file"
//
// The message names the file, the part (when there is one) and what is wrong, so the CLI can
// print it as one line. Expected outcomes ("not separable", "no sequence") are never errors.
#pragma once

#include <stdexcept>
#include <string>

namespace grasp {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(const std::string& file, const std::string& message)
      : std::runtime_error(file.empty() ? message : file + ": " + message), file_(file) {}
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace grasp
