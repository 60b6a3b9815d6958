#include "core/io/isolated_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <new>
#include <stdexcept>

namespace lwv::kernel {

namespace {

bool writeAll(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Reads exactly `size` bytes; false at end of file, on an error, or when nothing came for
/// `idleSeconds` (then `timedOut`).
bool readAll(int fd, void* data, std::size_t size, int idleSeconds, bool& timedOut) {
  auto* p = static_cast<char*>(data);
  // A deadline, not a timeout per poll: signals (a profiler's, libFuzzer's SIGALRM every second)
  // interrupt poll, and restarting the full wait each time would never end.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(idleSeconds);
  while (size > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd ready{fd, POLLIN, 0};
    const int polled = left.count() > 0 ? ::poll(&ready, 1, static_cast<int>(left.count())) : 0;
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) {
      timedOut = true;
      return false;
    }
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

/// A hostile length makes GDCM allocate gigabytes (and fault them in: seconds of system time):
/// the child may grow its private memory by `budget` beyond what it inherited. Not under a
/// sanitizer, whose shadow memory is private memory too.
void limitMemoryGrowth(std::size_t budget) {
  if (kSanitized) return;
  std::ifstream statm("/proc/self/statm");
  std::size_t pages[7] = {};
  for (std::size_t& p : pages) statm >> p;
  if (!statm) return;
  const auto inherited = static_cast<rlim_t>(pages[5]) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
  const rlimit limit{inherited + budget, inherited + budget};
  ::setrlimit(RLIMIT_DATA, &limit);
}

}  // namespace

bool RecordSink::write(const std::string& record) {
  const std::uint64_t size = record.size();
  return writeAll(fd_, &size, sizeof size) && writeAll(fd_, record.data(), record.size());
}

IsolatedRun runIsolated(const std::function<void(RecordSink&)>& work, std::size_t maxBytes, int idleSeconds) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (child == 0) {
    ::close(fds[0]);
    // The child dies at once by the signal: no handler of the parent's (a sanitizer's or a
    // fuzzer's crash report, which symbolizes for seconds) runs in it.
    for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
    limitMemoryGrowth(std::size_t{1} << 30);
    // What the library prints before it aborts (its assertion) is not lwv's one line of error.
    const int devNull = ::open("/dev/null", O_WRONLY);
    if (devNull >= 0) ::dup2(devNull, STDERR_FILENO);
    RecordSink sink(fds[1]);
    int status = 0;
    try {
      work(sink);
    } catch (...) {
      status = 3;  // a bug of the work, not of the input: reported as a crash
    }
    ::close(fds[1]);
    ::_exit(status);  // no destructors, no atexit handlers of the parent's objects
  }
  ::close(fds[1]);
  IsolatedRun run;
  std::size_t total = 0;
  bool overflow = false;
  for (;;) {
    std::uint64_t size = 0;
    if (!readAll(fds[0], &size, sizeof size, idleSeconds, run.timedOut)) break;
    if (size > maxBytes - std::min(total, maxBytes)) {
      overflow = true;
      ::kill(child, SIGKILL);
      break;
    }
    std::string record(size, '\0');
    if (!readAll(fds[0], record.data(), record.size(), idleSeconds, run.timedOut)) break;
    total += record.size();
    run.records.push_back(std::move(record));
  }
  if (run.timedOut) ::kill(child, SIGKILL);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  run.crashed = overflow || run.timedOut || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
  run.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return run;
}

SharedBuffer::SharedBuffer(std::size_t bytes) : size_(bytes) {
  if (bytes == 0) return;
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  data_ = static_cast<std::byte*>(p);
}

SharedBuffer::~SharedBuffer() {
  if (data_) ::munmap(data_, size_);
}

}  // namespace lwv::kernel
