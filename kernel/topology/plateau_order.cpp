#include "topology/plateau_order.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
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

// What a voxel's neighbours hold. kFaceLower: a lower one across a face — the plateau's boundary
// that depth is measured from (the triangulation's diagonal neighbours would put it closer along
// one diagonal than along the others).
constexpr std::uint8_t kLower = 1, kEqual = 2, kUpper = 4, kFaceLower = 8;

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

// acc[x] |= the kind of other[x] beside self[x], for x < n: a loop without aliasing, in SIMD.
template <typename T>
void accumulateKinds(std::uint8_t* __restrict acc, const T* __restrict self, const T* __restrict other, std::size_t n,
                     std::uint8_t lower) {
  for (std::size_t x = 0; x < n; ++x) {
    const T a = self[x], b = other[x];
    acc[x] |= static_cast<std::uint8_t>((b < a ? lower : 0) | (b == a ? kEqual : 0) | (b > a ? kUpper : 0));
  }
}

// Which kinds of value each voxel's neighbours hold (both cores); counts the plateau voxels.
// Interior rows compare one neighbour at a time along the whole row (loops the compiler turns
// into SIMD); the grid's border voxels go through the grid's neighbour walk.
template <typename T>
std::vector<std::uint8_t> neighbourKinds(const Grid& grid, const T* data, std::uint64_t& plateauVoxels) {
  const lwv::Dims& dims = grid.dims();
  std::vector<std::uint8_t> kinds(grid.size(), 0);
  const auto& deltas = Grid::neighborDeltas();
  std::array<std::uint8_t, 14> lowerBits;  // across a face, a lower neighbour is also kFaceLower
  for (int k = 0; k < 14; ++k)
    lowerBits[k] = std::abs(deltas[k][0]) + std::abs(deltas[k][1]) + std::abs(deltas[k][2]) == 1 ? kLower | kFaceLower : kLower;
  const auto kindOf = [&](int k, T other, T self) -> std::uint8_t {
    return other < self ? lowerBits[k] : other == self ? kEqual : kUpper;
  };
  std::atomic<std::uint64_t> plateaus{0};
  forEachSlab(dims[2], topologyThreads(), [&](unsigned, std::uint64_t zBegin, std::uint64_t zEnd) {
    std::uint64_t count = 0;
    std::vector<std::uint8_t> rowKinds(dims[0]);
    for (auto z = static_cast<std::uint32_t>(zBegin); z < zEnd; ++z)
      for (std::uint32_t y = 0; y < dims[1]; ++y) {
        const Vertex row = (z * dims[1] + y) * dims[0];
        std::uint8_t* out = kinds.data() + row;
        const bool interiorRow = dims[0] > 2 && y > 0 && z > 0 && y + 1 < dims[1] && z + 1 < dims[2];
        if (interiorRow) {
          // Into a buffer of the slab's own: stores through `out` might alias the voxels.
          std::uint8_t* __restrict acc = rowKinds.data();
          std::fill(acc, acc + dims[0], std::uint8_t{0});
          const T* __restrict self = data + row;
          for (int k = 0; k < 14; ++k) accumulateKinds(acc + 1, self + 1, self + 1 + grid.offset(k), dims[0] - 2, lowerBits[k]);
          std::copy(acc, acc + dims[0], out);
        }
        for (std::uint32_t x = 0; x < dims[0]; ++x) {
          if (interiorRow && x == 1) x = dims[0] - 1;  // the row's interior is done
          const Vertex v = row + x;
          grid.forEachNeighborIndexed(v, [&](int k, Vertex u) { out[x] |= kindOf(k, data[u], data[v]); });
        }
        for (std::uint32_t x = 0; x < dims[0]; ++x) count += (out[x] & kEqual) != 0;
      }
    plateaus += count;
  });
  plateauVoxels = plateaus;
  return kinds;
}

// The vector from a voxel to the boundary voxel nearest to it, in voxel steps.
struct Offset {
  std::int16_t x = 0, y = 0, z = 0;
};
constexpr std::int16_t kUnreached = std::numeric_limits<std::int16_t>::min();

