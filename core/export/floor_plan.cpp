#include "floor_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>

#include "error.h"
#include "formats.h"
#include "modules/module_loader.h"
#include "plan_module.h"

namespace holo {

std::string plan_date() {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"))
    t = std::time_t(std::strtoll(epoch, nullptr, 10));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
  return buf;
}

PlanRoom plan_room(const std::string& id, const Ring& aligned,
                   const std::vector<OutlineEdge>& edges) {
  PlanRoom room;
  room.id = id;
  // Counter-clockwise in plan (x, y): the aligned ring mirrored, and reversed
  // when mirroring turned it; then edge i of the aligned ring (i -> i+1) is
  // edge n-2-i of the reversed one (its ends swapped), its label with it.
  for (const V2& q : aligned) room.outline.push_back(to_plan(q));
  const bool reverse = signed_area(room.outline) < 0;
  if (reverse) std::reverse(room.outline.begin(), room.outline.end());
  const size_t n = room.outline.size();
  for (size_t i = 0; i < n; ++i) {
    PlanWall w;
    w.a = room.outline[i];
    w.b = room.outline[(i + 1) % n];
    w.length = (w.b - w.a).norm();
    const size_t src = reverse ? (2 * n - 2 - i) % n : i;  // the aligned edge it is
    if (src < edges.size()) {
      w.label = edges[src].label;
      w.kind = edges[src].kind;
      w.seen = edges[src].seen;
    }
    room.perimeter += w.length;
    room.walls.push_back(w);
  }
  room.area = signed_area(room.outline);
  return room;
}

namespace {
void write_by_module(const FloorPlan& plan, const std::string& path, PlanFormat format) {
  const auto write = reinterpret_cast<PlanWriter>(
      module_function(kPlanModule, kPlanSymbol, "writing a floor plan",
                      "build the holorecon_plan target, or export a model (.obj, .ply, .stl, "
                      ".glb) instead"));
  std::string error;
  write(plan, path, format, error);
  if (!error.empty()) throw Error(error);
}
}  // namespace

void write_plan_svg(const FloorPlan& plan, const std::string& path) {
  write_by_module(plan, path, PlanFormat::kSvg);
}
void write_plan_pdf(const FloorPlan& plan, const std::string& path) {
  write_by_module(plan, path, PlanFormat::kPdf);
}
void write_plan_dxf(const FloorPlan& plan, const std::string& path) {
  write_by_module(plan, path, PlanFormat::kDxf);
}

namespace {

// A plan's numbers are finite and of a room's size: dxflib formats each into
// a fixed buffer (1e239 overflowed it), and no format can say inf or NaN.
void check_plan_numbers(const FloorPlan& plan, const std::string& path) {
  constexpr double kLargest = 1e7;  // m: no room is larger, wherever its frame starts
  auto bad = [&](const V2& q) { return !q.allFinite() || q.cwiseAbs().maxCoeff() > kLargest; };
  for (const PlanRoom& r : plan.rooms) {
    for (const V2& q : r.outline)
      if (bad(q))
        throw Error(path + ": " + r.id + " has a corner beyond 10 000 km or not a number");
    if (!std::isfinite(r.area)) throw Error(path + ": " + r.id + "'s area is not a number");
  }
  for (const PlanOpening& o : plan.openings)
    if (bad(o.a) || bad(o.b) || !std::isfinite(o.width + o.sill + o.head))
      throw Error(path + ": " + o.id + " has a size or place that is not a number");
}

}  // namespace

void write_floor_plan(const FloorPlan& plan, const std::string& path) {
  check_plan_numbers(plan, path);
  const std::string ext = extension_of(path);
  if (ext == "svg") return write_plan_svg(plan, path);
  if (ext == "pdf") return write_plan_pdf(plan, path);
  if (ext == "dxf") return write_plan_dxf(plan, path);
  throw Error(path + ": a floor plan is written as .svg, .pdf or .dxf");
}

}  // namespace holo
