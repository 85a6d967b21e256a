/* test_q16.c: checks every Q16.16 operation of firmware/q16.h against exact
 * integer (__int128) or double references over edges and >= 100,000 inputs. */
#define _POSIX_C_SOURCE 200809L
#include "test.h"
#include "../../firmware/q16.h"
#include "../../firmware/rng.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* The references need the exact product of two 64-bit-ish numbers and 4 * n
 * for n up to 2^64, which only 128-bit integers hold. */
__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

#define RANDOM_CASES 200000 /* random inputs per operation, beyond the edges */

static const double PI = 3.14159265358979323846;

/* ---- the test's own input generator (independent of rng) ---- */

/* splitmix64: a different generator from the code under test, so a flaw in
 * xorshift32 cannot hide a flaw in the inputs. */
static uint64_t mix_state = 0x243F6A8885A308D3u;
static uint64_t mix64(void)
{
    uint64_t z = (mix_state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

/* Uniform over all 2^32 words, log-uniform magnitudes (so 1e-5 and 1e4 are
 * both common), and world-scale values (|v| < 2048 units), in turn. */
static q16 random_q16(void)
{
    uint64_t r = mix64();
    switch (r % 3) {
    case 0:
        return (q16)(uint32_t)(r >> 32);
    case 1: {
        unsigned e = (unsigned)((r >> 8) % 31); /* magnitude in [2^e, 2^(e+1)) */
        int32_t m = (int32_t)((1u << e) | ((uint32_t)(r >> 32) & ((1u << e) - 1u)));
        return (r >> 16) & 1u ? -m : m;
    }
    default:
        return (q16)((int32_t)((r >> 32) % (2u * 2048u * 65536u)) - (int32_t)(2048u * 65536u));
    }
}

/* Edge values every binary operation is tried on in all pairs. */
static q16 edges[128];
static int nedges;

static void add_edge(int64_t v)
{
    if (v < INT32_MIN || v > INT32_MAX || nedges == (int)(sizeof edges / sizeof edges[0])) return;
    edges[nedges++] = (q16)v;
}

static void init_edges(void)
{
    int k;
    if (nedges) return;
    add_edge(0);
    add_edge(1);
    add_edge(-1);
    add_edge(0x8000);       /* 0.5 */
    add_edge(-0x8000);
    add_edge(0x7FFF);
    add_edge(0x8001);
    add_edge(0x10000);      /* 1 */
    add_edge(-0x10000);
    add_edge(0xFFFF);
    add_edge(0x10001);
    add_edge(INT32_MAX);
    add_edge(INT32_MAX - 1);
    add_edge(INT32_MIN);
    add_edge(INT32_MIN + 1);
    /* Where a product of equal operands starts to saturate: sqrt(2^47). */
    add_edge(11863283);
    add_edge(11863284);
    add_edge(-11863283);
    add_edge(-11863284);
    for (k = 1; k <= 30; k += 3) { /* powers of two and their neighbours */
        add_edge((int64_t)1 << k);
        add_edge(-((int64_t)1 << k));
        add_edge(((int64_t)1 << k) + 1);
        add_edge(-((int64_t)1 << k) - 1);
    }
}

/* ---- exact references ---- */

static int64_t sat64(i128 x)
{
    if (x > INT32_MAX) return INT32_MAX;
    if (x < INT32_MIN) return INT32_MIN;
    return (int64_t)x;
}

/* floor(n / d) for d > 0, from C's truncating division. */
static i128 floor_div(i128 n, i128 d)
{
    i128 q = n / d;
    if (n % d != 0 && n < 0) q--;
    return q;
}

/* n / d rounded to nearest, halves away from zero, d != 0. */
static i128 round_div_away(i128 n, i128 d)
{
    i128 q = n / d, r = n % d;
    i128 ar = r < 0 ? -r : r, ad = d < 0 ? -d : d;
    if (2 * ar >= ad) q += ((n < 0) != (d < 0)) ? -1 : 1;
    return q;
}

/* The rule for a zero denominator: the sign of the numerator, saturated. */
static int64_t div_by_zero(i128 n)
{
    return n > 0 ? INT32_MAX : n < 0 ? INT32_MIN : 0;
}

/* ---- q16_mul and q16_mul_trunc ---- */

static int mul_one(q16 a, q16 b, double *max_err)
{
    i128 p = (i128)a * b;
    int64_t want = sat64(floor_div(p + 32768, 65536)); /* round half up */
    q16 got = q16_mul(a, b);
    int bad = 0;
    CHECK_MSG(got == want, "q16_mul(%d, %d) = %d, want %lld", a, b, got, (long long)want);
    bad |= got != want;
    if (want > INT32_MIN && want < INT32_MAX) {
        /* Bound: error <= 0.5 LSB against the real product. a*b/65536 is
         * exact here except for a double rounding of at most 2^-7 LSB
         * (|a*b| < 2^62 leaves ~2^-7 of a 53-bit mantissa below the point). */
        double exact = (double)a * (double)b / 65536.0;
        double err = fabs((double)got - exact);
        if (err > *max_err) *max_err = err;
        CHECK_MSG(err <= 0.5 + 1.0 / 128, "q16_mul(%d, %d) error %.6f LSB", a, b, err);
    }
    return bad;
}

static void mul_rounds_half_up_and_saturates(void)
{
    double max_err = 0;
    int i, j, bad = 0;
    init_edges();
    for (i = 0; i < nedges; i++)
        for (j = 0; j < nedges; j++) bad += mul_one(edges[i], edges[j], &max_err);
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) bad += mul_one(random_q16(), random_q16(), &max_err);
    /* Known answers from first principles: 0.5 * 0.5 = 0.25; 1 LSB * 0.5 =
     * 0.5 LSB rounds up to 1; -1 LSB * 0.5 = -0.5 LSB rounds up to 0. */
    CHECK_EQ(q16_mul(Q16_HALF, Q16_HALF), 0x4000);
    CHECK_EQ(q16_mul(1, Q16_HALF), 1);
    CHECK_EQ(q16_mul(-1, Q16_HALF), 0);
    CHECK_EQ(q16_mul(Q16_MIN, Q16_MIN), Q16_MAX);
    CHECK_EQ(q16_mul(Q16_MIN, Q16_ONE), Q16_MIN);
    CHECK_EQ(q16_mul(Q16_MAX, -Q16_ONE), -Q16_MAX);
    CHECK_EQ(q16_mul(Q16_MAX, 2 * Q16_ONE), Q16_MAX);
    CHECK_EQ(q16_mul(Q16_MAX, -2 * Q16_ONE), Q16_MIN);
    fprintf(stderr, "    q16_mul: max |error| %.6f LSB (bound 0.5)\n", max_err);
}

static int mul_trunc_one(q16 a, q16 b)
{
    i128 p = (i128)a * b;
    i128 t = p / 65536; /* C division truncates towards zero */
    int64_t want = sat64(t);
    q16 got = q16_mul_trunc(a, b);
    CHECK_MSG(got == want, "q16_mul_trunc(%d, %d) = %d, want %lld", a, b, got, (long long)want);
    if (want > INT32_MIN && want < INT32_MAX) {
        /* Bounds: |result| <= |exact| and error < 1 LSB, checked exactly:
         * result * 65536 lies between 0 and p, within 65536 of p. */
        i128 r = (i128)got * 65536;
        CHECK_MSG(p >= 0 ? (r >= 0 && r <= p && p - r < 65536) : (r <= 0 && r >= p && r - p < 65536),
                  "q16_mul_trunc(%d, %d) = %d breaks |r| <= |exact| < |r| + 1", a, b, got);
    }
    return got != want;
}

static void mul_trunc_rounds_towards_zero(void)
{
    int i, j, bad = 0;
    q16 v;
    init_edges();
    for (i = 0; i < nedges; i++)
        for (j = 0; j < nedges; j++) bad += mul_trunc_one(edges[i], edges[j]);
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) bad += mul_trunc_one(random_q16(), random_q16());
    CHECK_EQ(q16_mul_trunc(-1, Q16_HALF), 0);
    CHECK_EQ(q16_mul_trunc(Q16_ONE - 1, Q16_ONE - 1), 0xFFFE); /* 0.99997^2 = 0.99994 */
    CHECK_EQ(q16_mul_trunc(Q16_MIN, Q16_MIN), Q16_MAX);
    CHECK_EQ(q16_mul_trunc(Q16_MIN, -Q16_ONE), Q16_MAX);
    /* The reason it exists: damping by 0.99 reaches exactly 0 from any start
     * (a round-to-nearest product sticks at small values instead). */
    v = -Q16_MAX;
    for (i = 0; i < 3000 && v != 0; i++) v = q16_mul_trunc(v, Q16_DEC(0, 9900));
    CHECK_EQ(v, 0);
}

