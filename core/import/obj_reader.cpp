// OBJ reader for HoloLens Device Portal exports and general OBJ meshes.
//
// Written by hand rather than using PCL's OBJReader or vtkOBJReader because
// (a) PCL 1.13's reader throws std::length_error on real Device Portal exports
// and crashes on CRLF files (both seen here), (b) we need the group of every
// triangle, negative indices and errors that name the line, and (c) it is
// measurably faster (tests/bench: BM_Import_Ours against BM_Import_PCL and
// BM_Import_VTK in the same run). Numbers are parsed with fast_float.
//
// A large file is parsed on every core: cut into pieces at line starts, a
// first pass counts each piece's lines, vertices and triangles (so every piece
// knows its first line number, the vertices defined before it and where its
// triangles go), a second parses the pieces at once straight into the mesh's
// arrays. The result, errors and their line numbers included, is the one a
// single pass gives. A file is read in blocks of whole lines, twice (once per
// pass), never whole: at 3 million triangles the 195 MB of text were two
// thirds of the peak memory (ObjBlocks).
#include <fast_float/fast_float.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <string_view>
#include <thread>

#include <unistd.h>

#include "byte_cursor.h"
#include "error.h"
#include "file_buffer.h"
#include "import.h"
#include "io/read_file.h"
#include "worker_threads.h"

namespace holo {
namespace {

// A group statement ('g' or 'o') and where it stood: before the piece's
// triangle `at`.
struct GroupEvent {
  size_t at = 0;
  std::string name;
};

// What a piece of the file holds; joined in order by join_pieces.
struct ObjPiece {
  size_t bytes = 0;           // its text's length (the second pass cuts alike)
  Vec3* vertices = nullptr;   // its place in the mesh's vertex array (counted first)
  size_t vertex_count = 0;    // the vertex statements in it
  size_t parsed = 0;          // ...those parsed so far
  Tri* triangles = nullptr;   // its place in the mesh's triangle array (counted first)
  size_t triangle_count = 0;  // the triangles its faces make
  size_t made = 0;            // ...those made so far
  std::vector<GroupEvent> groups;
  size_t lines = 0;          // lines in the piece
  size_t first_line = 0;     // the line number before its first (0 for the file's start)
  size_t vertex_base = 0;    // vertices defined before it
  std::exception_ptr error;  // its first error (a later piece's error comes after it)
};

// Parses one piece: the statements of the lines in `text`, with the vertex
// count and line number the pieces before it end at, and the file's offset
// (Recentre: decided by the file's first vertex, wherever that is).
class ObjParser {
 public:
  ObjParser(std::string_view text, const std::string& path, ObjPiece& out, const Recentre& centre)
      : text_(text), path_(path), out_(out), recentre_(centre) {}

  const Recentre& centre() const { return recentre_; }

