// The stages say what they show (StageDef::display) in clouds, meshes and
// lines; this turns those layers into draw items in the scan's frame, split
// per segment and object so each can be hidden and picked, and adds the floor
// grid and the axes.
#include "scene_builder.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "colours.h"
#include "display.h"
#include "error.h"
#include "mesh/mesh_ops.h"
#include "segment.h"
#include "stages/align_stage.h"
#include "stages/floor_stage.h"
#include "stages/stage.h"

namespace holo::view {
namespace {

Rgba grey(uint8_t v, uint8_t a = 255) {
  return {v, v, v, a};
}

Rgba rgba(const Rgb& c, uint8_t a = 255) {
  return {c[0], c[1], c[2], a};
}

class Builder : public Display {
 public:
  Builder(const Pipeline& p, const SceneOptions& o) : p_(p), o_(o) {
    if (const AlignOut* a = p.find<AlignOut>()) {
      back_ = a->to_aligned.transpose().cast<float>();
      anchor_ = a->anchor.cast<float>();
    }
  }

  Scene build() {
    const int s = o_.stage.empty() ? p_.valid_count() - 1 : Pipeline::stage_index(o_.stage);
    if (s < 0 || !p_.done(s))
      throw Error("stage '" + (o_.stage.empty() ? std::string("import") : o_.stage) +
                  "' has not run, nothing to show");
    if (const FloorOut* f = p_.find<FloorOut>(); f && f->floor) {
      scene_.floor = p_.get<AlignOut>().to_scan(f->floor->plane);
      scene_.has_floor = true;
      floor_y_ = float(f->floor->level());
    }
    Pipeline::stages()[size_t(s)].display(p_, *this);
    if (o_.grid && scene_.has_floor) grid();
    if (o_.axes) axes();
    return std::move(scene_);
  }

  void cloud(const CloudLayer& l) override {
    const PointCloud& pc = *l.cloud;
    const Box3 b = bounds(pc.positions);  // of the whole cloud: the height colours' range
    std::map<std::string, DrawItem> items;
    auto add_point = [&](size_t i) {
      const std::string& seg = l.labels ? l.labels->id_of(i) : l.segment;
      DrawItem& it = items[seg];
      if (it.key.empty()) {
        it.kind = DrawItem::Kind::kPoints;
        it.key = l.key + "/" + (seg.empty() ? "unlabelled" : seg);
        it.segment = seg;
        it.point_size = o_.point_size;
      }
      const Vec3 nrm = pc.has_normals() ? turn_to_scan(pc.normals[i], l.frame) : Vec3::UnitY();
      it.positions.push_back(to_scan(pc.positions[i], l.frame));
      it.colors.push_back(point_colour(pc.positions[i], nrm, seg, l, b.min.y(), b.max.y()));
    };
    if (l.subset)
      for (uint32_t i : *l.subset) add_point(i);
    else
      for (size_t i = 0; i < pc.size(); ++i) add_point(i);
    for (auto& [s, it] : items) add(std::move(it));
  }

  void mesh(const MeshLayer& l) override {
    if (l.scan_surface) return scan_mesh(*l.mesh, l.key);
    const Mesh& m = *l.mesh;
    const std::vector<Vec3> vn = vertex_normals(m);
    std::map<uint32_t, DrawItem> items;
    std::map<uint32_t, std::vector<int64_t>> remap;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      const uint32_t g = m.triangle_group.size() == m.triangles.size() ? m.triangle_group[t] : 0;
      DrawItem& it = items[g];
      auto& rm = remap[g];
      if (rm.empty()) {
        rm.assign(m.vertices.size(), -1);
        start_mesh_item(it, l, g < m.group_names.size() ? m.group_names[g] : "");
      }
      for (uint32_t v : m.triangles[t]) {
        if (rm[v] < 0) {
          rm[v] = int64_t(it.positions.size());
          it.positions.push_back(to_scan(m.vertices[v], l.frame));
          it.normals.push_back(turn_to_scan(vn[v], l.frame));
          it.colors.push_back(
              rgba(l.colour ? *l.colour : id_colour(it.segment), l.ghost ? 70 : 255));
        }
        it.indices.push_back(uint32_t(rm[v]));
      }
    }
    for (auto& [g, it] : items) {
      if (l.edges) it.edges = outline_edges(it.indices);
      add(std::move(it));
    }
  }

  void lines(const LineLayer& l) override {
    DrawItem it;
    it.kind = DrawItem::Kind::kLines;
    it.key = l.key;
    for (size_t i = 0; i < l.loop.size(); ++i) {
      it.positions.push_back(to_scan(l.loop[i], l.frame));
      it.colors.push_back(rgba(l.colour));
      it.indices.push_back(uint32_t(i));
      it.indices.push_back(uint32_t((i + 1) % l.loop.size()));
    }
    add(std::move(it));
  }

 private:
  // Positions of the aligned frame turn back and move by the anchor; normals only turn.
  Vec3 to_scan(const Vec3& v, Frame f) const {
    return f == Frame::kAligned ? Vec3(back_ * v + anchor_) : v;
  }
  Vec3 turn_to_scan(const Vec3& v, Frame f) const {
    return f == Frame::kAligned ? Vec3(back_ * v) : v;
  }
  bool hidden(const std::string& id) const { return !id.empty() && o_.hidden.count(id); }

  void add(DrawItem it) {
    if (hidden(it.segment) || it.positions.empty()) return;
    if (!it.segment.empty() && scene_.pick_index(it.segment) < 0) scene_.ids.push_back(it.segment);
    for (const Vec3& v : it.positions) scene_.bounds.extend(v);
    stamp(it);
    scene_.items.push_back(std::move(it));
  }

