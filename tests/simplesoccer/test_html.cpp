// The HTML replay viewer: its content, and a real render in headless Chromium when installed.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "simplesoccer/render.hpp"
#include "simplesoccer/replay.hpp"
#include "support.hpp"
#include "support/chromium.hpp"

namespace ss = simplesoccer;
namespace fs = std::filesystem;

namespace {

using test_support::chromium_binary;
using test_support::decode_png;
using test_support::Image;
using test_support::read_file;

double field_green_fraction(const Image& img) {
  if (img.pixels.empty()) return 0.0;
  std::size_t green = 0;
  for (std::size_t i = 0; i + 2 < img.pixels.size(); i += img.channels) {
    const int r = img.pixels[i], g = img.pixels[i + 1], b = img.pixels[i + 2];
    green += (std::abs(r - 0x2e) < 12 && std::abs(g - 0x8b) < 12 && std::abs(b - 0x3a) < 12) ? 1 : 0;
  }
  return static_cast<double>(green) / static_cast<double>(img.width * img.height);
}

ss::Replay demo_replay() { return ss::play_demo(ss::default_config(), 2, 1, 3); }

TEST(Html, PageIsSelfContainedWithControls) {
  const std::string page = ss::html_page(demo_replay());
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  for (const char* part : {"<canvas", "id=\"play\"", "type=\"range\"", "id=\"tick\"", "\"frames\":[[0,"})
    EXPECT_NE(page.find(part), std::string::npos) << part;
}

class Chromium : public ::testing::Test {
 protected:
  void SetUp() override {
    binary_ = chromium_binary();
    if (binary_.empty())
      GTEST_SKIP() << "no chromium binary (install the Debian package `chromium` or set CHROMIUM)";
    dir_ = fs::temp_directory_path() / ("ss_html_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    const ss::Replay r = demo_replay();
    frames_ = r.frames.size();
    last_tick_ = r.frames.back().tick;
    std::ofstream(dir_ / "replay.html") << ss::html_page(r);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // Runs headless Chromium on the page with `mode` (--dump-dom or --screenshot=...); returns its exit status.
  int run(const std::string& mode, const std::string& profile, const fs::path& out) const {
    return test_support::run_chromium(binary_, dir_ / profile, "1000,700", mode,
                                      "file://" + (dir_ / "replay.html").string(), out);
  }

  std::string binary_;
  fs::path dir_;
  std::size_t frames_ = 0;
  int last_tick_ = 0;
};

TEST_F(Chromium, ScriptRunsAndShowsTheTickCounter) {
  ASSERT_EQ(run("--dump-dom", "profile-dom", dir_ / "dom.html"), 0);
  const std::string dom = read_file(dir_ / "dom.html");
  EXPECT_NE(dom.find("data-drawn=\"" + std::to_string(frames_) + "\""), std::string::npos)
      << dom.substr(0, 400);
  EXPECT_TRUE(
      std::regex_search(dom, std::regex("id=\"tick\">tick \\d+ / " + std::to_string(last_tick_) + "<")));
  EXPECT_TRUE(std::regex_search(dom, std::regex("west \\d+ - \\d+ east")));
}

// A replay whose texts try to close the script element runs nothing in the viewer: the page
// still draws, and the injected script never ran.
TEST_F(Chromium, AHostileReplayRunsNoScript) {
  ss::Replay r = demo_replay();
  r.end_reason = "</script><script>document.body.dataset.injected='yes'</script><script>";
  const std::string page = ss::html_page(r);
  EXPECT_EQ(page.find("</script><script>document"), std::string::npos);
  std::ofstream(dir_ / "replay.html") << page;
  ASSERT_EQ(run("--dump-dom", "profile-hostile", dir_ / "dom.html"), 0);
  const std::string dom = read_file(dir_ / "dom.html");
  EXPECT_EQ(dom.find("data-injected"), std::string::npos) << "the injected script ran";
  EXPECT_NE(dom.find("data-drawn=\"" + std::to_string(frames_) + "\""), std::string::npos)
      << dom.substr(0, 400);
}

TEST_F(Chromium, ScreenshotShowsTheField) {
  const fs::path shot = dir_ / "shot.png";
  ASSERT_EQ(run("--screenshot='" + shot.string() + "'", "profile-shot", dir_ / "log.txt"), 0);
  ASSERT_TRUE(fs::exists(shot));
  const Image img = decode_png(read_file(shot));
  EXPECT_EQ(img.width, 1000U);
  EXPECT_EQ(img.height, 700U);
  // The canvas is 63 x 33 cells of 14 px, almost all of it field green: well over a quarter of the window.
  EXPECT_GT(field_green_fraction(img), 0.25);
}

}  // namespace
