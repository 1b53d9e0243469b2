// OBJ reader for HoloLens Device Portal exports and general OBJ meshes.
//
// Written by hand rather than using PCL's OBJReader or vtkOBJReader because
// (a) PCL 1.13's reader throws std::length_error on real Device Portal exports
// and crashes on CRLF files (both seen here), (b) we need the group of every
// triangle, negative indices and errors that name the line, and (c) it is
// measurably faster (tests/bench: BM_Import_Ours against BM_Import_PCL and
// BM_Import_VTK in the same run). Numbers are parsed with fast_float.
#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <string_view>

#include "byte_cursor.h"
#include "error.h"
#include "import.h"

namespace holo {
namespace {

class ObjParser {
 public:
  ObjParser(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  Vec3d offset() const { return recentre_.offset; }

  Mesh parse() {
    if (text_.empty()) fail(0, "empty file");
    // A UTF-8 byte order mark (some Windows exporters write one) is no statement.
    size_t pos = text_.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    size_t line_no = 0;
    mesh_.vertices.reserve(text_.size() / 40);
    mesh_.triangles.reserve(text_.size() / 40);
    while (pos < text_.size()) {
      size_t end = text_.find('\n', pos);
      if (end == std::string::npos) end = text_.size();
      ++line_no;
      std::string_view line(text_.data() + pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      parse_line(line, line_no);
      pos = end + 1;
    }
    if (mesh_.vertices.empty()) fail(line_no, "no vertices in file");
    if (mesh_.triangles.empty())
      fail(line_no, "no faces in file (a point cloud? save it as PLY or PCD)");
    return std::move(mesh_);
  }

 private:
  [[noreturn]] void fail(size_t line, const std::string& what) const {
    throw InputError(path_, line ? "line " + std::to_string(line) : "", what);
  }

  static bool is_space(char c) { return c == ' ' || c == '\t'; }
  // Bytes a terminal would not show as themselves, as \xNN: a message names
  // what is in the file, visibly.
  static std::string printable(std::string_view s) {
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned char c : s)
      if (c >= 0x20 && c < 0x7f) {
        out += char(c);
      } else {
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 15];
      }
    return out;
  }
  static void skip_space(std::string_view& s) {
    size_t i = 0;
    while (i < s.size() && is_space(s[i])) ++i;
    s.remove_prefix(i);
  }
  static std::string_view next_token(std::string_view& s) {
    skip_space(s);
    size_t i = 0;
    while (i < s.size() && !is_space(s[i])) ++i;
    std::string_view tok = s.substr(0, i);
    s.remove_prefix(i);
    return tok;
  }

  void check_text(std::string_view line, size_t line_no) const {
    for (unsigned char c : line)
      if (is_binary_byte(c))
        fail(line_no, "binary data where text was expected (not an OBJ file?)");
  }

  void parse_line(std::string_view line, size_t line_no) {
    skip_space(line);
    if (line.empty() || line[0] == '#') return;
    // A bare "v" or "f" (a truncated line) is an error, not a statement to skip.
    const bool bare = line.size() == 1 || is_space(line[1]);
    if (line[0] == 'v' && bare) {
      parse_vertex(line.substr(1), line_no);
    } else if (line[0] == 'f' && bare) {
      parse_face(line.substr(1), line_no);
    } else if ((line[0] == 'o' || line[0] == 'g') && (line.size() == 1 || is_space(line[1]))) {
      std::string_view rest = line.substr(1);
      skip_space(rest);
      start_group(rest.empty() ? std::string_view("unnamed") : rest);
    } else {
      check_text(line, line_no);
      // vn, vt, vp, s, usemtl, mtllib, l, p...: valid OBJ we do not need. Vertex
      // normals are recomputed from faces because HoloLens' are unreliable.
      if (!std::isalpha(static_cast<unsigned char>(line[0])))
        fail(line_no, "unrecognised statement '" + printable(line.substr(0, 20)) + "'");
    }
  }

  void parse_vertex(std::string_view s, size_t line_no) {
    double xyz[3];
    for (double& c : xyz) {
      skip_space(s);
      if (s.empty()) fail(line_no, "vertex has fewer than 3 coordinates (truncated file?)");
      auto r = fast_float::from_chars(s.data(), s.data() + s.size(), c);
      if (r.ec != std::errc() || (r.ptr != s.data() + s.size() && !is_space(*r.ptr))) {
        check_text(s, line_no);
        fail(line_no, "bad vertex coordinate '" + printable(next_token(s)) + "'");
      }
      if (!std::isfinite(c)) fail(line_no, "vertex coordinate is NaN or infinite");
      s.remove_prefix(r.ptr - s.data());
    }
    const Vec3d p = recentre_(Vec3d(xyz[0], xyz[1], xyz[2]));
    if (!fits_float(p)) fail(line_no, "vertex coordinate beyond float range");
    mesh_.vertices.emplace_back(p.cast<float>());
  }

  uint32_t parse_index(std::string_view tok, size_t line_no) const {
    size_t slash = tok.find('/');
    std::string_view num = tok.substr(0, slash);
    long long v = 0;
    auto r = std::from_chars(num.data(), num.data() + num.size(), v);
    if (r.ec != std::errc() || r.ptr != num.data() + num.size()) {
      check_text(tok, line_no);
      fail(line_no, "bad face index '" + printable(tok) + "'");
    }
    const long long n = static_cast<long long>(mesh_.vertices.size());
    if (v == 0) fail(line_no, "face index 0 (OBJ indices start at 1)");
    long long idx = v > 0 ? v - 1 : n + v;
    if (idx < 0 || idx >= n)
      fail(line_no, "face index " + std::to_string(v) + " out of range (" + std::to_string(n) +
                        " vertices defined so far)");
    return static_cast<uint32_t>(idx);
  }

  void parse_face(std::string_view s, size_t line_no) {
    corners_.clear();
    for (std::string_view tok = next_token(s); !tok.empty(); tok = next_token(s))
      corners_.push_back(parse_index(tok, line_no));
    if (corners_.size() < 3)
      fail(line_no, "face has " + std::to_string(corners_.size()) +
                        " vertices, needs 3 or more (truncated file?)");
    if (mesh_.group_names.empty()) start_group("default");
    // Polygons are fan-triangulated: exact for the convex faces OBJ writers emit.
    for (size_t i = 1; i + 1 < corners_.size(); ++i) {
      mesh_.triangles.push_back({corners_[0], corners_[i], corners_[i + 1]});
      mesh_.triangle_group.push_back(current_group_);
    }
  }

  void start_group(std::string_view name) {
    // A group with no faces yet is renamed rather than kept empty.
    if (!mesh_.group_names.empty() &&
        (mesh_.triangle_group.empty() || mesh_.triangle_group.back() != current_group_)) {
      mesh_.group_names[current_group_] = std::string(name);
      return;
    }
    current_group_ = static_cast<uint32_t>(mesh_.group_names.size());
    mesh_.group_names.emplace_back(name);
  }

  std::string_view text_;
  const std::string& path_;
  Mesh mesh_;
  Recentre recentre_;
  std::vector<uint32_t> corners_;
  uint32_t current_group_ = 0;
};

}  // namespace

Mesh parse_obj(std::string_view text, const std::string& path, Vec3d* offset) {
  ObjParser parser(text, path);
  Mesh m = parser.parse();
  if (offset) *offset = parser.offset();
  return m;
}

}  // namespace holo
