// Bounds-checked reading of a file held in memory, shared by the PLY and PCD
// readers. Every read checks the bytes left first, so a lying header or a
// truncated body becomes an InputError naming the byte offset, never a read
// past the end.
#pragma once

#include <fast_float/fast_float.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "error.h"

namespace holo {

// The scalar types of PLY and PCD headers, by size and kind.
struct ScalarType {
  enum Kind : uint8_t { kSigned, kUnsigned, kFloat } kind = kFloat;
  uint8_t size = 4;  // bytes: 1, 2, 4 or 8
};

class ByteCursor {
 public:
  // `text` bodies name lines in their errors, binary ones byte offsets.
  ByteCursor(std::string_view bytes, const std::string& path, size_t pos, bool text)
      : bytes_(bytes), path_(path), pos_(pos), text_(text) {}

  size_t pos() const { return pos_; }
  size_t left() const { return bytes_.size() - pos_; }
  void skip(size_t n) {
    need(n);
    pos_ += n;
  }

  [[noreturn]] void fail(const std::string& what) const {
    if (!text_) throw InputError(path_, "byte " + std::to_string(pos_), what);
    const auto line = std::count(bytes_.begin(), bytes_.begin() + pos_, '\n') + 1;
    throw InputError(path_, "line " + std::to_string(line), what);
  }
  void need(size_t n) const {
    if (n > left())
      fail("needs " + std::to_string(n) + " more bytes, the file has " + std::to_string(left()) +
           " (truncated file?)");
  }

  // One binary scalar, converted to double. `big_endian` swaps the bytes.
  double binary(ScalarType t, bool big_endian) {
    need(t.size);
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + pos_, t.size);
    pos_ += t.size;
    if (big_endian != (std::endian::native == std::endian::big))
      for (int i = 0; i < t.size / 2; ++i) std::swap(raw[i], raw[t.size - 1 - i]);
    return decode(raw, t);
  }

  // The next whitespace-separated token (ASCII bodies are read as a stream
  // of tokens, whatever their line breaks); empty at the end of the file.
  std::string_view token() {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    const size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    return bytes_.substr(start, pos_ - start);
  }

  // One ASCII number on the current line (fast_float: no locale, no hex).
  double ascii_number() {
    const std::string_view tok = token();
    if (tok.empty()) fail("the file ends before the values its header declares (truncated file?)");
    double v = 0;
    const auto r = fast_float::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size())
      fail("bad number '" + std::string(tok.substr(0, 20)) + "'");
    return v;
  }

 private:
  template <typename T>
  static double as(const unsigned char* raw) {
    T v;
    std::memcpy(&v, raw, sizeof(T));
    return static_cast<double>(v);
  }
  static double decode(const unsigned char* raw, ScalarType t) {
    switch (t.kind) {
      case ScalarType::kFloat:
        return t.size == 4 ? as<float>(raw) : as<double>(raw);
      case ScalarType::kSigned:
        return t.size == 1   ? as<int8_t>(raw)
               : t.size == 2 ? as<int16_t>(raw)
               : t.size == 4 ? as<int32_t>(raw)
                             : as<int64_t>(raw);
      case ScalarType::kUnsigned:
        return t.size == 1   ? as<uint8_t>(raw)
               : t.size == 2 ? as<uint16_t>(raw)
               : t.size == 4 ? as<uint32_t>(raw)
                             : as<uint64_t>(raw);
    }
    return 0;
  }

  std::string_view bytes_;
  const std::string& path_;
  size_t pos_;
  bool text_;
};

// A byte no text file has (OBJ lines, PLY and PCD headers).
inline bool is_binary_byte(unsigned char c) {
  return c < 0x09 || (c > 0x0d && c < 0x20) || c == 0x7f;
}

// The text lines of a PLY or PCD header, numbered for errors. A line with a
// binary byte means the file is not what its extension says.
class HeaderLines {
 public:
  // `format` names the file kind in messages ("PLY").
  HeaderLines(std::string_view bytes, const std::string& path, const char* format)
      : bytes_(bytes), path_(path), format_(format) {}

  bool at_end() const { return pos_ >= bytes_.size(); }
  size_t pos() const { return pos_; }  // the first byte not read yet: the body, after the header
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_, "line " + std::to_string(line_), what);
  }
  // The next line, without its line break.
  std::string_view next() {
    size_t end = bytes_.find('\n', pos_);
    if (end == std::string_view::npos) end = bytes_.size();
    std::string_view l = bytes_.substr(pos_, end - pos_);
    pos_ = std::min(end + 1, bytes_.size());
    ++line_;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    for (unsigned char c : l)
      if (is_binary_byte(c)) fail(binary_message());
    return l;
  }

 private:
  std::string binary_message() const {
    std::string m = "binary data in the header (not a ";
    m += format_;
    m += " file?)";
    return m;
  }

  std::string_view bytes_;
  const std::string& path_;
  std::string format_;
  size_t pos_ = 0, line_ = 0;
};

// A header line split into words, for the PLY and PCD headers.
inline std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// A non-negative count from a header; false when it is not one.
inline bool parse_count(std::string_view s, uint64_t& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace holo
