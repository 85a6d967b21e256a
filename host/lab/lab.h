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
    double still_ragdoll; /* the same for Woody; 0: the firmware's, below 0: as still */
    double spring_r;      /* > 0: every spring's restitution (per pass, or per
                           * frame with SPRINGS_ONCE); 0: the scene's own */
    int no_hold;          /* 1: no settle hold (for a converged reference) */
    /* The methods against the wall's shock (world.h sim_solver); all 0 is
     * the plain passes. */
    int sweep;            /* SWEEP_FORWARD or SWEEP_ALTERNATE */
    int walls;            /* WALLS_EACH_LINK or WALLS_EACH_PASS */
    int wall_mass;        /* 0: none; k: a ball at a wall weighs k; WALL_MASS_INFINITE */
    double heavy_above;   /* units per frame: how fast a ball at a wall must move to count */
    int extra;            /* passes beyond iterations while the residual is large */
    double residual;      /* units */
    int shock;            /* SHOCK_NONE, SHOCK_FIRST, SHOCK_LAST or SHOCK_ORDER */
    double over;          /* over-relaxation factor; 1: none; 0: the firmware's (SIM_OVER) */
    int no_rigid;         /* 1: without Woody's rigid impact (SIM_RIGID) */
    /* The pointer's hand in the hand runs (world.h sim_hand). */
    int hand_kind;        /* HAND_RIGID, HAND_LIMITED or HAND_SOFT */
    double hand_accel;    /* units per frame per frame at scale 1 */
    int hand_passes;      /* the held body's passes at most; 0: iterations */
} lab_spec;

/* The hand runs (lab hand): a body left to rest for 2 s, one of its balls
 * taken by the pointer and moved as each names, let go, and 400 frames
 * after. Woody's head dragged to the top left corner; Woody whirled round
 * three times in 2 s (31 units a frame, above the speed cap) by the head, a
 * hand or a foot; his head, a hand or a foot yanked across the window and
 * back; a stick chain's end yanked so; a stick wheel whirled by its rim. */
enum { LAB_HAND_CORNER, LAB_HAND_WHIRL, LAB_HAND_WHIRL_HAND, LAB_HAND_WHIRL_FOOT, LAB_HAND_YANK_HEAD, LAB_HAND_YANK_HAND, LAB_HAND_YANK_FOOT,
       LAB_HAND_CHAIN, LAB_HAND_WHEEL, LAB_HAND_SCRIPTS };

typedef struct {
    double held_rel;      /* largest |length - rest| / rest of a stick while
                           * held and in the 60 frames after the release */
    double held_units;    /* the same in units */
    double settled_rel;   /* the largest from 300 frames after the release */
    double solves;        /* link solves a held frame, mean */
    double solves_max;    /* and the most */
    int held_frames;
    int reach;            /* frames from the pointer's last stop until the
                           * ball is within 1 unit of it; -1: never */
    double offset;        /* the ball's distance from the still pointer at
                           * the last held frame, units */
} lab_hand;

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

/* The toy's limits (make stability, host/stability.c): what a probe run
 * ends in. Stick errors are relative to the rest length, or in units for a
 * link under 1 unit long (a zero-length link has no relative error). */
#define LAB_PROBE_POINTS 16
typedef struct {
    int npoints;
    int finite;           /* every coordinate finite at every frame */
    int saturated;        /* a coordinate reached the end of Q16.16's range */
    int inside;           /* every ball inside its walls at the end */
    int recovered;        /* first frame from which every stick stays within
                           * 1%; -1: still out at the end */
    double stick_end;     /* largest stick error at the end */
    double moved;         /* largest distance any point got from its start */
    double xy[2 * LAB_PROBE_POINTS]; /* end positions less the probe's offset */
} lab_probe;

/* What range_probe pushes to `value`: the coordinates of a stick wheel
 * spinning in free space (units added to x and y); the speed given to both
 * Wheel6 bodies, or the blow of world_hit on each (units per frame), the
 * walls moved out of their way; the scale Wheel6 is built and run at, in
 * the window. */
enum { LAB_RANGE_COORD, LAB_RANGE_SPEED, LAB_RANGE_IMPULSE, LAB_RANGE_SCALE, LAB_RANGE_KINDS };
/* The degenerate starts: every point of each Wheel6 body on its centre;
 * a Chain3 built on one spot (zero-length sticks), one end kicked; Chain2's
 * balls in opposite corners (stretched to the window diagonal); a stick as
 * long as the diagonal; each Wheel6 folded flat onto a horizontal line
 * through its hub, or onto one at 30 degrees. */
enum { LAB_DEGEN_COINCIDENT, LAB_DEGEN_ZERO_LENGTH, LAB_DEGEN_STRETCHED, LAB_DEGEN_DIAGONAL,
       LAB_DEGEN_FOLDED, LAB_DEGEN_FOLDED_TILTED, LAB_DEGEN_KINDS };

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
    /* Probe `kind` (LAB_RANGE_*) at `value` for `frames` frames. */
    void (*range_probe)(int kind, double value, int frames, lab_probe *out);
    /* Degenerate start `kind` (LAB_DEGEN_*) run for `frames` frames under the
     * toy's solver; stick_err (frames + 1 long, or NULL) gets the largest
     * stick error of each frame, 0 the start. */
    void (*degenerate)(int kind, int frames, double *stick_err, lab_probe *out);
    /* Hand run `script` (LAB_HAND_*) with spec's solver, scale and hand. */
    void (*hand)(const lab_spec *spec, int script, lab_hand *out);
} lab_api;

extern const lab_api lab_api_q16, lab_api_float, lab_api_double;

#endif
