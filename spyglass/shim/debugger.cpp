// --ui: the live debugger's side in the traced process.
//
// Breakpoints, pauses and steps set SPY_S_UI on the commands they need to see, so with none
// set the wrappers' cost is today's. A thread that should stop stops in its own GL call, on
// its own thread and context: it asks its context for the state and the colour buffer
// (gl_state.h), publishes the view and waits until the page continues or steps it. Other
// threads go on unless paused too. The page talks to the web server of libspyglass_ui.so
// (../ui/ui_server.h), which this file loads when the process first makes a context current;
// what each message means, and what is checked of it, is here.
#include <arpa/inet.h>
#include <dirent.h>
#include <dlfcn.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>

#include "gl_images.h"
#include "gl_objects.h"
#include "gl_program.h"
#include "gl_state.h"
#include "spy_internal.h"
#include "ui_server.h"

namespace spy {
namespace {

using json = nlohmann::ordered_json;

constexpr size_t kMaxBreakpoints = 64, kMaxConditions = 8, kMaxGlob = 200, kCallListLines = 200,
                 kCallListBytes = 16 * 1024;
constexpr auto kCallListPeriod = std::chrono::milliseconds(200);  // the page's call list, while running
constexpr const char *kPaused = "paused";

// Sets or clears SPY_S_UI of a command; atomically, as stop_tracing changes other bits.
void set_ui_bit(unsigned command, bool on) {
  if (on)
    __atomic_fetch_or(&spy_state[command], static_cast<unsigned char>(SPY_S_UI), __ATOMIC_RELAXED);
  else
    __atomic_fetch_and(&spy_state[command], static_cast<unsigned char>(~SPY_S_UI), __ATOMIC_RELAXED);
}

// --- breakpoints ---------------------------------------------------------------------------

// `param op value`: gl.xml's parameter name; the value a number or an enum's name.
struct Condition {
  std::string param, op;
  long double value;
};

struct Breakpoint {
  int id = 0;
  std::string function;  // a glob; empty for the error and frame breakpoints
  bool on_error = false;
  long frame = 0;        // stops at the first call of frame N
  std::string condition_text;
  std::vector<Condition> conditions;
  long hits_wanted = 0;  // stops on the N-th hit only; 0: on every hit
  long hits = 0;
  std::vector<bool> commands;  // a function breakpoint's: the matches and their aliases
};

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

int alias_root(unsigned command) {
  int c = static_cast<int>(command);
  for (int hops = 0; hops < 8 && spy_commands[c].alias >= 0; ++hops) c = spy_commands[c].alias;
  return c;
}

// The commands a glob names, and every command gl.xml makes an alias of one of them (or of
// what they alias): glDrawArraysEXT stops a breakpoint on glDrawArrays, and the other way.
std::vector<bool> commands_matching(const std::string &glob) {
  std::vector<bool> roots(spy_command_count), matched(spy_command_count);
  for (unsigned i = 0; i < spy_command_count; ++i)
    if (fnmatch(glob.c_str(), spy_commands[i].name, 0) == 0) roots[static_cast<unsigned>(alias_root(i))] = true;
  bool any = false;
  for (unsigned i = 0; i < spy_command_count; ++i)
    any |= matched[i] = roots[static_cast<unsigned>(alias_root(i))];
  if (!any) throw ProtocolError("no GL, GLX, EGL or OSMesa function matches '" + glob + "'");
  return matched;
}

bool enum_value(const std::string &name, long double &value) {
  for (unsigned i = 0; i < spy_gl_enum_count; ++i)
    if (name == spy_gl_enums[i].name) return value = spy_gl_enums[i].value, true;
  for (unsigned g = 0; g < spy_group_count; ++g)
    for (unsigned i = 0; i < spy_groups[g].count; ++i) {
      const spy_enum &e = spy_enum_entries[spy_groups[g].first + i];
      if (name == e.name) return value = e.value, true;
    }
  return false;
}

std::vector<Condition> parse_conditions(const std::string &text, const std::vector<bool> &commands) {
  static const std::regex term(R"(\s*([A-Za-z_][A-Za-z0-9_]*)\s*(==|!=|<=|>=|<|>)\s*(\S+)\s*)");
  std::vector<Condition> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find("&&", start), text.size());
    const std::string part = text.substr(start, end - start);
    std::smatch m;
    if (!std::regex_match(part, m, term))
      throw ProtocolError("condition '" + part + "': expected PARAM OP VALUE, OP one of == != < <= > >=");
    Condition c{m[1], m[2], 0};
    const std::string value = m[3];
    char *rest = nullptr;
    c.value = std::strtold(value.c_str(), &rest);
    if (rest == value.c_str() || *rest || !std::isfinite(c.value)) {
      if (!enum_value(value, c.value))
        throw ProtocolError("condition '" + part + "': '" + value + "' is neither a number nor an enum's name");
    }
    bool known = false;
    for (unsigned i = 0; i < spy_command_count && !known; ++i) known = commands[i] && find_param(i, c.param.c_str()) >= 0;
    if (!known) throw ProtocolError("condition '" + part + "': no function it stops on has a parameter '" + c.param + "'");
    out.push_back(c);
    if (out.size() > kMaxConditions) throw ProtocolError("at most 8 conditions joined by &&");
    start = end + 2;
  }
  return out;
}

