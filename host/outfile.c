/* outfile.c: output files written without clobbering what stands at their
 * path (outfile.h). A temporary is created in the target's directory by a
 * short name relative to that directory's descriptor, so a path of any
 * length that can be opened at all gets a temporary whose name cannot be
 * cut short; the names of the temporaries are kept where a signal handler
 * can remove them. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* A trace, a WAV and a PNG are open at once at most. */
#define SLOTS 8
/* ".BASE.PID-N.tmp", BASE cut to 200 bytes: within NAME_MAX (255). */
#define TMP_NAME_MAX 240

static struct {
    volatile sig_atomic_t used;
    int dirfd;
    char name[TMP_NAME_MAX];  /* the temporary, in dirfd */
    char *base;               /* the target, in dirfd */
} slot[SLOTS];
static unsigned counter;

static const int signals[] = { SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT };
#define NSIGNALS ((int)(sizeof signals / sizeof signals[0]))

static void block(sigset_t *prev)
{
    sigset_t set;
    int i;
    sigemptyset(&set);
    for (i = 0; i < NSIGNALS; i++) sigaddset(&set, signals[i]);
    sigprocmask(SIG_BLOCK, &set, prev);
}

static void unblock(const sigset_t *prev) { sigprocmask(SIG_SETMASK, prev, NULL); }

static int fail(char *err, size_t errlen, const char *why)
{
    if (err && errlen) snprintf(err, errlen, "%s", why);
    return -1;
}

void outfile_remove_temporaries(void)
{
    int i;
    for (i = 0; i < SLOTS; i++)
        if (slot[i].used) unlinkat(slot[i].dirfd, slot[i].name, 0);
}

static void on_signal(int sig)
{
    struct sigaction dfl;
    sigset_t set;
    outfile_remove_temporaries();
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    /* Blocked while its handler runs: raised, then let through. */
    raise(sig);
    sigemptyset(&set);
    sigaddset(&set, sig);
    sigprocmask(SIG_UNBLOCK, &set, NULL);
    _exit(128 + sig); /* not reached: the default action of these ends the program */
}

void outfile_catch_signals(void)
{
    struct sigaction sa, old;
    int i;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < NSIGNALS; i++) sigaddset(&sa.sa_mask, signals[i]);
    for (i = 0; i < NSIGNALS; i++) {
        if (sigaction(signals[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(signals[i], &sa, NULL);
    }
}

void outfile_guard_std_fds(void)
{
    int fd;
    for (fd = 0; fd <= 2; fd++) {
        if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
        /* open() takes the lowest free descriptor: this one. */
        if (open("/dev/null", O_RDONLY) != fd) _exit(2);
    }
}

/* Written in place, on descriptor fd (owned from here). */
static int direct(outfile *o, int fd, char *err, size_t errlen)
{
    if (fd < 0) return fail(err, errlen, strerror(errno));
    o->seekable = lseek(fd, 0, SEEK_CUR) != (off_t)-1;
    o->f = fdopen(fd, "wb");
    if (!o->f) {
        int en = errno;
        close(fd);
        return fail(err, errlen, strerror(en));
    }
    return 0;
}

static int same_as_fd(const struct stat *st, int fd)
{
    struct stat s;
    return fstat(fd, &s) == 0 && s.st_dev == st->st_dev && s.st_ino == st->st_ino;
}

/* The temporary for target in its directory, registered before any signal
 * can see it there. */
static int temporary(outfile *o, const char *target, mode_t mode, char *err, size_t errlen)
{
    const char *slash = strrchr(target, '/');
    const char *base = slash ? slash + 1 : target;
    char *dir;
    int dirfd, fd = -1, i, tries, en;
    sigset_t prev;
    if (!*base) return fail(err, errlen, strerror(EISDIR));
    for (i = 0; i < SLOTS && slot[i].used; i++) {}
    if (i == SLOTS) return fail(err, errlen, "too many output files open at once");
    if (!slash) {
        dir = strdup(".");
    } else {
        size_t n = slash == target ? 1 : (size_t)(slash - target);
        dir = malloc(n + 1);
        if (dir) {
            memcpy(dir, target, n);
            dir[n] = '\0';
        }
    }
    if (!dir) return fail(err, errlen, strerror(ENOMEM));
    dirfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    en = errno;
    free(dir);
    if (dirfd < 0) return fail(err, errlen, strerror(en));
    slot[i].base = strdup(base);
    if (!slot[i].base) {
        close(dirfd);
        return fail(err, errlen, strerror(ENOMEM));
    }
    for (tries = 0; tries < 1000 && fd < 0; tries++) {
        block(&prev);
        snprintf(slot[i].name, sizeof slot[i].name, ".%.200s.%ld-%u.tmp", base, (long)getpid(), counter++);
        fd = openat(dirfd, slot[i].name, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY, mode);
        en = errno;
        if (fd >= 0) {
            slot[i].dirfd = dirfd;
            slot[i].used = 1;
        }
        unblock(&prev);
        if (fd < 0 && en != EEXIST) break;
    }
    if (fd < 0) {
        free(slot[i].base);
        close(dirfd);
        return fail(err, errlen, strerror(en));
    }
    o->slot = i;
    o->seekable = 1;
    o->f = fdopen(fd, "wb");
    if (!o->f) {
        en = errno;
        close(fd);
        outfile_drop(o);
        return fail(err, errlen, strerror(en));
    }
    return 0;
}

int outfile_open(outfile *o, const char *path, char *err, size_t errlen)
{
    struct stat st, lst;
    o->f = NULL;
    o->slot = -1;
    o->seekable = 0;
    if (strcmp(path, "-") == 0) return direct(o, fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3), err, errlen);
    if (stat(path, &st) == 0) {
        char *real;
        int rc;
        if (S_ISDIR(st.st_mode)) return fail(err, errlen, strerror(EISDIR));
        /* The program's own stdout or stderr (/dev/stdout, /proc/self/fd/1,
         * or the file they were sent to): through that descriptor. */
        if (same_as_fd(&st, STDOUT_FILENO)) return direct(o, fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3), err, errlen);
        if (same_as_fd(&st, STDERR_FILENO)) return direct(o, fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3), err, errlen);
        if (!S_ISREG(st.st_mode))
            return direct(o, open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC), err, errlen);
        if (lstat(path, &lst) != 0 || !S_ISLNK(lst.st_mode)) return temporary(o, path, st.st_mode & 0777, err, errlen);
        /* A link to a regular file: that file is replaced, the link kept. */
        real = realpath(path, NULL);
        if (!real) return fail(err, errlen, strerror(errno));
        rc = temporary(o, real, st.st_mode & 0777, err, errlen);
        free(real);
        return rc;
    }
    if (errno != ENOENT) return fail(err, errlen, strerror(errno));
    if (lstat(path, &lst) == 0)
        return fail(err, errlen, "a symbolic link to nothing (not replaced; remove it or point it at a file)");
    return temporary(o, path, 0666, err, errlen);
}

