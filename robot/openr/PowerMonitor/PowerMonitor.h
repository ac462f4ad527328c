// klopfdog's power monitor (POWERMON.BIN): the chest's pause button and the battery.
//
//  - The pause button pressed: motor power off at once, whatever the other objects do.
//    Powering up again is the body object's job (KlopfBody's power-up sequence).
//  - The button held for kLongPressMs or more and released: OPENR::Shutdown, to boot
//    again on the pause button.
//  - The battery low (orsbBATTERY_CAPACITY_LOW, or kLowPercent or less while not on
//    external power): motor power off and OPENR::Shutdown, to boot again on the pause
//    button or the station.
//
// orsbPAUSE is read as the SDK's reference gives it, "pause switch is on": set while
// the button is down. Every decision is printed with OSYSPRINT ("POWER ...").
#ifndef PowerMonitor_h_DEFINED
#define PowerMonitor_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OPower.h>
#include <OPENR/OSubject.h>
#include "def.h"

class PowerMonitor : public OObject {
 public:
  PowerMonitor();
  virtual ~PowerMonitor() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  // Extra entry: ObservePowerStatus's notification (an OPowerStatusMessage).
  void UpdatePowerStatus(void* message);

  static const unsigned kLongPressMs = 2000;
  static const int kLowPercent = 5;

 private:
  void Apply(const OPowerStatus& status);
  void Print(const char* what, const OPowerStatus& status) const;
  void ShutDown(const char* why, word bootCondition);
  unsigned NowMs() const;

  bool observing_;
  bool pressed_;
  unsigned pressedAtMs_;
  bool shuttingDown_;
};

#endif  // PowerMonitor_h_DEFINED
