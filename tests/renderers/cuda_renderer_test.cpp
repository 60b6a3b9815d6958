// The CUDA renderer against the CPU reference, both loaded as plugins. GPU cases skip with the
// plugin's own reason where no usable device exists (CI, the dev machine).
//
// Parity bound: max |ΔRGBA| ≤ 2/255 and RMSE ≤ 0.5/255 over premultiplied RGBA. Why not exact:
// the texture unit interpolates with 8-bit fractional weights (scalar trilinear and the table's
// value axis), and the device's float arithmetic (fused multiply-adds, powf) rounds differently
// from the host's; where the transfer function is steep a weight error of 1/256 moves a sample
// along it. Shading adds the differences of the gradients the samples are shaded with.
#include <cmath>

#include "bundle/bundle.hpp"
#include "features/susan.hpp"
#include "render/styles/lit_sphere.hpp"
#include "core/io/volume_reader.hpp"
#include "render/transfer_function_spec.hpp"
#include "renderer_fixture.hpp"
#include "temp_dir.hpp"

using namespace lwv::test;

namespace {

constexpr double kMaxAbs = 2.0 / 255.0, kRmse = 0.5 / 255.0;

// An environment variable set for one scope, unset again however the scope ends (an ASSERT that
// returns early must not leave a forced layout to the tests after it).
struct ScopedEnv {
  const char* name;
  ScopedEnv(const char* n, const char* value) : name(n) { setenv(n, value, 1); }
  ~ScopedEnv() { unsetenv(name); }
};

class CudaRenderer : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR});
    ASSERT_TRUE(host_.find(lwv::PluginKind::Renderer, "cuda")) << "the CUDA plugin must load, GPU or not";
    cuda_ = host_.create<lwv::PluginKind::Renderer>("cuda");
    cpu_ = host_.create<lwv::PluginKind::Renderer>("cpu");
    reason_ = cuda_->unavailableReason();
  }

  static lwv::Image render(lwv::Renderer& r, const lwv::Scene& scene, const lwv::TransferFunctionTable& t,
                           const lwv::Camera& c, lwv::Viewport vp, const lwv::RenderSettings& s, lwv::RenderStats* stats = nullptr,
                           const lwv::TransferFunction2D& widgets = {}) {
    r.setScene(scene);
    r.setView(c, vp, s);
    r.updateTransferFunctions(t, {});
    if (scene.property) r.updateTransferFunction2D(widgets);
    return r.render(stats);
  }

  void expectParity(const lwv::Scene& scene, const lwv::TransferFunctionTable& t, const lwv::Camera& c, lwv::Viewport vp,
                    const lwv::RenderSettings& s, const std::string& what, const lwv::TransferFunction2D& widgets = {}) {
    const auto a = render(*cpu_, scene, t, c, vp, s, nullptr, widgets), b = render(*cuda_, scene, t, c, vp, s, nullptr, widgets);
    double sum = 0, maxAbs = 0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
      const double d = std::abs(double{a.rgba[i]} - b.rgba[i]);
      sum += d * d;
      if (d > maxAbs) maxAbs = d, worst = i / 4;
    }
    const double rmse = std::sqrt(sum / a.rgba.size());
    std::size_t over = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) over += std::abs(double{a.rgba[i]} - b.rgba[i]) > kMaxAbs;
    const float* pa = a.rgba.data() + 4 * worst;
    const float* pb = b.rgba.data() + 4 * worst;
    EXPECT_LE(maxAbs, kMaxAbs) << what << ": max abs " << maxAbs * 255 << "/255 at pixel (" << worst % vp.width << ", "
                               << worst / vp.width << "): cpu " << pa[0] << " " << pa[1] << " " << pa[2] << " " << pa[3]
                               << ", cuda " << pb[0] << " " << pb[1] << " " << pb[2] << " " << pb[3] << "; " << over
                               << " components over the bound, RMSE " << rmse * 255 << "/255";
    EXPECT_LE(rmse, kRmse) << what << ": RMSE " << rmse * 255 << "/255";
    EXPECT_TRUE(allFinite(b)) << what;
    if (maxAbs > kMaxAbs) {  // diagnose the worst pixel: the first sample where the renderers part
      const lwv::PixelPoint px{worst % vp.width + 0.5, worst / vp.width + 0.5};
      const auto ta = cpu_->trace({px}), tb = cuda_->trace({px});
      const auto& sa = ta[0].samples;
      const auto& sb = tb[0].samples;
      std::size_t k = 0;
      while (k < std::min(sa.size(), sb.size()) && std::abs(sa[k].opacity - sb[k].opacity) < 0.01f) ++k;
      ADD_FAILURE() << what << ": " << sa.size() << " vs " << sb.size() << " samples; first difference at " << k
                    << (k < std::min(sa.size(), sb.size())
                            ? ": cpu scalar " + std::to_string(sa[k].scalar) + " opacity " + std::to_string(sa[k].opacity) +
                                  " branch " + std::to_string(sa[k].branch) + " depth " + std::to_string(sa[k].depth) +
                                  ", cuda scalar " + std::to_string(sb[k].scalar) + " opacity " + std::to_string(sb[k].opacity) +
                                  " branch " + std::to_string(sb[k].branch) + " depth " + std::to_string(sb[k].depth)
                            : std::string(""));
    }
  }

  lwv::kernel::PluginHost host_;
  std::shared_ptr<lwv::Renderer> cuda_, cpu_;
  std::string reason_;
};

