// CIE L*a*b* (D65) for blending user colours as the paper does (Guo & Yuan §6.3): a blend that
// moves perceptually evenly, whatever the two colours. Colours are linear RGB in [0,1].
#pragma once

#include <array>

namespace lwv::kernel {

using Rgb = std::array<double, 3>;

Rgb linearRgbToLab(const Rgb& rgb);
Rgb labToLinearRgb(const Rgb& lab);  ///< clamped to [0,1]

/// The colour a fraction t ∈ [0,1] of the way from `from` to `to`, interpolated in L*a*b*.
Rgb blendInLab(const Rgb& from, const Rgb& to, double t);

}  // namespace lwv::kernel
