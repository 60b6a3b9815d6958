#include "editing/splits/branch_cut.hpp"

#include <array>
#include <type_traits>
#include <stdexcept>

namespace lwv::kernel {

namespace {

// One byte per voxel of a grid padded by one voxel on every face, so that a neighbour step never
// leaves the grid and the growth reads nothing but this array.
// The knife's voxels have sides of their own: they belong to them, but the growth never passes
// through them, and meeting one is not meeting the other side.
enum State : std::uint8_t { kBlocked = 0, kFree, kPositive, kNegative, kKnifePositive, kKnifeNegative };

State stateOfSide(int side) { return side > 0 ? kPositive : kNegative; }
State knifeStateOfSide(int side) { return side > 0 ? kKnifePositive : kKnifeNegative; }

struct PaddedGrid {
  explicit PaddedGrid(const lwv::Dims& d) : dims(d), nx(d[0] + 2ull), nxy(nx * (d[1] + 2ull)), state(nxy * (d[2] + 2ull), kBlocked) {}

  std::uint64_t padded(std::uint64_t x, std::uint64_t y, std::uint64_t z) const { return (x + 1) + nx * (y + 1) + nxy * (z + 1); }
  std::array<std::uint64_t, 3> coordinates(std::uint64_t voxel) const {
    return {voxel % dims[0], (voxel / dims[0]) % dims[1], voxel / (std::uint64_t{dims[0]} * dims[1])};
  }
  std::uint64_t paddedOf(std::uint64_t voxel) const {
    const auto c = coordinates(voxel);
    return padded(c[0], c[1], c[2]);
  }

  lwv::Dims dims;
  std::uint64_t nx, nxy;
  std::vector<std::uint8_t> state;
};

struct Tally {
  std::uint64_t count = 0;
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    ++count;
    min = std::min(min, v), max = std::max(max, v);
  }
};

/// Calls f with a null pointer of the volume's scalar type (for typed loops over its voxels).
template <typename F>
decltype(auto) withScalarType(lwv::ScalarType type, F&& f) {
  switch (type) {
    case lwv::ScalarType::UInt8: return f(static_cast<const std::uint8_t*>(nullptr));
    case lwv::ScalarType::UInt16: return f(static_cast<const std::uint16_t*>(nullptr));
    case lwv::ScalarType::Int16: return f(static_cast<const std::int16_t*>(nullptr));
    case lwv::ScalarType::Float32: break;
  }
  return f(static_cast<const float*>(nullptr));
}

/// Whether each raw value of an integer type is in the region's bins (one lookup per voxel
/// instead of a normalization).
template <typename T>
std::vector<std::uint8_t> binsByRawValue(const CutRegion& region) {
  constexpr std::size_t n = std::size_t{1} << (8 * sizeof(T));
  std::vector<std::uint8_t> lut(n, 1);
  if (region.bins.empty()) return lut;
  for (std::size_t raw = 0; raw < n; ++raw) {
    const double t = region.volume.normalize(static_cast<double>(static_cast<T>(raw)));
    const auto bin = t > 0.0 ? static_cast<std::size_t>(t * static_cast<double>(region.bins.size())) : 0;
    lut[static_cast<std::size_t>(static_cast<std::make_unsigned_t<T>>(static_cast<T>(raw)))] = region.bins[std::min(bin, region.bins.size() - 1)];
  }
  return lut;
}

/// Marks the region's voxels free; tallies the branch's voxels outside it (they always stay).
template <typename T>
Tally markRegionOf(PaddedGrid& grid, const CutRegion& region) {
  const T* values = static_cast<const T*>(region.volume.data);
  const lwv::Dims& d = region.labels.dims;
  const lwv::BranchId* labels = region.labels.data;
  Tally outside;
  T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
  std::uint64_t i = 0;
  [[maybe_unused]] std::vector<std::uint8_t> lut;
  if constexpr (std::is_integral_v<T>) lut = binsByRawValue<T>(region);
  for (std::uint64_t z = 0; z < d[2]; ++z)
    for (std::uint64_t y = 0; y < d[1]; ++y) {
      std::uint8_t* row = grid.state.data() + grid.padded(0, y, z);
      for (std::uint64_t x = 0; x < d[0]; ++x, ++i) {
        if (labels[i] != region.branch) continue;
        bool inside;
        if constexpr (std::is_integral_v<T>) inside = lut[static_cast<std::make_unsigned_t<T>>(values[i])] != 0;
        else inside = region.contains(i);
        if (inside) {
          row[x] = kFree;
        } else {
          ++outside.count;
          lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
        }
      }
    }
  if (outside.count) outside.min = static_cast<double>(lo), outside.max = static_cast<double>(hi);
  return outside;
}

Tally markRegion(PaddedGrid& grid, const CutRegion& region) {
  return withScalarType(region.volume.type, [&](auto type) { return markRegionOf<std::remove_cv_t<std::remove_pointer_t<decltype(type)>>>(grid, region); });
}

/// The two fronts of the growth, level by level, and what each side has claimed.
class Growth {
 public:
  explicit Growth(PaddedGrid& grid)
      : state_(grid.state.data()),
        offsets_{-1, 1, -static_cast<std::int64_t>(grid.nx), static_cast<std::int64_t>(grid.nx), -static_cast<std::int64_t>(grid.nxy),
                 static_cast<std::int64_t>(grid.nxy)} {}

