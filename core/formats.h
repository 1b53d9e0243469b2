// Every file format holorecon reads or writes, in one table: the importer, the
// exporter, the command-line help and the editor's file browser all read it.
#pragma once

#include <string>
#include <vector>

namespace holo {

struct FileFormat {
  std::string ext;        // without the dot: "obj"
  std::string what;       // "Device Portal OBJ"
  bool scan = false;      // read as a scan
  bool model = false;     // written by export
  bool plan = false;      // a floor plan written by export
  bool building = false;  // a building model written by export (IFC)
};

const std::vector<FileFormat>& file_formats();
// The lower-case extension without the dot ("obj" for "room.OBJ"); "" for none.
std::string extension_of(const std::string& path);
bool is_scan_file(const std::string& path);
bool is_model_file(const std::string& path);
bool is_plan_file(const std::string& path);
bool is_building_file(const std::string& path);
// ".obj, .room, .ply or .pcd" (scans) or ".obj, .ply, .stl or .glb" (models).
std::string formats_list(bool scans);
std::string plan_formats_list();      // ".svg, .pdf or .dxf"
std::string building_formats_list();  // ".ifc"

}  // namespace holo
