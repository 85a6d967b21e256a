/* config.h: every tuning constant of the toy, with its unit and its source.
 * World units: the original's 1024 x 768 window, y up; time: one 60 Hz frame. */
#ifndef BS_CONFIG_H
#define BS_CONFIG_H

#include "scalar.h"

/* World (docs/toy.md: the window is 1024 x 768, y points up). */
#define WORLD_W 1024
#define WORLD_H 768

/* Gravity, units per frame per frame at scale 1 (docs/toy.md: y -= 0.2). */
#define SIM_GRAVITY_E4 2000 /* in ten-thousandths, as the settings give it */
#define SIM_GRAVITY SC(0, SIM_GRAVITY_E4)
/* Verlet "friction": the fraction of last frame's motion kept (docs/toy.md: 0.99). */
#define SIM_DAMPING_E4 9900
#define SIM_DAMPING SC(0, SIM_DAMPING_E4)
/* Gauss-Seidel passes over the sticks per frame, at most (the passes stop
 * early once converged: SIM_CONVERGED): the fewest that keep every bone
 * within 5% of its length in the stress test's storms and within 0.5% once
 * settled, in every scalar (tests/stress/stress.c replays the sequences that
 * decide it; the figures for each count are in the chapter on speed
 * against accuracy). */
#ifndef SIM_ITERATIONS
#define SIM_ITERATIONS 10
#endif

/* The settings' defaults (io.h SETTING_TABLE: what a platform may change
 * as the toy runs), in the table's units: the firmware's solver. */
#define SETTING_DEFAULT_PASSES SIM_ITERATIONS
#define SETTING_DEFAULT_SUBSTEPS 1
#define SETTING_DEFAULT_GRAVITY SIM_GRAVITY_E4
#define SETTING_DEFAULT_DAMPING SIM_DAMPING_E4
#define SETTING_DEFAULT_SPRINGS SPRING_RESTITUTION_E4

/* The passes stop early once one moves no end of a stick by more than this,
 * units per axis: the sticks have converged, and the passes left would
 * move them by less than the settle holds (SIM_SETTLE below). 0 runs every
 * pass. */
#ifndef SIM_CONVERGED
#define SIM_CONVERGED SC_RATIO(1, 64)
#endif
/* The same for Woody, coarser: his over-relaxed passes, where a wall holds
 * a ball, ring at a few hundredths of a unit, and a finer bound would run
 * every pass for nothing in those frames. The chains and wheels keep the
 * finer one: at 1/32 a wheel at rest creeps. */
#ifndef SIM_CONVERGED_RAGDOLL
#define SIM_CONVERGED_RAGDOLL SC_RATIO(1, 32)
#endif

/* Which link solve the relaxation uses: LINK_EXACT (square root and two
 * divisions each time) or LINK_FAST (products only, near the rest length;
 * world/passes.c), chosen for the M0's lack of a divider and long multiply. */
#define LINK_EXACT 0
#define LINK_FAST 1
#ifndef SIM_LINK_SOLVE
#define SIM_LINK_SOLVE LINK_FAST
#endif

/* When springs are relaxed (world.h): SPRINGS_ONCE, one pass per frame
 * before the sticks, so that their stiffness is the restitution per frame
 * whatever the number of passes; or SPRINGS_EACH_PASS, the original's, in
 * every pass with the sticks. */
#define SPRINGS_ONCE 0
#define SPRINGS_EACH_PASS 1
#ifndef SIM_SPRINGS
#define SIM_SPRINGS SPRINGS_ONCE
#endif

/* The methods against a wall's shock that the lab weighs against the
 * plain passes (world.h sim_solver, which says what each does;
 * docs/speed-and-accuracy.md, "Methods against the wall's shock", has
 * their figures). All are off in the
 * firmware: the one that keeps Woody's bones within 0.5 units costs the
 * M0 more than its budget. */
/* Order of the passes: every pass forwards, or every other one backwards. */
#define SWEEP_FORWARD 0
#define SWEEP_ALTERNATE 1
#ifndef SIM_SWEEP
#define SIM_SWEEP SWEEP_FORWARD
#endif
/* Walls in each link update (what a wall holds back goes to the other
 * end), or Jakobsen's: the balls put back inside after each pass. */
#define WALLS_EACH_LINK 0
#define WALLS_EACH_PASS 1
#ifndef SIM_WALLS
#define SIM_WALLS WALLS_EACH_LINK
#endif
/* A ball at a wall weighs this many times another in its sticks (1: the
 * same), or never moves in them; from SIM_HEAVY_ABOVE units per frame of
 * motion (0: any ball at a wall). */
