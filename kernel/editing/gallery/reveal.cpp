#include "editing/gallery/reveal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "editing/gallery/materials.hpp"
#include "render/transfer_function_spec.hpp"

namespace lwv::kernel {

namespace {

// Whether what is drawn covers 90% of the box's silhouette (any image, where the box is unknown).
bool fillsTheBox(const lwv::Image& image, const lwv::Image& box, float drawn) {
  if (box.width != image.width || box.height != image.height) return true;
  std::uint64_t inBox = 0, covered = 0;
  for (std::size_t i = 3; i < box.rgba.size(); i += 4)
    if (box.rgba[i] >= 0.5f) ++inBox, covered += image.rgba[i] >= drawn ? 1 : 0;
  return inBox == 0 || static_cast<double>(covered) >= 0.9 * static_cast<double>(inBox);
}

}  // namespace

std::size_t distinctImages(const std::vector<lwv::Image>& images) {
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < images.size(); ++i) {
    bool alike = false;
    for (std::size_t j = 0; j < i && !alike; ++j) alike = imageRmse(images[i], images[j]) <= kDistinctRmse;
    distinct += alike ? 0 : 1;
  }
  return distinct;
}

lwv::Image boxSilhouette(RendererSession& renderer) {
  TransferFunctionSpec opaque;
  opaque.points = {{0.f, 1.f, 1.f, 1.f, 1.f}, {1.f, 1.f, 1.f, 1.f, 1.f}};
  renderer.setTables(tableFrom(opaque, renderer.branches().size()));
  return renderer.render();
}

const char* toString(GalleryMethod method) { return method == GalleryMethod::Vpt ? "vpt" : "reveal"; }

const char* toString(ImageContent content) {
  return content == ImageContent::Empty ? "empty" : content == ImageContent::Flat ? "flat" : "structure";
}

ImageContent contentOf(const lwv::Image& image, const lwv::Image& box) {
  constexpr float kDrawn = 0.05f;    // accumulated opacity of a pixel that shows something
  constexpr double kLeast = 0.002;   // share of the pixels: fewer drawn is empty
  constexpr int kColumns = 16;       // cells across: averages out pixel noise (a noisy box is still a box)
  constexpr int kFewCells = 24;      // fewer cells filled (an eighth of the grid): thin structures, no box
  constexpr int kLevels = 50;        // grey levels 0.02 apart
  const std::uint32_t w = image.width, h = image.height;
  const std::uint32_t cell = std::max<std::uint32_t>(1, (w + kColumns - 1) / kColumns);
  std::array<std::uint64_t, kLevels + 1> levels{};
  std::uint64_t drawn = 0, filledCells = 0;
  for (std::uint32_t cy = 0; cy < h; cy += cell)
    for (std::uint32_t cx = 0; cx < w; cx += cell) {
      double grey = 0, alpha = 0;
      std::uint32_t pixels = 0, drawnHere = 0;
      for (std::uint32_t y = cy; y < std::min(h, cy + cell); ++y)
        for (std::uint32_t x = cx; x < std::min(w, cx + cell); ++x, ++pixels) {
          const float* p = image.pixel(x, y);
          if (p[3] < kDrawn) continue;
          ++drawnHere, alpha += p[3];
          grey += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        }
      drawn += drawnHere;
      if (4 * drawnHere < 3 * pixels) continue;  // an edge cell: the silhouette, not the inside
      ++filledCells;
      ++levels[static_cast<std::size_t>(std::clamp(std::lround(grey / alpha * kLevels), 0L, long{kLevels}))];
    }
  if (static_cast<double>(drawn) < kLeast * static_cast<double>(std::size_t{w} * h)) return ImageContent::Empty;
  if (filledCells < kFewCells || !fillsTheBox(image, box, kDrawn)) return ImageContent::Structure;
  // The three fullest levels with their neighbours (±0.02): the faces of a box.
  std::vector<std::size_t> order(levels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return levels[a] > levels[b]; });
  std::vector<bool> taken(levels.size(), false);
  std::uint64_t inThree = 0;
  for (std::size_t k = 0; k < 3; ++k)
    for (long j = static_cast<long>(order[k]) - 1; j <= static_cast<long>(order[k]) + 1; ++j)
      if (j >= 0 && j <= kLevels && !taken[static_cast<std::size_t>(j)]) taken[static_cast<std::size_t>(j)] = true, inThree += levels[static_cast<std::size_t>(j)];
  return static_cast<double>(inThree) >= 0.9 * static_cast<double>(filledCells) ? ImageContent::Flat : ImageContent::Structure;
}

