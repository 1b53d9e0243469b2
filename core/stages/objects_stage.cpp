// objects: the interior points clustered into objects (PCL's Euclidean cluster
// extraction), each classified pillar, furniture or clutter with a suggested
// decision. Ids follow objects across re-runs: a new cluster takes the id of
// the earlier object (this pipeline's last run, or a decisions file's hints)
// nearest to it, so a user's decisions survive parameter changes.
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>

#include "stage.h"

namespace holo {
namespace {

int id_number(const std::string& id) {
  const auto dash = id.rfind('-');
  try {
    return dash == std::string::npos ? 0 : std::stoi(id.substr(dash + 1));
  } catch (...) {
    return 0;
  }
}

void assign_ids(std::vector<RoomObject>& objs, const std::vector<ObjectHint>& before,
                double match_distance) {
  // Greedy matching by centroid distance, nearest pairs first.
  struct Pair {
    double dist;
    size_t now, then;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < objs.size(); ++i)
    for (size_t j = 0; j < before.size(); ++j) {
      const double dd = (objs[i].centroid - before[j].centroid).norm();
      if (dd < match_distance) pairs.push_back({dd, i, j});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.dist != b.dist ? a.dist < b.dist : a.now != b.now ? a.now < b.now : a.then < b.then;
  });
  std::vector<bool> taken(before.size(), false);
  int next = 1;
  for (const auto& h : before) next = std::max(next, id_number(h.id) + 1);
  for (const Pair& p : pairs)
    if (objs[p.now].id.empty() && !taken[p.then]) {
      objs[p.now].id = before[p.then].id;
      taken[p.then] = true;
    }
  for (auto& o : objs)
    if (o.id.empty()) o.id = "object-" + std::to_string(next++);
}

void run_objects(PipelineData& d, const StageContext& ctx) {
  // Where the objects were: this pipeline's last run, else the decisions file.
  std::vector<ObjectHint> before;
  for (const auto& o : d.objects)
    before.push_back({o.id, o.centroid, Vec3d::Zero(), Vec3d::Zero()});
  if (before.empty())
    for (ObjectHint h : d.object_hints) {
      h.centroid = d.to_aligned_frame(h.centroid);
      before.push_back(h);
    }
  d.objects.clear();
  if (d.interior.empty()) return;

  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(d.interior.size());
  for (uint32_t i : d.interior) {
    const Vec3& p = d.down.positions[i];
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(ctx.p("tolerance"));
  ec.setMinClusterSize(ctx.params.get_int("objects.min_points"));
  ec.setMaxClusterSize(int(cloud->size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.extract(clusters);
  ctx.step(0.7);

  const Shell& s = d.shell;
  const double touch = ctx.p("touch"), pillar_w = ctx.p("pillar_width"),
               clutter = ctx.p("clutter_size");
  for (const auto& c : clusters) {
    RoomObject o;
    for (int k : c.indices) {
      const uint32_t i = d.interior[size_t(k)];
      o.points.push_back(i);
      o.box.extend(d.down.positions[i]);
      o.centroid += d.down.positions[i].cast<double>();
    }
    std::sort(o.points.begin(), o.points.end());
    o.centroid /= double(o.points.size());
    const Vec3 size = o.box.size();
    o.height = size.y();
    o.width = std::max(size.x(), size.z());
    o.touches_floor = o.box.min.y() - s.floor_y < touch;
    o.touches_ceiling = s.ceiling_y - o.box.max.y() < touch;
    if (o.touches_floor && o.touches_ceiling && o.width < pillar_w)
      o.kind = "pillar";
    else if (std::max(o.width, o.height) < clutter)
      o.kind = "clutter";
    else
      o.kind = "furniture";
    o.suggestion = o.kind == "pillar" ? "keep" : "discard";
    d.objects.push_back(std::move(o));
  }
  // A fixed order for fresh ids: along x, then z, on a 10 cm grid.
  std::sort(d.objects.begin(), d.objects.end(), [](const RoomObject& a, const RoomObject& b) {
    const auto ka =
        std::make_pair(std::lround(a.centroid.x() * 10), std::lround(a.centroid.z() * 10));
    const auto kb =
        std::make_pair(std::lround(b.centroid.x() * 10), std::lround(b.centroid.z() * 10));
    return ka != kb ? ka < kb : a.points < b.points;
  });
  assign_ids(d.objects, before, ctx.p("match_distance"));
}

}  // namespace

StageDef objects_stage() {
  return {"objects",
          "Interior objects",
          {
              real_param("objects.tolerance", "Cluster distance", "m", 0.02, 1, 0.1,
                         "points closer than this belong to the same object"),
              int_param("objects.min_points", "Min points", 1, 100000, 30,
                        "smaller clusters are dropped as noise"),
              real_param("objects.touch", "Touch distance", "m", 0.05, 1, 0.25,
                         "an object this close to the floor (ceiling) touches it"),
              real_param("objects.pillar_width", "Max pillar width", "m", 0.1, 5, 1.2,
                         "floor-to-ceiling objects narrower than this are pillars"),
              real_param("objects.clutter_size", "Max clutter size", "m", 0.05, 2, 0.3,
                         "objects smaller than this in every direction are clutter"),
              real_param("objects.match_distance", "Id match distance", "m", 0.05, 5, 0.5,
                         "an object keeps the id of an earlier one whose centre is this close"),
          },
          run_objects};
}

}  // namespace holo
