// The files a run writes into its output folder: each stage adds its own
// (StageDef::files); every file is written atomically. Meshes are written by
// the writer it is given (the export layer's, export/pipeline_exports.cpp):
// io sits under the exporters, not over them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

class OutputFiles {
 public:
  // Writes a mesh in the format of the path's extension; returns the files written.
  using MeshWriter = std::function<std::vector<std::string>(const Mesh&, const std::string& path)>;
  // Creates the folder (create_output_folder); throws OutputError naming it when it cannot.
  // `intermediates`: also the stages' big intermediate files (clouds and
  // meshes as large as the scan, `run --outputs all`); else only the model,
  // the report's companions and the small per-stage files.
  OutputFiles(std::string dir, bool intermediates, MeshWriter mesh_writer);
  void write(const std::string& name, const std::string& bytes);
  // An intermediate file: its bytes are made (and the file written) only when wanted.
  void intermediate(const std::string& name, const std::function<std::string()>& bytes);
  bool intermediates() const { return intermediates_; }
  // A mesh in the format of the name's extension (an OBJ brings its .mtl).
  void export_mesh(const std::string& name, const Mesh& mesh);
  const std::string& dir() const { return dir_; }
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::string dir_;
  std::vector<std::string> written_;
  bool intermediates_ = true;
  MeshWriter mesh_writer_;
};

}  // namespace holo
