/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) quad_x450_camera_paper_casadi_ ## ID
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
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s11 CASADI_PREFIX(s11)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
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
void quad_x450_camera_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int quad_x450_camera_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int quad_x450_camera_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {25, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {3, 1, 1};
static const casadi_int casadi_s3[3] = {35, 1, 1};
static const casadi_int casadi_s4[3] = {5, 1, 1};
static const casadi_int casadi_s5[3] = {25, 25, 1};
static const casadi_int casadi_s6[3] = {25, 4, 1};
static const casadi_int casadi_s7[3] = {4, 4, 1};
static const casadi_int casadi_s8[3] = {1, 1, 1};
static const casadi_int casadi_s9[3] = {12, 1, 1};
static const casadi_int casadi_s10[3] = {0, 1, 1};
static const casadi_int casadi_s11[3] = {14, 1, 1};

/* quad_x450_camera_paper_kernel_dynamics:(i0[25],i1[4],i2[3],i3[35],i4[5])->(o0[25]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[0]? arg[0][13] : 0;
  a01=casadi_sq(a00);
  a02=arg[3]? arg[3][22] : 0;
  a03=arg[0]? arg[0][6] : 0;
  a04=(2.*a03);
  a05=arg[0]? arg[0][8] : 0;
  a06=(a04*a05);
  a07=arg[0]? arg[0][7] : 0;
  a08=(2.*a07);
  a09=arg[0]? arg[0][9] : 0;
  a08=(a08*a09);
  a06=(a06+a08);
  a06=(a02*a06);
  a08=(a01*a06);
  a10=arg[0]? arg[0][14] : 0;
  a11=casadi_sq(a10);
  a12=(a06*a11);
  a08=(a08+a12);
  a12=arg[0]? arg[0][15] : 0;
  a13=casadi_sq(a12);
  a14=(a06*a13);
  a08=(a08+a14);
  a14=arg[0]? arg[0][16] : 0;
  a15=casadi_sq(a14);
  a06=(a06*a15);
  a08=(a08+a06);
  a06=arg[4]? arg[4][0] : 0;
  a08=(a08*a06);
  if (res[0]!=0) res[0][3]=a08;
  a08=(2.*a05);
  a08=(a08*a09);
  a04=(a04*a07);
  a08=(a08-a04);
  a08=(a02*a08);
  a04=(a01*a08);
  a16=(a11*a08);
  a04=(a04+a16);
  a16=(a13*a08);
  a04=(a04+a16);
  a08=(a15*a08);
  a04=(a04+a08);
  a04=(a04*a06);
  if (res[0]!=0) res[0][4]=a04;
  a04=1.;
  a08=-2.;
  a16=casadi_sq(a07);
  a16=(a08*a16);
  a04=(a04+a16);
  a16=casadi_sq(a05);
  a08=(a08*a16);
  a04=(a04+a08);
  a04=(a02*a04);
  a08=(a01*a04);
  a16=(a11*a04);
  a08=(a08+a16);
  a16=(a13*a04);
  a08=(a08+a16);
  a04=(a15*a04);
  a08=(a08+a04);
  a04=arg[3]? arg[3][34] : 0;
  a16=arg[3]? arg[3][0] : 0;
  a04=(a04*a16);
  a08=(a08-a04);
  a08=(a08*a06);
  if (res[0]!=0) res[0][5]=a08;
  a08=5.0000000000000000e-01;
  a06=(a08*a05);
  a04=arg[0]? arg[0][11] : 0;
  a16=(a06*a04);
  a17=(a08*a09);
  a18=arg[0]? arg[0][12] : 0;
  a19=(a17*a18);
  a16=(a16+a19);
  a19=arg[0]? arg[0][10] : 0;
  a20=(a08*a19);
  a21=(a20*a07);
  a16=(a16+a21);
  a16=(-a16);
  if (res[0]!=0) res[0][6]=a16;
  a06=(a06*a18);
  a16=(a20*a03);
  a06=(a06+a16);
  a17=(a17*a04);
  a06=(a06-a17);
  if (res[0]!=0) res[0][7]=a06;
  a03=(a08*a03);
  a06=(a03*a04);
  a09=(a20*a09);
  a06=(a06+a09);
  a08=(a08*a07);
  a07=(a08*a18);
  a06=(a06-a07);
  if (res[0]!=0) res[0][8]=a06;
  a03=(a03*a18);
  a08=(a08*a04);
  a03=(a03+a08);
  a20=(a20*a05);
  a03=(a03-a20);
  if (res[0]!=0) res[0][9]=a03;
  a03=arg[3]? arg[3][4] : 0;
  a20=arg[3]? arg[3][6] : 0;
  a05=(a03*a20);
  a08=arg[3]? arg[3][5] : 0;
  a06=arg[3]? arg[3][2] : 0;
  a07=(a08*a06);
  a05=(a05-a07);
  a07=arg[3]? arg[3][23] : 0;
  a09=(a13*a07);
  a17=(a15*a07);
  a16=(a09+a17);
  a21=(a01*a07);
  a16=(a16-a21);
  a07=(a11*a07);
  a16=(a16-a07);
  a22=arg[3]? arg[3][1] : 0;
  a23=(a22*a19);
  a24=(a03*a04);
  a23=(a23+a24);
  a24=(a08*a18);
  a23=(a23+a24);
  a24=(a23*a04);
  a16=(a16+a24);
  a24=(a03*a19);
  a25=(a06*a04);
  a24=(a24+a25);
  a25=(a20*a18);
  a24=(a24+a25);
  a25=(a24*a19);
  a16=(a16-a25);
  a25=(a05*a16);
  a26=(a08*a20);
  a27=arg[3]? arg[3][3] : 0;
  a28=(a03*a27);
  a26=(a26-a28);
  a28=(a08*a19);
  a29=(a20*a04);
  a28=(a28+a29);
  a29=(a27*a18);
  a28=(a28+a29);
  a29=(a28*a19);
  a30=(a01*a02);
  a31=arg[3]? arg[3][7] : 0;
  a31=(a30*a31);
  a29=(a29-a31);
  a31=(a11*a02);
  a32=arg[3]? arg[3][8] : 0;
  a32=(a31*a32);
  a29=(a29-a32);
  a32=(a13*a02);
  a33=arg[3]? arg[3][9] : 0;
  a33=(a32*a33);
  a29=(a29-a33);
  a02=(a15*a02);
  a33=arg[3]? arg[3][10] : 0;
  a33=(a02*a33);
  a29=(a29-a33);
  a23=(a23*a18);
  a29=(a29-a23);
  a23=arg[3]? arg[3][24] : 0;
  a33=(a23*a19);
  a34=(a33*a12);
  a29=(a29-a34);
  a33=(a33*a14);
  a29=(a29-a33);
  a33=(a23*a00);
  a33=(a33*a19);
  a29=(a29+a33);
  a33=(a23*a10);
  a33=(a33*a19);
  a29=(a29+a33);
  a33=(a26*a29);
  a25=(a25+a33);
  a24=(a24*a18);
  a23=(a23*a04);
  a18=(a23*a12);
  a24=(a24+a18);
  a18=(a23*a14);
  a24=(a24+a18);
  a18=arg[3]? arg[3][11] : 0;
  a30=(a30*a18);
  a24=(a24+a30);
  a30=arg[3]? arg[3][12] : 0;
  a31=(a31*a30);
  a24=(a24+a31);
  a31=arg[3]? arg[3][13] : 0;
  a32=(a32*a31);
  a24=(a24+a32);
  a32=arg[3]? arg[3][14] : 0;
  a02=(a02*a32);
  a24=(a24+a02);
  a28=(a28*a04);
  a24=(a24-a28);
  a28=(a23*a00);
  a24=(a24-a28);
  a23=(a23*a10);
  a24=(a24-a23);
  a23=(a06*a27);
  a28=casadi_sq(a20);
  a23=(a23-a28);
  a23=(a24*a23);
  a25=(a25+a23);
  a23=arg[4]? arg[4][1] : 0;
  a25=(a25*a23);
  if (res[0]!=0) res[0][10]=a25;
  a26=(a24*a26);
  a25=(a03*a08);
  a20=(a22*a20);
  a25=(a25-a20);
  a20=(a16*a25);
  a26=(a26+a20);
  a27=(a22*a27);
  a08=casadi_sq(a08);
  a27=(a27-a08);
  a27=(a29*a27);
  a26=(a26+a27);
  a26=(a26*a23);
  if (res[0]!=0) res[0][11]=a26;
  a24=(a24*a05);
  a29=(a29*a25);
  a24=(a24+a29);
  a22=(a22*a06);
  a03=casadi_sq(a03);
  a22=(a22-a03);
  a16=(a16*a22);
  a24=(a24+a16);
  a24=(a24*a23);
  if (res[0]!=0) res[0][12]=a24;
  a24=arg[0]? arg[0][17] : 0;
  a23=arg[3]? arg[3][28] : 0;
  a16=(a24*a23);
  a16=(a16-a21);
  a21=arg[3]? arg[3][29] : 0;
  a22=(a21*a00);
  a16=(a16-a22);
  a22=arg[3]? arg[3][30] : 0;
  a03=(a22*a00);
  a06=arg[3]? arg[3][31] : 0;
  a06=casadi_sq(a06);
  a01=(a01+a06);
  a01=sqrt(a01);
  a03=(a03/a01);
  a16=(a16-a03);
  a03=arg[4]? arg[4][2] : 0;
  a16=(a16*a03);
  if (res[0]!=0) res[0][13]=a16;
  a16=arg[0]? arg[0][18] : 0;
  a01=(a16*a23);
  a01=(a01-a07);
  a07=(a21*a10);
  a01=(a01-a07);
  a07=(a22*a10);
  a11=(a06+a11);
  a11=sqrt(a11);
  a07=(a07/a11);
  a01=(a01-a07);
  a01=(a01*a03);
  if (res[0]!=0) res[0][14]=a01;
  a01=arg[0]? arg[0][19] : 0;
  a07=(a01*a23);
  a07=(a07-a09);
  a09=(a21*a12);
  a07=(a07-a09);
  a09=(a22*a12);
  a13=(a06+a13);
  a13=sqrt(a13);
  a09=(a09/a13);
  a07=(a07-a09);
  a07=(a07*a03);
  if (res[0]!=0) res[0][15]=a07;
  a07=arg[0]? arg[0][20] : 0;
  a23=(a07*a23);
  a23=(a23-a17);
  a21=(a21*a14);
  a23=(a23-a21);
  a22=(a22*a14);
  a06=(a06+a15);
  a06=sqrt(a06);
  a22=(a22/a06);
  a23=(a23-a22);
  a23=(a23*a03);
  if (res[0]!=0) res[0][16]=a23;
  a23=arg[0]? arg[0][21] : 0;
  a03=arg[3]? arg[3][25] : 0;
  a24=(a03*a24);
  a24=(a23-a24);
  a22=arg[3]? arg[3][27] : 0;
  a00=(a22*a00);
  a24=(a24-a00);
  a00=arg[4]? arg[4][3] : 0;
  a24=(a24*a00);
  if (res[0]!=0) res[0][17]=a24;
  a24=arg[0]? arg[0][22] : 0;
  a16=(a03*a16);
  a16=(a24-a16);
  a10=(a22*a10);
  a16=(a16-a10);
  a16=(a16*a00);
  if (res[0]!=0) res[0][18]=a16;
  a16=arg[0]? arg[0][23] : 0;
  a01=(a03*a01);
  a01=(a16-a01);
  a12=(a22*a12);
  a01=(a01-a12);
  a01=(a01*a00);
  if (res[0]!=0) res[0][19]=a01;
  a01=arg[0]? arg[0][24] : 0;
  a03=(a03*a07);
  a03=(a01-a03);
  a22=(a22*a14);
  a03=(a03-a22);
  a03=(a03*a00);
  if (res[0]!=0) res[0][20]=a03;
  a03=arg[3]? arg[3][32] : 0;
  a00=arg[1]? arg[1][0] : 0;
  a00=(a03*a00);
  a00=(a00-a23);
  a23=arg[4]? arg[4][4] : 0;
  a00=(a00*a23);
  if (res[0]!=0) res[0][21]=a00;
  a00=arg[1]? arg[1][1] : 0;
  a00=(a03*a00);
  a00=(a00-a24);
  a00=(a00*a23);
  if (res[0]!=0) res[0][22]=a00;
  a00=arg[1]? arg[1][2] : 0;
  a00=(a03*a00);
  a00=(a00-a16);
  a00=(a00*a23);
  if (res[0]!=0) res[0][23]=a00;
  a00=arg[1]? arg[1][3] : 0;
  a03=(a03*a00);
  a03=(a03-a01);
  a03=(a03*a23);
  if (res[0]!=0) res[0][24]=a03;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f0(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_dynamics_release(int mem) {
}

void quad_x450_camera_paper_kernel_dynamics_incref(void) {
}

void quad_x450_camera_paper_kernel_dynamics_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_dynamics_n_in(void) { return 5;}

casadi_int quad_x450_camera_paper_kernel_dynamics_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_dynamics_reciprocals:(i0[35])->(o0[5]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[0]? arg[0][0] : 0;
  a0=(1./a0);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[0]? arg[0][1] : 0;
  a1=arg[0]? arg[0][2] : 0;
  a2=(a0*a1);
  a3=arg[0]? arg[0][3] : 0;
  a2=(a2*a3);
  a4=arg[0]? arg[0][6] : 0;
  a5=casadi_sq(a4);
  a5=(a5*a0);
  a0=arg[0]? arg[0][5] : 0;
  a6=casadi_sq(a0);
  a6=(a6*a1);
  a5=(a5+a6);
  a6=arg[0]? arg[0][4] : 0;
  a1=casadi_sq(a6);
  a1=(a1*a3);
  a5=(a5+a1);
  a2=(a2-a5);
  a6=(2.*a6);
  a6=(a6*a0);
  a6=(a6*a4);
  a2=(a2+a6);
  a2=(1./a2);
  if (res[0]!=0) res[0][1]=a2;
  a2=arg[0]? arg[0][24] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][2]=a2;
  a2=arg[0]? arg[0][26] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][3]=a2;
  a2=arg[0]? arg[0][33] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][4]=a2;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_reciprocals_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_reciprocals_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_dynamics_reciprocals_release(int mem) {
}

void quad_x450_camera_paper_kernel_dynamics_reciprocals_incref(void) {
}

void quad_x450_camera_paper_kernel_dynamics_reciprocals_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_dynamics_reciprocals_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_kernel_dynamics_reciprocals_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_dynamics_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_dynamics_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_jac_x:(x[25],u[4],d[3],p[35])->(df_dx[25x25]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=0.;
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a00;
  if (res[0]!=0) res[0][2]=a00;
  if (res[0]!=0) res[0][3]=a00;
  if (res[0]!=0) res[0][4]=a00;
  if (res[0]!=0) res[0][5]=a00;
  if (res[0]!=0) res[0][6]=a00;
  if (res[0]!=0) res[0][7]=a00;
  if (res[0]!=0) res[0][8]=a00;
  if (res[0]!=0) res[0][9]=a00;
  if (res[0]!=0) res[0][10]=a00;
  if (res[0]!=0) res[0][11]=a00;
  if (res[0]!=0) res[0][12]=a00;
  if (res[0]!=0) res[0][13]=a00;
  if (res[0]!=0) res[0][14]=a00;
  if (res[0]!=0) res[0][15]=a00;
  if (res[0]!=0) res[0][16]=a00;
  if (res[0]!=0) res[0][17]=a00;
  if (res[0]!=0) res[0][18]=a00;
  if (res[0]!=0) res[0][19]=a00;
  if (res[0]!=0) res[0][20]=a00;
  if (res[0]!=0) res[0][21]=a00;
  if (res[0]!=0) res[0][22]=a00;
  if (res[0]!=0) res[0][23]=a00;
  if (res[0]!=0) res[0][24]=a00;
  if (res[0]!=0) res[0][25]=a00;
  if (res[0]!=0) res[0][26]=a00;
  if (res[0]!=0) res[0][27]=a00;
  if (res[0]!=0) res[0][28]=a00;
  if (res[0]!=0) res[0][29]=a00;
  if (res[0]!=0) res[0][30]=a00;
  if (res[0]!=0) res[0][31]=a00;
  if (res[0]!=0) res[0][32]=a00;
  if (res[0]!=0) res[0][33]=a00;
  if (res[0]!=0) res[0][34]=a00;
  if (res[0]!=0) res[0][35]=a00;
  if (res[0]!=0) res[0][36]=a00;
  if (res[0]!=0) res[0][37]=a00;
  if (res[0]!=0) res[0][38]=a00;
  if (res[0]!=0) res[0][39]=a00;
  if (res[0]!=0) res[0][40]=a00;
  if (res[0]!=0) res[0][41]=a00;
  if (res[0]!=0) res[0][42]=a00;
  if (res[0]!=0) res[0][43]=a00;
  if (res[0]!=0) res[0][44]=a00;
  if (res[0]!=0) res[0][45]=a00;
  if (res[0]!=0) res[0][46]=a00;
  if (res[0]!=0) res[0][47]=a00;
  if (res[0]!=0) res[0][48]=a00;
  if (res[0]!=0) res[0][49]=a00;
  if (res[0]!=0) res[0][50]=a00;
  if (res[0]!=0) res[0][51]=a00;
  if (res[0]!=0) res[0][52]=a00;
  if (res[0]!=0) res[0][53]=a00;
  if (res[0]!=0) res[0][54]=a00;
  if (res[0]!=0) res[0][55]=a00;
  if (res[0]!=0) res[0][56]=a00;
  if (res[0]!=0) res[0][57]=a00;
  if (res[0]!=0) res[0][58]=a00;
  if (res[0]!=0) res[0][59]=a00;
  if (res[0]!=0) res[0][60]=a00;
  if (res[0]!=0) res[0][61]=a00;
  if (res[0]!=0) res[0][62]=a00;
  if (res[0]!=0) res[0][63]=a00;
  if (res[0]!=0) res[0][64]=a00;
  if (res[0]!=0) res[0][65]=a00;
  if (res[0]!=0) res[0][66]=a00;
  if (res[0]!=0) res[0][67]=a00;
  if (res[0]!=0) res[0][68]=a00;
  if (res[0]!=0) res[0][69]=a00;
  if (res[0]!=0) res[0][70]=a00;
  if (res[0]!=0) res[0][71]=a00;
  if (res[0]!=0) res[0][72]=a00;
  if (res[0]!=0) res[0][73]=a00;
  if (res[0]!=0) res[0][74]=a00;
  a01=1.;
  if (res[0]!=0) res[0][75]=a01;
  if (res[0]!=0) res[0][76]=a00;
  if (res[0]!=0) res[0][77]=a00;
  if (res[0]!=0) res[0][78]=a00;
  if (res[0]!=0) res[0][79]=a00;
  if (res[0]!=0) res[0][80]=a00;
  if (res[0]!=0) res[0][81]=a00;
  if (res[0]!=0) res[0][82]=a00;
  if (res[0]!=0) res[0][83]=a00;
  if (res[0]!=0) res[0][84]=a00;
  if (res[0]!=0) res[0][85]=a00;
  if (res[0]!=0) res[0][86]=a00;
  if (res[0]!=0) res[0][87]=a00;
  if (res[0]!=0) res[0][88]=a00;
  if (res[0]!=0) res[0][89]=a00;
  if (res[0]!=0) res[0][90]=a00;
  if (res[0]!=0) res[0][91]=a00;
  if (res[0]!=0) res[0][92]=a00;
  if (res[0]!=0) res[0][93]=a00;
  if (res[0]!=0) res[0][94]=a00;
  if (res[0]!=0) res[0][95]=a00;
  if (res[0]!=0) res[0][96]=a00;
  if (res[0]!=0) res[0][97]=a00;
  if (res[0]!=0) res[0][98]=a00;
  if (res[0]!=0) res[0][99]=a00;
  if (res[0]!=0) res[0][100]=a00;
  if (res[0]!=0) res[0][101]=a01;
  if (res[0]!=0) res[0][102]=a00;
  if (res[0]!=0) res[0][103]=a00;
  if (res[0]!=0) res[0][104]=a00;
  if (res[0]!=0) res[0][105]=a00;
  if (res[0]!=0) res[0][106]=a00;
  if (res[0]!=0) res[0][107]=a00;
  if (res[0]!=0) res[0][108]=a00;
  if (res[0]!=0) res[0][109]=a00;
  if (res[0]!=0) res[0][110]=a00;
  if (res[0]!=0) res[0][111]=a00;
  if (res[0]!=0) res[0][112]=a00;
  if (res[0]!=0) res[0][113]=a00;
  if (res[0]!=0) res[0][114]=a00;
  if (res[0]!=0) res[0][115]=a00;
  if (res[0]!=0) res[0][116]=a00;
  if (res[0]!=0) res[0][117]=a00;
  if (res[0]!=0) res[0][118]=a00;
  if (res[0]!=0) res[0][119]=a00;
  if (res[0]!=0) res[0][120]=a00;
  if (res[0]!=0) res[0][121]=a00;
  if (res[0]!=0) res[0][122]=a00;
  if (res[0]!=0) res[0][123]=a00;
  if (res[0]!=0) res[0][124]=a00;
  if (res[0]!=0) res[0][125]=a00;
  if (res[0]!=0) res[0][126]=a00;
  if (res[0]!=0) res[0][127]=a01;
  if (res[0]!=0) res[0][128]=a00;
  if (res[0]!=0) res[0][129]=a00;
  if (res[0]!=0) res[0][130]=a00;
  if (res[0]!=0) res[0][131]=a00;
  if (res[0]!=0) res[0][132]=a00;
  if (res[0]!=0) res[0][133]=a00;
  if (res[0]!=0) res[0][134]=a00;
  if (res[0]!=0) res[0][135]=a00;
  if (res[0]!=0) res[0][136]=a00;
  if (res[0]!=0) res[0][137]=a00;
  if (res[0]!=0) res[0][138]=a00;
  if (res[0]!=0) res[0][139]=a00;
  if (res[0]!=0) res[0][140]=a00;
  if (res[0]!=0) res[0][141]=a00;
  if (res[0]!=0) res[0][142]=a00;
  if (res[0]!=0) res[0][143]=a00;
  if (res[0]!=0) res[0][144]=a00;
  if (res[0]!=0) res[0][145]=a00;
  if (res[0]!=0) res[0][146]=a00;
  if (res[0]!=0) res[0][147]=a00;
  if (res[0]!=0) res[0][148]=a00;
  if (res[0]!=0) res[0][149]=a00;
  if (res[0]!=0) res[0][150]=a00;
  if (res[0]!=0) res[0][151]=a00;
  if (res[0]!=0) res[0][152]=a00;
  a02=arg[0]? arg[0][13] : 0;
  a03=casadi_sq(a02);
  a04=arg[3]? arg[3][22] : 0;
  a05=arg[0]? arg[0][8] : 0;
  a06=(2.*a05);
  a06=(a04*a06);
  a07=(a03*a06);
  a08=arg[0]? arg[0][14] : 0;
  a09=casadi_sq(a08);
  a10=(a09*a06);
  a07=(a07+a10);
  a10=arg[0]? arg[0][15] : 0;
  a11=casadi_sq(a10);
  a12=(a11*a06);
  a07=(a07+a12);
  a12=arg[0]? arg[0][16] : 0;
  a13=casadi_sq(a12);
  a06=(a13*a06);
  a07=(a07+a06);
  a06=arg[3]? arg[3][0] : 0;
  a07=(a07/a06);
  if (res[0]!=0) res[0][153]=a07;
  a07=arg[0]? arg[0][7] : 0;
  a14=(2.*a07);
  a14=(a04*a14);
  a15=(a03*a14);
  a16=(a09*a14);
  a15=(a15+a16);
  a16=(a11*a14);
  a15=(a15+a16);
  a14=(a13*a14);
  a15=(a15+a14);
  a15=(a15/a06);
  a15=(-a15);
  if (res[0]!=0) res[0][154]=a15;
  if (res[0]!=0) res[0][155]=a00;
  if (res[0]!=0) res[0][156]=a00;
  a15=5.0000000000000000e-01;
  a14=arg[0]? arg[0][10] : 0;
  a16=(a15*a14);
  if (res[0]!=0) res[0][157]=a16;
  a17=arg[0]? arg[0][11] : 0;
  a18=(a15*a17);
  if (res[0]!=0) res[0][158]=a18;
  a18=arg[0]? arg[0][12] : 0;
  a19=(a15*a18);
  if (res[0]!=0) res[0][159]=a19;
  if (res[0]!=0) res[0][160]=a00;
  if (res[0]!=0) res[0][161]=a00;
  if (res[0]!=0) res[0][162]=a00;
  if (res[0]!=0) res[0][163]=a00;
  if (res[0]!=0) res[0][164]=a00;
  if (res[0]!=0) res[0][165]=a00;
  if (res[0]!=0) res[0][166]=a00;
  if (res[0]!=0) res[0][167]=a00;
  if (res[0]!=0) res[0][168]=a00;
  if (res[0]!=0) res[0][169]=a00;
  if (res[0]!=0) res[0][170]=a00;
  if (res[0]!=0) res[0][171]=a00;
  if (res[0]!=0) res[0][172]=a00;
  if (res[0]!=0) res[0][173]=a00;
  if (res[0]!=0) res[0][174]=a00;
  if (res[0]!=0) res[0][175]=a00;
  if (res[0]!=0) res[0][176]=a00;
  if (res[0]!=0) res[0][177]=a00;
  a19=arg[0]? arg[0][9] : 0;
  a20=(2.*a19);
  a20=(a04*a20);
  a21=(a03*a20);
  a22=(a09*a20);
  a21=(a21+a22);
  a22=(a11*a20);
  a21=(a21+a22);
  a20=(a13*a20);
  a21=(a21+a20);
  a21=(a21/a06);
  if (res[0]!=0) res[0][178]=a21;
  a21=arg[0]? arg[0][6] : 0;
  a20=(2.*a21);
  a22=(a04*a20);
  a23=(a03*a22);
  a24=(a09*a22);
  a23=(a23+a24);
  a24=(a11*a22);
  a23=(a23+a24);
  a22=(a13*a22);
  a23=(a23+a22);
  a23=(a23/a06);
  a23=(-a23);
  if (res[0]!=0) res[0][179]=a23;
  a23=-4.;
  a22=(a23*a07);
  a22=(a04*a22);
  a24=(a03*a22);
  a25=(a09*a22);
  a24=(a24+a25);
  a25=(a11*a22);
  a24=(a24+a25);
  a22=(a13*a22);
  a24=(a24+a22);
  a24=(a24/a06);
  if (res[0]!=0) res[0][180]=a24;
  a24=(-a16);
  if (res[0]!=0) res[0][181]=a24;
  if (res[0]!=0) res[0][182]=a00;
  a24=(a15*a18);
  a24=(-a24);
  if (res[0]!=0) res[0][183]=a24;
  a24=(a15*a17);
  if (res[0]!=0) res[0][184]=a24;
  if (res[0]!=0) res[0][185]=a00;
  if (res[0]!=0) res[0][186]=a00;
  if (res[0]!=0) res[0][187]=a00;
  if (res[0]!=0) res[0][188]=a00;
  if (res[0]!=0) res[0][189]=a00;
  if (res[0]!=0) res[0][190]=a00;
  if (res[0]!=0) res[0][191]=a00;
  if (res[0]!=0) res[0][192]=a00;
  if (res[0]!=0) res[0][193]=a00;
  if (res[0]!=0) res[0][194]=a00;
  if (res[0]!=0) res[0][195]=a00;
  if (res[0]!=0) res[0][196]=a00;
  if (res[0]!=0) res[0][197]=a00;
  if (res[0]!=0) res[0][198]=a00;
  if (res[0]!=0) res[0][199]=a00;
  if (res[0]!=0) res[0][200]=a00;
  if (res[0]!=0) res[0][201]=a00;
  if (res[0]!=0) res[0][202]=a00;
  a24=(a04*a20);
  a22=(a03*a24);
  a25=(a09*a24);
  a22=(a22+a25);
  a25=(a11*a24);
  a22=(a22+a25);
  a24=(a13*a24);
  a22=(a22+a24);
  a22=(a22/a06);
  if (res[0]!=0) res[0][203]=a22;
  a22=(2.*a19);
  a22=(a04*a22);
  a24=(a03*a22);
  a25=(a09*a22);
  a24=(a24+a25);
  a25=(a11*a22);
  a24=(a24+a25);
  a22=(a13*a22);
  a24=(a24+a22);
  a24=(a24/a06);
  if (res[0]!=0) res[0][204]=a24;
  a23=(a23*a05);
  a23=(a04*a23);
  a24=(a03*a23);
  a22=(a09*a23);
  a24=(a24+a22);
  a22=(a11*a23);
  a24=(a24+a22);
  a23=(a13*a23);
  a24=(a24+a23);
  a24=(a24/a06);
  if (res[0]!=0) res[0][205]=a24;
  a24=(a15*a17);
  a24=(-a24);
  if (res[0]!=0) res[0][206]=a24;
  a24=(a15*a18);
  if (res[0]!=0) res[0][207]=a24;
  if (res[0]!=0) res[0][208]=a00;
  a24=(-a16);
  if (res[0]!=0) res[0][209]=a24;
  if (res[0]!=0) res[0][210]=a00;
  if (res[0]!=0) res[0][211]=a00;
  if (res[0]!=0) res[0][212]=a00;
  if (res[0]!=0) res[0][213]=a00;
  if (res[0]!=0) res[0][214]=a00;
  if (res[0]!=0) res[0][215]=a00;
  if (res[0]!=0) res[0][216]=a00;
  if (res[0]!=0) res[0][217]=a00;
  if (res[0]!=0) res[0][218]=a00;
  if (res[0]!=0) res[0][219]=a00;
  if (res[0]!=0) res[0][220]=a00;
  if (res[0]!=0) res[0][221]=a00;
  if (res[0]!=0) res[0][222]=a00;
  if (res[0]!=0) res[0][223]=a00;
  if (res[0]!=0) res[0][224]=a00;
  if (res[0]!=0) res[0][225]=a00;
  if (res[0]!=0) res[0][226]=a00;
  if (res[0]!=0) res[0][227]=a00;
  a24=(2.*a07);
  a23=(a04*a24);
  a22=(a03*a23);
  a25=(a09*a23);
  a22=(a22+a25);
  a25=(a11*a23);
  a22=(a22+a25);
  a23=(a13*a23);
  a22=(a22+a23);
  a22=(a22/a06);
  if (res[0]!=0) res[0][228]=a22;
  a22=(2.*a05);
  a23=(a04*a22);
  a25=(a03*a23);
  a26=(a09*a23);
  a25=(a25+a26);
  a26=(a11*a23);
  a25=(a25+a26);
  a23=(a13*a23);
  a25=(a25+a23);
  a25=(a25/a06);
  if (res[0]!=0) res[0][229]=a25;
  if (res[0]!=0) res[0][230]=a00;
  a25=(a15*a18);
  a25=(-a25);
  if (res[0]!=0) res[0][231]=a25;
  a25=(a15*a17);
  a25=(-a25);
  if (res[0]!=0) res[0][232]=a25;
  if (res[0]!=0) res[0][233]=a16;
  if (res[0]!=0) res[0][234]=a00;
  if (res[0]!=0) res[0][235]=a00;
  if (res[0]!=0) res[0][236]=a00;
  if (res[0]!=0) res[0][237]=a00;
  if (res[0]!=0) res[0][238]=a00;
  if (res[0]!=0) res[0][239]=a00;
  if (res[0]!=0) res[0][240]=a00;
  if (res[0]!=0) res[0][241]=a00;
  if (res[0]!=0) res[0][242]=a00;
  if (res[0]!=0) res[0][243]=a00;
  if (res[0]!=0) res[0][244]=a00;
  if (res[0]!=0) res[0][245]=a00;
  if (res[0]!=0) res[0][246]=a00;
  if (res[0]!=0) res[0][247]=a00;
  if (res[0]!=0) res[0][248]=a00;
  if (res[0]!=0) res[0][249]=a00;
  if (res[0]!=0) res[0][250]=a00;
  if (res[0]!=0) res[0][251]=a00;
  if (res[0]!=0) res[0][252]=a00;
  if (res[0]!=0) res[0][253]=a00;
  if (res[0]!=0) res[0][254]=a00;
  if (res[0]!=0) res[0][255]=a00;
  a16=(a15*a07);
  a16=(-a16);
  if (res[0]!=0) res[0][256]=a16;
  a16=(a15*a21);
  if (res[0]!=0) res[0][257]=a16;
  a16=(a15*a19);
  if (res[0]!=0) res[0][258]=a16;
  a16=(a15*a05);
  a16=(-a16);
  if (res[0]!=0) res[0][259]=a16;
  a16=arg[3]? arg[3][4] : 0;
  a25=arg[3]? arg[3][6] : 0;
  a23=(a16*a25);
  a26=arg[3]? arg[3][5] : 0;
  a27=arg[3]? arg[3][2] : 0;
  a28=(a26*a27);
  a23=(a23-a28);
  a28=arg[3]? arg[3][1] : 0;
  a29=(a17*a28);
  a30=(a14*a16);
  a31=(a16*a14);
  a32=(a27*a17);
  a31=(a31+a32);
  a32=(a25*a18);
  a31=(a31+a32);
  a30=(a30+a31);
  a29=(a29-a30);
  a30=(a23*a29);
  a32=(a26*a25);
  a33=arg[3]? arg[3][3] : 0;
  a34=(a16*a33);
  a32=(a32-a34);
  a34=(a14*a26);
  a35=(a26*a14);
  a36=(a25*a17);
  a35=(a35+a36);
  a36=(a33*a18);
  a35=(a35+a36);
  a34=(a34+a35);
  a36=(a18*a28);
  a34=(a34-a36);
  a36=arg[3]? arg[3][24] : 0;
  a37=(a10*a36);
  a34=(a34-a37);
  a37=(a12*a36);
  a34=(a34-a37);
  a37=(a36*a02);
  a34=(a34+a37);
  a37=(a36*a08);
  a34=(a34+a37);
  a37=(a32*a34);
  a30=(a30+a37);
  a37=(a27*a33);
  a38=casadi_sq(a25);
  a37=(a37-a38);
  a39=(a18*a16);
  a40=(a17*a26);
  a39=(a39-a40);
  a40=(a37*a39);
  a30=(a30+a40);
  a40=(a28*a27);
  a40=(a40*a33);
  a38=(a38*a28);
  a41=casadi_sq(a26);
  a42=(a41*a27);
  a38=(a38+a42);
  a42=casadi_sq(a16);
  a43=(a42*a33);
  a38=(a38+a43);
  a40=(a40-a38);
  a38=(2.*a16);
  a38=(a38*a26);
  a38=(a38*a25);
  a40=(a40+a38);
  a30=(a30/a40);
  if (res[0]!=0) res[0][260]=a30;
  a30=(a32*a39);
  a38=(a16*a26);
  a43=(a28*a25);
  a38=(a38-a43);
  a43=(a38*a29);
  a30=(a30+a43);
  a43=(a28*a33);
  a43=(a43-a41);
  a41=(a43*a34);
  a30=(a30+a41);
  a30=(a30/a40);
  if (res[0]!=0) res[0][261]=a30;
  a39=(a23*a39);
  a34=(a38*a34);
  a39=(a39+a34);
  a34=(a28*a27);
  a34=(a34-a42);
  a29=(a34*a29);
  a39=(a39+a29);
  a39=(a39/a40);
  if (res[0]!=0) res[0][262]=a39;
  if (res[0]!=0) res[0][263]=a00;
  if (res[0]!=0) res[0][264]=a00;
  if (res[0]!=0) res[0][265]=a00;
  if (res[0]!=0) res[0][266]=a00;
  if (res[0]!=0) res[0][267]=a00;
  if (res[0]!=0) res[0][268]=a00;
  if (res[0]!=0) res[0][269]=a00;
  if (res[0]!=0) res[0][270]=a00;
  if (res[0]!=0) res[0][271]=a00;
  if (res[0]!=0) res[0][272]=a00;
  if (res[0]!=0) res[0][273]=a00;
  if (res[0]!=0) res[0][274]=a00;
  if (res[0]!=0) res[0][275]=a00;
  if (res[0]!=0) res[0][276]=a00;
  if (res[0]!=0) res[0][277]=a00;
  if (res[0]!=0) res[0][278]=a00;
  if (res[0]!=0) res[0][279]=a00;
  if (res[0]!=0) res[0][280]=a00;
  a39=(a15*a05);
  a29=(-a39);
  if (res[0]!=0) res[0][281]=a29;
  a29=(a15*a19);
  a42=(-a29);
  if (res[0]!=0) res[0][282]=a42;
  a21=(a15*a21);
  if (res[0]!=0) res[0][283]=a21;
  a15=(a15*a07);
  if (res[0]!=0) res[0][284]=a15;
  a42=(a17*a16);
  a28=(a28*a14);
  a30=(a16*a17);
  a28=(a28+a30);
  a30=(a26*a18);
  a28=(a28+a30);
  a42=(a42+a28);
  a30=(a14*a27);
  a42=(a42-a30);
  a30=(a23*a42);
  a41=(a14*a25);
  a16=(a18*a16);
  a41=(a41-a16);
  a16=(a32*a41);
  a30=(a30+a16);
  a27=(a18*a27);
  a16=(a10*a36);
  a27=(a27+a16);
  a16=(a12*a36);
  a27=(a27+a16);
  a16=(a17*a25);
  a16=(a16+a35);
  a27=(a27-a16);
  a16=(a02*a36);
  a27=(a27-a16);
  a16=(a08*a36);
  a27=(a27-a16);
  a16=(a37*a27);
  a30=(a30+a16);
  a30=(a30/a40);
  if (res[0]!=0) res[0][285]=a30;
  a30=(a32*a27);
  a16=(a38*a42);
  a30=(a30+a16);
  a16=(a43*a41);
  a30=(a30+a16);
  a30=(a30/a40);
  if (res[0]!=0) res[0][286]=a30;
  a27=(a23*a27);
  a41=(a38*a41);
  a27=(a27+a41);
  a42=(a34*a42);
  a27=(a27+a42);
  a27=(a27/a40);
  if (res[0]!=0) res[0][287]=a27;
  if (res[0]!=0) res[0][288]=a00;
  if (res[0]!=0) res[0][289]=a00;
  if (res[0]!=0) res[0][290]=a00;
  if (res[0]!=0) res[0][291]=a00;
  if (res[0]!=0) res[0][292]=a00;
  if (res[0]!=0) res[0][293]=a00;
  if (res[0]!=0) res[0][294]=a00;
  if (res[0]!=0) res[0][295]=a00;
  if (res[0]!=0) res[0][296]=a00;
  if (res[0]!=0) res[0][297]=a00;
  if (res[0]!=0) res[0][298]=a00;
  if (res[0]!=0) res[0][299]=a00;
  if (res[0]!=0) res[0][300]=a00;
  if (res[0]!=0) res[0][301]=a00;
  if (res[0]!=0) res[0][302]=a00;
  if (res[0]!=0) res[0][303]=a00;
  if (res[0]!=0) res[0][304]=a00;
  if (res[0]!=0) res[0][305]=a00;
  a29=(-a29);
  if (res[0]!=0) res[0][306]=a29;
  if (res[0]!=0) res[0][307]=a39;
  a15=(-a15);
  if (res[0]!=0) res[0][308]=a15;
  if (res[0]!=0) res[0][309]=a21;
  a21=(a17*a26);
  a15=(a14*a25);
  a21=(a21-a15);
  a15=(a23*a21);
  a39=(a14*a33);
  a26=(a18*a26);
  a26=(a26+a28);
  a39=(a39-a26);
  a26=(a32*a39);
  a15=(a15+a26);
  a18=(a18*a25);
  a18=(a18+a31);
  a33=(a17*a33);
  a18=(a18-a33);
  a33=(a37*a18);
  a15=(a15+a33);
  a15=(a15/a40);
  if (res[0]!=0) res[0][310]=a15;
  a15=(a32*a18);
  a33=(a38*a21);
  a15=(a15+a33);
  a33=(a43*a39);
  a15=(a15+a33);
  a15=(a15/a40);
  if (res[0]!=0) res[0][311]=a15;
  a18=(a23*a18);
  a39=(a38*a39);
  a18=(a18+a39);
  a21=(a34*a21);
  a18=(a18+a21);
  a18=(a18/a40);
  if (res[0]!=0) res[0][312]=a18;
  if (res[0]!=0) res[0][313]=a00;
  if (res[0]!=0) res[0][314]=a00;
  if (res[0]!=0) res[0][315]=a00;
  if (res[0]!=0) res[0][316]=a00;
  if (res[0]!=0) res[0][317]=a00;
  if (res[0]!=0) res[0][318]=a00;
  if (res[0]!=0) res[0][319]=a00;
  if (res[0]!=0) res[0][320]=a00;
  if (res[0]!=0) res[0][321]=a00;
  if (res[0]!=0) res[0][322]=a00;
  if (res[0]!=0) res[0][323]=a00;
  if (res[0]!=0) res[0][324]=a00;
  if (res[0]!=0) res[0][325]=a00;
  if (res[0]!=0) res[0][326]=a00;
  if (res[0]!=0) res[0][327]=a00;
  a18=(a20*a05);
  a24=(a24*a19);
  a18=(a18+a24);
  a18=(a04*a18);
  a24=(2.*a02);
  a21=(a18*a24);
  a21=(a21/a06);
  if (res[0]!=0) res[0][328]=a21;
  a22=(a22*a19);
  a20=(a20*a07);
  a22=(a22-a20);
  a22=(a04*a22);
  a20=(a22*a24);
  a20=(a20/a06);
  if (res[0]!=0) res[0][329]=a20;
  a20=-2.;
  a07=casadi_sq(a07);
  a07=(a20*a07);
  a01=(a01+a07);
  a05=casadi_sq(a05);
  a20=(a20*a05);
  a01=(a01+a20);
  a01=(a04*a01);
  a20=(a01*a24);
  a20=(a20/a06);
  if (res[0]!=0) res[0][330]=a20;
  if (res[0]!=0) res[0][331]=a00;
  if (res[0]!=0) res[0][332]=a00;
  if (res[0]!=0) res[0][333]=a00;
  if (res[0]!=0) res[0][334]=a00;
  a20=(a14*a36);
  a05=arg[3]? arg[3][7] : 0;
  a07=(a04*a24);
  a05=(a05*a07);
  a20=(a20-a05);
  a05=(a32*a20);
  a19=arg[3]? arg[3][23] : 0;
  a24=(a19*a24);
  a21=(a23*a24);
  a05=(a05-a21);
  a21=arg[3]? arg[3][11] : 0;
  a21=(a21*a07);
  a17=(a36*a17);
  a21=(a21-a17);
  a07=(a37*a21);
  a05=(a05+a07);
  a05=(a05/a40);
  if (res[0]!=0) res[0][335]=a05;
  a05=(a32*a21);
  a07=(a38*a24);
  a05=(a05-a07);
  a07=(a43*a20);
  a05=(a05+a07);
  a05=(a05/a40);
  if (res[0]!=0) res[0][336]=a05;
  a21=(a23*a21);
  a20=(a38*a20);
  a21=(a21+a20);
  a20=(a34*a24);
  a21=(a21-a20);
  a21=(a21/a40);
  if (res[0]!=0) res[0][337]=a21;
  a21=arg[3]? arg[3][29] : 0;
  a24=(a24+a21);
  a20=arg[3]? arg[3][30] : 0;
  a05=arg[3]? arg[3][31] : 0;
  a05=casadi_sq(a05);
  a03=(a03+a05);
  a03=sqrt(a03);
  a07=(a20/a03);
  a39=(a20*a02);
  a39=(a39/a03);
  a39=(a39/a03);
  a02=(a02/a03);
  a39=(a39*a02);
  a07=(a07-a39);
  a24=(a24+a07);
  a24=(a24/a36);
  a24=(-a24);
  if (res[0]!=0) res[0][338]=a24;
  if (res[0]!=0) res[0][339]=a00;
  if (res[0]!=0) res[0][340]=a00;
  if (res[0]!=0) res[0][341]=a00;
  a24=arg[3]? arg[3][27] : 0;
  a07=arg[3]? arg[3][26] : 0;
  a39=(a24/a07);
  a39=(-a39);
  if (res[0]!=0) res[0][342]=a39;
  if (res[0]!=0) res[0][343]=a00;
  if (res[0]!=0) res[0][344]=a00;
  if (res[0]!=0) res[0][345]=a00;
  if (res[0]!=0) res[0][346]=a00;
  if (res[0]!=0) res[0][347]=a00;
  if (res[0]!=0) res[0][348]=a00;
  if (res[0]!=0) res[0][349]=a00;
  if (res[0]!=0) res[0][350]=a00;
  if (res[0]!=0) res[0][351]=a00;
  if (res[0]!=0) res[0][352]=a00;
  a39=(2.*a08);
  a02=(a18*a39);
  a02=(a02/a06);
  if (res[0]!=0) res[0][353]=a02;
  a02=(a22*a39);
  a02=(a02/a06);
  if (res[0]!=0) res[0][354]=a02;
  a02=(a01*a39);
  a02=(a02/a06);
  if (res[0]!=0) res[0][355]=a02;
  if (res[0]!=0) res[0][356]=a00;
  if (res[0]!=0) res[0][357]=a00;
  if (res[0]!=0) res[0][358]=a00;
  if (res[0]!=0) res[0][359]=a00;
  a02=(a14*a36);
  a03=arg[3]? arg[3][8] : 0;
  a15=(a04*a39);
  a03=(a03*a15);
  a02=(a02-a03);
  a03=(a32*a02);
  a39=(a19*a39);
  a33=(a23*a39);
  a03=(a03-a33);
  a33=arg[3]? arg[3][12] : 0;
  a33=(a33*a15);
  a33=(a33-a17);
  a15=(a37*a33);
  a03=(a03+a15);
  a03=(a03/a40);
  if (res[0]!=0) res[0][360]=a03;
  a03=(a32*a33);
  a15=(a38*a39);
  a03=(a03-a15);
  a15=(a43*a02);
  a03=(a03+a15);
  a03=(a03/a40);
  if (res[0]!=0) res[0][361]=a03;
  a33=(a23*a33);
  a02=(a38*a02);
  a33=(a33+a02);
  a02=(a34*a39);
  a33=(a33-a02);
  a33=(a33/a40);
  if (res[0]!=0) res[0][362]=a33;
  if (res[0]!=0) res[0][363]=a00;
  a39=(a39+a21);
  a09=(a05+a09);
  a09=sqrt(a09);
  a33=(a20/a09);
  a02=(a20*a08);
  a02=(a02/a09);
  a02=(a02/a09);
  a08=(a08/a09);
  a02=(a02*a08);
  a33=(a33-a02);
  a39=(a39+a33);
  a39=(a39/a36);
  a39=(-a39);
  if (res[0]!=0) res[0][364]=a39;
  if (res[0]!=0) res[0][365]=a00;
  if (res[0]!=0) res[0][366]=a00;
  if (res[0]!=0) res[0][367]=a00;
  a39=(a24/a07);
  a39=(-a39);
  if (res[0]!=0) res[0][368]=a39;
  if (res[0]!=0) res[0][369]=a00;
  if (res[0]!=0) res[0][370]=a00;
  if (res[0]!=0) res[0][371]=a00;
  if (res[0]!=0) res[0][372]=a00;
  if (res[0]!=0) res[0][373]=a00;
  if (res[0]!=0) res[0][374]=a00;
  if (res[0]!=0) res[0][375]=a00;
  if (res[0]!=0) res[0][376]=a00;
  if (res[0]!=0) res[0][377]=a00;
  a39=(2.*a10);
  a33=(a18*a39);
  a33=(a33/a06);
  if (res[0]!=0) res[0][378]=a33;
  a33=(a22*a39);
  a33=(a33/a06);
  if (res[0]!=0) res[0][379]=a33;
  a33=(a01*a39);
  a33=(a33/a06);
  if (res[0]!=0) res[0][380]=a33;
  if (res[0]!=0) res[0][381]=a00;
  if (res[0]!=0) res[0][382]=a00;
  if (res[0]!=0) res[0][383]=a00;
  if (res[0]!=0) res[0][384]=a00;
  a33=(a19*a39);
  a02=(a23*a33);
  a08=arg[3]? arg[3][9] : 0;
  a39=(a04*a39);
  a08=(a08*a39);
  a14=(a36*a14);
  a08=(a08+a14);
  a09=(a32*a08);
  a02=(a02-a09);
  a09=arg[3]? arg[3][13] : 0;
  a09=(a09*a39);
  a09=(a17+a09);
  a39=(a37*a09);
  a02=(a02+a39);
  a02=(a02/a40);
  if (res[0]!=0) res[0][385]=a02;
  a02=(a32*a09);
  a39=(a38*a33);
  a02=(a02+a39);
  a39=(a43*a08);
  a02=(a02-a39);
  a02=(a02/a40);
  if (res[0]!=0) res[0][386]=a02;
  a09=(a23*a09);
  a08=(a38*a08);
  a09=(a09-a08);
  a08=(a34*a33);
  a09=(a09+a08);
  a09=(a09/a40);
  if (res[0]!=0) res[0][387]=a09;
  if (res[0]!=0) res[0][388]=a00;
  if (res[0]!=0) res[0][389]=a00;
  a33=(a33+a21);
  a11=(a05+a11);
  a11=sqrt(a11);
  a09=(a20/a11);
  a08=(a20*a10);
  a08=(a08/a11);
  a08=(a08/a11);
  a10=(a10/a11);
  a08=(a08*a10);
  a09=(a09-a08);
  a33=(a33+a09);
  a33=(a33/a36);
  a33=(-a33);
  if (res[0]!=0) res[0][390]=a33;
  if (res[0]!=0) res[0][391]=a00;
  if (res[0]!=0) res[0][392]=a00;
  if (res[0]!=0) res[0][393]=a00;
  a33=(a24/a07);
  a33=(-a33);
  if (res[0]!=0) res[0][394]=a33;
  if (res[0]!=0) res[0][395]=a00;
  if (res[0]!=0) res[0][396]=a00;
  if (res[0]!=0) res[0][397]=a00;
  if (res[0]!=0) res[0][398]=a00;
  if (res[0]!=0) res[0][399]=a00;
  if (res[0]!=0) res[0][400]=a00;
  if (res[0]!=0) res[0][401]=a00;
  if (res[0]!=0) res[0][402]=a00;
  a33=(2.*a12);
  a18=(a18*a33);
  a18=(a18/a06);
  if (res[0]!=0) res[0][403]=a18;
  a22=(a22*a33);
  a22=(a22/a06);
  if (res[0]!=0) res[0][404]=a22;
  a01=(a01*a33);
  a01=(a01/a06);
  if (res[0]!=0) res[0][405]=a01;
  if (res[0]!=0) res[0][406]=a00;
  if (res[0]!=0) res[0][407]=a00;
  if (res[0]!=0) res[0][408]=a00;
  if (res[0]!=0) res[0][409]=a00;
  a19=(a19*a33);
  a01=(a23*a19);
  a06=arg[3]? arg[3][10] : 0;
  a04=(a04*a33);
  a06=(a06*a04);
  a06=(a06+a14);
  a14=(a32*a06);
  a01=(a01-a14);
  a14=arg[3]? arg[3][14] : 0;
  a14=(a14*a04);
  a17=(a17+a14);
  a37=(a37*a17);
  a01=(a01+a37);
  a01=(a01/a40);
  if (res[0]!=0) res[0][410]=a01;
  a32=(a32*a17);
  a01=(a38*a19);
  a32=(a32+a01);
  a43=(a43*a06);
  a32=(a32-a43);
  a32=(a32/a40);
  if (res[0]!=0) res[0][411]=a32;
  a23=(a23*a17);
  a38=(a38*a06);
  a23=(a23-a38);
  a34=(a34*a19);
  a23=(a23+a34);
  a23=(a23/a40);
  if (res[0]!=0) res[0][412]=a23;
  if (res[0]!=0) res[0][413]=a00;
  if (res[0]!=0) res[0][414]=a00;
  if (res[0]!=0) res[0][415]=a00;
  a19=(a19+a21);
  a05=(a05+a13);
  a05=sqrt(a05);
  a13=(a20/a05);
  a20=(a20*a12);
  a20=(a20/a05);
  a20=(a20/a05);
  a12=(a12/a05);
  a20=(a20*a12);
  a13=(a13-a20);
  a19=(a19+a13);
  a19=(a19/a36);
  a19=(-a19);
  if (res[0]!=0) res[0][416]=a19;
  if (res[0]!=0) res[0][417]=a00;
  if (res[0]!=0) res[0][418]=a00;
  if (res[0]!=0) res[0][419]=a00;
  a24=(a24/a07);
  a24=(-a24);
  if (res[0]!=0) res[0][420]=a24;
  if (res[0]!=0) res[0][421]=a00;
  if (res[0]!=0) res[0][422]=a00;
  if (res[0]!=0) res[0][423]=a00;
  if (res[0]!=0) res[0][424]=a00;
  if (res[0]!=0) res[0][425]=a00;
  if (res[0]!=0) res[0][426]=a00;
  if (res[0]!=0) res[0][427]=a00;
  if (res[0]!=0) res[0][428]=a00;
  if (res[0]!=0) res[0][429]=a00;
  if (res[0]!=0) res[0][430]=a00;
  if (res[0]!=0) res[0][431]=a00;
  if (res[0]!=0) res[0][432]=a00;
  if (res[0]!=0) res[0][433]=a00;
  if (res[0]!=0) res[0][434]=a00;
  if (res[0]!=0) res[0][435]=a00;
  if (res[0]!=0) res[0][436]=a00;
  if (res[0]!=0) res[0][437]=a00;
  a24=arg[3]? arg[3][28] : 0;
  a19=(a24/a36);
  if (res[0]!=0) res[0][438]=a19;
  if (res[0]!=0) res[0][439]=a00;
  if (res[0]!=0) res[0][440]=a00;
  if (res[0]!=0) res[0][441]=a00;
  a19=arg[3]? arg[3][25] : 0;
  a13=(a19/a07);
  a13=(-a13);
  if (res[0]!=0) res[0][442]=a13;
  if (res[0]!=0) res[0][443]=a00;
  if (res[0]!=0) res[0][444]=a00;
  if (res[0]!=0) res[0][445]=a00;
  if (res[0]!=0) res[0][446]=a00;
  if (res[0]!=0) res[0][447]=a00;
  if (res[0]!=0) res[0][448]=a00;
  if (res[0]!=0) res[0][449]=a00;
  if (res[0]!=0) res[0][450]=a00;
  if (res[0]!=0) res[0][451]=a00;
  if (res[0]!=0) res[0][452]=a00;
  if (res[0]!=0) res[0][453]=a00;
  if (res[0]!=0) res[0][454]=a00;
  if (res[0]!=0) res[0][455]=a00;
  if (res[0]!=0) res[0][456]=a00;
  if (res[0]!=0) res[0][457]=a00;
  if (res[0]!=0) res[0][458]=a00;
  if (res[0]!=0) res[0][459]=a00;
  if (res[0]!=0) res[0][460]=a00;
  if (res[0]!=0) res[0][461]=a00;
  if (res[0]!=0) res[0][462]=a00;
  if (res[0]!=0) res[0][463]=a00;
  a13=(a24/a36);
  if (res[0]!=0) res[0][464]=a13;
  if (res[0]!=0) res[0][465]=a00;
  if (res[0]!=0) res[0][466]=a00;
  if (res[0]!=0) res[0][467]=a00;
  a13=(a19/a07);
  a13=(-a13);
  if (res[0]!=0) res[0][468]=a13;
  if (res[0]!=0) res[0][469]=a00;
  if (res[0]!=0) res[0][470]=a00;
  if (res[0]!=0) res[0][471]=a00;
  if (res[0]!=0) res[0][472]=a00;
  if (res[0]!=0) res[0][473]=a00;
  if (res[0]!=0) res[0][474]=a00;
  if (res[0]!=0) res[0][475]=a00;
  if (res[0]!=0) res[0][476]=a00;
  if (res[0]!=0) res[0][477]=a00;
  if (res[0]!=0) res[0][478]=a00;
  if (res[0]!=0) res[0][479]=a00;
  if (res[0]!=0) res[0][480]=a00;
  if (res[0]!=0) res[0][481]=a00;
  if (res[0]!=0) res[0][482]=a00;
  if (res[0]!=0) res[0][483]=a00;
  if (res[0]!=0) res[0][484]=a00;
  if (res[0]!=0) res[0][485]=a00;
  if (res[0]!=0) res[0][486]=a00;
  if (res[0]!=0) res[0][487]=a00;
  if (res[0]!=0) res[0][488]=a00;
  if (res[0]!=0) res[0][489]=a00;
  a13=(a24/a36);
  if (res[0]!=0) res[0][490]=a13;
  if (res[0]!=0) res[0][491]=a00;
  if (res[0]!=0) res[0][492]=a00;
  if (res[0]!=0) res[0][493]=a00;
  a13=(a19/a07);
  a13=(-a13);
  if (res[0]!=0) res[0][494]=a13;
  if (res[0]!=0) res[0][495]=a00;
  if (res[0]!=0) res[0][496]=a00;
  if (res[0]!=0) res[0][497]=a00;
  if (res[0]!=0) res[0][498]=a00;
  if (res[0]!=0) res[0][499]=a00;
  if (res[0]!=0) res[0][500]=a00;
  if (res[0]!=0) res[0][501]=a00;
  if (res[0]!=0) res[0][502]=a00;
  if (res[0]!=0) res[0][503]=a00;
  if (res[0]!=0) res[0][504]=a00;
  if (res[0]!=0) res[0][505]=a00;
  if (res[0]!=0) res[0][506]=a00;
  if (res[0]!=0) res[0][507]=a00;
  if (res[0]!=0) res[0][508]=a00;
  if (res[0]!=0) res[0][509]=a00;
  if (res[0]!=0) res[0][510]=a00;
  if (res[0]!=0) res[0][511]=a00;
  if (res[0]!=0) res[0][512]=a00;
  if (res[0]!=0) res[0][513]=a00;
  if (res[0]!=0) res[0][514]=a00;
  if (res[0]!=0) res[0][515]=a00;
  a24=(a24/a36);
  if (res[0]!=0) res[0][516]=a24;
  if (res[0]!=0) res[0][517]=a00;
  if (res[0]!=0) res[0][518]=a00;
  if (res[0]!=0) res[0][519]=a00;
  a19=(a19/a07);
  a19=(-a19);
  if (res[0]!=0) res[0][520]=a19;
  if (res[0]!=0) res[0][521]=a00;
  if (res[0]!=0) res[0][522]=a00;
  if (res[0]!=0) res[0][523]=a00;
  if (res[0]!=0) res[0][524]=a00;
  if (res[0]!=0) res[0][525]=a00;
  if (res[0]!=0) res[0][526]=a00;
  if (res[0]!=0) res[0][527]=a00;
  if (res[0]!=0) res[0][528]=a00;
  if (res[0]!=0) res[0][529]=a00;
  if (res[0]!=0) res[0][530]=a00;
  if (res[0]!=0) res[0][531]=a00;
  if (res[0]!=0) res[0][532]=a00;
  if (res[0]!=0) res[0][533]=a00;
  if (res[0]!=0) res[0][534]=a00;
  if (res[0]!=0) res[0][535]=a00;
  if (res[0]!=0) res[0][536]=a00;
  if (res[0]!=0) res[0][537]=a00;
  if (res[0]!=0) res[0][538]=a00;
  if (res[0]!=0) res[0][539]=a00;
  if (res[0]!=0) res[0][540]=a00;
  if (res[0]!=0) res[0][541]=a00;
  a19=(1./a07);
  if (res[0]!=0) res[0][542]=a19;
  if (res[0]!=0) res[0][543]=a00;
  if (res[0]!=0) res[0][544]=a00;
  if (res[0]!=0) res[0][545]=a00;
  a19=arg[3]? arg[3][33] : 0;
  a24=(1./a19);
  a24=(-a24);
  if (res[0]!=0) res[0][546]=a24;
  if (res[0]!=0) res[0][547]=a00;
  if (res[0]!=0) res[0][548]=a00;
  if (res[0]!=0) res[0][549]=a00;
  if (res[0]!=0) res[0][550]=a00;
  if (res[0]!=0) res[0][551]=a00;
  if (res[0]!=0) res[0][552]=a00;
  if (res[0]!=0) res[0][553]=a00;
  if (res[0]!=0) res[0][554]=a00;
  if (res[0]!=0) res[0][555]=a00;
  if (res[0]!=0) res[0][556]=a00;
  if (res[0]!=0) res[0][557]=a00;
  if (res[0]!=0) res[0][558]=a00;
  if (res[0]!=0) res[0][559]=a00;
  if (res[0]!=0) res[0][560]=a00;
  if (res[0]!=0) res[0][561]=a00;
  if (res[0]!=0) res[0][562]=a00;
  if (res[0]!=0) res[0][563]=a00;
  if (res[0]!=0) res[0][564]=a00;
  if (res[0]!=0) res[0][565]=a00;
  if (res[0]!=0) res[0][566]=a00;
  if (res[0]!=0) res[0][567]=a00;
  a24=(1./a07);
  if (res[0]!=0) res[0][568]=a24;
  if (res[0]!=0) res[0][569]=a00;
  if (res[0]!=0) res[0][570]=a00;
  if (res[0]!=0) res[0][571]=a00;
  a24=(1./a19);
  a24=(-a24);
  if (res[0]!=0) res[0][572]=a24;
  if (res[0]!=0) res[0][573]=a00;
  if (res[0]!=0) res[0][574]=a00;
  if (res[0]!=0) res[0][575]=a00;
  if (res[0]!=0) res[0][576]=a00;
  if (res[0]!=0) res[0][577]=a00;
  if (res[0]!=0) res[0][578]=a00;
  if (res[0]!=0) res[0][579]=a00;
  if (res[0]!=0) res[0][580]=a00;
  if (res[0]!=0) res[0][581]=a00;
  if (res[0]!=0) res[0][582]=a00;
  if (res[0]!=0) res[0][583]=a00;
  if (res[0]!=0) res[0][584]=a00;
  if (res[0]!=0) res[0][585]=a00;
  if (res[0]!=0) res[0][586]=a00;
  if (res[0]!=0) res[0][587]=a00;
  if (res[0]!=0) res[0][588]=a00;
  if (res[0]!=0) res[0][589]=a00;
  if (res[0]!=0) res[0][590]=a00;
  if (res[0]!=0) res[0][591]=a00;
  if (res[0]!=0) res[0][592]=a00;
  if (res[0]!=0) res[0][593]=a00;
  a24=(1./a07);
  if (res[0]!=0) res[0][594]=a24;
  if (res[0]!=0) res[0][595]=a00;
  if (res[0]!=0) res[0][596]=a00;
  if (res[0]!=0) res[0][597]=a00;
  a24=(1./a19);
  a24=(-a24);
  if (res[0]!=0) res[0][598]=a24;
  if (res[0]!=0) res[0][599]=a00;
  if (res[0]!=0) res[0][600]=a00;
  if (res[0]!=0) res[0][601]=a00;
  if (res[0]!=0) res[0][602]=a00;
  if (res[0]!=0) res[0][603]=a00;
  if (res[0]!=0) res[0][604]=a00;
  if (res[0]!=0) res[0][605]=a00;
  if (res[0]!=0) res[0][606]=a00;
  if (res[0]!=0) res[0][607]=a00;
  if (res[0]!=0) res[0][608]=a00;
  if (res[0]!=0) res[0][609]=a00;
  if (res[0]!=0) res[0][610]=a00;
  if (res[0]!=0) res[0][611]=a00;
  if (res[0]!=0) res[0][612]=a00;
  if (res[0]!=0) res[0][613]=a00;
  if (res[0]!=0) res[0][614]=a00;
  if (res[0]!=0) res[0][615]=a00;
  if (res[0]!=0) res[0][616]=a00;
  if (res[0]!=0) res[0][617]=a00;
  if (res[0]!=0) res[0][618]=a00;
  if (res[0]!=0) res[0][619]=a00;
  a07=(1./a07);
  if (res[0]!=0) res[0][620]=a07;
  if (res[0]!=0) res[0][621]=a00;
  if (res[0]!=0) res[0][622]=a00;
  if (res[0]!=0) res[0][623]=a00;
  a19=(1./a19);
  a19=(-a19);
  if (res[0]!=0) res[0][624]=a19;
  return 0;
}

int quad_x450_camera_paper_kernel_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_jac_x_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_dx, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_dx;
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_jac_x_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_jac_x_release(int mem) {
}

void quad_x450_camera_paper_kernel_jac_x_incref(void) {
}

void quad_x450_camera_paper_kernel_jac_x_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_jac_x_n_in(void) { return 4;}

casadi_int quad_x450_camera_paper_kernel_jac_x_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_jac_x_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_jac_x_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_jac_x_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dx";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_jac_x_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_jac_x_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_jac_x_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_jac_u:(x[25],u[4],d[3],p[35])->(df_du[25x4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3;
  a0=0.;
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a0;
  if (res[0]!=0) res[0][2]=a0;
  if (res[0]!=0) res[0][3]=a0;
  if (res[0]!=0) res[0][4]=a0;
  if (res[0]!=0) res[0][5]=a0;
  if (res[0]!=0) res[0][6]=a0;
  if (res[0]!=0) res[0][7]=a0;
  if (res[0]!=0) res[0][8]=a0;
  if (res[0]!=0) res[0][9]=a0;
  if (res[0]!=0) res[0][10]=a0;
  if (res[0]!=0) res[0][11]=a0;
  if (res[0]!=0) res[0][12]=a0;
  if (res[0]!=0) res[0][13]=a0;
  if (res[0]!=0) res[0][14]=a0;
  if (res[0]!=0) res[0][15]=a0;
  if (res[0]!=0) res[0][16]=a0;
  if (res[0]!=0) res[0][17]=a0;
  if (res[0]!=0) res[0][18]=a0;
  if (res[0]!=0) res[0][19]=a0;
  if (res[0]!=0) res[0][20]=a0;
  a1=arg[3]? arg[3][32] : 0;
  a2=arg[3]? arg[3][33] : 0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][21]=a3;
  if (res[0]!=0) res[0][22]=a0;
  if (res[0]!=0) res[0][23]=a0;
  if (res[0]!=0) res[0][24]=a0;
  if (res[0]!=0) res[0][25]=a0;
  if (res[0]!=0) res[0][26]=a0;
  if (res[0]!=0) res[0][27]=a0;
  if (res[0]!=0) res[0][28]=a0;
  if (res[0]!=0) res[0][29]=a0;
  if (res[0]!=0) res[0][30]=a0;
  if (res[0]!=0) res[0][31]=a0;
  if (res[0]!=0) res[0][32]=a0;
  if (res[0]!=0) res[0][33]=a0;
  if (res[0]!=0) res[0][34]=a0;
  if (res[0]!=0) res[0][35]=a0;
  if (res[0]!=0) res[0][36]=a0;
  if (res[0]!=0) res[0][37]=a0;
  if (res[0]!=0) res[0][38]=a0;
  if (res[0]!=0) res[0][39]=a0;
  if (res[0]!=0) res[0][40]=a0;
  if (res[0]!=0) res[0][41]=a0;
  if (res[0]!=0) res[0][42]=a0;
  if (res[0]!=0) res[0][43]=a0;
  if (res[0]!=0) res[0][44]=a0;
  if (res[0]!=0) res[0][45]=a0;
  if (res[0]!=0) res[0][46]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][47]=a3;
  if (res[0]!=0) res[0][48]=a0;
  if (res[0]!=0) res[0][49]=a0;
  if (res[0]!=0) res[0][50]=a0;
  if (res[0]!=0) res[0][51]=a0;
  if (res[0]!=0) res[0][52]=a0;
  if (res[0]!=0) res[0][53]=a0;
  if (res[0]!=0) res[0][54]=a0;
  if (res[0]!=0) res[0][55]=a0;
  if (res[0]!=0) res[0][56]=a0;
  if (res[0]!=0) res[0][57]=a0;
  if (res[0]!=0) res[0][58]=a0;
  if (res[0]!=0) res[0][59]=a0;
  if (res[0]!=0) res[0][60]=a0;
  if (res[0]!=0) res[0][61]=a0;
  if (res[0]!=0) res[0][62]=a0;
  if (res[0]!=0) res[0][63]=a0;
  if (res[0]!=0) res[0][64]=a0;
  if (res[0]!=0) res[0][65]=a0;
  if (res[0]!=0) res[0][66]=a0;
  if (res[0]!=0) res[0][67]=a0;
  if (res[0]!=0) res[0][68]=a0;
  if (res[0]!=0) res[0][69]=a0;
  if (res[0]!=0) res[0][70]=a0;
  if (res[0]!=0) res[0][71]=a0;
  if (res[0]!=0) res[0][72]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][73]=a3;
  if (res[0]!=0) res[0][74]=a0;
  if (res[0]!=0) res[0][75]=a0;
  if (res[0]!=0) res[0][76]=a0;
  if (res[0]!=0) res[0][77]=a0;
  if (res[0]!=0) res[0][78]=a0;
  if (res[0]!=0) res[0][79]=a0;
  if (res[0]!=0) res[0][80]=a0;
  if (res[0]!=0) res[0][81]=a0;
  if (res[0]!=0) res[0][82]=a0;
  if (res[0]!=0) res[0][83]=a0;
  if (res[0]!=0) res[0][84]=a0;
  if (res[0]!=0) res[0][85]=a0;
  if (res[0]!=0) res[0][86]=a0;
  if (res[0]!=0) res[0][87]=a0;
  if (res[0]!=0) res[0][88]=a0;
  if (res[0]!=0) res[0][89]=a0;
  if (res[0]!=0) res[0][90]=a0;
  if (res[0]!=0) res[0][91]=a0;
  if (res[0]!=0) res[0][92]=a0;
  if (res[0]!=0) res[0][93]=a0;
  if (res[0]!=0) res[0][94]=a0;
  if (res[0]!=0) res[0][95]=a0;
  if (res[0]!=0) res[0][96]=a0;
  if (res[0]!=0) res[0][97]=a0;
  if (res[0]!=0) res[0][98]=a0;
  a1=(a1/a2);
  if (res[0]!=0) res[0][99]=a1;
  return 0;
}

int quad_x450_camera_paper_kernel_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_jac_u_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_du, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_du;
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_jac_u_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_jac_u_release(int mem) {
}

void quad_x450_camera_paper_kernel_jac_u_incref(void) {
}

void quad_x450_camera_paper_kernel_jac_u_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_jac_u_n_in(void) { return 4;}

casadi_int quad_x450_camera_paper_kernel_jac_u_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_jac_u_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_jac_u_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_jac_u_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_du";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_jac_u_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_jac_u_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_jac_u_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_dynamics_jvp:(x[25],u[4],d[3],p[35],dx[25],du[4],dd[3])->(dxdot[25]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49;
  a00=arg[4]? arg[4][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[3]? arg[3][22] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=(2.*a01);
  a03=arg[0]? arg[0][8] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][7] : 0;
  a06=(2.*a05);
  a07=arg[0]? arg[0][9] : 0;
  a08=(a06*a07);
  a04=(a04+a08);
  a04=(a00*a04);
  a08=arg[0]? arg[0][13] : 0;
  a09=(2.*a08);
  a10=arg[4]? arg[4][13] : 0;
  a09=(a09*a10);
  a11=(a04*a09);
  a12=casadi_sq(a08);
  a13=arg[4]? arg[4][6] : 0;
  a14=(2.*a13);
  a15=(a03*a14);
  a16=arg[4]? arg[4][8] : 0;
  a17=(a02*a16);
  a15=(a15+a17);
  a17=arg[4]? arg[4][7] : 0;
  a18=(2.*a17);
  a18=(a07*a18);
  a19=arg[4]? arg[4][9] : 0;
  a06=(a06*a19);
  a18=(a18+a06);
  a15=(a15+a18);
  a15=(a00*a15);
  a18=(a12*a15);
  a11=(a11+a18);
  a18=arg[0]? arg[0][14] : 0;
  a06=casadi_sq(a18);
  a20=(a06*a15);
  a21=(2.*a18);
  a22=arg[4]? arg[4][14] : 0;
  a21=(a21*a22);
  a23=(a04*a21);
  a20=(a20+a23);
  a11=(a11+a20);
  a20=arg[0]? arg[0][15] : 0;
  a23=casadi_sq(a20);
  a24=(a23*a15);
  a25=(2.*a20);
  a26=arg[4]? arg[4][15] : 0;
  a25=(a25*a26);
  a27=(a04*a25);
  a24=(a24+a27);
  a11=(a11+a24);
  a24=arg[0]? arg[0][16] : 0;
  a27=casadi_sq(a24);
  a15=(a27*a15);
  a28=(2.*a24);
  a29=arg[4]? arg[4][16] : 0;
  a28=(a28*a29);
  a04=(a04*a28);
  a15=(a15+a04);
  a11=(a11+a15);
  a15=arg[3]? arg[3][0] : 0;
  a11=(a11/a15);
  if (res[0]!=0) res[0][3]=a11;
  a11=(2.*a03);
  a04=(a11*a07);
  a30=(a02*a05);
  a04=(a04-a30);
  a04=(a00*a04);
  a30=(a04*a09);
  a31=(2.*a16);
  a31=(a07*a31);
  a11=(a11*a19);
  a31=(a31+a11);
  a14=(a05*a14);
  a02=(a02*a17);
  a14=(a14+a02);
  a31=(a31-a14);
  a31=(a00*a31);
  a14=(a12*a31);
  a30=(a30+a14);
  a14=(a04*a21);
  a02=(a06*a31);
  a14=(a14+a02);
  a30=(a30+a14);
  a14=(a04*a25);
  a02=(a23*a31);
  a14=(a14+a02);
  a30=(a30+a14);
  a04=(a04*a28);
  a31=(a27*a31);
  a04=(a04+a31);
  a30=(a30+a04);
  a30=(a30/a15);
  if (res[0]!=0) res[0][4]=a30;
  a30=1.;
  a04=-2.;
  a31=casadi_sq(a05);
  a31=(a04*a31);
  a30=(a30+a31);
  a31=casadi_sq(a03);
  a31=(a04*a31);
  a30=(a30+a31);
  a30=(a00*a30);
  a31=(a30*a09);
  a14=(2.*a05);
  a14=(a14*a17);
  a14=(a04*a14);
  a02=(2.*a03);
  a02=(a02*a16);
  a04=(a04*a02);
  a14=(a14+a04);
  a14=(a00*a14);
  a04=(a12*a14);
  a31=(a31+a04);
  a04=(a30*a21);
  a02=(a06*a14);
  a04=(a04+a02);
  a31=(a31+a04);
  a04=(a30*a25);
  a02=(a23*a14);
  a04=(a04+a02);
  a31=(a31+a04);
  a30=(a30*a28);
  a14=(a27*a14);
  a30=(a30+a14);
  a31=(a31+a30);
  a31=(a31/a15);
  if (res[0]!=0) res[0][5]=a31;
  a31=arg[0]? arg[0][11] : 0;
  a15=5.0000000000000000e-01;
  a30=(a15*a16);
  a14=(a31*a30);
  a04=(a15*a03);
  a02=arg[4]? arg[4][11] : 0;
  a11=(a04*a02);
  a14=(a14+a11);
  a11=arg[0]? arg[0][12] : 0;
  a32=(a15*a19);
  a33=(a11*a32);
  a34=(a15*a07);
  a35=arg[4]? arg[4][12] : 0;
  a36=(a34*a35);
  a33=(a33+a36);
  a14=(a14+a33);
  a33=arg[4]? arg[4][10] : 0;
  a36=(a15*a33);
  a37=(a05*a36);
  a38=arg[0]? arg[0][10] : 0;
  a39=(a15*a38);
  a40=(a39*a17);
  a37=(a37+a40);
  a14=(a14+a37);
  a14=(-a14);
  if (res[0]!=0) res[0][6]=a14;
  a30=(a11*a30);
  a04=(a04*a35);
  a30=(a30+a04);
  a04=(a01*a36);
  a14=(a39*a13);
  a04=(a04+a14);
  a30=(a30+a04);
  a32=(a31*a32);
  a34=(a34*a02);
  a32=(a32+a34);
  a30=(a30-a32);
  if (res[0]!=0) res[0][7]=a30;
  a13=(a15*a13);
  a30=(a31*a13);
  a01=(a15*a01);
  a32=(a01*a02);
  a30=(a30+a32);
  a07=(a07*a36);
  a19=(a39*a19);
  a07=(a07+a19);
  a30=(a30+a07);
  a17=(a15*a17);
  a07=(a11*a17);
  a15=(a15*a05);
  a05=(a15*a35);
  a07=(a07+a05);
  a30=(a30-a07);
  if (res[0]!=0) res[0][8]=a30;
  a13=(a11*a13);
  a01=(a01*a35);
  a13=(a13+a01);
  a17=(a31*a17);
  a15=(a15*a02);
  a17=(a17+a15);
  a13=(a13+a17);
  a03=(a03*a36);
  a39=(a39*a16);
  a03=(a03+a39);
  a13=(a13-a03);
  if (res[0]!=0) res[0][9]=a13;
  a13=arg[3]? arg[3][4] : 0;
  a03=arg[3]? arg[3][6] : 0;
  a39=(a13*a03);
  a16=arg[3]? arg[3][5] : 0;
  a36=arg[3]? arg[3][2] : 0;
  a17=(a16*a36);
  a39=(a39-a17);
  a17=arg[3]? arg[3][23] : 0;
  a15=(a17*a25);
  a01=(a17*a28);
  a30=(a15+a01);
  a07=(a17*a09);
  a30=(a30-a07);
  a17=(a17*a21);
  a30=(a30-a17);
  a05=arg[3]? arg[3][1] : 0;
  a19=(a05*a33);
  a32=(a13*a02);
  a19=(a19+a32);
  a32=(a16*a35);
  a19=(a19+a32);
  a32=(a31*a19);
  a34=(a05*a38);
  a04=(a13*a31);
  a34=(a34+a04);
  a04=(a16*a11);
  a34=(a34+a04);
  a04=(a34*a02);
  a32=(a32+a04);
  a30=(a30+a32);
  a32=(a13*a33);
  a04=(a36*a02);
  a32=(a32+a04);
  a04=(a03*a35);
  a32=(a32+a04);
  a04=(a38*a32);
  a14=(a13*a38);
  a37=(a36*a31);
  a14=(a14+a37);
  a37=(a03*a11);
  a14=(a14+a37);
  a37=(a14*a33);
  a04=(a04+a37);
  a30=(a30-a04);
  a04=(a39*a30);
  a37=(a16*a03);
  a40=arg[3]? arg[3][3] : 0;
  a41=(a13*a40);
  a37=(a37-a41);
  a41=(a16*a33);
  a42=(a03*a02);
  a41=(a41+a42);
  a42=(a40*a35);
  a41=(a41+a42);
  a42=(a38*a41);
  a43=(a16*a38);
  a44=(a03*a31);
  a43=(a43+a44);
  a44=(a40*a11);
  a43=(a43+a44);
  a44=(a43*a33);
  a42=(a42+a44);
  a44=arg[3]? arg[3][7] : 0;
  a45=(a00*a09);
  a44=(a44*a45);
  a42=(a42-a44);
  a44=arg[3]? arg[3][8] : 0;
  a46=(a00*a21);
  a44=(a44*a46);
  a42=(a42-a44);
  a44=arg[3]? arg[3][9] : 0;
  a47=(a00*a25);
  a44=(a44*a47);
  a42=(a42-a44);
  a44=arg[3]? arg[3][10] : 0;
  a00=(a00*a28);
  a44=(a44*a00);
  a42=(a42-a44);
  a19=(a11*a19);
  a34=(a34*a35);
  a19=(a19+a34);
  a42=(a42-a19);
  a19=arg[3]? arg[3][24] : 0;
  a34=(a19*a33);
  a44=(a20*a34);
  a48=(a19*a38);
  a49=(a48*a26);
  a44=(a44+a49);
  a42=(a42-a44);
  a34=(a24*a34);
  a48=(a48*a29);
  a34=(a34+a48);
  a42=(a42-a34);
  a34=(a19*a10);
  a34=(a38*a34);
  a48=(a19*a08);
  a48=(a48*a33);
  a34=(a34+a48);
  a42=(a42+a34);
  a34=(a19*a22);
  a38=(a38*a34);
  a34=(a19*a18);
  a34=(a34*a33);
  a38=(a38+a34);
  a42=(a42+a38);
  a38=(a37*a42);
  a04=(a04+a38);
  a38=(a36*a40);
  a34=casadi_sq(a03);
  a38=(a38-a34);
  a11=(a11*a32);
  a14=(a14*a35);
  a11=(a11+a14);
  a14=(a19*a02);
  a35=(a20*a14);
  a32=(a19*a31);
  a33=(a32*a26);
  a35=(a35+a33);
  a11=(a11+a35);
  a35=(a24*a14);
  a33=(a32*a29);
  a35=(a35+a33);
  a11=(a11+a35);
  a35=arg[3]? arg[3][11] : 0;
  a35=(a35*a45);
  a11=(a11+a35);
  a35=arg[3]? arg[3][12] : 0;
  a35=(a35*a46);
  a11=(a11+a35);
  a35=arg[3]? arg[3][13] : 0;
  a35=(a35*a47);
  a11=(a11+a35);
  a35=arg[3]? arg[3][14] : 0;
  a35=(a35*a00);
  a11=(a11+a35);
  a31=(a31*a41);
  a43=(a43*a02);
  a31=(a31+a43);
  a11=(a11-a31);
  a31=(a08*a14);
  a43=(a32*a10);
  a31=(a31+a43);
  a11=(a11-a31);
  a14=(a18*a14);
  a32=(a32*a22);
  a14=(a14+a32);
  a11=(a11-a14);
  a38=(a38*a11);
  a04=(a04+a38);
  a38=(a05*a36);
  a38=(a38*a40);
  a34=(a34*a05);
  a14=casadi_sq(a16);
  a32=(a14*a36);
  a34=(a34+a32);
  a32=casadi_sq(a13);
  a31=(a32*a40);
  a34=(a34+a31);
  a38=(a38-a34);
  a34=(2.*a13);
  a34=(a34*a16);
  a34=(a34*a03);
  a38=(a38+a34);
  a04=(a04/a38);
  if (res[0]!=0) res[0][10]=a04;
  a37=(a37*a11);
  a13=(a13*a16);
  a03=(a05*a03);
  a13=(a13-a03);
  a03=(a13*a30);
  a37=(a37+a03);
  a40=(a05*a40);
  a40=(a40-a14);
  a40=(a40*a42);
  a37=(a37+a40);
  a37=(a37/a38);
  if (res[0]!=0) res[0][11]=a37;
  a39=(a39*a11);
  a13=(a13*a42);
  a39=(a39+a13);
  a05=(a05*a36);
  a05=(a05-a32);
  a05=(a05*a30);
  a39=(a39+a05);
  a39=(a39/a38);
  if (res[0]!=0) res[0][12]=a39;
  a39=arg[3]? arg[3][28] : 0;
  a38=arg[4]? arg[4][17] : 0;
  a05=(a39*a38);
  a05=(a05-a07);
  a07=arg[3]? arg[3][29] : 0;
  a30=(a07*a10);
  a05=(a05-a30);
  a30=arg[3]? arg[3][30] : 0;
  a32=(a30*a10);
  a36=arg[3]? arg[3][31] : 0;
  a36=casadi_sq(a36);
  a12=(a12+a36);
  a12=sqrt(a12);
  a32=(a32/a12);
  a08=(a30*a08);
  a08=(a08/a12);
  a08=(a08/a12);
  a12=(2.*a12);
  a09=(a09/a12);
  a08=(a08*a09);
  a32=(a32-a08);
  a05=(a05-a32);
  a05=(a05/a19);
  if (res[0]!=0) res[0][13]=a05;
  a05=arg[4]? arg[4][18] : 0;
  a32=(a39*a05);
  a32=(a32-a17);
  a17=(a07*a22);
  a32=(a32-a17);
  a17=(a30*a22);
  a06=(a36+a06);
  a06=sqrt(a06);
  a17=(a17/a06);
  a18=(a30*a18);
  a18=(a18/a06);
  a18=(a18/a06);
  a06=(2.*a06);
  a21=(a21/a06);
  a18=(a18*a21);
  a17=(a17-a18);
  a32=(a32-a17);
  a32=(a32/a19);
  if (res[0]!=0) res[0][14]=a32;
  a32=arg[4]? arg[4][19] : 0;
  a17=(a39*a32);
  a17=(a17-a15);
  a15=(a07*a26);
  a17=(a17-a15);
  a15=(a30*a26);
  a23=(a36+a23);
  a23=sqrt(a23);
  a15=(a15/a23);
  a20=(a30*a20);
  a20=(a20/a23);
  a20=(a20/a23);
  a23=(2.*a23);
  a25=(a25/a23);
  a20=(a20*a25);
  a15=(a15-a20);
  a17=(a17-a15);
  a17=(a17/a19);
  if (res[0]!=0) res[0][15]=a17;
  a17=arg[4]? arg[4][20] : 0;
  a39=(a39*a17);
  a39=(a39-a01);
  a07=(a07*a29);
  a39=(a39-a07);
  a07=(a30*a29);
  a36=(a36+a27);
  a36=sqrt(a36);
  a07=(a07/a36);
  a30=(a30*a24);
  a30=(a30/a36);
  a30=(a30/a36);
  a36=(2.*a36);
  a28=(a28/a36);
  a30=(a30*a28);
  a07=(a07-a30);
  a39=(a39-a07);
  a39=(a39/a19);
  if (res[0]!=0) res[0][16]=a39;
  a39=arg[4]? arg[4][21] : 0;
  a19=arg[3]? arg[3][25] : 0;
  a38=(a19*a38);
  a38=(a39-a38);
  a07=arg[3]? arg[3][27] : 0;
  a10=(a07*a10);
  a38=(a38-a10);
  a10=arg[3]? arg[3][26] : 0;
  a38=(a38/a10);
  if (res[0]!=0) res[0][17]=a38;
  a38=arg[4]? arg[4][22] : 0;
  a05=(a19*a05);
  a05=(a38-a05);
  a22=(a07*a22);
  a05=(a05-a22);
  a05=(a05/a10);
  if (res[0]!=0) res[0][18]=a05;
  a05=arg[4]? arg[4][23] : 0;
  a32=(a19*a32);
  a32=(a05-a32);
  a26=(a07*a26);
  a32=(a32-a26);
  a32=(a32/a10);
  if (res[0]!=0) res[0][19]=a32;
  a32=arg[4]? arg[4][24] : 0;
  a19=(a19*a17);
  a19=(a32-a19);
  a07=(a07*a29);
  a19=(a19-a07);
  a19=(a19/a10);
  if (res[0]!=0) res[0][20]=a19;
  a19=arg[3]? arg[3][32] : 0;
  a10=arg[5]? arg[5][0] : 0;
  a10=(a19*a10);
  a10=(a10-a39);
  a39=arg[3]? arg[3][33] : 0;
  a10=(a10/a39);
  if (res[0]!=0) res[0][21]=a10;
  a10=arg[5]? arg[5][1] : 0;
  a10=(a19*a10);
  a10=(a10-a38);
  a10=(a10/a39);
  if (res[0]!=0) res[0][22]=a10;
  a10=arg[5]? arg[5][2] : 0;
  a10=(a19*a10);
  a10=(a10-a05);
  a10=(a10/a39);
  if (res[0]!=0) res[0][23]=a10;
  a10=arg[5]? arg[5][3] : 0;
  a19=(a19*a10);
  a19=(a19-a32);
  a19=(a19/a39);
  if (res[0]!=0) res[0][24]=a19;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_jvp_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, const casadi_real* dx, const casadi_real* du, const casadi_real* dd, casadi_real* dxdot, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  arg[4] = dx;
  arg[5] = du;
  arg[6] = dd;
  res[0] = dxdot;
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_jvp_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_dynamics_jvp_release(int mem) {
}

void quad_x450_camera_paper_kernel_dynamics_jvp_incref(void) {
}

void quad_x450_camera_paper_kernel_dynamics_jvp_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_dynamics_jvp_n_in(void) { return 7;}

casadi_int quad_x450_camera_paper_kernel_dynamics_jvp_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_dynamics_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_jvp_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    case 4: return "dx";
    case 5: return "du";
    case 6: return "dd";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dxdot";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_jvp_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s0;
    case 5: return casadi_s1;
    case 6: return casadi_s2;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_dynamics_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_attitude:(x[25])->(euler[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=arg[0]? arg[0][8] : 0;
  a1=arg[0]? arg[0][9] : 0;
  a2=(a0*a1);
  a3=arg[0]? arg[0][6] : 0;
  a4=arg[0]? arg[0][7] : 0;
  a5=(a3*a4);
  a2=(a2+a5);
  a2=(2.*a2);
  a5=1.;
  a6=casadi_sq(a4);
  a7=casadi_sq(a0);
  a6=(a6+a7);
  a6=(2.*a6);
  a6=(a5-a6);
  a2=atan2(a2,a6);
  if (res[0]!=0) res[0][0]=a2;
  a2=(a3*a0);
  a6=(a4*a1);
  a2=(a2-a6);
  a2=(2.*a2);
  a6=-1.;
  a2=casadi_fmax(a2,a6);
  a2=casadi_fmin(a2,a5);
  a2=asin(a2);
  if (res[0]!=0) res[0][1]=a2;
  a4=(a4*a0);
  a3=(a3*a1);
  a4=(a4+a3);
  a4=(2.*a4);
  a0=casadi_sq(a0);
  a1=casadi_sq(a1);
  a0=(a0+a1);
  a0=(2.*a0);
  a5=(a5-a0);
  a4=atan2(a4,a5);
  if (res[0]!=0) res[0][2]=a4;
  return 0;
}

int quad_x450_camera_paper_kernel_attitude(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_attitude_unrolled(const casadi_real* x, casadi_real* euler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = euler;
  return casadi_f5(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_attitude_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_attitude_release(int mem) {
}

void quad_x450_camera_paper_kernel_attitude_incref(void) {
}

void quad_x450_camera_paper_kernel_attitude_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_attitude_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_kernel_attitude_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_attitude_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_attitude_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_attitude_name_out(casadi_int i) {
  switch (i) {
    case 0: return "euler";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_attitude_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_attitude_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_attitude_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_attitude_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_attitude_jvp:(x[25],dx[25])->(deuler[3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=1.;
  a01=arg[0]? arg[0][7] : 0;
  a02=casadi_sq(a01);
  a03=arg[0]? arg[0][8] : 0;
  a04=casadi_sq(a03);
  a02=(a02+a04);
  a02=(2.*a02);
  a02=(a00-a02);
  a04=arg[0]? arg[0][9] : 0;
  a05=(a03*a04);
  a06=arg[0]? arg[0][6] : 0;
  a07=(a06*a01);
  a05=(a05+a07);
  a05=(2.*a05);
  a07=casadi_sq(a05);
  a08=casadi_sq(a02);
  a07=(a07+a08);
  a02=(a02/a07);
  a08=arg[1]? arg[1][8] : 0;
  a09=(a04*a08);
  a10=arg[1]? arg[1][9] : 0;
  a11=(a03*a10);
  a09=(a09+a11);
  a11=arg[1]? arg[1][6] : 0;
  a12=(a01*a11);
  a13=arg[1]? arg[1][7] : 0;
  a14=(a06*a13);
  a12=(a12+a14);
  a09=(a09+a12);
  a09=(2.*a09);
  a02=(a02*a09);
  a05=(a05/a07);
  a07=(2.*a01);
  a07=(a07*a13);
  a09=(2.*a03);
  a09=(a09*a08);
  a07=(a07+a09);
  a07=(2.*a07);
  a05=(a05*a07);
  a02=(a02+a05);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a06*a03);
  a05=(a01*a04);
  a02=(a02-a05);
  a02=(2.*a02);
  a05=-1.;
  a07=casadi_fmax(a02,a05);
  a09=(a07<=a00);
  a12=(a00<=a07);
  a12=(a09+a12);
  a09=(a09/a12);
  a12=(a05<=a02);
  a02=(a02<=a05);
  a02=(a12+a02);
  a12=(a12/a02);
  a02=(a03*a11);
  a05=(a06*a08);
  a02=(a02+a05);
  a05=(a04*a13);
  a14=(a01*a10);
  a05=(a05+a14);
  a02=(a02-a05);
  a02=(2.*a02);
  a12=(a12*a02);
  a09=(a09*a12);
  a07=casadi_fmin(a07,a00);
  a07=casadi_sq(a07);
  a07=(a00-a07);
  a07=sqrt(a07);
  a09=(a09/a07);
  if (res[0]!=0) res[0][1]=a09;
  a09=casadi_sq(a03);
  a07=casadi_sq(a04);
  a09=(a09+a07);
  a09=(2.*a09);
  a00=(a00-a09);
  a09=(a01*a03);
  a07=(a06*a04);
  a09=(a09+a07);
  a09=(2.*a09);
  a07=casadi_sq(a09);
  a12=casadi_sq(a00);
  a07=(a07+a12);
  a00=(a00/a07);
  a13=(a03*a13);
  a01=(a01*a08);
  a13=(a13+a01);
  a11=(a04*a11);
  a06=(a06*a10);
  a11=(a11+a06);
  a13=(a13+a11);
  a13=(2.*a13);
  a00=(a00*a13);
  a09=(a09/a07);
  a03=(2.*a03);
  a03=(a03*a08);
  a04=(2.*a04);
  a04=(a04*a10);
  a03=(a03+a04);
  a03=(2.*a03);
  a09=(a09*a03);
  a00=(a00+a09);
  if (res[0]!=0) res[0][2]=a00;
  return 0;
}

int quad_x450_camera_paper_kernel_attitude_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_attitude_jvp_unrolled(const casadi_real* x, const casadi_real* dx, casadi_real* deuler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = dx;
  res[0] = deuler;
  return casadi_f6(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_attitude_jvp_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_attitude_jvp_release(int mem) {
}

void quad_x450_camera_paper_kernel_attitude_jvp_incref(void) {
}

void quad_x450_camera_paper_kernel_attitude_jvp_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_attitude_jvp_n_in(void) { return 2;}

casadi_int quad_x450_camera_paper_kernel_attitude_jvp_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_attitude_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_attitude_jvp_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "dx";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_attitude_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "deuler";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_attitude_jvp_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_attitude_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_attitude_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_attitude_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_ground:(x[25])->(x_ground[25]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  a1=arg[0]? arg[0][17] : 0;
  if (res[0]!=0) res[0][17]=a1;
  a1=arg[0]? arg[0][18] : 0;
  if (res[0]!=0) res[0][18]=a1;
  a1=arg[0]? arg[0][19] : 0;
  if (res[0]!=0) res[0][19]=a1;
  a1=arg[0]? arg[0][20] : 0;
  if (res[0]!=0) res[0][20]=a1;
  a1=arg[0]? arg[0][21] : 0;
  if (res[0]!=0) res[0][21]=a1;
  a1=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][22]=a1;
  a1=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][23]=a1;
  a1=arg[0]? arg[0][24] : 0;
  if (res[0]!=0) res[0][24]=a1;
  return 0;
}

int quad_x450_camera_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f7(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_ground_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_ground_release(int mem) {
}

void quad_x450_camera_paper_kernel_ground_incref(void) {
}

void quad_x450_camera_paper_kernel_ground_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_ground_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_kernel_ground_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_mixer:(p[35])->(A[4x4],B[4x4]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][11] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[0]? arg[0][7] : 0;
  a03=(a00*a02);
  a03=(-a03);
  if (res[0]!=0) res[0][2]=a03;
  a03=arg[0]? arg[0][23] : 0;
  a04=(-a03);
  if (res[0]!=0) res[0][3]=a04;
  if (res[0]!=0) res[0][4]=a00;
  a05=arg[0]? arg[0][12] : 0;
  a06=(a00*a05);
  if (res[0]!=0) res[0][5]=a06;
  a06=arg[0]? arg[0][8] : 0;
  a07=(a00*a06);
  a07=(-a07);
  if (res[0]!=0) res[0][6]=a07;
  if (res[0]!=0) res[0][7]=a04;
  if (res[0]!=0) res[0][8]=a00;
  a04=arg[0]? arg[0][13] : 0;
  a07=(a00*a04);
  if (res[0]!=0) res[0][9]=a07;
  a07=arg[0]? arg[0][9] : 0;
  a08=(a00*a07);
  a08=(-a08);
  if (res[0]!=0) res[0][10]=a08;
  if (res[0]!=0) res[0][11]=a03;
  if (res[0]!=0) res[0][12]=a00;
  a08=arg[0]? arg[0][14] : 0;
  a09=(a00*a08);
  if (res[0]!=0) res[0][13]=a09;
  a09=arg[0]? arg[0][10] : 0;
  a10=(a00*a09);
  a10=(-a10);
  if (res[0]!=0) res[0][14]=a10;
  if (res[0]!=0) res[0][15]=a03;
  a10=1.;
  if (res[1]!=0) res[1][0]=a10;
  if (res[1]!=0) res[1][1]=a01;
  a02=(-a02);
  if (res[1]!=0) res[1][2]=a02;
  a03=(a03/a00);
  a00=(-a03);
  if (res[1]!=0) res[1][3]=a00;
  if (res[1]!=0) res[1][4]=a10;
  if (res[1]!=0) res[1][5]=a05;
  a06=(-a06);
  if (res[1]!=0) res[1][6]=a06;
  if (res[1]!=0) res[1][7]=a00;
  if (res[1]!=0) res[1][8]=a10;
  if (res[1]!=0) res[1][9]=a04;
  a07=(-a07);
  if (res[1]!=0) res[1][10]=a07;
  if (res[1]!=0) res[1][11]=a03;
  if (res[1]!=0) res[1][12]=a10;
  if (res[1]!=0) res[1][13]=a08;
  a09=(-a09);
  if (res[1]!=0) res[1][14]=a09;
  if (res[1]!=0) res[1][15]=a03;
  return 0;
}

int quad_x450_camera_paper_kernel_mixer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_mixer_unrolled(const casadi_real* p, casadi_real* A, casadi_real* B, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = p;
  res[0] = A;
  res[1] = B;
  return casadi_f8(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_mixer_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_mixer_release(int mem) {
}

void quad_x450_camera_paper_kernel_mixer_incref(void) {
}

void quad_x450_camera_paper_kernel_mixer_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_mixer_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_kernel_mixer_n_out(void) { return 2;}

casadi_real quad_x450_camera_paper_kernel_mixer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_mixer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_mixer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "B";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_mixer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_mixer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s7;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_mixer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_mixer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_allocation:(wrench[4],p[35])->(F[4]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27;
  a00=arg[0]? arg[0][0] : 0;
  a01=1.;
  a02=arg[1]? arg[1][11] : 0;
  a03=casadi_sq(a02);
  a03=(a01+a03);
  a04=arg[1]? arg[1][7] : 0;
  a05=casadi_sq(a04);
  a03=(a03+a05);
  a05=arg[1]? arg[1][23] : 0;
  a06=arg[1]? arg[1][22] : 0;
  a05=(a05/a06);
  a06=casadi_sq(a05);
  a03=(a03+a06);
  a03=sqrt(a03);
  a06=(a00/a03);
  a02=(a02/a03);
  a07=arg[0]? arg[0][1] : 0;
  a08=(a02*a07);
  a06=(a06+a08);
  a04=(a04/a03);
  a08=arg[0]? arg[0][2] : 0;
  a09=(a04*a08);
  a06=(a06-a09);
  a09=(a05/a03);
  a10=arg[0]? arg[0][3] : 0;
  a11=(a09*a10);
  a06=(a06-a11);
  a11=(1./a03);
  a12=arg[1]? arg[1][14] : 0;
  a13=(a12*a02);
  a13=(a11+a13);
  a14=arg[1]? arg[1][10] : 0;
  a15=(a14*a04);
  a13=(a13+a15);
  a15=(a05*a09);
  a13=(a13-a15);
  a15=(a13/a03);
  a15=(a01-a15);
  a16=arg[1]? arg[1][12] : 0;
  a17=(a16*a02);
  a17=(a11+a17);
  a18=arg[1]? arg[1][8] : 0;
  a19=(a18*a04);
  a17=(a17+a19);
  a19=(a05*a09);
  a17=(a17+a19);
  a19=(a17/a03);
  a19=(a01-a19);
  a20=casadi_sq(a19);
  a21=(a17*a02);
  a16=(a16-a21);
  a21=casadi_sq(a16);
  a20=(a20+a21);
  a21=(a17*a04);
  a21=(a21-a18);
  a18=casadi_sq(a21);
  a20=(a20+a18);
  a18=(a17*a09);
  a18=(a18-a05);
  a22=casadi_sq(a18);
  a20=(a20+a22);
  a20=sqrt(a20);
  a19=(a19/a20);
  a22=(a15*a19);
  a23=(a13*a02);
  a12=(a12-a23);
  a16=(a16/a20);
  a23=(a12*a16);
  a22=(a22+a23);
  a23=(a13*a04);
  a23=(a23-a14);
  a21=(a21/a20);
  a14=(a23*a21);
  a22=(a22+a14);
  a14=(a13*a09);
  a14=(a05+a14);
  a18=(a18/a20);
  a24=(a14*a18);
  a22=(a22+a24);
  a24=(a22*a19);
  a15=(a15-a24);
  a24=arg[1]? arg[1][13] : 0;
  a25=(a24*a02);
  a11=(a11+a25);
  a25=arg[1]? arg[1][9] : 0;
  a26=(a25*a04);
  a11=(a11+a26);
  a26=(a05*a09);
  a11=(a11-a26);
  a26=(a11/a03);
  a01=(a01-a26);
  a26=(a01*a19);
  a02=(a11*a02);
  a24=(a24-a02);
  a02=(a24*a16);
  a26=(a26+a02);
  a04=(a11*a04);
  a04=(a04-a25);
  a25=(a04*a21);
  a26=(a26+a25);
  a09=(a11*a09);
  a05=(a05+a09);
  a09=(a05*a18);
  a26=(a26+a09);
  a09=(a26*a19);
  a01=(a01-a09);
  a09=casadi_sq(a01);
  a25=(a26*a16);
  a24=(a24-a25);
  a25=casadi_sq(a24);
  a09=(a09+a25);
  a25=(a26*a21);
  a04=(a04-a25);
  a25=casadi_sq(a04);
  a09=(a09+a25);
  a25=(a26*a18);
  a05=(a05-a25);
  a25=casadi_sq(a05);
  a09=(a09+a25);
  a09=sqrt(a09);
  a01=(a01/a09);
  a25=(a15*a01);
  a02=(a22*a16);
  a12=(a12-a02);
  a24=(a24/a09);
  a02=(a12*a24);
  a25=(a25+a02);
  a02=(a22*a21);
  a23=(a23-a02);
  a04=(a04/a09);
  a02=(a23*a04);
  a25=(a25+a02);
  a02=(a22*a18);
  a14=(a14-a02);
  a05=(a05/a09);
  a02=(a14*a05);
  a25=(a25+a02);
  a02=(a25*a01);
  a15=(a15-a02);
  a02=casadi_sq(a15);
  a27=(a25*a24);
  a12=(a12-a27);
  a27=casadi_sq(a12);
  a02=(a02+a27);
  a27=(a25*a04);
  a23=(a23-a27);
  a27=casadi_sq(a23);
  a02=(a02+a27);
  a27=(a25*a05);
  a14=(a14-a27);
  a27=casadi_sq(a14);
  a02=(a02+a27);
  a02=sqrt(a02);
  a15=(a15/a02);
  a15=(a15*a00);
  a12=(a12/a02);
  a12=(a12*a07);
  a15=(a15+a12);
  a23=(a23/a02);
  a23=(a23*a08);
  a15=(a15+a23);
  a14=(a14/a02);
  a14=(a14*a10);
  a15=(a15+a14);
  a15=(a15/a02);
  a13=(a13*a15);
  a06=(a06-a13);
  a01=(a01*a00);
  a24=(a24*a07);
  a01=(a01+a24);
  a04=(a04*a08);
  a01=(a01+a04);
  a05=(a05*a10);
  a01=(a01+a05);
  a25=(a25*a15);
  a01=(a01-a25);
  a01=(a01/a09);
  a11=(a11*a01);
  a06=(a06-a11);
  a19=(a19*a00);
  a16=(a16*a07);
  a19=(a19+a16);
  a21=(a21*a08);
  a19=(a19+a21);
  a18=(a18*a10);
  a19=(a19+a18);
  a22=(a22*a15);
  a19=(a19-a22);
  a26=(a26*a01);
  a19=(a19-a26);
  a19=(a19/a20);
  a17=(a17*a19);
  a06=(a06-a17);
  a06=(a06/a03);
  if (res[0]!=0) res[0][0]=a06;
  if (res[0]!=0) res[0][1]=a19;
  if (res[0]!=0) res[0][2]=a01;
  if (res[0]!=0) res[0][3]=a15;
  return 0;
}

int quad_x450_camera_paper_kernel_allocation(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_allocation_unrolled(const casadi_real* wrench, const casadi_real* p, casadi_real* F, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = wrench;
  arg[1] = p;
  res[0] = F;
  return casadi_f9(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_allocation_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_allocation_release(int mem) {
}

void quad_x450_camera_paper_kernel_allocation_incref(void) {
}

void quad_x450_camera_paper_kernel_allocation_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_allocation_n_in(void) { return 2;}

casadi_int quad_x450_camera_paper_kernel_allocation_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_allocation_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_allocation_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrench";
    case 1: return "p";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_allocation_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_allocation_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_allocation_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_allocation_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_allocation_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_hover_trim:(z,p[35])->(x[25],u[4]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24;
  a00=0.;
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a00;
  a01=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][2]=a01;
  if (res[0]!=0) res[0][3]=a00;
  if (res[0]!=0) res[0][4]=a00;
  if (res[0]!=0) res[0][5]=a00;
  a01=1.;
  if (res[0]!=0) res[0][6]=a01;
  if (res[0]!=0) res[0][7]=a00;
  if (res[0]!=0) res[0][8]=a00;
  if (res[0]!=0) res[0][9]=a00;
  if (res[0]!=0) res[0][10]=a00;
  if (res[0]!=0) res[0][11]=a00;
  if (res[0]!=0) res[0][12]=a00;
  a00=arg[1]? arg[1][22] : 0;
  a01=casadi_sq(a00);
  a02=arg[1]? arg[1][11] : 0;
  a02=(a00*a02);
  a03=casadi_sq(a02);
  a01=(a01+a03);
  a03=arg[1]? arg[1][7] : 0;
  a03=(a00*a03);
  a04=casadi_sq(a03);
  a01=(a01+a04);
  a04=arg[1]? arg[1][23] : 0;
  a05=casadi_sq(a04);
  a01=(a01+a05);
  a01=sqrt(a01);
  a05=(a00/a01);
  a06=arg[1]? arg[1][34] : 0;
  a07=arg[1]? arg[1][0] : 0;
  a06=(a06*a07);
  a07=(a05*a06);
  a08=(a00*a05);
  a09=arg[1]? arg[1][14] : 0;
  a09=(a00*a09);
  a02=(a02/a01);
  a10=(a09*a02);
  a08=(a08+a10);
  a10=arg[1]? arg[1][10] : 0;
  a10=(a00*a10);
  a03=(a03/a01);
  a11=(a10*a03);
  a08=(a08+a11);
  a11=(a04/a01);
  a12=(a04*a11);
  a08=(a08-a12);
  a12=(a08*a05);
  a12=(a00-a12);
  a13=(a00*a05);
  a14=arg[1]? arg[1][12] : 0;
  a14=(a00*a14);
  a15=(a14*a02);
  a13=(a13+a15);
  a15=arg[1]? arg[1][8] : 0;
  a15=(a00*a15);
  a16=(a15*a03);
  a13=(a13+a16);
  a16=(a04*a11);
  a13=(a13+a16);
  a16=(a13*a05);
  a16=(a00-a16);
  a17=casadi_sq(a16);
  a18=(a13*a02);
  a14=(a14-a18);
  a18=casadi_sq(a14);
  a17=(a17+a18);
  a18=(a13*a03);
  a18=(a18-a15);
  a15=casadi_sq(a18);
  a17=(a17+a15);
  a15=(a13*a11);
  a15=(a15-a04);
  a19=casadi_sq(a15);
  a17=(a17+a19);
  a17=sqrt(a17);
  a16=(a16/a17);
  a19=(a12*a16);
  a20=(a08*a02);
  a09=(a09-a20);
  a14=(a14/a17);
  a20=(a09*a14);
  a19=(a19+a20);
  a20=(a08*a03);
  a20=(a20-a10);
  a18=(a18/a17);
  a10=(a20*a18);
  a19=(a19+a10);
  a10=(a08*a11);
  a10=(a04+a10);
  a15=(a15/a17);
  a21=(a10*a15);
  a19=(a19+a21);
  a21=(a19*a16);
  a12=(a12-a21);
  a21=(a00*a05);
  a22=arg[1]? arg[1][13] : 0;
  a22=(a00*a22);
  a23=(a22*a02);
  a21=(a21+a23);
  a23=arg[1]? arg[1][9] : 0;
  a23=(a00*a23);
  a24=(a23*a03);
  a21=(a21+a24);
  a24=(a04*a11);
  a21=(a21-a24);
  a05=(a21*a05);
  a00=(a00-a05);
  a05=(a00*a16);
  a02=(a21*a02);
  a22=(a22-a02);
  a02=(a22*a14);
  a05=(a05+a02);
  a03=(a21*a03);
  a03=(a03-a23);
  a23=(a03*a18);
  a05=(a05+a23);
  a11=(a21*a11);
  a11=(a04+a11);
  a23=(a11*a15);
  a05=(a05+a23);
  a23=(a05*a16);
  a00=(a00-a23);
  a23=casadi_sq(a00);
  a02=(a05*a14);
  a22=(a22-a02);
  a02=casadi_sq(a22);
  a23=(a23+a02);
  a02=(a05*a18);
  a03=(a03-a02);
  a02=casadi_sq(a03);
  a23=(a23+a02);
  a02=(a05*a15);
  a11=(a11-a02);
  a02=casadi_sq(a11);
  a23=(a23+a02);
  a23=sqrt(a23);
  a00=(a00/a23);
  a02=(a12*a00);
  a14=(a19*a14);
  a09=(a09-a14);
  a22=(a22/a23);
  a14=(a09*a22);
  a02=(a02+a14);
  a18=(a19*a18);
  a20=(a20-a18);
  a03=(a03/a23);
  a18=(a20*a03);
  a02=(a02+a18);
  a15=(a19*a15);
  a10=(a10-a15);
  a11=(a11/a23);
  a15=(a10*a11);
  a02=(a02+a15);
  a15=(a02*a00);
  a12=(a12-a15);
  a15=casadi_sq(a12);
  a22=(a02*a22);
  a09=(a09-a22);
  a09=casadi_sq(a09);
  a15=(a15+a09);
  a03=(a02*a03);
  a20=(a20-a03);
  a20=casadi_sq(a20);
  a15=(a15+a20);
  a11=(a02*a11);
  a10=(a10-a11);
  a10=casadi_sq(a10);
  a15=(a15+a10);
  a15=sqrt(a15);
  a12=(a12/a15);
  a12=(a12*a06);
  a12=(a12/a15);
  a08=(a08*a12);
  a07=(a07-a08);
  a00=(a00*a06);
  a02=(a02*a12);
  a00=(a00-a02);
  a00=(a00/a23);
  a21=(a21*a00);
  a07=(a07-a21);
  a16=(a16*a06);
  a19=(a19*a12);
  a16=(a16-a19);
  a05=(a05*a00);
  a16=(a16-a05);
  a16=(a16/a17);
  a13=(a13*a16);
  a07=(a07-a13);
  a07=(a07/a01);
  a01=sqrt(a07);
  if (res[0]!=0) res[0][13]=a01;
  a13=sqrt(a16);
  if (res[0]!=0) res[0][14]=a13;
  a17=sqrt(a00);
  if (res[0]!=0) res[0][15]=a17;
  a05=sqrt(a12);
  if (res[0]!=0) res[0][16]=a05;
  a19=arg[1]? arg[1][28] : 0;
  a06=(a01/a19);
  a21=arg[1]? arg[1][29] : 0;
  a23=(a04*a01);
  a23=(a21+a23);
  a02=arg[1]? arg[1][30] : 0;
  a08=arg[1]? arg[1][31] : 0;
  a08=casadi_sq(a08);
  a07=(a08+a07);
  a07=sqrt(a07);
  a15=(a02/a07);
  a23=(a23+a15);
  a06=(a06*a23);
  if (res[0]!=0) res[0][17]=a06;
  a06=(a13/a19);
  a23=(a04*a13);
  a23=(a21+a23);
  a16=(a08+a16);
  a16=sqrt(a16);
  a15=(a02/a16);
  a23=(a23+a15);
  a06=(a06*a23);
  if (res[0]!=0) res[0][18]=a06;
  a06=(a17/a19);
  a23=(a04*a17);
  a23=(a21+a23);
  a00=(a08+a00);
  a00=sqrt(a00);
  a15=(a02/a00);
  a23=(a23+a15);
  a06=(a06*a23);
  if (res[0]!=0) res[0][19]=a06;
  a06=(a05/a19);
  a23=(a04*a05);
  a23=(a21+a23);
  a08=(a08+a12);
  a08=sqrt(a08);
  a12=(a02/a08);
  a23=(a23+a12);
  a06=(a06*a23);
  if (res[0]!=0) res[0][20]=a06;
  a06=arg[1]? arg[1][27] : 0;
  a23=arg[1]? arg[1][25] : 0;
  a21=(a23*a21);
  a21=(a21/a19);
  a12=(a06+a21);
  a15=(a23*a04);
  a15=(a15*a01);
  a15=(a15/a19);
  a12=(a12+a15);
  a15=(a02*a23);
  a15=(a15/a19);
  a15=(a15/a07);
  a12=(a12+a15);
  a15=(a01*a12);
  if (res[0]!=0) res[0][21]=a15;
  a15=(a06+a21);
  a07=(a23*a04);
  a07=(a07*a13);
  a07=(a07/a19);
  a15=(a15+a07);
  a07=(a02*a23);
  a07=(a07/a19);
  a07=(a07/a16);
  a15=(a15+a07);
  a07=(a13*a15);
  if (res[0]!=0) res[0][22]=a07;
  a07=(a06+a21);
  a16=(a23*a04);
  a16=(a16*a17);
  a16=(a16/a19);
  a07=(a07+a16);
  a16=(a02*a23);
  a16=(a16/a19);
  a16=(a16/a00);
  a07=(a07+a16);
  a16=(a17*a07);
  if (res[0]!=0) res[0][23]=a16;
  a06=(a06+a21);
  a04=(a23*a04);
  a04=(a04*a05);
  a04=(a04/a19);
  a06=(a06+a04);
  a02=(a02*a23);
  a02=(a02/a19);
  a02=(a02/a08);
  a06=(a06+a02);
  a02=(a05*a06);
  if (res[0]!=0) res[0][24]=a02;
  a02=arg[1]? arg[1][32] : 0;
  a01=(a01/a02);
  a01=(a01*a12);
  if (res[1]!=0) res[1][0]=a01;
  a13=(a13/a02);
  a13=(a13*a15);
  if (res[1]!=0) res[1][1]=a13;
  a17=(a17/a02);
  a17=(a17*a07);
  if (res[1]!=0) res[1][2]=a17;
  a05=(a05/a02);
  a05=(a05*a06);
  if (res[1]!=0) res[1][3]=a05;
  return 0;
}

int quad_x450_camera_paper_kernel_hover_trim(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_hover_trim_unrolled(const casadi_real* z, const casadi_real* p, casadi_real* x, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = z;
  arg[1] = p;
  res[0] = x;
  res[1] = u;
  return casadi_f10(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_hover_trim_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_hover_trim_release(int mem) {
}

void quad_x450_camera_paper_kernel_hover_trim_incref(void) {
}

void quad_x450_camera_paper_kernel_hover_trim_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_hover_trim_n_in(void) { return 2;}

casadi_int quad_x450_camera_paper_kernel_hover_trim_n_out(void) { return 2;}

casadi_real quad_x450_camera_paper_kernel_hover_trim_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_hover_trim_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "p";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_hover_trim_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_hover_trim_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_hover_trim_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_hover_trim_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_hover_trim_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_thrust_to_command:(F[4],p[35])->(u[4]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[0]? arg[0][0] : 0;
  a01=0.;
  a00=casadi_fmax(a00,a01);
  a02=sqrt(a00);
  a03=arg[1]? arg[1][22] : 0;
  a04=sqrt(a03);
  a05=(a02/a04);
  a06=arg[1]? arg[1][32] : 0;
  a05=(a05/a06);
  a07=arg[1]? arg[1][27] : 0;
  a08=arg[1]? arg[1][25] : 0;
  a09=arg[1]? arg[1][29] : 0;
  a10=(a08*a09);
  a11=arg[1]? arg[1][28] : 0;
  a10=(a10/a11);
  a10=(a07+a10);
  a12=arg[1]? arg[1][23] : 0;
  a13=(a08*a12);
  a13=(a13*a02);
  a13=(a13/a04);
  a13=(a13/a11);
  a10=(a10+a13);
  a13=arg[1]? arg[1][30] : 0;
  a04=(a13*a08);
  a04=(a04/a11);
  a02=arg[1]? arg[1][31] : 0;
  a14=casadi_sq(a02);
  a00=(a00/a03);
  a14=(a14+a00);
  a14=sqrt(a14);
  a04=(a04/a14);
  a10=(a10+a04);
  a05=(a05*a10);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][1] : 0;
  a05=casadi_fmax(a05,a01);
  a10=sqrt(a05);
  a04=sqrt(a03);
  a14=(a10/a04);
  a14=(a14/a06);
  a00=(a08*a09);
  a00=(a00/a11);
  a00=(a07+a00);
  a15=(a08*a12);
  a15=(a15*a10);
  a15=(a15/a04);
  a15=(a15/a11);
  a00=(a00+a15);
  a15=(a13*a08);
  a15=(a15/a11);
  a04=casadi_sq(a02);
  a05=(a05/a03);
  a04=(a04+a05);
  a04=sqrt(a04);
  a15=(a15/a04);
  a00=(a00+a15);
  a14=(a14*a00);
  if (res[0]!=0) res[0][1]=a14;
  a14=arg[0]? arg[0][2] : 0;
  a14=casadi_fmax(a14,a01);
  a00=sqrt(a14);
  a15=sqrt(a03);
  a04=(a00/a15);
  a04=(a04/a06);
  a05=(a08*a09);
  a05=(a05/a11);
  a05=(a07+a05);
  a10=(a08*a12);
  a10=(a10*a00);
  a10=(a10/a15);
  a10=(a10/a11);
  a05=(a05+a10);
  a10=(a13*a08);
  a10=(a10/a11);
  a15=casadi_sq(a02);
  a14=(a14/a03);
  a15=(a15+a14);
  a15=sqrt(a15);
  a10=(a10/a15);
  a05=(a05+a10);
  a04=(a04*a05);
  if (res[0]!=0) res[0][2]=a04;
  a04=arg[0]? arg[0][3] : 0;
  a04=casadi_fmax(a04,a01);
  a01=sqrt(a04);
  a05=sqrt(a03);
  a10=(a01/a05);
  a10=(a10/a06);
  a09=(a08*a09);
  a09=(a09/a11);
  a07=(a07+a09);
  a12=(a08*a12);
  a12=(a12*a01);
  a12=(a12/a05);
  a12=(a12/a11);
  a07=(a07+a12);
  a13=(a13*a08);
  a13=(a13/a11);
  a02=casadi_sq(a02);
  a04=(a04/a03);
  a02=(a02+a04);
  a02=sqrt(a02);
  a13=(a13/a02);
  a07=(a07+a13);
  a10=(a10*a07);
  if (res[0]!=0) res[0][3]=a10;
  return 0;
}

int quad_x450_camera_paper_kernel_thrust_to_command(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_thrust_to_command_unrolled(const casadi_real* F, const casadi_real* p, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = F;
  arg[1] = p;
  res[0] = u;
  return casadi_f11(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_thrust_to_command_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_thrust_to_command_release(int mem) {
}

void quad_x450_camera_paper_kernel_thrust_to_command_incref(void) {
}

void quad_x450_camera_paper_kernel_thrust_to_command_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_thrust_to_command_n_in(void) { return 2;}

casadi_int quad_x450_camera_paper_kernel_thrust_to_command_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_thrust_to_command_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_thrust_to_command_name_in(casadi_int i) {
  switch (i) {
    case 0: return "F";
    case 1: return "p";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_thrust_to_command_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_thrust_to_command_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_thrust_to_command_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_thrust_to_command_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_thrust_to_command_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_actuators:(omega[4],i[4],U[4],u[4],air[12],height[4],air_c[3],battery[0],p[35])->(force[12],drag[4],shaft[4],di_dt[4],dU_dt[4],body_force[3],battery_rate[0]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=0.;
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a00;
  a01=arg[8]? arg[8][22] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=casadi_sq(a02);
  a04=(a01*a03);
  if (res[0]!=0) res[0][2]=a04;
  if (res[0]!=0) res[0][3]=a00;
  if (res[0]!=0) res[0][4]=a00;
  a04=arg[0]? arg[0][1] : 0;
  a05=casadi_sq(a04);
  a06=(a01*a05);
  if (res[0]!=0) res[0][5]=a06;
  if (res[0]!=0) res[0][6]=a00;
  if (res[0]!=0) res[0][7]=a00;
  a06=arg[0]? arg[0][2] : 0;
  a07=casadi_sq(a06);
  a08=(a01*a07);
  if (res[0]!=0) res[0][8]=a08;
  if (res[0]!=0) res[0][9]=a00;
  if (res[0]!=0) res[0][10]=a00;
  a08=arg[0]? arg[0][3] : 0;
  a09=casadi_sq(a08);
  a01=(a01*a09);
  if (res[0]!=0) res[0][11]=a01;
  a01=arg[8]? arg[8][23] : 0;
  a10=(a01*a03);
  if (res[1]!=0) res[1][0]=a10;
  a10=(a01*a05);
  if (res[1]!=0) res[1][1]=a10;
  a10=(a01*a07);
  if (res[1]!=0) res[1][2]=a10;
  a01=(a01*a09);
  if (res[1]!=0) res[1][3]=a01;
  a01=arg[1]? arg[1][0] : 0;
  a10=arg[8]? arg[8][28] : 0;
  a11=(a01*a10);
  a12=arg[8]? arg[8][29] : 0;
  a13=(a12*a02);
  a11=(a11-a13);
  a13=arg[8]? arg[8][30] : 0;
  a14=(a13*a02);
  a15=arg[8]? arg[8][31] : 0;
  a15=casadi_sq(a15);
  a03=(a15+a03);
  a03=sqrt(a03);
  a14=(a14/a03);
  a11=(a11-a14);
  if (res[2]!=0) res[2][0]=a11;
  a11=arg[1]? arg[1][1] : 0;
  a14=(a11*a10);
  a03=(a12*a04);
  a14=(a14-a03);
  a03=(a13*a04);
  a05=(a15+a05);
  a05=sqrt(a05);
  a03=(a03/a05);
  a14=(a14-a03);
  if (res[2]!=0) res[2][1]=a14;
  a14=arg[1]? arg[1][2] : 0;
  a03=(a14*a10);
  a05=(a12*a06);
  a03=(a03-a05);
  a05=(a13*a06);
  a07=(a15+a07);
  a07=sqrt(a07);
  a05=(a05/a07);
  a03=(a03-a05);
  if (res[2]!=0) res[2][2]=a03;
  a03=arg[1]? arg[1][3] : 0;
  a10=(a03*a10);
  a12=(a12*a08);
  a10=(a10-a12);
  a13=(a13*a08);
  a15=(a15+a09);
  a15=sqrt(a15);
  a13=(a13/a15);
  a10=(a10-a13);
  if (res[2]!=0) res[2][3]=a10;
  a10=arg[2]? arg[2][0] : 0;
  a13=arg[8]? arg[8][25] : 0;
  a01=(a13*a01);
  a01=(a10-a01);
  a15=arg[8]? arg[8][27] : 0;
  a02=(a15*a02);
  a01=(a01-a02);
  a02=arg[8]? arg[8][26] : 0;
  a01=(a01/a02);
  if (res[3]!=0) res[3][0]=a01;
  a01=arg[2]? arg[2][1] : 0;
  a11=(a13*a11);
  a11=(a01-a11);
  a04=(a15*a04);
  a11=(a11-a04);
  a11=(a11/a02);
  if (res[3]!=0) res[3][1]=a11;
  a11=arg[2]? arg[2][2] : 0;
  a14=(a13*a14);
  a14=(a11-a14);
  a06=(a15*a06);
  a14=(a14-a06);
  a14=(a14/a02);
  if (res[3]!=0) res[3][2]=a14;
  a14=arg[2]? arg[2][3] : 0;
  a13=(a13*a03);
  a13=(a14-a13);
  a15=(a15*a08);
  a13=(a13-a15);
  a13=(a13/a02);
  if (res[3]!=0) res[3][3]=a13;
  a13=arg[8]? arg[8][32] : 0;
  a02=arg[3]? arg[3][0] : 0;
  a02=(a13*a02);
  a02=(a02-a10);
  a10=arg[8]? arg[8][33] : 0;
  a02=(a02/a10);
  if (res[4]!=0) res[4][0]=a02;
  a02=arg[3]? arg[3][1] : 0;
  a02=(a13*a02);
  a02=(a02-a01);
  a02=(a02/a10);
  if (res[4]!=0) res[4][1]=a02;
  a02=arg[3]? arg[3][2] : 0;
  a02=(a13*a02);
  a02=(a02-a11);
  a02=(a02/a10);
  if (res[4]!=0) res[4][2]=a02;
  a02=arg[3]? arg[3][3] : 0;
  a13=(a13*a02);
  a13=(a13-a14);
  a13=(a13/a10);
  if (res[4]!=0) res[4][3]=a13;
  if (res[5]!=0) res[5][0]=a00;
  if (res[5]!=0) res[5][1]=a00;
  if (res[5]!=0) res[5][2]=a00;
  return 0;
}

int quad_x450_camera_paper_kernel_actuators(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_actuators_unrolled(const casadi_real* omega, const casadi_real* i, const casadi_real* U, const casadi_real* u, const casadi_real* air, const casadi_real* height, const casadi_real* air_c, const casadi_real* battery, const casadi_real* p, casadi_real* force, casadi_real* drag, casadi_real* shaft, casadi_real* di_dt, casadi_real* dU_dt, casadi_real* body_force, casadi_real* battery_rate, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = omega;
  arg[1] = i;
  arg[2] = U;
  arg[3] = u;
  arg[4] = air;
  arg[5] = height;
  arg[6] = air_c;
  arg[7] = battery;
  arg[8] = p;
  res[0] = force;
  res[1] = drag;
  res[2] = shaft;
  res[3] = di_dt;
  res[4] = dU_dt;
  res[5] = body_force;
  res[6] = battery_rate;
  return casadi_f12(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_actuators_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_actuators_release(int mem) {
}

void quad_x450_camera_paper_kernel_actuators_incref(void) {
}

void quad_x450_camera_paper_kernel_actuators_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_actuators_n_in(void) { return 9;}

casadi_int quad_x450_camera_paper_kernel_actuators_n_out(void) { return 7;}

casadi_real quad_x450_camera_paper_kernel_actuators_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_actuators_name_in(casadi_int i) {
  switch (i) {
    case 0: return "omega";
    case 1: return "i";
    case 2: return "U";
    case 3: return "u";
    case 4: return "air";
    case 5: return "height";
    case 6: return "air_c";
    case 7: return "battery";
    case 8: return "p";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_actuators_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force";
    case 1: return "drag";
    case 2: return "shaft";
    case 3: return "di_dt";
    case 4: return "dU_dt";
    case 5: return "body_force";
    case 6: return "battery_rate";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_actuators_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s9;
    case 5: return casadi_s1;
    case 6: return casadi_s2;
    case 7: return casadi_s10;
    case 8: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_actuators_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s2;
    case 6: return casadi_s10;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_actuators_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_actuators_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_kernel_dynamics_setup:(i0[35])->(o0[14]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][34] : 0;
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
  a03=arg[0]? arg[0][31] : 0;
  a03=casadi_sq(a03);
  if (res[0]!=0) res[0][8]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][9]=a01;
  a08=(1./a08);
  if (res[0]!=0) res[0][10]=a08;
  a08=arg[0]? arg[0][24] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][11]=a08;
  a08=arg[0]? arg[0][26] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][12]=a08;
  a08=arg[0]? arg[0][33] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][13]=a08;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f13(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_kernel_dynamics_setup_release(int mem) {
}

void quad_x450_camera_paper_kernel_dynamics_setup_incref(void) {
}

void quad_x450_camera_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int quad_x450_camera_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    default: return 0;
  }
}

int quad_x450_camera_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