long double arg_value(const spy_param &p, const spy_arg &a) {
  switch (p.kind) {
  case SPY_K_FLOAT:
  case SPY_K_DOUBLE: return a.d;
  case SPY_K_INT:
  case SPY_K_ENUM_SOFT: return static_cast<long double>(a.i);
  default: return static_cast<long double>(a.u);
  }
}

// A command without a condition's parameter never satisfies it.
bool conditions_hold(const Breakpoint &b, unsigned command, const spy_arg *args) {
  for (const Condition &c : b.conditions) {
    const int i = find_param(command, c.param.c_str());
    if (i < 0) return false;
    const long double v = arg_value(spy_commands[command].params[i], args[i]);
    const bool holds = c.op == "==" ? v == c.value : c.op == "!=" ? v != c.value : c.op == "<" ? v < c.value
                     : c.op == "<=" ? v <= c.value : c.op == ">"  ? v > c.value : v >= c.value;
    if (!holds) return false;
  }
  return true;
}

json breakpoint_json(const Breakpoint &b) {
  json j = {{"id", b.id}};
  if (!b.function.empty()) j["function"] = b.function;
  if (b.on_error) j["error"] = true;
  if (b.frame) j["frame"] = b.frame;
  if (!b.condition_text.empty()) j["condition"] = b.condition_text;
  if (b.hits_wanted) j["hits_wanted"] = b.hits_wanted;
  j["hits"] = b.hits;
  return j;
}

// --- what a stop shows -------------------------------------------------------------------

std::string hex(uintptr_t v) {
  char text[32];
  std::snprintf(text, sizeof text, "0x%llx", static_cast<unsigned long long>(v));
  return text;
}

std::string formatted(const spy_param &p, unsigned ns, const spy_arg *args, unsigned index) {
  Line line;
  format_value(line, p, ns, args, index);
  return std::string(line.text, line.size);
}

struct StopView {
  long id = 0;  // counts the process's stops from 1
  std::string reason;
  json call;     // name, text, args, backtrace
  json gl;       // ask_context_state()
  json objects;  // the program, the texture units, the share group's textures and buffers
  Image image;   // the one shown: the colour buffer first, then what the page asks for
  json buffer;   // the buffer the page asked for last
  double asked_ms = 0;
};

json tracked_objects() {
  json textures = json::array(), buffers = json::array();
  for (const TrackedTexture &t : current_textures()) {
    const char *target = t.target ? gl_enum_name(t.target) : nullptr;
    textures.push_back({{"name", t.name}, {"target", target ? target : t.target ? hex(t.target) : "none yet"}});
  }
  for (unsigned name : current_buffers()) buffers.push_back(name);
  return {{"program", ask_program()}, {"units", ask_texture_units()}, {"textures", textures}, {"buffers", buffers}};
}

// A stop before the call, or after it (an error breakpoint: the call raised it).
StopView look_at_stop(std::string reason, unsigned command, const spy_arg *args, bool after, const spy_arg *result) {
  StopView view;
  view.reason = std::move(reason);
  const spy_command &c = spy_commands[command];
  Line text;
  format_call(text, command, args);
  if (result) format_result(text, command, *result);
  json arguments = json::array();
  for (unsigned i = 0; i < c.nparams; ++i)
    arguments.push_back({{"name", c.param_names[i]}, {"value", formatted(c.params[i], c.ns, args, i)}});
  json backtrace = json::array();
  for (const StackFrame &f : program_stack()) {
    json frame = {{"object", f.object}, {"offset", hex(f.offset)}};
    if (!f.symbol.empty()) frame["symbol"] = f.symbol + "+" + hex(f.symbol_offset);
    backtrace.push_back(frame);
  }
  view.call = {{"name", c.name}, {"text", std::string(text.text, text.size)}, {"when", after ? "after" : "before"},
               {"args", arguments}, {"backtrace", backtrace}};
  if (config().numbers_calls()) view.call["number"] = this_threads_call_number();
  // From the stop until the state and the pixels are in memory (acceptance's figure).
  const auto started = std::chrono::steady_clock::now();
  view.gl = ask_context_state();
  view.image = read_framebuffer(Buffer::colour);
  if (view.gl["context"] != nullptr) view.objects = tracked_objects();
  view.asked_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return view;
}

