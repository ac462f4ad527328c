#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
thread_local long t_allocations = 0;  // a plain zero-initialised TLS word: reading it never allocates
#if !defined(__SANITIZE_ADDRESS__)
void note() {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
}
#endif
}  // namespace

namespace klopfdog::test {
long allocations_so_far() { return g_allocations.load(std::memory_order_relaxed); }
long allocations_on_this_thread() { return t_allocations; }
#if defined(__SANITIZE_ADDRESS__)
bool counts_malloc() { return false; }
#else
bool counts_malloc() { return true; }
#endif
}  // namespace klopfdog::test

#if !defined(__SANITIZE_ADDRESS__)
// glibc lets a program interpose malloc; forward to its real allocator.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  note();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  note();
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  note();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;
}
void free(void* pointer) { __libc_free(pointer); }
}
#endif

// operator new is counted in every build. It allocates through malloc directly
// so that a new is counted once, not twice.
namespace {
void* allocate(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
#if defined(__SANITIZE_ADDRESS__)
  void* pointer = std::malloc(size ? size : 1);
#else
  void* pointer = __libc_malloc(size ? size : 1);
#endif
  if (!pointer) throw std::bad_alloc();
  return pointer;
}
void release(void* pointer) noexcept {
#if defined(__SANITIZE_ADDRESS__)
  std::free(pointer);
#else
  __libc_free(pointer);
#endif
}
}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* pointer) noexcept { release(pointer); }
void operator delete[](void* pointer) noexcept { release(pointer); }
void operator delete(void* pointer, std::size_t) noexcept { release(pointer); }
void operator delete[](void* pointer, std::size_t) noexcept { release(pointer); }
