// The kernel's owning scalar volume. Plugins only ever see its VolumeView.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv::kernel {

/// What to do with NaN and ±Inf voxels of float data. Replace: +Inf → the largest finite value,
/// −Inf and NaN → the smallest finite value (so they join the background), counted in
/// Volume::nonFinite. Reject: refuse the volume.
enum class NonFinitePolicy { Replace, Reject };

/// Where the grid lies in the patient's (or the world's) space, as the file said: world point of
/// voxel (i, j, k) = origin + direction · (i·sx, j·sy, k·sz). Patient space is DICOM's LPS (+x
/// towards the patient's left, +y posterior, +z superior), also ITK's and MetaImage's; NIfTI's
/// RAS is turned into it. The voxels keep the file's own index order: this only says how it lies.
struct Orientation {
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  /// Column-major 3×3: column a is the unit direction of index axis a.
  std::array<double, 9> direction{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  bool patient = false;  ///< the file gave a patient orientation (DICOM, NIfTI with a q/sform, …)

  std::array<double, 3> axis(int a) const { return {direction[3 * a], direction[3 * a + 1], direction[3 * a + 2]}; }
};

/// The largest grid the kernel accepts: 2^40 voxels (and 2^31 − 1 per axis).
inline constexpr std::uint64_t kMaxVoxels = std::uint64_t{1} << 40;

struct Volume {
  lwv::Dims dims{0, 0, 0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};
  lwv::ScalarType type = lwv::ScalarType::UInt8;
  std::vector<std::byte> bytes;  ///< host byte order, x fastest
  double minValue = 0.0;         ///< finite range
  double maxValue = 0.0;
  std::uint64_t nonFinite = 0;   ///< NaN/Inf voxels found in the file (then replaced)
  Orientation orientation;       ///< from the file's header where it had one (else the identity)

  std::size_t size() const { return lwv::voxelCount(dims); }
  lwv::VolumeView view() const;
};

/// Checks a grid and returns its voxel count; throws InputError naming `what` if an axis is 0,
/// an axis or the total exceeds the limits above.
std::uint64_t checkedVoxelCount(const lwv::Dims& dims, const std::string& what);

/// Checks spacing (finite, > 0); throws InputError naming `what`.
void checkSpacing(const std::array<double, 3>& spacing, const std::string& what);

/// Computes the finite value range and applies the non-finite policy. `what` names the source
/// in errors.
void finalizeVolume(Volume& volume, NonFinitePolicy policy, const std::string& what);

/// Counts of the voxels' normalized values (VolumeView::normalizedAt) in `bins` equal bins over [0,1].
std::vector<std::uint64_t> valueHistogram(const lwv::VolumeView& volume, std::size_t bins = 256);

/// Builds a volume from values (tests, synthetic data): converts to `type` with rounding and
/// clamping and finalizes it.
Volume makeVolume(const lwv::Dims& dims, lwv::ScalarType type, const std::vector<double>& values,
                  std::array<double, 3> spacing = {1.0, 1.0, 1.0});

}  // namespace lwv::kernel
