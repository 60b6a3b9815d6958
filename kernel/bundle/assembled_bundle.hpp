// The hand-off of issue 28 item 4: a bundle as a distributed engine would return it — the tree
// once (metadata, the full decomposition's branch records, each segment's branch, the grown
// voxels, the SUSAN field if any) and one file per brick of the grid with that block's voxels,
// segments and labels, as one rank computes one block — which readBundle assembles into the very
// Bundle the whole file gives, so that every command reads it as a bundle of its own.
// docs/scaling.md tells an engine how to write it.
//
// A folder:
//   assembly.json       {"format": "lwv assembled bundle", "version": 1, "brick": E,
//                        "bricks": [nx, ny, nz], "tree": "tree.lwvt"}
//   tree.lwvt           lwv's section container (bundle.hpp), format 3: META, SEGB, BRAN, GROW
//                       [, SUSN] as in a bundle file
//   bricks/X_Y_Z.lwvk   the container, format 3: BRIK (JSON {"origin": [x, y, z], "size":
//                       [sx, sy, sz]}, in voxels), then VOXL (the volume's type), SEGM (u32) and
//                       LABL (u16): raw little-endian arrays of the block, x fastest
// Brick (X, Y, Z) covers voxels [X·E, min((X+1)·E, dims)) on each axis.
//
// Not yet: reading only the bricks a view or an edit needs (the reader assembles all of them).
#pragma once

#include <cstdint>
#include <filesystem>

#include "bundle/bundle.hpp"

namespace lwv::kernel {

/// A folder holding assembly.json.
bool isAssembledBundle(const std::filesystem::path& path);

/// Cuts a bundle into bricks of edge `brick` (8–1024) in a new folder `folder`: written beside
/// it and renamed into place, so that a failure leaves nothing. Throws InputError naming the
/// folder where it exists already or cannot be written.
void writeAssembledBundle(const Bundle& bundle, const std::filesystem::path& folder, std::uint32_t brick);

/// Reads an assembled bundle; throws InputError naming the file at fault (the manifest, the
/// tree, a brick that is missing, of the wrong block or size, or corrupt).
Bundle readAssembledBundle(const std::filesystem::path& folder);

}  // namespace lwv::kernel
