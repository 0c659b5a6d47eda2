/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) iris_gazebo_paper_geometric_casadi_ ## ID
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

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_sq(casadi_real x) { return x*x;}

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
void iris_gazebo_paper_geometric_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int iris_gazebo_paper_geometric_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int iris_gazebo_paper_geometric_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {17, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {36, 1, 1};
static const casadi_int casadi_s4[3] = {13, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {15, 1, 1};
static const casadi_int casadi_s7[3] = {4, 1, 1};
static const casadi_int casadi_s8[3] = {92, 1, 1};

/* iris_gazebo_paper_geometric_kernel_controller:(i0[17],i1[3],i2[14],i3[36],i4[13],i5,i6[15])->(o0[4],o1[3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81;
  a00=arg[3]? arg[3][0] : 0;
  a01=arg[2]? arg[2][6] : 0;
  a01=(a00*a01);
  a02=arg[4]? arg[4][0] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[2]? arg[2][0] : 0;
  a03=(a03-a04);
  a04=(a02*a03);
  a05=arg[4]? arg[4][1] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[2]? arg[2][3] : 0;
  a06=(a06-a07);
  a06=(a05*a06);
  a04=(a04+a06);
  a06=arg[4]? arg[4][2] : 0;
  a07=arg[1]? arg[1][0] : 0;
  a08=(a06*a07);
  a04=(a04+a08);
  a01=(a01-a04);
  a04=1.;
  a08=arg[3]? arg[3][30] : 0;
  a09=(a00*a08);
  a10=arg[0]? arg[0][2] : 0;
  a11=arg[2]? arg[2][2] : 0;
  a10=(a10-a11);
  a11=(a02*a10);
  a12=arg[0]? arg[0][5] : 0;
  a13=arg[2]? arg[2][5] : 0;
  a12=(a12-a13);
  a12=(a05*a12);
  a11=(a11+a12);
  a12=arg[1]? arg[1][2] : 0;
  a13=(a06*a12);
  a11=(a11+a13);
  a09=(a09-a11);
  a11=arg[2]? arg[2][8] : 0;
  a11=(a00*a11);
  a09=(a09+a11);
  a11=1.0000000000000001e-01;
  a11=(a11*a00);
  a11=(a11*a08);
  a09=casadi_fmax(a09,a11);
  a11=arg[4]? arg[4][10] : 0;
  a11=tan(a11);
  a11=(a09*a11);
  a08=casadi_sq(a01);
  a13=arg[2]? arg[2][7] : 0;
  a13=(a00*a13);
  a14=arg[0]? arg[0][1] : 0;
  a15=arg[2]? arg[2][1] : 0;
  a14=(a14-a15);
  a02=(a02*a14);
  a15=arg[0]? arg[0][4] : 0;
  a16=arg[2]? arg[2][4] : 0;
  a15=(a15-a16);
  a05=(a05*a15);
  a02=(a02+a05);
  a05=arg[1]? arg[1][1] : 0;
  a06=(a06*a05);
  a02=(a02+a06);
  a13=(a13-a02);
  a02=casadi_sq(a13);
  a08=(a08+a02);
  a02=9.9999999999999998e-13;
  a08=(a08+a02);
  a08=sqrt(a08);
  a11=(a11/a08);
  a11=casadi_fmin(a04,a11);
  a01=(a01*a11);
  a08=arg[0]? arg[0][7] : 0;
  a06=arg[0]? arg[0][9] : 0;
  a15=(a08*a06);
  a16=arg[0]? arg[0][6] : 0;
  a17=arg[0]? arg[0][8] : 0;
  a18=(a16*a17);
  a19=(a15+a18);
  a19=(2.*a19);
  a20=(a01*a19);
  a13=(a13*a11);
  a11=(a17*a06);
  a21=(a16*a08);
  a22=(a11-a21);
  a22=(2.*a22);
  a23=(a13*a22);
  a20=(a20+a23);
  a23=casadi_sq(a08);
  a24=casadi_sq(a17);
  a25=(a23+a24);
  a25=(2.*a25);
  a25=(a04-a25);
  a26=(a09*a25);
  a20=(a20+a26);
  a26=0.;
  a20=casadi_fmax(a20,a26);
  a27=4.;
  a28=arg[4]? arg[4][12] : 0;
  a27=(a27*a28);
  a20=casadi_fmin(a20,a27);
  a27=arg[3]? arg[3][11] : 0;
  a29=casadi_sq(a27);
  a29=(a04+a29);
  a30=arg[3]? arg[3][7] : 0;
  a31=casadi_sq(a30);
  a29=(a29+a31);
  a31=arg[3]? arg[3][23] : 0;
  a32=arg[3]? arg[3][22] : 0;
  a31=(a31/a32);
  a32=casadi_sq(a31);
  a29=(a29+a32);
  a29=sqrt(a29);
  a29=(1./a29);
  a32=arg[3]? arg[3][14] : 0;
  a33=arg[6]? arg[6][0] : 0;
  a27=(a27*a33);
  a34=(a32*a27);
  a34=(a29+a34);
  a35=arg[3]? arg[3][10] : 0;
  a30=(a30*a33);
  a36=(a35*a30);
  a34=(a34+a36);
  a36=(a31*a33);
  a37=(a31*a36);
  a34=(a34-a37);
  a38=(a34*a33);
  a38=(a04-a38);
  a39=arg[3]? arg[3][12] : 0;
  a40=(a39*a27);
  a40=(a29+a40);
  a41=arg[3]? arg[3][8] : 0;
  a42=(a41*a30);
  a40=(a40+a42);
  a40=(a40+a37);
  a42=(a40*a33);
  a42=(a04-a42);
  a43=arg[6]? arg[6][1] : 0;
  a42=(a42*a43);
  a44=(a38*a42);
  a45=(a34*a27);
  a32=(a32-a45);
  a45=(a40*a27);
  a39=(a39-a45);
  a39=(a39*a43);
  a45=(a32*a39);
  a44=(a44+a45);
  a45=(a34*a30);
  a45=(a45-a35);
  a35=(a40*a30);
  a35=(a35-a41);
  a35=(a35*a43);
  a41=(a45*a35);
  a44=(a44+a41);
  a41=(a34*a36);
  a41=(a31+a41);
  a46=(a40*a36);
  a46=(a46-a31);
  a46=(a46*a43);
  a47=(a41*a46);
  a44=(a44+a47);
  a47=(a44*a42);
  a38=(a38-a47);
  a47=arg[3]? arg[3][13] : 0;
  a48=(a47*a27);
  a48=(a29+a48);
  a49=arg[3]? arg[3][9] : 0;
  a50=(a49*a30);
  a48=(a48+a50);
  a48=(a48-a37);
  a37=(a48*a33);
  a37=(a04-a37);
  a50=(a37*a42);
  a51=(a48*a27);
  a47=(a47-a51);
  a51=(a47*a39);
  a50=(a50+a51);
  a51=(a48*a30);
  a51=(a51-a49);
  a49=(a51*a35);
  a50=(a50+a49);
  a49=(a48*a36);
  a31=(a31+a49);
  a49=(a31*a46);
  a50=(a50+a49);
  a49=(a50*a42);
  a37=(a37-a49);
  a49=arg[6]? arg[6][2] : 0;
  a37=(a37*a49);
  a52=(a38*a37);
  a53=(a44*a39);
  a32=(a32-a53);
  a53=(a50*a39);
  a47=(a47-a53);
  a47=(a47*a49);
  a53=(a32*a47);
  a52=(a52+a53);
  a53=(a44*a35);
  a45=(a45-a53);
  a53=(a50*a35);
  a51=(a51-a53);
  a51=(a51*a49);
  a53=(a45*a51);
  a52=(a52+a53);
  a53=(a44*a46);
  a41=(a41-a53);
  a53=(a50*a46);
  a31=(a31-a53);
  a31=(a31*a49);
  a53=(a41*a31);
  a52=(a52+a53);
  a53=(a52*a37);
  a38=(a38-a53);
  a53=arg[6]? arg[6][3] : 0;
  a38=(a38*a53);
  a38=(a38*a53);
  a54=(a34*a38);
  a29=(a29-a54);
  a54=(a52*a38);
  a37=(a37-a54);
  a37=(a37*a49);
  a54=(a48*a37);
  a29=(a29-a54);
  a54=(a44*a38);
  a42=(a42-a54);
  a54=(a50*a37);
  a42=(a42-a54);
  a42=(a42*a43);
  a54=(a40*a42);
  a29=(a29-a54);
  a29=(a29*a33);
  a54=(a20*a29);
  a55=arg[0]? arg[0][11] : 0;
  a56=arg[3]? arg[3][5] : 0;
  a57=arg[3]? arg[3][21] : 0;
  a58=arg[3]? arg[3][19] : 0;
  a59=(a57*a58);
  a59=(a00*a59);
  a59=(a56+a59);
  a60=arg[0]? arg[0][10] : 0;
  a59=(a59*a60);
  a61=arg[3]? arg[3][6] : 0;
  a62=arg[3]? arg[3][20] : 0;
  a63=(a57*a62);
  a63=(a00*a63);
  a63=(a61+a63);
  a63=(a63*a55);
  a59=(a59+a63);
  a63=arg[3]? arg[3][3] : 0;
  a64=casadi_sq(a58);
  a65=casadi_sq(a62);
  a66=(a64+a65);
  a67=(a00*a66);
  a63=(a63-a67);
  a67=arg[0]? arg[0][12] : 0;
  a63=(a63*a67);
  a59=(a59+a63);
  a63=(a55*a59);
  a68=arg[3]? arg[3][4] : 0;
  a69=(a62*a58);
  a69=(a00*a69);
  a69=(a68+a69);
  a69=(a69*a60);
  a70=arg[3]? arg[3][2] : 0;
  a71=casadi_sq(a57);
  a66=(a66+a71);
  a65=(a66-a65);
  a65=(a00*a65);
  a70=(a70-a65);
  a70=(a70*a55);
  a69=(a69+a70);
  a70=(a62*a57);
  a70=(a00*a70);
  a61=(a61+a70);
  a61=(a61*a67);
  a69=(a69+a61);
  a61=(a67*a69);
  a63=(a63-a61);
  a61=arg[4]? arg[4][4] : 0;
  a70=5.0000000000000000e-01;
  a65=casadi_sq(a01);
  a71=casadi_sq(a13);
  a65=(a65+a71);
  a71=casadi_sq(a09);
  a65=(a65+a71);
  a65=sqrt(a65);
  a65=(1./a65);
  a65=casadi_fabs(a65);
  a01=(a01*a65);
  a08=(a08*a17);
  a16=(a16*a06);
  a17=(a08-a16);
  a17=(2.*a17);
  a71=(a01*a17);
  a13=(a13*a65);
  a06=casadi_sq(a06);
  a23=(a23+a06);
  a23=(2.*a23);
  a23=(a04-a23);
  a72=(a13*a23);
  a71=(a71+a72);
  a09=(a09*a65);
  a11=(a11+a21);
  a11=(2.*a11);
  a21=(a09*a11);
  a71=(a71+a21);
  a21=arg[2]? arg[2][12] : 0;
  a72=cos(a21);
  a73=(a09*a72);
  a21=sin(a21);
  a74=(a09*a21);
  a75=casadi_sq(a74);
  a76=casadi_sq(a73);
  a75=(a75+a76);
  a21=(a01*a21);
  a72=(a13*a72);
  a21=(a21-a72);
  a72=casadi_sq(a21);
  a75=(a75+a72);
  a75=sqrt(a75);
  a75=(1./a75);
  a75=casadi_fabs(a75);
  a73=(a73*a75);
  a72=(a22*a73);
  a74=(a74*a75);
  a76=(a19*a74);
  a72=(a72-a76);
  a21=(a21*a75);
  a75=(a25*a21);
  a72=(a72+a75);
  a71=(a71-a72);
  a71=(a70*a71);
  a61=(a61*a71);
  a71=arg[4]? arg[4][7] : 0;
  a24=(a24+a06);
  a24=(2.*a24);
  a24=(a04-a24);
  a06=arg[2]? arg[2][13] : 0;
  a06=(a06*a09);
  a72=(a01*a06);
  a75=(a73*a09);
  a76=(a21*a13);
  a75=(a75-a76);
  a76=arg[2]? arg[2][10] : 0;
  a76=(a00*a76);
  a77=arg[2]? arg[2][9] : 0;
  a77=(a00*a77);
  a78=(a01*a77);
  a79=(a13*a76);
  a78=(a78+a79);
  a79=arg[2]? arg[2][11] : 0;
  a79=(a00*a79);
  a80=(a09*a79);
  a78=(a78+a80);
  a80=(a78*a13);
  a76=(a76-a80);
  a76=(a76*a65);
  a80=(a76*a73);
  a81=(a78*a01);
  a77=(a77-a81);
  a77=(a77*a65);
  a81=(a77*a74);
  a80=(a80-a81);
  a78=(a78*a09);
  a79=(a79-a78);
  a79=(a79*a65);
  a65=(a79*a21);
  a80=(a80+a65);
  a65=(a75*a80);
  a77=(a77*a75);
  a78=(a21*a01);
  a81=(a74*a09);
  a78=(a78+a81);
  a76=(a76*a78);
  a77=(a77+a76);
  a76=(a74*a13);
  a81=(a73*a01);
  a76=(a76+a81);
  a79=(a79*a76);
  a77=(a77-a79);
  a79=(a74*a77);
  a65=(a65+a79);
  a72=(a72-a65);
  a65=(a24*a72);
  a08=(a08+a16);
  a08=(2.*a08);
  a16=(a73*a77);
  a79=(a78*a80);
  a16=(a16-a79);
  a79=(a13*a06);
  a16=(a16+a79);
  a79=(a08*a16);
  a65=(a65+a79);
  a15=(a15-a18);
  a15=(2.*a15);
  a80=(a76*a80);
  a77=(a21*a77);
  a80=(a80+a77);
  a06=(a09*a06);
  a80=(a80+a06);
  a06=(a15*a80);
  a65=(a65+a06);
  a65=(a60-a65);
  a71=(a71*a65);
  a61=(a61+a71);
  a63=(a63-a61);
  a27=(a27*a63);
  a61=arg[3]? arg[3][1] : 0;
  a66=(a66-a64);
  a66=(a00*a66);
  a61=(a61-a66);
  a61=(a61*a60);
  a62=(a58*a62);
  a62=(a00*a62);
  a68=(a68+a62);
  a68=(a68*a55);
  a61=(a61+a68);
  a58=(a58*a57);
  a00=(a00*a58);
  a56=(a56+a00);
  a56=(a56*a67);
  a61=(a61+a56);
  a56=(a67*a61);
  a59=(a60*a59);
  a56=(a56-a59);
  a59=arg[4]? arg[4][5] : 0;
  a00=(a75*a19);
  a58=(a78*a22);
  a00=(a00+a58);
  a58=(a76*a25);
  a00=(a00-a58);
  a01=(a24*a01);
  a13=(a08*a13);
  a01=(a01+a13);
  a09=(a15*a09);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=(a70*a00);
  a59=(a59*a00);
  a00=arg[4]? arg[4][8] : 0;
  a01=(a17*a72);
  a09=(a23*a16);
  a01=(a01+a09);
  a09=(a11*a80);
  a01=(a01+a09);
  a01=(a55-a01);
  a00=(a00*a01);
  a59=(a59+a00);
  a56=(a56-a59);
  a30=(a30*a56);
  a27=(a27-a30);
  a30=(a52*a47);
  a32=(a32-a30);
  a32=(a32*a53);
  a32=(a32*a63);
  a30=(a52*a51);
  a45=(a45-a30);
  a45=(a45*a53);
  a45=(a45*a56);
  a32=(a32+a45);
  a32=(a32*a53);
  a45=(a34*a32);
  a27=(a27-a45);
  a47=(a47*a63);
  a51=(a51*a56);
  a47=(a47+a51);
  a51=(a52*a32);
  a47=(a47-a51);
  a47=(a47*a49);
  a51=(a48*a47);
  a27=(a27-a51);
  a39=(a39*a63);
  a35=(a35*a56);
  a39=(a39+a35);
  a35=(a44*a32);
  a39=(a39-a35);
  a35=(a50*a47);
  a39=(a39-a35);
  a39=(a39*a43);
  a35=(a40*a39);
  a27=(a27-a35);
  a27=(a27*a33);
  a35=casadi_fmax(a29,a02);
  a56=(a27/a35);
  a63=casadi_fmax(a42,a02);
  a51=(a39/a63);
  a45=casadi_fmin(a56,a51);
  a30=casadi_fmax(a37,a02);
  a59=(a47/a30);
  a45=casadi_fmin(a45,a59);
  a00=casadi_fmax(a38,a02);
  a01=(a32/a00);
  a45=casadi_fmin(a45,a01);
  a56=(a56-a45);
  a09=arg[6]? arg[6][4] : 0;
  a35=(a35*a09);
  a56=(a56*a35);
  a56=casadi_fmax(a04,a56);
  a51=(a51-a45);
  a63=(a63*a09);
  a51=(a51*a63);
  a56=casadi_fmax(a56,a51);
  a59=(a59-a45);
  a30=(a30*a09);
  a59=(a59*a30);
  a56=casadi_fmax(a56,a59);
  a01=(a01-a45);
  a00=(a00*a09);
  a01=(a01*a00);
  a56=casadi_fmax(a56,a01);
  a56=(1./a56);
  a56=casadi_fabs(a56);
  a27=(a56*a27);
  a54=(a54+a27);
  a27=-1.0000000000000000e+30;
  a01=casadi_fabs(a29);
  a01=(a02<a01);
  a00=(a26<a29);
  a09=(!a00);
  a45=arg[6]? arg[6][5] : 0;
  a59=(a28*a45);
  a59=(a01?a59:0);
  a09=(a09?a59:0);
  a09=(a01?a09:0);
  a30=(!a01);
  a51=(a30?a27:0);
  a09=(a09+a51);
  a45=(a54*a45);
  a45=(a01?a45:0);
  a09=(a09-a45);
  a09=casadi_fmax(a27,a09);
  a51=casadi_fabs(a42);
  a51=(a02<a51);
  a63=(a26<a42);
  a35=(!a63);
  a13=arg[6]? arg[6][6] : 0;
  a58=(a28*a13);
  a58=(a51?a58:0);
  a35=(a35?a58:0);
  a35=(a51?a35:0);
  a57=(!a51);
  a68=(a57?a27:0);
  a35=(a35+a68);
  a68=(a20*a42);
  a39=(a56*a39);
  a68=(a68+a39);
  a13=(a68*a13);
  a13=(a51?a13:0);
  a35=(a35-a13);
  a09=casadi_fmax(a09,a35);
  a35=casadi_fabs(a37);
  a35=(a02<a35);
  a39=(a26<a37);
  a62=(!a39);
  a66=arg[6]? arg[6][7] : 0;
  a64=(a28*a66);
  a64=(a35?a64:0);
  a62=(a62?a64:0);
  a62=(a35?a62:0);
  a71=(!a35);
  a65=(a71?a27:0);
  a62=(a62+a65);
  a65=(a20*a37);
  a47=(a56*a47);
  a65=(a65+a47);
  a66=(a65*a66);
  a66=(a35?a66:0);
  a62=(a62-a66);
  a09=casadi_fmax(a09,a62);
  a62=casadi_fabs(a38);
  a62=(a02<a62);
  a47=(a26<a38);
  a06=(!a47);
  a77=arg[6]? arg[6][8] : 0;
  a18=(a28*a77);
  a18=(a62?a18:0);
  a06=(a06?a18:0);
  a06=(a62?a06:0);
  a79=(!a62);
  a81=(a79?a27:0);
  a06=(a06+a81);
  a20=(a20*a38);
  a56=(a56*a32);
  a20=(a20+a56);
  a77=(a20*a77);
  a77=(a62?a77:0);
  a06=(a06-a77);
  a09=casadi_fmax(a09,a06);
  a09=casadi_fmax(a26,a09);
  a06=1.0000000000000000e+30;
  a00=(a00?a59:0);
  a01=(a01?a00:0);
  a30=(a30?a06:0);
  a01=(a01+a30);
  a01=(a01-a45);
  a01=casadi_fmin(a06,a01);
  a63=(a63?a58:0);
  a51=(a51?a63:0);
  a57=(a57?a06:0);
  a51=(a51+a57);
  a51=(a51-a13);
  a01=casadi_fmin(a01,a51);
  a39=(a39?a64:0);
  a35=(a35?a39:0);
  a71=(a71?a06:0);
  a35=(a35+a71);
  a35=(a35-a66);
  a01=casadi_fmin(a01,a35);
  a47=(a47?a18:0);
  a62=(a62?a47:0);
  a79=(a79?a06:0);
  a62=(a62+a79);
  a62=(a62-a77);
  a01=casadi_fmin(a01,a62);
  a09=casadi_fmin(a09,a01);
  a29=(a09*a29);
  a54=(a54+a29);
  a60=(a60*a69);
  a55=(a55*a61);
  a60=(a60-a55);
  a55=arg[4]? arg[4][6] : 0;
  a73=(a73*a08);
  a74=(a74*a24);
  a73=(a73-a74);
  a21=(a21*a15);
  a73=(a73+a21);
  a17=(a17*a75);
  a23=(a23*a78);
  a17=(a17+a23);
  a11=(a11*a76);
  a17=(a17-a11);
  a73=(a73-a17);
  a70=(a70*a73);
  a55=(a55*a70);
  a70=arg[4]? arg[4][9] : 0;
  a19=(a19*a72);
  a22=(a22*a16);
  a19=(a19+a22);
  a25=(a25*a80);
  a19=(a19+a25);
  a67=(a67-a19);
  a70=(a70*a67);
  a55=(a55+a70);
  a60=(a60-a55);
  a55=arg[4]? arg[4][11] : 0;
  a70=(-a55);
  a60=casadi_fmax(a60,a70);
  a60=casadi_fmin(a60,a55);
  a55=(a52*a31);
  a41=(a41-a55);
  a41=(a41*a53);
  a41=(a41*a53);
  a34=(a34*a41);
  a36=(a36+a34);
  a52=(a52*a41);
  a31=(a31-a52);
  a31=(a31*a49);
  a48=(a48*a31);
  a36=(a36+a48);
  a44=(a44*a41);
  a46=(a46-a44);
  a50=(a50*a31);
  a46=(a46-a50);
  a46=(a46*a43);
  a40=(a40*a46);
  a36=(a36+a40);
  a36=(a36*a33);
  a33=casadi_fabs(a36);
  a33=(a02<a33);
  a40=(-a36);
  a40=(a26<a40);
  a43=(!a40);
  a50=arg[6]? arg[6][9] : 0;
  a44=(a28*a50);
  a44=(-a44);
  a44=(a33?a44:0);
  a43=(a43?a44:0);
  a43=(a33?a43:0);
  a48=(!a33);
  a49=(a48?a27:0);
  a43=(a43+a49);
  a50=(a54*a50);
  a50=(-a50);
  a50=(a33?a50:0);
  a43=(a43-a50);
  a43=casadi_fmax(a27,a43);
  a49=casadi_fabs(a46);
  a49=(a02<a49);
  a52=(a26<a46);
  a34=(!a52);
  a53=arg[6]? arg[6][10] : 0;
  a55=(a28*a53);
  a55=(a49?a55:0);
  a34=(a34?a55:0);
  a34=(a49?a34:0);
  a70=(!a49);
  a67=(a70?a27:0);
  a34=(a34+a67);
  a42=(a09*a42);
  a68=(a68+a42);
  a53=(a68*a53);
  a53=(a49?a53:0);
  a34=(a34-a53);
  a43=casadi_fmax(a43,a34);
  a34=casadi_fabs(a31);
  a34=(a02<a34);
  a42=(a26<a31);
  a67=(!a42);
  a19=arg[6]? arg[6][11] : 0;
  a25=(a28*a19);
  a25=(a34?a25:0);
  a67=(a67?a25:0);
  a67=(a34?a67:0);
  a80=(!a34);
  a22=(a80?a27:0);
  a67=(a67+a22);
  a37=(a09*a37);
  a65=(a65+a37);
  a19=(a65*a19);
  a19=(a34?a19:0);
  a67=(a67-a19);
  a43=casadi_fmax(a43,a67);
  a67=casadi_fabs(a41);
  a02=(a02<a67);
  a67=(a26<a41);
  a37=(!a67);
  a22=arg[6]? arg[6][12] : 0;
  a16=(a28*a22);
  a16=(a02?a16:0);
  a37=(a37?a16:0);
  a37=(a02?a37:0);
  a72=(!a02);
  a27=(a72?a27:0);
  a37=(a37+a27);
  a09=(a09*a38);
  a20=(a20+a09);
  a22=(a20*a22);
  a22=(a02?a22:0);
  a37=(a37-a22);
  a43=casadi_fmax(a43,a37);
  a43=casadi_fmin(a43,a26);
  a60=casadi_fmax(a60,a43);
  a40=(a40?a44:0);
  a33=(a33?a40:0);
  a48=(a48?a06:0);
  a33=(a33+a48);
  a33=(a33-a50);
  a33=casadi_fmin(a06,a33);
  a52=(a52?a55:0);
  a49=(a49?a52:0);
  a70=(a70?a06:0);
  a49=(a49+a70);
  a49=(a49-a53);
  a33=casadi_fmin(a33,a49);
  a42=(a42?a25:0);
  a34=(a34?a42:0);
  a80=(a80?a06:0);
  a34=(a34+a80);
  a34=(a34-a19);
  a33=casadi_fmin(a33,a34);
  a67=(a67?a16:0);
  a02=(a02?a67:0);
  a72=(a72?a06:0);
  a02=(a02+a72);
  a02=(a02-a22);
  a33=casadi_fmin(a33,a02);
  a33=casadi_fmax(a33,a26);
  a60=casadi_fmin(a60,a33);
  a36=(a60*a36);
  a54=(a54-a36);
  a54=casadi_fmax(a54,a26);
  a54=casadi_fmin(a54,a28);
  a54=casadi_fmax(a54,a26);
  a54=sqrt(a54);
  a36=arg[6]? arg[6][13] : 0;
  a54=(a54*a36);
  a33=arg[3]? arg[3][26] : 0;
  a54=(a54-a33);
  a02=arg[6]? arg[6][14] : 0;
  a54=(a54*a02);
  a54=casadi_fmax(a54,a26);
  a54=casadi_fmin(a54,a04);
  if (res[0]!=0) res[0][0]=a54;
  a46=(a60*a46);
  a68=(a68+a46);
  a68=casadi_fmax(a68,a26);
  a68=casadi_fmin(a68,a28);
  a68=casadi_fmax(a68,a26);
  a68=sqrt(a68);
  a68=(a68*a36);
  a68=(a68-a33);
  a68=(a68*a02);
  a68=casadi_fmax(a68,a26);
  a68=casadi_fmin(a68,a04);
  if (res[0]!=0) res[0][1]=a68;
  a31=(a60*a31);
  a65=(a65+a31);
  a65=casadi_fmax(a65,a26);
  a65=casadi_fmin(a65,a28);
  a65=casadi_fmax(a65,a26);
  a65=sqrt(a65);
  a65=(a65*a36);
  a65=(a65-a33);
  a65=(a65*a02);
  a65=casadi_fmax(a65,a26);
  a65=casadi_fmin(a65,a04);
  if (res[0]!=0) res[0][2]=a65;
  a60=(a60*a41);
  a20=(a20+a60);
  a20=casadi_fmax(a20,a26);
  a20=casadi_fmin(a20,a28);
  a20=casadi_fmax(a20,a26);
  a20=sqrt(a20);
  a20=(a20*a36);
  a20=(a20-a33);
  a20=(a20*a02);
  a20=casadi_fmax(a20,a26);
  a20=casadi_fmin(a20,a04);
  if (res[0]!=0) res[0][3]=a20;
  a20=arg[5]? arg[5][0] : 0;
  a03=(a03*a20);
  a07=(a07+a03);
  a03=arg[4]? arg[4][3] : 0;
  a04=(-a03);
  a07=casadi_fmax(a07,a04);
  a07=casadi_fmin(a07,a03);
  if (res[1]!=0) res[1][0]=a07;
  a14=(a14*a20);
  a05=(a05+a14);
  a05=casadi_fmax(a05,a04);
  a05=casadi_fmin(a05,a03);
  if (res[1]!=0) res[1][1]=a05;
  a10=(a10*a20);
  a12=(a12+a10);
  a12=casadi_fmax(a12,a04);
  a12=casadi_fmin(a12,a03);
  if (res[1]!=0) res[1][2]=a12;
  return 0;
}

int iris_gazebo_paper_geometric_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int iris_gazebo_paper_geometric_kernel_controller_checkout(void) {
  return 0;
}

void iris_gazebo_paper_geometric_kernel_controller_release(int mem) {
}

void iris_gazebo_paper_geometric_kernel_controller_incref(void) {
}

void iris_gazebo_paper_geometric_kernel_controller_decref(void) {
}

casadi_int iris_gazebo_paper_geometric_kernel_controller_n_in(void) { return 7;}

casadi_int iris_gazebo_paper_geometric_kernel_controller_n_out(void) { return 2;}

casadi_real iris_gazebo_paper_geometric_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_controller_name_in(casadi_int i) {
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

const char* iris_gazebo_paper_geometric_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_controller_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s5;
    case 6: return casadi_s6;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_geometric_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_geometric_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_geometric_kernel_controller_reciprocals:(i0[36],i1[13])->(o0[15]) */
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
  a03=arg[1]? arg[1][12] : 0;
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

int iris_gazebo_paper_geometric_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void iris_gazebo_paper_geometric_kernel_controller_reciprocals_release(int mem) {
}

void iris_gazebo_paper_geometric_kernel_controller_reciprocals_incref(void) {
}

void iris_gazebo_paper_geometric_kernel_controller_reciprocals_decref(void) {
}

casadi_int iris_gazebo_paper_geometric_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int iris_gazebo_paper_geometric_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_geometric_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int iris_gazebo_paper_geometric_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_geometric_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_geometric_kernel_ground:(x[17])->(x_ground[17]) */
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

int iris_gazebo_paper_geometric_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_ground_checkout(void) {
  return 0;
}

void iris_gazebo_paper_geometric_kernel_ground_release(int mem) {
}

void iris_gazebo_paper_geometric_kernel_ground_incref(void) {
}

void iris_gazebo_paper_geometric_kernel_ground_decref(void) {
}

casadi_int iris_gazebo_paper_geometric_kernel_ground_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_geometric_kernel_ground_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_geometric_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_geometric_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_geometric_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_geometric_kernel_dynamics_setup:(i0[36])->(o0[13]) */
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

int iris_gazebo_paper_geometric_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_geometric_kernel_dynamics_setup_release(int mem) {
}

void iris_gazebo_paper_geometric_kernel_dynamics_setup_incref(void) {
}

void iris_gazebo_paper_geometric_kernel_dynamics_setup_decref(void) {
}

casadi_int iris_gazebo_paper_geometric_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_geometric_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_geometric_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

int iris_gazebo_paper_geometric_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_geometric_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_geometric_kernel_controller_setup:(i0[36],i1[13],i2)->(o0[92]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][30] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][0]=a02;
  a02=1.0000000000000001e-01;
  a02=(a02*a00);
  a02=(a02*a01);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[1]? arg[1][10] : 0;
  a02=tan(a02);
  if (res[0]!=0) res[0][2]=a02;
  a02=4.;
  a01=arg[1]? arg[1][12] : 0;
  a02=(a02*a01);
  if (res[0]!=0) res[0][3]=a02;
  a02=1.;
  a03=arg[0]? arg[0][11] : 0;
  a04=casadi_sq(a03);
  a04=(a02+a04);
  a05=arg[0]? arg[0][7] : 0;
  a06=casadi_sq(a05);
  a04=(a04+a06);
  a06=arg[0]? arg[0][23] : 0;
  a07=arg[0]? arg[0][22] : 0;
  a06=(a06/a07);
  a08=casadi_sq(a06);
  a04=(a04+a08);
  a04=sqrt(a04);
  a08=(1./a04);
  a09=arg[0]? arg[0][14] : 0;
  a03=(a03/a04);
  a10=(a09*a03);
  a10=(a08+a10);
  a11=arg[0]? arg[0][10] : 0;
  a05=(a05/a04);
  a12=(a11*a05);
  a10=(a10+a12);
  a12=(a06/a04);
  a13=(a06*a12);
  a10=(a10-a13);
  a14=(a10/a04);
  a14=(a02-a14);
  a15=arg[0]? arg[0][12] : 0;
  a16=(a15*a03);
  a16=(a08+a16);
  a17=arg[0]? arg[0][8] : 0;
  a18=(a17*a05);
  a16=(a16+a18);
  a16=(a16+a13);
  a18=(a16/a04);
  a18=(a02-a18);
  a19=casadi_sq(a18);
  a20=(a16*a03);
  a15=(a15-a20);
  a20=casadi_sq(a15);
  a19=(a19+a20);
  a20=(a16*a05);
  a20=(a20-a17);
  a17=casadi_sq(a20);
  a19=(a19+a17);
  a17=(a16*a12);
  a17=(a17-a06);
  a21=casadi_sq(a17);
  a19=(a19+a21);
  a19=sqrt(a19);
  a18=(a18/a19);
  a21=(a14*a18);
  a22=(a10*a03);
  a09=(a09-a22);
  a15=(a15/a19);
  a22=(a09*a15);
  a21=(a21+a22);
  a22=(a10*a05);
  a22=(a22-a11);
  a20=(a20/a19);
  a11=(a22*a20);
  a21=(a21+a11);
  a11=(a10*a12);
  a11=(a06+a11);
  a17=(a17/a19);
  a23=(a11*a17);
  a21=(a21+a23);
  a23=(a21*a18);
  a14=(a14-a23);
  a23=arg[0]? arg[0][13] : 0;
  a24=(a23*a03);
  a24=(a08+a24);
  a25=arg[0]? arg[0][9] : 0;
  a26=(a25*a05);
  a24=(a24+a26);
  a24=(a24-a13);
  a13=(a24/a04);
  a02=(a02-a13);
  a13=(a02*a18);
  a26=(a24*a03);
  a23=(a23-a26);
  a26=(a23*a15);
  a13=(a13+a26);
  a26=(a24*a05);
  a26=(a26-a25);
  a25=(a26*a20);
  a13=(a13+a25);
  a25=(a24*a12);
  a06=(a06+a25);
  a25=(a06*a17);
  a13=(a13+a25);
  a25=(a13*a18);
  a02=(a02-a25);
  a25=casadi_sq(a02);
  a27=(a13*a15);
  a23=(a23-a27);
  a27=casadi_sq(a23);
  a25=(a25+a27);
  a27=(a13*a20);
  a26=(a26-a27);
  a27=casadi_sq(a26);
  a25=(a25+a27);
  a27=(a13*a17);
  a06=(a06-a27);
  a27=casadi_sq(a06);
  a25=(a25+a27);
  a25=sqrt(a25);
  a02=(a02/a25);
  a27=(a14*a02);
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
  a11=(a11-a28);
  a06=(a06/a25);
  a28=(a11*a06);
  a27=(a27+a28);
  a28=(a27*a02);
  a14=(a14-a28);
  a28=casadi_sq(a14);
  a29=(a27*a23);
  a09=(a09-a29);
  a29=casadi_sq(a09);
  a28=(a28+a29);
  a29=(a27*a26);
  a22=(a22-a29);
  a29=casadi_sq(a22);
  a28=(a28+a29);
  a29=(a27*a06);
  a11=(a11-a29);
  a29=casadi_sq(a11);
  a28=(a28+a29);
  a28=sqrt(a28);
  a14=(a14/a28);
  a14=(a14/a28);
  a29=(a10*a14);
  a08=(a08-a29);
  a29=(a27*a14);
  a02=(a02-a29);
  a02=(a02/a25);
  a29=(a24*a02);
  a08=(a08-a29);
  a29=(a21*a14);
  a18=(a18-a29);
  a29=(a13*a02);
  a18=(a18-a29);
  a18=(a18/a19);
  a29=(a16*a18);
  a08=(a08-a29);
  a08=(a08/a04);
  if (res[0]!=0) res[0][4]=a08;
  a29=arg[0]? arg[0][5] : 0;
  a30=arg[0]? arg[0][21] : 0;
  a31=arg[0]? arg[0][19] : 0;
  a32=(a30*a31);
  a32=(a00*a32);
  a32=(a29+a32);
  if (res[0]!=0) res[0][5]=a32;
  a32=arg[0]? arg[0][6] : 0;
  a33=arg[0]? arg[0][20] : 0;
  a34=(a30*a33);
  a34=(a00*a34);
  a34=(a32+a34);
  if (res[0]!=0) res[0][6]=a34;
  a34=arg[0]? arg[0][3] : 0;
  a35=casadi_sq(a31);
  a36=casadi_sq(a33);
  a37=(a35+a36);
  a38=(a00*a37);
  a34=(a34-a38);
  if (res[0]!=0) res[0][7]=a34;
  a34=arg[0]? arg[0][4] : 0;
  a38=(a33*a31);
  a38=(a00*a38);
  a38=(a34+a38);
  if (res[0]!=0) res[0][8]=a38;
  a38=arg[0]? arg[0][2] : 0;
  a39=casadi_sq(a30);
  a37=(a37+a39);
  a36=(a37-a36);
  a36=(a00*a36);
  a38=(a38-a36);
  if (res[0]!=0) res[0][9]=a38;
  a38=(a33*a30);
  a38=(a00*a38);
  a32=(a32+a38);
  if (res[0]!=0) res[0][10]=a32;
  if (res[0]!=0) res[0][11]=a03;
  a03=arg[0]? arg[0][1] : 0;
  a37=(a37-a35);
  a37=(a00*a37);
  a03=(a03-a37);
  if (res[0]!=0) res[0][12]=a03;
  a33=(a31*a33);
  a33=(a00*a33);
  a34=(a34+a33);
  if (res[0]!=0) res[0][13]=a34;
  a31=(a31*a30);
  a00=(a00*a31);
  a29=(a29+a00);
  if (res[0]!=0) res[0][14]=a29;
  if (res[0]!=0) res[0][15]=a05;
  a09=(a09/a28);
  if (res[0]!=0) res[0][16]=a09;
  a22=(a22/a28);
  if (res[0]!=0) res[0][17]=a22;
  if (res[0]!=0) res[0][18]=a28;
  if (res[0]!=0) res[0][19]=a10;
  if (res[0]!=0) res[0][20]=a23;
  if (res[0]!=0) res[0][21]=a26;
  if (res[0]!=0) res[0][22]=a27;
  if (res[0]!=0) res[0][23]=a25;
  if (res[0]!=0) res[0][24]=a24;
  if (res[0]!=0) res[0][25]=a15;
  if (res[0]!=0) res[0][26]=a20;
  if (res[0]!=0) res[0][27]=a21;
  if (res[0]!=0) res[0][28]=a13;
  if (res[0]!=0) res[0][29]=a19;
  if (res[0]!=0) res[0][30]=a16;
  if (res[0]!=0) res[0][31]=a04;
  a20=9.9999999999999998e-13;
  a15=casadi_fmax(a08,a20);
  if (res[0]!=0) res[0][32]=a15;
  a26=casadi_fmax(a18,a20);
  if (res[0]!=0) res[0][33]=a26;
  a23=casadi_fmax(a02,a20);
  if (res[0]!=0) res[0][34]=a23;
  a22=casadi_fmax(a14,a20);
  if (res[0]!=0) res[0][35]=a22;
  a09=(a15/a01);
  if (res[0]!=0) res[0][36]=a09;
  a09=(a26/a01);
  if (res[0]!=0) res[0][37]=a09;
  a09=(a23/a01);
  if (res[0]!=0) res[0][38]=a09;
  a09=(a22/a01);
  if (res[0]!=0) res[0][39]=a09;
  a09=casadi_fabs(a08);
  a09=(a20<a09);
  if (res[0]!=0) res[0][40]=a09;
  a05=0.;
  a29=(a05<a08);
  a00=(!a29);
  a31=(a01/a08);
  a31=(a09?a31:0);
  a00=(a00?a31:0);
  a00=(a09?a00:0);
  a30=(!a09);
  a34=-1.0000000000000000e+30;
  a33=(a30?a34:0);
  a00=(a00+a33);
  if (res[0]!=0) res[0][41]=a00;
  if (res[0]!=0) res[0][42]=a18;
  a00=casadi_fabs(a18);
  a00=(a20<a00);
  if (res[0]!=0) res[0][43]=a00;
  a33=(a05<a18);
  a03=(!a33);
  a37=(a01/a18);
  a37=(a00?a37:0);
  a03=(a03?a37:0);
  a03=(a00?a03:0);
  a35=(!a00);
  a32=(a35?a34:0);
  a03=(a03+a32);
  if (res[0]!=0) res[0][44]=a03;
  if (res[0]!=0) res[0][45]=a02;
  a03=casadi_fabs(a02);
  a03=(a20<a03);
  if (res[0]!=0) res[0][46]=a03;
  a32=(a05<a02);
  a38=(!a32);
  a36=(a01/a02);
  a36=(a03?a36:0);
  a38=(a38?a36:0);
  a38=(a03?a38:0);
  a39=(!a03);
  a40=(a39?a34:0);
  a38=(a38+a40);
  if (res[0]!=0) res[0][47]=a38;
  if (res[0]!=0) res[0][48]=a14;
  a38=casadi_fabs(a14);
  a38=(a20<a38);
  if (res[0]!=0) res[0][49]=a38;
  a40=(a05<a14);
  a41=(!a40);
  a42=(a01/a14);
  a42=(a38?a42:0);
  a41=(a41?a42:0);
  a41=(a38?a41:0);
  a43=(!a38);
  a44=(a43?a34:0);
  a41=(a41+a44);
  if (res[0]!=0) res[0][50]=a41;
  a29=(a29?a31:0);
  a09=(a09?a29:0);
  a29=1.0000000000000000e+30;
  a30=(a30?a29:0);
  a09=(a09+a30);
  if (res[0]!=0) res[0][51]=a09;
  a33=(a33?a37:0);
  a00=(a00?a33:0);
  a35=(a35?a29:0);
  a00=(a00+a35);
  if (res[0]!=0) res[0][52]=a00;
  a32=(a32?a36:0);
  a03=(a03?a32:0);
  a39=(a39?a29:0);
  a03=(a03+a39);
  if (res[0]!=0) res[0][53]=a03;
  a40=(a40?a42:0);
  a38=(a38?a40:0);
  a43=(a43?a29:0);
  a38=(a38+a43);
  if (res[0]!=0) res[0][54]=a38;
  a38=arg[1]? arg[1][11] : 0;
  a38=(-a38);
  if (res[0]!=0) res[0][55]=a38;
  a11=(a11/a28);
  a11=(a11/a28);
  a10=(a10*a11);
  a12=(a12+a10);
  a27=(a27*a11);
  a06=(a06-a27);
  a06=(a06/a25);
  a24=(a24*a06);
  a12=(a12+a24);
  a21=(a21*a11);
  a17=(a17-a21);
  a13=(a13*a06);
  a17=(a17-a13);
  a17=(a17/a19);
  a16=(a16*a17);
  a12=(a12+a16);
  a12=(a12/a04);
  if (res[0]!=0) res[0][56]=a12;
  a16=casadi_fabs(a12);
  a16=(a20<a16);
  if (res[0]!=0) res[0][57]=a16;
  a13=(-a12);
  a13=(a05<a13);
  a21=(!a13);
  a24=(a01/a12);
  a24=(-a24);
  a24=(a16?a24:0);
  a21=(a21?a24:0);
  a21=(a16?a21:0);
  a27=(!a16);
  a10=(a27?a34:0);
  a21=(a21+a10);
  if (res[0]!=0) res[0][58]=a21;
  if (res[0]!=0) res[0][59]=a17;
  a21=casadi_fabs(a17);
  a21=(a20<a21);
  if (res[0]!=0) res[0][60]=a21;
  a10=(a05<a17);
  a38=(!a10);
  a43=(a01/a17);
  a43=(a21?a43:0);
  a38=(a38?a43:0);
  a38=(a21?a38:0);
  a40=(!a21);
  a42=(a40?a34:0);
  a38=(a38+a42);
  if (res[0]!=0) res[0][61]=a38;
  if (res[0]!=0) res[0][62]=a06;
  a38=casadi_fabs(a06);
  a38=(a20<a38);
  if (res[0]!=0) res[0][63]=a38;
  a42=(a05<a06);
  a03=(!a42);
  a39=(a01/a06);
  a39=(a38?a39:0);
  a03=(a03?a39:0);
  a03=(a38?a03:0);
  a32=(!a38);
  a36=(a32?a34:0);
  a03=(a03+a36);
  if (res[0]!=0) res[0][64]=a03;
  if (res[0]!=0) res[0][65]=a11;
  a03=casadi_fabs(a11);
  a20=(a20<a03);
  if (res[0]!=0) res[0][66]=a20;
  a05=(a05<a11);
  a03=(!a05);
  a01=(a01/a11);
  a01=(a20?a01:0);
  a03=(a03?a01:0);
  a03=(a20?a03:0);
  a36=(!a20);
  a34=(a36?a34:0);
  a03=(a03+a34);
  if (res[0]!=0) res[0][67]=a03;
  a13=(a13?a24:0);
  a16=(a16?a13:0);
  a27=(a27?a29:0);
  a16=(a16+a27);
  if (res[0]!=0) res[0][68]=a16;
  a10=(a10?a43:0);
  a21=(a21?a10:0);
  a40=(a40?a29:0);
  a21=(a21+a40);
  if (res[0]!=0) res[0][69]=a21;
  a42=(a42?a39:0);
  a38=(a38?a42:0);
  a32=(a32?a29:0);
  a38=(a38+a32);
  if (res[0]!=0) res[0][70]=a38;
  a05=(a05?a01:0);
  a20=(a20?a05:0);
  a36=(a36?a29:0);
  a20=(a20+a36);
  if (res[0]!=0) res[0][71]=a20;
  a07=sqrt(a07);
  if (res[0]!=0) res[0][72]=a07;
  a20=arg[1]? arg[1][3] : 0;
  a20=(-a20);
  if (res[0]!=0) res[0][73]=a20;
  a28=(1./a28);
  if (res[0]!=0) res[0][74]=a28;
  a25=(1./a25);
  if (res[0]!=0) res[0][75]=a25;
  a19=(1./a19);
  if (res[0]!=0) res[0][76]=a19;
  a04=(1./a04);
  if (res[0]!=0) res[0][77]=a04;
  a15=(1./a15);
  if (res[0]!=0) res[0][78]=a15;
  a26=(1./a26);
  if (res[0]!=0) res[0][79]=a26;
  a23=(1./a23);
  if (res[0]!=0) res[0][80]=a23;
  a22=(1./a22);
  if (res[0]!=0) res[0][81]=a22;
  a08=(1./a08);
  if (res[0]!=0) res[0][82]=a08;
  a18=(1./a18);
  if (res[0]!=0) res[0][83]=a18;
  a02=(1./a02);
  if (res[0]!=0) res[0][84]=a02;
  a14=(1./a14);
  if (res[0]!=0) res[0][85]=a14;
  a12=(1./a12);
  if (res[0]!=0) res[0][86]=a12;
  a17=(1./a17);
  if (res[0]!=0) res[0][87]=a17;
  a06=(1./a06);
  if (res[0]!=0) res[0][88]=a06;
  a11=(1./a11);
  if (res[0]!=0) res[0][89]=a11;
  a07=(1./a07);
  if (res[0]!=0) res[0][90]=a07;
  a07=arg[0]? arg[0][25] : 0;
  a07=(1./a07);
  if (res[0]!=0) res[0][91]=a07;
  return 0;
}

int iris_gazebo_paper_geometric_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_geometric_kernel_controller_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_geometric_kernel_controller_setup_release(int mem) {
}

void iris_gazebo_paper_geometric_kernel_controller_setup_incref(void) {
}

void iris_gazebo_paper_geometric_kernel_controller_setup_decref(void) {
}

casadi_int iris_gazebo_paper_geometric_kernel_controller_setup_n_in(void) { return 3;}

casadi_int iris_gazebo_paper_geometric_kernel_controller_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_geometric_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* iris_gazebo_paper_geometric_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_geometric_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int iris_gazebo_paper_geometric_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_geometric_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


