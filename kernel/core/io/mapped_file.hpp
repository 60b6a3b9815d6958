// A regular file mapped read-only into memory (issue 28: a bundle's compressed bricks are decoded
// straight from the page cache instead of being copied into the process first, so reading holds
// the arrays it fills and no payload besides). The mapping's pages are the file's: the kernel can
// drop and re-read them, and they are not the process's own memory.
//
// A file truncated by someone else while mapped would fault on access (SIGBUS); lwv itself never
// truncates a file in place (bundles are replaced by rename, io/atomic_file.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace lwv::kernel {

class MappedFile {
 public:
  /// Maps `file`, which must have `expectedSize` bytes (what its reader measured); throws
  /// InputError naming `what` where it cannot be opened or mapped, or has changed size.
  MappedFile(const std::filesystem::path& file, std::uint64_t expectedSize, const std::string& what);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  /// The bytes [offset, offset + size), which the caller has checked lie within the file.
  std::string_view bytes(std::uint64_t offset, std::uint64_t size) const;

 private:
  char* data_ = nullptr;
  std::uint64_t size_ = 0;
};

}  // namespace lwv::kernel
