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

namespace ss = simplesoccer;
namespace fs = std::filesystem;

namespace {

std::string chromium_binary() {
  if (const char* env = std::getenv("CHROMIUM"); env != nullptr && *env != '\0') return env;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome", "google-chrome-stable"})
    for (const char* dir : {"/usr/bin", "/usr/local/bin"})
      if (access((std::string(dir) + "/" + name).c_str(), X_OK) == 0) return std::string(dir) + "/" + name;
  return "";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t{static_cast<unsigned char>(s[at])} << 24U) |
         (std::uint32_t{static_cast<unsigned char>(s[at + 1])} << 16U) |
         (std::uint32_t{static_cast<unsigned char>(s[at + 2])} << 8U) |
         std::uint32_t{static_cast<unsigned char>(s[at + 3])};
}

struct Image {
  std::uint32_t width = 0, height = 0, channels = 0;
  std::vector<unsigned char> pixels;  // rows of width * channels bytes
};

unsigned char paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<unsigned char>(pa <= pb && pa <= pc ? a : (pb <= pc ? b : c));
}

// Undoes the per-row PNG filters in place (8-bit samples).
void unfilter(const std::vector<unsigned char>& raw, Image& img) {
  const std::size_t stride = img.width * img.channels, bpp = img.channels;
  img.pixels.assign(stride * img.height, 0);
  for (std::size_t y = 0; y < img.height; ++y) {
    const unsigned char type = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* out = &img.pixels[y * stride];
    const unsigned char* up = y > 0 ? out - stride : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= bpp ? out[i - bpp] : 0, b = up ? up[i] : 0, c = (up && i >= bpp) ? up[i - bpp] : 0;
      const int pred = type == 1   ? a
                       : type == 2 ? b
                       : type == 3 ? (a + b) / 2
                       : type == 4 ? paeth(a, b, c)
                                   : 0;
      out[i] = static_cast<unsigned char>(in[i] + pred);
    }
  }
}

// Decodes an 8-bit RGB or RGBA, non-interlaced PNG (what Chromium writes); fails the test otherwise.
Image decode_png(const std::string& png) {
  Image img;
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat;
  for (std::size_t at = 8; at + 8 <= png.size();) {
    const std::uint32_t len = be32(png, at);
    const std::string type = png.substr(at + 4, 4);
    if (type == "IHDR") {
      img.width = be32(png, at + 8);
      img.height = be32(png, at + 12);
      EXPECT_EQ(png[at + 16], 8) << "bit depth";
      EXPECT_EQ(png[at + 20], 0) << "interlace";
      img.channels = png[at + 17] == 6 ? 4 : 3;
    }
    if (type == "IDAT") idat += png.substr(at + 8, len);
    at += 12 + len;
  }
  std::vector<unsigned char> raw((img.width * img.channels + 1) * img.height);
  uLongf size = static_cast<uLongf>(raw.size());
  EXPECT_EQ(uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()),
                       static_cast<uLong>(idat.size())),
            Z_OK);
  if (size == raw.size()) unfilter(raw, img);
  return img;
}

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
    const std::string cmd = "timeout 90 '" + binary_ +
                            "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                            " --disable-background-networking --disable-component-update --disable-sync"
                            " --user-data-dir='" +
                            (dir_ / profile).string() + "' --window-size=1000,700 " + mode + " 'file://" +
                            (dir_ / "replay.html").string() + "' > '" + out.string() + "' 2>/dev/null";
    return std::system(cmd.c_str());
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