/* ---- q16_div and q16_muldiv ---- */

static int div_one(q16 a, q16 b, double *max_err)
{
    i128 n = (i128)a * 65536;
    int64_t want = b == 0 ? div_by_zero(n) : sat64(round_div_away(n, b));
    q16 got = q16_div(a, b);
    CHECK_MSG(got == want, "q16_div(%d, %d) = %d, want %lld", a, b, got, (long long)want);
    if (b != 0 && want > INT32_MIN && want < INT32_MAX) {
        /* Bound: error <= 0.5 LSB, with slack for double's own rounding. */
        double err = fabs((double)got - (double)a * 65536.0 / (double)b);
        if (err > *max_err) *max_err = err;
        CHECK_MSG(err <= 0.5 + 1e-6, "q16_div(%d, %d) error %.6f LSB", a, b, err);
    }
    return got != want;
}

/* The 32-bit version for factors in [0, 1) gives the same bits as the
 * 64-bit one, for every a, at the edges and at random. */
static void mul_trunc_frac_matches_mul_trunc(void)
{
    static const uint32_t factors[] = { 0, 1, 0x7FFF, 0x8000, 64881 /* 0.99 */, 0xFFFE, 0xFFFF, 0x10000 };
    int i, j, bad = 0;
    init_edges();
    for (i = 0; i < nedges; i++)
        for (j = 0; j < (int)(sizeof factors / sizeof factors[0]); j++) {
            q16 a = edges[i], m = (q16)factors[j];
            bad += q16_mul_trunc_frac(a, (uint32_t)m) != q16_mul_trunc(a, m);
        }
    for (i = 0; i < RANDOM_CASES; i++) {
        q16 a = random_q16(), m = (q16)((uint32_t)random_q16() % 0x10001u);
        if (q16_mul_trunc_frac(a, (uint32_t)m) != q16_mul_trunc(a, m)) {
            if (bad++ < 5) TEST_FAIL("q16_mul_trunc_frac(%d, %d) = %d, q16_mul_trunc %d", a, m,
                                     q16_mul_trunc_frac(a, (uint32_t)m), q16_mul_trunc(a, m));
        }
    }
    CHECK_EQ(bad, 0);
}

/* The 32-bit product for |b| < 1/2 gives q16_mul's bits for every a, at
 * the edges and at random; at 1/2 and beyond it is q16_mul itself. */
static void mul_small_matches_mul(void)
{
    static const q16 factors[] = { 0, 1, -1, 4681 /* 1/14 */, 256, -256, 0x7FFF, -0x7FFF,
                                   0x8000, -0x8000, 0x10000, Q16_MAX, Q16_MIN };
    int i, j, bad = 0;
    init_edges();
    for (i = 0; i < nedges; i++)
        for (j = 0; j < (int)(sizeof factors / sizeof factors[0]); j++)
            bad += q16_mul_small(edges[i], factors[j]) != q16_mul(edges[i], factors[j]);
    for (i = 0; i < RANDOM_CASES; i++) {
        q16 a = random_q16(), b = random_q16();
        if (i & 1) b = (q16)((int32_t)((uint32_t)b % 0xFFFFu) - 0x7FFF); /* within +-1/2 */
        if (q16_mul_small(a, b) != q16_mul(a, b)) {
            if (bad++ < 5) TEST_FAIL("q16_mul_small(%d, %d) = %d, q16_mul %d", a, b, q16_mul_small(a, b),
                                     q16_mul(a, b));
        }
    }
    CHECK_EQ(bad, 0);
}

/* The division by a whole count gives q16_div's bits, for every a at the
 * edges and at random, for a body's counts (the table's), for 100 (a
 * constant) and for counts past the table. */
