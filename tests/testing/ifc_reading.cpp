#include "ifc_reading.h"

#include <ifcpp/IFC4/include/IfcAreaMeasure.h>
#include <ifcpp/IFC4/include/IfcElement.h>
#include <ifcpp/IFC4/include/IfcElementQuantity.h>
#include <ifcpp/IFC4/include/IfcGloballyUniqueId.h>
#include <ifcpp/IFC4/include/IfcIdentifier.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcObjectDefinition.h>
#include <ifcpp/IFC4/include/IfcOpeningElement.h>
#include <ifcpp/IFC4/include/IfcProduct.h>
#include <ifcpp/IFC4/include/IfcPropertySet.h>
#include <ifcpp/IFC4/include/IfcPropertySingleValue.h>
#include <ifcpp/IFC4/include/IfcQuantityArea.h>
#include <ifcpp/IFC4/include/IfcQuantityLength.h>
#include <ifcpp/IFC4/include/IfcQuantityVolume.h>
#include <ifcpp/IFC4/include/IfcRelAggregates.h>
#include <ifcpp/IFC4/include/IfcRelConnectsPathElements.h>
#include <ifcpp/IFC4/include/IfcRelContainedInSpatialStructure.h>
#include <ifcpp/IFC4/include/IfcRelDefinesByProperties.h>
#include <ifcpp/IFC4/include/IfcRelFillsElement.h>
#include <ifcpp/IFC4/include/IfcRelSpaceBoundary.h>
#include <ifcpp/IFC4/include/IfcRelVoidsElement.h>
#include <ifcpp/IFC4/include/IfcRoot.h>
#include <ifcpp/IFC4/include/IfcSpace.h>
#include <ifcpp/IFC4/include/IfcSpatialElement.h>
#include <ifcpp/IFC4/include/IfcVolumeMeasure.h>
#include <ifcpp/geometry/Carve/GeometryConverter.h>
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/reader/ReaderSTEP.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace holo::testing {
namespace {

std::string narrow(const std::wstring& w) {
  std::string s;
  for (wchar_t c : w) s += c < 0x80 ? char(c) : '?';
  return s;
}

template <class T>
std::string name_of(const std::shared_ptr<T>& e) {
  const auto root = std::dynamic_pointer_cast<IfcRoot>(e);
  return root && root->m_Name ? narrow(root->m_Name->m_value) : "";
}

void read_relations(const std::shared_ptr<BuildingEntity>& e, IfcReading& r) {
  if (auto v = std::dynamic_pointer_cast<IfcRelVoidsElement>(e))
    r.voids.emplace_back(name_of(v->m_RelatingBuildingElement),
                         name_of(v->m_RelatedOpeningElement));
  if (auto f = std::dynamic_pointer_cast<IfcRelFillsElement>(e))
    r.fills.emplace_back(name_of(f->m_RelatingOpeningElement),
                         name_of(f->m_RelatedBuildingElement));
  if (auto b = std::dynamic_pointer_cast<IfcRelSpaceBoundary>(e))
    r.boundaries.emplace_back(name_of(std::dynamic_pointer_cast<IfcSpace>(b->m_RelatingSpace)),
                              name_of(b->m_RelatedBuildingElement));
  if (auto c = std::dynamic_pointer_cast<IfcRelConnectsPathElements>(e))
    r.connections.emplace_back(name_of(c->m_RelatingElement), name_of(c->m_RelatedElement));
  if (auto a = std::dynamic_pointer_cast<IfcRelAggregates>(e))
    for (const auto& part : a->m_RelatedObjects)
      r.aggregates.emplace_back(name_of(a->m_RelatingObject), name_of(part));
  if (auto c = std::dynamic_pointer_cast<IfcRelContainedInSpatialStructure>(e))
    for (const auto& el : c->m_RelatedElements) r.contained.insert(name_of(el));
}

void read_definitions(const std::shared_ptr<BuildingEntity>& e, IfcReading& r) {
  const auto d = std::dynamic_pointer_cast<IfcRelDefinesByProperties>(e);
  if (!d) return;
  for (const auto& of : d->m_RelatedObjects) {
    const std::string name = name_of(of);
    if (auto q = std::dynamic_pointer_cast<IfcElementQuantity>(d->m_RelatingPropertyDefinition)) {
      const std::string set = name_of(q);
      for (const auto& quantity : q->m_Quantities) {
        const std::string key = set + "." + narrow(quantity->m_Name->m_value);
        if (auto l = std::dynamic_pointer_cast<IfcQuantityLength>(quantity))
          r.quantities[name][key] = l->m_LengthValue->m_value;
        if (auto a = std::dynamic_pointer_cast<IfcQuantityArea>(quantity))
          r.quantities[name][key] = a->m_AreaValue->m_value;
        if (auto v = std::dynamic_pointer_cast<IfcQuantityVolume>(quantity))
          r.quantities[name][key] = v->m_VolumeValue->m_value;
      }
    }
    if (auto ps = std::dynamic_pointer_cast<IfcPropertySet>(d->m_RelatingPropertyDefinition))
      for (const auto& p : ps->m_HasProperties)
        if (auto v = std::dynamic_pointer_cast<IfcPropertySingleValue>(p))
          r.properties[name][name_of(ps) + "." + narrow(v->m_Name->m_value)] =
              v->m_NominalValue ? narrow(v->m_NominalValue->toString()) : "";
  }
}

// The element's own STEP line and those of all it refers to, by entity id.
std::string subtree_text(const std::shared_ptr<BuildingEntity>& e) {
  std::map<BuildingEntity*, std::shared_ptr<BuildingEntity>> deps;
  BuildingModel::collectDependentEntities(e, deps);
  std::map<int, std::string> lines;
  for (const auto& [ptr, dep] : deps) {
    std::stringstream s;
    dep->getStepLine(s);
    lines[dep->m_entity_id] = s.str();
  }
  std::stringstream own;
  e->getStepLine(own);
  lines[e->m_entity_id] = own.str();
  std::string out;
  for (const auto& [id, line] : lines) out += line + "\n";
  return out;
}

void read_geometry(std::shared_ptr<BuildingModel>& model, IfcReading& r) {
  GeometryConverter converter(model);
  converter.convertGeometry();
  for (auto& [id, shape] : converter.getShapeInputData()) {
    const std::string name = name_of(shape->m_ifc_object_definition.lock());
    double volume = 0;
    size_t faces = 0;
    for (auto& rep : shape->m_vec_representations)
      for (auto& item : rep->m_vec_item_data)
        for (auto& set : item->m_meshsets)
          for (auto* mesh : set->meshes) {
            volume += mesh->volume();
            faces += mesh->faces.size();
          }
    r.volume[name] += volume;
    r.faces[name] += faces;
  }
}

}  // namespace

IfcReading read_ifc(const std::string& path, bool geometry) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  IfcReading r;
  const size_t data = text.find("DATA;");
  r.header = text.substr(0, data);
  auto model = std::make_shared<BuildingModel>();
  ReaderSTEP().loadModelFromString(text, model);
  r.entities = model->getMapIfcEntities().size();
  for (const auto& [id, e] : model->getMapIfcEntities()) {
    ++r.count[e->className()];
    read_relations(e, r);
    read_definitions(e, r);
    // The named objects (project, spatial elements, products): not property
    // sets or relations, whose names repeat.
    const auto root = std::dynamic_pointer_cast<IfcObjectDefinition>(e);
    if (!root || !root->m_Name) continue;
    const std::string name = name_of(root);
    r.type_of[name] = e->className();
    r.global_id[name] = narrow(root->m_GlobalId->m_value);
    r.text[name] = subtree_text(e);
  }
  if (geometry) read_geometry(model, r);
  return r;
}

}  // namespace holo::testing
