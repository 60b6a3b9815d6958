// What readBundle checks of a bundle's contents once its checksums matched. Checksums say the file
// is what some writer wrote, not that the writer was lwv: a crafted bundle with valid CRCs and
// branch parents forming a cycle made `lwv topology` grow until the kernel killed it. Every later
// stage (simplification, labels, renderers) may rely on what these checks establish.
#pragma once

#include <string>

namespace lwv::kernel {

struct Bundle;

/// Throws InputError(what, "corrupt: ...") unless: the branch list is a tree rooted at branch 0
/// (0 is the root and its own parent; every other branch is a maximum or minimum branch whose
/// parents lead to 0 without a cycle), every branch's parent, extremum and saddle is in range,
/// persistences and value ranges are finite and ordered, the branches' voxel counts add up to no
/// more than the grid, and the parameters and spacing are in their ranges. Reads the volume's
/// dims and spacing, the params and the decomposition's branches (readBundle's checkConsistent
/// checks the segments' indices).
void checkBundleStructure(const Bundle& bundle, const std::string& what);

}  // namespace lwv::kernel
