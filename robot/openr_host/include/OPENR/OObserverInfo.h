/* klopfdog host OPEN-R: OObserverInfo, an observer as a subject sees it. The subject
 * keeps one _OObserverInfo per connected observer: its id, its buffer control
 * parameters, its ready state, and the queue of regions waiting for it. */
#ifndef KLOPFDOG_OPENR_OOBSERVERINFO_H
#define KLOPFDOG_OPENR_OOBSERVERINFO_H

#include <OPENR/ObjcommTypes.h>
#include <OPENR/RCRegion.h>

typedef RCRegion* RCRegion_p;

struct _OObserverInfo {
  ObserverID id;
  size_t d_skip;
  size_t d_min;
  size_t d_max;
  int ready_flag;  /* 1 asserted, 0 data sent since, -1 deasserted */
  size_t n_notify; /* notifications queued */
  size_t n_data;   /* regions queued (SetData calls) */
  size_t skip_counter;
  RCRegion_p* queue;
  size_t q_size;
  ObjcommVersion version;

  /* No observer yet: the state of a new one is said once, in the constructor below
   * (C++98 has no delegating constructors). */
  _OObserverInfo() { *this = _OObserverInfo(ObserverID(), 0, 0, 0, objcommVERSION_UNDEF); }
  _OObserverInfo(ObserverID i, size_t skip, size_t min, size_t max, ObjcommVersion v)
      : id(i),
        d_skip(skip),
        d_min(min),
        d_max(max),
        ready_flag(0),
        n_notify(0),
        n_data(0),
        skip_counter(0),
        queue(0),
        q_size(0),
        version(v) {}
  ~_OObserverInfo() {}

  /* A queue of size entries, replacing any earlier one. */
  void CreateBuffer(size_t size) {
    if (queue != 0) DestroyBuffer();
    queue = new RCRegion_p[size];
    q_size = size;
  }
  void DestroyBuffer() {
    if (queue != 0) {
      delete[] queue;
      queue = 0;
      q_size = 0;
    }
  }
};

/* A handle on a subject's _OObserverInfo. */
class OObserverInfo {
 public:
  const ObserverID& GetObserverID() const { return impl_->id; }
  OObserverInfo() : impl_(0) {}

 private:
  friend class OSubject;
  OObserverInfo(_OObserverInfo* info) : impl_(info) {}
  void CreateBuffer(size_t size) { impl_->CreateBuffer(size); }
  void DestroyBuffer() { impl_->DestroyBuffer(); }
  void Delete() { delete impl_; }

  _OObserverInfo* impl_;
};

/* The older name. */
typedef OObserverInfo ObserverInfo;

#endif
