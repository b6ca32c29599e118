// options.h - the spyglass launcher's command line (CLI11).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

constexpr const char *kVersion = "spyglass 0.1.0";
constexpr const char *kUsage = "spyglass [options] [--] PROGRAM [ARGS...]";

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
    std::string shim;
    std::vector<std::string> command;  // PROGRAM ARGS...
};

// A bad input: main prints `spyglass: error: <message>` and exits with `status`.
class LauncherError : public std::runtime_error {
  public:
    explicit LauncherError(const std::string &message, int status = 2)
        : std::runtime_error(message), status_(status) {}
    int status() const { return status_; }

  private:
    int status_;
};

// Throws LauncherError("<what>: <why>").
[[noreturn]] void fail(std::string_view what, std::string_view why, int status = 2);

// nullopt after printing --help or --version; throws LauncherError.
std::optional<Options> parse_options(int argc, char **argv);
