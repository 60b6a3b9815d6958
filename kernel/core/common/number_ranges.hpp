// The one table of what every number a user gives lwv may be: CLI options (through
// apps/lwv/commands/number_options.hpp), session values and bundle metadata all check against
// these ranges. NaN compares false with everything, so a check written as `v < lo || v > hi`
// (CLI11's Range and PositiveNumber among them) lets it through: NaN persistence wrote
// "persistence":null into a bundle, NaN zoom rendered blank images. Each check here asks for a
// finite value first.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

namespace lwv::kernel {

struct NumberRange {
  std::string_view name;  ///< as the user knows the value (an option's or a field's name)
  double lo, hi;          ///< inclusive bounds

  bool contains(double v) const { return std::isfinite(v) && v >= lo && v <= hi; }
  /// "a finite number in [lo, hi]"
  std::string describe() const;
};

namespace ranges {
inline constexpr NumberRange kPersistence{"persistence", 0.0, 1.0};  ///< fraction of the value range
inline constexpr NumberRange kZoom{"zoom", 1e-3, 1e3};               ///< 1 frames the volume
inline constexpr NumberRange kAzimuth{"azimuth", -1e6, 1e6};         ///< degrees; any turn, but finite
inline constexpr NumberRange kElevation{"elevation", -90.0, 90.0};   ///< degrees
inline constexpr NumberRange kRoll{"roll", -1e6, 1e6};               ///< degrees about the view direction
inline constexpr NumberRange kPan{"pan", -1e6, 1e6};                 ///< bounding-sphere radii
inline constexpr NumberRange kStep{"step", 1e-3, 64.0};              ///< voxels
inline constexpr NumberRange kEarlyTermination{"ert", 0.0, 1.0};     ///< accumulated opacity
inline constexpr NumberRange kImageScale{"image scale", 0.01, 1.0};  ///< fraction of the viewport
inline constexpr NumberRange kColour{"colour component", 0.0, 1.0};  ///< linear RGB(A)
inline constexpr NumberRange kRmse{"rmse", 1e-9, 1.0};               ///< grey RMSE between frames
inline constexpr NumberRange kSusanRadius{"SUSAN radius", 1.0, 16.0};       ///< voxels
inline constexpr NumberRange kSusanThreshold{"SUSAN threshold", 1e-3, 255.0};  ///< on [0,255]
inline constexpr NumberRange kSusanK{"SUSAN k", 0.01, 1.0};          ///< fraction of the mask
inline constexpr NumberRange kMinBlobDepth{"min blob depth", 0.0, 1e6};  ///< voxels of the smallest spacing
inline constexpr NumberRange kNoiseSigmas{"noise sigmas", 0.0, 1000.0};  ///< noise levels
inline constexpr NumberRange kNoiseFloor{"noise floor", 0.0, 1e300};     ///< volume units
}  // namespace ranges

/// `v` when the range holds it; else throws InputError(what, "NAME must be a finite number in
/// [lo, hi], not V").
double checkedNumber(double v, const NumberRange& range, const std::string& what);

}  // namespace lwv::kernel
