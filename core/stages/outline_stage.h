// outline: the room's footprint (the concave outline of the cloud projected on
// the floor) and a 3D concave hull of the cloud, both alpha shapes.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "geometry.h"

namespace holo {

class Display;
class Pipeline;
struct StageDef;

struct OutlineOptions {
  double cell = 0.1;        // m: floor cells the cloud is projected onto
  double alpha = 0.5;       // m: alpha-shape radius of the footprint
  double hull_voxel = 0.2;  // m: cloud voxel for the 3D hull (0: none)
  double hull_alpha = 0.6;  // m: alpha-shape radius of the 3D hull
};

// A mesh made on first use. The 3D hull is only drawn and written (no later
// stage reads it) and qhull's alpha shape was most of the outline stage's
// time: a headless run that does not write it never pays for it.
class LazyMesh {
 public:
  LazyMesh() = default;
  explicit LazyMesh(std::function<Mesh()> make);
  // Made once, by whichever thread asks first; empty when there is nothing to make.
  const Mesh& get() const;
  bool made() const;

 private:
  struct State {
    std::once_flag once;
    std::function<Mesh()> make;
    Mesh mesh;
    std::atomic<bool> made = false;
  };
  std::shared_ptr<State> state_;
};

struct OutlineOut {
  static constexpr const char* kStage = "outline";
  // Aligned frame, as (x, z) pairs in order. Largest polygon first.
  std::vector<std::vector<Eigen::Vector2f>> footprint;
  double footprint_area = 0;  // m2 of the largest polygon
  LazyMesh hull;              // aligned frame
};

StageDef outline_stage();

// The footprint as a line loop over the floor: the outline's display, and
// the later stages' that show what the room was cut from.
void show_footprint(const Pipeline& p, Display& d);

}  // namespace holo
