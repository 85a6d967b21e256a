/* units.h: a scalar as world units in a double, and back, in whichever
 * scalar the file is built with; for the host's programs, labs and tests. */
#ifndef BS_UNITS_H
#define BS_UNITS_H

#include <math.h>
#include "../firmware/scalar.h"

#if SCALAR == SCALAR_Q16
static inline double units(scalar s) { return (double)s / 65536.0; }
static inline scalar from_units(double x) { return (scalar)llround(x * 65536.0); }
#else
static inline double units(scalar s) { return (double)s; }
static inline scalar from_units(double x) { return (scalar)x; }
#endif

#endif
