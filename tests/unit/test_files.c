/* test_files.c: what the tests that write files share: a private directory
 * per test, paths in it, its removal (which fails if anything was left
 * behind), and counting substrings in what they read back. */
#define _POSIX_C_SOURCE 200809L
#include "test.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

char test_tmpdir[64];

int test_make_tmpdir(const char *tag)
{
    snprintf(test_tmpdir, sizeof test_tmpdir, "/tmp/bs-%s-test-XXXXXX", tag);
    if (!mkdtemp(test_tmpdir)) {
        TEST_FAIL("mkdtemp: %s", strerror(errno));
        return -1;
    }
    return 0;
}

const char *test_tmp_path(const char *name)
{
    static char buf[4][256];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", test_tmpdir, name);
    return buf[k];
}

void test_remove_tmpdir(const char *const *names, int n)
{
    int i;
    for (i = 0; i < n; i++) unlink(test_tmp_path(names[i]));
    CHECK_MSG(rmdir(test_tmpdir) == 0, "rmdir %s: %s (a file was left behind)", test_tmpdir, strerror(errno));
}

int test_count(const char *hay, const char *needle)
{
    int n = 0;
    const char *p;
    for (p = strstr(hay, needle); p; p = strstr(p + 1, needle)) n++;
    return n;
}

const char *test_svg_group(const char *svg, const char *id)
{
    static char buf[1 << 14];
    char open_tag[64];
    const char *a, *b;
    snprintf(open_tag, sizeof open_tag, "<g id=\"%s\"", id);
    buf[0] = '\0';
    if (!(a = strstr(svg, open_tag)) || !(b = strstr(a, "</g>"))) return buf;
    if ((size_t)(b - a) < sizeof buf) {
        memcpy(buf, a, (size_t)(b - a));
        buf[b - a] = '\0';
    }
    return buf;
}
