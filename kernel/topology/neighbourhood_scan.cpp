#include "topology/neighbourhood_scan.hpp"

#include <algorithm>
#include <array>
#include <type_traits>


#include "topology/keys.hpp"
#include "topology/link.hpp"
#include "topology/parallel.hpp"
#include "topology/scan_lanes.hpp"

namespace lwv::kernel::topology {

namespace {

// What one vertex's neighbours say about it.
struct Neighbours {
  std::uint32_t upper = 0, present = 0;  // bits over neighborDeltas()
  // The nearest above and below so far, as orderKey()s (no two vertices share one; no vertex
  // has the largest, so "above" starts there).
  std::uint64_t above = ~std::uint64_t{0}, below = 0;
  int aboveK = kNoNeighbour, belowK = kNoNeighbour;

  // Branch-free: whether a neighbour is above is a coin flip to the predictor.
  [[gnu::always_inline]] void add(int k, std::uint64_t neighbour, std::uint64_t self) {
    const bool isAbove = neighbour > self;
    present |= 1u << k;
    upper |= static_cast<std::uint32_t>(isAbove) << k;
    const bool nearerAbove = isAbove && neighbour <= above, nearerBelow = !isAbove && neighbour >= below;
    aboveK = nearerAbove ? k : aboveK;
    above = nearerAbove ? neighbour : above;
    belowK = nearerBelow ? k : belowK;
    below = nearerBelow ? neighbour : below;
  }
};

// The candidates one slab of the scan found, in index order, with their links (one array: one
// append per candidate in the scan's inner loop).
struct Found {
  struct Candidate {
    Vertex vertex;
    std::uint32_t links;
  };
  std::vector<Candidate> candidates;

  // v is a candidate unless both its links are non-empty and connected (one piece each).
  [[gnu::always_inline]] void visit(Vertex v, std::uint32_t upper, std::uint32_t lower, const std::array<std::uint8_t, 1u << 14>& connected) {
    if (upper != 0 && lower != 0 && connected[upper] && connected[lower]) return;
    candidates.push_back({v, upper | (lower << 16)});
  }

  // Vertices v, v + 1, … with all 14 neighbours, given the masks of their neighbours above: one
  // table lookup each, and no branch per vertex (which of them are candidates is a coin flip to
  // the predictor in a noisy region).
  template <std::size_t N>
  [[gnu::always_inline]] void visitInterior(Vertex v, const std::array<std::uint16_t, N>& upper,
                                            const std::array<std::uint8_t, 1u << 14>& regular) {
    static_assert(N <= 32);
    std::uint32_t irregular = 0;
    for (std::size_t i = 0; i < N; ++i) irregular |= std::uint32_t{regular[upper[i]] ^ 1u} << i;
    for (; irregular != 0; irregular &= irregular - 1) {
      const auto i = static_cast<std::size_t>(__builtin_ctz(irregular));
      candidates.push_back({v + static_cast<Vertex>(i), upper[i] | ((~std::uint32_t{upper[i]} & 0x3FFFu) << 16)});
    }
  }
};

template <typename Key>
class Scanner {
 public:
  Scanner(const Grid& grid, Key key, std::uint8_t* step, bool manyAtOnce)
      : grid_(grid), key_(key), step_(step), link_(linkConnectedTable()), regular_(interiorRegularTable()),
        manyAtOnce_(manyAtOnce) {
    for (int k = 0; k < 14; ++k) offsets_[static_cast<std::size_t>(k)] = grid.offset(k);
    for (int k = 0; k < 14; ++k) byOffset_[static_cast<std::size_t>(k)] = k;
    std::sort(byOffset_.begin(), byOffset_.end(),
              [&](int a, int b) { return offsets_[static_cast<std::size_t>(a)] < offsets_[static_cast<std::size_t>(b)]; });
  }

