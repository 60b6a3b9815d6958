#include "editing/style_transfer.hpp"

#include <algorithm>
#include <optional>
#include <cmath>

namespace lwv::kernel {

ChannelStatistics colourStatistics(const lwv::TransferFunctionTable& t, const std::set<lwv::BranchId>& rows) {
  ChannelStatistics s;
  double weight = 0;
  for (auto r : rows)
    for (std::size_t b = 0; b < t.bins() && r < t.rows(); ++b) weight += t.at(r, b).a;
  const bool weighted = weight > 1e-12;  // no opacity at all: every entry counts the same
  double total = 0;
  std::array<double, 3> sum{0, 0, 0}, squares{0, 0, 0};
  for (auto r : rows) {
    if (r >= t.rows()) continue;
    for (std::size_t b = 0; b < t.bins(); ++b) {
      const lwv::Rgba& e = t.at(r, b);
      const double w = weighted ? e.a : 1.0;
      const double c[3] = {e.r, e.g, e.b};
      for (int k = 0; k < 3; ++k) sum[k] += w * c[k], squares[k] += w * c[k] * c[k];
      total += w;
    }
  }
  if (!(total > 0)) return s;
  for (int k = 0; k < 3; ++k) {
    s.mean[k] = sum[k] / total;
    s.deviation[k] = std::sqrt(std::max(0.0, squares[k] / total - s.mean[k] * s.mean[k]));
  }
  return s;
}

void transferStyle(EditDocument& doc, const std::set<lwv::BranchId>& source, const std::set<lwv::BranchId>& destination) {
  const ChannelStatistics from = colourStatistics(doc.table(), source);
  const ChannelStatistics to = colourStatistics(doc.table(), destination);
  for (auto r : destination) {
    if (r >= doc.table().rows() || doc.sets().locks.count(r)) continue;
    lwv::Rgba* row = doc.row(r);
    for (std::size_t b = 0; b < doc.table().bins(); ++b) {
      float* c[3] = {&row[b].r, &row[b].g, &row[b].b};
      for (int k = 0; k < 3; ++k) {
        // Without spread in the destination there is nothing to scale: it takes the source's mean.
        const double scaled = to.deviation[k] > 1e-9 ? from.mean[k] + (*c[k] - to.mean[k]) * from.deviation[k] / to.deviation[k]
                                                     : from.mean[k];
        *c[k] = static_cast<float>(std::clamp(scaled, 0.0, 1.0));
      }
    }
  }
  // Lit-sphere styles travel too: the destination takes the source's (its first styled branch),
  // or loses its own when the source has none.
  const auto& styles = doc.litSpheres().styles;
  const auto styled = std::find_if(source.begin(), source.end(), [&](lwv::BranchId b) { return styles.count(b) > 0; });
  const bool anyDestinationStyled =
      std::any_of(destination.begin(), destination.end(), [&](lwv::BranchId b) { return styles.count(b) > 0; });
  if (styled == source.end() && !anyDestinationStyled) return;
  const std::optional<LitSphereStyle> style = styled == source.end() ? std::nullopt : std::optional(styles.at(*styled));
  LitSphereAssignment& a = doc.mutableLitSpheres();
  for (auto r : destination) {
    if (r >= doc.table().rows() || doc.sets().locks.count(r)) continue;
    if (style) a.styles[r] = *style;
    else a.styles.erase(r);
  }
}

}  // namespace lwv::kernel
