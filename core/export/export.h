// Model export: OBJ (+ MTL), PLY, STL and glTF 2.0 binary, chosen by the file's
// extension. One group per segment and object; one material per kind
// (material_of). Written atomically. The formats: core/formats.h.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "geometry.h"

namespace holo {

// Throws holo::Error naming the file for an unknown extension or a write failure.
// Returns the files written (an OBJ also writes its .mtl).
// `offset` (a recentred scan's, Scan::offset) is added back in double where the
// format can hold it (OBJ text, the glTF root node); PLY and STL note it.
std::vector<std::string> export_mesh(const Mesh& m, const std::string& path,
                                     const Vec3d& offset = Vec3d::Zero());

// The material a group gets: floor, ceiling, wall (seen or drawn), unseen_wall
// (gap-N), frame (door-N, window-N), or the object's own (object-N).
std::string material_of(const std::string& group);
// That material's diffuse colour, rgb in [0, 1].
std::array<float, 3> material_colour(const std::string& material);

// Triangle indices per group name, groups in the order they first appear
// ("model" for a mesh without groups): what every writer emits group by group.
std::vector<std::pair<std::string, std::vector<size_t>>> triangles_by_group(const Mesh& m);

std::string obj_text(const Mesh& m, const std::string& mtl_name,
                     const Vec3d& offset = Vec3d::Zero());
std::string mtl_text(const Mesh& m);
std::string stl_bytes(const Mesh& m);
std::string glb_bytes(const Mesh& m, const Vec3d& offset = Vec3d::Zero());

}  // namespace holo
