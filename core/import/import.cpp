#include "import.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "error.h"

namespace holo {

std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a directory, not a scan file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string bytes(size > 0 ? static_cast<size_t>(size) : 0, '\0');
  if (size > 0 && !in.read(bytes.data(), size)) throw InputError(path, "", "read failed");
  return bytes;
}

Scan load_scan(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply" || ext == ".pcd") {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file");
    if (std::filesystem::file_size(path, ec) == 0) throw InputError(path, "", "empty file");
    return load_with_pcl(path, ext.substr(1));
  }
  Scan scan;
  scan.path = path;
  const std::string bytes = read_file_bytes(path);
  if (ext == ".obj") {
    scan.format = "obj";
    scan.mesh = parse_obj(bytes, path);
  } else if (ext == ".room") {
    scan.format = "room";
    scan.mesh = parse_room(bytes, path);
  } else {
    throw InputError(path, "",
                     "unknown scan format '" + ext + "' (expected .obj, .room, .ply, .pcd)");
  }
  return scan;
}

}  // namespace holo
