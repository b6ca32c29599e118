#include "core/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace volren {

uint64_t check_input_file(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  // Checked before fopen, which would block on a FIFO.
  if (!S_ISREG(st.st_mode)) throw InputError(path, "not a regular file");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  std::fclose(file);
  return static_cast<uint64_t>(st.st_size);
}

}  // namespace volren
