/* push.c: motion given from outside: a point's velocity and push, a
 * body's centre and its velocity, a rigid push, a blow. */
#include "internal.h"

vec2 world_velocity(const sim_world *w, int point)
{
    return v2_sub(w->pt[point].pos, w->pt[point].old);
}

void world_push(sim_world *w, int point, vec2 dv)
{
    sim_point *p = &w->pt[point];
    p->old = v2_sub(p->old, dv);
}

/* The means divide by the count with sc_div_count: sc_div's bits without
 * its 64-bit division. The sums are of coordinates and motions within
 * the window, far inside Q16.16's range: no saturation needed. */
vec2 world_centre(const sim_world *w, int b)
{
    const sim_body *body = &w->body[b];
    const sim_point *p = &w->pt[body->first_point];
    vec2 c = v2(0, 0);
    int i;
    for (i = 0; i < body->npoints; i++) c = v2(sc_add_in(c.x, p[i].pos.x), sc_add_in(c.y, p[i].pos.y));
    return v2(sc_div_count(c.x, body->npoints), sc_div_count(c.y, body->npoints));
}

vec2 world_centre_velocity(const sim_world *w, int b)
{
    const sim_body *body = &w->body[b];
    const sim_point *p = &w->pt[body->first_point];
    vec2 v = v2(0, 0);
    int i;
    for (i = 0; i < body->npoints; i++)
        v = v2(sc_add_in(v.x, sc_sub_in(p[i].pos.x, p[i].old.x)), sc_add_in(v.y, sc_sub_in(p[i].pos.y, p[i].old.y)));
    return v2(sc_div_count(v.x, body->npoints), sc_div_count(v.y, body->npoints));
}

/* dv_i = v + spin x (p_i - c) to every point, about a given centre. A
 * leap's or a blow's push (under 256 units a frame, a spin under 1/2 a
 * radian) moves no point near Q16.16's limits, so it takes 32-bit
 * products and sums without saturation: the same bits as the general
 * loop below, which takes the rest (the lab's pushes of thousands of
 * units a frame, a blow's rare fast spin). */
static void push_about(sim_world *w, const sim_body *body, vec2 c, vec2 v, scalar spin)
{
    sim_point *p = &w->pt[body->first_point];
    scalar most = SC_INT(256);
    int i;
    /* (as signed comparisons, which tell the compiler that the spin
     * passes sc_mul_small's own test on b, so the loop drops it) */
    if (sc_between(v.x, sc_neg(most), most) && sc_between(v.y, sc_neg(most), most) &&
        spin > -SC_RATIO(1, 2) && spin < SC_RATIO(1, 2)) {
        for (i = 0; i < body->npoints; i++) {
            scalar rx = sc_sub_in(p[i].pos.x, c.x), ry = sc_sub_in(p[i].pos.y, c.y);
            p[i].old.x = sc_sub_in(p[i].old.x, sc_sub_in(v.x, sc_mul_small(ry, spin)));
            p[i].old.y = sc_sub_in(p[i].old.y, sc_add_in(v.y, sc_mul_small(rx, spin)));
        }
        return;
    }
    for (i = 0; i < body->npoints; i++) {
        vec2 r = v2_sub(p[i].pos, c);
        p[i].old = v2_sub(p[i].old, v2(sc_sub(v.x, sc_mul(spin, r.y)), sc_add(v.y, sc_mul(spin, r.x))));
    }
}

void world_push_rigid(sim_world *w, int b, vec2 v, scalar spin)
{
    push_about(w, &w->body[b], world_centre(w, b), v, spin);
}

/* Arms are measured in units of 256 world units so that their squares
 * stay small in Q16.16 (a 1280-unit arm squares to 25); a product by 1/256,
 * exact in every scalar, where a division is a library call on the M0. */
#define PER_ARM_UNIT SC_RATIO(1, 256)

void world_hit(sim_world *w, int b, int point, vec2 dv)
{
    const sim_body *body = &w->body[b];
    /* A body in a hand of infinite mass turns about the ball it holds. */
    int held = body_held(w, body);
    vec2 c = held ? w->pt[w->grabbed].pos : world_centre(w, b), r;
    scalar inertia = 0, torque, vmax = sc_mul_small(SIM_MAX_SPEED, w->scale);
    int i;
    /* No blow is faster than the speed cap makes any motion (and so none
     * can overflow the torque below: the stability maps found Q16.16's
     * breaking at blows of 24,000 units a frame). */
    dv = v2(sc_clamp(dv.x, sc_neg(vmax), vmax), sc_clamp(dv.y, sc_neg(vmax), vmax));
    /* The products are sc_mul_small's, 32-bit for arms under 512 units
     * (2 arm units) and blows within the speed cap: the same bits. */
    for (i = body->first_point; i < body->first_point + body->npoints; i++) {
        /* an arm within the window, its square under 25: no saturation */
        vec2 a = v2(sc_sub_in(w->pt[i].pos.x, c.x), sc_sub_in(w->pt[i].pos.y, c.y));
        a = v2(sc_mul_small(a.x, PER_ARM_UNIT), sc_mul_small(a.y, PER_ARM_UNIT));
        inertia = sc_add_in(inertia, sc_add_in(sc_mul_small(a.x, a.x), sc_mul_small(a.y, a.y)));
    }
    r = v2_sub(w->pt[body->first_point + point].pos, c);
    r = v2(sc_mul_small(r.x, PER_ARM_UNIT), sc_mul_small(r.y, PER_ARM_UNIT));
    /* r x (n dv), in arm units; the spin is that over I, over one more arm unit */
    torque = sc_mul(sc_sub(sc_mul_small(dv.y, r.x), sc_mul_small(dv.x, r.y)), SC_INT(body->npoints));
    push_about(w, body, c, held ? v2(0, 0) : dv, inertia > 0 ? sc_mul_small(sc_div(torque, inertia), PER_ARM_UNIT) : 0);
}
