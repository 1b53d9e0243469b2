#include "ids.h"

#include <charconv>

namespace holo {
namespace {

struct Prefix {
  IdKind kind;
  std::string_view text;
};

// The one table of names (floor and ceiling are whole ids, not prefixes).
constexpr Prefix kPrefixes[] = {
    {IdKind::kWall, "wall-"}, {IdKind::kGap, "gap-"},       {IdKind::kEdit, "edit-"},
    {IdKind::kDoor, "door-"}, {IdKind::kWindow, "window-"}, {IdKind::kObject, "object-"},
    {IdKind::kRoom, "room-"},
};

}  // namespace

std::string make_id(IdKind kind, size_t number) {
  if (kind == IdKind::kFloor) return "floor";
  if (kind == IdKind::kCeiling) return "ceiling";
  for (const Prefix& p : kPrefixes)
    if (p.kind == kind) return std::string(p.text) + std::to_string(number);
  return "segment-" + std::to_string(number);
}

IdKind id_kind(std::string_view id) {
  if (id == "floor") return IdKind::kFloor;
  if (id == "ceiling") return IdKind::kCeiling;
  for (const Prefix& p : kPrefixes)
    if (id.starts_with(p.text)) return p.kind;
  return IdKind::kOther;
}

int id_number(std::string_view id) {
  const size_t dash = id.rfind('-');
  if (dash == std::string_view::npos) return 0;
  int n = 0;
  const auto [end, ec] = std::from_chars(id.data() + dash + 1, id.data() + id.size(), n);
  return ec == std::errc() && end == id.data() + id.size() ? n : 0;
}

}  // namespace holo
