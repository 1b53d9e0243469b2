#include "output_files.h"

#include <filesystem>

#include "atomic_file.h"
#include "error.h"
#include "export/export.h"

namespace holo {

OutputFiles::OutputFiles(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw OutputError(
        dir_, "cannot create the output folder" +
                  (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)")));
}

void OutputFiles::write(const std::string& name, const std::string& bytes) {
  const std::string path = (std::filesystem::path(dir_) / name).string();
  write_file_atomic(path, bytes);
  written_.push_back(path);
}

void OutputFiles::export_mesh(const std::string& name, const Mesh& mesh) {
  for (const auto& f : holo::export_mesh(mesh, (std::filesystem::path(dir_) / name).string()))
    written_.push_back(f);
}

}  // namespace holo
