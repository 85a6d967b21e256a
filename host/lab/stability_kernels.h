/* stability_kernels.h: the integrator and relaxation experiments of make
 * stability, small and self-contained, each in Q16.16 and in float. */
#ifndef BS_STABILITY_KERNELS_H
#define BS_STABILITY_KERNELS_H

typedef enum { STAB_Q16, STAB_FLOAT, STAB_SCALARS } stab_scalar;

/* ---- integrators on a mass-spring chain ---- */

/* n unit masses in a line between two walls, n + 1 springs of stiffness k,
 * displacements along the line, one step per frame (dt = 1). Each step keeps
 * a share d of the velocity: the toy's friction, 0.99 (config.h).
 *   explicit Euler:   x' = x + v,            v' = d v + a(x)
 *   symplectic Euler: v' = d v + a(x),       x' = x + v'
 *   the original's Verlet: x' = x + d (x - x_old) + a(x)
 * With v = x - x_old the last two are the same recurrence. */
typedef enum { STAB_EULER, STAB_SYMPLECTIC, STAB_VERLET, STAB_INTEGRATORS } stab_integrator;
typedef enum { STAB_STABLE, STAB_GROWS, STAB_BLOWS_UP } stab_energy_class;

#define STAB_MAX_MASSES 32

/* The chain's highest mode, omega_max = 2 sqrt(k) sin(n pi / (2 (n + 1))):
 * the factor of sqrt(k). A single mass (n = 1) is sqrt(2 k). */
double stab_chain_mode(int n);

typedef struct {
    stab_energy_class cls;
    double ratio;     /* largest energy in the second half of the steps over
                       * the largest in the first: above 1, it gains */
    double omega_dt;  /* omega_max dt with the stiffness as represented
                       * (Q16.16 rounds k to 1/65536) */
    int steps;        /* steps run (fewer when it blew up) */
} stab_chain_result;

/* The chain started from a seeded displacement of up to 10 units a mass, at
 * rest, run `steps` steps with omega_max dt = omega_dt and d = 1 - loss.
 * Grows: energy ratio above 2; blows up: not finite, or a value saturated
 * at the end of Q16.16's range. */
stab_chain_result stab_chain(stab_integrator m, stab_scalar s, int n, double omega_dt, double loss, int steps);

/* ---- relaxation of a chain of sticks ---- */

/* links sticks of the toy's link length (150 units) joining links + 1
 * points, each point moved off the straight line by a seeded perturbation
 * of up to 30 units in x and y. One pass corrects every stick by
 * c = omega (1 - d/|v|) (docs/toy.md), half to each end:
 *   Jacobi: all corrections from the positions before the pass, summed;
 *   Gauss-Seidel: one stick after another, in order, as the toy does. */
typedef enum { STAB_JACOBI, STAB_GAUSS_SEIDEL, STAB_RELAXERS } stab_relaxer;
typedef enum { STAB_CONVERGED, STAB_STALLED, STAB_DIVERGED } stab_relax_class;

#define STAB_MAX_LINKS 16
#define STAB_MAX_PASSES 32
#define STAB_LINK_LENGTH 150.0

/* residual[k], k = 0..passes: the largest |length - rest| / rest after k passes. */
void stab_relax(stab_relaxer m, stab_scalar s, int links, double omega, int passes, double *residual);

/* After k passes: diverged (above the start after some pass up to k, or
 * not finite: an unstable Jacobi can grow, fold the chain over and then
 * settle folded, its lengths right and its shape lost), converged (at most
 * 1e-3 of the start), or stalled (in between). */
stab_relax_class stab_relax_classify(const double *residual, int k);

/* Linear theory for a straight chain: Jacobi converges for
 * 0 < omega < 2 / (1 + cos(pi / (links + 1))); Gauss-Seidel (SOR on a
 * positive definite system) for 0 < omega < 2. */
double stab_jacobi_limit(int links);

#endif
