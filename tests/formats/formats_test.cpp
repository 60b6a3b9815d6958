// The format readers against files written by the formats' own libraries (MetaIO, the NIfTI C
// library) and by pydicom (tests/formats/write_dicom_series.py): grids, spacing, real units,
// orientation, and every refusal the issue names, with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include <lwv/camera.hpp>
#include <metaImage.h>
#include <nifti2_io.h>

#include "core/common/input_error.hpp"
#include "dicom_transcode.hpp"
#include "core/io/dicom/dicom_series.hpp"
#include "core/io/dicom/slice_geometry.hpp"
#include "core/io/volume_reader.hpp"
#include "bundle/bundle.hpp"
#include "render/view_presets.hpp"
#include "core/volume/patient_axes.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"
#include "volume_errors.hpp"

using lwv::kernel::InputError;
using lwv::kernel::readVolume;
using lwv::kernel::Volume;
using lwv::kernel::VolumeReadOptions;
using lwv::test::TempDir;
namespace fs = std::filesystem;
namespace dicom = lwv::kernel::dicom;

namespace {

using lwv::test::errorOf;

/// A known volume: distinct values with a sign, x fastest.
std::vector<std::int16_t> knownValues(const lwv::Dims& d) {
  std::vector<std::int16_t> v(lwv::voxelCount(d));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::int16_t>(static_cast<int>((i * 37) % 1000) - 300);
  return v;
}

std::vector<double> valuesOf(const Volume& v) {
  std::vector<double> out(v.size());
  const auto view = v.view();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = view.valueAt(i);
  return out;
}

// ---- MetaImage (MetaIO's own writer) ----

void writeMetaImage(const fs::path& header, const char* dataFile, bool compressed, const lwv::Dims& d,
                    std::vector<std::int16_t> values) {
  MetaImage image(static_cast<int>(d[0]), static_cast<int>(d[1]), static_cast<int>(d[2]), 0.5, 0.75, 2.0, MET_SHORT,
                  1, values.data());
  image.CompressedData(compressed);
  const double matrix[9] = {0, 1, 0, -1, 0, 0, 0, 0, 1};  // rows: the directions of the index axes
  image.TransformMatrix(matrix);
  const double offset[3] = {10, -20, 30};
  image.Offset(offset);
  ASSERT_TRUE(image.Write(header.c_str(), dataFile));
}

TEST(MetaImageReader, ReadsMhaAndMhdCompressedOrNot) {
  TempDir dir;
  const lwv::Dims d{5, 4, 3};
  const auto values = knownValues(d);
  writeMetaImage(dir / "a.mha", nullptr, false, d, values);
  writeMetaImage(dir / "b.mha", nullptr, true, d, values);
  writeMetaImage(dir / "c.mhd", "c.raw", false, d, values);
  writeMetaImage(dir / "d.mhd", "d.zraw", true, d, values);
  for (const char* name : {"a.mha", "b.mha", "c.mhd", "d.mhd"}) {
    SCOPED_TRACE(name);
    const Volume v = readVolume(dir / name);
    EXPECT_EQ(v.dims, d);
    EXPECT_EQ(v.type, lwv::ScalarType::Int16);
    EXPECT_EQ(v.spacing, (std::array<double, 3>{0.5, 0.75, 2.0}));
    EXPECT_EQ(valuesOf(v), std::vector<double>(values.begin(), values.end()));
    EXPECT_TRUE(v.orientation.patient);
    EXPECT_EQ(v.orientation.axis(0), (std::array<double, 3>{0, 1, 0}));
    EXPECT_EQ(v.orientation.axis(1), (std::array<double, 3>{-1, 0, 0}));
    EXPECT_EQ(v.orientation.origin, (std::array<double, 3>{10, -20, 30}));
  }
}

TEST(MetaImageReader, RefusesBadHeadersWithTheReason) {
  TempDir dir;
  lwv::test::writeFile(dir / "nodims.mha", "ObjectType = Image\nNDims = 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "nodims.mha"), "nodims.mha: ");
  EXPECT_EQ(errorOf(dir / "nodims.mha").find("dims unknown"), std::string::npos);
  lwv::test::writeFile(dir / "short.mha", "ObjectType = Image\nNDims = 3\nDimSize = 100 100 100\nElementType = "
                                          "MET_UCHAR\nElementDataFile = LOCAL\nabc");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "short.mha"), "truncated");
  lwv::test::writeFile(dir / "huge.mha", "ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\n"
                                         "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "huge.mha"), "exceeds the limit");
  lwv::test::writeFile(dir / "rgb.mha", "ObjectType = Image\nNDims = 3\nDimSize = 1 1 1\nElementNumberOfChannels = "
                                        "3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nabc");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "rgb.mha"), "3 channels");
  lwv::test::writeFile(dir / "nodata.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\n"
                                           "ElementType = MET_UCHAR\nElementDataFile = gone.raw\n");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "nodata.mhd"), "gone.raw is missing");
  // MetaIO loops forever on a negative NDims (found by tests/fuzz): its process is stopped.
  lwv::test::writeFile(dir / "loops.mha", "ObjectType = Image\nNDims =-3\nDimSize = 2 2 2\nElementType = MET_SHORT\n"
                                          "ElementDataFile = LOCAL\n");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "loops.mha"), "not a readable MetaImage header");
}

// ---- NIfTI (the NIfTI library's own writer) ----

void writeNifti(const fs::path& file, const lwv::Dims& d, std::int64_t frames, double slope, double intercept) {
  const std::int64_t dims[8] = {frames > 1 ? 4 : 3, d[0], d[1], d[2], frames, 1, 1, 1};
  nifti_image* nim = nifti_make_new_nim(dims, DT_INT16, 1);
  ASSERT_NE(nim, nullptr);
  const auto values = knownValues(d);
  for (std::int64_t f = 0; f < frames; ++f)
    for (std::size_t i = 0; i < values.size(); ++i)
      static_cast<std::int16_t*>(nim->data)[f * static_cast<std::int64_t>(values.size()) + static_cast<std::int64_t>(i)] =
          static_cast<std::int16_t>(values[i] + f);
  nim->dx = nim->pixdim[1] = 1.5;
  nim->dy = nim->pixdim[2] = 2.0;
  nim->dz = nim->pixdim[3] = 3.0;
  nim->scl_slope = slope;
  nim->scl_inter = intercept;
  // sform: RAS axes x → −y (posterior→… ) to test the turn into LPS: i along R→L flipped.
  nim->sform_code = 1;
  nim->sto_xyz = nifti_dmat44{};
  nim->sto_xyz.m[0][0] = -1.5;  // i towards the left (RAS −x): LPS +x
  nim->sto_xyz.m[1][1] = 2.0;   // j anterior (RAS +y): LPS −y
  nim->sto_xyz.m[2][2] = 3.0;   // k superior
  nim->sto_xyz.m[0][3] = 90;
  nim->sto_xyz.m[1][3] = -126;
  nim->sto_xyz.m[2][3] = -72;
  nim->sto_xyz.m[3][3] = 1;
  ASSERT_EQ(nifti_set_filenames(nim, file.c_str(), 0, 1), 0);
  nifti_image_write(nim);
  nifti_image_free(nim);
}

