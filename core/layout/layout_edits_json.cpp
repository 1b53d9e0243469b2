#include <cmath>
#include <nlohmann/json.hpp>

#include "error.h"
#include "io/json_file.h"
#include "io/read_file.h"
#include "layout_edits.h"

namespace holo {
namespace {

using json = nlohmann::json;

struct OpName {
  LayoutEdit::Op op;
  const char* name;
};
constexpr OpName kOps[] = {
    {LayoutEdit::Op::kMoveCorner, "move_corner"},
    {LayoutEdit::Op::kInsertCorner, "insert_corner"},
    {LayoutEdit::Op::kDeleteCorner, "delete_corner"},
    {LayoutEdit::Op::kMoveWall, "move_wall"},
    {LayoutEdit::Op::kDeleteWall, "delete_wall"},
    {LayoutEdit::Op::kAddOpening, "add_opening"},
    {LayoutEdit::Op::kRemoveOpening, "remove_opening"},
    {LayoutEdit::Op::kDrawWall, "draw_wall"},
    {LayoutEdit::Op::kEditOpening, "edit_opening"},
    {LayoutEdit::Op::kSetWallLength, "set_wall_length"},
};

Eigen::Vector2d point(const json& e, const char* key, const std::string& path,
                      const std::string& where) {
  if (!e.contains(key) || !e[key].is_array() || e[key].size() != 2 || !e[key][0].is_number() ||
      !e[key][1].is_number())
    throw InputError(path, where, std::string("'") + key + "' must be [x, z] in metres");
  const Eigen::Vector2d p(e[key][0].get<double>(), e[key][1].get<double>());
  if (!p.allFinite()) throw InputError(path, where, std::string("'") + key + "' is not finite");
  return p;
}

double number(const json& e, const char* key, double fallback, double lo, double hi,
              const std::string& path, const std::string& where) {
  if (!e.contains(key)) return fallback;
  if (!e[key].is_number()) throw InputError(path, where, std::string("'") + key + "' is a number");
  const double v = e[key].get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError(path, where,
                     std::string("'") + key + "' must be within " + std::to_string(lo) + " .. " +
                         std::to_string(hi));
  return v;
}

LayoutEdit parse_edit(const json& e, const std::string& path, const std::string& where) {
  if (!e.is_object() || !e.contains("op") || !e["op"].is_string())
    throw InputError(path, where, "an edit is an object with an \"op\"");
  LayoutEdit ed;
  const std::string op = e["op"].get<std::string>();
  bool known = false;
  for (const auto& o : kOps)
    if (op == o.name) ed.op = o.op, known = true;
  if (!known) throw InputError(path, where, "unknown op '" + op + "'");
  using Op = LayoutEdit::Op;
  if (ed.op == Op::kRemoveOpening && !e.contains("at")) {
    if (!e.contains("id") || !e["id"].is_string() || e["id"].get<std::string>().empty())
      throw InputError(path, where,
                       "remove_opening needs where the opening is (\"at\") or its \"id\"");
    ed.id = e["id"].get<std::string>();
    return ed;
  }
  ed.at = point(e, "at", path, where);
  if (ed.op == Op::kMoveCorner || ed.op == Op::kDrawWall || ed.op == Op::kEditOpening)
    ed.to = point(e, "to", path, where);
  if (ed.op == Op::kMoveWall) ed.by = number(e, "by", 0, -20, 20, path, where);
  if (ed.op == Op::kSetWallLength) {
    if (!e.contains("length")) throw InputError(path, where, "set_wall_length needs a \"length\"");
    ed.by = number(e, "length", 0, 0.05, 100, path, where);
  }
  if (ed.op == Op::kAddOpening || ed.op == Op::kEditOpening) {
    const std::string kind = e.value("kind", "door");
    if (kind != "door" && kind != "window")
      throw InputError(path, where, "an opening's \"kind\" is door or window");
    ed.door = kind == "door";
    ed.width = number(e, "width", ed.door ? 0.9 : 1.2, 0.1, 10, path, where);
    ed.sill = number(e, "sill", ed.door ? 0.0 : 0.9, 0, 10, path, where);
    ed.head = number(e, "head", ed.door ? 2.1 : 2.1, 0.1, 10, path, where);
    if (ed.head <= ed.sill) throw InputError(path, where, "an opening's head is above its sill");
  }
  return ed;
}

json point_json(const Eigen::Vector2d& p) {
  return json::array({p.x(), p.y()});
}

}  // namespace

const char* layout_edit_name(LayoutEdit::Op op) {
  for (const auto& o : kOps)
    if (o.op == op) return o.name;
  return "?";
}

std::vector<LayoutEdit> parse_layout_edits(const std::string& text, const std::string& path) {
  json j = parse_json(text, path);
  if (!j.is_object()) throw InputError(path, "top level", "expected a JSON object");
  std::vector<LayoutEdit> out;
  if (!j.contains("layout_edits")) return out;
  if (!j["layout_edits"].is_array())
    throw InputError(path, "layout_edits", "expected a list of edits");
  for (size_t i = 0; i < j["layout_edits"].size(); ++i) {
    const std::string where = "layout_edits[" + std::to_string(i) + "]";
    try {
      out.push_back(parse_edit(j["layout_edits"][i], path, where));
    } catch (const json::exception& e) {  // a field of the wrong type ("kind": 3)
      throw InputError(path, where, e.what());
    }
  }
  return out;
}

std::vector<LayoutEdit> load_layout_edits_file(const std::string& path) {
  return parse_layout_edits(read_file_bytes(path), path);
}

namespace {

json edit_json(const LayoutEdit& e) {
  json j = {{"op", layout_edit_name(e.op)}};
  using Op = LayoutEdit::Op;
  if (e.op == Op::kRemoveOpening && !e.id.empty()) {
    j["id"] = e.id;
  } else {
    j["at"] = point_json(e.at);
  }
  if (e.op == Op::kMoveCorner || e.op == Op::kDrawWall || e.op == Op::kEditOpening)
    j["to"] = point_json(e.to);
  if (e.op == Op::kMoveWall) j["by"] = e.by;
  if (e.op == Op::kSetWallLength) j["length"] = e.by;
  if (e.op == Op::kAddOpening || e.op == Op::kEditOpening) {
    j["kind"] = e.door ? "door" : "window";
    j["width"] = e.width;
    j["sill"] = e.sill;
    j["head"] = e.head;
  }
  return j;
}

}  // namespace

std::string layout_edit_json_line(const LayoutEdit& e) {
  return edit_json(e).dump();
}

std::string layout_edits_json(const std::vector<LayoutEdit>& edits) {
  json list = json::array();
  for (const LayoutEdit& e : edits) list.push_back(edit_json(e));
  return json{{"layout_edits", list}}.dump(2) + "\n";
}

}  // namespace holo