  /// A voxel already given its side (a knife voxel: it claims, but does not grow).
  void claim(int side) { ++claimed_[index(side)]; }
  void seed(std::uint64_t p, int side) {
    state_[p] = stateOfSide(side);
    fronts_[index(side)].push_back(p);
    ++claimed_[index(side)];
  }
  bool growing(int side) const { return !fronts_[index(side)].empty(); }
  std::uint64_t claimed(int side) const { return claimed_[index(side)]; }
  bool met() const { return met_; }

  /// One level of one side.
  void advance(int side) {
    auto& front = fronts_[index(side)];
    const std::uint8_t mine = stateOfSide(side), theirs = stateOfSide(-side);
    next_.clear();
    for (std::uint64_t v : front)
      for (std::int64_t o : offsets_) {
        const std::uint64_t n = v + static_cast<std::uint64_t>(o);
        if (state_[n] == theirs) met_ = true;
        if (state_[n] != kFree) continue;
        state_[n] = mine;
        next_.push_back(n);
      }
    front.swap(next_);
    claimed_[index(side)] += front.size();
  }

 private:
  static std::size_t index(int side) { return side > 0 ? 0 : 1; }
  std::uint8_t* state_;
  std::array<std::int64_t, 6> offsets_;
  std::array<std::vector<std::uint64_t>, 2> fronts_;
  std::array<std::uint64_t, 2> claimed_{0, 0};
  std::vector<std::uint64_t> next_;
  bool met_ = false;
};

/// Gives the knife voxels their sides and seeds the growth with the voxels beside them.
void seedBesideKnife(PaddedGrid& grid, Growth& growth, const std::vector<std::uint64_t>& knife, const SideOf& sideOf) {
  std::vector<std::uint64_t> inRegion;
  for (std::uint64_t k : knife) {
    std::uint8_t& s = grid.state[grid.paddedOf(k)];
    if (s != kFree) continue;  // not in the region, or a repeat
    const int side = sideOf(k) > 0 ? 1 : -1;
    s = knifeStateOfSide(side);
    growth.claim(side);
    inRegion.push_back(k);
  }
  const lwv::Dims& d = grid.dims;
  for (std::uint64_t k : inRegion) {
    const auto c = grid.coordinates(k);
    for (int axis = 0; axis < 3; ++axis)
      for (int step : {-1, 1}) {
        auto n = c;
        if ((step < 0 && n[axis] == 0) || (step > 0 && n[axis] + 1 >= d[axis])) continue;
        n[axis] += static_cast<std::uint64_t>(step);
        const std::uint64_t p = grid.padded(n[0], n[1], n[2]);
        if (grid.state[p] != kFree) continue;
        growth.seed(p, sideOf(n[0] + std::uint64_t{d[0]} * (n[1] + std::uint64_t{d[1]} * n[2])) > 0 ? 1 : -1);
      }
  }
}

/// Grows both sides a level at a time until the side that moves is complete; returns it (0: none).
int growUntilTheMovingSideIsKnown(PaddedGrid& grid, Growth& growth, std::optional<std::uint64_t> keep, bool& through) {
  const std::uint8_t* state = grid.state.data();
  const std::optional<std::uint64_t> kept = keep ? std::optional(grid.paddedOf(*keep)) : std::nullopt;
  auto holdsKeep = [&](int side) { return kept && (state[*kept] == stateOfSide(side) || state[*kept] == knifeStateOfSide(side)); };
  while (growth.growing(1) && growth.growing(-1)) {
    growth.advance(1);
    growth.advance(-1);
  }
  if (growth.claimed(1) == 0 || growth.claimed(-1) == 0) return 0;
  through = !growth.met();
  int moving;
  if (!growth.growing(1) && !growth.growing(-1)) {  // both closed at once: by the voxel to keep, else the smaller
    moving = holdsKeep(-1) ? 1 : holdsKeep(1) ? -1 : growth.claimed(1) <= growth.claimed(-1) ? 1 : -1;
  } else {
    const int closed = growth.growing(1) ? -1 : 1;
    moving = holdsKeep(closed) ? -closed : closed;
  }
  while (growth.growing(moving)) growth.advance(moving);  // the moving side complete (the other stays as it is)
  return moving;
}

/// The moving side's voxels, ascending; the tally of what stays (the region's rest and `outside`).
template <typename T>
Tally collect(const PaddedGrid& grid, const CutRegion& region, Tally kept, std::uint8_t moving, std::uint8_t movingKnife,
              std::vector<std::uint64_t>& out) {
  const T* values = static_cast<const T*>(region.volume.data);
  const lwv::Dims& d = region.labels.dims;
  std::uint64_t i = 0;
  for (std::uint64_t z = 0; z < d[2]; ++z)
    for (std::uint64_t y = 0; y < d[1]; ++y) {
      const std::uint8_t* row = grid.state.data() + grid.padded(0, y, z);
      for (std::uint64_t x = 0; x < d[0]; ++x, ++i) {
        if (row[x] == kBlocked) continue;  // not in the region
        if (row[x] == moving || row[x] == movingKnife) out.push_back(i);
        else kept.add(static_cast<double>(values[i]));
      }
    }
  return kept;
}

}  // namespace