lwv::RenderSettings settings(bool shading, lwv::LabelMode mode = lwv::LabelMode::Nearest,
                             lwv::GradientMode gradient = lwv::GradientMode::OnTheFly) {
  lwv::RenderSettings s;
  s.shading = shading;
  s.labelMode = mode;
  s.gradientMode = gradient;
  return s;
}

}  // namespace

TEST_F(CudaRenderer, LoadsEverywhereAndRefusesCleanlyWithoutAGpu) {
  if (reason_.empty()) GTEST_SKIP() << "a GPU is present";
  const SceneData s = makeScene({4, 4, 4}, [](double x, double, double) { return x; });
  try {
    cuda_->setScene(s.scene());
    FAIL() << "setScene must refuse without a device";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(reason_), std::string::npos) << e.what();
  }
  EXPECT_THROW(cuda_->render(nullptr), std::exception);
}

TEST_F(CudaRenderer, HomogeneousRayGivesTheExactOpacity) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const SceneData s = makeScene({9, 9, 17}, [](double, double, double) { return 1.0; });
  for (double step : {0.1, 0.5, 1.0, 3.7}) {
    lwv::RenderSettings st = settings(false);
    st.step = step;
    st.earlyTermination = 2.0;
    const auto image = render(*cuda_, s.scene(), constantTable(1, {1, 1, 1, 0.05f}), orthoFront(s.volume), {33, 33}, st);
    EXPECT_NEAR(image.pixel(16, 16)[3], 1.0 - std::pow(0.95, 16.0), 1e-4) << "step " << step;
  }
}

