// Runs a program for a test: its exit status, what it wrote on standard output and standard error
// (through files, so neither can fill up and stall it) and how long it took; with a time limit,
// a program still running then is killed (SIGKILL) and reported as timed out.
//
//   const ProgramRun r = run_program({GRASP_CLI, "render", file, "--png", out}, dir.path());
//   EXPECT_EQ(r.status, 0) << r.err;
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/files.h"

extern char** environ;

namespace grasp::test {

struct ProgramRun {
  int status = -1;  // exit status; -1 when the program did not exit normally (a crash)
  int signal = 0;   // the signal that ended it, if one did
  bool timed_out = false;
  double seconds = 0.0;
  std::string out, err;
};

// `args[0]` is the program's path; `scratch` an existing directory for the captured output;
// `limit_seconds` > 0 bounds the run.
inline ProgramRun run_program(const std::vector<std::string>& args,
                              const std::filesystem::path& scratch, double limit_seconds = 0.0) {
  const std::string out = (scratch / "stdout.txt").string(),
                    err = (scratch / "stderr.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> strings = args;
  std::vector<char*> argv;
  for (std::string& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot start " + args[0]);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  ProgramRun r;
  int wstatus = 0;
  if (limit_seconds > 0.0) {
    // Polled: a test's programs run for milliseconds to seconds.
    for (;;) {
      const pid_t done = waitpid(pid, &wstatus, WNOHANG);
      if (done == pid || (done < 0 && errno != EINTR)) break;
      if (std::chrono::duration<double>(Clock::now() - start).count() > limit_seconds) {
        kill(pid, SIGKILL);
        r.timed_out = true;
        while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
        }
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  } else {
    while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  r.signal = WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : 0;
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  return r;
}

}  // namespace grasp::test
