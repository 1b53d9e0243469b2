// The files a run writes into its output folder: each stage adds its own
// (StageDef::files); every file is written atomically.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

class OutputFiles {
 public:
  // Creates the folder (create_output_folder); throws OutputError naming it when it cannot.
  explicit OutputFiles(std::string dir);
  void write(const std::string& name, const std::string& bytes);
  // A mesh in the format of the name's extension (an OBJ brings its .mtl).
  void export_mesh(const std::string& name, const Mesh& mesh);
  const std::string& dir() const { return dir_; }
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::string dir_;
  std::vector<std::string> written_;
};

}  // namespace holo