static void div_count_matches_div(void)
{
    static const uint32_t counts[] = { 1, 2, 3, 5, 7, 13, 14, 16, 17, 100, 255, 1000 };
    int i, j, bad = 0;
    init_edges();
    for (j = 0; j < (int)(sizeof counts / sizeof counts[0]); j++) {
        q16 n = q16_from_int((int32_t)counts[j]);
        for (i = 0; i < nedges; i++) bad += q16_div_count(edges[i], counts[j]) != q16_div(edges[i], n);
        for (i = 0; i < RANDOM_CASES / 4; i++) {
            q16 a = random_q16();
            if (q16_div_count(a, counts[j]) != q16_div(a, n)) {
                if (bad++ < 5) TEST_FAIL("q16_div_count(%d, %u) = %d, q16_div %d", a, (unsigned)counts[j],
                                         q16_div_count(a, counts[j]), q16_div(a, n));
            }
        }
    }
    /* and 100 as the compiler sees it, a constant */
    for (i = 0; i < RANDOM_CASES / 4; i++) {
        q16 a = random_q16();
        bad += q16_div_count(a, 100) != q16_div(a, q16_from_int(100));
    }
    CHECK_EQ(bad, 0);
}

/* The fraction's division gives q16_div's bits: for fractions of every
 * size of step up to its 2^22 LSB bound (halves and ones included), and
 * for what lies outside its domain (past the bound, above one, of mixed
 * signs, by zero), where it hands over to q16_div. */
static void div_frac_matches_div(void)
{
    static const q16 steps[] = { 1, 2, 3, 7, 255, 65535, 65536, 65537, 1 << 20, (1 << 22) - 1, 1 << 22, Q16_MAX };
    int i, j, bad = 0;
    for (j = 0; j < (int)(sizeof steps / sizeof steps[0]); j++) {
        q16 b = steps[j];
        q16 as[] = { 0, 1, b / 2, b / 2 + 1, b - 1, b, b < Q16_MAX ? b + 1 : b };
        for (i = 0; i < (int)(sizeof as / sizeof as[0]); i++) {
            bad += q16_div_frac(as[i], b) != q16_div(as[i], b);
            bad += q16_div_frac(-as[i], -b) != q16_div(-as[i], -b);
            bad += q16_div_frac(as[i], -b) != q16_div(as[i], -b);
        }
    }
    bad += q16_div_frac(0, 0) != q16_div(0, 0);
    bad += q16_div_frac(5, 0) != q16_div(5, 0);
    for (i = 0; i < RANDOM_CASES; i++) {
        q16 b = (q16)((uint32_t)random_q16() % (1u << 22)), a = b ? (q16)((uint32_t)random_q16() % ((uint32_t)b + 1u)) : 0;
        if (i & 1) {
            a = -a;
            b = -b;
        }
        if (q16_div_frac(a, b) != q16_div(a, b)) {
            if (bad++ < 5) TEST_FAIL("q16_div_frac(%d, %d) = %d, q16_div %d", a, b, q16_div_frac(a, b), q16_div(a, b));
        }
    }
    CHECK_EQ(bad, 0);
}

static void div_rounds_to_nearest_and_saturates(void)
{
    double max_err = 0;
    int i, j, bad = 0;
    init_edges();
    for (i = 0; i < nedges; i++)
        for (j = 0; j < nedges; j++) bad += div_one(edges[i], edges[j], &max_err);
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) bad += div_one(random_q16(), random_q16(), &max_err);
    /* First principles: 1/3, -1/3, halves away from zero (1 LSB / 2 is 0.5
     * LSB -> 1; -1 LSB / 2 -> -1), and division by zero takes a's sign. */
    CHECK_EQ(q16_div(Q16_ONE, 3 * Q16_ONE), 21845);
    CHECK_EQ(q16_div(-Q16_ONE, 3 * Q16_ONE), -21845);
    CHECK_EQ(q16_div(1, 2 * Q16_ONE), 1);
    CHECK_EQ(q16_div(-1, 2 * Q16_ONE), -1);
    CHECK_EQ(q16_div(1, -2 * Q16_ONE), -1);
    CHECK_EQ(q16_div(5 * Q16_ONE, 0), Q16_MAX);
    CHECK_EQ(q16_div(-5 * Q16_ONE, 0), Q16_MIN);
    CHECK_EQ(q16_div(1, 0), Q16_MAX);
    CHECK_EQ(q16_div(-1, 0), Q16_MIN);
    CHECK_EQ(q16_div(0, 0), 0);
    CHECK_EQ(q16_div(Q16_MIN, -Q16_ONE), Q16_MAX);
    CHECK_EQ(q16_div(Q16_MIN, Q16_ONE), Q16_MIN);
    CHECK_EQ(q16_div(Q16_MAX, Q16_HALF), Q16_MAX);
    fprintf(stderr, "    q16_div: max |error| %.6f LSB (bound 0.5)\n", max_err);
}

static int muldiv_one(q16 a, q16 b, q16 c)
{
    i128 n = (i128)a * b;
    int64_t want = c == 0 ? div_by_zero(n) : sat64(round_div_away(n, c));
    q16 got = q16_muldiv(a, b, c);
    CHECK_MSG(got == want, "q16_muldiv(%d, %d, %d) = %d, want %lld", a, b, c, got, (long long)want);
    return got != want;
}

static void muldiv_rounds_once(void)
{
    int i, j, k, bad = 0;
    init_edges();
    for (i = 0; i < nedges; i += 2)
        for (j = 0; j < nedges; j += 2)
            for (k = 0; k < nedges; k += 3) bad += muldiv_one(edges[i], edges[j], edges[k]);
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) bad += muldiv_one(random_q16(), random_q16(), random_q16());
    /* One rounding, not two: (1 LSB * 1 LSB) / 1 LSB is exactly 1 LSB, where
     * mul then div would give div(mul(1,1)=0, 1) = 0. */
    CHECK_EQ(q16_muldiv(1, 1, 1), 1);
    CHECK_EQ(q16_muldiv(3, 1, 2), 2);   /* 1.5 LSB, half away from zero */
    CHECK_EQ(q16_muldiv(-3, 1, 2), -2);
    CHECK_EQ(q16_muldiv(Q16_MAX, Q16_MAX, Q16_MAX), Q16_MAX);
    CHECK_EQ(q16_muldiv(Q16_MIN, Q16_MIN, Q16_MIN), Q16_MIN);
    CHECK_EQ(q16_muldiv(7, -3, 0), Q16_MIN);
    CHECK_EQ(q16_muldiv(-7, -3, 0), Q16_MAX);
    CHECK_EQ(q16_muldiv(0, -3, 0), 0);
}

/* ---- add, sub, neg, abs ---- */

