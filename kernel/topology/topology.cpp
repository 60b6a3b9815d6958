#include "topology/topology.hpp"

#include <chrono>
#include <future>

#include "topology/contour_tree.hpp"
#include "topology/merge_tree.hpp"
#include "topology/skeleton.hpp"
#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

namespace {

class Stages {
 public:
  Stages(const Progress& progress, StageTimings& timings) : progress_(progress), timings_(timings) {}
  template <typename F>
  auto run(const std::string& name, double fraction, F&& f) {
    if (progress_) progress_(name, fraction);
    const auto start = std::chrono::steady_clock::now();
    auto result = f();
    timings_.emplace_back(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return result;
  }

 private:
  const Progress& progress_;
  StageTimings& timings_;
};

}  // namespace

Topology computeTopology(const Volume& volume, const Progress& progress) {
  const lwv::VolumeView view = volume.view();
  const Grid grid(volume.dims);
  Topology t;
  Stages stages(progress, t.timings);

  auto order = stages.run("sort", 0.0, [&] { return sortVertices(view); });
  // The two sweeps are independent: one per core.
  auto trees = stages.run("merge_trees", 0.1, [&] {
    auto split = std::async(std::launch::async, [&] { return computeMergeTree(grid, view, order, Sweep::Up); });
    MergeTree join = computeMergeTree(grid, view, order, Sweep::Down);
    return std::make_pair(std::move(join), split.get());
  });
  std::vector<Vertex>().swap(order);
  std::vector<PersistencePair> maximumPairs = std::move(trees.first.pairs);
  std::vector<PersistencePair> minimumPairs = std::move(trees.second.pairs);
  auto contourTree = stages.run("contour_tree", 0.55, [&] {
    return mergeTrees(std::move(trees.first), std::move(trees.second));
  });
  auto skeleton = stages.run("arcs", 0.75, [&] { return buildSkeleton(std::move(contourTree)); });
  t.criticalNodes = skeleton.nodes.size();
  t.arcs = skeleton.arcs.size();
  t.decomposition = stages.run("branches", 0.9, [&] { return decompose(skeleton, view, maximumPairs, minimumPairs); });
  t.voxelSegment = std::move(skeleton.segment);
  stages.run("regions", 0.95, [&] {
    computeRegions(t.decomposition, t.voxelSegment, view);
    return 0;
  });
  return t;
}

}  // namespace lwv::kernel::topology
