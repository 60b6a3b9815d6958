// Fuzzes the NRRD header parser: any input either parses to a consistent header or raises
// InputError; nothing else may happen.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/common/input_error.hpp"
#include "core/io/nrrd_header.hpp"
#include "core/volume/volume.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto h = lwv::kernel::parseNrrdHeader(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
    if (h.headerBytes > size) std::abort();
    lwv::kernel::checkedVoxelCount(h.dims, "fuzz");  // must already hold
    for (double s : h.spacing)
      if (!(s > 0.0)) std::abort();
  } catch (const lwv::kernel::InputError&) {
  }
  return 0;
}
