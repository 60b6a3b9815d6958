#include "core/volume/volume.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

lwv::VolumeView Volume::view() const {
  lwv::VolumeView v;
  v.dims = dims;
  v.spacing = spacing;
  v.type = type;
  v.data = bytes.data();
  v.minValue = minValue;
  v.maxValue = maxValue;
  return v;
}

std::uint64_t checkedVoxelCount(const lwv::Dims& dims, const std::string& what) {
  std::uint64_t count = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const std::uint64_t n = dims[axis];
    if (n == 0) throw InputError(what, "dimension " + std::to_string(axis) + " is 0");
    if (n > std::uint64_t{std::numeric_limits<std::int32_t>::max()})
      throw InputError(what, "dimension " + std::to_string(n) + " is too large");
    count *= n;  // ≤ 2^31 · 2^40 before the check below fails: no overflow in 64 bits
    if (count > kMaxVoxels)
      throw InputError(what, "grid " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                                 std::to_string(dims[2]) + " exceeds the limit of 2^40 voxels");
  }
  return count;
}

void checkSpacing(const std::array<double, 3>& spacing, const std::string& what) {
  for (double s : spacing)
    if (!std::isfinite(s) || !(s > 0.0))
      throw InputError(what, "spacing must be finite and positive");
}

namespace {

template <typename T>
void computeRange(const Volume& v, double& lo, double& hi) {
  const T* p = reinterpret_cast<const T*>(v.bytes.data());
  const auto [mn, mx] = std::minmax_element(p, p + v.size());
  lo = static_cast<double>(*mn);
  hi = static_cast<double>(*mx);
}

void finalizeFloat(Volume& v, NonFinitePolicy policy, const std::string& what) {
  float* p = reinterpret_cast<float*>(v.bytes.data());
  const std::size_t n = v.size();
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  std::uint64_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = p[i];
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    } else {
      ++bad;
    }
  }
  if (bad && policy == NonFinitePolicy::Reject)
    throw InputError(what, std::to_string(bad) + " voxels are NaN or infinite");
  if (bad == n) lo = hi = 0.0f;  // nothing finite: a constant zero volume
  if (bad) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(p[i])) p[i] = (p[i] == std::numeric_limits<float>::infinity()) ? hi : lo;
  }
  v.minValue = lo;
  v.maxValue = hi;
  v.nonFinite = bad;
}

template <typename T>
void store(std::byte* out, std::size_t i, double x) {
  T t;
  if constexpr (std::is_floating_point_v<T>) {
    t = static_cast<T>(x);
  } else {
    const double lo = std::numeric_limits<T>::min(), hi = std::numeric_limits<T>::max();
    t = static_cast<T>(std::clamp(std::round(x), lo, hi));
  }
  std::memcpy(out + i * sizeof(T), &t, sizeof(T));
}

}  // namespace

void finalizeVolume(Volume& v, NonFinitePolicy policy, const std::string& what) {
  v.nonFinite = 0;
  switch (v.type) {
    case lwv::ScalarType::UInt8: computeRange<std::uint8_t>(v, v.minValue, v.maxValue); break;
    case lwv::ScalarType::UInt16: computeRange<std::uint16_t>(v, v.minValue, v.maxValue); break;
    case lwv::ScalarType::Int16: computeRange<std::int16_t>(v, v.minValue, v.maxValue); break;
    case lwv::ScalarType::Float32: finalizeFloat(v, policy, what); break;
  }
}

Volume makeVolume(const lwv::Dims& dims, lwv::ScalarType type, const std::vector<double>& values,
                  std::array<double, 3> spacing) {
  Volume v;
  v.dims = dims;
  v.spacing = spacing;
  v.type = type;
  const std::uint64_t n = checkedVoxelCount(dims, "synthetic volume");
  if (values.size() != n) throw InputError("synthetic volume", "value count does not match the grid");
  v.bytes.resize(n * lwv::bytesPerVoxel(type));
  for (std::size_t i = 0; i < n; ++i) {
    switch (type) {
      case lwv::ScalarType::UInt8: store<std::uint8_t>(v.bytes.data(), i, values[i]); break;
      case lwv::ScalarType::UInt16: store<std::uint16_t>(v.bytes.data(), i, values[i]); break;
      case lwv::ScalarType::Int16: store<std::int16_t>(v.bytes.data(), i, values[i]); break;
      case lwv::ScalarType::Float32: store<float>(v.bytes.data(), i, values[i]); break;
    }
  }
  finalizeVolume(v, NonFinitePolicy::Replace, "synthetic volume");
  return v;
}

std::vector<std::uint64_t> valueHistogram(const lwv::VolumeView& volume, std::size_t bins) {
  std::vector<std::uint64_t> histogram(bins, 0);
  const int last = static_cast<int>(bins) - 1;
  for (std::size_t i = 0; i < volume.size(); ++i)
    ++histogram[static_cast<std::size_t>(std::min(last, static_cast<int>(volume.normalizedAt(i) * static_cast<double>(bins))))];
  return histogram;
}

}  // namespace lwv::kernel
