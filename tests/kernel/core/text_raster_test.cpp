// Readable marks (issue 24, item 4): annotation text drawn by FreeType at 2 % of the image's height
// (≥ 12 px), any UTF-8, on a halo that reads on any background, joined to its anchor by a leader.
#include <gtest/gtest.h>

#include <lwv/camera.hpp>

#include "editing/annotations.hpp"
#include "render/branch_map.hpp"
#include "core/image/text_raster.hpp"

using namespace lwv::kernel;

namespace {

lwv::Image blackImage(std::uint32_t w, std::uint32_t h) {
  lwv::Image image;
  image.width = w, image.height = h;
  image.rgba.assign(std::size_t{w} * h * 4, 0.f);
  for (std::size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 1.f;  // opaque black
  return image;
}

bool isInk(const float* p) { return p[0] > 0.5f && p[1] < 0.3f && p[2] < 0.3f; }
bool isHalo(const float* p) { return p[0] > 0.9f && p[1] > 0.9f && p[2] > 0.9f; }

}  // namespace

TEST(TextRaster, AnAnnotationIsTallEnoughHaloedAndLedToItsAnchor) {
  ASSERT_TRUE(haveFontFace()) << "fonts-dejavu-core (scripts/install-deps.sh) gives the face";
  lwv::Image image = blackImage(800, 600);
  const lwv::Dims dims{32, 32, 32};
  const lwv::Camera camera = lwv::framingCamera(dims, {1, 1, 1}, 0, 0, 1, true);
  const std::vector<Annotation> marks{{{15.5, 15.5, 15.5}, "Aneurysm ≥ 5 mm, µ-CT"}};
  drawAnnotations(image, marks, camera, {800, 600}, {1, 1, 1});
  double ax = 0, ay = 0;
  ASSERT_TRUE(lwv::projectToPixel(camera, {800, 600}, {15.5, 15.5, 15.5}, ax, ay));
  // The label's rows: ink up and to the right of the anchor, at least 12 px of the font's height
  // (a capital's height is about 0.7 of it).
  int top = 600, bottom = -1, halo = 0;
  for (std::uint32_t y = 0; y < 600; ++y)
    for (std::uint32_t x = static_cast<std::uint32_t>(ax) + 10; x < 800; ++x) {
      if (y + 5 > ay) continue;  // above the anchor only: the label, not the leader's start
      if (isInk(image.pixel(x, y))) top = std::min(top, static_cast<int>(y)), bottom = std::max(bottom, static_cast<int>(y));
      halo += isHalo(image.pixel(x, y));
    }
  ASSERT_GE(bottom, 0) << "the label is drawn";
  EXPECT_GE(bottom - top + 1, 9) << "12 px text: its capitals and descenders span at least 9 rows";
  EXPECT_GT(halo, 50) << "a white halo around the glyphs";
  // The leader: ink along the segment from the anchor toward the label.
  // (Columns between the anchor's cross and the label hold nothing else.)
  int inked = 0;
  for (int k = 5; k < 14; ++k) {
    bool column = false;
    for (int d = 1; d <= 18 && !column; ++d)
      column = isInk(image.pixel(static_cast<std::uint32_t>(ax + k), static_cast<std::uint32_t>(ay - d)));
    inked += column;
  }
  EXPECT_EQ(inked, 9) << "a leader line runs from the anchor up and to the right";
}

TEST(TextRaster, AnyUtf8TextHasGlyphsAndTheHeightFollowsTheImage) {
  TextStyle style;
  style.pixelHeight = 12;
  EXPECT_GT(measureText("≥ µ é 中", style).width, measureText("", style).width);
  const auto small = measureText("Vessel", style);
  style.pixelHeight = 40;
  const auto large = measureText("Vessel", style);
  EXPECT_GT(large.ascent, 2 * small.ascent);
  EXPECT_GT(large.width, 2 * small.width);
  // A malformed UTF-8 byte becomes a replacement character, never a crash.
  EXPECT_GT(measureText(std::string("a\xff" "b\xe2\x82"), style).width, 0);
}

TEST(TextRaster, TheBranchMapHasALegendOfItsLargestBranches) {
  // Issue 24: the branch map had no legend: nobody could tell which colour was which branch.
  lwv::Image map;
  map.width = 300, map.height = 200;
  map.rgba.assign(300 * 200 * 4, 0.f);
  std::vector<std::uint16_t> dominant(300 * 200, 0xFFFF);
  for (std::size_t i = 0; i < 6000; ++i) dominant[i] = 7;
  for (std::size_t i = 6000; i < 15000; ++i) dominant[i] = 3;
  for (std::size_t k = 0; k < 20; ++k) dominant[20000 + k] = static_cast<std::uint16_t>(100 + k);  // many small ones
  drawBranchMapLegend(map, dominant, 4);
  const int line = static_cast<int>(std::lround(1.4 * 12)), swatch = 12;
  auto swatchAt = [&](int row) { return map.pixel(6 + swatch / 2, static_cast<std::uint32_t>(line * (row + 1) - swatch / 2)); };
  const auto first = branchColor(3), second = branchColor(7);  // by their share of the shown pixels
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(swatchAt(0)[k], first[static_cast<std::size_t>(k)]);
    EXPECT_FLOAT_EQ(swatchAt(1)[k], second[static_cast<std::size_t>(k)]);
  }
  int dark = 0;  // the rows' text, dark on its halo
  for (std::uint32_t y = 0; y < static_cast<std::uint32_t>(6 * line); ++y)
    for (std::uint32_t x = 6 + swatch + 6; x < 200; ++x) {
      const float* p = map.pixel(x, y);
      dark += p[3] > 0.9f && p[0] < 0.3f && p[1] < 0.3f && p[2] < 0.3f;
    }
  EXPECT_GT(dark, 100);
}
