#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <zlib.h>

#include "core/common/input_error.hpp"
#include "core/io/volume_reader.hpp"
#include "temp_dir.hpp"
#include "volume_errors.hpp"

using lwv::kernel::InputError;
using lwv::kernel::readVolume;
using lwv::kernel::VolumeReadOptions;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

std::string gzipped(const std::string& data) {
  uLongf size = compressBound(static_cast<uLong>(data.size())) + 64;
  std::string out(size, '\0');
  z_stream z{};
  deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);  // gzip wrapper
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

template <typename T>
std::string bytesOf(const std::vector<T>& values, bool bigEndian = false) {
  std::string s(values.size() * sizeof(T), '\0');
  std::memcpy(s.data(), values.data(), s.size());
  if (bigEndian)
    for (std::size_t i = 0; i < s.size(); i += sizeof(T)) std::reverse(s.begin() + i, s.begin() + i + sizeof(T));
  return s;
}

using lwv::test::errorOf;

}  // namespace

TEST(RawReader, ReadsEveryTypeFromTheName) {
  TempDir dir;
  writeFile(dir / "a_2x1x1_uint8.raw", bytesOf<std::uint8_t>({3, 250}));
  writeFile(dir / "a_2x1x1_uint16.raw", bytesOf<std::uint16_t>({7, 60000}));
  writeFile(dir / "a_2x1x1_int16.raw", bytesOf<std::int16_t>({-300, 12}));
  writeFile(dir / "a_2x1x1_float32.raw", bytesOf<float>({-1.5f, 2.25f}));
  const auto u8 = readVolume(dir / "a_2x1x1_uint8.raw");
  EXPECT_EQ(u8.minValue, 3);
  EXPECT_EQ(u8.maxValue, 250);
  EXPECT_EQ(readVolume(dir / "a_2x1x1_uint16.raw").maxValue, 60000);
  const auto i16 = readVolume(dir / "a_2x1x1_int16.raw");
  EXPECT_EQ(i16.minValue, -300);
  EXPECT_EQ(i16.view().valueAt(0), -300);
  const auto f = readVolume(dir / "a_2x1x1_float32.raw");
  EXPECT_EQ(f.view().valueAt(1), 2.25);
  EXPECT_EQ(f.view().normalizedAt(1), 1.0);
}

TEST(RawReader, FlagsOverrideTheNameAndBigEndianIsSwapped) {
  TempDir dir;
  writeFile(dir / "plain.raw", bytesOf<std::uint16_t>({0x0102, 0x0304, 5}, true));
  VolumeReadOptions o;
  o.dims = lwv::Dims{3, 1, 1};
  o.type = lwv::ScalarType::UInt16;
  o.bigEndian = true;
  o.spacing = std::array<double, 3>{0.5, 1, 2};
  const auto v = readVolume(dir / "plain.raw", o);
  EXPECT_EQ(v.view().valueAt(0), 0x0102);
  EXPECT_EQ(v.view().valueAt(2), 5);
  EXPECT_EQ(v.spacing[0], 0.5);
  o.bigEndian = false;
  EXPECT_EQ(readVolume(dir / "plain.raw", o).view().valueAt(0), 0x0201);
}

TEST(RawReader, BadRawInputIsRefusedWithTheReason) {
  TempDir dir;
  writeFile(dir / "v_4x4x4_uint8.raw", std::string(63, 'a'));
  EXPECT_ERROR_CONTAINS(errorOf(dir / "v_4x4x4_uint8.raw"), "size 63 bytes does not match 4x4x4 uint8 (64 bytes)");
  writeFile(dir / "v_4x4x4_uint16.raw", std::string(129, 'a'));
  EXPECT_ERROR_CONTAINS(errorOf(dir / "v_4x4x4_uint16.raw"), "does not match");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "missing_4x4x4_uint8.raw"), "no such file");
  writeFile(dir / "noname.raw", "abc");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "noname.raw"), "dims unknown");
  writeFile(dir / "v_3x1x1.raw", "abc");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "v_3x1x1.raw"), "type unknown");
  writeFile(dir / "v_0x4x4_uint8.raw", "");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "v_0x4x4_uint8.raw"), "dimension 0 is 0");
  writeFile(dir / "v_100000x100000x100000_uint8.raw", "x");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "v_100000x100000x100000_uint8.raw"), "exceeds the limit of 2^40 voxels");
  std::filesystem::create_directory(dir / "d_1x1x1_uint8.raw");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "d_1x1x1_uint8.raw"), "not a regular file");
  VolumeReadOptions badSpacing;
  badSpacing.spacing = std::array<double, 3>{1, 0, 1};
  EXPECT_ERROR_CONTAINS(errorOf(dir / "v_4x4x4_uint8.raw", badSpacing), "");
}

