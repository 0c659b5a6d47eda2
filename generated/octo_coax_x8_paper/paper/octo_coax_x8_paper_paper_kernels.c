/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) octo_coax_x8_paper_paper_casadi_ ## ID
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
#define casadi_f6 CASADI_PREFIX(f6)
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

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

/* Configuration this file was compiled with */
void octo_coax_x8_paper_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int octo_coax_x8_paper_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int octo_coax_x8_paper_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {37, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {47, 1, 1};
static const casadi_int casadi_s4[3] = {16, 1, 1};
static const casadi_int casadi_s5[3] = {32, 1, 1};
static const casadi_int casadi_s6[3] = {8, 1, 1};
static const casadi_int casadi_s7[3] = {14, 1, 1};
static const casadi_int casadi_s8[3] = {3, 1, 1};
static const casadi_int casadi_s9[3] = {131, 1, 1};

/* octo_coax_x8_paper_paper_kernel_controller:(i0[37],i1,i2[4],i3[47],i4[16],i5,i6[32])->(o0[8],o1) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  casadi_real a96;
  a00=5.0000000000000000e-01;
  a01=arg[4]? arg[4][15] : 0;
  a01=(a00<a01);
  a02=arg[3]? arg[3][0] : 0;
  a03=arg[3]? arg[3][46] : 0;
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
  a10=8.;
  a11=arg[4]? arg[4][14] : 0;
  a12=(a10*a11);
  a02=casadi_fmin(a02,a12);
  a13=arg[6]? arg[6][0] : 0;
  a10=(a10*a13);
  a14=arg[3]? arg[3][15] : 0;
  a15=arg[3]? arg[3][35] : 0;
  a16=arg[6]? arg[6][1] : 0;
  a17=(a15*a16);
  a18=(a14*a17);
  a19=arg[3]? arg[3][16] : 0;
  a20=(a19*a17);
  a18=(a18-a20);
  a20=arg[3]? arg[3][17] : 0;
  a21=(a20*a17);
  a18=(a18-a21);
  a21=arg[3]? arg[3][18] : 0;
  a22=(a21*a17);
  a18=(a18+a22);
  a22=arg[3]? arg[3][19] : 0;
  a23=(a22*a17);
  a18=(a18+a23);
  a23=arg[3]? arg[3][20] : 0;
  a24=(a23*a17);
  a18=(a18-a24);
  a24=arg[3]? arg[3][21] : 0;
  a25=(a24*a17);
  a18=(a18-a25);
  a25=arg[3]? arg[3][22] : 0;
  a26=(a25*a17);
  a18=(a18+a26);
  a26=(a14+a19);
  a26=(a26+a20);
  a26=(a26+a21);
  a26=(a26+a22);
  a26=(a26+a23);
  a26=(a26+a24);
  a26=(a26+a25);
  a27=(a26*a13);
  a28=(a18*a27);
  a29=arg[3]? arg[3][8] : 0;
  a30=(a29*a17);
  a31=arg[3]? arg[3][7] : 0;
  a32=(a31*a17);
  a30=(a30-a32);
  a32=arg[3]? arg[3][9] : 0;
  a33=(a32*a17);
  a30=(a30+a33);
  a33=arg[3]? arg[3][10] : 0;
  a34=(a33*a17);
  a30=(a30-a34);
  a34=arg[3]? arg[3][11] : 0;
  a35=(a34*a17);
  a30=(a30-a35);
  a35=arg[3]? arg[3][12] : 0;
  a36=(a35*a17);
  a30=(a30+a36);
  a36=arg[3]? arg[3][13] : 0;
  a37=(a36*a17);
  a30=(a30+a37);
  a37=arg[3]? arg[3][14] : 0;
  a38=(a37*a17);
  a30=(a30-a38);
  a38=(a31+a29);
  a38=(a38+a32);
  a38=(a38+a33);
  a38=(a38+a34);
  a38=(a38+a35);
  a38=(a38+a36);
  a38=(a38+a37);
  a39=(a38*a13);
  a40=(a30*a39);
  a28=(a28-a40);
  a40=(a28*a10);
  a41=(a28*a27);
  a18=(a18-a41);
  a41=casadi_sq(a14);
  a42=casadi_sq(a19);
  a41=(a41+a42);
  a42=casadi_sq(a20);
  a41=(a41+a42);
  a42=casadi_sq(a21);
  a41=(a41+a42);
  a42=casadi_sq(a22);
  a41=(a41+a42);
  a42=casadi_sq(a23);
  a41=(a41+a42);
  a42=casadi_sq(a24);
  a41=(a41+a42);
  a42=casadi_sq(a25);
  a41=(a41+a42);
  a42=(a26*a10);
  a43=(a41*a27);
  a42=(a42+a43);
  a43=(a31*a14);
  a44=(a29*a19);
  a43=(a43+a44);
  a44=(a32*a20);
  a43=(a43+a44);
  a44=(a33*a21);
  a43=(a43+a44);
  a44=(a34*a22);
  a43=(a43+a44);
  a44=(a35*a23);
  a43=(a43+a44);
  a44=(a36*a24);
  a43=(a43+a44);
  a44=(a37*a25);
  a43=(a43+a44);
  a44=(a43*a39);
  a42=(a42+a44);
  a44=(a42*a27);
  a41=(a41-a44);
  a44=arg[6]? arg[6][2] : 0;
  a41=(a41*a44);
  a45=(a18*a41);
  a46=(a42*a10);
  a26=(a26-a46);
  a26=(a26*a44);
  a46=(a40*a26);
  a45=(a45-a46);
  a46=(a28*a39);
  a30=(a30+a46);
  a46=(a42*a39);
  a46=(a46-a43);
  a46=(a46*a44);
  a43=(a30*a46);
  a45=(a45+a43);
  a43=3.;
  a47=casadi_sq(a17);
  a43=(a43*a47);
  a43=(a43+a47);
  a43=(a43+a47);
  a43=(a43+a47);
  a43=(a43+a47);
  a43=(a43+a47);
  a47=(a17*a14);
  a48=(a17*a19);
  a47=(a47-a48);
  a48=(a17*a20);
  a47=(a47-a48);
  a48=(a17*a21);
  a47=(a47+a48);
  a48=(a17*a22);
  a47=(a47+a48);
  a48=(a17*a23);
  a47=(a47-a48);
  a48=(a17*a24);
  a47=(a47-a48);
  a48=(a17*a25);
  a47=(a47+a48);
  a47=(a47*a44);
  a48=(a43*a47);
  a45=(a45+a48);
  a48=(a45*a26);
  a40=(a40+a48);
  a48=(a45*a41);
  a18=(a18-a48);
  a48=(a38*a10);
  a49=(a14*a31);
  a50=(a19*a29);
  a49=(a49+a50);
  a50=(a20*a32);
  a49=(a49+a50);
  a50=(a21*a33);
  a49=(a49+a50);
  a50=(a22*a34);
  a49=(a49+a50);
  a50=(a23*a35);
  a49=(a49+a50);
  a50=(a24*a36);
  a49=(a49+a50);
  a50=(a25*a37);
  a49=(a49+a50);
  a50=(a49*a27);
  a48=(a48+a50);
  a50=casadi_sq(a31);
  a51=casadi_sq(a29);
  a50=(a50+a51);
  a51=casadi_sq(a32);
  a50=(a50+a51);
  a51=casadi_sq(a33);
  a50=(a50+a51);
  a51=casadi_sq(a34);
  a50=(a50+a51);
  a51=casadi_sq(a35);
  a50=(a50+a51);
  a51=casadi_sq(a36);
  a50=(a50+a51);
  a51=casadi_sq(a37);
  a50=(a50+a51);
  a51=(a50*a39);
  a48=(a48+a51);
  a51=(a48*a27);
  a51=(a51-a49);
  a49=(a48*a10);
  a49=(a49-a38);
  a38=(a49*a26);
  a52=(a51*a41);
  a38=(a38+a52);
  a52=(a48*a39);
  a50=(a50-a52);
  a52=(a50*a46);
  a38=(a38+a52);
  a52=(a17*a29);
  a53=(a17*a31);
  a52=(a52-a53);
  a53=(a17*a32);
  a52=(a52+a53);
  a53=(a17*a33);
  a52=(a52-a53);
  a53=(a17*a34);
  a52=(a52-a53);
  a53=(a17*a35);
  a52=(a52+a53);
  a53=(a17*a36);
  a52=(a52+a53);
  a53=(a17*a37);
  a52=(a52-a53);
  a53=(a52*a47);
  a38=(a38+a53);
  a53=(a38*a41);
  a51=(a51-a53);
  a53=arg[6]? arg[6][3] : 0;
  a51=(a51*a53);
  a54=(a18*a51);
  a55=(a38*a26);
  a49=(a49-a55);
  a49=(a49*a53);
  a55=(a40*a49);
  a54=(a54-a55);
  a55=(a45*a46);
  a30=(a30-a55);
  a55=(a38*a46);
  a50=(a50-a55);
  a50=(a50*a53);
  a55=(a30*a50);
  a54=(a54+a55);
  a55=(a45*a47);
  a43=(a43-a55);
  a55=(a38*a47);
  a52=(a52-a55);
  a52=(a52*a53);
  a55=(a43*a52);
  a54=(a54+a55);
  a55=(a54*a49);
  a40=(a40+a55);
  a55=arg[6]? arg[6][4] : 0;
  a40=(a40*a55);
  a40=(a40*a55);
  a56=(a28*a40);
  a10=(a10+a56);
  a56=(a54*a40);
  a49=(a49+a56);
  a49=(a49*a53);
  a56=(a48*a49);
  a10=(a10+a56);
  a56=(a45*a40);
  a26=(a26+a56);
  a56=(a38*a49);
  a26=(a26-a56);
  a26=(a26*a44);
  a56=(a42*a26);
  a10=(a10-a56);
  a10=(a10*a13);
  a56=(a14*a26);
  a56=(a10+a56);
  a57=(a31*a49);
  a56=(a56-a57);
  a40=(a17*a40);
  a56=(a56-a40);
  a57=(a02*a56);
  a58=9.9999999999999998e-13;
  a59=arg[4]? arg[4][6] : 0;
  a60=arg[4]? arg[4][5] : 0;
  a61=arg[2]? arg[2][1] : 0;
  a62=arg[0]? arg[0][9] : 0;
  a63=(a08*a62);
  a64=arg[0]? arg[0][6] : 0;
  a65=(a64*a06);
  a63=(a63+a65);
  a63=(2.*a63);
  a63=atan2(a63,a07);
  a61=(a61-a63);
  a60=(a60*a61);
  a61=arg[4]? arg[4][11] : 0;
  a63=(-a61);
  a60=casadi_fmax(a60,a63);
  a60=casadi_fmin(a60,a61);
  a07=arg[0]? arg[0][10] : 0;
  a60=(a60-a07);
  a59=(a59*a60);
  a27=(a27*a59);
  a60=arg[4]? arg[4][8] : 0;
  a07=arg[4]? arg[4][7] : 0;
  a65=arg[2]? arg[2][2] : 0;
  a66=(a64*a08);
  a67=(a06*a62);
  a66=(a66-a67);
  a66=(2.*a66);
  a67=-1.;
  a66=casadi_fmax(a66,a67);
  a66=casadi_fmin(a66,a03);
  a66=asin(a66);
  a65=(a65-a66);
  a07=(a07*a65);
  a07=casadi_fmax(a07,a63);
  a07=casadi_fmin(a07,a61);
  a61=arg[0]? arg[0][11] : 0;
  a07=(a07-a61);
  a60=(a60*a07);
  a39=(a39*a60);
  a27=(a27-a39);
  a39=(a54*a51);
  a18=(a18-a39);
  a18=(a18*a55);
  a18=(a18*a59);
  a39=(a54*a50);
  a30=(a30-a39);
  a30=(a30*a55);
  a30=(a30*a60);
  a18=(a18+a30);
  a18=(a18*a55);
  a30=(a28*a18);
  a27=(a27-a30);
  a51=(a51*a59);
  a50=(a50*a60);
  a51=(a51+a50);
  a50=(a54*a18);
  a51=(a51-a50);
  a51=(a51*a53);
  a50=(a48*a51);
  a27=(a27+a50);
  a41=(a41*a59);
  a46=(a46*a60);
  a41=(a41+a46);
  a46=(a45*a18);
  a41=(a41-a46);
  a46=(a38*a51);
  a41=(a41-a46);
  a41=(a41*a44);
  a46=(a42*a41);
  a27=(a27-a46);
  a27=(a27*a13);
  a46=(a14*a41);
  a46=(a27+a46);
  a60=(a31*a51);
  a46=(a46-a60);
  a18=(a17*a18);
  a46=(a46+a18);
  a60=arg[6]? arg[6][5] : 0;
  a59=(a46*a60);
  a50=(a19*a41);
  a50=(a27+a50);
  a30=(a29*a51);
  a50=(a50-a30);
  a50=(a50-a18);
  a30=arg[6]? arg[6][6] : 0;
  a39=(a50*a30);
  a07=casadi_fmin(a59,a39);
  a61=(a20*a41);
  a61=(a27+a61);
  a63=(a32*a51);
  a61=(a61-a63);
  a61=(a61-a18);
  a63=arg[6]? arg[6][7] : 0;
  a65=(a61*a63);
  a07=casadi_fmin(a07,a65);
  a66=(a21*a41);
  a66=(a27+a66);
  a67=(a33*a51);
  a66=(a66-a67);
  a66=(a66+a18);
  a67=arg[6]? arg[6][8] : 0;
  a68=(a66*a67);
  a07=casadi_fmin(a07,a68);
  a69=(a22*a41);
  a69=(a27+a69);
  a70=(a34*a51);
  a69=(a69-a70);
  a69=(a69+a18);
  a70=arg[6]? arg[6][9] : 0;
  a71=(a69*a70);
  a07=casadi_fmin(a07,a71);
  a72=(a23*a41);
  a72=(a27+a72);
  a73=(a35*a51);
  a72=(a72-a73);
  a72=(a72-a18);
  a73=arg[6]? arg[6][10] : 0;
  a74=(a72*a73);
  a07=casadi_fmin(a07,a74);
  a75=(a24*a41);
  a75=(a27+a75);
  a76=(a36*a51);
  a75=(a75-a76);
  a75=(a75-a18);
  a76=arg[6]? arg[6][11] : 0;
  a77=(a75*a76);
  a07=casadi_fmin(a07,a77);
  a41=(a25*a41);
  a27=(a27+a41);
  a51=(a37*a51);
  a27=(a27-a51);
  a27=(a27+a18);
  a18=arg[6]? arg[6][12] : 0;
  a51=(a27*a18);
  a07=casadi_fmin(a07,a51);
  a59=(a59-a07);
  a41=(a58<a59);
  a60=(a11*a60);
  a60=(a60/a59);
  a60=(a41?a60:0);
  a41=(!a41);
  a41=(a41?a03:0);
  a60=(a60+a41);
  a60=casadi_fmin(a03,a60);
  a39=(a39-a07);
  a41=(a58<a39);
  a30=(a11*a30);
  a30=(a30/a39);
  a30=(a41?a30:0);
  a41=(!a41);
  a41=(a41?a03:0);
  a30=(a30+a41);
  a60=casadi_fmin(a60,a30);
  a65=(a65-a07);
  a30=(a58<a65);
  a63=(a11*a63);
  a63=(a63/a65);
  a63=(a30?a63:0);
  a30=(!a30);
  a30=(a30?a03:0);
  a63=(a63+a30);
  a60=casadi_fmin(a60,a63);
  a68=(a68-a07);
  a63=(a58<a68);
  a67=(a11*a67);
  a67=(a67/a68);
  a67=(a63?a67:0);
  a63=(!a63);
  a63=(a63?a03:0);
  a67=(a67+a63);
  a60=casadi_fmin(a60,a67);
  a71=(a71-a07);
  a67=(a58<a71);
  a70=(a11*a70);
  a70=(a70/a71);
  a70=(a67?a70:0);
  a67=(!a67);
  a67=(a67?a03:0);
  a70=(a70+a67);
  a60=casadi_fmin(a60,a70);
  a74=(a74-a07);
  a70=(a58<a74);
  a73=(a11*a73);
  a73=(a73/a74);
  a73=(a70?a73:0);
  a70=(!a70);
  a70=(a70?a03:0);
  a73=(a73+a70);
  a60=casadi_fmin(a60,a73);
  a77=(a77-a07);
  a73=(a58<a77);
  a76=(a11*a76);
  a76=(a76/a77);
  a76=(a73?a76:0);
  a73=(!a73);
  a73=(a73?a03:0);
  a76=(a76+a73);
  a60=casadi_fmin(a60,a76);
  a51=(a51-a07);
  a07=(a58<a51);
  a18=(a11*a18);
  a18=(a18/a51);
  a18=(a07?a18:0);
  a07=(!a07);
  a07=(a07?a03:0);
  a18=(a18+a07);
  a60=casadi_fmin(a60,a18);
  a46=(a60*a46);
  a57=(a57+a46);
  a46=(a25*a26);
  a46=(a10+a46);
  a18=(a37*a49);
  a46=(a46-a18);
  a46=(a46-a40);
  a18=casadi_fabs(a46);
  a18=(a58<a18);
  a07=(a24*a26);
  a07=(a10+a07);
  a51=(a36*a49);
  a07=(a07-a51);
  a07=(a07+a40);
  a51=casadi_fabs(a07);
  a51=(a58<a51);
  a76=(a23*a26);
  a76=(a10+a76);
  a73=(a35*a49);
  a76=(a76-a73);
  a76=(a76+a40);
  a73=casadi_fabs(a76);
  a73=(a58<a73);
  a77=(a22*a26);
  a77=(a10+a77);
  a70=(a34*a49);
  a77=(a77-a70);
  a77=(a77-a40);
  a70=casadi_fabs(a77);
  a70=(a58<a70);
  a74=(a21*a26);
  a74=(a10+a74);
  a67=(a33*a49);
  a74=(a74-a67);
  a74=(a74-a40);
  a67=casadi_fabs(a74);
  a67=(a58<a67);
  a71=(a20*a26);
  a71=(a10+a71);
  a63=(a32*a49);
  a71=(a71-a63);
  a71=(a71+a40);
  a63=casadi_fabs(a71);
  a63=(a58<a63);
  a26=(a19*a26);
  a10=(a10+a26);
  a49=(a29*a49);
  a10=(a10-a49);
  a10=(a10+a40);
  a40=casadi_fabs(a10);
  a40=(a58<a40);
  a49=casadi_fabs(a56);
  a49=(a58<a49);
  a26=-1.0000000000000000e+30;
  a68=arg[6]? arg[6][13] : 0;
  a30=(a57*a68);
  a30=(-a30);
  a30=(a49?a30:0);
  a65=(a11-a57);
  a65=(a65*a68);
  a65=(a49?a65:0);
  a68=casadi_fmin(a30,a65);
  a68=casadi_fmax(a26,a68);
  a68=(a49?a68:0);
  a41=(!a49);
  a39=(a41?a26:0);
  a68=(a68+a39);
  a39=(a02*a10);
  a50=(a60*a50);
  a39=(a39+a50);
  a50=arg[6]? arg[6][14] : 0;
  a59=(a39*a50);
  a59=(-a59);
  a59=(a40?a59:0);
  a78=(a11-a39);
  a78=(a78*a50);
  a78=(a40?a78:0);
  a50=casadi_fmin(a59,a78);
  a50=casadi_fmax(a68,a50);
  a50=(a40?a50:0);
  a79=(!a40);
  a68=(a79?a68:0);
  a50=(a50+a68);
  a68=(a02*a71);
  a61=(a60*a61);
  a68=(a68+a61);
  a61=arg[6]? arg[6][15] : 0;
  a80=(a68*a61);
  a80=(-a80);
  a80=(a63?a80:0);
  a81=(a11-a68);
  a81=(a81*a61);
  a81=(a63?a81:0);
  a61=casadi_fmin(a80,a81);
  a61=casadi_fmax(a50,a61);
  a61=(a63?a61:0);
  a82=(!a63);
  a50=(a82?a50:0);
  a61=(a61+a50);
  a50=(a02*a74);
  a66=(a60*a66);
  a50=(a50+a66);
  a66=arg[6]? arg[6][16] : 0;
  a83=(a50*a66);
  a83=(-a83);
  a83=(a67?a83:0);
  a84=(a11-a50);
  a84=(a84*a66);
  a84=(a67?a84:0);
  a66=casadi_fmin(a83,a84);
  a66=casadi_fmax(a61,a66);
  a66=(a67?a66:0);
  a85=(!a67);
  a61=(a85?a61:0);
  a66=(a66+a61);
  a61=(a02*a77);
  a69=(a60*a69);
  a61=(a61+a69);
  a69=arg[6]? arg[6][17] : 0;
  a86=(a61*a69);
  a86=(-a86);
  a86=(a70?a86:0);
  a87=(a11-a61);
  a87=(a87*a69);
  a87=(a70?a87:0);
  a69=casadi_fmin(a86,a87);
  a69=casadi_fmax(a66,a69);
  a69=(a70?a69:0);
  a88=(!a70);
  a66=(a88?a66:0);
  a69=(a69+a66);
  a66=(a02*a76);
  a72=(a60*a72);
  a66=(a66+a72);
  a72=arg[6]? arg[6][18] : 0;
  a89=(a66*a72);
  a89=(-a89);
  a89=(a73?a89:0);
  a90=(a11-a66);
  a90=(a90*a72);
  a90=(a73?a90:0);
  a72=casadi_fmin(a89,a90);
  a72=casadi_fmax(a69,a72);
  a72=(a73?a72:0);
  a91=(!a73);
  a69=(a91?a69:0);
  a72=(a72+a69);
  a69=(a02*a07);
  a75=(a60*a75);
  a69=(a69+a75);
  a75=arg[6]? arg[6][19] : 0;
  a92=(a69*a75);
  a92=(-a92);
  a92=(a51?a92:0);
  a93=(a11-a69);
  a93=(a93*a75);
  a93=(a51?a93:0);
  a75=casadi_fmin(a92,a93);
  a75=casadi_fmax(a72,a75);
  a75=(a51?a75:0);
  a94=(!a51);
  a72=(a94?a72:0);
  a75=(a75+a72);
  a72=(a02*a46);
  a60=(a60*a27);
  a72=(a72+a60);
  a60=arg[6]? arg[6][20] : 0;
  a27=(a72*a60);
  a27=(-a27);
  a27=(a18?a27:0);
  a95=(a11-a72);
  a95=(a95*a60);
  a95=(a18?a95:0);
  a60=casadi_fmin(a27,a95);
  a60=casadi_fmax(a75,a60);
  a60=(a18?a60:0);
  a96=(!a18);
  a75=(a96?a75:0);
  a60=(a60+a75);
  a60=casadi_fmax(a01,a60);
  a75=1.0000000000000000e+30;
  a30=casadi_fmax(a30,a65);
  a30=casadi_fmin(a75,a30);
  a49=(a49?a30:0);
  a41=(a41?a75:0);
  a49=(a49+a41);
  a59=casadi_fmax(a59,a78);
  a59=casadi_fmin(a49,a59);
  a40=(a40?a59:0);
  a79=(a79?a49:0);
  a40=(a40+a79);
  a80=casadi_fmax(a80,a81);
  a80=casadi_fmin(a40,a80);
  a63=(a63?a80:0);
  a82=(a82?a40:0);
  a63=(a63+a82);
  a83=casadi_fmax(a83,a84);
  a83=casadi_fmin(a63,a83);
  a67=(a67?a83:0);
  a85=(a85?a63:0);
  a67=(a67+a85);
  a86=casadi_fmax(a86,a87);
  a86=casadi_fmin(a67,a86);
  a70=(a70?a86:0);
  a88=(a88?a67:0);
  a70=(a70+a88);
  a89=casadi_fmax(a89,a90);
  a89=casadi_fmin(a70,a89);
  a73=(a73?a89:0);
  a91=(a91?a70:0);
  a73=(a73+a91);
  a92=casadi_fmax(a92,a93);
  a92=casadi_fmin(a73,a92);
  a51=(a51?a92:0);
  a94=(a94?a73:0);
  a51=(a51+a94);
  a27=casadi_fmax(a27,a95);
  a27=casadi_fmin(a51,a27);
  a18=(a18?a27:0);
  a96=(a96?a51:0);
  a18=(a18+a96);
  a60=casadi_fmin(a60,a18);
  a56=(a60*a56);
  a57=(a57+a56);
  a56=arg[4]? arg[4][10] : 0;
  a18=arg[4]? arg[4][9] : 0;
  a96=arg[2]? arg[2][3] : 0;
  a06=(a06*a08);
  a64=(a64*a62);
  a06=(a06+a64);
  a06=(2.*a06);
  a62=casadi_sq(a62);
  a09=(a09+a62);
  a09=(2.*a09);
  a09=(a03-a09);
  a06=atan2(a06,a09);
  a96=(a96-a06);
  a06=6.2831853071795862e+00;
  a09=3.1415926535897931e+00;
  a09=(a96+a09);
  a09=(a09/a06);
  a09=floor(a09);
  a06=(a06*a09);
  a96=(a96-a06);
  a18=(a18*a96);
  a96=arg[4]? arg[4][12] : 0;
  a06=(-a96);
  a18=casadi_fmax(a18,a06);
  a18=casadi_fmin(a18,a96);
  a96=arg[0]? arg[0][12] : 0;
  a18=(a18-a96);
  a56=(a56*a18);
  a18=arg[4]? arg[4][13] : 0;
  a96=(-a18);
  a56=casadi_fmax(a56,a96);
  a56=casadi_fmin(a56,a18);
  a18=(a54*a52);
  a43=(a43-a18);
  a43=(a43*a55);
  a43=(a43*a55);
  a54=(a54*a43);
  a52=(a52-a54);
  a52=(a52*a53);
  a48=(a48*a52);
  a28=(a28*a43);
  a48=(a48-a28);
  a45=(a45*a43);
  a47=(a47-a45);
  a38=(a38*a52);
  a47=(a47-a38);
  a47=(a47*a44);
  a42=(a42*a47);
  a48=(a48-a42);
  a48=(a48*a13);
  a25=(a25*a47);
  a25=(a48+a25);
  a37=(a37*a52);
  a25=(a25-a37);
  a17=(a17*a43);
  a25=(a25+a17);
  a43=casadi_fabs(a25);
  a43=(a58<a43);
  a24=(a24*a47);
  a24=(a48+a24);
  a36=(a36*a52);
  a24=(a24-a36);
  a24=(a24-a17);
  a36=casadi_fabs(a24);
  a36=(a58<a36);
  a23=(a23*a47);
  a23=(a48+a23);
  a35=(a35*a52);
  a23=(a23-a35);
  a23=(a23-a17);
  a35=casadi_fabs(a23);
  a35=(a58<a35);
  a22=(a22*a47);
  a22=(a48+a22);
  a34=(a34*a52);
  a22=(a22-a34);
  a22=(a22+a17);
  a34=casadi_fabs(a22);
  a34=(a58<a34);
  a21=(a21*a47);
  a21=(a48+a21);
  a33=(a33*a52);
  a21=(a21-a33);
  a21=(a21+a17);
  a33=casadi_fabs(a21);
  a33=(a58<a33);
  a20=(a20*a47);
  a20=(a48+a20);
  a32=(a32*a52);
  a20=(a20-a32);
  a20=(a20-a17);
  a32=casadi_fabs(a20);
  a32=(a58<a32);
  a19=(a19*a47);
  a19=(a48+a19);
  a29=(a29*a52);
  a19=(a19-a29);
  a19=(a19-a17);
  a29=casadi_fabs(a19);
  a29=(a58<a29);
  a14=(a14*a47);
  a48=(a48+a14);
  a31=(a31*a52);
  a48=(a48-a31);
  a48=(a48+a17);
  a17=casadi_fabs(a48);
  a58=(a58<a17);
  a17=arg[6]? arg[6][21] : 0;
  a31=(a57*a17);
  a31=(-a31);
  a31=(a58?a31:0);
  a52=(a11-a57);
  a52=(a52*a17);
  a52=(a58?a52:0);
  a17=casadi_fmin(a31,a52);
  a17=casadi_fmax(a26,a17);
  a17=(a58?a17:0);
  a14=(!a58);
  a26=(a14?a26:0);
  a17=(a17+a26);
  a10=(a60*a10);
  a39=(a39+a10);
  a10=arg[6]? arg[6][22] : 0;
  a26=(a39*a10);
  a26=(-a26);
  a26=(a29?a26:0);
  a47=(a11-a39);
  a47=(a47*a10);
  a47=(a29?a47:0);
  a10=casadi_fmin(a26,a47);
  a10=casadi_fmax(a17,a10);
  a10=(a29?a10:0);
  a37=(!a29);
  a17=(a37?a17:0);
  a10=(a10+a17);
  a71=(a60*a71);
  a68=(a68+a71);
  a71=arg[6]? arg[6][23] : 0;
  a17=(a68*a71);
  a17=(-a17);
  a17=(a32?a17:0);
  a13=(a11-a68);
  a13=(a13*a71);
  a13=(a32?a13:0);
  a71=casadi_fmin(a17,a13);
  a71=casadi_fmax(a10,a71);
  a71=(a32?a71:0);
  a42=(!a32);
  a10=(a42?a10:0);
  a71=(a71+a10);
  a74=(a60*a74);
  a50=(a50+a74);
  a74=arg[6]? arg[6][24] : 0;
  a10=(a50*a74);
  a10=(-a10);
  a10=(a33?a10:0);
  a44=(a11-a50);
  a44=(a44*a74);
  a44=(a33?a44:0);
  a74=casadi_fmin(a10,a44);
  a74=casadi_fmax(a71,a74);
  a74=(a33?a74:0);
  a38=(!a33);
  a71=(a38?a71:0);
  a74=(a74+a71);
  a77=(a60*a77);
  a61=(a61+a77);
  a77=arg[6]? arg[6][25] : 0;
  a71=(a61*a77);
  a71=(-a71);
  a71=(a34?a71:0);
  a45=(a11-a61);
  a45=(a45*a77);
  a45=(a34?a45:0);
  a77=casadi_fmin(a71,a45);
  a77=casadi_fmax(a74,a77);
  a77=(a34?a77:0);
  a28=(!a34);
  a74=(a28?a74:0);
  a77=(a77+a74);
  a76=(a60*a76);
  a66=(a66+a76);
  a76=arg[6]? arg[6][26] : 0;
  a74=(a66*a76);
  a74=(-a74);
  a74=(a35?a74:0);
  a53=(a11-a66);
  a53=(a53*a76);
  a53=(a35?a53:0);
  a76=casadi_fmin(a74,a53);
  a76=casadi_fmax(a77,a76);
  a76=(a35?a76:0);
  a54=(!a35);
  a77=(a54?a77:0);
  a76=(a76+a77);
  a07=(a60*a07);
  a69=(a69+a07);
  a07=arg[6]? arg[6][27] : 0;
  a77=(a69*a07);
  a77=(-a77);
  a77=(a36?a77:0);
  a55=(a11-a69);
  a55=(a55*a07);
  a55=(a36?a55:0);
  a07=casadi_fmin(a77,a55);
  a07=casadi_fmax(a76,a07);
  a07=(a36?a07:0);
  a18=(!a36);
  a76=(a18?a76:0);
  a07=(a07+a76);
  a60=(a60*a46);
  a72=(a72+a60);
  a60=arg[6]? arg[6][28] : 0;
  a46=(a72*a60);
  a46=(-a46);
  a46=(a43?a46:0);
  a76=(a11-a72);
  a76=(a76*a60);
  a76=(a43?a76:0);
  a60=casadi_fmin(a46,a76);
  a60=casadi_fmax(a07,a60);
  a60=(a43?a60:0);
  a96=(!a43);
  a07=(a96?a07:0);
  a60=(a60+a07);
  a60=casadi_fmin(a60,a01);
  a56=casadi_fmax(a56,a60);
  a31=casadi_fmax(a31,a52);
  a31=casadi_fmin(a75,a31);
  a58=(a58?a31:0);
  a14=(a14?a75:0);
  a58=(a58+a14);
  a26=casadi_fmax(a26,a47);
  a26=casadi_fmin(a58,a26);
  a29=(a29?a26:0);
  a37=(a37?a58:0);
  a29=(a29+a37);
  a17=casadi_fmax(a17,a13);
  a17=casadi_fmin(a29,a17);
  a32=(a32?a17:0);
  a42=(a42?a29:0);
  a32=(a32+a42);
  a10=casadi_fmax(a10,a44);
  a10=casadi_fmin(a32,a10);
  a33=(a33?a10:0);
  a38=(a38?a32:0);
  a33=(a33+a38);
  a71=casadi_fmax(a71,a45);
  a71=casadi_fmin(a33,a71);
  a34=(a34?a71:0);
  a28=(a28?a33:0);
  a34=(a34+a28);
  a74=casadi_fmax(a74,a53);
  a74=casadi_fmin(a34,a74);
  a35=(a35?a74:0);
  a54=(a54?a34:0);
  a35=(a35+a54);
  a77=casadi_fmax(a77,a55);
  a77=casadi_fmin(a35,a77);
  a36=(a36?a77:0);
  a18=(a18?a35:0);
  a36=(a36+a18);
  a46=casadi_fmax(a46,a76);
  a46=casadi_fmin(a36,a46);
  a43=(a43?a46:0);
  a96=(a96?a36:0);
  a43=(a43+a96);
  a43=casadi_fmax(a43,a01);
  a56=casadi_fmin(a56,a43);
  a48=(a56*a48);
  a57=(a57+a48);
  a57=casadi_fmax(a57,a01);
  a57=casadi_fmin(a57,a11);
  a57=casadi_fmax(a57,a01);
  a48=sqrt(a57);
  a43=arg[6]? arg[6][29] : 0;
  a96=(a48*a43);
  a36=arg[6]? arg[6][30] : 0;
  a96=(a96*a36);
  a46=arg[3]? arg[3][39] : 0;
  a76=arg[3]? arg[3][37] : 0;
  a18=arg[3]? arg[3][41] : 0;
  a18=(a76*a18);
  a35=arg[6]? arg[6][31] : 0;
  a18=(a18*a35);
  a46=(a46+a18);
  a15=(a76*a15);
  a48=(a15*a48);
  a48=(a48*a43);
  a48=(a48*a35);
  a48=(a46+a48);
  a18=arg[3]? arg[3][42] : 0;
  a18=(a18*a76);
  a18=(a18*a35);
  a76=arg[3]? arg[3][43] : 0;
  a76=casadi_sq(a76);
  a57=(a57*a16);
  a57=(a76+a57);
  a57=sqrt(a57);
  a57=(a18/a57);
  a48=(a48+a57);
  a96=(a96*a48);
  a96=casadi_fmax(a96,a01);
  a96=casadi_fmin(a96,a03);
  if (res[0]!=0) res[0][0]=a96;
  a19=(a56*a19);
  a39=(a39+a19);
  a39=casadi_fmax(a39,a01);
  a39=casadi_fmin(a39,a11);
  a39=casadi_fmax(a39,a01);
  a19=sqrt(a39);
  a96=(a19*a43);
  a96=(a96*a36);
  a19=(a15*a19);
  a19=(a19*a43);
  a19=(a19*a35);
  a19=(a46+a19);
  a39=(a39*a16);
  a39=(a76+a39);
  a39=sqrt(a39);
  a39=(a18/a39);
  a19=(a19+a39);
  a96=(a96*a19);
  a96=casadi_fmax(a96,a01);
  a96=casadi_fmin(a96,a03);
  if (res[0]!=0) res[0][1]=a96;
  a20=(a56*a20);
  a68=(a68+a20);
  a68=casadi_fmax(a68,a01);
  a68=casadi_fmin(a68,a11);
  a68=casadi_fmax(a68,a01);
  a20=sqrt(a68);
  a96=(a20*a43);
  a96=(a96*a36);
  a20=(a15*a20);
  a20=(a20*a43);
  a20=(a20*a35);
  a20=(a46+a20);
  a68=(a68*a16);
  a68=(a76+a68);
  a68=sqrt(a68);
  a68=(a18/a68);
  a20=(a20+a68);
  a96=(a96*a20);
  a96=casadi_fmax(a96,a01);
  a96=casadi_fmin(a96,a03);
  if (res[0]!=0) res[0][2]=a96;
  a21=(a56*a21);
  a50=(a50+a21);
  a50=casadi_fmax(a50,a01);
  a50=casadi_fmin(a50,a11);
  a50=casadi_fmax(a50,a01);
  a21=sqrt(a50);
  a96=(a21*a43);
  a96=(a96*a36);
  a21=(a15*a21);
  a21=(a21*a43);
  a21=(a21*a35);
  a21=(a46+a21);
  a50=(a50*a16);
  a50=(a76+a50);
  a50=sqrt(a50);
  a50=(a18/a50);
  a21=(a21+a50);
  a96=(a96*a21);
  a96=casadi_fmax(a96,a01);
  a96=casadi_fmin(a96,a03);
  if (res[0]!=0) res[0][3]=a96;
  a22=(a56*a22);
  a61=(a61+a22);
  a61=casadi_fmax(a61,a01);
  a61=casadi_fmin(a61,a11);
  a61=casadi_fmax(a61,a01);
  a22=sqrt(a61);
  a96=(a22*a43);
  a96=(a96*a36);
  a22=(a15*a22);
  a22=(a22*a43);
  a22=(a22*a35);
  a22=(a46+a22);
  a61=(a61*a16);
  a61=(a76+a61);
  a61=sqrt(a61);
  a61=(a18/a61);
  a22=(a22+a61);
  a96=(a96*a22);
  a96=casadi_fmax(a96,a01);
  a96=casadi_fmin(a96,a03);
  if (res[0]!=0) res[0][4]=a96;
  a23=(a56*a23);
  a66=(a66+a23);
  a66=casadi_fmax(a66,a01);
  a66=casadi_fmin(a66,a11);
  a66=casadi_fmax(a66,a01);
  a23=sqrt(a66);
  a96=(a23*a43);
  a96=(a96*a36);
  a23=(a15*a23);
  a23=(a23*a43);
  a23=(a23*a35);
  a23=(a46+a23);
  a66=(a66*a16);
  a66=(a76+a66);
  a66=sqrt(a66);
  a66=(a18/a66);
  a23=(a23+a66);
  a96=(a96*a23);
  a96=casadi_fmax(a96,a01);
  a96=casadi_fmin(a96,a03);
  if (res[0]!=0) res[0][5]=a96;
  a24=(a56*a24);
  a69=(a69+a24);
  a69=casadi_fmax(a69,a01);
  a69=casadi_fmin(a69,a11);
  a69=casadi_fmax(a69,a01);
  a24=sqrt(a69);
  a96=(a24*a43);
  a96=(a96*a36);
  a24=(a15*a24);
  a24=(a24*a43);
  a24=(a24*a35);
  a24=(a46+a24);
  a69=(a69*a16);
  a69=(a76+a69);
  a69=sqrt(a69);
  a69=(a18/a69);
  a24=(a24+a69);
  a96=(a96*a24);
  a96=casadi_fmax(a96,a01);
  a96=casadi_fmin(a96,a03);
  if (res[0]!=0) res[0][6]=a96;
  a56=(a56*a25);
  a72=(a72+a56);
  a72=casadi_fmax(a72,a01);
  a72=casadi_fmin(a72,a11);
  a72=casadi_fmax(a72,a01);
  a11=sqrt(a72);
  a56=(a11*a43);
  a56=(a56*a36);
  a15=(a15*a11);
  a15=(a15*a43);
  a15=(a15*a35);
  a46=(a46+a15);
  a72=(a72*a16);
  a76=(a76+a72);
  a76=sqrt(a76);
  a18=(a18/a76);
  a46=(a46+a18);
  a56=(a56*a46);
  a56=casadi_fmax(a56,a01);
  a56=casadi_fmin(a56,a03);
  if (res[0]!=0) res[0][7]=a56;
  a12=(a12<=a00);
  a56=(a00<=a01);
  a12=(a12||a56);
  a00=(a00-a02);
  a00=(a04*a00);
  a01=(a01<a00);
  a12=(a12&&a01);
  a01=arg[4]? arg[4][4] : 0;
  a00=casadi_fabs(a04);
  a01=(a01<=a00);
  a12=(a12||a01);
  a12=(!a12);
  a01=arg[5]? arg[5][0] : 0;
  a04=(a04*a01);
  a12=(a12?a04:0);
  a05=(a05+a12);
  a12=arg[4]? arg[4][3] : 0;
  a04=(-a12);
  a05=casadi_fmax(a05,a04);
  a05=casadi_fmin(a05,a12);
  if (res[1]!=0) res[1][0]=a05;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int octo_coax_x8_paper_paper_kernel_controller_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_controller_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_controller_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_controller_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_controller_n_in(void) { return 7;}

casadi_int octo_coax_x8_paper_paper_kernel_controller_n_out(void) { return 2;}

casadi_real octo_coax_x8_paper_paper_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_name_in(casadi_int i) {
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

const char* octo_coax_x8_paper_paper_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_controller_reciprocals:(i0[47],i1[16])->(o0[32]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=64.;
  a01=arg[0]? arg[0][15] : 0;
  a02=arg[0]? arg[0][16] : 0;
  a03=(a01+a02);
  a04=arg[0]? arg[0][17] : 0;
  a03=(a03+a04);
  a05=arg[0]? arg[0][18] : 0;
  a03=(a03+a05);
  a06=arg[0]? arg[0][19] : 0;
  a03=(a03+a06);
  a07=arg[0]? arg[0][20] : 0;
  a03=(a03+a07);
  a08=arg[0]? arg[0][21] : 0;
  a03=(a03+a08);
  a09=arg[0]? arg[0][22] : 0;
  a03=(a03+a09);
  a10=casadi_sq(a03);
  a00=(a00+a10);
  a10=arg[0]? arg[0][7] : 0;
  a11=arg[0]? arg[0][8] : 0;
  a12=(a10+a11);
  a13=arg[0]? arg[0][9] : 0;
  a12=(a12+a13);
  a14=arg[0]? arg[0][10] : 0;
  a12=(a12+a14);
  a15=arg[0]? arg[0][11] : 0;
  a12=(a12+a15);
  a16=arg[0]? arg[0][12] : 0;
  a12=(a12+a16);
  a17=arg[0]? arg[0][13] : 0;
  a12=(a12+a17);
  a18=arg[0]? arg[0][14] : 0;
  a12=(a12+a18);
  a19=casadi_sq(a12);
  a00=(a00+a19);
  a00=sqrt(a00);
  a19=(1./a00);
  if (res[0]!=0) res[0][0]=a19;
  a19=arg[0]? arg[0][34] : 0;
  a20=(1./a19);
  if (res[0]!=0) res[0][1]=a20;
  a20=8.;
  a20=(a20/a00);
  a21=(a03*a20);
  a22=casadi_sq(a01);
  a23=casadi_sq(a02);
  a22=(a22+a23);
  a23=casadi_sq(a04);
  a22=(a22+a23);
  a23=casadi_sq(a05);
  a22=(a22+a23);
  a23=casadi_sq(a06);
  a22=(a22+a23);
  a23=casadi_sq(a07);
  a22=(a22+a23);
  a23=casadi_sq(a08);
  a22=(a22+a23);
  a23=casadi_sq(a09);
  a22=(a22+a23);
  a23=(a03/a00);
  a24=(a22*a23);
  a21=(a21+a24);
  a24=(a10*a01);
  a25=(a11*a02);
  a24=(a24+a25);
  a25=(a13*a04);
  a24=(a24+a25);
  a25=(a14*a05);
  a24=(a24+a25);
  a25=(a15*a06);
  a24=(a24+a25);
  a25=(a16*a07);
  a24=(a24+a25);
  a25=(a17*a08);
  a24=(a24+a25);
  a25=(a18*a09);
  a24=(a24+a25);
  a25=(a12/a00);
  a26=(a24*a25);
  a21=(a21+a26);
  a26=(a21*a20);
  a03=(a03-a26);
  a26=casadi_sq(a03);
  a27=(a21*a23);
  a22=(a22-a27);
  a27=casadi_sq(a22);
  a26=(a26+a27);
  a27=(a21*a25);
  a27=(a27-a24);
  a24=casadi_sq(a27);
  a26=(a26+a24);
  a24=arg[0]? arg[0][35] : 0;
  a24=(a24/a19);
  a28=(a24*a01);
  a29=(a24*a02);
  a28=(a28-a29);
  a29=(a24*a04);
  a28=(a28-a29);
  a29=(a24*a05);
  a28=(a28+a29);
  a29=(a24*a06);
  a28=(a28+a29);
  a29=(a24*a07);
  a28=(a28-a29);
  a29=(a24*a08);
  a28=(a28-a29);
  a29=(a24*a09);
  a28=(a28+a29);
  a29=casadi_sq(a28);
  a26=(a26+a29);
  a26=sqrt(a26);
  a29=(1./a26);
  if (res[0]!=0) res[0][2]=a29;
  a29=(a12*a20);
  a30=(a01*a10);
  a31=(a02*a11);
  a30=(a30+a31);
  a31=(a04*a13);
  a30=(a30+a31);
  a31=(a05*a14);
  a30=(a30+a31);
  a31=(a06*a15);
  a30=(a30+a31);
  a31=(a07*a16);
  a30=(a30+a31);
  a31=(a08*a17);
  a30=(a30+a31);
  a31=(a09*a18);
  a30=(a30+a31);
  a31=(a30*a23);
  a29=(a29+a31);
  a31=casadi_sq(a10);
  a32=casadi_sq(a11);
  a31=(a31+a32);
  a32=casadi_sq(a13);
  a31=(a31+a32);
  a32=casadi_sq(a14);
  a31=(a31+a32);
  a32=casadi_sq(a15);
  a31=(a31+a32);
  a32=casadi_sq(a16);
  a31=(a31+a32);
  a32=casadi_sq(a17);
  a31=(a31+a32);
  a32=casadi_sq(a18);
  a31=(a31+a32);
  a32=(a31*a25);
  a29=(a29+a32);
  a32=(a29*a20);
  a32=(a32-a12);
  a03=(a03/a26);
  a12=(a32*a03);
  a33=(a29*a23);
  a33=(a33-a30);
  a22=(a22/a26);
  a30=(a33*a22);
  a12=(a12+a30);
  a30=(a29*a25);
  a31=(a31-a30);
  a27=(a27/a26);
  a30=(a31*a27);
  a12=(a12+a30);
  a30=(a24*a11);
  a34=(a24*a10);
  a30=(a30-a34);
  a34=(a24*a13);
  a30=(a30+a34);
  a34=(a24*a14);
  a30=(a30-a34);
  a34=(a24*a15);
  a30=(a30-a34);
  a34=(a24*a16);
  a30=(a30+a34);
  a34=(a24*a17);
  a30=(a30+a34);
  a34=(a24*a18);
  a30=(a30-a34);
  a28=(a28/a26);
  a34=(a30*a28);
  a12=(a12+a34);
  a34=(a12*a03);
  a32=(a32-a34);
  a34=casadi_sq(a32);
  a35=(a12*a22);
  a33=(a33-a35);
  a35=casadi_sq(a33);
  a34=(a34+a35);
  a35=(a12*a27);
  a31=(a31-a35);
  a35=casadi_sq(a31);
  a34=(a34+a35);
  a35=(a12*a28);
  a30=(a30-a35);
  a35=casadi_sq(a30);
  a34=(a34+a35);
  a34=sqrt(a34);
  a35=(1./a34);
  if (res[0]!=0) res[0][3]=a35;
  a35=(a01*a24);
  a36=(a02*a24);
  a35=(a35-a36);
  a36=(a04*a24);
  a35=(a35-a36);
  a36=(a05*a24);
  a35=(a35+a36);
  a36=(a06*a24);
  a35=(a35+a36);
  a36=(a07*a24);
  a35=(a35-a36);
  a36=(a08*a24);
  a35=(a35-a36);
  a36=(a09*a24);
  a35=(a35+a36);
  a36=(a35*a23);
  a37=(a11*a24);
  a38=(a10*a24);
  a37=(a37-a38);
  a38=(a13*a24);
  a37=(a37+a38);
  a38=(a14*a24);
  a37=(a37-a38);
  a38=(a15*a24);
  a37=(a37-a38);
  a38=(a16*a24);
  a37=(a37+a38);
  a38=(a17*a24);
  a37=(a37+a38);
  a38=(a18*a24);
  a37=(a37-a38);
  a38=(a37*a25);
  a36=(a36-a38);
  a38=(a36*a20);
  a23=(a36*a23);
  a35=(a35-a23);
  a23=(a35*a22);
  a39=(a38*a03);
  a23=(a23-a39);
  a25=(a36*a25);
  a37=(a37+a25);
  a25=(a37*a27);
  a23=(a23+a25);
  a25=3.;
  a39=casadi_sq(a24);
  a25=(a25*a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a39=(a25*a28);
  a23=(a23+a39);
  a39=(a23*a03);
  a38=(a38+a39);
  a22=(a23*a22);
  a35=(a35-a22);
  a33=(a33/a34);
  a22=(a35*a33);
  a32=(a32/a34);
  a39=(a38*a32);
  a22=(a22-a39);
  a27=(a23*a27);
  a37=(a37-a27);
  a31=(a31/a34);
  a27=(a37*a31);
  a22=(a22+a27);
  a27=(a23*a28);
  a25=(a25-a27);
  a30=(a30/a34);
  a27=(a25*a30);
  a22=(a22+a27);
  a27=(a22*a32);
  a38=(a38+a27);
  a27=casadi_sq(a38);
  a33=(a22*a33);
  a35=(a35-a33);
  a35=casadi_sq(a35);
  a27=(a27+a35);
  a31=(a22*a31);
  a37=(a37-a31);
  a37=casadi_sq(a37);
  a27=(a27+a37);
  a37=(a22*a30);
  a25=(a25-a37);
  a37=casadi_sq(a25);
  a27=(a27+a37);
  a27=sqrt(a27);
  a37=(1./a27);
  if (res[0]!=0) res[0][4]=a37;
  a38=(a38/a27);
  a38=(a38/a27);
  a37=(a36*a38);
  a20=(a20+a37);
  a37=(a22*a38);
  a32=(a32+a37);
  a32=(a32/a34);
  a37=(a29*a32);
  a20=(a20+a37);
  a37=(a23*a38);
  a03=(a03+a37);
  a37=(a12*a32);
  a03=(a03-a37);
  a03=(a03/a26);
  a37=(a21*a03);
  a20=(a20-a37);
  a20=(a20/a00);
  a37=(a01*a03);
  a37=(a20+a37);
  a31=(a10*a32);
  a37=(a37-a31);
  a38=(a24*a38);
  a37=(a37-a38);
  a31=9.9999999999999998e-13;
  a35=casadi_fmax(a37,a31);
  a35=(1./a35);
  if (res[0]!=0) res[0][5]=a35;
  a35=(a02*a03);
  a35=(a20+a35);
  a33=(a11*a32);
  a35=(a35-a33);
  a35=(a35+a38);
  a33=casadi_fmax(a35,a31);
  a33=(1./a33);
  if (res[0]!=0) res[0][6]=a33;
  a33=(a04*a03);
  a33=(a20+a33);
  a39=(a13*a32);
  a33=(a33-a39);
  a33=(a33+a38);
  a39=casadi_fmax(a33,a31);
  a39=(1./a39);
  if (res[0]!=0) res[0][7]=a39;
  a39=(a05*a03);
  a39=(a20+a39);
  a40=(a14*a32);
  a39=(a39-a40);
  a39=(a39-a38);
  a40=casadi_fmax(a39,a31);
  a40=(1./a40);
  if (res[0]!=0) res[0][8]=a40;
  a40=(a06*a03);
  a40=(a20+a40);
  a41=(a15*a32);
  a40=(a40-a41);
  a40=(a40-a38);
  a41=casadi_fmax(a40,a31);
  a41=(1./a41);
  if (res[0]!=0) res[0][9]=a41;
  a41=(a07*a03);
  a41=(a20+a41);
  a42=(a16*a32);
  a41=(a41-a42);
  a41=(a41+a38);
  a42=casadi_fmax(a41,a31);
  a42=(1./a42);
  if (res[0]!=0) res[0][10]=a42;
  a42=(a08*a03);
  a42=(a20+a42);
  a43=(a17*a32);
  a42=(a42-a43);
  a42=(a42+a38);
  a43=casadi_fmax(a42,a31);
  a43=(1./a43);
  if (res[0]!=0) res[0][11]=a43;
  a03=(a09*a03);
  a20=(a20+a03);
  a32=(a18*a32);
  a20=(a20-a32);
  a20=(a20-a38);
  a31=casadi_fmax(a20,a31);
  a31=(1./a31);
  if (res[0]!=0) res[0][12]=a31;
  a37=(1./a37);
  if (res[0]!=0) res[0][13]=a37;
  a35=(1./a35);
  if (res[0]!=0) res[0][14]=a35;
  a33=(1./a33);
  if (res[0]!=0) res[0][15]=a33;
  a39=(1./a39);
  if (res[0]!=0) res[0][16]=a39;
  a40=(1./a40);
  if (res[0]!=0) res[0][17]=a40;
  a41=(1./a41);
  if (res[0]!=0) res[0][18]=a41;
  a42=(1./a42);
  if (res[0]!=0) res[0][19]=a42;
  a20=(1./a20);
  if (res[0]!=0) res[0][20]=a20;
  a25=(a25/a27);
  a25=(a25/a27);
  a22=(a22*a25);
  a30=(a30-a22);
  a30=(a30/a34);
  a29=(a29*a30);
  a36=(a36*a25);
  a29=(a29-a36);
  a23=(a23*a25);
  a28=(a28-a23);
  a12=(a12*a30);
  a28=(a28-a12);
  a28=(a28/a26);
  a21=(a21*a28);
  a29=(a29-a21);
  a29=(a29/a00);
  a01=(a01*a28);
  a01=(a29+a01);
  a10=(a10*a30);
  a01=(a01-a10);
  a24=(a24*a25);
  a01=(a01+a24);
  a01=(1./a01);
  if (res[0]!=0) res[0][21]=a01;
  a02=(a02*a28);
  a02=(a29+a02);
  a11=(a11*a30);
  a02=(a02-a11);
  a02=(a02-a24);
  a02=(1./a02);
  if (res[0]!=0) res[0][22]=a02;
  a04=(a04*a28);
  a04=(a29+a04);
  a13=(a13*a30);
  a04=(a04-a13);
  a04=(a04-a24);
  a04=(1./a04);
  if (res[0]!=0) res[0][23]=a04;
  a05=(a05*a28);
  a05=(a29+a05);
  a14=(a14*a30);
  a05=(a05-a14);
  a05=(a05+a24);
  a05=(1./a05);
  if (res[0]!=0) res[0][24]=a05;
  a06=(a06*a28);
  a06=(a29+a06);
  a15=(a15*a30);
  a06=(a06-a15);
  a06=(a06+a24);
  a06=(1./a06);
  if (res[0]!=0) res[0][25]=a06;
  a07=(a07*a28);
  a07=(a29+a07);
  a16=(a16*a30);
  a07=(a07-a16);
  a07=(a07-a24);
  a07=(1./a07);
  if (res[0]!=0) res[0][26]=a07;
  a08=(a08*a28);
  a08=(a29+a08);
  a17=(a17*a30);
  a08=(a08-a17);
  a08=(a08-a24);
  a08=(1./a08);
  if (res[0]!=0) res[0][27]=a08;
  a09=(a09*a28);
  a29=(a29+a09);
  a18=(a18*a30);
  a29=(a29-a18);
  a29=(a29+a24);
  a29=(1./a29);
  if (res[0]!=0) res[0][28]=a29;
  a19=sqrt(a19);
  a19=(1./a19);
  if (res[0]!=0) res[0][29]=a19;
  a19=arg[0]? arg[0][44] : 0;
  a19=(1./a19);
  if (res[0]!=0) res[0][30]=a19;
  a19=arg[0]? arg[0][40] : 0;
  a19=(1./a19);
  if (res[0]!=0) res[0][31]=a19;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_controller_reciprocals_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_controller_reciprocals_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_controller_reciprocals_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_paper_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_ground:(x[37])->(x_ground[37]) */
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
  a1=arg[0]? arg[0][25] : 0;
  if (res[0]!=0) res[0][25]=a1;
  a1=arg[0]? arg[0][26] : 0;
  if (res[0]!=0) res[0][26]=a1;
  a1=arg[0]? arg[0][27] : 0;
  if (res[0]!=0) res[0][27]=a1;
  a1=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][28]=a1;
  a1=arg[0]? arg[0][29] : 0;
  if (res[0]!=0) res[0][29]=a1;
  a1=arg[0]? arg[0][30] : 0;
  if (res[0]!=0) res[0][30]=a1;
  a1=arg[0]? arg[0][31] : 0;
  if (res[0]!=0) res[0][31]=a1;
  a1=arg[0]? arg[0][32] : 0;
  if (res[0]!=0) res[0][32]=a1;
  a1=arg[0]? arg[0][33] : 0;
  if (res[0]!=0) res[0][33]=a1;
  a1=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][34]=a1;
  a1=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][35]=a1;
  a1=arg[0]? arg[0][36] : 0;
  if (res[0]!=0) res[0][36]=a1;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_ground_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_ground_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_ground_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_ground_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_ground_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_paper_kernel_ground_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_dynamics_setup:(i0[47])->(o0[14]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][46] : 0;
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
  a03=arg[0]? arg[0][43] : 0;
  a03=casadi_sq(a03);
  if (res[0]!=0) res[0][8]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][9]=a01;
  a08=(1./a08);
  if (res[0]!=0) res[0][10]=a08;
  a08=arg[0]? arg[0][36] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][11]=a08;
  a08=arg[0]? arg[0][38] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][12]=a08;
  a08=arg[0]? arg[0][45] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][13]=a08;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_dynamics_setup_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_dynamics_setup_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_dynamics_fast:(i0[37],i1[8],i2[3],i3[47],i4[14])->(o0[37]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[0]? arg[0][13] : 0;
  a01=casadi_sq(a00);
  a02=arg[3]? arg[3][34] : 0;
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
  a10=arg[0]? arg[0][20] : 0;
  a11=casadi_sq(a10);
  a12=(a11*a06);
  a08=(a08+a12);
  a12=arg[0]? arg[0][14] : 0;
  a13=casadi_sq(a12);
  a14=(a06*a13);
  a08=(a08+a14);
  a14=arg[0]? arg[0][15] : 0;
  a15=casadi_sq(a14);
  a16=(a06*a15);
  a08=(a08+a16);
  a16=arg[0]? arg[0][16] : 0;
  a17=casadi_sq(a16);
  a18=(a06*a17);
  a08=(a08+a18);
  a18=arg[0]? arg[0][17] : 0;
  a19=casadi_sq(a18);
  a20=(a06*a19);
  a08=(a08+a20);
  a20=arg[0]? arg[0][18] : 0;
  a21=casadi_sq(a20);
  a22=(a06*a21);
  a08=(a08+a22);
  a22=arg[0]? arg[0][19] : 0;
  a23=casadi_sq(a22);
  a06=(a06*a23);
  a08=(a08+a06);
  a06=arg[4]? arg[4][9] : 0;
  a08=(a08*a06);
  if (res[0]!=0) res[0][3]=a08;
  a08=(2.*a05);
  a08=(a08*a09);
  a04=(a04*a07);
  a08=(a08-a04);
  a08=(a02*a08);
  a04=(a01*a08);
  a24=(a11*a08);
  a04=(a04+a24);
  a24=(a08*a13);
  a04=(a04+a24);
  a24=(a08*a15);
  a04=(a04+a24);
  a24=(a08*a17);
  a04=(a04+a24);
  a24=(a08*a19);
  a04=(a04+a24);
  a24=(a08*a21);
  a04=(a04+a24);
  a08=(a08*a23);
  a04=(a04+a08);
  a04=(a04*a06);
  if (res[0]!=0) res[0][4]=a04;
  a04=1.;
  a08=-2.;
  a24=casadi_sq(a07);
  a24=(a08*a24);
  a04=(a04+a24);
  a24=casadi_sq(a05);
  a08=(a08*a24);
  a04=(a04+a08);
  a04=(a02*a04);
  a08=(a01*a04);
  a24=(a11*a04);
  a08=(a08+a24);
  a24=(a04*a13);
  a08=(a08+a24);
  a24=(a04*a15);
  a08=(a08+a24);
  a24=(a04*a17);
  a08=(a08+a24);
  a24=(a04*a19);
  a08=(a08+a24);
  a24=(a04*a21);
  a08=(a08+a24);
  a04=(a04*a23);
  a08=(a08+a04);
  a04=arg[4]? arg[4][0] : 0;
  a08=(a08-a04);
  a08=(a08*a06);
  if (res[0]!=0) res[0][5]=a08;
  a08=5.0000000000000000e-01;
  a06=arg[0]? arg[0][10] : 0;
  a04=(a08*a06);
  a24=(a04*a07);
  a25=(a08*a05);
  a26=arg[0]? arg[0][11] : 0;
  a27=(a25*a26);
  a24=(a24+a27);
  a27=(a08*a09);
  a28=arg[0]? arg[0][12] : 0;
  a29=(a27*a28);
  a24=(a24+a29);
  a24=(-a24);
  if (res[0]!=0) res[0][6]=a24;
  a24=(a04*a03);
  a25=(a25*a28);
  a24=(a24+a25);
  a27=(a27*a26);
  a24=(a24-a27);
  if (res[0]!=0) res[0][7]=a24;
  a09=(a04*a09);
  a03=(a08*a03);
  a24=(a03*a26);
  a09=(a09+a24);
  a08=(a08*a07);
  a07=(a08*a28);
  a09=(a09-a07);
  if (res[0]!=0) res[0][8]=a09;
  a03=(a03*a28);
  a08=(a08*a26);
  a03=(a03+a08);
  a04=(a04*a05);
  a03=(a03-a04);
  if (res[0]!=0) res[0][9]=a03;
  a03=arg[4]? arg[4][1] : 0;
  a04=arg[3]? arg[3][35] : 0;
  a05=(a01*a04);
  a08=(a17*a04);
  a09=(a05+a08);
  a07=(a19*a04);
  a09=(a09+a07);
  a24=(a11*a04);
  a09=(a09+a24);
  a27=(a13*a04);
  a09=(a09-a27);
  a25=(a15*a04);
  a09=(a09-a25);
  a29=(a21*a04);
  a09=(a09-a29);
  a04=(a23*a04);
  a09=(a09-a04);
  a30=arg[3]? arg[3][1] : 0;
  a30=(a30*a06);
  a31=arg[3]? arg[3][4] : 0;
  a32=(a31*a26);
  a30=(a30+a32);
  a32=arg[3]? arg[3][5] : 0;
  a33=(a32*a28);
  a30=(a30+a33);
  a33=(a30*a26);
  a09=(a09+a33);
  a31=(a31*a06);
  a33=arg[3]? arg[3][2] : 0;
  a33=(a33*a26);
  a31=(a31+a33);
  a33=arg[3]? arg[3][6] : 0;
  a34=(a33*a28);
  a31=(a31+a34);
  a34=(a31*a06);
  a09=(a09-a34);
  a34=(a03*a09);
  a35=arg[4]? arg[4][2] : 0;
  a32=(a32*a06);
  a33=(a33*a26);
  a32=(a32+a33);
  a33=arg[3]? arg[3][3] : 0;
  a33=(a33*a28);
  a32=(a32+a33);
  a33=(a32*a06);
  a36=(a01*a02);
  a37=arg[3]? arg[3][7] : 0;
  a37=(a36*a37);
  a33=(a33-a37);
  a37=(a13*a02);
  a38=arg[3]? arg[3][8] : 0;
  a38=(a37*a38);
  a33=(a33-a38);
  a38=(a15*a02);
  a39=arg[3]? arg[3][9] : 0;
  a39=(a38*a39);
  a33=(a33-a39);
  a39=(a17*a02);
  a40=arg[3]? arg[3][10] : 0;
  a40=(a39*a40);
  a33=(a33-a40);
  a40=(a19*a02);
  a41=arg[3]? arg[3][11] : 0;
  a41=(a40*a41);
  a33=(a33-a41);
  a41=(a21*a02);
  a42=arg[3]? arg[3][12] : 0;
  a42=(a41*a42);
  a33=(a33-a42);
  a42=(a23*a02);
  a43=arg[3]? arg[3][13] : 0;
  a43=(a42*a43);
  a33=(a33-a43);
  a02=(a11*a02);
  a43=arg[3]? arg[3][14] : 0;
  a43=(a02*a43);
  a33=(a33-a43);
  a30=(a30*a28);
  a33=(a33-a30);
  a30=arg[3]? arg[3][36] : 0;
  a43=(a30*a06);
  a44=(a43*a00);
  a33=(a33-a44);
  a44=(a43*a16);
  a33=(a33-a44);
  a44=(a43*a18);
  a33=(a33-a44);
  a43=(a43*a10);
  a33=(a33-a43);
  a43=(a30*a12);
  a43=(a43*a06);
  a33=(a33+a43);
  a43=(a30*a14);
  a43=(a43*a06);
  a33=(a33+a43);
  a43=(a30*a20);
  a43=(a43*a06);
  a33=(a33+a43);
  a43=(a30*a22);
  a43=(a43*a06);
  a33=(a33+a43);
  a43=(a35*a33);
  a34=(a34+a43);
  a31=(a31*a28);
  a30=(a30*a26);
  a28=(a30*a00);
  a31=(a31+a28);
  a28=(a30*a16);
  a31=(a31+a28);
  a28=(a30*a18);
  a31=(a31+a28);
  a28=(a30*a10);
  a31=(a31+a28);
  a28=arg[3]? arg[3][15] : 0;
  a36=(a36*a28);
  a31=(a31+a36);
  a36=arg[3]? arg[3][16] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a37=arg[3]? arg[3][17] : 0;
  a38=(a38*a37);
  a31=(a31+a38);
  a38=arg[3]? arg[3][18] : 0;
  a39=(a39*a38);
  a31=(a31+a39);
  a39=arg[3]? arg[3][19] : 0;
  a40=(a40*a39);
  a31=(a31+a40);
  a40=arg[3]? arg[3][20] : 0;
  a41=(a41*a40);
  a31=(a31+a41);
  a41=arg[3]? arg[3][21] : 0;
  a42=(a42*a41);
  a31=(a31+a42);
  a42=arg[3]? arg[3][22] : 0;
  a02=(a02*a42);
  a31=(a31+a02);
  a32=(a32*a26);
  a31=(a31-a32);
  a32=(a30*a12);
  a31=(a31-a32);
  a32=(a30*a14);
  a31=(a31-a32);
  a32=(a30*a20);
  a31=(a31-a32);
  a30=(a30*a22);
  a31=(a31-a30);
  a30=arg[4]? arg[4][3] : 0;
  a30=(a31*a30);
  a34=(a34+a30);
  a30=arg[4]? arg[4][10] : 0;
  a34=(a34*a30);
  if (res[0]!=0) res[0][10]=a34;
  a35=(a31*a35);
  a34=arg[4]? arg[4][5] : 0;
  a32=(a09*a34);
  a35=(a35+a32);
  a32=arg[4]? arg[4][6] : 0;
  a32=(a33*a32);
  a35=(a35+a32);
  a35=(a35*a30);
  if (res[0]!=0) res[0][11]=a35;
  a31=(a31*a03);
  a33=(a33*a34);
  a31=(a31+a33);
  a33=arg[4]? arg[4][7] : 0;
  a09=(a09*a33);
  a31=(a31+a09);
  a31=(a31*a30);
  if (res[0]!=0) res[0][12]=a31;
  a31=arg[0]? arg[0][21] : 0;
  a30=arg[3]? arg[3][40] : 0;
  a09=(a31*a30);
  a09=(a09-a05);
  a05=arg[3]? arg[3][41] : 0;
  a33=(a05*a00);
  a09=(a09-a33);
  a33=arg[3]? arg[3][42] : 0;
  a34=(a33*a00);
  a03=arg[4]? arg[4][8] : 0;
  a01=(a01+a03);
  a01=sqrt(a01);
  a34=(a34/a01);
  a09=(a09-a34);
  a34=arg[4]? arg[4][11] : 0;
  a09=(a09*a34);
  if (res[0]!=0) res[0][13]=a09;
  a09=arg[0]? arg[0][22] : 0;
  a01=(a09*a30);
  a01=(a01-a27);
  a27=(a05*a12);
  a01=(a01-a27);
  a27=(a33*a12);
  a13=(a13+a03);
  a13=sqrt(a13);
  a27=(a27/a13);
  a01=(a01-a27);
  a01=(a01*a34);
  if (res[0]!=0) res[0][14]=a01;
  a01=arg[0]? arg[0][23] : 0;
  a27=(a01*a30);
  a27=(a27-a25);
  a25=(a05*a14);
  a27=(a27-a25);
  a25=(a33*a14);
  a15=(a15+a03);
  a15=sqrt(a15);
  a25=(a25/a15);
  a27=(a27-a25);
  a27=(a27*a34);
  if (res[0]!=0) res[0][15]=a27;
  a27=arg[0]? arg[0][24] : 0;
  a25=(a27*a30);
  a25=(a25-a08);
  a08=(a05*a16);
  a25=(a25-a08);
  a08=(a33*a16);
  a17=(a03+a17);
  a17=sqrt(a17);
  a08=(a08/a17);
  a25=(a25-a08);
  a25=(a25*a34);
  if (res[0]!=0) res[0][16]=a25;
  a25=arg[0]? arg[0][25] : 0;
  a08=(a25*a30);
  a08=(a08-a07);
  a07=(a05*a18);
  a08=(a08-a07);
  a07=(a33*a18);
  a19=(a03+a19);
  a19=sqrt(a19);
  a07=(a07/a19);
  a08=(a08-a07);
  a08=(a08*a34);
  if (res[0]!=0) res[0][17]=a08;
  a08=arg[0]? arg[0][26] : 0;
  a07=(a08*a30);
  a07=(a07-a29);
  a29=(a05*a20);
  a07=(a07-a29);
  a29=(a33*a20);
  a21=(a03+a21);
  a21=sqrt(a21);
  a29=(a29/a21);
  a07=(a07-a29);
  a07=(a07*a34);
  if (res[0]!=0) res[0][18]=a07;
  a07=arg[0]? arg[0][27] : 0;
  a29=(a07*a30);
  a29=(a29-a04);
  a04=(a05*a22);
  a29=(a29-a04);
  a04=(a33*a22);
  a23=(a03+a23);
  a23=sqrt(a23);
  a04=(a04/a23);
  a29=(a29-a04);
  a29=(a29*a34);
  if (res[0]!=0) res[0][19]=a29;
  a29=arg[0]? arg[0][28] : 0;
  a30=(a29*a30);
  a30=(a30-a24);
  a05=(a05*a10);
  a30=(a30-a05);
  a33=(a33*a10);
  a11=(a11+a03);
  a11=sqrt(a11);
  a33=(a33/a11);
  a30=(a30-a33);
  a30=(a30*a34);
  if (res[0]!=0) res[0][20]=a30;
  a30=arg[0]? arg[0][29] : 0;
  a34=arg[3]? arg[3][37] : 0;
  a31=(a34*a31);
  a31=(a30-a31);
  a33=arg[3]? arg[3][39] : 0;
  a00=(a33*a00);
  a31=(a31-a00);
  a00=arg[4]? arg[4][12] : 0;
  a31=(a31*a00);
  if (res[0]!=0) res[0][21]=a31;
  a31=arg[0]? arg[0][30] : 0;
  a09=(a34*a09);
  a09=(a31-a09);
  a12=(a33*a12);
  a09=(a09-a12);
  a09=(a09*a00);
  if (res[0]!=0) res[0][22]=a09;
  a09=arg[0]? arg[0][31] : 0;
  a01=(a34*a01);
  a01=(a09-a01);
  a14=(a33*a14);
  a01=(a01-a14);
  a01=(a01*a00);
  if (res[0]!=0) res[0][23]=a01;
  a01=arg[0]? arg[0][32] : 0;
  a27=(a34*a27);
  a27=(a01-a27);
  a16=(a33*a16);
  a27=(a27-a16);
  a27=(a27*a00);
  if (res[0]!=0) res[0][24]=a27;
  a27=arg[0]? arg[0][33] : 0;
  a25=(a34*a25);
  a25=(a27-a25);
  a18=(a33*a18);
  a25=(a25-a18);
  a25=(a25*a00);
  if (res[0]!=0) res[0][25]=a25;
  a25=arg[0]? arg[0][34] : 0;
  a08=(a34*a08);
  a08=(a25-a08);
  a20=(a33*a20);
  a08=(a08-a20);
  a08=(a08*a00);
  if (res[0]!=0) res[0][26]=a08;
  a08=arg[0]? arg[0][35] : 0;
  a07=(a34*a07);
  a07=(a08-a07);
  a22=(a33*a22);
  a07=(a07-a22);
  a07=(a07*a00);
  if (res[0]!=0) res[0][27]=a07;
  a07=arg[0]? arg[0][36] : 0;
  a34=(a34*a29);
  a34=(a07-a34);
  a33=(a33*a10);
  a34=(a34-a33);
  a34=(a34*a00);
  if (res[0]!=0) res[0][28]=a34;
  a34=arg[3]? arg[3][44] : 0;
  a00=arg[1]? arg[1][0] : 0;
  a00=(a34*a00);
  a00=(a00-a30);
  a30=arg[4]? arg[4][13] : 0;
  a00=(a00*a30);
  if (res[0]!=0) res[0][29]=a00;
  a00=arg[1]? arg[1][1] : 0;
  a00=(a34*a00);
  a00=(a00-a31);
  a00=(a00*a30);
  if (res[0]!=0) res[0][30]=a00;
  a00=arg[1]? arg[1][2] : 0;
  a00=(a34*a00);
  a00=(a00-a09);
  a00=(a00*a30);
  if (res[0]!=0) res[0][31]=a00;
  a00=arg[1]? arg[1][3] : 0;
  a00=(a34*a00);
  a00=(a00-a01);
  a00=(a00*a30);
  if (res[0]!=0) res[0][32]=a00;
  a00=arg[1]? arg[1][4] : 0;
  a00=(a34*a00);
  a00=(a00-a27);
  a00=(a00*a30);
  if (res[0]!=0) res[0][33]=a00;
  a00=arg[1]? arg[1][5] : 0;
  a00=(a34*a00);
  a00=(a00-a25);
  a00=(a00*a30);
  if (res[0]!=0) res[0][34]=a00;
  a00=arg[1]? arg[1][6] : 0;
  a00=(a34*a00);
  a00=(a00-a08);
  a00=(a00*a30);
  if (res[0]!=0) res[0][35]=a00;
  a00=arg[1]? arg[1][7] : 0;
  a34=(a34*a00);
  a34=(a34-a07);
  a34=(a34*a30);
  if (res[0]!=0) res[0][36]=a34;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_dynamics_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_dynamics_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_dynamics_fast_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_dynamics_fast_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_dynamics_fast_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_dynamics_fast_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_dynamics_fast_n_in(void) { return 5;}

casadi_int octo_coax_x8_paper_paper_kernel_dynamics_fast_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_dynamics_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_dynamics_fast_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_dynamics_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_dynamics_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s6;
    case 2: return casadi_s8;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_dynamics_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_dynamics_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_dynamics_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_controller_setup:(i0[47],i1[16])->(o0[131]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][46] : 0;
  a00=(a00*a01);
  if (res[0]!=0) res[0][0]=a00;
  a00=5.0000000000000000e-01;
  a01=arg[1]? arg[1][15] : 0;
  a00=(a00<a01);
  if (res[0]!=0) res[0][1]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][2]=a00;
  a00=8.;
  a01=arg[1]? arg[1][14] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][3]=a02;
  a02=64.;
  a03=arg[0]? arg[0][15] : 0;
  a04=arg[0]? arg[0][16] : 0;
  a05=(a03+a04);
  a06=arg[0]? arg[0][17] : 0;
  a05=(a05+a06);
  a07=arg[0]? arg[0][18] : 0;
  a05=(a05+a07);
  a08=arg[0]? arg[0][19] : 0;
  a05=(a05+a08);
  a09=arg[0]? arg[0][20] : 0;
  a05=(a05+a09);
  a10=arg[0]? arg[0][21] : 0;
  a05=(a05+a10);
  a11=arg[0]? arg[0][22] : 0;
  a05=(a05+a11);
  a12=casadi_sq(a05);
  a02=(a02+a12);
  a12=arg[0]? arg[0][7] : 0;
  a13=arg[0]? arg[0][8] : 0;
  a14=(a12+a13);
  a15=arg[0]? arg[0][9] : 0;
  a14=(a14+a15);
  a16=arg[0]? arg[0][10] : 0;
  a14=(a14+a16);
  a17=arg[0]? arg[0][11] : 0;
  a14=(a14+a17);
  a18=arg[0]? arg[0][12] : 0;
  a14=(a14+a18);
  a19=arg[0]? arg[0][13] : 0;
  a14=(a14+a19);
  a20=arg[0]? arg[0][14] : 0;
  a14=(a14+a20);
  a21=casadi_sq(a14);
  a02=(a02+a21);
  a02=sqrt(a02);
  a00=(a00/a02);
  a21=arg[0]? arg[0][35] : 0;
  a22=arg[0]? arg[0][34] : 0;
  a23=(a21/a22);
  a24=(a03*a23);
  a25=(a04*a23);
  a24=(a24-a25);
  a25=(a06*a23);
  a24=(a24-a25);
  a25=(a07*a23);
  a24=(a24+a25);
  a25=(a08*a23);
  a24=(a24+a25);
  a25=(a09*a23);
  a24=(a24-a25);
  a25=(a10*a23);
  a24=(a24-a25);
  a25=(a11*a23);
  a24=(a24+a25);
  a25=(a05/a02);
  a26=(a24*a25);
  a27=(a13*a23);
  a28=(a12*a23);
  a27=(a27-a28);
  a28=(a15*a23);
  a27=(a27+a28);
  a28=(a16*a23);
  a27=(a27-a28);
  a28=(a17*a23);
  a27=(a27-a28);
  a28=(a18*a23);
  a27=(a27+a28);
  a28=(a19*a23);
  a27=(a27+a28);
  a28=(a20*a23);
  a27=(a27-a28);
  a28=(a14/a02);
  a29=(a27*a28);
  a26=(a26-a29);
  a29=(a26*a00);
  a30=(a26*a25);
  a24=(a24-a30);
  a30=casadi_sq(a03);
  a31=casadi_sq(a04);
  a30=(a30+a31);
  a31=casadi_sq(a06);
  a30=(a30+a31);
  a31=casadi_sq(a07);
  a30=(a30+a31);
  a31=casadi_sq(a08);
  a30=(a30+a31);
  a31=casadi_sq(a09);
  a30=(a30+a31);
  a31=casadi_sq(a10);
  a30=(a30+a31);
  a31=casadi_sq(a11);
  a30=(a30+a31);
  a31=(a05*a00);
  a32=(a30*a25);
  a31=(a31+a32);
  a32=(a12*a03);
  a33=(a13*a04);
  a32=(a32+a33);
  a33=(a15*a06);
  a32=(a32+a33);
  a33=(a16*a07);
  a32=(a32+a33);
  a33=(a17*a08);
  a32=(a32+a33);
  a33=(a18*a09);
  a32=(a32+a33);
  a33=(a19*a10);
  a32=(a32+a33);
  a33=(a20*a11);
  a32=(a32+a33);
  a33=(a32*a28);
  a31=(a31+a33);
  a33=(a31*a25);
  a30=(a30-a33);
  a33=(a31*a00);
  a05=(a05-a33);
  a33=casadi_sq(a05);
  a34=casadi_sq(a30);
  a33=(a33+a34);
  a34=(a31*a28);
  a34=(a34-a32);
  a32=casadi_sq(a34);
  a33=(a33+a32);
  a32=(a23*a03);
  a35=(a23*a04);
  a32=(a32-a35);
  a35=(a23*a06);
  a32=(a32-a35);
  a35=(a23*a07);
  a32=(a32+a35);
  a35=(a23*a08);
  a32=(a32+a35);
  a35=(a23*a09);
  a32=(a32-a35);
  a35=(a23*a10);
  a32=(a32-a35);
  a35=(a23*a11);
  a32=(a32+a35);
  a35=casadi_sq(a32);
  a33=(a33+a35);
  a33=sqrt(a33);
  a30=(a30/a33);
  a35=(a24*a30);
  a05=(a05/a33);
  a36=(a29*a05);
  a35=(a35-a36);
  a36=(a26*a28);
  a27=(a27+a36);
  a34=(a34/a33);
  a36=(a27*a34);
  a35=(a35+a36);
  a36=3.;
  a37=casadi_sq(a23);
  a36=(a36*a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a32=(a32/a33);
  a37=(a36*a32);
  a35=(a35+a37);
  a37=(a35*a05);
  a29=(a29+a37);
  a37=(a35*a30);
  a24=(a24-a37);
  a37=(a14*a00);
  a38=(a03*a12);
  a39=(a04*a13);
  a38=(a38+a39);
  a39=(a06*a15);
  a38=(a38+a39);
  a39=(a07*a16);
  a38=(a38+a39);
  a39=(a08*a17);
  a38=(a38+a39);
  a39=(a09*a18);
  a38=(a38+a39);
  a39=(a10*a19);
  a38=(a38+a39);
  a39=(a11*a20);
  a38=(a38+a39);
  a39=(a38*a25);
  a37=(a37+a39);
  a39=casadi_sq(a12);
  a40=casadi_sq(a13);
  a39=(a39+a40);
  a40=casadi_sq(a15);
  a39=(a39+a40);
  a40=casadi_sq(a16);
  a39=(a39+a40);
  a40=casadi_sq(a17);
  a39=(a39+a40);
  a40=casadi_sq(a18);
  a39=(a39+a40);
  a40=casadi_sq(a19);
  a39=(a39+a40);
  a40=casadi_sq(a20);
  a39=(a39+a40);
  a40=(a39*a28);
  a37=(a37+a40);
  a40=(a37*a25);
  a40=(a40-a38);
  a38=(a37*a00);
  a38=(a38-a14);
  a14=(a38*a05);
  a41=(a40*a30);
  a14=(a14+a41);
  a41=(a37*a28);
  a39=(a39-a41);
  a41=(a39*a34);
  a14=(a14+a41);
  a41=(a23*a13);
  a42=(a23*a12);
  a41=(a41-a42);
  a42=(a23*a15);
  a41=(a41+a42);
  a42=(a23*a16);
  a41=(a41-a42);
  a42=(a23*a17);
  a41=(a41-a42);
  a42=(a23*a18);
  a41=(a41+a42);
  a42=(a23*a19);
  a41=(a41+a42);
  a42=(a23*a20);
  a41=(a41-a42);
  a42=(a41*a32);
  a14=(a14+a42);
  a42=(a14*a30);
  a40=(a40-a42);
  a42=(a14*a05);
  a38=(a38-a42);
  a42=casadi_sq(a38);
  a43=casadi_sq(a40);
  a42=(a42+a43);
  a43=(a14*a34);
  a39=(a39-a43);
  a43=casadi_sq(a39);
  a42=(a42+a43);
  a43=(a14*a32);
  a41=(a41-a43);
  a43=casadi_sq(a41);
  a42=(a42+a43);
  a42=sqrt(a42);
  a40=(a40/a42);
  a43=(a24*a40);
  a38=(a38/a42);
  a44=(a29*a38);
  a43=(a43-a44);
  a44=(a35*a34);
  a27=(a27-a44);
  a39=(a39/a42);
  a44=(a27*a39);
  a43=(a43+a44);
  a44=(a35*a32);
  a36=(a36-a44);
  a41=(a41/a42);
  a44=(a36*a41);
  a43=(a43+a44);
  a44=(a43*a38);
  a29=(a29+a44);
  a44=casadi_sq(a29);
  a45=(a43*a40);
  a24=(a24-a45);
  a45=casadi_sq(a24);
  a44=(a44+a45);
  a45=(a43*a39);
  a27=(a27-a45);
  a45=casadi_sq(a27);
  a44=(a44+a45);
  a45=(a43*a41);
  a36=(a36-a45);
  a45=casadi_sq(a36);
  a44=(a44+a45);
  a44=sqrt(a44);
  a29=(a29/a44);
  a29=(a29/a44);
  a45=(a26*a29);
  a00=(a00+a45);
  a45=(a43*a29);
  a38=(a38+a45);
  a38=(a38/a42);
  a45=(a37*a38);
  a00=(a00+a45);
  a45=(a35*a29);
  a05=(a05+a45);
  a45=(a14*a38);
  a05=(a05-a45);
  a05=(a05/a33);
  a45=(a31*a05);
  a00=(a00-a45);
  a00=(a00/a02);
  a45=(a03*a05);
  a45=(a00+a45);
  a46=(a12*a38);
  a45=(a45-a46);
  a29=(a23*a29);
  a45=(a45-a29);
  if (res[0]!=0) res[0][4]=a45;
  a46=arg[1]? arg[1][11] : 0;
  a46=(-a46);
  if (res[0]!=0) res[0][5]=a46;
  if (res[0]!=0) res[0][6]=a25;
  if (res[0]!=0) res[0][7]=a28;
  a24=(a24/a44);
  if (res[0]!=0) res[0][8]=a24;
  a27=(a27/a44);
  if (res[0]!=0) res[0][9]=a27;
  if (res[0]!=0) res[0][10]=a44;
  if (res[0]!=0) res[0][11]=a26;
  if (res[0]!=0) res[0][12]=a40;
  if (res[0]!=0) res[0][13]=a39;
  if (res[0]!=0) res[0][14]=a43;
  if (res[0]!=0) res[0][15]=a42;
  if (res[0]!=0) res[0][16]=a37;
  if (res[0]!=0) res[0][17]=a30;
  if (res[0]!=0) res[0][18]=a34;
  if (res[0]!=0) res[0][19]=a35;
  if (res[0]!=0) res[0][20]=a14;
  if (res[0]!=0) res[0][21]=a33;
  if (res[0]!=0) res[0][22]=a31;
  if (res[0]!=0) res[0][23]=a02;
  if (res[0]!=0) res[0][24]=a23;
  a34=9.9999999999999998e-13;
  a30=casadi_fmax(a45,a34);
  if (res[0]!=0) res[0][25]=a30;
  a39=(a04*a05);
  a39=(a00+a39);
  a40=(a13*a38);
  a39=(a39-a40);
  a39=(a39+a29);
  a40=casadi_fmax(a39,a34);
  if (res[0]!=0) res[0][26]=a40;
  a27=(a06*a05);
  a27=(a00+a27);
  a24=(a15*a38);
  a27=(a27-a24);
  a27=(a27+a29);
  a24=casadi_fmax(a27,a34);
  if (res[0]!=0) res[0][27]=a24;
  a28=(a07*a05);
  a28=(a00+a28);
  a25=(a16*a38);
  a28=(a28-a25);
  a28=(a28-a29);
  a25=casadi_fmax(a28,a34);
  if (res[0]!=0) res[0][28]=a25;
  a46=(a08*a05);
  a46=(a00+a46);
  a47=(a17*a38);
  a46=(a46-a47);
  a46=(a46-a29);
  a47=casadi_fmax(a46,a34);
  if (res[0]!=0) res[0][29]=a47;
  a48=(a09*a05);
  a48=(a00+a48);
  a49=(a18*a38);
  a48=(a48-a49);
  a48=(a48+a29);
  a49=casadi_fmax(a48,a34);
  if (res[0]!=0) res[0][30]=a49;
  a50=(a10*a05);
  a50=(a00+a50);
  a51=(a19*a38);
  a50=(a50-a51);
  a50=(a50+a29);
  a51=casadi_fmax(a50,a34);
  if (res[0]!=0) res[0][31]=a51;
  a05=(a11*a05);
  a00=(a00+a05);
  a38=(a20*a38);
  a00=(a00-a38);
  a00=(a00-a29);
  a29=casadi_fmax(a00,a34);
  if (res[0]!=0) res[0][32]=a29;
  a38=(a01/a30);
  if (res[0]!=0) res[0][33]=a38;
  a38=(a01/a40);
  if (res[0]!=0) res[0][34]=a38;
  a38=(a01/a24);
  if (res[0]!=0) res[0][35]=a38;
  a38=(a01/a25);
  if (res[0]!=0) res[0][36]=a38;
  a38=(a01/a47);
  if (res[0]!=0) res[0][37]=a38;
  a38=(a01/a49);
  if (res[0]!=0) res[0][38]=a38;
  a38=(a01/a51);
  if (res[0]!=0) res[0][39]=a38;
  a01=(a01/a29);
  if (res[0]!=0) res[0][40]=a01;
  a01=casadi_fabs(a45);
  a01=(a34<a01);
  if (res[0]!=0) res[0][41]=a01;
  a01=(!a01);
  a38=-1.0000000000000000e+30;
  a05=(a01?a38:0);
  if (res[0]!=0) res[0][42]=a05;
  if (res[0]!=0) res[0][43]=a39;
  a05=casadi_fabs(a39);
  a05=(a34<a05);
  if (res[0]!=0) res[0][44]=a05;
  a05=(!a05);
  if (res[0]!=0) res[0][45]=a05;
  if (res[0]!=0) res[0][46]=a27;
  a05=casadi_fabs(a27);
  a05=(a34<a05);
  if (res[0]!=0) res[0][47]=a05;
  a05=(!a05);
  if (res[0]!=0) res[0][48]=a05;
  if (res[0]!=0) res[0][49]=a28;
  a05=casadi_fabs(a28);
  a05=(a34<a05);
  if (res[0]!=0) res[0][50]=a05;
  a05=(!a05);
  if (res[0]!=0) res[0][51]=a05;
  if (res[0]!=0) res[0][52]=a46;
  a05=casadi_fabs(a46);
  a05=(a34<a05);
  if (res[0]!=0) res[0][53]=a05;
  a05=(!a05);
  if (res[0]!=0) res[0][54]=a05;
  if (res[0]!=0) res[0][55]=a48;
  a05=casadi_fabs(a48);
  a05=(a34<a05);
  if (res[0]!=0) res[0][56]=a05;
  a05=(!a05);
  if (res[0]!=0) res[0][57]=a05;
  if (res[0]!=0) res[0][58]=a50;
  a05=casadi_fabs(a50);
  a05=(a34<a05);
  if (res[0]!=0) res[0][59]=a05;
  a05=(!a05);
  if (res[0]!=0) res[0][60]=a05;
  if (res[0]!=0) res[0][61]=a00;
  a05=casadi_fabs(a00);
  a05=(a34<a05);
  if (res[0]!=0) res[0][62]=a05;
  a05=(!a05);
  if (res[0]!=0) res[0][63]=a05;
  a05=1.0000000000000000e+30;
  a01=(a01?a05:0);
  if (res[0]!=0) res[0][64]=a01;
  a01=arg[1]? arg[1][12] : 0;
  a01=(-a01);
  if (res[0]!=0) res[0][65]=a01;
  a01=arg[1]? arg[1][13] : 0;
  a01=(-a01);
  if (res[0]!=0) res[0][66]=a01;
  a36=(a36/a44);
  a36=(a36/a44);
  a43=(a43*a36);
  a41=(a41-a43);
  a41=(a41/a42);
  a37=(a37*a41);
  a26=(a26*a36);
  a37=(a37-a26);
  a35=(a35*a36);
  a32=(a32-a35);
  a14=(a14*a41);
  a32=(a32-a14);
  a32=(a32/a33);
  a31=(a31*a32);
  a37=(a37-a31);
  a37=(a37/a02);
  a03=(a03*a32);
  a03=(a37+a03);
  a12=(a12*a41);
  a03=(a03-a12);
  a23=(a23*a36);
  a03=(a03+a23);
  if (res[0]!=0) res[0][67]=a03;
  a36=casadi_fabs(a03);
  a36=(a34<a36);
  if (res[0]!=0) res[0][68]=a36;
  a36=(!a36);
  a38=(a36?a38:0);
  if (res[0]!=0) res[0][69]=a38;
  a04=(a04*a32);
  a04=(a37+a04);
  a13=(a13*a41);
  a04=(a04-a13);
  a04=(a04-a23);
  if (res[0]!=0) res[0][70]=a04;
  a13=casadi_fabs(a04);
  a13=(a34<a13);
  if (res[0]!=0) res[0][71]=a13;
  a13=(!a13);
  if (res[0]!=0) res[0][72]=a13;
  a06=(a06*a32);
  a06=(a37+a06);
  a15=(a15*a41);
  a06=(a06-a15);
  a06=(a06-a23);
  if (res[0]!=0) res[0][73]=a06;
  a15=casadi_fabs(a06);
  a15=(a34<a15);
  if (res[0]!=0) res[0][74]=a15;
  a15=(!a15);
  if (res[0]!=0) res[0][75]=a15;
  a07=(a07*a32);
  a07=(a37+a07);
  a16=(a16*a41);
  a07=(a07-a16);
  a07=(a07+a23);
  if (res[0]!=0) res[0][76]=a07;
  a16=casadi_fabs(a07);
  a16=(a34<a16);
  if (res[0]!=0) res[0][77]=a16;
  a16=(!a16);
  if (res[0]!=0) res[0][78]=a16;
  a08=(a08*a32);
  a08=(a37+a08);
  a17=(a17*a41);
  a08=(a08-a17);
  a08=(a08+a23);
  if (res[0]!=0) res[0][79]=a08;
  a17=casadi_fabs(a08);
  a17=(a34<a17);
  if (res[0]!=0) res[0][80]=a17;
  a17=(!a17);
  if (res[0]!=0) res[0][81]=a17;
  a09=(a09*a32);
  a09=(a37+a09);
  a18=(a18*a41);
  a09=(a09-a18);
  a09=(a09-a23);
  if (res[0]!=0) res[0][82]=a09;
  a18=casadi_fabs(a09);
  a18=(a34<a18);
  if (res[0]!=0) res[0][83]=a18;
  a18=(!a18);
  if (res[0]!=0) res[0][84]=a18;
  a10=(a10*a32);
  a10=(a37+a10);
  a19=(a19*a41);
  a10=(a10-a19);
  a10=(a10-a23);
  if (res[0]!=0) res[0][85]=a10;
  a19=casadi_fabs(a10);
  a19=(a34<a19);
  if (res[0]!=0) res[0][86]=a19;
  a19=(!a19);
  if (res[0]!=0) res[0][87]=a19;
  a11=(a11*a32);
  a37=(a37+a11);
  a20=(a20*a41);
  a37=(a37-a20);
  a37=(a37+a23);
  if (res[0]!=0) res[0][88]=a37;
  a23=casadi_fabs(a37);
  a34=(a34<a23);
  if (res[0]!=0) res[0][89]=a34;
  a34=(!a34);
  if (res[0]!=0) res[0][90]=a34;
  a36=(a36?a05:0);
  if (res[0]!=0) res[0][91]=a36;
  a36=sqrt(a22);
  if (res[0]!=0) res[0][92]=a36;
  a05=arg[0]? arg[0][37] : 0;
  a21=(a05*a21);
  if (res[0]!=0) res[0][93]=a21;
  a21=arg[0]? arg[0][39] : 0;
  a34=arg[0]? arg[0][41] : 0;
  a34=(a05*a34);
  a23=arg[0]? arg[0][40] : 0;
  a34=(a34/a23);
  a21=(a21+a34);
  if (res[0]!=0) res[0][94]=a21;
  a21=arg[0]? arg[0][43] : 0;
  a21=casadi_sq(a21);
  if (res[0]!=0) res[0][95]=a21;
  a21=arg[0]? arg[0][42] : 0;
  a21=(a21*a05);
  a21=(a21/a23);
  if (res[0]!=0) res[0][96]=a21;
  a21=arg[1]? arg[1][3] : 0;
  a21=(-a21);
  if (res[0]!=0) res[0][97]=a21;
  a44=(1./a44);
  if (res[0]!=0) res[0][98]=a44;
  a42=(1./a42);
  if (res[0]!=0) res[0][99]=a42;
  a33=(1./a33);
  if (res[0]!=0) res[0][100]=a33;
  a02=(1./a02);
  if (res[0]!=0) res[0][101]=a02;
  a30=(1./a30);
  if (res[0]!=0) res[0][102]=a30;
  a40=(1./a40);
  if (res[0]!=0) res[0][103]=a40;
  a24=(1./a24);
  if (res[0]!=0) res[0][104]=a24;
  a25=(1./a25);
  if (res[0]!=0) res[0][105]=a25;
  a47=(1./a47);
  if (res[0]!=0) res[0][106]=a47;
  a49=(1./a49);
  if (res[0]!=0) res[0][107]=a49;
  a51=(1./a51);
  if (res[0]!=0) res[0][108]=a51;
  a29=(1./a29);
  if (res[0]!=0) res[0][109]=a29;
  a45=(1./a45);
  if (res[0]!=0) res[0][110]=a45;
  a39=(1./a39);
  if (res[0]!=0) res[0][111]=a39;
  a27=(1./a27);
  if (res[0]!=0) res[0][112]=a27;
  a28=(1./a28);
  if (res[0]!=0) res[0][113]=a28;
  a46=(1./a46);
  if (res[0]!=0) res[0][114]=a46;
  a48=(1./a48);
  if (res[0]!=0) res[0][115]=a48;
  a50=(1./a50);
  if (res[0]!=0) res[0][116]=a50;
  a00=(1./a00);
  if (res[0]!=0) res[0][117]=a00;
  a00=1.5915494309189535e-01;
  if (res[0]!=0) res[0][118]=a00;
  a03=(1./a03);
  if (res[0]!=0) res[0][119]=a03;
  a04=(1./a04);
  if (res[0]!=0) res[0][120]=a04;
  a06=(1./a06);
  if (res[0]!=0) res[0][121]=a06;
  a07=(1./a07);
  if (res[0]!=0) res[0][122]=a07;
  a08=(1./a08);
  if (res[0]!=0) res[0][123]=a08;
  a09=(1./a09);
  if (res[0]!=0) res[0][124]=a09;
  a10=(1./a10);
  if (res[0]!=0) res[0][125]=a10;
  a37=(1./a37);
  if (res[0]!=0) res[0][126]=a37;
  a36=(1./a36);
  if (res[0]!=0) res[0][127]=a36;
  a36=arg[0]? arg[0][44] : 0;
  a36=(1./a36);
  if (res[0]!=0) res[0][128]=a36;
  a23=(1./a23);
  if (res[0]!=0) res[0][129]=a23;
  a22=(1./a22);
  if (res[0]!=0) res[0][130]=a22;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f5(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_controller_setup_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_controller_setup_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_controller_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_controller_setup_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_paper_kernel_controller_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_controller_fast:(i0[37],i1,i2[4],i3[47],i4[16],i5,i6[131])->(o0[8],o1) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62;
  a00=arg[6]? arg[6][1] : 0;
  a01=arg[6]? arg[6][0] : 0;
  a02=arg[4]? arg[4][0] : 0;
  a03=arg[2]? arg[2][0] : 0;
  a04=arg[0]? arg[0][2] : 0;
  a03=(a03-a04);
  a02=(a02*a03);
  a01=(a01+a02);
  a02=arg[4]? arg[4][2] : 0;
  a04=arg[0]? arg[0][5] : 0;
  a02=(a02*a04);
  a01=(a01-a02);
  a02=arg[4]? arg[4][1] : 0;
  a04=arg[1]? arg[1][0] : 0;
  a02=(a02*a04);
  a01=(a01+a02);
  a02=1.;
  a05=arg[0]? arg[0][7] : 0;
  a06=casadi_sq(a05);
  a07=arg[0]? arg[0][8] : 0;
  a08=casadi_sq(a07);
  a06=(a06+a08);
  a06=(2.*a06);
  a06=(a02-a06);
  a09=5.0000000000000000e-01;
  a09=casadi_fmax(a06,a09);
  a09=(a01/a09);
  a00=(a00?a09:0);
  a09=arg[6]? arg[6][2] : 0;
  a09=(a09?a01:0);
  a00=(a00+a09);
  a09=0.;
  a01=casadi_fmax(a00,a09);
  a10=arg[6]? arg[6][3] : 0;
  a01=casadi_fmin(a01,a10);
  a11=arg[6]? arg[6][4] : 0;
  a12=(a01*a11);
  a13=9.9999999999999998e-13;
  a14=arg[6]? arg[6][6] : 0;
  a15=arg[4]? arg[4][6] : 0;
  a16=arg[4]? arg[4][5] : 0;
  a17=arg[2]? arg[2][1] : 0;
  a18=arg[0]? arg[0][9] : 0;
  a19=(a07*a18);
  a20=arg[0]? arg[0][6] : 0;
  a21=(a20*a05);
  a19=(a19+a21);
  a19=(2.*a19);
  a19=atan2(a19,a06);
  a17=(a17-a19);
  a16=(a16*a17);
  a17=arg[6]? arg[6][5] : 0;
  a16=casadi_fmax(a16,a17);
  a19=arg[4]? arg[4][11] : 0;
  a16=casadi_fmin(a16,a19);
  a06=arg[0]? arg[0][10] : 0;
  a16=(a16-a06);
  a15=(a15*a16);
  a14=(a14*a15);
  a16=arg[6]? arg[6][7] : 0;
  a06=arg[4]? arg[4][8] : 0;
  a21=arg[4]? arg[4][7] : 0;
  a22=arg[2]? arg[2][2] : 0;
  a23=(a20*a07);
  a24=(a05*a18);
  a23=(a23-a24);
  a23=(2.*a23);
  a24=-1.;
  a23=casadi_fmax(a23,a24);
  a23=casadi_fmin(a23,a02);
  a23=asin(a23);
  a22=(a22-a23);
  a21=(a21*a22);
  a21=casadi_fmax(a21,a17);
  a21=casadi_fmin(a21,a19);
  a19=arg[0]? arg[0][11] : 0;
  a21=(a21-a19);
  a06=(a06*a21);
  a16=(a16*a06);
  a14=(a14-a16);
  a16=arg[6]? arg[6][11] : 0;
  a21=arg[6]? arg[6][8] : 0;
  a21=(a21*a15);
  a19=arg[6]? arg[6][9] : 0;
  a19=(a19*a06);
  a21=(a21+a19);
  a19=arg[6]? arg[6][98] : 0;
  a21=(a21*a19);
  a16=(a16*a21);
  a14=(a14-a16);
  a16=arg[6]? arg[6][16] : 0;
  a19=arg[6]? arg[6][12] : 0;
  a19=(a19*a15);
  a17=arg[6]? arg[6][13] : 0;
  a17=(a17*a06);
  a19=(a19+a17);
  a17=arg[6]? arg[6][14] : 0;
  a17=(a17*a21);
  a19=(a19-a17);
  a17=arg[6]? arg[6][99] : 0;
  a19=(a19*a17);
  a16=(a16*a19);
  a14=(a14+a16);
  a16=arg[6]? arg[6][22] : 0;
  a17=arg[6]? arg[6][17] : 0;
  a17=(a17*a15);
  a15=arg[6]? arg[6][18] : 0;
  a15=(a15*a06);
  a17=(a17+a15);
  a15=arg[6]? arg[6][19] : 0;
  a15=(a15*a21);
  a17=(a17-a15);
  a15=arg[6]? arg[6][20] : 0;
  a15=(a15*a19);
  a17=(a17-a15);
  a15=arg[6]? arg[6][100] : 0;
  a17=(a17*a15);
  a16=(a16*a17);
  a14=(a14-a16);
  a16=arg[6]? arg[6][101] : 0;
  a14=(a14*a16);
  a16=arg[3]? arg[3][15] : 0;
  a16=(a16*a17);
  a16=(a14+a16);
  a15=arg[3]? arg[3][7] : 0;
  a15=(a15*a19);
  a16=(a16-a15);
  a15=arg[6]? arg[6][24] : 0;
  a15=(a15*a21);
  a16=(a16+a15);
  a21=arg[6]? arg[6][102] : 0;
  a21=(a16*a21);
  a06=arg[3]? arg[3][16] : 0;
  a06=(a06*a17);
  a06=(a14+a06);
  a22=arg[3]? arg[3][8] : 0;
  a22=(a22*a19);
  a06=(a06-a22);
  a06=(a06-a15);
  a22=arg[6]? arg[6][103] : 0;
  a22=(a06*a22);
  a23=casadi_fmin(a21,a22);
  a24=arg[3]? arg[3][17] : 0;
  a24=(a24*a17);
  a24=(a14+a24);
  a25=arg[3]? arg[3][9] : 0;
  a25=(a25*a19);
  a24=(a24-a25);
  a24=(a24-a15);
  a25=arg[6]? arg[6][104] : 0;
  a25=(a24*a25);
  a23=casadi_fmin(a23,a25);
  a26=arg[3]? arg[3][18] : 0;
  a26=(a26*a17);
  a26=(a14+a26);
  a27=arg[3]? arg[3][10] : 0;
  a27=(a27*a19);
  a26=(a26-a27);
  a26=(a26+a15);
  a27=arg[6]? arg[6][105] : 0;
  a27=(a26*a27);
  a23=casadi_fmin(a23,a27);
  a28=arg[3]? arg[3][19] : 0;
  a28=(a28*a17);
  a28=(a14+a28);
  a29=arg[3]? arg[3][11] : 0;
  a29=(a29*a19);
  a28=(a28-a29);
  a28=(a28+a15);
  a29=arg[6]? arg[6][106] : 0;
  a29=(a28*a29);
  a23=casadi_fmin(a23,a29);
  a30=arg[3]? arg[3][20] : 0;
  a30=(a30*a17);
  a30=(a14+a30);
  a31=arg[3]? arg[3][12] : 0;
  a31=(a31*a19);
  a30=(a30-a31);
  a30=(a30-a15);
  a31=arg[6]? arg[6][107] : 0;
  a31=(a30*a31);
  a23=casadi_fmin(a23,a31);
  a32=arg[3]? arg[3][21] : 0;
  a32=(a32*a17);
  a32=(a14+a32);
  a33=arg[3]? arg[3][13] : 0;
  a33=(a33*a19);
  a32=(a32-a33);
  a32=(a32-a15);
  a33=arg[6]? arg[6][108] : 0;
  a33=(a32*a33);
  a23=casadi_fmin(a23,a33);
  a34=arg[3]? arg[3][22] : 0;
  a34=(a34*a17);
  a14=(a14+a34);
  a34=arg[3]? arg[3][14] : 0;
  a34=(a34*a19);
  a14=(a14-a34);
  a14=(a14+a15);
  a15=arg[6]? arg[6][109] : 0;
  a15=(a14*a15);
  a23=casadi_fmin(a23,a15);
  a21=(a21-a23);
  a34=(a13<a21);
  a19=arg[6]? arg[6][33] : 0;
  a19=(a19/a21);
  a19=(a34?a19:0);
  a34=(!a34);
  a34=(a34?a02:0);
  a19=(a19+a34);
  a19=casadi_fmin(a02,a19);
  a22=(a22-a23);
  a34=(a13<a22);
  a21=arg[6]? arg[6][34] : 0;
  a21=(a21/a22);
  a21=(a34?a21:0);
  a34=(!a34);
  a34=(a34?a02:0);
  a21=(a21+a34);
  a19=casadi_fmin(a19,a21);
  a25=(a25-a23);
  a21=(a13<a25);
  a34=arg[6]? arg[6][35] : 0;
  a34=(a34/a25);
  a34=(a21?a34:0);
  a21=(!a21);
  a21=(a21?a02:0);
  a34=(a34+a21);
  a19=casadi_fmin(a19,a34);
  a27=(a27-a23);
  a34=(a13<a27);
  a21=arg[6]? arg[6][36] : 0;
  a21=(a21/a27);
  a21=(a34?a21:0);
  a34=(!a34);
  a34=(a34?a02:0);
  a21=(a21+a34);
  a19=casadi_fmin(a19,a21);
  a29=(a29-a23);
  a21=(a13<a29);
  a34=arg[6]? arg[6][37] : 0;
  a34=(a34/a29);
  a34=(a21?a34:0);
  a21=(!a21);
  a21=(a21?a02:0);
  a34=(a34+a21);
  a19=casadi_fmin(a19,a34);
  a31=(a31-a23);
  a34=(a13<a31);
  a21=arg[6]? arg[6][38] : 0;
  a21=(a21/a31);
  a21=(a34?a21:0);
  a34=(!a34);
  a34=(a34?a02:0);
  a21=(a21+a34);
  a19=casadi_fmin(a19,a21);
  a33=(a33-a23);
  a21=(a13<a33);
  a34=arg[6]? arg[6][39] : 0;
  a34=(a34/a33);
  a34=(a21?a34:0);
  a21=(!a21);
  a21=(a21?a02:0);
  a34=(a34+a21);
  a19=casadi_fmin(a19,a34);
  a15=(a15-a23);
  a13=(a13<a15);
  a23=arg[6]? arg[6][40] : 0;
  a23=(a23/a15);
  a23=(a13?a23:0);
  a13=(!a13);
  a13=(a13?a02:0);
  a23=(a23+a13);
  a19=casadi_fmin(a19,a23);
  a16=(a19*a16);
  a12=(a12+a16);
  a16=arg[6]? arg[6][62] : 0;
  a23=arg[6]? arg[6][59] : 0;
  a13=arg[6]? arg[6][56] : 0;
  a15=arg[6]? arg[6][53] : 0;
  a34=arg[6]? arg[6][50] : 0;
  a21=arg[6]? arg[6][47] : 0;
  a33=arg[6]? arg[6][44] : 0;
  a31=arg[6]? arg[6][41] : 0;
  a29=-1.0000000000000000e+30;
  a27=arg[6]? arg[6][110] : 0;
  a25=(a12*a27);
  a25=(-a25);
  a25=(a31?a25:0);
  a22=arg[4]? arg[4][14] : 0;
  a17=(a22-a12);
  a17=(a17*a27);
  a17=(a31?a17:0);
  a27=casadi_fmin(a25,a17);
  a27=casadi_fmax(a29,a27);
  a27=(a31?a27:0);
  a35=arg[6]? arg[6][42] : 0;
  a27=(a27+a35);
  a35=arg[6]? arg[6][43] : 0;
  a36=(a01*a35);
  a06=(a19*a06);
  a36=(a36+a06);
  a06=arg[6]? arg[6][111] : 0;
  a37=(a36*a06);
  a37=(-a37);
  a37=(a33?a37:0);
  a38=(a22-a36);
  a38=(a38*a06);
  a38=(a33?a38:0);
  a06=casadi_fmin(a37,a38);
  a06=casadi_fmax(a27,a06);
  a06=(a33?a06:0);
  a39=arg[6]? arg[6][45] : 0;
  a27=(a39?a27:0);
  a06=(a06+a27);
  a27=arg[6]? arg[6][46] : 0;
  a40=(a01*a27);
  a24=(a19*a24);
  a40=(a40+a24);
  a24=arg[6]? arg[6][112] : 0;
  a41=(a40*a24);
  a41=(-a41);
  a41=(a21?a41:0);
  a42=(a22-a40);
  a42=(a42*a24);
  a42=(a21?a42:0);
  a24=casadi_fmin(a41,a42);
  a24=casadi_fmax(a06,a24);
  a24=(a21?a24:0);
  a43=arg[6]? arg[6][48] : 0;
  a06=(a43?a06:0);
  a24=(a24+a06);
  a06=arg[6]? arg[6][49] : 0;
  a44=(a01*a06);
  a26=(a19*a26);
  a44=(a44+a26);
  a26=arg[6]? arg[6][113] : 0;
  a45=(a44*a26);
  a45=(-a45);
  a45=(a34?a45:0);
  a46=(a22-a44);
  a46=(a46*a26);
  a46=(a34?a46:0);
  a26=casadi_fmin(a45,a46);
  a26=casadi_fmax(a24,a26);
  a26=(a34?a26:0);
  a47=arg[6]? arg[6][51] : 0;
  a24=(a47?a24:0);
  a26=(a26+a24);
  a24=arg[6]? arg[6][52] : 0;
  a48=(a01*a24);
  a28=(a19*a28);
  a48=(a48+a28);
  a28=arg[6]? arg[6][114] : 0;
  a49=(a48*a28);
  a49=(-a49);
  a49=(a15?a49:0);
  a50=(a22-a48);
  a50=(a50*a28);
  a50=(a15?a50:0);
  a28=casadi_fmin(a49,a50);
  a28=casadi_fmax(a26,a28);
  a28=(a15?a28:0);
  a51=arg[6]? arg[6][54] : 0;
  a26=(a51?a26:0);
  a28=(a28+a26);
  a26=arg[6]? arg[6][55] : 0;
  a52=(a01*a26);
  a30=(a19*a30);
  a52=(a52+a30);
  a30=arg[6]? arg[6][115] : 0;
  a53=(a52*a30);
  a53=(-a53);
  a53=(a13?a53:0);
  a54=(a22-a52);
  a54=(a54*a30);
  a54=(a13?a54:0);
  a30=casadi_fmin(a53,a54);
  a30=casadi_fmax(a28,a30);
  a30=(a13?a30:0);
  a55=arg[6]? arg[6][57] : 0;
  a28=(a55?a28:0);
  a30=(a30+a28);
  a28=arg[6]? arg[6][58] : 0;
  a56=(a01*a28);
  a32=(a19*a32);
  a56=(a56+a32);
  a32=arg[6]? arg[6][116] : 0;
  a57=(a56*a32);
  a57=(-a57);
  a57=(a23?a57:0);
  a58=(a22-a56);
  a58=(a58*a32);
  a58=(a23?a58:0);
  a32=casadi_fmin(a57,a58);
  a32=casadi_fmax(a30,a32);
  a32=(a23?a32:0);
  a59=arg[6]? arg[6][60] : 0;
  a30=(a59?a30:0);
  a32=(a32+a30);
  a30=arg[6]? arg[6][61] : 0;
  a60=(a01*a30);
  a19=(a19*a14);
  a60=(a60+a19);
  a19=arg[6]? arg[6][117] : 0;
  a14=(a60*a19);
  a14=(-a14);
  a14=(a16?a14:0);
  a61=(a22-a60);
  a61=(a61*a19);
  a61=(a16?a61:0);
  a19=casadi_fmin(a14,a61);
  a19=casadi_fmax(a32,a19);
  a19=(a16?a19:0);
  a62=arg[6]? arg[6][63] : 0;
  a32=(a62?a32:0);
  a19=(a19+a32);
  a19=casadi_fmax(a09,a19);
  a32=1.0000000000000000e+30;
  a25=casadi_fmax(a25,a17);
  a25=casadi_fmin(a32,a25);
  a31=(a31?a25:0);
  a25=arg[6]? arg[6][64] : 0;
  a31=(a31+a25);
  a37=casadi_fmax(a37,a38);
  a37=casadi_fmin(a31,a37);
  a33=(a33?a37:0);
  a39=(a39?a31:0);
  a33=(a33+a39);
  a41=casadi_fmax(a41,a42);
  a41=casadi_fmin(a33,a41);
  a21=(a21?a41:0);
  a43=(a43?a33:0);
  a21=(a21+a43);
  a45=casadi_fmax(a45,a46);
  a45=casadi_fmin(a21,a45);
  a34=(a34?a45:0);
  a47=(a47?a21:0);
  a34=(a34+a47);
  a49=casadi_fmax(a49,a50);
  a49=casadi_fmin(a34,a49);
  a15=(a15?a49:0);
  a51=(a51?a34:0);
  a15=(a15+a51);
  a53=casadi_fmax(a53,a54);
  a53=casadi_fmin(a15,a53);
  a13=(a13?a53:0);
  a55=(a55?a15:0);
  a13=(a13+a55);
  a57=casadi_fmax(a57,a58);
  a57=casadi_fmin(a13,a57);
  a23=(a23?a57:0);
  a59=(a59?a13:0);
  a23=(a23+a59);
  a14=casadi_fmax(a14,a61);
  a14=casadi_fmin(a23,a14);
  a16=(a16?a14:0);
  a62=(a62?a23:0);
  a16=(a16+a62);
  a19=casadi_fmin(a19,a16);
  a11=(a19*a11);
  a12=(a12+a11);
  a11=arg[4]? arg[4][10] : 0;
  a16=arg[4]? arg[4][9] : 0;
  a62=arg[2]? arg[2][3] : 0;
  a05=(a05*a07);
  a20=(a20*a18);
  a05=(a05+a20);
  a05=(2.*a05);
  a18=casadi_sq(a18);
  a08=(a08+a18);
  a08=(2.*a08);
  a08=(a02-a08);
  a05=atan2(a05,a08);
  a62=(a62-a05);
  a05=6.2831853071795862e+00;
  a08=3.1415926535897931e+00;
  a08=(a62+a08);
  a18=arg[6]? arg[6][118] : 0;
  a08=(a08*a18);
  a08=floor(a08);
  a05=(a05*a08);
  a62=(a62-a05);
  a16=(a16*a62);
  a62=arg[6]? arg[6][65] : 0;
  a16=casadi_fmax(a16,a62);
  a62=arg[4]? arg[4][12] : 0;
  a16=casadi_fmin(a16,a62);
  a62=arg[0]? arg[0][12] : 0;
  a16=(a16-a62);
  a11=(a11*a16);
  a16=arg[6]? arg[6][66] : 0;
  a11=casadi_fmax(a11,a16);
  a16=arg[4]? arg[4][13] : 0;
  a11=casadi_fmin(a11,a16);
  a16=arg[6]? arg[6][89] : 0;
  a62=arg[6]? arg[6][86] : 0;
  a05=arg[6]? arg[6][83] : 0;
  a08=arg[6]? arg[6][80] : 0;
  a18=arg[6]? arg[6][77] : 0;
  a20=arg[6]? arg[6][74] : 0;
  a07=arg[6]? arg[6][71] : 0;
  a23=arg[6]? arg[6][68] : 0;
  a14=arg[6]? arg[6][119] : 0;
  a61=(a12*a14);
  a61=(-a61);
  a61=(a23?a61:0);
  a59=(a22-a12);
  a59=(a59*a14);
  a59=(a23?a59:0);
  a14=casadi_fmin(a61,a59);
  a29=casadi_fmax(a29,a14);
  a29=(a23?a29:0);
  a14=arg[6]? arg[6][69] : 0;
  a29=(a29+a14);
  a35=(a19*a35);
  a36=(a36+a35);
  a35=arg[6]? arg[6][120] : 0;
  a14=(a36*a35);
  a14=(-a14);
  a14=(a07?a14:0);
  a13=(a22-a36);
  a13=(a13*a35);
  a13=(a07?a13:0);
  a35=casadi_fmin(a14,a13);
  a35=casadi_fmax(a29,a35);
  a35=(a07?a35:0);
  a57=arg[6]? arg[6][72] : 0;
  a29=(a57?a29:0);
  a35=(a35+a29);
  a27=(a19*a27);
  a40=(a40+a27);
  a27=arg[6]? arg[6][121] : 0;
  a29=(a40*a27);
  a29=(-a29);
  a29=(a20?a29:0);
  a58=(a22-a40);
  a58=(a58*a27);
  a58=(a20?a58:0);
  a27=casadi_fmin(a29,a58);
  a27=casadi_fmax(a35,a27);
  a27=(a20?a27:0);
  a55=arg[6]? arg[6][75] : 0;
  a35=(a55?a35:0);
  a27=(a27+a35);
  a06=(a19*a06);
  a44=(a44+a06);
  a06=arg[6]? arg[6][122] : 0;
  a35=(a44*a06);
  a35=(-a35);
  a35=(a18?a35:0);
  a15=(a22-a44);
  a15=(a15*a06);
  a15=(a18?a15:0);
  a06=casadi_fmin(a35,a15);
  a06=casadi_fmax(a27,a06);
  a06=(a18?a06:0);
  a53=arg[6]? arg[6][78] : 0;
  a27=(a53?a27:0);
  a06=(a06+a27);
  a24=(a19*a24);
  a48=(a48+a24);
  a24=arg[6]? arg[6][123] : 0;
  a27=(a48*a24);
  a27=(-a27);
  a27=(a08?a27:0);
  a54=(a22-a48);
  a54=(a54*a24);
  a54=(a08?a54:0);
  a24=casadi_fmin(a27,a54);
  a24=casadi_fmax(a06,a24);
  a24=(a08?a24:0);
  a51=arg[6]? arg[6][81] : 0;
  a06=(a51?a06:0);
  a24=(a24+a06);
  a26=(a19*a26);
  a52=(a52+a26);
  a26=arg[6]? arg[6][124] : 0;
  a06=(a52*a26);
  a06=(-a06);
  a06=(a05?a06:0);
  a34=(a22-a52);
  a34=(a34*a26);
  a34=(a05?a34:0);
  a26=casadi_fmin(a06,a34);
  a26=casadi_fmax(a24,a26);
  a26=(a05?a26:0);
  a49=arg[6]? arg[6][84] : 0;
  a24=(a49?a24:0);
  a26=(a26+a24);
  a28=(a19*a28);
  a56=(a56+a28);
  a28=arg[6]? arg[6][125] : 0;
  a24=(a56*a28);
  a24=(-a24);
  a24=(a62?a24:0);
  a50=(a22-a56);
  a50=(a50*a28);
  a50=(a62?a50:0);
  a28=casadi_fmin(a24,a50);
  a28=casadi_fmax(a26,a28);
  a28=(a62?a28:0);
  a47=arg[6]? arg[6][87] : 0;
  a26=(a47?a26:0);
  a28=(a28+a26);
  a19=(a19*a30);
  a60=(a60+a19);
  a19=arg[6]? arg[6][126] : 0;
  a30=(a60*a19);
  a30=(-a30);
  a30=(a16?a30:0);
  a26=(a22-a60);
  a26=(a26*a19);
  a26=(a16?a26:0);
  a19=casadi_fmin(a30,a26);
  a19=casadi_fmax(a28,a19);
  a19=(a16?a19:0);
  a21=arg[6]? arg[6][90] : 0;
  a28=(a21?a28:0);
  a19=(a19+a28);
  a19=casadi_fmin(a19,a09);
  a11=casadi_fmax(a11,a19);
  a61=casadi_fmax(a61,a59);
  a32=casadi_fmin(a32,a61);
  a23=(a23?a32:0);
  a32=arg[6]? arg[6][91] : 0;
  a23=(a23+a32);
  a14=casadi_fmax(a14,a13);
  a14=casadi_fmin(a23,a14);
  a07=(a07?a14:0);
  a57=(a57?a23:0);
  a07=(a07+a57);
  a29=casadi_fmax(a29,a58);
  a29=casadi_fmin(a07,a29);
  a20=(a20?a29:0);
  a55=(a55?a07:0);
  a20=(a20+a55);
  a35=casadi_fmax(a35,a15);
  a35=casadi_fmin(a20,a35);
  a18=(a18?a35:0);
  a53=(a53?a20:0);
  a18=(a18+a53);
  a27=casadi_fmax(a27,a54);
  a27=casadi_fmin(a18,a27);
  a08=(a08?a27:0);
  a51=(a51?a18:0);
  a08=(a08+a51);
  a06=casadi_fmax(a06,a34);
  a06=casadi_fmin(a08,a06);
  a05=(a05?a06:0);
  a49=(a49?a08:0);
  a05=(a05+a49);
  a24=casadi_fmax(a24,a50);
  a24=casadi_fmin(a05,a24);
  a62=(a62?a24:0);
  a47=(a47?a05:0);
  a62=(a62+a47);
  a30=casadi_fmax(a30,a26);
  a30=casadi_fmin(a62,a30);
  a16=(a16?a30:0);
  a21=(a21?a62:0);
  a16=(a16+a21);
  a16=casadi_fmax(a16,a09);
  a11=casadi_fmin(a11,a16);
  a16=arg[6]? arg[6][67] : 0;
  a16=(a11*a16);
  a12=(a12+a16);
  a12=casadi_fmax(a12,a09);
  a12=casadi_fmin(a12,a22);
  a12=casadi_fmax(a12,a09);
  a16=sqrt(a12);
  a21=arg[6]? arg[6][127] : 0;
  a62=(a16*a21);
  a30=arg[6]? arg[6][128] : 0;
  a62=(a62*a30);
  a26=arg[6]? arg[6][94] : 0;
  a47=arg[6]? arg[6][93] : 0;
  a16=(a47*a16);
  a16=(a16*a21);
  a05=arg[6]? arg[6][129] : 0;
  a16=(a16*a05);
  a16=(a26+a16);
  a24=arg[6]? arg[6][96] : 0;
  a50=arg[6]? arg[6][95] : 0;
  a49=arg[6]? arg[6][130] : 0;
  a12=(a12*a49);
  a12=(a50+a12);
  a12=sqrt(a12);
  a12=(a24/a12);
  a16=(a16+a12);
  a62=(a62*a16);
  a62=casadi_fmax(a62,a09);
  a62=casadi_fmin(a62,a02);
  if (res[0]!=0) res[0][0]=a62;
  a62=arg[6]? arg[6][70] : 0;
  a62=(a11*a62);
  a36=(a36+a62);
  a36=casadi_fmax(a36,a09);
  a36=casadi_fmin(a36,a22);
  a36=casadi_fmax(a36,a09);
  a62=sqrt(a36);
  a16=(a62*a21);
  a16=(a16*a30);
  a62=(a47*a62);
  a62=(a62*a21);
  a62=(a62*a05);
  a62=(a26+a62);
  a36=(a36*a49);
  a36=(a50+a36);
  a36=sqrt(a36);
  a36=(a24/a36);
  a62=(a62+a36);
  a16=(a16*a62);
  a16=casadi_fmax(a16,a09);
  a16=casadi_fmin(a16,a02);
  if (res[0]!=0) res[0][1]=a16;
  a16=arg[6]? arg[6][73] : 0;
  a16=(a11*a16);
  a40=(a40+a16);
  a40=casadi_fmax(a40,a09);
  a40=casadi_fmin(a40,a22);
  a40=casadi_fmax(a40,a09);
  a16=sqrt(a40);
  a62=(a16*a21);
  a62=(a62*a30);
  a16=(a47*a16);
  a16=(a16*a21);
  a16=(a16*a05);
  a16=(a26+a16);
  a40=(a40*a49);
  a40=(a50+a40);
  a40=sqrt(a40);
  a40=(a24/a40);
  a16=(a16+a40);
  a62=(a62*a16);
  a62=casadi_fmax(a62,a09);
  a62=casadi_fmin(a62,a02);
  if (res[0]!=0) res[0][2]=a62;
  a62=arg[6]? arg[6][76] : 0;
  a62=(a11*a62);
  a44=(a44+a62);
  a44=casadi_fmax(a44,a09);
  a44=casadi_fmin(a44,a22);
  a44=casadi_fmax(a44,a09);
  a62=sqrt(a44);
  a16=(a62*a21);
  a16=(a16*a30);
  a62=(a47*a62);
  a62=(a62*a21);
  a62=(a62*a05);
  a62=(a26+a62);
  a44=(a44*a49);
  a44=(a50+a44);
  a44=sqrt(a44);
  a44=(a24/a44);
  a62=(a62+a44);
  a16=(a16*a62);
  a16=casadi_fmax(a16,a09);
  a16=casadi_fmin(a16,a02);
  if (res[0]!=0) res[0][3]=a16;
  a16=arg[6]? arg[6][79] : 0;
  a16=(a11*a16);
  a48=(a48+a16);
  a48=casadi_fmax(a48,a09);
  a48=casadi_fmin(a48,a22);
  a48=casadi_fmax(a48,a09);
  a16=sqrt(a48);
  a62=(a16*a21);
  a62=(a62*a30);
  a16=(a47*a16);
  a16=(a16*a21);
  a16=(a16*a05);
  a16=(a26+a16);
  a48=(a48*a49);
  a48=(a50+a48);
  a48=sqrt(a48);
  a48=(a24/a48);
  a16=(a16+a48);
  a62=(a62*a16);
  a62=casadi_fmax(a62,a09);
  a62=casadi_fmin(a62,a02);
  if (res[0]!=0) res[0][4]=a62;
  a62=arg[6]? arg[6][82] : 0;
  a62=(a11*a62);
  a52=(a52+a62);
  a52=casadi_fmax(a52,a09);
  a52=casadi_fmin(a52,a22);
  a52=casadi_fmax(a52,a09);
  a62=sqrt(a52);
  a16=(a62*a21);
  a16=(a16*a30);
  a62=(a47*a62);
  a62=(a62*a21);
  a62=(a62*a05);
  a62=(a26+a62);
  a52=(a52*a49);
  a52=(a50+a52);
  a52=sqrt(a52);
  a52=(a24/a52);
  a62=(a62+a52);
  a16=(a16*a62);
  a16=casadi_fmax(a16,a09);
  a16=casadi_fmin(a16,a02);
  if (res[0]!=0) res[0][5]=a16;
  a16=arg[6]? arg[6][85] : 0;
  a16=(a11*a16);
  a56=(a56+a16);
  a56=casadi_fmax(a56,a09);
  a56=casadi_fmin(a56,a22);
  a56=casadi_fmax(a56,a09);
  a16=sqrt(a56);
  a62=(a16*a21);
  a62=(a62*a30);
  a16=(a47*a16);
  a16=(a16*a21);
  a16=(a16*a05);
  a16=(a26+a16);
  a56=(a56*a49);
  a56=(a50+a56);
  a56=sqrt(a56);
  a56=(a24/a56);
  a16=(a16+a56);
  a62=(a62*a16);
  a62=casadi_fmax(a62,a09);
  a62=casadi_fmin(a62,a02);
  if (res[0]!=0) res[0][6]=a62;
  a62=arg[6]? arg[6][88] : 0;
  a11=(a11*a62);
  a60=(a60+a11);
  a60=casadi_fmax(a60,a09);
  a60=casadi_fmin(a60,a22);
  a60=casadi_fmax(a60,a09);
  a22=sqrt(a60);
  a11=(a22*a21);
  a11=(a11*a30);
  a47=(a47*a22);
  a47=(a47*a21);
  a47=(a47*a05);
  a26=(a26+a47);
  a60=(a60*a49);
  a50=(a50+a60);
  a50=sqrt(a50);
  a24=(a24/a50);
  a26=(a26+a24);
  a11=(a11*a26);
  a11=casadi_fmax(a11,a09);
  a11=casadi_fmin(a11,a02);
  if (res[0]!=0) res[0][7]=a11;
  a10=(a10<=a00);
  a11=(a00<=a09);
  a10=(a10||a11);
  a00=(a00-a01);
  a00=(a03*a00);
  a09=(a09<a00);
  a10=(a10&&a09);
  a09=arg[4]? arg[4][4] : 0;
  a00=casadi_fabs(a03);
  a09=(a09<=a00);
  a10=(a10||a09);
  a10=(!a10);
  a09=arg[5]? arg[5][0] : 0;
  a03=(a03*a09);
  a10=(a10?a03:0);
  a04=(a04+a10);
  a10=arg[6]? arg[6][97] : 0;
  a04=casadi_fmax(a04,a10);
  a10=arg[4]? arg[4][3] : 0;
  a04=casadi_fmin(a04,a10);
  if (res[1]!=0) res[1][0]=a04;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  arg[5] = i5;
  arg[6] = i6;
  res[0] = o0;
  res[1] = o1;
  return casadi_f6(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_fast_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_controller_fast_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_controller_fast_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_controller_fast_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_controller_fast_n_in(void) { return 7;}

casadi_int octo_coax_x8_paper_paper_kernel_controller_fast_n_out(void) { return 2;}

casadi_real octo_coax_x8_paper_paper_kernel_controller_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_fast_name_in(casadi_int i) {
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

const char* octo_coax_x8_paper_paper_kernel_controller_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s1;
    case 6: return casadi_s9;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_controller_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


