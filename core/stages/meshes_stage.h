// meshes: one mesh per interior object, by the method the user picks.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

class Display;
class Pipeline;
struct StageDef;

struct MeshesOptions {
  enum class Method { kConvex, kScan, kAlpha, kAdvancing, kPoisson } method = Method::kConvex;
  double alpha = 0.15;        // m (alpha)
  int poisson_depth = 7;      // octree depth (poisson)
  double poisson_trim = 0.1;  // m: Poisson triangles farther from the points go
};

struct MeshesOut {
  static constexpr const char* kStage = "meshes";
  std::string method;        // how the meshes were made
  std::vector<Mesh> meshes;  // one per object, in ObjectsOut's order; aligned frame, one group
};

StageDef meshes_stage();

// The object meshes, kept ones solid and discarded ones see-through.
void show_object_meshes(const Pipeline& p, const MeshesOut& out, Display& d);

}  // namespace holo
