// Runs library code that may abort or hang on a malformed file in a child process. Debian's GDCM
// is built with its assertions on, and a truncated file meta header makes it call abort(); MetaIO
// loops forever on "NDims = -3" (both found by tests/fuzz within a minute): lwv would crash or
// hang on a stray file. So those calls run in a forked child that streams its results through a
// pipe (and its voxels into memory shared with the parent); a child that dies by a signal, or
// says nothing for too long, is reported (and killed), never the parent.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace lwv::kernel {

/// Writes records to the parent, from the child.
class RecordSink {
 public:
  explicit RecordSink(int fd) : fd_(fd) {}
  /// One record: a length and the bytes. Returns false when the parent went away.
  bool write(const std::string& record);

 private:
  int fd_;
};

struct IsolatedRun {
  std::vector<std::string> records;  ///< in the order the child wrote them
  bool crashed = false;              ///< the child died by a signal (or exited without finishing)
  bool timedOut = false;             ///< killed: no record for longer than the idle limit
  int signal = 0;
};

/// Forks; the child runs `work` (its exceptions become a crash report: it must write its own
/// error records) and exits with _exit. The parent collects the records (at most `maxBytes` in
/// all; more kills the child and counts as a crash), kills the child when it writes no record
/// for `idleSeconds`, and waits for it.
IsolatedRun runIsolated(const std::function<void(RecordSink&)>& work, std::size_t maxBytes,
                        int idleSeconds = 600);

/// Memory shared with a child process (anonymous, MAP_SHARED), for the voxels it decodes.
class SharedBuffer {
 public:
  explicit SharedBuffer(std::size_t bytes);
  ~SharedBuffer();
  SharedBuffer(const SharedBuffer&) = delete;
  SharedBuffer& operator=(const SharedBuffer&) = delete;
  std::byte* data() { return data_; }
  std::size_t size() const { return size_; }

 private:
  std::byte* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace lwv::kernel