TEST_F(CudaRenderer, MatchesTheCpuRendererOnAnalyticScenes) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const auto blob = [](double x, double y, double z) {
    double f = 0;
    for (double cx : {6.0, 16.0, 26.0}) f = std::max(f, std::exp(-((x - cx) * (x - cx) + (y - 6) * (y - 6) + (z - 6) * (z - 6)) / 6.0));
    return f;
  };
  const SceneData blobs = makeScene({33, 13, 13}, blob, {1, 1, 1}, [](double x, double, double) {
    return static_cast<lwv::BranchId>(x < 11 ? 1 : (x < 21 ? 2 : 3));
  });
  lwv::TransferFunctionTable t(4, 256);
  const lwv::Rgba colours[4] = {{0, 0, 0, 0}, {1, 0, 0, 0.5f}, {0, 1, 0, 0.5f}, {0, 0, 1, 0.5f}};
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t b = 0; b < 256; ++b) t.at(r, b) = {colours[r].r, colours[r].g, colours[r].b, colours[r].a * b / 255.f};
  t.style(2).silhouette = 0.8f;
  t.style(3).brightness = 1.5f;
  t.style(1).ghost = 0.5f;
  const auto camera = lwv::framingCamera(blobs.volume.dims, blobs.volume.spacing, 30, 20, 1.3, false);
  for (bool shading : {false, true})
    for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified})
      for (auto gradient : {lwv::GradientMode::OnTheFly, lwv::GradientMode::Precomputed})
        expectParity(blobs.scene(), t, camera, {160, 120}, settings(shading, mode, gradient),
                     "blobs shading=" + std::to_string(shading) + " classified=" + std::to_string(mode == lwv::LabelMode::Classified) +
                         " precomputed=" + std::to_string(gradient == lwv::GradientMode::Precomputed));
  const SceneData tall = makeScene({9, 9, 5}, [](double x, double y, double z) { return x + y + z; }, {1, 1, 2.5});
  expectParity(tall.scene(), constantTable(1, {0.3f, 0.6f, 0.9f, 0.1f}), orthoFront(tall.volume), {21, 21}, settings(true),
               "anisotropic");
  lwv::RenderSettings reference = settings(true);
  reference.referenceQuality = true;
  expectParity(blobs.scene(), t, camera, {80, 60}, reference, "reference quality");
}

TEST_F(CudaRenderer, MatchesTheCpuRendererOnRealVolumes) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  struct Case {
    std::filesystem::path file;
    const char* name;
  };
  std::vector<Case> cases{{std::filesystem::path(LWV_PROJECT_DATA_DIR) / "tooth_103x94x161_uint8.raw.gz", "tooth"}};
  if (auto engine = sharedData("engine_256x256x128_uint8.raw.gz"); !engine.empty()) cases.push_back({engine, "engine"});
  if (auto chest = sharedData("lidc2_chest_ct_256x256x133_uint8.raw.gz"); !chest.empty()) cases.push_back({chest, "chest"});
  for (const auto& c : cases) {
    const auto bundle = lwv::kernel::makeBundle(lwv::kernel::readVolume(c.file), c.name, {64, 0.0, lwv::kernel::topology::Measure::Persistence});
    lwv::Scene scene;
    scene.volume = bundle.volume.view();
    scene.labels = {bundle.volume.dims, bundle.labels.data()};
    scene.branches = &bundle.branches;
    auto table = lwv::kernel::tableFrom(lwv::kernel::defaultTransferFunction(bundle.volume.view()), bundle.branches.size());
    for (std::size_t r = 1; r < table.rows(); r += 3) table.style(r).brightness = 0.6f;  // local differences
    const auto camera = lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 30, 20, 1, false);
    for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified})
      for (auto gradient : {lwv::GradientMode::OnTheFly, lwv::GradientMode::Precomputed})
        expectParity(scene, table, camera, {320, 240}, settings(true, mode, gradient),
                     std::string(c.name) + (mode == lwv::LabelMode::Nearest ? " nearest" : " classified") +
                         (gradient == lwv::GradientMode::OnTheFly ? " on-the-fly" : " precomputed"));
  }
}

TEST_F(CudaRenderer, UploadsOnlyTheRowsAToolChanged) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const SceneData s = makeScene({16, 16, 16}, [](double x, double, double) { return x; }, {1, 1, 1},
                                [](double x, double, double) { return static_cast<lwv::BranchId>(x / 4); });
  auto t = constantTable(4, {0.5f, 0.5f, 0.5f, 0.2f});
  lwv::RenderStats stats;
  render(*cuda_, s.scene(), t, orthoFront(s.volume), {32, 32}, settings(false), &stats);
  EXPECT_GE(stats.tableRowsUploaded, 4u);
  t.at(2, 100) = {1, 0, 0, 1};
  cuda_->updateTransferFunctions(t, {2});
  cuda_->render(&stats);
  EXPECT_EQ(stats.tableRowsUploaded, 1u);
  cpu_->setScene(s.scene());
  cpu_->setView(orthoFront(s.volume), {32, 32}, settings(false));
  cpu_->updateTransferFunctions(t, {});
  const auto a = cpu_->render(nullptr), b = cuda_->render(nullptr);
  EXPECT_LE(maxAbsDifference(a, b), kMaxAbs);
}

