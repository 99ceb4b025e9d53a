#include "array_pool.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <new>

namespace sailforce::python {
namespace py = pybind11;

namespace {

/// Free buffers by size. A buffer is reused only for exactly its size: evaluate() asks for the
/// same few sizes call after call, and an exact match never wastes memory.
class Pool {
 public:
  double* acquire(std::size_t bytes) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      const auto it = free_.find(bytes);
      if (it != free_.end()) {
        double* p = it->second;
        free_.erase(it);
        free_bytes_ -= bytes;
        return p;
      }
    }
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<double*>(p);
  }
  void release(double* p, std::size_t bytes) noexcept {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (free_bytes_ + bytes <= kPoolLimitBytes) {
        free_.emplace(bytes, p);
        free_bytes_ += bytes;
        return;
      }
    }
    std::free(p);
  }
  std::size_t free_bytes() {
    std::lock_guard<std::mutex> lock(mu_);
    return free_bytes_;
  }

 private:
  std::mutex mu_;
  std::multimap<std::size_t, double*> free_;
  std::size_t free_bytes_ = 0;
};

/// Never destroyed: arrays may outlive the module's static objects at interpreter exit.
Pool& pool() {
  static Pool* p = new Pool;
  return *p;
}

/// What the array's base capsule holds: the buffer and its size, to give both back.
struct Lease {
  double* data;
  std::size_t bytes;
};

}  // namespace

py::array_t<double> pooled_array(std::size_t n, int width) {
  const std::size_t bytes = n * static_cast<std::size_t>(width) * sizeof(double);
  auto* lease = new Lease{pool().acquire(bytes), bytes};
  py::capsule owner(lease, [](void* v) {
    auto* l = static_cast<Lease*>(v);
    pool().release(l->data, l->bytes);
    delete l;
  });
  const auto rows = static_cast<py::ssize_t>(n);
  if (width == 1) return py::array_t<double>({rows}, lease->data, owner);
  return py::array_t<double>({rows, py::ssize_t{3}}, lease->data, owner);
}

std::size_t pooled_free_bytes() { return pool().free_bytes(); }

}  // namespace sailforce::python
