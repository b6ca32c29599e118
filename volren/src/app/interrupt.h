// interrupt.h - SIGINT and SIGTERM end a long run between frames.
//
// While a guard lives, the signals only set a flag; the frame loops check
// it after each frame, stop, and report the frames already written.
#pragma once

namespace volren {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  bool interrupted() const;
  int signal_number() const;  // the last signal caught, 0 if none
};

// The exit status after an interrupt: 128 + the signal, as a shell reports it.
int interrupted_exit_status(int signal_number);

}  // namespace volren
