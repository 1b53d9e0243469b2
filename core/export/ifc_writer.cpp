// The building model as IFC4 entities (IFC++: its entity classes and STEP
// writer; we only decide what each entity says). One spatial tree (project,
// site, building, storey, spaces), walls with axis and swept body, slabs,
// openings voiding walls filled by doors and windows, kept objects as
// triangulated face sets; base quantities and property sets where they are
// standard. Entities are made in one fixed order and every GlobalId derives
// from the scan and the element's id (bim_model.h): the same model gives the
// same bytes, and an edit renumbers nothing it did not touch.
#include <ifcpp/IFC4/include/IfcArbitraryClosedProfileDef.h>
#include <ifcpp/IFC4/include/IfcAreaMeasure.h>
#include <ifcpp/IFC4/include/IfcAxis2Placement3D.h>
#include <ifcpp/IFC4/include/IfcBoolean.h>
#include <ifcpp/IFC4/include/IfcBuilding.h>
#include <ifcpp/IFC4/include/IfcBuildingStorey.h>
#include <ifcpp/IFC4/include/IfcCartesianPoint.h>
#include <ifcpp/IFC4/include/IfcCartesianPointList3D.h>
#include <ifcpp/IFC4/include/IfcColumn.h>
#include <ifcpp/IFC4/include/IfcColumnTypeEnum.h>
#include <ifcpp/IFC4/include/IfcConnectionTypeEnum.h>
#include <ifcpp/IFC4/include/IfcDimensionCount.h>
#include <ifcpp/IFC4/include/IfcDirection.h>
#include <ifcpp/IFC4/include/IfcDoor.h>
#include <ifcpp/IFC4/include/IfcDoorTypeEnum.h>
#include <ifcpp/IFC4/include/IfcElementCompositionEnum.h>
#include <ifcpp/IFC4/include/IfcElementQuantity.h>
#include <ifcpp/IFC4/include/IfcExtrudedAreaSolid.h>
#include <ifcpp/IFC4/include/IfcFurnishingElement.h>
#include <ifcpp/IFC4/include/IfcGeometricRepresentationContext.h>
#include <ifcpp/IFC4/include/IfcGloballyUniqueId.h>
#include <ifcpp/IFC4/include/IfcIdentifier.h>
#include <ifcpp/IFC4/include/IfcInteger.h>
#include <ifcpp/IFC4/include/IfcInternalOrExternalEnum.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcLocalPlacement.h>
#include <ifcpp/IFC4/include/IfcNormalisedRatioMeasure.h>
#include <ifcpp/IFC4/include/IfcObjectDefinition.h>
#include <ifcpp/IFC4/include/IfcOpeningElement.h>
#include <ifcpp/IFC4/include/IfcOpeningElementTypeEnum.h>
#include <ifcpp/IFC4/include/IfcPhysicalOrVirtualEnum.h>
#include <ifcpp/IFC4/include/IfcPolyline.h>
#include <ifcpp/IFC4/include/IfcPositiveInteger.h>
#include <ifcpp/IFC4/include/IfcPositiveLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcProductDefinitionShape.h>
#include <ifcpp/IFC4/include/IfcProfileTypeEnum.h>
#include <ifcpp/IFC4/include/IfcProject.h>
#include <ifcpp/IFC4/include/IfcPropertySet.h>
#include <ifcpp/IFC4/include/IfcPropertySingleValue.h>
#include <ifcpp/IFC4/include/IfcQuantityArea.h>
#include <ifcpp/IFC4/include/IfcQuantityLength.h>
#include <ifcpp/IFC4/include/IfcQuantityVolume.h>
#include <ifcpp/IFC4/include/IfcReal.h>
#include <ifcpp/IFC4/include/IfcRelAggregates.h>
#include <ifcpp/IFC4/include/IfcRelConnectsPathElements.h>
#include <ifcpp/IFC4/include/IfcRelContainedInSpatialStructure.h>
#include <ifcpp/IFC4/include/IfcRelDefinesByProperties.h>
#include <ifcpp/IFC4/include/IfcRelFillsElement.h>
#include <ifcpp/IFC4/include/IfcRelSpaceBoundary.h>
#include <ifcpp/IFC4/include/IfcRelVoidsElement.h>
#include <ifcpp/IFC4/include/IfcSIUnit.h>
#include <ifcpp/IFC4/include/IfcSIUnitName.h>
#include <ifcpp/IFC4/include/IfcShapeRepresentation.h>
#include <ifcpp/IFC4/include/IfcSite.h>
#include <ifcpp/IFC4/include/IfcSlab.h>
#include <ifcpp/IFC4/include/IfcSlabTypeEnum.h>
#include <ifcpp/IFC4/include/IfcSpace.h>
#include <ifcpp/IFC4/include/IfcSpaceTypeEnum.h>
#include <ifcpp/IFC4/include/IfcText.h>
#include <ifcpp/IFC4/include/IfcTriangulatedFaceSet.h>
#include <ifcpp/IFC4/include/IfcUnitAssignment.h>
#include <ifcpp/IFC4/include/IfcUnitEnum.h>
#include <ifcpp/IFC4/include/IfcVolumeMeasure.h>
#include <ifcpp/IFC4/include/IfcWall.h>
#include <ifcpp/IFC4/include/IfcWindow.h>
#include <ifcpp/IFC4/include/IfcWindowTypeEnum.h>
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/writer/WriterSTEP.h>

