// Topology preprocessing, end to end: the plateaus' order (plateau_order.hpp) → one scan of every vertex's neighbourhood (its steps up and
// down; the candidates for nodes) → monotone paths to the extrema → join and split trees
// over the candidates (in parallel) → their contour tree → skeleton, with every voxel placed on
// its arc → branch decomposition → regions. What it returns is everything a bundle keeps so
// that the number of branches can later change by relabelling alone.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "topology/branch_decomposition.hpp"
#include "topology/plateau_order.hpp"
#include "core/volume/volume.hpp"

namespace lwv::kernel::topology {

/// Called at the start of each stage with its name and the fraction of the work done before it.
using Progress = std::function<void(const std::string& stage, double fraction)>;

/// Seconds per stage, in order.
using StageTimings = std::vector<std::pair<std::string, double>>;

struct Topology {
  std::vector<std::uint32_t> voxelSegment;  ///< per voxel: its skeleton segment
  Decomposition decomposition;              ///< the full branch decomposition
  std::vector<Vertex> nodes;                ///< the contour tree's critical vertices, ascending
  std::vector<SkeletonArc> skeletonArcs;    ///< the arcs between them (segment ids 0 … size − 1)
  PlateauOrder plateaus;                    ///< the order's refined keys, where ties were broken by geometry
  StageTimings timings;
};

struct TopologyOptions {
  Ties ties = Ties::Geometry;
  /// How much deeper than its neck a blob of a plateau must reach to be a branch of its own
  /// (plateau_blobs.hpp), in voxels of the smallest spacing.
  double minBlobDepth = 2.0;
  /// The noise floor for the regions' prominent voxels and the branches' significance, in noise
  /// levels (simplification.hpp's noiseLevel()).
  double noiseSigmas = 3.0;
};

/// Throws InputError for grids of 2^32 − 1 voxels or more.
Topology computeTopology(const Volume& volume, const Progress& progress = {}, const TopologyOptions& options = {});

}  // namespace lwv::kernel::topology
