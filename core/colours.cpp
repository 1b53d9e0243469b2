#include "colours.h"

#include <algorithm>

#include "ids.h"
#include "segment.h"

namespace holo {
namespace {

const Rgb kPalette[] = {{214, 39, 40},   {31, 119, 180},  {44, 160, 44},   {255, 127, 14},
                        {148, 103, 189}, {140, 86, 75},   {227, 119, 194}, {188, 189, 34},
                        {23, 190, 207},  {255, 187, 120}, {152, 223, 138}, {197, 176, 213}};
constexpr size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];

}  // namespace

Rgb id_colour(const std::string& id) {
  const size_t n = size_t(id_number(id));
  switch (id_kind(id)) {
    case IdKind::kFloor:
      return {200, 180, 120};
    case IdKind::kCeiling:
      return {120, 170, 220};
    case IdKind::kWall:
      return kPalette[(std::max<size_t>(n, 1) - 1) % kPaletteSize];
    case IdKind::kGap:
      return kGapColour;
    case IdKind::kDoor:
      return {150, 100, 60};
    case IdKind::kWindow:
      return {160, 210, 235};
    case IdKind::kObject: {
      // A step of 5 through 12 colours visits all of them before repeating;
      // each further round of 12 is darker, then lighter.
      Rgb c = kPalette[(2 + 5 * n) % kPaletteSize];
      const size_t round = (n / kPaletteSize) % 3;
      for (auto& v : c)
        v = round == 1 ? uint8_t(v * 0.6) : round == 2 ? uint8_t(v + (255 - v) * 0.45) : v;
      return c;
    }
    case IdKind::kEdit:
    case IdKind::kRoom:
    case IdKind::kOther:
      break;
  }
  return kNoSegmentColour;
}

std::vector<Rgb> label_colours(const SegmentLabels& labels) {
  std::vector<Rgb> by_label;
  for (const auto& id : labels.ids) by_label.push_back(id_colour(id));
  std::vector<Rgb> out;
  out.reserve(labels.of_point.size());
  for (int32_t l : labels.of_point)
    out.push_back(l == SegmentLabels::kNone ? kNoSegmentColour : by_label[size_t(l)]);
  return out;
}

Rgb height_colour(float t) {
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const float mid = 1 - (2 * t - 1 < 0 ? 1 - 2 * t : 2 * t - 1);
  return {uint8_t(40 + 200 * t), uint8_t(90 + 100 * mid), uint8_t(230 - 190 * t)};
}

}  // namespace holo
