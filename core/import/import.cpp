#include "import.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "byte_cursor.h"
#include "content_hash.h"
#include "error.h"
#include "file_buffer.h"
#include "formats.h"
#include "io/read_file.h"

namespace holo {
namespace {

// An OBJ's first 64 KiB, before the whole file is read: binary data there
// (a file of zeros, an image renamed) is refused without reading 2 GB first.
void check_text_start(const std::string& path) {
  size_t size = 0;
  const int fd = open_regular_file(path, size);
  std::string head(std::min<size_t>(size, 64 << 10), '\0');
  const ssize_t n = ::read(fd, head.data(), head.size());
  ::close(fd);
  if (n <= 0) return;  // the full read says what is wrong
  head.resize(size_t(n));
  size_t line = 1;
  for (const char c : head) {
    if (c == '\n') ++line;
    if (is_binary_byte(static_cast<unsigned char>(c)))
      throw InputError(path, "line " + std::to_string(line),
                       "binary data where text was expected (not an OBJ file?)");
  }
}

}  // namespace

uint64_t content_seed(const Mesh& mesh, const PointCloud& points) {
  Fnv64 h;
  h.words(mesh.vertices.data(), mesh.vertices.size() * sizeof(Vec3));
  h.words(mesh.triangles.data(), mesh.triangles.size() * sizeof(Tri));
  h.words(points.positions.data(), points.positions.size() * sizeof(Vec3));
  return h.value();
}

Scan load_scan(const std::string& path) {
  const std::string ext = extension_of(path);
  if (!is_scan_file(path))
    throw InputError(path, "",
                     "unknown scan format '." + ext + "' (expected " + formats_list(true) + ")");
  Scan scan;
  scan.path = path;
  scan.format = ext;
  if (ext == "obj") {
    check_text_start(path);
    scan.mesh = read_obj(path, &scan.offset);
    return scan;
  }
  const FileBuffer file(path);
  const std::string_view bytes = file.bytes();
  if (ext == "ply") return parse_ply(bytes, path);
  if (ext == "pcd") return parse_pcd(bytes, path);
  scan.mesh = parse_room(bytes, path, &scan.offset);
  return scan;
}

}  // namespace holo
