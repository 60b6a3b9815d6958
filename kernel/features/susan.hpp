// 3-D SUSAN edge response per voxel (the IS paper, §2.1, after Smith & Brady): a spherical mask of
// radius δ around each voxel (offsets with |d| < δ; δ = 4 gives the paper's 251 voxels); the
// similarity of each masked voxel to the nucleus c = exp(−((I_j − I_i)/T)^6); the USAN area
// num = Σ c; the response er = gt − num where num ≤ gt, else 0, with gt = k·num_max. Intensities
// are the volume's values mapped to [0, 255] over its value range, so T is in those units (10 for
// CT, 20 for noisy MR). Border voxels — whose mask leaves the grid — get num = 0, as the paper
// says ("the number of USAN's area is equal to zero"), hence the largest response gt; their
// intensity is that of the air around a scan, so they sit in the IS space's first columns.
#pragma once

#include <cstdint>
#include <vector>

#include "core/volume/volume.hpp"

namespace lwv::kernel {

struct SusanParams {
  double radius = 4.0;     ///< δ in voxels, ≥ 1
  double threshold = 10.0; ///< T in intensity units of [0, 255], > 0
  double k = 0.75;         ///< gt = k · num_max, in (0, 1]
  bool operator==(const SusanParams&) const = default;
};

/// The response per voxel, quantized: 0..255 over [0, maxResponse] (0 = no edge).
struct SusanField {
  SusanParams params;
  double maxResponse = 0.0;  ///< = gt, the largest response possible
  std::vector<std::uint8_t> response;
};

/// The mask's offsets (dx, dy, dz) with dx² + dy² + dz² < δ², the nucleus included.
std::vector<std::array<int, 3>> susanMask(double radius);

/// How far the mask reaches along an axis (3 for δ = 4): voxels nearer the grid's faces than this
/// are border voxels, their mask leaves the grid.
int susanReach(double radius);

/// Computes the field on `threads` threads (0 = one per core). Throws InputError for bad params.
SusanField computeSusan(const Volume& volume, const SusanParams& params, unsigned threads = 0);

/// The unquantized response of one voxel, computed directly from the definition (for tests).
double susanResponseAt(const Volume& volume, const SusanParams& params, std::uint32_t x, std::uint32_t y, std::uint32_t z);

}  // namespace lwv::kernel
