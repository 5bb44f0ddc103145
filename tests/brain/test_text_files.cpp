// Every text file the project reads (rule files, experiments, membership functions, game logs,
// run-folder tables) goes through brain::read_text_file: a FIFO or a device is refused at once,
// never read for ever or waited on, and a file larger than the bound is refused.
#include <gtest/gtest.h>

#include <fstream>

#include "brain/text_io.hpp"
#include "support/fifo.hpp"
#include "support/scratch_dir.hpp"

namespace {

TEST(TextFiles, AFifoOrADeviceIsRefusedWithoutBlocking) {
  const test_support::ScratchDir dir("text-files");
  const auto fifo = test_support::make_fifo(dir.path());
  const std::string e =
      test_support::error_without_blocking(fifo, [&] { brain::read_text_file(fifo, "rule file"); });
  EXPECT_NE(e.find("fifo: rule file is not a regular file"), std::string::npos) << e;
  const std::string zero = test_support::error_without_blocking(
      fifo, [&] { brain::read_text_file("/dev/zero", "experiment", 1 << 20); });
  EXPECT_NE(zero.find("/dev/zero: experiment is not a regular file"), std::string::npos) << zero;
}

TEST(TextFiles, AFileLargerThanTheBoundIsRefused) {
  const test_support::ScratchDir dir("text-files");
  std::ofstream(dir.path() / "big") << std::string(5000, 'x');
  EXPECT_EQ(brain::read_text_file(dir.path() / "big", "file", 5000).size(), 5000u);
  try {
    brain::read_text_file(dir.path() / "big", "game log", 4999);
    FAIL() << "read past the bound";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("big: game log larger than 4999 bytes"), std::string::npos)
        << e.what();
  }
}

}  // namespace
