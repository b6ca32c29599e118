// command_line.h - what the launchers' CLI11 command lines share: `tool [options] [--]
// PROGRAM [ARGS...]`, flags without values, the last of a repeated option winning, and
// every parse error one line.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace launcher {

// Sets up `app` for `usage` (the usage line CLI11 cannot show: PROGRAM is no positional).
void configure(CLI::App &app, const char *usage, const char *version);

// Flags take no `=value`; given twice, the last one counts.
CLI::Option *as_flag(CLI::Option *flag);
void add_flag(CLI::App &app, const std::string &name, bool &value, const std::string &help);

// One value per option; given twice, the last one counts.
template <typename T>
CLI::Option *add_value(CLI::App &app, const std::string &name, T &value, const std::string &help, const std::string &type,
                       const CLI::Validator &check) {
    return app.add_option(name, value, help)->type_name(type)->check(check)->multi_option_policy(
        CLI::MultiOptionPolicy::TakeLast);
}

extern const CLI::Validator kNonEmptyPath;

// Parses; PROGRAM and its arguments, or nullopt after --help or --version. Throws
// LauncherError. `program_needed`, asked after parsing: false where the options given run
// no program (spyglass --diff), and then none may be given.
std::optional<std::vector<std::string>> parse(CLI::App &app, int argc, char **argv, const char *usage,
                                              const std::function<bool()> &program_needed = {});

}  // namespace launcher
