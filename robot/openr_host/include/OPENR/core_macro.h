/* Host stand-in for <OPENR/core_macro.h>: the helpers that set up and tear down an
 * object's subjects and observers. They use the names stubgen2 generates (def.h,
 * entry.h) and the object's subject[] / observer[] members. Unlike the SDK's,
 * DELETE_ALL_SUBJECT_AND_OBSERVER really deletes, so a host process that boots
 * objects again and again does not leak. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_CORE_MACRO_H
#define KLOPFDOG_OPENR_HOST_CORE_MACRO_H

#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>

#define NEW_ALL_SUBJECT_AND_OBSERVER                                      \
  for (int i_ = 0; i_ < numOfSubject; ++i_) subject[i_] = new OSubject(); \
  for (int i_ = 0; i_ < numOfObserver; ++i_) observer[i_] = new OObserver()

#define REGISTER_ALL_ENTRY                                                              \
  for (int i_ = 0; i_ < numOfSubject; ++i_)                                             \
    RegisterServiceEntry(OServiceEntry(myOID_, Entry_Control[i_]), subjectService[i_]); \
  for (int i_ = 0; i_ < numOfObserver; ++i_)                                            \
  RegisterServiceEntry(OServiceEntry(myOID_, Entry_Connect[i_]), observerService[i_])

#define SET_ALL_READY_AND_NOTIFY_ENTRY                                  \
  for (int i_ = 0; i_ < numOfSubject; ++i_)                             \
    subject[i_]->SetReadyEntry(OServiceEntry(myOID_, Entry_Ready[i_])); \
  for (int i_ = 0; i_ < numOfObserver; ++i_)                            \
  observer[i_]->SetNotifyEntry(OServiceEntry(myOID_, Entry_Notify[i_]))

#define ENABLE_ALL_SUBJECT

#define ASSERT_READY_TO_ALL_OBSERVER \
  for (int i_ = 0; i_ < numOfObserver; ++i_) observer[i_]->AssertReady()

#define DISABLE_ALL_SUBJECT \
  for (int i_ = 0; i_ < numOfSubject; ++i_) subject[i_]->ClearBuffer()

#define DEASSERT_READY_TO_ALL_OBSERVER \
  for (int i_ = 0; i_ < numOfObserver; ++i_) observer[i_]->DeassertReady()

#define DELETE_ALL_SUBJECT_AND_OBSERVER        \
  for (int i_ = 0; i_ < numOfSubject; ++i_) {  \
    delete subject[i_];                        \
    subject[i_] = 0;                           \
  }                                            \
  for (int i_ = 0; i_ < numOfObserver; ++i_) { \
    delete observer[i_];                       \
    observer[i_] = 0;                          \
  }

#endif
