// Every export format reloads with the same triangle count; `holorecon run`
// writes shell.obj, final.obj and decisions.json, and --export picks the
// format from the extension.
#include <gtest/gtest.h>
#include <pcl/PolygonMesh.h>
#include <pcl/io/vtk_lib_io.h>
#include <tiny_gltf.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "error.h"
#include "export/export.h"
#include "import/import.h"
#include "io/read_file.h"
#include "mesh/mesh_check.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

const RunResult& room() {
  static RunResult r = [] {
    SynthOptions o;
    o.layout = "pillars";
    o.seed = 1;
    return run_synthetic(o);
  }();
  return r;
}

Mesh final_model() {
  const Pipeline& d = *room().pipeline;
  return d.get<AlignOut>().mesh_to_scan(d.get<FinalOut>().model);
}

TEST(Export, ObjReloadsWithItsGroupsAndMaterials) {
  TempDir tmp;
  const Mesh m = final_model();
  const auto files = export_mesh(m, tmp.path("model.obj"));
  ASSERT_EQ(files.size(), 2u);
  const Scan back = load_scan(tmp.path("model.obj"));
  EXPECT_EQ(back.mesh.triangle_count(), m.triangle_count());
  // One group per segment and object.
  std::set<std::string> want(m.group_names.begin(), m.group_names.end());
  std::set<std::string> got(back.mesh.group_names.begin(), back.mesh.group_names.end());
  EXPECT_EQ(got, want);
  const std::string mtl = read_file_bytes(tmp.path("model.mtl"));
  for (const char* mat : {"newmtl floor", "newmtl ceiling", "newmtl wall", "newmtl object-"})
    EXPECT_NE(mtl.find(mat), std::string::npos) << mat;
  // The shell part is still watertight after the round trip through text.
  const Mesh shell =
      room().pipeline->get<AlignOut>().mesh_to_scan(room().pipeline->get<ShellOut>().mesh);
  export_mesh(shell, tmp.path("shell.obj"));
  EXPECT_TRUE(check_mesh(load_scan(tmp.path("shell.obj")).mesh).watertight());
}

TEST(Export, PlyReloads) {
  TempDir tmp;
  const Mesh m = final_model();
  export_mesh(m, tmp.path("model.ply"));
  EXPECT_EQ(load_scan(tmp.path("model.ply")).mesh.triangle_count(), m.triangle_count());
}

TEST(Export, StlReloadsThroughVtk) {
  TempDir tmp;
  const Mesh m = final_model();
  export_mesh(m, tmp.path("model.stl"));
  pcl::PolygonMesh pm;
  ASSERT_GT(pcl::io::loadPolygonFileSTL(tmp.path("model.stl"), pm), 0);
  EXPECT_EQ(pm.polygons.size(), m.triangle_count());
}

