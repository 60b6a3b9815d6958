// The design gallery: histogram peaks, bump transfer functions, candidates, progressive stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "blob_scenes.hpp"
#include "feature_scenes.hpp"
#include "editing/gallery/design_gallery.hpp"
#include "editing/gallery/materials.hpp"
#include "editing/gallery/reveal.hpp"
#include "render/plugins/plugin_host.hpp"

using namespace lwv::kernel;

namespace {

// Voxels at a few levels with known counts: 0.1 (most), 0.5, 0.8, and 0.52 (close to 0.5, fewer).
Volume levels() {
  std::vector<double> v;
  auto add = [&](double value, int count) { v.insert(v.end(), static_cast<std::size_t>(count), value); };
  add(0.0, 1), add(25.5, 5000), add(127.5, 3000), add(132.6, 800), add(204.0, 2000), add(255.0, 1);
  v.resize(16 * 16 * 44, 25.5);
  return makeVolume({16, 16, 44}, lwv::ScalarType::Float32, v);
}

}  // namespace

TEST(Gallery, PeaksAreTheHighestMaximaWithCloseOnesSuppressed) {
  GalleryOptions three;
  three.peaks = 3;
  const auto peaks = histogramPeaks(levels().view(), three);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_NEAR(peaks[0], 0.1, 1.0 / 256);
  EXPECT_NEAR(peaks[1], 0.5, 1.0 / 256);
  EXPECT_NEAR(peaks[2], 0.8, 1.0 / 256);
  // Issue 22 (survivor): each is the centre of the 256-bin histogram's bin that holds the level
  // (the header's "256-bin histogram"), computed here from the level.
  for (int k = 0; k < 3; ++k) {
    const double level = std::array<double, 3>{25.5, 127.5, 204.0}[static_cast<std::size_t>(k)] / 255.0;
    EXPECT_NEAR(peaks[static_cast<std::size_t>(k)], (std::floor(level * 256) + 0.5) / 256, 1e-12) << "peak " << k;
  }
  GalleryOptions four = three, loose = three;
  four.peaks = 4;
  const auto fourPeaks = histogramPeaks(levels().view(), four);
  EXPECT_EQ(std::count_if(fourPeaks.begin(), fourPeaks.end(), [](double p) { return std::abs(p - 0.52) < 0.01; }), 0)
      << "0.52 lies within 0.06 of the higher 0.5: suppressed";
  loose.peaks = 4, loose.minSeparation = 0.01;
  const auto loosePeaks = histogramPeaks(levels().view(), loose);
  EXPECT_EQ(std::count_if(loosePeaks.begin(), loosePeaks.end(), [](double p) { return std::abs(p - 0.52) < 0.01; }), 1)
      << "with a smaller separation it is the fourth peak";
  EXPECT_TRUE(histogramPeaks(makeVolume({4, 4, 4}, lwv::ScalarType::UInt8, std::vector<double>(64, 9.0)).view()).size() <= 1u);
}

TEST(Gallery, BumpsAreNarrowFlatToppedAndCandidatesVaryOneBumpEach) {
  const auto bumps = bumpsAt({0.2, 0.6});
  const auto spec = specOf(bumps);
  EXPECT_FLOAT_EQ(spec.at(0.2).a, 1.f);
  EXPECT_FLOAT_EQ(spec.at(0.2 + 0.02).a, 0.4f) << "ramps down over the outer quarter of the width";
  EXPECT_FLOAT_EQ(spec.at(0.2 + 0.026).a, 0.f) << "width 0.05";
  EXPECT_FLOAT_EQ(spec.at(0.4).a, 0.f);
  EXPECT_NE(bumps[0].color, bumps[1].color);
  const auto first = firstCandidates(bumps);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_DOUBLE_EQ(first[1][1].height, 0.3);
  EXPECT_DOUBLE_EQ(first[1][0].height, 1.0);
  const auto refined = refineCandidates(first[1], 0);
  ASSERT_EQ(refined.size(), 6u);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(refined[static_cast<std::size_t>(j)][0].height, 1.0 - 0.2 * j, 1e-12);
    EXPECT_DOUBLE_EQ(refined[static_cast<std::size_t>(j)][1].height, 0.3) << "the other bumps stay as chosen";
  }
  const auto edge = specOf(bumpsAt({0.0, 1.0}));  // bumps at the ends stay inside [0,1], ascending
  for (std::size_t i = 1; i < edge.points.size(); ++i) EXPECT_GE(edge.points[i][0], edge.points[i - 1][0]);
}

