/* Test-only fault injector, loaded with LD_PRELOAD into a snakesweep process.
 *
 * It counts the calls that change a file whose path contains $FAULT_MATCH (the file and its
 * journal; the ".lock" file is left alone): write, pwrite, ftruncate, fsync, fdatasync,
 * unlink, rename. At the $FAULT_AT-th call (1-based):
 *   FAULT_MODE=kill    (default) a write writes the first half of its bytes, then the process
 *                      is killed with SIGKILL; any other call kills before it acts;
 *   FAULT_MODE=enospc  from this call on, every write or ftruncate that would make a file
 *                      longer fails with ENOSPC, as on a full (non copy-on-write) disk:
 *                      writes within a file's length, fsync, unlink and rename go on working.
 * FAULT_AT=0 counts only. At exit the count is written to $FAULT_COUNT_FILE if set.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

static long g_count = 0;

static int path_matches(const char* path) {
    const char* match = getenv("FAULT_MATCH");
    if (!match || !*match || !path || !strstr(path, match)) return 0;
    const size_t n = strlen(path);
    return !(n >= 5 && strcmp(path + n - 5, ".lock") == 0);
}

/* The write of n bytes at off (off < 0: at the file position) would make the file longer. */
static int grows(int fd, off_t off, size_t n) {
    struct stat st;
    if (fstat(fd, &st) != 0) return 1;
    if (off < 0) off = lseek(fd, 0, SEEK_CUR);
    return off + (off_t)n > st.st_size;
}

static int fd_matches(int fd) {
    char link[64], path[4096];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t n = readlink(link, path, sizeof path - 1);
    if (n <= 0) return 0;
    path[n] = '\0';
    return path_matches(path);
}

enum { PASS, FAIL_NOSPC, KILL_NOW };

/* Counts one call; says what to do with it. can_fill: a full disk fails this call. */
static int step_of(int matches, int can_fill) {
    if (!matches) return PASS;
    const long at = getenv("FAULT_AT") ? atol(getenv("FAULT_AT")) : 0;
    ++g_count;
    if (at <= 0 || g_count < at) return PASS;
    const char* mode = getenv("FAULT_MODE");
    if (mode && strcmp(mode, "enospc") == 0) return can_fill ? FAIL_NOSPC : PASS;
    return g_count == at ? KILL_NOW : PASS;
}

static void die(void) {
    kill(getpid(), SIGKILL);
    for (;;) pause();
}

__attribute__((destructor)) static void report(void) {
    const char* out = getenv("FAULT_COUNT_FILE");
    if (!out) return;
    FILE* f = fopen(out, "w");
    if (f) {
        fprintf(f, "%ld\n", g_count);
        fclose(f);
    }
}

#define REAL(name)                          \
    static __typeof__(name)* real_##name = 0; \
    if (!real_##name) real_##name = (__typeof__(name)*)dlsym(RTLD_NEXT, #name)

static ssize_t torn(ssize_t (*w)(int, const void*, size_t, off_t), int fd, const void* buf, size_t n, off_t off,
                    int positional) {
    if (n > 1) {
        if (positional) w(fd, buf, n / 2, off);
        else {
            ssize_t (*plain)(int, const void*, size_t) = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
            plain(fd, buf, n / 2);
        }
    }
    die();
    return -1;
}

#define POSITIONAL_WRITE(name)                                      \
    ssize_t name(int fd, const void* buf, size_t n, off_t off) {    \
        REAL(name);                                                 \
        switch (step_of(fd_matches(fd), grows(fd, off, n))) {       \
            case FAIL_NOSPC: errno = ENOSPC; return -1;             \
            case KILL_NOW: return torn(real_##name, fd, buf, n, off, 1); \
        }                                                           \
        return real_##name(fd, buf, n, off);                        \
    }
POSITIONAL_WRITE(pwrite)
POSITIONAL_WRITE(pwrite64)

ssize_t write(int fd, const void* buf, size_t n) {
    REAL(write);
    switch (step_of(fd_matches(fd), grows(fd, -1, n))) {
        case FAIL_NOSPC: errno = ENOSPC; return -1;
        case KILL_NOW: return torn(0, fd, buf, n, 0, 0);
    }
    return real_write(fd, buf, n);
}

#define SIMPLE(name, decl, args, matches)            \
    int name decl {                                  \
        REAL(name);                     \
        switch (step(matches)) {                     \
            case FAIL_NOSPC: errno = ENOSPC; return -1; \
            case KILL_NOW: die();                    \
        }                                            \
        return real_##name args;                     \
    }

#define step(matches) step_of(matches, grows(fd, 0, (size_t)n))
SIMPLE(ftruncate, (int fd, off_t n), (fd, n), fd_matches(fd))
SIMPLE(ftruncate64, (int fd, off_t n), (fd, n), fd_matches(fd))
#undef step
#define step(matches) step_of(matches, 0) /* a full disk does not fail these */
SIMPLE(fsync, (int fd), (fd), fd_matches(fd))
SIMPLE(fdatasync, (int fd), (fd), fd_matches(fd))
SIMPLE(unlink, (const char* p), (p), path_matches(p))
SIMPLE(rename, (const char* a, const char* b), (a, b), path_matches(a) || path_matches(b))
