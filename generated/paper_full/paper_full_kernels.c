/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) paper_full_casadi_ ## ID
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
void paper_full_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int paper_full_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int paper_full_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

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
static const casadi_int casadi_s11[3] = {29, 1, 1};

/* paper_full_kernel_dynamics:(i0[25],i1[4],i2[3],i3[35],i4[5])->(o0[25]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[3]? arg[3][20] : 0;
  a01=arg[0]? arg[0][10] : 0;
  a02=(a00*a01);
  a03=arg[3]? arg[3][19] : 0;
  a04=arg[0]? arg[0][11] : 0;
  a05=(a03*a04);
  a02=(a02-a05);
  a05=(a02*a04);
  a06=arg[3]? arg[3][2] : 0;
  a07=arg[3]? arg[3][0] : 0;
  a08=arg[3]? arg[3][21] : 0;
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a11=(a09+a10);
  a11=(a07*a11);
  a06=(a06-a11);
  a11=arg[3]? arg[3][1] : 0;
  a12=casadi_sq(a00);
  a09=(a09+a12);
  a09=(a07*a09);
  a11=(a11-a09);
  a09=(a06*a11);
  a13=arg[3]? arg[3][4] : 0;
  a14=(a03*a07);
  a15=(a14*a00);
  a13=(a13+a15);
  a15=casadi_sq(a13);
  a09=(a09-a15);
  a15=arg[0]? arg[0][13] : 0;
  a16=casadi_sq(a15);
  a17=arg[3]? arg[3][23] : 0;
  a18=(a16*a17);
  a19=arg[0]? arg[0][15] : 0;
  a20=casadi_sq(a19);
  a21=(a20*a17);
  a22=(a18+a21);
  a23=arg[0]? arg[0][14] : 0;
  a24=casadi_sq(a23);
  a25=(a24*a17);
  a22=(a22-a25);
  a26=arg[0]? arg[0][16] : 0;
  a27=casadi_sq(a26);
  a17=(a27*a17);
  a22=(a22-a17);
  a28=arg[3]? arg[3][5] : 0;
  a14=(a14*a08);
  a28=(a28+a14);
  a14=arg[0]? arg[0][12] : 0;
  a29=(a28*a14);
  a30=(a11*a01);
  a29=(a29+a30);
  a30=(a13*a04);
  a29=(a29+a30);
  a30=(a29*a04);
  a22=(a22+a30);
  a30=(a06*a04);
  a31=arg[3]? arg[3][6] : 0;
  a32=(a00*a08);
  a32=(a32*a07);
  a31=(a31+a32);
  a32=(a31*a14);
  a30=(a30+a32);
  a32=(a13*a01);
  a30=(a30+a32);
  a32=(a30*a01);
  a22=(a22-a32);
  a32=(a09*a22);
  a33=arg[3]? arg[3][29] : 0;
  a34=(a33*a15);
  a18=(a18+a34);
  a34=arg[0]? arg[0][17] : 0;
  a35=arg[3]? arg[3][28] : 0;
  a36=(a34*a35);
  a18=(a18-a36);
  a36=arg[3]? arg[3][30] : 0;
  a37=(a36*a15);
  a38=arg[3]? arg[3][31] : 0;
  a38=casadi_sq(a38);
  a39=(a38+a16);
  a39=sqrt(a39);
  a37=(a37/a39);
  a18=(a18+a37);
  a37=(a09*a18);
  a39=(a33*a19);
  a21=(a21+a39);
  a39=arg[0]? arg[0][19] : 0;
  a40=(a39*a35);
  a21=(a21-a40);
  a40=(a36*a19);
  a41=(a38+a20);
  a41=sqrt(a41);
  a40=(a40/a41);
  a21=(a21+a40);
  a40=(a09*a21);
  a37=(a37+a40);
  a32=(a32-a37);
  a37=(a33*a23);
  a25=(a25+a37);
  a37=arg[0]? arg[0][18] : 0;
  a40=(a37*a35);
  a25=(a25-a40);
  a40=(a36*a23);
  a41=(a24+a38);
  a41=sqrt(a41);
  a40=(a40/a41);
  a25=(a25+a40);
  a40=(a09*a25);
  a32=(a32+a40);
  a33=(a33*a26);
  a17=(a17+a33);
  a33=arg[0]? arg[0][20] : 0;
  a35=(a33*a35);
  a17=(a17-a35);
  a36=(a36*a26);
  a38=(a38+a27);
  a38=sqrt(a38);
  a36=(a36/a38);
  a17=(a17+a36);
  a09=(a09*a17);
  a32=(a32+a09);
  a09=(a31*a11);
  a36=(a28*a13);
  a09=(a09-a36);
  a36=(a28*a01);
  a38=(a31*a04);
  a36=(a36+a38);
  a38=arg[3]? arg[3][3] : 0;
  a10=(a10+a12);
  a10=(a07*a10);
  a38=(a38-a10);
  a10=(a38*a14);
  a36=(a36+a10);
  a10=4.;
  a12=arg[3]? arg[3][24] : 0;
  a10=(a10*a12);
  a10=(a10*a14);
  a36=(a36+a10);
  a10=(a36*a01);
  a35=(a12*a01);
  a40=(a35*a23);
  a10=(a10+a40);
  a40=(a35*a26);
  a10=(a10+a40);
  a29=(a29*a14);
  a10=(a10-a29);
  a29=(a35*a15);
  a10=(a10-a29);
  a35=(a35*a19);
  a10=(a10-a35);
  a35=arg[3]? arg[3][22] : 0;
  a29=(a16*a35);
  a40=arg[3]? arg[3][7] : 0;
  a40=(a03-a40);
  a40=(a29*a40);
  a10=(a10+a40);
  a40=(a24*a35);
  a41=arg[3]? arg[3][8] : 0;
  a41=(a03-a41);
  a41=(a40*a41);
  a10=(a10+a41);
  a41=(a20*a35);
  a42=arg[3]? arg[3][9] : 0;
  a42=(a03-a42);
  a42=(a41*a42);
  a10=(a10+a42);
  a42=(a27*a35);
  a43=arg[3]? arg[3][10] : 0;
  a43=(a03-a43);
  a43=(a42*a43);
  a10=(a10+a43);
  a43=(a09*a10);
  a32=(a32-a43);
  a43=(a31*a13);
  a44=(a28*a06);
  a43=(a43-a44);
  a30=(a30*a14);
  a44=(a12*a04);
  a45=(a44*a15);
  a30=(a30+a45);
  a45=(a44*a19);
  a30=(a30+a45);
  a36=(a36*a04);
  a30=(a30-a36);
  a36=(a44*a23);
  a30=(a30-a36);
  a44=(a44*a26);
  a30=(a30-a44);
  a44=arg[3]? arg[3][11] : 0;
  a44=(a44-a00);
  a44=(a29*a44);
  a30=(a30+a44);
  a44=arg[3]? arg[3][12] : 0;
  a44=(a44-a00);
  a44=(a40*a44);
  a30=(a30+a44);
  a44=arg[3]? arg[3][13] : 0;
  a44=(a44-a00);
  a44=(a41*a44);
  a30=(a30+a44);
  a44=arg[3]? arg[3][14] : 0;
  a44=(a44-a00);
  a44=(a42*a44);
  a30=(a30+a44);
  a44=(a43*a30);
  a32=(a32+a44);
  a44=arg[4]? arg[4][0] : 0;
  a32=(a32*a44);
  a36=(a32*a00);
  a05=(a05-a36);
  a36=(a03*a14);
  a45=(a08*a01);
  a36=(a36-a45);
  a45=(a36*a14);
  a05=(a05-a45);
  a45=(a18*a09);
  a46=(a25*a09);
  a47=(a17*a09);
  a46=(a46+a47);
  a45=(a45-a46);
  a46=(a21*a09);
  a45=(a45+a46);
  a09=(a22*a09);
  a45=(a45-a09);
  a09=(a28*a31);
  a13=(a13*a38);
  a09=(a09-a13);
  a13=(a30*a09);
  a45=(a45+a13);
  a11=(a11*a38);
  a28=casadi_sq(a28);
  a11=(a11-a28);
  a11=(a10*a11);
  a45=(a45+a11);
  a11=(a45*a44);
  a11=(a11*a08);
  a05=(a05+a11);
  a11=arg[0]? arg[0][8] : 0;
  a28=casadi_sq(a11);
  a28=(2.*a28);
  a13=-1.;
  a46=arg[0]? arg[0][9] : 0;
  a47=casadi_sq(a46);
  a47=(2.*a47);
  a13=(a13+a47);
  a47=(a28+a13);
  a47=(a05*a47);
  a48=arg[0]? arg[0][6] : 0;
  a49=(2.*a48);
  a50=(a49*a11);
  a51=arg[0]? arg[0][7] : 0;
  a52=(2.*a51);
  a53=(a52*a46);
  a53=(a50+a53);
  a36=(a36*a01);
  a54=(a08*a04);
  a55=(a00*a14);
  a54=(a54-a55);
  a55=(a54*a04);
  a36=(a36-a55);
  a45=(a45*a44);
  a55=(a45*a03);
  a36=(a36-a55);
  a55=(a25*a43);
  a56=(a17*a43);
  a55=(a55+a56);
  a56=(a18*a43);
  a55=(a55-a56);
  a56=(a21*a43);
  a55=(a55-a56);
  a22=(a22*a43);
  a55=(a55+a22);
  a10=(a10*a09);
  a55=(a55+a10);
  a06=(a06*a38);
  a31=casadi_sq(a31);
  a06=(a06-a31);
  a30=(a30*a06);
  a55=(a55+a30);
  a30=(a55*a44);
  a30=(a30*a00);
  a36=(a36+a30);
  a30=(a53*a36);
  a47=(a47-a30);
  a54=(a54*a14);
  a03=(a32*a03);
  a54=(a54+a03);
  a02=(a02*a01);
  a54=(a54-a02);
  a55=(a55*a44);
  a08=(a55*a08);
  a54=(a54-a08);
  a08=(2.*a51);
  a08=(a08*a11);
  a44=(a49*a46);
  a08=(a08-a44);
  a08=(a54*a08);
  a47=(a47-a08);
  a53=(a53*a35);
  a24=(a24*a53);
  a27=(a27*a53);
  a24=(a24+a27);
  a16=(a16*a53);
  a24=(a24+a16);
  a20=(a20*a53);
  a24=(a24+a20);
  a20=arg[4]? arg[4][1] : 0;
  a24=(a24*a20);
  a47=(a47+a24);
  if (res[0]!=0) res[0][3]=a47;
  a47=casadi_sq(a51);
  a47=(2.*a47);
  a13=(a13+a47);
  a13=(a54*a13);
  a24=(2.*a11);
  a24=(a24*a46);
  a49=(a49*a51);
  a53=(a24-a49);
  a16=(a36*a53);
  a52=(a52*a11);
  a44=(a44+a52);
  a44=(a05*a44);
  a16=(a16+a44);
  a13=(a13-a16);
  a16=(a29*a53);
  a44=(a40*a53);
  a16=(a16+a44);
  a44=(a41*a53);
  a16=(a16+a44);
  a53=(a42*a53);
  a16=(a16+a53);
  a16=(a16*a20);
  a13=(a13+a16);
  if (res[0]!=0) res[0][4]=a13;
  a13=1.;
  a13=(a13-a28);
  a13=(a13-a47);
  a29=(a29*a13);
  a40=(a40*a13);
  a29=(a29+a40);
  a41=(a41*a13);
  a29=(a29+a41);
  a42=(a42*a13);
  a29=(a29+a42);
  a42=arg[3]? arg[3][34] : 0;
  a42=(a42*a07);
  a29=(a29-a42);
  a29=(a29*a20);
  a36=(a36*a13);
  a49=(a49+a24);
  a54=(a54*a49);
  a36=(a36+a54);
  a54=(2.*a51);
  a54=(a54*a46);
  a54=(a54-a50);
  a05=(a05*a54);
  a36=(a36+a05);
  a29=(a29-a36);
  if (res[0]!=0) res[0][5]=a29;
  a29=5.0000000000000000e-01;
  a01=(a29*a01);
  a36=(a01*a51);
  a05=(a29*a11);
  a54=(a05*a04);
  a36=(a36+a54);
  a54=(a29*a46);
  a50=(a54*a14);
  a36=(a36+a50);
  a36=(-a36);
  if (res[0]!=0) res[0][6]=a36;
  a36=(a01*a48);
  a05=(a05*a14);
  a36=(a36+a05);
  a54=(a54*a04);
  a36=(a36-a54);
  if (res[0]!=0) res[0][7]=a36;
  a46=(a01*a46);
  a48=(a29*a48);
  a36=(a48*a04);
  a46=(a46+a36);
  a29=(a29*a51);
  a51=(a29*a14);
  a46=(a46-a51);
  if (res[0]!=0) res[0][8]=a46;
  a48=(a48*a14);
  a29=(a29*a04);
  a48=(a48+a29);
  a01=(a01*a11);
  a48=(a48-a01);
  if (res[0]!=0) res[0][9]=a48;
  if (res[0]!=0) res[0][10]=a55;
  if (res[0]!=0) res[0][11]=a45;
  if (res[0]!=0) res[0][12]=a32;
  a32=(a32*a12);
  a18=(a32-a18);
  a12=arg[4]? arg[4][2] : 0;
  a18=(a18*a12);
  if (res[0]!=0) res[0][13]=a18;
  a25=(a25+a32);
  a25=(a25*a12);
  a25=(-a25);
  if (res[0]!=0) res[0][14]=a25;
  a21=(a32-a21);
  a21=(a21*a12);
  if (res[0]!=0) res[0][15]=a21;
  a17=(a17+a32);
  a17=(a17*a12);
  a17=(-a17);
  if (res[0]!=0) res[0][16]=a17;
  a17=arg[0]? arg[0][21] : 0;
  a12=arg[3]? arg[3][25] : 0;
  a34=(a12*a34);
  a34=(a17-a34);
  a32=arg[3]? arg[3][27] : 0;
  a15=(a32*a15);
  a34=(a34-a15);
  a15=arg[4]? arg[4][3] : 0;
  a34=(a34*a15);
  if (res[0]!=0) res[0][17]=a34;
  a34=arg[0]? arg[0][22] : 0;
  a37=(a12*a37);
  a37=(a34-a37);
  a23=(a32*a23);
  a37=(a37-a23);
  a37=(a37*a15);
  if (res[0]!=0) res[0][18]=a37;
  a37=arg[0]? arg[0][23] : 0;
  a39=(a12*a39);
  a39=(a37-a39);
  a19=(a32*a19);
  a39=(a39-a19);
  a39=(a39*a15);
  if (res[0]!=0) res[0][19]=a39;
  a39=arg[0]? arg[0][24] : 0;
  a12=(a12*a33);
  a12=(a39-a12);
  a32=(a32*a26);
  a12=(a12-a32);
  a12=(a12*a15);
  if (res[0]!=0) res[0][20]=a12;
  a12=arg[3]? arg[3][32] : 0;
  a15=arg[1]? arg[1][0] : 0;
  a15=(a12*a15);
  a15=(a15-a17);
  a17=arg[4]? arg[4][4] : 0;
  a15=(a15*a17);
  if (res[0]!=0) res[0][21]=a15;
  a15=arg[1]? arg[1][1] : 0;
  a15=(a12*a15);
  a15=(a15-a34);
  a15=(a15*a17);
  if (res[0]!=0) res[0][22]=a15;
  a15=arg[1]? arg[1][2] : 0;
  a15=(a12*a15);
  a15=(a15-a37);
  a15=(a15*a17);
  if (res[0]!=0) res[0][23]=a15;
  a15=arg[1]? arg[1][3] : 0;
  a12=(a12*a15);
  a12=(a12-a39);
  a12=(a12*a17);
  if (res[0]!=0) res[0][24]=a12;
  return 0;
}

int paper_full_kernel_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int paper_full_kernel_dynamics_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f0(arg, res, iw, w, mem);
}

int paper_full_kernel_dynamics_checkout(void) {
  return 0;
}

void paper_full_kernel_dynamics_release(int mem) {
}

void paper_full_kernel_dynamics_incref(void) {
}

void paper_full_kernel_dynamics_decref(void) {
}

casadi_int paper_full_kernel_dynamics_n_in(void) { return 5;}

casadi_int paper_full_kernel_dynamics_n_out(void) { return 1;}

casadi_real paper_full_kernel_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* paper_full_kernel_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int paper_full_kernel_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_dynamics_reciprocals:(i0[35])->(o0[5]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[0]? arg[0][2] : 0;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[0]? arg[0][21] : 0;
  a3=casadi_sq(a2);
  a4=arg[0]? arg[0][19] : 0;
  a5=casadi_sq(a4);
  a6=(a3+a5);
  a6=(a1*a6);
  a0=(a0-a6);
  a6=arg[0]? arg[0][1] : 0;
  a7=arg[0]? arg[0][20] : 0;
  a8=casadi_sq(a7);
  a3=(a3+a8);
  a3=(a1*a3);
  a6=(a6-a3);
  a3=(a0*a6);
  a9=arg[0]? arg[0][3] : 0;
  a5=(a5+a8);
  a5=(a1*a5);
  a9=(a9-a5);
  a3=(a3*a9);
  a5=arg[0]? arg[0][5] : 0;
  a4=(a4*a1);
  a8=(a4*a2);
  a5=(a5+a8);
  a8=casadi_sq(a5);
  a8=(a8*a0);
  a0=arg[0]? arg[0][6] : 0;
  a2=(a7*a2);
  a2=(a2*a1);
  a0=(a0+a2);
  a2=casadi_sq(a0);
  a2=(a2*a6);
  a8=(a8+a2);
  a2=arg[0]? arg[0][4] : 0;
  a4=(a4*a7);
  a2=(a2+a4);
  a4=casadi_sq(a2);
  a4=(a4*a9);
  a8=(a8+a4);
  a3=(a3-a8);
  a5=(2.*a5);
  a5=(a5*a0);
  a5=(a5*a2);
  a3=(a3+a5);
  a3=(1./a3);
  if (res[0]!=0) res[0][0]=a3;
  a1=(1./a1);
  if (res[0]!=0) res[0][1]=a1;
  a1=arg[0]? arg[0][24] : 0;
  a1=(1./a1);
  if (res[0]!=0) res[0][2]=a1;
  a1=arg[0]? arg[0][26] : 0;
  a1=(1./a1);
  if (res[0]!=0) res[0][3]=a1;
  a1=arg[0]? arg[0][33] : 0;
  a1=(1./a1);
  if (res[0]!=0) res[0][4]=a1;
  return 0;
}

int paper_full_kernel_dynamics_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int paper_full_kernel_dynamics_reciprocals_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int paper_full_kernel_dynamics_reciprocals_checkout(void) {
  return 0;
}

void paper_full_kernel_dynamics_reciprocals_release(int mem) {
}

void paper_full_kernel_dynamics_reciprocals_incref(void) {
}

void paper_full_kernel_dynamics_reciprocals_decref(void) {
}

casadi_int paper_full_kernel_dynamics_reciprocals_n_in(void) { return 1;}

casadi_int paper_full_kernel_dynamics_reciprocals_n_out(void) { return 1;}

casadi_real paper_full_kernel_dynamics_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_dynamics_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* paper_full_kernel_dynamics_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_dynamics_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_dynamics_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

int paper_full_kernel_dynamics_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_dynamics_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_jac_x:(x[25],u[4],d[3],p[35])->(df_dx[25x25]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82;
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
  a02=arg[3]? arg[3][21] : 0;
  a03=arg[0]? arg[0][11] : 0;
  a04=(a02*a03);
  a05=arg[3]? arg[3][20] : 0;
  a06=arg[0]? arg[0][12] : 0;
  a07=(a05*a06);
  a04=(a04-a07);
  a07=(a04*a06);
  a08=arg[3]? arg[3][2] : 0;
  a09=arg[3]? arg[3][0] : 0;
  a10=casadi_sq(a02);
  a11=arg[3]? arg[3][19] : 0;
  a12=casadi_sq(a11);
  a13=(a10+a12);
  a13=(a09*a13);
  a08=(a08-a13);
  a13=arg[3]? arg[3][1] : 0;
  a14=casadi_sq(a05);
  a10=(a10+a14);
  a10=(a09*a10);
  a13=(a13-a10);
  a10=(a08*a13);
  a15=arg[3]? arg[3][4] : 0;
  a16=(a11*a09);
  a17=(a16*a05);
  a15=(a15+a17);
  a17=casadi_sq(a15);
  a10=(a10-a17);
  a18=arg[0]? arg[0][13] : 0;
  a19=casadi_sq(a18);
  a20=arg[3]? arg[3][23] : 0;
  a21=(a19*a20);
  a22=arg[0]? arg[0][15] : 0;
  a23=casadi_sq(a22);
  a24=(a23*a20);
  a25=(a21+a24);
  a26=arg[0]? arg[0][14] : 0;
  a27=casadi_sq(a26);
  a28=(a27*a20);
  a25=(a25-a28);
  a29=arg[0]? arg[0][16] : 0;
  a30=casadi_sq(a29);
  a31=(a30*a20);
  a25=(a25-a31);
  a32=arg[3]? arg[3][5] : 0;
  a16=(a16*a02);
  a32=(a32+a16);
  a16=(a32*a06);
  a33=arg[0]? arg[0][10] : 0;
  a34=(a13*a33);
  a16=(a16+a34);
  a34=(a15*a03);
  a16=(a16+a34);
  a34=(a16*a03);
  a25=(a25+a34);
  a34=(a08*a03);
  a35=arg[3]? arg[3][6] : 0;
  a36=(a05*a02);
  a36=(a36*a09);
  a35=(a35+a36);
  a36=(a35*a06);
  a34=(a34+a36);
  a36=(a15*a33);
  a34=(a34+a36);
  a36=(a34*a33);
  a25=(a25-a36);
  a36=(a10*a25);
  a37=arg[3]? arg[3][29] : 0;
  a38=(a37*a18);
  a21=(a21+a38);
  a38=arg[0]? arg[0][17] : 0;
  a39=arg[3]? arg[3][28] : 0;
  a38=(a38*a39);
  a21=(a21-a38);
  a38=arg[3]? arg[3][30] : 0;
  a40=(a38*a18);
  a41=arg[3]? arg[3][31] : 0;
  a41=casadi_sq(a41);
  a42=(a41+a19);
  a42=sqrt(a42);
  a40=(a40/a42);
  a21=(a21+a40);
  a43=(a10*a21);
  a44=(a37*a22);
  a24=(a24+a44);
  a44=arg[0]? arg[0][19] : 0;
  a44=(a44*a39);
  a24=(a24-a44);
  a44=(a38*a22);
  a45=(a41+a23);
  a45=sqrt(a45);
  a44=(a44/a45);
  a24=(a24+a44);
  a46=(a10*a24);
  a43=(a43+a46);
  a36=(a36-a43);
  a43=(a37*a26);
  a28=(a28+a43);
  a43=arg[0]? arg[0][18] : 0;
  a43=(a43*a39);
  a28=(a28-a43);
  a43=(a38*a26);
  a46=(a27+a41);
  a46=sqrt(a46);
  a43=(a43/a46);
  a28=(a28+a43);
  a47=(a10*a28);
  a36=(a36+a47);
  a47=(a37*a29);
  a31=(a31+a47);
  a47=arg[0]? arg[0][20] : 0;
  a47=(a47*a39);
  a31=(a31-a47);
  a47=(a38*a29);
  a41=(a41+a30);
  a41=sqrt(a41);
  a47=(a47/a41);
  a31=(a31+a47);
  a48=(a10*a31);
  a36=(a36+a48);
  a48=(a35*a13);
  a49=(a32*a15);
  a48=(a48-a49);
  a49=(a32*a33);
  a50=(a35*a03);
  a49=(a49+a50);
  a50=arg[3]? arg[3][3] : 0;
  a12=(a12+a14);
  a12=(a09*a12);
  a50=(a50-a12);
  a12=(a50*a06);
  a49=(a49+a12);
  a12=4.;
  a14=arg[3]? arg[3][24] : 0;
  a51=(a12*a14);
  a52=(a51*a06);
  a49=(a49+a52);
  a52=(a49*a33);
  a53=(a14*a33);
  a54=(a53*a26);
  a52=(a52+a54);
  a54=(a53*a29);
  a52=(a52+a54);
  a54=(a16*a06);
  a52=(a52-a54);
  a54=(a53*a18);
  a52=(a52-a54);
  a54=(a53*a22);
  a52=(a52-a54);
  a54=arg[3]? arg[3][22] : 0;
  a55=(a19*a54);
  a56=arg[3]? arg[3][7] : 0;
  a56=(a11-a56);
  a57=(a55*a56);
  a52=(a52+a57);
  a57=(a27*a54);
  a58=arg[3]? arg[3][8] : 0;
  a58=(a11-a58);
  a59=(a57*a58);
  a52=(a52+a59);
  a59=(a23*a54);
  a60=arg[3]? arg[3][9] : 0;
  a60=(a11-a60);
  a61=(a59*a60);
  a52=(a52+a61);
  a61=(a30*a54);
  a62=arg[3]? arg[3][10] : 0;
  a62=(a11-a62);
  a63=(a61*a62);
  a52=(a52+a63);
  a63=(a48*a52);
  a36=(a36-a63);
  a63=(a35*a15);
  a64=(a32*a08);
  a63=(a63-a64);
  a64=(a34*a06);
  a65=(a14*a03);
  a66=(a65*a18);
  a64=(a64+a66);
  a66=(a65*a22);
  a64=(a64+a66);
  a66=(a49*a03);
  a64=(a64-a66);
  a66=(a65*a26);
  a64=(a64-a66);
  a66=(a65*a29);
  a64=(a64-a66);
  a66=arg[3]? arg[3][11] : 0;
  a66=(a66-a05);
  a67=(a55*a66);
  a64=(a64+a67);
  a67=arg[3]? arg[3][12] : 0;
  a67=(a67-a05);
  a68=(a57*a67);
  a64=(a64+a68);
  a68=arg[3]? arg[3][13] : 0;
  a68=(a68-a05);
  a69=(a59*a68);
  a64=(a64+a69);
  a69=arg[3]? arg[3][14] : 0;
  a69=(a69-a05);
  a70=(a61*a69);
  a64=(a64+a70);
  a70=(a63*a64);
  a36=(a36+a70);
  a70=(a08*a13);
  a70=(a70*a50);
  a71=casadi_sq(a32);
  a72=(a71*a08);
  a73=casadi_sq(a35);
  a74=(a73*a13);
  a72=(a72+a74);
  a17=(a17*a50);
  a72=(a72+a17);
  a70=(a70-a72);
  a72=(2.*a32);
  a72=(a72*a35);
  a72=(a72*a15);
  a70=(a70+a72);
  a36=(a36/a70);
  a72=(a36*a11);
  a07=(a07+a72);
  a72=(a05*a33);
  a17=(a11*a03);
  a72=(a72-a17);
  a17=(a72*a33);
  a07=(a07-a17);
  a17=(a28*a63);
  a74=(a31*a63);
  a17=(a17+a74);
  a74=(a21*a63);
  a17=(a17-a74);
  a74=(a24*a63);
  a17=(a17-a74);
  a74=(a25*a63);
  a17=(a17+a74);
  a74=(a32*a35);
  a75=(a15*a50);
  a74=(a74-a75);
  a75=(a52*a74);
  a17=(a17+a75);
  a75=(a08*a50);
  a75=(a75-a73);
  a73=(a64*a75);
  a17=(a17+a73);
  a73=(a17/a70);
  a73=(a73*a02);
  a07=(a07-a73);
  a73=arg[0]? arg[0][9] : 0;
  a76=(2.*a73);
  a77=(a07*a76);
  a78=(a11*a06);
  a79=(a02*a33);
  a78=(a78-a79);
  a79=(a78*a33);
  a80=(a04*a03);
  a79=(a79-a80);
  a21=(a21*a48);
  a28=(a28*a48);
  a31=(a31*a48);
  a28=(a28+a31);
  a21=(a21-a28);
  a24=(a24*a48);
  a21=(a21+a24);
  a25=(a25*a48);
  a21=(a21-a25);
  a64=(a64*a74);
  a21=(a21+a64);
  a64=(a13*a50);
  a64=(a64-a71);
  a52=(a52*a64);
  a21=(a21+a52);
  a52=(a21/a70);
  a52=(a52*a11);
  a79=(a79-a52);
  a17=(a17/a70);
  a17=(a17*a05);
  a79=(a79+a17);
  a17=arg[0]? arg[0][8] : 0;
  a52=(2.*a17);
  a71=(a79*a52);
  a77=(a77-a71);
  a71=(a54*a52);
  a25=(a27*a71);
  a24=(a30*a71);
  a25=(a25+a24);
  a24=(a19*a71);
  a25=(a25+a24);
  a71=(a23*a71);
  a25=(a25+a71);
  a25=(a25/a09);
  a77=(a77+a25);
  if (res[0]!=0) res[0][153]=a77;
  a77=(a72*a03);
  a36=(a36*a05);
  a77=(a77-a36);
  a36=(a78*a06);
  a77=(a77-a36);
  a21=(a21/a70);
  a21=(a21*a02);
  a77=(a77+a21);
  a76=(a77*a76);
  a21=arg[0]? arg[0][7] : 0;
  a36=(2.*a21);
  a25=(a79*a36);
  a76=(a76-a25);
  a25=(a55*a36);
  a71=(a57*a36);
  a25=(a25+a71);
  a71=(a59*a36);
  a25=(a25+a71);
  a71=(a61*a36);
  a25=(a25+a71);
  a25=(a25/a09);
  a76=(a76+a25);
  a76=(-a76);
  if (res[0]!=0) res[0][154]=a76;
  a36=(a07*a36);
  a52=(a77*a52);
  a36=(a36-a52);
  a36=(-a36);
  if (res[0]!=0) res[0][155]=a36;
  if (res[0]!=0) res[0][156]=a00;
  a36=5.0000000000000000e-01;
  a52=(a36*a33);
  if (res[0]!=0) res[0][157]=a52;
  a76=(a36*a03);
  if (res[0]!=0) res[0][158]=a76;
  a76=(a36*a06);
  if (res[0]!=0) res[0][159]=a76;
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
  a76=(2.*a73);
  a25=(a54*a76);
  a71=(a27*a25);
  a24=(a30*a25);
  a71=(a71+a24);
  a24=(a19*a25);
  a71=(a71+a24);
  a25=(a23*a25);
  a71=(a71+a25);
  a71=(a71/a09);
  a76=(a79*a76);
  a25=(2.*a17);
  a25=(a07*a25);
  a76=(a76+a25);
  a71=(a71-a76);
  if (res[0]!=0) res[0][178]=a71;
  a71=(a12*a21);
  a76=(a07*a71);
  a25=(2.*a17);
  a25=(a77*a25);
  a24=arg[0]? arg[0][6] : 0;
  a28=(2.*a24);
  a31=(a79*a28);
  a25=(a25-a31);
  a76=(a76-a25);
  a25=(a55*a28);
  a31=(a57*a28);
  a25=(a25+a31);
  a31=(a59*a28);
  a25=(a25+a31);
  a31=(a61*a28);
  a25=(a25+a31);
  a25=(a25/a09);
  a76=(a76-a25);
  if (res[0]!=0) res[0][179]=a76;
  a76=(a55*a71);
  a25=(a57*a71);
  a76=(a76+a25);
  a25=(a59*a71);
  a76=(a76+a25);
  a25=(a61*a71);
  a76=(a76+a25);
  a76=(a76/a09);
  a25=(a07*a28);
  a71=(a79*a71);
  a25=(a25-a71);
  a71=(2.*a73);
  a71=(a77*a71);
  a25=(a25+a71);
  a76=(a76+a25);
  a76=(-a76);
  if (res[0]!=0) res[0][180]=a76;
  a76=(-a52);
  if (res[0]!=0) res[0][181]=a76;
  if (res[0]!=0) res[0][182]=a00;
  a76=(a36*a06);
  a76=(-a76);
  if (res[0]!=0) res[0][183]=a76;
  a76=(a36*a03);
  if (res[0]!=0) res[0][184]=a76;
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
  a76=(a12*a17);
  a25=(a77*a76);
  a71=(a79*a28);
  a25=(a25-a71);
  a71=(2.*a21);
  a31=(a07*a71);
  a25=(a25-a31);
  a31=(a54*a28);
  a80=(a27*a31);
  a81=(a30*a31);
  a80=(a80+a81);
  a81=(a19*a31);
  a80=(a80+a81);
  a31=(a23*a31);
  a80=(a80+a31);
  a80=(a80/a09);
  a25=(a25+a80);
  if (res[0]!=0) res[0][203]=a25;
  a25=(2.*a73);
  a80=(a55*a25);
  a31=(a57*a25);
  a80=(a80+a31);
  a31=(a59*a25);
  a80=(a80+a31);
  a31=(a61*a25);
  a80=(a80+a31);
  a80=(a80/a09);
  a31=(a79*a25);
  a81=(2.*a21);
  a82=(a77*a81);
  a31=(a31+a82);
  a80=(a80-a31);
  if (res[0]!=0) res[0][204]=a80;
  a80=(a55*a76);
  a31=(a57*a76);
  a80=(a80+a31);
  a31=(a59*a76);
  a80=(a80+a31);
  a31=(a61*a76);
  a80=(a80+a31);
  a80=(a80/a09);
  a25=(a07*a25);
  a76=(a79*a76);
  a25=(a25-a76);
  a76=(a77*a28);
  a25=(a25-a76);
  a80=(a80+a25);
  a80=(-a80);
  if (res[0]!=0) res[0][205]=a80;
  a80=(a36*a03);
  a80=(-a80);
  if (res[0]!=0) res[0][206]=a80;
  a80=(a36*a06);
  if (res[0]!=0) res[0][207]=a80;
  if (res[0]!=0) res[0][208]=a00;
  a80=(-a52);
  if (res[0]!=0) res[0][209]=a80;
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
  a12=(a12*a73);
  a80=(a77*a12);
  a25=(a79*a81);
  a80=(a80-a25);
  a25=(a07*a28);
  a80=(a80+a25);
  a25=(a54*a81);
  a27=(a27*a25);
  a30=(a30*a25);
  a27=(a27+a30);
  a19=(a19*a25);
  a27=(a27+a19);
  a23=(a23*a25);
  a27=(a27+a23);
  a27=(a27/a09);
  a80=(a80+a27);
  if (res[0]!=0) res[0][228]=a80;
  a12=(a07*a12);
  a80=(2.*a17);
  a79=(a79*a80);
  a27=(a77*a28);
  a79=(a79+a27);
  a12=(a12-a79);
  a55=(a55*a80);
  a57=(a57*a80);
  a55=(a55+a57);
  a59=(a59*a80);
  a55=(a55+a59);
  a61=(a61*a80);
  a55=(a55+a61);
  a55=(a55/a09);
  a12=(a12+a55);
  if (res[0]!=0) res[0][229]=a12;
  a07=(a07*a80);
  a12=(2.*a21);
  a77=(a77*a12);
  a07=(a07+a77);
  a07=(-a07);
  if (res[0]!=0) res[0][230]=a07;
  a07=(a36*a06);
  a07=(-a07);
  if (res[0]!=0) res[0][231]=a07;
  a07=(a36*a03);
  a07=(-a07);
  if (res[0]!=0) res[0][232]=a07;
  if (res[0]!=0) res[0][233]=a52;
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
  a52=casadi_sq(a17);
  a52=(2.*a52);
  a07=-1.;
  a77=casadi_sq(a73);
  a77=(2.*a77);
  a07=(a07+a77);
  a77=(a52+a07);
  a55=(a03*a05);
  a61=(a03*a13);
  a59=(a33*a15);
  a59=(a59+a34);
  a61=(a61-a59);
  a59=(a10*a61);
  a57=(a33*a32);
  a57=(a57+a49);
  a79=(a26*a14);
  a57=(a57+a79);
  a79=(a29*a14);
  a57=(a57+a79);
  a13=(a06*a13);
  a57=(a57-a13);
  a13=(a18*a14);
  a57=(a57-a13);
  a13=(a22*a14);
  a57=(a57-a13);
  a13=(a48*a57);
  a59=(a59-a13);
  a13=(a06*a15);
  a79=(a03*a32);
  a13=(a13-a79);
  a79=(a63*a13);
  a59=(a59+a79);
  a59=(a59/a70);
  a79=(a05*a59);
  a55=(a55-a79);
  a79=(a06*a02);
  a55=(a55+a79);
  a79=(a74*a13);
  a27=(a48*a61);
  a79=(a79-a27);
  a27=(a64*a57);
  a79=(a79+a27);
  a27=(a79/a70);
  a27=(a02*a27);
  a55=(a55+a27);
  a27=(a77*a55);
  a23=(a28*a17);
  a25=(a81*a73);
  a25=(a23+a25);
  a19=(a33*a02);
  a19=(a78-a19);
  a79=(a79/a70);
  a30=(a11*a79);
  a19=(a19-a30);
  a61=(a63*a61);
  a57=(a74*a57);
  a61=(a61+a57);
  a13=(a75*a13);
  a61=(a61+a13);
  a13=(a61/a70);
  a13=(a05*a13);
  a19=(a19+a13);
  a13=(a25*a19);
  a27=(a27-a13);
  a71=(a71*a17);
  a13=(a28*a73);
  a71=(a71-a13);
  a57=(a11*a59);
  a30=(a33*a05);
  a30=(a30+a72);
  a57=(a57-a30);
  a61=(a61/a70);
  a30=(a02*a61);
  a57=(a57-a30);
  a30=(a71*a57);
  a27=(a27-a30);
  if (res[0]!=0) res[0][253]=a27;
  a27=casadi_sq(a21);
  a27=(2.*a27);
  a07=(a07+a27);
  a30=(a07*a57);
  a80=(a80*a73);
  a28=(a28*a21);
  a76=(a80-a28);
  a31=(a76*a19);
  a81=(a81*a17);
  a13=(a13+a81);
  a81=(a13*a55);
  a31=(a31+a81);
  a30=(a30-a31);
  if (res[0]!=0) res[0][254]=a30;
  a01=(a01-a52);
  a01=(a01-a27);
  a19=(a01*a19);
  a28=(a28+a80);
  a57=(a28*a57);
  a19=(a19+a57);
  a12=(a12*a73);
  a12=(a12-a23);
  a55=(a12*a55);
  a19=(a19+a55);
  a19=(-a19);
  if (res[0]!=0) res[0][255]=a19;
  a19=(a36*a21);
  a19=(-a19);
  if (res[0]!=0) res[0][256]=a19;
  a19=(a36*a24);
  if (res[0]!=0) res[0][257]=a19;
  a19=(a36*a73);
  if (res[0]!=0) res[0][258]=a19;
  a19=(a36*a17);
  a19=(-a19);
  if (res[0]!=0) res[0][259]=a19;
  if (res[0]!=0) res[0][260]=a61;
  if (res[0]!=0) res[0][261]=a79;
  if (res[0]!=0) res[0][262]=a59;
  if (res[0]!=0) res[0][263]=a59;
  a79=(-a59);
  if (res[0]!=0) res[0][264]=a79;
  if (res[0]!=0) res[0][265]=a59;
  a59=(-a59);
  if (res[0]!=0) res[0][266]=a59;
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
  a59=(a03*a11);
  a72=(a72-a59);
  a59=(a03*a15);
  a59=(a59+a16);
  a79=(a33*a08);
  a59=(a59-a79);
  a79=(a10*a59);
  a61=(a33*a35);
  a15=(a06*a15);
  a61=(a61-a15);
  a15=(a48*a61);
  a79=(a79-a15);
  a08=(a06*a08);
  a15=(a18*a14);
  a08=(a08+a15);
  a15=(a22*a14);
  a08=(a08+a15);
  a15=(a03*a35);
  a15=(a15+a49);
  a08=(a08-a15);
  a15=(a26*a14);
  a08=(a08-a15);
  a15=(a29*a14);
  a08=(a08-a15);
  a15=(a63*a08);
  a79=(a79+a15);
  a79=(a79/a70);
  a15=(a05*a79);
  a72=(a72-a15);
  a15=(a74*a08);
  a49=(a48*a59);
  a15=(a15-a49);
  a49=(a64*a61);
  a15=(a15+a49);
  a49=(a15/a70);
  a49=(a02*a49);
  a72=(a72+a49);
  a49=(a77*a72);
  a59=(a63*a59);
  a61=(a74*a61);
  a59=(a59+a61);
  a08=(a75*a08);
  a59=(a59+a08);
  a08=(a59/a70);
  a08=(a05*a08);
  a61=(a03*a02);
  a61=(a61+a04);
  a15=(a15/a70);
  a19=(a11*a15);
  a61=(a61+a19);
  a08=(a08-a61);
  a61=(a25*a08);
  a49=(a49-a61);
  a61=(a06*a02);
  a19=(a11*a79);
  a61=(a61+a19);
  a19=(a33*a11);
  a61=(a61+a19);
  a59=(a59/a70);
  a19=(a02*a59);
  a61=(a61-a19);
  a19=(a71*a61);
  a49=(a49-a19);
  if (res[0]!=0) res[0][278]=a49;
  a49=(a07*a61);
  a19=(a76*a08);
  a55=(a13*a72);
  a19=(a19+a55);
  a49=(a49-a19);
  if (res[0]!=0) res[0][279]=a49;
  a08=(a01*a08);
  a61=(a28*a61);
  a08=(a08+a61);
  a72=(a12*a72);
  a08=(a08+a72);
  a08=(-a08);
  if (res[0]!=0) res[0][280]=a08;
  a17=(a36*a17);
  a08=(-a17);
  if (res[0]!=0) res[0][281]=a08;
  a73=(a36*a73);
  a08=(-a73);
  if (res[0]!=0) res[0][282]=a08;
  a24=(a36*a24);
  if (res[0]!=0) res[0][283]=a24;
  a36=(a36*a21);
  if (res[0]!=0) res[0][284]=a36;
  if (res[0]!=0) res[0][285]=a59;
  if (res[0]!=0) res[0][286]=a15;
  if (res[0]!=0) res[0][287]=a79;
  if (res[0]!=0) res[0][288]=a79;
  a15=(-a79);
  if (res[0]!=0) res[0][289]=a15;
  if (res[0]!=0) res[0][290]=a79;
  a79=(-a79);
  if (res[0]!=0) res[0][291]=a79;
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
  a79=(a06*a35);
  a79=(a79+a34);
  a50=(a50+a51);
  a51=(a03*a50);
  a79=(a79-a51);
  a51=(a74*a79);
  a34=(a03*a32);
  a35=(a33*a35);
  a34=(a34-a35);
  a35=(a48*a34);
  a51=(a51-a35);
  a50=(a33*a50);
  a32=(a06*a32);
  a32=(a32+a16);
  a50=(a50-a32);
  a32=(a64*a50);
  a51=(a51+a32);
  a32=(a51/a70);
  a32=(a02*a32);
  a16=(a10*a34);
  a35=(a48*a50);
  a16=(a16-a35);
  a35=(a63*a79);
  a16=(a16+a35);
  a16=(a16/a70);
  a35=(a05*a16);
  a15=(a06*a11);
  a15=(a15+a78);
  a35=(a35+a15);
  a32=(a32-a35);
  a35=(a77*a32);
  a33=(a33*a11);
  a03=(a03*a05);
  a33=(a33+a03);
  a51=(a51/a70);
  a03=(a11*a51);
  a33=(a33-a03);
  a34=(a63*a34);
  a50=(a74*a50);
  a34=(a34+a50);
  a79=(a75*a79);
  a34=(a34+a79);
  a79=(a34/a70);
  a79=(a05*a79);
  a33=(a33+a79);
  a79=(a25*a33);
  a35=(a35-a79);
  a06=(a06*a05);
  a04=(a04-a06);
  a06=(a11*a16);
  a04=(a04+a06);
  a34=(a34/a70);
  a06=(a02*a34);
  a04=(a04-a06);
  a06=(a71*a04);
  a35=(a35-a06);
  if (res[0]!=0) res[0][303]=a35;
  a35=(a07*a04);
  a06=(a76*a33);
  a79=(a13*a32);
  a06=(a06+a79);
  a35=(a35-a06);
  if (res[0]!=0) res[0][304]=a35;
  a33=(a01*a33);
  a04=(a28*a04);
  a33=(a33+a04);
  a32=(a12*a32);
  a33=(a33+a32);
  a33=(-a33);
  if (res[0]!=0) res[0][305]=a33;
  a73=(-a73);
  if (res[0]!=0) res[0][306]=a73;
  if (res[0]!=0) res[0][307]=a17;
  a36=(-a36);
  if (res[0]!=0) res[0][308]=a36;
  if (res[0]!=0) res[0][309]=a24;
  if (res[0]!=0) res[0][310]=a34;
  if (res[0]!=0) res[0][311]=a51;
  if (res[0]!=0) res[0][312]=a16;
  if (res[0]!=0) res[0][313]=a16;
  a51=(-a16);
  if (res[0]!=0) res[0][314]=a51;
  if (res[0]!=0) res[0][315]=a16;
  a16=(-a16);
  if (res[0]!=0) res[0][316]=a16;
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
  a16=(2.*a18);
  a51=(a20*a16);
  a34=(a51+a37);
  a24=(a38/a42);
  a40=(a40/a42);
  a18=(a18/a42);
  a40=(a40*a18);
  a24=(a24-a40);
  a34=(a34+a24);
  a24=(a48*a34);
  a40=(a48*a51);
  a24=(a24-a40);
  a40=(a54*a16);
  a66=(a66*a40);
  a66=(a65+a66);
  a18=(a74*a66);
  a24=(a24+a18);
  a56=(a56*a40);
  a56=(a56-a53);
  a18=(a64*a56);
  a24=(a24+a18);
  a18=(a24/a70);
  a18=(a02*a18);
  a42=(a10*a51);
  a36=(a10*a34);
  a42=(a42-a36);
  a36=(a48*a56);
  a42=(a42-a36);
  a36=(a63*a66);
  a42=(a42+a36);
  a42=(a42/a70);
  a36=(a05*a42);
  a18=(a18-a36);
  a36=(a77*a18);
  a51=(a63*a51);
  a17=(a63*a34);
  a51=(a51-a17);
  a56=(a74*a56);
  a51=(a51+a56);
  a66=(a75*a66);
  a51=(a51+a66);
  a66=(a51/a70);
  a66=(a05*a66);
  a24=(a24/a70);
  a56=(a11*a24);
  a66=(a66-a56);
  a56=(a25*a66);
  a36=(a36-a56);
  a56=(a11*a42);
  a51=(a51/a70);
  a17=(a02*a51);
  a56=(a56-a17);
  a17=(a71*a56);
  a36=(a36-a17);
  a17=(a25*a54);
  a16=(a17*a16);
  a16=(a16/a09);
  a36=(a36+a16);
  if (res[0]!=0) res[0][328]=a36;
  a36=(a07*a56);
  a16=(a76*a66);
  a73=(a13*a18);
  a16=(a16+a73);
  a36=(a36-a16);
  a16=(a76*a40);
  a16=(a16/a09);
  a36=(a36+a16);
  if (res[0]!=0) res[0][329]=a36;
  a40=(a01*a40);
  a40=(a40/a09);
  a66=(a01*a66);
  a56=(a28*a56);
  a66=(a66+a56);
  a18=(a12*a18);
  a66=(a66+a18);
  a40=(a40-a66);
  if (res[0]!=0) res[0][330]=a40;
  if (res[0]!=0) res[0][331]=a00;
  if (res[0]!=0) res[0][332]=a00;
  if (res[0]!=0) res[0][333]=a00;
  if (res[0]!=0) res[0][334]=a00;
  if (res[0]!=0) res[0][335]=a51;
  if (res[0]!=0) res[0][336]=a24;
  if (res[0]!=0) res[0][337]=a42;
  a24=(a14*a42);
  a24=(a24-a34);
  a24=(a24/a14);
  if (res[0]!=0) res[0][338]=a24;
  a24=(-a42);
  if (res[0]!=0) res[0][339]=a24;
  if (res[0]!=0) res[0][340]=a42;
  a42=(-a42);
  if (res[0]!=0) res[0][341]=a42;
  a42=arg[3]? arg[3][27] : 0;
  a24=arg[3]? arg[3][26] : 0;
  a34=(a42/a24);
  a34=(-a34);
  if (res[0]!=0) res[0][342]=a34;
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
  a34=(2.*a26);
  a51=(a20*a34);
  a40=(a48*a51);
  a66=(a51+a37);
  a18=(a38/a46);
  a43=(a43/a46);
  a26=(a26/a46);
  a43=(a43*a26);
  a18=(a18-a43);
  a66=(a66+a18);
  a18=(a48*a66);
  a40=(a40-a18);
  a18=(a54*a34);
  a67=(a67*a18);
  a67=(a67-a65);
  a43=(a74*a67);
  a40=(a40+a43);
  a58=(a58*a18);
  a58=(a53+a58);
  a43=(a64*a58);
  a40=(a40+a43);
  a43=(a40/a70);
  a43=(a02*a43);
  a26=(a10*a66);
  a46=(a10*a51);
  a26=(a26-a46);
  a46=(a48*a58);
  a26=(a26-a46);
  a46=(a63*a67);
  a26=(a26+a46);
  a26=(a26/a70);
  a46=(a05*a26);
  a43=(a43-a46);
  a46=(a77*a43);
  a56=(a63*a66);
  a51=(a63*a51);
  a56=(a56-a51);
  a58=(a74*a58);
  a56=(a56+a58);
  a67=(a75*a67);
  a56=(a56+a67);
  a67=(a56/a70);
  a67=(a05*a67);
  a40=(a40/a70);
  a58=(a11*a40);
  a67=(a67-a58);
  a58=(a25*a67);
  a46=(a46-a58);
  a58=(a11*a26);
  a56=(a56/a70);
  a51=(a02*a56);
  a58=(a58-a51);
  a51=(a71*a58);
  a46=(a46-a51);
  a34=(a17*a34);
  a34=(a34/a09);
  a46=(a46+a34);
  if (res[0]!=0) res[0][353]=a46;
  a46=(a07*a58);
  a34=(a76*a67);
  a51=(a13*a43);
  a34=(a34+a51);
  a46=(a46-a34);
  a34=(a76*a18);
  a34=(a34/a09);
  a46=(a46+a34);
  if (res[0]!=0) res[0][354]=a46;
  a18=(a01*a18);
  a18=(a18/a09);
  a67=(a01*a67);
  a58=(a28*a58);
  a67=(a67+a58);
  a43=(a12*a43);
  a67=(a67+a43);
  a18=(a18-a67);
  if (res[0]!=0) res[0][355]=a18;
  if (res[0]!=0) res[0][356]=a00;
  if (res[0]!=0) res[0][357]=a00;
  if (res[0]!=0) res[0][358]=a00;
  if (res[0]!=0) res[0][359]=a00;
  if (res[0]!=0) res[0][360]=a56;
  if (res[0]!=0) res[0][361]=a40;
  if (res[0]!=0) res[0][362]=a26;
  if (res[0]!=0) res[0][363]=a26;
  a40=(a14*a26);
  a66=(a66+a40);
  a66=(a66/a14);
  a66=(-a66);
  if (res[0]!=0) res[0][364]=a66;
  if (res[0]!=0) res[0][365]=a26;
  a26=(-a26);
  if (res[0]!=0) res[0][366]=a26;
  if (res[0]!=0) res[0][367]=a00;
  a26=(a42/a24);
  a26=(-a26);
  if (res[0]!=0) res[0][368]=a26;
  if (res[0]!=0) res[0][369]=a00;
  if (res[0]!=0) res[0][370]=a00;
  if (res[0]!=0) res[0][371]=a00;
  if (res[0]!=0) res[0][372]=a00;
  if (res[0]!=0) res[0][373]=a00;
  if (res[0]!=0) res[0][374]=a00;
  if (res[0]!=0) res[0][375]=a00;
  if (res[0]!=0) res[0][376]=a00;
  if (res[0]!=0) res[0][377]=a00;
  a26=(2.*a22);
  a66=(a20*a26);
  a40=(a66+a37);
  a56=(a38/a45);
  a44=(a44/a45);
  a22=(a22/a45);
  a44=(a44*a22);
  a56=(a56-a44);
  a40=(a40+a56);
  a56=(a48*a40);
  a44=(a48*a66);
  a56=(a56-a44);
  a44=(a54*a26);
  a68=(a68*a44);
  a68=(a65+a68);
  a22=(a74*a68);
  a56=(a56+a22);
  a60=(a60*a44);
  a60=(a60-a53);
  a22=(a64*a60);
  a56=(a56+a22);
  a22=(a56/a70);
  a22=(a02*a22);
  a45=(a10*a66);
  a18=(a10*a40);
  a45=(a45-a18);
  a18=(a48*a60);
  a45=(a45-a18);
  a18=(a63*a68);
  a45=(a45+a18);
  a45=(a45/a70);
  a18=(a05*a45);
  a22=(a22-a18);
  a18=(a77*a22);
  a66=(a63*a66);
  a67=(a63*a40);
  a66=(a66-a67);
  a60=(a74*a60);
  a66=(a66+a60);
  a68=(a75*a68);
  a66=(a66+a68);
  a68=(a66/a70);
  a68=(a05*a68);
  a56=(a56/a70);
  a60=(a11*a56);
  a68=(a68-a60);
  a60=(a25*a68);
  a18=(a18-a60);
  a60=(a11*a45);
  a66=(a66/a70);
  a67=(a02*a66);
  a60=(a60-a67);
  a67=(a71*a60);
  a18=(a18-a67);
  a26=(a17*a26);
  a26=(a26/a09);
  a18=(a18+a26);
  if (res[0]!=0) res[0][378]=a18;
  a18=(a07*a60);
  a26=(a76*a68);
  a67=(a13*a22);
  a26=(a26+a67);
  a18=(a18-a26);
  a26=(a76*a44);
  a26=(a26/a09);
  a18=(a18+a26);
  if (res[0]!=0) res[0][379]=a18;
  a44=(a01*a44);
  a44=(a44/a09);
  a68=(a01*a68);
  a60=(a28*a60);
  a68=(a68+a60);
  a22=(a12*a22);
  a68=(a68+a22);
  a44=(a44-a68);
  if (res[0]!=0) res[0][380]=a44;
  if (res[0]!=0) res[0][381]=a00;
  if (res[0]!=0) res[0][382]=a00;
  if (res[0]!=0) res[0][383]=a00;
  if (res[0]!=0) res[0][384]=a00;
  if (res[0]!=0) res[0][385]=a66;
  if (res[0]!=0) res[0][386]=a56;
  if (res[0]!=0) res[0][387]=a45;
  if (res[0]!=0) res[0][388]=a45;
  a56=(-a45);
  if (res[0]!=0) res[0][389]=a56;
  a56=(a14*a45);
  a56=(a56-a40);
  a56=(a56/a14);
  if (res[0]!=0) res[0][390]=a56;
  a45=(-a45);
  if (res[0]!=0) res[0][391]=a45;
  if (res[0]!=0) res[0][392]=a00;
  if (res[0]!=0) res[0][393]=a00;
  a45=(a42/a24);
  a45=(-a45);
  if (res[0]!=0) res[0][394]=a45;
  if (res[0]!=0) res[0][395]=a00;
  if (res[0]!=0) res[0][396]=a00;
  if (res[0]!=0) res[0][397]=a00;
  if (res[0]!=0) res[0][398]=a00;
  if (res[0]!=0) res[0][399]=a00;
  if (res[0]!=0) res[0][400]=a00;
  if (res[0]!=0) res[0][401]=a00;
  if (res[0]!=0) res[0][402]=a00;
  a45=(2.*a29);
  a20=(a20*a45);
  a56=(a48*a20);
  a37=(a20+a37);
  a38=(a38/a41);
  a47=(a47/a41);
  a29=(a29/a41);
  a47=(a47*a29);
  a38=(a38-a47);
  a37=(a37+a38);
  a38=(a48*a37);
  a56=(a56-a38);
  a54=(a54*a45);
  a69=(a69*a54);
  a69=(a69-a65);
  a65=(a74*a69);
  a56=(a56+a65);
  a62=(a62*a54);
  a53=(a53+a62);
  a64=(a64*a53);
  a56=(a56+a64);
  a64=(a56/a70);
  a64=(a02*a64);
  a62=(a10*a37);
  a65=(a10*a20);
  a62=(a62-a65);
  a65=(a48*a53);
  a62=(a62-a65);
  a65=(a63*a69);
  a62=(a62+a65);
  a62=(a62/a70);
  a65=(a05*a62);
  a64=(a64-a65);
  a65=(a77*a64);
  a38=(a63*a37);
  a20=(a63*a20);
  a38=(a38-a20);
  a74=(a74*a53);
  a38=(a38+a74);
  a75=(a75*a69);
  a38=(a38+a75);
  a75=(a38/a70);
  a75=(a05*a75);
  a56=(a56/a70);
  a69=(a11*a56);
  a75=(a75-a69);
  a69=(a25*a75);
  a65=(a65-a69);
  a69=(a11*a62);
  a38=(a38/a70);
  a74=(a02*a38);
  a69=(a69-a74);
  a74=(a71*a69);
  a65=(a65-a74);
  a17=(a17*a45);
  a17=(a17/a09);
  a65=(a65+a17);
  if (res[0]!=0) res[0][403]=a65;
  a65=(a07*a69);
  a17=(a76*a75);
  a45=(a13*a64);
  a17=(a17+a45);
  a65=(a65-a17);
  a17=(a76*a54);
  a17=(a17/a09);
  a65=(a65+a17);
  if (res[0]!=0) res[0][404]=a65;
  a54=(a01*a54);
  a54=(a54/a09);
  a75=(a01*a75);
  a69=(a28*a69);
  a75=(a75+a69);
  a64=(a12*a64);
  a75=(a75+a64);
  a54=(a54-a75);
  if (res[0]!=0) res[0][405]=a54;
  if (res[0]!=0) res[0][406]=a00;
  if (res[0]!=0) res[0][407]=a00;
  if (res[0]!=0) res[0][408]=a00;
  if (res[0]!=0) res[0][409]=a00;
  if (res[0]!=0) res[0][410]=a38;
  if (res[0]!=0) res[0][411]=a56;
  if (res[0]!=0) res[0][412]=a62;
  if (res[0]!=0) res[0][413]=a62;
  a56=(-a62);
  if (res[0]!=0) res[0][414]=a56;
  if (res[0]!=0) res[0][415]=a62;
  a62=(a14*a62);
  a37=(a37+a62);
  a37=(a37/a14);
  a37=(-a37);
  if (res[0]!=0) res[0][416]=a37;
  if (res[0]!=0) res[0][417]=a00;
  if (res[0]!=0) res[0][418]=a00;
  if (res[0]!=0) res[0][419]=a00;
  a42=(a42/a24);
  a42=(-a42);
  if (res[0]!=0) res[0][420]=a42;
  if (res[0]!=0) res[0][421]=a00;
  if (res[0]!=0) res[0][422]=a00;
  if (res[0]!=0) res[0][423]=a00;
  if (res[0]!=0) res[0][424]=a00;
  if (res[0]!=0) res[0][425]=a00;
  if (res[0]!=0) res[0][426]=a00;
  if (res[0]!=0) res[0][427]=a00;
  a42=(a10*a39);
  a42=(a42/a70);
  a37=(a05*a42);
  a62=(a48*a39);
  a56=(a62/a70);
  a56=(a02*a56);
  a37=(a37+a56);
  a56=(a77*a37);
  a62=(a62/a70);
  a38=(a11*a62);
  a54=(a63*a39);
  a75=(a54/a70);
  a75=(a05*a75);
  a38=(a38+a75);
  a75=(a25*a38);
  a56=(a56+a75);
  a75=(a11*a42);
  a54=(a54/a70);
  a64=(a02*a54);
  a75=(a75-a64);
  a64=(a71*a75);
  a56=(a56+a64);
  a56=(-a56);
  if (res[0]!=0) res[0][428]=a56;
  a56=(a07*a75);
  a64=(a76*a38);
  a69=(a13*a37);
  a64=(a64-a69);
  a56=(a56-a64);
  if (res[0]!=0) res[0][429]=a56;
  a38=(a01*a38);
  a75=(a28*a75);
  a38=(a38+a75);
  a37=(a12*a37);
  a38=(a38-a37);
  a38=(-a38);
  if (res[0]!=0) res[0][430]=a38;
  if (res[0]!=0) res[0][431]=a00;
  if (res[0]!=0) res[0][432]=a00;
  if (res[0]!=0) res[0][433]=a00;
  if (res[0]!=0) res[0][434]=a00;
  if (res[0]!=0) res[0][435]=a54;
  a62=(-a62);
  if (res[0]!=0) res[0][436]=a62;
  if (res[0]!=0) res[0][437]=a42;
  a62=(a14*a42);
  a62=(a62+a39);
  a62=(a62/a14);
  if (res[0]!=0) res[0][438]=a62;
  a62=(-a42);
  if (res[0]!=0) res[0][439]=a62;
  if (res[0]!=0) res[0][440]=a42;
  a42=(-a42);
  if (res[0]!=0) res[0][441]=a42;
  a42=arg[3]? arg[3][25] : 0;
  a62=(a42/a24);
  a62=(-a62);
  if (res[0]!=0) res[0][442]=a62;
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
  a62=(a10*a39);
  a62=(a62/a70);
  a54=(a05*a62);
  a38=(a48*a39);
  a37=(a38/a70);
  a37=(a02*a37);
  a54=(a54+a37);
  a37=(a77*a54);
  a38=(a38/a70);
  a75=(a11*a38);
  a56=(a63*a39);
  a64=(a56/a70);
  a64=(a05*a64);
  a75=(a75+a64);
  a64=(a25*a75);
  a37=(a37+a64);
  a56=(a56/a70);
  a64=(a02*a56);
  a69=(a11*a62);
  a64=(a64-a69);
  a69=(a71*a64);
  a37=(a37-a69);
  if (res[0]!=0) res[0][453]=a37;
  a37=(a07*a64);
  a69=(a13*a54);
  a09=(a76*a75);
  a69=(a69-a09);
  a37=(a37-a69);
  if (res[0]!=0) res[0][454]=a37;
  a64=(a28*a64);
  a75=(a01*a75);
  a64=(a64-a75);
  a54=(a12*a54);
  a64=(a64+a54);
  a64=(-a64);
  if (res[0]!=0) res[0][455]=a64;
  if (res[0]!=0) res[0][456]=a00;
  if (res[0]!=0) res[0][457]=a00;
  if (res[0]!=0) res[0][458]=a00;
  if (res[0]!=0) res[0][459]=a00;
  a56=(-a56);
  if (res[0]!=0) res[0][460]=a56;
  if (res[0]!=0) res[0][461]=a38;
  a38=(-a62);
  if (res[0]!=0) res[0][462]=a38;
  a38=(-a62);
  if (res[0]!=0) res[0][463]=a38;
  a38=(a14*a62);
  a38=(a39+a38);
  a38=(a38/a14);
  if (res[0]!=0) res[0][464]=a38;
  a38=(-a62);
  if (res[0]!=0) res[0][465]=a38;
  if (res[0]!=0) res[0][466]=a62;
  if (res[0]!=0) res[0][467]=a00;
  a62=(a42/a24);
  a62=(-a62);
  if (res[0]!=0) res[0][468]=a62;
  if (res[0]!=0) res[0][469]=a00;
  if (res[0]!=0) res[0][470]=a00;
  if (res[0]!=0) res[0][471]=a00;
  if (res[0]!=0) res[0][472]=a00;
  if (res[0]!=0) res[0][473]=a00;
  if (res[0]!=0) res[0][474]=a00;
  if (res[0]!=0) res[0][475]=a00;
  if (res[0]!=0) res[0][476]=a00;
  if (res[0]!=0) res[0][477]=a00;
  a62=(a10*a39);
  a62=(a62/a70);
  a38=(a05*a62);
  a56=(a48*a39);
  a64=(a56/a70);
  a64=(a02*a64);
  a38=(a38+a64);
  a64=(a77*a38);
  a56=(a56/a70);
  a54=(a11*a56);
  a75=(a63*a39);
  a37=(a75/a70);
  a37=(a05*a37);
  a54=(a54+a37);
  a37=(a25*a54);
  a64=(a64+a37);
  a37=(a11*a62);
  a75=(a75/a70);
  a69=(a02*a75);
  a37=(a37-a69);
  a69=(a71*a37);
  a64=(a64+a69);
  a64=(-a64);
  if (res[0]!=0) res[0][478]=a64;
  a64=(a07*a37);
  a69=(a76*a54);
  a09=(a13*a38);
  a69=(a69-a09);
  a64=(a64-a69);
  if (res[0]!=0) res[0][479]=a64;
  a54=(a01*a54);
  a37=(a28*a37);
  a54=(a54+a37);
  a38=(a12*a38);
  a54=(a54-a38);
  a54=(-a54);
  if (res[0]!=0) res[0][480]=a54;
  if (res[0]!=0) res[0][481]=a00;
  if (res[0]!=0) res[0][482]=a00;
  if (res[0]!=0) res[0][483]=a00;
  if (res[0]!=0) res[0][484]=a00;
  if (res[0]!=0) res[0][485]=a75;
  a56=(-a56);
  if (res[0]!=0) res[0][486]=a56;
  if (res[0]!=0) res[0][487]=a62;
  if (res[0]!=0) res[0][488]=a62;
  a56=(-a62);
  if (res[0]!=0) res[0][489]=a56;
  a56=(a14*a62);
  a56=(a56+a39);
  a56=(a56/a14);
  if (res[0]!=0) res[0][490]=a56;
  a62=(-a62);
  if (res[0]!=0) res[0][491]=a62;
  if (res[0]!=0) res[0][492]=a00;
  if (res[0]!=0) res[0][493]=a00;
  a62=(a42/a24);
  a62=(-a62);
  if (res[0]!=0) res[0][494]=a62;
  if (res[0]!=0) res[0][495]=a00;
  if (res[0]!=0) res[0][496]=a00;
  if (res[0]!=0) res[0][497]=a00;
  if (res[0]!=0) res[0][498]=a00;
  if (res[0]!=0) res[0][499]=a00;
  if (res[0]!=0) res[0][500]=a00;
  if (res[0]!=0) res[0][501]=a00;
  if (res[0]!=0) res[0][502]=a00;
  a10=(a10*a39);
  a10=(a10/a70);
  a62=(a05*a10);
  a48=(a48*a39);
  a56=(a48/a70);
  a56=(a02*a56);
  a62=(a62+a56);
  a77=(a77*a62);
  a48=(a48/a70);
  a56=(a11*a48);
  a63=(a63*a39);
  a75=(a63/a70);
  a05=(a05*a75);
  a56=(a56+a05);
  a25=(a25*a56);
  a77=(a77+a25);
  a63=(a63/a70);
  a02=(a02*a63);
  a11=(a11*a10);
  a02=(a02-a11);
  a71=(a71*a02);
  a77=(a77-a71);
  if (res[0]!=0) res[0][503]=a77;
  a07=(a07*a02);
  a13=(a13*a62);
  a76=(a76*a56);
  a13=(a13-a76);
  a07=(a07-a13);
  if (res[0]!=0) res[0][504]=a07;
  a28=(a28*a02);
  a01=(a01*a56);
  a28=(a28-a01);
  a12=(a12*a62);
  a28=(a28+a12);
  a28=(-a28);
  if (res[0]!=0) res[0][505]=a28;
  if (res[0]!=0) res[0][506]=a00;
  if (res[0]!=0) res[0][507]=a00;
  if (res[0]!=0) res[0][508]=a00;
  if (res[0]!=0) res[0][509]=a00;
  a63=(-a63);
  if (res[0]!=0) res[0][510]=a63;
  if (res[0]!=0) res[0][511]=a48;
  a48=(-a10);
  if (res[0]!=0) res[0][512]=a48;
  a48=(-a10);
  if (res[0]!=0) res[0][513]=a48;
  if (res[0]!=0) res[0][514]=a10;
  a48=(-a10);
  if (res[0]!=0) res[0][515]=a48;
  a10=(a14*a10);
  a39=(a39+a10);
  a39=(a39/a14);
  if (res[0]!=0) res[0][516]=a39;
  if (res[0]!=0) res[0][517]=a00;
  if (res[0]!=0) res[0][518]=a00;
  if (res[0]!=0) res[0][519]=a00;
  a42=(a42/a24);
  a42=(-a42);
  if (res[0]!=0) res[0][520]=a42;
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
  a42=(1./a24);
  if (res[0]!=0) res[0][542]=a42;
  if (res[0]!=0) res[0][543]=a00;
  if (res[0]!=0) res[0][544]=a00;
  if (res[0]!=0) res[0][545]=a00;
  a42=arg[3]? arg[3][33] : 0;
  a39=(1./a42);
  a39=(-a39);
  if (res[0]!=0) res[0][546]=a39;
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
  a39=(1./a24);
  if (res[0]!=0) res[0][568]=a39;
  if (res[0]!=0) res[0][569]=a00;
  if (res[0]!=0) res[0][570]=a00;
  if (res[0]!=0) res[0][571]=a00;
  a39=(1./a42);
  a39=(-a39);
  if (res[0]!=0) res[0][572]=a39;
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
  a39=(1./a24);
  if (res[0]!=0) res[0][594]=a39;
  if (res[0]!=0) res[0][595]=a00;
  if (res[0]!=0) res[0][596]=a00;
  if (res[0]!=0) res[0][597]=a00;
  a39=(1./a42);
  a39=(-a39);
  if (res[0]!=0) res[0][598]=a39;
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
  a24=(1./a24);
  if (res[0]!=0) res[0][620]=a24;
  if (res[0]!=0) res[0][621]=a00;
  if (res[0]!=0) res[0][622]=a00;
  if (res[0]!=0) res[0][623]=a00;
  a42=(1./a42);
  a42=(-a42);
  if (res[0]!=0) res[0][624]=a42;
  return 0;
}

int paper_full_kernel_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int paper_full_kernel_jac_x_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_dx, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_dx;
  return casadi_f2(arg, res, iw, w, mem);
}

int paper_full_kernel_jac_x_checkout(void) {
  return 0;
}

void paper_full_kernel_jac_x_release(int mem) {
}

void paper_full_kernel_jac_x_incref(void) {
}

void paper_full_kernel_jac_x_decref(void) {
}

casadi_int paper_full_kernel_jac_x_n_in(void) { return 4;}

casadi_int paper_full_kernel_jac_x_n_out(void) { return 1;}

casadi_real paper_full_kernel_jac_x_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_jac_x_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* paper_full_kernel_jac_x_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dx";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_jac_x_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_jac_x_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int paper_full_kernel_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_jac_x_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_jac_u:(x[25],u[4],d[3],p[35])->(df_du[25x4]) */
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

