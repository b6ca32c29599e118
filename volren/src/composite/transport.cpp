#include "composite/transport.h"

#include <cstring>

namespace volren {

Message packed_rows(Message header, const uint8_t* first_row, size_t row_bytes, size_t stride, size_t rows) {
  Message m = std::move(header);
  const size_t at = m.size();
  m.resize(at + row_bytes * rows);
  for (size_t r = 0; r < rows; ++r) std::memcpy(m.data() + at + r * row_bytes, first_row + r * stride, row_bytes);
  return m;
}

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
  // In-process ranks: the "network" copies, and so every send is finished.
  void send_rows(int to, int tag, Message header, const uint8_t* first_row, size_t row_bytes, size_t stride,
                 size_t rows) override {
    send(to, tag, packed_rows(std::move(header), first_row, row_bytes, stride, rows));
  }
  void finish_sends() override {}
  Message receive_rows(int from, int tag, size_t header_bytes, uint8_t* first_row, size_t row_bytes, size_t stride,
                       size_t rows, bool* in_place) override {
    Message m = receive(from, tag);
    *in_place = rows > 0 && m.size() == header_bytes + row_bytes * rows;
    if (!*in_place) return m;
    for (size_t r = 0; r < rows; ++r) std::memcpy(first_row + r * stride, m.data() + header_bytes + r * row_bytes, row_bytes);
    m.resize(header_bytes);
    return m;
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
