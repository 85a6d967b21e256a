/* scalar.h: the one place the numeric type is chosen. The physics is written
 * against sc_* so the same source builds as Q16.16 (firmware), float or double. */
#ifndef BS_SCALAR_H
#define BS_SCALAR_H

#include <stdint.h>
#include "q16.h"

#define SCALAR_Q16    1
#define SCALAR_FLOAT  2
#define SCALAR_DOUBLE 3

#ifndef SCALAR
#define SCALAR SCALAR_Q16
#endif

#if SCALAR == SCALAR_Q16

typedef q16 scalar;
#define SCALAR_NAME "q16"
/* A decimal constant: SC(0, 9900) is 0.99 (four fraction digits). */
#define SC(whole, frac4) Q16_DEC(whole, frac4)
#define SC_INT(i) ((q16)((int32_t)(i) * 65536))
#define SC_RATIO(n, d) Q16_RATIO(n, d)

/* Sums saturate; sc_mul, sc_div and sc_muldiv round to nearest; sc_mul_damp
 * (the damping) rounds towards zero, so that motion dies out to nothing. */

static inline Q16_INLINE scalar sc_add(scalar a, scalar b) { return q16_add(a, b); }
static inline Q16_INLINE scalar sc_sub(scalar a, scalar b) { return q16_sub(a, b); }
static inline Q16_INLINE scalar sc_neg(scalar a) { return q16_neg(a); }
static inline Q16_INLINE scalar sc_mul(scalar a, scalar b) { return q16_mul(a, b); }
/* The same product, cheaper on 32-bit cores for |a| < 8192 and |b| < 2. */
static inline Q16_INLINE scalar sc_mul_small(scalar a, scalar b) { return q16_mul_small(a, b); }
/* b is a damping factor in [0, 1]. */
static inline Q16_INLINE scalar sc_mul_damp(scalar a, scalar b) { return q16_mul_trunc_frac(a, (uint32_t)b); }
static inline scalar sc_div(scalar a, scalar b) { return q16_div(a, b); }
/* a over a whole count n >= 1: sc_div(a, SC_INT(n)), bit for bit, cheaper. */
static inline Q16_INLINE scalar sc_div_count(scalar a, int n) { return q16_div_count(a, (uint32_t)n); }
/* a / b for a fraction 0 <= a / b <= 1 of a step's motion: sc_div's bits, cheaper. */
static inline Q16_INLINE scalar sc_div_frac(scalar a, scalar b) { return q16_div_frac(a, b); }
static inline scalar sc_muldiv(scalar a, scalar b, scalar c) { return q16_muldiv(a, b, c); }
static inline Q16_INLINE scalar sc_half(scalar a) { return a / 2; }
static inline scalar sc_hypot(scalar dx, scalar dy) { return q16_hypot(dx, dy); }
static inline scalar sc_sqrt(scalar a) { return q16_sqrt(a); }

/* Sums of world coordinates and link corrections, which stay far inside
 * Q16.16's range (the window is 2^26 LSB across): no saturation needed,
 * and the unsigned arithmetic cannot overflow in C's sense either. */
static inline Q16_INLINE scalar sc_add_in(scalar a, scalar b) { return (q16)((uint32_t)a + (uint32_t)b); }
static inline Q16_INLINE scalar sc_sub_in(scalar a, scalar b) { return (q16)((uint32_t)a - (uint32_t)b); }
/* lo <= x <= hi as one unsigned comparison (for lo <= hi). */
static inline Q16_INLINE int sc_between(scalar x, scalar lo, scalar hi)
{
    return (uint32_t)x - (uint32_t)lo <= (uint32_t)hi - (uint32_t)lo;
}

static inline scalar sc_from_q16(q16 a) { return a; }
static inline q16 sc_to_q16(scalar a) { return a; }
static inline int32_t sc_floor(scalar a) { return q16_floor(a); }
/* Raw bits for hashing: the Q16.16 word itself. */
static inline uint32_t sc_bits(scalar a) { return (uint32_t)a; }

#elif SCALAR == SCALAR_FLOAT || SCALAR == SCALAR_DOUBLE

#if SCALAR == SCALAR_FLOAT
typedef float scalar;
#define SCALAR_NAME "float"
#define SC_SQRT __builtin_sqrtf
#else
typedef double scalar;
#define SCALAR_NAME "double"
#define SC_SQRT __builtin_sqrt
#endif
#define SC(whole, frac4)                                                       \
    ((scalar)(whole) + ((whole) < 0 ? -1 : 1) * (scalar)(frac4) / (scalar)10000)
