#include "label_layout.h"

#include <algorithm>
#include <numeric>

namespace holo {

LabelBox box_at(const Eigen::Vector2d& at, const Eigen::Vector2d& size) {
  return {at.x() - size.x() / 2, at.y() - size.y() / 2, at.x() + size.x() / 2,
          at.y() + size.y() / 2};
}

std::vector<std::optional<LabelBox>> place_labels(const std::vector<LabelWish>& wishes,
                                                  const std::vector<LabelBox>& obstacles,
                                                  int tries) {
  std::vector<size_t> order(wishes.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return wishes[a].priority > wishes[b].priority; });
  std::vector<std::optional<LabelBox>> out(wishes.size());
  std::vector<LabelBox> taken = obstacles;
  for (size_t i : order) {
    const LabelWish& w = wishes[i];
    // The box's extent along `away`; it moves by halves of it.
    const double extent = std::abs(w.away.x()) * w.size.x() + std::abs(w.away.y()) * w.size.y();
    std::vector<Eigen::Vector2d> places = {w.at};
    if (w.away.squaredNorm() > 0)
      for (int k = 1; k <= 2 * tries; ++k)
        for (double side : {1.0, -1.0}) places.push_back(w.at + side * k * extent / 2 * w.away);
    for (const Eigen::Vector2d& p : places) {
      const LabelBox b = box_at(p, w.size);
      if (std::none_of(taken.begin(), taken.end(),
                       [&](const LabelBox& t) { return t.overlaps(b); })) {
        out[i] = b;
        taken.push_back(b);
        break;
      }
    }
  }
  return out;
}

}  // namespace holo
