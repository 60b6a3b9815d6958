// Topology preprocessing checked against brute force and an independent persistence computation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>

#include "topology/candidates.hpp"
#include "topology/extrema.hpp"
#include "topology/link.hpp"
#include "topology/monotone_paths.hpp"
#include "topology/neighbourhood_scan.hpp"
#include "topology/parallel.hpp"
#include "topology/rooted_skeleton.hpp"
#include "topology/simplification.hpp"
#include "topology/topology.hpp"
#include "topology/vertex_order.hpp"
#include "core/volume/volume.hpp"

using namespace lwv::kernel::topology;
using lwv::kernel::makeVolume;
using lwv::kernel::Volume;

namespace {

// ---- independent reference helpers (plain code, no shared machinery beyond Grid) -------------

struct PlainUnionFind {
  std::vector<std::uint32_t> parent;
  explicit PlainUnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

std::vector<std::uint32_t> referenceOrder(const Volume& v) {
  std::vector<std::uint32_t> order(v.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto view = v.view();
  std::sort(order.begin(), order.end(), [&](auto a, auto b) {
    double x = view.valueAt(a), y = view.valueAt(b);
    return x < y || (x == y && a < b);
  });
  return order;
}

// The order the topology was computed in: by value, ties by the plateau's refined keys where
// there are (plateau_order.hpp), then by index. The refined keys must keep the values' order.
std::vector<std::uint32_t> referenceOrder(const Volume& v, const Topology& t) {
  if (!t.plateaus.refined()) return referenceOrder(v);
  const auto view = v.view();
  const auto key = [&](std::uint32_t i) { return t.plateaus.key(i); };
  std::vector<std::uint32_t> order(v.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) {
    double x = view.valueAt(a), y = view.valueAt(b);
    return x < y || (x == y && (key(a) < key(b) || (key(a) == key(b) && a < b)));
  });
  for (std::size_t i = 0; i + 1 < order.size(); ++i)
    EXPECT_LE(key(order[i]), key(order[i + 1])) << "the refined keys keep the values' order";
  return order;
}

std::vector<std::uint32_t> rankOf(const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> rank(order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  return rank;
}

// Canonical partition of `members` by a union–find: each member → smallest member of its set.
std::map<std::uint32_t, std::uint32_t> partition(PlainUnionFind& uf, const std::vector<std::uint32_t>& members) {
  std::map<std::uint32_t, std::uint32_t> smallest, out;
  for (auto m : members) {
    auto r = uf.find(m);
    auto it = smallest.find(r);
    if (it == smallest.end() || m < it->second) smallest[r] = m;
  }
  for (auto m : members) out[m] = smallest[uf.find(m)];
  return out;
}

// The fully augmented contour tree that computeTopology describes: along each arc, its voxels in
// descending order between the arc's upper and lower node. Edges (higher, lower).
std::vector<std::pair<std::uint32_t, std::uint32_t>> augmentedContourTree(const Topology& t,
                                                                           const std::vector<std::uint32_t>& rank) {
  std::vector<std::vector<std::uint32_t>> inArc(t.skeletonArcs.size());
  for (std::uint32_t x = 0; x < t.voxelSegment.size(); ++x)
    if (t.voxelSegment[x] < t.skeletonArcs.size()) inArc[t.voxelSegment[x]].push_back(x);
    else EXPECT_EQ(t.nodes[t.voxelSegment[x] - t.skeletonArcs.size()], x) << "a node's voxel is the node";
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t a = 0; a < inArc.size(); ++a) {
    auto& members = inArc[a];
    EXPECT_EQ(members.size(), t.skeletonArcs[a].voxels) << "arc " << a;
    std::sort(members.begin(), members.end(), [&](auto x, auto y) { return rank[x] > rank[y]; });
    members.insert(members.begin(), t.nodes[t.skeletonArcs[a].upper]);
    members.push_back(t.nodes[t.skeletonArcs[a].lower]);
    for (std::size_t i = 0; i + 1 < members.size(); ++i) {
      EXPECT_GT(rank[members[i]], rank[members[i + 1]]) << "arc " << a << " runs downward";
      edges.emplace_back(members[i], members[i + 1]);
    }
  }
  return edges;
}

// Each branch's region as computeRegions() gives it, against one gathered here voxel by voxel:
// its voxel count and its lowest and highest value.
void expectRegionsMatchTheirVoxels(const Volume& v, const Topology& t) {
  const auto& branches = t.decomposition.branches;
  std::vector<std::uint64_t> voxels(branches.size(), 0);
  std::vector<double> lo(branches.size(), std::numeric_limits<double>::infinity()),
      hi(branches.size(), -std::numeric_limits<double>::infinity());
  for (std::uint32_t x = 0; x < v.size(); ++x) {
    const std::uint32_t b = t.decomposition.segmentBranch[t.voxelSegment[x]];
    ++voxels[b];
    lo[b] = std::min(lo[b], v.view().valueAt(x));
    hi[b] = std::max(hi[b], v.view().valueAt(x));
  }
  for (std::size_t b = 0; b < branches.size(); ++b) {
    EXPECT_EQ(branches[b].voxels, voxels[b]) << "branch " << b;
    if (voxels[b] == 0) continue;
    EXPECT_EQ(branches[b].minValue, lo[b]) << "branch " << b;
    EXPECT_EQ(branches[b].maxValue, hi[b]) << "branch " << b;
  }
}

// For every level of the total order, the components of the superlevel (and sublevel) set in
// the grid must be exactly the components of the contour tree restricted to that set.
void expectContourTreeMatchesBruteForceIn(const Volume& v, Ties ties) {
  const Grid grid(v.dims);
  const Topology t = computeTopology(v, {}, {ties});
  const auto order = referenceOrder(v, t);
  const auto rank = rankOf(order);
  const std::uint32_t n = grid.size();
  expectRegionsMatchTheirVoxels(v, t);
  const auto edges = augmentedContourTree(t, rank);
  ASSERT_EQ(edges.size(), n - 1) << "a tree on n vertices has n − 1 edges";
  for (int super = 0; super < 2; ++super) {
    for (std::uint32_t level = 0; level < n; ++level) {
      auto inSet = [&](std::uint32_t x) { return super ? rank[x] >= level : rank[x] <= level; };
      std::vector<std::uint32_t> members;
      for (std::uint32_t x = 0; x < n; ++x)
        if (inSet(x)) members.push_back(x);
      PlainUnionFind domain(n), tree(n);
      for (auto x : members)
        grid.forEachNeighbor(x, [&](std::uint32_t y) {
          if (inSet(y)) domain.unite(x, y);
        });
      for (const auto& [x, y] : edges)
        if (inSet(x) && inSet(y)) tree.unite(x, y);
      ASSERT_EQ(partition(domain, members), partition(tree, members))
          << (super ? "superlevel" : "sublevel") << " set at level " << level;
    }
  }
}

// In both orders: ties by index (simulation of simplicity) and by depth inside plateaus.
void expectContourTreeMatchesBruteForce(const Volume& v) {
  {
    SCOPED_TRACE("ties by index");
    expectContourTreeMatchesBruteForceIn(v, Ties::Index);
  }
  SCOPED_TRACE("ties by geometry");
  expectContourTreeMatchesBruteForceIn(v, Ties::Geometry);
}

// Elder-rule pairs computed independently: union by the pair's representative extremum.
std::set<std::pair<std::uint32_t, std::uint32_t>> referencePairs(const Volume& v, bool maxima, double minPersistence) {
  const Grid grid(v.dims);
  auto order = referenceOrder(v);
  if (maxima) std::reverse(order.begin(), order.end());
  const auto rank = rankOf(referenceOrder(v));
  const auto view = v.view();
  PlainUnionFind uf(v.size());
  std::vector<std::uint32_t> oldest(v.size());
  std::vector<bool> seen(v.size(), false);
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  auto older = [&](std::uint32_t a, std::uint32_t b) { return maxima ? rank[a] > rank[b] : rank[a] < rank[b]; };
  for (auto x : order) {
    seen[x] = true;
    oldest[x] = x;
    std::set<std::uint32_t> roots;
    grid.forEachNeighbor(x, [&](std::uint32_t y) {
      if (seen[y] && y != x) roots.insert(uf.find(y));
    });
    if (roots.empty()) continue;
    std::uint32_t elder = oldest[*roots.begin()];
    for (auto r : roots)
      if (older(oldest[r], elder)) elder = oldest[r];
    for (auto r : roots) {
      if (oldest[r] != elder && std::abs(view.valueAt(oldest[r]) - view.valueAt(x)) > minPersistence)
        pairs.insert({oldest[r], x});
      uf.parent[r] = x;
    }
    oldest[x] = elder;
  }
  return pairs;
}

Volume smoothRandomVolume(std::uint32_t seed, lwv::Dims dims) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 1.0), amp(0.3, 1.0);
  struct Bump {
    double x, y, z, a, r;
  };
  std::vector<Bump> bumps(6);
  for (auto& b : bumps) b = {pos(rng) * dims[0], pos(rng) * dims[1], pos(rng) * dims[2], amp(rng), 1.5 + 2 * pos(rng)};
  std::vector<double> values(lwv::voxelCount(dims));
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x) {
        double f = 0.02 * pos(rng);
        for (const auto& b : bumps) {
          const double d2 = (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y) + (z - b.z) * (z - b.z);
          f += b.a * std::exp(-d2 / (2 * b.r * b.r));
        }
        values[lwv::voxelIndex(dims, x, y, z)] = f;
      }
  return makeVolume(dims, lwv::ScalarType::Float32, values);
}

