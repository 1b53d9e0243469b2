// What each stage produces. Every stage's output is kept so that a parameter
// change recomputes only that stage and the ones after it.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geometry.h"
#include "import/import.h"

namespace holo {

struct CleanStats {
  size_t triangles_in = 0, triangles_out = 0;
  size_t vertices_in = 0, vertices_out = 0;  // vertices_out after welding seams
  size_t degenerate_triangles = 0;           // collapsed by welding or of zero area
  size_t small_pieces = 0, small_piece_triangles = 0;
  size_t isolated_pieces = 0, isolated_piece_triangles = 0;
  size_t outlier_triangles = 0;  // removed by the statistical outlier filter
};

struct Outline {
  // Footprint: concave hull of the cloud projected on the floor, aligned
  // frame, as (x, z) pairs in order. Largest polygon first.
  std::vector<std::vector<Eigen::Vector2f>> footprint;
  double footprint_area = 0;  // m2 of the largest polygon
  Mesh hull;                  // 3D concave hull (alpha shape), aligned frame
};

// A planar segment: floor, ceiling or a wall.
struct Segment {
  std::string id;                 // "floor", "ceiling", "wall-N": stable across identical runs
  std::string kind;               // floor | ceiling | wall
  Plane plane;                    // aligned frame, unit normal into the room
  std::vector<uint32_t> inliers;  // indices into PipelineData::down
  double length = 0, height = 0;  // walls: extent along the wall and vertically, m
  double area = 0;                // m2 seen (inliers times voxel area)
  Eigen::Vector2d start{0, 0}, end{0, 0};  // walls: ends of the seen extent, aligned (x, z)
};

// What the scan saw of one segment: its inliers' concave outline on its plane,
// triangulated. Aligned frame.
struct Patch {
  std::string id;  // the segment's id
  Mesh mesh;
  double area = 0;        // m2 of the patch
  double coverage = -1;   // share of the segment's extent in the shell the patch covers (shell)
  double shell_area = 0;  // m2 of the segment in the shell (shell)
};

// The closed room: the floor polygon extruded from the floor to the ceiling.
struct Shell {
  Mesh mesh;  // aligned frame; groups: floor, ceiling, wall ids (gap-N where no wall was seen)
  std::vector<Eigen::Vector2d> polygon;  // floor polygon, counter-clockwise in (x, z)
  std::vector<std::string> edge_labels;  // per polygon edge i -> i+1
  double floor_y = 0, ceiling_y = 0;     // aligned frame
  double floor_area = 0, height = 0, volume = 0, wall_area = 0;
  bool watertight = false;
  bool ceiling_from_scan_top = false;  // no ceiling plane: closed at the scan's top
  std::string check;                   // the watertightness check's words
  size_t cells = 0, cells_kept = 0;    // arrangement cells and those chosen as the room
};

// A cluster of interior points: furniture, a pillar or clutter.
struct RoomObject {
  std::string id;                // object-N, kept across re-runs while the object exists
  std::string kind;              // pillar | furniture | clutter
  std::string suggestion;        // keep | discard
  std::vector<uint32_t> points;  // indices into PipelineData::down
  Vec3d centroid{0, 0, 0};       // aligned frame
  Box3 box;                      // aligned frame
  double height = 0, width = 0;  // vertical extent; largest horizontal extent, m
  bool touches_floor = false, touches_ceiling = false;
  Mesh mesh;  // meshes: aligned frame
};

// Where an object was in an earlier run (scan frame): lets a new run give the
// same object the same id, so that decisions survive parameter changes.
struct ObjectHint {
  std::string id;
  Vec3d centroid{0, 0, 0}, bbox_min{0, 0, 0}, bbox_max{0, 0, 0};
};

struct PipelineData {
  // Problems a stage met without failing (no ceiling found...), keyed by stage id.
  std::map<std::string, std::vector<std::string>> warnings;

  std::string scan_path;  // empty when the scan was handed over in memory
  Scan scan;              // import

  Mesh mesh;  // clean: welded, without hallucinated pieces
  CleanStats clean;

  PointCloud samples;  // sample: points with face normals, scan frame

  // align: rotation from the scan frame to the aligned frame (up = +Y).
  Eigen::Matrix3d to_aligned = Eigen::Matrix3d::Identity();
  Vec3d up{0, 1, 0};  // up in the scan frame
  double tilt_deg = 0;
  PointCloud aligned;  // samples in the aligned frame

  PointCloud down;  // downsample: voxel grid of `aligned`
  double voxel = 0;

  Outline outline;  // outline

  std::optional<Segment> floor, ceiling;  // floor (and ceiling)
  std::vector<Segment> horizontal;  // every horizontal plane found, lowest first (inliers dropped)

  std::vector<Segment> walls;  // walls, ordered around the room
  size_t wall_candidates = 0, wall_rejected = 0;
  // Merged vertical pieces that failed validation, with the reason: what a
  // technician looks at when a wall is missing.
  struct Rejected {
    Segment piece;
    std::string reason;
  };
  std::vector<Rejected> rejected_walls;

  std::vector<Patch> patches;  // patches: floor, ceiling, walls

  Shell shell;  // shell

  std::vector<uint32_t> interior;  // interior: indices into `down` inside the shell, off it

  std::vector<RoomObject> objects;       // objects (meshes adds each one's mesh)
  std::vector<ObjectHint> object_hints;  // from a decisions file or an earlier run
  std::string object_method;             // meshes: how the object meshes were made

  // final: the shell plus the kept objects, aligned frame, one group per segment and object.
  Mesh final_model;
  std::map<std::string, std::string> decisions;  // final: object id -> keep | discard, as used

  // Plane or direction from the aligned frame back to the scan frame.
  Plane to_scan(const Plane& aligned_plane) const;
  Vec3d to_scan(const Vec3d& aligned_point) const { return to_aligned.transpose() * aligned_point; }
  Vec3d to_aligned_frame(const Vec3d& scan_point) const { return to_aligned * scan_point; }
  Mesh mesh_to_scan(const Mesh& aligned) const;  // every vertex back to the scan frame
};

}  // namespace holo
