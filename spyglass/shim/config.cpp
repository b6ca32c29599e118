// The launcher's options, as SPYGLASS_* environment variables, and what they
// mean for each command: printed, counted, checked, or a breakpoint.
#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <mutex>
#include <new>
#include <cstdlib>
#include <cstring>

#include "spy_internal.h"

namespace spy {

namespace {

Config the_config;

bool flag(const char *name, bool fallback) {
  const char *v = std::getenv(name);
  return v && *v ? std::strcmp(v, "0") != 0 : fallback;
}

std::vector<std::string> globs(const char *name) {
  std::vector<std::string> out;
  const char *v = std::getenv(name);
  for (const char *p = v; p && *p;) {
    const char *comma = std::strchr(p, ',');
    size_t n = comma ? static_cast<size_t>(comma - p) : std::strlen(p);
    if (n)
      out.emplace_back(p, n);
    p = comma ? comma + 1 : p + n;
  }
  return out;
}

bool matches_any(const std::vector<std::string> &patterns, const char *name) {
  for (const std::string &g : patterns)
    if (fnmatch(g.c_str(), name, 0) == 0)
      return true;
  return false;
}

}  // namespace

const Config &config() { return the_config; }

void load_config() {
  Config &c = the_config;
  const char *output = std::getenv("SPYGLASS_OUTPUT");
  c.output = output ? output : "";
  c.errors = flag("SPYGLASS_ERRORS", true);
  c.symbolize = flag("SPYGLASS_SYMBOLIZE", false);
  c.break_on_error = flag("SPYGLASS_BREAK_ON_ERROR", false);
  c.stats = flag("SPYGLASS_STATS", false);
  c.deterministic = flag("SPYGLASS_DETERMINISTIC", false);
  c.follow = flag("SPYGLASS_FOLLOW", true);
  c.trace = flag("SPYGLASS_TRACE", true);
  c.nested = flag("SPYGLASS_NESTED", false);
  c.breaks = globs("SPYGLASS_BREAK");
  c.filters = globs("SPYGLASS_FILTER");
  c.excludes = globs("SPYGLASS_EXCLUDE");
  const char *frames = std::getenv("SPYGLASS_FRAMES");
  c.frames = frames ? std::atol(frames) : 0;
  const char *dump_at = std::getenv("SPYGLASS_DUMP_STATE_AT");
  c.dump_state_at = dump_at ? std::atol(dump_at) : 0;
  const char *state_output = std::getenv("SPYGLASS_STATE_OUTPUT");
  c.state_output = state_output && *state_output ? state_output : "state.json";
  c.ui = flag("SPYGLASS_UI", false);
  c.ui_pause_at_start = flag("SPYGLASS_UI_PAUSE_AT_START", false);
  const char *pause_at = std::getenv("SPYGLASS_UI_PAUSE_AT_CALL");
  c.ui_pause_at_call = c.ui && pause_at ? std::atol(pause_at) : 0;
  const char *bind = std::getenv("SPYGLASS_UI_BIND");
  c.ui_bind = bind && *bind ? bind : "127.0.0.1";
  const char *port = std::getenv("SPYGLASS_UI_PORT");
  c.ui_port = port ? static_cast<unsigned>(std::atol(port)) : 0;
  const char *library = std::getenv("SPYGLASS_UI_LIBRARY");
  c.ui_library = library ? library : "";
  // The first traced process claims the session; its children (forked, exec'd) see its pid.
  const char *owner = std::getenv("SPYGLASS_OWNER_PID");
  if (!owner || !*owner) setenv("SPYGLASS_OWNER_PID", std::to_string(getpid()).c_str(), 1);
}

long mpi_rank() {
  const char *rank = std::getenv("OMPI_COMM_WORLD_RANK");
  if (!rank || !*rank) rank = std::getenv("PMI_RANK");
  return rank && *rank ? std::atol(rank) : -1;
}

bool first_traced_process() {
  const char *owner = std::getenv("SPYGLASS_OWNER_PID");
  return !owner || std::atol(owner) == static_cast<long>(getpid());
}

namespace {

// refilter and stop_tracing, one at a time: a trace ended by --frames stays ended.
std::mutex states_lock;
bool tracing_stopped = false;
TraceFilters current_filters;  // what chooses the traced calls now (the options, then the page)

// The bits the options give each command, with these --filter and --exclude globs.
std::vector<unsigned char> option_states(const std::vector<std::string> &filters,
                                         const std::vector<std::string> &excludes) {
  const Config &c = the_config;
  std::vector<unsigned char> states(spy_command_count);
  bool any_chosen = false;
  for (unsigned i = 0; i < spy_command_count; ++i) {
    const char *name = spy_commands[i].name;
    unsigned char state = 0;
    bool chosen = (filters.empty() || matches_any(filters, name)) && !matches_any(excludes, name);
    if (chosen) {
      if (c.trace)
        state |= SPY_S_PRINT;
      if (c.stats)
        state |= SPY_S_STATS;
      if (c.errors || c.break_on_error)
        state |= SPY_S_ERRORS;
    }
    if (matches_any(c.breaks, name))
      state |= SPY_S_BREAK;
    // A call left out by a filter is still seen, so that what the library
    // calls inside it is not taken for the program's (below, when any is chosen).
    if (!chosen)
      state |= SPY_S_DEPTH;
    if (c.numbers_calls())  // every call numbered, printed or not
      state |= SPY_S_COUNT;
    any_chosen |= (chosen && (state & ~(SPY_S_DEPTH | SPY_S_BREAK | SPY_S_COUNT))) || (state & SPY_S_COUNT);
    states[i] = state;
  }
  if (!any_chosen)  // nothing is printed or counted: no call needs to be seen
    for (unsigned char &state : states) state &= static_cast<unsigned char>(~SPY_S_DEPTH);
  if (c.ui)
    for (unsigned i = 0; i < spy_command_count; ++i) states[i] |= debugger_watch_bits(i);
  return states;
}

}  // namespace

// Decided once per command, so a wrapper tests one byte per call.
void apply_states() {
  const std::vector<unsigned char> states = option_states(the_config.filters, the_config.excludes);
  std::copy(states.begin(), states.end(), spy_state);
  current_filters = {the_config.filters, the_config.excludes};
}

bool refilter(const TraceFilters &filters) {
  std::lock_guard<std::mutex> lock(states_lock);
  if (tracing_stopped) return false;
  const std::vector<unsigned char> states = option_states(filters.filter, filters.exclude);
  for (unsigned i = 0; i < spy_command_count; ++i) {
    // What the debugger set (a breakpoint's SPY_S_UI) stays.
    unsigned char old = __atomic_load_n(&spy_state[i], __ATOMIC_RELAXED);
    while (!__atomic_compare_exchange_n(&spy_state[i], &old,
                                        static_cast<unsigned char>(states[i] | (old & SPY_S_UI)), true,
                                        __ATOMIC_RELAXED, __ATOMIC_RELAXED)) {
    }
  }
  current_filters = filters;
  return true;
}

TraceFilters trace_filters() {
  std::lock_guard<std::mutex> lock(states_lock);
  return current_filters;
}

void states_after_fork_in_child() {
  new (&states_lock) std::mutex;  // another thread of the parent may have held it
}

// Every command passes through, but --dump-state-at still numbers the calls and the
// debugger still looks at what it looks at.
void stop_tracing() {
  std::lock_guard<std::mutex> lock(states_lock);
  tracing_stopped = true;
  // Atomically: the debugger's server thread sets and clears SPY_S_UI meanwhile.
  for (unsigned i = 0; i < spy_command_count; ++i) {
    __atomic_fetch_and(&spy_state[i], static_cast<unsigned char>(SPY_S_COUNT | SPY_S_UI), __ATOMIC_RELAXED);
    if (the_config.ui) __atomic_fetch_or(&spy_state[i], debugger_watch_bits(i), __ATOMIC_RELAXED);
  }
}

}  // namespace spy
