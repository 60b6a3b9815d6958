#include "topology/vertex_order.hpp"

#include <array>

namespace lwv::kernel::topology {

std::uint32_t sortableKey(const lwv::VolumeView& v, std::size_t i) {
  switch (v.type) {
    case lwv::ScalarType::UInt8: return keyOfValue(static_cast<const std::uint8_t*>(v.data)[i]);
    case lwv::ScalarType::UInt16: return keyOfValue(static_cast<const std::uint16_t*>(v.data)[i]);
    case lwv::ScalarType::Int16: return keyOfValue(static_cast<const std::int16_t*>(v.data)[i]);
    case lwv::ScalarType::Float32: return keyOfValue(static_cast<const float*>(v.data)[i]);
  }
  return 0;
}

std::vector<std::uint32_t> sortByKey(const std::vector<std::uint32_t>& keys) {
  const std::size_t n = keys.size();
  std::vector<std::uint32_t> order(n), scratch(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  if (n == 0) return order;
  for (int pass = 0; pass < 4; ++pass) {  // 8 bits per pass, least significant first: stable
    const int shift = 8 * pass;
    std::array<std::uint32_t, 257> start{};
    for (std::size_t i = 0; i < n; ++i) ++start[((keys[i] >> shift) & 0xFF) + 1];
    if (start[1 + ((keys[0] >> shift) & 0xFF)] == n) continue;  // all equal in this digit
    for (int b = 1; b <= 256; ++b) start[b] += start[b - 1];
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t v = order[i];
      scratch[start[(keys[v] >> shift) & 0xFF]++] = v;
    }
    order.swap(scratch);
  }
  return order;
}

std::vector<Vertex> sortVertices(const lwv::VolumeView& v) {
  std::vector<std::uint32_t> keys(v.size());
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = sortableKey(v, i);
  return sortByKey(keys);
}

}  // namespace lwv::kernel::topology
