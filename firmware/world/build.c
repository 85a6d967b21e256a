/* build.c: the world's builders (a body, its points, its links) and the
 * hand that grabs a point and lets it go. */
#include "internal.h"

void world_clear(sim_world *w, scalar scale)
{
    w->npoints = 0;
    w->nlinks = 0;
    w->nbodies = 0;
    w->scale = scale;
    w->solves = 0;
    w->widest = 0;
    w->grabbed = WORLD_NONE;
    w->grab_at = v2(0, 0);
    w->hand.kind = SIM_HAND;
    w->hand.accel = SIM_HAND_ACCEL;
    w->hand.passes = SIM_HAND_PASSES;
    w->hand.yielding = 0;
    w->hand.strained = 0;
    w->hand.motion = v2(0, 0);
}

void world_grab(sim_world *w, int point, vec2 at)
{
    /* The hand takes the motion of the ball's body, its centre's: the
     * ball's own, in a body that turns or a ball that bounced off a wall,
     * can be far from the rest's, which a hand of infinite mass would
     * then stop in a frame. */
    if (w->grabbed != point) w->hand.motion = world_centre_velocity(w, world_body_of(w, point));
    w->grabbed = (uint8_t)point;
    w->grab_at = at;
}

int world_body_of(const sim_world *w, int point)
{
    int b = 0;
    while (b + 1 < w->nbodies && point >= w->body[b + 1].first_point) b++;
    return b;
}

void world_release(sim_world *w) { w->grabbed = WORLD_NONE; }

void world_begin_body(sim_world *w, body_kind kind)
{
    sim_body *b = &w->body[w->nbodies++];
    b->first_point = w->npoints;
    b->npoints = 0;
    b->first_link = w->nlinks;
    b->nlinks = 0;
    b->nsprings = 0;
    b->kind = (uint8_t)kind;
    b->hit = 0;
}

uint8_t world_add_point(sim_world *w, vec2 p, scalar radius)
{
    sim_point *q = &w->pt[w->npoints];
    q->pos = p;
    q->old = p;
    q->radius = radius;
    w->widest = sc_max(w->widest, radius);
    w->body[w->nbodies - 1].npoints++;
    return w->npoints++;
}

void world_add_link(sim_world *w, uint8_t a, uint8_t b, scalar restitution)
{
    sim_link *l = &w->ln[w->nlinks++];
    sim_body *body = &w->body[w->nbodies - 1];
    /* A body lists its springs first (scene.c builds them so); a spring
     * after a stick would be relaxed as a stick. */
    l->kind = restitution < STICK_RESTITUTION ? LINK_SPRING : LINK_STICK;
    if (l->kind == LINK_SPRING && body->nsprings == body->nlinks) body->nsprings++;
    l->a = a;
    l->b = b;
    l->rest = v2_len(v2_sub(w->pt[a].pos, w->pt[b].pos));
    l->inv_rest = link_inv_of(l->rest);
    l->restitution = restitution;
    body->nlinks++;
}
