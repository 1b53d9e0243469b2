// Dear ImGui's GLFW platform backend (Debian ships it as source only).
#include "/usr/share/doc/libimgui-dev/examples/backends/imgui_impl_glfw.cpp"
