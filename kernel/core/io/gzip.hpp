// Decompression of gzip (and zlib) payloads, bounded by the size the header promises, so a
// corrupt or hostile file can never make lwv allocate more than the volume it claims to be.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lwv::kernel {

/// Inflates the gzip/zlib stream that starts at byte `offset` of `file` and returns exactly
/// `expectedBytes` bytes. Throws InputError naming `what` if the stream is corrupt, ends early
/// ("truncated") or holds more data than expected.
std::vector<std::byte> inflateFile(const std::filesystem::path& file, std::uint64_t offset,
                                   std::uint64_t expectedBytes, const std::string& what);

/// deflate's largest ratio is 1032:1 (258 bytes per 2 bits of a maximal match), so a compressed
/// payload of `compressedBytes` cannot hold more than about 1032 × that. Throws InputError naming
/// `what` when a header promises more: the promise is refused before anything of its size is
/// allocated.
void checkInflatable(std::uint64_t compressedBytes, std::uint64_t expectedBytes, const std::string& what);

}  // namespace lwv::kernel