int paper_full_kernel_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int paper_full_kernel_jac_u_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_du, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_du;
  return casadi_f3(arg, res, iw, w, mem);
}

int paper_full_kernel_jac_u_checkout(void) {
  return 0;
}

void paper_full_kernel_jac_u_release(int mem) {
}

void paper_full_kernel_jac_u_incref(void) {
}

void paper_full_kernel_jac_u_decref(void) {
}

casadi_int paper_full_kernel_jac_u_n_in(void) { return 4;}

casadi_int paper_full_kernel_jac_u_n_out(void) { return 1;}

casadi_real paper_full_kernel_jac_u_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_jac_u_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* paper_full_kernel_jac_u_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_du";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_jac_u_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_jac_u_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int paper_full_kernel_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_jac_u_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_dynamics_jvp:(x[25],u[4],d[3],p[35],dx[25],du[4],dd[3])->(dxdot[25]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90;
  a00=arg[4]? arg[4][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[0]? arg[0][8] : 0;
  a01=casadi_sq(a00);
  a01=(2.*a01);
  a02=-1.;
  a03=arg[0]? arg[0][9] : 0;
  a04=casadi_sq(a03);
  a04=(2.*a04);
  a02=(a02+a04);
  a04=(a01+a02);
  a05=arg[0]? arg[0][11] : 0;
  a06=arg[3]? arg[3][20] : 0;
  a07=arg[4]? arg[4][10] : 0;
  a08=(a06*a07);
  a09=arg[3]? arg[3][19] : 0;
  a10=arg[4]? arg[4][11] : 0;
  a11=(a09*a10);
  a08=(a08-a11);
  a11=(a05*a08);
  a12=arg[0]? arg[0][10] : 0;
  a13=(a06*a12);
  a14=(a09*a05);
  a13=(a13-a14);
  a14=(a13*a10);
  a11=(a11+a14);
  a14=arg[3]? arg[3][2] : 0;
  a15=arg[3]? arg[3][0] : 0;
  a16=arg[3]? arg[3][21] : 0;
  a17=casadi_sq(a16);
  a18=casadi_sq(a09);
  a19=(a17+a18);
  a19=(a15*a19);
  a14=(a14-a19);
  a19=arg[3]? arg[3][1] : 0;
  a20=casadi_sq(a06);
  a17=(a17+a20);
  a17=(a15*a17);
  a19=(a19-a17);
  a17=(a14*a19);
  a21=arg[3]? arg[3][4] : 0;
  a22=(a09*a15);
  a23=(a22*a06);
  a21=(a21+a23);
  a23=casadi_sq(a21);
  a17=(a17-a23);
  a24=arg[3]? arg[3][23] : 0;
  a25=arg[0]? arg[0][13] : 0;
  a26=(2.*a25);
  a27=arg[4]? arg[4][13] : 0;
  a26=(a26*a27);
  a28=(a24*a26);
  a29=arg[0]? arg[0][15] : 0;
  a30=(2.*a29);
  a31=arg[4]? arg[4][15] : 0;
  a30=(a30*a31);
  a32=(a24*a30);
  a33=(a28+a32);
  a34=arg[0]? arg[0][14] : 0;
  a35=(2.*a34);
  a36=arg[4]? arg[4][14] : 0;
  a35=(a35*a36);
  a37=(a24*a35);
  a33=(a33-a37);
  a38=arg[0]? arg[0][16] : 0;
  a39=(2.*a38);
  a40=arg[4]? arg[4][16] : 0;
  a39=(a39*a40);
  a41=(a24*a39);
  a33=(a33-a41);
  a42=arg[3]? arg[3][5] : 0;
  a22=(a22*a16);
  a42=(a42+a22);
  a22=arg[4]? arg[4][12] : 0;
  a43=(a42*a22);
  a44=(a19*a07);
  a43=(a43+a44);
  a44=(a21*a10);
  a43=(a43+a44);
  a44=(a05*a43);
  a45=arg[0]? arg[0][12] : 0;
  a46=(a42*a45);
  a47=(a19*a12);
  a46=(a46+a47);
  a47=(a21*a05);
  a46=(a46+a47);
  a47=(a46*a10);
  a44=(a44+a47);
  a33=(a33+a44);
  a44=(a14*a10);
  a47=arg[3]? arg[3][6] : 0;
  a48=(a06*a16);
  a48=(a48*a15);
  a47=(a47+a48);
  a48=(a47*a22);
  a44=(a44+a48);
  a48=(a21*a07);
  a44=(a44+a48);
  a48=(a12*a44);
  a49=(a14*a05);
  a50=(a47*a45);
  a49=(a49+a50);
  a50=(a21*a12);
  a49=(a49+a50);
  a50=(a49*a07);
  a48=(a48+a50);
  a33=(a33-a48);
  a48=(a17*a33);
  a50=arg[3]? arg[3][29] : 0;
  a51=(a50*a27);
  a28=(a28+a51);
  a51=arg[3]? arg[3][28] : 0;
  a52=arg[4]? arg[4][17] : 0;
  a53=(a51*a52);
  a28=(a28-a53);
  a53=arg[3]? arg[3][30] : 0;
  a54=(a53*a27);
  a55=arg[3]? arg[3][31] : 0;
  a55=casadi_sq(a55);
  a56=casadi_sq(a25);
  a57=(a55+a56);
  a57=sqrt(a57);
  a54=(a54/a57);
  a58=(a53*a25);
  a58=(a58/a57);
  a59=(a58/a57);
  a57=(2.*a57);
  a57=(a26/a57);
  a59=(a59*a57);
  a54=(a54-a59);
  a28=(a28+a54);
  a54=(a17*a28);
  a59=(a50*a31);
  a32=(a32+a59);
  a59=arg[4]? arg[4][19] : 0;
  a57=(a51*a59);
  a32=(a32-a57);
  a57=(a53*a31);
  a60=casadi_sq(a29);
  a61=(a55+a60);
  a61=sqrt(a61);
  a57=(a57/a61);
  a62=(a53*a29);
  a62=(a62/a61);
  a63=(a62/a61);
  a61=(2.*a61);
  a61=(a30/a61);
  a63=(a63*a61);
  a57=(a57-a63);
  a32=(a32+a57);
  a57=(a17*a32);
  a54=(a54+a57);
  a48=(a48-a54);
  a54=(a50*a36);
  a37=(a37+a54);
  a54=arg[4]? arg[4][18] : 0;
  a57=(a51*a54);
  a37=(a37-a57);
  a57=(a53*a36);
  a63=casadi_sq(a34);
  a61=(a63+a55);
  a61=sqrt(a61);
  a57=(a57/a61);
  a64=(a53*a34);
  a64=(a64/a61);
  a65=(a64/a61);
  a61=(2.*a61);
  a61=(a35/a61);
  a65=(a65*a61);
  a57=(a57-a65);
  a37=(a37+a57);
  a57=(a17*a37);
  a48=(a48+a57);
  a57=(a50*a40);
  a41=(a41+a57);
  a57=arg[4]? arg[4][20] : 0;
  a65=(a51*a57);
  a41=(a41-a65);
  a65=(a53*a40);
  a61=casadi_sq(a38);
  a55=(a55+a61);
  a55=sqrt(a55);
  a65=(a65/a55);
  a53=(a53*a38);
  a53=(a53/a55);
  a66=(a53/a55);
  a55=(2.*a55);
  a55=(a39/a55);
  a66=(a66*a55);
  a65=(a65-a66);
  a41=(a41+a65);
  a65=(a17*a41);
  a48=(a48+a65);
  a65=(a47*a19);
  a66=(a42*a21);
  a65=(a65-a66);
  a66=(a42*a07);
  a55=(a47*a10);
  a66=(a66+a55);
  a55=arg[3]? arg[3][3] : 0;
  a18=(a18+a20);
  a18=(a15*a18);
  a55=(a55-a18);
  a18=(a55*a22);
  a66=(a66+a18);
  a18=4.;
  a20=arg[3]? arg[3][24] : 0;
  a18=(a18*a20);
  a67=(a18*a22);
  a66=(a66+a67);
  a67=(a12*a66);
  a68=(a42*a12);
  a69=(a47*a05);
  a68=(a68+a69);
  a69=(a55*a45);
  a68=(a68+a69);
  a18=(a18*a45);
  a68=(a68+a18);
  a18=(a68*a07);
  a67=(a67+a18);
  a18=(a20*a07);
  a69=(a34*a18);
  a70=(a20*a12);
  a71=(a70*a36);
  a69=(a69+a71);
  a67=(a67+a69);
  a69=(a38*a18);
  a71=(a70*a40);
  a69=(a69+a71);
  a67=(a67+a69);
  a43=(a45*a43);
  a69=(a46*a22);
  a43=(a43+a69);
  a67=(a67-a43);
  a43=(a25*a18);
  a69=(a70*a27);
  a43=(a43+a69);
  a67=(a67-a43);
  a18=(a29*a18);
  a43=(a70*a31);
  a18=(a18+a43);
  a67=(a67-a18);
  a18=arg[3]? arg[3][7] : 0;
  a18=(a09-a18);
  a43=arg[3]? arg[3][22] : 0;
  a69=(a43*a26);
  a71=(a18*a69);
  a67=(a67+a71);
  a71=arg[3]? arg[3][8] : 0;
  a71=(a09-a71);
  a72=(a43*a35);
  a73=(a71*a72);
  a67=(a67+a73);
  a73=arg[3]? arg[3][9] : 0;
  a73=(a09-a73);
  a74=(a43*a30);
  a75=(a73*a74);
  a67=(a67+a75);
  a75=arg[3]? arg[3][10] : 0;
  a75=(a09-a75);
  a76=(a43*a39);
  a77=(a75*a76);
  a67=(a67+a77);
  a77=(a65*a67);
  a48=(a48-a77);
  a77=(a47*a21);
  a78=(a42*a14);
  a77=(a77-a78);
  a44=(a45*a44);
  a78=(a49*a22);
  a44=(a44+a78);
  a78=(a20*a10);
  a79=(a25*a78);
  a80=(a20*a05);
  a81=(a80*a27);
  a79=(a79+a81);
  a44=(a44+a79);
  a79=(a29*a78);
  a81=(a80*a31);
  a79=(a79+a81);
  a44=(a44+a79);
  a66=(a05*a66);
  a79=(a68*a10);
  a66=(a66+a79);
  a44=(a44-a66);
  a66=(a34*a78);
  a79=(a80*a36);
  a66=(a66+a79);
  a44=(a44-a66);
  a78=(a38*a78);
  a66=(a80*a40);
  a78=(a78+a66);
  a44=(a44-a78);
  a78=arg[3]? arg[3][11] : 0;
  a78=(a78-a06);
  a66=(a78*a69);
  a44=(a44+a66);
  a66=arg[3]? arg[3][12] : 0;
  a66=(a66-a06);
  a79=(a66*a72);
  a44=(a44+a79);
  a79=arg[3]? arg[3][13] : 0;
  a79=(a79-a06);
  a81=(a79*a74);
  a44=(a44+a81);
  a81=arg[3]? arg[3][14] : 0;
  a81=(a81-a06);
  a82=(a81*a76);
  a44=(a44+a82);
  a82=(a77*a44);
  a48=(a48+a82);
  a82=(a14*a19);
  a82=(a82*a55);
  a83=casadi_sq(a42);
  a84=(a83*a14);
  a85=casadi_sq(a47);
  a86=(a85*a19);
  a84=(a84+a86);
  a23=(a23*a55);
  a84=(a84+a23);
  a82=(a82-a84);
  a84=(2.*a42);
  a84=(a84*a47);
  a84=(a84*a21);
  a82=(a82+a84);
  a48=(a48/a82);
  a84=(a06*a48);
  a11=(a11-a84);
  a84=(a09*a22);
  a23=(a16*a07);
  a84=(a84-a23);
  a23=(a45*a84);
  a86=(a09*a45);
  a87=(a16*a12);
  a86=(a86-a87);
  a87=(a86*a22);
  a23=(a23+a87);
  a11=(a11-a23);
  a23=(a65*a28);
  a87=(a65*a37);
  a88=(a65*a41);
  a87=(a87+a88);
  a23=(a23-a87);
  a87=(a65*a32);
  a23=(a23+a87);
  a87=(a65*a33);
  a23=(a23-a87);
  a42=(a42*a47);
  a21=(a21*a55);
  a42=(a42-a21);
  a21=(a42*a44);
  a23=(a23+a21);
  a19=(a19*a55);
  a19=(a19-a83);
  a83=(a19*a67);
  a23=(a23+a83);
  a83=(a23/a82);
  a83=(a16*a83);
  a11=(a11+a83);
  a04=(a04*a11);
  a83=(a13*a05);
  a21=(a56*a24);
  a47=(a60*a24);
  a87=(a21+a47);
  a88=(a63*a24);
  a87=(a87-a88);
  a24=(a61*a24);
  a87=(a87-a24);
  a89=(a46*a05);
  a87=(a87+a89);
  a89=(a49*a12);
  a87=(a87-a89);
  a89=(a17*a87);
  a90=(a50*a25);
  a21=(a21+a90);
  a90=arg[0]? arg[0][17] : 0;
  a90=(a90*a51);
  a21=(a21-a90);
  a21=(a21+a58);
  a58=(a17*a21);
  a90=(a50*a29);
  a47=(a47+a90);
  a90=arg[0]? arg[0][19] : 0;
  a90=(a90*a51);
  a47=(a47-a90);
  a47=(a47+a62);
  a62=(a17*a47);
  a58=(a58+a62);
  a89=(a89-a58);
  a58=(a50*a34);
  a88=(a88+a58);
  a58=arg[0]? arg[0][18] : 0;
  a58=(a58*a51);
  a88=(a88-a58);
  a88=(a88+a64);
  a64=(a17*a88);
  a89=(a89+a64);
  a50=(a50*a38);
  a24=(a24+a50);
  a50=arg[0]? arg[0][20] : 0;
  a50=(a50*a51);
  a24=(a24-a50);
  a24=(a24+a53);
  a17=(a17*a24);
  a89=(a89+a17);
  a17=(a68*a12);
  a53=(a70*a34);
  a17=(a17+a53);
  a53=(a70*a38);
  a17=(a17+a53);
  a46=(a46*a45);
  a17=(a17-a46);
  a46=(a70*a25);
  a17=(a17-a46);
  a70=(a70*a29);
  a17=(a17-a70);
  a70=(a56*a43);
  a18=(a70*a18);
  a17=(a17+a18);
  a18=(a63*a43);
  a71=(a18*a71);
  a17=(a17+a71);
  a71=(a60*a43);
  a73=(a71*a73);
  a17=(a17+a73);
  a73=(a61*a43);
  a75=(a73*a75);
  a17=(a17+a75);
  a75=(a65*a17);
  a89=(a89-a75);
  a49=(a49*a45);
  a25=(a80*a25);
  a49=(a49+a25);
  a29=(a80*a29);
  a49=(a49+a29);
  a68=(a68*a05);
  a49=(a49-a68);
  a34=(a80*a34);
  a49=(a49-a34);
  a80=(a80*a38);
  a49=(a49-a80);
  a78=(a70*a78);
  a49=(a49+a78);
  a66=(a18*a66);
  a49=(a49+a66);
  a79=(a71*a79);
  a49=(a49+a79);
  a81=(a73*a81);
  a49=(a49+a81);
  a81=(a77*a49);
  a89=(a89+a81);
  a89=(a89/a82);
  a81=(a89*a06);
  a83=(a83-a81);
  a81=(a86*a45);
  a83=(a83-a81);
  a81=(a21*a65);
  a79=(a88*a65);
  a66=(a24*a65);
  a79=(a79+a66);
  a81=(a81-a79);
  a79=(a47*a65);
  a81=(a81+a79);
  a65=(a87*a65);
  a81=(a81-a65);
  a65=(a49*a42);
  a81=(a81+a65);
  a19=(a17*a19);
  a81=(a81+a19);
  a19=(a81/a82);
  a19=(a19*a16);
  a83=(a83+a19);
  a19=(2.*a00);
  a65=arg[4]? arg[4][8] : 0;
  a19=(a19*a65);
  a19=(2.*a19);
  a79=(2.*a03);
  a66=arg[4]? arg[4][9] : 0;
  a79=(a79*a66);
  a79=(2.*a79);
  a78=(a19+a79);
  a78=(a83*a78);
  a04=(a04+a78);
  a78=(a86*a12);
  a80=(a16*a05);
  a38=(a06*a45);
  a80=(a80-a38);
  a38=(a80*a05);
  a78=(a78-a38);
  a81=(a81/a82);
  a81=(a81*a09);
  a78=(a78-a81);
  a88=(a88*a77);
  a24=(a24*a77);
  a88=(a88+a24);
  a21=(a21*a77);
  a88=(a88-a21);
  a47=(a47*a77);
  a88=(a88-a47);
  a87=(a87*a77);
  a88=(a88+a87);
  a17=(a17*a42);
  a88=(a88+a17);
  a14=(a14*a55);
  a14=(a14-a85);
  a49=(a49*a14);
  a88=(a88+a49);
  a49=(a88/a82);
  a49=(a49*a06);
  a78=(a78+a49);
  a49=arg[4]? arg[4][6] : 0;
  a85=(2.*a49);
  a55=(a00*a85);
  a17=arg[0]? arg[0][6] : 0;
  a87=(2.*a17);
  a47=(a87*a65);
  a55=(a55+a47);
  a47=arg[4]? arg[4][7] : 0;
  a21=(2.*a47);
  a24=(a03*a21);
  a81=arg[0]? arg[0][7] : 0;
  a38=(2.*a81);
  a34=(a38*a66);
  a24=(a24+a34);
  a24=(a55+a24);
  a34=(a78*a24);
  a68=(a87*a00);
  a29=(a38*a03);
  a29=(a68+a29);
  a84=(a12*a84);
  a86=(a86*a07);
  a84=(a84+a86);
  a86=(a16*a10);
  a25=(a06*a22);
  a86=(a86-a25);
  a25=(a05*a86);
  a75=(a80*a10);
  a25=(a25+a75);
  a84=(a84-a25);
  a23=(a23/a82);
  a25=(a09*a23);
  a84=(a84-a25);
  a25=(a77*a37);
  a75=(a77*a41);
  a25=(a25+a75);
  a75=(a77*a28);
  a25=(a25-a75);
  a75=(a77*a32);
  a25=(a25-a75);
  a77=(a77*a33);
  a25=(a25+a77);
  a42=(a42*a67);
  a25=(a25+a42);
  a14=(a14*a44);
  a25=(a25+a14);
  a14=(a25/a82);
  a06=(a06*a14);
  a84=(a84+a06);
  a06=(a29*a84);
  a34=(a34+a06);
  a04=(a04-a34);
  a34=(2.*a81);
  a06=(a34*a00);
  a14=(a87*a03);
  a06=(a06-a14);
  a86=(a45*a86);
  a44=(a80*a22);
  a86=(a86+a44);
  a44=(a09*a48);
  a86=(a86+a44);
  a08=(a12*a08);
  a44=(a13*a07);
  a08=(a08+a44);
  a86=(a86-a08);
  a25=(a25/a82);
  a08=(a16*a25);
  a86=(a86-a08);
  a06=(a06*a86);
  a80=(a80*a45);
  a89=(a89*a09);
  a80=(a80+a89);
  a13=(a13*a12);
  a80=(a80-a13);
  a88=(a88/a82);
  a88=(a88*a16);
  a80=(a80-a88);
  a88=(2.*a47);
  a88=(a00*a88);
  a34=(a34*a65);
  a88=(a88+a34);
  a34=(a03*a85);
  a16=(a87*a66);
  a34=(a34+a16);
  a88=(a88-a34);
  a88=(a80*a88);
  a06=(a06+a88);
  a04=(a04-a06);
  a29=(a29*a43);
  a35=(a29*a35);
  a43=(a43*a24);
  a63=(a63*a43);
  a35=(a35+a63);
  a39=(a29*a39);
  a61=(a61*a43);
  a39=(a39+a61);
  a35=(a35+a39);
  a26=(a29*a26);
  a56=(a56*a43);
  a26=(a26+a56);
  a35=(a35+a26);
  a29=(a29*a30);
  a60=(a60*a43);
  a29=(a29+a60);
  a35=(a35+a29);
  a35=(a35/a15);
  a04=(a04+a35);
  if (res[0]!=0) res[0][3]=a04;
  a04=casadi_sq(a81);
  a04=(2.*a04);
  a02=(a02+a04);
  a02=(a02*a86);
  a35=(2.*a81);
  a35=(a35*a47);
  a35=(2.*a35);
  a79=(a79+a35);
  a79=(a80*a79);
  a02=(a02+a79);
  a79=(2.*a00);
  a29=(a79*a03);
  a60=(a87*a81);
  a43=(a29-a60);
  a30=(a43*a84);
  a26=(2.*a65);
  a26=(a03*a26);
  a79=(a79*a66);
  a26=(a26+a79);
  a85=(a81*a85);
  a87=(a87*a47);
  a85=(a85+a87);
  a87=(a26-a85);
  a79=(a78*a87);
  a30=(a30+a79);
  a79=(a38*a00);
  a14=(a14+a79);
  a14=(a14*a11);
  a21=(a00*a21);
  a38=(a38*a65);
  a21=(a21+a38);
  a34=(a34+a21);
  a34=(a83*a34);
  a14=(a14+a34);
  a30=(a30+a14);
  a02=(a02-a30);
  a30=(a43*a69);
  a14=(a70*a87);
  a30=(a30+a14);
  a14=(a43*a72);
  a34=(a18*a87);
  a14=(a14+a34);
  a30=(a30+a14);
  a14=(a43*a74);
  a34=(a71*a87);
  a14=(a14+a34);
  a30=(a30+a14);
  a43=(a43*a76);
  a87=(a73*a87);
  a43=(a43+a87);
  a30=(a30+a43);
  a30=(a30/a15);
  a02=(a02+a30);
  if (res[0]!=0) res[0][4]=a02;
  a02=1.;
  a02=(a02-a01);
  a02=(a02-a04);
  a69=(a02*a69);
  a19=(a19+a35);
  a70=(a70*a19);
  a69=(a69-a70);
  a72=(a02*a72);
  a18=(a18*a19);
  a72=(a72-a18);
  a69=(a69+a72);
  a74=(a02*a74);
  a71=(a71*a19);
  a74=(a74-a71);
  a69=(a69+a74);
  a76=(a02*a76);
  a73=(a73*a19);
  a76=(a76-a73);
  a69=(a69+a76);
  a69=(a69/a15);
  a02=(a02*a84);
  a78=(a78*a19);
  a02=(a02-a78);
  a60=(a60+a29);
  a60=(a60*a86);
  a85=(a85+a26);
  a80=(a80*a85);
  a60=(a60+a80);
  a02=(a02+a60);
  a60=(2.*a81);
  a80=(a60*a03);
  a80=(a80-a68);
  a80=(a80*a11);
  a11=(2.*a47);
  a11=(a03*a11);
  a60=(a60*a66);
  a11=(a11+a60);
  a11=(a11-a55);
  a83=(a83*a11);
  a80=(a80+a83);
  a02=(a02+a80);
  a69=(a69-a02);
  if (res[0]!=0) res[0][5]=a69;
  a69=5.0000000000000000e-01;
  a07=(a69*a07);
  a02=(a81*a07);
  a12=(a69*a12);
  a80=(a12*a47);
  a02=(a02+a80);
  a80=(a69*a65);
  a83=(a05*a80);
  a11=(a69*a00);
  a55=(a11*a10);
  a83=(a83+a55);
  a02=(a02+a83);
  a83=(a69*a66);
  a55=(a45*a83);
  a60=(a69*a03);
  a68=(a60*a22);
  a55=(a55+a68);
  a02=(a02+a55);
  a02=(-a02);
  if (res[0]!=0) res[0][6]=a02;
  a02=(a17*a07);
  a55=(a12*a49);
  a02=(a02+a55);
  a80=(a45*a80);
  a11=(a11*a22);
  a80=(a80+a11);
  a02=(a02+a80);
  a83=(a05*a83);
  a60=(a60*a10);
  a83=(a83+a60);
  a02=(a02-a83);
  if (res[0]!=0) res[0][7]=a02;
  a03=(a03*a07);
  a66=(a12*a66);
  a03=(a03+a66);
  a49=(a69*a49);
  a66=(a05*a49);
  a17=(a69*a17);
  a02=(a17*a10);
  a66=(a66+a02);
  a03=(a03+a66);
  a47=(a69*a47);
  a66=(a45*a47);
  a69=(a69*a81);
  a81=(a69*a22);
  a66=(a66+a81);
  a03=(a03-a66);
  if (res[0]!=0) res[0][8]=a03;
  a45=(a45*a49);
  a17=(a17*a22);
  a45=(a45+a17);
  a05=(a05*a47);
  a69=(a69*a10);
  a05=(a05+a69);
  a45=(a45+a05);
  a00=(a00*a07);
  a12=(a12*a65);
  a00=(a00+a12);
  a45=(a45-a00);
  if (res[0]!=0) res[0][9]=a45;
  if (res[0]!=0) res[0][10]=a25;
  if (res[0]!=0) res[0][11]=a23;
  if (res[0]!=0) res[0][12]=a48;
  a48=(a20*a48);
  a28=(a48-a28);
  a28=(a28/a20);
  if (res[0]!=0) res[0][13]=a28;
  a37=(a37+a48);
  a37=(a37/a20);
  a37=(-a37);
  if (res[0]!=0) res[0][14]=a37;
  a32=(a48-a32);
  a32=(a32/a20);
  if (res[0]!=0) res[0][15]=a32;
  a41=(a41+a48);
  a41=(a41/a20);
  a41=(-a41);
  if (res[0]!=0) res[0][16]=a41;
  a41=arg[4]? arg[4][21] : 0;
  a20=arg[3]? arg[3][25] : 0;
  a52=(a20*a52);
  a52=(a41-a52);
  a48=arg[3]? arg[3][27] : 0;
  a27=(a48*a27);
  a52=(a52-a27);
  a27=arg[3]? arg[3][26] : 0;
  a52=(a52/a27);
  if (res[0]!=0) res[0][17]=a52;
  a52=arg[4]? arg[4][22] : 0;
  a54=(a20*a54);
  a54=(a52-a54);
  a36=(a48*a36);
  a54=(a54-a36);
  a54=(a54/a27);
  if (res[0]!=0) res[0][18]=a54;
  a54=arg[4]? arg[4][23] : 0;
  a59=(a20*a59);
  a59=(a54-a59);
  a31=(a48*a31);
  a59=(a59-a31);
  a59=(a59/a27);
  if (res[0]!=0) res[0][19]=a59;
  a59=arg[4]? arg[4][24] : 0;
  a20=(a20*a57);
  a20=(a59-a20);
  a48=(a48*a40);
  a20=(a20-a48);
  a20=(a20/a27);
  if (res[0]!=0) res[0][20]=a20;
  a20=arg[3]? arg[3][32] : 0;
  a27=arg[5]? arg[5][0] : 0;
  a27=(a20*a27);
  a27=(a27-a41);
  a41=arg[3]? arg[3][33] : 0;
  a27=(a27/a41);
  if (res[0]!=0) res[0][21]=a27;
  a27=arg[5]? arg[5][1] : 0;
  a27=(a20*a27);
  a27=(a27-a52);
  a27=(a27/a41);
  if (res[0]!=0) res[0][22]=a27;
  a27=arg[5]? arg[5][2] : 0;
  a27=(a20*a27);
  a27=(a27-a54);
  a27=(a27/a41);
  if (res[0]!=0) res[0][23]=a27;
  a27=arg[5]? arg[5][3] : 0;
  a20=(a20*a27);
  a20=(a20-a59);
  a20=(a20/a41);
  if (res[0]!=0) res[0][24]=a20;
  return 0;
}