// --- the debugger --------------------------------------------------------------------------

enum class Resume { wait, run, step_call, step_draw, step_frame };

struct ThreadRow {
  std::string context;  // the last one it made current
  std::unique_ptr<StopView> stop;  // while stopped
  Resume resume = Resume::run;
  Resume stepping = Resume::run;  // what it steps to, once resumed
  long step_frame = 0;            // step_frame: stops at the first call of this frame
  std::string stop_next;          // a frame breakpoint's reason to stop at its next call
  std::deque<json> requests;      // while stopped: what the page asks to be shown, in order
  // Stopped and not continued yet: what the page sees as stopped (a continued thread runs as
  // soon as it wakes).
  bool halted() const { return stop && resume == Resume::wait; }
};

// What a "show" request asks for, read on the stopped thread: an image or a buffer.
void show(StopView &view, const json &request) {
  const std::string what = request["what"];
  if (what == "buffer") {
    view.buffer = read_buffer(request["name"]);
  } else if (what == "texture") {
    view.image = read_texture(request["name"], request.value("level", 0), request.value("layer", 0));
  } else {
    view.image = read_framebuffer(what == "depth" ? Buffer::depth : what == "stencil" ? Buffer::stencil : Buffer::colour,
                                  request.value("attachment", 0));
  }
}

// A forked child's copies of the parent server's sockets: the listening one and each client's
// connection, all bound to the server's port (another socket of the process could be only on
// another address). Closed, so that the parent's page sees the parent go and its port is free
// once the parent ends.
void close_sockets_on_port(uint16_t port) {
  std::vector<int> fds;
  if (DIR *dir = opendir("/proc/self/fd")) {
    while (const dirent *entry = readdir(dir)) {
      char *end = nullptr;
      const long fd = std::strtol(entry->d_name, &end, 10);
      if (end != entry->d_name && !*end && fd != dirfd(dir)) fds.push_back(static_cast<int>(fd));
    }
    closedir(dir);
  }
  for (const int fd : fds) {
    sockaddr_storage address{};
    socklen_t size = sizeof address;
    if (getsockname(fd, reinterpret_cast<sockaddr *>(&address), &size) != 0) continue;
    const uint16_t bound = address.ss_family == AF_INET    ? ntohs(reinterpret_cast<sockaddr_in &>(address).sin_port)
                         : address.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6 &>(address).sin6_port)
                                                          : 0;
    if (bound == port) close(fd);
  }
}

class Debugger {
 public:
  ~Debugger() = delete;  // lives as long as the process (a forked child gets a new one)

  void made_current(unsigned command, const spy_arg *args, const spy_arg *result) {
    const int ctx = find_param(command, "ctx");
    const bool ok = result && result->u;
    {
      std::lock_guard<std::mutex> lock(m_);
      rows_[thread_number()].context = ok && ctx >= 0 && args[ctx].u ? hex(args[ctx].u) : "";
    }
    if (ok) start_server();
    publish();
  }

  void before_call(unsigned command, const spy_arg *args) {
    if (!active_.load(std::memory_order_relaxed)) return;  // no breakpoint, step or pause: nothing to stop for
    std::string reason;
    {
      std::lock_guard<std::mutex> lock(m_);
      reason = stop_reason_locked(thread_number(), command, args);
    }
    if (!reason.empty()) stop(std::move(reason), command, args, false, nullptr);
  }

  void after_error(unsigned command, const spy_arg *args, const spy_arg *result, unsigned error) {
    std::string reason;
    {
      std::lock_guard<std::mutex> lock(m_);
      for (Breakpoint &b : breakpoints_) {
        if (!b.on_error) continue;
        ++b.hits;  // every error breakpoint counts it, whichever stops
        dirty_.store(true);
        if (reason.empty() && (b.hits_wanted == 0 || b.hits == b.hits_wanted)) {
          const char *name = gl_enum_name(error);
          reason = std::string("raised ") + (name ? name : hex(error)) + " (breakpoint " + std::to_string(b.id) + ")";
        }
      }
    }
    if (!reason.empty()) stop(std::move(reason), command, args, true, result);
  }

