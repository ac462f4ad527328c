/* klopfdog's host OPEN-R SDK: <antModuleRef.h>, a handle to one module of the ANT
 * stack (an endpoint, for instance). Programs get one from the stack and hand it
 * back; its fields are the stack's. */
#ifndef _antModuleRef_H_
#define _antModuleRef_H_

#include <antTypes.h>

/* The SDK's stack builds itself with ANT_INTERNAL and its own <antModule.h>, which
 * the SDK does not ship; here the module type stays incomplete either way. */
class antModuleBase;

class antModuleRef {
#ifdef ANT_INTERNAL
  friend class antModuleManager;
#endif

 public:
  antModuleRef();
  ~antModuleRef();

  int operator==(const antModuleRef& _ref) const;

#ifdef ANT_INTERNAL
  antModuleRef(antModuleBase* _module);
#else
  antModuleRef(void* _ptr, uint32 _index);
#endif
  OSTREAM& Print(OSTREAM& _os) const;

 private:
  antModuleBase* module;
  uint32 index;
};

inline antModuleRef::antModuleRef() : module(0), index(0) {}
inline antModuleRef::~antModuleRef() {}
inline int antModuleRef::operator==(const antModuleRef& _ref) const {
  return module == _ref.module && index == _ref.index;
}

#ifndef ANT_INTERNAL
inline antModuleRef::antModuleRef(void* _ptr, uint32 _index) : module((antModuleBase*)_ptr), index(_index) {}
#endif

OSTREAM& operator<<(OSTREAM& _os, const antModuleRef& _ref);

#endif