BranchCut cutBranch(const CutRegion& region, const std::vector<std::uint64_t>& knife, const SideOf& sideOf,
                    std::optional<std::uint64_t> keep) {
  const lwv::LabelView& labels = region.labels;
  for (std::uint64_t k : knife)
    if (k >= labels.size()) throw std::out_of_range("a knife voxel outside the grid");
  if (keep && *keep >= labels.size()) keep.reset();
  PaddedGrid grid(labels.dims);
  const Tally outside = markRegion(grid, region);
  Growth growth(grid);
  seedBesideKnife(grid, growth, knife, sideOf);
  BranchCut cut;
  cut.movingSide = growUntilTheMovingSideIsKnown(grid, growth, keep, cut.through);
  const std::uint8_t moving = cut.movingSide ? stateOfSide(cut.movingSide) : kBlocked;
  const std::uint8_t movingKnife = cut.movingSide ? knifeStateOfSide(cut.movingSide) : kBlocked;
  const Tally kept = withScalarType(region.volume.type, [&](auto type) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(type)>>;
    return collect<T>(grid, region, outside, moving, movingKnife, cut.moving);
  });
  cut.kept = kept.count;
  cut.keptMin = kept.min, cut.keptMax = kept.max;
  return cut;
}

}  // namespace lwv::kernel
