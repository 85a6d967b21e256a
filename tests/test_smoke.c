/* test_smoke.c: the physics suite again, built with SCALAR set to float or
 * double: the same source must compile and behave in every scalar. */
#include "test.h"
#include "../firmware/scalar.h"

extern const test_suite physics_suite;

int main(int argc, char **argv)
{
    const test_suite *const suites[] = { &physics_suite };
    printf("scalar %s\n", SCALAR_NAME);
    return test_run(suites, 1, argc > 1 ? argv[1] : "");
}
