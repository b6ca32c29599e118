// transport.h - how compositing strategies move pixels between ranks.
//
// Strategies see only this interface: MPI implements it for mpirun, and
// LocalTransport (threads in one process) for tests. Messages between a
// pair of ranks with one tag arrive in the order they were sent.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>
#include <vector>

#include "core/uninitialized_allocator.h"

namespace volren {

// Left uninitialised when sized: written whole (by a layer's crop, or by
// the transport's receive) before it is read.
using Message = std::vector<uint8_t, UninitializedAllocator<uint8_t>>;

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void send(int to, int tag, Message data) = 0;  // does not wait for the receiver
  virtual Message receive(int from, int tag) = 0;        // waits for the message
};

// N endpoints sharing mailboxes, one per thread.
class LocalTransportHub {
 public:
  explicit LocalTransportHub(int size);
  ~LocalTransportHub();
  Transport& endpoint(int rank);

 private:
  class Endpoint;
  friend class Endpoint;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::map<std::tuple<int, int, int>, std::deque<Message>> boxes_;  // (from, to, tag)
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
};

}  // namespace volren
