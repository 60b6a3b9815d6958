// One plugin file opened by the loader, once, and closed when the last holder lets it go.
//
// The host opens each file with dlopen itself rather than through Boost.DLL's shared_library:
// that class reports a failed load without the loader's reason (a missing dependency, a wrong
// architecture), which the host then had to open the file a second time to learn.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace lwv::kernel {

class SharedLibrary {
 public:
  /// Opens `file` with every symbol bound now and kept local to it. On failure returns nullptr
  /// and sets `why` to the loader's reason, without the file name it repeats.
  static std::shared_ptr<SharedLibrary> open(const std::filesystem::path& file, std::string& why);

  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  /// The address of an exported symbol, or nullptr where the library has none of that name.
  void* symbol(const char* name) const;

 private:
  explicit SharedLibrary(void* handle) : handle_(handle) {}
  void* handle_;
};

}  // namespace lwv::kernel
