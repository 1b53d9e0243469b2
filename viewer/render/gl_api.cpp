#include "gl_api.h"

namespace holo::gl {

#define HOLO_GL_DEFINE(type, name) type name = nullptr;
HOLO_GL_FUNCTIONS(HOLO_GL_DEFINE)
#undef HOLO_GL_DEFINE

std::string load(GetProc get) {
  std::string missing;
#define HOLO_GL_LOAD(type, name)             \
  name = reinterpret_cast<type>(get(#name)); \
  if (!name) missing += std::string(missing.empty() ? "" : ", ") + #name;
  HOLO_GL_FUNCTIONS(HOLO_GL_LOAD)
#undef HOLO_GL_LOAD
  return missing;
}

}  // namespace holo::gl
