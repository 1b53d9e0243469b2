// The GLSL files of shaders/, embedded at build time (cmake/embed_shaders.cmake).
#pragma once

#include <map>
#include <string>

namespace holo::view {

// File name ("mesh.vert") -> source.
const std::map<std::string, std::string>& shader_sources();

}  // namespace holo::view
