/* klopfdog's host OPEN-R SDK: <OPENR/OList.h>, the SDK's doubly linked list of at most
 * MaxSize items, kept in fixed arrays inside the list (no allocation). The members and
 * their order are the SDK's; the code is the host's. Front and Back of an empty list, and
 * an iterator at End, give a default T kept in the list. Iterators stay valid while their
 * item is in the list. */
#ifndef _OList_h_DEFINED
#define _OList_h_DEFINED

#include <OPENR/ODebug.h>
#include <OPENR/OTLStatus.h>

/* No item: the index of the end of a list, and of a free slot's last link. */
const int olistNULL = -1;

template <class T, int MaxSize>
class OList {
 public:
  OList();
  OList(const OList<T, MaxSize>& list);
  ~OList();
  OList<T, MaxSize>& operator=(const OList<T, MaxSize>& list);

  OTLStatus PushFront(const T& item);
  OTLStatus PushBack(const T& item);
  OTLStatus PopFront();
  OTLStatus PopBack();
  T& Front();
  T& Back();
  void Clear();
  int GetSize();
  int GetMaxSize();

  class Iterator {
    friend class OList<T, MaxSize>;

   public:
    Iterator() : listp_(0), idx_(olistNULL) {}
    Iterator(OList<T, MaxSize>* l, int idx) : listp_(l), idx_(idx) {}
    ~Iterator() {}

    bool operator==(Iterator& rhs) { return listp_ == rhs.listp_ && idx_ == rhs.idx_; }
    bool operator!=(Iterator& rhs) { return !(*this == rhs); }

    T& operator*() {
      if (idx_ != olistNULL) return listp_->data_[idx_];
      if (listp_ == 0) PRINTF(("OList<T,MaxSize>::Iterator: an iterator of no list is dereferenced\n"));
      listp_->defaultT_ = T();
      return listp_->defaultT_;
    }
    /* ++ at End stays at End; -- at End goes to the last item. */
    Iterator operator++() {
      if (listp_ == 0) return Iterator();
      if (idx_ != olistNULL) idx_ = listp_->next_[idx_];
      return Iterator(listp_, idx_);
    }
    Iterator operator--() {
      if (listp_ == 0) return Iterator();
      idx_ = idx_ == olistNULL ? listp_->tail_ : listp_->prev_[idx_];
      return Iterator(listp_, idx_);
    }
    Iterator operator++(int) {
      Iterator before = *this;
      ++(*this);
      return before;
    }
    Iterator operator--(int) {
      Iterator before = *this;
      --(*this);
      return before;
    }

   private:
    OList<T, MaxSize>* listp_;
    int idx_;
  };
  friend class OList<T, MaxSize>::Iterator;

  Iterator Begin() { return Iterator(this, head_); }
  Iterator End() { return Iterator(this, olistNULL); }
  /* Before the iterator's item (at End: at the back). */
  OTLStatus Insert(Iterator iter, const T& item) { return __Insert__(iter.idx_, item); }
  OTLStatus Erase(Iterator iter) { return __Erase__(iter.idx_); }

#ifdef OPENR_DEBUG
  void Debug();
#endif

 protected:
  T data_[MaxSize];
  int prev_[MaxSize];
  int next_[MaxSize];
  int size_;
  int head_;
  int tail_;
  int free_; /* the first free slot; free slots are chained through next_ */
  T defaultT_;

  void DeepCopy(const OList<T, MaxSize>& list);
  int NewData();
  void FreeData(int idx);
  OTLStatus __Erase__(int pos);
  OTLStatus __Insert__(int pos, const T& item);
};

template <class T, int MaxSize>
inline OList<T, MaxSize>::OList() {
  Clear();
}

template <class T, int MaxSize>
inline OList<T, MaxSize>::OList(const OList<T, MaxSize>& list) {
  DeepCopy(list);
}

template <class T, int MaxSize>
inline OList<T, MaxSize>::~OList() {}

template <class T, int MaxSize>
inline OList<T, MaxSize>& OList<T, MaxSize>::operator=(const OList<T, MaxSize>& list) {
  if (this != &list) DeepCopy(list);
  return *this;
}

template <class T, int MaxSize>
inline OTLStatus OList<T, MaxSize>::PushFront(const T& item) {
  if (size_ == MaxSize) return otlOVERFLOW;
  const int at = NewData();
  data_[at] = item;
  prev_[at] = olistNULL;
  next_[at] = head_;
  if (head_ != olistNULL) prev_[head_] = at;
  head_ = at;
  if (tail_ == olistNULL) tail_ = at;
  ++size_;
  return otlSUCCESS;
}

