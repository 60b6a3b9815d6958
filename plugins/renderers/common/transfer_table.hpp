// A renderer's copy of the local transfer-function table with styles applied, its opacity
// correction, and lookups (linear interpolation between bin centres). Shared by the CPU and CUDA
// renderers so that both classify samples from identical tables.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <lwv/renderer.hpp>
#include <lwv/transfer_function.hpp>
#include <lwv/transfer_function_2d.hpp>

#include "march/classification.hpp"
#include "march/rgba.hpp"

namespace lwv::rendering {

/// The renderer's copy of the table (rows × bins, straight RGBA) and per-branch styles.
struct TableCopy {
  std::size_t rows = 0, bins = 0;
  std::vector<lwv::Rgba> entries;
  std::vector<lwv::BranchStyle> styles;
  /// The entries with each row's style applied (brightness, hidden, ghost), as samples use them.
  std::vector<lwv::Rgba> effective;
  /// Opacity of each effective entry corrected for a step of `correctedExponent` voxels (interactive mode:
  /// interpolating pre-corrected opacities saves a pow per sample). Empty when not prepared.
  std::vector<float> corrected;
  double correctedExponent = 0;

  /// The 2-D widgets, and per row the bits of the widgets that apply to it.
  std::vector<lwv::TransferWidget2D> widgets;
  std::vector<std::uint32_t> widgetMask;
  /// Per row: the style's brightness and opacity factor, which widgets take as tables do.
  std::vector<float> brightness, keep;

  /// Lit-sphere styles: the maps, and per row the map index or −1 (Renderer::updateLitSpheres).
  std::vector<lwv::Image> sphereMaps;
  std::vector<std::int32_t> litSphere;

  void setLitSpheres(const std::vector<lwv::Image>& maps, const std::vector<std::int32_t>& styleOfRow) {
    for (const auto& m : maps) {
      if (m.width == 0 || m.width != m.height || m.rgba.size() != std::size_t{4} * m.width * m.height)
        throw lwv::PluginError("a sphere map must be a square image");
      if (m.width != maps.front().width)  // the CUDA renderer reads them at one stride
        throw lwv::PluginError("the sphere maps must all be of one size");
    }
    for (auto s : styleOfRow)
      if (s >= static_cast<std::int32_t>(maps.size())) throw lwv::PluginError("a branch refers to a sphere map that is not there");
    sphereMaps = maps;
    litSphere = styleOfRow;
  }
  std::int32_t litSphereOf(lwv::BranchId branch) const {
    const std::size_t row = std::min<std::size_t>(branch, rows ? rows - 1 : 0);
    return row < litSphere.size() ? litSphere[row] : -1;
  }

  /// Replaces the widgets (throws PluginError for more than kMaxWidgets2D).
  void setWidgets(const lwv::TransferFunction2D& f) {
    if (f.widgets.size() > lwv::kMaxWidgets2D) throw lwv::PluginError("more than 32 2-D transfer-function widgets");
    widgets = f.widgets;
    rebuildWidgetMasks();
    findTransparentRange();
  }
  void rebuildWidgetMasks() {
    widgetMask.assign(rows, 0);
    for (std::size_t k = 0; k < widgets.size(); ++k) {
      if (widgets[k].branches.empty()) {
        for (auto& m : widgetMask) m |= 1u << k;
      } else {
        for (lwv::BranchId b : widgets[k].branches)
          if (b < rows) widgetMask[b] |= 1u << k;
      }
    }
  }

  /// Adds the widgets that contain (value, property) to `c` (the row's table entry), by the
  /// blending rule of transfer_function_2d.hpp. Returns whether any did.
  template <typename Real>
  bool blendWidgets(lwv::BranchId branch, Real value, Real property, Rgba4<Real>& c) const {
    const std::size_t row = std::min<std::size_t>(branch, rows - 1);
    std::uint32_t mask = widgetMask.empty() ? 0u : widgetMask[row];
    if (!mask) return false;
    WidgetBlend<Real> blend(c);
    for (std::size_t k = 0; mask; ++k, mask >>= 1) {
      if (!(mask & 1u)) continue;
      const lwv::TransferWidget2D& w = widgets[k];
      const float weight = lwv::widgetWeight(w, static_cast<float>(value), static_cast<float>(property));
      if (weight > 0.f) blend.add(weight, w.opacity, keep[row], w.color.data(), static_cast<Real>(brightness[row]));
    }
    return blend.finish(c);
  }

  /// Takes the listed rows of `table` (all of them when the list is empty or the shape changed)
  /// and re-applies their styles. Returns true when the whole table was replaced.
  bool update(const lwv::TransferFunctionTable& table, const std::vector<lwv::BranchId>& changedRows) {
    const bool reshape = table.rows() != rows || table.bins() != bins;
    if (reshape || changedRows.empty()) {
      rows = table.rows();
      bins = table.bins();
      entries.assign(table.row(0), table.row(0) + table.rows() * table.bins());
      styles.resize(table.rows());
      for (std::size_t r = 0; r < table.rows(); ++r) styles[r] = table.style(r);
      rebuildWidgetMasks();
      applyStyles({});
      return true;
    }
    for (lwv::BranchId r : changedRows) {
      if (r >= rows) continue;
      std::copy(table.row(r), table.row(r) + bins, entries.begin() + static_cast<std::ptrdiff_t>(r * bins));
      styles[r] = table.style(r);
    }
    applyStyles(changedRows);
    return false;
  }

