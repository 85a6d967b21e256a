/* test_main.c: the unit test binary (Q16.16 build): every suite, or those
 * cases whose "suite.case" name contains argv[1]. */
#include "test.h"

extern const test_suite q16_suite, physics_suite, ragdoll_suite, game_suite, host_suite,
    svg_suite, lab_charts_suite, lab_suite, stability_suite, render_suite, grab_suite, sound_suite;

int main(int argc, char **argv)
{
    const test_suite *const suites[] = { &q16_suite, &physics_suite, &ragdoll_suite,
                                         &game_suite, &host_suite, &svg_suite,
                                         &lab_charts_suite, &lab_suite, &stability_suite, &render_suite, &grab_suite, &sound_suite };
    return test_run(suites, (int)(sizeof suites / sizeof suites[0]), argc > 1 ? argv[1] : "");
}
