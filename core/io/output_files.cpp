#include "output_files.h"

#include <filesystem>

#include "atomic_file.h"
#include "error.h"
#include "output_folder.h"

namespace holo {

OutputFiles::OutputFiles(std::string dir, bool intermediates, MeshWriter mesh_writer)
    : dir_(std::move(dir)), intermediates_(intermediates), mesh_writer_(std::move(mesh_writer)) {
  create_output_folder(dir_);
}

void OutputFiles::intermediate(const std::string& name, const std::function<std::string()>& bytes) {
  if (intermediates_) write(name, bytes());
}

void OutputFiles::write(const std::string& name, const std::string& bytes) {
  const std::string path = (std::filesystem::path(dir_) / name).string();
  write_file_atomic(path, bytes);
  written_.push_back(path);
}

void OutputFiles::export_mesh(const std::string& name, const Mesh& mesh) {
  for (const auto& f : mesh_writer_(mesh, (std::filesystem::path(dir_) / name).string()))
    written_.push_back(f);
}

}  // namespace holo
