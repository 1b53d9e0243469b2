// Where labels go so that none covers another: the plan view's and the 3D
// view's wall labels (pixels), the floor plan's dimensions (page mm). Written
// by hand: a greedy placement of a few dozen boxes, nothing a library here
// offers (CGAL has no label placement; a solver would be overkill).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace holo {

struct LabelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const LabelBox& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

struct LabelWish {
  Eigen::Vector2d at{0, 0};    // where its centre should be
  Eigen::Vector2d size{0, 0};  // width, height
  Eigen::Vector2d away{0, 0};  // unit: the way it may move off `at` (and back); zero: it may not
  double priority = 0;         // the larger, the sooner it takes its place
};

// Each label, most important first (ties: in the order given), at its place
// or moved along `away`, one way then the other, by a half, one, ... up to
// `tries` times its own extent that way, where it overlaps no label placed before and no
// obstacle (a corner handle). None: no room; the caller drops it (and shows
// it on hover).
std::vector<std::optional<LabelBox>> place_labels(const std::vector<LabelWish>& wishes,
                                                  const std::vector<LabelBox>& obstacles,
                                                  int tries = 2);

// A box of `size` centred at `at`.
LabelBox box_at(const Eigen::Vector2d& at, const Eigen::Vector2d& size);

}  // namespace holo
