#include "topology/skeleton.hpp"

namespace lwv::kernel::topology {

Skeleton buildSkeleton(const ContourTree& ct) {
  const auto n = static_cast<std::uint32_t>(ct.next.size());
  // Contour-tree degrees, up in the low and down in the high nibble (each ≤ 14: a vertex's link
  // has 14 vertices), one byte per vertex so that the scattered updates touch one array; a
  // vertex is critical unless it has exactly one edge up and one down. The edge of the vertex
  // kAhead on is asked for early: next[] is read in order, what it points at is scattered.
  constexpr Vertex kAhead = 32;
  std::vector<std::uint8_t> degree(n, 0);
  const auto prefetchEdgeEnd = [&](Vertex v) {
    if (v + kAhead < n && ct.next[v + kAhead] != kNoVertex) __builtin_prefetch(&degree[ct.next[v + kAhead]], 1);
  };
  for (Vertex v = 0; v < n; ++v) {
    prefetchEdgeEnd(v);
    const Vertex w = ct.next[v];
    if (w == kNoVertex) continue;
    const bool down = ct.goesDown(v);
    degree[v] = static_cast<std::uint8_t>(degree[v] + (down ? 0x10 : 0x01));
    degree[w] = static_cast<std::uint8_t>(degree[w] + (down ? 0x01 : 0x10));
  }
  auto regular = [&](Vertex v) { return degree[v] == 0x11; };

  Skeleton s;
  s.segment.assign(n, 0);
  std::vector<std::uint32_t>& nodeOf = s.segment;  // reused: node index of critical vertices for now
  // Reserved exactly: the skeleton is a tree over the critical vertices, so it has one arc fewer
  // than nodes (no doubling leaves capacity that huge pages would make resident).
  std::uint32_t critical = 0;
  for (Vertex v = 0; v < n; ++v) critical += regular(v) ? 0 : 1;
  s.nodes.reserve(critical);
  s.arcs.reserve(critical > 0 ? critical - 1 : 0);
  for (Vertex v = 0; v < n; ++v)
    if (!regular(v)) {
      nodeOf[v] = static_cast<std::uint32_t>(s.nodes.size());
      s.nodes.push_back(v);
    }

  // Arcs without union–find: each vertex's one edge goes to next[v], and along an arc the edges
  // all point the same way (a vertex with none of its arc's two edges is the tree's last vertex),
  // so following next from a regular vertex through regular vertices ends at the same vertex for
  // the whole arc. Each walk numbers the arc it ends on (or takes the number it meets) and hands
  // it to every vertex it passed: each vertex is walked over once.
  constexpr std::uint32_t kUnknown = 0xFFFFFFFFu;
  std::vector<std::uint32_t> arcOf(n, kUnknown);
  std::vector<Vertex> walk;
  for (Vertex v = 0; v < n; ++v) {
    if (!regular(v) || arcOf[v] != kUnknown) continue;
    walk.clear();
    Vertex u = v;
    std::uint32_t arc = kUnknown;
    while (true) {
      walk.push_back(u);
      const Vertex w = ct.next[u];
      if (w == kNoVertex || !regular(w)) break;  // u is where this arc's walks end
      if (arcOf[w] != kUnknown) {
        arc = arcOf[w];
        break;
      }
      u = w;
    }
    if (arc == kUnknown) {
      arc = static_cast<std::uint32_t>(s.arcs.size());
      s.arcs.push_back({});
    }
    for (Vertex x : walk) arcOf[x] = arc;
  }
  // The arcs' ends, from the edges with a critical end; an edge between two critical vertices is
  // an arc of its own, without voxels.
  for (Vertex v = 0; v < n; ++v) {
    prefetchEdgeEnd(v);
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
    SkeletonArc& arc = s.arcs[arcOf[reg]];
    (critAbove ? arc.upper : arc.lower) = nodeOf[crit];
  }
  // Segments: arcs first, then nodes.
  const auto arcCount = static_cast<std::uint32_t>(s.arcs.size());
  for (Vertex v = 0; v < n; ++v) s.segment[v] = regular(v) ? arcOf[v] : arcCount + nodeOf[v];
  return s;
}

}  // namespace lwv::kernel::topology
