/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) hexa_x_full_casadi_ ## ID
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
#define casadi_s12 CASADI_PREFIX(s12)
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
void hexa_x_full_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int hexa_x_full_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int hexa_x_full_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {31, 1, 1};
static const casadi_int casadi_s1[3] = {6, 1, 1};
static const casadi_int casadi_s2[3] = {3, 1, 1};
static const casadi_int casadi_s3[3] = {41, 1, 1};
static const casadi_int casadi_s4[3] = {5, 1, 1};
static const casadi_int casadi_s5[3] = {31, 31, 1};
static const casadi_int casadi_s6[3] = {31, 6, 1};
static const casadi_int casadi_s7[3] = {4, 6, 1};
static const casadi_int casadi_s8[3] = {4, 1, 1};
static const casadi_int casadi_s9[3] = {1, 1, 1};
static const casadi_int casadi_s10[3] = {18, 1, 1};
static const casadi_int casadi_s11[3] = {0, 1, 1};
static const casadi_int casadi_s12[3] = {33, 1, 1};

/* hexa_x_full_kernel_dynamics:(i0[31],i1[6],i2[3],i3[41],i4[5])->(o0[31]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[3]? arg[3][26] : 0;
  a01=arg[0]? arg[0][10] : 0;
  a02=(a00*a01);
  a03=arg[3]? arg[3][25] : 0;
  a04=arg[0]? arg[0][11] : 0;
  a05=(a03*a04);
  a02=(a02-a05);
  a05=(a02*a04);
  a06=arg[3]? arg[3][2] : 0;
  a07=arg[3]? arg[3][0] : 0;
  a08=arg[3]? arg[3][27] : 0;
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
  a15=arg[0]? arg[0][14] : 0;
  a16=casadi_sq(a15);
  a17=arg[3]? arg[3][29] : 0;
  a18=(a16*a17);
  a19=arg[0]? arg[0][16] : 0;
  a20=casadi_sq(a19);
  a21=(a20*a17);
  a22=(a18+a21);
  a23=arg[0]? arg[0][18] : 0;
  a24=casadi_sq(a23);
  a25=(a24*a17);
  a22=(a22+a25);
  a26=arg[0]? arg[0][13] : 0;
  a27=casadi_sq(a26);
  a28=(a27*a17);
  a22=(a22-a28);
  a29=arg[0]? arg[0][15] : 0;
  a30=casadi_sq(a29);
  a31=(a30*a17);
  a22=(a22-a31);
  a32=arg[0]? arg[0][17] : 0;
  a33=casadi_sq(a32);
  a17=(a33*a17);
  a22=(a22-a17);
  a34=arg[3]? arg[3][5] : 0;
  a14=(a14*a08);
  a34=(a34+a14);
  a14=arg[0]? arg[0][12] : 0;
  a35=(a34*a14);
  a36=(a11*a01);
  a35=(a35+a36);
  a36=(a13*a04);
  a35=(a35+a36);
  a36=(a35*a04);
  a22=(a22+a36);
  a36=(a06*a04);
  a37=arg[3]? arg[3][6] : 0;
  a38=(a00*a08);
  a38=(a38*a07);
  a37=(a37+a38);
  a38=(a37*a14);
  a36=(a36+a38);
  a38=(a13*a01);
  a36=(a36+a38);
  a38=(a36*a01);
  a22=(a22-a38);
  a38=(a09*a22);
  a39=arg[3]? arg[3][35] : 0;
  a40=(a39*a15);
  a18=(a18+a40);
  a40=arg[0]? arg[0][20] : 0;
  a41=arg[3]? arg[3][34] : 0;
  a42=(a40*a41);
  a18=(a18-a42);
  a42=arg[3]? arg[3][36] : 0;
  a43=(a42*a15);
  a44=arg[3]? arg[3][37] : 0;
  a44=casadi_sq(a44);
  a45=(a44+a16);
  a45=sqrt(a45);
  a43=(a43/a45);
  a18=(a18+a43);
  a43=(a09*a18);
  a45=(a39*a19);
  a21=(a21+a45);
  a45=arg[0]? arg[0][22] : 0;
  a46=(a45*a41);
  a21=(a21-a46);
  a46=(a42*a19);
  a47=(a44+a20);
  a47=sqrt(a47);
  a46=(a46/a47);
  a21=(a21+a46);
  a46=(a09*a21);
  a43=(a43+a46);
  a46=(a39*a23);
  a25=(a25+a46);
  a46=arg[0]? arg[0][24] : 0;
  a47=(a46*a41);
  a25=(a25-a47);
  a47=(a42*a23);
  a48=(a44+a24);
  a48=sqrt(a48);
  a47=(a47/a48);
  a25=(a25+a47);
  a47=(a09*a25);
  a43=(a43+a47);
  a38=(a38-a43);
  a43=(a39*a26);
  a28=(a28+a43);
  a43=arg[0]? arg[0][19] : 0;
  a47=(a43*a41);
  a28=(a28-a47);
  a47=(a42*a26);
  a48=(a27+a44);
  a48=sqrt(a48);
  a47=(a47/a48);
  a28=(a28+a47);
  a47=(a09*a28);
  a38=(a38+a47);
  a47=(a39*a29);
  a31=(a31+a47);
  a47=arg[0]? arg[0][21] : 0;
  a48=(a47*a41);
  a31=(a31-a48);
  a48=(a42*a29);
  a49=(a44+a30);
  a49=sqrt(a49);
  a48=(a48/a49);
  a31=(a31+a48);
  a48=(a09*a31);
  a38=(a38+a48);
  a39=(a39*a32);
  a17=(a17+a39);
  a39=arg[0]? arg[0][23] : 0;
  a41=(a39*a41);
  a17=(a17-a41);
  a42=(a42*a32);
  a44=(a44+a33);
  a44=sqrt(a44);
  a42=(a42/a44);
  a17=(a17+a42);
  a09=(a09*a17);
  a38=(a38+a09);
  a09=(a37*a11);
  a42=(a34*a13);
  a09=(a09-a42);
  a42=(a34*a01);
  a44=(a37*a04);
  a42=(a42+a44);
  a44=arg[3]? arg[3][3] : 0;
  a10=(a10+a12);
  a10=(a07*a10);
  a44=(a44-a10);
  a10=(a44*a14);
  a42=(a42+a10);
  a10=6.;
  a12=arg[3]? arg[3][30] : 0;
  a10=(a10*a12);
  a10=(a10*a14);
  a42=(a42+a10);
  a10=(a42*a01);
  a41=(a12*a01);
  a48=(a41*a26);
  a10=(a10+a48);
  a48=(a41*a29);
  a10=(a10+a48);
  a48=(a41*a32);
  a10=(a10+a48);
  a35=(a35*a14);
  a10=(a10-a35);
  a35=(a41*a15);
  a10=(a10-a35);
  a35=(a41*a19);
  a10=(a10-a35);
  a41=(a41*a23);
  a10=(a10-a41);
  a41=arg[3]? arg[3][28] : 0;
  a35=(a27*a41);
  a48=arg[3]? arg[3][7] : 0;
  a48=(a03-a48);
  a48=(a35*a48);
  a10=(a10+a48);
  a48=(a16*a41);
  a49=arg[3]? arg[3][8] : 0;
  a49=(a03-a49);
  a49=(a48*a49);
  a10=(a10+a49);
  a49=(a30*a41);
  a50=arg[3]? arg[3][9] : 0;
  a50=(a03-a50);
  a50=(a49*a50);
  a10=(a10+a50);
  a50=(a20*a41);
  a51=arg[3]? arg[3][10] : 0;
  a51=(a03-a51);
  a51=(a50*a51);
  a10=(a10+a51);
  a51=(a33*a41);
  a52=arg[3]? arg[3][11] : 0;
  a52=(a03-a52);
  a52=(a51*a52);
  a10=(a10+a52);
  a52=(a24*a41);
  a53=arg[3]? arg[3][12] : 0;
  a53=(a03-a53);
  a53=(a52*a53);
  a10=(a10+a53);
  a53=(a09*a10);
  a38=(a38-a53);
  a53=(a37*a13);
  a54=(a34*a06);
  a53=(a53-a54);
  a36=(a36*a14);
  a54=(a12*a04);
  a55=(a54*a15);
  a36=(a36+a55);
  a55=(a54*a19);
  a36=(a36+a55);
  a55=(a54*a23);
  a36=(a36+a55);
  a42=(a42*a04);
  a36=(a36-a42);
  a42=(a54*a26);
  a36=(a36-a42);
  a42=(a54*a29);
  a36=(a36-a42);
  a54=(a54*a32);
  a36=(a36-a54);
  a54=arg[3]? arg[3][13] : 0;
  a54=(a54-a00);
  a54=(a35*a54);
  a36=(a36+a54);
  a54=arg[3]? arg[3][14] : 0;
  a54=(a54-a00);
  a54=(a48*a54);
  a36=(a36+a54);
  a54=arg[3]? arg[3][15] : 0;
  a54=(a54-a00);
  a54=(a49*a54);
  a36=(a36+a54);
  a54=arg[3]? arg[3][16] : 0;
  a54=(a54-a00);
  a54=(a50*a54);
  a36=(a36+a54);
  a54=arg[3]? arg[3][17] : 0;
  a54=(a54-a00);
  a54=(a51*a54);
  a36=(a36+a54);
  a54=arg[3]? arg[3][18] : 0;
  a54=(a54-a00);
  a54=(a52*a54);
  a36=(a36+a54);
  a54=(a53*a36);
  a38=(a38+a54);
  a54=arg[4]? arg[4][0] : 0;
  a38=(a38*a54);
  a42=(a38*a00);
  a05=(a05-a42);
  a42=(a03*a14);
  a55=(a08*a01);
  a42=(a42-a55);
  a55=(a42*a14);
  a05=(a05-a55);
  a55=(a18*a09);
  a56=(a28*a09);
  a57=(a31*a09);
  a56=(a56+a57);
  a57=(a17*a09);
  a56=(a56+a57);
  a55=(a55-a56);
  a56=(a21*a09);
  a55=(a55+a56);
  a56=(a25*a09);
  a55=(a55+a56);
  a09=(a22*a09);
  a55=(a55-a09);
  a09=(a34*a37);
  a13=(a13*a44);
  a09=(a09-a13);
  a13=(a36*a09);
  a55=(a55+a13);
  a11=(a11*a44);
  a34=casadi_sq(a34);
  a11=(a11-a34);
  a11=(a10*a11);
  a55=(a55+a11);
  a11=(a55*a54);
  a11=(a11*a08);
  a05=(a05+a11);
  a11=arg[0]? arg[0][8] : 0;
  a34=casadi_sq(a11);
  a34=(2.*a34);
  a13=-1.;
  a56=arg[0]? arg[0][9] : 0;
  a57=casadi_sq(a56);
  a57=(2.*a57);
  a13=(a13+a57);
  a57=(a34+a13);
  a57=(a05*a57);
  a58=arg[0]? arg[0][6] : 0;
  a59=(2.*a58);
  a60=(a59*a11);
  a61=arg[0]? arg[0][7] : 0;
  a62=(2.*a61);
  a63=(a62*a56);
  a63=(a60+a63);
  a42=(a42*a01);
  a64=(a08*a04);
  a65=(a00*a14);
  a64=(a64-a65);
  a65=(a64*a04);
  a42=(a42-a65);
  a55=(a55*a54);
  a65=(a55*a03);
  a42=(a42-a65);
  a65=(a28*a53);
  a66=(a31*a53);
  a65=(a65+a66);
  a66=(a17*a53);
  a65=(a65+a66);
  a66=(a18*a53);
  a65=(a65-a66);
  a66=(a21*a53);
  a65=(a65-a66);
  a66=(a25*a53);
  a65=(a65-a66);
  a22=(a22*a53);
  a65=(a65+a22);
  a10=(a10*a09);
  a65=(a65+a10);
  a06=(a06*a44);
  a37=casadi_sq(a37);
  a06=(a06-a37);
  a36=(a36*a06);
  a65=(a65+a36);
  a36=(a65*a54);
  a36=(a36*a00);
  a42=(a42+a36);
  a36=(a63*a42);
  a57=(a57-a36);
  a64=(a64*a14);
  a03=(a38*a03);
  a64=(a64+a03);
  a02=(a02*a01);
  a64=(a64-a02);
  a65=(a65*a54);
  a08=(a65*a08);
  a64=(a64-a08);
  a08=(2.*a61);
  a08=(a08*a11);
  a54=(a59*a56);
  a08=(a08-a54);
  a08=(a64*a08);
  a57=(a57-a08);
  a63=(a63*a41);
  a27=(a27*a63);
  a30=(a30*a63);
  a27=(a27+a30);
  a33=(a33*a63);
  a27=(a27+a33);
  a16=(a16*a63);
  a27=(a27+a16);
  a20=(a20*a63);
  a27=(a27+a20);
  a24=(a24*a63);
  a27=(a27+a24);
  a24=arg[4]? arg[4][1] : 0;
  a27=(a27*a24);
  a57=(a57+a27);
  if (res[0]!=0) res[0][3]=a57;
  a57=casadi_sq(a61);
  a57=(2.*a57);
  a13=(a13+a57);
  a13=(a64*a13);
  a27=(2.*a11);
  a27=(a27*a56);
  a59=(a59*a61);
  a63=(a27-a59);
  a20=(a42*a63);
  a62=(a62*a11);
  a54=(a54+a62);
  a54=(a05*a54);
  a20=(a20+a54);
  a13=(a13-a20);
  a20=(a35*a63);
  a54=(a48*a63);
  a20=(a20+a54);
  a54=(a49*a63);
  a20=(a20+a54);
  a54=(a50*a63);
  a20=(a20+a54);
  a54=(a51*a63);
  a20=(a20+a54);
  a63=(a52*a63);
  a20=(a20+a63);
  a20=(a20*a24);
  a13=(a13+a20);
  if (res[0]!=0) res[0][4]=a13;
  a13=1.;
  a13=(a13-a34);
  a13=(a13-a57);
  a35=(a35*a13);
  a48=(a48*a13);
  a35=(a35+a48);
  a49=(a49*a13);
  a35=(a35+a49);
  a50=(a50*a13);
  a35=(a35+a50);
  a51=(a51*a13);
  a35=(a35+a51);
  a52=(a52*a13);
  a35=(a35+a52);
  a52=arg[3]? arg[3][40] : 0;
  a52=(a52*a07);
  a35=(a35-a52);
  a35=(a35*a24);
  a42=(a42*a13);
  a59=(a59+a27);
  a64=(a64*a59);
  a42=(a42+a64);
  a64=(2.*a61);
  a64=(a64*a56);
  a64=(a64-a60);
  a05=(a05*a64);
  a42=(a42+a05);
  a35=(a35-a42);
  if (res[0]!=0) res[0][5]=a35;
  a35=5.0000000000000000e-01;
  a01=(a35*a01);
  a42=(a01*a61);
  a05=(a35*a11);
  a64=(a05*a04);
  a42=(a42+a64);
  a64=(a35*a56);
  a60=(a64*a14);
  a42=(a42+a60);
  a42=(-a42);
  if (res[0]!=0) res[0][6]=a42;
  a42=(a01*a58);
  a05=(a05*a14);
  a42=(a42+a05);
  a64=(a64*a04);
  a42=(a42-a64);
  if (res[0]!=0) res[0][7]=a42;
  a56=(a01*a56);
  a58=(a35*a58);
  a42=(a58*a04);
  a56=(a56+a42);
  a35=(a35*a61);
  a61=(a35*a14);
  a56=(a56-a61);
  if (res[0]!=0) res[0][8]=a56;
  a58=(a58*a14);
  a35=(a35*a04);
  a58=(a58+a35);
  a01=(a01*a11);
  a58=(a58-a01);
  if (res[0]!=0) res[0][9]=a58;
  if (res[0]!=0) res[0][10]=a65;
  if (res[0]!=0) res[0][11]=a55;
  if (res[0]!=0) res[0][12]=a38;
  a38=(a38*a12);
  a28=(a28+a38);
  a12=arg[4]? arg[4][2] : 0;
  a28=(a28*a12);
  a28=(-a28);
  if (res[0]!=0) res[0][13]=a28;
  a18=(a38-a18);
  a18=(a18*a12);
  if (res[0]!=0) res[0][14]=a18;
  a31=(a31+a38);
  a31=(a31*a12);
  a31=(-a31);
  if (res[0]!=0) res[0][15]=a31;
  a21=(a38-a21);
  a21=(a21*a12);
  if (res[0]!=0) res[0][16]=a21;
  a17=(a17+a38);
  a17=(a17*a12);
  a17=(-a17);
  if (res[0]!=0) res[0][17]=a17;
  a38=(a38-a25);
  a38=(a38*a12);
  if (res[0]!=0) res[0][18]=a38;
  a38=arg[0]? arg[0][25] : 0;
  a12=arg[3]? arg[3][31] : 0;
  a43=(a12*a43);
  a43=(a38-a43);
  a25=arg[3]? arg[3][33] : 0;
  a26=(a25*a26);
  a43=(a43-a26);
  a26=arg[4]? arg[4][3] : 0;
  a43=(a43*a26);
  if (res[0]!=0) res[0][19]=a43;
  a43=arg[0]? arg[0][26] : 0;
  a40=(a12*a40);
  a40=(a43-a40);
  a15=(a25*a15);
  a40=(a40-a15);
  a40=(a40*a26);
  if (res[0]!=0) res[0][20]=a40;
  a40=arg[0]? arg[0][27] : 0;
  a47=(a12*a47);
  a47=(a40-a47);
  a29=(a25*a29);
  a47=(a47-a29);
  a47=(a47*a26);
  if (res[0]!=0) res[0][21]=a47;
  a47=arg[0]? arg[0][28] : 0;
  a45=(a12*a45);
  a45=(a47-a45);
  a19=(a25*a19);
  a45=(a45-a19);
  a45=(a45*a26);
  if (res[0]!=0) res[0][22]=a45;
  a45=arg[0]? arg[0][29] : 0;
  a39=(a12*a39);
  a39=(a45-a39);
  a32=(a25*a32);
  a39=(a39-a32);
  a39=(a39*a26);
  if (res[0]!=0) res[0][23]=a39;
  a39=arg[0]? arg[0][30] : 0;
  a12=(a12*a46);
  a12=(a39-a12);
  a25=(a25*a23);
  a12=(a12-a25);
  a12=(a12*a26);
  if (res[0]!=0) res[0][24]=a12;
  a12=arg[3]? arg[3][38] : 0;
  a26=arg[1]? arg[1][0] : 0;
  a26=(a12*a26);
  a26=(a26-a38);
  a38=arg[4]? arg[4][4] : 0;
  a26=(a26*a38);
  if (res[0]!=0) res[0][25]=a26;
  a26=arg[1]? arg[1][1] : 0;
  a26=(a12*a26);
  a26=(a26-a43);
  a26=(a26*a38);
  if (res[0]!=0) res[0][26]=a26;
  a26=arg[1]? arg[1][2] : 0;
  a26=(a12*a26);
  a26=(a26-a40);
  a26=(a26*a38);
  if (res[0]!=0) res[0][27]=a26;
  a26=arg[1]? arg[1][3] : 0;
  a26=(a12*a26);
  a26=(a26-a47);
  a26=(a26*a38);
  if (res[0]!=0) res[0][28]=a26;
  a26=arg[1]? arg[1][4] : 0;
  a26=(a12*a26);
  a26=(a26-a45);
  a26=(a26*a38);
  if (res[0]!=0) res[0][29]=a26;
  a26=arg[1]? arg[1][5] : 0;
  a12=(a12*a26);
  a12=(a12-a39);
  a12=(a12*a38);
  if (res[0]!=0) res[0][30]=a12;
  return 0;
}

int hexa_x_full_kernel_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_dynamics_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_dynamics_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_dynamics_release(int mem) {
}

void hexa_x_full_kernel_dynamics_incref(void) {
}

void hexa_x_full_kernel_dynamics_decref(void) {
}

casadi_int hexa_x_full_kernel_dynamics_n_in(void) { return 5;}

casadi_int hexa_x_full_kernel_dynamics_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_x_full_kernel_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_dynamics_reciprocals:(i0[41])->(o0[5]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[0]? arg[0][2] : 0;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[0]? arg[0][27] : 0;
  a3=casadi_sq(a2);
  a4=arg[0]? arg[0][25] : 0;
  a5=casadi_sq(a4);
  a6=(a3+a5);
  a6=(a1*a6);
  a0=(a0-a6);
  a6=arg[0]? arg[0][1] : 0;
  a7=arg[0]? arg[0][26] : 0;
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
  a1=arg[0]? arg[0][30] : 0;
  a1=(1./a1);
  if (res[0]!=0) res[0][2]=a1;
  a1=arg[0]? arg[0][32] : 0;
  a1=(1./a1);
  if (res[0]!=0) res[0][3]=a1;
  a1=arg[0]? arg[0][39] : 0;
  a1=(1./a1);
  if (res[0]!=0) res[0][4]=a1;
  return 0;
}

int hexa_x_full_kernel_dynamics_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_dynamics_reciprocals_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_dynamics_reciprocals_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_dynamics_reciprocals_release(int mem) {
}

void hexa_x_full_kernel_dynamics_reciprocals_incref(void) {
}

void hexa_x_full_kernel_dynamics_reciprocals_decref(void) {
}

casadi_int hexa_x_full_kernel_dynamics_reciprocals_n_in(void) { return 1;}

casadi_int hexa_x_full_kernel_dynamics_reciprocals_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_dynamics_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_dynamics_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_dynamics_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_dynamics_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_dynamics_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

int hexa_x_full_kernel_dynamics_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_dynamics_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_jac_x:(x[31],u[6],d[3],p[41])->(df_dx[31x31]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  casadi_real a96;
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
  if (res[0]!=0) res[0][75]=a00;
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
  a01=1.;
  if (res[0]!=0) res[0][93]=a01;
  if (res[0]!=0) res[0][94]=a00;
  if (res[0]!=0) res[0][95]=a00;
  if (res[0]!=0) res[0][96]=a00;
  if (res[0]!=0) res[0][97]=a00;
  if (res[0]!=0) res[0][98]=a00;
  if (res[0]!=0) res[0][99]=a00;
  if (res[0]!=0) res[0][100]=a00;
  if (res[0]!=0) res[0][101]=a00;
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
  if (res[0]!=0) res[0][125]=a01;
  if (res[0]!=0) res[0][126]=a00;
  if (res[0]!=0) res[0][127]=a00;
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
  if (res[0]!=0) res[0][153]=a00;
  if (res[0]!=0) res[0][154]=a00;
  if (res[0]!=0) res[0][155]=a00;
  if (res[0]!=0) res[0][156]=a00;
  if (res[0]!=0) res[0][157]=a01;
  if (res[0]!=0) res[0][158]=a00;
  if (res[0]!=0) res[0][159]=a00;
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
  if (res[0]!=0) res[0][178]=a00;
  if (res[0]!=0) res[0][179]=a00;
  if (res[0]!=0) res[0][180]=a00;
  if (res[0]!=0) res[0][181]=a00;
  if (res[0]!=0) res[0][182]=a00;
  if (res[0]!=0) res[0][183]=a00;
  if (res[0]!=0) res[0][184]=a00;
  if (res[0]!=0) res[0][185]=a00;
  if (res[0]!=0) res[0][186]=a00;
  if (res[0]!=0) res[0][187]=a00;
  if (res[0]!=0) res[0][188]=a00;
  a02=arg[3]? arg[3][27] : 0;
  a03=arg[0]? arg[0][11] : 0;
  a04=(a02*a03);
  a05=arg[3]? arg[3][26] : 0;
  a06=arg[0]? arg[0][12] : 0;
  a07=(a05*a06);
  a04=(a04-a07);
  a07=(a04*a06);
  a08=arg[3]? arg[3][2] : 0;
  a09=arg[3]? arg[3][0] : 0;
  a10=casadi_sq(a02);
  a11=arg[3]? arg[3][25] : 0;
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
  a18=arg[0]? arg[0][14] : 0;
  a19=casadi_sq(a18);
  a20=arg[3]? arg[3][29] : 0;
  a21=(a19*a20);
  a22=arg[0]? arg[0][16] : 0;
  a23=casadi_sq(a22);
  a24=(a23*a20);
  a25=(a21+a24);
  a26=arg[0]? arg[0][18] : 0;
  a27=casadi_sq(a26);
  a28=(a27*a20);
  a25=(a25+a28);
  a29=arg[0]? arg[0][13] : 0;
  a30=casadi_sq(a29);
  a31=(a30*a20);
  a25=(a25-a31);
  a32=arg[0]? arg[0][15] : 0;
  a33=casadi_sq(a32);
  a34=(a33*a20);
  a25=(a25-a34);
  a35=arg[0]? arg[0][17] : 0;
  a36=casadi_sq(a35);
  a37=(a36*a20);
  a25=(a25-a37);
  a38=arg[3]? arg[3][5] : 0;
  a16=(a16*a02);
  a38=(a38+a16);
  a16=(a38*a06);
  a39=arg[0]? arg[0][10] : 0;
  a40=(a13*a39);
  a16=(a16+a40);
  a40=(a15*a03);
  a16=(a16+a40);
  a40=(a16*a03);
  a25=(a25+a40);
  a40=(a08*a03);
  a41=arg[3]? arg[3][6] : 0;
  a42=(a05*a02);
  a42=(a42*a09);
  a41=(a41+a42);
  a42=(a41*a06);
  a40=(a40+a42);
  a42=(a15*a39);
  a40=(a40+a42);
  a42=(a40*a39);
  a25=(a25-a42);
  a42=(a10*a25);
  a43=arg[3]? arg[3][35] : 0;
  a44=(a43*a18);
  a21=(a21+a44);
  a44=arg[0]? arg[0][20] : 0;
  a45=arg[3]? arg[3][34] : 0;
  a44=(a44*a45);
  a21=(a21-a44);
  a44=arg[3]? arg[3][36] : 0;
  a46=(a44*a18);
  a47=arg[3]? arg[3][37] : 0;
  a47=casadi_sq(a47);
  a48=(a47+a19);
  a48=sqrt(a48);
  a46=(a46/a48);
  a21=(a21+a46);
  a49=(a10*a21);
  a50=(a43*a22);
  a24=(a24+a50);
  a50=arg[0]? arg[0][22] : 0;
  a50=(a50*a45);
  a24=(a24-a50);
  a50=(a44*a22);
  a51=(a47+a23);
  a51=sqrt(a51);
  a50=(a50/a51);
  a24=(a24+a50);
  a52=(a10*a24);
  a49=(a49+a52);
  a52=(a43*a26);
  a28=(a28+a52);
  a52=arg[0]? arg[0][24] : 0;
  a52=(a52*a45);
  a28=(a28-a52);
  a52=(a44*a26);
  a53=(a47+a27);
  a53=sqrt(a53);
  a52=(a52/a53);
  a28=(a28+a52);
  a54=(a10*a28);
  a49=(a49+a54);
  a42=(a42-a49);
  a49=(a43*a29);
  a31=(a31+a49);
  a49=arg[0]? arg[0][19] : 0;
  a49=(a49*a45);
  a31=(a31-a49);
  a49=(a44*a29);
  a54=(a30+a47);
  a54=sqrt(a54);
  a49=(a49/a54);
  a31=(a31+a49);
  a55=(a10*a31);
  a42=(a42+a55);
  a55=(a43*a32);
  a34=(a34+a55);
  a55=arg[0]? arg[0][21] : 0;
  a55=(a55*a45);
  a34=(a34-a55);
  a55=(a44*a32);
  a56=(a47+a33);
  a56=sqrt(a56);
  a55=(a55/a56);
  a34=(a34+a55);
  a57=(a10*a34);
  a42=(a42+a57);
  a57=(a43*a35);
  a37=(a37+a57);
  a57=arg[0]? arg[0][23] : 0;
  a57=(a57*a45);
  a37=(a37-a57);
  a57=(a44*a35);
  a47=(a47+a36);
  a47=sqrt(a47);
  a57=(a57/a47);
  a37=(a37+a57);
  a58=(a10*a37);
  a42=(a42+a58);
  a58=(a41*a13);
  a59=(a38*a15);
  a58=(a58-a59);
  a59=(a38*a39);
  a60=(a41*a03);
  a59=(a59+a60);
  a60=arg[3]? arg[3][3] : 0;
  a12=(a12+a14);
  a12=(a09*a12);
  a60=(a60-a12);
  a12=(a60*a06);
  a59=(a59+a12);
  a12=6.;
  a14=arg[3]? arg[3][30] : 0;
  a12=(a12*a14);
  a61=(a12*a06);
  a59=(a59+a61);
  a61=(a59*a39);
  a62=(a14*a39);
  a63=(a62*a29);
  a61=(a61+a63);
  a63=(a62*a32);
  a61=(a61+a63);
  a63=(a62*a35);
  a61=(a61+a63);
  a63=(a16*a06);
  a61=(a61-a63);
  a63=(a62*a18);
  a61=(a61-a63);
  a63=(a62*a22);
  a61=(a61-a63);
  a63=(a62*a26);
  a61=(a61-a63);
  a63=arg[3]? arg[3][28] : 0;
  a64=(a30*a63);
  a65=arg[3]? arg[3][7] : 0;
  a65=(a11-a65);
  a66=(a64*a65);
  a61=(a61+a66);
  a66=(a19*a63);
  a67=arg[3]? arg[3][8] : 0;
  a67=(a11-a67);
  a68=(a66*a67);
  a61=(a61+a68);
  a68=(a33*a63);
  a69=arg[3]? arg[3][9] : 0;
  a69=(a11-a69);
  a70=(a68*a69);
  a61=(a61+a70);
  a70=(a23*a63);
  a71=arg[3]? arg[3][10] : 0;
  a71=(a11-a71);
  a72=(a70*a71);
  a61=(a61+a72);
  a72=(a36*a63);
  a73=arg[3]? arg[3][11] : 0;
  a73=(a11-a73);
  a74=(a72*a73);
  a61=(a61+a74);
  a74=(a27*a63);
  a75=arg[3]? arg[3][12] : 0;
  a75=(a11-a75);
  a76=(a74*a75);
  a61=(a61+a76);
  a76=(a58*a61);
  a42=(a42-a76);
  a76=(a41*a15);
  a77=(a38*a08);
  a76=(a76-a77);
  a77=(a40*a06);
  a78=(a14*a03);
  a79=(a78*a18);
  a77=(a77+a79);
  a79=(a78*a22);
  a77=(a77+a79);
  a79=(a78*a26);
  a77=(a77+a79);
  a79=(a59*a03);
  a77=(a77-a79);
  a79=(a78*a29);
  a77=(a77-a79);
  a79=(a78*a32);
  a77=(a77-a79);
  a79=(a78*a35);
  a77=(a77-a79);
  a79=arg[3]? arg[3][13] : 0;
  a79=(a79-a05);
  a80=(a64*a79);
  a77=(a77+a80);
  a80=arg[3]? arg[3][14] : 0;
  a80=(a80-a05);
  a81=(a66*a80);
  a77=(a77+a81);
  a81=arg[3]? arg[3][15] : 0;
  a81=(a81-a05);
  a82=(a68*a81);
  a77=(a77+a82);
  a82=arg[3]? arg[3][16] : 0;
  a82=(a82-a05);
  a83=(a70*a82);
  a77=(a77+a83);
  a83=arg[3]? arg[3][17] : 0;
  a83=(a83-a05);
  a84=(a72*a83);
  a77=(a77+a84);
  a84=arg[3]? arg[3][18] : 0;
  a84=(a84-a05);
  a85=(a74*a84);
  a77=(a77+a85);
  a85=(a76*a77);
  a42=(a42+a85);
  a85=(a08*a13);
  a85=(a85*a60);
  a86=casadi_sq(a38);
  a87=(a86*a08);
  a88=casadi_sq(a41);
  a89=(a88*a13);
  a87=(a87+a89);
  a17=(a17*a60);
  a87=(a87+a17);
  a85=(a85-a87);
  a87=(2.*a38);
  a87=(a87*a41);
  a87=(a87*a15);
  a85=(a85+a87);
  a42=(a42/a85);
  a87=(a42*a11);
  a07=(a07+a87);
  a87=(a05*a39);
  a17=(a11*a03);
  a87=(a87-a17);
  a17=(a87*a39);
  a07=(a07-a17);
  a17=(a31*a76);
  a89=(a34*a76);
  a17=(a17+a89);
  a89=(a37*a76);
  a17=(a17+a89);
  a89=(a21*a76);
  a17=(a17-a89);
  a89=(a24*a76);
  a17=(a17-a89);
  a89=(a28*a76);
  a17=(a17-a89);
  a89=(a25*a76);
  a17=(a17+a89);
  a89=(a38*a41);
  a90=(a15*a60);
  a89=(a89-a90);
  a90=(a61*a89);
  a17=(a17+a90);
  a90=(a08*a60);
  a90=(a90-a88);
  a88=(a77*a90);
  a17=(a17+a88);
  a88=(a17/a85);
  a88=(a88*a02);
  a07=(a07-a88);
  a88=arg[0]? arg[0][9] : 0;
  a91=(2.*a88);
  a92=(a07*a91);
  a93=(a11*a06);
  a94=(a02*a39);
  a93=(a93-a94);
  a94=(a93*a39);
  a95=(a04*a03);
  a94=(a94-a95);
  a21=(a21*a58);
  a31=(a31*a58);
  a34=(a34*a58);
  a31=(a31+a34);
  a37=(a37*a58);
  a31=(a31+a37);
  a21=(a21-a31);
  a24=(a24*a58);
  a21=(a21+a24);
  a28=(a28*a58);
  a21=(a21+a28);
  a25=(a25*a58);
  a21=(a21-a25);
  a77=(a77*a89);
  a21=(a21+a77);
  a77=(a13*a60);
  a77=(a77-a86);
  a61=(a61*a77);
  a21=(a21+a61);
  a61=(a21/a85);
  a61=(a61*a11);
  a94=(a94-a61);
  a17=(a17/a85);
  a17=(a17*a05);
  a94=(a94+a17);
  a17=arg[0]? arg[0][8] : 0;
  a61=(2.*a17);
  a86=(a94*a61);
  a92=(a92-a86);
  a86=(a63*a61);
  a25=(a30*a86);
  a28=(a33*a86);
  a25=(a25+a28);
  a28=(a36*a86);
  a25=(a25+a28);
  a28=(a19*a86);
  a25=(a25+a28);
  a28=(a23*a86);
  a25=(a25+a28);
  a86=(a27*a86);
  a25=(a25+a86);
  a25=(a25/a09);
  a92=(a92+a25);
  if (res[0]!=0) res[0][189]=a92;
  a92=(a87*a03);
  a42=(a42*a05);
  a92=(a92-a42);
  a42=(a93*a06);
  a92=(a92-a42);
  a21=(a21/a85);
  a21=(a21*a02);
  a92=(a92+a21);
  a91=(a92*a91);
  a21=arg[0]? arg[0][7] : 0;
  a42=(2.*a21);
  a25=(a94*a42);
  a91=(a91-a25);
  a25=(a64*a42);
  a86=(a66*a42);
  a25=(a25+a86);
  a86=(a68*a42);
  a25=(a25+a86);
  a86=(a70*a42);
  a25=(a25+a86);
  a86=(a72*a42);
  a25=(a25+a86);
  a86=(a74*a42);
  a25=(a25+a86);
  a25=(a25/a09);
  a91=(a91+a25);
  a91=(-a91);
  if (res[0]!=0) res[0][190]=a91;
  a42=(a07*a42);
  a61=(a92*a61);
  a42=(a42-a61);
  a42=(-a42);
  if (res[0]!=0) res[0][191]=a42;
  if (res[0]!=0) res[0][192]=a00;
  a42=5.0000000000000000e-01;
  a61=(a42*a39);
  if (res[0]!=0) res[0][193]=a61;
  a91=(a42*a03);
  if (res[0]!=0) res[0][194]=a91;
  a91=(a42*a06);
  if (res[0]!=0) res[0][195]=a91;
  if (res[0]!=0) res[0][196]=a00;
  if (res[0]!=0) res[0][197]=a00;
  if (res[0]!=0) res[0][198]=a00;
  if (res[0]!=0) res[0][199]=a00;
  if (res[0]!=0) res[0][200]=a00;
  if (res[0]!=0) res[0][201]=a00;
  if (res[0]!=0) res[0][202]=a00;
  if (res[0]!=0) res[0][203]=a00;
  if (res[0]!=0) res[0][204]=a00;
  if (res[0]!=0) res[0][205]=a00;
  if (res[0]!=0) res[0][206]=a00;
  if (res[0]!=0) res[0][207]=a00;
  if (res[0]!=0) res[0][208]=a00;
  if (res[0]!=0) res[0][209]=a00;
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
  a91=(2.*a88);
  a25=(a63*a91);
  a86=(a30*a25);
  a28=(a33*a25);
  a86=(a86+a28);
  a28=(a36*a25);
  a86=(a86+a28);
  a28=(a19*a25);
  a86=(a86+a28);
  a28=(a23*a25);
  a86=(a86+a28);
  a25=(a27*a25);
  a86=(a86+a25);
  a86=(a86/a09);
  a91=(a94*a91);
  a25=(2.*a17);
  a25=(a07*a25);
  a91=(a91+a25);
  a86=(a86-a91);
  if (res[0]!=0) res[0][220]=a86;
  a86=4.;
  a91=(a86*a21);
  a25=(a07*a91);
  a28=(2.*a17);
  a28=(a92*a28);
  a24=arg[0]? arg[0][6] : 0;
  a31=(2.*a24);
  a37=(a94*a31);
  a28=(a28-a37);
  a25=(a25-a28);
  a28=(a64*a31);
  a37=(a66*a31);
  a28=(a28+a37);
  a37=(a68*a31);
  a28=(a28+a37);
  a37=(a70*a31);
  a28=(a28+a37);
  a37=(a72*a31);
  a28=(a28+a37);
  a37=(a74*a31);
  a28=(a28+a37);
  a28=(a28/a09);
  a25=(a25-a28);
  if (res[0]!=0) res[0][221]=a25;
  a25=(a64*a91);
  a28=(a66*a91);
  a25=(a25+a28);
  a28=(a68*a91);
  a25=(a25+a28);
  a28=(a70*a91);
  a25=(a25+a28);
  a28=(a72*a91);
  a25=(a25+a28);
  a28=(a74*a91);
  a25=(a25+a28);
  a25=(a25/a09);
  a28=(a07*a31);
  a91=(a94*a91);
  a28=(a28-a91);
  a91=(2.*a88);
  a91=(a92*a91);
  a28=(a28+a91);
  a25=(a25+a28);
  a25=(-a25);
  if (res[0]!=0) res[0][222]=a25;
  a25=(-a61);
  if (res[0]!=0) res[0][223]=a25;
  if (res[0]!=0) res[0][224]=a00;
  a25=(a42*a06);
  a25=(-a25);
  if (res[0]!=0) res[0][225]=a25;
  a25=(a42*a03);
  if (res[0]!=0) res[0][226]=a25;
  if (res[0]!=0) res[0][227]=a00;
  if (res[0]!=0) res[0][228]=a00;
  if (res[0]!=0) res[0][229]=a00;
  if (res[0]!=0) res[0][230]=a00;
  if (res[0]!=0) res[0][231]=a00;
  if (res[0]!=0) res[0][232]=a00;
  if (res[0]!=0) res[0][233]=a00;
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
  a25=(a86*a17);
  a28=(a92*a25);
  a91=(a94*a31);
  a28=(a28-a91);
  a91=(2.*a21);
  a37=(a07*a91);
  a28=(a28-a37);
  a37=(a63*a31);
  a34=(a30*a37);
  a95=(a33*a37);
  a34=(a34+a95);
  a95=(a36*a37);
  a34=(a34+a95);
  a95=(a19*a37);
  a34=(a34+a95);
  a95=(a23*a37);
  a34=(a34+a95);
  a37=(a27*a37);
  a34=(a34+a37);
  a34=(a34/a09);
  a28=(a28+a34);
  if (res[0]!=0) res[0][251]=a28;
  a28=(2.*a88);
  a34=(a64*a28);
  a37=(a66*a28);
  a34=(a34+a37);
  a37=(a68*a28);
  a34=(a34+a37);
  a37=(a70*a28);
  a34=(a34+a37);
  a37=(a72*a28);
  a34=(a34+a37);
  a37=(a74*a28);
  a34=(a34+a37);
  a34=(a34/a09);
  a37=(a94*a28);
  a95=(2.*a21);
  a96=(a92*a95);
  a37=(a37+a96);
  a34=(a34-a37);
  if (res[0]!=0) res[0][252]=a34;
  a34=(a64*a25);
  a37=(a66*a25);
  a34=(a34+a37);
  a37=(a68*a25);
  a34=(a34+a37);
  a37=(a70*a25);
  a34=(a34+a37);
  a37=(a72*a25);
  a34=(a34+a37);
  a37=(a74*a25);
  a34=(a34+a37);
  a34=(a34/a09);
  a28=(a07*a28);
  a25=(a94*a25);
  a28=(a28-a25);
  a25=(a92*a31);
  a28=(a28-a25);
  a34=(a34+a28);
  a34=(-a34);
  if (res[0]!=0) res[0][253]=a34;
  a34=(a42*a03);
  a34=(-a34);
  if (res[0]!=0) res[0][254]=a34;
  a34=(a42*a06);
  if (res[0]!=0) res[0][255]=a34;
  if (res[0]!=0) res[0][256]=a00;
  a34=(-a61);
  if (res[0]!=0) res[0][257]=a34;
  if (res[0]!=0) res[0][258]=a00;
  if (res[0]!=0) res[0][259]=a00;
  if (res[0]!=0) res[0][260]=a00;
  if (res[0]!=0) res[0][261]=a00;
  if (res[0]!=0) res[0][262]=a00;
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
  if (res[0]!=0) res[0][281]=a00;
  a86=(a86*a88);
  a34=(a92*a86);
  a28=(a94*a95);
  a34=(a34-a28);
  a28=(a07*a31);
  a34=(a34+a28);
  a28=(a63*a95);
  a30=(a30*a28);
  a33=(a33*a28);
  a30=(a30+a33);
  a36=(a36*a28);
  a30=(a30+a36);
  a19=(a19*a28);
  a30=(a30+a19);
  a23=(a23*a28);
  a30=(a30+a23);
  a27=(a27*a28);
  a30=(a30+a27);
  a30=(a30/a09);
  a34=(a34+a30);
  if (res[0]!=0) res[0][282]=a34;
  a86=(a07*a86);
  a34=(2.*a17);
  a94=(a94*a34);
  a30=(a92*a31);
  a94=(a94+a30);
  a86=(a86-a94);
  a64=(a64*a34);
  a66=(a66*a34);
  a64=(a64+a66);
  a68=(a68*a34);
  a64=(a64+a68);
  a70=(a70*a34);
  a64=(a64+a70);
  a72=(a72*a34);
  a64=(a64+a72);
  a74=(a74*a34);
  a64=(a64+a74);
  a64=(a64/a09);
  a86=(a86+a64);
  if (res[0]!=0) res[0][283]=a86;
  a07=(a07*a34);
  a86=(2.*a21);
  a92=(a92*a86);
  a07=(a07+a92);
  a07=(-a07);
  if (res[0]!=0) res[0][284]=a07;
  a07=(a42*a06);
  a07=(-a07);
  if (res[0]!=0) res[0][285]=a07;
  a07=(a42*a03);
  a07=(-a07);
  if (res[0]!=0) res[0][286]=a07;
  if (res[0]!=0) res[0][287]=a61;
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
  if (res[0]!=0) res[0][306]=a00;
  if (res[0]!=0) res[0][307]=a00;
  if (res[0]!=0) res[0][308]=a00;
  if (res[0]!=0) res[0][309]=a00;
  if (res[0]!=0) res[0][310]=a00;
  if (res[0]!=0) res[0][311]=a00;
  if (res[0]!=0) res[0][312]=a00;
  a61=casadi_sq(a17);
  a61=(2.*a61);
  a07=-1.;
  a92=casadi_sq(a88);
  a92=(2.*a92);
  a07=(a07+a92);
  a92=(a61+a07);
  a64=(a03*a05);
  a74=(a03*a13);
  a72=(a39*a15);
  a72=(a72+a40);
  a74=(a74-a72);
  a72=(a10*a74);
  a70=(a39*a38);
  a70=(a70+a59);
  a68=(a29*a14);
  a70=(a70+a68);
  a68=(a32*a14);
  a70=(a70+a68);
  a68=(a35*a14);
  a70=(a70+a68);
  a13=(a06*a13);
  a70=(a70-a13);
  a13=(a18*a14);
  a70=(a70-a13);
  a13=(a22*a14);
  a70=(a70-a13);
  a13=(a26*a14);
  a70=(a70-a13);
  a13=(a58*a70);
  a72=(a72-a13);
  a13=(a06*a15);
  a68=(a03*a38);
  a13=(a13-a68);
  a68=(a76*a13);
  a72=(a72+a68);
  a72=(a72/a85);
  a68=(a05*a72);
  a64=(a64-a68);
  a68=(a06*a02);
  a64=(a64+a68);
  a68=(a89*a13);
  a66=(a58*a74);
  a68=(a68-a66);
  a66=(a77*a70);
  a68=(a68+a66);
  a66=(a68/a85);
  a66=(a02*a66);
  a64=(a64+a66);
  a66=(a92*a64);
  a94=(a31*a17);
  a30=(a95*a88);
  a30=(a94+a30);
  a27=(a39*a02);
  a27=(a93-a27);
  a68=(a68/a85);
  a28=(a11*a68);
  a27=(a27-a28);
  a74=(a76*a74);
  a70=(a89*a70);
  a74=(a74+a70);
  a13=(a90*a13);
  a74=(a74+a13);
  a13=(a74/a85);
  a13=(a05*a13);
  a27=(a27+a13);
  a13=(a30*a27);
  a66=(a66-a13);
  a91=(a91*a17);
  a13=(a31*a88);
  a91=(a91-a13);
  a70=(a11*a72);
  a28=(a39*a05);
  a28=(a28+a87);
  a70=(a70-a28);
  a74=(a74/a85);
  a28=(a02*a74);
  a70=(a70-a28);
  a28=(a91*a70);
  a66=(a66-a28);
  if (res[0]!=0) res[0][313]=a66;
  a66=casadi_sq(a21);
  a66=(2.*a66);
  a07=(a07+a66);
  a28=(a07*a70);
  a34=(a34*a88);
  a31=(a31*a21);
  a23=(a34-a31);
  a19=(a23*a27);
  a95=(a95*a17);
  a13=(a13+a95);
  a95=(a13*a64);
  a19=(a19+a95);
  a28=(a28-a19);
  if (res[0]!=0) res[0][314]=a28;
  a01=(a01-a61);
  a01=(a01-a66);
  a27=(a01*a27);
  a31=(a31+a34);
  a70=(a31*a70);
  a27=(a27+a70);
  a86=(a86*a88);
  a86=(a86-a94);
  a64=(a86*a64);
  a27=(a27+a64);
  a27=(-a27);
  if (res[0]!=0) res[0][315]=a27;
  a27=(a42*a21);
  a27=(-a27);
  if (res[0]!=0) res[0][316]=a27;
  a27=(a42*a24);
  if (res[0]!=0) res[0][317]=a27;
  a27=(a42*a88);
  if (res[0]!=0) res[0][318]=a27;
  a27=(a42*a17);
  a27=(-a27);
  if (res[0]!=0) res[0][319]=a27;
  if (res[0]!=0) res[0][320]=a74;
  if (res[0]!=0) res[0][321]=a68;
  if (res[0]!=0) res[0][322]=a72;
  a68=(-a72);
  if (res[0]!=0) res[0][323]=a68;
  if (res[0]!=0) res[0][324]=a72;
  a68=(-a72);
  if (res[0]!=0) res[0][325]=a68;
  if (res[0]!=0) res[0][326]=a72;
  a68=(-a72);
  if (res[0]!=0) res[0][327]=a68;
  if (res[0]!=0) res[0][328]=a72;
  if (res[0]!=0) res[0][329]=a00;
  if (res[0]!=0) res[0][330]=a00;
  if (res[0]!=0) res[0][331]=a00;
  if (res[0]!=0) res[0][332]=a00;
  if (res[0]!=0) res[0][333]=a00;
  if (res[0]!=0) res[0][334]=a00;
  if (res[0]!=0) res[0][335]=a00;
  if (res[0]!=0) res[0][336]=a00;
  if (res[0]!=0) res[0][337]=a00;
  if (res[0]!=0) res[0][338]=a00;
  if (res[0]!=0) res[0][339]=a00;
  if (res[0]!=0) res[0][340]=a00;
  if (res[0]!=0) res[0][341]=a00;
  if (res[0]!=0) res[0][342]=a00;
  if (res[0]!=0) res[0][343]=a00;
  a72=(a03*a11);
  a87=(a87-a72);
  a72=(a03*a15);
  a72=(a72+a16);
  a68=(a39*a08);
  a72=(a72-a68);
  a68=(a10*a72);
  a74=(a39*a41);
  a15=(a06*a15);
  a74=(a74-a15);
  a15=(a58*a74);
  a68=(a68-a15);
  a08=(a06*a08);
  a15=(a18*a14);
  a08=(a08+a15);
  a15=(a22*a14);
  a08=(a08+a15);
  a15=(a26*a14);
  a08=(a08+a15);
  a15=(a03*a41);
  a15=(a15+a59);
  a08=(a08-a15);
  a15=(a29*a14);
  a08=(a08-a15);
  a15=(a32*a14);
  a08=(a08-a15);
  a15=(a35*a14);
  a08=(a08-a15);
  a15=(a76*a08);
  a68=(a68+a15);
  a68=(a68/a85);
  a15=(a05*a68);
  a87=(a87-a15);
  a15=(a89*a08);
  a59=(a58*a72);
  a15=(a15-a59);
  a59=(a77*a74);
  a15=(a15+a59);
  a59=(a15/a85);
  a59=(a02*a59);
  a87=(a87+a59);
  a59=(a92*a87);
  a72=(a76*a72);
  a74=(a89*a74);
  a72=(a72+a74);
  a08=(a90*a08);
  a72=(a72+a08);
  a08=(a72/a85);
  a08=(a05*a08);
  a74=(a03*a02);
  a74=(a74+a04);
  a15=(a15/a85);
  a27=(a11*a15);
  a74=(a74+a27);
  a08=(a08-a74);
  a74=(a30*a08);
  a59=(a59-a74);
  a74=(a06*a02);
  a27=(a11*a68);
  a74=(a74+a27);
  a27=(a39*a11);
  a74=(a74+a27);
  a72=(a72/a85);
  a27=(a02*a72);
  a74=(a74-a27);
  a27=(a91*a74);
  a59=(a59-a27);
  if (res[0]!=0) res[0][344]=a59;
  a59=(a07*a74);
  a27=(a23*a08);
  a64=(a13*a87);
  a27=(a27+a64);
  a59=(a59-a27);
  if (res[0]!=0) res[0][345]=a59;
  a08=(a01*a08);
  a74=(a31*a74);
  a08=(a08+a74);
  a87=(a86*a87);
  a08=(a08+a87);
  a08=(-a08);
  if (res[0]!=0) res[0][346]=a08;
  a17=(a42*a17);
  a08=(-a17);
  if (res[0]!=0) res[0][347]=a08;
  a88=(a42*a88);
  a08=(-a88);
  if (res[0]!=0) res[0][348]=a08;
  a24=(a42*a24);
  if (res[0]!=0) res[0][349]=a24;
  a42=(a42*a21);
  if (res[0]!=0) res[0][350]=a42;
  if (res[0]!=0) res[0][351]=a72;
  if (res[0]!=0) res[0][352]=a15;
  if (res[0]!=0) res[0][353]=a68;
  a15=(-a68);
  if (res[0]!=0) res[0][354]=a15;
  if (res[0]!=0) res[0][355]=a68;
  a15=(-a68);
  if (res[0]!=0) res[0][356]=a15;
  if (res[0]!=0) res[0][357]=a68;
  a15=(-a68);
  if (res[0]!=0) res[0][358]=a15;
  if (res[0]!=0) res[0][359]=a68;
  if (res[0]!=0) res[0][360]=a00;
  if (res[0]!=0) res[0][361]=a00;
  if (res[0]!=0) res[0][362]=a00;
  if (res[0]!=0) res[0][363]=a00;
  if (res[0]!=0) res[0][364]=a00;
  if (res[0]!=0) res[0][365]=a00;
  if (res[0]!=0) res[0][366]=a00;
  if (res[0]!=0) res[0][367]=a00;
  if (res[0]!=0) res[0][368]=a00;
  if (res[0]!=0) res[0][369]=a00;
  if (res[0]!=0) res[0][370]=a00;
  if (res[0]!=0) res[0][371]=a00;
  if (res[0]!=0) res[0][372]=a00;
  if (res[0]!=0) res[0][373]=a00;
  if (res[0]!=0) res[0][374]=a00;
  a68=(a06*a41);
  a68=(a68+a40);
  a60=(a60+a12);
  a12=(a03*a60);
  a68=(a68-a12);
  a12=(a89*a68);
  a40=(a03*a38);
  a41=(a39*a41);
  a40=(a40-a41);
  a41=(a58*a40);
  a12=(a12-a41);
  a60=(a39*a60);
  a38=(a06*a38);
  a38=(a38+a16);
  a60=(a60-a38);
  a38=(a77*a60);
  a12=(a12+a38);
  a38=(a12/a85);
  a38=(a02*a38);
  a16=(a10*a40);
  a41=(a58*a60);
  a16=(a16-a41);
  a41=(a76*a68);
  a16=(a16+a41);
  a16=(a16/a85);
  a41=(a05*a16);
  a15=(a06*a11);
  a15=(a15+a93);
  a41=(a41+a15);
  a38=(a38-a41);
  a41=(a92*a38);
  a39=(a39*a11);
  a03=(a03*a05);
  a39=(a39+a03);
  a12=(a12/a85);
  a03=(a11*a12);
  a39=(a39-a03);
  a40=(a76*a40);
  a60=(a89*a60);
  a40=(a40+a60);
  a68=(a90*a68);
  a40=(a40+a68);
  a68=(a40/a85);
  a68=(a05*a68);
  a39=(a39+a68);
  a68=(a30*a39);
  a41=(a41-a68);
  a06=(a06*a05);
  a04=(a04-a06);
  a06=(a11*a16);
  a04=(a04+a06);
  a40=(a40/a85);
  a06=(a02*a40);
  a04=(a04-a06);
  a06=(a91*a04);
  a41=(a41-a06);
  if (res[0]!=0) res[0][375]=a41;
  a41=(a07*a04);
  a06=(a23*a39);
  a68=(a13*a38);
  a06=(a06+a68);
  a41=(a41-a06);
  if (res[0]!=0) res[0][376]=a41;
  a39=(a01*a39);
  a04=(a31*a04);
  a39=(a39+a04);
  a38=(a86*a38);
  a39=(a39+a38);
  a39=(-a39);
  if (res[0]!=0) res[0][377]=a39;
  a88=(-a88);
  if (res[0]!=0) res[0][378]=a88;
  if (res[0]!=0) res[0][379]=a17;
  a42=(-a42);
  if (res[0]!=0) res[0][380]=a42;
  if (res[0]!=0) res[0][381]=a24;
  if (res[0]!=0) res[0][382]=a40;
  if (res[0]!=0) res[0][383]=a12;
  if (res[0]!=0) res[0][384]=a16;
  a12=(-a16);
  if (res[0]!=0) res[0][385]=a12;
  if (res[0]!=0) res[0][386]=a16;
  a12=(-a16);
  if (res[0]!=0) res[0][387]=a12;
  if (res[0]!=0) res[0][388]=a16;
  a12=(-a16);
  if (res[0]!=0) res[0][389]=a12;
  if (res[0]!=0) res[0][390]=a16;
  if (res[0]!=0) res[0][391]=a00;
  if (res[0]!=0) res[0][392]=a00;
  if (res[0]!=0) res[0][393]=a00;
  if (res[0]!=0) res[0][394]=a00;
  if (res[0]!=0) res[0][395]=a00;
  if (res[0]!=0) res[0][396]=a00;
  if (res[0]!=0) res[0][397]=a00;
  if (res[0]!=0) res[0][398]=a00;
  if (res[0]!=0) res[0][399]=a00;
  if (res[0]!=0) res[0][400]=a00;
  if (res[0]!=0) res[0][401]=a00;
  if (res[0]!=0) res[0][402]=a00;
  if (res[0]!=0) res[0][403]=a00;
  if (res[0]!=0) res[0][404]=a00;
  if (res[0]!=0) res[0][405]=a00;
  a16=(2.*a29);
  a12=(a20*a16);
  a40=(a58*a12);
  a24=(a12+a43);
  a42=(a44/a54);
  a49=(a49/a54);
  a29=(a29/a54);
  a49=(a49*a29);
  a42=(a42-a49);
  a24=(a24+a42);
  a42=(a58*a24);
  a40=(a40-a42);
  a42=(a63*a16);
  a79=(a79*a42);
  a79=(a79-a78);
  a49=(a89*a79);
  a40=(a40+a49);
  a65=(a65*a42);
  a65=(a62+a65);
  a49=(a77*a65);
  a40=(a40+a49);
  a49=(a40/a85);
  a49=(a02*a49);
  a29=(a10*a24);
  a54=(a10*a12);
  a29=(a29-a54);
  a54=(a58*a65);
  a29=(a29-a54);
  a54=(a76*a79);
  a29=(a29+a54);
  a29=(a29/a85);
  a54=(a05*a29);
  a49=(a49-a54);
  a54=(a92*a49);
  a17=(a76*a24);
  a12=(a76*a12);
  a17=(a17-a12);
  a65=(a89*a65);
  a17=(a17+a65);
  a79=(a90*a79);
  a17=(a17+a79);
  a79=(a17/a85);
  a79=(a05*a79);
  a40=(a40/a85);
  a65=(a11*a40);
  a79=(a79-a65);
  a65=(a30*a79);
  a54=(a54-a65);
  a65=(a11*a29);
  a17=(a17/a85);
  a12=(a02*a17);
  a65=(a65-a12);
  a12=(a91*a65);
  a54=(a54-a12);
  a12=(a30*a63);
  a16=(a12*a16);
  a16=(a16/a09);
  a54=(a54+a16);
  if (res[0]!=0) res[0][406]=a54;
  a54=(a07*a65);
  a16=(a23*a79);
  a88=(a13*a49);
  a16=(a16+a88);
  a54=(a54-a16);
  a16=(a23*a42);
  a16=(a16/a09);
  a54=(a54+a16);
  if (res[0]!=0) res[0][407]=a54;
  a42=(a01*a42);
  a42=(a42/a09);
  a79=(a01*a79);
  a65=(a31*a65);
  a79=(a79+a65);
  a49=(a86*a49);
  a79=(a79+a49);
  a42=(a42-a79);
  if (res[0]!=0) res[0][408]=a42;
  if (res[0]!=0) res[0][409]=a00;
  if (res[0]!=0) res[0][410]=a00;
  if (res[0]!=0) res[0][411]=a00;
  if (res[0]!=0) res[0][412]=a00;
  if (res[0]!=0) res[0][413]=a17;
  if (res[0]!=0) res[0][414]=a40;
  if (res[0]!=0) res[0][415]=a29;
  a40=(a14*a29);
  a24=(a24+a40);
  a24=(a24/a14);
  a24=(-a24);
  if (res[0]!=0) res[0][416]=a24;
  if (res[0]!=0) res[0][417]=a29;
  a24=(-a29);
  if (res[0]!=0) res[0][418]=a24;
  if (res[0]!=0) res[0][419]=a29;
  a24=(-a29);
  if (res[0]!=0) res[0][420]=a24;
  if (res[0]!=0) res[0][421]=a29;
  a29=arg[3]? arg[3][33] : 0;
  a24=arg[3]? arg[3][32] : 0;
  a40=(a29/a24);
  a40=(-a40);
  if (res[0]!=0) res[0][422]=a40;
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
  a40=(2.*a18);
  a17=(a20*a40);
  a42=(a17+a43);
  a79=(a44/a48);
  a46=(a46/a48);
  a18=(a18/a48);
  a46=(a46*a18);
  a79=(a79-a46);
  a42=(a42+a79);
  a79=(a58*a42);
  a46=(a58*a17);
  a79=(a79-a46);
  a46=(a63*a40);
  a80=(a80*a46);
  a80=(a78+a80);
  a18=(a89*a80);
  a79=(a79+a18);
  a67=(a67*a46);
  a67=(a67-a62);
  a18=(a77*a67);
  a79=(a79+a18);
  a18=(a79/a85);
  a18=(a02*a18);
  a48=(a10*a17);
  a49=(a10*a42);
  a48=(a48-a49);
  a49=(a58*a67);
  a48=(a48-a49);
  a49=(a76*a80);
  a48=(a48+a49);
  a48=(a48/a85);
  a49=(a05*a48);
  a18=(a18-a49);
  a49=(a92*a18);
  a17=(a76*a17);
  a65=(a76*a42);
  a17=(a17-a65);
  a67=(a89*a67);
  a17=(a17+a67);
  a80=(a90*a80);
  a17=(a17+a80);
  a80=(a17/a85);
  a80=(a05*a80);
  a79=(a79/a85);
  a67=(a11*a79);
  a80=(a80-a67);
  a67=(a30*a80);
  a49=(a49-a67);
  a67=(a11*a48);
  a17=(a17/a85);
  a65=(a02*a17);
  a67=(a67-a65);
  a65=(a91*a67);
  a49=(a49-a65);
  a40=(a12*a40);
  a40=(a40/a09);
  a49=(a49+a40);
  if (res[0]!=0) res[0][437]=a49;
  a49=(a07*a67);
  a40=(a23*a80);
  a65=(a13*a18);
  a40=(a40+a65);
  a49=(a49-a40);
  a40=(a23*a46);
  a40=(a40/a09);
  a49=(a49+a40);
  if (res[0]!=0) res[0][438]=a49;
  a46=(a01*a46);
  a46=(a46/a09);
  a80=(a01*a80);
  a67=(a31*a67);
  a80=(a80+a67);
  a18=(a86*a18);
  a80=(a80+a18);
  a46=(a46-a80);
  if (res[0]!=0) res[0][439]=a46;
  if (res[0]!=0) res[0][440]=a00;
  if (res[0]!=0) res[0][441]=a00;
  if (res[0]!=0) res[0][442]=a00;
  if (res[0]!=0) res[0][443]=a00;
  if (res[0]!=0) res[0][444]=a17;
  if (res[0]!=0) res[0][445]=a79;
  if (res[0]!=0) res[0][446]=a48;
  a79=(-a48);
  if (res[0]!=0) res[0][447]=a79;
  a79=(a14*a48);
  a79=(a79-a42);
  a79=(a79/a14);
  if (res[0]!=0) res[0][448]=a79;
  a79=(-a48);
  if (res[0]!=0) res[0][449]=a79;
  if (res[0]!=0) res[0][450]=a48;
  a79=(-a48);
  if (res[0]!=0) res[0][451]=a79;
  if (res[0]!=0) res[0][452]=a48;
  if (res[0]!=0) res[0][453]=a00;
  a48=(a29/a24);
  a48=(-a48);
  if (res[0]!=0) res[0][454]=a48;
  if (res[0]!=0) res[0][455]=a00;
  if (res[0]!=0) res[0][456]=a00;
  if (res[0]!=0) res[0][457]=a00;
  if (res[0]!=0) res[0][458]=a00;
  if (res[0]!=0) res[0][459]=a00;
  if (res[0]!=0) res[0][460]=a00;
  if (res[0]!=0) res[0][461]=a00;
  if (res[0]!=0) res[0][462]=a00;
  if (res[0]!=0) res[0][463]=a00;
  if (res[0]!=0) res[0][464]=a00;
  if (res[0]!=0) res[0][465]=a00;
  if (res[0]!=0) res[0][466]=a00;
  if (res[0]!=0) res[0][467]=a00;
  a48=(2.*a32);
  a79=(a20*a48);
  a42=(a58*a79);
  a17=(a79+a43);
  a46=(a44/a56);
  a55=(a55/a56);
  a32=(a32/a56);
  a55=(a55*a32);
  a46=(a46-a55);
  a17=(a17+a46);
  a46=(a58*a17);
  a42=(a42-a46);
  a46=(a63*a48);
  a81=(a81*a46);
  a81=(a81-a78);
  a55=(a89*a81);
  a42=(a42+a55);
  a69=(a69*a46);
  a69=(a62+a69);
  a55=(a77*a69);
  a42=(a42+a55);
  a55=(a42/a85);
  a55=(a02*a55);
  a32=(a10*a17);
  a56=(a10*a79);
  a32=(a32-a56);
  a56=(a58*a69);
  a32=(a32-a56);
  a56=(a76*a81);
  a32=(a32+a56);
  a32=(a32/a85);
  a56=(a05*a32);
  a55=(a55-a56);
  a56=(a92*a55);
  a80=(a76*a17);
  a79=(a76*a79);
  a80=(a80-a79);
  a69=(a89*a69);
  a80=(a80+a69);
  a81=(a90*a81);
  a80=(a80+a81);
  a81=(a80/a85);
  a81=(a05*a81);
  a42=(a42/a85);
  a69=(a11*a42);
  a81=(a81-a69);
  a69=(a30*a81);
  a56=(a56-a69);
  a69=(a11*a32);
  a80=(a80/a85);
  a79=(a02*a80);
  a69=(a69-a79);
  a79=(a91*a69);
  a56=(a56-a79);
  a48=(a12*a48);
  a48=(a48/a09);
  a56=(a56+a48);
  if (res[0]!=0) res[0][468]=a56;
  a56=(a07*a69);
  a48=(a23*a81);
  a79=(a13*a55);
  a48=(a48+a79);
  a56=(a56-a48);
  a48=(a23*a46);
  a48=(a48/a09);
  a56=(a56+a48);
  if (res[0]!=0) res[0][469]=a56;
  a46=(a01*a46);
  a46=(a46/a09);
  a81=(a01*a81);
  a69=(a31*a69);
  a81=(a81+a69);
  a55=(a86*a55);
  a81=(a81+a55);
  a46=(a46-a81);
  if (res[0]!=0) res[0][470]=a46;
  if (res[0]!=0) res[0][471]=a00;
  if (res[0]!=0) res[0][472]=a00;
  if (res[0]!=0) res[0][473]=a00;
  if (res[0]!=0) res[0][474]=a00;
  if (res[0]!=0) res[0][475]=a80;
  if (res[0]!=0) res[0][476]=a42;
  if (res[0]!=0) res[0][477]=a32;
  a42=(-a32);
  if (res[0]!=0) res[0][478]=a42;
  if (res[0]!=0) res[0][479]=a32;
  a42=(a14*a32);
  a17=(a17+a42);
  a17=(a17/a14);
  a17=(-a17);
  if (res[0]!=0) res[0][480]=a17;
  if (res[0]!=0) res[0][481]=a32;
  a17=(-a32);
  if (res[0]!=0) res[0][482]=a17;
  if (res[0]!=0) res[0][483]=a32;
  if (res[0]!=0) res[0][484]=a00;
  if (res[0]!=0) res[0][485]=a00;
  a32=(a29/a24);
  a32=(-a32);
  if (res[0]!=0) res[0][486]=a32;
  if (res[0]!=0) res[0][487]=a00;
  if (res[0]!=0) res[0][488]=a00;
  if (res[0]!=0) res[0][489]=a00;
  if (res[0]!=0) res[0][490]=a00;
  if (res[0]!=0) res[0][491]=a00;
  if (res[0]!=0) res[0][492]=a00;
  if (res[0]!=0) res[0][493]=a00;
  if (res[0]!=0) res[0][494]=a00;
  if (res[0]!=0) res[0][495]=a00;
  if (res[0]!=0) res[0][496]=a00;
  if (res[0]!=0) res[0][497]=a00;
  if (res[0]!=0) res[0][498]=a00;
  a32=(2.*a22);
  a17=(a20*a32);
  a42=(a17+a43);
  a80=(a44/a51);
  a50=(a50/a51);
  a22=(a22/a51);
  a50=(a50*a22);
  a80=(a80-a50);
  a42=(a42+a80);
  a80=(a58*a42);
  a50=(a58*a17);
  a80=(a80-a50);
  a50=(a63*a32);
  a82=(a82*a50);
  a82=(a78+a82);
  a22=(a89*a82);
  a80=(a80+a22);
  a71=(a71*a50);
  a71=(a71-a62);
  a22=(a77*a71);
  a80=(a80+a22);
  a22=(a80/a85);
  a22=(a02*a22);
  a51=(a10*a17);
  a46=(a10*a42);
  a51=(a51-a46);
  a46=(a58*a71);
  a51=(a51-a46);
  a46=(a76*a82);
  a51=(a51+a46);
  a51=(a51/a85);
  a46=(a05*a51);
  a22=(a22-a46);
  a46=(a92*a22);
  a17=(a76*a17);
  a81=(a76*a42);
  a17=(a17-a81);
  a71=(a89*a71);
  a17=(a17+a71);
  a82=(a90*a82);
  a17=(a17+a82);
  a82=(a17/a85);
  a82=(a05*a82);
  a80=(a80/a85);
  a71=(a11*a80);
  a82=(a82-a71);
  a71=(a30*a82);
  a46=(a46-a71);
  a71=(a11*a51);
  a17=(a17/a85);
  a81=(a02*a17);
  a71=(a71-a81);
  a81=(a91*a71);
  a46=(a46-a81);
  a32=(a12*a32);
  a32=(a32/a09);
  a46=(a46+a32);
  if (res[0]!=0) res[0][499]=a46;
  a46=(a07*a71);
  a32=(a23*a82);
  a81=(a13*a22);
  a32=(a32+a81);
  a46=(a46-a32);
  a32=(a23*a50);
  a32=(a32/a09);
  a46=(a46+a32);
  if (res[0]!=0) res[0][500]=a46;
  a50=(a01*a50);
  a50=(a50/a09);
  a82=(a01*a82);
  a71=(a31*a71);
  a82=(a82+a71);
  a22=(a86*a22);
  a82=(a82+a22);
  a50=(a50-a82);
  if (res[0]!=0) res[0][501]=a50;
  if (res[0]!=0) res[0][502]=a00;
  if (res[0]!=0) res[0][503]=a00;
  if (res[0]!=0) res[0][504]=a00;
  if (res[0]!=0) res[0][505]=a00;
  if (res[0]!=0) res[0][506]=a17;
  if (res[0]!=0) res[0][507]=a80;
  if (res[0]!=0) res[0][508]=a51;
  a80=(-a51);
  if (res[0]!=0) res[0][509]=a80;
  if (res[0]!=0) res[0][510]=a51;
  a80=(-a51);
  if (res[0]!=0) res[0][511]=a80;
  a80=(a14*a51);
  a80=(a80-a42);
  a80=(a80/a14);
  if (res[0]!=0) res[0][512]=a80;
  a80=(-a51);
  if (res[0]!=0) res[0][513]=a80;
  if (res[0]!=0) res[0][514]=a51;
  if (res[0]!=0) res[0][515]=a00;
  if (res[0]!=0) res[0][516]=a00;
  if (res[0]!=0) res[0][517]=a00;
  a51=(a29/a24);
  a51=(-a51);
  if (res[0]!=0) res[0][518]=a51;
  if (res[0]!=0) res[0][519]=a00;
  if (res[0]!=0) res[0][520]=a00;
  if (res[0]!=0) res[0][521]=a00;
  if (res[0]!=0) res[0][522]=a00;
  if (res[0]!=0) res[0][523]=a00;
  if (res[0]!=0) res[0][524]=a00;
  if (res[0]!=0) res[0][525]=a00;
  if (res[0]!=0) res[0][526]=a00;
  if (res[0]!=0) res[0][527]=a00;
  if (res[0]!=0) res[0][528]=a00;
  if (res[0]!=0) res[0][529]=a00;
  a51=(2.*a35);
  a80=(a20*a51);
  a42=(a58*a80);
  a17=(a80+a43);
  a50=(a44/a47);
  a57=(a57/a47);
  a35=(a35/a47);
  a57=(a57*a35);
  a50=(a50-a57);
  a17=(a17+a50);
  a50=(a58*a17);
  a42=(a42-a50);
  a50=(a63*a51);
  a83=(a83*a50);
  a83=(a83-a78);
  a57=(a89*a83);
  a42=(a42+a57);
  a73=(a73*a50);
  a73=(a62+a73);
  a57=(a77*a73);
  a42=(a42+a57);
  a57=(a42/a85);
  a57=(a02*a57);
  a35=(a10*a17);
  a47=(a10*a80);
  a35=(a35-a47);
  a47=(a58*a73);
  a35=(a35-a47);
  a47=(a76*a83);
  a35=(a35+a47);
  a35=(a35/a85);
  a47=(a05*a35);
  a57=(a57-a47);
  a47=(a92*a57);
  a82=(a76*a17);
  a80=(a76*a80);
  a82=(a82-a80);
  a73=(a89*a73);
  a82=(a82+a73);
  a83=(a90*a83);
  a82=(a82+a83);
  a83=(a82/a85);
  a83=(a05*a83);
  a42=(a42/a85);
  a73=(a11*a42);
  a83=(a83-a73);
  a73=(a30*a83);
  a47=(a47-a73);
  a73=(a11*a35);
  a82=(a82/a85);
  a80=(a02*a82);
  a73=(a73-a80);
  a80=(a91*a73);
  a47=(a47-a80);
  a51=(a12*a51);
  a51=(a51/a09);
  a47=(a47+a51);
  if (res[0]!=0) res[0][530]=a47;
  a47=(a07*a73);
  a51=(a23*a83);
  a80=(a13*a57);
  a51=(a51+a80);
  a47=(a47-a51);
  a51=(a23*a50);
  a51=(a51/a09);
  a47=(a47+a51);
  if (res[0]!=0) res[0][531]=a47;
  a50=(a01*a50);
  a50=(a50/a09);
  a83=(a01*a83);
  a73=(a31*a73);
  a83=(a83+a73);
  a57=(a86*a57);
  a83=(a83+a57);
  a50=(a50-a83);
  if (res[0]!=0) res[0][532]=a50;
  if (res[0]!=0) res[0][533]=a00;
  if (res[0]!=0) res[0][534]=a00;
  if (res[0]!=0) res[0][535]=a00;
  if (res[0]!=0) res[0][536]=a00;
  if (res[0]!=0) res[0][537]=a82;
  if (res[0]!=0) res[0][538]=a42;
  if (res[0]!=0) res[0][539]=a35;
  a42=(-a35);
  if (res[0]!=0) res[0][540]=a42;
  if (res[0]!=0) res[0][541]=a35;
  a42=(-a35);
  if (res[0]!=0) res[0][542]=a42;
  if (res[0]!=0) res[0][543]=a35;
  a42=(a14*a35);
  a17=(a17+a42);
  a17=(a17/a14);
  a17=(-a17);
  if (res[0]!=0) res[0][544]=a17;
  if (res[0]!=0) res[0][545]=a35;
  if (res[0]!=0) res[0][546]=a00;
  if (res[0]!=0) res[0][547]=a00;
  if (res[0]!=0) res[0][548]=a00;
  if (res[0]!=0) res[0][549]=a00;
  a35=(a29/a24);
  a35=(-a35);
  if (res[0]!=0) res[0][550]=a35;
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
  a35=(2.*a26);
  a20=(a20*a35);
  a43=(a20+a43);
  a44=(a44/a53);
  a52=(a52/a53);
  a26=(a26/a53);
  a52=(a52*a26);
  a44=(a44-a52);
  a43=(a43+a44);
  a44=(a58*a43);
  a52=(a58*a20);
  a44=(a44-a52);
  a63=(a63*a35);
  a84=(a84*a63);
  a78=(a78+a84);
  a84=(a89*a78);
  a44=(a44+a84);
  a75=(a75*a63);
  a75=(a75-a62);
  a77=(a77*a75);
  a44=(a44+a77);
  a77=(a44/a85);
  a77=(a02*a77);
  a62=(a10*a20);
  a84=(a10*a43);
  a62=(a62-a84);
  a84=(a58*a75);
  a62=(a62-a84);
  a84=(a76*a78);
  a62=(a62+a84);
  a62=(a62/a85);
  a84=(a05*a62);
  a77=(a77-a84);
  a84=(a92*a77);
  a20=(a76*a20);
  a52=(a76*a43);
  a20=(a20-a52);
  a89=(a89*a75);
  a20=(a20+a89);
  a90=(a90*a78);
  a20=(a20+a90);
  a90=(a20/a85);
  a90=(a05*a90);
  a44=(a44/a85);
  a78=(a11*a44);
  a90=(a90-a78);
  a78=(a30*a90);
  a84=(a84-a78);
  a78=(a11*a62);
  a20=(a20/a85);
  a89=(a02*a20);
  a78=(a78-a89);
  a89=(a91*a78);
  a84=(a84-a89);
  a12=(a12*a35);
  a12=(a12/a09);
  a84=(a84+a12);
  if (res[0]!=0) res[0][561]=a84;
  a84=(a07*a78);
  a12=(a23*a90);
  a35=(a13*a77);
  a12=(a12+a35);
  a84=(a84-a12);
  a12=(a23*a63);
  a12=(a12/a09);
  a84=(a84+a12);
  if (res[0]!=0) res[0][562]=a84;
  a63=(a01*a63);
  a63=(a63/a09);
  a90=(a01*a90);
  a78=(a31*a78);
  a90=(a90+a78);
  a77=(a86*a77);
  a90=(a90+a77);
  a63=(a63-a90);
  if (res[0]!=0) res[0][563]=a63;
  if (res[0]!=0) res[0][564]=a00;
  if (res[0]!=0) res[0][565]=a00;
  if (res[0]!=0) res[0][566]=a00;
  if (res[0]!=0) res[0][567]=a00;
  if (res[0]!=0) res[0][568]=a20;
  if (res[0]!=0) res[0][569]=a44;
  if (res[0]!=0) res[0][570]=a62;
  a44=(-a62);
  if (res[0]!=0) res[0][571]=a44;
  if (res[0]!=0) res[0][572]=a62;
  a44=(-a62);
  if (res[0]!=0) res[0][573]=a44;
  if (res[0]!=0) res[0][574]=a62;
  a44=(-a62);
  if (res[0]!=0) res[0][575]=a44;
  a62=(a14*a62);
  a62=(a62-a43);
  a62=(a62/a14);
  if (res[0]!=0) res[0][576]=a62;
  if (res[0]!=0) res[0][577]=a00;
  if (res[0]!=0) res[0][578]=a00;
  if (res[0]!=0) res[0][579]=a00;
  if (res[0]!=0) res[0][580]=a00;
  if (res[0]!=0) res[0][581]=a00;
  a29=(a29/a24);
  a29=(-a29);
  if (res[0]!=0) res[0][582]=a29;
  if (res[0]!=0) res[0][583]=a00;
  if (res[0]!=0) res[0][584]=a00;
  if (res[0]!=0) res[0][585]=a00;
  if (res[0]!=0) res[0][586]=a00;
  if (res[0]!=0) res[0][587]=a00;
  if (res[0]!=0) res[0][588]=a00;
  if (res[0]!=0) res[0][589]=a00;
  if (res[0]!=0) res[0][590]=a00;
  if (res[0]!=0) res[0][591]=a00;
  a29=(a10*a45);
  a29=(a29/a85);
  a62=(a05*a29);
  a43=(a58*a45);
  a44=(a43/a85);
  a44=(a02*a44);
  a62=(a62+a44);
  a44=(a92*a62);
  a43=(a43/a85);
  a20=(a11*a43);
  a63=(a76*a45);
  a90=(a63/a85);
  a90=(a05*a90);
  a20=(a20+a90);
  a90=(a30*a20);
  a44=(a44+a90);
  a63=(a63/a85);
  a90=(a02*a63);
  a77=(a11*a29);
  a90=(a90-a77);
  a77=(a91*a90);
  a44=(a44-a77);
  if (res[0]!=0) res[0][592]=a44;
  a44=(a07*a90);
  a77=(a13*a62);
  a78=(a23*a20);
  a77=(a77-a78);
  a44=(a44-a77);
  if (res[0]!=0) res[0][593]=a44;
  a90=(a31*a90);
  a20=(a01*a20);
  a90=(a90-a20);
  a62=(a86*a62);
  a90=(a90+a62);
  a90=(-a90);
  if (res[0]!=0) res[0][594]=a90;
  if (res[0]!=0) res[0][595]=a00;
  if (res[0]!=0) res[0][596]=a00;
  if (res[0]!=0) res[0][597]=a00;
  if (res[0]!=0) res[0][598]=a00;
  a63=(-a63);
  if (res[0]!=0) res[0][599]=a63;
  if (res[0]!=0) res[0][600]=a43;
  a43=(-a29);
  if (res[0]!=0) res[0][601]=a43;
  a43=(a14*a29);
  a43=(a45+a43);
  a43=(a43/a14);
  if (res[0]!=0) res[0][602]=a43;
  a43=(-a29);
  if (res[0]!=0) res[0][603]=a43;
  if (res[0]!=0) res[0][604]=a29;
  a43=(-a29);
  if (res[0]!=0) res[0][605]=a43;
  if (res[0]!=0) res[0][606]=a29;
  a29=(-a29);
  if (res[0]!=0) res[0][607]=a29;
  a29=arg[3]? arg[3][31] : 0;
  a43=(a29/a24);
  a43=(-a43);
  if (res[0]!=0) res[0][608]=a43;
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
  if (res[0]!=0) res[0][620]=a00;
  if (res[0]!=0) res[0][621]=a00;
  if (res[0]!=0) res[0][622]=a00;
  a43=(a10*a45);
  a43=(a43/a85);
  a63=(a05*a43);
  a90=(a58*a45);
  a62=(a90/a85);
  a62=(a02*a62);
  a63=(a63+a62);
  a62=(a92*a63);
  a90=(a90/a85);
  a20=(a11*a90);
  a44=(a76*a45);
  a77=(a44/a85);
  a77=(a05*a77);
  a20=(a20+a77);
  a77=(a30*a20);
  a62=(a62+a77);
  a77=(a11*a43);
  a44=(a44/a85);
  a78=(a02*a44);
  a77=(a77-a78);
  a78=(a91*a77);
  a62=(a62+a78);
  a62=(-a62);
  if (res[0]!=0) res[0][623]=a62;
  a62=(a07*a77);
  a78=(a23*a20);
  a09=(a13*a63);
  a78=(a78-a09);
  a62=(a62-a78);
  if (res[0]!=0) res[0][624]=a62;
  a20=(a01*a20);
  a77=(a31*a77);
  a20=(a20+a77);
  a63=(a86*a63);
  a20=(a20-a63);
  a20=(-a20);
  if (res[0]!=0) res[0][625]=a20;
  if (res[0]!=0) res[0][626]=a00;
  if (res[0]!=0) res[0][627]=a00;
  if (res[0]!=0) res[0][628]=a00;
  if (res[0]!=0) res[0][629]=a00;
  if (res[0]!=0) res[0][630]=a44;
  a90=(-a90);
  if (res[0]!=0) res[0][631]=a90;
  if (res[0]!=0) res[0][632]=a43;
  a90=(-a43);
  if (res[0]!=0) res[0][633]=a90;
  a90=(a14*a43);
  a90=(a90+a45);
  a90=(a90/a14);
  if (res[0]!=0) res[0][634]=a90;
  a90=(-a43);
  if (res[0]!=0) res[0][635]=a90;
  if (res[0]!=0) res[0][636]=a43;
  a90=(-a43);
  if (res[0]!=0) res[0][637]=a90;
  if (res[0]!=0) res[0][638]=a43;
  if (res[0]!=0) res[0][639]=a00;
  a43=(a29/a24);
  a43=(-a43);
  if (res[0]!=0) res[0][640]=a43;
  if (res[0]!=0) res[0][641]=a00;
  if (res[0]!=0) res[0][642]=a00;
  if (res[0]!=0) res[0][643]=a00;
  if (res[0]!=0) res[0][644]=a00;
  if (res[0]!=0) res[0][645]=a00;
  if (res[0]!=0) res[0][646]=a00;
  if (res[0]!=0) res[0][647]=a00;
  if (res[0]!=0) res[0][648]=a00;
  if (res[0]!=0) res[0][649]=a00;
  if (res[0]!=0) res[0][650]=a00;
  if (res[0]!=0) res[0][651]=a00;
  if (res[0]!=0) res[0][652]=a00;
  if (res[0]!=0) res[0][653]=a00;
  a43=(a10*a45);
  a43=(a43/a85);
  a90=(a05*a43);
  a44=(a58*a45);
  a20=(a44/a85);
  a20=(a02*a20);
  a90=(a90+a20);
  a20=(a92*a90);
  a44=(a44/a85);
  a63=(a11*a44);
  a77=(a76*a45);
  a62=(a77/a85);
  a62=(a05*a62);
  a63=(a63+a62);
  a62=(a30*a63);
  a20=(a20+a62);
  a77=(a77/a85);
  a62=(a02*a77);
  a78=(a11*a43);
  a62=(a62-a78);
  a78=(a91*a62);
  a20=(a20-a78);
  if (res[0]!=0) res[0][654]=a20;
  a20=(a07*a62);
  a78=(a13*a90);
  a09=(a23*a63);
  a78=(a78-a09);
  a20=(a20-a78);
  if (res[0]!=0) res[0][655]=a20;
  a62=(a31*a62);
  a63=(a01*a63);
  a62=(a62-a63);
  a90=(a86*a90);
  a62=(a62+a90);
  a62=(-a62);
  if (res[0]!=0) res[0][656]=a62;
  if (res[0]!=0) res[0][657]=a00;
  if (res[0]!=0) res[0][658]=a00;
  if (res[0]!=0) res[0][659]=a00;
  if (res[0]!=0) res[0][660]=a00;
  a77=(-a77);
  if (res[0]!=0) res[0][661]=a77;
  if (res[0]!=0) res[0][662]=a44;
  a44=(-a43);
  if (res[0]!=0) res[0][663]=a44;
  if (res[0]!=0) res[0][664]=a43;
  a44=(-a43);
  if (res[0]!=0) res[0][665]=a44;
  a44=(a14*a43);
  a44=(a45+a44);
  a44=(a44/a14);
  if (res[0]!=0) res[0][666]=a44;
  a44=(-a43);
  if (res[0]!=0) res[0][667]=a44;
  if (res[0]!=0) res[0][668]=a43;
  a43=(-a43);
  if (res[0]!=0) res[0][669]=a43;
  if (res[0]!=0) res[0][670]=a00;
  if (res[0]!=0) res[0][671]=a00;
  a43=(a29/a24);
  a43=(-a43);
  if (res[0]!=0) res[0][672]=a43;
  if (res[0]!=0) res[0][673]=a00;
  if (res[0]!=0) res[0][674]=a00;
  if (res[0]!=0) res[0][675]=a00;
  if (res[0]!=0) res[0][676]=a00;
  if (res[0]!=0) res[0][677]=a00;
  if (res[0]!=0) res[0][678]=a00;
  if (res[0]!=0) res[0][679]=a00;
  if (res[0]!=0) res[0][680]=a00;
  if (res[0]!=0) res[0][681]=a00;
  if (res[0]!=0) res[0][682]=a00;
  if (res[0]!=0) res[0][683]=a00;
  if (res[0]!=0) res[0][684]=a00;
  a43=(a10*a45);
  a43=(a43/a85);
  a44=(a05*a43);
  a77=(a58*a45);
  a62=(a77/a85);
  a62=(a02*a62);
  a44=(a44+a62);
  a62=(a92*a44);
  a77=(a77/a85);
  a90=(a11*a77);
  a63=(a76*a45);
  a20=(a63/a85);
  a20=(a05*a20);
  a90=(a90+a20);
  a20=(a30*a90);
  a62=(a62+a20);
  a20=(a11*a43);
  a63=(a63/a85);
  a78=(a02*a63);
  a20=(a20-a78);
  a78=(a91*a20);
  a62=(a62+a78);
  a62=(-a62);
  if (res[0]!=0) res[0][685]=a62;
  a62=(a07*a20);
  a78=(a23*a90);
  a09=(a13*a44);
  a78=(a78-a09);
  a62=(a62-a78);
  if (res[0]!=0) res[0][686]=a62;
  a90=(a01*a90);
  a20=(a31*a20);
  a90=(a90+a20);
  a44=(a86*a44);
  a90=(a90-a44);
  a90=(-a90);
  if (res[0]!=0) res[0][687]=a90;
  if (res[0]!=0) res[0][688]=a00;
  if (res[0]!=0) res[0][689]=a00;
  if (res[0]!=0) res[0][690]=a00;
  if (res[0]!=0) res[0][691]=a00;
  if (res[0]!=0) res[0][692]=a63;
  a77=(-a77);
  if (res[0]!=0) res[0][693]=a77;
  if (res[0]!=0) res[0][694]=a43;
  a77=(-a43);
  if (res[0]!=0) res[0][695]=a77;
  if (res[0]!=0) res[0][696]=a43;
  a77=(-a43);
  if (res[0]!=0) res[0][697]=a77;
  a77=(a14*a43);
  a77=(a77+a45);
  a77=(a77/a14);
  if (res[0]!=0) res[0][698]=a77;
  a77=(-a43);
  if (res[0]!=0) res[0][699]=a77;
  if (res[0]!=0) res[0][700]=a43;
  if (res[0]!=0) res[0][701]=a00;
  if (res[0]!=0) res[0][702]=a00;
  if (res[0]!=0) res[0][703]=a00;
  a43=(a29/a24);
  a43=(-a43);
  if (res[0]!=0) res[0][704]=a43;
  if (res[0]!=0) res[0][705]=a00;
  if (res[0]!=0) res[0][706]=a00;
  if (res[0]!=0) res[0][707]=a00;
  if (res[0]!=0) res[0][708]=a00;
  if (res[0]!=0) res[0][709]=a00;
  if (res[0]!=0) res[0][710]=a00;
  if (res[0]!=0) res[0][711]=a00;
  if (res[0]!=0) res[0][712]=a00;
  if (res[0]!=0) res[0][713]=a00;
  if (res[0]!=0) res[0][714]=a00;
  if (res[0]!=0) res[0][715]=a00;
  a43=(a10*a45);
  a43=(a43/a85);
  a77=(a05*a43);
  a63=(a58*a45);
  a90=(a63/a85);
  a90=(a02*a90);
  a77=(a77+a90);
  a90=(a92*a77);
  a63=(a63/a85);
  a44=(a11*a63);
  a20=(a76*a45);
  a62=(a20/a85);
  a62=(a05*a62);
  a44=(a44+a62);
  a62=(a30*a44);
  a90=(a90+a62);
  a20=(a20/a85);
  a62=(a02*a20);
  a78=(a11*a43);
  a62=(a62-a78);
  a78=(a91*a62);
  a90=(a90-a78);
  if (res[0]!=0) res[0][716]=a90;
  a90=(a07*a62);
  a78=(a13*a77);
  a09=(a23*a44);
  a78=(a78-a09);
  a90=(a90-a78);
  if (res[0]!=0) res[0][717]=a90;
  a62=(a31*a62);
  a44=(a01*a44);
  a62=(a62-a44);
  a77=(a86*a77);
  a62=(a62+a77);
  a62=(-a62);
  if (res[0]!=0) res[0][718]=a62;
  if (res[0]!=0) res[0][719]=a00;
  if (res[0]!=0) res[0][720]=a00;
  if (res[0]!=0) res[0][721]=a00;
  if (res[0]!=0) res[0][722]=a00;
  a20=(-a20);
  if (res[0]!=0) res[0][723]=a20;
  if (res[0]!=0) res[0][724]=a63;
  a63=(-a43);
  if (res[0]!=0) res[0][725]=a63;
  if (res[0]!=0) res[0][726]=a43;
  a63=(-a43);
  if (res[0]!=0) res[0][727]=a63;
  if (res[0]!=0) res[0][728]=a43;
  a63=(-a43);
  if (res[0]!=0) res[0][729]=a63;
  a63=(a14*a43);
  a63=(a45+a63);
  a63=(a63/a14);
  if (res[0]!=0) res[0][730]=a63;
  a43=(-a43);
  if (res[0]!=0) res[0][731]=a43;
  if (res[0]!=0) res[0][732]=a00;
  if (res[0]!=0) res[0][733]=a00;
  if (res[0]!=0) res[0][734]=a00;
  if (res[0]!=0) res[0][735]=a00;
  a43=(a29/a24);
  a43=(-a43);
  if (res[0]!=0) res[0][736]=a43;
  if (res[0]!=0) res[0][737]=a00;
  if (res[0]!=0) res[0][738]=a00;
  if (res[0]!=0) res[0][739]=a00;
  if (res[0]!=0) res[0][740]=a00;
  if (res[0]!=0) res[0][741]=a00;
  if (res[0]!=0) res[0][742]=a00;
  if (res[0]!=0) res[0][743]=a00;
  if (res[0]!=0) res[0][744]=a00;
  if (res[0]!=0) res[0][745]=a00;
  if (res[0]!=0) res[0][746]=a00;
  a10=(a10*a45);
  a10=(a10/a85);
  a43=(a05*a10);
  a58=(a58*a45);
  a63=(a58/a85);
  a63=(a02*a63);
  a43=(a43+a63);
  a92=(a92*a43);
  a58=(a58/a85);
  a63=(a11*a58);
  a76=(a76*a45);
  a20=(a76/a85);
  a05=(a05*a20);
  a63=(a63+a05);
  a30=(a30*a63);
  a92=(a92+a30);
  a11=(a11*a10);
  a76=(a76/a85);
  a02=(a02*a76);
  a11=(a11-a02);
  a91=(a91*a11);
  a92=(a92+a91);
  a92=(-a92);
  if (res[0]!=0) res[0][747]=a92;
  a07=(a07*a11);
  a23=(a23*a63);
  a13=(a13*a43);
  a23=(a23-a13);
  a07=(a07-a23);
  if (res[0]!=0) res[0][748]=a07;
  a01=(a01*a63);
  a31=(a31*a11);
  a01=(a01+a31);
  a86=(a86*a43);
  a01=(a01-a86);
  a01=(-a01);
  if (res[0]!=0) res[0][749]=a01;
  if (res[0]!=0) res[0][750]=a00;
  if (res[0]!=0) res[0][751]=a00;
  if (res[0]!=0) res[0][752]=a00;
  if (res[0]!=0) res[0][753]=a00;
  if (res[0]!=0) res[0][754]=a76;
  a58=(-a58);
  if (res[0]!=0) res[0][755]=a58;
  if (res[0]!=0) res[0][756]=a10;
  a58=(-a10);
  if (res[0]!=0) res[0][757]=a58;
  if (res[0]!=0) res[0][758]=a10;
  a58=(-a10);
  if (res[0]!=0) res[0][759]=a58;
  if (res[0]!=0) res[0][760]=a10;
  a58=(-a10);
  if (res[0]!=0) res[0][761]=a58;
  a10=(a14*a10);
  a10=(a10+a45);
  a10=(a10/a14);
  if (res[0]!=0) res[0][762]=a10;
  if (res[0]!=0) res[0][763]=a00;
  if (res[0]!=0) res[0][764]=a00;
  if (res[0]!=0) res[0][765]=a00;
  if (res[0]!=0) res[0][766]=a00;
  if (res[0]!=0) res[0][767]=a00;
  a29=(a29/a24);
  a29=(-a29);
  if (res[0]!=0) res[0][768]=a29;
  if (res[0]!=0) res[0][769]=a00;
  if (res[0]!=0) res[0][770]=a00;
  if (res[0]!=0) res[0][771]=a00;
  if (res[0]!=0) res[0][772]=a00;
  if (res[0]!=0) res[0][773]=a00;
  if (res[0]!=0) res[0][774]=a00;
  if (res[0]!=0) res[0][775]=a00;
  if (res[0]!=0) res[0][776]=a00;
  if (res[0]!=0) res[0][777]=a00;
  if (res[0]!=0) res[0][778]=a00;
  if (res[0]!=0) res[0][779]=a00;
  if (res[0]!=0) res[0][780]=a00;
  if (res[0]!=0) res[0][781]=a00;
  if (res[0]!=0) res[0][782]=a00;
  if (res[0]!=0) res[0][783]=a00;
  if (res[0]!=0) res[0][784]=a00;
  if (res[0]!=0) res[0][785]=a00;
  if (res[0]!=0) res[0][786]=a00;
  if (res[0]!=0) res[0][787]=a00;
  if (res[0]!=0) res[0][788]=a00;
  if (res[0]!=0) res[0][789]=a00;
  if (res[0]!=0) res[0][790]=a00;
  if (res[0]!=0) res[0][791]=a00;
  if (res[0]!=0) res[0][792]=a00;
  if (res[0]!=0) res[0][793]=a00;
  a29=(1./a24);
  if (res[0]!=0) res[0][794]=a29;
  if (res[0]!=0) res[0][795]=a00;
  if (res[0]!=0) res[0][796]=a00;
  if (res[0]!=0) res[0][797]=a00;
  if (res[0]!=0) res[0][798]=a00;
  if (res[0]!=0) res[0][799]=a00;
  a29=arg[3]? arg[3][39] : 0;
  a10=(1./a29);
  a10=(-a10);
  if (res[0]!=0) res[0][800]=a10;
  if (res[0]!=0) res[0][801]=a00;
  if (res[0]!=0) res[0][802]=a00;
  if (res[0]!=0) res[0][803]=a00;
  if (res[0]!=0) res[0][804]=a00;
  if (res[0]!=0) res[0][805]=a00;
  if (res[0]!=0) res[0][806]=a00;
  if (res[0]!=0) res[0][807]=a00;
  if (res[0]!=0) res[0][808]=a00;
  if (res[0]!=0) res[0][809]=a00;
  if (res[0]!=0) res[0][810]=a00;
  if (res[0]!=0) res[0][811]=a00;
  if (res[0]!=0) res[0][812]=a00;
  if (res[0]!=0) res[0][813]=a00;
  if (res[0]!=0) res[0][814]=a00;
  if (res[0]!=0) res[0][815]=a00;
  if (res[0]!=0) res[0][816]=a00;
  if (res[0]!=0) res[0][817]=a00;
  if (res[0]!=0) res[0][818]=a00;
  if (res[0]!=0) res[0][819]=a00;
  if (res[0]!=0) res[0][820]=a00;
  if (res[0]!=0) res[0][821]=a00;
  if (res[0]!=0) res[0][822]=a00;
  if (res[0]!=0) res[0][823]=a00;
  if (res[0]!=0) res[0][824]=a00;
  if (res[0]!=0) res[0][825]=a00;
  a10=(1./a24);
  if (res[0]!=0) res[0][826]=a10;
  if (res[0]!=0) res[0][827]=a00;
  if (res[0]!=0) res[0][828]=a00;
  if (res[0]!=0) res[0][829]=a00;
  if (res[0]!=0) res[0][830]=a00;
  if (res[0]!=0) res[0][831]=a00;
  a10=(1./a29);
  a10=(-a10);
  if (res[0]!=0) res[0][832]=a10;
  if (res[0]!=0) res[0][833]=a00;
  if (res[0]!=0) res[0][834]=a00;
  if (res[0]!=0) res[0][835]=a00;
  if (res[0]!=0) res[0][836]=a00;
  if (res[0]!=0) res[0][837]=a00;
  if (res[0]!=0) res[0][838]=a00;
  if (res[0]!=0) res[0][839]=a00;
  if (res[0]!=0) res[0][840]=a00;
  if (res[0]!=0) res[0][841]=a00;
  if (res[0]!=0) res[0][842]=a00;
  if (res[0]!=0) res[0][843]=a00;
  if (res[0]!=0) res[0][844]=a00;
  if (res[0]!=0) res[0][845]=a00;
  if (res[0]!=0) res[0][846]=a00;
  if (res[0]!=0) res[0][847]=a00;
  if (res[0]!=0) res[0][848]=a00;
  if (res[0]!=0) res[0][849]=a00;
  if (res[0]!=0) res[0][850]=a00;
  if (res[0]!=0) res[0][851]=a00;
  if (res[0]!=0) res[0][852]=a00;
  if (res[0]!=0) res[0][853]=a00;
  if (res[0]!=0) res[0][854]=a00;
  if (res[0]!=0) res[0][855]=a00;
  if (res[0]!=0) res[0][856]=a00;
  if (res[0]!=0) res[0][857]=a00;
  a10=(1./a24);
  if (res[0]!=0) res[0][858]=a10;
  if (res[0]!=0) res[0][859]=a00;
  if (res[0]!=0) res[0][860]=a00;
  if (res[0]!=0) res[0][861]=a00;
  if (res[0]!=0) res[0][862]=a00;
  if (res[0]!=0) res[0][863]=a00;
  a10=(1./a29);
  a10=(-a10);
  if (res[0]!=0) res[0][864]=a10;
  if (res[0]!=0) res[0][865]=a00;
  if (res[0]!=0) res[0][866]=a00;
  if (res[0]!=0) res[0][867]=a00;
  if (res[0]!=0) res[0][868]=a00;
  if (res[0]!=0) res[0][869]=a00;
  if (res[0]!=0) res[0][870]=a00;
  if (res[0]!=0) res[0][871]=a00;
  if (res[0]!=0) res[0][872]=a00;
  if (res[0]!=0) res[0][873]=a00;
  if (res[0]!=0) res[0][874]=a00;
  if (res[0]!=0) res[0][875]=a00;
  if (res[0]!=0) res[0][876]=a00;
  if (res[0]!=0) res[0][877]=a00;
  if (res[0]!=0) res[0][878]=a00;
  if (res[0]!=0) res[0][879]=a00;
  if (res[0]!=0) res[0][880]=a00;
  if (res[0]!=0) res[0][881]=a00;
  if (res[0]!=0) res[0][882]=a00;
  if (res[0]!=0) res[0][883]=a00;
  if (res[0]!=0) res[0][884]=a00;
  if (res[0]!=0) res[0][885]=a00;
  if (res[0]!=0) res[0][886]=a00;
  if (res[0]!=0) res[0][887]=a00;
  if (res[0]!=0) res[0][888]=a00;
  if (res[0]!=0) res[0][889]=a00;
  a10=(1./a24);
  if (res[0]!=0) res[0][890]=a10;
  if (res[0]!=0) res[0][891]=a00;
  if (res[0]!=0) res[0][892]=a00;
  if (res[0]!=0) res[0][893]=a00;
  if (res[0]!=0) res[0][894]=a00;
  if (res[0]!=0) res[0][895]=a00;
  a10=(1./a29);
  a10=(-a10);
  if (res[0]!=0) res[0][896]=a10;
  if (res[0]!=0) res[0][897]=a00;
  if (res[0]!=0) res[0][898]=a00;
  if (res[0]!=0) res[0][899]=a00;
  if (res[0]!=0) res[0][900]=a00;
  if (res[0]!=0) res[0][901]=a00;
  if (res[0]!=0) res[0][902]=a00;
  if (res[0]!=0) res[0][903]=a00;
  if (res[0]!=0) res[0][904]=a00;
  if (res[0]!=0) res[0][905]=a00;
  if (res[0]!=0) res[0][906]=a00;
  if (res[0]!=0) res[0][907]=a00;
  if (res[0]!=0) res[0][908]=a00;
  if (res[0]!=0) res[0][909]=a00;
  if (res[0]!=0) res[0][910]=a00;
  if (res[0]!=0) res[0][911]=a00;
  if (res[0]!=0) res[0][912]=a00;
  if (res[0]!=0) res[0][913]=a00;
  if (res[0]!=0) res[0][914]=a00;
  if (res[0]!=0) res[0][915]=a00;
  if (res[0]!=0) res[0][916]=a00;
  if (res[0]!=0) res[0][917]=a00;
  if (res[0]!=0) res[0][918]=a00;
  if (res[0]!=0) res[0][919]=a00;
  if (res[0]!=0) res[0][920]=a00;
  if (res[0]!=0) res[0][921]=a00;
  a10=(1./a24);
  if (res[0]!=0) res[0][922]=a10;
  if (res[0]!=0) res[0][923]=a00;
  if (res[0]!=0) res[0][924]=a00;
  if (res[0]!=0) res[0][925]=a00;
  if (res[0]!=0) res[0][926]=a00;
  if (res[0]!=0) res[0][927]=a00;
  a10=(1./a29);
  a10=(-a10);
  if (res[0]!=0) res[0][928]=a10;
  if (res[0]!=0) res[0][929]=a00;
  if (res[0]!=0) res[0][930]=a00;
  if (res[0]!=0) res[0][931]=a00;
  if (res[0]!=0) res[0][932]=a00;
  if (res[0]!=0) res[0][933]=a00;
  if (res[0]!=0) res[0][934]=a00;
  if (res[0]!=0) res[0][935]=a00;
  if (res[0]!=0) res[0][936]=a00;
  if (res[0]!=0) res[0][937]=a00;
  if (res[0]!=0) res[0][938]=a00;
  if (res[0]!=0) res[0][939]=a00;
  if (res[0]!=0) res[0][940]=a00;
  if (res[0]!=0) res[0][941]=a00;
  if (res[0]!=0) res[0][942]=a00;
  if (res[0]!=0) res[0][943]=a00;
  if (res[0]!=0) res[0][944]=a00;
  if (res[0]!=0) res[0][945]=a00;
  if (res[0]!=0) res[0][946]=a00;
  if (res[0]!=0) res[0][947]=a00;
  if (res[0]!=0) res[0][948]=a00;
  if (res[0]!=0) res[0][949]=a00;
  if (res[0]!=0) res[0][950]=a00;
  if (res[0]!=0) res[0][951]=a00;
  if (res[0]!=0) res[0][952]=a00;
  if (res[0]!=0) res[0][953]=a00;
  a24=(1./a24);
  if (res[0]!=0) res[0][954]=a24;
  if (res[0]!=0) res[0][955]=a00;
  if (res[0]!=0) res[0][956]=a00;
  if (res[0]!=0) res[0][957]=a00;
  if (res[0]!=0) res[0][958]=a00;
  if (res[0]!=0) res[0][959]=a00;
  a29=(1./a29);
  a29=(-a29);
  if (res[0]!=0) res[0][960]=a29;
  return 0;
}

int hexa_x_full_kernel_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_jac_x_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_dx, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_dx;
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_jac_x_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_jac_x_release(int mem) {
}

void hexa_x_full_kernel_jac_x_incref(void) {
}

void hexa_x_full_kernel_jac_x_decref(void) {
}

casadi_int hexa_x_full_kernel_jac_x_n_in(void) { return 4;}

casadi_int hexa_x_full_kernel_jac_x_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_jac_x_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_jac_x_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_jac_x_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dx";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_jac_x_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_jac_x_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int hexa_x_full_kernel_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_jac_x_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_jac_u:(x[31],u[6],d[3],p[41])->(df_du[31x6]) */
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
  if (res[0]!=0) res[0][21]=a0;
  if (res[0]!=0) res[0][22]=a0;
  if (res[0]!=0) res[0][23]=a0;
  if (res[0]!=0) res[0][24]=a0;
  a1=arg[3]? arg[3][38] : 0;
  a2=arg[3]? arg[3][39] : 0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][25]=a3;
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
  if (res[0]!=0) res[0][47]=a0;
  if (res[0]!=0) res[0][48]=a0;
  if (res[0]!=0) res[0][49]=a0;
  if (res[0]!=0) res[0][50]=a0;
  if (res[0]!=0) res[0][51]=a0;
  if (res[0]!=0) res[0][52]=a0;
  if (res[0]!=0) res[0][53]=a0;
  if (res[0]!=0) res[0][54]=a0;
  if (res[0]!=0) res[0][55]=a0;
  if (res[0]!=0) res[0][56]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][57]=a3;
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
  if (res[0]!=0) res[0][73]=a0;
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
  a3=(a1/a2);
  if (res[0]!=0) res[0][89]=a3;
  if (res[0]!=0) res[0][90]=a0;
  if (res[0]!=0) res[0][91]=a0;
  if (res[0]!=0) res[0][92]=a0;
  if (res[0]!=0) res[0][93]=a0;
  if (res[0]!=0) res[0][94]=a0;
  if (res[0]!=0) res[0][95]=a0;
  if (res[0]!=0) res[0][96]=a0;
  if (res[0]!=0) res[0][97]=a0;
  if (res[0]!=0) res[0][98]=a0;
  if (res[0]!=0) res[0][99]=a0;
  if (res[0]!=0) res[0][100]=a0;
  if (res[0]!=0) res[0][101]=a0;
  if (res[0]!=0) res[0][102]=a0;
  if (res[0]!=0) res[0][103]=a0;
  if (res[0]!=0) res[0][104]=a0;
  if (res[0]!=0) res[0][105]=a0;
  if (res[0]!=0) res[0][106]=a0;
  if (res[0]!=0) res[0][107]=a0;
  if (res[0]!=0) res[0][108]=a0;
  if (res[0]!=0) res[0][109]=a0;
  if (res[0]!=0) res[0][110]=a0;
  if (res[0]!=0) res[0][111]=a0;
  if (res[0]!=0) res[0][112]=a0;
  if (res[0]!=0) res[0][113]=a0;
  if (res[0]!=0) res[0][114]=a0;
  if (res[0]!=0) res[0][115]=a0;
  if (res[0]!=0) res[0][116]=a0;
  if (res[0]!=0) res[0][117]=a0;
  if (res[0]!=0) res[0][118]=a0;
  if (res[0]!=0) res[0][119]=a0;
  if (res[0]!=0) res[0][120]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][121]=a3;
  if (res[0]!=0) res[0][122]=a0;
  if (res[0]!=0) res[0][123]=a0;
  if (res[0]!=0) res[0][124]=a0;
  if (res[0]!=0) res[0][125]=a0;
  if (res[0]!=0) res[0][126]=a0;
  if (res[0]!=0) res[0][127]=a0;
  if (res[0]!=0) res[0][128]=a0;
  if (res[0]!=0) res[0][129]=a0;
  if (res[0]!=0) res[0][130]=a0;
  if (res[0]!=0) res[0][131]=a0;
  if (res[0]!=0) res[0][132]=a0;
  if (res[0]!=0) res[0][133]=a0;
  if (res[0]!=0) res[0][134]=a0;
  if (res[0]!=0) res[0][135]=a0;
  if (res[0]!=0) res[0][136]=a0;
  if (res[0]!=0) res[0][137]=a0;
  if (res[0]!=0) res[0][138]=a0;
  if (res[0]!=0) res[0][139]=a0;
  if (res[0]!=0) res[0][140]=a0;
  if (res[0]!=0) res[0][141]=a0;
  if (res[0]!=0) res[0][142]=a0;
  if (res[0]!=0) res[0][143]=a0;
  if (res[0]!=0) res[0][144]=a0;
  if (res[0]!=0) res[0][145]=a0;
  if (res[0]!=0) res[0][146]=a0;
  if (res[0]!=0) res[0][147]=a0;
  if (res[0]!=0) res[0][148]=a0;
  if (res[0]!=0) res[0][149]=a0;
  if (res[0]!=0) res[0][150]=a0;
  if (res[0]!=0) res[0][151]=a0;
  if (res[0]!=0) res[0][152]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][153]=a3;
  if (res[0]!=0) res[0][154]=a0;
  if (res[0]!=0) res[0][155]=a0;
  if (res[0]!=0) res[0][156]=a0;
  if (res[0]!=0) res[0][157]=a0;
  if (res[0]!=0) res[0][158]=a0;
  if (res[0]!=0) res[0][159]=a0;
  if (res[0]!=0) res[0][160]=a0;
  if (res[0]!=0) res[0][161]=a0;
  if (res[0]!=0) res[0][162]=a0;
  if (res[0]!=0) res[0][163]=a0;
  if (res[0]!=0) res[0][164]=a0;
  if (res[0]!=0) res[0][165]=a0;
  if (res[0]!=0) res[0][166]=a0;
  if (res[0]!=0) res[0][167]=a0;
  if (res[0]!=0) res[0][168]=a0;
  if (res[0]!=0) res[0][169]=a0;
  if (res[0]!=0) res[0][170]=a0;
  if (res[0]!=0) res[0][171]=a0;
  if (res[0]!=0) res[0][172]=a0;
  if (res[0]!=0) res[0][173]=a0;
  if (res[0]!=0) res[0][174]=a0;
  if (res[0]!=0) res[0][175]=a0;
  if (res[0]!=0) res[0][176]=a0;
  if (res[0]!=0) res[0][177]=a0;
  if (res[0]!=0) res[0][178]=a0;
  if (res[0]!=0) res[0][179]=a0;
  if (res[0]!=0) res[0][180]=a0;
  if (res[0]!=0) res[0][181]=a0;
  if (res[0]!=0) res[0][182]=a0;
  if (res[0]!=0) res[0][183]=a0;
  if (res[0]!=0) res[0][184]=a0;
  a1=(a1/a2);
  if (res[0]!=0) res[0][185]=a1;
  return 0;
}

