// lwv SDK — the local transfer-function table: the document the user edits.
//
// One row per branch, `bins` columns over the normalized scalar value [0,1] (bin b covers values
// whose normalized value v has floor(v·bins) == b, v = 1 falling into the last bin; lookups
// between bin centres interpolate linearly). Each entry is straight (not premultiplied) linear
// RGB in [0,1] and an alpha that is opacity per ONE voxel of path length; a renderer stepping Δs
// voxels uses α' = 1 − (1 − α)^Δs. Per-branch parameters sit beside the rows.
//
// Threading: a plain value; not synchronized. Renderers receive it by const reference and copy
// what they need before returning.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv {

/// Straight linear RGB + per-voxel opacity, every component in [0,1].
struct Rgba {
  float r = 0.f, g = 0.f, b = 0.f, a = 0.f;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

/// Per-branch rendering parameters edited by the tools.
struct BranchStyle {
  float brightness = 1.0f;   ///< multiplies the shaded colour; ≥ 0
  float silhouette = 0.0f;   ///< 0 = none … 1 = strong darkening/opacity boost where |n·v| is small
  bool hidden = false;       ///< drill-down: the branch contributes nothing
  float ghost = 0.0f;        ///< 0 = normal … 1 = fully ghosted (opacity scaled by 1 − 0.9·ghost)
  friend bool operator==(const BranchStyle&, const BranchStyle&) = default;
};

class TransferFunctionTable {
 public:
  static constexpr std::size_t kMinBins = 256;

  TransferFunctionTable() = default;
  /// `rows` branches × `bins` (≥ kMinBins) entries, all transparent black.
  TransferFunctionTable(std::size_t rows, std::size_t bins)
      : rows_(rows), bins_(std::max(bins, kMinBins)), entries_(rows_ * bins_), styles_(rows_) {}

  std::size_t rows() const noexcept { return rows_; }
  std::size_t bins() const noexcept { return bins_; }

  Rgba& at(std::size_t row, std::size_t bin) { return entries_[row * bins_ + bin]; }
  const Rgba& at(std::size_t row, std::size_t bin) const { return entries_[row * bins_ + bin]; }

  /// The `bins` entries of one branch, contiguous.
  Rgba* row(std::size_t r) { return entries_.data() + r * bins_; }
  const Rgba* row(std::size_t r) const { return entries_.data() + r * bins_; }

  /// Grows or shrinks the table to `rows` branches (a split adds one, its undo removes it); new
  /// rows are transparent black with the default style, the others keep their entries.
  void resizeRows(std::size_t rows) {
    rows_ = rows;
    entries_.resize(rows_ * bins_);
    styles_.resize(rows_);
  }

  BranchStyle& style(std::size_t r) { return styles_[r]; }
  const BranchStyle& style(std::size_t r) const { return styles_[r]; }

  /// Bin of a normalized value v in [0,1] (clamped).
  std::size_t binOf(double v) const noexcept {
    if (!(v > 0.0)) return 0;
    const auto b = static_cast<std::size_t>(v * static_cast<double>(bins_));
    return std::min(b, bins_ - 1);
  }

  friend bool operator==(const TransferFunctionTable&, const TransferFunctionTable&) = default;

 private:
  std::size_t rows_ = 0;
  std::size_t bins_ = 0;
  std::vector<Rgba> entries_;
  std::vector<BranchStyle> styles_;
};

}  // namespace lwv
