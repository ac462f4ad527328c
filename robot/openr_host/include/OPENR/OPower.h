/* Host stand-in for <OPENR/OPower.h>: motor power and the power status, with the
 * robot-status bits the objects read. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_OPOWER_H
#define KLOPFDOG_OPENR_HOST_OPOWER_H

#include <Types.h>

typedef bool OPower;
const OPower opowerON = true;
const OPower opowerOFF = false;

const longword orsbPAUSE = 0x00000001;
const longword orsbMOTOR_POWER = 0x00000002;
const longword orsbBATTERY_CAPACITY_LOW = 0x00000200;
const longword orsbBATTERY_OVER_TEMP_DISCHARGING = 0x00000800;

struct OPowerStatus {
  longword robotStatus;
  word batteryStatus;
  word remainingCapacity; /* percent */
  word temperature;       /* hundredths of a degree Celsius (inferred) */
  word fullyChargedCapacity;
  word voltage;
  sword current;
  sbyte timeDif;
  byte volume;

  OPowerStatus()
      : robotStatus(0),
        batteryStatus(0),
        remainingCapacity(0),
        temperature(0),
        fullyChargedCapacity(0),
        voltage(0),
        current(0),
        timeDif(0),
        volume(0) {}
};

#endif
