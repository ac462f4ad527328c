/* klopfdog host OPEN-R: the units of the data formats (all in millionths) and the
 * conversions between degrees, radians and micro-units. */
#ifndef KLOPFDOG_OPENR_OUNITS_H
#define KLOPFDOG_OPENR_OUNITS_H

#include <Types.h>

typedef slongword Length;          /* micrometres */
typedef slongword Mass;            /* milligrams */
typedef slongword Angle;           /* micro-radians */
typedef slongword Temperature;     /* micro-degrees Celsius */
typedef slongword Velocity;        /* micrometres per second */
typedef slongword Acceleration;    /* micrometres per second squared */
typedef slongword AngularVelocity; /* micro-radians per second */
typedef slongword Force;           /* micro-newtons */
typedef slongword Percentage;      /* millionths of a percent */

/* pi, pi/2 and pi/4 in micro-radians. */
const slongword oradiansPI = 3141592;
const slongword oradiansPI_2 = 1570796;
const slongword oradiansPI_4 = 785398;

/* A value in millionths, truncated towards zero. */
inline slongword micro(double val) { return (slongword)(val * 1000000.0); }

inline double radians(double deg) { return 3.14159265358979323846 * deg / 180.0; }

inline double degrees(double rad) { return 180.0 * rad / 3.14159265358979323846; }

/* Degrees to micro-radians, the unit of a joint command. */
inline slongword oradians(double deg) { return micro(radians(deg)); }

#endif
