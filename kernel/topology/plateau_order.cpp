#include "topology/plateau_order.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <type_traits>

#include "topology/parallel.hpp"
#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

const char* toString(Ties ties) { return ties == Ties::Index ? "index" : "geometry"; }

std::uint32_t PlateauOrder::key(Vertex v) const { return keys16.empty() ? keys[v] : keys16[v]; }

double PlateauOrder::depthOf(std::uint32_t key) const {
  if (!refined()) return 0.0;
  const std::uint32_t half = 1u << (placeBits - 1);
  const std::uint32_t place = key & ((1u << placeBits) - 1);
  return place >= half ? (place - half) * depthPerStep : 0.0;
}

namespace {

// What a voxel is to the depth passes. Boundary: of a plateau and with a lower neighbour across a
// face (the triangulation's diagonal neighbours would put the boundary closer along one diagonal
// than along the others) — depth 0. Interior: of a plateau with no lower face neighbour, and not
// of the lowest value (whose plateaus, a clipped background often most of the grid, have nothing
// below them). Outside: every other voxel.
enum Role : std::uint8_t { kOutside = 0, kBoundary = 1, kInterior = 2 };

// Every voxel's role, and per row (y + z·ny) the span [begin, end) of x that holds its interior
// voxels: the depth passes skip the rest (most rows of a scan cross no plateau's interior).
struct PlateauRoles {
  struct Span {
    std::uint32_t begin = 0, end = 0;
  };
  UninitializedVector<std::uint8_t> role;  // written whole by plateauRoles
  std::vector<Span> interior;
};

// The dense rank of every value (0 for the lowest) and how many bits the ranks need.
template <typename T>
struct ValueRanks {
  std::vector<T> distinct;  // floats only: their distinct values, ascending
  std::uint32_t lowestKey = 0;
  unsigned bits = 0;

