#include "core/io/mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

MappedFile::MappedFile(const std::filesystem::path& file, std::uint64_t expectedSize, const std::string& what) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(what, std::string("cannot open for reading: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(what, "not a regular file");
  }
  if (static_cast<std::uint64_t>(st.st_size) != expectedSize) {
    ::close(fd);
    throw InputError(what, "changed while being read (its size is not the one measured)");
  }
  size_ = expectedSize;
  if (size_ > 0) {
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      const int error = errno;
      ::close(fd);
      throw InputError(what, std::string("cannot map the file: ") + std::strerror(error));
    }
    data_ = static_cast<char*>(p);
  }
  ::close(fd);  // the mapping keeps the file
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(data_, size_);
}

std::string_view MappedFile::bytes(std::uint64_t offset, std::uint64_t size) const {
  if (offset > size_ || size > size_ - offset) throw std::out_of_range("MappedFile::bytes past the end");
  return {data_ + offset, static_cast<std::size_t>(size)};
}

}  // namespace lwv::kernel
