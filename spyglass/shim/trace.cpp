// What happens around each traced call: the line, the error check after it,
// breakpoints before it, frame markers, and the statistics.
#include <dlfcn.h>
#include <execinfo.h>
#include <link.h>
#include <signal.h>
#include <time.h>
#include <x86intrin.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <vector>

#include "spy_internal.h"

namespace spy {

namespace {

constexpr int kMaxPending = 8;

// Per thread: its number, whether it is inside glBegin/glEnd, the errors the
// shim read that the application has not asked for yet, and the lines of the
// traced calls in progress. A call made inside another one waits with its line
// until the outermost call returns, so the lines come out in the order the calls
// began and none overwrites another's.
struct ThreadState {
  enum class Owner : unsigned char { kUnknown, kProgram, kInterposer };
  Owner owner = Owner::kUnknown;  // a GL interposer's own thread: nothing traced on it
  int id = 0;
  bool in_begin_end = false;
  unsigned pending[kMaxPending];
  int npending = 0;
  int depth = 0;                    // traced calls in progress
  const void *outer_caller = nullptr;  // who made the outermost one
  const void *outer_object = nullptr;  // its object, found when first needed
  struct PendingLine {
    Line text;
    bool open;
  };
  std::vector<PendingLine> lines;  // grows only while calls are nested
  size_t nlines = 0;
};
thread_local ThreadState thread_state;

std::atomic<int> thread_count{0};
std::atomic<long> frame_count{0};

struct CommandStats {
  std::atomic<uint64_t> calls{0}, ticks{0};
};
CommandStats *command_stats;  // spy_command_count entries, with --stats

const void *object_of(const void *address) {
  Dl_info info;
  return address && dladdr(address, &info) ? info.dli_fbase : nullptr;
}

// The address ranges of loaded objects that export `spyglass_gl_interposer`: libraries that
// interpose GL themselves (glremote), whose own GL calls are their business wherever they are
// made (its frame thread and its readbacks are not the program's calls). Found once.
struct AddressRange {
  uintptr_t begin, end;
};

std::vector<AddressRange> find_untraced_objects() {
  std::vector<AddressRange> ranges;
  const void *marker = dlsym(RTLD_DEFAULT, "spyglass_gl_interposer");
  const void *object = object_of(marker);
  if (!object)
    return ranges;
  struct Search {
    const void *object;
    std::vector<AddressRange> *ranges;
  } search{object, &ranges};
  dl_iterate_phdr(
      [](struct dl_phdr_info *info, size_t, void *data) {
        auto *s = static_cast<Search *>(data);
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const ElfW(Phdr) &segment = info->dlpi_phdr[i];
          if (segment.p_type != PT_LOAD)
            continue;
          const uintptr_t begin = info->dlpi_addr + segment.p_vaddr;
          if (object_of(reinterpret_cast<const void *>(begin)) == s->object)
            s->ranges->push_back({begin, begin + segment.p_memsz});
        }
        return 0;
      },
      &search);
  return ranges;
}

}  // namespace

bool interposer_owns_thread() {
  using Answer = bool (*)();
  static const auto answer = reinterpret_cast<Answer>(dlsym(RTLD_DEFAULT, "spyglass_gl_interposer_thread"));
  return answer && answer();
}

bool in_gl_interposer(const void *address) {
  static const std::vector<AddressRange> ranges = find_untraced_objects();
  const auto at = reinterpret_cast<uintptr_t>(address);
  for (const AddressRange &r : ranges)
    if (at >= r.begin && at < r.end)
      return true;
  return false;
}

