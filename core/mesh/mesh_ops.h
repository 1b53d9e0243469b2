// Small operations on meshes that several stages and writers share.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

// Appends `from` to `to`, groups included (a mesh without groups adds "").
void append_mesh(Mesh& to, const Mesh& from);
// The mesh as one group of this name.
Mesh single_group(Mesh m, const std::string& name);
// Area-weighted vertex normals (unit length; +Y for unused vertices).
std::vector<Vec3> vertex_normals(const Mesh& m);

}  // namespace holo
