#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

using lwv::PluginKind;
using lwv::kernel::PluginHost;

namespace {

std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(LWV_FIXTURE_PLUGIN_DIR) / ("fixture_" + name + ".so");
}

bool isMapped(const std::filesystem::path& library) {
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (!handle) return false;
  dlclose(handle);
  return true;
}

class NullContext : public lwv::EditContext {
 public:
  const lwv::TransferFunctionTable& table() const override { return table_; }
  const lwv::BranchList& branches() const override { return branches_; }
  lwv::Inference infer(const lwv::Stroke&, lwv::Scope) override { return {}; }
  void blend(const lwv::Inference&, const std::array<float, 3>&, double, double) override {}
  void setStyle(lwv::BranchId, const lwv::BranchStyle&) override {}
  void select(const std::vector<lwv::BranchId>&, lwv::SelectionMode) override {}
  std::vector<lwv::BranchId> selection() const override { return {}; }
  bool locked(lwv::BranchId) const override { return false; }

 private:
  lwv::TransferFunctionTable table_;
  lwv::BranchList branches_;
};

}  // namespace

TEST(PluginHost, LoadsAValidPluginAndReadsItsMetadata) {
  PluginHost host;
  const auto& r = host.loadFile(fixture("good_tool"));
  EXPECT_TRUE(r.ok()) << r.error;
  ASSERT_TRUE(r.kind);
  EXPECT_EQ(*r.kind, PluginKind::Tool);
  EXPECT_EQ(r.name, "fixture-good");
  EXPECT_EQ(r.version, "1.0.0");
  EXPECT_EQ(r.abi, std::to_string(LWV_SDK_ABI_MAJOR) + "." + std::to_string(LWV_SDK_ABI_MINOR));
  EXPECT_EQ(host.names(PluginKind::Tool), std::vector<std::string>{"fixture-good"});
  EXPECT_TRUE(host.names(PluginKind::Renderer).empty());
  auto tool = host.create<PluginKind::Tool>("fixture-good");
  EXPECT_EQ(tool->info().label, "Counting tool");
}

TEST(PluginHost, EachBrokenPluginIsRefusedWithItsReason) {
  const std::pair<const char*, const char*> cases[] = {
      {"not_a_library", "not a loadable library"},
      {"no_entry", "exports no lwv_plugin_entry: not an lwv plugin"},
      {"wrong_abi_major", "built for SDK ABI 99.0"},
      {"newer_abi_minor", "built for SDK ABI 1.6, this lwv accepts 1.0 to 1.5"},
      {"wrong_cxx_abi", "C++ library ABI 'libfoo-9'"},
      {"throwing_factory", "factory threw: cannot initialise the fixture"},
      {"null_factory", "no factory"},
      {"throwing_entry", "entry failed: the fixture's entry gives up"},
      {"bad_name", "invalid plugin name"},
  };
  PluginHost host;
  for (const auto& [file, reason] : cases) {
    const auto& r = host.loadFile(fixture(file));
    EXPECT_FALSE(r.ok()) << file;
    EXPECT_NE(r.error.find(reason), std::string::npos) << file << ": " << r.error;
  }
  // The host went on: a good plugin still loads after all of them.
  EXPECT_TRUE(host.loadFile(fixture("good_tool")).ok());
  EXPECT_EQ(host.records().size(), std::size(cases) + 1);
}

// Each refused file keeps the state it reached (Qt Creator's plugin spec states, for lwv's checks).
TEST(PluginHost, ARefusedPluginKeepsTheStateItReached) {
  using lwv::kernel::PluginState;
  const std::pair<const char*, PluginState> cases[] = {
      {"not_a_library", PluginState::Found},       {"no_entry", PluginState::Opened},
      {"throwing_entry", PluginState::Opened},
      {"wrong_abi_major", PluginState::Described}, {"wrong_cxx_abi", PluginState::Described},
      {"bad_name", PluginState::Described},        {"throwing_factory", PluginState::Accepted},
      {"good_tool", PluginState::Ready},           {"duplicate_name", PluginState::Described},
  };
  PluginHost host;
  for (const auto& [file, state] : cases) {
    const auto& r = host.loadFile(fixture(file));
    EXPECT_EQ(r.state, state) << file << ": " << lwv::kernel::toString(r.state) << ", " << r.error;
    EXPECT_EQ(r.ok(), state == PluginState::Ready) << file;
    EXPECT_EQ(r.error.empty(), state == PluginState::Ready) << file;
  }
}

TEST(PluginHost, OpensAPluginFileOnce) {
  unsetenv("LWV_FIXTURE_GOOD_TOOL_LOADS");
  {
    PluginHost host;
    ASSERT_TRUE(host.loadFile(fixture("good_tool")).ok());
    host.create<PluginKind::Tool>("fixture-good");
  }
  const char* loads = std::getenv("LWV_FIXTURE_GOOD_TOOL_LOADS");
  ASSERT_NE(loads, nullptr);
  EXPECT_STREQ(loads, "1");
}

// Plugins built against SDK ABI 1.3 or older exported their entry as a Boost.DLL alias.
TEST(PluginHost, LoadsAPluginWhoseEntryIsTheOldBoostAlias) {
  PluginHost host;
  const auto& r = host.loadFile(fixture("legacy_alias"));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.name, "fixture-legacy-alias");
  EXPECT_EQ(host.create<PluginKind::Gesture>("fixture-legacy-alias")->info().label, "Quiet");
}

TEST(PluginHost, ASecondPluginWithTheSameKindAndNameIsRefused) {
  PluginHost host;
  EXPECT_TRUE(host.loadFile(fixture("good_tool")).ok());
  const auto& twin = host.loadFile(fixture("duplicate_name"));
  EXPECT_FALSE(twin.ok());
  EXPECT_NE(twin.error.find("already loaded from"), std::string::npos) << twin.error;
  EXPECT_EQ(host.create<PluginKind::Tool>("fixture-good")->info().label, "Counting tool");
}

