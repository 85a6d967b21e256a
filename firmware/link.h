/* link.h: the fast link solve, in each scalar: the correction of a link
 * near its rest length from products alone, and the reciprocal it keeps. */
#ifndef BS_LINK_H
#define BS_LINK_H

#include "scalar.h"

#if SCALAR == SCALAR_Q16

/* The fast link solve (world/passes.c) in 32-bit multiplies only, for cores whose
 * 64-bit arithmetic is a library call (Cortex-M0: no long multiply, no
 * divide). A link keeps 2^20 / d, its rest length's reciprocal in Q20,
 * rounded (to 13 bits on a 150-unit link: its sticks settle within
 * 0.007% of their length); 0 (links under 16 units) means "always solve
 * exactly". */
typedef uint32_t link_inv;
static inline link_inv link_inv_of(scalar d)
{
    return d >= SC_INT(16) ? (uint32_t)((((uint64_t)1 << 36) + (uint64_t)d / 2) / (uint64_t)d) : 0;
}

/* The fast link solve, first order (world/passes.c): k = r e / 4 with
 * e = |v|^2 / d^2 - 1, from u = v / d in Q20, rounded to Q14 for the
 * squares so that each fits 32 bits (to 1e-4 in e). Declines |e| > 1/2
 * (a link 29% short or 22% long), and links under 16 or over 512 units. */
#define LINK_INV_MIN 2048u /* 2^20 / 512 */
static inline Q16_INLINE int link_fast(scalar vx, scalar vy, link_inv inv, scalar r, scalar *kx, scalar *ky)
{
    int32_t ux, uy, e, k;
    if (inv < LINK_INV_MIN || r >= SC_RATIO(3, 2)) return 0; /* over-relaxed past 3/2: the exact solve */
    ux = q16_split_mul_u(vx, inv); /* v / d in Q20 */
    uy = q16_split_mul_u(vy, inv);
    if (ux < 0) ux = -ux;
    if (uy < 0) uy = -uy;
    if (ux >= INT32_C(2) << 20 || uy >= INT32_C(2) << 20) return 0;
    ux = (ux + 32) >> 6; /* Q14, below 2^15 */
    uy = (uy + 32) >> 6;
    e = (int32_t)((uint32_t)ux * (uint32_t)ux + (uint32_t)uy * (uint32_t)uy - (UINT32_C(1) << 28)); /* Q28 */
    /* |e| < 1/2, short of it by enough that e in Q15 stays below 2^14 and
     * its product with r < 3/2 fits (the stress test found e = 1/2 overflowing). */
    if (e >= (INT32_C(1) << 27) - (1 << 11) || e <= -((INT32_C(1) << 27) - (1 << 11))) return 0;
    k = q16_shift_round(q16_shift_round(e, 13) * r, 17); /* r e / 4, Q16 */
    /* |v| < 1.23 d < 630 units and |k| < 3/16: v in Q8 times k fits. */
    *kx = q16_shift_round(q16_shift_round(vx, 8) * k, 8);
    *ky = q16_shift_round(q16_shift_round(vy, 8) * k, 8);
    return 1;
}

#else

typedef scalar link_inv; /* 1 / d */
static inline link_inv link_inv_of(scalar d) { return d >= 16 ? 1 / d : 0; }

/* The fast link solve, the same steps as the Q16.16 one in floating point. */
static inline Q16_INLINE int link_fast(scalar vx, scalar vy, link_inv inv, scalar r, scalar *kx, scalar *ky)
{
    scalar ux = vx * inv, uy = vy * inv, e, k;
    if (inv < (scalar)1 / 512 || ux >= 2 || ux <= -2 || uy >= 2 || uy <= -2) return 0;
    e = ux * ux + uy * uy - 1;
    if (e > (scalar)0.5 || e < (scalar)-0.5) return 0;
    k = r * e / 4;
    *kx = vx * k;
    *ky = vy * k;
    return 1;
}

#endif

#endif
