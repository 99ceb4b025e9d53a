#pragma once
// Result arrays of sailforce.evaluate from recycled memory. A fresh (10^5, 3) numpy array is
// 2.4 MB of new pages: the kernel faults in and zeroes ~600 of them on first touch, which at
// N = 10^5 cost ≈ 37 ns per state of system time (measured with getrusage on an AMD EPYC,
// 2 cores), a fifth of a whole evaluation. Arrays handed out here own a buffer that returns to
// a bounded free list when Python drops the array, so repeated calls touch warm pages.

#include <pybind11/numpy.h>

#include <cstddef>

namespace sailforce::python {

/// A C-contiguous (n,) array (width 1) or (n, 3) array (width 3) of uninitialised doubles,
/// backed by pooled memory; safe to fill with the GIL released.
pybind11::array_t<double> pooled_array(std::size_t n, int width);

/// Bytes held in the free list now (for tests: bounded by kPoolLimitBytes).
std::size_t pooled_free_bytes();

/// The most memory the free list keeps; a released buffer beyond it goes back to the system.
inline constexpr std::size_t kPoolLimitBytes = std::size_t{64} << 20;

}  // namespace sailforce::python
