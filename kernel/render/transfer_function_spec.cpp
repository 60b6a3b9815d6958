#include "render/transfer_function_spec.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/common/input_error.hpp"
#include "core/io/bounded_read.hpp"
#include "core/volume/volume.hpp"

namespace lwv::kernel {

lwv::Rgba TransferFunctionSpec::at(double v) const {
  if (points.empty()) return {};
  if (v <= points.front()[0]) return {points.front()[1], points.front()[2], points.front()[3], points.front()[4]};
  if (v >= points.back()[0]) return {points.back()[1], points.back()[2], points.back()[3], points.back()[4]};
  const auto hi = std::upper_bound(points.begin(), points.end(), v, [](double x, const auto& p) { return x < p[0]; });
  const auto& q = *hi;
  const auto& p = *(hi - 1);
  const double span = q[0] - p[0];
  const float f = span > 0 ? static_cast<float>((v - p[0]) / span) : 1.f;
  return {p[1] + f * (q[1] - p[1]), p[2] + f * (q[2] - p[2]), p[3] + f * (q[3] - p[3]), p[4] + f * (q[4] - p[4])};
}

void TransferFunctionSpec::fillRow(lwv::TransferFunctionTable& table, std::size_t row) const {
  for (std::size_t b = 0; b < table.bins(); ++b) table.at(row, b) = at((b + 0.5) / static_cast<double>(table.bins()));
}

TransferFunctionSpec parseTransferFunction(const std::string& text, const std::string& what) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(what, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("points") || !j["points"].is_array() || j["points"].empty())
    throw InputError(what, "expected {\"points\":[[v,r,g,b,a],...]} with at least one point");
  TransferFunctionSpec spec;
  for (std::size_t i = 0; i < j["points"].size(); ++i) {
    const auto& p = j["points"][i];
    const std::string where = "point " + std::to_string(i);
    if (!p.is_array() || p.size() != 5) throw InputError(what, where + " is not [v,r,g,b,a]");
    std::array<float, 5> q{};
    for (int k = 0; k < 5; ++k) {
      if (!p[k].is_number()) throw InputError(what, where + " has a non-number");
      const double x = p[k].get<double>();
      if (!std::isfinite(x) || x < 0.0 || x > 1.0) throw InputError(what, where + " has a value outside [0,1]");
      q[k] = static_cast<float>(x);
    }
    if (!spec.points.empty() && q[0] < spec.points.back()[0]) throw InputError(what, where + " is not in ascending value order");
    spec.points.push_back(q);
  }
  return spec;
}

TransferFunctionSpec readTransferFunction(const std::filesystem::path& file) {
  return parseTransferFunction(readBoundedFile(file), file.string());
}

TransferFunctionSpec defaultTransferFunction(const lwv::VolumeView& volume) {
  constexpr int kBins = 256;
  const std::vector<std::uint64_t> histogram = valueHistogram(volume, kBins);
  // The background: the most frequent value in the lower half (air in a CT, empty space in a
  // simulation). Everything up to a little above it stays transparent.
  const auto mode = static_cast<int>(std::max_element(histogram.begin(), histogram.begin() + kBins / 2) - histogram.begin());
  int start = mode;
  while (start + 1 < kBins / 2 && histogram[start + 1] * 4 > histogram[mode]) ++start;
  const float v0 = std::min(0.6f, (start + 1.0f) / kBins + 0.04f);
  const float span = 1.0f - v0;
  TransferFunctionSpec spec;
  spec.points = {{0.f, 0.f, 0.f, 0.f, 0.f},
                 {v0, 0.55f, 0.2f, 0.1f, 0.f},
                 {v0 + 0.25f * span, 0.85f, 0.45f, 0.25f, 0.02f},
                 {v0 + 0.6f * span, 0.95f, 0.8f, 0.6f, 0.12f},
                 {1.f, 1.f, 0.97f, 0.92f, 0.6f}};
  return spec;
}

lwv::TransferFunctionTable tableFrom(const TransferFunctionSpec& spec, std::size_t rows, std::size_t bins) {
  lwv::TransferFunctionTable table(rows, bins);
  for (std::size_t r = 0; r < rows; ++r) spec.fillRow(table, r);
  return table;
}

}  // namespace lwv::kernel