Volume fromValues(lwv::Dims dims, std::vector<double> values, lwv::ScalarType type = lwv::ScalarType::Float32) {
  return makeVolume(dims, type, values);
}

// ---- structural checks shared by many cases ---------------------------------------------------

void expectValidDecomposition(const Volume& v, const Topology& t) {
  const auto& branches = t.decomposition.branches;
  ASSERT_FALSE(branches.empty());
  std::uint64_t voxels = 0;
  for (std::size_t b = 0; b < branches.size(); ++b) {
    voxels += branches[b].voxels;
    EXPECT_GE(branches[b].voxels, 1u) << "branch " << b << " owns at least its extremum";
    EXPECT_LT(branches[b].parent, branches.size());
    EXPECT_TRUE(std::isfinite(branches[b].persistence));
  }
  EXPECT_EQ(voxels, v.size());
  expectRegionsMatchTheirVoxels(v, t);
  const auto order = referenceOrder(v, t);
  EXPECT_EQ(branches[0].extremum, order.back()) << "root extremum = global maximum";
  EXPECT_EQ(branches[0].saddle, order.front()) << "root saddle = global minimum";
  EXPECT_EQ(branches[0].parent, 0u);
  // Parents chain to the root without cycles.
  for (std::size_t b = 0; b < branches.size(); ++b) {
    std::size_t k = b, steps = 0;
    while (k != 0 && steps++ <= branches.size()) k = branches[k].parent;
    EXPECT_EQ(k, 0u) << "branch " << b;
  }
}

}  // namespace

