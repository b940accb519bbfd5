// PNG output for water-sim figures (see png_writer.h).
#include "tools/png_writer.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace sumyeon {
namespace {

uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  std::vector<uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put32(out, crc32(body.data(), body.size()));
}

// A zlib stream of stored (uncompressed) deflate blocks.
std::vector<uint8_t> zlibStored(const std::vector<uint8_t>& raw) {
  std::vector<uint8_t> z = {0x78, 0x01};
  size_t pos = 0;
  do {
    size_t len = std::min<size_t>(65535, raw.size() - pos);
    bool last = pos + len == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(static_cast<uint8_t>(len));
    z.push_back(static_cast<uint8_t>(len >> 8));
    z.push_back(static_cast<uint8_t>(~len));
    z.push_back(static_cast<uint8_t>(~len >> 8));
    z.insert(z.end(), raw.begin() + static_cast<long>(pos), raw.begin() + static_cast<long>(pos + len));
    pos += len;
  } while (pos < raw.size());
  uint32_t a = 1, b = 0;
  for (uint8_t c : raw) { a = (a + c) % 65521; b = (b + a) % 65521; }
  put32(z, (b << 16) | a);
  return z;
}

}  // namespace

bool writePng(const std::string& path, int w, int h, const std::vector<uint8_t>& rgb) {
  std::vector<uint8_t> raw;
  raw.reserve(static_cast<size_t>(h) * (w * 3 + 1));
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);  // filter: none
    auto row = rgb.begin() + static_cast<long>(y) * w * 3;
    raw.insert(raw.end(), row, row + w * 3);
  }
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  put32(ihdr, static_cast<uint32_t>(w));
  put32(ihdr, static_cast<uint32_t>(h));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit RGB
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", zlibStored(raw));
  chunk(png, "IEND", {});
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  return static_cast<bool>(f);
}

std::vector<uint8_t> colourMap(const std::vector<float>& field, int n, float scale) {
  if (scale <= 0.0f) {
    for (float v : field) scale = std::max(scale, std::fabs(v));
    if (scale <= 0.0f) scale = 1.0f;
  }
  std::vector<uint8_t> rgb(static_cast<size_t>(n) * n * 3);
  // Row 0 is z = -L/2 (the cannon's edge): draw it at the bottom so +z points up.
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      float t = std::clamp(field[static_cast<size_t>(row) * n + col] / scale, -1.0f, 1.0f);
      float a = std::sqrt(std::fabs(t));  // lifts faint waves into view
      float r = t > 0 ? 1.0f : 1.0f - a, g = 1.0f - a * 0.85f, b = t < 0 ? 1.0f : 1.0f - a;
      uint8_t* p = &rgb[(static_cast<size_t>(n - 1 - row) * n + col) * 3];
      p[0] = static_cast<uint8_t>(std::lround(r * 255.0f));
      p[1] = static_cast<uint8_t>(std::lround(g * 255.0f));
      p[2] = static_cast<uint8_t>(std::lround(b * 255.0f));
    }
  return rgb;
}

}  // namespace sumyeon