#include <sstream>

#include "ifc_module.h"

namespace holo {
namespace {

template <class T>
using Ptr = std::shared_ptr<T>;

// IFC++ holds text as wide strings; ours is UTF-8 (a scan's file name may be
// anything). Decoded by hand: the standard's converters are deprecated, and
// a malformed byte becomes U+FFFD rather than an exception.
std::wstring wide(const std::string& s) {
  std::wstring out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80         ? 0
                      : (c >> 5) == 6  ? 1
                      : (c >> 4) == 14 ? 2
                      : (c >> 3) == 30 ? 3
                                       : -1;
    if (extra < 0 || (extra > 0 && i + size_t(extra) >= s.size())) {
      out.push_back(L'\uFFFD');
      ++i;
      continue;
    }
    uint32_t code = extra == 0 ? c : c & (0x3f >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(s[i + size_t(k)]);
      ok = ok && (d >> 6) == 2;
      code = (code << 6) | (d & 0x3f);
    }
    out.push_back(ok ? wchar_t(code) : L'\uFFFD');
    i += ok ? size_t(extra) + 1 : 1;
  }
  return out;
}

// A door or window's leaf, drawn in the middle of its wall: m thick.
constexpr double kLeafDepth = 0.05;
// How far an opening's void reaches past both faces of its wall, m: a void
// flush with a face leaves a sliver in a boolean subtraction.
constexpr double kVoidOverhang = 0.05;

class IfcBuild {
 public:
  explicit IfcBuild(const BimModel& bim) : bim_(bim), model_(std::make_shared<BuildingModel>()) {}
  Ptr<BuildingModel> build();

 private:
  template <class T>
  Ptr<T> add() {
    auto e = std::make_shared<T>();
    model_->insertEntity(e);
    return e;
  }
  // GlobalId and name of any rooted entity (IfcRoot's attributes).
  template <class T>
  Ptr<T> rooted(const std::string& key, const std::string& name = "") {
    auto e = add<T>();
    e->m_GlobalId = std::make_shared<IfcGloballyUniqueId>(wide(ifc_global_id(bim_.seed, key)));
    if (!name.empty()) e->m_Name = std::make_shared<IfcLabel>(wide(name));
    return e;
  }
  Ptr<IfcCartesianPoint> point(std::initializer_list<double> xyz);
  Ptr<IfcDirection> direction(std::initializer_list<double> xyz);
  Ptr<IfcAxis2Placement3D> axes(double x, double y, double z, const V2& along = {1, 0});
  Ptr<IfcLocalPlacement> placement(const Ptr<IfcLocalPlacement>& rel, double x, double y, double z,
                                   const V2& along = {1, 0});
  Ptr<IfcExtrudedAreaSolid> extrusion(const Ring& profile, double base, double depth);
  Ptr<IfcProductDefinitionShape> shape(const std::vector<Ptr<IfcShapeRepresentation>>& reps);
  Ptr<IfcShapeRepresentation> body(const Ptr<IfcRepresentationItem>& item, const char* type);
  Ptr<IfcShapeRepresentation> axis(const V2& a, const V2& b);

