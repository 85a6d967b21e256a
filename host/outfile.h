/* outfile.h: the host's output files (--trace, --sound-out, the PNGs), one
 * way for all of them, so that nothing at an output's path is clobbered and
 * nothing is left half-written:
 * - a regular file, or a name not there yet: written to a temporary beside
 *   it (a new name, created exclusively, in the same directory) and renamed
 *   over it only when complete; any failure or signal removes the temporary
 *   and leaves the old file as it was;
 * - anything else (a FIFO, a device, "-" for standard output, a path that is
 *   the program's own stdout or stderr such as /dev/stdout): written in
 *   place, never renamed over;
 * - a symbolic link: followed, and what it points to treated as above (the
 *   link stays a link); a link to nothing is refused. */
#ifndef BS_OUTFILE_H
#define BS_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    FILE *f;
    int slot;       /* the temporary's place in the signal-time list, or -1 (written in place) */
    int seekable;   /* the stream can seek back (a WAV header is rewritten) */
} outfile;

/* Opens path for writing. Returns 0, or -1 with the reason alone in err
 * (e.g. "No such file or directory"): the caller names the option and path. */
int outfile_open(outfile *o, const char *path, char *err, size_t errlen);
/* Flushes and closes; a temporary is renamed over its target. Returns 0, or
 * -1 with the reason in err and the temporary removed. */
int outfile_close(outfile *o, char *err, size_t errlen);
/* Closes and removes the temporary (a run that failed); nothing if not open. */
void outfile_drop(outfile *o);

/* SIGINT, SIGTERM, SIGHUP, SIGPIPE and SIGQUIT: every temporary removed,
 * then the signal's default action (the exit status says which). A signal
 * ignored when the program started stays ignored. */
void outfile_catch_signals(void);
/* Removes every temporary now open (async-signal-safe). */
void outfile_remove_temporaries(void);

/* Descriptors 0 to 2 that are closed are opened on /dev/null, so that no
 * output file takes one; stdout and stderr so opened read-only, so that
 * a write there fails (and is reported) as on a closed descriptor. */
void outfile_guard_std_fds(void);

/* The identity of the file a path names, to find two outputs at one file:
 * the file's device and inode if it is there, else its directory's and its
 * name; "-" is standard output. */
typedef struct {
    int kind;       /* 0 unknown (compare by name), 1 file, 2 directory and name */
    int chardev;    /* a character device (a terminal, /dev/null): sharing is harmless */
    unsigned long long dev, ino;
    unsigned long long ddev, dino; /* the directory, when known */
    const char *base;              /* the name within it */
    const char *path;
} outfile_id;
void outfile_identify(outfile_id *id, const char *path);
/* 1 if the two name one file. */
int outfile_same(const outfile_id *a, const outfile_id *b);

#endif
