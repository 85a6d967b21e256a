/* world.c: the physics of the toy, written once against scalar.h so that it
 * builds as Q16.16, float or double. Every formula is the original's (docs/toy.md). */
#include "world.h"
#include "config.h"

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
}

void world_grab(sim_world *w, int point, vec2 at)
{
    w->grabbed = (uint8_t)point;
    w->grab_at = at;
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

/* A point's coordinate on an axis (0: x, 1: y), to write each edge's
 * bounce once for both axes. */
static scalar *coord(vec2 *v, int axis) { return axis ? &v->y : &v->x; }

/* Bounce p's coordinate on `axis` off the edge at `edge` (lo: the point
 * must stay at or above it; otherwise at or below). Time of impact, as the
 * original does: put the point where its path met the edge, and reflect
 * the motion by reflecting the old position. Returns the impact speed, 0 if
 * none. */
static scalar bounce(sim_point *p, int axis, scalar edge, int lo, scalar slow)
{
    scalar *pos = coord(&p->pos, axis), *old = coord(&p->old, axis);
    scalar *opos = coord(&p->pos, !axis), *oold = coord(&p->old, !axis);
    scalar v = sc_sub(*pos, *old);
    scalar ov = sc_sub(*opos, *oold);
    int crossed = lo ? *pos < edge : *pos > edge;
    if (!crossed) return 0;
    /* Fraction of the step taken before touching; a point that started
     * beyond the edge (pushed there by relaxation) is taken as touching now. */
    if (lo ? *old >= edge : *old <= edge) {
        scalar t = sc_div_frac(sc_sub(*old, edge), sc_sub(*old, *pos));
        *opos = sc_add(*oold, sc_mul(ov, t));
    }
    *pos = edge;
    *oold = sc_sub(*opos, ov);   /* the other axis keeps its motion */
    /* Reflected: edge - (-v). Slower than `slow` (a resting ball sinking by
     * one frame's gravity), the impact is inelastic instead, as in most
     * engines: reflecting it would make a resting ball hop forever by a
     * hair, and the relaxation turn the hops into creep. */
    *old = sc_sub(v, slow) < 0 && sc_add(v, slow) > 0 ? edge : sc_add(edge, v);
    return v < 0 ? sc_neg(v) : v;
}

/* The points below index n, as a mask (the pool has at most 32). */
#define POINT_MASK(n) ((n) >= 32 ? 0xFFFFFFFFu : (1u << (n)) - 1u)
_Static_assert(POOL_POINTS <= 32, "a step marks heavy points in a 32-bit mask");

static scalar collide(sim_point *p, scalar slow)
{
    scalar r = p->radius;
    scalar hx, hy;
    if (sc_between(p->pos.x, r, sc_sub_in(SC_INT(WORLD_W), r)) &&
        sc_between(p->pos.y, r, sc_sub_in(SC_INT(WORLD_H), r)))
        return 0; /* the common case: nothing crossed */
    hy = bounce(p, 1, r, 1, slow);
    hy = sc_max(hy, bounce(p, 1, sc_sub(SC_INT(WORLD_H), r), 0, slow));
    hx = bounce(p, 0, r, 1, slow);
    hx = sc_max(hx, bounce(p, 0, sc_sub(SC_INT(WORLD_W), r), 0, slow));
    return sc_max(hx, hy);
}

/* The window shrunk by the largest ball in it: a point in it is inside the
 * window whatever its radius. The relaxation's common case, away from the
 * edges, needs no more than that test. */
typedef struct { scalar lo, right, top; } inner_box;

static inner_box inner_of(const sim_world *w)
{
    inner_box in;
    scalar r = w->widest;
    in.lo = r;
    in.right = sc_sub(SC_INT(WORLD_W), r);
    in.top = sc_sub(SC_INT(WORLD_H), r);
    return in;
}

/* The nearest position to q with p's ball wholly inside the window. */
static inline Q16_INLINE vec2 inside(const sim_point *p, vec2 q)
{
    scalar r = p->radius;
    return v2(sc_clamp(q.x, r, sc_sub_in(SC_INT(WORLD_W), r)), sc_clamp(q.y, r, sc_sub_in(SC_INT(WORLD_H), r)));
}

/* The exact correction of link l (see relax_links): c v as
 * v (|v| - d) / |v| with one rounding (sc_muldiv), a square root and two
 * divisions. Coincident points give no direction to push along: they are
 * pushed apart along one of the link's own, the same in every build (a
 * stick of no length would otherwise stay so for good). 0 for a link of
 * no length at rest. */
static Q16_NOINLINE int exact_correction(const sim_link *l, scalar r, scalar vx, scalar vy, scalar *cx, scalar *cy)
{
    scalar len = v2_len(v2(vx, vy)), k;
    if (len == 0) {
        /* A direction of the link's own, from its point indices, so that a
         * body collapsed to one point opens out instead of onto a line. */
        uint32_t angle = ((uint32_t)l->a * 40503u + (uint32_t)l->b * 9973u) & (Q16_TURN - 1u);
        k = sc_neg(sc_half(sc_mul(r, l->rest)));
        *cx = sc_mul(k, sc_cos(angle));
        *cy = sc_mul(k, sc_sin(angle));
        return l->rest != 0;
    }
    k = sc_half(sc_mul(r, sc_sub(len, l->rest)));
    *cx = sc_muldiv(vx, k, len);
    *cy = sc_muldiv(vy, k, len);
    return 1;
}

/* correct_at_edges across one axis: ends a and b, each held to its
 * [lo, hi]; what a could not move, b moves instead. */
static inline Q16_INLINE void edge_axis(scalar *a, scalar *b, scalar lo0, scalar hi0, scalar lo1, scalar hi1)
{
    scalar held = sc_sub_in(sc_clamp(*a, lo0, hi0), *a), nb = sc_add_in(*b, held), cb = sc_clamp(nb, lo1, hi1);
    *b = cb;
    *a = sc_clamp(sc_add_in(sc_add_in(*a, held), sc_sub_in(cb, nb)), lo0, hi0);
}

/* A link update near the edges, after the plain one put p0 and p1 where
 * the correction takes them. The window is a wall of infinite mass: what
 * an end could not move into it, the other end moves instead, so a body
 * pressed against an edge still gets its full correction (and every ball
 * stays inside). With both ends inside, this changes nothing. Sums of
 * coordinates and corrections stay far inside the scalar's range. */
static Q16_NOINLINE void correct_at_edges_now(sim_point *p0, sim_point *p1)
{
    scalar r0 = p0->radius, r1 = p1->radius;
    scalar x0 = sc_sub_in(SC_INT(WORLD_W), r0), x1 = sc_sub_in(SC_INT(WORLD_W), r1);
    scalar y0 = sc_sub_in(SC_INT(WORLD_H), r0), y1 = sc_sub_in(SC_INT(WORLD_H), r1);
    /* Each axis on its own, and not at all where both ends are inside
     * across it. */
    if (!sc_between(p0->pos.x, r0, x0) || !sc_between(p1->pos.x, r1, x1))
        edge_axis(&p0->pos.x, &p1->pos.x, r0, x0, r1, x1);
    if (!sc_between(p0->pos.y, r0, y0) || !sc_between(p1->pos.y, r1, y1))
        edge_axis(&p0->pos.y, &p1->pos.y, r0, y0, r1, y1);
}

/* Whether p's ball is wholly inside the window, above the floor first. */
static inline Q16_INLINE int within_window(const sim_point *p)
{
    scalar r = p->radius;
    return p->pos.y >= r && p->pos.x >= r && p->pos.x <= sc_sub_in(SC_INT(WORLD_W), r) &&
           p->pos.y <= sc_sub_in(SC_INT(WORLD_H), r);
}

/* Near an edge by the inner box (shrunk by the widest ball) is mostly no
 * more than a body lying on the floor, both ends inside: that is tested
 * first, in a function small enough to save few registers on its way in. */
static Q16_NOINLINE void correct_at_edges(sim_point *p0, sim_point *p1)
{
    if (!within_window(p0) || !within_window(p1)) correct_at_edges_now(p0, p1);
}

/* A link with one end held (the pointer's grab: infinite mass): the other
 * end takes the whole correction, and stays in the window. c is the share
 * p0 would lose and p1 gain. */
static Q16_NOINLINE void relax_held(sim_point *p0, sim_point *p1, int p0_held, scalar cx, scalar cy)
{
    sim_point *free = p0_held ? p1 : p0;
    scalar kx = sc_add_in(cx, cx), ky = sc_add_in(cy, cy);
    if (!p0_held) {
        kx = sc_neg(kx);
        ky = sc_neg(ky);
    }
    free->pos = inside(free, v2(sc_add_in(free->pos.x, kx), sc_add_in(free->pos.y, ky)));
}

/* How the passes of one step treat a link (world_solve fills it in). */
typedef struct {
    const inner_box *in;
    int fast;         /* the fast solve first */
    int held;         /* the point a pointer holds, or -1 */
    uint32_t contact; /* bit i: point i is at a wall this step */
    uint32_t heavy;   /* the same, when they weigh more (wall_mass) */
    scalar light, weight; /* shares of 2c a light and a heavy end take */
    int project;      /* WALLS_EACH_PASS: no edge test per link */
    scalar residual;  /* the extra passes' threshold, units per step */
    scalar over;      /* over-relaxation: each correction times this; 0: none */
} relax_how;

/* One link, every way the solver can take it: held ends, heavy ends,
 * walls after the pass. Out of line: the plain passes below take the
 * common case. */
static Q16_NOINLINE void relax_general(sim_world *w, const sim_link *l, const relax_how *h, scalar cx, scalar cy)
{
    sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
    int h0 = (int)(h->heavy >> l->a & 1u), h1 = (int)(h->heavy >> l->b & 1u);
    scalar k0 = SC_INT(1), k1 = SC_INT(1);
    if (h->held >= 0 && (l->a == h->held || l->b == h->held)) {
        relax_held(p0, p1, l->a == h->held, cx, cy);
        return;
    }
    if (h0 != h1) { /* one end at a wall: it weighs more (wall_mass) */
        k0 = h0 ? h->weight : h->light;
        k1 = h1 ? h->weight : h->light;
    }
    p0->pos = v2(sc_sub_in(p0->pos.x, sc_mul(cx, k0)), sc_sub_in(p0->pos.y, sc_mul(cy, k0)));
    p1->pos = v2(sc_add_in(p1->pos.x, sc_mul(cx, k1)), sc_add_in(p1->pos.y, sc_mul(cy, k1)));
    if (!h->project) correct_at_edges(p0, p1);
}

/* One Gauss-Seidel pass over links [l, end) (docs/toy.md):
 * c = r (1 - d/|v|), p0 -= c v / 2, p1 += c v / 2, with v = p0 - p1.
 * Fast, while the link is within about 12% of its length: with
 * e = |v|^2 / d^2 - 1, 1 - d/|v| = 1 - (1 + e)^(-1/2) = e/2 - 3e^2/8 + ...,
 * and the first term alone, c = r e / 2, needs only products, with 1/d
 * kept per link (scalar.h). It has the exact solve's zero and sign, so the
 * passes still converge to the rest length; a stretch d (1 + s) becomes
 * about d (1 - 3 s^2 / 2) in one pass instead of d. Past its reach, the
 * exact solve. The rare paths are out of line, so that the common one keeps
 * its values in the registers of a small core. Returns whether any end
 * moved by more than `still` in a coordinate. */
static inline Q16_INLINE int relax_run(sim_world *w, const sim_link *l, const sim_link *end, int fast,
                                       const inner_box *in, scalar still, int held, scalar over)
{
    scalar least = sc_neg(still);
    int moved = 0;
    for (; l < end; l++) {
        sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
        /* Points are inside the window and corrections shorter than the
         * link, so these sums cannot leave the scalar's range (sc_add_in). */
        scalar vx = sc_sub_in(p0->pos.x, p1->pos.x), vy = sc_sub_in(p0->pos.y, p1->pos.y);
        scalar cx, cy, r = over ? over : l->restitution;
        int out;
        if (!(fast && link_fast(vx, vy, l->inv_rest, r, &cx, &cy)) && !exact_correction(l, r, vx, vy, &cx, &cy))
            continue;
        if (held >= 0 && (l->a == held || l->b == held)) {
            moved = moved || !sc_between(cx, least, still) || !sc_between(cy, least, still);
            relax_held(p0, p1, l->a == held, cx, cy);
            continue;
        }
        /* The common case: both ends stay in the inner box. Moved first and
         * checked after, one axis at a time, which keeps few values live. */
        p0->pos.x = sc_sub_in(p0->pos.x, cx);
        p1->pos.x = sc_add_in(p1->pos.x, cx);
        out = !sc_between(p0->pos.x, in->lo, in->right) || !sc_between(p1->pos.x, in->lo, in->right);
        p0->pos.y = sc_sub_in(p0->pos.y, cy);
        p1->pos.y = sc_add_in(p1->pos.y, cy);
        out = out || !sc_between(p0->pos.y, in->lo, in->top) || !sc_between(p1->pos.y, in->lo, in->top);
        moved = moved || !sc_between(cx, least, still) || !sc_between(cy, least, still);
        if (out) correct_at_edges(p0, p1);
    }
    return moved;
}

/* The passes of every frame: no end held, so no test for one. over, when
 * not 0, is every link's r instead of its own (successive over-relaxation
 * of the sticks: each correction times over). */
static int relax_links(sim_world *w, const sim_link *l, const sim_link *end, int fast, const inner_box *in,
                       scalar still, scalar over)
{
    return relax_run(w, l, end, fast, in, still, -1, over);
}

/* The passes while the pointer holds point `held`. */
static Q16_NOINLINE int relax_links_held(sim_world *w, const sim_link *l, const sim_link *end, int fast,
                                         const inner_box *in, scalar still, int held)
{
    return relax_run(w, l, end, fast, in, still, held, 0);
}

/* relax_run for the methods (world.h): n links from l, forwards (dir 1)
 * or backwards (dir -1), each correction over-relaxed if asked; `general`
 * sends every link through relax_general (held, heavy or projected ends). */
static inline Q16_INLINE int method_run(sim_world *w, const sim_link *l, int n, int dir, const relax_how *h,
                                        scalar still, int general)
{
    scalar least = sc_neg(still);
    const inner_box *in = h->in;
    int moved = 0, fast = h->fast;
    for (; n > 0; n--, l += dir) {
        sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
        /* Points are inside the window and corrections shorter than the
         * link, so these sums cannot leave the scalar's range (sc_add_in). */
        scalar vx = sc_sub_in(p0->pos.x, p1->pos.x), vy = sc_sub_in(p0->pos.y, p1->pos.y);
        scalar cx, cy, r = h->over ? h->over : l->restitution;
        int out;
        if (!(fast && link_fast(vx, vy, l->inv_rest, r, &cx, &cy)) && !exact_correction(l, r, vx, vy, &cx, &cy))
            continue;
        if (general) {
            moved = moved || !sc_between(cx, least, still) || !sc_between(cy, least, still);
            relax_general(w, l, h, cx, cy);
            continue;
        }
        /* The common case: both ends stay in the inner box. Moved first and
         * checked after, one axis at a time, which keeps few values live. */
        p0->pos.x = sc_sub_in(p0->pos.x, cx);
        p1->pos.x = sc_add_in(p1->pos.x, cx);
        out = !sc_between(p0->pos.x, in->lo, in->right) || !sc_between(p1->pos.x, in->lo, in->right);
        p0->pos.y = sc_sub_in(p0->pos.y, cy);
        p1->pos.y = sc_add_in(p1->pos.y, cy);
        out = out || !sc_between(p0->pos.y, in->lo, in->top) || !sc_between(p1->pos.y, in->lo, in->top);
        moved = moved || !sc_between(cx, least, still) || !sc_between(cy, least, still);
        if (out) correct_at_edges(p0, p1);
    }
    return moved;
}

/* The methods' passes, either way round: through relax_general, or not. */
static Q16_NOINLINE int relax_links_general(sim_world *w, const sim_link *l, int n, int back, const relax_how *h,
                                            scalar still)
{
    return back ? method_run(w, l + n - 1, n, -1, h, still, 1) : method_run(w, l, n, 1, h, still, 1);
}

static Q16_NOINLINE int relax_links_plain(sim_world *w, const sim_link *l, int n, int back, const relax_how *h,
                                          scalar still)
{
    return back ? method_run(w, l + n - 1, n, -1, h, still, 0) : method_run(w, l, n, 1, h, still, 0);
}

/* One pass over n links from l; the plain path where it can. */
static int relax_pass(sim_world *w, const sim_link *l, int n, int back, const relax_how *h, scalar still,
                      int general)
{
    return general ? relax_links_general(w, l, n, back, h, still) : relax_links_plain(w, l, n, back, h, still);
}

/* Shock propagation (Guendelman et al. 2003, for stacks): the balls at a
 * wall this step (at_walls) are level 0, their neighbours along sticks 1, and
 * so on; one pass then solves the sticks level by level from the wall
 * outwards, the end nearer the wall as if of infinite mass, so that the
 * wall's push reaches the far end of the body in a single pass instead of
 * a share of it per pass. Links between ends of one level share as usual. */
#define LEVEL_NONE 255u
static int levels_of(const sim_body *body, const sim_link *sticks, int n, uint32_t heavy, uint8_t *level)
{
    const sim_link *l, *end = sticks + n;
    int i, changed = 1, deepest = 0;
    for (i = 0; i < body->npoints; i++)
        level[i] = heavy >> (body->first_point + i) & 1u ? 0 : LEVEL_NONE;
    while (changed) { /* Bellman-Ford: a few sweeps for a body this size */
        changed = 0;
        for (l = sticks; l < end; l++) {
            uint8_t *la = &level[l->a - body->first_point], *lb = &level[l->b - body->first_point];
            if (*la != LEVEL_NONE && *la + 1 < *lb) *lb = (uint8_t)(*la + 1), changed = 1;
            if (*lb != LEVEL_NONE && *lb + 1 < *la) *la = (uint8_t)(*lb + 1), changed = 1;
            if (*la != LEVEL_NONE && *la > deepest) deepest = *la;
            if (*lb != LEVEL_NONE && *lb > deepest) deepest = *lb;
        }
    }
    return deepest;
}

static Q16_NOINLINE int shock_pass(sim_world *w, const sim_body *body, const sim_link *sticks, int n,
                                   uint32_t heavy, int fast, scalar still)
{
    uint8_t level[POOL_POINTS];
    const sim_link *l, *end = sticks + n;
    scalar least = sc_neg(still);
    int at, moved = 0, deepest = levels_of(body, sticks, n, heavy, level);
    for (at = 0; at <= deepest; at++)
        for (l = sticks; l < end; l++) {
            sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
            int la = level[l->a - body->first_point], lb = level[l->b - body->first_point];
            scalar vx = sc_sub_in(p0->pos.x, p1->pos.x), vy = sc_sub_in(p0->pos.y, p1->pos.y), cx, cy;
            if ((la < lb ? la : lb) != at) continue;
            if (!(fast && link_fast(vx, vy, l->inv_rest, l->restitution, &cx, &cy)) &&
                !exact_correction(l, l->restitution, vx, vy, &cx, &cy))
                continue;
            moved = moved || !sc_between(cx, least, still) || !sc_between(cy, least, still);
            if (la != lb) {
                relax_held(p0, p1, la < lb, cx, cy);
                continue;
            }
            p0->pos = v2(sc_sub_in(p0->pos.x, cx), sc_sub_in(p0->pos.y, cy));
            p1->pos = v2(sc_add_in(p1->pos.x, cx), sc_add_in(p1->pos.y, cy));
            correct_at_edges(p0, p1);
        }
    return moved;
}

/* The sticks in order of their nearer end's level, from the wall out. */
static int order_of(const sim_body *body, const sim_link *sticks, int n, uint32_t heavy, uint8_t *order)
{
    uint8_t level[POOL_POINTS];
    int at, i, k = 0, deepest = levels_of(body, sticks, n, heavy, level);
    for (at = 0; at <= deepest; at++)
        for (i = 0; i < n; i++) {
            int la = level[sticks[i].a - body->first_point], lb = level[sticks[i].b - body->first_point];
            if ((la < lb ? la : lb) == at) order[k++] = (uint8_t)i;
        }
    for (i = 0; i < n; i++) { /* sticks no wall reaches, as they come */
        int la = level[sticks[i].a - body->first_point], lb = level[sticks[i].b - body->first_point];
        if (la == LEVEL_NONE && lb == LEVEL_NONE) order[k++] = (uint8_t)i;
    }
    return k;
}

static Q16_NOINLINE int relax_ordered(sim_world *w, const sim_link *sticks, const uint8_t *order, int n, int back,
                                      const relax_how *h, scalar still)
{
    scalar least = sc_neg(still);
    int moved = 0, k;
    for (k = 0; k < n; k++) {
        const sim_link *l = &sticks[order[back ? n - 1 - k : k]];
        sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
        scalar vx = sc_sub_in(p0->pos.x, p1->pos.x), vy = sc_sub_in(p0->pos.y, p1->pos.y), cx, cy;
        if (!(h->fast && link_fast(vx, vy, l->inv_rest, l->restitution, &cx, &cy)) &&
            !exact_correction(l, l->restitution, vx, vy, &cx, &cy))
            continue;
        moved = moved || !sc_between(cx, least, still) || !sc_between(cy, least, still);
        relax_general(w, l, h, cx, cy);
    }
    return moved;
}

/* WALLS_EACH_PASS: every ball of the body put back inside the window. */
static void project_inside(sim_world *w, const sim_body *body)
{
    int i;
    for (i = body->first_point; i < body->first_point + body->npoints; i++) w->pt[i].pos = inside(&w->pt[i], w->pt[i].pos);
}

/* A point that moved by no more than SIM_SETTLE in a coordinate this frame
 * stays where it was. At rest, gravity and the rounding of the link solve
 * can otherwise settle into small cycles that never die out (creep; the
 * figures are in config.h). Motion this slow does not show. */
static void settle(sim_point *p, scalar hold)
{
    scalar dx = sc_sub(p->pos.x, p->old.x), dy = sc_sub(p->pos.y, p->old.y), r = p->radius;
    /* A bounce reflects the old position beyond the edge: never held there. */
    if (sc_between(dx, sc_neg(hold), hold) && sc_between(p->old.x, r, sc_sub(SC_INT(WORLD_W), r)))
        p->pos.x = p->old.x;
    if (sc_between(dy, sc_neg(hold), hold) && sc_between(p->old.y, r, sc_sub(SC_INT(WORLD_H), r)))
        p->pos.y = p->old.y;
}

/* What one Verlet step moves by: a frame's values, or a substep's. */
typedef struct {
    scalar gravity;   /* units per step per step, scaled */
    scalar damping;   /* share of the motion kept per step */
    scalar vmax;      /* the speed cap, units per step per axis, scaled */
    scalar slow;      /* impacts slower than this do not bounce, scaled */
    scalar still;     /* the relaxation's early stop, units per step */
    scalar still_ragdoll; /* the same for Woody */
    scalar settle;    /* motion per step held still */
    scalar rigid;     /* rigid_impact's threshold, units per step; 0: none */
    int steps;        /* steps a frame */
    int methods;      /* any of the methods of world.h is asked for */
} step_rates;

/* The solver's per-frame values for steps of 1/n frame: gravity acts n^2
 * times less per step, speeds and thresholds are n times less, and the
 * damping per step is 1 - (1 - d) / n (to first order in 1 - d, d^(1/n)).
 * One step a frame takes them as they are, with no division. */
static step_rates rates_of(const sim_world *w, const sim_solver *s, int n)
{
    step_rates r;
    r.gravity = sc_mul(s->gravity, w->scale);
    r.vmax = sc_mul(SIM_MAX_SPEED, w->scale);
    r.slow = sc_mul(SIM_BOUNCE_MIN, w->scale);
    r.damping = s->damping;
    r.still = s->still;
    r.still_ragdoll = s->still_ragdoll;
    r.settle = s->settle;
    r.rigid = sc_mul(s->rigid, w->scale);
    r.steps = n;
    r.methods = s->sweep != SWEEP_FORWARD || s->walls != WALLS_EACH_LINK || s->extra || s->shock != SHOCK_NONE ||
                s->wall_mass > 1;
    if (n > 1) {
        scalar ns = SC_INT(n);
        r.gravity = sc_div(r.gravity, sc_mul(ns, ns));
        r.vmax = sc_div(r.vmax, ns);
        r.slow = sc_div(r.slow, ns);
        r.still = sc_div(r.still, ns);
        r.still_ragdoll = sc_div(r.still_ragdoll, ns);
        r.settle = sc_div(r.settle, ns);
        r.rigid = sc_div(r.rigid, ns);
        r.damping = sc_sub(SC_INT(1), sc_div(sc_sub(SC_INT(1), r.damping), ns));
    }
    return r;
}

/* The over-relaxation of pass `it` of a body's sticks, 0 for none: none
 * with springs relaxed in every pass with the sticks, and none in a chain's
 * or a wheel's first pass. A chain at rest converges in that pass, plain,
 * and so rests as the plain passes keep it: over-relaxed from the first,
 * a Chain4 at rest crept 0.01 units in 10 s in Q16.16. Woody, who stands
 * on muscles, did not; his passes are over-relaxed from the first. */
static scalar over_of(const sim_solver *s, const sim_body *body, int it)
{
    if (s->springs == SPRINGS_EACH_PASS || (it == 0 && body->kind != BODY_RAGDOLL)) return 0;
    return s->over;
}

/* The passes of one body over its n sticks from `sticks` with the methods
 * of the solver (world.h): slower per link than the plain passes of
 * step(), which the firmware's solver takes. */
static Q16_NOINLINE void relax_methods(sim_world *w, const sim_solver *s, const step_rates *r, const sim_body *body,
                                       const sim_link *sticks, int nsticks, const relax_how *how, int general,
                                       int at_wall)
{
    uint8_t order[POOL_LINKS];
    int it, ordered = 0, passes = s->iterations + s->extra, shock = s->shock != SHOCK_NONE && at_wall;
    if (shock && s->shock == SHOCK_ORDER) ordered = order_of(body, sticks, nsticks, how->contact, order) == nsticks;
    if (shock && s->shock == SHOCK_FIRST) {
        shock_pass(w, body, sticks, nsticks, how->contact, how->fast, 0);
        w->solves = (uint16_t)(w->solves + nsticks);
    }
    for (it = 0; it < passes; it++) {
        /* The early stop; after the usual passes, the extra ones only
         * while a pass still moves an end by more than `residual`. */
        scalar base = body->kind == BODY_RAGDOLL ? r->still_ragdoll : r->still;
        scalar still = it + 1 == s->iterations && s->extra ? sc_max(base, how->residual) : base;
        int back = s->sweep == SWEEP_ALTERNATE && (it & 1), moved;
        w->solves = (uint16_t)(w->solves + nsticks);
        if (shock && s->shock == SHOCK_EVERY) moved = shock_pass(w, body, sticks, nsticks, how->contact, how->fast, still);
        else if (ordered) moved = relax_ordered(w, sticks, order, nsticks, back, how, still);
        else {
            relax_how pass = *how;
            pass.over = over_of(s, body, it);
            moved = relax_pass(w, sticks, nsticks, back, &pass, still, general);
        }
        if (how->project) project_inside(w, body);
        if (!moved) break;
    }
    /* After the passes, only where they left a residual. */
    if (shock && s->shock == SHOCK_LAST && it == passes) {
        shock_pass(w, body, sticks, nsticks, how->contact, how->fast, 0);
        w->solves = (uint16_t)(w->solves + nsticks);
    }
}

/* The balls at an edge after the collisions (put there by a bounce, or
 * resting on it) that hit it at `above` units per step or faster. */
static Q16_NOINLINE uint32_t at_walls(const sim_world *w, scalar above)
{
    scalar near = SC_RATIO(1, 256);
    uint32_t mask = 0;
    int i;
    for (i = 0; i < w->npoints; i++) {
        const sim_point *p = &w->pt[i];
        scalar rad = sc_add(p->radius, near), v = sc_max(sc_max(sc_sub(p->pos.x, p->old.x), sc_sub(p->old.x, p->pos.x)),
                                                          sc_max(sc_sub(p->pos.y, p->old.y), sc_sub(p->old.y, p->pos.y)));
        if (v >= above && !(sc_between(p->pos.x, rad, sc_sub(SC_INT(WORLD_W), rad)) &&
                            sc_between(p->pos.y, rad, sc_sub(SC_INT(WORLD_H), rad))))
            mask |= 1u << i;
    }
    return mask;
}

/* The relaxation of every body with the methods of the solver (world.h),
 * out of line: the plain passes of step() take the firmware's frames. */
static Q16_NOINLINE void relax_with_methods(sim_world *w, const sim_solver *s, const step_rates *r,
                                            const inner_box *in)
{
    relax_how how;
    scalar per_step = SC_INT(r->steps);
    int b;
    /* Masses m and k m: the heavy end takes 2 / (k + 1) of 2c, the light
     * one 2 k / (k + 1); WALL_MASS_INFINITE leaves the heavy end still. */
    how.weight = s->wall_mass >= WALL_MASS_INFINITE ? 0 : sc_div(SC_INT(2), SC_INT(s->wall_mass + 1));
    how.light = sc_sub(SC_INT(2), how.weight);
    how.residual = sc_div(s->residual, per_step);
    how.over = 0; /* each pass's: over_of */
    how.contact = s->wall_mass > 1 || s->shock != SHOCK_NONE
                      ? at_walls(w, sc_div(sc_mul(s->heavy_above, w->scale), per_step)) : 0;
    how.heavy = s->wall_mass > 1 ? how.contact : 0;
    how.in = in;
    how.fast = s->solve == LINK_FAST;
    how.held = w->grabbed == WORLD_NONE ? -1 : w->grabbed;
    how.project = s->walls == WALLS_EACH_PASS;
    for (b = 0; b < w->nbodies; b++) {
        const sim_body *body = &w->body[b];
        const sim_link *first = &w->ln[body->first_link], *sticks = first + body->nsprings;
        uint32_t mine = POINT_MASK(body->first_point + body->npoints) & ~POINT_MASK(body->first_point);
        int held = w->grabbed >= body->first_point && w->grabbed < body->first_point + body->npoints;
        if (s->springs == SPRINGS_EACH_PASS) sticks = first;
        else if (held) relax_links_held(w, first, sticks, how.fast, in, 0, w->grabbed);
        else relax_links(w, first, sticks, how.fast, in, 0, 0);
        w->solves = (uint16_t)(w->solves + (sticks - first));
        relax_methods(w, s, r, body, sticks, body->nlinks - (int)(sticks - first), &how,
                      held || (how.heavy & mine) != 0 || how.project, (how.contact & mine) != 0);
    }
}

/* Woody's impact as a rigid body's, before the passes. A body of 14 balls
 * that meets a wall with its head or a foot is stopped there, in the
 * collision, by that ball alone, while the rest come on; Gauss-Seidel
 * passes then move that through the body a share a pass, and 12 leave his
 * bones up to 2.4 units short (README). A rigid body would be stopped
 * whole in that step. So: the body's motion this step is fitted as a rigid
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
    om = spin < (1 << 23) && spin > -(1 << 23) ? spin * 256 / inertia : (int32_t)((int64_t)spin * 256 / inertia);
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
                int32_t size = (axis ? WORLD_H : WORLD_W) * 256, r = q->r, e, arm, depth, den, part, shift, turn;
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
        p[i].pos = inside(&p[i], v2_add(before[i], u));
    }
}

/* Woody's collisions: as every body's, and then his rigid impact, but only
 * when some ball is near enough a wall for a rigid motion of the body this
 * step to carry it `least` into it: within twice the largest motion of a
 * ball along an axis (the fit's turn can take an end further than the
 * ball itself went) and `least` of it. Woody at rest, or in the air,
 * stops at that. */
static Q16_NOINLINE void collide_rigid(sim_world *w, sim_body *body, const step_rates *rates)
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
        if (WORLD_W * 256 - r - x < gx) gx = WORLD_W * 256 - r - x;
        if (WORLD_H * 256 - r - y < gy) gy = WORLD_H * 256 - r - y;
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
        body->hit = sc_max(body->hit, collide(&p[i], rates->slow));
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

/* One Verlet step of the world with its collisions and relaxation. The
 * bodies' fastest impacts add to body->hit. */
static void step(sim_world *w, const sim_solver *s, const step_rates *r)
{
    int fast = s->solve == LINK_FAST;
    scalar vmax = r->vmax, least = sc_neg(vmax);
    inner_box in;
    int i, b, it;

    for (i = 0; i < w->npoints; i++) {
        /* Verlet with friction (the original): s' = s + 0.99 (s - s_old) + a,
         * the motion capped per axis. The damping product rounds towards
         * zero so that motion dies out exactly. */
        sim_point *p = &w->pt[i];
        vec2 d = v2_sub(p->pos, p->old);
        d = v2(sc_clamp(d.x, least, vmax), sc_clamp(d.y, least, vmax));
        p->old = p->pos;
        p->pos.x = sc_add(p->pos.x, sc_mul_damp(d.x, r->damping));
        p->pos.y = sc_sub(sc_add(p->pos.y, sc_mul_damp(d.y, r->damping)), r->gravity);
    }
    /* A held point goes where it is held, inside the window, as fast as the
     * speed cap lets any point go (a pointer can jump across the window in
     * a frame; what the ball pulls could not follow). pos - old is then its
     * motion, which a release keeps. */
    if (w->grabbed != WORLD_NONE) {
        sim_point *p = &w->pt[w->grabbed];
        vec2 to = inside(p, w->grab_at);
        p->pos = v2(sc_add(p->old.x, sc_clamp(sc_sub(to.x, p->old.x), least, vmax)),
                    sc_add(p->old.y, sc_clamp(sc_sub(to.y, p->old.y), least, vmax)));
    }
    for (b = 0; b < w->nbodies; b++) {
        sim_body *body = &w->body[b];
        int held = w->grabbed >= body->first_point && w->grabbed < body->first_point + body->npoints;
        if (r->rigid > 0 && body->kind == BODY_RAGDOLL && !held) {
            collide_rigid(w, body, r);
            continue;
        }
        for (i = body->first_point; i < body->first_point + body->npoints; i++)
            body->hit = sc_max(body->hit, collide(&w->pt[i], r->slow));
    }
    in = inner_of(w);
    if (r->methods)
        relax_with_methods(w, s, r, &in);
    else
        /* Bodies share no links, so relaxing them one after another is the
         * same Gauss-Seidel sweep as interleaving their passes. */
        for (b = 0; b < w->nbodies; b++) {
            const sim_body *body = &w->body[b];
            const sim_link *first = &w->ln[body->first_link], *end = first + body->nlinks;
            const sim_link *sticks = first + body->nsprings;
            int held = w->grabbed >= body->first_point && w->grabbed < body->first_point + body->npoints;
            scalar still = body->kind == BODY_RAGDOLL ? r->still_ragdoll : r->still;
            if (s->springs == SPRINGS_EACH_PASS) sticks = first;
            else if (held) relax_links_held(w, first, sticks, fast, &in, 0, w->grabbed);
            else relax_links(w, first, sticks, fast, &in, 0, 0);
            w->solves = (uint16_t)(w->solves + (sticks - first));
            for (it = 0; it < s->iterations; it++) {
                w->solves = (uint16_t)(w->solves + (end - sticks));
                if (!(held ? relax_links_held(w, sticks, end, fast, &in, still, w->grabbed)
                           : relax_links(w, sticks, end, fast, &in, still, over_of(s, body, it))))
                    break;
            }
        }
    for (i = 0; i < w->npoints; i++)
        if (i != w->grabbed) settle(&w->pt[i], r->settle);
}

void world_solve(sim_world *w, const sim_solver *s)
{
    int b, k, n = s->substeps > 1 ? s->substeps : 1;
    step_rates r = rates_of(w, s, n);
    for (b = 0; b < w->nbodies; b++) w->body[b].hit = 0;
    w->solves = 0;
    for (k = 0; k < n; k++) step(w, s, &r);
    /* Impacts in units per frame, whatever the step. */
    if (n > 1)
        for (b = 0; b < w->nbodies; b++) w->body[b].hit = sc_mul(w->body[b].hit, SC_INT(n));
}

sim_solver world_solver(int iterations)
{
    sim_solver s = { (uint8_t)iterations, SIM_LINK_SOLVE, SIM_SPRINGS, 1, SIM_CONVERGED, SIM_GRAVITY, SIM_DAMPING,
                     SIM_SETTLE, SIM_SWEEP, SIM_WALLS, SIM_WALL_MASS, SIM_EXTRA, SIM_HEAVY_ABOVE, SIM_RESIDUAL, SIM_SHOCK, SIM_OVER, SIM_RIGID, SIM_CONVERGED_RAGDOLL };
    return s;
}

void world_step(sim_world *w, int iterations)
{
    sim_solver s = world_solver(iterations);
    world_solve(w, &s);
}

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
    vec2 c = world_centre(w, b), r;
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
    push_about(w, body, c, dv, inertia > 0 ? sc_mul_small(sc_div(torque, inertia), PER_ARM_UNIT) : 0);
}
