// The isolated loader (LoadOptions::isolation, docs/robustness.md): the reader runs in a forked
// child with a time and an address-space limit and sends back what it read, or its error, as
// framed messages over a pipe; a crash, a time-out or an exhausted memory in the child becomes a
// grasp::Error naming the file and the reader.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "io/detail/isolation.h"
#include "io/detail/readers.h"
#include "io/detail/serialise.h"

#if defined(__SANITIZE_ADDRESS__)
#define GRASP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GRASP_ASAN 1
#endif
#endif

namespace grasp::detail {
namespace {

// Frames: one byte of type, eight of length, the payload.
enum Frame : char {
  kProgress = 'P',  // stage '\0' fraction (text)
  kResult = 'R',    // serialise(LoadResult)
  kError = 'E',     // kind byte, file '\0' message
  kMemory = 'M',    // std::bad_alloc
  kFailure = 'X',   // another exception: what()
};

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);  // the parent is gone
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void send(int fd, Frame type, const std::string& payload) {
  char head[9];
  head[0] = type;
  const std::uint64_t n = payload.size();
  std::memcpy(head + 1, &n, 8);
  write_all(fd, head, sizeof head);
  write_all(fd, payload.data(), payload.size());
}

}  // namespace

void prepare_isolated_process() {
  // The child dies with its parent, and prints nothing: what the readers print is noise to the
  // user, and standard output may be the user's JSON.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  // A crash ends the child by its signal: not through handlers inherited from the parent (a
  // fuzzer's, which would report the parent's input as the culprit) and without a core file.
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(sig, SIG_DFL);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) {
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::close(null);
  }
}

namespace {

[[noreturn]] void run_child(int fd, const std::filesystem::path& path, const LoadOptions& options,
                            std::size_t memory_bytes) {
  prepare_isolated_process();
#ifndef GRASP_ASAN
  // (AddressSanitizer reserves terabytes of address space: no limit can be set under it.)
  // Without --max-memory, the machine's physical memory: a reader that believes a damaged count
  // fails its allocation instead of driving the machine into swap.
  if (memory_bytes == 0) {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0)
      memory_bytes = static_cast<std::size_t>(pages) * static_cast<std::size_t>(page);
  }
  if (memory_bytes > 0) {
    const rlimit limit{memory_bytes, memory_bytes};
    ::setrlimit(RLIMIT_AS, &limit);
  }
#else
  (void)memory_bytes;
#endif
  LoadOptions inner = options;
  inner.isolation.enabled = false;
  std::string last_stage;
  double last_fraction = -1.0;
  inner.progress = [&](const std::string& stage, double fraction) {
    if (stage == last_stage && std::abs(fraction - last_fraction) < 0.005) return;
    last_stage = stage;
    last_fraction = fraction;
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", fraction);
    send(fd, kProgress, stage + '\0' + number);
  };
  try {
    const LoadResult result = load_assembly(path, inner);
    send(fd, kResult, serialise(result));
  } catch (const Error& e) {
    send(fd, kError,
         std::string(1, static_cast<char>(e.kind())) + e.file() + '\0' + std::string(e.what()));
  } catch (const std::bad_alloc&) {
    send(fd, kMemory, {});
  } catch (const std::exception& e) {
    send(fd, kFailure, e.what());
  } catch (...) {
    send(fd, kFailure, "unknown exception");
  }
  ::close(fd);
  _exit(0);
}

double default_seconds(const std::filesystem::path& path) {
  std::error_code ec;
  double bytes = 0.0;
  if (std::filesystem::is_directory(path, ec)) {
    for (const auto& entry : std::filesystem::directory_iterator(path, ec))
      if (entry.is_regular_file(ec)) bytes += static_cast<double>(entry.file_size(ec));
  } else {
    bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  }
  return 60.0 + 10.0 * bytes / 1e6;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", s);
  return buf;
}

}  // namespace

LoadResult load_isolated(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string file = path.string();
  const std::string reader = isolated_reader_name(path);
  const double limit =
      options.isolation.seconds > 0 ? options.isolation.seconds : default_seconds(path);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw Error(file, std::string("cannot start ") + reader + ": " + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(file, std::string("cannot start ") + reader + ": " + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], path, options, options.isolation.memory_bytes);
  }
  ::close(fds[1]);

  // Read frames until the child closes the pipe or the time is up.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limit));
  std::string buffer;
  std::string result_bytes;
  std::optional<Error> error;
  std::optional<std::string> failure;
  bool result = false, memory = false, timed_out = false;
  auto take_frames = [&] {
    std::size_t at = 0;
    while (buffer.size() - at >= 9) {
      std::uint64_t n = 0;
      std::memcpy(&n, buffer.data() + at + 1, 8);
      if (buffer.size() - at - 9 < n) break;
      const char type = buffer[at];
      const std::string_view payload(buffer.data() + at + 9, n);
      if (type == kProgress && options.progress) {
        const std::size_t zero = payload.find('\0');
        if (zero != std::string_view::npos)
          options.progress(std::string(payload.substr(0, zero)),
                           std::strtod(std::string(payload.substr(zero + 1)).c_str(), nullptr));
      } else if (type == kResult) {
        result_bytes.assign(payload);
        result = true;
      } else if (type == kError && !payload.empty()) {
        const auto kind = static_cast<ErrorKind>(payload[0]);
        const std::size_t zero = payload.find('\0', 1);
        std::string what(payload.substr(zero == std::string_view::npos ? 1 : zero + 1));
        std::string err_file(payload.substr(1, zero == std::string_view::npos ? 0 : zero - 1));
        const std::string prefix = err_file + ": ";
        if (!err_file.empty() && what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
        error.emplace(kind, err_file, what);
      } else if (type == kMemory) {
        memory = true;
      } else if (type == kFailure) {
        failure.emplace(payload);
      }
      at += 9 + n;
    }
    buffer.erase(0, at);
  };
  char chunk[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed the pipe (done, or died)
    buffer.append(chunk, static_cast<std::size_t>(n));
    take_frames();
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  if (timed_out)
    throw Error(file, reader + " did not finish within " + seconds_text(limit) +
                          " s; the file may be damaged (--timeout sets the limit)");
  if (result) return deserialise(result_bytes, file);
  if (error) throw *error;
  if (memory)
    throw Error(file, reader + " ran out of memory" +
                          (options.isolation.memory_bytes > 0
                               ? " (more than the limit of " +
                                     seconds_text(options.isolation.memory_bytes / 1048576.0) +
                                     " MiB, --max-memory)"
                               : std::string()) +
                          "; the file may be damaged");
  if (failure) throw Error(file, reader + " failed (" + *failure + "); the file may be damaged");
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGKILL && options.isolation.memory_bytes > 0)
      throw Error(file, reader + " was stopped, probably for using too much memory");
    throw Error(file, reader + " crashed (" + std::string(strsignal(sig)) +
                          "); the file is probably damaged");
  }
  throw Error(file, reader + " crashed (exit status " +
                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                        "); the file is probably damaged");
}

}  // namespace grasp::detail
