// The second properties of the 2-D transfer-function spaces for one bundle — the SUSAN response
// (per parameters) and the gradient magnitude, one byte per voxel — each computed once, by the
// first worker that asks, and shared: the 2-D histogram panel counts over them and the renderer
// reads the one the 2-D widgets are drawn over. Computing one takes seconds on a CT (SUSAN of a
// 256³ volume: about a second on two cores), so never on the GUI thread: find() is for it.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "bundle/bundle.hpp"
#include "features/histogram2d.hpp"

namespace lwv::studio {

class FeatureFields {
 public:
  explicit FeatureFields(std::shared_ptr<const kernel::Bundle> bundle);

  /// The field of `property` ("susan" or "gradient"; SUSAN with `susan`), computed now if no one
  /// has yet (a worker's call: it may take seconds). Throws InputError for bad SUSAN parameters.
  std::shared_ptr<const kernel::FeatureField> get(const std::string& property, const kernel::SusanParams& susan);
  /// The field if it was computed already, else null (any thread: never waits for a computation).
  std::shared_ptr<const kernel::FeatureField> find(const std::string& property, const kernel::SusanParams& susan) const;
  const std::shared_ptr<const kernel::Bundle>& bundle() const { return bundle_; }

 private:
  std::shared_ptr<const kernel::Bundle> bundle_;
  std::mutex computing_;  // one computation at a time: two askers of one field compute it once
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const kernel::FeatureField>> fields_;
};

}  // namespace lwv::studio
