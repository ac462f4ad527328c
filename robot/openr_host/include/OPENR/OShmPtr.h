/* klopfdog host OPEN-R: OShmPtr<T>, an array of T in an RCRegion. Writing through
 * operator[] or * copies the region first when others hold references to it. */
#ifndef KLOPFDOG_OPENR_OSHMPTR_H
#define KLOPFDOG_OPENR_OSHMPTR_H

#include <string.h>
#include <OPENR/RCRegion.h>
#include <OPENR/OShmPtrBase.h>
#include <OPENR/SharedMemoryAllocator.h>

template <class T>
class OShmPtr : public OShmPtrBase {
 public:
  /* An element, as an lvalue: assigning to it copies the region if it is shared. */
  class Proxy {
   public:
    Proxy(OShmPtr<T>& p, int index) : ptr(p), index_(index) {}
    Proxy& operator=(const T& rhs) {
      if (ptr.pointee_->NumberOfReference() > 1) ptr.AllocateCopy(ptr.pointee_->Size(), ptr.BaseAddress());
      *((T*)ptr.pointee_->Base() + index_) = rhs;
      return *this;
    }
    operator T() const { return *((T*)ptr.BaseAddress() + index_); }

   private:
    OShmPtr<T>& ptr;
    int index_;
  };

  OShmPtr() : OShmPtrBase() {}
  explicit OShmPtr(size_t size) : OShmPtrBase() { Allocate(size); }
  OShmPtr(const OShmPtrBase& rhs) : OShmPtrBase(rhs) {}
  explicit OShmPtr(RCRegion* p) : OShmPtrBase(p) {}

  const T& operator*() const { return *((T*)pointee_->Base()); }
  const T& operator[](int index) const { return *((T*)pointee_->Base() + index); }
  Proxy operator*() { return Proxy(*this, 0); }
  Proxy operator[](int index) { return Proxy(*this, index); }
  const T* operator->() { return ((T*)pointee_->Base()); }

  /* The number of elements. */
  int NumOfElement() const { return (pointee_ == 0) ? 0 : pointee_->Size() / sizeof(T); }
  int Size() const { return NumOfElement(); }
  /* Copies up to Size() bytes from s2, into a region of its own. */
  void Copy(const void* s2, size_t size);
  /* A new region of n elements in place of the old. */
  void Allocate(int n = 1);
  /* A new region of size bytes, copied from src. */
  void AllocateCopy(size_t size, void* src);

 private:
  friend class Proxy;
};

template <class T>
void OShmPtr<T>::Copy(const void* src, size_t size) {
  if (size > Size()) size = Size();
  if (pointee_->NumberOfReference() > 1) Allocate(Size());
  ::memcpy(BaseAddress(), src, size);
}

template <class T>
void OShmPtr<T>::Allocate(int n) {
  if (pointee_ != 0) pointee_->RemoveReference();
  pointee_ = new RCRegion(n * sizeof(T));
#ifdef DEBUG
  cout << "OShmPtr<T>::Allocate: this " << (void*)this << ", region " << (void*)pointee_ << endl;
#endif
}

template <class T>
void OShmPtr<T>::AllocateCopy(size_t size, void* src) {
  if (pointee_ != 0) pointee_->RemoveReference();
  pointee_ = new RCRegion(size);
  ::memcpy(BaseAddress(), src, size);
}

/* Copies dataSize bytes into s1's region. */
template <class T>
void memcpy(OShmPtr<T>& s1, const void* s2, size_t dataSize) {
  s1.Copy(s2, dataSize);
}

#endif