  ValueRanks(const T* data, std::uint64_t n, const lwv::VolumeView& volume) {
    if constexpr (std::is_same_v<T, float>) {
      distinct.assign(data, data + n);
      for (float& f : distinct)
        if (f == 0.0f) f = 0.0f;  // −0.0 and +0.0 are one value
      std::sort(distinct.begin(), distinct.end());
      distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
      bits = static_cast<unsigned>(std::bit_width(distinct.size() - 1));
    } else {
      lowestKey = keyOfValue(static_cast<T>(volume.minValue));  // the view knows its range: no pass
      bits = static_cast<unsigned>(std::bit_width(keyOfValue(static_cast<T>(volume.maxValue)) - lowestKey));
    }
  }
  std::uint32_t operator()(T v) const {
    if constexpr (std::is_same_v<T, float>) {
      if (v == 0.0f) v = 0.0f;
      return static_cast<std::uint32_t>(std::lower_bound(distinct.begin(), distinct.end(), v) - distinct.begin());
    } else {
      return keyOfValue(v) - lowestKey;
    }
  }
};

// A voxel's role from what its neighbours hold: one of its value, one lower across a face.
inline std::uint8_t roleOf(bool equal, bool faceLower, bool lowest) {
  return equal ? (faceLower ? kBoundary : lowest ? kOutside : kInterior) : kOutside;
}

// acc[x] |= kEqual where other[x] equals self[x], and, across a face, |= kFaceLower where it is
// below it: loops without aliasing, one neighbour at a time along a row, in SIMD.
constexpr std::uint8_t kEqual = 1, kFaceLower = 2;
template <typename T>
void compareAcrossFace(std::uint8_t* __restrict acc, const T* __restrict self, const T* __restrict other, std::size_t n) {
  for (std::size_t x = 0; x < n; ++x)
    acc[x] |= static_cast<std::uint8_t>((other[x] < self[x] ? kFaceLower : 0) | (other[x] == self[x] ? kEqual : 0));
}
template <typename T>
void compareAcrossDiagonal(std::uint8_t* __restrict acc, const T* __restrict self, const T* __restrict other, std::size_t n) {
  for (std::size_t x = 0; x < n; ++x) acc[x] |= static_cast<std::uint8_t>(other[x] == self[x] ? kEqual : 0);
}

// role[x] from what acc[x] says its neighbours hold; returns how many have one of their value.
template <typename T>
std::uint32_t rolesOfRow(std::uint8_t* __restrict role, const std::uint8_t* __restrict acc, const T* __restrict self,
                         T lowest, std::size_t n) {
  std::uint32_t equals = 0;
  for (std::size_t x = 0; x < n; ++x) {
    const bool equal = acc[x] & kEqual;
    role[x] = roleOf(equal, acc[x] & kFaceLower, self[x] == lowest);
    equals += equal;
  }
  return equals;
}

// Every voxel's Role (both cores); counts the plateau voxels (those with a neighbour of their
// value). Interior rows compare one neighbour at a time along the row (compareAcrossFace,
// compareAcrossDiagonal), then rolesOfRow; the grid's border voxels go through the grid's
// neighbour walk.
template <typename T>
PlateauRoles plateauRoles(const Grid& grid, const T* data, T lowest, std::uint64_t& plateauVoxels) {
  const lwv::Dims& dims = grid.dims();
  PlateauRoles roles;
  roles.role.resize(grid.size());
  roles.interior.resize(std::size_t{dims[1]} * dims[2]);
  const auto& deltas = Grid::neighborDeltas();
  std::array<bool, 14> isFace;
  std::array<std::int64_t, 6> face;
  std::array<std::int64_t, 8> diagonal;
  for (int k = 0, f = 0, d = 0; k < 14; ++k) {
    isFace[k] = std::abs(deltas[k][0]) + std::abs(deltas[k][1]) + std::abs(deltas[k][2]) == 1;
    (isFace[k] ? face[f++] : diagonal[d++]) = grid.offset(k);
  }
  std::atomic<std::uint64_t> plateaus{0};
  forEachSlab(dims[2], topologyThreads(), [&](unsigned, std::uint64_t zBegin, std::uint64_t zEnd) {
    std::uint64_t count = 0;
    std::vector<std::uint8_t> rowKinds(dims[0]);
    for (auto z = static_cast<std::uint32_t>(zBegin); z < zEnd; ++z)
      for (std::uint32_t y = 0; y < dims[1]; ++y) {
        const Vertex row = (z * dims[1] + y) * dims[0];
        // Into a buffer of the slab's own: stores through `role` might alias the voxels.
        std::uint8_t* __restrict acc = rowKinds.data();
        std::fill(acc, acc + dims[0], std::uint8_t{0});
        const bool interiorRow = dims[0] > 2 && y > 0 && z > 0 && y + 1 < dims[1] && z + 1 < dims[2];
        const T* self = data + row;
        if (interiorRow) {
          for (const std::int64_t o : face) compareAcrossFace(acc + 1, self + 1, self + 1 + o, dims[0] - 2);
          for (const std::int64_t o : diagonal) compareAcrossDiagonal(acc + 1, self + 1, self + 1 + o, dims[0] - 2);
        }
        for (std::uint32_t x = 0; x < dims[0]; ++x) {
          if (interiorRow && x == 1) x = dims[0] - 1;  // the row's interior is done
          const Vertex v = row + x;
          grid.forEachNeighborIndexed(v, [&](int k, Vertex u) {
            acc[x] |= static_cast<std::uint8_t>((isFace[k] && data[u] < data[v] ? kFaceLower : 0) | (data[u] == data[v] ? kEqual : 0));
          });
        }
        std::uint8_t* role = roles.role.data() + row;
        count += rolesOfRow(role, acc, self, lowest, dims[0]);
        PlateauRoles::Span& span = roles.interior[std::size_t{z} * dims[1] + y];
        const std::uint8_t interior = kInterior;
        std::uint8_t* const end = role + dims[0];
        std::uint8_t* const first = std::find(role, end, interior);
        if (first != end) {
          const auto last = std::find(std::make_reverse_iterator(end), std::make_reverse_iterator(first), interior);
          span.begin = static_cast<std::uint32_t>(first - role);
          span.end = static_cast<std::uint32_t>(last.base() - role);
        }
      }
    plateaus += count;
  });
  plateauVoxels = plateaus;
  return roles;
}

// Depth inside plateaus as a chamfer distance (Borgefors 1984): each voxel of a plateau takes the
// smallest of its same-valued neighbours' depths plus the world length of the step to them, in
// two raster passes over the 26-neighbourhood's halves. Where the shortest way to the boundary
// turns back on itself at most once (blobs, tubes, necks: what the depth is for) it approximates
// the distance along the plateau within the 3×3×3 chamfer's error (at most 8 % of it, off the axes
// and diagonals); a winding corridor's far legs may stay unreached, as they did with the vector
// propagation before (then they keep the index order). With small integers: a pass is a handful of row loops in SIMD over bytes (values of
// at most 8 bits, depths in eighths) or 16-bit words (sixteenths), instead of a vector per voxel.
template <typename D>
struct ChamferDepths {
  static constexpr unsigned kUnreached = std::numeric_limits<D>::max();  // no boundary reaches it
  static constexpr unsigned kDeepest = kUnreached - 1;                    // depths saturate here
  double unit = 1.0;                                                     // world length of depth 1
  std::unique_ptr<D[]> depth;
};

// A step to one of the 13 neighbours that a forward pass has already visited: (dx, dy, dz) with
// dz < 0, or dz = 0 and dy < 0, or dz = dy = 0 and dx < 0; the backward pass mirrors them.
struct ChamferStep {
  int dx, dy, dz;
  unsigned weight;  // its world length in depth units (≥ 1)
};

// Weights of at most `deepest` (a longer step saturates the depth at once).
std::vector<ChamferStep> chamferSteps(const std::array<double, 3>& spacing, double unit, long deepest) {
  std::vector<ChamferStep> steps;
  for (int dz = -1; dz <= 0; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dz < 0 || dy < 0 || (dy == 0 && dx < 0)) {
          const double length = std::hypot(dx * spacing[0], dy * spacing[1], dz * spacing[2]);
          steps.push_back({dx, dy, dz, static_cast<unsigned>(std::clamp(std::lround(length / unit), 1l, deepest))});
        }
  return steps;
}

// depth[x] = min(depth[x], from[x] + weight) for the interior voxels x < n whose value equals
// the neighbour's: one step of a pass along a whole row, with no dependency between voxels.
template <typename T, typename D>
void relaxAlongRow(D* __restrict depth, const D* __restrict from, const T* __restrict value, const T* __restrict neighbour,
                   const std::uint8_t* __restrict role, std::size_t n, unsigned weight) {
  using Depths = ChamferDepths<D>;
  // In D's own width (16 lanes of bytes) and without branches, as masks: the compiler's SIMD
  // needs that. An unreached source (all ones) stays unreached.
  const D w = static_cast<D>(weight), deepest = static_cast<D>(Depths::kDeepest), unreached = static_cast<D>(Depths::kUnreached);
  for (std::size_t x = 0; x < n; ++x) {
    const D source = from[x], current = depth[x];
    D sum = static_cast<D>(source + w);
    sum = sum < source ? unreached : sum;  // saturating
    const D reached = static_cast<D>(std::min(sum, deepest) | static_cast<D>(-static_cast<int>(source == unreached)));
    const D joins = static_cast<D>(-static_cast<int>((role[x] == kInterior) & (neighbour[x] == value[x])));
    depth[x] = static_cast<D>((std::min(reached, current) & joins) | (current & static_cast<D>(~joins)));
  }
}

// One pass over row (y, z): the neighbours in the rows it has already finished, a row at a time,
// then the one before each voxel in its own row (a chain along the row, in pass order).
template <typename T, typename D>
void relaxRow(const Grid& grid, const T* data, const PlateauRoles& roles, const std::vector<ChamferStep>& steps,
              ChamferDepths<D>& depths, std::uint32_t y, std::uint32_t z, int sign) {
  using Depths = ChamferDepths<D>;
  const lwv::Dims& dims = grid.dims();
  const PlateauRoles::Span span = roles.interior[std::size_t{z} * dims[1] + y];
  if (span.begin == span.end) return;
  const std::int64_t row = (std::int64_t{z} * dims[1] + y) * dims[0];
  D* depth = depths.depth.get();
  const std::uint8_t* role = roles.role.data();
  for (const ChamferStep& step : steps) {
    const std::int64_t ny = std::int64_t{y} + sign * step.dy, nz = std::int64_t{z} + sign * step.dz;
    if ((step.dy == 0 && step.dz == 0) || ny < 0 || nz < 0 || ny >= dims[1] || nz >= dims[2]) continue;
    const int dx = sign * step.dx;
    // x in the span whose neighbour x + dx is in the grid.
    const std::size_t first = std::max<std::int64_t>(span.begin, dx < 0 ? 1 : 0);
    const std::size_t last = std::min<std::int64_t>(span.end, dx > 0 ? dims[0] - 1 : dims[0]);
    if (first >= last) continue;
    const std::int64_t neighbourRow = (nz * dims[1] + ny) * dims[0] + dx;
    // (Offsets summed first: neighbourRow alone may be −1, before the grid's first voxel.)
    const std::int64_t at = row + static_cast<std::int64_t>(first), from = neighbourRow + static_cast<std::int64_t>(first);
    relaxAlongRow(depth + at, depth + from, data + at, data + from, role + at, last - first, step.weight);
  }
  const unsigned weight = steps.back().weight;  // (−1, 0, 0): along the row
  for (std::uint32_t i = 0; i < span.end - span.begin; ++i) {
    const std::int64_t v = row + (sign > 0 ? span.begin + i : span.end - 1 - i), u = v - sign;
    if (u < row || u >= row + dims[0]) continue;
    const unsigned source = depth[u];
    if (role[v] != kInterior || data[u] != data[v] || source == Depths::kUnreached) continue;
    depth[v] = static_cast<D>(std::min<unsigned>(depth[v], std::min(source + weight, Depths::kDeepest)));
  }
}

// Depth 0 on the plateaus' boundaries, unreached elsewhere: where the passes start (on both cores,
// which also share the first touch of the array's pages).
template <typename D>
void startDepths(const PlateauRoles& roles, ChamferDepths<D>& depths) {
  const std::size_t n = roles.role.size();
  depths.depth.reset(new D[n]);  // uninitialised: every voxel is written here
  forEachSlab(n, topologyThreads(), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    const std::uint8_t* __restrict role = roles.role.data();
    D* __restrict depth = depths.depth.get();
    for (std::size_t v = begin; v < end; ++v)
      depth[v] = static_cast<D>(role[v] == kBoundary ? 0u : ChamferDepths<D>::kUnreached);
  });
}

