#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
// ASan owns malloc, so it cannot be replaced here; its allocator calls hooks instead,
// for every malloc, calloc, realloc, aligned allocation and operator new. GCC ships
// the library function but not clang's header that declares it.
#if __has_include(<sanitizer/allocator_interface.h>)
#include <sanitizer/allocator_interface.h>
#else
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
#endif
#endif

namespace {
std::atomic<long> g_allocations{0};
thread_local long t_allocations = 0;  // a plain zero-initialised TLS word: reading it never allocates
void note() {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
}

#if defined(__SANITIZE_ADDRESS__)
void on_sanitizer_malloc(const volatile void*, std::size_t) { note(); }
void on_sanitizer_free(const volatile void*) {}
// Installed before main (tests count after it); false if the runtime refused.
const bool g_hooked = __sanitizer_install_malloc_and_free_hooks(on_sanitizer_malloc, on_sanitizer_free) > 0;
#else
constexpr bool g_hooked = false;
#endif
}  // namespace

namespace klopfdog::test {
long allocations_so_far() { return g_allocations.load(std::memory_order_relaxed); }
long allocations_on_this_thread() { return t_allocations; }
#if defined(__SANITIZE_ADDRESS__)
bool counts_malloc() { return g_hooked; }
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

// operator new is counted in every build, once: through the real allocator
// directly, or under ASan through malloc, which the hook counts.
namespace {
void* allocate(std::size_t size) {
  if (!g_hooked) note();  // under ASan's hook the malloc below is counted already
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
