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

std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a directory, not a scan file");
  // A FIFO or a device would block or never end (a session naming /dev/zero).
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "", "is not a regular file");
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
