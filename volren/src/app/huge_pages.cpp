#include "app/huge_pages.h"

#include <sys/auxv.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/sanitizers.h"
#include "core/timing.h"

namespace volren {

namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";

// Under AddressSanitizer malloc is the sanitizer's, which glibc's tunable
// does not reach.
constexpr bool kGlibcMalloc = !kAddressSanitizer;

// The bracketed word of /sys/kernel/mm/transparent_hugepage/enabled:
// "always", "madvise" or "never"; "" where the kernel has no THP.
std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto open = line.find('['), close = line.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return "";
  return line.substr(open + 1, close - open - 1);
}

std::string tunables() {
  const char* set = std::getenv("GLIBC_TUNABLES");
  return set ? set : "";
}

// glibc drops GLIBC_TUNABLES from a setuid or file-capability program's
// environment: there the exec would never see the tunable, and repeat.
bool secure_execution() { return getauxval(AT_SECURE) != 0; }

bool under_valgrind() {
  // valgrind preloads its core into the program it runs; an exec would
  // leave valgrind unless it traces children.
  const char* preload = std::getenv("LD_PRELOAD");
  return preload && std::string(preload).find("vgpreload") != std::string::npos;
}

}  // namespace

void reexec_with_huge_pages(char** argv) {
  const std::string set = tunables();
  if (!kGlibcMalloc || set.find(kTunable) != std::string::npos || thp_mode() != "madvise" || under_valgrind() ||
      secure_execution())
    return;
  const std::string with = set.empty() ? std::string(kTunable) + "=1" : set + ":" + kTunable + "=1";
  if (setenv("GLIBC_TUNABLES", with.c_str(), 1) != 0) return;
  // Setup times count from this process's start, not the next one's.
  const auto started = std::chrono::duration_cast<std::chrono::nanoseconds>(kProgramStart.time_since_epoch());
  setenv(kProgramStartVariable, std::to_string(started.count()).c_str(), 1);
  // By its own path, not /proc/self/exe, whose name the process would then
  // carry (ps, top and pkill know it by its file's name).
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    self[n] = '\0';
    execv(self, argv);
  }
  // The exec failed: go on as we are.
  unsetenv(kProgramStartVariable);
  if (set.empty())
    unsetenv("GLIBC_TUNABLES");
  else
    setenv("GLIBC_TUNABLES", set.c_str(), 1);
}

const char* huge_pages_state() {
  if (!kGlibcMalloc) return "not asked for (AddressSanitizer's allocator)";
  const std::string mode = thp_mode();
  if (mode.empty() || mode == "never") return "not offered by the kernel";
  if (mode == "always") return "on";
  const std::string set = tunables();
  const auto named = set.find(kTunable);
  if (named == std::string::npos) return "off";
  return set.compare(named + std::string(kTunable).size(), 2, "=0") == 0 ? "off" : "on";
}

}  // namespace volren
