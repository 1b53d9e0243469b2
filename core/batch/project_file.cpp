#include "project_file.h"

#include <cmath>
#include <filesystem>

#include "batch_tasks.h"
#include "error.h"
#include "io/read_file.h"

namespace holo {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kVersion = 1;

json placement_json(const ProjectScan& s) {
  const Vec3d& t = s.placement.translation;
  json j = {{"yaw_deg", s.placement.yaw_deg},
            {"translation", {t.x(), t.y(), t.z()}},
            {"placed", s.placed}};
  if (!s.placed_on.empty()) {
    j["on"] = s.placed_on;
    j["rms_m"] = s.placement_rms;
    j["overlap"] = s.placement_overlap;
  }
  return j;
}

// A scan's path as a project may hold it: relative, inside the folder.
std::string checked_path(const std::string& file, const json& j, size_t i) {
  const std::string where = "scans[" + std::to_string(i) + "].path";
  if (!j.is_string()) throw InputError(file, where, "not a string");
  const fs::path p(j.get<std::string>());
  if (p.empty() || p.is_absolute())
    throw InputError(file, where, "'" + p.string() + "' is not a path relative to the project");
  for (const auto& part : p)
    if (part == "..")
      throw InputError(file, where, "'" + p.string() + "' leaves the project's folder");
  return p.generic_string();
}

double finite(const std::string& file, const std::string& where, const json& j) {
  if (!j.is_number() || !std::isfinite(j.get<double>()))
    throw InputError(file, where, "not a finite number");
  return j.get<double>();
}

ProjectScan parse_scan(const std::string& file, const json& j, size_t i) {
  const std::string at = "scans[" + std::to_string(i) + "]";
  if (!j.is_object()) throw InputError(file, at, "not an object");
  ProjectScan s;
  s.path = checked_path(file, j.value("path", json()), i);
  s.hash = j.value("hash", "");
  s.session = j.value("session", json::object());
  if (!s.session.is_object()) throw InputError(file, at + ".session", "not an object");
  const json pl = j.value("placement", json::object());
  if (!pl.is_object()) throw InputError(file, at + ".placement", "not an object");
  s.placement.yaw_deg = finite(file, at + ".placement.yaw_deg", pl.value("yaw_deg", json(0.0)));
  const json t = pl.value("translation", json::array({0.0, 0.0, 0.0}));
  if (!t.is_array() || t.size() != 3)
    throw InputError(file, at + ".placement.translation", "not three numbers");
  for (int k = 0; k < 3; ++k)
    s.placement.translation[k] = finite(file, at + ".placement.translation", t[size_t(k)]);
  s.placed = pl.value("placed", "recorded");
  s.placed_on = pl.value("on", "");
  s.placement_rms = pl.value("rms_m", 0.0);
  s.placement_overlap = pl.value("overlap", 0.0);
  return s;
}

}  // namespace

std::string project_file(const std::string& dir) {
  return (fs::path(dir) / kProjectFileName).string();
}

Project gather_project(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a folder (a project lies in one)");
  Project p;
  p.dir = dir;
  for (const BatchTask& t : batch_tasks(dir)) {
    ProjectScan s;
    s.path = fs::path(t.scan).lexically_relative(dir).generic_string();
    s.hash = scan_fingerprint(t.scan);
    p.scans.push_back(std::move(s));
  }
  return p;
}

std::vector<BatchTask> project_tasks(const Project& p) {
  std::vector<BatchTask> tasks;
  for (const ProjectScan& s : p.scans)
    tasks.push_back(
        {tasks.size() + 1, (fs::path(p.dir) / s.path).string(), task_name(s.path), s.session});
  return tasks;
}

json project_json(const Project& p) {
  json scans = json::array();
  for (const ProjectScan& s : p.scans)
    scans.push_back({{"path", s.path},
                     {"hash", s.hash},
                     {"session", s.session},
                     {"placement", placement_json(s)}});
  return {{"holorecon_project", kVersion},
          {"placement_convention",
           "each scan's coordinates to the project's: x' = x cos(yaw) + z sin(yaw) + tx, y' = y + "
           "ty, z' = z cos(yaw) - x sin(yaw) + tz (the yaw about +Y first)"},
          {"storey", {{"name", p.storey}, {"elevation_m", p.storey_elevation}}},
          {"scans", scans}};
}

Project parse_project(const std::string& path) {
  json j;
  try {
    j = json::parse(read_file_bytes(path));
  } catch (const json::parse_error& e) {
    throw InputError(path, "", std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("holorecon_project", 0) != kVersion)
    throw InputError(path, "holorecon_project",
                     "not a holorecon project (version " + std::to_string(kVersion) + ")");
  Project p;
  p.dir = fs::path(path).parent_path().string();
  const json storey = j.value("storey", json::object());
  if (storey.is_object()) {
    p.storey = storey.value("name", p.storey);
    p.storey_elevation = finite(path, "storey.elevation_m", storey.value("elevation_m", json(0.0)));
  }
  const json scans = j.value("scans", json());
  if (!scans.is_array()) throw InputError(path, "scans", "not a list");
  for (size_t i = 0; i < scans.size(); ++i) p.scans.push_back(parse_scan(path, scans[i], i));
  return p;
}

}  // namespace holo
