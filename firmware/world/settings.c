/* settings.c: the solver's settings as a platform changes them (io.h
 * SETTING_TABLE): each one checked against what the core takes, and the
 * solver and the springs' restitution made of them. */
#include "internal.h"

#define SETTING_LO(name, word, decimals, lo, hi, step) lo,
#define SETTING_HI(name, word, decimals, lo, hi, step) hi,
static const int32_t lows[SETTING_COUNT] = { SETTING_TABLE(SETTING_LO) };
static const int32_t highs[SETTING_COUNT] = { SETTING_TABLE(SETTING_HI) };
#undef SETTING_LO
#undef SETTING_HI
#define SETTING_IN_RANGE(name, word, decimals, lo, hi, step)                                     \
    _Static_assert(SETTING_DEFAULT_##name >= (lo) && SETTING_DEFAULT_##name <= (hi), "the default of " word);
SETTING_TABLE(SETTING_IN_RANGE)
#undef SETTING_IN_RANGE

/* A value in ten-thousandths as config.h's SC writes one, by the same
 * formula, so that a default given back gives the constant's very bits. */
static scalar of_e4(int32_t v) { return SC(v / 10000, v % 10000); }

/* The solver and the restitution from the values. */
static void derive(sim_settings *s)
{
    s->solver = world_solver(s->value[SETTING_PASSES]);
    s->solver.substeps = (uint8_t)s->value[SETTING_SUBSTEPS];
    s->solver.gravity = of_e4(s->value[SETTING_GRAVITY]);
    s->solver.damping = of_e4(s->value[SETTING_DAMPING]);
    s->springs = of_e4(s->value[SETTING_SPRINGS]);
}

void world_settings_default(sim_settings *s)
{
#define SETTING_DEFAULT(name, word, decimals, lo, hi, step) s->value[SETTING_##name] = SETTING_DEFAULT_##name;
    SETTING_TABLE(SETTING_DEFAULT)
#undef SETTING_DEFAULT
    derive(s);
}

int world_settings_set(sim_settings *s, int which, int32_t value)
{
    if (which < 0 || which >= SETTING_COUNT || value < lows[which] || value > highs[which]) return -1;
    s->value[which] = value;
    derive(s);
    return 0;
}

void world_apply_springs(sim_world *w, const sim_settings *s)
{
    int b, i;
    for (b = 0; b < w->nbodies; b++) {
        const sim_body *body = &w->body[b];
        if (body->kind != BODY_SPRINGS) continue;
        for (i = body->first_link; i < body->first_link + body->nsprings; i++) w->ln[i].restitution = s->springs;
    }
}
