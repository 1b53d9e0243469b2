#include "storey.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "io/read_file.h"
#include "union_find.h"

namespace holo {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

V2 placed(const PlanMove& m, const json& xyz) {
  const Vec3d p =
      m.apply(Vec3d(xyz.at(0).get<double>(), xyz.at(1).get<double>(), xyz.at(2).get<double>()));
  return V2(p.x(), p.z());
}

// The rooms of one finished run, placed.
std::vector<StoreyRoom> rooms_of(const ProjectScan& s, const json& report) {
  std::vector<StoreyRoom> out;
  const json& layout = report.value("layout", json::object());
  double perimeter = 0, seen = 0;
  for (const json& w : layout.value("walls", json::array())) {
    const double len = w.value("length_m", 0.0);
    perimeter += len;
    seen += len * w.value("seen_share", 0.0);
  }
  for (const json& r : layout.value("rooms", json::array())) {
    StoreyRoom room;
    room.scan = s.path;
    room.name = s.path + " " + r.value("id", std::string("room"));
    for (const json& c : r.value("outline", json::array()))
      room.outline.push_back(placed(s.placement, c));
    if (room.outline.size() < 3) continue;
    if (signed_area(room.outline) < 0) std::reverse(room.outline.begin(), room.outline.end());
    room.area = signed_area(room.outline);
    room.seen = perimeter > 0 ? seen / perimeter : 0;
    out.push_back(std::move(room));
  }
  return out;
}

// Text as SVG holds it (a scan's path may hold & or <).
std::string xml_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

}  // namespace

// Written by hand: a raster of the smaller room's box, robust to outlines
// that touch themselves (an edit can make one), where CGAL's Boolean
// operations ask for simple polygons.
double overlap_share(const Ring& a, const Ring& b) {
  constexpr double kCell = 0.05;  // m
  V2 lo = a[0], hi = a[0];
  for (const V2& q : a) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  size_t in_a = 0, in_both = 0;
  for (double y = lo.y() + kCell / 2; y < hi.y(); y += kCell)
    for (double x = lo.x() + kCell / 2; x < hi.x(); x += kCell)
      if (point_in_ring(a, V2(x, y))) ++in_a, in_both += point_in_ring(b, V2(x, y));
  return in_a ? double(in_both) / double(in_a) : 0;
}

// Each scan's group: linked through placed_on, numbered by the first scan in it.
std::vector<size_t> placement_groups(const Project& p) {
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < p.scans.size(); ++i) index[p.scans[i].path] = i;
  UnionFind uf(p.scans.size());
  for (size_t i = 0; i < p.scans.size(); ++i)
    if (const auto it = index.find(p.scans[i].placed_on); it != index.end())
      uf.unite_low(uint32_t(i), uint32_t(it->second));
  std::vector<size_t> group(p.scans.size());
  for (size_t i = 0; i < p.scans.size(); ++i) group[i] = uf.find(uint32_t(i));
  return group;
}

Storey build_storey(const Project& p, const std::string& runs_dir, const StoreyOptions& o) {
  Storey st;
  st.name = p.storey;
  st.elevation = p.storey_elevation;
  std::vector<StoreyRoom> all;
  const std::vector<BatchTask> tasks = project_tasks(p);
  const std::vector<size_t> group = placement_groups(p);
  for (size_t i = 0; i < p.scans.size(); ++i) {
    const fs::path report = fs::path(runs_dir) / tasks[i].name / "report.json";
    std::vector<StoreyRoom> rooms;
    try {
      rooms = rooms_of(p.scans[i], json::parse(read_file_bytes(report.string())));
    } catch (const std::exception&) {
    }
    if (rooms.empty()) st.missing.push_back(p.scans[i].path);
    for (StoreyRoom& r : rooms) {
      r.group = group[i];
      all.push_back(std::move(r));
    }
  }
  // The better-seen first: each later room of the same space joins it.
  std::stable_sort(all.begin(), all.end(),
                   [](const StoreyRoom& a, const StoreyRoom& b) { return a.seen > b.seen; });
  auto same_space = [&](const StoreyRoom& a, const StoreyRoom& b) {
    const bool a_smaller = a.area < b.area;
    return overlap_share(a_smaller ? a.outline : b.outline, a_smaller ? b.outline : a.outline) >=
           o.same_space;
  };
  for (StoreyRoom& r : all) {
    auto same = std::find_if(st.rooms.begin(), st.rooms.end(), [&](const StoreyRoom& k) {
      return k.group == r.group && same_space(r, k);
    });
    if (same != st.rooms.end()) {
      same->also.push_back(r.name);
      continue;
    }
    for (const StoreyRoom& k : st.rooms)
      if (same_space(r, k))
        st.warnings.push_back(r.name + " lies over " + k.name +
                              ", but no fit placed their scans against each other: place one by "
                              "hand");
    st.rooms.push_back(std::move(r));
  }
  return st;
}

