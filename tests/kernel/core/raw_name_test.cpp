#include <gtest/gtest.h>

#include "core/io/raw_name.hpp"

using lwv::kernel::parseRawName;

TEST(RawName, ReadsDimsAndTypeFromSharedDataNames) {
  const auto tooth = parseRawName("tooth_103x94x161_uint8.raw");
  ASSERT_TRUE(tooth.dims && tooth.type);
  EXPECT_EQ(*tooth.dims, (lwv::Dims{103, 94, 161}));
  EXPECT_EQ(*tooth.type, lwv::ScalarType::UInt8);

  const auto chest = parseRawName("/some/dir/lidc2_chest_ct_256x256x133_uint8.raw.gz");
  ASSERT_TRUE(chest.dims && chest.type);
  EXPECT_EQ(*chest.dims, (lwv::Dims{256, 256, 133}));

  const auto isabel = parseRawName("isabel_velocitymag_t30_125x125x25_float32.raw");
  ASSERT_TRUE(isabel.type);
  EXPECT_EQ(*isabel.type, lwv::ScalarType::Float32);
  EXPECT_EQ(*parseRawName("walnut_128x96x114_uint16.raw.gz").type, lwv::ScalarType::UInt16);
  EXPECT_EQ(*parseRawName("headsq_64x64x93_int16.raw").type, lwv::ScalarType::Int16);
}

TEST(RawName, MissingOrMalformedPartsStayUnknown) {
  EXPECT_FALSE(parseRawName("volume.raw").dims);
  EXPECT_FALSE(parseRawName("volume.raw").type);
  EXPECT_FALSE(parseRawName("v_12x34_uint8.raw").dims);
  EXPECT_FALSE(parseRawName("v_1x2x3x4_uint8.raw").dims);
  EXPECT_FALSE(parseRawName("v_axbxc_uint8.raw").dims);
  EXPECT_FALSE(parseRawName("v_10x10x10_uint32.raw").type);
  EXPECT_FALSE(parseRawName("v_99999999999x1x1_uint8.raw").dims);  // does not fit 32 bits
  EXPECT_FALSE(parseRawName("").dims);
  EXPECT_FALSE(parseRawName("_").dims);
  EXPECT_FALSE(parseRawName("v_x1x1_uint8.raw").dims);
}

TEST(RawName, ZeroDimsAreParsedSoTheReaderCanRefuseThem) {
  const auto info = parseRawName("v_0x10x10_uint8.raw");
  ASSERT_TRUE(info.dims);
  EXPECT_EQ((*info.dims)[0], 0u);
}
