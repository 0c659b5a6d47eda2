/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) hexa_x_full_paper_casadi_ ## ID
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
#define casadi_s8 CASADI_PREFIX(s8)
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
void hexa_x_full_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int hexa_x_full_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int hexa_x_full_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {31, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {41, 1, 1};
static const casadi_int casadi_s4[3] = {16, 1, 1};
static const casadi_int casadi_s5[3] = {21, 1, 1};
static const casadi_int casadi_s6[3] = {6, 1, 1};
static const casadi_int casadi_s7[3] = {33, 1, 1};
static const casadi_int casadi_s8[3] = {131, 1, 1};

/* hexa_x_full_paper_kernel_controller:(i0[31],i1,i2[4],i3[41],i4[16],i5,i6[21])->(o0[6],o1) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88;
  a00=5.0000000000000000e-01;
  a01=arg[4]? arg[4][15] : 0;
  a01=(a00<a01);
  a02=arg[3]? arg[3][0] : 0;
  a03=arg[3]? arg[3][40] : 0;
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
  a10=6.;
  a11=arg[4]? arg[4][14] : 0;
  a12=(a10*a11);
  a02=casadi_fmin(a02,a12);
  a13=arg[6]? arg[6][0] : 0;
  a10=(a10*a13);
  a14=arg[3]? arg[3][14] : 0;
  a15=arg[3]? arg[3][26] : 0;
  a14=(a14-a15);
  a16=arg[3]? arg[3][29] : 0;
  a17=arg[6]? arg[6][1] : 0;
  a18=(a16*a17);
  a19=(a14*a18);
  a20=arg[3]? arg[3][13] : 0;
  a20=(a20-a15);
  a21=(a20*a18);
  a19=(a19-a21);
  a21=arg[3]? arg[3][15] : 0;
  a21=(a21-a15);
  a22=(a21*a18);
  a19=(a19-a22);
  a22=arg[3]? arg[3][16] : 0;
  a22=(a22-a15);
  a23=(a22*a18);
  a19=(a19+a23);
  a23=arg[3]? arg[3][17] : 0;
  a23=(a23-a15);
  a24=(a23*a18);
  a19=(a19-a24);
  a24=arg[3]? arg[3][18] : 0;
  a24=(a24-a15);
  a15=(a24*a18);
  a19=(a19+a15);
  a15=(a20+a14);
  a15=(a15+a21);
  a15=(a15+a22);
  a15=(a15+a23);
  a15=(a15+a24);
  a25=(a15*a13);
  a26=(a19*a25);
  a27=arg[3]? arg[3][25] : 0;
  a28=arg[3]? arg[3][8] : 0;
  a28=(a27-a28);
  a29=(a28*a18);
  a30=arg[3]? arg[3][7] : 0;
  a30=(a27-a30);
  a31=(a30*a18);
  a29=(a29-a31);
  a31=arg[3]? arg[3][9] : 0;
  a31=(a27-a31);
  a32=(a31*a18);
  a29=(a29-a32);
  a32=arg[3]? arg[3][10] : 0;
  a32=(a27-a32);
  a33=(a32*a18);
  a29=(a29+a33);
  a33=arg[3]? arg[3][11] : 0;
  a33=(a27-a33);
  a34=(a33*a18);
  a29=(a29-a34);
  a34=arg[3]? arg[3][12] : 0;
  a27=(a27-a34);
  a34=(a27*a18);
  a29=(a29+a34);
  a34=(a30+a28);
  a34=(a34+a31);
  a34=(a34+a32);
  a34=(a34+a33);
  a34=(a34+a27);
  a35=(a34*a13);
  a36=(a29*a35);
  a26=(a26+a36);
  a36=(a26*a10);
  a37=(a26*a25);
  a19=(a19-a37);
  a37=casadi_sq(a20);
  a38=casadi_sq(a14);
  a37=(a37+a38);
  a38=casadi_sq(a21);
  a37=(a37+a38);
  a38=casadi_sq(a22);
  a37=(a37+a38);
  a38=casadi_sq(a23);
  a37=(a37+a38);
  a38=casadi_sq(a24);
  a37=(a37+a38);
  a38=(a15*a10);
  a39=(a37*a25);
  a38=(a38+a39);
  a39=(a30*a20);
  a40=(a28*a14);
  a39=(a39+a40);
  a40=(a31*a21);
  a39=(a39+a40);
  a40=(a32*a22);
  a39=(a39+a40);
  a40=(a33*a23);
  a39=(a39+a40);
  a40=(a27*a24);
  a39=(a39+a40);
  a40=(a39*a35);
  a38=(a38+a40);
  a40=(a38*a25);
  a37=(a37-a40);
  a40=arg[6]? arg[6][2] : 0;
  a37=(a37*a40);
  a41=(a19*a37);
  a42=(a38*a10);
  a15=(a15-a42);
  a15=(a15*a40);
  a42=(a36*a15);
  a41=(a41-a42);
  a42=(a26*a35);
  a29=(a29-a42);
  a42=(a38*a35);
  a39=(a39-a42);
  a39=(a39*a40);
  a42=(a29*a39);
  a41=(a41+a42);
  a42=3.;
  a43=casadi_sq(a18);
  a42=(a42*a43);
  a42=(a42+a43);
  a42=(a42+a43);
  a42=(a42+a43);
  a43=(a18*a14);
  a44=(a18*a20);
  a43=(a43-a44);
  a44=(a18*a21);
  a43=(a43-a44);
  a44=(a18*a22);
  a43=(a43+a44);
  a44=(a18*a23);
  a43=(a43-a44);
  a44=(a18*a24);
  a43=(a43+a44);
  a43=(a43*a40);
  a44=(a42*a43);
  a41=(a41+a44);
  a44=(a41*a15);
  a36=(a36+a44);
  a44=(a41*a37);
  a19=(a19-a44);
  a44=(a20*a30);
  a45=(a14*a28);
  a44=(a44+a45);
  a45=(a21*a31);
  a44=(a44+a45);
  a45=(a22*a32);
  a44=(a44+a45);
  a45=(a23*a33);
  a44=(a44+a45);
  a45=(a24*a27);
  a44=(a44+a45);
  a45=(a34*a10);
  a46=(a44*a25);
  a45=(a45+a46);
  a46=casadi_sq(a30);
  a47=casadi_sq(a28);
  a46=(a46+a47);
  a47=casadi_sq(a31);
  a46=(a46+a47);
  a47=casadi_sq(a32);
  a46=(a46+a47);
  a47=casadi_sq(a33);
  a46=(a46+a47);
  a47=casadi_sq(a27);
  a46=(a46+a47);
  a47=(a46*a35);
  a45=(a45+a47);
  a47=(a45*a25);
  a44=(a44-a47);
  a47=(a45*a10);
  a34=(a34-a47);
  a47=(a34*a15);
  a48=(a44*a37);
  a47=(a47+a48);
  a48=(a45*a35);
  a46=(a46-a48);
  a48=(a46*a39);
  a47=(a47+a48);
  a48=(a18*a28);
  a49=(a18*a30);
  a48=(a48-a49);
  a49=(a18*a31);
  a48=(a48-a49);
  a49=(a18*a32);
  a48=(a48+a49);
  a49=(a18*a33);
  a48=(a48-a49);
  a49=(a18*a27);
  a48=(a48+a49);
  a49=(a48*a43);
  a47=(a47+a49);
  a49=(a47*a37);
  a44=(a44-a49);
  a49=arg[6]? arg[6][3] : 0;
  a44=(a44*a49);
  a50=(a19*a44);
  a51=(a47*a15);
  a34=(a34-a51);
  a34=(a34*a49);
  a51=(a36*a34);
  a50=(a50-a51);
  a51=(a41*a39);
  a29=(a29-a51);
  a51=(a47*a39);
  a46=(a46-a51);
  a46=(a46*a49);
  a51=(a29*a46);
  a50=(a50+a51);
  a51=(a41*a43);
  a42=(a42-a51);
  a51=(a47*a43);
  a48=(a48-a51);
  a48=(a48*a49);
  a51=(a42*a48);
  a50=(a50+a51);
  a51=(a50*a34);
  a36=(a36+a51);
  a51=arg[6]? arg[6][4] : 0;
  a36=(a36*a51);
  a36=(a36*a51);
  a52=(a26*a36);
  a10=(a10+a52);
  a52=(a50*a36);
  a34=(a34+a52);
  a34=(a34*a49);
  a52=(a45*a34);
  a10=(a10-a52);
  a52=(a41*a36);
  a15=(a15+a52);
  a52=(a47*a34);
  a15=(a15-a52);
  a15=(a15*a40);
  a52=(a38*a15);
  a10=(a10-a52);
  a10=(a10*a13);
  a52=(a20*a15);
  a52=(a10+a52);
  a53=(a30*a34);
  a52=(a52+a53);
  a36=(a18*a36);
  a52=(a52+a36);
  a53=(a02*a52);
  a54=arg[4]? arg[4][6] : 0;
  a55=arg[4]? arg[4][5] : 0;
  a56=arg[2]? arg[2][1] : 0;
  a57=arg[0]? arg[0][9] : 0;
  a58=(a08*a57);
  a59=arg[0]? arg[0][6] : 0;
  a60=(a59*a06);
  a58=(a58+a60);
  a58=(2.*a58);
  a58=atan2(a58,a07);
  a56=(a56-a58);
  a55=(a55*a56);
  a56=arg[4]? arg[4][11] : 0;
  a58=(-a56);
  a55=casadi_fmax(a55,a58);
  a55=casadi_fmin(a55,a56);
  a07=arg[0]? arg[0][10] : 0;
  a55=(a55-a07);
  a54=(a54*a55);
  a25=(a25*a54);
  a55=arg[4]? arg[4][8] : 0;
  a07=arg[4]? arg[4][7] : 0;
  a60=arg[2]? arg[2][2] : 0;
  a61=(a59*a08);
  a62=(a06*a57);
  a61=(a61-a62);
  a61=(2.*a61);
  a62=-1.;
  a61=casadi_fmax(a61,a62);
  a61=casadi_fmin(a61,a03);
  a61=asin(a61);
  a60=(a60-a61);
  a07=(a07*a60);
  a07=casadi_fmax(a07,a58);
  a07=casadi_fmin(a07,a56);
  a56=arg[0]? arg[0][11] : 0;
  a07=(a07-a56);
  a55=(a55*a07);
  a35=(a35*a55);
  a25=(a25+a35);
  a35=(a50*a44);
  a19=(a19-a35);
  a19=(a19*a51);
  a19=(a19*a54);
  a35=(a50*a46);
  a29=(a29-a35);
  a29=(a29*a51);
  a29=(a29*a55);
  a19=(a19+a29);
  a19=(a19*a51);
  a29=(a26*a19);
  a25=(a25-a29);
  a44=(a44*a54);
  a46=(a46*a55);
  a44=(a44+a46);
  a46=(a50*a19);
  a44=(a44-a46);
  a44=(a44*a49);
  a46=(a45*a44);
  a25=(a25-a46);
  a37=(a37*a54);
  a39=(a39*a55);
  a37=(a37+a39);
  a39=(a41*a19);
  a37=(a37-a39);
  a39=(a47*a44);
  a37=(a37-a39);
  a37=(a37*a40);
  a39=(a38*a37);
  a25=(a25-a39);
  a25=(a25*a13);
  a39=(a20*a37);
  a39=(a25+a39);
  a55=(a30*a44);
  a39=(a39+a55);
  a19=(a18*a19);
  a39=(a39-a19);
  a55=9.9999999999999998e-13;
  a54=casadi_fmax(a52,a55);
  a46=(a39/a54);
  a29=(a14*a37);
  a29=(a25+a29);
  a35=(a28*a44);
  a29=(a29+a35);
  a29=(a29+a19);
  a35=(a14*a15);
  a35=(a10+a35);
  a07=(a28*a34);
  a35=(a35+a07);
  a35=(a35-a36);
  a07=casadi_fmax(a35,a55);
  a56=(a29/a07);
  a58=casadi_fmin(a46,a56);
  a60=(a21*a37);
  a60=(a25+a60);
  a61=(a31*a44);
  a60=(a60+a61);
  a60=(a60-a19);
  a61=(a21*a15);
  a61=(a10+a61);
  a62=(a31*a34);
  a61=(a61+a62);
  a61=(a61+a36);
  a62=casadi_fmax(a61,a55);
  a63=(a60/a62);
  a58=casadi_fmin(a58,a63);
  a64=(a22*a37);
  a64=(a25+a64);
  a65=(a32*a44);
  a64=(a64+a65);
  a64=(a64+a19);
  a65=(a22*a15);
  a65=(a10+a65);
  a66=(a32*a34);
  a65=(a65+a66);
  a65=(a65-a36);
  a66=casadi_fmax(a65,a55);
  a67=(a64/a66);
  a58=casadi_fmin(a58,a67);
  a68=(a23*a37);
  a68=(a25+a68);
  a69=(a33*a44);
  a68=(a68+a69);
  a68=(a68-a19);
  a69=(a23*a15);
  a69=(a10+a69);
  a70=(a33*a34);
  a69=(a69+a70);
  a69=(a69+a36);
  a70=casadi_fmax(a69,a55);
  a71=(a68/a70);
  a58=casadi_fmin(a58,a71);
  a37=(a24*a37);
  a25=(a25+a37);
  a44=(a27*a44);
  a25=(a25+a44);
  a25=(a25+a19);
  a15=(a24*a15);
  a10=(a10+a15);
  a34=(a27*a34);
  a10=(a10+a34);
  a10=(a10-a36);
  a36=casadi_fmax(a10,a55);
  a34=(a25/a36);
  a58=casadi_fmin(a58,a34);
  a46=(a46-a58);
  a15=arg[6]? arg[6][5] : 0;
  a54=(a54*a15);
  a46=(a46*a54);
  a46=casadi_fmax(a03,a46);
  a56=(a56-a58);
  a07=(a07*a15);
  a56=(a56*a07);
  a46=casadi_fmax(a46,a56);
  a63=(a63-a58);
  a62=(a62*a15);
  a63=(a63*a62);
  a46=casadi_fmax(a46,a63);
  a67=(a67-a58);
  a66=(a66*a15);
  a67=(a67*a66);
  a46=casadi_fmax(a46,a67);
  a71=(a71-a58);
  a70=(a70*a15);
  a71=(a71*a70);
  a46=casadi_fmax(a46,a71);
  a34=(a34-a58);
  a36=(a36*a15);
  a34=(a34*a36);
  a46=casadi_fmax(a46,a34);
  a46=(1./a46);
  a46=casadi_fabs(a46);
  a39=(a46*a39);
  a53=(a53+a39);
  a39=-1.0000000000000000e+30;
  a34=casadi_fabs(a52);
  a34=(a55<a34);
  a36=(a01<a52);
  a15=(!a36);
  a58=arg[6]? arg[6][6] : 0;
  a71=(a11*a58);
  a71=(a34?a71:0);
  a15=(a15?a71:0);
  a15=(a34?a15:0);
  a70=(!a34);
  a67=(a70?a39:0);
  a15=(a15+a67);
  a58=(a53*a58);
  a58=(a34?a58:0);
  a15=(a15-a58);
  a15=casadi_fmax(a39,a15);
  a67=casadi_fabs(a35);
  a67=(a55<a67);
  a66=(a01<a35);
  a63=(!a66);
  a62=arg[6]? arg[6][7] : 0;
  a56=(a11*a62);
  a56=(a67?a56:0);
  a63=(a63?a56:0);
  a63=(a67?a63:0);
  a07=(!a67);
  a54=(a07?a39:0);
  a63=(a63+a54);
  a54=(a02*a35);
  a29=(a46*a29);
  a54=(a54+a29);
  a62=(a54*a62);
  a62=(a67?a62:0);
  a63=(a63-a62);
  a15=casadi_fmax(a15,a63);
  a63=casadi_fabs(a61);
  a63=(a55<a63);
  a29=(a01<a61);
  a19=(!a29);
  a44=arg[6]? arg[6][8] : 0;
  a37=(a11*a44);
  a37=(a63?a37:0);
  a19=(a19?a37:0);
  a19=(a63?a19:0);
  a72=(!a63);
  a73=(a72?a39:0);
  a19=(a19+a73);
  a73=(a02*a61);
  a60=(a46*a60);
  a73=(a73+a60);
  a44=(a73*a44);
  a44=(a63?a44:0);
  a19=(a19-a44);
  a15=casadi_fmax(a15,a19);
  a19=casadi_fabs(a65);
  a19=(a55<a19);
  a60=(a01<a65);
  a74=(!a60);
  a75=arg[6]? arg[6][9] : 0;
  a76=(a11*a75);
  a76=(a19?a76:0);
  a74=(a74?a76:0);
  a74=(a19?a74:0);
  a77=(!a19);
  a78=(a77?a39:0);
  a74=(a74+a78);
  a78=(a02*a65);
  a64=(a46*a64);
  a78=(a78+a64);
  a75=(a78*a75);
  a75=(a19?a75:0);
  a74=(a74-a75);
  a15=casadi_fmax(a15,a74);
  a74=casadi_fabs(a69);
  a74=(a55<a74);
  a64=(a01<a69);
  a79=(!a64);
  a80=arg[6]? arg[6][10] : 0;
  a81=(a11*a80);
  a81=(a74?a81:0);
  a79=(a79?a81:0);
  a79=(a74?a79:0);
  a82=(!a74);
  a83=(a82?a39:0);
  a79=(a79+a83);
  a83=(a02*a69);
  a68=(a46*a68);
  a83=(a83+a68);
  a80=(a83*a80);
  a80=(a74?a80:0);
  a79=(a79-a80);
  a15=casadi_fmax(a15,a79);
  a79=casadi_fabs(a10);
  a79=(a55<a79);
  a68=(a01<a10);
  a84=(!a68);
  a85=arg[6]? arg[6][11] : 0;
  a86=(a11*a85);
  a86=(a79?a86:0);
  a84=(a84?a86:0);
  a84=(a79?a84:0);
  a87=(!a79);
  a88=(a87?a39:0);
  a84=(a84+a88);
  a88=(a02*a10);
  a46=(a46*a25);
  a88=(a88+a46);
  a85=(a88*a85);
  a85=(a79?a85:0);
  a84=(a84-a85);
  a15=casadi_fmax(a15,a84);
  a15=casadi_fmax(a01,a15);
  a84=1.0000000000000000e+30;
  a36=(a36?a71:0);
  a34=(a34?a36:0);
  a70=(a70?a84:0);
  a34=(a34+a70);
  a34=(a34-a58);
  a34=casadi_fmin(a84,a34);
  a66=(a66?a56:0);
  a67=(a67?a66:0);
  a07=(a07?a84:0);
  a67=(a67+a07);
  a67=(a67-a62);
  a34=casadi_fmin(a34,a67);
  a29=(a29?a37:0);
  a63=(a63?a29:0);
  a72=(a72?a84:0);
  a63=(a63+a72);
  a63=(a63-a44);
  a34=casadi_fmin(a34,a63);
  a60=(a60?a76:0);
  a19=(a19?a60:0);
  a77=(a77?a84:0);
  a19=(a19+a77);
  a19=(a19-a75);
  a34=casadi_fmin(a34,a19);
  a64=(a64?a81:0);
  a74=(a74?a64:0);
  a82=(a82?a84:0);
  a74=(a74+a82);
  a74=(a74-a80);
  a34=casadi_fmin(a34,a74);
  a68=(a68?a86:0);
  a79=(a79?a68:0);
  a87=(a87?a84:0);
  a79=(a79+a87);
  a79=(a79-a85);
  a34=casadi_fmin(a34,a79);
  a15=casadi_fmin(a15,a34);
  a52=(a15*a52);
  a53=(a53+a52);
  a52=arg[4]? arg[4][10] : 0;
  a34=arg[4]? arg[4][9] : 0;
  a79=arg[2]? arg[2][3] : 0;
  a06=(a06*a08);
  a59=(a59*a57);
  a06=(a06+a59);
  a06=(2.*a06);
  a57=casadi_sq(a57);
  a09=(a09+a57);
  a09=(2.*a09);
  a09=(a03-a09);
  a06=atan2(a06,a09);
  a79=(a79-a06);
  a06=6.2831853071795862e+00;
  a09=3.1415926535897931e+00;
  a09=(a79+a09);
  a09=(a09/a06);
  a09=floor(a09);
  a06=(a06*a09);
  a79=(a79-a06);
  a34=(a34*a79);
  a79=arg[4]? arg[4][12] : 0;
  a06=(-a79);
  a34=casadi_fmax(a34,a06);
  a34=casadi_fmin(a34,a79);
  a79=arg[0]? arg[0][12] : 0;
  a34=(a34-a79);
  a52=(a52*a34);
  a34=arg[4]? arg[4][13] : 0;
  a79=(-a34);
  a52=casadi_fmax(a52,a79);
  a52=casadi_fmin(a52,a34);
  a34=(a50*a48);
  a42=(a42-a34);
  a42=(a42*a51);
  a42=(a42*a51);
  a41=(a41*a42);
  a43=(a43-a41);
  a50=(a50*a42);
  a48=(a48-a50);
  a48=(a48*a49);
  a47=(a47*a48);
  a43=(a43-a47);
  a43=(a43*a40);
  a20=(a20*a43);
  a26=(a26*a42);
  a45=(a45*a48);
  a26=(a26+a45);
  a38=(a38*a43);
  a26=(a26+a38);
  a26=(a26*a13);
  a20=(a20-a26);
  a30=(a30*a48);
  a20=(a20+a30);
  a18=(a18*a42);
  a20=(a20-a18);
  a42=casadi_fabs(a20);
  a42=(a55<a42);
  a30=(a01<a20);
  a13=(!a30);
  a38=arg[6]? arg[6][12] : 0;
  a45=(a11*a38);
  a45=(a42?a45:0);
  a13=(a13?a45:0);
  a13=(a42?a13:0);
  a40=(!a42);
  a47=(a40?a39:0);
  a13=(a13+a47);
  a38=(a53*a38);
  a38=(a42?a38:0);
  a13=(a13-a38);
  a13=casadi_fmax(a39,a13);
  a14=(a14*a43);
  a14=(a14-a26);
  a28=(a28*a48);
  a14=(a14+a28);
  a14=(a14+a18);
  a28=casadi_fabs(a14);
  a28=(a55<a28);
  a47=(a01<a14);
  a49=(!a47);
  a50=arg[6]? arg[6][13] : 0;
  a41=(a11*a50);
  a41=(a28?a41:0);
  a49=(a49?a41:0);
  a49=(a28?a49:0);
  a51=(!a28);
  a34=(a51?a39:0);
  a49=(a49+a34);
  a35=(a15*a35);
  a54=(a54+a35);
  a50=(a54*a50);
  a50=(a28?a50:0);
  a49=(a49-a50);
  a13=casadi_fmax(a13,a49);
  a21=(a21*a43);
  a21=(a21-a26);
  a31=(a31*a48);
  a21=(a21+a31);
  a21=(a21-a18);
  a31=casadi_fabs(a21);
  a31=(a55<a31);
  a49=(a01<a21);
  a35=(!a49);
  a34=arg[6]? arg[6][14] : 0;
  a79=(a11*a34);
  a79=(a31?a79:0);
  a35=(a35?a79:0);
  a35=(a31?a35:0);
  a06=(!a31);
  a09=(a06?a39:0);
  a35=(a35+a09);
  a61=(a15*a61);
  a73=(a73+a61);
  a34=(a73*a34);
  a34=(a31?a34:0);
  a35=(a35-a34);
  a13=casadi_fmax(a13,a35);
  a22=(a22*a43);
  a22=(a22-a26);
  a32=(a32*a48);
  a22=(a22+a32);
  a22=(a22+a18);
  a32=casadi_fabs(a22);
  a32=(a55<a32);
  a35=(a01<a22);
  a61=(!a35);
  a09=arg[6]? arg[6][15] : 0;
  a57=(a11*a09);
  a57=(a32?a57:0);
  a61=(a61?a57:0);
  a61=(a32?a61:0);
  a59=(!a32);
  a08=(a59?a39:0);
  a61=(a61+a08);
  a65=(a15*a65);
  a78=(a78+a65);
  a09=(a78*a09);
  a09=(a32?a09:0);
  a61=(a61-a09);
  a13=casadi_fmax(a13,a61);
  a23=(a23*a43);
  a23=(a23-a26);
  a33=(a33*a48);
  a23=(a23+a33);
  a23=(a23-a18);
  a33=casadi_fabs(a23);
  a33=(a55<a33);
  a61=(a01<a23);
  a65=(!a61);
  a08=arg[6]? arg[6][16] : 0;
  a85=(a11*a08);
  a85=(a33?a85:0);
  a65=(a65?a85:0);
  a65=(a33?a65:0);
  a87=(!a33);
  a68=(a87?a39:0);
  a65=(a65+a68);
  a69=(a15*a69);
  a83=(a83+a69);
  a08=(a83*a08);
  a08=(a33?a08:0);
  a65=(a65-a08);
  a13=casadi_fmax(a13,a65);
  a24=(a24*a43);
  a24=(a24-a26);
  a27=(a27*a48);
  a24=(a24+a27);
  a24=(a24+a18);
  a18=casadi_fabs(a24);
  a55=(a55<a18);
  a18=(a01<a24);
  a27=(!a18);
  a48=arg[6]? arg[6][17] : 0;
  a26=(a11*a48);
  a26=(a55?a26:0);
  a27=(a27?a26:0);
  a27=(a55?a27:0);
  a43=(!a55);
  a39=(a43?a39:0);
  a27=(a27+a39);
  a15=(a15*a10);
  a88=(a88+a15);
  a48=(a88*a48);
  a48=(a55?a48:0);
  a27=(a27-a48);
  a13=casadi_fmax(a13,a27);
  a13=casadi_fmin(a13,a01);
  a52=casadi_fmax(a52,a13);
  a30=(a30?a45:0);
  a42=(a42?a30:0);
  a40=(a40?a84:0);
  a42=(a42+a40);
  a42=(a42-a38);
  a42=casadi_fmin(a84,a42);
  a47=(a47?a41:0);
  a28=(a28?a47:0);
  a51=(a51?a84:0);
  a28=(a28+a51);
  a28=(a28-a50);
  a42=casadi_fmin(a42,a28);
  a49=(a49?a79:0);
  a31=(a31?a49:0);
  a06=(a06?a84:0);
  a31=(a31+a06);
  a31=(a31-a34);
  a42=casadi_fmin(a42,a31);
  a35=(a35?a57:0);
  a32=(a32?a35:0);
  a59=(a59?a84:0);
  a32=(a32+a59);
  a32=(a32-a09);
  a42=casadi_fmin(a42,a32);
  a61=(a61?a85:0);
  a33=(a33?a61:0);
  a87=(a87?a84:0);
  a33=(a33+a87);
  a33=(a33-a08);
  a42=casadi_fmin(a42,a33);
  a18=(a18?a26:0);
  a55=(a55?a18:0);
  a43=(a43?a84:0);
  a55=(a55+a43);
  a55=(a55-a48);
  a42=casadi_fmin(a42,a55);
  a42=casadi_fmax(a42,a01);
  a52=casadi_fmin(a52,a42);
  a20=(a52*a20);
  a53=(a53+a20);
  a53=casadi_fmax(a53,a01);
  a53=casadi_fmin(a53,a11);
  a53=casadi_fmax(a53,a01);
  a20=sqrt(a53);
  a42=arg[6]? arg[6][18] : 0;
  a55=(a20*a42);
  a48=arg[6]? arg[6][19] : 0;
  a55=(a55*a48);
  a43=arg[3]? arg[3][33] : 0;
  a84=arg[3]? arg[3][31] : 0;
  a18=arg[3]? arg[3][35] : 0;
  a18=(a84*a18);
  a26=arg[6]? arg[6][20] : 0;
  a18=(a18*a26);
  a43=(a43+a18);
  a16=(a84*a16);
  a20=(a16*a20);
  a20=(a20*a42);
  a20=(a20*a26);
  a20=(a43+a20);
  a18=arg[3]? arg[3][36] : 0;
  a18=(a18*a84);
  a18=(a18*a26);
  a84=arg[3]? arg[3][37] : 0;
  a84=casadi_sq(a84);
  a53=(a53*a17);
  a53=(a84+a53);
  a53=sqrt(a53);
  a53=(a18/a53);
  a20=(a20+a53);
  a55=(a55*a20);
  a55=casadi_fmax(a55,a01);
  a55=casadi_fmin(a55,a03);
  if (res[0]!=0) res[0][0]=a55;
  a14=(a52*a14);
  a54=(a54+a14);
  a54=casadi_fmax(a54,a01);
  a54=casadi_fmin(a54,a11);
  a54=casadi_fmax(a54,a01);
  a14=sqrt(a54);
  a55=(a14*a42);
  a55=(a55*a48);
  a14=(a16*a14);
  a14=(a14*a42);
  a14=(a14*a26);
  a14=(a43+a14);
  a54=(a54*a17);
  a54=(a84+a54);
  a54=sqrt(a54);
  a54=(a18/a54);
  a14=(a14+a54);
  a55=(a55*a14);
  a55=casadi_fmax(a55,a01);
  a55=casadi_fmin(a55,a03);
  if (res[0]!=0) res[0][1]=a55;
  a21=(a52*a21);
  a73=(a73+a21);
  a73=casadi_fmax(a73,a01);
  a73=casadi_fmin(a73,a11);
  a73=casadi_fmax(a73,a01);
  a21=sqrt(a73);
  a55=(a21*a42);
  a55=(a55*a48);
  a21=(a16*a21);
  a21=(a21*a42);
  a21=(a21*a26);
  a21=(a43+a21);
  a73=(a73*a17);
  a73=(a84+a73);
  a73=sqrt(a73);
  a73=(a18/a73);
  a21=(a21+a73);
  a55=(a55*a21);
  a55=casadi_fmax(a55,a01);
  a55=casadi_fmin(a55,a03);
  if (res[0]!=0) res[0][2]=a55;
  a22=(a52*a22);
  a78=(a78+a22);
  a78=casadi_fmax(a78,a01);
  a78=casadi_fmin(a78,a11);
  a78=casadi_fmax(a78,a01);
  a22=sqrt(a78);
  a55=(a22*a42);
  a55=(a55*a48);
  a22=(a16*a22);
  a22=(a22*a42);
  a22=(a22*a26);
  a22=(a43+a22);
  a78=(a78*a17);
  a78=(a84+a78);
  a78=sqrt(a78);
  a78=(a18/a78);
  a22=(a22+a78);
  a55=(a55*a22);
  a55=casadi_fmax(a55,a01);
  a55=casadi_fmin(a55,a03);
  if (res[0]!=0) res[0][3]=a55;
  a23=(a52*a23);
  a83=(a83+a23);
  a83=casadi_fmax(a83,a01);
  a83=casadi_fmin(a83,a11);
  a83=casadi_fmax(a83,a01);
  a23=sqrt(a83);
  a55=(a23*a42);
  a55=(a55*a48);
  a23=(a16*a23);
  a23=(a23*a42);
  a23=(a23*a26);
  a23=(a43+a23);
  a83=(a83*a17);
  a83=(a84+a83);
  a83=sqrt(a83);
  a83=(a18/a83);
  a23=(a23+a83);
  a55=(a55*a23);
  a55=casadi_fmax(a55,a01);
  a55=casadi_fmin(a55,a03);
  if (res[0]!=0) res[0][4]=a55;
  a52=(a52*a24);
  a88=(a88+a52);
  a88=casadi_fmax(a88,a01);
  a88=casadi_fmin(a88,a11);
  a88=casadi_fmax(a88,a01);
  a11=sqrt(a88);
  a52=(a11*a42);
  a52=(a52*a48);
  a16=(a16*a11);
  a16=(a16*a42);
  a16=(a16*a26);
  a43=(a43+a16);
  a88=(a88*a17);
  a84=(a84+a88);
  a84=sqrt(a84);
  a18=(a18/a84);
  a43=(a43+a18);
  a52=(a52*a43);
  a52=casadi_fmax(a52,a01);
  a52=casadi_fmin(a52,a03);
  if (res[0]!=0) res[0][5]=a52;
  a12=(a12<=a00);
  a52=(a00<=a01);
  a12=(a12||a52);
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

int hexa_x_full_paper_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int hexa_x_full_paper_kernel_controller_checkout(void) {
  return 0;
}

void hexa_x_full_paper_kernel_controller_release(int mem) {
}

void hexa_x_full_paper_kernel_controller_incref(void) {
}

void hexa_x_full_paper_kernel_controller_decref(void) {
}

casadi_int hexa_x_full_paper_kernel_controller_n_in(void) { return 7;}

casadi_int hexa_x_full_paper_kernel_controller_n_out(void) { return 2;}

casadi_real hexa_x_full_paper_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_controller_name_in(casadi_int i) {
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

const char* hexa_x_full_paper_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* hexa_x_full_paper_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_x_full_paper_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_paper_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_paper_kernel_controller_reciprocals:(i0[41],i1[16])->(o0[21]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  a00=36.;
  a01=arg[0]? arg[0][13] : 0;
  a02=arg[0]? arg[0][26] : 0;
  a01=(a01-a02);
  a03=arg[0]? arg[0][14] : 0;
  a03=(a03-a02);
  a04=(a01+a03);
  a05=arg[0]? arg[0][15] : 0;
  a05=(a05-a02);
  a04=(a04+a05);
  a06=arg[0]? arg[0][16] : 0;
  a06=(a06-a02);
  a04=(a04+a06);
  a07=arg[0]? arg[0][17] : 0;
  a07=(a07-a02);
  a04=(a04+a07);
  a08=arg[0]? arg[0][18] : 0;
  a08=(a08-a02);
  a04=(a04+a08);
  a02=casadi_sq(a04);
  a00=(a00+a02);
  a02=arg[0]? arg[0][25] : 0;
  a09=arg[0]? arg[0][7] : 0;
  a09=(a02-a09);
  a10=arg[0]? arg[0][8] : 0;
  a10=(a02-a10);
  a11=(a09+a10);
  a12=arg[0]? arg[0][9] : 0;
  a12=(a02-a12);
  a11=(a11+a12);
  a13=arg[0]? arg[0][10] : 0;
  a13=(a02-a13);
  a11=(a11+a13);
  a14=arg[0]? arg[0][11] : 0;
  a14=(a02-a14);
  a11=(a11+a14);
  a15=arg[0]? arg[0][12] : 0;
  a02=(a02-a15);
  a11=(a11+a02);
  a15=casadi_sq(a11);
  a00=(a00+a15);
  a00=sqrt(a00);
  a15=(1./a00);
  if (res[0]!=0) res[0][0]=a15;
  a15=arg[0]? arg[0][28] : 0;
  a16=(1./a15);
  if (res[0]!=0) res[0][1]=a16;
  a16=6.;
  a16=(a16/a00);
  a17=(a04*a16);
  a18=casadi_sq(a01);
  a19=casadi_sq(a03);
  a18=(a18+a19);
  a19=casadi_sq(a05);
  a18=(a18+a19);
  a19=casadi_sq(a06);
  a18=(a18+a19);
  a19=casadi_sq(a07);
  a18=(a18+a19);
  a19=casadi_sq(a08);
  a18=(a18+a19);
  a19=(a04/a00);
  a20=(a18*a19);
  a17=(a17+a20);
  a20=(a09*a01);
  a21=(a10*a03);
  a20=(a20+a21);
  a21=(a12*a05);
  a20=(a20+a21);
  a21=(a13*a06);
  a20=(a20+a21);
  a21=(a14*a07);
  a20=(a20+a21);
  a21=(a02*a08);
  a20=(a20+a21);
  a21=(a11/a00);
  a22=(a20*a21);
  a17=(a17+a22);
  a22=(a17*a16);
  a04=(a04-a22);
  a22=casadi_sq(a04);
  a23=(a17*a19);
  a18=(a18-a23);
  a23=casadi_sq(a18);
  a22=(a22+a23);
  a23=(a17*a21);
  a20=(a20-a23);
  a23=casadi_sq(a20);
  a22=(a22+a23);
  a23=arg[0]? arg[0][29] : 0;
  a23=(a23/a15);
  a24=(a23*a03);
  a25=(a23*a01);
  a24=(a24-a25);
  a25=(a23*a05);
  a24=(a24-a25);
  a25=(a23*a06);
  a24=(a24+a25);
  a25=(a23*a07);
  a24=(a24-a25);
  a25=(a23*a08);
  a24=(a24+a25);
  a25=casadi_sq(a24);
  a22=(a22+a25);
  a22=sqrt(a22);
  a25=(1./a22);
  if (res[0]!=0) res[0][2]=a25;
  a25=(a11*a16);
  a26=(a01*a09);
  a27=(a03*a10);
  a26=(a26+a27);
  a27=(a05*a12);
  a26=(a26+a27);
  a27=(a06*a13);
  a26=(a26+a27);
  a27=(a07*a14);
  a26=(a26+a27);
  a27=(a08*a02);
  a26=(a26+a27);
  a27=(a26*a19);
  a25=(a25+a27);
  a27=casadi_sq(a09);
  a28=casadi_sq(a10);
  a27=(a27+a28);
  a28=casadi_sq(a12);
  a27=(a27+a28);
  a28=casadi_sq(a13);
  a27=(a27+a28);
  a28=casadi_sq(a14);
  a27=(a27+a28);
  a28=casadi_sq(a02);
  a27=(a27+a28);
  a28=(a27*a21);
  a25=(a25+a28);
  a28=(a25*a16);
  a11=(a11-a28);
  a04=(a04/a22);
  a28=(a11*a04);
  a29=(a25*a19);
  a26=(a26-a29);
  a18=(a18/a22);
  a29=(a26*a18);
  a28=(a28+a29);
  a29=(a25*a21);
  a27=(a27-a29);
  a20=(a20/a22);
  a29=(a27*a20);
  a28=(a28+a29);
  a29=(a23*a10);
  a30=(a23*a09);
  a29=(a29-a30);
  a30=(a23*a12);
  a29=(a29-a30);
  a30=(a23*a13);
  a29=(a29+a30);
  a30=(a23*a14);
  a29=(a29-a30);
  a30=(a23*a02);
  a29=(a29+a30);
  a24=(a24/a22);
  a30=(a29*a24);
  a28=(a28+a30);
  a30=(a28*a04);
  a11=(a11-a30);
  a30=casadi_sq(a11);
  a31=(a28*a18);
  a26=(a26-a31);
  a31=casadi_sq(a26);
  a30=(a30+a31);
  a31=(a28*a20);
  a27=(a27-a31);
  a31=casadi_sq(a27);
  a30=(a30+a31);
  a31=(a28*a24);
  a29=(a29-a31);
  a31=casadi_sq(a29);
  a30=(a30+a31);
  a30=sqrt(a30);
  a31=(1./a30);
  if (res[0]!=0) res[0][3]=a31;
  a31=(a03*a23);
  a32=(a01*a23);
  a31=(a31-a32);
  a32=(a05*a23);
  a31=(a31-a32);
  a32=(a06*a23);
  a31=(a31+a32);
  a32=(a07*a23);
  a31=(a31-a32);
  a32=(a08*a23);
  a31=(a31+a32);
  a32=(a31*a19);
  a33=(a10*a23);
  a34=(a09*a23);
  a33=(a33-a34);
  a34=(a12*a23);
  a33=(a33-a34);
  a34=(a13*a23);
  a33=(a33+a34);
  a34=(a14*a23);
  a33=(a33-a34);
  a34=(a02*a23);
  a33=(a33+a34);
  a34=(a33*a21);
  a32=(a32+a34);
  a34=(a32*a16);
  a19=(a32*a19);
  a31=(a31-a19);
  a19=(a31*a18);
  a35=(a34*a04);
  a19=(a19-a35);
  a21=(a32*a21);
  a33=(a33-a21);
  a21=(a33*a20);
  a19=(a19+a21);
  a21=3.;
  a35=casadi_sq(a23);
  a21=(a21*a35);
  a21=(a21+a35);
  a21=(a21+a35);
  a21=(a21+a35);
  a35=(a21*a24);
  a19=(a19+a35);
  a35=(a19*a04);
  a34=(a34+a35);
  a18=(a19*a18);
  a31=(a31-a18);
  a26=(a26/a30);
  a18=(a31*a26);
  a11=(a11/a30);
  a35=(a34*a11);
  a18=(a18-a35);
  a20=(a19*a20);
  a33=(a33-a20);
  a27=(a27/a30);
  a20=(a33*a27);
  a18=(a18+a20);
  a20=(a19*a24);
  a21=(a21-a20);
  a29=(a29/a30);
  a20=(a21*a29);
  a18=(a18+a20);
  a20=(a18*a11);
  a34=(a34+a20);
  a20=casadi_sq(a34);
  a26=(a18*a26);
  a31=(a31-a26);
  a31=casadi_sq(a31);
  a20=(a20+a31);
  a27=(a18*a27);
  a33=(a33-a27);
  a33=casadi_sq(a33);
  a20=(a20+a33);
  a33=(a18*a29);
  a21=(a21-a33);
  a33=casadi_sq(a21);
  a20=(a20+a33);
  a20=sqrt(a20);
  a33=(1./a20);
  if (res[0]!=0) res[0][4]=a33;
  a33=arg[1]? arg[1][14] : 0;
  a33=(1./a33);
  if (res[0]!=0) res[0][5]=a33;
  a34=(a34/a20);
  a34=(a34/a20);
  a33=(a32*a34);
  a16=(a16+a33);
  a33=(a18*a34);
  a11=(a11+a33);
  a11=(a11/a30);
  a33=(a25*a11);
  a16=(a16-a33);
  a33=(a19*a34);
  a04=(a04+a33);
  a33=(a28*a11);
  a04=(a04-a33);
  a04=(a04/a22);
  a33=(a17*a04);
  a16=(a16-a33);
  a16=(a16/a00);
  a33=(a01*a04);
  a33=(a16+a33);
  a27=(a09*a11);
  a33=(a33+a27);
  a34=(a23*a34);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][6]=a33;
  a33=(a03*a04);
  a33=(a16+a33);
  a27=(a10*a11);
  a33=(a33+a27);
  a33=(a33-a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][7]=a33;
  a33=(a05*a04);
  a33=(a16+a33);
  a27=(a12*a11);
  a33=(a33+a27);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][8]=a33;
  a33=(a06*a04);
  a33=(a16+a33);
  a27=(a13*a11);
  a33=(a33+a27);
  a33=(a33-a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][9]=a33;
  a33=(a07*a04);
  a33=(a16+a33);
  a27=(a14*a11);
  a33=(a33+a27);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][10]=a33;
  a04=(a08*a04);
  a16=(a16+a04);
  a11=(a02*a11);
  a16=(a16+a11);
  a16=(a16-a34);
  a16=(1./a16);
  if (res[0]!=0) res[0][11]=a16;
  a21=(a21/a20);
  a21=(a21/a20);
  a19=(a19*a21);
  a24=(a24-a19);
  a18=(a18*a21);
  a29=(a29-a18);
  a29=(a29/a30);
  a28=(a28*a29);
  a24=(a24-a28);
  a24=(a24/a22);
  a01=(a01*a24);
  a32=(a32*a21);
  a25=(a25*a29);
  a32=(a32+a25);
  a17=(a17*a24);
  a32=(a32+a17);
  a32=(a32/a00);
  a01=(a01-a32);
  a09=(a09*a29);
  a01=(a01+a09);
  a23=(a23*a21);
  a01=(a01-a23);
  a01=(1./a01);
  if (res[0]!=0) res[0][12]=a01;
  a03=(a03*a24);
  a03=(a03-a32);
  a10=(a10*a29);
  a03=(a03+a10);
  a03=(a03+a23);
  a03=(1./a03);
  if (res[0]!=0) res[0][13]=a03;
  a05=(a05*a24);
  a05=(a05-a32);
  a12=(a12*a29);
  a05=(a05+a12);
  a05=(a05-a23);
  a05=(1./a05);
  if (res[0]!=0) res[0][14]=a05;
  a06=(a06*a24);
  a06=(a06-a32);
  a13=(a13*a29);
  a06=(a06+a13);
  a06=(a06+a23);
  a06=(1./a06);
  if (res[0]!=0) res[0][15]=a06;
  a07=(a07*a24);
  a07=(a07-a32);
  a14=(a14*a29);
  a07=(a07+a14);
  a07=(a07-a23);
  a07=(1./a07);
  if (res[0]!=0) res[0][16]=a07;
  a08=(a08*a24);
  a08=(a08-a32);
  a02=(a02*a29);
  a08=(a08+a02);
  a08=(a08+a23);
  a08=(1./a08);
  if (res[0]!=0) res[0][17]=a08;
  a15=sqrt(a15);
  a15=(1./a15);
  if (res[0]!=0) res[0][18]=a15;
  a15=arg[0]? arg[0][38] : 0;
  a15=(1./a15);
  if (res[0]!=0) res[0][19]=a15;
  a15=arg[0]? arg[0][34] : 0;
  a15=(1./a15);
  if (res[0]!=0) res[0][20]=a15;
  return 0;
}

int hexa_x_full_paper_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void hexa_x_full_paper_kernel_controller_reciprocals_release(int mem) {
}

void hexa_x_full_paper_kernel_controller_reciprocals_incref(void) {
}

void hexa_x_full_paper_kernel_controller_reciprocals_decref(void) {
}

casadi_int hexa_x_full_paper_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int hexa_x_full_paper_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real hexa_x_full_paper_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int hexa_x_full_paper_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_paper_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_paper_kernel_ground:(x[31])->(x_ground[31]) */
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
  return 0;
}

