// Reading a JSON settings file (params, decisions, sessions): the whole file,
// parsed, and checked to be an object, with errors that name the file and byte.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace holo {

// Throws InputError naming the file (and the byte offset of a syntax error).
nlohmann::json read_json_object(const std::string& path);

}  // namespace holo
