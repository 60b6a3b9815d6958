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

#include <lwv/transfer_function_2d.hpp>

#include "features/susan.hpp"

namespace lwv::kernel {

struct TransferFunction2DSpec {
  std::string property = "susan";  ///< "susan" or "gradient"
  SusanParams susan;
  lwv::TransferFunction2D function;
};

/// Throws InputError naming `what` and the offending widget.
TransferFunction2DSpec parseTransferFunction2D(const std::string& json, const std::string& what);
TransferFunction2DSpec readTransferFunction2D(const std::filesystem::path& file);

}  // namespace lwv::kernel