int hexa_x_full_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_ground_checkout(void) {
  return 0;
}

void hexa_x_full_paper_kernel_ground_release(int mem) {
}

void hexa_x_full_paper_kernel_ground_incref(void) {
}

void hexa_x_full_paper_kernel_ground_decref(void) {
}

casadi_int hexa_x_full_paper_kernel_ground_n_in(void) { return 1;}

casadi_int hexa_x_full_paper_kernel_ground_n_out(void) { return 1;}

casadi_real hexa_x_full_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_x_full_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_paper_kernel_dynamics_setup:(i0[41])->(o0[33]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int hexa_x_full_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void hexa_x_full_paper_kernel_dynamics_setup_release(int mem) {
}

void hexa_x_full_paper_kernel_dynamics_setup_incref(void) {
}

void hexa_x_full_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int hexa_x_full_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int hexa_x_full_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real hexa_x_full_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int hexa_x_full_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_paper_kernel_controller_setup:(i0[41],i1[16],i2)->(o0[131]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][40] : 0;
  a00=(a00*a01);
  if (res[0]!=0) res[0][0]=a00;
  a00=5.0000000000000000e-01;
  a01=arg[1]? arg[1][15] : 0;
  a00=(a00<a01);
  if (res[0]!=0) res[0][1]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][2]=a00;
  a00=6.;
  a01=arg[1]? arg[1][14] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][3]=a02;
  a02=36.;
  a03=arg[0]? arg[0][13] : 0;
  a04=arg[0]? arg[0][26] : 0;
  a03=(a03-a04);
  a05=arg[0]? arg[0][14] : 0;
  a05=(a05-a04);
  a06=(a03+a05);
  a07=arg[0]? arg[0][15] : 0;
  a07=(a07-a04);
  a06=(a06+a07);
  a08=arg[0]? arg[0][16] : 0;
  a08=(a08-a04);
  a06=(a06+a08);
  a09=arg[0]? arg[0][17] : 0;
  a09=(a09-a04);
  a06=(a06+a09);
  a10=arg[0]? arg[0][18] : 0;
  a10=(a10-a04);
  a06=(a06+a10);
  a04=casadi_sq(a06);
  a02=(a02+a04);
  a04=arg[0]? arg[0][25] : 0;
  a11=arg[0]? arg[0][7] : 0;
  a11=(a04-a11);
  a12=arg[0]? arg[0][8] : 0;
  a12=(a04-a12);
  a13=(a11+a12);
  a14=arg[0]? arg[0][9] : 0;
  a14=(a04-a14);
  a13=(a13+a14);
  a15=arg[0]? arg[0][10] : 0;
  a15=(a04-a15);
  a13=(a13+a15);
  a16=arg[0]? arg[0][11] : 0;
  a16=(a04-a16);
  a13=(a13+a16);
  a17=arg[0]? arg[0][12] : 0;
  a04=(a04-a17);
  a13=(a13+a04);
  a17=casadi_sq(a13);
  a02=(a02+a17);
  a02=sqrt(a02);
  a00=(a00/a02);
  a17=arg[0]? arg[0][29] : 0;
  a18=arg[0]? arg[0][28] : 0;
  a19=(a17/a18);
  a20=(a05*a19);
  a21=(a03*a19);
  a20=(a20-a21);
  a21=(a07*a19);
  a20=(a20-a21);
  a21=(a08*a19);
  a20=(a20+a21);
  a21=(a09*a19);
  a20=(a20-a21);
  a21=(a10*a19);
  a20=(a20+a21);
  a21=(a06/a02);
  a22=(a20*a21);
  a23=(a12*a19);
  a24=(a11*a19);
  a23=(a23-a24);
  a24=(a14*a19);
  a23=(a23-a24);
  a24=(a15*a19);
  a23=(a23+a24);
  a24=(a16*a19);
  a23=(a23-a24);
  a24=(a04*a19);
  a23=(a23+a24);
  a24=(a13/a02);
  a25=(a23*a24);
  a22=(a22+a25);
  a25=(a22*a00);
  a26=(a22*a21);
  a20=(a20-a26);
  a26=casadi_sq(a03);
  a27=casadi_sq(a05);
  a26=(a26+a27);
  a27=casadi_sq(a07);
  a26=(a26+a27);
  a27=casadi_sq(a08);
  a26=(a26+a27);
  a27=casadi_sq(a09);
  a26=(a26+a27);
  a27=casadi_sq(a10);
  a26=(a26+a27);
  a27=(a06*a00);
  a28=(a26*a21);
  a27=(a27+a28);
  a28=(a11*a03);
  a29=(a12*a05);
  a28=(a28+a29);
  a29=(a14*a07);
  a28=(a28+a29);
  a29=(a15*a08);
  a28=(a28+a29);
  a29=(a16*a09);
  a28=(a28+a29);
  a29=(a04*a10);
  a28=(a28+a29);
  a29=(a28*a24);
  a27=(a27+a29);
  a29=(a27*a21);
  a26=(a26-a29);
  a29=(a27*a00);
  a06=(a06-a29);
  a29=casadi_sq(a06);
  a30=casadi_sq(a26);
  a29=(a29+a30);
  a30=(a27*a24);
  a28=(a28-a30);
  a30=casadi_sq(a28);
  a29=(a29+a30);
  a30=(a19*a05);
  a31=(a19*a03);
  a30=(a30-a31);
  a31=(a19*a07);
  a30=(a30-a31);
  a31=(a19*a08);
  a30=(a30+a31);
  a31=(a19*a09);
  a30=(a30-a31);
  a31=(a19*a10);
  a30=(a30+a31);
  a31=casadi_sq(a30);
  a29=(a29+a31);
  a29=sqrt(a29);
  a26=(a26/a29);
  a31=(a20*a26);
  a06=(a06/a29);
  a32=(a25*a06);
  a31=(a31-a32);
  a32=(a22*a24);
  a23=(a23-a32);
  a28=(a28/a29);
  a32=(a23*a28);
  a31=(a31+a32);
  a32=3.;
  a33=casadi_sq(a19);
  a32=(a32*a33);
  a32=(a32+a33);
  a32=(a32+a33);
  a32=(a32+a33);
  a30=(a30/a29);
  a33=(a32*a30);
  a31=(a31+a33);
  a33=(a31*a06);
  a25=(a25+a33);
  a33=(a31*a26);
  a20=(a20-a33);
  a33=(a03*a11);
  a34=(a05*a12);
  a33=(a33+a34);
  a34=(a07*a14);
  a33=(a33+a34);
  a34=(a08*a15);
  a33=(a33+a34);
  a34=(a09*a16);
  a33=(a33+a34);
  a34=(a10*a04);
  a33=(a33+a34);
  a34=(a13*a00);
  a35=(a33*a21);
  a34=(a34+a35);
  a35=casadi_sq(a11);
  a36=casadi_sq(a12);
  a35=(a35+a36);
  a36=casadi_sq(a14);
  a35=(a35+a36);
  a36=casadi_sq(a15);
  a35=(a35+a36);
  a36=casadi_sq(a16);
  a35=(a35+a36);
  a36=casadi_sq(a04);
  a35=(a35+a36);
  a36=(a35*a24);
  a34=(a34+a36);
  a36=(a34*a21);
  a33=(a33-a36);
  a36=(a34*a00);
  a13=(a13-a36);
  a36=(a13*a06);
  a37=(a33*a26);
  a36=(a36+a37);
  a37=(a34*a24);
  a35=(a35-a37);
  a37=(a35*a28);
  a36=(a36+a37);
  a37=(a19*a12);
  a38=(a19*a11);
  a37=(a37-a38);
  a38=(a19*a14);
  a37=(a37-a38);
  a38=(a19*a15);
  a37=(a37+a38);
  a38=(a19*a16);
  a37=(a37-a38);
  a38=(a19*a04);
  a37=(a37+a38);
  a38=(a37*a30);
  a36=(a36+a38);
  a38=(a36*a26);
  a33=(a33-a38);
  a38=(a36*a06);
  a13=(a13-a38);
  a38=casadi_sq(a13);
  a39=casadi_sq(a33);
  a38=(a38+a39);
  a39=(a36*a28);
  a35=(a35-a39);
  a39=casadi_sq(a35);
  a38=(a38+a39);
  a39=(a36*a30);
  a37=(a37-a39);
  a39=casadi_sq(a37);
  a38=(a38+a39);
  a38=sqrt(a38);
  a33=(a33/a38);
  a39=(a20*a33);
  a13=(a13/a38);
  a40=(a25*a13);
  a39=(a39-a40);
  a40=(a31*a28);
  a23=(a23-a40);
  a35=(a35/a38);
  a40=(a23*a35);
  a39=(a39+a40);
  a40=(a31*a30);
  a32=(a32-a40);
  a37=(a37/a38);
  a40=(a32*a37);
  a39=(a39+a40);
  a40=(a39*a13);
  a25=(a25+a40);
  a40=casadi_sq(a25);
  a41=(a39*a33);
  a20=(a20-a41);
  a41=casadi_sq(a20);
  a40=(a40+a41);
  a41=(a39*a35);
  a23=(a23-a41);
  a41=casadi_sq(a23);
  a40=(a40+a41);
  a41=(a39*a37);
  a32=(a32-a41);
  a41=casadi_sq(a32);
  a40=(a40+a41);
  a40=sqrt(a40);
  a25=(a25/a40);
  a25=(a25/a40);
  a41=(a22*a25);
  a00=(a00+a41);
  a41=(a39*a25);
  a13=(a13+a41);
  a13=(a13/a38);
  a41=(a34*a13);
  a00=(a00-a41);
  a41=(a31*a25);
  a06=(a06+a41);
  a41=(a36*a13);
  a06=(a06-a41);
  a06=(a06/a29);
  a41=(a27*a06);
  a00=(a00-a41);
  a00=(a00/a02);
  a41=(a03*a06);
  a41=(a00+a41);
  a42=(a11*a13);
  a41=(a41+a42);
  a25=(a19*a25);
  a41=(a41+a25);
  if (res[0]!=0) res[0][4]=a41;
  a42=arg[1]? arg[1][11] : 0;
  a42=(-a42);
  if (res[0]!=0) res[0][5]=a42;
  if (res[0]!=0) res[0][6]=a21;
  if (res[0]!=0) res[0][7]=a24;
  a20=(a20/a40);
  if (res[0]!=0) res[0][8]=a20;
  a23=(a23/a40);
  if (res[0]!=0) res[0][9]=a23;
  if (res[0]!=0) res[0][10]=a40;
  if (res[0]!=0) res[0][11]=a22;
  if (res[0]!=0) res[0][12]=a33;
  if (res[0]!=0) res[0][13]=a35;
  if (res[0]!=0) res[0][14]=a39;
  if (res[0]!=0) res[0][15]=a38;
  if (res[0]!=0) res[0][16]=a34;
  if (res[0]!=0) res[0][17]=a26;
  if (res[0]!=0) res[0][18]=a28;
  if (res[0]!=0) res[0][19]=a31;
  if (res[0]!=0) res[0][20]=a36;
  if (res[0]!=0) res[0][21]=a29;
  if (res[0]!=0) res[0][22]=a27;
  if (res[0]!=0) res[0][23]=a02;
  if (res[0]!=0) res[0][24]=a03;
  if (res[0]!=0) res[0][25]=a11;
  if (res[0]!=0) res[0][26]=a19;
  a28=9.9999999999999998e-13;
  a26=casadi_fmax(a41,a28);
  if (res[0]!=0) res[0][27]=a26;
  if (res[0]!=0) res[0][28]=a05;
  if (res[0]!=0) res[0][29]=a12;
  a35=(a05*a06);
  a35=(a00+a35);
  a33=(a12*a13);
  a35=(a35+a33);
  a35=(a35-a25);
  a33=casadi_fmax(a35,a28);
  if (res[0]!=0) res[0][30]=a33;
  if (res[0]!=0) res[0][31]=a07;
  if (res[0]!=0) res[0][32]=a14;
  a23=(a07*a06);
  a23=(a00+a23);
  a20=(a14*a13);
  a23=(a23+a20);
  a23=(a23+a25);
  a20=casadi_fmax(a23,a28);
  if (res[0]!=0) res[0][33]=a20;
  if (res[0]!=0) res[0][34]=a08;
  if (res[0]!=0) res[0][35]=a15;
  a24=(a08*a06);
  a24=(a00+a24);
  a21=(a15*a13);
  a24=(a24+a21);
  a24=(a24-a25);
  a21=casadi_fmax(a24,a28);
  if (res[0]!=0) res[0][36]=a21;
  if (res[0]!=0) res[0][37]=a09;
  if (res[0]!=0) res[0][38]=a16;
  a42=(a09*a06);
  a42=(a00+a42);
  a43=(a16*a13);
  a42=(a42+a43);
  a42=(a42+a25);
  a43=casadi_fmax(a42,a28);
  if (res[0]!=0) res[0][39]=a43;
  if (res[0]!=0) res[0][40]=a10;
  if (res[0]!=0) res[0][41]=a04;
  a06=(a10*a06);
  a00=(a00+a06);
  a13=(a04*a13);
  a00=(a00+a13);
  a00=(a00-a25);
  a25=casadi_fmax(a00,a28);
  if (res[0]!=0) res[0][42]=a25;
  a13=(a26/a01);
  if (res[0]!=0) res[0][43]=a13;
  a13=(a33/a01);
  if (res[0]!=0) res[0][44]=a13;
  a13=(a20/a01);
  if (res[0]!=0) res[0][45]=a13;
  a13=(a21/a01);
  if (res[0]!=0) res[0][46]=a13;
  a13=(a43/a01);
  if (res[0]!=0) res[0][47]=a13;
  a13=(a25/a01);
  if (res[0]!=0) res[0][48]=a13;
  a13=casadi_fabs(a41);
  a13=(a28<a13);
  if (res[0]!=0) res[0][49]=a13;
  a06=0.;
  a44=(a06<a41);
  a45=(!a44);
  a46=(a01/a41);
  a46=(a13?a46:0);
  a45=(a45?a46:0);
  a45=(a13?a45:0);
  a47=(!a13);
  a48=-1.0000000000000000e+30;
  a49=(a47?a48:0);
  a45=(a45+a49);
  if (res[0]!=0) res[0][50]=a45;
  if (res[0]!=0) res[0][51]=a35;
  a45=casadi_fabs(a35);
  a45=(a28<a45);
  if (res[0]!=0) res[0][52]=a45;
  a49=(a06<a35);
  a50=(!a49);
  a51=(a01/a35);
  a51=(a45?a51:0);
  a50=(a50?a51:0);
  a50=(a45?a50:0);
  a52=(!a45);
  a53=(a52?a48:0);
  a50=(a50+a53);
  if (res[0]!=0) res[0][53]=a50;
  if (res[0]!=0) res[0][54]=a23;
  a50=casadi_fabs(a23);
  a50=(a28<a50);
  if (res[0]!=0) res[0][55]=a50;
  a53=(a06<a23);
  a54=(!a53);
  a55=(a01/a23);
  a55=(a50?a55:0);
  a54=(a54?a55:0);
  a54=(a50?a54:0);
  a56=(!a50);
  a57=(a56?a48:0);
  a54=(a54+a57);
  if (res[0]!=0) res[0][56]=a54;
  if (res[0]!=0) res[0][57]=a24;
  a54=casadi_fabs(a24);
  a54=(a28<a54);
  if (res[0]!=0) res[0][58]=a54;
  a57=(a06<a24);
  a58=(!a57);
  a59=(a01/a24);
  a59=(a54?a59:0);
  a58=(a58?a59:0);
  a58=(a54?a58:0);
  a60=(!a54);
  a61=(a60?a48:0);
  a58=(a58+a61);
  if (res[0]!=0) res[0][59]=a58;
  if (res[0]!=0) res[0][60]=a42;
  a58=casadi_fabs(a42);
  a58=(a28<a58);
  if (res[0]!=0) res[0][61]=a58;
  a61=(a06<a42);
  a62=(!a61);
  a63=(a01/a42);
  a63=(a58?a63:0);
  a62=(a62?a63:0);
  a62=(a58?a62:0);
  a64=(!a58);
  a65=(a64?a48:0);
  a62=(a62+a65);
  if (res[0]!=0) res[0][62]=a62;
  if (res[0]!=0) res[0][63]=a00;
  a62=casadi_fabs(a00);
  a62=(a28<a62);
  if (res[0]!=0) res[0][64]=a62;
  a65=(a06<a00);
  a66=(!a65);
  a67=(a01/a00);
  a67=(a62?a67:0);
  a66=(a66?a67:0);
  a66=(a62?a66:0);
  a68=(!a62);
  a69=(a68?a48:0);
  a66=(a66+a69);
  if (res[0]!=0) res[0][65]=a66;
  a44=(a44?a46:0);
  a13=(a13?a44:0);
  a44=1.0000000000000000e+30;
  a47=(a47?a44:0);
  a13=(a13+a47);
  if (res[0]!=0) res[0][66]=a13;
  a49=(a49?a51:0);
  a45=(a45?a49:0);
  a52=(a52?a44:0);
  a45=(a45+a52);
  if (res[0]!=0) res[0][67]=a45;
  a53=(a53?a55:0);
  a50=(a50?a53:0);
  a56=(a56?a44:0);
  a50=(a50+a56);
  if (res[0]!=0) res[0][68]=a50;
  a57=(a57?a59:0);
  a54=(a54?a57:0);
  a60=(a60?a44:0);
  a54=(a54+a60);
  if (res[0]!=0) res[0][69]=a54;
  a61=(a61?a63:0);
  a58=(a58?a61:0);
  a64=(a64?a44:0);
  a58=(a58+a64);
  if (res[0]!=0) res[0][70]=a58;
  a65=(a65?a67:0);
  a62=(a62?a65:0);
  a68=(a68?a44:0);
  a62=(a62+a68);
  if (res[0]!=0) res[0][71]=a62;
  a62=arg[1]? arg[1][12] : 0;
  a62=(-a62);
  if (res[0]!=0) res[0][72]=a62;
  a62=arg[1]? arg[1][13] : 0;
  a62=(-a62);
  if (res[0]!=0) res[0][73]=a62;
  a32=(a32/a40);
  a32=(a32/a40);
  a31=(a31*a32);
  a30=(a30-a31);
  a39=(a39*a32);
  a37=(a37-a39);
  a37=(a37/a38);
  a36=(a36*a37);
  a30=(a30-a36);
  a30=(a30/a29);
  a03=(a03*a30);
  a22=(a22*a32);
  a34=(a34*a37);
  a22=(a22+a34);
  a27=(a27*a30);
  a22=(a22+a27);
  a22=(a22/a02);
  a03=(a03-a22);
  a11=(a11*a37);
  a03=(a03+a11);
  a19=(a19*a32);
  a03=(a03-a19);
  if (res[0]!=0) res[0][74]=a03;
  a32=casadi_fabs(a03);
  a32=(a28<a32);
  if (res[0]!=0) res[0][75]=a32;
  a11=(a06<a03);
  a27=(!a11);
  a34=(a01/a03);
  a34=(a32?a34:0);
  a27=(a27?a34:0);
  a27=(a32?a27:0);
  a36=(!a32);
  a39=(a36?a48:0);
  a27=(a27+a39);
  if (res[0]!=0) res[0][76]=a27;
  a05=(a05*a30);
  a05=(a05-a22);
  a12=(a12*a37);
  a05=(a05+a12);
  a05=(a05+a19);
  if (res[0]!=0) res[0][77]=a05;
  a12=casadi_fabs(a05);
  a12=(a28<a12);
  if (res[0]!=0) res[0][78]=a12;
  a27=(a06<a05);
  a39=(!a27);
  a31=(a01/a05);
  a31=(a12?a31:0);
  a39=(a39?a31:0);
  a39=(a12?a39:0);
  a62=(!a12);
  a68=(a62?a48:0);
  a39=(a39+a68);
  if (res[0]!=0) res[0][79]=a39;
  a07=(a07*a30);
  a07=(a07-a22);
  a14=(a14*a37);
  a07=(a07+a14);
  a07=(a07-a19);
  if (res[0]!=0) res[0][80]=a07;
  a14=casadi_fabs(a07);
  a14=(a28<a14);
  if (res[0]!=0) res[0][81]=a14;
  a39=(a06<a07);
  a68=(!a39);
  a65=(a01/a07);
  a65=(a14?a65:0);
  a68=(a68?a65:0);
  a68=(a14?a68:0);
  a67=(!a14);
  a58=(a67?a48:0);
  a68=(a68+a58);
  if (res[0]!=0) res[0][82]=a68;
  a08=(a08*a30);
  a08=(a08-a22);
  a15=(a15*a37);
  a08=(a08+a15);
  a08=(a08+a19);
  if (res[0]!=0) res[0][83]=a08;
  a15=casadi_fabs(a08);
  a15=(a28<a15);
  if (res[0]!=0) res[0][84]=a15;
  a68=(a06<a08);
  a58=(!a68);
  a64=(a01/a08);
  a64=(a15?a64:0);
  a58=(a58?a64:0);
  a58=(a15?a58:0);
  a61=(!a15);
  a63=(a61?a48:0);
  a58=(a58+a63);
  if (res[0]!=0) res[0][85]=a58;
  a09=(a09*a30);
  a09=(a09-a22);
  a16=(a16*a37);
  a09=(a09+a16);
  a09=(a09-a19);
  if (res[0]!=0) res[0][86]=a09;
  a16=casadi_fabs(a09);
  a16=(a28<a16);
  if (res[0]!=0) res[0][87]=a16;
  a58=(a06<a09);
  a63=(!a58);
  a54=(a01/a09);
  a54=(a16?a54:0);
  a63=(a63?a54:0);
  a63=(a16?a63:0);
  a60=(!a16);
  a57=(a60?a48:0);
  a63=(a63+a57);
  if (res[0]!=0) res[0][88]=a63;
  a10=(a10*a30);
  a10=(a10-a22);
  a04=(a04*a37);
  a10=(a10+a04);
  a10=(a10+a19);
  if (res[0]!=0) res[0][89]=a10;
  a19=casadi_fabs(a10);
  a28=(a28<a19);
  if (res[0]!=0) res[0][90]=a28;
  a06=(a06<a10);
  a19=(!a06);
  a01=(a01/a10);
  a01=(a28?a01:0);
  a19=(a19?a01:0);
  a19=(a28?a19:0);
  a04=(!a28);
  a48=(a04?a48:0);
  a19=(a19+a48);
  if (res[0]!=0) res[0][91]=a19;
  a11=(a11?a34:0);
  a32=(a32?a11:0);
  a36=(a36?a44:0);
  a32=(a32+a36);
  if (res[0]!=0) res[0][92]=a32;
  a27=(a27?a31:0);
  a12=(a12?a27:0);
  a62=(a62?a44:0);
  a12=(a12+a62);
  if (res[0]!=0) res[0][93]=a12;
  a39=(a39?a65:0);
  a14=(a14?a39:0);
  a67=(a67?a44:0);
  a14=(a14+a67);
  if (res[0]!=0) res[0][94]=a14;
  a68=(a68?a64:0);
  a15=(a15?a68:0);
  a61=(a61?a44:0);
  a15=(a15+a61);
  if (res[0]!=0) res[0][95]=a15;
  a58=(a58?a54:0);
  a16=(a16?a58:0);
  a60=(a60?a44:0);
  a16=(a16+a60);
  if (res[0]!=0) res[0][96]=a16;
  a06=(a06?a01:0);
  a28=(a28?a06:0);
  a04=(a04?a44:0);
  a28=(a28+a04);
  if (res[0]!=0) res[0][97]=a28;
  a28=sqrt(a18);
  if (res[0]!=0) res[0][98]=a28;
  a04=arg[0]? arg[0][31] : 0;
  a17=(a04*a17);
  if (res[0]!=0) res[0][99]=a17;
  a17=arg[0]? arg[0][33] : 0;
  a44=arg[0]? arg[0][35] : 0;
  a44=(a04*a44);
  a06=arg[0]? arg[0][34] : 0;
  a44=(a44/a06);
  a17=(a17+a44);
  if (res[0]!=0) res[0][100]=a17;
  a17=arg[0]? arg[0][37] : 0;
  a17=casadi_sq(a17);
  if (res[0]!=0) res[0][101]=a17;
  a17=arg[0]? arg[0][36] : 0;
  a17=(a17*a04);
  a17=(a17/a06);
  if (res[0]!=0) res[0][102]=a17;
  a17=arg[1]? arg[1][3] : 0;
  a17=(-a17);
  if (res[0]!=0) res[0][103]=a17;
  a40=(1./a40);
  if (res[0]!=0) res[0][104]=a40;
  a38=(1./a38);
  if (res[0]!=0) res[0][105]=a38;
  a29=(1./a29);
  if (res[0]!=0) res[0][106]=a29;
  a02=(1./a02);
  if (res[0]!=0) res[0][107]=a02;
  a26=(1./a26);
  if (res[0]!=0) res[0][108]=a26;
  a33=(1./a33);
  if (res[0]!=0) res[0][109]=a33;
  a20=(1./a20);
  if (res[0]!=0) res[0][110]=a20;
  a21=(1./a21);
  if (res[0]!=0) res[0][111]=a21;
  a43=(1./a43);
  if (res[0]!=0) res[0][112]=a43;
  a25=(1./a25);
  if (res[0]!=0) res[0][113]=a25;
  a41=(1./a41);
  if (res[0]!=0) res[0][114]=a41;
  a35=(1./a35);
  if (res[0]!=0) res[0][115]=a35;
  a23=(1./a23);
  if (res[0]!=0) res[0][116]=a23;
  a24=(1./a24);
  if (res[0]!=0) res[0][117]=a24;
  a42=(1./a42);
  if (res[0]!=0) res[0][118]=a42;
  a00=(1./a00);
  if (res[0]!=0) res[0][119]=a00;
  a00=1.5915494309189535e-01;
  if (res[0]!=0) res[0][120]=a00;
  a03=(1./a03);
  if (res[0]!=0) res[0][121]=a03;
  a05=(1./a05);
  if (res[0]!=0) res[0][122]=a05;
  a07=(1./a07);
  if (res[0]!=0) res[0][123]=a07;
  a08=(1./a08);
  if (res[0]!=0) res[0][124]=a08;
  a09=(1./a09);
  if (res[0]!=0) res[0][125]=a09;
  a10=(1./a10);
  if (res[0]!=0) res[0][126]=a10;
  a28=(1./a28);
  if (res[0]!=0) res[0][127]=a28;
  a28=arg[0]? arg[0][38] : 0;
  a28=(1./a28);
  if (res[0]!=0) res[0][128]=a28;
  a06=(1./a06);
  if (res[0]!=0) res[0][129]=a06;
  a18=(1./a18);
  if (res[0]!=0) res[0][130]=a18;
  return 0;
}

int hexa_x_full_paper_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_x_full_paper_kernel_controller_setup_checkout(void) {
  return 0;
}

void hexa_x_full_paper_kernel_controller_setup_release(int mem) {
}

void hexa_x_full_paper_kernel_controller_setup_incref(void) {
}

void hexa_x_full_paper_kernel_controller_setup_decref(void) {
}

casadi_int hexa_x_full_paper_kernel_controller_setup_n_in(void) { return 3;}

casadi_int hexa_x_full_paper_kernel_controller_setup_n_out(void) { return 1;}

casadi_real hexa_x_full_paper_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* hexa_x_full_paper_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_paper_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int hexa_x_full_paper_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_paper_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


