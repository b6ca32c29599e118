// The launcher's options: CLI11, with every error one line (LauncherError).
#include "options.h"

#include <utility>

#include "command_line.h"

namespace {

using launcher::add_flag;
using launcher::add_value;
using launcher::as_flag;
using launcher::kNonEmptyPath;

constexpr unsigned long kMaxFrames = 1000000000;

// --- validation --------------------------------------------------------------------------

const CLI::Validator kGlob(
    [](std::string &glob) -> std::string {
        if (glob.empty()) return "empty glob";
        if (glob.find(',') != std::string::npos) return "glob '" + glob + "' contains ','";
        return {};
    },
    "");

constexpr unsigned long kMaxCall = 1000000000000UL;

const CLI::Validator kCallNumber(
    [](std::string &text) -> std::string {
        const std::string why = "'" + text + "' is not an integer from 1 to " + std::to_string(kMaxCall);
        if (text.empty() || text.size() > 13 || text.find_first_not_of("0123456789") != std::string::npos)
            return why;
        const unsigned long n = std::stoul(text);
        return n < 1 || n > kMaxCall ? why : std::string{};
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
    launcher::configure(app, kUsage, kVersion);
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
    add_value(app, "--dump-state-at", opts.dump_state_at,
              "Before the program's call N (counted from 1 across its threads in the order calls begin, "
              "filtered ones too, a GL library's nested ones not), write the GL state its context answers to "
              "--state-output as JSON",
              "N", kCallNumber);
    add_value(app, "--state-output", opts.state_output, "Where --dump-state-at writes (default: state.json)", "FILE",
              kNonEmptyPath);
    app.add_option("--diff", opts.diff, "Name each key that differs between two --dump-state-at files, and exit")
        ->type_name("A.json B.json")
        ->expected(2)
        ->check(kNonEmptyPath);
    CLI::Option *ui = as_flag(app.add_flag(
        "--ui", opts.ui,
        "Debug PROGRAM live in the browser: each process that makes a GL context current serves a page (pause, "
        "step, breakpoints, its GL state and framebuffer) and prints its URL"));
    as_flag(app.add_flag("--pause-at-start", opts.pause_at_start,
                         "--ui: stop each process at its first GL call after its server starts, until the page "
                         "continues it (to set breakpoints first)"))
        ->needs(ui);
    add_value(app, "--pause-at-call", opts.pause_at_call,
              "--ui: stop before the program's call N (numbered as --dump-state-at numbers them), until the page "
              "continues it; every call is then seen, so the program runs slower for the whole run",
              "N", kCallNumber)
        ->needs(ui);
    app.add_option("--port", opts.port, "--ui: the TCP port of the first traced process (default 0: any free one)")
        ->type_name("N")
        ->check(CLI::Range(0, 65535))
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
        ->needs(ui);
    app.add_option("--bind", opts.bind, "--ui: the address to listen on (default 127.0.0.1; 0.0.0.0 exposes it)")
        ->type_name("ADDR")
        ->check(kNonEmptyPath)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
        ->needs(ui);
    add_value(app, "--shim", opts.shim, "Preload this libspyglass.so instead of the one found", "PATH", kNonEmptyPath);
}

}  // namespace

std::optional<Options> parse_options(int argc, char **argv) {
    Options opts;
    CLI::App app("Trace every OpenGL call PROGRAM makes: spyglass sets the SPYGLASS_* environment, preloads\n"
                 "libspyglass.so and execs PROGRAM. Everything from PROGRAM (or after --) is PROGRAM's.",
                 "spyglass");
    define_options(app, opts);
    std::optional<std::vector<std::string>> command =
        launcher::parse(app, argc, argv, kUsage, [&opts] { return opts.diff.empty(); });
    if (!command) return std::nullopt;
    opts.command = std::move(*command);
    return opts;
}
