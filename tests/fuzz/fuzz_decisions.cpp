// A decisions file's "objects" (a map of id -> decision, or a list of entries
// with centres and boxes), read as `--decisions` and sessions read them.
#include <nlohmann/json.hpp>

#include "decisions.h"
#include "fuzz_main.h"

void fuzz_one(const std::string& bytes) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception&) {
    return;  // read_json_object's part: fuzz_json covers it
  }
  if (j.is_object() && j.contains("objects")) holo::parse_object_decisions(j["objects"], "f.json");
}
