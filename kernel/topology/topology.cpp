#include "topology/topology.hpp"

#include <algorithm>
#include <chrono>
#include <future>
#include <stdexcept>

#include "topology/candidates.hpp"
#include "topology/contour_tree.hpp"
#include "topology/extrema.hpp"
#include "topology/keys.hpp"
#include "topology/merge_tree.hpp"
#include "topology/parallel.hpp"
#include "topology/monotone_paths.hpp"
#include "topology/neighbourhood_scan.hpp"
#include "topology/plateau_blobs.hpp"
#include "topology/regions.hpp"
#include "topology/simplification.hpp"
#include "topology/rooted_skeleton.hpp"
#include "topology/skeleton.hpp"
#include "topology/vertex_order.hpp"
#include "topology/voxel_segments.hpp"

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

Topology computeTopology(const Volume& volume, const Progress& progress, const TopologyOptions& options) {
  const lwv::VolumeView view = volume.view();
  const Grid grid(volume.dims);
  Topology t;
  Stages stages(progress, t.timings);

  if (options.ties == Ties::Geometry)
    t.plateaus = stages.run("plateaus", 0.0, [&] { return orderPlateaus(grid, view, volume.spacing); });
  const OrderKeys keys(view, t.plateaus.keys.empty() ? nullptr : t.plateaus.keys.data(),
                       t.plateaus.keys16.empty() ? nullptr : t.plateaus.keys16.data());
  auto scan = stages.run("scan", 0.02, [&] { return scanNeighbourhoods(grid, keys); });
  const CandidateSet candidates(std::move(scan.candidates), grid.size());
  // Named vectors, not a structured binding: lambdas below capture them (clang 14 cannot
  // capture bindings).
  Extrema extrema;
  PathEnds maximumOf, minimumOf;
  stages.run("paths", 0.15, [&] {
    extrema = findExtrema(scan.links);
    MonotonePathEnds ends = monotonePathEnds(grid, scan.step, candidates, extrema);
    maximumOf = std::move(ends.maximumOf);
    minimumOf = std::move(ends.minimumOf);
    return 0;
  });
  auto order = stages.run("sort", 0.25, [&] {
    std::vector<std::uint32_t> sortKeys(candidates.size());
    withKeys(keys, [&](auto key) {
      for (std::uint32_t c = 0; c < candidates.size(); ++c) sortKeys[c] = key(candidates.vertex(c));
      return 0;
    });
    return sortByKey(sortKeys);
  });
  // The two sweeps are independent: one per core.
  auto trees = stages.run("merge_trees", 0.3, [&] {
    auto split = alongside([&] { return computeMergeTree(grid, candidates, extrema, order, scan.links, minimumOf, Sweep::Up); });
    MergeTree join = computeMergeTree(grid, candidates, extrema, order, scan.links, maximumOf, Sweep::Down);
    return std::make_pair(std::move(join), split.get());
  });
  std::vector<std::uint32_t>().swap(order);
  std::vector<std::uint32_t>().swap(scan.links);
  PathEnds().swap(maximumOf);
  std::vector<std::uint32_t>().swap(extrema.numberOf);  // the placement needs only the minima
  std::vector<PersistencePair> maximumPairs = std::move(trees.first.pairs);
  std::vector<PersistencePair> minimumPairs = std::move(trees.second.pairs);
  ContourTree contourTree = stages.run("contour_tree", 0.5, [&] {
    return mergeTrees(std::move(trees.first), std::move(trees.second));
  });
  Skeleton skeleton = stages.run("arcs", 0.6, [&] { return buildSkeleton(contourTree); });
  ContourTree().swap(contourTree);
  // The skeleton over the candidates: its segments per compact id, its nodes as grid vertices.
  const std::vector<std::uint32_t> candidateSegment = std::move(skeleton.segment);
  std::vector<Vertex> nodeVertices(skeleton.nodes.size());
  for (std::size_t k = 0; k < nodeVertices.size(); ++k) nodeVertices[k] = candidates.vertex(skeleton.nodes[k]);
  const auto arcCount = static_cast<std::uint32_t>(skeleton.arcs.size());
  RootedSkeleton rooted = stages.run("rooted_tree", 0.62, [&] {
    return rootSkeleton(skeleton.arcs, static_cast<std::uint32_t>(nodeVertices.size()), extremesOf(keys, nodeVertices).lowest);
  });
  const SkeletonNodes skeletonNodes{skeleton.arcs, rooted, nodeVertices, [&](Vertex v) {
                                      const std::uint32_t segment =
                                          candidates.contains(v) ? candidateSegment[candidates.idOf(v)] : 0;
                                      if (segment < arcCount)
                                        throw std::logic_error("topology: a paired vertex is not a contour-tree node");
                                      return segment - arcCount;
                                    }};
  // The decomposition needs the skeleton and the pairs, not the voxels: it runs while they are
  // placed, on the core that the descent's build (one thread) leaves free. Unless candidates are
  // a quarter of the voxels or more (the tooth's noise: a third): then the two peaks would add up
  // past 40 bytes per voxel, and the decomposition waits. "branches" is the time it takes after
  // the voxels are placed.
  const bool overlap = std::uint64_t{candidates.size()} * 4 < grid.size();
  const double smallestSpacing = std::min({volume.spacing[0], volume.spacing[1], volume.spacing[2]});
  const double minDepth = options.minBlobDepth * smallestSpacing;
  // The plateau blobs' separation (issue 20) needs the branches and the skeleton, not the voxels
  // either, so it runs there too: on the chest it was a tenth of the whole, on one core while
  // the other waited.
  double blobSeconds = 0.0;  // reported as "blobs", though it overlaps "voxel_arcs"
  auto decomposeBranches = [&] {
    Decomposition d = decompose(skeletonNodes, keys, maximumPairs, minimumPairs);
    const auto start = std::chrono::steady_clock::now();
    separatePlateauBlobs(d, skeleton.arcs, nodeVertices, t.plateaus, view, minDepth);
    blobSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return d;
  };
  std::future<Decomposition> decomposition;
  if (overlap) decomposition = alongside(decomposeBranches);
  stages.run("voxel_arcs", 0.65, [&] {
    skeleton.segment =
        voxelSegments(grid, keys, scan.step, minimumOf, {candidates, extrema, skeleton, candidateSegment}, rooted);
    return 0;
  });
  PathEnds().swap(minimumOf);
  std::vector<std::uint8_t>().swap(scan.step);
  t.decomposition = stages.run("branches", 0.9, [&] { return overlap ? decomposition.get() : decomposeBranches(); });
  t.timings.emplace_back("blobs", blobSeconds);
  skeleton.nodes = std::move(nodeVertices);
  t.decomposition.noiseFloor = options.noiseSigmas * noiseLevel(view);
  stages.run("regions", 0.95, [&] {
    computeRegions(t.decomposition, skeleton.arcs, skeleton.segment, view, minDepth);
    return 0;
  });
  stages.run("blob_growth", 0.97, [&] {
    growPlateauBlobs(t.decomposition, grid, skeleton.segment, t.plateaus, view, volume.spacing, minDepth);
    return 0;
  });
  t.voxelSegment = std::move(skeleton.segment);
  t.nodes = std::move(skeleton.nodes);
  t.skeletonArcs = std::move(skeleton.arcs);
  return t;
}

}  // namespace lwv::kernel::topology
