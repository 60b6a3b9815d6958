// Lookups in the local transfer-function table: linear interpolation between bin centres.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <lwv/transfer_function.hpp>

namespace lwv::cpu {

template <typename Real>
struct Rgba4 {
  Real r = 0, g = 0, b = 0, a = 0;
};

/// The renderer's copy of the table (rows × bins, straight RGBA) and per-branch styles.
struct TableCopy {
  std::size_t rows = 0, bins = 0;
  std::vector<lwv::Rgba> entries;
  std::vector<lwv::BranchStyle> styles;

  template <typename Real>
  Rgba4<Real> lookup(lwv::BranchId branch, Real value) const {
    const std::size_t row = std::min<std::size_t>(branch, rows - 1);
    const Real x = std::clamp<Real>(value, 0, 1) * static_cast<Real>(bins) - Real(0.5);
    const Real fl = std::floor(x);
    const auto b0 = static_cast<std::ptrdiff_t>(fl);
    const Real f = x - fl;
    const auto clampBin = [&](std::ptrdiff_t b) {
      return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(b, 0, static_cast<std::ptrdiff_t>(bins) - 1));
    };
    const lwv::Rgba& p = entries[row * bins + clampBin(b0)];
    const lwv::Rgba& q = entries[row * bins + clampBin(b0 + 1)];
    return {p.r + f * (q.r - p.r), p.g + f * (q.g - p.g), p.b + f * (q.b - p.b), p.a + f * (q.a - p.a)};
  }

  /// Largest alpha of a row over the normalized value interval [lo, hi] (interpolation included).
  float maxAlpha(lwv::BranchId branch, float lo, float hi) const {
    const std::size_t row = std::min<std::size_t>(branch, rows - 1);
    const auto bin = [&](float v) {
      return static_cast<std::ptrdiff_t>(std::floor(std::clamp(v, 0.f, 1.f) * static_cast<float>(bins) - 0.5f));
    };
    const std::ptrdiff_t first = std::max<std::ptrdiff_t>(bin(lo), 0);
    const std::ptrdiff_t last = std::min<std::ptrdiff_t>(bin(hi) + 1, static_cast<std::ptrdiff_t>(bins) - 1);
    float m = 0.f;
    for (std::ptrdiff_t b = first; b <= last; ++b) m = std::max(m, entries[row * bins + static_cast<std::size_t>(b)].a);
    return m;
  }
};

}  // namespace lwv::cpu
