// Fuzzes the readers of the formats read through libraries (MetaImage, NIfTI, VTK image data) and lwv's checks
// between a library's header and the allocation it implies: the first byte picks the file's
// name, the rest is the file. (DICOM files are not fuzzed here: GDCM runs in a child process,
// io/isolated_process.hpp, whose crashes and allocations the fuzzer would count as its own
// — this fuzzer found the abort that made lwv isolate it; the unit tests check the isolation and
// fuzz_slice_geometry lwv's own DICOM code.) Any input either reads as a finalized volume or raises
// InputError; nothing else may happen, and no allocation may pass the fuzzer's malloc limit (a
// header's promise is checked against the file's size before anything of its size is allocated).
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/input_error.hpp"
#include "core/io/volume_reader.hpp"

namespace {

const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    auto p = std::filesystem::temp_directory_path() / ("lwv-fuzz-volume-" + std::to_string(getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr std::array<const char*, 4> kNames{"v.mha", "v.nii", "v.nii.gz", "v.vti"};
  const auto file = scratchFolder() / kNames[data[0] % kNames.size()];
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    const auto v = lwv::kernel::readVolume(file);
    if (v.bytes.size() != v.size() * lwv::bytesPerVoxel(v.type)) std::abort();
    if (!(v.minValue <= v.maxValue)) std::abort();
  } catch (const lwv::kernel::InputError&) {
  }
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return 0;
}
