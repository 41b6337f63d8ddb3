// hybrid/huge_pages.h (internal) — an allocator for the build's large scratch vectors that asks Linux for
// transparent huge pages (madvise MADV_HUGEPAGE, the system's THP mode being "madvise" on Debian 12).
//
// Why: at 6·10⁵ splats the compensation's vectors are ~34 MB, first touched in every build; in 4 KiB pages
// that is ~8,500 page faults, which on the virtual machines here cost ~20 % of the build's CPU time (system
// time). In 2 MiB pages the same memory takes ~20 faults. Blocks under 2 MiB, or a system without THP,
// get plain 16-byte-aligned memory; the contents are the same either way.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace toonalgo {

template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n)
    {
        constexpr std::size_t huge = std::size_t(2) << 20, small = alignof(T) > 16 ? alignof(T) : 16;
        const std::size_t bytes = n * sizeof(T);
        const std::size_t align = bytes >= huge ? huge : small;
        const std::size_t size = (bytes + align - 1) / align * align;  // aligned_alloc wants a multiple
        void* p = std::aligned_alloc(align, size > 0 ? size : align);
        if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
        if (align == huge) madvise(p, size, MADV_HUGEPAGE);  // a hint: refused, the pages are 4 KiB
#endif
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) { std::free(p); }
};

template <class T, class U>
bool operator==(const HugePageAllocator<T>&, const HugePageAllocator<U>&) { return true; }
template <class T, class U>
bool operator!=(const HugePageAllocator<T>&, const HugePageAllocator<U>&) { return false; }

}  // namespace toonalgo
