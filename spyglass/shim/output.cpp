// Where the trace goes: one buffer behind one lock, written with write(2)
// only when full, at exit, before exec and fork, and on a fatal signal. Every
// line enters the buffer whole, so threads never tear each other's lines.
#include <fcntl.h>
#include <pthread.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "spy_internal.h"

namespace spy {

namespace {

constexpr size_t kBufferSize = 1 << 18;
char buffer[kBufferSize];
size_t used = 0;
int fd = -1;
pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

// Holds the lock with cancellation off: write(2) is a cancellation point, and
// a GL thread cancelled inside it would keep the lock from every other thread.
class OutputLock {
 public:
  OutputLock() {
    pthread_setcancelstate(PTHREAD_CANCEL_DISABLE, &cancel_state_);
    pthread_mutex_lock(&lock);
  }
  ~OutputLock() {
    pthread_mutex_unlock(&lock);
    pthread_setcancelstate(cancel_state_, nullptr);
  }
  OutputLock(const OutputLock &) = delete;
  OutputLock &operator=(const OutputLock &) = delete;

 private:
  int cancel_state_ = PTHREAD_CANCEL_ENABLE;
};

// The trace file's path and identity, to find it again if the program closes
// its descriptor (programs that close every descriptor before they go on).
std::string file_path;
dev_t file_dev;
ino_t file_ino;

// A high descriptor, out of the way of the program's own (they start low).
void move_out_of_the_way() {
  struct rlimit limit;
  long target = getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY
                    ? static_cast<long>(std::min<rlim_t>(limit.rlim_cur, 1024)) - 8
                    : 1016;
  int high = fcntl(fd, F_DUPFD_CLOEXEC, std::max(target, 3L));
  if (high >= 0) {
    ::close(fd);
    fd = high;
  }
  struct stat st;
  if (fstat(fd, &st) == 0) {
    file_dev = st.st_dev;
    file_ino = st.st_ino;
  }
}

// Whether fd is still the trace file; if the program closed it (or put another
// file in its place), it is opened again for appending, never truncated.
bool still_the_trace_file() {
  if (file_path.empty())
    return fd >= 0;  // stderr: nothing to reopen
  struct stat st;
  if (fd >= 0 && fstat(fd, &st) == 0 && st.st_dev == file_dev && st.st_ino == file_ino)
    return true;
  static bool said;
  fd = ::open(file_path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    if (!said) {
      said = true;
      std::fprintf(stderr, "spyglass: error: %s: the program closed the trace and it cannot be reopened: %s\n",
                   file_path.c_str(), std::strerror(errno));
    }
    return false;
  }
  move_out_of_the_way();
  return true;
}

void write_all(const char *data, size_t n) {
  if (n == 0 || !still_the_trace_file())
    return;
  while (n > 0) {
    ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR)
      continue;
    if (w <= 0)
      return;  // nowhere to write: the application must not die of it
    data += w;
    n -= static_cast<size_t>(w);
  }
}

// The debugger's call list (keep_recent_trace): the end of what was last written out, so that
// the trace's last lines are at hand after a flush too, at one copy per flush, none per line.
constexpr size_t kRecentSize = 16 * 1024;
char recent[kRecentSize];
size_t recent_used = 0;
bool keeping_recent = false;
uint64_t bytes_traced = 0;

void flush_locked() {
  if (keeping_recent && used) {
    recent_used = std::min(used, kRecentSize);
    std::memcpy(recent, buffer + used - recent_used, recent_used);
  }
  write_all(buffer, used);
  used = 0;
}

void append_locked(const char *data, size_t n) {
  bytes_traced += n;
  if (used + n > kBufferSize)
    flush_locked();
  if (n > kBufferSize) {
    write_all(data, n);
    return;
  }
  std::memcpy(buffer + used, data, n);
  used += n;
}

// "%r" in FILE becomes the MPI rank (Open MPI's OMPI_COMM_WORLD_RANK or
// PMI_RANK; 0 without mpirun), so `mpirun spyglass -o t.%r` gives a file per rank.
std::string with_rank(std::string path) {
  const size_t at = path.find("%r");
  if (at == std::string::npos) return path;
  return path.replace(at, 2, std::to_string(std::max(mpi_rank(), 0L)));
}

// The first traced process writes FILE; a forked or exec'd child of another
// pid writes FILE.<pid>, so no two processes share a file.
std::string path_for_this_process() {
  const std::string base = with_rank(config().output);
  return first_traced_process() ? base : base + "." + std::to_string(getpid());
}

void open_path(bool truncate) {
  if (config().output.empty()) {
    fd = STDERR_FILENO;
    return;
  }
  std::string path = path_for_this_process();
  // An exec'd image with the owner's pid continues its file.
  const char *started = std::getenv("SPYGLASS_STARTED");
  bool continuing = path == with_rank(config().output) && started && *started;
  int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (truncate && !continuing ? O_TRUNC : O_APPEND);
  fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) {
    std::fprintf(stderr, "spyglass: error: %s: %s; tracing to stderr\n", path.c_str(),
                 std::strerror(errno));
    fd = STDERR_FILENO;
    file_path.clear();
  } else {
    file_path = path;
    move_out_of_the_way();
  }
  setenv("SPYGLASS_STARTED", "1", 1);
}

void prepare_fork() {
  pthread_mutex_lock(&lock);
  flush_locked();
}
void parent_after_fork() { pthread_mutex_unlock(&lock); }
void child_after_fork() {
  pthread_mutex_init(&lock, nullptr);
  used = 0;
  if (fd >= 0 && !file_path.empty())
    ::close(fd);
  open_path(true);
  output_after_fork_child();
}

}  // namespace

void open_output() {
  open_path(true);
  pthread_atfork(prepare_fork, parent_after_fork, child_after_fork);
}

// While a signal handler writes the trace's last words, everything goes
// straight to the file: the interrupted code may hold the lock, and the
// buffer was written out first.
std::atomic<bool> writing_for_signal{false};

void keep_recent_trace() {
  OutputLock held;
  keeping_recent = true;
}

std::string recent_trace(size_t max_bytes, uint64_t *total) {
  OutputLock held;
  if (total) *total = bytes_traced;
  std::string text;
  if (used < max_bytes) text.assign(recent, recent_used);
  text.append(buffer, used);
  return text.size() > max_bytes ? text.substr(text.size() - max_bytes) : text;
}

void write_line(const Line &line) {
  if (writing_for_signal.load(std::memory_order_relaxed))
    return write_all(line.text, line.size);
  OutputLock held;
  append_locked(line.text, line.size);
}

void write_text(const char *text) {
  if (writing_for_signal.load(std::memory_order_relaxed))
    return write_all(text, std::strlen(text));
  OutputLock held;
  append_locked(text, std::strlen(text));
}

void flush_output() {
  if (writing_for_signal.load(std::memory_order_relaxed))
    return;  // the buffer was written when the handler began
  OutputLock held;
  flush_locked();
}

// A thread may hold the lock when the signal arrives (this one, even); writing
// what the buffer holds is still better than losing it, and the process is
// probably about to die. No lock is waited for, so the handler cannot hang.
SignalOutput::SignalOutput() : locked_(pthread_mutex_trylock(&lock) == 0) {
  flush_locked();
  writing_for_signal.store(true, std::memory_order_relaxed);
}

SignalOutput::~SignalOutput() {
  writing_for_signal.store(false, std::memory_order_relaxed);
  if (locked_)
    pthread_mutex_unlock(&lock);
}

}  // namespace spy
