// walls: vertical planes among what the floor stage left, validated as walls.
#pragma once

#include <string>
#include <vector>

#include "pipeline_inputs.h"
#include "segment.h"

namespace holo {

struct StageDef;

struct WallsOptions {
  enum class Method { kPcl, kCgal, kHistogram } method = Method::kPcl;
  double normal_angle = 30;         // deg: candidates' normals within this of horizontal
  double inlier_normal_angle = 35;  // deg
  double distance = 0.03;           // m: inlier distance
  double angle = 3;                 // deg: how far from vertical a wall may be
  int iterations = 300;             // pcl: RANSAC iterations per plane
  int max_planes = 40;              // candidate planes before validation
  int min_points = 40;              // smaller candidate planes end the search
  double cgal_probability = 0.05;
  double cgal_normal_angle = 15;  // deg
  double cgal_cluster = 0.12;     // m
  int cgal_min_points = 150;
  int cgal_seed = 1;                          // Efficient RANSAC's random draws start from this
  double piece_gap = 0.3;                     // m: farther apart along a plane = separate pieces
  double merge_angle = 5;                     // deg
  double merge_distance = 0.08;               // m
  double merge_gap = 1.5;                     // m: a gap below this (a door) keeps one wall
  double behind_min = 0.3, behind_max = 1.0;  // m: the furniture-front test's band
  double behind_share = 0.15;
  double min_height = 0.6;       // share of the room height a wall spans
  double edge_min_height = 0.4;  // the same on the footprint's edge
  double min_length = 0.6;       // m
  double id_distance = 0.3;      // m: a wall keeps an earlier one's id this close (wall_ids.h)
  double id_angle = 10;          // deg
  double id_overlap = 0.5;       // share of the shorter one
};

// A merged vertical piece that failed validation, with the reason: what a
// technician looks at when a wall is missing.
struct RejectedWall {
  Segment piece;
  std::string reason;
};

struct WallsOut {
  static constexpr const char* kStage = "walls";
  std::vector<Segment> walls;  // ordered around the room; ids kept across runs (wall_ids.h)
  size_t candidates = 0;       // pieces before merging
  std::vector<RejectedWall> rejected;
  std::vector<WallHint> known;       // every wall id given so far, where it was (scan frame)
  std::vector<WallHint> hints_used;  // the inputs' wall hints this run was given
};

StageDef walls_stage();

}  // namespace holo
