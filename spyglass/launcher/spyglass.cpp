// spyglass: the launcher of the OpenGL call tracer.
//
//   spyglass [options] [--] PROGRAM [ARGS...]
//
// Turns the command-line options into SPYGLASS_* environment variables (the protocol the
// shim reads, see README.md), puts libspyglass.so first in LD_PRELOAD and execs PROGRAM.
// It never forks: PROGRAM replaces it, so its exit status and signals are PROGRAM's own.
// Every bad input is one line `spyglass: error: <what>: <why>` on stderr and exit 2.

#include "options.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

using EnvVars = std::vector<std::pair<std::string, std::string>>;

// --- the environment ---------------------------------------------------------------------

std::string join(const std::vector<std::string> &items, char separator) {
    std::string out;
    for (const auto &item : items) {
        if (!out.empty()) out += separator;
        out += item;
    }
    return out;
}

std::string flag(bool on) { return on ? "1" : "0"; }

// A path that still means the same file after PROGRAM changes directory.
std::string absolute_path(const std::string &path) {
    std::error_code ec;
    fs::path abs = fs::absolute(path, ec);
    if (!ec) abs = fs::weakly_canonical(abs, ec);
    if (ec) fail("--output", path + ": " + ec.message());
    return abs.string();
}

// Every variable is set, also to its default, so that nothing leaks in from a parent spyglass.
EnvVars spyglass_environment(const Options &opts) {
    return {
        {"SPYGLASS_OUTPUT", opts.output.empty() ? std::string{} : absolute_path(opts.output)},
        {"SPYGLASS_ERRORS", flag(opts.errors)},
        {"SPYGLASS_SYMBOLIZE", flag(opts.symbolize)},
        {"SPYGLASS_BREAK", join(opts.breaks, ',')},
        {"SPYGLASS_BREAK_ON_ERROR", flag(opts.break_on_error)},
        {"SPYGLASS_FILTER", join(opts.filter, ',')},
        {"SPYGLASS_EXCLUDE", join(opts.exclude, ',')},
        {"SPYGLASS_STATS", flag(opts.stats)},
        {"SPYGLASS_FRAMES", std::to_string(opts.frames)},
        {"SPYGLASS_DETERMINISTIC", flag(opts.deterministic)},
        {"SPYGLASS_FOLLOW", flag(!opts.no_follow)},
        {"SPYGLASS_TRACE", flag(!opts.no_trace)},
        {"SPYGLASS_NESTED", flag(opts.nested)},
        // The shim's own bookkeeping: empty starts a new traced session.
        {"SPYGLASS_OWNER_PID", ""},
        {"SPYGLASS_STARTED", ""},
    };
}

// --- the shim ----------------------------------------------------------------------------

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

// --shim, else $SPYGLASS_SHIM, else the first libspyglass.so found next to the launcher.
std::string find_shim(const Options &opts, const char *argv0) {
    if (!opts.shim.empty()) return resolved("--shim", opts.shim);
    if (const char *env = std::getenv("SPYGLASS_SHIM"); env != nullptr && *env != '\0')
        return resolved("SPYGLASS_SHIM", env);

    const std::string self = launcher_path(argv0);
    const fs::path dir = fs::path(self).parent_path();
    for (const char *relative : {"libspyglass.so", "../shim/libspyglass.so", "../lib/libspyglass.so",
                                 "../lib/x86_64-linux-gnu/libspyglass.so"}) {
        std::error_code ec;
        if (fs::is_regular_file(dir / relative, ec)) return resolved("shim", (dir / relative).string());
    }
    fail("shim", "libspyglass.so not found next to " + self + "; use --shim PATH");
}

// `shim` first, then the entries of an existing LD_PRELOAD (':' or ' ' separated) but the shim.
std::string preload_list(const std::string &shim, const char *existing) {
    std::string out = shim;
    std::string_view rest = existing != nullptr ? existing : "";
    while (!rest.empty()) {
        const std::size_t end = std::min(rest.find_first_of(": "), rest.size());
        const std::string entry(rest.substr(0, end));
        rest.remove_prefix(std::min(end + 1, rest.size()));
        if (entry.empty() || entry == shim) continue;
        std::error_code ec;
        if (entry.find('/') != std::string::npos && fs::equivalent(entry, shim, ec)) continue;
        out += ':' + entry;
    }
    return out;
}

// --- exec --------------------------------------------------------------------------------

[[noreturn]] void exec(const std::vector<std::string> &command, const EnvVars &environment) {
    for (const auto &[name, value] : environment)
        if (setenv(name.c_str(), value.c_str(), 1) != 0) fail(name, std::strerror(errno));

    std::vector<char *> argv;
    for (const auto &arg : command) argv.push_back(const_cast<char *>(arg.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());

    const int error = errno;
    fail(command.front(), std::strerror(error), error == EACCES ? 126 : 127);
}

}  // namespace

int main(int argc, char **argv) {
    try {
        const std::optional<Options> opts = parse_options(argc, argv);
        if (!opts) return 0;
        EnvVars environment = spyglass_environment(*opts);
        environment.emplace_back("LD_PRELOAD", preload_list(find_shim(*opts, argv[0]), std::getenv("LD_PRELOAD")));
        exec(opts->command, environment);
    } catch (const LauncherError &e) {
        std::cerr << "spyglass: error: " << e.what() << '\n';
        return e.status();
    }
}
