/* test_main.c: runs every suite, or only the cases whose "suite.case" name
 * contains the argument; prints "N passed, N failed" last. */
#include "test.h"

#include <string.h>

extern const test_suite q16_suite, physics_suite, ragdoll_suite, game_suite, host_suite;

int test_failed_checks;

int main(int argc, char **argv)
{
    const test_suite *suites[] = { &q16_suite, &physics_suite, &ragdoll_suite, &game_suite,
                                   &host_suite };
    const char *filter = argc > 1 ? argv[1] : "";
    int passed = 0, failed = 0;
    size_t s;
    int i;
    for (s = 0; s < sizeof suites / sizeof suites[0]; s++) {
        for (i = 0; i < suites[s]->n; i++) {
            char full[128];
            snprintf(full, sizeof full, "%s.%s", suites[s]->name, suites[s]->cases[i].name);
            if (!strstr(full, filter)) continue;
            test_failed_checks = 0;
            suites[s]->cases[i].fn();
            printf("%s %s\n", test_failed_checks ? "FAIL" : "ok  ", full);
            fflush(stdout);
            if (test_failed_checks) failed++;
            else passed++;
        }
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
