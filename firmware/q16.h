/* q16.h: Q16.16 fixed point (16 integer bits, 16 fraction bits): the
 * arithmetic, square root, sine, cosine and atan2 (the PRNG is in rng.h).
 * Every operation is integer-only and free of signed-overflow UB. */
#ifndef BS_Q16_H
#define BS_Q16_H

#include <stdint.h>

typedef int32_t q16;

/* The small operations must inline even under -Os: called out of line they
 * cost more than they compute (a GCC attribute; every target uses GCC). */
#define Q16_INLINE __attribute__((always_inline))
/* And rare paths stay out of the loops they would crowd. */
#define Q16_NOINLINE __attribute__((noinline))

#define Q16_ONE  ((q16)0x10000)
#define Q16_HALF ((q16)0x8000)
#define Q16_MAX  ((q16)INT32_MAX)
#define Q16_MIN  ((q16)INT32_MIN)

/* Compile-time constant from a decimal literal written as whole part and four
 * fraction digits: Q16_DEC(0, 9900) is 0.99, Q16_DEC(-1, 5000) is -1.5.
 * Rounds to nearest; integer arithmetic only, so no float reaches the image. */
#define Q16_DEC(whole, frac4)                                                  \
    ((q16)((whole) < 0                                                         \
               ? -((int32_t)(-(whole)) * 65536 + ((frac4) * 65536 + 5000) / 10000) \
               : ((int32_t)(whole) * 65536 + ((frac4) * 65536 + 5000) / 10000)))

/* n / d rounded to nearest, for small positive compile-time ratios. */
#define Q16_RATIO(n, d) ((q16)(((int64_t)(n) * 65536 + (d) / 2) / (d)))

/* Floor of x / 2^n for any sign, without relying on how >> treats negatives
 * (implementation-defined): complementing makes the operand non-negative. */
static inline int64_t q16_asr64(int64_t x, unsigned n)
{
    return x >= 0 ? x >> n : ~(~x >> n);
}

static inline q16 q16_sat(int64_t x)
{
    if (x > INT32_MAX) return Q16_MAX;
    if (x < INT32_MIN) return Q16_MIN;
    return (q16)x;
}

static inline q16 q16_from_int(int32_t i) { return q16_sat((int64_t)i * 65536); }

/* Floor to an integer: -0.5 becomes -1, as pixel mapping needs. */
static inline int32_t q16_floor(q16 a) { return (int32_t)q16_asr64(a, 16); }

/* Sums in 32 bits (a 64-bit sum is a library call's worth of work on an
 * M0): wrap in unsigned arithmetic, then saturate if the signs say it
 * overflowed: a and b alike and the result different. */
static inline Q16_INLINE q16 q16_add(q16 a, q16 b)
{
    uint32_t s = (uint32_t)a + (uint32_t)b;
    if (((uint32_t)a ^ s) & ((uint32_t)b ^ s) & 0x80000000u) return a < 0 ? Q16_MIN : Q16_MAX;
    return (q16)s;
}

static inline Q16_INLINE q16 q16_sub(q16 a, q16 b)
{
    uint32_t s = (uint32_t)a - (uint32_t)b;
    if (((uint32_t)a ^ (uint32_t)b) & ((uint32_t)a ^ s) & 0x80000000u) return a < 0 ? Q16_MIN : Q16_MAX;
    return (q16)s;
}
static inline Q16_INLINE q16 q16_neg(q16 a) { return a == Q16_MIN ? Q16_MAX : -a; }
static inline Q16_INLINE q16 q16_abs(q16 a) { return a < 0 ? q16_neg(a) : a; }

/* Product rounded to nearest (halves up), saturated. Error <= 0.5 LSB. */
static inline q16 q16_mul(q16 a, q16 b)
{
    return q16_sat(q16_asr64((int64_t)a * b + 0x8000, 16));
}

/* q16_mul's product, bit for bit, in 32-bit products for world-sized
 * operands (a spin in radians per frame, a scale, 1/256, an arm in
 * 256-unit steps); otherwise q16_mul itself. A core without a long
 * multiply pays a library call and a 64-bit shift for the general one.
 * With a = ah 2^16 + al and 0 <= al < 2^16:
 *  - |b| < 1/2: (a b + 2^15) / 2^16 = ah b + (al b + 2^15) / 2^16, the
 *    first whole, so flooring the sum floors the second alone; |ah b| <
 *    2^30 and |al b| + 2^15 < 2^31, for any a;
 *  - |b| < 2 and |a| < 8192 units, with b = bh 2^16 + bl likewise:
 *    a bh + ah bl + (al bl + 2^15) / 2^16, where |a bh| <= 2^30, |ah bl| <
 *    2^29 and the last, unsigned, < 2^16.
 * Either way the product is under 2^30: no saturation. */
