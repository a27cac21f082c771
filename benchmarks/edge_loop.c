/* The scalar C reference of issue 12: the nearest point of each polygon (the nearest edge and
 * the crossing-number parity in one pass over an array of edge structs, as apfplan's scalar
 * loop) and Khatib's repulsion gradient, for 10 polygons x 100 edges all in range (influence
 * 1000) at 64 points: the scene of crates/apfplan/examples/edge_cost.rs. Prints the least of
 * N rounds in nanoseconds per edge. Built by benchmarks/bench_edges.py (gcc -O2). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define POLYGONS 10
#define EDGES 100
#define POINTS 64

typedef struct { double ax, ay, abx, aby, inv_len_sq; } edge;

static edge edges[POLYGONS][EDGES];

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

/* Signed distance to polygon j and its nearest point. */
static double distance(double px, double py, const edge *e, int n, double *qx, double *qy) {
    double best_sq = INFINITY;
    int best = 0, inside = 0;
    for (int i = 0; i < n; i++) {
        double apx = px - e[i].ax, apy = py - e[i].ay;
        double t = (apx * e[i].abx + apy * e[i].aby) * e[i].inv_len_sq;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        double dx = apx - e[i].abx * t, dy = apy - e[i].aby * t;
        double d_sq = dx * dx + dy * dy;
        if (d_sq < best_sq) { best_sq = d_sq; best = i; }
        double by = e[i].ay + e[i].aby;
        if ((e[i].ay > py) != (by > py)) {
            double c = apx * e[i].aby - apy * e[i].abx;
            if ((c > 0.0) == (e[i].aby < 0.0) && c != 0.0) inside = !inside;
        }
    }
    const edge *b = &e[best];
    double t = ((px - b->ax) * b->abx + (py - b->ay) * b->aby) * b->inv_len_sq;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    *qx = b->ax + b->abx * t;
    *qy = b->ay + b->aby * t;
    double d = sqrt(best_sq);
    return inside && d > 0.0 ? -d : d;
}

int main(int argc, char **argv) {
    int rounds = argc > 1 ? atoi(argv[1]) : 30, reps = 20;
    for (int j = 0; j < POLYGONS; j++) {
        double cx = 60.0 + 120.0 * (j % 5), cy = 100.0 + 200.0 * (j / 5), vx[EDGES], vy[EDGES];
        for (int i = 0; i < EDGES; i++) {
            double a = i * 6.283185307179586 / EDGES, r = 40.0 + 8.0 * sin(7.0 * i);
            vx[i] = cx + r * cos(a);
            vy[i] = cy + r * sin(a);
        }
        for (int i = 0; i < EDGES; i++) {
            int k = (i + 1) % EDGES;
            double abx = vx[k] - vx[i], aby = vy[k] - vy[i], l = abx * abx + aby * aby;
            edges[j][i] = (edge){vx[i], vy[i], abx, aby, l > 0.0 ? 1.0 / l : 0.0};
        }
    }
    double px[POINTS], py[POINTS];
    for (int k = 0; k < POINTS; k++) {
        px[k] = 10.0 + 580.0 * k / 64.0;
        py[k] = 200.0 + 40.0 * sin((double)k);
    }
    double best = INFINITY, gx = 0.0, gy = 0.0;
    const double eta = 1.0, d0 = 1000.0;
    for (int r = 0; r < rounds; r++) {
        double t0 = now_ns();
        for (int s = 0; s < reps; s++)
            for (int k = 0; k < POINTS; k++) {
                volatile double vpx = px[k];
                double x = vpx, y = py[k];
                for (int j = 0; j < POLYGONS; j++) {
                    double qx, qy, d = distance(x, y, edges[j], EDGES, &qx, &qy);
                    if (d > 0.0 && d <= d0) {
                        double k2 = -eta * (1.0 / d - 1.0 / d0) / (d * d);
                        gx += (x - qx) / d * k2;
                        gy += (y - qy) / d * k2;
                    }
                }
            }
        double ns = (now_ns() - t0) / ((double)reps * POINTS * POLYGONS * EDGES);
        if (ns < best) best = ns;
    }
    printf("c %.3f ns/edge (%g %g)\n", best, gx, gy);
    return 0;
}
