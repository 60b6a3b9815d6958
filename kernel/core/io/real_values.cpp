#include "core/io/real_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/common/input_error.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel {

std::size_t bytesPerValue(StoredType type) {
  switch (type) {
    case StoredType::UInt8: case StoredType::Int8: return 1;
    case StoredType::UInt16: case StoredType::Int16: return 2;
    case StoredType::UInt32: case StoredType::Int32: case StoredType::Float32: return 4;
    case StoredType::UInt64: case StoredType::Int64: case StoredType::Float64: return 8;
  }
  return 1;
}

const char* toString(StoredType type) {
  switch (type) {
    case StoredType::UInt8: return "uint8";
    case StoredType::Int8: return "int8";
    case StoredType::UInt16: return "uint16";
    case StoredType::Int16: return "int16";
    case StoredType::UInt32: return "uint32";
    case StoredType::Int32: return "int32";
    case StoredType::UInt64: return "uint64";
    case StoredType::Int64: return "int64";
    case StoredType::Float32: return "float32";
    case StoredType::Float64: return "float64";
  }
  return "unknown";
}

std::optional<lwv::ScalarType> asScalarType(StoredType type) {
  switch (type) {
    case StoredType::UInt8: return lwv::ScalarType::UInt8;
    case StoredType::UInt16: return lwv::ScalarType::UInt16;
    case StoredType::Int16: return lwv::ScalarType::Int16;
    case StoredType::Float32: return lwv::ScalarType::Float32;
    default: return std::nullopt;
  }
}

namespace {

bool isInteger(double x) { return std::isfinite(x) && std::floor(x) == x; }

bool isIntegerType(StoredType t) { return t != StoredType::Float32 && t != StoredType::Float64; }

template <typename S>
const S* valuesOf(std::span<const std::byte> stored) {
  return reinterpret_cast<const S*>(stored.data());
}

const LinearMap& mapOfVoxel(std::span<const LinearMap> maps, std::size_t slabVoxels, std::size_t i) {
  return maps.size() == 1 ? maps[0] : maps[std::min(i / slabVoxels, maps.size() - 1)];
}

/// The range of the real values of an integer type (maps of integer slope and intercept only).
template <typename S>
std::pair<double, double> realRange(std::span<const std::byte> stored, std::span<const LinearMap> maps,
                                    std::size_t slabVoxels) {
  const S* p = valuesOf<S>(stored);
  const std::size_t n = stored.size() / sizeof(S);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const std::size_t slab = maps.size() == 1 ? std::max<std::size_t>(n, 1) : slabVoxels;
  for (std::size_t start = 0; start < n; start += slab) {
    const std::size_t end = std::min(n, start + slab);
    const auto [mn, mx] = std::minmax_element(p + start, p + end);
    const LinearMap& m = mapOfVoxel(maps, slabVoxels, start);
    const double a = m.slope * static_cast<double>(*mn) + m.intercept;
    const double b = m.slope * static_cast<double>(*mx) + m.intercept;
    lo = std::min({lo, a, b});
    hi = std::max({hi, a, b});
  }
  return {lo, hi};
}

template <typename T>
bool fits(double lo, double hi) {
  return lo >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
         hi <= static_cast<double>(std::numeric_limits<T>::max());
}

template <typename S>
lwv::ScalarType integerTarget(StoredType stored, std::span<const std::byte> bytes, std::span<const LinearMap> maps,
                              std::size_t slabVoxels) {
  const std::pair<double, double> range = realRange<S>(bytes, maps, slabVoxels);
  const double lo = range.first, hi = range.second;  // (clang 14 cannot capture structured bindings)
  const auto own = asScalarType(stored);
  auto holds = [&](lwv::ScalarType t) {
    switch (t) {
      case lwv::ScalarType::UInt8: return fits<std::uint8_t>(lo, hi);
      case lwv::ScalarType::UInt16: return fits<std::uint16_t>(lo, hi);
      case lwv::ScalarType::Int16: return fits<std::int16_t>(lo, hi);
      case lwv::ScalarType::Float32: return hi - lo < double{1 << 24} && std::abs(lo) <= double{1 << 24} &&
                                            std::abs(hi) <= double{1 << 24};
    }
    return false;
  };
  if (own && holds(*own)) return *own;
  for (const auto t : {lwv::ScalarType::UInt8, lwv::ScalarType::UInt16, lwv::ScalarType::Int16})
    if (holds(t)) return t;
  return lwv::ScalarType::Float32;  // exact up to 2^24; beyond that the nearest float
}

/// double → T; for float, values beyond its range become ±Inf explicitly (a plain cast of them
/// is undefined), so that the volume's non-finite count reports them.
template <typename T>
T narrow(double x) {
  if constexpr (std::is_same_v<T, float>) {
    constexpr double kMax = std::numeric_limits<float>::max();
    if (x > kMax) return std::numeric_limits<float>::infinity();
    if (x < -kMax) return -std::numeric_limits<float>::infinity();
  }
  return static_cast<T>(x);
}

template <typename S, typename T>
void convert(std::span<const std::byte> stored, std::span<const LinearMap> maps, std::size_t slabVoxels,
             std::vector<std::byte>& out, const std::string& what) {
  const S* p = valuesOf<S>(stored);
  const std::size_t n = stored.size() / sizeof(S);
  memory::ensureFits(what, "converting the voxels to real values", n * sizeof(T));  // the stored ones are held meanwhile
  out.resize(n * sizeof(T));
  T* q = reinterpret_cast<T*>(out.data());
  const std::size_t slab = maps.size() == 1 ? std::max<std::size_t>(n, 1) : slabVoxels;
  for (std::size_t start = 0; start < n; start += slab) {
    const LinearMap& m = mapOfVoxel(maps, slabVoxels, start);
    const std::size_t end = std::min(n, start + slab);
    if (m.isIdentity()) {
      for (std::size_t i = start; i < end; ++i) q[i] = narrow<T>(static_cast<double>(p[i]));
    } else {
      for (std::size_t i = start; i < end; ++i)
        q[i] = narrow<T>(m.slope * static_cast<double>(p[i]) + m.intercept);
    }
  }
}

template <typename S>
RealVoxels realValuesOf(StoredType type, std::span<const std::byte> stored, std::span<const LinearMap> maps,
                        std::size_t slabVoxels, const std::string& what) {
  bool integral = isIntegerType(type);
  for (const LinearMap& m : maps) integral = integral && isInteger(m.slope) && isInteger(m.intercept);
  RealVoxels r;
  r.type = integral ? integerTarget<S>(type, stored, maps, slabVoxels) : lwv::ScalarType::Float32;
  switch (r.type) {
    case lwv::ScalarType::UInt8: convert<S, std::uint8_t>(stored, maps, slabVoxels, r.bytes, what); break;
    case lwv::ScalarType::UInt16: convert<S, std::uint16_t>(stored, maps, slabVoxels, r.bytes, what); break;
    case lwv::ScalarType::Int16: convert<S, std::int16_t>(stored, maps, slabVoxels, r.bytes, what); break;
    case lwv::ScalarType::Float32: convert<S, float>(stored, maps, slabVoxels, r.bytes, what); break;
  }
  return r;
}

}  // namespace

