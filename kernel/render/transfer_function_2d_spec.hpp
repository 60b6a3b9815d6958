// 2-D transfer functions as files (lwv render --tf2d W.json):
// {"property":"susan"|"gradient", "susan":{"radius":4,"threshold":10,"k":0.75},
//  "widgets":[{"shape":"rectangle"|"trapezoid", "intensity":[x0,x1], "property":[y0,y1],
//              "top":[tx0,tx1] (trapezoids: the intensity interval at y1), "color":[r,g,b],
//              "opacity":a, "branches":[ids] (optional: confine to these branches)}]}
// All coordinates normalized to [0,1]: intensity over the value range, the property over
// [0, its maximum] (as the 2-D histograms' axes). At most 32 widgets.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include <lwv/transfer_function_2d.hpp>

#include "features/susan.hpp"

namespace lwv::kernel {

struct TransferFunction2DSpec {
  std::string property = "susan";  ///< "susan" or "gradient"
  SusanParams susan;
  lwv::TransferFunction2D function;
  /// Field for field, every widget's (exact: undo and replay compare with it).
  bool operator==(const TransferFunction2DSpec& other) const;
};

bool sameWidget(const lwv::TransferWidget2D& a, const lwv::TransferWidget2D& b);

/// Names the second property and its parameters ("gradient", "susan 4 10 0.75"): two specs read
/// the same per-voxel bytes exactly when their keys are equal.
std::string propertyKey(const std::string& property, const SusanParams& susan);
inline std::string propertyKey(const TransferFunction2DSpec& spec) { return propertyKey(spec.property, spec.susan); }

/// The spec as the JSON parseTransferFunction2D reads back to an equal spec (floats kept exactly).
nlohmann::json transferFunction2DJson(const TransferFunction2DSpec& spec);
/// The spec as parseTransferFunction2D reads it from a parsed JSON value.
TransferFunction2DSpec transferFunction2DFrom(const nlohmann::json& value, const std::string& what);

/// Throws InputError naming `what` and the offending widget.
TransferFunction2DSpec parseTransferFunction2D(const std::string& json, const std::string& what);
TransferFunction2DSpec readTransferFunction2D(const std::filesystem::path& file);

}  // namespace lwv::kernel
