/* test_main.c: the unit test binary (Q16.16 build): every suite, or those
 * cases whose "suite.case" name contains argv[1]. The suites are the
 * TEST_SUITEs of tests/unit/test_*.c, which the Makefile lists in suites.h. */
#include "test.h"

#define SUITE(name) extern const test_suite name##_suite;
#include "../../build/test/suites.h"
#undef SUITE

int main(int argc, char **argv)
{
#define SUITE(name) &name##_suite,
    const test_suite *const suites[] = {
#include "../../build/test/suites.h"
    };
#undef SUITE
    return test_run(suites, (int)(sizeof suites / sizeof suites[0]), argc > 1 ? argv[1] : "");
}