::testing::AssertionResult load_glb(const std::string& path, tinygltf::Model& model) {
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (loader.LoadBinaryFromFile(&model, &err, &warn, path)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << path << ": " << err;
}

TEST(Export, GlbReloadsThroughTinygltf) {
  TempDir tmp;
  const Mesh m = final_model();
  export_mesh(m, tmp.path("model.glb"));
  tinygltf::Model model;
  ASSERT_TRUE(load_glb(tmp.path("model.glb"), model));
  size_t tris = 0;
  std::set<std::string> names;
  for (const auto& mesh : model.meshes) {
    names.insert(mesh.name);
    for (const auto& prim : mesh.primitives)
      tris += model.accessors[size_t(prim.indices)].count / 3;
  }
  EXPECT_EQ(tris, m.triangle_count());
  EXPECT_EQ(names, std::set<std::string>(m.group_names.begin(), m.group_names.end()));
}

// What the glTF validator checks that a test can: every primitive has unit
// normals, one per position; the positions' accessor bounds are the data's;
// indices stay within the vertices; each material index names a material,
// one per kind (floor, ceiling, wall, each kept object), double-sided.
TEST(Export, GlbHasUnitNormalsTrueBoundsAndAMaterialPerKind) {
  TempDir tmp;
  const Mesh m = final_model();
  export_mesh(m, tmp.path("model.glb"));
  tinygltf::Model model;
  ASSERT_TRUE(load_glb(tmp.path("model.glb"), model));
  auto floats = [&](int accessor) {
    const auto& a = model.accessors[size_t(accessor)];
    const auto& v = model.bufferViews[size_t(a.bufferView)];
    const auto* p = reinterpret_cast<const float*>(model.buffers[size_t(v.buffer)].data.data() +
                                                   v.byteOffset + a.byteOffset);
    return std::vector<float>(p, p + a.count * 3);
  };
  std::set<std::string> used;
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh.primitives) {
      ASSERT_TRUE(prim.attributes.count("NORMAL")) << mesh.name;
      const auto& pa = model.accessors[size_t(prim.attributes.at("POSITION"))];
      const auto& na = model.accessors[size_t(prim.attributes.at("NORMAL"))];
      EXPECT_EQ(na.count, pa.count) << mesh.name;
      const std::vector<float> pos = floats(prim.attributes.at("POSITION"));
      const std::vector<float> nrm = floats(prim.attributes.at("NORMAL"));
      for (size_t i = 0; i < nrm.size(); i += 3)
        ASSERT_NEAR(std::sqrt(nrm[i] * nrm[i] + nrm[i + 1] * nrm[i + 1] + nrm[i + 2] * nrm[i + 2]),
                    1.0, 1e-3)
            << mesh.name << " vertex " << i / 3;
      for (int c = 0; c < 3; ++c) {
        float lo = 1e30f, hi = -1e30f;
        for (size_t i = size_t(c); i < pos.size(); i += 3)
          lo = std::min(lo, pos[i]), hi = std::max(hi, pos[i]);
        EXPECT_FLOAT_EQ(float(pa.minValues[size_t(c)]), lo) << mesh.name;
        EXPECT_FLOAT_EQ(float(pa.maxValues[size_t(c)]), hi) << mesh.name;
      }
      const auto& ia = model.accessors[size_t(prim.indices)];
      const auto& iv = model.bufferViews[size_t(ia.bufferView)];
      const auto* idx = reinterpret_cast<const uint32_t*>(
          model.buffers[size_t(iv.buffer)].data.data() + iv.byteOffset + ia.byteOffset);
      for (size_t i = 0; i < ia.count; ++i) ASSERT_LT(idx[i], pa.count) << mesh.name;
      ASSERT_GE(prim.material, 0);
      ASSERT_LT(size_t(prim.material), model.materials.size());
      const auto& mat = model.materials[size_t(prim.material)];
      EXPECT_TRUE(mat.doubleSided) << mat.name;
      EXPECT_EQ(mat.name, material_of(mesh.name)) << mesh.name;
      used.insert(mat.name);
    }
  EXPECT_EQ(used.size(), model.materials.size()) << "a material no primitive uses";
  for (const char* kind : {"floor", "ceiling", "wall"}) EXPECT_TRUE(used.count(kind)) << kind;
  size_t objects = 0;
  for (const std::string& g : m.group_names) objects += g.rfind("object-", 0) == 0;
  ASSERT_GT(objects, 0u) << "the premise: the pillars room keeps its pillars";
  for (const std::string& g : m.group_names)
    if (g.rfind("object-", 0) == 0) {
      EXPECT_TRUE(used.count(g)) << g << " has no material of its own";
    }
  EXPECT_EQ(material_of("gap-2"), "unseen_wall");
  EXPECT_EQ(material_of("door-1"), "frame");
  EXPECT_EQ(material_of("window-3"), "frame");
}

