/* stability_kernels.c: the mass-spring chain under three integrators and a
 * chain of sticks under two relaxations, in Q16.16 (firmware/q16.h) and in
 * float, for make stability (host/stability.c) and tests/unit/test_stability.c. */
#include "stability_kernels.h"

#include <math.h>
#include <stdint.h>
#include "../../firmware/q16.h"
#include "../../firmware/rng.h"

#define PI 3.14159265358979323846

static q16 q16_of(double x)
{
    double r = x * 65536.0;
    if (!(r < 2147483647.0)) return r > 0 ? Q16_MAX : 0;
    if (r < -2147483648.0) return Q16_MIN;
    return (q16)llround(r);
}

static double d_of(q16 x) { return x / 65536.0; }

static int at_end(q16 x) { return x == Q16_MAX || x == Q16_MIN; }

/* ---- integrators ---- */

double stab_chain_mode(int n) { return 2 * sin(n * PI / (2.0 * (n + 1))); }

/* The same start for both scalars: raw Q16.16 displacements. */
static void chain_start(int n, q16 *x)
{
    rng_state rng;
    int i;
    rng_seed(&rng, 5);
    for (i = 0; i < n; i++) x[i] = rng_range(&rng, -10 * Q16_ONE, 10 * Q16_ONE);
}

/* Energy of displacements x and velocities v, the walls at 0. */
static double chain_energy(int n, const double *x, const double *v, double k)
{
    double e = 0;
    int i;
    for (i = 0; i <= n; i++) {
        double l = i > 0 ? x[i - 1] : 0, r = i < n ? x[i] : 0;
        e += k * (r - l) * (r - l) / 2;
        if (i < n) e += v[i] * v[i] / 2;
    }
    return e;
}

/* The Q16.16 operations, noting in *sat when one saturated: a chain past
 * the range does not always pin a value at its end (the saturated forces
 * can hold it in a large bounded swing instead), so every result counts. */
static q16 add_c(q16 a, q16 b, int *sat)
{
    q16 r = q16_add(a, b);
    *sat |= at_end(r);
    return r;
}

static q16 sub_c(q16 a, q16 b, int *sat)
{
    q16 r = q16_sub(a, b);
    *sat |= at_end(r);
    return r;
}

static q16 mul_c(q16 a, q16 b, int *sat)
{
    q16 r = q16_mul(a, b);
    *sat |= at_end(r);
    return r;
}

/* One step in Q16.16: forces from the springs, then the update of m. The
 * friction rounds towards zero, as the firmware's (scalar.h sc_mul_damp).
 * Returns whether any operation saturated. */
static int step_q16(stab_integrator m, int n, q16 *x, q16 *v, q16 k, q16 d)
{
    q16 a[STAB_MAX_MASSES];
    int i, sat = 0;
    for (i = 0; i < n; i++) {
        q16 l = i > 0 ? x[i - 1] : 0, r = i < n - 1 ? x[i + 1] : 0;
        a[i] = mul_c(k, add_c(sub_c(l, x[i], &sat), sub_c(r, x[i], &sat), &sat), &sat);
    }
    for (i = 0; i < n; i++) {
        if (m == STAB_EULER) {
            x[i] = add_c(x[i], v[i], &sat);
            v[i] = add_c(q16_mul_trunc(v[i], d), a[i], &sat);
        } else if (m == STAB_SYMPLECTIC) {
            v[i] = add_c(q16_mul_trunc(v[i], d), a[i], &sat);
            x[i] = add_c(x[i], v[i], &sat);
        } else { /* v holds x_old */
            q16 u = sub_c(x[i], v[i], &sat);
            v[i] = x[i];
            x[i] = add_c(add_c(x[i], q16_mul_trunc(u, d), &sat), a[i], &sat);
        }
    }
    return sat;
}

