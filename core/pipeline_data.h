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

  // Plane or direction from the aligned frame back to the scan frame.
  Plane to_scan(const Plane& aligned_plane) const;
  Vec3d to_scan(const Vec3d& aligned_point) const { return to_aligned.transpose() * aligned_point; }
};

}  // namespace holo