TEST(NiftiReader, ReadsNiiGzAndPairsWithScaling) {
  TempDir dir;
  const lwv::Dims d{6, 5, 4};
  const auto values = knownValues(d);
  writeNifti(dir / "plain.nii", d, 1, 0.0, 0.0);
  writeNifti(dir / "scaled.nii.gz", d, 1, 2.0, -1024.0);
  writeNifti(dir / "pair.hdr", d, 1, 0.5, 0.0);
  const Volume plain = readVolume(dir / "plain.nii");
  EXPECT_EQ(plain.dims, d);
  EXPECT_EQ(plain.type, lwv::ScalarType::Int16);
  EXPECT_EQ(plain.spacing, (std::array<double, 3>{1.5, 2.0, 3.0}));
  EXPECT_EQ(valuesOf(plain), std::vector<double>(values.begin(), values.end()));
  EXPECT_TRUE(plain.orientation.patient);
  EXPECT_EQ(plain.orientation.axis(0), (std::array<double, 3>{1, 0, 0}));   // RAS −x = LPS +x
  EXPECT_EQ(plain.orientation.axis(1), (std::array<double, 3>{0, -1, 0}));  // RAS +y = LPS −y
  EXPECT_EQ(plain.orientation.origin, (std::array<double, 3>{-90, 126, -72}));

  const Volume scaled = readVolume(dir / "scaled.nii.gz");
  EXPECT_EQ(scaled.type, lwv::ScalarType::Int16);  // integer scaling that fits stays int16
  for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(scaled.view().valueAt(i), 2.0 * values[i] - 1024.0);
  const Volume pair = readVolume(dir / "pair.img");
  EXPECT_EQ(pair.type, lwv::ScalarType::Float32);  // 0.5 · x needs a float
  EXPECT_EQ(pair.view().valueAt(1), 0.5 * values[1]);
}

TEST(NiftiReader, FourDimensionalFilesNeedAFrame) {
  TempDir dir;
  const lwv::Dims d{3, 3, 2};
  writeNifti(dir / "fmri.nii", d, 4, 0.0, 0.0);
  EXPECT_ERROR_CONTAINS(errorOf(dir / "fmri.nii"), "4-D image of 4 frames: choose one with --frame 0..3");
  VolumeReadOptions o;
  o.frame = 2;
  const Volume v = readVolume(dir / "fmri.nii", o);
  EXPECT_EQ(v.view().valueAt(0), knownValues(d)[0] + 2);
  o.frame = 4;
  EXPECT_ERROR_CONTAINS(errorOf(dir / "fmri.nii", o), "past its 4 frames");
}

TEST(NiftiReader, RefusesBadFilesWithTheReason) {
  TempDir dir;
  lwv::test::writeFile(dir / "junk.nii", std::string(400, 'x'));
  EXPECT_ERROR_CONTAINS(errorOf(dir / "junk.nii"), "not a readable NIfTI");
  writeNifti(dir / "cut.nii", {20, 20, 20}, 1, 0, 0);
  fs::resize_file(dir / "cut.nii", 2000);
  EXPECT_ERROR_CONTAINS(errorOf(dir / "cut.nii"), "truncated");
}

TEST(NiftiReader, ReadsTheSharedMniTemplate) {
  const fs::path file = fs::path(LWV_SHARED_DATA_DIR) / "avg152T1_RL_nifti.nii.gz";
  if (!fs::exists(file)) GTEST_SKIP() << "no " << file;
  const Volume v = readVolume(file);
  EXPECT_EQ(v.dims, (lwv::Dims{91, 109, 91}));
  EXPECT_EQ(v.spacing, (std::array<double, 3>{2, 2, 2}));
  EXPECT_TRUE(v.orientation.patient);
}

// ---- DICOM geometry alone ----

std::vector<dicom::SliceHeader> axialSlices(int n, double step) {
  std::vector<dicom::SliceHeader> s(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    s[static_cast<std::size_t>(k)].position = {-10, -20, 5 + step * k};
    s[static_cast<std::size_t>(k)].rows = 4;
    s[static_cast<std::size_t>(k)].columns = 3;
    s[static_cast<std::size_t>(k)].pixelSpacing = {0.8, 0.7};
  }
  return s;
}