// The two passes, each as a wavefront over the cores: slices are handed out in pass order, and a
// slice's row may go once the slice before it has finished the rows up to the next one (its 9
// neighbours there). The voxels see exactly what a single raster pass gives them: the same depths
// on any number of threads, and with one (a thread the system refused) it is that pass. (The
// rows' work allocates nothing and cannot throw: a slice left unfinished would stall the next.)
template <typename T, typename D>
void propagateDepths(const Grid& grid, const T* data, const PlateauRoles& roles,
                     const std::array<double, 3>& spacing, ChamferDepths<D>& depths) {
  const lwv::Dims& dims = grid.dims();
  const std::vector<ChamferStep> steps = chamferSteps(spacing, depths.unit, ChamferDepths<D>::kDeepest);
  const auto pass = [&](int sign) {
    std::vector<std::atomic<std::uint32_t>> rowsDone(dims[2]);
    std::atomic<std::uint32_t> nextSlice{0};
    FirstError error;
    onThreads(std::min<unsigned>(topologyThreads(), dims[2]), error, [&](unsigned) {
      for (std::uint32_t s; (s = nextSlice.fetch_add(1, std::memory_order_relaxed)) < dims[2];) {
        const std::uint32_t z = sign > 0 ? s : dims[2] - 1 - s;
        for (std::uint32_t r = 0; r < dims[1]; ++r) {
          if (s > 0) {
            const std::uint32_t needed = std::min(r + 2, dims[1]);
            for (std::uint32_t done; (done = rowsDone[s - 1].load(std::memory_order_acquire)) < needed;) rowsDone[s - 1].wait(done);
          }
          relaxRow(grid, data, roles, steps, depths, sign > 0 ? r : dims[1] - 1 - r, z, sign);
          rowsDone[s].store(r + 1, std::memory_order_release);
          rowsDone[s].notify_all();
        }
      }
    });
    error.rethrow();
  };
  pass(+1);
  pass(-1);
}

