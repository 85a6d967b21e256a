/* sqrtf.c: a correctly rounded single-precision square root in integer
 * arithmetic, for the soft-float benchmark build on the M0 (no libm here).
 * The Q16.16 images never reference it, and --gc-sections drops it. */
#include <stdint.h>

float sqrtf(float x);

float sqrtf(float x)
{
    union { float f; uint32_t u; } v = { x };
    uint32_t e = (v.u >> 23) & 0xFFu, m = v.u & 0x7FFFFFu;
    uint64_t n, r = 0, bit;
    if (v.u == 0 || v.u == 0x80000000u || e == 0xFFu) return (v.u >> 31) && v.u != 0x80000000u ? x - x : x;
    if (v.u >> 31) { v.u = 0x7FC00000u; return v.f; }   /* negative: NaN */
    if (e == 0) { while (!(m & 0x800000u)) { m <<= 1; e--; } e++; m &= 0x7FFFFFu; } /* subnormal */
    m |= 0x800000u;
    /* x = m 2^(e - 150) = n 2^k with n of 48 bits and k even, so that the
     * root of n has exactly the 24 bits of the result, rounded once. */
    {
        int32_t k = (int32_t)e - 150;
        int shift = k & 1 ? 23 : 24;
        n = (uint64_t)m << shift;
        k -= shift;
        for (bit = (uint64_t)1 << 62; bit > n; bit >>= 2) {}
        while (bit) {
            if (n >= r + bit) { n -= r + bit; r = (r >> 1) + bit; }
            else r >>= 1;
            bit >>= 2;
        }
        if (n > r) r++;                  /* round to nearest (ties cannot occur) */
        k /= 2;                          /* root = r 2^k */
        while (r >= (1u << 24)) { r >>= 1; k++; }
        v.u = ((uint32_t)(k + 150) << 23) | ((uint32_t)r & 0x7FFFFFu);
    }
    return v.f;
}