  void parse() {
    size_t pos = 0;
    size_t line_no = out_.first_line;
    while (pos < text_.size()) {
      size_t end = text_.find('\n', pos);
      if (end == std::string::npos) end = text_.size();
      ++line_no;
      std::string_view line(text_.data() + pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      parse_line(line, line_no);
      pos = end + 1;
    }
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
    // The first pass counted this piece's vertex statements as parse_line
    // tells them, so the place is there; the check guards the array should
    // the two ever disagree.
    if (out_.parsed == out_.vertex_count) fail(line_no, "more vertices than counted (internal)");
    out_.vertices[out_.parsed++] = p.cast<float>();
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
    const long long n = static_cast<long long>(out_.vertex_base + out_.parsed);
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
    // As for vertices: the first pass counted the triangles the faces make.
    if (out_.made + corners_.size() - 2 > out_.triangle_count)
      fail(line_no, "more faces than counted (internal)");
    // Polygons are fan-triangulated: exact for the convex faces OBJ writers emit.
    for (size_t i = 1; i + 1 < corners_.size(); ++i)
      out_.triangles[out_.made++] = {corners_[0], corners_[i], corners_[i + 1]};
  }

  void start_group(std::string_view name) { out_.groups.push_back({out_.made, std::string(name)}); }

  std::string_view text_;
  const std::string& path_;
  ObjPiece& out_;
  Recentre recentre_;
  std::vector<uint32_t> corners_;
};

// The groups of the joined triangles, replayed in the file's order: a face
// before any group is in "default"; a group with no faces yet is renamed
// rather than kept empty.
void replay_groups(const std::vector<ObjPiece>& pieces, Mesh& m) {
  uint32_t current = 0;
  auto start = [&](const std::string& name) {
    if (!m.group_names.empty() &&
        (m.triangle_group.empty() || m.triangle_group.back() != current)) {
      m.group_names[current] = name;
      return;
    }
    current = static_cast<uint32_t>(m.group_names.size());
    m.group_names.push_back(name);
  };
  auto faces = [&](size_t count) {
    if (count == 0) return;
    if (m.group_names.empty()) start("default");
    m.triangle_group.insert(m.triangle_group.end(), count, current);
  };
  m.triangle_group.reserve(m.triangles.size());
  for (const ObjPiece& p : pieces) {
    size_t done = 0;
    for (const GroupEvent& g : p.groups) {
      faces(g.at - done);
      done = g.at;
      start(g.name);
    }
    faces(p.triangle_count - done);
  }
}

// A line's statement as parse_line tells one ('v' or 'f' after any spaces,
// then a space, a tab or the end), its '\n' gone, a '\r' maybe left: the
// letter, or 0 for another statement. `rest`: what follows the letter.
char statement(std::string_view line, std::string_view& rest) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  if (i >= line.size() || (line[i] != 'v' && line[i] != 'f') ||
      (i + 1 < line.size() && line[i + 1] != ' ' && line[i + 1] != '\t'))
    return 0;
  rest = line.substr(i + 1);
  return line[i];
}

bool is_vertex_line(std::string_view line) {
  std::string_view rest;
  return statement(line, rest) == 'v';
}

// At most the triangles a face statement's corners make: its corners, fanned,
// each after a separator (a space or a tab; more where they run together, so
// the count is a bound the parse then meets: parse_obj_text closes the gaps).
// Counted, not tokenised: this runs on every face line of the first pass.
size_t face_triangles(std::string_view rest) {
  size_t seps = 0;
  for (const char c : rest) seps += c == ' ' || c == '\t';
  return seps > 2 ? seps - 2 : 0;
}

// The offset the file's first vertex decides (Recentre), found before the
// pieces are parsed, by the parser itself on that line; a first vertex that
// does not parse decides nothing (its piece reports it). False when `text`
// holds no vertex statement (the next block may).
bool file_centre(std::string_view text, const std::string& path, Recentre& centre) {
  for (size_t pos = 0; pos < text.size();) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!is_vertex_line(line)) continue;
    Vec3 vertex;
    ObjPiece one;
    one.vertices = &vertex;
    one.vertex_count = 1;
    ObjParser parser(line, path, one, Recentre{});
    try {
      parser.parse();
      centre = parser.centre();
    } catch (const InputError&) {
      centre = Recentre{};
    }
    return true;
  }
  return false;
}

// Lines, vertex statements and the triangles of the faces in a piece: what
// the pieces after it start from.
void count_piece(std::string_view text, ObjPiece& p) {
  size_t vertices = 0, triangles = 0, lines = 0;
  for (size_t pos = 0; pos < text.size();) {
    const void* nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
    const size_t end = nl ? size_t(static_cast<const char*>(nl) - text.data()) : text.size();
    std::string_view rest;
    const char kind = statement(text.substr(pos, end - pos), rest);
    vertices += kind == 'v';
    if (kind == 'f') triangles += face_triangles(rest);
    ++lines;
    pos = end + 1;
  }
  p.bytes = text.size();
  p.lines = lines;
  p.vertex_count = vertices;
  p.triangle_count = triangles;
}

// Cuts the text into `n` pieces of about equal size, each starting at a line.
std::vector<std::string_view> cut_at_lines(std::string_view text, size_t n) {
  std::vector<std::string_view> out;
  size_t begin = 0;
  for (size_t k = 1; k <= n && begin < text.size(); ++k) {
    size_t end = k == n ? text.size() : std::max(begin, text.size() * k / n);
    if (end < text.size()) {
      const size_t nl = text.find('\n', end);
      end = nl == std::string::npos ? text.size() : nl + 1;
    }
    out.push_back(text.substr(begin, end - begin));
    begin = end;
  }
  return out;
}

