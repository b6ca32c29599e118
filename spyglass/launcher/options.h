// options.h - the spyglass launcher's command line (CLI11).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "launch_error.h"

constexpr const char *kVersion = "spyglass 0.1.0";
constexpr const char *kUsage = "spyglass [options] [--] PROGRAM [ARGS...]  |  spyglass --diff A.json B.json";

struct Options {
    std::string output;  // empty: the shim writes to stderr
    bool errors = true;
    bool symbolize = false;
    std::vector<std::string> breaks;
    bool break_on_error = false;
    std::vector<std::string> filter;
    std::vector<std::string> exclude;
    bool stats = false;
    unsigned long frames = 0;  // 0: unlimited
    bool deterministic = false;
    bool no_follow = false;
    bool no_trace = false;
    bool nested = false;
    unsigned long dump_state_at = 0;  // 0: none
    std::string state_output = "state.json";
    std::vector<std::string> diff;    // --diff A B: no program is run
    bool ui = false;                  // --ui: the debugger in the browser
    bool pause_at_start = false;      // --pause-at-start
    unsigned long pause_at_call = 0;         // --pause-at-call N (0: none)
    unsigned port = 0;                // --port: 0, any free one
    std::string bind = "127.0.0.1";  // --bind
    std::string shim;
    std::vector<std::string> command;  // PROGRAM ARGS...
};

// nullopt after printing --help or --version; throws LauncherError.
std::optional<Options> parse_options(int argc, char **argv);