// The depth of every voxel of a plateau with lower values beside it (a maximum's or a ramp's):
// the distance along the plateau to the nearest voxel of it with a lower neighbour across a face
// (its boundary). Two raster passes of vector propagation (Danielsson 1980, in 3-D with the
// 26-neighbourhood's halves): each voxel keeps the vector from its nearest boundary voxel found
// so far, taken from the neighbours of the same value that its pass has already visited —
// approximate by a fraction of a voxel, in two sweeps of the memory instead of a queue.
// Plateaus with nothing lower beside them (minima: the background) are not reached: they keep
// the index order, which orders them well enough and spares a flood of the largest plateau.
// Fills `offset` (x = kUnreached where not reached).
template <typename T>
void propagateDepths(const Grid& grid, const T* data, T lowest, const std::vector<std::uint8_t>& kinds,
                     const std::array<double, 3>& spacing, std::vector<Offset>& offset) {
  const lwv::Dims& dims = grid.dims();
  const auto length2 = [&](int x, int y, int z) {
    const double a = x * spacing[0], b = y * spacing[1], c = z * spacing[2];
    return a * a + b * b + c * c;
  };
  // The 13 neighbours before a voxel in index order (the forward pass's); the backward pass
  // uses their mirror images.
  std::vector<std::array<int, 3>> before;
  for (int dz = -1; dz <= 0; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dz < 0 || (dy < 0) || (dy == 0 && dx < 0)) before.push_back({dx, dy, dz});
  for (Vertex v = 0; v < grid.size(); ++v)
    if ((kinds[v] & kEqual) && (kinds[v] & kFaceLower)) offset[v] = {0, 0, 0};
  std::array<std::int64_t, 13> linear;
  for (std::size_t i = 0; i < before.size(); ++i)
    linear[i] = before[i][0] + std::int64_t{dims[0]} * (before[i][1] + std::int64_t{dims[1]} * before[i][2]);
  const auto visit = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z, int sign) {
    const Vertex v = (z * dims[1] + y) * dims[0] + x;
    const std::uint8_t kind = kinds[v];
    // The lowest value's plateaus (a clipped background, often most of the grid) have nothing
    // below them: never reached, skipped without a look at their neighbours.
    if (!(kind & kEqual) || (kind & kFaceLower) || data[v] == lowest) return;
    const bool interior = x > 0 && y > 0 && z > 0 && x + 1 < dims[0] && y + 1 < dims[1] && z + 1 < dims[2];
    Offset best = offset[v];
    double bestLength = best.x == kUnreached ? std::numeric_limits<double>::infinity() : length2(best.x, best.y, best.z);
    const T value = data[v];
    for (std::size_t i = 0; i < before.size(); ++i) {
      const auto& d = before[i];
      Vertex u;
      if (interior) {
        u = static_cast<Vertex>(std::int64_t{v} + sign * linear[i]);
      } else {
        const std::int64_t nx = std::int64_t{x} + sign * d[0], ny = std::int64_t{y} + sign * d[1], nz = std::int64_t{z} + sign * d[2];
        if (nx < 0 || ny < 0 || nz < 0 || nx >= dims[0] || ny >= dims[1] || nz >= dims[2]) continue;
        u = static_cast<Vertex>((nz * dims[1] + ny) * dims[0] + nx);
      }
      if (data[u] != value) continue;  // before the offset: most neighbours in noise differ, and bytes are cheap
      const Offset o = offset[u];
      if (o.x == kUnreached) continue;
      const int cx = o.x - sign * d[0], cy = o.y - sign * d[1], cz = o.z - sign * d[2];
      const double l = length2(cx, cy, cz);
      if (l < bestLength) {
        bestLength = l;
        best = {static_cast<std::int16_t>(cx), static_cast<std::int16_t>(cy), static_cast<std::int16_t>(cz)};
      }
    }
    offset[v] = best;
  };
  // Each pass as a wavefront over the cores: slices are handed out in pass order, and a slice's
  // row may go once the slice before it has finished the rows up to the next one (its 9
  // neighbours there). The voxels see exactly what a single raster pass gives them: the same
  // depths on any number of threads, and with one (a thread the system refused) it is that pass.
  // (visit() allocates nothing and cannot throw: a slice left unfinished would stall the next.)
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
          const std::uint32_t y = sign > 0 ? r : dims[1] - 1 - r;
          if (sign > 0)
            for (std::uint32_t x = 0; x < dims[0]; ++x) visit(x, y, z, +1);
          else
            for (std::uint32_t x = dims[0]; x-- > 0;) visit(x, y, z, -1);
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

template <typename T>
PlateauOrder order(const Grid& grid, const lwv::VolumeView& volume, const std::array<double, 3>& spacing) {
  const T* data = static_cast<const T*>(volume.data);
  PlateauOrder result;
  const std::uint64_t n = grid.size();
  if (n == 0) return result;
  std::vector<std::uint8_t> kinds = neighbourKinds(grid, data, result.plateauVoxels);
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

  std::vector<Offset> offset(n, Offset{kUnreached, 0, 0});
  propagateDepths(grid, data, static_cast<T>(volume.minValue), kinds, spacing, offset);
  std::vector<std::uint8_t>().swap(kinds);

  const auto fill = [&](auto& keys) {
    keys.resize(n);
    forEachSlab(n, topologyThreads(), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
      for (auto v = static_cast<Vertex>(begin); v < end; ++v) {
        std::uint32_t place = half - 1;  // minimum plateaus and voxels of no plateau: by index
        if (offset[v].x != kUnreached) {
          const double x = offset[v].x * spacing[0], y = offset[v].y * spacing[1], z = offset[v].z * spacing[2];
          place = half + static_cast<std::uint32_t>(
                             std::min<double>(half - 1, std::lround(std::sqrt(x * x + y * y + z * z) / result.depthPerStep)));
        }
        keys[v] = static_cast<std::remove_reference_t<decltype(keys[v])>>((ranks(data[v]) << result.placeBits) | place);
      }
    });
  };
  if (narrow) fill(result.keys16);
  else fill(result.keys);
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
