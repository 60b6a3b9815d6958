// The find of the topology's union–find structures: the root of v's set, halving the path as it
// goes (every other vertex on the way is pointed at its grandparent).
#pragma once

#include <vector>

#include "topology/grid.hpp"

namespace lwv::kernel::topology {

inline Vertex findRoot(std::vector<Vertex>& parent, Vertex v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace lwv::kernel::topology
