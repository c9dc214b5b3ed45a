#include "console.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace grasp::cli {
namespace {

constexpr auto kQuietPeriod = std::chrono::seconds(1);  // short runs show nothing
constexpr auto kTerminalRefresh = std::chrono::milliseconds(100);
constexpr auto kLogPeriod = std::chrono::seconds(5);  // non-terminal: a line per 5 s

}  // namespace

std::string one_line(const std::string& message) {
  std::string s = message;
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

Console::Console(bool quiet) : quiet_(quiet), terminal_(isatty(fileno(stderr)) != 0) {}

void Console::warning(const std::string& message) const {
  std::fprintf(stderr, "grasp: warning: %s\n", one_line(message).c_str());
  std::fflush(stderr);
}

Progress::Progress(const Console& console) : console_(console) {}

Progress::~Progress() { finish(); }

void Progress::update(const std::string& stage, double fraction) {
  const int percent = static_cast<int>(
      std::floor(100.0 * std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0)));
  const std::string text = std::to_string(percent) + "%";
  show(stage, text);
}

void Progress::status(const std::string& stage, const std::string& text) {
  show(stage, text);
}

void Progress::show(const std::string& stage, const std::string& text) {
  if (console_.quiet()) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const Clock::time_point now = Clock::now();
  if (now - start_ < kQuietPeriod) return;
  const bool new_stage = stage != last_stage_;
  if (console_.stderr_is_terminal()) {
    if (!new_stage && (text == last_text_ || now - last_print_ < kTerminalRefresh)) return;
    // Trailing spaces wipe what a longer previous line left behind.
    std::fprintf(stderr, "\r[%s] %s        ", stage.c_str(), text.c_str());
    line_open_ = true;
  } else {
    if (printed_ && !new_stage && now - last_print_ < kLogPeriod) return;
    std::fprintf(stderr, "grasp: [%s] %s\n", stage.c_str(), text.c_str());
  }
  std::fflush(stderr);
  printed_ = true;
  last_print_ = now;
  last_stage_ = stage;
  last_text_ = text;
}

void Progress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (line_open_) {
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(last_stage_.size() + last_text_.size()) + 12,
                 "");
    std::fflush(stderr);
    line_open_ = false;
  }
}

}  // namespace grasp::cli
