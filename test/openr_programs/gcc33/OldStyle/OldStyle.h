// klopfdog test program: C++ that Sony's gcc 3.3 compiled and today's g++ refuses, as OPEN-R
// programs of the time have it. The host SDK's compiler takes it as gcc 3.3 did; with
// -pedantic -Werror (klopfdog's own Makefiles) it is refused again.
//   - an extra qualification of a member inside its class (OldStyle::OldStyle);
//   - a template calling a member function of its dependent base without this-> (gcc 3.3
//     had no two-phase lookup);
//   - OldStyle.cc calls malloc, free, printf, sscanf, fopen, strlen and memcpy having included
//     only <string>: gcc 3.3's C++ headers brought <stdlib.h>, <stdio.h> and <string.h> in.
#ifndef OldStyle_h_DEFINED
#define OldStyle_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <string>
#include "def.h"

template <class T>
struct Counter {
  T count;
  T Bump() { return ++count; }
};

template <class T>
struct Ticker : public Counter<T> {
  T Tick() { return Bump(); }  // Counter<T>::Bump, found as gcc 3.3 found it
};

class OldStyle : public OObject {
 public:
  OldStyle::OldStyle();
  virtual ~OldStyle() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void NotifySensor(const ONotifyEvent& event);

 private:
  void ReadStick();

  Ticker<int> frames_;
  std::string words_;
};

#endif  // OldStyle_h_DEFINED