  // --pause-at-call: this call is the one; the server starts here if no context was made
  // current yet.
  void pause_at_call(unsigned command, const spy_arg *args, long number) {
    start_server();
    stop("call " + std::to_string(number) + " (--pause-at-call)", command, args, false, nullptr);
  }

  bool wants_errors() const { return wants_errors_.load(std::memory_order_relaxed); }

  void frame_ended(long frame) {
    bool changed = false;
    {
      std::lock_guard<std::mutex> lock(m_);
      for (const Breakpoint &b : breakpoints_)
        if (b.frame == frame + 1) {
          rows_[thread_number()].stop_next = "frame " + std::to_string(b.frame) + " begins (breakpoint " +
                                             std::to_string(b.id) + ")";
          changed = true;
        }
      if (changed) refresh_bits_locked();
    }
    dirty_.store(true);
  }

  // At exit. A thread still stopped stays stopped: the process ends around it.
  void finish() {
    if (getpid() != pid_) return;  // a vfork child on the parent's memory
    std::unique_lock<std::mutex> lock(m_);
    if (!server_) return;
    finishing_ = true;
    lock.unlock();
    wake_.notify_all();
    if (publisher_.joinable()) publisher_.join();
    lock.lock();
    spy_ui::Server *server = std::exchange(server_, nullptr);
    pause_all_ = false;
    active_.store(false);  // from here on, no call stops or is looked at
    for (unsigned i = 0; i < spy_command_count; ++i) set_ui_bit(i, debugger_watch_bits(i) & SPY_S_UI);
    lock.unlock();
    delete server;  // closes the connections; a message in flight finds no server
  }

 private:
  // Why the thread stops before this call ("": it does not). Every function breakpoint on
  // the call counts its hit, whatever stops the thread.
  std::string stop_reason_locked(int thread, unsigned command, const spy_arg *args) {
    std::string hit;
    for (Breakpoint &b : breakpoints_) {
      if (b.commands.empty() || !b.commands[command] || !conditions_hold(b, command, args)) continue;
      ++b.hits;
      dirty_.store(true);
      if (hit.empty() && (b.hits_wanted == 0 || b.hits == b.hits_wanted))
        hit = "breakpoint " + std::to_string(b.id) + " (" + b.function +
              (b.condition_text.empty() ? "" : " if " + b.condition_text) +
              (b.hits_wanted ? ", hit " + std::to_string(b.hits) : "") + ")";
    }
    ThreadRow &row = rows_[thread];
    if (!row.stop_next.empty()) return std::exchange(row.stop_next, {});
    if (pause_all_) return kPaused;
    switch (row.stepping) {
    case Resume::step_call: return "stepped to the next call";
    case Resume::step_draw:
      if (is_drawing(command)) return "stepped to the next draw call";
      break;
    case Resume::step_frame:
      if (frames_ended() + 1 >= row.step_frame) return "stepped to frame " + std::to_string(row.step_frame);
      break;
    default: break;
    }
    return hit;
  }

