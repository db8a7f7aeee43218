// Large allocations from the heap, not fresh pages; see allocator.hpp.
#include "core/allocator.hpp"

#include <malloc.h>

#include <mutex>

namespace bs {

void keep_large_allocations() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
  });
}

}  // namespace bs
