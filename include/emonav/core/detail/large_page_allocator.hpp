#pragma once
/// \file
/// Internal: a std::allocator replacement for the large grids (costmaps, planner potentials, distance
/// transform scratch) that asks the kernel to back them with transparent huge pages.
///
/// Why: the first touch of freshly allocated memory costs one page fault per 4 KiB page. On the project's
/// virtual machines that is 15-20 us per fault, 3.7 ms per MiB: a 1000 x 1000 planner's potentials (8 MiB)
/// cost 40-50 ms to touch once, more than the whole search. With 2 MiB pages the same first touch costs
/// about 0.1 ms per MiB; the search also misses the TLB far less on large maps. Where the kernel has
/// transparent huge pages off or unavailable, the advice is ignored and the memory behaves as usual.
///
/// Allocations of at least kLargePageThreshold bytes are 2 MiB aligned, rounded up to whole 2 MiB pages
/// and advised MADV_HUGEPAGE (Linux); smaller ones come from operator new as with std::allocator.

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace emonav::core::detail {

/// Size of a transparent huge page on x86-64 and arm64 with 4 KiB base pages [bytes].
inline constexpr std::size_t kLargePageSize = std::size_t{2} << 20;
/// Allocations from this size on get large pages [bytes]; below it the rounding up to 2 MiB would waste
/// more than half of the block.
inline constexpr std::size_t kLargePageThreshold = std::size_t{1} << 20;

/// Allocates `bytes` (> 0) as described in the file comment. Throws std::bad_alloc when out of memory.
inline void* allocate_large(std::size_t bytes) {
    if (bytes < kLargePageThreshold) return ::operator new(bytes);
    const std::size_t rounded = (bytes + kLargePageSize - 1) / kLargePageSize * kLargePageSize;
    void* p = std::aligned_alloc(kLargePageSize, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    (void)::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
    return p;
}

/// Frees memory from allocate_large(bytes) with the same `bytes`.
inline void deallocate_large(void* p, std::size_t bytes) noexcept {
    if (p == nullptr) return;
    if (bytes < kLargePageThreshold) {
        ::operator delete(p);
    } else {
        std::free(p);
    }
}

/// A stateless allocator for std::vector whose large blocks use huge pages (see the file comment).
/// All instances compare equal, so containers using it swap and move like with std::allocator.
template <typename T>
struct LargePageAllocator {
    using value_type = T;

    LargePageAllocator() noexcept = default;
    template <typename U>
    LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

    /// Memory for `n` objects of T. Throws std::bad_alloc.
    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(allocate_large(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { deallocate_large(p, n * sizeof(T)); }

    template <typename U>
    bool operator==(const LargePageAllocator<U>&) const noexcept {
        return true;
    }
    template <typename U>
    bool operator!=(const LargePageAllocator<U>&) const noexcept {
        return false;
    }
};

}  // namespace emonav::core::detail