TEST(PluginHost, LoadingAFolderRecordsEveryFileOnceAndGoesOn) {
  PluginHost host;
  host.loadFrom({LWV_FIXTURE_PLUGIN_DIR, "/nonexistent/folder"});
  host.loadFrom({LWV_FIXTURE_PLUGIN_DIR});  // again: nothing new
  int ok = 0, failed = 0;
  for (const auto& r : host.records()) (r.ok() ? ok : failed)++;
  EXPECT_EQ(ok, 3);  // fixture-good (one of the two files that claim the name), -abi-1-2, -legacy-alias
  EXPECT_EQ(failed, 10);
}

TEST(PluginHost, ObjectsKeepTheirLibraryLoadedAfterTheHostIsGone) {
  const auto file = fixture("good_tool");
  ASSERT_FALSE(isMapped(file));
  std::shared_ptr<lwv::Tool> tool;
  {
    PluginHost host;
    host.loadFile(file);
    tool = host.create<PluginKind::Tool>("fixture-good");
  }
  ASSERT_TRUE(isMapped(file));
  NullContext context;
  tool->begin(context, {}, lwv::Scope::Local);
  tool->addPoint(context, {1, 2, 0, 1});
  tool->end(context);
  EXPECT_EQ(tool->info().description, "Counts stroke points (test fixture)");
  tool.reset();
  EXPECT_FALSE(isMapped(file));
}

TEST(PluginHost, RefusedPluginsAreUnloaded) {
  PluginHost host;
  host.loadFile(fixture("wrong_abi_major"));
  host.loadFile(fixture("throwing_factory"));
  EXPECT_FALSE(isMapped(fixture("wrong_abi_major")));
  EXPECT_FALSE(isMapped(fixture("throwing_factory")));
}

TEST(PluginHost, CreatingAnUnknownPluginNamesTheAlternatives) {
  PluginHost host;
  host.loadFile(fixture("good_tool"));
  try {
    host.create<PluginKind::Tool>("nope");
    FAIL() << "expected an error";
  } catch (const lwv::kernel::InputError& e) {
    EXPECT_STREQ(e.what(), "tool plugin 'nope': not found (available: fixture-good)");
  }
  EXPECT_THROW(host.create<PluginKind::Renderer>("fixture-good"), lwv::kernel::InputError);
}

TEST(PluginHost, DefaultFoldersIncludeThePluginPathEntries) {
  setenv("LWV_PLUGIN_PATH", "/tmp/lwv-a::/tmp/lwv-b:/tmp/lwv-a", 1);
  const auto folders = lwv::kernel::defaultPluginFolders();
  unsetenv("LWV_PLUGIN_PATH");
  int a = 0, b = 0;
  for (const auto& f : folders) {
    a += f == "/tmp/lwv-a";
    b += f == "/tmp/lwv-b";
  }
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 1);
  EXPECT_EQ(folders.front().filename(), "plugins");  // the executable's ../lib/lwv/plugins first
}

// ABI 1.3 appended Camera::roll. A renderer of an older minor still loads and renders every
// unrolled view; a rolled one (the --view presets) is refused with the reason, since it would
// read the camera without its roll and draw the view turned.
TEST(PluginHost, ARendererOfAnOlderMinorIsRefusedOnlyTheRollItCannotRead) {
  PluginHost host;
  const auto& record = host.loadFile(fixture("abi_1_2_renderer"));
  ASSERT_TRUE(record.ok()) << record.error;
  EXPECT_EQ(record.abi, std::to_string(LWV_SDK_ABI_MAJOR) + ".2");
  const std::vector<double> values{0, 1, 2, 3, 4, 5, 6, 7};
  const auto bundle = lwv::kernel::makeBundle(lwv::kernel::makeVolume({2, 2, 2}, lwv::ScalarType::Float32, values), "cube", {});
  lwv::kernel::RendererSession session(host, "fixture-abi-1-2", bundle);
  lwv::Camera camera = lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 30, 10, 1, false);
  EXPECT_NO_THROW(session.setView(camera, {8, 6}, {}));
  EXPECT_EQ(session.render().width, 8u);
  camera.roll = 90;
  try {
    session.setView(camera, {8, 6}, {});
    FAIL() << "a rolled camera reached a renderer of ABI 1.2";
  } catch (const lwv::kernel::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("renderer 'fixture-abi-1-2': built against SDK ABI 1.2, which has no camera roll"),
              std::string::npos)
        << e.what();
  }
}

// ABI 1.4 appended Renderer::setCancelFlag. An older renderer's vtable has no such slot: the
// kernel never calls it there, and a raised flag leaves its frames whole (they cannot stop early).
TEST(PluginHost, ARendererOlderThanTheCancelFlagIsNeverHandedOneAndFinishesItsFrames) {
  PluginHost host;
  ASSERT_TRUE(host.loadFile(fixture("abi_1_2_renderer")).ok());
  const std::vector<double> values{0, 1, 2, 3, 4, 5, 6, 7};
  const auto bundle = lwv::kernel::makeBundle(lwv::kernel::makeVolume({2, 2, 2}, lwv::ScalarType::Float32, values), "cube", {});
  lwv::kernel::RendererSession session(host, "fixture-abi-1-2", bundle);
  session.setView(lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 30, 10, 1, false), {8, 6}, {});
  const std::atomic<bool> cancel{true};
  EXPECT_NO_THROW(session.setCancelFlag(&cancel));
  EXPECT_EQ(session.render().width, 8u) << "not cancelled: the renderer cannot read the flag";
  session.setCancelFlag(nullptr);
}
