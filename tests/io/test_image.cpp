// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/image.hpp"

#include <gtest/gtest.h>

#include "io/io_test_util.hpp"
#include "io/png_test_encoder.hpp"

namespace ghpf::io {
namespace {

using test::bytes;
using test::encode_test_png;
using test::expect_error;
using test::PngSpec;
using test::TempDir;

std::vector<std::uint16_t> u16(std::initializer_list<int> v) {
  return std::vector<std::uint16_t>(v.begin(), v.end());
}

Image read_bytes_as_image(const TempDir& dir, const std::string& name, const std::string& data) {
  test::write_bytes(dir / name, data);
  return read_image(dir / name);
}

// ---- PGM ----------------------------------------------------------------------------------

TEST(Pgm, WriteGrayThenReadKeepsValuesAndTopRowFirst) {
  TempDir dir;
  const std::vector<std::uint8_t> gray = {0, 10, 20, 200, 254, 255};
  write_gray(dir / "g.pgm", 3, 2, gray);
  EXPECT_EQ(test::read_bytes(dir / "g.pgm").substr(0, 11), "P5\n3 2\n255\n");
  const Image image = read_image(dir / "g.pgm");
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.max_value, 255u);
  EXPECT_EQ(image.samples, u16({0, 10, 20, 200, 254, 255}));
}

TEST(Pgm, TextP2WithCommentsAndSmallMaxval) {
  TempDir dir;
  const Image image = read_bytes_as_image(
      dir, "t.pgm", "P2\n# a comment\n3 # width\n2\n15\n0 1 2\n# mid-raster comment\n13 14 15\n");
  EXPECT_EQ(image.max_value, 15u);
  EXPECT_EQ(image.samples, u16({0, 1, 2, 13, 14, 15}));
}

TEST(Pgm, SixteenBitBinaryIsBigEndian) {
  TempDir dir;
  const Image image =
      read_bytes_as_image(dir, "w.pgm", "P5 2 1 65535\n" + bytes({0x01, 0x02, 0xff, 0xfe}));
  EXPECT_EQ(image.max_value, 65535u);
  EXPECT_EQ(image.samples, u16({0x0102, 0xfffe}));
}

TEST(Pgm, RasterMayStartWithWhiteSpaceBytes) {
  TempDir dir;
  // After maxval exactly one white-space byte separates header and raster: 10 and 32 are pixels.
  const Image image = read_bytes_as_image(dir, "s.pgm", "P5\n2 1\n255\n" + bytes({10, 32}));
  EXPECT_EQ(image.samples, u16({10, 32}));
}

TEST(Pgm, ReadsTheSixteenBitTerrainOfTheSharedData) {
  GHPF_REQUIRE_SHARED("terrain/jacksboro_elevation_m.pgm");
  const Image image = read_image(test::shared_data("terrain/jacksboro_elevation_m.pgm"));
  EXPECT_EQ(image.width, 403);
  EXPECT_EQ(image.height, 344);
  EXPECT_EQ(image.max_value, 65535u);
  EXPECT_EQ(image.samples.size(), 403u * 344u);
}

TEST(Pgm, MalformedFilesGiveOneLineErrorsNamingTheFile) {
  TempDir dir;
  const auto check = [&](const std::string& name, const std::string& data, ErrorCode code,
                         std::vector<std::string> parts) {
    test::write_bytes(dir / name, data);
    parts.push_back(name);
    expect_error([&] { read_image(dir / name); }, code, parts);
  };
  check("empty.pgm", "", ErrorCode::kFormat, {"empty"});
  check("magic.pgm", "P7\n1 1\n255\n\x01", ErrorCode::kFormat, {"unknown magic"});
  check("header.pgm", "P5\n10", ErrorCode::kFormat, {"height"});
  check("word.pgm", "P5\nten 10\n255\n", ErrorCode::kFormat, {"width", "ten"});
  check("short.pgm", "P5\n10 10\n255\n" + std::string(90, 'x'), ErrorCode::kFormat,
        {"truncated", "10 x 10", "100", "90"});
  check("long.pgm", "P5\n10 10\n255\n" + std::string(110, 'x'), ErrorCode::kFormat,
        {"10 bytes after", "10 x 10"});
  check("nodata.pgm", "P5\n10 10\n255", ErrorCode::kFormat, {"no pixel data"});
  check("absurd.pgm", "P5\n100000000 100000000\n255\n", ErrorCode::kTooLarge, {"100000000"});
  check("huge.pgm", "P5\n99999999999999999999999 2\n255\n", ErrorCode::kTooLarge, {"width"});
  check("zero.pgm", "P5\n0 10\n255\n", ErrorCode::kFormat, {"0 x 10"});
  check("maxval.pgm", "P5\n1 1\n70000\n\x01\x02", ErrorCode::kFormat, {"maxval 70000"});
  check("maxval0.pgm", "P2\n1 1\n0\n0\n", ErrorCode::kFormat, {"maxval 0"});
  check("over.pgm", "P2\n2 1\n15\n3 16\n", ErrorCode::kFormat, {"16", "pixel (1, 0)", "maxval 15"});
  check("over16.pgm", "P5\n1 1\n1000\n" + bytes({0x03, 0xe9}), ErrorCode::kFormat, {"1001"});
  check("fewer.pgm", "P2\n3 3\n255\n1 2 3 4 5 6 7 8\n", ErrorCode::kFormat,
        {"truncated", "8 samples"});
  check("more.pgm", "P2\n2 1\n255\n1 2 3\n", ErrorCode::kFormat, {"more samples"});
  check("text.pgm", "P2\n2 1\n255\n1 x\n", ErrorCode::kFormat, {"'x'"});
  check("tiny.pgm", "P2\n1000 1000\n255\n1 2 3\n", ErrorCode::kFormat, {"truncated"});
}

TEST(Image, MissingFileIsAnIoError) {
  TempDir dir;
  expect_error([&] { read_image(dir / "nothing.png"); }, ErrorCode::kIo, {"nothing.png"});
}

// ---- PNG ----------------------------------------------------------------------------------

TEST(Png, WritePngThenReadGivesTheRgbSamples) {
  TempDir dir;
  render::RgbImage rgb;
  rgb.width = 2;
  rgb.height = 2;
  rgb.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30};
  write_png(dir / "c.png", rgb);
  const Image image = read_image(dir / "c.png");
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(image.max_value, 255u);
  EXPECT_EQ(image.samples, std::vector<std::uint16_t>(rgb.rgb.begin(), rgb.rgb.end()));
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(Png, WriteGrayPngThenRead) {
  TempDir dir;
  write_gray(dir / "g.PNG", 3, 1, {0, 128, 255});
  const Image image = read_image(dir / "g.PNG");
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.samples, u16({0, 128, 255}));
}

