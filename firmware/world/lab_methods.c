/* lab_methods.c: the methods the lab weighs against the plain passes
 * (world.h sim_solver, config.h): walls in each pass (Jakobsen's), a wall's
 * mass, shock propagation, passes ordered from the wall out, alternate
 * sweeps and extra passes. Built only for the lab and its tests, with
 * WORLD_LAB_METHODS (the Makefile's lab configurations); the firmware's
 * frames take passes.c alone. */
#undef WORLD_LAB_METHODS
#define WORLD_LAB_METHODS 1
#include "internal.h"

/* How the passes of one step treat a link (lab_relax fills it in). */
typedef struct {
    const inner_box *in;
    int fast;         /* the fast solve first */
    int grabbed;      /* the point a pointer holds, or -1 */
    uint32_t contact; /* bit i: point i is at a wall this step */
    uint32_t heavy;   /* the same, when they weigh more (wall_mass) */
    scalar light, weight; /* shares of 2c a light and a heavy end take */
    int project;      /* WALLS_EACH_PASS: no edge test per link */
    scalar residual;  /* the extra passes' threshold, units per step */
    scalar over;      /* over-relaxation: each correction times this; 0: none */
} lab_how;

/* One link, every way the methods can take it: a grabbed end, heavy ends,
 * walls after the pass. */