int hexa_x_full_kernel_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_jac_u_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_du, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_du;
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_jac_u_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_jac_u_release(int mem) {
}

void hexa_x_full_kernel_jac_u_incref(void) {
}

void hexa_x_full_kernel_jac_u_decref(void) {
}

casadi_int hexa_x_full_kernel_jac_u_n_in(void) { return 4;}

casadi_int hexa_x_full_kernel_jac_u_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_jac_u_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_jac_u_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_jac_u_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_du";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_jac_u_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_jac_u_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int hexa_x_full_kernel_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_jac_u_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_dynamics_jvp:(x[31],u[6],d[3],p[41],dx[31],du[6],dd[3])->(dxdot[31]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112;
  a000=arg[4]? arg[4][3] : 0;
  if (res[0]!=0) res[0][0]=a000;
  a000=arg[4]? arg[4][4] : 0;
  if (res[0]!=0) res[0][1]=a000;
  a000=arg[4]? arg[4][5] : 0;
  if (res[0]!=0) res[0][2]=a000;
  a000=arg[0]? arg[0][8] : 0;
  a001=casadi_sq(a000);
  a001=(2.*a001);
  a002=-1.;
  a003=arg[0]? arg[0][9] : 0;
  a004=casadi_sq(a003);
  a004=(2.*a004);
  a002=(a002+a004);
  a004=(a001+a002);
  a005=arg[0]? arg[0][11] : 0;
  a006=arg[3]? arg[3][26] : 0;
  a007=arg[4]? arg[4][10] : 0;
  a008=(a006*a007);
  a009=arg[3]? arg[3][25] : 0;
  a010=arg[4]? arg[4][11] : 0;
  a011=(a009*a010);
  a008=(a008-a011);
  a011=(a005*a008);
  a012=arg[0]? arg[0][10] : 0;
  a013=(a006*a012);
  a014=(a009*a005);
  a013=(a013-a014);
  a014=(a013*a010);
  a011=(a011+a014);
  a014=arg[3]? arg[3][2] : 0;
  a015=arg[3]? arg[3][0] : 0;
  a016=arg[3]? arg[3][27] : 0;
  a017=casadi_sq(a016);
  a018=casadi_sq(a009);
  a019=(a017+a018);
  a019=(a015*a019);
  a014=(a014-a019);
  a019=arg[3]? arg[3][1] : 0;
  a020=casadi_sq(a006);
  a017=(a017+a020);
  a017=(a015*a017);
  a019=(a019-a017);
  a017=(a014*a019);
  a021=arg[3]? arg[3][4] : 0;
  a022=(a009*a015);
  a023=(a022*a006);
  a021=(a021+a023);
  a023=casadi_sq(a021);
  a017=(a017-a023);
  a024=arg[3]? arg[3][29] : 0;
  a025=arg[0]? arg[0][14] : 0;
  a026=(2.*a025);
  a027=arg[4]? arg[4][14] : 0;
  a026=(a026*a027);
  a028=(a024*a026);
  a029=arg[0]? arg[0][16] : 0;
  a030=(2.*a029);
  a031=arg[4]? arg[4][16] : 0;
  a030=(a030*a031);
  a032=(a024*a030);
  a033=(a028+a032);
  a034=arg[0]? arg[0][18] : 0;
  a035=(2.*a034);
  a036=arg[4]? arg[4][18] : 0;
  a035=(a035*a036);
  a037=(a024*a035);
  a033=(a033+a037);
  a038=arg[0]? arg[0][13] : 0;
  a039=(2.*a038);
  a040=arg[4]? arg[4][13] : 0;
  a039=(a039*a040);
  a041=(a024*a039);
  a033=(a033-a041);
  a042=arg[0]? arg[0][15] : 0;
  a043=(2.*a042);
  a044=arg[4]? arg[4][15] : 0;
  a043=(a043*a044);
  a045=(a024*a043);
  a033=(a033-a045);
  a046=arg[0]? arg[0][17] : 0;
  a047=(2.*a046);
  a048=arg[4]? arg[4][17] : 0;
  a047=(a047*a048);
  a049=(a024*a047);
  a033=(a033-a049);
  a050=arg[3]? arg[3][5] : 0;
  a022=(a022*a016);
  a050=(a050+a022);
  a022=arg[4]? arg[4][12] : 0;
  a051=(a050*a022);
  a052=(a019*a007);
  a051=(a051+a052);
  a052=(a021*a010);
  a051=(a051+a052);
  a052=(a005*a051);
  a053=arg[0]? arg[0][12] : 0;
  a054=(a050*a053);
  a055=(a019*a012);
  a054=(a054+a055);
  a055=(a021*a005);
  a054=(a054+a055);
  a055=(a054*a010);
  a052=(a052+a055);
  a033=(a033+a052);
  a052=(a014*a010);
  a055=arg[3]? arg[3][6] : 0;
  a056=(a006*a016);
  a056=(a056*a015);
  a055=(a055+a056);
  a056=(a055*a022);
  a052=(a052+a056);
  a056=(a021*a007);
  a052=(a052+a056);
  a056=(a012*a052);
  a057=(a014*a005);
  a058=(a055*a053);
  a057=(a057+a058);
  a058=(a021*a012);
  a057=(a057+a058);
  a058=(a057*a007);
  a056=(a056+a058);
  a033=(a033-a056);
  a056=(a017*a033);
  a058=arg[3]? arg[3][35] : 0;
  a059=(a058*a027);
  a028=(a028+a059);
  a059=arg[3]? arg[3][34] : 0;
  a060=arg[4]? arg[4][20] : 0;
  a061=(a059*a060);
  a028=(a028-a061);
  a061=arg[3]? arg[3][36] : 0;
  a062=(a061*a027);
  a063=arg[3]? arg[3][37] : 0;
  a063=casadi_sq(a063);
  a064=casadi_sq(a025);
  a065=(a063+a064);
  a065=sqrt(a065);
  a062=(a062/a065);
  a066=(a061*a025);
  a066=(a066/a065);
  a067=(a066/a065);
  a065=(2.*a065);
  a065=(a026/a065);
  a067=(a067*a065);
  a062=(a062-a067);
  a028=(a028+a062);
  a062=(a017*a028);
  a067=(a058*a031);
  a032=(a032+a067);
  a067=arg[4]? arg[4][22] : 0;
  a065=(a059*a067);
  a032=(a032-a065);
  a065=(a061*a031);
  a068=casadi_sq(a029);
  a069=(a063+a068);
  a069=sqrt(a069);
  a065=(a065/a069);
  a070=(a061*a029);
  a070=(a070/a069);
  a071=(a070/a069);
  a069=(2.*a069);
  a069=(a030/a069);
  a071=(a071*a069);
  a065=(a065-a071);
  a032=(a032+a065);
  a065=(a017*a032);
  a062=(a062+a065);
  a065=(a058*a036);
  a037=(a037+a065);
  a065=arg[4]? arg[4][24] : 0;
  a071=(a059*a065);
  a037=(a037-a071);
  a071=(a061*a036);
  a069=casadi_sq(a034);
  a072=(a063+a069);
  a072=sqrt(a072);
  a071=(a071/a072);
  a073=(a061*a034);
  a073=(a073/a072);
  a074=(a073/a072);
  a072=(2.*a072);
  a072=(a035/a072);
  a074=(a074*a072);
  a071=(a071-a074);
  a037=(a037+a071);
  a071=(a017*a037);
  a062=(a062+a071);
  a056=(a056-a062);
  a062=(a058*a040);
  a041=(a041+a062);
  a062=arg[4]? arg[4][19] : 0;
  a071=(a059*a062);
  a041=(a041-a071);
  a071=(a061*a040);
  a074=casadi_sq(a038);
  a072=(a074+a063);
  a072=sqrt(a072);
  a071=(a071/a072);
  a075=(a061*a038);
  a075=(a075/a072);
  a076=(a075/a072);
  a072=(2.*a072);
  a072=(a039/a072);
  a076=(a076*a072);
  a071=(a071-a076);
  a041=(a041+a071);
  a071=(a017*a041);
  a056=(a056+a071);
  a071=(a058*a044);
  a045=(a045+a071);
  a071=arg[4]? arg[4][21] : 0;
  a076=(a059*a071);
  a045=(a045-a076);
  a076=(a061*a044);
  a072=casadi_sq(a042);
  a077=(a063+a072);
  a077=sqrt(a077);
  a076=(a076/a077);
  a078=(a061*a042);
  a078=(a078/a077);
  a079=(a078/a077);
  a077=(2.*a077);
  a077=(a043/a077);
  a079=(a079*a077);
  a076=(a076-a079);
  a045=(a045+a076);
  a076=(a017*a045);
  a056=(a056+a076);
  a076=(a058*a048);
  a049=(a049+a076);
  a076=arg[4]? arg[4][23] : 0;
  a079=(a059*a076);
  a049=(a049-a079);
  a079=(a061*a048);
  a077=casadi_sq(a046);
  a063=(a063+a077);
  a063=sqrt(a063);
  a079=(a079/a063);
  a061=(a061*a046);
  a061=(a061/a063);
  a080=(a061/a063);
  a063=(2.*a063);
  a063=(a047/a063);
  a080=(a080*a063);
  a079=(a079-a080);
  a049=(a049+a079);
  a079=(a017*a049);
  a056=(a056+a079);
  a079=(a055*a019);
  a080=(a050*a021);
  a079=(a079-a080);
  a080=(a050*a007);
  a063=(a055*a010);
  a080=(a080+a063);
  a063=arg[3]? arg[3][3] : 0;
  a018=(a018+a020);
  a018=(a015*a018);
  a063=(a063-a018);
  a018=(a063*a022);
  a080=(a080+a018);
  a018=6.;
  a020=arg[3]? arg[3][30] : 0;
  a018=(a018*a020);
  a081=(a018*a022);
  a080=(a080+a081);
  a081=(a012*a080);
  a082=(a050*a012);
  a083=(a055*a005);
  a082=(a082+a083);
  a083=(a063*a053);
  a082=(a082+a083);
  a018=(a018*a053);
  a082=(a082+a018);
  a018=(a082*a007);
  a081=(a081+a018);
  a018=(a020*a007);
  a083=(a038*a018);
  a084=(a020*a012);
  a085=(a084*a040);
  a083=(a083+a085);
  a081=(a081+a083);
  a083=(a042*a018);
  a085=(a084*a044);
  a083=(a083+a085);
  a081=(a081+a083);
  a083=(a046*a018);
  a085=(a084*a048);
  a083=(a083+a085);
  a081=(a081+a083);
  a051=(a053*a051);
  a083=(a054*a022);
  a051=(a051+a083);
  a081=(a081-a051);
  a051=(a025*a018);
  a083=(a084*a027);
  a051=(a051+a083);
  a081=(a081-a051);
  a051=(a029*a018);
  a083=(a084*a031);
  a051=(a051+a083);
  a081=(a081-a051);
  a018=(a034*a018);
  a051=(a084*a036);
  a018=(a018+a051);
  a081=(a081-a018);
  a018=arg[3]? arg[3][7] : 0;
  a018=(a009-a018);
  a051=arg[3]? arg[3][28] : 0;
  a083=(a051*a039);
  a085=(a018*a083);
  a081=(a081+a085);
  a085=arg[3]? arg[3][8] : 0;
  a085=(a009-a085);
  a086=(a051*a026);
  a087=(a085*a086);
  a081=(a081+a087);
  a087=arg[3]? arg[3][9] : 0;
  a087=(a009-a087);
  a088=(a051*a043);
  a089=(a087*a088);
  a081=(a081+a089);
  a089=arg[3]? arg[3][10] : 0;
  a089=(a009-a089);
  a090=(a051*a030);
  a091=(a089*a090);
  a081=(a081+a091);
  a091=arg[3]? arg[3][11] : 0;
  a091=(a009-a091);
  a092=(a051*a047);
  a093=(a091*a092);
  a081=(a081+a093);
  a093=arg[3]? arg[3][12] : 0;
  a093=(a009-a093);
  a094=(a051*a035);
  a095=(a093*a094);
  a081=(a081+a095);
  a095=(a079*a081);
  a056=(a056-a095);
  a095=(a055*a021);
  a096=(a050*a014);
  a095=(a095-a096);
  a052=(a053*a052);
  a096=(a057*a022);
  a052=(a052+a096);
  a096=(a020*a010);
  a097=(a025*a096);
  a098=(a020*a005);
  a099=(a098*a027);
  a097=(a097+a099);
  a052=(a052+a097);
  a097=(a029*a096);
  a099=(a098*a031);
  a097=(a097+a099);
  a052=(a052+a097);
  a097=(a034*a096);
  a099=(a098*a036);
  a097=(a097+a099);
  a052=(a052+a097);
  a080=(a005*a080);
  a097=(a082*a010);
  a080=(a080+a097);
  a052=(a052-a080);
  a080=(a038*a096);
  a097=(a098*a040);
  a080=(a080+a097);
  a052=(a052-a080);
  a080=(a042*a096);
  a097=(a098*a044);
  a080=(a080+a097);
  a052=(a052-a080);
  a096=(a046*a096);
  a080=(a098*a048);
  a096=(a096+a080);
  a052=(a052-a096);
  a096=arg[3]? arg[3][13] : 0;
  a096=(a096-a006);
  a080=(a096*a083);
  a052=(a052+a080);
  a080=arg[3]? arg[3][14] : 0;
  a080=(a080-a006);
  a097=(a080*a086);
  a052=(a052+a097);
  a097=arg[3]? arg[3][15] : 0;
  a097=(a097-a006);
  a099=(a097*a088);
  a052=(a052+a099);
  a099=arg[3]? arg[3][16] : 0;
  a099=(a099-a006);
  a100=(a099*a090);
  a052=(a052+a100);
  a100=arg[3]? arg[3][17] : 0;
  a100=(a100-a006);
  a101=(a100*a092);
  a052=(a052+a101);
  a101=arg[3]? arg[3][18] : 0;
  a101=(a101-a006);
  a102=(a101*a094);
  a052=(a052+a102);
  a102=(a095*a052);
  a056=(a056+a102);
  a102=(a014*a019);
  a102=(a102*a063);
  a103=casadi_sq(a050);
  a104=(a103*a014);
  a105=casadi_sq(a055);
  a106=(a105*a019);
  a104=(a104+a106);
  a023=(a023*a063);
  a104=(a104+a023);
  a102=(a102-a104);
  a104=(2.*a050);
  a104=(a104*a055);
  a104=(a104*a021);
  a102=(a102+a104);
  a056=(a056/a102);
  a104=(a006*a056);
  a011=(a011-a104);
  a104=(a009*a022);
  a023=(a016*a007);
  a104=(a104-a023);
  a023=(a053*a104);
  a106=(a009*a053);
  a107=(a016*a012);
  a106=(a106-a107);
  a107=(a106*a022);
  a023=(a023+a107);
  a011=(a011-a023);
  a023=(a079*a028);
  a107=(a079*a041);
  a108=(a079*a045);
  a107=(a107+a108);
  a108=(a079*a049);
  a107=(a107+a108);
  a023=(a023-a107);
  a107=(a079*a032);
  a023=(a023+a107);
  a107=(a079*a037);
  a023=(a023+a107);
  a107=(a079*a033);
  a023=(a023-a107);
  a050=(a050*a055);
  a021=(a021*a063);
  a050=(a050-a021);
  a021=(a050*a052);
  a023=(a023+a021);
  a019=(a019*a063);
  a019=(a019-a103);
  a103=(a019*a081);
  a023=(a023+a103);
  a103=(a023/a102);
  a103=(a016*a103);
  a011=(a011+a103);
  a004=(a004*a011);
  a103=(a013*a005);
  a021=(a064*a024);
  a055=(a068*a024);
  a107=(a021+a055);
  a108=(a069*a024);
  a107=(a107+a108);
  a109=(a074*a024);
  a107=(a107-a109);
  a110=(a072*a024);
  a107=(a107-a110);
  a024=(a077*a024);
  a107=(a107-a024);
  a111=(a054*a005);
  a107=(a107+a111);
  a111=(a057*a012);
  a107=(a107-a111);
  a111=(a017*a107);
  a112=(a058*a025);
  a021=(a021+a112);
  a112=arg[0]? arg[0][20] : 0;
  a112=(a112*a059);
  a021=(a021-a112);
  a021=(a021+a066);
  a066=(a017*a021);
  a112=(a058*a029);
  a055=(a055+a112);
  a112=arg[0]? arg[0][22] : 0;
  a112=(a112*a059);
  a055=(a055-a112);
  a055=(a055+a070);
  a070=(a017*a055);
  a066=(a066+a070);
  a070=(a058*a034);
  a108=(a108+a070);
  a070=arg[0]? arg[0][24] : 0;
  a070=(a070*a059);
  a108=(a108-a070);
  a108=(a108+a073);
  a073=(a017*a108);
  a066=(a066+a073);
  a111=(a111-a066);
  a066=(a058*a038);
  a109=(a109+a066);
  a066=arg[0]? arg[0][19] : 0;
  a066=(a066*a059);
  a109=(a109-a066);
  a109=(a109+a075);
  a075=(a017*a109);
  a111=(a111+a075);
  a075=(a058*a042);
  a110=(a110+a075);
  a075=arg[0]? arg[0][21] : 0;
  a075=(a075*a059);
  a110=(a110-a075);
  a110=(a110+a078);
  a078=(a017*a110);
  a111=(a111+a078);
  a058=(a058*a046);
  a024=(a024+a058);
  a058=arg[0]? arg[0][23] : 0;
  a058=(a058*a059);
  a024=(a024-a058);
  a024=(a024+a061);
  a017=(a017*a024);
  a111=(a111+a017);
  a017=(a082*a012);
  a061=(a084*a038);
  a017=(a017+a061);
  a061=(a084*a042);
  a017=(a017+a061);
  a061=(a084*a046);
  a017=(a017+a061);
  a054=(a054*a053);
  a017=(a017-a054);
  a054=(a084*a025);
  a017=(a017-a054);
  a054=(a084*a029);
  a017=(a017-a054);
  a084=(a084*a034);
  a017=(a017-a084);
  a084=(a074*a051);
  a018=(a084*a018);
  a017=(a017+a018);
  a018=(a064*a051);
  a085=(a018*a085);
  a017=(a017+a085);
  a085=(a072*a051);
  a087=(a085*a087);
  a017=(a017+a087);
  a087=(a068*a051);
  a089=(a087*a089);
  a017=(a017+a089);
  a089=(a077*a051);
  a091=(a089*a091);
  a017=(a017+a091);
  a091=(a069*a051);
  a093=(a091*a093);
  a017=(a017+a093);
  a093=(a079*a017);
  a111=(a111-a093);
  a057=(a057*a053);
  a025=(a098*a025);
  a057=(a057+a025);
  a029=(a098*a029);
  a057=(a057+a029);
  a034=(a098*a034);
  a057=(a057+a034);
  a082=(a082*a005);
  a057=(a057-a082);
  a038=(a098*a038);
  a057=(a057-a038);
  a042=(a098*a042);
  a057=(a057-a042);
  a098=(a098*a046);
  a057=(a057-a098);
  a096=(a084*a096);
  a057=(a057+a096);
  a080=(a018*a080);
  a057=(a057+a080);
  a097=(a085*a097);
  a057=(a057+a097);
  a099=(a087*a099);
  a057=(a057+a099);
  a100=(a089*a100);
  a057=(a057+a100);
  a101=(a091*a101);
  a057=(a057+a101);
  a101=(a095*a057);
  a111=(a111+a101);
  a111=(a111/a102);
  a101=(a111*a006);
  a103=(a103-a101);
  a101=(a106*a053);
  a103=(a103-a101);
  a101=(a021*a079);
  a100=(a109*a079);
  a099=(a110*a079);
  a100=(a100+a099);
  a099=(a024*a079);
  a100=(a100+a099);
  a101=(a101-a100);
  a100=(a055*a079);
  a101=(a101+a100);
  a100=(a108*a079);
  a101=(a101+a100);
  a079=(a107*a079);
  a101=(a101-a079);
  a079=(a057*a050);
  a101=(a101+a079);
  a019=(a017*a019);
  a101=(a101+a019);
  a019=(a101/a102);
  a019=(a019*a016);
  a103=(a103+a019);
  a019=(2.*a000);
  a079=arg[4]? arg[4][8] : 0;
  a019=(a019*a079);
  a019=(2.*a019);
  a100=(2.*a003);
  a099=arg[4]? arg[4][9] : 0;
  a100=(a100*a099);
  a100=(2.*a100);
  a097=(a019+a100);
  a097=(a103*a097);
  a004=(a004+a097);
  a097=(a106*a012);
  a080=(a016*a005);
  a096=(a006*a053);
  a080=(a080-a096);
  a096=(a080*a005);
  a097=(a097-a096);
  a101=(a101/a102);
  a101=(a101*a009);
  a097=(a097-a101);
  a109=(a109*a095);
  a110=(a110*a095);
  a109=(a109+a110);
  a024=(a024*a095);
  a109=(a109+a024);
  a021=(a021*a095);
  a109=(a109-a021);
  a055=(a055*a095);
  a109=(a109-a055);
  a108=(a108*a095);
  a109=(a109-a108);
  a107=(a107*a095);
  a109=(a109+a107);
  a017=(a017*a050);
  a109=(a109+a017);
  a014=(a014*a063);
  a014=(a014-a105);
  a057=(a057*a014);
  a109=(a109+a057);
  a057=(a109/a102);
  a057=(a057*a006);
  a097=(a097+a057);
  a057=arg[4]? arg[4][6] : 0;
  a105=(2.*a057);
  a063=(a000*a105);
  a017=arg[0]? arg[0][6] : 0;
  a107=(2.*a017);
  a108=(a107*a079);
  a063=(a063+a108);
  a108=arg[4]? arg[4][7] : 0;
  a055=(2.*a108);
  a021=(a003*a055);
  a024=arg[0]? arg[0][7] : 0;
  a110=(2.*a024);
  a101=(a110*a099);
  a021=(a021+a101);
  a021=(a063+a021);
  a101=(a097*a021);
  a096=(a107*a000);
  a098=(a110*a003);
  a098=(a096+a098);
  a104=(a012*a104);
  a106=(a106*a007);
  a104=(a104+a106);
  a106=(a016*a010);
  a046=(a006*a022);
  a106=(a106-a046);
  a046=(a005*a106);
  a042=(a080*a010);
  a046=(a046+a042);
  a104=(a104-a046);
  a023=(a023/a102);
  a046=(a009*a023);
  a104=(a104-a046);
  a046=(a095*a041);
  a042=(a095*a045);
  a046=(a046+a042);
  a042=(a095*a049);
  a046=(a046+a042);
  a042=(a095*a028);
  a046=(a046-a042);
  a042=(a095*a032);
  a046=(a046-a042);
  a042=(a095*a037);
  a046=(a046-a042);
  a095=(a095*a033);
  a046=(a046+a095);
  a050=(a050*a081);
  a046=(a046+a050);
  a014=(a014*a052);
  a046=(a046+a014);
  a014=(a046/a102);
  a006=(a006*a014);
  a104=(a104+a006);
  a006=(a098*a104);
  a101=(a101+a006);
  a004=(a004-a101);
  a101=(2.*a024);
  a006=(a101*a000);
  a014=(a107*a003);
  a006=(a006-a014);
  a106=(a053*a106);
  a052=(a080*a022);
  a106=(a106+a052);
  a052=(a009*a056);
  a106=(a106+a052);
  a008=(a012*a008);
  a052=(a013*a007);
  a008=(a008+a052);
  a106=(a106-a008);
  a046=(a046/a102);
  a008=(a016*a046);
  a106=(a106-a008);
  a006=(a006*a106);
  a080=(a080*a053);
  a111=(a111*a009);
  a080=(a080+a111);
  a013=(a013*a012);
  a080=(a080-a013);
  a109=(a109/a102);
  a109=(a109*a016);
  a080=(a080-a109);
  a109=(2.*a108);
  a109=(a000*a109);
  a101=(a101*a079);
  a109=(a109+a101);
  a101=(a003*a105);
  a016=(a107*a099);
  a101=(a101+a016);
  a109=(a109-a101);
  a109=(a080*a109);
  a006=(a006+a109);
  a004=(a004-a006);
  a098=(a098*a051);
  a039=(a098*a039);
  a051=(a051*a021);
  a074=(a074*a051);
  a039=(a039+a074);
  a043=(a098*a043);
  a072=(a072*a051);
  a043=(a043+a072);
  a039=(a039+a043);
  a047=(a098*a047);
  a077=(a077*a051);
  a047=(a047+a077);
  a039=(a039+a047);
  a026=(a098*a026);
  a064=(a064*a051);
  a026=(a026+a064);
  a039=(a039+a026);
  a030=(a098*a030);
  a068=(a068*a051);
  a030=(a030+a068);
  a039=(a039+a030);
  a098=(a098*a035);
  a069=(a069*a051);
  a098=(a098+a069);
  a039=(a039+a098);
  a039=(a039/a015);
  a004=(a004+a039);
  if (res[0]!=0) res[0][3]=a004;
  a004=casadi_sq(a024);
  a004=(2.*a004);
  a002=(a002+a004);
  a002=(a002*a106);
  a039=(2.*a024);
  a039=(a039*a108);
  a039=(2.*a039);
  a100=(a100+a039);
  a100=(a080*a100);
  a002=(a002+a100);
  a100=(2.*a000);
  a098=(a100*a003);
  a069=(a107*a024);
  a051=(a098-a069);
  a035=(a051*a104);
  a030=(2.*a079);
  a030=(a003*a030);
  a100=(a100*a099);
  a030=(a030+a100);
  a105=(a024*a105);
  a107=(a107*a108);
  a105=(a105+a107);
  a107=(a030-a105);
  a100=(a097*a107);
  a035=(a035+a100);
  a100=(a110*a000);
  a014=(a014+a100);
  a014=(a014*a011);
  a055=(a000*a055);
  a110=(a110*a079);
  a055=(a055+a110);
  a101=(a101+a055);
  a101=(a103*a101);
  a014=(a014+a101);
  a035=(a035+a014);
  a002=(a002-a035);
  a035=(a051*a083);
  a014=(a084*a107);
  a035=(a035+a014);
  a014=(a051*a086);
  a101=(a018*a107);
  a014=(a014+a101);
  a035=(a035+a014);
  a014=(a051*a088);
  a101=(a085*a107);
  a014=(a014+a101);
  a035=(a035+a014);
  a014=(a051*a090);
  a101=(a087*a107);
  a014=(a014+a101);
  a035=(a035+a014);
  a014=(a051*a092);
  a101=(a089*a107);
  a014=(a014+a101);
  a035=(a035+a014);
  a051=(a051*a094);
  a107=(a091*a107);
  a051=(a051+a107);
  a035=(a035+a051);
  a035=(a035/a015);
  a002=(a002+a035);
  if (res[0]!=0) res[0][4]=a002;
  a002=1.;
  a002=(a002-a001);
  a002=(a002-a004);
  a083=(a002*a083);
  a019=(a019+a039);
  a084=(a084*a019);
  a083=(a083-a084);
  a086=(a002*a086);
  a018=(a018*a019);
  a086=(a086-a018);
  a083=(a083+a086);
  a088=(a002*a088);
  a085=(a085*a019);
  a088=(a088-a085);
  a083=(a083+a088);
  a090=(a002*a090);
  a087=(a087*a019);
  a090=(a090-a087);
  a083=(a083+a090);
  a092=(a002*a092);
  a089=(a089*a019);
  a092=(a092-a089);
  a083=(a083+a092);
  a094=(a002*a094);
  a091=(a091*a019);
  a094=(a094-a091);
  a083=(a083+a094);
  a083=(a083/a015);
  a002=(a002*a104);
  a097=(a097*a019);
  a002=(a002-a097);
  a069=(a069+a098);
  a069=(a069*a106);
  a105=(a105+a030);
  a080=(a080*a105);
  a069=(a069+a080);
  a002=(a002+a069);
  a069=(2.*a024);
  a080=(a069*a003);
  a080=(a080-a096);
  a080=(a080*a011);
  a011=(2.*a108);
  a011=(a003*a011);
  a069=(a069*a099);
  a011=(a011+a069);
  a011=(a011-a063);
  a103=(a103*a011);
  a080=(a080+a103);
  a002=(a002+a080);
  a083=(a083-a002);
  if (res[0]!=0) res[0][5]=a083;
  a083=5.0000000000000000e-01;
  a007=(a083*a007);
  a002=(a024*a007);
  a012=(a083*a012);
  a080=(a012*a108);
  a002=(a002+a080);
  a080=(a083*a079);
  a103=(a005*a080);
  a011=(a083*a000);
  a063=(a011*a010);
  a103=(a103+a063);
  a002=(a002+a103);
  a103=(a083*a099);
  a063=(a053*a103);
  a069=(a083*a003);
  a096=(a069*a022);
  a063=(a063+a096);
  a002=(a002+a063);
  a002=(-a002);
  if (res[0]!=0) res[0][6]=a002;
  a002=(a017*a007);
  a063=(a012*a057);
  a002=(a002+a063);
  a080=(a053*a080);
  a011=(a011*a022);
  a080=(a080+a011);
  a002=(a002+a080);
  a103=(a005*a103);
  a069=(a069*a010);
  a103=(a103+a069);
  a002=(a002-a103);
  if (res[0]!=0) res[0][7]=a002;
  a003=(a003*a007);
  a099=(a012*a099);
  a003=(a003+a099);
  a057=(a083*a057);
  a099=(a005*a057);
  a017=(a083*a017);
  a002=(a017*a010);
  a099=(a099+a002);
  a003=(a003+a099);
  a108=(a083*a108);
  a099=(a053*a108);
  a083=(a083*a024);
  a024=(a083*a022);
  a099=(a099+a024);
  a003=(a003-a099);
  if (res[0]!=0) res[0][8]=a003;
  a053=(a053*a057);
  a017=(a017*a022);
  a053=(a053+a017);
  a005=(a005*a108);
  a083=(a083*a010);
  a005=(a005+a083);
  a053=(a053+a005);
  a000=(a000*a007);
  a012=(a012*a079);
  a000=(a000+a012);
  a053=(a053-a000);
  if (res[0]!=0) res[0][9]=a053;
  if (res[0]!=0) res[0][10]=a046;
  if (res[0]!=0) res[0][11]=a023;
  if (res[0]!=0) res[0][12]=a056;
  a056=(a020*a056);
  a041=(a041+a056);
  a041=(a041/a020);
  a041=(-a041);
  if (res[0]!=0) res[0][13]=a041;
  a028=(a056-a028);
  a028=(a028/a020);
  if (res[0]!=0) res[0][14]=a028;
  a045=(a045+a056);
  a045=(a045/a020);
  a045=(-a045);
  if (res[0]!=0) res[0][15]=a045;
  a032=(a056-a032);
  a032=(a032/a020);
  if (res[0]!=0) res[0][16]=a032;
  a049=(a049+a056);
  a049=(a049/a020);
  a049=(-a049);
  if (res[0]!=0) res[0][17]=a049;
  a056=(a056-a037);
  a056=(a056/a020);
  if (res[0]!=0) res[0][18]=a056;
  a056=arg[4]? arg[4][25] : 0;
  a020=arg[3]? arg[3][31] : 0;
  a062=(a020*a062);
  a062=(a056-a062);
  a037=arg[3]? arg[3][33] : 0;
  a040=(a037*a040);
  a062=(a062-a040);
  a040=arg[3]? arg[3][32] : 0;
  a062=(a062/a040);
  if (res[0]!=0) res[0][19]=a062;
  a062=arg[4]? arg[4][26] : 0;
  a060=(a020*a060);
  a060=(a062-a060);
  a027=(a037*a027);
  a060=(a060-a027);
  a060=(a060/a040);
  if (res[0]!=0) res[0][20]=a060;
  a060=arg[4]? arg[4][27] : 0;
  a071=(a020*a071);
  a071=(a060-a071);
  a044=(a037*a044);
  a071=(a071-a044);
  a071=(a071/a040);
  if (res[0]!=0) res[0][21]=a071;
  a071=arg[4]? arg[4][28] : 0;
  a067=(a020*a067);
  a067=(a071-a067);
  a031=(a037*a031);
  a067=(a067-a031);
  a067=(a067/a040);
  if (res[0]!=0) res[0][22]=a067;
  a067=arg[4]? arg[4][29] : 0;
  a076=(a020*a076);
  a076=(a067-a076);
  a048=(a037*a048);
  a076=(a076-a048);
  a076=(a076/a040);
  if (res[0]!=0) res[0][23]=a076;
  a076=arg[4]? arg[4][30] : 0;
  a020=(a020*a065);
  a020=(a076-a020);
  a037=(a037*a036);
  a020=(a020-a037);
  a020=(a020/a040);
  if (res[0]!=0) res[0][24]=a020;
  a020=arg[3]? arg[3][38] : 0;
  a040=arg[5]? arg[5][0] : 0;
  a040=(a020*a040);
  a040=(a040-a056);
  a056=arg[3]? arg[3][39] : 0;
  a040=(a040/a056);
  if (res[0]!=0) res[0][25]=a040;
  a040=arg[5]? arg[5][1] : 0;
  a040=(a020*a040);
  a040=(a040-a062);
  a040=(a040/a056);
  if (res[0]!=0) res[0][26]=a040;
  a040=arg[5]? arg[5][2] : 0;
  a040=(a020*a040);
  a040=(a040-a060);
  a040=(a040/a056);
  if (res[0]!=0) res[0][27]=a040;
  a040=arg[5]? arg[5][3] : 0;
  a040=(a020*a040);
  a040=(a040-a071);
  a040=(a040/a056);
  if (res[0]!=0) res[0][28]=a040;
  a040=arg[5]? arg[5][4] : 0;
  a040=(a020*a040);
  a040=(a040-a067);
  a040=(a040/a056);
  if (res[0]!=0) res[0][29]=a040;
  a040=arg[5]? arg[5][5] : 0;
  a020=(a020*a040);
  a020=(a020-a076);
  a020=(a020/a056);
  if (res[0]!=0) res[0][30]=a020;
  return 0;
}