TEST_F(CudaRenderer, RayTraversalMatchesTheCpuRenderer) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const SceneData s = makeScene({20, 20, 20}, [](double x, double y, double z) { return (x + 2 * y + z) / 80.0; }, {1, 1, 1},
                                [](double x, double, double) { return static_cast<lwv::BranchId>(x < 10 ? 0 : 1); });
  lwv::TransferFunctionTable t(2, 256);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t b = 0; b < 256; ++b) t.at(r, b) = {0.5f, 0.5f, 0.5f, static_cast<float>(b) / 900.f};
  const auto camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 25, 15, 1, false);
  std::vector<lwv::PixelPoint> pixels;
  for (int i = 0; i < 200; ++i) pixels.push_back({20.5 + 0.7 * i, 60.5 + 0.3 * i});
  render(*cpu_, s.scene(), t, camera, {200, 150}, settings(true));
  render(*cuda_, s.scene(), t, camera, {200, 150}, settings(true));
  const auto a = cpu_->trace(pixels), b = cuda_->trace(pixels);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].samples.size(), b[i].samples.size()) << "pixel " << i;
    double va = 0, vb = 0;
    for (std::size_t k = 0; k < a[i].samples.size(); ++k) {
      EXPECT_NEAR(a[i].samples[k].depth, b[i].samples[k].depth, 1e-3);
      EXPECT_NEAR(a[i].samples[k].scalar, b[i].samples[k].scalar, 2e-3);
      EXPECT_EQ(a[i].samples[k].branch, b[i].samples[k].branch);
      va += a[i].samples[k].visibility;
      vb += b[i].samples[k].visibility;
    }
    EXPECT_NEAR(va, vb, kMaxAbs);
  }
}

TEST_F(CudaRenderer, MatchesTheCpuRendererWithTwoDimensionalWidgets) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const SceneData blobs = threeBlobsWithProperty();
  lwv::TransferFunctionTable t(4, 256);
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t b = 0; b < 256; ++b) t.at(r, b) = {0.8f, 0.8f, 0.8f, 0.2f * b / 255.f};
  t.style(2).brightness = 1.4f;
  t.style(3).ghost = 0.5f;
  lwv::TransferWidget2D red, green, trapezoid;
  red.x0 = 0.4f, red.x1 = 1.f, red.y0 = 0.1f, red.y1 = 0.3f, red.color = {1, 0, 0}, red.opacity = 0.5f;
  green.x0 = 0.3f, green.x1 = 0.9f, green.color = {0, 1, 0}, green.opacity = 0.4f, green.branches = {3};
  trapezoid.shape = lwv::TransferWidget2D::Shape::Trapezoid;
  trapezoid.x0 = 0.5f, trapezoid.x1 = 0.7f, trapezoid.topX0 = 0.3f, trapezoid.topX1 = 0.95f, trapezoid.y0 = 0.5f, trapezoid.y1 = 0.7f;
  trapezoid.color = {0.2f, 0.4f, 1.f}, trapezoid.opacity = 0.6f;
  const lwv::TransferFunction2D widgets{{red, green, trapezoid}};
  const auto camera = lwv::framingCamera(blobs.volume.dims, blobs.volume.spacing, 30, 20, 1.3, false);
  for (bool shading : {false, true})
    for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified})
      expectParity(blobs.scene(), t, camera, {160, 120}, settings(shading, mode),
                   "blobs + widgets shading=" + std::to_string(shading) + " classified=" + std::to_string(mode == lwv::LabelMode::Classified),
                   widgets);
  // The tooth with its SUSAN field: the IS widgets of docs/design-aids.md.
  const auto bundle = lwv::kernel::makeBundle(lwv::kernel::readVolume(std::filesystem::path(LWV_PROJECT_DATA_DIR) / "tooth_103x94x161_uint8.raw.gz"),
                                              "tooth", {16, 0.0, lwv::kernel::topology::Measure::Persistence});
  const auto susan = lwv::kernel::computeSusan(bundle.volume, {2.0, 10.0, 0.75});
  lwv::Scene scene;
  scene.volume = bundle.volume.view();
  scene.labels = {bundle.volume.dims, bundle.labels.data()};
  scene.branches = &bundle.branches;
  scene.property = susan.response.data();
  lwv::TransferWidget2D enamel, boundary;
  enamel.x0 = 0.55f, enamel.x1 = 1.f, enamel.y0 = 0.25f, enamel.y1 = 1.f, enamel.color = {0.95f, 0.9f, 0.8f}, enamel.opacity = 0.6f;
  boundary.shape = lwv::TransferWidget2D::Shape::Trapezoid;
  boundary.x0 = 0.38f, boundary.x1 = 0.5f, boundary.topX0 = 0.3f, boundary.topX1 = 0.58f, boundary.y0 = 0.f, boundary.y1 = 0.6f;
  boundary.color = {0.9f, 0.3f, 0.2f}, boundary.opacity = 0.08f;
  const auto none = constantTable(bundle.branches.size(), {0, 0, 0, 0});
  const auto toothCamera = lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 30, 20, 1, false);
  for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified})
    expectParity(scene, none, toothCamera, {320, 240}, settings(true, mode),
                 std::string("tooth IS widgets") + (mode == lwv::LabelMode::Nearest ? " nearest" : " classified"), {{enamel, boundary}});
}

