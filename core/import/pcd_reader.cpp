// PCD reader: ASCII, binary and binary_compressed point clouds (PCD v0.5-v0.7).
//
// Written by hand rather than with PCL's PCDReader: fuzzing found it reading
// and freeing out of bounds on headers that lie about sizes and counts
// (use-after-free, buffer overflows, bad frees, SEGV; ../shared/repro/pcd-*),
// and a preflight cannot provably cover all of them. Here the header is
// validated completely, every claimed size is checked against the bytes the
// file has before anything is allocated, and the compressed body is decoded
// by a bounds-checked LZF decoder. Only x, y and z are read; other fields
// (rgb, normals, intensity...) are skipped.
#include <cmath>
#include <string_view>
#include <vector>

#include "byte_cursor.h"
#include "error.h"
#include "import.h"
#include "lzf.h"

namespace holo {
namespace {

struct PcdField {
  std::string name;
  ScalarType type;
  uint64_t count = 1;
  uint64_t offset = 0;  // bytes from the start of a binary record
};

enum class PcdData { kAscii, kBinary, kCompressed };

struct PcdHeader {
  std::vector<PcdField> fields;
  uint64_t points = 0;
  uint64_t record = 0;  // bytes per point in binary data
  uint64_t values = 0;  // numbers per point in ASCII data
  PcdData data = PcdData::kAscii;
  size_t body = 0;
  int xyz[3] = {-1, -1, -1};
};

// A record larger than this is not a point cloud anyone writes; refusing it
// keeps every product below in range.
constexpr uint64_t kMaxRecordBytes = 1 << 20;

class PcdHeaderParser {
 public:
  PcdHeaderParser(std::string_view bytes, const std::string& path) : lines_(bytes, path, "PCD") {}