  // The calling thread stops here until the page resumes it.
  void stop(std::string reason, unsigned command, const spy_arg *args, bool after, const spy_arg *result) {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (!server_) return;  // no page to resume it (the process is ending)
    }
    const bool paused = reason == kPaused;
    auto view = std::make_unique<StopView>(look_at_stop(std::move(reason), command, args, after, result));
    const int thread = thread_number();
    std::unique_lock<std::mutex> lock(m_);
    if (!server_) return;
    if (paused && !pause_all_) return;  // continued while it was looking
    ThreadRow &row = rows_[thread];
    view->id = ++stops_;
    row.stop = std::move(view);
    row.resume = Resume::wait;
    row.stepping = Resume::run;
    if (focus_ == 0 || !rows_[focus_].halted()) focus_ = thread;
    publish_locked();
    for (;;) {
      resumed_.wait(lock, [&] { return row.resume != Resume::wait || !row.requests.empty(); });
      if (row.requests.empty()) break;
      const json request = std::move(row.requests.front());
      row.requests.pop_front();
      lock.unlock();
      show(*row.stop, request);  // on this thread, in its context; the page waits for it
      lock.lock();
      publish_locked();
    }
    row.stepping = row.resume;
    row.step_frame = frames_ended() + 2;  // the one after the frame in progress
    row.stop.reset();
    if (focus_ == thread) {
      focus_ = 0;
      for (auto &[id, other] : rows_)
        if (other.halted()) focus_ = id;
    }
    refresh_bits_locked();
    publish_locked();
  }

  // Every command the page needs to see gets SPY_S_UI: all of them while a thread steps or
  // the program is to pause; else those a function breakpoint names, and every GL one when
  // an error breakpoint must see each call's error. The rest keep the wrappers' fast path.
  void refresh_bits_locked() {
    bool all = pause_all_, errors = false;
    for (const auto &[id, row] : rows_) all |= row.stepping != Resume::run || !row.stop_next.empty();
    std::vector<bool> some(spy_command_count);
    for (const Breakpoint &b : breakpoints_) {
      errors |= b.on_error;
      for (unsigned i = 0; i < b.commands.size(); ++i) some[i] = some[i] || b.commands[i];
    }
    wants_errors_.store(errors);
    active_.store(all || !breakpoints_.empty());
    for (unsigned i = 0; i < spy_command_count; ++i) {
      const bool want = all || some[i] || (errors && spy_commands[i].ns == SPY_NS_GL) ||
                        (debugger_watch_bits(i) & SPY_S_UI);
      set_ui_bit(i, want);
    }
  }

  // --- the page's messages (on the server's thread) ---

  json handle(const json &m, bool steering) {
    if (!m.is_object() || !m.contains("op") || !m["op"].is_string())
      throw ProtocolError("a message is a JSON object with an \"op\"");
    const std::string op = m["op"];
    if (!steering) throw ProtocolError("another client steers; this one watches");
    std::lock_guard<std::mutex> lock(m_);
    json reply = {{"type", "ok"}, {"op", op}};
    if (op == "pause") {
      pause_all_ = true;
      bool any_stopped = false;
      for (const auto &[id, row] : rows_) any_stopped |= row.halted();
      if (!any_stopped) reply["waiting"] = "waiting for the next GL call";
    } else if (op == "continue") {
      pause_all_ = false;
      for (ThreadRow *row : stopped_rows_locked(m, false)) row->resume = Resume::run;
    } else if (op == "step") {
      const std::string to = text_field(m, "to");
      const Resume how = to == "call" ? Resume::step_call : to == "draw" ? Resume::step_draw
                       : to == "frame" ? Resume::step_frame : Resume::wait;
      if (how == Resume::wait) throw ProtocolError("\"to\" is call, draw or frame");
      pause_all_ = false;
      for (ThreadRow *row : stopped_rows_locked(m, true)) row->resume = how;
    } else if (op == "break") {
      reply["id"] = add_breakpoint_locked(m);
    } else if (op == "delete") {
      const long id = integer_field(m, "id", 1, 1L << 30);
      const auto before = breakpoints_.size();
      breakpoints_.erase(std::remove_if(breakpoints_.begin(), breakpoints_.end(),
                                        [id](const Breakpoint &b) { return b.id == id; }),
                         breakpoints_.end());
      if (breakpoints_.size() == before) throw ProtocolError("no breakpoint " + std::to_string(id));
    } else if (op == "show") {
      reply["queued"] = queue_show_locked(m);
    } else if (op == "filter") {
      const TraceFilters filters{glob_list(m, "filter"), glob_list(m, "exclude")};
      if (!config().trace) throw ProtocolError("nothing is traced (--no-trace)");
      if (!refilter(filters)) throw ProtocolError("the trace has ended (--frames)");
    } else if (op == "focus") {
      const long thread = integer_field(m, "thread", 1, 1L << 30);
      if (!rows_.count(static_cast<int>(thread)) || !rows_[static_cast<int>(thread)].halted())
        throw ProtocolError("thread " + std::to_string(thread) + " is not stopped");
      focus_ = static_cast<int>(thread);
    } else {
      throw ProtocolError("unknown op '" + op + "'");
    }
    refresh_bits_locked();
    resumed_.notify_all();
    publish_locked();
    return reply;
  }

  static std::string text_field(const json &m, const char *key) {
    if (!m.contains(key) || !m[key].is_string()) throw ProtocolError(std::string("\"") + key + "\" must be a string");
    return m[key];
  }

  // An optional list of up to 32 globs, each of 1 to 200 characters.
  static std::vector<std::string> glob_list(const json &m, const char *key) {
    std::vector<std::string> globs;
    if (!m.contains(key)) return globs;
    const std::string why = std::string("\"") + key + "\" is a list of up to 32 globs of 1 to 200 characters";
    if (!m[key].is_array() || m[key].size() > 32) throw ProtocolError(why);
    for (const json &glob : m[key]) {
      if (!glob.is_string() || glob.get<std::string>().empty() || glob.get<std::string>().size() > kMaxGlob)
        throw ProtocolError(why);
      globs.push_back(glob);
    }
    return globs;
  }

  static long integer_field(const json &m, const char *key, long lo, long hi) {
    if (!m.contains(key) || !m[key].is_number_integer() || m[key].get<long>() < lo || m[key].get<long>() > hi)
      throw ProtocolError(std::string("\"") + key + "\" must be an integer from " + std::to_string(lo) + " to " +
                          std::to_string(hi));
    return m[key];
  }

  // The rows a continue or step names: "thread" (stopped), else the focused one (a step)
  // or every stopped one (a continue).
  std::vector<ThreadRow *> stopped_rows_locked(const json &m, bool step) {
    std::vector<ThreadRow *> rows;
    if (m.contains("thread")) {
      const long thread = integer_field(m, "thread", 1, 1L << 30);
      auto it = rows_.find(static_cast<int>(thread));
      if (it == rows_.end() || !it->second.halted())
        throw ProtocolError("thread " + std::to_string(thread) + " is not stopped");
      rows.push_back(&it->second);
    } else if (step) {
      const int shown = shown_locked();
      if (shown == 0) throw ProtocolError("no thread is stopped");
      rows.push_back(&rows_[shown]);
    } else {
      for (auto &[id, row] : rows_)
        if (row.halted()) rows.push_back(&row);
    }
    return rows;
  }

  // The thread whose stop the page shows: the focused one while it is stopped, else the first
  // stopped one (0: none).
  int shown_locked() {
    if (focus_ && rows_[focus_].halted()) return focus_;
    for (const auto &[id, row] : rows_)
      if (row.halted()) return id;
    return 0;
  }

  // A request for the focused stopped thread (or "thread") to read an image or a buffer.
  std::string queue_show_locked(const json &m) {
    const std::string what = text_field(m, "what");
    json request = {{"what", what}};
    if (what == "texture" || what == "buffer") request["name"] = integer_field(m, "name", 1, UINT32_MAX);
    if (what == "texture") {
      if (m.contains("level")) request["level"] = integer_field(m, "level", 0, 30);
      if (m.contains("layer")) request["layer"] = integer_field(m, "layer", 0, 65535);
    } else if (what == "colour") {
      if (m.contains("attachment")) request["attachment"] = integer_field(m, "attachment", 0, 31);
    } else if (what != "depth" && what != "stencil" && what != "buffer") {
      throw ProtocolError("\"what\" is colour, depth, stencil, texture or buffer");
    }
    ThreadRow *row = stopped_rows_locked(m, true).front();
    if (row->requests.size() >= 16) throw ProtocolError("16 requests are waiting already");
    row->requests.push_back(request);
    return what;
  }

  int add_breakpoint_locked(const json &m) {
    if (breakpoints_.size() >= kMaxBreakpoints) throw ProtocolError("at most 64 breakpoints");
    Breakpoint b;
    const int kinds = m.contains("function") + m.contains("error") + m.contains("frame");
    if (kinds != 1) throw ProtocolError("a breakpoint has one of \"function\", \"error\" or \"frame\"");
    if (m.contains("function")) {
      b.function = text_field(m, "function");
      if (b.function.empty() || b.function.size() > kMaxGlob) throw ProtocolError("\"function\" is a glob of 1 to 200 characters");
      b.commands = commands_matching(b.function);
      if (m.contains("condition")) {
        b.condition_text = text_field(m, "condition");
        if (!b.condition_text.empty()) b.conditions = parse_conditions(b.condition_text, b.commands);
      }
    } else if (m.contains("error")) {
      if (m["error"] != true) throw ProtocolError("\"error\" must be true");
      b.on_error = true;
    } else {
      b.frame = integer_field(m, "frame", 1, 1000000000);
      if (b.frame == 1 && frames_ended() == 0) pause_all_ = true;  // frame 1 begins with the next call
    }
    if (m.contains("condition") && b.function.empty()) throw ProtocolError("only a function breakpoint has a condition");
    if (m.contains("hits") && b.frame) throw ProtocolError("a frame breakpoint has no hit count");
    if (m.contains("hits")) b.hits_wanted = integer_field(m, "hits", 1, 1000000000);
    b.id = next_id_++;
    breakpoints_.push_back(std::move(b));
    return breakpoints_.back().id;
  }

  // --- the view every client sees ---

  void publish() {
    std::lock_guard<std::mutex> lock(m_);
    publish_locked();
  }

  void publish_locked() {
    if (!server_) return;
    json threads = json::array();
    bool any_stopped = false;
    for (const auto &[id, row] : rows_) {
      json t = {{"id", id}, {"state", row.halted() ? "stopped" : "running"}, {"context", row.context}};
      if (row.halted()) t["reason"] = row.stop->reason, t["call"] = row.stop->call["text"];
      any_stopped |= row.halted();
      threads.push_back(t);
    }
    json breakpoints = json::array();
    for (const Breakpoint &b : breakpoints_) breakpoints.push_back(breakpoint_json(b));
    json calls = call_list();
    const TraceFilters filters = trace_filters();
    dirty_.store(false, std::memory_order_relaxed);
    json view = {{"type", "view"}, {"seq", ++seq_}, {"pid", static_cast<long>(pid_)},
                 {"frame", frames_ended() + 1}, {"paused", pause_all_},
                 {"waiting", pause_all_ && !any_stopped}, {"threads", threads},
                 {"breakpoints", breakpoints}, {"calls", calls},
                 {"filters", {{"traced", config().trace}, {"filter", filters.filter}, {"exclude", filters.exclude}}},
                 {"stop", nullptr}};
    std::string image;
    if (const int shown = shown_locked()) {
      const StopView &s = *rows_[shown].stop;
      view["stop"] = {{"id", s.id}, {"thread", shown}, {"reason", s.reason}, {"call", s.call}, {"asked_ms", s.asked_ms},
                      {"gl", s.gl}, {"objects", s.objects}, {"image", s.image.info}, {"buffer", s.buffer}};
      image = s.image.pixels;
    }
    server_->publish(view.dump(-1, ' ', false, json::error_handler_t::replace), std::move(image));
  }

  // The trace's last lines (whole ones only).
  static json call_list() {
    const std::string text = recent_trace(kCallListBytes, nullptr);
    std::vector<std::string> lines;
    size_t start = text.find('\n');  // the first may be cut
    while (start != std::string::npos && start + 1 < text.size()) {
      const size_t end = text.find('\n', start + 1);
      if (end == std::string::npos) break;
      lines.push_back(text.substr(start + 1, end - start - 1));
      start = end;
    }
    json calls = json::array();
    for (size_t i = lines.size() > kCallListLines ? lines.size() - kCallListLines : 0; i < lines.size(); ++i)
      calls.push_back(lines[i]);
    return calls;
  }

  // The call list while the program runs: at most every kCallListPeriod, when the trace
  // grew (or a breakpoint counted a hit).
  void publish_calls() {
    std::unique_lock<std::mutex> lock(m_);
    uint64_t seen = 0;
    while (!finishing_) {
      wake_.wait_for(lock, kCallListPeriod);
      uint64_t traced = 0;
      recent_trace(0, &traced);
      if (!finishing_ && (traced != seen || dirty_.load(std::memory_order_relaxed))) publish_locked();
      seen = traced;
    }
  }

  void start_server() {
    std::unique_lock<std::mutex> lock(m_);
    if (server_ || tried_) return;
    tried_ = true;
    const Config &c = config();
    void *library = dlopen(c.ui_library.c_str(), RTLD_NOW | RTLD_LOCAL);
    const auto open = library ? reinterpret_cast<spy_ui::OpenFunction>(dlsym(library, spy_ui::kOpenSymbol)) : nullptr;
    if (!open) fail("--ui: cannot load " + c.ui_library + ": " + (library ? "no " + std::string(spy_ui::kOpenSymbol) : dlerror()));
    web::WebServerHandlers handlers;
    handlers.hello = [this](bool steering) {
      return json{{"type", "hello"}, {"protocol", 1}, {"pid", static_cast<long>(pid_)}, {"steering", steering}}.dump();
    };
    handlers.role = [](bool steering) { return json{{"type", "role"}, {"steering", steering}}.dump(); };
    handlers.message = [this](const std::string &text, bool steering) -> web::ClientReply {
      json reply;
      try {
        reply = handle(json::parse(text), steering);
      } catch (const std::exception &e) {  // ProtocolError and JSON's own: the client is told, not dropped
        reply = {{"type", "error"}, {"error", e.what()}};
      }
      return {web::ClientReply::Action::notice, reply.dump(-1, ' ', false, json::error_handler_t::replace)};
    };
    web::WebServerConfig server_config;
    server_config.name = "spyglass";
    server_config.bind = c.ui_bind;
    server_config.max_clients = 8;
    server_config.max_message_bytes = 4096;
    // --port is the first traced process's (rank 0's under MPI, where each rank is a first
    // one); another one (a child, another rank) takes any port.
    const bool first = first_traced_process() && mpi_rank() <= 0;
    server_config.port = static_cast<uint16_t>(first ? c.ui_port : 0);
    std::string error;
    server_ = open(server_config, handlers, error);
    if (!server_) fail(error);
    // Registered after the library's own static destructors, so it runs before them.
    std::atexit([] { debugger_finish(); });
    if (c.ui_pause_at_start) {
      pause_all_ = true;  // its next call stops
      refresh_bits_locked();
    }
    keep_recent_trace();
    publisher_ = std::thread([this] { publish_calls(); });
    std::fprintf(stderr, "spyglass: debugger for pid %ld at %s\n", static_cast<long>(pid_), server_->url().c_str());
    std::fflush(stderr);
  }

  [[noreturn]] static void fail(const std::string &error) {
    std::fprintf(stderr, "spyglass: error: %s\n", error.c_str());
    _exit(2);
  }

 public:
  static Debugger &the() {
    static Debugger *const first = current_ = new Debugger;  // made once, whichever thread asks first
    (void)first;
    return *current_.load();
  }
  // The old one's locks may be held, and its server is the parent's: its sockets go.
  static void renew_after_fork() {
    if (const spy_ui::Server *inherited = current_.load()->server_) close_sockets_on_port(inherited->port());
    current_ = new Debugger;
  }

 private:
  Debugger() = default;
  static inline std::atomic<Debugger *> current_{nullptr};

  const pid_t pid_ = getpid();
  std::mutex m_;
  std::condition_variable resumed_, wake_;
  std::map<int, ThreadRow> rows_;  // by the trace's thread number
  std::vector<Breakpoint> breakpoints_;
  int next_id_ = 1, focus_ = 0;
  bool pause_all_ = false, finishing_ = false, tried_ = false;
  long seq_ = 0, stops_ = 0;
  std::atomic<bool> wants_errors_{false}, dirty_{false}, active_{false};
  spy_ui::Server *server_ = nullptr;
  std::thread publisher_;
};

}  // namespace