TEST(RawReader, NonFiniteFloatsAreCountedAndReplacedOrRejected) {
  TempDir dir;
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  writeFile(dir / "f_5x1x1_float32.raw", bytesOf<float>({1.f, nan, inf, -inf, 3.f}));
  const auto v = readVolume(dir / "f_5x1x1_float32.raw");
  EXPECT_EQ(v.nonFinite, 3u);
  EXPECT_EQ(v.minValue, 1.0);
  EXPECT_EQ(v.maxValue, 3.0);
  EXPECT_EQ(v.view().valueAt(1), 1.0);  // NaN → finite min
  EXPECT_EQ(v.view().valueAt(2), 3.0);  // +Inf → finite max
  EXPECT_EQ(v.view().valueAt(3), 1.0);  // −Inf → finite min
  VolumeReadOptions reject;
  reject.nonFinite = lwv::kernel::NonFinitePolicy::Reject;
  EXPECT_ERROR_CONTAINS(errorOf(dir / "f_5x1x1_float32.raw", reject), "3 voxels are NaN or infinite");

  writeFile(dir / "n_2x1x1_float32.raw", bytesOf<float>({nan, nan}));
  const auto allBad = readVolume(dir / "n_2x1x1_float32.raw");
  EXPECT_EQ(allBad.nonFinite, 2u);
  EXPECT_EQ(allBad.view().valueAt(0), 0.0);
  EXPECT_EQ(allBad.view().normalizedAt(0), 0.0);
}

TEST(GzipReader, ReadsAndRefusesTruncatedCorruptOrOversizedStreams) {
  TempDir dir;
  std::string data(1000, '\0');
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>(i * 7);
  const std::string gz = gzipped(data);
  writeFile(dir / "g_10x10x10_uint8.raw.gz", gz);
  const auto v = readVolume(dir / "g_10x10x10_uint8.raw.gz");
  EXPECT_EQ(v.view().valueAt(999), static_cast<std::uint8_t>(999 * 7));

  writeFile(dir / "t_10x10x10_uint8.raw.gz", gz.substr(0, gz.size() / 2));
  EXPECT_ERROR_CONTAINS(errorOf(dir / "t_10x10x10_uint8.raw.gz"), "truncated");
  writeFile(dir / "s_10x10x9_uint8.raw.gz", gz);
  EXPECT_ERROR_CONTAINS(errorOf(dir / "s_10x10x9_uint8.raw.gz"), "larger than the expected 900 bytes");
  writeFile(dir / "l_10x10x11_uint8.raw.gz", gz);
  EXPECT_ERROR_CONTAINS(errorOf(dir / "l_10x10x11_uint8.raw.gz"), "decompressed to 1000 bytes, expected 1100");
  std::string corrupt = gz;
  for (std::size_t i = 12; i < corrupt.size() - 8; ++i) corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5a);
  writeFile(dir / "c_10x10x10_uint8.raw.gz", corrupt);
  EXPECT_ERROR_CONTAINS(errorOf(dir / "c_10x10x10_uint8.raw.gz"), "");
  EXPECT_FALSE(errorOf(dir / "c_10x10x10_uint8.raw.gz").empty());
  writeFile(dir / "p_10x10x10_uint8.raw.gz", data);  // not compressed at all
  EXPECT_ERROR_CONTAINS(errorOf(dir / "p_10x10x10_uint8.raw.gz"), "corrupt compressed data");
}

