#include "topology/merge_tree.hpp"

#include <algorithm>
#include <array>

#include "topology/link.hpp"
#include "topology/neighbourhood_scan.hpp"

namespace lwv::kernel::topology {

namespace {

// Randomized linking (Goel, Khanna, Larkin & Tarjan 2014): the root of higher pseudo-random
// priority wins. Together with path halving this keeps finds short without a rank array.
inline std::uint32_t priority(std::uint32_t c) { return c * 0x9E3779B1u; }

// One union–find sweep over the candidates. The union–find's elements are the numbers of the
// sweep's extrema (extrema.hpp: only they start a set, and there are far fewer of them than
// candidates, so the sets stay in cache); a swept neighbour u of the candidate at hand names its
// component through the extremum its monotone path reaches, which the sweep met before u. The
// swept neighbours are the candidate's upper link (down) or lower link (up), as the scan found
// them: the sweep reads no neighbour's value. When they form one piece of the link (a 16 KiB
// table over the 14-bit mask), one of them names the only component. `down`: the join tree.
class Sweeper {
 public:
  Sweeper(const Grid& grid, const CandidateSet& candidates, const Extrema& extrema, const std::vector<std::uint32_t>& links,
          std::span<const std::uint32_t> pathEnd, bool down)
      : candidates_(candidates), numberOf_(extrema.numberOf),
        extrema_(down ? extrema.maxima : static_cast<std::uint32_t>(extrema.minima.size())), links_(links),
        pathEnd_(pathEnd), down_(down) {
    for (int k = 0; k < 14; ++k) offsets_[static_cast<std::size_t>(k)] = grid.offset(k);
  }

  template <typename Iterator>
  MergeTree run(Iterator begin, Iterator end) {
    const std::uint32_t n = candidates_.size();
    tree_ = MergeTree{std::vector<std::uint32_t>(n, kNoVertex), {}, {}};
    uf_.resize(extrema_);
    tail_.resize(extrema_);
    oldest_.resize(extrema_);
    born_.resize(extrema_);
    const std::ptrdiff_t total = end - begin;
    for (Iterator it = begin; it != end; ++it) {
      const std::ptrdiff_t at = it - begin;
      if (at + 2 * kAhead < total) prefetchCandidate(*(it + 2 * kAhead));
      if (at + kAhead < total) prefetchProbes(*(it + kAhead));
      sweep(*it, static_cast<std::uint32_t>(at));
    }
    tree_.degree.assign(n, 0);
    for (std::uint32_t c = 0; c < n; ++c)
      if (tree_.parent[c] != kNoVertex) ++tree_.degree[tree_.parent[c]];
    return std::move(tree_);
  }

 private:
  // The sweep visits the candidates in value order, so what it reads of each is cold: a
  // candidate's vertex and links are asked for 2·kAhead steps early, the path ends of the
  // neighbours it will probe (or an extremum's number) kAhead steps early.
  static constexpr std::ptrdiff_t kAhead = 16;

  [[gnu::always_inline]] void prefetchCandidate(std::uint32_t c) const {
    __builtin_prefetch(candidates_.vertices().data() + c);
    __builtin_prefetch(links_.data() + c);
  }
  [[gnu::always_inline]] void prefetchProbes(std::uint32_t c) const {
    const Vertex v = candidates_.vertex(c);
    const std::uint32_t mask = swept(c);
    if (mask == 0) __builtin_prefetch(numberOf_.data() + c);  // an extremum: its number
    for (std::uint32_t rest = probes(mask); rest; rest &= rest - 1)
      __builtin_prefetch(pathEnd_.data() + neighbour(v, __builtin_ctz(rest)));
  }

  // The neighbours swept before candidate c, as bits over neighborDeltas().
  std::uint32_t swept(std::uint32_t c) const { return down_ ? upperLink(links_[c]) : lowerLink(links_[c]); }
  // The neighbours whose components are looked up: one where the swept ones are one piece.
  std::uint32_t probes(std::uint32_t mask) const { return link_[mask] ? mask & (~mask + 1) : mask; }

  // c, the candidate at step `at` of the sweep.
  [[gnu::always_inline]] void sweep(std::uint32_t c, std::uint32_t at) {
    const Vertex v = candidates_.vertex(c);
    const std::uint32_t mask = swept(c);
    if (mask == 0) return startComponent(c, at);
    // The distinct components among the swept neighbours, in neighbour order.
    std::array<std::uint32_t, 14> roots;
    int joined = 0;
    for (std::uint32_t rest = probes(mask); rest; rest &= rest - 1) {
      const std::uint32_t r = find(pathEnd_[neighbour(v, __builtin_ctz(rest))]);
      if (std::find(roots.begin(), roots.begin() + joined, r) == roots.begin() + joined)
        roots[static_cast<std::size_t>(joined++)] = r;
    }
    join(c, roots, joined);
  }

  Vertex neighbour(Vertex v, int k) const {
    return static_cast<Vertex>(static_cast<std::int64_t>(v) + offsets_[static_cast<std::size_t>(k)]);
  }

  // An extremum: a new component.
  void startComponent(std::uint32_t c, std::uint32_t at) {
    const std::uint32_t k = numberOf_[c];
    uf_[k] = k;
    tail_[k] = c;
    oldest_[k] = c;
    born_[k] = at;
  }

  // c extends the `joined` components (1: a regular vertex of the tree; more: a saddle, where
  // all but the one with the oldest extremum die, by the elder rule).
  void join(std::uint32_t c, const std::array<std::uint32_t, 14>& roots, int joined) {
    int elder = 0;
    for (int k = 0; k < joined; ++k) {
      const std::uint32_t r = roots[static_cast<std::size_t>(k)];
      tree_.parent[tail_[r]] = c;
      if (k > 0 && born_[r] < born_[roots[static_cast<std::size_t>(elder)]]) elder = k;
    }
    const std::uint32_t survivor = oldest_[roots[static_cast<std::size_t>(elder)]],
                        survivorBorn = born_[roots[static_cast<std::size_t>(elder)]];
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
    born_[root] = survivorBorn;
  }

  std::uint32_t find(std::uint32_t c) {  // with path halving
    while (uf_[c] != c) {
      uf_[c] = uf_[uf_[c]];
      c = uf_[c];
    }
    return c;
  }

  const CandidateSet& candidates_;
  const std::vector<std::uint32_t>& numberOf_;
  const std::uint32_t extrema_;  // of the sweep's kind
  const std::vector<std::uint32_t>& links_;
  std::span<const std::uint32_t> pathEnd_;
  const std::array<std::uint8_t, 1u << 14>& link_ = linkConnectedTable();
  bool down_;
  std::array<std::int64_t, 14> offsets_;
  MergeTree tree_;
  // Per set of extrema (by number): the union–find parent, and at its root the component's tail
  // (the candidate swept last, by compact id: the tree edge to the candidate that extends it
  // starts there), its oldest extremum (compact id: it survives merges by the elder rule) and the
  // step of the sweep that met that extremum (the sweep goes in the total order, so the smaller
  // step is the older extremum).
  std::vector<std::uint32_t> uf_, tail_, oldest_, born_;
};

}  // namespace

MergeTree computeMergeTree(const Grid& grid, const CandidateSet& candidates, const Extrema& extrema,
                           const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& links,
                           std::span<const std::uint32_t> pathEnd, Sweep sweep) {
  Sweeper sweeper(grid, candidates, extrema, links, pathEnd, sweep == Sweep::Down);
  return sweep == Sweep::Down ? sweeper.run(order.rbegin(), order.rend()) : sweeper.run(order.begin(), order.end());
}

}  // namespace lwv::kernel::topology
