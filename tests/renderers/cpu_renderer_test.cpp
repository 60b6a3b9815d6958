// The CPU reference renderer, loaded as a plugin, on scenes with known answers.
#include <algorithm>
#include <cmath>
#include <set>

#include "renderer_fixture.hpp"

using namespace lwv::test;

namespace {

class CpuRenderer : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR});
    renderer_ = host_.create<lwv::PluginKind::Renderer>("cpu");
  }

  lwv::Image render(const SceneData& s, const lwv::TransferFunctionTable& t, const lwv::Camera& c, lwv::Viewport vp,
                    lwv::RenderSettings settings, lwv::RenderStats* stats = nullptr) {
    renderer_->setScene(s.scene());
    renderer_->updateTransferFunctions(t, {});
    renderer_->setView(c, vp, settings);
    return renderer_->render(stats);
  }

  static lwv::RenderSettings unshaded() {
    lwv::RenderSettings s;
    s.shading = false;
    s.earlyTermination = 2.0;
    return s;
  }

  lwv::kernel::PluginHost host_;
  std::shared_ptr<lwv::Renderer> renderer_;
};

const float* centre(const lwv::Image& image) { return image.pixel(image.width / 2, image.height / 2); }

}  // namespace

TEST_F(CpuRenderer, HomogeneousRayGivesTheExactOpacityForAnyStep) {
  const SceneData s = makeScene({9, 9, 17}, [](double, double, double) { return 1.0; });
  const float a = 0.05f;
  const double expected = 1.0 - std::pow(1.0 - a, 16.0);  // N − 1 = 16 voxel units along z
  for (double step : {0.01, 0.1, 0.3, 0.5, 1.0, 2.0, 3.7, 8.0}) {
    lwv::RenderSettings st = unshaded();
    st.step = step;
    const auto image = render(s, constantTable(1, {1, 1, 1, a}), orthoFront(s.volume), {33, 33}, st);
    EXPECT_NEAR(centre(image)[3], expected, 2e-5) << "step " << step;
    st.referenceQuality = true;
    const auto reference = render(s, constantTable(1, {1, 1, 1, a}), orthoFront(s.volume), {33, 33}, st);
    EXPECT_NEAR(centre(reference)[3], expected, 1e-7) << "reference, step " << step;
    // Shaded with precomputed gradients (the packed voxels and the step-corrected tables): the
    // gradient is zero, so the ray is unshaded and its opacity the same.
    st.referenceQuality = false;
    st.shading = true;
    st.gradientMode = lwv::GradientMode::Precomputed;
    const auto packed = render(s, constantTable(1, {1, 1, 1, a}), orthoFront(s.volume), {33, 33}, st);
    EXPECT_NEAR(centre(packed)[3], expected, 2e-5) << "precomputed gradients, step " << step;
  }
}

TEST_F(CpuRenderer, PrecomputedGradientsStayWithinTheirQuantizationOfTheReference) {
  // A smooth ball: every sample is shaded. The interactive precomputed path keeps scalars and
  // gradients in 16 bits; the reference keeps float gradients and marches in double.
  const SceneData s = makeScene({40, 36, 32}, [](double x, double y, double z) {
    return std::exp(-((x - 19) * (x - 19) + (y - 17) * (y - 17) + (z - 15) * (z - 15)) / 90.0);
  });
  lwv::TransferFunctionTable t(1, 256);
  for (std::size_t b = 0; b < 256; ++b) t.at(0, b) = {0.9f, 0.6f, 0.3f, static_cast<float>(b) / 700.f};
  const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 35, 25, 1.1, false);
  lwv::RenderSettings st;
  st.gradientMode = lwv::GradientMode::Precomputed;
  st.earlyTermination = 2.0;
  st.emptySpaceSkipping = false;
  const auto interactive = render(s, t, camera, {80, 64}, st);
  st.referenceQuality = true;
  const auto reference = render(s, t, camera, {80, 64}, st);
  EXPECT_GT(centre(reference)[3], 0.3f);
  EXPECT_LT(maxAbsDifference(interactive, reference), 2e-4) << "quantization and float rounding only";
  st.referenceQuality = false;
  st.gradientMode = lwv::GradientMode::OnTheFly;
  const auto onTheFly = render(s, t, camera, {80, 64}, st);
  EXPECT_GT(maxAbsDifference(onTheFly, interactive), 10 * maxAbsDifference(interactive, reference))
      << "the gradient mode, not the quantization, is what changes the image";
}

TEST_F(CpuRenderer, AnisotropicSpacingAndThinVolumesCountVoxelsOfTheSmallestSpacing) {
  const float a = 0.1f;
  const SceneData tall = makeScene({9, 9, 5}, [](double, double, double) { return 1.0; }, {1, 1, 2.5});
  auto image = render(tall, constantTable(1, {1, 0, 0, a}), orthoFront(tall.volume), {21, 21}, unshaded());
  EXPECT_NEAR(centre(image)[3], 1.0 - std::pow(1.0 - a, 4 * 2.5), 2e-5);
  const SceneData slice = makeScene({9, 9, 1}, [](double, double, double) { return 1.0; });
  image = render(slice, constantTable(1, {1, 0, 0, a}), orthoFront(slice.volume), {21, 21}, unshaded());
  EXPECT_NEAR(centre(image)[3], a, 2e-5) << "a one-voxel slice is one voxel thick";
  const SceneData line = makeScene({1, 1, 6}, [](double, double, double) { return 1.0; });
  image = render(line, constantTable(1, {1, 0, 0, a}), lwv::framingCamera({1, 1, 6}, {1, 1, 1}, 90, 0, 1, true), {5, 5},
                 unshaded());
  EXPECT_TRUE(allFinite(image));
}

TEST_F(CpuRenderer, OpacityExtremesAndAnAllZeroTable) {
  const SceneData s = makeScene({8, 8, 8}, [](double x, double, double) { return x; });
  auto image = render(s, constantTable(1, {0.2f, 0.4f, 0.6f, 0.f}), orthoFront(s.volume), {16, 16}, {});
  for (float c : image.rgba) EXPECT_EQ(c, 0.f);
  image = render(s, constantTable(1, {0.2f, 0.4f, 0.6f, 1.f}), orthoFront(s.volume), {16, 16}, unshaded());
  EXPECT_FLOAT_EQ(centre(image)[3], 1.f);
  EXPECT_NEAR(centre(image)[0], 0.2f, 1e-6);
  EXPECT_NEAR(centre(image)[2], 0.6f, 1e-6);
  image = render(s, lwv::TransferFunctionTable(1, 256), orthoFront(s.volume), {16, 16}, {});
  for (float c : image.rgba) EXPECT_EQ(c, 0.f);
}

TEST_F(CpuRenderer, ConstantVolumeWithShadingHasNoNaN) {
  const SceneData s = makeScene({6, 6, 6}, [](double, double, double) { return 3.0; });
  const auto image = render(s, constantTable(1, {1, 1, 1, 0.3f}), lwv::framingCamera(s.volume.dims, s.volume.spacing, 30, 20, 1, false),
                            {40, 30}, {});
  EXPECT_TRUE(allFinite(image));
  EXPECT_GT(centre(image)[3], 0.5f);
}

