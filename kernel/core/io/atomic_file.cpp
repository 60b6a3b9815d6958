#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

namespace fs = std::filesystem;

namespace {

std::string errnoText() { return std::strerror(errno); }

/// Where a rename must land for `target` that does not exist yet: the end of its chain of
/// symbolic links (a dangling link names the file to create), or `target` itself.
fs::path endOfLinks(const fs::path& target) {
  fs::path p = target;
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit on a path's links
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::error_code ec;
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) return p;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  throw InputError(target.string(), "cannot write: too many levels of symbolic links");
}

bool processRuns(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

int openInPlace(const fs::path& target, const struct stat& st) {
  if (S_ISFIFO(st.st_mode)) {
    // Non-blocking so that a FIFO nobody reads is refused at once instead of hanging the command.
    const int fd = ::open(target.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0 && errno == ENXIO) throw InputError(target.string(), "cannot write: a FIFO that nothing reads");
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return fd;
  }
  return ::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
}

/// Creates the temporary exclusively (never through a link planted at its name); a leftover of
/// this very PID can only be an older process's, so it is replaced.
int createTemporary(const fs::path& temp) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
    ::unlink(temp.c_str());
  }
  return -1;
}

}  // namespace

OutputFile::OutputFile(const fs::path& target) : target_(target) {
  if (target.empty()) throw InputError("output", "an empty file name");
  struct stat st {};
  const bool exists = ::stat(target.c_str(), &st) == 0;  // links followed
  if (exists && S_ISDIR(st.st_mode)) throw InputError(target.string(), "cannot write: is a folder");
  if (exists && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode))) {
    fd_ = openInPlace(target, st);
    if (fd_ < 0) throw InputError(target.string(), "cannot write: " + errnoText());
    return;
  }
  if (exists && !S_ISREG(st.st_mode))
    throw InputError(target.string(), "cannot write: not a regular file, character device or FIFO");
  std::error_code ec;
  final_ = exists ? fs::canonical(target, ec) : endOfLinks(target);
  if (ec) final_ = target;
  temp_ = final_;
  temp_ += ".tmp-" + std::to_string(::getpid());
  removeStaleTemporaries(final_);
  fd_ = createTemporary(temp_);
  if (fd_ < 0) {
    temp_.clear();
    throw InputError(target.string(), "cannot write: " + errnoText());
  }
  if (exists) ::fchmod(fd_, st.st_mode & 07777);  // a replaced file keeps its permissions
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::fail(const std::string& doing) {
  const std::string reason = errnoText();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  throw InputError(target_.string(), doing + ": " + reason);
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) throw InputError(target_.string(), "write failed: the file is closed");
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) errno = ENOSPC;
    if (n <= 0) fail("write failed");
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void OutputFile::commit() {
  if (fd_ < 0) throw InputError(target_.string(), "write failed: the file is closed");
  if (atomic() && ::fsync(fd_) != 0) fail("write failed");  // data on disk before the name moves
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("write failed");
  if (atomic() && ::rename(temp_.c_str(), final_.c_str()) != 0) fail("cannot replace");
  committed_ = true;
}

void writeOutputFile(const fs::path& target, std::string_view bytes) {
  OutputFile out(target);
  out.write(bytes);
  out.commit();
}

void OutputBatch::add(const fs::path& target, std::string_view bytes) {
  for (const auto& s : staged_)
    if (target.lexically_normal() == s.target.lexically_normal())
      throw InputError(target.string(), "named for two outputs of one command");
  staged_.push_back({target, std::make_unique<OutputFile>(target)});
  staged_.back().file->write(bytes);
}

void OutputBatch::commit() {
  for (auto& s : staged_) s.file->commit();
  staged_.clear();
}

void refuseOutputOverInput(const fs::path& output, const std::vector<fs::path>& inputs) {
  struct stat out {};
  // Devices and FIFOs are written in place and destroy nothing; only a file can be overwritten.
  if (::stat(output.c_str(), &out) != 0 || !S_ISREG(out.st_mode)) return;
  for (const auto& input : inputs) {
    struct stat in {};
    if (input.empty() || ::stat(input.c_str(), &in) != 0) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino)
      throw InputError(output.string(), "is the input " + input.string() + " (refusing to overwrite it; name another output)");
  }
}

int removeStaleTemporaries(const fs::path& target) {
  const std::string prefix = target.filename().string() + ".tmp-";
  std::error_code ec;
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  int removed = 0;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid <= 0 || pid == ::getpid() || processRuns(pid)) continue;
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;  // only files lwv made
    std::error_code removeError;
    if (fs::remove(it->path(), removeError)) ++removed;
  }
  return removed;
}

}  // namespace lwv::kernel
