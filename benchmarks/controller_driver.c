/* Times one law's generated controller: CONTROLLER(x, xc, ref, p, k, dt, u, xc_next), named by the compiler's -D,
   with its P_DEFAULT and K_DEFAULT; or, with SOURCE (the law's C, included), the loops' path: SETUP(p, k, dt, c) once,
   HELD(ref, p, k, dt, c, ch) once (as the loops run it while the references hold; each call with HELD_EACH_CALL, as
   along a trajectory), then FAST(x, xc, ref, p, k, dt, c, ch, u, xc_next) per call, c of NC + 1 numbers and ch of NH.
   Reads nx, nxc, nref, then x, then ref from stdin; prints the best ns per call. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c99 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#if defined(SOURCE) /* the loops' own path: the law's C included, its set-up once, its fast kernel per call */
#include SOURCE
#if defined(HELD_EACH_CALL)
#define CALL(x, xc, ref, p, k, dt, u, xc_next) \
  (HELD(ref, p, k, dt, c_control, c_held), FAST(x, xc, ref, p, k, dt, c_control, c_held, u, xc_next))
#else
#define CALL(x, xc, ref, p, k, dt, u, xc_next) FAST(x, xc, ref, p, k, dt, c_control, c_held, u, xc_next)
#endif
#define PREPARE(p, k) (SETUP(p, k, &dt, c_control), HELD(ref, p, k, &dt, c_control, c_held))
static double c_control[NC + 1], c_held[NH];
#elif defined(PERIOD_IN_K) /* the fused controller before the laws: its period was a gain */
int CONTROLLER(const double *x, const double *xc, const double *ref, const double *p, const double *k, double *u,
               double *xc_next);
#define CALL(x, xc, ref, p, k, dt, u, xc_next) CONTROLLER(x, xc, ref, p, k, u, xc_next)
#else
int CONTROLLER(const double *x, const double *xc, const double *ref, const double *p, const double *k,
               const double *dt, double *u, double *xc_next);
#define CALL CONTROLLER
#endif
#ifndef PREPARE
#define PREPARE(p, k)
#endif
extern const double P_DEFAULT[];
extern const double K_DEFAULT[];

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv) {
  double x[128] = {0}, xc[128] = {0}, xc_next[128] = {0}, ref[64] = {0}, u[16], dt = 1e-3, sink = 0.0, best = 1e30;
  int nx, nxc, nref, i, k, round, n = argc > 1 ? atoi(argv[1]) : 1000000;
  if (scanf("%d %d %d", &nx, &nxc, &nref) != 3 || nx > 128 || nxc > 128 || nref > 64 || n < 1) return 2;
  for (i = 0; i < nx; ++i)
    if (scanf("%lf", &x[i]) != 1) return 2;
  for (i = 0; i < nref; ++i)
    if (scanf("%lf", &ref[i]) != 1) return 2;
  PREPARE(P_DEFAULT, K_DEFAULT);
  for (round = 0; round < 25; ++round) {
    double start = now();
    for (k = 0; k < n; ++k) {
      x[0] = 1e-6 * (k & 1023); /* a position that moves: nothing to hoist */
      CALL(x, xc, ref, P_DEFAULT, K_DEFAULT, &dt, u, xc_next);
      for (i = 0; i < nxc; ++i) xc[i] = xc_next[i];
      sink += u[0];
    }
    double ns = (now() - start) / n * 1e9;
    if (ns < best) best = ns;
  }
  printf("%.2f %g\n", best, sink);
  return 0;
}
