#include "io/vti_reader.hpp"

#include "common/input_error.hpp"

namespace lwv::kernel {

Volume readVti(const std::filesystem::path&, const VolumeReadOptions&, const std::string& what) {
  throw InputError(what, "unsupported format: VTK image data (.vti) is not read yet");
}

}  // namespace lwv::kernel