TEST(Png, WriteChecksItsArguments) {
  TempDir dir;
  expect_error([&] { write_gray(dir / "g.bmp", 1, 1, {0}); }, ErrorCode::kUsage, {".bmp"});
  expect_error([&] { write_gray(dir / "g.png", 2, 2, {0}); }, ErrorCode::kInternal);
  render::RgbImage bad;
  bad.width = 1;
  bad.height = 1;
  expect_error([&] { write_png(dir / "c.png", bad); }, ErrorCode::kInternal);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Png, LowBitDepthGreyIsScaledToEightBits) {
  TempDir dir;
  PngSpec one{8, 1, 1, 0, {bytes({0b10100001})}, {}, {}};
  EXPECT_EQ(read_bytes_as_image(dir, "1.png", encode_test_png(one)).samples,
            u16({255, 0, 255, 0, 0, 0, 0, 255}));
  PngSpec two{4, 1, 2, 0, {bytes({0b00011011})}, {}, {}};
  EXPECT_EQ(read_bytes_as_image(dir, "2.png", encode_test_png(two)).samples,
            u16({0, 85, 170, 255}));
  PngSpec four{2, 1, 4, 0, {bytes({0x0f})}, {}, {}};
  const Image image = read_bytes_as_image(dir, "4.png", encode_test_png(four));
  EXPECT_EQ(image.samples, u16({0, 255}));
  EXPECT_EQ(image.max_value, 255u);
}

TEST(Png, SixteenBitGreyAndRgbKeepFullPrecision) {
  TempDir dir;
  PngSpec grey{2, 1, 16, 0, {bytes({0x12, 0x34, 0xff, 0xff})}, {}, {}};
  Image image = read_bytes_as_image(dir, "g16.png", encode_test_png(grey));
  EXPECT_EQ(image.max_value, 65535u);
  EXPECT_EQ(image.samples, u16({0x1234, 0xffff}));
  PngSpec rgb{1, 1, 16, 2, {bytes({0, 1, 2, 3, 4, 5})}, {}, {}};
  image = read_bytes_as_image(dir, "c16.png", encode_test_png(rgb));
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(image.samples, u16({0x0001, 0x0203, 0x0405}));
}

