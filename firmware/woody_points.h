/* woody_points.h: the names of Woody's fourteen points, in the order his
 * builder makes them; the AI, the scene and the drawing all go by them. */
#ifndef BS_WOODY_POINTS_H
#define BS_WOODY_POINTS_H

/* Point order of the original (docs/toy.md; the trace relies on it). */
enum {
    RD_HEAD, RD_STERNUM, RD_LSHLDR, RD_RSHLDR, RD_LELBOW, RD_RELBOW,
    RD_LHAND, RD_RHAND, RD_LHIP, RD_RHIP, RD_LKNEE, RD_RKNEE,
    RD_LFOOT, RD_RFOOT
};

#endif
