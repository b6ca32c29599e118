// spyglass: the launcher of the OpenGL call tracer.
//
//   spyglass [options] [--] PROGRAM [ARGS...]
//
// Turns the command-line options into SPYGLASS_* environment variables (the protocol the
// shim reads, see README.md), puts libspyglass.so first in LD_PRELOAD and execs PROGRAM.
// It never forks: PROGRAM replaces it, so its exit status and signals are PROGRAM's own.
// Every bad input is one line `spyglass: error: <what>: <why>` on stderr and exit 2.

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr const char *kVersion = "spyglass 0.1.0";
constexpr const char *kUsage = "spyglass [options] [--] PROGRAM [ARGS...]";
constexpr unsigned long kMaxFrames = 1000000000;

using EnvVars = std::vector<std::pair<std::string, std::string>>;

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
    std::string shim;
    std::vector<std::string> command;  // PROGRAM ARGS...
};

[[noreturn]] void fail(std::string_view what, std::string_view why, int status = 2) {
    std::cerr << "spyglass: error: " << what << ": " << why << '\n';
    std::exit(status);
}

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

void define_options(CLI::App &app, Options &opts) {
    app.formatter(std::make_shared<Formatter>());
    app.prefix_command();
    app.set_version_flag("--version", kVersion, "Print the version and exit");
    app.footer("Example:\n  spyglass --output trace.txt --exclude 'glUniform*' -- ./app");

    app.add_option("-o,--output", opts.output, "Write the trace to FILE (default: stderr); %r in FILE becomes the MPI rank")
        ->type_name("FILE")
        ->check(kNonEmptyPath)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    add_switch(app, "errors", opts.errors, "Report GL errors after every call (the default)",
               "Do not check for GL errors");
    add_flag(app, "--symbolize", opts.symbolize, "Symbolize the addresses in reports (function, file:line)");
    add_globs(app, "--break", opts.breaks, "Break (SIGTRAP) on calls matching GLOB; repeatable");
    add_flag(app, "--break-on-error", opts.break_on_error, "Break (SIGTRAP) when a call raises a GL error");
    add_globs(app, "--filter", opts.filter, "Trace only calls matching GLOB; repeatable");
    add_globs(app, "--exclude", opts.exclude, "Do not trace calls matching GLOB; repeatable");
    add_flag(app, "--stats", opts.stats, "Print call statistics at exit");
    app.add_option("--frames", opts.frames, "Stop tracing after N frames (0: unlimited, the default)")
        ->type_name("N")
        ->check(kFrameCount)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    add_flag(app, "--deterministic", opts.deterministic, "Make the trace the same from run to run");
    add_flag(app, "--no-follow", opts.no_follow, "Do not trace the programs PROGRAM starts");
    add_flag(app, "--no-trace", opts.no_trace, "Print no calls; --stats and error checks still run");
    app.add_option("--shim", opts.shim, "Preload this libspyglass.so instead of the one found")
        ->type_name("PATH")
        ->check(kNonEmptyPath)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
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

Options parse(int argc, char **argv) {
    Options opts;
    CLI::App app("Trace every OpenGL call PROGRAM makes: spyglass sets the SPYGLASS_* environment, preloads\n"
                 "libspyglass.so and execs PROGRAM. Everything from PROGRAM (or after --) is PROGRAM's.",
                 "spyglass");
    define_options(app, opts);
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success &e) {  // --help, --version: printed to stdout, exit 0
        std::exit(app.exit(e));
    } catch (const CLI::ParseError &e) {
        std::cerr << "spyglass: error: " << one_line(e) << '\n';
        std::exit(2);
    }
    const std::vector<std::string> rest = app.remaining();
    reject_empty_values(app, {argv + 1, argv + argc - rest.size()});
    opts.command = program_and_args(rest);
    return opts;
}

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
    const Options opts = parse(argc, argv);
    EnvVars environment = spyglass_environment(opts);
    environment.emplace_back("LD_PRELOAD", preload_list(find_shim(opts, argv[0]), std::getenv("LD_PRELOAD")));
    exec(opts.command, environment);
}