  void units(const Ptr<IfcProject>& project);
  void spatial_tree();
  void spaces();
  void walls();
  void wall_connections();
  void openings();
  void slabs();
  void objects();
  void bounds(const Ptr<IfcElement>& element, const std::string& id);
  void contain();

  void quantities(const Ptr<IfcObjectDefinition>& of, const std::string& id, const std::string& set,
                  const std::vector<std::pair<const char*, double>>& lengths,
                  const std::vector<std::pair<const char*, double>>& areas,
                  const std::vector<std::pair<const char*, double>>& volumes);
  void properties(const Ptr<IfcObjectDefinition>& of, const std::string& id, const std::string& set,
                  const std::vector<Ptr<IfcPropertySingleValue>>& values);
  Ptr<IfcPropertySingleValue> property(const char* name, const Ptr<IfcValue>& value);

  const BimModel& bim_;
  Ptr<BuildingModel> model_;
  Ptr<IfcGeometricRepresentationContext> context_;
  Ptr<IfcCartesianPoint> origin_;
  Ptr<IfcDirection> up_;
  Ptr<IfcLocalPlacement> site_place_, building_place_, storey_place_;
  Ptr<IfcBuildingStorey> storey_;
  std::vector<Ptr<IfcSpace>> spaces_;
  std::vector<Ptr<IfcWall>> walls_;
  std::vector<Ptr<IfcLocalPlacement>> wall_places_;
  std::vector<Ptr<IfcProduct>> contained_;
};

Ptr<IfcCartesianPoint> IfcBuild::point(std::initializer_list<double> xyz) {
  auto p = add<IfcCartesianPoint>();
  for (double v : xyz) p->m_Coordinates.push_back(std::make_shared<IfcLengthMeasure>(v));
  return p;
}

Ptr<IfcDirection> IfcBuild::direction(std::initializer_list<double> xyz) {
  auto d = add<IfcDirection>();
  for (double v : xyz) d->m_DirectionRatios.push_back(std::make_shared<IfcReal>(v));
  return d;
}

// Axes at (x, y, z), Z up, X along `along` (the plan's X when that is it:
// the attributes left unset, IFC's default).
Ptr<IfcAxis2Placement3D> IfcBuild::axes(double x, double y, double z, const V2& along) {
  auto a = add<IfcAxis2Placement3D>();
  a->m_Location = x == 0 && y == 0 && z == 0 ? origin_ : point({x, y, z});
  if (along != V2(1, 0)) {
    a->m_Axis = up_;
    a->m_RefDirection = direction({along.x(), along.y(), 0});
  }
  return a;
}

Ptr<IfcLocalPlacement> IfcBuild::placement(const Ptr<IfcLocalPlacement>& rel, double x, double y,
                                           double z, const V2& along) {
  auto p = add<IfcLocalPlacement>();
  p->m_PlacementRelTo = rel;
  p->m_RelativePlacement = axes(x, y, z, along);
  return p;
}

// A closed profile (its corners in the placement's x, y) swept up from
// z = base by depth.
Ptr<IfcExtrudedAreaSolid> IfcBuild::extrusion(const Ring& profile, double base, double depth) {
  auto line = add<IfcPolyline>();
  for (const V2& q : profile) line->m_Points.push_back(point({q.x(), q.y()}));
  line->m_Points.push_back(line->m_Points.front());  // IFC's closed polyline repeats its start
  auto area = add<IfcArbitraryClosedProfileDef>();
  area->m_ProfileType = std::make_shared<IfcProfileTypeEnum>(IfcProfileTypeEnum::ENUM_AREA);
  area->m_OuterCurve = line;
  auto solid = add<IfcExtrudedAreaSolid>();
  solid->m_SweptArea = area;
  solid->m_Position = axes(0, 0, base);
  solid->m_ExtrudedDirection = up_;
  solid->m_Depth = std::make_shared<IfcPositiveLengthMeasure>(depth);
  return solid;
}

Ptr<IfcShapeRepresentation> IfcBuild::body(const Ptr<IfcRepresentationItem>& item,
                                           const char* type) {
  auto r = add<IfcShapeRepresentation>();
  r->m_ContextOfItems = context_;
  r->m_RepresentationIdentifier = std::make_shared<IfcLabel>(L"Body");
  r->m_RepresentationType = std::make_shared<IfcLabel>(wide(type));
  r->m_Items.push_back(item);
  return r;
}

Ptr<IfcShapeRepresentation> IfcBuild::axis(const V2& a, const V2& b) {
  auto line = add<IfcPolyline>();
  line->m_Points = {point({a.x(), a.y()}), point({b.x(), b.y()})};
  auto r = add<IfcShapeRepresentation>();
  r->m_ContextOfItems = context_;
  r->m_RepresentationIdentifier = std::make_shared<IfcLabel>(L"Axis");
  r->m_RepresentationType = std::make_shared<IfcLabel>(L"Curve2D");
  r->m_Items.push_back(line);
  return r;
}

Ptr<IfcProductDefinitionShape> IfcBuild::shape(
    const std::vector<Ptr<IfcShapeRepresentation>>& reps) {
  auto s = add<IfcProductDefinitionShape>();
  for (const auto& r : reps) s->m_Representations.push_back(r);
  return s;
}

void IfcBuild::units(const Ptr<IfcProject>& project) {
  auto assignment = add<IfcUnitAssignment>();
  auto unit = [&](IfcUnitEnum::IfcUnitEnumEnum type, IfcSIUnitName::IfcSIUnitNameEnum name) {
    auto u = add<IfcSIUnit>();
    u->m_UnitType = std::make_shared<IfcUnitEnum>(type);
    u->m_Name = std::make_shared<IfcSIUnitName>(name);
    assignment->m_Units.push_back(u);
  };
  unit(IfcUnitEnum::ENUM_LENGTHUNIT, IfcSIUnitName::ENUM_METRE);
  unit(IfcUnitEnum::ENUM_AREAUNIT, IfcSIUnitName::ENUM_SQUARE_METRE);
  unit(IfcUnitEnum::ENUM_VOLUMEUNIT, IfcSIUnitName::ENUM_CUBIC_METRE);
  unit(IfcUnitEnum::ENUM_PLANEANGLEUNIT, IfcSIUnitName::ENUM_RADIAN);
  project->m_UnitsInContext = assignment;
}

void IfcBuild::spatial_tree() {
  auto project = rooted<IfcProject>("project", bim_.name);
  project->m_LongName = std::make_shared<IfcLabel>(L"holorecon room model");
  origin_ = point({0, 0, 0});
  up_ = direction({0, 0, 1});
  context_ = add<IfcGeometricRepresentationContext>();
  context_->m_ContextType = std::make_shared<IfcLabel>(L"Model");
  context_->m_CoordinateSpaceDimension = std::make_shared<IfcDimensionCount>(3);
  context_->m_Precision = std::make_shared<IfcReal>(1e-5);
  context_->m_WorldCoordinateSystem = axes(0, 0, 0);
  project->m_RepresentationContexts.push_back(context_);
  units(project);
  auto site = rooted<IfcSite>("site", "Site");
  auto building = rooted<IfcBuilding>("building", "Building");
  storey_ = rooted<IfcBuildingStorey>("storey", "Storey");
  site_place_ = placement(nullptr, 0, 0, 0);
  building_place_ = placement(site_place_, 0, 0, 0);
  storey_place_ = placement(building_place_, 0, 0, bim_.elevation);
  site->m_ObjectPlacement = site_place_;
  building->m_ObjectPlacement = building_place_;
  storey_->m_ObjectPlacement = storey_place_;
  storey_->m_Elevation = std::make_shared<IfcLengthMeasure>(bim_.elevation);
  const auto element =
      std::make_shared<IfcElementCompositionEnum>(IfcElementCompositionEnum::ENUM_ELEMENT);
  site->m_CompositionType = building->m_CompositionType = storey_->m_CompositionType = element;
  auto aggregate = [&](const std::string& key, const Ptr<IfcObjectDefinition>& whole,
                       const Ptr<IfcObjectDefinition>& part) {
    auto r = rooted<IfcRelAggregates>(key);
    r->m_RelatingObject = whole;
    r->m_RelatedObjects.push_back(part);
  };
  aggregate("aggregates/project", project, site);
  aggregate("aggregates/site", site, building);
  aggregate("aggregates/building", building, storey_);
}

void IfcBuild::quantities(const Ptr<IfcObjectDefinition>& of, const std::string& id,
                          const std::string& set,
                          const std::vector<std::pair<const char*, double>>& lengths,
                          const std::vector<std::pair<const char*, double>>& areas,
                          const std::vector<std::pair<const char*, double>>& volumes) {
  auto q = rooted<IfcElementQuantity>("quantities/" + id, set);
  for (const auto& [name, v] : lengths) {
    auto l = add<IfcQuantityLength>();
    l->m_Name = std::make_shared<IfcLabel>(wide(name));
    l->m_LengthValue = std::make_shared<IfcLengthMeasure>(v);
    q->m_Quantities.push_back(l);
  }
  for (const auto& [name, v] : areas) {
    auto a = add<IfcQuantityArea>();
    a->m_Name = std::make_shared<IfcLabel>(wide(name));
    a->m_AreaValue = std::make_shared<IfcAreaMeasure>(v);
    q->m_Quantities.push_back(a);
  }
  for (const auto& [name, v] : volumes) {
    auto a = add<IfcQuantityVolume>();
    a->m_Name = std::make_shared<IfcLabel>(wide(name));
    a->m_VolumeValue = std::make_shared<IfcVolumeMeasure>(v);
    q->m_Quantities.push_back(a);
  }
  auto rel = rooted<IfcRelDefinesByProperties>("defines/quantities/" + id);
  rel->m_RelatedObjects.push_back(of);
  rel->m_RelatingPropertyDefinition = q;
}

Ptr<IfcPropertySingleValue> IfcBuild::property(const char* name, const Ptr<IfcValue>& value) {
  auto p = add<IfcPropertySingleValue>();
  p->m_Name = std::make_shared<IfcIdentifier>(wide(name));
  p->m_NominalValue = value;  // none: the value is not known
  return p;
}

void IfcBuild::properties(const Ptr<IfcObjectDefinition>& of, const std::string& id,
                          const std::string& set,
                          const std::vector<Ptr<IfcPropertySingleValue>>& values) {
  auto ps = rooted<IfcPropertySet>("properties/" + set + "/" + id, set);
  for (const auto& v : values) ps->m_HasProperties.push_back(v);
  auto rel = rooted<IfcRelDefinesByProperties>("defines/" + set + "/" + id);
  rel->m_RelatedObjects.push_back(of);
  rel->m_RelatingPropertyDefinition = ps;
}

void IfcBuild::spaces() {
  for (const BimSpace& s : bim_.spaces) {
    auto space = rooted<IfcSpace>(s.id, s.id);
    space->m_CompositionType =
        std::make_shared<IfcElementCompositionEnum>(IfcElementCompositionEnum::ENUM_ELEMENT);
    space->m_PredefinedType = std::make_shared<IfcSpaceTypeEnum>(IfcSpaceTypeEnum::ENUM_SPACE);
    space->m_ObjectPlacement = placement(storey_place_, 0, 0, 0);
    space->m_Representation = shape({body(extrusion(s.outline, 0, s.height), "SweptSolid")});
    quantities(space, s.id, "Qto_SpaceBaseQuantities",
               {{"Height", s.height}, {"GrossPerimeter", s.perimeter}},
               {{"GrossFloorArea", s.area}, {"NetFloorArea", s.area}},
               {{"GrossVolume", s.volume}, {"NetVolume", s.volume}});
    spaces_.push_back(space);
  }
  if (spaces_.empty()) return;
  auto r = rooted<IfcRelAggregates>("aggregates/storey");
  r->m_RelatingObject = storey_;
  for (const auto& s : spaces_) r->m_RelatedObjects.push_back(s);
}

// A wall's own frame: at its a, x along it, y into the room (left of a -> b).
struct WallFrame {
  V2 a, x, y;
  explicit WallFrame(const BimWall& w)
      : a(w.a),
        x((w.b - w.a).normalized()),
        y(-(w.b - w.a).normalized().y(), (w.b - w.a).normalized().x()) {}
  V2 local(const V2& q) const { return {(q - a).dot(x), (q - a).dot(y)}; }
};

Ring rectangle(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

void IfcBuild::walls() {
  for (size_t i = 0; i < bim_.walls.size(); ++i) {
    const BimWall& w = bim_.walls[i];
    const WallFrame f(w);
    Ring profile;
    for (const V2& q : w.body) profile.push_back(f.local(q));
    auto wall = rooted<IfcWall>(w.id, w.id);
    wall_places_.push_back(placement(storey_place_, w.a.x(), w.a.y(), 0, f.x));
    wall->m_ObjectPlacement = wall_places_.back();
    wall->m_Representation =
        shape({axis({0, 0}, {w.length(), 0}), body(extrusion(profile, 0, w.height), "SweptSolid")});
    double voids = 0;
    for (const BimOpening& o : bim_.openings)
      if (o.wall == i) voids += o.width * (std::min(o.head, w.height) - std::max(o.sill, 0.0));
    const double gross = std::abs(signed_area(w.body)) * w.height;
    quantities(
        wall, w.id, "Qto_WallBaseQuantities",
        {{"Length", w.length()}, {"Width", w.thickness}, {"Height", w.height}},
        {{"GrossSideArea", w.length() * w.height}, {"NetSideArea", w.length() * w.height - voids}},
        {{"GrossVolume", gross}, {"NetVolume", gross - voids * w.thickness}});
    properties(wall, w.id, "Pset_WallCommon", {property("IsExternal", nullptr)});
    properties(wall, w.id, "Holorecon_Scan",
               {property("Label", std::make_shared<IfcLabel>(wide(w.label))),
                property("Seen", std::make_shared<IfcBoolean>(w.kind != EdgeKind::kGap)),
                property("SeenShare", std::make_shared<IfcNormalisedRatioMeasure>(w.seen)),
                property("Drawn", std::make_shared<IfcBoolean>(w.kind == EdgeKind::kDrawn)),
                property("ThicknessMeasured", std::make_shared<IfcBoolean>(w.measured))});
    walls_.push_back(wall);
    contained_.push_back(wall);
  }
  wall_connections();
}

// Each wall's end joins the next one's start: the outline's corners.
void IfcBuild::wall_connections() {
  const size_t n = walls_.size();
  for (size_t i = 0; n > 1 && i < n; ++i) {
    const size_t j = (i + 1) % n;
    auto c =
        rooted<IfcRelConnectsPathElements>("connects/" + bim_.walls[i].id + "/" + bim_.walls[j].id);
    c->m_RelatingElement = walls_[i];
    c->m_RelatedElement = walls_[j];
    c->m_RelatingConnectionType =
        std::make_shared<IfcConnectionTypeEnum>(IfcConnectionTypeEnum::ENUM_ATEND);
    c->m_RelatedConnectionType =
        std::make_shared<IfcConnectionTypeEnum>(IfcConnectionTypeEnum::ENUM_ATSTART);
  }
}

void IfcBuild::openings() {
  for (const BimOpening& o : bim_.openings) {
    if (o.wall >= walls_.size()) continue;
    const BimWall& w = bim_.walls[o.wall];
    const double x0 = o.offset, x1 = o.offset + o.width, height = o.head - o.sill;
    auto hole = rooted<IfcOpeningElement>("opening/" + o.id, "opening of " + o.id);
    hole->m_PredefinedType =
        std::make_shared<IfcOpeningElementTypeEnum>(IfcOpeningElementTypeEnum::ENUM_OPENING);
    const auto hole_place = placement(wall_places_[o.wall], 0, 0, 0);
    hole->m_ObjectPlacement = hole_place;
    hole->m_Representation = shape({body(
        extrusion(rectangle(x0, x1, -w.thickness - kVoidOverhang, kVoidOverhang), o.sill, height),
        "SweptSolid")});
    auto voids = rooted<IfcRelVoidsElement>("voids/" + o.id);
    voids->m_RelatingBuildingElement = walls_[o.wall];
    voids->m_RelatedOpeningElement = hole;
    Ptr<IfcElement> filling;
    const double mid = -w.thickness / 2;
    const auto leaf = shape({body(
        extrusion(rectangle(x0, x1, mid - kLeafDepth / 2, mid + kLeafDepth / 2), o.sill, height),
        "SweptSolid")});
    if (o.door) {
      auto door = rooted<IfcDoor>(o.id, o.id);
      door->m_PredefinedType = std::make_shared<IfcDoorTypeEnum>(IfcDoorTypeEnum::ENUM_DOOR);
      door->m_OverallWidth = std::make_shared<IfcPositiveLengthMeasure>(o.width);
      door->m_OverallHeight = std::make_shared<IfcPositiveLengthMeasure>(height);
      filling = door;
    } else {
      auto window = rooted<IfcWindow>(o.id, o.id);
      window->m_PredefinedType =
          std::make_shared<IfcWindowTypeEnum>(IfcWindowTypeEnum::ENUM_WINDOW);
      window->m_OverallWidth = std::make_shared<IfcPositiveLengthMeasure>(o.width);
      window->m_OverallHeight = std::make_shared<IfcPositiveLengthMeasure>(height);
      filling = window;
    }
    filling->m_ObjectPlacement = placement(hole_place, 0, 0, 0);
    filling->m_Representation = leaf;
    quantities(filling, o.id, o.door ? "Qto_DoorBaseQuantities" : "Qto_WindowBaseQuantities",
               {{"Width", o.width}, {"Height", height}}, {}, {});
    auto fills = rooted<IfcRelFillsElement>("fills/" + o.id);
    fills->m_RelatingOpeningElement = hole;
    fills->m_RelatedBuildingElement = filling;
    contained_.push_back(filling);
  }
}

void IfcBuild::slabs() {
  for (const BimSlab& s : bim_.slabs) {
    auto slab = rooted<IfcSlab>(s.id, s.id);
    slab->m_PredefinedType = std::make_shared<IfcSlabTypeEnum>(IfcSlabTypeEnum::ENUM_FLOOR);
    slab->m_ObjectPlacement = placement(storey_place_, 0, 0, 0);
    slab->m_Representation = shape({body(extrusion(s.outline, s.base, s.thickness), "SweptSolid")});
    const double area = std::abs(signed_area(s.outline));
    quantities(slab, s.id, "Qto_SlabBaseQuantities", {{"Width", s.thickness}},
               {{"GrossArea", area}}, {{"GrossVolume", area * s.thickness}});
    contained_.push_back(slab);
    bounds(slab, s.id);
  }
}

void IfcBuild::objects() {
  for (const BimObject& o : bim_.objects) {
    auto points = add<IfcCartesianPointList3D>();
    points->m_CoordList.reserve(o.vertices.size());
    for (const Vec3d& v : o.vertices)
      points->m_CoordList.push_back({std::make_shared<IfcLengthMeasure>(v.x()),
                                     std::make_shared<IfcLengthMeasure>(v.y()),
                                     std::make_shared<IfcLengthMeasure>(v.z())});
    auto faces = add<IfcTriangulatedFaceSet>();
    faces->m_Coordinates = points;
    faces->m_CoordIndex.reserve(o.triangles.size());
    for (const auto& t : o.triangles)  // IFC counts from 1
      faces->m_CoordIndex.push_back({std::make_shared<IfcPositiveInteger>(int(t[0]) + 1),
                                     std::make_shared<IfcPositiveInteger>(int(t[1]) + 1),
                                     std::make_shared<IfcPositiveInteger>(int(t[2]) + 1)});
    Ptr<IfcElement> e;
    if (o.pillar) {
      auto c = rooted<IfcColumn>(o.id, o.id);
      c->m_PredefinedType = std::make_shared<IfcColumnTypeEnum>(IfcColumnTypeEnum::ENUM_COLUMN);
      e = c;
    } else {
      e = rooted<IfcFurnishingElement>(o.id, o.id);
    }
    e->m_ObjectPlacement = placement(storey_place_, 0, 0, 0);
    e->m_Representation = shape({body(faces, "Tessellation")});
    contained_.push_back(e);
  }
}

// The first space (the shell's room) is bounded by its walls and slabs.
void IfcBuild::bounds(const Ptr<IfcElement>& element, const std::string& id) {
  if (spaces_.empty()) return;
  auto b = rooted<IfcRelSpaceBoundary>("boundary/" + bim_.spaces.front().id + "/" + id);
  b->m_RelatingSpace = spaces_.front();
  b->m_RelatedBuildingElement = element;
  b->m_PhysicalOrVirtualBoundary =
      std::make_shared<IfcPhysicalOrVirtualEnum>(IfcPhysicalOrVirtualEnum::ENUM_PHYSICAL);
  b->m_InternalOrExternalBoundary =
      std::make_shared<IfcInternalOrExternalEnum>(IfcInternalOrExternalEnum::ENUM_NOTDEFINED);
}

void IfcBuild::contain() {
  for (size_t i = 0; i < walls_.size(); ++i) bounds(walls_[i], bim_.walls[i].id);
  if (contained_.empty()) return;
  auto r = rooted<IfcRelContainedInSpatialStructure>("contains/storey");
  r->m_RelatingStructure = storey_;
  r->m_RelatedElements = contained_;
}

Ptr<BuildingModel> IfcBuild::build() {
  spatial_tree();
  spaces();
  walls();
  openings();
  slabs();
  objects();
  contain();
  return model_;
}

// The STEP header: what the file is, named and dated by the model (not the
// clock: the same model gives the same bytes).
std::wstring header(const BimModel& m) {
  auto quoted = [](const std::string& s) {
    std::string q;
    for (char c : s)  // printable ASCII only: STEP escapes the rest, a header needs none
      q += c == '\''              ? std::string("''")
           : c < 0x20 || c > 0x7e ? std::string("_")
                                  : std::string(1, c);
    return "'" + q + "'";
  };
  const std::string h =
      "HEADER;\nFILE_DESCRIPTION(('ViewDefinition [DesignTransferView]'),'2;1');\n"
      "FILE_NAME(" +
      quoted(m.file_name) + "," + quoted(m.timestamp) +
      ",(''),(''),'IFC++','holorecon','');\nFILE_SCHEMA(('IFC4'));\nENDSEC;\n";
  return wide(h);
}

// IFC++ writes `$` (unset) for two things IFC4 spells otherwise: an SI
// unit's derived Dimensions (`*`) and the empty lists of a path connection's
// priorities (`()`: the attributes are required). Put right in the text, on
// those entities' lines only.
void fix_writer_gaps(std::string& text) {
  auto fix = [&](const std::string& entity, const std::string& from, const std::string& to) {
    for (size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1)) {
      const size_t end = text.find('\n', at);
      const size_t hit = text.find(from, at);
      if (hit != std::string::npos && hit < end) text.replace(hit, from.size(), to);
    }
  };
  fix("= IFCSIUNIT(", "IFCSIUNIT($,", "IFCSIUNIT(*,");
  fix("= IFCRELCONNECTSPATHELEMENTS(", ",$,$,.AT", ",(),(),.AT");
}

}  // namespace

std::string ifc_step_text(const BimModel& model) {
  IfcBuild b(model);
  Ptr<BuildingModel> m = b.build();
  m->setFileHeader(header(model));
  std::stringstream out;
  WriterSTEP().writeModelToStream(out, m);
  std::string text = out.str();
  fix_writer_gaps(text);
  return text;
}

}  // namespace holo