#define SC_INT(i) ((scalar)(i))
#define SC_RATIO(n, d) ((scalar)(n) / (scalar)(d))

static inline Q16_INLINE scalar sc_add(scalar a, scalar b) { return a + b; }
static inline Q16_INLINE scalar sc_sub(scalar a, scalar b) { return a - b; }
static inline Q16_INLINE scalar sc_neg(scalar a) { return -a; }
static inline Q16_INLINE scalar sc_mul(scalar a, scalar b) { return a * b; }
static inline Q16_INLINE scalar sc_mul_small(scalar a, scalar b) { return a * b; }
static inline scalar sc_mul_damp(scalar a, scalar b) { return a * b; }
/* Division by zero mirrors Q16.16: saturate rather than produce inf or NaN. */
static inline scalar sc_div(scalar a, scalar b)
{
    if (b == 0) return a == 0 ? 0 : (a < 0 ? (scalar)-32768 : (scalar)32768);
    return a / b;
}
static inline scalar sc_div_count(scalar a, int n) { return a / (scalar)n; }
static inline scalar sc_div_frac(scalar a, scalar b) { return sc_div(a, b); }
static inline scalar sc_muldiv(scalar a, scalar b, scalar c) { return sc_div(a * b, c); }
static inline Q16_INLINE scalar sc_half(scalar a) { return a * (scalar)0.5; }
/* Built in, so it compiles to the FPU instruction with -fno-math-errno and
 * the firmware still references no libm symbol on the host. */
static inline scalar sc_hypot(scalar dx, scalar dy) { return SC_SQRT(dx * dx + dy * dy); }
static inline scalar sc_sqrt(scalar a) { return SC_SQRT(a); }
static inline scalar sc_add_in(scalar a, scalar b) { return a + b; }
static inline scalar sc_sub_in(scalar a, scalar b) { return a - b; }
static inline int sc_between(scalar x, scalar lo, scalar hi) { return x >= lo && x <= hi; }

static inline scalar sc_from_q16(q16 a) { return (scalar)a / (scalar)65536; }
/* Saturating, like the Q16.16 arithmetic (and a cast out of range is UB). */
static inline q16 sc_to_q16(scalar a)
{
    scalar r = a * (scalar)65536;
    if (!(r < (scalar)2147483647.0)) return r > 0 ? Q16_MAX : (r < 0 ? Q16_MIN : 0);
    if (r < (scalar)-2147483647.0) return Q16_MIN;
    return (q16)r;
}
static inline int32_t sc_floor(scalar a)
{
    int32_t i = (int32_t)a;
    return (scalar)i > a ? i - 1 : i;
}
static inline uint32_t sc_bits(scalar a)
{
    union { scalar s; uint32_t w[sizeof(scalar) / 4]; } u;
    uint32_t h = 0;
    unsigned k;
    u.s = a;
    for (k = 0; k < sizeof(scalar) / 4; k++) h ^= u.w[k] * (2u * k + 1u);
    return h;
}

#else
#error "SCALAR must be SCALAR_Q16, SCALAR_FLOAT or SCALAR_DOUBLE"
#endif

/* The sine table is Q16.16 for every scalar, so all three builds feed the
 * same angles into the physics and differ only in their arithmetic. */
static inline scalar sc_sin(uint32_t angle) { return sc_from_q16(q16_sin(angle)); }
static inline scalar sc_cos(uint32_t angle) { return sc_from_q16(q16_cos(angle)); }

static inline Q16_INLINE scalar sc_min(scalar a, scalar b) { return a < b ? a : b; }
static inline Q16_INLINE scalar sc_max(scalar a, scalar b) { return a > b ? a : b; }
/* a held within [lo, hi] (lo <= hi). */
static inline Q16_INLINE scalar sc_clamp(scalar a, scalar lo, scalar hi) { return sc_max(lo, sc_min(hi, a)); }

typedef struct { scalar x, y; } vec2;

static inline Q16_INLINE vec2 v2(scalar x, scalar y) { vec2 v = { x, y }; return v; }
static inline Q16_INLINE vec2 v2_add(vec2 a, vec2 b) { return v2(sc_add(a.x, b.x), sc_add(a.y, b.y)); }
static inline Q16_INLINE vec2 v2_sub(vec2 a, vec2 b) { return v2(sc_sub(a.x, b.x), sc_sub(a.y, b.y)); }
static inline scalar v2_len(vec2 a) { return sc_hypot(a.x, a.y); }

#endif
