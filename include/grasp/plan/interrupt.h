// A deadline and cancel token for long computations (STYLE.md §6): planning checks it between
// steps and returns what it has, marked as interrupted, instead of throwing.
//
//   std::atomic<bool> stop{false};
//   grasp::Interrupt in = grasp::Interrupt::after(std::chrono::seconds(10), &stop);
#pragma once

#include <atomic>
#include <chrono>

namespace grasp {

struct Interrupt {
  // No deadline by default.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  // When set and true, stop as soon as possible. Owned by the caller.
  const std::atomic<bool>* cancel = nullptr;

  [[nodiscard]] static Interrupt after(std::chrono::steady_clock::duration d,
                                       const std::atomic<bool>* cancel = nullptr) {
    return {std::chrono::steady_clock::now() + d, cancel};
  }
  [[nodiscard]] bool triggered() const {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return true;
    return deadline != std::chrono::steady_clock::time_point::max() &&
           std::chrono::steady_clock::now() >= deadline;
  }
};

}  // namespace grasp
