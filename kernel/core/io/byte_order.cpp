#include "core/io/byte_order.hpp"

#include <algorithm>
#include <bit>

namespace lwv::kernel {

void toHostOrder(std::vector<std::byte>& bytes, lwv::ScalarType type, bool fileIsBigEndian) {
  const bool hostIsBigEndian = std::endian::native == std::endian::big;
  const std::size_t width = lwv::bytesPerVoxel(type);
  if (width == 1 || fileIsBigEndian == hostIsBigEndian) return;
  for (std::size_t i = 0; i + width <= bytes.size(); i += width)
    std::reverse(bytes.begin() + static_cast<std::ptrdiff_t>(i),
                 bytes.begin() + static_cast<std::ptrdiff_t>(i + width));
}

}  // namespace lwv::kernel
