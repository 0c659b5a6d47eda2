/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) iris_gazebo_full_casadi_ ## ID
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
void iris_gazebo_full_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int iris_gazebo_full_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int iris_gazebo_full_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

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
static const casadi_int casadi_s10[3] = {32, 1, 1};

/* iris_gazebo_full_kernel_dynamics:(i0[17],i1[4],i2[3],i3[36],i4[5])->(o0[17]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a03=arg[0]? arg[0][6] : 0;
  a04=(2.*a03);
  a05=arg[0]? arg[0][8] : 0;
  a06=(a04*a05);
  a07=arg[0]? arg[0][9] : 0;
  a08=(2.*a07);
  a09=arg[0]? arg[0][7] : 0;
  a10=(a08*a09);
  a10=(a06+a10);
  a11=arg[0]? arg[0][13] : 0;
  a12=casadi_fabs(a11);
  a12=(a11*a12);
  a13=arg[3]? arg[3][22] : 0;
  a14=(a12*a13);
  a15=0.;
  a16=1.;
  a17=arg[3]? arg[3][7] : 0;
  a18=arg[0]? arg[0][11] : 0;
  a19=(a17*a18);
  a20=arg[2]? arg[2][1] : 0;
  a01=(a01-a20);
  a20=(a04*a09);
  a21=-2.;
  a21=(a21*a05);
  a21=(a21*a07);
  a21=(a20+a21);
  a22=(a01*a21);
  a23=arg[2]? arg[2][0] : 0;
  a00=(a00-a23);
  a23=(a00*a10);
  a22=(a22-a23);
  a24=arg[2]? arg[2][2] : 0;
  a02=(a02-a24);
  a24=casadi_sq(a05);
  a24=(2.*a24);
  a25=-1.;
  a26=casadi_sq(a09);
  a26=(2.*a26);
  a25=(a25+a26);
  a26=(a24+a25);
  a27=(a02*a26);
  a22=(a22+a27);
  a27=(a19+a22);
  a28=arg[3]? arg[3][11] : 0;
  a29=arg[0]? arg[0][10] : 0;
  a30=(a28*a29);
  a27=(a27-a30);
  a27=casadi_fabs(a27);
  a31=arg[4]? arg[4][0] : 0;
  a27=(a27*a31);
  a27=(a16-a27);
  a27=casadi_fmax(a15,a27);
  a14=(a14*a27);
  a27=arg[3]? arg[3][32] : 0;
  a32=(a27*a11);
  a33=(a01*a21);
  a23=(a23-a33);
  a33=(a02*a26);
  a23=(a23-a33);
  a30=(a30+a23);
  a30=(a30-a19);
  a32=(a32*a30);
  a14=(a14-a32);
  a32=(a10*a14);
  a30=arg[0]? arg[0][14] : 0;
  a19=casadi_fabs(a30);
  a19=(a30*a19);
  a33=(a19*a13);
  a34=arg[3]? arg[3][8] : 0;
  a35=(a34*a18);
  a36=(a22+a35);
  a37=arg[3]? arg[3][12] : 0;
  a38=(a37*a29);
  a36=(a36-a38);
  a36=casadi_fabs(a36);
  a36=(a36*a31);
  a36=(a16-a36);
  a36=casadi_fmax(a15,a36);
  a33=(a33*a36);
  a36=(a27*a30);
  a38=(a23+a38);
  a38=(a38-a35);
  a36=(a36*a38);
  a33=(a33-a36);
  a36=(a10*a33);
  a32=(a32+a36);
  a36=arg[0]? arg[0][15] : 0;
  a38=casadi_fabs(a36);
  a35=(a38*a13);
  a35=(a35*a36);
  a39=arg[3]? arg[3][9] : 0;
  a40=(a39*a18);
  a41=(a22+a40);
  a42=arg[3]? arg[3][13] : 0;
  a43=(a42*a29);
  a41=(a41-a43);
  a41=casadi_fabs(a41);
  a41=(a41*a31);
  a41=(a16-a41);
  a41=casadi_fmax(a15,a41);
  a35=(a35*a41);
  a41=(a27*a36);
  a43=(a23+a43);
  a43=(a43-a40);
  a41=(a41*a43);
  a35=(a35-a41);
  a41=(a10*a35);
  a32=(a32+a41);
  a41=arg[0]? arg[0][16] : 0;
  a43=casadi_fabs(a41);
  a13=(a43*a13);
  a13=(a13*a41);
  a40=arg[3]? arg[3][10] : 0;
  a44=(a40*a18);
  a22=(a22+a44);
  a45=arg[3]? arg[3][14] : 0;
  a46=(a45*a29);
  a22=(a22-a46);
  a22=casadi_fabs(a22);
  a22=(a22*a31);
  a22=(a16-a22);
  a22=casadi_fmax(a15,a22);
  a13=(a13*a22);
  a27=(a27*a41);
  a46=(a23+a46);
  a46=(a46-a44);
  a27=(a27*a46);
  a13=(a13-a27);
  a27=(a10*a13);
  a32=(a32+a27);
  a16=(a16-a24);
  a24=casadi_sq(a07);
  a24=(2.*a24);
  a16=(a16-a24);
  a27=(a00*a16);
  a04=(a04*a07);
  a46=(2.*a09);
  a46=(a46*a05);
  a44=(a04+a46);
  a22=(a01*a44);
  a27=(a27+a22);
  a22=(2.*a09);
  a22=(a22*a07);
  a22=(a22-a06);
  a06=(a02*a22);
  a27=(a27+a06);
  a06=arg[3]? arg[3][20] : 0;
  a31=arg[0]? arg[0][12] : 0;
  a47=(a06*a31);
  a48=(a27-a47);
  a49=arg[3]? arg[3][21] : 0;
  a50=(a49*a18);
  a48=(a48+a50);
  a51=1.0000000000000001e-18;
  a52=arg[3]? arg[3][19] : 0;
  a53=(a52*a31);
  a54=(a49*a29);
  a53=(a53-a54);
  a46=(a46-a04);
  a00=(a46*a00);
  a24=(a24+a25);
  a01=(a01*a24);
  a00=(a00-a01);
  a08=(a08*a05);
  a20=(a20+a08);
  a02=(a02*a20);
  a00=(a00+a02);
  a02=(a53+a00);
  a08=casadi_sq(a02);
  a51=(a51+a08);
  a08=(a52*a18);
  a23=(a23-a08);
  a01=(a06*a29);
  a23=(a23+a01);
  a25=casadi_sq(a23);
  a51=(a51+a25);
  a25=casadi_sq(a48);
  a51=(a51+a25);
  a51=sqrt(a51);
  a48=(a48*a51);
  a25=arg[3]? arg[3][33] : 0;
  a48=(a48*a25);
  a25=(a48*a16);
  a32=(a32-a25);
  a02=(a02*a51);
  a25=arg[3]? arg[3][34] : 0;
  a02=(a02*a25);
  a25=(a02*a46);
  a32=(a32-a25);
  a23=(a23*a51);
  a51=arg[3]? arg[3][35] : 0;
  a23=(a23*a51);
  a51=(a23*a10);
  a32=(a32-a51);
  a51=arg[3]? arg[3][31] : 0;
  a25=(a51*a11);
  a04=(a17*a31);
  a04=(a00+a04);
  a54=arg[3]? arg[3][15] : 0;
  a55=(a54*a29);
  a04=(a04-a55);
  a04=(a25*a04);
  a55=(a46*a04);
  a32=(a32-a55);
  a55=(a51*a30);
  a56=(a34*a31);
  a56=(a00+a56);
  a57=arg[3]? arg[3][16] : 0;
  a58=(a57*a29);
  a56=(a56-a58);
  a56=(a55*a56);
  a58=(a46*a56);
  a32=(a32-a58);
  a58=(a51*a36);
  a59=(a39*a31);
  a59=(a00+a59);
  a60=arg[3]? arg[3][17] : 0;
  a61=(a60*a29);
  a59=(a59-a61);
  a59=(a58*a59);
  a61=(a46*a59);
  a32=(a32-a61);
  a51=(a51*a41);
  a61=(a40*a31);
  a00=(a00+a61);
  a61=arg[3]? arg[3][18] : 0;
  a62=(a61*a29);
  a00=(a00-a62);
  a00=(a51*a00);
  a62=(a46*a00);
  a32=(a32-a62);
  a62=(a54*a18);
  a62=(a27+a62);
  a63=(a28*a31);
  a62=(a62-a63);
  a25=(a25*a62);
  a62=(a16*a25);
  a32=(a32-a62);
  a62=(a57*a18);
  a62=(a27+a62);
  a63=(a37*a31);
  a62=(a62-a63);
  a55=(a55*a62);
  a62=(a16*a55);
  a32=(a32-a62);
  a62=(a60*a18);
  a62=(a27+a62);
  a63=(a42*a31);
  a62=(a62-a63);
  a58=(a58*a62);
  a62=(a16*a58);
  a32=(a32-a62);
  a62=(a61*a18);
  a27=(a27+a62);
  a62=(a45*a31);
  a27=(a27-a62);
  a51=(a51*a27);
  a27=(a16*a51);
  a32=(a32-a27);
  a27=arg[4]? arg[4][1] : 0;
  a32=(a32*a27);
  a50=(a50-a47);
  a47=(a50*a31);
  a62=arg[3]? arg[3][5] : 0;
  a63=arg[3]? arg[3][0] : 0;
  a64=(a52*a63);
  a65=(a64*a49);
  a62=(a62+a65);
  a65=arg[3]? arg[3][4] : 0;
  a64=(a64*a06);
  a65=(a65+a64);
  a64=(a62*a65);
  a66=arg[3]? arg[3][6] : 0;
  a67=(a06*a49);
  a67=(a67*a63);
  a66=(a66+a67);
  a67=arg[3]? arg[3][1] : 0;
  a68=casadi_sq(a06);
  a69=casadi_sq(a49);
  a70=(a68+a69);
  a70=(a63*a70);
  a67=(a67-a70);
  a70=(a66*a67);
  a64=(a64-a70);
  a54=(a49-a54);
  a70=(a25*a54);
  a17=(a52-a17);
  a71=(a17*a14);
  a70=(a70+a71);
  a57=(a49-a57);
  a71=(a55*a57);
  a70=(a70+a71);
  a34=(a52-a34);
  a71=(a34*a33);
  a70=(a70+a71);
  a60=(a49-a60);
  a71=(a58*a60);
  a70=(a70+a71);
  a39=(a52-a39);
  a71=(a39*a35);
  a70=(a70+a71);
  a61=(a49-a61);
  a71=(a51*a61);
  a70=(a70+a71);
  a40=(a52-a40);
  a71=(a40*a13);
  a70=(a70+a71);
  a71=arg[3]? arg[3][3] : 0;
  a72=casadi_sq(a52);
  a68=(a72+a68);
  a68=(a63*a68);
  a71=(a71-a68);
  a68=(a71*a31);
  a73=(a62*a29);
  a68=(a68+a73);
  a73=(a66*a18);
  a68=(a68+a73);
  a73=4.;
  a74=arg[3]? arg[3][24] : 0;
  a73=(a73*a74);
  a75=(a73*a31);
  a68=(a68+a75);
  a75=(a68*a29);
  a70=(a70+a75);
  a75=(a74*a29);
  a76=(a75*a11);
  a70=(a70+a76);
  a76=(a75*a30);
  a70=(a70+a76);
  a76=(a62*a31);
  a77=(a67*a29);
  a76=(a76+a77);
  a77=(a65*a18);
  a76=(a76+a77);
  a77=(a76*a31);
  a70=(a70-a77);
  a77=(a75*a36);
  a70=(a70-a77);
  a75=(a75*a41);
  a70=(a70-a75);
  a75=(a64*a70);
  a77=(a66*a65);
  a78=arg[3]? arg[3][2] : 0;
  a72=(a72+a69);
  a72=(a63*a72);
  a78=(a78-a72);
  a72=(a62*a78);
  a77=(a77-a72);
  a72=(a78*a18);
  a69=(a66*a31);
  a72=(a72+a69);
  a69=(a65*a29);
  a72=(a72+a69);
  a69=(a72*a31);
  a28=(a06-a28);
  a79=(a28*a14);
  a69=(a69-a79);
  a54=(a04*a54);
  a69=(a69-a54);
  a37=(a06-a37);
  a54=(a37*a33);
  a69=(a69-a54);
  a57=(a56*a57);
  a69=(a69-a57);
  a42=(a06-a42);
  a57=(a42*a35);
  a69=(a69-a57);
  a60=(a59*a60);
  a69=(a69-a60);
  a45=(a06-a45);
  a60=(a45*a13);
  a69=(a69-a60);
  a61=(a00*a61);
  a69=(a69-a61);
  a68=(a68*a18);
  a69=(a69-a68);
  a68=(a74*a18);
  a61=(a68*a11);
  a69=(a69-a61);
  a68=(a68*a30);
  a69=(a69-a68);
  a68=(a74*a36);
  a68=(a68*a18);
  a69=(a69+a68);
  a74=(a74*a41);
  a74=(a74*a18);
  a69=(a69+a74);
  a74=(a77*a69);
  a75=(a75+a74);
  a76=(a76*a18);
  a17=(a17*a04);
  a76=(a76+a17);
  a34=(a34*a56);
  a76=(a76+a34);
  a39=(a39*a59);
  a76=(a76+a39);
  a40=(a40*a00);
  a76=(a76+a40);
  a72=(a72*a29);
  a76=(a76-a72);
  a72=arg[3]? arg[3][23] : 0;
  a12=(a12*a72);
  a76=(a76-a12);
  a19=(a19*a72);
  a76=(a76-a19);
  a28=(a28*a25);
  a76=(a76-a28);
  a37=(a37*a55);
  a76=(a76-a37);
  a42=(a42*a58);
  a76=(a76-a42);
  a45=(a45*a51);
  a76=(a76-a45);
  a38=(a38*a72);
  a38=(a38*a36);
  a76=(a76+a38);
  a43=(a43*a72);
  a43=(a43*a41);
  a76=(a76+a43);
  a43=(a78*a67);
  a72=casadi_sq(a65);
  a43=(a43-a72);
  a43=(a76*a43);
  a75=(a75+a43);
  a43=arg[4]? arg[4][2] : 0;
  a75=(a75*a43);
  a72=(a75*a52);
  a47=(a47+a72);
  a77=(a76*a77);
  a72=(a62*a66);
  a38=(a71*a65);
  a72=(a72-a38);
  a65=(a73*a65);
  a72=(a72-a65);
  a65=(a70*a72);
  a77=(a77+a65);
  a65=(a71*a78);
  a66=casadi_sq(a66);
  a65=(a65-a66);
  a78=(a78*a73);
  a65=(a65+a78);
  a65=(a69*a65);
  a77=(a77+a65);
  a65=(a77*a43);
  a78=(a65*a49);
  a47=(a47-a78);
  a01=(a01-a08);
  a08=(a01*a29);
  a47=(a47-a08);
  a46=(a47*a46);
  a08=(a53*a29);
  a76=(a76*a64);
  a69=(a69*a72);
  a76=(a76+a69);
  a71=(a71*a67);
  a62=casadi_sq(a62);
  a71=(a71-a62);
  a67=(a67*a73);
  a71=(a71+a67);
  a70=(a70*a71);
  a76=(a76+a70);
  a70=(a76*a43);
  a52=(a70*a52);
  a08=(a08-a52);
  a50=(a50*a18);
  a08=(a08-a50);
  a77=(a77*a43);
  a77=(a77*a06);
  a08=(a08+a77);
  a10=(a08*a10);
  a46=(a46+a10);
  a01=(a01*a18);
  a53=(a53*a31);
  a01=(a01-a53);
  a06=(a75*a06);
  a01=(a01-a06);
  a76=(a76*a43);
  a76=(a76*a49);
  a01=(a01+a76);
  a16=(a01*a16);
  a46=(a46+a16);
  a32=(a32-a46);
  if (res[0]!=0) res[0][3]=a32;
  a32=(a47*a24);
  a46=(a08*a21);
  a32=(a32+a46);
  a46=(a01*a44);
  a32=(a32-a46);
  a46=(a02*a24);
  a16=(a21*a14);
  a76=(a21*a33);
  a16=(a16+a76);
  a76=(a21*a35);
  a16=(a16+a76);
  a76=(a21*a13);
  a16=(a16+a76);
  a76=(a48*a44);
  a16=(a16+a76);
  a46=(a46-a16);
  a21=(a23*a21);
  a46=(a46+a21);
  a21=(a44*a25);
  a46=(a46-a21);
  a21=(a44*a55);
  a46=(a46-a21);
  a21=(a44*a58);
  a46=(a46-a21);
  a44=(a44*a51);
  a46=(a46-a44);
  a44=(a24*a04);
  a46=(a46+a44);
  a44=(a24*a56);
  a46=(a46+a44);
  a44=(a24*a59);
  a46=(a46+a44);
  a24=(a24*a00);
  a46=(a46+a24);
  a46=(a46*a27);
  a32=(a32+a46);
  if (res[0]!=0) res[0][4]=a32;
  a08=(a08*a26);
  a47=(a47*a20);
  a08=(a08-a47);
  a01=(a01*a22);
  a08=(a08-a01);
  a23=(a23*a26);
  a14=(a26*a14);
  a33=(a26*a33);
  a14=(a14+a33);
  a35=(a26*a35);
  a14=(a14+a35);
  a26=(a26*a13);
  a14=(a14+a26);
  a48=(a48*a22);
  a14=(a14+a48);
  a02=(a02*a20);
  a14=(a14+a02);
  a23=(a23-a14);
  a25=(a22*a25);
  a23=(a23-a25);
  a55=(a22*a55);
  a23=(a23-a55);
  a58=(a22*a58);
  a23=(a23-a58);
  a22=(a22*a51);
  a23=(a23-a22);
  a04=(a20*a04);
  a23=(a23-a04);
  a56=(a20*a56);
  a23=(a23-a56);
  a59=(a20*a59);
  a23=(a23-a59);
  a20=(a20*a00);
  a23=(a23-a20);
  a20=arg[3]? arg[3][30] : 0;
  a20=(a20*a63);
  a23=(a23-a20);
  a23=(a23*a27);
  a08=(a08+a23);
  if (res[0]!=0) res[0][5]=a08;
  a08=5.0000000000000000e-01;
  a29=(a08*a29);
  a23=(a29*a09);
  a27=(a08*a05);
  a20=(a27*a18);
  a23=(a23+a20);
  a20=(a08*a07);
  a63=(a20*a31);
  a23=(a23+a63);
  a23=(-a23);
  if (res[0]!=0) res[0][6]=a23;
  a23=(a29*a03);
  a27=(a27*a31);
  a23=(a23+a27);
  a20=(a20*a18);
  a23=(a23-a20);
  if (res[0]!=0) res[0][7]=a23;
  a07=(a29*a07);
  a03=(a08*a03);
  a23=(a03*a18);
  a07=(a07+a23);
  a08=(a08*a09);
  a09=(a08*a31);
  a07=(a07-a09);
  if (res[0]!=0) res[0][8]=a07;
  a03=(a03*a31);
  a08=(a08*a18);
  a03=(a03+a08);
  a29=(a29*a05);
  a03=(a03-a29);
  if (res[0]!=0) res[0][9]=a03;
  if (res[0]!=0) res[0][10]=a65;
  if (res[0]!=0) res[0][11]=a70;
  if (res[0]!=0) res[0][12]=a75;
  a75=arg[3]? arg[3][26] : 0;
  a11=(a75-a11);
  a70=arg[3]? arg[3][25] : 0;
  a65=arg[1]? arg[1][0] : 0;
  a65=(a70*a65);
  a11=(a11+a65);
  a65=casadi_fmin(a15,a11);
  a03=arg[4]? arg[4][3] : 0;
  a65=(a65*a03);
  a11=casadi_fmax(a15,a11);
  a29=arg[4]? arg[4][4] : 0;
  a11=(a11*a29);
  a65=(a65+a11);
  if (res[0]!=0) res[0][13]=a65;
  a30=(a75-a30);
  a65=arg[1]? arg[1][1] : 0;
  a65=(a70*a65);
  a30=(a30+a65);
  a65=casadi_fmin(a15,a30);
  a65=(a65*a03);
  a30=casadi_fmax(a15,a30);
  a30=(a30*a29);
  a65=(a65+a30);
  if (res[0]!=0) res[0][14]=a65;
  a36=(a75-a36);
  a65=arg[1]? arg[1][2] : 0;
  a65=(a70*a65);
  a36=(a36+a65);
  a65=casadi_fmin(a15,a36);
  a65=(a65*a03);
  a36=casadi_fmax(a15,a36);
  a36=(a36*a29);
  a65=(a65+a36);
  if (res[0]!=0) res[0][15]=a65;
  a75=(a75-a41);
  a41=arg[1]? arg[1][3] : 0;
  a70=(a70*a41);
  a75=(a75+a70);
  a70=casadi_fmin(a15,a75);
  a70=(a70*a03);
  a15=casadi_fmax(a15,a75);
  a15=(a15*a29);
  a70=(a70+a15);
  if (res[0]!=0) res[0][16]=a70;
  return 0;
}

int iris_gazebo_full_kernel_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_dynamics_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_dynamics_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_dynamics_release(int mem) {
}

void iris_gazebo_full_kernel_dynamics_incref(void) {
}

void iris_gazebo_full_kernel_dynamics_decref(void) {
}

casadi_int iris_gazebo_full_kernel_dynamics_n_in(void) { return 5;}

casadi_int iris_gazebo_full_kernel_dynamics_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_dynamics_reciprocals:(i0[36])->(o0[5]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[0]? arg[0][29] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][0] : 0;
  a01=(1./a00);
  if (res[0]!=0) res[0][1]=a01;
  a01=arg[0]? arg[0][3] : 0;
  a02=arg[0]? arg[0][19] : 0;
  a03=casadi_sq(a02);
  a04=arg[0]? arg[0][20] : 0;
  a05=casadi_sq(a04);
  a06=(a03+a05);
  a06=(a00*a06);
  a01=(a01-a06);
  a06=arg[0]? arg[0][2] : 0;
  a07=arg[0]? arg[0][21] : 0;
  a08=casadi_sq(a07);
  a03=(a03+a08);
  a03=(a00*a03);
  a06=(a06-a03);
  a03=(a01*a06);
  a09=arg[0]? arg[0][1] : 0;
  a05=(a05+a08);
  a05=(a00*a05);
  a09=(a09-a05);
  a03=(a03*a09);
  a05=arg[0]? arg[0][4] : 0;
  a02=(a02*a00);
  a08=(a02*a04);
  a05=(a05+a08);
  a08=casadi_sq(a05);
  a01=(a01*a08);
  a10=arg[0]? arg[0][5] : 0;
  a02=(a02*a07);
  a10=(a10+a02);
  a02=casadi_sq(a10);
  a02=(a02*a06);
  a01=(a01+a02);
  a02=arg[0]? arg[0][6] : 0;
  a04=(a04*a07);
  a04=(a04*a00);
  a02=(a02+a04);
  a04=casadi_sq(a02);
  a04=(a04*a09);
  a01=(a01+a04);
  a04=4.;
  a00=arg[0]? arg[0][24] : 0;
  a07=(a04*a00);
  a07=(a07*a08);
  a01=(a01+a07);
  a03=(a03-a01);
  a10=(2.*a10);
  a10=(a10*a02);
  a10=(a10*a05);
  a03=(a03+a10);
  a04=(a04*a06);
  a04=(a04*a09);
  a04=(a04*a00);
  a03=(a03+a04);
  a03=(1./a03);
  if (res[0]!=0) res[0][2]=a03;
  a03=arg[0]? arg[0][28] : 0;
  a03=(1./a03);
  if (res[0]!=0) res[0][3]=a03;
  a03=arg[0]? arg[0][27] : 0;
  a03=(1./a03);
  if (res[0]!=0) res[0][4]=a03;
  return 0;
}

int iris_gazebo_full_kernel_dynamics_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_dynamics_reciprocals_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_dynamics_reciprocals_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_dynamics_reciprocals_release(int mem) {
}

void iris_gazebo_full_kernel_dynamics_reciprocals_incref(void) {
}

void iris_gazebo_full_kernel_dynamics_reciprocals_decref(void) {
}

casadi_int iris_gazebo_full_kernel_dynamics_reciprocals_n_in(void) { return 1;}

casadi_int iris_gazebo_full_kernel_dynamics_reciprocals_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_dynamics_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_dynamics_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_dynamics_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_dynamics_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_dynamics_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_dynamics_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_dynamics_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_jac_x:(x[17],u[4],d[3],p[36])->(df_dx[17x17]) */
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
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190;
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
  a014=(a012*a013);
  a015=arg[3]? arg[3][7] : 0;
  a016=arg[0]? arg[0][11] : 0;
  a017=(a015*a016);
  a018=arg[0]? arg[0][4] : 0;
  a019=arg[2]? arg[2][1] : 0;
  a018=(a018-a019);
  a019=(a003*a008);
  a020=-2.;
  a021=(a020*a004);
  a022=(a021*a006);
  a022=(a019+a022);
  a023=(a018*a022);
  a024=arg[0]? arg[0][3] : 0;
  a025=arg[2]? arg[2][0] : 0;
  a024=(a024-a025);
  a025=(a024*a009);
  a023=(a023-a025);
  a026=arg[0]? arg[0][5] : 0;
  a027=arg[2]? arg[2][2] : 0;
  a026=(a026-a027);
  a027=casadi_sq(a004);
  a027=(2.*a027);
  a028=-1.;
  a029=casadi_sq(a008);
  a029=(2.*a029);
  a028=(a028+a029);
  a029=(a027+a028);
  a030=(a026*a029);
  a023=(a023+a030);
  a030=(a017+a023);
  a031=arg[3]? arg[3][11] : 0;
  a032=arg[0]? arg[0][10] : 0;
  a033=(a031*a032);
  a030=(a030-a033);
  a034=casadi_fabs(a030);
  a035=arg[3]? arg[3][29] : 0;
  a034=(a034/a035);
  a034=(a001-a034);
  a036=(a000<=a034);
  a037=(a034<=a000);
  a037=(a037+a036);
  a036=(a036/a037);
  a030=casadi_sign(a030);
  a037=(a030*a009);
  a037=(a037/a035);
  a037=(a036*a037);
  a037=(a014*a037);
  a038=arg[3]? arg[3][32] : 0;
  a039=(a038*a010);
  a040=(a039*a009);
  a037=(a037-a040);
  a040=(a009*a037);
  a041=arg[0]? arg[0][14] : 0;
  a042=casadi_fabs(a041);
  a043=(a041*a042);
  a044=(a043*a013);
  a045=arg[3]? arg[3][8] : 0;
  a046=(a045*a016);
  a047=(a023+a046);
  a048=arg[3]? arg[3][12] : 0;
  a049=(a048*a032);
  a047=(a047-a049);
  a050=casadi_fabs(a047);
  a050=(a050/a035);
  a050=(a001-a050);
  a051=(a000<=a050);
  a052=(a050<=a000);
  a052=(a052+a051);
  a051=(a051/a052);
  a047=casadi_sign(a047);
  a052=(a047*a009);
  a052=(a052/a035);
  a052=(a051*a052);
  a052=(a044*a052);
  a053=(a038*a041);
  a054=(a053*a009);
  a052=(a052-a054);
  a054=(a009*a052);
  a040=(a040+a054);
  a054=arg[0]? arg[0][15] : 0;
  a055=casadi_fabs(a054);
  a056=(a055*a013);
  a057=(a056*a054);
  a058=arg[3]? arg[3][9] : 0;
  a059=(a058*a016);
  a060=(a023+a059);
  a061=arg[3]? arg[3][13] : 0;
  a062=(a061*a032);
  a060=(a060-a062);
  a063=casadi_fabs(a060);
  a063=(a063/a035);
  a063=(a001-a063);
  a064=(a000<=a063);
  a065=(a063<=a000);
  a065=(a065+a064);
  a064=(a064/a065);
  a060=casadi_sign(a060);
  a065=(a060*a009);
  a065=(a065/a035);
  a065=(a064*a065);
  a065=(a057*a065);
  a066=(a038*a054);
  a067=(a066*a009);
  a065=(a065-a067);
  a067=(a009*a065);
  a040=(a040+a067);
  a067=arg[0]? arg[0][16] : 0;
  a068=casadi_fabs(a067);
  a069=(a068*a013);
  a070=(a069*a067);
  a071=arg[3]? arg[3][10] : 0;
  a072=(a071*a016);
  a023=(a023+a072);
  a073=arg[3]? arg[3][14] : 0;
  a074=(a073*a032);
  a023=(a023-a074);
  a075=casadi_fabs(a023);
  a075=(a075/a035);
  a075=(a001-a075);
  a076=(a000<=a075);
  a077=(a075<=a000);
  a077=(a077+a076);
  a076=(a076/a077);
  a023=casadi_sign(a023);
  a077=(a023*a009);
  a077=(a077/a035);
  a077=(a076*a077);
  a077=(a070*a077);
  a078=(a038*a067);
  a079=(a078*a009);
  a077=(a077-a079);
  a079=(a009*a077);
  a040=(a040+a079);
  a027=(a001-a027);
  a079=casadi_sq(a006);
  a079=(2.*a079);
  a027=(a027-a079);
  a080=arg[3]? arg[3][33] : 0;
  a081=1.0000000000000001e-18;
  a082=arg[3]? arg[3][19] : 0;
  a083=arg[0]? arg[0][12] : 0;
  a084=(a082*a083);
  a085=arg[3]? arg[3][21] : 0;
  a086=(a085*a032);
  a084=(a084-a086);
  a086=(2.*a008);
  a087=(a086*a004);
  a088=(a003*a006);
  a089=(a087-a088);
  a090=(a089*a024);
  a079=(a079+a028);
  a028=(a018*a079);
  a090=(a090-a028);
  a028=(a007*a004);
  a019=(a019+a028);
  a028=(a026*a019);
  a090=(a090+a028);
  a028=(a084+a090);
  a091=casadi_sq(a028);
  a081=(a081+a091);
  a091=(a018*a022);
  a025=(a025-a091);
  a091=(a026*a029);
  a025=(a025-a091);
  a091=(a082*a016);
  a092=(a025-a091);
  a093=arg[3]? arg[3][20] : 0;
  a094=(a093*a032);
  a092=(a092+a094);
  a095=casadi_sq(a092);
  a081=(a081+a095);
  a095=(a024*a027);
  a088=(a088+a087);
  a087=(a018*a088);
  a095=(a095+a087);
  a087=(2.*a008);
  a096=(a087*a006);
  a096=(a096-a005);
  a005=(a026*a096);
  a095=(a095+a005);
  a005=(a093*a083);
  a097=(a095-a005);
  a098=(a085*a016);
  a097=(a097+a098);
  a099=casadi_sq(a097);
  a081=(a081+a099);
  a081=sqrt(a081);
  a099=(a081*a027);
  a100=(2.*a028);
  a101=(a100*a089);
  a102=(2.*a092);
  a103=(a102*a009);
  a101=(a101+a103);
  a103=(2.*a097);
  a104=(a103*a027);
  a101=(a101+a104);
  a104=(2.*a081);
  a101=(a101/a104);
  a105=(a097*a101);
  a099=(a099+a105);
  a099=(a080*a099);
  a105=(a027*a099);
  a040=(a040-a105);
  a105=arg[3]? arg[3][34] : 0;
  a106=(a081*a089);
  a107=(a028*a101);
  a106=(a106+a107);
  a106=(a105*a106);
  a107=(a089*a106);
  a040=(a040-a107);
  a107=arg[3]? arg[3][35] : 0;
  a108=(a081*a009);
  a101=(a092*a101);
  a108=(a108+a101);
  a108=(a107*a108);
  a101=(a009*a108);
  a040=(a040-a101);
  a101=arg[3]? arg[3][31] : 0;
  a109=(a101*a010);
  a110=(a109*a089);
  a111=(a089*a110);
  a040=(a040-a111);
  a111=(a101*a041);
  a112=(a111*a089);
  a113=(a089*a112);
  a040=(a040-a113);
  a113=(a101*a054);
  a114=(a113*a089);
  a115=(a089*a114);
  a040=(a040-a115);
  a115=(a101*a067);
  a116=(a115*a089);
  a117=(a089*a116);
  a040=(a040-a117);
  a117=(a109*a027);
  a118=(a027*a117);
  a040=(a040-a118);
  a118=(a111*a027);
  a119=(a027*a118);
  a040=(a040-a119);
  a119=(a113*a027);
  a120=(a027*a119);
  a040=(a040-a120);
  a120=(a115*a027);
  a121=(a027*a120);
  a040=(a040-a121);
  a121=arg[3]? arg[3][0] : 0;
  a040=(a040/a121);
  a122=arg[3]? arg[3][5] : 0;
  a123=(a082*a121);
  a124=(a123*a085);
  a122=(a122+a124);
  a124=arg[3]? arg[3][4] : 0;
  a123=(a123*a093);
  a124=(a124+a123);
  a123=(a122*a124);
  a125=arg[3]? arg[3][6] : 0;
  a126=(a093*a085);
  a126=(a126*a121);
  a125=(a125+a126);
  a126=arg[3]? arg[3][1] : 0;
  a127=casadi_sq(a093);
  a128=casadi_sq(a085);
  a129=(a127+a128);
  a129=(a121*a129);
  a126=(a126-a129);
  a129=(a125*a126);
  a123=(a123-a129);
  a129=arg[3]? arg[3][15] : 0;
  a130=(a085-a129);
  a131=(a130*a117);
  a132=(a082-a015);
  a133=(a132*a037);
  a131=(a131+a133);
  a133=arg[3]? arg[3][16] : 0;
  a134=(a085-a133);
  a135=(a134*a118);
  a131=(a131+a135);
  a135=(a082-a045);
  a136=(a135*a052);
  a131=(a131+a136);
  a136=arg[3]? arg[3][17] : 0;
  a137=(a085-a136);
  a138=(a137*a119);
  a131=(a131+a138);
  a138=(a082-a058);
  a139=(a138*a065);
  a131=(a131+a139);
  a139=arg[3]? arg[3][18] : 0;
  a140=(a085-a139);
  a141=(a140*a120);
  a131=(a131+a141);
  a141=(a082-a071);
  a142=(a141*a077);
  a131=(a131+a142);
  a142=(a123*a131);
  a143=(a125*a124);
  a144=arg[3]? arg[3][2] : 0;
  a145=casadi_sq(a082);
  a128=(a145+a128);
  a128=(a121*a128);
  a144=(a144-a128);
  a128=(a122*a144);
  a143=(a143-a128);
  a128=(a093-a031);
  a146=(a128*a037);
  a147=(a130*a110);
  a146=(a146+a147);
  a147=(a093-a048);
  a148=(a147*a052);
  a146=(a146+a148);
  a148=(a134*a112);
  a146=(a146+a148);
  a148=(a093-a061);
  a149=(a148*a065);
  a146=(a146+a149);
  a149=(a137*a114);
  a146=(a146+a149);
  a149=(a093-a073);
  a150=(a149*a077);
  a146=(a146+a150);
  a150=(a140*a116);
  a146=(a146+a150);
  a150=(a143*a146);
  a142=(a142-a150);
  a150=(a144*a126);
  a151=casadi_sq(a124);
  a150=(a150-a151);
  a152=(a132*a110);
  a153=(a135*a112);
  a152=(a152+a153);
  a153=(a138*a114);
  a152=(a152+a153);
  a153=(a141*a116);
  a152=(a152+a153);
  a153=(a128*a117);
  a152=(a152-a153);
  a153=(a147*a118);
  a152=(a152-a153);
  a153=(a148*a119);
  a152=(a152-a153);
  a153=(a149*a120);
  a152=(a152-a153);
  a153=(a150*a152);
  a142=(a142+a153);
  a153=arg[3]? arg[3][3] : 0;
  a145=(a145+a127);
  a145=(a121*a145);
  a153=(a153-a145);
  a145=(a153*a144);
  a145=(a145*a126);
  a127=(a153*a151);
  a154=casadi_sq(a122);
  a155=(a154*a144);
  a127=(a127+a155);
  a155=casadi_sq(a125);
  a156=(a155*a126);
  a127=(a127+a156);
  a156=4.;
  a157=arg[3]? arg[3][24] : 0;
  a158=(a156*a157);
  a151=(a158*a151);
  a127=(a127+a151);
  a145=(a145-a127);
  a127=(2.*a122);
  a127=(a127*a125);
  a127=(a127*a124);
  a145=(a145+a127);
  a127=(a156*a144);
  a127=(a127*a126);
  a127=(a127*a157);
  a145=(a145+a127);
  a142=(a142/a145);
  a127=(a082*a142);
  a151=(a143*a152);
  a159=(a122*a125);
  a160=(a153*a124);
  a159=(a159-a160);
  a160=(a158*a124);
  a159=(a159-a160);
  a160=(a159*a131);
  a151=(a151+a160);
  a160=(a153*a144);
  a160=(a160-a155);
  a155=(a144*a158);
  a160=(a160+a155);
  a155=(a160*a146);
  a151=(a151-a155);
  a155=(a151/a145);
  a161=(a085*a155);
  a127=(a127-a161);
  a161=(a089*a127);
  a151=(a151/a145);
  a151=(a093*a151);
  a152=(a123*a152);
  a146=(a159*a146);
  a152=(a152-a146);
  a146=(a153*a126);
  a146=(a146-a154);
  a154=(a126*a158);
  a146=(a146+a154);
  a131=(a146*a131);
  a152=(a152+a131);
  a131=(a152/a145);
  a154=(a082*a131);
  a151=(a151-a154);
  a154=(a009*a151);
  a161=(a161+a154);
  a152=(a152/a145);
  a152=(a085*a152);
  a154=(a093*a142);
  a152=(a152-a154);
  a154=(a027*a152);
  a161=(a161+a154);
  a040=(a040-a161);
  if (res[0]!=0) res[0][54]=a040;
  a040=(a079*a127);
  a161=(a022*a151);
  a040=(a040+a161);
  a161=(a088*a152);
  a040=(a040-a161);
  a161=(a079*a106);
  a154=(a022*a037);
  a162=(a022*a052);
  a154=(a154+a162);
  a162=(a022*a065);
  a154=(a154+a162);
  a162=(a022*a077);
  a154=(a154+a162);
  a162=(a088*a099);
  a154=(a154+a162);
  a161=(a161-a154);
  a154=(a022*a108);
  a161=(a161+a154);
  a154=(a088*a117);
  a161=(a161-a154);
  a154=(a088*a118);
  a161=(a161-a154);
  a154=(a088*a119);
  a161=(a161-a154);
  a154=(a088*a120);
  a161=(a161-a154);
  a154=(a079*a110);
  a161=(a161+a154);
  a154=(a079*a112);
  a161=(a161+a154);
  a154=(a079*a114);
  a161=(a161+a154);
  a154=(a079*a116);
  a161=(a161+a154);
  a161=(a161/a121);
  a040=(a040+a161);
  if (res[0]!=0) res[0][55]=a040;
  a151=(a029*a151);
  a127=(a019*a127);
  a151=(a151-a127);
  a152=(a096*a152);
  a151=(a151-a152);
  a108=(a029*a108);
  a037=(a029*a037);
  a052=(a029*a052);
  a037=(a037+a052);
  a065=(a029*a065);
  a037=(a037+a065);
  a077=(a029*a077);
  a037=(a037+a077);
  a099=(a096*a099);
  a037=(a037+a099);
  a106=(a019*a106);
  a037=(a037+a106);
  a108=(a108-a037);
  a117=(a096*a117);
  a108=(a108-a117);
  a118=(a096*a118);
  a108=(a108-a118);
  a119=(a096*a119);
  a108=(a108-a119);
  a120=(a096*a120);
  a108=(a108-a120);
  a110=(a019*a110);
  a108=(a108-a110);
  a112=(a019*a112);
  a108=(a108-a112);
  a114=(a019*a114);
  a108=(a108-a114);
  a116=(a019*a116);
  a108=(a108-a116);
  a108=(a108/a121);
  a151=(a151+a108);
  if (res[0]!=0) res[0][56]=a151;
  if (res[0]!=0) res[0][57]=a000;
  if (res[0]!=0) res[0][58]=a000;
  if (res[0]!=0) res[0][59]=a000;
  if (res[0]!=0) res[0][60]=a000;
  if (res[0]!=0) res[0][61]=a155;
  if (res[0]!=0) res[0][62]=a131;
  if (res[0]!=0) res[0][63]=a142;
  if (res[0]!=0) res[0][64]=a000;
  if (res[0]!=0) res[0][65]=a000;
  if (res[0]!=0) res[0][66]=a000;
  if (res[0]!=0) res[0][67]=a000;
  if (res[0]!=0) res[0][68]=a000;
  if (res[0]!=0) res[0][69]=a001;
  if (res[0]!=0) res[0][70]=a000;
  a142=(a039*a022);
  a131=(a030*a022);
  a131=(a131/a035);
  a131=(a036*a131);
  a131=(a014*a131);
  a142=(a142-a131);
  a131=(a009*a142);
  a155=(a053*a022);
  a151=(a047*a022);
  a151=(a151/a035);
  a151=(a051*a151);
  a151=(a044*a151);
  a155=(a155-a151);
  a151=(a009*a155);
  a131=(a131+a151);
  a151=(a066*a022);
  a108=(a060*a022);
  a108=(a108/a035);
  a108=(a064*a108);
  a108=(a057*a108);
  a151=(a151-a108);
  a108=(a009*a151);
  a131=(a131+a108);
  a108=(a078*a022);
  a116=(a023*a022);
  a116=(a116/a035);
  a116=(a076*a116);
  a116=(a070*a116);
  a108=(a108-a116);
  a116=(a009*a108);
  a131=(a131+a116);
  a116=(a081*a088);
  a114=(a103*a088);
  a112=(a100*a079);
  a110=(a102*a022);
  a112=(a112+a110);
  a114=(a114-a112);
  a114=(a114/a104);
  a112=(a097*a114);
  a116=(a116+a112);
  a116=(a080*a116);
  a112=(a027*a116);
  a131=(a131-a112);
  a112=(a028*a114);
  a110=(a081*a079);
  a112=(a112-a110);
  a112=(a105*a112);
  a110=(a089*a112);
  a131=(a131-a110);
  a114=(a092*a114);
  a110=(a081*a022);
  a114=(a114-a110);
  a114=(a107*a114);
  a110=(a009*a114);
  a131=(a131-a110);
  a110=(a109*a079);
  a120=(a089*a110);
  a131=(a131+a120);
  a120=(a111*a079);
  a119=(a089*a120);
  a131=(a131+a119);
  a119=(a113*a079);
  a118=(a089*a119);
  a131=(a131+a118);
  a118=(a115*a079);
  a117=(a089*a118);
  a131=(a131+a117);
  a117=(a109*a088);
  a037=(a027*a117);
  a131=(a131-a037);
  a037=(a111*a088);
  a106=(a027*a037);
  a131=(a131-a106);
  a106=(a113*a088);
  a099=(a027*a106);
  a131=(a131-a099);
  a099=(a115*a088);
  a077=(a027*a099);
  a131=(a131-a077);
  a131=(a131/a121);
  a077=(a130*a117);
  a065=(a132*a142);
  a077=(a077+a065);
  a065=(a134*a037);
  a077=(a077+a065);
  a065=(a135*a155);
  a077=(a077+a065);
  a065=(a137*a106);
  a077=(a077+a065);
  a065=(a138*a151);
  a077=(a077+a065);
  a065=(a140*a099);
  a077=(a077+a065);
  a065=(a141*a108);
  a077=(a077+a065);
  a065=(a123*a077);
  a052=(a130*a110);
  a152=(a128*a142);
  a052=(a052-a152);
  a152=(a147*a155);
  a052=(a052-a152);
  a152=(a134*a120);
  a052=(a052+a152);
  a152=(a148*a151);
  a052=(a052-a152);
  a152=(a137*a119);
  a052=(a052+a152);
  a152=(a149*a108);
  a052=(a052-a152);
  a152=(a140*a118);
  a052=(a052+a152);
  a152=(a143*a052);
  a065=(a065+a152);
  a152=(a132*a110);
  a127=(a135*a120);
  a152=(a152+a127);
  a127=(a138*a119);
  a152=(a152+a127);
  a127=(a141*a118);
  a152=(a152+a127);
  a127=(a128*a117);
  a152=(a152+a127);
  a127=(a147*a037);
  a152=(a152+a127);
  a127=(a148*a106);
  a152=(a152+a127);
  a127=(a149*a099);
  a152=(a152+a127);
  a127=(a150*a152);
  a065=(a065-a127);
  a065=(a065/a145);
  a127=(a082*a065);
  a040=(a159*a077);
  a161=(a143*a152);
  a040=(a040-a161);
  a161=(a160*a052);
  a040=(a040+a161);
  a161=(a040/a145);
  a154=(a085*a161);
  a127=(a127-a154);
  a154=(a089*a127);
  a040=(a040/a145);
  a040=(a093*a040);
  a052=(a159*a052);
  a152=(a123*a152);
  a052=(a052-a152);
  a077=(a146*a077);
  a052=(a052+a077);
  a077=(a052/a145);
  a152=(a082*a077);
  a040=(a040-a152);
  a152=(a009*a040);
  a154=(a154+a152);
  a052=(a052/a145);
  a052=(a085*a052);
  a152=(a093*a065);
  a052=(a052-a152);
  a152=(a027*a052);
  a154=(a154+a152);
  a131=(a131-a154);
  if (res[0]!=0) res[0][71]=a131;
  a131=(a079*a127);
  a154=(a022*a040);
  a131=(a131+a154);
  a154=(a088*a052);
  a131=(a131-a154);
  a154=(a079*a112);
  a152=(a022*a142);
  a162=(a022*a155);
  a152=(a152+a162);
  a162=(a022*a151);
  a152=(a152+a162);
  a162=(a022*a108);
  a152=(a152+a162);
  a162=(a088*a116);
  a152=(a152+a162);
  a154=(a154-a152);
  a152=(a022*a114);
  a154=(a154+a152);
  a152=(a088*a117);
  a154=(a154-a152);
  a152=(a088*a037);
  a154=(a154-a152);
  a152=(a088*a106);
  a154=(a154-a152);
  a152=(a088*a099);
  a154=(a154-a152);
  a152=(a079*a110);
  a154=(a154-a152);
  a152=(a079*a120);
  a154=(a154-a152);
  a152=(a079*a119);
  a154=(a154-a152);
  a152=(a079*a118);
  a154=(a154-a152);
  a154=(a154/a121);
  a131=(a131+a154);
  if (res[0]!=0) res[0][72]=a131;
  a040=(a029*a040);
  a127=(a019*a127);
  a040=(a040-a127);
  a052=(a096*a052);
  a040=(a040-a052);
  a114=(a029*a114);
  a142=(a029*a142);
  a155=(a029*a155);
  a142=(a142+a155);
  a151=(a029*a151);
  a142=(a142+a151);
  a108=(a029*a108);
  a142=(a142+a108);
  a116=(a096*a116);
  a142=(a142+a116);
  a112=(a019*a112);
  a142=(a142+a112);
  a114=(a114-a142);
  a117=(a096*a117);
  a114=(a114-a117);
  a037=(a096*a037);
  a114=(a114-a037);
  a106=(a096*a106);
  a114=(a114-a106);
  a099=(a096*a099);
  a114=(a114-a099);
  a110=(a019*a110);
  a114=(a114+a110);
  a120=(a019*a120);
  a114=(a114+a120);
  a119=(a019*a119);
  a114=(a114+a119);
  a118=(a019*a118);
  a114=(a114+a118);
  a114=(a114/a121);
  a040=(a040+a114);
  if (res[0]!=0) res[0][73]=a040;
  if (res[0]!=0) res[0][74]=a000;
  if (res[0]!=0) res[0][75]=a000;
  if (res[0]!=0) res[0][76]=a000;
  if (res[0]!=0) res[0][77]=a000;
  if (res[0]!=0) res[0][78]=a161;
  if (res[0]!=0) res[0][79]=a077;
  if (res[0]!=0) res[0][80]=a065;
  if (res[0]!=0) res[0][81]=a000;
  if (res[0]!=0) res[0][82]=a000;
  if (res[0]!=0) res[0][83]=a000;
  if (res[0]!=0) res[0][84]=a000;
  if (res[0]!=0) res[0][85]=a000;
  if (res[0]!=0) res[0][86]=a000;
  if (res[0]!=0) res[0][87]=a001;
  a001=(a039*a029);
  a065=(a030*a029);
  a065=(a065/a035);
  a065=(a036*a065);
  a065=(a014*a065);
  a001=(a001-a065);
  a065=(a009*a001);
  a077=(a053*a029);
  a161=(a047*a029);
  a161=(a161/a035);
  a161=(a051*a161);
  a161=(a044*a161);
  a077=(a077-a161);
  a161=(a009*a077);
  a065=(a065+a161);
  a161=(a066*a029);
  a040=(a060*a029);
  a040=(a040/a035);
  a040=(a064*a040);
  a040=(a057*a040);
  a161=(a161-a040);
  a040=(a009*a161);
  a065=(a065+a040);
  a040=(a078*a029);
  a114=(a023*a029);
  a114=(a114/a035);
  a114=(a076*a114);
  a114=(a070*a114);
  a040=(a040-a114);
  a114=(a009*a040);
  a065=(a065+a114);
  a114=(a081*a096);
  a118=(a100*a019);
  a119=(a102*a029);
  a118=(a118-a119);
  a119=(a103*a096);
  a118=(a118+a119);
  a118=(a118/a104);
  a119=(a097*a118);
  a114=(a114+a119);
  a114=(a080*a114);
  a119=(a027*a114);
  a065=(a065-a119);
  a119=(a081*a019);
  a120=(a028*a118);
  a119=(a119+a120);
  a119=(a105*a119);
  a120=(a089*a119);
  a065=(a065-a120);
  a118=(a092*a118);
  a120=(a081*a029);
  a118=(a118-a120);
  a118=(a107*a118);
  a120=(a009*a118);
  a065=(a065-a120);
  a120=(a109*a019);
  a110=(a089*a120);
  a065=(a065-a110);
  a110=(a111*a019);
  a099=(a089*a110);
  a065=(a065-a099);
  a099=(a113*a019);
  a106=(a089*a099);
  a065=(a065-a106);
  a106=(a115*a019);
  a037=(a089*a106);
  a065=(a065-a037);
  a037=(a109*a096);
  a117=(a027*a037);
  a065=(a065-a117);
  a117=(a111*a096);
  a142=(a027*a117);
  a065=(a065-a142);
  a142=(a113*a096);
  a112=(a027*a142);
  a065=(a065-a112);
  a112=(a115*a096);
  a116=(a027*a112);
  a065=(a065-a116);
  a065=(a065/a121);
  a116=(a130*a037);
  a108=(a132*a001);
  a116=(a116+a108);
  a108=(a134*a117);
  a116=(a116+a108);
  a108=(a135*a077);
  a116=(a116+a108);
  a108=(a137*a142);
  a116=(a116+a108);
  a108=(a138*a161);
  a116=(a116+a108);
  a108=(a140*a112);
  a116=(a116+a108);
  a108=(a141*a040);
  a116=(a116+a108);
  a108=(a123*a116);
  a151=(a128*a001);
  a155=(a130*a120);
  a151=(a151+a155);
  a155=(a147*a077);
  a151=(a151+a155);
  a155=(a134*a110);
  a151=(a151+a155);
  a155=(a148*a161);
  a151=(a151+a155);
  a155=(a137*a099);
  a151=(a151+a155);
  a155=(a149*a040);
  a151=(a151+a155);
  a155=(a140*a106);
  a151=(a151+a155);
  a155=(a143*a151);
  a108=(a108-a155);
  a155=(a132*a120);
  a052=(a135*a110);
  a155=(a155+a052);
  a052=(a138*a099);
  a155=(a155+a052);
  a052=(a141*a106);
  a155=(a155+a052);
  a052=(a128*a037);
  a155=(a155-a052);
  a052=(a147*a117);
  a155=(a155-a052);
  a052=(a148*a142);
  a155=(a155-a052);
  a052=(a149*a112);
  a155=(a155-a052);
  a052=(a150*a155);
  a108=(a108+a052);
  a108=(a108/a145);
  a052=(a082*a108);
  a127=(a143*a155);
  a131=(a159*a116);
  a127=(a127+a131);
  a131=(a160*a151);
  a127=(a127-a131);
  a131=(a127/a145);
  a154=(a085*a131);
  a052=(a052-a154);
  a154=(a089*a052);
  a127=(a127/a145);
  a127=(a093*a127);
  a155=(a123*a155);
  a151=(a159*a151);
  a155=(a155-a151);
  a116=(a146*a116);
  a155=(a155+a116);
  a116=(a155/a145);
  a151=(a082*a116);
  a127=(a127-a151);
  a151=(a009*a127);
  a154=(a154+a151);
  a155=(a155/a145);
  a155=(a085*a155);
  a151=(a093*a108);
  a155=(a155-a151);
  a151=(a027*a155);
  a154=(a154+a151);
  a065=(a065-a154);
  if (res[0]!=0) res[0][88]=a065;
  a065=(a079*a052);
  a154=(a022*a127);
  a065=(a065+a154);
  a154=(a088*a155);
  a065=(a065-a154);
  a154=(a079*a119);
  a151=(a022*a001);
  a152=(a022*a077);
  a151=(a151+a152);
  a152=(a022*a161);
  a151=(a151+a152);
  a152=(a022*a040);
  a151=(a151+a152);
  a152=(a088*a114);
  a151=(a151+a152);
  a154=(a154-a151);
  a151=(a022*a118);
  a154=(a154+a151);
  a151=(a088*a037);
  a154=(a154-a151);
  a151=(a088*a117);
  a154=(a154-a151);
  a151=(a088*a142);
  a154=(a154-a151);
  a151=(a088*a112);
  a154=(a154-a151);
  a151=(a079*a120);
  a154=(a154+a151);
  a151=(a079*a110);
  a154=(a154+a151);
  a151=(a079*a099);
  a154=(a154+a151);
  a151=(a079*a106);
  a154=(a154+a151);
  a154=(a154/a121);
  a065=(a065+a154);
  if (res[0]!=0) res[0][89]=a065;
  a127=(a029*a127);
  a052=(a019*a052);
  a127=(a127-a052);
  a155=(a096*a155);
  a127=(a127-a155);
  a118=(a029*a118);
  a001=(a029*a001);
  a077=(a029*a077);
  a001=(a001+a077);
  a161=(a029*a161);
  a001=(a001+a161);
  a040=(a029*a040);
  a001=(a001+a040);
  a114=(a096*a114);
  a001=(a001+a114);
  a119=(a019*a119);
  a001=(a001+a119);
  a118=(a118-a001);
  a037=(a096*a037);
  a118=(a118-a037);
  a117=(a096*a117);
  a118=(a118-a117);
  a142=(a096*a142);
  a118=(a118-a142);
  a112=(a096*a112);
  a118=(a118-a112);
  a120=(a019*a120);
  a118=(a118-a120);
  a110=(a019*a110);
  a118=(a118-a110);
  a099=(a019*a099);
  a118=(a118-a099);
  a106=(a019*a106);
  a118=(a118-a106);
  a118=(a118/a121);
  a127=(a127+a118);
  if (res[0]!=0) res[0][90]=a127;
  if (res[0]!=0) res[0][91]=a000;
  if (res[0]!=0) res[0][92]=a000;
  if (res[0]!=0) res[0][93]=a000;
  if (res[0]!=0) res[0][94]=a000;
  if (res[0]!=0) res[0][95]=a131;
  if (res[0]!=0) res[0][96]=a116;
  if (res[0]!=0) res[0][97]=a108;
  if (res[0]!=0) res[0][98]=a000;
  if (res[0]!=0) res[0][99]=a000;
  if (res[0]!=0) res[0][100]=a000;
  if (res[0]!=0) res[0][101]=a000;
  if (res[0]!=0) res[0][102]=a000;
  if (res[0]!=0) res[0][103]=a000;
  if (res[0]!=0) res[0][104]=a000;
  a034=casadi_fmax(a000,a034);
  a108=(a014*a034);
  a033=(a033+a025);
  a033=(a033-a017);
  a017=(a039*a033);
  a108=(a108-a017);
  a017=(2.*a004);
  a116=(a108*a017);
  a131=(2.*a008);
  a127=(a018*a131);
  a118=(a024*a017);
  a127=(a127-a118);
  a106=(a030*a127);
  a106=(a106/a035);
  a106=(a036*a106);
  a106=(a014*a106);
  a099=(a018*a131);
  a118=(a118-a099);
  a099=(a039*a118);
  a106=(a106+a099);
  a099=(a009*a106);
  a116=(a116-a099);
  a050=casadi_fmax(a000,a050);
  a099=(a044*a050);
  a049=(a025+a049);
  a049=(a049-a046);
  a046=(a053*a049);
  a099=(a099-a046);
  a046=(a099*a017);
  a110=(a047*a127);
  a110=(a110/a035);
  a110=(a051*a110);
  a110=(a044*a110);
  a120=(a053*a118);
  a110=(a110+a120);
  a120=(a009*a110);
  a046=(a046-a120);
  a116=(a116+a046);
  a063=casadi_fmax(a000,a063);
  a046=(a057*a063);
  a062=(a025+a062);
  a062=(a062-a059);
  a059=(a066*a062);
  a046=(a046-a059);
  a059=(a046*a017);
  a120=(a060*a127);
  a120=(a120/a035);
  a120=(a064*a120);
  a120=(a057*a120);
  a112=(a066*a118);
  a120=(a120+a112);
  a112=(a009*a120);
  a059=(a059-a112);
  a116=(a116+a059);
  a075=casadi_fmax(a000,a075);
  a059=(a070*a075);
  a025=(a025+a074);
  a025=(a025-a072);
  a072=(a078*a025);
  a059=(a059-a072);
  a072=(a059*a017);
  a127=(a023*a127);
  a127=(a127/a035);
  a127=(a076*a127);
  a127=(a070*a127);
  a074=(a078*a118);
  a127=(a127+a074);
  a074=(a009*a127);
  a072=(a072-a074);
  a116=(a116+a072);
  a072=(2.*a006);
  a074=(a018*a072);
  a112=(a026*a017);
  a074=(a074-a112);
  a112=(a081*a074);
  a142=(a026*a131);
  a117=(a024*a072);
  a142=(a142-a117);
  a117=(a100*a142);
  a037=(a102*a118);
  a117=(a117+a037);
  a037=(a103*a074);
  a117=(a117+a037);
  a117=(a117/a104);
  a037=(a097*a117);
  a112=(a112+a037);
  a112=(a080*a112);
  a037=(a027*a112);
  a116=(a116-a037);
  a037=(a081*a142);
  a001=(a028*a117);
  a037=(a037+a001);
  a037=(a105*a037);
  a001=(a089*a037);
  a119=(a028*a081);
  a119=(a119*a105);
  a114=(a119*a072);
  a001=(a001-a114);
  a116=(a116-a001);
  a118=(a081*a118);
  a117=(a092*a117);
  a118=(a118+a117);
  a118=(a107*a118);
  a117=(a009*a118);
  a001=(a092*a081);
  a001=(a001*a107);
  a114=(a001*a017);
  a117=(a117+a114);
  a116=(a116-a117);
  a117=(a109*a142);
  a114=(a089*a117);
  a040=(a015*a083);
  a040=(a090+a040);
  a161=(a129*a032);
  a040=(a040-a161);
  a161=(a109*a040);
  a077=(a161*a072);
  a114=(a114-a077);
  a116=(a116-a114);
  a114=(a111*a142);
  a077=(a089*a114);
  a155=(a045*a083);
  a155=(a090+a155);
  a052=(a133*a032);
  a155=(a155-a052);
  a052=(a111*a155);
  a065=(a052*a072);
  a077=(a077-a065);
  a116=(a116-a077);
  a077=(a113*a142);
  a065=(a089*a077);
  a154=(a058*a083);
  a154=(a090+a154);
  a151=(a136*a032);
  a154=(a154-a151);
  a151=(a113*a154);
  a152=(a151*a072);
  a065=(a065-a152);
  a116=(a116-a065);
  a142=(a115*a142);
  a065=(a089*a142);
  a152=(a071*a083);
  a090=(a090+a152);
  a152=(a139*a032);
  a090=(a090-a152);
  a152=(a115*a090);
  a162=(a152*a072);
  a065=(a065-a162);
  a116=(a116-a065);
  a065=(a109*a074);
  a162=(a027*a065);
  a116=(a116-a162);
  a162=(a111*a074);
  a163=(a027*a162);
  a116=(a116-a163);
  a163=(a113*a074);
  a164=(a027*a163);
  a116=(a116-a164);
  a074=(a115*a074);
  a164=(a027*a074);
  a116=(a116-a164);
  a116=(a116/a121);
  a164=(a130*a065);
  a165=(a132*a106);
  a164=(a164-a165);
  a165=(a134*a162);
  a164=(a164+a165);
  a165=(a135*a110);
  a164=(a164-a165);
  a165=(a137*a163);
  a164=(a164+a165);
  a165=(a138*a120);
  a164=(a164-a165);
  a165=(a140*a074);
  a164=(a164+a165);
  a165=(a141*a127);
  a164=(a164-a165);
  a165=(a123*a164);
  a166=(a128*a106);
  a167=(a130*a117);
  a166=(a166-a167);
  a167=(a147*a110);
  a166=(a166+a167);
  a167=(a134*a114);
  a166=(a166-a167);
  a167=(a148*a120);
  a166=(a166+a167);
  a167=(a137*a077);
  a166=(a166-a167);
  a167=(a149*a127);
  a166=(a166+a167);
  a167=(a140*a142);
  a166=(a166-a167);
  a167=(a143*a166);
  a165=(a165+a167);
  a167=(a132*a117);
  a168=(a135*a114);
  a167=(a167+a168);
  a168=(a138*a077);
  a167=(a167+a168);
  a168=(a141*a142);
  a167=(a167+a168);
  a168=(a128*a065);
  a167=(a167-a168);
  a168=(a147*a162);
  a167=(a167-a168);
  a168=(a148*a163);
  a167=(a167-a168);
  a168=(a149*a074);
  a167=(a167-a168);
  a168=(a150*a167);
  a165=(a165+a168);
  a165=(a165/a145);
  a168=(a082*a165);
  a169=(a143*a167);
  a170=(a159*a164);
  a169=(a169+a170);
  a170=(a160*a166);
  a169=(a169+a170);
  a170=(a169/a145);
  a171=(a085*a170);
  a168=(a168-a171);
  a171=(a089*a168);
  a098=(a098-a005);
  a005=(a098*a083);
  a172=(a129*a016);
  a172=(a095+a172);
  a173=(a031*a083);
  a172=(a172-a173);
  a173=(a109*a172);
  a174=(a173*a130);
  a175=(a132*a108);
  a174=(a174+a175);
  a175=(a133*a016);
  a175=(a095+a175);
  a176=(a048*a083);
  a175=(a175-a176);
  a176=(a111*a175);
  a177=(a176*a134);
  a174=(a174+a177);
  a177=(a135*a099);
  a174=(a174+a177);
  a177=(a136*a016);
  a177=(a095+a177);
  a178=(a061*a083);
  a177=(a177-a178);
  a178=(a113*a177);
  a179=(a178*a137);
  a174=(a174+a179);
  a179=(a138*a046);
  a174=(a174+a179);
  a179=(a139*a016);
  a095=(a095+a179);
  a179=(a073*a083);
  a095=(a095-a179);
  a179=(a115*a095);
  a180=(a179*a140);
  a174=(a174+a180);
  a180=(a141*a059);
  a174=(a174+a180);
  a180=(a153*a083);
  a181=(a122*a032);
  a180=(a180+a181);
  a181=(a125*a016);
  a180=(a180+a181);
  a181=(a158*a083);
  a180=(a180+a181);
  a181=(a180*a032);
  a174=(a174+a181);
  a181=(a157*a032);
  a182=(a181*a010);
  a174=(a174+a182);
  a182=(a181*a041);
  a174=(a174+a182);
  a182=(a122*a083);
  a183=(a126*a032);
  a182=(a182+a183);
  a183=(a124*a016);
  a182=(a182+a183);
  a183=(a182*a083);
  a174=(a174-a183);
  a183=(a181*a054);
  a174=(a174-a183);
  a183=(a181*a067);
  a174=(a174-a183);
  a183=(a123*a174);
  a184=(a144*a016);
  a185=(a125*a083);
  a184=(a184+a185);
  a185=(a124*a032);
  a184=(a184+a185);
  a185=(a184*a083);
  a186=(a128*a108);
  a185=(a185-a186);
  a186=(a161*a130);
  a185=(a185-a186);
  a186=(a147*a099);
  a185=(a185-a186);
  a186=(a052*a134);
  a185=(a185-a186);
  a186=(a148*a046);
  a185=(a185-a186);
  a186=(a151*a137);
  a185=(a185-a186);
  a186=(a149*a059);
  a185=(a185-a186);
  a186=(a152*a140);
  a185=(a185-a186);
  a186=(a180*a016);
  a185=(a185-a186);
  a186=(a157*a016);
  a187=(a186*a010);
  a185=(a185-a187);
  a187=(a186*a041);
  a185=(a185-a187);
  a187=(a157*a054);
  a188=(a187*a016);
  a185=(a185+a188);
  a188=(a157*a067);
  a189=(a188*a016);
  a185=(a185+a189);
  a189=(a143*a185);
  a183=(a183+a189);
  a189=(a182*a016);
  a190=(a132*a161);
  a189=(a189+a190);
  a190=(a135*a052);
  a189=(a189+a190);
  a190=(a138*a151);
  a189=(a189+a190);
  a190=(a141*a152);
  a189=(a189+a190);
  a190=(a184*a032);
  a189=(a189-a190);
  a190=arg[3]? arg[3][23] : 0;
  a012=(a012*a190);
  a189=(a189-a012);
  a043=(a043*a190);
  a189=(a189-a043);
  a043=(a128*a173);
  a189=(a189-a043);
  a043=(a147*a176);
  a189=(a189-a043);
  a043=(a148*a178);
  a189=(a189-a043);
  a043=(a149*a179);
  a189=(a189-a043);
  a055=(a055*a190);
  a043=(a055*a054);
  a189=(a189+a043);
  a068=(a068*a190);
  a043=(a068*a067);
  a189=(a189+a043);
  a043=(a189*a150);
  a183=(a183+a043);
  a183=(a183/a145);
  a043=(a183*a082);
  a005=(a005+a043);
  a043=(a189*a143);
  a012=(a174*a159);
  a043=(a043+a012);
  a012=(a185*a160);
  a043=(a043+a012);
  a012=(a043/a145);
  a012=(a012*a085);
  a005=(a005-a012);
  a094=(a094-a091);
  a091=(a094*a032);
  a005=(a005-a091);
  a091=(a005*a072);
  a171=(a171-a091);
  a169=(a169/a145);
  a169=(a093*a169);
  a167=(a123*a167);
  a166=(a159*a166);
  a167=(a167+a166);
  a164=(a146*a164);
  a167=(a167+a164);
  a164=(a167/a145);
  a166=(a082*a164);
  a169=(a169-a166);
  a166=(a009*a169);
  a091=(a084*a032);
  a189=(a189*a123);
  a185=(a185*a159);
  a189=(a189+a185);
  a174=(a174*a146);
  a189=(a189+a174);
  a174=(a189/a145);
  a174=(a174*a082);
  a091=(a091-a174);
  a174=(a098*a016);
  a091=(a091-a174);
  a043=(a043/a145);
  a043=(a043*a093);
  a091=(a091+a043);
  a043=(a091*a017);
  a166=(a166+a043);
  a171=(a171+a166);
  a167=(a167/a145);
  a167=(a085*a167);
  a166=(a093*a165);
  a167=(a167-a166);
  a166=(a027*a167);
  a171=(a171+a166);
  a116=(a116-a171);
  if (res[0]!=0) res[0][105]=a116;
  a116=(a079*a168);
  a171=(a022*a169);
  a166=(a091*a131);
  a171=(a171+a166);
  a116=(a116+a171);
  a171=(a088*a167);
  a166=(a094*a016);
  a043=(a084*a083);
  a166=(a166-a043);
  a183=(a183*a093);
  a166=(a166-a183);
  a189=(a189/a145);
  a189=(a189*a085);
  a166=(a166+a189);
  a189=(a166*a072);
  a171=(a171+a189);
  a116=(a116-a171);
  a171=(a079*a037);
  a189=(a108*a131);
  a183=(a022*a106);
  a189=(a189-a183);
  a183=(a099*a131);
  a043=(a022*a110);
  a183=(a183-a043);
  a189=(a189+a183);
  a183=(a046*a131);
  a043=(a022*a120);
  a183=(a183-a043);
  a189=(a189+a183);
  a183=(a059*a131);
  a043=(a022*a127);
  a183=(a183-a043);
  a189=(a189+a183);
  a183=(a088*a112);
  a043=(a097*a081);
  a043=(a043*a080);
  a174=(a043*a072);
  a183=(a183+a174);
  a189=(a189+a183);
  a171=(a171-a189);
  a189=(a022*a118);
  a183=(a001*a131);
  a189=(a189+a183);
  a171=(a171+a189);
  a189=(a173*a072);
  a183=(a088*a065);
  a189=(a189+a183);
  a171=(a171-a189);
  a189=(a176*a072);
  a183=(a088*a162);
  a189=(a189+a183);
  a171=(a171-a189);
  a189=(a178*a072);
  a183=(a088*a163);
  a189=(a189+a183);
  a171=(a171-a189);
  a072=(a179*a072);
  a189=(a088*a074);
  a072=(a072+a189);
  a171=(a171-a072);
  a072=(a079*a117);
  a171=(a171+a072);
  a072=(a079*a114);
  a171=(a171+a072);
  a072=(a079*a077);
  a171=(a171+a072);
  a072=(a079*a142);
  a171=(a171+a072);
  a171=(a171/a121);
  a116=(a116+a171);
  if (res[0]!=0) res[0][106]=a116;
  a169=(a029*a169);
  a168=(a019*a168);
  a116=(a005*a131);
  a168=(a168+a116);
  a169=(a169-a168);
  a167=(a096*a167);
  a168=(a166*a017);
  a167=(a167-a168);
  a169=(a169-a167);
  a118=(a029*a118);
  a112=(a096*a112);
  a167=(a043*a017);
  a112=(a112-a167);
  a106=(a029*a106);
  a110=(a029*a110);
  a106=(a106+a110);
  a120=(a029*a120);
  a106=(a106+a120);
  a127=(a029*a127);
  a106=(a106+a127);
  a112=(a112-a106);
  a037=(a019*a037);
  a106=(a119*a131);
  a037=(a037+a106);
  a112=(a112+a037);
  a118=(a118-a112);
  a065=(a096*a065);
  a112=(a173*a017);
  a065=(a065-a112);
  a118=(a118-a065);
  a162=(a096*a162);
  a065=(a176*a017);
  a162=(a162-a065);
  a118=(a118-a162);
  a163=(a096*a163);
  a162=(a178*a017);
  a163=(a163-a162);
  a118=(a118-a163);
  a074=(a096*a074);
  a017=(a179*a017);
  a074=(a074-a017);
  a118=(a118-a074);
  a074=(a161*a131);
  a117=(a019*a117);
  a074=(a074+a117);
  a118=(a118-a074);
  a074=(a052*a131);
  a114=(a019*a114);
  a074=(a074+a114);
  a118=(a118-a074);
  a074=(a151*a131);
  a077=(a019*a077);
  a074=(a074+a077);
  a118=(a118-a074);
  a131=(a152*a131);
  a142=(a019*a142);
  a131=(a131+a142);
  a118=(a118-a131);
  a118=(a118/a121);
  a169=(a169+a118);
  if (res[0]!=0) res[0][107]=a169;
  if (res[0]!=0) res[0][108]=a000;
  a169=5.0000000000000000e-01;
  a118=(a169*a032);
  if (res[0]!=0) res[0][109]=a118;
  a131=(a169*a016);
  if (res[0]!=0) res[0][110]=a131;
  a131=(a169*a083);
  if (res[0]!=0) res[0][111]=a131;
  if (res[0]!=0) res[0][112]=a170;
  if (res[0]!=0) res[0][113]=a164;
  if (res[0]!=0) res[0][114]=a165;
  if (res[0]!=0) res[0][115]=a000;
  if (res[0]!=0) res[0][116]=a000;
  if (res[0]!=0) res[0][117]=a000;
  if (res[0]!=0) res[0][118]=a000;
  if (res[0]!=0) res[0][119]=a000;
  if (res[0]!=0) res[0][120]=a000;
  if (res[0]!=0) res[0][121]=a000;
  a165=(a108*a007);
  a164=(a018*a003);
  a170=(a024*a007);
  a164=(a164-a170);
  a131=(a156*a008);
  a142=(a026*a131);
  a164=(a164+a142);
  a142=(a030*a164);
  a142=(a142/a035);
  a142=(a036*a142);
  a142=(a014*a142);
  a074=(a018*a003);
  a170=(a170-a074);
  a074=(a026*a131);
  a170=(a170-a074);
  a074=(a039*a170);
  a142=(a142+a074);
  a074=(a009*a142);
  a165=(a165-a074);
  a074=(a099*a007);
  a077=(a047*a164);
  a077=(a077/a035);
  a077=(a051*a077);
  a077=(a044*a077);
  a114=(a053*a170);
  a077=(a077+a114);
  a114=(a009*a077);
  a074=(a074-a114);
  a165=(a165+a074);
  a074=(a046*a007);
  a114=(a060*a164);
  a114=(a114/a035);
  a114=(a064*a114);
  a114=(a057*a114);
  a117=(a066*a170);
  a114=(a114+a117);
  a117=(a009*a114);
  a074=(a074-a117);
  a165=(a165+a074);
  a074=(a059*a007);
  a164=(a023*a164);
  a164=(a164/a035);
  a164=(a076*a164);
  a164=(a070*a164);
  a117=(a078*a170);
  a164=(a164+a117);
  a117=(a009*a164);
  a074=(a074-a117);
  a165=(a165+a074);
  a074=(2.*a004);
  a117=(a018*a074);
  a017=(2.*a006);
  a163=(a026*a017);
  a117=(a117+a163);
  a163=(a081*a117);
  a162=(a024*a074);
  a065=(a018*a131);
  a162=(a162-a065);
  a065=(a026*a003);
  a162=(a162+a065);
  a065=(a100*a162);
  a112=(a102*a170);
  a065=(a065+a112);
  a112=(a103*a117);
  a065=(a065+a112);
  a065=(a065/a104);
  a112=(a097*a065);
  a163=(a163+a112);
  a163=(a080*a163);
  a112=(a027*a163);
  a165=(a165-a112);
  a112=(a081*a162);
  a037=(a028*a065);
  a112=(a112+a037);
  a112=(a105*a112);
  a037=(a089*a112);
  a106=(a119*a074);
  a037=(a037+a106);
  a165=(a165-a037);
  a170=(a081*a170);
  a065=(a092*a065);
  a170=(a170+a065);
  a170=(a107*a170);
  a065=(a009*a170);
  a037=(a001*a007);
  a065=(a065+a037);
  a165=(a165-a065);
  a065=(a161*a074);
  a037=(a109*a162);
  a106=(a089*a037);
  a065=(a065+a106);
  a165=(a165-a065);
  a065=(a052*a074);
  a106=(a111*a162);
  a127=(a089*a106);
  a065=(a065+a127);
  a165=(a165-a065);
  a065=(a151*a074);
  a127=(a113*a162);
  a120=(a089*a127);
  a065=(a065+a120);
  a165=(a165-a065);
  a065=(a152*a074);
  a162=(a115*a162);
  a120=(a089*a162);
  a065=(a065+a120);
  a165=(a165-a065);
  a065=(a109*a117);
  a120=(a027*a065);
  a165=(a165-a120);
  a120=(a111*a117);
  a110=(a027*a120);
  a165=(a165-a110);
  a110=(a113*a117);
  a167=(a027*a110);
  a165=(a165-a167);
  a117=(a115*a117);
  a167=(a027*a117);
  a165=(a165-a167);
  a165=(a165/a121);
  a167=(a130*a065);
  a168=(a132*a142);
  a167=(a167-a168);
  a168=(a134*a120);
  a167=(a167+a168);
  a168=(a135*a077);
  a167=(a167-a168);
  a168=(a137*a110);
  a167=(a167+a168);
  a168=(a138*a114);
  a167=(a167-a168);
  a168=(a140*a117);
  a167=(a167+a168);
  a168=(a141*a164);
  a167=(a167-a168);
  a168=(a123*a167);
  a116=(a128*a142);
  a171=(a130*a037);
  a116=(a116-a171);
  a171=(a147*a077);
  a116=(a116+a171);
  a171=(a134*a106);
  a116=(a116-a171);
  a171=(a148*a114);
  a116=(a116+a171);
  a171=(a137*a127);
  a116=(a116-a171);
  a171=(a149*a164);
  a116=(a116+a171);
  a171=(a140*a162);
  a116=(a116-a171);
  a171=(a143*a116);
  a168=(a168+a171);
  a171=(a132*a037);
  a072=(a135*a106);
  a171=(a171+a072);
  a072=(a138*a127);
  a171=(a171+a072);
  a072=(a141*a162);
  a171=(a171+a072);
  a072=(a128*a065);
  a171=(a171-a072);
  a072=(a147*a120);
  a171=(a171-a072);
  a072=(a148*a110);
  a171=(a171-a072);
  a072=(a149*a117);
  a171=(a171-a072);
  a072=(a150*a171);
  a168=(a168+a072);
  a168=(a168/a145);
  a072=(a082*a168);
  a189=(a143*a171);
  a183=(a159*a167);
  a189=(a189+a183);
  a183=(a160*a116);
  a189=(a189+a183);
  a183=(a189/a145);
  a174=(a085*a183);
  a072=(a072-a174);
  a174=(a089*a072);
  a185=(a005*a074);
  a174=(a174+a185);
  a189=(a189/a145);
  a189=(a093*a189);
  a171=(a123*a171);
  a116=(a159*a116);
  a171=(a171+a116);
  a167=(a146*a167);
  a171=(a171+a167);
  a167=(a171/a145);
  a116=(a082*a167);
  a189=(a189-a116);
  a116=(a009*a189);
  a185=(a091*a007);
  a116=(a116+a185);
  a174=(a174+a116);
  a171=(a171/a145);
  a171=(a085*a171);
  a116=(a093*a168);
  a171=(a171-a116);
  a116=(a027*a171);
  a174=(a174+a116);
  a165=(a165-a174);
  if (res[0]!=0) res[0][122]=a165;
  a165=(a079*a072);
  a174=(a005*a131);
  a165=(a165+a174);
  a174=(a022*a189);
  a116=(a091*a003);
  a174=(a174+a116);
  a165=(a165+a174);
  a174=(a088*a171);
  a116=(a166*a074);
  a174=(a174+a116);
  a165=(a165-a174);
  a174=(a079*a112);
  a116=(a119*a131);
  a174=(a174+a116);
  a116=(a108*a003);
  a185=(a022*a142);
  a116=(a116-a185);
  a185=(a099*a003);
  a012=(a022*a077);
  a185=(a185-a012);
  a116=(a116+a185);
  a185=(a046*a003);
  a012=(a022*a114);
  a185=(a185-a012);
  a116=(a116+a185);
  a185=(a059*a003);
  a012=(a022*a164);
  a185=(a185-a012);
  a116=(a116+a185);
  a185=(a088*a163);
  a012=(a043*a074);
  a185=(a185+a012);
  a116=(a116+a185);
  a174=(a174-a116);
  a116=(a022*a170);
  a185=(a001*a003);
  a116=(a116+a185);
  a174=(a174+a116);
  a116=(a173*a074);
  a185=(a088*a065);
  a116=(a116+a185);
  a174=(a174-a116);
  a116=(a176*a074);
  a185=(a088*a120);
  a116=(a116+a185);
  a174=(a174-a116);
  a116=(a178*a074);
  a185=(a088*a110);
  a116=(a116+a185);
  a174=(a174-a116);
  a074=(a179*a074);
  a116=(a088*a117);
  a074=(a074+a116);
  a174=(a174-a074);
  a074=(a161*a131);
  a116=(a079*a037);
  a074=(a074+a116);
  a174=(a174+a074);
  a074=(a052*a131);
  a116=(a079*a106);
  a074=(a074+a116);
  a174=(a174+a074);
  a074=(a151*a131);
  a116=(a079*a127);
  a074=(a074+a116);
  a174=(a174+a074);
  a074=(a152*a131);
  a116=(a079*a162);
  a074=(a074+a116);
  a174=(a174+a074);
  a174=(a174/a121);
  a165=(a165+a174);
  if (res[0]!=0) res[0][123]=a165;
  a189=(a029*a189);
  a165=(a091*a131);
  a189=(a189+a165);
  a072=(a019*a072);
  a165=(a005*a003);
  a072=(a072+a165);
  a189=(a189-a072);
  a171=(a096*a171);
  a072=(a166*a017);
  a171=(a171+a072);
  a189=(a189-a171);
  a170=(a029*a170);
  a171=(a001*a131);
  a170=(a170+a171);
  a171=(a108*a131);
  a142=(a029*a142);
  a171=(a171-a142);
  a142=(a099*a131);
  a077=(a029*a077);
  a142=(a142-a077);
  a171=(a171+a142);
  a142=(a046*a131);
  a114=(a029*a114);
  a142=(a142-a114);
  a171=(a171+a142);
  a131=(a059*a131);
  a164=(a029*a164);
  a131=(a131-a164);
  a171=(a171+a131);
  a163=(a096*a163);
  a131=(a043*a017);
  a163=(a163+a131);
  a171=(a171+a163);
  a112=(a019*a112);
  a163=(a119*a003);
  a112=(a112+a163);
  a171=(a171+a112);
  a170=(a170-a171);
  a171=(a173*a017);
  a065=(a096*a065);
  a171=(a171+a065);
  a170=(a170-a171);
  a171=(a176*a017);
  a120=(a096*a120);
  a171=(a171+a120);
  a170=(a170-a171);
  a171=(a178*a017);
  a110=(a096*a110);
  a171=(a171+a110);
  a170=(a170-a171);
  a017=(a179*a017);
  a117=(a096*a117);
  a017=(a017+a117);
  a170=(a170-a017);
  a017=(a161*a003);
  a037=(a019*a037);
  a017=(a017+a037);
  a170=(a170-a017);
  a017=(a052*a003);
  a106=(a019*a106);
  a017=(a017+a106);
  a170=(a170-a017);
  a017=(a151*a003);
  a127=(a019*a127);
  a017=(a017+a127);
  a170=(a170-a017);
  a017=(a152*a003);
  a162=(a019*a162);
  a017=(a017+a162);
  a170=(a170-a017);
  a170=(a170/a121);
  a189=(a189+a170);
  if (res[0]!=0) res[0][124]=a189;
  a189=(-a118);
  if (res[0]!=0) res[0][125]=a189;
  if (res[0]!=0) res[0][126]=a000;
  a189=(a169*a083);
  a189=(-a189);
  if (res[0]!=0) res[0][127]=a189;
  a189=(a169*a016);
  if (res[0]!=0) res[0][128]=a189;
  if (res[0]!=0) res[0][129]=a183;
  if (res[0]!=0) res[0][130]=a167;
  if (res[0]!=0) res[0][131]=a168;
  if (res[0]!=0) res[0][132]=a000;
  if (res[0]!=0) res[0][133]=a000;
  if (res[0]!=0) res[0][134]=a000;
  if (res[0]!=0) res[0][135]=a000;
  if (res[0]!=0) res[0][136]=a000;
  if (res[0]!=0) res[0][137]=a000;
  if (res[0]!=0) res[0][138]=a000;
  a168=(a108*a003);
  a020=(a020*a006);
  a167=(a018*a020);
  a183=(a024*a003);
  a167=(a167-a183);
  a189=(a156*a004);
  a170=(a026*a189);
  a167=(a167+a170);
  a170=(a030*a167);
  a170=(a170/a035);
  a170=(a036*a170);
  a170=(a014*a170);
  a017=(a018*a020);
  a183=(a183-a017);
  a017=(a026*a189);
  a183=(a183-a017);
  a017=(a039*a183);
  a170=(a170+a017);
  a017=(a009*a170);
  a168=(a168-a017);
  a017=(a099*a003);
  a162=(a047*a167);
  a162=(a162/a035);
  a162=(a051*a162);
  a162=(a044*a162);
  a127=(a053*a183);
  a162=(a162+a127);
  a127=(a009*a162);
  a017=(a017-a127);
  a168=(a168+a017);
  a017=(a046*a003);
  a127=(a060*a167);
  a127=(a127/a035);
  a127=(a064*a127);
  a127=(a057*a127);
  a106=(a066*a183);
  a127=(a127+a106);
  a106=(a009*a127);
  a017=(a017-a106);
  a168=(a168+a017);
  a017=(a059*a003);
  a167=(a023*a167);
  a167=(a167/a035);
  a167=(a076*a167);
  a167=(a070*a167);
  a106=(a078*a183);
  a167=(a167+a106);
  a106=(a009*a167);
  a017=(a017-a106);
  a168=(a168+a017);
  a017=(a018*a086);
  a106=(a024*a189);
  a017=(a017-a106);
  a106=(a026*a003);
  a017=(a017-a106);
  a106=(a081*a017);
  a037=(a024*a086);
  a117=(a026*a007);
  a037=(a037+a117);
  a117=(a100*a037);
  a171=(a102*a183);
  a117=(a117+a171);
  a171=(a103*a017);
  a117=(a117+a171);
  a117=(a117/a104);
  a171=(a097*a117);
  a106=(a106+a171);
  a106=(a080*a106);
  a171=(a027*a106);
  a110=(a043*a189);
  a171=(a171-a110);
  a168=(a168-a171);
  a171=(a081*a037);
  a110=(a028*a117);
  a171=(a171+a110);
  a171=(a105*a171);
  a110=(a089*a171);
  a120=(a119*a086);
  a110=(a110+a120);
  a168=(a168-a110);
  a183=(a081*a183);
  a117=(a092*a117);
  a183=(a183+a117);
  a183=(a107*a183);
  a117=(a009*a183);
  a110=(a001*a003);
  a117=(a117+a110);
  a168=(a168-a117);
  a117=(a161*a086);
  a110=(a109*a037);
  a120=(a089*a110);
  a117=(a117+a120);
  a168=(a168-a117);
  a117=(a052*a086);
  a120=(a111*a037);
  a065=(a089*a120);
  a117=(a117+a065);
  a168=(a168-a117);
  a117=(a151*a086);
  a065=(a113*a037);
  a112=(a089*a065);
  a117=(a117+a112);
  a168=(a168-a117);
  a117=(a152*a086);
  a037=(a115*a037);
  a112=(a089*a037);
  a117=(a117+a112);
  a168=(a168-a117);
  a117=(a109*a017);
  a112=(a027*a117);
  a163=(a173*a189);
  a112=(a112-a163);
  a168=(a168-a112);
  a112=(a111*a017);
  a163=(a027*a112);
  a131=(a176*a189);
  a163=(a163-a131);
  a168=(a168-a163);
  a163=(a113*a017);
  a131=(a027*a163);
  a164=(a178*a189);
  a131=(a131-a164);
  a168=(a168-a131);
  a017=(a115*a017);
  a131=(a027*a017);
  a164=(a179*a189);
  a131=(a131-a164);
  a168=(a168-a131);
  a168=(a168/a121);
  a131=(a130*a117);
  a164=(a132*a170);
  a131=(a131-a164);
  a164=(a134*a112);
  a131=(a131+a164);
  a164=(a135*a162);
  a131=(a131-a164);
  a164=(a137*a163);
  a131=(a131+a164);
  a164=(a138*a127);
  a131=(a131-a164);
  a164=(a140*a017);
  a131=(a131+a164);
  a164=(a141*a167);
  a131=(a131-a164);
  a164=(a123*a131);
  a142=(a128*a170);
  a114=(a130*a110);
  a142=(a142-a114);
  a114=(a147*a162);
  a142=(a142+a114);
  a114=(a134*a120);
  a142=(a142-a114);
  a114=(a148*a127);
  a142=(a142+a114);
  a114=(a137*a065);
  a142=(a142-a114);
  a114=(a149*a167);
  a142=(a142+a114);
  a114=(a140*a037);
  a142=(a142-a114);
  a114=(a143*a142);
  a164=(a164+a114);
  a114=(a132*a110);
  a077=(a135*a120);
  a114=(a114+a077);
  a077=(a138*a065);
  a114=(a114+a077);
  a077=(a141*a037);
  a114=(a114+a077);
  a077=(a128*a117);
  a114=(a114-a077);
  a077=(a147*a112);
  a114=(a114-a077);
  a077=(a148*a163);
  a114=(a114-a077);
  a077=(a149*a017);
  a114=(a114-a077);
  a077=(a150*a114);
  a164=(a164+a077);
  a164=(a164/a145);
  a077=(a082*a164);
  a072=(a143*a114);
  a165=(a159*a131);
  a072=(a072+a165);
  a165=(a160*a142);
  a072=(a072+a165);
  a165=(a072/a145);
  a174=(a085*a165);
  a077=(a077-a174);
  a174=(a089*a077);
  a074=(a005*a086);
  a174=(a174+a074);
  a072=(a072/a145);
  a072=(a093*a072);
  a114=(a123*a114);
  a142=(a159*a142);
  a114=(a114+a142);
  a131=(a146*a131);
  a114=(a114+a131);
  a131=(a114/a145);
  a142=(a082*a131);
  a072=(a072-a142);
  a142=(a009*a072);
  a074=(a091*a003);
  a142=(a142+a074);
  a174=(a174+a142);
  a114=(a114/a145);
  a114=(a085*a114);
  a142=(a093*a164);
  a114=(a114-a142);
  a142=(a027*a114);
  a074=(a166*a189);
  a142=(a142-a074);
  a174=(a174+a142);
  a168=(a168-a174);
  if (res[0]!=0) res[0][139]=a168;
  a168=(a079*a077);
  a174=(a022*a072);
  a142=(a091*a020);
  a174=(a174+a142);
  a168=(a168+a174);
  a174=(a088*a114);
  a142=(a166*a086);
  a174=(a174+a142);
  a168=(a168-a174);
  a174=(a079*a171);
  a142=(a108*a020);
  a074=(a022*a170);
  a142=(a142-a074);
  a074=(a099*a020);
  a116=(a022*a162);
  a074=(a074-a116);
  a142=(a142+a074);
  a074=(a046*a020);
  a116=(a022*a127);
  a074=(a074-a116);
  a142=(a142+a074);
  a074=(a059*a020);
  a116=(a022*a167);
  a074=(a074-a116);
  a142=(a142+a074);
  a074=(a088*a106);
  a116=(a043*a086);
  a074=(a074+a116);
  a142=(a142+a074);
  a174=(a174-a142);
  a142=(a022*a183);
  a020=(a001*a020);
  a142=(a142+a020);
  a174=(a174+a142);
  a142=(a173*a086);
  a020=(a088*a117);
  a142=(a142+a020);
  a174=(a174-a142);
  a142=(a176*a086);
  a020=(a088*a112);
  a142=(a142+a020);
  a174=(a174-a142);
  a142=(a178*a086);
  a020=(a088*a163);
  a142=(a142+a020);
  a174=(a174-a142);
  a086=(a179*a086);
  a142=(a088*a017);
  a086=(a086+a142);
  a174=(a174-a086);
  a086=(a079*a110);
  a174=(a174+a086);
  a086=(a079*a120);
  a174=(a174+a086);
  a086=(a079*a065);
  a174=(a174+a086);
  a086=(a079*a037);
  a174=(a174+a086);
  a174=(a174/a121);
  a168=(a168+a174);
  if (res[0]!=0) res[0][140]=a168;
  a072=(a029*a072);
  a168=(a091*a189);
  a072=(a072+a168);
  a077=(a019*a077);
  a168=(a005*a007);
  a077=(a077+a168);
  a072=(a072-a077);
  a114=(a096*a114);
  a077=(a166*a003);
  a114=(a114-a077);
  a072=(a072-a114);
  a183=(a029*a183);
  a114=(a001*a189);
  a183=(a183+a114);
  a114=(a108*a189);
  a170=(a029*a170);
  a114=(a114-a170);
  a170=(a099*a189);
  a162=(a029*a162);
  a170=(a170-a162);
  a114=(a114+a170);
  a170=(a046*a189);
  a127=(a029*a127);
  a170=(a170-a127);
  a114=(a114+a170);
  a189=(a059*a189);
  a167=(a029*a167);
  a189=(a189-a167);
  a114=(a114+a189);
  a106=(a096*a106);
  a189=(a043*a003);
  a106=(a106-a189);
  a114=(a114+a106);
  a171=(a019*a171);
  a106=(a119*a007);
  a171=(a171+a106);
  a114=(a114+a171);
  a183=(a183-a114);
  a117=(a096*a117);
  a114=(a173*a003);
  a117=(a117-a114);
  a183=(a183-a117);
  a112=(a096*a112);
  a117=(a176*a003);
  a112=(a112-a117);
  a183=(a183-a112);
  a163=(a096*a163);
  a112=(a178*a003);
  a163=(a163-a112);
  a183=(a183-a163);
  a017=(a096*a017);
  a163=(a179*a003);
  a017=(a017-a163);
  a183=(a183-a017);
  a017=(a161*a007);
  a110=(a019*a110);
  a017=(a017+a110);
  a183=(a183-a017);
  a017=(a052*a007);
  a120=(a019*a120);
  a017=(a017+a120);
  a183=(a183-a017);
  a017=(a151*a007);
  a065=(a019*a065);
  a017=(a017+a065);
  a183=(a183-a017);
  a007=(a152*a007);
  a037=(a019*a037);
  a007=(a007+a037);
  a183=(a183-a007);
  a183=(a183/a121);
  a072=(a072+a183);
  if (res[0]!=0) res[0][141]=a072;
  a072=(a169*a016);
  a072=(-a072);
  if (res[0]!=0) res[0][142]=a072;
  a072=(a169*a083);
  if (res[0]!=0) res[0][143]=a072;
  if (res[0]!=0) res[0][144]=a000;
  a072=(-a118);
  if (res[0]!=0) res[0][145]=a072;
  if (res[0]!=0) res[0][146]=a165;
  if (res[0]!=0) res[0][147]=a131;
  if (res[0]!=0) res[0][148]=a164;
  if (res[0]!=0) res[0][149]=a000;
  if (res[0]!=0) res[0][150]=a000;
  if (res[0]!=0) res[0][151]=a000;
  if (res[0]!=0) res[0][152]=a000;
  if (res[0]!=0) res[0][153]=a000;
  if (res[0]!=0) res[0][154]=a000;
  if (res[0]!=0) res[0][155]=a000;
  a164=(2.*a008);
  a131=(a108*a164);
  a165=(a018*a021);
  a072=(a024*a164);
  a165=(a165-a072);
  a183=(a030*a165);
  a183=(a183/a035);
  a183=(a036*a183);
  a183=(a014*a183);
  a007=(a018*a021);
  a072=(a072-a007);
  a007=(a039*a072);
  a183=(a183+a007);
  a007=(a009*a183);
  a131=(a131-a007);
  a007=(a099*a164);
  a037=(a047*a165);
  a037=(a037/a035);
  a037=(a051*a037);
  a037=(a044*a037);
  a017=(a053*a072);
  a037=(a037+a017);
  a017=(a009*a037);
  a007=(a007-a017);
  a131=(a131+a007);
  a007=(a046*a164);
  a017=(a060*a165);
  a017=(a017/a035);
  a017=(a064*a017);
  a017=(a057*a017);
  a065=(a066*a072);
  a017=(a017+a065);
  a065=(a009*a017);
  a007=(a007-a065);
  a131=(a131+a007);
  a007=(a059*a164);
  a165=(a023*a165);
  a165=(a165/a035);
  a165=(a076*a165);
  a165=(a070*a165);
  a065=(a078*a072);
  a165=(a165+a065);
  a065=(a009*a165);
  a007=(a007-a065);
  a131=(a131+a007);
  a007=(a018*a003);
  a156=(a156*a006);
  a065=(a024*a156);
  a007=(a007-a065);
  a065=(a026*a087);
  a007=(a007+a065);
  a065=(a081*a007);
  a120=(2.*a004);
  a026=(a026*a120);
  a024=(a024*a003);
  a018=(a018*a156);
  a024=(a024+a018);
  a026=(a026-a024);
  a024=(a100*a026);
  a018=(a102*a072);
  a024=(a024+a018);
  a018=(a103*a007);
  a024=(a024+a018);
  a024=(a024/a104);
  a018=(a097*a024);
  a065=(a065+a018);
  a065=(a080*a065);
  a018=(a027*a065);
  a110=(a043*a156);
  a018=(a018-a110);
  a131=(a131-a018);
  a018=(a081*a026);
  a110=(a028*a024);
  a018=(a018+a110);
  a018=(a105*a018);
  a110=(a089*a018);
  a163=(a119*a003);
  a110=(a110-a163);
  a131=(a131-a110);
  a072=(a081*a072);
  a024=(a092*a024);
  a072=(a072+a024);
  a072=(a107*a072);
  a024=(a009*a072);
  a110=(a001*a164);
  a024=(a024+a110);
  a131=(a131-a024);
  a024=(a109*a026);
  a110=(a089*a024);
  a163=(a161*a003);
  a110=(a110-a163);
  a131=(a131-a110);
  a110=(a111*a026);
  a163=(a089*a110);
  a112=(a052*a003);
  a163=(a163-a112);
  a131=(a131-a163);
  a163=(a113*a026);
  a112=(a089*a163);
  a117=(a151*a003);
  a112=(a112-a117);
  a131=(a131-a112);
  a026=(a115*a026);
  a112=(a089*a026);
  a117=(a152*a003);
  a112=(a112-a117);
  a131=(a131-a112);
  a112=(a109*a007);
  a117=(a027*a112);
  a114=(a173*a156);
  a117=(a117-a114);
  a131=(a131-a117);
  a117=(a111*a007);
  a114=(a027*a117);
  a171=(a176*a156);
  a114=(a114-a171);
  a131=(a131-a114);
  a114=(a113*a007);
  a171=(a027*a114);
  a106=(a178*a156);
  a171=(a171-a106);
  a131=(a131-a171);
  a007=(a115*a007);
  a171=(a027*a007);
  a106=(a179*a156);
  a171=(a171-a106);
  a131=(a131-a171);
  a131=(a131/a121);
  a171=(a130*a112);
  a106=(a132*a183);
  a171=(a171-a106);
  a106=(a134*a117);
  a171=(a171+a106);
  a106=(a135*a037);
  a171=(a171-a106);
  a106=(a137*a114);
  a171=(a171+a106);
  a106=(a138*a017);
  a171=(a171-a106);
  a106=(a140*a007);
  a171=(a171+a106);
  a106=(a141*a165);
  a171=(a171-a106);
  a106=(a123*a171);
  a189=(a128*a183);
  a167=(a130*a024);
  a189=(a189-a167);
  a167=(a147*a037);
  a189=(a189+a167);
  a167=(a134*a110);
  a189=(a189-a167);
  a167=(a148*a017);
  a189=(a189+a167);
  a167=(a137*a163);
  a189=(a189-a167);
  a167=(a149*a165);
  a189=(a189+a167);
  a167=(a140*a026);
  a189=(a189-a167);
  a167=(a143*a189);
  a106=(a106+a167);
  a167=(a132*a024);
  a170=(a135*a110);
  a167=(a167+a170);
  a170=(a138*a163);
  a167=(a167+a170);
  a170=(a141*a026);
  a167=(a167+a170);
  a170=(a128*a112);
  a167=(a167-a170);
  a170=(a147*a117);
  a167=(a167-a170);
  a170=(a148*a114);
  a167=(a167-a170);
  a170=(a149*a007);
  a167=(a167-a170);
  a170=(a150*a167);
  a106=(a106+a170);
  a106=(a106/a145);
  a170=(a082*a106);
  a127=(a143*a167);
  a162=(a159*a171);
  a127=(a127+a162);
  a162=(a160*a189);
  a127=(a127+a162);
  a162=(a127/a145);
  a077=(a085*a162);
  a170=(a170-a077);
  a077=(a089*a170);
  a168=(a005*a003);
  a077=(a077-a168);
  a127=(a127/a145);
  a127=(a093*a127);
  a167=(a123*a167);
  a189=(a159*a189);
  a167=(a167+a189);
  a171=(a146*a171);
  a167=(a167+a171);
  a171=(a167/a145);
  a189=(a082*a171);
  a127=(a127-a189);
  a189=(a009*a127);
  a164=(a091*a164);
  a189=(a189+a164);
  a077=(a077+a189);
  a167=(a167/a145);
  a167=(a085*a167);
  a189=(a093*a106);
  a167=(a167-a189);
  a189=(a027*a167);
  a164=(a166*a156);
  a189=(a189-a164);
  a077=(a077+a189);
  a131=(a131-a077);
  if (res[0]!=0) res[0][156]=a131;
  a131=(a079*a170);
  a077=(a005*a156);
  a131=(a131+a077);
  a077=(a022*a127);
  a091=(a091*a021);
  a077=(a077+a091);
  a131=(a131+a077);
  a077=(a088*a167);
  a091=(a166*a003);
  a077=(a077+a091);
  a131=(a131-a077);
  a077=(a079*a018);
  a091=(a119*a156);
  a077=(a077+a091);
  a108=(a108*a021);
  a091=(a022*a183);
  a108=(a108-a091);
  a099=(a099*a021);
  a091=(a022*a037);
  a099=(a099-a091);
  a108=(a108+a099);
  a046=(a046*a021);
  a099=(a022*a017);
  a046=(a046-a099);
  a108=(a108+a046);
  a059=(a059*a021);
  a046=(a022*a165);
  a059=(a059-a046);
  a108=(a108+a059);
  a059=(a088*a065);
  a046=(a043*a003);
  a059=(a059+a046);
  a108=(a108+a059);
  a077=(a077-a108);
  a108=(a022*a072);
  a001=(a001*a021);
  a108=(a108+a001);
  a077=(a077+a108);
  a108=(a173*a003);
  a001=(a088*a112);
  a108=(a108+a001);
  a077=(a077-a108);
  a108=(a176*a003);
  a001=(a088*a117);
  a108=(a108+a001);
  a077=(a077-a108);
  a108=(a178*a003);
  a001=(a088*a114);
  a108=(a108+a001);
  a077=(a077-a108);
  a003=(a179*a003);
  a108=(a088*a007);
  a003=(a003+a108);
  a077=(a077-a003);
  a003=(a161*a156);
  a108=(a079*a024);
  a003=(a003+a108);
  a077=(a077+a003);
  a003=(a052*a156);
  a108=(a079*a110);
  a003=(a003+a108);
  a077=(a077+a003);
  a003=(a151*a156);
  a108=(a079*a163);
  a003=(a003+a108);
  a077=(a077+a003);
  a156=(a152*a156);
  a003=(a079*a026);
  a156=(a156+a003);
  a077=(a077+a156);
  a077=(a077/a121);
  a131=(a131+a077);
  if (res[0]!=0) res[0][157]=a131;
  a127=(a029*a127);
  a170=(a019*a170);
  a005=(a005*a120);
  a170=(a170+a005);
  a127=(a127-a170);
  a167=(a096*a167);
  a166=(a166*a087);
  a167=(a167+a166);
  a127=(a127-a167);
  a072=(a029*a072);
  a065=(a096*a065);
  a043=(a043*a087);
  a065=(a065+a043);
  a183=(a029*a183);
  a037=(a029*a037);
  a183=(a183+a037);
  a017=(a029*a017);
  a183=(a183+a017);
  a165=(a029*a165);
  a183=(a183+a165);
  a065=(a065-a183);
  a018=(a019*a018);
  a119=(a119*a120);
  a018=(a018+a119);
  a065=(a065+a018);
  a072=(a072-a065);
  a173=(a173*a087);
  a112=(a096*a112);
  a173=(a173+a112);
  a072=(a072-a173);
  a176=(a176*a087);
  a117=(a096*a117);
  a176=(a176+a117);
  a072=(a072-a176);
  a178=(a178*a087);
  a114=(a096*a114);
  a178=(a178+a114);
  a072=(a072-a178);
  a179=(a179*a087);
  a007=(a096*a007);
  a179=(a179+a007);
  a072=(a072-a179);
  a161=(a161*a120);
  a024=(a019*a024);
  a161=(a161+a024);
  a072=(a072-a161);
  a052=(a052*a120);
  a110=(a019*a110);
  a052=(a052+a110);
  a072=(a072-a052);
  a151=(a151*a120);
  a163=(a019*a163);
  a151=(a151+a163);
  a072=(a072-a151);
  a152=(a152*a120);
  a026=(a019*a026);
  a152=(a152+a026);
  a072=(a072-a152);
  a072=(a072/a121);
  a127=(a127+a072);
  if (res[0]!=0) res[0][158]=a127;
  a127=(a169*a083);
  a127=(-a127);
  if (res[0]!=0) res[0][159]=a127;
  a127=(a169*a016);
  a127=(-a127);
  if (res[0]!=0) res[0][160]=a127;
  if (res[0]!=0) res[0][161]=a118;
  if (res[0]!=0) res[0][162]=a000;
  if (res[0]!=0) res[0][163]=a162;
  if (res[0]!=0) res[0][164]=a171;
  if (res[0]!=0) res[0][165]=a106;
  if (res[0]!=0) res[0][166]=a000;
  if (res[0]!=0) res[0][167]=a000;
  if (res[0]!=0) res[0][168]=a000;
  if (res[0]!=0) res[0][169]=a000;
  if (res[0]!=0) res[0][170]=a000;
  if (res[0]!=0) res[0][171]=a000;
  if (res[0]!=0) res[0][172]=a000;
  a106=(a030*a031);
  a106=(a106/a035);
  a106=(a036*a106);
  a106=(a014*a106);
  a171=(a039*a031);
  a106=(a106-a171);
  a171=(a009*a106);
  a162=(a047*a048);
  a162=(a162/a035);
  a162=(a051*a162);
  a162=(a044*a162);
  a118=(a053*a048);
  a162=(a162-a118);
  a118=(a009*a162);
  a171=(a171+a118);
  a118=(a060*a061);
  a118=(a118/a035);
  a118=(a064*a118);
  a118=(a057*a118);
  a127=(a066*a061);
  a118=(a118-a127);
  a127=(a009*a118);
  a171=(a171+a127);
  a127=(a023*a073);
  a127=(a127/a035);
  a127=(a076*a127);
  a127=(a070*a127);
  a072=(a078*a073);
  a127=(a127-a072);
  a072=(a009*a127);
  a171=(a171+a072);
  a072=(a102*a093);
  a152=(a100*a085);
  a072=(a072-a152);
  a072=(a072/a104);
  a152=(a097*a072);
  a152=(a080*a152);
  a026=(a027*a152);
  a171=(a171-a026);
  a026=(a028*a072);
  a120=(a081*a085);
  a026=(a026-a120);
  a026=(a105*a026);
  a120=(a089*a026);
  a171=(a171-a120);
  a120=(a081*a093);
  a072=(a092*a072);
  a120=(a120+a072);
  a120=(a107*a120);
  a072=(a009*a120);
  a171=(a171-a072);
  a072=(a109*a129);
  a151=(a089*a072);
  a171=(a171+a151);
  a151=(a111*a133);
  a163=(a089*a151);
  a171=(a171+a163);
  a163=(a113*a136);
  a052=(a089*a163);
  a171=(a171+a052);
  a052=(a115*a139);
  a110=(a089*a052);
  a171=(a171+a110);
  a171=(a171/a121);
  a110=(a132*a106);
  a161=(a135*a162);
  a110=(a110+a161);
  a161=(a138*a118);
  a110=(a110+a161);
  a161=(a141*a127);
  a110=(a110+a161);
  a161=(a032*a122);
  a161=(a161+a180);
  a110=(a110+a161);
  a161=(a010*a157);
  a110=(a110+a161);
  a161=(a041*a157);
  a110=(a110+a161);
  a161=(a083*a126);
  a110=(a110-a161);
  a161=(a054*a157);
  a110=(a110-a161);
  a161=(a067*a157);
  a110=(a110-a161);
  a161=(a123*a110);
  a024=(a083*a124);
  a179=(a128*a106);
  a024=(a024-a179);
  a179=(a130*a072);
  a024=(a024+a179);
  a179=(a147*a162);
  a024=(a024-a179);
  a179=(a134*a151);
  a024=(a024+a179);
  a179=(a148*a118);
  a024=(a024-a179);
  a179=(a137*a163);
  a024=(a024+a179);
  a179=(a149*a127);
  a024=(a024-a179);
  a179=(a140*a052);
  a024=(a024+a179);
  a179=(a016*a122);
  a024=(a024-a179);
  a179=(a143*a024);
  a161=(a161+a179);
  a126=(a016*a126);
  a179=(a132*a072);
  a126=(a126-a179);
  a179=(a135*a151);
  a126=(a126-a179);
  a179=(a138*a163);
  a126=(a126-a179);
  a179=(a141*a052);
  a126=(a126-a179);
  a179=(a032*a124);
  a179=(a179+a184);
  a126=(a126-a179);
  a179=(a150*a126);
  a161=(a161+a179);
  a161=(a161/a145);
  a179=(a082*a161);
  a007=(a143*a126);
  a087=(a159*a110);
  a007=(a007+a087);
  a087=(a160*a024);
  a007=(a007+a087);
  a087=(a007/a145);
  a178=(a085*a087);
  a179=(a179-a178);
  a178=(a032*a093);
  a178=(a178+a094);
  a179=(a179-a178);
  a178=(a089*a179);
  a114=(a032*a085);
  a114=(a084-a114);
  a126=(a123*a126);
  a024=(a159*a024);
  a126=(a126+a024);
  a110=(a146*a110);
  a126=(a126+a110);
  a110=(a126/a145);
  a024=(a082*a110);
  a114=(a114-a024);
  a007=(a007/a145);
  a007=(a093*a007);
  a114=(a114+a007);
  a007=(a009*a114);
  a178=(a178+a007);
  a007=(a016*a093);
  a024=(a083*a085);
  a007=(a007+a024);
  a024=(a093*a161);
  a007=(a007-a024);
  a126=(a126/a145);
  a126=(a085*a126);
  a007=(a007+a126);
  a126=(a027*a007);
  a178=(a178+a126);
  a171=(a171-a178);
  if (res[0]!=0) res[0][173]=a171;
  a171=(a079*a179);
  a178=(a022*a114);
  a171=(a171+a178);
  a178=(a088*a007);
  a171=(a171-a178);
  a178=(a079*a026);
  a126=(a022*a106);
  a024=(a022*a162);
  a126=(a126+a024);
  a024=(a022*a118);
  a126=(a126+a024);
  a024=(a022*a127);
  a126=(a126+a024);
  a024=(a088*a152);
  a126=(a126+a024);
  a178=(a178-a126);
  a126=(a022*a120);
  a178=(a178+a126);
  a126=(a079*a072);
  a178=(a178-a126);
  a126=(a079*a151);
  a178=(a178-a126);
  a126=(a079*a163);
  a178=(a178-a126);
  a126=(a079*a052);
  a178=(a178-a126);
  a178=(a178/a121);
  a171=(a171+a178);
  if (res[0]!=0) res[0][174]=a171;
  a114=(a029*a114);
  a179=(a019*a179);
  a114=(a114-a179);
  a007=(a096*a007);
  a114=(a114-a007);
  a120=(a029*a120);
  a106=(a029*a106);
  a162=(a029*a162);
  a106=(a106+a162);
  a118=(a029*a118);
  a106=(a106+a118);
  a127=(a029*a127);
  a106=(a106+a127);
  a152=(a096*a152);
  a106=(a106+a152);
  a026=(a019*a026);
  a106=(a106+a026);
  a120=(a120-a106);
  a072=(a019*a072);
  a120=(a120+a072);
  a151=(a019*a151);
  a120=(a120+a151);
  a163=(a019*a163);
  a120=(a120+a163);
  a052=(a019*a052);
  a120=(a120+a052);
  a120=(a120/a121);
  a114=(a114+a120);
  if (res[0]!=0) res[0][175]=a114;
  a114=(a169*a008);
  a114=(-a114);
  if (res[0]!=0) res[0][176]=a114;
  a114=(a169*a002);
  if (res[0]!=0) res[0][177]=a114;
  a114=(a169*a006);
  if (res[0]!=0) res[0][178]=a114;
  a114=(a169*a004);
  a114=(-a114);
  if (res[0]!=0) res[0][179]=a114;
  if (res[0]!=0) res[0][180]=a087;
  if (res[0]!=0) res[0][181]=a110;
  if (res[0]!=0) res[0][182]=a161;
  if (res[0]!=0) res[0][183]=a000;
  if (res[0]!=0) res[0][184]=a000;
  if (res[0]!=0) res[0][185]=a000;
  if (res[0]!=0) res[0][186]=a000;
  if (res[0]!=0) res[0][187]=a000;
  if (res[0]!=0) res[0][188]=a000;
  if (res[0]!=0) res[0][189]=a000;
  a039=(a039*a015);
  a030=(a030*a015);
  a030=(a030/a035);
  a036=(a036*a030);
  a014=(a014*a036);
  a039=(a039-a014);
  a014=(a009*a039);
  a053=(a053*a045);
  a047=(a047*a045);
  a047=(a047/a035);
  a051=(a051*a047);
  a044=(a044*a051);
  a053=(a053-a044);
  a044=(a009*a053);
  a014=(a014+a044);
  a066=(a066*a058);
  a060=(a060*a058);
  a060=(a060/a035);
  a064=(a064*a060);
  a057=(a057*a064);
  a066=(a066-a057);
  a057=(a009*a066);
  a014=(a014+a057);
  a078=(a078*a071);
  a023=(a023*a071);
  a023=(a023/a035);
  a076=(a076*a023);
  a070=(a070*a076);
  a078=(a078-a070);
  a070=(a009*a078);
  a014=(a014+a070);
  a070=(a081*a085);
  a076=(a103*a085);
  a102=(a102*a082);
  a076=(a076-a102);
  a076=(a076/a104);
  a102=(a097*a076);
  a070=(a070+a102);
  a070=(a080*a070);
  a102=(a027*a070);
  a014=(a014-a102);
  a102=(a028*a076);
  a102=(a105*a102);
  a023=(a089*a102);
  a014=(a014-a023);
  a076=(a092*a076);
  a023=(a081*a082);
  a076=(a076-a023);
  a076=(a107*a076);
  a023=(a009*a076);
  a014=(a014-a023);
  a129=(a109*a129);
  a023=(a027*a129);
  a014=(a014-a023);
  a133=(a111*a133);
  a023=(a027*a133);
  a014=(a014-a023);
  a136=(a113*a136);
  a023=(a027*a136);
  a014=(a014-a023);
  a139=(a115*a139);
  a023=(a027*a139);
  a014=(a014-a023);
  a014=(a014/a121);
  a023=(a083*a085);
  a035=(a130*a129);
  a057=(a132*a039);
  a035=(a035+a057);
  a057=(a134*a133);
  a035=(a035+a057);
  a057=(a135*a053);
  a035=(a035+a057);
  a057=(a137*a136);
  a035=(a035+a057);
  a057=(a138*a066);
  a035=(a035+a057);
  a057=(a140*a139);
  a035=(a035+a057);
  a057=(a141*a078);
  a035=(a035+a057);
  a057=(a032*a125);
  a035=(a035+a057);
  a057=(a083*a124);
  a035=(a035-a057);
  a057=(a123*a035);
  a064=(a083*a144);
  a060=(a128*a039);
  a064=(a064-a060);
  a060=(a147*a053);
  a064=(a064-a060);
  a060=(a148*a066);
  a064=(a064-a060);
  a060=(a149*a078);
  a064=(a064-a060);
  a060=(a016*a125);
  a060=(a060+a180);
  a064=(a064-a060);
  a060=(a010*a157);
  a064=(a064-a060);
  a060=(a041*a157);
  a064=(a064-a060);
  a064=(a064+a187);
  a064=(a064+a188);
  a188=(a143*a064);
  a057=(a057+a188);
  a124=(a016*a124);
  a124=(a124+a182);
  a144=(a032*a144);
  a124=(a124-a144);
  a144=(a128*a129);
  a124=(a124-a144);
  a144=(a147*a133);
  a124=(a124-a144);
  a144=(a148*a136);
  a124=(a124-a144);
  a144=(a149*a139);
  a124=(a124-a144);
  a144=(a150*a124);
  a057=(a057+a144);
  a057=(a057/a145);
  a144=(a082*a057);
  a023=(a023+a144);
  a144=(a143*a124);
  a188=(a159*a035);
  a144=(a144+a188);
  a188=(a160*a064);
  a144=(a144+a188);
  a188=(a144/a145);
  a187=(a085*a188);
  a023=(a023-a187);
  a187=(a032*a082);
  a023=(a023+a187);
  a187=(a089*a023);
  a144=(a144/a145);
  a144=(a093*a144);
  a124=(a123*a124);
  a064=(a159*a064);
  a124=(a124+a064);
  a035=(a146*a035);
  a124=(a124+a035);
  a035=(a124/a145);
  a064=(a082*a035);
  a060=(a016*a085);
  a060=(a060+a098);
  a064=(a064+a060);
  a144=(a144-a064);
  a064=(a009*a144);
  a187=(a187+a064);
  a064=(a016*a082);
  a094=(a094-a064);
  a064=(a093*a057);
  a094=(a094-a064);
  a124=(a124/a145);
  a124=(a085*a124);
  a094=(a094+a124);
  a124=(a027*a094);
  a187=(a187+a124);
  a014=(a014-a187);
  if (res[0]!=0) res[0][190]=a014;
  a014=(a079*a023);
  a187=(a022*a144);
  a014=(a014+a187);
  a187=(a088*a094);
  a014=(a014-a187);
  a187=(a079*a102);
  a124=(a022*a039);
  a064=(a022*a053);
  a124=(a124+a064);
  a064=(a022*a066);
  a124=(a124+a064);
  a064=(a022*a078);
  a124=(a124+a064);
  a064=(a088*a070);
  a124=(a124+a064);
  a187=(a187-a124);
  a124=(a022*a076);
  a187=(a187+a124);
  a124=(a088*a129);
  a187=(a187-a124);
  a124=(a088*a133);
  a187=(a187-a124);
  a124=(a088*a136);
  a187=(a187-a124);
  a124=(a088*a139);
  a187=(a187-a124);
  a187=(a187/a121);
  a014=(a014+a187);
  if (res[0]!=0) res[0][191]=a014;
  a144=(a029*a144);
  a023=(a019*a023);
  a144=(a144-a023);
  a094=(a096*a094);
  a144=(a144-a094);
  a076=(a029*a076);
  a039=(a029*a039);
  a053=(a029*a053);
  a039=(a039+a053);
  a066=(a029*a066);
  a039=(a039+a066);
  a078=(a029*a078);
  a039=(a039+a078);
  a070=(a096*a070);
  a039=(a039+a070);
  a102=(a019*a102);
  a039=(a039+a102);
  a076=(a076-a039);
  a129=(a096*a129);
  a076=(a076-a129);
  a133=(a096*a133);
  a076=(a076-a133);
  a136=(a096*a136);
  a076=(a076-a136);
  a139=(a096*a139);
  a076=(a076-a139);
  a076=(a076/a121);
  a144=(a144+a076);
  if (res[0]!=0) res[0][192]=a144;
  a004=(a169*a004);
  a144=(-a004);
  if (res[0]!=0) res[0][193]=a144;
  a006=(a169*a006);
  a144=(-a006);
  if (res[0]!=0) res[0][194]=a144;
  a002=(a169*a002);
  if (res[0]!=0) res[0][195]=a002;
  a169=(a169*a008);
  if (res[0]!=0) res[0][196]=a169;
  if (res[0]!=0) res[0][197]=a188;
  if (res[0]!=0) res[0][198]=a035;
  if (res[0]!=0) res[0][199]=a057;
  if (res[0]!=0) res[0][200]=a000;
  if (res[0]!=0) res[0][201]=a000;
  if (res[0]!=0) res[0][202]=a000;
  if (res[0]!=0) res[0][203]=a000;
  if (res[0]!=0) res[0][204]=a000;
  if (res[0]!=0) res[0][205]=a000;
  if (res[0]!=0) res[0][206]=a000;
  a031=(a109*a031);
  a057=(a027*a031);
  a100=(a100*a082);
  a103=(a103*a093);
  a100=(a100-a103);
  a100=(a100/a104);
  a097=(a097*a100);
  a104=(a081*a093);
  a097=(a097-a104);
  a080=(a080*a097);
  a097=(a027*a080);
  a081=(a081*a082);
  a028=(a028*a100);
  a081=(a081+a028);
  a105=(a105*a081);
  a081=(a089*a105);
  a097=(a097+a081);
  a092=(a092*a100);
  a107=(a107*a092);
  a092=(a009*a107);
  a097=(a097+a092);
  a109=(a109*a015);
  a015=(a089*a109);
  a097=(a097+a015);
  a045=(a111*a045);
  a015=(a089*a045);
  a097=(a097+a015);
  a058=(a113*a058);
  a015=(a089*a058);
  a097=(a097+a015);
  a071=(a115*a071);
  a015=(a089*a071);
  a097=(a097+a015);
  a057=(a057-a097);
  a111=(a111*a048);
  a048=(a027*a111);
  a057=(a057+a048);
  a113=(a113*a061);
  a061=(a027*a113);
  a057=(a057+a061);
  a115=(a115*a073);
  a073=(a027*a115);
  a057=(a057+a073);
  a057=(a057/a121);
  a073=(a083*a093);
  a098=(a098-a073);
  a153=(a153+a158);
  a158=(a032*a153);
  a073=(a130*a031);
  a061=(a134*a111);
  a073=(a073+a061);
  a061=(a137*a113);
  a073=(a073+a061);
  a061=(a140*a115);
  a073=(a073+a061);
  a158=(a158-a073);
  a073=(a083*a122);
  a073=(a073+a182);
  a158=(a158-a073);
  a073=(a123*a158);
  a182=(a083*a125);
  a182=(a182+a184);
  a184=(a130*a109);
  a182=(a182-a184);
  a184=(a134*a045);
  a182=(a182-a184);
  a184=(a137*a058);
  a182=(a182-a184);
  a184=(a140*a071);
  a182=(a182-a184);
  a153=(a016*a153);
  a182=(a182-a153);
  a153=(a143*a182);
  a073=(a073+a153);
  a122=(a016*a122);
  a153=(a132*a109);
  a122=(a122+a153);
  a153=(a135*a045);
  a122=(a122+a153);
  a153=(a138*a058);
  a122=(a122+a153);
  a153=(a141*a071);
  a122=(a122+a153);
  a125=(a032*a125);
  a122=(a122-a125);
  a125=(a128*a031);
  a122=(a122+a125);
  a125=(a147*a111);
  a122=(a122+a125);
  a125=(a148*a113);
  a122=(a122+a125);
  a125=(a149*a115);
  a122=(a122+a125);
  a125=(a150*a122);
  a073=(a073+a125);
  a073=(a073/a145);
  a125=(a082*a073);
  a098=(a098+a125);
  a125=(a143*a122);
  a153=(a159*a158);
  a125=(a125+a153);
  a153=(a160*a182);
  a125=(a125+a153);
  a153=(a125/a145);
  a184=(a085*a153);
  a098=(a098-a184);
  a184=(a089*a098);
  a032=(a032*a082);
  a122=(a123*a122);
  a182=(a159*a182);
  a122=(a122+a182);
  a158=(a146*a158);
  a122=(a122+a158);
  a158=(a122/a145);
  a182=(a082*a158);
  a032=(a032-a182);
  a182=(a016*a093);
  a032=(a032+a182);
  a125=(a125/a145);
  a125=(a093*a125);
  a032=(a032+a125);
  a125=(a009*a032);
  a184=(a184+a125);
  a122=(a122/a145);
  a122=(a085*a122);
  a083=(a083*a082);
  a083=(a083+a084);
  a084=(a093*a073);
  a083=(a083+a084);
  a122=(a122-a083);
  a083=(a027*a122);
  a184=(a184+a083);
  a057=(a057-a184);
  if (res[0]!=0) res[0][207]=a057;
  a057=(a079*a098);
  a184=(a022*a032);
  a057=(a057+a184);
  a184=(a088*a122);
  a057=(a057-a184);
  a184=(a079*a105);
  a083=(a088*a080);
  a184=(a184-a083);
  a083=(a022*a107);
  a184=(a184+a083);
  a083=(a088*a031);
  a184=(a184+a083);
  a083=(a088*a111);
  a184=(a184+a083);
  a083=(a088*a113);
  a184=(a184+a083);
  a083=(a088*a115);
  a184=(a184+a083);
  a083=(a079*a109);
  a184=(a184+a083);
  a083=(a079*a045);
  a184=(a184+a083);
  a083=(a079*a058);
  a184=(a184+a083);
  a083=(a079*a071);
  a184=(a184+a083);
  a184=(a184/a121);
  a057=(a057+a184);
  if (res[0]!=0) res[0][208]=a057;
  a032=(a029*a032);
  a098=(a019*a098);
  a032=(a032-a098);
  a122=(a096*a122);
  a032=(a032-a122);
  a107=(a029*a107);
  a080=(a096*a080);
  a105=(a019*a105);
  a080=(a080+a105);
  a107=(a107-a080);
  a031=(a096*a031);
  a107=(a107+a031);
  a111=(a096*a111);
  a107=(a107+a111);
  a113=(a096*a113);
  a107=(a107+a113);
  a115=(a096*a115);
  a107=(a107+a115);
  a109=(a019*a109);
  a107=(a107-a109);
  a045=(a019*a045);
  a107=(a107-a045);
  a058=(a019*a058);
  a107=(a107-a058);
  a071=(a019*a071);
  a107=(a107-a071);
  a107=(a107/a121);
  a032=(a032+a107);
  if (res[0]!=0) res[0][209]=a032;
  a006=(-a006);
  if (res[0]!=0) res[0][210]=a006;
  if (res[0]!=0) res[0][211]=a004;
  a169=(-a169);
  if (res[0]!=0) res[0][212]=a169;
  if (res[0]!=0) res[0][213]=a002;
  if (res[0]!=0) res[0][214]=a153;
  if (res[0]!=0) res[0][215]=a158;
  if (res[0]!=0) res[0][216]=a073;
  if (res[0]!=0) res[0][217]=a000;
  if (res[0]!=0) res[0][218]=a000;
  if (res[0]!=0) res[0][219]=a000;
  if (res[0]!=0) res[0][220]=a000;
  if (res[0]!=0) res[0][221]=a000;
  if (res[0]!=0) res[0][222]=a000;
  if (res[0]!=0) res[0][223]=a000;
  a073=casadi_sign(a010);
  a073=(a010*a073);
  a011=(a011+a073);
  a073=(a013*a011);
  a034=(a034*a073);
  a033=(a033*a038);
  a034=(a034-a033);
  a033=(a009*a034);
  a040=(a040*a101);
  a073=(a089*a040);
  a033=(a033-a073);
  a172=(a172*a101);
  a073=(a027*a172);
  a033=(a033-a073);
  a033=(a033/a121);
  a073=(a130*a172);
  a158=(a132*a034);
  a073=(a073+a158);
  a073=(a073+a181);
  a158=(a123*a073);
  a153=(a128*a034);
  a130=(a130*a040);
  a153=(a153+a130);
  a153=(a153+a186);
  a130=(a143*a153);
  a158=(a158-a130);
  a132=(a132*a040);
  a011=(a190*a011);
  a132=(a132-a011);
  a128=(a128*a172);
  a132=(a132-a128);
  a128=(a150*a132);
  a158=(a158+a128);
  a158=(a158/a145);
  a128=(a082*a158);
  a011=(a143*a132);
  a130=(a159*a073);
  a011=(a011+a130);
  a130=(a160*a153);
  a011=(a011-a130);
  a130=(a011/a145);
  a002=(a085*a130);
  a128=(a128-a002);
  a002=(a089*a128);
  a011=(a011/a145);
  a011=(a093*a011);
  a132=(a123*a132);
  a153=(a159*a153);
  a132=(a132-a153);
  a073=(a146*a073);
  a132=(a132+a073);
  a073=(a132/a145);
  a153=(a082*a073);
  a011=(a011-a153);
  a153=(a009*a011);
  a002=(a002+a153);
  a132=(a132/a145);
  a132=(a085*a132);
  a153=(a093*a158);
  a132=(a132-a153);
  a153=(a027*a132);
  a002=(a002+a153);
  a033=(a033-a002);
  if (res[0]!=0) res[0][224]=a033;
  a033=(a079*a128);
  a002=(a022*a011);
  a033=(a033+a002);
  a002=(a088*a132);
  a033=(a033-a002);
  a002=(a079*a040);
  a153=(a022*a034);
  a169=(a088*a172);
  a153=(a153+a169);
  a002=(a002-a153);
  a002=(a002/a121);
  a033=(a033+a002);
  if (res[0]!=0) res[0][225]=a033;
  a011=(a029*a011);
  a128=(a019*a128);
  a011=(a011-a128);
  a132=(a096*a132);
  a011=(a011-a132);
  a034=(a029*a034);
  a172=(a096*a172);
  a034=(a034+a172);
  a040=(a019*a040);
  a034=(a034+a040);
  a034=(a034/a121);
  a011=(a011-a034);
  if (res[0]!=0) res[0][226]=a011;
  if (res[0]!=0) res[0][227]=a000;
  if (res[0]!=0) res[0][228]=a000;
  if (res[0]!=0) res[0][229]=a000;
  if (res[0]!=0) res[0][230]=a000;
  if (res[0]!=0) res[0][231]=a130;
  if (res[0]!=0) res[0][232]=a073;
  if (res[0]!=0) res[0][233]=a158;
  a158=arg[3]? arg[3][26] : 0;
  a010=(a158-a010);
  a073=arg[3]? arg[3][25] : 0;
  a130=arg[1]? arg[1][0] : 0;
  a130=(a073*a130);
  a010=(a010+a130);
  a130=(a010<=a000);
  a011=(a000<=a010);
  a011=(a011+a130);
  a130=(a130/a011);
  a011=arg[3]? arg[3][28] : 0;
  a130=(a130/a011);
  a034=(a000<=a010);
  a010=(a010<=a000);
  a010=(a010+a034);
  a034=(a034/a010);
  a010=arg[3]? arg[3][27] : 0;
  a034=(a034/a010);
  a130=(a130+a034);
  a130=(-a130);
  if (res[0]!=0) res[0][234]=a130;
  if (res[0]!=0) res[0][235]=a000;
  if (res[0]!=0) res[0][236]=a000;
  if (res[0]!=0) res[0][237]=a000;
  if (res[0]!=0) res[0][238]=a000;
  if (res[0]!=0) res[0][239]=a000;
  if (res[0]!=0) res[0][240]=a000;
  a130=casadi_sign(a041);
  a130=(a041*a130);
  a042=(a042+a130);
  a130=(a013*a042);
  a050=(a050*a130);
  a049=(a049*a038);
  a050=(a050-a049);
  a049=(a009*a050);
  a155=(a155*a101);
  a130=(a089*a155);
  a049=(a049-a130);
  a175=(a175*a101);
  a130=(a027*a175);
  a049=(a049-a130);
  a049=(a049/a121);
  a130=(a134*a175);
  a034=(a135*a050);
  a130=(a130+a034);
  a130=(a130+a181);
  a034=(a123*a130);
  a040=(a147*a050);
  a134=(a134*a155);
  a040=(a040+a134);
  a040=(a040+a186);
  a186=(a143*a040);
  a034=(a034-a186);
  a135=(a135*a155);
  a042=(a190*a042);
  a135=(a135-a042);
  a147=(a147*a175);
  a135=(a135-a147);
  a147=(a150*a135);
  a034=(a034+a147);
  a034=(a034/a145);
  a147=(a082*a034);
  a042=(a143*a135);
  a186=(a159*a130);
  a042=(a042+a186);
  a186=(a160*a040);
  a042=(a042-a186);
  a186=(a042/a145);
  a134=(a085*a186);
  a147=(a147-a134);
  a134=(a089*a147);
  a042=(a042/a145);
  a042=(a093*a042);
  a135=(a123*a135);
  a040=(a159*a040);
  a135=(a135-a040);
  a130=(a146*a130);
  a135=(a135+a130);
  a130=(a135/a145);
  a040=(a082*a130);
  a042=(a042-a040);
  a040=(a009*a042);
  a134=(a134+a040);
  a135=(a135/a145);
  a135=(a085*a135);
  a040=(a093*a034);
  a135=(a135-a040);
  a040=(a027*a135);
  a134=(a134+a040);
  a049=(a049-a134);
  if (res[0]!=0) res[0][241]=a049;
  a049=(a079*a147);
  a134=(a022*a042);
  a049=(a049+a134);
  a134=(a088*a135);
  a049=(a049-a134);
  a134=(a079*a155);
  a040=(a022*a050);
  a172=(a088*a175);
  a040=(a040+a172);
  a134=(a134-a040);
  a134=(a134/a121);
  a049=(a049+a134);
  if (res[0]!=0) res[0][242]=a049;
  a042=(a029*a042);
  a147=(a019*a147);
  a042=(a042-a147);
  a135=(a096*a135);
  a042=(a042-a135);
  a050=(a029*a050);
  a175=(a096*a175);
  a050=(a050+a175);
  a155=(a019*a155);
  a050=(a050+a155);
  a050=(a050/a121);
  a042=(a042-a050);
  if (res[0]!=0) res[0][243]=a042;
  if (res[0]!=0) res[0][244]=a000;
  if (res[0]!=0) res[0][245]=a000;
  if (res[0]!=0) res[0][246]=a000;
  if (res[0]!=0) res[0][247]=a000;
  if (res[0]!=0) res[0][248]=a186;
  if (res[0]!=0) res[0][249]=a130;
  if (res[0]!=0) res[0][250]=a034;
  if (res[0]!=0) res[0][251]=a000;
  a041=(a158-a041);
  a034=arg[1]? arg[1][1] : 0;
  a034=(a073*a034);
  a041=(a041+a034);
  a034=(a041<=a000);
  a130=(a000<=a041);
  a130=(a130+a034);
  a034=(a034/a130);
  a034=(a034/a011);
  a130=(a000<=a041);
  a041=(a041<=a000);
  a041=(a041+a130);
  a130=(a130/a041);
  a130=(a130/a010);
  a034=(a034+a130);
  a034=(-a034);
  if (res[0]!=0) res[0][252]=a034;
  if (res[0]!=0) res[0][253]=a000;
  if (res[0]!=0) res[0][254]=a000;
  if (res[0]!=0) res[0][255]=a000;
  if (res[0]!=0) res[0][256]=a000;
  if (res[0]!=0) res[0][257]=a000;
  a034=casadi_sign(a054);
  a130=(a013*a034);
  a130=(a054*a130);
  a130=(a130+a056);
  a063=(a063*a130);
  a062=(a062*a038);
  a063=(a063-a062);
  a062=(a009*a063);
  a154=(a154*a101);
  a130=(a089*a154);
  a062=(a062-a130);
  a177=(a177*a101);
  a130=(a027*a177);
  a062=(a062-a130);
  a062=(a062/a121);
  a130=(a137*a177);
  a056=(a138*a063);
  a130=(a130+a056);
  a130=(a130-a181);
  a056=(a123*a130);
  a041=(a016*a157);
  a186=(a148*a063);
  a137=(a137*a154);
  a186=(a186+a137);
  a041=(a041-a186);
  a186=(a143*a041);
  a056=(a056+a186);
  a138=(a138*a154);
  a148=(a148*a177);
  a138=(a138-a148);
  a034=(a190*a034);
  a034=(a054*a034);
  a034=(a034+a055);
  a138=(a138+a034);
  a034=(a150*a138);
  a056=(a056+a034);
  a056=(a056/a145);
  a034=(a082*a056);
  a055=(a143*a138);
  a148=(a159*a130);
  a055=(a055+a148);
  a148=(a160*a041);
  a055=(a055+a148);
  a148=(a055/a145);
  a186=(a085*a148);
  a034=(a034-a186);
  a186=(a089*a034);
  a055=(a055/a145);
  a055=(a093*a055);
  a138=(a123*a138);
  a041=(a159*a041);
  a138=(a138+a041);
  a130=(a146*a130);
  a138=(a138+a130);
  a130=(a138/a145);
  a041=(a082*a130);
  a055=(a055-a041);
  a041=(a009*a055);
  a186=(a186+a041);
  a138=(a138/a145);
  a138=(a085*a138);
  a041=(a093*a056);
  a138=(a138-a041);
  a041=(a027*a138);
  a186=(a186+a041);
  a062=(a062-a186);
  if (res[0]!=0) res[0][258]=a062;
  a062=(a079*a034);
  a186=(a022*a055);
  a062=(a062+a186);
  a186=(a088*a138);
  a062=(a062-a186);
  a186=(a079*a154);
  a041=(a022*a063);
  a137=(a088*a177);
  a041=(a041+a137);
  a186=(a186-a041);
  a186=(a186/a121);
  a062=(a062+a186);
  if (res[0]!=0) res[0][259]=a062;
  a055=(a029*a055);
  a034=(a019*a034);
  a055=(a055-a034);
  a138=(a096*a138);
  a055=(a055-a138);
  a063=(a029*a063);
  a177=(a096*a177);
  a063=(a063+a177);
  a154=(a019*a154);
  a063=(a063+a154);
  a063=(a063/a121);
  a055=(a055-a063);
  if (res[0]!=0) res[0][260]=a055;
  if (res[0]!=0) res[0][261]=a000;
  if (res[0]!=0) res[0][262]=a000;
  if (res[0]!=0) res[0][263]=a000;
  if (res[0]!=0) res[0][264]=a000;
  if (res[0]!=0) res[0][265]=a148;
  if (res[0]!=0) res[0][266]=a130;
  if (res[0]!=0) res[0][267]=a056;
  if (res[0]!=0) res[0][268]=a000;
  if (res[0]!=0) res[0][269]=a000;
  a054=(a158-a054);
  a056=arg[1]? arg[1][2] : 0;
  a056=(a073*a056);
  a054=(a054+a056);
  a056=(a054<=a000);
  a130=(a000<=a054);
  a130=(a130+a056);
  a056=(a056/a130);
  a056=(a056/a011);
  a130=(a000<=a054);
  a054=(a054<=a000);
  a054=(a054+a130);
  a130=(a130/a054);
  a130=(a130/a010);
  a056=(a056+a130);
  a056=(-a056);
  if (res[0]!=0) res[0][270]=a056;
  if (res[0]!=0) res[0][271]=a000;
  if (res[0]!=0) res[0][272]=a000;
  if (res[0]!=0) res[0][273]=a000;
  if (res[0]!=0) res[0][274]=a000;
  a056=casadi_sign(a067);
  a013=(a013*a056);
  a013=(a067*a013);
  a013=(a013+a069);
  a075=(a075*a013);
  a025=(a025*a038);
  a075=(a075-a025);
  a025=(a009*a075);
  a090=(a090*a101);
  a038=(a089*a090);
  a025=(a025-a038);
  a095=(a095*a101);
  a101=(a027*a095);
  a025=(a025-a101);
  a025=(a025/a121);
  a101=(a140*a095);
  a038=(a141*a075);
  a101=(a101+a038);
  a101=(a101-a181);
  a181=(a123*a101);
  a016=(a016*a157);
  a157=(a149*a075);
  a140=(a140*a090);
  a157=(a157+a140);
  a016=(a016-a157);
  a157=(a143*a016);
  a181=(a181+a157);
  a141=(a141*a090);
  a149=(a149*a095);
  a141=(a141-a149);
  a190=(a190*a056);
  a190=(a067*a190);
  a190=(a190+a068);
  a141=(a141+a190);
  a150=(a150*a141);
  a181=(a181+a150);
  a181=(a181/a145);
  a150=(a082*a181);
  a143=(a143*a141);
  a190=(a159*a101);
  a143=(a143+a190);
  a160=(a160*a016);
  a143=(a143+a160);
  a160=(a143/a145);
  a190=(a085*a160);
  a150=(a150-a190);
  a089=(a089*a150);
  a143=(a143/a145);
  a143=(a093*a143);
  a123=(a123*a141);
  a159=(a159*a016);
  a123=(a123+a159);
  a146=(a146*a101);
  a123=(a123+a146);
  a146=(a123/a145);
  a082=(a082*a146);
  a143=(a143-a082);
  a009=(a009*a143);
  a089=(a089+a009);
  a123=(a123/a145);
  a085=(a085*a123);
  a093=(a093*a181);
  a085=(a085-a093);
  a027=(a027*a085);
  a089=(a089+a027);
  a025=(a025-a089);
  if (res[0]!=0) res[0][275]=a025;
  a025=(a079*a150);
  a089=(a022*a143);
  a025=(a025+a089);
  a089=(a088*a085);
  a025=(a025-a089);
  a079=(a079*a090);
  a022=(a022*a075);
  a088=(a088*a095);
  a022=(a022+a088);
  a079=(a079-a022);
  a079=(a079/a121);
  a025=(a025+a079);
  if (res[0]!=0) res[0][276]=a025;
  a143=(a029*a143);
  a150=(a019*a150);
  a143=(a143-a150);
  a085=(a096*a085);
  a143=(a143-a085);
  a029=(a029*a075);
  a096=(a096*a095);
  a029=(a029+a096);
  a019=(a019*a090);
  a029=(a029+a019);
  a029=(a029/a121);
  a143=(a143-a029);
  if (res[0]!=0) res[0][277]=a143;
  if (res[0]!=0) res[0][278]=a000;
  if (res[0]!=0) res[0][279]=a000;
  if (res[0]!=0) res[0][280]=a000;
  if (res[0]!=0) res[0][281]=a000;
  if (res[0]!=0) res[0][282]=a160;
  if (res[0]!=0) res[0][283]=a146;
  if (res[0]!=0) res[0][284]=a181;
  if (res[0]!=0) res[0][285]=a000;
  if (res[0]!=0) res[0][286]=a000;
  if (res[0]!=0) res[0][287]=a000;
  a158=(a158-a067);
  a067=arg[1]? arg[1][3] : 0;
  a073=(a073*a067);
  a158=(a158+a073);
  a073=(a158<=a000);
  a067=(a000<=a158);
  a067=(a067+a073);
  a073=(a073/a067);
  a073=(a073/a011);
  a011=(a000<=a158);
  a158=(a158<=a000);
  a158=(a158+a011);
  a011=(a011/a158);
  a011=(a011/a010);
  a073=(a073+a011);
  a073=(-a073);
  if (res[0]!=0) res[0][288]=a073;
  return 0;
}

