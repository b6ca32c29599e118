// steering.h - the view the steering client asks for, handed from the web
// server's thread to the render loop. Only the newest request counts: the
// loop renders whatever is current when it is ready for the next frame.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "serve/protocol.h"

namespace volren {

class SteeringInbox {
 public:
  using Clock = std::chrono::steady_clock;
  struct Snapshot {
    ViewState state;
    bool interacting = false;  // the user is dragging or turning the wheel
    uint64_t version = 0;      // counts the requests taken
    Clock::time_point changed;
  };

  explicit SteeringInbox(const ViewState& initial);
  // A settings request ends an interaction: it is rendered refined.
  void post(const ClientMessage& m);
  Snapshot snapshot() const;
  // Returns once the version is no longer `seen`, or after `timeout`.
  Snapshot wait_for_change(uint64_t seen, std::chrono::milliseconds timeout) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  Snapshot current_;
};

}  // namespace volren
