// The program's operator new: large blocks (1 MiB and up: a scan's vertex,
// triangle and key arrays) are marked for transparent huge pages before
// anything is written to them. On these virtual machines a first touch of a
// 4 KiB page costs as much as the work done on it: importing and cleaning a
// 3-million-triangle scan took 74 thousand page faults and half its time in
// the kernel; with 2 MiB pages it takes 6 thousand and runs twice as fast.
// glibc can do the same (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) only when set
// before the process starts. Memory still comes from malloc and goes back
// with free (the default operator delete), so nothing else changes; where the
// kernel has huge pages off ("never") madvise does nothing.
//
// Linked into the programs as an object (a replacement must be in the
// program); left out under the sanitizers, which bring their own operator new.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define HOLORECON_OWN_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define HOLORECON_OWN_NEW 0
#endif
#endif
#ifndef HOLORECON_OWN_NEW
#define HOLORECON_OWN_NEW 1
#endif

#if HOLORECON_OWN_NEW
namespace {

constexpr size_t kLarge = size_t(1) << 20;
constexpr uintptr_t kHugePage = uintptr_t(1) << 21;

void advise_huge(void* p, size_t n) {
  // The whole 2 MiB pages inside the block (madvise wants page-aligned ranges).
  const uintptr_t a = (reinterpret_cast<uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
  const uintptr_t b = (reinterpret_cast<uintptr_t>(p) + n) & ~(kHugePage - 1);
  if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
}

void* allocate(size_t n) noexcept {
  void* p = std::malloc(n ? n : 1);
  if (p && n >= kLarge) advise_huge(p, n);
  return p;
}

}  // namespace

void* operator new(size_t n) {
  for (;;) {
    if (void* p = allocate(n)) return p;
    std::new_handler h = std::get_new_handler();
    if (!h) throw std::bad_alloc();
    h();
  }
}

void* operator new[](size_t n) {
  return operator new(n);
}

void* operator new(size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}

void* operator new[](size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}

void operator delete(void* p) noexcept {
  std::free(p);
}

void operator delete[](void* p) noexcept {
  std::free(p);
}

void operator delete(void* p, size_t) noexcept {
  std::free(p);
}

void operator delete[](void* p, size_t) noexcept {
  std::free(p);
}
#endif
