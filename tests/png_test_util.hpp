// Decoding the PNGs `sgfpt plot` draws, for the plot tests: IDAT inflated by zlib (libz.so.1,
// opened at run time so that the tests need no link flag), scanlines unfiltered, the saturated
// pixels of the plot area counted.
#pragma once

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace png_test {
namespace fs = std::filesystem;

inline std::string slurp_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline uint32_t be32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

struct Image {
  uint32_t width = 0, height = 0;
  size_t channels = 0;
  std::vector<unsigned char> pixels;  // unfiltered, channels bytes per pixel
};

// Decodes an 8-bit RGB or RGBA PNG; fails the test (returns empty) otherwise.
inline Image decode_png(const fs::path& file) {
  const std::string s = slurp_bytes(file);
  Image img;
  EXPECT_GE(s.size(), 33u) << file;
  if (s.size() < 33) return img;
  EXPECT_EQ(s.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file;
  EXPECT_EQ(s.substr(12, 4), "IHDR") << file;
  img.width = be32(s, 16);
  img.height = be32(s, 20);
  const int depth = static_cast<unsigned char>(s[24]), type = static_cast<unsigned char>(s[25]);
  EXPECT_EQ(depth, 8) << file;
  EXPECT_TRUE(type == 2 || type == 6) << file << ": colour type " << type;
  img.channels = type == 6 ? 4 : 3;
  std::string idat;
  for (size_t at = 8; at + 12 <= s.size();) {
    const uint32_t len = be32(s, at);
    if (s.compare(at + 4, 4, "IDAT") == 0) idat += s.substr(at + 8, len);
    at += 12 + len;
  }
  using Uncompress = int (*)(unsigned char*, unsigned long*, const unsigned char*, unsigned long);
  static void* zlib = dlopen("libz.so.1", RTLD_NOW);
  EXPECT_NE(zlib, nullptr) << "libz.so.1 (Debian zlib1g) is needed to decode the PNGs";
  if (!zlib) return img;
  const auto uncompress = reinterpret_cast<Uncompress>(dlsym(zlib, "uncompress"));
  const size_t stride = img.width * img.channels;
  std::vector<unsigned char> raw(img.height * (stride + 1));
  unsigned long raw_size = raw.size();
  const int rc = uncompress(raw.data(), &raw_size,
                            reinterpret_cast<const unsigned char*>(idat.data()), idat.size());
  EXPECT_EQ(rc, 0) << file << ": zlib error";
  EXPECT_EQ(raw_size, raw.size()) << file;
  if (rc != 0 || raw_size != raw.size()) return img;
  img.pixels.assign(img.height * stride, 0);
  const size_t bpp = img.channels;
  for (size_t y = 0; y < img.height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* out = &img.pixels[y * stride];
    const unsigned char* up = y ? &img.pixels[(y - 1) * stride] : nullptr;
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= bpp ? out[x - bpp] : 0, b = up ? up[x] : 0,
                c = (up && x >= bpp) ? up[x - bpp] : 0;
      int pred = 0;
      switch (filter) {
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default: break;
      }
      out[x] = static_cast<unsigned char>(in[x] + pred);
    }
  }
  return img;
}

// Saturated (non-grey) pixels in the central part of the image, where every figure's plot area
// is: data curves are coloured, while background, grid, axes and text are white, grey or black.
inline size_t coloured_pixels(const Image& img) {
  size_t n = 0;
  for (uint32_t y = img.height / 8; y < img.height * 7 / 8; ++y)
    for (uint32_t x = img.width / 6; x < img.width * 3 / 4; ++x) {
      const unsigned char* p = &img.pixels[(y * img.width + x) * img.channels];
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if (hi - lo > 80 && (img.channels == 3 || p[3] > 128)) ++n;
    }
  return n;
}

// NAME.gp and NAME.png in dir, the PNG 1200x800 with more than min_coloured coloured pixels.
inline void expect_figure(const fs::path& dir, const std::string& name, size_t min_coloured = 1500) {
  SCOPED_TRACE(name);
  ASSERT_TRUE(fs::exists(dir / (name + ".gp"))) << dir / (name + ".gp");
  ASSERT_TRUE(fs::exists(dir / (name + ".png"))) << dir / (name + ".png");
  const Image img = decode_png(dir / (name + ".png"));
  EXPECT_EQ(img.width, 1200u);
  EXPECT_EQ(img.height, 800u);
  if (!img.pixels.empty()) {
    EXPECT_GT(coloured_pixels(img), min_coloured) << "blank plot area";
  }
}

}  // namespace png_test