TEST_F(CudaRenderer, MatchesTheCpuRendererWithLitSphereStyles) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const SceneData ball = makeScene({33, 33, 33}, [](double x, double y, double z) {
    return std::max(0.0, 1.0 - std::hypot(x - 16, y - 16, z - 16) / 12.0);
  }, {1, 1, 1}, [](double x, double, double) { return static_cast<lwv::BranchId>(x < 16 ? 0 : (x < 22 ? 1 : 2)); });
  lwv::TransferFunctionTable t(3, 256);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t b = 0; b < 256; ++b)  // a ramp, not a step: see the parity bound above
      t.at(r, b) = {0.9f, 0.9f, 0.9f, 0.6f * std::clamp((static_cast<float>(b) - 10.f) / 80.f, 0.f, 1.f)};
  t.style(1).brightness = 0.7f;
  lwv::kernel::LitSphereStyle bone, contour;
  contour.color = {0.3f, 0.5f, 0.9f}, contour.contour = true, contour.centralTransparency = true;
  const std::vector<lwv::Image> maps{lwv::kernel::generateSphereMap(bone, lwv::kernel::defaultStyleLight(), 128),
                                     lwv::kernel::generateSphereMap(contour, lwv::kernel::defaultStyleLight(), 128)};
  const std::vector<std::int32_t> styleOfRow{0, 1, -1};
  const auto camera = lwv::framingCamera(ball.volume.dims, ball.volume.spacing, 25, 15, 1.2, false);
  for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified})
    for (auto gradient : {lwv::GradientMode::OnTheFly, lwv::GradientMode::Precomputed}) {
      const auto s = settings(true, mode, gradient);
      cpu_->setScene(ball.scene()), cuda_->setScene(ball.scene());
      cpu_->setView(camera, {160, 120}, s), cuda_->setView(camera, {160, 120}, s);
      cpu_->updateTransferFunctions(t, {}), cuda_->updateTransferFunctions(t, {});
      cpu_->updateLitSpheres(maps, styleOfRow), cuda_->updateLitSpheres(maps, styleOfRow);
      const auto a = cpu_->render(nullptr), b = cuda_->render(nullptr);
      double maxAbs = 0, sum = 0;
      std::size_t worst = 0, over = 0;
      for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        const double d = std::abs(double{a.rgba[i]} - b.rgba[i]);
        if (d > maxAbs) maxAbs = d, worst = i / 4;
        sum += d * d;
        over += d > kMaxAbs;
      }
      const float* pa = a.rgba.data() + 4 * worst;
      const float* pb = b.rgba.data() + 4 * worst;
      EXPECT_LE(maxAbs, kMaxAbs) << "lit spheres, classified=" << (mode == lwv::LabelMode::Classified) << " max " << maxAbs * 255
                                 << "/255 at (" << worst % 160 << ", " << worst / 160 << "): cpu " << pa[0] << " " << pa[1] << " "
                                 << pa[2] << " " << pa[3] << ", cuda " << pb[0] << " " << pb[1] << " " << pb[2] << " " << pb[3] << "; "
                                 << over << " components over; RMSE " << std::sqrt(sum / a.rgba.size()) * 255 << "/255";
      EXPECT_LE(std::sqrt(sum / a.rgba.size()), kRmse);
    }
}

