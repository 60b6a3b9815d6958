// The CRC-32 (zlib's) of a byte range of any length: what the bundle's sections and the SUSAN
// cache check their contents by.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lwv::kernel {

std::uint32_t crc32Of(const void* data, std::size_t size);

}  // namespace lwv::kernel
