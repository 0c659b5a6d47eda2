/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) iris_gazebo_paper_lqr_casadi_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_sq CASADI_PREFIX(sq)

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

/* Configuration this file was compiled with */
void iris_gazebo_paper_lqr_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int iris_gazebo_paper_lqr_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int iris_gazebo_paper_lqr_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {17, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {36, 1, 1};
static const casadi_int casadi_s4[3] = {91, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {13, 1, 1};
static const casadi_int casadi_s7[3] = {3, 1, 1};

/* iris_gazebo_paper_lqr_kernel_controller:(x[17],xc[4],ref[14],p[36],k[91],dt)->(u[4],xc_next[4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28;
  a00=arg[4]? arg[4][80] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[2]? arg[2][12] : 0;
  a03=2.;
  a02=(a02/a03);
  a03=cos(a02);
  a04=casadi_sq(a03);
  a02=sin(a02);
  a05=casadi_sq(a02);
  a04=(a04-a05);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[2]? arg[2][0] : 0;
  a05=(a05-a06);
  a06=(a04*a05);
  a07=(2.*a03);
  a07=(a07*a02);
  a08=arg[0]? arg[0][1] : 0;
  a09=arg[2]? arg[2][1] : 0;
  a08=(a08-a09);
  a09=(a07*a08);
  a06=(a06+a09);
  a01=(a01*a06);
  a09=arg[4]? arg[4][1] : 0;
  a08=(a04*a08);
  a05=(a07*a05);
  a08=(a08-a05);
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][2] : 0;
  a05=arg[0]? arg[0][2] : 0;
  a10=arg[2]? arg[2][2] : 0;
  a05=(a05-a10);
  a09=(a09*a05);
  a10=arg[4]? arg[4][3] : 0;
  a11=arg[0]? arg[0][3] : 0;
  a12=arg[2]? arg[2][3] : 0;
  a11=(a11-a12);
  a12=(a04*a11);
  a13=arg[0]? arg[0][4] : 0;
  a14=arg[2]? arg[2][4] : 0;
  a13=(a13-a14);
  a14=(a07*a13);
  a12=(a12+a14);
  a10=(a10*a12);
  a14=arg[4]? arg[4][4] : 0;
  a04=(a04*a13);
  a07=(a07*a11);
  a04=(a04-a07);
  a14=(a14*a04);
  a10=(a10+a14);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][5] : 0;
  a10=arg[0]? arg[0][5] : 0;
  a14=arg[2]? arg[2][5] : 0;
  a10=(a10-a14);
  a09=(a09*a10);
  a14=arg[4]? arg[4][6] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a11=(a03*a07);
  a13=arg[0]? arg[0][9] : 0;
  a15=(a02*a13);
  a11=(a11+a15);
  a15=0.;
  a11=(a11<a15);
  a16=-1.;
  a16=(a11?a16:0);
  a11=(!a11);
  a17=1.;
  a11=(a11?a17:0);
  a16=(a16+a11);
  a16=(2.*a16);
  a11=arg[0]? arg[0][7] : 0;
  a18=(a03*a11);
  a19=arg[0]? arg[0][8] : 0;
  a20=(a02*a19);
  a18=(a18+a20);
  a18=(a16*a18);
  a14=(a14*a18);
  a09=(a09+a14);
  a14=arg[4]? arg[4][7] : 0;
  a19=(a03*a19);
  a11=(a02*a11);
  a19=(a19-a11);
  a19=(a16*a19);
  a14=(a14*a19);
  a11=arg[4]? arg[4][8] : 0;
  a03=(a03*a13);
  a02=(a02*a07);
  a03=(a03-a02);
  a16=(a16*a03);
  a11=(a11*a16);
  a03=arg[4]? arg[4][9] : 0;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03*a02);
  a11=(a11+a03);
  a14=(a14+a11);
  a09=(a09+a14);
  a01=(a01+a09);
  a09=arg[4]? arg[4][10] : 0;
  a14=arg[0]? arg[0][11] : 0;
  a09=(a09*a14);
  a11=arg[4]? arg[4][11] : 0;
  a03=arg[0]? arg[0][12] : 0;
  a11=(a11*a03);
  a09=(a09+a11);
  a11=arg[4]? arg[4][12] : 0;
  a07=arg[0]? arg[0][13] : 0;
  a13=arg[4]? arg[4][84] : 0;
  a07=(a07-a13);
  a11=(a11*a07);
  a13=arg[4]? arg[4][13] : 0;
  a20=arg[0]? arg[0][14] : 0;
  a21=arg[4]? arg[4][85] : 0;
  a20=(a20-a21);
  a13=(a13*a20);
  a21=arg[4]? arg[4][14] : 0;
  a22=arg[0]? arg[0][15] : 0;
  a23=arg[4]? arg[4][86] : 0;
  a22=(a22-a23);
  a21=(a21*a22);
  a13=(a13+a21);
  a11=(a11+a13);
  a09=(a09+a11);
  a11=arg[4]? arg[4][15] : 0;
  a13=arg[0]? arg[0][16] : 0;
  a21=arg[4]? arg[4][87] : 0;
  a13=(a13-a21);
  a11=(a11*a13);
  a21=arg[4]? arg[4][16] : 0;
  a23=arg[1]? arg[1][0] : 0;
  a21=(a21*a23);
  a11=(a11+a21);
  a21=arg[4]? arg[4][17] : 0;
  a24=arg[1]? arg[1][1] : 0;
  a21=(a21*a24);
  a25=arg[4]? arg[4][18] : 0;
  a26=arg[1]? arg[1][2] : 0;
  a25=(a25*a26);
  a27=arg[4]? arg[4][19] : 0;
  a28=arg[1]? arg[1][3] : 0;
  a27=(a27*a28);
  a25=(a25+a27);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][81] : 0;
  a01=arg[4]? arg[4][20] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][21] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][22] : 0;
  a09=(a09*a05);
  a11=arg[4]? arg[4][23] : 0;
  a11=(a11*a12);
  a21=arg[4]? arg[4][24] : 0;
  a21=(a21*a04);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][25] : 0;
  a09=(a09*a10);
  a11=arg[4]? arg[4][26] : 0;
  a11=(a11*a18);
  a09=(a09+a11);
  a11=arg[4]? arg[4][27] : 0;
  a11=(a11*a19);
  a21=arg[4]? arg[4][28] : 0;
  a21=(a21*a16);
  a25=arg[4]? arg[4][29] : 0;
  a25=(a25*a02);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][30] : 0;
  a09=(a09*a14);
  a11=arg[4]? arg[4][31] : 0;
  a11=(a11*a03);
  a09=(a09+a11);
  a11=arg[4]? arg[4][32] : 0;
  a11=(a11*a07);
  a21=arg[4]? arg[4][33] : 0;
  a21=(a21*a20);
  a25=arg[4]? arg[4][34] : 0;
  a25=(a25*a22);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a11=arg[4]? arg[4][35] : 0;
  a11=(a11*a13);
  a21=arg[4]? arg[4][36] : 0;
  a21=(a21*a23);
  a11=(a11+a21);
  a21=arg[4]? arg[4][37] : 0;
  a21=(a21*a24);
  a25=arg[4]? arg[4][38] : 0;
  a25=(a25*a26);
  a27=arg[4]? arg[4][39] : 0;
  a27=(a27*a28);
  a25=(a25+a27);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][82] : 0;
  a01=arg[4]? arg[4][40] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][41] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][42] : 0;
  a09=(a09*a05);
  a11=arg[4]? arg[4][43] : 0;
  a11=(a11*a12);
  a21=arg[4]? arg[4][44] : 0;
  a21=(a21*a04);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][45] : 0;
  a09=(a09*a10);
  a11=arg[4]? arg[4][46] : 0;
  a11=(a11*a18);
  a09=(a09+a11);
  a11=arg[4]? arg[4][47] : 0;
  a11=(a11*a19);
  a21=arg[4]? arg[4][48] : 0;
  a21=(a21*a16);
  a25=arg[4]? arg[4][49] : 0;
  a25=(a25*a02);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][50] : 0;
  a09=(a09*a14);
  a11=arg[4]? arg[4][51] : 0;
  a11=(a11*a03);
  a09=(a09+a11);
  a11=arg[4]? arg[4][52] : 0;
  a11=(a11*a07);
  a21=arg[4]? arg[4][53] : 0;
  a21=(a21*a20);
  a25=arg[4]? arg[4][54] : 0;
  a25=(a25*a22);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a11=arg[4]? arg[4][55] : 0;
  a11=(a11*a13);
  a21=arg[4]? arg[4][56] : 0;
  a21=(a21*a23);
  a11=(a11+a21);
  a21=arg[4]? arg[4][57] : 0;
  a21=(a21*a24);
  a25=arg[4]? arg[4][58] : 0;
  a25=(a25*a26);
  a27=arg[4]? arg[4][59] : 0;
  a27=(a27*a28);
  a25=(a25+a27);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[4]? arg[4][83] : 0;
  a01=arg[4]? arg[4][60] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][61] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][62] : 0;
  a09=(a09*a05);
  a11=arg[4]? arg[4][63] : 0;
  a11=(a11*a12);
  a12=arg[4]? arg[4][64] : 0;
  a12=(a12*a04);
  a11=(a11+a12);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][65] : 0;
  a09=(a09*a10);
  a10=arg[4]? arg[4][66] : 0;
  a10=(a10*a18);
  a09=(a09+a10);
  a10=arg[4]? arg[4][67] : 0;
  a10=(a10*a19);
  a19=arg[4]? arg[4][68] : 0;
  a19=(a19*a16);
  a18=arg[4]? arg[4][69] : 0;
  a18=(a18*a02);
  a19=(a19+a18);
  a10=(a10+a19);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][70] : 0;
  a09=(a09*a14);
  a14=arg[4]? arg[4][71] : 0;
  a14=(a14*a03);
  a09=(a09+a14);
  a14=arg[4]? arg[4][72] : 0;
  a14=(a14*a07);
  a07=arg[4]? arg[4][73] : 0;
  a07=(a07*a20);
  a20=arg[4]? arg[4][74] : 0;
  a20=(a20*a22);
  a07=(a07+a20);
  a14=(a14+a07);
  a09=(a09+a14);
  a14=arg[4]? arg[4][75] : 0;
  a14=(a14*a13);
  a13=arg[4]? arg[4][76] : 0;
  a13=(a13*a23);
  a14=(a14+a13);
  a13=arg[4]? arg[4][77] : 0;
  a13=(a13*a24);
  a07=arg[4]? arg[4][78] : 0;
  a07=(a07*a26);
  a20=arg[4]? arg[4][79] : 0;
  a20=(a20*a28);
  a07=(a07+a20);
  a13=(a13+a07);
  a14=(a14+a13);
  a09=(a09+a14);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][3]=a00;
  a00=arg[4]? arg[4][89] : 0;
  a17=(-a00);
  a06=casadi_fmax(a06,a17);
  a06=casadi_fmin(a06,a00);
  a15=arg[5]? arg[5][0] : 0;
  a06=(a06*a15);
  a23=(a23+a06);
  a06=arg[4]? arg[4][88] : 0;
  a01=(-a06);
  a23=casadi_fmax(a23,a01);
  a23=casadi_fmin(a23,a06);
  if (res[1]!=0) res[1][0]=a23;
  a08=casadi_fmax(a08,a17);
  a08=casadi_fmin(a08,a00);
  a08=(a08*a15);
  a24=(a24+a08);
  a24=casadi_fmax(a24,a01);
  a24=casadi_fmin(a24,a06);
  if (res[1]!=0) res[1][1]=a24;
  a05=casadi_fmax(a05,a17);
  a05=casadi_fmin(a05,a00);
  a05=(a05*a15);
  a26=(a26+a05);
  a26=casadi_fmax(a26,a01);
  a26=casadi_fmin(a26,a06);
  if (res[1]!=0) res[1][2]=a26;
  a26=arg[4]? arg[4][90] : 0;
  a05=(-a26);
  a16=casadi_fmax(a16,a05);
  a16=casadi_fmin(a16,a26);
  a16=(a16*a15);
  a28=(a28+a16);
  a28=casadi_fmax(a28,a01);
  a28=casadi_fmin(a28,a06);
  if (res[1]!=0) res[1][3]=a28;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_controller_unrolled(const casadi_real* x, const casadi_real* xc, const casadi_real* ref, const casadi_real* p, const casadi_real* k, const casadi_real* dt, casadi_real* u, casadi_real* xc_next, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = xc;
  arg[2] = ref;
  arg[3] = p;
  arg[4] = k;
  arg[5] = dt;
  res[0] = u;
  res[1] = xc_next;
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_controller_checkout(void) {
  return 0;
}

void iris_gazebo_paper_lqr_kernel_controller_release(int mem) {
}

void iris_gazebo_paper_lqr_kernel_controller_incref(void) {
}

void iris_gazebo_paper_lqr_kernel_controller_decref(void) {
}

casadi_int iris_gazebo_paper_lqr_kernel_controller_n_in(void) { return 6;}

casadi_int iris_gazebo_paper_lqr_kernel_controller_n_out(void) { return 2;}

casadi_real iris_gazebo_paper_lqr_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_controller_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "xc";
    case 2: return "ref";
    case 3: return "p";
    case 4: return "k";
    case 5: return "dt";
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "xc_next";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_controller_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_lqr_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_lqr_kernel_ground:(x[17])->(x_ground[17]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3;
  a0=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[0]? arg[0][2] : 0;
  a1=0.;
  a2=(a0<a1);
  a3=(!a2);
  a3=(a3?a0:0);
  if (res[0]!=0) res[0][2]=a3;
  a3=(!a2);
  a0=arg[0]? arg[0][3] : 0;
  a3=(a3?a0:0);
  if (res[0]!=0) res[0][3]=a3;
  a3=(!a2);
  a0=arg[0]? arg[0][4] : 0;
  a3=(a3?a0:0);
  if (res[0]!=0) res[0][4]=a3;
  a3=arg[0]? arg[0][5] : 0;
  a1=casadi_fmax(a3,a1);
  a1=(a2?a1:0);
  a2=(!a2);
  a2=(a2?a3:0);
  a1=(a1+a2);
  if (res[0]!=0) res[0][5]=a1;
  a1=arg[0]? arg[0][6] : 0;
  if (res[0]!=0) res[0][6]=a1;
  a1=arg[0]? arg[0][7] : 0;
  if (res[0]!=0) res[0][7]=a1;
  a1=arg[0]? arg[0][8] : 0;
  if (res[0]!=0) res[0][8]=a1;
  a1=arg[0]? arg[0][9] : 0;
  if (res[0]!=0) res[0][9]=a1;
  a1=arg[0]? arg[0][10] : 0;
  if (res[0]!=0) res[0][10]=a1;
  a1=arg[0]? arg[0][11] : 0;
  if (res[0]!=0) res[0][11]=a1;
  a1=arg[0]? arg[0][12] : 0;
  if (res[0]!=0) res[0][12]=a1;
  a1=arg[0]? arg[0][13] : 0;
  if (res[0]!=0) res[0][13]=a1;
  a1=arg[0]? arg[0][14] : 0;
  if (res[0]!=0) res[0][14]=a1;
  a1=arg[0]? arg[0][15] : 0;
  if (res[0]!=0) res[0][15]=a1;
  a1=arg[0]? arg[0][16] : 0;
  if (res[0]!=0) res[0][16]=a1;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_ground_checkout(void) {
  return 0;
}

void iris_gazebo_paper_lqr_kernel_ground_release(int mem) {
}

void iris_gazebo_paper_lqr_kernel_ground_incref(void) {
}

void iris_gazebo_paper_lqr_kernel_ground_decref(void) {
}

casadi_int iris_gazebo_paper_lqr_kernel_ground_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_lqr_kernel_ground_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_lqr_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_lqr_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_lqr_kernel_dynamics_setup:(i0[36])->(o0[13]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][30] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a00=(a00*a01);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][4] : 0;
  a02=arg[0]? arg[0][6] : 0;
  a03=(a00*a02);
  a04=arg[0]? arg[0][5] : 0;
  a05=arg[0]? arg[0][2] : 0;
  a06=(a04*a05);
  a03=(a03-a06);
  if (res[0]!=0) res[0][1]=a03;
  a03=(a04*a02);
  a06=arg[0]? arg[0][3] : 0;
  a07=(a00*a06);
  a03=(a03-a07);
  if (res[0]!=0) res[0][2]=a03;
  a03=(a05*a06);
  a07=casadi_sq(a02);
  a03=(a03-a07);
  if (res[0]!=0) res[0][3]=a03;
  a03=arg[0]? arg[0][1] : 0;
  a08=(a03*a05);
  a08=(a08*a06);
  a07=(a07*a03);
  a09=casadi_sq(a04);
  a10=(a09*a05);
  a07=(a07+a10);
  a10=casadi_sq(a00);
  a11=(a10*a06);
  a07=(a07+a11);
  a08=(a08-a07);
  a07=(2.*a00);
  a07=(a07*a04);
  a07=(a07*a02);
  a08=(a08+a07);
  if (res[0]!=0) res[0][4]=a08;
  a00=(a00*a04);
  a02=(a03*a02);
  a00=(a00-a02);
  if (res[0]!=0) res[0][5]=a00;
  a06=(a03*a06);
  a06=(a06-a09);
  if (res[0]!=0) res[0][6]=a06;
  a03=(a03*a05);
  a03=(a03-a10);
  if (res[0]!=0) res[0][7]=a03;
  a03=arg[0]? arg[0][29] : 0;
  a03=(1./a03);
  if (res[0]!=0) res[0][8]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][9]=a01;
  a08=(1./a08);
  if (res[0]!=0) res[0][10]=a08;
  a08=arg[0]? arg[0][28] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][11]=a08;
  a08=arg[0]? arg[0][27] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][12]=a08;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_lqr_kernel_dynamics_setup_release(int mem) {
}

void iris_gazebo_paper_lqr_kernel_dynamics_setup_incref(void) {
}

void iris_gazebo_paper_lqr_kernel_dynamics_setup_decref(void) {
}

casadi_int iris_gazebo_paper_lqr_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_lqr_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_lqr_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int iris_gazebo_paper_lqr_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_lqr_kernel_dynamics_fast:(i0[17],i1[4],i2[3],i3[36],i4[13])->(o0[17]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a03=arg[0]? arg[0][13] : 0;
  a04=casadi_fabs(a03);
  a04=(a03*a04);
  a05=arg[3]? arg[3][22] : 0;
  a06=(a04*a05);
  a07=0.;
  a08=1.;
  a09=arg[0]? arg[0][6] : 0;
  a10=(2.*a09);
  a11=arg[0]? arg[0][7] : 0;
  a12=(a10*a11);
  a13=-2.;
  a14=arg[0]? arg[0][8] : 0;
  a13=(a13*a14);
  a15=arg[0]? arg[0][9] : 0;
  a13=(a13*a15);
  a13=(a12+a13);
  a16=arg[2]? arg[2][1] : 0;
  a01=(a01-a16);
  a16=(a13*a01);
  a17=(a10*a14);
  a18=(2.*a15);
  a19=(a18*a11);
  a19=(a17+a19);
  a20=arg[2]? arg[2][0] : 0;
  a00=(a00-a20);
  a20=(a19*a00);
  a16=(a16-a20);
  a21=arg[2]? arg[2][2] : 0;
  a02=(a02-a21);
  a21=casadi_sq(a14);
  a21=(2.*a21);
  a22=-1.;
  a23=casadi_sq(a11);
  a23=(2.*a23);
  a22=(a22+a23);
  a23=(a21+a22);
  a24=(a02*a23);
  a16=(a16+a24);
  a24=arg[3]? arg[3][7] : 0;
  a25=arg[0]? arg[0][11] : 0;
  a26=(a24*a25);
  a27=(a16+a26);
  a28=arg[3]? arg[3][11] : 0;
  a29=arg[0]? arg[0][10] : 0;
  a30=(a28*a29);
  a27=(a27-a30);
  a27=casadi_fabs(a27);
  a31=arg[4]? arg[4][8] : 0;
  a27=(a27*a31);
  a27=(a08-a27);
  a27=casadi_fmax(a07,a27);
  a06=(a06*a27);
  a27=arg[3]? arg[3][32] : 0;
  a32=(a27*a03);
  a33=(a13*a01);
  a20=(a20-a33);
  a33=(a02*a23);
  a20=(a20-a33);
  a30=(a20+a30);
  a30=(a30-a26);
  a32=(a32*a30);
  a06=(a06-a32);
  a32=(a06*a19);
  a30=arg[0]? arg[0][14] : 0;
  a26=casadi_fabs(a30);
  a26=(a30*a26);
  a33=(a26*a05);
  a34=arg[3]? arg[3][8] : 0;
  a35=(a34*a25);
  a36=(a16+a35);
  a37=arg[3]? arg[3][12] : 0;
  a38=(a37*a29);
  a36=(a36-a38);
  a36=casadi_fabs(a36);
  a36=(a36*a31);
  a36=(a08-a36);
  a36=casadi_fmax(a07,a36);
  a33=(a33*a36);
  a36=(a27*a30);
  a38=(a20+a38);
  a38=(a38-a35);
  a36=(a36*a38);
  a33=(a33-a36);
  a36=(a33*a19);
  a32=(a32+a36);
  a36=arg[0]? arg[0][15] : 0;
  a38=casadi_fabs(a36);
  a35=(a38*a05);
  a35=(a35*a36);
  a39=arg[3]? arg[3][9] : 0;
  a40=(a39*a25);
  a41=(a16+a40);
  a42=arg[3]? arg[3][13] : 0;
  a43=(a42*a29);
  a41=(a41-a43);
  a41=casadi_fabs(a41);
  a41=(a41*a31);
  a41=(a08-a41);
  a41=casadi_fmax(a07,a41);
  a35=(a35*a41);
  a41=(a27*a36);
  a43=(a20+a43);
  a43=(a43-a40);
  a41=(a41*a43);
  a35=(a35-a41);
  a41=(a35*a19);
  a32=(a32+a41);
  a41=arg[0]? arg[0][16] : 0;
  a43=casadi_fabs(a41);
  a05=(a43*a05);
  a05=(a05*a41);
  a40=arg[3]? arg[3][10] : 0;
  a44=(a40*a25);
  a16=(a16+a44);
  a45=arg[3]? arg[3][14] : 0;
  a46=(a45*a29);
  a16=(a16-a46);
  a16=casadi_fabs(a16);
  a16=(a16*a31);
  a16=(a08-a16);
  a16=casadi_fmax(a07,a16);
  a05=(a05*a16);
  a27=(a27*a41);
  a46=(a20+a46);
  a46=(a46-a44);
  a27=(a27*a46);
  a05=(a05-a27);
  a27=(a05*a19);
  a32=(a32+a27);
  a08=(a08-a21);
  a21=casadi_sq(a15);
  a21=(2.*a21);
  a08=(a08-a21);
  a27=(2.*a11);
  a27=(a27*a15);
  a27=(a27-a17);
  a17=(a02*a27);
  a46=(a08*a00);
  a17=(a17+a46);
  a10=(a10*a15);
  a46=(2.*a11);
  a46=(a46*a14);
  a44=(a10+a46);
  a16=(a44*a01);
  a17=(a17+a16);
  a16=1.0000000000000001e-18;
  a31=casadi_sq(a20);
  a16=(a16+a31);
  a18=(a18*a14);
  a12=(a12+a18);
  a02=(a02*a12);
  a46=(a46-a10);
  a00=(a46*a00);
  a02=(a02+a00);
  a22=(a22+a21);
  a01=(a22*a01);
  a02=(a02-a01);
  a01=casadi_sq(a02);
  a16=(a16+a01);
  a01=casadi_sq(a17);
  a16=(a16+a01);
  a16=sqrt(a16);
  a01=(a17*a16);
  a21=arg[3]? arg[3][33] : 0;
  a01=(a01*a21);
  a21=(a08*a01);
  a32=(a32-a21);
  a21=arg[3]? arg[3][31] : 0;
  a00=(a21*a03);
  a10=arg[3]? arg[3][15] : 0;
  a18=(a10*a25);
  a18=(a17+a18);
  a31=arg[0]? arg[0][12] : 0;
  a47=(a28*a31);
  a18=(a18-a47);
  a47=(a00*a18);
  a48=(a08*a47);
  a32=(a32-a48);
  a48=(a21*a30);
  a49=arg[3]? arg[3][16] : 0;
  a50=(a49*a25);
  a50=(a17+a50);
  a51=(a37*a31);
  a50=(a50-a51);
  a51=(a48*a50);
  a52=(a08*a51);
  a32=(a32-a52);
  a52=(a21*a36);
  a53=arg[3]? arg[3][17] : 0;
  a54=(a53*a25);
  a54=(a17+a54);
  a55=(a42*a31);
  a54=(a54-a55);
  a55=(a52*a54);
  a56=(a08*a55);
  a32=(a32-a56);
  a56=(a21*a41);
  a57=arg[3]? arg[3][18] : 0;
  a58=(a57*a25);
  a17=(a17+a58);
  a58=(a45*a31);
  a17=(a17-a58);
  a58=(a56*a17);
  a08=(a08*a58);
  a32=(a32-a08);
  a08=(a02*a16);
  a59=arg[3]? arg[3][34] : 0;
  a08=(a08*a59);
  a59=(a46*a08);
  a32=(a32-a59);
  a59=(a24*a31);
  a59=(a02+a59);
  a60=(a10*a29);
  a59=(a59-a60);
  a00=(a00*a59);
  a59=(a46*a00);
  a32=(a32-a59);
  a59=(a34*a31);
  a59=(a02+a59);
  a60=(a49*a29);
  a59=(a59-a60);
  a48=(a48*a59);
  a59=(a46*a48);
  a32=(a32-a59);
  a59=(a39*a31);
  a59=(a02+a59);
  a60=(a53*a29);
  a59=(a59-a60);
  a52=(a52*a59);
  a59=(a46*a52);
  a32=(a32-a59);
  a59=(a40*a31);
  a02=(a02+a59);
  a59=(a57*a29);
  a02=(a02-a59);
  a56=(a56*a02);
  a46=(a46*a56);
  a32=(a32-a46);
  a20=(a20*a16);
  a16=arg[3]? arg[3][35] : 0;
  a20=(a20*a16);
  a19=(a19*a20);
  a32=(a32-a19);
  a19=arg[4]? arg[4][9] : 0;
  a32=(a32*a19);
  if (res[0]!=0) res[0][3]=a32;
  a32=(a13*a20);
  a16=(a13*a06);
  a46=(a13*a33);
  a16=(a16+a46);
  a46=(a13*a35);
  a16=(a16+a46);
  a13=(a13*a05);
  a16=(a16+a13);
  a32=(a32-a16);
  a16=(a22*a08);
  a32=(a32+a16);
  a16=(a22*a00);
  a32=(a32+a16);
  a16=(a22*a48);
  a32=(a32+a16);
  a16=(a22*a52);
  a32=(a32+a16);
  a22=(a22*a56);
  a32=(a32+a22);
  a22=(a44*a01);
  a32=(a32-a22);
  a22=(a44*a47);
  a32=(a32-a22);
  a22=(a44*a51);
  a32=(a32-a22);
  a22=(a44*a55);
  a32=(a32-a22);
  a44=(a44*a58);
  a32=(a32-a44);
  a32=(a32*a19);
  if (res[0]!=0) res[0][4]=a32;
  a20=(a23*a20);
  a32=(a23*a06);
  a44=(a23*a33);
  a32=(a32+a44);
  a44=(a23*a35);
  a32=(a32+a44);
  a23=(a23*a05);
  a32=(a32+a23);
  a20=(a20-a32);
  a08=(a12*a08);
  a20=(a20-a08);
  a08=(a12*a00);
  a20=(a20-a08);
  a08=(a12*a48);
  a20=(a20-a08);
  a08=(a12*a52);
  a20=(a20-a08);
  a12=(a12*a56);
  a20=(a20-a12);
  a01=(a27*a01);
  a20=(a20-a01);
  a01=(a27*a47);
  a20=(a20-a01);
  a01=(a27*a51);
  a20=(a20-a01);
  a01=(a27*a55);
  a20=(a20-a01);
  a27=(a27*a58);
  a20=(a20-a27);
  a27=arg[4]? arg[4][0] : 0;
  a20=(a20-a27);
  a20=(a20*a19);
  if (res[0]!=0) res[0][5]=a20;
  a20=5.0000000000000000e-01;
  a19=(a20*a29);
  a27=(a19*a11);
  a01=(a20*a14);
  a12=(a01*a25);
  a27=(a27+a12);
  a12=(a20*a15);
  a08=(a12*a31);
  a27=(a27+a08);
  a27=(-a27);
  if (res[0]!=0) res[0][6]=a27;
  a27=(a19*a09);
  a01=(a01*a31);
  a27=(a27+a01);
  a12=(a12*a25);
  a27=(a27-a12);
  if (res[0]!=0) res[0][7]=a27;
  a15=(a19*a15);
  a09=(a20*a09);
  a27=(a09*a25);
  a15=(a15+a27);
  a20=(a20*a11);
  a11=(a20*a31);
  a15=(a15-a11);
  if (res[0]!=0) res[0][8]=a15;
  a09=(a09*a31);
  a20=(a20*a25);
  a09=(a09+a20);
  a19=(a19*a14);
  a09=(a09-a19);
  if (res[0]!=0) res[0][9]=a09;
  a09=arg[4]? arg[4][1] : 0;
  a19=arg[3]? arg[3][1] : 0;
  a19=(a19*a29);
  a14=arg[3]? arg[3][4] : 0;
  a20=(a14*a25);
  a19=(a19+a20);
  a20=arg[3]? arg[3][5] : 0;
  a15=(a20*a31);
  a19=(a19+a15);
  a15=(a19*a25);
  a11=arg[3]? arg[3][23] : 0;
  a04=(a04*a11);
  a15=(a15-a04);
  a26=(a26*a11);
  a15=(a15-a26);
  a26=(a00*a24);
  a15=(a15-a26);
  a26=(a48*a34);
  a15=(a15-a26);
  a26=(a52*a39);
  a15=(a15-a26);
  a26=(a56*a40);
  a15=(a15-a26);
  a14=(a14*a29);
  a26=arg[3]? arg[3][2] : 0;
  a26=(a26*a25);
  a14=(a14+a26);
  a26=arg[3]? arg[3][6] : 0;
  a04=(a26*a31);
  a14=(a14+a04);
  a04=(a14*a29);
  a15=(a15-a04);
  a38=(a38*a11);
  a38=(a38*a36);
  a15=(a15+a38);
  a43=(a43*a11);
  a43=(a43*a41);
  a15=(a15+a43);
  a18=(a18*a21);
  a18=(a18*a03);
  a18=(a18*a28);
  a15=(a15+a18);
  a50=(a50*a21);
  a50=(a50*a30);
  a50=(a50*a37);
  a15=(a15+a50);
  a54=(a54*a21);
  a54=(a54*a36);
  a54=(a54*a42);
  a15=(a15+a54);
  a17=(a17*a21);
  a17=(a17*a41);
  a17=(a17*a45);
  a15=(a15+a17);
  a17=(a09*a15);
  a21=arg[4]? arg[4][2] : 0;
  a20=(a20*a29);
  a26=(a26*a25);
  a20=(a20+a26);
  a26=arg[3]? arg[3][3] : 0;
  a26=(a26*a31);
  a20=(a20+a26);
  a26=(a20*a29);
  a24=(a06*a24);
  a26=(a26-a24);
  a34=(a33*a34);
  a26=(a26-a34);
  a39=(a35*a39);
  a26=(a26-a39);
  a40=(a05*a40);
  a26=(a26-a40);
  a47=(a47*a10);
  a26=(a26-a47);
  a51=(a51*a49);
  a26=(a26-a51);
  a55=(a55*a53);
  a26=(a26-a55);
  a58=(a58*a57);
  a26=(a26-a58);
  a19=(a19*a31);
  a26=(a26-a19);
  a19=arg[3]? arg[3][24] : 0;
  a58=(a19*a29);
  a55=(a58*a36);
  a26=(a26-a55);
  a58=(a58*a41);
  a26=(a26-a58);
  a58=(a19*a03);
  a58=(a58*a29);
  a26=(a26+a58);
  a58=(a19*a30);
  a58=(a58*a29);
  a26=(a26+a58);
  a58=(a21*a26);
  a17=(a17+a58);
  a06=(a06*a28);
  a33=(a33*a37);
  a06=(a06+a33);
  a35=(a35*a42);
  a06=(a06+a35);
  a05=(a05*a45);
  a06=(a06+a05);
  a00=(a00*a10);
  a06=(a06+a00);
  a48=(a48*a49);
  a06=(a06+a48);
  a52=(a52*a53);
  a06=(a06+a52);
  a56=(a56*a57);
  a06=(a06+a56);
  a14=(a14*a31);
  a06=(a06+a14);
  a19=(a19*a25);
  a14=(a19*a36);
  a06=(a06+a14);
  a14=(a19*a41);
  a06=(a06+a14);
  a20=(a20*a25);
  a06=(a06-a20);
  a20=(a19*a03);
  a06=(a06-a20);
  a19=(a19*a30);
  a06=(a06-a19);
  a19=arg[4]? arg[4][3] : 0;
  a19=(a06*a19);
  a17=(a17+a19);
  a19=arg[4]? arg[4][10] : 0;
  a17=(a17*a19);
  if (res[0]!=0) res[0][10]=a17;
  a21=(a06*a21);
  a17=arg[4]? arg[4][5] : 0;
  a20=(a15*a17);
  a21=(a21+a20);
  a20=arg[4]? arg[4][6] : 0;
  a20=(a26*a20);
  a21=(a21+a20);
  a21=(a21*a19);
  if (res[0]!=0) res[0][11]=a21;
  a06=(a06*a09);
  a26=(a26*a17);
  a06=(a06+a26);
  a26=arg[4]? arg[4][7] : 0;
  a15=(a15*a26);
  a06=(a06+a15);
  a06=(a06*a19);
  if (res[0]!=0) res[0][12]=a06;
  a06=arg[3]? arg[3][26] : 0;
  a03=(a06-a03);
  a19=arg[3]? arg[3][25] : 0;
  a15=arg[1]? arg[1][0] : 0;
  a15=(a19*a15);
  a03=(a03+a15);
  a15=casadi_fmin(a07,a03);
  a26=arg[4]? arg[4][11] : 0;
  a15=(a15*a26);
  a03=casadi_fmax(a07,a03);
  a17=arg[4]? arg[4][12] : 0;
  a03=(a03*a17);
  a15=(a15+a03);
  if (res[0]!=0) res[0][13]=a15;
  a30=(a06-a30);
  a15=arg[1]? arg[1][1] : 0;
  a15=(a19*a15);
  a30=(a30+a15);
  a15=casadi_fmin(a07,a30);
  a15=(a15*a26);
  a30=casadi_fmax(a07,a30);
  a30=(a30*a17);
  a15=(a15+a30);
  if (res[0]!=0) res[0][14]=a15;
  a36=(a06-a36);
  a15=arg[1]? arg[1][2] : 0;
  a15=(a19*a15);
  a36=(a36+a15);
  a15=casadi_fmin(a07,a36);
  a15=(a15*a26);
  a36=casadi_fmax(a07,a36);
  a36=(a36*a17);
  a15=(a15+a36);
  if (res[0]!=0) res[0][15]=a15;
  a06=(a06-a41);
  a41=arg[1]? arg[1][3] : 0;
  a19=(a19*a41);
  a06=(a06+a19);
  a19=casadi_fmin(a07,a06);
  a19=(a19*a26);
  a07=casadi_fmax(a07,a06);
  a07=(a07*a17);
  a19=(a19+a07);
  if (res[0]!=0) res[0][16]=a19;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_dynamics_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_dynamics_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_dynamics_fast_checkout(void) {
  return 0;
}

void iris_gazebo_paper_lqr_kernel_dynamics_fast_release(int mem) {
}

void iris_gazebo_paper_lqr_kernel_dynamics_fast_incref(void) {
}

void iris_gazebo_paper_lqr_kernel_dynamics_fast_decref(void) {
}

casadi_int iris_gazebo_paper_lqr_kernel_dynamics_fast_n_in(void) { return 5;}

casadi_int iris_gazebo_paper_lqr_kernel_dynamics_fast_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_lqr_kernel_dynamics_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_dynamics_fast_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_dynamics_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_dynamics_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s7;
    case 3: return casadi_s3;
    case 4: return casadi_s6;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_dynamics_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_lqr_kernel_dynamics_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_dynamics_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_lqr_kernel_controller_setup:(i0[36],i1[91],i2)->(o0[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0;
  a0=arg[1]? arg[1][89] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[1]? arg[1][88] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[1]? arg[1][90] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][2]=a0;
  a0=5.0000000000000000e-01;
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_controller_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_lqr_kernel_controller_setup_release(int mem) {
}

void iris_gazebo_paper_lqr_kernel_controller_setup_incref(void) {
}

void iris_gazebo_paper_lqr_kernel_controller_setup_decref(void) {
}

casadi_int iris_gazebo_paper_lqr_kernel_controller_setup_n_in(void) { return 3;}

casadi_int iris_gazebo_paper_lqr_kernel_controller_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_lqr_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_lqr_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_lqr_kernel_controller_fast:(i0[17],i1[4],i2[14],i3[36],i4[91],i5,i6[4])->(o0[4],o1[4]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28;
  a00=arg[4]? arg[4][80] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[2]? arg[2][12] : 0;
  a03=arg[6]? arg[6][3] : 0;
  a02=(a02*a03);
  a03=cos(a02);
  a04=casadi_sq(a03);
  a02=sin(a02);
  a05=casadi_sq(a02);
  a04=(a04-a05);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[2]? arg[2][0] : 0;
  a05=(a05-a06);
  a06=(a04*a05);
  a07=(2.*a03);
  a07=(a07*a02);
  a08=arg[0]? arg[0][1] : 0;
  a09=arg[2]? arg[2][1] : 0;
  a08=(a08-a09);
  a09=(a07*a08);
  a06=(a06+a09);
  a01=(a01*a06);
  a09=arg[4]? arg[4][1] : 0;
  a08=(a04*a08);
  a05=(a07*a05);
  a08=(a08-a05);
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][2] : 0;
  a05=arg[0]? arg[0][2] : 0;
  a10=arg[2]? arg[2][2] : 0;
  a05=(a05-a10);
  a09=(a09*a05);
  a10=arg[4]? arg[4][3] : 0;
  a11=arg[0]? arg[0][3] : 0;
  a12=arg[2]? arg[2][3] : 0;
  a11=(a11-a12);
  a12=(a04*a11);
  a13=arg[0]? arg[0][4] : 0;
  a14=arg[2]? arg[2][4] : 0;
  a13=(a13-a14);
  a14=(a07*a13);
  a12=(a12+a14);
  a10=(a10*a12);
  a14=arg[4]? arg[4][4] : 0;
  a04=(a04*a13);
  a07=(a07*a11);
  a04=(a04-a07);
  a14=(a14*a04);
  a10=(a10+a14);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][5] : 0;
  a10=arg[0]? arg[0][5] : 0;
  a14=arg[2]? arg[2][5] : 0;
  a10=(a10-a14);
  a09=(a09*a10);
  a14=arg[4]? arg[4][6] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a11=(a03*a07);
  a13=arg[0]? arg[0][9] : 0;
  a15=(a02*a13);
  a11=(a11+a15);
  a15=0.;
  a11=(a11<a15);
  a16=-1.;
  a16=(a11?a16:0);
  a11=(!a11);
  a17=1.;
  a11=(a11?a17:0);
  a16=(a16+a11);
  a16=(2.*a16);
  a11=arg[0]? arg[0][7] : 0;
  a18=(a03*a11);
  a19=arg[0]? arg[0][8] : 0;
  a20=(a02*a19);
  a18=(a18+a20);
  a18=(a16*a18);
  a14=(a14*a18);
  a09=(a09+a14);
  a14=arg[4]? arg[4][7] : 0;
  a19=(a03*a19);
  a11=(a02*a11);
  a19=(a19-a11);
  a19=(a16*a19);
  a14=(a14*a19);
  a11=arg[4]? arg[4][8] : 0;
  a03=(a03*a13);
  a02=(a02*a07);
  a03=(a03-a02);
  a16=(a16*a03);
  a11=(a11*a16);
  a03=arg[4]? arg[4][9] : 0;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03*a02);
  a11=(a11+a03);
  a14=(a14+a11);
  a09=(a09+a14);
  a01=(a01+a09);
  a09=arg[4]? arg[4][10] : 0;
  a14=arg[0]? arg[0][11] : 0;
  a09=(a09*a14);
  a11=arg[4]? arg[4][11] : 0;
  a03=arg[0]? arg[0][12] : 0;
  a11=(a11*a03);
  a09=(a09+a11);
  a11=arg[4]? arg[4][12] : 0;
  a07=arg[0]? arg[0][13] : 0;
  a13=arg[4]? arg[4][84] : 0;
  a07=(a07-a13);
  a11=(a11*a07);
  a13=arg[4]? arg[4][13] : 0;
  a20=arg[0]? arg[0][14] : 0;
  a21=arg[4]? arg[4][85] : 0;
  a20=(a20-a21);
  a13=(a13*a20);
  a21=arg[4]? arg[4][14] : 0;
  a22=arg[0]? arg[0][15] : 0;
  a23=arg[4]? arg[4][86] : 0;
  a22=(a22-a23);
  a21=(a21*a22);
  a13=(a13+a21);
  a11=(a11+a13);
  a09=(a09+a11);
  a11=arg[4]? arg[4][15] : 0;
  a13=arg[0]? arg[0][16] : 0;
  a21=arg[4]? arg[4][87] : 0;
  a13=(a13-a21);
  a11=(a11*a13);
  a21=arg[4]? arg[4][16] : 0;
  a23=arg[1]? arg[1][0] : 0;
  a21=(a21*a23);
  a11=(a11+a21);
  a21=arg[4]? arg[4][17] : 0;
  a24=arg[1]? arg[1][1] : 0;
  a21=(a21*a24);
  a25=arg[4]? arg[4][18] : 0;
  a26=arg[1]? arg[1][2] : 0;
  a25=(a25*a26);
  a27=arg[4]? arg[4][19] : 0;
  a28=arg[1]? arg[1][3] : 0;
  a27=(a27*a28);
  a25=(a25+a27);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][81] : 0;
  a01=arg[4]? arg[4][20] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][21] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][22] : 0;
  a09=(a09*a05);
  a11=arg[4]? arg[4][23] : 0;
  a11=(a11*a12);
  a21=arg[4]? arg[4][24] : 0;
  a21=(a21*a04);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][25] : 0;
  a09=(a09*a10);
  a11=arg[4]? arg[4][26] : 0;
  a11=(a11*a18);
  a09=(a09+a11);
  a11=arg[4]? arg[4][27] : 0;
  a11=(a11*a19);
  a21=arg[4]? arg[4][28] : 0;
  a21=(a21*a16);
  a25=arg[4]? arg[4][29] : 0;
  a25=(a25*a02);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][30] : 0;
  a09=(a09*a14);
  a11=arg[4]? arg[4][31] : 0;
  a11=(a11*a03);
  a09=(a09+a11);
  a11=arg[4]? arg[4][32] : 0;
  a11=(a11*a07);
  a21=arg[4]? arg[4][33] : 0;
  a21=(a21*a20);
  a25=arg[4]? arg[4][34] : 0;
  a25=(a25*a22);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a11=arg[4]? arg[4][35] : 0;
  a11=(a11*a13);
  a21=arg[4]? arg[4][36] : 0;
  a21=(a21*a23);
  a11=(a11+a21);
  a21=arg[4]? arg[4][37] : 0;
  a21=(a21*a24);
  a25=arg[4]? arg[4][38] : 0;
  a25=(a25*a26);
  a27=arg[4]? arg[4][39] : 0;
  a27=(a27*a28);
  a25=(a25+a27);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][82] : 0;
  a01=arg[4]? arg[4][40] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][41] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][42] : 0;
  a09=(a09*a05);
  a11=arg[4]? arg[4][43] : 0;
  a11=(a11*a12);
  a21=arg[4]? arg[4][44] : 0;
  a21=(a21*a04);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][45] : 0;
  a09=(a09*a10);
  a11=arg[4]? arg[4][46] : 0;
  a11=(a11*a18);
  a09=(a09+a11);
  a11=arg[4]? arg[4][47] : 0;
  a11=(a11*a19);
  a21=arg[4]? arg[4][48] : 0;
  a21=(a21*a16);
  a25=arg[4]? arg[4][49] : 0;
  a25=(a25*a02);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][50] : 0;
  a09=(a09*a14);
  a11=arg[4]? arg[4][51] : 0;
  a11=(a11*a03);
  a09=(a09+a11);
  a11=arg[4]? arg[4][52] : 0;
  a11=(a11*a07);
  a21=arg[4]? arg[4][53] : 0;
  a21=(a21*a20);
  a25=arg[4]? arg[4][54] : 0;
  a25=(a25*a22);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a11=arg[4]? arg[4][55] : 0;
  a11=(a11*a13);
  a21=arg[4]? arg[4][56] : 0;
  a21=(a21*a23);
  a11=(a11+a21);
  a21=arg[4]? arg[4][57] : 0;
  a21=(a21*a24);
  a25=arg[4]? arg[4][58] : 0;
  a25=(a25*a26);
  a27=arg[4]? arg[4][59] : 0;
  a27=(a27*a28);
  a25=(a25+a27);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[4]? arg[4][83] : 0;
  a01=arg[4]? arg[4][60] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][61] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][62] : 0;
  a09=(a09*a05);
  a11=arg[4]? arg[4][63] : 0;
  a11=(a11*a12);
  a12=arg[4]? arg[4][64] : 0;
  a12=(a12*a04);
  a11=(a11+a12);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][65] : 0;
  a09=(a09*a10);
  a10=arg[4]? arg[4][66] : 0;
  a10=(a10*a18);
  a09=(a09+a10);
  a10=arg[4]? arg[4][67] : 0;
  a10=(a10*a19);
  a19=arg[4]? arg[4][68] : 0;
  a19=(a19*a16);
  a18=arg[4]? arg[4][69] : 0;
  a18=(a18*a02);
  a19=(a19+a18);
  a10=(a10+a19);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][70] : 0;
  a09=(a09*a14);
  a14=arg[4]? arg[4][71] : 0;
  a14=(a14*a03);
  a09=(a09+a14);
  a14=arg[4]? arg[4][72] : 0;
  a14=(a14*a07);
  a07=arg[4]? arg[4][73] : 0;
  a07=(a07*a20);
  a20=arg[4]? arg[4][74] : 0;
  a20=(a20*a22);
  a07=(a07+a20);
  a14=(a14+a07);
  a09=(a09+a14);
  a14=arg[4]? arg[4][75] : 0;
  a14=(a14*a13);
  a13=arg[4]? arg[4][76] : 0;
  a13=(a13*a23);
  a14=(a14+a13);
  a13=arg[4]? arg[4][77] : 0;
  a13=(a13*a24);
  a07=arg[4]? arg[4][78] : 0;
  a07=(a07*a26);
  a20=arg[4]? arg[4][79] : 0;
  a20=(a20*a28);
  a07=(a07+a20);
  a13=(a13+a07);
  a14=(a14+a13);
  a09=(a09+a14);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][3]=a00;
  a00=arg[6]? arg[6][0] : 0;
  a06=casadi_fmax(a06,a00);
  a17=arg[4]? arg[4][89] : 0;
  a06=casadi_fmin(a06,a17);
  a15=arg[5]? arg[5][0] : 0;
  a06=(a06*a15);
  a23=(a23+a06);
  a06=arg[6]? arg[6][1] : 0;
  a23=casadi_fmax(a23,a06);
  a01=arg[4]? arg[4][88] : 0;
  a23=casadi_fmin(a23,a01);
  if (res[1]!=0) res[1][0]=a23;
  a08=casadi_fmax(a08,a00);
  a08=casadi_fmin(a08,a17);
  a08=(a08*a15);
  a24=(a24+a08);
  a24=casadi_fmax(a24,a06);
  a24=casadi_fmin(a24,a01);
  if (res[1]!=0) res[1][1]=a24;
  a05=casadi_fmax(a05,a00);
  a05=casadi_fmin(a05,a17);
  a05=(a05*a15);
  a26=(a26+a05);
  a26=casadi_fmax(a26,a06);
  a26=casadi_fmin(a26,a01);
  if (res[1]!=0) res[1][2]=a26;
  a26=arg[6]? arg[6][2] : 0;
  a16=casadi_fmax(a16,a26);
  a26=arg[4]? arg[4][90] : 0;
  a16=casadi_fmin(a16,a26);
  a16=(a16*a15);
  a28=(a28+a16);
  a28=casadi_fmax(a28,a06);
  a28=casadi_fmin(a28,a01);
  if (res[1]!=0) res[1][3]=a28;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_controller_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_controller_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  arg[5] = i5;
  arg[6] = i6;
  res[0] = o0;
  res[1] = o1;
  return casadi_f5(arg, res, iw, w, mem);
}

int iris_gazebo_paper_lqr_kernel_controller_fast_checkout(void) {
  return 0;
}

void iris_gazebo_paper_lqr_kernel_controller_fast_release(int mem) {
}

void iris_gazebo_paper_lqr_kernel_controller_fast_incref(void) {
}

void iris_gazebo_paper_lqr_kernel_controller_fast_decref(void) {
}

casadi_int iris_gazebo_paper_lqr_kernel_controller_fast_n_in(void) { return 7;}

casadi_int iris_gazebo_paper_lqr_kernel_controller_fast_n_out(void) { return 2;}

casadi_real iris_gazebo_paper_lqr_kernel_controller_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_controller_fast_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    case 5: return "i5";
    case 6: return "i6";
    default: return 0;
  }
}

const char* iris_gazebo_paper_lqr_kernel_controller_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_controller_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s5;
    case 6: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_lqr_kernel_controller_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_lqr_kernel_controller_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_lqr_kernel_controller_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


