// Writes an RGB PNG with no compression library (stored deflate blocks), and maps a height
// field to colours: blue below rest, white at rest, red above, symmetric in magnitude.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sumyeon {

bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);
// scale <= 0 picks the field's own largest magnitude.
std::vector<uint8_t> colourMap(const std::vector<float>& field, int n, float scale);

}  // namespace sumyeon