std::string geometryError(const std::vector<dicom::SliceHeader>& s) {
  try {
    dicom::arrangeSlices(s, "S");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DicomSliceGeometry, SortsByPositionAlongTheNormal) {
  auto s = axialSlices(5, -2.5);  // positions decreasing in file order
  std::swap(s[1], s[3]);
  const auto g = dicom::arrangeSlices(s, "S");
  EXPECT_EQ(g.order, (std::vector<std::size_t>{4, 1, 2, 3, 0}));
  EXPECT_EQ(g.dims, (lwv::Dims{3, 4, 5}));
  EXPECT_DOUBLE_EQ(g.spacing[0], 0.7);
  EXPECT_DOUBLE_EQ(g.spacing[1], 0.8);
  EXPECT_DOUBLE_EQ(g.spacing[2], 2.5);
  EXPECT_EQ(g.orientation.origin, (std::array<double, 3>{-10, -20, -5}));
}

TEST(DicomSliceGeometry, RefusesIrregularSeriesWithTheReason) {
  auto missing = axialSlices(6, 2.0);
  missing.erase(missing.begin() + 3);
  EXPECT_ERROR_CONTAINS(geometryError(missing), "missing slices");
  auto unequal = axialSlices(6, 2.0);
  unequal[3].position[2] += 0.3;
  EXPECT_ERROR_CONTAINS(geometryError(unequal), "unequal slice spacing");
  auto tilted = axialSlices(6, 2.0);
  for (std::size_t k = 0; k < tilted.size(); ++k) tilted[k].position[1] += 0.5 * static_cast<double>(k);
  EXPECT_ERROR_CONTAINS(geometryError(tilted), "gantry tilt");
  auto mixed = axialSlices(6, 2.0);
  mixed[2].orientation = {1, 0, 0, 0, 0.995, 0.0998749};
  EXPECT_ERROR_CONTAINS(geometryError(mixed), "mixed orientations");
  auto twice = axialSlices(4, 2.0);
  twice.push_back(twice[1]);
  EXPECT_ERROR_CONTAINS(geometryError(twice), "same position");
  auto sizes = axialSlices(3, 2.0);
  sizes[1].rows = 5;
  EXPECT_ERROR_CONTAINS(geometryError(sizes), "different sizes");
  auto tiny = axialSlices(3, 2.0);
  tiny[1].position[2] += 0.001;  // a scanner's rounding: within the tolerance
  EXPECT_EQ(geometryError(tiny), "");
}

// ---- DICOM series written by pydicom ----

constexpr const char* kPython = "/usr/bin/python3";

using Series = nlohmann::json;

/// Writes `series` (write_dicom_series.py's spec of each) into dir/dcm, and each one's real
/// values as UID.raw (float64); `stray` adds two files that are not DICOM.
void writeDicom(const TempDir& dir, const std::vector<Series>& series, bool stray = false) {
  const nlohmann::json spec{{"stray", stray}, {"series", series}};
  lwv::test::writeFile(dir / "spec.json", spec.dump());
  const auto r = lwv::test::runCommand(std::string(kPython) + " '" LWV_FORMATS_DIR "/write_dicom_series.py' '" +
                                       (dir / "dcm").string() + "' '" + (dir / "spec.json").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
}

std::vector<double> expectedValues(const TempDir& dir, const std::string& uid) {
  const std::string bytes = lwv::test::readFile(dir / "dcm" / (uid + ".raw"));
  std::vector<double> v(bytes.size() / 8);
  std::memcpy(v.data(), bytes.data(), v.size() * 8);
  return v;
}

bool havePydicom() {
  return lwv::test::runCommand(std::string(kPython) + " -c 'import pydicom, numpy'").exitCode == 0;
}

#define REQUIRE_PYDICOM() \
  if (!havePydicom()) GTEST_SKIP() << "python3-pydicom is not installed (scripts/install-deps.sh)"

TEST(DicomReader, ShuffledNamesAndReversedPositionsReadBackInHounsfieldUnits) {
  REQUIRE_PYDICOM();
  TempDir dir;
  const std::string uid = "1.2.826.0.1.3680043.2.1125.25.1";
  writeDicom(dir,
             {Series{{"uid", uid}, {"description", "CT head"}, {"dims", {12, 10, 7}}, {"signed", true},
                     {"intercept", -1024}, {"slope", 1}, {"reverse", true}, {"shuffle", true},
                     {"pixel_spacing", {0.8, 0.7}}, {"slice", 2.5}}},
             true);
  const Volume v = readVolume(dir / "dcm");
  EXPECT_EQ(v.dims, (lwv::Dims{12, 10, 7}));
  EXPECT_EQ(v.type, lwv::ScalarType::Int16);
  EXPECT_DOUBLE_EQ(v.spacing[0], 0.7);
  EXPECT_DOUBLE_EQ(v.spacing[1], 0.8);
  EXPECT_DOUBLE_EQ(v.spacing[2], 2.5);
  EXPECT_EQ(valuesOf(v), expectedValues(dir, uid));
  EXPECT_LT(v.minValue, -1024);  // signed stored values, shifted by the intercept
  EXPECT_TRUE(v.orientation.patient);
  EXPECT_EQ(v.orientation.origin, (std::array<double, 3>{-100, -120, 40}));
}

TEST(DicomReader, EightAndTwelveBitUnsignedAndRleCompressed) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir, {Series{{"uid", "1.2.3.25.8"}, {"dims", {9, 8, 5}}, {"bits", 8}, {"folder", "a"}},
                   Series{{"uid", "1.2.3.25.12"}, {"dims", {9, 8, 5}}, {"bits_stored", 12}, {"intercept", -1024},
                          {"folder", "b"}},
                   Series{{"uid", "1.2.3.25.16"}, {"dims", {9, 8, 5}}, {"signed", true}, {"rle", true}, {"slope", 2},
                          {"folder", "c"}}});
  const Volume u8 = readVolume(dir / "dcm" / "a");
  EXPECT_EQ(u8.type, lwv::ScalarType::UInt8);
  EXPECT_EQ(valuesOf(u8), expectedValues(dir, "1.2.3.25.8"));
  const Volume u12 = readVolume(dir / "dcm" / "b");
  EXPECT_EQ(u12.type, lwv::ScalarType::Int16);
  EXPECT_EQ(valuesOf(u12), expectedValues(dir, "1.2.3.25.12"));
  const Volume rle = readVolume(dir / "dcm" / "c");
  EXPECT_EQ(valuesOf(rle), expectedValues(dir, "1.2.3.25.16"));
}

// Compressed transfer syntaxes the library decodes: every file of an uncompressed series
// re-encoded by GDCM's encoders reads back to the same voxels, for 8-bit unsigned, 12-bit
// and 16-bit signed (rescaled) pixels. (At least 32×24 pixels: Debian's OpenJPEG crashes encoding
// a JPEG 2000 image of 9×8.)
TEST(DicomReader, JpegLosslessJpeg2000JpegLsAndRleReadBackToTheUncompressedVoxels) {
  REQUIRE_PYDICOM();
  using lwv::test::DicomCompression;
  TempDir dir;
  const std::vector<std::pair<std::string, Series>> kinds{
      {"u8", Series{{"uid", "1.2.25.40.8"}, {"dims", {32, 24, 4}}, {"bits", 8}, {"folder", "u8"}}},
      {"u12", Series{{"uid", "1.2.25.40.12"}, {"dims", {32, 24, 4}}, {"bits_stored", 12}, {"intercept", -1024}, {"folder", "u12"}}},
      {"s16", Series{{"uid", "1.2.25.40.16"}, {"dims", {32, 24, 4}}, {"signed", true}, {"slope", 2}, {"intercept", -1024},
                     {"shuffle", true}, {"folder", "s16"}}}};
  std::vector<Series> specs;
  for (const auto& [name, spec] : kinds) specs.push_back(spec);
  writeDicom(dir, specs);
  for (const auto& [name, spec] : kinds) {
    const fs::path plain = dir / "dcm" / name;
    const Volume uncompressed = readVolume(plain);
    ASSERT_EQ(valuesOf(uncompressed), expectedValues(dir, spec["uid"].get<std::string>())) << name;
    for (const auto c : {DicomCompression::JpegLossless, DicomCompression::Jpeg2000Lossless, DicomCompression::JpegLsLossless,
                         DicomCompression::Rle}) {
      const fs::path folder = dir / (name + "-" + std::to_string(static_cast<int>(c)));
      fs::create_directories(folder);
      for (const auto& entry : fs::directory_iterator(plain)) {
        const fs::path out = folder / entry.path().filename();
        ASSERT_EQ(lwv::test::transcodeDicom(entry.path(), out, c), "") << name << ", " << toString(c);
        ASSERT_NE(lwv::test::readFile(out).find(lwv::test::transferSyntaxUid(c)), std::string::npos)
            << name << ": the file is not " << toString(c);
      }
      const Volume decoded = readVolume(folder);
      EXPECT_EQ(decoded.dims, uncompressed.dims) << name << ", " << toString(c);
      EXPECT_EQ(decoded.type, uncompressed.type) << name << ", " << toString(c);
      EXPECT_EQ(valuesOf(decoded), valuesOf(uncompressed)) << name << ", " << toString(c);
    }
  }
}

