/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) paper_paper_paper_casadi_ ## ID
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
void paper_paper_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int paper_paper_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int paper_paper_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {25, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {35, 1, 1};
static const casadi_int casadi_s4[3] = {16, 1, 1};
static const casadi_int casadi_s5[3] = {17, 1, 1};
static const casadi_int casadi_s6[3] = {14, 1, 1};
static const casadi_int casadi_s7[3] = {92, 1, 1};

/* paper_paper_paper_kernel_controller:(i0[25],i1,i2[4],i3[35],i4[16],i5,i6[17])->(o0[4],o1) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62;
  a00=5.0000000000000000e-01;
  a01=arg[4]? arg[4][15] : 0;
  a01=(a00<a01);
  a02=arg[3]? arg[3][0] : 0;
  a03=arg[3]? arg[3][34] : 0;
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
  a16=arg[6]? arg[6][0] : 0;
  a17=(a15*a16);
  a18=casadi_sq(a17);
  a13=(a13+a18);
  a13=sqrt(a13);
  a13=(1./a13);
  a18=arg[3]? arg[3][14] : 0;
  a19=arg[6]? arg[6][1] : 0;
  a12=(a12*a19);
  a20=(a18*a12);
  a20=(a13+a20);
  a21=arg[3]? arg[3][10] : 0;
  a14=(a14*a19);
  a22=(a21*a14);
  a20=(a20+a22);
  a22=(a17*a19);
  a23=(a17*a22);
  a20=(a20-a23);
  a24=(a20*a19);
  a24=(a03-a24);
  a25=arg[3]? arg[3][12] : 0;
  a26=(a25*a12);
  a26=(a13+a26);
  a27=arg[3]? arg[3][8] : 0;
  a28=(a27*a14);
  a26=(a26+a28);
  a26=(a26-a23);
  a28=(a26*a19);
  a28=(a03-a28);
  a29=arg[6]? arg[6][2] : 0;
  a28=(a28*a29);
  a30=(a24*a28);
  a31=(a20*a12);
  a18=(a18-a31);
  a31=(a26*a12);
  a25=(a25-a31);
  a25=(a25*a29);
  a31=(a18*a25);
  a30=(a30+a31);
  a31=(a20*a14);
  a31=(a31-a21);
  a21=(a26*a14);
  a21=(a21-a27);
  a21=(a21*a29);
  a27=(a31*a21);
  a30=(a30+a27);
  a27=(a20*a22);
  a27=(a17+a27);
  a32=(a26*a22);
  a32=(a17+a32);
  a32=(a32*a29);
  a33=(a27*a32);
  a30=(a30+a33);
  a33=(a30*a28);
  a24=(a24-a33);
  a33=arg[3]? arg[3][13] : 0;
  a34=(a33*a12);
  a34=(a13+a34);
  a35=arg[3]? arg[3][9] : 0;
  a36=(a35*a14);
  a34=(a34+a36);
  a34=(a34+a23);
  a23=(a34*a19);
  a23=(a03-a23);
  a36=(a23*a28);
  a37=(a34*a12);
  a33=(a33-a37);
  a37=(a33*a25);
  a36=(a36+a37);
  a37=(a34*a14);
  a37=(a37-a35);
  a35=(a37*a21);
  a36=(a36+a35);
  a35=(a34*a22);
  a17=(a17-a35);
  a35=(a17*a32);
  a36=(a36-a35);
  a35=(a36*a28);
  a23=(a23-a35);
  a35=arg[6]? arg[6][3] : 0;
  a23=(a23*a35);
  a38=(a24*a23);
  a39=(a30*a25);
  a18=(a18-a39);
  a39=(a36*a25);
  a33=(a33-a39);
  a33=(a33*a35);
  a39=(a18*a33);
  a38=(a38+a39);
  a39=(a30*a21);
  a31=(a31-a39);
  a39=(a36*a21);
  a37=(a37-a39);
  a37=(a37*a35);
  a39=(a31*a37);
  a38=(a38+a39);
  a39=(a30*a32);
  a39=(a39-a27);
  a27=(a36*a32);
  a17=(a17+a27);
  a17=(a17*a35);
  a27=(a39*a17);
  a38=(a38+a27);
  a27=(a38*a23);
  a24=(a24-a27);
  a27=arg[6]? arg[6][4] : 0;
  a24=(a24*a27);
  a24=(a24*a27);
  a40=(a20*a24);
  a13=(a13-a40);
  a40=(a38*a24);
  a23=(a23-a40);
  a23=(a23*a35);
  a40=(a34*a23);
  a13=(a13-a40);
  a40=(a30*a24);
  a28=(a28-a40);
  a40=(a36*a23);
  a28=(a28-a40);
  a28=(a28*a29);
  a40=(a26*a28);
  a13=(a13-a40);
  a13=(a13*a19);
  a40=(a02*a13);
  a41=arg[4]? arg[4][6] : 0;
  a42=arg[4]? arg[4][5] : 0;
  a43=arg[2]? arg[2][1] : 0;
  a44=arg[0]? arg[0][9] : 0;
  a45=(a08*a44);
  a46=arg[0]? arg[0][6] : 0;
  a47=(a46*a06);
  a45=(a45+a47);
  a45=(2.*a45);
  a45=atan2(a45,a07);
  a43=(a43-a45);
  a42=(a42*a43);
  a43=arg[4]? arg[4][11] : 0;
  a45=(-a43);
  a42=casadi_fmax(a42,a45);
  a42=casadi_fmin(a42,a43);
  a07=arg[0]? arg[0][10] : 0;
  a42=(a42-a07);
  a41=(a41*a42);
  a12=(a12*a41);
  a42=arg[4]? arg[4][8] : 0;
  a07=arg[4]? arg[4][7] : 0;
  a47=arg[2]? arg[2][2] : 0;
  a48=(a46*a08);
  a49=(a06*a44);
  a48=(a48-a49);
  a48=(2.*a48);
  a49=-1.;
  a48=casadi_fmax(a48,a49);
  a48=casadi_fmin(a48,a03);
  a48=asin(a48);
  a47=(a47-a48);
  a07=(a07*a47);
  a07=casadi_fmax(a07,a45);
  a07=casadi_fmin(a07,a43);
  a43=arg[0]? arg[0][11] : 0;
  a07=(a07-a43);
  a42=(a42*a07);
  a14=(a14*a42);
  a12=(a12-a14);
  a14=(a38*a33);
  a18=(a18-a14);
  a18=(a18*a27);
  a18=(a18*a41);
  a14=(a38*a37);
  a31=(a31-a14);
  a31=(a31*a27);
  a31=(a31*a42);
  a18=(a18+a31);
  a18=(a18*a27);
  a31=(a20*a18);
  a12=(a12-a31);
  a33=(a33*a41);
  a37=(a37*a42);
  a33=(a33+a37);
  a37=(a38*a18);
  a33=(a33-a37);
  a33=(a33*a35);
  a37=(a34*a33);
  a12=(a12-a37);
  a25=(a25*a41);
  a21=(a21*a42);
  a25=(a25+a21);
  a21=(a30*a18);
  a25=(a25-a21);
  a21=(a36*a33);
  a25=(a25-a21);
  a25=(a25*a29);
  a21=(a26*a25);
  a12=(a12-a21);
  a12=(a12*a19);
  a21=9.9999999999999998e-13;
  a42=casadi_fmax(a13,a21);
  a41=(a12/a42);
  a37=casadi_fmax(a28,a21);
  a31=(a25/a37);
  a14=casadi_fmin(a41,a31);
  a07=casadi_fmax(a23,a21);
  a43=(a33/a07);
  a14=casadi_fmin(a14,a43);
  a45=casadi_fmax(a24,a21);
  a47=(a18/a45);
  a14=casadi_fmin(a14,a47);
  a41=(a41-a14);
  a48=arg[6]? arg[6][5] : 0;
  a42=(a42*a48);
  a41=(a41*a42);
  a41=casadi_fmax(a03,a41);
  a31=(a31-a14);
  a37=(a37*a48);
  a31=(a31*a37);
  a41=casadi_fmax(a41,a31);
  a43=(a43-a14);
  a07=(a07*a48);
  a43=(a43*a07);
  a41=casadi_fmax(a41,a43);
  a47=(a47-a14);
  a45=(a45*a48);
  a47=(a47*a45);
  a41=casadi_fmax(a41,a47);
  a41=(1./a41);
  a41=casadi_fabs(a41);
  a12=(a41*a12);
  a40=(a40+a12);
  a12=-1.0000000000000000e+30;
  a47=casadi_fabs(a13);
  a47=(a21<a47);
  a45=(a01<a13);
  a48=(!a45);
  a14=arg[6]? arg[6][6] : 0;
  a43=(a11*a14);
  a43=(a47?a43:0);
  a48=(a48?a43:0);
  a48=(a47?a48:0);
  a07=(!a47);
  a31=(a07?a12:0);
  a48=(a48+a31);
  a14=(a40*a14);
  a14=(a47?a14:0);
  a48=(a48-a14);
  a48=casadi_fmax(a12,a48);
  a31=casadi_fabs(a28);
  a31=(a21<a31);
  a37=(a01<a28);
  a42=(!a37);
  a49=arg[6]? arg[6][7] : 0;
  a50=(a11*a49);
  a50=(a31?a50:0);
  a42=(a42?a50:0);
  a42=(a31?a42:0);
  a51=(!a31);
  a52=(a51?a12:0);
  a42=(a42+a52);
  a52=(a02*a28);
  a25=(a41*a25);
  a52=(a52+a25);
  a49=(a52*a49);
  a49=(a31?a49:0);
  a42=(a42-a49);
  a48=casadi_fmax(a48,a42);
  a42=casadi_fabs(a23);
  a42=(a21<a42);
  a25=(a01<a23);
  a53=(!a25);
  a54=arg[6]? arg[6][8] : 0;
  a55=(a11*a54);
  a55=(a42?a55:0);
  a53=(a53?a55:0);
  a53=(a42?a53:0);
  a56=(!a42);
  a57=(a56?a12:0);
  a53=(a53+a57);
  a57=(a02*a23);
  a33=(a41*a33);
  a57=(a57+a33);
  a54=(a57*a54);
  a54=(a42?a54:0);
  a53=(a53-a54);
  a48=casadi_fmax(a48,a53);
  a53=casadi_fabs(a24);
  a53=(a21<a53);
  a33=(a01<a24);
  a58=(!a33);
  a59=arg[6]? arg[6][9] : 0;
  a60=(a11*a59);
  a60=(a53?a60:0);
  a58=(a58?a60:0);
  a58=(a53?a58:0);
  a61=(!a53);
  a62=(a61?a12:0);
  a58=(a58+a62);
  a62=(a02*a24);
  a41=(a41*a18);
  a62=(a62+a41);
  a59=(a62*a59);
  a59=(a53?a59:0);
  a58=(a58-a59);
  a48=casadi_fmax(a48,a58);
  a48=casadi_fmax(a01,a48);
  a58=1.0000000000000000e+30;
  a45=(a45?a43:0);
  a47=(a47?a45:0);
  a07=(a07?a58:0);
  a47=(a47+a07);
  a47=(a47-a14);
  a47=casadi_fmin(a58,a47);
  a37=(a37?a50:0);
  a31=(a31?a37:0);
  a51=(a51?a58:0);
  a31=(a31+a51);
  a31=(a31-a49);
  a47=casadi_fmin(a47,a31);
  a25=(a25?a55:0);
  a42=(a42?a25:0);
  a56=(a56?a58:0);
  a42=(a42+a56);
  a42=(a42-a54);
  a47=casadi_fmin(a47,a42);
  a33=(a33?a60:0);
  a53=(a53?a33:0);
  a61=(a61?a58:0);
  a53=(a53+a61);
  a53=(a53-a59);
  a47=casadi_fmin(a47,a53);
  a48=casadi_fmin(a48,a47);
  a13=(a48*a13);
  a40=(a40+a13);
  a13=arg[4]? arg[4][10] : 0;
  a47=arg[4]? arg[4][9] : 0;
  a53=arg[2]? arg[2][3] : 0;
  a06=(a06*a08);
  a46=(a46*a44);
  a06=(a06+a46);
  a06=(2.*a06);
  a44=casadi_sq(a44);
  a09=(a09+a44);
  a09=(2.*a09);
  a09=(a03-a09);
  a06=atan2(a06,a09);
  a53=(a53-a06);
  a06=6.2831853071795862e+00;
  a09=3.1415926535897931e+00;
  a09=(a53+a09);
  a09=(a09/a06);
  a09=floor(a09);
  a06=(a06*a09);
  a53=(a53-a06);
  a47=(a47*a53);
  a53=arg[4]? arg[4][12] : 0;
  a06=(-a53);
  a47=casadi_fmax(a47,a06);
  a47=casadi_fmin(a47,a53);
  a53=arg[0]? arg[0][12] : 0;
  a47=(a47-a53);
  a13=(a13*a47);
  a47=arg[4]? arg[4][13] : 0;
  a53=(-a47);
  a13=casadi_fmax(a13,a53);
  a13=casadi_fmin(a13,a47);
  a47=(a38*a17);
  a39=(a39-a47);
  a39=(a39*a27);
  a39=(a39*a27);
  a20=(a20*a39);
  a22=(a22-a20);
  a38=(a38*a39);
  a17=(a17-a38);
  a17=(a17*a35);
  a34=(a34*a17);
  a22=(a22-a34);
  a30=(a30*a39);
  a32=(a32+a30);
  a36=(a36*a17);
  a32=(a32+a36);
  a32=(a32*a29);
  a26=(a26*a32);
  a22=(a22+a26);
  a22=(a22*a19);
  a19=casadi_fabs(a22);
  a19=(a21<a19);
  a26=(a01<a22);
  a29=(!a26);
  a36=arg[6]? arg[6][10] : 0;
  a30=(a11*a36);
  a30=(a19?a30:0);
  a29=(a29?a30:0);
  a29=(a19?a29:0);
  a34=(!a19);
  a35=(a34?a12:0);
  a29=(a29+a35);
  a36=(a40*a36);
  a36=(a19?a36:0);
  a29=(a29-a36);
  a29=casadi_fmax(a12,a29);
  a35=casadi_fabs(a32);
  a35=(a21<a35);
  a38=(-a32);
  a38=(a01<a38);
  a20=(!a38);
  a27=arg[6]? arg[6][11] : 0;
  a47=(a11*a27);
  a47=(-a47);
  a47=(a35?a47:0);
  a20=(a20?a47:0);
  a20=(a35?a20:0);
  a53=(!a35);
  a06=(a53?a12:0);
  a20=(a20+a06);
  a28=(a48*a28);
  a52=(a52+a28);
  a27=(a52*a27);
  a27=(-a27);
  a27=(a35?a27:0);
  a20=(a20-a27);
  a29=casadi_fmax(a29,a20);
  a20=casadi_fabs(a17);
  a20=(a21<a20);
  a28=(a01<a17);
  a06=(!a28);
  a09=arg[6]? arg[6][12] : 0;
  a44=(a11*a09);
  a44=(a20?a44:0);
  a06=(a06?a44:0);
  a06=(a20?a06:0);
  a46=(!a20);
  a08=(a46?a12:0);
  a06=(a06+a08);
  a23=(a48*a23);
  a57=(a57+a23);
  a09=(a57*a09);
  a09=(a20?a09:0);
  a06=(a06-a09);
  a29=casadi_fmax(a29,a06);
  a06=casadi_fabs(a39);
  a21=(a21<a06);
  a06=(a01<a39);
  a23=(!a06);
  a08=arg[6]? arg[6][13] : 0;
  a59=(a11*a08);
  a59=(a21?a59:0);
  a23=(a23?a59:0);
  a23=(a21?a23:0);
  a61=(!a21);
  a12=(a61?a12:0);
  a23=(a23+a12);
  a48=(a48*a24);
  a62=(a62+a48);
  a08=(a62*a08);
  a08=(a21?a08:0);
  a23=(a23-a08);
  a29=casadi_fmax(a29,a23);
  a29=casadi_fmin(a29,a01);
  a13=casadi_fmax(a13,a29);
  a26=(a26?a30:0);
  a19=(a19?a26:0);
  a34=(a34?a58:0);
  a19=(a19+a34);
  a19=(a19-a36);
  a19=casadi_fmin(a58,a19);
  a38=(a38?a47:0);
  a35=(a35?a38:0);
  a53=(a53?a58:0);
  a35=(a35+a53);
  a35=(a35-a27);
  a19=casadi_fmin(a19,a35);
  a28=(a28?a44:0);
  a20=(a20?a28:0);
  a46=(a46?a58:0);
  a20=(a20+a46);
  a20=(a20-a09);
  a19=casadi_fmin(a19,a20);
  a06=(a06?a59:0);
  a21=(a21?a06:0);
  a61=(a61?a58:0);
  a21=(a21+a61);
  a21=(a21-a08);
  a19=casadi_fmin(a19,a21);
  a19=casadi_fmax(a19,a01);
  a13=casadi_fmin(a13,a19);
  a22=(a13*a22);
  a40=(a40+a22);
  a40=casadi_fmax(a40,a01);
  a40=casadi_fmin(a40,a11);
  a40=casadi_fmax(a40,a01);
  a22=sqrt(a40);
  a19=arg[6]? arg[6][14] : 0;
  a21=(a22*a19);
  a08=arg[6]? arg[6][15] : 0;
  a21=(a21*a08);
  a61=arg[3]? arg[3][27] : 0;
  a58=arg[3]? arg[3][25] : 0;
  a06=arg[3]? arg[3][29] : 0;
  a06=(a58*a06);
  a59=arg[6]? arg[6][16] : 0;
  a06=(a06*a59);
  a61=(a61+a06);
  a15=(a58*a15);
  a22=(a15*a22);
  a22=(a22*a19);
  a22=(a22*a59);
  a22=(a61+a22);
  a06=arg[3]? arg[3][30] : 0;
  a06=(a06*a58);
  a06=(a06*a59);
  a58=arg[3]? arg[3][31] : 0;
  a58=casadi_sq(a58);
  a40=(a40*a16);
  a40=(a58+a40);
  a40=sqrt(a40);
  a40=(a06/a40);
  a22=(a22+a40);
  a21=(a21*a22);
  a21=casadi_fmax(a21,a01);
  a21=casadi_fmin(a21,a03);
  if (res[0]!=0) res[0][0]=a21;
  a32=(a13*a32);
  a52=(a52-a32);
  a52=casadi_fmax(a52,a01);
  a52=casadi_fmin(a52,a11);
  a52=casadi_fmax(a52,a01);
  a32=sqrt(a52);
  a21=(a32*a19);
  a21=(a21*a08);
  a32=(a15*a32);
  a32=(a32*a19);
  a32=(a32*a59);
  a32=(a61+a32);
  a52=(a52*a16);
  a52=(a58+a52);
  a52=sqrt(a52);
  a52=(a06/a52);
  a32=(a32+a52);
  a21=(a21*a32);
  a21=casadi_fmax(a21,a01);
  a21=casadi_fmin(a21,a03);
  if (res[0]!=0) res[0][1]=a21;
  a17=(a13*a17);
  a57=(a57+a17);
  a57=casadi_fmax(a57,a01);
  a57=casadi_fmin(a57,a11);
  a57=casadi_fmax(a57,a01);
  a17=sqrt(a57);
  a21=(a17*a19);
  a21=(a21*a08);
  a17=(a15*a17);
  a17=(a17*a19);
  a17=(a17*a59);
  a17=(a61+a17);
  a57=(a57*a16);
  a57=(a58+a57);
  a57=sqrt(a57);
  a57=(a06/a57);
  a17=(a17+a57);
  a21=(a21*a17);
  a21=casadi_fmax(a21,a01);
  a21=casadi_fmin(a21,a03);
  if (res[0]!=0) res[0][2]=a21;
  a13=(a13*a39);
  a62=(a62+a13);
  a62=casadi_fmax(a62,a01);
  a62=casadi_fmin(a62,a11);
  a62=casadi_fmax(a62,a01);
  a11=sqrt(a62);
  a13=(a11*a19);
  a13=(a13*a08);
  a15=(a15*a11);
  a15=(a15*a19);
  a15=(a15*a59);
  a61=(a61+a15);
  a62=(a62*a16);
  a58=(a58+a62);
  a58=sqrt(a58);
  a06=(a06/a58);
  a61=(a61+a06);
  a13=(a13*a61);
  a13=casadi_fmax(a13,a01);
  a13=casadi_fmin(a13,a03);
  if (res[0]!=0) res[0][3]=a13;
  a10=(a10<=a00);
  a13=(a00<=a01);
  a10=(a10||a13);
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

int paper_paper_paper_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int paper_paper_paper_kernel_controller_checkout(void) {
  return 0;
}

void paper_paper_paper_kernel_controller_release(int mem) {
}

void paper_paper_paper_kernel_controller_incref(void) {
}

void paper_paper_paper_kernel_controller_decref(void) {
}

casadi_int paper_paper_paper_kernel_controller_n_in(void) { return 7;}

casadi_int paper_paper_paper_kernel_controller_n_out(void) { return 2;}

casadi_real paper_paper_paper_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_controller_name_in(casadi_int i) {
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

const char* paper_paper_paper_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* paper_paper_paper_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int paper_paper_paper_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_paper_paper_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_paper_paper_kernel_controller_reciprocals:(i0[35],i1[16])->(o0[17]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=arg[0]? arg[0][22] : 0;
  a01=(1./a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=1.;
  a02=arg[0]? arg[0][11] : 0;
  a03=casadi_sq(a02);
  a03=(a01+a03);
  a04=arg[0]? arg[0][7] : 0;
  a05=casadi_sq(a04);
  a03=(a03+a05);
  a05=arg[0]? arg[0][23] : 0;
  a05=(a05/a00);
  a06=casadi_sq(a05);
  a03=(a03+a06);
  a03=sqrt(a03);
  a06=(1./a03);
  if (res[0]!=0) res[0][1]=a06;
  a06=(1./a03);
  a07=arg[0]? arg[0][12] : 0;
  a02=(a02/a03);
  a08=(a07*a02);
  a08=(a06+a08);
  a09=arg[0]? arg[0][8] : 0;
  a04=(a04/a03);
  a10=(a09*a04);
  a08=(a08+a10);
  a10=(a05/a03);
  a11=(a05*a10);
  a08=(a08-a11);
  a12=(a08/a03);
  a12=(a01-a12);
  a13=casadi_sq(a12);
  a14=(a08*a02);
  a07=(a07-a14);
  a14=casadi_sq(a07);
  a13=(a13+a14);
  a14=(a08*a04);
  a14=(a14-a09);
  a09=casadi_sq(a14);
  a13=(a13+a09);
  a09=(a08*a10);
  a09=(a05+a09);
  a15=casadi_sq(a09);
  a13=(a13+a15);
  a13=sqrt(a13);
  a15=(1./a13);
  if (res[0]!=0) res[0][2]=a15;
  a15=arg[0]? arg[0][13] : 0;
  a16=(a15*a02);
  a16=(a06+a16);
  a17=arg[0]? arg[0][9] : 0;
  a18=(a17*a04);
  a16=(a16+a18);
  a16=(a16+a11);
  a18=(a16/a03);
  a18=(a01-a18);
  a12=(a12/a13);
  a19=(a18*a12);
  a20=(a16*a02);
  a15=(a15-a20);
  a07=(a07/a13);
  a20=(a15*a07);
  a19=(a19+a20);
  a20=(a16*a04);
  a20=(a20-a17);
  a14=(a14/a13);
  a17=(a20*a14);
  a19=(a19+a17);
  a17=(a16*a10);
  a17=(a05-a17);
  a09=(a09/a13);
  a21=(a17*a09);
  a19=(a19-a21);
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
  a17=(a17+a22);
  a22=casadi_sq(a17);
  a21=(a21+a22);
  a21=sqrt(a21);
  a22=(1./a21);
  if (res[0]!=0) res[0][3]=a22;
  a22=arg[0]? arg[0][14] : 0;
  a23=(a22*a02);
  a23=(a06+a23);
  a24=arg[0]? arg[0][10] : 0;
  a25=(a24*a04);
  a23=(a23+a25);
  a23=(a23-a11);
  a11=(a23/a03);
  a01=(a01-a11);
  a11=(a01*a12);
  a02=(a23*a02);
  a22=(a22-a02);
  a02=(a22*a07);
  a11=(a11+a02);
  a04=(a23*a04);
  a04=(a04-a24);
  a24=(a04*a14);
  a11=(a11+a24);
  a24=(a23*a10);
  a05=(a05+a24);
  a24=(a05*a09);
  a11=(a11+a24);
  a24=(a11*a12);
  a01=(a01-a24);
  a18=(a18/a21);
  a24=(a01*a18);
  a07=(a11*a07);
  a22=(a22-a07);
  a15=(a15/a21);
  a07=(a22*a15);
  a24=(a24+a07);
  a14=(a11*a14);
  a04=(a04-a14);
  a20=(a20/a21);
  a14=(a04*a20);
  a24=(a24+a14);
  a14=(a11*a09);
  a14=(a14-a05);
  a17=(a17/a21);
  a05=(a14*a17);
  a24=(a24+a05);
  a05=(a24*a18);
  a01=(a01-a05);
  a05=casadi_sq(a01);
  a15=(a24*a15);
  a22=(a22-a15);
  a22=casadi_sq(a22);
  a05=(a05+a22);
  a20=(a24*a20);
  a04=(a04-a20);
  a04=casadi_sq(a04);
  a05=(a05+a04);
  a04=(a24*a17);
  a14=(a14-a04);
  a04=casadi_sq(a14);
  a05=(a05+a04);
  a05=sqrt(a05);
  a04=(1./a05);
  if (res[0]!=0) res[0][4]=a04;
  a04=arg[1]? arg[1][14] : 0;
  a04=(1./a04);
  if (res[0]!=0) res[0][5]=a04;
  a01=(a01/a05);
  a01=(a01/a05);
  a04=(a23*a01);
  a06=(a06-a04);
  a04=(a24*a01);
  a18=(a18-a04);
  a18=(a18/a21);
  a04=(a16*a18);
  a06=(a06-a04);
  a04=(a11*a01);
  a12=(a12-a04);
  a04=(a19*a18);
  a12=(a12-a04);
  a12=(a12/a13);
  a04=(a08*a12);
  a06=(a06-a04);
  a06=(a06/a03);
  a06=(1./a06);
  if (res[0]!=0) res[0][6]=a06;
  a12=(1./a12);
  if (res[0]!=0) res[0][7]=a12;
  a18=(1./a18);
  if (res[0]!=0) res[0][8]=a18;
  a01=(1./a01);
  if (res[0]!=0) res[0][9]=a01;
  a14=(a14/a05);
  a14=(a14/a05);
  a23=(a23*a14);
  a10=(a10-a23);
  a24=(a24*a14);
  a17=(a17-a24);
  a17=(a17/a21);
  a16=(a16*a17);
  a10=(a10-a16);
  a11=(a11*a14);
  a09=(a09+a11);
  a19=(a19*a17);
  a09=(a09+a19);
  a09=(a09/a13);
  a08=(a08*a09);
  a10=(a10+a08);
  a10=(a10/a03);
  a10=(1./a10);
  if (res[0]!=0) res[0][10]=a10;
  a09=(1./a09);
  if (res[0]!=0) res[0][11]=a09;
  a17=(1./a17);
  if (res[0]!=0) res[0][12]=a17;
  a14=(1./a14);
  if (res[0]!=0) res[0][13]=a14;
  a00=sqrt(a00);
  a00=(1./a00);
  if (res[0]!=0) res[0][14]=a00;
  a00=arg[0]? arg[0][32] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][15]=a00;
  a00=arg[0]? arg[0][28] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][16]=a00;
  return 0;
}

int paper_paper_paper_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void paper_paper_paper_kernel_controller_reciprocals_release(int mem) {
}

void paper_paper_paper_kernel_controller_reciprocals_incref(void) {
}

void paper_paper_paper_kernel_controller_reciprocals_decref(void) {
}

casadi_int paper_paper_paper_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int paper_paper_paper_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real paper_paper_paper_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int paper_paper_paper_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_paper_paper_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_paper_paper_kernel_ground:(x[25])->(x_ground[25]) */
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

int paper_paper_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_ground_checkout(void) {
  return 0;
}

void paper_paper_paper_kernel_ground_release(int mem) {
}

void paper_paper_paper_kernel_ground_incref(void) {
}

void paper_paper_paper_kernel_ground_decref(void) {
}

casadi_int paper_paper_paper_kernel_ground_n_in(void) { return 1;}

casadi_int paper_paper_paper_kernel_ground_n_out(void) { return 1;}

casadi_real paper_paper_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int paper_paper_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_paper_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_paper_paper_kernel_dynamics_setup:(i0[35])->(o0[14]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int paper_paper_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void paper_paper_paper_kernel_dynamics_setup_release(int mem) {
}

void paper_paper_paper_kernel_dynamics_setup_incref(void) {
}

void paper_paper_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int paper_paper_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int paper_paper_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real paper_paper_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int paper_paper_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_paper_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* paper_paper_paper_kernel_controller_setup:(i0[35],i1[16],i2)->(o0[92]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][34] : 0;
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
  a07=(a05/a06);
  a08=casadi_sq(a07);
  a03=(a03+a08);
  a03=sqrt(a03);
  a08=(1./a03);
  a09=arg[0]? arg[0][14] : 0;
  a02=(a02/a03);
  a10=(a09*a02);
  a10=(a08+a10);
  a11=arg[0]? arg[0][10] : 0;
  a04=(a04/a03);
  a12=(a11*a04);
  a10=(a10+a12);
  a12=(a07/a03);
  a13=(a07*a12);
  a10=(a10-a13);
  a14=(a10/a03);
  a14=(a00-a14);
  a15=arg[0]? arg[0][12] : 0;
  a16=(a15*a02);
  a16=(a08+a16);
  a17=arg[0]? arg[0][8] : 0;
  a18=(a17*a04);
  a16=(a16+a18);
  a16=(a16-a13);
  a18=(a16/a03);
  a18=(a00-a18);
  a19=casadi_sq(a18);
  a20=(a16*a02);
  a15=(a15-a20);
  a20=casadi_sq(a15);
  a19=(a19+a20);
  a20=(a16*a04);
  a20=(a20-a17);
  a17=casadi_sq(a20);
  a19=(a19+a17);
  a17=(a16*a12);
  a17=(a07+a17);
  a21=casadi_sq(a17);
  a19=(a19+a21);
  a19=sqrt(a19);
  a18=(a18/a19);
  a21=(a14*a18);
  a22=(a10*a02);
  a09=(a09-a22);
  a15=(a15/a19);
  a22=(a09*a15);
  a21=(a21+a22);
  a22=(a10*a04);
  a22=(a22-a11);
  a20=(a20/a19);
  a11=(a22*a20);
  a21=(a21+a11);
  a11=(a10*a12);
  a11=(a07+a11);
  a17=(a17/a19);
  a23=(a11*a17);
  a21=(a21+a23);
  a23=(a21*a18);
  a14=(a14-a23);
  a23=arg[0]? arg[0][13] : 0;
  a24=(a23*a02);
  a24=(a08+a24);
  a25=arg[0]? arg[0][9] : 0;
  a26=(a25*a04);
  a24=(a24+a26);
  a24=(a24+a13);
  a13=(a24/a03);
  a00=(a00-a13);
  a13=(a00*a18);
  a26=(a24*a02);
  a23=(a23-a26);
  a26=(a23*a15);
  a13=(a13+a26);
  a26=(a24*a04);
  a26=(a26-a25);
  a25=(a26*a20);
  a13=(a13+a25);
  a25=(a24*a12);
  a07=(a07-a25);
  a25=(a07*a17);
  a13=(a13-a25);
  a25=(a13*a18);
  a00=(a00-a25);
  a25=casadi_sq(a00);
  a27=(a13*a15);
  a23=(a23-a27);
  a27=casadi_sq(a23);
  a25=(a25+a27);
  a27=(a13*a20);
  a26=(a26-a27);
  a27=casadi_sq(a26);
  a25=(a25+a27);
  a27=(a13*a17);
  a07=(a07+a27);
  a27=casadi_sq(a07);
  a25=(a25+a27);
  a25=sqrt(a25);
  a00=(a00/a25);
  a27=(a14*a00);
  a28=(a21*a15);
  a09=(a09-a28);
  a23=(a23/a25);
  a28=(a09*a23);
  a27=(a27+a28);
  a28=(a21*a20);
  a22=(a22-a28);
  a26=(a26/a25);
  a28=(a22*a26);
  a27=(a27+a28);
  a28=(a21*a17);
  a28=(a28-a11);
  a07=(a07/a25);
  a11=(a28*a07);
  a27=(a27+a11);
  a11=(a27*a00);
  a14=(a14-a11);
  a11=casadi_sq(a14);
  a29=(a27*a23);
  a09=(a09-a29);
  a29=casadi_sq(a09);
  a11=(a11+a29);
  a29=(a27*a26);
  a22=(a22-a29);
  a29=casadi_sq(a22);
  a11=(a11+a29);
  a29=(a27*a07);
  a28=(a28-a29);
  a29=casadi_sq(a28);
  a11=(a11+a29);
  a11=sqrt(a11);
  a14=(a14/a11);
  a14=(a14/a11);
  a29=(a10*a14);
  a08=(a08-a29);
  a29=(a27*a14);
  a00=(a00-a29);
  a00=(a00/a25);
  a29=(a24*a00);
  a08=(a08-a29);
  a29=(a21*a14);
  a18=(a18-a29);
  a29=(a13*a00);
  a18=(a18-a29);
  a18=(a18/a19);
  a29=(a16*a18);
  a08=(a08-a29);
  a08=(a08/a03);
  if (res[0]!=0) res[0][4]=a08;
  a29=arg[1]? arg[1][11] : 0;
  a29=(-a29);
  if (res[0]!=0) res[0][5]=a29;
  if (res[0]!=0) res[0][6]=a02;
  if (res[0]!=0) res[0][7]=a04;
  a09=(a09/a11);
  if (res[0]!=0) res[0][8]=a09;
  a22=(a22/a11);
  if (res[0]!=0) res[0][9]=a22;
  if (res[0]!=0) res[0][10]=a11;
  if (res[0]!=0) res[0][11]=a10;
  if (res[0]!=0) res[0][12]=a23;
  if (res[0]!=0) res[0][13]=a26;
  if (res[0]!=0) res[0][14]=a27;
  if (res[0]!=0) res[0][15]=a25;
  if (res[0]!=0) res[0][16]=a24;
  if (res[0]!=0) res[0][17]=a15;
  if (res[0]!=0) res[0][18]=a20;
  if (res[0]!=0) res[0][19]=a21;
  if (res[0]!=0) res[0][20]=a13;
  if (res[0]!=0) res[0][21]=a19;
  if (res[0]!=0) res[0][22]=a16;
  if (res[0]!=0) res[0][23]=a03;
  a20=9.9999999999999998e-13;
  a15=casadi_fmax(a08,a20);
  if (res[0]!=0) res[0][24]=a15;
  a26=casadi_fmax(a18,a20);
  if (res[0]!=0) res[0][25]=a26;
  a23=casadi_fmax(a00,a20);
  if (res[0]!=0) res[0][26]=a23;
  a22=casadi_fmax(a14,a20);
  if (res[0]!=0) res[0][27]=a22;
  a09=(a15/a01);
  if (res[0]!=0) res[0][28]=a09;
  a09=(a26/a01);
  if (res[0]!=0) res[0][29]=a09;
  a09=(a23/a01);
  if (res[0]!=0) res[0][30]=a09;
  a09=(a22/a01);
  if (res[0]!=0) res[0][31]=a09;
  a09=casadi_fabs(a08);
  a09=(a20<a09);
  if (res[0]!=0) res[0][32]=a09;
  a04=0.;
  a02=(a04<a08);
  a29=(!a02);
  a30=(a01/a08);
  a30=(a09?a30:0);
  a29=(a29?a30:0);
  a29=(a09?a29:0);
  a31=(!a09);
  a32=-1.0000000000000000e+30;
  a33=(a31?a32:0);
  a29=(a29+a33);
  if (res[0]!=0) res[0][33]=a29;
  if (res[0]!=0) res[0][34]=a18;
  a29=casadi_fabs(a18);
  a29=(a20<a29);
  if (res[0]!=0) res[0][35]=a29;
  a33=(a04<a18);
  a34=(!a33);
  a35=(a01/a18);
  a35=(a29?a35:0);
  a34=(a34?a35:0);
  a34=(a29?a34:0);
  a36=(!a29);
  a37=(a36?a32:0);
  a34=(a34+a37);
  if (res[0]!=0) res[0][36]=a34;
  if (res[0]!=0) res[0][37]=a00;
  a34=casadi_fabs(a00);
  a34=(a20<a34);
  if (res[0]!=0) res[0][38]=a34;
  a37=(a04<a00);
  a38=(!a37);
  a39=(a01/a00);
  a39=(a34?a39:0);
  a38=(a38?a39:0);
  a38=(a34?a38:0);
  a40=(!a34);
  a41=(a40?a32:0);
  a38=(a38+a41);
  if (res[0]!=0) res[0][39]=a38;
  if (res[0]!=0) res[0][40]=a14;
  a38=casadi_fabs(a14);
  a38=(a20<a38);
  if (res[0]!=0) res[0][41]=a38;
  a41=(a04<a14);
  a42=(!a41);
  a43=(a01/a14);
  a43=(a38?a43:0);
  a42=(a42?a43:0);
  a42=(a38?a42:0);
  a44=(!a38);
  a45=(a44?a32:0);
  a42=(a42+a45);
  if (res[0]!=0) res[0][42]=a42;
  a02=(a02?a30:0);
  a09=(a09?a02:0);
  a02=1.0000000000000000e+30;
  a31=(a31?a02:0);
  a09=(a09+a31);
  if (res[0]!=0) res[0][43]=a09;
  a33=(a33?a35:0);
  a29=(a29?a33:0);
  a36=(a36?a02:0);
  a29=(a29+a36);
  if (res[0]!=0) res[0][44]=a29;
  a37=(a37?a39:0);
  a34=(a34?a37:0);
  a40=(a40?a02:0);
  a34=(a34+a40);
  if (res[0]!=0) res[0][45]=a34;
  a41=(a41?a43:0);
  a38=(a38?a41:0);
  a44=(a44?a02:0);
  a38=(a38+a44);
  if (res[0]!=0) res[0][46]=a38;
  a38=arg[1]? arg[1][12] : 0;
  a38=(-a38);
  if (res[0]!=0) res[0][47]=a38;
  a38=arg[1]? arg[1][13] : 0;
  a38=(-a38);
  if (res[0]!=0) res[0][48]=a38;
  a28=(a28/a11);
  a28=(a28/a11);
  a10=(a10*a28);
  a12=(a12-a10);
  a27=(a27*a28);
  a07=(a07-a27);
  a07=(a07/a25);
  a24=(a24*a07);
  a12=(a12-a24);
  a21=(a21*a28);
  a17=(a17+a21);
  a13=(a13*a07);
  a17=(a17+a13);
  a17=(a17/a19);
  a16=(a16*a17);
  a12=(a12+a16);
  a12=(a12/a03);
  if (res[0]!=0) res[0][49]=a12;
  a16=casadi_fabs(a12);
  a16=(a20<a16);
  if (res[0]!=0) res[0][50]=a16;
  a13=(a04<a12);
  a21=(!a13);
  a24=(a01/a12);
  a24=(a16?a24:0);
  a21=(a21?a24:0);
  a21=(a16?a21:0);
  a27=(!a16);
  a10=(a27?a32:0);
  a21=(a21+a10);
  if (res[0]!=0) res[0][51]=a21;
  if (res[0]!=0) res[0][52]=a17;
  a21=casadi_fabs(a17);
  a21=(a20<a21);
  if (res[0]!=0) res[0][53]=a21;
  a10=(-a17);
  a10=(a04<a10);
  a38=(!a10);
  a44=(a01/a17);
  a44=(-a44);
  a44=(a21?a44:0);
  a38=(a38?a44:0);
  a38=(a21?a38:0);
  a41=(!a21);
  a43=(a41?a32:0);
  a38=(a38+a43);
  if (res[0]!=0) res[0][54]=a38;
  if (res[0]!=0) res[0][55]=a07;
  a38=casadi_fabs(a07);
  a38=(a20<a38);
  if (res[0]!=0) res[0][56]=a38;
  a43=(a04<a07);
  a34=(!a43);
  a40=(a01/a07);
  a40=(a38?a40:0);
  a34=(a34?a40:0);
  a34=(a38?a34:0);
  a37=(!a38);
  a39=(a37?a32:0);
  a34=(a34+a39);
  if (res[0]!=0) res[0][57]=a34;
  if (res[0]!=0) res[0][58]=a28;
  a34=casadi_fabs(a28);
  a20=(a20<a34);
  if (res[0]!=0) res[0][59]=a20;
  a04=(a04<a28);
  a34=(!a04);
  a01=(a01/a28);
  a01=(a20?a01:0);
  a34=(a34?a01:0);
  a34=(a20?a34:0);
  a39=(!a20);
  a32=(a39?a32:0);
  a34=(a34+a32);
  if (res[0]!=0) res[0][60]=a34;
  a13=(a13?a24:0);
  a16=(a16?a13:0);
  a27=(a27?a02:0);
  a16=(a16+a27);
  if (res[0]!=0) res[0][61]=a16;
  a10=(a10?a44:0);
  a21=(a21?a10:0);
  a41=(a41?a02:0);
  a21=(a21+a41);
  if (res[0]!=0) res[0][62]=a21;
  a43=(a43?a40:0);
  a38=(a38?a43:0);
  a37=(a37?a02:0);
  a38=(a38+a37);
  if (res[0]!=0) res[0][63]=a38;
  a04=(a04?a01:0);
  a20=(a20?a04:0);
  a39=(a39?a02:0);
  a20=(a20+a39);
  if (res[0]!=0) res[0][64]=a20;
  a20=sqrt(a06);
  if (res[0]!=0) res[0][65]=a20;
  a39=arg[0]? arg[0][25] : 0;
  a05=(a39*a05);
  if (res[0]!=0) res[0][66]=a05;
  a05=arg[0]? arg[0][27] : 0;
  a02=arg[0]? arg[0][29] : 0;
  a02=(a39*a02);
  a04=arg[0]? arg[0][28] : 0;
  a02=(a02/a04);
  a05=(a05+a02);
  if (res[0]!=0) res[0][67]=a05;
  a05=arg[0]? arg[0][31] : 0;
  a05=casadi_sq(a05);
  if (res[0]!=0) res[0][68]=a05;
  a05=arg[0]? arg[0][30] : 0;
  a05=(a05*a39);
  a05=(a05/a04);
  if (res[0]!=0) res[0][69]=a05;
  a05=arg[1]? arg[1][3] : 0;
  a05=(-a05);
  if (res[0]!=0) res[0][70]=a05;
  a11=(1./a11);
  if (res[0]!=0) res[0][71]=a11;
  a25=(1./a25);
  if (res[0]!=0) res[0][72]=a25;
  a19=(1./a19);
  if (res[0]!=0) res[0][73]=a19;
  a03=(1./a03);
  if (res[0]!=0) res[0][74]=a03;
  a15=(1./a15);
  if (res[0]!=0) res[0][75]=a15;
  a26=(1./a26);
  if (res[0]!=0) res[0][76]=a26;
  a23=(1./a23);
  if (res[0]!=0) res[0][77]=a23;
  a22=(1./a22);
  if (res[0]!=0) res[0][78]=a22;
  a08=(1./a08);
  if (res[0]!=0) res[0][79]=a08;
  a18=(1./a18);
  if (res[0]!=0) res[0][80]=a18;
  a00=(1./a00);
  if (res[0]!=0) res[0][81]=a00;
  a14=(1./a14);
  if (res[0]!=0) res[0][82]=a14;
  a14=1.5915494309189535e-01;
  if (res[0]!=0) res[0][83]=a14;
  a12=(1./a12);
  if (res[0]!=0) res[0][84]=a12;
  a17=(1./a17);
  if (res[0]!=0) res[0][85]=a17;
  a07=(1./a07);
  if (res[0]!=0) res[0][86]=a07;
  a28=(1./a28);
  if (res[0]!=0) res[0][87]=a28;
  a20=(1./a20);
  if (res[0]!=0) res[0][88]=a20;
  a20=arg[0]? arg[0][32] : 0;
  a20=(1./a20);
  if (res[0]!=0) res[0][89]=a20;
  a04=(1./a04);
  if (res[0]!=0) res[0][90]=a04;
  a06=(1./a06);
  if (res[0]!=0) res[0][91]=a06;
  return 0;
}

int paper_paper_paper_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int paper_paper_paper_kernel_controller_setup_checkout(void) {
  return 0;
}

void paper_paper_paper_kernel_controller_setup_release(int mem) {
}

void paper_paper_paper_kernel_controller_setup_incref(void) {
}

void paper_paper_paper_kernel_controller_setup_decref(void) {
}

casadi_int paper_paper_paper_kernel_controller_setup_n_in(void) { return 3;}

casadi_int paper_paper_paper_kernel_controller_setup_n_out(void) { return 1;}

casadi_real paper_paper_paper_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* paper_paper_paper_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* paper_paper_paper_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int paper_paper_paper_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int paper_paper_paper_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