#define WALL_MASS_INFINITE 255
#ifndef SIM_WALL_MASS
#define SIM_WALL_MASS 1
#endif
#ifndef SIM_HEAVY_ABOVE
#define SIM_HEAVY_ABOVE 0
#endif
/* Passes beyond SIM_ITERATIONS, run only while the last pass moved an end
 * by more than SIM_RESIDUAL units. */
#ifndef SIM_EXTRA
#define SIM_EXTRA 0
#endif
#ifndef SIM_RESIDUAL
#define SIM_RESIDUAL 0
#endif
/* Shock propagation (Guendelman et al. 2003): none; one pass from the
 * balls at a wall outwards before the passes, or after passes that did not
 * converge; the passes in that order; every pass such a pass. */
#define SHOCK_NONE 0
#define SHOCK_FIRST 1
#define SHOCK_LAST 2
#define SHOCK_ORDER 3
#define SHOCK_EVERY 4
#ifndef SIM_SHOCK
#define SIM_SHOCK SHOCK_NONE
#endif
/* Over-relaxation of the sticks: each correction times this (0: none; at
 * most 3/2, link.h). With it the passes converge in fewer passes
 * (docs/speed-and-accuracy.md, "Methods against the wall's shock"); not while a pointer holds a ball,
 * nor in a chain's or a wheel's first pass (world/internal.h over_of). */
#ifndef SIM_OVER
#define SIM_OVER SC_RATIO(13, 10)
#endif
/* Woody's impacts taken as a rigid body's first (world/rigid.c rigid_impact):
 * from a rigid motion this many units a frame into a wall, at scale 1; 0:
 * none. A quarter unit is where the lab finds his bones within 0.5 units
 * with the usual passes (docs/speed-and-accuracy.md, "Methods against
 * the wall's shock"). */
#ifndef SIM_RIGID
#define SIM_RIGID SC_RATIO(1, 4)
#endif

/* Fastest a point may move, units per frame per axis at scale 1. Falling
 * tops out at 0.2 / (1 - 0.99) = 20 under the damping; impulses in a row
 * could otherwise add up without bound until a frame's step is several ball
 * sizes and the relaxation cannot keep up (sticks then stretch by tens of
 * percent). Measured over seeds 1..10 at every scale with an impulse every
 * other frame: Wheel6's sticks stretched up to 66% uncapped, 0.63% capped. */
#ifndef SIM_MAX_SPEED
#define SIM_MAX_SPEED SC_INT(24)
#endif

/* The pointer's hand (world.h sim_hand): the held ball's motion changes by
 * at most SIM_HAND_ACCEL units a frame per frame per axis (scaled), so that
 * a fast pointer does not pull the body faster than the passes can carry
 * it, and the held body takes at most SIM_HAND_PASSES passes over its
 * sticks (a body hanging from a hand never converges early: each pass costs
 * the M0 its budget). 5/4 and 8 keep every stick within 5% in the lab's
 * hand runs (lab hand: 2.1%, the rigid hand of before 40%) and the held
 * frame within the M0's budget; the other hands' figures are there too
 * (docs/speed-and-accuracy.md, "Grab and throw"). */
#ifndef SIM_HAND
#define SIM_HAND HAND_LIMITED
#endif
#ifndef SIM_HAND_ACCEL
#define SIM_HAND_ACCEL SC_RATIO(5, 4)
#endif
#ifndef SIM_HAND_PASSES
#define SIM_HAND_PASSES 8
#endif

/* Impacts slower than this (units per frame, scale 1) do not bounce: a
 * ball resting on the floor sinks by one frame's gravity, 0.2, each frame,
 * and must stay resting. Twice that leaves real bounces alone. */
#define SIM_BOUNCE_MIN SC(0, 4000)

/* Motion per frame below which a point is held still (world/step.c settle), the same in
 * every scalar build so that all three run one algorithm. At rest, gravity
 * and the rounding of the link solve settle into cycles that never die out:
 * 1 LSB with the exact solve, tens of LSB with the fast one (its corrections
 * come in steps of about 25 LSB on a 100-unit link). The hold is twice the
 * smallest that stops every scene at every scale from creeping: 256 LSB,
 * 0.004 units a frame, far below what shows. */
#define SIM_SETTLE SC_RATIO(1, 256)

/* Ball radii, units at scale 1 (measured off the original's pictures: balls about
 * 40 units across, the ragdoll's head about twice that). */
#define BALL_RADIUS SC_INT(20)
#define HEAD_RADIUS SC_INT(36)

/* Restitution r of the relaxation c = r (1 - d / |v|) (docs/toy.md: sticks are 1,
 * springs below 1). A spring's r is per frame (SPRINGS_ONCE): the share of
 * its stretch it takes back each frame. Chosen by eye with the original's model
 * first, 0.03 in each of 12 passes, which is 1 - 0.97^12 = 0.306 a frame:
 * soft enough to squash visibly on impact, stiff enough to spring back
 * within a second. */
