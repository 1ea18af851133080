#pragma once
// The C allocator's policy of the futuretracks programs (the tools and the speed programs).
//
// Rendering allocates and frees buffers of a few hundred kB on every frame (llvmpipe's, zlib's
// deflate state behind each PNG). With glibc's default thresholds many of them are mapped and
// unmapped each time, or the heap top is trimmed and grown again: fresh pages are faulted in
// and zeroed, and with several worker threads every unmap also costs a TLB shoot-down on the
// other cores. Keeping such buffers in the heap makes a full rollout cost about a sixth less
// CPU time (docs/performance.md).
namespace ft {

// Sets glibc's mmap threshold to 32 MiB (allocations below it come from the heap) and its trim
// threshold to 64 MiB (free memory at a heap's top is handed back beyond that): the values
// glibc's own adaptive thresholds reach at most, from the start. Skipped when GLIBC_TUNABLES
// already sets a malloc tunable (the user's choice stands), and where malloc is not glibc's.
// Returns whether it was applied.
// Call it once at the start of main; it changes the process's allocator, so libraries (the
// Python module) leave it to their host program.
bool KeepLargeBuffersInHeap();

// Whether malloc is glibc's in this build: false under AddressSanitizer and ThreadSanitizer,
// whose runtimes replace it (and take no mallopt settings).
bool MallocIsGlibcs();

}  // namespace ft
