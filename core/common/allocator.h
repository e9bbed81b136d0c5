// Keeps freed heap memory in the process for reuse by the next frame.
//
//   int main() { floorwatch::KeepFreedMemoryForReuse(); ... }
//
// A depth frame makes a few buffers of megabytes (the point cloud, the
// padded image of the outlier filter, PCL's octree). With glibc's defaults
// blocks that large are mmap()ed and returned to the kernel when freed, so
// every frame pays for fresh zero pages: measured as ~15 % of the detector's
// CPU time in page faults (perf, docs/performance.md). Raising the mmap and
// trim thresholds keeps those pages mapped between frames. Call once, at the
// start of a program that processes frames in a loop (the floorwatch CLI and
// floorwatch-server do); it only changes allocator tuning, never behaviour.
#ifndef FLOORWATCH_CORE_COMMON_ALLOCATOR_H_
#define FLOORWATCH_CORE_COMMON_ALLOCATOR_H_

namespace floorwatch {

// Returns false when the C library refused a setting (then nothing breaks:
// the defaults stay).
bool KeepFreedMemoryForReuse();

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_COMMON_ALLOCATOR_H_