template <class T, int MaxSize>
inline OTLStatus OList<T, MaxSize>::PushBack(const T& item) {
  if (size_ == MaxSize) return otlOVERFLOW;
  const int at = NewData();
  data_[at] = item;
  next_[at] = olistNULL;
  prev_[at] = tail_;
  if (tail_ != olistNULL) next_[tail_] = at;
  tail_ = at;
  if (head_ == olistNULL) head_ = at;
  ++size_;
  return otlSUCCESS;
}

template <class T, int MaxSize>
inline OTLStatus OList<T, MaxSize>::PopFront() {
  if (size_ == 0) return otlUNDERFLOW;
  const int gone = head_;
  head_ = next_[gone];
  if (head_ == olistNULL) {
    tail_ = olistNULL;
  } else {
    prev_[head_] = olistNULL;
  }
  FreeData(gone);
  --size_;
  return otlSUCCESS;
}

template <class T, int MaxSize>
inline OTLStatus OList<T, MaxSize>::PopBack() {
  if (size_ == 0) return otlUNDERFLOW;
  const int gone = tail_;
  tail_ = prev_[gone];
  if (tail_ == olistNULL) {
    head_ = olistNULL;
  } else {
    next_[tail_] = olistNULL;
  }
  FreeData(gone);
  --size_;
  return otlSUCCESS;
}

template <class T, int MaxSize>
inline T& OList<T, MaxSize>::Front() {
  if (size_ != 0) return data_[head_];
  defaultT_ = T();
  return defaultT_;
}

template <class T, int MaxSize>
inline T& OList<T, MaxSize>::Back() {
  if (size_ != 0) return data_[tail_];
  defaultT_ = T();
  return defaultT_;
}

template <class T, int MaxSize>
inline void OList<T, MaxSize>::Clear() {
  size_ = 0;
  head_ = tail_ = olistNULL;
  free_ = 0;
  for (int slot = 0; slot < MaxSize; ++slot) {
    prev_[slot] = olistNULL;
    next_[slot] = slot + 1 < MaxSize ? slot + 1 : olistNULL;
  }
}

template <class T, int MaxSize>
inline int OList<T, MaxSize>::GetSize() {
  return size_;
}

template <class T, int MaxSize>
inline int OList<T, MaxSize>::GetMaxSize() {
  return MaxSize;
}

#ifdef OPENR_DEBUG
template <class T, int MaxSize>
inline void OList<T, MaxSize>::Debug() {
  DPRINTF(("OList size %d head %d tail %d free %d\n", size_, head_, tail_, free_));
  for (int slot = 0; slot < MaxSize; ++slot)
    DPRINTF(("  slot %d prev %d next %d\n", slot, prev_[slot], next_[slot]));
}
#endif

template <class T, int MaxSize>
inline void OList<T, MaxSize>::DeepCopy(const OList<T, MaxSize>& list) {
  for (int slot = 0; slot < MaxSize; ++slot) {
    data_[slot] = list.data_[slot];
    prev_[slot] = list.prev_[slot];
    next_[slot] = list.next_[slot];
  }
  size_ = list.size_;
  head_ = list.head_;
  tail_ = list.tail_;
  free_ = list.free_;
}

template <class T, int MaxSize>
inline int OList<T, MaxSize>::NewData() {
  if (free_ == olistNULL) return olistNULL;
  const int slot = free_;
  free_ = next_[slot];
  return slot;
}

template <class T, int MaxSize>
inline void OList<T, MaxSize>::FreeData(int idx) {
  prev_[idx] = olistNULL;
  next_[idx] = free_;
  free_ = idx;
}

template <class T, int MaxSize>
inline OTLStatus OList<T, MaxSize>::__Erase__(int pos) {
  if (size_ == 0) return otlUNDERFLOW;
  if (pos < 0 || pos >= MaxSize) return otlFAIL;
  if (pos == head_) return PopFront();
  if (pos == tail_) return PopBack();
  const int before = prev_[pos];
  const int after = next_[pos];
  next_[before] = after;
  prev_[after] = before;
  FreeData(pos);
  --size_;
  return otlSUCCESS;
}

template <class T, int MaxSize>
inline OTLStatus OList<T, MaxSize>::__Insert__(int pos, const T& item) {
  if (size_ == MaxSize) return otlOVERFLOW;
  if (pos == olistNULL) return PushBack(item);
  if (pos == head_) return PushFront(item);
  const int at = NewData();
  const int before = prev_[pos];
  data_[at] = item;
  prev_[at] = before;
  next_[at] = pos;
  next_[before] = at;
  prev_[pos] = at;
  ++size_;
  return otlSUCCESS;
}

#endif
