// A per-voxel array stored by bricks (bundle format 3, issue 28): the grid cut into bricks of
// 64³ voxels (smaller at the far faces), each brick's bytes shuffled (every element's first
// byte, then every second byte, …: runs of equal high bytes that zstd then packs) and compressed
// alone with zstd, so that one brick can be read and checked without the others. Encoded and
// decoded on several threads, a brick per task.
//
// Payload layout (little-endian): u32 element size, u32 brick edge, u64 brick count, then per
// brick u64 compressed size and u32 CRC-32 of its compressed bytes, then the bricks in order
// (x fastest over the brick grid), one zstd frame each.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv::kernel::bricks {

inline constexpr std::uint32_t kBrickEdge = 64;
/// The bricks of a list (the branch records, the segments' branches): runs of 256 Ki elements.
inline constexpr std::uint32_t kListBrick = 1u << 18;

/// The bricks of a grid and the voxels of each.
struct BrickGrid {
  lwv::Dims dims{0, 0, 0};
  std::uint32_t edge = kBrickEdge;
  std::array<std::uint64_t, 3> count{0, 0, 0};  ///< bricks per axis
  explicit BrickGrid(const lwv::Dims& d, std::uint32_t e = kBrickEdge);
  std::uint64_t bricks() const { return count[0] * count[1] * count[2]; }
  /// The brick's first voxel and its extent on each axis.
  void extent(std::uint64_t brick, std::array<std::uint32_t, 3>& origin, std::array<std::uint32_t, 3>& size) const;
};

struct EncodeOptions {
  int level = 1;         ///< zstd's: 1 is the fastest of the positive levels (docs/big-volumes.md)
  unsigned threads = 0;  ///< 0: every core (at most 16)
  std::uint32_t edge = kBrickEdge;
};

/// The payload of an array of `elementSize`-byte elements over `dims` (x fastest).
std::string encode(const void* data, std::size_t elementSize, const lwv::Dims& dims, const EncodeOptions& options = {});

/// What the bundle's section header checks of a bricked section: the CRC-32 of its brick table
/// (header and entries), which holds every brick's own CRC, checked as the brick is decoded.
std::uint32_t tableCrc(std::string_view payload);

/// Decodes a payload into `out` (voxelCount(dims) · elementSize bytes). Throws InputError(what,
/// "corrupt: section 'TAG' …") for a payload that does not describe exactly this array.
void decode(std::string_view payload, void* out, std::size_t elementSize, const lwv::Dims& dims, const std::string& tag,
            const std::string& what, unsigned threads = 0, std::uint32_t edge = kBrickEdge);

/// A list of `count` elements (a grid of count × 1 × 1 in bricks of kListBrick), its count first (u64).
std::string encodeList(const void* data, std::size_t elementSize, std::size_t count, const EncodeOptions& options = {});
/// The list's bytes; at most `maxCount` elements (what the bundle can refer to), else corrupt.
std::string decodeList(std::string_view payload, std::size_t elementSize, std::uint64_t maxCount, const std::string& tag,
                       const std::string& what);

/// One brick alone, as the brick's voxels (x fastest within the brick): what a view or an edit of
/// a part of the volume reads. Checks the brick's CRC.
std::vector<std::byte> decodeBrick(std::string_view payload, std::uint64_t brick, std::size_t elementSize,
                                   const lwv::Dims& dims, const std::string& tag, const std::string& what);

}  // namespace lwv::kernel::bricks
