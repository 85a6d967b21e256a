/* test_smoke.c: the physics suite again, built with SCALAR set to float or
 * double, or with the exact link solve: the same source must compile and
 * behave in every scalar and with either solve. */
#include "test.h"
#include "../../firmware/config.h"

extern const test_suite physics_suite;

int main(int argc, char **argv)
{
    const test_suite *const suites[] = { &physics_suite };
    printf("scalar %s, link solve %s\n", SCALAR_NAME, SIM_LINK_SOLVE == LINK_FAST ? "fast" : "exact");
    return test_run(suites, 1, argc > 1 ? argv[1] : "");
}
