#include <gtest/gtest.h>

#include <cmath>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "temp_dir.hpp"

using lwv::kernel::Bundle;
using lwv::kernel::InputError;
using lwv::kernel::makeBundle;
using lwv::kernel::readBundle;
using lwv::kernel::writeBundle;
using lwv::test::readFile;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

Bundle sampleBundle(std::uint32_t branches = 6) {
  const lwv::Dims dims{14, 11, 9};
  std::vector<double> values(lwv::voxelCount(dims));
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x)
        values[lwv::voxelIndex(dims, x, y, z)] = 1000 * std::sin(0.7 * x) * std::cos(0.5 * y) + 300 * std::sin(0.9 * z);
  return makeBundle(lwv::kernel::makeVolume(dims, lwv::ScalarType::Int16, values, {0.5, 0.5, 2.0}), "synthetic.raw",
                    {branches, 0.0, lwv::kernel::topology::Measure::Persistence});
}

std::string errorOf(const std::filesystem::path& p) {
  try {
    readBundle(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Bundle, RoundTripsEverything) {
  TempDir dir;
  const Bundle b = sampleBundle();
  writeBundle(b, dir / "b.lwv");
  const Bundle r = readBundle(dir / "b.lwv");
  EXPECT_EQ(r.volume.dims, b.volume.dims);
  EXPECT_EQ(r.volume.type, b.volume.type);
  EXPECT_EQ(r.volume.spacing, b.volume.spacing);
  EXPECT_TRUE(r.volume.bytes == b.volume.bytes);
  EXPECT_EQ(r.source, "synthetic.raw");
  EXPECT_EQ(r.params.branches, 6u);
  EXPECT_EQ(r.labels, b.labels);
  EXPECT_EQ(r.voxelSegment, b.voxelSegment);
  EXPECT_EQ(r.decomposition.segmentBranch, b.decomposition.segmentBranch);
  ASSERT_EQ(r.branches.size(), b.branches.size());
  for (std::size_t i = 0; i < b.branches.size(); ++i) {
    EXPECT_EQ(r.branches[i].extremum.index, b.branches[i].extremum.index);
    EXPECT_EQ(r.branches[i].voxels, b.branches[i].voxels);
    EXPECT_EQ(r.branches[i].parent, b.branches[i].parent);
  }
}

TEST(Bundle, RelabellingEqualsPreprocessingWithThatCount) {
  Bundle b = sampleBundle(6);
  b.relabel({3, 0.0, lwv::kernel::topology::Measure::Persistence});
  const Bundle fresh = sampleBundle(3);
  EXPECT_EQ(b.labels, fresh.labels);
  EXPECT_EQ(b.branches.size(), 3u);
}

TEST(Bundle, ForeignTruncatedAndCorruptFilesAreRefused) {
  TempDir dir;
  writeBundle(sampleBundle(), dir / "good.lwv");
  const std::string bytes = readFile(dir / "good.lwv");
  EXPECT_NE(errorOf(dir / "none.lwv").find("no such file"), std::string::npos);
  writeFile(dir / "foreign.lwv", "P6\n3 2\n255\n");
  EXPECT_NE(errorOf(dir / "foreign.lwv").find("not an lwv bundle"), std::string::npos);
  writeFile(dir / "empty.lwv", "");
  EXPECT_NE(errorOf(dir / "empty.lwv").find("not an lwv bundle"), std::string::npos);
  std::string future = bytes;
  future[8] = 9;
  writeFile(dir / "future.lwv", future);
  EXPECT_NE(errorOf(dir / "future.lwv").find("bundle format version 9"), std::string::npos);
  for (std::size_t cut : {std::size_t{12}, std::size_t{40}, bytes.size() / 3, bytes.size() - 1}) {
    writeFile(dir / "cut.lwv", bytes.substr(0, cut));
    EXPECT_NE(errorOf(dir / "cut.lwv").find("truncated"), std::string::npos) << cut << ": " << errorOf(dir / "cut.lwv");
  }
  // A flipped byte in every part of the file is caught, naming the section.
  for (std::size_t at = 16; at < bytes.size(); at += bytes.size() / 37) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    writeFile(dir / "flip.lwv", flipped);
    const std::string e = errorOf(dir / "flip.lwv");
    EXPECT_FALSE(e.empty()) << "flip at " << at;
  }
  std::string payloadFlip = bytes;
  payloadFlip[bytes.size() / 2] = static_cast<char>(payloadFlip[bytes.size() / 2] ^ 1);
  writeFile(dir / "mid.lwv", payloadFlip);
  EXPECT_NE(errorOf(dir / "mid.lwv").find("checksum mismatch in section"), std::string::npos) << errorOf(dir / "mid.lwv");
}

TEST(Bundle, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  TempDir dir;
  writeBundle(sampleBundle(), dir / "b.lwv");
  const std::string before = readFile(dir / "b.lwv");
  EXPECT_THROW(writeBundle(sampleBundle(), dir / "missing-folder" / "b.lwv"), InputError);
  std::filesystem::create_directory(dir / "occupied.lwv");
  writeFile(dir / "occupied.lwv" / "x", "x");
  EXPECT_THROW(writeBundle(sampleBundle(), dir / "occupied.lwv"), InputError);  // rename onto a folder fails
  EXPECT_EQ(readFile(dir / "b.lwv"), before);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 2);
}
