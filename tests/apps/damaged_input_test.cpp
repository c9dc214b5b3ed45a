// Damaged input through the CLI (docs/robustness.md): every file that once crashed or hung a
// reader (tests/data/damaged/) must end in exit status 2 with one line naming the file, and
// corrupted copies of every bundled example — truncated at 10 random points, and 100 copies with
// random bytes changed (fewer in CI: GRASP_CORRUPTED_COPIES below) — must each end in exit 0 or 2
// within 10 s. A copy that does not is kept
// in the build tree (its path is in the failure) for `grasp info` by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "support/files.h"
#include "support/run_program.h"

namespace {

namespace fs = std::filesystem;
using grasp::test::ProgramRun;
using grasp::test::run_program;

std::vector<fs::path> files_in(const fs::path& dir, const std::vector<std::string>& suffixes) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    for (const std::string& s : suffixes) {
      if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
        out.push_back(e.path());
        break;
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string without_final_newline(std::string s) {
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// One line on standard error, "grasp: error: FILE: ...", for each input kept from a crash or a
// hang, within a bound far above the time a sound file of that size takes (under a second).
TEST(DamagedInputs, EachEndsInExitTwoWithOneLineNamingTheFile) {
  const std::vector<fs::path> inputs = files_in(fs::path(GRASP_TEST_DATA_DIR) / "damaged",
                                                {".step", ".stp", ".iges", ".igs", ".brep", ".ply",
                                                 ".stl", ".gltf", ".glb", ".obj", ".grasp.json"});
  ASSERT_GE(inputs.size(), 5u);
  const grasp::test::TempDir dir("grasp_damaged");
  for (const fs::path& input : inputs) {
    SCOPED_TRACE(input.filename().string());
    // "-slow": a file that reads, but whose contacts once took 25 s (a ball 500 times too large
    // inside a bearing: tests/contact/interference_test.cpp); it must end, in either status.
    const bool slow = input.stem().string().ends_with("-slow");
    for (const char* command : {"info", "contacts"}) {
      const ProgramRun r = run_program({GRASP_CLI, command, input.string(), "--quiet"}, dir.path(),
                                       slow ? 10.0 : 60.0);
      ASSERT_FALSE(r.timed_out) << command << " ran for more than " << (slow ? 10 : 60) << " s";
      EXPECT_EQ(r.signal, 0) << command << " ended by signal " << r.signal;
      if (slow) {
        EXPECT_TRUE(r.status == 0 || r.status == 2) << command << ": " << r.err;
        continue;
      }
      EXPECT_EQ(r.status, 2) << command << ": " << r.err;
      const std::string err = without_final_newline(r.err);
      EXPECT_EQ(err.find('\n'), std::string::npos) << err;
      EXPECT_EQ(err.rfind("grasp: error: " + input.string() + ": ", 0), 0u) << err;
      EXPECT_EQ(r.out, "");
    }
  }
}

// A corrupted copy of `bytes`: cut at a random point (truncate), or with a few random bytes set to
// random values.
std::string corrupted(const std::string& bytes, bool truncate, std::mt19937_64& rng) {
  if (bytes.empty()) return bytes;
  std::uniform_int_distribution<std::size_t> at(0, bytes.size() - 1);
  if (truncate) return bytes.substr(0, at(rng));
  std::string out = bytes;
  std::uniform_int_distribution<int> count(1, 8), value(0, 255);
  for (int k = count(rng); k > 0; --k) out[at(rng)] = static_cast<char>(value(rng));
  return out;
}

struct Job {
  fs::path source;
  std::string name;  // the copy's file name: its source's, with the variant in front
  std::string bytes;
};

// How many corrupted copies of each file: GRASP_CORRUPTED_COPIES="T,F" (T truncated, F with
// changed bytes), by default 10 and 100. scripts/test, which CI runs, asks for 3 and 20 to keep the
// run within its time; the full count is run by hand (docs/robustness.md).
std::pair<int, int> copies_per_file() {
  const char* env = std::getenv("GRASP_CORRUPTED_COPIES");
  int t = 10, f = 100;
  if (env != nullptr && std::sscanf(env, "%d,%d", &t, &f) != 2) t = 10, f = 100;
  return {std::max(t, 0), std::max(f, 0)};
}

TEST(CorruptedExamples, EndInExitZeroOrTwoWithinTenSeconds) {
  const auto [kTruncations, kFlips] = copies_per_file();
  constexpr double kLimitSeconds = 10.0;
  const fs::path examples = fs::path(GRASP_SOURCE_DIR) / "data" / "assemblies";
  const std::vector<fs::path> sources = files_in(examples, {".grasp.json", ".step", ".obj"});
  ASSERT_GE(sources.size(), 20u);

  std::vector<Job> jobs;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::string bytes = grasp::test::read_bytes(sources[i]);
    ASSERT_FALSE(bytes.empty()) << sources[i];
    std::mt19937_64 rng(20261223 + i);  // the same copies on every run
    for (int k = 0; k < kTruncations + kFlips; ++k) {
      const bool truncate = k < kTruncations;
      jobs.push_back(
          {sources[i],
           (truncate ? "cut" : "flip") + std::to_string(k) + "-" + sources[i].filename().string(),
           corrupted(bytes, truncate, rng)});
    }
  }

  const grasp::test::TempDir dir("grasp_corrupted");
  const fs::path kept = fs::path(GRASP_FAILURES_DIR);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::vector<std::string> failures;
  int exit0 = 0, exit2 = 0;
  double slowest = 0.0;
  std::string slowest_name;
  const auto work = [&](int worker) {
    const fs::path scratch = dir.path() / ("w" + std::to_string(worker));
    fs::create_directories(scratch);
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      const Job& job = jobs[j];
      const std::string file = (scratch / job.name).string();
      {
        std::ofstream out(file, std::ios::binary);
        out << job.bytes;
      }
      // `contacts`: the file loaded, checked and its contacts found, as a user's first command.
      const ProgramRun r =
          run_program({GRASP_CLI, "contacts", file, "--quiet"}, scratch, kLimitSeconds + 5.0);
      std::string problem;
      if (r.timed_out || r.seconds > kLimitSeconds) {
        problem = "ran for " + std::to_string(r.seconds) + " s";
      } else if (r.signal != 0) {
        problem = "ended by signal " + std::to_string(r.signal);
      } else if (r.status != 0 && r.status != 2) {
        problem = "exit " + std::to_string(r.status) + ": " + without_final_newline(r.err);
      } else if (r.status == 2 && without_final_newline(r.err).find('\n') != std::string::npos) {
        problem = "more than one line on standard error: " + r.err;
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (r.seconds > slowest) {
        slowest = r.seconds;
        slowest_name = job.name;
      }
      (r.status == 0 ? exit0 : exit2) += problem.empty() ? 1 : 0;
      if (!problem.empty()) {
        fs::create_directories(kept);
        fs::copy_file(file, kept / job.name, fs::copy_options::overwrite_existing);
        failures.push_back((kept / job.name).string() + ": " + problem);
      }
      fs::remove(file);
    }
  };
  const int workers = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) threads.emplace_back(work, w);
  for (std::thread& t : threads) t.join();

  for (const std::string& f : failures) ADD_FAILURE() << f;
  std::cout << "[          ] " << jobs.size() << " corrupted copies of " << sources.size()
            << " files: " << exit0 << " exit 0, " << exit2 << " exit 2; slowest " << slowest
            << " s (" << slowest_name << ")\n";
}

}  // namespace
