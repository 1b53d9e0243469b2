// Errors that reach the user. Every message names where the problem is:
// a file with a line or byte offset, or a pipeline stage.
#pragma once

#include <stdexcept>
#include <string>

namespace holo {

// Base class of every error holorecon reports to a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem in an input file. `where` is "line N" or "byte N" (or empty).
class InputError : public Error {
 public:
  InputError(const std::string& file, const std::string& where, const std::string& what)
      : Error(file + (where.empty() ? "" : ":" + where) + ": " + what), file_(file) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// A stage could not produce its result (no floor found, empty scan...).
class StageError : public Error {
 public:
  StageError(const std::string& stage, const std::string& what)
      : Error("stage '" + stage + "': " + what), stage_(stage) {}
  const std::string& stage() const { return stage_; }

 private:
  std::string stage_;
};

// A stage ran out of memory or hit a bug (not the scan's fault): exit status
// 6, not a stage's failure on its input.
class InternalStageError : public StageError {
 public:
  using StageError::StageError;
};

// An output file or folder could not be written (no space, read-only, a file
// where a folder should be...). The message starts with the path.
class OutputError : public Error {
 public:
  OutputError(const std::string& path, const std::string& what) : Error(path + ": " + what) {}
};

// Thrown between steps of a stage when the user cancelled the run.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace holo
