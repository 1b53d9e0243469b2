#include "session.h"

#include <filesystem>

#include "edit_journal.h"
#include "layout/layout_edits.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <set>

#include "content_hash.h"
#include "decisions.h"
#include "error.h"
#include "import/import.h"
#include "io/json_file.h"
#include "io/read_file.h"
#include "params_json.h"
#include "stages/scan_frame_json.h"

namespace holo::panels {

using nlohmann::json;

std::string file_hash(const std::string& path) {
  std::string bytes;
  try {
    bytes = read_file_bytes(path);
  } catch (const Error&) {
    return "";
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(Fnv64().bytes(bytes).value()));
  return buf;
}

namespace {

const ObjectHint* hint_for(const std::string& id, const std::vector<ObjectHint>& hints) {
  for (const ObjectHint& h : hints)
    if (h.id == id) return &h;
  return nullptr;
}

}  // namespace

namespace {

// Every object known: found now, else as the session was opened; each with
// its centre and box (so a fresh run, which numbers objects anew, gives the
// ids and decisions to the same objects) and its decision where one was made.
json session_objects(const EditorState& s, const FoundIds& found) {
  json objects = json::array();
  std::set<std::string> listed;
  auto add = [&](const std::string& id, const ObjectHint* h) {
    if (!listed.insert(id).second) return;
    json e = {{"id", id}};
    if (const auto d = s.decisions.find(id); d != s.decisions.end())
      e["decision"] = decision_name(d->second);
    if (h) {
      e["centroid"] = vec_json(h->centroid);
      e["bbox_min"] = vec_json(h->bbox_min);
      e["bbox_max"] = vec_json(h->bbox_max);
    }
    objects.push_back(e);
  };
  for (const ObjectHint& h : found.objects) add(h.id, &h);
  for (const auto& [id, d] : s.decisions) add(id, hint_for(id, s.objects));
  for (const ObjectHint& h : s.objects) add(h.id, &h);
  return objects;
}

// A session's parts but its outline edits.
json session_object(const EditorState& s, const std::string& scan_hash, const FoundIds& found) {
  const json objects = session_objects(s, found);
  json j = {{"holorecon_session", 1},
            {"scan", s.scan_path},
            {"scan_hash", scan_hash},
            {"params", changed_params_json(s.params)},
            {"exclude", std::vector<std::string>(s.excluded.begin(), s.excluded.end())},
            {"hidden", std::vector<std::string>(s.hidden.begin(), s.hidden.end())},
            {"solo", s.solo},
            {"objects", objects},
            {"walls", wall_hints_json(found.walls.empty() ? s.walls : found.walls)},
            {"stage", Pipeline::stage_id(s.stage)}};
  j["camera"] = {{"view", view_name(s.view)},
                 {"cutaway", s.cutaway},
                 {"cutaway_height", s.cutaway_height},
                 {"plan", s.plan}};
  if (s.pose.set)
    j["camera"]["pose"] = {{"yaw", s.pose.yaw},
                           {"pitch", s.pose.pitch},
                           {"distance", s.pose.distance},
                           {"target", {s.pose.target[0], s.pose.target[1], s.pose.target[2]}}};
  j["display"] = {{"flat", s.flat},
                  {"wireframe", s.wireframe},
                  {"colour", colour_name(s.colour)},
                  {"point_size", s.point_size},
                  {"dimensions", s.dimensions}};
  return j;
}

}  // namespace

std::string session_json(const EditorState& s, const std::string& scan_hash,
                         const FoundIds& found) {
  json j = session_object(s, scan_hash, found);
  // As a layout file has them: `holorecon run --layout SESSION` applies them too.
  j["layout_edits"] = json::parse(layout_edits_json(s.layout_edits.to_vector()))["layout_edits"];
  return j.dump(2) + "\n";
}

std::string autosave_json(const EditorState& s, const std::string& scan_hash, const FoundIds& found,
                          const std::string& journal, size_t count) {
  json j = session_object(s, scan_hash, found);
  j["layout_edits_journal"] = {{"file", journal}, {"count", count}};
  return j.dump(2) + "\n";
}

namespace {

// A number of the view within [lo, hi] (the editor's own ranges: a session
// from elsewhere cannot hand the renderer an infinite point size).
float view_number(const json& j, const char* key, float fallback, float lo, float hi,
                  const std::string& path, const std::string& part) {
  const double v = j.value(key, double(fallback));
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError(path, part + "." + key,
                     "expected " + std::to_string(int(lo)) + " .. " + std::to_string(int(hi)));
  return float(v);
}

// The camera's pose: angles in radians, the distance and target in metres,
// within what the camera itself allows (a session from elsewhere).
void read_pose(const json& j, CameraPose& pose, const std::string& path) {
  if (!j.is_object()) throw InputError(path, "camera.pose", "expected an object");
  pose.yaw = view_number(j, "yaw", 0, -4, 4, path, "camera.pose");
  pose.pitch = view_number(j, "pitch", 0, -2, 2, path, "camera.pose");
  pose.distance = view_number(j, "distance", 6, 0.05f, 10000, path, "camera.pose");
  const json t = j.value("target", json::array({0, 0, 0}));
  if (!t.is_array() || t.size() != 3)
    throw InputError(path, "camera.pose.target", "expected [x, y, z]");
  for (int k = 0; k < 3; ++k) {
    if (!t[size_t(k)].is_number() || !std::isfinite(t[size_t(k)].get<double>()) ||
        std::abs(t[size_t(k)].get<double>()) > 1e6)
      throw InputError(path, "camera.pose.target", "expected [x, y, z] within 1e6 m");
    pose.target[k] = t[size_t(k)].get<float>();
  }
  pose.set = true;
}

void read_view(const json& j, EditorState& s, const std::string& path) {
  if (j.contains("display")) {
    s.flat = j["display"].value("flat", true);
    s.wireframe = j["display"].value("wireframe", false);
    s.colour = parse_colour(j["display"].value("colour", "segment"));
    s.point_size = view_number(j["display"], "point_size", 2.0f, 1, 20, path, "display");
    s.dimensions = j["display"].value("dimensions", false);
  }
  if (j.contains("camera")) {
    s.view = parse_view(j["camera"].value("view", "iso"));
    s.cutaway = j["camera"].value("cutaway", true);
    // m above the floor: no room is taller than 100 m
    s.cutaway_height = view_number(j["camera"], "cutaway_height", 2.0f, 0, 100, path, "camera");
    s.plan = j["camera"].value("plan", false);
    if (j["camera"].contains("pose")) read_pose(j["camera"]["pose"], s.pose, path);
  }
}

}  // namespace

EditorState parse_session(const std::string& path, std::vector<std::string>& warnings) {
  json j = read_json_object(path);
  EditorState s;
  try {
    // A relative scan path (a session written by hand, or moved with its
    // scan) is relative to the session's folder, not to where the editor runs.
    s.scan_path = j.value("scan", "");
    if (!s.scan_path.empty() && std::filesystem::path(s.scan_path).is_relative())
      s.scan_path =
          (std::filesystem::absolute(path).parent_path() / s.scan_path).lexically_normal().string();
    if (j.contains("params")) read_params_json(j["params"], path, s.params);
    for (const auto& e : j.value("exclude", json::array())) s.excluded.insert(e.get<std::string>());
    for (const auto& e : j.value("hidden", json::array())) s.hidden.insert(e.get<std::string>());
    s.solo = j.value("solo", "");
    const std::string hash = j.value("scan_hash", "");
    const bool same_scan = hash.empty() || hash == file_hash(s.scan_path);
    if (!same_scan)
      warnings.push_back(s.scan_path + " changed on disk since the session was saved: its " +
                         "object decisions were not applied");
    if (same_scan && j.contains("objects")) {
      ObjectDecisions od = parse_object_decisions(j["objects"], path);
      s.decisions = std::move(od.decisions);
      s.objects = std::move(od.hints);
    }
    if (same_scan && j.contains("walls")) s.walls = parse_wall_hints(j["walls"], path);
    if (j.contains("layout_edits"))
      s.layout_edits = parse_layout_edits(json{{"layout_edits", j["layout_edits"]}}.dump(), path);
    if (j.contains("stage")) s.stage = Pipeline::stage_index(j["stage"].get<std::string>());
    read_view(j, s, path);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path, "", e.what());
  }
  return s;
}

EditorState parse_autosave(const std::string& path, std::vector<std::string>& warnings) {
  EditorState s = parse_session(path, warnings);
  const json j = read_json_object(path);
  if (!j.contains("layout_edits_journal")) return s;
  const json& jr = j["layout_edits_journal"];
  const std::string file = jr.is_object() ? jr.value("file", "") : "";
  const json count = jr.is_object() ? jr.value("count", json()) : json();
  // Only a file beside the autosave: a name, not a path to elsewhere.
  if (file.empty() || file.find('/') != std::string::npos || file == "." || file == ".." ||
      !count.is_number_unsigned())
    throw InputError(path, "layout_edits_journal", "expected {\"file\": NAME, \"count\": N}");
  const auto folder = std::filesystem::absolute(path).parent_path();
  s.layout_edits = read_edit_journal((folder / file).string(), count.get<size_t>());
  return s;
}

}  // namespace holo::panels