static inline Q16_INLINE q16 q16_mul_small(q16 a, q16 b)
{
    int32_t ah = a >= 0 ? a >> 16 : ~(~a >> 16), bh, l;
    uint32_t al = (uint32_t)a & 0xFFFFu, bl;
    if (b > -Q16_HALF && b < Q16_HALF) {
        l = (int32_t)al * b + 0x8000;
        return ah * b + (l >= 0 ? l >> 16 : ~(~l >> 16));
    }
    if ((uint32_t)a + 0x20000000u >= 0x40000000u || (uint32_t)b + 0x20000u >= 0x40000u) return q16_mul(a, b);
    bh = b >= 0 ? b >> 16 : ~(~b >> 16);
    bl = (uint32_t)b & 0xFFFFu;
    return a * bh + ah * (int32_t)bl + (int32_t)((al * bl + 0x8000u) >> 16);
}

/* Product rounded towards zero: |result| <= |exact|, so repeated damping by a
 * factor below one always reaches exactly zero (no creep at rest). */
static inline q16 q16_mul_trunc(q16 a, q16 b)
{
    int64_t p = (int64_t)a * b;
    return q16_sat(p >= 0 ? p >> 16 : -((-p) >> 16));
}

/* The same for a factor 0 <= m <= 1 (m <= 2^16 LSB), in 32-bit products,
 * as a core without a long multiply wants: |a| = h 2^16 + l, and
 * |a| m / 2^16 = h m + l m / 2^16, where h m <= 2^31 and l m < 2^32. */
static inline Q16_INLINE q16 q16_mul_trunc_frac(q16 a, uint32_t m)
{
    uint32_t mag = a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
    uint32_t p = (mag >> 16) * m + (((mag & 0xFFFFu) * m) >> 16);
    return a < 0 ? (q16)(0u - p) : (q16)p;
}

static inline uint64_t q16_mag(int64_t x)
{
    return x < 0 ? (uint64_t)0 - (uint64_t)x : (uint64_t)x;
}

/* Quotient of magnitudes, given the sign, rounded to nearest (error at most
 * 0.5 LSB) and saturated to Q16.16. A zero denominator saturates to the
 * sign (0 / 0 is 0). */
static inline q16 q16_quot(uint64_t num, uint64_t den, int neg)
{
    uint64_t q;
    if (den == 0) return num == 0 ? 0 : (neg ? Q16_MIN : Q16_MAX);
    q = (num + den / 2) / den;
    if (neg) return q > (uint64_t)INT32_MAX + 1 ? Q16_MIN : (q16)(0 - (int64_t)q);
    return q > (uint64_t)INT32_MAX ? Q16_MAX : (q16)q;
}

/* Quotient rounded to nearest (halves away from zero), saturated. Division by
 * zero saturates to the sign of a. */
static inline q16 q16_div(q16 a, q16 b)
{
    return q16_quot(q16_mag(a) << 16, q16_mag(b), (a < 0) != (b < 0) && a != 0);
}

/* ceil(2^32 / n) for n = 2..16, the counts of a body's points (q16.c). */
extern const uint32_t q16_recip_count[17];

/* a / n for a whole n >= 1, as q16_div(a, q16_from_int(n)) gives it, bit
 * for bit, without its 64-bit division (a library call of some 400
 * instructions on the M0): |a| times ceil(2^32 / n), high word, from
 * 16-bit halves, is the quotient or one more, as |a| <= 2^31 makes the
 * reciprocal's excess worth under 1/2; the remainder says which, and
 * rounds. For n up to 16 the reciprocal is a table's, for a constant n
 * the compiler's; otherwise one 32-bit division finds it. */
static inline Q16_INLINE q16 q16_div_count(q16 a, uint32_t n)
{
    uint32_t m = a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
    uint32_t inv, mid, q, r;
    if (n <= 1) return a;
    inv = n <= 16 ? q16_recip_count[n] : 0xFFFFFFFFu / n + 1u;
    /* m < 2^31 + 1, so (m >> 16) * (inv & 0xFFFF) + 0xFFFF and
     * (m & 0xFFFF) * (inv >> 16) + 0xFFFF stay below 2^32 */
    mid = (m >> 16) * (inv & 0xFFFFu) + (((m & 0xFFFFu) * (inv & 0xFFFFu)) >> 16);
    q = (m >> 16) * (inv >> 16) + (mid >> 16) + (((m & 0xFFFFu) * (inv >> 16) + (mid & 0xFFFFu)) >> 16);
    if (q * n > m) q--;
    r = m - q * n;
    q += 2u * r >= n; /* halves away from zero, as q16_div */
    return a < 0 ? -(q16)q : (q16)q;
}

/* a / b for a fraction, 0 <= a / b <= 1 and |b| < 2^22 (a step's share
 * of a motion under 64 units: the time of impact), as q16_div gives it,
 * bit for bit, by 16 steps of long division in 32 bits instead of its
 * 64-bit division; q16_div itself otherwise. */