// What a part of a parallel pass throws reaches the caller after all threads are joined (from a
// worker thread it would end the process); the other parts still run, or stop taking chunks.
TEST(ParallelPasses, HandTheFirstExceptionOfAnyPartToTheCaller) {
  std::atomic<int> slabsRun{0};
  EXPECT_THROW(forEachSlab(1000, 4,
                           [&](unsigned slab, std::uint64_t, std::uint64_t) {
                             ++slabsRun;
                             if (slab == 3) throw std::bad_alloc();
                           }),
               std::bad_alloc);
  EXPECT_EQ(slabsRun.load(), 4) << "the other slabs ran to their end";
  const auto throwAtChunk50 = [](std::atomic<std::uint64_t>& covered) {
    return [&covered](std::uint64_t begin, std::uint64_t end) {
      if (begin == 500) throw std::logic_error("chunk 50");
      covered += end - begin;
    };
  };
  std::atomic<std::uint64_t> covered{0};
  EXPECT_THROW(forEachChunk(1000, 10, 3, throwAtChunk50(covered)), std::logic_error);
  EXPECT_LT(covered.load(), 1000u);
  covered = 0;  // one thread: the pass stops at the chunk that threw
  EXPECT_THROW(forEachChunk(1000, 10, 1, throwAtChunk50(covered)), std::logic_error);
  EXPECT_EQ(covered.load(), 500u);
  // Without exceptions, every slab and chunk runs once.
  std::vector<std::atomic<int>> seen(1000);
  forEachChunkBackwards(1000, 7, 3, [&](std::uint64_t begin, std::uint64_t end) {
    for (auto i = begin; i < end; ++i) ++seen[i];
  });
  forEachSlab(1000, 3, [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    for (auto i = begin; i < end; ++i) ++seen[i];
  });
  for (const auto& s : seen) ASSERT_EQ(s.load(), 2);
}

TEST(FastDivider, IsExactForAll32BitDividends) {
  std::mt19937 rng(7);
  for (std::uint32_t d : {1u, 2u, 3u, 7u, 41u, 103u, 256u, 1023u, 65537u, 2147483647u}) {
    const FastDivider div(d);
    for (std::uint32_t n : {0u, 1u, d - 1, d, d + 1, 0xFFFFFFFEu, 0xFFFFFFFFu}) EXPECT_EQ(div.divide(n), n / d);
    for (int i = 0; i < 100000; ++i) {
      const std::uint32_t n = rng();
      ASSERT_EQ(div.divide(n), n / d) << n << " / " << d;
    }
  }
}

TEST(Grid, FreudenthalNeighbourhoodIsSymmetricWith14InTheInterior) {
  const Grid grid({5, 4, 3});
  int interior = 0;
  grid.forEachNeighbor(lwv::voxelIndex(grid.dims(), 2, 2, 1), [&](Vertex) { ++interior; });
  EXPECT_EQ(interior, 14);
  for (Vertex v = 0; v < grid.size(); ++v)
    grid.forEachNeighbor(v, [&](Vertex u) {
      ASSERT_LT(u, grid.size());
      bool back = false;
      grid.forEachNeighbor(u, [&](Vertex w) { back = back || w == v; });
      EXPECT_TRUE(back) << v << " ↔ " << u;
    });
}

namespace {

// Checks `r` against a breadth-first search from its root over `arcs`: parents, arcs to them,
// depths and subtree sizes; each heavy child is a child with the largest subtree; the peel order
// holds every node but the root once, each before its parent.
void expectRootedLikeABreadthFirstSearch(const std::vector<SkeletonArc>& arcs, std::uint32_t n, const RootedSkeleton& r) {
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> adjacent(n);  // (node, arc)
  for (std::uint32_t a = 0; a < arcs.size(); ++a) {
    adjacent[arcs[a].upper].push_back({arcs[a].lower, a});
    adjacent[arcs[a].lower].push_back({arcs[a].upper, a});
  }
  std::vector<std::uint32_t> parent(n, kNoVertex), arc(n, kNoVertex), depth(n, 0), queue{r.root};
  std::vector<bool> seen(n, false);
  seen[r.root] = true;
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (const auto& [other, a] : adjacent[queue[head]])
      if (!seen[other]) {
        seen[other] = true;
        parent[other] = queue[head];
        arc[other] = a;
        depth[other] = depth[queue[head]] + 1;
        queue.push_back(other);
      }
  std::vector<std::uint32_t> size(n, 1);
  for (std::size_t i = queue.size(); i-- > 1;) size[parent[queue[i]]] += size[queue[i]];
  ASSERT_EQ(r.up.size(), n);
  ASSERT_EQ(r.peeled.size(), n - 1);
  std::vector<std::uint32_t> position(n, kNoVertex);
  for (std::uint32_t i = 0; i < r.peeled.size(); ++i) {
    ASSERT_EQ(position[r.peeled[i]], kNoVertex) << "node " << r.peeled[i] << " peeled twice";
    position[r.peeled[i]] = i;
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    EXPECT_EQ(r.up[k].parent, parent[k]) << "node " << k;
    EXPECT_EQ(r.up[k].arc, arc[k]) << "node " << k;
    EXPECT_EQ(r.up[k].depth, depth[k]) << "node " << k;
    EXPECT_EQ(r.subtree[k].size, size[k]) << "node " << k;
    std::uint32_t largestChild = 0;
    for (const auto& [other, a] : adjacent[k])
      if (parent[other] == k) largestChild = std::max(largestChild, size[other]);
    if (largestChild == 0) {
      EXPECT_EQ(r.subtree[k].heavy, kNoVertex) << "leaf " << k;
    } else {
      ASSERT_NE(r.subtree[k].heavy, kNoVertex) << "node " << k;
      EXPECT_EQ(parent[r.subtree[k].heavy], k) << "node " << k;
      EXPECT_EQ(size[r.subtree[k].heavy], largestChild) << "node " << k;
    }
    EXPECT_EQ(r.subtree[k].heavySize, largestChild) << "node " << k;
    if (k == r.root) continue;
    ASSERT_NE(position[k], kNoVertex) << "node " << k << " never peeled";
    if (parent[k] != r.root) {
      EXPECT_LT(position[k], position[parent[k]]) << "node " << k << " after its parent";
    }
  }
}

}  // namespace

