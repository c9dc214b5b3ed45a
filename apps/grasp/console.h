// What the command-line program says on standard error besides its results: warnings, and
// progress of long computations (STYLE.md habit 6: the library reports progress through
// callbacks, the CLI turns them into a progress line).
//
//   grasp::cli::Console console(/*quiet=*/false);
//   grasp::cli::Progress progress(console);
//   options.progress = [&](double f) { progress.update("contacts", f); };
//   ...
//   progress.finish();
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace grasp::cli {

class Console {
 public:
  explicit Console(bool quiet);

  [[nodiscard]] bool quiet() const { return quiet_; }
  [[nodiscard]] bool stderr_is_terminal() const { return terminal_; }
  // "grasp: warning: <message>" on one line (newlines in the message become spaces).
  void warning(const std::string& message) const;

 private:
  bool quiet_;
  bool terminal_;
};

// A progress line on standard error, shown only once a computation has run for more than a
// second: "\r[stage] 42%" redrawn in place on a terminal, otherwise a plain line at most every
// five seconds (logs stay short). Never shown when the console is quiet. update() may be called
// from worker threads.
class Progress {
 public:
  explicit Progress(const Console& console);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(const std::string& stage, double fraction);
  // The same for work of unknown size: "[plan] 1200 nodes, 3400 arcs".
  void status(const std::string& stage, const std::string& text);
  // Ends the progress line (on a terminal, erases it), so later output starts on a clean line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  const Console& console_;
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_print_{};
  void show(const std::string& stage, const std::string& text);
  std::string last_stage_;
  std::string last_text_;
  bool printed_ = false;    // something has been written
  bool line_open_ = false;  // a terminal line without its newline
};

// The message as one line: control characters (newlines from a library's message) become spaces.
[[nodiscard]] std::string one_line(const std::string& message);

}  // namespace grasp::cli
