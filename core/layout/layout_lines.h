// The candidate lines a room outline may run along, in the floor plane (x, z
// of the aligned frame): the walls the 3D detection validated, lines where the
// scan's vertical surfaces pile up when seen from above (walls seen only above
// furniture, or only in pieces), and the footprint's edges (where nothing was
// seen beyond: the stand-ins for walls never seen). Regularized to the room's
// dominant directions and merged when collinear; each carries where along it
// vertical surfaces were seen, with gaps up to a door's width filled.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "polygon2d.h"

namespace holo {

// The share of [ta, tb] that samples `f` (every `step` from t0) mark.
double share_marked(const std::vector<uint8_t>& f, double t0, double step, double ta, double tb);

// A point of a vertical surface seen from above.
struct WallPoint {
  V2 p;      // floor-plane position
  V2 n;      // unit normal in the floor plane
  double h;  // height above the floor, m
};

struct LayoutLine {
  // kWallEnd: across a seen wall where it stops being seen (a corner may be there).
  enum class Source { kWall, kEvidence, kFootprint, kWallEnd };
  V2 point{0, 0}, dir{1, 0};  // a point on it and its unit direction
  Source source = Source::kFootprint;
  std::string wall;       // the detected wall it comes from ("" for others)
  double support = 0;     // m along it that the scan saw
  bool excluded = false;  // along a wall the user excluded: its evidence is not counted
  // Samples every `step` m from t0 (t = (q - point) . dir): a vertical surface
  // seen there (any height, and near the ceiling), door-width gaps filled.
  double t0 = 0, step = 0.05;
  std::vector<uint8_t> seen, high;
  // The side it was seen from: the unit normal its points' normals mostly
  // face (HoloLens meshes face the sensor), or zero when seen from both sides
  // or too little to tell.
  V2 front{0, 0};
  double top = 0;  // m above the floor: the highest point seen on it
  // m above the floor: the height LineOptions::tall_share of its points lie
  // under (a parapet with a few strays above it is still low).
  double tall = 0;