std::vector<std::vector<GalleryBump>> revealPool(const std::vector<GalleryBump>& materials, std::size_t count, bool extended) {
  std::vector<std::size_t> shown;  // the materials that are not the background
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (!materials[i].background) shown.push_back(i);
  auto revealing = [&](std::initializer_list<std::size_t> revealed) {
    auto c = materials;
    for (std::size_t i : shown) c[i].height = kFaintHeight;
    for (std::size_t i : revealed) c[i].height = kRevealHeight;
    return c;
  };
  std::vector<std::vector<GalleryBump>> pool;
  for (std::size_t i : shown) pool.push_back(revealing({i}));
  if (pool.size() >= count && !extended) return pool;  // one material per candidate reads best
  for (std::size_t k = 0; k + 1 < shown.size(); ++k) pool.push_back(revealing({shown[k], shown[k + 1]}));
  for (std::size_t i = 0; i < materials.size() && (pool.size() < count || extended); ++i)
    if (materials[i].background)
      for (double h : {0.15, 0.4, 0.9}) {
        auto c = revealing({});
        c[i].height = h;
        pool.push_back(std::move(c));
      }
  return pool;
}

std::vector<std::size_t> chooseDiverse(const std::vector<lwv::Image>& previews, const lwv::Image& box, std::size_t count) {
  const std::size_t n = previews.size();
  std::vector<bool> structured(n);
  for (std::size_t i = 0; i < n; ++i) structured[i] = contentOf(previews[i], box) == ImageContent::Structure;
  std::vector<std::size_t> chosen;
  std::vector<double> nearest(n, 2.0);  // each image's RMSE to the closest chosen one
  while (chosen.size() < std::min(count, n)) {
    // Rank: distinct before alike, structure before none, then farther from the chosen.
    auto rank = [&](std::size_t i) { return std::tuple(nearest[i] > kDistinctRmse, structured[i], nearest[i]); };
    std::size_t best = n;
    for (std::size_t i = 0; i < n; ++i)
      if (nearest[i] >= 0 && (best == n || rank(i) > rank(best))) best = i;
    chosen.push_back(best);
    nearest[best] = -1;  // taken
    for (std::size_t i = 0; i < n; ++i)
      if (nearest[i] >= 0) nearest[i] = std::min(nearest[i], imageRmse(previews[i], previews[best]));
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

namespace {

// Whether the chosen previews differ pairwise by a margin over kDistinctRmse (previews are coarser
// than the thumbnails: the margin keeps thumbnails apart too).
bool allApart(const std::vector<lwv::Image>& previews, const std::vector<std::size_t>& chosen) {
  for (std::size_t a = 0; a < chosen.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (imageRmse(previews[chosen[a]], previews[chosen[b]]) <= 1.5 * kDistinctRmse) return false;
  return true;
}

}  // namespace

FirstIteration firstIteration(GalleryMethod method, const lwv::VolumeView& volume, RendererSession& renderer, const GalleryOptions& options) {
  FirstIteration out;
  if (method == GalleryMethod::Vpt) {
    out.bumps = bumpsAt(histogramPeaks(volume, options));
    out.candidates = firstCandidates(out.bumps, options);
    return out;
  }
  out.bumps = materialBumps(volume, options);
  auto pool = revealPool(out.bumps, options.peaks, false);
  if (pool.size() <= options.peaks) pool = revealPool(out.bumps, options.peaks, true);
  if (pool.size() <= options.peaks) {
    out.candidates = std::move(pool);
    return out;
  }
  const lwv::Camera camera = renderer.camera();
  const lwv::Viewport viewport = renderer.viewport();
  const lwv::RenderSettings base = renderer.settings();
  lwv::RenderSettings quick = base;
  quick.imageScale = base.imageScale * 0.5, quick.step = std::max(base.step, 1.0);
  renderer.setView(camera, viewport, quick);
  const lwv::Image box = boxSilhouette(renderer);
  std::vector<lwv::Image> previews;
  auto preview = [&](const std::vector<std::vector<GalleryBump>>& candidates) {
    for (std::size_t i = previews.size(); i < candidates.size(); ++i) {
      renderer.setTables(tableFrom(specOf(candidates[i], options), renderer.branches().size()));
      previews.push_back(renderer.render());
    }
  };
  preview(pool);
  auto chosen = chooseDiverse(previews, box, options.peaks);
  if (!allApart(previews, chosen)) {
    // Single materials too few to differ (tiny ones show only the faint rest): pairs join.
    const auto extended = revealPool(out.bumps, options.peaks, true);
    pool.insert(pool.end(), extended.begin() + static_cast<long>(pool.size()), extended.end());
    preview(pool);
    chosen = chooseDiverse(previews, box, options.peaks);
  }
  renderer.setView(camera, viewport, base);
  for (std::size_t i : chosen) out.candidates.push_back(pool[i]);
  return out;
}

}  // namespace lwv::kernel
