// The extrema among the candidates, numbered densely per kind: maximum k is the k-th maximum in
// index order, likewise the minima. The monotone paths name the extremum they reach by its
// number, so that what is kept per extremum (the sweeps' union–find, the descent's table of
// minima) is sized by the extrema, a fraction of the candidates, and stays in cache.
#pragma once

#include <cstdint>
#include <vector>

#include "topology/grid.hpp"

namespace lwv::kernel::topology {

struct Extrema {
  std::uint32_t maxima = 0;           ///< how many (the sweeps need no more of them)
  std::vector<std::uint32_t> minima;  ///< number → compact candidate id, ascending (the placement's table)
  /// Per compact candidate id: its number among the maxima or the minima, kNoVertex for a
  /// candidate that is neither. (Only the one vertex of a 1×1×1 grid is both: number 0 twice.)
  std::vector<std::uint32_t> numberOf;
};

/// `links`: per compact id, the candidate's upper and lower links (neighbourhood_scan.hpp): a
/// maximum has no neighbour above it, a minimum none below.
Extrema findExtrema(const std::vector<std::uint32_t>& links);

}  // namespace lwv::kernel::topology