namespace {

// A call made while another traced call is in progress on the thread, by
// another object than the one that made the outer call: the GL library's own
// business (Mesa's glFinish calls OSMesaGetCurrentContext). A call from the
// program's own object, say from its debug callback, is the program's.
bool made_by_library(ThreadState &t, const void *caller) {
  if (t.depth == 0)
    return false;
  if (!t.outer_object)
    t.outer_object = object_of(t.outer_caller);
  return object_of(caller) != t.outer_object;
}

// A new line at the end of the thread's pending ones; its index.
size_t add_line(ThreadState &t) {
  if (t.nlines == t.lines.size())
    t.lines.emplace_back();
  ThreadState::PendingLine &p = t.lines[t.nlines];
  p.text.size = 0;
  p.open = true;
  thread_prefix(p.text);
  return t.nlines++;
}

// The thread's lines, in the order their calls began, once the outermost
// call has returned.
void write_pending_lines(ThreadState &t) {
  for (size_t i = 0; i < t.nlines; ++i)
    write_line(t.lines[i].text);
  t.nlines = 0;
}

ThreadState &current() {
  ThreadState &t = thread_state;
  if (t.id == 0) {
    t.id = thread_count.fetch_add(1, std::memory_order_relaxed) + 1;
    ensure_signal_stack();
  }
  return t;
}

unsigned real_gl_get_error() {
  static int index = find_command("glGetError");
  using fn = unsigned (*)();
  return index < 0 ? 0 : reinterpret_cast<fn>(SPY_REAL(index))();
}

bool debugger_attached() {
  FILE *f = std::fopen("/proc/self/status", "r");
  if (!f)
    return false;
  char line[256];
  long tracer = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "TracerPid: %ld", &tracer) == 1)
      break;
  std::fclose(f);
  return tracer != 0;
}

// SIGTRAP stops a debugger right here; without one the shim says so and goes on.
void breakpoint(const char *why, unsigned command, const spy_arg *args) {
  if (debugger_attached()) {
    flush_output();
    raise(SIGTRAP);
    return;
  }
  Line line;
  thread_prefix(line);
  line.put("// breakpoint (");
  line.put(why);
  line.put(", no debugger attached): ");
  format_call(line, command, args);
  line.put('\n');
  write_line(line);
}

void put_stack(Line &line) {
  line.put(" [");
  if (config().deterministic) {
    line.put(" <stack> ]");
    return;
  }
  for (const StackFrame &frame : program_stack()) {
    line.put(' ');
    if (config().symbolize && !frame.symbol.empty()) {
      line.put(frame.symbol.c_str());
      line.put('+');
      line.put_hex(frame.symbol_offset);
    } else {
      line.put_hex(frame.offset);  // an offset into the object, which addr2line -e OBJECT resolves
    }
    line.put('(');
    line.put(frame.object.c_str());
    line.put(')');
  }
  line.put(" ]");
}

// The error GL holds after the program's call, kept for the program's own glGetError.
unsigned take_call_error(ThreadState &t) {
  const unsigned error = real_gl_get_error();
  if (error != 0 && t.npending < kMaxPending)
    t.pending[t.npending++] = error;  // handed back by the glGetError wrapper
  return error;
}

// The call's error, reported in the trace after the call's line.
unsigned check_error(ThreadState &t, unsigned command, const spy_arg *args) {
  const unsigned error = take_call_error(t);
  if (error == 0)
    return 0;
  Line &line = t.lines[add_line(t)].text;  // after the call's line
  t.lines[t.nlines - 1].open = false;
  line.put("Error: ");
  const char *name = group_name_of(spy_commands[find_command("glGetError")].result.group, error);
  if (name)
    line.put(name);
  else
    line.put_hex(error);
  put_stack(line);
  line.put('\n');
  if (config().break_on_error) {
    if (t.depth == 0)
      write_pending_lines(t);  // the debugger's stop shows the call and its error
    breakpoint("error", command, args);
  }
  return error;
}

// OSMesa has no swap: once OSMesaMakeCurrent has made a context current, a
// frame ends at the glFinish or glFlush that follows drawing.
std::atomic<bool> osmesa_current{false};
std::atomic<bool> drawn_since_frame{false};

}  // namespace

