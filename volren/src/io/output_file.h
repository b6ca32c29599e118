// output_file.h - an output that is either whole or absent.
//
// Writes go to a temporary file beside the target, which commit() renames
// into place; until then (a full disk, a file-size limit, an exception, an
// interrupt) the target is untouched and the temporary is removed. A target
// that exists and is not a regular file (/dev/stdout, a FIFO, /dev/full) is
// written in place, since renaming over it would replace the device.
#pragma once

#include <cstdio>
#include <string>

namespace volren {

class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // throws InputError(path, ...)
  ~OutputFile();                                  // removes an uncommitted temporary
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* file() { return file_; }
  // Flushes, closes and renames; throws InputError(path, "cannot write: ...").
  void commit();

 private:
  std::string path_, temp_;  // temp_ empty: writing in place
  std::FILE* file_ = nullptr;
};

}  // namespace volren
