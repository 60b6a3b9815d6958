#include "topology/merge_tree.hpp"

#include <algorithm>
#include <array>

#include "topology/link.hpp"
#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

namespace {

// Randomized linking (Goel, Khanna, Larkin & Tarjan 2014): the root of higher pseudo-random
// priority wins. Together with path halving this keeps finds short without a rank array.
inline std::uint32_t priority(Vertex v) { return v * 0x9E3779B1u; }

// Keys as the sweep reads them: unsigned voxels are their own keys; other types go through
// sortableKey. prefetch(i) asks for voxel i's line.
template <typename T>
struct DirectKey {
  const T* data;
  explicit DirectKey(const lwv::VolumeView& v) : data(static_cast<const T*>(v.data)) {}
  std::uint32_t operator()(Vertex i) const { return data[i]; }
  void prefetch(Vertex i) const { __builtin_prefetch(data + i); }
};

struct GenericKey {
  const lwv::VolumeView& volume;
  std::uint32_t operator()(Vertex i) const { return sortableKey(volume, i); }
  void prefetch(Vertex i) const {
    __builtin_prefetch(static_cast<const char*>(volume.data) + i * lwv::bytesPerVoxel(volume.type));
  }
};

// One union–find sweep. Its union–find runs over the extrema only (compact ids in birth order),
// not over every vertex: each swept vertex records in `component_[v]` an id of its component's
// set, and a later vertex reaches its component through one neighbour's id when its swept
// neighbours form one piece of its link (most vertices), through every swept neighbour's
// otherwise. The per-vertex work is then the neighbours' keys (the volume itself, a few cache
// lines around v) and one neighbour's id, instead of a find per neighbour in a union–find as
// large as the grid. `Key(i)` is the order-preserving key of voxel i; `down`: the join tree.
template <typename Key>
class Sweeper {
 public:
  Sweeper(const Grid& grid, const lwv::VolumeView& volume, bool down, Key key)
      : grid_(grid), volume_(volume), down_(down), key_(key), component_(grid.size()) {
    const std::int64_t row = grid.offset(1), slice = grid.offset(2), both = grid.offset(5);
    around_ = {0, row, slice, both, -row, -slice, -both};
  }

  template <typename Iterator>
  MergeTree run(Iterator begin, Iterator end) {
    const std::uint32_t n = grid_.size();
    tree_ = MergeTree{std::vector<Vertex>(n, kNoVertex), {}, {}};
    const std::ptrdiff_t total = end - begin;
    for (Iterator it = begin; it != end; ++it) {
      if (it - begin + kAhead < total) prefetch(*(it + kAhead));
      sweep(*it);
    }
    std::vector<std::uint32_t>().swap(component_);
    std::vector<std::uint32_t>().swap(uf_);
    std::vector<Vertex>().swap(tail_);
    std::vector<Vertex>().swap(oldest_);
    // Children per vertex, counted once the sweep's scratch memory is free.
    tree_.degree.assign(n, 0);
    for (Vertex v = 0; v < n; ++v)
      if (tree_.parent[v] != kNoVertex) ++tree_.degree[tree_.parent[v]];
    return std::move(tree_);
  }

 private:
  // The sweep visits the grid in value order, so each vertex's neighbourhood is cold: the lines
  // of a vertex kAhead steps on (its neighbours' keys and component ids) are asked for early.
  static constexpr std::ptrdiff_t kAhead = 32;

  [[gnu::always_inline]] void prefetch(Vertex w) const {
    // w's own tree edge is written when its component is next extended, mostly soon after w.
    __builtin_prefetch(tree_.parent.data() + w, 1);
    const std::int64_t reach = around_[3];  // the farthest row
    const bool inside = std::int64_t{w} >= reach && std::int64_t{w} + reach < std::int64_t{grid_.size()};
    for (std::int64_t offset : around_) {
      const std::int64_t i = inside ? std::int64_t{w} + offset : std::clamp<std::int64_t>(std::int64_t{w} + offset, 0, grid_.size() - 1);
      key_.prefetch(static_cast<Vertex>(i));
      __builtin_prefetch(component_.data() + i);
    }
  }

  [[gnu::always_inline]] void sweep(Vertex v) {
    const std::uint32_t mask = sweptMask(v);
    if (mask == 0) return startComponent(v);
    // The distinct components among the swept neighbours, in neighbour order (with one piece
    // of link, the first neighbour's is the only one).
    std::array<std::uint32_t, 14> roots;
    int joined = 0;
    const std::uint32_t probes = link_[mask] ? mask & (~mask + 1) : mask;
    for (std::uint32_t rest = probes; rest; rest &= rest - 1) {
      const std::uint32_t r = find(component_[neighbour(v, __builtin_ctz(rest))]);
      if (std::find(roots.begin(), roots.begin() + joined, r) == roots.begin() + joined)
        roots[static_cast<std::size_t>(joined++)] = r;
    }
    join(v, roots, joined);
  }

