#include "core/io/bounded_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

namespace {

class Descriptor {  // closes on every path out
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string sizeText(std::uint64_t bytes) {
  return bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

std::string readBoundedFile(const std::filesystem::path& file, std::uint64_t limit) {
  const std::string what = file.string();
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer. The type is then
  // checked on the open descriptor, so nothing can swap the file in between.
  const Descriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) throw InputError(what, errno == ENOENT ? "no such file" : std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw InputError(what, std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(what, "is a folder, not a file");
  if (!S_ISREG(st.st_mode)) throw InputError(what, "not a regular file (a FIFO, device or socket): lwv reads this input from files only");
  if (static_cast<std::uint64_t>(st.st_size) > limit)
    throw InputError(what, "is " + sizeText(static_cast<std::uint64_t>(st.st_size)) + ", over the limit of " + sizeText(limit));
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t have = 0;
  for (;;) {  // to the end, which may have moved since fstat: one byte over the limit is enough to refuse
    if (have == text.size()) text.resize(std::min<std::uint64_t>(limit + 1, std::max<std::size_t>(2 * text.size(), 4096)));
    if (have == text.size()) break;
    const ssize_t n = ::read(fd.get(), text.data() + have, text.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(what, std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  if (have > limit) throw InputError(what, "is over the limit of " + sizeText(limit));
  text.resize(have);
  return text;
}

}  // namespace lwv::kernel