TEST(DicomReader, TwoSeriesInOneFolderOpenTheLargestUnlessOneIsNamed) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir,
             {Series{{"uid", "1.2.3.25.100"}, {"description", "scout"}, {"dims", {6, 6, 3}}, {"bits", 8}},
              Series{{"uid", "1.2.3.25.200"}, {"description", "thin"}, {"dims", {10, 9, 8}}, {"shuffle", true}}},
             true);
  const auto folder = dicom::scanDicom(dir / "dcm", "dcm");
  ASSERT_EQ(folder.series.size(), 2u);
  EXPECT_EQ(folder.series[0].uid, "1.2.3.25.200");
  EXPECT_EQ(folder.series[0].description, "thin");
  EXPECT_EQ(folder.skippedFiles, 4u);  // README.txt, DICOMDIR.bak and the script's two .raw files
  EXPECT_EQ(readVolume(dir / "dcm").dims, (lwv::Dims{10, 9, 8}));
  VolumeReadOptions o;
  o.series = "1.2.3.25.100";
  EXPECT_EQ(readVolume(dir / "dcm", o).dims, (lwv::Dims{6, 6, 3}));
  o.series = "9.9";
  EXPECT_ERROR_CONTAINS(errorOf(dir / "dcm", o), "no series 9.9 here (series: 1.2.3.25.200, 1.2.3.25.100)");
  // One file of the small series opens that series.
  const fs::path scoutFile = dir / "dcm" / "3.25.100_0001.dcm";
  ASSERT_TRUE(fs::exists(scoutFile));
  EXPECT_EQ(readVolume(scoutFile).dims, (lwv::Dims{6, 6, 3}));
}

TEST(DicomReader, RefusesMissingSlicesTiltAndMixedOrientations) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir, {Series{{"uid", "1.2.25.1"}, {"dims", {6, 6, 6}}, {"drop", {3}}, {"folder", "missing"}},
                   Series{{"uid", "1.2.25.2"}, {"dims", {6, 6, 6}}, {"tilt_mm", 0.6}, {"folder", "tilt"}},
                   Series{{"uid", "1.2.25.3"}, {"dims", {6, 6, 6}}, {"mixed_orientation_at", 3}, {"folder", "mixed"}},
                   Series{{"uid", "1.2.25.4"}, {"dims", {6, 6, 6}}, {"jitter", {{"index", 2}, {"mm", 0.4}}},
                          {"folder", "unequal"}}});
  EXPECT_ERROR_CONTAINS(errorOf(dir / "dcm" / "missing"), "missing slices");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "dcm" / "tilt"), "gantry tilt");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "dcm" / "mixed"), "mixed orientations");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "dcm" / "unequal"), "unequal slice spacing");
  TempDir empty;
  lwv::test::writeFile(empty / "notes.txt", "hello");
  EXPECT_ERROR_CONTAINS(errorOf(empty.path()), "no DICOM images in the folder (1 other files skipped)");
}

TEST(DicomReader, AFileTheLibraryAbortsOnIsSkippedNotACrash) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir, {Series{{"uid", "1.2.25.9"}, {"dims", {6, 5, 4}}}});
  // A file meta header cut short: Debian's GDCM asserts on it (found by tests/fuzz).
  const std::string whole = lwv::test::readFile(dir / "dcm" / "1.2.25.9_0000.dcm");
  ASSERT_GT(whole.size(), 160u);
  lwv::test::writeFile(dir / "dcm" / "cut.dcm", whole.substr(0, 150));
  const auto folder = dicom::scanDicom(dir / "dcm", "dcm");
  EXPECT_EQ(folder.malformedFiles, 1u);
  EXPECT_EQ(readVolume(dir / "dcm").dims, (lwv::Dims{6, 5, 4}));
  EXPECT_ERROR_CONTAINS(errorOf(dir / "dcm" / "cut.dcm"), "the DICOM library failed on this file");
}

// ---- names ----

TEST(VolumeFormat, UnsupportedFormatsAreNamedAsSuch) {
  TempDir dir;
  lwv::test::writeFile(dir / "stack.tif", "II*\0");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "stack.tif"), "unsupported format: TIFF");
  lwv::test::writeFile(dir / "mesh.vtk", "# vtk DataFile");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "mesh.vtk"), "unsupported format: legacy VTK");
  lwv::test::writeFile(dir / "a.mha", "x");
  VolumeReadOptions o;
  o.series = "1.2";
  EXPECT_ERROR_CONTAINS(errorOf(dir / "a.mha", o), "--series is for DICOM folders");
}

}  // namespace

// ---- VTK image data (.vti), written here after the VTK file format's description ----

