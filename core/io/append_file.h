// A file that grows by appends and shrinks by truncation, for journals (the
// editor's outline edits): each append costs its own bytes, not the file's.
// Opened without following a link and only if it is a regular file, so a
// link planted under its name is never written through.
#pragma once

#include <string>
#include <string_view>

namespace holo {

class AppendFile {
 public:
  AppendFile() = default;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile();

  // Opens `path` (an existing regular file, not a link); throws holo::Error
  // naming it. Whatever was open is closed first.
  void open(const std::string& path);
  void close();
  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  // Writes `bytes` at the end; throws holo::Error (a full disk) naming the file.
  void append(std::string_view bytes);
  // Cuts the file to its first `size` bytes.
  void truncate(long long size);

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace holo