int paper_full_kernel_dynamics_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int paper_full_kernel_dynamics_jvp_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, const casadi_real* dx, const casadi_real* du, const casadi_real* dd, casadi_real* dxdot, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int paper_full_kernel_dynamics_jvp_checkout(void) {
  return 0;
}

void paper_full_kernel_dynamics_jvp_release(int mem) {
}

void paper_full_kernel_dynamics_jvp_incref(void) {
}

void paper_full_kernel_dynamics_jvp_decref(void) {
}

casadi_int paper_full_kernel_dynamics_jvp_n_in(void) { return 7;}

casadi_int paper_full_kernel_dynamics_jvp_n_out(void) { return 1;}

casadi_real paper_full_kernel_dynamics_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_dynamics_jvp_name_in(casadi_int i) {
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

const char* paper_full_kernel_dynamics_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dxdot";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_dynamics_jvp_sparsity_in(casadi_int i) {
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

const casadi_int* paper_full_kernel_dynamics_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int paper_full_kernel_dynamics_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_dynamics_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_attitude:(x[25])->(euler[3]) */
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

int paper_full_kernel_attitude(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int paper_full_kernel_attitude_unrolled(const casadi_real* x, casadi_real* euler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = euler;
  return casadi_f5(arg, res, iw, w, mem);
}

int paper_full_kernel_attitude_checkout(void) {
  return 0;
}

void paper_full_kernel_attitude_release(int mem) {
}

void paper_full_kernel_attitude_incref(void) {
}

void paper_full_kernel_attitude_decref(void) {
}

casadi_int paper_full_kernel_attitude_n_in(void) { return 1;}

casadi_int paper_full_kernel_attitude_n_out(void) { return 1;}

casadi_real paper_full_kernel_attitude_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_attitude_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* paper_full_kernel_attitude_name_out(casadi_int i) {
  switch (i) {
    case 0: return "euler";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_attitude_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_attitude_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int paper_full_kernel_attitude_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_attitude_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_attitude_jvp:(x[25],dx[25])->(deuler[3]) */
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

int paper_full_kernel_attitude_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int paper_full_kernel_attitude_jvp_unrolled(const casadi_real* x, const casadi_real* dx, casadi_real* deuler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = dx;
  res[0] = deuler;
  return casadi_f6(arg, res, iw, w, mem);
}

int paper_full_kernel_attitude_jvp_checkout(void) {
  return 0;
}

void paper_full_kernel_attitude_jvp_release(int mem) {
}

void paper_full_kernel_attitude_jvp_incref(void) {
}

void paper_full_kernel_attitude_jvp_decref(void) {
}

casadi_int paper_full_kernel_attitude_jvp_n_in(void) { return 2;}

casadi_int paper_full_kernel_attitude_jvp_n_out(void) { return 1;}

casadi_real paper_full_kernel_attitude_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_attitude_jvp_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "dx";
    default: return 0;
  }
}

const char* paper_full_kernel_attitude_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "deuler";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_attitude_jvp_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_attitude_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int paper_full_kernel_attitude_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_attitude_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_ground:(x[25])->(x_ground[25]) */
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

int paper_full_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

int paper_full_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f7(arg, res, iw, w, mem);
}

int paper_full_kernel_ground_checkout(void) {
  return 0;
}

void paper_full_kernel_ground_release(int mem) {
}

void paper_full_kernel_ground_incref(void) {
}

void paper_full_kernel_ground_decref(void) {
}

casadi_int paper_full_kernel_ground_n_in(void) { return 1;}

casadi_int paper_full_kernel_ground_n_out(void) { return 1;}

casadi_real paper_full_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* paper_full_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int paper_full_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_mixer:(p[35])->(A[4x4],B[4x4]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][22] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][11] : 0;
  a02=arg[0]? arg[0][20] : 0;
  a01=(a01-a02);
  a03=(a00*a01);
  if (res[0]!=0) res[0][1]=a03;
  a03=arg[0]? arg[0][19] : 0;
  a04=arg[0]? arg[0][7] : 0;
  a04=(a03-a04);
  a05=(a00*a04);
  if (res[0]!=0) res[0][2]=a05;
  a05=arg[0]? arg[0][23] : 0;
  if (res[0]!=0) res[0][3]=a05;
  if (res[0]!=0) res[0][4]=a00;
  a06=arg[0]? arg[0][12] : 0;
  a06=(a06-a02);
  a07=(a00*a06);
  if (res[0]!=0) res[0][5]=a07;
  a07=arg[0]? arg[0][8] : 0;
  a07=(a03-a07);
  a08=(a00*a07);
  if (res[0]!=0) res[0][6]=a08;
  a08=(-a05);
  if (res[0]!=0) res[0][7]=a08;
  if (res[0]!=0) res[0][8]=a00;
  a09=arg[0]? arg[0][13] : 0;
  a09=(a09-a02);
  a10=(a00*a09);
  if (res[0]!=0) res[0][9]=a10;
  a10=arg[0]? arg[0][9] : 0;
  a10=(a03-a10);
  a11=(a00*a10);
  if (res[0]!=0) res[0][10]=a11;
  if (res[0]!=0) res[0][11]=a05;
  if (res[0]!=0) res[0][12]=a00;
  a11=arg[0]? arg[0][14] : 0;
  a11=(a11-a02);
  a02=(a00*a11);
  if (res[0]!=0) res[0][13]=a02;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03-a02);
  a02=(a00*a03);
  if (res[0]!=0) res[0][14]=a02;
  if (res[0]!=0) res[0][15]=a08;
  a08=1.;
  if (res[1]!=0) res[1][0]=a08;
  if (res[1]!=0) res[1][1]=a01;
  if (res[1]!=0) res[1][2]=a04;
  a05=(a05/a00);
  if (res[1]!=0) res[1][3]=a05;
  if (res[1]!=0) res[1][4]=a08;
  if (res[1]!=0) res[1][5]=a06;
  if (res[1]!=0) res[1][6]=a07;
  a07=(-a05);
  if (res[1]!=0) res[1][7]=a07;
  if (res[1]!=0) res[1][8]=a08;
  if (res[1]!=0) res[1][9]=a09;
  if (res[1]!=0) res[1][10]=a10;
  if (res[1]!=0) res[1][11]=a05;
  if (res[1]!=0) res[1][12]=a08;
  if (res[1]!=0) res[1][13]=a11;
  if (res[1]!=0) res[1][14]=a03;
  if (res[1]!=0) res[1][15]=a07;
  return 0;
}

