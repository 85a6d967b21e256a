/* rng.h: the core's pseudo-random numbers, deterministic on every platform
 * (the same seed and buttons give the same run everywhere). */
#ifndef BS_RNG_H
#define BS_RNG_H

#include <stdint.h>

/* xorshift32 (Marsaglia 2003): deterministic on every platform. */
typedef struct { uint32_t s; } rng_state;

/* Seeds 1, 2, 3 differ in few bits, and xorshift's first outputs would show
 * it: a multiply-xorshift finaliser spreads every bit of the seed first. */
static inline void rng_seed(rng_state *r, uint32_t seed)
{
    uint32_t x = seed + 0x9E3779B9u;
    x = (x ^ (x >> 16)) * 0x7FEB352Du;
    x = (x ^ (x >> 15)) * 0x846CA68Bu;
    x ^= x >> 16;
    r->s = x ? x : 0x9E3779B9u; /* zero is xorshift's one fixed point */
}

static inline uint32_t rng_next(rng_state *r)
{
    uint32_t x = r->s;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    r->s = x;
    return x;
}

/* Uniform integer in [lo, hi] (lo <= hi) by multiply-high, no modulo bias to
 * speak of. Unsigned arithmetic: any span, even the full 32 bits, is safe. */
static inline int32_t rng_range(rng_state *r, int32_t lo, int32_t hi)
{
    uint32_t span = (uint32_t)hi - (uint32_t)lo + 1u; /* 0 means 2^32 */
    uint32_t x = rng_next(r);
    uint32_t off = span ? (uint32_t)(((uint64_t)x * span) >> 32) : x;
    return (int32_t)((int64_t)lo + (int64_t)off);
}

#endif
