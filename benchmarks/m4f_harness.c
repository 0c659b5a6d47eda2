/* The float C of the paper frame (model and paper law) as a Cortex-M4F runs it, for an emulator: no C library
   start-up, no allocation; numbers in and out as raw little-endian float32 over Linux's read and write system calls
   (qemu-arm's user mode). Its input, then its output:
     dynamics:    int32 n, then n rows of x, u, d        → n rows of xdot
     closed loop: int32 n_periods, int32 substeps, int32 ground, float period, x0, xc0, k, then n_periods rows of
                  ref, d                                  → n_periods rows of x after each period
   Exits 1 where the input ends early or a call reports a non-finite result. */
#include "paper_full.h"
#include "paper_full_paper.h"

#define NX PAPER_FULL_NX
#define NU PAPER_FULL_NU
#define ND PAPER_FULL_ND
#define NXC PAPER_FULL_PAPER_NXC
#define NK PAPER_FULL_PAPER_NK
#define NREF PAPER_FULL_PAPER_NREF

static int sys_call3(int number, int a, int b, int c) {
  register int r0 __asm__("r0") = a;
  register int r1 __asm__("r1") = b;
  register int r2 __asm__("r2") = c;
  register int r7 __asm__("r7") = number;
  __asm__ volatile("svc #0" : "+r"(r0) : "r"(r1), "r"(r2), "r"(r7) : "memory");
  return r0;
}

static void leave(int code) {
  sys_call3(1, code, 0, 0); /* exit */
  for (;;) {
  }
}

static void get(void *to, int n) {
  char *p = (char *)to;
  while (n > 0) {
    int got = sys_call3(3, 0, (int)p, n); /* read */
    if (got <= 0) leave(1);
    p += got;
    n -= got;
  }
}

static void put(const void *from, int n) {
  const char *p = (const char *)from;
  while (n > 0) {
    int done = sys_call3(4, 1, (int)p, n); /* write */
    if (done <= 0) leave(1);
    p += done;
    n -= done;
  }
}

static int get_int(void) {
  int v;
  get(&v, sizeof v);
  return v;
}

static void dynamics_rows(void) {
  float x[NX], u[NU], d[ND], xdot[NX];
  int n = get_int(), r;
  for (r = 0; r < n; ++r) {
    get(x, sizeof x);
    get(u, sizeof u);
    get(d, sizeof d);
    if (paper_full_dynamics(x, u, d, paper_full_p_default, xdot)) leave(1);
    put(xdot, sizeof xdot);
  }
}

static void closed_loop(void) {
  float x[NX], above[NX], xc[NXC], xc_next[NXC], k[NK], ref[NREF], d[ND], u[NU], period, h;
  int n = get_int(), substeps = get_int(), ground = get_int(), j, i;
  get(&period, sizeof period);
  get(x, sizeof x);
  get(xc, sizeof xc);
  get(k, sizeof k);
  h = period / (float)substeps;
  for (j = 0; j < n; ++j) {
    get(ref, sizeof ref);
    get(d, sizeof d);
    if (paper_full_paper_controller(x, xc, ref, paper_full_p_default, k, &period, u, xc_next)) leave(1);
    for (i = 0; i < NXC; ++i) xc[i] = xc_next[i];
    for (i = 0; i < substeps; ++i)
      if (paper_full_step(x, u, d, paper_full_p_default, h)) leave(1);
    if (ground) {
      for (i = 0; i < NX; ++i) above[i] = x[i];
      paper_full_paper_ground(above, x);
    }
    put(x, sizeof x);
  }
}

void _start(void) {
  dynamics_rows();
  closed_loop();
  leave(0);
}
