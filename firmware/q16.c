/* q16.c: the heavier Q16.16 operations: integer square roots and the sine
 * table. Integer-only; the table was computed as round(sin(i*pi/512)*65536). */
#include "q16.h"

uint32_t q16_isqrt64(uint64_t n)
{
    /* Digit-by-digit method, two bits of n per step: exact floor. */
    uint64_t root = 0, bit = (uint64_t)1 << 62;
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
    /* (s + 1/2)^2 = s^2 + s + 1/4, so round up exactly when n - s^2 > s. */
    return (uint32_t)(n - s * s > s ? s + 1 : s);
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

static const int32_t sin_quarter[257] = {
    0, 402, 804, 1206, 1608, 2010, 2412, 2814,
    3216, 3617, 4019, 4420, 4821, 5222, 5623, 6023,
    6424, 6824, 7224, 7623, 8022, 8421, 8820, 9218,
    9616, 10014, 10411, 10808, 11204, 11600, 11996, 12391,
    12785, 13180, 13573, 13966, 14359, 14751, 15143, 15534,
    15924, 16314, 16703, 17091, 17479, 17867, 18253, 18639,
    19024, 19409, 19792, 20175, 20557, 20939, 21320, 21699,
    22078, 22457, 22834, 23210, 23586, 23961, 24335, 24708,
    25080, 25451, 25821, 26190, 26558, 26925, 27291, 27656,
    28020, 28383, 28745, 29106, 29466, 29824, 30182, 30538,
    30893, 31248, 31600, 31952, 32303, 32652, 33000, 33347,
    33692, 34037, 34380, 34721, 35062, 35401, 35738, 36075,
    36410, 36744, 37076, 37407, 37736, 38064, 38391, 38716,
    39040, 39362, 39683, 40002, 40320, 40636, 40951, 41264,
    41576, 41886, 42194, 42501, 42806, 43110, 43412, 43713,
    44011, 44308, 44604, 44898, 45190, 45480, 45769, 46056,
    46341, 46624, 46906, 47186, 47464, 47741, 48015, 48288,
    48559, 48828, 49095, 49361, 49624, 49886, 50146, 50404,
    50660, 50914, 51166, 51417, 51665, 51911, 52156, 52398,
    52639, 52878, 53114, 53349, 53581, 53812, 54040, 54267,
    54491, 54714, 54934, 55152, 55368, 55582, 55794, 56004,
    56212, 56418, 56621, 56823, 57022, 57219, 57414, 57607,
    57798, 57986, 58172, 58356, 58538, 58718, 58896, 59071,
    59244, 59415, 59583, 59750, 59914, 60075, 60235, 60392,
    60547, 60700, 60851, 60999, 61145, 61288, 61429, 61568,
    61705, 61839, 61971, 62101, 62228, 62353, 62476, 62596,
    62714, 62830, 62943, 63054, 63162, 63268, 63372, 63473,
    63572, 63668, 63763, 63854, 63944, 64031, 64115, 64197,
    64277, 64354, 64429, 64501, 64571, 64639, 64704, 64766,
    64827, 64884, 64940, 64993, 65043, 65091, 65137, 65180,
    65220, 65259, 65294, 65328, 65358, 65387, 65413, 65436,
    65457, 65476, 65492, 65505, 65516, 65525, 65531, 65535,
    65536,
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
    v = lo + (int32_t)(((hi - lo) * (int32_t)f + 32) >> 6);
    return quadrant & 2u ? -v : v;
}

q16 q16_cos(uint32_t angle) { return q16_sin(angle + Q16_TURN / 4u); }

/* atan(2^-i) in turn units, for the CORDIC below. */
static const int32_t cordic_atan[15] = {
    8192, 4836, 2555, 1297, 651, 326, 163, 81, 41, 20, 10, 5, 3, 1, 1
};

int32_t q16_atan2(q16 y, q16 x)
{
    /* CORDIC in vectoring mode: rotate (x, y) onto the x axis by shifts and
     * adds, summing the angles turned. A quarter turn first brings x >= 0. */
    int64_t vx = x, vy = y, t;
    int32_t a = 0;
    int i;
    if (x == 0 && y == 0) return 0;
    /* Short vectors lose their angle to the shifts: lengthen them first. */
    while (vx < ((int64_t)1 << 30) && vx > -((int64_t)1 << 30) &&
           vy < ((int64_t)1 << 30) && vy > -((int64_t)1 << 30)) {
        vx *= 2;
        vy *= 2;
    }
    if (vx < 0) {
        t = vx;
        if (vy >= 0) { vx = vy; vy = -t; a = 16384; }   /* turn by -90 deg */
        else { vx = -vy; vy = t; a = -16384; }          /* turn by +90 deg */
    }
    for (i = 0; i < 15; i++) {
        int64_t dx = q16_asr64(vy, (unsigned)i), dy = q16_asr64(vx, (unsigned)i);
        if (vy > 0) { vx += dx; vy -= dy; a += cordic_atan[i]; }
        else { vx -= dx; vy += dy; a -= cordic_atan[i]; }
    }
    return a;
}
