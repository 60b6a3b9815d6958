// The SUSAN field an analysis needs (histogram2d --space is, render --tf2d over SUSAN), cached so
// that the next run finds it, never inside the bundle: a command that only reads a bundle must not
// write into it (it failed on a read-only bundle and raced a concurrent relabel). The cache is a
// file of its own, BUNDLE.susan beside the bundle, or where the bundle's folder is not writable, in
// the cache folder ($LWV_CACHE_DIR, else $XDG_CACHE_HOME/lwv, else ~/.cache/lwv). It records the
// checksum of the voxels it was computed from and its parameters, and is used only when both
// match; it is written atomically, and failing to write it only costs the next run the time.
#pragma once

#include <filesystem>

#include "bundle/bundle.hpp"
#include "features/susan.hpp"

namespace lwv::kernel {

/// The bundle's SUSAN field for `params`: the one the bundle carries (older bundles stored it in
/// a section), a cached one, or computed now and cached (see above). `file` is the bundle's path.
const SusanField& ensureSusan(Bundle& bundle, const std::filesystem::path& file, const SusanParams& params);

/// The cache files ensureSusan looks at for the bundle `file`, in order: beside it, in the cache folder.
std::vector<std::filesystem::path> susanCachePaths(const std::filesystem::path& file);

}  // namespace lwv::kernel
