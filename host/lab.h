/* lab.h: the speed and accuracy lab's view of the physics. host/lab_variant.c
 * is compiled once per scalar (Q16.16, float, double) with the firmware's
 * physics, and each build exports one lab_api; only doubles and ints cross
 * this boundary, so the three link into one program side by side. */
#ifndef BS_LAB_H
#define BS_LAB_H

#include <stdint.h>

/* One run: a scene of the toy under a fixed schedule of impulses (the same
 * random sequence in every scalar: it is integer), physics only (no AI). */
typedef struct {
    int scene;            /* scene_id */
    int scale_level;      /* 0, 1, 2: scale 1, 4/5, 16/25 */
    uint32_t seed;        /* impulse angles and balls */
    int frames;
    int impulse_every;    /* frames between impulses, the first at half; 0: none */
    int iterations;       /* passes over the sticks, 1..255 */
    int solve;            /* LINK_FAST or LINK_EXACT */
    int springs;          /* SPRINGS_ONCE or SPRINGS_EACH_PASS */
    int substeps;         /* 1 or more */
    double still;         /* units: a pass moving nothing more is the last; 0: all */
    double spring_r;      /* > 0: every spring's restitution (per pass, or per
                           * frame with SPRINGS_ONCE); 0: the scene's own */
    int no_hold;          /* 1: no settle hold (for a converged reference) */
} lab_spec;

/* What a run records, per frame 0..frames (each array frames + 1 long, or
 * NULL when not wanted); xy holds npoints (x, y) pairs per frame. */
typedef struct {
    double *xy;
    double *stick_max;    /* largest |length - rest| of a stick, units */
    double *stick_rms;    /* RMS of |length - rest| / rest over the sticks */
    double *stick_rel;    /* largest |length - rest| / rest of a stick */
    double *spring_max;   /* largest |length - rest| / rest of a spring */
    double *solves;       /* link solves the frame took (world.solves) */
} lab_trace;

typedef struct {
    const char *name;     /* "q16", "float", "double" */
    /* Runs spec; fills what trace asks for; returns the point count. */
    int (*run)(const lab_spec *spec, lab_trace *trace);
    /* Runs spec with nothing recorded, for timing; returns a value made of
     * the final state so that no work can be skipped. */
    double (*bench)(const lab_spec *spec);
    /* A wheel of sticks spinning in free space (no gravity, no damping, far
     * from the walls): kinetic energy at frame 0 and at each of `frames`. */
    void (*spin)(int spokes, double turn_per_frame, int frames, int iterations, int solve, double *energy);
    /* Scene `scene` left to settle for `settle` frames, then `frames` more:
     * the largest displacement of any point in +x, -x, +y, -y over those. */
    void (*creep)(int scene, int settle, int frames, double out[4]);
    /* One ball dropped from height y0: the largest |y - closed form| over
     * `frames` frames (before it lands). */
    double (*free_fall)(double y0, int frames);
    /* A vertical spring of `length` standing on the floor, settled for
     * `frames`: its compression, (rest - length) / rest. */
    double (*spring_sag)(double length, int iterations, int springs, double r, int frames);
} lab_api;

extern const lab_api lab_api_q16, lab_api_float, lab_api_double;

#endif
