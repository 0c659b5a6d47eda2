/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) quad_x450_camera_paper_geometric_casadi_ ## ID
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
void quad_x450_camera_paper_geometric_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int quad_x450_camera_paper_geometric_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int quad_x450_camera_paper_geometric_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {25, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {35, 1, 1};
static const casadi_int casadi_s4[3] = {13, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {17, 1, 1};
static const casadi_int casadi_s7[3] = {4, 1, 1};
static const casadi_int casadi_s8[3] = {98, 1, 1};

/* quad_x450_camera_paper_geometric_kernel_controller:(i0[25],i1[3],i2[14],i3[35],i4[13],i5,i6[17])->(o0[4],o1[3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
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
  a08=arg[3]? arg[3][34] : 0;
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
  a32=arg[6]? arg[6][0] : 0;
  a33=(a31*a32);
  a34=casadi_sq(a33);
  a29=(a29+a34);
  a29=sqrt(a29);
  a29=(1./a29);
  a34=arg[3]? arg[3][14] : 0;
  a35=arg[6]? arg[6][1] : 0;
  a27=(a27*a35);
  a36=(a34*a27);
  a36=(a29+a36);
  a37=arg[3]? arg[3][10] : 0;
  a30=(a30*a35);
  a38=(a37*a30);
  a36=(a36+a38);
  a38=(a33*a35);
  a39=(a33*a38);
  a36=(a36-a39);
  a40=(a36*a35);
  a40=(a04-a40);
  a41=arg[3]? arg[3][12] : 0;
  a42=(a41*a27);
  a42=(a29+a42);
  a43=arg[3]? arg[3][8] : 0;
  a44=(a43*a30);
  a42=(a42+a44);
  a42=(a42+a39);
  a44=(a42*a35);
  a44=(a04-a44);
  a45=arg[6]? arg[6][2] : 0;
  a44=(a44*a45);
  a46=(a40*a44);
  a47=(a36*a27);
  a34=(a34-a47);
  a47=(a42*a27);
  a41=(a41-a47);
  a41=(a41*a45);
  a47=(a34*a41);
  a46=(a46+a47);
  a47=(a36*a30);
  a47=(a47-a37);
  a37=(a42*a30);
  a37=(a37-a43);
  a37=(a37*a45);
  a43=(a47*a37);
  a46=(a46+a43);
  a43=(a36*a38);
  a43=(a33+a43);
  a48=(a42*a38);
  a48=(a48-a33);
  a48=(a48*a45);
  a49=(a43*a48);
  a46=(a46+a49);
  a49=(a46*a44);
  a40=(a40-a49);
  a49=arg[3]? arg[3][13] : 0;
  a50=(a49*a27);
  a50=(a29+a50);
  a51=arg[3]? arg[3][9] : 0;
  a52=(a51*a30);
  a50=(a50+a52);
  a50=(a50-a39);
  a39=(a50*a35);
  a39=(a04-a39);
  a52=(a39*a44);
  a53=(a50*a27);
  a49=(a49-a53);
  a53=(a49*a41);
  a52=(a52+a53);
  a53=(a50*a30);
  a53=(a53-a51);
  a51=(a53*a37);
  a52=(a52+a51);
  a51=(a50*a38);
  a33=(a33+a51);
  a51=(a33*a48);
  a52=(a52+a51);
  a51=(a52*a44);
  a39=(a39-a51);
  a51=arg[6]? arg[6][3] : 0;
  a39=(a39*a51);
  a54=(a40*a39);
  a55=(a46*a41);
  a34=(a34-a55);
  a55=(a52*a41);
  a49=(a49-a55);
  a49=(a49*a51);
  a55=(a34*a49);
  a54=(a54+a55);
  a55=(a46*a37);
  a47=(a47-a55);
  a55=(a52*a37);
  a53=(a53-a55);
  a53=(a53*a51);
  a55=(a47*a53);
  a54=(a54+a55);
  a55=(a46*a48);
  a43=(a43-a55);
  a55=(a52*a48);
  a33=(a33-a55);
  a33=(a33*a51);
  a55=(a43*a33);
  a54=(a54+a55);
  a55=(a54*a39);
  a40=(a40-a55);
  a55=arg[6]? arg[6][4] : 0;
  a40=(a40*a55);
  a40=(a40*a55);
  a56=(a36*a40);
  a29=(a29-a56);
  a56=(a54*a40);
  a39=(a39-a56);
  a39=(a39*a51);
  a56=(a50*a39);
  a29=(a29-a56);
  a56=(a46*a40);
  a44=(a44-a56);
  a56=(a52*a39);
  a44=(a44-a56);
  a44=(a44*a45);
  a56=(a42*a44);
  a29=(a29-a56);
  a29=(a29*a35);
  a56=(a20*a29);
  a57=arg[0]? arg[0][11] : 0;
  a58=arg[3]? arg[3][5] : 0;
  a59=arg[3]? arg[3][21] : 0;
  a60=arg[3]? arg[3][19] : 0;
  a61=(a59*a60);
  a61=(a00*a61);
  a61=(a58+a61);
  a62=arg[0]? arg[0][10] : 0;
  a61=(a61*a62);
  a63=arg[3]? arg[3][6] : 0;
  a64=arg[3]? arg[3][20] : 0;
  a65=(a59*a64);
  a65=(a00*a65);
  a65=(a63+a65);
  a65=(a65*a57);
  a61=(a61+a65);
  a65=arg[3]? arg[3][3] : 0;
  a66=casadi_sq(a60);
  a67=casadi_sq(a64);
  a68=(a66+a67);
  a69=(a00*a68);
  a65=(a65-a69);
  a69=arg[0]? arg[0][12] : 0;
  a65=(a65*a69);
  a61=(a61+a65);
  a65=(a57*a61);
  a70=arg[3]? arg[3][4] : 0;
  a71=(a64*a60);
  a71=(a00*a71);
  a71=(a70+a71);
  a71=(a71*a62);
  a72=arg[3]? arg[3][2] : 0;
  a73=casadi_sq(a59);
  a68=(a68+a73);
  a67=(a68-a67);
  a67=(a00*a67);
  a72=(a72-a67);
  a72=(a72*a57);
  a71=(a71+a72);
  a72=(a64*a59);
  a72=(a00*a72);
  a63=(a63+a72);
  a63=(a63*a69);
  a71=(a71+a63);
  a63=(a69*a71);
  a65=(a65-a63);
  a63=arg[4]? arg[4][4] : 0;
  a72=5.0000000000000000e-01;
  a67=casadi_sq(a01);
  a73=casadi_sq(a13);
  a67=(a67+a73);
  a73=casadi_sq(a09);
  a67=(a67+a73);
  a67=sqrt(a67);
  a67=(1./a67);
  a67=casadi_fabs(a67);
  a01=(a01*a67);
  a08=(a08*a17);
  a16=(a16*a06);
  a17=(a08-a16);
  a17=(2.*a17);
  a73=(a01*a17);
  a13=(a13*a67);
  a06=casadi_sq(a06);
  a23=(a23+a06);
  a23=(2.*a23);
  a23=(a04-a23);
  a74=(a13*a23);
  a73=(a73+a74);
  a09=(a09*a67);
  a11=(a11+a21);
  a11=(2.*a11);
  a21=(a09*a11);
  a73=(a73+a21);
  a21=arg[2]? arg[2][12] : 0;
  a74=cos(a21);
  a75=(a09*a74);
  a21=sin(a21);
  a76=(a09*a21);
  a77=casadi_sq(a76);
  a78=casadi_sq(a75);
  a77=(a77+a78);
  a21=(a01*a21);
  a74=(a13*a74);
  a21=(a21-a74);
  a74=casadi_sq(a21);
  a77=(a77+a74);
  a77=sqrt(a77);
  a77=(1./a77);
  a77=casadi_fabs(a77);
  a75=(a75*a77);
  a74=(a22*a75);
  a76=(a76*a77);
  a78=(a19*a76);
  a74=(a74-a78);
  a21=(a21*a77);
  a77=(a25*a21);
  a74=(a74+a77);
  a73=(a73-a74);
  a73=(a72*a73);
  a63=(a63*a73);
  a73=arg[4]? arg[4][7] : 0;
  a24=(a24+a06);
  a24=(2.*a24);
  a24=(a04-a24);
  a06=arg[2]? arg[2][13] : 0;
  a06=(a06*a09);
  a74=(a01*a06);
  a77=(a75*a09);
  a78=(a21*a13);
  a77=(a77-a78);
  a78=arg[2]? arg[2][10] : 0;
  a78=(a00*a78);
  a79=arg[2]? arg[2][9] : 0;
  a79=(a00*a79);
  a80=(a01*a79);
  a81=(a13*a78);
  a80=(a80+a81);
  a81=arg[2]? arg[2][11] : 0;
  a81=(a00*a81);
  a82=(a09*a81);
  a80=(a80+a82);
  a82=(a80*a13);
  a78=(a78-a82);
  a78=(a78*a67);
  a82=(a78*a75);
  a83=(a80*a01);
  a79=(a79-a83);
  a79=(a79*a67);
  a83=(a79*a76);
  a82=(a82-a83);
  a80=(a80*a09);
  a81=(a81-a80);
  a81=(a81*a67);
  a67=(a81*a21);
  a82=(a82+a67);
  a67=(a77*a82);
  a79=(a79*a77);
  a80=(a21*a01);
  a83=(a76*a09);
  a80=(a80+a83);
  a78=(a78*a80);
  a79=(a79+a78);
  a78=(a76*a13);
  a83=(a75*a01);
  a78=(a78+a83);
  a81=(a81*a78);
  a79=(a79-a81);
  a81=(a76*a79);
  a67=(a67+a81);
  a74=(a74-a67);
  a67=(a24*a74);
  a08=(a08+a16);
  a08=(2.*a08);
  a16=(a75*a79);
  a81=(a80*a82);
  a16=(a16-a81);
  a81=(a13*a06);
  a16=(a16+a81);
  a81=(a08*a16);
  a67=(a67+a81);
  a15=(a15-a18);
  a15=(2.*a15);
  a82=(a78*a82);
  a79=(a21*a79);
  a82=(a82+a79);
  a06=(a09*a06);
  a82=(a82+a06);
  a06=(a15*a82);
  a67=(a67+a06);
  a67=(a62-a67);
  a73=(a73*a67);
  a63=(a63+a73);
  a65=(a65-a63);
  a27=(a27*a65);
  a63=arg[3]? arg[3][1] : 0;
  a68=(a68-a66);
  a68=(a00*a68);
  a63=(a63-a68);
  a63=(a63*a62);
  a64=(a60*a64);
  a64=(a00*a64);
  a70=(a70+a64);
  a70=(a70*a57);
  a63=(a63+a70);
  a60=(a60*a59);
  a00=(a00*a60);
  a58=(a58+a00);
  a58=(a58*a69);
  a63=(a63+a58);
  a58=(a69*a63);
  a61=(a62*a61);
  a58=(a58-a61);
  a61=arg[4]? arg[4][5] : 0;
  a00=(a77*a19);
  a60=(a80*a22);
  a00=(a00+a60);
  a60=(a78*a25);
  a00=(a00-a60);
  a01=(a24*a01);
  a13=(a08*a13);
  a01=(a01+a13);
  a09=(a15*a09);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=(a72*a00);
  a61=(a61*a00);
  a00=arg[4]? arg[4][8] : 0;
  a01=(a17*a74);
  a09=(a23*a16);
  a01=(a01+a09);
  a09=(a11*a82);
  a01=(a01+a09);
  a01=(a57-a01);
  a00=(a00*a01);
  a61=(a61+a00);
  a58=(a58-a61);
  a30=(a30*a58);
  a27=(a27-a30);
  a30=(a54*a49);
  a34=(a34-a30);
  a34=(a34*a55);
  a34=(a34*a65);
  a30=(a54*a53);
  a47=(a47-a30);
  a47=(a47*a55);
  a47=(a47*a58);
  a34=(a34+a47);
  a34=(a34*a55);
  a47=(a36*a34);
  a27=(a27-a47);
  a49=(a49*a65);
  a53=(a53*a58);
  a49=(a49+a53);
  a53=(a54*a34);
  a49=(a49-a53);
  a49=(a49*a51);
  a53=(a50*a49);
  a27=(a27-a53);
  a41=(a41*a65);
  a37=(a37*a58);
  a41=(a41+a37);
  a37=(a46*a34);
  a41=(a41-a37);
  a37=(a52*a49);
  a41=(a41-a37);
  a41=(a41*a45);
  a37=(a42*a41);
  a27=(a27-a37);
  a27=(a27*a35);
  a37=casadi_fmax(a29,a02);
  a58=(a27/a37);
  a65=casadi_fmax(a44,a02);
  a53=(a41/a65);
  a47=casadi_fmin(a58,a53);
  a30=casadi_fmax(a39,a02);
  a61=(a49/a30);
  a47=casadi_fmin(a47,a61);
  a00=casadi_fmax(a40,a02);
  a01=(a34/a00);
  a47=casadi_fmin(a47,a01);
  a58=(a58-a47);
  a09=arg[6]? arg[6][5] : 0;
  a37=(a37*a09);
  a58=(a58*a37);
  a58=casadi_fmax(a04,a58);
  a53=(a53-a47);
  a65=(a65*a09);
  a53=(a53*a65);
  a58=casadi_fmax(a58,a53);
  a61=(a61-a47);
  a30=(a30*a09);
  a61=(a61*a30);
  a58=casadi_fmax(a58,a61);
  a01=(a01-a47);
  a00=(a00*a09);
  a01=(a01*a00);
  a58=casadi_fmax(a58,a01);
  a58=(1./a58);
  a58=casadi_fabs(a58);
  a27=(a58*a27);
  a56=(a56+a27);
  a27=-1.0000000000000000e+30;
  a01=casadi_fabs(a29);
  a01=(a02<a01);
  a00=(a26<a29);
  a09=(!a00);
  a47=arg[6]? arg[6][6] : 0;
  a61=(a28*a47);
  a61=(a01?a61:0);
  a09=(a09?a61:0);
  a09=(a01?a09:0);
  a30=(!a01);
  a53=(a30?a27:0);
  a09=(a09+a53);
  a47=(a56*a47);
  a47=(a01?a47:0);
  a09=(a09-a47);
  a09=casadi_fmax(a27,a09);
  a53=casadi_fabs(a44);
  a53=(a02<a53);
  a65=(a26<a44);
  a37=(!a65);
  a13=arg[6]? arg[6][7] : 0;
  a60=(a28*a13);
  a60=(a53?a60:0);
  a37=(a37?a60:0);
  a37=(a53?a37:0);
  a59=(!a53);
  a70=(a59?a27:0);
  a37=(a37+a70);
  a70=(a20*a44);
  a41=(a58*a41);
  a70=(a70+a41);
  a13=(a70*a13);
  a13=(a53?a13:0);
  a37=(a37-a13);
  a09=casadi_fmax(a09,a37);
  a37=casadi_fabs(a39);
  a37=(a02<a37);
  a41=(a26<a39);
  a64=(!a41);
  a68=arg[6]? arg[6][8] : 0;
  a66=(a28*a68);
  a66=(a37?a66:0);
  a64=(a64?a66:0);
  a64=(a37?a64:0);
  a73=(!a37);
  a67=(a73?a27:0);
  a64=(a64+a67);
  a67=(a20*a39);
  a49=(a58*a49);
  a67=(a67+a49);
  a68=(a67*a68);
  a68=(a37?a68:0);
  a64=(a64-a68);
  a09=casadi_fmax(a09,a64);
  a64=casadi_fabs(a40);
  a64=(a02<a64);
  a49=(a26<a40);
  a06=(!a49);
  a79=arg[6]? arg[6][9] : 0;
  a18=(a28*a79);
  a18=(a64?a18:0);
  a06=(a06?a18:0);
  a06=(a64?a06:0);
  a81=(!a64);
  a83=(a81?a27:0);
  a06=(a06+a83);
  a20=(a20*a40);
  a58=(a58*a34);
  a20=(a20+a58);
  a79=(a20*a79);
  a79=(a64?a79:0);
  a06=(a06-a79);
  a09=casadi_fmax(a09,a06);
  a09=casadi_fmax(a26,a09);
  a06=1.0000000000000000e+30;
  a00=(a00?a61:0);
  a01=(a01?a00:0);
  a30=(a30?a06:0);
  a01=(a01+a30);
  a01=(a01-a47);
  a01=casadi_fmin(a06,a01);
  a65=(a65?a60:0);
  a53=(a53?a65:0);
  a59=(a59?a06:0);
  a53=(a53+a59);
  a53=(a53-a13);
  a01=casadi_fmin(a01,a53);
  a41=(a41?a66:0);
  a37=(a37?a41:0);
  a73=(a73?a06:0);
  a37=(a37+a73);
  a37=(a37-a68);
  a01=casadi_fmin(a01,a37);
  a49=(a49?a18:0);
  a64=(a64?a49:0);
  a81=(a81?a06:0);
  a64=(a64+a81);
  a64=(a64-a79);
  a01=casadi_fmin(a01,a64);
  a09=casadi_fmin(a09,a01);
  a29=(a09*a29);
  a56=(a56+a29);
  a62=(a62*a71);
  a57=(a57*a63);
  a62=(a62-a57);
  a57=arg[4]? arg[4][6] : 0;
  a75=(a75*a08);
  a76=(a76*a24);
  a75=(a75-a76);
  a21=(a21*a15);
  a75=(a75+a21);
  a17=(a17*a77);
  a23=(a23*a80);
  a17=(a17+a23);
  a11=(a11*a78);
  a17=(a17-a11);
  a75=(a75-a17);
  a72=(a72*a75);
  a57=(a57*a72);
  a72=arg[4]? arg[4][9] : 0;
  a19=(a19*a74);
  a22=(a22*a16);
  a19=(a19+a22);
  a25=(a25*a82);
  a19=(a19+a25);
  a69=(a69-a19);
  a72=(a72*a69);
  a57=(a57+a72);
  a62=(a62-a57);
  a57=arg[4]? arg[4][11] : 0;
  a72=(-a57);
  a62=casadi_fmax(a62,a72);
  a62=casadi_fmin(a62,a57);
  a57=(a54*a33);
  a43=(a43-a57);
  a43=(a43*a55);
  a43=(a43*a55);
  a36=(a36*a43);
  a38=(a38+a36);
  a54=(a54*a43);
  a33=(a33-a54);
  a33=(a33*a51);
  a50=(a50*a33);
  a38=(a38+a50);
  a46=(a46*a43);
  a48=(a48-a46);
  a52=(a52*a33);
  a48=(a48-a52);
  a48=(a48*a45);
  a42=(a42*a48);
  a38=(a38+a42);
  a38=(a38*a35);
  a35=casadi_fabs(a38);
  a35=(a02<a35);
  a42=(-a38);
  a42=(a26<a42);
  a45=(!a42);
  a52=arg[6]? arg[6][10] : 0;
  a46=(a28*a52);
  a46=(-a46);
  a46=(a35?a46:0);
  a45=(a45?a46:0);
  a45=(a35?a45:0);
  a50=(!a35);
  a51=(a50?a27:0);
  a45=(a45+a51);
  a52=(a56*a52);
  a52=(-a52);
  a52=(a35?a52:0);
  a45=(a45-a52);
  a45=casadi_fmax(a27,a45);
  a51=casadi_fabs(a48);
  a51=(a02<a51);
  a54=(a26<a48);
  a36=(!a54);
  a55=arg[6]? arg[6][11] : 0;
  a57=(a28*a55);
  a57=(a51?a57:0);
  a36=(a36?a57:0);
  a36=(a51?a36:0);
  a72=(!a51);
  a69=(a72?a27:0);
  a36=(a36+a69);
  a44=(a09*a44);
  a70=(a70+a44);
  a55=(a70*a55);
  a55=(a51?a55:0);
  a36=(a36-a55);
  a45=casadi_fmax(a45,a36);
  a36=casadi_fabs(a33);
  a36=(a02<a36);
  a44=(a26<a33);
  a69=(!a44);
  a19=arg[6]? arg[6][12] : 0;
  a25=(a28*a19);
  a25=(a36?a25:0);
  a69=(a69?a25:0);
  a69=(a36?a69:0);
  a82=(!a36);
  a22=(a82?a27:0);
  a69=(a69+a22);
  a39=(a09*a39);
  a67=(a67+a39);
  a19=(a67*a19);
  a19=(a36?a19:0);
  a69=(a69-a19);
  a45=casadi_fmax(a45,a69);
  a69=casadi_fabs(a43);
  a02=(a02<a69);
  a69=(a26<a43);
  a39=(!a69);
  a22=arg[6]? arg[6][13] : 0;
  a16=(a28*a22);
  a16=(a02?a16:0);
  a39=(a39?a16:0);
  a39=(a02?a39:0);
  a74=(!a02);
  a27=(a74?a27:0);
  a39=(a39+a27);
  a09=(a09*a40);
  a20=(a20+a09);
  a22=(a20*a22);
  a22=(a02?a22:0);
  a39=(a39-a22);
  a45=casadi_fmax(a45,a39);
  a45=casadi_fmin(a45,a26);
  a62=casadi_fmax(a62,a45);
  a42=(a42?a46:0);
  a35=(a35?a42:0);
  a50=(a50?a06:0);
  a35=(a35+a50);
  a35=(a35-a52);
  a35=casadi_fmin(a06,a35);
  a54=(a54?a57:0);
  a51=(a51?a54:0);
  a72=(a72?a06:0);
  a51=(a51+a72);
  a51=(a51-a55);
  a35=casadi_fmin(a35,a51);
  a44=(a44?a25:0);
  a36=(a36?a44:0);
  a82=(a82?a06:0);
  a36=(a36+a82);
  a36=(a36-a19);
  a35=casadi_fmin(a35,a36);
  a69=(a69?a16:0);
  a02=(a02?a69:0);
  a74=(a74?a06:0);
  a02=(a02+a74);
  a02=(a02-a22);
  a35=casadi_fmin(a35,a02);
  a35=casadi_fmax(a35,a26);
  a62=casadi_fmin(a62,a35);
  a38=(a62*a38);
  a56=(a56-a38);
  a56=casadi_fmax(a56,a26);
  a56=casadi_fmin(a56,a28);
  a56=casadi_fmax(a56,a26);
  a38=sqrt(a56);
  a35=arg[6]? arg[6][14] : 0;
  a02=(a38*a35);
  a22=arg[6]? arg[6][15] : 0;
  a02=(a02*a22);
  a74=arg[3]? arg[3][27] : 0;
  a06=arg[3]? arg[3][25] : 0;
  a69=arg[3]? arg[3][29] : 0;
  a69=(a06*a69);
  a16=arg[6]? arg[6][16] : 0;
  a69=(a69*a16);
  a74=(a74+a69);
  a31=(a06*a31);
  a38=(a31*a38);
  a38=(a38*a35);
  a38=(a38*a16);
  a38=(a74+a38);
  a69=arg[3]? arg[3][30] : 0;
  a69=(a69*a06);
  a69=(a69*a16);
  a06=arg[3]? arg[3][31] : 0;
  a06=casadi_sq(a06);
  a56=(a56*a32);
  a56=(a06+a56);
  a56=sqrt(a56);
  a56=(a69/a56);
  a38=(a38+a56);
  a02=(a02*a38);
  a02=casadi_fmax(a02,a26);
  a02=casadi_fmin(a02,a04);
  if (res[0]!=0) res[0][0]=a02;
  a48=(a62*a48);
  a70=(a70+a48);
  a70=casadi_fmax(a70,a26);
  a70=casadi_fmin(a70,a28);
  a70=casadi_fmax(a70,a26);
  a48=sqrt(a70);
  a02=(a48*a35);
  a02=(a02*a22);
  a48=(a31*a48);
  a48=(a48*a35);
  a48=(a48*a16);
  a48=(a74+a48);
  a70=(a70*a32);
  a70=(a06+a70);
  a70=sqrt(a70);
  a70=(a69/a70);
  a48=(a48+a70);
  a02=(a02*a48);
  a02=casadi_fmax(a02,a26);
  a02=casadi_fmin(a02,a04);
  if (res[0]!=0) res[0][1]=a02;
  a33=(a62*a33);
  a67=(a67+a33);
  a67=casadi_fmax(a67,a26);
  a67=casadi_fmin(a67,a28);
  a67=casadi_fmax(a67,a26);
  a33=sqrt(a67);
  a02=(a33*a35);
  a02=(a02*a22);
  a33=(a31*a33);
  a33=(a33*a35);
  a33=(a33*a16);
  a33=(a74+a33);
  a67=(a67*a32);
  a67=(a06+a67);
  a67=sqrt(a67);
  a67=(a69/a67);
  a33=(a33+a67);
  a02=(a02*a33);
  a02=casadi_fmax(a02,a26);
  a02=casadi_fmin(a02,a04);
  if (res[0]!=0) res[0][2]=a02;
  a62=(a62*a43);
  a20=(a20+a62);
  a20=casadi_fmax(a20,a26);
  a20=casadi_fmin(a20,a28);
  a20=casadi_fmax(a20,a26);
  a28=sqrt(a20);
  a62=(a28*a35);
  a62=(a62*a22);
  a31=(a31*a28);
  a31=(a31*a35);
  a31=(a31*a16);
  a74=(a74+a31);
  a20=(a20*a32);
  a06=(a06+a20);
  a06=sqrt(a06);
  a69=(a69/a06);
  a74=(a74+a69);
  a62=(a62*a74);
  a62=casadi_fmax(a62,a26);
  a62=casadi_fmin(a62,a04);
  if (res[0]!=0) res[0][3]=a62;
  a62=arg[5]? arg[5][0] : 0;
  a03=(a03*a62);
  a07=(a07+a03);
  a03=arg[4]? arg[4][3] : 0;
  a04=(-a03);
  a07=casadi_fmax(a07,a04);
  a07=casadi_fmin(a07,a03);
  if (res[1]!=0) res[1][0]=a07;
  a14=(a14*a62);
  a05=(a05+a14);
  a05=casadi_fmax(a05,a04);
  a05=casadi_fmin(a05,a03);
  if (res[1]!=0) res[1][1]=a05;
  a10=(a10*a62);
  a12=(a12+a10);
  a12=casadi_fmax(a12,a04);
  a12=casadi_fmin(a12,a03);
  if (res[1]!=0) res[1][2]=a12;
  return 0;
}

int quad_x450_camera_paper_geometric_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int quad_x450_camera_paper_geometric_kernel_controller_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_geometric_kernel_controller_release(int mem) {
}

void quad_x450_camera_paper_geometric_kernel_controller_incref(void) {
}

void quad_x450_camera_paper_geometric_kernel_controller_decref(void) {
}

casadi_int quad_x450_camera_paper_geometric_kernel_controller_n_in(void) { return 7;}

casadi_int quad_x450_camera_paper_geometric_kernel_controller_n_out(void) { return 2;}

casadi_real quad_x450_camera_paper_geometric_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_controller_name_in(casadi_int i) {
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

const char* quad_x450_camera_paper_geometric_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* quad_x450_camera_paper_geometric_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_camera_paper_geometric_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_geometric_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_geometric_kernel_controller_reciprocals:(i0[35],i1[13])->(o0[17]) */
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
  a08=(a08+a11);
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
  a09=(a09-a05);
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
  a16=(a16-a11);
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
  a17=(a05+a17);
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
  a05=(a05-a14);
  a17=(a17/a21);
  a14=(a05*a17);
  a24=(a24+a14);
  a14=(a24*a18);
  a01=(a01-a14);
  a14=casadi_sq(a01);
  a15=(a24*a15);
  a22=(a22-a15);
  a22=casadi_sq(a22);
  a14=(a14+a22);
  a20=(a24*a20);
  a04=(a04-a20);
  a04=casadi_sq(a04);
  a14=(a14+a04);
  a04=(a24*a17);
  a05=(a05-a04);
  a04=casadi_sq(a05);
  a14=(a14+a04);
  a14=sqrt(a14);
  a04=(1./a14);
  if (res[0]!=0) res[0][4]=a04;
  a04=arg[1]? arg[1][12] : 0;
  a04=(1./a04);
  if (res[0]!=0) res[0][5]=a04;
  a01=(a01/a14);
  a01=(a01/a14);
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
  a05=(a05/a14);
  a05=(a05/a14);
  a23=(a23*a05);
  a10=(a10+a23);
  a24=(a24*a05);
  a17=(a17-a24);
  a17=(a17/a21);
  a16=(a16*a17);
  a10=(a10+a16);
  a11=(a11*a05);
  a09=(a09-a11);
  a19=(a19*a17);
  a09=(a09-a19);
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
  a05=(1./a05);
  if (res[0]!=0) res[0][13]=a05;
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

int quad_x450_camera_paper_geometric_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_geometric_kernel_controller_reciprocals_release(int mem) {
}

void quad_x450_camera_paper_geometric_kernel_controller_reciprocals_incref(void) {
}

void quad_x450_camera_paper_geometric_kernel_controller_reciprocals_decref(void) {
}

casadi_int quad_x450_camera_paper_geometric_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int quad_x450_camera_paper_geometric_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_geometric_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int quad_x450_camera_paper_geometric_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_geometric_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_geometric_kernel_ground:(x[25])->(x_ground[25]) */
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

int quad_x450_camera_paper_geometric_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_ground_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_geometric_kernel_ground_release(int mem) {
}

void quad_x450_camera_paper_geometric_kernel_ground_incref(void) {
}

void quad_x450_camera_paper_geometric_kernel_ground_decref(void) {
}

casadi_int quad_x450_camera_paper_geometric_kernel_ground_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_geometric_kernel_ground_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_geometric_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int quad_x450_camera_paper_geometric_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_geometric_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_geometric_kernel_dynamics_setup:(i0[35])->(o0[14]) */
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

int quad_x450_camera_paper_geometric_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_geometric_kernel_dynamics_setup_release(int mem) {
}

void quad_x450_camera_paper_geometric_kernel_dynamics_setup_incref(void) {
}

void quad_x450_camera_paper_geometric_kernel_dynamics_setup_decref(void) {
}

casadi_int quad_x450_camera_paper_geometric_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_geometric_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_geometric_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int quad_x450_camera_paper_geometric_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_geometric_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_geometric_kernel_controller_setup:(i0[35],i1[13],i2)->(o0[98]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][34] : 0;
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
  a08=(a06/a07);
  a09=casadi_sq(a08);
  a04=(a04+a09);
  a04=sqrt(a04);
  a09=(1./a04);
  a10=arg[0]? arg[0][14] : 0;
  a03=(a03/a04);
  a11=(a10*a03);
  a11=(a09+a11);
  a12=arg[0]? arg[0][10] : 0;
  a05=(a05/a04);
  a13=(a12*a05);
  a11=(a11+a13);
  a13=(a08/a04);
  a14=(a08*a13);
  a11=(a11-a14);
  a15=(a11/a04);
  a15=(a02-a15);
  a16=arg[0]? arg[0][12] : 0;
  a17=(a16*a03);
  a17=(a09+a17);
  a18=arg[0]? arg[0][8] : 0;
  a19=(a18*a05);
  a17=(a17+a19);
  a17=(a17+a14);
  a19=(a17/a04);
  a19=(a02-a19);
  a20=casadi_sq(a19);
  a21=(a17*a03);
  a16=(a16-a21);
  a21=casadi_sq(a16);
  a20=(a20+a21);
  a21=(a17*a05);
  a21=(a21-a18);
  a18=casadi_sq(a21);
  a20=(a20+a18);
  a18=(a17*a13);
  a18=(a18-a08);
  a22=casadi_sq(a18);
  a20=(a20+a22);
  a20=sqrt(a20);
  a19=(a19/a20);
  a22=(a15*a19);
  a23=(a11*a03);
  a10=(a10-a23);
  a16=(a16/a20);
  a23=(a10*a16);
  a22=(a22+a23);
  a23=(a11*a05);
  a23=(a23-a12);
  a21=(a21/a20);
  a12=(a23*a21);
  a22=(a22+a12);
  a12=(a11*a13);
  a12=(a08+a12);
  a18=(a18/a20);
  a24=(a12*a18);
  a22=(a22+a24);
  a24=(a22*a19);
  a15=(a15-a24);
  a24=arg[0]? arg[0][13] : 0;
  a25=(a24*a03);
  a25=(a09+a25);
  a26=arg[0]? arg[0][9] : 0;
  a27=(a26*a05);
  a25=(a25+a27);
  a25=(a25-a14);
  a14=(a25/a04);
  a02=(a02-a14);
  a14=(a02*a19);
  a27=(a25*a03);
  a24=(a24-a27);
  a27=(a24*a16);
  a14=(a14+a27);
  a27=(a25*a05);
  a27=(a27-a26);
  a26=(a27*a21);
  a14=(a14+a26);
  a26=(a25*a13);
  a08=(a08+a26);
  a26=(a08*a18);
  a14=(a14+a26);
  a26=(a14*a19);
  a02=(a02-a26);
  a26=casadi_sq(a02);
  a28=(a14*a16);
  a24=(a24-a28);
  a28=casadi_sq(a24);
  a26=(a26+a28);
  a28=(a14*a21);
  a27=(a27-a28);
  a28=casadi_sq(a27);
  a26=(a26+a28);
  a28=(a14*a18);
  a08=(a08-a28);
  a28=casadi_sq(a08);
  a26=(a26+a28);
  a26=sqrt(a26);
  a02=(a02/a26);
  a28=(a15*a02);
  a29=(a22*a16);
  a10=(a10-a29);
  a24=(a24/a26);
  a29=(a10*a24);
  a28=(a28+a29);
  a29=(a22*a21);
  a23=(a23-a29);
  a27=(a27/a26);
  a29=(a23*a27);
  a28=(a28+a29);
  a29=(a22*a18);
  a12=(a12-a29);
  a08=(a08/a26);
  a29=(a12*a08);
  a28=(a28+a29);
  a29=(a28*a02);
  a15=(a15-a29);
  a29=casadi_sq(a15);
  a30=(a28*a24);
  a10=(a10-a30);
  a30=casadi_sq(a10);
  a29=(a29+a30);
  a30=(a28*a27);
  a23=(a23-a30);
  a30=casadi_sq(a23);
  a29=(a29+a30);
  a30=(a28*a08);
  a12=(a12-a30);
  a30=casadi_sq(a12);
  a29=(a29+a30);
  a29=sqrt(a29);
  a15=(a15/a29);
  a15=(a15/a29);
  a30=(a11*a15);
  a09=(a09-a30);
  a30=(a28*a15);
  a02=(a02-a30);
  a02=(a02/a26);
  a30=(a25*a02);
  a09=(a09-a30);
  a30=(a22*a15);
  a19=(a19-a30);
  a30=(a14*a02);
  a19=(a19-a30);
  a19=(a19/a20);
  a30=(a17*a19);
  a09=(a09-a30);
  a09=(a09/a04);
  if (res[0]!=0) res[0][4]=a09;
  a30=arg[0]? arg[0][5] : 0;
  a31=arg[0]? arg[0][21] : 0;
  a32=arg[0]? arg[0][19] : 0;
  a33=(a31*a32);
  a33=(a00*a33);
  a33=(a30+a33);
  if (res[0]!=0) res[0][5]=a33;
  a33=arg[0]? arg[0][6] : 0;
  a34=arg[0]? arg[0][20] : 0;
  a35=(a31*a34);
  a35=(a00*a35);
  a35=(a33+a35);
  if (res[0]!=0) res[0][6]=a35;
  a35=arg[0]? arg[0][3] : 0;
  a36=casadi_sq(a32);
  a37=casadi_sq(a34);
  a38=(a36+a37);
  a39=(a00*a38);
  a35=(a35-a39);
  if (res[0]!=0) res[0][7]=a35;
  a35=arg[0]? arg[0][4] : 0;
  a39=(a34*a32);
  a39=(a00*a39);
  a39=(a35+a39);
  if (res[0]!=0) res[0][8]=a39;
  a39=arg[0]? arg[0][2] : 0;
  a40=casadi_sq(a31);
  a38=(a38+a40);
  a37=(a38-a37);
  a37=(a00*a37);
  a39=(a39-a37);
  if (res[0]!=0) res[0][9]=a39;
  a39=(a34*a31);
  a39=(a00*a39);
  a33=(a33+a39);
  if (res[0]!=0) res[0][10]=a33;
  if (res[0]!=0) res[0][11]=a03;
  a03=arg[0]? arg[0][1] : 0;
  a38=(a38-a36);
  a38=(a00*a38);
  a03=(a03-a38);
  if (res[0]!=0) res[0][12]=a03;
  a34=(a32*a34);
  a34=(a00*a34);
  a35=(a35+a34);
  if (res[0]!=0) res[0][13]=a35;
  a32=(a32*a31);
  a00=(a00*a32);
  a30=(a30+a00);
  if (res[0]!=0) res[0][14]=a30;
  if (res[0]!=0) res[0][15]=a05;
  a10=(a10/a29);
  if (res[0]!=0) res[0][16]=a10;
  a23=(a23/a29);
  if (res[0]!=0) res[0][17]=a23;
  if (res[0]!=0) res[0][18]=a29;
  if (res[0]!=0) res[0][19]=a11;
  if (res[0]!=0) res[0][20]=a24;
  if (res[0]!=0) res[0][21]=a27;
  if (res[0]!=0) res[0][22]=a28;
  if (res[0]!=0) res[0][23]=a26;
  if (res[0]!=0) res[0][24]=a25;
  if (res[0]!=0) res[0][25]=a16;
  if (res[0]!=0) res[0][26]=a21;
  if (res[0]!=0) res[0][27]=a22;
  if (res[0]!=0) res[0][28]=a14;
  if (res[0]!=0) res[0][29]=a20;
  if (res[0]!=0) res[0][30]=a17;
  if (res[0]!=0) res[0][31]=a04;
  a21=9.9999999999999998e-13;
  a16=casadi_fmax(a09,a21);
  if (res[0]!=0) res[0][32]=a16;
  a27=casadi_fmax(a19,a21);
  if (res[0]!=0) res[0][33]=a27;
  a24=casadi_fmax(a02,a21);
  if (res[0]!=0) res[0][34]=a24;
  a23=casadi_fmax(a15,a21);
  if (res[0]!=0) res[0][35]=a23;
  a10=(a16/a01);
  if (res[0]!=0) res[0][36]=a10;
  a10=(a27/a01);
  if (res[0]!=0) res[0][37]=a10;
  a10=(a24/a01);
  if (res[0]!=0) res[0][38]=a10;
  a10=(a23/a01);
  if (res[0]!=0) res[0][39]=a10;
  a10=casadi_fabs(a09);
  a10=(a21<a10);
  if (res[0]!=0) res[0][40]=a10;
  a05=0.;
  a30=(a05<a09);
  a00=(!a30);
  a32=(a01/a09);
  a32=(a10?a32:0);
  a00=(a00?a32:0);
  a00=(a10?a00:0);
  a31=(!a10);
  a35=-1.0000000000000000e+30;
  a34=(a31?a35:0);
  a00=(a00+a34);
  if (res[0]!=0) res[0][41]=a00;
  if (res[0]!=0) res[0][42]=a19;
  a00=casadi_fabs(a19);
  a00=(a21<a00);
  if (res[0]!=0) res[0][43]=a00;
  a34=(a05<a19);
  a03=(!a34);
  a38=(a01/a19);
  a38=(a00?a38:0);
  a03=(a03?a38:0);
  a03=(a00?a03:0);
  a36=(!a00);
  a33=(a36?a35:0);
  a03=(a03+a33);
  if (res[0]!=0) res[0][44]=a03;
  if (res[0]!=0) res[0][45]=a02;
  a03=casadi_fabs(a02);
  a03=(a21<a03);
  if (res[0]!=0) res[0][46]=a03;
  a33=(a05<a02);
  a39=(!a33);
  a37=(a01/a02);
  a37=(a03?a37:0);
  a39=(a39?a37:0);
  a39=(a03?a39:0);
  a40=(!a03);
  a41=(a40?a35:0);
  a39=(a39+a41);
  if (res[0]!=0) res[0][47]=a39;
  if (res[0]!=0) res[0][48]=a15;
  a39=casadi_fabs(a15);
  a39=(a21<a39);
  if (res[0]!=0) res[0][49]=a39;
  a41=(a05<a15);
  a42=(!a41);
  a43=(a01/a15);
  a43=(a39?a43:0);
  a42=(a42?a43:0);
  a42=(a39?a42:0);
  a44=(!a39);
  a45=(a44?a35:0);
  a42=(a42+a45);
  if (res[0]!=0) res[0][50]=a42;
  a30=(a30?a32:0);
  a10=(a10?a30:0);
  a30=1.0000000000000000e+30;
  a31=(a31?a30:0);
  a10=(a10+a31);
  if (res[0]!=0) res[0][51]=a10;
  a34=(a34?a38:0);
  a00=(a00?a34:0);
  a36=(a36?a30:0);
  a00=(a00+a36);
  if (res[0]!=0) res[0][52]=a00;
  a33=(a33?a37:0);
  a03=(a03?a33:0);
  a40=(a40?a30:0);
  a03=(a03+a40);
  if (res[0]!=0) res[0][53]=a03;
  a41=(a41?a43:0);
  a39=(a39?a41:0);
  a44=(a44?a30:0);
  a39=(a39+a44);
  if (res[0]!=0) res[0][54]=a39;
  a39=arg[1]? arg[1][11] : 0;
  a39=(-a39);
  if (res[0]!=0) res[0][55]=a39;
  a12=(a12/a29);
  a12=(a12/a29);
  a11=(a11*a12);
  a13=(a13+a11);
  a28=(a28*a12);
  a08=(a08-a28);
  a08=(a08/a26);
  a25=(a25*a08);
  a13=(a13+a25);
  a22=(a22*a12);
  a18=(a18-a22);
  a14=(a14*a08);
  a18=(a18-a14);
  a18=(a18/a20);
  a17=(a17*a18);
  a13=(a13+a17);
  a13=(a13/a04);
  if (res[0]!=0) res[0][56]=a13;
  a17=casadi_fabs(a13);
  a17=(a21<a17);
  if (res[0]!=0) res[0][57]=a17;
  a14=(-a13);
  a14=(a05<a14);
  a22=(!a14);
  a25=(a01/a13);
  a25=(-a25);
  a25=(a17?a25:0);
  a22=(a22?a25:0);
  a22=(a17?a22:0);
  a28=(!a17);
  a11=(a28?a35:0);
  a22=(a22+a11);
  if (res[0]!=0) res[0][58]=a22;
  if (res[0]!=0) res[0][59]=a18;
  a22=casadi_fabs(a18);
  a22=(a21<a22);
  if (res[0]!=0) res[0][60]=a22;
  a11=(a05<a18);
  a39=(!a11);
  a44=(a01/a18);
  a44=(a22?a44:0);
  a39=(a39?a44:0);
  a39=(a22?a39:0);
  a41=(!a22);
  a43=(a41?a35:0);
  a39=(a39+a43);
  if (res[0]!=0) res[0][61]=a39;
  if (res[0]!=0) res[0][62]=a08;
  a39=casadi_fabs(a08);
  a39=(a21<a39);
  if (res[0]!=0) res[0][63]=a39;
  a43=(a05<a08);
  a03=(!a43);
  a40=(a01/a08);
  a40=(a39?a40:0);
  a03=(a03?a40:0);
  a03=(a39?a03:0);
  a33=(!a39);
  a37=(a33?a35:0);
  a03=(a03+a37);
  if (res[0]!=0) res[0][64]=a03;
  if (res[0]!=0) res[0][65]=a12;
  a03=casadi_fabs(a12);
  a21=(a21<a03);
  if (res[0]!=0) res[0][66]=a21;
  a05=(a05<a12);
  a03=(!a05);
  a01=(a01/a12);
  a01=(a21?a01:0);
  a03=(a03?a01:0);
  a03=(a21?a03:0);
  a37=(!a21);
  a35=(a37?a35:0);
  a03=(a03+a35);
  if (res[0]!=0) res[0][67]=a03;
  a14=(a14?a25:0);
  a17=(a17?a14:0);
  a28=(a28?a30:0);
  a17=(a17+a28);
  if (res[0]!=0) res[0][68]=a17;
  a11=(a11?a44:0);
  a22=(a22?a11:0);
  a41=(a41?a30:0);
  a22=(a22+a41);
  if (res[0]!=0) res[0][69]=a22;
  a43=(a43?a40:0);
  a39=(a39?a43:0);
  a33=(a33?a30:0);
  a39=(a39+a33);
  if (res[0]!=0) res[0][70]=a39;
  a05=(a05?a01:0);
  a21=(a21?a05:0);
  a37=(a37?a30:0);
  a21=(a21+a37);
  if (res[0]!=0) res[0][71]=a21;
  a21=sqrt(a07);
  if (res[0]!=0) res[0][72]=a21;
  a37=arg[0]? arg[0][25] : 0;
  a06=(a37*a06);
  if (res[0]!=0) res[0][73]=a06;
  a06=arg[0]? arg[0][27] : 0;
  a30=arg[0]? arg[0][29] : 0;
  a30=(a37*a30);
  a05=arg[0]? arg[0][28] : 0;
  a30=(a30/a05);
  a06=(a06+a30);
  if (res[0]!=0) res[0][74]=a06;
  a06=arg[0]? arg[0][31] : 0;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][75]=a06;
  a06=arg[0]? arg[0][30] : 0;
  a06=(a06*a37);
  a06=(a06/a05);
  if (res[0]!=0) res[0][76]=a06;
  a06=arg[1]? arg[1][3] : 0;
  a06=(-a06);
  if (res[0]!=0) res[0][77]=a06;
  a29=(1./a29);
  if (res[0]!=0) res[0][78]=a29;
  a26=(1./a26);
  if (res[0]!=0) res[0][79]=a26;
  a20=(1./a20);
  if (res[0]!=0) res[0][80]=a20;
  a04=(1./a04);
  if (res[0]!=0) res[0][81]=a04;
  a16=(1./a16);
  if (res[0]!=0) res[0][82]=a16;
  a27=(1./a27);
  if (res[0]!=0) res[0][83]=a27;
  a24=(1./a24);
  if (res[0]!=0) res[0][84]=a24;
  a23=(1./a23);
  if (res[0]!=0) res[0][85]=a23;
  a09=(1./a09);
  if (res[0]!=0) res[0][86]=a09;
  a19=(1./a19);
  if (res[0]!=0) res[0][87]=a19;
  a02=(1./a02);
  if (res[0]!=0) res[0][88]=a02;
  a15=(1./a15);
  if (res[0]!=0) res[0][89]=a15;
  a13=(1./a13);
  if (res[0]!=0) res[0][90]=a13;
  a18=(1./a18);
  if (res[0]!=0) res[0][91]=a18;
  a08=(1./a08);
  if (res[0]!=0) res[0][92]=a08;
  a12=(1./a12);
  if (res[0]!=0) res[0][93]=a12;
  a21=(1./a21);
  if (res[0]!=0) res[0][94]=a21;
  a21=arg[0]? arg[0][32] : 0;
  a21=(1./a21);
  if (res[0]!=0) res[0][95]=a21;
  a05=(1./a05);
  if (res[0]!=0) res[0][96]=a05;
  a07=(1./a07);
  if (res[0]!=0) res[0][97]=a07;
  return 0;
}

int quad_x450_camera_paper_geometric_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_geometric_kernel_controller_setup_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_geometric_kernel_controller_setup_release(int mem) {
}

void quad_x450_camera_paper_geometric_kernel_controller_setup_incref(void) {
}

void quad_x450_camera_paper_geometric_kernel_controller_setup_decref(void) {
}

casadi_int quad_x450_camera_paper_geometric_kernel_controller_setup_n_in(void) { return 3;}

casadi_int quad_x450_camera_paper_geometric_kernel_controller_setup_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_geometric_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_geometric_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_geometric_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int quad_x450_camera_paper_geometric_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_geometric_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


