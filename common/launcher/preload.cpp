#include "preload.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string_view>

#include "launch_error.h"

namespace fs = std::filesystem;

namespace launcher {
namespace {

std::string launcher_path(const char *argv0) {
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) self = fs::absolute(argv0, ec);
    return self.string();
}

// The absolute, symlink-free path of an existing regular file; `source` names where it came from.
std::string resolved(const std::string &source, const std::string &path) {
    std::unique_ptr<char, decltype(&std::free)> real(realpath(path.c_str(), nullptr), &std::free);
    if (!real) fail(source, path + ": " + std::strerror(errno));
    if (!fs::is_regular_file(real.get())) fail(source, path + ": not a regular file");
    return real.get();
}

}  // namespace

std::string join(const std::vector<std::string> &items, char separator) {
    std::string out;
    for (const auto &item : items) {
        if (!out.empty()) out += separator;
        out += item;
    }
    return out;
}

std::string absolute_path(const std::string &what, const std::string &path) {
    std::error_code ec;
    fs::path abs = fs::absolute(path, ec);
    if (!ec) abs = fs::weakly_canonical(abs, ec);
    if (ec) fail(what, path + ": " + ec.message());
    return abs.string();
}

std::string find_library(const std::string &flag, const std::string &flag_value, const char *env_name,
                         const char *argv0, const std::vector<std::string> &relative_paths) {
    if (!flag_value.empty()) return resolved(flag, flag_value);
    if (const char *env = std::getenv(env_name); env != nullptr && *env != '\0') return resolved(env_name, env);

    const std::string self = launcher_path(argv0);
    const fs::path dir = fs::path(self).parent_path();
    for (const std::string &relative : relative_paths) {
        std::error_code ec;
        if (fs::is_regular_file(dir / relative, ec)) return resolved("library", (dir / relative).string());
    }
    const std::string name = fs::path(relative_paths.front()).filename().string();
    fail("library", name + " not found next to " + self + "; use " + flag + " PATH");
}

std::string preload_list(const std::string &library, const char *existing) {
    std::string out = library;
    std::string_view rest = existing != nullptr ? existing : "";
    while (!rest.empty()) {
        const std::size_t end = std::min(rest.find_first_of(": "), rest.size());
        const std::string entry(rest.substr(0, end));
        rest.remove_prefix(std::min(end + 1, rest.size()));
        if (entry.empty() || entry == library) continue;
        std::error_code ec;
        if (entry.find('/') != std::string::npos && fs::equivalent(entry, library, ec)) continue;
        out += ':' + entry;
    }
    return out;
}

void exec_program(const std::vector<std::string> &command, const EnvVars &environment) {
    for (const auto &[name, value] : environment)
        if (setenv(name.c_str(), value.c_str(), 1) != 0) fail(name, std::strerror(errno));

    std::vector<char *> argv;
    for (const auto &arg : command) argv.push_back(const_cast<char *>(arg.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());

    const int error = errno;
    fail(command.front(), std::strerror(error), error == EACCES ? 126 : 127);
}

}  // namespace launcher
