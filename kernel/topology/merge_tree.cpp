#include "topology/merge_tree.hpp"

#include <algorithm>
#include <array>

#include "topology/keys.hpp"
#include "topology/link.hpp"
#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

namespace {

// Randomized linking (Goel, Khanna, Larkin & Tarjan 2014): the root of higher pseudo-random
// priority wins. Together with path halving this keeps finds short without a rank array.
inline std::uint32_t priority(std::uint32_t c) { return c * 0x9E3779B1u; }

// One union–find sweep over the candidates. The union–find's elements are the candidates' compact
// ids (only extrema ever start a set); a swept neighbour u of the candidate at hand names its
// component through the extremum its monotone path reaches, which the sweep met before u. When
// the swept neighbours form one piece of the link (a 16 KiB table over the 14-bit mask), one of
// them names the only component. `Key(i)` is the order-preserving key of voxel i; `down`: the join tree.
template <typename Key>
class Sweeper {
 public:
  Sweeper(const Grid& grid, const lwv::VolumeView& volume, const CandidateSet& candidates,
          const std::vector<std::uint32_t>& pathEnd, bool down, Key key)
      : grid_(grid), volume_(volume), candidates_(candidates), pathEnd_(pathEnd), down_(down), key_(key) {
    const std::int64_t row = grid.offset(1), slice = grid.offset(2), both = grid.offset(5);
    around_ = {0, row, slice, both, -row, -slice, -both};
  }

  template <typename Iterator>
  MergeTree run(Iterator begin, Iterator end) {
    const std::uint32_t n = candidates_.size();
    tree_ = MergeTree{std::vector<std::uint32_t>(n, kNoVertex), {}, {}};
    uf_.resize(n);
    tail_.resize(n);
    oldest_.resize(n);
    const std::ptrdiff_t total = end - begin;
    for (Iterator it = begin; it != end; ++it) {
      if (it - begin + kAhead < total) prefetch(candidates_.vertex(*(it + kAhead)));
      sweep(*it);
    }
    tree_.degree.assign(n, 0);
    for (std::uint32_t c = 0; c < n; ++c)
      if (tree_.parent[c] != kNoVertex) ++tree_.degree[tree_.parent[c]];
    return std::move(tree_);
  }

 private:
  // The sweep visits the grid in value order, so each candidate's neighbourhood is cold: the
  // lines of the one kAhead steps on (its neighbours' keys and path ends) are asked for early.
  static constexpr std::ptrdiff_t kAhead = 16;

  [[gnu::always_inline]] void prefetch(Vertex w) const {
    const std::int64_t reach = around_[3];  // the farthest row
    const bool inside = std::int64_t{w} >= reach && std::int64_t{w} + reach < std::int64_t{grid_.size()};
    for (std::int64_t offset : around_) {
      const std::int64_t i = inside ? std::int64_t{w} + offset : std::clamp<std::int64_t>(std::int64_t{w} + offset, 0, grid_.size() - 1);
      key_.prefetch(static_cast<Vertex>(i));
      __builtin_prefetch(pathEnd_.data() + i);
    }
  }

  [[gnu::always_inline]] void sweep(std::uint32_t c) {
    const Vertex v = candidates_.vertex(c);
    const std::uint32_t mask = sweptMask(v);
    if (mask == 0) return startComponent(c);
    // The distinct components among the swept neighbours, in neighbour order.
    std::array<std::uint32_t, 14> roots;
    int joined = 0;
    const std::uint32_t probes = link_[mask] ? mask & (~mask + 1) : mask;
    for (std::uint32_t rest = probes; rest; rest &= rest - 1) {
      const std::uint32_t r = find(pathEnd_[neighbour(v, __builtin_ctz(rest))]);
      if (std::find(roots.begin(), roots.begin() + joined, r) == roots.begin() + joined)
        roots[static_cast<std::size_t>(joined++)] = r;
    }
    join(c, roots, joined);
  }