// Commands that draw into the framebuffer (glClear but not glClearColor).
bool is_drawing(unsigned command) {
  static const std::vector<bool> drawing = [] {
    static const char *const prefixes[] = {"glDraw", "glMultiDraw", "glBegin", "glCallList", "glBlitFramebuffer",
                                           "glDispatchCompute"};
    std::vector<bool> table(spy_command_count);
    for (unsigned i = 0; i < spy_command_count; ++i) {
      const char *name = spy_commands[i].name;
      table[i] = std::strcmp(name, "glClear") == 0;
      for (const char *p : prefixes)
        table[i] = table[i] || std::strncmp(name, p, std::strlen(p)) == 0;
    }
    return table;
  }();
  return drawing[command];
}

namespace {

bool ends_osmesa_frame(unsigned command, const spy_arg *result) {
  static const int make_current = find_command("OSMesaMakeCurrent");
  static const int finish = find_command("glFinish");
  static const int flush = find_command("glFlush");
  const int c = static_cast<int>(command);
  if (c == make_current) {
    if (result && result->u)
      osmesa_current.store(true, std::memory_order_relaxed);
    return false;
  }
  if (c != finish && c != flush) {
    if (is_drawing(command) && !drawn_since_frame.load(std::memory_order_relaxed))
      drawn_since_frame.store(true, std::memory_order_relaxed);
    return false;
  }
  return osmesa_current.load(std::memory_order_relaxed) && drawn_since_frame.exchange(false);
}

void end_frame() {
  long frame = frame_count.fetch_add(1, std::memory_order_relaxed) + 1;
  if (config().trace) {  // --no-trace: only the statistics
    Line line;
    line.put("// frame ");
    line.put_int(frame);
    line.put(" end\n");
    write_line(line);
  }
  if (config().frames > 0 && frame >= config().frames)
    stop_tracing();
  if (config().ui)
    debugger_frame_ended(frame);
}

}  // namespace

bool hold_program_errors() {
  ThreadState &t = current();
  if (t.in_begin_end)
    return false;
  // GL holds at most one error per kind; a few more reads than kinds end it anyway.
  for (int i = 0; i < 16; ++i) {
    unsigned error = real_gl_get_error();
    if (error == 0)
      break;
    if (t.npending < kMaxPending)
      t.pending[t.npending++] = error;
  }
  return true;
}

std::vector<unsigned> held_errors() {
  const ThreadState &t = thread_state;
  return std::vector<unsigned>(t.pending, t.pending + t.npending);
}

int thread_number() { return current().id; }

long frames_ended() { return frame_count.load(std::memory_order_relaxed); }

std::vector<StackFrame> program_stack() {
  void *frames[24];
  const int n = backtrace(frames, 24);
  Dl_info self;
  dladdr(reinterpret_cast<void *>(&program_stack), &self);
  std::vector<StackFrame> stack;
  for (int i = 0; i < n; ++i) {
    Dl_info info;
    if (!dladdr(frames[i], &info) || info.dli_fbase == self.dli_fbase)
      continue;  // the shim's own frames
    const auto at = reinterpret_cast<uintptr_t>(frames[i]);
    const char *base = info.dli_fname ? std::strrchr(info.dli_fname, '/') : nullptr;
    stack.push_back({base ? base + 1 : (info.dli_fname ? info.dli_fname : "?"),
                     at - reinterpret_cast<uintptr_t>(info.dli_fbase), info.dli_sname ? info.dli_sname : "",
                     info.dli_sname ? at - reinterpret_cast<uintptr_t>(info.dli_saddr) : 0});
  }
  return stack;
}


uint64_t ticks() { return __rdtsc(); }

// The time-stamp counter's rate, measured against the monotonic clock over
// the whole run, so no calibration loop delays the application.
namespace {
uint64_t start_ticks_value;
double start_ns_value;
double now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e9 + ts.tv_nsec;
}
}  // namespace

double tick_ns() {
  uint64_t elapsed = ticks() - start_ticks_value;
  return elapsed ? (now_ns() - start_ns_value) / static_cast<double>(elapsed) : 0.0;
}