static void add_sub_neg_abs_saturate(void)
{
    int i, j;
    init_edges();
    for (i = 0; i < nedges + RANDOM_CASES; i++) {
        q16 a = i < nedges ? edges[i] : random_q16();
        int64_t aa = a < 0 ? -(int64_t)a : a;
        for (j = 0; j < (i < nedges ? nedges : 1); j++) {
            q16 b = i < nedges ? edges[j] : random_q16();
            CHECK_MSG(q16_add(a, b) == sat64((i128)a + b), "q16_add(%d, %d) = %d", a, b, q16_add(a, b));
            CHECK_MSG(q16_sub(a, b) == sat64((i128)a - b), "q16_sub(%d, %d) = %d", a, b, q16_sub(a, b));
        }
        CHECK_MSG(q16_neg(a) == sat64(-(i128)a), "q16_neg(%d) = %d", a, q16_neg(a));
        CHECK_MSG(q16_abs(a) == sat64(aa), "q16_abs(%d) = %d", a, q16_abs(a));
    }
    CHECK_EQ(q16_neg(Q16_MIN), Q16_MAX);
    CHECK_EQ(q16_abs(Q16_MIN), Q16_MAX);
    CHECK_EQ(q16_add(Q16_MAX, 1), Q16_MAX);
    CHECK_EQ(q16_sub(Q16_MIN, 1), Q16_MIN);
    CHECK_EQ(q16_sub(0, Q16_MIN), Q16_MAX);
    CHECK_EQ(q16_add(Q16_MIN, -1), Q16_MIN);
}

/* ---- square roots ---- */

/* r is sqrt(n) correctly rounded iff (r - 1/2)^2 <= n <= (r + 1/2)^2, that
 * is (2r - 1)^2 <= 4n <= (2r + 1)^2 (never equal: 4n is even, (2r +- 1)^2
 * odd). Exact in 128 bits for any 64-bit n. */
static int is_rounded_sqrt(u128 n, u128 r)
{
    u128 lo = r == 0 ? 0 : (2 * r - 1) * (2 * r - 1);
    return lo <= 4 * n && 4 * n <= (2 * r + 1) * (2 * r + 1);
}

static int sqrt_one(q16 a)
{
    q16 got = q16_sqrt(a);
    int ok;
    if (a <= 0) {
        ok = got == 0;
        CHECK_MSG(ok, "q16_sqrt(%d) = %d, want 0", a, got);
    } else {
        ok = got >= 0 && is_rounded_sqrt((u128)a * 65536, (u128)got);
        CHECK_MSG(ok, "q16_sqrt(%d) = %d is not sqrt(%d * 65536) = %.4f rounded", a, got, a,
                  sqrt((double)a * 65536.0));
    }
    return !ok;
}

static void sqrt_is_correctly_rounded(void)
{
    int i, bad = 0;
    init_edges();
    for (i = 0; i < nedges; i++) bad += sqrt_one(edges[i]);
    for (i = 0; i <= 70000 && bad < 10; i++) bad += sqrt_one(i); /* every small value */
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) bad += sqrt_one(random_q16());
    CHECK_EQ(q16_sqrt(4 * Q16_ONE), 2 * Q16_ONE);
    CHECK_EQ(q16_sqrt(Q16_ONE), Q16_ONE);
    CHECK_EQ(q16_sqrt(Q16_ONE / 4), Q16_HALF);
    CHECK_EQ(q16_sqrt(1), 256); /* sqrt(2^-16) = 2^-8 */
    CHECK_EQ(q16_sqrt(-1), 0);
    CHECK_EQ(q16_sqrt(Q16_MIN), 0);
    /* sqrt(32767.99998) = 181.0193 units: 11863283.0 LSB */
    CHECK_NEAR(q16_sqrt(Q16_MAX), sqrt((double)Q16_MAX * 65536.0), 0.5);
}

/* Random 64-bit n: uniform, log-uniform, and perfect squares and their
 * neighbours (where floor and rounding change). */
static uint64_t random_u64(void)
{
    uint64_t r = mix64(), k;
    switch (r % 4) {
    case 0:
        return mix64();
    case 1:
        return mix64() >> ((r >> 8) % 64);
    default:
        k = mix64() >> ((r >> 8) % 32 + 32); /* k < 2^32, so k * k fits */
        return k * k + (uint64_t)((int)((r >> 16) % 3) - 1);
    }
}

static void isqrt64_is_exact_floor(void)
{
    static const uint64_t fixed[] = { 0, 1, 2, 3, 4, 5, 8, 9, 10, 15, 16, 17, 99, 100, 101,
                                      (uint64_t)1 << 62, ((uint64_t)1 << 62) - 1,
                                      ((uint64_t)1 << 62) + 1, (uint64_t)1 << 63,
                                      /* either side of the 32-bit digit loop's reach, 2^56 */
                                      ((uint64_t)1 << 32), ((uint64_t)1 << 56) - 1, (uint64_t)1 << 56,
                                      ((uint64_t)1 << 56) + 1, 0xFFFFFFE0000001u /* (2^28 - 1)^2 */,
                                      0xFFFFFFE0000000u, 0xFFFFFFE0000002u,
                                      0xFFFFFFFE00000001u /* (2^32 - 1)^2 */,
                                      0xFFFFFFFE00000000u, 0xFFFFFFFE00000002u,
                                      UINT64_MAX - 1, UINT64_MAX };
    int i, bad = 0;
    for (i = 0; i < (int)(sizeof fixed / sizeof fixed[0]) + RANDOM_CASES && bad < 10; i++) {
        uint64_t n = i < (int)(sizeof fixed / sizeof fixed[0]) ? fixed[i] : random_u64();
        u128 r = q16_isqrt64(n);
        /* floor: r^2 <= n < (r + 1)^2 */
        int ok = r * r <= n && (r + 1) * (r + 1) > n;
        CHECK_MSG(ok, "q16_isqrt64(%llu) = %llu is not the floor", (unsigned long long)n,
                  (unsigned long long)r);
        bad += !ok;
    }
    CHECK_EQ(q16_isqrt64(UINT64_MAX), 0xFFFFFFFFu);
    CHECK_EQ(q16_isqrt64(0xFFFFFFFE00000001u), 0xFFFFFFFFu);
    CHECK_EQ(q16_isqrt64(0xFFFFFFFE00000000u), 0xFFFFFFFEu);
}

