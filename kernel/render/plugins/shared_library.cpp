#include "render/plugins/shared_library.hpp"

#include <dlfcn.h>

namespace lwv::kernel {

std::shared_ptr<SharedLibrary> SharedLibrary::open(const std::filesystem::path& file, std::string& why) {
  ::dlerror();  // a reason left from an earlier call is not this file's
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle) return std::shared_ptr<SharedLibrary>(new SharedLibrary(handle));
  const char* reason = ::dlerror();
  why = reason ? reason : "the loader gave no reason";
  const std::string prefix = file.string() + ": ";
  if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
  return nullptr;
}

SharedLibrary::~SharedLibrary() { ::dlclose(handle_); }

void* SharedLibrary::symbol(const char* name) const { return ::dlsym(handle_, name); }

}  // namespace lwv::kernel
