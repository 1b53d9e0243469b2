// Clusters by PCL's Euclidean cluster extraction. A new cluster takes the id
// of the earlier object (this pipeline's last run, or a decisions file's
// hints) nearest to it, so a user's decisions survive parameter changes.
#include "objects_stage.h"

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "align_stage.h"
#include "colours.h"
#include "display.h"
#include "downsample_stage.h"
#include "enum_names.h"
#include "final_stage.h"
#include "ids.h"
#include "interior_stage.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "scan_frame_json.h"
#include "shell_stage.h"
#include "stage.h"

namespace holo {
namespace {

// Returns what is known now: every earlier object (those found moved to where
// they are now) and the new ones, so an object that goes and comes back with a
// parameter gets its id back.
std::vector<ObjectHint> assign_ids(std::vector<RoomObject>& objs,
                                   const std::vector<ObjectHint>& before, double match_distance) {
  // Greedy matching, best pairs first: centres within match_distance, ranked
  // by centre distance plus half the difference in box size where the earlier
  // object's box is known (so a small blob beside a cabinet does not take the
  // cabinet's id).
  struct Pair {
    double dist;
    size_t now, then;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < objs.size(); ++i)
    for (size_t j = 0; j < before.size(); ++j) {
      const double dd = (objs[i].centroid - before[j].centroid).norm();
      if (dd >= match_distance) continue;
      const Vec3d then_size = before[j].bbox_max - before[j].bbox_min;
      const bool has_box = (then_size.array() > 0).any();
      const Vec3d now_size = (objs[i].box.max - objs[i].box.min).cast<double>();
      pairs.push_back({dd + (has_box ? 0.5 * (now_size - then_size).norm() : 0.0), i, j});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.dist != b.dist ? a.dist < b.dist : a.now != b.now ? a.now < b.now : a.then < b.then;
  });
  std::vector<bool> taken(before.size(), false);
  size_t next = 1;
  for (const auto& h : before) next = std::max(next, size_t(id_number(h.id)) + 1);
  for (const Pair& p : pairs)
    if (objs[p.now].id.empty() && !taken[p.then]) {
      objs[p.now].id = before[p.then].id;
      taken[p.then] = true;
    }
  std::vector<ObjectHint> known = before;
  for (auto& o : objs) {
    if (o.id.empty()) o.id = make_id(IdKind::kObject, next++);
    keep_hint(known, {o.id, o.centroid, o.box.min.cast<double>(), o.box.max.cast<double>()});
  }
  return known;
}

// A decided object's centre and box (a decisions file, a session: from
// elsewhere) lie near the scan: within max(100 m, 10 times its diagonal) of
// its points, as layout edits must (check_edit_reach). Else a clear error,
// not a match against a planet-sized box.
void check_hint_reach(const std::vector<ObjectHint>& hints, const PointCloud& cloud,
                      const AlignOut& al) {
  if (hints.empty() || cloud.positions.empty()) return;
  Vec3d lo = Vec3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& q : cloud.positions) {
    const Vec3d s = al.to_scan(Vec3d(q.cast<double>()));
    lo = lo.cwiseMin(s), hi = hi.cwiseMax(s);
  }
  const double reach = std::max(100.0, 10 * (hi - lo).norm());
  for (const ObjectHint& h : hints)
    for (const Vec3d& q : {h.centroid, h.bbox_min, h.bbox_max})
      if (!q.allFinite() || (lo - q).cwiseMax(q - hi).cwiseMax(Vec3d::Zero()).norm() > reach)
        throw InputError("object decision '" + h.id + "'", "",
                         "its centre or box lies more than " + std::to_string(int(reach)) +
                             " m outside the scan (the scan frame, metres)");
}

// Where the objects were: this pipeline's last run, else the hints (a
// decisions file or a session). New hints win over the last run: the user
// opened a session whose ids name objects of its own run.
std::vector<ObjectHint> earlier_objects(const PipelineData& in, const StageContext& ctx) {
  std::vector<ObjectHint> before;
  const ObjectsOut* last = in.find<ObjectsOut>();
  if (last && last->hints_used == ctx.inputs.object_hints) before = last->known;
  if (before.empty())
    check_hint_reach(ctx.inputs.object_hints, in.get<DownsampleOut>().cloud, in.get<AlignOut>());
  if (before.empty())
    for (ObjectHint h : ctx.inputs.object_hints) {
      h.centroid = in.get<AlignOut>().to_aligned_frame(h.centroid);
      before.push_back(h);
    }
  return before;
}

