#include "synth_surfaces.h"

#include <algorithm>
#include <map>

namespace holo::synth {
namespace {

// Cuts planar rectangles into jittered grids of triangles with noise and warp.
class SurfaceEmitter {
 public:
  SurfaceEmitter(const SynthOptions& o, double step, std::mt19937_64& rng)
      : opt_(o), step_(step), rng_(rng) {}

  using Keep = std::function<bool(const Vec3d& centroid, double u, double v)>;

  // Emits the rectangle origin + [0, lu] * u + [0, lv] * v, facing `normal`.
  void rect(const Vec3d& origin, const Vec3d& u, const Vec3d& v, double lu, double lv,
            const Vec3d& normal, const Keep& keep = nullptr) {
    const int nu = std::max(1, int(std::ceil(lu / step_)));
    const int nv = std::max(1, int(std::ceil(lv / step_)));
    const double du = lu / nu, dv = lv / nv;
    // Bias: a low-frequency warp along the normal of 1-2 cm amplitude (scaled
    // by opt_.bias), so the surface is locally that far off, with a constant
    // part of at most a quarter of it (which no fit can undo).
    const double amp = opt_.bias * U(0.67, 1.33);
    const double c0 = amp * U(-0.25, 0.25);
    const double lambda = U(1.5, 3.0), theta = U(0, 2 * kPi), phase = U(0, 2 * kPi);
    std::normal_distribution<double> gauss(0.0, opt_.noise);
    const uint32_t base = uint32_t(verts_.size());
    std::vector<Vec3d> clean;
    clean.reserve(size_t(nu + 1) * (nv + 1));
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) {
        double a = i * du, b = j * dv;
        const Vec3d exact = origin + a * u + b * v;
        if (i > 0 && i < nu) a += du * U(-0.3, 0.3);
        if (j > 0 && j < nv) b += dv * U(-0.3, 0.3);
        const double off =
            c0 +
            amp * std::sin(2 * kPi * (a * std::cos(theta) + b * std::sin(theta)) / lambda + phase) +
            gauss(rng_);
        clean.push_back(exact);
        verts_.push_back(origin + a * u + b * v + off * normal);
      }
    const bool flip = u.cross(v).dot(normal) < 0;
    auto id = [&](int i, int j) { return uint32_t(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const uint32_t q[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
        const bool diag = (i + j) % 2 == 0;
        const uint32_t t[2][3] = {{q[0], q[1], diag ? q[2] : q[3]},
                                  {diag ? q[0] : q[1], q[2], q[3]}};
        for (const auto& tri : t) {
          if (keep) {
            const Vec3d c = (clean[tri[0]] + clean[tri[1]] + clean[tri[2]]) / 3;
            if (!keep(c, (c - origin).dot(u), (c - origin).dot(v))) continue;
          }
          Tri f{base + tri[0], base + tri[1], base + tri[2]};
          if (flip) std::swap(f[1], f[2]);
          tris_.push_back(f);
        }
      }
  }

  // Faces: 0 +u, 1 -u, 2 +y (top), 3 -y (bottom), 4 +v, 5 -v. `skip` = face not seen;
  // -2 means sides only.
  void box(const OrientedBox& b, int skip) {
    const Vec3d up(0, 1, 0);
    const Vec3d u(b.axis_u().x(), 0, b.axis_u().y()), v(b.axis_v().x(), 0, b.axis_v().y());
    const Vec3d c(b.centre.x(), b.y0, b.centre.y());
    const double hu = b.half.x(), hv = b.half.y(), h = b.y1 - b.y0;
    auto want = [&](int f) { return f != skip && !(skip == -2 && (f == 2 || f == 3)); };
    if (want(0)) rect(c + hu * u - hv * v, v, up, 2 * hv, h, u);
    if (want(1)) rect(c - hu * u - hv * v, v, up, 2 * hv, h, -u);
    if (want(4)) rect(c + hv * v - hu * u, u, up, 2 * hu, h, v);
    if (want(5)) rect(c - hv * v - hu * u, u, up, 2 * hu, h, -v);
    if (want(2)) rect(c + h * up - hu * u - hv * v, u, v, 2 * hu, 2 * hv, up);
    if (want(3)) rect(c - hu * u - hv * v, u, v, 2 * hu, 2 * hv, -up);
  }

  std::vector<Vec3d> verts_;
  std::vector<Tri> tris_;

 private:
  double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  const SynthOptions& opt_;
  double step_;
  std::mt19937_64& rng_;
};

// True when the point (room frame) is seen from the head through the door:
// the sight line crosses the wall's plane inside the door opening.
bool through_door(const Layout& L, const Door& d, const Vec3d& head, const Vec3d& p) {
  const auto& fp = L.footprint;
  const V2 a = fp[d.wall], b = fp[(d.wall + 1) % fp.size()];
  const V2 u = (b - a).normalized();
  const V2 n(-u.y(), u.x());
  const double sh = n.dot(V2(head.x(), head.z()) - a), sp = n.dot(V2(p.x(), p.z()) - a);
  if (sh * sp >= 0) return false;  // both on the same side of the wall
  const double f = sh / (sh - sp);
  const Vec3d q = head + f * (p - head);
  const double t = u.dot(V2(q.x(), q.z()) - a);
  return t > d.t && t < d.t + d.width && q.y() > 0 && q.y() < d.height;
}

// The corridor behind a door: its floor and far wall where seen through the
// door, and the door's jambs and lintel.
void emit_corridor(const Layout& L, const Door& d, const Vec3d& head, SurfaceEmitter& em) {
  const auto& fp = L.footprint;
  const V2 a = fp[d.wall], b = fp[(d.wall + 1) % fp.size()];
  const V2 u2 = (b - a).normalized();
  V2 n2(-u2.y(), u2.x());
  if (inside_polygon(fp, (a + b) / 2 + n2 * 0.05)) n2 = -n2;  // outward
  const Vec3d u(u2.x(), 0, u2.y()), n(n2.x(), 0, n2.y()), up(0, 1, 0);
  const Vec3d door0 = Vec3d(a.x(), 0, a.y()) + d.t * u;
  const Vec3d start = door0 - d.before * u + d.thickness * n;
  const double length = d.before + d.width + d.after;
  auto seen = [&](const Vec3d& c, double, double) { return through_door(L, d, head, c); };
  em.rect(start, u, n, length, d.corridor, up, seen);                  // floor
  em.rect(start + d.corridor * n, u, up, length, L.height, -n, seen);  // far wall
  em.rect(door0, n, up, d.thickness, d.height, u);                     // jambs
  em.rect(door0 + d.width * u, n, up, d.thickness, d.height, -u);
  em.rect(door0 + d.height * up, u, n, d.width, d.thickness, -up);  // lintel
}

// The walls, less what furniture hides, doors, windows and holes.
void emit_walls(const Layout& L, SurfaceEmitter& em) {
  const auto& fp = L.footprint;
  const double H = L.height;
  const Vec3d up(0, 1, 0);
  auto in_holes = [](const std::vector<Circle>& holes, const V2& q) {
    for (const auto& h : holes)
      if ((h.c - q).norm() < h.r) return true;
    return false;
  };
  for (size_t e = 0; e < fp.size(); ++e) {
    const V2 a = fp[e], b = fp[(e + 1) % fp.size()];
    const double len = (b - a).norm();
    const V2 u2 = (b - a) / len;
    V2 n2(-u2.y(), u2.x());
    if (!inside_polygon(fp, (a + b) / 2 + n2 * 0.01)) n2 = -n2;
    const auto& holes = e < L.wall_holes.size() ? L.wall_holes[e] : std::vector<Circle>{};
    em.rect(Vec3d(a.x(), 0, a.y()), Vec3d(u2.x(), 0, u2.y()), up, len, H, Vec3d(n2.x(), 0, n2.y()),
            [&](const Vec3d& c, double u, double v) {
              // The wall behind a cabinet was never seen (only above it).
              for (const auto& it : L.items)
                if (it.what == "cabinet" && c.y() < it.bounds.y1 &&
                    it.bounds.contains(V2(c.x(), c.z()), 0.05))
                  return false;
              for (const Door& d : L.doors)
                if (d.wall == e && u > d.t && u < d.t + d.width && v < d.height) return false;
              for (const Window& w : L.windows)
                if (w.wall == e && u > w.t && u < w.t + w.width && v > w.sill && v < w.head)
                  return false;
              return !in_holes(holes, V2(u, v));
            });
  }
}

void emit_all(const Layout& L, SurfaceEmitter& em, const Vec3d& head) {
  const auto& fp = L.footprint;
  const double H = L.height;
  V2 mn(1e30, 1e30), mx(-1e30, -1e30);
  for (const V2& p : fp) {
    mn = mn.cwiseMin(p);
    mx = mx.cwiseMax(p);
  }
  auto covered = [&](const V2& q) {
    for (const auto& it : L.items)
      if (it.hides_floor && it.bounds.contains(q)) return true;
    return false;
  };
  auto in_holes = [](const std::vector<Circle>& holes, const V2& q) {
    for (const auto& h : holes)
      if ((h.c - q).norm() < h.r) return true;
    return false;
  };
  const Vec3d ex(1, 0, 0), ez(0, 0, 1), up(0, 1, 0);
  const V2 size = mx - mn;
  em.rect(Vec3d(mn.x(), 0, mn.y()), ex, ez, size.x(), size.y(), up,
          [&](const Vec3d& c, double, double) {
            const V2 q(c.x(), c.z());
            return inside_polygon(fp, q) && !covered(q) && !in_holes(L.floor_holes, q);
          });
  em.rect(Vec3d(mn.x(), H, mn.y()), ex, ez, size.x(), size.y(), -up,
          [&](const Vec3d& c, double, double) {
            const V2 q(c.x(), c.z());
            bool pillar = false;
            for (const auto& it : L.items)
              if (it.what == "pillar" && it.bounds.contains(q)) pillar = true;
            return inside_polygon(fp, q) && !pillar && !in_holes(L.ceiling_holes, q);
          });
  emit_walls(L, em);
  for (const Door& d : L.doors) emit_corridor(L, d, head, em);
  for (const auto& it : L.items)
    for (size_t k = 0; k < it.boxes.size(); ++k) em.box(it.boxes[k], it.hidden_face[k]);
  for (const auto& f : L.fragments) {
    const Vec3d n = f.u.cross(f.v);
    em.rect(f.centre - 0.5 * f.size * (f.u + f.v), f.u, f.v, f.size, f.size, n);
  }
}

}  // namespace

Surfaces emit_room(const Layout& L, const SynthOptions& opt, double step, std::mt19937_64& rng,
                   const Vec3d& head) {
  SurfaceEmitter em(opt, step, rng);
  emit_all(L, em, head);
  return {std::move(em.verts_), std::move(em.tris_)};
}

Mesh chunk_mesh(const std::vector<Vec3d>& verts, const std::vector<Tri>& tris, double chunk,
                const Eigen::Matrix3d& R, const Vec3d& head) {
  std::map<std::array<int, 3>, std::vector<uint32_t>> cells;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Vec3d c = (verts[tris[t][0]] + verts[tris[t][1]] + verts[tris[t][2]]) / 3;
    cells[{int(std::floor(c.x() / chunk)), int(std::floor(c.y() / chunk)),
           int(std::floor(c.z() / chunk))}]
        .push_back(t);
  }
  Mesh m;
  std::vector<uint32_t> remap(verts.size(), UINT32_MAX);
  std::vector<uint32_t> touched;
  for (const auto& [key, list] : cells) {
    const uint32_t g = uint32_t(m.group_names.size());
    m.group_names.push_back("Object." + std::to_string(g));
    for (uint32_t t : list) {
      Tri f;
      for (int k = 0; k < 3; ++k) {
        uint32_t& r = remap[tris[t][k]];
        if (r == UINT32_MAX) {
          r = uint32_t(m.vertices.size());
          touched.push_back(tris[t][k]);
          m.vertices.push_back((R * (verts[tris[t][k]] - head)).cast<float>());
        }
        f[k] = r;
      }
      m.triangles.push_back(f);
      m.triangle_group.push_back(g);
    }
    for (uint32_t v : touched) remap[v] = UINT32_MAX;
    touched.clear();
  }
  return m;
}

}  // namespace holo::synth