static Q16_NOINLINE void lab_link_update(sim_world *w, const sim_link *l, const lab_how *h, scalar cx, scalar cy)
{
    sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
    int h0 = (int)(h->heavy >> l->a & 1u), h1 = (int)(h->heavy >> l->b & 1u);
    scalar k0 = SC_INT(1), k1 = SC_INT(1);
    if (h->grabbed >= 0 && (l->a == h->grabbed || l->b == h->grabbed)) {
        link_update_held(p0, p1, l->a == h->grabbed, cx, cy);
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

/* One pass over n links from l, forwards (dir 1) or backwards (dir -1),
 * each correction over-relaxed if asked; `general` sends every link
 * through lab_link_update (grabbed, heavy or projected ends). */
static inline Q16_INLINE int lab_run_pass(sim_world *w, const sim_link *l, int n, int dir, const lab_how *h,
                                          scalar still, int general)
{
    scalar least = sc_neg(still);
    int moved = 0;
    for (; n > 0; n--, l += dir) {
        sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
        scalar cx, cy;
        if (!link_correction(l, p0, p1, h->fast, h->over ? h->over : l->restitution, &cx, &cy)) continue;
        moved = moved || moves_more(cx, cy, least, still);
        if (general) lab_link_update(w, l, h, cx, cy);
        else link_update(p0, p1, h->in, cx, cy);
    }
    return moved;
}

/* The two kinds of pass, either way round: through lab_link_update, or
 * the plain update. */
static Q16_NOINLINE int lab_pass_general(sim_world *w, const sim_link *l, int n, int back, const lab_how *h,
                                         scalar still)
{
    return back ? lab_run_pass(w, l + n - 1, n, -1, h, still, 1) : lab_run_pass(w, l, n, 1, h, still, 1);
}

static Q16_NOINLINE int lab_pass_plain(sim_world *w, const sim_link *l, int n, int back, const lab_how *h,
                                       scalar still)
{
    return back ? lab_run_pass(w, l + n - 1, n, -1, h, still, 0) : lab_run_pass(w, l, n, 1, h, still, 0);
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

static Q16_NOINLINE int lab_pass_shock(sim_world *w, const sim_body *body, const sim_link *sticks, int n,
                                       const lab_how *h, scalar still)
{
    uint8_t level[POOL_POINTS];
    const sim_link *l, *end = sticks + n;
    scalar least = sc_neg(still);
    int at, moved = 0, deepest = levels_of(body, sticks, n, h->contact, level);
    for (at = 0; at <= deepest; at++)
        for (l = sticks; l < end; l++) {
            sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
            int la = level[l->a - body->first_point], lb = level[l->b - body->first_point];
            scalar cx, cy;
            if ((la < lb ? la : lb) != at) continue;
            if (!link_correction(l, p0, p1, h->fast, l->restitution, &cx, &cy)) continue;
            moved = moved || moves_more(cx, cy, least, still);
            if (la != lb) link_update_held(p0, p1, la < lb, cx, cy);
            else link_update(p0, p1, h->in, cx, cy);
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

static Q16_NOINLINE int lab_pass_ordered(sim_world *w, const sim_link *sticks, const uint8_t *order, int n, int back,
                                         const lab_how *h, scalar still)
{
    scalar least = sc_neg(still);
    int moved = 0, k;
    for (k = 0; k < n; k++) {
        const sim_link *l = &sticks[order[back ? n - 1 - k : k]];
        scalar cx, cy;
        if (!link_correction(l, &w->pt[l->a], &w->pt[l->b], h->fast, l->restitution, &cx, &cy)) continue;
        moved = moved || moves_more(cx, cy, least, still);
        lab_link_update(w, l, h, cx, cy);
    }
    return moved;
}

/* WALLS_EACH_PASS: every ball of the body put back inside the window. */
static void project_inside(sim_world *w, const sim_body *body)
{
    int i;
    for (i = body->first_point; i < body->first_point + body->npoints; i++)
        w->pt[i].pos = clamp_to_window(&w->pt[i], w->pt[i].pos);
}

/* One of the passes of lab_body_passes: shock, ordered, or in link order
 * (either way round, through lab_link_update where `general`). */
static int lab_pass(sim_world *w, const sim_solver *s, const sim_body *body, const sim_link *sticks, int nsticks,
                    const lab_how *how, const uint8_t *order, int it, scalar still, int general, int shock,
                    int ordered)
{
    int back = s->sweep == SWEEP_ALTERNATE && (it & 1);
    lab_how pass = *how;
    if (shock && s->shock == SHOCK_EVERY) return lab_pass_shock(w, body, sticks, nsticks, how, still);
    if (ordered) return lab_pass_ordered(w, sticks, order, nsticks, back, how, still);
    pass.over = over_of(s, body, it);
    return general ? lab_pass_general(w, sticks, nsticks, back, &pass, still)
                   : lab_pass_plain(w, sticks, nsticks, back, &pass, still);
}

/* The passes of one body over its n sticks from `sticks` with the methods
 * of the solver (world.h). */
static Q16_NOINLINE void lab_body_passes(sim_world *w, const sim_solver *s, const step_rates *r,
                                         const sim_body *body, const sim_link *sticks, int nsticks,
                                         const lab_how *how, int general, int at_wall)
{
    uint8_t order[POOL_LINKS];
    int it, ordered = 0, passes = s->iterations + s->extra, shock = s->shock != SHOCK_NONE && at_wall;
    if (shock && s->shock == SHOCK_ORDER) ordered = order_of(body, sticks, nsticks, how->contact, order) == nsticks;
    if (shock && s->shock == SHOCK_FIRST) {
        lab_pass_shock(w, body, sticks, nsticks, how, 0);
        w->solves = (uint16_t)(w->solves + nsticks);
    }
    for (it = 0; it < passes; it++) {
        /* The early stop; after the usual passes, the extra ones only
         * while a pass still moves an end by more than `residual`. */
        scalar base = body->kind == BODY_RAGDOLL ? r->still_ragdoll : r->still;
        scalar still = it + 1 == s->iterations && s->extra ? sc_max(base, how->residual) : base;
        int moved;
        w->solves = (uint16_t)(w->solves + nsticks);
        moved = lab_pass(w, s, body, sticks, nsticks, how, order, it, still, general, shock, ordered);
        if (how->project) project_inside(w, body);
        if (!moved) break;
    }
    /* After the passes, only where they left a residual. */
    if (shock && s->shock == SHOCK_LAST && it == passes) {
        lab_pass_shock(w, body, sticks, nsticks, how, 0);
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
            mask |= UINT32_C(1) << i;
    }
    return mask;
}

void lab_relax(sim_world *w, const sim_solver *s, const step_rates *r, const inner_box *in)
{
    lab_how how;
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
    how.grabbed = w->grabbed == WORLD_NONE || w->hand.kind == HAND_SOFT ? -1 : w->grabbed;
    how.project = s->walls == WALLS_EACH_PASS;
    for (b = 0; b < w->nbodies; b++) {
        const sim_body *body = &w->body[b];
        const sim_link *sticks = relax_springs(w, s, body, in, how.fast);
        uint32_t mine = POINT_MASK(body->first_point + body->npoints) & ~POINT_MASK(body->first_point);
        int grabbed = body_held(w, body);
        lab_body_passes(w, s, r, body, sticks, body->first_link + body->nlinks - (int)(sticks - w->ln), &how,
                        grabbed || (how.heavy & mine) != 0 || how.project, (how.contact & mine) != 0);
    }
}
