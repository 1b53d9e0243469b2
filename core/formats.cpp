#include "formats.h"

#include <algorithm>
#include <filesystem>

namespace holo {

const std::vector<FileFormat>& file_formats() {
  static const std::vector<FileFormat> f = {
      {"obj", "OBJ (HoloLens Device Portal; export with .mtl)", true, true},
      {"room", "HoloToolkit / MRTK .room", true, false},
      {"ply", "PLY mesh or point cloud", true, true},
      {"pcd", "PCL point cloud", true, false},
      {"stl", "STL (binary)", false, true},
      {"glb", "glTF 2.0 binary", false, true},
      {"svg", "floor plan (SVG)", false, false, true},
      {"pdf", "floor plan (PDF)", false, false, true},
      {"dxf", "floor plan (DXF, metres)", false, false, true},
      {"ifc", "building model (IFC4, STEP)", false, false, false, true},
  };
  return f;
}

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

namespace {
bool has(const std::string& path, bool FileFormat::*kind) {
  const std::string ext = extension_of(path);
  for (const auto& f : file_formats())
    if (f.ext == ext && f.*kind) return true;
  return false;
}

std::string listed(bool FileFormat::*kind) {
  std::vector<std::string> exts;
  for (const auto& f : file_formats())
    if (f.*kind) exts.push_back("." + f.ext);
  std::string s;
  for (size_t i = 0; i < exts.size(); ++i)
    s += (i == 0 ? "" : i + 1 == exts.size() ? " or " : ", ") + exts[i];
  return s;
}
}  // namespace

bool is_scan_file(const std::string& path) {
  return has(path, &FileFormat::scan);
}
bool is_model_file(const std::string& path) {
  return has(path, &FileFormat::model);
}
bool is_plan_file(const std::string& path) {
  return has(path, &FileFormat::plan);
}
bool is_building_file(const std::string& path) {
  return has(path, &FileFormat::building);
}

std::string formats_list(bool scans) {
  return listed(scans ? &FileFormat::scan : &FileFormat::model);
}
std::string plan_formats_list() {
  return listed(&FileFormat::plan);
}
std::string building_formats_list() {
  return listed(&FileFormat::building);
}

}  // namespace holo
