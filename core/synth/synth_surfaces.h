// A synthetic room's surfaces: its layout cut into jittered grids of
// triangles with noise and a low-frequency warp (bias), from a second random
// stream, less what the wearer never saw; then chunked as HoloLens surfaces
// are. Internal to synth/.
#pragma once

#include <random>
#include <vector>

#include "synth_layout.h"

namespace holo::synth {

struct Surfaces {
  std::vector<Vec3d> verts;  // room frame
  std::vector<Tri> tris;
};

// `head`: where the wearer stood (what is seen through a door depends on it).
Surfaces emit_room(const Layout& L, const SynthOptions& opt, double step, std::mt19937_64& rng,
                   const Vec3d& head);

// Cuts the mesh into chunks (one group per cube of chunk_size) and gives each
// chunk its own copy of the vertices it uses, as HoloLens surfaces do; the
// vertices taken to the scan frame (p_scan = R (p_room - head)).
Mesh chunk_mesh(const std::vector<Vec3d>& verts, const std::vector<Tri>& tris, double chunk,
                const Eigen::Matrix3d& R, const Vec3d& head);

}  // namespace holo::synth
