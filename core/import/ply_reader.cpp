// PLY reader: ASCII and binary (both byte orders) meshes and point clouds.
//
// Written by hand rather than with PCL's PLYReader because fuzzing found that
// reader aborting on header lines it asserts against (obj_info after '\r',
// vertex list properties) and reading out of bounds on lying counts (issue 13,
// ../shared/repro/ply-*). Here every count in the header is checked against
// the bytes the file really has before anything is allocated, every index
// against the vertex count, and errors name the line or byte. It also keeps
// PCL's I/O library (and the VTK it loads) out of the program.
#include <cmath>
#include <string_view>
#include <vector>

#include "byte_cursor.h"
#include "error.h"
#include "import.h"

namespace holo {
namespace {

struct PlyProperty {
  std::string name;
  ScalarType type;  // the value type (list items for a list)
  bool is_list = false;
  ScalarType count_type;  // lists only
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
  int property_index(std::string_view n) const {
    for (size_t i = 0; i < properties.size(); ++i)
      if (properties[i].name == n) return static_cast<int>(i);
    return -1;
  }
};

enum class PlyFormat { kAscii, kLittleEndian, kBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  size_t body = 0;  // byte offset of the first byte after end_header
};

bool scalar_type(std::string_view n, ScalarType& t) {
  struct Name {
    std::string_view a, b;
    ScalarType type;
  };
  static constexpr Name kNames[] = {
      {"char", "int8", {ScalarType::kSigned, 1}},
      {"uchar", "uint8", {ScalarType::kUnsigned, 1}},
      {"short", "int16", {ScalarType::kSigned, 2}},
      {"ushort", "uint16", {ScalarType::kUnsigned, 2}},
      {"int", "int32", {ScalarType::kSigned, 4}},
      {"uint", "uint32", {ScalarType::kUnsigned, 4}},
      {"float", "float32", {ScalarType::kFloat, 4}},
      {"double", "float64", {ScalarType::kFloat, 8}},
  };
  for (const auto& k : kNames)
    if (n == k.a || n == k.b) {
      t = k.type;
      return true;
    }
  return false;
}

class PlyHeaderParser {
 public:
  PlyHeaderParser(std::string_view bytes, const std::string& path) : lines_(bytes, path, "PLY") {}

