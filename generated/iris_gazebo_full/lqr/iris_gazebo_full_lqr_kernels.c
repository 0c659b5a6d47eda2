/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) iris_gazebo_full_lqr_casadi_ ## ID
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
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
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

/* Configuration this file was compiled with */
void iris_gazebo_full_lqr_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int iris_gazebo_full_lqr_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int iris_gazebo_full_lqr_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {17, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {36, 1, 1};
static const casadi_int casadi_s4[3] = {91, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {32, 1, 1};

/* iris_gazebo_full_lqr_kernel_controller:(x[17],xc[4],ref[14],p[36],k[91],dt)->(u[4],xc_next[4]) */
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

int iris_gazebo_full_lqr_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_full_lqr_kernel_controller_unrolled(const casadi_real* x, const casadi_real* xc, const casadi_real* ref, const casadi_real* p, const casadi_real* k, const casadi_real* dt, casadi_real* u, casadi_real* xc_next, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int iris_gazebo_full_lqr_kernel_controller_checkout(void) {
  return 0;
}

void iris_gazebo_full_lqr_kernel_controller_release(int mem) {
}

void iris_gazebo_full_lqr_kernel_controller_incref(void) {
}

void iris_gazebo_full_lqr_kernel_controller_decref(void) {
}

casadi_int iris_gazebo_full_lqr_kernel_controller_n_in(void) { return 6;}

casadi_int iris_gazebo_full_lqr_kernel_controller_n_out(void) { return 2;}

casadi_real iris_gazebo_full_lqr_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_lqr_kernel_controller_name_in(casadi_int i) {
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

const char* iris_gazebo_full_lqr_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "xc_next";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_lqr_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* iris_gazebo_full_lqr_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_full_lqr_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_lqr_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_lqr_kernel_ground:(x[17])->(x_ground[17]) */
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

int iris_gazebo_full_lqr_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_full_lqr_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_full_lqr_kernel_ground_checkout(void) {
  return 0;
}

void iris_gazebo_full_lqr_kernel_ground_release(int mem) {
}

void iris_gazebo_full_lqr_kernel_ground_incref(void) {
}

void iris_gazebo_full_lqr_kernel_ground_decref(void) {
}

casadi_int iris_gazebo_full_lqr_kernel_ground_n_in(void) { return 1;}

casadi_int iris_gazebo_full_lqr_kernel_ground_n_out(void) { return 1;}

casadi_real iris_gazebo_full_lqr_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_lqr_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_full_lqr_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_lqr_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_lqr_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_full_lqr_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_lqr_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_lqr_kernel_dynamics_setup:(i0[36])->(o0[32]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[0]? arg[0][21] : 0;
  a01=arg[0]? arg[0][15] : 0;
  a01=(a00-a01);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][19] : 0;
  a02=arg[0]? arg[0][7] : 0;
  a02=(a01-a02);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[0]? arg[0][16] : 0;
  a02=(a00-a02);
  if (res[0]!=0) res[0][2]=a02;
  a02=arg[0]? arg[0][8] : 0;
  a02=(a01-a02);
  if (res[0]!=0) res[0][3]=a02;
  a02=arg[0]? arg[0][17] : 0;
  a02=(a00-a02);
  if (res[0]!=0) res[0][4]=a02;
  a02=arg[0]? arg[0][9] : 0;
  a02=(a01-a02);
  if (res[0]!=0) res[0][5]=a02;
  a02=arg[0]? arg[0][18] : 0;
  a02=(a00-a02);
  if (res[0]!=0) res[0][6]=a02;
  a02=arg[0]? arg[0][10] : 0;
  a02=(a01-a02);
  if (res[0]!=0) res[0][7]=a02;
  a02=arg[0]? arg[0][3] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a04=casadi_sq(a01);
  a05=arg[0]? arg[0][20] : 0;
  a06=casadi_sq(a05);
  a07=(a04+a06);
  a07=(a03*a07);
  a02=(a02-a07);
  if (res[0]!=0) res[0][8]=a02;
  a07=arg[0]? arg[0][5] : 0;
  a01=(a01*a03);
  a08=(a01*a00);
  a07=(a07+a08);
  if (res[0]!=0) res[0][9]=a07;
  a08=arg[0]? arg[0][6] : 0;
  a09=(a05*a00);
  a09=(a09*a03);
  a08=(a08+a09);
  if (res[0]!=0) res[0][10]=a08;
  a09=4.;
  a10=arg[0]? arg[0][24] : 0;
  a11=(a09*a10);
  if (res[0]!=0) res[0][11]=a11;
  a12=arg[0]? arg[0][1] : 0;
  a00=casadi_sq(a00);
  a06=(a06+a00);
  a06=(a03*a06);
  a12=(a12-a06);
  if (res[0]!=0) res[0][12]=a12;
  a06=arg[0]? arg[0][4] : 0;
  a01=(a01*a05);
  a06=(a06+a01);
  if (res[0]!=0) res[0][13]=a06;
  a01=(a07*a06);
  a13=(a08*a12);
  a01=(a01-a13);
  if (res[0]!=0) res[0][14]=a01;
  a01=arg[0]? arg[0][2] : 0;
  a04=(a04+a00);
  a04=(a03*a04);
  a01=(a01-a04);
  if (res[0]!=0) res[0][15]=a01;
  a04=arg[0]? arg[0][11] : 0;
  a04=(a05-a04);
  if (res[0]!=0) res[0][16]=a04;
  a04=arg[0]? arg[0][12] : 0;
  a04=(a05-a04);
  if (res[0]!=0) res[0][17]=a04;
  a04=arg[0]? arg[0][13] : 0;
  a04=(a05-a04);
  if (res[0]!=0) res[0][18]=a04;
  a04=arg[0]? arg[0][14] : 0;
  a05=(a05-a04);
  if (res[0]!=0) res[0][19]=a05;
  a05=(a08*a06);
  a04=(a07*a01);
  a05=(a05-a04);
  if (res[0]!=0) res[0][20]=a05;
  a05=(a01*a12);
  a04=casadi_sq(a06);
  a05=(a05-a04);
  if (res[0]!=0) res[0][21]=a05;
  a05=(a02*a01);
  a05=(a05*a12);
  a00=(a02*a04);
  a13=casadi_sq(a07);
  a14=(a13*a01);
  a00=(a00+a14);
  a14=casadi_sq(a08);
  a15=(a14*a12);
  a00=(a00+a15);
  a04=(a11*a04);
  a00=(a00+a04);
  a05=(a05-a00);
  a00=(2.*a07);
  a00=(a00*a08);
  a00=(a00*a06);
  a05=(a05+a00);
  a09=(a09*a01);
  a09=(a09*a12);
  a09=(a09*a10);
  a05=(a05+a09);
  if (res[0]!=0) res[0][22]=a05;
  a07=(a07*a08);
  a08=(a02*a06);
  a07=(a07-a08);
  a06=(a11*a06);
  a07=(a07-a06);
  if (res[0]!=0) res[0][23]=a07;
  a07=(a02*a01);
  a07=(a07-a14);
  a01=(a01*a11);
  a07=(a07+a01);
  if (res[0]!=0) res[0][24]=a07;
  a02=(a02*a12);
  a02=(a02-a13);
  a12=(a12*a11);
  a02=(a02+a12);
  if (res[0]!=0) res[0][25]=a02;
  a02=arg[0]? arg[0][30] : 0;
  a02=(a02*a03);
  if (res[0]!=0) res[0][26]=a02;
  a02=arg[0]? arg[0][29] : 0;
  a02=(1./a02);
  if (res[0]!=0) res[0][27]=a02;
  a03=(1./a03);
  if (res[0]!=0) res[0][28]=a03;
  a05=(1./a05);
  if (res[0]!=0) res[0][29]=a05;
  a05=arg[0]? arg[0][28] : 0;
  a05=(1./a05);
  if (res[0]!=0) res[0][30]=a05;
  a05=arg[0]? arg[0][27] : 0;
  a05=(1./a05);
  if (res[0]!=0) res[0][31]=a05;
  return 0;
}

int iris_gazebo_full_lqr_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_full_lqr_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_full_lqr_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void iris_gazebo_full_lqr_kernel_dynamics_setup_release(int mem) {
}

void iris_gazebo_full_lqr_kernel_dynamics_setup_incref(void) {
}

void iris_gazebo_full_lqr_kernel_dynamics_setup_decref(void) {
}

casadi_int iris_gazebo_full_lqr_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int iris_gazebo_full_lqr_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_full_lqr_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_lqr_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_full_lqr_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_lqr_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_lqr_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int iris_gazebo_full_lqr_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_lqr_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_lqr_kernel_controller_setup:(i0[36],i1[91],i2)->(o0[4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int iris_gazebo_full_lqr_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_full_lqr_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_full_lqr_kernel_controller_setup_checkout(void) {
  return 0;
}

void iris_gazebo_full_lqr_kernel_controller_setup_release(int mem) {
}

void iris_gazebo_full_lqr_kernel_controller_setup_incref(void) {
}

void iris_gazebo_full_lqr_kernel_controller_setup_decref(void) {
}

casadi_int iris_gazebo_full_lqr_kernel_controller_setup_n_in(void) { return 3;}

casadi_int iris_gazebo_full_lqr_kernel_controller_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_full_lqr_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_lqr_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* iris_gazebo_full_lqr_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_lqr_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_lqr_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_full_lqr_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_lqr_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


