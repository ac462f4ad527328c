/* klopfdog host OPEN-R: ArrayStack, a fixed-capacity stack of T in one array. A push
 * onto a full stack and a pop from an empty one print an error on standard output
 * (the pop then returns T()). */
#ifndef KLOPFDOG_OPENR_ARRAYSTACK_H
#define KLOPFDOG_OPENR_ARRAYSTACK_H

#include <Types.h>
/* The robot's header relies on an earlier <iostream> for its error messages; this one
 * includes it, so that it compiles alone. */
#include <iostream>

template <class T>
class ArrayStack {
 private:
  unsigned int sp_; /* the number of elements on the stack */
  size_t max_;      /* its capacity */
  T* stack_;

 public:
  ArrayStack();
  ~ArrayStack();
  ArrayStack(size_t n);

  /* A new array of n elements in place of the old; the count of elements stays. */
  void Allocate(size_t n);
  void Push(const T&);
  T Pop();
  bool Empty() { return (sp_ == 0); }
  size_t Size() { return (sp_); }
};

template <class T>
ArrayStack<T>::ArrayStack() : sp_(0), max_(0), stack_(0) {}

template <class T>
ArrayStack<T>::~ArrayStack() {
  delete[] stack_;
}

template <class T>
ArrayStack<T>::ArrayStack(size_t n) : sp_(0), max_(n), stack_(new T[n]) {}

template <class T>
void ArrayStack<T>::Allocate(size_t n) {
  delete[] stack_;
  stack_ = new T[n];
  max_ = n;
}

template <class T>
void ArrayStack<T>::Push(const T& data) {
  if (sp_ < max_) {
    stack_[sp_++] = data;
  } else {
    std::cout << "ArrayStack::Push: the stack is full" << std::endl;
  }
}

template <class T>
T ArrayStack<T>::Pop() {
  if (sp_ > 0) return stack_[--sp_];
  std::cout << "ArrayStack::Pop: the stack is empty" << std::endl;
  return T();
}

#endif
