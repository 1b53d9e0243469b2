// What each stage shows: the scan mesh (import, clean), point clouds coloured
// by normal, height or segment, the outline, plane patches, the shell, the
// interior objects (kept solid, discarded ghosted) and the final model. Items
// are split per segment and object so each can be hidden and picked.
#include "scene_builder.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "decisions.h"
#include "error.h"
#include "stages/stage.h"

namespace holo::view {
namespace {

Rgba grey(uint8_t v, uint8_t a = 255) {
  return {v, v, v, a};
}

std::vector<Vec3> vertex_normals(const Mesh& m) {
  std::vector<Vec3> n(m.vertices.size(), Vec3::Zero());
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 c = m.face_cross(t);
    for (uint32_t v : m.triangles[t]) n[v] += c;
  }
  for (Vec3& v : n) v = v.norm() > 0 ? Vec3(v.normalized()) : Vec3::UnitY();
  return n;
}

class Builder {
 public:
  Builder(const Pipeline& p, const SceneOptions& o) : p_(p), d_(p.data()), o_(o) {
    back_ = d_.to_aligned.transpose().cast<float>();
  }

  bool hidden(const std::string& id) const { return !id.empty() && o_.hidden.count(id); }

  void add(DrawItem it) {
    if (hidden(it.segment) || it.positions.empty()) return;
    if (!it.segment.empty() && scene_.pick_index(it.segment) < 0) scene_.ids.push_back(it.segment);
    for (const Vec3& v : it.positions) scene_.bounds.extend(v);
    stamp(it);
    scene_.items.push_back(std::move(it));
  }

  // A mesh split by group: one item per group (segment), `aligned` meshes are moved to the scan
  // frame.
  void mesh_by_group(const Mesh& m, const std::string& prefix, bool aligned, bool ghost, bool wire,
                     const Rgba* fixed = nullptr) {
    std::map<uint32_t, DrawItem> items;
    std::vector<Vec3> vn = vertex_normals(m);
    std::map<uint32_t, std::vector<int64_t>> remap;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      const uint32_t g = m.triangle_group.size() == m.triangles.size() ? m.triangle_group[t] : 0;
      DrawItem& it = items[g];
      auto& rm = remap[g];
      if (rm.empty()) {
        rm.assign(m.vertices.size(), -1);
        it.kind = DrawItem::Kind::kTriangles;
        it.segment = g < m.group_names.size() ? m.group_names[g] : "";
        it.key = prefix + "/" + it.segment;
        it.ghost = ghost;
        it.wireframe = wire;
        it.flat = o_.flat;
      }
      for (uint32_t v : m.triangles[t]) {
        if (rm[v] < 0) {
          rm[v] = int64_t(it.positions.size());
          it.positions.push_back(aligned ? Vec3(back_ * m.vertices[v]) : m.vertices[v]);
          it.normals.push_back(aligned ? Vec3(back_ * vn[v]) : vn[v]);
          Rgba c = fixed ? *fixed : colour_for_id(it.segment);
          if (ghost) c[3] = 70;
          it.colors.push_back(c);
        }
        it.indices.push_back(uint32_t(rm[v]));
      }
    }
    for (auto& [g, it] : items) add(std::move(it));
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

  Rgba point_colour(const Vec3& pos, const Vec3& nrm, const std::string& seg, float lo,
                    float hi) const {
    switch (o_.colour) {
      case SceneOptions::Colour::kNormal:
        return {uint8_t(127.5f * (nrm.x() + 1)), uint8_t(127.5f * (nrm.y() + 1)),
                uint8_t(127.5f * (nrm.z() + 1)), 255};
      case SceneOptions::Colour::kHeight: {
        const float t = std::clamp((pos.y() - lo) / std::max(hi - lo, 1e-3f), 0.0f, 1.0f);
        return {uint8_t(40 + 200 * t), uint8_t(90 + 100 * (1 - std::abs(2 * t - 1))),
                uint8_t(230 - 190 * t), 255};
      }
      default:
        return seg.empty() ? grey(160) : colour_for_id(seg);
    }
  }

