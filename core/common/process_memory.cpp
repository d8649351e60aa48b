#include "core/common/process_memory.h"

// Any C library header defines __GLIBC__; without one the test below was always false and
// RetainFreedMemory did nothing.
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fabricqa {

void RetainFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);               // large blocks come from the heap and can be reused
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // and are not trimmed back after each stage
#endif
}

}  // namespace fabricqa
