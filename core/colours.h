// The one colour table: a fixed colour per segment and object id, the same in
// the viewport, the panels and the files written.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace holo {

struct SegmentLabels;
using Rgb = std::array<uint8_t, 3>;

constexpr Rgb kNoSegmentColour{150, 150, 150};
// Walls no scan saw (gap-N: the layout's inference).
constexpr Rgb kGapColour{230, 160, 60};
// The plan view's evidence: vertical surfaces seen above the eyes (walls),
// seen only lower (furniture, or a wall behind it), and the floor seen.
constexpr Rgb kPlanSeenHigh{15, 15, 15}, kPlanSeenLow{105, 105, 105}, kPlanFloor{150, 190, 235};

// floor, ceiling, wall-N, gap-N, door-N, window-N, object-N; grey for any other id.
Rgb id_colour(const std::string& id);
// The height colour scale, t from 0 (lowest) to 1 (highest): blue, green, red.
Rgb height_colour(float t);
// Per point, its segment's colour (grey for none).
std::vector<Rgb> label_colours(const SegmentLabels& labels);

}  // namespace holo
