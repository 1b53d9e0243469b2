#include "json_file.h"

#include "error.h"
#include "io/read_file.h"

namespace holo {

nlohmann::json read_json_object(const std::string& path) {
  const std::string text = read_file_bytes(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "byte " + std::to_string(e.byte), "not valid JSON");
  } catch (const nlohmann::json::exception& e) {
    // out_of_range: a number beyond a double (1e400); the parser's message
    // names the token.
    throw InputError(path, "", std::string("not usable JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(path, "", "expected a JSON object");
  return j;
}

}  // namespace holo
