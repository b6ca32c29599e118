// preload.h - how a launcher starts PROGRAM with its library preloaded: find the library,
// put it first in LD_PRELOAD, set the environment and exec (never fork, so PROGRAM's exit
// status and signals are its own).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace launcher {

using EnvVars = std::vector<std::pair<std::string, std::string>>;

// `flag_value` (from --shim/--lib, named `flag`), else $`env_name`, else the first of
// `relative_paths` that exists beside the launcher. Throws LauncherError.
std::string find_library(const std::string &flag, const std::string &flag_value, const char *env_name,
                         const char *argv0, const std::vector<std::string> &relative_paths);

// `library` first, then the entries of an existing LD_PRELOAD (':' or ' ' separated) but it.
std::string preload_list(const std::string &library, const char *existing);

// A path that still means the same file after PROGRAM changes directory; `what` names it
// in the error.
std::string absolute_path(const std::string &what, const std::string &path);

std::string join(const std::vector<std::string> &items, char separator);

// Sets `environment` and execs `command` (PATH searched). Throws LauncherError (126/127).
[[noreturn]] void exec_program(const std::vector<std::string> &command, const EnvVars &environment);

}  // namespace launcher