TEST(Png, GreyAlphaAndRgbaKeepTheirAlphaChannel) {
  TempDir dir;
  PngSpec ga{2, 1, 8, 4, {bytes({10, 255, 20, 0})}, {}, {}};
  Image image = read_bytes_as_image(dir, "ga.png", encode_test_png(ga));
  EXPECT_EQ(image.channels, 2);
  EXPECT_EQ(image.samples, u16({10, 255, 20, 0}));
  PngSpec rgba{1, 1, 8, 6, {bytes({1, 2, 3, 4})}, {}, {}};
  image = read_bytes_as_image(dir, "rgba.png", encode_test_png(rgba));
  EXPECT_EQ(image.channels, 4);
  EXPECT_EQ(image.samples, u16({1, 2, 3, 4}));
}

TEST(Png, PalettesBecomeRgbAndTransparencyBecomesAlpha) {
  TempDir dir;
  const std::string palette = bytes({255, 0, 0, 0, 255, 0, 0, 0, 255});
  PngSpec p8{3, 1, 8, 3, {bytes({2, 0, 1})}, palette, {}};
  Image image = read_bytes_as_image(dir, "p8.png", encode_test_png(p8));
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(image.samples, u16({0, 0, 255, 255, 0, 0, 0, 255, 0}));
  PngSpec p4{2, 1, 4, 3, {bytes({0x21})}, palette, bytes({255, 128})};
  image = read_bytes_as_image(dir, "p4.png", encode_test_png(p4));
  EXPECT_EQ(image.channels, 4);
  EXPECT_EQ(image.samples, u16({0, 0, 255, 255, 0, 255, 0, 128}));
  PngSpec key{2, 1, 8, 0, {bytes({7, 9})}, {}, bytes({0, 7})};  // grey 7 is transparent
  image = read_bytes_as_image(dir, "key.png", encode_test_png(key));
  EXPECT_EQ(image.channels, 2);
  EXPECT_EQ(image.samples, u16({7, 0, 9, 255}));
}

TEST(Png, CorruptFilesAreFormatErrorsNotCrashes) {
  TempDir dir;
  PngSpec spec{4,
               4,
               8,
               0,
               {bytes({1, 2, 3, 4}), bytes({5, 6, 7, 8}), bytes({1, 1, 1, 1}), bytes({2, 2, 2, 2})},
               {},
               {}};
  const std::string good = encode_test_png(spec);
  ASSERT_EQ(read_bytes_as_image(dir, "good.png", good).samples.size(), 16u);

  const auto check = [&](const std::string& name, const std::string& data, ErrorCode code,
                         std::vector<std::string> parts) {
    test::write_bytes(dir / name, data);
    parts.push_back(name);
    expect_error([&] { read_image(dir / name); }, code, parts);
  };
  std::string bad_crc = good;
  bad_crc[bad_crc.find("IDAT") + 12] ^= 0x40;  // a pixel byte changes, the CRC does not
  check("crc.png", bad_crc, ErrorCode::kFormat, {"corrupt PNG"});
  check("half.png", good.substr(0, good.size() / 2), ErrorCode::kFormat, {"corrupt PNG"});
  check("noend.png", good.substr(0, good.size() - 12), ErrorCode::kFormat, {"corrupt PNG"});
  check("garbage.png", good.substr(0, 8) + "garbage", ErrorCode::kFormat, {"corrupt PNG"});
  check("sig.png", "\x89PNG\r\n\x1a\r" + good.substr(8), ErrorCode::kFormat, {"unknown magic"});
  check("magic.png", "GIF89a....", ErrorCode::kFormat, {"unknown magic"});

  PngSpec short_data = spec;
  short_data.rows.resize(2);  // IHDR says 4 rows, IDAT holds 2
  check("rows.png", encode_test_png(short_data), ErrorCode::kFormat, {"corrupt PNG"});
  PngSpec depth = spec;
  depth.bit_depth = 3;
  check("depth.png", encode_test_png(depth), ErrorCode::kFormat, {"corrupt PNG"});
  PngSpec absurd{100000000, 100000000, 8, 0, {bytes({0})}, {}, {}};
  check("absurd.png", encode_test_png(absurd), ErrorCode::kTooLarge, {"100000000"});
  PngSpec empty{0, 4, 8, 0, {}, {}, {}};
  check("zero.png", encode_test_png(empty), ErrorCode::kFormat, {"0 x 4"});
}