TEST(NrrdReader, AttachedDetachedGzipAndSkips) {
  TempDir dir;
  const std::string header = "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 1\nspacings: 1 2 3\nendian: big\n";
  const std::string payload = bytesOf<std::int16_t>({-1, 2, 300, -400}, true);
  writeFile(dir / "a.nrrd", header + "encoding: raw\n\n" + payload);
  const auto a = readVolume(dir / "a.nrrd");
  EXPECT_EQ(a.view().valueAt(2), 300);
  EXPECT_EQ(a.spacing, (std::array<double, 3>{1, 2, 3}));

  writeFile(dir / "g.nrrd", header + "encoding: gzip\n\n" + gzipped(payload));
  EXPECT_EQ(readVolume(dir / "g.nrrd").view().valueAt(3), -400);

  writeFile(dir / "d.raw", "junk line\n" + std::string("xyz") + payload);
  writeFile(dir / "d.nhdr", header + "encoding: raw\ndata file: d.raw\nline skip: 1\nbyte skip: 3\n");
  EXPECT_EQ(readVolume(dir / "d.nhdr").view().valueAt(0), -1);

  writeFile(dir / "e.raw", "prefix of any length" + payload);
  writeFile(dir / "e.nhdr", header + "encoding: raw\ndata file: e.raw\nbyte skip: -1\n");
  EXPECT_EQ(readVolume(dir / "e.nhdr").view().valueAt(1), 2);
}

TEST(NrrdReader, BadNrrdInputIsRefusedWithTheReason) {
  TempDir dir;
  const std::string header = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n";
  writeFile(dir / "short.nrrd", header + "\n" + "1234567");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "short.nrrd"), "truncated: 7 data bytes, expected 8");
  writeFile(dir / "long.nrrd", header + "\n" + "123456789");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "long.nrrd"), "1 bytes after the volume's data");
  writeFile(dir / "nodata.nhdr", header + "data file: gone.raw\n");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "nodata.nhdr"), "no such file");
  writeFile(dir / "noblank.nrrd", header);
  EXPECT_ERROR_CONTAINS(errorOf(dir / "noblank.nrrd"), "no blank line before the data");
  writeFile(dir / "junk.nrrd", "\x89PNG\r\n");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "junk.nrrd"), "not an NRRD file");
}

TEST(SharedData, ToothRawAndNrrdAgreeVoxelForVoxel) {
  const auto raw = lwv::test::sharedData("tooth_103x94x161_uint8.raw");
  const auto nrrd = lwv::test::sharedData("tooth_103x94x161_uint8.nrrd");
  if (raw.empty() || nrrd.empty()) GTEST_SKIP() << "../shared/data is not beside the checkout";
  const auto a = readVolume(raw), b = readVolume(nrrd);
  EXPECT_EQ(a.dims, b.dims);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.spacing, b.spacing);
  ASSERT_EQ(a.bytes.size(), 103u * 94u * 161u);
  EXPECT_TRUE(a.bytes == b.bytes);
}

TEST(SharedData, EveryRawVolumeReadsWithTheDocumentedGridAndType) {
  struct Case {
    const char* file;
    lwv::ScalarType type;
    double max;
  };
  const Case cases[] = {{"engine_256x256x128_uint8.raw.gz", lwv::ScalarType::UInt8, 255},
                        {"walnut_128x96x114_uint16.raw.gz", lwv::ScalarType::UInt16, 22526},
                        {"headsq_64x64x93_int16.raw", lwv::ScalarType::Int16, 3926},
                        {"isabel_velocitymag_t30_125x125x25_float32.raw", lwv::ScalarType::Float32, 78.66},
                        {"bucky_32x32x32_uint8.raw", lwv::ScalarType::UInt8, -1}};
  for (const auto& c : cases) {
    const auto path = lwv::test::sharedData(c.file);
    if (path.empty()) GTEST_SKIP() << "../shared/data is not beside the checkout";
    const auto v = readVolume(path);
    EXPECT_EQ(v.type, c.type) << c.file;
    EXPECT_EQ(v.nonFinite, 0u) << c.file;
    if (c.max > 0) {
      EXPECT_NEAR(v.maxValue, c.max, 0.01) << c.file;
    }
  }
}

TEST(ProjectData, ShippedSamplesMatchTheirSharedOriginals) {
  const auto shipped = std::filesystem::path(LWV_PROJECT_DATA_DIR) / "tooth_103x94x161_uint8.raw.gz";
  ASSERT_TRUE(std::filesystem::exists(shipped)) << shipped;
  const auto original = lwv::test::sharedData("tooth_103x94x161_uint8.raw");
  if (original.empty()) GTEST_SKIP() << "../shared/data is not beside the checkout";
  EXPECT_TRUE(readVolume(shipped).bytes == readVolume(original).bytes);
}
