// Relative visibility histograms (Luo, Maji & Dingliana, the RVH paper §3–5): the visibility
// distribution of the samples behind a region of the image against that of the whole view.
//   H   global visibility histogram (all of the view), H_L local (the region's rays),
//   H_r = H_L − H (both normalized to unit sum), H_G = smooth(H_r) / max|smooth(H_r)| ∈ [−1,1].
// Positive bins are what the region shows more than the rest of the view.
#pragma once

#include <array>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/transfer_function.hpp>

namespace lwv::kernel {

/// Visibility-weighted histogram of the samples' normalized scalars over `bins` bins, summing to 1
/// (all zeros when nothing is visible).
std::vector<double> visibilityHistogram(const std::vector<lwv::RayTrace>& traces, std::size_t bins);

/// H_G from H_L and H: Gaussian smoothing (σ in bins, kernel radius 3σ) of H_L − H, scaled to
/// [−1,1]. All zeros when the two agree.
std::vector<float> relativeVisibility(const std::vector<double>& local, const std::vector<double>& global, double sigma = 2.0);

/// §4: C_i ← C_i + H_G(i)(C_s − C_i) where H_G(i) > 0, on one row (rate scales H_G).
void blendColorByRelativeVisibility(lwv::Rgba* row, const std::vector<float>& hg, const std::array<float, 3>& target,
                                    double rate = 1.0);
/// §4: A_i ← A_i + H_G(i)(1 − A_i) where H_G(i) > 0, else A_i − H_G(i)(0 − A_i) (rate scales H_G).
void blendAlphaByRelativeVisibility(lwv::Rgba* row, const std::vector<float>& hg, double rate = 1.0);

/// §5: a transfer-function component, F(i) = max(H_G(i), 0), with its colour and weight.
struct TransferFunctionComponent {
  std::vector<float> values;
  std::array<float, 3> color{1, 1, 1};
  double weight = 1.0;
};
TransferFunctionComponent componentFrom(const std::vector<float>& hg, const std::array<float, 3>& color, double weight = 1.0);

enum class ComponentColors { Blend, Dominant };
/// §5.3: opacity = clip(Σ w_j F_j(i), 0, 1); colour blended by normalized weights w_j F_j(i) / Σ,
/// or the colour of the dominant component. Writes one row of `bins` entries.
void mergeComponents(const std::vector<TransferFunctionComponent>& components, ComponentColors colors, lwv::Rgba* row,
                     std::size_t bins);

}  // namespace lwv::kernel
