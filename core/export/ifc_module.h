// What crosses the IFC module's boundary (libholorecon_ifc.so: IFC++'s
// entity classes and STEP writer, export/ifc_writer.cpp): the building model
// and the path in, an error as text out. IFC++ is a large library with a
// thousand entity classes: loaded only by a run that writes IFC. Same
// compiler on both sides.
#pragma once

#include <string>

#include "bim_model.h"

namespace holo {

using IfcFileWriter = void (*)(const BimModel& model, const std::string& path, std::string& error);
inline constexpr const char* kIfcModule = "libholorecon_ifc.so";
inline constexpr const char* kIfcSymbol = "holorecon_ifc_v1";

// The module's writer (ifc_writer.cpp): the model as IFC4 STEP text.
std::string ifc_step_text(const BimModel& model);

// Writes the model as an IFC4 STEP file, atomically, by the module (loaded on
// first use: ifc_file.cpp); throws holo::Error naming the file for a number
// that is not finite or of a room's size, or a failed write.
void write_ifc(const BimModel& model, const std::string& path);

}  // namespace holo
