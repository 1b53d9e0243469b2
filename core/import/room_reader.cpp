// Reader for HoloToolkit / MRTK ".room" files (see ../shared/docs/room_format.md):
// a bare concatenation of little-endian mesh records
//   int32 vertexCount, int32 indexCount, vertexCount * 3 float32, indexCount int32.
// No library reads this format, so it is parsed here.
#include <cmath>
#include <cstring>

#include "error.h"
#include "import.h"

namespace holo {
namespace {

template <typename T>
T read_le(const char* p) {
  // x86 and ARM hosts are little-endian, as is the file; memcpy avoids alignment traps.
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

}  // namespace

Mesh parse_room(std::string_view bytes, const std::string& path, Vec3d* offset) {
  auto fail = [&](size_t offset, const std::string& what) -> void {
    throw InputError(path, "byte " + std::to_string(offset), what);
  };
  if (bytes.empty()) throw InputError(path, "", "empty file");
  if (bytes.size() < 8) fail(0, "file too short for a .room mesh record (needs 8 bytes)");

  Mesh mesh;
  Recentre recentre;
  size_t pos = 0;
  const size_t size = bytes.size();
  while (size - pos >= 8) {  // the original readers ignore 1-7 trailing bytes
    const size_t record = pos;
    const int32_t nv = read_le<int32_t>(bytes.data() + pos);
    const int32_t ni = read_le<int32_t>(bytes.data() + pos + 4);
    const size_t rec_no = mesh.group_names.size() + 1;
    const std::string rec = "mesh record " + std::to_string(rec_no);
    if (nv < 0 || ni < 0)
      fail(record, rec + ": negative vertex or index count (not a .room file?)");
    if (ni % 3 != 0)
      fail(record, rec + ": index count " + std::to_string(ni) + " is not a multiple of 3");
    const size_t need = 8 + 12 * size_t(nv) + 4 * size_t(ni);
    if (need > size - pos)
      fail(record, rec + " needs " + std::to_string(need) + " bytes but only " +
                       std::to_string(size - pos) + " remain (truncated file?)");
    pos += 8;
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    for (int32_t i = 0; i < nv; ++i, pos += 12) {
      float x = read_le<float>(bytes.data() + pos);
      float y = read_le<float>(bytes.data() + pos + 4);
      float z = read_le<float>(bytes.data() + pos + 8);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        fail(pos, rec + ": vertex " + std::to_string(i) + " is NaN or infinite");
      // Unity is left-handed; mirror z to get the right-handed frame used everywhere else.
      mesh.vertices.emplace_back(recentre(Vec3d(x, y, -z)).cast<float>());
    }
    const uint32_t group = static_cast<uint32_t>(mesh.group_names.size());
    mesh.group_names.push_back("mesh-" + std::to_string(rec_no));
    for (int32_t t = 0; t < ni / 3; ++t, pos += 12) {
      uint32_t idx[3];
      for (int k = 0; k < 3; ++k) {
        int32_t v = read_le<int32_t>(bytes.data() + pos + 4 * k);
        if (v < 0 || v >= nv)
          fail(pos + 4 * k, rec + ": index " + std::to_string(v) + " out of range (" +
                                std::to_string(nv) + " vertices)");
        idx[k] = base + static_cast<uint32_t>(v);
      }
      // The mirror flips orientation: swap two corners to keep the winding.
      mesh.triangles.push_back({idx[0], idx[2], idx[1]});
      mesh.triangle_group.push_back(group);
    }
  }
  if (mesh.triangles.empty()) throw InputError(path, "", "no triangles in file");
  if (offset) *offset = recentre.offset;
  return mesh;
}

}  // namespace holo
