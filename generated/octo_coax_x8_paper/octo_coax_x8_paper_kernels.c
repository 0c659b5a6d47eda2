/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) octo_coax_x8_paper_casadi_ ## ID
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
void octo_coax_x8_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int octo_coax_x8_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int octo_coax_x8_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {37, 1, 1};
static const casadi_int casadi_s1[3] = {8, 1, 1};
static const casadi_int casadi_s2[3] = {3, 1, 1};
static const casadi_int casadi_s3[3] = {47, 1, 1};
static const casadi_int casadi_s4[3] = {5, 1, 1};
static const casadi_int casadi_s5[3] = {37, 37, 1};
static const casadi_int casadi_s6[3] = {37, 8, 1};
static const casadi_int casadi_s7[3] = {4, 8, 1};
static const casadi_int casadi_s8[3] = {4, 1, 1};
static const casadi_int casadi_s9[3] = {1, 1, 1};
static const casadi_int casadi_s10[3] = {24, 1, 1};
static const casadi_int casadi_s11[3] = {0, 1, 1};
static const casadi_int casadi_s12[3] = {14, 1, 1};

/* octo_coax_x8_paper_kernel_dynamics:(i0[37],i1[8],i2[3],i3[47],i4[5])->(o0[37]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50;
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
  a06=arg[4]? arg[4][0] : 0;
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
  a04=arg[3]? arg[3][46] : 0;
  a24=arg[3]? arg[3][0] : 0;
  a04=(a04*a24);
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
  a03=arg[3]? arg[3][4] : 0;
  a04=arg[3]? arg[3][6] : 0;
  a05=(a03*a04);
  a08=arg[3]? arg[3][5] : 0;
  a09=arg[3]? arg[3][2] : 0;
  a07=(a08*a09);
  a05=(a05-a07);
  a07=arg[3]? arg[3][35] : 0;
  a24=(a01*a07);
  a27=(a17*a07);
  a25=(a24+a27);
  a29=(a19*a07);
  a25=(a25+a29);
  a30=(a11*a07);
  a25=(a25+a30);
  a31=(a13*a07);
  a25=(a25-a31);
  a32=(a15*a07);
  a25=(a25-a32);
  a33=(a21*a07);
  a25=(a25-a33);
  a07=(a23*a07);
  a25=(a25-a07);
  a34=arg[3]? arg[3][1] : 0;
  a35=(a34*a06);
  a36=(a03*a26);
  a35=(a35+a36);
  a36=(a08*a28);
  a35=(a35+a36);
  a36=(a35*a26);
  a25=(a25+a36);
  a36=(a03*a06);
  a37=(a09*a26);
  a36=(a36+a37);
  a37=(a04*a28);
  a36=(a36+a37);
  a37=(a36*a06);
  a25=(a25-a37);
  a37=(a05*a25);
  a38=(a08*a04);
  a39=arg[3]? arg[3][3] : 0;
  a40=(a03*a39);
  a38=(a38-a40);
  a40=(a08*a06);
  a41=(a04*a26);
  a40=(a40+a41);
  a41=(a39*a28);
  a40=(a40+a41);
  a41=(a40*a06);
  a42=(a01*a02);
  a43=arg[3]? arg[3][7] : 0;
  a43=(a42*a43);
  a41=(a41-a43);
  a43=(a13*a02);
  a44=arg[3]? arg[3][8] : 0;
  a44=(a43*a44);
  a41=(a41-a44);
  a44=(a15*a02);
  a45=arg[3]? arg[3][9] : 0;
  a45=(a44*a45);
  a41=(a41-a45);
  a45=(a17*a02);
  a46=arg[3]? arg[3][10] : 0;
  a46=(a45*a46);
  a41=(a41-a46);
  a46=(a19*a02);
  a47=arg[3]? arg[3][11] : 0;
  a47=(a46*a47);
  a41=(a41-a47);
  a47=(a21*a02);
  a48=arg[3]? arg[3][12] : 0;
  a48=(a47*a48);
  a41=(a41-a48);
  a48=(a23*a02);
  a49=arg[3]? arg[3][13] : 0;
  a49=(a48*a49);
  a41=(a41-a49);
  a02=(a11*a02);
  a49=arg[3]? arg[3][14] : 0;
  a49=(a02*a49);
  a41=(a41-a49);
  a35=(a35*a28);
  a41=(a41-a35);
  a35=arg[3]? arg[3][36] : 0;
  a49=(a35*a06);
  a50=(a49*a00);
  a41=(a41-a50);
  a50=(a49*a16);
  a41=(a41-a50);
  a50=(a49*a18);
  a41=(a41-a50);
  a49=(a49*a10);
  a41=(a41-a49);
  a49=(a35*a12);
  a49=(a49*a06);
  a41=(a41+a49);
  a49=(a35*a14);
  a49=(a49*a06);
  a41=(a41+a49);
  a49=(a35*a20);
  a49=(a49*a06);
  a41=(a41+a49);
  a49=(a35*a22);
  a49=(a49*a06);
  a41=(a41+a49);
  a49=(a38*a41);
  a37=(a37+a49);
  a36=(a36*a28);
  a35=(a35*a26);
  a28=(a35*a00);
  a36=(a36+a28);
  a28=(a35*a16);
  a36=(a36+a28);
  a28=(a35*a18);
  a36=(a36+a28);
  a28=(a35*a10);
  a36=(a36+a28);
  a28=arg[3]? arg[3][15] : 0;
  a42=(a42*a28);
  a36=(a36+a42);
  a42=arg[3]? arg[3][16] : 0;
  a43=(a43*a42);
  a36=(a36+a43);
  a43=arg[3]? arg[3][17] : 0;
  a44=(a44*a43);
  a36=(a36+a44);
  a44=arg[3]? arg[3][18] : 0;
  a45=(a45*a44);
  a36=(a36+a45);
  a45=arg[3]? arg[3][19] : 0;
  a46=(a46*a45);
  a36=(a36+a46);
  a46=arg[3]? arg[3][20] : 0;
  a47=(a47*a46);
  a36=(a36+a47);
  a47=arg[3]? arg[3][21] : 0;
  a48=(a48*a47);
  a36=(a36+a48);
  a48=arg[3]? arg[3][22] : 0;
  a02=(a02*a48);
  a36=(a36+a02);
  a40=(a40*a26);
  a36=(a36-a40);
  a40=(a35*a12);
  a36=(a36-a40);
  a40=(a35*a14);
  a36=(a36-a40);
  a40=(a35*a20);
  a36=(a36-a40);
  a35=(a35*a22);
  a36=(a36-a35);
  a35=(a09*a39);
  a40=casadi_sq(a04);
  a35=(a35-a40);
  a35=(a36*a35);
  a37=(a37+a35);
  a35=arg[4]? arg[4][1] : 0;
  a37=(a37*a35);
  if (res[0]!=0) res[0][10]=a37;
  a38=(a36*a38);
  a37=(a03*a08);
  a04=(a34*a04);
  a37=(a37-a04);
  a04=(a25*a37);
  a38=(a38+a04);
  a39=(a34*a39);
  a08=casadi_sq(a08);
  a39=(a39-a08);
  a39=(a41*a39);
  a38=(a38+a39);
  a38=(a38*a35);
  if (res[0]!=0) res[0][11]=a38;
  a36=(a36*a05);
  a41=(a41*a37);
  a36=(a36+a41);
  a34=(a34*a09);
  a03=casadi_sq(a03);
  a34=(a34-a03);
  a25=(a25*a34);
  a36=(a36+a25);
  a36=(a36*a35);
  if (res[0]!=0) res[0][12]=a36;
  a36=arg[0]? arg[0][21] : 0;
  a35=arg[3]? arg[3][40] : 0;
  a25=(a36*a35);
  a25=(a25-a24);
  a24=arg[3]? arg[3][41] : 0;
  a34=(a24*a00);
  a25=(a25-a34);
  a34=arg[3]? arg[3][42] : 0;
  a03=(a34*a00);
  a09=arg[3]? arg[3][43] : 0;
  a09=casadi_sq(a09);
  a01=(a01+a09);
  a01=sqrt(a01);
  a03=(a03/a01);
  a25=(a25-a03);
  a03=arg[4]? arg[4][2] : 0;
  a25=(a25*a03);
  if (res[0]!=0) res[0][13]=a25;
  a25=arg[0]? arg[0][22] : 0;
  a01=(a25*a35);
  a01=(a01-a31);
  a31=(a24*a12);
  a01=(a01-a31);
  a31=(a34*a12);
  a13=(a13+a09);
  a13=sqrt(a13);
  a31=(a31/a13);
  a01=(a01-a31);
  a01=(a01*a03);
  if (res[0]!=0) res[0][14]=a01;
  a01=arg[0]? arg[0][23] : 0;
  a31=(a01*a35);
  a31=(a31-a32);
  a32=(a24*a14);
  a31=(a31-a32);
  a32=(a34*a14);
  a15=(a15+a09);
  a15=sqrt(a15);
  a32=(a32/a15);
  a31=(a31-a32);
  a31=(a31*a03);
  if (res[0]!=0) res[0][15]=a31;
  a31=arg[0]? arg[0][24] : 0;
  a32=(a31*a35);
  a32=(a32-a27);
  a27=(a24*a16);
  a32=(a32-a27);
  a27=(a34*a16);
  a17=(a09+a17);
  a17=sqrt(a17);
  a27=(a27/a17);
  a32=(a32-a27);
  a32=(a32*a03);
  if (res[0]!=0) res[0][16]=a32;
  a32=arg[0]? arg[0][25] : 0;
  a27=(a32*a35);
  a27=(a27-a29);
  a29=(a24*a18);
  a27=(a27-a29);
  a29=(a34*a18);
  a19=(a09+a19);
  a19=sqrt(a19);
  a29=(a29/a19);
  a27=(a27-a29);
  a27=(a27*a03);
  if (res[0]!=0) res[0][17]=a27;
  a27=arg[0]? arg[0][26] : 0;
  a29=(a27*a35);
  a29=(a29-a33);
  a33=(a24*a20);
  a29=(a29-a33);
  a33=(a34*a20);
  a21=(a09+a21);
  a21=sqrt(a21);
  a33=(a33/a21);
  a29=(a29-a33);
  a29=(a29*a03);
  if (res[0]!=0) res[0][18]=a29;
  a29=arg[0]? arg[0][27] : 0;
  a33=(a29*a35);
  a33=(a33-a07);
  a07=(a24*a22);
  a33=(a33-a07);
  a07=(a34*a22);
  a23=(a09+a23);
  a23=sqrt(a23);
  a07=(a07/a23);
  a33=(a33-a07);
  a33=(a33*a03);
  if (res[0]!=0) res[0][19]=a33;
  a33=arg[0]? arg[0][28] : 0;
  a35=(a33*a35);
  a35=(a35-a30);
  a24=(a24*a10);
  a35=(a35-a24);
  a34=(a34*a10);
  a11=(a11+a09);
  a11=sqrt(a11);
  a34=(a34/a11);
  a35=(a35-a34);
  a35=(a35*a03);
  if (res[0]!=0) res[0][20]=a35;
  a35=arg[0]? arg[0][29] : 0;
  a03=arg[3]? arg[3][37] : 0;
  a36=(a03*a36);
  a36=(a35-a36);
  a34=arg[3]? arg[3][39] : 0;
  a00=(a34*a00);
  a36=(a36-a00);
  a00=arg[4]? arg[4][3] : 0;
  a36=(a36*a00);
  if (res[0]!=0) res[0][21]=a36;
  a36=arg[0]? arg[0][30] : 0;
  a25=(a03*a25);
  a25=(a36-a25);
  a12=(a34*a12);
  a25=(a25-a12);
  a25=(a25*a00);
  if (res[0]!=0) res[0][22]=a25;
  a25=arg[0]? arg[0][31] : 0;
  a01=(a03*a01);
  a01=(a25-a01);
  a14=(a34*a14);
  a01=(a01-a14);
  a01=(a01*a00);
  if (res[0]!=0) res[0][23]=a01;
  a01=arg[0]? arg[0][32] : 0;
  a31=(a03*a31);
  a31=(a01-a31);
  a16=(a34*a16);
  a31=(a31-a16);
  a31=(a31*a00);
  if (res[0]!=0) res[0][24]=a31;
  a31=arg[0]? arg[0][33] : 0;
  a32=(a03*a32);
  a32=(a31-a32);
  a18=(a34*a18);
  a32=(a32-a18);
  a32=(a32*a00);
  if (res[0]!=0) res[0][25]=a32;
  a32=arg[0]? arg[0][34] : 0;
  a27=(a03*a27);
  a27=(a32-a27);
  a20=(a34*a20);
  a27=(a27-a20);
  a27=(a27*a00);
  if (res[0]!=0) res[0][26]=a27;
  a27=arg[0]? arg[0][35] : 0;
  a29=(a03*a29);
  a29=(a27-a29);
  a22=(a34*a22);
  a29=(a29-a22);
  a29=(a29*a00);
  if (res[0]!=0) res[0][27]=a29;
  a29=arg[0]? arg[0][36] : 0;
  a03=(a03*a33);
  a03=(a29-a03);
  a34=(a34*a10);
  a03=(a03-a34);
  a03=(a03*a00);
  if (res[0]!=0) res[0][28]=a03;
  a03=arg[3]? arg[3][44] : 0;
  a00=arg[1]? arg[1][0] : 0;
  a00=(a03*a00);
  a00=(a00-a35);
  a35=arg[4]? arg[4][4] : 0;
  a00=(a00*a35);
  if (res[0]!=0) res[0][29]=a00;
  a00=arg[1]? arg[1][1] : 0;
  a00=(a03*a00);
  a00=(a00-a36);
  a00=(a00*a35);
  if (res[0]!=0) res[0][30]=a00;
  a00=arg[1]? arg[1][2] : 0;
  a00=(a03*a00);
  a00=(a00-a25);
  a00=(a00*a35);
  if (res[0]!=0) res[0][31]=a00;
  a00=arg[1]? arg[1][3] : 0;
  a00=(a03*a00);
  a00=(a00-a01);
  a00=(a00*a35);
  if (res[0]!=0) res[0][32]=a00;
  a00=arg[1]? arg[1][4] : 0;
  a00=(a03*a00);
  a00=(a00-a31);
  a00=(a00*a35);
  if (res[0]!=0) res[0][33]=a00;
  a00=arg[1]? arg[1][5] : 0;
  a00=(a03*a00);
  a00=(a00-a32);
  a00=(a00*a35);
  if (res[0]!=0) res[0][34]=a00;
  a00=arg[1]? arg[1][6] : 0;
  a00=(a03*a00);
  a00=(a00-a27);
  a00=(a00*a35);
  if (res[0]!=0) res[0][35]=a00;
  a00=arg[1]? arg[1][7] : 0;
  a03=(a03*a00);
  a03=(a03-a29);
  a03=(a03*a35);
  if (res[0]!=0) res[0][36]=a03;
  return 0;
}

int octo_coax_x8_paper_kernel_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_dynamics_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f0(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_dynamics_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_dynamics_release(int mem) {
}

void octo_coax_x8_paper_kernel_dynamics_incref(void) {
}

void octo_coax_x8_paper_kernel_dynamics_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_dynamics_n_in(void) { return 5;}

casadi_int octo_coax_x8_paper_kernel_dynamics_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_dynamics_reciprocals:(i0[47])->(o0[5]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[0]? arg[0][0] : 0;
  a0=(1./a0);
  if (res[0]!=0) res[0][0]=a0;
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
  if (res[0]!=0) res[0][1]=a2;
  a2=arg[0]? arg[0][36] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][2]=a2;
  a2=arg[0]? arg[0][38] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][3]=a2;
  a2=arg[0]? arg[0][45] : 0;
  a2=(1./a2);
  if (res[0]!=0) res[0][4]=a2;
  return 0;
}

int octo_coax_x8_paper_kernel_dynamics_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_dynamics_reciprocals_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_dynamics_reciprocals_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_dynamics_reciprocals_release(int mem) {
}

void octo_coax_x8_paper_kernel_dynamics_reciprocals_incref(void) {
}

void octo_coax_x8_paper_kernel_dynamics_reciprocals_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_dynamics_reciprocals_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_kernel_dynamics_reciprocals_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_dynamics_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_dynamics_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_dynamics_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_dynamics_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_dynamics_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_dynamics_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_dynamics_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_jac_x:(x[37],u[8],d[3],p[47])->(df_dx[37x37]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51;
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
  if (res[0]!=0) res[0][93]=a00;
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
  a01=1.;
  if (res[0]!=0) res[0][111]=a01;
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
  if (res[0]!=0) res[0][149]=a01;
  if (res[0]!=0) res[0][150]=a00;
  if (res[0]!=0) res[0][151]=a00;
  if (res[0]!=0) res[0][152]=a00;
  if (res[0]!=0) res[0][153]=a00;
  if (res[0]!=0) res[0][154]=a00;
  if (res[0]!=0) res[0][155]=a00;
  if (res[0]!=0) res[0][156]=a00;
  if (res[0]!=0) res[0][157]=a00;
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
  if (res[0]!=0) res[0][187]=a01;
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
  if (res[0]!=0) res[0][220]=a00;
  if (res[0]!=0) res[0][221]=a00;
  if (res[0]!=0) res[0][222]=a00;
  if (res[0]!=0) res[0][223]=a00;
  if (res[0]!=0) res[0][224]=a00;
  a02=arg[0]? arg[0][13] : 0;
  a03=casadi_sq(a02);
  a04=arg[3]? arg[3][34] : 0;
  a05=arg[0]? arg[0][8] : 0;
  a06=(2.*a05);
  a06=(a04*a06);
  a07=(a03*a06);
  a08=arg[0]? arg[0][20] : 0;
  a09=casadi_sq(a08);
  a10=(a09*a06);
  a07=(a07+a10);
  a10=arg[0]? arg[0][14] : 0;
  a11=casadi_sq(a10);
  a12=(a11*a06);
  a07=(a07+a12);
  a12=arg[0]? arg[0][15] : 0;
  a13=casadi_sq(a12);
  a14=(a13*a06);
  a07=(a07+a14);
  a14=arg[0]? arg[0][16] : 0;
  a15=casadi_sq(a14);
  a16=(a15*a06);
  a07=(a07+a16);
  a16=arg[0]? arg[0][17] : 0;
  a17=casadi_sq(a16);
  a18=(a17*a06);
  a07=(a07+a18);
  a18=arg[0]? arg[0][18] : 0;
  a19=casadi_sq(a18);
  a20=(a19*a06);
  a07=(a07+a20);
  a20=arg[0]? arg[0][19] : 0;
  a21=casadi_sq(a20);
  a06=(a21*a06);
  a07=(a07+a06);
  a06=arg[3]? arg[3][0] : 0;
  a07=(a07/a06);
  if (res[0]!=0) res[0][225]=a07;
  a07=arg[0]? arg[0][7] : 0;
  a22=(2.*a07);
  a22=(a04*a22);
  a23=(a03*a22);
  a24=(a09*a22);
  a23=(a23+a24);
  a24=(a11*a22);
  a23=(a23+a24);
  a24=(a13*a22);
  a23=(a23+a24);
  a24=(a15*a22);
  a23=(a23+a24);
  a24=(a17*a22);
  a23=(a23+a24);
  a24=(a19*a22);
  a23=(a23+a24);
  a22=(a21*a22);
  a23=(a23+a22);
  a23=(a23/a06);
  a23=(-a23);
  if (res[0]!=0) res[0][226]=a23;
  if (res[0]!=0) res[0][227]=a00;
  if (res[0]!=0) res[0][228]=a00;
  a23=5.0000000000000000e-01;
  a22=arg[0]? arg[0][10] : 0;
  a24=(a23*a22);
  if (res[0]!=0) res[0][229]=a24;
  a25=arg[0]? arg[0][11] : 0;
  a26=(a23*a25);
  if (res[0]!=0) res[0][230]=a26;
  a26=arg[0]? arg[0][12] : 0;
  a27=(a23*a26);
  if (res[0]!=0) res[0][231]=a27;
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
  if (res[0]!=0) res[0][251]=a00;
  if (res[0]!=0) res[0][252]=a00;
  if (res[0]!=0) res[0][253]=a00;
  if (res[0]!=0) res[0][254]=a00;
  if (res[0]!=0) res[0][255]=a00;
  if (res[0]!=0) res[0][256]=a00;
  if (res[0]!=0) res[0][257]=a00;
  if (res[0]!=0) res[0][258]=a00;
  if (res[0]!=0) res[0][259]=a00;
  if (res[0]!=0) res[0][260]=a00;
  if (res[0]!=0) res[0][261]=a00;
  a27=arg[0]? arg[0][9] : 0;
  a28=(2.*a27);
  a28=(a04*a28);
  a29=(a03*a28);
  a30=(a09*a28);
  a29=(a29+a30);
  a30=(a11*a28);
  a29=(a29+a30);
  a30=(a13*a28);
  a29=(a29+a30);
  a30=(a15*a28);
  a29=(a29+a30);
  a30=(a17*a28);
  a29=(a29+a30);
  a30=(a19*a28);
  a29=(a29+a30);
  a28=(a21*a28);
  a29=(a29+a28);
  a29=(a29/a06);
  if (res[0]!=0) res[0][262]=a29;
  a29=arg[0]? arg[0][6] : 0;
  a28=(2.*a29);
  a30=(a04*a28);
  a31=(a03*a30);
  a32=(a09*a30);
  a31=(a31+a32);
  a32=(a11*a30);
  a31=(a31+a32);
  a32=(a13*a30);
  a31=(a31+a32);
  a32=(a15*a30);
  a31=(a31+a32);
  a32=(a17*a30);
  a31=(a31+a32);
  a32=(a19*a30);
  a31=(a31+a32);
  a30=(a21*a30);
  a31=(a31+a30);
  a31=(a31/a06);
  a31=(-a31);
  if (res[0]!=0) res[0][263]=a31;
  a31=-4.;
  a30=(a31*a07);
  a30=(a04*a30);
  a32=(a03*a30);
  a33=(a09*a30);
  a32=(a32+a33);
  a33=(a11*a30);
  a32=(a32+a33);
  a33=(a13*a30);
  a32=(a32+a33);
  a33=(a15*a30);
  a32=(a32+a33);
  a33=(a17*a30);
  a32=(a32+a33);
  a33=(a19*a30);
  a32=(a32+a33);
  a30=(a21*a30);
  a32=(a32+a30);
  a32=(a32/a06);
  if (res[0]!=0) res[0][264]=a32;
  a32=(-a24);
  if (res[0]!=0) res[0][265]=a32;
  if (res[0]!=0) res[0][266]=a00;
  a32=(a23*a26);
  a32=(-a32);
  if (res[0]!=0) res[0][267]=a32;
  a32=(a23*a25);
  if (res[0]!=0) res[0][268]=a32;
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
  if (res[0]!=0) res[0][282]=a00;
  if (res[0]!=0) res[0][283]=a00;
  if (res[0]!=0) res[0][284]=a00;
  if (res[0]!=0) res[0][285]=a00;
  if (res[0]!=0) res[0][286]=a00;
  if (res[0]!=0) res[0][287]=a00;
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
  a32=(a04*a28);
  a30=(a03*a32);
  a33=(a09*a32);
  a30=(a30+a33);
  a33=(a11*a32);
  a30=(a30+a33);
  a33=(a13*a32);
  a30=(a30+a33);
  a33=(a15*a32);
  a30=(a30+a33);
  a33=(a17*a32);
  a30=(a30+a33);
  a33=(a19*a32);
  a30=(a30+a33);
  a32=(a21*a32);
  a30=(a30+a32);
  a30=(a30/a06);
  if (res[0]!=0) res[0][299]=a30;
  a30=(2.*a27);
  a30=(a04*a30);
  a32=(a03*a30);
  a33=(a09*a30);
  a32=(a32+a33);
  a33=(a11*a30);
  a32=(a32+a33);
  a33=(a13*a30);
  a32=(a32+a33);
  a33=(a15*a30);
  a32=(a32+a33);
  a33=(a17*a30);
  a32=(a32+a33);
  a33=(a19*a30);
  a32=(a32+a33);
  a30=(a21*a30);
  a32=(a32+a30);
  a32=(a32/a06);
  if (res[0]!=0) res[0][300]=a32;
  a31=(a31*a05);
  a31=(a04*a31);
  a32=(a03*a31);
  a30=(a09*a31);
  a32=(a32+a30);
  a30=(a11*a31);
  a32=(a32+a30);
  a30=(a13*a31);
  a32=(a32+a30);
  a30=(a15*a31);
  a32=(a32+a30);
  a30=(a17*a31);
  a32=(a32+a30);
  a30=(a19*a31);
  a32=(a32+a30);
  a31=(a21*a31);
  a32=(a32+a31);
  a32=(a32/a06);
  if (res[0]!=0) res[0][301]=a32;
  a32=(a23*a25);
  a32=(-a32);
  if (res[0]!=0) res[0][302]=a32;
  a32=(a23*a26);
  if (res[0]!=0) res[0][303]=a32;
  if (res[0]!=0) res[0][304]=a00;
  a32=(-a24);
  if (res[0]!=0) res[0][305]=a32;
  if (res[0]!=0) res[0][306]=a00;
  if (res[0]!=0) res[0][307]=a00;
  if (res[0]!=0) res[0][308]=a00;
  if (res[0]!=0) res[0][309]=a00;
  if (res[0]!=0) res[0][310]=a00;
  if (res[0]!=0) res[0][311]=a00;
  if (res[0]!=0) res[0][312]=a00;
  if (res[0]!=0) res[0][313]=a00;
  if (res[0]!=0) res[0][314]=a00;
  if (res[0]!=0) res[0][315]=a00;
  if (res[0]!=0) res[0][316]=a00;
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
  if (res[0]!=0) res[0][328]=a00;
  if (res[0]!=0) res[0][329]=a00;
  if (res[0]!=0) res[0][330]=a00;
  if (res[0]!=0) res[0][331]=a00;
  if (res[0]!=0) res[0][332]=a00;
  if (res[0]!=0) res[0][333]=a00;
  if (res[0]!=0) res[0][334]=a00;
  if (res[0]!=0) res[0][335]=a00;
  a32=(2.*a07);
  a31=(a04*a32);
  a30=(a03*a31);
  a33=(a09*a31);
  a30=(a30+a33);
  a33=(a11*a31);
  a30=(a30+a33);
  a33=(a13*a31);
  a30=(a30+a33);
  a33=(a15*a31);
  a30=(a30+a33);
  a33=(a17*a31);
  a30=(a30+a33);
  a33=(a19*a31);
  a30=(a30+a33);
  a31=(a21*a31);
  a30=(a30+a31);
  a30=(a30/a06);
  if (res[0]!=0) res[0][336]=a30;
  a30=(2.*a05);
  a31=(a04*a30);
  a33=(a03*a31);
  a34=(a09*a31);
  a33=(a33+a34);
  a34=(a11*a31);
  a33=(a33+a34);
  a34=(a13*a31);
  a33=(a33+a34);
  a34=(a15*a31);
  a33=(a33+a34);
  a34=(a17*a31);
  a33=(a33+a34);
  a34=(a19*a31);
  a33=(a33+a34);
  a31=(a21*a31);
  a33=(a33+a31);
  a33=(a33/a06);
  if (res[0]!=0) res[0][337]=a33;
  if (res[0]!=0) res[0][338]=a00;
  a33=(a23*a26);
  a33=(-a33);
  if (res[0]!=0) res[0][339]=a33;
  a33=(a23*a25);
  a33=(-a33);
  if (res[0]!=0) res[0][340]=a33;
  if (res[0]!=0) res[0][341]=a24;
  if (res[0]!=0) res[0][342]=a00;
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
  if (res[0]!=0) res[0][353]=a00;
  if (res[0]!=0) res[0][354]=a00;
  if (res[0]!=0) res[0][355]=a00;
  if (res[0]!=0) res[0][356]=a00;
  if (res[0]!=0) res[0][357]=a00;
  if (res[0]!=0) res[0][358]=a00;
  if (res[0]!=0) res[0][359]=a00;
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
  if (res[0]!=0) res[0][375]=a00;
  a24=(a23*a07);
  a24=(-a24);
  if (res[0]!=0) res[0][376]=a24;
  a24=(a23*a29);
  if (res[0]!=0) res[0][377]=a24;
  a24=(a23*a27);
  if (res[0]!=0) res[0][378]=a24;
  a24=(a23*a05);
  a24=(-a24);
  if (res[0]!=0) res[0][379]=a24;
  a24=arg[3]? arg[3][4] : 0;
  a33=arg[3]? arg[3][6] : 0;
  a31=(a24*a33);
  a34=arg[3]? arg[3][5] : 0;
  a35=arg[3]? arg[3][2] : 0;
  a36=(a34*a35);
  a31=(a31-a36);
  a36=arg[3]? arg[3][1] : 0;
  a37=(a25*a36);
  a38=(a22*a24);
  a39=(a24*a22);
  a40=(a35*a25);
  a39=(a39+a40);
  a40=(a33*a26);
  a39=(a39+a40);
  a38=(a38+a39);
  a37=(a37-a38);
  a38=(a31*a37);
  a40=(a34*a33);
  a41=arg[3]? arg[3][3] : 0;
  a42=(a24*a41);
  a40=(a40-a42);
  a42=(a22*a34);
  a43=(a34*a22);
  a44=(a33*a25);
  a43=(a43+a44);
  a44=(a41*a26);
  a43=(a43+a44);
  a42=(a42+a43);
  a44=(a26*a36);
  a42=(a42-a44);
  a44=arg[3]? arg[3][36] : 0;
  a45=(a02*a44);
  a42=(a42-a45);
  a45=(a14*a44);
  a42=(a42-a45);
  a45=(a16*a44);
  a42=(a42-a45);
  a45=(a08*a44);
  a42=(a42-a45);
  a45=(a44*a10);
  a42=(a42+a45);
  a45=(a44*a12);
  a42=(a42+a45);
  a45=(a44*a18);
  a42=(a42+a45);
  a45=(a44*a20);
  a42=(a42+a45);
  a45=(a40*a42);
  a38=(a38+a45);
  a45=(a35*a41);
  a46=casadi_sq(a33);
  a45=(a45-a46);
  a47=(a26*a24);
  a48=(a25*a34);
  a47=(a47-a48);
  a48=(a45*a47);
  a38=(a38+a48);
  a48=(a36*a35);
  a48=(a48*a41);
  a46=(a46*a36);
  a49=casadi_sq(a34);
  a50=(a49*a35);
  a46=(a46+a50);
  a50=casadi_sq(a24);
  a51=(a50*a41);
  a46=(a46+a51);
  a48=(a48-a46);
  a46=(2.*a24);
  a46=(a46*a34);
  a46=(a46*a33);
  a48=(a48+a46);
  a38=(a38/a48);
  if (res[0]!=0) res[0][380]=a38;
  a38=(a40*a47);
  a46=(a24*a34);
  a51=(a36*a33);
  a46=(a46-a51);
  a51=(a46*a37);
  a38=(a38+a51);
  a51=(a36*a41);
  a51=(a51-a49);
  a49=(a51*a42);
  a38=(a38+a49);
  a38=(a38/a48);
  if (res[0]!=0) res[0][381]=a38;
  a47=(a31*a47);
  a42=(a46*a42);
  a47=(a47+a42);
  a42=(a36*a35);
  a42=(a42-a50);
  a37=(a42*a37);
  a47=(a47+a37);
  a47=(a47/a48);
  if (res[0]!=0) res[0][382]=a47;
  if (res[0]!=0) res[0][383]=a00;
  if (res[0]!=0) res[0][384]=a00;
  if (res[0]!=0) res[0][385]=a00;
  if (res[0]!=0) res[0][386]=a00;
  if (res[0]!=0) res[0][387]=a00;
  if (res[0]!=0) res[0][388]=a00;
  if (res[0]!=0) res[0][389]=a00;
  if (res[0]!=0) res[0][390]=a00;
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
  if (res[0]!=0) res[0][406]=a00;
  if (res[0]!=0) res[0][407]=a00;
  if (res[0]!=0) res[0][408]=a00;
  if (res[0]!=0) res[0][409]=a00;
  if (res[0]!=0) res[0][410]=a00;
  if (res[0]!=0) res[0][411]=a00;
  if (res[0]!=0) res[0][412]=a00;
  a47=(a23*a05);
  a37=(-a47);
  if (res[0]!=0) res[0][413]=a37;
  a37=(a23*a27);
  a50=(-a37);
  if (res[0]!=0) res[0][414]=a50;
  a29=(a23*a29);
  if (res[0]!=0) res[0][415]=a29;
  a23=(a23*a07);
  if (res[0]!=0) res[0][416]=a23;
  a50=(a25*a24);
  a36=(a36*a22);
  a38=(a24*a25);
  a36=(a36+a38);
  a38=(a34*a26);
  a36=(a36+a38);
  a50=(a50+a36);
  a38=(a22*a35);
  a50=(a50-a38);
  a38=(a31*a50);
  a49=(a22*a33);
  a24=(a26*a24);
  a49=(a49-a24);
  a24=(a40*a49);
  a38=(a38+a24);
  a35=(a26*a35);
  a24=(a02*a44);
  a35=(a35+a24);
  a24=(a14*a44);
  a35=(a35+a24);
  a24=(a16*a44);
  a35=(a35+a24);
  a24=(a08*a44);
  a35=(a35+a24);
  a24=(a25*a33);
  a24=(a24+a43);
  a35=(a35-a24);
  a24=(a10*a44);
  a35=(a35-a24);
  a24=(a12*a44);
  a35=(a35-a24);
  a24=(a18*a44);
  a35=(a35-a24);
  a24=(a20*a44);
  a35=(a35-a24);
  a24=(a45*a35);
  a38=(a38+a24);
  a38=(a38/a48);
  if (res[0]!=0) res[0][417]=a38;
  a38=(a40*a35);
  a24=(a46*a50);
  a38=(a38+a24);
  a24=(a51*a49);
  a38=(a38+a24);
  a38=(a38/a48);
  if (res[0]!=0) res[0][418]=a38;
  a35=(a31*a35);
  a49=(a46*a49);
  a35=(a35+a49);
  a50=(a42*a50);
  a35=(a35+a50);
  a35=(a35/a48);
  if (res[0]!=0) res[0][419]=a35;
  if (res[0]!=0) res[0][420]=a00;
  if (res[0]!=0) res[0][421]=a00;
  if (res[0]!=0) res[0][422]=a00;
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
  if (res[0]!=0) res[0][437]=a00;
  if (res[0]!=0) res[0][438]=a00;
  if (res[0]!=0) res[0][439]=a00;
  if (res[0]!=0) res[0][440]=a00;
  if (res[0]!=0) res[0][441]=a00;
  if (res[0]!=0) res[0][442]=a00;
  if (res[0]!=0) res[0][443]=a00;
  if (res[0]!=0) res[0][444]=a00;
  if (res[0]!=0) res[0][445]=a00;
  if (res[0]!=0) res[0][446]=a00;
  if (res[0]!=0) res[0][447]=a00;
  if (res[0]!=0) res[0][448]=a00;
  if (res[0]!=0) res[0][449]=a00;
  a37=(-a37);
  if (res[0]!=0) res[0][450]=a37;
  if (res[0]!=0) res[0][451]=a47;
  a23=(-a23);
  if (res[0]!=0) res[0][452]=a23;
  if (res[0]!=0) res[0][453]=a29;
  a29=(a25*a34);
  a23=(a22*a33);
  a29=(a29-a23);
  a23=(a31*a29);
  a47=(a22*a41);
  a34=(a26*a34);
  a34=(a34+a36);
  a47=(a47-a34);
  a34=(a40*a47);
  a23=(a23+a34);
  a26=(a26*a33);
  a26=(a26+a39);
  a41=(a25*a41);
  a26=(a26-a41);
  a41=(a45*a26);
  a23=(a23+a41);
  a23=(a23/a48);
  if (res[0]!=0) res[0][454]=a23;
  a23=(a40*a26);
  a41=(a46*a29);
  a23=(a23+a41);
  a41=(a51*a47);
  a23=(a23+a41);
  a23=(a23/a48);
  if (res[0]!=0) res[0][455]=a23;
  a26=(a31*a26);
  a47=(a46*a47);
  a26=(a26+a47);
  a29=(a42*a29);
  a26=(a26+a29);
  a26=(a26/a48);
  if (res[0]!=0) res[0][456]=a26;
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
  if (res[0]!=0) res[0][468]=a00;
  if (res[0]!=0) res[0][469]=a00;
  if (res[0]!=0) res[0][470]=a00;
  if (res[0]!=0) res[0][471]=a00;
  if (res[0]!=0) res[0][472]=a00;
  if (res[0]!=0) res[0][473]=a00;
  if (res[0]!=0) res[0][474]=a00;
  if (res[0]!=0) res[0][475]=a00;
  if (res[0]!=0) res[0][476]=a00;
  if (res[0]!=0) res[0][477]=a00;
  if (res[0]!=0) res[0][478]=a00;
  if (res[0]!=0) res[0][479]=a00;
  if (res[0]!=0) res[0][480]=a00;
  if (res[0]!=0) res[0][481]=a00;
  if (res[0]!=0) res[0][482]=a00;
  if (res[0]!=0) res[0][483]=a00;
  a26=(a28*a05);
  a32=(a32*a27);
  a26=(a26+a32);
  a26=(a04*a26);
  a32=(2.*a02);
  a29=(a26*a32);
  a29=(a29/a06);
  if (res[0]!=0) res[0][484]=a29;
  a30=(a30*a27);
  a28=(a28*a07);
  a30=(a30-a28);
  a30=(a04*a30);
  a28=(a30*a32);
  a28=(a28/a06);
  if (res[0]!=0) res[0][485]=a28;
  a28=-2.;
  a07=casadi_sq(a07);
  a07=(a28*a07);
  a01=(a01+a07);
  a05=casadi_sq(a05);
  a28=(a28*a05);
  a01=(a01+a28);
  a01=(a04*a01);
  a28=(a01*a32);
  a28=(a28/a06);
  if (res[0]!=0) res[0][486]=a28;
  if (res[0]!=0) res[0][487]=a00;
  if (res[0]!=0) res[0][488]=a00;
  if (res[0]!=0) res[0][489]=a00;
  if (res[0]!=0) res[0][490]=a00;
  a28=arg[3]? arg[3][35] : 0;
  a05=(a28*a32);
  a07=(a31*a05);
  a27=arg[3]? arg[3][7] : 0;
  a32=(a04*a32);
  a27=(a27*a32);
  a29=(a44*a22);
  a27=(a27+a29);
  a47=(a40*a27);
  a07=(a07-a47);
  a25=(a44*a25);
  a47=arg[3]? arg[3][15] : 0;
  a47=(a47*a32);
  a47=(a25+a47);
  a32=(a45*a47);
  a07=(a07+a32);
  a07=(a07/a48);
  if (res[0]!=0) res[0][491]=a07;
  a07=(a40*a47);
  a32=(a46*a05);
  a07=(a07+a32);
  a32=(a51*a27);
  a07=(a07-a32);
  a07=(a07/a48);
  if (res[0]!=0) res[0][492]=a07;
  a47=(a31*a47);
  a27=(a46*a27);
  a47=(a47-a27);
  a27=(a42*a05);
  a47=(a47+a27);
  a47=(a47/a48);
  if (res[0]!=0) res[0][493]=a47;
  a47=arg[3]? arg[3][41] : 0;
  a05=(a05+a47);
  a27=arg[3]? arg[3][42] : 0;
  a07=arg[3]? arg[3][43] : 0;
  a07=casadi_sq(a07);
  a03=(a03+a07);
  a03=sqrt(a03);
  a32=(a27/a03);
  a23=(a27*a02);
  a23=(a23/a03);
  a23=(a23/a03);
  a02=(a02/a03);
  a23=(a23*a02);
  a32=(a32-a23);
  a05=(a05+a32);
  a05=(a05/a44);
  a05=(-a05);
  if (res[0]!=0) res[0][494]=a05;
  if (res[0]!=0) res[0][495]=a00;
  if (res[0]!=0) res[0][496]=a00;
  if (res[0]!=0) res[0][497]=a00;
  if (res[0]!=0) res[0][498]=a00;
  if (res[0]!=0) res[0][499]=a00;
  if (res[0]!=0) res[0][500]=a00;
  if (res[0]!=0) res[0][501]=a00;
  a05=arg[3]? arg[3][39] : 0;
  a32=arg[3]? arg[3][38] : 0;
  a23=(a05/a32);
  a23=(-a23);
  if (res[0]!=0) res[0][502]=a23;
  if (res[0]!=0) res[0][503]=a00;
  if (res[0]!=0) res[0][504]=a00;
  if (res[0]!=0) res[0][505]=a00;
  if (res[0]!=0) res[0][506]=a00;
  if (res[0]!=0) res[0][507]=a00;
  if (res[0]!=0) res[0][508]=a00;
  if (res[0]!=0) res[0][509]=a00;
  if (res[0]!=0) res[0][510]=a00;
  if (res[0]!=0) res[0][511]=a00;
  if (res[0]!=0) res[0][512]=a00;
  if (res[0]!=0) res[0][513]=a00;
  if (res[0]!=0) res[0][514]=a00;
  if (res[0]!=0) res[0][515]=a00;
  if (res[0]!=0) res[0][516]=a00;
  if (res[0]!=0) res[0][517]=a00;
  if (res[0]!=0) res[0][518]=a00;
  if (res[0]!=0) res[0][519]=a00;
  if (res[0]!=0) res[0][520]=a00;
  a23=(2.*a10);
  a02=(a26*a23);
  a02=(a02/a06);
  if (res[0]!=0) res[0][521]=a02;
  a02=(a30*a23);
  a02=(a02/a06);
  if (res[0]!=0) res[0][522]=a02;
  a02=(a01*a23);
  a02=(a02/a06);
  if (res[0]!=0) res[0][523]=a02;
  if (res[0]!=0) res[0][524]=a00;
  if (res[0]!=0) res[0][525]=a00;
  if (res[0]!=0) res[0][526]=a00;
  if (res[0]!=0) res[0][527]=a00;
  a02=(a22*a44);
  a03=arg[3]? arg[3][8] : 0;
  a41=(a04*a23);
  a03=(a03*a41);
  a02=(a02-a03);
  a03=(a40*a02);
  a23=(a28*a23);
  a39=(a31*a23);
  a03=(a03-a39);
  a39=arg[3]? arg[3][16] : 0;
  a39=(a39*a41);
  a39=(a39-a25);
  a41=(a45*a39);
  a03=(a03+a41);
  a03=(a03/a48);
  if (res[0]!=0) res[0][528]=a03;
  a03=(a40*a39);
  a41=(a46*a23);
  a03=(a03-a41);
  a41=(a51*a02);
  a03=(a03+a41);
  a03=(a03/a48);
  if (res[0]!=0) res[0][529]=a03;
  a39=(a31*a39);
  a02=(a46*a02);
  a39=(a39+a02);
  a02=(a42*a23);
  a39=(a39-a02);
  a39=(a39/a48);
  if (res[0]!=0) res[0][530]=a39;
  if (res[0]!=0) res[0][531]=a00;
  a23=(a23+a47);
  a11=(a11+a07);
  a11=sqrt(a11);
  a39=(a27/a11);
  a02=(a27*a10);
  a02=(a02/a11);
  a02=(a02/a11);
  a10=(a10/a11);
  a02=(a02*a10);
  a39=(a39-a02);
  a23=(a23+a39);
  a23=(a23/a44);
  a23=(-a23);
  if (res[0]!=0) res[0][532]=a23;
  if (res[0]!=0) res[0][533]=a00;
  if (res[0]!=0) res[0][534]=a00;
  if (res[0]!=0) res[0][535]=a00;
  if (res[0]!=0) res[0][536]=a00;
  if (res[0]!=0) res[0][537]=a00;
  if (res[0]!=0) res[0][538]=a00;
  if (res[0]!=0) res[0][539]=a00;
  a23=(a05/a32);
  a23=(-a23);
  if (res[0]!=0) res[0][540]=a23;
  if (res[0]!=0) res[0][541]=a00;
  if (res[0]!=0) res[0][542]=a00;
  if (res[0]!=0) res[0][543]=a00;
  if (res[0]!=0) res[0][544]=a00;
  if (res[0]!=0) res[0][545]=a00;
  if (res[0]!=0) res[0][546]=a00;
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
  a23=(2.*a12);
  a39=(a26*a23);
  a39=(a39/a06);
  if (res[0]!=0) res[0][558]=a39;
  a39=(a30*a23);
  a39=(a39/a06);
  if (res[0]!=0) res[0][559]=a39;
  a39=(a01*a23);
  a39=(a39/a06);
  if (res[0]!=0) res[0][560]=a39;
  if (res[0]!=0) res[0][561]=a00;
  if (res[0]!=0) res[0][562]=a00;
  if (res[0]!=0) res[0][563]=a00;
  if (res[0]!=0) res[0][564]=a00;
  a39=(a22*a44);
  a02=arg[3]? arg[3][9] : 0;
  a10=(a04*a23);
  a02=(a02*a10);
  a39=(a39-a02);
  a02=(a40*a39);
  a23=(a28*a23);
  a11=(a31*a23);
  a02=(a02-a11);
  a11=arg[3]? arg[3][17] : 0;
  a11=(a11*a10);
  a11=(a11-a25);
  a10=(a45*a11);
  a02=(a02+a10);
  a02=(a02/a48);
  if (res[0]!=0) res[0][565]=a02;
  a02=(a40*a11);
  a10=(a46*a23);
  a02=(a02-a10);
  a10=(a51*a39);
  a02=(a02+a10);
  a02=(a02/a48);
  if (res[0]!=0) res[0][566]=a02;
  a11=(a31*a11);
  a39=(a46*a39);
  a11=(a11+a39);
  a39=(a42*a23);
  a11=(a11-a39);
  a11=(a11/a48);
  if (res[0]!=0) res[0][567]=a11;
  if (res[0]!=0) res[0][568]=a00;
  if (res[0]!=0) res[0][569]=a00;
  a23=(a23+a47);
  a13=(a13+a07);
  a13=sqrt(a13);
  a11=(a27/a13);
  a39=(a27*a12);
  a39=(a39/a13);
  a39=(a39/a13);
  a12=(a12/a13);
  a39=(a39*a12);
  a11=(a11-a39);
  a23=(a23+a11);
  a23=(a23/a44);
  a23=(-a23);
  if (res[0]!=0) res[0][570]=a23;
  if (res[0]!=0) res[0][571]=a00;
  if (res[0]!=0) res[0][572]=a00;
  if (res[0]!=0) res[0][573]=a00;
  if (res[0]!=0) res[0][574]=a00;
  if (res[0]!=0) res[0][575]=a00;
  if (res[0]!=0) res[0][576]=a00;
  if (res[0]!=0) res[0][577]=a00;
  a23=(a05/a32);
  a23=(-a23);
  if (res[0]!=0) res[0][578]=a23;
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
  if (res[0]!=0) res[0][594]=a00;
  a23=(2.*a14);
  a11=(a26*a23);
  a11=(a11/a06);
  if (res[0]!=0) res[0][595]=a11;
  a11=(a30*a23);
  a11=(a11/a06);
  if (res[0]!=0) res[0][596]=a11;
  a11=(a01*a23);
  a11=(a11/a06);
  if (res[0]!=0) res[0][597]=a11;
  if (res[0]!=0) res[0][598]=a00;
  if (res[0]!=0) res[0][599]=a00;
  if (res[0]!=0) res[0][600]=a00;
  if (res[0]!=0) res[0][601]=a00;
  a11=(a28*a23);
  a39=(a31*a11);
  a12=arg[3]? arg[3][10] : 0;
  a23=(a04*a23);
  a12=(a12*a23);
  a12=(a12+a29);
  a13=(a40*a12);
  a39=(a39-a13);
  a13=arg[3]? arg[3][18] : 0;
  a13=(a13*a23);
  a13=(a25+a13);
  a23=(a45*a13);
  a39=(a39+a23);
  a39=(a39/a48);
  if (res[0]!=0) res[0][602]=a39;
  a39=(a40*a13);
  a23=(a46*a11);
  a39=(a39+a23);
  a23=(a51*a12);
  a39=(a39-a23);
  a39=(a39/a48);
  if (res[0]!=0) res[0][603]=a39;
  a13=(a31*a13);
  a12=(a46*a12);
  a13=(a13-a12);
  a12=(a42*a11);
  a13=(a13+a12);
  a13=(a13/a48);
  if (res[0]!=0) res[0][604]=a13;
  if (res[0]!=0) res[0][605]=a00;
  if (res[0]!=0) res[0][606]=a00;
  if (res[0]!=0) res[0][607]=a00;
  a11=(a11+a47);
  a15=(a07+a15);
  a15=sqrt(a15);
  a13=(a27/a15);
  a12=(a27*a14);
  a12=(a12/a15);
  a12=(a12/a15);
  a14=(a14/a15);
  a12=(a12*a14);
  a13=(a13-a12);
  a11=(a11+a13);
  a11=(a11/a44);
  a11=(-a11);
  if (res[0]!=0) res[0][608]=a11;
  if (res[0]!=0) res[0][609]=a00;
  if (res[0]!=0) res[0][610]=a00;
  if (res[0]!=0) res[0][611]=a00;
  if (res[0]!=0) res[0][612]=a00;
  if (res[0]!=0) res[0][613]=a00;
  if (res[0]!=0) res[0][614]=a00;
  if (res[0]!=0) res[0][615]=a00;
  a11=(a05/a32);
  a11=(-a11);
  if (res[0]!=0) res[0][616]=a11;
  if (res[0]!=0) res[0][617]=a00;
  if (res[0]!=0) res[0][618]=a00;
  if (res[0]!=0) res[0][619]=a00;
  if (res[0]!=0) res[0][620]=a00;
  if (res[0]!=0) res[0][621]=a00;
  if (res[0]!=0) res[0][622]=a00;
  if (res[0]!=0) res[0][623]=a00;
  if (res[0]!=0) res[0][624]=a00;
  if (res[0]!=0) res[0][625]=a00;
  if (res[0]!=0) res[0][626]=a00;
  if (res[0]!=0) res[0][627]=a00;
  if (res[0]!=0) res[0][628]=a00;
  if (res[0]!=0) res[0][629]=a00;
  if (res[0]!=0) res[0][630]=a00;
  if (res[0]!=0) res[0][631]=a00;
  a11=(2.*a16);
  a13=(a26*a11);
  a13=(a13/a06);
  if (res[0]!=0) res[0][632]=a13;
  a13=(a30*a11);
  a13=(a13/a06);
  if (res[0]!=0) res[0][633]=a13;
  a13=(a01*a11);
  a13=(a13/a06);
  if (res[0]!=0) res[0][634]=a13;
  if (res[0]!=0) res[0][635]=a00;
  if (res[0]!=0) res[0][636]=a00;
  if (res[0]!=0) res[0][637]=a00;
  if (res[0]!=0) res[0][638]=a00;
  a13=(a28*a11);
  a12=(a31*a13);
  a14=arg[3]? arg[3][11] : 0;
  a11=(a04*a11);
  a14=(a14*a11);
  a14=(a14+a29);
  a15=(a40*a14);
  a12=(a12-a15);
  a15=arg[3]? arg[3][19] : 0;
  a15=(a15*a11);
  a15=(a25+a15);
  a11=(a45*a15);
  a12=(a12+a11);
  a12=(a12/a48);
  if (res[0]!=0) res[0][639]=a12;
  a12=(a40*a15);
  a11=(a46*a13);
  a12=(a12+a11);
  a11=(a51*a14);
  a12=(a12-a11);
  a12=(a12/a48);
  if (res[0]!=0) res[0][640]=a12;
  a15=(a31*a15);
  a14=(a46*a14);
  a15=(a15-a14);
  a14=(a42*a13);
  a15=(a15+a14);
  a15=(a15/a48);
  if (res[0]!=0) res[0][641]=a15;
  if (res[0]!=0) res[0][642]=a00;
  if (res[0]!=0) res[0][643]=a00;
  if (res[0]!=0) res[0][644]=a00;
  if (res[0]!=0) res[0][645]=a00;
  a13=(a13+a47);
  a17=(a07+a17);
  a17=sqrt(a17);
  a15=(a27/a17);
  a14=(a27*a16);
  a14=(a14/a17);
  a14=(a14/a17);
  a16=(a16/a17);
  a14=(a14*a16);
  a15=(a15-a14);
  a13=(a13+a15);
  a13=(a13/a44);
  a13=(-a13);
  if (res[0]!=0) res[0][646]=a13;
  if (res[0]!=0) res[0][647]=a00;
  if (res[0]!=0) res[0][648]=a00;
  if (res[0]!=0) res[0][649]=a00;
  if (res[0]!=0) res[0][650]=a00;
  if (res[0]!=0) res[0][651]=a00;
  if (res[0]!=0) res[0][652]=a00;
  if (res[0]!=0) res[0][653]=a00;
  a13=(a05/a32);
  a13=(-a13);
  if (res[0]!=0) res[0][654]=a13;
  if (res[0]!=0) res[0][655]=a00;
  if (res[0]!=0) res[0][656]=a00;
  if (res[0]!=0) res[0][657]=a00;
  if (res[0]!=0) res[0][658]=a00;
  if (res[0]!=0) res[0][659]=a00;
  if (res[0]!=0) res[0][660]=a00;
  if (res[0]!=0) res[0][661]=a00;
  if (res[0]!=0) res[0][662]=a00;
  if (res[0]!=0) res[0][663]=a00;
  if (res[0]!=0) res[0][664]=a00;
  if (res[0]!=0) res[0][665]=a00;
  if (res[0]!=0) res[0][666]=a00;
  if (res[0]!=0) res[0][667]=a00;
  if (res[0]!=0) res[0][668]=a00;
  a13=(2.*a18);
  a15=(a26*a13);
  a15=(a15/a06);
  if (res[0]!=0) res[0][669]=a15;
  a15=(a30*a13);
  a15=(a15/a06);
  if (res[0]!=0) res[0][670]=a15;
  a15=(a01*a13);
  a15=(a15/a06);
  if (res[0]!=0) res[0][671]=a15;
  if (res[0]!=0) res[0][672]=a00;
  if (res[0]!=0) res[0][673]=a00;
  if (res[0]!=0) res[0][674]=a00;
  if (res[0]!=0) res[0][675]=a00;
  a15=(a22*a44);
  a14=arg[3]? arg[3][12] : 0;
  a16=(a04*a13);
  a14=(a14*a16);
  a15=(a15-a14);
  a14=(a40*a15);
  a13=(a28*a13);
  a17=(a31*a13);
  a14=(a14-a17);
  a17=arg[3]? arg[3][20] : 0;
  a17=(a17*a16);
  a17=(a17-a25);
  a16=(a45*a17);
  a14=(a14+a16);
  a14=(a14/a48);
  if (res[0]!=0) res[0][676]=a14;
  a14=(a40*a17);
  a16=(a46*a13);
  a14=(a14-a16);
  a16=(a51*a15);
  a14=(a14+a16);
  a14=(a14/a48);
  if (res[0]!=0) res[0][677]=a14;
  a17=(a31*a17);
  a15=(a46*a15);
  a17=(a17+a15);
  a15=(a42*a13);
  a17=(a17-a15);
  a17=(a17/a48);
  if (res[0]!=0) res[0][678]=a17;
  if (res[0]!=0) res[0][679]=a00;
  if (res[0]!=0) res[0][680]=a00;
  if (res[0]!=0) res[0][681]=a00;
  if (res[0]!=0) res[0][682]=a00;
  if (res[0]!=0) res[0][683]=a00;
  a13=(a13+a47);
  a19=(a07+a19);
  a19=sqrt(a19);
  a17=(a27/a19);
  a15=(a27*a18);
  a15=(a15/a19);
  a15=(a15/a19);
  a18=(a18/a19);
  a15=(a15*a18);
  a17=(a17-a15);
  a13=(a13+a17);
  a13=(a13/a44);
  a13=(-a13);
  if (res[0]!=0) res[0][684]=a13;
  if (res[0]!=0) res[0][685]=a00;
  if (res[0]!=0) res[0][686]=a00;
  if (res[0]!=0) res[0][687]=a00;
  if (res[0]!=0) res[0][688]=a00;
  if (res[0]!=0) res[0][689]=a00;
  if (res[0]!=0) res[0][690]=a00;
  if (res[0]!=0) res[0][691]=a00;
  a13=(a05/a32);
  a13=(-a13);
  if (res[0]!=0) res[0][692]=a13;
  if (res[0]!=0) res[0][693]=a00;
  if (res[0]!=0) res[0][694]=a00;
  if (res[0]!=0) res[0][695]=a00;
  if (res[0]!=0) res[0][696]=a00;
  if (res[0]!=0) res[0][697]=a00;
  if (res[0]!=0) res[0][698]=a00;
  if (res[0]!=0) res[0][699]=a00;
  if (res[0]!=0) res[0][700]=a00;
  if (res[0]!=0) res[0][701]=a00;
  if (res[0]!=0) res[0][702]=a00;
  if (res[0]!=0) res[0][703]=a00;
  if (res[0]!=0) res[0][704]=a00;
  if (res[0]!=0) res[0][705]=a00;
  a13=(2.*a20);
  a17=(a26*a13);
  a17=(a17/a06);
  if (res[0]!=0) res[0][706]=a17;
  a17=(a30*a13);
  a17=(a17/a06);
  if (res[0]!=0) res[0][707]=a17;
  a17=(a01*a13);
  a17=(a17/a06);
  if (res[0]!=0) res[0][708]=a17;
  if (res[0]!=0) res[0][709]=a00;
  if (res[0]!=0) res[0][710]=a00;
  if (res[0]!=0) res[0][711]=a00;
  if (res[0]!=0) res[0][712]=a00;
  a22=(a22*a44);
  a17=arg[3]? arg[3][13] : 0;
  a15=(a04*a13);
  a17=(a17*a15);
  a22=(a22-a17);
  a17=(a40*a22);
  a13=(a28*a13);
  a18=(a31*a13);
  a17=(a17-a18);
  a18=arg[3]? arg[3][21] : 0;
  a18=(a18*a15);
  a18=(a18-a25);
  a15=(a45*a18);
  a17=(a17+a15);
  a17=(a17/a48);
  if (res[0]!=0) res[0][713]=a17;
  a17=(a40*a18);
  a15=(a46*a13);
  a17=(a17-a15);
  a15=(a51*a22);
  a17=(a17+a15);
  a17=(a17/a48);
  if (res[0]!=0) res[0][714]=a17;
  a18=(a31*a18);
  a22=(a46*a22);
  a18=(a18+a22);
  a22=(a42*a13);
  a18=(a18-a22);
  a18=(a18/a48);
  if (res[0]!=0) res[0][715]=a18;
  if (res[0]!=0) res[0][716]=a00;
  if (res[0]!=0) res[0][717]=a00;
  if (res[0]!=0) res[0][718]=a00;
  if (res[0]!=0) res[0][719]=a00;
  if (res[0]!=0) res[0][720]=a00;
  if (res[0]!=0) res[0][721]=a00;
  a13=(a13+a47);
  a21=(a07+a21);
  a21=sqrt(a21);
  a18=(a27/a21);
  a22=(a27*a20);
  a22=(a22/a21);
  a22=(a22/a21);
  a20=(a20/a21);
  a22=(a22*a20);
  a18=(a18-a22);
  a13=(a13+a18);
  a13=(a13/a44);
  a13=(-a13);
  if (res[0]!=0) res[0][722]=a13;
  if (res[0]!=0) res[0][723]=a00;
  if (res[0]!=0) res[0][724]=a00;
  if (res[0]!=0) res[0][725]=a00;
  if (res[0]!=0) res[0][726]=a00;
  if (res[0]!=0) res[0][727]=a00;
  if (res[0]!=0) res[0][728]=a00;
  if (res[0]!=0) res[0][729]=a00;
  a13=(a05/a32);
  a13=(-a13);
  if (res[0]!=0) res[0][730]=a13;
  if (res[0]!=0) res[0][731]=a00;
  if (res[0]!=0) res[0][732]=a00;
  if (res[0]!=0) res[0][733]=a00;
  if (res[0]!=0) res[0][734]=a00;
  if (res[0]!=0) res[0][735]=a00;
  if (res[0]!=0) res[0][736]=a00;
  if (res[0]!=0) res[0][737]=a00;
  if (res[0]!=0) res[0][738]=a00;
  if (res[0]!=0) res[0][739]=a00;
  if (res[0]!=0) res[0][740]=a00;
  if (res[0]!=0) res[0][741]=a00;
  if (res[0]!=0) res[0][742]=a00;
  a13=(2.*a08);
  a26=(a26*a13);
  a26=(a26/a06);
  if (res[0]!=0) res[0][743]=a26;
  a30=(a30*a13);
  a30=(a30/a06);
  if (res[0]!=0) res[0][744]=a30;
  a01=(a01*a13);
  a01=(a01/a06);
  if (res[0]!=0) res[0][745]=a01;
  if (res[0]!=0) res[0][746]=a00;
  if (res[0]!=0) res[0][747]=a00;
  if (res[0]!=0) res[0][748]=a00;
  if (res[0]!=0) res[0][749]=a00;
  a28=(a28*a13);
  a01=(a31*a28);
  a06=arg[3]? arg[3][14] : 0;
  a04=(a04*a13);
  a06=(a06*a04);
  a06=(a06+a29);
  a29=(a40*a06);
  a01=(a01-a29);
  a29=arg[3]? arg[3][22] : 0;
  a29=(a29*a04);
  a25=(a25+a29);
  a45=(a45*a25);
  a01=(a01+a45);
  a01=(a01/a48);
  if (res[0]!=0) res[0][750]=a01;
  a40=(a40*a25);
  a01=(a46*a28);
  a40=(a40+a01);
  a51=(a51*a06);
  a40=(a40-a51);
  a40=(a40/a48);
  if (res[0]!=0) res[0][751]=a40;
  a31=(a31*a25);
  a46=(a46*a06);
  a31=(a31-a46);
  a42=(a42*a28);
  a31=(a31+a42);
  a31=(a31/a48);
  if (res[0]!=0) res[0][752]=a31;
  if (res[0]!=0) res[0][753]=a00;
  if (res[0]!=0) res[0][754]=a00;
  if (res[0]!=0) res[0][755]=a00;
  if (res[0]!=0) res[0][756]=a00;
  if (res[0]!=0) res[0][757]=a00;
  if (res[0]!=0) res[0][758]=a00;
  if (res[0]!=0) res[0][759]=a00;
  a28=(a28+a47);
  a09=(a09+a07);
  a09=sqrt(a09);
  a07=(a27/a09);
  a27=(a27*a08);
  a27=(a27/a09);
  a27=(a27/a09);
  a08=(a08/a09);
  a27=(a27*a08);
  a07=(a07-a27);
  a28=(a28+a07);
  a28=(a28/a44);
  a28=(-a28);
  if (res[0]!=0) res[0][760]=a28;
  if (res[0]!=0) res[0][761]=a00;
  if (res[0]!=0) res[0][762]=a00;
  if (res[0]!=0) res[0][763]=a00;
  if (res[0]!=0) res[0][764]=a00;
  if (res[0]!=0) res[0][765]=a00;
  if (res[0]!=0) res[0][766]=a00;
  if (res[0]!=0) res[0][767]=a00;
  a05=(a05/a32);
  a05=(-a05);
  if (res[0]!=0) res[0][768]=a05;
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
  a05=arg[3]? arg[3][40] : 0;
  a28=(a05/a44);
  if (res[0]!=0) res[0][790]=a28;
  if (res[0]!=0) res[0][791]=a00;
  if (res[0]!=0) res[0][792]=a00;
  if (res[0]!=0) res[0][793]=a00;
  if (res[0]!=0) res[0][794]=a00;
  if (res[0]!=0) res[0][795]=a00;
  if (res[0]!=0) res[0][796]=a00;
  if (res[0]!=0) res[0][797]=a00;
  a28=arg[3]? arg[3][37] : 0;
  a07=(a28/a32);
  a07=(-a07);
  if (res[0]!=0) res[0][798]=a07;
  if (res[0]!=0) res[0][799]=a00;
  if (res[0]!=0) res[0][800]=a00;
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
  if (res[0]!=0) res[0][826]=a00;
  if (res[0]!=0) res[0][827]=a00;
  a07=(a05/a44);
  if (res[0]!=0) res[0][828]=a07;
  if (res[0]!=0) res[0][829]=a00;
  if (res[0]!=0) res[0][830]=a00;
  if (res[0]!=0) res[0][831]=a00;
  if (res[0]!=0) res[0][832]=a00;
  if (res[0]!=0) res[0][833]=a00;
  if (res[0]!=0) res[0][834]=a00;
  if (res[0]!=0) res[0][835]=a00;
  a07=(a28/a32);
  a07=(-a07);
  if (res[0]!=0) res[0][836]=a07;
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
  if (res[0]!=0) res[0][858]=a00;
  if (res[0]!=0) res[0][859]=a00;
  if (res[0]!=0) res[0][860]=a00;
  if (res[0]!=0) res[0][861]=a00;
  if (res[0]!=0) res[0][862]=a00;
  if (res[0]!=0) res[0][863]=a00;
  if (res[0]!=0) res[0][864]=a00;
  if (res[0]!=0) res[0][865]=a00;
  a07=(a05/a44);
  if (res[0]!=0) res[0][866]=a07;
  if (res[0]!=0) res[0][867]=a00;
  if (res[0]!=0) res[0][868]=a00;
  if (res[0]!=0) res[0][869]=a00;
  if (res[0]!=0) res[0][870]=a00;
  if (res[0]!=0) res[0][871]=a00;
  if (res[0]!=0) res[0][872]=a00;
  if (res[0]!=0) res[0][873]=a00;
  a07=(a28/a32);
  a07=(-a07);
  if (res[0]!=0) res[0][874]=a07;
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
  if (res[0]!=0) res[0][890]=a00;
  if (res[0]!=0) res[0][891]=a00;
  if (res[0]!=0) res[0][892]=a00;
  if (res[0]!=0) res[0][893]=a00;
  if (res[0]!=0) res[0][894]=a00;
  if (res[0]!=0) res[0][895]=a00;
  if (res[0]!=0) res[0][896]=a00;
  if (res[0]!=0) res[0][897]=a00;
  if (res[0]!=0) res[0][898]=a00;
  if (res[0]!=0) res[0][899]=a00;
  if (res[0]!=0) res[0][900]=a00;
  if (res[0]!=0) res[0][901]=a00;
  if (res[0]!=0) res[0][902]=a00;
  if (res[0]!=0) res[0][903]=a00;
  a07=(a05/a44);
  if (res[0]!=0) res[0][904]=a07;
  if (res[0]!=0) res[0][905]=a00;
  if (res[0]!=0) res[0][906]=a00;
  if (res[0]!=0) res[0][907]=a00;
  if (res[0]!=0) res[0][908]=a00;
  if (res[0]!=0) res[0][909]=a00;
  if (res[0]!=0) res[0][910]=a00;
  if (res[0]!=0) res[0][911]=a00;
  a07=(a28/a32);
  a07=(-a07);
  if (res[0]!=0) res[0][912]=a07;
  if (res[0]!=0) res[0][913]=a00;
  if (res[0]!=0) res[0][914]=a00;
  if (res[0]!=0) res[0][915]=a00;
  if (res[0]!=0) res[0][916]=a00;
  if (res[0]!=0) res[0][917]=a00;
  if (res[0]!=0) res[0][918]=a00;
  if (res[0]!=0) res[0][919]=a00;
  if (res[0]!=0) res[0][920]=a00;
  if (res[0]!=0) res[0][921]=a00;
  if (res[0]!=0) res[0][922]=a00;
  if (res[0]!=0) res[0][923]=a00;
  if (res[0]!=0) res[0][924]=a00;
  if (res[0]!=0) res[0][925]=a00;
  if (res[0]!=0) res[0][926]=a00;
  if (res[0]!=0) res[0][927]=a00;
  if (res[0]!=0) res[0][928]=a00;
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
  a07=(a05/a44);
  if (res[0]!=0) res[0][942]=a07;
  if (res[0]!=0) res[0][943]=a00;
  if (res[0]!=0) res[0][944]=a00;
  if (res[0]!=0) res[0][945]=a00;
  if (res[0]!=0) res[0][946]=a00;
  if (res[0]!=0) res[0][947]=a00;
  if (res[0]!=0) res[0][948]=a00;
  if (res[0]!=0) res[0][949]=a00;
  a07=(a28/a32);
  a07=(-a07);
  if (res[0]!=0) res[0][950]=a07;
  if (res[0]!=0) res[0][951]=a00;
  if (res[0]!=0) res[0][952]=a00;
  if (res[0]!=0) res[0][953]=a00;
  if (res[0]!=0) res[0][954]=a00;
  if (res[0]!=0) res[0][955]=a00;
  if (res[0]!=0) res[0][956]=a00;
  if (res[0]!=0) res[0][957]=a00;
  if (res[0]!=0) res[0][958]=a00;
  if (res[0]!=0) res[0][959]=a00;
  if (res[0]!=0) res[0][960]=a00;
  if (res[0]!=0) res[0][961]=a00;
  if (res[0]!=0) res[0][962]=a00;
  if (res[0]!=0) res[0][963]=a00;
  if (res[0]!=0) res[0][964]=a00;
  if (res[0]!=0) res[0][965]=a00;
  if (res[0]!=0) res[0][966]=a00;
  if (res[0]!=0) res[0][967]=a00;
  if (res[0]!=0) res[0][968]=a00;
  if (res[0]!=0) res[0][969]=a00;
  if (res[0]!=0) res[0][970]=a00;
  if (res[0]!=0) res[0][971]=a00;
  if (res[0]!=0) res[0][972]=a00;
  if (res[0]!=0) res[0][973]=a00;
  if (res[0]!=0) res[0][974]=a00;
  if (res[0]!=0) res[0][975]=a00;
  if (res[0]!=0) res[0][976]=a00;
  if (res[0]!=0) res[0][977]=a00;
  if (res[0]!=0) res[0][978]=a00;
  if (res[0]!=0) res[0][979]=a00;
  a07=(a05/a44);
  if (res[0]!=0) res[0][980]=a07;
  if (res[0]!=0) res[0][981]=a00;
  if (res[0]!=0) res[0][982]=a00;
  if (res[0]!=0) res[0][983]=a00;
  if (res[0]!=0) res[0][984]=a00;
  if (res[0]!=0) res[0][985]=a00;
  if (res[0]!=0) res[0][986]=a00;
  if (res[0]!=0) res[0][987]=a00;
  a07=(a28/a32);
  a07=(-a07);
  if (res[0]!=0) res[0][988]=a07;
  if (res[0]!=0) res[0][989]=a00;
  if (res[0]!=0) res[0][990]=a00;
  if (res[0]!=0) res[0][991]=a00;
  if (res[0]!=0) res[0][992]=a00;
  if (res[0]!=0) res[0][993]=a00;
  if (res[0]!=0) res[0][994]=a00;
  if (res[0]!=0) res[0][995]=a00;
  if (res[0]!=0) res[0][996]=a00;
  if (res[0]!=0) res[0][997]=a00;
  if (res[0]!=0) res[0][998]=a00;
  if (res[0]!=0) res[0][999]=a00;
  if (res[0]!=0) res[0][1000]=a00;
  if (res[0]!=0) res[0][1001]=a00;
  if (res[0]!=0) res[0][1002]=a00;
  if (res[0]!=0) res[0][1003]=a00;
  if (res[0]!=0) res[0][1004]=a00;
  if (res[0]!=0) res[0][1005]=a00;
  if (res[0]!=0) res[0][1006]=a00;
  if (res[0]!=0) res[0][1007]=a00;
  if (res[0]!=0) res[0][1008]=a00;
  if (res[0]!=0) res[0][1009]=a00;
  if (res[0]!=0) res[0][1010]=a00;
  if (res[0]!=0) res[0][1011]=a00;
  if (res[0]!=0) res[0][1012]=a00;
  if (res[0]!=0) res[0][1013]=a00;
  if (res[0]!=0) res[0][1014]=a00;
  if (res[0]!=0) res[0][1015]=a00;
  if (res[0]!=0) res[0][1016]=a00;
  if (res[0]!=0) res[0][1017]=a00;
  a07=(a05/a44);
  if (res[0]!=0) res[0][1018]=a07;
  if (res[0]!=0) res[0][1019]=a00;
  if (res[0]!=0) res[0][1020]=a00;
  if (res[0]!=0) res[0][1021]=a00;
  if (res[0]!=0) res[0][1022]=a00;
  if (res[0]!=0) res[0][1023]=a00;
  if (res[0]!=0) res[0][1024]=a00;
  if (res[0]!=0) res[0][1025]=a00;
  a07=(a28/a32);
  a07=(-a07);
  if (res[0]!=0) res[0][1026]=a07;
  if (res[0]!=0) res[0][1027]=a00;
  if (res[0]!=0) res[0][1028]=a00;
  if (res[0]!=0) res[0][1029]=a00;
  if (res[0]!=0) res[0][1030]=a00;
  if (res[0]!=0) res[0][1031]=a00;
  if (res[0]!=0) res[0][1032]=a00;
  if (res[0]!=0) res[0][1033]=a00;
  if (res[0]!=0) res[0][1034]=a00;
  if (res[0]!=0) res[0][1035]=a00;
  if (res[0]!=0) res[0][1036]=a00;
  if (res[0]!=0) res[0][1037]=a00;
  if (res[0]!=0) res[0][1038]=a00;
  if (res[0]!=0) res[0][1039]=a00;
  if (res[0]!=0) res[0][1040]=a00;
  if (res[0]!=0) res[0][1041]=a00;
  if (res[0]!=0) res[0][1042]=a00;
  if (res[0]!=0) res[0][1043]=a00;
  if (res[0]!=0) res[0][1044]=a00;
  if (res[0]!=0) res[0][1045]=a00;
  if (res[0]!=0) res[0][1046]=a00;
  if (res[0]!=0) res[0][1047]=a00;
  if (res[0]!=0) res[0][1048]=a00;
  if (res[0]!=0) res[0][1049]=a00;
  if (res[0]!=0) res[0][1050]=a00;
  if (res[0]!=0) res[0][1051]=a00;
  if (res[0]!=0) res[0][1052]=a00;
  if (res[0]!=0) res[0][1053]=a00;
  if (res[0]!=0) res[0][1054]=a00;
  if (res[0]!=0) res[0][1055]=a00;
  a05=(a05/a44);
  if (res[0]!=0) res[0][1056]=a05;
  if (res[0]!=0) res[0][1057]=a00;
  if (res[0]!=0) res[0][1058]=a00;
  if (res[0]!=0) res[0][1059]=a00;
  if (res[0]!=0) res[0][1060]=a00;
  if (res[0]!=0) res[0][1061]=a00;
  if (res[0]!=0) res[0][1062]=a00;
  if (res[0]!=0) res[0][1063]=a00;
  a28=(a28/a32);
  a28=(-a28);
  if (res[0]!=0) res[0][1064]=a28;
  if (res[0]!=0) res[0][1065]=a00;
  if (res[0]!=0) res[0][1066]=a00;
  if (res[0]!=0) res[0][1067]=a00;
  if (res[0]!=0) res[0][1068]=a00;
  if (res[0]!=0) res[0][1069]=a00;
  if (res[0]!=0) res[0][1070]=a00;
  if (res[0]!=0) res[0][1071]=a00;
  if (res[0]!=0) res[0][1072]=a00;
  if (res[0]!=0) res[0][1073]=a00;
  if (res[0]!=0) res[0][1074]=a00;
  if (res[0]!=0) res[0][1075]=a00;
  if (res[0]!=0) res[0][1076]=a00;
  if (res[0]!=0) res[0][1077]=a00;
  if (res[0]!=0) res[0][1078]=a00;
  if (res[0]!=0) res[0][1079]=a00;
  if (res[0]!=0) res[0][1080]=a00;
  if (res[0]!=0) res[0][1081]=a00;
  if (res[0]!=0) res[0][1082]=a00;
  if (res[0]!=0) res[0][1083]=a00;
  if (res[0]!=0) res[0][1084]=a00;
  if (res[0]!=0) res[0][1085]=a00;
  if (res[0]!=0) res[0][1086]=a00;
  if (res[0]!=0) res[0][1087]=a00;
  if (res[0]!=0) res[0][1088]=a00;
  if (res[0]!=0) res[0][1089]=a00;
  if (res[0]!=0) res[0][1090]=a00;
  if (res[0]!=0) res[0][1091]=a00;
  if (res[0]!=0) res[0][1092]=a00;
  if (res[0]!=0) res[0][1093]=a00;
  a28=(1./a32);
  if (res[0]!=0) res[0][1094]=a28;
  if (res[0]!=0) res[0][1095]=a00;
  if (res[0]!=0) res[0][1096]=a00;
  if (res[0]!=0) res[0][1097]=a00;
  if (res[0]!=0) res[0][1098]=a00;
  if (res[0]!=0) res[0][1099]=a00;
  if (res[0]!=0) res[0][1100]=a00;
  if (res[0]!=0) res[0][1101]=a00;
  a28=arg[3]? arg[3][45] : 0;
  a05=(1./a28);
  a05=(-a05);
  if (res[0]!=0) res[0][1102]=a05;
  if (res[0]!=0) res[0][1103]=a00;
  if (res[0]!=0) res[0][1104]=a00;
  if (res[0]!=0) res[0][1105]=a00;
  if (res[0]!=0) res[0][1106]=a00;
  if (res[0]!=0) res[0][1107]=a00;
  if (res[0]!=0) res[0][1108]=a00;
  if (res[0]!=0) res[0][1109]=a00;
  if (res[0]!=0) res[0][1110]=a00;
  if (res[0]!=0) res[0][1111]=a00;
  if (res[0]!=0) res[0][1112]=a00;
  if (res[0]!=0) res[0][1113]=a00;
  if (res[0]!=0) res[0][1114]=a00;
  if (res[0]!=0) res[0][1115]=a00;
  if (res[0]!=0) res[0][1116]=a00;
  if (res[0]!=0) res[0][1117]=a00;
  if (res[0]!=0) res[0][1118]=a00;
  if (res[0]!=0) res[0][1119]=a00;
  if (res[0]!=0) res[0][1120]=a00;
  if (res[0]!=0) res[0][1121]=a00;
  if (res[0]!=0) res[0][1122]=a00;
  if (res[0]!=0) res[0][1123]=a00;
  if (res[0]!=0) res[0][1124]=a00;
  if (res[0]!=0) res[0][1125]=a00;
  if (res[0]!=0) res[0][1126]=a00;
  if (res[0]!=0) res[0][1127]=a00;
  if (res[0]!=0) res[0][1128]=a00;
  if (res[0]!=0) res[0][1129]=a00;
  if (res[0]!=0) res[0][1130]=a00;
  if (res[0]!=0) res[0][1131]=a00;
  a05=(1./a32);
  if (res[0]!=0) res[0][1132]=a05;
  if (res[0]!=0) res[0][1133]=a00;
  if (res[0]!=0) res[0][1134]=a00;
  if (res[0]!=0) res[0][1135]=a00;
  if (res[0]!=0) res[0][1136]=a00;
  if (res[0]!=0) res[0][1137]=a00;
  if (res[0]!=0) res[0][1138]=a00;
  if (res[0]!=0) res[0][1139]=a00;
  a05=(1./a28);
  a05=(-a05);
  if (res[0]!=0) res[0][1140]=a05;
  if (res[0]!=0) res[0][1141]=a00;
  if (res[0]!=0) res[0][1142]=a00;
  if (res[0]!=0) res[0][1143]=a00;
  if (res[0]!=0) res[0][1144]=a00;
  if (res[0]!=0) res[0][1145]=a00;
  if (res[0]!=0) res[0][1146]=a00;
  if (res[0]!=0) res[0][1147]=a00;
  if (res[0]!=0) res[0][1148]=a00;
  if (res[0]!=0) res[0][1149]=a00;
  if (res[0]!=0) res[0][1150]=a00;
  if (res[0]!=0) res[0][1151]=a00;
  if (res[0]!=0) res[0][1152]=a00;
  if (res[0]!=0) res[0][1153]=a00;
  if (res[0]!=0) res[0][1154]=a00;
  if (res[0]!=0) res[0][1155]=a00;
  if (res[0]!=0) res[0][1156]=a00;
  if (res[0]!=0) res[0][1157]=a00;
  if (res[0]!=0) res[0][1158]=a00;
  if (res[0]!=0) res[0][1159]=a00;
  if (res[0]!=0) res[0][1160]=a00;
  if (res[0]!=0) res[0][1161]=a00;
  if (res[0]!=0) res[0][1162]=a00;
  if (res[0]!=0) res[0][1163]=a00;
  if (res[0]!=0) res[0][1164]=a00;
  if (res[0]!=0) res[0][1165]=a00;
  if (res[0]!=0) res[0][1166]=a00;
  if (res[0]!=0) res[0][1167]=a00;
  if (res[0]!=0) res[0][1168]=a00;
  if (res[0]!=0) res[0][1169]=a00;
  a05=(1./a32);
  if (res[0]!=0) res[0][1170]=a05;
  if (res[0]!=0) res[0][1171]=a00;
  if (res[0]!=0) res[0][1172]=a00;
  if (res[0]!=0) res[0][1173]=a00;
  if (res[0]!=0) res[0][1174]=a00;
  if (res[0]!=0) res[0][1175]=a00;
  if (res[0]!=0) res[0][1176]=a00;
  if (res[0]!=0) res[0][1177]=a00;
  a05=(1./a28);
  a05=(-a05);
  if (res[0]!=0) res[0][1178]=a05;
  if (res[0]!=0) res[0][1179]=a00;
  if (res[0]!=0) res[0][1180]=a00;
  if (res[0]!=0) res[0][1181]=a00;
  if (res[0]!=0) res[0][1182]=a00;
  if (res[0]!=0) res[0][1183]=a00;
  if (res[0]!=0) res[0][1184]=a00;
  if (res[0]!=0) res[0][1185]=a00;
  if (res[0]!=0) res[0][1186]=a00;
  if (res[0]!=0) res[0][1187]=a00;
  if (res[0]!=0) res[0][1188]=a00;
  if (res[0]!=0) res[0][1189]=a00;
  if (res[0]!=0) res[0][1190]=a00;
  if (res[0]!=0) res[0][1191]=a00;
  if (res[0]!=0) res[0][1192]=a00;
  if (res[0]!=0) res[0][1193]=a00;
  if (res[0]!=0) res[0][1194]=a00;
  if (res[0]!=0) res[0][1195]=a00;
  if (res[0]!=0) res[0][1196]=a00;
  if (res[0]!=0) res[0][1197]=a00;
  if (res[0]!=0) res[0][1198]=a00;
  if (res[0]!=0) res[0][1199]=a00;
  if (res[0]!=0) res[0][1200]=a00;
  if (res[0]!=0) res[0][1201]=a00;
  if (res[0]!=0) res[0][1202]=a00;
  if (res[0]!=0) res[0][1203]=a00;
  if (res[0]!=0) res[0][1204]=a00;
  if (res[0]!=0) res[0][1205]=a00;
  if (res[0]!=0) res[0][1206]=a00;
  if (res[0]!=0) res[0][1207]=a00;
  a05=(1./a32);
  if (res[0]!=0) res[0][1208]=a05;
  if (res[0]!=0) res[0][1209]=a00;
  if (res[0]!=0) res[0][1210]=a00;
  if (res[0]!=0) res[0][1211]=a00;
  if (res[0]!=0) res[0][1212]=a00;
  if (res[0]!=0) res[0][1213]=a00;
  if (res[0]!=0) res[0][1214]=a00;
  if (res[0]!=0) res[0][1215]=a00;
  a05=(1./a28);
  a05=(-a05);
  if (res[0]!=0) res[0][1216]=a05;
  if (res[0]!=0) res[0][1217]=a00;
  if (res[0]!=0) res[0][1218]=a00;
  if (res[0]!=0) res[0][1219]=a00;
  if (res[0]!=0) res[0][1220]=a00;
  if (res[0]!=0) res[0][1221]=a00;
  if (res[0]!=0) res[0][1222]=a00;
  if (res[0]!=0) res[0][1223]=a00;
  if (res[0]!=0) res[0][1224]=a00;
  if (res[0]!=0) res[0][1225]=a00;
  if (res[0]!=0) res[0][1226]=a00;
  if (res[0]!=0) res[0][1227]=a00;
  if (res[0]!=0) res[0][1228]=a00;
  if (res[0]!=0) res[0][1229]=a00;
  if (res[0]!=0) res[0][1230]=a00;
  if (res[0]!=0) res[0][1231]=a00;
  if (res[0]!=0) res[0][1232]=a00;
  if (res[0]!=0) res[0][1233]=a00;
  if (res[0]!=0) res[0][1234]=a00;
  if (res[0]!=0) res[0][1235]=a00;
  if (res[0]!=0) res[0][1236]=a00;
  if (res[0]!=0) res[0][1237]=a00;
  if (res[0]!=0) res[0][1238]=a00;
  if (res[0]!=0) res[0][1239]=a00;
  if (res[0]!=0) res[0][1240]=a00;
  if (res[0]!=0) res[0][1241]=a00;
  if (res[0]!=0) res[0][1242]=a00;
  if (res[0]!=0) res[0][1243]=a00;
  if (res[0]!=0) res[0][1244]=a00;
  if (res[0]!=0) res[0][1245]=a00;
  a05=(1./a32);
  if (res[0]!=0) res[0][1246]=a05;
  if (res[0]!=0) res[0][1247]=a00;
  if (res[0]!=0) res[0][1248]=a00;
  if (res[0]!=0) res[0][1249]=a00;
  if (res[0]!=0) res[0][1250]=a00;
  if (res[0]!=0) res[0][1251]=a00;
  if (res[0]!=0) res[0][1252]=a00;
  if (res[0]!=0) res[0][1253]=a00;
  a05=(1./a28);
  a05=(-a05);
  if (res[0]!=0) res[0][1254]=a05;
  if (res[0]!=0) res[0][1255]=a00;
  if (res[0]!=0) res[0][1256]=a00;
  if (res[0]!=0) res[0][1257]=a00;
  if (res[0]!=0) res[0][1258]=a00;
  if (res[0]!=0) res[0][1259]=a00;
  if (res[0]!=0) res[0][1260]=a00;
  if (res[0]!=0) res[0][1261]=a00;
  if (res[0]!=0) res[0][1262]=a00;
  if (res[0]!=0) res[0][1263]=a00;
  if (res[0]!=0) res[0][1264]=a00;
  if (res[0]!=0) res[0][1265]=a00;
  if (res[0]!=0) res[0][1266]=a00;
  if (res[0]!=0) res[0][1267]=a00;
  if (res[0]!=0) res[0][1268]=a00;
  if (res[0]!=0) res[0][1269]=a00;
  if (res[0]!=0) res[0][1270]=a00;
  if (res[0]!=0) res[0][1271]=a00;
  if (res[0]!=0) res[0][1272]=a00;
  if (res[0]!=0) res[0][1273]=a00;
  if (res[0]!=0) res[0][1274]=a00;
  if (res[0]!=0) res[0][1275]=a00;
  if (res[0]!=0) res[0][1276]=a00;
  if (res[0]!=0) res[0][1277]=a00;
  if (res[0]!=0) res[0][1278]=a00;
  if (res[0]!=0) res[0][1279]=a00;
  if (res[0]!=0) res[0][1280]=a00;
  if (res[0]!=0) res[0][1281]=a00;
  if (res[0]!=0) res[0][1282]=a00;
  if (res[0]!=0) res[0][1283]=a00;
  a05=(1./a32);
  if (res[0]!=0) res[0][1284]=a05;
  if (res[0]!=0) res[0][1285]=a00;
  if (res[0]!=0) res[0][1286]=a00;
  if (res[0]!=0) res[0][1287]=a00;
  if (res[0]!=0) res[0][1288]=a00;
  if (res[0]!=0) res[0][1289]=a00;
  if (res[0]!=0) res[0][1290]=a00;
  if (res[0]!=0) res[0][1291]=a00;
  a05=(1./a28);
  a05=(-a05);
  if (res[0]!=0) res[0][1292]=a05;
  if (res[0]!=0) res[0][1293]=a00;
  if (res[0]!=0) res[0][1294]=a00;
  if (res[0]!=0) res[0][1295]=a00;
  if (res[0]!=0) res[0][1296]=a00;
  if (res[0]!=0) res[0][1297]=a00;
  if (res[0]!=0) res[0][1298]=a00;
  if (res[0]!=0) res[0][1299]=a00;
  if (res[0]!=0) res[0][1300]=a00;
  if (res[0]!=0) res[0][1301]=a00;
  if (res[0]!=0) res[0][1302]=a00;
  if (res[0]!=0) res[0][1303]=a00;
  if (res[0]!=0) res[0][1304]=a00;
  if (res[0]!=0) res[0][1305]=a00;
  if (res[0]!=0) res[0][1306]=a00;
  if (res[0]!=0) res[0][1307]=a00;
  if (res[0]!=0) res[0][1308]=a00;
  if (res[0]!=0) res[0][1309]=a00;
  if (res[0]!=0) res[0][1310]=a00;
  if (res[0]!=0) res[0][1311]=a00;
  if (res[0]!=0) res[0][1312]=a00;
  if (res[0]!=0) res[0][1313]=a00;
  if (res[0]!=0) res[0][1314]=a00;
  if (res[0]!=0) res[0][1315]=a00;
  if (res[0]!=0) res[0][1316]=a00;
  if (res[0]!=0) res[0][1317]=a00;
  if (res[0]!=0) res[0][1318]=a00;
  if (res[0]!=0) res[0][1319]=a00;
  if (res[0]!=0) res[0][1320]=a00;
  if (res[0]!=0) res[0][1321]=a00;
  a05=(1./a32);
  if (res[0]!=0) res[0][1322]=a05;
  if (res[0]!=0) res[0][1323]=a00;
  if (res[0]!=0) res[0][1324]=a00;
  if (res[0]!=0) res[0][1325]=a00;
  if (res[0]!=0) res[0][1326]=a00;
  if (res[0]!=0) res[0][1327]=a00;
  if (res[0]!=0) res[0][1328]=a00;
  if (res[0]!=0) res[0][1329]=a00;
  a05=(1./a28);
  a05=(-a05);
  if (res[0]!=0) res[0][1330]=a05;
  if (res[0]!=0) res[0][1331]=a00;
  if (res[0]!=0) res[0][1332]=a00;
  if (res[0]!=0) res[0][1333]=a00;
  if (res[0]!=0) res[0][1334]=a00;
  if (res[0]!=0) res[0][1335]=a00;
  if (res[0]!=0) res[0][1336]=a00;
  if (res[0]!=0) res[0][1337]=a00;
  if (res[0]!=0) res[0][1338]=a00;
  if (res[0]!=0) res[0][1339]=a00;
  if (res[0]!=0) res[0][1340]=a00;
  if (res[0]!=0) res[0][1341]=a00;
  if (res[0]!=0) res[0][1342]=a00;
  if (res[0]!=0) res[0][1343]=a00;
  if (res[0]!=0) res[0][1344]=a00;
  if (res[0]!=0) res[0][1345]=a00;
  if (res[0]!=0) res[0][1346]=a00;
  if (res[0]!=0) res[0][1347]=a00;
  if (res[0]!=0) res[0][1348]=a00;
  if (res[0]!=0) res[0][1349]=a00;
  if (res[0]!=0) res[0][1350]=a00;
  if (res[0]!=0) res[0][1351]=a00;
  if (res[0]!=0) res[0][1352]=a00;
  if (res[0]!=0) res[0][1353]=a00;
  if (res[0]!=0) res[0][1354]=a00;
  if (res[0]!=0) res[0][1355]=a00;
  if (res[0]!=0) res[0][1356]=a00;
  if (res[0]!=0) res[0][1357]=a00;
  if (res[0]!=0) res[0][1358]=a00;
  if (res[0]!=0) res[0][1359]=a00;
  a32=(1./a32);
  if (res[0]!=0) res[0][1360]=a32;
  if (res[0]!=0) res[0][1361]=a00;
  if (res[0]!=0) res[0][1362]=a00;
  if (res[0]!=0) res[0][1363]=a00;
  if (res[0]!=0) res[0][1364]=a00;
  if (res[0]!=0) res[0][1365]=a00;
  if (res[0]!=0) res[0][1366]=a00;
  if (res[0]!=0) res[0][1367]=a00;
  a28=(1./a28);
  a28=(-a28);
  if (res[0]!=0) res[0][1368]=a28;
  return 0;
}

int octo_coax_x8_paper_kernel_jac_x(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_jac_x_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_dx, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_dx;
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_jac_x_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_jac_x_release(int mem) {
}

void octo_coax_x8_paper_kernel_jac_x_incref(void) {
}

void octo_coax_x8_paper_kernel_jac_x_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_jac_x_n_in(void) { return 4;}

casadi_int octo_coax_x8_paper_kernel_jac_x_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_jac_x_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_jac_x_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_jac_x_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_dx";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_jac_x_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_jac_x_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_jac_x_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_jac_x_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_jac_u:(x[37],u[8],d[3],p[47])->(df_du[37x8]) */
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
  if (res[0]!=0) res[0][25]=a0;
  if (res[0]!=0) res[0][26]=a0;
  if (res[0]!=0) res[0][27]=a0;
  if (res[0]!=0) res[0][28]=a0;
  a1=arg[3]? arg[3][44] : 0;
  a2=arg[3]? arg[3][45] : 0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][29]=a3;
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
  a3=(a1/a2);
  if (res[0]!=0) res[0][67]=a3;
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
  if (res[0]!=0) res[0][99]=a0;
  if (res[0]!=0) res[0][100]=a0;
  if (res[0]!=0) res[0][101]=a0;
  if (res[0]!=0) res[0][102]=a0;
  if (res[0]!=0) res[0][103]=a0;
  if (res[0]!=0) res[0][104]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][105]=a3;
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
  if (res[0]!=0) res[0][121]=a0;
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
  a3=(a1/a2);
  if (res[0]!=0) res[0][143]=a3;
  if (res[0]!=0) res[0][144]=a0;
  if (res[0]!=0) res[0][145]=a0;
  if (res[0]!=0) res[0][146]=a0;
  if (res[0]!=0) res[0][147]=a0;
  if (res[0]!=0) res[0][148]=a0;
  if (res[0]!=0) res[0][149]=a0;
  if (res[0]!=0) res[0][150]=a0;
  if (res[0]!=0) res[0][151]=a0;
  if (res[0]!=0) res[0][152]=a0;
  if (res[0]!=0) res[0][153]=a0;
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
  a3=(a1/a2);
  if (res[0]!=0) res[0][181]=a3;
  if (res[0]!=0) res[0][182]=a0;
  if (res[0]!=0) res[0][183]=a0;
  if (res[0]!=0) res[0][184]=a0;
  if (res[0]!=0) res[0][185]=a0;
  if (res[0]!=0) res[0][186]=a0;
  if (res[0]!=0) res[0][187]=a0;
  if (res[0]!=0) res[0][188]=a0;
  if (res[0]!=0) res[0][189]=a0;
  if (res[0]!=0) res[0][190]=a0;
  if (res[0]!=0) res[0][191]=a0;
  if (res[0]!=0) res[0][192]=a0;
  if (res[0]!=0) res[0][193]=a0;
  if (res[0]!=0) res[0][194]=a0;
  if (res[0]!=0) res[0][195]=a0;
  if (res[0]!=0) res[0][196]=a0;
  if (res[0]!=0) res[0][197]=a0;
  if (res[0]!=0) res[0][198]=a0;
  if (res[0]!=0) res[0][199]=a0;
  if (res[0]!=0) res[0][200]=a0;
  if (res[0]!=0) res[0][201]=a0;
  if (res[0]!=0) res[0][202]=a0;
  if (res[0]!=0) res[0][203]=a0;
  if (res[0]!=0) res[0][204]=a0;
  if (res[0]!=0) res[0][205]=a0;
  if (res[0]!=0) res[0][206]=a0;
  if (res[0]!=0) res[0][207]=a0;
  if (res[0]!=0) res[0][208]=a0;
  if (res[0]!=0) res[0][209]=a0;
  if (res[0]!=0) res[0][210]=a0;
  if (res[0]!=0) res[0][211]=a0;
  if (res[0]!=0) res[0][212]=a0;
  if (res[0]!=0) res[0][213]=a0;
  if (res[0]!=0) res[0][214]=a0;
  if (res[0]!=0) res[0][215]=a0;
  if (res[0]!=0) res[0][216]=a0;
  if (res[0]!=0) res[0][217]=a0;
  if (res[0]!=0) res[0][218]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][219]=a3;
  if (res[0]!=0) res[0][220]=a0;
  if (res[0]!=0) res[0][221]=a0;
  if (res[0]!=0) res[0][222]=a0;
  if (res[0]!=0) res[0][223]=a0;
  if (res[0]!=0) res[0][224]=a0;
  if (res[0]!=0) res[0][225]=a0;
  if (res[0]!=0) res[0][226]=a0;
  if (res[0]!=0) res[0][227]=a0;
  if (res[0]!=0) res[0][228]=a0;
  if (res[0]!=0) res[0][229]=a0;
  if (res[0]!=0) res[0][230]=a0;
  if (res[0]!=0) res[0][231]=a0;
  if (res[0]!=0) res[0][232]=a0;
  if (res[0]!=0) res[0][233]=a0;
  if (res[0]!=0) res[0][234]=a0;
  if (res[0]!=0) res[0][235]=a0;
  if (res[0]!=0) res[0][236]=a0;
  if (res[0]!=0) res[0][237]=a0;
  if (res[0]!=0) res[0][238]=a0;
  if (res[0]!=0) res[0][239]=a0;
  if (res[0]!=0) res[0][240]=a0;
  if (res[0]!=0) res[0][241]=a0;
  if (res[0]!=0) res[0][242]=a0;
  if (res[0]!=0) res[0][243]=a0;
  if (res[0]!=0) res[0][244]=a0;
  if (res[0]!=0) res[0][245]=a0;
  if (res[0]!=0) res[0][246]=a0;
  if (res[0]!=0) res[0][247]=a0;
  if (res[0]!=0) res[0][248]=a0;
  if (res[0]!=0) res[0][249]=a0;
  if (res[0]!=0) res[0][250]=a0;
  if (res[0]!=0) res[0][251]=a0;
  if (res[0]!=0) res[0][252]=a0;
  if (res[0]!=0) res[0][253]=a0;
  if (res[0]!=0) res[0][254]=a0;
  if (res[0]!=0) res[0][255]=a0;
  if (res[0]!=0) res[0][256]=a0;
  a3=(a1/a2);
  if (res[0]!=0) res[0][257]=a3;
  if (res[0]!=0) res[0][258]=a0;
  if (res[0]!=0) res[0][259]=a0;
  if (res[0]!=0) res[0][260]=a0;
  if (res[0]!=0) res[0][261]=a0;
  if (res[0]!=0) res[0][262]=a0;
  if (res[0]!=0) res[0][263]=a0;
  if (res[0]!=0) res[0][264]=a0;
  if (res[0]!=0) res[0][265]=a0;
  if (res[0]!=0) res[0][266]=a0;
  if (res[0]!=0) res[0][267]=a0;
  if (res[0]!=0) res[0][268]=a0;
  if (res[0]!=0) res[0][269]=a0;
  if (res[0]!=0) res[0][270]=a0;
  if (res[0]!=0) res[0][271]=a0;
  if (res[0]!=0) res[0][272]=a0;
  if (res[0]!=0) res[0][273]=a0;
  if (res[0]!=0) res[0][274]=a0;
  if (res[0]!=0) res[0][275]=a0;
  if (res[0]!=0) res[0][276]=a0;
  if (res[0]!=0) res[0][277]=a0;
  if (res[0]!=0) res[0][278]=a0;
  if (res[0]!=0) res[0][279]=a0;
  if (res[0]!=0) res[0][280]=a0;
  if (res[0]!=0) res[0][281]=a0;
  if (res[0]!=0) res[0][282]=a0;
  if (res[0]!=0) res[0][283]=a0;
  if (res[0]!=0) res[0][284]=a0;
  if (res[0]!=0) res[0][285]=a0;
  if (res[0]!=0) res[0][286]=a0;
  if (res[0]!=0) res[0][287]=a0;
  if (res[0]!=0) res[0][288]=a0;
  if (res[0]!=0) res[0][289]=a0;
  if (res[0]!=0) res[0][290]=a0;
  if (res[0]!=0) res[0][291]=a0;
  if (res[0]!=0) res[0][292]=a0;
  if (res[0]!=0) res[0][293]=a0;
  if (res[0]!=0) res[0][294]=a0;
  a1=(a1/a2);
  if (res[0]!=0) res[0][295]=a1;
  return 0;
}