static inline Q16_INLINE q16 q16_div_frac(q16 a, q16 b)
{
    uint32_t m = a < 0 ? 0u - (uint32_t)a : (uint32_t)a, d = b < 0 ? 0u - (uint32_t)b : (uint32_t)b, q, r;
    int i;
    if (d == 0 || d >= (UINT32_C(1) << 22) || m > d || (a < 0) != (b < 0)) return q16_div(a, b);
    q = m == d;
    r = m - (q ? d : 0u);
    for (i = 0; i < 16; i++) { /* r < d < 2^22: 2 r fits */
        r <<= 1;
        q <<= 1;
        if (r >= d) {
            r -= d;
            q |= 1u;
        }
    }
    return (q16)(q + (r >= d - d / 2)); /* halves away from zero, as q16_div */
}

/* a * b / c with a 64-bit intermediate: one rounding instead of two. Same
 * rounding and saturation as q16_div. */
static inline q16 q16_muldiv(q16 a, q16 b, q16 c)
{
    int64_t p = (int64_t)a * b;
    return q16_quot(q16_mag(p), q16_mag(c), (p < 0) != (c < 0) && p != 0);
}

/* x / 2^n rounded to nearest (halves up), for x + 2^(n-1) within int32_t:
 * floor by complementing, which GCC compiles to one arithmetic shift. */
static inline Q16_INLINE int32_t q16_shift_round(int32_t x, unsigned n)
{
    int32_t y = (int32_t)((uint32_t)x + (UINT32_C(1) << (n - 1)));
    return y >= 0 ? y >> n : ~(~y >> n);
}

/* v * m / 2^16, rounded, for Q16 v (|v| < 2048 units) and unsigned m below
 * 2^16 in 32-bit products: v is split into its high and low 16 bits so
 * that each product fits. */
static inline Q16_INLINE int32_t q16_split_mul_u(int32_t v, uint32_t m)
{
    int32_t lo = (int32_t)((uint32_t)v & 0xFFFFu);
    int32_t hi = (v - lo) / 65536; /* exact: v - lo is a multiple of 2^16 */
    return hi * (int32_t)m + (int32_t)(((uint32_t)lo * m + 0x8000u) >> 16);
}

/* Heavy operations, in q16.c. */

/* floor(sqrt(v)) of a 32-bit integer; floor(sqrt(n)) and the correctly
 * rounded sqrt of a 64-bit one. */
uint32_t q16_isqrt32(uint32_t v);
uint32_t q16_isqrt64(uint64_t n);
uint32_t q16_isqrt64_round(uint64_t n);

/* Square root, correctly rounded (error <= 0.5 LSB); negative input gives 0. */
q16 q16_sqrt(q16 a);

/* Length of (dx, dy), correctly rounded. The squares are summed in 64 bits
 * (Q32.32), so any pair of Q16.16 values works: a 1280-unit diagonal squares
 * to 1.6 million, far past Q16.16's 32767. Saturates at Q16_MAX. */
q16 q16_hypot(q16 dx, q16 dy);

/* Angles are binary: 65536 units per full turn, so they wrap for free.
 * Quarter-wave table of 257 entries in Q14.18 with linear interpolation;
 * the error, measured against double over every angle, is under 1 LSB
 * (0.91 measured: tests/unit/test_q16.c). */
#define Q16_TURN 65536u
q16 q16_sin(uint32_t angle);
q16 q16_cos(uint32_t angle);
/* Angle of (x, y) from the x axis in turn units, -32768..32768, monotonic
 * around the circle (CORDIC, 20 steps summed in 1/256 units: within 0.56
 * units of the exact value, 0.5 of it the final rounding, 0.02 the last
 * step's reach, 0.04 the table's rounding; tests/unit/test_q16.c). All in 32-bit
 * arithmetic, which a Cortex-M0 does in single instructions. */
int32_t q16_atan2(q16 y, q16 x);
/* Turn units to radians: 2 pi / 65536 per unit, so a * 2 pi in Q16.16, with
 * 2 pi held in Q8.24 (105414358). Domain: |a| up to 2 turns (131072 units),
 * where it is within 0.51 LSB (tests/unit/test_q16.c). The constant is 0.93
 * above 2 pi * 2^24, which adds 0.0036 LSB a turn: past about 2.9 turns
 * the bound fails. Its callers pass at most half a turn (ragdoll.c). */
static inline q16 q16_turn_to_rad(int32_t a)
{
    /* Within half a turn, as the AI's angles are, the same bits from 32-bit
     * products: 105414358 = 1608 * 2^16 + 32470, |a| * 32470 + 2^23 < 2^31,
     * and the whole part a * 1608 * 2^16 floors away exactly. */
    if (a <= 32768 && a >= -32768) {
        int32_t lo = a * 32470 + (INT32_C(1) << 23), t;
        t = a * 1608 + (lo >= 0 ? lo >> 16 : ~(~lo >> 16));
        return t >= 0 ? t >> 8 : ~(~t >> 8);
    }
    return q16_sat(q16_asr64((int64_t)a * 105414358 + (INT32_C(1) << 23), 24));
}

#endif
