// What the 2-D histogram panel counts: the space (IS: intensity × SUSAN response, IGM: intensity ×
// gradient magnitude), the SUSAN parameters, and the branches whose voxels count (none: all). The
// histogram is made on a worker (model/latest_job_worker.hpp) once per bundle and request.
#pragma once

#include <vector>

#include "features/histogram2d.hpp"
#include "model/feature_fields.hpp"

namespace lwv::studio {

struct Histogram2DRequest {
  kernel::FeatureSpace space = kernel::FeatureSpace::IntensitySusan;
  kernel::SusanParams susan;
  std::vector<lwv::BranchId> branches;  ///< ascending; empty = every voxel
  bool operator==(const Histogram2DRequest&) const = default;
  const char* property() const { return space == kernel::FeatureSpace::IntensitySusan ? "susan" : "gradient"; }
};

/// The histogram as `lwv histogram2d --space is|igm [--branches ...]` counts it: the IS space
/// without the border voxels whose SUSAN mask leaves the grid; branch ids the bundle lacks (made by
/// a split) count nothing. Slow (a pass over the volume, and the field the first time): a worker's.
kernel::Histogram2D histogramOf(FeatureFields& fields, const Histogram2DRequest& request);

}  // namespace lwv::studio
