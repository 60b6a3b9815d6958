// The design gallery: histogram peaks, bump transfer functions, candidates, progressive stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "blob_scenes.hpp"
#include "gallery/design_gallery.hpp"
#include "plugins/plugin_host.hpp"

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