TEST(RootedSkeleton, KnowsParentsDepthsAndSubtreesOfASmallTree) {
  // Rooted at 0: 1 and 6 hang on 0, 2 and 3 on 1, 4 and 5 on 3.
  // Arcs: 0–1 (0), 1–2 (1), 1–3 (2), 3–4 (3), 3–5 (4), 0–6 (5).
  const std::vector<SkeletonArc> arcs{{0, 1, 0}, {1, 2, 0}, {3, 1, 0}, {3, 4, 0}, {5, 3, 0}, {0, 6, 0}};
  const RootedSkeleton r = rootSkeleton(arcs, 7, 0);
  const std::vector<std::uint32_t> parent{kNoVertex, 0, 1, 1, 3, 3, 0}, arc{kNoVertex, 0, 1, 2, 3, 4, 5},
      depth{0, 1, 2, 2, 3, 3, 1}, size{7, 5, 1, 3, 1, 1, 1}, heavy{1, 3, kNoVertex, 4, kNoVertex, kNoVertex, kNoVertex};
  for (std::uint32_t k = 0; k < 7; ++k) {
    EXPECT_EQ(r.up[k].parent, parent[k]) << "node " << k;
    EXPECT_EQ(r.up[k].arc, arc[k]) << "node " << k;
    EXPECT_EQ(r.up[k].depth, depth[k]) << "node " << k;
    EXPECT_EQ(r.subtree[k].size, size[k]) << "node " << k;
    EXPECT_EQ(r.subtree[k].heavy, heavy[k]) << "node " << k;  // 4 and 5 tie: the first peeled, 4
  }
  // Rooted at a leaf instead, the same arcs point the other way along the path to it.
  const RootedSkeleton atLeaf = rootSkeleton(arcs, 7, 5);
  EXPECT_EQ(atLeaf.up[5].parent, kNoVertex);
  EXPECT_EQ(atLeaf.up[3].parent, 5u);
  EXPECT_EQ(atLeaf.up[1].parent, 3u);
  EXPECT_EQ(atLeaf.up[0].parent, 1u);
  EXPECT_EQ(atLeaf.up[6].depth, 4u);
  EXPECT_EQ(atLeaf.subtree[3].size, 6u);
  EXPECT_EQ(atLeaf.subtree[3].heavySize, 4u);  // 1, with 0, 2 and 6
  expectRootedLikeABreadthFirstSearch(arcs, 7, atLeaf);
}

TEST(RootedSkeleton, MatchesABreadthFirstSearchOnRandomTrees) {
  std::mt19937 rng(11);
  for (std::uint32_t n : {1u, 2u, 3u, 10u, 100u, 5000u}) {
    for (int trial = 0; trial < 4; ++trial) {
      // Node i > 0 hangs on an earlier one (a path, a star, or random), then the names shuffled.
      std::vector<std::uint32_t> name(n);
      std::iota(name.begin(), name.end(), 0u);
      std::shuffle(name.begin(), name.end(), rng);
      std::vector<SkeletonArc> arcs;
      for (std::uint32_t i = 1; i < n; ++i) {
        const std::uint32_t to = trial == 0 ? i - 1 : trial == 1 ? 0 : static_cast<std::uint32_t>(rng() % i);
        arcs.push_back(rng() % 2 ? SkeletonArc{name[i], name[to], 0} : SkeletonArc{name[to], name[i], 0});
      }
      std::shuffle(arcs.begin(), arcs.end(), rng);
      const auto root = static_cast<std::uint32_t>(rng() % n);
      SCOPED_TRACE("n " + std::to_string(n) + ", trial " + std::to_string(trial));
      expectRootedLikeABreadthFirstSearch(arcs, n, rootSkeleton(arcs, n, root));
    }
  }
}

TEST(RootedSkeleton, RefusesArcsThatAreNoTree) {
  // A cycle (and a node apart), and two pieces.
  EXPECT_THROW(rootSkeleton({{0, 1, 0}, {1, 2, 0}, {2, 0, 0}}, 4, 0), std::logic_error);
  EXPECT_THROW(rootSkeleton({{0, 1, 0}, {2, 3, 0}}, 4, 0), std::logic_error);
  EXPECT_THROW(rootSkeleton({}, 2, 1), std::logic_error);
  EXPECT_NO_THROW(rootSkeleton({}, 1, 0));
}

TEST(Link, PiecesFollowTheTriangulationsEdges) {
  const auto& d = Grid::neighborDeltas();
  const auto bit = [&](int dx, int dy, int dz) {
    for (int k = 0; k < 14; ++k)
      if (d[static_cast<std::size_t>(k)] == std::array<int, 3>{dx, dy, dz}) return static_cast<std::uint16_t>(1u << k);
    ADD_FAILURE() << "no neighbour " << dx << dy << dz;
    return std::uint16_t{0};
  };
  EXPECT_TRUE(linkConnected(0)) << "no neighbours: no second piece";
  EXPECT_TRUE(linkConnected(0x3FFF)) << "the whole link is a sphere";
  EXPECT_TRUE(linkConnected(bit(1, 0, 0))) << "one neighbour";
  EXPECT_FALSE(linkConnected(bit(1, 0, 0) | bit(-1, 0, 0))) << "opposite neighbours: a saddle's two pieces";
  EXPECT_TRUE(linkConnected(bit(1, 0, 0) | bit(1, 1, 0))) << "(1,0,0) and (1,1,0) are neighbours of each other";
  EXPECT_FALSE(linkConnected(bit(1, 0, 0) | bit(0, 1, 0))) << "(1,0,0) and (0,1,0) are not (their cube diagonal is not an edge)";
  EXPECT_TRUE(linkConnected(bit(1, 0, 0) | bit(0, 1, 0) | bit(1, 1, 0))) << "joined through (1,1,0)";
  // Every neighbour but one: still one piece (a sphere less a point).
  for (int k = 0; k < 14; ++k) EXPECT_TRUE(linkConnected(static_cast<std::uint16_t>(0x3FFF & ~(1u << k)))) << k;
  // The two poles of the (1,1,1) diagonal with nothing between them: two pieces.
  EXPECT_FALSE(linkConnected(bit(1, 1, 1) | bit(-1, -1, -1)));
}

