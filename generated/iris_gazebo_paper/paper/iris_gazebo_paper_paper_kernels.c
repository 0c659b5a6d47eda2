/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) iris_gazebo_paper_paper_casadi_ ## ID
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
void iris_gazebo_paper_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int iris_gazebo_paper_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int iris_gazebo_paper_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {17, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {36, 1, 1};
static const casadi_int casadi_s4[3] = {16, 1, 1};
static const casadi_int casadi_s5[3] = {15, 1, 1};
static const casadi_int casadi_s6[3] = {13, 1, 1};
static const casadi_int casadi_s7[3] = {86, 1, 1};

/* iris_gazebo_paper_paper_kernel_controller:(i0[17],i1,i2[4],i3[36],i4[16],i5,i6[15])->(o0[4],o1) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60;
  a00=5.0000000000000000e-01;
  a01=arg[4]? arg[4][15] : 0;
  a01=(a00<a01);
  a02=arg[3]? arg[3][0] : 0;
  a03=arg[3]? arg[3][30] : 0;
  a02=(a02*a03);
  a03=arg[4]? arg[4][0] : 0;
  a04=arg[2]? arg[2][0] : 0;
  a05=arg[0]? arg[0][2] : 0;
  a04=(a04-a05);
  a03=(a03*a04);
  a02=(a02+a03);
  a03=arg[4]? arg[4][2] : 0;
  a05=arg[0]? arg[0][5] : 0;
  a03=(a03*a05);
  a02=(a02-a03);
  a03=arg[4]? arg[4][1] : 0;
  a05=arg[1]? arg[1][0] : 0;
  a03=(a03*a05);
  a02=(a02+a03);
  a03=1.;
  a06=arg[0]? arg[0][7] : 0;
  a07=casadi_sq(a06);
  a08=arg[0]? arg[0][8] : 0;
  a09=casadi_sq(a08);
  a07=(a07+a09);
  a07=(2.*a07);
  a07=(a03-a07);
  a00=casadi_fmax(a07,a00);
  a00=(a02/a00);
  a00=(a01?a00:0);
  a01=(!a01);
  a01=(a01?a02:0);
  a00=(a00+a01);
  a01=0.;
  a02=casadi_fmax(a00,a01);
  a10=4.;
  a11=arg[4]? arg[4][14] : 0;
  a10=(a10*a11);
  a02=casadi_fmin(a02,a10);
  a12=arg[3]? arg[3][11] : 0;
  a13=casadi_sq(a12);
  a13=(a03+a13);
  a14=arg[3]? arg[3][7] : 0;
  a15=casadi_sq(a14);
  a13=(a13+a15);
  a15=arg[3]? arg[3][23] : 0;
  a16=arg[3]? arg[3][22] : 0;
  a15=(a15/a16);
  a16=casadi_sq(a15);
  a13=(a13+a16);
  a13=sqrt(a13);
  a13=(1./a13);
  a16=arg[3]? arg[3][14] : 0;
  a17=arg[6]? arg[6][0] : 0;
  a12=(a12*a17);
  a18=(a16*a12);
  a18=(a13+a18);
  a19=arg[3]? arg[3][10] : 0;
  a14=(a14*a17);
  a20=(a19*a14);
  a18=(a18+a20);
  a20=(a15*a17);
  a21=(a15*a20);
  a18=(a18-a21);
  a22=(a18*a17);
  a22=(a03-a22);
  a23=arg[3]? arg[3][12] : 0;
  a24=(a23*a12);
  a24=(a13+a24);
  a25=arg[3]? arg[3][8] : 0;
  a26=(a25*a14);
  a24=(a24+a26);
  a24=(a24+a21);
  a26=(a24*a17);
  a26=(a03-a26);
  a27=arg[6]? arg[6][1] : 0;
  a26=(a26*a27);
  a28=(a22*a26);
  a29=(a18*a12);
  a16=(a16-a29);
  a29=(a24*a12);
  a23=(a23-a29);
  a23=(a23*a27);
  a29=(a16*a23);
  a28=(a28+a29);
  a29=(a18*a14);
  a29=(a29-a19);
  a19=(a24*a14);
  a19=(a19-a25);
  a19=(a19*a27);
  a25=(a29*a19);
  a28=(a28+a25);
  a25=(a18*a20);
  a25=(a15+a25);
  a30=(a24*a20);
  a30=(a30-a15);
  a30=(a30*a27);
  a31=(a25*a30);
  a28=(a28+a31);
  a31=(a28*a26);
  a22=(a22-a31);
  a31=arg[3]? arg[3][13] : 0;
  a32=(a31*a12);
  a32=(a13+a32);
  a33=arg[3]? arg[3][9] : 0;
  a34=(a33*a14);
  a32=(a32+a34);
  a32=(a32-a21);
  a21=(a32*a17);
  a21=(a03-a21);
  a34=(a21*a26);
  a35=(a32*a12);
  a31=(a31-a35);
  a35=(a31*a23);
  a34=(a34+a35);
  a35=(a32*a14);
  a35=(a35-a33);
  a33=(a35*a19);
  a34=(a34+a33);
  a33=(a32*a20);
  a15=(a15+a33);
  a33=(a15*a30);
  a34=(a34+a33);
  a33=(a34*a26);
  a21=(a21-a33);
  a33=arg[6]? arg[6][2] : 0;
  a21=(a21*a33);
  a36=(a22*a21);
  a37=(a28*a23);
  a16=(a16-a37);
  a37=(a34*a23);
  a31=(a31-a37);
  a31=(a31*a33);
  a37=(a16*a31);
  a36=(a36+a37);
  a37=(a28*a19);
  a29=(a29-a37);
  a37=(a34*a19);
  a35=(a35-a37);
  a35=(a35*a33);
  a37=(a29*a35);
  a36=(a36+a37);
  a37=(a28*a30);
  a25=(a25-a37);
  a37=(a34*a30);
  a15=(a15-a37);
  a15=(a15*a33);
  a37=(a25*a15);
  a36=(a36+a37);
  a37=(a36*a21);
  a22=(a22-a37);
  a37=arg[6]? arg[6][3] : 0;
  a22=(a22*a37);
  a22=(a22*a37);
  a38=(a18*a22);
  a13=(a13-a38);
  a38=(a36*a22);
  a21=(a21-a38);
  a21=(a21*a33);
  a38=(a32*a21);
  a13=(a13-a38);
  a38=(a28*a22);
  a26=(a26-a38);
  a38=(a34*a21);
  a26=(a26-a38);
  a26=(a26*a27);
  a38=(a24*a26);
  a13=(a13-a38);
  a13=(a13*a17);
  a38=(a02*a13);
  a39=arg[4]? arg[4][6] : 0;
  a40=arg[4]? arg[4][5] : 0;
  a41=arg[2]? arg[2][1] : 0;
  a42=arg[0]? arg[0][9] : 0;
  a43=(a08*a42);
  a44=arg[0]? arg[0][6] : 0;
  a45=(a44*a06);
  a43=(a43+a45);
  a43=(2.*a43);
  a43=atan2(a43,a07);
  a41=(a41-a43);
  a40=(a40*a41);
  a41=arg[4]? arg[4][11] : 0;
  a43=(-a41);
  a40=casadi_fmax(a40,a43);
  a40=casadi_fmin(a40,a41);
  a07=arg[0]? arg[0][10] : 0;
  a40=(a40-a07);
  a39=(a39*a40);
  a12=(a12*a39);
  a40=arg[4]? arg[4][8] : 0;
  a07=arg[4]? arg[4][7] : 0;
  a45=arg[2]? arg[2][2] : 0;
  a46=(a44*a08);
  a47=(a06*a42);
  a46=(a46-a47);
  a46=(2.*a46);
  a47=-1.;
  a46=casadi_fmax(a46,a47);
  a46=casadi_fmin(a46,a03);
  a46=asin(a46);
  a45=(a45-a46);
  a07=(a07*a45);
  a07=casadi_fmax(a07,a43);
  a07=casadi_fmin(a07,a41);
  a41=arg[0]? arg[0][11] : 0;
  a07=(a07-a41);
  a40=(a40*a07);
  a14=(a14*a40);
  a12=(a12-a14);
  a14=(a36*a31);
  a16=(a16-a14);
  a16=(a16*a37);
  a16=(a16*a39);
  a14=(a36*a35);
  a29=(a29-a14);
  a29=(a29*a37);
  a29=(a29*a40);
  a16=(a16+a29);
  a16=(a16*a37);
  a29=(a18*a16);
  a12=(a12-a29);
  a31=(a31*a39);
  a35=(a35*a40);
  a31=(a31+a35);
  a35=(a36*a16);
  a31=(a31-a35);
  a31=(a31*a33);
  a35=(a32*a31);
  a12=(a12-a35);
  a23=(a23*a39);
  a19=(a19*a40);
  a23=(a23+a19);
  a19=(a28*a16);
  a23=(a23-a19);
  a19=(a34*a31);
  a23=(a23-a19);
  a23=(a23*a27);
  a19=(a24*a23);
  a12=(a12-a19);
  a12=(a12*a17);
  a19=9.9999999999999998e-13;
  a40=casadi_fmax(a13,a19);
  a39=(a12/a40);
  a35=casadi_fmax(a26,a19);
  a29=(a23/a35);
  a14=casadi_fmin(a39,a29);
  a07=casadi_fmax(a21,a19);
  a41=(a31/a07);
  a14=casadi_fmin(a14,a41);
  a43=casadi_fmax(a22,a19);
  a45=(a16/a43);
  a14=casadi_fmin(a14,a45);
  a39=(a39-a14);
  a46=arg[6]? arg[6][4] : 0;
  a40=(a40*a46);
  a39=(a39*a40);
  a39=casadi_fmax(a03,a39);
  a29=(a29-a14);
  a35=(a35*a46);
  a29=(a29*a35);
  a39=casadi_fmax(a39,a29);
  a41=(a41-a14);
  a07=(a07*a46);
  a41=(a41*a07);
  a39=casadi_fmax(a39,a41);
  a45=(a45-a14);
  a43=(a43*a46);
  a45=(a45*a43);
  a39=casadi_fmax(a39,a45);
  a39=(1./a39);
  a39=casadi_fabs(a39);
  a12=(a39*a12);
  a38=(a38+a12);
  a12=-1.0000000000000000e+30;
  a45=casadi_fabs(a13);
  a45=(a19<a45);
  a43=(a01<a13);
  a46=(!a43);
  a14=arg[6]? arg[6][5] : 0;
  a41=(a11*a14);
  a41=(a45?a41:0);
  a46=(a46?a41:0);
  a46=(a45?a46:0);
  a07=(!a45);
  a29=(a07?a12:0);
  a46=(a46+a29);
  a14=(a38*a14);
  a14=(a45?a14:0);
  a46=(a46-a14);
  a46=casadi_fmax(a12,a46);
  a29=casadi_fabs(a26);
  a29=(a19<a29);
  a35=(a01<a26);
  a40=(!a35);
  a47=arg[6]? arg[6][6] : 0;
  a48=(a11*a47);
  a48=(a29?a48:0);
  a40=(a40?a48:0);
  a40=(a29?a40:0);
  a49=(!a29);
  a50=(a49?a12:0);
  a40=(a40+a50);
  a50=(a02*a26);
  a23=(a39*a23);
  a50=(a50+a23);
  a47=(a50*a47);
  a47=(a29?a47:0);
  a40=(a40-a47);
  a46=casadi_fmax(a46,a40);
  a40=casadi_fabs(a21);
  a40=(a19<a40);
  a23=(a01<a21);
  a51=(!a23);
  a52=arg[6]? arg[6][7] : 0;
  a53=(a11*a52);
  a53=(a40?a53:0);
  a51=(a51?a53:0);
  a51=(a40?a51:0);
  a54=(!a40);
  a55=(a54?a12:0);
  a51=(a51+a55);
  a55=(a02*a21);
  a31=(a39*a31);
  a55=(a55+a31);
  a52=(a55*a52);
  a52=(a40?a52:0);
  a51=(a51-a52);
  a46=casadi_fmax(a46,a51);
  a51=casadi_fabs(a22);
  a51=(a19<a51);
  a31=(a01<a22);
  a56=(!a31);
  a57=arg[6]? arg[6][8] : 0;
  a58=(a11*a57);
  a58=(a51?a58:0);
  a56=(a56?a58:0);
  a56=(a51?a56:0);
  a59=(!a51);
  a60=(a59?a12:0);
  a56=(a56+a60);
  a60=(a02*a22);
  a39=(a39*a16);
  a60=(a60+a39);
  a57=(a60*a57);
  a57=(a51?a57:0);
  a56=(a56-a57);
  a46=casadi_fmax(a46,a56);
  a46=casadi_fmax(a01,a46);
  a56=1.0000000000000000e+30;
  a43=(a43?a41:0);
  a45=(a45?a43:0);
  a07=(a07?a56:0);
  a45=(a45+a07);
  a45=(a45-a14);
  a45=casadi_fmin(a56,a45);
  a35=(a35?a48:0);
  a29=(a29?a35:0);
  a49=(a49?a56:0);
  a29=(a29+a49);
  a29=(a29-a47);
  a45=casadi_fmin(a45,a29);
  a23=(a23?a53:0);
  a40=(a40?a23:0);
  a54=(a54?a56:0);
  a40=(a40+a54);
  a40=(a40-a52);
  a45=casadi_fmin(a45,a40);
  a31=(a31?a58:0);
  a51=(a51?a31:0);
  a59=(a59?a56:0);
  a51=(a51+a59);
  a51=(a51-a57);
  a45=casadi_fmin(a45,a51);
  a46=casadi_fmin(a46,a45);
  a13=(a46*a13);
  a38=(a38+a13);
  a13=arg[4]? arg[4][10] : 0;
  a45=arg[4]? arg[4][9] : 0;
  a51=arg[2]? arg[2][3] : 0;
  a06=(a06*a08);
  a44=(a44*a42);
  a06=(a06+a44);
  a06=(2.*a06);
  a42=casadi_sq(a42);
  a09=(a09+a42);
  a09=(2.*a09);
  a09=(a03-a09);
  a06=atan2(a06,a09);
  a51=(a51-a06);
  a06=6.2831853071795862e+00;
  a09=3.1415926535897931e+00;
  a09=(a51+a09);
  a09=(a09/a06);
  a09=floor(a09);
  a06=(a06*a09);
  a51=(a51-a06);
  a45=(a45*a51);
  a51=arg[4]? arg[4][12] : 0;
  a06=(-a51);
  a45=casadi_fmax(a45,a06);
  a45=casadi_fmin(a45,a51);
  a51=arg[0]? arg[0][12] : 0;
  a45=(a45-a51);
  a13=(a13*a45);
  a45=arg[4]? arg[4][13] : 0;
  a51=(-a45);
  a13=casadi_fmax(a13,a51);
  a13=casadi_fmin(a13,a45);
  a45=(a36*a15);
  a25=(a25-a45);
  a25=(a25*a37);
  a25=(a25*a37);
  a18=(a18*a25);
  a20=(a20+a18);
  a36=(a36*a25);
  a15=(a15-a36);
  a15=(a15*a33);
  a32=(a32*a15);
  a20=(a20+a32);
  a28=(a28*a25);
  a30=(a30-a28);
  a34=(a34*a15);
  a30=(a30-a34);
  a30=(a30*a27);
  a24=(a24*a30);
  a20=(a20+a24);
  a20=(a20*a17);
  a17=casadi_fabs(a20);
  a17=(a19<a17);
  a24=(-a20);
  a24=(a01<a24);
  a27=(!a24);
  a34=arg[6]? arg[6][9] : 0;
  a28=(a11*a34);
  a28=(-a28);
  a28=(a17?a28:0);
  a27=(a27?a28:0);
  a27=(a17?a27:0);
  a32=(!a17);
  a33=(a32?a12:0);
  a27=(a27+a33);
  a34=(a38*a34);
  a34=(-a34);
  a34=(a17?a34:0);
  a27=(a27-a34);
  a27=casadi_fmax(a12,a27);
  a33=casadi_fabs(a30);
  a33=(a19<a33);
  a36=(a01<a30);
  a18=(!a36);
  a37=arg[6]? arg[6][10] : 0;
  a45=(a11*a37);
  a45=(a33?a45:0);
  a18=(a18?a45:0);
  a18=(a33?a18:0);
  a51=(!a33);
  a06=(a51?a12:0);
  a18=(a18+a06);
  a26=(a46*a26);
  a50=(a50+a26);
  a37=(a50*a37);
  a37=(a33?a37:0);
  a18=(a18-a37);
  a27=casadi_fmax(a27,a18);
  a18=casadi_fabs(a15);
  a18=(a19<a18);
  a26=(a01<a15);
  a06=(!a26);
  a09=arg[6]? arg[6][11] : 0;
  a42=(a11*a09);
  a42=(a18?a42:0);
  a06=(a06?a42:0);
  a06=(a18?a06:0);
  a44=(!a18);
  a08=(a44?a12:0);
  a06=(a06+a08);
  a21=(a46*a21);
  a55=(a55+a21);
  a09=(a55*a09);
  a09=(a18?a09:0);
  a06=(a06-a09);
  a27=casadi_fmax(a27,a06);
  a06=casadi_fabs(a25);
  a19=(a19<a06);
  a06=(a01<a25);
  a21=(!a06);
  a08=arg[6]? arg[6][12] : 0;
  a57=(a11*a08);
  a57=(a19?a57:0);
  a21=(a21?a57:0);
  a21=(a19?a21:0);
  a59=(!a19);
  a12=(a59?a12:0);
  a21=(a21+a12);
  a46=(a46*a22);
  a60=(a60+a46);
  a08=(a60*a08);
  a08=(a19?a08:0);
  a21=(a21-a08);
  a27=casadi_fmax(a27,a21);
  a27=casadi_fmin(a27,a01);
  a13=casadi_fmax(a13,a27);
  a24=(a24?a28:0);
  a17=(a17?a24:0);
  a32=(a32?a56:0);
  a17=(a17+a32);
  a17=(a17-a34);
  a17=casadi_fmin(a56,a17);
  a36=(a36?a45:0);
  a33=(a33?a36:0);
  a51=(a51?a56:0);
  a33=(a33+a51);
  a33=(a33-a37);
  a17=casadi_fmin(a17,a33);
  a26=(a26?a42:0);
  a18=(a18?a26:0);
  a44=(a44?a56:0);
  a18=(a18+a44);
  a18=(a18-a09);
  a17=casadi_fmin(a17,a18);
  a06=(a06?a57:0);
  a19=(a19?a06:0);
  a59=(a59?a56:0);
  a19=(a19+a59);
  a19=(a19-a08);
  a17=casadi_fmin(a17,a19);
  a17=casadi_fmax(a17,a01);
  a13=casadi_fmin(a13,a17);
  a20=(a13*a20);
  a38=(a38-a20);
  a38=casadi_fmax(a38,a01);
  a38=casadi_fmin(a38,a11);
  a38=casadi_fmax(a38,a01);
  a38=sqrt(a38);
  a20=arg[6]? arg[6][13] : 0;
  a38=(a38*a20);
  a17=arg[3]? arg[3][26] : 0;
  a38=(a38-a17);
  a19=arg[6]? arg[6][14] : 0;
  a38=(a38*a19);
  a38=casadi_fmax(a38,a01);
  a38=casadi_fmin(a38,a03);
  if (res[0]!=0) res[0][0]=a38;
  a30=(a13*a30);
  a50=(a50+a30);
  a50=casadi_fmax(a50,a01);
  a50=casadi_fmin(a50,a11);
  a50=casadi_fmax(a50,a01);
  a50=sqrt(a50);
  a50=(a50*a20);
  a50=(a50-a17);
  a50=(a50*a19);
  a50=casadi_fmax(a50,a01);
  a50=casadi_fmin(a50,a03);
  if (res[0]!=0) res[0][1]=a50;
  a15=(a13*a15);
  a55=(a55+a15);
  a55=casadi_fmax(a55,a01);
  a55=casadi_fmin(a55,a11);
  a55=casadi_fmax(a55,a01);
  a55=sqrt(a55);
  a55=(a55*a20);
  a55=(a55-a17);
  a55=(a55*a19);
  a55=casadi_fmax(a55,a01);
  a55=casadi_fmin(a55,a03);
  if (res[0]!=0) res[0][2]=a55;
  a13=(a13*a25);
  a60=(a60+a13);
  a60=casadi_fmax(a60,a01);
  a60=casadi_fmin(a60,a11);
  a60=casadi_fmax(a60,a01);
  a60=sqrt(a60);
  a60=(a60*a20);
  a60=(a60-a17);
  a60=(a60*a19);
  a60=casadi_fmax(a60,a01);
  a60=casadi_fmin(a60,a03);
  if (res[0]!=0) res[0][3]=a60;
  a10=(a10<=a00);
  a60=(a00<=a01);
  a10=(a10||a60);
  a00=(a00-a02);
  a00=(a04*a00);
  a01=(a01<a00);
  a10=(a10&&a01);
  a01=arg[4]? arg[4][4] : 0;
  a00=casadi_fabs(a04);
  a01=(a01<=a00);
  a10=(a10||a01);
  a10=(!a10);
  a01=arg[5]? arg[5][0] : 0;
  a04=(a04*a01);
  a10=(a10?a04:0);
  a05=(a05+a10);
  a10=arg[4]? arg[4][3] : 0;
  a04=(-a10);
  a05=casadi_fmax(a05,a04);
  a05=casadi_fmin(a05,a10);
  if (res[1]!=0) res[1][0]=a05;
  return 0;
}

int iris_gazebo_paper_paper_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  arg[5] = i5;
  arg[6] = i6;
  res[0] = o0;
  res[1] = o1;
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_controller_checkout(void) {
  return 0;
}

void iris_gazebo_paper_paper_kernel_controller_release(int mem) {
}

void iris_gazebo_paper_paper_kernel_controller_incref(void) {
}

void iris_gazebo_paper_paper_kernel_controller_decref(void) {
}

casadi_int iris_gazebo_paper_paper_kernel_controller_n_in(void) { return 7;}

casadi_int iris_gazebo_paper_paper_kernel_controller_n_out(void) { return 2;}

casadi_real iris_gazebo_paper_paper_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_controller_name_in(casadi_int i) {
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

const char* iris_gazebo_paper_paper_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_controller_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s1;
    case 6: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_paper_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_paper_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_paper_kernel_controller_reciprocals:(i0[36],i1[16])->(o0[15]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=1.;
  a01=arg[0]? arg[0][11] : 0;
  a02=casadi_sq(a01);
  a02=(a00+a02);
  a03=arg[0]? arg[0][7] : 0;
  a04=casadi_sq(a03);
  a02=(a02+a04);
  a04=arg[0]? arg[0][23] : 0;
  a05=arg[0]? arg[0][22] : 0;
  a04=(a04/a05);
  a06=casadi_sq(a04);
  a02=(a02+a06);
  a02=sqrt(a02);
  a06=(1./a02);
  if (res[0]!=0) res[0][0]=a06;
  a06=(1./a02);
  a07=arg[0]? arg[0][12] : 0;
  a01=(a01/a02);
  a08=(a07*a01);
  a08=(a06+a08);
  a09=arg[0]? arg[0][8] : 0;
  a03=(a03/a02);
  a10=(a09*a03);
  a08=(a08+a10);
  a10=(a04/a02);
  a11=(a04*a10);
  a08=(a08+a11);
  a12=(a08/a02);
  a12=(a00-a12);
  a13=casadi_sq(a12);
  a14=(a08*a01);
  a07=(a07-a14);
  a14=casadi_sq(a07);
  a13=(a13+a14);
  a14=(a08*a03);
  a14=(a14-a09);
  a09=casadi_sq(a14);
  a13=(a13+a09);
  a09=(a08*a10);
  a09=(a09-a04);
  a15=casadi_sq(a09);
  a13=(a13+a15);
  a13=sqrt(a13);
  a15=(1./a13);
  if (res[0]!=0) res[0][1]=a15;
  a15=arg[0]? arg[0][13] : 0;
  a16=(a15*a01);
  a16=(a06+a16);
  a17=arg[0]? arg[0][9] : 0;
  a18=(a17*a03);
  a16=(a16+a18);
  a16=(a16-a11);
  a18=(a16/a02);
  a18=(a00-a18);
  a12=(a12/a13);
  a19=(a18*a12);
  a20=(a16*a01);
  a15=(a15-a20);
  a07=(a07/a13);
  a20=(a15*a07);
  a19=(a19+a20);
  a20=(a16*a03);
  a20=(a20-a17);
  a14=(a14/a13);
  a17=(a20*a14);
  a19=(a19+a17);
  a17=(a16*a10);
  a17=(a04+a17);
  a09=(a09/a13);
  a21=(a17*a09);
  a19=(a19+a21);
  a21=(a19*a12);
  a18=(a18-a21);
  a21=casadi_sq(a18);
  a22=(a19*a07);
  a15=(a15-a22);
  a22=casadi_sq(a15);
  a21=(a21+a22);
  a22=(a19*a14);
  a20=(a20-a22);
  a22=casadi_sq(a20);
  a21=(a21+a22);
  a22=(a19*a09);
  a17=(a17-a22);
  a22=casadi_sq(a17);
  a21=(a21+a22);
  a21=sqrt(a21);
  a22=(1./a21);
  if (res[0]!=0) res[0][2]=a22;
  a22=arg[0]? arg[0][14] : 0;
  a23=(a22*a01);
  a23=(a06+a23);
  a24=arg[0]? arg[0][10] : 0;
  a25=(a24*a03);
  a23=(a23+a25);
  a23=(a23-a11);
  a11=(a23/a02);
  a00=(a00-a11);
  a11=(a00*a12);
  a01=(a23*a01);
  a22=(a22-a01);
  a01=(a22*a07);
  a11=(a11+a01);
  a03=(a23*a03);
  a03=(a03-a24);
  a24=(a03*a14);
  a11=(a11+a24);
  a24=(a23*a10);
  a04=(a04+a24);
  a24=(a04*a09);
  a11=(a11+a24);
  a24=(a11*a12);
  a00=(a00-a24);
  a18=(a18/a21);
  a24=(a00*a18);
  a07=(a11*a07);
  a22=(a22-a07);
  a15=(a15/a21);
  a07=(a22*a15);
  a24=(a24+a07);
  a14=(a11*a14);
  a03=(a03-a14);
  a20=(a20/a21);
  a14=(a03*a20);
  a24=(a24+a14);
  a14=(a11*a09);
  a04=(a04-a14);
  a17=(a17/a21);
  a14=(a04*a17);
  a24=(a24+a14);
  a14=(a24*a18);
  a00=(a00-a14);
  a14=casadi_sq(a00);
  a15=(a24*a15);
  a22=(a22-a15);
  a22=casadi_sq(a22);
  a14=(a14+a22);
  a20=(a24*a20);
  a03=(a03-a20);
  a03=casadi_sq(a03);
  a14=(a14+a03);
  a03=(a24*a17);
  a04=(a04-a03);
  a03=casadi_sq(a04);
  a14=(a14+a03);
  a14=sqrt(a14);
  a03=(1./a14);
  if (res[0]!=0) res[0][3]=a03;
  a03=arg[1]? arg[1][14] : 0;
  a03=(1./a03);
  if (res[0]!=0) res[0][4]=a03;
  a00=(a00/a14);
  a00=(a00/a14);
  a03=(a23*a00);
  a06=(a06-a03);
  a03=(a24*a00);
  a18=(a18-a03);
  a18=(a18/a21);
  a03=(a16*a18);
  a06=(a06-a03);
  a03=(a11*a00);
  a12=(a12-a03);
  a03=(a19*a18);
  a12=(a12-a03);
  a12=(a12/a13);
  a03=(a08*a12);
  a06=(a06-a03);
  a06=(a06/a02);
  a06=(1./a06);
  if (res[0]!=0) res[0][5]=a06;
  a12=(1./a12);
  if (res[0]!=0) res[0][6]=a12;
  a18=(1./a18);
  if (res[0]!=0) res[0][7]=a18;
  a00=(1./a00);
  if (res[0]!=0) res[0][8]=a00;
  a04=(a04/a14);
  a04=(a04/a14);
  a23=(a23*a04);
  a10=(a10+a23);
  a24=(a24*a04);
  a17=(a17-a24);
  a17=(a17/a21);
  a16=(a16*a17);
  a10=(a10+a16);
  a11=(a11*a04);
  a09=(a09-a11);
  a19=(a19*a17);
  a09=(a09-a19);
  a09=(a09/a13);
  a08=(a08*a09);
  a10=(a10+a08);
  a10=(a10/a02);
  a10=(1./a10);
  if (res[0]!=0) res[0][9]=a10;
  a09=(1./a09);
  if (res[0]!=0) res[0][10]=a09;
  a17=(1./a17);
  if (res[0]!=0) res[0][11]=a17;
  a04=(1./a04);
  if (res[0]!=0) res[0][12]=a04;
  a05=sqrt(a05);
  a05=(1./a05);
  if (res[0]!=0) res[0][13]=a05;
  a05=arg[0]? arg[0][25] : 0;
  a05=(1./a05);
  if (res[0]!=0) res[0][14]=a05;
  return 0;
}

int iris_gazebo_paper_paper_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void iris_gazebo_paper_paper_kernel_controller_reciprocals_release(int mem) {
}

void iris_gazebo_paper_paper_kernel_controller_reciprocals_incref(void) {
}

void iris_gazebo_paper_paper_kernel_controller_reciprocals_decref(void) {
}

casadi_int iris_gazebo_paper_paper_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int iris_gazebo_paper_paper_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_paper_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int iris_gazebo_paper_paper_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_paper_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_paper_kernel_ground:(x[17])->(x_ground[17]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int iris_gazebo_paper_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_ground_checkout(void) {
  return 0;
}

void iris_gazebo_paper_paper_kernel_ground_release(int mem) {
}

void iris_gazebo_paper_paper_kernel_ground_incref(void) {
}

void iris_gazebo_paper_paper_kernel_ground_decref(void) {
}

casadi_int iris_gazebo_paper_paper_kernel_ground_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_paper_kernel_ground_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_paper_kernel_dynamics_setup:(i0[36])->(o0[13]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int iris_gazebo_paper_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_paper_kernel_dynamics_setup_release(int mem) {
}

void iris_gazebo_paper_paper_kernel_dynamics_setup_incref(void) {
}

void iris_gazebo_paper_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int iris_gazebo_paper_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int iris_gazebo_paper_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_paper_kernel_controller_setup:(i0[36],i1[16],i2)->(o0[86]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][30] : 0;
  a00=(a00*a01);
  if (res[0]!=0) res[0][0]=a00;
  a00=5.0000000000000000e-01;
  a01=arg[1]? arg[1][15] : 0;
  a00=(a00<a01);
  if (res[0]!=0) res[0][1]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][2]=a00;
  a00=4.;
  a01=arg[1]? arg[1][14] : 0;
  a00=(a00*a01);
  if (res[0]!=0) res[0][3]=a00;
  a00=1.;
  a02=arg[0]? arg[0][11] : 0;
  a03=casadi_sq(a02);
  a03=(a00+a03);
  a04=arg[0]? arg[0][7] : 0;
  a05=casadi_sq(a04);
  a03=(a03+a05);
  a05=arg[0]? arg[0][23] : 0;
  a06=arg[0]? arg[0][22] : 0;
  a05=(a05/a06);
  a07=casadi_sq(a05);
  a03=(a03+a07);
  a03=sqrt(a03);
  a07=(1./a03);
  a08=arg[0]? arg[0][14] : 0;
  a02=(a02/a03);
  a09=(a08*a02);
  a09=(a07+a09);
  a10=arg[0]? arg[0][10] : 0;
  a04=(a04/a03);
  a11=(a10*a04);
  a09=(a09+a11);
  a11=(a05/a03);
  a12=(a05*a11);
  a09=(a09-a12);
  a13=(a09/a03);
  a13=(a00-a13);
  a14=arg[0]? arg[0][12] : 0;
  a15=(a14*a02);
  a15=(a07+a15);
  a16=arg[0]? arg[0][8] : 0;
  a17=(a16*a04);
  a15=(a15+a17);
  a15=(a15+a12);
  a17=(a15/a03);
  a17=(a00-a17);
  a18=casadi_sq(a17);
  a19=(a15*a02);
  a14=(a14-a19);
  a19=casadi_sq(a14);
  a18=(a18+a19);
  a19=(a15*a04);
  a19=(a19-a16);
  a16=casadi_sq(a19);
  a18=(a18+a16);
  a16=(a15*a11);
  a16=(a16-a05);
  a20=casadi_sq(a16);
  a18=(a18+a20);
  a18=sqrt(a18);
  a17=(a17/a18);
  a20=(a13*a17);
  a21=(a09*a02);
  a08=(a08-a21);
  a14=(a14/a18);
  a21=(a08*a14);
  a20=(a20+a21);
  a21=(a09*a04);
  a21=(a21-a10);
  a19=(a19/a18);
  a10=(a21*a19);
  a20=(a20+a10);
  a10=(a09*a11);
  a10=(a05+a10);
  a16=(a16/a18);
  a22=(a10*a16);
  a20=(a20+a22);
  a22=(a20*a17);
  a13=(a13-a22);
  a22=arg[0]? arg[0][13] : 0;
  a23=(a22*a02);
  a23=(a07+a23);
  a24=arg[0]? arg[0][9] : 0;
  a25=(a24*a04);
  a23=(a23+a25);
  a23=(a23-a12);
  a12=(a23/a03);
  a00=(a00-a12);
  a12=(a00*a17);
  a25=(a23*a02);
  a22=(a22-a25);
  a25=(a22*a14);
  a12=(a12+a25);
  a25=(a23*a04);
  a25=(a25-a24);
  a24=(a25*a19);
  a12=(a12+a24);
  a24=(a23*a11);
  a05=(a05+a24);
  a24=(a05*a16);
  a12=(a12+a24);
  a24=(a12*a17);
  a00=(a00-a24);
  a24=casadi_sq(a00);
  a26=(a12*a14);
  a22=(a22-a26);
  a26=casadi_sq(a22);
  a24=(a24+a26);
  a26=(a12*a19);
  a25=(a25-a26);
  a26=casadi_sq(a25);
  a24=(a24+a26);
  a26=(a12*a16);
  a05=(a05-a26);
  a26=casadi_sq(a05);
  a24=(a24+a26);
  a24=sqrt(a24);
  a00=(a00/a24);
  a26=(a13*a00);
  a27=(a20*a14);
  a08=(a08-a27);
  a22=(a22/a24);
  a27=(a08*a22);
  a26=(a26+a27);
  a27=(a20*a19);
  a21=(a21-a27);
  a25=(a25/a24);
  a27=(a21*a25);
  a26=(a26+a27);
  a27=(a20*a16);
  a10=(a10-a27);
  a05=(a05/a24);
  a27=(a10*a05);
  a26=(a26+a27);
  a27=(a26*a00);
  a13=(a13-a27);
  a27=casadi_sq(a13);
  a28=(a26*a22);
  a08=(a08-a28);
  a28=casadi_sq(a08);
  a27=(a27+a28);
  a28=(a26*a25);
  a21=(a21-a28);
  a28=casadi_sq(a21);
  a27=(a27+a28);
  a28=(a26*a05);
  a10=(a10-a28);
  a28=casadi_sq(a10);
  a27=(a27+a28);
  a27=sqrt(a27);
  a13=(a13/a27);
  a13=(a13/a27);
  a28=(a09*a13);
  a07=(a07-a28);
  a28=(a26*a13);
  a00=(a00-a28);
  a00=(a00/a24);
  a28=(a23*a00);
  a07=(a07-a28);
  a28=(a20*a13);
  a17=(a17-a28);
  a28=(a12*a00);
  a17=(a17-a28);
  a17=(a17/a18);
  a28=(a15*a17);
  a07=(a07-a28);
  a07=(a07/a03);
  if (res[0]!=0) res[0][4]=a07;
  a28=arg[1]? arg[1][11] : 0;
  a28=(-a28);
  if (res[0]!=0) res[0][5]=a28;
  if (res[0]!=0) res[0][6]=a02;
  if (res[0]!=0) res[0][7]=a04;
  a08=(a08/a27);
  if (res[0]!=0) res[0][8]=a08;
  a21=(a21/a27);
  if (res[0]!=0) res[0][9]=a21;
  if (res[0]!=0) res[0][10]=a27;
  if (res[0]!=0) res[0][11]=a09;
  if (res[0]!=0) res[0][12]=a22;
  if (res[0]!=0) res[0][13]=a25;
  if (res[0]!=0) res[0][14]=a26;
  if (res[0]!=0) res[0][15]=a24;
  if (res[0]!=0) res[0][16]=a23;
  if (res[0]!=0) res[0][17]=a14;
  if (res[0]!=0) res[0][18]=a19;
  if (res[0]!=0) res[0][19]=a20;
  if (res[0]!=0) res[0][20]=a12;
  if (res[0]!=0) res[0][21]=a18;
  if (res[0]!=0) res[0][22]=a15;
  if (res[0]!=0) res[0][23]=a03;
  a19=9.9999999999999998e-13;
  a14=casadi_fmax(a07,a19);
  if (res[0]!=0) res[0][24]=a14;
  a25=casadi_fmax(a17,a19);
  if (res[0]!=0) res[0][25]=a25;
  a22=casadi_fmax(a00,a19);
  if (res[0]!=0) res[0][26]=a22;
  a21=casadi_fmax(a13,a19);
  if (res[0]!=0) res[0][27]=a21;
  a08=(a14/a01);
  if (res[0]!=0) res[0][28]=a08;
  a08=(a25/a01);
  if (res[0]!=0) res[0][29]=a08;
  a08=(a22/a01);
  if (res[0]!=0) res[0][30]=a08;
  a08=(a21/a01);
  if (res[0]!=0) res[0][31]=a08;
  a08=casadi_fabs(a07);
  a08=(a19<a08);
  if (res[0]!=0) res[0][32]=a08;
  a04=0.;
  a02=(a04<a07);
  a28=(!a02);
  a29=(a01/a07);
  a29=(a08?a29:0);
  a28=(a28?a29:0);
  a28=(a08?a28:0);
  a30=(!a08);
  a31=-1.0000000000000000e+30;
  a32=(a30?a31:0);
  a28=(a28+a32);
  if (res[0]!=0) res[0][33]=a28;
  if (res[0]!=0) res[0][34]=a17;
  a28=casadi_fabs(a17);
  a28=(a19<a28);
  if (res[0]!=0) res[0][35]=a28;
  a32=(a04<a17);
  a33=(!a32);
  a34=(a01/a17);
  a34=(a28?a34:0);
  a33=(a33?a34:0);
  a33=(a28?a33:0);
  a35=(!a28);
  a36=(a35?a31:0);
  a33=(a33+a36);
  if (res[0]!=0) res[0][36]=a33;
  if (res[0]!=0) res[0][37]=a00;
  a33=casadi_fabs(a00);
  a33=(a19<a33);
  if (res[0]!=0) res[0][38]=a33;
  a36=(a04<a00);
  a37=(!a36);
  a38=(a01/a00);
  a38=(a33?a38:0);
  a37=(a37?a38:0);
  a37=(a33?a37:0);
  a39=(!a33);
  a40=(a39?a31:0);
  a37=(a37+a40);
  if (res[0]!=0) res[0][39]=a37;
  if (res[0]!=0) res[0][40]=a13;
  a37=casadi_fabs(a13);
  a37=(a19<a37);
  if (res[0]!=0) res[0][41]=a37;
  a40=(a04<a13);
  a41=(!a40);
  a42=(a01/a13);
  a42=(a37?a42:0);
  a41=(a41?a42:0);
  a41=(a37?a41:0);
  a43=(!a37);
  a44=(a43?a31:0);
  a41=(a41+a44);
  if (res[0]!=0) res[0][42]=a41;
  a02=(a02?a29:0);
  a08=(a08?a02:0);
  a02=1.0000000000000000e+30;
  a30=(a30?a02:0);
  a08=(a08+a30);
  if (res[0]!=0) res[0][43]=a08;
  a32=(a32?a34:0);
  a28=(a28?a32:0);
  a35=(a35?a02:0);
  a28=(a28+a35);
  if (res[0]!=0) res[0][44]=a28;
  a36=(a36?a38:0);
  a33=(a33?a36:0);
  a39=(a39?a02:0);
  a33=(a33+a39);
  if (res[0]!=0) res[0][45]=a33;
  a40=(a40?a42:0);
  a37=(a37?a40:0);
  a43=(a43?a02:0);
  a37=(a37+a43);
  if (res[0]!=0) res[0][46]=a37;
  a37=arg[1]? arg[1][12] : 0;
  a37=(-a37);
  if (res[0]!=0) res[0][47]=a37;
  a37=arg[1]? arg[1][13] : 0;
  a37=(-a37);
  if (res[0]!=0) res[0][48]=a37;
  a10=(a10/a27);
  a10=(a10/a27);
  a09=(a09*a10);
  a11=(a11+a09);
  a26=(a26*a10);
  a05=(a05-a26);
  a05=(a05/a24);
  a23=(a23*a05);
  a11=(a11+a23);
  a20=(a20*a10);
  a16=(a16-a20);
  a12=(a12*a05);
  a16=(a16-a12);
  a16=(a16/a18);
  a15=(a15*a16);
  a11=(a11+a15);
  a11=(a11/a03);
  if (res[0]!=0) res[0][49]=a11;
  a15=casadi_fabs(a11);
  a15=(a19<a15);
  if (res[0]!=0) res[0][50]=a15;
  a12=(-a11);
  a12=(a04<a12);
  a20=(!a12);
  a23=(a01/a11);
  a23=(-a23);
  a23=(a15?a23:0);
  a20=(a20?a23:0);
  a20=(a15?a20:0);
  a26=(!a15);
  a09=(a26?a31:0);
  a20=(a20+a09);
  if (res[0]!=0) res[0][51]=a20;
  if (res[0]!=0) res[0][52]=a16;
  a20=casadi_fabs(a16);
  a20=(a19<a20);
  if (res[0]!=0) res[0][53]=a20;
  a09=(a04<a16);
  a37=(!a09);
  a43=(a01/a16);
  a43=(a20?a43:0);
  a37=(a37?a43:0);
  a37=(a20?a37:0);
  a40=(!a20);
  a42=(a40?a31:0);
  a37=(a37+a42);
  if (res[0]!=0) res[0][54]=a37;
  if (res[0]!=0) res[0][55]=a05;
  a37=casadi_fabs(a05);
  a37=(a19<a37);
  if (res[0]!=0) res[0][56]=a37;
  a42=(a04<a05);
  a33=(!a42);
  a39=(a01/a05);
  a39=(a37?a39:0);
  a33=(a33?a39:0);
  a33=(a37?a33:0);
  a36=(!a37);
  a38=(a36?a31:0);
  a33=(a33+a38);
  if (res[0]!=0) res[0][57]=a33;
  if (res[0]!=0) res[0][58]=a10;
  a33=casadi_fabs(a10);
  a19=(a19<a33);
  if (res[0]!=0) res[0][59]=a19;
  a04=(a04<a10);
  a33=(!a04);
  a01=(a01/a10);
  a01=(a19?a01:0);
  a33=(a33?a01:0);
  a33=(a19?a33:0);
  a38=(!a19);
  a31=(a38?a31:0);
  a33=(a33+a31);
  if (res[0]!=0) res[0][60]=a33;
  a12=(a12?a23:0);
  a15=(a15?a12:0);
  a26=(a26?a02:0);
  a15=(a15+a26);
  if (res[0]!=0) res[0][61]=a15;
  a09=(a09?a43:0);
  a20=(a20?a09:0);
  a40=(a40?a02:0);
  a20=(a20+a40);
  if (res[0]!=0) res[0][62]=a20;
  a42=(a42?a39:0);
  a37=(a37?a42:0);
  a36=(a36?a02:0);
  a37=(a37+a36);
  if (res[0]!=0) res[0][63]=a37;
  a04=(a04?a01:0);
  a19=(a19?a04:0);
  a38=(a38?a02:0);
  a19=(a19+a38);
  if (res[0]!=0) res[0][64]=a19;
  a06=sqrt(a06);
  if (res[0]!=0) res[0][65]=a06;
  a19=arg[1]? arg[1][3] : 0;
  a19=(-a19);
  if (res[0]!=0) res[0][66]=a19;
  a27=(1./a27);
  if (res[0]!=0) res[0][67]=a27;
  a24=(1./a24);
  if (res[0]!=0) res[0][68]=a24;
  a18=(1./a18);
  if (res[0]!=0) res[0][69]=a18;
  a03=(1./a03);
  if (res[0]!=0) res[0][70]=a03;
  a14=(1./a14);
  if (res[0]!=0) res[0][71]=a14;
  a25=(1./a25);
  if (res[0]!=0) res[0][72]=a25;
  a22=(1./a22);
  if (res[0]!=0) res[0][73]=a22;
  a21=(1./a21);
  if (res[0]!=0) res[0][74]=a21;
  a07=(1./a07);
  if (res[0]!=0) res[0][75]=a07;
  a17=(1./a17);
  if (res[0]!=0) res[0][76]=a17;
  a00=(1./a00);
  if (res[0]!=0) res[0][77]=a00;
  a13=(1./a13);
  if (res[0]!=0) res[0][78]=a13;
  a13=1.5915494309189535e-01;
  if (res[0]!=0) res[0][79]=a13;
  a11=(1./a11);
  if (res[0]!=0) res[0][80]=a11;
  a16=(1./a16);
  if (res[0]!=0) res[0][81]=a16;
  a05=(1./a05);
  if (res[0]!=0) res[0][82]=a05;
  a10=(1./a10);
  if (res[0]!=0) res[0][83]=a10;
  a06=(1./a06);
  if (res[0]!=0) res[0][84]=a06;
  a06=arg[0]? arg[0][25] : 0;
  a06=(1./a06);
  if (res[0]!=0) res[0][85]=a06;
  return 0;
}

int iris_gazebo_paper_paper_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_paper_kernel_controller_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_paper_kernel_controller_setup_release(int mem) {
}

void iris_gazebo_paper_paper_kernel_controller_setup_incref(void) {
}

void iris_gazebo_paper_paper_kernel_controller_setup_decref(void) {
}

casadi_int iris_gazebo_paper_paper_kernel_controller_setup_n_in(void) { return 3;}

casadi_int iris_gazebo_paper_paper_kernel_controller_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_paper_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* iris_gazebo_paper_paper_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_paper_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int iris_gazebo_paper_paper_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_paper_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