  // The neighbours swept before v, as bits over neighborDeltas().
  [[gnu::always_inline]] std::uint32_t sweptMask(Vertex v) const {
    const std::uint64_t self = orderKey(key_(v), v);
    std::uint32_t bits = 0;
    grid_.forEachNeighborIndexed(v, [&](int k, Vertex u) {
      const std::uint64_t other = orderKey(key_(u), u);
      bits |= static_cast<std::uint32_t>(down_ ? other > self : other < self) << k;
    });
    return bits;
  }

  Vertex neighbour(Vertex v, int k) const { return static_cast<Vertex>(static_cast<std::int64_t>(v) + grid_.offset(k)); }

  // An extremum: a new component.
  void startComponent(std::uint32_t c) {
    uf_[c] = c;
    tail_[c] = c;
    oldest_[c] = c;
  }

  // c extends the `joined` components (1: a regular vertex of the tree; more: a saddle, where
  // all but the one with the oldest extremum die, by the elder rule).
  void join(std::uint32_t c, const std::array<std::uint32_t, 14>& roots, int joined) {
    int elder = 0;
    for (int k = 0; k < joined; ++k) {
      const std::uint32_t r = roots[static_cast<std::size_t>(k)];
      tree_.parent[tail_[r]] = c;
      if (k > 0 && older(oldest_[r], oldest_[roots[static_cast<std::size_t>(elder)]])) elder = k;
    }
    const std::uint32_t survivor = oldest_[roots[static_cast<std::size_t>(elder)]];
    for (int k = 0; k < joined; ++k)
      if (k != elder)
        tree_.pairs.push_back({candidates_.vertex(oldest_[roots[static_cast<std::size_t>(k)]]), candidates_.vertex(c)});
    std::uint32_t root = roots[0];
    for (int k = 1; k < joined; ++k) {
      const std::uint32_t r = roots[static_cast<std::size_t>(k)];
      const std::uint32_t winner = priority(r) > priority(root) ? r : root;
      uf_[winner == r ? root : r] = winner;
      root = winner;
    }
    tail_[root] = c;
    oldest_[root] = survivor;
  }

  // An extremum is older than another if the sweep met it first (compact ids keep index order).
  bool older(std::uint32_t a, std::uint32_t b) const {
    const Vertex va = candidates_.vertex(a), vb = candidates_.vertex(b);
    return down_ ? precedes(volume_, vb, va) : precedes(volume_, va, vb);
  }

  std::uint32_t find(std::uint32_t c) {  // with path halving
    while (uf_[c] != c) {
      uf_[c] = uf_[uf_[c]];
      c = uf_[c];
    }
    return c;
  }

  const Grid& grid_;
  const lwv::VolumeView& volume_;
  const CandidateSet& candidates_;
  const std::vector<std::uint32_t>& pathEnd_;
  const std::array<std::uint8_t, 1u << 14>& link_ = linkConnectedTable();
  bool down_;
  Key key_;
  std::array<std::int64_t, 7> around_;  // index offsets of the 7 rows of a vertex's neighbourhood
  MergeTree tree_;
  // Per set of extrema (by compact id): the union–find parent, and at its root the component's
  // tail (the candidate swept last: the tree edge to the candidate that extends it starts there)
  // and oldest extremum (it survives merges by the elder rule).
  std::vector<std::uint32_t> uf_, tail_, oldest_;
};

}  // namespace

MergeTree computeMergeTree(const Grid& grid, const lwv::VolumeView& volume, const CandidateSet& candidates,
                           const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& pathEnd,
                           Sweep sweep) {
  return withKeys(volume, [&](auto key) {
    Sweeper sweeper(grid, volume, candidates, pathEnd, sweep == Sweep::Down, key);
    return sweep == Sweep::Down ? sweeper.run(order.rbegin(), order.rend()) : sweeper.run(order.begin(), order.end());
  });
}

}  // namespace lwv::kernel::topology