TEST(VertexOrder, SortsByValueThenIndexForEveryType) {
  const std::vector<double> values{3, -1, 3, 0, -1, 7, 0, 3};
  for (auto type : {lwv::ScalarType::Int16, lwv::ScalarType::Float32}) {
    const Volume v = fromValues({8, 1, 1}, values, type);
    EXPECT_EQ(sortVertices(v.view()), (std::vector<Vertex>{1, 4, 3, 6, 0, 2, 7, 5}));
  }
  const Volume u = fromValues({4, 1, 1}, {300, 2, 65535, 2}, lwv::ScalarType::UInt16);
  EXPECT_EQ(sortVertices(u.view()), (std::vector<Vertex>{1, 3, 0, 2}));
  const float tiny = std::numeric_limits<float>::denorm_min(), big = std::numeric_limits<float>::max();
  const Volume f = fromValues({6, 1, 1}, {-0.0, big, tiny, -big, 0.0, -tiny});
  EXPECT_EQ(sortVertices(f.view()), (std::vector<Vertex>{3, 5, 0, 4, 2, 1}));  // −0.0 == +0.0: index order
}

TEST(ContourTree, MatchesBruteForceOnSmallVolumes) {
  expectContourTreeMatchesBruteForce(smoothRandomVolume(1, {6, 5, 4}));
  expectContourTreeMatchesBruteForce(smoothRandomVolume(2, {5, 5, 5}));
  std::mt19937 rng(3);
  std::vector<double> noise(7 * 6 * 5);
  for (auto& x : noise) x = static_cast<double>(rng() % 1000);
  expectContourTreeMatchesBruteForce(fromValues({7, 6, 5}, noise));
  // Mostly interior vertices, and every stored type (each reads its keys its own way): noise of
  // few values, so that ties run through the sweeps' neighbour tests too.
  std::vector<double> coarse(9 * 8 * 7);
  for (auto& x : coarse) x = static_cast<double>(rng() % 7);
  for (auto type : {lwv::ScalarType::UInt8, lwv::ScalarType::UInt16, lwv::ScalarType::Int16, lwv::ScalarType::Float32})
    expectContourTreeMatchesBruteForce(fromValues({9, 8, 7}, coarse, type));
}

// The links the scan hands to the merge trees' sweeps: for every candidate, exactly its
// neighbours above and below in the total order (ties by index), at borders too.
TEST(NeighbourhoodScan, CandidatesLinksAreTheirNeighboursAboveAndBelow) {
  std::mt19937 rng(5);
  for (const lwv::Dims dims : {lwv::Dims{23, 5, 4}, lwv::Dims{1, 1, 9}, lwv::Dims{3, 1, 4}}) {
    std::vector<double> values(lwv::voxelCount(dims));
    for (auto& x : values) x = static_cast<double>(rng() % 4);
    for (auto type : {lwv::ScalarType::UInt8, lwv::ScalarType::Float32}) {
      const Volume volume = fromValues(dims, values, type);
      const Grid grid(dims);
      const NeighbourhoodScan scan = scanNeighbourhoods(grid, volume.view());
      ASSERT_EQ(scan.links.size(), scan.candidates.size());
      for (std::size_t c = 0; c < scan.candidates.size(); ++c) {
        const Vertex v = scan.candidates[c];
        std::uint32_t above = 0, below = 0;
        grid.forEachNeighborIndexed(v, [&](int k, Vertex u) {
          (precedes(volume.view(), v, u) ? above : below) |= 1u << k;
        });
        EXPECT_EQ(upperLink(scan.links[c]), above) << "vertex " << v;
        EXPECT_EQ(lowerLink(scan.links[c]), below) << "vertex " << v;
      }
    }
  }
}

// Every type is scanned many voxels of a row at a time (SIMD lanes) and, as a reference, one at
// a time: both must give the same steps, candidates and links, including at the rows' ends,
// among ties and at the ends of the types' ranges (unsigned words across the sign bit that SSE2's
// signed compares flip, int16's extremes, floats' ±FLT_MAX, denormals, values one ulp apart and
// −0.0 against +0.0).
TEST(NeighbourhoodScan, ManyAtOnceAgreesWithOneAtATime) {
  std::mt19937 rng(11);
  const auto expectSameScan = [](const lwv::Dims& dims, const std::vector<double>& values, lwv::ScalarType type) {
    const Grid grid(dims);
    const Volume v = fromValues(dims, values, type);
    const NeighbourhoodScan x = scanNeighbourhoods(grid, v.view(), true), y = scanNeighbourhoods(grid, v.view(), false);
    const std::string where = std::to_string(dims[0]) + "×" + std::to_string(dims[1]) + "×" + std::to_string(dims[2]) +
                              " type " + std::to_string(static_cast<int>(type));
    EXPECT_EQ(x.step, y.step) << where;
    EXPECT_EQ(x.candidates, y.candidates) << where;
    EXPECT_EQ(x.links, y.links) << where;
  };
  const float fmax = std::numeric_limits<float>::max(), denormal = std::numeric_limits<float>::denorm_min();
  for (const lwv::Dims dims : {lwv::Dims{53, 7, 6}, lwv::Dims{18, 4, 3}, lwv::Dims{17, 3, 3}, lwv::Dims{11, 4, 4}, lwv::Dims{64, 9, 5}}) {
    for (const int levels : {2, 5, 256}) {
      std::vector<double> values(lwv::voxelCount(dims));
      for (auto& x : values) x = static_cast<double>(rng() % static_cast<unsigned>(levels));
      for (std::size_t i = 0; i < values.size(); i += 37) values[i] = i % 2 ? 255.0 : 0.0;  // the byte's extremes
      expectSameScan(dims, values, lwv::ScalarType::UInt8);
      std::vector<double> words(values), signedWords(values), floats(values);
      for (std::size_t i = 0; i < words.size(); ++i) {
        words[i] = values[i] * 257.0 - (i % 3 == 0 && values[i] > 0 ? 1.0 : 0.0);
        signedWords[i] = words[i] - 32768.0;  // −32768 … 32767, across zero
      }
      expectSameScan(dims, words, lwv::ScalarType::UInt16);
      expectSameScan(dims, signedWords, lwv::ScalarType::Int16);
      // Floats: the levels spread over the extremes of the type, and ties between −0.0 and +0.0.
      const std::array<double, 9> specials{-fmax, -1.0, -denormal, -0.0, 0.0, denormal, 1.0,
                                           std::nextafter(1.0f, 2.0f), fmax};
      for (std::size_t i = 0; i < floats.size(); ++i) {
        const double special = specials[static_cast<std::size_t>(values[i]) % specials.size()];
        floats[i] = levels <= 5 || i % 2 ? special : (values[i] - 128.0) * 0.37;
      }
      expectSameScan(dims, floats, lwv::ScalarType::Float32);
    }
  }
}

