#pragma once
// Process-wide memory policy for the applications (fabricqa, fabricqa-cli, benchmarks).

namespace fabricqa {

// Keep freed memory in the process heap instead of returning every large block to the kernel.
// The stereo matcher and the grading stages free and allocate image-sized buffers (tens of MB)
// stage after stage; with glibc's defaults each one is a fresh mmap whose first touch costs
// ~100 ms of CPU per 40 MB on the target VM (measured: a full-resolution match 4.3 s -> 2.5 s
// CPU, docs/benchmarks.md). The price is that the resident size stays at its peak, bounded by
// the 1.5 GB budget of one full-resolution pair. Call once, first thing in main(); a no-op where
// the C library is not glibc. All threads share the one heap (M_ARENA_MAX 1): glibc's per-thread
// arenas map and unmap large blocks outside that policy (a worker thread's 200 MB of buffers
// cost 550 ms CPU of page faults each time, 80 ms with one arena, measured on the target VM).
//
// Also makes OpenCV's default allocator ask for transparent huge pages (madvise) on buffers of
// 4 MB and more: the heap still has to grow to its peak once, and on the target VM that first
// touch costs 2.6x less in 2 MB pages (10 x 40 MB: 950 -> 360 ms CPU; the first full-size match
// in a process 1250 -> 1050 ms CPU). Where the kernel has no THP the advice is ignored.
void RetainFreedMemory();

// True when `data` lies in memory advised for huge pages (Linux: the mapping's VmFlags in
// /proc/self/smaps carry "hg"); false elsewhere. For tests.
bool AdvisedForHugePages(const void* data);

}  // namespace fabricqa