  /// Rebuilds `effective` for the given rows (all when empty) and drops the corrected opacities.
  void applyStyles(const std::vector<lwv::BranchId>& rowsChanged) {
    effective.resize(entries.size());
    brightness.resize(rows, 1.f);
    keep.resize(rows, 1.f);
    auto one = [&](std::size_t r) {
      const lwv::BranchStyle& st = styles[r];
      const float bright = std::max(0.f, st.brightness);
      const float keep = st.hidden ? 0.f
                                   : 1.f - static_cast<float>((1.0 - lwv::ShadingModel::ghostOpacityAtFull) *
                                                              std::clamp(st.ghost, 0.f, 1.f));
      this->brightness[r] = bright;
      this->keep[r] = keep;
      for (std::size_t b = 0; b < bins; ++b) {
        const lwv::Rgba& e = entries[r * bins + b];
        effective[r * bins + b] = {std::min(1.f, e.r * bright), std::min(1.f, e.g * bright), std::min(1.f, e.b * bright),
                                   e.a * keep};
      }
    };
    if (rowsChanged.empty())
      for (std::size_t r = 0; r < rows; ++r) one(r);
    else
      for (lwv::BranchId r : rowsChanged)
        if (r < rows) one(r);
    corrected.clear();
    findTransparentRange();
  }

  /// Normalized values below which every row is transparent (interpolation included): a sample
  /// below it needs no label or lookup. Set by applyStyles.
  float transparentBelow = 0.f;

  void findTransparentRange() {
    std::size_t first = bins;
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t b = 0; b < std::min(first, bins); ++b)
        if (effective[r * bins + b].a > 0.f) {
          first = b;
          break;
        }
    // Values below the centre of the bin before the first opaque one interpolate zeros only.
    transparentBelow = first == 0 ? 0.f : static_cast<float>((static_cast<double>(first) - 0.5) / static_cast<double>(bins));
    for (const auto& w : widgets)  // a widget may make lower values visible
      if (w.opacity > 0.f) transparentBelow = std::min(transparentBelow, std::min(w.x0, w.topX0) - lwv::kWidgetEdge);
  }

  void prepareCorrection(double exponent) {
    if (corrected.size() == effective.size() && correctedExponent == exponent) return;
    corrected.resize(effective.size());
    for (std::size_t i = 0; i < effective.size(); ++i)
      corrected[i] = effective[i].a >= 1.f ? 1.f : static_cast<float>(1.0 - std::pow(1.0 - effective[i].a, exponent));
    correctedExponent = exponent;
  }

  template <typename Real>
  [[gnu::always_inline]] Rgba4<Real> lookup(lwv::BranchId branch, Real value) const {
    const std::size_t row = std::min<std::size_t>(branch, rows - 1);
    // Position among bin centres, shifted by one so that it is ≥ 0.5 and truncation is floor
    // (std::floor is a library call on baseline x86-64).
    const Real x = std::clamp<Real>(value, 0, 1) * static_cast<Real>(bins) + Real(0.5);
    const auto shifted = static_cast<std::ptrdiff_t>(x);
    const auto b0 = shifted - 1;
    const Real f = x - static_cast<Real>(shifted);
    const auto clampBin = [&](std::ptrdiff_t b) {
      return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(b, 0, static_cast<std::ptrdiff_t>(bins) - 1));
    };
    const std::size_t i = row * bins + clampBin(b0), j = row * bins + clampBin(b0 + 1);
    const lwv::Rgba& p = effective[i];
    const lwv::Rgba& q = effective[j];
    Rgba4<Real> out{p.r + f * (q.r - p.r), p.g + f * (q.g - p.g), p.b + f * (q.b - p.b), p.a + f * (q.a - p.a), -1,
                    brightness.empty() ? Real(1) : static_cast<Real>(brightness[row])};
    if (!corrected.empty()) out.corrected = corrected[i] + f * (corrected[j] - corrected[i]);
    return out;
  }

  /// Largest alpha of a row over the normalized value interval [lo, hi] (interpolation included).
  float maxAlpha(lwv::BranchId branch, float lo, float hi) const {
    const std::size_t row = std::min<std::size_t>(branch, rows - 1);
    const auto bin = [&](float v) {
      return static_cast<std::ptrdiff_t>(std::floor(std::clamp(v, 0.f, 1.f) * static_cast<float>(bins) - 0.5f));
    };
    const std::ptrdiff_t first = std::max<std::ptrdiff_t>(bin(lo), 0);
    const std::ptrdiff_t last = std::min<std::ptrdiff_t>(bin(hi) + 1, static_cast<std::ptrdiff_t>(bins) - 1);
    float m = 0.f;
    for (std::ptrdiff_t b = first; b <= last; ++b) m = std::max(m, effective[row * bins + static_cast<std::size_t>(b)].a);
    // Widgets of the row whose intensity interval meets [lo, hi] (whatever the property there).
    std::uint32_t mask = widgetMask.empty() ? 0u : widgetMask[row];
    for (std::size_t k = 0; mask; ++k, mask >>= 1)
      if ((mask & 1u) && std::min(widgets[k].x0, widgets[k].topX0) - lwv::kWidgetEdge <= hi &&
          std::max(widgets[k].x1, widgets[k].topX1) + lwv::kWidgetEdge >= lo)
        m = std::max(m, widgets[k].opacity * keep[row]);
    return m;
  }
};

}  // namespace lwv::rendering