namespace {

std::string base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(std::uint8_t(bytes[i])) << 16) | (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8) |
                            std::uint8_t(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t v = (std::uint32_t(std::uint8_t(bytes[i])) << 16) | (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

struct VtiSpec {
  std::string format = "appended";  ///< ascii | binary | appended
  std::string encoding = "raw";     ///< appended: raw | base64
  bool compressed = false;
  bool header64 = false;
  bool bigEndian = false;
  std::size_t blockSize = 64;  ///< bytes per compressed block (small: several blocks)
};

std::string wordBytes(std::uint64_t v, const VtiSpec& s) {
  std::string out(s.header64 ? 8 : 4, '\0');
  for (std::size_t b = 0; b < out.size(); ++b) out[s.bigEndian ? out.size() - 1 - b : b] = char((v >> (8 * b)) & 0xff);
  return out;
}

/// The header and the data of one array: [size][data], or VTK's compressed blocks.
std::pair<std::string, std::string> framed(const std::string& data, const VtiSpec& s) {
  if (!s.compressed) return {wordBytes(data.size(), s), data};
  std::vector<std::string> blocks;
  for (std::size_t at = 0; at < data.size(); at += s.blockSize) {
    const std::string block = data.substr(at, s.blockSize);
    uLongf size = compressBound(static_cast<uLong>(block.size()));
    std::string z(size, '\0');
    compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(block.data()), block.size());
    z.resize(size);
    blocks.push_back(z);
  }
  const std::size_t last = data.size() % s.blockSize;
  std::string header = wordBytes(blocks.size(), s) + wordBytes(s.blockSize, s) + wordBytes(last, s);
  std::string body;
  for (const auto& b : blocks) header += wordBytes(b.size(), s), body += b;
  return {header, body};
}

void writeVti(const fs::path& file, const lwv::Dims& d, std::vector<std::int16_t> values, const VtiSpec& s) {
  std::string data(values.size() * 2, '\0');
  std::memcpy(data.data(), values.data(), data.size());
  if (s.bigEndian)
    for (std::size_t i = 0; i < data.size(); i += 2) std::swap(data[i], data[i + 1]);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\""
      << (s.bigEndian ? "BigEndian" : "LittleEndian") << "\" header_type=\"" << (s.header64 ? "UInt64" : "UInt32") << "\""
      << (s.compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n"
      << "  <ImageData WholeExtent=\"2 " << d[0] + 1 << " 0 " << d[1] - 1 << " 0 " << d[2] - 1
      << "\" Origin=\"10 20 30\" Spacing=\"0.5 0.75 2\" Direction=\"0 -1 0 1 0 0 0 0 1\">\n"
      << "    <Piece Extent=\"2 " << d[0] + 1 << " 0 " << d[1] - 1 << " 0 " << d[2] - 1 << "\">\n"
      << "      <PointData Scalars=\"density\">\n"
      << "        <DataArray type=\"Float32\" Name=\"other\" format=\"ascii\">1 2 3</DataArray>\n"
      << "        <DataArray type=\"Int16\" Name=\"density\" format=\"" << s.format << "\""
      << (s.format == "appended" ? " offset=\"0\"" : "") << ">";
  const auto [header, body] = framed(data, s);
  if (s.format == "ascii") {
    for (auto v : values) xml << v << ' ';
  } else if (s.format == "binary") {
    xml << (s.compressed ? base64(header) + base64(body) : base64(header + body));
  }
  xml << "</DataArray>\n      </PointData>\n    </Piece>\n  </ImageData>\n";
  if (s.format == "appended") {
    xml << "  <AppendedData encoding=\"" << s.encoding << "\">\n   _";
    if (s.encoding == "base64") xml << (s.compressed ? base64(header) + base64(body) : base64(header + body));
    else xml << header << body;
    xml << "\n  </AppendedData>\n";
  }
  xml << "</VTKFile>\n";
  lwv::test::writeFile(file, xml.str());
}

}  // namespace

TEST(VtiReader, ReadsEveryEncodingAndCompression) {
  TempDir dir;
  const lwv::Dims d{7, 5, 3};
  const auto values = knownValues(d);
  std::vector<std::pair<std::string, VtiSpec>> cases{
      {"ascii", {"ascii"}},
      {"binary", {"binary"}},
      {"binary-zlib", {"binary", "raw", true}},
      {"appended-raw", {"appended"}},
      {"appended-raw-zlib-64", {"appended", "raw", true, true}},
      {"appended-base64", {"appended", "base64"}},
      {"appended-base64-zlib", {"appended", "base64", true}},
      {"big-endian-zlib", {"appended", "raw", true, false, true}},
  };
  for (const auto& [name, spec] : cases) {
    SCOPED_TRACE(name);
    writeVti(dir / (name + ".vti"), d, values, spec);
    const Volume v = readVolume(dir / (name + ".vti"));
    EXPECT_EQ(v.dims, d);
    EXPECT_EQ(v.type, lwv::ScalarType::Int16);
    EXPECT_EQ(v.spacing, (std::array<double, 3>{0.5, 0.75, 2.0}));
    EXPECT_EQ(valuesOf(v), std::vector<double>(values.begin(), values.end()));
    EXPECT_EQ(v.orientation.axis(0), (std::array<double, 3>{0, 1, 0}));  // Direction's first column
    EXPECT_EQ(v.orientation.axis(1), (std::array<double, 3>{-1, 0, 0}));
    // The extent starts at x = 2: the first voxel lies 2 · 0.5 along the first axis from Origin.
    EXPECT_EQ(v.orientation.origin, (std::array<double, 3>{10, 21, 30}));
  }
}

TEST(VtiReader, RefusesBadFilesWithTheReason) {
  TempDir dir;
  const lwv::Dims d{4, 4, 4};
  writeVti(dir / "cut.vti", d, knownValues(d), {"appended"});
  const std::string whole = lwv::test::readFile(dir / "cut.vti");
  lwv::test::writeFile(dir / "cut.vti", whole.substr(0, whole.size() - 100));
  EXPECT_ERROR_CONTAINS(errorOf(dir / "cut.vti"), "truncated");
  lwv::test::writeFile(dir / "bad.vti", "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 1 0 1\">");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "bad.vti"), "not well-formed XML");
  lwv::test::writeFile(dir / "poly.vti", "<VTKFile type=\"PolyData\"></VTKFile>");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "poly.vti"), "lwv reads ImageData");
  lwv::test::writeFile(dir / "rgb.vti", "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 0 0 0 0 0\"><Piece>"
                                        "<PointData><DataArray type=\"UInt8\" NumberOfComponents=\"3\" format=\"ascii\">"
                                        "1 2 3</DataArray></PointData></Piece></ImageData></VTKFile>");
  EXPECT_ERROR_CONTAINS(errorOf(dir / "rgb.vti"), "3 components");
  lwv::test::writeFile(dir / "huge.vti", "<VTKFile type=\"ImageData\" compressor=\"vtkZLibDataCompressor\"><ImageData "
                                         "WholeExtent=\"0 9999 0 9999 0 999\"><Piece><PointData><DataArray type=\"UInt8\" "
                                         "format=\"binary\">AAAAAAAAAAAAAAAA</DataArray></PointData></Piece></ImageData>"
                                         "</VTKFile>");
  EXPECT_NE(errorOf(dir / "huge.vti"), "");
}