  V2 normal() const { return V2(-dir.y(), dir.x()); }
  double offset_of(const V2& q) const { return (q - point).dot(normal()); }
  bool seen_from_one_side() const { return front.squaredNorm() > 0; }
  // Whether it was seen at q's position along it (door-width gaps filled).
  bool seen_at(const V2& q) const;
  double t_of(const V2& q) const { return (q - point).dot(dir); }
  // Share of [ta, tb] seen (high: seen near the ceiling).
  double seen_share(double ta, double tb, bool high_only = false) const {
    return share_marked(high_only ? high : seen, t0, step, ta, tb);
  }
  // Where it was first and last seen (t); false when nowhere.
  bool seen_ends(double& ta, double& tb) const;
};

// Fills the runs of zeros up to max_gap samples long between two ones (a
// door's gap in a wall seen on both sides of it).
void fill_gaps(std::vector<uint8_t>& seen, size_t max_gap);

struct LineOptions {
  double snap_angle = 1.0;     // deg: detected walls this close to a dominant direction snap to it
  double snap_offset = 0.08;   // m: ...or whose end moves no more than this when turned onto it
  double footprint_snap = 12;  // deg: footprint edges this close snap
  double merge_angle = 2;      // deg: lines this close in angle and...
  double merge_distance = 0.08;   // m: ...offset are one line
  double evidence_points = 8;     // points a line from the vertical surfaces needs...
  double evidence_support = 0.6;  // ...over at least this length, m
  double near = 0.06;             // m: a vertical point this close to a line is on it
  double max_gap = 1.2;           // m: a gap up to this wide (a door) continues the wall
  double high_from = 2.3;         // m above the floor: points this high are near the ceiling
  // The finer rules (layout.* parameters of the same names, advanced):
  double measure_angle = 20;         // deg: a point's normal within this of a line's sees it
  int front_points = 8;              // a line seen from one side needs this many points...
  double front_agreement = 0.6;      // ...(one way - the other) / all at least this: 4 in 5
  double wall_end_support = 1.0;     // m: a wall seen over this gets lines across its ends
  double same_angle = 8;             // deg: a line this close in direction...
  double same_distance = 0.2;        // m: ...and offset to one on offer is that line
  double direction_share = 0.15;     // a direction this share of the strongest's weight is one
  double direction_smooth = 3;       // deg: the directions' histogram is smoothed over +-this
  double direction_refine = 5;       // deg: a direction is the mean of the angles this close
  double direction_clear = 8;        // deg: the next direction is at least this far away
  double direction_perp = 5;         // deg: the main direction's perpendicular is there within this
  double evidence_bin = 0.02;        // m: the vertical points' offset histogram's bins
  double evidence_angle = 25;        // deg: a point's normal within this of the direction's counts
  double support_bin = 0.1;          // m: a line's support is counted in bins this long
  double echo_distance = 0.12;       // m: a weaker line this close to a stronger is its echo
  int evidence_max_lines = 12;       // lines of the vertical surfaces per direction, at most
  double footprint_simplify = 0.1;   // m: the footprint's outline is simplified by this first
  double footprint_min_edge = 0.5;   // m: shorter footprint edges give no line
  double footprint_free_edge = 1.5;  // m: an edge off every direction gives one this long
  double main_angle = 5;             // deg: a direction this close to the main or its
                                     // perpendicular is one of the room's two
  double extend_support = 1.0;       // m: a wall seen over this widens the room's extent...
  double band_angle = 25.84;         // deg: ...along a band its direction is within this of
  double band_step = 0.05;           // m: a band end that moves less gets no side of its own
  double extent_trim = 0.005;        // the room's extent leaves this share out at each end
  double tall_share = 0.9;           // a line's height (LayoutLine::tall) is this share's
};

// Dominant directions (unit, angle mod 180 deg) from wall directions weighted by
// length, else from the vertical points' normals; the strongest's perpendicular
// is added when missing (rooms are mostly rectangular).
std::vector<V2> dominant_directions(const std::vector<std::pair<V2, double>>& weighted_dirs,
                                    const std::vector<WallPoint>& pts, const LineOptions& o = {});

// Lines where vertical points pile up, for each dominant direction.
std::vector<LayoutLine> evidence_lines(const std::vector<WallPoint>& pts,
                                       const std::vector<V2>& directions, const LineOptions& o);

// Where the scan saw the room along one dominant direction: the offsets
// (q . normal) between which all but a small share of its surfaces near the
// floor lie.
struct ExtentBand {
  V2 normal;
  double lo = 0, hi = 0;
  bool main = true;  // along the room's main direction or its perpendicular
  bool holds(const V2& q) const { return q.dot(normal) >= lo && q.dot(normal) <= hi; }
};

// Per dominant direction, the band holding all but `share` (at each end) of
// `low`: the points of the surfaces from just under the floor to 2 m above
// it (floor, furniture, the foot of the walls; not what was seen over them).
std::vector<ExtentBand> room_extent(const std::vector<V2>& low, const std::vector<V2>& directions,
                                    double share = 0.005, const LineOptions& o = {});

// Widens each band to the ends of where the room's walls were seen (lines
// seen from one side, from the wearer's when there is a viewpoint, higher
// than the eyes, over a metre): a wall seen past the surfaces near the floor
// is still the room's. A band's end that moves gets a line of its own.
// `eye_height` (layout.eye_height): above a standing wearer's eyes a wall
// could not be looked over, and is no furniture.
void extend_to_walls(std::vector<ExtentBand>& extent, const std::vector<V2>& directions,
                     std::vector<LayoutLine>& lines, const std::optional<V2>& viewpoint,
                     double eye_height, const LineOptions& o = {});

// The footprint's edges longer than 0.5 m, snapped to a dominant direction
// when close; and a side at each end of each extent band (where a side never
// seen would be drawn; without bands, at the footprint's far extent).
std::vector<LayoutLine> footprint_lines(const Ring& footprint, const std::vector<V2>& directions,
                                        const LineOptions& o,
                                        const std::vector<ExtentBand>& extent = {});

// Snaps detected walls that are nearly along a dominant direction; merges
// collinear lines (a detected wall over evidence over the footprint); then
// measures where each line was seen, over [tmin, tmax] around the room; adds
// a line across each wall at both ends of where it was seen.
std::vector<LayoutLine> regularize(std::vector<LayoutLine> lines, const std::vector<V2>& directions,
                                   const std::vector<WallPoint>& pts, const LineOptions& o);

}  // namespace holo