  PcdHeader parse() {
    while (!done_) {
      if (lines_.at_end()) fail("no DATA line (truncated or not a PCD file?)");
      line(split_words(lines_.next()));
    }
    finish();
    return std::move(h_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { lines_.fail(what); }
  uint64_t count(std::string_view s) const {
    uint64_t v = 0;
    if (parse_count(s, v)) return v;
    std::string m = "'";  // built in steps: GCC 12 warns (-Wrestrict) on "'" + string here
    m.append(s.substr(0, 20));
    m += "' is not a count";
    fail(m);
  }
  void line(const std::vector<std::string_view>& w) {
    if (w.empty() || w[0][0] == '#') return;
    const std::string_view key = w[0];
    const auto args = std::vector<std::string_view>(w.begin() + 1, w.end());
    if (key == "VERSION" || key == "VIEWPOINT") return;
    if (key == "FIELDS") return names(args);
    if (key == "SIZE") return sizes(args);
    if (key == "TYPE") return types(args);
    if (key == "COUNT") return counts(args);
    if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (args.size() != 1) fail(std::string(key) + " takes one count");
      (key == "WIDTH" ? width_ : key == "HEIGHT" ? height_ : points_) = count(args[0]);
      return;
    }
    if (key == "DATA") return data(args);
    fail("not a PCD header line (not a PCD file?)");
  }
  void names(const std::vector<std::string_view>& a) {
    for (auto n : a) field_names_.emplace_back(n);
  }
  void sizes(const std::vector<std::string_view>& a) {
    for (auto s : a) {
      const uint64_t v = count(s);
      if (v != 1 && v != 2 && v != 4 && v != 8) fail("field size must be 1, 2, 4 or 8");
      sizes_.push_back(uint8_t(v));
    }
  }
  void types(const std::vector<std::string_view>& a) {
    for (auto t : a) {
      if (t != "I" && t != "U" && t != "F") fail("field type must be I, U or F");
      types_.push_back(t[0]);
    }
  }
  void counts(const std::vector<std::string_view>& a) {
    for (auto c : a) counts_.push_back(count(c));
  }
  void data(const std::vector<std::string_view>& a) {
    if (a.size() != 1) fail("DATA takes ascii, binary or binary_compressed");
    if (a[0] == "ascii")
      h_.data = PcdData::kAscii;
    else if (a[0] == "binary")
      h_.data = PcdData::kBinary;
    else if (a[0] == "binary_compressed")
      h_.data = PcdData::kCompressed;
    else
      fail("unknown DATA '" + std::string(a[0].substr(0, 30)) + "'");
    done_ = true;
  }

  void finish() {
    const size_t n = field_names_.size();
    if (n == 0) fail("the header has no FIELDS");
    if (sizes_.size() != n || types_.size() != n || (!counts_.empty() && counts_.size() != n))
      fail("FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
    for (size_t i = 0; i < n; ++i) {
      PcdField f;
      f.name = field_names_[i];
      f.type.size = sizes_[i];
      f.type.kind = types_[i] == 'F'   ? ScalarType::kFloat
                    : types_[i] == 'I' ? ScalarType::kSigned
                                       : ScalarType::kUnsigned;
      if (f.type.kind == ScalarType::kFloat && f.type.size < 4)
        fail("float fields are 4 or 8 bytes");
      f.count = counts_.empty() ? 1 : counts_[i];
      if (f.count == 0 || f.count > kMaxRecordBytes) fail("field '" + f.name + "' has a bad COUNT");
      f.offset = h_.record;
      h_.record += f.count * f.type.size;
      h_.values += f.count;
      if (h_.record > kMaxRecordBytes) fail("one point would take over 1 MiB (bad SIZE or COUNT)");
      for (int a = 0; a < 3; ++a)
        if (f.name == std::string(1, char('x' + a))) h_.xyz[a] = int(h_.fields.size());
      h_.fields.push_back(std::move(f));
    }
    for (int a : h_.xyz)
      if (a < 0) fail("no x, y, z fields");
    points();
    h_.body = lines_.pos();
  }
  void points() {
    const bool have_grid = width_ > 0 && height_ > 0;
    if (have_grid && width_ > UINT64_MAX / height_) fail("WIDTH x HEIGHT overflows");
    const uint64_t grid = have_grid ? width_ * height_ : 0;
    if (points_ && grid && points_ != grid)
      fail("POINTS " + std::to_string(points_) + " differs from WIDTH x HEIGHT " +
           std::to_string(grid));
    h_.points = points_ ? points_ : grid;
  }

  HeaderLines lines_;
  bool done_ = false;
  std::vector<std::string> field_names_;
  std::vector<uint8_t> sizes_;
  std::vector<char> types_;
  std::vector<uint64_t> counts_;
  uint64_t width_ = 0, height_ = 0, points_ = 0;
  PcdHeader h_;
};

class PcdBodyReader {
 public:
  PcdBodyReader(const PcdHeader& h, std::string_view bytes, const std::string& path)
      : h_(h), bytes_(bytes), path_(path) {}

  Scan read() {
    if (h_.points == 0) throw InputError(path_, "", "no points in file");
    switch (h_.data) {
      case PcdData::kAscii:
        read_ascii();
        break;
      case PcdData::kBinary:
        read_binary();
        break;
      case PcdData::kCompressed:
        read_compressed();
        break;
    }
    if (scan_.points.empty()) throw InputError(path_, "", "every point is NaN or infinite");
    scan_.path = path_;
    scan_.format = "pcd";
    scan_.offset = recentre_.offset;
    return std::move(scan_);
  }

 private:
  void claim(ByteCursor& in, uint64_t least_per_point, const char* what) const {
    if (h_.points > in.left() / least_per_point)
      in.fail("the header claims " + std::to_string(h_.points) + " points, which need at least " +
              std::to_string(least_per_point) + " bytes each (" + what + "); the file has " +
              std::to_string(in.left()) + " bytes of data (truncated file or bad header?)");
  }
  void take(const double* xyz) {
    const Vec3d p = recentre_(Vec3d(xyz[0], xyz[1], xyz[2]));
    // NaN entries are how organised clouds mark "no return".
    if (fits_float(p))
      scan_.points.positions.emplace_back(p.cast<float>());
    else
      ++scan_.dropped_nonfinite_points;
  }

  void read_ascii() {
    ByteCursor in(bytes_, path_, h_.body, true);
    claim(in, 2 * h_.values, "one digit and a separator per value");
    scan_.points.positions.reserve(h_.points);
    double xyz[3] = {0, 0, 0};
    for (uint64_t i = 0; i < h_.points; ++i) {
      for (size_t f = 0; f < h_.fields.size(); ++f)
        for (uint64_t c = 0; c < h_.fields[f].count; ++c) {
          const double v = in.ascii_number();
          for (int a = 0; a < 3; ++a)
            if (h_.xyz[a] == int(f) && c == 0) xyz[a] = v;
        }
      take(xyz);
    }
  }

  void read_binary() {
    ByteCursor in(bytes_, path_, h_.body, false);
    claim(in, h_.record, "one binary record");
    scan_.points.positions.reserve(h_.points);
    for (uint64_t i = 0; i < h_.points; ++i) {
      const size_t start = h_.body + i * h_.record;
      take_record([&](int a) { return start + h_.fields[h_.xyz[a]].offset; });
    }
  }

  // Binary records laid out as PCL writes them compressed: field by field
  // (all x, then all y...), not point by point.
  void read_compressed() {
    ByteCursor in(bytes_, path_, h_.body, false);
    const uint64_t compressed = uint64_t(in.binary({ScalarType::kUnsigned, 4}, false));
    const uint64_t size = uint64_t(in.binary({ScalarType::kUnsigned, 4}, false));
    if (compressed > in.left()) in.fail("compressed data is truncated");
    if (h_.points > UINT64_MAX / h_.record || size != h_.points * h_.record)
      in.fail("compressed data claims " + std::to_string(size) + " bytes, the header needs " +
              std::to_string(h_.points) + " x " + std::to_string(h_.record));
    if (size > compressed * kLzfMaxRatio)
      in.fail(std::to_string(compressed) + " compressed bytes cannot hold " + std::to_string(size) +
              " (bad header?)");
    unpacked_.resize(size);
    const auto* src = reinterpret_cast<const unsigned char*>(bytes_.data() + in.pos());
    if (lzf_decompress(src, compressed, unpacked_.data(), size) != static_cast<long long>(size))
      in.fail("compressed data is corrupt");
    const std::string_view raw(reinterpret_cast<const char*>(unpacked_.data()), size);
    bytes_ = raw;
    scan_.points.positions.reserve(h_.points);
    for (uint64_t i = 0; i < h_.points; ++i)
      take_record([&](int a) {
        const PcdField& f = h_.fields[h_.xyz[a]];
        return f.offset * h_.points + i * f.count * f.type.size;
      });
  }

  template <typename OffsetOf>
  void take_record(OffsetOf offset_of) {
    double xyz[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      ByteCursor at(bytes_, path_, offset_of(a), false);
      xyz[a] = at.binary(h_.fields[h_.xyz[a]].type, false);
    }
    take(xyz);
  }

  const PcdHeader& h_;
  std::string_view bytes_;
  const std::string& path_;
  Scan scan_;
  Recentre recentre_;
  std::vector<unsigned char> unpacked_;
};

}  // namespace

Scan parse_pcd(std::string_view bytes, const std::string& path) {
  if (bytes.empty()) throw InputError(path, "", "empty file");
  const PcdHeader header = PcdHeaderParser(bytes, path).parse();
  return PcdBodyReader(header, bytes, path).read();
}

}  // namespace holo