// ---- through the command line: lwv info and preprocess ----

namespace {

using lwv::test::runLwv;
using lwv::test::quoted;

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

void expectBadInput(const std::string& args, const std::string& reason) {
  const auto r = runLwv(args);
  EXPECT_EQ(r.signal, 0) << args;
  EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << args << "\n" << r.err;
}

/// The same volume as raw, named so that lwv reads its grid and type from the name.
fs::path writeRawTwin(const TempDir& dir, const Volume& v, const std::string& stem) {
  const fs::path raw = dir / (stem + "_" + std::to_string(v.dims[0]) + "x" + std::to_string(v.dims[1]) + "x" +
                              std::to_string(v.dims[2]) + "_" + lwv::toString(v.type) + ".raw");
  lwv::test::writeFile(raw, std::string(reinterpret_cast<const char*>(v.bytes.data()), v.bytes.size()));
  return raw;
}

/// `lwv labels` of `volume` preprocessed with the given flags.
std::string labelsOf(const TempDir& dir, const fs::path& volume, const std::string& name) {
  const auto bundle = dir / (name + ".lwv"), labels = dir / (name + ".labels");
  const auto p = runLwv("preprocess '" + volume.string() + "' --branches 8 -o '" + bundle.string() + "'");
  EXPECT_EQ(p.exitCode, 0) << p.err;
  const auto l = runLwv("labels '" + bundle.string() + "' -o '" + labels.string() + "'");
  EXPECT_EQ(l.exitCode, 0) << l.err;
  return lwv::test::readFile(labels);
}

}  // namespace

TEST(FormatsCli, InfoOfAMetaImageNoLongerSaysDimsUnknown) {
  TempDir dir;
  const lwv::Dims d{5, 4, 3};
  writeMetaImage(dir / "LIDC2.mha", nullptr, true, d, knownValues(d));
  const auto r = runLwv("info '" + (dir / "LIDC2.mha").string() + "' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("dims unknown"), std::string::npos);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["dims"], nlohmann::json({5, 4, 3}));
  EXPECT_EQ(j["type"], "int16");
  lwv::test::writeFile(dir / "broken.mha", "NDims = 3\nDimSize = 4 4\n");
  expectBadInput("info '" + (dir / "broken.mha").string() + "'", "not a readable MetaImage header");
  lwv::test::writeFile(dir / "stack.tiff", "II*");
  expectBadInput("info '" + (dir / "stack.tiff").string() + "'", "unsupported format: TIFF");
}

// "Everywhere": the volume commands name a format lwv does not read, and the bundle commands
// name a volume given in a bundle's place (once "not an lwv bundle", or for a folder "cannot
// read: Is a directory").
TEST(FormatsCli, EveryCommandNamesWhatItWasGivenWhenItCannotUseIt) {
  TempDir dir;
  lwv::test::writeFile(dir / "stack.tif", std::string("II*\0", 4));
  for (const std::string command : {"info", "preprocess", "bench topology"}) {
    const std::string output = command == "preprocess" ? " -o " + quoted(dir / "x.lwv") : "";
    expectBadInput(command + " " + quoted(dir / "stack.tif") + output, "stack.tif: unsupported format: TIFF (lwv reads raw, NRRD, DICOM");
  }
  const lwv::Dims d{5, 4, 3};
  writeMetaImage(dir / "ct.mha", nullptr, false, d, knownValues(d));
  writeNifti(dir / "brain.nii.gz", {6, 5, 4}, 1, 0.0, 0.0);
  fs::create_directories(dir / "series");
  const std::pair<fs::path, std::string> volumes[] = {
      {dir / "ct.mha", "ct.mha: a MetaImage volume, not an lwv bundle (make one with lwv preprocess)"},
      {dir / "brain.nii.gz", "brain.nii.gz: a NIfTI volume, not an lwv bundle (make one with lwv preprocess)"},
      {dir / "series", "series: a DICOM folder, not an lwv bundle (make one with lwv preprocess)"},
      {fs::path(LWV_PROJECT_DATA_DIR) / "neghip_64x64x64_uint8.raw.gz", "a raw volume, not an lwv bundle"},
      {dir / "stack.tif", "stack.tif: not an lwv bundle"}};
  for (const auto& [volume, reason] : volumes) {
    expectBadInput("render " + quoted(volume) + " -o " + quoted(dir / "x.png"), reason);
    expectBadInput("topology " + quoted(volume), reason);
  }
}

TEST(FormatsCli, InfoOfADicomFolderListsItsSeries) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir,
             {Series{{"uid", "1.2.3.25.100"}, {"description", "scout"}, {"dims", {6, 6, 3}}, {"bits", 8}},
              Series{{"uid", "1.2.3.25.200"}, {"description", "thin"}, {"dims", {10, 9, 8}}, {"signed", true},
                     {"intercept", -1024}, {"shuffle", true}, {"reverse", true}}},
             true);
  const std::string folder = (dir / "dcm").string();
  const auto r = runLwv("info '" + folder + "' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;  // a folder is no longer "not a regular file"
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["dims"], nlohmann::json({10, 9, 8}));
  EXPECT_EQ(j["series_read"], "1.2.3.25.200");
  ASSERT_EQ(j["series"].size(), 2u);
  EXPECT_EQ(j["series"][0]["uid"], "1.2.3.25.200");
  EXPECT_EQ(j["series"][0]["description"], "thin");
  EXPECT_EQ(j["series"][1]["dims"], nlohmann::json({6, 6, 3}));
  const auto text = runLwv("info '" + folder + "' --series 1.2.3.25.100");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("* 1.2.3.25.100  \"scout\""), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("dims      6 x 6 x 3"), std::string::npos) << text.out;
  expectBadInput("info '" + folder + "' --series 7.7", "no series 7.7 here");
  expectBadInput("info '" + (dir / "spec.json").string() + "' --series 7.7", "--series is for DICOM folders");
}