// From a fatal-signal handler or an exit inside a call: the calls that never
// returned still get their lines.
void close_open_line_for_signal(int sig) {
  ThreadState &t = thread_state;
  for (size_t i = 0; i < t.nlines; ++i) {
    ThreadState::PendingLine &p = t.lines[i];
    if (!p.open)
      continue;
    p.text.put("; // did not return");
    if (sig) {
      p.text.put(": signal ");
      p.text.put_int(sig);
    }
    p.text.put('\n');
    p.open = false;
  }
  write_pending_lines(t);
}

void thread_prefix(Line &line) {
  if (thread_count.load(std::memory_order_relaxed) > 1) {
    line.put("[T");
    line.put_int(current().id);
    line.put("] ");
  }
}

void output_after_fork_child() { thread_state.nlines = 0; }

// Errors the shim read and the application has not asked for yet.
bool take_pending_error(unsigned *error) {
  ThreadState &t = current();
  if (t.npending == 0)
    return false;
  *error = t.pending[0];
  std::memmove(t.pending, t.pending + 1, sizeof t.pending[0] * static_cast<size_t>(--t.npending));
  return true;
}

void print_stats() {
  if (!command_stats)
    return;
  struct Row {
    unsigned command;
    uint64_t calls, ticks;
  };
  std::vector<Row> rows;
  uint64_t total_calls = 0, total_ticks = 0;
  for (unsigned i = 0; i < spy_command_count; ++i) {
    uint64_t calls = command_stats[i].calls.load(), t = command_stats[i].ticks.load();
    if (calls) {
      rows.push_back({i, calls, t});
      total_calls += calls;
      total_ticks += t;
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) {
    return a.ticks != b.ticks ? a.ticks > b.ticks : a.command < b.command;
  });
  double ns_per_tick = tick_ns();
  char text[256];
  write_text("// spyglass statistics\n");
  std::snprintf(text, sizeof text, "// %-40s %12s %14s %10s\n", "function", "calls", "total ms", "mean ns");
  write_text(text);
  for (const Row &r : rows) {
    if (config().deterministic)
      std::snprintf(text, sizeof text, "// %-40s %12llu %14s %10s\n", spy_commands[r.command].name,
                    static_cast<unsigned long long>(r.calls), "<time>", "<time>");
    else
      std::snprintf(text, sizeof text, "// %-40s %12llu %14.3f %10.1f\n", spy_commands[r.command].name,
                    static_cast<unsigned long long>(r.calls), r.ticks * ns_per_tick / 1e6,
                    r.ticks * ns_per_tick / static_cast<double>(r.calls));
    write_text(text);
  }
  long frames = frame_count.load();
  std::snprintf(text, sizeof text, "// %llu calls, %ld frames%s", static_cast<unsigned long long>(total_calls),
                frames, frames ? ", " : "\n");
  write_text(text);
  if (frames) {
    std::snprintf(text, sizeof text, "%.1f calls per frame\n", static_cast<double>(total_calls) / frames);
    write_text(text);
  }
}

void enable_stats() {
  if (!command_stats)
    command_stats = new CommandStats[spy_command_count];
  start_ticks_value = ticks();
  start_ns_value = now_ns();
}

}  // namespace spy

