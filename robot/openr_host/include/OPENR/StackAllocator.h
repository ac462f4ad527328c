/* klopfdog host OPEN-R: StackAllocator, N preallocated T for a class that is made and
 * destroyed often (RCRegion); past N it falls back on the heap. New returns raw
 * memory, as an operator new does. */
#ifndef KLOPFDOG_OPENR_STACKALLOCATOR_H
#define KLOPFDOG_OPENR_STACKALLOCATOR_H

#include <OPENR/ArrayStack.h>

template <class T, unsigned N>
class StackAllocator {
 public:
  explicit StackAllocator();
  virtual ~StackAllocator();

  T* New();
  void Delete(T* ptr);

 private:
  void Push(T* ptr);
  StackAllocator(const StackAllocator&);
  StackAllocator& operator=(const StackAllocator&);

  ArrayStack<T*> stack_;
  T* dataArea_;
};

template <class T, unsigned N>
inline StackAllocator<T, N>::StackAllocator() : stack_(N), dataArea_(0) {
  dataArea_ = new T[N];
  for (unsigned i = 0; i < N; ++i) stack_.Push(static_cast<T*>(dataArea_ + i));
}

template <class T, unsigned N>
inline StackAllocator<T, N>::~StackAllocator() {
  delete[] dataArea_;
}

template <class T, unsigned N>
inline T* StackAllocator<T, N>::New() {
  if (stack_.Empty()) return (T*)::operator new(sizeof(T));
  return stack_.Pop();
}

/* A pointer into the preallocated area goes back on the stack, any other to the heap. */
template <class T, unsigned N>
inline void StackAllocator<T, N>::Delete(T* ptr) {
  if (dataArea_ <= ptr && ptr < dataArea_ + N) {
    stack_.Push(ptr);
  } else {
    ::operator delete(ptr);
  }
}

#endif