static void isqrt64_round_is_correctly_rounded(void)
{
    /* Above this the rounded root is 2^32, which uint32_t cannot hold; those
     * inputs have their own case below. */
    const uint64_t top = 0xFFFFFFFF00000000u; /* (2^32 - 1)^2 + (2^32 - 1) */
    static const uint64_t fixed[] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 13, 0xFFFFFFFE00000001u,
                                      0xFFFFFFFF00000000u, (uint64_t)1 << 63 };
    int i, bad = 0;
    for (i = 0; i < (int)(sizeof fixed / sizeof fixed[0]) + RANDOM_CASES && bad < 10; i++) {
        uint64_t n = i < (int)(sizeof fixed / sizeof fixed[0]) ? fixed[i] : random_u64();
        uint32_t r;
        int ok;
        if (n > top) continue;
        r = q16_isqrt64_round(n);
        ok = is_rounded_sqrt(n, r);
        CHECK_MSG(ok, "q16_isqrt64_round(%llu) = %u is not correctly rounded", (unsigned long long)n, r);
        bad += !ok;
    }
    CHECK_EQ(q16_isqrt64_round(2), 1);  /* 1.414 */
    CHECK_EQ(q16_isqrt64_round(3), 2);  /* 1.732 */
    CHECK_EQ(q16_isqrt64_round(6), 2);  /* 2.449 */
    CHECK_EQ(q16_isqrt64_round(7), 3);  /* 2.646 */
}

static void isqrt64_round_saturates_at_the_top(void)
{
    /* For n > (2^32 - 1)^2 + (2^32 - 1), sqrt(n) rounds to 2^32, one past
     * uint32_t. The nearest value the type can return is UINT32_MAX (error
     * < 1); wrapping to 0 would be off by 4 billion. */
    static const uint64_t n[] = { 0xFFFFFFFF00000001u, 0xFFFFFFFF80000000u, UINT64_MAX - 1, UINT64_MAX };
    size_t i;
    for (i = 0; i < sizeof n / sizeof n[0]; i++)
        CHECK_MSG(q16_isqrt64_round(n[i]) == UINT32_MAX, "q16_isqrt64_round(%llu) = %u, want %u (sqrt = %.3f)",
                  (unsigned long long)n[i], q16_isqrt64_round(n[i]), UINT32_MAX, sqrt((double)n[i]));
}

/* ---- hypot ---- */

static int hypot_one(q16 dx, q16 dy, double *max_err)
{
    u128 s = (u128)((i128)dx * dx) + (u128)((i128)dy * dy); /* Q32.32, exact */
    q16 got = q16_hypot(dx, dy);
    double d = hypot((double)dx, (double)dy);
    int ok;
    if (d >= (double)INT32_MAX + 0.5) {
        ok = got == Q16_MAX; /* saturates */
    } else {
        double err = fabs((double)got - d);
        if (err > *max_err) *max_err = err;
        /* Exactly: got is sqrt(dx^2 + dy^2) rounded; and against double
         * within 0.5 LSB plus 1e-6 LSB for hypot()'s own rounding. */
        ok = got >= 0 && is_rounded_sqrt(s, (u128)got) && err <= 0.5 + 1e-6;
    }
    CHECK_MSG(ok, "q16_hypot(%d, %d) = %d, want %.4f rounded", dx, dy, got, d);
    return !ok;
}

static void hypot_is_correctly_rounded(void)
{
    const int32_t W = 1024 * 65536, H = 768 * 65536; /* the window, in LSB */
    double max_err = 0;
    int i, j, bad = 0;
    init_edges();
    for (i = 0; i < nedges; i++)
        for (j = 0; j < nedges; j++) bad += hypot_one(edges[i], edges[j], &max_err);
    /* Vectors inside the window diagonal: what the physics actually asks. */
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) {
        uint64_t r = mix64();
        q16 dx = (q16)((int64_t)(r % (2u * (uint64_t)W + 1)) - W);
        q16 dy = (q16)((int64_t)((r >> 32) % (2u * (uint64_t)H + 1)) - H);
        if (i % 4 == 1) { /* short vectors too */
            dx /= (int32_t)1 << (r >> 20) % 24;
            dy /= (int32_t)1 << (r >> 26) % 24;
        }
        bad += hypot_one(dx, dy, &max_err);
    }
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) bad += hypot_one(random_q16(), random_q16(), &max_err);
    /* No overflow on long vectors: a 170-unit link, the 1280-unit diagonal
     * (1.6 million squared units, beyond Q16.16), and the 3-4-5 triangle. */
    CHECK_EQ(q16_hypot(170 * 65536, 0), 170 * 65536);
    CHECK_EQ(q16_hypot(0, -170 * 65536), 170 * 65536);
    CHECK_EQ(q16_hypot(W, H), 1280 * 65536);
    CHECK_EQ(q16_hypot(-W, H), 1280 * 65536);
    CHECK_EQ(q16_hypot(3 * 65536, -4 * 65536), 5 * 65536);
    CHECK_EQ(q16_hypot(0, 0), 0);
    CHECK_EQ(q16_hypot(Q16_MIN, 0), Q16_MAX);
    CHECK_EQ(q16_hypot(Q16_MIN, Q16_MIN), Q16_MAX);
    fprintf(stderr, "    q16_hypot: max |error| %.6f LSB (bound 0.5)\n", max_err);
}

/* ---- sine and cosine ---- */

static void sin_cos_within_one_lsb(void)
{
    double max_sin = 0, max_cos = 0;
    int over = 0;
    uint32_t a;
    for (a = 0; a < Q16_TURN; a++) {
        double s = sin(2 * PI * a / 65536.0) * 65536.0, c = cos(2 * PI * a / 65536.0) * 65536.0;
        double es = fabs(q16_sin(a) - s), ec = fabs(q16_cos(a) - c);
        if (es > max_sin) max_sin = es;
        if (ec > max_cos) max_cos = ec;
        over += (es > 1.0) + (ec > 1.0);
        /* Bound: the header's claimed maximum error, 1 LSB. */
        CHECK_MSG(es <= 1.0, "q16_sin(%u) = %d, exact %.4f", a, q16_sin(a), s);
        CHECK_MSG(ec <= 1.0, "q16_cos(%u) = %d, exact %.4f", a, q16_cos(a), c);
    }
    fprintf(stderr, "    q16_sin: max |error| %.4f LSB, q16_cos: %.4f LSB (bound 1); %d of 131072 values over\n",
            max_sin, max_cos, over);
}

