// Reading a JSON settings file (params, decisions, sessions): the whole file,
// parsed, and checked to be an object, with errors that name the file and byte.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace holo {

// The deepest nesting of arrays and objects a settings file may have: ours
// need five; a file nested 100 000 deep would overflow the stack of every
// recursive walk over it (dump, compare, copy).
inline constexpr int kMaxJsonDepth = 64;

// Parses `text` (throws InputError naming `path`: the byte of a syntax error,
// or of an array or object nested deeper than kMaxJsonDepth, checked before
// parsing).
nlohmann::json parse_json(const std::string& text, const std::string& path);

// Throws InputError naming the file (and the byte offset of a syntax error).
nlohmann::json read_json_object(const std::string& path);

}  // namespace holo