// An OBJ's text in blocks of whole lines, from the start again on rewind().
class ObjText {
 public:
  virtual ~ObjText() = default;
  virtual void rewind() = 0;
  virtual std::string_view next() = 0;  // empty at the end
};

// All of it at once (a string in memory).
class WholeText : public ObjText {
 public:
  explicit WholeText(std::string_view text) : text_(text) {}
  void rewind() override { done_ = false; }
  std::string_view next() override {
    if (done_) return {};
    done_ = true;
    return text_;
  }

 private:
  std::string_view text_;
  bool done_ = false;
};

// A file read `block` bytes at a time, each block ending at its last line's
// end (the rest carried into the next; a line longer than a block grows it).
// Not a mapping: a file rewritten while it is read raises SIGBUS there.
class ObjBlocks : public ObjText {
 public:
  ObjBlocks(const std::string& path, size_t block)
      : path_(path), block_(std::max<size_t>(block, 1)), buf_(block_) {
    size_t size = 0;
    fd_ = open_regular_file(path, size);
  }
  ~ObjBlocks() override { ::close(fd_); }
  ObjBlocks(const ObjBlocks&) = delete;
  ObjBlocks& operator=(const ObjBlocks&) = delete;

  void rewind() override {
    if (::lseek(fd_, 0, SEEK_SET) < 0) throw InputError(path_, "", "cannot read it again");
    have_ = used_ = 0;
    eof_ = false;
    buf_.resize(block_);  // as the first pass cut its blocks: a long line grew it
  }

  std::string_view next() override {
    std::memmove(buf_.data(), buf_.data() + used_, have_ - used_);  // the line carried over
    have_ -= used_;
    used_ = 0;
    for (;;) {
      while (!eof_ && have_ < buf_.size()) fill();
      const void* nl = nullptr;
      for (size_t k = have_; k > 0 && !nl; --k)
        if (buf_[k - 1] == '\n') nl = &buf_[k - 1];
      if (nl || eof_) {
        used_ = nl && !eof_ ? size_t(static_cast<const char*>(nl) - buf_.data()) + 1 : have_;
        return {buf_.data(), used_};
      }
      buf_.resize(buf_.size() * 2);  // one line longer than a block
    }
  }

 private:
  void fill() {
    const ssize_t n = ::read(fd_, buf_.data() + have_, buf_.size() - have_);
    if (n < 0 && errno == EINTR) return;
    if (n < 0) throw InputError(path_, "", std::string("read failed: ") + std::strerror(errno));
    if (n == 0) eof_ = true;
    have_ += size_t(n);
  }

  std::string path_;
  size_t block_;
  int fd_ = -1;
  std::vector<char> buf_;
  size_t have_ = 0, used_ = 0;  // bytes in buf_, and those handed out
  bool eof_ = false;
};

// The pieces of one block, as both passes cut them; the file's byte order
// mark (some Windows exporters write one, no statement) left out.
std::vector<std::string_view> block_pieces(std::string_view block, bool first,
                                           const ObjThreads& how) {
  if (first && block.starts_with("\xEF\xBB\xBF")) block.remove_prefix(3);
  const unsigned threads = how.threads ? how.threads : worker_threads();
  const size_t n =
      std::clamp<size_t>(block.size() / std::max<size_t>(how.piece_bytes, 1), 1, threads);
  return cut_at_lines(block, n);
}

// The first pass: every piece counted, the file's centre found.
std::vector<ObjPiece> count_pieces(ObjText& text, const std::string& path, const ObjThreads& how,
                                   Recentre& centre) {
  std::vector<ObjPiece> pieces;
  bool centred = false;
  text.rewind();
  for (std::string_view block = text.next(); !block.empty(); block = text.next()) {
    const std::vector<std::string_view> parts = block_pieces(block, pieces.empty(), how);
    if (!centred && !parts.empty())  // from the first piece's start: no byte order mark
      centred = file_centre(block.substr(size_t(parts[0].data() - block.data())), path, centre);
    const size_t at = pieces.size();
    pieces.resize(at + parts.size());
    on_threads(parts.size(), [&](size_t k) { count_piece(parts[k], pieces[at + k]); });
  }
  return pieces;
}

