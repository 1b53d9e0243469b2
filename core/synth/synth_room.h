// Synthetic HoloLens-like room scans with known ground truth, for tests,
// benchmarks and the README's default run. Deterministic for a given seed.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

struct SynthOptions {
  std::string layout = "rect";  // rect | l-shape | angled | pillars | office | corridor | alcove
  uint32_t seed = 1;
  double triangle_size = 0.07;  // m, edge of the grid the surfaces are cut into
  size_t target_triangles = 0;  // if > 0, triangle_size is chosen to get about this many
  double noise = 0.003;         // m, Gaussian noise along each surface normal
  double bias = 0.015;          // m, amplitude of each surface's low-frequency warp (1-2 cm)
  double max_tilt_deg = 1.5;    // gravity tilt applied to the whole scan
  double chunk_size = 2.0;      // m, side of the cubes the scan is cut into (one group each)
  bool furniture = true;
  bool holes = true;
  bool hallucinations = true;
  // 0: the room's one scan. K > 0: another session of the same room (the
  // same footprint, furniture, doors and windows): another start pose, yaw
  // and tilt, another coverage (unseen patches, fragments) and other surface
  // noise and warp (the centimetres by which sessions' surfaces disagree).
  uint32_t session = 0;
};

struct GtWall {
  std::string id;
  Plane plane;  // scan frame, normal into the room
  Vec3d a, b;   // segment ends on the floor, scan frame
  double length = 0;
};

struct GtObject {
  std::string id;
  std::string kind;                    // pillar | furniture
  std::string what;                    // table, desk, cabinet, pillar
  std::string decision;                // keep | discard
  Vec3d centroid, bbox_min, bbox_max;  // scan frame, box axis-aligned in the scan frame
};

// A door or window in a wall of the footprint.
struct GtOpening {
  std::string kind;              // door | window
  size_t wall = 0;               // index into walls (footprint edge)
  double offset = 0, width = 0;  // m along the wall from its first corner
  double sill = 0, head = 0;     // m above the floor
};

struct GroundTruth {
  std::string layout;
  uint32_t seed = 0, session = 0;
  Vec3d up;              // scan frame
  Plane floor, ceiling;  // scan frame, normals into the room
  std::vector<GtWall> walls;
  std::vector<GtObject> objects;
  std::vector<Vec3d> hallucinations;  // centres of floating fragments, scan frame
  double floor_area = 0, ceiling_height = 0, volume = 0, wall_area = 0;
  // Room frame (floor at y = 0, footprint in x/z) to scan frame: p_scan = R (p_room - head).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3d head = Vec3d::Zero();
  std::vector<Eigen::Vector2d> footprint;  // room frame (x, z)
  std::vector<GtOpening> openings;
  // The footprint's corners on the floor, in the scan frame.
  std::vector<Vec3d> footprint_in_scan() const;
};

struct SynthRoom {
  Mesh mesh;
  GroundTruth truth;
};

SynthRoom synth_room(const SynthOptions& options);
// rect, l-shape, angled, pillars: fully seen rooms (every wall found, every object).
std::vector<std::string> synth_layouts();
// office, corridor, alcove: rooms as real scans show them: furniture runs hiding
// walls, a wall seen only above furniture, a door onto a corridor seen through
// it, a wall a degree or two off, floors seen in part, an alcove, a window.
std::vector<std::string> synth_hard_layouts();
// Every layout `holorecon synth` makes (the hall besides the suites' ones).
std::vector<std::string> synth_all_layouts();

// Ground truth as JSON text (the room.gt.json written beside a synthetic scan).
std::string ground_truth_json(const GroundTruth& gt);

// Writes a mesh as OBJ in the Device Portal style (one `o` per group, `f a//a`).
std::string mesh_to_obj(const Mesh& mesh);

}  // namespace holo
