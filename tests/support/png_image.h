// PNG files read back for the tests that render (stb_image): RGB pixels, row by row.
#pragma once

#include <filesystem>
#include <vector>

namespace geotext::test {

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> px;  // RGB
};

// The image in `p`; w = h = 0 and no pixels when it is missing or not an image.
Image read_png(const std::filesystem::path& p);

}  // namespace geotext::test