static void sin_cos_identities_and_exact_points(void)
{
    uint32_t a;
    int worst = 0;
    for (a = 0; a < Q16_TURN; a++) {
        q16 s = q16_sin(a), c = q16_cos(a);
        int d = q16_mul(s, s) + q16_mul(c, c) - Q16_ONE;
        if (abs(d) > abs(worst)) worst = d;
        /* sin^2 + cos^2 = 1 within 4 LSB after the Q16 products. */
        CHECK_MSG(abs(d) <= 4, "sin^2 + cos^2 at %u is %d LSB off 1", a, d);
        /* Angles wrap modulo a turn, and sine is odd: sin(-a) = -sin(a). */
        CHECK_MSG(q16_sin(a + 3u * Q16_TURN) == s, "q16_sin does not wrap at %u", a);
        CHECK_MSG(q16_sin((Q16_TURN - a) & 0xFFFFu) == -s, "q16_sin(-%u) != -q16_sin(%u)", a, a);
        /* Monotonic over the first quarter (no interpolation wiggle). */
        if (a > 0 && a <= Q16_TURN / 4) CHECK_MSG(s >= q16_sin(a - 1), "q16_sin falls at %u", a);
    }
    fprintf(stderr, "    sin^2+cos^2: worst %d LSB off 1\n", worst);
    CHECK_EQ(q16_sin(0), 0);
    CHECK_EQ(q16_sin(16384), Q16_ONE);
    CHECK_EQ(q16_sin(32768), 0);
    CHECK_EQ(q16_sin(49152), -Q16_ONE);
    CHECK_EQ(q16_cos(0), Q16_ONE);
    CHECK_EQ(q16_cos(16384), 0);
    CHECK_EQ(q16_cos(32768), -Q16_ONE);
    CHECK_EQ(q16_cos(49152), 0);
    CHECK_EQ(q16_sin(0xFFFFFFFFu), q16_sin(0xFFFFu));
}

/* ---- atan2 and turn_to_rad ---- */

/* Exact angle of (x, y) in turn units, as a difference from got taken
 * modulo a turn (so +32768 and -32768 are the same direction). */
static double turn_diff(int32_t got, q16 y, q16 x)
{
    double d = got - atan2((double)y, (double)x) * 32768.0 / PI;
    while (d > 32768) d -= 65536;
    while (d < -32768) d += 65536;
    return d;
}

#define ATAN2_BOUND 0.56

static int atan2_one(q16 y, q16 x, double *max_err)
{
    int32_t got = q16_atan2(y, x);
    double e = fabs(turn_diff(got, y, x));
    int ok = got >= -32768 && got <= 32768 && e <= ATAN2_BOUND;
    if (e > *max_err) *max_err = e;
    /* Bound: the header's 0.56 turn units, and the range -32768..32768. */
    CHECK_MSG(ok, "q16_atan2(%d, %d) = %d, exact %.3f", y, x, got,
              atan2((double)y, (double)x) * 32768.0 / PI);
    return !ok;
}

static void atan2_within_its_bound(void)
{
    static const double radii[] = { 3.0, 50.0, 1000.0, 65536.0, 170.0 * 65536, 1280.0 * 65536, 2.1e9 };
    double max_err = 0;
    int i, j, bad = 0;
    size_t k;
    init_edges();
    CHECK_EQ(q16_atan2(0, 0), 0);
    /* The axes and diagonals, exactly. */
    CHECK_EQ(q16_atan2(0, Q16_ONE), 0);
    CHECK_EQ(q16_atan2(Q16_ONE, 0), 16384);
    CHECK_EQ(q16_atan2(0, -Q16_ONE), 32768);
    CHECK_EQ(q16_atan2(-Q16_ONE, 0), -16384);
    CHECK_EQ(q16_atan2(Q16_ONE, Q16_ONE), 8192);
    CHECK_EQ(q16_atan2(Q16_ONE, -Q16_ONE), 24576);
    CHECK_EQ(q16_atan2(-Q16_ONE, Q16_ONE), -8192);
    for (i = 0; i < nedges; i++)
        for (j = 0; j < nedges; j++)
            if (edges[i] || edges[j]) bad += atan2_one(edges[i], edges[j], &max_err);
    /* Every direction on circles from a few LSB to nearly Q16_MAX. */
    for (k = 0; k < sizeof radii / sizeof radii[0]; k++)
        for (i = 0; i < 65536 && bad < 10; i += (k < 2 ? 7 : 1)) {
            double t = 2 * PI * i / 65536.0;
            q16 x = (q16)lround(radii[k] * cos(t)), y = (q16)lround(radii[k] * sin(t));
            if (x || y) bad += atan2_one(y, x, &max_err);
        }
    for (i = 0; i < RANDOM_CASES && bad < 10; i++) {
        q16 x = random_q16(), y = random_q16();
        if (x || y) bad += atan2_one(y, x, &max_err);
    }
    fprintf(stderr, "    q16_atan2: max |error| %.3f turn units (bound %.2f)\n", max_err, ATAN2_BOUND);
}

static void atan2_is_monotonic_around_the_circle(void)
{
    /* Once round the circle from just past -x, counter-clockwise, in steps
     * of a quarter turn unit, on circles from a few LSB to nearly Q16_MAX:
     * each result is the last one or further on (a step below half a turn,
     * taken modulo a turn, so the wrap from +32768 to -32767 is forward),
     * and within the bound. Dense lattice points near the diagonals too,
     * where the whole-unit CORDIC stepped back by 4. */
    static const double radii[] = { 3.0, 50.0, 1000.0, 65536.0, 170.0 * 65536, 1280.0 * 65536, 2.1e9 };
    double max_err = 0;
    size_t k;
    int i, bad = 0, steps = 0, back = 0;
    for (k = 0; k < sizeof radii / sizeof radii[0]; k++) {
        int32_t prev = q16_atan2((q16)0, (q16)-lround(radii[k]));
        q16 px = 0, py = 0;
        for (i = 1; i <= 4 * 65536 && bad < 10; i++) {
            double t = -PI + 2 * PI * i / (4 * 65536.0);
            q16 x = (q16)lround(radii[k] * cos(t)), y = (q16)lround(radii[k] * sin(t));
            int32_t got = q16_atan2(y, x);
            uint32_t step = ((uint32_t)got - (uint32_t)prev) & 0xFFFFu;
            bad += atan2_one(y, x, &max_err);
            if (step >= 32768u) {
                bad++;
                back++;
                CHECK_MSG(0, "radius %.0f: q16_atan2(%d, %d) = %d after (%d, %d) gave %d", radii[k], y, x,
                          got, py, px, prev);
            }
            steps++;
            prev = got;
            px = x;
            py = y;
        }
    }
    for (k = 0; k < 4; k++) {
        /* Across each diagonal, one LSB at a time, at |x| = 46341 (radius 1). */
        int sx = k & 1 ? -1 : 1, sy = k & 2 ? -1 : 1, d;
        int32_t prev = 0;
        for (d = -64; d <= 64 && bad < 10; d++) {
            /* y moves so that the angle grows with d in every quadrant */
            q16 x = sx * 46341, y = sy * (46341 + (sx == sy ? d : -d));
            int32_t got = q16_atan2(y, x);
            bad += atan2_one(y, x, &max_err);
            if (d > -64 && (((uint32_t)got - (uint32_t)prev) & 0xFFFFu) >= 32768u) {
                bad++;
                back++;
                CHECK_MSG(0, "q16_atan2(%d, %d) = %d stepped back from %d", y, x, got, prev);
            }
            prev = got;
        }
    }
    CHECK_EQ(q16_atan2(-Q16_ONE, -Q16_ONE), -24576);
    fprintf(stderr, "    q16_atan2: %d steps round the circles, %d back; max |error| %.3f\n", steps, back,
            max_err);
}

