/* klopfdog host OPEN-R: the identifiers of middleware information requests. */
#ifndef KLOPFDOG_OPENR_MWINFORMATIONTYPES_H
#define KLOPFDOG_OPENR_MWINFORMATIONTYPES_H

#include <Types.h>

typedef longword MWIID;
const MWIID mwiidINVALID = 0xFFFFFFFF;

typedef byte SensorType;       /* the kind of sensor (camera, microphone, ...) */
typedef byte AttachedParts;    /* the body part it sits on */
typedef byte AttachedPosition; /* which one of several such parts */

#endif