TEST(Gallery, ProgressiveRenderingStopsWhenTwoFramesAgree) {
  PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  const Bundle bundle = lwv::test::threeBlobs();
  RendererSession renderer(host, "cpu", bundle);
  renderer.setTables(tableFrom(specOf(bumpsAt(histogramPeaks(bundle.volume.view()))), bundle.branches.size()));
  renderer.setView(lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 0, 0, 1, true), {96, 32}, {});
  const auto loose = renderProgressively(renderer, 10.0);
  EXPECT_EQ(loose.frames, 2) << "any two frames agree within an RMSE of 10";
  const auto strict = renderProgressively(renderer, 1e-12);
  EXPECT_EQ(strict.frames, 4) << "never below 1e-12: all levels";
  EXPECT_EQ(renderer.settings().step, lwv::RenderSettings{}.step) << "the renderer's own settings come back";
  EXPECT_DOUBLE_EQ(greyRmse(strict.image, strict.image), 0.0);
}

// Issue 22: the thresholds above (10 and 1e-12) are ones no metric in [0,1] can fail. Here the
// metrics are checked against hand-computed values, and the stop against the RMSE the renderer's
// own first frames give: just above it the rendering stops at the second frame, just below it
// goes on. Fails when the comparison is turned, the luma weights or the mean are wrong.
TEST(Gallery, TheRmsesAreTheHandComputedOnesAndTheProgressiveStopFollowsItsThreshold) {
  lwv::Image red(2, 1), clear(2, 1), grey(2, 1);
  std::copy_n(std::array<float, 4>{1, 0, 0, 1}.data(), 4, red.pixel(0, 0));
  std::copy_n(std::array<float, 4>{0.5f, 0.5f, 0.5f, 0.5f}.data(), 4, grey.pixel(1, 0));
  EXPECT_NEAR(greyRmse(red, clear), 0.2126 / std::sqrt(2.0), 1e-7) << "Rec. 709 luma of red, one pixel of two";
  EXPECT_NEAR(greyRmse(grey, clear), 0.5 / std::sqrt(2.0), 1e-7) << "the weights sum to 1";
  EXPECT_NEAR(imageRmse(red, clear), std::sqrt(1.0 / 6.0), 1e-7) << "one channel of six differs by 1";
  EXPECT_NEAR(imageRmse(grey, red), std::sqrt((1.0 + 3 * 0.25) / 6.0), 1e-7);
  EXPECT_DOUBLE_EQ(greyRmse(red, lwv::Image(1, 1)), 1.0) << "different sizes";
  EXPECT_DOUBLE_EQ(imageRmse(red, lwv::Image(2, 2)), 1.0);

  PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  const Bundle bundle = lwv::test::threeBlobs();
  RendererSession renderer(host, "cpu", bundle);
  renderer.setTables(tableFrom(specOf(bumpsAt(histogramPeaks(bundle.volume.view()))), bundle.branches.size()));
  renderer.setView(lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 0, 0, 1, true), {96, 32}, {});
  const double first = renderProgressively(renderer, 1.0).lastRmse;  // frames 1 and 2
  ASSERT_GT(first, 1e-4) << "a quarter-size frame at step 2 differs from a half-size one";
  ASSERT_LT(first, 0.5);
  EXPECT_EQ(renderProgressively(renderer, first * 1.01).frames, 2) << "closer than the threshold: stop";
  const auto goesOn = renderProgressively(renderer, first * 0.99);
  EXPECT_GE(goesOn.frames, 3) << "not closer: the next level";
  EXPECT_LT(goesOn.lastRmse, first) << "finer levels agree better";
  EXPECT_EQ(goesOn.image.width, 96u) << "the last frame is at least half size, upscaled to the view";
  // The ladder (design_gallery.cpp): a quarter of the size at a 2-voxel step, half at 1, full at
  // 0.5, full at 0.25 — the frame a stop returns is the renderer's own image at that level.
  const auto at = [&](double scale, double step) {
    lwv::RenderSettings s = renderer.settings();
    const lwv::RenderSettings base = s;
    s.imageScale = scale, s.step = step;
    renderer.setView(renderer.camera(), renderer.viewport(), s);
    auto image = renderer.render();
    renderer.setView(renderer.camera(), renderer.viewport(), base);
    return image;
  };
  EXPECT_TRUE(renderProgressively(renderer, 1.0).image.rgba == at(0.5, 1.0).rgba) << "the second level";
  EXPECT_TRUE(renderProgressively(renderer, 1e-12).image.rgba == at(1.0, 0.25).rgba) << "the finest level";
}