  // The neighbours swept before v, as bits over neighborDeltas().
  [[gnu::always_inline]] std::uint32_t sweptMask(Vertex v) const {
    const std::uint32_t keyV = key_(v);
    std::uint32_t bits = 0;
    if (grid_.isInterior(v)) {
      // Without branches (whether a neighbour was swept is a coin flip to the predictor):
      // neighbours 0–6 have larger indices than v, 7–13 smaller, which settles ties.
      for (int k = 0; k < 14; ++k) {
        const std::uint32_t ku = key_(neighbour(v, k));
        const bool before = down_ ? (k < 7 ? ku >= keyV : ku > keyV) : (k < 7 ? ku < keyV : ku <= keyV);
        bits |= static_cast<std::uint32_t>(before) << k;
      }
      return bits;
    }
    grid_.forEachNeighborIndexed(v, [&](int k, Vertex u) {
      const std::uint32_t ku = key_(u);
      const bool before = down_ ? (ku > keyV || (ku == keyV && u > v)) : (ku < keyV || (ku == keyV && u < v));
      if (before) bits |= 1u << k;
    });
    return bits;
  }

  Vertex neighbour(Vertex v, int k) const { return static_cast<Vertex>(static_cast<std::int64_t>(v) + grid_.offset(k)); }

  // An extremum: a new component.
  void startComponent(Vertex v) {
    const auto c = static_cast<std::uint32_t>(uf_.size());
    uf_.push_back(c);
    tail_.push_back(v);
    oldest_.push_back(v);
    component_[v] = c;
  }

  // v extends the `joined` components (1: a regular vertex of the tree; more: a saddle, where
  // all but the one with the oldest extremum die, by the elder rule).
  void join(Vertex v, const std::array<std::uint32_t, 14>& roots, int joined) {
    int elder = 0;
    for (int k = 0; k < joined; ++k) {
      const std::uint32_t r = roots[static_cast<std::size_t>(k)];
      tree_.parent[tail_[r]] = v;
      if (k > 0 && older(oldest_[r], oldest_[roots[static_cast<std::size_t>(elder)]])) elder = k;
    }
    const Vertex survivor = oldest_[roots[static_cast<std::size_t>(elder)]];
    for (int k = 0; k < joined; ++k)
      if (k != elder) tree_.pairs.push_back({oldest_[roots[static_cast<std::size_t>(k)]], v});
    std::uint32_t root = roots[0];
    for (int k = 1; k < joined; ++k) {
      const std::uint32_t r = roots[static_cast<std::size_t>(k)];
      const std::uint32_t winner = priority(r) > priority(root) ? r : root;
      uf_[winner == r ? root : r] = winner;
      root = winner;
    }
    tail_[root] = v;
    oldest_[root] = survivor;
    component_[v] = root;
  }

  // An extremum is older than another if the sweep met it first.
  bool older(Vertex a, Vertex b) const { return down_ ? precedes(volume_, b, a) : precedes(volume_, a, b); }

  std::uint32_t find(std::uint32_t c) {  // with path halving
    while (uf_[c] != c) {
      uf_[c] = uf_[uf_[c]];
      c = uf_[c];
    }
    return c;
  }

  const Grid& grid_;
  const lwv::VolumeView& volume_;
  const std::array<std::uint8_t, 1u << 14>& link_ = linkConnectedTable();
  bool down_;
  Key key_;
  std::array<std::int64_t, 7> around_;  // index offsets of the 7 rows of a vertex's neighbourhood
  MergeTree tree_;
  std::vector<std::uint32_t> component_;  // per swept vertex: an id in its component's set
  // Per set of extrema (by compact id): the union–find parent, and at its root the component's
  // tail (the vertex swept last: the tree edge to the vertex that extends it starts there) and
  // oldest extremum (it survives merges by the elder rule).
  std::vector<std::uint32_t> uf_;
  std::vector<Vertex> tail_, oldest_;
};

template <typename Key>
MergeTree sweepWith(const Grid& grid, const lwv::VolumeView& volume, const std::vector<Vertex>& order, Sweep sweep,
                    Key key) {
  Sweeper<Key> sweeper(grid, volume, sweep == Sweep::Down, key);
  return sweep == Sweep::Down ? sweeper.run(order.rbegin(), order.rend()) : sweeper.run(order.begin(), order.end());
}

}  // namespace

MergeTree computeMergeTree(const Grid& grid, const lwv::VolumeView& volume, const std::vector<Vertex>& order,
                           Sweep sweep) {
  // The key read straight from the voxels' own type (as sortableKey, without its switch).
  switch (volume.type) {
    case lwv::ScalarType::UInt8: return sweepWith(grid, volume, order, sweep, DirectKey<std::uint8_t>{volume});
    case lwv::ScalarType::UInt16: return sweepWith(grid, volume, order, sweep, DirectKey<std::uint16_t>{volume});
    default: return sweepWith(grid, volume, order, sweep, GenericKey{volume});
  }
}

}  // namespace lwv::kernel::topology