extern "C" {

void spy_begin(struct spy_call *call, unsigned command, const spy_arg *args, const void *caller) {
  using namespace spy;
  ThreadState::Owner &owner = thread_state.owner;
  if (owner == ThreadState::Owner::kUnknown)
    owner = interposer_owns_thread() ? ThreadState::Owner::kInterposer : ThreadState::Owner::kProgram;
  if (owner == ThreadState::Owner::kInterposer || spy::in_gl_interposer(caller)) {
    call->state = SPY_S_UNTRACED;
    return;
  }
  ThreadState &t = current();
  unsigned char state = spy_state[command];
  call->nested = state != SPY_S_DEPTH && made_by_library(t, caller);
  if (call->nested) {
    // Not the program's call: never counted, checked or stopped at (reading
    // the error would take it from the library); printed with --nested only.
    state = config().nested && (state & SPY_S_PRINT) ? SPY_S_PRINT : 0;
  }
  if (t.depth++ == 0) {
    t.outer_caller = caller;
    t.outer_object = nullptr;
  }
  call->state = state;
  call->command = command;
  const bool stopped = (state & SPY_S_COUNT) && count_call(command, args);
  if ((state & ~SPY_S_COUNT) == SPY_S_DEPTH)  // left out by a filter: only seen
    return;
  call->args = args;
  call->line = -1;
  if ((state & SPY_S_UI) && !stopped)  // a step from --pause-at-call's stop goes on from this call
    debugger_before_call(command, args);
  if (state & SPY_S_BREAK)
    breakpoint("--break", command, args);
  if (state & SPY_S_PRINT) {
    call->line = static_cast<int>(add_line(t));
    format_call(t.lines[call->line].text, command, args);
  }
  call->start_ticks = (state & SPY_S_STATS) ? ticks() : 0;
}

void spy_end(struct spy_call *call, const spy_arg *result) {
  using namespace spy;
  unsigned char state = call->state;
  if (state == SPY_S_UNTRACED)
    return;
  if ((state & ~SPY_S_COUNT) == SPY_S_DEPTH) {  // left out by a filter, but frames still end
    ThreadState &t = thread_state;
    if (t.depth > 0)
      --t.depth;
    // And glBegin/glEnd are still known, where the shim must ask GL nothing.
    const unsigned char flags = spy_commands[call->command].flags;
    if (!call->nested && (flags & SPY_F_BEGIN))
      t.in_begin_end = true;
    if (!call->nested && (flags & SPY_F_END))
      t.in_begin_end = false;
    if (t.depth == 0 && ((spy_commands[call->command].flags & SPY_F_FRAME) || ends_osmesa_frame(call->command, result)))
      end_frame();
    return;
  }
  unsigned command = call->command;
  if (state & SPY_S_STATS) {
    uint64_t spent = ticks() - call->start_ticks;
    command_stats[command].calls.fetch_add(1, std::memory_order_relaxed);
    command_stats[command].ticks.fetch_add(spent, std::memory_order_relaxed);
  }
  const spy_command &c = spy_commands[command];
  ThreadState &t = current();
  if (call->line >= 0 && static_cast<size_t>(call->line) < t.nlines && t.lines[call->line].open) {
    Line &line = t.lines[call->line].text;
    if (result)
      format_result(line, command, *result);
    line.put(call->nested ? "; // nested\n" : ";\n");
    t.lines[call->line].open = false;
  }
  if (t.depth > 0)
    --t.depth;
  if (call->nested)
    return;
  if (c.flags & SPY_F_BEGIN)
    t.in_begin_end = true;
  if (c.flags & SPY_F_END)
    t.in_begin_end = false;
  // Asking glGetError between glBegin and glEnd is itself an error. Inside
  // another call (the program's debug callback) the error is the outer call's,
  // which is checked when it returns.
  const bool may_ask_error = c.ns == SPY_NS_GL && !t.in_begin_end && t.depth == 0 && !(c.flags & SPY_F_NO_ERROR_CHECK);
  unsigned error = 0;
  if ((state & SPY_S_ERRORS) && may_ask_error)
    error = check_error(t, command, call->args);
  else if ((state & SPY_S_UI) && may_ask_error && debugger_wants_errors())
    error = take_call_error(t);  // for the debugger's error breakpoint, not printed
  if (t.depth == 0)
    write_pending_lines(t);
  if (state & SPY_S_UI)
    debugger_after_call(command, call->args, result, error);
  if ((c.flags & SPY_F_FRAME) || ends_osmesa_frame(command, result))
    end_frame();
}

}  // extern "C"
