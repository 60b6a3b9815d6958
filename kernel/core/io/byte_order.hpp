// Byte-order conversion of voxel payloads read from files.
#pragma once

#include <cstddef>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv::kernel {

/// Converts `bytes` (voxels of `type` in the file's byte order) to the host's order in place.
void toHostOrder(std::vector<std::byte>& bytes, lwv::ScalarType type, bool fileIsBigEndian);

}  // namespace lwv::kernel