namespace {

struct Rendered {
  std::vector<std::vector<GalleryBump>> candidates;
  std::vector<lwv::Image> images;
  lwv::Image box;
};

Rendered renderGallery(const Bundle& bundle, GalleryMethod method) {
  PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  RendererSession renderer(host, "cpu", bundle);
  renderer.setView(lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 30, 20, 1, false), {64, 48}, {});
  Rendered out;
  out.candidates = firstIteration(method, bundle.volume.view(), renderer).candidates;
  out.box = boxSilhouette(renderer);
  for (const auto& c : out.candidates) {
    renderer.setTables(tableFrom(specOf(c), bundle.branches.size()));
    out.images.push_back(renderer.render());
  }
  return out;
}

// The candidate's one revealed bump.
std::size_t revealedBump(const std::vector<GalleryBump>& candidate) {
  std::size_t found = candidate.size();
  for (std::size_t k = 0; k < candidate.size(); ++k)
    if (candidate[k].height == kRevealHeight) found = found == candidate.size() ? k : candidate.size() + 1;
  return found;
}

// The bump whose colour points the way of the colour at the image's centre (3 × 3 pixels), where
// the ray through the shells' centre meets each shell.
std::size_t dominantBump(const lwv::Image& image, const std::vector<GalleryBump>& bumps) {
  std::array<double, 3> mean{};
  for (std::uint32_t y = image.height / 2 - 1; y <= image.height / 2 + 1; ++y)
    for (std::uint32_t x = image.width / 2 - 1; x <= image.width / 2 + 1; ++x)
      for (std::size_t c = 0; c < 3; ++c) mean[c] += image.pixel(x, y)[c];
  std::size_t best = 0;
  double bestCos = -2;
  for (std::size_t k = 0; k < bumps.size(); ++k) {
    if (bumps[k].background) continue;
    const auto& col = bumps[k].color;
    const double dot = mean[0] * col[0] + mean[1] * col[1] + mean[2] * col[2];
    const double cosine = dot / (std::hypot(mean[0], mean[1], mean[2]) * std::hypot(col[0], col[1], col[2]) + 1e-12);
    if (cosine > bestCos) bestCos = cosine, best = k;
  }
  return best;
}

lwv::kernel::Bundle bundleOf(lwv::test::FeatureScene scene) {
  return makeBundle(std::move(scene.volume), "scene", {4, 0.0, topology::Measure::Persistence});
}

}  // namespace

