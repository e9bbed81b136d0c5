#include "core/common/cpu_features.h"

#include <cstdlib>
#include <cstring>

namespace floorwatch {

bool Avx2Enabled() {
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)  // as where the paths are built
  static const bool enabled = [] {
    const char* simd = std::getenv("FLOORWATCH_SIMD");
    if (simd != nullptr && std::strcmp(simd, "sse2") == 0) return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return enabled;
#else
  return false;
#endif
}

}  // namespace floorwatch
