// write_ifc (ifc_module.h): the building model checked, then written by the
// IFC module, loaded on first use.
#include <cmath>

#include "error.h"
#include "ifc_module.h"
#include "modules/module_loader.h"

namespace holo {
namespace {

// A model's numbers are finite and of a room's size: no format can say inf
// or NaN, and a coordinate 10 000 km out is a broken frame, not a room.
void check_model_numbers(const BimModel& m, const std::string& path) {
  constexpr double kLargest = 1e7;  // m
  auto bad = [&](double v) { return !std::isfinite(v) || std::abs(v) > kLargest; };
  auto bad_ring = [&](const Ring& r) {
    for (const V2& q : r)
      if (bad(q.x()) || bad(q.y())) return true;
    return false;
  };
  if (bad(m.elevation)) throw Error(path + ": the floor's height is not a number");
  for (const BimSpace& s : m.spaces)
    if (bad_ring(s.outline) || bad(s.height) || bad(s.area) || bad(s.volume))
      throw Error(path + ": " + s.id + " has a corner or size that is not a number");
  for (const BimWall& w : m.walls)
    if (bad_ring(w.body) || bad(w.height) || w.thickness <= 0)
      throw Error(path + ": " + w.id + " has a corner or size that is not a number");
  for (const BimOpening& o : m.openings)
    if (bad(o.offset) || bad(o.width) || bad(o.sill) || bad(o.head) || o.wall >= m.walls.size())
      throw Error(path + ": " + o.id + " has a size or place that is not a number");
  for (const BimObject& o : m.objects) {
    for (const Vec3d& v : o.vertices)
      if (bad(v.x()) || bad(v.y()) || bad(v.z()))
        throw Error(path + ": " + o.id + " has a vertex that is not a number");
    for (const auto& t : o.triangles)
      if (t[0] >= o.vertices.size() || t[1] >= o.vertices.size() || t[2] >= o.vertices.size())
        throw Error(path + ": " + o.id + " has a triangle with a vertex it does not have");
  }
}

}  // namespace

void write_ifc(const BimModel& model, const std::string& path) {
  check_model_numbers(model, path);
  const auto write = reinterpret_cast<IfcFileWriter>(
      module_function(kIfcModule, kIfcSymbol, "writing an IFC model",
                      "build the holorecon_ifc target (it needs libifcplusplus-dev), or export "
                      "the mesh (.obj, .ply, .stl, .glb) instead"));
  std::string error;
  write(model, path, error);
  if (!error.empty()) throw Error(error);
}

}  // namespace holo