json storey_json(const Storey& s) {
  json rooms = json::array();
  for (const StoreyRoom& r : s.rooms) {
    json outline = json::array();
    for (const V2& q : r.outline) outline.push_back({q.x(), q.y()});
    rooms.push_back({{"name", r.name},
                     {"scan", r.scan},
                     {"area_m2", r.area},
                     {"seen_share", r.seen},
                     {"outline_xz", outline},
                     {"also_scanned_by", r.also}});
  }
  return {{"storey", s.name},     {"elevation_m", s.elevation},
          {"rooms", rooms},       {"frame", "the project's (x, z), metres"},
          {"not_run", s.missing}, {"warnings", s.warnings}};
}

std::string storey_svg(const Storey& s) {
  V2 lo(1e30, 1e30), hi(-1e30, -1e30);
  for (const StoreyRoom& r : s.rooms)
    for (const V2& q : r.outline) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  if (s.rooms.empty()) lo = V2(0, 0), hi = V2(1, 1);
  constexpr double kScale = 50, kMargin = 40;  // px a metre; px round the plan
  const double w = (hi.x() - lo.x()) * kScale + 2 * kMargin,
               h = (hi.y() - lo.y()) * kScale + 2 * kMargin;
  // z down the page, as the plan view draws it.
  auto px = [&](const V2& q) {
    return V2((q.x() - lo.x()) * kScale + kMargin, (q.y() - lo.y()) * kScale + kMargin);
  };
  std::string out;
  char b[512];
  std::snprintf(b, sizeof b,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\">\n"
                "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                w, h, w, h);
  out += b;
  // Outlines first, half see-through (rooms a person has still to place may
  // lie over each other), then every label over them.
  for (const StoreyRoom& r : s.rooms) {
    out +=
        "<polygon fill=\"#c9d7ec\" fill-opacity=\"0.5\" stroke=\"#1f3b63\" "
        "stroke-width=\"2\" points=\"";
    for (const V2& q : r.outline) {
      const V2 p = px(q);
      out += num(p.x()) + "," + num(p.y()) + " ";
    }
    out += "\"/>\n";
  }
  for (const StoreyRoom& r : s.rooms) {
    V2 c = V2::Zero();
    for (const V2& q : r.outline) c += q;
    const V2 at = px(c / double(r.outline.size()));
    const std::string scans =
        r.also.empty() ? "" : " (" + std::to_string(r.also.size() + 1) + " scans)";
    out += "<text x=\"" + num(at.x()) + "\" y=\"" + num(at.y() - 4) +
           "\" font-size=\"13\" text-anchor=\"middle\">" + xml_text(r.name) + "</text>\n";
    out += "<text x=\"" + num(at.x()) + "\" y=\"" + num(at.y() + 12) +
           "\" font-size=\"12\" text-anchor=\"middle\">" + num(r.area) + " m&#178;" + scans +
           "</text>\n";
  }
  out += "<text x=\"" + num(kMargin) + "\" y=\"" + num(kMargin / 2 + 5) + "\" font-size=\"14\">" +
         xml_text(s.name) + ": " + std::to_string(s.rooms.size()) +
         (s.rooms.size() == 1 ? " room" : " rooms") + "</text>\n</svg>\n";
  return out;
}

}  // namespace holo