TEST(FormatsCli, LabelsOfDicomAndNiftiEqualThoseOfTheSameVolumeAsRaw) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir, {Series{{"uid", "1.2.25.77"}, {"dims", {20, 18, 14}}, {"signed", true}, {"intercept", -1024},
                          {"shuffle", true}, {"reverse", true}}});
  const Volume fromDicom = readVolume(dir / "dcm");
  const fs::path raw = writeRawTwin(dir, fromDicom, "dicom");
  const std::string labels = labelsOf(dir, raw, "raw");
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labelsOf(dir, dir / "dcm", "dicom"), labels);

  writeNifti(dir / "same.nii.gz", {20, 18, 14}, 1, 0.0, 0.0);
  const Volume fromNifti = readVolume(dir / "same.nii.gz");
  const fs::path niftiRaw = writeRawTwin(dir, fromNifti, "nifti");
  EXPECT_EQ(labelsOf(dir, dir / "same.nii.gz", "nifti"), labelsOf(dir, niftiRaw, "nifti-raw"));
}

// ---- orientation: view presets and lwv info ----

namespace {

using lwv::operator*;  // Vec3 is a std::array: its operators are not found by argument lookup
using lwv::operator+;

/// A rotation from three angles (degrees), for orientations of any acquisition.
lwv::kernel::Orientation rotated(double a, double b, double c) {
  const double ra = a * lwv::kDegToRad, rb = b * lwv::kDegToRad, rc = c * lwv::kDegToRad;
  const lwv::Vec3 x{std::cos(ra) * std::cos(rb), std::sin(ra) * std::cos(rb), std::sin(rb)};
  const lwv::Vec3 helper{-std::sin(ra), std::cos(ra), 0};
  const lwv::Vec3 y0 = lwv::normalized(lwv::cross(lwv::cross(x, helper), x));
  const lwv::Vec3 z0 = lwv::cross(x, y0);
  const lwv::Vec3 y = std::cos(rc) * y0 + std::sin(rc) * z0;
  const lwv::Vec3 z = lwv::cross(x, y);
  lwv::kernel::Orientation o;
  o.direction = {x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]};
  o.patient = true;
  return o;
}

lwv::Vec3 inWorld(const lwv::kernel::Orientation& o, const lwv::Vec3& patient) {
  return {lwv::dot(o.axis(0), patient), lwv::dot(o.axis(1), patient), lwv::dot(o.axis(2), patient)};
}


}  // namespace

TEST(ViewPresets, EachPresetLooksFromItsSideWithTheHeadUpWhateverTheIndexOrder) {
  using lwv::kernel::ViewPreset;
  const lwv::Vec3 L{1, 0, 0}, P{0, 1, 0}, S{0, 0, 1};
  struct Expected {
    ViewPreset preset;
    lwv::Vec3 forward, up;  // patient space
  };
  const Expected expected[] = {{ViewPreset::Anterior, P, S},          {ViewPreset::Posterior, -1.0 * P, S},
                               {ViewPreset::Left, -1.0 * L, S},       {ViewPreset::Right, L, S},
                               {ViewPreset::Superior, -1.0 * S, -1.0 * P}, {ViewPreset::Inferior, S, -1.0 * P}};
  std::vector<lwv::kernel::Orientation> orientations{rotated(0, 0, 0), rotated(180, 0, 0), rotated(90, 0, 90),
                                                     rotated(0, 90, 0), rotated(33, -47, 121), rotated(-10, 5, 200)};
  for (double a = -170; a < 180; a += 37)
    for (double b = -80; b < 90; b += 41) orientations.push_back(rotated(a, b, a * 0.7 - b));
  for (const auto& o : orientations)
    for (const Expected& e : expected) {
      const auto angles = lwv::kernel::presetAngles(o, e.preset, "test");
      lwv::Camera c;
      c.azimuth = angles.azimuth;
      c.elevation = angles.elevation;
      c.roll = angles.roll;
      const lwv::CameraBasis basis = lwv::basisOf(c);
      const lwv::Vec3 f = inWorld(o, e.forward), u = inWorld(o, e.up);
      for (int i = 0; i < 3; ++i) {
        ASSERT_NEAR(basis.forward[i], f[i], 1e-9) << lwv::kernel::toString(e.preset);
        ASSERT_NEAR(basis.up[i], u[i], 1e-9) << lwv::kernel::toString(e.preset);
      }
      EXPECT_GE(angles.elevation, -90.0);
      EXPECT_LE(angles.elevation, 90.0);
    }
  // The default camera is unchanged: no roll, +y up at elevation 0.
  EXPECT_EQ(lwv::basisOf(lwv::Camera{}).up, (lwv::Vec3{0, 1, 0}));
  lwv::kernel::Orientation none;
  EXPECT_THROW(lwv::kernel::presetAngles(none, ViewPreset::Anterior, "raw"), InputError);
}

TEST(PatientAxes, OrientationCodesNameWhereTheIndexAxesPoint) {
  EXPECT_EQ(lwv::kernel::orientationCode(rotated(0, 0, 0)), "LPS");
  lwv::kernel::Orientation ras = rotated(0, 0, 0);
  ras.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  EXPECT_EQ(lwv::kernel::orientationCode(ras), "RAS");
  EXPECT_EQ(lwv::kernel::orientationCode(lwv::kernel::Orientation{}), "");
}

TEST(FormatsCli, OrientationIsPrintedAndKeptInTheBundle) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir, {Series{{"uid", "1.2.25.31"}, {"dims", {16, 14, 10}}, {"signed", true}, {"intercept", -1024},
                          {"orientation", {0, 1, 0, 0, 0, -1}}, {"reverse", true}}});  // a sagittal series
  const std::string folder = (dir / "dcm").string();
  const auto info = runLwv("info '" + folder + "' --json");
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["orientation"], "PIR");  // along a row: posterior; down a column: inferior; slices: right
  EXPECT_EQ(j["direction"][0], nlohmann::json({0.0, 1.0, 0.0}));
  EXPECT_EQ(j["origin"], nlohmann::json({-100.0, -120.0, 40.0}));
  const auto bundle = dir / "sag.lwv";
  ASSERT_EQ(runLwv("preprocess '" + folder + "' --branches 4 -o '" + bundle.string() + "'").exitCode, 0);
  const auto kept = lwv::kernel::readBundle(bundle).volume.orientation;
  const auto read = readVolume(dir / "dcm").orientation;
  EXPECT_TRUE(kept.patient);
  EXPECT_EQ(kept.origin, read.origin);
  EXPECT_EQ(kept.direction, read.direction);
}

