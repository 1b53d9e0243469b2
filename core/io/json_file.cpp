#include "json_file.h"

#include "error.h"
#include "io/read_file.h"

namespace holo {

namespace {

// The first byte where arrays and objects nest deeper than `max`, or npos. By
// hand: nlohmann's parser has no depth limit, and its callback sees a depth
// only after the nesting was built.
size_t too_deep_at(const std::string& text, int max) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& path) {
  if (const size_t at = too_deep_at(text, kMaxJsonDepth); at != std::string::npos)
    throw InputError(path, "byte " + std::to_string(at + 1),
                     "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "byte " + std::to_string(e.byte), "not valid JSON");
  } catch (const nlohmann::json::exception& e) {
    // out_of_range: a number beyond a double (1e400); the parser's message
    // names the token.
    throw InputError(path, "", std::string("not usable JSON: ") + e.what());
  }
}

nlohmann::json read_json_object(const std::string& path) {
  const nlohmann::json j = parse_json(read_file_bytes(path), path);
  if (!j.is_object()) throw InputError(path, "", "expected a JSON object");
  return j;
}

}  // namespace holo