  PlyHeader parse() {
    if (lines_.next() != "ply") fail("does not start with 'ply' (not a PLY file?)");
    bool have_format = false;
    while (true) {
      if (lines_.at_end()) fail("no end_header line (truncated or not a PLY file?)");
      const std::vector<std::string_view> w = split_words(lines_.next());
      if (w.empty()) continue;
      if (w[0] == "end_header") break;
      if (w[0] == "comment" || w[0] == "obj_info") continue;
      if (w[0] == "format") {
        format(w);
        have_format = true;
      } else if (w[0] == "element") {
        element(w);
      } else if (w[0] == "property") {
        property(w);
      } else {
        fail("unknown header keyword '" + std::string(w[0].substr(0, 20)) + "'");
      }
    }
    if (!have_format) fail("no format line in the header");
    header_.body = lines_.pos();
    return std::move(header_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { lines_.fail(what); }
  void format(const std::vector<std::string_view>& w) {
    if (w.size() != 3 || w[2] != "1.0") fail("format line must be 'format TYPE 1.0'");
    if (w[1] == "ascii")
      header_.format = PlyFormat::kAscii;
    else if (w[1] == "binary_little_endian")
      header_.format = PlyFormat::kLittleEndian;
    else if (w[1] == "binary_big_endian")
      header_.format = PlyFormat::kBigEndian;
    else
      fail("unknown PLY format '" + std::string(w[1].substr(0, 30)) + "'");
  }
  void element(const std::vector<std::string_view>& w) {
    PlyElement e;
    if (w.size() != 3 || !parse_count(w[2], e.count))
      fail("element line must be 'element NAME COUNT'");
    e.name = std::string(w[1]);
    header_.elements.push_back(std::move(e));
  }
  void property(const std::vector<std::string_view>& w) {
    if (header_.elements.empty()) fail("property before any element");
    PlyProperty p;
    if (w.size() == 5 && w[1] == "list") {
      p.is_list = true;
      if (!scalar_type(w[2], p.count_type) || !scalar_type(w[3], p.type) ||
          p.count_type.kind == ScalarType::kFloat)
        fail("bad list property types '" + std::string(w[2]) + " " + std::string(w[3]) + "'");
      p.name = std::string(w[4]);
    } else if (w.size() == 3) {
      if (!scalar_type(w[1], p.type)) fail("unknown property type '" + std::string(w[1]) + "'");
      p.name = std::string(w[2]);
    } else {
      fail("property line must be 'property TYPE NAME' or 'property list CTYPE TYPE NAME'");
    }
    header_.elements.back().properties.push_back(std::move(p));
  }

  HeaderLines lines_;
  PlyHeader header_;
};

// Reads the body element by element. Values are read as doubles: PLY allows
// any scalar type for any property, and a double holds all of them exactly
// enough for coordinates and (up to 2^53) indices.
class PlyBodyReader {
 public:
  PlyBodyReader(const PlyHeader& h, std::string_view bytes, const std::string& path)
      : h_(h), in_(bytes, path, h.body, h.format == PlyFormat::kAscii), path_(path) {}

  Scan read() {
    check_claimed_sizes();
    const PlyElement* vertex = find("vertex");
    const PlyElement* face = find("face");
    if (!vertex || vertex->count == 0) throw InputError(path_, "", "no points in file");
    if (vertex->count > UINT32_MAX)
      throw InputError(path_, "", "more than 2^32 vertices: split the scan");
    is_mesh_ = face && face->count > 0;
    for (const PlyElement& e : h_.elements) {
      if (&e == vertex)
        read_vertices(e);
      else if (&e == face && is_mesh_)  // PCL writes clouds with an empty face element
        read_faces(e);
      else
        skip_element(e);
    }
    return finish();
  }

 private:
  const PlyElement* find(std::string_view name) const {
    for (const auto& e : h_.elements)
      if (e.name == name) return &e;
    return nullptr;
  }

  // The least bytes one item of `e` can take: binary, its scalars and list
  // counts; ASCII, one digit and one separator per value. A header whose
  // counts need more than the file has is refused before any allocation.
  void check_claimed_sizes() const {
    uint64_t left = in_.left();
    for (const PlyElement& e : h_.elements) {
      uint64_t least = 0;
      for (const auto& p : e.properties)
        least += ascii() ? 2 : p.is_list ? p.count_type.size : p.type.size;
      if (least == 0) continue;
      if (e.count > left / least)
        in_.fail("the header claims " + std::to_string(e.count) + " '" + e.name +
                 "' elements, which need at least " + std::to_string(least) +
                 " bytes each; the file has " + std::to_string(in_.left()) +
                 " bytes after the header (truncated file or bad header?)");
      left -= e.count * least;
    }
  }

  bool ascii() const { return h_.format == PlyFormat::kAscii; }
  double value(ScalarType t) {
    return ascii() ? in_.ascii_number() : in_.binary(t, h_.format == PlyFormat::kBigEndian);
  }
  // A list's item count, checked against what is left of the file.
  uint64_t list_count(const PlyProperty& p) {
    const double c = value(p.count_type);
    const uint64_t least = ascii() ? 2 : p.type.size;
    if (!(c >= 0) || c != std::floor(c) || c > double(in_.left() / least))
      in_.fail("list '" + p.name + "' claims " + std::to_string(c) +
               " items, more than the file holds");
    return static_cast<uint64_t>(c);
  }
  void skip_values(const PlyProperty& p) {
    const uint64_t n = p.is_list ? list_count(p) : 1;
    if (!ascii()) return in_.skip(n * p.type.size);
    for (uint64_t i = 0; i < n; ++i) in_.ascii_number();
  }
  void skip_element(const PlyElement& e) {
    // An element of no properties takes no bytes, whatever count it claims
    // (looping over a claimed 10^16 of them was a fuzzer's timeout).
    if (e.properties.empty()) return;
    for (uint64_t i = 0; i < e.count; ++i)
      for (const auto& p : e.properties) skip_values(p);
  }

  void read_vertices(const PlyElement& e) {
    const int axis[3] = {e.property_index("x"), e.property_index("y"), e.property_index("z")};
    for (int a : axis)
      if (a < 0 || e.properties[a].is_list)
        throw InputError(path_, "", "the vertex element has no x, y, z properties");
    positions_.reserve(e.count);
    double xyz[3] = {0, 0, 0};
    for (uint64_t i = 0; i < e.count; ++i) {
      for (int k = 0; k < int(e.properties.size()); ++k) {
        const PlyProperty& p = e.properties[k];
        if (p.is_list) {
          skip_values(p);
          continue;
        }
        const double v = value(p.type);
        for (int a = 0; a < 3; ++a)
          if (axis[a] == k) xyz[a] = v;
      }
      take_vertex(xyz, i);
    }
  }
  void take_vertex(const double* xyz, uint64_t i) {
    const Vec3d p = recentre_(Vec3d(xyz[0], xyz[1], xyz[2]));
    if (fits_float(p)) {
      positions_.emplace_back(p.cast<float>());
      return;
    }
    // A mesh's faces index every vertex; a cloud just loses the point.
    if (is_mesh_)
      throw InputError(path_, "vertex " + std::to_string(i), "coordinate is NaN or infinite");
    ++dropped_;
  }

  void read_faces(const PlyElement& e) {
    int idx = e.property_index("vertex_indices");
    if (idx < 0) idx = e.property_index("vertex_index");
    if (idx < 0 || !e.properties[idx].is_list)
      throw InputError(path_, "", "the face element has no vertex_indices list");
    const uint64_t vertex_count = find("vertex")->count;
    for (uint64_t f = 0; f < e.count; ++f) {
      for (int k = 0; k < int(e.properties.size()); ++k) {
        if (k != idx) {
          skip_values(e.properties[k]);
          continue;
        }
        const uint64_t n = list_count(e.properties[k]);
        corners_.clear();
        for (uint64_t c = 0; c < n; ++c) {
          const double v = value(e.properties[k].type);
          if (!(v >= 0) || v >= double(vertex_count) || v != std::floor(v))
            throw InputError(path_, "face " + std::to_string(f),
                             "index " + std::to_string(v) + " out of range (" +
                                 std::to_string(vertex_count) + " vertices)");
          corners_.push_back(static_cast<uint32_t>(v));
        }
        // Polygons are fanned into triangles; faces of fewer than 3 corners are skipped.
        for (size_t i = 1; i + 1 < corners_.size(); ++i)
          triangles_.push_back({corners_[0], corners_[i], corners_[i + 1]});
      }
    }
  }

  Scan finish() {
    Scan scan;
    scan.path = path_;
    scan.format = "ply";
    scan.offset = recentre_.offset;
    if (!is_mesh_) {
      scan.dropped_nonfinite_points = dropped_;
      scan.points.positions = std::move(positions_);
      if (scan.points.empty()) throw InputError(path_, "", "every point is NaN or infinite");
      return scan;
    }
    if (triangles_.empty()) throw InputError(path_, "", "no triangles in file");
    scan.mesh.vertices = std::move(positions_);
    scan.mesh.triangle_group.assign(triangles_.size(), 0);
    scan.mesh.triangles = std::move(triangles_);
    scan.mesh.group_names.push_back("mesh");
    return scan;
  }

  const PlyHeader& h_;
  ByteCursor in_;
  const std::string& path_;
  bool is_mesh_ = false;
  Recentre recentre_;
  std::vector<Vec3> positions_;
  size_t dropped_ = 0;
  std::vector<Tri> triangles_;
  std::vector<uint32_t> corners_;
};

}  // namespace

Scan parse_ply(std::string_view bytes, const std::string& path) {
  if (bytes.empty()) throw InputError(path, "", "empty file");
  const PlyHeader header = PlyHeaderParser(bytes, path).parse();
  return PlyBodyReader(header, bytes, path).read();
}

}  // namespace holo
