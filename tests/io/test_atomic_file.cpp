// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "io/io_test_util.hpp"

namespace ghpf::io {
namespace {

using test::expect_error;
using test::TempDir;

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  TempDir dir;
  const auto file = dir / "out.txt";
  write_file_atomically(file, [](std::ostream& out) { out << "hello\n"; });
  EXPECT_EQ(test::read_bytes(file), "hello\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, BytesOverloadReplacesAnExistingFile) {
  TempDir dir;
  const auto file = dir / "out.bin";
  test::write_bytes(file, "old contents");
  write_file_atomically(file, std::string_view("new\0bytes", 9));
  EXPECT_EQ(test::read_bytes(file), std::string("new\0bytes", 9));
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(AtomicFile, ThrowingCallbackLeavesNoFileAndNoTemporary) {
  TempDir dir;
  const auto file = dir / "never.txt";
  EXPECT_THROW(write_file_atomically(file,
                                     [](std::ostream& out) {
                                       out << "partial output";
                                       throw std::runtime_error("callback failed");
                                     }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, ThrowingCallbackLeavesAnExistingFileUntouched) {
  TempDir dir;
  const auto file = dir / "keep.txt";
  test::write_bytes(file, "precious");
  EXPECT_THROW(write_file_atomically(file,
                                     [](std::ostream& out) {
                                       out << "garbage";
                                       throw Error(ErrorCode::kCancelled, "stopped");
                                     }),
               Error);
  EXPECT_EQ(test::read_bytes(file), "precious");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.txt"});
}

TEST(AtomicFile, MissingFolderIsAnIoErrorNamingTheFile) {
  TempDir dir;
  const auto file = dir / "no_such_dir" / "out.txt";
  expect_error([&] { write_file_atomically(file, "x"); }, ErrorCode::kIo, {file.string()});
}

TEST(AtomicFile, TargetThatIsAFolderIsAnIoErrorAndCleansUp) {
  TempDir dir;
  std::filesystem::create_directory(dir / "sub");
  std::filesystem::create_directory(dir / "sub" / "inner");  // rename cannot replace it
  test::write_bytes(dir / "sub" / "inner" / "f", "x");
  expect_error([&] { write_file_atomically(dir / "sub" / "inner", "x"); }, ErrorCode::kIo);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});
  std::vector<std::string> in_sub;
  for (const auto& e : std::filesystem::directory_iterator(dir / "sub")) {
    in_sub.push_back(e.path().filename().string());
  }
  EXPECT_EQ(in_sub, std::vector<std::string>{"inner"});
}

TEST(ReadFile, ReadsBinaryContents) {
  TempDir dir;
  const std::string bytes("a\0b\r\nc", 6);
  test::write_bytes(dir / "f", bytes);
  EXPECT_EQ(read_file(dir / "f"), bytes);
  test::write_bytes(dir / "empty", "");
  EXPECT_EQ(read_file(dir / "empty"), "");
}

TEST(ReadFile, MissingFileOrFolderIsAnIoError) {
  TempDir dir;
  expect_error([&] { read_file(dir / "missing.pgm"); }, ErrorCode::kIo,
               {"missing.pgm", "cannot open"});
  expect_error([&] { read_file(dir.path()); }, ErrorCode::kIo, {"is a directory"});
}

}  // namespace
}  // namespace ghpf::io
