// Synthetic room generator. A room is laid out first (synth_layout.cpp:
// footprint, height, furniture, pillars, holes, fragments) from one random
// stream; the surfaces are then cut into triangles and disturbed
// (synth_surfaces.cpp: noise, warp) from a second stream, so changing the
// triangle size keeps the same room. Here: the wearer's pose, the ground
// truth and the whole.
#include "synth_room.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "ids.h"
#include "synth_layout.h"
#include "synth_surfaces.h"

namespace holo {
namespace {

using namespace synth;

Plane to_scan(const Vec3d& n_room, double d_room, const Eigen::Matrix3d& R, const Vec3d& head) {
  Plane p;
  p.normal = R * n_room;
  p.d = n_room.dot(head) + d_room;
  return p;
}

// Where the wearer's head was: somewhere inside the room at 1.5-1.7 m, with a
// random yaw and a slight tilt. The rotation takes room axes to the scan's.
struct HeadPose {
  Vec3d head;
  Eigen::Matrix3d R;
};

HeadPose head_pose(const Layout& L, const SynthOptions& opt, std::mt19937_64& rng) {
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  V2 c = V2::Zero();
  for (const V2& p : L.footprint) c += p;
  c /= double(L.footprint.size());
  V2 h2 = c;
  for (int i = 0; i < 50; ++i) {
    const V2 q = c + V2(U(-0.8, 0.8), U(-0.8, 0.8));
    if (inside_polygon(L.footprint, q)) {
      h2 = q;
      break;
    }
  }
  HeadPose hp;
  hp.head = Vec3d(h2.x(), U(1.5, 1.7), h2.y());
  const double yaw = U(0, 2 * kPi);
  const double tilt = U(0, opt.max_tilt_deg) * kPi / 180, tilt_dir = U(0, 2 * kPi);
  hp.R = (Eigen::AngleAxisd(tilt, Vec3d(std::cos(tilt_dir), 0, std::sin(tilt_dir))) *
          Eigen::AngleAxisd(yaw, Vec3d::UnitY()))
             .toRotationMatrix();
  return hp;
}

// One true wall per footprint edge, normal into the room; returns the perimeter.
double truth_walls(const Layout& L, const HeadPose& hp, GroundTruth& gt) {
  const auto& fp = L.footprint;
  double perimeter = 0;
  for (size_t e = 0; e < fp.size(); ++e) {
    const V2 a = fp[e], b = fp[(e + 1) % fp.size()];
    const V2 u2 = (b - a).normalized();
    V2 n2(-u2.y(), u2.x());
    if (!inside_polygon(fp, (a + b) / 2 + n2 * 0.01)) n2 = -n2;
    const Vec3d n(n2.x(), 0, n2.y());
    GtWall w;
    w.id = make_id(IdKind::kWall, e + 1);
    w.plane = to_scan(n, -n.dot(Vec3d(a.x(), 0, a.y())), hp.R, hp.head);
    w.a = hp.R * (Vec3d(a.x(), 0, a.y()) - hp.head);
    w.b = hp.R * (Vec3d(b.x(), 0, b.y()) - hp.head);
    w.length = (b - a).norm();
    perimeter += w.length;
    gt.walls.push_back(w);
  }
  return perimeter;
}

// The furniture and pillars; returns the pillars' floor area.
double truth_objects(const Layout& L, const HeadPose& hp, GroundTruth& gt) {
  double pillar_area = 0;
  int obj = 0;
  for (const auto& it : L.items) {
    GtObject o;
    o.id = make_id(IdKind::kObject, ++obj);
    o.what = it.what;
    o.kind = it.what == "pillar" ? "pillar" : "furniture";
    o.decision = o.kind == "pillar" ? "keep" : "discard";
    Box3 box;
    for (const V2& q : it.bounds.corners())
      for (double y : {it.bounds.y0, it.bounds.y1})
        box.extend((hp.R * (Vec3d(q.x(), y, q.y()) - hp.head)).cast<float>());
    o.bbox_min = box.min.cast<double>();
    o.bbox_max = box.max.cast<double>();
    const Vec3d centre(it.bounds.centre.x(), (it.bounds.y0 + it.bounds.y1) / 2,
                       it.bounds.centre.y());
    o.centroid = hp.R * (centre - hp.head);
    if (it.what == "pillar") pillar_area += 4 * it.bounds.half.x() * it.bounds.half.y();
    gt.objects.push_back(o);
  }
  return pillar_area;
}

SynthRoom build(const SynthOptions& opt, double step) {
  std::mt19937_64 layout_rng = layout_stream(opt);
  std::mt19937_64 surface_rng(opt.seed * 104729ull + 3);
  Layout L = build_layout(opt, layout_rng);
  // Another session: the same room, drawn on from a stream of its own.
  std::mt19937_64 session_rng(opt.seed * 15485863ull + opt.session * 2654435761ull + 5);
  if (opt.session > 0) {
    redraw_coverage(L, opt, session_rng);
    surface_rng.seed(opt.seed * 104729ull + opt.session * 40503ull + 7);
  }
  const HeadPose hp = head_pose(L, opt, opt.session > 0 ? session_rng : layout_rng);
  const Surfaces s = emit_room(L, opt, step, surface_rng, hp.head);

  SynthRoom out;
  out.mesh = chunk_mesh(s.verts, s.tris, opt.chunk_size, hp.R, hp.head);
  GroundTruth& gt = out.truth;
  gt.layout = opt.layout;
  gt.seed = opt.seed;
  gt.session = opt.session;
  gt.rotation = hp.R;
  gt.head = hp.head;
  gt.footprint = L.footprint;
  gt.up = hp.R * Vec3d::UnitY();
  gt.floor = to_scan(Vec3d::UnitY(), 0, hp.R, hp.head);
  gt.ceiling = to_scan(-Vec3d::UnitY(), L.height, hp.R, hp.head);
  const double perimeter = truth_walls(L, hp, gt);
  const double pillar_area = truth_objects(L, hp, gt);
  for (const auto& f : L.fragments) gt.hallucinations.push_back(hp.R * (f.centre - hp.head));
  for (const Door& d : L.doors) gt.openings.push_back({"door", d.wall, d.t, d.width, 0, d.height});
  for (const Window& w : L.windows)
    gt.openings.push_back({"window", w.wall, w.t, w.width, w.sill, w.head});
  gt.ceiling_height = L.height;
  gt.floor_area = polygon_area(L.footprint) - pillar_area;
  gt.volume = gt.floor_area * L.height;
  gt.wall_area = perimeter * L.height;
  return out;
}

}  // namespace

std::vector<std::string> synth_layouts() {
  return synth::layout_names(false);
}

std::vector<std::string> synth_hard_layouts() {
  return synth::layout_names(true);
}

std::vector<std::string> synth_all_layouts() {
  return synth::all_layout_names();
}

std::vector<Vec3d> GroundTruth::footprint_in_scan() const {
  std::vector<Vec3d> out;
  for (const auto& p : footprint) out.push_back(rotation * (Vec3d(p.x(), 0, p.y()) - head));
  return out;
}

SynthRoom synth_room(const SynthOptions& options) {
  double step = options.triangle_size;
  if (options.target_triangles > 0) {
    // Triangle count scales with 1 / step^2: one trial build gives the factor.
    const SynthRoom trial = build(options, step);
    step *= std::sqrt(double(trial.mesh.triangle_count()) / double(options.target_triangles));
  }
  return build(options, step);
}

}  // namespace holo
