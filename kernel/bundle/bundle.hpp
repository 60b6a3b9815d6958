// The preprocessed bundle (.lwv): volume, labels, the simplified branch list, and — so that the
// number of branches can change by relabelling alone — the full branch decomposition and each
// voxel's contour-tree segment.
//
// File layout (little-endian): "LWVBUNDL", u32 format version, u32 section count, then sections
// of [4-byte tag][u64 payload size][u32 CRC-32 of the payload][payload], ending with an "END "
// section whose payload is the CRC-32 of all earlier section CRCs. Written through OutputFile
// (io/atomic_file.hpp: a temporary in the same folder renamed over the target), so a crash never
// leaves half a bundle; a truncated, corrupt or foreign file is refused with the reason.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <lwv/branch.hpp>

#include "topology/simplification.hpp"
#include "features/susan.hpp"
#include "topology/topology.hpp"
#include "core/volume/volume.hpp"

namespace lwv::kernel {

/// Version 2 added the plateau depth and hypervolume of each branch and the grown voxels of
/// plateau blobs (section GROW); version 3 stores the per-voxel sections (VOXL, SEGM, LABL) by
/// bricks compressed with zstd (bundle/bricked_array.hpp, issue 28). Versions 1 and 2 are still
/// read (version 1's hypervolumes recomputed); others are refused with their number.
inline constexpr std::uint32_t kBundleFormatVersion = 3;

struct Bundle {
  Volume volume;
  std::string source;                        ///< file name the volume was read from
  topology::SimplifyParams params;           ///< what the labels were made with
  topology::Ties ties = topology::Ties::Geometry;  ///< how the tree's order broke ties (fixed at preprocessing)
  std::vector<std::uint32_t> voxelSegment;   ///< per voxel
  topology::Decomposition decomposition;     ///< full
  std::vector<lwv::BranchId> labels;         ///< per voxel, ids of `branches`
  lwv::BranchList branches;                  ///< the simplified decomposition
  std::vector<topology::BranchMeasures> measures;  ///< of each of `branches`
  double noiseFloor = 0.0;                         ///< the persistence a significant branch exceeds
  std::uint64_t criticalNodes = 0;
  /// The 3-D SUSAN field, when it was computed (on demand: bundle/susan_cache.hpp, which caches it
  /// beside the bundle); bundles of earlier versions may carry it in the optional section SUSN.
  std::optional<SusanField> susan;

  /// Re-simplifies the full decomposition and relabels every voxel (no tree is recomputed).
  void relabel(const topology::SimplifyParams& params);
};

/// Builds a bundle from a volume (preprocessing), labels included.
Bundle makeBundle(Volume volume, std::string source, const topology::SimplifyParams& params,
                  const topology::Progress& progress = {}, topology::StageTimings* timings = nullptr,
                  topology::Ties ties = topology::Ties::Geometry);

/// How a bundle is written: format 3 (compressed by bricks) unless asked for format 2 (raw, as
/// lwv wrote before issue 28: for comparisons in `lwv bench bundle` and tests of old bundles).
struct BundleWriteOptions {
  std::uint32_t version = kBundleFormatVersion;  ///< 2 or 3
  int level = 1;                                 ///< zstd's level (format 3)
  unsigned threads = 0;                          ///< compressing threads; 0: every core (at most 16)
};

/// Atomic: the target is either the complete new bundle or untouched. Throws InputError.
void writeBundle(const Bundle& bundle, const std::filesystem::path& file, const BundleWriteOptions& options = {});

/// Throws InputError naming the file and the reason (no such file, not a bundle, other format
/// version, truncated, checksum mismatch in a named section, inconsistent contents).
Bundle readBundle(const std::filesystem::path& file);

}  // namespace lwv::kernel
