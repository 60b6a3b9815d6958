// Straightening of hybrid strokes (Guo & Yuan §6.1, Fig. 6d): a gesture that also says *where*
// (a pigtail's shaft, an arrow's shaft, a chevron) gives its position as an ordinary stroke
// derived from it, so that the loops and barbs of its shape do not reach features the user did
// not mean. Loops are cut out at their crossings, then the polyline is smoothed with a wide
// moving average (ends kept), which takes out the remaining kinks.
#pragma once

#include <vector>

#include <lwv/stroke.hpp>
#include <lwv/stroke_geometry.hpp>

namespace lwv::kernel {

/// The ordinary stroke a hybrid stroke stands for: at most `samples` points evenly spaced along
/// the loop-free path, smoothed over `smoothing` × its length (0 = loops cut only). A stroke of
/// fewer than two points, or of zero length, is returned as it is.
lwv::Stroke straightenStroke(const lwv::Stroke& stroke, std::size_t samples = 64, double smoothing = 0.15);

/// The stroke's largest loop, as a closed polygon: from where a segment is crossed by a later one,
/// along the stroke to that crossing (the path between two crossing segments, evenly resampled).
/// Empty if the stroke never crosses itself.
std::vector<lwv::geometry::Point> largestLoop(const lwv::Stroke& stroke, std::size_t samples = 128);

}  // namespace lwv::kernel
