// An exported IFC file read back with IFC++ (its STEP reader and its Carve
// geometry converter): what the tests assert on, as plain data keyed by the
// elements' names. IFC++'s headers stay in ifc_reading.cpp.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace holo::testing {

using NamePair = std::pair<std::string, std::string>;

struct IfcReading {
  size_t entities = 0;
  std::string header;                            // the STEP header as written
  std::map<std::string, size_t> count;           // by class: "IfcWall" -> 4
  std::map<std::string, std::string> type_of;    // element name -> its class
  std::map<std::string, std::string> global_id;  // element name -> its GlobalId
  std::vector<NamePair> voids;                   // (wall, the opening element's name)
  std::vector<NamePair> fills;                   // (opening element, door or window)
  std::vector<NamePair> boundaries;              // (space, element bounding it)
  std::vector<NamePair> connections;             // (relating wall, related wall)
  std::vector<NamePair> aggregates;              // (whole, part)
  std::set<std::string> contained;               // names contained in a storey
  // Element name -> "Qto_X.Quantity" -> value; -> "Pset.Property" -> its text
  // ("" for a property given no value).
  std::map<std::string, std::map<std::string, double>> quantities;
  std::map<std::string, std::map<std::string, std::string>> properties;
  // Element name -> the STEP lines of the element and of everything it refers
  // to (placement, representation, ...), sorted: equal when nothing of it changed.
  std::map<std::string, std::string> text;
  // Element name -> its solids' volume, openings subtracted (the geometry
  // converter's meshes), when read with geometry.
  std::map<std::string, double> volume;
  // Element name -> triangles of its meshes (the converter's), with geometry.
  std::map<std::string, size_t> faces;
};

// Throws std::runtime_error for a file that cannot be read.
IfcReading read_ifc(const std::string& path, bool geometry = false);

}  // namespace holo::testing
