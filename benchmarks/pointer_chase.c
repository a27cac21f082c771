/* The machine's latency of a dependent random load in a buffer of N bytes (a pointer chase
 * over one random cycle), with or without transparent huge pages: what a field query at a
 * random place of a world larger than the caches waits for at each miss (docs/performance.md).
 *   gcc -O2 -o /tmp/pointer_chase benchmarks/pointer_chase.c
 *   /tmp/pointer_chase 64000000 0    (N bytes, 1: madvise(MADV_HUGEPAGE)) */
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <time.h>

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s BYTES HUGE(0|1)\n", argv[0]);
        return 2;
    }
    size_t n = (size_t)atol(argv[1]) / sizeof(size_t);
    int huge = atoi(argv[2]);
    size_t *a, *perm = malloc(n * sizeof(size_t));
    if (n < 2 || !perm || posix_memalign((void **)&a, 1 << 21, n * sizeof(size_t))) {
        fprintf(stderr, "cannot allocate\n");
        return 2;
    }
    if (huge) madvise(a, n * sizeof(size_t), MADV_HUGEPAGE);
    unsigned long long s = 88172645463325252ULL;
    for (size_t i = 0; i < n; i++) perm[i] = i;
    for (size_t i = n - 1; i > 0; i--) {
        s ^= s << 13, s ^= s >> 7, s ^= s << 17;
        size_t j = s % (i + 1), t = perm[i];
        perm[i] = perm[j], perm[j] = t;
    }
    for (size_t i = 0; i < n; i++) a[perm[i]] = perm[(i + 1) % n];
    struct timespec t0, t1;
    size_t p = 0;
    const long loads = 5000000;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long k = 0; k < loads; k++) p = a[p];
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double ns = (t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec);
    printf("%zu MB, huge pages %s: %.1f ns a load (%zu)\n", (n * sizeof(size_t)) >> 20, huge ? "on" : "off", ns / loads, p);
    return 0;
}
