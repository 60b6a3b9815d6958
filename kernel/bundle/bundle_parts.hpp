// The steps of reading and writing a bundle that the whole file (bundle.cpp) and the assembled
// bundle (assembled_bundle.cpp) share: the metadata, the lists of the decomposition, the
// simplified branch list made from them, the labels' check, the SUSAN field. Internal to
// kernel/bundle.
#pragma once

#include <string>

#include "bundle/bundle.hpp"
#include "bundle/bundle_sections.hpp"

namespace lwv::kernel::bundle_parts {

/// A bundle with its metadata (META) and no arrays yet. Throws InputError naming `what`.
Bundle headOf(const BundleSections& sections, const std::string& what);
/// After the voxels are in place: the range found, the original file's count of non-finite voxels kept.
void finalizeVoxels(Bundle& bundle, const std::string& what);
/// SEGB, BRAN and GROW, checked against the voxels' segments (read before), and the simplified
/// branch list made from them with the bundle's parameters.
void readLists(const BundleSections& sections, Bundle& bundle, const std::string& what);
/// Every label names a branch of the simplified list.
void checkLabels(const Bundle& bundle, const std::string& what);
/// The SUSAN field, where the bundle holds one.
void readSusan(const BundleSections& sections, Bundle& bundle, const std::string& what);

/// What reading the lists and the SUSAN field holds at its peak, in bytes.
std::uint64_t listsNeed(const BundleSections& sections);

/// The payloads as writeBundle writes them (format 3): META, a list ("SEGB", "BRAN" or "GROW")
/// compressed in runs, SUSN.
std::string metadataPayload(const Bundle& bundle);
std::string listPayload(const Bundle& bundle, const char* tag, int level, unsigned threads);
std::string susanPayload(const SusanField& susan);

}  // namespace lwv::kernel::bundle_parts
