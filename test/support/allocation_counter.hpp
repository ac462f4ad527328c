// Counts heap allocations made by this process while a scope is open: every
// operator new, malloc, calloc, realloc and aligned allocation. Outside ASan it
// replaces malloc; under ASan, which owns malloc, it counts through the sanitizer's
// malloc hook. Linked only into test binaries.
#pragma once

namespace klopfdog::test {

long allocations_so_far();          // since the process started, every thread
long allocations_on_this_thread();  // since this thread started
bool counts_malloc();               // false only if ASan refused the hook: then only operator new counts

class AllocationScope {
 public:
  AllocationScope() : start_(allocations_so_far()) {}
  long count() const { return allocations_so_far() - start_; }

 private:
  long start_;
};

// The calling thread's allocations only, while other threads (a network thread,
// a simulator) go on as they please.
class ThreadAllocationScope {
 public:
  ThreadAllocationScope() : start_(allocations_on_this_thread()) {}
  long count() const { return allocations_on_this_thread() - start_; }

 private:
  long start_;
};

}  // namespace klopfdog::test