TEST_F(CpuRenderer, CamerasInsideTheVolumeAndTinyOrHugeImagesStayFinite) {
  const SceneData s = makeScene({12, 10, 8}, [](double x, double y, double z) { return std::sin(x) + std::cos(y * z); });
  const auto table = constantTable(1, {0.9f, 0.5f, 0.2f, 0.2f});
  for (double zoom : {1.0, 4.0, 50.0}) {
    auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 10, -5, zoom, false);
    EXPECT_TRUE(allFinite(render(s, table, camera, {64, 48}, {}))) << "zoom " << zoom;
  }
  auto inside = lwv::framingCamera(s.volume.dims, s.volume.spacing, 0, 0, 1, false);
  inside.distance = 0.5;  // the eye inside the box
  const auto image = render(s, table, inside, {32, 32}, {});
  EXPECT_TRUE(allFinite(image));
  EXPECT_GT(centre(image)[3], 0.f);
  const auto one = render(s, table, orthoFront(s.volume), {1, 1}, {});
  EXPECT_TRUE(allFinite(one));
  EXPECT_GT(one.rgba[3], 0.f);
}

TEST_F(CpuRenderer, AHugeImageRendersWithoutTrouble) {
  const SceneData s = makeScene({3, 3, 3}, [](double x, double, double) { return x; });
  lwv::RenderSettings st;
  st.step = 8;
  const auto image = render(s, constantTable(1, {1, 1, 1, 0.5f}), orthoFront(s.volume), {8192, 8192}, st);
  ASSERT_EQ(image.rgba.size(), 4u * 8192 * 8192);
  EXPECT_TRUE(allFinite(image));
  EXPECT_GT(centre(image)[3], 0.f);
}

TEST_F(CpuRenderer, ImagesAreBitIdenticalWhateverTheThreadCountAndSkipping) {
  const SceneData s = makeScene({20, 18, 16}, [](double x, double y, double z) {
    return std::exp(-((x - 8) * (x - 8) + (y - 9) * (y - 9) + (z - 7) * (z - 7)) / 20.0);
  });
  lwv::TransferFunctionTable t(1, 256);
  for (std::size_t b = 128; b < 256; ++b) t.at(0, b) = {1.f, 0.6f, 0.3f, 0.3f};  // lower half transparent
  const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 35, 25, 1.2, false);
  lwv::RenderSettings one;
  one.threads = 1;
  one.emptySpaceSkipping = false;
  lwv::RenderStats stats1, stats2;
  const auto a = render(s, t, camera, {97, 61}, one, &stats1);
  lwv::RenderSettings two = one;
  two.threads = 2;
  two.emptySpaceSkipping = true;
  const auto b = render(s, t, camera, {97, 61}, two, &stats2);
  EXPECT_TRUE(a.rgba == b.rgba) << "max diff " << maxAbsDifference(a, b);
  EXPECT_LT(stats2.samples, stats1.samples) << "skipping samples less";
  two.threads = 7;
  EXPECT_TRUE(render(s, t, camera, {97, 61}, two).rgba == a.rgba);
}

TEST_F(CpuRenderer, EarlyTerminationAndImageScaleTradeAccuracyForSamples) {
  const SceneData s = makeScene({24, 24, 24}, [](double x, double y, double z) { return std::sin(0.3 * x) * std::cos(0.2 * y) + 0.01 * z; });
  const auto t = constantTable(1, {0.8f, 0.7f, 0.6f, 0.4f});
  const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 20, 10, 1, false);
  lwv::RenderSettings full;
  full.earlyTermination = 2.0;
  lwv::RenderStats fs, es;
  const auto reference = render(s, t, camera, {64, 64}, full, &fs);
  lwv::RenderSettings ert = full;
  ert.earlyTermination = 0.95;
  const auto early = render(s, t, camera, {64, 64}, ert, &es);
  EXPECT_LT(es.samples, fs.samples);
  EXPECT_LT(maxAbsDifference(reference, early), 0.06);
  lwv::RenderSettings half = full;
  half.imageScale = 0.5;
  const auto coarse = render(s, t, camera, {64, 64}, half);
  EXPECT_EQ(coarse.width, 64u);
  EXPECT_TRUE(allFinite(coarse));
}

TEST_F(CpuRenderer, LocalTablesColourEachBranchAndStylesHideOrGhostIt) {
  // Three blobs of the same density, each its own branch: no global TF could tell them apart.
  const auto blob = [](double x, double y, double z) {
    double f = 0;
    for (double cx : {6.0, 16.0, 26.0}) f = std::max(f, std::exp(-((x - cx) * (x - cx) + (y - 6) * (y - 6) + (z - 6) * (z - 6)) / 6.0));
    return f;
  };
  const SceneData s = makeScene({33, 13, 13}, blob, {1, 1, 1}, [](double x, double, double) {
    return static_cast<lwv::BranchId>(x < 11 ? 1 : (x < 21 ? 2 : 3));
  });
  lwv::TransferFunctionTable t(4, 256);
  const lwv::Rgba colours[4] = {{0, 0, 0, 0}, {1, 0, 0, 0.5f}, {0, 1, 0, 0.5f}, {0, 0, 1, 0.5f}};
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t b = 128; b < 256; ++b) t.at(r, b) = colours[r];
  const lwv::Viewport vp{99, 39};
  const auto camera = orthoFitWidth(s.volume, vp);
  auto pixelAt = [&](const lwv::Image& img, double x) { return img.pixel(columnOf(s.volume, vp, x), 19); };
  const auto image = render(s, t, camera, vp, unshaded());
  EXPECT_GT(pixelAt(image, 6)[0], 0.3f);
  EXPECT_LT(pixelAt(image, 6)[1], 0.01f);
  EXPECT_GT(pixelAt(image, 16)[1], 0.3f);
  EXPECT_GT(pixelAt(image, 26)[2], 0.3f);
  // Row-wise update: only branch 2 changes.
  t.style(2).hidden = true;
  renderer_->updateTransferFunctions(t, {2});
  const auto hidden = renderer_->render(nullptr);
  EXPECT_EQ(pixelAt(hidden, 16)[3], 0.f);
  EXPECT_EQ(pixelAt(hidden, 6)[0], pixelAt(image, 6)[0]);
  t.style(2).hidden = false;
  t.style(2).ghost = 1.f;
  renderer_->updateTransferFunctions(t, {2});
  const auto ghost = renderer_->render(nullptr);
  EXPECT_GT(pixelAt(ghost, 16)[3], 0.f);
  EXPECT_LT(pixelAt(ghost, 16)[3], 0.5f * pixelAt(image, 16)[3]);
}

TEST_F(CpuRenderer, ClassifiedLabelsBlendAcrossABranchBoundary) {
  const SceneData s = makeScene({16, 8, 8}, [](double, double, double) { return 1.0; }, {1, 1, 1},
                                [](double x, double, double) { return static_cast<lwv::BranchId>(x < 7.5 ? 0 : 1); });
  lwv::TransferFunctionTable t(2, 256);
  for (std::size_t b = 0; b < 256; ++b) {
    t.at(0, b) = {1, 0, 0, 0.3f};
    t.at(1, b) = {0, 0, 1, 0.3f};
  }
  lwv::RenderSettings st = unshaded();
  std::set<int> nearestReds, classifiedReds;
  for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified}) {
    st.labelMode = mode;
    const lwv::Viewport vp{151, 11};
    const auto image = render(s, t, orthoFitWidth(s.volume, vp), vp, st);
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, 5);
      if (p[3] <= 0) continue;
      const int red = static_cast<int>(std::lround(100 * p[0] / (p[0] + p[2])));
      (mode == lwv::LabelMode::Nearest ? nearestReds : classifiedReds).insert(red);
    }
  }
  EXPECT_EQ(nearestReds, (std::set<int>{0, 100})) << "nearest: a hard edge";
  EXPECT_GT(classifiedReds.size(), 4u) << "classified: a gradual blend";
}

