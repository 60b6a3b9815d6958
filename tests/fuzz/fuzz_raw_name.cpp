// Fuzzes the parse of dims and type from raw file names.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/raw_name.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto info = lwv::kernel::parseRawName(std::string_view(reinterpret_cast<const char*>(data), size));
  if (info.type) (void)lwv::toString(*info.type);
  return 0;
}
