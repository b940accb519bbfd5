// PNG output (see png_image.h): the encoding is stb_image_write's.
#include "core/png_image.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>

namespace sumyeon {

bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  if (width < 1 || height < 1 || rgb.size() != static_cast<size_t>(width) * height * 3) return false;
  std::ofstream file(path, std::ios::binary);
  if (!file) return false;
  stbi_write_force_png_filter = 0;  // NOTE: filter 0 on every row, as figures.js expects
  auto put = [](void* context, void* data, int size) {
    static_cast<std::ofstream*>(context)->write(static_cast<const char*>(data), size);
  };
  int ok = stbi_write_png_to_func(put, &file, width, height, 3, rgb.data(), width * 3);
  file.flush();
  return ok != 0 && static_cast<bool>(file);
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