// Issue 22: every other rendered volume has spacing 1, where a voxel of the smallest spacing and
// a world unit are the same length. Opacity is per voxel of the smallest spacing (CLI.md), so a
// box of spacing 2 or 0.5 is as opaque as one of spacing 1 with the same voxel count, and a z
// spacing 2.5 times the smallest makes the path 2.5 times as long. Fails when the correction
// counts world units (or voxels of the largest spacing).
TEST_F(CpuRenderer, OpacityCorrectionCountsVoxelsOfTheSmallestSpacingWhenItIsNotOne) {
  const float a = 0.1f;
  const struct {
    std::array<double, 3> spacing;
    double voxels;  // along z: (5 − 1) × spacing z / smallest spacing
  } cases[] = {{{2, 2, 2}, 4}, {{0.5, 0.5, 0.5}, 4}, {{2, 2, 5}, 10}, {{3, 2, 4}, 8}};
  for (const auto& c : cases) {
    const SceneData s = makeScene({9, 9, 5}, [](double, double, double) { return 1.0; }, c.spacing);
    for (double step : {0.5, 1.3}) {
      lwv::RenderSettings st = unshaded();
      st.step = step;
      const auto image = render(s, constantTable(1, {1, 0, 0, a}), orthoFront(s.volume), {21, 21}, st);
      EXPECT_NEAR(centre(image)[3], 1.0 - std::pow(1.0 - a, c.voxels), 2e-5)
          << "spacing " << c.spacing[0] << "," << c.spacing[1] << "," << c.spacing[2] << " step " << step;
      st.referenceQuality = true;
      const auto reference = render(s, constantTable(1, {1, 0, 0, a}), orthoFront(s.volume), {21, 21}, st);
      EXPECT_NEAR(centre(reference)[3], 1.0 - std::pow(1.0 - a, c.voxels), 1e-6) << "reference";
    }
  }
}

// Issue 22: a nearest label is the label of the nearest voxel centre, so a boundary between
// voxels 7 and 8 shows at x = 7.5, across the image and along the ray alike. Across: with the
// box's x extent fitted to 160 columns, column 79 sees x = 7.45 (branch 0, red) and column 80
// x = 7.55 (branch 1, blue). Along: a ray down z through labels split at z = 7.5 crosses 7.5
// voxels of each branch, which gives its colour in closed form. Fails when the label is rounded
// down (the boundary moves to x = 8) or taken from the wrong corner.
TEST_F(CpuRenderer, NearestLabelsSwitchHalfwayBetweenVoxelCentres) {
  lwv::TransferFunctionTable t(2, 256);
  const float a = 0.2f;
  for (std::size_t b = 0; b < 256; ++b) {
    t.at(0, b) = {1, 0, 0, a};
    t.at(1, b) = {0, 0, 1, a};
  }
  const auto one = [](double, double, double) { return 1.0; };
  const SceneData across = makeScene({16, 8, 8}, one, {1, 1, 1}, [](double x, double, double) {
    return static_cast<lwv::BranchId>(x < 7.5 ? 0 : 1);
  });
  const lwv::Viewport vp{160, 11};
  const auto image = render(across, t, orthoFitWidth(across.volume, vp), vp, unshaded());
  for (std::uint32_t x = 0; x < vp.width; ++x) {
    const float* p = image.pixel(x, 5);
    ASSERT_GT(p[3], 0.f) << x;
    const bool red = p[0] > 0 && p[2] == 0, blue = p[2] > 0 && p[0] == 0;
    EXPECT_TRUE(x <= 79 ? red : blue) << "column " << x << " sees branch " << (x <= 79 ? 0 : 1);
  }
  // Along z: the camera looks down −z, so the ray meets z = 15 … 7.5 (branch 1) first.
  const SceneData along = makeScene({8, 8, 16}, one, {1, 1, 1}, [](double, double, double z) {
    return static_cast<lwv::BranchId>(z < 7.5 ? 0 : 1);
  });
  const double front = 1.0 - std::pow(1.0 - a, 7.5);
  for (double step : {0.5, 0.25}) {
    lwv::RenderSettings st = unshaded();
    st.step = step;
    const auto down = render(along, t, orthoFront(along.volume), {21, 21}, st);
    EXPECT_NEAR(centre(down)[2], front, 2e-5) << "blue: the first 7.5 voxels, step " << step;
    EXPECT_NEAR(centre(down)[0], (1.0 - front) * front, 2e-5) << "red: the last 7.5 behind them, step " << step;
  }
}

// Issue 22: classified labels interpolate the corners' colours weighted by their opacity
// (premultiplied, Weber et al.), so a transparent branch lends no colour to its neighbour's edge:
// red fades out across the boundary and never turns purple. The opacity there lies between two
// exact readings of "interpolate, then correct for the step": correcting the interpolated
// opacity (the lower bound) and interpolating the step-corrected ones (the upper: for a step
// Δ < 1, 1 − (1 − α)^Δ is convex in α and 0 at 0, so its weighted value is the larger).
// Fails when the colours are interpolated unweighted.
TEST_F(CpuRenderer, ClassifiedLabelsInterpolatePremultipliedSoATransparentBranchLendsNoColour) {
  const SceneData s = makeScene({16, 8, 8}, [](double, double, double) { return 1.0; }, {1, 1, 1},
                                [](double x, double, double) { return static_cast<lwv::BranchId>(x < 7.5 ? 0 : 1); });
  lwv::TransferFunctionTable t(2, 256);
  const double a = 0.3;
  for (std::size_t b = 0; b < 256; ++b) {
    t.at(0, b) = {1, 0, 0, static_cast<float>(a)};
    t.at(1, b) = {0, 0, 1, 0};
  }
  lwv::RenderSettings st = unshaded();
  st.labelMode = lwv::LabelMode::Classified;
  st.step = 0.5;
  const lwv::Viewport vp{160, 11};
  const auto image = render(s, t, orthoFitWidth(s.volume, vp), vp, st);
  int fading = 0;
  for (std::uint32_t col = 0; col < vp.width; ++col) {
    const float* p = image.pixel(col, 5);
    const double x = (col + 0.5) / vp.width * 15.0, w = std::clamp(8.0 - x, 0.0, 1.0);  // branch 0's weight
    if (p[3] > 0) {
      EXPECT_EQ(p[2], 0.f) << "column " << col << ": no blue from a transparent branch";
      EXPECT_NEAR(p[0], p[3], 1e-6) << "column " << col << ": pure red, premultiplied";
    }
    // The bounds at the weight ± 0.01: a column's ray lies within a tenth of a pixel of x.
    const double wLow = std::max(0.0, w - 0.01), wHigh = std::min(1.0, w + 0.01);
    const double lower = 1.0 - std::pow(1.0 - wLow * a, 7.0);
    const double upper = 1.0 - std::pow(1.0 - wHigh * (1.0 - std::sqrt(1.0 - a)), 14.0);  // 14 steps of 0.5 through 7 voxels
    EXPECT_GE(p[3], lower - 2e-5) << "column " << col;
    EXPECT_LE(p[3], upper + 2e-5) << "column " << col;
    if (w > 0.05 && w < 0.95) ++fading;
  }
  EXPECT_GE(fading, 8) << "the fade spans the cell between voxels 7 and 8";
}

