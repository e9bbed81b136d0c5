#include "core/common/allocator.h"

#include <malloc.h>

namespace floorwatch {

bool KeepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // Blocks up to 64 MiB come from the heap (not mmap), and up to 256 MiB of
  // free memory at the top of a heap is kept rather than trimmed.
  bool ok = mallopt(M_MMAP_THRESHOLD, 64 << 20) == 1;
  ok = mallopt(M_TRIM_THRESHOLD, 256 << 20) == 1 && ok;
  ok = mallopt(M_TOP_PAD, 16 << 20) == 1 && ok;
  return ok;
#else
  return true;
#endif
}

}  // namespace floorwatch