RealVoxels toRealValues(std::span<const std::byte> stored, StoredType type, std::span<const LinearMap> maps,
                        std::size_t slabVoxels, const std::string& what) {
  const LinearMap identity;
  if (maps.empty()) maps = std::span<const LinearMap>(&identity, 1);
  for (const LinearMap& m : maps)
    if (!std::isfinite(m.slope) || !std::isfinite(m.intercept) || m.slope == 0.0)
      throw InputError(what, "rescale slope " + std::to_string(m.slope) + " and intercept " +
                                 std::to_string(m.intercept) + " are not a usable linear map");
  if (slabVoxels == 0) slabVoxels = 1;
  // A type's data whose length is not a whole number of values is a reader's bug, not input.
  switch (type) {
    case StoredType::UInt8: return realValuesOf<std::uint8_t>(type, stored, maps, slabVoxels, what);
    case StoredType::Int8: return realValuesOf<std::int8_t>(type, stored, maps, slabVoxels, what);
    case StoredType::UInt16: return realValuesOf<std::uint16_t>(type, stored, maps, slabVoxels, what);
    case StoredType::Int16: return realValuesOf<std::int16_t>(type, stored, maps, slabVoxels, what);
    case StoredType::UInt32: return realValuesOf<std::uint32_t>(type, stored, maps, slabVoxels, what);
    case StoredType::Int32: return realValuesOf<std::int32_t>(type, stored, maps, slabVoxels, what);
    case StoredType::UInt64: return realValuesOf<std::uint64_t>(type, stored, maps, slabVoxels, what);
    case StoredType::Int64: return realValuesOf<std::int64_t>(type, stored, maps, slabVoxels, what);
    case StoredType::Float32: return realValuesOf<float>(type, stored, maps, slabVoxels, what);
    case StoredType::Float64: return realValuesOf<double>(type, stored, maps, slabVoxels, what);
  }
  return {};
}

}  // namespace lwv::kernel
