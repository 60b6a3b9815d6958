#include "topology/skeleton.hpp"

#include "topology/union_find.hpp"

namespace lwv::kernel::topology {

Skeleton buildSkeleton(ContourTree&& ct) {
  const auto n = static_cast<std::uint32_t>(ct.next.size());
  // Contour-tree degrees; a vertex is critical unless it has exactly one edge up and one down.
  std::vector<std::uint8_t> up(n, 0), down(n, 0);
  for (Vertex v = 0; v < n; ++v) {
    const Vertex w = ct.next[v];
    if (w == kNoVertex) continue;
    if (ct.goesDown(v)) {
      ++down[v];
      ++up[w];
    } else {
      ++up[v];
      ++down[w];
    }
  }
  auto regular = [&](Vertex v) { return up[v] == 1 && down[v] == 1; };

  Skeleton s;
  s.segment.assign(n, 0);
  std::vector<std::uint32_t>& nodeOf = s.segment;  // reused: node index of critical vertices for now
  for (Vertex v = 0; v < n; ++v)
    if (!regular(v)) {
      nodeOf[v] = static_cast<std::uint32_t>(s.nodes.size());
      s.nodes.push_back(v);
    }

  // Regular vertices joined by an edge lie on the same arc.
  std::vector<Vertex> uf(n);
  for (Vertex v = 0; v < n; ++v) uf[v] = v;
  for (Vertex v = 0; v < n; ++v) {
    const Vertex w = ct.next[v];
    if (w != kNoVertex && regular(v) && regular(w)) {
      const Vertex a = findRoot(uf, v), b = findRoot(uf, w);
      if (a != b) uf[a] = b;
    }
  }
  // Number the arcs: one per component of regular vertices, one per critical–critical edge.
  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::vector<std::uint32_t> arcOfRoot(n, kNone);
  auto arcOfRegular = [&](Vertex v) {
    const Vertex r = findRoot(uf, v);
    if (arcOfRoot[r] == kNone) {
      arcOfRoot[r] = static_cast<std::uint32_t>(s.arcs.size());
      s.arcs.push_back({});
    }
    return arcOfRoot[r];
  };
  for (Vertex v = 0; v < n; ++v) {
    const Vertex w = ct.next[v];
    if (w == kNoVertex) continue;
    const bool vDown = ct.goesDown(v);  // v above w
    if (regular(v) && regular(w)) continue;
    if (!regular(v) && !regular(w)) {
      s.arcs.push_back(vDown ? SkeletonArc{nodeOf[v], nodeOf[w], 0} : SkeletonArc{nodeOf[w], nodeOf[v], 0});
      continue;
    }
    const Vertex reg = regular(v) ? v : w, crit = regular(v) ? w : v;
    const bool critAbove = (crit == v) == vDown;
    SkeletonArc& arc = s.arcs[arcOfRegular(reg)];
    (critAbove ? arc.upper : arc.lower) = nodeOf[crit];
  }
  // Segments: arcs first, then nodes.
  const auto arcCount = static_cast<std::uint32_t>(s.arcs.size());
  for (Vertex v = 0; v < n; ++v) {
    if (regular(v)) {
      const std::uint32_t a = arcOfRegular(v);
      ++s.arcs[a].voxels;
      s.segment[v] = a;
    } else {
      s.segment[v] = arcCount + nodeOf[v];
    }
  }
  return s;
}

}  // namespace lwv::kernel::topology
