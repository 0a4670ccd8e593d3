#include "tests/support/png_image.h"

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

namespace geotext::test {

Image read_png(const std::filesystem::path& p) {
  Image img;
  int n = 0;
  unsigned char* data = stbi_load(p.c_str(), &img.w, &img.h, &n, 3);
  if (data) {
    img.px.assign(data, data + static_cast<size_t>(img.w) * img.h * 3);
    stbi_image_free(data);
  }
  return img;
}

}  // namespace geotext::test
