// The tables as a regular step of float marching uses them: per row and bin the styled colour
// and the opacity already corrected for the step, as one 16-byte entry, with the first and last
// bin repeated at the row's ends so that a lookup needs no clamping of its two bins. The same
// numbers as TableCopy::lookup's colour and pre-corrected opacity, in one 4-wide lerp.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "packed_voxels.hpp"  // Float4
#include "transfer_table.hpp"

namespace lwv::cpu {

class StepTable {
 public:
  bool empty() const { return entries_.empty(); }

  /// From the table's effective entries and their corrected opacities (empty: cleared).
  void build(const rendering::TableCopy& t) {
    entries_.clear();
    if (t.corrected.size() != t.effective.size() || t.rows == 0 || t.bins == 0) return;
    bins_ = t.bins;
    entries_.resize(t.rows * (t.bins + 2));
    for (std::size_t r = 0; r < t.rows; ++r)
      for (std::size_t k = 0; k < t.bins + 2; ++k) {
        const std::size_t b = std::clamp<std::size_t>(k, 1, t.bins) - 1, i = r * t.bins + b;
        const lwv::Rgba& e = t.effective[i];
        entries_[r * (t.bins + 2) + k] = {e.r, e.g, e.b, t.corrected[i]};
      }
  }

  /// {r, g, b, corrected opacity} of `row` at normalized `value`: linear between bin centres.
  [[gnu::always_inline]] Float4 lookup(std::size_t row, float value) const {
    // Position among the bin centres, plus one for the padding entry: ≥ 0.5, so truncation floors.
    const float x = std::clamp(value, 0.f, 1.f) * static_cast<float>(bins_) + 0.5f;
    const auto i = static_cast<std::size_t>(x);
    const float f = x - static_cast<float>(i);
    const Entry* p = entries_.data() + row * (bins_ + 2) + i;
    Float4 a, b;
    __builtin_memcpy(&a, p, sizeof a);
    __builtin_memcpy(&b, p + 1, sizeof b);
    return a + f * (b - a);
  }

 private:
  struct alignas(16) Entry {
    float r, g, b, corrected;
  };
  std::vector<Entry> entries_;
  std::size_t bins_ = 0;
};

}  // namespace lwv::cpu
