// Fuzzes the arrangement of DICOM slices (io/dicom/slice_geometry.hpp): positions, orientations
// and spacings from the input's bytes, as hostile headers give them (NaN, zero, huge, duplicate).
// Either a regular grid comes back, whose order is a permutation of the slices, or InputError.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/common/input_error.hpp"
#include "core/io/dicom/slice_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using lwv::kernel::dicom::SliceHeader;
  constexpr std::size_t kDoubles = 3 + 6 + 2;
  constexpr std::size_t kRecord = kDoubles * sizeof(double) + 2 * sizeof(std::uint16_t);
  std::vector<SliceHeader> slices;
  for (std::size_t at = 0; at + kRecord <= size && slices.size() < 64; at += kRecord) {
    double d[kDoubles];
    std::memcpy(d, data + at, sizeof d);
    std::uint16_t rc[2];
    std::memcpy(rc, data + at + sizeof d, sizeof rc);
    SliceHeader s;
    std::copy(d, d + 3, s.position.begin());
    std::copy(d + 3, d + 9, s.orientation.begin());
    std::copy(d + 9, d + 11, s.pixelSpacing.begin());
    s.rows = rc[0];
    s.columns = rc[1];
    slices.push_back(s);
  }
  try {
    const auto g = lwv::kernel::dicom::arrangeSlices(slices, "fuzz");
    std::vector<std::size_t> order = g.order;
    std::sort(order.begin(), order.end());
    for (std::size_t i = 0; i < order.size(); ++i)
      if (order[i] != i) std::abort();
    for (double s : g.spacing)
      if (!(s > 0.0)) std::abort();
  } catch (const lwv::kernel::InputError&) {
  }
  return 0;
}