TEST(ContourTree, MatchesBruteForceOnLongRowsOfBytes) {
  std::mt19937 rng(5);
  std::vector<double> coarse(37 * 5 * 4);
  for (auto& x : coarse) x = static_cast<double>(rng() % 6);
  expectContourTreeMatchesBruteForce(fromValues({37, 5, 4}, coarse, lwv::ScalarType::UInt8));
}

// Every voxel's arc, checked on a volume too big for the brute force by an independent rule:
// a voxel lies on the tree path between the maximum and the minimum that its steepest ascent and
// descent reach (the image of a monotone path is monotone), where that path crosses its value.
// The tree path is walked naively (no search structure), the ascents go to the highest
// neighbour (the placement follows the nearest). Noise of a few grey levels over smooth bumps:
// long trunks, many small branches, long searches.
TEST(ContourTree, EveryVoxelLiesWhereItsMonotonePathsCrossItsValue) {
  const lwv::Dims dims{40, 36, 30};
  const Volume smooth = smoothRandomVolume(4, dims);
  std::mt19937 rng(12);
  std::vector<double> values(smooth.size());
  for (std::uint32_t i = 0; i < values.size(); ++i) values[i] = std::floor(smooth.view().valueAt(i) * 40.0) + rng() % 4;
  const Volume v = fromValues(dims, values, lwv::ScalarType::UInt8);
  const Topology t = computeTopology(v);
  const Grid grid(dims);
  const auto rank = rankOf(referenceOrder(v, t));
  const auto arcs = static_cast<std::uint32_t>(t.skeletonArcs.size());
  // The skeleton rooted at node 0: parent node and the arc to it, and depth.
  const auto nodes = static_cast<std::uint32_t>(t.nodes.size());
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> around(nodes);
  for (std::uint32_t a = 0; a < arcs; ++a) {
    around[t.skeletonArcs[a].upper].push_back({t.skeletonArcs[a].lower, a});
    around[t.skeletonArcs[a].lower].push_back({t.skeletonArcs[a].upper, a});
  }
  std::vector<std::uint32_t> parent(nodes, kNoVertex), parentArc(nodes, kNoVertex), depth(nodes, 0);
  std::vector<std::uint32_t> queue{0};
  std::vector<bool> seen(nodes, false);
  seen[0] = true;
  for (std::size_t h = 0; h < queue.size(); ++h)
    for (auto [w, a] : around[queue[h]])
      if (!seen[w]) {
        seen[w] = true;
        parent[w] = queue[h], parentArc[w] = a, depth[w] = depth[queue[h]] + 1;
        queue.push_back(w);
      }
  std::map<Vertex, std::uint32_t> nodeOf;
  for (std::uint32_t k = 0; k < nodes; ++k) nodeOf[t.nodes[k]] = k;
  const auto steepest = [&](Vertex x, bool up) {
    while (true) {
      Vertex best = x;
      grid.forEachNeighbor(x, [&](Vertex u) {
        if (up ? rank[u] > rank[best] : rank[u] < rank[best]) best = u;
      });
      if (best == x) return x;
      x = best;
    }
  };
  std::uint32_t checked = 0;
  for (Vertex x = 0; x < grid.size(); ++x) {
    const std::uint32_t segment = t.voxelSegment[x];
    if (segment >= arcs) {
      ASSERT_EQ(t.nodes[segment - arcs], x) << "a node's own segment";
      continue;
    }
    std::uint32_t a = nodeOf.at(steepest(x, true)), b = nodeOf.at(steepest(x, false));
    std::uint32_t found = kNoVertex;
    const auto consider = [&](std::uint32_t arc) {
      if (rank[t.nodes[t.skeletonArcs[arc].lower]] < rank[x] && rank[x] < rank[t.nodes[t.skeletonArcs[arc].upper]]) {
        EXPECT_EQ(found, kNoVertex) << "the path crosses the voxel's value once";
        found = arc;
      }
    };
    while (a != b) {
      if (depth[a] >= depth[b]) consider(parentArc[a]), a = parent[a];
      else consider(parentArc[b]), b = parent[b];
    }
    ASSERT_EQ(segment, found) << "voxel " << x;
    ++checked;
  }
  EXPECT_GT(checked, grid.size() / 2);
}

TEST(ContourTree, HandlesPlateausAndTies) {
  expectContourTreeMatchesBruteForce(fromValues({4, 4, 4}, std::vector<double>(64, 5.0)));  // constant
  std::vector<double> two(5 * 4 * 3);
  for (std::size_t i = 0; i < two.size(); ++i) two[i] = (i * 7 % 5) < 2 ? 1.0 : 2.0;
  expectContourTreeMatchesBruteForce(fromValues({5, 4, 3}, two, lwv::ScalarType::UInt8));
  std::vector<double> ties(6 * 6 * 6);
  for (std::size_t i = 0; i < ties.size(); ++i) ties[i] = static_cast<double>((i / 17) % 3);  // long runs
  expectContourTreeMatchesBruteForce(fromValues({6, 6, 6}, ties, lwv::ScalarType::UInt8));
}

