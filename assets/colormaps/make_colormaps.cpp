// Regenerates the colormap tables in this folder (not part of the build; run by hand):
//   g++ -std=c++20 -O1 -I/usr/include/pcl-1.13 -I/usr/include/eigen3 make_colormaps.cpp -lpcl_common -o /tmp/mk
//   /tmp/mk .
// viridis and glasbey are copied from PCL's tables (pcl/common/colors.h, BSD licence;
// viridis is matplotlib's, CC0); gray and rainbow are computed here.
#include <pcl/common/colors.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

void write(const std::string& dir, const char* name, const char* source, auto&& at) {
  const std::string path = dir + "/" + name + ".csv";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "# %s: 256 rows r,g,b (0..255). %s\n", name, source);
  for (int i = 0; i < 256; ++i) {
    int rgb[3];
    at(i, rgb);
    std::fprintf(f, "%d,%d,%d\n", rgb[0], rgb[1], rgb[2]);
  }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  write(dir, "viridis", "From PCL's pcl::ViridisLUT (matplotlib's viridis, perceptually uniform).",
        [](int i, int* c) {
          const auto v = pcl::ViridisLUT::at(i);
          c[0] = v.r, c[1] = v.g, c[2] = v.b;
        });
  write(dir, "glasbey", "From PCL's pcl::GlasbeyLUT (maximally distinct colours, for track IDs).",
        [](int i, int* c) {
          const auto v = pcl::GlasbeyLUT::at(i);
          c[0] = v.r, c[1] = v.g, c[2] = v.b;
        });
  write(dir, "gray", "Linear ramp from black to white.", [](int i, int* c) { c[0] = c[1] = c[2] = i; });
  // The default for points: grey on a dark background, a map no track colouring uses.
  write(dir, "greys", "Ramp from (88, 88, 96) to (238, 238, 238): points, visible on a dark background.",
        [](int i, int* c) {
          const double t = i / 255.0;
          c[0] = c[1] = static_cast<int>(std::lround(88 + 150 * t));
          c[2] = static_cast<int>(std::lround(96 + 142 * t));
        });
  write(dir, "rainbow", "HSV hue 240 deg (blue) to 0 deg (red), full saturation and value.",
        [](int i, int* c) {
          const double h = 4.0 * (1.0 - i / 255.0);  // hue in sextants, 4 = blue
          const int sextant = static_cast<int>(std::floor(h));
          const double f = h - sextant;
          const double q = 1 - f, t = f;
          double r = 0, g = 0, b = 0;
          switch (sextant) {
            case 0: r = 1, g = t, b = 0; break;
            case 1: r = q, g = 1, b = 0; break;
            case 2: r = 0, g = 1, b = t; break;
            case 3: r = 0, g = q, b = 1; break;
            default: r = 0, g = 0, b = 1; break;
          }
          c[0] = static_cast<int>(std::lround(255 * r));
          c[1] = static_cast<int>(std::lround(255 * g));
          c[2] = static_cast<int>(std::lround(255 * b));
        });
  return 0;
}