// The keys of a volume whose values take at most 24 bits: rank << placeBits | place, the place
// from the voxel's chamfer depth (D: bytes in eighths of the smallest spacing for 16-bit keys,
// else words in sixteenths).
template <typename T, typename D, typename Key>
void fillKeys(const Grid& grid, const T* data, const ValueRanks<T>& ranks, const std::array<double, 3>& spacing,
              const PlateauRoles& roles, double unit, PlateauOrder& result, UninitializedVector<Key>& keys) {
  using Depths = ChamferDepths<D>;
  ChamferDepths<D> depths;
  depths.unit = unit;
  startDepths(roles, depths);
  propagateDepths(grid, data, roles, spacing, depths);
  const std::uint32_t half = 1u << (result.placeBits - 1);
  const double stepsPerUnit = unit / result.depthPerStep;
  keys.resize(grid.size());
  forEachSlab(grid.size(), topologyThreads(), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    const D* __restrict depth = depths.depth.get();
    Key* __restrict key = keys.data();
    // Unreached voxels (minimum plateaus, voxels of no plateau) keep the index order: half − 1.
    if (stepsPerUnit == 1.0)  // a depth unit is a step of the place: integers only (SIMD for bytes)
      for (std::size_t v = begin; v < end; ++v) {
        const unsigned d = depth[v];
        const std::uint32_t place = d == Depths::kUnreached ? half - 1 : half + std::min(half - 1, d);
        key[v] = static_cast<Key>((ranks(data[v]) << result.placeBits) | place);
      }
    else
      for (std::size_t v = begin; v < end; ++v) {
        const unsigned d = depth[v];
        const std::uint32_t place =
            d == Depths::kUnreached ? half - 1
                                    : half + static_cast<std::uint32_t>(std::min<double>(half - 1, std::lround(d * stepsPerUnit)));
        key[v] = static_cast<Key>((ranks(data[v]) << result.placeBits) | place);
      }
  });
}