unsigned char debugger_watch_bits(unsigned command) {
  // Making a context current starts the server and names the thread's context; the textures
  // and buffers GL cannot list are kept from their calls; frames are counted (OSMesa's end at
  // glFinish after drawing). Decided once per command.
  static const std::vector<unsigned char> bits = [] {
    std::vector<unsigned char> t(spy_command_count);
    for (unsigned i = 0; i < spy_command_count; ++i) {
      const spy_command &c = spy_commands[i];
      const bool ends_frames = (c.flags & SPY_F_FRAME) || is_drawing(i) || std::strcmp(c.name, "glFinish") == 0 ||
                               std::strcmp(c.name, "glFlush") == 0;
      t[i] = makes_current(i) || objects_watch(i) ? SPY_S_UI : ends_frames ? SPY_S_DEPTH : 0;
    }
    return t;
  }();
  return bits[command];
}

void debugger_before_call(unsigned command, const spy_arg *args) {
  if (!makes_current(command)) Debugger::the().before_call(command, args);
}

void debugger_after_call(unsigned command, const spy_arg *args, const spy_arg *result, unsigned error) {
  if (objects_watch(command)) objects_after_call(command, args, result);
  if (makes_current(command)) return Debugger::the().made_current(command, args, result);
  if (error) Debugger::the().after_error(command, args, result, error);
}

bool debugger_wants_errors() { return config().ui && Debugger::the().wants_errors(); }

void debugger_frame_ended(long frame) { Debugger::the().frame_ended(frame); }

void debugger_pause_at_call(unsigned command, const spy_arg *args, long number) {
  Debugger::the().pause_at_call(command, args, number);
}

void debugger_after_fork_in_child() {
  if (!config().ui) return;
  Debugger::renew_after_fork();
  for (unsigned i = 0; i < spy_command_count; ++i)  // the parent's breakpoints are the parent's
    set_ui_bit(i, debugger_watch_bits(i) & SPY_S_UI);
}

void debugger_finish() {
  if (config().ui) Debugger::the().finish();
}

}  // namespace spy
