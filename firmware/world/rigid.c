/* rigid.c: Woody's impact as a rigid body's: the step's motion fitted as a
 * rigid one, and the least change of it that keeps his balls out of the
 * walls, before the passes bend him. */
#include "internal.h"

/* Woody's impact as a rigid body's, before the passes. A body of 14 balls
 * that meets a wall with its head or a foot is stopped there, in the
 * collision, by that ball alone, while the rest come on; Gauss-Seidel
 * passes then move that through the body a share a pass, and a frame's
 * passes leave his bones short. A rigid body would be stopped whole in
 * that step. So: the body's motion this step is fitted as a rigid
 * one, a translation v and a turn om about its centre (least squares: om
 * is the sum of the arms' cross products with the motion over I, the sum
 * of the squared arms). Each ball that this rigid motion carries `least`
 * or more into a wall, each axis on its own, is a contact, and the body
 * takes the least change of its rigid motion that leaves that ball at the
 * wall: the impulse of a rigid body, lambda along the axis, which moves
 * every ball by lambda / n along it and turns the body by lambda k / I (k
 * the contact's arm across the axis), and so the contact by
 * lambda (1 / n + k^2 / I). The contacts are taken one after another, each
 * from the motion the last left, twice round (a later one can push an
 * earlier one back into its wall). The change is made to where every ball
 * is, not to where it was: so it is also a change of its motion, and the
 * impact is an inelastic one (Woody lands and stays down, as his joints
 * would take the blow up); a ball that a wall stopped loses its bounce
 * along it too. The passes are left the bending alone.
 *
 * The fit is a coarse estimate, worked out in integers (the M0 would spend
 * a 64-bit product on each Q16.16 one): positions and motion in 1/256
 * units, arms in whole units, om in 1/65536 units a unit. In the window
 * the sums stay below 2^31 (arms under 1024, motion under the speed cap). */
typedef struct {
    int32_t sx, sy;   /* where the step started */
    int32_t mx, my;   /* the step's motion, then (rigid_impact) the arm */
    int32_t gx, gy;   /* the gap to the nearer wall across x, y */
    int32_t r;        /* radius */
} rigid_ball;
typedef struct {
    rigid_ball b[POOL_POINTS];
    int n;            /* balls in b */
    int32_t sum[4];   /* of sx, sy, mx, my */
    uint32_t near[2]; /* the balls near an x wall, a y wall */
} rigid_step;

static Q16_NOINLINE void rigid_impact(sim_world *w, const sim_body *body, rigid_step *f, const vec2 *before,
                                      int32_t least)
{
    int32_t cx, cy, vx, vy, inertia = 0, spin = 0, om, v0x, v0y, om0, per;
    int i, k, axis, n = f->n, hits = 0, round;
    sim_point *p = &w->pt[body->first_point];
    /* Means by one quotient: 65536 / n, the centre from 1/16 units (so
     * that the products stay in 32 bits) */
    per = 65536 / n;
    cx = (f->sum[0] / 16 * per) >> 12;
    cy = (f->sum[1] / 16 * per) >> 12;
    vx = q16_shift_round(f->sum[2] * per, 16);
    vy = q16_shift_round(f->sum[3] * per, 16);
    for (i = 0; i < n; i++) {
        rigid_ball *q = &f->b[i];
        int32_t mx = q->mx - vx, my = q->my - vy, ax = q16_shift_round(q->sx - cx, 8), ay = q16_shift_round(q->sy - cy, 8);
        q->mx = ax; /* the arm, from here on */
        q->my = ay;
        inertia += ax * ax + ay * ay;
        spin += ax * my - ay * mx;
    }
    if (inertia == 0) return; /* every ball on one spot: nothing to fit */
    /* spin * 256 in 32 bits when it fits, as it does but in a spin */
    om = spin < (INT32_C(1) << 23) && spin > -(INT32_C(1) << 23) ? spin * 256 / inertia
                                                              : (int32_t)((int64_t)spin * 256 / inertia);
    om = om > 65536 ? 65536 : om < -65536 ? -65536 : om; /* a turn a frame at most */
    v0x = vx;
    v0y = vy;
    om0 = om;
    /* each ball near a wall, across the x walls and then the y walls; a
     * second round only after a first that found a contact */
    for (round = 0; round < 2 && (round == 0 || hits > 0); round++) {
        uint32_t m = f->near[0] | f->near[1];
        for (k = 0; m != 0; k++, m >>= 1) {
            const rigid_ball *q = &f->b[k];
            for (axis = 0; axis < 2; axis++) {
                int32_t size = (int32_t)(axis ? WORLD_H : WORLD_W) * 256, r = q->r;
                int32_t e, arm, depth, den, part, shift, turn;
                if (!(f->near[axis] >> k & 1u)) continue;
                /* where the rigid motion takes the ball, and its arm across the axis */
                e = axis ? q->sy + vy + q16_shift_round(om * q->mx, 8) : q->sx + vx - q16_shift_round(om * q->my, 8);
                if (r - e >= least) depth = r - e;
                else if (e - (size - r) >= least) depth = (size - r) - e;
                else continue;
                hits++;
                /* shares of the contact's motion, in Q16: I / den by the
                 * translation, n arm / den a unit of arm by the turn (den
                 * brought under 2^16 for the first quotient, in 32 bits) */
                arm = axis ? q->mx : -q->my;
                den = inertia + n * arm * arm;
                part = inertia;
                turn = n * arm * 65536 / den;
                while (den >= 65536) {
                    den >>= 1;
                    part >>= 1;
                }
                shift = q16_shift_round(depth * (int32_t)(((uint32_t)part << 16) / (uint32_t)den), 16);
                turn = q16_shift_round(depth * turn, 8);
                if (axis) vy += shift;
                else vx += shift;
                om += turn;
            }
        }
    }
    if (hits == 0) return;
    for (i = 0; i < n; i++) {
        int32_t ux = vx - v0x - q16_shift_round((om - om0) * f->b[i].my, 8);
        int32_t uy = vy - v0y + q16_shift_round((om - om0) * f->b[i].mx, 8);
        vec2 u = v2(sc_from_q16(ux * 256), sc_from_q16(uy * 256));
        /* A ball a wall stopped stops along it as the body does: collide's
         * bounce would carry it away from a body the impact has stilled. */
        if (p[i].pos.x != before[i].x) p[i].old.x = p[i].pos.x;
        if (p[i].pos.y != before[i].y) p[i].old.y = p[i].pos.y;
        p[i].pos = clamp_to_window(&p[i], v2_add(before[i], u));
    }
}