int hexa_x_full_kernel_dynamics_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_dynamics_jvp_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, const casadi_real* dx, const casadi_real* du, const casadi_real* dd, casadi_real* dxdot, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int hexa_x_full_kernel_dynamics_jvp_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_dynamics_jvp_release(int mem) {
}

void hexa_x_full_kernel_dynamics_jvp_incref(void) {
}

void hexa_x_full_kernel_dynamics_jvp_decref(void) {
}

casadi_int hexa_x_full_kernel_dynamics_jvp_n_in(void) { return 7;}

casadi_int hexa_x_full_kernel_dynamics_jvp_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_dynamics_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_dynamics_jvp_name_in(casadi_int i) {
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

const char* hexa_x_full_kernel_dynamics_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dxdot";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_dynamics_jvp_sparsity_in(casadi_int i) {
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

const casadi_int* hexa_x_full_kernel_dynamics_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_x_full_kernel_dynamics_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_dynamics_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_attitude:(x[31])->(euler[3]) */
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

int hexa_x_full_kernel_attitude(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_attitude_unrolled(const casadi_real* x, casadi_real* euler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = euler;
  return casadi_f5(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_attitude_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_attitude_release(int mem) {
}

void hexa_x_full_kernel_attitude_incref(void) {
}

void hexa_x_full_kernel_attitude_decref(void) {
}

casadi_int hexa_x_full_kernel_attitude_n_in(void) { return 1;}

casadi_int hexa_x_full_kernel_attitude_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_attitude_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_attitude_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_attitude_name_out(casadi_int i) {
  switch (i) {
    case 0: return "euler";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_attitude_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_attitude_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int hexa_x_full_kernel_attitude_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_attitude_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_attitude_jvp:(x[31],dx[31])->(deuler[3]) */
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

int hexa_x_full_kernel_attitude_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_attitude_jvp_unrolled(const casadi_real* x, const casadi_real* dx, casadi_real* deuler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = dx;
  res[0] = deuler;
  return casadi_f6(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_attitude_jvp_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_attitude_jvp_release(int mem) {
}

void hexa_x_full_kernel_attitude_jvp_incref(void) {
}

void hexa_x_full_kernel_attitude_jvp_decref(void) {
}

casadi_int hexa_x_full_kernel_attitude_jvp_n_in(void) { return 2;}

casadi_int hexa_x_full_kernel_attitude_jvp_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_attitude_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_attitude_jvp_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "dx";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_attitude_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "deuler";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_attitude_jvp_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_attitude_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int hexa_x_full_kernel_attitude_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_attitude_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_ground:(x[31])->(x_ground[31]) */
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
  return 0;
}

int hexa_x_full_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f7(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_ground_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_ground_release(int mem) {
}

void hexa_x_full_kernel_ground_incref(void) {
}

void hexa_x_full_kernel_ground_decref(void) {
}

casadi_int hexa_x_full_kernel_ground_n_in(void) { return 1;}

casadi_int hexa_x_full_kernel_ground_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_x_full_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_mixer:(p[41])->(A[4x6],B[4x6]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[0]? arg[0][28] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][13] : 0;
  a02=arg[0]? arg[0][26] : 0;
  a01=(a01-a02);
  a03=(a00*a01);
  if (res[0]!=0) res[0][1]=a03;
  a03=arg[0]? arg[0][25] : 0;
  a04=arg[0]? arg[0][7] : 0;
  a04=(a03-a04);
  a05=(a00*a04);
  if (res[0]!=0) res[0][2]=a05;
  a05=arg[0]? arg[0][29] : 0;
  a06=(-a05);
  if (res[0]!=0) res[0][3]=a06;
  if (res[0]!=0) res[0][4]=a00;
  a07=arg[0]? arg[0][14] : 0;
  a07=(a07-a02);
  a08=(a00*a07);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[0]? arg[0][8] : 0;
  a08=(a03-a08);
  a09=(a00*a08);
  if (res[0]!=0) res[0][6]=a09;
  if (res[0]!=0) res[0][7]=a05;
  if (res[0]!=0) res[0][8]=a00;
  a09=arg[0]? arg[0][15] : 0;
  a09=(a09-a02);
  a10=(a00*a09);
  if (res[0]!=0) res[0][9]=a10;
  a10=arg[0]? arg[0][9] : 0;
  a10=(a03-a10);
  a11=(a00*a10);
  if (res[0]!=0) res[0][10]=a11;
  if (res[0]!=0) res[0][11]=a06;
  if (res[0]!=0) res[0][12]=a00;
  a11=arg[0]? arg[0][16] : 0;
  a11=(a11-a02);
  a12=(a00*a11);
  if (res[0]!=0) res[0][13]=a12;
  a12=arg[0]? arg[0][10] : 0;
  a12=(a03-a12);
  a13=(a00*a12);
  if (res[0]!=0) res[0][14]=a13;
  if (res[0]!=0) res[0][15]=a05;
  if (res[0]!=0) res[0][16]=a00;
  a13=arg[0]? arg[0][17] : 0;
  a13=(a13-a02);
  a14=(a00*a13);
  if (res[0]!=0) res[0][17]=a14;
  a14=arg[0]? arg[0][11] : 0;
  a14=(a03-a14);
  a15=(a00*a14);
  if (res[0]!=0) res[0][18]=a15;
  if (res[0]!=0) res[0][19]=a06;
  if (res[0]!=0) res[0][20]=a00;
  a06=arg[0]? arg[0][18] : 0;
  a06=(a06-a02);
  a02=(a00*a06);
  if (res[0]!=0) res[0][21]=a02;
  a02=arg[0]? arg[0][12] : 0;
  a03=(a03-a02);
  a02=(a00*a03);
  if (res[0]!=0) res[0][22]=a02;
  if (res[0]!=0) res[0][23]=a05;
  a02=1.;
  if (res[1]!=0) res[1][0]=a02;
  if (res[1]!=0) res[1][1]=a01;
  if (res[1]!=0) res[1][2]=a04;
  a05=(a05/a00);
  a00=(-a05);
  if (res[1]!=0) res[1][3]=a00;
  if (res[1]!=0) res[1][4]=a02;
  if (res[1]!=0) res[1][5]=a07;
  if (res[1]!=0) res[1][6]=a08;
  if (res[1]!=0) res[1][7]=a05;
  if (res[1]!=0) res[1][8]=a02;
  if (res[1]!=0) res[1][9]=a09;
  if (res[1]!=0) res[1][10]=a10;
  if (res[1]!=0) res[1][11]=a00;
  if (res[1]!=0) res[1][12]=a02;
  if (res[1]!=0) res[1][13]=a11;
  if (res[1]!=0) res[1][14]=a12;
  if (res[1]!=0) res[1][15]=a05;
  if (res[1]!=0) res[1][16]=a02;
  if (res[1]!=0) res[1][17]=a13;
  if (res[1]!=0) res[1][18]=a14;
  if (res[1]!=0) res[1][19]=a00;
  if (res[1]!=0) res[1][20]=a02;
  if (res[1]!=0) res[1][21]=a06;
  if (res[1]!=0) res[1][22]=a03;
  if (res[1]!=0) res[1][23]=a05;
  return 0;
}

int hexa_x_full_kernel_mixer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_mixer_unrolled(const casadi_real* p, casadi_real* A, casadi_real* B, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = p;
  res[0] = A;
  res[1] = B;
  return casadi_f8(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_mixer_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_mixer_release(int mem) {
}

void hexa_x_full_kernel_mixer_incref(void) {
}

void hexa_x_full_kernel_mixer_decref(void) {
}

casadi_int hexa_x_full_kernel_mixer_n_in(void) { return 1;}

casadi_int hexa_x_full_kernel_mixer_n_out(void) { return 2;}

casadi_real hexa_x_full_kernel_mixer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_mixer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_mixer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "B";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_mixer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_mixer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s7;
    default: return 0;
  }
}

int hexa_x_full_kernel_mixer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_mixer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_allocation:(wrench[4],p[41])->(F[6]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39;
  a00=6.;
  a01=36.;
  a02=arg[1]? arg[1][13] : 0;
  a03=arg[1]? arg[1][26] : 0;
  a02=(a02-a03);
  a04=arg[1]? arg[1][14] : 0;
  a04=(a04-a03);
  a05=(a02+a04);
  a06=arg[1]? arg[1][15] : 0;
  a06=(a06-a03);
  a05=(a05+a06);
  a07=arg[1]? arg[1][16] : 0;
  a07=(a07-a03);
  a05=(a05+a07);
  a08=arg[1]? arg[1][17] : 0;
  a08=(a08-a03);
  a05=(a05+a08);
  a09=arg[1]? arg[1][18] : 0;
  a09=(a09-a03);
  a05=(a05+a09);
  a03=casadi_sq(a05);
  a01=(a01+a03);
  a03=arg[1]? arg[1][25] : 0;
  a10=arg[1]? arg[1][7] : 0;
  a10=(a03-a10);
  a11=arg[1]? arg[1][8] : 0;
  a11=(a03-a11);
  a12=(a10+a11);
  a13=arg[1]? arg[1][9] : 0;
  a13=(a03-a13);
  a12=(a12+a13);
  a14=arg[1]? arg[1][10] : 0;
  a14=(a03-a14);
  a12=(a12+a14);
  a15=arg[1]? arg[1][11] : 0;
  a15=(a03-a15);
  a12=(a12+a15);
  a16=arg[1]? arg[1][12] : 0;
  a03=(a03-a16);
  a12=(a12+a03);
  a16=casadi_sq(a12);
  a01=(a01+a16);
  a01=sqrt(a01);
  a00=(a00/a01);
  a16=arg[0]? arg[0][0] : 0;
  a17=(a00*a16);
  a05=(a05/a01);
  a18=arg[0]? arg[0][1] : 0;
  a19=(a05*a18);
  a17=(a17+a19);
  a12=(a12/a01);
  a19=arg[0]? arg[0][2] : 0;
  a20=(a12*a19);
  a17=(a17+a20);
  a20=arg[1]? arg[1][29] : 0;
  a21=arg[1]? arg[1][28] : 0;
  a20=(a20/a21);
  a21=(a04*a20);
  a22=(a02*a20);
  a21=(a21-a22);
  a22=(a06*a20);
  a21=(a21-a22);
  a22=(a07*a20);
  a21=(a21+a22);
  a22=(a08*a20);
  a21=(a21-a22);
  a22=(a09*a20);
  a21=(a21+a22);
  a22=(a21*a05);
  a23=(a11*a20);
  a24=(a10*a20);
  a23=(a23-a24);
  a24=(a13*a20);
  a23=(a23-a24);
  a24=(a14*a20);
  a23=(a23+a24);
  a24=(a15*a20);
  a23=(a23-a24);
  a24=(a03*a20);
  a23=(a23+a24);
  a24=(a23*a12);
  a22=(a22+a24);
  a24=(a22*a05);
  a21=(a21-a24);
  a24=casadi_sq(a02);
  a25=casadi_sq(a04);
  a24=(a24+a25);
  a25=casadi_sq(a06);
  a24=(a24+a25);
  a25=casadi_sq(a07);
  a24=(a24+a25);
  a25=casadi_sq(a08);
  a24=(a24+a25);
  a25=casadi_sq(a09);
  a24=(a24+a25);
  a25=(a02+a04);
  a25=(a25+a06);
  a25=(a25+a07);
  a25=(a25+a08);
  a25=(a25+a09);
  a26=(a25*a00);
  a27=(a24*a05);
  a26=(a26+a27);
  a27=(a10*a02);
  a28=(a11*a04);
  a27=(a27+a28);
  a28=(a13*a06);
  a27=(a27+a28);
  a28=(a14*a07);
  a27=(a27+a28);
  a28=(a15*a08);
  a27=(a27+a28);
  a28=(a03*a09);
  a27=(a27+a28);
  a28=(a27*a12);
  a26=(a26+a28);
  a28=(a26*a05);
  a24=(a24-a28);
  a28=(a26*a00);
  a25=(a25-a28);
  a28=casadi_sq(a25);
  a29=casadi_sq(a24);
  a28=(a28+a29);
  a29=(a26*a12);
  a27=(a27-a29);
  a29=casadi_sq(a27);
  a28=(a28+a29);
  a29=(a20*a04);
  a30=(a20*a02);
  a29=(a29-a30);
  a30=(a20*a06);
  a29=(a29-a30);
  a30=(a20*a07);
  a29=(a29+a30);
  a30=(a20*a08);
  a29=(a29-a30);
  a30=(a20*a09);
  a29=(a29+a30);
  a30=casadi_sq(a29);
  a28=(a28+a30);
  a28=sqrt(a28);
  a24=(a24/a28);
  a30=(a21*a24);
  a31=(a22*a00);
  a25=(a25/a28);
  a32=(a31*a25);
  a30=(a30-a32);
  a32=(a22*a12);
  a23=(a23-a32);
  a27=(a27/a28);
  a32=(a23*a27);
  a30=(a30+a32);
  a32=3.;
  a33=casadi_sq(a20);
  a32=(a32*a33);
  a33=casadi_sq(a20);
  a32=(a32+a33);
  a33=casadi_sq(a20);
  a32=(a32+a33);
  a33=casadi_sq(a20);
  a32=(a32+a33);
  a29=(a29/a28);
  a33=(a32*a29);
  a30=(a30+a33);
  a33=(a30*a24);
  a21=(a21-a33);
  a33=(a02*a10);
  a34=(a04*a11);
  a33=(a33+a34);
  a34=(a06*a13);
  a33=(a33+a34);
  a34=(a07*a14);
  a33=(a33+a34);
  a34=(a08*a15);
  a33=(a33+a34);
  a34=(a09*a03);
  a33=(a33+a34);
  a34=(a10+a11);
  a34=(a34+a13);
  a34=(a34+a14);
  a34=(a34+a15);
  a34=(a34+a03);
  a35=(a34*a00);
  a36=(a33*a05);
  a35=(a35+a36);
  a36=casadi_sq(a10);
  a37=casadi_sq(a11);
  a36=(a36+a37);
  a37=casadi_sq(a13);
  a36=(a36+a37);
  a37=casadi_sq(a14);
  a36=(a36+a37);
  a37=casadi_sq(a15);
  a36=(a36+a37);
  a37=casadi_sq(a03);
  a36=(a36+a37);
  a37=(a36*a12);
  a35=(a35+a37);
  a05=(a35*a05);
  a33=(a33-a05);
  a00=(a35*a00);
  a34=(a34-a00);
  a00=(a34*a25);
  a05=(a33*a24);
  a00=(a00+a05);
  a12=(a35*a12);
  a36=(a36-a12);
  a12=(a36*a27);
  a00=(a00+a12);
  a12=(a20*a11);
  a05=(a20*a10);
  a12=(a12-a05);
  a05=(a20*a13);
  a12=(a12-a05);
  a05=(a20*a14);
  a12=(a12+a05);
  a05=(a20*a15);
  a12=(a12-a05);
  a05=(a20*a03);
  a12=(a12+a05);
  a05=(a12*a29);
  a00=(a00+a05);
  a05=(a00*a24);
  a33=(a33-a05);
  a05=(a00*a25);
  a34=(a34-a05);
  a05=casadi_sq(a34);
  a37=casadi_sq(a33);
  a05=(a05+a37);
  a37=(a00*a27);
  a36=(a36-a37);
  a37=casadi_sq(a36);
  a05=(a05+a37);
  a37=(a00*a29);
  a12=(a12-a37);
  a37=casadi_sq(a12);
  a05=(a05+a37);
  a05=sqrt(a05);
  a33=(a33/a05);
  a37=(a21*a33);
  a38=(a30*a25);
  a31=(a31+a38);
  a34=(a34/a05);
  a38=(a31*a34);
  a37=(a37-a38);
  a38=(a30*a27);
  a23=(a23-a38);
  a36=(a36/a05);
  a38=(a23*a36);
  a37=(a37+a38);
  a38=(a30*a29);
  a32=(a32-a38);
  a12=(a12/a05);
  a38=(a32*a12);
  a37=(a37+a38);
  a38=(a37*a33);
  a21=(a21-a38);
  a38=(a37*a34);
  a31=(a31+a38);
  a38=casadi_sq(a31);
  a39=casadi_sq(a21);
  a38=(a38+a39);
  a39=(a37*a36);
  a23=(a23-a39);
  a39=casadi_sq(a23);
  a38=(a38+a39);
  a39=(a37*a12);
  a32=(a32-a39);
  a39=casadi_sq(a32);
  a38=(a38+a39);
  a38=sqrt(a38);
  a21=(a21/a38);
  a21=(a21*a18);
  a31=(a31/a38);
  a31=(a31*a16);
  a21=(a21-a31);
  a23=(a23/a38);
  a23=(a23*a19);
  a21=(a21+a23);
  a32=(a32/a38);
  a23=arg[0]? arg[0][3] : 0;
  a32=(a32*a23);
  a21=(a21+a32);
  a21=(a21/a38);
  a22=(a22*a21);
  a17=(a17-a22);
  a34=(a34*a16);
  a33=(a33*a18);
  a34=(a34+a33);
  a36=(a36*a19);
  a34=(a34+a36);
  a12=(a12*a23);
  a34=(a34+a12);
  a37=(a37*a21);
  a34=(a34-a37);
  a34=(a34/a05);
  a35=(a35*a34);
  a17=(a17-a35);
  a25=(a25*a16);
  a24=(a24*a18);
  a25=(a25+a24);
  a27=(a27*a19);
  a25=(a25+a27);
  a29=(a29*a23);
  a25=(a25+a29);
  a30=(a30*a21);
  a25=(a25-a30);
  a00=(a00*a34);
  a25=(a25-a00);
  a25=(a25/a28);
  a26=(a26*a25);
  a17=(a17-a26);
  a17=(a17/a01);
  a02=(a02*a25);
  a02=(a17+a02);
  a10=(a10*a34);
  a02=(a02+a10);
  a10=(a20*a21);
  a02=(a02-a10);
  if (res[0]!=0) res[0][0]=a02;
  a04=(a04*a25);
  a04=(a17+a04);
  a11=(a11*a34);
  a04=(a04+a11);
  a11=(a20*a21);
  a04=(a04+a11);
  if (res[0]!=0) res[0][1]=a04;
  a06=(a06*a25);
  a06=(a17+a06);
  a13=(a13*a34);
  a06=(a06+a13);
  a13=(a20*a21);
  a06=(a06-a13);
  if (res[0]!=0) res[0][2]=a06;
  a07=(a07*a25);
  a07=(a17+a07);
  a14=(a14*a34);
  a07=(a07+a14);
  a14=(a20*a21);
  a07=(a07+a14);
  if (res[0]!=0) res[0][3]=a07;
  a08=(a08*a25);
  a08=(a17+a08);
  a15=(a15*a34);
  a08=(a08+a15);
  a15=(a20*a21);
  a08=(a08-a15);
  if (res[0]!=0) res[0][4]=a08;
  a09=(a09*a25);
  a17=(a17+a09);
  a03=(a03*a34);
  a17=(a17+a03);
  a20=(a20*a21);
  a17=(a17+a20);
  if (res[0]!=0) res[0][5]=a17;
  return 0;
}

int hexa_x_full_kernel_allocation(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_allocation_unrolled(const casadi_real* wrench, const casadi_real* p, casadi_real* F, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = wrench;
  arg[1] = p;
  res[0] = F;
  return casadi_f9(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_allocation_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_allocation_release(int mem) {
}

void hexa_x_full_kernel_allocation_incref(void) {
}

void hexa_x_full_kernel_allocation_decref(void) {
}

casadi_int hexa_x_full_kernel_allocation_n_in(void) { return 2;}

casadi_int hexa_x_full_kernel_allocation_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_allocation_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_allocation_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrench";
    case 1: return "p";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_allocation_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_allocation_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_allocation_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int hexa_x_full_kernel_allocation_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_allocation_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_hover_trim:(z,p[41])->(x[31],u[6]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36;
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
  a00=arg[1]? arg[1][28] : 0;
  a01=3.;
  a02=casadi_sq(a00);
  a02=(a01*a02);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a02);
  a04=arg[1]? arg[1][13] : 0;
  a05=arg[1]? arg[1][26] : 0;
  a04=(a04-a05);
  a04=(a00*a04);
  a06=(a04*a00);
  a07=arg[1]? arg[1][14] : 0;
  a07=(a07-a05);
  a07=(a00*a07);
  a08=(a07*a00);
  a06=(a06+a08);
  a08=arg[1]? arg[1][15] : 0;
  a08=(a08-a05);
  a08=(a00*a08);
  a09=(a08*a00);
  a06=(a06+a09);
  a09=arg[1]? arg[1][16] : 0;
  a09=(a09-a05);
  a09=(a00*a09);
  a10=(a09*a00);
  a06=(a06+a10);
  a10=arg[1]? arg[1][17] : 0;
  a10=(a10-a05);
  a10=(a00*a10);
  a11=(a10*a00);
  a06=(a06+a11);
  a11=arg[1]? arg[1][18] : 0;
  a11=(a11-a05);
  a11=(a00*a11);
  a05=(a11*a00);
  a06=(a06+a05);
  a05=casadi_sq(a06);
  a03=(a03+a05);
  a05=arg[1]? arg[1][25] : 0;
  a12=arg[1]? arg[1][7] : 0;
  a12=(a05-a12);
  a12=(a00*a12);
  a13=(a12*a00);
  a14=arg[1]? arg[1][8] : 0;
  a14=(a05-a14);
  a14=(a00*a14);
  a15=(a14*a00);
  a13=(a13+a15);
  a15=arg[1]? arg[1][9] : 0;
  a15=(a05-a15);
  a15=(a00*a15);
  a16=(a15*a00);
  a13=(a13+a16);
  a16=arg[1]? arg[1][10] : 0;
  a16=(a05-a16);
  a16=(a00*a16);
  a17=(a16*a00);
  a13=(a13+a17);
  a17=arg[1]? arg[1][11] : 0;
  a17=(a05-a17);
  a17=(a00*a17);
  a18=(a17*a00);
  a13=(a13+a18);
  a18=arg[1]? arg[1][12] : 0;
  a05=(a05-a18);
  a05=(a00*a05);
  a18=(a05*a00);
  a13=(a13+a18);
  a18=casadi_sq(a13);
  a03=(a03+a18);
  a03=sqrt(a03);
  a02=(a02/a03);
  a18=arg[1]? arg[1][40] : 0;
  a19=arg[1]? arg[1][0] : 0;
  a18=(a18*a19);
  a19=(a02*a18);
  a20=arg[1]? arg[1][29] : 0;
  a21=(a07*a20);
  a22=(a04*a20);
  a21=(a21-a22);
  a22=(a08*a20);
  a21=(a21-a22);
  a22=(a09*a20);
  a21=(a21+a22);
  a22=(a10*a20);
  a21=(a21-a22);
  a22=(a11*a20);
  a21=(a21+a22);
  a06=(a06/a03);
  a22=(a21*a06);
  a23=(a14*a20);
  a24=(a12*a20);
  a23=(a23-a24);
  a24=(a15*a20);
  a23=(a23-a24);
  a24=(a16*a20);
  a23=(a23+a24);
  a24=(a17*a20);
  a23=(a23-a24);
  a24=(a05*a20);
  a23=(a23+a24);
  a13=(a13/a03);
  a24=(a23*a13);
  a22=(a22+a24);
  a24=(a22*a02);
  a25=(a22*a06);
  a21=(a21-a25);
  a25=casadi_sq(a04);
  a26=casadi_sq(a07);
  a25=(a25+a26);
  a26=casadi_sq(a08);
  a25=(a25+a26);
  a26=casadi_sq(a09);
  a25=(a25+a26);
  a26=casadi_sq(a10);
  a25=(a25+a26);
  a26=casadi_sq(a11);
  a25=(a25+a26);
  a26=(a00*a04);
  a27=(a00*a07);
  a26=(a26+a27);
  a27=(a00*a08);
  a26=(a26+a27);
  a27=(a00*a09);
  a26=(a26+a27);
  a27=(a00*a10);
  a26=(a26+a27);
  a27=(a00*a11);
  a26=(a26+a27);
  a27=(a26*a02);
  a28=(a25*a06);
  a27=(a27+a28);
  a28=(a12*a04);
  a29=(a14*a07);
  a28=(a28+a29);
  a29=(a15*a08);
  a28=(a28+a29);
  a29=(a16*a09);
  a28=(a28+a29);
  a29=(a17*a10);
  a28=(a28+a29);
  a29=(a05*a11);
  a28=(a28+a29);
  a29=(a28*a13);
  a27=(a27+a29);
  a29=(a27*a06);
  a25=(a25-a29);
  a29=(a27*a02);
  a26=(a26-a29);
  a29=casadi_sq(a26);
  a30=casadi_sq(a25);
  a29=(a29+a30);
  a30=(a27*a13);
  a28=(a28-a30);
  a30=casadi_sq(a28);
  a29=(a29+a30);
  a30=(a20*a07);
  a31=(a20*a04);
  a30=(a30-a31);
  a31=(a20*a08);
  a30=(a30-a31);
  a31=(a20*a09);
  a30=(a30+a31);
  a31=(a20*a10);
  a30=(a30-a31);
  a31=(a20*a11);
  a30=(a30+a31);
  a31=casadi_sq(a30);
  a29=(a29+a31);
  a29=sqrt(a29);
  a25=(a25/a29);
  a31=(a21*a25);
  a26=(a26/a29);
  a32=(a24*a26);
  a31=(a31-a32);
  a32=(a22*a13);
  a23=(a23-a32);
  a28=(a28/a29);
  a32=(a23*a28);
  a31=(a31+a32);
  a32=casadi_sq(a20);
  a01=(a01*a32);
  a32=casadi_sq(a20);
  a01=(a01+a32);
  a32=casadi_sq(a20);
  a01=(a01+a32);
  a32=casadi_sq(a20);
  a01=(a01+a32);
  a30=(a30/a29);
  a32=(a01*a30);
  a31=(a31+a32);
  a32=(a31*a26);
  a24=(a24+a32);
  a32=(a31*a25);
  a21=(a21-a32);
  a32=(a04*a12);
  a33=(a07*a14);
  a32=(a32+a33);
  a33=(a08*a15);
  a32=(a32+a33);
  a33=(a09*a16);
  a32=(a32+a33);
  a33=(a10*a17);
  a32=(a32+a33);
  a33=(a11*a05);
  a32=(a32+a33);
  a33=(a00*a12);
  a34=(a00*a14);
  a33=(a33+a34);
  a34=(a00*a15);
  a33=(a33+a34);
  a34=(a00*a16);
  a33=(a33+a34);
  a34=(a00*a17);
  a33=(a33+a34);
  a34=(a00*a05);
  a33=(a33+a34);
  a34=(a33*a02);
  a35=(a32*a06);
  a34=(a34+a35);
  a35=casadi_sq(a12);
  a36=casadi_sq(a14);
  a35=(a35+a36);
  a36=casadi_sq(a15);
  a35=(a35+a36);
  a36=casadi_sq(a16);
  a35=(a35+a36);
  a36=casadi_sq(a17);
  a35=(a35+a36);
  a36=casadi_sq(a05);
  a35=(a35+a36);
  a36=(a35*a13);
  a34=(a34+a36);
  a06=(a34*a06);
  a32=(a32-a06);
  a02=(a34*a02);
  a33=(a33-a02);
  a02=(a33*a26);
  a06=(a32*a25);
  a02=(a02+a06);
  a13=(a34*a13);
  a35=(a35-a13);
  a13=(a35*a28);
  a02=(a02+a13);
  a13=(a20*a14);
  a06=(a20*a12);
  a13=(a13-a06);
  a06=(a20*a15);
  a13=(a13-a06);
  a06=(a20*a16);
  a13=(a13+a06);
  a06=(a20*a17);
  a13=(a13-a06);
  a06=(a20*a05);
  a13=(a13+a06);
  a06=(a13*a30);
  a02=(a02+a06);
  a25=(a02*a25);
  a32=(a32-a25);
  a25=(a02*a26);
  a33=(a33-a25);
  a25=casadi_sq(a33);
  a06=casadi_sq(a32);
  a25=(a25+a06);
  a06=(a02*a28);
  a35=(a35-a06);
  a06=casadi_sq(a35);
  a25=(a25+a06);
  a06=(a02*a30);
  a13=(a13-a06);
  a06=casadi_sq(a13);
  a25=(a25+a06);
  a25=sqrt(a25);
  a32=(a32/a25);
  a06=(a21*a32);
  a33=(a33/a25);
  a36=(a24*a33);
  a06=(a06-a36);
  a28=(a31*a28);
  a23=(a23-a28);
  a35=(a35/a25);
  a28=(a23*a35);
  a06=(a06+a28);
  a30=(a31*a30);
  a01=(a01-a30);
  a13=(a13/a25);
  a30=(a01*a13);
  a06=(a06+a30);
  a30=(a06*a33);
  a24=(a24+a30);
  a30=casadi_sq(a24);
  a32=(a06*a32);
  a21=(a21-a32);
  a21=casadi_sq(a21);
  a30=(a30+a21);
  a35=(a06*a35);
  a23=(a23-a35);
  a23=casadi_sq(a23);
  a30=(a30+a23);
  a13=(a06*a13);
  a01=(a01-a13);
  a01=casadi_sq(a01);
  a30=(a30+a01);
  a30=sqrt(a30);
  a24=(a24/a30);
  a24=(a24*a18);
  a24=(a24/a30);
  a22=(a22*a24);
  a19=(a19+a22);
  a33=(a33*a18);
  a06=(a06*a24);
  a33=(a33+a06);
  a33=(a33/a25);
  a34=(a34*a33);
  a19=(a19-a34);
  a26=(a26*a18);
  a31=(a31*a24);
  a26=(a26+a31);
  a02=(a02*a33);
  a26=(a26-a02);
  a26=(a26/a29);
  a27=(a27*a26);
  a19=(a19-a27);
  a19=(a19/a03);
  a03=(a00*a19);
  a04=(a04*a26);
  a03=(a03+a04);
  a12=(a12*a33);
  a03=(a03+a12);
  a12=(a20*a24);
  a03=(a03+a12);
  a12=sqrt(a03);
  if (res[0]!=0) res[0][13]=a12;
  a04=(a00*a19);
  a07=(a07*a26);
  a04=(a04+a07);
  a14=(a14*a33);
  a04=(a04+a14);
  a14=(a20*a24);
  a04=(a04-a14);
  a14=sqrt(a04);
  if (res[0]!=0) res[0][14]=a14;
  a07=(a00*a19);
  a08=(a08*a26);
  a07=(a07+a08);
  a15=(a15*a33);
  a07=(a07+a15);
  a15=(a20*a24);
  a07=(a07+a15);
  a15=sqrt(a07);
  if (res[0]!=0) res[0][15]=a15;
  a08=(a00*a19);
  a09=(a09*a26);
  a08=(a08+a09);
  a16=(a16*a33);
  a08=(a08+a16);
  a16=(a20*a24);
  a08=(a08-a16);
  a16=sqrt(a08);
  if (res[0]!=0) res[0][16]=a16;
  a09=(a00*a19);
  a10=(a10*a26);
  a09=(a09+a10);
  a17=(a17*a33);
  a09=(a09+a17);
  a17=(a20*a24);
  a09=(a09+a17);
  a17=sqrt(a09);
  if (res[0]!=0) res[0][17]=a17;
  a00=(a00*a19);
  a11=(a11*a26);
  a00=(a00+a11);
  a05=(a05*a33);
  a00=(a00+a05);
  a24=(a20*a24);
  a00=(a00-a24);
  a24=sqrt(a00);
  if (res[0]!=0) res[0][18]=a24;
  a05=arg[1]? arg[1][34] : 0;
  a33=(a12/a05);
  a11=arg[1]? arg[1][35] : 0;
  a26=(a20*a12);
  a26=(a11+a26);
  a19=arg[1]? arg[1][36] : 0;
  a10=arg[1]? arg[1][37] : 0;
  a10=casadi_sq(a10);
  a03=(a10+a03);
  a03=sqrt(a03);
  a27=(a19/a03);
  a26=(a26+a27);
  a33=(a33*a26);
  if (res[0]!=0) res[0][19]=a33;
  a33=(a14/a05);
  a26=(a20*a14);
  a26=(a11+a26);
  a04=(a10+a04);
  a04=sqrt(a04);
  a27=(a19/a04);
  a26=(a26+a27);
  a33=(a33*a26);
  if (res[0]!=0) res[0][20]=a33;
  a33=(a15/a05);
  a26=(a20*a15);
  a26=(a11+a26);
  a07=(a10+a07);
  a07=sqrt(a07);
  a27=(a19/a07);
  a26=(a26+a27);
  a33=(a33*a26);
  if (res[0]!=0) res[0][21]=a33;
  a33=(a16/a05);
  a26=(a20*a16);
  a26=(a11+a26);
  a08=(a10+a08);
  a08=sqrt(a08);
  a27=(a19/a08);
  a26=(a26+a27);
  a33=(a33*a26);
  if (res[0]!=0) res[0][22]=a33;
  a33=(a17/a05);
  a26=(a20*a17);
  a26=(a11+a26);
  a09=(a10+a09);
  a09=sqrt(a09);
  a27=(a19/a09);
  a26=(a26+a27);
  a33=(a33*a26);
  if (res[0]!=0) res[0][23]=a33;
  a33=(a24/a05);
  a26=(a20*a24);
  a26=(a11+a26);
  a10=(a10+a00);
  a10=sqrt(a10);
  a00=(a19/a10);
  a26=(a26+a00);
  a33=(a33*a26);
  if (res[0]!=0) res[0][24]=a33;
  a33=arg[1]? arg[1][33] : 0;
  a26=arg[1]? arg[1][31] : 0;
  a11=(a26*a11);
  a11=(a11/a05);
  a00=(a33+a11);
  a27=(a26*a20);
  a27=(a27*a12);
  a27=(a27/a05);
  a00=(a00+a27);
  a27=(a19*a26);
  a27=(a27/a05);
  a27=(a27/a03);
  a00=(a00+a27);
  a27=(a12*a00);
  if (res[0]!=0) res[0][25]=a27;
  a27=(a33+a11);
  a03=(a26*a20);
  a03=(a03*a14);
  a03=(a03/a05);
  a27=(a27+a03);
  a03=(a19*a26);
  a03=(a03/a05);
  a03=(a03/a04);
  a27=(a27+a03);
  a03=(a14*a27);
  if (res[0]!=0) res[0][26]=a03;
  a03=(a33+a11);
  a04=(a26*a20);
  a04=(a04*a15);
  a04=(a04/a05);
  a03=(a03+a04);
  a04=(a19*a26);
  a04=(a04/a05);
  a04=(a04/a07);
  a03=(a03+a04);
  a04=(a15*a03);
  if (res[0]!=0) res[0][27]=a04;
  a04=(a33+a11);
  a07=(a26*a20);
  a07=(a07*a16);
  a07=(a07/a05);
  a04=(a04+a07);
  a07=(a19*a26);
  a07=(a07/a05);
  a07=(a07/a08);
  a04=(a04+a07);
  a07=(a16*a04);
  if (res[0]!=0) res[0][28]=a07;
  a07=(a33+a11);
  a08=(a26*a20);
  a08=(a08*a17);
  a08=(a08/a05);
  a07=(a07+a08);
  a08=(a19*a26);
  a08=(a08/a05);
  a08=(a08/a09);
  a07=(a07+a08);
  a08=(a17*a07);
  if (res[0]!=0) res[0][29]=a08;
  a33=(a33+a11);
  a20=(a26*a20);
  a20=(a20*a24);
  a20=(a20/a05);
  a33=(a33+a20);
  a19=(a19*a26);
  a19=(a19/a05);
  a19=(a19/a10);
  a33=(a33+a19);
  a19=(a24*a33);
  if (res[0]!=0) res[0][30]=a19;
  a19=arg[1]? arg[1][38] : 0;
  a12=(a12/a19);
  a12=(a12*a00);
  if (res[1]!=0) res[1][0]=a12;
  a14=(a14/a19);
  a14=(a14*a27);
  if (res[1]!=0) res[1][1]=a14;
  a15=(a15/a19);
  a15=(a15*a03);
  if (res[1]!=0) res[1][2]=a15;
  a16=(a16/a19);
  a16=(a16*a04);
  if (res[1]!=0) res[1][3]=a16;
  a17=(a17/a19);
  a17=(a17*a07);
  if (res[1]!=0) res[1][4]=a17;
  a24=(a24/a19);
  a24=(a24*a33);
  if (res[1]!=0) res[1][5]=a24;
  return 0;
}

int hexa_x_full_kernel_hover_trim(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_hover_trim_unrolled(const casadi_real* z, const casadi_real* p, casadi_real* x, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = z;
  arg[1] = p;
  res[0] = x;
  res[1] = u;
  return casadi_f10(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_hover_trim_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_hover_trim_release(int mem) {
}

void hexa_x_full_kernel_hover_trim_incref(void) {
}

void hexa_x_full_kernel_hover_trim_decref(void) {
}

casadi_int hexa_x_full_kernel_hover_trim_n_in(void) { return 2;}

casadi_int hexa_x_full_kernel_hover_trim_n_out(void) { return 2;}

casadi_real hexa_x_full_kernel_hover_trim_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_hover_trim_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "p";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_hover_trim_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_hover_trim_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_hover_trim_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_x_full_kernel_hover_trim_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_hover_trim_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_thrust_to_command:(F[6],p[41])->(u[6]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[0]? arg[0][0] : 0;
  a01=0.;
  a00=casadi_fmax(a00,a01);
  a02=sqrt(a00);
  a03=arg[1]? arg[1][28] : 0;
  a04=sqrt(a03);
  a05=(a02/a04);
  a06=arg[1]? arg[1][38] : 0;
  a05=(a05/a06);
  a07=arg[1]? arg[1][33] : 0;
  a08=arg[1]? arg[1][31] : 0;
  a09=arg[1]? arg[1][35] : 0;
  a10=(a08*a09);
  a11=arg[1]? arg[1][34] : 0;
  a10=(a10/a11);
  a10=(a07+a10);
  a12=arg[1]? arg[1][29] : 0;
  a13=(a08*a12);
  a13=(a13*a02);
  a13=(a13/a04);
  a13=(a13/a11);
  a10=(a10+a13);
  a13=arg[1]? arg[1][36] : 0;
  a04=(a13*a08);
  a04=(a04/a11);
  a02=arg[1]? arg[1][37] : 0;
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
  a05=sqrt(a04);
  a10=sqrt(a03);
  a15=(a05/a10);
  a15=(a15/a06);
  a14=(a08*a09);
  a14=(a14/a11);
  a14=(a07+a14);
  a00=(a08*a12);
  a00=(a00*a05);
  a00=(a00/a10);
  a00=(a00/a11);
  a14=(a14+a00);
  a00=(a13*a08);
  a00=(a00/a11);
  a10=casadi_sq(a02);
  a04=(a04/a03);
  a10=(a10+a04);
  a10=sqrt(a10);
  a00=(a00/a10);
  a14=(a14+a00);
  a15=(a15*a14);
  if (res[0]!=0) res[0][3]=a15;
  a15=arg[0]? arg[0][4] : 0;
  a15=casadi_fmax(a15,a01);
  a14=sqrt(a15);
  a00=sqrt(a03);
  a10=(a14/a00);
  a10=(a10/a06);
  a04=(a08*a09);
  a04=(a04/a11);
  a04=(a07+a04);
  a05=(a08*a12);
  a05=(a05*a14);
  a05=(a05/a00);
  a05=(a05/a11);
  a04=(a04+a05);
  a05=(a13*a08);
  a05=(a05/a11);
  a00=casadi_sq(a02);
  a15=(a15/a03);
  a00=(a00+a15);
  a00=sqrt(a00);
  a05=(a05/a00);
  a04=(a04+a05);
  a10=(a10*a04);
  if (res[0]!=0) res[0][4]=a10;
  a10=arg[0]? arg[0][5] : 0;
  a10=casadi_fmax(a10,a01);
  a01=sqrt(a10);
  a04=sqrt(a03);
  a05=(a01/a04);
  a05=(a05/a06);
  a09=(a08*a09);
  a09=(a09/a11);
  a07=(a07+a09);
  a12=(a08*a12);
  a12=(a12*a01);
  a12=(a12/a04);
  a12=(a12/a11);
  a07=(a07+a12);
  a13=(a13*a08);
  a13=(a13/a11);
  a02=casadi_sq(a02);
  a10=(a10/a03);
  a02=(a02+a10);
  a02=sqrt(a02);
  a13=(a13/a02);
  a07=(a07+a13);
  a05=(a05*a07);
  if (res[0]!=0) res[0][5]=a05;
  return 0;
}

int hexa_x_full_kernel_thrust_to_command(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_thrust_to_command_unrolled(const casadi_real* F, const casadi_real* p, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = F;
  arg[1] = p;
  res[0] = u;
  return casadi_f11(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_thrust_to_command_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_thrust_to_command_release(int mem) {
}

void hexa_x_full_kernel_thrust_to_command_incref(void) {
}

void hexa_x_full_kernel_thrust_to_command_decref(void) {
}

casadi_int hexa_x_full_kernel_thrust_to_command_n_in(void) { return 2;}

casadi_int hexa_x_full_kernel_thrust_to_command_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_thrust_to_command_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_thrust_to_command_name_in(casadi_int i) {
  switch (i) {
    case 0: return "F";
    case 1: return "p";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_thrust_to_command_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_thrust_to_command_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_thrust_to_command_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int hexa_x_full_kernel_thrust_to_command_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_thrust_to_command_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_actuators:(omega[6],i[6],U[6],u[6],air[18],height[6],air_c[3],battery[0],p[41])->(force[18],drag[6],shaft[6],di_dt[6],dU_dt[6],body_force[3],battery_rate[0]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=0.;
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a00;
  a01=arg[8]? arg[8][28] : 0;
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
  a10=(a01*a09);
  if (res[0]!=0) res[0][11]=a10;
  if (res[0]!=0) res[0][12]=a00;
  if (res[0]!=0) res[0][13]=a00;
  a10=arg[0]? arg[0][4] : 0;
  a11=casadi_sq(a10);
  a12=(a01*a11);
  if (res[0]!=0) res[0][14]=a12;
  if (res[0]!=0) res[0][15]=a00;
  if (res[0]!=0) res[0][16]=a00;
  a12=arg[0]? arg[0][5] : 0;
  a13=casadi_sq(a12);
  a01=(a01*a13);
  if (res[0]!=0) res[0][17]=a01;
  a01=arg[8]? arg[8][29] : 0;
  a14=(a01*a03);
  if (res[1]!=0) res[1][0]=a14;
  a14=(a01*a05);
  if (res[1]!=0) res[1][1]=a14;
  a14=(a01*a07);
  if (res[1]!=0) res[1][2]=a14;
  a14=(a01*a09);
  if (res[1]!=0) res[1][3]=a14;
  a14=(a01*a11);
  if (res[1]!=0) res[1][4]=a14;
  a01=(a01*a13);
  if (res[1]!=0) res[1][5]=a01;
  a01=arg[1]? arg[1][0] : 0;
  a14=arg[8]? arg[8][34] : 0;
  a15=(a01*a14);
  a16=arg[8]? arg[8][35] : 0;
  a17=(a16*a02);
  a15=(a15-a17);
  a17=arg[8]? arg[8][36] : 0;
  a18=(a17*a02);
  a19=arg[8]? arg[8][37] : 0;
  a19=casadi_sq(a19);
  a03=(a19+a03);
  a03=sqrt(a03);
  a18=(a18/a03);
  a15=(a15-a18);
  if (res[2]!=0) res[2][0]=a15;
  a15=arg[1]? arg[1][1] : 0;
  a18=(a15*a14);
  a03=(a16*a04);
  a18=(a18-a03);
  a03=(a17*a04);
  a05=(a19+a05);
  a05=sqrt(a05);
  a03=(a03/a05);
  a18=(a18-a03);
  if (res[2]!=0) res[2][1]=a18;
  a18=arg[1]? arg[1][2] : 0;
  a03=(a18*a14);
  a05=(a16*a06);
  a03=(a03-a05);
  a05=(a17*a06);
  a07=(a19+a07);
  a07=sqrt(a07);
  a05=(a05/a07);
  a03=(a03-a05);
  if (res[2]!=0) res[2][2]=a03;
  a03=arg[1]? arg[1][3] : 0;
  a05=(a03*a14);
  a07=(a16*a08);
  a05=(a05-a07);
  a07=(a17*a08);
  a09=(a19+a09);
  a09=sqrt(a09);
  a07=(a07/a09);
  a05=(a05-a07);
  if (res[2]!=0) res[2][3]=a05;
  a05=arg[1]? arg[1][4] : 0;
  a07=(a05*a14);
  a09=(a16*a10);
  a07=(a07-a09);
  a09=(a17*a10);
  a11=(a19+a11);
  a11=sqrt(a11);
  a09=(a09/a11);
  a07=(a07-a09);
  if (res[2]!=0) res[2][4]=a07;
  a07=arg[1]? arg[1][5] : 0;
  a14=(a07*a14);
  a16=(a16*a12);
  a14=(a14-a16);
  a17=(a17*a12);
  a19=(a19+a13);
  a19=sqrt(a19);
  a17=(a17/a19);
  a14=(a14-a17);
  if (res[2]!=0) res[2][5]=a14;
  a14=arg[2]? arg[2][0] : 0;
  a17=arg[8]? arg[8][31] : 0;
  a01=(a17*a01);
  a01=(a14-a01);
  a19=arg[8]? arg[8][33] : 0;
  a02=(a19*a02);
  a01=(a01-a02);
  a02=arg[8]? arg[8][32] : 0;
  a01=(a01/a02);
  if (res[3]!=0) res[3][0]=a01;
  a01=arg[2]? arg[2][1] : 0;
  a15=(a17*a15);
  a15=(a01-a15);
  a04=(a19*a04);
  a15=(a15-a04);
  a15=(a15/a02);
  if (res[3]!=0) res[3][1]=a15;
  a15=arg[2]? arg[2][2] : 0;
  a18=(a17*a18);
  a18=(a15-a18);
  a06=(a19*a06);
  a18=(a18-a06);
  a18=(a18/a02);
  if (res[3]!=0) res[3][2]=a18;
  a18=arg[2]? arg[2][3] : 0;
  a03=(a17*a03);
  a03=(a18-a03);
  a08=(a19*a08);
  a03=(a03-a08);
  a03=(a03/a02);
  if (res[3]!=0) res[3][3]=a03;
  a03=arg[2]? arg[2][4] : 0;
  a05=(a17*a05);
  a05=(a03-a05);
  a10=(a19*a10);
  a05=(a05-a10);
  a05=(a05/a02);
  if (res[3]!=0) res[3][4]=a05;
  a05=arg[2]? arg[2][5] : 0;
  a17=(a17*a07);
  a17=(a05-a17);
  a19=(a19*a12);
  a17=(a17-a19);
  a17=(a17/a02);
  if (res[3]!=0) res[3][5]=a17;
  a17=arg[8]? arg[8][38] : 0;
  a02=arg[3]? arg[3][0] : 0;
  a02=(a17*a02);
  a02=(a02-a14);
  a14=arg[8]? arg[8][39] : 0;
  a02=(a02/a14);
  if (res[4]!=0) res[4][0]=a02;
  a02=arg[3]? arg[3][1] : 0;
  a02=(a17*a02);
  a02=(a02-a01);
  a02=(a02/a14);
  if (res[4]!=0) res[4][1]=a02;
  a02=arg[3]? arg[3][2] : 0;
  a02=(a17*a02);
  a02=(a02-a15);
  a02=(a02/a14);
  if (res[4]!=0) res[4][2]=a02;
  a02=arg[3]? arg[3][3] : 0;
  a02=(a17*a02);
  a02=(a02-a18);
  a02=(a02/a14);
  if (res[4]!=0) res[4][3]=a02;
  a02=arg[3]? arg[3][4] : 0;
  a02=(a17*a02);
  a02=(a02-a03);
  a02=(a02/a14);
  if (res[4]!=0) res[4][4]=a02;
  a02=arg[3]? arg[3][5] : 0;
  a17=(a17*a02);
  a17=(a17-a05);
  a17=(a17/a14);
  if (res[4]!=0) res[4][5]=a17;
  if (res[5]!=0) res[5][0]=a00;
  if (res[5]!=0) res[5][1]=a00;
  if (res[5]!=0) res[5][2]=a00;
  return 0;
}

int hexa_x_full_kernel_actuators(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_actuators_unrolled(const casadi_real* omega, const casadi_real* i, const casadi_real* U, const casadi_real* u, const casadi_real* air, const casadi_real* height, const casadi_real* air_c, const casadi_real* battery, const casadi_real* p, casadi_real* force, casadi_real* drag, casadi_real* shaft, casadi_real* di_dt, casadi_real* dU_dt, casadi_real* body_force, casadi_real* battery_rate, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int hexa_x_full_kernel_actuators_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_actuators_release(int mem) {
}

void hexa_x_full_kernel_actuators_incref(void) {
}

void hexa_x_full_kernel_actuators_decref(void) {
}

casadi_int hexa_x_full_kernel_actuators_n_in(void) { return 9;}

casadi_int hexa_x_full_kernel_actuators_n_out(void) { return 7;}

casadi_real hexa_x_full_kernel_actuators_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_actuators_name_in(casadi_int i) {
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

const char* hexa_x_full_kernel_actuators_name_out(casadi_int i) {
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

const casadi_int* hexa_x_full_kernel_actuators_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s10;
    case 5: return casadi_s1;
    case 6: return casadi_s2;
    case 7: return casadi_s11;
    case 8: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_actuators_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s2;
    case 6: return casadi_s11;
    default: return 0;
  }
}

int hexa_x_full_kernel_actuators_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_actuators_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_kernel_dynamics_setup:(i0[41])->(o0[33]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[0]? arg[0][25] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][27] : 0;
  a05=(a03*a04);
  a00=(a00+a05);
  if (res[0]!=0) res[0][0]=a00;
  a05=arg[0]? arg[0][1] : 0;
  a06=casadi_sq(a04);
  a07=arg[0]? arg[0][26] : 0;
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
  a04=arg[0]? arg[0][37] : 0;
  a04=casadi_sq(a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[0]? arg[0][3] : 0;
  a10=(a10+a08);
  a10=(a02*a10);
  a04=(a04-a10);
  if (res[0]!=0) res[0][7]=a04;
  a10=6.;
  a08=arg[0]? arg[0][30] : 0;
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
  a10=(a01-a10);
  if (res[0]!=0) res[0][12]=a10;
  a10=arg[0]? arg[0][11] : 0;
  a10=(a01-a10);
  if (res[0]!=0) res[0][13]=a10;
  a10=arg[0]? arg[0][12] : 0;
  a01=(a01-a10);
  if (res[0]!=0) res[0][14]=a01;
  a01=(a06*a05);
  a10=(a00*a09);
  a01=(a01-a10);
  if (res[0]!=0) res[0][15]=a01;
  a01=arg[0]? arg[0][13] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][16]=a01;
  a01=arg[0]? arg[0][14] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][17]=a01;
  a01=arg[0]? arg[0][15] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][18]=a01;
  a01=arg[0]? arg[0][16] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][19]=a01;
  a01=arg[0]? arg[0][17] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][20]=a01;
  a01=arg[0]? arg[0][18] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][21]=a01;
  a01=(a06*a09);
  a07=(a00*a03);
  a01=(a01-a07);
  if (res[0]!=0) res[0][22]=a01;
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
  if (res[0]!=0) res[0][23]=a01;
  a00=(a00*a06);
  a09=(a09*a04);
  a00=(a00-a09);
  if (res[0]!=0) res[0][24]=a00;
  a05=(a05*a04);
  a05=(a05-a07);
  if (res[0]!=0) res[0][25]=a05;
  a03=(a03*a04);
  a03=(a03-a12);
  if (res[0]!=0) res[0][26]=a03;
  a03=arg[0]? arg[0][40] : 0;
  a03=(a03*a02);
  if (res[0]!=0) res[0][27]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][28]=a01;
  a02=(1./a02);
  if (res[0]!=0) res[0][29]=a02;
  a08=(1./a08);
  if (res[0]!=0) res[0][30]=a08;
  a08=arg[0]? arg[0][32] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][31]=a08;
  a08=arg[0]? arg[0][39] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][32]=a08;
  return 0;
}

int hexa_x_full_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f13(arg, res, iw, w, mem);
}

int hexa_x_full_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void hexa_x_full_kernel_dynamics_setup_release(int mem) {
}

void hexa_x_full_kernel_dynamics_setup_incref(void) {
}

void hexa_x_full_kernel_dynamics_setup_decref(void) {
}

casadi_int hexa_x_full_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int hexa_x_full_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real hexa_x_full_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* hexa_x_full_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    default: return 0;
  }
}

int hexa_x_full_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


