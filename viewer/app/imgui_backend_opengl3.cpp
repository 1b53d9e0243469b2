// Dear ImGui's OpenGL3 backend, built against our GL entry points (gl_api.h):
// ImGui's bundled loader resolves through libGL/GLX, which does nothing under
// OSMesa, so the backend is compiled with IMGUI_IMPL_OPENGL_LOADER_CUSTOM and
// calls the functions the current context handed out.
#include "render/gl_api.h"
using namespace holo::gl;  // the backend calls glXxx unqualified
#ifndef IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#endif
#include "/usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp"
