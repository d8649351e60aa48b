#pragma once
// Process-wide memory policy for the applications (fabricqa, fabricqa-cli, benchmarks).

namespace fabricqa {

// Keep freed memory in the process heap instead of returning every large block to the kernel.
// The stereo matcher and the grading stages free and allocate image-sized buffers (tens of MB)
// stage after stage; with glibc's defaults each one is a fresh mmap whose first touch costs
// ~100 ms of CPU per 40 MB on the target VM (measured: a full-resolution match 4.3 s -> 2.5 s
// CPU, docs/benchmarks.md). The price is that the resident size stays at its peak, bounded by
// the 1.5 GB budget of one full-resolution pair. Call once, first thing in main(); a no-op where
// the C library is not glibc.
void RetainFreedMemory();

}  // namespace fabricqa
