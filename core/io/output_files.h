// The files a run writes into its output folder: each stage adds its own
// (StageDef::files); every file is written atomically.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

class OutputFiles {
 public:
  // Creates the folder (create_output_folder); throws OutputError naming it when it cannot.
  // `intermediates`: also the stages' big intermediate files (clouds and
  // meshes as large as the scan, `run --outputs all`); else only the model,
  // the report's companions and the small per-stage files.
  explicit OutputFiles(std::string dir, bool intermediates = true);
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
};

}  // namespace holo
