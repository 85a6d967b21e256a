/* test_run.c: runs the cases of some suites whose "suite.case" name contains
 * the filter, and prints "N passed, N failed" last. */
#include "test.h"

#include <string.h>

int test_failed_checks;

int test_run(const test_suite *const *suites, int nsuites, const char *filter)
{
    int passed = 0, failed = 0, s, i;
    for (s = 0; s < nsuites; s++) {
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
