#include "model/histogram2d_request.hpp"

namespace lwv::studio {

kernel::Histogram2D histogramOf(FeatureFields& fields, const Histogram2DRequest& request) {
  const kernel::Bundle& bundle = *fields.bundle();
  const auto field = fields.get(request.property(), request.susan);
  kernel::HistogramMask mask;
  if (request.space == kernel::FeatureSpace::IntensitySusan) mask.borderReach = kernel::susanReach(request.susan.radius);
  mask.labels = &bundle.labels;
  for (lwv::BranchId b : request.branches)
    if (b < bundle.branches.size()) mask.branches.push_back(b);
  if (!request.branches.empty() && mask.branches.empty()) mask.branches.push_back(static_cast<lwv::BranchId>(bundle.branches.size()));  // none of the bundle's: count nothing
  return kernel::histogram2d(bundle.volume, *field, request.space, mask);
}

}  // namespace lwv::studio
