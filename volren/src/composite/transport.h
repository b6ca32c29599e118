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

#include "core/buffer_allocator.h"

namespace volren {

// Left uninitialised when sized: written whole (by a layer's crop, or by
// the transport's receive) before it is read.
using Message = std::vector<uint8_t, BufferAllocator<uint8_t>>;

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void send(int to, int tag, Message data) = 0;  // does not wait for the receiver
  // One message of `header` then `rows` rows of `row_bytes`, `stride` bytes
  // apart from `first_row`, sent from where they are: the caller keeps that
  // memory unchanged until finish_sends() returns.
  virtual void send_rows(int to, int tag, Message header, const uint8_t* first_row, size_t row_bytes, size_t stride,
                         size_t rows) = 0;
  virtual void finish_sends() = 0;                // waits until every send's memory may change
  virtual Message receive(int from, int tag) = 0;  // waits for the message
  // Receives a message; when it is `header_bytes` then exactly `rows` rows
  // of `row_bytes`, the rows land at `first_row`, `stride` bytes apart, and
  // only the header is returned, with *in_place set. Any other message is
  // returned whole, and the rows' memory is untouched.
  virtual Message receive_rows(int from, int tag, size_t header_bytes, uint8_t* first_row, size_t row_bytes,
                               size_t stride, size_t rows, bool* in_place) = 0;
};

// send_rows as one Message: the header, then the rows packed.
Message packed_rows(Message header, const uint8_t* first_row, size_t row_bytes, size_t stride, size_t rows);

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
