// png_stats FILE.png X0 : prints "width height covered blue red green" for a viewer screenshot,
// where the last four are fractions of the pixels right of column X0 (the 3D view): pixels
// that differ from the background, and pixels of the heat map's saturated blue, red and green.
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: png_stats FILE.png X0\n");
    return 2;
  }
  int w, h, n;
  unsigned char* p = stbi_load(argv[1], &w, &h, &n, 3);
  if (!p) {
    std::fprintf(stderr, "%s: not a readable PNG\n", argv[1]);
    return 2;
  }
  const int x0 = std::atoi(argv[2]);
  // The background is the colour of the view's top-right pixel.
  const unsigned char* bg = p + 3 * (w - 1);
  long total = 0, covered = 0, blue = 0, red = 0, green = 0;
  for (int y = 0; y < h; ++y)
    for (int x = x0; x < w; ++x) {
      const unsigned char* c = p + 3 * (size_t(y) * w + x);
      ++total;
      if (std::abs(c[0] - bg[0]) + std::abs(c[1] - bg[1]) + std::abs(c[2] - bg[2]) > 30) ++covered;
      if (c[2] > 150 && c[0] < 60 && c[1] < 90) ++blue;
      if (c[0] > 150 && c[1] < 90 && c[2] < 60) ++red;
      if (c[1] > 150 && c[0] < 90 && c[2] < 60) ++green;
    }
  std::printf("%d %d %.4f %.4f %.4f %.4f\n", w, h, double(covered) / total, double(blue) / total,
              double(red) / total, double(green) / total);
  stbi_image_free(p);
  return 0;
}