TEST_F(CudaRenderer, NewLabelsRenderAsOnTheCpuRenderer) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  // A split (ABI 1.2 updateLabels): the device keeps the volume and takes the labels and bricks.
  const SplitScenes s = splitScenes();
  for (const bool classified : {false, true}) {
    const auto st = settings(true, classified ? lwv::LabelMode::Classified : lwv::LabelMode::Nearest);
    const auto camera = lwv::framingCamera(s.before.volume.dims, s.before.volume.spacing, 25, 15, 1, false);
    render(*cuda_, s.before.scene(), s.table, camera, {48, 40}, st);
    cuda_->updateLabels(s.after.scene());
    cuda_->updateTransferFunctions(s.table, {});
    const auto updated = cuda_->render(nullptr);
    const auto expected = render(*cpu_, s.after.scene(), s.table, camera, {48, 40}, st);
    EXPECT_LE(maxAbsDifference(updated, expected), kMaxAbs) << "classified=" << classified;
    EXPECT_TRUE(allFinite(updated));
  }
}

// Camera::roll (ABI 1.3): the device's rays turn with the camera as the CPU reference's do.
TEST_F(CudaRenderer, ARolledCameraMatchesTheCpuRenderer) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const SceneData s = lopsidedBlob();
  const auto table = constantTable(1, {1, 0.6f, 0.2f, 0.08f});
  for (double roll : {90.0, -37.0, 180.0}) {
    lwv::Camera camera = lwv::framingCamera(s.volume.dims, s.volume.spacing, 25, 15, 1.2, false);
    camera.roll = roll;
    expectParity(s.scene(), table, camera, {40, 40}, settings(true), "roll " + std::to_string(roll));
    if (roll == 90.0) {
      camera.roll = 0;
      const auto unrolled = render(*cuda_, s.scene(), table, camera, {40, 40}, settings(false));
      camera.roll = 90;
      const auto rolled = render(*cuda_, s.scene(), table, camera, {40, 40}, settings(false));
      EXPECT_LT(maxAbsDifference(rolled, quarterTurn(unrolled)), kMaxAbs) << "a quarter roll turns the device's image";
    }
  }
}