int paper_full_kernel_mixer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

int paper_full_kernel_mixer_unrolled(const casadi_real* p, casadi_real* A, casadi_real* B, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = p;
  res[0] = A;
  res[1] = B;
  return casadi_f8(arg, res, iw, w, mem);
}

int paper_full_kernel_mixer_checkout(void) {
  return 0;
}

void paper_full_kernel_mixer_release(int mem) {
}

void paper_full_kernel_mixer_incref(void) {
}

void paper_full_kernel_mixer_decref(void) {
}

casadi_int paper_full_kernel_mixer_n_in(void) { return 1;}

casadi_int paper_full_kernel_mixer_n_out(void) { return 2;}

casadi_real paper_full_kernel_mixer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_mixer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

const char* paper_full_kernel_mixer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "B";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_mixer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_mixer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s7;
    default: return 0;
  }
}

int paper_full_kernel_mixer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_mixer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_allocation:(wrench[4],p[35])->(F[4]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27;
  a00=arg[0]? arg[0][0] : 0;
  a01=1.;
  a02=arg[1]? arg[1][11] : 0;
  a03=arg[1]? arg[1][20] : 0;
  a02=(a02-a03);
  a04=casadi_sq(a02);
  a04=(a01+a04);
  a05=arg[1]? arg[1][19] : 0;
  a06=arg[1]? arg[1][7] : 0;
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a04=(a04+a07);
  a07=arg[1]? arg[1][23] : 0;
  a08=arg[1]? arg[1][22] : 0;
  a07=(a07/a08);
  a08=casadi_sq(a07);
  a04=(a04+a08);
  a04=sqrt(a04);
  a08=(a00/a04);
  a02=(a02/a04);
  a09=arg[0]? arg[0][1] : 0;
  a10=(a02*a09);
  a08=(a08+a10);
  a06=(a06/a04);
  a10=arg[0]? arg[0][2] : 0;
  a11=(a06*a10);
  a08=(a08+a11);
  a11=(a07/a04);
  a12=arg[0]? arg[0][3] : 0;
  a13=(a11*a12);
  a08=(a08+a13);
  a13=(1./a04);
  a14=arg[1]? arg[1][14] : 0;
  a14=(a14-a03);
  a15=(a14*a02);
  a15=(a13+a15);
  a16=arg[1]? arg[1][10] : 0;
  a16=(a05-a16);
  a17=(a16*a06);
  a15=(a15+a17);
  a17=(a07*a11);
  a15=(a15-a17);
  a17=(a15/a04);
  a17=(a01-a17);
  a18=arg[1]? arg[1][12] : 0;
  a18=(a18-a03);
  a19=(a18*a02);
  a19=(a13+a19);
  a20=arg[1]? arg[1][8] : 0;
  a20=(a05-a20);
  a21=(a20*a06);
  a19=(a19+a21);
  a21=(a07*a11);
  a19=(a19-a21);
  a21=(a19/a04);
  a21=(a01-a21);
  a22=casadi_sq(a21);
  a23=(a19*a02);
  a18=(a18-a23);
  a23=casadi_sq(a18);
  a22=(a22+a23);
  a23=(a19*a06);
  a20=(a20-a23);
  a23=casadi_sq(a20);
  a22=(a22+a23);
  a23=(a19*a11);
  a23=(a07+a23);
  a24=casadi_sq(a23);
  a22=(a22+a24);
  a22=sqrt(a22);
  a21=(a21/a22);
  a24=(a17*a21);
  a25=(a15*a02);
  a14=(a14-a25);
  a18=(a18/a22);
  a25=(a14*a18);
  a24=(a24+a25);
  a25=(a15*a06);
  a16=(a16-a25);
  a20=(a20/a22);
  a25=(a16*a20);
  a24=(a24+a25);
  a25=(a15*a11);
  a25=(a07+a25);
  a23=(a23/a22);
  a26=(a25*a23);
  a24=(a24+a26);
  a26=(a24*a21);
  a17=(a17-a26);
  a26=arg[1]? arg[1][13] : 0;
  a26=(a26-a03);
  a03=(a26*a02);
  a13=(a13+a03);
  a03=arg[1]? arg[1][9] : 0;
  a05=(a05-a03);
  a03=(a05*a06);
  a13=(a13+a03);
  a03=(a07*a11);
  a13=(a13+a03);
  a03=(a13/a04);
  a01=(a01-a03);
  a03=(a01*a21);
  a02=(a13*a02);
  a26=(a26-a02);
  a02=(a26*a18);
  a03=(a03+a02);
  a06=(a13*a06);
  a05=(a05-a06);
  a06=(a05*a20);
  a03=(a03+a06);
  a11=(a13*a11);
  a07=(a07-a11);
  a11=(a07*a23);
  a03=(a03-a11);
  a11=(a03*a21);
  a01=(a01-a11);
  a11=casadi_sq(a01);
  a06=(a03*a18);
  a26=(a26-a06);
  a06=casadi_sq(a26);
  a11=(a11+a06);
  a06=(a03*a20);
  a05=(a05-a06);
  a06=casadi_sq(a05);
  a11=(a11+a06);
  a06=(a03*a23);
  a07=(a07+a06);
  a06=casadi_sq(a07);
  a11=(a11+a06);
  a11=sqrt(a11);
  a01=(a01/a11);
  a06=(a17*a01);
  a02=(a24*a18);
  a14=(a14-a02);
  a26=(a26/a11);
  a02=(a14*a26);
  a06=(a06+a02);
  a02=(a24*a20);
  a16=(a16-a02);
  a05=(a05/a11);
  a02=(a16*a05);
  a06=(a06+a02);
  a02=(a24*a23);
  a02=(a02-a25);
  a07=(a07/a11);
  a25=(a02*a07);
  a06=(a06+a25);
  a25=(a06*a01);
  a17=(a17-a25);
  a25=casadi_sq(a17);
  a27=(a06*a26);
  a14=(a14-a27);
  a27=casadi_sq(a14);
  a25=(a25+a27);
  a27=(a06*a05);
  a16=(a16-a27);
  a27=casadi_sq(a16);
  a25=(a25+a27);
  a27=(a06*a07);
  a02=(a02-a27);
  a27=casadi_sq(a02);
  a25=(a25+a27);
  a25=sqrt(a25);
  a17=(a17/a25);
  a17=(a17*a00);
  a14=(a14/a25);
  a14=(a14*a09);
  a17=(a17+a14);
  a16=(a16/a25);
  a16=(a16*a10);
  a17=(a17+a16);
  a02=(a02/a25);
  a02=(a02*a12);
  a17=(a17+a02);
  a17=(a17/a25);
  a15=(a15*a17);
  a08=(a08-a15);
  a01=(a01*a00);
  a26=(a26*a09);
  a01=(a01+a26);
  a05=(a05*a10);
  a01=(a01+a05);
  a07=(a07*a12);
  a01=(a01+a07);
  a06=(a06*a17);
  a01=(a01-a06);
  a01=(a01/a11);
  a13=(a13*a01);
  a08=(a08-a13);
  a21=(a21*a00);
  a18=(a18*a09);
  a21=(a21+a18);
  a20=(a20*a10);
  a21=(a21+a20);
  a23=(a23*a12);
  a21=(a21-a23);
  a24=(a24*a17);
  a21=(a21-a24);
  a03=(a03*a01);
  a21=(a21-a03);
  a21=(a21/a22);
  a19=(a19*a21);
  a08=(a08-a19);
  a08=(a08/a04);
  if (res[0]!=0) res[0][0]=a08;
  if (res[0]!=0) res[0][1]=a21;
  if (res[0]!=0) res[0][2]=a01;
  if (res[0]!=0) res[0][3]=a17;
  return 0;
}

