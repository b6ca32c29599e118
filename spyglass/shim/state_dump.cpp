// --dump-state-at N: the program's calls numbered from 1 across its threads in the order
// they begin (the trace's order; a GL library's nested calls are not the program's), and
// before call N runs, the state its context answers (gl_state.h), asked on the program's
// own thread, as strict JSON.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "gl_state.h"
#include "spy_internal.h"

namespace spy {
namespace {

std::atomic<long> calls_made{0};
thread_local long last_number = 0;  // the calling thread's
std::atomic<bool> forked{false};     // this process started a child

// A forked or exec'd child numbers its own calls from 1 and writes FILE.<pid>.
std::string dump_path() {
  const std::string &base = config().state_output;
  return first_traced_process() ? base : base + "." + std::to_string(getpid());
}

void write_dump(unsigned command, const spy_arg *args, long number) {
  using json = nlohmann::ordered_json;
  const auto started = std::chrono::steady_clock::now();
  Line call_text;
  format_call(call_text, command, args);
  json dump = {{"version", 1},
               {"call", {{"number", number},
                         {"thread", thread_number()},
                         {"command", spy_commands[command].name},
                         {"text", std::string(call_text.text, call_text.size)}}}};
  dump.update(ask_context_state());
  // From the stop until the state is in memory, before it is encoded and written.
  const double asked_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  const std::string path = dump_path();
  std::ofstream out(path);
  out << dump.dump(1, ' ', false, json::error_handler_t::replace) << '\n';  // a string's bytes cut mid-character
  if (!out) {
    std::fprintf(stderr, "spyglass: error: --state-output %s: cannot be written\n", path.c_str());
    return;
  }
  std::fprintf(stderr, "spyglass: the state before call %ld (%s) is in %s (asked in %.2f ms)\n", number,
               spy_commands[command].name, path.c_str(), asked_ms);
}

}  // namespace

bool count_call(unsigned command, const spy_arg *args) {
  const long number = last_number = calls_made.fetch_add(1, std::memory_order_relaxed) + 1;
  if (number == config().dump_state_at) {
    try {
      write_dump(command, args, number);
    } catch (const std::exception &e) {  // never into the program's GL call
      std::fprintf(stderr, "spyglass: error: --dump-state-at %ld: %s\n", number, e.what());
    }
  }
  if (number != config().ui_pause_at_call) return false;
  debugger_pause_at_call(command, args, number);
  return true;
}

long this_threads_call_number() { return last_number; }

void dump_after_fork_in_child() { calls_made.store(0), last_number = 0, forked = false; }

void dump_after_fork_in_parent() { forked = true; }

// By the first traced process, or any that made calls: a wrapper (a shell) that made none but
// started children leaves the word to them.
void report_unreached_calls() {
  const long made = calls_made.load();
  if (made == 0 && (!first_traced_process() || forked)) return;
  if (config().dump_state_at > made)
    std::fprintf(stderr, "spyglass: --dump-state-at %ld: the program made %ld calls; no state was written\n",
                 config().dump_state_at, made);
  if (config().ui_pause_at_call > made)
    std::fprintf(stderr, "spyglass: --pause-at-call %ld: the program made %ld calls; it never stopped there\n",
                 config().ui_pause_at_call, made);
}

}  // namespace spy
