#include <gtest/gtest.h>

#include "core/common/input_error.hpp"
#include "core/io/nrrd_header.hpp"

using lwv::kernel::InputError;
using lwv::kernel::parseNrrdHeader;

namespace {

const std::string kTooth =
    "NRRD0004\n# comment\ntype: uint8_t\ndimension: 3\nspace: left-posterior-superior\n"
    "sizes: 103 94 161\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nkinds: domain domain domain\n"
    "endian: little\nencoding: raw\nspace origin: (0,0,0)\n\n";

std::string errorOf(const std::string& header) {
  try {
    parseNrrdHeader(header, "h.nrrd");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST(NrrdHeader, ParsesTheToothHeader) {
  const auto h = parseNrrdHeader(kTooth + "\x01\x02", "tooth.nrrd");
  EXPECT_EQ(h.dims, (lwv::Dims{103, 94, 161}));
  EXPECT_EQ(h.type, lwv::ScalarType::UInt8);
  EXPECT_EQ(h.encoding, lwv::kernel::NrrdEncoding::Raw);
  EXPECT_FALSE(h.bigEndian);
  EXPECT_TRUE(h.terminated);
  EXPECT_EQ(h.headerBytes, kTooth.size());
  EXPECT_EQ(h.spacing, (std::array<double, 3>{1, 1, 1}));
}

TEST(NrrdHeader, SpacingFromSpacingsOrDirections) {
  auto h = parseNrrdHeader(replaced(kTooth, "space directions: (1,0,0) (0,1,0) (0,0,1)", "spacings: 0.5 0.25 2"), "h");
  EXPECT_EQ(h.spacing, (std::array<double, 3>{0.5, 0.25, 2}));
  h = parseNrrdHeader(replaced(kTooth, "(1,0,0) (0,1,0) (0,0,1)", "(0,3,4) (2,0,0) (0,0,-1.5)"), "h");
  EXPECT_DOUBLE_EQ(h.spacing[0], 5.0);
  EXPECT_DOUBLE_EQ(h.spacing[1], 2.0);
  EXPECT_DOUBLE_EQ(h.spacing[2], 1.5);
}

TEST(NrrdHeader, TypesEncodingsAndDetachedData) {
  auto h = parseNrrdHeader(
      "NRRD0005\ntype: short\ndimension: 3\nsizes: 2 3 4\nendian: big\nencoding: gzip\ndata file: vol.raw.gz\n",
      "h.nhdr");
  EXPECT_EQ(h.type, lwv::ScalarType::Int16);
  EXPECT_TRUE(h.bigEndian);
  EXPECT_EQ(h.encoding, lwv::kernel::NrrdEncoding::Gzip);
  EXPECT_EQ(h.dataFile, "vol.raw.gz");
  EXPECT_FALSE(h.terminated);
  h = parseNrrdHeader("NRRD0004\ntype: unsigned short\ndimension: 3\nsizes: 1 1 1\nendian: little\nencoding: "
                      "raw\nbyte skip: -1\nline skip: 2\n\n",
                      "h");
  EXPECT_EQ(h.type, lwv::ScalarType::UInt16);
  EXPECT_EQ(h.byteSkip, -1);
  EXPECT_EQ(h.lineSkip, 2);
  EXPECT_EQ(parseNrrdHeader(replaced(kTooth, "uint8_t", "float"), "h").type, lwv::ScalarType::Float32);
}

TEST(NrrdHeader, MalformedHeadersAreRefusedWithTheReason) {
  EXPECT_NE(errorOf("P6\n").find("not an NRRD file"), std::string::npos);
  EXPECT_NE(errorOf("").find("not an NRRD file"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "type: uint8_t\n", "")).find("lacks the 'type' field"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "uint8_t", "double")).find("unsupported NRRD type 'double'"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "dimension: 3", "dimension: 2")).find("dimension must be 3"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "103 94 161", "103 94")).find("'sizes' must list 3"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "103 94 161", "103 0 161")).find("not a valid dimension"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "103 94 161", "100000 100000 100000")).find("exceeds the limit"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "103 94 161", "1e3 94 161")).find("not a valid dimension"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "encoding: raw", "encoding: bzip2")).find("unsupported NRRD encoding"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "endian: little", "endian: middle")).find("endian"), std::string::npos);
  EXPECT_NE(errorOf(replaced(replaced(kTooth, "uint8_t", "short"), "endian: little\n", "")).find("lacks 'endian'"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "type: uint8_t", "type uint8_t")).find("malformed NRRD header line"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "(1,0,0) (0,1,0) (0,0,1)", "(1,0,0) (0,1")).find("space directions"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kTooth, "(1,0,0) (0,1,0) (0,0,1)", "(0,0,0) (0,1,0) (0,0,1)")).find("spacing"),
            std::string::npos);
  EXPECT_NE(errorOf(kTooth.substr(0, kTooth.size() - 1) + "data file: LIST\n").find("multi-file"), std::string::npos);
}

// Issue 25: the patient orientation of a NRRD (Slicer writes "space", "space directions" and
// "space origin"), in LPS as every reader gives it, so that the view presets work on it.
TEST(NrrdHeader, APatientSpaceGivesTheOrientationInLps) {
  const auto lps = parseNrrdHeader(kTooth, "h").orientation;
  EXPECT_TRUE(lps.patient);
  EXPECT_EQ(lps.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  for (const char* ras : {"space: right-anterior-superior", "space: RAS"}) {
    const auto h = parseNrrdHeader(
        replaced(replaced(replaced(kTooth, "space: left-posterior-superior", ras), "(1,0,0) (0,1,0) (0,0,1)", "(0,3,4) (2,0,0) (0,-1.2,0.9)"),
                 "space origin: (0,0,0)", "space origin: (10, -20.5, 30)"),
        "h");
    EXPECT_TRUE(h.orientation.patient) << ras;
    const std::array<double, 9> expected{-0.0, -0.6, 0.8, -1, -0.0, 0, -0.0, 0.8, 0.6};
    for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(h.orientation.direction[i], expected[i]) << ras << " " << i;
    EXPECT_EQ(h.orientation.origin, (std::array<double, 3>{-10, 20.5, 30}));
    EXPECT_DOUBLE_EQ(h.spacing[0], 5.0) << "the spacing is the directions' lengths still";
  }
  const auto las = parseNrrdHeader(replaced(kTooth, "left-posterior-superior", "left-anterior-superior"), "h").orientation;
  EXPECT_EQ(las.direction, (std::array<double, 9>{1, 0, 0, 0, -1, 0, 0, 0, 1}));
  // No patient axes, or axes that do not make a frame: no orientation, and the voxels read as before.
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"space: left-posterior-superior", "space: scanner-xyz"},
                                 {"space: left-posterior-superior\n", ""},
                                 {"(1,0,0) (0,1,0) (0,0,1)", "(1,0,0) (1,1,0) (0,0,1)"},
                                 {"space origin: (0,0,0)", "space origin: (0,0)"}}) {
    const auto h = parseNrrdHeader(replaced(kTooth, from, to), "h");
    EXPECT_FALSE(h.orientation.patient) << to;
    EXPECT_EQ(h.dims, (lwv::Dims{103, 94, 161}));
  }
}
