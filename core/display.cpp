#include "display.h"

#include "error.h"

namespace holo {

const char* colour_name(ColourMode c) {
  switch (c) {
    case ColourMode::kNormal:
      return "normal";
    case ColourMode::kHeight:
      return "height";
    default:
      return "segment";
  }
}

ColourMode parse_colour(const std::string& name) {
  for (ColourMode c : {ColourMode::kSegment, ColourMode::kNormal, ColourMode::kHeight})
    if (name == colour_name(c)) return c;
  throw Error("colour is segment, normal or height, not '" + name + "'");
}

const char* view_name(ViewPreset v) {
  switch (v) {
    case ViewPreset::kTop:
      return "top";
    case ViewPreset::kFront:
      return "front";
    case ViewPreset::kSide:
      return "side";
    default:
      return "iso";
  }
}

ViewPreset parse_view(const std::string& name) {
  for (ViewPreset v : {ViewPreset::kIso, ViewPreset::kTop, ViewPreset::kFront, ViewPreset::kSide})
    if (name == view_name(v)) return v;
  throw Error("unknown view '" + name + "' (iso, top, front, side)");
}

}  // namespace holo