template <typename T>
PlateauOrder order(const Grid& grid, const lwv::VolumeView& volume, const std::array<double, 3>& spacing) {
  const T* data = static_cast<const T*>(volume.data);
  PlateauOrder result;
  const std::uint64_t n = grid.size();
  if (n == 0) return result;
  const PlateauRoles roles = plateauRoles(grid, data, static_cast<T>(volume.minValue), result.plateauVoxels);
  if (result.plateauVoxels == 0) return result;
  // Floats rank their values by a sort of them all: worth it only where ties are common
  // (clipped or quantised data), not for the odd equal pair of a simulation's field.
  if (std::is_same_v<T, float> && result.plateauVoxels * 100 < n) return result;
  const ValueRanks<T> ranks(data, n, volume);
  if (ranks.bits > 24) return result;
  // Values of at most 8 bits take 16-bit keys (8 bits of place, in eighths of a voxel, saturating
  // 16 voxels deep): the passes that read every voxel's key then read half as much. Quarters
  // moved regions enough to be seen (a style transfer between two of the neghip's lobes).
  const bool narrow = ranks.bits <= 8;
  result.placeBits = narrow ? 8u : std::min(24u, 32u - ranks.bits);
  const std::uint32_t half = 1u << (result.placeBits - 1);
  const lwv::Dims& dims = grid.dims();
  const double smallest = std::min({spacing[0], spacing[1], spacing[2]});
  const double diagonal = std::hypot(dims[0] * spacing[0], dims[1] * spacing[1], dims[2] * spacing[2]);
  result.depthPerStep = narrow ? smallest / 8.0 : std::max(smallest / 16.0, diagonal / (half - 1));
  if (narrow) fillKeys<T, std::uint8_t>(grid, data, ranks, spacing, roles, smallest / 8.0, result, result.keys16);
  else fillKeys<T, std::uint16_t>(grid, data, ranks, spacing, roles, smallest / 16.0, result, result.keys);
  return result;
}

}  // namespace

PlateauOrder orderPlateaus(const Grid& grid, const lwv::VolumeView& volume, const std::array<double, 3>& spacing) {
  switch (volume.type) {
    case lwv::ScalarType::UInt8: return order<std::uint8_t>(grid, volume, spacing);
    case lwv::ScalarType::UInt16: return order<std::uint16_t>(grid, volume, spacing);
    case lwv::ScalarType::Int16: return order<std::int16_t>(grid, volume, spacing);
    case lwv::ScalarType::Float32: break;
  }
  return order<float>(grid, volume, spacing);
}

}  // namespace lwv::kernel::topology