  // A cloud split by segment label; `aligned` clouds are moved to the scan frame.
  void cloud(const PointCloud& pc, bool aligned, const std::string& prefix,
             const std::vector<std::string>& label_ids, const std::vector<bool>* only = nullptr) {
    const Box3 b = bounds(pc.positions);
    std::map<std::string, DrawItem> items;
    for (size_t i = 0; i < pc.size(); ++i) {
      if (only && !(*only)[i]) continue;
      std::string seg;
      if (!pc.labels.empty() && pc.labels[i] >= 0 && size_t(pc.labels[i]) < label_ids.size())
        seg = label_ids[size_t(pc.labels[i])];
      DrawItem& it = items[seg];
      if (it.key.empty()) {
        it.kind = DrawItem::Kind::kPoints;
        it.key = prefix + "/" + (seg.empty() ? "unlabelled" : seg);
        it.segment = seg;
        it.point_size = o_.point_size;
      }
      const Vec3 pos = aligned ? Vec3(back_ * pc.positions[i]) : pc.positions[i];
      const Vec3 nrm = pc.has_normals() ? (aligned ? Vec3(back_ * pc.normals[i]) : pc.normals[i])
                                        : Vec3::UnitY();
      it.positions.push_back(pos);
      it.colors.push_back(point_colour(pc.positions[i], nrm, seg, b.min.y(), b.max.y()));
    }
    for (auto& [s, it] : items) add(std::move(it));
  }

  std::vector<std::string> label_ids() const {
    std::vector<std::string> ids = {"floor", "ceiling"};
    if (p_.done(Pipeline::stage_index("walls")))
      for (const auto& w : d_.walls) ids.push_back(w.id);
    return ids;
  }

  void footprint() {
    if (d_.outline.footprint.empty()) return;
    DrawItem it;
    it.kind = DrawItem::Kind::kLines;
    it.key = "outline/footprint";
    const float y = d_.floor ? float(-d_.floor->plane.d) : float(bounds(d_.down.positions).min.y());
    const auto& ring = d_.outline.footprint[0];
    for (size_t i = 0; i < ring.size(); ++i) {
      it.positions.push_back(back_ * Vec3(ring[i].x(), y + 0.01f, ring[i].y()));
      it.colors.push_back({20, 20, 20, 255});
      it.indices.push_back(uint32_t(i));
      it.indices.push_back(uint32_t((i + 1) % ring.size()));
    }
    add(std::move(it));
  }

  void objects(bool points, bool meshes) {
    for (const RoomObject& ob : d_.objects) {
      const bool keep = decision_of(p_, ob) == "keep";
      if (points) {
        DrawItem it;
        it.kind = DrawItem::Kind::kPoints;
        it.key = "objects/" + ob.id;
        it.segment = ob.id;
        it.point_size = o_.point_size;
        for (uint32_t i : ob.points) {
          it.positions.push_back(back_ * d_.down.positions[i]);
          Rgba c = colour_for_id(ob.id);
          if (!keep)
            c = {uint8_t(c[0] / 2 + 90), uint8_t(c[1] / 2 + 90), uint8_t(c[2] / 2 + 90), 255};
          it.colors.push_back(c);
        }
        add(std::move(it));
      }
      if (meshes && !ob.mesh.empty()) {
        Mesh m = ob.mesh;
        m.group_names = {ob.id};
        m.triangle_group.assign(m.triangles.size(), 0);
        mesh_by_group(m, "object-mesh", true, !keep, false);
      }
    }
  }

  void grid_and_axes() {
    if (!scene_.bounds.valid()) return;
    if (o_.grid && scene_.has_floor) {
      // A 1 m grid on the floor, aligned frame, around what is drawn.
      DrawItem it;
      it.kind = DrawItem::Kind::kLines;
      it.key = "grid";
      const Box3 b = scene_.bounds;
      Box3 ab;
      for (const Vec3& c : {b.min, b.max, Vec3(b.min.x(), b.min.y(), b.max.z()),
                            Vec3(b.max.x(), b.min.y(), b.min.z())})
        ab.extend(d_.to_aligned.cast<float>() * c);
      const float y = float(-d_.floor->plane.d) - 0.03f;
      const int x0 = int(std::floor(ab.min.x())) - 1, x1 = int(std::ceil(ab.max.x())) + 1;
      const int z0 = int(std::floor(ab.min.z())) - 1, z1 = int(std::ceil(ab.max.z())) + 1;
      auto line = [&](Vec3 a, Vec3 c) {
        it.indices.push_back(uint32_t(it.positions.size()));
        it.positions.push_back(back_ * a);
        it.indices.push_back(uint32_t(it.positions.size()));
        it.positions.push_back(back_ * c);
        it.colors.insert(it.colors.end(), 2, grey(200));
      };
      for (int x = x0; x <= x1; ++x)
        line(Vec3(float(x), y, float(z0)), Vec3(float(x), y, float(z1)));
      for (int z = z0; z <= z1; ++z)
        line(Vec3(float(x0), y, float(z)), Vec3(float(x1), y, float(z)));
      const Box3 keep = scene_.bounds;  // the grid does not change the framing
      add(std::move(it));
      scene_.bounds = keep;
    }
    if (o_.axes) {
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
      const Box3 keep = scene_.bounds;
      add(std::move(it));
      scene_.bounds = keep;
    }
  }