int paper_full_kernel_allocation(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

int paper_full_kernel_allocation_unrolled(const casadi_real* wrench, const casadi_real* p, casadi_real* F, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = wrench;
  arg[1] = p;
  res[0] = F;
  return casadi_f9(arg, res, iw, w, mem);
}

int paper_full_kernel_allocation_checkout(void) {
  return 0;
}

void paper_full_kernel_allocation_release(int mem) {
}

void paper_full_kernel_allocation_incref(void) {
}

void paper_full_kernel_allocation_decref(void) {
}

casadi_int paper_full_kernel_allocation_n_in(void) { return 2;}

casadi_int paper_full_kernel_allocation_n_out(void) { return 1;}

casadi_real paper_full_kernel_allocation_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_allocation_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrench";
    case 1: return "p";
    default: return 0;
  }
}

const char* paper_full_kernel_allocation_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_allocation_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_allocation_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int paper_full_kernel_allocation_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_allocation_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_hover_trim:(z,p[35])->(x[25],u[4]) */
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
  a03=arg[1]? arg[1][20] : 0;
  a02=(a02-a03);
  a02=(a00*a02);
  a04=casadi_sq(a02);
  a01=(a01+a04);
  a04=arg[1]? arg[1][19] : 0;
  a05=arg[1]? arg[1][7] : 0;
  a05=(a04-a05);
  a05=(a00*a05);
  a06=casadi_sq(a05);
  a01=(a01+a06);
  a06=arg[1]? arg[1][23] : 0;
  a07=casadi_sq(a06);
  a01=(a01+a07);
  a01=sqrt(a01);
  a07=(a00/a01);
  a08=arg[1]? arg[1][34] : 0;
  a09=arg[1]? arg[1][0] : 0;
  a08=(a08*a09);
  a09=(a07*a08);
  a10=(a00*a07);
  a11=arg[1]? arg[1][14] : 0;
  a11=(a11-a03);
  a11=(a00*a11);
  a02=(a02/a01);
  a12=(a11*a02);
  a10=(a10+a12);
  a12=arg[1]? arg[1][10] : 0;
  a12=(a04-a12);
  a12=(a00*a12);
  a05=(a05/a01);
  a13=(a12*a05);
  a10=(a10+a13);
  a13=(a06/a01);
  a14=(a06*a13);
  a10=(a10-a14);
  a14=(a10*a07);
  a14=(a00-a14);
  a15=(a00*a07);
  a16=arg[1]? arg[1][12] : 0;
  a16=(a16-a03);
  a16=(a00*a16);
  a17=(a16*a02);
  a15=(a15+a17);
  a17=arg[1]? arg[1][8] : 0;
  a17=(a04-a17);
  a17=(a00*a17);
  a18=(a17*a05);
  a15=(a15+a18);
  a18=(a06*a13);
  a15=(a15-a18);
  a18=(a15*a07);
  a18=(a00-a18);
  a19=casadi_sq(a18);
  a20=(a15*a02);
  a16=(a16-a20);
  a20=casadi_sq(a16);
  a19=(a19+a20);
  a20=(a15*a05);
  a17=(a17-a20);
  a20=casadi_sq(a17);
  a19=(a19+a20);
  a20=(a15*a13);
  a20=(a06+a20);
  a21=casadi_sq(a20);
  a19=(a19+a21);
  a19=sqrt(a19);
  a18=(a18/a19);
  a21=(a14*a18);
  a22=(a10*a02);
  a11=(a11-a22);
  a16=(a16/a19);
  a22=(a11*a16);
  a21=(a21+a22);
  a22=(a10*a05);
  a12=(a12-a22);
  a17=(a17/a19);
  a22=(a12*a17);
  a21=(a21+a22);
  a22=(a10*a13);
  a22=(a06+a22);
  a20=(a20/a19);
  a23=(a22*a20);
  a21=(a21+a23);
  a23=(a21*a18);
  a14=(a14-a23);
  a23=(a00*a07);
  a24=arg[1]? arg[1][13] : 0;
  a24=(a24-a03);
  a24=(a00*a24);
  a03=(a24*a02);
  a23=(a23+a03);
  a03=arg[1]? arg[1][9] : 0;
  a04=(a04-a03);
  a04=(a00*a04);
  a03=(a04*a05);
  a23=(a23+a03);
  a03=(a06*a13);
  a23=(a23+a03);
  a07=(a23*a07);
  a00=(a00-a07);
  a07=(a00*a18);
  a02=(a23*a02);
  a24=(a24-a02);
  a02=(a24*a16);
  a07=(a07+a02);
  a05=(a23*a05);
  a04=(a04-a05);
  a05=(a04*a17);
  a07=(a07+a05);
  a13=(a23*a13);
  a13=(a06-a13);
  a05=(a13*a20);
  a07=(a07-a05);
  a05=(a07*a18);
  a00=(a00-a05);
  a05=casadi_sq(a00);
  a02=(a07*a16);
  a24=(a24-a02);
  a02=casadi_sq(a24);
  a05=(a05+a02);
  a02=(a07*a17);
  a04=(a04-a02);
  a02=casadi_sq(a04);
  a05=(a05+a02);
  a02=(a07*a20);
  a13=(a13+a02);
  a02=casadi_sq(a13);
  a05=(a05+a02);
  a05=sqrt(a05);
  a00=(a00/a05);
  a02=(a14*a00);
  a16=(a21*a16);
  a11=(a11-a16);
  a24=(a24/a05);
  a16=(a11*a24);
  a02=(a02+a16);
  a17=(a21*a17);
  a12=(a12-a17);
  a04=(a04/a05);
  a17=(a12*a04);
  a02=(a02+a17);
  a20=(a21*a20);
  a20=(a20-a22);
  a13=(a13/a05);
  a22=(a20*a13);
  a02=(a02+a22);
  a22=(a02*a00);
  a14=(a14-a22);
  a22=casadi_sq(a14);
  a24=(a02*a24);
  a11=(a11-a24);
  a11=casadi_sq(a11);
  a22=(a22+a11);
  a04=(a02*a04);
  a12=(a12-a04);
  a12=casadi_sq(a12);
  a22=(a22+a12);
  a13=(a02*a13);
  a20=(a20-a13);
  a20=casadi_sq(a20);
  a22=(a22+a20);
  a22=sqrt(a22);
  a14=(a14/a22);
  a14=(a14*a08);
  a14=(a14/a22);
  a10=(a10*a14);
  a09=(a09-a10);
  a00=(a00*a08);
  a02=(a02*a14);
  a00=(a00-a02);
  a00=(a00/a05);
  a23=(a23*a00);
  a09=(a09-a23);
  a18=(a18*a08);
  a21=(a21*a14);
  a18=(a18-a21);
  a07=(a07*a00);
  a18=(a18-a07);
  a18=(a18/a19);
  a15=(a15*a18);
  a09=(a09-a15);
  a09=(a09/a01);
  a01=sqrt(a09);
  if (res[0]!=0) res[0][13]=a01;
  a15=sqrt(a18);
  if (res[0]!=0) res[0][14]=a15;
  a19=sqrt(a00);
  if (res[0]!=0) res[0][15]=a19;
  a07=sqrt(a14);
  if (res[0]!=0) res[0][16]=a07;
  a21=arg[1]? arg[1][28] : 0;
  a08=(a01/a21);
  a23=arg[1]? arg[1][29] : 0;
  a05=(a06*a01);
  a05=(a23+a05);
  a02=arg[1]? arg[1][30] : 0;
  a10=arg[1]? arg[1][31] : 0;
  a10=casadi_sq(a10);
  a09=(a10+a09);
  a09=sqrt(a09);
  a22=(a02/a09);
  a05=(a05+a22);
  a08=(a08*a05);
  if (res[0]!=0) res[0][17]=a08;
  a08=(a15/a21);
  a05=(a06*a15);
  a05=(a23+a05);
  a18=(a10+a18);
  a18=sqrt(a18);
  a22=(a02/a18);
  a05=(a05+a22);
  a08=(a08*a05);
  if (res[0]!=0) res[0][18]=a08;
  a08=(a19/a21);
  a05=(a06*a19);
  a05=(a23+a05);
  a00=(a10+a00);
  a00=sqrt(a00);
  a22=(a02/a00);
  a05=(a05+a22);
  a08=(a08*a05);
  if (res[0]!=0) res[0][19]=a08;
  a08=(a07/a21);
  a05=(a06*a07);
  a05=(a23+a05);
  a10=(a10+a14);
  a10=sqrt(a10);
  a14=(a02/a10);
  a05=(a05+a14);
  a08=(a08*a05);
  if (res[0]!=0) res[0][20]=a08;
  a08=arg[1]? arg[1][27] : 0;
  a05=arg[1]? arg[1][25] : 0;
  a23=(a05*a23);
  a23=(a23/a21);
  a14=(a08+a23);
  a22=(a05*a06);
  a22=(a22*a01);
  a22=(a22/a21);
  a14=(a14+a22);
  a22=(a02*a05);
  a22=(a22/a21);
  a22=(a22/a09);
  a14=(a14+a22);
  a22=(a01*a14);
  if (res[0]!=0) res[0][21]=a22;
  a22=(a08+a23);
  a09=(a05*a06);
  a09=(a09*a15);
  a09=(a09/a21);
  a22=(a22+a09);
  a09=(a02*a05);
  a09=(a09/a21);
  a09=(a09/a18);
  a22=(a22+a09);
  a09=(a15*a22);
  if (res[0]!=0) res[0][22]=a09;
  a09=(a08+a23);
  a18=(a05*a06);
  a18=(a18*a19);
  a18=(a18/a21);
  a09=(a09+a18);
  a18=(a02*a05);
  a18=(a18/a21);
  a18=(a18/a00);
  a09=(a09+a18);
  a18=(a19*a09);
  if (res[0]!=0) res[0][23]=a18;
  a08=(a08+a23);
  a06=(a05*a06);
  a06=(a06*a07);
  a06=(a06/a21);
  a08=(a08+a06);
  a02=(a02*a05);
  a02=(a02/a21);
  a02=(a02/a10);
  a08=(a08+a02);
  a02=(a07*a08);
  if (res[0]!=0) res[0][24]=a02;
  a02=arg[1]? arg[1][32] : 0;
  a01=(a01/a02);
  a01=(a01*a14);
  if (res[1]!=0) res[1][0]=a01;
  a15=(a15/a02);
  a15=(a15*a22);
  if (res[1]!=0) res[1][1]=a15;
  a19=(a19/a02);
  a19=(a19*a09);
  if (res[1]!=0) res[1][2]=a19;
  a07=(a07/a02);
  a07=(a07*a08);
  if (res[1]!=0) res[1][3]=a07;
  return 0;
}