TEST(Gallery, OpacityPerVoxelAccumulatesTheHeightThroughTheThickness) {
  EXPECT_DOUBLE_EQ(opacityPerVoxel(0.3, 1), 0.3) << "thickness 1: the VPT paper's opacity";
  EXPECT_NEAR(1 - std::pow(1 - opacityPerVoxel(0.9, 8), 8), 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(opacityPerVoxel(1, 8), 1.0);
  EXPECT_DOUBLE_EQ(opacityPerVoxel(0, 8), 0.0);
  const auto colors = distinctColors(9);
  for (std::size_t i = 0; i < colors.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(colors[i], colors[j]);
}

TEST(Gallery, TheBorderFindsTheBackgroundAndThicknessIsTheMaterialsPathLength) {
  const auto shells = lwv::test::nestedShellsOf(8);
  const auto background = borderBackground(shells.volume.view());
  ASSERT_TRUE(background.found);
  EXPECT_LT(background.hi, 0.02) << "the noise at 0..2";
  const auto bumps = materialBumps(shells.volume.view());
  ASSERT_EQ(bumps.size(), 8u) << "the background and seven shells";
  EXPECT_TRUE(bumps[0].background);
  EXPECT_DOUBLE_EQ(bumps[0].height, 0.0) << "the background starts transparent";
  for (std::size_t k = 1; k < 8; ++k) {
    EXPECT_FALSE(bumps[k].background);
    EXPECT_NEAR(bumps[k].center, static_cast<double>(k) / 7, 1.0 / 256) << "normalized over 0..240";
    EXPECT_GT(bumps[k].thickness, 1.2) << "a shell 22/7 voxels thick";
    EXPECT_LT(bumps[k].thickness, 5.0);
  }
}

// Issue 22 (survivors of the mutation sample): thickness as 2 · volume / surface counted by hand.
// A 4³ cube in an 8³ box: 64 voxels, 6 · 16 = 96 faces against the rest, so 4/3; the rest: 448
// voxels over the same 96 faces, 9.33, clamped to the box's side of 8. Fails when a voxel or a
// face is miscounted along any axis.
TEST(Gallery, ThicknessIsTwiceTheVoxelsOverTheFacesOfACubeCountedByHand) {
  std::vector<double> v(512, 0.0);
  for (std::uint32_t z = 2; z < 6; ++z)
    for (std::uint32_t y = 2; y < 6; ++y)
      for (std::uint32_t x = 2; x < 6; ++x) v[lwv::voxelIndex({8, 8, 8}, x, y, z)] = 255;
  const Volume cube = makeVolume({8, 8, 8}, lwv::ScalarType::UInt8, v);
  const auto t = materialThickness(cube.view(), {0.0, 1.0}, GalleryOptions{}.bumpWidth);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[1], 2.0 * 64 / 96, 1e-12) << "the cube";
  EXPECT_NEAR(t[0], 8.0, 1e-12) << "the rest, clamped to the longest side";
  // Stretched along y (4 × 6 × 4 in 8 × 10 × 8): 96 voxels, faces 2·24 + 2·16 + 2·24 = 128.
  std::vector<double> w(640, 0.0);
  for (std::uint32_t z = 2; z < 6; ++z)
    for (std::uint32_t y = 2; y < 8; ++y)
      for (std::uint32_t x = 2; x < 6; ++x) w[lwv::voxelIndex({8, 10, 8}, x, y, z)] = 255;
  const Volume brick = makeVolume({8, 10, 8}, lwv::ScalarType::UInt8, w);
  EXPECT_NEAR(materialThickness(brick.view(), {0.0, 1.0}, GalleryOptions{}.bumpWidth)[1], 2.0 * 96 / 128, 1e-12);
}

// Issue 22 (survivors): the materials take the distinct colours in order, the first for the
// lowest material that is not the background, and the background a grey that is a colour (every
// component in [0, 1], all three equal).
TEST(Gallery, MaterialsTakeTheDistinctColoursInOrderAndTheBackgroundAGrey) {
  const auto shells = lwv::test::nestedShellsOf(8);
  const auto bumps = materialBumps(shells.volume.view());
  ASSERT_EQ(bumps.size(), 8u);
  const auto colours = distinctColors(bumps.size());
  ASSERT_TRUE(bumps[0].background);
  for (float c : bumps[0].color) EXPECT_TRUE(c >= 0.f && c <= 1.f) << c;
  EXPECT_EQ(bumps[0].color[0], bumps[0].color[1]);
  EXPECT_EQ(bumps[0].color[1], bumps[0].color[2]);
  for (std::size_t k = 1; k < bumps.size(); ++k) EXPECT_EQ(bumps[k].color, colours[k - 1]) << "material " << k;
}

// Issue 22 (survivor): the reveal gallery previews at half size and a coarse step, then gives the
// renderer back its own settings and view, as the progressive rendering does.
TEST(Gallery, TheRevealGalleryGivesTheRendererItsSettingsBack) {
  PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  const Bundle bundle = bundleOf(lwv::test::nestedShellsOf(8));
  RendererSession renderer(host, "cpu", bundle);
  lwv::RenderSettings mine;
  mine.step = 0.3, mine.imageScale = 1.0;
  renderer.setView(lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 30, 20, 1, false), {64, 48}, mine);
  const auto before = renderer.camera();
  ASSERT_GT(firstIteration(GalleryMethod::Reveal, bundle.volume.view(), renderer).candidates.size(), 6u - 1);
  EXPECT_EQ(renderer.settings().step, 0.3);
  EXPECT_EQ(renderer.settings().imageScale, 1.0);
  EXPECT_EQ(renderer.camera().azimuth, before.azimuth);
  EXPECT_EQ(renderer.viewport().width, 64u);
}

