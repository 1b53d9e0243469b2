#include "import.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "file_buffer.h"
#include "formats.h"

namespace holo {

Scan load_scan(const std::string& path) {
  const std::string ext = extension_of(path);
  if (!is_scan_file(path))
    throw InputError(path, "",
                     "unknown scan format '." + ext + "' (expected " + formats_list(true) + ")");
  const FileBuffer file(path);
  const std::string_view bytes = file.bytes();
  if (ext == "ply") return parse_ply(bytes, path);
  if (ext == "pcd") return parse_pcd(bytes, path);
  Scan scan;
  scan.path = path;
  scan.format = ext;
  scan.mesh =
      ext == "obj" ? parse_obj(bytes, path, &scan.offset) : parse_room(bytes, path, &scan.offset);
  return scan;
}

}  // namespace holo
