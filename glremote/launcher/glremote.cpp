// glremote: runs a GLX program with its GL on this machine's back end (EGL by default) and
// its frames drawn into its windows on $DISPLAY, an X server that needs no GLX.
//
//   glremote [options] [--] PROGRAM [ARGS...]
//
// Turns the options into GLREMOTE_* environment variables (read by libglremote.so, see
// ../README.md), puts libglremote.so first in LD_PRELOAD and execs PROGRAM, so PROGRAM's
// exit status and signals are its own. Every bad input is one line
// `glremote: error: <what>: <why>` on stderr and exit 2.
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "command_line.h"
#include "launch_error.h"
#include "preload.h"

#include <X11/Xlib.h>  // last: its macros (Success, None) would break CLI11's names

namespace {

constexpr const char *kVersion = "glremote 0.1.0";
constexpr const char *kUsage = "glremote [options] [--] PROGRAM [ARGS...]";

struct Options {
    std::string backend = "egl";
    std::string render_display;
    bool stats = false;
    bool no_spoil = false;
    double fps = 0;  // 0: no cap
    double refresh_rate = 60;
    std::string lib;
    std::vector<std::string> command;
};

const CLI::Validator kBackend(
    [](std::string &name) -> std::string {
        if (name == "egl" || name == "glx" || name == "osmesa") return {};
        return "unknown back end '" + name + "' (egl, glx or osmesa)";
    },
    "");

// A number of frames a second, from `lowest` (excluded where `open`) to 1000.
CLI::Validator frames_a_second(double lowest, bool open) {
    return CLI::Validator(
        [lowest, open](std::string &text) -> std::string {
            char *end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !(open ? value > lowest : value >= lowest) || !(value <= 1000))
                return "'" + text + "' is not a number of frames a second " + (open ? "above " : "from ") +
                       std::to_string(static_cast<int>(lowest)) + " to 1000";
            return {};
        },
        "");
}

std::optional<Options> parse_options(int argc, char **argv) {
    Options opts;
    CLI::App app("Run a GLX program with its rendering on this machine's GL and its frames shown in its\n"
                 "windows on $DISPLAY, which needs no GLX (Xvfb, a VNC server, an X server across the network).",
                 "glremote");
    launcher::configure(app, kUsage, kVersion);
    app.footer("Example:\n  glremote --stats -- glxgears");
    launcher::add_value(app, "--backend", opts.backend,
                        "Where GL runs: egl (a GPU through EGL_EXT_platform_device, else the surfaceless "
                        "platform; the default), osmesa (Mesa's off-screen library), or glx (a GLX display of this machine, "
                        "--render-display)",
                        "NAME", kBackend);
    launcher::add_value(app, "--render-display", opts.render_display,
                        "The GLX display the glx back end renders on", "DISPLAY", launcher::kNonEmptyPath);
    launcher::add_flag(app, "--stats", opts.stats,
                       "Print frames delivered and dropped, per-stage times and image bytes at exit (and on "
                       "SIGTERM, SIGINT, SIGHUP)");
    launcher::add_value(app, "--fps", opts.fps,
                        "Show at most N frames a second per window (0: no cap, the default); the newest frame is "
                        "always shown once it is due",
                        "N", frames_a_second(0, false));
    launcher::add_value(app, "--refresh-rate", opts.refresh_rate,
                        "The display's refresh rate that a swap interval counts in (glXSwapIntervalEXT, MESA, "
                        "SGI): a window with interval N swaps at most HZ/N times a second (default 60)",
                        "HZ", frames_a_second(0, true));
    launcher::add_flag(app, "--no-spoil", opts.no_spoil,
                       "Never drop a frame: the program waits for the display instead (by default a frame still "
                       "waiting when the next one comes is dropped)");
    launcher::add_value(app, "--lib", opts.lib, "Preload this libglremote.so instead of the one found", "PATH",
                        launcher::kNonEmptyPath);
    std::optional<std::vector<std::string>> command = launcher::parse(app, argc, argv, kUsage);
    if (!command) return std::nullopt;
    opts.command = std::move(*command);
    if (!opts.render_display.empty() && opts.backend != "glx")
        fail("--render-display", "only the glx back end renders on a display");
    if (opts.backend == "glx" && opts.render_display.empty())
        fail("--backend", "glx needs --render-display DISPLAY, a GLX display of this machine");
    return opts;
}

// The glx back end's display must answer and have GLX.
void check_render_display(const std::string &name) {
    Display *probe = XOpenDisplay(name.c_str());
    if (!probe) fail("--render-display", "cannot open the X server '" + name + "'");
    int opcode = 0, event = 0, error = 0;
    const bool glx = XQueryExtension(probe, "GLX", &opcode, &event, &error);
    XCloseDisplay(probe);
    if (!glx) fail("--render-display", "'" + name + "' has no GLX");
}

// libglremote_gl.so (GL's entries, which OSMesa's contexts need) in `lib`'s folder.
std::string gl_entries_beside(const std::string &lib) {
    const std::string folder = lib.substr(0, lib.find_last_of('/') + 1);
    const std::string entries = folder + "libglremote_gl.so";
    if (access(entries.c_str(), R_OK) != 0)
        fail("--backend", "osmesa needs " + entries + " beside " + lib + ", which is missing");
    return entries;
}

}  // namespace

int main(int argc, char **argv) {
    try {
        const std::optional<Options> opts = parse_options(argc, argv);
        if (!opts) return 0;
        const char *display = std::getenv("DISPLAY");
        if (display == nullptr || *display == '\0')
            fail("DISPLAY", "not set (glremote shows the program's windows on $DISPLAY)");
        // The X server the frames go to must answer now, not only once PROGRAM has started.
        if (Display *probe = XOpenDisplay(display)) XCloseDisplay(probe);
        else fail("DISPLAY", std::string("cannot open the X server '") + display + "'");
        if (opts->backend == "glx") check_render_display(opts->render_display);
        launcher::EnvVars environment = {
            {"GLREMOTE_BACKEND", opts->backend},
            {"GLREMOTE_RENDER_DISPLAY", opts->render_display},
            {"GLREMOTE_STATS", opts->stats ? "1" : "0"},
            {"GLREMOTE_SPOIL", opts->no_spoil ? "0" : "1"},
            {"GLREMOTE_FPS", std::to_string(opts->fps)},
            {"GLREMOTE_REFRESH_RATE", std::to_string(opts->refresh_rate)},
        };
        const std::string lib = launcher::find_library(
            "--lib", opts->lib, "GLREMOTE_LIB", argv[0],
            {"libglremote.so", "../lib/libglremote.so", "../lib/x86_64-linux-gnu/libglremote.so"});
        const char *existing = std::getenv("LD_PRELOAD");
        // libglremote.so first; OSMesa's GL entries right after it, before the rest.
        const std::string rest =
            opts->backend == "osmesa" ? launcher::preload_list(gl_entries_beside(lib), existing) : (existing ? existing : "");
        environment.emplace_back("LD_PRELOAD", launcher::preload_list(lib, rest.c_str()));
        launcher::exec_program(opts->command, environment);
    } catch (const LauncherError &e) {
        std::cerr << "glremote: error: " << e.what() << '\n';
        return e.status();
    }
}
