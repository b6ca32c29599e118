#include "serve/steering.h"

namespace volren {

SteeringInbox::SteeringInbox(const ViewState& initial) {
  current_.state = initial;
  current_.changed = Clock::now();
}

void SteeringInbox::post(const ClientMessage& m) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    current_.state = apply_request(current_.state, m);
    const auto* view = std::get_if<ViewRequest>(&m);
    current_.interacting = view && view->interacting;
    ++current_.version;
    current_.changed = Clock::now();
  }
  changed_.notify_all();
}

SteeringInbox::Snapshot SteeringInbox::snapshot() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return current_;
}

SteeringInbox::Snapshot SteeringInbox::wait_for_change(uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return current_.version != seen; });
  return current_;
}

}  // namespace volren