// Rows long enough for the passes' blocks of voxels that all step along their row (kRowBlock):
// plateau rows, rows that rise along x (whose arcs may end between two of their voxels, at a
// critical point of another row with a value in between) and rows that fall from `top`, with
// spikes among them (one voxel in `spikeEvery`, on average).
namespace {
Volume plateauAndRampRows(const lwv::Dims& dims, double top, unsigned spikeEvery, std::mt19937& rng) {
  std::vector<double> values(lwv::voxelCount(dims));
  for (std::uint32_t z = 0, i = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x, ++i) {
        const std::uint32_t kind = (y + 2 * z) % 3;
        values[i] = kind == 0 ? 20.0 : kind == 1 ? 2.0 * x + y : top - 2.0 * x - z;
        if (rng() % spikeEvery == 0) values[i] = static_cast<double>(rng() % static_cast<unsigned>(top + 10.0));
      }
  return fromValues(dims, values, lwv::ScalarType::UInt8);
}
}  // namespace

// Each voxel's path ends, against a naive walk of its steps: along plateaus and ramps, and on
// noise.
TEST(MonotonePaths, EveryVoxelsEndsAreWhereItsStepsLead) {
  std::mt19937 rng(23);
  const auto check = [](const Volume& v) {
    const Grid grid(v.dims);
    const NeighbourhoodScan scan = scanNeighbourhoods(grid, v.view());
    const CandidateSet candidates(scan.candidates, grid.size());
    const Extrema extrema = findExtrema(scan.links);
    const MonotonePathEnds ends = monotonePathEnds(grid, scan.step, candidates, extrema);
    const auto endOf = [&](Vertex u, bool up) {
      for (int k; (k = up ? stepUp(scan.step[u]) : stepDown(scan.step[u])) != kNoNeighbour;)
        u = static_cast<Vertex>(std::int64_t{u} + grid.offset(k));
      return extrema.numberOf[candidates.idOf(u)];
    };
    for (Vertex u = 0; u < grid.size(); ++u) {
      ASSERT_EQ(ends.maximumOf[u], endOf(u, true)) << "voxel " << u;
      ASSERT_EQ(ends.minimumOf[u], endOf(u, false)) << "voxel " << u;
    }
  };
  const lwv::Dims dims{70, 5, 4};
  check(plateauAndRampRows(dims, 200.0, 29, rng));
  std::vector<double> noise(lwv::voxelCount(dims));
  for (auto& x : noise) x = static_cast<double>(rng() % 7);
  check(fromValues(dims, noise, lwv::ScalarType::UInt8));
  check(fromValues({33, 3, 3}, std::vector<double>(297, 4.0), lwv::ScalarType::UInt8));  // one plateau
}

// A broken invariant (an extremum missing from the candidates) ends the walks with an error,
// raised on whichever thread meets it, instead of a walk off the extremum through memory.
TEST(MonotonePaths, RefuseAnExtremumThatIsNoCandidate) {
  const Volume v = smoothRandomVolume(5, {9, 8, 7});
  const Grid grid(v.dims);
  const NeighbourhoodScan scan = scanNeighbourhoods(grid, v.view());
  const Extrema extrema = findExtrema(scan.links);
  const CandidateSet whole(scan.candidates, grid.size());
  std::vector<Vertex> broken;
  bool dropped = false;
  for (std::uint32_t c = 0; c < scan.candidates.size(); ++c) {
    if (!dropped && upperLink(scan.links[c]) == 0) {
      dropped = true;  // the first maximum
      continue;
    }
    broken.push_back(scan.candidates[c]);
  }
  ASSERT_TRUE(dropped);
  EXPECT_NO_THROW(monotonePathEnds(grid, scan.step, whole, extrema));
  EXPECT_THROW(monotonePathEnds(grid, scan.step, CandidateSet(broken, grid.size()), extrema), std::logic_error);
}

TEST(ContourTree, MatchesBruteForceAlongLongPlateausAndRamps) {
  std::mt19937 rng(21);
  expectContourTreeMatchesBruteForce(plateauAndRampRows({41, 4, 3}, 90.0, 23, rng));
}

TEST(ContourTree, HandlesDegenerateGrids) {
  expectContourTreeMatchesBruteForce(fromValues({1, 1, 1}, {4}));
  expectContourTreeMatchesBruteForce(fromValues({1, 1, 9}, {0, 5, 2, 8, 1, 1, 9, 3, 4}));
  expectContourTreeMatchesBruteForce(fromValues({2, 2, 2}, {3, 1, 4, 1, 5, 9, 2, 6}));
  expectContourTreeMatchesBruteForce(fromValues({1, 7, 6}, std::vector<double>(42, 0.0)));
  expectContourTreeMatchesBruteForce(smoothRandomVolume(9, {1, 8, 7}));
}

TEST(ContourTree, HandlesFloatExtremes) {
  const double fmax = std::numeric_limits<float>::max(), den = std::numeric_limits<float>::denorm_min();
  const double ulp = std::nextafter(1.0f, 2.0f);
  expectContourTreeMatchesBruteForce(
      fromValues({3, 3, 2}, {fmax, -fmax, den, -den, 0.0, -0.0, 1.0, ulp, fmax, -fmax, 1.0, ulp, den, 0.0, -0.0, 1.0,
                             fmax, ulp}));
}

TEST(BranchDecomposition, BranchesArePersistencePairsOfAnIndependentComputation) {
  for (std::uint32_t seed = 10; seed < 16; ++seed) {
    const Volume v = smoothRandomVolume(seed, {11, 9, 8});
    const Topology t = computeTopology(v);
    expectValidDecomposition(v, t);
    EXPECT_EQ(t.decomposition.overlaps, 0u);
    const double eps = 1e-9;
    std::set<std::pair<std::uint32_t, std::uint32_t>> maxPairs, minPairs;
    for (std::size_t b = 1; b < t.decomposition.branches.size(); ++b) {
      const auto& br = t.decomposition.branches[b];
      if (br.persistence <= eps) continue;
      (br.kind == lwv::BranchKind::Max ? maxPairs : minPairs).insert({br.extremum, br.saddle});
    }
    EXPECT_EQ(maxPairs, referencePairs(v, true, eps)) << "seed " << seed;
    EXPECT_EQ(minPairs, referencePairs(v, false, eps)) << "seed " << seed;
  }
}