static void step_float(stab_integrator m, int n, float *x, float *v, float k, float d)
{
    float a[STAB_MAX_MASSES];
    int i;
    for (i = 0; i < n; i++) {
        float l = i > 0 ? x[i - 1] : 0, r = i < n - 1 ? x[i + 1] : 0;
        a[i] = k * ((l - x[i]) + (r - x[i]));
    }
    for (i = 0; i < n; i++) {
        if (m == STAB_EULER) {
            x[i] = x[i] + v[i];
            v[i] = d * v[i] + a[i];
        } else if (m == STAB_SYMPLECTIC) {
            v[i] = d * v[i] + a[i];
            x[i] = x[i] + v[i];
        } else {
            float u = x[i] - v[i];
            v[i] = x[i];
            x[i] = x[i] + d * u + a[i];
        }
    }
}

stab_chain_result stab_chain(stab_integrator m, stab_scalar s, int n, double omega_dt, double loss, int steps)
{
    stab_chain_result res = { STAB_STABLE, 0, 0, 0 };
    double k = pow(omega_dt / stab_chain_mode(n), 2), first = 0, second = 0;
    q16 qx[STAB_MAX_MASSES], qv[STAB_MAX_MASSES], qk = q16_of(k), qd = q16_of(1 - loss);
    float fx[STAB_MAX_MASSES], fv[STAB_MAX_MASSES];
    int i, t;
    if (s == STAB_Q16) k = d_of(qk);
    else k = (float)k;
    res.omega_dt = sqrt(k) * stab_chain_mode(n);
    chain_start(n, qx);
    for (i = 0; i < n; i++) {
        qv[i] = m == STAB_VERLET ? qx[i] : 0; /* Verlet's v is x_old: at rest */
        fx[i] = (float)d_of(qx[i]);
        fv[i] = m == STAB_VERLET ? fx[i] : 0;
    }
    for (t = 0; t <= steps; t++) {
        double x[STAB_MAX_MASSES], v[STAB_MAX_MASSES], e;
        int bad = 0;
        if (t > 0) {
            if (s == STAB_Q16) bad = step_q16(m, n, qx, qv, qk, qd);
            else step_float(m, n, fx, fv, (float)k, (float)(1 - loss));
        }
        for (i = 0; i < n; i++) {
            x[i] = s == STAB_Q16 ? d_of(qx[i]) : fx[i];
            v[i] = s == STAB_Q16 ? d_of(qv[i]) : fv[i];
            if (m == STAB_VERLET) v[i] = x[i] - v[i];
            bad = bad || !isfinite(x[i]) || !isfinite(v[i]);
        }
        e = chain_energy(n, x, v, k);
        res.steps = t;
        if (bad || !isfinite(e)) {
            res.cls = STAB_BLOWS_UP;
            res.ratio = INFINITY;
            return res;
        }
        if (2 * t <= steps) first = fmax(first, e);
        else second = fmax(second, e);
    }
    res.ratio = first > 0 ? second / first : 0;
    res.cls = res.ratio > 2 ? STAB_GROWS : STAB_STABLE;
    return res;
}

/* ---- relaxation ---- */

double stab_jacobi_limit(int links) { return 2 / (1 + cos(PI / (links + 1))); }

/* The same start for both scalars: raw Q16.16 coordinates. */
static void relax_start(int links, q16 *px, q16 *py)
{
    rng_state rng;
    int i;
    rng_seed(&rng, 11);
    for (i = 0; i <= links; i++) {
        px[i] = q16_add(q16_of(i * STAB_LINK_LENGTH), rng_range(&rng, -30 * Q16_ONE, 30 * Q16_ONE));
        py[i] = rng_range(&rng, -30 * Q16_ONE, 30 * Q16_ONE);
    }
}

static double residual_of(int links, const double *x, const double *y)
{
    double r = 0;
    int i;
    for (i = 0; i < links; i++) {
        double e = fabs(hypot(x[i] - x[i + 1], y[i] - y[i + 1]) - STAB_LINK_LENGTH) / STAB_LINK_LENGTH;
        if (!(e == e)) return NAN;
        r = fmax(r, e);
    }
    return r;
}

/* One pass in Q16.16, the correction as the firmware's exact solve
 * computes it (world/passes.c link_exact): one rounding in v k / |v|. */