#define STICK_RESTITUTION SC_INT(1)
#define SPRING_RESTITUTION_E4 3062
#define SPRING_RESTITUTION SC(0, SPRING_RESTITUTION_E4)
/* The ragdoll's stance springs: stiffer, so it can stand on them (0.15 in
 * each of the original model's 12 passes, 1 - 0.85^12 = 0.858 a frame). */
#define STANCE_RESTITUTION SC(0, 8578)

/* Body sizes, units at scale 1 (measured off the original's picture of its
 * bodies as each is launched; docs/toy.md). */
#define CHAIN_LINK_LENGTH 150
#define WHEEL_RADIUS 100
/* Woody (docs/toy.md): neck, torso (sternum to hips), collar bone, pelvis,
 * every limb segment, and how far the elbows and feet stick out. In whole
 * units, the upper arm drops 98 (sqrt(100^2 - 15^2) = 98.9, rounded down)
 * and the knees stand out 2 of the feet's 5. */
#define RAGDOLL_NECK 78
#define RAGDOLL_TORSO 170
#define RAGDOLL_COLLAR_W 90
#define RAGDOLL_COLLAR_H 40
#define RAGDOLL_PELVIS_W 42
#define RAGDOLL_LIMB 100
#define RAGDOLL_ELBOW_OUT 15
#define RAGDOLL_FOOT_OUT 5
#define RAGDOLL_ARM_DROP 98
#define RAGDOLL_KNEE_OUT 2
/* Chains start tilted, rising to the right, by this angle (turn units). */
#define CHAIN_TILT (Q16_TURN / 12u)
/* Where bodies start: the spring body at a third of the width, the stick body
 * at two thirds, the ragdoll in the middle; height of their centres. */
#define START_LEFT_X 341
#define START_RIGHT_X 683
#define START_Y 430
/* The ragdoll starts standing, his feet this high (scaled) off the ground. */
#define RAGDOLL_DROP 40

/* The random impulse (docs/toy.md: a fixed magnitude, angle in [0, pi]): speed given
 * to every point of a body, units per frame at scale 1. */
#define IMPULSE_SPEED SC_INT(10)

/* Scale (docs/toy.md, the exercise): factor 4/5 per press, from 1 down to 16/25.
 * X(numerator, denominator, label), level 0 first. */
#define SCALE_TABLE(X) X(1, 1, "1") X(4, 5, "4/5") X(16, 25, "16/25")
#define SCALE_COUNT_ONE(n, d, label) + 1
#define SCALE_LEVELS (0 SCALE_TABLE(SCALE_COUNT_ONE))

/* Ragdoll AI timing, frames (docs/toy.md: first try after 1.0 s, then every 0.4 to
 * 0.6 s at random). */
#define AI_FIRST_WAIT 60
#define AI_RETRY_MIN 24
#define AI_RETRY_MAX 36

/* Ragdoll AI. Angles in turn units (65536 a turn), speeds in units per frame
 * at scale 1 (scaled like everything else). Tuned until tests/unit/test_ragdoll.c
 * holds: standing near the middle by frame 1260 for 9 of 10 seeds at each
 * scale. */
#define AI_UPRIGHT 2560           /* "about vertical": within 14 degrees */
#define AI_TIP_LIMIT 8192         /* hop only when leaning less than 45 deg */
#define AI_MAX_TURN 16384         /* one leap turns him at most 90 degrees */
/* Each leap: lift (upward speed) and turn (spin per radian of lean), the
 * pair from the flight time T of that lift: turn = 0.01 / (1 - 0.99^T);
 * lift 7 flies 62 frames (turn 0.0216), 3 flies 28 (0.0408), 2 flies 19
 * (0.0575), counted with the damped recurrence. */
#define AI_FLING_LIFT SC_INT(7)
#define AI_FLING_TURN SC(0, 216)
#define AI_HOP_LIFT SC_INT(3)
#define AI_HOP_TURN SC(0, 408)
#define AI_SHUFFLE_LIFT SC_INT(2)
#define AI_SHUFFLE_TURN SC(0, 575)
#define AI_WALK_SPEED SC_INT(3)           /* sideways, at most */
#define AI_CENTRE_TOLERANCE SC_INT(100)   /* "in the middle": sternum within */
#define AI_STILL_SPEED SC(0, 3000)        /* and sliding slower than this */

/* A collision faster than this (units per frame, scale 1) makes a sound. */
#define SOUND_MIN_SPEED SC_INT(2)

#endif