// Issue 22 (survivors of the mutation sample): empty-space skipping may change the samples taken,
// never the image. Small blobs in bricks of different x, y and z index (8³ bricks; the scene is
// longer in y than in z, so that a brick looked up with two indices swapped is another, often
// empty one), seen from several sides: bit-identical with and without skipping, with fewer samples.
TEST_F(CpuRenderer, SkippingNeverChangesTheImageWhereverTheOccupiedBricksLie) {
  const SceneData s = makeScene({41, 57, 33}, [](double x, double y, double z) {
    double f = 0;
    for (const auto& c : {std::array<double, 3>{5, 50, 6}, {35, 10, 28}, {20, 30, 15}, {9, 17, 25}})
      f = std::max(f, std::exp(-((x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2])) / 6.0));
    return f;
  });
  lwv::TransferFunctionTable t(1, 256);
  for (std::size_t b = 100; b < 256; ++b) t.at(0, b) = {1.f, 0.6f, 0.3f, 0.4f};  // the blobs' cores only
  for (bool ortho : {false, true})
    for (const auto& [azimuth, elevation] : {std::pair{0.0, 0.0}, {35.0, 25.0}, {120.0, -40.0}, {250.0, 60.0}, {90.0, 0.0}}) {
      const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, azimuth, elevation, 1.0, ortho);
      lwv::RenderSettings st;
      st.emptySpaceSkipping = false;
      lwv::RenderStats full, skipped;
      const auto a = render(s, t, camera, {64, 64}, st, &full);
      st.emptySpaceSkipping = true;
      const auto b = render(s, t, camera, {64, 64}, st, &skipped);
      EXPECT_TRUE(a.rgba == b.rgba) << azimuth << "/" << elevation << (ortho ? " ortho" : "") << ": max diff " << maxAbsDifference(a, b);
      EXPECT_LT(skipped.samples, full.samples) << azimuth << "/" << elevation;
    }
  // Slabs that rise from 0 to 1 between the first two voxels of y (of z): the cells at the lower
  // faces hold the visible half-voxel, though their own voxels there are 0. A cell's maximum is
  // over all eight corners, so those cells are never skipped; seen from below and from the corner.
  for (int axis : {1, 2}) {
    const SceneData slab = makeScene({12, 12, 12}, [axis](double, double y, double z) { return (axis == 1 ? y : z) >= 1 ? 1.0 : 0.0; });
    lwv::TransferFunctionTable half(1, 256);
    for (std::size_t b = 128; b < 256; ++b) half.at(0, b) = {0.3f, 0.6f, 1.f, 0.5f};
    for (const auto& [azimuth, elevation] : {std::pair{0.0, -80.0}, {180.0, 0.0}, {225.0, -35.0}, {135.0, -35.0}}) {
      const auto camera = lwv::framingCamera(slab.volume.dims, slab.volume.spacing, azimuth, elevation, 1.0, false);
      lwv::RenderSettings st = unshaded();
      st.emptySpaceSkipping = false;
      const auto a = render(slab, half, camera, {64, 64}, st);
      st.emptySpaceSkipping = true;
      const auto b = render(slab, half, camera, {64, 64}, st);
      EXPECT_TRUE(a.rgba == b.rgba) << "slab along " << axis << ", " << azimuth << "/" << elevation << ": max diff " << maxAbsDifference(a, b);
    }
  }
}

// Issue 22 (survivor): where every corner of a cell has the same branch, classified labels are
// nearest labels — the same table, the same silhouette (none), shaded alike. Fails when the
// classified path starts from a silhouette other than zero.
TEST_F(CpuRenderer, ClassifiedLabelsOfOneBranchShadeAsNearestLabelsDo) {
  const SceneData s = lopsidedBlob();
  SceneData labelled = s;
  labelled.labels.assign(s.volume.size(), 0);
  lwv::TransferFunctionTable t(1, 256);
  for (std::size_t b = 0; b < 256; ++b) t.at(0, b) = {0.9f, 0.6f, 0.3f, static_cast<float>(b) / 600.f};
  const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 30, 20, 1.1, false);
  lwv::RenderSettings st;
  st.emptySpaceSkipping = false;
  const auto nearest = render(labelled, t, camera, {64, 48}, st);
  st.labelMode = lwv::LabelMode::Classified;
  const auto classified = render(labelled, t, camera, {64, 48}, st);
  EXPECT_GT(centre(nearest)[3], 0.1f);
  EXPECT_LT(maxAbsDifference(nearest, classified), 1e-5);
}

// Issue 22 (survivor): the background shows through by what the volume leaves, premultiplied by
// its own alpha: outside the box a pixel is the background (0.2, 0.4, 0.6) × 0.8 with alpha 0.8;
// through the box the box's A = 1 − 0.9^8 of colour (1, 0.5, 0.25) and (1 − A) of that. The
// samples reported are those the rays took.
TEST_F(CpuRenderer, TheBackgroundShowsThroughByWhatTheVolumeLeaves) {
  const SceneData s = makeScene({9, 9, 9}, [](double, double, double) { return 1.0; });
  lwv::RenderSettings st = unshaded();
  st.background = {0.2f, 0.4f, 0.6f, 0.8f};
  lwv::RenderStats stats;
  const auto image = render(s, constantTable(1, {1, 0.5f, 0.25f, 0.1f}), orthoFront(s.volume, 0.5), {33, 33}, st, &stats);
  std::uint64_t through = 0;  // rays through the box: 8 voxels at a step of 0.5, 16 samples each
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) through += image.rgba[i] > 0.81f;
  EXPECT_GT(through, 16u);
  EXPECT_EQ(stats.samples, 16 * through) << "the samples the rays took, counted from zero";
  const float* outside = image.pixel(0, 0);
  const float expectedOutside[4] = {0.16f, 0.32f, 0.48f, 0.8f};
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(outside[c], expectedOutside[c], 1e-6) << "channel " << c;
  const double a = 1 - std::pow(0.9, 8), rest = (1 - a) * 0.8;
  const double expectedInside[4] = {a + rest * 0.2, 0.5 * a + rest * 0.4, 0.25 * a + rest * 0.6, a + rest};
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(centre(image)[c], expectedInside[c], 2e-5) << "channel " << c;
}

TEST_F(CpuRenderer, TraceReportsTheImagesSamples) {
  const SceneData s = makeScene({16, 16, 16}, [](double x, double y, double z) { return (x + y + z) / 45.0; }, {1, 1, 1},
                                [](double x, double, double) { return static_cast<lwv::BranchId>(x < 8 ? 0 : 1); });
  lwv::TransferFunctionTable t(2, 256);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t b = 0; b < 256; ++b) t.at(r, b) = {0.5f, 0.5f, 0.5f, static_cast<float>(b) / 600.f};
  const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 25, 15, 1, false);
  for (auto gradient : {lwv::GradientMode::OnTheFly, lwv::GradientMode::Precomputed}) {
  lwv::RenderSettings settings;
  settings.gradientMode = gradient;
  const auto image = render(s, t, camera, {40, 40}, settings);
  const std::vector<lwv::PixelPoint> pixels{{20.5, 20.5}, {10.5, 25.5}, {0.5, 0.5}};
  const auto traces = renderer_->trace(pixels);
  ASSERT_EQ(traces.size(), 3u);
  for (const auto& tr : traces) {
    double visibility = 0, lastDepth = -1;
    std::set<lwv::BranchId> branches;
    for (const auto& sample : tr.samples) {
      EXPECT_GT(sample.depth, lastDepth);
      lastDepth = sample.depth;
      EXPECT_GE(sample.scalar, 0.f);
      EXPECT_LE(sample.scalar, 1.f);
      visibility += sample.visibility;
      branches.insert(sample.branch);
    }
    const float* p = image.pixel(static_cast<std::uint32_t>(tr.pixel.x), static_cast<std::uint32_t>(tr.pixel.y));
    EXPECT_NEAR(visibility, p[3], 1e-5) << "the visibilities add up to the pixel's opacity";
  }
  EXPECT_FALSE(traces[0].samples.empty());
  }
}

