// The voxels of the formats that store values in more types than lwv keeps (DICOM, NIfTI,
// MetaImage, VTI), turned into real units (DICOM RescaleSlope/Intercept, NIfTI scl_slope/inter)
// in the smallest of lwv's four types that holds them exactly: the stored type where the real
// values fit it (an uint8 file stays uint8, so its topology is that of the same volume as raw),
// else uint16 or int16 for integers (CT in HU: int16), else float32.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv::kernel {

/// The element types the format libraries hand out (host byte order).
enum class StoredType { UInt8, Int8, UInt16, Int16, UInt32, Int32, UInt64, Int64, Float32, Float64 };

std::size_t bytesPerValue(StoredType type);
const char* toString(StoredType type);
/// lwv's own type of the same name, if there is one.
std::optional<lwv::ScalarType> asScalarType(StoredType type);

/// real = slope · stored + intercept.
struct LinearMap {
  double slope = 1.0;
  double intercept = 0.0;
  bool isIdentity() const { return slope == 1.0 && intercept == 0.0; }
};

struct RealVoxels {
  lwv::ScalarType type = lwv::ScalarType::UInt8;
  std::vector<std::byte> bytes;  ///< host order, same voxel order as the stored ones
};

/// Converts stored voxels to real values. `maps` holds one map per slab of `slabVoxels`
/// consecutive voxels (DICOM: one per slice, each slice may have its own rescale), or a single map
/// for all. Throws InputError naming `what` when a map is not finite (or its slope is 0).
RealVoxels toRealValues(std::span<const std::byte> stored, StoredType type, std::span<const LinearMap> maps,
                        std::size_t slabVoxels, const std::string& what);

}  // namespace lwv::kernel
