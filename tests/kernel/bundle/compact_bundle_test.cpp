// Compact bundles (issue 28 item 2): the per-voxel arrays by bricks compressed with zstd
// (bundle/bricked_array.hpp), bundle format 3, and the formats before it still read.
#include <gtest/gtest.h>

#include <cmath>

#include "bundle/bricked_array.hpp"
#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "temp_dir.hpp"

namespace bricks = lwv::kernel::bricks;
using lwv::kernel::Bundle;
using lwv::kernel::InputError;
using lwv::test::readFile;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

// 70 × 66 × 5: 2 × 2 × 1 bricks of 64³, three of them cut at the far faces.
constexpr lwv::Dims kDims{70, 66, 5};

std::vector<std::uint32_t> numbered() {  // each voxel holds its own index: every misplaced byte shows
  std::vector<std::uint32_t> v(lwv::voxelCount(kDims));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint32_t>(i * 2654435761u);
  return v;
}

Bundle ripples() {
  std::vector<double> values(lwv::voxelCount(kDims));
  for (std::uint32_t z = 0; z < kDims[2]; ++z)
    for (std::uint32_t y = 0; y < kDims[1]; ++y)
      for (std::uint32_t x = 0; x < kDims[0]; ++x)
        values[lwv::voxelIndex(kDims, x, y, z)] = 120 + 60 * std::sin(0.31 * x) * std::cos(0.23 * y) + 20 * std::sin(1.1 * z);
  return lwv::kernel::makeBundle(lwv::kernel::makeVolume(kDims, lwv::ScalarType::UInt8, values, {1, 1, 1}), "ripples.raw",
                                 {12, 0.0, lwv::kernel::topology::Measure::Persistence});
}

void expectSame(const Bundle& a, const Bundle& b) {
  EXPECT_EQ(a.volume.bytes, b.volume.bytes);
  EXPECT_EQ(a.voxelSegment, b.voxelSegment);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.decomposition.segmentBranch, b.decomposition.segmentBranch);
  ASSERT_EQ(a.decomposition.branches.size(), b.decomposition.branches.size());
  for (std::size_t i = 0; i < a.decomposition.branches.size(); ++i) {
    EXPECT_EQ(a.decomposition.branches[i].extremum, b.decomposition.branches[i].extremum);
    EXPECT_EQ(a.decomposition.branches[i].hypervolume, b.decomposition.branches[i].hypervolume);
  }
  EXPECT_EQ(a.decomposition.grown.size(), b.decomposition.grown.size());
  EXPECT_EQ(a.branches.size(), b.branches.size());
}

std::string errorOf(const std::filesystem::path& p) {
  try {
    lwv::kernel::readBundle(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BrickedArray, DecodesToTheArrayWhateverTheThreadsAndEveryBrickReadsAlone) {
  const auto array = numbered();
  const std::string one = bricks::encode(array.data(), 4, kDims, {1, 1});
  const std::string two = bricks::encode(array.data(), 4, kDims, {1, 2});
  EXPECT_EQ(one, two) << "the payload does not depend on the threads";
  std::vector<std::uint32_t> back(array.size());
  bricks::decode(one, back.data(), 4, kDims, "TEST", "t.lwv");
  EXPECT_EQ(back, array);
  // Brick 3 is the one at x 64..69, y 64..65, z 0..4: its voxels in x-fastest order.
  const auto brick = bricks::decodeBrick(one, 3, 4, kDims, "TEST", "t.lwv");
  ASSERT_EQ(brick.size(), 6u * 2 * 5 * 4);
  std::size_t k = 0;
  for (std::uint32_t z = 0; z < 5; ++z)
    for (std::uint32_t y = 64; y < 66; ++y)
      for (std::uint32_t x = 64; x < 70; ++x, ++k) {
        std::uint32_t value;
        std::memcpy(&value, brick.data() + 4 * k, 4);
        EXPECT_EQ(value, array[lwv::voxelIndex(kDims, x, y, z)]) << x << " " << y << " " << z;
      }
}

TEST(BrickedArray, APayloadOfAnotherArrayOrWithACorruptBrickIsRefusedNamingTheSectionAndTheBrick) {
  const auto array = numbered();
  std::string payload = bricks::encode(array.data(), 4, kDims);
  std::vector<std::uint32_t> back(array.size());
  const auto error = [&](const std::string& p, std::size_t size, lwv::Dims dims) {
    try {
      bricks::decode(p, back.data(), size, dims, "SEGM", "t.lwv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(payload, 2, kDims).find("t.lwv: corrupt: section 'SEGM' holds elements of another size"), std::string::npos);
  EXPECT_NE(error(payload, 4, {70, 66, 65}).find("wrong brick count"), std::string::npos) << "checked before anything is written";
  EXPECT_NE(error(payload.substr(0, payload.size() - 1), 4, kDims).find("section 'SEGM'"), std::string::npos);
  payload[payload.size() - 10] = static_cast<char>(payload[payload.size() - 10] ^ 4);  // inside the last brick
  EXPECT_NE(error(payload, 4, kDims).find("checksum mismatch in section 'SEGM' (brick 3)"), std::string::npos)
      << error(payload, 4, kDims);
}

TEST(BrickedArray, ListsRoundTripInRunsAndRefuseMoreElementsThanTheBundleCanHold) {
  std::vector<std::uint32_t> list(300000);
  for (std::size_t i = 0; i < list.size(); ++i) list[i] = static_cast<std::uint32_t>(i / 7);
  const std::string payload = bricks::encodeList(list.data(), 4, list.size());
  const std::string back = bricks::decodeList(payload, 4, list.size(), "SEGB", "t.lwv");
  ASSERT_EQ(back.size(), list.size() * 4);
  EXPECT_EQ(std::memcmp(back.data(), list.data(), back.size()), 0);
  EXPECT_THROW(bricks::decodeList(payload, 4, list.size() - 1, "SEGB", "t.lwv"), InputError);
  EXPECT_EQ(bricks::decodeList(bricks::encodeList(nullptr, 4, 0), 4, 10, "SEGB", "t.lwv"), "");
}

// Format 3 holds what format 2 held, smaller; a format 2 bundle (as lwv wrote before issue 28)
// reads to the same bundle.
TEST(CompactBundle, Format3ReadsBackAsFormat2DidAndIsSmaller) {
  TempDir dir;
  const Bundle b = ripples();
  lwv::kernel::writeBundle(b, dir / "new.lwv");
  lwv::kernel::BundleWriteOptions raw;
  raw.version = 2;
  lwv::kernel::writeBundle(b, dir / "old.lwv", raw);
  const std::string bytes = readFile(dir / "new.lwv"), old = readFile(dir / "old.lwv");
  EXPECT_EQ(bytes[8], 3) << "format version 3";
  EXPECT_EQ(old[8], 2);
  EXPECT_LT(bytes.size() * 3, old.size()) << bytes.size() << " vs " << old.size();
  expectSame(lwv::kernel::readBundle(dir / "new.lwv"), b);
  expectSame(lwv::kernel::readBundle(dir / "old.lwv"), b);
  // Any flipped byte of the compressed file is caught.
  for (std::size_t at = 16; at < bytes.size(); at += bytes.size() / 41) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x20);
    writeFile(dir / "flip.lwv", flipped);
    EXPECT_FALSE(errorOf(dir / "flip.lwv").empty()) << "flip at " << at;
  }
}
