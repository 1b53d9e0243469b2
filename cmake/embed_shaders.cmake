# Embeds every GLSL file of shaders/ into a C++ source as raw strings, so the
# program finds its shaders whatever folder it runs from.
# Usage: cmake -DSHADER_DIR=... -DOUT=... -P embed_shaders.cmake
file(GLOB files "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.frag")
list(SORT files)
set(body "")
foreach(f ${files})
  get_filename_component(name "${f}" NAME)
  file(READ "${f}" text)
  string(APPEND body "    {\"${name}\", R\"glsl(${text})glsl\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from shaders/ by cmake/embed_shaders.cmake: do not edit.\n#include \"render/shader_sources.h\"\n\nnamespace holo::view {\n\nconst std::map<std::string, std::string>& shader_sources() {\n  static const std::map<std::string, std::string> s = {\n${body}  };\n  return s;\n}\n\n}  // namespace holo::view\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
