// libFuzzer target for one input format (docs/robustness.md, "Fuzzing"): the input is written to
// a file with the format's extension and loaded as the CLI loads it. Any outcome but a
// LoadResult or a grasp::Error is a bug: a crash or sanitizer report in this process, another
// exception, a hang (libFuzzer's -timeout).
//
// Our own readers (OBJ, .grasp.json without third-party solids) run in process, coverage-guided.
// For the formats the CLI isolates (isolated_reader_name), the reader runs in a worker process
// started once and kept while it survives — the CLI's child forks per load, which costs a fork of
// this sanitized process and the reader's initialisation every time (about 30 ms, 33 inputs per
// second on a 65-byte file). The worker loads each input with isolation off, as the CLI's child
// does, and sends back the serialised result or the error, which this process deserialises (the
// parent's side of isolation, on real readers' output). A worker that crashes, or runs longer
// than the CLI child's limit here (4 s, under -timeout=5), is what isolation contains: it is
// counted, the input kept in ./contained/ for triage (what a precheck could refuse first), and a
// new worker started. The worker is its own program (this file built with GRASP_FUZZ_WORKER,
// grasp_fuzz_worker_<format>, next to the fuzzer), not a fork of the fuzzer: a forked libFuzzer
// would write its crash and out-of-memory artifacts — of a stale input — for the worker's deaths.
//
// Built once per format with GRASP_FUZZ_SUFFIX (".ply", ".grasp.json", ...) by fuzz/CMakeLists.txt.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "io/detail/isolation.h"
#include "io/detail/serialise.h"

#ifndef GRASP_FUZZ_SUFFIX
#error "GRASP_FUZZ_SUFFIX must name the format's extension"
#endif

namespace {

// One file per fuzzing process, in memory where the system has /dev/shm.
const std::filesystem::path& input_path() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path dir =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    return dir / ("grasp-fuzz-" + std::to_string(::getpid()) + GRASP_FUZZ_SUFFIX);
  }();
  return path;
}

constexpr double kWorkerSeconds = 4.0;

// Coarse meshing: the fuzzer checks that the readers and the mesher survive what they are given,
// not the mesh's quality, and a fine mesh of a whole product's curved faces costs seconds an input.
grasp::LoadOptions fuzz_options() {
  grasp::LoadOptions options;
  options.relative_deflection = 0.05;
  options.angular_deflection = 1.0;
  return options;
}

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// Reply: a type byte ('R' serialised LoadResult, 'E' error text, 'M' out of memory, 'X' another
// exception), eight bytes of length, the payload.
void reply(int fd, char type, const std::string& payload) {
  char head[9];
  head[0] = type;
  const std::uint64_t n = payload.size();
  std::memcpy(head + 1, &n, 8);
  if (!write_all(fd, head, sizeof head) || !write_all(fd, payload.data(), payload.size())) _exit(3);
}

