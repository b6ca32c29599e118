// A stack overflow faults with no stack left to run a handler on, so the trace
// would be lost: each thread that calls GL gets an alternate signal stack
// (the shim's handlers run with SA_ONSTACK), unless it has one of its own.
#include <signal.h>
#include <sys/mman.h>

#include "spy_internal.h"

namespace spy {

namespace {

constexpr size_t kSignalStackSize = 64 * 1024;

struct SignalStack {
  void *memory = nullptr;
  ~SignalStack() {  // the thread ends: the stack goes, if it is still ours
    if (!memory)
      return;
    stack_t current;
    if (sigaltstack(nullptr, &current) == 0 && current.ss_sp == memory) {
      stack_t off{};
      off.ss_flags = SS_DISABLE;
      sigaltstack(&off, nullptr);
    }
    munmap(memory, kSignalStackSize);
  }
};
thread_local SignalStack signal_stack;

}  // namespace

void ensure_signal_stack() {
  if (signal_stack.memory)
    return;
  stack_t current;
  if (sigaltstack(nullptr, &current) != 0 || !(current.ss_flags & SS_DISABLE))
    return;  // the thread has one of its own
  void *memory = mmap(nullptr, kSignalStackSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (memory == MAP_FAILED)
    return;
  stack_t ours{};
  ours.ss_sp = memory;
  ours.ss_size = kSignalStackSize;
  if (sigaltstack(&ours, nullptr) != 0) {
    munmap(memory, kSignalStackSize);
    return;
  }
  signal_stack.memory = memory;
}

}  // namespace spy