TEST(TransferWidget2D, RectanglesAndTrapezoidsWeighWhatTheyContainWithAThinRampOutsideTheirEdges) {
  lwv::TransferWidget2D r;
  r.x0 = 0.2f, r.x1 = 0.4f, r.y0 = 0.1f, r.y1 = 0.5f;
  EXPECT_EQ(lwv::widgetWeight(r, 0.3f, 0.3f), 1.f);
  EXPECT_EQ(lwv::widgetWeight(r, 0.2f, 0.3f), 1.f) << "edges included";
  EXPECT_NEAR(lwv::widgetWeight(r, 0.2f - lwv::kWidgetEdge / 2, 0.3f), 0.5f, 1e-3) << "halfway down the ramp outside";
  EXPECT_EQ(lwv::widgetWeight(r, 0.2f - lwv::kWidgetEdge, 0.3f), 0.f);
  EXPECT_EQ(lwv::widgetWeight(r, 0.41f, 0.3f), 0.f);
  EXPECT_EQ(lwv::widgetWeight(r, 0.3f, 0.55f), 0.f);
  lwv::TransferWidget2D t = r;  // bottom [0.2, 0.4] at y 0.1, top [0.0, 0.6] at y 0.5
  t.shape = lwv::TransferWidget2D::Shape::Trapezoid;
  t.topX0 = 0.0f, t.topX1 = 0.6f;
  EXPECT_EQ(lwv::widgetWeight(t, 0.1f, 0.12f), 0.f) << "narrow at the bottom";
  EXPECT_EQ(lwv::widgetWeight(t, 0.1f, 0.45f), 1.f) << "wider at the top: 0.025 ≤ 0.1";
  EXPECT_EQ(lwv::widgetWeight(t, 0.1f, 0.35f), 1.f) << "at y 0.35 the interval starts at 0.075";
  EXPECT_EQ(lwv::widgetWeight(t, 0.05f, 0.2f), 0.f) << "at y 0.2 it starts at 0.15";
}

TEST_F(CpuRenderer, TwoDimensionalWidgetsClassifyByTheSecondPropertyAndCanBeConfinedToBranches) {
  const SceneData s = threeBlobsWithProperty();
  const lwv::TransferFunctionTable none = constantTable(4, {0, 0, 0, 0});
  const lwv::Viewport vp{99, 39};
  const auto camera = orthoFitWidth(s.volume, vp);
  auto pixelAt = [&](const lwv::Image& img, double x) { return img.pixel(columnOf(s.volume, vp, x), 19); };
  render(s, none, camera, vp, unshaded());
  lwv::TransferFunction2D f;
  lwv::TransferWidget2D red;  // high intensity, property ≈ 50/255: the first third only
  red.x0 = 0.5f, red.x1 = 1.f, red.y0 = 0.1f, red.y1 = 0.3f, red.color = {1, 0, 0}, red.opacity = 0.5f;
  lwv::TransferWidget2D green;  // any property, but confined to branch 3
  green.x0 = 0.5f, green.x1 = 1.f, green.color = {0, 1, 0}, green.opacity = 0.5f, green.branches = {3};
  f.widgets = {red, green};
  renderer_->updateTransferFunction2D(f);
  const auto image = renderer_->render(nullptr);
  EXPECT_GT(pixelAt(image, 6)[0], 0.3f) << "blob 1 is red";
  EXPECT_EQ(pixelAt(image, 16)[3], 0.f) << "blob 2: property 150 is outside the red widget, and green is confined to branch 3";
  EXPECT_GT(pixelAt(image, 26)[1], 0.3f) << "blob 3 is green";
  EXPECT_EQ(pixelAt(image, 26)[0], 0.f);
  // Empty-space skipping knows the widgets: the same image without it.
  lwv::RenderSettings noSkip = unshaded();
  noSkip.emptySpaceSkipping = false;
  renderer_->setView(camera, vp, noSkip);
  EXPECT_TRUE(renderer_->render(nullptr).rgba == image.rgba);
  renderer_->setView(camera, vp, unshaded());
  // The branch's style applies to its widgets: hiding branch 1 hides the red.
  lwv::TransferFunctionTable hidden = none;
  hidden.style(1).hidden = true;
  renderer_->updateTransferFunctions(hidden, {1});
  EXPECT_EQ(pixelAt(renderer_->render(nullptr), 6)[3], 0.f);
  renderer_->updateTransferFunction2D({});
  renderer_->updateTransferFunctions(none, {1});
  EXPECT_EQ(pixelAt(renderer_->render(nullptr), 26)[3], 0.f) << "widgets removed";
  // A scene without a property refuses widgets.
  const SceneData plain = makeScene({5, 5, 5}, [](double, double, double) { return 1.0; });
  render(plain, none, orthoFront(plain.volume), {9, 9}, unshaded());
  EXPECT_THROW(renderer_->updateTransferFunction2D(f), lwv::PluginError);
}

TEST_F(CpuRenderer, AWidgetBlendsWithTheTableByTheSdksRule) {
  // Homogeneous slab, 16 voxels deep: table (1,1,1,0.2) and a widget (1,0,0,0.5) over it give per
  // voxel a = 1 − 0.8·0.5 = 0.6 and colour (0.2·1 + 0.5·(1,0,0)) / 0.7.
  SceneData s = makeScene({9, 9, 17}, [](double, double, double) { return 1.0; });
  s.property.assign(s.volume.size(), 128);
  lwv::RenderSettings reference = unshaded();
  reference.referenceQuality = true;
  render(s, constantTable(1, {1, 1, 1, 0.2f}), orthoFront(s.volume), {33, 33}, reference);
  lwv::TransferWidget2D w;
  w.color = {1, 0, 0}, w.opacity = 0.5f;
  renderer_->updateTransferFunction2D({{w}});
  const auto image = renderer_->render(nullptr);
  const float* c = centre(image);
  EXPECT_NEAR(c[3], 1.0 - std::pow(0.4, 16.0), 1e-6);
  EXPECT_NEAR(c[0] / c[3], 1.0, 1e-5);
  EXPECT_NEAR(c[1] / c[3], 0.2 / 0.7, 1e-5);
}

namespace {

// A square sphere map: `left` where u < 0, `right` where u ≥ 0 (opaque).
lwv::Image halfMap(std::array<float, 3> left, std::array<float, 3> right, std::uint32_t n = 32) {
  lwv::Image m(n, n);
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t i = 0; i < n; ++i) {
      const auto& c = 2.0 * (i + 0.5) / n - 1 < 0 ? left : right;
      float* p = &m.rgba[(static_cast<std::size_t>(j) * n + i) * 4];
      p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 1.f;
    }
  return m;
}

}  // namespace

