// The assembled bundle (issue 28 item 4, bundle/assembled_bundle.hpp): a whole-volume result cut
// into bricks as a distributed engine returns them — the tree once, each brick's voxels,
// segments and labels — reads back as the very bundle it was cut from, and every way such a
// hand-off can be wrong is refused naming the file at fault.
#include <gtest/gtest.h>

#include <cmath>

#include "bundle/assembled_bundle.hpp"
#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "core/io/volume_reader.hpp"
#include "temp_dir.hpp"

using lwv::kernel::Bundle;
using lwv::kernel::InputError;
using lwv::test::readFile;
using lwv::test::TempDir;
using lwv::test::writeFile;
namespace fs = std::filesystem;

namespace {

// Preprocessed once for the suite (a copy each: the tests change theirs).
Bundle tooth() {
  static const Bundle made = lwv::kernel::makeBundle(
      lwv::kernel::readVolume(fs::path(LWV_PROJECT_DATA_DIR) / "tooth_103x94x161_uint8.raw.gz"), "tooth",
      {24, 0.0, lwv::kernel::topology::Measure::Persistence});
  return made;
}

// A bundle's bytes as the whole-file writer gives them: equal bytes, equal bundles.
std::string bytesOf(const Bundle& b, const TempDir& dir, const std::string& name) {
  lwv::kernel::writeBundle(b, dir.path() / name);
  return readFile(dir.path() / name);
}

std::string errorOf(const fs::path& folder) {
  try {
    lwv::kernel::readBundle(folder);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// 103 × 94 × 161 in bricks of 32: 4 × 3 × 6 bricks, cut at the three far faces. The tooth's
// SUSAN field travels in the tree.
TEST(AssembledBundle, ReadsBackAsTheBundleItWasCutFrom) {
  TempDir dir;
  Bundle whole = tooth();
  lwv::kernel::SusanField susan;
  susan.params = {2.0, 10.0, 0.75};
  susan.maxResponse = 7.5;
  susan.response.resize(whole.volume.size());
  for (std::size_t i = 0; i < susan.response.size(); ++i) susan.response[i] = static_cast<std::uint8_t>(i * 7);
  whole.susan = susan;
  for (std::uint32_t edge : {32u, 1024u}) {
    const fs::path folder = dir.path() / ("tooth-" + std::to_string(edge));
    lwv::kernel::writeAssembledBundle(whole, folder, edge);
    ASSERT_TRUE(lwv::kernel::isAssembledBundle(folder));
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder / "bricks")) ++files;
    const std::size_t expected = ((103 + edge - 1) / edge) * ((94 + edge - 1) / edge) * ((161 + edge - 1) / edge);
    EXPECT_EQ(files, expected) << "edge " << edge;
    const Bundle back = lwv::kernel::readBundle(folder);
    EXPECT_TRUE(bytesOf(back, dir, "back.lwv") == bytesOf(whole, dir, "whole.lwv")) << "the bundle files differ, edge " << edge;
    EXPECT_TRUE(back.labels == whole.labels);
    ASSERT_TRUE(back.susan);
    EXPECT_TRUE(back.susan->response == susan.response);
  }
  // No staging folder is left beside the results.
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}

TEST(AssembledBundle, IsWrittenIntoANewFolderOnly) {
  TempDir dir;
  const Bundle whole = tooth();
  fs::create_directories(dir.path() / "taken");
  writeFile(dir.path() / "taken" / "mine.txt", "a user's file");
  try {
    lwv::kernel::writeAssembledBundle(whole, dir.path() / "taken", 32);
    ADD_FAILURE() << "an existing folder is not written into";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exists already"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readFile(dir.path() / "taken" / "mine.txt"), "a user's file");
  EXPECT_THROW(lwv::kernel::writeAssembledBundle(whole, dir.path() / "small", 7), InputError);
  EXPECT_THROW(lwv::kernel::writeAssembledBundle(whole, dir.path() / "large", 1025), InputError);
  writeFile(dir.path() / "plain", "a file");
  EXPECT_THROW(lwv::kernel::writeAssembledBundle(whole, dir.path() / "plain" / "below", 32), InputError);
  try {  // no parent folders are made (a failure would leave them behind)
    lwv::kernel::writeAssembledBundle(whole, dir.path() / "missing" / "below", 32);
    ADD_FAILURE() << "a folder whose parent is missing is refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "missing"));
  EXPECT_THROW(lwv::kernel::writeAssembledBundle(whole, "", 32), InputError);
  EXPECT_FALSE(fs::exists(dir.path() / "small"));
  EXPECT_FALSE(fs::exists(dir.path() / "large"));
}

// Each way a hand-off can be wrong, and the file the refusal names.
TEST(AssembledBundle, RefusesAHandOffThatIsWrongNamingTheFile) {
  TempDir dir;
  const Bundle whole = tooth();
  const fs::path good = dir.path() / "good";
  lwv::kernel::writeAssembledBundle(whole, good, 32);
  const std::string manifest = readFile(good / "assembly.json");
  const auto variant = [&](const std::string& name) {
    const fs::path f = dir.path() / name;
    fs::copy(good, f, fs::copy_options::recursive);
    return f;
  };
  const auto expectRefusal = [](const fs::path& f, const std::string& file, const std::string& reason) {
    const std::string e = errorOf(f);
    EXPECT_NE(e.find(file), std::string::npos) << e;
    EXPECT_NE(e.find(reason), std::string::npos) << e;
  };
  {
    const fs::path f = variant("missing");
    fs::remove(f / "bricks" / "2_1_3.lwvk");
    expectRefusal(f, "2_1_3.lwvk", "no such file");
  }
  {
    const fs::path f = variant("swapped");  // two bricks of one size each other's place: the blocks tell
    fs::rename(f / "bricks" / "0_0_0.lwvk", f / "bricks" / "tmp");
    fs::rename(f / "bricks" / "1_0_0.lwvk", f / "bricks" / "0_0_0.lwvk");
    fs::rename(f / "bricks" / "tmp", f / "bricks" / "1_0_0.lwvk");
    expectRefusal(f, "0_0_0.lwvk", "holds another block than the grid's brick 0,0,0");
  }
  {
    const fs::path f = variant("truncated");
    const std::string brick = readFile(f / "bricks" / "1_1_1.lwvk");
    writeFile(f / "bricks" / "1_1_1.lwvk", brick.substr(0, brick.size() - 100));
    expectRefusal(f, "1_1_1.lwvk", "truncated");
  }
  {
    const fs::path f = variant("flipped");  // one label byte changed: the section's CRC
    std::string brick = readFile(f / "bricks" / "2_2_2.lwvk");
    brick[brick.size() - 30] = static_cast<char>(brick[brick.size() - 30] ^ 0x5a);
    writeFile(f / "bricks" / "2_2_2.lwvk", brick);
    expectRefusal(f, "2_2_2.lwvk", "checksum");
  }
  {
    const fs::path f = variant("version");
    std::string m = manifest;
    m.replace(m.find("\"version\": 1"), 12, "\"version\": 2");
    writeFile(f / "assembly.json", m);
    expectRefusal(f, "assembly.json", "assembled bundle version 2, this lwv reads version 1");
  }
  {
    const fs::path f = variant("grid");  // a brick grid that does not cover the volume
    std::string m = manifest;
    m.replace(m.find("\"brick\": 32"), 11, "\"brick\": 64");
    writeFile(f / "assembly.json", m);
    expectRefusal(f, "assembly.json", "does not cover");
  }
  {
    const fs::path f = variant("escape");  // the tree must be in the folder
    std::string m = manifest;
    m.replace(m.find("\"tree.lwvt\""), 11, "\"../good/tree.lwvt\"");
    writeFile(f / "assembly.json", m);
    expectRefusal(f, "assembly.json", "the tree must be a file in the folder");
  }
  {
    const fs::path f = variant("json");
    writeFile(f / "assembly.json", "{\"format\": \"lwv assembled bundle\", ");
    expectRefusal(f, "assembly.json", "corrupt");
  }
  EXPECT_EQ(errorOf(good), "") << "the original still reads";
}

// Bricks whose checksums hold but whose contents do not fit the tree — an engine's rank-local arc
// ids left unrenumbered, a label of a branch the tree does not have — are refused naming the brick.
TEST(AssembledBundle, RefusesABrickWhoseContentsDoNotFitTheTreeNamingTheBrick) {
  TempDir dir;
  const Bundle whole = tooth();
  const std::size_t voxel = 70 + 103 * (40 + 94 * 100);  // brick (2, 1, 3) of 32
  {
    Bundle local = whole;
    local.voxelSegment[voxel] = static_cast<std::uint32_t>(whole.decomposition.segmentBranch.size());
    lwv::kernel::writeAssembledBundle(local, dir.path() / "segment", 32);
    const std::string e = errorOf(dir.path() / "segment");
    EXPECT_NE(e.find("2_1_3.lwvk"), std::string::npos) << e;
    EXPECT_NE(e.find("is not one of the tree's"), std::string::npos) << e;
  }
  {
    Bundle local = whole;
    local.labels[voxel] = static_cast<lwv::BranchId>(whole.branches.size());
    lwv::kernel::writeAssembledBundle(local, dir.path() / "label", 32);
    const std::string e = errorOf(dir.path() / "label");
    EXPECT_NE(e.find("2_1_3.lwvk"), std::string::npos) << e;
    EXPECT_NE(e.find("is not one of the 24 branches"), std::string::npos) << e;
  }
}

// A volume command given an assembled bundle says what it is, as for a bundle file.
TEST(AssembledBundle, IsNotTakenForADicomFolder) {
  TempDir dir;
  lwv::kernel::writeAssembledBundle(tooth(), dir.path() / "cut", 64);
  try {
    lwv::kernel::readVolume(dir.path() / "cut");
    ADD_FAILURE() << "an assembled bundle is no volume";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("an assembled lwv bundle"), std::string::npos) << e.what();
  }
}

namespace {

// LWV_MEMORY_LIMIT for one scope (the guard reads it at every check).
struct MemoryLimit {
  explicit MemoryLimit(std::uint64_t bytes) { setenv("LWV_MEMORY_LIMIT", std::to_string(bytes).c_str(), 1); }
  ~MemoryLimit() { unsetenv("LWV_MEMORY_LIMIT"); }
};

}  // namespace

// Issue 28 item 2: a format 3 bundle's bricks are decoded from the file mapped into memory, so
// reading needs its arrays (1 + 4 + 2 B per voxel) and its lists (each held twice while read) and
// no copy of a compressed section, as before; the whole file and the assembled folder alike.
TEST(AssembledBundle, ReadingNeedsTheArraysAndTheListsAndNoCompressedSection) {
  TempDir dir;
  const Bundle whole = tooth();
  lwv::kernel::writeBundle(whole, dir.path() / "tooth.lwv");
  lwv::kernel::writeAssembledBundle(whole, dir.path() / "cut", 32);
  const std::uint64_t arrays = whole.volume.size() * 7;
  const std::uint64_t lists = 2 * (whole.decomposition.segmentBranch.size() * 4 + whole.decomposition.branches.size() * 72 +
                                   whole.decomposition.grown.size() * 12);
  const std::uint64_t brick = 32ull * 32 * 32 * 4;  // the folder reader's one block of segments
  {
    MemoryLimit limit(arrays + lists);
    EXPECT_NO_THROW(lwv::kernel::readBundle(dir.path() / "tooth.lwv"));
  }
  {
    MemoryLimit limit(arrays + lists - 1);
    EXPECT_NE(errorOf(dir.path() / "tooth.lwv").find("not enough memory: reading the bundle needs"), std::string::npos);
  }
  {
    MemoryLimit limit(arrays + lists + brick);
    EXPECT_NO_THROW(lwv::kernel::readBundle(dir.path() / "cut"));
  }
  {
    MemoryLimit limit(arrays + lists + brick - 1);
    EXPECT_NE(errorOf(dir.path() / "cut").find("not enough memory: reading the bundle needs"), std::string::npos);
  }
}
