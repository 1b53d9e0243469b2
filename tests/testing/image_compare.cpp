#include "image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "render/png_io.h"

namespace holo::testing {

ImageDiff compare_images(const view::Image& a, const view::Image& b, int tol) {
  ImageDiff d;
  d.same_size = a.width == b.width && a.height == b.height;
  if (!d.same_size) return d;
  size_t bad = 0;
  d.max_diff = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c)
      m = std::max(m, std::abs(int(a.rgba[i + size_t(c)]) - int(b.rgba[i + size_t(c)])));
    d.max_diff = std::max(d.max_diff, m);
    bad += m > tol;
  }
  d.share = double(bad) / double(a.rgba.size() / 4);
  return d;
}

std::string check_golden(const view::Image& actual, const std::string& name, int tol,
                         double max_share) {
  namespace fs = std::filesystem;
  const fs::path golden = fs::path(HOLORECON_SOURCE_DIR) / "screenshots" / (name + ".png");
  if (const char* u = std::getenv("HOLORECON_UPDATE_GOLDENS"); u && std::string(u) == "1") {
    fs::create_directories(golden.parent_path());
    view::write_png(golden.string(), actual);
    return "";
  }
  const fs::path out = fs::path(HOLORECON_TEST_OUTPUT_DIR);
  fs::create_directories(out);
  const fs::path actual_path = out / (name + ".actual.png"), diff_path = out / (name + ".diff.png");
  if (!fs::exists(golden)) {
    view::write_png(actual_path.string(), actual);
    return "no golden " + golden.string() + " (actual written to " + actual_path.string() +
           "; regenerate with HOLORECON_UPDATE_GOLDENS=1)";
  }
  const view::Image g = view::read_png(golden.string());
  const ImageDiff d = compare_images(actual, g, tol);
  if (d.same_size && d.share <= max_share) return "";
  view::write_png(actual_path.string(), actual);
  if (d.same_size) {
    view::Image diff = actual;
    for (size_t i = 0; i < diff.rgba.size(); i += 4) {
      int m = 0;
      for (int c = 0; c < 3; ++c)
        m = std::max(m, std::abs(int(actual.rgba[i + size_t(c)]) - int(g.rgba[i + size_t(c)])));
      const uint8_t v = uint8_t(std::min(255, m * 4));
      diff.rgba[i] = m > tol ? 255 : v / 3;
      diff.rgba[i + 1] = diff.rgba[i + 2] = uint8_t(v / 3);
      diff.rgba[i + 3] = 255;
    }
    view::write_png(diff_path.string(), diff);
  }
  return name + ": " +
         (d.same_size ? std::to_string(100 * d.share) + "% of pixels differ by more than " +
                            std::to_string(tol) + " (max " + std::to_string(d.max_diff) + ")"
                      : std::string("size differs")) +
         "; actual " + actual_path.string() + (d.same_size ? ", diff " + diff_path.string() : "") +
         ", golden " + golden.string();
}

double non_background_share(const view::Image& img) {
  size_t n = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(img.rgba[i + size_t(c)]) - int(img.rgba[size_t(c)])) > 8) {
        ++n;
        break;
      }
  return double(n) / double(img.rgba.size() / 4);
}

}  // namespace holo::testing