static void pass_q16(stab_relaxer m, int links, q16 *x, q16 *y, q16 w)
{
    q16 dx[STAB_MAX_LINKS + 1] = { 0 }, dy[STAB_MAX_LINKS + 1] = { 0 };
    q16 rest = q16_of(STAB_LINK_LENGTH);
    int i;
    for (i = 0; i < links; i++) {
        q16 vx = q16_sub(x[i], x[i + 1]), vy = q16_sub(y[i], y[i + 1]), len = q16_hypot(vx, vy), k, cx, cy;
        if (len == 0) continue; /* no direction to push */
        k = q16_mul(w, q16_sub(len, rest)) / 2;
        cx = q16_muldiv(vx, k, len);
        cy = q16_muldiv(vy, k, len);
        if (m == STAB_GAUSS_SEIDEL) {
            x[i] = q16_sub(x[i], cx), y[i] = q16_sub(y[i], cy);
            x[i + 1] = q16_add(x[i + 1], cx), y[i + 1] = q16_add(y[i + 1], cy);
        } else {
            dx[i] = q16_sub(dx[i], cx), dy[i] = q16_sub(dy[i], cy);
            dx[i + 1] = q16_add(dx[i + 1], cx), dy[i + 1] = q16_add(dy[i + 1], cy);
        }
    }
    if (m == STAB_JACOBI)
        for (i = 0; i <= links; i++) x[i] = q16_add(x[i], dx[i]), y[i] = q16_add(y[i], dy[i]);
}

static void pass_float(stab_relaxer m, int links, float *x, float *y, float w)
{
    float dx[STAB_MAX_LINKS + 1] = { 0 }, dy[STAB_MAX_LINKS + 1] = { 0 };
    float rest = (float)STAB_LINK_LENGTH;
    int i;
    for (i = 0; i < links; i++) {
        float vx = x[i] - x[i + 1], vy = y[i] - y[i + 1], len = sqrtf(vx * vx + vy * vy), k, cx, cy;
        if (len == 0 || !isfinite(len)) continue;
        k = w * (len - rest) / 2;
        cx = vx * k / len;
        cy = vy * k / len;
        if (m == STAB_GAUSS_SEIDEL) {
            x[i] -= cx, y[i] -= cy;
            x[i + 1] += cx, y[i + 1] += cy;
        } else {
            dx[i] -= cx, dy[i] -= cy;
            dx[i + 1] += cx, dy[i + 1] += cy;
        }
    }
    if (m == STAB_JACOBI)
        for (i = 0; i <= links; i++) x[i] += dx[i], y[i] += dy[i];
}

void stab_relax(stab_relaxer m, stab_scalar s, int links, double omega, int passes, double *residual)
{
    q16 qx[STAB_MAX_LINKS + 1], qy[STAB_MAX_LINKS + 1], qw = q16_of(omega);
    float fx[STAB_MAX_LINKS + 1], fy[STAB_MAX_LINKS + 1];
    double x[STAB_MAX_LINKS + 1], y[STAB_MAX_LINKS + 1];
    int i, k;
    relax_start(links, qx, qy);
    for (i = 0; i <= links; i++) fx[i] = (float)d_of(qx[i]), fy[i] = (float)d_of(qy[i]);
    for (k = 0; k <= passes; k++) {
        if (k > 0) {
            if (s == STAB_Q16) pass_q16(m, links, qx, qy, qw);
            else pass_float(m, links, fx, fy, (float)omega);
        }
        for (i = 0; i <= links; i++) {
            x[i] = s == STAB_Q16 ? d_of(qx[i]) : fx[i];
            y[i] = s == STAB_Q16 ? d_of(qy[i]) : fy[i];
        }
        residual[k] = residual_of(links, x, y);
    }
}

stab_relax_class stab_relax_classify(const double *residual, int k)
{
    int j;
    for (j = 1; j <= k; j++)
        if (!(residual[j] <= residual[0])) return STAB_DIVERGED;
    return residual[k] <= 1e-3 * residual[0] ? STAB_CONVERGED : STAB_STALLED;
}
