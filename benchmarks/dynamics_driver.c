/* Times one generated dynamics function: MODEL_DYNAMICS(x, u, d, p, xdot) is defined by the compiler's -D, and REAL
   (double unless -DREAL=float: the single-precision build). */
#define _POSIX_C_SOURCE 199309L  /* clock_gettime under -std=c99 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#ifndef REAL
#define REAL double
#endif
int MODEL_DYNAMICS(const REAL *x, const REAL *u, const REAL *d, const REAL *p, REAL *xdot);
extern const REAL MODEL_P_DEFAULT[];

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv) {
  const int nx = atoi(argv[1]), nu = atoi(argv[2]), n = atoi(argv[3]);
  REAL x[64] = {0}, u[16] = {0}, d[3] = {0}, xdot[64];
  double sink = 0.0, best = 1e30;
  int i, k, round;
  for (i = 0; i < nx; ++i) x[i] = (REAL)(0.01 * (i + 1));
  x[6] = 1.0;
  for (i = 13; i < 13 + nu; ++i) x[i] = (REAL)(520.0 + i); /* rotor speeds */
  for (i = 0; i < nu; ++i) u[i] = (REAL)0.58;
  for (round = 0; round < 5; ++round) {
    double start = now();
    for (k = 0; k < n; ++k) {
      x[0] = (REAL)(1e-9 * k); /* defeat hoisting */
      MODEL_DYNAMICS(x, u, d, MODEL_P_DEFAULT, xdot);
      sink += xdot[10];
    }
    double ns = (now() - start) / n * 1e9;
    if (ns < best) best = ns;
  }
  printf("%.2f %g\n", best, sink);
  return 0;
}
