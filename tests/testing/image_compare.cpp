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

namespace {

constexpr int kInkCell = 4;

constexpr int kInkClasses = 7;  // dark strokes, and six hues of saturated ones

// The ink class of a pixel: 0 dark and grey (text, walls, hatching), 1-6 a
// saturated colour by its hue (the plan view's blue outline over the dark
// evidence of seen walls, green doors, a wall's colour), -1 none.
int ink_class(const uint8_t* px) {
  const int r = px[0], g = px[1], b = px[2];
  const int hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi - lo >= 100) {
    double h = hi == r   ? double(g - b) / (hi - lo)
               : hi == g ? 2.0 + double(b - r) / (hi - lo)
                         : 4.0 + double(r - g) / (hi - lo);
    if (h < 0) h += 6;
    return 1 + std::min(5, int(h));
  }
  return (299 * r + 587 * g + 114 * b) / 1000 < 110 ? 0 : -1;
}

// Per ink class, the cells (row * columns + column) holding its pixels.
std::vector<std::vector<char>> ink_cells(const view::Image& img, int& columns, int& rows) {
  columns = (img.width + kInkCell - 1) / kInkCell;
  rows = (img.height + kInkCell - 1) / kInkCell;
  std::vector<std::vector<char>> cells(kInkClasses,
                                       std::vector<char>(size_t(columns) * size_t(rows), 0));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const int k = ink_class(&img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4]);
      if (k >= 0)
        cells[size_t(k)][size_t(y / kInkCell) * size_t(columns) + size_t(x / kInkCell)] = 1;
    }
  return cells;
}

}  // namespace

std::string check_golden_ink(const view::Image& actual, const std::string& name, double max_lost) {
  namespace fs = std::filesystem;
  const fs::path golden = fs::path(HOLORECON_SOURCE_DIR) / "screenshots" / (name + ".png");
  if (const char* u = std::getenv("HOLORECON_UPDATE_GOLDENS"); u && std::string(u) == "1")
    return "";  // check_golden writes the picture
  if (!fs::exists(golden)) return "no golden " + golden.string();
  const view::Image g = view::read_png(golden.string());
  if (g.width != actual.width || g.height != actual.height) return name + ": size differs";
  int columns = 0, rows = 0;
  const auto want = ink_cells(g, columns, rows), got = ink_cells(actual, columns, rows);
  std::string problems;
  for (int k = 0; k < kInkClasses; ++k) {
    const double lost = lost_cells(want[size_t(k)], got[size_t(k)], columns, rows),
                 extra = lost_cells(got[size_t(k)], want[size_t(k)], columns, rows);
    if (lost <= max_lost && extra <= max_lost) continue;
    problems += std::string(" ") + (k == 0 ? "dark" : "hue " + std::to_string(k)) + ": " +
                std::to_string(100 * lost) + "% of the golden's strokes gone, " +
                std::to_string(100 * extra) + "% of those drawn new;";
  }
  if (problems.empty()) return "";
  return name + ": strokes differ (at most " + std::to_string(100 * max_lost) +
         "% a class):" + problems + " golden " + golden.string();
}

double lost_cells(const std::vector<char>& a, const std::vector<char>& b, int columns, int rows) {
  size_t marked = 0, lost = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      if (!a[size_t(r) * size_t(columns) + size_t(c)]) continue;
      ++marked;
      bool near = false;
      for (int dr = -1; dr <= 1 && !near; ++dr)
        for (int dc = -1; dc <= 1 && !near; ++dc)
          near = r + dr >= 0 && r + dr < rows && c + dc >= 0 && c + dc < columns &&
                 b[size_t(r + dr) * size_t(columns) + size_t(c + dc)];
      lost += !near;
    }
  return marked ? double(lost) / double(marked) : 0.0;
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