// Issue 14: a small PNG declaring a large image under the cell limit had its rows allocated (a
// 165-byte file of 11000 x 11000 16-bit RGBA pixels: 965 MB) before libpng found the data
// missing. Deflate inflates at most 1032-fold (kMaxInflateRatio), so the chunk lengths refuse
// it first. The sizes stay far below the cell limit of any machine the tests run on.
TEST(Png, SmallFileDeclaringALargeImageIsRefusedBeforeDecoding) {
  TempDir dir;
  const auto check = [&](const std::string& name, const std::string& data,
                         std::vector<std::string> parts) {
    test::write_bytes(dir / name, data);
    parts.push_back(name);
    expect_error([&] { read_image(dir / name); }, ErrorCode::kFormat, parts);
  };
  // No rows at all: the IDAT is an empty zlib stream of 11 bytes.
  PngSpec rgba{4000, 3000, 16, 6, {}, {}, {}};
  check("rgba.png", encode_test_png(rgba),
        {"11 bytes of image data cannot hold 4000 x 3000 pixels", "96003000 bytes inflated",
         "1032-fold"});
  // Interlaced: the seven passes' rows, each with its filter byte (4000 x 3000 1-bit grey).
  PngSpec bits{4000, 3000, 1, 0, {bytes({0})}, {}, {}};
  std::string interlaced = encode_test_png(bits);
  std::string ihdr = interlaced.substr(16, 13);
  ihdr[12] = 1;  // Adam7
  interlaced.replace(8, 25, test::png_chunk("IHDR", ihdr));
  check("adam7.png", interlaced, {"cannot hold 4000 x 3000 pixels", "1506000 bytes inflated"});

  // At the bound exactly (11352 = 1032 x 11 bytes: one filter byte and 11351 pixels) the file
  // is libpng's to judge, and it finds the pixels missing.
  PngSpec at_bound{11351, 1, 8, 0, {}, {}, {}};
  test::write_bytes(dir / "bound.png", encode_test_png(at_bound));
  try {
    read_image(dir / "bound.png");
    ADD_FAILURE() << "bound.png was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_EQ(std::string(e.what()).find("cannot hold"), std::string::npos) << e.what();
  }
  PngSpec past_bound{11352, 1, 8, 0, {}, {}, {}};
  check("past.png", encode_test_png(past_bound), {"cannot hold 11352 x 1 pixels"});

  // A real, highly compressed image (libpng's own deflate of 3000 x 3000 white) is read.
  write_gray(dir / "white.png", 3000, 3000, std::vector<std::uint8_t>(9000000, 255));
  const Image white = read_image(dir / "white.png");
  EXPECT_EQ(white.samples.size(), 9000000u);
  EXPECT_LT(std::filesystem::file_size(dir / "white.png"), 100000u);
}

// ---- image as fitness ------------------------------------------------------------------------

TEST(ImageToFitness, BrightnessOverMaxWithRowsFlippedToTheSouth) {
  Image image;
  image.width = 2;
  image.height = 2;
  image.channels = 1;
  image.max_value = 255;
  image.samples = {255, 0, 51, 102};  // top row first
  const FitnessMap p = image_to_fitness(image, 0.5, {1.0, -2.0});
  EXPECT_EQ(p.nx(), 2);
  EXPECT_EQ(p.ny(), 2);
  EXPECT_DOUBLE_EQ(p.geometry().resolution, 0.5);
  EXPECT_EQ(p.geometry().origin, (Vec2{1.0, -2.0}));
  EXPECT_DOUBLE_EQ(p(0, 1), 1.0);  // top-left pixel is the north-west cell
  EXPECT_DOUBLE_EQ(p(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(p(0, 0), 0.2);
  EXPECT_DOUBLE_EQ(p(1, 0), 0.4);
}

TEST(ImageToFitness, ColourIsTheMeanOfRgbAndAlphaIsIgnored) {
  Image image;
  image.width = 2;
  image.height = 1;
  image.channels = 4;
  image.max_value = 65535;
  image.samples = {65535, 0, 0, 0, 65535, 65535, 65535, 12};
  const FitnessMap p = image_to_fitness(image, 1.0, {});
  EXPECT_DOUBLE_EQ(p(0, 0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(p(1, 0), 1.0);
}

}  // namespace
}  // namespace ghpf::io