  // The slices [zBegin, zEnd); candidates appended in index order.
  void scan(std::uint32_t zBegin, std::uint32_t zEnd, Found& candidates) const {
    const auto& d = grid_.dims();
    for (std::uint32_t z = zBegin; z < zEnd; ++z)
      for (std::uint32_t y = 0; y < d[1]; ++y) {
        const Vertex row = static_cast<Vertex>((std::uint64_t{z} * d[1] + y) * d[0]);
        const bool innerRow = d[0] > 2 && y > 0 && z > 0 && y + 1 < d[1] && z + 1 < d[2];
        if (!innerRow) {
          for (std::uint32_t x = 0; x < d[0]; ++x) visitBorder(row + x, candidates);
          continue;
        }
        visitBorder(row, candidates);
        std::uint32_t x = 1;
        if constexpr (kManyAtOnce)
          if (manyAtOnce_) x = visitManyAtOnce(row, x, d[0] - 1, candidates);
        for (; x + 1 < d[0]; ++x) visitInterior(row + x, candidates);
        visitBorder(row + d[0] - 1, candidates);
      }
  }

 private:
#if defined(__SSE2__)
  using Value = typename Key::Value;
  static constexpr bool kManyAtOnce = true;
#else
  static constexpr bool kManyAtOnce = false;
#endif

  // Interior vertices x0 … of a row, many at a time (scan_lanes.hpp), while all of them are
  // before xEnd; returns the first vertex not visited.
  std::uint32_t visitManyAtOnce(Vertex row, std::uint32_t x0, std::uint32_t xEnd, Found& candidates) const {
#if defined(__SSE2__)
    if constexpr (kManyAtOnce) {
      constexpr int kWidth = Lanes<Value>::kWidth;
      std::array<std::uint16_t, kWidth> upper;
      std::uint32_t x = x0;
      for (; x + kWidth <= xEnd; x += kWidth) {
        const Vertex v = row + x;
        scanLanes(key_.data, v, offsets_, byOffset_, kNoNeighbour, step_, upper);
        candidates.visitInterior(v, upper, regular_);
      }
      return x;
    }
#endif
    return x0;
  }

  [[gnu::always_inline]] void visitInterior(Vertex v, Found& candidates) const {
    const std::uint64_t self = orderKey(key_(v), v);
    Neighbours n;
    for (int k = 0; k < 14; ++k) {
      const auto u = static_cast<Vertex>(std::int64_t{v} + offsets_[static_cast<std::size_t>(k)]);
      n.add(k, orderKey(key_(u), u), self);
    }
    finish(v, n, candidates);
  }

  void visitBorder(Vertex v, Found& candidates) const {
    const std::uint64_t self = orderKey(key_(v), v);
    Neighbours n;
    grid_.forEachNeighborIndexed(v, [&](int k, Vertex u) { n.add(k, orderKey(key_(u), u), self); });
    finish(v, n, candidates);
  }

  [[gnu::always_inline]] void finish(Vertex v, const Neighbours& n, Found& candidates) const {
    const std::uint32_t lower = n.present & ~n.upper;
    const int up = n.upper ? n.aboveK : kNoNeighbour, down = lower ? n.belowK : kNoNeighbour;
    step_[v] = static_cast<std::uint8_t>(up | (down << 4));
    candidates.visit(v, n.upper, lower, link_);
  }

  const Grid& grid_;
  Key key_;
  std::uint8_t* step_;
  const std::array<std::uint8_t, 1u << 14>& link_;
  const std::array<std::uint8_t, 1u << 14>& regular_;  // interiorRegularTable()
  std::array<std::int64_t, 14> offsets_;
  std::array<int, 14> byOffset_;  // neighbour indices by increasing offset
  bool manyAtOnce_;
};

}  // namespace

NeighbourhoodScan scanNeighbourhoods(const Grid& grid, const OrderKeys& volume, bool manyAtOnce) {
  NeighbourhoodScan result;
  result.step.resize(grid.size());
  const std::uint32_t slices = grid.dims()[2];
  const unsigned slabs = topologyThreads();
  std::vector<Found> found(slabs);
  withKeys(volume, [&](auto key) {
    const Scanner scanner(grid, key, result.step.data(), manyAtOnce);
    forEachSlab(slices, slabs, [&](unsigned s, std::uint64_t begin, std::uint64_t end) {
      scanner.scan(static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end), found[s]);
    });
    return 0;
  });
  std::size_t total = 0;
  for (const auto& f : found) total += f.candidates.size();
  result.candidates.reserve(total);
  result.links.reserve(total);
  for (auto& f : found) {
    for (const auto& c : f.candidates) {
      result.candidates.push_back(c.vertex);
      result.links.push_back(c.links);
    }
    f = Found();  // the slab's list, freed as soon as it is taken
  }
  return result;
}

}  // namespace lwv::kernel::topology
