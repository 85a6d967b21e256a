/* test.h: the one test binary's harness: suites of named cases, assertions
 * that report file, line and both values, and a name filter. */
#ifndef BS_TEST_H
#define BS_TEST_H

#include <stdio.h>

typedef struct {
    const char *name;
    void (*fn)(void);
} test_case;

typedef struct {
    const char *name;
    const test_case *cases;
    int n;
} test_suite;

#define TEST_SUITE(sname, ...)                                                  \
    static const test_case sname##_cases[] = { __VA_ARGS__ };                   \
    const test_suite sname##_suite = { #sname, sname##_cases,                  \
                                       (int)(sizeof sname##_cases / sizeof sname##_cases[0]) }
#define TEST(fn) { #fn, fn }

/* Runs the matching cases, prints "N passed, N failed"; 1 if any failed. */
int test_run(const test_suite *const *suites, int nsuites, const char *filter);

/* Failed assertions in the case now running; the runner resets it. */
extern int test_failed_checks;

#define TEST_FAIL(...)                                                          \
    do {                                                                       \
        test_failed_checks++;                                                  \
        if (test_failed_checks <= 10) {                                        \
            fprintf(stderr, "    %s:%d: ", __FILE__, __LINE__);                \
            fprintf(stderr, __VA_ARGS__);                                      \
            fputc('\n', stderr);                                               \
        }                                                                      \
    } while (0)

#define CHECK(cond)                                                             \
    do { if (!(cond)) TEST_FAIL("CHECK(%s)", #cond); } while (0)
#define CHECK_MSG(cond, ...)                                                    \
    do { if (!(cond)) TEST_FAIL(__VA_ARGS__); } while (0)
#define CHECK_EQ(a, b)                                                          \
    do {                                                                       \
        long long a_ = (long long)(a), b_ = (long long)(b);                    \
        if (a_ != b_) TEST_FAIL("%s == %s: %lld != %lld", #a, #b, a_, b_);     \
    } while (0)
#define CHECK_NEAR(a, b, tol)                                                   \
    do {                                                                       \
        double a_ = (double)(a), b_ = (double)(b), t_ = (double)(tol);         \
        if (!(a_ - b_ <= t_ && b_ - a_ <= t_))                                  \
            TEST_FAIL("|%s - %s| <= %s: |%.9g - %.9g| = %.9g", #a, #b, #tol,   \
                      a_, b_, a_ > b_ ? a_ - b_ : b_ - a_);                    \
    } while (0)
#define CHECK_STR_HAS(s, part)                                                  \
    do {                                                                       \
        const char *s_ = (s), *p_ = (part);                                    \
        if (!strstr(s_, p_)) TEST_FAIL("'%s' should contain '%s'", s_, p_);     \
    } while (0)

/* Files (test_files.c): a fresh private directory under /tmp named by tag
 * (-1 after a failed check if it cannot be made), a path in it (four at a
 * time stay valid), and its removal after unlinking the named files: a
 * failed check if anything else was left behind. */
extern char test_tmpdir[64];
int test_make_tmpdir(const char *tag);
const char *test_tmp_path(const char *name);
void test_remove_tmpdir(const char *const *names, int n);
/* Occurrences of needle in hay; the inside of <g id="id">...</g> in svg
 * (groups do not nest), or "" if there is none. */
int test_count(const char *hay, const char *needle);
const char *test_svg_group(const char *svg, const char *id);

#endif
