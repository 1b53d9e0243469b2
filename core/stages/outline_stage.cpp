// Both hulls through PCL's ConcaveHull (qhull).
#include "outline_stage.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "align_stage.h"
#include "display.h"
#include "downsample_stage.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "mesh/concave_outline.h"
#include "stage.h"
#include "voxel_grid.h"

namespace holo {
namespace {

// `k`: the downsample's coarsening. A cloud k times sparser needs cells and
// radii k times larger (else every point is alone and qhull works in vain).
void footprint(const PointCloud& down, const OutlineOptions& o, double k, OutlineOut& out) {
  std::vector<V2> flat;
  flat.reserve(down.size());
  for (const Vec3& p : down.positions) flat.emplace_back(p.x(), p.z());
  for (const Ring& r : concave_outline_pcl(flat, k * o.cell, k * o.alpha)) {  // largest first
    std::vector<Eigen::Vector2f> ring;
    for (const V2& q : r) ring.emplace_back(float(q.x()), float(q.y()));
    out.footprint.push_back(std::move(ring));
  }
  if (!out.footprint.empty()) out.footprint_area = std::abs(signed_area(to_ring(out.footprint[0])));
}

// The points are chosen now (a cheap voxel grid); qhull runs on first use.
void hull3d(const PointCloud& down, const OutlineOptions& o, double k, OutlineOut& out) {
  const PointCloud coarse = voxel_downsample(down, float(k * o.hull_voxel));
  if (coarse.size() < 8) return;
  // The work budget: qhull's alpha shape grows much faster than linearly, and
  // a room gives 10-30 thousand coarse points. A huge scan is thinned evenly.
  constexpr size_t kMaxHullPoints = 60000;
  std::vector<Vec3> pts;
  const size_t stride = (coarse.size() + kMaxHullPoints - 1) / kMaxHullPoints;
  for (size_t i = 0; i < coarse.size(); i += stride) pts.push_back(coarse.positions[i]);
  const double alpha = k * o.hull_alpha;
  out.hull = LazyMesh([pts = std::move(pts), alpha] { return alpha_shape_3d(pts, alpha); });
}

void run_outline(const PipelineData& in, const OutlineOptions& o, OutlineOut& out,
                 const StageContext& ctx) {
  const PointCloud& down = in.get<DownsampleOut>().cloud;
  const double k = in.get<DownsampleOut>().coarsening;
  footprint(down, o, k, out);
  ctx.step(0.5);
  if (out.footprint.empty()) ctx.warn("no footprint polygon found");
  if (o.hull_voxel > 0) hull3d(down, o, k, out);
}

// The footprint as a loop at the bottom of the cloud (aligned frame).
std::vector<Vec3> footprint_loop(const Pipeline& p, const OutlineOut& out) {
  std::vector<Vec3> loop;
  if (out.footprint.empty()) return loop;
  const float y = bounds(p.get<DownsampleOut>().cloud.positions).min.y();
  for (const auto& q : out.footprint[0]) loop.emplace_back(q.x(), y, q.y());
  return loop;
}

void report_outline(const Pipeline&, const OutlineOut& out, nlohmann::json& j) {
  j["outline"] = {{"footprint_area_m2", out.footprint_area},
                  {"footprint_vertices", out.footprint.empty() ? 0 : out.footprint[0].size()}};
  // Reported when it was made (drawn, or written by `run --outputs all`), not made for the report.
  if (out.hull.made()) j["outline"]["hull_triangles"] = out.hull.get().triangle_count();
}

void summarise_outline(const Pipeline&, const OutlineOut& out, std::vector<SummaryLine>& lines) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "footprint %.2f m2", out.footprint_area);
  lines.push_back({"outline", buf});
}

void write_outline(const Pipeline& p, const OutlineOut& out, OutputFiles& files) {
  const AlignOut& a = p.get<AlignOut>();
  if (files.intermediates() && !out.hull.get().empty())
    files.write("outline_hull.ply", ply_mesh(a.mesh_to_scan(out.hull.get())));
  PointCloud ring;
  for (const Vec3& q : footprint_loop(p, out)) ring.positions.push_back(a.to_scan(q));
  if (!ring.empty()) files.write("outline_footprint.ply", ply_points(ring, {}));
}

void show_outline(const Pipeline& p, const OutlineOut& out, Display& d) {
  d.cloud({.key = "outline",
           .cloud = &p.get<DownsampleOut>().cloud,
           .frame = Frame::kAligned,
           .unlabelled = PointColour::kHeight});
  show_footprint(p, d);
  d.mesh({.key = "hull",
          .mesh = &out.hull.get(),
          .frame = Frame::kAligned,
          .segment = "",
          .ghost = true,
          .colour = Rgb{120, 160, 220}});
}

const OptionTable<OutlineOptions>& outline_options() {
  using O = OutlineOptions;
  static const OptionTable<O> t(
      "outline",
      {
          opt::real(&O::cell, "cell", "Footprint cell", "m", 0.02, 0.5,
                    "the cloud is projected onto floor cells of this size before the hull"),
          opt::real(&O::alpha, "alpha", "Footprint alpha", "m", 0.05, 10,
                    "alpha-shape radius of the footprint: smaller follows concavities closer"),
          opt::real(&O::hull_voxel, "hull_voxel", "Hull voxel", "m", 0, 1,
                    "voxel size of the cloud for the 3D hull (0: no 3D hull)"),
          opt::real(&O::hull_alpha, "hull_alpha", "Hull alpha", "m", 0.05, 10,
                    "alpha-shape radius of the 3D hull"),
      });
  return t;
}

}  // namespace

LazyMesh::LazyMesh(std::function<Mesh()> make) : state_(std::make_shared<State>()) {
  state_->make = std::move(make);
}

const Mesh& LazyMesh::get() const {
  static const Mesh kNone;
  if (!state_) return kNone;
  std::call_once(state_->once, [s = state_.get()] {
    s->mesh = s->make();
    s->made = true;
  });
  return state_->mesh;
}

bool LazyMesh::made() const {
  if (!state_) return false;
  return state_->made.load();
}

void show_footprint(const Pipeline& p, Display& d) {
  const OutlineOut& out = p.get<OutlineOut>();
  std::vector<Vec3> loop = footprint_loop(p, out);
  for (Vec3& q : loop) q.y() += 0.01f;  // just above the points it outlines
  d.lines({.key = "outline/footprint", .loop = std::move(loop), .frame = Frame::kAligned});
}

StageDef outline_stage() {
  return Stage<OutlineOptions, OutlineOut>("outline", "Outline", outline_options(), run_outline)
      .about("The footprint: the concave outline of the points seen from above.")
      .report(report_outline)
      .summary(summarise_outline)
      .files(write_outline)
      .display(show_outline);
}

}  // namespace holo