// The second pass: each piece parsed into its place; the first error, in the
// file's order, thrown.
void parse_pieces(ObjText& text, const std::string& path, const ObjThreads& how,
                  const Recentre& centre, std::vector<ObjPiece>& pieces) {
  size_t at = 0;
  text.rewind();
  for (std::string_view block = text.next(); !block.empty(); block = text.next()) {
    const std::vector<std::string_view> parts = block_pieces(block, at == 0, how);
    for (size_t k = 0; k < parts.size(); ++k)
      if (at + k >= pieces.size() || parts[k].size() != pieces[at + k].bytes)
        throw InputError(path, "", "the file changed while it was read");
    on_threads(parts.size(), [&](size_t k) {
      try {
        ObjParser(parts[k], path, pieces[at + k], centre).parse();
      } catch (...) {
        pieces[at + k].error = std::current_exception();
      }
    });
    for (size_t k = 0; k < parts.size(); ++k)
      if (pieces[at + k].error) std::rethrow_exception(pieces[at + k].error);
    at += parts.size();
  }
  if (at != pieces.size()) throw InputError(path, "", "the file changed while it was read");
}

// The pieces' triangles after one another where a piece made fewer than the
// first pass allowed it (separators run together), and each piece's count
// what it made.
void close_gaps(std::vector<ObjPiece>& pieces, Mesh& m) {
  size_t at = 0;
  for (ObjPiece& p : pieces) {
    if (m.triangles.data() + at != p.triangles)
      std::memmove(m.triangles.data() + at, p.triangles, p.made * sizeof(Tri));
    at += p.made;
    p.triangle_count = p.made;
  }
  m.triangles.resize(at);
}

Mesh parse_obj_text(ObjText& text, const std::string& path, Vec3d* offset, const ObjThreads& how) {
  Recentre centre;
  std::vector<ObjPiece> pieces = count_pieces(text, path, how, centre);
  if (pieces.empty()) throw InputError(path, "", "no vertices in file");  // a byte order mark only
  size_t lines = 0, vertices = 0, triangles = 0;
  for (ObjPiece& p : pieces) {
    p.first_line = lines;
    p.vertex_base = vertices;
    lines += p.lines;
    vertices += p.vertex_count;
    triangles += p.triangle_count;
  }
  Mesh m;
  m.vertices.resize(vertices);  // Eigen's vectors are left unset: no fill
  m.triangles.resize(triangles);
  size_t tri = 0;
  for (ObjPiece& p : pieces) {
    p.vertices = m.vertices.data() + p.vertex_base;
    p.triangles = m.triangles.data() + tri;
    tri += p.triangle_count;
  }
  parse_pieces(text, path, how, centre, pieces);
  close_gaps(pieces, m);
  replay_groups(pieces, m);
  const std::string last = lines ? "line " + std::to_string(lines) : "";
  if (m.vertices.empty()) throw InputError(path, last, "no vertices in file");
  if (m.triangles.empty())
    throw InputError(path, last, "no faces in file (a point cloud? save it as PLY or PCD)");
  if (offset) *offset = centre.offset;
  return m;
}

}  // namespace

Mesh parse_obj(std::string_view text, const std::string& path, Vec3d* offset,
               const ObjThreads& how) {
  if (text.empty()) throw InputError(path, "", "empty file");
  WholeText whole(text);
  return parse_obj_text(whole, path, offset, how);
}

Mesh read_obj(const std::string& path, Vec3d* offset, const ObjThreads& how) {
  size_t size = 0;
  ::close(open_regular_file(path, size));
  // Held whole, a smaller file is read once instead of twice (at 3 million
  // triangles, 195 MB, the second read cost 95 ms) for memory that a small
  // file's arrays outweigh anyway.
  if (size <= how.whole_bytes) {
    const FileBuffer file(path);
    return parse_obj(file.bytes(), path, offset, how);
  }
  ObjBlocks blocks(path, how.block_bytes);
  if (blocks.next().empty()) throw InputError(path, "", "empty file");
  return parse_obj_text(blocks, path, offset, how);
}

}  // namespace holo