// A NRRD from Slicer ("space: right-anterior-superior") has a patient orientation too: lwv
// info names it and the presets show the head from its sides as for the same grid from DICOM.
TEST(FormatsCli, ANrrdInAPatientSpaceHasItsOrientationAndThePresets) {
  TempDir dir;
  const lwv::Dims d{12, 10, 8};
  const auto values = knownValues(d);
  std::ostringstream header;
  header << "NRRD0004\ntype: short\ndimension: 3\nspace: right-anterior-superior\nsizes: 12 10 8\n"
            "space directions: (-0.5,0,0) (0,-0.5,0) (0,0,2)\nendian: little\nencoding: raw\n"
            "space origin: (60,70,-10)\n\n";
  lwv::test::writeFile(dir / "head.nrrd", header.str() + std::string(reinterpret_cast<const char*>(values.data()), values.size() * 2));
  const auto info = runLwv("info " + quoted(dir / "head.nrrd") + " --json");
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["orientation"], "LPS") << "RAS directions (−x, −y) are LPS's axes";
  EXPECT_EQ(j["origin"], nlohmann::json({-60.0, -70.0, -10.0}));
  ASSERT_EQ(runLwv("preprocess " + quoted(dir / "head.nrrd") + " --branches 4 -o " + quoted(dir / "head.lwv")).exitCode, 0);
  const auto r = runLwv("render " + quoted(dir / "head.lwv") + " --view left --width 32 --height 24 -o " + quoted(dir / "left.png"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST(FormatsCli, ViewPresetsTurnTheCameraFromTheBundlesOrientation) {
  REQUIRE_PYDICOM();
  TempDir dir;
  writeDicom(dir, {Series{{"uid", "1.2.25.32"}, {"dims", {16, 14, 10}}, {"orientation", {0, 1, 0, 0, 0, -1}}}});
  const auto bundle = dir / "sag.lwv";
  ASSERT_EQ(runLwv("preprocess " + quoted(dir / "dcm") + " --branches 4 -o " + quoted(bundle)).exitCode, 0);
  const std::string size = " --width 48 --height 40 -o ";
  std::ostringstream empty;
  empty << R"({"version":1,"operations":[]})";
  const fs::path session = dir / "empty.json";
  lwv::test::writeFile(session, empty.str());
  for (const char* view : {"anterior", "left", "superior"}) {
    const fs::path rendered = dir / (std::string(view) + ".png"), applied = dir / (std::string(view) + "-apply.png");
    const auto r = runLwv("render " + quoted(bundle) + " --view " + view + size + quoted(rendered));
    EXPECT_EQ(r.exitCode, 0) << view << ": " << r.err;
    // lwv apply takes the same presets, so that a session's strokes can be drawn in them.
    const auto a = runLwv("apply " + quoted(bundle) + " --session " + quoted(session) + " --view " + view + size + quoted(applied));
    EXPECT_EQ(a.exitCode, 0) << view << ": " << a.err;
    EXPECT_EQ(lwv::test::readFile(rendered), lwv::test::readFile(applied)) << view;
  }
  EXPECT_NE(lwv::test::readFile(dir / "anterior.png"), lwv::test::readFile(dir / "left.png"));
  EXPECT_EQ(runLwv("render " + quoted(bundle) + " --view anterior --azimuth 10 -o " + quoted(dir / "x.png")).exitCode, 2);
  EXPECT_EQ(runLwv("render " + quoted(bundle) + " --view sideways -o " + quoted(dir / "x.png")).exitCode, 2);
  const fs::path raw = writeRawTwin(dir, readVolume(dir / "dcm"), "plain");
  ASSERT_EQ(runLwv("preprocess " + quoted(raw) + " --branches 4 -o " + quoted(dir / "raw.lwv")).exitCode, 0);
  expectBadInput("render " + quoted(dir / "raw.lwv") + " --view anterior -o " + quoted(dir / "y.png"), "no patient orientation");
}

// The memory guard (issue 28 item 1) before the voxels of every format are read: a limit below a
// file's voxels refuses it in one line naming the need and the limit, and a limit above lets it
// read. 40 × 30 × 20 int16 voxels are 46.9 KiB stored (and again as real values).
TEST(FormatsCli, EveryFormatsVoxelsAreCheckedAgainstTheMemoryAvailable) {
  TempDir dir;
  const lwv::Dims d{40, 30, 20};
  writeMetaImage(dir / "ct.mha", nullptr, false, d, knownValues(d));
  writeNifti(dir / "brain.nii", d, 1, 0.0, 0.0);
  VtiSpec raw;
  raw.format = "appended";
  raw.encoding = "raw";
  writeVti(dir / "scan.vti", d, knownValues(d), raw);
  std::vector<fs::path> files{dir / "ct.mha", dir / "brain.nii", dir / "scan.vti"};
  if (havePydicom()) {
    writeDicom(dir, {Series{{"uid", "1.2.826.0.1.3680043.2.1125.28.1"}, {"dims", {40, 30, 20}}, {"signed", true},
                            {"intercept", -1024}, {"slope", 1}, {"pixel_spacing", {0.8, 0.7}}, {"slice", 2.5}}});
    files.push_back(dir / "dcm");
  }
  for (const auto& file : files) {
    const auto refused = runLwv("info " + quoted(file), "LWV_MEMORY_LIMIT=20K");
    EXPECT_EQ(refused.exitCode, 1) << file << "\n" << refused.out << refused.err;
    EXPECT_NE(refused.err.find("not enough memory: reading the voxels needs 46.9 KiB, 20.0 KiB available (LWV_MEMORY_LIMIT)"),
              std::string::npos)
        << file << ": " << refused.err;
    const auto read = runLwv("info " + quoted(file), "LWV_MEMORY_LIMIT=10M");
    EXPECT_EQ(read.exitCode, 0) << file << ": " << read.err;
  }
  // The conversion is the second step: a slope of 0.5 makes the int16 voxels float32 (93.8 KiB),
  // which a limit of 60 KiB refuses after the stored 46.9 KiB were read.
  writeNifti(dir / "scaled.nii", d, 1, 0.5, 0.0);
  const auto converting = runLwv("info " + quoted(dir / "scaled.nii"), "LWV_MEMORY_LIMIT=60K");
  EXPECT_EQ(converting.exitCode, 1) << converting.err;
  EXPECT_NE(converting.err.find("not enough memory: converting the voxels to real values needs 93.8 KiB, 60.0 KiB available"),
            std::string::npos)
      << converting.err;
}
