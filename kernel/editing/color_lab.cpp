#include "editing/color_lab.hpp"

#include <algorithm>
#include <cmath>

namespace lwv::kernel {

namespace {

constexpr double kWhite[3] = {0.95047, 1.0, 1.08883};  // D65
constexpr double kEpsilon = 216.0 / 24389.0, kKappa = 24389.0 / 27.0;

double f(double t) { return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0) / 116.0; }
double fInverse(double t) {
  const double t3 = t * t * t;
  return t3 > kEpsilon ? t3 : (116.0 * t - 16.0) / kKappa;
}

}  // namespace

Rgb linearRgbToLab(const Rgb& c) {
  const double x = 0.4124564 * c[0] + 0.3575761 * c[1] + 0.1804375 * c[2];
  const double y = 0.2126729 * c[0] + 0.7151522 * c[1] + 0.0721750 * c[2];
  const double z = 0.0193339 * c[0] + 0.1191920 * c[1] + 0.9503041 * c[2];
  const double fx = f(x / kWhite[0]), fy = f(y / kWhite[1]), fz = f(z / kWhite[2]);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Rgb labToLinearRgb(const Rgb& lab) {
  const double fy = (lab[0] + 16.0) / 116.0, fx = fy + lab[1] / 500.0, fz = fy - lab[2] / 200.0;
  const double x = kWhite[0] * fInverse(fx), y = kWhite[1] * fInverse(fy), z = kWhite[2] * fInverse(fz);
  const Rgb rgb{3.2404542 * x - 1.5371385 * y - 0.4985314 * z, -0.9692660 * x + 1.8760108 * y + 0.0415560 * z,
                0.0556434 * x - 0.2040259 * y + 1.0572252 * z};
  return {std::clamp(rgb[0], 0.0, 1.0), std::clamp(rgb[1], 0.0, 1.0), std::clamp(rgb[2], 0.0, 1.0)};
}

Rgb blendInLab(const Rgb& from, const Rgb& to, double t) {
  t = std::clamp(t, 0.0, 1.0);
  if (t == 0.0) return from;  // exact ends: the conversion matrices round-trip only to ~1e-7
  if (t == 1.0) return to;
  const Rgb a = linearRgbToLab(from), b = linearRgbToLab(to);
  return labToLinearRgb({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
}

}  // namespace lwv::kernel
