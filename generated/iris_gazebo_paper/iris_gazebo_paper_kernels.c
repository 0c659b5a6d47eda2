/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) iris_gazebo_paper_casadi_ ## ID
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
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sign CASADI_PREFIX(sign)
#define casadi_sq CASADI_PREFIX(sq)

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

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

casadi_real casadi_sign(casadi_real x) { return x<0 ? -1 : x>0 ? 1 : x;}

/* Configuration this file was compiled with */
void iris_gazebo_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int iris_gazebo_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int iris_gazebo_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {17, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {3, 1, 1};
static const casadi_int casadi_s3[3] = {36, 1, 1};
static const casadi_int casadi_s4[3] = {5, 1, 1};
static const casadi_int casadi_s5[3] = {17, 17, 1};
static const casadi_int casadi_s6[3] = {17, 4, 1};
static const casadi_int casadi_s7[3] = {4, 4, 1};
static const casadi_int casadi_s8[3] = {1, 1, 1};
static const casadi_int casadi_s9[3] = {12, 1, 1};
static const casadi_int casadi_s10[3] = {13, 1, 1};

/* iris_gazebo_paper_kernel_dynamics:(i0[17],i1[4],i2[3],i3[36],i4[5])->(o0[17]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  a31=arg[4]? arg[4][0] : 0;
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
  a19=arg[4]? arg[4][1] : 0;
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
  a27=arg[3]? arg[3][30] : 0;
  a01=arg[3]? arg[3][0] : 0;
  a27=(a27*a01);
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
  a09=arg[3]? arg[3][4] : 0;
  a19=arg[3]? arg[3][6] : 0;
  a14=(a09*a19);
  a20=arg[3]? arg[3][5] : 0;
  a15=arg[3]? arg[3][2] : 0;
  a11=(a20*a15);
  a14=(a14-a11);
  a11=arg[3]? arg[3][1] : 0;
  a27=(a11*a29);
  a12=(a09*a25);
  a27=(a27+a12);
  a12=(a20*a31);
  a27=(a27+a12);
  a12=(a27*a25);
  a01=arg[3]? arg[3][23] : 0;
  a04=(a04*a01);
  a12=(a12-a04);
  a26=(a26*a01);
  a12=(a12-a26);
  a26=(a00*a24);
  a12=(a12-a26);
  a26=(a48*a34);
  a12=(a12-a26);
  a26=(a52*a39);
  a12=(a12-a26);
  a26=(a56*a40);
  a12=(a12-a26);
  a26=(a09*a29);
  a04=(a15*a25);
  a26=(a26+a04);
  a04=(a19*a31);
  a26=(a26+a04);
  a04=(a26*a29);
  a12=(a12-a04);
  a38=(a38*a01);
  a38=(a38*a36);
  a12=(a12+a38);
  a43=(a43*a01);
  a43=(a43*a41);
  a12=(a12+a43);
  a18=(a18*a21);
  a18=(a18*a03);
  a18=(a18*a28);
  a12=(a12+a18);
  a50=(a50*a21);
  a50=(a50*a30);
  a50=(a50*a37);
  a12=(a12+a50);
  a54=(a54*a21);
  a54=(a54*a36);
  a54=(a54*a42);
  a12=(a12+a54);
  a17=(a17*a21);
  a17=(a17*a41);
  a17=(a17*a45);
  a12=(a12+a17);
  a17=(a14*a12);
  a21=(a20*a19);
  a54=arg[3]? arg[3][3] : 0;
  a50=(a09*a54);
  a21=(a21-a50);
  a50=(a20*a29);
  a18=(a19*a25);
  a50=(a50+a18);
  a18=(a54*a31);
  a50=(a50+a18);
  a18=(a50*a29);
  a24=(a06*a24);
  a18=(a18-a24);
  a34=(a33*a34);
  a18=(a18-a34);
  a39=(a35*a39);
  a18=(a18-a39);
  a40=(a05*a40);
  a18=(a18-a40);
  a47=(a47*a10);
  a18=(a18-a47);
  a51=(a51*a49);
  a18=(a18-a51);
  a55=(a55*a53);
  a18=(a18-a55);
  a58=(a58*a57);
  a18=(a18-a58);
  a27=(a27*a31);
  a18=(a18-a27);
  a27=arg[3]? arg[3][24] : 0;
  a58=(a27*a29);
  a55=(a58*a36);
  a18=(a18-a55);
  a58=(a58*a41);
  a18=(a18-a58);
  a58=(a27*a03);
  a58=(a58*a29);
  a18=(a18+a58);
  a58=(a27*a30);
  a58=(a58*a29);
  a18=(a18+a58);
  a58=(a21*a18);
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
  a26=(a26*a31);
  a06=(a06+a26);
  a27=(a27*a25);
  a26=(a27*a36);
  a06=(a06+a26);
  a26=(a27*a41);
  a06=(a06+a26);
  a50=(a50*a25);
  a06=(a06-a50);
  a50=(a27*a03);
  a06=(a06-a50);
  a27=(a27*a30);
  a06=(a06-a27);
  a27=(a15*a54);
  a50=casadi_sq(a19);
  a27=(a27-a50);
  a27=(a06*a27);
  a17=(a17+a27);
  a27=arg[4]? arg[4][2] : 0;
  a17=(a17*a27);
  if (res[0]!=0) res[0][10]=a17;
  a21=(a06*a21);
  a17=(a09*a20);
  a19=(a11*a19);
  a17=(a17-a19);
  a19=(a12*a17);
  a21=(a21+a19);
  a54=(a11*a54);
  a20=casadi_sq(a20);
  a54=(a54-a20);
  a54=(a18*a54);
  a21=(a21+a54);
  a21=(a21*a27);
  if (res[0]!=0) res[0][11]=a21;
  a06=(a06*a14);
  a18=(a18*a17);
  a06=(a06+a18);
  a11=(a11*a15);
  a09=casadi_sq(a09);
  a11=(a11-a09);
  a12=(a12*a11);
  a06=(a06+a12);
  a06=(a06*a27);
  if (res[0]!=0) res[0][12]=a06;
  a06=arg[3]? arg[3][26] : 0;
  a03=(a06-a03);
  a27=arg[3]? arg[3][25] : 0;
  a12=arg[1]? arg[1][0] : 0;
  a12=(a27*a12);
  a03=(a03+a12);
  a12=casadi_fmin(a07,a03);
  a11=arg[4]? arg[4][3] : 0;
  a12=(a12*a11);
  a03=casadi_fmax(a07,a03);
  a09=arg[4]? arg[4][4] : 0;
  a03=(a03*a09);
  a12=(a12+a03);
  if (res[0]!=0) res[0][13]=a12;
  a30=(a06-a30);
  a12=arg[1]? arg[1][1] : 0;
  a12=(a27*a12);
  a30=(a30+a12);
  a12=casadi_fmin(a07,a30);
  a12=(a12*a11);
  a30=casadi_fmax(a07,a30);
  a30=(a30*a09);
  a12=(a12+a30);
  if (res[0]!=0) res[0][14]=a12;
  a36=(a06-a36);
  a12=arg[1]? arg[1][2] : 0;
  a12=(a27*a12);
  a36=(a36+a12);
  a12=casadi_fmin(a07,a36);
  a12=(a12*a11);
  a36=casadi_fmax(a07,a36);
  a36=(a36*a09);
  a12=(a12+a36);
  if (res[0]!=0) res[0][15]=a12;
  a06=(a06-a41);
  a41=arg[1]? arg[1][3] : 0;
  a27=(a27*a41);
  a06=(a06+a27);
  a27=casadi_fmin(a07,a06);
  a27=(a27*a11);
  a07=casadi_fmax(a07,a06);
  a07=(a07*a09);
  a27=(a27+a07);
  if (res[0]!=0) res[0][16]=a27;
  return 0;
}

int iris_gazebo_paper_kernel_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_dynamics_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_dynamics_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_dynamics_release(int mem) {
}

void iris_gazebo_paper_kernel_dynamics_incref(void) {
}

void iris_gazebo_paper_kernel_dynamics_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_dynamics_n_in(void) { return 5;}

casadi_int iris_gazebo_paper_kernel_dynamics_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_dynamics_reciprocals:(i0[36])->(o0[5]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[0]? arg[0][29] : 0;
  a0=(1./a0);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[0]? arg[0][0] : 0;
  a0=(1./a0);
  if (res[0]!=0) res[0][1]=a0;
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
  if (res[0]!=0) res[0][2]=a2;
  a2=arg[0]? arg[0][28] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][3]=a2;
  a2=arg[0]? arg[0][27] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][4]=a2;
  return 0;
}

int iris_gazebo_paper_kernel_dynamics_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_dynamics_reciprocals_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_dynamics_reciprocals_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_dynamics_reciprocals_release(int mem) {
}

void iris_gazebo_paper_kernel_dynamics_reciprocals_incref(void) {
}

void iris_gazebo_paper_kernel_dynamics_reciprocals_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_dynamics_reciprocals_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_kernel_dynamics_reciprocals_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_dynamics_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_dynamics_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_dynamics_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_dynamics_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_dynamics_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_dynamics_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_dynamics_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_jac_x:(x[17],u[4],d[3],p[36])->(df_dx[17x17]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153;
  a000=0.;
  if (res[0]!=0) res[0][0]=a000;
  if (res[0]!=0) res[0][1]=a000;
  if (res[0]!=0) res[0][2]=a000;
  if (res[0]!=0) res[0][3]=a000;
  if (res[0]!=0) res[0][4]=a000;
  if (res[0]!=0) res[0][5]=a000;
  if (res[0]!=0) res[0][6]=a000;
  if (res[0]!=0) res[0][7]=a000;
  if (res[0]!=0) res[0][8]=a000;
  if (res[0]!=0) res[0][9]=a000;
  if (res[0]!=0) res[0][10]=a000;
  if (res[0]!=0) res[0][11]=a000;
  if (res[0]!=0) res[0][12]=a000;
  if (res[0]!=0) res[0][13]=a000;
  if (res[0]!=0) res[0][14]=a000;
  if (res[0]!=0) res[0][15]=a000;
  if (res[0]!=0) res[0][16]=a000;
  if (res[0]!=0) res[0][17]=a000;
  if (res[0]!=0) res[0][18]=a000;
  if (res[0]!=0) res[0][19]=a000;
  if (res[0]!=0) res[0][20]=a000;
  if (res[0]!=0) res[0][21]=a000;
  if (res[0]!=0) res[0][22]=a000;
  if (res[0]!=0) res[0][23]=a000;
  if (res[0]!=0) res[0][24]=a000;
  if (res[0]!=0) res[0][25]=a000;
  if (res[0]!=0) res[0][26]=a000;
  if (res[0]!=0) res[0][27]=a000;
  if (res[0]!=0) res[0][28]=a000;
  if (res[0]!=0) res[0][29]=a000;
  if (res[0]!=0) res[0][30]=a000;
  if (res[0]!=0) res[0][31]=a000;
  if (res[0]!=0) res[0][32]=a000;
  if (res[0]!=0) res[0][33]=a000;
  if (res[0]!=0) res[0][34]=a000;
  if (res[0]!=0) res[0][35]=a000;
  if (res[0]!=0) res[0][36]=a000;
  if (res[0]!=0) res[0][37]=a000;
  if (res[0]!=0) res[0][38]=a000;
  if (res[0]!=0) res[0][39]=a000;
  if (res[0]!=0) res[0][40]=a000;
  if (res[0]!=0) res[0][41]=a000;
  if (res[0]!=0) res[0][42]=a000;
  if (res[0]!=0) res[0][43]=a000;
  if (res[0]!=0) res[0][44]=a000;
  if (res[0]!=0) res[0][45]=a000;
  if (res[0]!=0) res[0][46]=a000;
  if (res[0]!=0) res[0][47]=a000;
  if (res[0]!=0) res[0][48]=a000;
  if (res[0]!=0) res[0][49]=a000;
  if (res[0]!=0) res[0][50]=a000;
  a001=1.;
  if (res[0]!=0) res[0][51]=a001;
  if (res[0]!=0) res[0][52]=a000;
  if (res[0]!=0) res[0][53]=a000;
  a002=arg[0]? arg[0][6] : 0;
  a003=(2.*a002);
  a004=arg[0]? arg[0][8] : 0;
  a005=(a003*a004);
  a006=arg[0]? arg[0][9] : 0;
  a007=(2.*a006);
  a008=arg[0]? arg[0][7] : 0;
  a009=(a007*a008);
  a009=(a005+a009);
  a010=arg[0]? arg[0][13] : 0;
  a011=casadi_fabs(a010);
  a012=(a010*a011);
  a013=arg[3]? arg[3][22] : 0;
  a012=(a012*a013);
  a014=(a003*a008);
  a015=-2.;
  a016=(a015*a004);
  a017=(a016*a006);
  a017=(a014+a017);
  a018=arg[0]? arg[0][4] : 0;
  a019=arg[2]? arg[2][1] : 0;
  a018=(a018-a019);
  a019=(a017*a018);
  a020=arg[0]? arg[0][3] : 0;
  a021=arg[2]? arg[2][0] : 0;
  a020=(a020-a021);
  a021=(a009*a020);
  a019=(a019-a021);
  a022=arg[0]? arg[0][5] : 0;
  a023=arg[2]? arg[2][2] : 0;
  a022=(a022-a023);
  a023=casadi_sq(a004);
  a023=(2.*a023);
  a024=-1.;
  a025=casadi_sq(a008);
  a025=(2.*a025);
  a024=(a024+a025);
  a025=(a023+a024);
  a026=(a022*a025);
  a019=(a019+a026);
  a026=arg[3]? arg[3][7] : 0;
  a027=arg[0]? arg[0][11] : 0;
  a028=(a026*a027);
  a029=(a019+a028);
  a030=arg[3]? arg[3][11] : 0;
  a031=arg[0]? arg[0][10] : 0;
  a032=(a030*a031);
  a029=(a029-a032);
  a033=casadi_fabs(a029);
  a034=arg[3]? arg[3][29] : 0;
  a033=(a033/a034);
  a033=(a001-a033);
  a035=(a000<=a033);
  a036=(a033<=a000);
  a036=(a036+a035);
  a035=(a035/a036);
  a029=casadi_sign(a029);
  a036=(a029*a009);
  a036=(a036/a034);
  a036=(a035*a036);
  a036=(a012*a036);
  a037=arg[3]? arg[3][32] : 0;
  a038=(a037*a010);
  a039=(a038*a009);
  a036=(a036-a039);
  a039=(a009*a036);
  a040=arg[0]? arg[0][14] : 0;
  a041=casadi_fabs(a040);
  a042=(a040*a041);
  a042=(a042*a013);
  a043=arg[3]? arg[3][8] : 0;
  a044=(a043*a027);
  a045=(a019+a044);
  a046=arg[3]? arg[3][12] : 0;
  a047=(a046*a031);
  a045=(a045-a047);
  a048=casadi_fabs(a045);
  a048=(a048/a034);
  a048=(a001-a048);
  a049=(a000<=a048);
  a050=(a048<=a000);
  a050=(a050+a049);
  a049=(a049/a050);
  a045=casadi_sign(a045);
  a050=(a045*a009);
  a050=(a050/a034);
  a050=(a049*a050);
  a050=(a042*a050);
  a051=(a037*a040);
  a052=(a051*a009);
  a050=(a050-a052);
  a052=(a009*a050);
  a039=(a039+a052);
  a052=arg[0]? arg[0][15] : 0;
  a053=casadi_fabs(a052);
  a054=(a053*a013);
  a055=(a054*a052);
  a056=arg[3]? arg[3][9] : 0;
  a057=(a056*a027);
  a058=(a019+a057);
  a059=arg[3]? arg[3][13] : 0;
  a060=(a059*a031);
  a058=(a058-a060);
  a061=casadi_fabs(a058);
  a061=(a061/a034);
  a061=(a001-a061);
  a062=(a000<=a061);
  a063=(a061<=a000);
  a063=(a063+a062);
  a062=(a062/a063);
  a058=casadi_sign(a058);
  a063=(a058*a009);
  a063=(a063/a034);
  a063=(a062*a063);
  a063=(a055*a063);
  a064=(a037*a052);
  a065=(a064*a009);
  a063=(a063-a065);
  a065=(a009*a063);
  a039=(a039+a065);
  a065=arg[0]? arg[0][16] : 0;
  a066=casadi_fabs(a065);
  a067=(a066*a013);
  a068=(a067*a065);
  a069=arg[3]? arg[3][10] : 0;
  a070=(a069*a027);
  a019=(a019+a070);
  a071=arg[3]? arg[3][14] : 0;
  a072=(a071*a031);
  a019=(a019-a072);
  a073=casadi_fabs(a019);
  a073=(a073/a034);
  a073=(a001-a073);
  a074=(a000<=a073);
  a075=(a073<=a000);
  a075=(a075+a074);
  a074=(a074/a075);
  a019=casadi_sign(a019);
  a075=(a019*a009);
  a075=(a075/a034);
  a075=(a074*a075);
  a075=(a068*a075);
  a076=(a037*a065);
  a077=(a076*a009);
  a075=(a075-a077);
  a077=(a009*a075);
  a039=(a039+a077);
  a023=(a001-a023);
  a077=casadi_sq(a006);
  a077=(2.*a077);
  a023=(a023-a077);
  a078=arg[3]? arg[3][33] : 0;
  a079=1.0000000000000001e-18;
  a080=(a017*a018);
  a021=(a021-a080);
  a080=(a022*a025);
  a021=(a021-a080);
  a080=casadi_sq(a021);
  a079=(a079+a080);
  a080=(a007*a004);
  a014=(a014+a080);
  a080=(a022*a014);
  a081=(2.*a008);
  a082=(a081*a004);
  a083=(a003*a006);
  a084=(a082-a083);
  a085=(a084*a020);
  a080=(a080+a085);
  a024=(a024+a077);
  a077=(a024*a018);
  a080=(a080-a077);
  a077=casadi_sq(a080);
  a079=(a079+a077);
  a077=(2.*a008);
  a085=(a077*a006);
  a085=(a085-a005);
  a005=(a022*a085);
  a086=(a023*a020);
  a005=(a005+a086);
  a083=(a083+a082);
  a082=(a083*a018);
  a005=(a005+a082);
  a082=casadi_sq(a005);
  a079=(a079+a082);
  a079=sqrt(a079);
  a082=(a079*a023);
  a086=(2.*a021);
  a087=(a086*a009);
  a088=(2.*a080);
  a089=(a088*a084);
  a087=(a087+a089);
  a089=(2.*a005);
  a090=(a089*a023);
  a087=(a087+a090);
  a090=(2.*a079);
  a087=(a087/a090);
  a091=(a005*a087);
  a082=(a082+a091);
  a082=(a078*a082);
  a091=(a023*a082);
  a039=(a039-a091);
  a091=arg[3]? arg[3][31] : 0;
  a092=(a091*a010);
  a093=(a092*a023);
  a094=(a023*a093);
  a039=(a039-a094);
  a094=(a091*a040);
  a095=(a094*a023);
  a096=(a023*a095);
  a039=(a039-a096);
  a096=(a091*a052);
  a097=(a096*a023);
  a098=(a023*a097);
  a039=(a039-a098);
  a098=(a091*a065);
  a099=(a098*a023);
  a100=(a023*a099);
  a039=(a039-a100);
  a100=arg[3]? arg[3][34] : 0;
  a101=(a079*a084);
  a102=(a080*a087);
  a101=(a101+a102);
  a101=(a100*a101);
  a102=(a084*a101);
  a039=(a039-a102);
  a102=(a092*a084);
  a103=(a084*a102);
  a039=(a039-a103);
  a103=(a094*a084);
  a104=(a084*a103);
  a039=(a039-a104);
  a104=(a096*a084);
  a105=(a084*a104);
  a039=(a039-a105);
  a105=(a098*a084);
  a106=(a084*a105);
  a039=(a039-a106);
  a106=arg[3]? arg[3][35] : 0;
  a107=(a079*a009);
  a087=(a021*a087);
  a107=(a107+a087);
  a107=(a106*a107);
  a087=(a009*a107);
  a039=(a039-a087);
  a087=arg[3]? arg[3][0] : 0;
  a039=(a039/a087);
  if (res[0]!=0) res[0][54]=a039;
  a039=(a017*a107);
  a108=(a017*a036);
  a109=(a017*a050);
  a108=(a108+a109);
  a109=(a017*a063);
  a108=(a108+a109);
  a109=(a017*a075);
  a108=(a108+a109);
  a039=(a039-a108);
  a108=(a024*a101);
  a039=(a039+a108);
  a108=(a024*a102);
  a039=(a039+a108);
  a108=(a024*a103);
  a039=(a039+a108);
  a108=(a024*a104);
  a039=(a039+a108);
  a108=(a024*a105);
  a039=(a039+a108);
  a108=(a083*a082);
  a039=(a039-a108);
  a108=(a083*a093);
  a039=(a039-a108);
  a108=(a083*a095);
  a039=(a039-a108);
  a108=(a083*a097);
  a039=(a039-a108);
  a108=(a083*a099);
  a039=(a039-a108);
  a039=(a039/a087);
  if (res[0]!=0) res[0][55]=a039;
  a107=(a025*a107);
  a039=(a025*a036);
  a108=(a025*a050);
  a039=(a039+a108);
  a108=(a025*a063);
  a039=(a039+a108);
  a108=(a025*a075);
  a039=(a039+a108);
  a107=(a107-a039);
  a101=(a014*a101);
  a107=(a107-a101);
  a101=(a014*a102);
  a107=(a107-a101);
  a101=(a014*a103);
  a107=(a107-a101);
  a101=(a014*a104);
  a107=(a107-a101);
  a101=(a014*a105);
  a107=(a107-a101);
  a082=(a085*a082);
  a107=(a107-a082);
  a082=(a085*a093);
  a107=(a107-a082);
  a082=(a085*a095);
  a107=(a107-a082);
  a082=(a085*a097);
  a107=(a107-a082);
  a082=(a085*a099);
  a107=(a107-a082);
  a107=(a107/a087);
  if (res[0]!=0) res[0][56]=a107;
  if (res[0]!=0) res[0][57]=a000;
  if (res[0]!=0) res[0][58]=a000;
  if (res[0]!=0) res[0][59]=a000;
  if (res[0]!=0) res[0][60]=a000;
  a107=arg[3]? arg[3][4] : 0;
  a082=arg[3]? arg[3][6] : 0;
  a101=(a107*a082);
  a039=arg[3]? arg[3][5] : 0;
  a108=arg[3]? arg[3][2] : 0;
  a109=(a039*a108);
  a101=(a101-a109);
  a109=(a091*a023);
  a109=(a010*a109);
  a109=(a030*a109);
  a110=(a026*a102);
  a111=(a043*a103);
  a110=(a110+a111);
  a111=(a056*a104);
  a110=(a110+a111);
  a111=(a069*a105);
  a110=(a110+a111);
  a109=(a109-a110);
  a110=(a091*a023);
  a110=(a040*a110);
  a110=(a046*a110);
  a109=(a109+a110);
  a110=(a091*a023);
  a110=(a052*a110);
  a110=(a059*a110);
  a109=(a109+a110);
  a110=(a091*a023);
  a110=(a065*a110);
  a110=(a071*a110);
  a109=(a109+a110);
  a110=(a101*a109);
  a111=(a039*a082);
  a112=arg[3]? arg[3][3] : 0;
  a113=(a107*a112);
  a111=(a111-a113);
  a113=(a026*a036);
  a114=(a043*a050);
  a113=(a113+a114);
  a114=(a056*a063);
  a113=(a113+a114);
  a114=(a069*a075);
  a113=(a113+a114);
  a114=arg[3]? arg[3][15] : 0;
  a093=(a114*a093);
  a113=(a113+a093);
  a093=arg[3]? arg[3][16] : 0;
  a095=(a093*a095);
  a113=(a113+a095);
  a095=arg[3]? arg[3][17] : 0;
  a097=(a095*a097);
  a113=(a113+a097);
  a097=arg[3]? arg[3][18] : 0;
  a099=(a097*a099);
  a113=(a113+a099);
  a099=(a111*a113);
  a110=(a110-a099);
  a099=(a108*a112);
  a115=casadi_sq(a082);
  a099=(a099-a115);
  a036=(a030*a036);
  a050=(a046*a050);
  a036=(a036+a050);
  a063=(a059*a063);
  a036=(a036+a063);
  a075=(a071*a075);
  a036=(a036+a075);
  a102=(a114*a102);
  a036=(a036+a102);
  a103=(a093*a103);
  a036=(a036+a103);
  a104=(a095*a104);
  a036=(a036+a104);
  a105=(a097*a105);
  a036=(a036+a105);
  a105=(a099*a036);
  a110=(a110+a105);
  a105=arg[3]? arg[3][1] : 0;
  a104=(a105*a108);
  a104=(a104*a112);
  a115=(a115*a105);
  a103=casadi_sq(a039);
  a102=(a103*a108);
  a115=(a115+a102);
  a102=casadi_sq(a107);
  a075=(a102*a112);
  a115=(a115+a075);
  a104=(a104-a115);
  a115=(2.*a107);
  a115=(a115*a039);
  a115=(a115*a082);
  a104=(a104+a115);
  a110=(a110/a104);
  if (res[0]!=0) res[0][61]=a110;
  a110=(a111*a036);
  a115=(a107*a039);
  a075=(a105*a082);
  a115=(a115-a075);
  a075=(a115*a109);
  a110=(a110+a075);
  a075=(a105*a112);
  a075=(a075-a103);
  a103=(a075*a113);
  a110=(a110-a103);
  a110=(a110/a104);
  if (res[0]!=0) res[0][62]=a110;
  a036=(a101*a036);
  a113=(a115*a113);
  a036=(a036-a113);
  a113=(a105*a108);
  a113=(a113-a102);
  a109=(a113*a109);
  a036=(a036+a109);
  a036=(a036/a104);
  if (res[0]!=0) res[0][63]=a036;
  if (res[0]!=0) res[0][64]=a000;
  if (res[0]!=0) res[0][65]=a000;
  if (res[0]!=0) res[0][66]=a000;
  if (res[0]!=0) res[0][67]=a000;
  if (res[0]!=0) res[0][68]=a000;
  if (res[0]!=0) res[0][69]=a001;
  if (res[0]!=0) res[0][70]=a000;
  a036=(a038*a017);
  a109=(a029*a017);
  a109=(a109/a034);
  a109=(a035*a109);
  a109=(a012*a109);
  a036=(a036-a109);
  a109=(a009*a036);
  a102=(a051*a017);
  a110=(a045*a017);
  a110=(a110/a034);
  a110=(a049*a110);
  a110=(a042*a110);
  a102=(a102-a110);
  a110=(a009*a102);
  a109=(a109+a110);
  a110=(a064*a017);
  a103=(a058*a017);
  a103=(a103/a034);
  a103=(a062*a103);
  a103=(a055*a103);
  a110=(a110-a103);
  a103=(a009*a110);
  a109=(a109+a103);
  a103=(a076*a017);
  a063=(a019*a017);
  a063=(a063/a034);
  a063=(a074*a063);
  a063=(a068*a063);
  a103=(a103-a063);
  a063=(a009*a103);
  a109=(a109+a063);
  a063=(a079*a083);
  a050=(a089*a083);
  a116=(a086*a017);
  a117=(a088*a024);
  a116=(a116+a117);
  a050=(a050-a116);
  a050=(a050/a090);
  a116=(a005*a050);
  a063=(a063+a116);
  a063=(a078*a063);
  a116=(a023*a063);
  a109=(a109-a116);
  a116=(a092*a083);
  a117=(a023*a116);
  a109=(a109-a117);
  a117=(a094*a083);
  a118=(a023*a117);
  a109=(a109-a118);
  a118=(a096*a083);
  a119=(a023*a118);
  a109=(a109-a119);
  a119=(a098*a083);
  a120=(a023*a119);
  a109=(a109-a120);
  a120=(a080*a050);
  a121=(a079*a024);
  a120=(a120-a121);
  a120=(a100*a120);
  a121=(a084*a120);
  a109=(a109-a121);
  a121=(a092*a024);
  a122=(a084*a121);
  a109=(a109+a122);
  a122=(a094*a024);
  a123=(a084*a122);
  a109=(a109+a123);
  a123=(a096*a024);
  a124=(a084*a123);
  a109=(a109+a124);
  a124=(a098*a024);
  a125=(a084*a124);
  a109=(a109+a125);
  a050=(a021*a050);
  a125=(a079*a017);
  a050=(a050-a125);
  a050=(a106*a050);
  a125=(a009*a050);
  a109=(a109-a125);
  a109=(a109/a087);
  if (res[0]!=0) res[0][71]=a109;
  a109=(a017*a050);
  a125=(a017*a036);
  a126=(a017*a102);
  a125=(a125+a126);
  a126=(a017*a110);
  a125=(a125+a126);
  a126=(a017*a103);
  a125=(a125+a126);
  a109=(a109-a125);
  a125=(a024*a120);
  a109=(a109+a125);
  a125=(a024*a121);
  a109=(a109-a125);
  a125=(a024*a122);
  a109=(a109-a125);
  a125=(a024*a123);
  a109=(a109-a125);
  a125=(a024*a124);
  a109=(a109-a125);
  a125=(a083*a063);
  a109=(a109-a125);
  a125=(a083*a116);
  a109=(a109-a125);
  a125=(a083*a117);
  a109=(a109-a125);
  a125=(a083*a118);
  a109=(a109-a125);
  a125=(a083*a119);
  a109=(a109-a125);
  a109=(a109/a087);
  if (res[0]!=0) res[0][72]=a109;
  a050=(a025*a050);
  a109=(a025*a036);
  a125=(a025*a102);
  a109=(a109+a125);
  a125=(a025*a110);
  a109=(a109+a125);
  a125=(a025*a103);
  a109=(a109+a125);
  a050=(a050-a109);
  a120=(a014*a120);
  a050=(a050-a120);
  a120=(a014*a121);
  a050=(a050+a120);
  a120=(a014*a122);
  a050=(a050+a120);
  a120=(a014*a123);
  a050=(a050+a120);
  a120=(a014*a124);
  a050=(a050+a120);
  a063=(a085*a063);
  a050=(a050-a063);
  a063=(a085*a116);
  a050=(a050-a063);
  a063=(a085*a117);
  a050=(a050-a063);
  a063=(a085*a118);
  a050=(a050-a063);
  a063=(a085*a119);
  a050=(a050-a063);
  a050=(a050/a087);
  if (res[0]!=0) res[0][73]=a050;
  if (res[0]!=0) res[0][74]=a000;
  if (res[0]!=0) res[0][75]=a000;
  if (res[0]!=0) res[0][76]=a000;
  if (res[0]!=0) res[0][77]=a000;
  a050=(a026*a121);
  a063=(a043*a122);
  a050=(a050+a063);
  a063=(a056*a123);
  a050=(a050+a063);
  a063=(a069*a124);
  a050=(a050+a063);
  a063=(a091*a083);
  a063=(a010*a063);
  a063=(a030*a063);
  a050=(a050+a063);
  a063=(a091*a083);
  a063=(a040*a063);
  a063=(a046*a063);
  a050=(a050+a063);
  a063=(a091*a083);
  a063=(a052*a063);
  a063=(a059*a063);
  a050=(a050+a063);
  a063=(a091*a083);
  a063=(a065*a063);
  a063=(a071*a063);
  a050=(a050+a063);
  a063=(a101*a050);
  a120=(a026*a036);
  a109=(a043*a102);
  a120=(a120+a109);
  a109=(a056*a110);
  a120=(a120+a109);
  a109=(a069*a103);
  a120=(a120+a109);
  a116=(a114*a116);
  a120=(a120+a116);
  a117=(a093*a117);
  a120=(a120+a117);
  a118=(a095*a118);
  a120=(a120+a118);
  a119=(a097*a119);
  a120=(a120+a119);
  a119=(a111*a120);
  a063=(a063-a119);
  a036=(a030*a036);
  a102=(a046*a102);
  a036=(a036+a102);
  a110=(a059*a110);
  a036=(a036+a110);
  a103=(a071*a103);
  a036=(a036+a103);
  a121=(a114*a121);
  a036=(a036-a121);
  a122=(a093*a122);
  a036=(a036-a122);
  a123=(a095*a123);
  a036=(a036-a123);
  a124=(a097*a124);
  a036=(a036-a124);
  a124=(a099*a036);
  a063=(a063+a124);
  a063=(a063/a104);
  if (res[0]!=0) res[0][78]=a063;
  a063=(a111*a036);
  a124=(a115*a050);
  a063=(a063+a124);
  a124=(a075*a120);
  a063=(a063-a124);
  a063=(a063/a104);
  if (res[0]!=0) res[0][79]=a063;
  a036=(a101*a036);
  a120=(a115*a120);
  a036=(a036-a120);
  a050=(a113*a050);
  a036=(a036+a050);
  a036=(a036/a104);
  if (res[0]!=0) res[0][80]=a036;
  if (res[0]!=0) res[0][81]=a000;
  if (res[0]!=0) res[0][82]=a000;
  if (res[0]!=0) res[0][83]=a000;
  if (res[0]!=0) res[0][84]=a000;
  if (res[0]!=0) res[0][85]=a000;
  if (res[0]!=0) res[0][86]=a000;
  if (res[0]!=0) res[0][87]=a001;
  a001=(a038*a025);
  a036=(a029*a025);
  a036=(a036/a034);
  a036=(a035*a036);
  a036=(a012*a036);
  a001=(a001-a036);
  a036=(a009*a001);
  a050=(a051*a025);
  a120=(a045*a025);
  a120=(a120/a034);
  a120=(a049*a120);
  a120=(a042*a120);
  a050=(a050-a120);
  a120=(a009*a050);
  a036=(a036+a120);
  a120=(a064*a025);
  a063=(a058*a025);
  a063=(a063/a034);
  a063=(a062*a063);
  a063=(a055*a063);
  a120=(a120-a063);
  a063=(a009*a120);
  a036=(a036+a063);
  a063=(a076*a025);
  a124=(a019*a025);
  a124=(a124/a034);
  a124=(a074*a124);
  a124=(a068*a124);
  a063=(a063-a124);
  a124=(a009*a063);
  a036=(a036+a124);
  a124=(a079*a085);
  a123=(a088*a014);
  a122=(a086*a025);
  a123=(a123-a122);
  a122=(a089*a085);
  a123=(a123+a122);
  a123=(a123/a090);
  a122=(a005*a123);
  a124=(a124+a122);
  a124=(a078*a124);
  a122=(a023*a124);
  a036=(a036-a122);
  a122=(a092*a085);
  a121=(a023*a122);
  a036=(a036-a121);
  a121=(a094*a085);
  a103=(a023*a121);
  a036=(a036-a103);
  a103=(a096*a085);
  a110=(a023*a103);
  a036=(a036-a110);
  a110=(a098*a085);
  a102=(a023*a110);
  a036=(a036-a102);
  a102=(a079*a014);
  a119=(a080*a123);
  a102=(a102+a119);
  a102=(a100*a102);
  a119=(a084*a102);
  a036=(a036-a119);
  a119=(a092*a014);
  a118=(a084*a119);
  a036=(a036-a118);
  a118=(a094*a014);
  a117=(a084*a118);
  a036=(a036-a117);
  a117=(a096*a014);
  a116=(a084*a117);
  a036=(a036-a116);
  a116=(a098*a014);
  a109=(a084*a116);
  a036=(a036-a109);
  a123=(a021*a123);
  a109=(a079*a025);
  a123=(a123-a109);
  a123=(a106*a123);
  a109=(a009*a123);
  a036=(a036-a109);
  a036=(a036/a087);
  if (res[0]!=0) res[0][88]=a036;
  a036=(a017*a123);
  a109=(a017*a001);
  a125=(a017*a050);
  a109=(a109+a125);
  a125=(a017*a120);
  a109=(a109+a125);
  a125=(a017*a063);
  a109=(a109+a125);
  a036=(a036-a109);
  a109=(a024*a102);
  a036=(a036+a109);
  a109=(a024*a119);
  a036=(a036+a109);
  a109=(a024*a118);
  a036=(a036+a109);
  a109=(a024*a117);
  a036=(a036+a109);
  a109=(a024*a116);
  a036=(a036+a109);
  a109=(a083*a124);
  a036=(a036-a109);
  a109=(a083*a122);
  a036=(a036-a109);
  a109=(a083*a121);
  a036=(a036-a109);
  a109=(a083*a103);
  a036=(a036-a109);
  a109=(a083*a110);
  a036=(a036-a109);
  a036=(a036/a087);
  if (res[0]!=0) res[0][89]=a036;
  a123=(a025*a123);
  a036=(a025*a001);
  a109=(a025*a050);
  a036=(a036+a109);
  a109=(a025*a120);
  a036=(a036+a109);
  a109=(a025*a063);
  a036=(a036+a109);
  a123=(a123-a036);
  a102=(a014*a102);
  a123=(a123-a102);
  a102=(a014*a119);
  a123=(a123-a102);
  a102=(a014*a118);
  a123=(a123-a102);
  a102=(a014*a117);
  a123=(a123-a102);
  a102=(a014*a116);
  a123=(a123-a102);
  a124=(a085*a124);
  a123=(a123-a124);
  a124=(a085*a122);
  a123=(a123-a124);
  a124=(a085*a121);
  a123=(a123-a124);
  a124=(a085*a103);
  a123=(a123-a124);
  a124=(a085*a110);
  a123=(a123-a124);
  a123=(a123/a087);
  if (res[0]!=0) res[0][90]=a123;
  if (res[0]!=0) res[0][91]=a000;
  if (res[0]!=0) res[0][92]=a000;
  if (res[0]!=0) res[0][93]=a000;
  if (res[0]!=0) res[0][94]=a000;
  a123=(a091*a085);
  a123=(a010*a123);
  a123=(a030*a123);
  a124=(a026*a119);
  a102=(a043*a118);
  a124=(a124+a102);
  a102=(a056*a117);
  a124=(a124+a102);
  a102=(a069*a116);
  a124=(a124+a102);
  a123=(a123-a124);
  a124=(a091*a085);
  a124=(a040*a124);
  a124=(a046*a124);
  a123=(a123+a124);
  a124=(a091*a085);
  a124=(a052*a124);
  a124=(a059*a124);
  a123=(a123+a124);
  a124=(a091*a085);
  a124=(a065*a124);
  a124=(a071*a124);
  a123=(a123+a124);
  a124=(a101*a123);
  a102=(a026*a001);
  a036=(a043*a050);
  a102=(a102+a036);
  a036=(a056*a120);
  a102=(a102+a036);
  a036=(a069*a063);
  a102=(a102+a036);
  a122=(a114*a122);
  a102=(a102+a122);
  a121=(a093*a121);
  a102=(a102+a121);
  a103=(a095*a103);
  a102=(a102+a103);
  a110=(a097*a110);
  a102=(a102+a110);
  a110=(a111*a102);
  a124=(a124-a110);
  a001=(a030*a001);
  a050=(a046*a050);
  a001=(a001+a050);
  a120=(a059*a120);
  a001=(a001+a120);
  a063=(a071*a063);
  a001=(a001+a063);
  a119=(a114*a119);
  a001=(a001+a119);
  a118=(a093*a118);
  a001=(a001+a118);
  a117=(a095*a117);
  a001=(a001+a117);
  a116=(a097*a116);
  a001=(a001+a116);
  a116=(a099*a001);
  a124=(a124+a116);
  a124=(a124/a104);
  if (res[0]!=0) res[0][95]=a124;
  a124=(a111*a001);
  a116=(a115*a123);
  a124=(a124+a116);
  a116=(a075*a102);
  a124=(a124-a116);
  a124=(a124/a104);
  if (res[0]!=0) res[0][96]=a124;
  a001=(a101*a001);
  a102=(a115*a102);
  a001=(a001-a102);
  a123=(a113*a123);
  a001=(a001+a123);
  a001=(a001/a104);
  if (res[0]!=0) res[0][97]=a001;
  if (res[0]!=0) res[0][98]=a000;
  if (res[0]!=0) res[0][99]=a000;
  if (res[0]!=0) res[0][100]=a000;
  if (res[0]!=0) res[0][101]=a000;
  if (res[0]!=0) res[0][102]=a000;
  if (res[0]!=0) res[0][103]=a000;
  if (res[0]!=0) res[0][104]=a000;
  a033=casadi_fmax(a000,a033);
  a001=(a012*a033);
  a032=(a021+a032);
  a032=(a032-a028);
  a028=(a038*a032);
  a001=(a001-a028);
  a028=(2.*a004);
  a123=(a001*a028);
  a102=(2.*a008);
  a124=(a018*a102);
  a116=(a020*a028);
  a124=(a124-a116);
  a117=(a029*a124);
  a117=(a117/a034);
  a117=(a035*a117);
  a117=(a012*a117);
  a118=(a018*a102);
  a116=(a116-a118);
  a118=(a038*a116);
  a117=(a117+a118);
  a118=(a009*a117);
  a123=(a123-a118);
  a048=casadi_fmax(a000,a048);
  a118=(a042*a048);
  a047=(a021+a047);
  a047=(a047-a044);
  a044=(a051*a047);
  a118=(a118-a044);
  a044=(a118*a028);
  a119=(a045*a124);
  a119=(a119/a034);
  a119=(a049*a119);
  a119=(a042*a119);
  a063=(a051*a116);
  a119=(a119+a063);
  a063=(a009*a119);
  a044=(a044-a063);
  a123=(a123+a044);
  a061=casadi_fmax(a000,a061);
  a044=(a055*a061);
  a060=(a021+a060);
  a060=(a060-a057);
  a057=(a064*a060);
  a044=(a044-a057);
  a057=(a044*a028);
  a063=(a058*a124);
  a063=(a063/a034);
  a063=(a062*a063);
  a063=(a055*a063);
  a120=(a064*a116);
  a063=(a063+a120);
  a120=(a009*a063);
  a057=(a057-a120);
  a123=(a123+a057);
  a073=casadi_fmax(a000,a073);
  a057=(a068*a073);
  a072=(a021+a072);
  a072=(a072-a070);
  a070=(a076*a072);
  a057=(a057-a070);
  a070=(a057*a028);
  a124=(a019*a124);
  a124=(a124/a034);
  a124=(a074*a124);
  a124=(a068*a124);
  a120=(a076*a116);
  a124=(a124+a120);
  a120=(a009*a124);
  a070=(a070-a120);
  a123=(a123+a070);
  a070=(2.*a006);
  a120=(a018*a070);
  a050=(a022*a028);
  a120=(a120-a050);
  a050=(a079*a120);
  a110=(a086*a116);
  a103=(a022*a102);
  a121=(a020*a070);
  a103=(a103-a121);
  a121=(a088*a103);
  a110=(a110+a121);
  a121=(a089*a120);
  a110=(a110+a121);
  a110=(a110/a090);
  a121=(a005*a110);
  a050=(a050+a121);
  a050=(a078*a050);
  a121=(a023*a050);
  a123=(a123-a121);
  a121=(a092*a120);
  a122=(a023*a121);
  a123=(a123-a122);
  a122=(a094*a120);
  a036=(a023*a122);
  a123=(a123-a036);
  a036=(a096*a120);
  a109=(a023*a036);
  a123=(a123-a109);
  a109=(a098*a120);
  a125=(a023*a109);
  a123=(a123-a125);
  a125=(a079*a103);
  a126=(a080*a110);
  a125=(a125+a126);
  a125=(a100*a125);
  a126=(a084*a125);
  a127=(a080*a079);
  a127=(a127*a100);
  a128=(a127*a070);
  a126=(a126-a128);
  a123=(a123-a126);
  a126=(a092*a103);
  a128=(a084*a126);
  a129=arg[0]? arg[0][12] : 0;
  a130=(a026*a129);
  a130=(a080+a130);
  a131=(a114*a031);
  a130=(a130-a131);
  a131=(a092*a130);
  a132=(a131*a070);
  a128=(a128-a132);
  a123=(a123-a128);
  a128=(a094*a103);
  a132=(a084*a128);
  a133=(a043*a129);
  a133=(a080+a133);
  a134=(a093*a031);
  a133=(a133-a134);
  a134=(a094*a133);
  a135=(a134*a070);
  a132=(a132-a135);
  a123=(a123-a132);
  a132=(a096*a103);
  a135=(a084*a132);
  a136=(a056*a129);
  a136=(a080+a136);
  a137=(a095*a031);
  a136=(a136-a137);
  a137=(a096*a136);
  a138=(a137*a070);
  a135=(a135-a138);
  a123=(a123-a135);
  a103=(a098*a103);
  a135=(a084*a103);
  a138=(a069*a129);
  a138=(a080+a138);
  a139=(a097*a031);
  a138=(a138-a139);
  a139=(a098*a138);
  a140=(a139*a070);
  a135=(a135-a140);
  a123=(a123-a135);
  a135=(a021*a079);
  a135=(a135*a106);
  a140=(a135*a028);
  a116=(a079*a116);
  a110=(a021*a110);
  a116=(a116+a110);
  a116=(a106*a116);
  a110=(a009*a116);
  a140=(a140+a110);
  a123=(a123-a140);
  a123=(a123/a087);
  if (res[0]!=0) res[0][105]=a123;
  a123=(a135*a102);
  a140=(a017*a116);
  a123=(a123+a140);
  a140=(a001*a102);
  a110=(a017*a117);
  a140=(a140-a110);
  a110=(a118*a102);
  a141=(a017*a119);
  a110=(a110-a141);
  a140=(a140+a110);
  a110=(a044*a102);
  a141=(a017*a063);
  a110=(a110-a141);
  a140=(a140+a110);
  a110=(a057*a102);
  a141=(a017*a124);
  a110=(a110-a141);
  a140=(a140+a110);
  a123=(a123-a140);
  a140=(a024*a125);
  a123=(a123+a140);
  a140=(a024*a126);
  a123=(a123+a140);
  a140=(a024*a128);
  a123=(a123+a140);
  a140=(a024*a132);
  a123=(a123+a140);
  a140=(a024*a103);
  a123=(a123+a140);
  a140=(a005*a079);
  a140=(a140*a078);
  a110=(a140*a070);
  a141=(a083*a050);
  a110=(a110+a141);
  a123=(a123-a110);
  a110=(a114*a027);
  a110=(a005+a110);
  a141=(a030*a129);
  a110=(a110-a141);
  a141=(a092*a110);
  a142=(a141*a070);
  a143=(a083*a121);
  a142=(a142+a143);
  a123=(a123-a142);
  a142=(a093*a027);
  a142=(a005+a142);
  a143=(a046*a129);
  a142=(a142-a143);
  a143=(a094*a142);
  a144=(a143*a070);
  a145=(a083*a122);
  a144=(a144+a145);
  a123=(a123-a144);
  a144=(a095*a027);
  a144=(a005+a144);
  a145=(a059*a129);
  a144=(a144-a145);
  a145=(a096*a144);
  a146=(a145*a070);
  a147=(a083*a036);
  a146=(a146+a147);
  a123=(a123-a146);
  a146=(a097*a027);
  a146=(a005+a146);
  a147=(a071*a129);
  a146=(a146-a147);
  a147=(a098*a146);
  a070=(a147*a070);
  a148=(a083*a109);
  a070=(a070+a148);
  a123=(a123-a070);
  a123=(a123/a087);
  if (res[0]!=0) res[0][106]=a123;
  a116=(a025*a116);
  a123=(a025*a117);
  a070=(a025*a119);
  a123=(a123+a070);
  a070=(a025*a063);
  a123=(a123+a070);
  a070=(a025*a124);
  a123=(a123+a070);
  a116=(a116+a123);
  a123=(a127*a102);
  a125=(a014*a125);
  a123=(a123+a125);
  a116=(a116-a123);
  a123=(a131*a102);
  a125=(a014*a126);
  a123=(a123+a125);
  a116=(a116-a123);
  a123=(a134*a102);
  a125=(a014*a128);
  a123=(a123+a125);
  a116=(a116-a123);
  a123=(a137*a102);
  a125=(a014*a132);
  a123=(a123+a125);
  a116=(a116-a123);
  a102=(a139*a102);
  a123=(a014*a103);
  a102=(a102+a123);
  a116=(a116-a102);
  a050=(a085*a050);
  a102=(a140*a028);
  a050=(a050-a102);
  a116=(a116-a050);
  a050=(a085*a121);
  a102=(a141*a028);
  a050=(a050-a102);
  a116=(a116-a050);
  a050=(a085*a122);
  a102=(a143*a028);
  a050=(a050-a102);
  a116=(a116-a050);
  a050=(a085*a036);
  a102=(a145*a028);
  a050=(a050-a102);
  a116=(a116-a050);
  a050=(a085*a109);
  a028=(a147*a028);
  a050=(a050-a028);
  a116=(a116-a050);
  a116=(a116/a087);
  if (res[0]!=0) res[0][107]=a116;
  if (res[0]!=0) res[0][108]=a000;
  a116=5.0000000000000000e-01;
  a050=(a116*a031);
  if (res[0]!=0) res[0][109]=a050;
  a028=(a116*a027);
  if (res[0]!=0) res[0][110]=a028;
  a028=(a116*a129);
  if (res[0]!=0) res[0][111]=a028;
  a028=(a091*a120);
  a028=(a010*a028);
  a028=(a030*a028);
  a102=(a026*a126);
  a123=(a043*a128);
  a102=(a102+a123);
  a123=(a056*a132);
  a102=(a102+a123);
  a123=(a069*a103);
  a102=(a102+a123);
  a028=(a028-a102);
  a102=(a091*a120);
  a102=(a040*a102);
  a102=(a046*a102);
  a028=(a028+a102);
  a102=(a091*a120);
  a102=(a052*a102);
  a102=(a059*a102);
  a028=(a028+a102);
  a120=(a091*a120);
  a120=(a065*a120);
  a120=(a071*a120);
  a028=(a028+a120);
  a120=(a101*a028);
  a102=(a026*a117);
  a123=(a043*a119);
  a102=(a102+a123);
  a123=(a056*a063);
  a102=(a102+a123);
  a123=(a069*a124);
  a102=(a102+a123);
  a121=(a114*a121);
  a102=(a102-a121);
  a122=(a093*a122);
  a102=(a102-a122);
  a036=(a095*a036);
  a102=(a102-a036);
  a109=(a097*a109);
  a102=(a102-a109);
  a109=(a111*a102);
  a120=(a120+a109);
  a126=(a114*a126);
  a117=(a030*a117);
  a119=(a046*a119);
  a117=(a117+a119);
  a063=(a059*a063);
  a117=(a117+a063);
  a124=(a071*a124);
  a117=(a117+a124);
  a126=(a126-a117);
  a128=(a093*a128);
  a126=(a126+a128);
  a132=(a095*a132);
  a126=(a126+a132);
  a103=(a097*a103);
  a126=(a126+a103);
  a103=(a099*a126);
  a120=(a120+a103);
  a120=(a120/a104);
  if (res[0]!=0) res[0][112]=a120;
  a120=(a111*a126);
  a103=(a115*a028);
  a120=(a120+a103);
  a103=(a075*a102);
  a120=(a120+a103);
  a120=(a120/a104);
  if (res[0]!=0) res[0][113]=a120;
  a126=(a101*a126);
  a102=(a115*a102);
  a126=(a126+a102);
  a028=(a113*a028);
  a126=(a126+a028);
  a126=(a126/a104);
  if (res[0]!=0) res[0][114]=a126;
  if (res[0]!=0) res[0][115]=a000;
  if (res[0]!=0) res[0][116]=a000;
  if (res[0]!=0) res[0][117]=a000;
  if (res[0]!=0) res[0][118]=a000;
  if (res[0]!=0) res[0][119]=a000;
  if (res[0]!=0) res[0][120]=a000;
  if (res[0]!=0) res[0][121]=a000;
  a126=(a001*a007);
  a028=(a018*a003);
  a102=(a020*a007);
  a028=(a028-a102);
  a120=4.;
  a103=(a120*a008);
  a132=(a022*a103);
  a028=(a028+a132);
  a132=(a029*a028);
  a132=(a132/a034);
  a132=(a035*a132);
  a132=(a012*a132);
  a128=(a018*a003);
  a102=(a102-a128);
  a128=(a022*a103);
  a102=(a102-a128);
  a128=(a038*a102);
  a132=(a132+a128);
  a128=(a009*a132);
  a126=(a126-a128);
  a128=(a118*a007);
  a117=(a045*a028);
  a117=(a117/a034);
  a117=(a049*a117);
  a117=(a042*a117);
  a124=(a051*a102);
  a117=(a117+a124);
  a124=(a009*a117);
  a128=(a128-a124);
  a126=(a126+a128);
  a128=(a044*a007);
  a124=(a058*a028);
  a124=(a124/a034);
  a124=(a062*a124);
  a124=(a055*a124);
  a063=(a064*a102);
  a124=(a124+a063);
  a063=(a009*a124);
  a128=(a128-a063);
  a126=(a126+a128);
  a128=(a057*a007);
  a028=(a019*a028);
  a028=(a028/a034);
  a028=(a074*a028);
  a028=(a068*a028);
  a063=(a076*a102);
  a028=(a028+a063);
  a063=(a009*a028);
  a128=(a128-a063);
  a126=(a126+a128);
  a128=(2.*a006);
  a063=(a022*a128);
  a119=(2.*a004);
  a109=(a018*a119);
  a063=(a063+a109);
  a109=(a079*a063);
  a036=(a086*a102);
  a122=(a022*a003);
  a121=(a020*a119);
  a122=(a122+a121);
  a121=(a018*a103);
  a122=(a122-a121);
  a121=(a088*a122);
  a036=(a036+a121);
  a121=(a089*a063);
  a036=(a036+a121);
  a036=(a036/a090);
  a121=(a005*a036);
  a109=(a109+a121);
  a109=(a078*a109);
  a121=(a023*a109);
  a126=(a126-a121);
  a121=(a092*a063);
  a123=(a023*a121);
  a126=(a126-a123);
  a123=(a094*a063);
  a125=(a023*a123);
  a126=(a126-a125);
  a125=(a096*a063);
  a070=(a023*a125);
  a126=(a126-a070);
  a070=(a098*a063);
  a148=(a023*a070);
  a126=(a126-a148);
  a148=(a127*a119);
  a149=(a079*a122);
  a150=(a080*a036);
  a149=(a149+a150);
  a149=(a100*a149);
  a150=(a084*a149);
  a148=(a148+a150);
  a126=(a126-a148);
  a148=(a131*a119);
  a150=(a092*a122);
  a151=(a084*a150);
  a148=(a148+a151);
  a126=(a126-a148);
  a148=(a134*a119);
  a151=(a094*a122);
  a152=(a084*a151);
  a148=(a148+a152);
  a126=(a126-a148);
  a148=(a137*a119);
  a152=(a096*a122);
  a153=(a084*a152);
  a148=(a148+a153);
  a126=(a126-a148);
  a148=(a139*a119);
  a122=(a098*a122);
  a153=(a084*a122);
  a148=(a148+a153);
  a126=(a126-a148);
  a148=(a135*a007);
  a102=(a079*a102);
  a036=(a021*a036);
  a102=(a102+a036);
  a102=(a106*a102);
  a036=(a009*a102);
  a148=(a148+a036);
  a126=(a126-a148);
  a126=(a126/a087);
  if (res[0]!=0) res[0][122]=a126;
  a126=(a135*a003);
  a148=(a017*a102);
  a126=(a126+a148);
  a148=(a001*a003);
  a036=(a017*a132);
  a148=(a148-a036);
  a036=(a118*a003);
  a153=(a017*a117);
  a036=(a036-a153);
  a148=(a148+a036);
  a036=(a044*a003);
  a153=(a017*a124);
  a036=(a036-a153);
  a148=(a148+a036);
  a036=(a057*a003);
  a153=(a017*a028);
  a036=(a036-a153);
  a148=(a148+a036);
  a126=(a126-a148);
  a148=(a127*a103);
  a036=(a024*a149);
  a148=(a148+a036);
  a126=(a126+a148);
  a148=(a131*a103);
  a036=(a024*a150);
  a148=(a148+a036);
  a126=(a126+a148);
  a148=(a134*a103);
  a036=(a024*a151);
  a148=(a148+a036);
  a126=(a126+a148);
  a148=(a137*a103);
  a036=(a024*a152);
  a148=(a148+a036);
  a126=(a126+a148);
  a148=(a139*a103);
  a036=(a024*a122);
  a148=(a148+a036);
  a126=(a126+a148);
  a148=(a140*a119);
  a036=(a083*a109);
  a148=(a148+a036);
  a126=(a126-a148);
  a148=(a141*a119);
  a036=(a083*a121);
  a148=(a148+a036);
  a126=(a126-a148);
  a148=(a143*a119);
  a036=(a083*a123);
  a148=(a148+a036);
  a126=(a126-a148);
  a148=(a145*a119);
  a036=(a083*a125);
  a148=(a148+a036);
  a126=(a126-a148);
  a119=(a147*a119);
  a148=(a083*a070);
  a119=(a119+a148);
  a126=(a126-a119);
  a126=(a126/a087);
  if (res[0]!=0) res[0][123]=a126;
  a126=(a135*a103);
  a102=(a025*a102);
  a126=(a126+a102);
  a102=(a001*a103);
  a119=(a025*a132);
  a102=(a102-a119);
  a119=(a118*a103);
  a148=(a025*a117);
  a119=(a119-a148);
  a102=(a102+a119);
  a119=(a044*a103);
  a148=(a025*a124);
  a119=(a119-a148);
  a102=(a102+a119);
  a103=(a057*a103);
  a119=(a025*a028);
  a103=(a103-a119);
  a102=(a102+a103);
  a126=(a126-a102);
  a102=(a127*a003);
  a149=(a014*a149);
  a102=(a102+a149);
  a126=(a126-a102);
  a102=(a131*a003);
  a149=(a014*a150);
  a102=(a102+a149);
  a126=(a126-a102);
  a102=(a134*a003);
  a149=(a014*a151);
  a102=(a102+a149);
  a126=(a126-a102);
  a102=(a137*a003);
  a149=(a014*a152);
  a102=(a102+a149);
  a126=(a126-a102);
  a102=(a139*a003);
  a149=(a014*a122);
  a102=(a102+a149);
  a126=(a126-a102);
  a102=(a140*a128);
  a109=(a085*a109);
  a102=(a102+a109);
  a126=(a126-a102);
  a102=(a141*a128);
  a109=(a085*a121);
  a102=(a102+a109);
  a126=(a126-a102);
  a102=(a143*a128);
  a109=(a085*a123);
  a102=(a102+a109);
  a126=(a126-a102);
  a102=(a145*a128);
  a109=(a085*a125);
  a102=(a102+a109);
  a126=(a126-a102);
  a128=(a147*a128);
  a102=(a085*a070);
  a128=(a128+a102);
  a126=(a126-a128);
  a126=(a126/a087);
  if (res[0]!=0) res[0][124]=a126;
  a126=(-a050);
  if (res[0]!=0) res[0][125]=a126;
  if (res[0]!=0) res[0][126]=a000;
  a126=(a116*a129);
  a126=(-a126);
  if (res[0]!=0) res[0][127]=a126;
  a126=(a116*a027);
  if (res[0]!=0) res[0][128]=a126;
  a126=(a091*a063);
  a126=(a010*a126);
  a126=(a030*a126);
  a128=(a026*a150);
  a102=(a043*a151);
  a128=(a128+a102);
  a102=(a056*a152);
  a128=(a128+a102);
  a102=(a069*a122);
  a128=(a128+a102);
  a126=(a126-a128);
  a128=(a091*a063);
  a128=(a040*a128);
  a128=(a046*a128);
  a126=(a126+a128);
  a128=(a091*a063);
  a128=(a052*a128);
  a128=(a059*a128);
  a126=(a126+a128);
  a063=(a091*a063);
  a063=(a065*a063);
  a063=(a071*a063);
  a126=(a126+a063);
  a063=(a101*a126);
  a128=(a026*a132);
  a102=(a043*a117);
  a128=(a128+a102);
  a102=(a056*a124);
  a128=(a128+a102);
  a102=(a069*a028);
  a128=(a128+a102);
  a121=(a114*a121);
  a128=(a128-a121);
  a123=(a093*a123);
  a128=(a128-a123);
  a125=(a095*a125);
  a128=(a128-a125);
  a070=(a097*a070);
  a128=(a128-a070);
  a070=(a111*a128);
  a063=(a063+a070);
  a150=(a114*a150);
  a132=(a030*a132);
  a117=(a046*a117);
  a132=(a132+a117);
  a124=(a059*a124);
  a132=(a132+a124);
  a028=(a071*a028);
  a132=(a132+a028);
  a150=(a150-a132);
  a151=(a093*a151);
  a150=(a150+a151);
  a152=(a095*a152);
  a150=(a150+a152);
  a122=(a097*a122);
  a150=(a150+a122);
  a122=(a099*a150);
  a063=(a063+a122);
  a063=(a063/a104);
  if (res[0]!=0) res[0][129]=a063;
  a063=(a111*a150);
  a122=(a115*a126);
  a063=(a063+a122);
  a122=(a075*a128);
  a063=(a063+a122);
  a063=(a063/a104);
  if (res[0]!=0) res[0][130]=a063;
  a150=(a101*a150);
  a128=(a115*a128);
  a150=(a150+a128);
  a126=(a113*a126);
  a150=(a150+a126);
  a150=(a150/a104);
  if (res[0]!=0) res[0][131]=a150;
  if (res[0]!=0) res[0][132]=a000;
  if (res[0]!=0) res[0][133]=a000;
  if (res[0]!=0) res[0][134]=a000;
  if (res[0]!=0) res[0][135]=a000;
  if (res[0]!=0) res[0][136]=a000;
  if (res[0]!=0) res[0][137]=a000;
  if (res[0]!=0) res[0][138]=a000;
  a150=(a001*a003);
  a015=(a015*a006);
  a126=(a018*a015);
  a128=(a020*a003);
  a126=(a126-a128);
  a063=(a120*a004);
  a122=(a022*a063);
  a126=(a126+a122);
  a122=(a029*a126);
  a122=(a122/a034);
  a122=(a035*a122);
  a122=(a012*a122);
  a152=(a018*a015);
  a128=(a128-a152);
  a152=(a022*a063);
  a128=(a128-a152);
  a152=(a038*a128);
  a122=(a122+a152);
  a152=(a009*a122);
  a150=(a150-a152);
  a152=(a118*a003);
  a151=(a045*a126);
  a151=(a151/a034);
  a151=(a049*a151);
  a151=(a042*a151);
  a132=(a051*a128);
  a151=(a151+a132);
  a132=(a009*a151);
  a152=(a152-a132);
  a150=(a150+a152);
  a152=(a044*a003);
  a132=(a058*a126);
  a132=(a132/a034);
  a132=(a062*a132);
  a132=(a055*a132);
  a028=(a064*a128);
  a132=(a132+a028);
  a028=(a009*a132);
  a152=(a152-a028);
  a150=(a150+a152);
  a152=(a057*a003);
  a126=(a019*a126);
  a126=(a126/a034);
  a126=(a074*a126);
  a126=(a068*a126);
  a028=(a076*a128);
  a126=(a126+a028);
  a028=(a009*a126);
  a152=(a152-a028);
  a150=(a150+a152);
  a152=(a018*a081);
  a028=(a022*a003);
  a124=(a020*a063);
  a028=(a028+a124);
  a152=(a152-a028);
  a028=(a079*a152);
  a124=(a086*a128);
  a117=(a022*a007);
  a070=(a020*a081);
  a117=(a117+a070);
  a070=(a088*a117);
  a124=(a124+a070);
  a070=(a089*a152);
  a124=(a124+a070);
  a124=(a124/a090);
  a070=(a005*a124);
  a028=(a028+a070);
  a028=(a078*a028);
  a070=(a023*a028);
  a125=(a140*a063);
  a070=(a070-a125);
  a150=(a150-a070);
  a070=(a092*a152);
  a125=(a023*a070);
  a123=(a141*a063);
  a125=(a125-a123);
  a150=(a150-a125);
  a125=(a094*a152);
  a123=(a023*a125);
  a121=(a143*a063);
  a123=(a123-a121);
  a150=(a150-a123);
  a123=(a096*a152);
  a121=(a023*a123);
  a102=(a145*a063);
  a121=(a121-a102);
  a150=(a150-a121);
  a121=(a098*a152);
  a102=(a023*a121);
  a109=(a147*a063);
  a102=(a102-a109);
  a150=(a150-a102);
  a102=(a127*a081);
  a109=(a079*a117);
  a149=(a080*a124);
  a109=(a109+a149);
  a109=(a100*a109);
  a149=(a084*a109);
  a102=(a102+a149);
  a150=(a150-a102);
  a102=(a131*a081);
  a149=(a092*a117);
  a103=(a084*a149);
  a102=(a102+a103);
  a150=(a150-a102);
  a102=(a134*a081);
  a103=(a094*a117);
  a119=(a084*a103);
  a102=(a102+a119);
  a150=(a150-a102);
  a102=(a137*a081);
  a119=(a096*a117);
  a148=(a084*a119);
  a102=(a102+a148);
  a150=(a150-a102);
  a102=(a139*a081);
  a117=(a098*a117);
  a148=(a084*a117);
  a102=(a102+a148);
  a150=(a150-a102);
  a102=(a135*a003);
  a128=(a079*a128);
  a124=(a021*a124);
  a128=(a128+a124);
  a128=(a106*a128);
  a124=(a009*a128);
  a102=(a102+a124);
  a150=(a150-a102);
  a150=(a150/a087);
  if (res[0]!=0) res[0][139]=a150;
  a150=(a135*a015);
  a102=(a017*a128);
  a150=(a150+a102);
  a102=(a001*a015);
  a124=(a017*a122);
  a102=(a102-a124);
  a124=(a118*a015);
  a148=(a017*a151);
  a124=(a124-a148);
  a102=(a102+a124);
  a124=(a044*a015);
  a148=(a017*a132);
  a124=(a124-a148);
  a102=(a102+a124);
  a015=(a057*a015);
  a124=(a017*a126);
  a015=(a015-a124);
  a102=(a102+a015);
  a150=(a150-a102);
  a102=(a024*a109);
  a150=(a150+a102);
  a102=(a024*a149);
  a150=(a150+a102);
  a102=(a024*a103);
  a150=(a150+a102);
  a102=(a024*a119);
  a150=(a150+a102);
  a102=(a024*a117);
  a150=(a150+a102);
  a102=(a140*a081);
  a015=(a083*a028);
  a102=(a102+a015);
  a150=(a150-a102);
  a102=(a141*a081);
  a015=(a083*a070);
  a102=(a102+a015);
  a150=(a150-a102);
  a102=(a143*a081);
  a015=(a083*a125);
  a102=(a102+a015);
  a150=(a150-a102);
  a102=(a145*a081);
  a015=(a083*a123);
  a102=(a102+a015);
  a150=(a150-a102);
  a081=(a147*a081);
  a102=(a083*a121);
  a081=(a081+a102);
  a150=(a150-a081);
  a150=(a150/a087);
  if (res[0]!=0) res[0][140]=a150;
  a150=(a135*a063);
  a128=(a025*a128);
  a150=(a150+a128);
  a128=(a001*a063);
  a081=(a025*a122);
  a128=(a128-a081);
  a081=(a118*a063);
  a102=(a025*a151);
  a081=(a081-a102);
  a128=(a128+a081);
  a081=(a044*a063);
  a102=(a025*a132);
  a081=(a081-a102);
  a128=(a128+a081);
  a063=(a057*a063);
  a081=(a025*a126);
  a063=(a063-a081);
  a128=(a128+a063);
  a150=(a150-a128);
  a128=(a127*a007);
  a109=(a014*a109);
  a128=(a128+a109);
  a150=(a150-a128);
  a128=(a131*a007);
  a109=(a014*a149);
  a128=(a128+a109);
  a150=(a150-a128);
  a128=(a134*a007);
  a109=(a014*a103);
  a128=(a128+a109);
  a150=(a150-a128);
  a128=(a137*a007);
  a109=(a014*a119);
  a128=(a128+a109);
  a150=(a150-a128);
  a007=(a139*a007);
  a128=(a014*a117);
  a007=(a007+a128);
  a150=(a150-a007);
  a028=(a085*a028);
  a007=(a140*a003);
  a028=(a028-a007);
  a150=(a150-a028);
  a028=(a085*a070);
  a007=(a141*a003);
  a028=(a028-a007);
  a150=(a150-a028);
  a028=(a085*a125);
  a007=(a143*a003);
  a028=(a028-a007);
  a150=(a150-a028);
  a028=(a085*a123);
  a007=(a145*a003);
  a028=(a028-a007);
  a150=(a150-a028);
  a028=(a085*a121);
  a007=(a147*a003);
  a028=(a028-a007);
  a150=(a150-a028);
  a150=(a150/a087);
  if (res[0]!=0) res[0][141]=a150;
  a150=(a116*a027);
  a150=(-a150);
  if (res[0]!=0) res[0][142]=a150;
  a150=(a116*a129);
  if (res[0]!=0) res[0][143]=a150;
  if (res[0]!=0) res[0][144]=a000;
  a150=(-a050);
  if (res[0]!=0) res[0][145]=a150;
  a150=(a091*a152);
  a150=(a010*a150);
  a150=(a030*a150);
  a028=(a026*a149);
  a007=(a043*a103);
  a028=(a028+a007);
  a007=(a056*a119);
  a028=(a028+a007);
  a007=(a069*a117);
  a028=(a028+a007);
  a150=(a150-a028);
  a028=(a091*a152);
  a028=(a040*a028);
  a028=(a046*a028);
  a150=(a150+a028);
  a028=(a091*a152);
  a028=(a052*a028);
  a028=(a059*a028);
  a150=(a150+a028);
  a152=(a091*a152);
  a152=(a065*a152);
  a152=(a071*a152);
  a150=(a150+a152);
  a152=(a101*a150);
  a028=(a026*a122);
  a007=(a043*a151);
  a028=(a028+a007);
  a007=(a056*a132);
  a028=(a028+a007);
  a007=(a069*a126);
  a028=(a028+a007);
  a070=(a114*a070);
  a028=(a028-a070);
  a125=(a093*a125);
  a028=(a028-a125);
  a123=(a095*a123);
  a028=(a028-a123);
  a121=(a097*a121);
  a028=(a028-a121);
  a121=(a111*a028);
  a152=(a152+a121);
  a149=(a114*a149);
  a122=(a030*a122);
  a151=(a046*a151);
  a122=(a122+a151);
  a132=(a059*a132);
  a122=(a122+a132);
  a126=(a071*a126);
  a122=(a122+a126);
  a149=(a149-a122);
  a103=(a093*a103);
  a149=(a149+a103);
  a119=(a095*a119);
  a149=(a149+a119);
  a117=(a097*a117);
  a149=(a149+a117);
  a117=(a099*a149);
  a152=(a152+a117);
  a152=(a152/a104);
  if (res[0]!=0) res[0][146]=a152;
  a152=(a111*a149);
  a117=(a115*a150);
  a152=(a152+a117);
  a117=(a075*a028);
  a152=(a152+a117);
  a152=(a152/a104);
  if (res[0]!=0) res[0][147]=a152;
  a149=(a101*a149);
  a028=(a115*a028);
  a149=(a149+a028);
  a150=(a113*a150);
  a149=(a149+a150);
  a149=(a149/a104);
  if (res[0]!=0) res[0][148]=a149;
  if (res[0]!=0) res[0][149]=a000;
  if (res[0]!=0) res[0][150]=a000;
  if (res[0]!=0) res[0][151]=a000;
  if (res[0]!=0) res[0][152]=a000;
  if (res[0]!=0) res[0][153]=a000;
  if (res[0]!=0) res[0][154]=a000;
  if (res[0]!=0) res[0][155]=a000;
  a149=(2.*a008);
  a150=(a001*a149);
  a028=(a018*a016);
  a152=(a020*a149);
  a028=(a028-a152);
  a117=(a029*a028);
  a117=(a117/a034);
  a117=(a035*a117);
  a117=(a012*a117);
  a119=(a018*a016);
  a152=(a152-a119);
  a119=(a038*a152);
  a117=(a117+a119);
  a119=(a009*a117);
  a150=(a150-a119);
  a119=(a118*a149);
  a103=(a045*a028);
  a103=(a103/a034);
  a103=(a049*a103);
  a103=(a042*a103);
  a122=(a051*a152);
  a103=(a103+a122);
  a122=(a009*a103);
  a119=(a119-a122);
  a150=(a150+a119);
  a119=(a044*a149);
  a122=(a058*a028);
  a122=(a122/a034);
  a122=(a062*a122);
  a122=(a055*a122);
  a126=(a064*a152);
  a122=(a122+a126);
  a126=(a009*a122);
  a119=(a119-a126);
  a150=(a150+a119);
  a119=(a057*a149);
  a028=(a019*a028);
  a028=(a028/a034);
  a028=(a074*a028);
  a028=(a068*a028);
  a126=(a076*a152);
  a028=(a028+a126);
  a126=(a009*a028);
  a119=(a119-a126);
  a150=(a150+a119);
  a119=(a022*a077);
  a120=(a120*a006);
  a126=(a020*a120);
  a119=(a119-a126);
  a126=(a018*a003);
  a119=(a119+a126);
  a126=(a079*a119);
  a086=(a086*a152);
  a132=(2.*a004);
  a022=(a022*a132);
  a020=(a020*a003);
  a022=(a022-a020);
  a018=(a018*a120);
  a022=(a022-a018);
  a088=(a088*a022);
  a086=(a086+a088);
  a089=(a089*a119);
  a086=(a086+a089);
  a086=(a086/a090);
  a005=(a005*a086);
  a126=(a126+a005);
  a078=(a078*a126);
  a126=(a023*a078);
  a005=(a140*a120);
  a126=(a126-a005);
  a150=(a150-a126);
  a126=(a092*a119);
  a005=(a023*a126);
  a090=(a141*a120);
  a005=(a005-a090);
  a150=(a150-a005);
  a005=(a094*a119);
  a090=(a023*a005);
  a089=(a143*a120);
  a090=(a090-a089);
  a150=(a150-a090);
  a090=(a096*a119);
  a089=(a023*a090);
  a088=(a145*a120);
  a089=(a089-a088);
  a150=(a150-a089);
  a089=(a098*a119);
  a088=(a023*a089);
  a018=(a147*a120);
  a088=(a088-a018);
  a150=(a150-a088);
  a088=(a079*a022);
  a080=(a080*a086);
  a088=(a088+a080);
  a100=(a100*a088);
  a088=(a084*a100);
  a080=(a127*a003);
  a088=(a088-a080);
  a150=(a150-a088);
  a088=(a092*a022);
  a080=(a084*a088);
  a018=(a131*a003);
  a080=(a080-a018);
  a150=(a150-a080);
  a080=(a094*a022);
  a018=(a084*a080);
  a020=(a134*a003);
  a018=(a018-a020);
  a150=(a150-a018);
  a018=(a096*a022);
  a020=(a084*a018);
  a151=(a137*a003);
  a020=(a020-a151);
  a150=(a150-a020);
  a022=(a098*a022);
  a020=(a084*a022);
  a151=(a139*a003);
  a020=(a020-a151);
  a150=(a150-a020);
  a149=(a135*a149);
  a079=(a079*a152);
  a021=(a021*a086);
  a079=(a079+a021);
  a106=(a106*a079);
  a079=(a009*a106);
  a149=(a149+a079);
  a150=(a150-a149);
  a150=(a150/a087);
  if (res[0]!=0) res[0][156]=a150;
  a135=(a135*a016);
  a150=(a017*a106);
  a135=(a135+a150);
  a001=(a001*a016);
  a150=(a017*a117);
  a001=(a001-a150);
  a118=(a118*a016);
  a150=(a017*a103);
  a118=(a118-a150);
  a001=(a001+a118);
  a044=(a044*a016);
  a118=(a017*a122);
  a044=(a044-a118);
  a001=(a001+a044);
  a057=(a057*a016);
  a016=(a017*a028);
  a057=(a057-a016);
  a001=(a001+a057);
  a135=(a135-a001);
  a001=(a127*a120);
  a057=(a024*a100);
  a001=(a001+a057);
  a135=(a135+a001);
  a001=(a131*a120);
  a057=(a024*a088);
  a001=(a001+a057);
  a135=(a135+a001);
  a001=(a134*a120);
  a057=(a024*a080);
  a001=(a001+a057);
  a135=(a135+a001);
  a001=(a137*a120);
  a057=(a024*a018);
  a001=(a001+a057);
  a135=(a135+a001);
  a120=(a139*a120);
  a001=(a024*a022);
  a120=(a120+a001);
  a135=(a135+a120);
  a120=(a140*a003);
  a001=(a083*a078);
  a120=(a120+a001);
  a135=(a135-a120);
  a120=(a141*a003);
  a001=(a083*a126);
  a120=(a120+a001);
  a135=(a135-a120);
  a120=(a143*a003);
  a001=(a083*a005);
  a120=(a120+a001);
  a135=(a135-a120);
  a120=(a145*a003);
  a001=(a083*a090);
  a120=(a120+a001);
  a135=(a135-a120);
  a003=(a147*a003);
  a120=(a083*a089);
  a003=(a003+a120);
  a135=(a135-a003);
  a135=(a135/a087);
  if (res[0]!=0) res[0][157]=a135;
  a106=(a025*a106);
  a135=(a025*a117);
  a003=(a025*a103);
  a135=(a135+a003);
  a003=(a025*a122);
  a135=(a135+a003);
  a003=(a025*a028);
  a135=(a135+a003);
  a106=(a106+a135);
  a127=(a127*a132);
  a100=(a014*a100);
  a127=(a127+a100);
  a106=(a106-a127);
  a131=(a131*a132);
  a127=(a014*a088);
  a131=(a131+a127);
  a106=(a106-a131);
  a134=(a134*a132);
  a131=(a014*a080);
  a134=(a134+a131);
  a106=(a106-a134);
  a137=(a137*a132);
  a134=(a014*a018);
  a137=(a137+a134);
  a106=(a106-a137);
  a139=(a139*a132);
  a132=(a014*a022);
  a139=(a139+a132);
  a106=(a106-a139);
  a140=(a140*a077);
  a078=(a085*a078);
  a140=(a140+a078);
  a106=(a106-a140);
  a141=(a141*a077);
  a140=(a085*a126);
  a141=(a141+a140);
  a106=(a106-a141);
  a143=(a143*a077);
  a141=(a085*a005);
  a143=(a143+a141);
  a106=(a106-a143);
  a145=(a145*a077);
  a143=(a085*a090);
  a145=(a145+a143);
  a106=(a106-a145);
  a147=(a147*a077);
  a077=(a085*a089);
  a147=(a147+a077);
  a106=(a106-a147);
  a106=(a106/a087);
  if (res[0]!=0) res[0][158]=a106;
  a106=(a116*a129);
  a106=(-a106);
  if (res[0]!=0) res[0][159]=a106;
  a106=(a116*a027);
  a106=(-a106);
  if (res[0]!=0) res[0][160]=a106;
  if (res[0]!=0) res[0][161]=a050;
  if (res[0]!=0) res[0][162]=a000;
  a050=(a091*a119);
  a050=(a010*a050);
  a050=(a030*a050);
  a106=(a026*a088);
  a147=(a043*a080);
  a106=(a106+a147);
  a147=(a056*a018);
  a106=(a106+a147);
  a147=(a069*a022);
  a106=(a106+a147);
  a050=(a050-a106);
  a106=(a091*a119);
  a106=(a040*a106);
  a106=(a046*a106);
  a050=(a050+a106);
  a106=(a091*a119);
  a106=(a052*a106);
  a106=(a059*a106);
  a050=(a050+a106);
  a119=(a091*a119);
  a119=(a065*a119);
  a119=(a071*a119);
  a050=(a050+a119);
  a119=(a101*a050);
  a106=(a026*a117);
  a147=(a043*a103);
  a106=(a106+a147);
  a147=(a056*a122);
  a106=(a106+a147);
  a147=(a069*a028);
  a106=(a106+a147);
  a126=(a114*a126);
  a106=(a106-a126);
  a005=(a093*a005);
  a106=(a106-a005);
  a090=(a095*a090);
  a106=(a106-a090);
  a089=(a097*a089);
  a106=(a106-a089);
  a089=(a111*a106);
  a119=(a119+a089);
  a088=(a114*a088);
  a117=(a030*a117);
  a103=(a046*a103);
  a117=(a117+a103);
  a122=(a059*a122);
  a117=(a117+a122);
  a028=(a071*a028);
  a117=(a117+a028);
  a088=(a088-a117);
  a080=(a093*a080);
  a088=(a088+a080);
  a018=(a095*a018);
  a088=(a088+a018);
  a022=(a097*a022);
  a088=(a088+a022);
  a022=(a099*a088);
  a119=(a119+a022);
  a119=(a119/a104);
  if (res[0]!=0) res[0][163]=a119;
  a119=(a111*a088);
  a022=(a115*a050);
  a119=(a119+a022);
  a022=(a075*a106);
  a119=(a119+a022);
  a119=(a119/a104);
  if (res[0]!=0) res[0][164]=a119;
  a088=(a101*a088);
  a106=(a115*a106);
  a088=(a088+a106);
  a050=(a113*a050);
  a088=(a088+a050);
  a088=(a088/a104);
  if (res[0]!=0) res[0][165]=a088;
  if (res[0]!=0) res[0][166]=a000;
  if (res[0]!=0) res[0][167]=a000;
  if (res[0]!=0) res[0][168]=a000;
  if (res[0]!=0) res[0][169]=a000;
  if (res[0]!=0) res[0][170]=a000;
  if (res[0]!=0) res[0][171]=a000;
  if (res[0]!=0) res[0][172]=a000;
  a088=(a029*a030);
  a088=(a088/a034);
  a088=(a035*a088);
  a088=(a012*a088);
  a050=(a038*a030);
  a088=(a088-a050);
  a050=(a009*a088);
  a106=(a045*a046);
  a106=(a106/a034);
  a106=(a049*a106);
  a106=(a042*a106);
  a119=(a051*a046);
  a106=(a106-a119);
  a119=(a009*a106);
  a050=(a050+a119);
  a119=(a058*a059);
  a119=(a119/a034);
  a119=(a062*a119);
  a119=(a055*a119);
  a022=(a064*a059);
  a119=(a119-a022);
  a022=(a009*a119);
  a050=(a050+a022);
  a022=(a019*a071);
  a022=(a022/a034);
  a022=(a074*a022);
  a022=(a068*a022);
  a018=(a076*a071);
  a022=(a022-a018);
  a018=(a009*a022);
  a050=(a050+a018);
  a018=(a092*a114);
  a080=(a084*a018);
  a050=(a050+a080);
  a080=(a094*a093);
  a117=(a084*a080);
  a050=(a050+a117);
  a117=(a096*a095);
  a028=(a084*a117);
  a050=(a050+a028);
  a028=(a098*a097);
  a122=(a084*a028);
  a050=(a050+a122);
  a050=(a050/a087);
  if (res[0]!=0) res[0][173]=a050;
  a050=(a017*a088);
  a122=(a017*a106);
  a050=(a050+a122);
  a122=(a017*a119);
  a050=(a050+a122);
  a122=(a017*a022);
  a050=(a050+a122);
  a122=(a024*a018);
  a050=(a050+a122);
  a122=(a024*a080);
  a050=(a050+a122);
  a122=(a024*a117);
  a050=(a050+a122);
  a122=(a024*a028);
  a050=(a050+a122);
  a050=(a050/a087);
  a050=(-a050);
  if (res[0]!=0) res[0][174]=a050;
  a050=(a014*a018);
  a122=(a025*a088);
  a103=(a025*a106);
  a122=(a122+a103);
  a103=(a025*a119);
  a122=(a122+a103);
  a103=(a025*a022);
  a122=(a122+a103);
  a050=(a050-a122);
  a122=(a014*a080);
  a050=(a050+a122);
  a122=(a014*a117);
  a050=(a050+a122);
  a122=(a014*a028);
  a050=(a050+a122);
  a050=(a050/a087);
  if (res[0]!=0) res[0][175]=a050;
  a050=(a116*a008);
  a050=(-a050);
  if (res[0]!=0) res[0][176]=a050;
  a050=(a116*a002);
  if (res[0]!=0) res[0][177]=a050;
  a050=(a116*a006);
  if (res[0]!=0) res[0][178]=a050;
  a050=(a116*a004);
  a050=(-a050);
  if (res[0]!=0) res[0][179]=a050;
  a050=(a027*a105);
  a122=(a026*a018);
  a050=(a050+a122);
  a122=(a043*a080);
  a050=(a050+a122);
  a122=(a056*a117);
  a050=(a050+a122);
  a122=(a069*a028);
  a050=(a050+a122);
  a122=(a031*a107);
  a103=(a107*a031);
  a089=(a108*a027);
  a103=(a103+a089);
  a089=(a082*a129);
  a103=(a103+a089);
  a122=(a122+a103);
  a050=(a050-a122);
  a122=(a101*a050);
  a089=(a031*a039);
  a090=(a039*a031);
  a005=(a082*a027);
  a090=(a090+a005);
  a005=(a112*a129);
  a090=(a090+a005);
  a089=(a089+a090);
  a005=(a026*a088);
  a089=(a089-a005);
  a005=(a043*a106);
  a089=(a089-a005);
  a005=(a056*a119);
  a089=(a089-a005);
  a005=(a069*a022);
  a089=(a089-a005);
  a005=(a129*a105);
  a089=(a089-a005);
  a005=arg[3]? arg[3][24] : 0;
  a126=(a052*a005);
  a089=(a089-a126);
  a126=(a065*a005);
  a089=(a089-a126);
  a126=(a005*a010);
  a089=(a089+a126);
  a126=(a005*a040);
  a089=(a089+a126);
  a126=(a111*a089);
  a122=(a122+a126);
  a088=(a030*a088);
  a106=(a046*a106);
  a088=(a088+a106);
  a119=(a059*a119);
  a088=(a088+a119);
  a022=(a071*a022);
  a088=(a088+a022);
  a018=(a114*a018);
  a088=(a088-a018);
  a080=(a093*a080);
  a088=(a088-a080);
  a117=(a095*a117);
  a088=(a088-a117);
  a028=(a097*a028);
  a088=(a088-a028);
  a028=(a129*a107);
  a088=(a088+a028);
  a028=(a027*a039);
  a088=(a088-a028);
  a028=(a099*a088);
  a122=(a122+a028);
  a122=(a122/a104);
  if (res[0]!=0) res[0][180]=a122;
  a122=(a111*a088);
  a028=(a115*a050);
  a122=(a122+a028);
  a028=(a075*a089);
  a122=(a122+a028);
  a122=(a122/a104);
  if (res[0]!=0) res[0][181]=a122;
  a088=(a101*a088);
  a089=(a115*a089);
  a088=(a088+a089);
  a050=(a113*a050);
  a088=(a088+a050);
  a088=(a088/a104);
  if (res[0]!=0) res[0][182]=a088;
  if (res[0]!=0) res[0][183]=a000;
  if (res[0]!=0) res[0][184]=a000;
  if (res[0]!=0) res[0][185]=a000;
  if (res[0]!=0) res[0][186]=a000;
  if (res[0]!=0) res[0][187]=a000;
  if (res[0]!=0) res[0][188]=a000;
  if (res[0]!=0) res[0][189]=a000;
  a038=(a038*a026);
  a029=(a029*a026);
  a029=(a029/a034);
  a035=(a035*a029);
  a012=(a012*a035);
  a038=(a038-a012);
  a012=(a009*a038);
  a051=(a051*a043);
  a045=(a045*a043);
  a045=(a045/a034);
  a049=(a049*a045);
  a042=(a042*a049);
  a051=(a051-a042);
  a042=(a009*a051);
  a012=(a012+a042);
  a064=(a064*a056);
  a058=(a058*a056);
  a058=(a058/a034);
  a062=(a062*a058);
  a055=(a055*a062);
  a064=(a064-a055);
  a055=(a009*a064);
  a012=(a012+a055);
  a076=(a076*a069);
  a019=(a019*a069);
  a019=(a019/a034);
  a074=(a074*a019);
  a068=(a068*a074);
  a076=(a076-a068);
  a068=(a009*a076);
  a012=(a012+a068);
  a068=(a092*a114);
  a074=(a023*a068);
  a012=(a012-a074);
  a074=(a094*a093);
  a019=(a023*a074);
  a012=(a012-a019);
  a019=(a096*a095);
  a034=(a023*a019);
  a012=(a012-a034);
  a034=(a098*a097);
  a055=(a023*a034);
  a012=(a012-a055);
  a012=(a012/a087);
  if (res[0]!=0) res[0][190]=a012;
  a012=(a017*a038);
  a055=(a017*a051);
  a012=(a012+a055);
  a055=(a017*a064);
  a012=(a012+a055);
  a055=(a017*a076);
  a012=(a012+a055);
  a055=(a083*a068);
  a012=(a012+a055);
  a055=(a083*a074);
  a012=(a012+a055);
  a055=(a083*a019);
  a012=(a012+a055);
  a055=(a083*a034);
  a012=(a012+a055);
  a012=(a012/a087);
  a012=(-a012);
  if (res[0]!=0) res[0][191]=a012;
  a012=(a025*a038);
  a055=(a025*a051);
  a012=(a012+a055);
  a055=(a025*a064);
  a012=(a012+a055);
  a055=(a025*a076);
  a012=(a012+a055);
  a055=(a085*a068);
  a012=(a012+a055);
  a055=(a085*a074);
  a012=(a012+a055);
  a055=(a085*a019);
  a012=(a012+a055);
  a055=(a085*a034);
  a012=(a012+a055);
  a012=(a012/a087);
  a012=(-a012);
  if (res[0]!=0) res[0][192]=a012;
  a004=(a116*a004);
  a012=(-a004);
  if (res[0]!=0) res[0][193]=a012;
  a006=(a116*a006);
  a012=(-a006);
  if (res[0]!=0) res[0][194]=a012;
  a002=(a116*a002);
  if (res[0]!=0) res[0][195]=a002;
  a116=(a116*a008);
  if (res[0]!=0) res[0][196]=a116;
  a008=(a027*a107);
  a105=(a105*a031);
  a012=(a107*a027);
  a105=(a105+a012);
  a012=(a039*a129);
  a105=(a105+a012);
  a008=(a008+a105);
  a012=(a031*a108);
  a008=(a008-a012);
  a012=(a091*a114);
  a012=(a010*a012);
  a012=(a030*a012);
  a008=(a008+a012);
  a012=(a091*a093);
  a012=(a040*a012);
  a012=(a046*a012);
  a008=(a008+a012);
  a012=(a091*a095);
  a012=(a052*a012);
  a012=(a059*a012);
  a008=(a008+a012);
  a012=(a091*a097);
  a012=(a065*a012);
  a012=(a071*a012);
  a008=(a008+a012);
  a012=(a101*a008);
  a055=(a031*a082);
  a062=(a026*a038);
  a055=(a055-a062);
  a062=(a043*a051);
  a055=(a055-a062);
  a062=(a056*a064);
  a055=(a055-a062);
  a062=(a069*a076);
  a055=(a055-a062);
  a068=(a114*a068);
  a055=(a055-a068);
  a074=(a093*a074);
  a055=(a055-a074);
  a019=(a095*a019);
  a055=(a055-a019);
  a034=(a097*a034);
  a055=(a055-a034);
  a107=(a129*a107);
  a055=(a055-a107);
  a107=(a111*a055);
  a012=(a012+a107);
  a038=(a030*a038);
  a051=(a046*a051);
  a038=(a038+a051);
  a064=(a059*a064);
  a038=(a038+a064);
  a076=(a071*a076);
  a038=(a038+a076);
  a108=(a129*a108);
  a038=(a038+a108);
  a108=(a052*a005);
  a038=(a038+a108);
  a108=(a065*a005);
  a038=(a038+a108);
  a108=(a027*a082);
  a108=(a108+a090);
  a038=(a038-a108);
  a108=(a010*a005);
  a038=(a038-a108);
  a108=(a040*a005);
  a038=(a038-a108);
  a108=(a099*a038);
  a012=(a012+a108);
  a012=(a012/a104);
  if (res[0]!=0) res[0][197]=a012;
  a012=(a111*a038);
  a108=(a115*a008);
  a012=(a012+a108);
  a108=(a075*a055);
  a012=(a012+a108);
  a012=(a012/a104);
  if (res[0]!=0) res[0][198]=a012;
  a038=(a101*a038);
  a055=(a115*a055);
  a038=(a038+a055);
  a008=(a113*a008);
  a038=(a038+a008);
  a038=(a038/a104);
  if (res[0]!=0) res[0][199]=a038;
  if (res[0]!=0) res[0][200]=a000;
  if (res[0]!=0) res[0][201]=a000;
  if (res[0]!=0) res[0][202]=a000;
  if (res[0]!=0) res[0][203]=a000;
  if (res[0]!=0) res[0][204]=a000;
  if (res[0]!=0) res[0][205]=a000;
  if (res[0]!=0) res[0][206]=a000;
  a038=(a092*a030);
  a008=(a023*a038);
  a055=(a094*a046);
  a012=(a023*a055);
  a008=(a008+a012);
  a012=(a096*a059);
  a108=(a023*a012);
  a008=(a008+a108);
  a108=(a098*a071);
  a090=(a023*a108);
  a008=(a008+a090);
  a092=(a092*a026);
  a090=(a084*a092);
  a008=(a008-a090);
  a094=(a094*a043);
  a090=(a084*a094);
  a008=(a008-a090);
  a096=(a096*a056);
  a090=(a084*a096);
  a008=(a008-a090);
  a098=(a098*a069);
  a090=(a084*a098);
  a008=(a008-a090);
  a008=(a008/a087);
  if (res[0]!=0) res[0][207]=a008;
  a008=(a024*a092);
  a090=(a024*a094);
  a008=(a008+a090);
  a090=(a024*a096);
  a008=(a008+a090);
  a090=(a024*a098);
  a008=(a008+a090);
  a090=(a083*a038);
  a008=(a008+a090);
  a090=(a083*a055);
  a008=(a008+a090);
  a090=(a083*a012);
  a008=(a008+a090);
  a090=(a083*a108);
  a008=(a008+a090);
  a008=(a008/a087);
  if (res[0]!=0) res[0][208]=a008;
  a008=(a085*a038);
  a090=(a014*a092);
  a076=(a014*a094);
  a090=(a090+a076);
  a076=(a014*a096);
  a090=(a090+a076);
  a076=(a014*a098);
  a090=(a090+a076);
  a008=(a008-a090);
  a090=(a085*a055);
  a008=(a008+a090);
  a090=(a085*a012);
  a008=(a008+a090);
  a090=(a085*a108);
  a008=(a008+a090);
  a008=(a008/a087);
  if (res[0]!=0) res[0][209]=a008;
  a006=(-a006);
  if (res[0]!=0) res[0][210]=a006;
  if (res[0]!=0) res[0][211]=a004;
  a116=(-a116);
  if (res[0]!=0) res[0][212]=a116;
  if (res[0]!=0) res[0][213]=a002;
  a002=(a027*a039);
  a116=(a026*a092);
  a002=(a002-a116);
  a116=(a043*a094);
  a002=(a002-a116);
  a116=(a056*a096);
  a002=(a002-a116);
  a116=(a069*a098);
  a002=(a002-a116);
  a116=(a031*a082);
  a002=(a002-a116);
  a116=(a091*a030);
  a116=(a010*a116);
  a116=(a030*a116);
  a002=(a002-a116);
  a116=(a091*a046);
  a116=(a040*a116);
  a116=(a046*a116);
  a002=(a002-a116);
  a116=(a091*a059);
  a116=(a052*a116);
  a116=(a059*a116);
  a002=(a002-a116);
  a116=(a091*a071);
  a116=(a065*a116);
  a116=(a071*a116);
  a002=(a002-a116);
  a116=(a101*a002);
  a004=(a031*a112);
  a038=(a114*a038);
  a004=(a004+a038);
  a055=(a093*a055);
  a004=(a004+a055);
  a012=(a095*a012);
  a004=(a004+a012);
  a108=(a097*a108);
  a004=(a004+a108);
  a039=(a129*a039);
  a039=(a039+a105);
  a004=(a004-a039);
  a039=(a111*a004);
  a116=(a116+a039);
  a092=(a114*a092);
  a094=(a093*a094);
  a092=(a092+a094);
  a096=(a095*a096);
  a092=(a092+a096);
  a098=(a097*a098);
  a092=(a092+a098);
  a129=(a129*a082);
  a129=(a129+a103);
  a092=(a092+a129);
  a112=(a027*a112);
  a092=(a092-a112);
  a112=(a099*a092);
  a116=(a116+a112);
  a116=(a116/a104);
  if (res[0]!=0) res[0][214]=a116;
  a116=(a111*a092);
  a112=(a115*a002);
  a116=(a116+a112);
  a112=(a075*a004);
  a116=(a116+a112);
  a116=(a116/a104);
  if (res[0]!=0) res[0][215]=a116;
  a092=(a101*a092);
  a004=(a115*a004);
  a092=(a092+a004);
  a002=(a113*a002);
  a092=(a092+a002);
  a092=(a092/a104);
  if (res[0]!=0) res[0][216]=a092;
  if (res[0]!=0) res[0][217]=a000;
  if (res[0]!=0) res[0][218]=a000;
  if (res[0]!=0) res[0][219]=a000;
  if (res[0]!=0) res[0][220]=a000;
  if (res[0]!=0) res[0][221]=a000;
  if (res[0]!=0) res[0][222]=a000;
  if (res[0]!=0) res[0][223]=a000;
  a092=casadi_sign(a010);
  a092=(a010*a092);
  a011=(a011+a092);
  a092=(a013*a011);
  a033=(a033*a092);
  a032=(a032*a037);
  a033=(a033-a032);
  a032=(a009*a033);
  a092=(a110*a091);
  a002=(a023*a092);
  a032=(a032-a002);
  a130=(a130*a091);
  a002=(a084*a130);
  a032=(a032-a002);
  a032=(a032/a087);
  if (res[0]!=0) res[0][224]=a032;
  a032=(a024*a130);
  a002=(a017*a033);
  a032=(a032-a002);
  a002=(a083*a092);
  a032=(a032-a002);
  a032=(a032/a087);
  if (res[0]!=0) res[0][225]=a032;
  a032=(a025*a033);
  a002=(a014*a130);
  a032=(a032+a002);
  a002=(a085*a092);
  a032=(a032+a002);
  a032=(a032/a087);
  a032=(-a032);
  if (res[0]!=0) res[0][226]=a032;
  if (res[0]!=0) res[0][227]=a000;
  if (res[0]!=0) res[0][228]=a000;
  if (res[0]!=0) res[0][229]=a000;
  if (res[0]!=0) res[0][230]=a000;
  a110=(a110*a091);
  a110=(a030*a110);
  a032=arg[3]? arg[3][23] : 0;
  a011=(a032*a011);
  a002=(a026*a130);
  a011=(a011+a002);
  a110=(a110-a011);
  a011=(a101*a110);
  a002=(a031*a005);
  a026=(a026*a033);
  a092=(a114*a092);
  a026=(a026+a092);
  a002=(a002-a026);
  a026=(a111*a002);
  a011=(a011+a026);
  a030=(a030*a033);
  a114=(a114*a130);
  a030=(a030+a114);
  a027=(a005*a027);
  a030=(a030-a027);
  a114=(a099*a030);
  a011=(a011+a114);
  a011=(a011/a104);
  if (res[0]!=0) res[0][231]=a011;
  a011=(a111*a030);
  a114=(a115*a110);
  a011=(a011+a114);
  a114=(a075*a002);
  a011=(a011+a114);
  a011=(a011/a104);
  if (res[0]!=0) res[0][232]=a011;
  a030=(a101*a030);
  a002=(a115*a002);
  a030=(a030+a002);
  a110=(a113*a110);
  a030=(a030+a110);
  a030=(a030/a104);
  if (res[0]!=0) res[0][233]=a030;
  a030=arg[3]? arg[3][26] : 0;
  a010=(a030-a010);
  a110=arg[3]? arg[3][25] : 0;
  a002=arg[1]? arg[1][0] : 0;
  a002=(a110*a002);
  a010=(a010+a002);
  a002=(a010<=a000);
  a011=(a000<=a010);
  a011=(a011+a002);
  a002=(a002/a011);
  a011=arg[3]? arg[3][28] : 0;
  a002=(a002/a011);
  a114=(a000<=a010);
  a010=(a010<=a000);
  a010=(a010+a114);
  a114=(a114/a010);
  a010=arg[3]? arg[3][27] : 0;
  a114=(a114/a010);
  a002=(a002+a114);
  a002=(-a002);
  if (res[0]!=0) res[0][234]=a002;
  if (res[0]!=0) res[0][235]=a000;
  if (res[0]!=0) res[0][236]=a000;
  if (res[0]!=0) res[0][237]=a000;
  if (res[0]!=0) res[0][238]=a000;
  if (res[0]!=0) res[0][239]=a000;
  if (res[0]!=0) res[0][240]=a000;
  a002=casadi_sign(a040);
  a002=(a040*a002);
  a041=(a041+a002);
  a002=(a013*a041);
  a048=(a048*a002);
  a047=(a047*a037);
  a048=(a048-a047);
  a047=(a009*a048);
  a002=(a142*a091);
  a114=(a023*a002);
  a047=(a047-a114);
  a133=(a133*a091);
  a114=(a084*a133);
  a047=(a047-a114);
  a047=(a047/a087);
  if (res[0]!=0) res[0][241]=a047;
  a047=(a024*a133);
  a114=(a017*a048);
  a047=(a047-a114);
  a114=(a083*a002);
  a047=(a047-a114);
  a047=(a047/a087);
  if (res[0]!=0) res[0][242]=a047;
  a047=(a025*a048);
  a114=(a014*a133);
  a047=(a047+a114);
  a114=(a085*a002);
  a047=(a047+a114);
  a047=(a047/a087);
  a047=(-a047);
  if (res[0]!=0) res[0][243]=a047;
  if (res[0]!=0) res[0][244]=a000;
  if (res[0]!=0) res[0][245]=a000;
  if (res[0]!=0) res[0][246]=a000;
  if (res[0]!=0) res[0][247]=a000;
  a142=(a142*a091);
  a142=(a046*a142);
  a041=(a032*a041);
  a047=(a043*a133);
  a041=(a041+a047);
  a142=(a142-a041);
  a041=(a101*a142);
  a047=(a031*a005);
  a043=(a043*a048);
  a002=(a093*a002);
  a043=(a043+a002);
  a047=(a047-a043);
  a043=(a111*a047);
  a041=(a041+a043);
  a046=(a046*a048);
  a093=(a093*a133);
  a046=(a046+a093);
  a046=(a046-a027);
  a093=(a099*a046);
  a041=(a041+a093);
  a041=(a041/a104);
  if (res[0]!=0) res[0][248]=a041;
  a041=(a111*a046);
  a093=(a115*a142);
  a041=(a041+a093);
  a093=(a075*a047);
  a041=(a041+a093);
  a041=(a041/a104);
  if (res[0]!=0) res[0][249]=a041;
  a046=(a101*a046);
  a047=(a115*a047);
  a046=(a046+a047);
  a142=(a113*a142);
  a046=(a046+a142);
  a046=(a046/a104);
  if (res[0]!=0) res[0][250]=a046;
  if (res[0]!=0) res[0][251]=a000;
  a040=(a030-a040);
  a046=arg[1]? arg[1][1] : 0;
  a046=(a110*a046);
  a040=(a040+a046);
  a046=(a040<=a000);
  a142=(a000<=a040);
  a142=(a142+a046);
  a046=(a046/a142);
  a046=(a046/a011);
  a142=(a000<=a040);
  a040=(a040<=a000);
  a040=(a040+a142);
  a142=(a142/a040);
  a142=(a142/a010);
  a046=(a046+a142);
  a046=(-a046);
  if (res[0]!=0) res[0][252]=a046;
  if (res[0]!=0) res[0][253]=a000;
  if (res[0]!=0) res[0][254]=a000;
  if (res[0]!=0) res[0][255]=a000;
  if (res[0]!=0) res[0][256]=a000;
  if (res[0]!=0) res[0][257]=a000;
  a046=casadi_sign(a052);
  a142=(a013*a046);
  a142=(a052*a142);
  a142=(a142+a054);
  a061=(a061*a142);
  a060=(a060*a037);
  a061=(a061-a060);
  a060=(a009*a061);
  a142=(a144*a091);
  a054=(a023*a142);
  a060=(a060-a054);
  a136=(a136*a091);
  a054=(a084*a136);
  a060=(a060-a054);
  a060=(a060/a087);
  if (res[0]!=0) res[0][258]=a060;
  a060=(a024*a136);
  a054=(a017*a061);
  a060=(a060-a054);
  a054=(a083*a142);
  a060=(a060-a054);
  a060=(a060/a087);
  if (res[0]!=0) res[0][259]=a060;
  a060=(a025*a061);
  a054=(a014*a136);
  a060=(a060+a054);
  a054=(a085*a142);
  a060=(a060+a054);
  a060=(a060/a087);
  a060=(-a060);
  if (res[0]!=0) res[0][260]=a060;
  if (res[0]!=0) res[0][261]=a000;
  if (res[0]!=0) res[0][262]=a000;
  if (res[0]!=0) res[0][263]=a000;
  if (res[0]!=0) res[0][264]=a000;
  a046=(a032*a046);
  a046=(a052*a046);
  a053=(a053*a032);
  a046=(a046+a053);
  a053=(a056*a136);
  a046=(a046-a053);
  a144=(a144*a091);
  a144=(a059*a144);
  a046=(a046+a144);
  a144=(a101*a046);
  a056=(a056*a061);
  a142=(a095*a142);
  a056=(a056+a142);
  a005=(a005*a031);
  a056=(a056+a005);
  a031=(a111*a056);
  a144=(a144-a031);
  a059=(a059*a061);
  a095=(a095*a136);
  a059=(a059+a095);
  a059=(a059+a027);
  a095=(a099*a059);
  a144=(a144+a095);
  a144=(a144/a104);
  if (res[0]!=0) res[0][265]=a144;
  a144=(a111*a059);
  a095=(a115*a046);
  a144=(a144+a095);
  a095=(a075*a056);
  a144=(a144-a095);
  a144=(a144/a104);
  if (res[0]!=0) res[0][266]=a144;
  a059=(a101*a059);
  a056=(a115*a056);
  a059=(a059-a056);
  a046=(a113*a046);
  a059=(a059+a046);
  a059=(a059/a104);
  if (res[0]!=0) res[0][267]=a059;
  if (res[0]!=0) res[0][268]=a000;
  if (res[0]!=0) res[0][269]=a000;
  a052=(a030-a052);
  a059=arg[1]? arg[1][2] : 0;
  a059=(a110*a059);
  a052=(a052+a059);
  a059=(a052<=a000);
  a046=(a000<=a052);
  a046=(a046+a059);
  a059=(a059/a046);
  a059=(a059/a011);
  a046=(a000<=a052);
  a052=(a052<=a000);
  a052=(a052+a046);
  a046=(a046/a052);
  a046=(a046/a010);
  a059=(a059+a046);
  a059=(-a059);
  if (res[0]!=0) res[0][270]=a059;
  if (res[0]!=0) res[0][271]=a000;
  if (res[0]!=0) res[0][272]=a000;
  if (res[0]!=0) res[0][273]=a000;
  if (res[0]!=0) res[0][274]=a000;
  a059=casadi_sign(a065);
  a013=(a013*a059);
  a013=(a065*a013);
  a013=(a013+a067);
  a073=(a073*a013);
  a072=(a072*a037);
  a073=(a073-a072);
  a009=(a009*a073);
  a072=(a146*a091);
  a023=(a023*a072);
  a009=(a009-a023);
  a138=(a138*a091);
  a084=(a084*a138);
  a009=(a009-a084);
  a009=(a009/a087);
  if (res[0]!=0) res[0][275]=a009;
  a024=(a024*a138);
  a017=(a017*a073);
  a024=(a024-a017);
  a083=(a083*a072);
  a024=(a024-a083);
  a024=(a024/a087);
  if (res[0]!=0) res[0][276]=a024;
  a025=(a025*a073);
  a014=(a014*a138);
  a025=(a025+a014);
  a085=(a085*a072);
  a025=(a025+a085);
  a025=(a025/a087);
  a025=(-a025);
  if (res[0]!=0) res[0][277]=a025;
  if (res[0]!=0) res[0][278]=a000;
  if (res[0]!=0) res[0][279]=a000;
  if (res[0]!=0) res[0][280]=a000;
  if (res[0]!=0) res[0][281]=a000;
  a059=(a032*a059);
  a059=(a065*a059);
  a066=(a066*a032);
  a059=(a059+a066);
  a066=(a069*a138);
  a059=(a059-a066);
  a146=(a146*a091);
  a146=(a071*a146);
  a059=(a059+a146);
  a146=(a101*a059);
  a069=(a069*a073);
  a072=(a097*a072);
  a069=(a069+a072);
  a069=(a069+a005);
  a005=(a111*a069);
  a146=(a146-a005);
  a071=(a071*a073);
  a097=(a097*a138);
  a071=(a071+a097);
  a071=(a071+a027);
  a099=(a099*a071);
  a146=(a146+a099);
  a146=(a146/a104);
  if (res[0]!=0) res[0][282]=a146;
  a111=(a111*a071);
  a146=(a115*a059);
  a111=(a111+a146);
  a075=(a075*a069);
  a111=(a111-a075);
  a111=(a111/a104);
  if (res[0]!=0) res[0][283]=a111;
  a101=(a101*a071);
  a115=(a115*a069);
  a101=(a101-a115);
  a113=(a113*a059);
  a101=(a101+a113);
  a101=(a101/a104);
  if (res[0]!=0) res[0][284]=a101;
  if (res[0]!=0) res[0][285]=a000;
  if (res[0]!=0) res[0][286]=a000;
  if (res[0]!=0) res[0][287]=a000;
  a030=(a030-a065);
  a065=arg[1]? arg[1][3] : 0;
  a110=(a110*a065);
  a030=(a030+a110);
  a110=(a030<=a000);
  a065=(a000<=a030);
  a065=(a065+a110);
  a110=(a110/a065);
  a110=(a110/a011);
  a011=(a000<=a030);
  a030=(a030<=a000);
  a030=(a030+a011);
  a011=(a011/a030);
  a011=(a011/a010);
  a110=(a110+a011);
  a110=(-a110);
  if (res[0]!=0) res[0][288]=a110;
  return 0;
}

int iris_gazebo_paper_kernel_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_jac_x_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_dx, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_dx;
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_jac_x_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_jac_x_release(int mem) {
}

void iris_gazebo_paper_kernel_jac_x_incref(void) {
}

void iris_gazebo_paper_kernel_jac_x_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_jac_x_n_in(void) { return 4;}

casadi_int iris_gazebo_paper_kernel_jac_x_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_jac_x_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_jac_x_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_jac_x_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dx";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_jac_x_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_jac_x_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_jac_x_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_jac_u:(x[17],u[4],d[3],p[36])->(df_du[17x4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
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
  a1=arg[3]? arg[3][26] : 0;
  a2=arg[0]? arg[0][13] : 0;
  a2=(a1-a2);
  a3=arg[3]? arg[3][25] : 0;
  a4=arg[1]? arg[1][0] : 0;
  a4=(a3*a4);
  a2=(a2+a4);
  a4=(a2<=a0);
  a5=(a0<=a2);
  a5=(a5+a4);
  a4=(a4/a5);
  a4=(a4*a3);
  a5=arg[3]? arg[3][28] : 0;
  a4=(a4/a5);
  a6=(a0<=a2);
  a2=(a2<=a0);
  a2=(a2+a6);
  a6=(a6/a2);
  a6=(a6*a3);
  a2=arg[3]? arg[3][27] : 0;
  a6=(a6/a2);
  a4=(a4+a6);
  if (res[0]!=0) res[0][13]=a4;
  if (res[0]!=0) res[0][14]=a0;
  if (res[0]!=0) res[0][15]=a0;
  if (res[0]!=0) res[0][16]=a0;
  if (res[0]!=0) res[0][17]=a0;
  if (res[0]!=0) res[0][18]=a0;
  if (res[0]!=0) res[0][19]=a0;
  if (res[0]!=0) res[0][20]=a0;
  if (res[0]!=0) res[0][21]=a0;
  if (res[0]!=0) res[0][22]=a0;
  if (res[0]!=0) res[0][23]=a0;
  if (res[0]!=0) res[0][24]=a0;
  if (res[0]!=0) res[0][25]=a0;
  if (res[0]!=0) res[0][26]=a0;
  if (res[0]!=0) res[0][27]=a0;
  if (res[0]!=0) res[0][28]=a0;
  if (res[0]!=0) res[0][29]=a0;
  if (res[0]!=0) res[0][30]=a0;
  a4=arg[0]? arg[0][14] : 0;
  a4=(a1-a4);
  a6=arg[1]? arg[1][1] : 0;
  a6=(a3*a6);
  a4=(a4+a6);
  a6=(a4<=a0);
  a7=(a0<=a4);
  a7=(a7+a6);
  a6=(a6/a7);
  a6=(a6*a3);
  a6=(a6/a5);
  a7=(a0<=a4);
  a4=(a4<=a0);
  a4=(a4+a7);
  a7=(a7/a4);
  a7=(a7*a3);
  a7=(a7/a2);
  a6=(a6+a7);
  if (res[0]!=0) res[0][31]=a6;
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
  if (res[0]!=0) res[0][47]=a0;
  if (res[0]!=0) res[0][48]=a0;
  a6=arg[0]? arg[0][15] : 0;
  a6=(a1-a6);
  a7=arg[1]? arg[1][2] : 0;
  a7=(a3*a7);
  a6=(a6+a7);
  a7=(a6<=a0);
  a4=(a0<=a6);
  a4=(a4+a7);
  a7=(a7/a4);
  a7=(a7*a3);
  a7=(a7/a5);
  a4=(a0<=a6);
  a6=(a6<=a0);
  a6=(a6+a4);
  a4=(a4/a6);
  a4=(a4*a3);
  a4=(a4/a2);
  a7=(a7+a4);
  if (res[0]!=0) res[0][49]=a7;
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
  a7=arg[0]? arg[0][16] : 0;
  a1=(a1-a7);
  a7=arg[1]? arg[1][3] : 0;
  a7=(a3*a7);
  a1=(a1+a7);
  a7=(a1<=a0);
  a4=(a0<=a1);
  a4=(a4+a7);
  a7=(a7/a4);
  a7=(a7*a3);
  a7=(a7/a5);
  a5=(a0<=a1);
  a1=(a1<=a0);
  a1=(a1+a5);
  a5=(a5/a1);
  a5=(a5*a3);
  a5=(a5/a2);
  a7=(a7+a5);
  if (res[0]!=0) res[0][67]=a7;
  return 0;
}

int iris_gazebo_paper_kernel_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_jac_u_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_du, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_du;
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_jac_u_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_jac_u_release(int mem) {
}

void iris_gazebo_paper_kernel_jac_u_incref(void) {
}

void iris_gazebo_paper_kernel_jac_u_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_jac_u_n_in(void) { return 4;}

casadi_int iris_gazebo_paper_kernel_jac_u_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_jac_u_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_jac_u_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_jac_u_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_du";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_jac_u_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_jac_u_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_jac_u_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_dynamics_jvp:(x[17],u[4],d[3],p[36],dx[17],du[4],dd[3])->(dxdot[17]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104;
  a000=arg[4]? arg[4][3] : 0;
  if (res[0]!=0) res[0][0]=a000;
  a001=arg[4]? arg[4][4] : 0;
  if (res[0]!=0) res[0][1]=a001;
  a002=arg[4]? arg[4][5] : 0;
  if (res[0]!=0) res[0][2]=a002;
  a003=arg[0]? arg[0][6] : 0;
  a004=(2.*a003);
  a005=arg[0]? arg[0][8] : 0;
  a006=(a004*a005);
  a007=arg[0]? arg[0][9] : 0;
  a008=(2.*a007);
  a009=arg[0]? arg[0][7] : 0;
  a010=(a008*a009);
  a010=(a006+a010);
  a011=0.;
  a012=1.;
  a013=(a004*a009);
  a014=-2.;
  a015=(a014*a005);
  a016=(a015*a007);
  a016=(a013+a016);
  a017=arg[0]? arg[0][4] : 0;
  a018=arg[2]? arg[2][1] : 0;
  a017=(a017-a018);
  a018=(a016*a017);
  a019=arg[0]? arg[0][3] : 0;
  a020=arg[2]? arg[2][0] : 0;
  a019=(a019-a020);
  a020=(a010*a019);
  a018=(a018-a020);
  a021=arg[0]? arg[0][5] : 0;
  a022=arg[2]? arg[2][2] : 0;
  a021=(a021-a022);
  a022=casadi_sq(a005);
  a022=(2.*a022);
  a023=-1.;
  a024=casadi_sq(a009);
  a024=(2.*a024);
  a023=(a023+a024);
  a024=(a022+a023);
  a025=(a021*a024);
  a018=(a018+a025);
  a025=arg[3]? arg[3][7] : 0;
  a026=arg[0]? arg[0][11] : 0;
  a027=(a025*a026);
  a028=(a018+a027);
  a029=arg[3]? arg[3][11] : 0;
  a030=arg[0]? arg[0][10] : 0;
  a031=(a029*a030);
  a028=(a028-a031);
  a032=casadi_fabs(a028);
  a033=arg[3]? arg[3][29] : 0;
  a032=(a032/a033);
  a032=(a012-a032);
  a034=casadi_fmax(a011,a032);
  a035=arg[3]? arg[3][22] : 0;
  a036=arg[0]? arg[0][13] : 0;
  a037=casadi_fabs(a036);
  a038=arg[4]? arg[4][13] : 0;
  a039=(a037*a038);
  a040=casadi_sign(a036);
  a040=(a040*a038);
  a040=(a036*a040);
  a039=(a039+a040);
  a040=(a035*a039);
  a040=(a034*a040);
  a037=(a036*a037);
  a037=(a037*a035);
  a041=(a011<=a032);
  a032=(a032<=a011);
  a032=(a032+a041);
  a041=(a041/a032);
  a028=casadi_sign(a028);
  a032=arg[4]? arg[4][6] : 0;
  a042=(2.*a032);
  a043=(a009*a042);
  a044=arg[4]? arg[4][7] : 0;
  a045=(a004*a044);
  a043=(a043+a045);
  a045=arg[4]? arg[4][8] : 0;
  a014=(a014*a045);
  a014=(a007*a014);
  a046=arg[4]? arg[4][9] : 0;
  a015=(a015*a046);
  a014=(a014+a015);
  a014=(a043+a014);
  a015=(a017*a014);
  a047=arg[6]? arg[6][1] : 0;
  a001=(a001-a047);
  a047=(a016*a001);
  a015=(a015+a047);
  a047=(a005*a042);
  a048=(a004*a045);
  a047=(a047+a048);
  a048=(2.*a046);
  a049=(a009*a048);
  a050=(a008*a044);
  a049=(a049+a050);
  a049=(a047+a049);
  a050=(a019*a049);
  a051=arg[6]? arg[6][0] : 0;
  a000=(a000-a051);
  a051=(a010*a000);
  a050=(a050+a051);
  a015=(a015-a050);
  a051=arg[6]? arg[6][2] : 0;
  a002=(a002-a051);
  a051=(a024*a002);
  a052=(2.*a005);
  a052=(a052*a045);
  a052=(2.*a052);
  a053=(2.*a009);
  a053=(a053*a044);
  a053=(2.*a053);
  a054=(a052+a053);
  a055=(a021*a054);
  a051=(a051+a055);
  a015=(a015+a051);
  a051=arg[4]? arg[4][11] : 0;
  a055=(a025*a051);
  a056=(a015+a055);
  a057=arg[4]? arg[4][10] : 0;
  a058=(a029*a057);
  a056=(a056-a058);
  a028=(a028*a056);
  a028=(a028/a033);
  a041=(a041*a028);
  a041=(a037*a041);
  a040=(a040-a041);
  a041=(a016*a017);
  a020=(a020-a041);
  a041=(a021*a024);
  a020=(a020-a041);
  a031=(a020+a031);
  a031=(a031-a027);
  a027=arg[3]? arg[3][32] : 0;
  a041=(a027*a038);
  a041=(a031*a041);
  a028=(a027*a036);
  a056=(a017*a014);
  a059=(a016*a001);
  a056=(a056+a059);
  a050=(a050-a056);
  a056=(a024*a002);
  a059=(a021*a054);
  a056=(a056+a059);
  a050=(a050-a056);
  a058=(a050+a058);
  a058=(a058-a055);
  a058=(a028*a058);
  a041=(a041+a058);
  a040=(a040-a041);
  a041=(a010*a040);
  a037=(a037*a034);
  a028=(a028*a031);
  a037=(a037-a028);
  a028=(a037*a049);
  a041=(a041+a028);
  a028=arg[3]? arg[3][8] : 0;
  a031=(a028*a026);
  a034=(a018+a031);
  a058=arg[3]? arg[3][12] : 0;
  a055=(a058*a030);
  a034=(a034-a055);
  a056=casadi_fabs(a034);
  a056=(a056/a033);
  a056=(a012-a056);
  a059=casadi_fmax(a011,a056);
  a060=arg[0]? arg[0][14] : 0;
  a061=casadi_fabs(a060);
  a062=arg[4]? arg[4][14] : 0;
  a063=(a061*a062);
  a064=casadi_sign(a060);
  a064=(a064*a062);
  a064=(a060*a064);
  a063=(a063+a064);
  a064=(a035*a063);
  a064=(a059*a064);
  a061=(a060*a061);
  a061=(a061*a035);
  a065=(a011<=a056);
  a056=(a056<=a011);
  a056=(a056+a065);
  a065=(a065/a056);
  a034=casadi_sign(a034);
  a056=(a028*a051);
  a066=(a015+a056);
  a067=(a058*a057);
  a066=(a066-a067);
  a034=(a034*a066);
  a034=(a034/a033);
  a065=(a065*a034);
  a065=(a061*a065);
  a064=(a064-a065);
  a055=(a020+a055);
  a055=(a055-a031);
  a031=(a027*a062);
  a031=(a055*a031);
  a065=(a027*a060);
  a067=(a050+a067);
  a067=(a067-a056);
  a067=(a065*a067);
  a031=(a031+a067);
  a064=(a064-a031);
  a031=(a010*a064);
  a061=(a061*a059);
  a065=(a065*a055);
  a061=(a061-a065);
  a065=(a061*a049);
  a031=(a031+a065);
  a041=(a041+a031);
  a031=arg[3]? arg[3][9] : 0;
  a065=(a031*a026);
  a055=(a018+a065);
  a059=arg[3]? arg[3][13] : 0;
  a067=(a059*a030);
  a055=(a055-a067);
  a056=casadi_fabs(a055);
  a056=(a056/a033);
  a056=(a012-a056);
  a034=casadi_fmax(a011,a056);
  a066=arg[0]? arg[0][15] : 0;
  a068=casadi_sign(a066);
  a069=arg[4]? arg[4][15] : 0;
  a068=(a068*a069);
  a070=(a035*a068);
  a070=(a066*a070);
  a071=casadi_fabs(a066);
  a072=(a071*a035);
  a073=(a072*a069);
  a070=(a070+a073);
  a070=(a034*a070);
  a072=(a072*a066);
  a073=(a011<=a056);
  a056=(a056<=a011);
  a056=(a056+a073);
  a073=(a073/a056);
  a055=casadi_sign(a055);
  a056=(a031*a051);
  a074=(a015+a056);
  a075=(a059*a057);
  a074=(a074-a075);
  a055=(a055*a074);
  a055=(a055/a033);
  a073=(a073*a055);
  a073=(a072*a073);
  a070=(a070-a073);
  a067=(a020+a067);
  a067=(a067-a065);
  a065=(a027*a069);
  a065=(a067*a065);
  a073=(a027*a066);
  a075=(a050+a075);
  a075=(a075-a056);
  a075=(a073*a075);
  a065=(a065+a075);
  a070=(a070-a065);
  a065=(a010*a070);
  a072=(a072*a034);
  a073=(a073*a067);
  a072=(a072-a073);
  a073=(a072*a049);
  a065=(a065+a073);
  a041=(a041+a065);
  a065=arg[3]? arg[3][10] : 0;
  a073=(a065*a026);
  a018=(a018+a073);
  a067=arg[3]? arg[3][14] : 0;
  a034=(a067*a030);
  a018=(a018-a034);
  a075=casadi_fabs(a018);
  a075=(a075/a033);
  a075=(a012-a075);
  a056=casadi_fmax(a011,a075);
  a055=arg[0]? arg[0][16] : 0;
  a074=casadi_sign(a055);
  a076=arg[4]? arg[4][16] : 0;
  a074=(a074*a076);
  a077=(a035*a074);
  a077=(a055*a077);
  a078=casadi_fabs(a055);
  a035=(a078*a035);
  a079=(a035*a076);
  a077=(a077+a079);
  a077=(a056*a077);
  a035=(a035*a055);
  a079=(a011<=a075);
  a075=(a075<=a011);
  a075=(a075+a079);
  a079=(a079/a075);
  a018=casadi_sign(a018);
  a075=(a065*a051);
  a015=(a015+a075);
  a080=(a067*a057);
  a015=(a015-a080);
  a018=(a018*a015);
  a018=(a018/a033);
  a079=(a079*a018);
  a079=(a035*a079);
  a077=(a077-a079);
  a034=(a020+a034);
  a034=(a034-a073);
  a073=(a027*a076);
  a073=(a034*a073);
  a027=(a027*a055);
  a080=(a050+a080);
  a080=(a080-a075);
  a080=(a027*a080);
  a073=(a073+a080);
  a077=(a077-a073);
  a073=(a010*a077);
  a035=(a035*a056);
  a027=(a027*a034);
  a035=(a035-a027);
  a027=(a035*a049);
  a073=(a073+a027);
  a041=(a041+a073);
  a012=(a012-a022);
  a022=casadi_sq(a007);
  a022=(2.*a022);
  a012=(a012-a022);
  a073=arg[3]? arg[3][33] : 0;
  a027=1.0000000000000001e-18;
  a034=casadi_sq(a020);
  a027=(a027+a034);
  a034=(a008*a005);
  a013=(a013+a034);
  a034=(a021*a013);
  a056=(2.*a009);
  a080=(a056*a005);
  a075=(a004*a007);
  a079=(a080-a075);
  a018=(a079*a019);
  a034=(a034+a018);
  a023=(a023+a022);
  a022=(a023*a017);
  a034=(a034-a022);
  a022=casadi_sq(a034);
  a027=(a027+a022);
  a022=(2.*a009);
  a018=(a022*a007);
  a018=(a018-a006);
  a006=(a021*a018);
  a033=(a012*a019);
  a006=(a006+a033);
  a075=(a075+a080);
  a080=(a075*a017);
  a006=(a006+a080);
  a080=casadi_sq(a006);
  a027=(a027+a080);
  a027=sqrt(a027);
  a080=(a018*a002);
  a033=(2.*a044);
  a033=(a007*a033);
  a022=(a022*a046);
  a033=(a033+a022);
  a033=(a033-a047);
  a047=(a021*a033);
  a080=(a080+a047);
  a047=(a012*a000);
  a022=(2.*a007);
  a022=(a022*a046);
  a022=(2.*a022);
  a052=(a052+a022);
  a015=(a019*a052);
  a047=(a047-a015);
  a080=(a080+a047);
  a042=(a007*a042);
  a004=(a004*a046);
  a042=(a042+a004);
  a004=(2.*a044);
  a004=(a005*a004);
  a056=(a056*a045);
  a004=(a004+a056);
  a056=(a042+a004);
  a047=(a017*a056);
  a015=(a075*a001);
  a047=(a047+a015);
  a080=(a080+a047);
  a047=(a027*a080);
  a015=(2.*a020);
  a015=(a015*a050);
  a081=(2.*a034);
  a002=(a013*a002);
  a048=(a005*a048);
  a008=(a008*a045);
  a048=(a048+a008);
  a043=(a043+a048);
  a021=(a021*a043);
  a002=(a002+a021);
  a004=(a004-a042);
  a019=(a019*a004);
  a000=(a079*a000);
  a019=(a019+a000);
  a002=(a002+a019);
  a053=(a053+a022);
  a017=(a017*a053);
  a001=(a023*a001);
  a017=(a017+a001);
  a002=(a002-a017);
  a081=(a081*a002);
  a015=(a015+a081);
  a081=(2.*a006);
  a081=(a081*a080);
  a015=(a015+a081);
  a081=(2.*a027);
  a015=(a015/a081);
  a081=(a006*a015);
  a047=(a047+a081);
  a047=(a073*a047);
  a081=(a012*a047);
  a017=(a006*a027);
  a017=(a017*a073);
  a073=(a017*a052);
  a081=(a081-a073);
  a041=(a041-a081);
  a081=arg[3]? arg[3][15] : 0;
  a073=(a081*a026);
  a073=(a006+a073);
  a001=arg[0]? arg[0][12] : 0;
  a022=(a029*a001);
  a073=(a073-a022);
  a022=arg[3]? arg[3][31] : 0;
  a019=(a022*a038);
  a000=(a073*a019);
  a042=(a022*a036);
  a021=(a081*a051);
  a021=(a080+a021);
  a048=arg[4]? arg[4][12] : 0;
  a008=(a029*a048);
  a021=(a021-a008);
  a008=(a042*a021);
  a000=(a000+a008);
  a008=(a012*a000);
  a082=(a042*a073);
  a083=(a082*a052);
  a008=(a008-a083);
  a041=(a041-a008);
  a008=arg[3]? arg[3][16] : 0;
  a083=(a008*a026);
  a083=(a006+a083);
  a084=(a058*a001);
  a083=(a083-a084);
  a084=(a022*a062);
  a085=(a083*a084);
  a086=(a022*a060);
  a087=(a008*a051);
  a087=(a080+a087);
  a088=(a058*a048);
  a087=(a087-a088);
  a088=(a086*a087);
  a085=(a085+a088);
  a088=(a012*a085);
  a089=(a086*a083);
  a090=(a089*a052);
  a088=(a088-a090);
  a041=(a041-a088);
  a088=arg[3]? arg[3][17] : 0;
  a090=(a088*a026);
  a090=(a006+a090);
  a091=(a059*a001);
  a090=(a090-a091);
  a091=(a022*a069);
  a092=(a090*a091);
  a093=(a022*a066);
  a094=(a088*a051);
  a094=(a080+a094);
  a095=(a059*a048);
  a094=(a094-a095);
  a095=(a093*a094);
  a092=(a092+a095);
  a095=(a012*a092);
  a096=(a093*a090);
  a097=(a096*a052);
  a095=(a095-a097);
  a041=(a041-a095);
  a095=arg[3]? arg[3][18] : 0;
  a097=(a095*a026);
  a006=(a006+a097);
  a097=(a067*a001);
  a006=(a006-a097);
  a097=(a022*a076);
  a098=(a006*a097);
  a099=(a022*a055);
  a100=(a095*a051);
  a080=(a080+a100);
  a100=(a067*a048);
  a080=(a080-a100);
  a100=(a099*a080);
  a098=(a098+a100);
  a012=(a012*a098);
  a100=(a099*a006);
  a052=(a100*a052);
  a012=(a012-a052);
  a041=(a041-a012);
  a012=(a034*a027);
  a052=arg[3]? arg[3][34] : 0;
  a012=(a012*a052);
  a101=(a012*a004);
  a102=(a027*a002);
  a103=(a034*a015);
  a102=(a102+a103);
  a052=(a052*a102);
  a102=(a079*a052);
  a101=(a101+a102);
  a041=(a041-a101);
  a101=(a025*a001);
  a101=(a034+a101);
  a102=(a081*a030);
  a101=(a101-a102);
  a102=(a042*a101);
  a103=(a102*a004);
  a101=(a101*a019);
  a019=(a025*a048);
  a019=(a002+a019);
  a104=(a081*a057);
  a019=(a019-a104);
  a042=(a042*a019);
  a101=(a101+a042);
  a042=(a079*a101);
  a103=(a103+a042);
  a041=(a041-a103);
  a103=(a028*a001);
  a103=(a034+a103);
  a042=(a008*a030);
  a103=(a103-a042);
  a042=(a086*a103);
  a019=(a042*a004);
  a103=(a103*a084);
  a084=(a028*a048);
  a084=(a002+a084);
  a104=(a008*a057);
  a084=(a084-a104);
  a086=(a086*a084);
  a103=(a103+a086);
  a086=(a079*a103);
  a019=(a019+a086);
  a041=(a041-a019);
  a019=(a031*a001);
  a019=(a034+a019);
  a086=(a088*a030);
  a019=(a019-a086);
  a086=(a093*a019);
  a084=(a086*a004);
  a019=(a019*a091);
  a091=(a031*a048);
  a091=(a002+a091);
  a104=(a088*a057);
  a091=(a091-a104);
  a093=(a093*a091);
  a019=(a019+a093);
  a093=(a079*a019);
  a084=(a084+a093);
  a041=(a041-a084);
  a084=(a065*a001);
  a034=(a034+a084);
  a084=(a095*a030);
  a034=(a034-a084);
  a084=(a099*a034);
  a004=(a084*a004);
  a034=(a034*a097);
  a097=(a065*a048);
  a002=(a002+a097);
  a097=(a095*a057);
  a002=(a002-a097);
  a099=(a099*a002);
  a034=(a034+a099);
  a079=(a079*a034);
  a004=(a004+a079);
  a041=(a041-a004);
  a004=(a020*a027);
  a079=arg[3]? arg[3][35] : 0;
  a004=(a004*a079);
  a049=(a004*a049);
  a027=(a027*a050);
  a020=(a020*a015);
  a027=(a027+a020);
  a079=(a079*a027);
  a010=(a010*a079);
  a049=(a049+a010);
  a041=(a041-a049);
  a049=arg[3]? arg[3][0] : 0;
  a041=(a041/a049);
  if (res[0]!=0) res[0][3]=a041;
  a041=(a004*a014);
  a010=(a016*a079);
  a041=(a041+a010);
  a010=(a037*a014);
  a027=(a016*a040);
  a010=(a010+a027);
  a027=(a061*a014);
  a020=(a016*a064);
  a027=(a027+a020);
  a010=(a010+a027);
  a027=(a072*a014);
  a020=(a016*a070);
  a027=(a027+a020);
  a010=(a010+a027);
  a014=(a035*a014);
  a016=(a016*a077);
  a014=(a014+a016);
  a010=(a010+a014);
  a041=(a041-a010);
  a010=(a012*a053);
  a014=(a023*a052);
  a010=(a010+a014);
  a041=(a041+a010);
  a010=(a102*a053);
  a014=(a023*a101);
  a010=(a010+a014);
  a041=(a041+a010);
  a010=(a042*a053);
  a014=(a023*a103);
  a010=(a010+a014);
  a041=(a041+a010);
  a010=(a086*a053);
  a014=(a023*a019);
  a010=(a010+a014);
  a041=(a041+a010);
  a053=(a084*a053);
  a023=(a023*a034);
  a053=(a053+a023);
  a041=(a041+a053);
  a053=(a017*a056);
  a023=(a075*a047);
  a053=(a053+a023);
  a041=(a041-a053);
  a053=(a082*a056);
  a023=(a075*a000);
  a053=(a053+a023);
  a041=(a041-a053);
  a053=(a089*a056);
  a023=(a075*a085);
  a053=(a053+a023);
  a041=(a041-a053);
  a053=(a096*a056);
  a023=(a075*a092);
  a053=(a053+a023);
  a041=(a041-a053);
  a056=(a100*a056);
  a075=(a075*a098);
  a056=(a056+a075);
  a041=(a041-a056);
  a041=(a041/a049);
  if (res[0]!=0) res[0][4]=a041;
  a004=(a004*a054);
  a079=(a024*a079);
  a004=(a004+a079);
  a037=(a037*a054);
  a079=(a024*a040);
  a037=(a037+a079);
  a061=(a061*a054);
  a079=(a024*a064);
  a061=(a061+a079);
  a037=(a037+a061);
  a072=(a072*a054);
  a061=(a024*a070);
  a072=(a072+a061);
  a037=(a037+a072);
  a035=(a035*a054);
  a024=(a024*a077);
  a035=(a035+a024);
  a037=(a037+a035);
  a004=(a004-a037);
  a012=(a012*a043);
  a052=(a013*a052);
  a012=(a012+a052);
  a004=(a004-a012);
  a102=(a102*a043);
  a012=(a013*a101);
  a102=(a102+a012);
  a004=(a004-a102);
  a042=(a042*a043);
  a102=(a013*a103);
  a042=(a042+a102);
  a004=(a004-a042);
  a086=(a086*a043);
  a042=(a013*a019);
  a086=(a086+a042);
  a004=(a004-a086);
  a084=(a084*a043);
  a013=(a013*a034);
  a084=(a084+a013);
  a004=(a004-a084);
  a017=(a017*a033);
  a047=(a018*a047);
  a017=(a017+a047);
  a004=(a004-a017);
  a082=(a082*a033);
  a017=(a018*a000);
  a082=(a082+a017);
  a004=(a004-a082);
  a089=(a089*a033);
  a082=(a018*a085);
  a089=(a089+a082);
  a004=(a004-a089);
  a096=(a096*a033);
  a089=(a018*a092);
  a096=(a096+a089);
  a004=(a004-a096);
  a100=(a100*a033);
  a018=(a018*a098);
  a100=(a100+a018);
  a004=(a004-a100);
  a004=(a004/a049);
  if (res[0]!=0) res[0][5]=a004;
  a004=5.0000000000000000e-01;
  a049=(a004*a057);
  a100=(a009*a049);
  a018=(a004*a030);
  a033=(a018*a044);
  a100=(a100+a033);
  a033=(a004*a045);
  a096=(a026*a033);
  a089=(a004*a005);
  a082=(a089*a051);
  a096=(a096+a082);
  a100=(a100+a096);
  a096=(a004*a046);
  a082=(a001*a096);
  a017=(a004*a007);
  a047=(a017*a048);
  a082=(a082+a047);
  a100=(a100+a082);
  a100=(-a100);
  if (res[0]!=0) res[0][6]=a100;
  a100=(a003*a049);
  a082=(a018*a032);
  a100=(a100+a082);
  a033=(a001*a033);
  a089=(a089*a048);
  a033=(a033+a089);
  a100=(a100+a033);
  a096=(a026*a096);
  a017=(a017*a051);
  a096=(a096+a017);
  a100=(a100-a096);
  if (res[0]!=0) res[0][7]=a100;
  a007=(a007*a049);
  a046=(a018*a046);
  a007=(a007+a046);
  a032=(a004*a032);
  a046=(a026*a032);
  a003=(a004*a003);
  a100=(a003*a051);
  a046=(a046+a100);
  a007=(a007+a046);
  a044=(a004*a044);
  a046=(a001*a044);
  a004=(a004*a009);
  a009=(a004*a048);
  a046=(a046+a009);
  a007=(a007-a046);
  if (res[0]!=0) res[0][8]=a007;
  a032=(a001*a032);
  a003=(a003*a048);
  a032=(a032+a003);
  a044=(a026*a044);
  a004=(a004*a051);
  a044=(a044+a004);
  a032=(a032+a044);
  a005=(a005*a049);
  a018=(a018*a045);
  a005=(a005+a018);
  a032=(a032-a005);
  if (res[0]!=0) res[0][9]=a032;
  a032=arg[3]? arg[3][4] : 0;
  a005=arg[3]? arg[3][6] : 0;
  a018=(a032*a005);
  a045=arg[3]? arg[3][5] : 0;
  a049=arg[3]? arg[3][2] : 0;
  a044=(a045*a049);
  a018=(a018-a044);
  a044=arg[3]? arg[3][1] : 0;
  a004=(a044*a057);
  a003=(a032*a051);
  a004=(a004+a003);
  a003=(a045*a048);
  a004=(a004+a003);
  a003=(a026*a004);
  a007=(a044*a030);
  a046=(a032*a026);
  a007=(a007+a046);
  a046=(a045*a001);
  a007=(a007+a046);
  a046=(a007*a051);
  a003=(a003+a046);
  a046=arg[3]? arg[3][23] : 0;
  a039=(a046*a039);
  a003=(a003-a039);
  a063=(a046*a063);
  a003=(a003-a063);
  a063=(a025*a101);
  a003=(a003-a063);
  a063=(a028*a103);
  a003=(a003-a063);
  a063=(a031*a019);
  a003=(a003-a063);
  a063=(a065*a034);
  a003=(a003-a063);
  a063=(a032*a057);
  a039=(a049*a051);
  a063=(a063+a039);
  a039=(a005*a048);
  a063=(a063+a039);
  a039=(a030*a063);
  a009=(a032*a030);
  a100=(a049*a026);
  a009=(a009+a100);
  a100=(a005*a001);
  a009=(a009+a100);
  a100=(a009*a057);
  a039=(a039+a100);
  a003=(a003-a039);
  a068=(a046*a068);
  a068=(a066*a068);
  a071=(a071*a046);
  a071=(a071*a069);
  a068=(a068+a071);
  a003=(a003+a068);
  a074=(a046*a074);
  a074=(a055*a074);
  a078=(a078*a046);
  a078=(a078*a076);
  a074=(a074+a078);
  a003=(a003+a074);
  a021=(a022*a021);
  a021=(a036*a021);
  a073=(a073*a022);
  a073=(a073*a038);
  a021=(a021+a073);
  a021=(a029*a021);
  a003=(a003+a021);
  a087=(a022*a087);
  a087=(a060*a087);
  a083=(a083*a022);
  a083=(a083*a062);
  a087=(a087+a083);
  a087=(a058*a087);
  a003=(a003+a087);
  a094=(a022*a094);
  a094=(a066*a094);
  a090=(a090*a022);
  a090=(a090*a069);
  a094=(a094+a090);
  a094=(a059*a094);
  a003=(a003+a094);
  a080=(a022*a080);
  a080=(a055*a080);
  a006=(a006*a022);
  a006=(a006*a076);
  a080=(a080+a006);
  a080=(a067*a080);
  a003=(a003+a080);
  a080=(a018*a003);
  a006=(a045*a005);
  a022=arg[3]? arg[3][3] : 0;
  a094=(a032*a022);
  a006=(a006-a094);
  a094=(a045*a057);
  a090=(a005*a051);
  a094=(a094+a090);
  a090=(a022*a048);
  a094=(a094+a090);
  a090=(a030*a094);
  a087=(a045*a030);
  a083=(a005*a026);
  a087=(a087+a083);
  a083=(a022*a001);
  a087=(a087+a083);
  a083=(a087*a057);
  a090=(a090+a083);
  a025=(a025*a040);
  a090=(a090-a025);
  a028=(a028*a064);
  a090=(a090-a028);
  a031=(a031*a070);
  a090=(a090-a031);
  a065=(a065*a077);
  a090=(a090-a065);
  a000=(a081*a000);
  a090=(a090-a000);
  a085=(a008*a085);
  a090=(a090-a085);
  a092=(a088*a092);
  a090=(a090-a092);
  a098=(a095*a098);
  a090=(a090-a098);
  a004=(a001*a004);
  a007=(a007*a048);
  a004=(a004+a007);
  a090=(a090-a004);
  a004=arg[3]? arg[3][24] : 0;
  a007=(a004*a057);
  a098=(a066*a007);
  a092=(a004*a030);
  a085=(a092*a069);
  a098=(a098+a085);
  a090=(a090-a098);
  a007=(a055*a007);
  a092=(a092*a076);
  a007=(a007+a092);
  a090=(a090-a007);
  a007=(a004*a038);
  a007=(a030*a007);
  a092=(a004*a036);
  a092=(a092*a057);
  a007=(a007+a092);
  a090=(a090+a007);
  a007=(a004*a062);
  a030=(a030*a007);
  a007=(a004*a060);
  a007=(a007*a057);
  a030=(a030+a007);
  a090=(a090+a030);
  a030=(a006*a090);
  a080=(a080+a030);
  a030=(a049*a022);
  a007=casadi_sq(a005);
  a030=(a030-a007);
  a029=(a029*a040);
  a058=(a058*a064);
  a029=(a029+a058);
  a059=(a059*a070);
  a029=(a029+a059);
  a067=(a067*a077);
  a029=(a029+a067);
  a081=(a081*a101);
  a029=(a029+a081);
  a008=(a008*a103);
  a029=(a029+a008);
  a088=(a088*a019);
  a029=(a029+a088);
  a095=(a095*a034);
  a029=(a029+a095);
  a001=(a001*a063);
  a009=(a009*a048);
  a001=(a001+a009);
  a029=(a029+a001);
  a001=(a004*a051);
  a009=(a066*a001);
  a004=(a004*a026);
  a048=(a004*a069);
  a009=(a009+a048);
  a029=(a029+a009);
  a009=(a055*a001);
  a048=(a004*a076);
  a009=(a009+a048);
  a029=(a029+a009);
  a026=(a026*a094);
  a087=(a087*a051);
  a026=(a026+a087);
  a029=(a029-a026);
  a026=(a036*a001);
  a087=(a004*a038);
  a026=(a026+a087);
  a029=(a029-a026);
  a001=(a060*a001);
  a004=(a004*a062);
  a001=(a001+a004);
  a029=(a029-a001);
  a030=(a030*a029);
  a080=(a080+a030);
  a030=(a044*a049);
  a030=(a030*a022);
  a007=(a007*a044);
  a001=casadi_sq(a045);
  a004=(a001*a049);
  a007=(a007+a004);
  a004=casadi_sq(a032);
  a026=(a004*a022);
  a007=(a007+a026);
  a030=(a030-a007);
  a007=(2.*a032);
  a007=(a007*a045);
  a007=(a007*a005);
  a030=(a030+a007);
  a080=(a080/a030);
  if (res[0]!=0) res[0][10]=a080;
  a006=(a006*a029);
  a032=(a032*a045);
  a005=(a044*a005);
  a032=(a032-a005);
  a005=(a032*a003);
  a006=(a006+a005);
  a022=(a044*a022);
  a022=(a022-a001);
  a022=(a022*a090);
  a006=(a006+a022);
  a006=(a006/a030);
  if (res[0]!=0) res[0][11]=a006;
  a018=(a018*a029);
  a032=(a032*a090);
  a018=(a018+a032);
  a044=(a044*a049);
  a044=(a044-a004);
  a044=(a044*a003);
  a018=(a018+a044);
  a018=(a018/a030);
  if (res[0]!=0) res[0][12]=a018;
  a018=arg[3]? arg[3][26] : 0;
  a036=(a018-a036);
  a030=arg[3]? arg[3][25] : 0;
  a044=arg[1]? arg[1][0] : 0;
  a044=(a030*a044);
  a036=(a036+a044);
  a044=(a036<=a011);
  a003=(a011<=a036);
  a003=(a003+a044);
  a044=(a044/a003);
  a003=arg[5]? arg[5][0] : 0;
  a003=(a030*a003);
  a003=(a003-a038);
  a044=(a044*a003);
  a038=arg[3]? arg[3][28] : 0;
  a044=(a044/a038);
  a004=(a011<=a036);
  a036=(a036<=a011);
  a036=(a036+a004);
  a004=(a004/a036);
  a004=(a004*a003);
  a003=arg[3]? arg[3][27] : 0;
  a004=(a004/a003);
  a044=(a044+a004);
  if (res[0]!=0) res[0][13]=a044;
  a060=(a018-a060);
  a044=arg[1]? arg[1][1] : 0;
  a044=(a030*a044);
  a060=(a060+a044);
  a044=(a060<=a011);
  a004=(a011<=a060);
  a004=(a004+a044);
  a044=(a044/a004);
  a004=arg[5]? arg[5][1] : 0;
  a004=(a030*a004);
  a004=(a004-a062);
  a044=(a044*a004);
  a044=(a044/a038);
  a062=(a011<=a060);
  a060=(a060<=a011);
  a060=(a060+a062);
  a062=(a062/a060);
  a062=(a062*a004);
  a062=(a062/a003);
  a044=(a044+a062);
  if (res[0]!=0) res[0][14]=a044;
  a066=(a018-a066);
  a044=arg[1]? arg[1][2] : 0;
  a044=(a030*a044);
  a066=(a066+a044);
  a044=(a066<=a011);
  a062=(a011<=a066);
  a062=(a062+a044);
  a044=(a044/a062);
  a062=arg[5]? arg[5][2] : 0;
  a062=(a030*a062);
  a062=(a062-a069);
  a044=(a044*a062);
  a044=(a044/a038);
  a069=(a011<=a066);
  a066=(a066<=a011);
  a066=(a066+a069);
  a069=(a069/a066);
  a069=(a069*a062);
  a069=(a069/a003);
  a044=(a044+a069);
  if (res[0]!=0) res[0][15]=a044;
  a018=(a018-a055);
  a055=arg[1]? arg[1][3] : 0;
  a055=(a030*a055);
  a018=(a018+a055);
  a055=(a018<=a011);
  a044=(a011<=a018);
  a044=(a044+a055);
  a055=(a055/a044);
  a044=arg[5]? arg[5][3] : 0;
  a030=(a030*a044);
  a030=(a030-a076);
  a055=(a055*a030);
  a055=(a055/a038);
  a038=(a011<=a018);
  a018=(a018<=a011);
  a018=(a018+a038);
  a038=(a038/a018);
  a038=(a038*a030);
  a038=(a038/a003);
  a055=(a055+a038);
  if (res[0]!=0) res[0][16]=a055;
  return 0;
}

int iris_gazebo_paper_kernel_dynamics_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_dynamics_jvp_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, const casadi_real* dx, const casadi_real* du, const casadi_real* dd, casadi_real* dxdot, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int iris_gazebo_paper_kernel_dynamics_jvp_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_dynamics_jvp_release(int mem) {
}

void iris_gazebo_paper_kernel_dynamics_jvp_incref(void) {
}

void iris_gazebo_paper_kernel_dynamics_jvp_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_dynamics_jvp_n_in(void) { return 7;}

casadi_int iris_gazebo_paper_kernel_dynamics_jvp_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_dynamics_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_dynamics_jvp_name_in(casadi_int i) {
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

const char* iris_gazebo_paper_kernel_dynamics_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dxdot";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_dynamics_jvp_sparsity_in(casadi_int i) {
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

const casadi_int* iris_gazebo_paper_kernel_dynamics_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_dynamics_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_dynamics_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_attitude:(x[17])->(euler[3]) */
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

int iris_gazebo_paper_kernel_attitude(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_attitude_unrolled(const casadi_real* x, casadi_real* euler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = euler;
  return casadi_f5(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_attitude_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_attitude_release(int mem) {
}

void iris_gazebo_paper_kernel_attitude_incref(void) {
}

void iris_gazebo_paper_kernel_attitude_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_attitude_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_kernel_attitude_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_attitude_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_attitude_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_attitude_name_out(casadi_int i) {
  switch (i) {
    case 0: return "euler";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_attitude_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_attitude_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_attitude_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_attitude_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_attitude_jvp:(x[17],dx[17])->(deuler[3]) */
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

int iris_gazebo_paper_kernel_attitude_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_attitude_jvp_unrolled(const casadi_real* x, const casadi_real* dx, casadi_real* deuler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = dx;
  res[0] = deuler;
  return casadi_f6(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_attitude_jvp_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_attitude_jvp_release(int mem) {
}

void iris_gazebo_paper_kernel_attitude_jvp_incref(void) {
}

void iris_gazebo_paper_kernel_attitude_jvp_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_attitude_jvp_n_in(void) { return 2;}

casadi_int iris_gazebo_paper_kernel_attitude_jvp_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_attitude_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_attitude_jvp_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "dx";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_attitude_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "deuler";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_attitude_jvp_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_attitude_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_attitude_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_attitude_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_ground:(x[17])->(x_ground[17]) */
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
  return 0;
}

int iris_gazebo_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f7(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_ground_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_ground_release(int mem) {
}

void iris_gazebo_paper_kernel_ground_incref(void) {
}

void iris_gazebo_paper_kernel_ground_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_ground_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_kernel_ground_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_mixer:(p[36])->(A[4x4],B[4x4]) */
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

int iris_gazebo_paper_kernel_mixer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_mixer_unrolled(const casadi_real* p, casadi_real* A, casadi_real* B, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = p;
  res[0] = A;
  res[1] = B;
  return casadi_f8(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_mixer_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_mixer_release(int mem) {
}

void iris_gazebo_paper_kernel_mixer_incref(void) {
}

void iris_gazebo_paper_kernel_mixer_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_mixer_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_kernel_mixer_n_out(void) { return 2;}

casadi_real iris_gazebo_paper_kernel_mixer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_mixer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_mixer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "B";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_mixer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_mixer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s7;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_mixer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_mixer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_allocation:(wrench[4],p[36])->(F[4]) */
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

int iris_gazebo_paper_kernel_allocation(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_allocation_unrolled(const casadi_real* wrench, const casadi_real* p, casadi_real* F, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = wrench;
  arg[1] = p;
  res[0] = F;
  return casadi_f9(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_allocation_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_allocation_release(int mem) {
}

void iris_gazebo_paper_kernel_allocation_incref(void) {
}

void iris_gazebo_paper_kernel_allocation_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_allocation_n_in(void) { return 2;}

casadi_int iris_gazebo_paper_kernel_allocation_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_allocation_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_allocation_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrench";
    case 1: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_allocation_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_allocation_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_allocation_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_allocation_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_allocation_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_hover_trim:(z,p[36])->(x[17],u[4]) */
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
  a06=arg[1]? arg[1][30] : 0;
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
  a04=(a04+a11);
  a11=(a04*a15);
  a05=(a05+a11);
  a11=(a05*a16);
  a00=(a00-a11);
  a11=casadi_sq(a00);
  a23=(a05*a14);
  a22=(a22-a23);
  a23=casadi_sq(a22);
  a11=(a11+a23);
  a23=(a05*a18);
  a03=(a03-a23);
  a23=casadi_sq(a03);
  a11=(a11+a23);
  a23=(a05*a15);
  a04=(a04-a23);
  a23=casadi_sq(a04);
  a11=(a11+a23);
  a11=sqrt(a11);
  a00=(a00/a11);
  a23=(a12*a00);
  a14=(a19*a14);
  a09=(a09-a14);
  a22=(a22/a11);
  a14=(a09*a22);
  a23=(a23+a14);
  a18=(a19*a18);
  a20=(a20-a18);
  a03=(a03/a11);
  a18=(a20*a03);
  a23=(a23+a18);
  a15=(a19*a15);
  a10=(a10-a15);
  a04=(a04/a11);
  a15=(a10*a04);
  a23=(a23+a15);
  a15=(a23*a00);
  a12=(a12-a15);
  a15=casadi_sq(a12);
  a22=(a23*a22);
  a09=(a09-a22);
  a09=casadi_sq(a09);
  a15=(a15+a09);
  a03=(a23*a03);
  a20=(a20-a03);
  a20=casadi_sq(a20);
  a15=(a15+a20);
  a04=(a23*a04);
  a10=(a10-a04);
  a10=casadi_sq(a10);
  a15=(a15+a10);
  a15=sqrt(a15);
  a12=(a12/a15);
  a12=(a12*a06);
  a12=(a12/a15);
  a08=(a08*a12);
  a07=(a07-a08);
  a00=(a00*a06);
  a23=(a23*a12);
  a00=(a00-a23);
  a00=(a00/a11);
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
  a07=sqrt(a07);
  if (res[0]!=0) res[0][13]=a07;
  a16=sqrt(a16);
  if (res[0]!=0) res[0][14]=a16;
  a00=sqrt(a00);
  if (res[0]!=0) res[0][15]=a00;
  a12=sqrt(a12);
  if (res[0]!=0) res[0][16]=a12;
  a01=arg[1]? arg[1][26] : 0;
  a07=(a07-a01);
  a13=arg[1]? arg[1][25] : 0;
  a07=(a07/a13);
  if (res[1]!=0) res[1][0]=a07;
  a16=(a16-a01);
  a16=(a16/a13);
  if (res[1]!=0) res[1][1]=a16;
  a00=(a00-a01);
  a00=(a00/a13);
  if (res[1]!=0) res[1][2]=a00;
  a12=(a12-a01);
  a12=(a12/a13);
  if (res[1]!=0) res[1][3]=a12;
  return 0;
}

int iris_gazebo_paper_kernel_hover_trim(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_hover_trim_unrolled(const casadi_real* z, const casadi_real* p, casadi_real* x, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = z;
  arg[1] = p;
  res[0] = x;
  res[1] = u;
  return casadi_f10(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_hover_trim_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_hover_trim_release(int mem) {
}

void iris_gazebo_paper_kernel_hover_trim_incref(void) {
}

void iris_gazebo_paper_kernel_hover_trim_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_hover_trim_n_in(void) { return 2;}

casadi_int iris_gazebo_paper_kernel_hover_trim_n_out(void) { return 2;}

casadi_real iris_gazebo_paper_kernel_hover_trim_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_hover_trim_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_hover_trim_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_hover_trim_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_hover_trim_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_hover_trim_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_hover_trim_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_thrust_to_command:(F[4],p[36])->(u[4]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[0]? arg[0][0] : 0;
  a1=0.;
  a0=casadi_fmax(a0,a1);
  a0=sqrt(a0);
  a2=arg[1]? arg[1][22] : 0;
  a3=sqrt(a2);
  a0=(a0/a3);
  a3=arg[1]? arg[1][26] : 0;
  a0=(a0-a3);
  a4=arg[1]? arg[1][25] : 0;
  a0=(a0/a4);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[0]? arg[0][1] : 0;
  a0=casadi_fmax(a0,a1);
  a0=sqrt(a0);
  a5=sqrt(a2);
  a0=(a0/a5);
  a0=(a0-a3);
  a0=(a0/a4);
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[0]? arg[0][2] : 0;
  a0=casadi_fmax(a0,a1);
  a0=sqrt(a0);
  a5=sqrt(a2);
  a0=(a0/a5);
  a0=(a0-a3);
  a0=(a0/a4);
  if (res[0]!=0) res[0][2]=a0;
  a0=arg[0]? arg[0][3] : 0;
  a0=casadi_fmax(a0,a1);
  a0=sqrt(a0);
  a2=sqrt(a2);
  a0=(a0/a2);
  a0=(a0-a3);
  a0=(a0/a4);
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

int iris_gazebo_paper_kernel_thrust_to_command(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_thrust_to_command_unrolled(const casadi_real* F, const casadi_real* p, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = F;
  arg[1] = p;
  res[0] = u;
  return casadi_f11(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_thrust_to_command_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_thrust_to_command_release(int mem) {
}

void iris_gazebo_paper_kernel_thrust_to_command_incref(void) {
}

void iris_gazebo_paper_kernel_thrust_to_command_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_thrust_to_command_n_in(void) { return 2;}

casadi_int iris_gazebo_paper_kernel_thrust_to_command_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_thrust_to_command_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_thrust_to_command_name_in(casadi_int i) {
  switch (i) {
    case 0: return "F";
    case 1: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_thrust_to_command_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_thrust_to_command_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_thrust_to_command_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_thrust_to_command_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_thrust_to_command_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_actuators:(omega[4],u[4],air[12],height[4],air_c[3],p[36])->(force[12],drag[4],rate[4],body_force[3]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=arg[5]? arg[5][31] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=(a00*a01);
  a03=arg[2]? arg[2][0] : 0;
  a03=(a02*a03);
  a03=(-a03);
  if (res[0]!=0) res[0][0]=a03;
  a03=arg[2]? arg[2][1] : 0;
  a02=(a02*a03);
  a02=(-a02);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[5]? arg[5][22] : 0;
  a03=(a02*a01);
  a04=casadi_fabs(a01);
  a03=(a03*a04);
  a05=0.;
  a06=1.;
  a07=arg[2]? arg[2][2] : 0;
  a08=casadi_fabs(a07);
  a09=arg[5]? arg[5][29] : 0;
  a08=(a08/a09);
  a08=(a06-a08);
  a08=casadi_fmax(a05,a08);
  a03=(a03*a08);
  a08=arg[5]? arg[5][32] : 0;
  a07=(a07*a08);
  a07=(a07*a01);
  a03=(a03-a07);
  if (res[0]!=0) res[0][2]=a03;
  a03=arg[0]? arg[0][1] : 0;
  a07=(a00*a03);
  a10=arg[2]? arg[2][3] : 0;
  a10=(a07*a10);
  a10=(-a10);
  if (res[0]!=0) res[0][3]=a10;
  a10=arg[2]? arg[2][4] : 0;
  a07=(a07*a10);
  a07=(-a07);
  if (res[0]!=0) res[0][4]=a07;
  a07=(a02*a03);
  a10=casadi_fabs(a03);
  a07=(a07*a10);
  a11=arg[2]? arg[2][5] : 0;
  a12=casadi_fabs(a11);
  a12=(a12/a09);
  a12=(a06-a12);
  a12=casadi_fmax(a05,a12);
  a07=(a07*a12);
  a11=(a11*a08);
  a11=(a11*a03);
  a07=(a07-a11);
  if (res[0]!=0) res[0][5]=a07;
  a07=arg[0]? arg[0][2] : 0;
  a11=(a00*a07);
  a12=arg[2]? arg[2][6] : 0;
  a12=(a11*a12);
  a12=(-a12);
  if (res[0]!=0) res[0][6]=a12;
  a12=arg[2]? arg[2][7] : 0;
  a11=(a11*a12);
  a11=(-a11);
  if (res[0]!=0) res[0][7]=a11;
  a11=(a02*a07);
  a12=casadi_fabs(a07);
  a11=(a11*a12);
  a13=arg[2]? arg[2][8] : 0;
  a14=casadi_fabs(a13);
  a14=(a14/a09);
  a14=(a06-a14);
  a14=casadi_fmax(a05,a14);
  a11=(a11*a14);
  a13=(a13*a08);
  a13=(a13*a07);
  a11=(a11-a13);
  if (res[0]!=0) res[0][8]=a11;
  a11=arg[0]? arg[0][3] : 0;
  a00=(a00*a11);
  a13=arg[2]? arg[2][9] : 0;
  a13=(a00*a13);
  a13=(-a13);
  if (res[0]!=0) res[0][9]=a13;
  a13=arg[2]? arg[2][10] : 0;
  a00=(a00*a13);
  a00=(-a00);
  if (res[0]!=0) res[0][10]=a00;
  a02=(a02*a11);
  a00=casadi_fabs(a11);
  a02=(a02*a00);
  a13=arg[2]? arg[2][11] : 0;
  a14=casadi_fabs(a13);
  a14=(a14/a09);
  a06=(a06-a14);
  a06=casadi_fmax(a05,a06);
  a02=(a02*a06);
  a13=(a13*a08);
  a13=(a13*a11);
  a02=(a02-a13);
  if (res[0]!=0) res[0][11]=a02;
  a02=arg[5]? arg[5][23] : 0;
  a13=(a02*a01);
  a13=(a13*a04);
  if (res[1]!=0) res[1][0]=a13;
  a13=(a02*a03);
  a13=(a13*a10);
  if (res[1]!=0) res[1][1]=a13;
  a13=(a02*a07);
  a13=(a13*a12);
  if (res[1]!=0) res[1][2]=a13;
  a02=(a02*a11);
  a02=(a02*a00);
  if (res[1]!=0) res[1][3]=a02;
  a02=arg[5]? arg[5][26] : 0;
  a01=(a02-a01);
  a00=arg[5]? arg[5][25] : 0;
  a13=arg[1]? arg[1][0] : 0;
  a13=(a00*a13);
  a01=(a01+a13);
  a13=casadi_fmin(a05,a01);
  a12=arg[5]? arg[5][28] : 0;
  a13=(a13/a12);
  a01=casadi_fmax(a05,a01);
  a10=arg[5]? arg[5][27] : 0;
  a01=(a01/a10);
  a13=(a13+a01);
  if (res[2]!=0) res[2][0]=a13;
  a03=(a02-a03);
  a13=arg[1]? arg[1][1] : 0;
  a13=(a00*a13);
  a03=(a03+a13);
  a13=casadi_fmin(a05,a03);
  a13=(a13/a12);
  a03=casadi_fmax(a05,a03);
  a03=(a03/a10);
  a13=(a13+a03);
  if (res[2]!=0) res[2][1]=a13;
  a07=(a02-a07);
  a13=arg[1]? arg[1][2] : 0;
  a13=(a00*a13);
  a07=(a07+a13);
  a13=casadi_fmin(a05,a07);
  a13=(a13/a12);
  a07=casadi_fmax(a05,a07);
  a07=(a07/a10);
  a13=(a13+a07);
  if (res[2]!=0) res[2][2]=a13;
  a02=(a02-a11);
  a11=arg[1]? arg[1][3] : 0;
  a00=(a00*a11);
  a02=(a02+a00);
  a00=casadi_fmin(a05,a02);
  a00=(a00/a12);
  a05=casadi_fmax(a05,a02);
  a05=(a05/a10);
  a00=(a00+a05);
  if (res[2]!=0) res[2][3]=a00;
  a00=1.0000000000000001e-18;
  a05=arg[4]? arg[4][0] : 0;
  a10=casadi_sq(a05);
  a00=(a00+a10);
  a10=arg[4]? arg[4][1] : 0;
  a02=casadi_sq(a10);
  a00=(a00+a02);
  a02=arg[4]? arg[4][2] : 0;
  a12=casadi_sq(a02);
  a00=(a00+a12);
  a00=sqrt(a00);
  a05=(a00*a05);
  a12=arg[5]? arg[5][33] : 0;
  a05=(a05*a12);
  a05=(-a05);
  if (res[3]!=0) res[3][0]=a05;
  a10=(a00*a10);
  a05=arg[5]? arg[5][34] : 0;
  a10=(a10*a05);
  a10=(-a10);
  if (res[3]!=0) res[3][1]=a10;
  a00=(a00*a02);
  a02=arg[5]? arg[5][35] : 0;
  a00=(a00*a02);
  a00=(-a00);
  if (res[3]!=0) res[3][2]=a00;
  return 0;
}

int iris_gazebo_paper_kernel_actuators(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_actuators_unrolled(const casadi_real* omega, const casadi_real* u, const casadi_real* air, const casadi_real* height, const casadi_real* air_c, const casadi_real* p, casadi_real* force, casadi_real* drag, casadi_real* rate, casadi_real* body_force, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = omega;
  arg[1] = u;
  arg[2] = air;
  arg[3] = height;
  arg[4] = air_c;
  arg[5] = p;
  res[0] = force;
  res[1] = drag;
  res[2] = rate;
  res[3] = body_force;
  return casadi_f12(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_actuators_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_actuators_release(int mem) {
}

void iris_gazebo_paper_kernel_actuators_incref(void) {
}

void iris_gazebo_paper_kernel_actuators_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_actuators_n_in(void) { return 6;}

casadi_int iris_gazebo_paper_kernel_actuators_n_out(void) { return 4;}

casadi_real iris_gazebo_paper_kernel_actuators_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_actuators_name_in(casadi_int i) {
  switch (i) {
    case 0: return "omega";
    case 1: return "u";
    case 2: return "air";
    case 3: return "height";
    case 4: return "air_c";
    case 5: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_actuators_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force";
    case 1: return "drag";
    case 2: return "rate";
    case 3: return "body_force";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_actuators_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s9;
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_actuators_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_actuators_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_actuators_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_kernel_dynamics_setup:(i0[36])->(o0[13]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int iris_gazebo_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f13(arg, res, iw, w, mem);
}

int iris_gazebo_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_kernel_dynamics_setup_release(int mem) {
}

void iris_gazebo_paper_kernel_dynamics_setup_incref(void) {
}

void iris_gazebo_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int iris_gazebo_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    default: return 0;
  }
}

int iris_gazebo_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