int iris_gazebo_full_kernel_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_jac_x_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_dx, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_dx;
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_jac_x_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_jac_x_release(int mem) {
}

void iris_gazebo_full_kernel_jac_x_incref(void) {
}

void iris_gazebo_full_kernel_jac_x_decref(void) {
}

casadi_int iris_gazebo_full_kernel_jac_x_n_in(void) { return 4;}

casadi_int iris_gazebo_full_kernel_jac_x_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_jac_x_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_jac_x_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_jac_x_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dx";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_jac_x_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_jac_x_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_jac_x_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_jac_u:(x[17],u[4],d[3],p[36])->(df_du[17x4]) */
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

int iris_gazebo_full_kernel_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_jac_u_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_du, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_du;
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_jac_u_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_jac_u_release(int mem) {
}

void iris_gazebo_full_kernel_jac_u_incref(void) {
}

void iris_gazebo_full_kernel_jac_u_decref(void) {
}

casadi_int iris_gazebo_full_kernel_jac_u_n_in(void) { return 4;}

casadi_int iris_gazebo_full_kernel_jac_u_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_jac_u_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_jac_u_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_jac_u_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_du";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_jac_u_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_jac_u_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_jac_u_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_dynamics_jvp:(x[17],u[4],d[3],p[36],dx[17],du[4],dd[3])->(dxdot[17]) */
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
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130;
  a000=arg[4]? arg[4][3] : 0;
  if (res[0]!=0) res[0][0]=a000;
  a001=arg[4]? arg[4][4] : 0;
  if (res[0]!=0) res[0][1]=a001;
  a002=arg[4]? arg[4][5] : 0;
  if (res[0]!=0) res[0][2]=a002;
  a003=arg[0]? arg[0][13] : 0;
  a004=casadi_fabs(a003);
  a005=(a003*a004);
  a006=arg[3]? arg[3][22] : 0;
  a007=(a005*a006);
  a008=0.;
  a009=1.;
  a010=arg[3]? arg[3][7] : 0;
  a011=arg[0]? arg[0][11] : 0;
  a012=(a010*a011);
  a013=arg[0]? arg[0][4] : 0;
  a014=arg[2]? arg[2][1] : 0;
  a013=(a013-a014);
  a014=arg[0]? arg[0][6] : 0;
  a015=(2.*a014);
  a016=arg[0]? arg[0][7] : 0;
  a017=(a015*a016);
  a018=-2.;
  a019=arg[0]? arg[0][8] : 0;
  a020=(a018*a019);
  a021=arg[0]? arg[0][9] : 0;
  a022=(a020*a021);
  a022=(a017+a022);
  a023=(a013*a022);
  a024=arg[0]? arg[0][3] : 0;
  a025=arg[2]? arg[2][0] : 0;
  a024=(a024-a025);
  a025=(a015*a019);
  a026=(2.*a021);
  a027=(a026*a016);
  a027=(a025+a027);
  a028=(a024*a027);
  a023=(a023-a028);
  a029=arg[0]? arg[0][5] : 0;
  a030=arg[2]? arg[2][2] : 0;
  a029=(a029-a030);
  a030=casadi_sq(a019);
  a030=(2.*a030);
  a031=-1.;
  a032=casadi_sq(a016);
  a032=(2.*a032);
  a031=(a031+a032);
  a032=(a030+a031);
  a033=(a029*a032);
  a023=(a023+a033);
  a033=(a012+a023);
  a034=arg[3]? arg[3][11] : 0;
  a035=arg[0]? arg[0][10] : 0;
  a036=(a034*a035);
  a033=(a033-a036);
  a037=casadi_fabs(a033);
  a038=arg[3]? arg[3][29] : 0;
  a037=(a037/a038);
  a037=(a009-a037);
  a039=casadi_fmax(a008,a037);
  a040=(a007*a039);
  a041=arg[3]? arg[3][32] : 0;
  a042=(a041*a003);
  a043=(a013*a022);
  a028=(a028-a043);
  a043=(a029*a032);
  a028=(a028-a043);
  a036=(a036+a028);
  a036=(a036-a012);
  a012=(a042*a036);
  a040=(a040-a012);
  a012=arg[4]? arg[4][6] : 0;
  a043=(2.*a012);
  a044=(a019*a043);
  a045=arg[4]? arg[4][8] : 0;
  a046=(a015*a045);
  a044=(a044+a046);
  a046=arg[4]? arg[4][9] : 0;
  a047=(2.*a046);
  a048=(a016*a047);
  a049=arg[4]? arg[4][7] : 0;
  a050=(a026*a049);
  a048=(a048+a050);
  a048=(a044+a048);
  a050=(a040*a048);
  a051=arg[4]? arg[4][13] : 0;
  a004=(a004*a051);
  a052=casadi_sign(a003);
  a052=(a052*a051);
  a052=(a003*a052);
  a004=(a004+a052);
  a052=(a006*a004);
  a039=(a039*a052);
  a052=(a008<=a037);
  a037=(a037<=a008);
  a037=(a037+a052);
  a052=(a052/a037);
  a033=casadi_sign(a033);
  a037=arg[4]? arg[4][11] : 0;
  a053=(a010*a037);
  a054=arg[6]? arg[6][1] : 0;
  a001=(a001-a054);
  a054=(a022*a001);
  a055=(a016*a043);
  a056=(a015*a049);
  a055=(a055+a056);
  a018=(a018*a045);
  a018=(a021*a018);
  a020=(a020*a046);
  a018=(a018+a020);
  a018=(a055+a018);
  a020=(a013*a018);
  a054=(a054+a020);
  a020=arg[6]? arg[6][0] : 0;
  a000=(a000-a020);
  a020=(a027*a000);
  a056=(a024*a048);
  a020=(a020+a056);
  a054=(a054-a020);
  a056=arg[6]? arg[6][2] : 0;
  a002=(a002-a056);
  a056=(a032*a002);
  a057=(2.*a019);
  a057=(a057*a045);
  a057=(2.*a057);
  a058=(2.*a016);
  a058=(a058*a049);
  a058=(2.*a058);
  a059=(a057+a058);
  a060=(a029*a059);
  a056=(a056+a060);
  a054=(a054+a056);
  a056=(a053+a054);
  a060=arg[4]? arg[4][10] : 0;
  a061=(a034*a060);
  a056=(a056-a061);
  a033=(a033*a056);
  a033=(a033/a038);
  a052=(a052*a033);
  a007=(a007*a052);
  a039=(a039-a007);
  a007=(a041*a051);
  a036=(a036*a007);
  a007=(a022*a001);
  a052=(a013*a018);
  a007=(a007+a052);
  a020=(a020-a007);
  a007=(a032*a002);
  a052=(a029*a059);
  a007=(a007+a052);
  a020=(a020-a007);
  a061=(a061+a020);
  a061=(a061-a053);
  a042=(a042*a061);
  a036=(a036+a042);
  a039=(a039-a036);
  a036=(a027*a039);
  a050=(a050+a036);
  a036=arg[0]? arg[0][14] : 0;
  a042=casadi_fabs(a036);
  a061=(a036*a042);
  a053=(a061*a006);
  a007=arg[3]? arg[3][8] : 0;
  a052=(a007*a011);
  a033=(a023+a052);
  a056=arg[3]? arg[3][12] : 0;
  a062=(a056*a035);
  a033=(a033-a062);
  a063=casadi_fabs(a033);
  a063=(a063/a038);
  a063=(a009-a063);
  a064=casadi_fmax(a008,a063);
  a065=(a053*a064);
  a066=(a041*a036);
  a062=(a028+a062);
  a062=(a062-a052);
  a052=(a066*a062);
  a065=(a065-a052);
  a052=(a065*a048);
  a067=arg[4]? arg[4][14] : 0;
  a042=(a042*a067);
  a068=casadi_sign(a036);
  a068=(a068*a067);
  a068=(a036*a068);
  a042=(a042+a068);
  a068=(a006*a042);
  a064=(a064*a068);
  a068=(a008<=a063);
  a063=(a063<=a008);
  a063=(a063+a068);
  a068=(a068/a063);
  a033=casadi_sign(a033);
  a063=(a007*a037);
  a069=(a054+a063);
  a070=(a056*a060);
  a069=(a069-a070);
  a033=(a033*a069);
  a033=(a033/a038);
  a068=(a068*a033);
  a053=(a053*a068);
  a064=(a064-a053);
  a053=(a041*a067);
  a062=(a062*a053);
  a070=(a020+a070);
  a070=(a070-a063);
  a066=(a066*a070);
  a062=(a062+a066);
  a064=(a064-a062);
  a062=(a027*a064);
  a052=(a052+a062);
  a050=(a050+a052);
  a052=arg[0]? arg[0][15] : 0;
  a062=casadi_fabs(a052);
  a066=(a062*a006);
  a070=(a066*a052);
  a063=arg[3]? arg[3][9] : 0;
  a053=(a063*a011);
  a068=(a023+a053);
  a033=arg[3]? arg[3][13] : 0;
  a069=(a033*a035);
  a068=(a068-a069);
  a071=casadi_fabs(a068);
  a071=(a071/a038);
  a071=(a009-a071);
  a072=casadi_fmax(a008,a071);
  a073=(a070*a072);
  a074=(a041*a052);
  a069=(a028+a069);
  a069=(a069-a053);
  a053=(a074*a069);
  a073=(a073-a053);
  a053=(a073*a048);
  a075=casadi_sign(a052);
  a076=arg[4]? arg[4][15] : 0;
  a075=(a075*a076);
  a077=(a006*a075);
  a077=(a052*a077);
  a066=(a066*a076);
  a077=(a077+a066);
  a072=(a072*a077);
  a077=(a008<=a071);
  a071=(a071<=a008);
  a071=(a071+a077);
  a077=(a077/a071);
  a068=casadi_sign(a068);
  a071=(a063*a037);
  a066=(a054+a071);
  a078=(a033*a060);
  a066=(a066-a078);
  a068=(a068*a066);
  a068=(a068/a038);
  a077=(a077*a068);
  a070=(a070*a077);
  a072=(a072-a070);
  a070=(a041*a076);
  a069=(a069*a070);
  a078=(a020+a078);
  a078=(a078-a071);
  a074=(a074*a078);
  a069=(a069+a074);
  a072=(a072-a069);
  a069=(a027*a072);
  a053=(a053+a069);
  a050=(a050+a053);
  a053=arg[0]? arg[0][16] : 0;
  a069=casadi_fabs(a053);
  a074=(a069*a006);
  a078=(a074*a053);
  a071=arg[3]? arg[3][10] : 0;
  a070=(a071*a011);
  a023=(a023+a070);
  a077=arg[3]? arg[3][14] : 0;
  a068=(a077*a035);
  a023=(a023-a068);
  a066=casadi_fabs(a023);
  a066=(a066/a038);
  a066=(a009-a066);
  a079=casadi_fmax(a008,a066);
  a080=(a078*a079);
  a081=(a041*a053);
  a068=(a028+a068);
  a068=(a068-a070);
  a070=(a081*a068);
  a080=(a080-a070);
  a070=(a080*a048);
  a082=casadi_sign(a053);
  a083=arg[4]? arg[4][16] : 0;
  a082=(a082*a083);
  a006=(a006*a082);
  a006=(a053*a006);
  a074=(a074*a083);
  a006=(a006+a074);
  a079=(a079*a006);
  a006=(a008<=a066);
  a066=(a066<=a008);
  a066=(a066+a006);
  a006=(a006/a066);
  a023=casadi_sign(a023);
  a066=(a071*a037);
  a054=(a054+a066);
  a074=(a077*a060);
  a054=(a054-a074);
  a023=(a023*a054);
  a023=(a023/a038);
  a006=(a006*a023);
  a078=(a078*a006);
  a079=(a079-a078);
  a041=(a041*a083);
  a068=(a068*a041);
  a074=(a020+a074);
  a074=(a074-a066);
  a081=(a081*a074);
  a068=(a068+a081);
  a079=(a079-a068);
  a068=(a027*a079);
  a070=(a070+a068);
  a050=(a050+a070);
  a009=(a009-a030);
  a030=casadi_sq(a021);
  a030=(2.*a030);
  a009=(a009-a030);
  a070=arg[3]? arg[3][33] : 0;
  a068=1.0000000000000001e-18;
  a081=arg[3]? arg[3][19] : 0;
  a074=arg[0]? arg[0][12] : 0;
  a066=(a081*a074);
  a041=arg[3]? arg[3][21] : 0;
  a078=(a041*a035);
  a066=(a066-a078);
  a078=(2.*a016);
  a006=(a078*a019);
  a023=(a015*a021);
  a038=(a006-a023);
  a054=(a038*a024);
  a030=(a030+a031);
  a031=(a013*a030);
  a054=(a054-a031);
  a031=(a026*a019);
  a017=(a017+a031);
  a031=(a029*a017);
  a054=(a054+a031);
  a031=(a066+a054);
  a084=casadi_sq(a031);
  a068=(a068+a084);
  a084=(a081*a011);
  a028=(a028-a084);
  a085=arg[3]? arg[3][20] : 0;
  a086=(a085*a035);
  a028=(a028+a086);
  a087=casadi_sq(a028);
  a068=(a068+a087);
  a087=(a024*a009);
  a023=(a023+a006);
  a006=(a013*a023);
  a087=(a087+a006);
  a006=(2.*a016);
  a088=(a006*a021);
  a088=(a088-a025);
  a025=(a029*a088);
  a087=(a087+a025);
  a025=(a085*a074);
  a089=(a087-a025);
  a090=(a041*a011);
  a089=(a089+a090);
  a091=casadi_sq(a089);
  a068=(a068+a091);
  a068=sqrt(a068);
  a091=(a009*a000);
  a092=(2.*a021);
  a092=(a092*a046);
  a092=(2.*a092);
  a057=(a057+a092);
  a093=(a024*a057);
  a091=(a091-a093);
  a093=(a023*a001);
  a043=(a021*a043);
  a015=(a015*a046);
  a043=(a043+a015);
  a015=(2.*a049);
  a015=(a019*a015);
  a078=(a078*a045);
  a015=(a015+a078);
  a078=(a043+a015);
  a094=(a013*a078);
  a093=(a093+a094);
  a091=(a091+a093);
  a093=(a088*a002);
  a094=(2.*a049);
  a094=(a021*a094);
  a006=(a006*a046);
  a094=(a094+a006);
  a094=(a094-a044);
  a044=(a029*a094);
  a093=(a093+a044);
  a091=(a091+a093);
  a093=arg[4]? arg[4][12] : 0;
  a044=(a085*a093);
  a006=(a091-a044);
  a095=(a041*a037);
  a006=(a006+a095);
  a096=(a068*a006);
  a097=(2.*a031);
  a098=(a081*a093);
  a099=(a041*a060);
  a098=(a098-a099);
  a015=(a015-a043);
  a024=(a024*a015);
  a000=(a038*a000);
  a024=(a024+a000);
  a001=(a030*a001);
  a092=(a092+a058);
  a013=(a013*a092);
  a001=(a001+a013);
  a024=(a024-a001);
  a002=(a017*a002);
  a047=(a019*a047);
  a026=(a026*a045);
  a047=(a047+a026);
  a055=(a055+a047);
  a029=(a029*a055);
  a002=(a002+a029);
  a024=(a024+a002);
  a002=(a098+a024);
  a097=(a097*a002);
  a029=(2.*a028);
  a047=(a081*a037);
  a020=(a020-a047);
  a026=(a085*a060);
  a020=(a020+a026);
  a029=(a029*a020);
  a097=(a097+a029);
  a029=(2.*a089);
  a029=(a029*a006);
  a097=(a097+a029);
  a029=(2.*a068);
  a097=(a097/a029);
  a029=(a089*a097);
  a096=(a096+a029);
  a096=(a070*a096);
  a029=(a009*a096);
  a089=(a089*a068);
  a089=(a089*a070);
  a070=(a089*a057);
  a029=(a029-a070);
  a050=(a050-a029);
  a029=arg[3]? arg[3][34] : 0;
  a002=(a068*a002);
  a070=(a031*a097);
  a002=(a002+a070);
  a002=(a029*a002);
  a070=(a038*a002);
  a031=(a031*a068);
  a031=(a031*a029);
  a029=(a031*a015);
  a070=(a070+a029);
  a050=(a050-a070);
  a070=arg[3]? arg[3][35] : 0;
  a020=(a068*a020);
  a097=(a028*a097);
  a020=(a020+a097);
  a020=(a070*a020);
  a097=(a027*a020);
  a028=(a028*a068);
  a028=(a028*a070);
  a070=(a028*a048);
  a097=(a097+a070);
  a050=(a050-a097);
  a097=arg[3]? arg[3][31] : 0;
  a070=(a097*a003);
  a068=(a010*a074);
  a068=(a054+a068);
  a029=arg[3]? arg[3][15] : 0;
  a006=(a029*a035);
  a068=(a068-a006);
  a006=(a070*a068);
  a001=(a006*a015);
  a013=(a097*a051);
  a068=(a068*a013);
  a058=(a010*a093);
  a058=(a024+a058);
  a000=(a029*a060);
  a058=(a058-a000);
  a058=(a070*a058);
  a068=(a068+a058);
  a058=(a038*a068);
  a001=(a001+a058);
  a050=(a050-a001);
  a001=(a097*a036);
  a058=(a007*a074);
  a058=(a054+a058);
  a000=arg[3]? arg[3][16] : 0;
  a043=(a000*a035);
  a058=(a058-a043);
  a043=(a001*a058);
  a099=(a043*a015);
  a100=(a097*a067);
  a058=(a058*a100);
  a101=(a007*a093);
  a101=(a024+a101);
  a102=(a000*a060);
  a101=(a101-a102);
  a101=(a001*a101);
  a058=(a058+a101);
  a101=(a038*a058);
  a099=(a099+a101);
  a050=(a050-a099);
  a099=(a097*a052);
  a101=(a063*a074);
  a101=(a054+a101);
  a102=arg[3]? arg[3][17] : 0;
  a103=(a102*a035);
  a101=(a101-a103);
  a103=(a099*a101);
  a104=(a103*a015);
  a105=(a097*a076);
  a101=(a101*a105);
  a106=(a063*a093);
  a106=(a024+a106);
  a107=(a102*a060);
  a106=(a106-a107);
  a106=(a099*a106);
  a101=(a101+a106);
  a106=(a038*a101);
  a104=(a104+a106);
  a050=(a050-a104);
  a104=(a097*a053);
  a106=(a071*a074);
  a054=(a054+a106);
  a106=arg[3]? arg[3][18] : 0;
  a107=(a106*a035);
  a054=(a054-a107);
  a107=(a104*a054);
  a108=(a107*a015);
  a097=(a097*a083);
  a054=(a054*a097);
  a109=(a071*a093);
  a024=(a024+a109);
  a109=(a106*a060);
  a024=(a024-a109);
  a024=(a104*a024);
  a054=(a054+a024);
  a024=(a038*a054);
  a108=(a108+a024);
  a050=(a050-a108);
  a108=(a029*a011);
  a108=(a087+a108);
  a024=(a034*a074);
  a108=(a108-a024);
  a013=(a108*a013);
  a024=(a029*a037);
  a024=(a091+a024);
  a109=(a034*a093);
  a024=(a024-a109);
  a024=(a070*a024);
  a013=(a013+a024);
  a024=(a009*a013);
  a070=(a070*a108);
  a108=(a070*a057);
  a024=(a024-a108);
  a050=(a050-a024);
  a024=(a000*a011);
  a024=(a087+a024);
  a108=(a056*a074);
  a024=(a024-a108);
  a100=(a024*a100);
  a108=(a000*a037);
  a108=(a091+a108);
  a109=(a056*a093);
  a108=(a108-a109);
  a108=(a001*a108);
  a100=(a100+a108);
  a108=(a009*a100);
  a001=(a001*a024);
  a024=(a001*a057);
  a108=(a108-a024);
  a050=(a050-a108);
  a108=(a102*a011);
  a108=(a087+a108);
  a024=(a033*a074);
  a108=(a108-a024);
  a105=(a108*a105);
  a024=(a102*a037);
  a024=(a091+a024);
  a109=(a033*a093);
  a024=(a024-a109);
  a024=(a099*a024);
  a105=(a105+a024);
  a024=(a009*a105);
  a099=(a099*a108);
  a108=(a099*a057);
  a024=(a024-a108);
  a050=(a050-a024);
  a024=(a106*a011);
  a087=(a087+a024);
  a024=(a077*a074);
  a087=(a087-a024);
  a097=(a087*a097);
  a024=(a106*a037);
  a091=(a091+a024);
  a024=(a077*a093);
  a091=(a091-a024);
  a091=(a104*a091);
  a097=(a097+a091);
  a091=(a009*a097);
  a104=(a104*a087);
  a087=(a104*a057);
  a091=(a091-a087);
  a050=(a050-a091);
  a091=arg[3]? arg[3][0] : 0;
  a050=(a050/a091);
  a095=(a095-a044);
  a044=(a074*a095);
  a090=(a090-a025);
  a025=(a090*a093);
  a044=(a044+a025);
  a025=arg[3]? arg[3][5] : 0;
  a087=(a081*a091);
  a024=(a087*a041);
  a025=(a025+a024);
  a024=arg[3]? arg[3][4] : 0;
  a087=(a087*a085);
  a024=(a024+a087);
  a087=(a025*a024);
  a108=arg[3]? arg[3][6] : 0;
  a109=(a085*a041);
  a109=(a109*a091);
  a108=(a108+a109);
  a109=arg[3]? arg[3][1] : 0;
  a110=casadi_sq(a085);
  a111=casadi_sq(a041);
  a112=(a110+a111);
  a112=(a091*a112);
  a109=(a109-a112);
  a112=(a108*a109);
  a087=(a087-a112);
  a029=(a041-a029);
  a112=(a029*a013);
  a010=(a081-a010);
  a113=(a010*a039);
  a112=(a112+a113);
  a000=(a041-a000);
  a113=(a000*a100);
  a112=(a112+a113);
  a007=(a081-a007);
  a113=(a007*a064);
  a112=(a112+a113);
  a102=(a041-a102);
  a113=(a102*a105);
  a112=(a112+a113);
  a063=(a081-a063);
  a113=(a063*a072);
  a112=(a112+a113);
  a106=(a041-a106);
  a113=(a106*a097);
  a112=(a112+a113);
  a071=(a081-a071);
  a113=(a071*a079);
  a112=(a112+a113);
  a113=arg[3]? arg[3][3] : 0;
  a114=casadi_sq(a081);
  a110=(a114+a110);
  a110=(a091*a110);
  a113=(a113-a110);
  a110=(a113*a093);
  a115=(a025*a060);
  a110=(a110+a115);
  a115=(a108*a037);
  a110=(a110+a115);
  a115=4.;
  a116=arg[3]? arg[3][24] : 0;
  a117=(a115*a116);
  a118=(a117*a093);
  a110=(a110+a118);
  a118=(a035*a110);
  a119=(a113*a074);
  a120=(a025*a035);
  a119=(a119+a120);
  a120=(a108*a011);
  a119=(a119+a120);
  a120=(a117*a074);
  a119=(a119+a120);
  a120=(a119*a060);
  a118=(a118+a120);
  a112=(a112+a118);
  a118=(a116*a060);
  a120=(a003*a118);
  a121=(a116*a035);
  a122=(a121*a051);
  a120=(a120+a122);
  a112=(a112+a120);
  a120=(a036*a118);
  a122=(a121*a067);
  a120=(a120+a122);
  a112=(a112+a120);
  a120=(a025*a093);
  a122=(a109*a060);
  a120=(a120+a122);
  a122=(a024*a037);
  a120=(a120+a122);
  a122=(a074*a120);
  a123=(a025*a074);
  a124=(a109*a035);
  a123=(a123+a124);
  a124=(a024*a011);
  a123=(a123+a124);
  a124=(a123*a093);
  a122=(a122+a124);
  a112=(a112-a122);
  a122=(a052*a118);
  a124=(a121*a076);
  a122=(a122+a124);
  a112=(a112-a122);
  a118=(a053*a118);
  a122=(a121*a083);
  a118=(a118+a122);
  a112=(a112-a118);
  a118=(a087*a112);
  a122=(a108*a024);
  a124=arg[3]? arg[3][2] : 0;
  a114=(a114+a111);
  a114=(a091*a114);
  a124=(a124-a114);
  a114=(a025*a124);
  a122=(a122-a114);
  a114=(a124*a037);
  a111=(a108*a093);
  a114=(a114+a111);
  a111=(a024*a060);
  a114=(a114+a111);
  a111=(a074*a114);
  a125=(a124*a011);
  a126=(a108*a074);
  a125=(a125+a126);
  a126=(a024*a035);
  a125=(a125+a126);
  a126=(a125*a093);
  a111=(a111+a126);
  a034=(a085-a034);
  a126=(a034*a039);
  a111=(a111-a126);
  a126=(a029*a068);
  a111=(a111-a126);
  a056=(a085-a056);
  a126=(a056*a064);
  a111=(a111-a126);
  a126=(a000*a058);
  a111=(a111-a126);
  a033=(a085-a033);
  a126=(a033*a072);
  a111=(a111-a126);
  a126=(a102*a101);
  a111=(a111-a126);
  a077=(a085-a077);
  a126=(a077*a079);
  a111=(a111-a126);
  a126=(a106*a054);
  a111=(a111-a126);
  a110=(a011*a110);
  a126=(a119*a037);
  a110=(a110+a126);
  a111=(a111-a110);
  a110=(a116*a037);
  a126=(a003*a110);
  a127=(a116*a011);
  a128=(a127*a051);
  a126=(a126+a128);
  a111=(a111-a126);
  a110=(a036*a110);
  a126=(a127*a067);
  a110=(a110+a126);
  a111=(a111-a110);
  a110=(a116*a076);
  a110=(a011*a110);
  a126=(a116*a052);
  a128=(a126*a037);
  a110=(a110+a128);
  a111=(a111+a110);
  a110=(a116*a083);
  a110=(a011*a110);
  a128=(a116*a053);
  a129=(a128*a037);
  a110=(a110+a129);
  a111=(a111+a110);
  a110=(a122*a111);
  a118=(a118+a110);
  a110=(a124*a109);
  a129=casadi_sq(a024);
  a110=(a110-a129);
  a120=(a011*a120);
  a130=(a123*a037);
  a120=(a120+a130);
  a130=(a010*a068);
  a120=(a120+a130);
  a130=(a007*a058);
  a120=(a120+a130);
  a130=(a063*a101);
  a120=(a120+a130);
  a130=(a071*a054);
  a120=(a120+a130);
  a114=(a035*a114);
  a130=(a125*a060);
  a114=(a114+a130);
  a120=(a120-a114);
  a114=arg[3]? arg[3][23] : 0;
  a004=(a114*a004);
  a120=(a120-a004);
  a042=(a114*a042);
  a120=(a120-a042);
  a042=(a034*a013);
  a120=(a120-a042);
  a042=(a056*a100);
  a120=(a120-a042);
  a042=(a033*a105);
  a120=(a120-a042);
  a042=(a077*a097);
  a120=(a120-a042);
  a075=(a114*a075);
  a075=(a052*a075);
  a062=(a062*a114);
  a042=(a062*a076);
  a075=(a075+a042);
  a120=(a120+a075);
  a082=(a114*a082);
  a082=(a053*a082);
  a069=(a069*a114);
  a075=(a069*a083);
  a082=(a082+a075);
  a120=(a120+a082);
  a082=(a110*a120);
  a118=(a118+a082);
  a082=(a113*a124);
  a082=(a082*a109);
  a075=(a113*a129);
  a042=casadi_sq(a025);
  a004=(a042*a124);
  a075=(a075+a004);
  a004=casadi_sq(a108);
  a130=(a004*a109);
  a075=(a075+a130);
  a129=(a117*a129);
  a075=(a075+a129);
  a082=(a082-a075);
  a075=(2.*a025);
  a075=(a075*a108);
  a075=(a075*a024);
  a082=(a082+a075);
  a115=(a115*a124);
  a115=(a115*a109);
  a115=(a115*a116);
  a082=(a082+a115);
  a118=(a118/a082);
  a115=(a081*a118);
  a044=(a044+a115);
  a115=(a122*a120);
  a025=(a025*a108);
  a108=(a113*a024);
  a025=(a025-a108);
  a024=(a117*a024);
  a025=(a025-a024);
  a024=(a025*a112);
  a115=(a115+a024);
  a024=(a113*a124);
  a024=(a024-a004);
  a124=(a124*a117);
  a024=(a024+a124);
  a124=(a024*a111);
  a115=(a115+a124);
  a124=(a115/a082);
  a004=(a041*a124);
  a044=(a044-a004);
  a026=(a026-a047);
  a047=(a035*a026);
  a086=(a086-a084);
  a084=(a086*a060);
  a047=(a047+a084);
  a044=(a044-a047);
  a038=(a038*a044);
  a047=(a090*a074);
  a084=(a070*a029);
  a004=(a010*a040);
  a084=(a084+a004);
  a004=(a001*a000);
  a084=(a084+a004);
  a004=(a007*a065);
  a084=(a084+a004);
  a004=(a099*a102);
  a084=(a084+a004);
  a004=(a063*a073);
  a084=(a084+a004);
  a004=(a104*a106);
  a084=(a084+a004);
  a004=(a071*a080);
  a084=(a084+a004);
  a004=(a119*a035);
  a084=(a084+a004);
  a004=(a121*a003);
  a084=(a084+a004);
  a004=(a121*a036);
  a084=(a084+a004);
  a004=(a123*a074);
  a084=(a084-a004);
  a004=(a121*a052);
  a084=(a084-a004);
  a121=(a121*a053);
  a084=(a084-a121);
  a121=(a087*a084);
  a004=(a125*a074);
  a108=(a034*a040);
  a004=(a004-a108);
  a029=(a006*a029);
  a004=(a004-a029);
  a029=(a056*a065);
  a004=(a004-a029);
  a000=(a043*a000);
  a004=(a004-a000);
  a000=(a033*a073);
  a004=(a004-a000);
  a102=(a103*a102);
  a004=(a004-a102);
  a102=(a077*a080);
  a004=(a004-a102);
  a106=(a107*a106);
  a004=(a004-a106);
  a119=(a119*a011);
  a004=(a004-a119);
  a119=(a127*a003);
  a004=(a004-a119);
  a127=(a127*a036);
  a004=(a004-a127);
  a126=(a126*a011);
  a004=(a004+a126);
  a128=(a128*a011);
  a004=(a004+a128);
  a128=(a122*a004);
  a121=(a121+a128);
  a123=(a123*a011);
  a010=(a010*a006);
  a123=(a123+a010);
  a007=(a007*a043);
  a123=(a123+a007);
  a063=(a063*a103);
  a123=(a123+a063);
  a071=(a071*a107);
  a123=(a123+a071);
  a125=(a125*a035);
  a123=(a123-a125);
  a005=(a005*a114);
  a123=(a123-a005);
  a061=(a061*a114);
  a123=(a123-a061);
  a034=(a034*a070);
  a123=(a123-a034);
  a056=(a056*a001);
  a123=(a123-a056);
  a033=(a033*a099);
  a123=(a123-a033);
  a077=(a077*a104);
  a123=(a123-a077);
  a062=(a062*a052);
  a123=(a123+a062);
  a069=(a069*a053);
  a123=(a123+a069);
  a110=(a123*a110);
  a121=(a121+a110);
  a121=(a121/a082);
  a110=(a121*a081);
  a047=(a047+a110);
  a122=(a123*a122);
  a110=(a084*a025);
  a122=(a122+a110);
  a024=(a004*a024);
  a122=(a122+a024);
  a024=(a122/a082);
  a024=(a024*a041);
  a047=(a047-a024);
  a024=(a086*a035);
  a047=(a047-a024);
  a015=(a047*a015);
  a038=(a038+a015);
  a015=(a035*a098);
  a024=(a066*a060);
  a015=(a015+a024);
  a120=(a087*a120);
  a111=(a025*a111);
  a120=(a120+a111);
  a113=(a113*a109);
  a113=(a113-a042);
  a109=(a109*a117);
  a113=(a113+a109);
  a112=(a113*a112);
  a120=(a120+a112);
  a112=(a120/a082);
  a109=(a081*a112);
  a015=(a015-a109);
  a095=(a011*a095);
  a109=(a090*a037);
  a095=(a095+a109);
  a015=(a015-a095);
  a115=(a115/a082);
  a115=(a085*a115);
  a015=(a015+a115);
  a027=(a027*a015);
  a115=(a066*a035);
  a123=(a123*a087);
  a004=(a004*a025);
  a123=(a123+a004);
  a084=(a084*a113);
  a123=(a123+a084);
  a084=(a123/a082);
  a084=(a084*a081);
  a115=(a115-a084);
  a090=(a090*a011);
  a115=(a115-a090);
  a122=(a122/a082);
  a122=(a122*a085);
  a115=(a115+a122);
  a048=(a115*a048);
  a027=(a027+a048);
  a038=(a038+a027);
  a026=(a011*a026);
  a027=(a086*a037);
  a026=(a026+a027);
  a098=(a074*a098);
  a027=(a066*a093);
  a098=(a098+a027);
  a026=(a026-a098);
  a098=(a085*a118);
  a026=(a026-a098);
  a120=(a120/a082);
  a120=(a041*a120);
  a026=(a026+a120);
  a009=(a009*a026);
  a086=(a086*a011);
  a066=(a066*a074);
  a086=(a086-a066);
  a121=(a121*a085);
  a086=(a086-a121);
  a123=(a123/a082);
  a123=(a123*a041);
  a086=(a086+a123);
  a057=(a086*a057);
  a009=(a009-a057);
  a038=(a038+a009);
  a050=(a050-a038);
  if (res[0]!=0) res[0][3]=a050;
  a050=(a030*a044);
  a038=(a047*a092);
  a050=(a050+a038);
  a038=(a022*a015);
  a009=(a115*a018);
  a038=(a038+a009);
  a050=(a050+a038);
  a038=(a023*a026);
  a009=(a086*a078);
  a038=(a038+a009);
  a050=(a050-a038);
  a038=(a030*a002);
  a009=(a031*a092);
  a038=(a038+a009);
  a009=(a040*a018);
  a057=(a022*a039);
  a009=(a009+a057);
  a057=(a065*a018);
  a123=(a022*a064);
  a057=(a057+a123);
  a009=(a009+a057);
  a057=(a073*a018);
  a123=(a022*a072);
  a057=(a057+a123);
  a009=(a009+a057);
  a057=(a080*a018);
  a123=(a022*a079);
  a057=(a057+a123);
  a009=(a009+a057);
  a057=(a023*a096);
  a123=(a089*a078);
  a057=(a057+a123);
  a009=(a009+a057);
  a038=(a038-a009);
  a022=(a022*a020);
  a018=(a028*a018);
  a022=(a022+a018);
  a038=(a038+a022);
  a022=(a070*a078);
  a018=(a023*a013);
  a022=(a022+a018);
  a038=(a038-a022);
  a022=(a001*a078);
  a018=(a023*a100);
  a022=(a022+a018);
  a038=(a038-a022);
  a022=(a099*a078);
  a018=(a023*a105);
  a022=(a022+a018);
  a038=(a038-a022);
  a078=(a104*a078);
  a023=(a023*a097);
  a078=(a078+a023);
  a038=(a038-a078);
  a078=(a006*a092);
  a023=(a030*a068);
  a078=(a078+a023);
  a038=(a038+a078);
  a078=(a043*a092);
  a023=(a030*a058);
  a078=(a078+a023);
  a038=(a038+a078);
  a078=(a103*a092);
  a023=(a030*a101);
  a078=(a078+a023);
  a038=(a038+a078);
  a092=(a107*a092);
  a030=(a030*a054);
  a092=(a092+a030);
  a038=(a038+a092);
  a038=(a038/a091);
  a050=(a050+a038);
  if (res[0]!=0) res[0][4]=a050;
  a015=(a032*a015);
  a115=(a115*a059);
  a015=(a015+a115);
  a044=(a017*a044);
  a047=(a047*a055);
  a044=(a044+a047);
  a015=(a015-a044);
  a026=(a088*a026);
  a086=(a086*a094);
  a026=(a026+a086);
  a015=(a015-a026);
  a020=(a032*a020);
  a028=(a028*a059);
  a020=(a020+a028);
  a040=(a040*a059);
  a039=(a032*a039);
  a040=(a040+a039);
  a065=(a065*a059);
  a064=(a032*a064);
  a065=(a065+a064);
  a040=(a040+a065);
  a073=(a073*a059);
  a072=(a032*a072);
  a073=(a073+a072);
  a040=(a040+a073);
  a080=(a080*a059);
  a032=(a032*a079);
  a080=(a080+a032);
  a040=(a040+a080);
  a096=(a088*a096);
  a089=(a089*a094);
  a096=(a096+a089);
  a040=(a040+a096);
  a002=(a017*a002);
  a031=(a031*a055);
  a002=(a002+a031);
  a040=(a040+a002);
  a020=(a020-a040);
  a070=(a070*a094);
  a013=(a088*a013);
  a070=(a070+a013);
  a020=(a020-a070);
  a001=(a001*a094);
  a100=(a088*a100);
  a001=(a001+a100);
  a020=(a020-a001);
  a099=(a099*a094);
  a105=(a088*a105);
  a099=(a099+a105);
  a020=(a020-a099);
  a104=(a104*a094);
  a088=(a088*a097);
  a104=(a104+a088);
  a020=(a020-a104);
  a006=(a006*a055);
  a068=(a017*a068);
  a006=(a006+a068);
  a020=(a020-a006);
  a043=(a043*a055);
  a058=(a017*a058);
  a043=(a043+a058);
  a020=(a020-a043);
  a103=(a103*a055);
  a101=(a017*a101);
  a103=(a103+a101);
  a020=(a020-a103);
  a107=(a107*a055);
  a017=(a017*a054);
  a107=(a107+a017);
  a020=(a020-a107);
  a020=(a020/a091);
  a015=(a015+a020);
  if (res[0]!=0) res[0][5]=a015;
  a015=5.0000000000000000e-01;
  a060=(a015*a060);
  a020=(a016*a060);
  a035=(a015*a035);
  a091=(a035*a049);
  a020=(a020+a091);
  a091=(a015*a045);
  a107=(a011*a091);
  a017=(a015*a019);
  a054=(a017*a037);
  a107=(a107+a054);
  a020=(a020+a107);
  a107=(a015*a046);
  a054=(a074*a107);
  a055=(a015*a021);
  a103=(a055*a093);
  a054=(a054+a103);
  a020=(a020+a054);
  a020=(-a020);
  if (res[0]!=0) res[0][6]=a020;
  a020=(a014*a060);
  a054=(a035*a012);
  a020=(a020+a054);
  a091=(a074*a091);
  a017=(a017*a093);
  a091=(a091+a017);
  a020=(a020+a091);
  a107=(a011*a107);
  a055=(a055*a037);
  a107=(a107+a055);
  a020=(a020-a107);
  if (res[0]!=0) res[0][7]=a020;
  a021=(a021*a060);
  a046=(a035*a046);
  a021=(a021+a046);
  a012=(a015*a012);
  a046=(a011*a012);
  a014=(a015*a014);
  a020=(a014*a037);
  a046=(a046+a020);
  a021=(a021+a046);
  a049=(a015*a049);
  a046=(a074*a049);
  a015=(a015*a016);
  a016=(a015*a093);
  a046=(a046+a016);
  a021=(a021-a046);
  if (res[0]!=0) res[0][8]=a021;
  a074=(a074*a012);
  a014=(a014*a093);
  a074=(a074+a014);
  a011=(a011*a049);
  a015=(a015*a037);
  a011=(a011+a015);
  a074=(a074+a011);
  a019=(a019*a060);
  a035=(a035*a045);
  a019=(a019+a035);
  a074=(a074-a019);
  if (res[0]!=0) res[0][9]=a074;
  if (res[0]!=0) res[0][10]=a124;
  if (res[0]!=0) res[0][11]=a112;
  if (res[0]!=0) res[0][12]=a118;
  a118=arg[3]? arg[3][26] : 0;
  a003=(a118-a003);
  a112=arg[3]? arg[3][25] : 0;
  a124=arg[1]? arg[1][0] : 0;
  a124=(a112*a124);
  a003=(a003+a124);
  a124=(a003<=a008);
  a074=(a008<=a003);
  a074=(a074+a124);
  a124=(a124/a074);
  a074=arg[5]? arg[5][0] : 0;
  a074=(a112*a074);
  a074=(a074-a051);
  a124=(a124*a074);
  a051=arg[3]? arg[3][28] : 0;
  a124=(a124/a051);
  a019=(a008<=a003);
  a003=(a003<=a008);
  a003=(a003+a019);
  a019=(a019/a003);
  a019=(a019*a074);
  a074=arg[3]? arg[3][27] : 0;
  a019=(a019/a074);
  a124=(a124+a019);
  if (res[0]!=0) res[0][13]=a124;
  a036=(a118-a036);
  a124=arg[1]? arg[1][1] : 0;
  a124=(a112*a124);
  a036=(a036+a124);
  a124=(a036<=a008);
  a019=(a008<=a036);
  a019=(a019+a124);
  a124=(a124/a019);
  a019=arg[5]? arg[5][1] : 0;
  a019=(a112*a019);
  a019=(a019-a067);
  a124=(a124*a019);
  a124=(a124/a051);
  a067=(a008<=a036);
  a036=(a036<=a008);
  a036=(a036+a067);
  a067=(a067/a036);
  a067=(a067*a019);
  a067=(a067/a074);
  a124=(a124+a067);
  if (res[0]!=0) res[0][14]=a124;
  a052=(a118-a052);
  a124=arg[1]? arg[1][2] : 0;
  a124=(a112*a124);
  a052=(a052+a124);
  a124=(a052<=a008);
  a067=(a008<=a052);
  a067=(a067+a124);
  a124=(a124/a067);
  a067=arg[5]? arg[5][2] : 0;
  a067=(a112*a067);
  a067=(a067-a076);
  a124=(a124*a067);
  a124=(a124/a051);
  a076=(a008<=a052);
  a052=(a052<=a008);
  a052=(a052+a076);
  a076=(a076/a052);
  a076=(a076*a067);
  a076=(a076/a074);
  a124=(a124+a076);
  if (res[0]!=0) res[0][15]=a124;
  a118=(a118-a053);
  a053=arg[1]? arg[1][3] : 0;
  a053=(a112*a053);
  a118=(a118+a053);
  a053=(a118<=a008);
  a124=(a008<=a118);
  a124=(a124+a053);
  a053=(a053/a124);
  a124=arg[5]? arg[5][3] : 0;
  a112=(a112*a124);
  a112=(a112-a083);
  a053=(a053*a112);
  a053=(a053/a051);
  a051=(a008<=a118);
  a118=(a118<=a008);
  a118=(a118+a051);
  a051=(a051/a118);
  a051=(a051*a112);
  a051=(a051/a074);
  a053=(a053+a051);
  if (res[0]!=0) res[0][16]=a053;
  return 0;
}

