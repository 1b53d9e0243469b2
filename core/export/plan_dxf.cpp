// The floor plan as DXF (AutoCAD 2000, dxflib), in metres ($INSUNITS 6), for
// CAD: per room one closed polyline along the walls' inner faces (layer
// WALLS) and one along their outer faces (WALLS_OUTER); one line per opening
// across its gap (DOORS, WINDOWS); an aligned dimension per wall (DIMENSIONS,
// its value measured by the CAD program from the wall's ends); each room's
// name, area and ceiling height and a title (TEXT).
#include <dxflib/dl_dxf.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "error.h"
#include "io/atomic_file.h"
#include "plan_module.h"

namespace holo {
namespace {

const char* const kLayers[] = {"0",       "WALLS",      "WALLS_OUTER", "DOORS",
                               "WINDOWS", "DIMENSIONS", "TEXT"};

void tables(DL_Dxf& dxf, DL_WriterA& dw) {
  dw.sectionTables();
  dxf.writeVPort(dw);
  dw.tableLinetypes(3);
  dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  dw.tableLayers(int(std::size(kLayers)));
  for (const char* layer : kLayers)
    dxf.writeLayer(dw, DL_LayerData(layer, 0), DL_Attributes("", 7, -1, 25, "CONTINUOUS"));
  dw.tableEnd();
  dw.tableStyle(1);
  DL_StyleData style("Standard", 0, 0.0, 1.0, 0.0, 0, 0.2, "txt", "");
  style.bold = false;
  style.italic = false;
  dxf.writeStyle(dw, style);
  dw.tableEnd();
  dxf.writeView(dw);
  dxf.writeUcs(dw);
  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();
  // Arrows, gaps and text in metres (0.1 m text): the drawing is at 1:1.
  dxf.writeDimStyle(dw, 0.08, 0.05, 0.05, 0.05, 0.1);
  dxf.writeBlockRecord(dw);
  dw.tableEnd();
  dw.sectionEnd();
  dw.sectionBlocks();
  for (const char* b : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
    dxf.writeBlock(dw, DL_BlockData(b, 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(dw, b);
  }
  dw.sectionEnd();
}

void ring(DL_Dxf& dxf, DL_WriterA& dw, const Ring& r, const char* layer) {
  const DL_Attributes at(layer, 256, -1, -1, "BYLAYER");
  dxf.writePolyline(dw, DL_PolylineData(int(r.size()), 0, 0, 1), at);  // flag 1: closed
  for (const V2& q : r) dxf.writeVertex(dw, DL_VertexData(q.x(), q.y(), 0.0, 0.0));
  dxf.writePolylineEnd(dw);
}

// Middle-centred text (group 72 = 1, 73 = 2), `height` metres.
void label(DL_Dxf& dxf, DL_WriterA& dw, const std::string& s, const V2& at, double height) {
  dxf.writeText(dw,
                DL_TextData(at.x(), at.y(), 0.0, at.x(), at.y(), 0.0, height, 1.0, 0, 1, 2, s,
                            "Standard", 0.0),
                DL_Attributes("TEXT", 256, -1, -1, "BYLAYER"));
}

void entities(DL_Dxf& dxf, DL_WriterA& dw, const FloorPlan& plan) {
  dw.sectionEntities();
  for (const PlanRoom& r : plan.rooms) {
    ring(dxf, dw, r.outline, "WALLS");
    ring(dxf, dw, offset_ring(r.outline, plan.wall_thickness), "WALLS_OUTER");
    const DL_Attributes dim("DIMENSIONS", 256, -1, -1, "BYLAYER");
    for (const PlanWall& w : r.walls) {
      if (w.length < 0.05) continue;
      const V2 d = (w.b - w.a) / w.length, out(d.y(), -d.x());
      const V2 line = w.a + (plan.wall_thickness + 0.45) * out;  // where the dimension line runs
      // Type 1: aligned; the text ("") is the measured length.
      DL_DimensionData data(line.x(), line.y(), 0.0, 0.0, 0.0, 0.0, 1, 5, 1, 1.0, "", "Standard",
                            0.0, 1.0, 1.0);
      // dxflib 3.17's constructor leaves these unset, and writes them (codes
      // 74, 75): garbage that made two exports of one plan differ.
      data.arrow1Flipped = data.arrow2Flipped = false;
      dxf.writeDimAligned(dw, data, DL_DimAlignedData(w.a.x(), w.a.y(), 0.0, w.b.x(), w.b.y(), 0.0),
                          dim);
    }
    V2 c = V2::Zero();
    for (const V2& q : r.outline) c += q;
    c /= double(std::max<size_t>(r.outline.size(), 1));
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s  %.2f m2  ceiling %.2f m", r.id.c_str(), r.area,
                  plan.ceiling_height);
    label(dxf, dw, buf, c, 0.15);
  }
  for (const PlanOpening& o : plan.openings)
    dxf.writeLine(dw, DL_LineData(o.a.x(), o.a.y(), 0.0, o.b.x(), o.b.y(), 0.0),
                  DL_Attributes(o.door ? "DOORS" : "WINDOWS", 256, -1, -1, "BYLAYER"));
  // The title under the drawing.
  double lo_y = 0, lo_x = 0;
  bool first = true;
  for (const PlanRoom& r : plan.rooms)
    for (const V2& q : r.outline) {
      lo_x = first ? q.x() : std::min(lo_x, q.x());
      lo_y = first ? q.y() : std::min(lo_y, q.y());
      first = false;
    }
  label(dxf, dw, plan.title + "  " + plan.date + "  holorecon floor plan (metres)",
        V2(lo_x + 2.0, lo_y - 1.2), 0.2);
  dw.sectionEnd();
}

}  // namespace

void write_dxf(const FloorPlan& plan, const std::string& path) {
  // dxflib writes to a file name: a temporary one, renamed over the target
  // when complete (as write_file_atomic does for the other formats). It lies
  // in a folder of its own that mkdtemp makes new (mode 0700), so no link
  // planted beside the target can be written through (dxflib's open would
  // follow one).
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::string dir =
      (target.parent_path() / temporary_name(target.filename().string(), ::getpid())).string() +
      "XXXXXX";
  if (!::mkdtemp(dir.data()))
    throw Error(path + ": cannot write (no temporary folder beside it: " + std::strerror(errno) +
                ")");
  const std::string tmp = dir + "/plan.dxf";
  std::error_code ec;
  {
    DL_Dxf dxf;
    std::unique_ptr<DL_WriterA> dw(dxf.out(tmp.c_str(), DL_Codes::AC1015));
    if (!dw) {
      fs::remove_all(dir, ec);
      throw Error(path + ": cannot write (" + tmp + " could not be created)");
    }
    dxf.writeHeader(*dw);
    dw->dxfString(9, "$INSUNITS");
    dw->dxfInt(70, 6);  // metres
    dw->sectionEnd();
    tables(dxf, *dw);
    entities(dxf, *dw, plan);
    dxf.writeObjects(*dw);
    dxf.writeObjectsEnd(*dw);
    dw->dxfEOF();
    dw->close();
  }
  fs::rename(tmp, path, ec);
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  if (ec) throw Error(path + ": cannot write (" + ec.message() + ")");
}

}  // namespace holo
