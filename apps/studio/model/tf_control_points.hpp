// The control points the TF panel edits, read off a branch's table row. A row holds a value per
// bin (tools paint bins, not points), so the panel fits it with few points: the bin centres that a
// Douglas–Peucker simplification keeps, the error of the fit in any channel at most `tolerance`.
// An edit then rewrites the row from the points (set-tf), so what the user sees is what is set.
#pragma once

#include <cstddef>

#include <lwv/transfer_function.hpp>

#include "render/transfer_function_spec.hpp"

namespace lwv::studio {

/// Points (v at bin centres, ascending) whose piecewise-linear function matches the row's `bins`
/// entries within `tolerance` in r, g, b and a; always the first and last bins. At most `maxPoints`
/// (the tolerance doubles until they fit).
kernel::TransferFunctionSpec controlPointsOf(const lwv::Rgba* row, std::size_t bins, float tolerance = 0.004f,
                                             std::size_t maxPoints = 32);

}  // namespace lwv::studio
