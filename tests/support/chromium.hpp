// Headless Chromium for the page tests: where it is, and the PNG screenshots it writes, decoded.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace test_support {

inline std::string chromium_binary() {
  if (const char* env = std::getenv("CHROMIUM"); env != nullptr && *env != '\0') return env;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome", "google-chrome-stable"})
    for (const char* dir : {"/usr/bin", "/usr/local/bin"})
      if (access((std::string(dir) + "/" + name).c_str(), X_OK) == 0) return std::string(dir) + "/" + name;
  return "";
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t{static_cast<unsigned char>(s[at])} << 24U) |
         (std::uint32_t{static_cast<unsigned char>(s[at + 1])} << 16U) |
         (std::uint32_t{static_cast<unsigned char>(s[at + 2])} << 8U) |
         std::uint32_t{static_cast<unsigned char>(s[at + 3])};
}

struct Image {
  std::uint32_t width = 0, height = 0, channels = 0;
  std::vector<unsigned char> pixels;  // rows of width * channels bytes
};

inline unsigned char paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<unsigned char>(pa <= pb && pa <= pc ? a : (pb <= pc ? b : c));
}

// Undoes the per-row PNG filters in place (8-bit samples).
inline void unfilter(const std::vector<unsigned char>& raw, Image& img) {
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
inline Image decode_png(const std::string& png) {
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

// Headless Chromium on `url` with `mode` (--dump-dom, or --screenshot=FILE), its profile in
// `profile`, a window of `window` ("W,H") and what it prints in `out`; returns its exit status.
inline int run_chromium(const std::string& binary, const std::filesystem::path& profile,
                        const std::string& window, const std::string& mode, const std::string& url,
                        const std::filesystem::path& out) {
  const std::string cmd = "timeout 90 '" + binary +
                          "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --user-data-dir='" +
                          profile.string() + "' --window-size=" + window + " " + mode + " '" + url + "' > '" +
                          out.string() + "' 2>/dev/null";
  return std::system(cmd.c_str());
}

// The colour at pixel (x, y).
struct Rgb {
  int r = 0, g = 0, b = 0;
};
inline Rgb pixel(const Image& img, std::uint32_t x, std::uint32_t y) {
  const std::size_t at = (static_cast<std::size_t>(y) * img.width + x) * img.channels;
  if (at + 2 >= img.pixels.size()) return {};
  return {img.pixels[at], img.pixels[at + 1], img.pixels[at + 2]};
}

}  // namespace test_support