/* Takes the temporary off the list; renames it over its target if asked.
 * Returns 0 or an errno value. */
static int finish(outfile *o, int keep)
{
    int i = o->slot, en = 0;
    sigset_t prev;
    if (i < 0) return 0;
    if (keep && renameat(slot[i].dirfd, slot[i].name, slot[i].dirfd, slot[i].base) != 0) {
        en = errno;
        keep = 0;
    }
    block(&prev);
    if (!keep) unlinkat(slot[i].dirfd, slot[i].name, 0);
    slot[i].used = 0;
    unblock(&prev);
    close(slot[i].dirfd);
    free(slot[i].base);
    slot[i].base = NULL;
    o->slot = -1;
    return en;
}

int outfile_close(outfile *o, char *err, size_t errlen)
{
    int en = errno; /* a failed write's, if nothing came after it */
    if (!o->f) return 0;
    if (ferror(o->f)) {
        /* stdio keeps no errno with its error flag: a temporary (which
         * goes anyway) is tried once more to learn why it failed. */
        if (o->slot >= 0) {
            clearerr(o->f);
            errno = 0;
            if (fputc('\n', o->f) == EOF || fflush(o->f) != 0) en = errno ? errno : en;
        }
        if (!en) en = EIO;
    } else {
        errno = 0;
        en = fflush(o->f) != 0 ? (errno ? errno : EIO) : 0;
    }
    errno = 0;
    if (fclose(o->f) != 0 && !en) en = errno ? errno : EIO;
    o->f = NULL;
    if (en) {
        finish(o, 0);
        return fail(err, errlen, strerror(en));
    }
    en = finish(o, 1);
    return en ? fail(err, errlen, strerror(en)) : 0;
}

void outfile_drop(outfile *o)
{
    if (o->f) fclose(o->f);
    o->f = NULL;
    finish(o, 0);
}

void outfile_identify(outfile_id *id, const char *path)
{
    struct stat st;
    const char *slash = strrchr(path, '/');
    int there = strcmp(path, "-") == 0 ? fstat(STDOUT_FILENO, &st) == 0 : stat(path, &st) == 0;
    memset(id, 0, sizeof *id);
    id->path = path;
    id->base = slash ? slash + 1 : path;
    if (there) {
        id->kind = 1;
        id->dev = (unsigned long long)st.st_dev;
        id->ino = (unsigned long long)st.st_ino;
        id->chardev = S_ISCHR(st.st_mode);
    }
    if (strcmp(path, "-") != 0) {
        size_t n = !slash ? 1 : slash == path ? 1 : (size_t)(slash - path);
        char *dir = malloc(n + 1);
        if (dir) {
            if (slash) memcpy(dir, path, n);
            else dir[0] = '.';
            dir[n] = '\0';
            if (stat(dir, &st) == 0) {
                if (!there) id->kind = 2;
                id->ddev = (unsigned long long)st.st_dev;
                id->dino = (unsigned long long)st.st_ino;
            }
            free(dir);
        }
    }
}

int outfile_same(const outfile_id *a, const outfile_id *b)
{
    if (a->kind == 1 && b->kind == 1) return a->dev == b->dev && a->ino == b->ino && !a->chardev;
    if (a->kind == 2 && b->kind == 2)
        return a->ddev == b->ddev && a->dino == b->dino && strcmp(a->base, b->base) == 0;
    if (a->kind == 0 && b->kind == 0) return strcmp(a->path, b->path) == 0;
    return 0;
}
