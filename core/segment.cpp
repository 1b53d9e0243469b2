#include "segment.h"

namespace holo {

void SegmentLabels::add(const Segment& s) {
  const int32_t label = int32_t(ids.size());
  ids.push_back(s.id);
  for (uint32_t i : s.inliers) of_point[i] = label;
}

const std::string& SegmentLabels::id_of(size_t point) const {
  static const std::string none;
  return labelled(point) ? ids[size_t(of_point[point])] : none;
}

}  // namespace holo
