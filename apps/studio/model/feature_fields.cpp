#include "model/feature_fields.hpp"

#include "render/transfer_function_2d_spec.hpp"

namespace lwv::studio {

FeatureFields::FeatureFields(std::shared_ptr<const kernel::Bundle> bundle) : bundle_(std::move(bundle)) {}

std::shared_ptr<const kernel::FeatureField> FeatureFields::find(const std::string& property, const kernel::SusanParams& susan) const {
  std::lock_guard lock(mutex_);
  const auto it = fields_.find(kernel::propertyKey(property, susan));
  return it == fields_.end() ? nullptr : it->second;
}

std::shared_ptr<const kernel::FeatureField> FeatureFields::get(const std::string& property, const kernel::SusanParams& susan) {
  std::lock_guard computing(computing_);
  if (auto field = find(property, susan)) return field;
  // A bundle read from an older file may carry the SUSAN field of these parameters already.
  const auto& b = *bundle_;
  std::shared_ptr<const kernel::FeatureField> field;
  if (property == "gradient") field = std::make_shared<const kernel::FeatureField>(kernel::gradientMagnitude(b.volume));
  else if (b.susan && b.susan->params == susan) field = std::make_shared<const kernel::FeatureField>(kernel::susanFeature(*b.susan));
  else field = std::make_shared<const kernel::FeatureField>(kernel::susanFeature(kernel::computeSusan(b.volume, susan)));
  std::lock_guard lock(mutex_);
  fields_[kernel::propertyKey(property, susan)] = field;
  return field;
}

}  // namespace lwv::studio