  // An overlay that does not change the framing.
  void add_overlay(DrawItem it) {
    const Box3 keep = scene_.bounds;
    add(std::move(it));
    scene_.bounds = keep;
  }

  // The edges of one face (a group: one wall, the floor) used by one of its
  // triangles only: its outline, without the triangulation inside it.
  static std::vector<uint32_t> outline_edges(const std::vector<uint32_t>& tri) {
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t t = 0; t + 2 < tri.size(); t += 3)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = tri[t + size_t(k)], b = tri[t + size_t((k + 1) % 3)];
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    std::vector<uint32_t> out;
    for (const auto& [e, n] : uses)
      if (n == 1) out.insert(out.end(), {e.first, e.second});
    return out;
  }

  void start_mesh_item(DrawItem& it, const MeshLayer& l, const std::string& group) {
    it.kind = DrawItem::Kind::kTriangles;
    it.segment = l.segment.empty() ? group : l.segment;
    it.key = l.key + "/" + it.segment;
    it.ghost = l.ghost;
    it.wireframe = l.edges;
    it.flat = o_.flat;
  }

  // The scan mesh, one item (chunks are not segments).
  void scan_mesh(const Mesh& m, const std::string& key) {
    DrawItem it;
    it.kind = DrawItem::Kind::kTriangles;
    it.key = key;
    it.positions = m.vertices;
    it.normals = vertex_normals(m);
    it.colors.assign(m.vertices.size(), grey(190));
    for (const Tri& t : m.triangles) it.indices.insert(it.indices.end(), t.begin(), t.end());
    it.flat = o_.flat;
    it.wireframe = o_.wireframe;
    add(std::move(it));
  }

  Rgba point_colour(const Vec3& pos, const Vec3& nrm, const std::string& seg, const CloudLayer& l,
                    float lo, float hi) {
    ColourMode mode = o_.colour;
    if (mode == ColourMode::kSegment && seg.empty())
      mode = l.unlabelled == PointColour::kNormal   ? ColourMode::kNormal
             : l.unlabelled == PointColour::kHeight ? ColourMode::kHeight
                                                    : mode;
    switch (mode) {
      case ColourMode::kNormal:
        return {uint8_t(127.5f * (nrm.x() + 1)), uint8_t(127.5f * (nrm.y() + 1)),
                uint8_t(127.5f * (nrm.z() + 1)), 255};
      case ColourMode::kHeight: {
        scene_.height_lo = std::min(scene_.height_lo, lo - floor_y_);
        scene_.height_hi = std::max(scene_.height_hi, hi - floor_y_);
        return rgba(height_colour((pos.y() - lo) / std::max(hi - lo, 1e-3f)));
      }
      default: {
        if (seg.empty()) return grey(160);
        const Rgb c = id_colour(seg);
        if (!l.dimmed) return rgba(c);
        return {uint8_t(c[0] / 2 + 90), uint8_t(c[1] / 2 + 90), uint8_t(c[2] / 2 + 90), 255};
      }
    }
  }

  // A 1 m grid on the floor, aligned frame, around what is drawn.
  void grid() {
    if (!scene_.bounds.valid()) return;
    DrawItem it;
    it.kind = DrawItem::Kind::kLines;
    it.key = "grid";
    const Box3 b = scene_.bounds;
    Box3 ab;
    const Eigen::Matrix3f to_aligned = back_.transpose();
    for (const Vec3& c : {b.min, b.max, Vec3(b.min.x(), b.min.y(), b.max.z()),
                          Vec3(b.max.x(), b.min.y(), b.min.z())})
      ab.extend(to_aligned * (c - anchor_));
    const float y = floor_y_ - 0.03f;
    const int x0 = int(std::floor(ab.min.x())) - 1, x1 = int(std::ceil(ab.max.x())) + 1;
    const int z0 = int(std::floor(ab.min.z())) - 1, z1 = int(std::ceil(ab.max.z())) + 1;
    auto line = [&](Vec3 a, Vec3 c) {
      it.indices.push_back(uint32_t(it.positions.size()));
      it.positions.push_back(to_scan(a, Frame::kAligned));
      it.indices.push_back(uint32_t(it.positions.size()));
      it.positions.push_back(to_scan(c, Frame::kAligned));
      it.colors.insert(it.colors.end(), 2, grey(200));
    };
    for (int x = x0; x <= x1; ++x) line(Vec3(float(x), y, float(z0)), Vec3(float(x), y, float(z1)));
    for (int z = z0; z <= z1; ++z) line(Vec3(float(x0), y, float(z)), Vec3(float(x1), y, float(z)));
    add_overlay(std::move(it));
  }

  void axes() {
    if (!scene_.bounds.valid()) return;
    DrawItem it;
    it.kind = DrawItem::Kind::kLines;
    it.key = "axes";
    const Rgba cs[3] = {{220, 40, 40, 255}, {40, 180, 40, 255}, {40, 80, 220, 255}};
    for (int k = 0; k < 3; ++k) {
      it.indices.push_back(uint32_t(it.positions.size()));
      it.positions.push_back(Vec3::Zero());
      it.indices.push_back(uint32_t(it.positions.size()));
      it.positions.push_back(0.5f * Vec3::Unit(k));
      it.colors.insert(it.colors.end(), 2, cs[k]);
    }
    add_overlay(std::move(it));
  }

  const Pipeline& p_;
  SceneOptions o_;
  Eigen::Matrix3f back_ = Eigen::Matrix3f::Identity();
  Vec3 anchor_ = Vec3::Zero();
  float floor_y_ = 0;
  Scene scene_;
};

}  // namespace

Scene build_scene(const Pipeline& p, const SceneOptions& o) {
  return Builder(p, o).build();
}

}  // namespace holo::view