TEST(Export, UnknownExtensionNamesTheFile) {
  TempDir tmp;
  try {
    export_mesh(final_model(), tmp.path("model.xyz"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.xyz"), std::string::npos);
  }
}

TEST(Export, FailedWriteKeepsThePreviousFile) {
  TempDir tmp;
  const std::string path = tmp.path("keep.obj");
  export_mesh(final_model(), path);
  const std::string before = read_file_bytes(path);
  // A folder in the way of the .mtl makes the export fail before the .obj is touched.
  std::filesystem::create_directory(tmp.path("keep.mtl.tmp"));
  std::filesystem::remove(tmp.path("keep.mtl"));
  std::filesystem::create_directory(tmp.path("keep.mtl"));
  EXPECT_THROW(export_mesh(final_model(), path), Error);
  EXPECT_EQ(read_file_bytes(path), before);
}

TEST(RunCommand, WritesShellFinalDecisionsAndTheExport) {
  TempDir tmp;
  SynthOptions o;
  o.layout = "pillars";
  const std::string scan = tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  const std::string out = tmp.path("out");
  const std::string cmd = std::string(HOLORECON_BINARY) + " run " + scan + " --out " + out +
                          " --export " + tmp.path("room.glb") + " -q";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"shell.obj", "shell.mtl", "final.obj", "decisions.json", "report.json"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  EXPECT_TRUE(std::filesystem::exists(tmp.path("room.glb")));
  const auto report = nlohmann::json::parse(read_file_bytes(out + "/report.json"));
  const auto& shell = report.at("shell");
  EXPECT_TRUE(shell.at("watertight").get<bool>());
  for (const char* k :
       {"floor_area_m2", "ceiling_height_m", "volume_m3", "wall_area_m2", "triangles"})
    EXPECT_TRUE(shell.contains(k)) << k;
  ASSERT_FALSE(report.at("objects").empty());
  for (const auto& ob : report.at("objects")) {
    for (const char* k : {"id", "kind", "decision", "centroid", "bbox_min", "bbox_max", "points"})
      EXPECT_TRUE(ob.contains(k)) << k;
    for (int c = 0; c < 3; ++c) {
      EXPECT_LE(ob["bbox_min"][c].get<double>(), ob["centroid"][c].get<double>());
      EXPECT_GE(ob["bbox_max"][c].get<double>(), ob["centroid"][c].get<double>());
    }
  }
  // The decisions it wrote, read back with one object flipped, change the model.
  auto dec = nlohmann::json::parse(read_file_bytes(out + "/decisions.json"));
  std::string flipped;
  for (auto& ob : dec["objects"])
    if (ob["decision"] == "keep") {
      ob["decision"] = "discard";
      flipped = ob["id"];
      break;
    }
  ASSERT_FALSE(flipped.empty());
  const std::string dpath = tmp.write("d.json", dec.dump());
  const std::string out2 = tmp.path("out2");
  const std::string cmd2 = std::string(HOLORECON_BINARY) + " run " + scan + " --out " + out2 +
                           " --decisions " + dpath + " -q";
  ASSERT_EQ(std::system(cmd2.c_str()), 0) << cmd2;
  const auto report2 = nlohmann::json::parse(read_file_bytes(out2 + "/report.json"));
  for (const auto& ob : report2.at("objects"))
    if (ob["id"] == flipped) {
      EXPECT_EQ(ob["decision"], "discard");
    }
  EXPECT_LT(report2["final"]["triangles"].get<int>(), report["final"]["triangles"].get<int>());
}

TEST(RunCommand, OpenTopFailModeExitsWithStageStatus) {
  TempDir tmp;
  // A single floor plane: no walls, no ceiling.
  std::string obj = "o floor\n";
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      obj += "v " + std::to_string(i * 0.1) + " -1.6 " + std::to_string(j * 0.1) + "\n";
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const int a = i * 21 + j + 1;
      obj += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + 21) +
             "\n";
      obj += "f " + std::to_string(a + 1) + " " + std::to_string(a + 22) + " " +
             std::to_string(a + 21) + "\n";
    }
  const std::string scan = tmp.write("plane.obj", obj);
  const std::string cmd = std::string(HOLORECON_BINARY) + " run " + scan + " --out " +
                          tmp.path("out") + " -q 2>" + tmp.path("err.txt");
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 3);
  EXPECT_TRUE(std::filesystem::exists(tmp.path("out/report.json")));
  EXPECT_FALSE(read_file_bytes(tmp.path("err.txt")).empty());
}

}  // namespace
}  // namespace holo::testing
