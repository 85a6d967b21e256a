/* q16.c: the heavier Q16.16 operations: integer square roots, the sine table
 * (a quarter wave in Q14.18) and the CORDIC arctangent. Integer-only. */
#include "q16.h"
#include "rom.h"

uint32_t q16_isqrt32(uint32_t v)
{
    /* Digit-by-digit method, two bits of v per step: exact floor. */
    uint32_t root = 0, bit = UINT32_C(1) << 30;
    while (bit > v) bit >>= 2;
    while (bit) {
        if (v >= root + bit) {
            v -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return root;
}

uint32_t q16_isqrt64(uint64_t n)
{
    /* The same in 64 bits; what fits 32 bits takes the 32-bit steps,
     * which a 32-bit core does in a fraction of the time. */
    uint64_t root = 0, bit = (uint64_t)1 << 62;
    uint32_t hi = (uint32_t)(n >> 32);
    if (!hi) return q16_isqrt32((uint32_t)n);
    if (hi < UINT32_C(1) << 24) {
        /* Below 2^56, the root a digit at a time with its remainder,
         * n's bits two by two from the top: with r the root so far and e
         * = n's top bits - r^2, the next digit is 1 where 4e + the two
         * bits >= 4r + 1. Here r < 2^28 and e <= 2r, so all of it fits 32
         * bits (the 64-bit steps below cost a small core four times as
         * much). */
        uint32_t r = 0, e = 0, word = hi;
        int i;
        for (i = 0; i < 32; i++) {
            if (i == 16) word = (uint32_t)n;
            e = (e << 2) | (word >> 30);
            word <<= 2;
            r <<= 1;
            if (e >= 2 * r + 1) {
                e -= 2 * r + 1;
                r++;
            }
        }
        return r;
    }
    while (bit > n) bit >>= 2;
    while (bit) {
        if (n >= root + bit) {
            n -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return (uint32_t)root;
}

uint32_t q16_isqrt64_round(uint64_t n)
{
    uint64_t s = q16_isqrt64(n);
    /* (s + 1/2)^2 = s^2 + s + 1/4, so round up exactly when n - s^2 > s;
     * past 2^64 - 2^32 the answer 2^32 does not fit: stay at the largest. */
    return (uint32_t)(n - s * s > s && s < UINT32_MAX ? s + 1 : s);
}

static q16 sat_u32(uint32_t v) { return v > (uint32_t)INT32_MAX ? Q16_MAX : (q16)v; }

q16 q16_sqrt(q16 a)
{
    if (a <= 0) return 0;
    /* sqrt(a / 2^16) * 2^16 = sqrt(a * 2^16). */
    return sat_u32(q16_isqrt64_round((uint64_t)a << 16));
}

q16 q16_hypot(q16 dx, q16 dy)
{
    uint64_t ax = dx < 0 ? (uint64_t)0 - (uint64_t)(int64_t)dx : (uint64_t)dx;
    uint64_t ay = dy < 0 ? (uint64_t)0 - (uint64_t)(int64_t)dy : (uint64_t)dy;
    /* Each square is at most 2^62, so the sum fits 64 bits unsigned. */
    return sat_u32(q16_isqrt64_round(ax * ax + ay * ay));
}

/* ceil(2^32 / n), as 2^32 - 1 over n, plus one: the excess under 1. */
#define RECIP(n) (0xFFFFFFFFu / (n) + 1u)
const uint32_t q16_recip_count[17] = {
    0, 0, RECIP(2), RECIP(3), RECIP(4), RECIP(5), RECIP(6), RECIP(7), RECIP(8),
    RECIP(9), RECIP(10), RECIP(11), RECIP(12), RECIP(13), RECIP(14), RECIP(15), RECIP(16),
};
#undef RECIP

/* sin(i pi / 512) in Q14.18: two bits beyond Q16.16 so that the
 * interpolation rounds once, at the end. */
static const CORE_ROM int32_t sin_quarter[257] = {
    0, 1608, 3217, 4825, 6433, 8041, 9649, 11256,
    12863, 14469, 16075, 17680, 19285, 20888, 22491, 24093,
    25695, 27295, 28894, 30492, 32089, 33685, 35280, 36873,
    38465, 40055, 41644, 43231, 44817, 46401, 47983, 49563,
    51142, 52718, 54293, 55866, 57436, 59004, 60570, 62134,
    63696, 65255, 66812, 68366, 69917, 71466, 73012, 74556,
    76096, 77634, 79169, 80701, 82230, 83756, 85278, 86798,
    88314, 89826, 91336, 92842, 94344, 95843, 97339, 98830,
    100318, 101802, 103283, 104759, 106232, 107700, 109165, 110625,
    112081, 113533, 114981, 116424, 117863, 119297, 120727, 122153,
    123574, 124990, 126402, 127808, 129210, 130607, 132000, 133387,
    134769, 136146, 137518, 138885, 140246, 141603, 142954, 144299,
    145639, 146974, 148303, 149627, 150945, 152257, 153563, 154864,
    156159, 157448, 158731, 160008, 161279, 162544, 163803, 165056,
    166302, 167543, 168777, 170004, 171225, 172440, 173648, 174850,
    176045, 177234, 178415, 179591, 180759, 181920, 183075, 184223,
    185364, 186498, 187625, 188744, 189857, 190963, 192061, 193152,
    194236, 195312, 196382, 197443, 198498, 199545, 200584, 201616,
    202640, 203657, 204666, 205667, 206660, 207646, 208624, 209594,
    210556, 211510, 212456, 213395, 214325, 215247, 216161, 217067,
    217965, 218854, 219736, 220609, 221473, 222330, 223178, 224017,
    224848, 225671, 226485, 227291, 228088, 228877, 229657, 230428,
    231190, 231944, 232689, 233426, 234153, 234872, 235582, 236283,
    236975, 237659, 238333, 238998, 239655, 240302, 240940, 241569,
    242189, 242800, 243402, 243995, 244578, 245153, 245718, 246274,
    246820, 247357, 247885, 248404, 248913, 249413, 249903, 250385,
    250856, 251318, 251771, 252214, 252648, 253072, 253487, 253892,
    254288, 254674, 255050, 255417, 255774, 256122, 256460, 256788,
    257107, 257416, 257715, 258005, 258285, 258555, 258815, 259066,
    259307, 259538, 259759, 259971, 260173, 260365, 260547, 260719,
    260882, 261034, 261177, 261310, 261434, 261547, 261651, 261744,
    261828, 261902, 261966, 262021, 262065, 262100, 262124, 262139,
    262144,
};

q16 q16_sin(uint32_t angle)
{
    uint32_t a = angle & 0xFFFFu;
    uint32_t quadrant = a >> 14;      /* 16384 units per quarter turn */
    uint32_t t = a & 0x3FFFu;         /* position inside the quarter */
    uint32_t i, f;
    int32_t lo, hi, v;
    if (quadrant & 1u) t = 0x4000u - t; /* second and fourth: mirror */
    i = t >> 6;                       /* 256 table steps of 64 units */
    f = t & 63u;
    lo = sin_quarter[i];
    hi = sin_quarter[i < 256 ? i + 1 : 256];
    /* (hi - lo) * f fits: hi - lo < 1700 and f < 64; the result is >= 0 */
    v = (lo * 64 + (hi - lo) * (int32_t)f + 128) >> 8;
    return quadrant & 2u ? -v : v;
}

q16 q16_cos(uint32_t angle) { return q16_sin(angle + Q16_TURN / 4u); }

/* atan(2^-i) in 1/256 of a turn unit, for the CORDIC below. Whole units would
 * round each entry by up to half a unit, and those errors add up
 * differently on either side of a boundary between two rotation sequences:
 * the result stepped back by 4 units across |x| = |y|. */
#define CORDIC_STEPS 20
static const CORE_ROM int32_t cordic_atan[CORDIC_STEPS] = {
    2097152, 1238021, 654136, 332050, 166669, 83416, 41718, 20860, 10430, 5215,
    2608, 1304, 652, 326, 163, 81, 41, 20, 10, 5
};

/* Floor of x / 2^n for either sign, as q16_asr64 in 32 bits (one
 * arithmetic shift once compiled). */
static inline Q16_INLINE int32_t asr32(int32_t x, unsigned n)
{
    return x >= 0 ? x >> n : ~(~x >> n);
}

int32_t q16_atan2(q16 y, q16 x)
{
    /* CORDIC in vectoring mode: rotate (x, y) onto the x axis by shifts and
     * adds, summing the angles turned. A quarter turn first brings x >= 0.
     * In 32 bits, which a core without 64-bit arithmetic does in a tenth of
     * the time: the larger coordinate is scaled into [2^28, 2^29), so the
     * vector is shorter than 2^29 sqrt 2, and the rotations, which lengthen
     * it by at most their gain of 1.65, keep it below 2^31. Short vectors
     * are lengthened that far (exactly); only those past 8192 units lose
     * their lowest bits, at most 3, under 2^-28 of a radian. */
    uint32_t mx = x < 0 ? 0u - (uint32_t)x : (uint32_t)x;
    uint32_t my = y < 0 ? 0u - (uint32_t)y : (uint32_t)y;
    uint32_t m = mx | my; /* the larger's top bit */
    unsigned up = 0, down = 0;
    int32_t vx, vy, t, a = 0;
    int i;
    if (m == 0) return 0;
    while (m >= (UINT32_C(1) << 29)) { m >>= 1; down++; }
    if (m < (1u << 13)) { m <<= 16; up += 16; }
    if (m < (UINT32_C(1) << 21)) { m <<= 8; up += 8; }
    if (m < (UINT32_C(1) << 25)) { m <<= 4; up += 4; }
    if (m < (UINT32_C(1) << 27)) { m <<= 2; up += 2; }
    if (m < (UINT32_C(1) << 28)) up += 1;
    /* Shifted down by flooring, so that a tiny negative coordinate stays
     * negative (-1 is still -1) and the angle keeps its side of the axis. */
    vx = down ? asr32(x, down) : (int32_t)((uint32_t)x << up);
    vy = down ? asr32(y, down) : (int32_t)((uint32_t)y << up);
    if (vx < 0) {
        t = vx;
        if (vy >= 0) { vx = vy; vy = -t; a = INT32_C(16384) * 256; }   /* turn by -90 deg */
        else { vx = -vy; vy = t; a = -INT32_C(16384) * 256; }          /* turn by +90 deg */
    }
    for (i = 0; i < CORDIC_STEPS; i++) {
        int32_t dx = asr32(vy, (unsigned)i), dy = asr32(vx, (unsigned)i);
        if (vy > 0) { vx += dx; vy -= dy; a += cordic_atan[i]; }
        else { vx -= dx; vy += dy; a -= cordic_atan[i]; }
    }
    return asr32(a + 128, 8);   /* to whole units, rounded */
}
