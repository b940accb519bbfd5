// PNG output through stb_image_write (Debian's libstb-dev), for water-sim's figures and the
// native window's screenshots, and the colour map of a height field: blue below rest, white
// at rest, red above, symmetric in magnitude.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sumyeon {

// 8-bit RGB rows top to bottom, each row with PNG filter 0 (scripts/figures.js reads them so).
bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);
// scale <= 0 picks the field's own largest magnitude.
std::vector<uint8_t> colourMap(const std::vector<float>& field, int n, float scale);

}  // namespace sumyeon
