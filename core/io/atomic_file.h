// Every file holorecon writes goes through here: written to a temporary file
// beside the target, then renamed over it, so a crash never leaves half a file
// and never destroys the user's previous version.
#pragma once

#include <string>
#include <string_view>

namespace holo {

// Throws holo::Error naming the file on failure. The temporary file is made
// new (O_EXCL: a file or link planted under its name is never written
// through) and named `.NAME.holorecon-tmp-PID-RANDOM`.
void write_file_atomic(const std::string& path, std::string_view contents);

// The start of a temporary file's name for `file` written by process `pid`.
std::string temporary_name(const std::string& file, long pid);
// The process that made a temporary file of that name, or 0 when the name is
// not one of ours (a user's `.draft.tmp-999999` is not).
long temporary_owner(const std::string& name);
// Removes the temporary files in `dir` that holorecon processes no longer
// running left: plain files with our names, nothing else. write_file_atomic
// does it at its first write into a folder.
void remove_stale_temporaries(const std::string& dir);

}  // namespace holo