TEST_F(CpuRenderer, ALitSphereStyleColoursBySurfaceOrientationAndMixesWithPhongBranches) {
  // A ball: normals on its visible face point left on the left, right on the right.
  const SceneData ball = makeScene({33, 33, 33}, [](double x, double y, double z) {
    return std::max(0.0, 1.0 - std::hypot(x - 16, y - 16, z - 16) / 12.0);
  }, {1, 1, 1}, [](double x, double, double) { return static_cast<lwv::BranchId>(x < 16 ? 0 : 1); });
  lwv::TransferFunctionTable t(2, 256);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t b = 20; b < 256; ++b) t.at(r, b) = {1, 1, 1, 1};
  const lwv::Viewport vp{65, 65};
  lwv::RenderSettings shaded;
  render(ball, t, orthoFront(ball.volume), vp, shaded);
  // Branch 0 (the left half) gets a map that is red facing left and green facing right.
  renderer_->updateLitSpheres({halfMap({1, 0, 0}, {0, 1, 0})}, {0, -1});
  const auto image = renderer_->render(nullptr);
  const float* left = image.pixel(20, 32);
  const float* right = image.pixel(44, 32);
  EXPECT_GT(left[0], 0.8f * left[3]) << "left part of the ball faces left: red from the map";
  EXPECT_LT(left[1], 0.05f * left[3]);
  EXPECT_NEAR(right[0], right[1], 1e-4) << "branch 1 keeps Phong shading (white light, grey surface)";
  EXPECT_NEAR(right[1], right[2], 1e-4);
  // The same branch with the map mirrored: orientation, not position, picks the colour.
  renderer_->updateLitSpheres({halfMap({0, 1, 0}, {1, 0, 0})}, {0, -1});
  EXPECT_GT(renderer_->render(nullptr).pixel(20, 32)[1], 0.8f * left[3]);
  // Brightness applies to a styled branch; styles removed restore Phong.
  t.style(0).brightness = 0.5f;
  renderer_->updateTransferFunctions(t, {0});
  EXPECT_NEAR(renderer_->render(nullptr).pixel(20, 32)[1], 0.5f * left[0], 0.02f);
  renderer_->updateLitSpheres({}, {});
  const auto unstyled = renderer_->render(nullptr);
  const float* plain = unstyled.pixel(20, 32);
  EXPECT_NEAR(plain[0], plain[1], 1e-4);
  EXPECT_THROW(renderer_->updateLitSpheres({halfMap({1, 0, 0}, {0, 1, 0})}, {1}), lwv::PluginError) << "map 1 does not exist";
}

TEST_F(CpuRenderer, NewLabelsRenderAsANewSceneWouldAndOpenTheBricksTheyFill) {
  // A split (ABI 1.2 updateLabels) keeps the renderer's values and takes only the labels; the
  // image must be the one of a renderer handed the new scene, bricks that were empty included.
  const SplitScenes s = splitScenes();
  for (const bool classified : {false, true}) {
    lwv::RenderSettings settings;
    settings.labelMode = classified ? lwv::LabelMode::Classified : lwv::LabelMode::Nearest;
    const auto camera = lwv::framingCamera(s.before.volume.dims, s.before.volume.spacing, 25, 15, 1, false);
    auto fresh = host_.create<lwv::PluginKind::Renderer>("cpu");
    fresh->setScene(s.after.scene());
    fresh->updateTransferFunctions(s.table, {});
    fresh->setView(camera, {48, 40}, settings);
    const auto expected = fresh->render(nullptr);
    renderer_->setScene(s.before.scene());
    renderer_->updateTransferFunctions(s.table, {});
    renderer_->setView(camera, {48, 40}, settings);
    const auto empty = renderer_->render(nullptr);
    renderer_->updateLabels(s.after.scene());
    renderer_->updateTransferFunctions(s.table, {});
    const auto updated = renderer_->render(nullptr);
    EXPECT_TRUE(updated.rgba == expected.rgba) << "classified=" << classified << " max diff " << maxAbsDifference(updated, expected);
    EXPECT_GT(maxAbsDifference(updated, empty), 0.1) << "the slab shows";
    renderer_->updateLabels(s.before.scene());  // and back (undo)
    renderer_->updateTransferFunctions(s.table, {});
    EXPECT_TRUE(renderer_->render(nullptr).rgba == empty.rgba);
  }
}

// Camera::roll (ABI 1.3, the view presets): a quarter roll shows the unrolled image turned a
// quarter, through the renderer's own rays — shaded (the headlight turns with the view) and not.
TEST_F(CpuRenderer, ARolledCameraShowsTheViewTurnedAboutItsDirection) {
  const SceneData s = lopsidedBlob();
  const auto table = constantTable(1, {1, 0.6f, 0.2f, 0.08f});
  for (bool ortho : {false, true})
    for (bool shading : {false, true}) {
      lwv::RenderSettings st = unshaded();
      st.shading = shading;
      lwv::Camera camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 25, 15, 1.2, ortho);
      const auto unrolled = render(s, table, camera, {40, 40}, st);
      camera.roll = 90;
      const auto rolled = render(s, table, camera, {40, 40}, st);
      EXPECT_LT(maxAbsDifference(rolled, quarterTurn(unrolled)), 1e-4) << "ortho " << ortho << ", shading " << shading;
      EXPECT_GT(maxAbsDifference(rolled, unrolled), 0.05) << "the scene is lopsided: rolling must show";
      camera.roll = 0;
      EXPECT_EQ(render(s, table, camera, {40, 40}, st).rgba, unrolled.rgba) << "roll 0 is the view of ABI 1.2";
    }
}

// Issue 24: a silhouette is an outline on the feature's contour, not bands across it. A ball of
// one material whose 8-bit values step up by one level every 7 voxels inside (the stair-steps of
// quantised data), with a surface of one voxel's partial volume: with silhouette 1 the rim darkens
// strongly and the inside, where the gradient is only the steps', stays as without.
TEST_F(CpuRenderer, ASilhouetteOutlinesTheContourAndDrawsNoBandsAcrossTheFeature) {
  constexpr double kRadius = 14, kCentre = 19.5;
  const SceneData s = makeScene({40, 40, 40}, [&](double x, double y, double z) {
    const double r = std::sqrt((x - kCentre) * (x - kCentre) + (y - kCentre) * (y - kCentre) + (z - kCentre) * (z - kCentre));
    const double inside = std::clamp(kRadius - r + 0.5, 0.0, 1.0);
    return inside * (180.0 + std::floor(x / 7.0)) / 255.0;
  }, {1, 1, 1}, [](double, double, double) { return lwv::BranchId{1}; });
  lwv::TransferFunctionTable t(2, 256);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t b = 100; b < 256; ++b) t.at(r, b) = {0.9f, 0.9f, 0.9f, 0.08f};
  const lwv::Viewport vp{80, 80};
  const auto camera = orthoFitWidth(s.volume, vp);
  lwv::RenderSettings shaded;
  shaded.earlyTermination = 2.0;
  const auto plain = render(s, t, camera, vp, shaded);
  t.style(1).silhouette = 1.f;
  renderer_->updateTransferFunctions(t, {1});
  const auto outlined = renderer_->render(nullptr);
  const auto luminance = [](const float* p) { return (p[0] + p[1] + p[2]) / 3.f; };
  const double pixelsPerVoxel = vp.width / 39.0, cx = kCentre * pixelsPerVoxel, radius = kRadius * pixelsPerVoxel;
  double insideWorst = 0, rimPlain = 0, rimOutlined = 0;
  int rimPixels = 0;
  for (std::uint32_t y = 0; y < vp.height; ++y)
    for (std::uint32_t x = 0; x < vp.width; ++x) {
      const double r = std::hypot(x + 0.5 - cx, y + 0.5 - cx) / radius;
      const float a = luminance(plain.pixel(x, y)), b = luminance(outlined.pixel(x, y));
      if (r < 0.6) insideWorst = std::max(insideWorst, static_cast<double>(std::abs(a - b)));
      if (r > 0.88 && r < 0.97) rimPlain += a, rimOutlined += b, ++rimPixels;
    }
  ASSERT_GT(rimPixels, 50);
  EXPECT_LE(insideWorst, 0.02) << "no bands across the ball where only the quantisation's steps have a gradient";
  EXPECT_LE(rimOutlined, 0.6 * rimPlain) << "the rim is darkened: " << rimOutlined / rimPixels << " against " << rimPlain / rimPixels;
}

