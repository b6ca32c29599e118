#include "command_line.h"

#include <array>
#include <memory>
#include <regex>
#include <utility>

#include "launch_error.h"

void fail(std::string_view what, std::string_view why, int status) {
    throw LauncherError(std::string(what) + ": " + std::string(why), status);
}

namespace launcher {
namespace {

// Most CLI11 errors read `<option>: <what>` already; reword the ones that do not.
std::string one_line(const CLI::ParseError &error) {
    static const std::array<std::pair<std::regex, const char *>, 2> rewrites{{
        {std::regex("^(\\S+) was given a disallowed flag override$"), "--$1: takes no value"},
        {std::regex("^Could not convert: (\\S+) = (.*)$"), "$1: invalid value '$2'"},
    }};
    std::string text = error.what();
    for (const auto &[pattern, format] : rewrites)
        if (std::regex_match(text, pattern)) return std::regex_replace(text, pattern, format);
    return text;
}

class Formatter : public CLI::Formatter {
  public:
    explicit Formatter(const char *usage) : usage_(usage) {}
    std::string make_usage(const CLI::App *, std::string) const override {
        return std::string("Usage: ") + usage_ + "\n";
    }

  private:
    const char *usage_;
};

// CLI11 reads `--frames= 3` as `--frames 3`; here an empty `=` value is an error.
void reject_empty_values(const CLI::App &app, const std::vector<std::string> &args) {
    for (const auto &arg : args) {
        const std::string name = arg.substr(0, arg.size() - 1);
        if (name.starts_with("--") && arg.back() == '=' && app.get_option_no_throw(name) != nullptr)
            fail(name, "empty value");
    }
}

// What CLI11 left over: an unknown option (it keeps parsing past those), or `--` and/or
// PROGRAM followed by its arguments.
std::vector<std::string> program_and_args(std::vector<std::string> rest, const char *usage) {
    if (!rest.empty() && rest.front() == "--") {
        rest.erase(rest.begin());
    } else if (!rest.empty() && rest.front().size() > 1 && rest.front().front() == '-') {
        fail(rest.front(), "unknown option (a PROGRAM whose name starts with '-' goes after --)");
    }
    if (rest.empty()) fail("PROGRAM", std::string("missing (usage: ") + usage + ")");
    return rest;
}

}  // namespace

const CLI::Validator kNonEmptyPath(
    [](std::string &path) -> std::string { return path.empty() ? "empty path" : std::string{}; }, "");

void configure(CLI::App &app, const char *usage, const char *version) {
    app.formatter(std::make_shared<Formatter>(usage));
    app.prefix_command();
    app.set_version_flag("--version", version, "Print the version and exit");
}

CLI::Option *as_flag(CLI::Option *flag) {
    return flag->disable_flag_override()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void add_flag(CLI::App &app, const std::string &name, bool &value, const std::string &help) {
    as_flag(app.add_flag(name, value, help));
}

std::optional<std::vector<std::string>> parse(CLI::App &app, int argc, char **argv, const char *usage,
                                              const std::function<bool()> &program_needed) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success &e) {  // --help, --version: printed to stdout
        app.exit(e);
        return std::nullopt;
    } catch (const CLI::ParseError &e) {
        throw LauncherError(one_line(e));
    }
    const std::vector<std::string> rest = app.remaining();
    reject_empty_values(app, {argv + 1, argv + argc - rest.size()});
    if (program_needed && !program_needed()) {
        if (!rest.empty()) fail(rest.front(), "no PROGRAM goes with this option");
        return std::vector<std::string>{};
    }
    return program_and_args(rest, usage);
}

}  // namespace launcher