TEST(BranchDecomposition, DegenerateVolumesGiveValidDecompositions) {
  for (const auto& v : {fromValues({1, 1, 1}, {4}), fromValues({1, 1, 9}, {0, 5, 2, 8, 1, 1, 9, 3, 4}),
                        fromValues({2, 2, 2}, {3, 1, 4, 1, 5, 9, 2, 6}), fromValues({4, 4, 4}, std::vector<double>(64, 5.0)),
                        smoothRandomVolume(4, {1, 9, 9})}) {
    const Topology t = computeTopology(v);
    expectValidDecomposition(v, t);
  }
  const Topology constant = computeTopology(fromValues({4, 4, 4}, std::vector<double>(64, 5.0)));
  EXPECT_EQ(constant.decomposition.branches.size(), 1u) << "a plateau is a ramp in index order: one branch";
  EXPECT_EQ(constant.decomposition.branches[0].persistence, 0.0);
}

TEST(Simplification, KeepsTheMostImportantBranchesAndFoldsTheRest) {
  const Volume v = smoothRandomVolume(21, {12, 11, 10});
  const Topology t = computeTopology(v, {}, {Ties::Geometry, 2.0, 0.0});  // no noise floor: every branch counts
  const auto full = t.decomposition.branches.size();
  ASSERT_GT(full, 8u);
  for (std::uint32_t n : {1u, 2u, 5u, 0u}) {
    const Simplification s = simplify(t.decomposition, {n, 0.0, Measure::Persistence, 2.0, 0.0}, v.view());
    const std::size_t expected = n == 0 ? full : std::min<std::size_t>(n, full);
    ASSERT_EQ(s.branches.size(), expected);
    const auto labels = labelVoxels(s, t.decomposition, t.voxelSegment);
    std::vector<std::uint64_t> count(s.branches.size(), 0);
    for (auto l : labels) {
      ASSERT_LT(l, s.branches.size());
      ++count[l];
    }
    std::uint64_t total = 0;
    for (const auto& b : s.branches) {
      EXPECT_EQ(count[b.id], b.voxels) << "branch " << b.id;
      EXPECT_LT(b.parent, s.branches.size());
      EXPECT_LE(b.minValue, b.maxValue);
      total += b.voxels;
    }
    EXPECT_EQ(total, v.size());
    EXPECT_EQ(s.branches[0].kind, lwv::BranchKind::Root);
  }
  // A persistence threshold keeps exactly the subtrees holding a branch at least that persistent.
  const double range = v.maxValue - v.minValue;
  const Simplification s = simplify(t.decomposition, {0, 0.2, Measure::Persistence}, v.view());
  std::size_t strong = 0;
  for (std::size_t b = 1; b < full; ++b) strong += t.decomposition.branches[b].persistence >= 0.2 * range;
  EXPECT_GE(s.branches.size(), strong + 1);
  for (std::size_t id = 1; id < s.branches.size(); ++id) EXPECT_GT(s.branches[id].persistence, 0.0);
  const Simplification byVolume = simplify(t.decomposition, {3, 0.0, Measure::Volume}, v.view());
  EXPECT_EQ(byVolume.branches.size(), 3u);
}

TEST(Simplification, ThreeSeparateBlobsOfEqualDensityGetThreeBranches) {
  const lwv::Dims dims{30, 12, 12};
  std::vector<double> values(lwv::voxelCount(dims));
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x) {
        double f = 0;
        for (double cx : {5.0, 15.0, 25.0}) {
          const double d2 = (x - cx) * (x - cx) + (y - 6.0) * (y - 6.0) + (z - 6.0) * (z - 6.0);
          f = std::max(f, 200.0 * std::exp(-d2 / 8.0));
        }
        values[lwv::voxelIndex(dims, x, y, z)] = f;
      }
  const Volume v = makeVolume(dims, lwv::ScalarType::UInt8, values);
  const Topology t = computeTopology(v);
  const Simplification s = simplify(t.decomposition, {3, 0.0, Measure::Persistence}, v.view());
  const auto labels = labelVoxels(s, t.decomposition, t.voxelSegment);
  ASSERT_EQ(s.branches.size(), 3u);
  std::set<lwv::BranchId> centres;
  for (std::uint32_t cx : {5u, 15u, 25u}) centres.insert(labels[lwv::voxelIndex(dims, cx, 6, 6)]);
  EXPECT_EQ(centres.size(), 3u) << "each blob's centre carries its own branch";
}

// Degenerate grids of one voxel's thickness (2-D slabs) are valid volumes: random noise on each
// orientation, in both orders. Issue 21: 9 of 36 such volumes were refused with "a contour-tree
// arc belongs to no branch".
TEST(ContourTree, NoiseOnSlabsOfOneVoxelsThickness) {
  std::mt19937 rng(36);
  for (const lwv::Dims dims : {lwv::Dims{1, 64, 64}, lwv::Dims{64, 1, 64}, lwv::Dims{64, 64, 1}})
    for (int k = 0; k < 12; ++k) {
      std::vector<double> noise(lwv::voxelCount(dims));
      for (auto& x : noise) x = static_cast<double>(rng() % 256);
      const Volume v = fromValues(dims, noise, lwv::ScalarType::UInt8);
      for (const Ties ties : {Ties::Index, Ties::Geometry}) {
        Topology t;
        ASSERT_NO_THROW(t = computeTopology(v, {}, {ties})) << dims[0] << "×" << dims[1] << "×" << dims[2] << " #" << k;
        expectValidDecomposition(v, t);
      }
    }
  for (const lwv::Dims dims : {lwv::Dims{1, 12, 11}, lwv::Dims{12, 1, 11}, lwv::Dims{12, 11, 1}}) {
    std::vector<double> noise(lwv::voxelCount(dims));
    for (auto& x : noise) x = static_cast<double>(rng() % 256);
    expectContourTreeMatchesBruteForce(fromValues(dims, noise, lwv::ScalarType::UInt8));
  }
}