std::vector<pcl::PointIndices> clusters(const PointCloud& down, const std::vector<uint32_t>& in,
                                        const ObjectsOptions& o) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(in.size());
  for (uint32_t i : in) {
    const Vec3& p = down.positions[i];
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> out;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(o.tolerance);
  ec.setMinClusterSize(o.min_points);
  ec.setMaxClusterSize(int(cloud->size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.extract(out);
  return out;
}

RoomObject classify(const PointCloud& down, const std::vector<uint32_t>& interior,
                    const pcl::PointIndices& c, const ShellOut& s, const ObjectsOptions& o) {
  RoomObject ob;
  for (int k : c.indices) {
    const uint32_t i = interior[size_t(k)];
    ob.points.push_back(i);
    ob.box.extend(down.positions[i]);
    ob.centroid += down.positions[i].cast<double>();
  }
  std::sort(ob.points.begin(), ob.points.end());
  ob.centroid /= double(ob.points.size());
  const Vec3 size = ob.box.size();
  ob.height = size.y();
  ob.width = std::max(size.x(), size.z());
  ob.touches_floor = ob.box.min.y() - s.floor_y < o.touch;
  ob.touches_ceiling = s.ceiling_y - ob.box.max.y() < o.touch;
  if (ob.touches_floor && ob.touches_ceiling && ob.width < o.pillar_width)
    ob.kind = ObjectKind::kPillar;
  else if (std::max(ob.width, ob.height) < o.clutter_size)
    ob.kind = ObjectKind::kClutter;
  else
    ob.kind = ObjectKind::kFurniture;
  ob.suggestion = ob.kind == ObjectKind::kPillar ? Decision::kKeep : Decision::kDiscard;
  return ob;
}

void run_objects(const PipelineData& in, const ObjectsOptions& o, ObjectsOut& out,
                 const StageContext& ctx) {
  const std::vector<ObjectHint> before = earlier_objects(in, ctx);
  out.hints_used = ctx.inputs.object_hints;
  out.known = before;  // kept when nothing is found this time
  const std::vector<uint32_t>& interior = in.get<InteriorOut>().points;
  if (interior.empty()) return;
  const PointCloud& down = in.get<DownsampleOut>().cloud;
  ctx.step(0.1);
  const auto found = clusters(down, interior, o);
  for (size_t k = 0; k < found.size(); ++k) {
    ctx.step(0.7 + 0.3 * double(k) / double(found.size()));
    out.objects.push_back(classify(down, interior, found[k], in.get<ShellOut>(), o));
  }
  // A fixed order for fresh ids: along x, then z, on a 10 cm grid.
  std::sort(out.objects.begin(), out.objects.end(), [](const RoomObject& a, const RoomObject& b) {
    const auto ka =
        std::make_pair(std::lround(a.centroid.x() * 10), std::lround(a.centroid.z() * 10));
    const auto kb =
        std::make_pair(std::lround(b.centroid.x() * 10), std::lround(b.centroid.z() * 10));
    return ka != kb ? ka < kb : a.points < b.points;
  });
  out.known = assign_ids(out.objects, before, o.match_distance);
}

void report_objects(const Pipeline& p, const ObjectsOut& out, nlohmann::json& j) {
  j["objects"] = nlohmann::json::array();
  for (const RoomObject& o : out.objects) {
    nlohmann::json e = object_json(p, o);
    e["height_m"] = o.height;
    e["width_m"] = o.width;
    e["touches_floor"] = o.touches_floor;
    e["touches_ceiling"] = o.touches_ceiling;
    j["objects"].push_back(e);
  }
}

void summarise_objects(const Pipeline&, const ObjectsOut& out, std::vector<SummaryLine>& lines) {
  size_t kinds[3] = {0, 0, 0};
  for (const auto& ob : out.objects) ++kinds[size_t(ob.kind)];
  lines.push_back({"objects", std::to_string(out.objects.size()) + " (" + std::to_string(kinds[0]) +
                                  " pillars, " + std::to_string(kinds[1]) + " furniture, " +
                                  std::to_string(kinds[2]) + " clutter)"});
}

void write_objects(const Pipeline& p, const ObjectsOut& out, OutputFiles& files) {
  if (out.objects.empty()) return;
  const PointCloud& down = p.get<DownsampleOut>().cloud;
  PointCloud pc;
  std::vector<Rgb> colours;
  for (const RoomObject& o : out.objects)
    for (uint32_t i : o.points) {
      pc.push_back(down.positions[i], down.normals[i]);
      colours.push_back(id_colour(o.id));
    }
  files.write("objects.ply", ply_points(p.get<AlignOut>().cloud_to_scan(pc), colours));
}

void show_objects(const Pipeline& p, const ObjectsOut& out, Display& d) {
  show_shell_ghost(p, d);
  const PointCloud& down = p.get<DownsampleOut>().cloud;
  for (const RoomObject& o : out.objects)
    d.cloud({.key = "objects",
             .cloud = &down,
             .frame = Frame::kAligned,
             .segment = o.id,
             .subset = &o.points,
             .dimmed = decision_of(p, o) == Decision::kDiscard});
}

const OptionTable<ObjectsOptions>& objects_options() {
  using O = ObjectsOptions;
  static const OptionTable<O> t(
      "objects",
      {
          opt::real(&O::tolerance, "tolerance", "Cluster distance", "m", 0.02, 1,
                    "points closer than this belong to the same object"),
          opt::integer(&O::min_points, "min_points", "Min points", 1, 100000,
                       "smaller clusters are dropped as noise"),
          opt::real(&O::touch, "touch", "Touch distance", "m", 0.05, 1,
                    "an object this close to the floor (ceiling) touches it"),
          opt::real(&O::pillar_width, "pillar_width", "Max pillar width", "m", 0.1, 5,
                    "floor-to-ceiling objects narrower than this are pillars"),
          opt::real(&O::clutter_size, "clutter_size", "Max clutter size", "m", 0.05, 2,
                    "objects smaller than this in every direction are clutter"),
          opt::real(&O::match_distance, "match_distance", "Id match distance", "m", 0.05, 5,
                    "an object keeps the id of an earlier one whose centre is this close"),
      });
  return t;
}

}  // namespace

namespace {
constexpr EnumName<ObjectKind> kKinds[] = {{ObjectKind::kPillar, "pillar"},
                                           {ObjectKind::kFurniture, "furniture"},
                                           {ObjectKind::kClutter, "clutter"}};
}  // namespace

const char* kind_name(ObjectKind k) {
  return name_in(kKinds, k);
}

ObjectKind parse_object_kind(const std::string& word) {
  return parse_in(kKinds, word, "an object kind");
}

const RoomObject* ObjectsOut::find(const std::string& id) const {
  for (const RoomObject& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

Decision decision_of(const Pipeline& p, const RoomObject& o) {
  if (const FinalOut* f = p.find<FinalOut>()) {
    const auto it = f->decisions.find(o.id);
    if (it != f->decisions.end()) return it->second;
  }
  const auto it = p.decisions().find(o.id);
  return it != p.decisions().end() ? it->second : o.suggestion;
}

ObjectHint object_in_scan_frame(const Pipeline& p, const RoomObject& o) {
  const AlignOut& a = p.get<AlignOut>();
  const PointCloud& down = p.get<DownsampleOut>().cloud;
  ObjectHint h;
  h.id = o.id;
  h.centroid = a.to_scan(o.centroid);
  Box3 b;
  for (uint32_t i : o.points) b.extend(a.to_scan(down.positions[i]));
  h.bbox_min = b.min.cast<double>();
  h.bbox_max = b.max.cast<double>();
  return h;
}

nlohmann::json object_json(const Pipeline& p, const RoomObject& o) {
  const ObjectHint h = object_in_scan_frame(p, o);
  return {{"id", o.id},
          {"kind", kind_name(o.kind)},
          {"decision", decision_name(decision_of(p, o))},
          {"suggested", decision_name(o.suggestion)},
          {"centroid", vec_json(h.centroid)},
          {"bbox_min", vec_json(h.bbox_min)},
          {"bbox_max", vec_json(h.bbox_max)},
          {"points", o.points.size()}};
}

StageDef objects_stage() {
  return Stage<ObjectsOptions, ObjectsOut>("objects", "Interior objects", objects_options(),
                                           run_objects)
      .about(
          "Clusters of the interior points: furniture, pillars and clutter, each with a suggested "
          "decision.")
      .shows_inside()
      .reads(kReadsObjectHints)
      .report(report_objects)
      .summary(summarise_objects)
      .files(write_objects)
      .display(show_objects);
}

}  // namespace holo
