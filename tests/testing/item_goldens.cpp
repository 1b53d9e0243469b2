#include "item_goldens.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "image_compare.h"
#include "io/atomic_file.h"
#include "io/read_file.h"

namespace holo::testing {
namespace {

constexpr int kCell = 4;         // pixels a side
constexpr size_t kMinCells = 3;  // smaller items are anti-aliasing specks
constexpr double kCover = 0.9;   // of an item's cells within a cell of the other's

using Cells = std::set<int>;  // row * columns + column

std::map<std::string, Cells> item_cells(const std::vector<uint32_t>& ids, int w, int h,
                                        const view::Scene& scene, int& columns) {
  columns = (w + kCell - 1) / kCell;
  std::map<std::string, Cells> out;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint32_t id = ids[size_t(y) * size_t(w) + size_t(x)];
      if (id == 0 || id > scene.items.size()) continue;
      out[scene.items[id - 1].key].insert((y / kCell) * columns + x / kCell);
    }
  for (auto it = out.begin(); it != out.end();)
    it = it->second.size() < kMinCells ? out.erase(it) : std::next(it);
  return out;
}

std::vector<char> grid_of(const Cells& c, int columns, int rows) {
  std::vector<char> g(size_t(columns) * size_t(rows), 0);
  for (int k : c)
    if (k >= 0 && size_t(k) < g.size()) g[size_t(k)] = 1;
  return g;
}

nlohmann::json runs_of(const Cells& c) {
  nlohmann::json runs = nlohmann::json::array();
  for (auto it = c.begin(); it != c.end();) {
    const int start = *it;
    int end = start;
    while (++it != c.end() && *it == end + 1) ++end;
    runs.push_back({start, end - start + 1});
  }
  return runs;
}

Cells cells_of(const nlohmann::json& runs) {
  Cells c;
  for (const auto& r : runs)
    for (int k = 0; k < r[1].get<int>(); ++k) c.insert(r[0].get<int>() + k);
  return c;
}

}  // namespace

std::string check_golden_items(const std::vector<uint32_t>& ids, int width, int height,
                               const view::Scene& scene, const std::string& name) {
  namespace fs = std::filesystem;
  int columns = 0;
  const auto actual = item_cells(ids, width, height, scene, columns);
  const fs::path golden = fs::path(HOLORECON_SOURCE_DIR) / "screenshots" / (name + ".items.json");
  if (const char* u = std::getenv("HOLORECON_UPDATE_GOLDENS"); u && std::string(u) == "1") {
    // One item a line: a diff of the golden shows which items moved.
    std::string text = "{\"cell\": " + std::to_string(kCell) +
                       ", \"width\": " + std::to_string(width) +
                       ", \"height\": " + std::to_string(height) + ", \"items\": {";
    const char* sep = "\n";
    for (const auto& [key, cells] : actual) {
      text += sep + nlohmann::json(key).dump() + ": " + runs_of(cells).dump();
      sep = ",\n";
    }
    write_file_atomic(golden.string(), text + "\n}}\n");
    return "";
  }
  if (!fs::exists(golden))
    return "no per-item golden " + golden.string() +
           " (regenerate with HOLORECON_UPDATE_GOLDENS=1)";
  const nlohmann::json g = nlohmann::json::parse(read_file_bytes(golden.string()));
  if (g["width"] != width || g["height"] != height) return name + ": the picture's size differs";
  std::string problems;
  std::set<std::string> seen;
  for (const auto& [key, runs] : g["items"].items()) {
    seen.insert(key);
    const Cells want = cells_of(runs);
    const auto it = actual.find(key);
    const Cells none;
    const Cells& got = it == actual.end() ? none : it->second;
    const int rows = (height + kCell - 1) / kCell;
    const std::vector<char> a = grid_of(want, columns, rows), b = grid_of(got, columns, rows);
    const double kept = 1 - lost_cells(a, b, columns, rows),
                 placed = 1 - lost_cells(b, a, columns, rows);
    if (kept < kCover || placed < kCover)
      problems += " " + key + " (" + std::to_string(int(100 * kept)) + "% of it where it was, " +
                  std::to_string(int(100 * placed)) + "% of what is drawn where it was);";
  }
  for (const auto& [key, cells] : actual)
    if (!seen.count(key))
      problems += " " + key + " is new (" + std::to_string(cells.size()) + " cells);";
  return problems.empty() ? "" : name + ": items moved or missing:" + problems;
}

}  // namespace holo::testing