/* Woody's collisions: as every body's, and then his rigid impact, but only
 * when some ball is near enough a wall for a rigid motion of the body this
 * step to carry it `least` into it: within twice the largest motion of a
 * ball along an axis (the fit's turn can take an end further than the
 * ball itself went) and `least` of it. Woody at rest, or in the air,
 * stops at that. */
Q16_NOINLINE void collide_rigid(sim_world *w, sim_body *body, const step_rates *rates)
{
    rigid_step f;
    vec2 before[POOL_POINTS];
    sim_point *p = &w->pt[body->first_point];
    int i, n = body->npoints;
    int32_t most = 0, least = q16_shift_round(sc_to_q16(rates->rigid), 8), reach;
    f.sum[0] = f.sum[1] = f.sum[2] = f.sum[3] = 0;
    for (i = 0; i < n; i++) {
        /* the integration left the step's start in old, inside the window:
         * coordinates are positive, and differences cannot overflow */
        rigid_ball *q = &f.b[i];
        int32_t x = (int32_t)((uint32_t)sc_to_q16(p[i].old.x) >> 8), y = (int32_t)((uint32_t)sc_to_q16(p[i].old.y) >> 8);
        int32_t mx = q16_shift_round(sc_to_q16(sc_sub_in(p[i].pos.x, p[i].old.x)), 8);
        int32_t my = q16_shift_round(sc_to_q16(sc_sub_in(p[i].pos.y, p[i].old.y)), 8);
        int32_t r = (int32_t)((uint32_t)sc_to_q16(p[i].radius) >> 8), gx = x - r, gy = y - r;
        if ((int32_t)WORLD_W * 256 - r - x < gx) gx = (int32_t)WORLD_W * 256 - r - x;
        if ((int32_t)WORLD_H * 256 - r - y < gy) gy = (int32_t)WORLD_H * 256 - r - y;
        q->sx = x;
        q->sy = y;
        q->mx = mx;
        q->my = my;
        q->gx = gx;
        q->gy = gy;
        q->r = r;
        f.sum[0] += x;
        f.sum[1] += y;
        f.sum[2] += mx;
        f.sum[3] += my;
        if (mx < 0) mx = -mx;
        if (my < 0) my = -my;
        if (mx > most) most = mx;
        if (my > most) most = my;
        before[i] = p[i].pos;
        body->hit = sc_max(body->hit, collide_walls(&p[i], rates->slow));
    }
    if (2 * most < least) return;
    reach = 2 * most + least;
    f.n = n;
    f.near[0] = f.near[1] = 0;
    for (i = 0; i < n; i++) {
        f.near[0] |= (uint32_t)(f.b[i].gx < reach) << i;
        f.near[1] |= (uint32_t)(f.b[i].gy < reach) << i;
    }
    if (f.near[0] | f.near[1]) rigid_impact(w, body, &f, before, least);
}