TEST(Gallery, VptLeavesNestedShellsAlikeTheRevealGalleryGivesSixDistinctShells) {
  const Bundle bundle = bundleOf(lwv::test::nestedShellsOf(8));
  const auto vpt = renderGallery(bundle, GalleryMethod::Vpt);
  EXPECT_LT(distinctImages(vpt.images), 6u) << "the defect issue 26 quotes: the outer shell opaque in all of them";
  const auto reveal = renderGallery(bundle, GalleryMethod::Reveal);
  ASSERT_EQ(reveal.candidates.size(), 6u);
  EXPECT_EQ(distinctImages(reveal.images), 6u);
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < 6; ++i) {
    const std::size_t revealed = revealedBump(reveal.candidates[i]);
    ASSERT_LT(revealed, reveal.candidates[i].size()) << "candidate " << i << " reveals one shell";
    EXPECT_EQ(dominantBump(reveal.images[i], reveal.candidates[i]), revealed) << "candidate " << i << " shows the shell it reveals";
    EXPECT_EQ(contentOf(reveal.images[i], reveal.box), ImageContent::Structure) << "candidate " << i;
    shown.push_back(revealed);
  }
  std::sort(shown.begin(), shown.end());
  EXPECT_EQ(std::unique(shown.begin(), shown.end()), shown.end()) << "six different shells";
}

TEST(Gallery, ADominantBackgroundGivesNoFlatBox) {
  const Bundle bundle = bundleOf(lwv::test::saturatedTubeTreeWithBall(1, {48, 48, 32}, 2.0, 5.0, 20));
  const auto vpt = renderGallery(bundle, GalleryMethod::Vpt);
  EXPECT_GE(std::count_if(vpt.images.begin(), vpt.images.end(), [&](const auto& im) { return contentOf(im, vpt.box) == ImageContent::Flat; }), 1)
      << "the defect: the VPT gallery's background bump fills the box";
  const auto reveal = renderGallery(bundle, GalleryMethod::Reveal);
  ASSERT_FALSE(reveal.candidates.empty());
  for (std::size_t i = 0; i < reveal.images.size(); ++i) {
    EXPECT_NE(contentOf(reveal.images[i], reveal.box), ImageContent::Flat) << "candidate " << i;
    EXPECT_NE(contentOf(reveal.images[i], reveal.box), ImageContent::Empty) << "candidate " << i;
  }
  EXPECT_EQ(distinctImages(reveal.images), reveal.images.size());
}

TEST(Gallery, ContentTellsEmptyFlatAndStructure) {
  lwv::Image empty(40, 30), box(40, 30), ramp(40, 30);
  for (std::uint32_t y = 5; y < 25; ++y)
    for (std::uint32_t x = 5; x < 35; ++x) {
      float* b = box.pixel(x, y);
      b[0] = b[1] = b[2] = x < 20 ? 0.5f : 0.3f, b[3] = 1;
      float* r = ramp.pixel(x, y);
      r[0] = r[1] = r[2] = static_cast<float>(x) / 40.f, r[3] = 1;
    }
  EXPECT_EQ(contentOf(empty, box), ImageContent::Empty);
  EXPECT_EQ(contentOf(box, box), ImageContent::Flat) << "two faces of a box";
  EXPECT_EQ(contentOf(box, lwv::Image{}), ImageContent::Flat) << "the box unknown";
  EXPECT_EQ(contentOf(ramp, box), ImageContent::Structure);
  lwv::Image disc(40, 30);  // one flat colour, but a shape inside the box: structure
  for (std::uint32_t y = 0; y < 30; ++y)
    for (std::uint32_t x = 0; x < 40; ++x)
      if ((x - 20.0) * (x - 20.0) + (y - 15.0) * (y - 15.0) < 64) disc.pixel(x, y)[0] = disc.pixel(x, y)[3] = 1;
  EXPECT_EQ(contentOf(disc, box), ImageContent::Structure);
  // Issue 22 (survivor): faces at the ends of the grey scale, black and white, are faces too (the
  // fullest levels' neighbours stop at the scale's ends).
  lwv::Image blackAndWhite(40, 30);
  for (std::uint32_t y = 5; y < 25; ++y)
    for (std::uint32_t x = 5; x < 35; ++x) {
      float* b = blackAndWhite.pixel(x, y);
      b[0] = b[1] = b[2] = x < 20 ? 0.f : 1.f, b[3] = 1;
    }
  EXPECT_EQ(contentOf(blackAndWhite, box), ImageContent::Flat) << "a black face and a white one";
}