// Traces skip the shading that changes only colours, not the one that changes opacities: a
// silhouette makes the rim more opaque, and a trace's visibilities still add up to the pixel's.
TEST_F(CpuRenderer, TracesCarryTheOpacityThatASilhouetteAdds) {
  constexpr double kRadius = 14, kCentre = 19.5;
  const SceneData s = makeScene({40, 40, 40}, [&](double x, double y, double z) {
    const double r = std::sqrt((x - kCentre) * (x - kCentre) + (y - kCentre) * (y - kCentre) + (z - kCentre) * (z - kCentre));
    return std::clamp(kRadius - r + 0.5, 0.0, 1.0) * 200.0 / 255.0;
  }, {1, 1, 1}, [](double x, double, double) { return static_cast<lwv::BranchId>(x < kCentre ? 0 : 1); });
  lwv::TransferFunctionTable t(2, 256);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t b = 100; b < 256; ++b) t.at(r, b) = {0.9f, 0.9f, 0.9f, 0.05f};
  t.style(1).silhouette = 1.f;  // branch 0 plain (its colour-only shading skipped), branch 1 outlined
  const lwv::Viewport vp{80, 80};
  lwv::RenderSettings shaded;
  shaded.earlyTermination = 2.0;
  const auto image = render(s, t, orthoFitWidth(s.volume, vp), vp, shaded);
  const double pixelsPerVoxel = vp.width / 39.0, cx = kCentre * pixelsPerVoxel, radius = kRadius * pixelsPerVoxel;
  std::vector<lwv::PixelPoint> pixels;
  for (double angle = 0; angle < 6.28; angle += 0.3)  // the rim, both halves, and the middle
    pixels.push_back({std::floor(cx + 0.93 * radius * std::cos(angle)) + 0.5, std::floor(cx + 0.93 * radius * std::sin(angle)) + 0.5});
  pixels.push_back({std::floor(cx - 0.3 * radius) + 0.5, std::floor(cx) + 0.5});
  pixels.push_back({std::floor(cx + 0.3 * radius) + 0.5, std::floor(cx) + 0.5});
  const auto traces = renderer_->trace(pixels);
  t.style(1).silhouette = 0.f;
  renderer_->updateTransferFunctions(t, {1});
  const auto plain = renderer_->render(nullptr);
  double rimGain = 0;
  for (const auto& tr : traces) {
    double visibility = 0;
    for (const auto& sample : tr.samples) visibility += sample.visibility;
    const auto x = static_cast<std::uint32_t>(tr.pixel.x), y = static_cast<std::uint32_t>(tr.pixel.y);
    EXPECT_NEAR(visibility, image.pixel(x, y)[3], 1e-5) << "at " << tr.pixel.x << "," << tr.pixel.y;
    if (tr.pixel.x > cx + 2) rimGain = std::max(rimGain, static_cast<double>(image.pixel(x, y)[3] - plain.pixel(x, y)[3]));
  }
  EXPECT_GT(rimGain, 0.01) << "the silhouette does add opacity at the rim (else the test shows nothing)";
}

// SDK ABI 1.4: a raised cancel flag stops a frame at its next tile (an empty image); lowered, the
// same renderer renders the frame whole, the same bits as without a flag.
TEST_F(CpuRenderer, ARaisedCancelFlagStopsTheFrameAndALoweredOneLeavesItWhole) {
  const SceneData s = makeScene({16, 16, 16}, [](double x, double, double) { return x / 15.0; });
  const auto table = constantTable(s.branches.size(), lwv::Rgba{0.8f, 0.4f, 0.2f, 0.1f});
  const lwv::Camera camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 30, 20, 1, false);
  const lwv::Image whole = render(s, table, camera, {48, 40}, {});
  std::atomic<bool> cancel{true};
  renderer_->setCancelFlag(&cancel);
  EXPECT_EQ(renderer_->render(nullptr).width, 0u) << "cancelled before its first tile";
  cancel = false;
  EXPECT_EQ(renderer_->render(nullptr).rgba, whole.rgba);
  renderer_->setCancelFlag(nullptr);
}

// ---- issue 28: the memory guard and the compact layout ---------------------------------------

namespace {

/// LWV_MEMORY_LIMIT for one scope (the renderer asks lwv/memory_budget.hpp at every scene).
class MemoryLimit {
 public:
  explicit MemoryLimit(const std::string& limit) { setenv("LWV_MEMORY_LIMIT", limit.c_str(), 1); }
  ~MemoryLimit() { unsetenv("LWV_MEMORY_LIMIT"); }
  MemoryLimit(const MemoryLimit&) = delete;
  MemoryLimit& operator=(const MemoryLimit&) = delete;
};

/// Two blobs on a ramp in three branches (x thirds), stored as `type` over its range: the
/// compact layout reads 8- and 16-bit voxels through a table, float32 ones normalized in place.
SceneData twoBlobsOf(lwv::ScalarType type) {
  const double top = type == lwv::ScalarType::UInt8 ? 255 : type == lwv::ScalarType::Float32 ? 1 : 3000;
  const double bottom = type == lwv::ScalarType::Int16 ? -1000 : 0;
  SceneData s = makeScene({56, 40, 32}, [](double x, double y, double z) {
    const auto blob = [&](double cx, double cy, double cz, double r2) {
      return std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz)) / r2);
    };
    return 0.15 * y / 39 + 0.8 * std::max(blob(17, 18, 14, 40), blob(38, 22, 18, 60));
  }, {1, 1.2, 0.9}, [](double x, double, double) { return static_cast<lwv::BranchId>(x < 18 ? 0 : x < 37 ? 1 : 2); });
  std::vector<double> values(s.volume.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = bottom + (top - bottom) * s.volume.view().valueAt(i);
  s.volume = lwv::kernel::makeVolume(s.volume.dims, type, values, s.volume.spacing);
  return s;
}

lwv::TransferFunctionTable threeRows() {
  lwv::TransferFunctionTable t(3, 256);
  for (std::size_t b = 60; b < 256; ++b) {
    t.at(0, b) = {1.f, 0.3f, 0.2f, 0.2f};
    t.at(1, b) = {0.2f, 0.9f, 0.3f, 0.4f};
    t.at(2, b) = {0.3f, 0.4f, 1.f, 0.1f + 0.5f * static_cast<float>(b) / 255.f};
  }
  return t;
}

std::string bytesLimit(std::uint64_t bytes) { return std::to_string(bytes); }

}  // namespace