int iris_gazebo_full_kernel_dynamics_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_dynamics_jvp_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, const casadi_real* dx, const casadi_real* du, const casadi_real* dd, casadi_real* dxdot, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int iris_gazebo_full_kernel_dynamics_jvp_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_dynamics_jvp_release(int mem) {
}

void iris_gazebo_full_kernel_dynamics_jvp_incref(void) {
}

void iris_gazebo_full_kernel_dynamics_jvp_decref(void) {
}

casadi_int iris_gazebo_full_kernel_dynamics_jvp_n_in(void) { return 7;}

casadi_int iris_gazebo_full_kernel_dynamics_jvp_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_dynamics_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_dynamics_jvp_name_in(casadi_int i) {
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

const char* iris_gazebo_full_kernel_dynamics_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dxdot";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_dynamics_jvp_sparsity_in(casadi_int i) {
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

const casadi_int* iris_gazebo_full_kernel_dynamics_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_dynamics_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_dynamics_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_attitude:(x[17])->(euler[3]) */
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

int iris_gazebo_full_kernel_attitude(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_attitude_unrolled(const casadi_real* x, casadi_real* euler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = euler;
  return casadi_f5(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_attitude_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_attitude_release(int mem) {
}

void iris_gazebo_full_kernel_attitude_incref(void) {
}

void iris_gazebo_full_kernel_attitude_decref(void) {
}

casadi_int iris_gazebo_full_kernel_attitude_n_in(void) { return 1;}

casadi_int iris_gazebo_full_kernel_attitude_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_attitude_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_attitude_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_attitude_name_out(casadi_int i) {
  switch (i) {
    case 0: return "euler";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_attitude_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_attitude_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_attitude_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_attitude_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_attitude_jvp:(x[17],dx[17])->(deuler[3]) */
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

int iris_gazebo_full_kernel_attitude_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_attitude_jvp_unrolled(const casadi_real* x, const casadi_real* dx, casadi_real* deuler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = dx;
  res[0] = deuler;
  return casadi_f6(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_attitude_jvp_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_attitude_jvp_release(int mem) {
}

void iris_gazebo_full_kernel_attitude_jvp_incref(void) {
}

void iris_gazebo_full_kernel_attitude_jvp_decref(void) {
}

casadi_int iris_gazebo_full_kernel_attitude_jvp_n_in(void) { return 2;}

casadi_int iris_gazebo_full_kernel_attitude_jvp_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_attitude_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_attitude_jvp_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "dx";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_attitude_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "deuler";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_attitude_jvp_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_attitude_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_attitude_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_attitude_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_ground:(x[17])->(x_ground[17]) */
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

int iris_gazebo_full_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f7(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_ground_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_ground_release(int mem) {
}

void iris_gazebo_full_kernel_ground_incref(void) {
}

void iris_gazebo_full_kernel_ground_decref(void) {
}

casadi_int iris_gazebo_full_kernel_ground_n_in(void) { return 1;}

casadi_int iris_gazebo_full_kernel_ground_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_mixer:(p[36])->(A[4x4],B[4x4]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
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
  a06=(-a05);
  if (res[0]!=0) res[0][3]=a06;
  if (res[0]!=0) res[0][4]=a00;
  a07=arg[0]? arg[0][12] : 0;
  a07=(a07-a02);
  a08=(a00*a07);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[0]? arg[0][8] : 0;
  a08=(a03-a08);
  a09=(a00*a08);
  if (res[0]!=0) res[0][6]=a09;
  if (res[0]!=0) res[0][7]=a06;
  if (res[0]!=0) res[0][8]=a00;
  a06=arg[0]? arg[0][13] : 0;
  a06=(a06-a02);
  a09=(a00*a06);
  if (res[0]!=0) res[0][9]=a09;
  a09=arg[0]? arg[0][9] : 0;
  a09=(a03-a09);
  a10=(a00*a09);
  if (res[0]!=0) res[0][10]=a10;
  if (res[0]!=0) res[0][11]=a05;
  if (res[0]!=0) res[0][12]=a00;
  a10=arg[0]? arg[0][14] : 0;
  a10=(a10-a02);
  a02=(a00*a10);
  if (res[0]!=0) res[0][13]=a02;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03-a02);
  a02=(a00*a03);
  if (res[0]!=0) res[0][14]=a02;
  if (res[0]!=0) res[0][15]=a05;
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
  if (res[1]!=0) res[1][7]=a00;
  if (res[1]!=0) res[1][8]=a02;
  if (res[1]!=0) res[1][9]=a06;
  if (res[1]!=0) res[1][10]=a09;
  if (res[1]!=0) res[1][11]=a05;
  if (res[1]!=0) res[1][12]=a02;
  if (res[1]!=0) res[1][13]=a10;
  if (res[1]!=0) res[1][14]=a03;
  if (res[1]!=0) res[1][15]=a05;
  return 0;
}

int iris_gazebo_full_kernel_mixer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_mixer_unrolled(const casadi_real* p, casadi_real* A, casadi_real* B, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = p;
  res[0] = A;
  res[1] = B;
  return casadi_f8(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_mixer_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_mixer_release(int mem) {
}

void iris_gazebo_full_kernel_mixer_incref(void) {
}

void iris_gazebo_full_kernel_mixer_decref(void) {
}

casadi_int iris_gazebo_full_kernel_mixer_n_in(void) { return 1;}

casadi_int iris_gazebo_full_kernel_mixer_n_out(void) { return 2;}

casadi_real iris_gazebo_full_kernel_mixer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_mixer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_mixer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "B";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_mixer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_mixer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s7;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_mixer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_mixer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_allocation:(wrench[4],p[36])->(F[4]) */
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
  a08=(a08-a13);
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
  a19=(a19+a21);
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
  a23=(a23-a07);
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
  a13=(a13-a03);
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
  a07=(a07+a11);
  a11=(a07*a23);
  a03=(a03+a11);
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
  a07=(a07-a06);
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
  a25=(a25-a02);
  a07=(a07/a11);
  a02=(a25*a07);
  a06=(a06+a02);
  a02=(a06*a01);
  a17=(a17-a02);
  a02=casadi_sq(a17);
  a27=(a06*a26);
  a14=(a14-a27);
  a27=casadi_sq(a14);
  a02=(a02+a27);
  a27=(a06*a05);
  a16=(a16-a27);
  a27=casadi_sq(a16);
  a02=(a02+a27);
  a27=(a06*a07);
  a25=(a25-a27);
  a27=casadi_sq(a25);
  a02=(a02+a27);
  a02=sqrt(a02);
  a17=(a17/a02);
  a17=(a17*a00);
  a14=(a14/a02);
  a14=(a14*a09);
  a17=(a17+a14);
  a16=(a16/a02);
  a16=(a16*a10);
  a17=(a17+a16);
  a25=(a25/a02);
  a25=(a25*a12);
  a17=(a17+a25);
  a17=(a17/a02);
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
  a21=(a21+a23);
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

int iris_gazebo_full_kernel_allocation(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_allocation_unrolled(const casadi_real* wrench, const casadi_real* p, casadi_real* F, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = wrench;
  arg[1] = p;
  res[0] = F;
  return casadi_f9(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_allocation_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_allocation_release(int mem) {
}

void iris_gazebo_full_kernel_allocation_incref(void) {
}

void iris_gazebo_full_kernel_allocation_decref(void) {
}

casadi_int iris_gazebo_full_kernel_allocation_n_in(void) { return 2;}

casadi_int iris_gazebo_full_kernel_allocation_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_allocation_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_allocation_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrench";
    case 1: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_allocation_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_allocation_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_allocation_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_allocation_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_allocation_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_hover_trim:(z,p[36])->(x[17],u[4]) */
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
  a08=arg[1]? arg[1][30] : 0;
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
  a15=(a15+a18);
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
  a20=(a20-a06);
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
  a23=(a23-a03);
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
  a06=(a06+a13);
  a13=(a06*a20);
  a07=(a07+a13);
  a13=(a07*a18);
  a00=(a00-a13);
  a13=casadi_sq(a00);
  a05=(a07*a16);
  a24=(a24-a05);
  a05=casadi_sq(a24);
  a13=(a13+a05);
  a05=(a07*a17);
  a04=(a04-a05);
  a05=casadi_sq(a04);
  a13=(a13+a05);
  a05=(a07*a20);
  a06=(a06-a05);
  a05=casadi_sq(a06);
  a13=(a13+a05);
  a13=sqrt(a13);
  a00=(a00/a13);
  a05=(a14*a00);
  a16=(a21*a16);
  a11=(a11-a16);
  a24=(a24/a13);
  a16=(a11*a24);
  a05=(a05+a16);
  a17=(a21*a17);
  a12=(a12-a17);
  a04=(a04/a13);
  a17=(a12*a04);
  a05=(a05+a17);
  a20=(a21*a20);
  a22=(a22-a20);
  a06=(a06/a13);
  a20=(a22*a06);
  a05=(a05+a20);
  a20=(a05*a00);
  a14=(a14-a20);
  a20=casadi_sq(a14);
  a24=(a05*a24);
  a11=(a11-a24);
  a11=casadi_sq(a11);
  a20=(a20+a11);
  a04=(a05*a04);
  a12=(a12-a04);
  a12=casadi_sq(a12);
  a20=(a20+a12);
  a06=(a05*a06);
  a22=(a22-a06);
  a22=casadi_sq(a22);
  a20=(a20+a22);
  a20=sqrt(a20);
  a14=(a14/a20);
  a14=(a14*a08);
  a14=(a14/a20);
  a10=(a10*a14);
  a09=(a09-a10);
  a00=(a00*a08);
  a05=(a05*a14);
  a00=(a00-a05);
  a00=(a00/a13);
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
  a09=sqrt(a09);
  if (res[0]!=0) res[0][13]=a09;
  a18=sqrt(a18);
  if (res[0]!=0) res[0][14]=a18;
  a00=sqrt(a00);
  if (res[0]!=0) res[0][15]=a00;
  a14=sqrt(a14);
  if (res[0]!=0) res[0][16]=a14;
  a01=arg[1]? arg[1][26] : 0;
  a09=(a09-a01);
  a15=arg[1]? arg[1][25] : 0;
  a09=(a09/a15);
  if (res[1]!=0) res[1][0]=a09;
  a18=(a18-a01);
  a18=(a18/a15);
  if (res[1]!=0) res[1][1]=a18;
  a00=(a00-a01);
  a00=(a00/a15);
  if (res[1]!=0) res[1][2]=a00;
  a14=(a14-a01);
  a14=(a14/a15);
  if (res[1]!=0) res[1][3]=a14;
  return 0;
}

int iris_gazebo_full_kernel_hover_trim(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_hover_trim_unrolled(const casadi_real* z, const casadi_real* p, casadi_real* x, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = z;
  arg[1] = p;
  res[0] = x;
  res[1] = u;
  return casadi_f10(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_hover_trim_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_hover_trim_release(int mem) {
}

void iris_gazebo_full_kernel_hover_trim_incref(void) {
}

void iris_gazebo_full_kernel_hover_trim_decref(void) {
}

casadi_int iris_gazebo_full_kernel_hover_trim_n_in(void) { return 2;}

casadi_int iris_gazebo_full_kernel_hover_trim_n_out(void) { return 2;}

casadi_real iris_gazebo_full_kernel_hover_trim_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_hover_trim_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_hover_trim_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_hover_trim_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_hover_trim_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_hover_trim_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_hover_trim_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_thrust_to_command:(F[4],p[36])->(u[4]) */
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

int iris_gazebo_full_kernel_thrust_to_command(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_thrust_to_command_unrolled(const casadi_real* F, const casadi_real* p, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = F;
  arg[1] = p;
  res[0] = u;
  return casadi_f11(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_thrust_to_command_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_thrust_to_command_release(int mem) {
}

void iris_gazebo_full_kernel_thrust_to_command_incref(void) {
}

void iris_gazebo_full_kernel_thrust_to_command_decref(void) {
}

casadi_int iris_gazebo_full_kernel_thrust_to_command_n_in(void) { return 2;}

casadi_int iris_gazebo_full_kernel_thrust_to_command_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_thrust_to_command_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_thrust_to_command_name_in(casadi_int i) {
  switch (i) {
    case 0: return "F";
    case 1: return "p";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_thrust_to_command_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_thrust_to_command_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_thrust_to_command_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_thrust_to_command_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_thrust_to_command_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_actuators:(omega[4],u[4],air[12],height[4],air_c[3],p[36])->(force[12],drag[4],rate[4],body_force[3]) */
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

int iris_gazebo_full_kernel_actuators(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_actuators_unrolled(const casadi_real* omega, const casadi_real* u, const casadi_real* air, const casadi_real* height, const casadi_real* air_c, const casadi_real* p, casadi_real* force, casadi_real* drag, casadi_real* rate, casadi_real* body_force, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int iris_gazebo_full_kernel_actuators_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_actuators_release(int mem) {
}

void iris_gazebo_full_kernel_actuators_incref(void) {
}

void iris_gazebo_full_kernel_actuators_decref(void) {
}

casadi_int iris_gazebo_full_kernel_actuators_n_in(void) { return 6;}

casadi_int iris_gazebo_full_kernel_actuators_n_out(void) { return 4;}

casadi_real iris_gazebo_full_kernel_actuators_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_actuators_name_in(casadi_int i) {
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

const char* iris_gazebo_full_kernel_actuators_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force";
    case 1: return "drag";
    case 2: return "rate";
    case 3: return "body_force";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_actuators_sparsity_in(casadi_int i) {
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

const casadi_int* iris_gazebo_full_kernel_actuators_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_actuators_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_actuators_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_full_kernel_dynamics_setup:(i0[36])->(o0[32]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int iris_gazebo_full_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f13(arg, res, iw, w, mem);
}

int iris_gazebo_full_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void iris_gazebo_full_kernel_dynamics_setup_release(int mem) {
}

void iris_gazebo_full_kernel_dynamics_setup_incref(void) {
}

void iris_gazebo_full_kernel_dynamics_setup_decref(void) {
}

casadi_int iris_gazebo_full_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int iris_gazebo_full_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_full_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_full_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_full_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    default: return 0;
  }
}

int iris_gazebo_full_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_full_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


