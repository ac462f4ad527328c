#include "PowerMonitor.h"

#include <MCOOP.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>

PowerMonitor::PowerMonitor() : observing_(false), pressed_(false), pressedAtMs_(0), shuttingDown_(false) {}

unsigned PowerMonitor::NowMs() const {
  SystemTime now;
  GetSystemTime(&now);
  return (unsigned)(now.seconds * 1000 + now.useconds / 1000);
}

OStatus PowerMonitor::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  return oSUCCESS;
}

OStatus PowerMonitor::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;

  OPowerStatus status;
  if (OPENR::GetPowerStatus(&status) != oSUCCESS) {
    OSYSLOG1((osyslogERROR, "PowerMonitor: GetPowerStatus failed"));
    return oFAIL;
  }
  Print("start", status);

  // Notify on the pause button, the battery-low flag, external power and every change
  // of the remaining capacity; nothing else.
  OPowerStatus watch;
  watch.Set(orsbPAUSE | orsbBATTERY_CAPACITY_LOW | orsbEX_POWER_CONNECTED, 0,
            opsoREMAINING_CAPACITY_NOTIFY_EVERY_CHANGE, opsoTEMPERATURE_NOT_NOTIFY, opsoTIME_DIF_NOT_NOTIFY,
            opsoVOLUME_NOT_NOTIFY);
  const OServiceEntry entry(myOID_, Extra_Entry[entryUpdatePowerStatus]);
  const OStatus result = OPENR::ObservePowerStatus(watch, entry);
  if (result != oSUCCESS) {
    OSYSLOG1((osyslogERROR, "PowerMonitor: ObservePowerStatus failed (%d)", (int)result));
    return oFAIL;
  }
  observing_ = true;
  // Already pressed or already low at boot counts too.
  Apply(status);
  return oSUCCESS;
}

OStatus PowerMonitor::DoStop(const OSystemEvent&) {
  if (observing_) OPENR::UnobservePowerStatus(OServiceEntry(myOID_, Extra_Entry[entryUpdatePowerStatus]));
  observing_ = false;
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus PowerMonitor::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void PowerMonitor::UpdatePowerStatus(void* message) {
  const OPowerStatusMessage* update = (const OPowerStatusMessage*)message;
  Apply(update->powerStatus);
}

void PowerMonitor::Apply(const OPowerStatus& status) {
  if (shuttingDown_) return;
  const bool down = (status.robotStatus & orsbPAUSE) != 0;
  if (down && !pressed_) {
    pressed_ = true;
    pressedAtMs_ = NowMs();
    const OStatus result = OPENR::SetMotorPower(opowerOFF);
    OSYSPRINT(("POWER pause pressed: motor power off (status %d)\n", (int)result));
  } else if (!down && pressed_) {
    pressed_ = false;
    const unsigned held = NowMs() - pressedAtMs_;
    OSYSPRINT(("POWER pause released after %u ms\n", held));
    if (held >= kLongPressMs) {
      ShutDown("long press", obcbPAUSE_SW);
      return;
    }
  }

  const bool external = (status.robotStatus & orsbEX_POWER_CONNECTED) != 0;
  const bool flagged = (status.robotStatus & orsbBATTERY_CAPACITY_LOW) != 0;
  const bool empty = !external && (status.robotStatus & orsbBATTERY_CONNECTED) != 0 &&
                     status.remainingCapacity <= kLowPercent;
  if (flagged || empty) {
    Print("battery low", status);
    OPENR::SetMotorPower(opowerOFF);
    ShutDown("battery low", obcbPAUSE_SW | obcbSTATION_CONNECTED);
  }
}

void PowerMonitor::ShutDown(const char* why, word bootCondition) {
  shuttingDown_ = true;
  if (observing_) OPENR::UnobservePowerStatus(OServiceEntry(myOID_, Extra_Entry[entryUpdatePowerStatus]));
  observing_ = false;
  OSYSPRINT(("POWER shutdown (%s), boot condition 0x%04x\n", why, (unsigned)bootCondition));
  const OStatus result = OPENR::Shutdown(OBootCondition(bootCondition));
  if (result != oSUCCESS) {
    OSYSLOG1((osyslogERROR, "PowerMonitor: Shutdown failed (%d)", (int)result));
    OSYSPRINT(("POWER shutdown failed (status %d)\n", (int)result));
    shuttingDown_ = false;
  }
}

void PowerMonitor::Print(const char* what, const OPowerStatus& status) const {
  // temperature is in 0.1 K (the SDK's Level 2 reference).
  OSYSPRINT(
      ("POWER %s: battery %d %% temperature %.1f C (%u x 0.1 K) voltage %u mV current %d mA"
       " robotStatus 0x%08x%s%s%s\n",
       what, (int)status.remainingCapacity, ((double)status.temperature - 2731.5) / 10.0,
       (unsigned)status.temperature, (unsigned)status.voltage, (int)status.current,
       (unsigned)status.robotStatus, (status.robotStatus & orsbPAUSE) ? " PAUSE" : "",
       (status.robotStatus & orsbMOTOR_POWER) ? " MOTOR_POWER" : "",
       (status.robotStatus & orsbBATTERY_CONNECTED) ? " BATTERY" : ""));
}
