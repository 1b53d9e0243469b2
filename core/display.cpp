#include "display.h"

#include "enum_names.h"

namespace holo {
namespace {
constexpr EnumName<ColourMode> kColours[] = {{ColourMode::kSegment, "segment"},
                                             {ColourMode::kNormal, "normal"},
                                             {ColourMode::kHeight, "height"}};
constexpr EnumName<ViewPreset> kViews[] = {{ViewPreset::kIso, "iso"},
                                           {ViewPreset::kTop, "top"},
                                           {ViewPreset::kFront, "front"},
                                           {ViewPreset::kSide, "side"}};
}  // namespace

const char* colour_name(ColourMode c) {
  return name_in(kColours, c);
}
ColourMode parse_colour(const std::string& name) {
  return parse_in(kColours, name, "colour");
}
const char* view_name(ViewPreset v) {
  return name_in(kViews, v);
}
ViewPreset parse_view(const std::string& name) {
  return parse_in(kViews, name, "view");
}

}  // namespace holo