static void turn_to_rad_rounds(void)
{
    int32_t a;
    int same_bits_failures = 0;
    double max_err = 0;
    /* Exact: a * 2 pi / 65536 radians is a * 2 pi in Q16.16 LSB. Over the
     * header's domain, two turns either way, every value is within the
     * header's 0.51 LSB: 0.5 of rounding, the rest the constant's excess. */
    for (a = -2 * 65536; a <= 2 * 65536; a++) {
        double exact = a * 2 * PI, e = fabs(q16_turn_to_rad(a) - exact);
        /* within half a turn it takes 32-bit products: the same bits */
        q16 wide = q16_sat(q16_asr64((int64_t)a * 105414358 + (1 << 23), 24));
        if (q16_turn_to_rad(a) != wide && same_bits_failures++ < 5)
            TEST_FAIL("q16_turn_to_rad(%d) = %d, the 64-bit product gives %d", a, q16_turn_to_rad(a), wide);
        if (e > max_err) max_err = e;
        CHECK_MSG(e <= 0.51, "q16_turn_to_rad(%d) = %d, exact %.4f", a, q16_turn_to_rad(a), exact);
    }
    fprintf(stderr, "    q16_turn_to_rad: max |error| %.4f LSB over -131072..131072 (bound 0.51)\n", max_err);
    CHECK_EQ(same_bits_failures, 0);
    CHECK_EQ(q16_turn_to_rad(0), 0);
    CHECK_EQ(q16_turn_to_rad(16384), lround(PI / 2 * 65536));
    CHECK_EQ(q16_turn_to_rad(-16384), -lround(PI / 2 * 65536));
    CHECK_EQ(q16_turn_to_rad(32768), lround(PI * 65536));
}

/* ---- compile-time constants ---- */

/* Enumerators must be integer constant expressions, so these fail to compile
 * if the macros ever stop being compile-time constants. */
enum {
    DEC_0_99 = Q16_DEC(0, 9900),
    DEC_M1_5 = Q16_DEC(-1, 5000),
    DEC_0_2 = Q16_DEC(0, 2000),
    RATIO_4_5 = Q16_RATIO(4, 5),
    RATIO_16_25 = Q16_RATIO(16, 25)
};
_Static_assert(Q16_DEC(-1, 5000) == -98304, "-1.5 is -98304 in Q16.16");

static void dec_and_ratio_constants(void)
{
    int w, f;
    CHECK_EQ(DEC_0_99, lround(0.99 * 65536));
    CHECK_EQ(DEC_M1_5, -98304);
    CHECK_EQ(DEC_0_2, lround(0.2 * 65536));
    CHECK_EQ(RATIO_4_5, lround(4.0 / 5.0 * 65536));
    CHECK_EQ(RATIO_16_25, lround(16.0 / 25.0 * 65536));
    /* Every four-digit fraction with several whole parts of either sign:
     * rounded to nearest, and a negative whole part negates the fraction. */
    for (w = -3; w <= 3; w++)
        for (f = 0; f < 10000; f++) {
            double x = (w < 0 ? w - f / 10000.0 : w + f / 10000.0) * 65536.0;
            CHECK_MSG(Q16_DEC(w, f) == lround(x), "Q16_DEC(%d, %d) = %d, want %ld", w, f, Q16_DEC(w, f), lround(x));
        }
    for (w = 1; w <= 64; w++)
        for (f = 1; f <= 64; f++)
            CHECK_MSG(Q16_RATIO(w, f) == lround((double)w / f * 65536), "Q16_RATIO(%d, %d) = %d", w, f,
                      Q16_RATIO(w, f));
}

/* ---- floor and from_int ---- */

static void floor_and_from_int(void)
{
    int i;
    int32_t k;
    CHECK_EQ(q16_floor(-Q16_HALF), -1);
    CHECK_EQ(q16_floor(-Q16_ONE), -1);
    CHECK_EQ(q16_floor(-1), -1);
    CHECK_EQ(q16_floor(Q16_DEC(1, 9900)), 1);
    CHECK_EQ(q16_floor(0), 0);
    CHECK_EQ(q16_floor(Q16_MIN), -32768);
    CHECK_EQ(q16_floor(Q16_MAX), 32767);
    for (i = 0; i < RANDOM_CASES; i++) {
        q16 a = random_q16();
        CHECK_MSG(q16_floor(a) == (int32_t)floor(a / 65536.0), "q16_floor(%d) = %d", a, q16_floor(a));
    }
    for (k = -32768; k <= 32767; k++)
        CHECK_MSG(q16_from_int(k) == (int64_t)k * 65536, "q16_from_int(%d) = %d", k, q16_from_int(k));
    CHECK_EQ(q16_from_int(32768), Q16_MAX);
    CHECK_EQ(q16_from_int(-32769), Q16_MIN);
    CHECK_EQ(q16_from_int(INT32_MAX), Q16_MAX);
    CHECK_EQ(q16_from_int(INT32_MIN), Q16_MIN);
}

/* ---- PRNG ---- */

static uint32_t xorshift32(uint32_t x)
{
    /* Marsaglia's xorshift32 with shifts (13, 17, 5), written out here. */
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return x;
}

