#include "report.h"

#include <nlohmann/json.hpp>

#include <filesystem>

#include "decisions.h"
#include "error.h"
#include "export/export.h"
#include "import/import.h"
#include "io/atomic_file.h"
#include "io/json_file.h"
#include "io/ply_writer.h"
#include "pipeline.h"
#include "stages/stage.h"

namespace holo {
namespace {

using nlohmann::json;

json vec(const Vec3d& v) {
  return {v.x(), v.y(), v.z()};
}
json plane(const Plane& p) {
  return {p.normal.x(), p.normal.y(), p.normal.z(), p.d};
}

json segment(const PipelineData& d, const Segment& s, bool excluded) {
  json j = {{"id", s.id},
            {"plane", plane(d.to_scan(s.plane))},
            {"inliers", s.inliers.size()},
            {"area_seen_m2", s.area}};
  if (s.kind == "wall" || s.kind == "rejected") {
    j["length_m"] = s.length;
    j["height_m"] = s.height;
    // Seen extent along the floor, as scan-frame points at floor level.
    const double fy = d.floor ? -d.floor->plane.d / d.floor->plane.normal.y() : 0.0;
    j["start"] = vec(d.to_scan(Vec3d(s.start.x(), fy, s.start.y())));
    j["end"] = vec(d.to_scan(Vec3d(s.end.x(), fy, s.end.y())));
  }
  if (excluded) j["excluded"] = true;
  return j;
}

// Downsampled cloud back in the scan frame, coloured by segment label.
PointCloud down_in_scan_frame(const PipelineData& d) {
  PointCloud pc;
  const Eigen::Matrix3f back = d.to_aligned.transpose().cast<float>();
  pc.positions.reserve(d.down.size());
  pc.normals.reserve(d.down.size());
  for (size_t i = 0; i < d.down.size(); ++i)
    pc.push_back(back * d.down.positions[i], back * d.down.normals[i]);
  return pc;
}

}  // namespace

std::string report_json(const Pipeline& p) {
  const PipelineData& d = p.data();
  const auto& stages = Pipeline::stages();
  json j;
  j["input"] = {{"path", d.scan_path}, {"format", d.scan.format}};
  if (p.done(0)) {
    j["input"]["vertices"] =
        d.scan.is_point_cloud() ? d.scan.points.size() : d.scan.mesh.vertex_count();
    j["input"]["triangles"] = d.scan.mesh.triangle_count();
    j["input"]["groups"] = d.scan.mesh.group_names.size();
  }
  if (p.done(1)) {
    const CleanStats& c = d.clean;
    j["clean"] = {{"triangles_in", c.triangles_in},
                  {"triangles_out", c.triangles_out},
                  {"vertices_in", c.vertices_in},
                  {"vertices_welded", c.vertices_out},
                  {"degenerate_triangles", c.degenerate_triangles},
                  {"small_pieces", c.small_pieces},
                  {"isolated_pieces", c.isolated_pieces},
                  {"isolated_piece_triangles", c.isolated_piece_triangles},
                  {"outlier_triangles", c.outlier_triangles}};
  }
  if (p.done(2)) j["samples"] = d.samples.size();
  if (p.done(3)) {
    j["up"] = vec(d.up);
    j["tilt_deg"] = d.tilt_deg;
  }
  if (p.done(4)) j["downsampled_points"] = d.down.size();
  if (p.done(5)) {
    j["outline"] = {
        {"footprint_area_m2", d.outline.footprint_area},
        {"footprint_vertices", d.outline.footprint.empty() ? 0 : d.outline.footprint[0].size()},
        {"hull_triangles", d.outline.hull.triangle_count()}};
  }
  const auto& ex = p.excluded();
  if (p.done(6)) {
    j["floor"] = d.floor ? segment(d, *d.floor, ex.count("floor") > 0) : json(nullptr);
    j["ceiling"] = d.ceiling ? segment(d, *d.ceiling, ex.count("ceiling") > 0) : json(nullptr);
    j["horizontal_planes"] = json::array();
    for (const auto& h : d.horizontal)
      j["horizontal_planes"].push_back(
          {{"height_m", -h.plane.d / h.plane.normal.y()}, {"area_seen_m2", h.area}});
    if (d.floor && d.ceiling)
      j["ceiling_height_m"] = -d.ceiling->plane.d / d.ceiling->plane.normal.y() +
                              d.floor->plane.d / d.floor->plane.normal.y();
  }
  if (p.done(7)) {
    j["walls"] = json::array();
    for (const auto& w : d.walls) j["walls"].push_back(segment(d, w, ex.count(w.id) > 0));
    j["wall_candidates"] = d.wall_candidates;
    j["wall_rejected"] = d.wall_rejected;
    j["rejected_walls"] = json::array();
    for (const auto& r : d.rejected_walls) {
      json w = segment(d, r.piece, false);
      w.erase("id");
      w["reason"] = r.reason;
      j["rejected_walls"].push_back(w);
    }
  }
  auto done = [&](const char* id) { return p.done(Pipeline::stage_index(id)); };
  if (done("patches")) {
    j["patches"] = json::array();
    for (const auto& pa : d.patches) {
      json e = {{"id", pa.id}, {"area_m2", pa.area}, {"triangles", pa.mesh.triangle_count()}};
      if (pa.coverage >= 0) {
        e["coverage"] = pa.coverage;
        e["shell_area_m2"] = pa.shell_area;
      }
      j["patches"].push_back(e);
    }
  }
  if (done("shell")) {
    const Shell& s = d.shell;
    j["shell"] = {{"watertight", s.watertight},
                  {"check", s.check},
                  {"floor_area_m2", s.floor_area},
                  {"ceiling_height_m", s.height},
                  {"volume_m3", s.volume},
                  {"wall_area_m2", s.wall_area},
                  {"triangles", s.mesh.triangle_count()},
                  {"corners", s.polygon.size()},
                  {"cells", s.cells},
                  {"cells_kept", s.cells_kept},
                  {"ceiling_from", s.ceiling_from_scan_top ? "scan top" : "ceiling plane"}};
    json edges = json::array();
    for (size_t i = 0; i < s.polygon.size(); ++i) {
      const auto& a = s.polygon[i];
      const auto& b = s.polygon[(i + 1) % s.polygon.size()];
      edges.push_back({{"label", s.edge_labels[i]},
                       {"length_m", (b - a).norm()},
                       {"start", vec(d.to_scan(Vec3d(a.x(), s.floor_y, a.y())))},
                       {"end", vec(d.to_scan(Vec3d(b.x(), s.floor_y, b.y())))}});
    }
    j["shell"]["outline"] = edges;
  }
  if (done("interior")) j["interior_points"] = d.interior.size();
  if (done("objects")) {
    j["objects"] = json::array();
    for (const RoomObject& o : d.objects) {
      const ObjectHint h = object_in_scan_frame(d, o);
      const std::string decision = decision_of(p, o);
      json e = {{"id", o.id},
                {"kind", o.kind},
                {"decision", decision},
                {"suggested", o.suggestion},
                {"centroid", vec(h.centroid)},
                {"bbox_min", vec(h.bbox_min)},
                {"bbox_max", vec(h.bbox_max)},
                {"points", o.points.size()},
                {"height_m", o.height},
                {"width_m", o.width},
                {"touches_floor", o.touches_floor},
                {"touches_ceiling", o.touches_ceiling}};
      if (done("meshes")) e["mesh_triangles"] = o.mesh.triangle_count();
      j["objects"].push_back(e);
    }
  }
  if (done("final"))
    j["final"] = {{"triangles", d.final_model.triangle_count()},
                  {"object_method", d.object_method}};
  j["excluded"] = json(std::vector<std::string>(ex.begin(), ex.end()));
  j["stages_done"] = json::array();
  j["timings_ms"] = json::object();
  for (size_t i = 0; i < stages.size(); ++i)
    if (p.done(int(i))) {
      j["stages_done"].push_back(stages[i].id);
      j["timings_ms"][stages[i].id] = p.time_ms(int(i));
    }
  j["warnings"] = json::array();
  for (const auto& [stage, list] : d.warnings)
    for (const auto& w : list) j["warnings"].push_back(stage + ": " + w);
  json params = json::object();
  for (const auto& decl : p.params().decls())
    params[decl.id] =
        decl.is_choice() ? json(p.params().get_choice(decl.id)) : json(p.params().get(decl.id));
  j["params"] = params;
  return j.dump(2) + "\n";
}

void load_params_file(const std::string& path, Pipeline& p) {
  json j = read_json_object(path);
  auto apply = [&](const std::string& id, const json& v) {
    try {
      if (v.is_string())
        p.set_param(id, v.get<std::string>());
      else if (v.is_number())
        p.set_param(id, v.get<double>());
      else
        throw Error("parameter '" + id + "': expected a number or a name");
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(path, "", e.what());
    }
  };
  for (const auto& [key, v] : j.items()) {
    if (key == "params") {
      if (!v.is_object()) throw InputError(path, "", "\"params\" must be an object");
      for (const auto& [id, val] : v.items()) apply(id, val);
    } else if (key == "exclude") {
      if (!v.is_array()) throw InputError(path, "", "\"exclude\" must be a list of segment ids");
      std::set<std::string> ids;
      for (const auto& e : v) {
        if (!e.is_string()) throw InputError(path, "", "\"exclude\" must hold strings");
        ids.insert(e.get<std::string>());
      }
      p.set_excluded(ids);
    } else if (key.find('.') != std::string::npos) {
      apply(key, v);
    }
    // Other keys (camera, decisions, scan...) belong to sessions and later stages.
  }
}

std::string params_json(const Pipeline& p) {
  json params = json::object();
  for (const auto& [id, v] : p.params().changed()) {
    const ParamDecl& d = p.params().decl(id);
    params[id] = d.is_choice() ? json(d.choices[size_t(v)]) : json(v);
  }
  json j = {{"params", params},
            {"exclude", std::vector<std::string>(p.excluded().begin(), p.excluded().end())}};
  return j.dump(2) + "\n";
}

std::vector<std::string> write_stage_outputs(const Pipeline& p, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const PipelineData& d = p.data();
  std::vector<std::string> files;
  auto emit = [&](const std::string& name, const std::string& bytes) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    write_file_atomic(path, bytes);
    files.push_back(path);
  };
  if (p.done(1) && !d.mesh.empty()) emit("clean.ply", ply_mesh(d.mesh));
  if (p.done(2)) emit("sample.ply", ply_points(d.samples, {}));
  if (p.done(4)) {
    const PointCloud pc = down_in_scan_frame(d);
    emit("downsample.ply", ply_points(pc, {}));
    if (p.done(5) && !d.outline.hull.empty()) {
      Mesh hull = d.outline.hull;
      for (Vec3& v : hull.vertices) v = d.to_aligned.transpose().cast<float>() * v;
      emit("outline_hull.ply", ply_mesh(hull));
    }
    if (p.done(5) && !d.outline.footprint.empty()) {
      PointCloud ring;
      const float fy = d.floor ? float(-d.floor->plane.d) : 0.0f;
      for (const auto& q : d.outline.footprint[0])
        ring.positions.push_back(d.to_aligned.transpose().cast<float>() * Vec3(q.x(), fy, q.y()));
      emit("outline_footprint.ply", ply_points(ring, {}));
    }
    if (p.done(6)) {
      std::vector<Rgb> colours;
      for (int32_t l : d.down.labels)
        colours.push_back(segment_colour(l >= 2 && !p.done(7) ? -1 : l));
      emit(p.done(7) ? "segments.ply" : "floor.ply", ply_points(pc, colours));
    }
  }
  auto done = [&](const char* id) { return p.done(Pipeline::stage_index(id)); };
  if (done("patches")) {
    Mesh all;
    for (const Patch& pa : d.patches) {
      const uint32_t base = uint32_t(all.vertices.size()), g = uint32_t(all.group_names.size());
      all.group_names.push_back(pa.id);
      all.vertices.insert(all.vertices.end(), pa.mesh.vertices.begin(), pa.mesh.vertices.end());
      for (const Tri& t : pa.mesh.triangles) {
        all.triangles.push_back({base + t[0], base + t[1], base + t[2]});
        all.triangle_group.push_back(g);
      }
    }
    if (!all.empty()) emit("patches.ply", ply_mesh(d.mesh_to_scan(all)));
  }
  if (done("shell") && !d.shell.mesh.empty()) {
    const Mesh shell = d.mesh_to_scan(d.shell.mesh);
    for (const auto& f : export_mesh(shell, (std::filesystem::path(dir) / "shell.obj").string()))
      files.push_back(f);
  }
  if (done("objects") && !d.objects.empty()) {
    std::vector<Rgb> colours;
    PointCloud pc;
    const Eigen::Matrix3f back = d.to_aligned.transpose().cast<float>();
    for (size_t k = 0; k < d.objects.size(); ++k)
      for (uint32_t i : d.objects[k].points) {
        pc.push_back(back * d.down.positions[i], back * d.down.normals[i]);
        colours.push_back(segment_colour(int32_t(100 + k)));
      }
    emit("objects.ply", ply_points(pc, colours));
  }
  if (done("final")) {
    const Mesh fin = d.mesh_to_scan(d.final_model);
    for (const auto& f : export_mesh(fin, (std::filesystem::path(dir) / "final.obj").string()))
      files.push_back(f);
    emit("decisions.json", decisions_json(p));
  }
  return files;
}

}  // namespace holo
