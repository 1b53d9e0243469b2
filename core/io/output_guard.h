// What a run may write over, decided before it writes anything: an output
// folder holds holorecon's outputs only, and no output lands on an input.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace holo {

// Refuses (OutputError naming the folder) `/`, the home folder, a folder that
// holds one of `inputs` (the scan, a params or layout file: the run's files
// would replace it), and an existing folder holding files of anyone else
// (anything, unless an earlier run's .holorecon.lock is there) unless
// `force`: names what is there. A folder that does not exist yet is fine.
void check_output_folder(const std::string& dir, const std::vector<std::string>& inputs,
                         bool force);

// Refuses (OutputError naming the path) an export path that is one of
// `inputs` (the same file by any name) or a folder.
void check_export_path(const std::string& path, const std::vector<std::string>& inputs);

// A path made absolute, with links and `..` resolved as far as it exists.
std::filesystem::path resolved_path(const std::string& p);
// Whether `inside` (resolved) lies in the folder `dir` (resolved), at any depth.
bool lies_in(const std::filesystem::path& inside, const std::filesystem::path& dir);

// Whether two paths name the same file (an existing one by any link or
// spelling; else the same path once made absolute and normal).
bool same_file(const std::string& a, const std::string& b);

}  // namespace holo