// Where the float layout does not fit and the compact one does, the renderer takes the compact
// one, says so in its stats, and draws the same image bit for bit (and traces the same samples):
// shaded, in both label modes, for every voxel type, in float and in double precision.
TEST_F(CpuRenderer, TheCompactLayoutIsChosenWhereTheFloatOneDoesNotFitAndDrawsTheSameImages) {
  const auto camera = lwv::framingCamera({56, 40, 32}, {1, 1.2, 0.9}, 35, 25, 1.1, false);
  for (auto type : {lwv::ScalarType::UInt8, lwv::ScalarType::Int16, lwv::ScalarType::UInt16, lwv::ScalarType::Float32}) {
    const SceneData s = twoBlobsOf(type);
    const std::uint64_t voxels = s.volume.size();
    for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified})
      for (bool reference : {false, true}) {
        lwv::RenderSettings st;
        st.labelMode = mode;
        st.referenceQuality = reference;
        lwv::RenderStats floatStats, compactStats;
        const auto floatImage = render(s, threeRows(), camera, {67, 49}, st, &floatStats);
        const auto floatTrace = renderer_->trace({{20.5, 24.5}, {40.5, 20.5}});
        lwv::Image compactImage;
        std::vector<lwv::RayTrace> compactTrace;
        {
          // Between the layouts' needs: 7 B per voxel for the float one; 1 B per voxel and the
          // table of normalized values (1 KiB for 8 bits, 256 KiB for 16) for the compact one.
          const std::uint64_t table = lwv::bytesPerVoxel(type) == 2 ? 65536 * 4 : 1024;
          const MemoryLimit limit(bytesLimit((7 * voxels + voxels + table) / 2));
          compactImage = render(s, threeRows(), camera, {67, 49}, st, &compactStats);
          compactTrace = renderer_->trace({{20.5, 24.5}, {40.5, 20.5}});
        }
        const std::string what = std::string(lwv::toString(type)) + (reference ? " reference" : "") +
                                 (mode == lwv::LabelMode::Classified ? " classified" : "");
        EXPECT_EQ(floatStats.voxelLayout, "float") << what;
        EXPECT_EQ(compactStats.voxelLayout, "compact") << what;
        EXPECT_EQ(compactStats.gradients, "on the fly") << what;
        EXPECT_LE(compactStats.voxelBytes, voxels + 65536 * 4) << what;
        EXPECT_GE(floatStats.voxelBytes, 7 * voxels) << what;
        EXPECT_TRUE(floatImage.rgba == compactImage.rgba) << what << ": max diff " << maxAbsDifference(floatImage, compactImage);
        ASSERT_EQ(floatTrace.size(), compactTrace.size());
        for (std::size_t k = 0; k < floatTrace.size(); ++k) {
          ASSERT_EQ(floatTrace[k].samples.size(), compactTrace[k].samples.size()) << what;
          for (std::size_t j = 0; j < floatTrace[k].samples.size(); ++j) {
            EXPECT_EQ(floatTrace[k].samples[j].scalar, compactTrace[k].samples[j].scalar) << what;
            EXPECT_EQ(floatTrace[k].samples[j].branch, compactTrace[k].samples[j].branch) << what;
          }
        }
      }
  }
}

// Fails first on the code before issue 28, which took whatever the scene asked and was killed by
// the kernel when the memory ran out: now a scene that fits in no layout is refused, in one
// line naming the need and the limit, and the renderer holds no half-made scene.
TEST_F(CpuRenderer, ASceneThatFitsInNoLayoutIsRefusedNamingTheNeedAndTheLimit) {
  const SceneData s = twoBlobsOf(lwv::ScalarType::UInt8);
  {
    const MemoryLimit limit("2K");
    try {
      renderer_->setScene(s.scene());
      FAIL() << "a scene of " << s.volume.size() << " voxels fitted in 2 KiB";
    } catch (const lwv::PluginError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("not enough memory: the volume's compact layout needs 71.0 KiB, 2.0 KiB available (LWV_MEMORY_LIMIT)"),
                std::string::npos)
          << message;
      EXPECT_EQ(message.find('\n'), std::string::npos);
    }
  }
  EXPECT_THROW(renderer_->render(nullptr), lwv::PluginError) << "no scene after the refusal";
  const auto image = render(s, threeRows(), orthoFront(s.volume), {20, 20}, {});
  EXPECT_TRUE(allFinite(image)) << "the next scene that fits renders";
}

// Precomputed gradients that do not fit are taken on the fly: the image is the on-the-fly one.
TEST_F(CpuRenderer, PrecomputedGradientsThatDoNotFitAreTakenOnTheFly) {
  const SceneData s = twoBlobsOf(lwv::ScalarType::UInt8);
  const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 35, 25, 1.1, false);
  lwv::RenderSettings onTheFly;
  const auto expected = render(s, threeRows(), camera, {41, 33}, onTheFly);
  lwv::RenderSettings precomputed;
  precomputed.gradientMode = lwv::GradientMode::Precomputed;
  lwv::RenderStats stats;
  const auto packed = render(s, threeRows(), camera, {41, 33}, precomputed, &stats);
  EXPECT_EQ(stats.gradients, "precomputed");
  {
    const MemoryLimit limit(bytesLimit(7 * s.volume.size()));  // the float layout fits, its 8 B of packed gradients do not
    const auto image = render(s, threeRows(), camera, {41, 33}, precomputed, &stats);
    EXPECT_EQ(stats.voxelLayout, "float");
    EXPECT_EQ(stats.gradients, "on the fly");
    EXPECT_TRUE(image.rgba == expected.rgba) << "max diff " << maxAbsDifference(image, expected);
  }
  // The tolerance the compact layout's on-the-fly gradients keep from the precomputed ones here.
  EXPECT_LT(maxAbsDifference(packed, expected), 0.1);
}

// A split's new labels reach the compact layout too (it reads the scene's labels in place and
// lists every brick's branches again).
TEST_F(CpuRenderer, NewLabelsReachTheCompactLayout) {
  SplitScenes s = splitScenes();
  const lwv::RenderSettings st;
  const auto camera = orthoFront(s.after.volume);
  const auto fresh = render(s.after, s.table, camera, {40, 36}, st);
  const MemoryLimit limit(bytesLimit(3 * s.before.volume.size()));
  lwv::RenderStats stats;
  render(s.before, s.table, camera, {40, 36}, st, &stats);
  EXPECT_EQ(stats.voxelLayout, "compact");
  renderer_->updateLabels(s.after.scene());
  renderer_->updateTransferFunctions(s.table, {});
  const auto updated = renderer_->render(nullptr);
  EXPECT_TRUE(updated.rgba == fresh.rgba) << "max diff " << maxAbsDifference(updated, fresh);
}

// LWV_CPU_LAYOUT forces a layout (benchmarks, keeping memory low); a forced layout that does not
// fit is refused as the chosen one is, and a value that names no layout is refused by name.
TEST_F(CpuRenderer, TheEnvironmentCanForceALayout) {
  const SceneData s = twoBlobsOf(lwv::ScalarType::UInt8);
  lwv::RenderStats stats;
  setenv("LWV_CPU_LAYOUT", "compact", 1);
  render(s, threeRows(), orthoFront(s.volume), {20, 20}, {}, &stats);
  EXPECT_EQ(stats.voxelLayout, "compact");
  setenv("LWV_CPU_LAYOUT", "float", 1);
  {
    const MemoryLimit limit(bytesLimit(4 * s.volume.size()));
    EXPECT_THROW(renderer_->setScene(s.scene()), lwv::PluginError) << "the float layout does not fit";
  }
  setenv("LWV_CPU_LAYOUT", "tiny", 1);
  try {
    renderer_->setScene(s.scene());
    FAIL() << "a layout named tiny";
  } catch (const lwv::PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("LWV_CPU_LAYOUT is 'tiny', not auto, float or compact"), std::string::npos) << e.what();
  }
  unsetenv("LWV_CPU_LAYOUT");
  render(s, threeRows(), orthoFront(s.volume), {20, 20}, {}, &stats);
  EXPECT_EQ(stats.voxelLayout, "float");
}