static void rng_is_deterministic_xorshift32(void)
{
    static const uint32_t seeds[] = { 0, 1, 2, 3, 0x9E3779B9u, 0xFFFFFFFFu, 12345 };
    rng_state a, b;
    size_t k;
    int i;
    for (k = 0; k < sizeof seeds / sizeof seeds[0]; k++) {
        uint32_t prev = 0;
        int zeros = 0;
        rng_seed(&a, seeds[k]);
        rng_seed(&b, seeds[k]);
        for (i = 0; i < 1000; i++) {
            uint32_t x = rng_next(&a);
            /* The same seed gives the same sequence... */
            CHECK_MSG(rng_next(&b) == x, "seed %u twice differs at draw %d", seeds[k], i);
            /* ...each draw is the xorshift32 step of the one before... */
            if (i > 0) CHECK_MSG(x == xorshift32(prev), "seed %u draw %d: %u is not xorshift32(%u)", seeds[k], i, x, prev);
            /* ...and no seed (0 included) lands on the fixed point 0. */
            zeros += x == 0;
            prev = x;
        }
        CHECK_MSG(zeros == 0, "seed %u: %d zero draws", seeds[k], zeros);
    }
    /* Different seeds, even neighbours, give different sequences. */
    for (k = 0; k + 1 < sizeof seeds / sizeof seeds[0]; k++) {
        int same = 0;
        rng_seed(&a, seeds[k]);
        rng_seed(&b, seeds[k + 1]);
        for (i = 0; i < 100; i++) same += rng_next(&a) == rng_next(&b);
        CHECK_MSG(same < 5, "seeds %u and %u agree on %d of 100 draws", seeds[k], seeds[k + 1], same);
    }
}

static void rng_range_bounds_and_uniformity(void)
{
    static const int32_t ranges[][2] = { { 0, 15 }, { 3, 5 }, { -2, 2 }, { 7, 7 }, { 24, 36 },
                                         { 0, 32768 }, { -1000000, 1000000 }, { INT32_MAX - 3, INT32_MAX },
                                         { INT32_MIN, INT32_MIN + 3 } };
    rng_state r;
    size_t k;
    int i;
    long count[16] = { 0 };
    double chi2 = 0;
    rng_seed(&r, 12345);
    for (k = 0; k < sizeof ranges / sizeof ranges[0]; k++) {
        int32_t lo = ranges[k][0], hi = ranges[k][1];
        int out = 0, hit_lo = 0, hit_hi = 0;
        for (i = 0; i < 100000; i++) {
            int32_t v = rng_range(&r, lo, hi);
            out += v < lo || v > hi;
            hit_lo |= v == lo;
            hit_hi |= v == hi;
        }
        CHECK_MSG(out == 0, "rng_range(%d, %d): %d of 100000 draws outside", lo, hi, out);
        if ((int64_t)hi - lo < 100) CHECK_MSG(hit_lo && hit_hi, "rng_range(%d, %d) misses an end", lo, hi);
    }
    /* Chi-square over 16 buckets (15 degrees of freedom: mean 15, and 60 is
     * far past the 0.9999 quantile, about 45) for [0, 15]. */
    for (i = 0; i < 160000; i++) count[rng_range(&r, 0, 15)]++;
    for (i = 0; i < 16; i++) chi2 += (count[i] - 10000.0) * (count[i] - 10000.0) / 10000.0;
    fprintf(stderr, "    rng_range(0, 15): chi-square %.2f over 16 buckets (bound 60)\n", chi2);
    CHECK_MSG(chi2 < 60, "chi-square %.2f", chi2);
}

/* Spans wider than INT32_MAX, up to the full 2^32: easy to get wrong with
 * signed hi - lo. Run in a child so a UBSan abort is one failed check here
 * rather than the end of the whole test run. */
static void rng_range_wide_spans(void)
{
    static const int32_t ranges[][2] = { { -1073741824, 1073741824 }, { INT32_MIN, INT32_MAX },
                                         { -5, INT32_MAX } };
    size_t k;
    for (k = 0; k < sizeof ranges / sizeof ranges[0]; k++) {
        int32_t lo = ranges[k][0], hi = ranges[k][1];
        int status = 0;
        pid_t pid;
        fflush(stdout);
        fflush(stderr);
        pid = fork();
        if (pid < 0) {
            TEST_FAIL("fork failed");
            return;
        }
        if (pid == 0) {
            rng_state r;
            int i, below_mid = 0;
            int64_t mid = ((int64_t)lo + hi) / 2;
            rng_seed(&r, 99);
            for (i = 0; i < 10000; i++) {
                int32_t v = rng_range(&r, lo, hi);
                if (v < lo || v > hi) _exit(3);
                below_mid += v < mid;
            }
            /* Uniform: about half below the middle (not all stuck at lo). */
            _exit(below_mid > 4000 && below_mid < 6000 ? 0 : 4);
        }
        waitpid(pid, &status, 0);
        CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 0,
                  "rng_range(%d, %d): child %s %d (3: out of range, 4: not uniform, 1 or signal: UB abort)",
                  lo, hi, WIFEXITED(status) ? "exited" : "killed by signal",
                  WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
    }
}

TEST_SUITE(q16,
           TEST(mul_rounds_half_up_and_saturates),
           TEST(mul_trunc_rounds_towards_zero),
           TEST(mul_trunc_frac_matches_mul_trunc), TEST(mul_small_matches_mul), TEST(div_count_matches_div), TEST(div_frac_matches_div),
           TEST(div_rounds_to_nearest_and_saturates),
           TEST(muldiv_rounds_once),
           TEST(add_sub_neg_abs_saturate),
           TEST(sqrt_is_correctly_rounded),
           TEST(isqrt64_is_exact_floor),
           TEST(isqrt64_round_is_correctly_rounded),
           TEST(isqrt64_round_saturates_at_the_top),
           TEST(hypot_is_correctly_rounded),
           TEST(sin_cos_within_one_lsb),
           TEST(sin_cos_identities_and_exact_points),
           TEST(atan2_within_its_bound),
           TEST(atan2_is_monotonic_around_the_circle),
           TEST(turn_to_rad_rounds),
           TEST(dec_and_ratio_constants),
           TEST(floor_and_from_int),
           TEST(rng_is_deterministic_xorshift32),
           TEST(rng_range_bounds_and_uniformity),
           TEST(rng_range_wide_spans));
