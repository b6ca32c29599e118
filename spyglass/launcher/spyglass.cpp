// spyglass: the launcher of the OpenGL call tracer.
//
//   spyglass [options] [--] PROGRAM [ARGS...]
//   spyglass --diff A.json B.json
//
// Turns the command-line options into SPYGLASS_* environment variables (the protocol the
// shim reads, see README.md), puts libspyglass.so first in LD_PRELOAD and execs PROGRAM.
// It never forks: PROGRAM replaces it, so its exit status and signals are PROGRAM's own.
// Every bad input is one line `spyglass: error: <what>: <why>` on stderr and exit 2.

#include "options.h"

#include <cstdlib>
#include <iostream>
#include <string>

#include <unistd.h>

#include "preload.h"
#include "state_diff.h"

namespace {

using launcher::EnvVars;

std::string flag(bool on) { return on ? "1" : "0"; }

// Every variable is set, also to its default, so that nothing leaks in from a parent spyglass.
EnvVars spyglass_environment(const Options &opts) {
    return {
        {"SPYGLASS_OUTPUT", opts.output.empty() ? std::string{} : launcher::absolute_path("--output", opts.output)},
        {"SPYGLASS_ERRORS", flag(opts.errors)},
        {"SPYGLASS_SYMBOLIZE", flag(opts.symbolize)},
        {"SPYGLASS_BREAK", launcher::join(opts.breaks, ',')},
        {"SPYGLASS_BREAK_ON_ERROR", flag(opts.break_on_error)},
        {"SPYGLASS_FILTER", launcher::join(opts.filter, ',')},
        {"SPYGLASS_EXCLUDE", launcher::join(opts.exclude, ',')},
        {"SPYGLASS_STATS", flag(opts.stats)},
        {"SPYGLASS_FRAMES", std::to_string(opts.frames)},
        {"SPYGLASS_DETERMINISTIC", flag(opts.deterministic)},
        {"SPYGLASS_FOLLOW", flag(!opts.no_follow)},
        {"SPYGLASS_TRACE", flag(!opts.no_trace)},
        {"SPYGLASS_NESTED", flag(opts.nested)},
        {"SPYGLASS_DUMP_STATE_AT", std::to_string(opts.dump_state_at)},
        {"SPYGLASS_STATE_OUTPUT", launcher::absolute_path("--state-output", opts.state_output)},
        {"SPYGLASS_UI", flag(opts.ui)},
        {"SPYGLASS_UI_PORT", std::to_string(opts.port)},
        {"SPYGLASS_UI_PAUSE_AT_START", flag(opts.pause_at_start)},
        {"SPYGLASS_UI_PAUSE_AT_CALL", std::to_string(opts.pause_at_call)},
        {"SPYGLASS_UI_BIND", opts.bind},
        // The shim's own bookkeeping: empty starts a new traced session.
        {"SPYGLASS_OWNER_PID", ""},
        {"SPYGLASS_STARTED", ""},
    };
}

// The debugger's server library, which the shim loads under --ui: the one beside the shim.
std::string ui_library_beside(const std::string &shim) {
    const size_t slash = shim.rfind('/');
    const std::string library = (slash == std::string::npos ? std::string(".") : shim.substr(0, slash)) + "/libspyglass_ui.so";
    if (access(library.c_str(), R_OK) != 0) throw LauncherError("--ui: " + library + " (beside the shim) cannot be read");
    return launcher::absolute_path("--ui", library);
}

}  // namespace

int main(int argc, char **argv) {
    try {
        const std::optional<Options> opts = parse_options(argc, argv);
        if (!opts) return 0;
        if (!opts->diff.empty()) return diff_state_dumps(opts->diff[0], opts->diff[1], std::cout);
        EnvVars environment = spyglass_environment(*opts);
        // --shim, else $SPYGLASS_SHIM, else the first libspyglass.so found next to the launcher.
        const std::string shim = launcher::find_library(
            "--shim", opts->shim, "SPYGLASS_SHIM", argv[0],
            {"libspyglass.so", "../shim/libspyglass.so", "../lib/libspyglass.so", "../lib/x86_64-linux-gnu/libspyglass.so"});
        environment.emplace_back("LD_PRELOAD", launcher::preload_list(shim, std::getenv("LD_PRELOAD")));
        environment.emplace_back("SPYGLASS_UI_LIBRARY", opts->ui ? ui_library_beside(shim) : std::string{});
        launcher::exec_program(opts->command, environment);
    } catch (const LauncherError &e) {
        std::cerr << "spyglass: error: " << e.what() << '\n';
        return e.status();
    }
}
