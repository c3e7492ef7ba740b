// SPDX-License-Identifier: Apache-2.0
// Issue 14: reads that cannot end are refused, and what a message quotes stays printable.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/printable.hpp"
#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

TEST(EndlessReads, DevicesAndPipesAreRefusedBeforeReading) {
  expect_error([] { read_file("/dev/zero"); }, ErrorCode::kIo, {"/dev/zero", "a device"});
  expect_error([] { read_image("/dev/zero"); }, ErrorCode::kIo, {"a device"});
  expect_error([] { read_npy("/dev/zero"); }, ErrorCode::kIo, {"a device"});
  TempDir dir;
  // A FIFO with no writer: opening it for reading would wait for ever without O_NONBLOCK.
  const auto fifo = dir / "pipe.pgm";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_error([&] { read_image(fifo); }, ErrorCode::kIo, {"pipe.pgm", "a pipe"});
  expect_error([&] { read_file(dir.path()); }, ErrorCode::kIo, {"is a directory"});
  test::write_bytes(dir / "ok.txt", "four");
  EXPECT_EQ(read_file(dir / "ok.txt"), "four");
  test::write_bytes(dir / "empty.txt", "");
  EXPECT_EQ(read_file(dir / "empty.txt"), "");
}

TEST(Printable, EscapesControlBytesAndInvalidUtf8AndCaps) {
  EXPECT_EQ(printable("plain text"), "plain text");
  EXPECT_EQ(printable("a\nb\tc\r"), "a b c ");
  EXPECT_EQ(printable(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(printable("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(printable("caf\xc3\xa9"), "caf\xc3\xa9");       // valid UTF-8 kept
  EXPECT_EQ(printable("bad \xff\xfe"), "bad \\xff\\xfe");   // not UTF-8
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(printable("\xe2\x82"), "\\xe2\\x82");           // cut short
  EXPECT_EQ(printable(std::string(500, 'x'), 10), "xxxxxxxxxx...");
  // Never cut inside an escape or a character: "\x01" is 4 bytes and does not fit after 8.
  EXPECT_EQ(printable("abcdefgh\x01", 10), "abcdefgh...");
  EXPECT_EQ(printable(std::string(1000, 'y')).size(), kMessageBytes + 3);
}

}  // namespace
}  // namespace ghpf::io
