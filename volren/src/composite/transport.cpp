#include "composite/transport.h"

namespace volren {

class LocalTransportHub::Endpoint : public Transport {
 public:
  Endpoint(LocalTransportHub& hub, int rank) : hub_(hub), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(hub_.endpoints_.size()); }
  void send(int to, int tag, Message data) override {
    {
      std::lock_guard<std::mutex> lock(hub_.mutex_);
      hub_.boxes_[{rank_, to, tag}].push_back(std::move(data));
    }
    hub_.arrived_.notify_all();
  }
  Message receive(int from, int tag) override {
    std::unique_lock<std::mutex> lock(hub_.mutex_);
    auto& box = hub_.boxes_[{from, rank_, tag}];
    hub_.arrived_.wait(lock, [&] { return !box.empty(); });
    Message m = std::move(box.front());
    box.pop_front();
    return m;
  }

 private:
  LocalTransportHub& hub_;
  int rank_;
};

LocalTransportHub::LocalTransportHub(int size) {
  for (int r = 0; r < size; ++r) endpoints_.push_back(std::make_unique<Endpoint>(*this, r));
}

LocalTransportHub::~LocalTransportHub() = default;

Transport& LocalTransportHub::endpoint(int rank) { return *endpoints_.at(rank); }

}  // namespace volren
