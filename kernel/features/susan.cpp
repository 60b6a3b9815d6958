#include "features/susan.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <lwv/parallel.hpp>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

namespace {

void checkParams(const SusanParams& p) {
  if (!(p.radius >= 1.0 && p.radius <= 16.0)) throw InputError("SUSAN", "the radius δ must lie in [1, 16] voxels");
  if (!(p.threshold > 0.0 && std::isfinite(p.threshold))) throw InputError("SUSAN", "the threshold T must be positive");
  if (!(p.k > 0.0 && p.k <= 1.0)) throw InputError("SUSAN", "k must lie in (0, 1]");
}

// Intensities on [0, 255] over the value range: the units of T.
std::vector<float> intensities(const Volume& volume) {
  const lwv::VolumeView v = volume.view();
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(255.0 * v.normalizedAt(i));
  return out;
}

// c(d) = exp(−(d/T)^6) tabulated at 1/16 intensity steps up to where it is below 1e-30, read
// with linear interpolation (exact for the integer differences of 8-bit data).
class Similarity {
 public:
  explicit Similarity(double threshold) {
    const double end = std::min(255.0, 3.5 * threshold);
    table_.resize(static_cast<std::size_t>(end * kSteps) + 2);
    for (std::size_t i = 0; i < table_.size(); ++i) {
      const double x = static_cast<double>(i) / kSteps / threshold;
      table_[i] = static_cast<float>(std::exp(-std::pow(x, 6.0)));
    }
    last_ = static_cast<float>(table_.size() - 2);
  }
  float operator()(float difference) const {
    const float d = std::min(std::abs(difference) * kSteps, last_ + 1.f);
    if (d > last_) return 0.f;
    const auto i = static_cast<std::size_t>(d);
    const float f = d - static_cast<float>(i);
    return table_[i] + f * (table_[i + 1] - table_[i]);
  }

 private:
  static constexpr float kSteps = 16.f;
  std::vector<float> table_;
  float last_ = 0.f;
};

int reachOf(const std::vector<std::array<int, 3>>& mask) {
  int r = 0;
  for (const auto& d : mask) r = std::max({r, std::abs(d[0]), std::abs(d[1]), std::abs(d[2])});
  return r;
}

}  // namespace

std::vector<std::array<int, 3>> susanMask(double radius) {
  std::vector<std::array<int, 3>> out;
  const int r = static_cast<int>(std::ceil(radius));
  for (int z = -r; z <= r; ++z)
    for (int y = -r; y <= r; ++y)
      for (int x = -r; x <= r; ++x)
        if (x * x + y * y + z * z < radius * radius) out.push_back({x, y, z});
  return out;
}

SusanField computeSusan(const Volume& volume, const SusanParams& params, unsigned threads) {
  checkParams(params);
  const auto mask = susanMask(params.radius);
  const int reach = reachOf(mask);
  const double gt = params.k * static_cast<double>(mask.size());
  const std::vector<float> I = volume.type == lwv::ScalarType::UInt8 ? std::vector<float>() : intensities(volume);
  const Similarity similar(params.threshold);
  const lwv::Dims d = volume.dims;
  const long X = d[0], Y = d[1], Z = d[2];
  std::vector<long> offsets;  // the mask as flat index offsets
  for (const auto& m : mask) offsets.push_back(m[0] + X * (m[1] + Y * m[2]));

  SusanField field;
  field.params = params;
  field.maxResponse = gt;
  field.response.assign(volume.size(), 255);  // border voxels: num = 0, the largest response
  const float scale = static_cast<float>(255.0 / gt);

  // 8-bit data: the similarity of two voxels depends only on the difference of their bytes, so it
  // is read exactly from a table indexed by that difference (twice as fast as the general path).
  const bool bytes = volume.type == lwv::ScalarType::UInt8;
  std::array<float, 511> byteSimilarity{};
  if (bytes) {
    const double span = volume.maxValue - volume.minValue;
    for (int diff = -255; diff <= 255; ++diff)
      byteSimilarity[static_cast<std::size_t>(diff + 255)] =
          span > 0 ? static_cast<float>(std::exp(-std::pow(255.0 * diff / span / params.threshold, 6.0))) : 1.f;
  }
  const auto* raw = reinterpret_cast<const std::uint8_t*>(volume.bytes.data());

  auto slab = [&](long z0, long z1) {
    std::vector<float> area(static_cast<std::size_t>(std::max(0L, X - 2 * reach)));
    for (long z = std::max<long>(z0, reach); z < std::min<long>(z1, Z - reach); ++z)
      for (long y = reach; y < Y - reach; ++y) {
        const long row = X * (y + Y * z);
        std::fill(area.begin(), area.end(), 0.f);
        for (const long o : offsets) {  // one offset over the whole row: streams through memory
          if (bytes) {
            const std::uint8_t* centre = raw + row + reach;
            const std::uint8_t* other = centre + o;
            const float* table = byteSimilarity.data() + 255;
            for (std::size_t x = 0; x < area.size(); ++x) area[x] += table[static_cast<int>(other[x]) - static_cast<int>(centre[x])];
          } else {
            const float* centre = I.data() + row + reach;
            const float* other = centre + o;
            for (std::size_t x = 0; x < area.size(); ++x) area[x] += similar(other[x] - centre[x]);
          }
        }
        for (std::size_t x = 0; x < area.size(); ++x) {
          const double er = area[x] <= gt ? gt - area[x] : 0.0;
          field.response[static_cast<std::size_t>(row + reach) + x] = static_cast<std::uint8_t>(std::lround(er * scale));
        }
      }
  };
  const unsigned cores = lwv::coreCount();
  threads = threads == 0 ? cores : std::min(threads, cores);  // more than the cores never helps
  lwv::forEachSlab(static_cast<std::uint64_t>(std::max(0L, static_cast<long>(Z))), threads,
                   [&](unsigned, std::uint64_t z0, std::uint64_t z1) { slab(static_cast<long>(z0), static_cast<long>(z1)); });
  return field;
}

int susanReach(double radius) { return reachOf(susanMask(radius)); }

double susanResponseAt(const Volume& volume, const SusanParams& params, std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  checkParams(params);
  const auto mask = susanMask(params.radius);
  const double gt = params.k * static_cast<double>(mask.size());
  const lwv::VolumeView v = volume.view();
  const long reach = reachOf(mask);
  const long X = v.dims[0], Y = v.dims[1], Z = v.dims[2];
  if (x < reach || y < reach || z < reach || x >= X - reach || y >= Y - reach || z >= Z - reach) return gt;  // border: num = 0
  const double centre = 255.0 * v.normalizedAt(lwv::voxelIndex(v.dims, x, y, z));
  double num = 0;
  for (const auto& m : mask) {
    const double other = 255.0 * v.normalizedAt(lwv::voxelIndex(v.dims, static_cast<std::uint32_t>(x + m[0]),
                                                                 static_cast<std::uint32_t>(y + m[1]), static_cast<std::uint32_t>(z + m[2])));
    num += std::exp(-std::pow((other - centre) / params.threshold, 6.0));
  }
  return num <= gt ? gt - num : 0.0;
}

}  // namespace lwv::kernel