// The compact layout (issue 28): 8- and 16-bit volumes stay their own codes on the device, where
// the float layout does not fit (forced here by LWV_CUDA_LAYOUT). It renders and traces as the
// float layout and as the CPU reference do, for every integer type and at the types' extremes
// (int16's −32768 is where a signed normalized read would clamp; a range of 3600 codes is where
// 16-bit filtering would round to whole codes), and holds 1 or 2 bytes per voxel plus the labels' 2.
TEST_F(CudaRenderer, TheCompactLayoutRendersAsTheFloatLayoutForEveryIntegerType) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const lwv::Dims dims{28, 22, 18};
  const auto ball = [](double x, double y, double z) { return std::max(0.0, 1.0 - std::hypot(x - 13, y - 11, z - 9) / 10.0); };
  struct Type {
    lwv::ScalarType type;
    double lo, hi;
    double bytes;
  };
  for (const Type& ty : {Type{lwv::ScalarType::UInt8, 0, 255, 1}, Type{lwv::ScalarType::UInt16, 0, 65535, 2},
                         Type{lwv::ScalarType::Int16, -32768, 32767, 2}, Type{lwv::ScalarType::Int16, -1200, 2400, 2}}) {
    std::vector<double> values(lwv::voxelCount(dims));
    std::vector<lwv::BranchId> labels(values.size());
    for (std::uint32_t z = 0; z < dims[2]; ++z)
      for (std::uint32_t y = 0; y < dims[1]; ++y)
        for (std::uint32_t x = 0; x < dims[0]; ++x) {
          const std::size_t i = x + dims[0] * (y + std::size_t{dims[1]} * z);
          values[i] = std::round(ty.lo + (ty.hi - ty.lo) * ball(x, y, z));
          labels[i] = static_cast<lwv::BranchId>(x < 13 ? 0 : 1);
        }
    const auto volume = lwv::kernel::makeVolume(dims, ty.type, values, {1, 1, 1});
    lwv::Scene scene;
    scene.volume = volume.view();
    scene.labels = {dims, labels.data()};
    lwv::TransferFunctionTable t(2, 256);
    for (std::size_t r = 0; r < 2; ++r)
      for (std::size_t b = 0; b < 256; ++b)
        t.at(r, b) = {r ? 0.9f : 0.3f, 0.6f, r ? 0.2f : 0.9f, 0.5f * std::clamp((static_cast<float>(b) - 20.f) / 120.f, 0.f, 1.f)};
    const auto camera = lwv::framingCamera(dims, {1, 1, 1}, 30, 20, 1.2, false);
    const std::string what = std::string(lwv::toString(ty.type)) + " [" + std::to_string(ty.lo) + ", " + std::to_string(ty.hi) + "]";
    for (auto mode : {lwv::LabelMode::Nearest, lwv::LabelMode::Classified}) {
      const auto st = settings(true, mode);
      lwv::RenderStats chosenStats, compactStats, floatStats;
      render(*cuda_, scene, t, camera, {96, 80}, st, &chosenStats);
      EXPECT_EQ(chosenStats.voxelLayout, "float") << what << ": the faster layout where it fits";
      std::vector<lwv::PixelPoint> pixels;
      for (int i = 0; i < 40; ++i) pixels.push_back({20.5 + 1.3 * i, 25.5 + 0.7 * i});
      lwv::Image compact, asFloats;
      std::vector<lwv::RayTrace> compactTraces, floatTraces;
      {
        const ScopedEnv layout("LWV_CUDA_LAYOUT", "compact");
        compact = render(*cuda_, scene, t, camera, {96, 80}, st, &compactStats);
        compactTraces = cuda_->trace(pixels);
      }
      {
        const ScopedEnv layout("LWV_CUDA_LAYOUT", "float");
        asFloats = render(*cuda_, scene, t, camera, {96, 80}, st, &floatStats);
        floatTraces = cuda_->trace(pixels);
      }
      EXPECT_EQ(compactStats.voxelLayout, "compact") << what;
      EXPECT_EQ(floatStats.voxelLayout, "float") << what;
      EXPECT_EQ(compactStats.voxelBytes, static_cast<std::uint64_t>(volume.size() * (ty.bytes + 2)) +
                                             (ty.bytes == 1 ? 256 : 65536) * sizeof(float))
          << what;
      EXPECT_EQ(floatStats.voxelBytes, volume.size() * 6) << what;
      EXPECT_LE(maxAbsDifference(compact, asFloats), 1.0 / 255) << what;
      ASSERT_EQ(compactTraces.size(), floatTraces.size());
      for (std::size_t i = 0; i < pixels.size(); ++i) {
        ASSERT_EQ(compactTraces[i].samples.size(), floatTraces[i].samples.size()) << what << " pixel " << i;
        for (std::size_t k = 0; k < compactTraces[i].samples.size(); ++k) {
          // The texture unit filters 16-bit texels to 16-bit precision, and the stored codes are
          // rounded to 1/65535 of the range: two such steps; 8-bit texels filter exactly.
          EXPECT_NEAR(compactTraces[i].samples[k].scalar, floatTraces[i].samples[k].scalar, ty.bytes == 1 ? 1e-5 : 2.0 / 65535)
              << what;
          EXPECT_EQ(compactTraces[i].samples[k].branch, floatTraces[i].samples[k].branch) << what;
        }
      }
      const ScopedEnv layout("LWV_CUDA_LAYOUT", "compact");
      expectParity(scene, t, camera, {96, 80}, st, what + " against the CPU renderer");
    }
  }
  {  // Where the float layout's host copy does not fit (6 B per voxel: 65 KiB here), compact is chosen.
    const auto volume = lwv::kernel::makeVolume(dims, lwv::ScalarType::UInt8, std::vector<double>(lwv::voxelCount(dims), 40.0), {1, 1, 1});
    const std::vector<lwv::BranchId> labels(volume.size(), 0);
    lwv::Scene scene;
    scene.volume = volume.view();
    scene.labels = {dims, labels.data()};
    const ScopedEnv limit("LWV_MEMORY_LIMIT", "40K");
    lwv::RenderStats stats;
    render(*cuda_, scene, constantTable(1, {1, 1, 1, 0.1f}), lwv::framingCamera(dims, {1, 1, 1}, 30, 20, 1, false), {16, 16},
           settings(false), &stats);
    EXPECT_EQ(stats.voxelLayout, "compact");
  }
  const ScopedEnv unknown("LWV_CUDA_LAYOUT", "bricks");
  const auto bytes = lwv::kernel::makeVolume({4, 4, 4}, lwv::ScalarType::UInt8, std::vector<double>(64, 7.0), {1, 1, 1});
  lwv::Scene small;
  small.volume = bytes.view();
  try {
    cuda_->setScene(small);
    ADD_FAILURE() << "an unknown layout is refused";
  } catch (const lwv::PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("LWV_CUDA_LAYOUT is 'bricks'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cuda_->render(nullptr), lwv::PluginError) << "a failed scene leaves no stale frame to draw";
}

// A split in the compact layout (issue 28): the labels are read in place, so every brick's
// branches are listed again; the frame equals the CPU renderer's of the new labels.
TEST_F(CudaRenderer, NewLabelsRenderAsOnTheCpuRendererInTheCompactLayout) {
  if (!reason_.empty()) GTEST_SKIP() << "no usable GPU: " << reason_;
  const SplitScenes s = splitScenes();
  std::vector<double> values(s.before.volume.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::round(255 * s.before.volume.view().normalizedAt(i));
  const auto bytes = lwv::kernel::makeVolume(s.before.volume.dims, lwv::ScalarType::UInt8, values, {1, 1, 1});
  lwv::Scene before, after;
  before.volume = after.volume = bytes.view();
  before.labels = {bytes.dims, s.before.labels.data()};
  after.labels = {bytes.dims, s.after.labels.data()};
  const ScopedEnv layout("LWV_CUDA_LAYOUT", "compact");
  for (const bool classified : {false, true}) {
    const auto st = settings(true, classified ? lwv::LabelMode::Classified : lwv::LabelMode::Nearest);
    const auto camera = lwv::framingCamera(bytes.dims, bytes.spacing, 25, 15, 1, false);
    lwv::RenderStats stats;
    render(*cuda_, before, s.table, camera, {48, 40}, st);
    cuda_->updateLabels(after);
    cuda_->updateTransferFunctions(s.table, {});
    const auto updated = cuda_->render(&stats);
    EXPECT_EQ(stats.voxelLayout, "compact");
    const auto expected = render(*cpu_, after, s.table, camera, {48, 40}, st);
    const auto unsplit = render(*cpu_, before, s.table, camera, {48, 40}, st);
    EXPECT_GT(maxAbsDifference(unsplit, expected), 0.05) << "the split shows";
    EXPECT_LE(maxAbsDifference(updated, expected), kMaxAbs) << "classified=" << classified;
  }
}