[[noreturn, maybe_unused]] void worker_loop(int requests, int replies, const std::filesystem::path& input) {
  grasp::detail::prepare_isolated_process();
  const grasp::LoadOptions options = fuzz_options();  // isolation off: this process is the isolation
  for (;;) {
    char go = 0;
    const ssize_t n = ::read(requests, &go, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(0);
    try {
      reply(replies, 'R', grasp::detail::serialise(grasp::load_assembly(input, options)));
    } catch (const grasp::Error& e) {
      reply(replies, 'E', e.what());
    } catch (const std::bad_alloc&) {
      reply(replies, 'M', {});
    } catch (const std::exception& e) {
      reply(replies, 'X', e.what());
    } catch (...) {
      reply(replies, 'X', "unknown exception");
    }
  }
}

class Worker {
 public:
  ~Worker() { stop(); }

  // Loads input_path() in the worker; false when the worker crashed or ran out of time (it is
  // then stopped, and the next call forks a new one).
  bool load() {
    if (pid_ <= 0) start();
    if (!write_all(requests_, "L", 1)) {
      stop();
      return false;
    }
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int>(kWorkerSeconds * 1000));
    std::string buffer;
    char chunk[1 << 16];
    for (;;) {
      if (buffer.size() >= 9) {
        std::uint64_t n = 0;
        std::memcpy(&n, buffer.data() + 1, 8);
        if (buffer.size() - 9 >= n) break;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) {
        stop();
        return false;
      }
      pollfd pfd{replies_, POLLIN, 0};
      const int ready = ::poll(&pfd, 1, static_cast<int>(left));
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) continue;
      const ssize_t n = ::read(replies_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {  // the worker died
        stop();
        return false;
      }
      buffer.append(chunk, static_cast<std::size_t>(n));
    }
    if (buffer[0] == 'R') {
      // The parent's side of isolation on what the reader really made: must read back whole.
      try {
        (void)grasp::detail::deserialise(std::string_view(buffer).substr(9),
                                         input_path().string());
      } catch (const grasp::Error& e) {
        std::fprintf(stderr, "fuzz: a serialised result did not read back: %s\n", e.what());
        std::abort();
      }
    } else if (buffer[0] == 'X') {
      // The CLI reports it ("the reader failed (...)"), but an exception that is neither a
      // grasp::Error nor bad_alloc out of our readers' code is a bug to look at.
      std::fprintf(stderr, "fuzz: the reader threw %s\n", buffer.c_str() + 9);
    }
    return true;
  }

 private:
  void start() {
    int req[2], rep[2];
    if (::pipe2(req, O_CLOEXEC) != 0 || ::pipe2(rep, O_CLOEXEC) != 0) std::abort();
    // A worker gone before it read a request makes the write fail with EPIPE, handled below, not
    // a SIGPIPE that ends the fuzzer.
    ::signal(SIGPIPE, SIG_IGN);
    // The worker program sits next to this one (GRASP_FUZZ_WORKER_PROGRAM overrides it: the test
    // of a broken worker).
    static const std::string worker = [] {
      if (const char* given = std::getenv("GRASP_FUZZ_WORKER_PROGRAM")) return std::string(given);
      std::error_code ec;
      const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
      std::string name = "grasp_fuzz_worker_";
      for (const char c : std::string(GRASP_FUZZ_SUFFIX).substr(1)) name += c == '.' ? '_' : c;
      return (self.parent_path() / name).string();
    }();
    const std::string input = input_path().string();
    std::fflush(nullptr);
    pid_ = ::fork();
    if (pid_ < 0) std::abort();
    if (pid_ == 0) {
      // Requests on fd 3, replies on fd 4: moved out of the way first (either may be 3 or 4
      // already), then placed, without close-on-exec.
      const int in = ::fcntl(req[0], F_DUPFD, 10), out = ::fcntl(rep[1], F_DUPFD, 10);
      if (in < 0 || out < 0 || ::dup2(in, 3) < 0 || ::dup2(out, 4) < 0) _exit(3);
      ::fcntl(3, F_SETFD, 0);
      ::fcntl(4, F_SETFD, 0);
      char* argv[] = {const_cast<char*>(worker.c_str()), const_cast<char*>(input.c_str()), nullptr};
      ::execv(worker.c_str(), argv);
      _exit(3);
    }
    ::close(req[0]);
    ::close(rep[1]);
    requests_ = req[1];
    replies_ = rep[0];
  }

  void stop() {
    if (pid_ <= 0) return;
    ::close(requests_);
    ::close(replies_);
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }

  pid_t pid_ = -1;
  int requests_ = -1, replies_ = -1;
};

// Keeps an input the worker did not survive, under ./contained/ (the working directory
// scripts/fuzz and the tests give the fuzzer is its findings directory).
[[maybe_unused]] void keep_contained(const std::uint8_t* data, std::size_t size) {
  static int kept = 0;
  if (kept >= 100) return;  // enough for triage
  std::error_code ec;
  std::filesystem::create_directories("contained", ec);
  char name[64];
  std::snprintf(name, sizeof name, "contained/%d-%d%s", static_cast<int>(::getpid()), kept++,
                GRASP_FUZZ_SUFFIX);
  std::ofstream out(name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

#ifdef GRASP_FUZZ_WORKER

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  worker_loop(3, 4, argv[1]);
}

#else

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  static const bool isolated = !grasp::isolated_reader_name(input_path()).empty();
  if (isolated) {
    static Worker worker;
    // A worker that dies on every input is broken, not fed bad files (its pipes, its program):
    // a finding, or every input would pass as contained. The readers' real crash rates are
    // about one input in ten at worst.
    static int deaths_in_a_row = 0;
    if (worker.load()) {
      deaths_in_a_row = 0;
    } else {
      keep_contained(data, size);
      if (++deaths_in_a_row >= 200) {
        std::fprintf(stderr, "fuzz: the worker died on 200 inputs in a row: it is broken\n");
        std::abort();
      }
    }
    return 0;
  }
  const grasp::LoadOptions options = fuzz_options();
  try {
    (void)grasp::load_assembly(input_path(), options);
  } catch (const grasp::Error&) {
    // bad input, reported: the expected outcome for most mutations
  }
  return 0;
}

#endif  // GRASP_FUZZ_WORKER
