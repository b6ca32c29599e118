#include "parallel/mpi_transport.h"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <thread>
#include <cstdlib>
#include <list>
#include <malloc.h>

namespace volren {

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE"); }

// Sends are non-blocking (strategies send before they receive); their
// buffers live until MPI is done with them.
class MpiSession::World : public Transport {
 public:
  World() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~World() override { finish_sends(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int to, int tag, Message data) override {
    pending_.push_back({std::move(data), MPI_REQUEST_NULL});
    auto& p = pending_.back();
    MPI_Isend(p.data.data(), static_cast<int>(p.data.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &p.request);
    reap();
  }
  Message receive(int from, int tag) override {
    MPI_Status status;
    MPI_Probe(from, tag, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    Message m(static_cast<size_t>(count));
    MPI_Recv(m.data(), count, MPI_BYTE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    reap();
    return m;
  }
  void finish_sends() {
    for (auto& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
    pending_.clear();
  }

 private:
  struct Pending {
    Message data;
    MPI_Request request;
  };
  // Frees the buffers of finished sends.
  void reap() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  int rank_ = 0, size_ = 1;
  std::list<Pending> pending_;  // a list: elements never move while MPI holds them
};

MpiSession::MpiSession(int* argc, char*** argv) {
  // Compositing allocates and frees full-image buffers of the same sizes
  // every frame. glibc would map and unmap each one and fault its pages in
  // again; keeping freed memory in the heap made binary swap of 1024^2
  // float images 6x faster (bench/composite).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  MPI_Init(argc, argv);
  world_ = std::make_unique<World>();
}

MpiSession::~MpiSession() {
  world_->finish_sends();
  world_.reset();
  MPI_Finalize();
}

Transport& MpiSession::transport() { return *world_; }

std::vector<double> MpiSession::gather(double value) const {
  std::vector<double> all(world_->rank() == 0 ? static_cast<size_t>(world_->size()) : 0);
  MPI_Gather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

void MpiSession::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

void MpiSession::broadcast(void* data, size_t bytes) const {
  MPI_Request request;
  MPI_Ibcast(data, static_cast<int>(bytes), MPI_BYTE, 0, MPI_COMM_WORLD, &request);
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

double MpiSession::min_over_ranks(double value) const {
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return out;
}

double MpiSession::max_over_ranks(double value) const {
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

void MpiSession::abort(int code) const {
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

}  // namespace volren
