// The shim's C++ modules and what they share. Nothing here is exported.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "spy_runtime.h"

namespace spy {

// What the launcher asked for, read once from SPYGLASS_* variables.
struct Config {
  std::string output;  // empty: stderr
  bool errors = true, symbolize = false, break_on_error = false, stats = false;
  bool deterministic = false, follow = true, trace = true, nested = false;
  std::vector<std::string> breaks, filters, excludes;
  long frames = 0;     // 0: unlimited
  long dump_state_at = 0;    // --dump-state-at: the call whose state is written (0: none)
  std::string state_output;  // --state-output
  bool ui = false;           // --ui: the debugger (debugger.cpp) and its server
  bool ui_pause_at_start = false;
  long ui_pause_at_call = 0;  // --pause-at-call: the call the debugger stops before (0: none)
  std::string ui_bind, ui_library;
  unsigned ui_port = 0;
  bool numbers_calls() const { return dump_state_at > 0 || ui_pause_at_call > 0; }
};
const Config &config();
void load_config();
// Whether this is the session's first traced process (an exec'd image keeps its pid): it
// writes --output FILE, --state-output FILE and takes --port; any other one FILE.<pid> and
// any free port.
bool first_traced_process();
long mpi_rank();  // Open MPI's or PMI's rank of this process; -1 outside MPI
void apply_states();       // fills spy_state from the config
void stop_tracing();       // --frames reached: every command passes through (still numbered)
// What chooses the traced calls: --filter and --exclude, until the page (--ui) sets others
// with refilter, from then on; false once --frames ended the trace (nothing is printed then).
struct TraceFilters {
  std::vector<std::string> filter, exclude;
};
bool refilter(const TraceFilters &filters);
TraceFilters trace_filters();
void states_after_fork_in_child();

// A line being built; wrappers format into a thread's own line, then commit it whole.
struct Line {
  static constexpr size_t capacity = 4096;
  char text[capacity];
  size_t size = 0;
  void put(char c) {
    if (size < capacity - 2)
      text[size++] = c;
  }
  void put(const char *s);
  void put(const char *s, size_t n);
  void put_int(int64_t v);
  void put_uint(uint64_t v);
  void put_hex(uint64_t v);
  void put_double(double v);
  void put_float(float v);
};

// format.cpp
void format_call(Line &line, unsigned command, const spy_arg *args);
void format_result(Line &line, unsigned command, const spy_arg &result);
void format_value(Line &line, const spy_param &param, unsigned ns, const spy_arg *args, unsigned index);
const char *group_name_of(unsigned group, uint32_t value); // nullptr: none
const char *gl_enum_name(uint32_t value);
void format_pointer(Line &line, uint64_t value);

// output.cpp: buffered, whole lines, one lock
void open_output();
void write_line(const Line &line);
void write_text(const char *text);
void flush_output();
void output_after_fork_child();
// In a signal handler: the buffer is written, and until this ends every line
// goes straight to the file, without waiting for the lock.
class SignalOutput {
 public:
  SignalOutput();
  ~SignalOutput();
  SignalOutput(const SignalOutput &) = delete;
  SignalOutput &operator=(const SignalOutput &) = delete;

 private:
  bool locked_;
};

// trace.cpp
void thread_prefix(Line &line);
void print_stats();
void enable_stats();
double tick_ns();
bool take_pending_error(unsigned *error);
void close_open_line_for_signal(int sig);  // sig 0: an exit inside a call

// Takes the errors GL holds for the program into the thread's pending list, which the
// glGetError wrapper hands back first: a query of the shim's own can then read its own.
// false inside glBegin/glEnd, where asking glGetError is itself an error.
bool hold_program_errors();
// The errors held for the program, oldest first (what its next glGetError calls answer).
std::vector<unsigned> held_errors();
int thread_number();  // the calling thread's number in the trace (1: the first)

// state_dump.cpp: the program's calls numbered from 1 across threads in trace order (a GL
// library's nested calls left out), under --dump-state-at or --pause-at-call only. Before
// call N, --dump-state-at N writes the state its context answers as JSON, and at exit a
// word if the program never made call N; --pause-at-call N stops it in the debugger.
// Whether the call stopped in the debugger (--pause-at-call): it is not looked at again.
bool count_call(unsigned command, const spy_arg *args);
long this_threads_call_number();  // of the calling thread's last numbered call (0: none)
void dump_after_fork_in_child();  // a forked child numbers its own calls from 1
void dump_after_fork_in_parent();  // a child may make the calls (a wrapper script's)
void report_unreached_calls();  // at exit: --dump-state-at or --pause-at-call beyond the last call

// debugger.cpp: --ui, the live debugger. Its web server (libspyglass_ui.so) starts when the
// process first makes a context current, and prints its URL.
// The commands it must always see under --ui (spy_state bits for apply_states): making a
// context current (the server starts), and what ends a frame (frame breakpoints).
unsigned char debugger_watch_bits(unsigned command);
// Before a call it looks at (SPY_S_UI): stops the calling thread there if it should.
void debugger_before_call(unsigned command, const spy_arg *args);
// After it: `error` is the call's GL error (0: none, or not asked).
void debugger_after_call(unsigned command, const spy_arg *args, const spy_arg *result, unsigned error);
bool debugger_wants_errors();  // an error breakpoint is set: every GL call's error is asked
void debugger_frame_ended(long frame);
void debugger_pause_at_call(unsigned command, const spy_arg *args, long number);  // --pause-at-call
void debugger_after_fork_in_child();
void debugger_finish();  // at exit: the server closes
// For the page's call list: from now on the trace's end is kept across flushes, and the
// last `max_bytes` of it (written out or not), with how many bytes were ever traced.
void keep_recent_trace();
std::string recent_trace(size_t max_bytes, uint64_t *total);
bool is_drawing(unsigned command);  // glDraw*, glClear, glBegin, ...: what a frame draws with
long frames_ended();
// The program's frames of the calling thread's stack, outermost last, the shim's left out.
struct StackFrame {
  std::string object;  // the file's base name
  uintptr_t offset;    // into the object, for addr2line -e OBJECT
  std::string symbol;  // where dladdr knows one
  uintptr_t symbol_offset;
};
std::vector<StackFrame> program_stack();

// signals.cpp: flush on the signals that end a process, keep the application's handlers
void install_signal_handlers();

// signal_stack.cpp: this thread's alternate stack, so that a stack overflow is caught
void ensure_signal_stack();

// init.cpp: the statistics and the last flush, once, whichever way the process ends
void finish_trace();

// resolve.cpp
void *real_getter(unsigned ns);   // the real OSMesa/EGL/GLX getter, or null
int find_command(const char *name);  // index in spy_commands, or -1
int find_param(unsigned command, const char *name);  // by gl.xml's name: its index, or -1
// What spy_resolve gives for a function no loaded library provides (it says so when called).
bool is_missing_function(const void *function);
// Whether `address` lies in a GL interposer preloaded with the shim: an object that exports
// spyglass_gl_interposer (glremote). Its calls are not the program's; its GL functions stand
// in for the GL library's.
bool in_gl_interposer(const void *address);
// Whether the calling thread is the interposer's own (its `spyglass_gl_interposer_thread`
// says so): every call on it is untraced, whoever makes it.
bool interposer_owns_thread();
void note_untraced(const char *name);

// clock for --stats
uint64_t ticks();

}  // namespace spy
