#include "topology/extrema.hpp"

#include "topology/neighbourhood_scan.hpp"

namespace lwv::kernel::topology {

Extrema findExtrema(const std::vector<std::uint32_t>& links) {
  const auto n = static_cast<std::uint32_t>(links.size());
  std::uint32_t minima = 0;
  for (const std::uint32_t l : links) minima += lowerLink(l) == 0 ? 1 : 0;
  Extrema e;
  e.minima.reserve(minima);
  e.numberOf.resize(n);
  for (std::uint32_t c = 0; c < n; ++c) {
    std::uint32_t number = kNoVertex;
    if (upperLink(links[c]) == 0) number = e.maxima++;
    if (lowerLink(links[c]) == 0) {
      number = static_cast<std::uint32_t>(e.minima.size());
      e.minima.push_back(c);
    }
    e.numberOf[c] = number;
  }
  return e;
}

}  // namespace lwv::kernel::topology