int paper_full_kernel_hover_trim(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

int paper_full_kernel_hover_trim_unrolled(const casadi_real* z, const casadi_real* p, casadi_real* x, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = z;
  arg[1] = p;
  res[0] = x;
  res[1] = u;
  return casadi_f10(arg, res, iw, w, mem);
}

int paper_full_kernel_hover_trim_checkout(void) {
  return 0;
}

void paper_full_kernel_hover_trim_release(int mem) {
}

void paper_full_kernel_hover_trim_incref(void) {
}

void paper_full_kernel_hover_trim_decref(void) {
}

casadi_int paper_full_kernel_hover_trim_n_in(void) { return 2;}

casadi_int paper_full_kernel_hover_trim_n_out(void) { return 2;}

casadi_real paper_full_kernel_hover_trim_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_hover_trim_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "p";
    default: return 0;
  }
}

const char* paper_full_kernel_hover_trim_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_hover_trim_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_hover_trim_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int paper_full_kernel_hover_trim_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_hover_trim_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_thrust_to_command:(F[4],p[35])->(u[4]) */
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

int paper_full_kernel_thrust_to_command(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

int paper_full_kernel_thrust_to_command_unrolled(const casadi_real* F, const casadi_real* p, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = F;
  arg[1] = p;
  res[0] = u;
  return casadi_f11(arg, res, iw, w, mem);
}

int paper_full_kernel_thrust_to_command_checkout(void) {
  return 0;
}

void paper_full_kernel_thrust_to_command_release(int mem) {
}

void paper_full_kernel_thrust_to_command_incref(void) {
}

void paper_full_kernel_thrust_to_command_decref(void) {
}

casadi_int paper_full_kernel_thrust_to_command_n_in(void) { return 2;}

casadi_int paper_full_kernel_thrust_to_command_n_out(void) { return 1;}

casadi_real paper_full_kernel_thrust_to_command_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_thrust_to_command_name_in(casadi_int i) {
  switch (i) {
    case 0: return "F";
    case 1: return "p";
    default: return 0;
  }
}

const char* paper_full_kernel_thrust_to_command_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_thrust_to_command_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_thrust_to_command_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int paper_full_kernel_thrust_to_command_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_thrust_to_command_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_actuators:(omega[4],i[4],U[4],u[4],air[12],height[4],air_c[3],battery[0],p[35])->(force[12],drag[4],shaft[4],di_dt[4],dU_dt[4],body_force[3],battery_rate[0]) */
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

int paper_full_kernel_actuators(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

int paper_full_kernel_actuators_unrolled(const casadi_real* omega, const casadi_real* i, const casadi_real* U, const casadi_real* u, const casadi_real* air, const casadi_real* height, const casadi_real* air_c, const casadi_real* battery, const casadi_real* p, casadi_real* force, casadi_real* drag, casadi_real* shaft, casadi_real* di_dt, casadi_real* dU_dt, casadi_real* body_force, casadi_real* battery_rate, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int paper_full_kernel_actuators_checkout(void) {
  return 0;
}

void paper_full_kernel_actuators_release(int mem) {
}

void paper_full_kernel_actuators_incref(void) {
}

void paper_full_kernel_actuators_decref(void) {
}

casadi_int paper_full_kernel_actuators_n_in(void) { return 9;}

casadi_int paper_full_kernel_actuators_n_out(void) { return 7;}

casadi_real paper_full_kernel_actuators_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_actuators_name_in(casadi_int i) {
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

const char* paper_full_kernel_actuators_name_out(casadi_int i) {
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

const casadi_int* paper_full_kernel_actuators_sparsity_in(casadi_int i) {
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

const casadi_int* paper_full_kernel_actuators_sparsity_out(casadi_int i) {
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

int paper_full_kernel_actuators_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_actuators_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_full_kernel_dynamics_setup:(i0[35])->(o0[29]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[0]? arg[0][19] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][21] : 0;
  a05=(a03*a04);
  a00=(a00+a05);
  if (res[0]!=0) res[0][0]=a00;
  a05=arg[0]? arg[0][1] : 0;
  a06=casadi_sq(a04);
  a07=arg[0]? arg[0][20] : 0;
  a08=casadi_sq(a07);
  a09=(a06+a08);
  a09=(a02*a09);
  a05=(a05-a09);
  if (res[0]!=0) res[0][1]=a05;
  a09=arg[0]? arg[0][4] : 0;
  a03=(a03*a07);
  a09=(a09+a03);
  if (res[0]!=0) res[0][2]=a09;
  a03=arg[0]? arg[0][2] : 0;
  a10=casadi_sq(a01);
  a06=(a06+a10);
  a06=(a02*a06);
  a03=(a03-a06);
  if (res[0]!=0) res[0][3]=a03;
  a06=arg[0]? arg[0][6] : 0;
  a04=(a07*a04);
  a04=(a04*a02);
  a06=(a06+a04);
  if (res[0]!=0) res[0][4]=a06;
  a04=(a03*a05);
  a11=casadi_sq(a09);
  a04=(a04-a11);
  if (res[0]!=0) res[0][5]=a04;
  a04=arg[0]? arg[0][31] : 0;
  a04=casadi_sq(a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[0]? arg[0][3] : 0;
  a10=(a10+a08);
  a10=(a02*a10);
  a04=(a04-a10);
  if (res[0]!=0) res[0][7]=a04;
  a10=4.;
  a08=arg[0]? arg[0][24] : 0;
  a10=(a10*a08);
  if (res[0]!=0) res[0][8]=a10;
  a10=arg[0]? arg[0][7] : 0;
  a10=(a01-a10);
  if (res[0]!=0) res[0][9]=a10;
  a10=arg[0]? arg[0][8] : 0;
  a10=(a01-a10);
  if (res[0]!=0) res[0][10]=a10;
  a10=arg[0]? arg[0][9] : 0;
  a10=(a01-a10);
  if (res[0]!=0) res[0][11]=a10;
  a10=arg[0]? arg[0][10] : 0;
  a01=(a01-a10);
  if (res[0]!=0) res[0][12]=a01;
  a01=(a06*a05);
  a10=(a00*a09);
  a01=(a01-a10);
  if (res[0]!=0) res[0][13]=a01;
  a01=arg[0]? arg[0][11] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][14]=a01;
  a01=arg[0]? arg[0][12] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][15]=a01;
  a01=arg[0]? arg[0][13] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][16]=a01;
  a01=arg[0]? arg[0][14] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][17]=a01;
  a01=(a06*a09);
  a07=(a00*a03);
  a01=(a01-a07);
  if (res[0]!=0) res[0][18]=a01;
  a01=(a03*a05);
  a01=(a01*a04);
  a07=casadi_sq(a00);
  a10=(a07*a03);
  a12=casadi_sq(a06);
  a13=(a12*a05);
  a10=(a10+a13);
  a11=(a11*a04);
  a10=(a10+a11);
  a01=(a01-a10);
  a10=(2.*a00);
  a10=(a10*a06);
  a10=(a10*a09);
  a01=(a01+a10);
  if (res[0]!=0) res[0][19]=a01;
  a00=(a00*a06);
  a09=(a09*a04);
  a00=(a00-a09);
  if (res[0]!=0) res[0][20]=a00;
  a05=(a05*a04);
  a05=(a05-a07);
  if (res[0]!=0) res[0][21]=a05;
  a03=(a03*a04);
  a03=(a03-a12);
  if (res[0]!=0) res[0][22]=a03;
  a03=arg[0]? arg[0][34] : 0;
  a03=(a03*a02);
  if (res[0]!=0) res[0][23]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][24]=a01;
  a02=(1./a02);
  if (res[0]!=0) res[0][25]=a02;
  a08=(1./a08);
  if (res[0]!=0) res[0][26]=a08;
  a08=arg[0]? arg[0][26] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][27]=a08;
  a08=arg[0]? arg[0][33] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][28]=a08;
  return 0;
}

int paper_full_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

int paper_full_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f13(arg, res, iw, w, mem);
}

int paper_full_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void paper_full_kernel_dynamics_setup_release(int mem) {
}

void paper_full_kernel_dynamics_setup_incref(void) {
}

void paper_full_kernel_dynamics_setup_decref(void) {
}

casadi_int paper_full_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int paper_full_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real paper_full_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_full_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* paper_full_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_full_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    default: return 0;
  }
}

int paper_full_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_full_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


