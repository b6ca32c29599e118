// The launcher's options: CLI11, with every error one line (LauncherError).
#include "options.h"

#include <CLI/CLI.hpp>

#include <array>
#include <memory>
#include <regex>
#include <utility>

void fail(std::string_view what, std::string_view why, int status) {
    throw LauncherError(std::string(what) + ": " + std::string(why), status);
}

namespace {

constexpr unsigned long kMaxFrames = 1000000000;

// --- validation --------------------------------------------------------------------------

const CLI::Validator kGlob(
    [](std::string &glob) -> std::string {
        if (glob.empty()) return "empty glob";
        if (glob.find(',') != std::string::npos) return "glob '" + glob + "' contains ','";
        return {};
    },
    "");

const CLI::Validator kFrameCount(
    [](std::string &text) -> std::string {
        const std::string why = "'" + text + "' is not an integer from 0 to " + std::to_string(kMaxFrames);
        if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos)
            return why;
        return std::stoul(text) > kMaxFrames ? why : std::string{};
    },
    "");

const CLI::Validator kNonEmptyPath(
    [](std::string &path) -> std::string { return path.empty() ? "empty path" : std::string{}; }, "");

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

// --- command line ------------------------------------------------------------------------

// The usage line CLI11 would print ("[OPTIONS]") does not show PROGRAM, which is no CLI11
// positional here (prefix_command hands everything from PROGRAM on back untouched).
class Formatter : public CLI::Formatter {
  public:
    std::string make_usage(const CLI::App *, std::string) const override {
        return std::string("Usage: ") + kUsage + "\n";
    }
};

// Flags take no `=value`; given twice, the last one counts.
CLI::Option *as_flag(CLI::Option *flag) {
    return flag->disable_flag_override()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void add_flag(CLI::App &app, const std::string &name, bool &value, const std::string &help) {
    as_flag(app.add_flag(name, value, help));
}

// --NAME and --no-NAME on one setting: set while parsing, so the last one given wins.
void add_switch(CLI::App &app, const std::string &name, bool &value, const std::string &on_help,
                const std::string &off_help) {
    as_flag(app.add_flag_callback("--" + name, [&value] { value = true; }, on_help))->trigger_on_parse();
    as_flag(app.add_flag_callback("--no-" + name, [&value] { value = false; }, off_help))->trigger_on_parse();
}

void add_globs(CLI::App &app, const std::string &name, std::vector<std::string> &globs, const std::string &help) {
    // One GLOB per occurrence, so that `--break glDraw* ./app` leaves ./app alone.
    app.add_option(name, globs, help)
        ->type_name("GLOB")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->check(kGlob);
}

// One value per option; given twice, the last one counts.
template <typename T>
void add_value(CLI::App &app, const std::string &name, T &value, const std::string &help, const std::string &type,
               const CLI::Validator &check) {
    app.add_option(name, value, help)->type_name(type)->check(check)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void define_options(CLI::App &app, Options &opts) {
    app.formatter(std::make_shared<Formatter>());
    app.prefix_command();
    app.set_version_flag("--version", kVersion, "Print the version and exit");
    app.footer("Example:\n  spyglass --output trace.txt --exclude 'glUniform*' -- ./app");

    add_value(app, "-o,--output", opts.output, "Write the trace to FILE (default: stderr); %r in FILE becomes the MPI rank",
              "FILE", kNonEmptyPath);
    add_switch(app, "errors", opts.errors, "Report GL errors after every call (the default)",
               "Do not check for GL errors");
    add_flag(app, "--symbolize", opts.symbolize, "Symbolize the addresses in reports (function, file:line)");
    add_globs(app, "--break", opts.breaks, "Break (SIGTRAP) on calls matching GLOB; repeatable");
    add_flag(app, "--break-on-error", opts.break_on_error, "Break (SIGTRAP) when a call raises a GL error");
    add_globs(app, "--filter", opts.filter, "Trace only calls matching GLOB; repeatable");
    add_globs(app, "--exclude", opts.exclude, "Do not trace calls matching GLOB; repeatable");
    add_flag(app, "--stats", opts.stats, "Print call statistics at exit");
    add_value(app, "--frames", opts.frames, "Stop tracing after N frames (0: unlimited, the default)", "N", kFrameCount);
    add_flag(app, "--deterministic", opts.deterministic, "Make the trace the same from run to run");
    add_flag(app, "--no-follow", opts.no_follow, "Do not trace the programs PROGRAM starts");
    add_flag(app, "--no-trace", opts.no_trace, "Print no calls; --stats and error checks still run");
    add_flag(app, "--nested", opts.nested,
             "Also print the calls a GL library makes inside a traced call, marked '// nested'");
    add_value(app, "--shim", opts.shim, "Preload this libspyglass.so instead of the one found", "PATH", kNonEmptyPath);
}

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
std::vector<std::string> program_and_args(std::vector<std::string> rest) {
    if (!rest.empty() && rest.front() == "--") {
        rest.erase(rest.begin());
    } else if (!rest.empty() && rest.front().size() > 1 && rest.front().front() == '-') {
        fail(rest.front(), "unknown option (a PROGRAM whose name starts with '-' goes after --)");
    }
    if (rest.empty()) fail("PROGRAM", std::string("missing (usage: ") + kUsage + ")");
    return rest;
}

}  // namespace

std::optional<Options> parse_options(int argc, char **argv) {
    Options opts;
    CLI::App app("Trace every OpenGL call PROGRAM makes: spyglass sets the SPYGLASS_* environment, preloads\n"
                 "libspyglass.so and execs PROGRAM. Everything from PROGRAM (or after --) is PROGRAM's.",
                 "spyglass");
    define_options(app, opts);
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
    opts.command = program_and_args(rest);
    return opts;
}
