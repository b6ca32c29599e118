#include "io/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/error.h"

namespace volren {

namespace {

std::string cannot_write() { return std::string("cannot write: ") + std::strerror(errno); }

// What open(2) would give a new file: 0666 less the umask (mkstemp gives 0600).
mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

OutputFile::OutputFile(const std::string& path) : path_(path) {
  struct stat st {};
  const bool special = ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
  if (special) {
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) throw InputError(path, cannot_write());
    return;
  }
  std::vector<char> name(path.begin(), path.end());
  const char suffix[] = ".partial-XXXXXX";
  name.insert(name.end(), suffix, suffix + sizeof suffix);  // with the terminating NUL
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(path, cannot_write());
  temp_ = name.data();
  ::fchmod(fd, new_file_mode());
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int e = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    errno = e;
    throw InputError(path, cannot_write());
  }
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::commit() {
  const bool write_failed = std::fflush(file_) != 0 || std::ferror(file_) != 0;
  const int e = errno;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (write_failed || close_failed) {
    if (write_failed) errno = e;
    throw InputError(path_, cannot_write());
  }
  if (temp_.empty()) return;
  if (::rename(temp_.c_str(), path_.c_str()) != 0) throw InputError(path_, cannot_write());
  temp_.clear();
}

}  // namespace volren
