// The one exception type of GRASP: misuse and bad input (thesis-independent).
//
//   throw grasp::Error("block.step", "no solid in the file");
//   // what(): "block.step: no solid in the file"
//   throw grasp::Error(grasp::ErrorKind::interference, "pair", "'left' and 'right' ...");
//
// The message names the file, the part (when there is one) and what is wrong, so the CLI can
// print it as one line. Expected outcomes ("not separable", "no sequence") are never errors.
// The kind tells a model that was read but refused as invalid (parts interpenetrate) from input
// that could not be used at all, so that the CLI can give them different exit statuses.
#pragma once

#include <stdexcept>
#include <string>

namespace grasp {

enum class ErrorKind {
  bad_input,     // unreadable or invalid file, bad option value, misuse of the library
  interference,  // the model was read, but its parts interpenetrate (analyse_assembly)
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(const std::string& file, const std::string& message)
      : std::runtime_error(file.empty() ? message : file + ": " + message), file_(file) {}
  Error(ErrorKind kind, const std::string& file, const std::string& message)
      : Error(file, message) {
    kind_ = kind;
  }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] ErrorKind kind() const { return kind_; }

 private:
  std::string file_;
  ErrorKind kind_ = ErrorKind::bad_input;
};

}  // namespace grasp