int octo_coax_x8_paper_kernel_jac_u(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_jac_u_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, casadi_real* df_du, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = u;
  arg[2] = d;
  arg[3] = p;
  res[0] = df_du;
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_jac_u_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_jac_u_release(int mem) {
}

void octo_coax_x8_paper_kernel_jac_u_incref(void) {
}

void octo_coax_x8_paper_kernel_jac_u_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_jac_u_n_in(void) { return 4;}

casadi_int octo_coax_x8_paper_kernel_jac_u_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_jac_u_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_jac_u_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "d";
    case 3: return "p";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_jac_u_name_out(casadi_int i) {
  switch (i) {
    case 0: return "df_du";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_jac_u_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_jac_u_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_jac_u_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_jac_u_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_dynamics_jvp:(x[37],u[8],d[3],p[47],dx[37],du[8],dd[3])->(dxdot[37]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73;
  a00=arg[4]? arg[4][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[3]? arg[3][34] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=(2.*a01);
  a03=arg[0]? arg[0][8] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][7] : 0;
  a06=(2.*a05);
  a07=arg[0]? arg[0][9] : 0;
  a08=(a06*a07);
  a04=(a04+a08);
  a04=(a00*a04);
  a08=arg[0]? arg[0][13] : 0;
  a09=(2.*a08);
  a10=arg[4]? arg[4][13] : 0;
  a09=(a09*a10);
  a11=(a04*a09);
  a12=casadi_sq(a08);
  a13=arg[4]? arg[4][6] : 0;
  a14=(2.*a13);
  a15=(a03*a14);
  a16=arg[4]? arg[4][8] : 0;
  a17=(a02*a16);
  a15=(a15+a17);
  a17=arg[4]? arg[4][7] : 0;
  a18=(2.*a17);
  a18=(a07*a18);
  a19=arg[4]? arg[4][9] : 0;
  a06=(a06*a19);
  a18=(a18+a06);
  a15=(a15+a18);
  a15=(a00*a15);
  a18=(a12*a15);
  a11=(a11+a18);
  a18=arg[0]? arg[0][20] : 0;
  a06=(2.*a18);
  a20=arg[4]? arg[4][20] : 0;
  a06=(a06*a20);
  a21=(a04*a06);
  a22=casadi_sq(a18);
  a23=(a22*a15);
  a21=(a21+a23);
  a11=(a11+a21);
  a21=arg[0]? arg[0][14] : 0;
  a23=casadi_sq(a21);
  a24=(a23*a15);
  a25=(2.*a21);
  a26=arg[4]? arg[4][14] : 0;
  a25=(a25*a26);
  a27=(a04*a25);
  a24=(a24+a27);
  a11=(a11+a24);
  a24=arg[0]? arg[0][15] : 0;
  a27=casadi_sq(a24);
  a28=(a27*a15);
  a29=(2.*a24);
  a30=arg[4]? arg[4][15] : 0;
  a29=(a29*a30);
  a31=(a04*a29);
  a28=(a28+a31);
  a11=(a11+a28);
  a28=arg[0]? arg[0][16] : 0;
  a31=casadi_sq(a28);
  a32=(a31*a15);
  a33=(2.*a28);
  a34=arg[4]? arg[4][16] : 0;
  a33=(a33*a34);
  a35=(a04*a33);
  a32=(a32+a35);
  a11=(a11+a32);
  a32=arg[0]? arg[0][17] : 0;
  a35=casadi_sq(a32);
  a36=(a35*a15);
  a37=(2.*a32);
  a38=arg[4]? arg[4][17] : 0;
  a37=(a37*a38);
  a39=(a04*a37);
  a36=(a36+a39);
  a11=(a11+a36);
  a36=arg[0]? arg[0][18] : 0;
  a39=casadi_sq(a36);
  a40=(a39*a15);
  a41=(2.*a36);
  a42=arg[4]? arg[4][18] : 0;
  a41=(a41*a42);
  a43=(a04*a41);
  a40=(a40+a43);
  a11=(a11+a40);
  a40=arg[0]? arg[0][19] : 0;
  a43=casadi_sq(a40);
  a15=(a43*a15);
  a44=(2.*a40);
  a45=arg[4]? arg[4][19] : 0;
  a44=(a44*a45);
  a04=(a04*a44);
  a15=(a15+a04);
  a11=(a11+a15);
  a15=arg[3]? arg[3][0] : 0;
  a11=(a11/a15);
  if (res[0]!=0) res[0][3]=a11;
  a11=(2.*a03);
  a04=(a11*a07);
  a46=(a02*a05);
  a04=(a04-a46);
  a04=(a00*a04);
  a46=(a04*a09);
  a47=(2.*a16);
  a47=(a07*a47);
  a11=(a11*a19);
  a47=(a47+a11);
  a14=(a05*a14);
  a02=(a02*a17);
  a14=(a14+a02);
  a47=(a47-a14);
  a47=(a00*a47);
  a14=(a12*a47);
  a46=(a46+a14);
  a14=(a04*a06);
  a02=(a22*a47);
  a14=(a14+a02);
  a46=(a46+a14);
  a14=(a23*a47);
  a02=(a04*a25);
  a14=(a14+a02);
  a46=(a46+a14);
  a14=(a27*a47);
  a02=(a04*a29);
  a14=(a14+a02);
  a46=(a46+a14);
  a14=(a31*a47);
  a02=(a04*a33);
  a14=(a14+a02);
  a46=(a46+a14);
  a14=(a35*a47);
  a02=(a04*a37);
  a14=(a14+a02);
  a46=(a46+a14);
  a14=(a39*a47);
  a02=(a04*a41);
  a14=(a14+a02);
  a46=(a46+a14);
  a47=(a43*a47);
  a04=(a04*a44);
  a47=(a47+a04);
  a46=(a46+a47);
  a46=(a46/a15);
  if (res[0]!=0) res[0][4]=a46;
  a46=1.;
  a47=-2.;
  a04=casadi_sq(a05);
  a04=(a47*a04);
  a46=(a46+a04);
  a04=casadi_sq(a03);
  a04=(a47*a04);
  a46=(a46+a04);
  a46=(a00*a46);
  a04=(a46*a09);
  a14=(2.*a05);
  a14=(a14*a17);
  a14=(a47*a14);
  a02=(2.*a03);
  a02=(a02*a16);
  a47=(a47*a02);
  a14=(a14+a47);
  a14=(a00*a14);
  a47=(a12*a14);
  a04=(a04+a47);
  a47=(a46*a06);
  a02=(a22*a14);
  a47=(a47+a02);
  a04=(a04+a47);
  a47=(a23*a14);
  a02=(a46*a25);
  a47=(a47+a02);
  a04=(a04+a47);
  a47=(a27*a14);
  a02=(a46*a29);
  a47=(a47+a02);
  a04=(a04+a47);
  a47=(a31*a14);
  a02=(a46*a33);
  a47=(a47+a02);
  a04=(a04+a47);
  a47=(a35*a14);
  a02=(a46*a37);
  a47=(a47+a02);
  a04=(a04+a47);
  a47=(a39*a14);
  a02=(a46*a41);
  a47=(a47+a02);
  a04=(a04+a47);
  a14=(a43*a14);
  a46=(a46*a44);
  a14=(a14+a46);
  a04=(a04+a14);
  a04=(a04/a15);
  if (res[0]!=0) res[0][5]=a04;
  a04=5.0000000000000000e-01;
  a15=arg[4]? arg[4][10] : 0;
  a14=(a04*a15);
  a46=(a05*a14);
  a47=arg[0]? arg[0][10] : 0;
  a02=(a04*a47);
  a11=(a02*a17);
  a46=(a46+a11);
  a11=arg[0]? arg[0][11] : 0;
  a48=(a04*a16);
  a49=(a11*a48);
  a50=(a04*a03);
  a51=arg[4]? arg[4][11] : 0;
  a52=(a50*a51);
  a49=(a49+a52);
  a46=(a46+a49);
  a49=arg[0]? arg[0][12] : 0;
  a52=(a04*a19);
  a53=(a49*a52);
  a54=(a04*a07);
  a55=arg[4]? arg[4][12] : 0;
  a56=(a54*a55);
  a53=(a53+a56);
  a46=(a46+a53);
  a46=(-a46);
  if (res[0]!=0) res[0][6]=a46;
  a46=(a01*a14);
  a53=(a02*a13);
  a46=(a46+a53);
  a48=(a49*a48);
  a50=(a50*a55);
  a48=(a48+a50);
  a46=(a46+a48);
  a52=(a11*a52);
  a54=(a54*a51);
  a52=(a52+a54);
  a46=(a46-a52);
  if (res[0]!=0) res[0][7]=a46;
  a07=(a07*a14);
  a19=(a02*a19);
  a07=(a07+a19);
  a13=(a04*a13);
  a19=(a11*a13);
  a01=(a04*a01);
  a46=(a01*a51);
  a19=(a19+a46);
  a07=(a07+a19);
  a17=(a04*a17);
  a19=(a49*a17);
  a04=(a04*a05);
  a05=(a04*a55);
  a19=(a19+a05);
  a07=(a07-a19);
  if (res[0]!=0) res[0][8]=a07;
  a13=(a49*a13);
  a01=(a01*a55);
  a13=(a13+a01);
  a17=(a11*a17);
  a04=(a04*a51);
  a17=(a17+a04);
  a13=(a13+a17);
  a03=(a03*a14);
  a02=(a02*a16);
  a03=(a03+a02);
  a13=(a13-a03);
  if (res[0]!=0) res[0][9]=a13;
  a13=arg[3]? arg[3][4] : 0;
  a03=arg[3]? arg[3][6] : 0;
  a02=(a13*a03);
  a16=arg[3]? arg[3][5] : 0;
  a14=arg[3]? arg[3][2] : 0;
  a17=(a16*a14);
  a02=(a02-a17);
  a17=arg[3]? arg[3][35] : 0;
  a04=(a17*a09);
  a01=(a17*a33);
  a07=(a04+a01);
  a19=(a17*a37);
  a07=(a07+a19);
  a05=(a17*a06);
  a07=(a07+a05);
  a46=(a17*a25);
  a07=(a07-a46);
  a52=(a17*a29);
  a07=(a07-a52);
  a54=(a17*a41);
  a07=(a07-a54);
  a17=(a17*a44);
  a07=(a07-a17);
  a48=arg[3]? arg[3][1] : 0;
  a50=(a48*a15);
  a53=(a13*a51);
  a50=(a50+a53);
  a53=(a16*a55);
  a50=(a50+a53);
  a53=(a11*a50);
  a56=(a48*a47);
  a57=(a13*a11);
  a56=(a56+a57);
  a57=(a16*a49);
  a56=(a56+a57);
  a57=(a56*a51);
  a53=(a53+a57);
  a07=(a07+a53);
  a53=(a13*a15);
  a57=(a14*a51);
  a53=(a53+a57);
  a57=(a03*a55);
  a53=(a53+a57);
  a57=(a47*a53);
  a58=(a13*a47);
  a59=(a14*a11);
  a58=(a58+a59);
  a59=(a03*a49);
  a58=(a58+a59);
  a59=(a58*a15);
  a57=(a57+a59);
  a07=(a07-a57);
  a57=(a02*a07);
  a59=(a16*a03);
  a60=arg[3]? arg[3][3] : 0;
  a61=(a13*a60);
  a59=(a59-a61);
  a61=(a16*a15);
  a62=(a03*a51);
  a61=(a61+a62);
  a62=(a60*a55);
  a61=(a61+a62);
  a62=(a47*a61);
  a63=(a16*a47);
  a64=(a03*a11);
  a63=(a63+a64);
  a64=(a60*a49);
  a63=(a63+a64);
  a64=(a63*a15);
  a62=(a62+a64);
  a64=arg[3]? arg[3][7] : 0;
  a65=(a00*a09);
  a64=(a64*a65);
  a62=(a62-a64);
  a64=arg[3]? arg[3][8] : 0;
  a66=(a00*a25);
  a64=(a64*a66);
  a62=(a62-a64);
  a64=arg[3]? arg[3][9] : 0;
  a67=(a00*a29);
  a64=(a64*a67);
  a62=(a62-a64);
  a64=arg[3]? arg[3][10] : 0;
  a68=(a00*a33);
  a64=(a64*a68);
  a62=(a62-a64);
  a64=arg[3]? arg[3][11] : 0;
  a69=(a00*a37);
  a64=(a64*a69);
  a62=(a62-a64);
  a64=arg[3]? arg[3][12] : 0;
  a70=(a00*a41);
  a64=(a64*a70);
  a62=(a62-a64);
  a64=arg[3]? arg[3][13] : 0;
  a71=(a00*a44);
  a64=(a64*a71);
  a62=(a62-a64);
  a64=arg[3]? arg[3][14] : 0;
  a00=(a00*a06);
  a64=(a64*a00);
  a62=(a62-a64);
  a50=(a49*a50);
  a56=(a56*a55);
  a50=(a50+a56);
  a62=(a62-a50);
  a50=arg[3]? arg[3][36] : 0;
  a56=(a50*a15);
  a64=(a08*a56);
  a72=(a50*a47);
  a73=(a72*a10);
  a64=(a64+a73);
  a62=(a62-a64);
  a64=(a28*a56);
  a73=(a72*a34);
  a64=(a64+a73);
  a62=(a62-a64);
  a64=(a32*a56);
  a73=(a72*a38);
  a64=(a64+a73);
  a62=(a62-a64);
  a56=(a18*a56);
  a72=(a72*a20);
  a56=(a56+a72);
  a62=(a62-a56);
  a56=(a50*a26);
  a56=(a47*a56);
  a72=(a50*a21);
  a72=(a72*a15);
  a56=(a56+a72);
  a62=(a62+a56);
  a56=(a50*a30);
  a56=(a47*a56);
  a72=(a50*a24);
  a72=(a72*a15);
  a56=(a56+a72);
  a62=(a62+a56);
  a56=(a50*a42);
  a56=(a47*a56);
  a72=(a50*a36);
  a72=(a72*a15);
  a56=(a56+a72);
  a62=(a62+a56);
  a56=(a50*a45);
  a47=(a47*a56);
  a56=(a50*a40);
  a56=(a56*a15);
  a47=(a47+a56);
  a62=(a62+a47);
  a47=(a59*a62);
  a57=(a57+a47);
  a47=(a14*a60);
  a56=casadi_sq(a03);
  a47=(a47-a56);
  a49=(a49*a53);
  a58=(a58*a55);
  a49=(a49+a58);
  a58=(a50*a51);
  a55=(a08*a58);
  a53=(a50*a11);
  a15=(a53*a10);
  a55=(a55+a15);
  a49=(a49+a55);
  a55=(a28*a58);
  a15=(a53*a34);
  a55=(a55+a15);
  a49=(a49+a55);
  a55=(a32*a58);
  a15=(a53*a38);
  a55=(a55+a15);
  a49=(a49+a55);
  a55=(a18*a58);
  a15=(a53*a20);
  a55=(a55+a15);
  a49=(a49+a55);
  a55=arg[3]? arg[3][15] : 0;
  a55=(a55*a65);
  a49=(a49+a55);
  a55=arg[3]? arg[3][16] : 0;
  a55=(a55*a66);
  a49=(a49+a55);
  a55=arg[3]? arg[3][17] : 0;
  a55=(a55*a67);
  a49=(a49+a55);
  a55=arg[3]? arg[3][18] : 0;
  a55=(a55*a68);
  a49=(a49+a55);
  a55=arg[3]? arg[3][19] : 0;
  a55=(a55*a69);
  a49=(a49+a55);
  a55=arg[3]? arg[3][20] : 0;
  a55=(a55*a70);
  a49=(a49+a55);
  a55=arg[3]? arg[3][21] : 0;
  a55=(a55*a71);
  a49=(a49+a55);
  a55=arg[3]? arg[3][22] : 0;
  a55=(a55*a00);
  a49=(a49+a55);
  a11=(a11*a61);
  a63=(a63*a51);
  a11=(a11+a63);
  a49=(a49-a11);
  a11=(a21*a58);
  a63=(a53*a26);
  a11=(a11+a63);
  a49=(a49-a11);
  a11=(a24*a58);
  a63=(a53*a30);
  a11=(a11+a63);
  a49=(a49-a11);
  a11=(a36*a58);
  a63=(a53*a42);
  a11=(a11+a63);
  a49=(a49-a11);
  a58=(a40*a58);
  a53=(a53*a45);
  a58=(a58+a53);
  a49=(a49-a58);
  a47=(a47*a49);
  a57=(a57+a47);
  a47=(a48*a14);
  a47=(a47*a60);
  a56=(a56*a48);
  a58=casadi_sq(a16);
  a53=(a58*a14);
  a56=(a56+a53);
  a53=casadi_sq(a13);
  a11=(a53*a60);
  a56=(a56+a11);
  a47=(a47-a56);
  a56=(2.*a13);
  a56=(a56*a16);
  a56=(a56*a03);
  a47=(a47+a56);
  a57=(a57/a47);
  if (res[0]!=0) res[0][10]=a57;
  a59=(a59*a49);
  a13=(a13*a16);
  a03=(a48*a03);
  a13=(a13-a03);
  a03=(a13*a07);
  a59=(a59+a03);
  a60=(a48*a60);
  a60=(a60-a58);
  a60=(a60*a62);
  a59=(a59+a60);
  a59=(a59/a47);
  if (res[0]!=0) res[0][11]=a59;
  a02=(a02*a49);
  a13=(a13*a62);
  a02=(a02+a13);
  a48=(a48*a14);
  a48=(a48-a53);
  a48=(a48*a07);
  a02=(a02+a48);
  a02=(a02/a47);
  if (res[0]!=0) res[0][12]=a02;
  a02=arg[3]? arg[3][40] : 0;
  a47=arg[4]? arg[4][21] : 0;
  a48=(a02*a47);
  a48=(a48-a04);
  a04=arg[3]? arg[3][41] : 0;
  a07=(a04*a10);
  a48=(a48-a07);
  a07=arg[3]? arg[3][42] : 0;
  a53=(a07*a10);
  a14=arg[3]? arg[3][43] : 0;
  a14=casadi_sq(a14);
  a12=(a12+a14);
  a12=sqrt(a12);
  a53=(a53/a12);
  a08=(a07*a08);
  a08=(a08/a12);
  a08=(a08/a12);
  a12=(2.*a12);
  a09=(a09/a12);
  a08=(a08*a09);
  a53=(a53-a08);
  a48=(a48-a53);
  a48=(a48/a50);
  if (res[0]!=0) res[0][13]=a48;
  a48=arg[4]? arg[4][22] : 0;
  a53=(a02*a48);
  a53=(a53-a46);
  a46=(a04*a26);
  a53=(a53-a46);
  a46=(a07*a26);
  a23=(a23+a14);
  a23=sqrt(a23);
  a46=(a46/a23);
  a21=(a07*a21);
  a21=(a21/a23);
  a21=(a21/a23);
  a23=(2.*a23);
  a25=(a25/a23);
  a21=(a21*a25);
  a46=(a46-a21);
  a53=(a53-a46);
  a53=(a53/a50);
  if (res[0]!=0) res[0][14]=a53;
  a53=arg[4]? arg[4][23] : 0;
  a46=(a02*a53);
  a46=(a46-a52);
  a52=(a04*a30);
  a46=(a46-a52);
  a52=(a07*a30);
  a27=(a27+a14);
  a27=sqrt(a27);
  a52=(a52/a27);
  a24=(a07*a24);
  a24=(a24/a27);
  a24=(a24/a27);
  a27=(2.*a27);
  a29=(a29/a27);
  a24=(a24*a29);
  a52=(a52-a24);
  a46=(a46-a52);
  a46=(a46/a50);
  if (res[0]!=0) res[0][15]=a46;
  a46=arg[4]? arg[4][24] : 0;
  a52=(a02*a46);
  a52=(a52-a01);
  a01=(a04*a34);
  a52=(a52-a01);
  a01=(a07*a34);
  a31=(a14+a31);
  a31=sqrt(a31);
  a01=(a01/a31);
  a28=(a07*a28);
  a28=(a28/a31);
  a28=(a28/a31);
  a31=(2.*a31);
  a33=(a33/a31);
  a28=(a28*a33);
  a01=(a01-a28);
  a52=(a52-a01);
  a52=(a52/a50);
  if (res[0]!=0) res[0][16]=a52;
  a52=arg[4]? arg[4][25] : 0;
  a01=(a02*a52);
  a01=(a01-a19);
  a19=(a04*a38);
  a01=(a01-a19);
  a19=(a07*a38);
  a35=(a14+a35);
  a35=sqrt(a35);
  a19=(a19/a35);
  a32=(a07*a32);
  a32=(a32/a35);
  a32=(a32/a35);
  a35=(2.*a35);
  a37=(a37/a35);
  a32=(a32*a37);
  a19=(a19-a32);
  a01=(a01-a19);
  a01=(a01/a50);
  if (res[0]!=0) res[0][17]=a01;
  a01=arg[4]? arg[4][26] : 0;
  a19=(a02*a01);
  a19=(a19-a54);
  a54=(a04*a42);
  a19=(a19-a54);
  a54=(a07*a42);
  a39=(a14+a39);
  a39=sqrt(a39);
  a54=(a54/a39);
  a36=(a07*a36);
  a36=(a36/a39);
  a36=(a36/a39);
  a39=(2.*a39);
  a41=(a41/a39);
  a36=(a36*a41);
  a54=(a54-a36);
  a19=(a19-a54);
  a19=(a19/a50);
  if (res[0]!=0) res[0][18]=a19;
  a19=arg[4]? arg[4][27] : 0;
  a54=(a02*a19);
  a54=(a54-a17);
  a17=(a04*a45);
  a54=(a54-a17);
  a17=(a07*a45);
  a43=(a14+a43);
  a43=sqrt(a43);
  a17=(a17/a43);
  a40=(a07*a40);
  a40=(a40/a43);
  a40=(a40/a43);
  a43=(2.*a43);
  a44=(a44/a43);
  a40=(a40*a44);
  a17=(a17-a40);
  a54=(a54-a17);
  a54=(a54/a50);
  if (res[0]!=0) res[0][19]=a54;
  a54=arg[4]? arg[4][28] : 0;
  a02=(a02*a54);
  a02=(a02-a05);
  a04=(a04*a20);
  a02=(a02-a04);
  a04=(a07*a20);
  a22=(a22+a14);
  a22=sqrt(a22);
  a04=(a04/a22);
  a07=(a07*a18);
  a07=(a07/a22);
  a07=(a07/a22);
  a22=(2.*a22);
  a06=(a06/a22);
  a07=(a07*a06);
  a04=(a04-a07);
  a02=(a02-a04);
  a02=(a02/a50);
  if (res[0]!=0) res[0][20]=a02;
  a02=arg[4]? arg[4][29] : 0;
  a50=arg[3]? arg[3][37] : 0;
  a47=(a50*a47);
  a47=(a02-a47);
  a04=arg[3]? arg[3][39] : 0;
  a10=(a04*a10);
  a47=(a47-a10);
  a10=arg[3]? arg[3][38] : 0;
  a47=(a47/a10);
  if (res[0]!=0) res[0][21]=a47;
  a47=arg[4]? arg[4][30] : 0;
  a48=(a50*a48);
  a48=(a47-a48);
  a26=(a04*a26);
  a48=(a48-a26);
  a48=(a48/a10);
  if (res[0]!=0) res[0][22]=a48;
  a48=arg[4]? arg[4][31] : 0;
  a53=(a50*a53);
  a53=(a48-a53);
  a30=(a04*a30);
  a53=(a53-a30);
  a53=(a53/a10);
  if (res[0]!=0) res[0][23]=a53;
  a53=arg[4]? arg[4][32] : 0;
  a46=(a50*a46);
  a46=(a53-a46);
  a34=(a04*a34);
  a46=(a46-a34);
  a46=(a46/a10);
  if (res[0]!=0) res[0][24]=a46;
  a46=arg[4]? arg[4][33] : 0;
  a52=(a50*a52);
  a52=(a46-a52);
  a38=(a04*a38);
  a52=(a52-a38);
  a52=(a52/a10);
  if (res[0]!=0) res[0][25]=a52;
  a52=arg[4]? arg[4][34] : 0;
  a01=(a50*a01);
  a01=(a52-a01);
  a42=(a04*a42);
  a01=(a01-a42);
  a01=(a01/a10);
  if (res[0]!=0) res[0][26]=a01;
  a01=arg[4]? arg[4][35] : 0;
  a19=(a50*a19);
  a19=(a01-a19);
  a45=(a04*a45);
  a19=(a19-a45);
  a19=(a19/a10);
  if (res[0]!=0) res[0][27]=a19;
  a19=arg[4]? arg[4][36] : 0;
  a50=(a50*a54);
  a50=(a19-a50);
  a04=(a04*a20);
  a50=(a50-a04);
  a50=(a50/a10);
  if (res[0]!=0) res[0][28]=a50;
  a50=arg[3]? arg[3][44] : 0;
  a10=arg[5]? arg[5][0] : 0;
  a10=(a50*a10);
  a10=(a10-a02);
  a02=arg[3]? arg[3][45] : 0;
  a10=(a10/a02);
  if (res[0]!=0) res[0][29]=a10;
  a10=arg[5]? arg[5][1] : 0;
  a10=(a50*a10);
  a10=(a10-a47);
  a10=(a10/a02);
  if (res[0]!=0) res[0][30]=a10;
  a10=arg[5]? arg[5][2] : 0;
  a10=(a50*a10);
  a10=(a10-a48);
  a10=(a10/a02);
  if (res[0]!=0) res[0][31]=a10;
  a10=arg[5]? arg[5][3] : 0;
  a10=(a50*a10);
  a10=(a10-a53);
  a10=(a10/a02);
  if (res[0]!=0) res[0][32]=a10;
  a10=arg[5]? arg[5][4] : 0;
  a10=(a50*a10);
  a10=(a10-a46);
  a10=(a10/a02);
  if (res[0]!=0) res[0][33]=a10;
  a10=arg[5]? arg[5][5] : 0;
  a10=(a50*a10);
  a10=(a10-a52);
  a10=(a10/a02);
  if (res[0]!=0) res[0][34]=a10;
  a10=arg[5]? arg[5][6] : 0;
  a10=(a50*a10);
  a10=(a10-a01);
  a10=(a10/a02);
  if (res[0]!=0) res[0][35]=a10;
  a10=arg[5]? arg[5][7] : 0;
  a50=(a50*a10);
  a50=(a50-a19);
  a50=(a50/a02);
  if (res[0]!=0) res[0][36]=a50;
  return 0;
}

int octo_coax_x8_paper_kernel_dynamics_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_dynamics_jvp_unrolled(const casadi_real* x, const casadi_real* u, const casadi_real* d, const casadi_real* p, const casadi_real* dx, const casadi_real* du, const casadi_real* dd, casadi_real* dxdot, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int octo_coax_x8_paper_kernel_dynamics_jvp_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_dynamics_jvp_release(int mem) {
}

void octo_coax_x8_paper_kernel_dynamics_jvp_incref(void) {
}

void octo_coax_x8_paper_kernel_dynamics_jvp_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_dynamics_jvp_n_in(void) { return 7;}

casadi_int octo_coax_x8_paper_kernel_dynamics_jvp_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_dynamics_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_dynamics_jvp_name_in(casadi_int i) {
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

const char* octo_coax_x8_paper_kernel_dynamics_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dxdot";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_dynamics_jvp_sparsity_in(casadi_int i) {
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

const casadi_int* octo_coax_x8_paper_kernel_dynamics_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_dynamics_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_dynamics_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_attitude:(x[37])->(euler[3]) */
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

int octo_coax_x8_paper_kernel_attitude(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_attitude_unrolled(const casadi_real* x, casadi_real* euler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = euler;
  return casadi_f5(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_attitude_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_attitude_release(int mem) {
}

void octo_coax_x8_paper_kernel_attitude_incref(void) {
}

void octo_coax_x8_paper_kernel_attitude_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_attitude_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_kernel_attitude_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_attitude_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_attitude_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_attitude_name_out(casadi_int i) {
  switch (i) {
    case 0: return "euler";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_attitude_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_attitude_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_attitude_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_attitude_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_attitude_jvp:(x[37],dx[37])->(deuler[3]) */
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

int octo_coax_x8_paper_kernel_attitude_jvp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_attitude_jvp_unrolled(const casadi_real* x, const casadi_real* dx, casadi_real* deuler, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = dx;
  res[0] = deuler;
  return casadi_f6(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_attitude_jvp_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_attitude_jvp_release(int mem) {
}

void octo_coax_x8_paper_kernel_attitude_jvp_incref(void) {
}

void octo_coax_x8_paper_kernel_attitude_jvp_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_attitude_jvp_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_kernel_attitude_jvp_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_attitude_jvp_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_attitude_jvp_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "dx";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_attitude_jvp_name_out(casadi_int i) {
  switch (i) {
    case 0: return "deuler";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_attitude_jvp_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_attitude_jvp_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_attitude_jvp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_attitude_jvp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_ground:(x[37])->(x_ground[37]) */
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

int octo_coax_x8_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f7(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_ground_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_ground_release(int mem) {
}

void octo_coax_x8_paper_kernel_ground_incref(void) {
}

void octo_coax_x8_paper_kernel_ground_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_ground_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_kernel_ground_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_mixer:(p[47])->(A[4x8],B[4x8]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[0]? arg[0][34] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][15] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[0]? arg[0][7] : 0;
  a03=(a00*a02);
  a03=(-a03);
  if (res[0]!=0) res[0][2]=a03;
  a03=arg[0]? arg[0][35] : 0;
  if (res[0]!=0) res[0][3]=a03;
  if (res[0]!=0) res[0][4]=a00;
  a04=arg[0]? arg[0][16] : 0;
  a05=(a00*a04);
  if (res[0]!=0) res[0][5]=a05;
  a05=arg[0]? arg[0][8] : 0;
  a06=(a00*a05);
  a06=(-a06);
  if (res[0]!=0) res[0][6]=a06;
  a06=(-a03);
  if (res[0]!=0) res[0][7]=a06;
  if (res[0]!=0) res[0][8]=a00;
  a07=arg[0]? arg[0][17] : 0;
  a08=(a00*a07);
  if (res[0]!=0) res[0][9]=a08;
  a08=arg[0]? arg[0][9] : 0;
  a09=(a00*a08);
  a09=(-a09);
  if (res[0]!=0) res[0][10]=a09;
  if (res[0]!=0) res[0][11]=a06;
  if (res[0]!=0) res[0][12]=a00;
  a09=arg[0]? arg[0][18] : 0;
  a10=(a00*a09);
  if (res[0]!=0) res[0][13]=a10;
  a10=arg[0]? arg[0][10] : 0;
  a11=(a00*a10);
  a11=(-a11);
  if (res[0]!=0) res[0][14]=a11;
  if (res[0]!=0) res[0][15]=a03;
  if (res[0]!=0) res[0][16]=a00;
  a11=arg[0]? arg[0][19] : 0;
  a12=(a00*a11);
  if (res[0]!=0) res[0][17]=a12;
  a12=arg[0]? arg[0][11] : 0;
  a13=(a00*a12);
  a13=(-a13);
  if (res[0]!=0) res[0][18]=a13;
  if (res[0]!=0) res[0][19]=a03;
  if (res[0]!=0) res[0][20]=a00;
  a13=arg[0]? arg[0][20] : 0;
  a14=(a00*a13);
  if (res[0]!=0) res[0][21]=a14;
  a14=arg[0]? arg[0][12] : 0;
  a15=(a00*a14);
  a15=(-a15);
  if (res[0]!=0) res[0][22]=a15;
  if (res[0]!=0) res[0][23]=a06;
  if (res[0]!=0) res[0][24]=a00;
  a15=arg[0]? arg[0][21] : 0;
  a16=(a00*a15);
  if (res[0]!=0) res[0][25]=a16;
  a16=arg[0]? arg[0][13] : 0;
  a17=(a00*a16);
  a17=(-a17);
  if (res[0]!=0) res[0][26]=a17;
  if (res[0]!=0) res[0][27]=a06;
  if (res[0]!=0) res[0][28]=a00;
  a06=arg[0]? arg[0][22] : 0;
  a17=(a00*a06);
  if (res[0]!=0) res[0][29]=a17;
  a17=arg[0]? arg[0][14] : 0;
  a18=(a00*a17);
  a18=(-a18);
  if (res[0]!=0) res[0][30]=a18;
  if (res[0]!=0) res[0][31]=a03;
  a18=1.;
  if (res[1]!=0) res[1][0]=a18;
  if (res[1]!=0) res[1][1]=a01;
  a02=(-a02);
  if (res[1]!=0) res[1][2]=a02;
  a03=(a03/a00);
  if (res[1]!=0) res[1][3]=a03;
  if (res[1]!=0) res[1][4]=a18;
  if (res[1]!=0) res[1][5]=a04;
  a05=(-a05);
  if (res[1]!=0) res[1][6]=a05;
  a05=(-a03);
  if (res[1]!=0) res[1][7]=a05;
  if (res[1]!=0) res[1][8]=a18;
  if (res[1]!=0) res[1][9]=a07;
  a08=(-a08);
  if (res[1]!=0) res[1][10]=a08;
  if (res[1]!=0) res[1][11]=a05;
  if (res[1]!=0) res[1][12]=a18;
  if (res[1]!=0) res[1][13]=a09;
  a10=(-a10);
  if (res[1]!=0) res[1][14]=a10;
  if (res[1]!=0) res[1][15]=a03;
  if (res[1]!=0) res[1][16]=a18;
  if (res[1]!=0) res[1][17]=a11;
  a12=(-a12);
  if (res[1]!=0) res[1][18]=a12;
  if (res[1]!=0) res[1][19]=a03;
  if (res[1]!=0) res[1][20]=a18;
  if (res[1]!=0) res[1][21]=a13;
  a14=(-a14);
  if (res[1]!=0) res[1][22]=a14;
  if (res[1]!=0) res[1][23]=a05;
  if (res[1]!=0) res[1][24]=a18;
  if (res[1]!=0) res[1][25]=a15;
  a16=(-a16);
  if (res[1]!=0) res[1][26]=a16;
  if (res[1]!=0) res[1][27]=a05;
  if (res[1]!=0) res[1][28]=a18;
  if (res[1]!=0) res[1][29]=a06;
  a17=(-a17);
  if (res[1]!=0) res[1][30]=a17;
  if (res[1]!=0) res[1][31]=a03;
  return 0;
}

int octo_coax_x8_paper_kernel_mixer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_mixer_unrolled(const casadi_real* p, casadi_real* A, casadi_real* B, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = p;
  res[0] = A;
  res[1] = B;
  return casadi_f8(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_mixer_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_mixer_release(int mem) {
}

void octo_coax_x8_paper_kernel_mixer_incref(void) {
}

void octo_coax_x8_paper_kernel_mixer_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_mixer_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_kernel_mixer_n_out(void) { return 2;}

casadi_real octo_coax_x8_paper_kernel_mixer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_mixer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_mixer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "B";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_mixer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_mixer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s7;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_mixer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_mixer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_allocation:(wrench[4],p[47])->(F[8]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=8.;
  a01=64.;
  a02=arg[1]? arg[1][15] : 0;
  a03=arg[1]? arg[1][16] : 0;
  a04=(a02+a03);
  a05=arg[1]? arg[1][17] : 0;
  a04=(a04+a05);
  a06=arg[1]? arg[1][18] : 0;
  a04=(a04+a06);
  a07=arg[1]? arg[1][19] : 0;
  a04=(a04+a07);
  a08=arg[1]? arg[1][20] : 0;
  a04=(a04+a08);
  a09=arg[1]? arg[1][21] : 0;
  a04=(a04+a09);
  a10=arg[1]? arg[1][22] : 0;
  a04=(a04+a10);
  a11=casadi_sq(a04);
  a01=(a01+a11);
  a11=arg[1]? arg[1][7] : 0;
  a12=arg[1]? arg[1][8] : 0;
  a13=(a11+a12);
  a14=arg[1]? arg[1][9] : 0;
  a13=(a13+a14);
  a15=arg[1]? arg[1][10] : 0;
  a13=(a13+a15);
  a16=arg[1]? arg[1][11] : 0;
  a13=(a13+a16);
  a17=arg[1]? arg[1][12] : 0;
  a13=(a13+a17);
  a18=arg[1]? arg[1][13] : 0;
  a13=(a13+a18);
  a19=arg[1]? arg[1][14] : 0;
  a13=(a13+a19);
  a20=casadi_sq(a13);
  a01=(a01+a20);
  a01=sqrt(a01);
  a00=(a00/a01);
  a20=arg[0]? arg[0][0] : 0;
  a21=(a00*a20);
  a04=(a04/a01);
  a22=arg[0]? arg[0][1] : 0;
  a23=(a04*a22);
  a21=(a21+a23);
  a13=(a13/a01);
  a23=arg[0]? arg[0][2] : 0;
  a24=(a13*a23);
  a21=(a21-a24);
  a24=arg[1]? arg[1][35] : 0;
  a25=arg[1]? arg[1][34] : 0;
  a24=(a24/a25);
  a25=(a02*a24);
  a26=(a03*a24);
  a25=(a25-a26);
  a26=(a05*a24);
  a25=(a25-a26);
  a26=(a06*a24);
  a25=(a25+a26);
  a26=(a07*a24);
  a25=(a25+a26);
  a26=(a08*a24);
  a25=(a25-a26);
  a26=(a09*a24);
  a25=(a25-a26);
  a26=(a10*a24);
  a25=(a25+a26);
  a26=(a25*a04);
  a27=(a12*a24);
  a28=(a11*a24);
  a27=(a27-a28);
  a28=(a14*a24);
  a27=(a27+a28);
  a28=(a15*a24);
  a27=(a27-a28);
  a28=(a16*a24);
  a27=(a27-a28);
  a28=(a17*a24);
  a27=(a27+a28);
  a28=(a18*a24);
  a27=(a27+a28);
  a28=(a19*a24);
  a27=(a27-a28);
  a28=(a27*a13);
  a26=(a26-a28);
  a28=(a26*a04);
  a25=(a25-a28);
  a28=casadi_sq(a02);
  a29=casadi_sq(a03);
  a28=(a28+a29);
  a29=casadi_sq(a05);
  a28=(a28+a29);
  a29=casadi_sq(a06);
  a28=(a28+a29);
  a29=casadi_sq(a07);
  a28=(a28+a29);
  a29=casadi_sq(a08);
  a28=(a28+a29);
  a29=casadi_sq(a09);
  a28=(a28+a29);
  a29=casadi_sq(a10);
  a28=(a28+a29);
  a29=(a02+a03);
  a29=(a29+a05);
  a29=(a29+a06);
  a29=(a29+a07);
  a29=(a29+a08);
  a29=(a29+a09);
  a29=(a29+a10);
  a30=(a29*a00);
  a31=(a28*a04);
  a30=(a30+a31);
  a31=(a11*a02);
  a32=(a12*a03);
  a31=(a31+a32);
  a32=(a14*a05);
  a31=(a31+a32);
  a32=(a15*a06);
  a31=(a31+a32);
  a32=(a16*a07);
  a31=(a31+a32);
  a32=(a17*a08);
  a31=(a31+a32);
  a32=(a18*a09);
  a31=(a31+a32);
  a32=(a19*a10);
  a31=(a31+a32);
  a32=(a31*a13);
  a30=(a30+a32);
  a32=(a30*a04);
  a28=(a28-a32);
  a32=(a30*a00);
  a29=(a29-a32);
  a32=casadi_sq(a29);
  a33=casadi_sq(a28);
  a32=(a32+a33);
  a33=(a30*a13);
  a33=(a33-a31);
  a31=casadi_sq(a33);
  a32=(a32+a31);
  a31=(a24*a02);
  a34=(a24*a03);
  a31=(a31-a34);
  a34=(a24*a05);
  a31=(a31-a34);
  a34=(a24*a06);
  a31=(a31+a34);
  a34=(a24*a07);
  a31=(a31+a34);
  a34=(a24*a08);
  a31=(a31-a34);
  a34=(a24*a09);
  a31=(a31-a34);
  a34=(a24*a10);
  a31=(a31+a34);
  a34=casadi_sq(a31);
  a32=(a32+a34);
  a32=sqrt(a32);
  a28=(a28/a32);
  a34=(a25*a28);
  a35=(a26*a00);
  a29=(a29/a32);
  a36=(a35*a29);
  a34=(a34-a36);
  a36=(a26*a13);
  a27=(a27+a36);
  a33=(a33/a32);
  a36=(a27*a33);
  a34=(a34+a36);
  a36=3.;
  a37=casadi_sq(a24);
  a36=(a36*a37);
  a37=casadi_sq(a24);
  a36=(a36+a37);
  a37=casadi_sq(a24);
  a36=(a36+a37);
  a37=casadi_sq(a24);
  a36=(a36+a37);
  a37=casadi_sq(a24);
  a36=(a36+a37);
  a37=casadi_sq(a24);
  a36=(a36+a37);
  a31=(a31/a32);
  a37=(a36*a31);
  a34=(a34+a37);
  a37=(a34*a28);
  a25=(a25-a37);
  a37=(a11+a12);
  a37=(a37+a14);
  a37=(a37+a15);
  a37=(a37+a16);
  a37=(a37+a17);
  a37=(a37+a18);
  a37=(a37+a19);
  a38=(a37*a00);
  a39=(a02*a11);
  a40=(a03*a12);
  a39=(a39+a40);
  a40=(a05*a14);
  a39=(a39+a40);
  a40=(a06*a15);
  a39=(a39+a40);
  a40=(a07*a16);
  a39=(a39+a40);
  a40=(a08*a17);
  a39=(a39+a40);
  a40=(a09*a18);
  a39=(a39+a40);
  a40=(a10*a19);
  a39=(a39+a40);
  a40=(a39*a04);
  a38=(a38+a40);
  a40=casadi_sq(a11);
  a41=casadi_sq(a12);
  a40=(a40+a41);
  a41=casadi_sq(a14);
  a40=(a40+a41);
  a41=casadi_sq(a15);
  a40=(a40+a41);
  a41=casadi_sq(a16);
  a40=(a40+a41);
  a41=casadi_sq(a17);
  a40=(a40+a41);
  a41=casadi_sq(a18);
  a40=(a40+a41);
  a41=casadi_sq(a19);
  a40=(a40+a41);
  a41=(a40*a13);
  a38=(a38+a41);
  a04=(a38*a04);
  a04=(a04-a39);
  a00=(a38*a00);
  a00=(a00-a37);
  a37=(a00*a29);
  a39=(a04*a28);
  a37=(a37+a39);
  a13=(a38*a13);
  a40=(a40-a13);
  a13=(a40*a33);
  a37=(a37+a13);
  a13=(a24*a12);
  a39=(a24*a11);
  a13=(a13-a39);
  a39=(a24*a14);
  a13=(a13+a39);
  a39=(a24*a15);
  a13=(a13-a39);
  a39=(a24*a16);
  a13=(a13-a39);
  a39=(a24*a17);
  a13=(a13+a39);
  a39=(a24*a18);
  a13=(a13+a39);
  a39=(a24*a19);
  a13=(a13-a39);
  a39=(a13*a31);
  a37=(a37+a39);
  a39=(a37*a28);
  a04=(a04-a39);
  a39=(a37*a29);
  a00=(a00-a39);
  a39=casadi_sq(a00);
  a41=casadi_sq(a04);
  a39=(a39+a41);
  a41=(a37*a33);
  a40=(a40-a41);
  a41=casadi_sq(a40);
  a39=(a39+a41);
  a41=(a37*a31);
  a13=(a13-a41);
  a41=casadi_sq(a13);
  a39=(a39+a41);
  a39=sqrt(a39);
  a04=(a04/a39);
  a41=(a25*a04);
  a42=(a34*a29);
  a35=(a35+a42);
  a00=(a00/a39);
  a42=(a35*a00);
  a41=(a41-a42);
  a42=(a34*a33);
  a27=(a27-a42);
  a40=(a40/a39);
  a42=(a27*a40);
  a41=(a41+a42);
  a42=(a34*a31);
  a36=(a36-a42);
  a13=(a13/a39);
  a42=(a36*a13);
  a41=(a41+a42);
  a42=(a41*a04);
  a25=(a25-a42);
  a42=(a41*a00);
  a35=(a35+a42);
  a42=casadi_sq(a35);
  a43=casadi_sq(a25);
  a42=(a42+a43);
  a43=(a41*a40);
  a27=(a27-a43);
  a43=casadi_sq(a27);
  a42=(a42+a43);
  a43=(a41*a13);
  a36=(a36-a43);
  a43=casadi_sq(a36);
  a42=(a42+a43);
  a42=sqrt(a42);
  a25=(a25/a42);
  a25=(a25*a22);
  a35=(a35/a42);
  a35=(a35*a20);
  a25=(a25-a35);
  a27=(a27/a42);
  a27=(a27*a23);
  a25=(a25+a27);
  a36=(a36/a42);
  a27=arg[0]? arg[0][3] : 0;
  a36=(a36*a27);
  a25=(a25+a36);
  a25=(a25/a42);
  a26=(a26*a25);
  a21=(a21-a26);
  a00=(a00*a20);
  a04=(a04*a22);
  a00=(a00+a04);
  a40=(a40*a23);
  a00=(a00+a40);
  a13=(a13*a27);
  a00=(a00+a13);
  a41=(a41*a25);
  a00=(a00-a41);
  a00=(a00/a39);
  a38=(a38*a00);
  a21=(a21+a38);
  a29=(a29*a20);
  a28=(a28*a22);
  a29=(a29+a28);
  a33=(a33*a23);
  a29=(a29+a33);
  a31=(a31*a27);
  a29=(a29+a31);
  a34=(a34*a25);
  a29=(a29-a34);
  a37=(a37*a00);
  a29=(a29-a37);
  a29=(a29/a32);
  a30=(a30*a29);
  a21=(a21-a30);
  a21=(a21/a01);
  a02=(a02*a29);
  a02=(a21+a02);
  a11=(a11*a00);
  a02=(a02-a11);
  a11=(a24*a25);
  a02=(a02+a11);
  if (res[0]!=0) res[0][0]=a02;
  a03=(a03*a29);
  a03=(a21+a03);
  a12=(a12*a00);
  a03=(a03-a12);
  a12=(a24*a25);
  a03=(a03-a12);
  if (res[0]!=0) res[0][1]=a03;
  a05=(a05*a29);
  a05=(a21+a05);
  a14=(a14*a00);
  a05=(a05-a14);
  a14=(a24*a25);
  a05=(a05-a14);
  if (res[0]!=0) res[0][2]=a05;
  a06=(a06*a29);
  a06=(a21+a06);
  a15=(a15*a00);
  a06=(a06-a15);
  a15=(a24*a25);
  a06=(a06+a15);
  if (res[0]!=0) res[0][3]=a06;
  a07=(a07*a29);
  a07=(a21+a07);
  a16=(a16*a00);
  a07=(a07-a16);
  a16=(a24*a25);
  a07=(a07+a16);
  if (res[0]!=0) res[0][4]=a07;
  a08=(a08*a29);
  a08=(a21+a08);
  a17=(a17*a00);
  a08=(a08-a17);
  a17=(a24*a25);
  a08=(a08-a17);
  if (res[0]!=0) res[0][5]=a08;
  a09=(a09*a29);
  a09=(a21+a09);
  a18=(a18*a00);
  a09=(a09-a18);
  a18=(a24*a25);
  a09=(a09-a18);
  if (res[0]!=0) res[0][6]=a09;
  a10=(a10*a29);
  a21=(a21+a10);
  a19=(a19*a00);
  a21=(a21-a19);
  a24=(a24*a25);
  a21=(a21+a24);
  if (res[0]!=0) res[0][7]=a21;
  return 0;
}

int octo_coax_x8_paper_kernel_allocation(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_allocation_unrolled(const casadi_real* wrench, const casadi_real* p, casadi_real* F, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = wrench;
  arg[1] = p;
  res[0] = F;
  return casadi_f9(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_allocation_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_allocation_release(int mem) {
}

void octo_coax_x8_paper_kernel_allocation_incref(void) {
}

void octo_coax_x8_paper_kernel_allocation_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_allocation_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_kernel_allocation_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_allocation_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_allocation_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrench";
    case 1: return "p";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_allocation_name_out(casadi_int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_allocation_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_allocation_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_allocation_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_allocation_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_hover_trim:(z,p[47])->(x[37],u[8]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40;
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
  a00=arg[1]? arg[1][34] : 0;
  a01=3.;
  a02=casadi_sq(a00);
  a02=(a01*a02);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a00);
  a02=(a02+a03);
  a03=casadi_sq(a02);
  a04=arg[1]? arg[1][15] : 0;
  a04=(a00*a04);
  a05=(a04*a00);
  a06=arg[1]? arg[1][16] : 0;
  a06=(a00*a06);
  a07=(a06*a00);
  a05=(a05+a07);
  a07=arg[1]? arg[1][17] : 0;
  a07=(a00*a07);
  a08=(a07*a00);
  a05=(a05+a08);
  a08=arg[1]? arg[1][18] : 0;
  a08=(a00*a08);
  a09=(a08*a00);
  a05=(a05+a09);
  a09=arg[1]? arg[1][19] : 0;
  a09=(a00*a09);
  a10=(a09*a00);
  a05=(a05+a10);
  a10=arg[1]? arg[1][20] : 0;
  a10=(a00*a10);
  a11=(a10*a00);
  a05=(a05+a11);
  a11=arg[1]? arg[1][21] : 0;
  a11=(a00*a11);
  a12=(a11*a00);
  a05=(a05+a12);
  a12=arg[1]? arg[1][22] : 0;
  a12=(a00*a12);
  a13=(a12*a00);
  a05=(a05+a13);
  a13=casadi_sq(a05);
  a03=(a03+a13);
  a13=arg[1]? arg[1][7] : 0;
  a13=(a00*a13);
  a14=(a13*a00);
  a15=arg[1]? arg[1][8] : 0;
  a15=(a00*a15);
  a16=(a15*a00);
  a14=(a14+a16);
  a16=arg[1]? arg[1][9] : 0;
  a16=(a00*a16);
  a17=(a16*a00);
  a14=(a14+a17);
  a17=arg[1]? arg[1][10] : 0;
  a17=(a00*a17);
  a18=(a17*a00);
  a14=(a14+a18);
  a18=arg[1]? arg[1][11] : 0;
  a18=(a00*a18);
  a19=(a18*a00);
  a14=(a14+a19);
  a19=arg[1]? arg[1][12] : 0;
  a19=(a00*a19);
  a20=(a19*a00);
  a14=(a14+a20);
  a20=arg[1]? arg[1][13] : 0;
  a20=(a00*a20);
  a21=(a20*a00);
  a14=(a14+a21);
  a21=arg[1]? arg[1][14] : 0;
  a21=(a00*a21);
  a22=(a21*a00);
  a14=(a14+a22);
  a22=casadi_sq(a14);
  a03=(a03+a22);
  a03=sqrt(a03);
  a02=(a02/a03);
  a22=arg[1]? arg[1][46] : 0;
  a23=arg[1]? arg[1][0] : 0;
  a22=(a22*a23);
  a23=(a02*a22);
  a24=arg[1]? arg[1][35] : 0;
  a25=(a04*a24);
  a26=(a06*a24);
  a25=(a25-a26);
  a26=(a07*a24);
  a25=(a25-a26);
  a26=(a08*a24);
  a25=(a25+a26);
  a26=(a09*a24);
  a25=(a25+a26);
  a26=(a10*a24);
  a25=(a25-a26);
  a26=(a11*a24);
  a25=(a25-a26);
  a26=(a12*a24);
  a25=(a25+a26);
  a05=(a05/a03);
  a26=(a25*a05);
  a27=(a15*a24);
  a28=(a13*a24);
  a27=(a27-a28);
  a28=(a16*a24);
  a27=(a27+a28);
  a28=(a17*a24);
  a27=(a27-a28);
  a28=(a18*a24);
  a27=(a27-a28);
  a28=(a19*a24);
  a27=(a27+a28);
  a28=(a20*a24);
  a27=(a27+a28);
  a28=(a21*a24);
  a27=(a27-a28);
  a14=(a14/a03);
  a28=(a27*a14);
  a26=(a26-a28);
  a28=(a26*a02);
  a29=(a26*a05);
  a25=(a25-a29);
  a29=casadi_sq(a04);
  a30=casadi_sq(a06);
  a29=(a29+a30);
  a30=casadi_sq(a07);
  a29=(a29+a30);
  a30=casadi_sq(a08);
  a29=(a29+a30);
  a30=casadi_sq(a09);
  a29=(a29+a30);
  a30=casadi_sq(a10);
  a29=(a29+a30);
  a30=casadi_sq(a11);
  a29=(a29+a30);
  a30=casadi_sq(a12);
  a29=(a29+a30);
  a30=(a00*a04);
  a31=(a00*a06);
  a30=(a30+a31);
  a31=(a00*a07);
  a30=(a30+a31);
  a31=(a00*a08);
  a30=(a30+a31);
  a31=(a00*a09);
  a30=(a30+a31);
  a31=(a00*a10);
  a30=(a30+a31);
  a31=(a00*a11);
  a30=(a30+a31);
  a31=(a00*a12);
  a30=(a30+a31);
  a31=(a30*a02);
  a32=(a29*a05);
  a31=(a31+a32);
  a32=(a13*a04);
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
  a33=(a21*a12);
  a32=(a32+a33);
  a33=(a32*a14);
  a31=(a31+a33);
  a33=(a31*a05);
  a29=(a29-a33);
  a33=(a31*a02);
  a30=(a30-a33);
  a33=casadi_sq(a30);
  a34=casadi_sq(a29);
  a33=(a33+a34);
  a34=(a31*a14);
  a34=(a34-a32);
  a32=casadi_sq(a34);
  a33=(a33+a32);
  a32=(a24*a04);
  a35=(a24*a06);
  a32=(a32-a35);
  a35=(a24*a07);
  a32=(a32-a35);
  a35=(a24*a08);
  a32=(a32+a35);
  a35=(a24*a09);
  a32=(a32+a35);
  a35=(a24*a10);
  a32=(a32-a35);
  a35=(a24*a11);
  a32=(a32-a35);
  a35=(a24*a12);
  a32=(a32+a35);
  a35=casadi_sq(a32);
  a33=(a33+a35);
  a33=sqrt(a33);
  a29=(a29/a33);
  a35=(a25*a29);
  a30=(a30/a33);
  a36=(a28*a30);
  a35=(a35-a36);
  a36=(a26*a14);
  a27=(a27+a36);
  a34=(a34/a33);
  a36=(a27*a34);
  a35=(a35+a36);
  a36=casadi_sq(a24);
  a01=(a01*a36);
  a36=casadi_sq(a24);
  a01=(a01+a36);
  a36=casadi_sq(a24);
  a01=(a01+a36);
  a36=casadi_sq(a24);
  a01=(a01+a36);
  a36=casadi_sq(a24);
  a01=(a01+a36);
  a36=casadi_sq(a24);
  a01=(a01+a36);
  a32=(a32/a33);
  a36=(a01*a32);
  a35=(a35+a36);
  a36=(a35*a30);
  a28=(a28+a36);
  a36=(a35*a29);
  a25=(a25-a36);
  a36=(a00*a13);
  a37=(a00*a15);
  a36=(a36+a37);
  a37=(a00*a16);
  a36=(a36+a37);
  a37=(a00*a17);
  a36=(a36+a37);
  a37=(a00*a18);
  a36=(a36+a37);
  a37=(a00*a19);
  a36=(a36+a37);
  a37=(a00*a20);
  a36=(a36+a37);
  a37=(a00*a21);
  a36=(a36+a37);
  a37=(a36*a02);
  a38=(a04*a13);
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
  a39=(a12*a21);
  a38=(a38+a39);
  a39=(a38*a05);
  a37=(a37+a39);
  a39=casadi_sq(a13);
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
  a40=casadi_sq(a21);
  a39=(a39+a40);
  a40=(a39*a14);
  a37=(a37+a40);
  a05=(a37*a05);
  a05=(a05-a38);
  a02=(a37*a02);
  a02=(a02-a36);
  a36=(a02*a30);
  a38=(a05*a29);
  a36=(a36+a38);
  a14=(a37*a14);
  a39=(a39-a14);
  a14=(a39*a34);
  a36=(a36+a14);
  a14=(a24*a15);
  a38=(a24*a13);
  a14=(a14-a38);
  a38=(a24*a16);
  a14=(a14+a38);
  a38=(a24*a17);
  a14=(a14-a38);
  a38=(a24*a18);
  a14=(a14-a38);
  a38=(a24*a19);
  a14=(a14+a38);
  a38=(a24*a20);
  a14=(a14+a38);
  a38=(a24*a21);
  a14=(a14-a38);
  a38=(a14*a32);
  a36=(a36+a38);
  a29=(a36*a29);
  a05=(a05-a29);
  a29=(a36*a30);
  a02=(a02-a29);
  a29=casadi_sq(a02);
  a38=casadi_sq(a05);
  a29=(a29+a38);
  a38=(a36*a34);
  a39=(a39-a38);
  a38=casadi_sq(a39);
  a29=(a29+a38);
  a38=(a36*a32);
  a14=(a14-a38);
  a38=casadi_sq(a14);
  a29=(a29+a38);
  a29=sqrt(a29);
  a05=(a05/a29);
  a38=(a25*a05);
  a02=(a02/a29);
  a40=(a28*a02);
  a38=(a38-a40);
  a34=(a35*a34);
  a27=(a27-a34);
  a39=(a39/a29);
  a34=(a27*a39);
  a38=(a38+a34);
  a32=(a35*a32);
  a01=(a01-a32);
  a14=(a14/a29);
  a32=(a01*a14);
  a38=(a38+a32);
  a32=(a38*a02);
  a28=(a28+a32);
  a32=casadi_sq(a28);
  a05=(a38*a05);
  a25=(a25-a05);
  a25=casadi_sq(a25);
  a32=(a32+a25);
  a39=(a38*a39);
  a27=(a27-a39);
  a27=casadi_sq(a27);
  a32=(a32+a27);
  a14=(a38*a14);
  a01=(a01-a14);
  a01=casadi_sq(a01);
  a32=(a32+a01);
  a32=sqrt(a32);
  a28=(a28/a32);
  a28=(a28*a22);
  a28=(a28/a32);
  a26=(a26*a28);
  a23=(a23+a26);
  a02=(a02*a22);
  a38=(a38*a28);
  a02=(a02+a38);
  a02=(a02/a29);
  a37=(a37*a02);
  a23=(a23+a37);
  a30=(a30*a22);
  a35=(a35*a28);
  a30=(a30+a35);
  a36=(a36*a02);
  a30=(a30-a36);
  a30=(a30/a33);
  a31=(a31*a30);
  a23=(a23-a31);
  a23=(a23/a03);
  a03=(a00*a23);
  a04=(a04*a30);
  a03=(a03+a04);
  a13=(a13*a02);
  a03=(a03-a13);
  a13=(a24*a28);
  a03=(a03-a13);
  a13=sqrt(a03);
  if (res[0]!=0) res[0][13]=a13;
  a04=(a00*a23);
  a06=(a06*a30);
  a04=(a04+a06);
  a15=(a15*a02);
  a04=(a04-a15);
  a15=(a24*a28);
  a04=(a04+a15);
  a15=sqrt(a04);
  if (res[0]!=0) res[0][14]=a15;
  a06=(a00*a23);
  a07=(a07*a30);
  a06=(a06+a07);
  a16=(a16*a02);
  a06=(a06-a16);
  a16=(a24*a28);
  a06=(a06+a16);
  a16=sqrt(a06);
  if (res[0]!=0) res[0][15]=a16;
  a07=(a00*a23);
  a08=(a08*a30);
  a07=(a07+a08);
  a17=(a17*a02);
  a07=(a07-a17);
  a17=(a24*a28);
  a07=(a07-a17);
  a17=sqrt(a07);
  if (res[0]!=0) res[0][16]=a17;
  a08=(a00*a23);
  a09=(a09*a30);
  a08=(a08+a09);
  a18=(a18*a02);
  a08=(a08-a18);
  a18=(a24*a28);
  a08=(a08-a18);
  a18=sqrt(a08);
  if (res[0]!=0) res[0][17]=a18;
  a09=(a00*a23);
  a10=(a10*a30);
  a09=(a09+a10);
  a19=(a19*a02);
  a09=(a09-a19);
  a19=(a24*a28);
  a09=(a09+a19);
  a19=sqrt(a09);
  if (res[0]!=0) res[0][18]=a19;
  a10=(a00*a23);
  a11=(a11*a30);
  a10=(a10+a11);
  a20=(a20*a02);
  a10=(a10-a20);
  a20=(a24*a28);
  a10=(a10+a20);
  a20=sqrt(a10);
  if (res[0]!=0) res[0][19]=a20;
  a00=(a00*a23);
  a12=(a12*a30);
  a00=(a00+a12);
  a21=(a21*a02);
  a00=(a00-a21);
  a28=(a24*a28);
  a00=(a00-a28);
  a28=sqrt(a00);
  if (res[0]!=0) res[0][20]=a28;
  a21=arg[1]? arg[1][40] : 0;
  a02=(a13/a21);
  a12=arg[1]? arg[1][41] : 0;
  a30=(a24*a13);
  a30=(a12+a30);
  a23=arg[1]? arg[1][42] : 0;
  a11=arg[1]? arg[1][43] : 0;
  a11=casadi_sq(a11);
  a03=(a11+a03);
  a03=sqrt(a03);
  a31=(a23/a03);
  a30=(a30+a31);
  a02=(a02*a30);
  if (res[0]!=0) res[0][21]=a02;
  a02=(a15/a21);
  a30=(a24*a15);
  a30=(a12+a30);
  a04=(a11+a04);
  a04=sqrt(a04);
  a31=(a23/a04);
  a30=(a30+a31);
  a02=(a02*a30);
  if (res[0]!=0) res[0][22]=a02;
  a02=(a16/a21);
  a30=(a24*a16);
  a30=(a12+a30);
  a06=(a11+a06);
  a06=sqrt(a06);
  a31=(a23/a06);
  a30=(a30+a31);
  a02=(a02*a30);
  if (res[0]!=0) res[0][23]=a02;
  a02=(a17/a21);
  a30=(a24*a17);
  a30=(a12+a30);
  a07=(a11+a07);
  a07=sqrt(a07);
  a31=(a23/a07);
  a30=(a30+a31);
  a02=(a02*a30);
  if (res[0]!=0) res[0][24]=a02;
  a02=(a18/a21);
  a30=(a24*a18);
  a30=(a12+a30);
  a08=(a11+a08);
  a08=sqrt(a08);
  a31=(a23/a08);
  a30=(a30+a31);
  a02=(a02*a30);
  if (res[0]!=0) res[0][25]=a02;
  a02=(a19/a21);
  a30=(a24*a19);
  a30=(a12+a30);
  a09=(a11+a09);
  a09=sqrt(a09);
  a31=(a23/a09);
  a30=(a30+a31);
  a02=(a02*a30);
  if (res[0]!=0) res[0][26]=a02;
  a02=(a20/a21);
  a30=(a24*a20);
  a30=(a12+a30);
  a10=(a11+a10);
  a10=sqrt(a10);
  a31=(a23/a10);
  a30=(a30+a31);
  a02=(a02*a30);
  if (res[0]!=0) res[0][27]=a02;
  a02=(a28/a21);
  a30=(a24*a28);
  a30=(a12+a30);
  a11=(a11+a00);
  a11=sqrt(a11);
  a00=(a23/a11);
  a30=(a30+a00);
  a02=(a02*a30);
  if (res[0]!=0) res[0][28]=a02;
  a02=arg[1]? arg[1][39] : 0;
  a30=arg[1]? arg[1][37] : 0;
  a12=(a30*a12);
  a12=(a12/a21);
  a00=(a02+a12);
  a31=(a30*a24);
  a31=(a31*a13);
  a31=(a31/a21);
  a00=(a00+a31);
  a31=(a23*a30);
  a31=(a31/a21);
  a31=(a31/a03);
  a00=(a00+a31);
  a31=(a13*a00);
  if (res[0]!=0) res[0][29]=a31;
  a31=(a02+a12);
  a03=(a30*a24);
  a03=(a03*a15);
  a03=(a03/a21);
  a31=(a31+a03);
  a03=(a23*a30);
  a03=(a03/a21);
  a03=(a03/a04);
  a31=(a31+a03);
  a03=(a15*a31);
  if (res[0]!=0) res[0][30]=a03;
  a03=(a02+a12);
  a04=(a30*a24);
  a04=(a04*a16);
  a04=(a04/a21);
  a03=(a03+a04);
  a04=(a23*a30);
  a04=(a04/a21);
  a04=(a04/a06);
  a03=(a03+a04);
  a04=(a16*a03);
  if (res[0]!=0) res[0][31]=a04;
  a04=(a02+a12);
  a06=(a30*a24);
  a06=(a06*a17);
  a06=(a06/a21);
  a04=(a04+a06);
  a06=(a23*a30);
  a06=(a06/a21);
  a06=(a06/a07);
  a04=(a04+a06);
  a06=(a17*a04);
  if (res[0]!=0) res[0][32]=a06;
  a06=(a02+a12);
  a07=(a30*a24);
  a07=(a07*a18);
  a07=(a07/a21);
  a06=(a06+a07);
  a07=(a23*a30);
  a07=(a07/a21);
  a07=(a07/a08);
  a06=(a06+a07);
  a07=(a18*a06);
  if (res[0]!=0) res[0][33]=a07;
  a07=(a02+a12);
  a08=(a30*a24);
  a08=(a08*a19);
  a08=(a08/a21);
  a07=(a07+a08);
  a08=(a23*a30);
  a08=(a08/a21);
  a08=(a08/a09);
  a07=(a07+a08);
  a08=(a19*a07);
  if (res[0]!=0) res[0][34]=a08;
  a08=(a02+a12);
  a09=(a30*a24);
  a09=(a09*a20);
  a09=(a09/a21);
  a08=(a08+a09);
  a09=(a23*a30);
  a09=(a09/a21);
  a09=(a09/a10);
  a08=(a08+a09);
  a09=(a20*a08);
  if (res[0]!=0) res[0][35]=a09;
  a02=(a02+a12);
  a24=(a30*a24);
  a24=(a24*a28);
  a24=(a24/a21);
  a02=(a02+a24);
  a23=(a23*a30);
  a23=(a23/a21);
  a23=(a23/a11);
  a02=(a02+a23);
  a23=(a28*a02);
  if (res[0]!=0) res[0][36]=a23;
  a23=arg[1]? arg[1][44] : 0;
  a13=(a13/a23);
  a13=(a13*a00);
  if (res[1]!=0) res[1][0]=a13;
  a15=(a15/a23);
  a15=(a15*a31);
  if (res[1]!=0) res[1][1]=a15;
  a16=(a16/a23);
  a16=(a16*a03);
  if (res[1]!=0) res[1][2]=a16;
  a17=(a17/a23);
  a17=(a17*a04);
  if (res[1]!=0) res[1][3]=a17;
  a18=(a18/a23);
  a18=(a18*a06);
  if (res[1]!=0) res[1][4]=a18;
  a19=(a19/a23);
  a19=(a19*a07);
  if (res[1]!=0) res[1][5]=a19;
  a20=(a20/a23);
  a20=(a20*a08);
  if (res[1]!=0) res[1][6]=a20;
  a28=(a28/a23);
  a28=(a28*a02);
  if (res[1]!=0) res[1][7]=a28;
  return 0;
}

int octo_coax_x8_paper_kernel_hover_trim(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_hover_trim_unrolled(const casadi_real* z, const casadi_real* p, casadi_real* x, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = z;
  arg[1] = p;
  res[0] = x;
  res[1] = u;
  return casadi_f10(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_hover_trim_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_hover_trim_release(int mem) {
}

void octo_coax_x8_paper_kernel_hover_trim_incref(void) {
}

void octo_coax_x8_paper_kernel_hover_trim_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_hover_trim_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_kernel_hover_trim_n_out(void) { return 2;}

casadi_real octo_coax_x8_paper_kernel_hover_trim_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_hover_trim_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "p";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_hover_trim_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_hover_trim_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_hover_trim_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_hover_trim_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_hover_trim_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_thrust_to_command:(F[8],p[47])->(u[8]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[0]? arg[0][0] : 0;
  a01=0.;
  a00=casadi_fmax(a00,a01);
  a02=sqrt(a00);
  a03=arg[1]? arg[1][34] : 0;
  a04=sqrt(a03);
  a05=(a02/a04);
  a06=arg[1]? arg[1][44] : 0;
  a05=(a05/a06);
  a07=arg[1]? arg[1][39] : 0;
  a08=arg[1]? arg[1][37] : 0;
  a09=arg[1]? arg[1][41] : 0;
  a10=(a08*a09);
  a11=arg[1]? arg[1][40] : 0;
  a10=(a10/a11);
  a10=(a07+a10);
  a12=arg[1]? arg[1][35] : 0;
  a13=(a08*a12);
  a13=(a13*a02);
  a13=(a13/a04);
  a13=(a13/a11);
  a10=(a10+a13);
  a13=arg[1]? arg[1][42] : 0;
  a04=(a13*a08);
  a04=(a04/a11);
  a02=arg[1]? arg[1][43] : 0;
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
  a04=sqrt(a10);
  a05=sqrt(a03);
  a00=(a04/a05);
  a00=(a00/a06);
  a15=(a08*a09);
  a15=(a15/a11);
  a15=(a07+a15);
  a14=(a08*a12);
  a14=(a14*a04);
  a14=(a14/a05);
  a14=(a14/a11);
  a15=(a15+a14);
  a14=(a13*a08);
  a14=(a14/a11);
  a05=casadi_sq(a02);
  a10=(a10/a03);
  a05=(a05+a10);
  a05=sqrt(a05);
  a14=(a14/a05);
  a15=(a15+a14);
  a00=(a00*a15);
  if (res[0]!=0) res[0][5]=a00;
  a00=arg[0]? arg[0][6] : 0;
  a00=casadi_fmax(a00,a01);
  a15=sqrt(a00);
  a14=sqrt(a03);
  a05=(a15/a14);
  a05=(a05/a06);
  a10=(a08*a09);
  a10=(a10/a11);
  a10=(a07+a10);
  a04=(a08*a12);
  a04=(a04*a15);
  a04=(a04/a14);
  a04=(a04/a11);
  a10=(a10+a04);
  a04=(a13*a08);
  a04=(a04/a11);
  a14=casadi_sq(a02);
  a00=(a00/a03);
  a14=(a14+a00);
  a14=sqrt(a14);
  a04=(a04/a14);
  a10=(a10+a04);
  a05=(a05*a10);
  if (res[0]!=0) res[0][6]=a05;
  a05=arg[0]? arg[0][7] : 0;
  a05=casadi_fmax(a05,a01);
  a01=sqrt(a05);
  a10=sqrt(a03);
  a04=(a01/a10);
  a04=(a04/a06);
  a09=(a08*a09);
  a09=(a09/a11);
  a07=(a07+a09);
  a12=(a08*a12);
  a12=(a12*a01);
  a12=(a12/a10);
  a12=(a12/a11);
  a07=(a07+a12);
  a13=(a13*a08);
  a13=(a13/a11);
  a02=casadi_sq(a02);
  a05=(a05/a03);
  a02=(a02+a05);
  a02=sqrt(a02);
  a13=(a13/a02);
  a07=(a07+a13);
  a04=(a04*a07);
  if (res[0]!=0) res[0][7]=a04;
  return 0;
}

int octo_coax_x8_paper_kernel_thrust_to_command(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_thrust_to_command_unrolled(const casadi_real* F, const casadi_real* p, casadi_real* u, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = F;
  arg[1] = p;
  res[0] = u;
  return casadi_f11(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_thrust_to_command_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_thrust_to_command_release(int mem) {
}

void octo_coax_x8_paper_kernel_thrust_to_command_incref(void) {
}

void octo_coax_x8_paper_kernel_thrust_to_command_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_thrust_to_command_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_kernel_thrust_to_command_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_thrust_to_command_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_thrust_to_command_name_in(casadi_int i) {
  switch (i) {
    case 0: return "F";
    case 1: return "p";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_thrust_to_command_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_thrust_to_command_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_thrust_to_command_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_thrust_to_command_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_thrust_to_command_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_actuators:(omega[8],i[8],U[8],u[8],air[24],height[8],air_c[3],battery[0],p[47])->(force[24],drag[8],shaft[8],di_dt[8],dU_dt[8],body_force[3],battery_rate[0]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  a00=0.;
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a00;
  a01=arg[8]? arg[8][34] : 0;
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
  a14=(a01*a13);
  if (res[0]!=0) res[0][17]=a14;
  if (res[0]!=0) res[0][18]=a00;
  if (res[0]!=0) res[0][19]=a00;
  a14=arg[0]? arg[0][6] : 0;
  a15=casadi_sq(a14);
  a16=(a01*a15);
  if (res[0]!=0) res[0][20]=a16;
  if (res[0]!=0) res[0][21]=a00;
  if (res[0]!=0) res[0][22]=a00;
  a16=arg[0]? arg[0][7] : 0;
  a17=casadi_sq(a16);
  a01=(a01*a17);
  if (res[0]!=0) res[0][23]=a01;
  a01=arg[8]? arg[8][35] : 0;
  a18=(a01*a03);
  if (res[1]!=0) res[1][0]=a18;
  a18=(a01*a05);
  if (res[1]!=0) res[1][1]=a18;
  a18=(a01*a07);
  if (res[1]!=0) res[1][2]=a18;
  a18=(a01*a09);
  if (res[1]!=0) res[1][3]=a18;
  a18=(a01*a11);
  if (res[1]!=0) res[1][4]=a18;
  a18=(a01*a13);
  if (res[1]!=0) res[1][5]=a18;
  a18=(a01*a15);
  if (res[1]!=0) res[1][6]=a18;
  a01=(a01*a17);
  if (res[1]!=0) res[1][7]=a01;
  a01=arg[1]? arg[1][0] : 0;
  a18=arg[8]? arg[8][40] : 0;
  a19=(a01*a18);
  a20=arg[8]? arg[8][41] : 0;
  a21=(a20*a02);
  a19=(a19-a21);
  a21=arg[8]? arg[8][42] : 0;
  a22=(a21*a02);
  a23=arg[8]? arg[8][43] : 0;
  a23=casadi_sq(a23);
  a03=(a23+a03);
  a03=sqrt(a03);
  a22=(a22/a03);
  a19=(a19-a22);
  if (res[2]!=0) res[2][0]=a19;
  a19=arg[1]? arg[1][1] : 0;
  a22=(a19*a18);
  a03=(a20*a04);
  a22=(a22-a03);
  a03=(a21*a04);
  a05=(a23+a05);
  a05=sqrt(a05);
  a03=(a03/a05);
  a22=(a22-a03);
  if (res[2]!=0) res[2][1]=a22;
  a22=arg[1]? arg[1][2] : 0;
  a03=(a22*a18);
  a05=(a20*a06);
  a03=(a03-a05);
  a05=(a21*a06);
  a07=(a23+a07);
  a07=sqrt(a07);
  a05=(a05/a07);
  a03=(a03-a05);
  if (res[2]!=0) res[2][2]=a03;
  a03=arg[1]? arg[1][3] : 0;
  a05=(a03*a18);
  a07=(a20*a08);
  a05=(a05-a07);
  a07=(a21*a08);
  a09=(a23+a09);
  a09=sqrt(a09);
  a07=(a07/a09);
  a05=(a05-a07);
  if (res[2]!=0) res[2][3]=a05;
  a05=arg[1]? arg[1][4] : 0;
  a07=(a05*a18);
  a09=(a20*a10);
  a07=(a07-a09);
  a09=(a21*a10);
  a11=(a23+a11);
  a11=sqrt(a11);
  a09=(a09/a11);
  a07=(a07-a09);
  if (res[2]!=0) res[2][4]=a07;
  a07=arg[1]? arg[1][5] : 0;
  a09=(a07*a18);
  a11=(a20*a12);
  a09=(a09-a11);
  a11=(a21*a12);
  a13=(a23+a13);
  a13=sqrt(a13);
  a11=(a11/a13);
  a09=(a09-a11);
  if (res[2]!=0) res[2][5]=a09;
  a09=arg[1]? arg[1][6] : 0;
  a11=(a09*a18);
  a13=(a20*a14);
  a11=(a11-a13);
  a13=(a21*a14);
  a15=(a23+a15);
  a15=sqrt(a15);
  a13=(a13/a15);
  a11=(a11-a13);
  if (res[2]!=0) res[2][6]=a11;
  a11=arg[1]? arg[1][7] : 0;
  a18=(a11*a18);
  a20=(a20*a16);
  a18=(a18-a20);
  a21=(a21*a16);
  a23=(a23+a17);
  a23=sqrt(a23);
  a21=(a21/a23);
  a18=(a18-a21);
  if (res[2]!=0) res[2][7]=a18;
  a18=arg[2]? arg[2][0] : 0;
  a21=arg[8]? arg[8][37] : 0;
  a01=(a21*a01);
  a01=(a18-a01);
  a23=arg[8]? arg[8][39] : 0;
  a02=(a23*a02);
  a01=(a01-a02);
  a02=arg[8]? arg[8][38] : 0;
  a01=(a01/a02);
  if (res[3]!=0) res[3][0]=a01;
  a01=arg[2]? arg[2][1] : 0;
  a19=(a21*a19);
  a19=(a01-a19);
  a04=(a23*a04);
  a19=(a19-a04);
  a19=(a19/a02);
  if (res[3]!=0) res[3][1]=a19;
  a19=arg[2]? arg[2][2] : 0;
  a22=(a21*a22);
  a22=(a19-a22);
  a06=(a23*a06);
  a22=(a22-a06);
  a22=(a22/a02);
  if (res[3]!=0) res[3][2]=a22;
  a22=arg[2]? arg[2][3] : 0;
  a03=(a21*a03);
  a03=(a22-a03);
  a08=(a23*a08);
  a03=(a03-a08);
  a03=(a03/a02);
  if (res[3]!=0) res[3][3]=a03;
  a03=arg[2]? arg[2][4] : 0;
  a05=(a21*a05);
  a05=(a03-a05);
  a10=(a23*a10);
  a05=(a05-a10);
  a05=(a05/a02);
  if (res[3]!=0) res[3][4]=a05;
  a05=arg[2]? arg[2][5] : 0;
  a07=(a21*a07);
  a07=(a05-a07);
  a12=(a23*a12);
  a07=(a07-a12);
  a07=(a07/a02);
  if (res[3]!=0) res[3][5]=a07;
  a07=arg[2]? arg[2][6] : 0;
  a09=(a21*a09);
  a09=(a07-a09);
  a14=(a23*a14);
  a09=(a09-a14);
  a09=(a09/a02);
  if (res[3]!=0) res[3][6]=a09;
  a09=arg[2]? arg[2][7] : 0;
  a21=(a21*a11);
  a21=(a09-a21);
  a23=(a23*a16);
  a21=(a21-a23);
  a21=(a21/a02);
  if (res[3]!=0) res[3][7]=a21;
  a21=arg[8]? arg[8][44] : 0;
  a02=arg[3]? arg[3][0] : 0;
  a02=(a21*a02);
  a02=(a02-a18);
  a18=arg[8]? arg[8][45] : 0;
  a02=(a02/a18);
  if (res[4]!=0) res[4][0]=a02;
  a02=arg[3]? arg[3][1] : 0;
  a02=(a21*a02);
  a02=(a02-a01);
  a02=(a02/a18);
  if (res[4]!=0) res[4][1]=a02;
  a02=arg[3]? arg[3][2] : 0;
  a02=(a21*a02);
  a02=(a02-a19);
  a02=(a02/a18);
  if (res[4]!=0) res[4][2]=a02;
  a02=arg[3]? arg[3][3] : 0;
  a02=(a21*a02);
  a02=(a02-a22);
  a02=(a02/a18);
  if (res[4]!=0) res[4][3]=a02;
  a02=arg[3]? arg[3][4] : 0;
  a02=(a21*a02);
  a02=(a02-a03);
  a02=(a02/a18);
  if (res[4]!=0) res[4][4]=a02;
  a02=arg[3]? arg[3][5] : 0;
  a02=(a21*a02);
  a02=(a02-a05);
  a02=(a02/a18);
  if (res[4]!=0) res[4][5]=a02;
  a02=arg[3]? arg[3][6] : 0;
  a02=(a21*a02);
  a02=(a02-a07);
  a02=(a02/a18);
  if (res[4]!=0) res[4][6]=a02;
  a02=arg[3]? arg[3][7] : 0;
  a21=(a21*a02);
  a21=(a21-a09);
  a21=(a21/a18);
  if (res[4]!=0) res[4][7]=a21;
  if (res[5]!=0) res[5][0]=a00;
  if (res[5]!=0) res[5][1]=a00;
  if (res[5]!=0) res[5][2]=a00;
  return 0;
}

int octo_coax_x8_paper_kernel_actuators(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_actuators_unrolled(const casadi_real* omega, const casadi_real* i, const casadi_real* U, const casadi_real* u, const casadi_real* air, const casadi_real* height, const casadi_real* air_c, const casadi_real* battery, const casadi_real* p, casadi_real* force, casadi_real* drag, casadi_real* shaft, casadi_real* di_dt, casadi_real* dU_dt, casadi_real* body_force, casadi_real* battery_rate, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int octo_coax_x8_paper_kernel_actuators_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_actuators_release(int mem) {
}

void octo_coax_x8_paper_kernel_actuators_incref(void) {
}

void octo_coax_x8_paper_kernel_actuators_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_actuators_n_in(void) { return 9;}

casadi_int octo_coax_x8_paper_kernel_actuators_n_out(void) { return 7;}

casadi_real octo_coax_x8_paper_kernel_actuators_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_actuators_name_in(casadi_int i) {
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

const char* octo_coax_x8_paper_kernel_actuators_name_out(casadi_int i) {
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

const casadi_int* octo_coax_x8_paper_kernel_actuators_sparsity_in(casadi_int i) {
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

const casadi_int* octo_coax_x8_paper_kernel_actuators_sparsity_out(casadi_int i) {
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

int octo_coax_x8_paper_kernel_actuators_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_actuators_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_kernel_dynamics_setup:(i0[47])->(o0[14]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int octo_coax_x8_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f13(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_kernel_dynamics_setup_release(int mem) {
}

void octo_coax_x8_paper_kernel_dynamics_setup_incref(void) {
}

void octo_coax_x8_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    default: return 0;
  }
}

int octo_coax_x8_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


