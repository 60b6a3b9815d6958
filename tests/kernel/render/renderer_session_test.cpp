// The renderer session's remembered frame (issue 27 item 3: a stroke begins on the frame the view
// shows, without rendering it again), against the "slow" fixture renderer — the CPU renderer that
// logs every call — so that what the plugin was asked to draw is counted, not timed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include <lwv/camera.hpp>

#include "blob_scenes.hpp"
#include "render/renderer_session.hpp"
#include "render/transfer_function_spec.hpp"
#include "temp_dir.hpp"

using namespace lwv::kernel;

namespace {

class RememberedFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    log_ = folder_ / "calls.log";
    ::setenv("LWV_SLOW_RENDERER_LOG", log_.c_str(), 1);
    ::setenv("LWV_SLOW_RENDERER_MS", "0", 1);
    host_.loadFrom({LWV_SLOW_RENDERER_DIR});
    session_ = std::make_unique<RendererSession>(host_, "slow", bundle_);
    table_ = tableFrom(defaultTransferFunction(bundle_.volume.view()), bundle_.branches.size());
    session_->setTables(table_);
    view(20);
  }
  void TearDown() override { ::unsetenv("LWV_SLOW_RENDERER_LOG"); }

  void view(double azimuth, double imageScale = 1.0) {
    lwv::RenderSettings settings;
    settings.imageScale = imageScale;
    session_->setView(lwv::framingCamera(bundle_.volume.dims, bundle_.volume.spacing, azimuth, 10, 1, false), {48, 32}, settings);
  }
  /// Frames the plugin was asked to render so far.
  int renders() const {
    std::ifstream in(log_);
    int n = 0;
    for (std::string line; std::getline(in, line);) n += line.rfind("render ", 0) == 0 && line.ends_with(" begin");
    return n;
  }

  lwv::test::TempDir folder_;
  std::filesystem::path log_;
  Bundle bundle_ = lwv::test::threeBlobs();
  PluginHost host_;
  std::unique_ptr<RendererSession> session_;
  lwv::TransferFunctionTable table_{1, 1};
};

}  // namespace

TEST_F(RememberedFrames, OffByDefaultEveryCallRenders) {
  session_->render();
  session_->recallOrRender();
  session_->recallOrRender();
  EXPECT_EQ(renders(), 3) << "a command's repeated frames (timings) are rendered each time";
}

TEST_F(RememberedFrames, TheViewsFullFrameIsRecalledUntilSomethingItShowsChanges) {
  session_->rememberFullFrames(true);
  const lwv::Image shown = session_->render();
  ASSERT_EQ(renders(), 1);
  EXPECT_EQ(session_->recallOrRender().rgba, shown.rgba);
  EXPECT_EQ(renders(), 1) << "the same view and scene: the frame shown is the frame recalled";

  view(20, 0.25);  // a coarse frame meanwhile is not remembered, nor does it replace the full one
  session_->render();
  view(20);
  EXPECT_EQ(session_->recallOrRender().rgba, shown.rgba);
  EXPECT_EQ(renders(), 2);

  view(35);  // another camera
  const lwv::Image turned = session_->recallOrRender();
  EXPECT_EQ(renders(), 3);
  EXPECT_NE(turned.rgba, shown.rgba);

  table_.at(1, 200) = {1.f, 0.f, 0.f, 0.9f};  // a row sent: the frame no longer shows the tables
  session_->setTables(table_, {1});
  const lwv::Image repainted = session_->recallOrRender();
  EXPECT_EQ(renders(), 4);
  session_->recallOrRender();
  EXPECT_EQ(renders(), 4);

  session_->rememberFullFrames(false);
  session_->recallOrRender();
  EXPECT_EQ(renders(), 5) << "switched off, nothing is recalled";
}

TEST_F(RememberedFrames, StylesSentForgetTheFrame) {
  session_->rememberFullFrames(true);
  session_->render();
  std::map<lwv::BranchId, LitSphereStyle> styles;
  styles[1] = LitSphereStyle{};
  session_->setLitSpheres(styles, {0, 0, 1});
  session_->recallOrRender();
  EXPECT_EQ(renders(), 2) << "a lit-sphere style sent";
  table_.style(2).ghost = 0.5f;
  session_->setTables(table_, {2});
  session_->recallOrRender();
  EXPECT_EQ(renders(), 3) << "a style sent with the table";
}

TEST_F(RememberedFrames, APropertyAndItsWidgetsForgetTheFrame) {
  session_->rememberFullFrames(true);
  session_->render();
  const std::vector<std::uint8_t> property(lwv::voxelCount(bundle_.volume.dims), 200);
  session_->setProperty(property.data(), "gradient");  // a new scene: the renderer draws anew
  session_->setTables(table_);
  session_->recallOrRender();
  EXPECT_EQ(renders(), 2) << "a property sent";
  session_->recallOrRender();
  EXPECT_EQ(renders(), 2);
  lwv::TransferFunction2D widgets;
  widgets.widgets.push_back({});
  widgets.widgets.back().opacity = 0.5f;
  session_->setTransferFunction2D(widgets);
  session_->recallOrRender();
  EXPECT_EQ(renders(), 3) << "a 2-D widget sent";
}

TEST_F(RememberedFrames, NewLabelsForgetTheFrame) {
  session_->rememberFullFrames(true);
  session_->render();
  const std::uint64_t voxel = lwv::voxelIndex(bundle_.volume.dims, 8, 7, 7);  // the first blob's centre
  auto split = std::make_shared<BranchSplit>();
  split->from = bundle_.labels[voxel];
  split->to = static_cast<lwv::BranchId>(bundle_.branches.size());
  split->voxels = {voxel};
  split->fromBefore = split->fromAfter = split->created = bundle_.branches[split->from];
  ASSERT_TRUE(session_->setSplits({split})) << "a split changes the regions";
  session_->setTables(lwv::TransferFunctionTable(session_->branches().size(), 256));
  session_->recallOrRender();
  EXPECT_EQ(renders(), 2);
}