  Scene build() {
    const auto& stages = Pipeline::stages();
    int s = o_.stage.empty() ? p_.valid_count() - 1 : Pipeline::stage_index(o_.stage);
    if (s < 0 || !p_.done(s))
      throw Error("stage '" + (o_.stage.empty() ? std::string("import") : o_.stage) +
                  "' has not run, nothing to show");
    const std::string id = stages[size_t(s)].id;
    if (d_.floor) {
      scene_.floor = d_.to_scan(d_.floor->plane);
      scene_.has_floor = true;
    }
    const Rgba wall_grey = grey(205);
    if (id == "import") {
      if (d_.scan.is_point_cloud())
        cloud(d_.scan.points, false, "scan", {});
      else
        scan_mesh(d_.scan.mesh, "scan");
    } else if (id == "clean") {
      scan_mesh(d_.mesh, "clean");
    } else if (id == "sample") {
      SceneOptions::Colour keep = o_.colour;
      if (keep == SceneOptions::Colour::kSegment) o_.colour = SceneOptions::Colour::kNormal;
      cloud(d_.samples, false, "samples", {});
      o_.colour = keep;
    } else if (id == "align" || id == "downsample" || id == "outline") {
      SceneOptions::Colour keep = o_.colour;
      if (keep == SceneOptions::Colour::kSegment) o_.colour = SceneOptions::Colour::kHeight;
      cloud(id == "align" ? d_.aligned : d_.down, true, id, {});
      o_.colour = keep;
      if (id == "outline") {
        footprint();
        if (!d_.outline.hull.empty()) {
          Mesh h = d_.outline.hull;
          h.group_names = {""};
          h.triangle_group.assign(h.triangles.size(), 0);
          const Rgba c = {120, 160, 220, 255};
          mesh_by_group(h, "hull", true, true, false, &c);
        }
      }
    } else if (id == "floor" || id == "walls") {
      std::vector<std::string> ids = label_ids();
      if (id == "floor") ids.resize(2);
      cloud(d_.down, true, "segments", ids);
    } else if (id == "patches") {
      for (const Patch& pa : d_.patches) {
        Mesh m = pa.mesh;
        m.group_names = {pa.id};
        m.triangle_group.assign(m.triangles.size(), 0);
        mesh_by_group(m, "patch", true, false, false);
      }
      footprint();
    } else if (id == "shell") {
      mesh_by_group(d_.shell.mesh, "shell", true, false, true);
    } else if (id == "interior" || id == "objects") {
      mesh_by_group(d_.shell.mesh, "shell", true, true, false, &wall_grey);
      if (id == "interior") {
        std::vector<bool> in(d_.down.size(), false);
        for (uint32_t i : d_.interior) in[i] = true;
        cloud(d_.down, true, "interior", {}, &in);
      } else {
        objects(true, false);
      }
    } else if (id == "meshes") {
      mesh_by_group(d_.shell.mesh, "shell", true, true, false, &wall_grey);
      objects(false, true);
    } else {  // final
      mesh_by_group(d_.shell.mesh, "shell", true, false, true);
      objects(false, true);
    }
    grid_and_axes();
    return std::move(scene_);
  }

 private:
  const Pipeline& p_;
  const PipelineData& d_;
  SceneOptions o_;
  Eigen::Matrix3f back_;
  Scene scene_;
};

}  // namespace

Scene build_scene(const Pipeline& p, const SceneOptions& o) {
  return Builder(p, o).build();
}

}  // namespace holo::view
