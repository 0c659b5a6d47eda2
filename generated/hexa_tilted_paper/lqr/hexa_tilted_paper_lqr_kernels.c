/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) hexa_tilted_paper_lqr_casadi_ ## ID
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

/* Configuration this file was compiled with */
void hexa_tilted_paper_lqr_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int hexa_tilted_paper_lqr_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int hexa_tilted_paper_lqr_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {31, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {59, 1, 1};
static const casadi_int casadi_s4[3] = {231, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {6, 1, 1};
static const casadi_int casadi_s7[3] = {44, 1, 1};
static const casadi_int casadi_s8[3] = {3, 1, 1};

/* hexa_tilted_paper_lqr_kernel_controller:(x[31],xc[4],ref[14],p[59],k[231],dt)->(u[6],xc_next[4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=arg[4]? arg[4][204] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[2]? arg[2][12] : 0;
  a03=2.;
  a02=(a02/a03);
  a03=cos(a02);
  a04=casadi_sq(a03);
  a02=sin(a02);
  a05=casadi_sq(a02);
  a04=(a04-a05);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[2]? arg[2][0] : 0;
  a05=(a05-a06);
  a06=(a04*a05);
  a07=(2.*a03);
  a07=(a07*a02);
  a08=arg[0]? arg[0][1] : 0;
  a09=arg[2]? arg[2][1] : 0;
  a08=(a08-a09);
  a09=(a07*a08);
  a06=(a06+a09);
  a01=(a01*a06);
  a09=arg[4]? arg[4][1] : 0;
  a08=(a04*a08);
  a05=(a07*a05);
  a08=(a08-a05);
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][2] : 0;
  a05=arg[0]? arg[0][2] : 0;
  a10=arg[2]? arg[2][2] : 0;
  a05=(a05-a10);
  a09=(a09*a05);
  a10=arg[4]? arg[4][3] : 0;
  a11=arg[0]? arg[0][3] : 0;
  a12=arg[2]? arg[2][3] : 0;
  a11=(a11-a12);
  a12=(a04*a11);
  a13=arg[0]? arg[0][4] : 0;
  a14=arg[2]? arg[2][4] : 0;
  a13=(a13-a14);
  a14=(a07*a13);
  a12=(a12+a14);
  a10=(a10*a12);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][4] : 0;
  a04=(a04*a13);
  a07=(a07*a11);
  a04=(a04-a07);
  a09=(a09*a04);
  a07=arg[4]? arg[4][5] : 0;
  a11=arg[0]? arg[0][5] : 0;
  a13=arg[2]? arg[2][5] : 0;
  a11=(a11-a13);
  a07=(a07*a11);
  a09=(a09+a07);
  a07=arg[4]? arg[4][6] : 0;
  a13=arg[0]? arg[0][6] : 0;
  a10=(a03*a13);
  a14=arg[0]? arg[0][9] : 0;
  a15=(a02*a14);
  a10=(a10+a15);
  a15=0.;
  a10=(a10<a15);
  a16=-1.;
  a16=(a10?a16:0);
  a10=(!a10);
  a17=1.;
  a10=(a10?a17:0);
  a16=(a16+a10);
  a16=(2.*a16);
  a10=arg[0]? arg[0][7] : 0;
  a18=(a03*a10);
  a19=arg[0]? arg[0][8] : 0;
  a20=(a02*a19);
  a18=(a18+a20);
  a18=(a16*a18);
  a07=(a07*a18);
  a20=arg[4]? arg[4][7] : 0;
  a19=(a03*a19);
  a10=(a02*a10);
  a19=(a19-a10);
  a19=(a16*a19);
  a20=(a20*a19);
  a07=(a07+a20);
  a09=(a09+a07);
  a01=(a01+a09);
  a09=arg[4]? arg[4][8] : 0;
  a03=(a03*a14);
  a02=(a02*a13);
  a03=(a03-a02);
  a16=(a16*a03);
  a09=(a09*a16);
  a03=arg[4]? arg[4][9] : 0;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03*a02);
  a09=(a09+a03);
  a03=arg[4]? arg[4][10] : 0;
  a13=arg[0]? arg[0][11] : 0;
  a03=(a03*a13);
  a14=arg[4]? arg[4][11] : 0;
  a07=arg[0]? arg[0][12] : 0;
  a14=(a14*a07);
  a03=(a03+a14);
  a09=(a09+a03);
  a03=arg[4]? arg[4][12] : 0;
  a14=arg[0]? arg[0][13] : 0;
  a20=arg[4]? arg[4][210] : 0;
  a14=(a14-a20);
  a03=(a03*a14);
  a20=arg[4]? arg[4][13] : 0;
  a10=arg[0]? arg[0][14] : 0;
  a21=arg[4]? arg[4][211] : 0;
  a10=(a10-a21);
  a20=(a20*a10);
  a03=(a03+a20);
  a20=arg[4]? arg[4][14] : 0;
  a21=arg[0]? arg[0][15] : 0;
  a22=arg[4]? arg[4][212] : 0;
  a21=(a21-a22);
  a20=(a20*a21);
  a22=arg[4]? arg[4][15] : 0;
  a23=arg[0]? arg[0][16] : 0;
  a24=arg[4]? arg[4][213] : 0;
  a23=(a23-a24);
  a22=(a22*a23);
  a24=arg[4]? arg[4][16] : 0;
  a25=arg[0]? arg[0][17] : 0;
  a26=arg[4]? arg[4][214] : 0;
  a25=(a25-a26);
  a24=(a24*a25);
  a22=(a22+a24);
  a20=(a20+a22);
  a03=(a03+a20);
  a09=(a09+a03);
  a01=(a01+a09);
  a09=arg[4]? arg[4][17] : 0;
  a03=arg[0]? arg[0][18] : 0;
  a20=arg[4]? arg[4][215] : 0;
  a03=(a03-a20);
  a09=(a09*a03);
  a20=arg[4]? arg[4][18] : 0;
  a22=arg[0]? arg[0][19] : 0;
  a24=arg[4]? arg[4][216] : 0;
  a22=(a22-a24);
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][19] : 0;
  a24=arg[0]? arg[0][20] : 0;
  a26=arg[4]? arg[4][217] : 0;
  a24=(a24-a26);
  a20=(a20*a24);
  a26=arg[4]? arg[4][20] : 0;
  a27=arg[0]? arg[0][21] : 0;
  a28=arg[4]? arg[4][218] : 0;
  a27=(a27-a28);
  a26=(a26*a27);
  a20=(a20+a26);
  a09=(a09+a20);
  a20=arg[4]? arg[4][21] : 0;
  a26=arg[0]? arg[0][22] : 0;
  a28=arg[4]? arg[4][219] : 0;
  a26=(a26-a28);
  a20=(a20*a26);
  a28=arg[4]? arg[4][22] : 0;
  a29=arg[0]? arg[0][23] : 0;
  a30=arg[4]? arg[4][220] : 0;
  a29=(a29-a30);
  a28=(a28*a29);
  a20=(a20+a28);
  a28=arg[4]? arg[4][23] : 0;
  a30=arg[0]? arg[0][24] : 0;
  a31=arg[4]? arg[4][221] : 0;
  a30=(a30-a31);
  a28=(a28*a30);
  a31=arg[4]? arg[4][24] : 0;
  a32=arg[0]? arg[0][25] : 0;
  a33=arg[4]? arg[4][222] : 0;
  a32=(a32-a33);
  a31=(a31*a32);
  a28=(a28+a31);
  a20=(a20+a28);
  a09=(a09+a20);
  a20=arg[4]? arg[4][25] : 0;
  a28=arg[0]? arg[0][26] : 0;
  a31=arg[4]? arg[4][223] : 0;
  a28=(a28-a31);
  a20=(a20*a28);
  a31=arg[4]? arg[4][26] : 0;
  a33=arg[0]? arg[0][27] : 0;
  a34=arg[4]? arg[4][224] : 0;
  a33=(a33-a34);
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][27] : 0;
  a34=arg[0]? arg[0][28] : 0;
  a35=arg[4]? arg[4][225] : 0;
  a34=(a34-a35);
  a31=(a31*a34);
  a35=arg[4]? arg[4][28] : 0;
  a36=arg[0]? arg[0][29] : 0;
  a37=arg[4]? arg[4][226] : 0;
  a36=(a36-a37);
  a35=(a35*a36);
  a31=(a31+a35);
  a20=(a20+a31);
  a31=arg[4]? arg[4][29] : 0;
  a35=arg[0]? arg[0][30] : 0;
  a37=arg[4]? arg[4][227] : 0;
  a35=(a35-a37);
  a31=(a31*a35);
  a37=arg[4]? arg[4][30] : 0;
  a38=arg[1]? arg[1][0] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][31] : 0;
  a39=arg[1]? arg[1][1] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][32] : 0;
  a41=arg[1]? arg[1][2] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][33] : 0;
  a43=arg[1]? arg[1][3] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][205] : 0;
  a01=arg[4]? arg[4][34] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][35] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][36] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][37] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][38] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][39] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][40] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][41] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][42] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][43] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][44] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][45] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][46] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][47] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][48] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][49] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][50] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][51] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][52] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][53] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][54] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][55] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][56] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][57] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][58] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][59] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][60] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][61] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][62] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][63] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][64] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][65] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][66] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][67] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][206] : 0;
  a01=arg[4]? arg[4][68] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][69] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][70] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][71] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][72] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][73] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][74] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][75] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][76] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][77] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][78] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][79] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][80] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][81] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][82] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][83] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][84] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][85] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][86] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][87] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][88] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][89] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][90] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][91] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][92] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][93] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][94] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][95] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][96] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][97] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][98] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][99] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][100] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][101] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[4]? arg[4][207] : 0;
  a01=arg[4]? arg[4][102] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][103] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][104] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][105] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][106] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][107] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][108] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][109] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][110] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][111] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][112] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][113] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][114] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][115] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][116] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][117] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][118] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][119] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][120] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][121] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][122] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][123] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][124] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][125] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][126] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][127] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][128] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][129] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][130] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][131] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][132] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][133] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][134] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][135] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][3]=a00;
  a00=arg[4]? arg[4][208] : 0;
  a01=arg[4]? arg[4][136] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][137] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][138] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][139] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][140] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][141] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][142] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][143] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][144] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][145] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][146] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][147] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][148] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][149] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][150] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][151] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][152] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][153] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][154] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][155] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][156] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][157] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][158] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][159] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][160] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][161] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][162] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][163] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][164] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][165] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][166] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][167] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][168] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][169] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][4]=a00;
  a00=arg[4]? arg[4][209] : 0;
  a01=arg[4]? arg[4][170] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][171] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][172] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][173] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][174] : 0;
  a09=(a09*a04);
  a04=arg[4]? arg[4][175] : 0;
  a04=(a04*a11);
  a09=(a09+a04);
  a04=arg[4]? arg[4][176] : 0;
  a04=(a04*a18);
  a18=arg[4]? arg[4][177] : 0;
  a18=(a18*a19);
  a04=(a04+a18);
  a09=(a09+a04);
  a01=(a01+a09);
  a09=arg[4]? arg[4][178] : 0;
  a09=(a09*a16);
  a04=arg[4]? arg[4][179] : 0;
  a04=(a04*a02);
  a09=(a09+a04);
  a04=arg[4]? arg[4][180] : 0;
  a04=(a04*a13);
  a13=arg[4]? arg[4][181] : 0;
  a13=(a13*a07);
  a04=(a04+a13);
  a09=(a09+a04);
  a04=arg[4]? arg[4][182] : 0;
  a04=(a04*a14);
  a14=arg[4]? arg[4][183] : 0;
  a14=(a14*a10);
  a04=(a04+a14);
  a14=arg[4]? arg[4][184] : 0;
  a14=(a14*a21);
  a21=arg[4]? arg[4][185] : 0;
  a21=(a21*a23);
  a23=arg[4]? arg[4][186] : 0;
  a23=(a23*a25);
  a21=(a21+a23);
  a14=(a14+a21);
  a04=(a04+a14);
  a09=(a09+a04);
  a01=(a01+a09);
  a09=arg[4]? arg[4][187] : 0;
  a09=(a09*a03);
  a03=arg[4]? arg[4][188] : 0;
  a03=(a03*a22);
  a09=(a09+a03);
  a03=arg[4]? arg[4][189] : 0;
  a03=(a03*a24);
  a24=arg[4]? arg[4][190] : 0;
  a24=(a24*a27);
  a03=(a03+a24);
  a09=(a09+a03);
  a03=arg[4]? arg[4][191] : 0;
  a03=(a03*a26);
  a26=arg[4]? arg[4][192] : 0;
  a26=(a26*a29);
  a03=(a03+a26);
  a26=arg[4]? arg[4][193] : 0;
  a26=(a26*a30);
  a30=arg[4]? arg[4][194] : 0;
  a30=(a30*a32);
  a26=(a26+a30);
  a03=(a03+a26);
  a09=(a09+a03);
  a03=arg[4]? arg[4][195] : 0;
  a03=(a03*a28);
  a28=arg[4]? arg[4][196] : 0;
  a28=(a28*a33);
  a03=(a03+a28);
  a28=arg[4]? arg[4][197] : 0;
  a28=(a28*a34);
  a34=arg[4]? arg[4][198] : 0;
  a34=(a34*a36);
  a28=(a28+a34);
  a03=(a03+a28);
  a28=arg[4]? arg[4][199] : 0;
  a28=(a28*a35);
  a35=arg[4]? arg[4][200] : 0;
  a35=(a35*a38);
  a28=(a28+a35);
  a35=arg[4]? arg[4][201] : 0;
  a35=(a35*a39);
  a34=arg[4]? arg[4][202] : 0;
  a34=(a34*a41);
  a36=arg[4]? arg[4][203] : 0;
  a36=(a36*a43);
  a34=(a34+a36);
  a35=(a35+a34);
  a28=(a28+a35);
  a03=(a03+a28);
  a09=(a09+a03);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][5]=a00;
  a00=arg[4]? arg[4][229] : 0;
  a17=(-a00);
  a06=casadi_fmax(a06,a17);
  a06=casadi_fmin(a06,a00);
  a15=arg[5]? arg[5][0] : 0;
  a06=(a06*a15);
  a38=(a38+a06);
  a06=arg[4]? arg[4][228] : 0;
  a01=(-a06);
  a38=casadi_fmax(a38,a01);
  a38=casadi_fmin(a38,a06);
  if (res[1]!=0) res[1][0]=a38;
  a08=casadi_fmax(a08,a17);
  a08=casadi_fmin(a08,a00);
  a08=(a08*a15);
  a39=(a39+a08);
  a39=casadi_fmax(a39,a01);
  a39=casadi_fmin(a39,a06);
  if (res[1]!=0) res[1][1]=a39;
  a05=casadi_fmax(a05,a17);
  a05=casadi_fmin(a05,a00);
  a05=(a05*a15);
  a41=(a41+a05);
  a41=casadi_fmax(a41,a01);
  a41=casadi_fmin(a41,a06);
  if (res[1]!=0) res[1][2]=a41;
  a41=arg[4]? arg[4][230] : 0;
  a05=(-a41);
  a16=casadi_fmax(a16,a05);
  a16=casadi_fmin(a16,a41);
  a16=(a16*a15);
  a43=(a43+a16);
  a43=casadi_fmax(a43,a01);
  a43=casadi_fmin(a43,a06);
  if (res[1]!=0) res[1][3]=a43;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_controller_unrolled(const casadi_real* x, const casadi_real* xc, const casadi_real* ref, const casadi_real* p, const casadi_real* k, const casadi_real* dt, casadi_real* u, casadi_real* xc_next, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  arg[1] = xc;
  arg[2] = ref;
  arg[3] = p;
  arg[4] = k;
  arg[5] = dt;
  res[0] = u;
  res[1] = xc_next;
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_controller_checkout(void) {
  return 0;
}

void hexa_tilted_paper_lqr_kernel_controller_release(int mem) {
}

void hexa_tilted_paper_lqr_kernel_controller_incref(void) {
}

void hexa_tilted_paper_lqr_kernel_controller_decref(void) {
}

casadi_int hexa_tilted_paper_lqr_kernel_controller_n_in(void) { return 6;}

casadi_int hexa_tilted_paper_lqr_kernel_controller_n_out(void) { return 2;}

casadi_real hexa_tilted_paper_lqr_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_controller_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "xc";
    case 2: return "ref";
    case 3: return "p";
    case 4: return "k";
    case 5: return "dt";
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "xc_next";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_controller_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_tilted_paper_lqr_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_paper_lqr_kernel_ground:(x[31])->(x_ground[31]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int hexa_tilted_paper_lqr_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_ground_checkout(void) {
  return 0;
}

void hexa_tilted_paper_lqr_kernel_ground_release(int mem) {
}

void hexa_tilted_paper_lqr_kernel_ground_incref(void) {
}

void hexa_tilted_paper_lqr_kernel_ground_decref(void) {
}

casadi_int hexa_tilted_paper_lqr_kernel_ground_n_in(void) { return 1;}

casadi_int hexa_tilted_paper_lqr_kernel_ground_n_out(void) { return 1;}

casadi_real hexa_tilted_paper_lqr_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_tilted_paper_lqr_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_paper_lqr_kernel_dynamics_setup:(i0[59])->(o0[44]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[0]? arg[0][58] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a00=(a00*a01);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][46] : 0;
  a02=arg[0]? arg[0][16] : 0;
  a02=(a00*a02);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[0]? arg[0][17] : 0;
  a02=(a00*a02);
  if (res[0]!=0) res[0][2]=a02;
  a02=arg[0]? arg[0][18] : 0;
  a02=(a00*a02);
  if (res[0]!=0) res[0][3]=a02;
  a02=arg[0]? arg[0][13] : 0;
  a02=(a00*a02);
  if (res[0]!=0) res[0][4]=a02;
  a02=arg[0]? arg[0][14] : 0;
  a02=(a00*a02);
  if (res[0]!=0) res[0][5]=a02;
  a02=arg[0]? arg[0][15] : 0;
  a00=(a00*a02);
  if (res[0]!=0) res[0][6]=a00;
  a00=arg[0]? arg[0][4] : 0;
  a02=arg[0]? arg[0][6] : 0;
  a03=(a00*a02);
  a04=arg[0]? arg[0][5] : 0;
  a05=arg[0]? arg[0][2] : 0;
  a06=(a04*a05);
  a03=(a03-a06);
  if (res[0]!=0) res[0][7]=a03;
  a03=arg[0]? arg[0][48] : 0;
  a06=arg[0]? arg[0][26] : 0;
  a07=(a03*a06);
  if (res[0]!=0) res[0][8]=a07;
  a07=arg[0]? arg[0][28] : 0;
  a08=(a03*a07);
  if (res[0]!=0) res[0][9]=a08;
  a08=arg[0]? arg[0][30] : 0;
  a09=(a03*a08);
  if (res[0]!=0) res[0][10]=a09;
  a09=arg[0]? arg[0][37] : 0;
  a10=(a03*a09);
  if (res[0]!=0) res[0][11]=a10;
  a10=arg[0]? arg[0][39] : 0;
  a11=(a03*a10);
  if (res[0]!=0) res[0][12]=a11;
  a11=arg[0]? arg[0][41] : 0;
  a12=(a03*a11);
  if (res[0]!=0) res[0][13]=a12;
  a12=(a04*a02);
  a13=arg[0]? arg[0][3] : 0;
  a14=(a00*a13);
  a12=(a12-a14);
  if (res[0]!=0) res[0][14]=a12;
  a12=(a05*a13);
  a14=casadi_sq(a02);
  a12=(a12-a14);
  if (res[0]!=0) res[0][15]=a12;
  a12=arg[0]? arg[0][1] : 0;
  a15=(a12*a05);
  a15=(a15*a13);
  a14=(a14*a12);
  a16=casadi_sq(a04);
  a17=(a16*a05);
  a14=(a14+a17);
  a17=casadi_sq(a00);
  a18=(a17*a13);
  a14=(a14+a18);
  a15=(a15-a14);
  a14=(2.*a00);
  a14=(a14*a04);
  a14=(a14*a02);
  a15=(a15+a14);
  if (res[0]!=0) res[0][16]=a15;
  a00=(a00*a04);
  a02=(a12*a02);
  a00=(a00-a02);
  if (res[0]!=0) res[0][17]=a00;
  a13=(a12*a13);
  a13=(a13-a16);
  if (res[0]!=0) res[0][18]=a13;
  a12=(a12*a05);
  a12=(a12-a17);
  if (res[0]!=0) res[0][19]=a12;
  a12=arg[0]? arg[0][25] : 0;
  a12=casadi_sq(a12);
  if (res[0]!=0) res[0][20]=a12;
  a12=arg[0]? arg[0][31] : 0;
  a12=casadi_sq(a12);
  if (res[0]!=0) res[0][21]=a12;
  a09=casadi_sq(a09);
  if (res[0]!=0) res[0][22]=a09;
  a09=arg[0]? arg[0][55] : 0;
  a09=casadi_sq(a09);
  if (res[0]!=0) res[0][23]=a09;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][24]=a06;
  a06=arg[0]? arg[0][32] : 0;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][25]=a06;
  a06=arg[0]? arg[0][38] : 0;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][26]=a06;
  a06=arg[0]? arg[0][27] : 0;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][27]=a06;
  a06=arg[0]? arg[0][33] : 0;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][28]=a06;
  a10=casadi_sq(a10);
  if (res[0]!=0) res[0][29]=a10;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][30]=a07;
  a07=arg[0]? arg[0][34] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][31]=a07;
  a07=arg[0]? arg[0][40] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][32]=a07;
  a07=arg[0]? arg[0][29] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][33]=a07;
  a07=arg[0]? arg[0][35] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][34]=a07;
  a11=casadi_sq(a11);
  if (res[0]!=0) res[0][35]=a11;
  a08=casadi_sq(a08);
  if (res[0]!=0) res[0][36]=a08;
  a08=arg[0]? arg[0][36] : 0;
  a08=casadi_sq(a08);
  if (res[0]!=0) res[0][37]=a08;
  a08=arg[0]? arg[0][42] : 0;
  a08=casadi_sq(a08);
  if (res[0]!=0) res[0][38]=a08;
  a01=(1./a01);
  if (res[0]!=0) res[0][39]=a01;
  a15=(1./a15);
  if (res[0]!=0) res[0][40]=a15;
  a03=(1./a03);
  if (res[0]!=0) res[0][41]=a03;
  a03=arg[0]? arg[0][50] : 0;
  a03=(1./a03);
  if (res[0]!=0) res[0][42]=a03;
  a03=arg[0]? arg[0][57] : 0;
  a03=(1./a03);
  if (res[0]!=0) res[0][43]=a03;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void hexa_tilted_paper_lqr_kernel_dynamics_setup_release(int mem) {
}

void hexa_tilted_paper_lqr_kernel_dynamics_setup_incref(void) {
}

void hexa_tilted_paper_lqr_kernel_dynamics_setup_decref(void) {
}

casadi_int hexa_tilted_paper_lqr_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int hexa_tilted_paper_lqr_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real hexa_tilted_paper_lqr_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int hexa_tilted_paper_lqr_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_paper_lqr_kernel_dynamics_fast:(i0[31],i1[6],i2[3],i3[59],i4[44])->(o0[31]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[3]? arg[3][46] : 0;
  a01=arg[0]? arg[0][7] : 0;
  a02=(2.*a01);
  a03=arg[0]? arg[0][8] : 0;
  a02=(a02*a03);
  a04=arg[0]? arg[0][6] : 0;
  a05=(2.*a04);
  a06=arg[0]? arg[0][9] : 0;
  a07=(a05*a06);
  a02=(a02-a07);
  a02=(a00*a02);
  a08=arg[0]? arg[0][13] : 0;
  a09=casadi_sq(a08);
  a10=arg[3]? arg[3][31] : 0;
  a11=(a09*a10);
  a12=(a02*a11);
  a13=arg[0]? arg[0][16] : 0;
  a14=casadi_sq(a13);
  a15=arg[3]? arg[3][28] : 0;
  a16=(a14*a15);
  a17=casadi_sq(a03);
  a17=(2.*a17);
  a18=-1.;
  a19=casadi_sq(a06);
  a19=(2.*a19);
  a18=(a18+a19);
  a19=(a17+a18);
  a19=(a00*a19);
  a20=(a16*a19);
  a21=arg[0]? arg[0][17] : 0;
  a22=casadi_sq(a21);
  a23=arg[3]? arg[3][29] : 0;
  a24=(a22*a23);
  a25=(a24*a19);
  a20=(a20+a25);
  a25=arg[0]? arg[0][18] : 0;
  a26=casadi_sq(a25);
  a27=arg[3]? arg[3][30] : 0;
  a28=(a26*a27);
  a29=(a28*a19);
  a20=(a20+a29);
  a12=(a12-a20);
  a20=arg[0]? arg[0][14] : 0;
  a29=casadi_sq(a20);
  a30=arg[3]? arg[3][32] : 0;
  a31=(a29*a30);
  a32=(a02*a31);
  a12=(a12+a32);
  a32=arg[0]? arg[0][15] : 0;
  a33=casadi_sq(a32);
  a34=arg[3]? arg[3][33] : 0;
  a35=(a33*a34);
  a36=(a02*a35);
  a12=(a12+a36);
  a36=arg[3]? arg[3][34] : 0;
  a37=(a14*a36);
  a38=(a02*a37);
  a12=(a12+a38);
  a38=arg[3]? arg[3][35] : 0;
  a39=(a22*a38);
  a40=(a02*a39);
  a12=(a12+a40);
  a40=arg[3]? arg[3][36] : 0;
  a41=(a26*a40);
  a02=(a02*a41);
  a12=(a12+a02);
  a02=(a05*a03);
  a42=(2.*a01);
  a43=(a42*a06);
  a43=(a02+a43);
  a43=(a00*a43);
  a44=arg[3]? arg[3][37] : 0;
  a45=(a09*a44);
  a46=(a43*a45);
  a12=(a12+a46);
  a46=arg[3]? arg[3][38] : 0;
  a47=(a29*a46);
  a48=(a43*a47);
  a12=(a12+a48);
  a48=arg[3]? arg[3][39] : 0;
  a49=(a33*a48);
  a50=(a43*a49);
  a12=(a12+a50);
  a50=arg[3]? arg[3][40] : 0;
  a51=(a14*a50);
  a52=(a43*a51);
  a12=(a12+a52);
  a52=arg[3]? arg[3][41] : 0;
  a53=(a22*a52);
  a54=(a43*a53);
  a12=(a12+a54);
  a54=arg[3]? arg[3][42] : 0;
  a55=(a26*a54);
  a43=(a43*a55);
  a12=(a12+a43);
  a43=arg[3]? arg[3][25] : 0;
  a56=(a09*a43);
  a57=(a19*a56);
  a12=(a12-a57);
  a57=arg[3]? arg[3][26] : 0;
  a58=(a29*a57);
  a59=(a19*a58);
  a12=(a12-a59);
  a59=arg[3]? arg[3][27] : 0;
  a60=(a33*a59);
  a19=(a19*a60);
  a12=(a12-a19);
  a19=arg[4]? arg[4][39] : 0;
  a12=(a12*a19);
  if (res[0]!=0) res[0][3]=a12;
  a42=(a42*a03);
  a07=(a07+a42);
  a07=(a00*a07);
  a42=(a16*a07);
  a12=(a24*a07);
  a42=(a42+a12);
  a12=(a28*a07);
  a42=(a42+a12);
  a12=casadi_sq(a01);
  a12=(2.*a12);
  a18=(a18+a12);
  a18=(a00*a18);
  a61=(a11*a18);
  a42=(a42-a61);
  a61=(a31*a18);
  a42=(a42-a61);
  a61=(a35*a18);
  a42=(a42-a61);
  a61=(a37*a18);
  a42=(a42-a61);
  a61=(a39*a18);
  a42=(a42-a61);
  a18=(a41*a18);
  a42=(a42-a18);
  a18=(2.*a03);
  a18=(a18*a06);
  a05=(a05*a01);
  a61=(a18-a05);
  a61=(a00*a61);
  a62=(a45*a61);
  a42=(a42+a62);
  a62=(a47*a61);
  a42=(a42+a62);
  a62=(a49*a61);
  a42=(a42+a62);
  a62=(a51*a61);
  a42=(a42+a62);
  a62=(a53*a61);
  a42=(a42+a62);
  a61=(a55*a61);
  a42=(a42+a61);
  a61=(a07*a56);
  a42=(a42+a61);
  a61=(a07*a58);
  a42=(a42+a61);
  a07=(a07*a60);
  a42=(a42+a07);
  a42=(a42*a19);
  if (res[0]!=0) res[0][4]=a42;
  a42=(2.*a01);
  a42=(a42*a06);
  a42=(a42-a02);
  a42=(a00*a42);
  a02=(a16*a42);
  a07=(a24*a42);
  a02=(a02+a07);
  a07=(a28*a42);
  a02=(a02+a07);
  a05=(a05+a18);
  a05=(a00*a05);
  a18=(a11*a05);
  a02=(a02+a18);
  a18=(a31*a05);
  a02=(a02+a18);
  a18=(a35*a05);
  a02=(a02+a18);
  a18=(a37*a05);
  a02=(a02+a18);
  a18=(a39*a05);
  a02=(a02+a18);
  a05=(a41*a05);
  a02=(a02+a05);
  a05=1.;
  a05=(a05-a17);
  a05=(a05-a12);
  a05=(a00*a05);
  a12=(a45*a05);
  a02=(a02+a12);
  a12=(a47*a05);
  a02=(a02+a12);
  a12=(a49*a05);
  a02=(a02+a12);
  a12=(a51*a05);
  a02=(a02+a12);
  a12=(a53*a05);
  a02=(a02+a12);
  a05=(a55*a05);
  a02=(a02+a05);
  a05=(a42*a56);
  a02=(a02+a05);
  a05=(a42*a58);
  a02=(a02+a05);
  a42=(a42*a60);
  a02=(a02+a42);
  a42=arg[4]? arg[4][0] : 0;
  a02=(a02-a42);
  a02=(a02*a19);
  if (res[0]!=0) res[0][5]=a02;
  a02=5.0000000000000000e-01;
  a19=arg[0]? arg[0][10] : 0;
  a42=(a02*a19);
  a05=(a42*a01);
  a12=(a02*a03);
  a17=arg[0]? arg[0][11] : 0;
  a18=(a12*a17);
  a05=(a05+a18);
  a18=(a02*a06);
  a07=arg[0]? arg[0][12] : 0;
  a61=(a18*a07);
  a05=(a05+a61);
  a05=(-a05);
  if (res[0]!=0) res[0][6]=a05;
  a05=(a42*a04);
  a12=(a12*a07);
  a05=(a05+a12);
  a18=(a18*a17);
  a05=(a05-a18);
  if (res[0]!=0) res[0][7]=a05;
  a06=(a42*a06);
  a04=(a02*a04);
  a05=(a04*a17);
  a06=(a06+a05);
  a02=(a02*a01);
  a01=(a02*a07);
  a06=(a06-a01);
  if (res[0]!=0) res[0][8]=a06;
  a04=(a04*a07);
  a02=(a02*a17);
  a04=(a04+a02);
  a42=(a42*a03);
  a04=(a04-a42);
  if (res[0]!=0) res[0][9]=a04;
  a04=arg[4]? arg[4][7] : 0;
  a42=arg[3]? arg[3][47] : 0;
  a03=(a29*a42);
  a02=(a03*a46);
  a06=(a14*a42);
  a01=(a06*a50);
  a02=(a02+a01);
  a01=(a26*a42);
  a05=(a01*a54);
  a02=(a02+a05);
  a11=(a11*a00);
  a05=arg[3]? arg[3][7] : 0;
  a18=(a11*a05);
  a02=(a02+a18);
  a18=(a30*a20);
  a12=arg[3]? arg[3][48] : 0;
  a61=(a12*a19);
  a62=(a18*a61);
  a02=(a02+a62);
  a31=(a31*a00);
  a62=arg[3]? arg[3][8] : 0;
  a63=(a31*a62);
  a02=(a02+a63);
  a35=(a35*a00);
  a63=arg[3]? arg[3][9] : 0;
  a64=(a35*a63);
  a02=(a02+a64);
  a64=(a36*a13);
  a65=(a64*a61);
  a02=(a02+a65);
  a37=(a37*a00);
  a65=arg[3]? arg[3][10] : 0;
  a66=(a37*a65);
  a02=(a02+a66);
  a39=(a39*a00);
  a66=arg[3]? arg[3][11] : 0;
  a67=(a39*a66);
  a02=(a02+a67);
  a67=(a40*a25);
  a68=(a67*a61);
  a02=(a02+a68);
  a41=(a41*a00);
  a68=arg[3]? arg[3][12] : 0;
  a69=(a41*a68);
  a02=(a02+a69);
  a69=(a12*a17);
  a70=(a69*a08);
  a71=(a70*a43);
  a02=(a02+a71);
  a71=(a69*a32);
  a72=(a71*a59);
  a02=(a02+a72);
  a72=(a69*a21);
  a73=(a72*a23);
  a02=(a02+a73);
  a73=arg[3]? arg[3][1] : 0;
  a73=(a73*a19);
  a74=arg[3]? arg[3][4] : 0;
  a75=(a74*a17);
  a73=(a73+a75);
  a75=arg[3]? arg[3][5] : 0;
  a76=(a75*a07);
  a73=(a73+a76);
  a76=(a73*a17);
  a02=(a02+a76);
  a76=arg[4]? arg[4][1] : 0;
  a16=(a16*a76);
  a02=(a02-a16);
  a16=arg[4]? arg[4][2] : 0;
  a24=(a24*a16);
  a02=(a02-a24);
  a24=arg[4]? arg[4][3] : 0;
  a28=(a28*a24);
  a02=(a02-a28);
  a28=arg[4]? arg[4][4] : 0;
  a56=(a56*a28);
  a02=(a02-a56);
  a74=(a74*a19);
  a56=arg[3]? arg[3][2] : 0;
  a56=(a56*a17);
  a74=(a74+a56);
  a56=arg[3]? arg[3][6] : 0;
  a77=(a56*a07);
  a74=(a74+a77);
  a77=(a74*a19);
  a02=(a02-a77);
  a77=(a09*a42);
  a78=(a77*a44);
  a02=(a02-a78);
  a78=(a33*a42);
  a79=(a78*a48);
  a02=(a02-a79);
  a79=(a22*a42);
  a80=(a79*a52);
  a02=(a02-a80);
  a80=(a10*a08);
  a81=(a80*a61);
  a02=(a02-a81);
  a81=(a34*a32);
  a82=(a81*a61);
  a02=(a02-a82);
  a82=(a38*a21);
  a83=(a82*a61);
  a02=(a02-a83);
  a83=(a69*a20);
  a84=(a83*a57);
  a02=(a02-a84);
  a84=arg[4]? arg[4][5] : 0;
  a58=(a84*a58);
  a02=(a02-a58);
  a58=arg[4]? arg[4][6] : 0;
  a60=(a58*a60);
  a02=(a02-a60);
  a60=(a69*a13);
  a85=(a60*a15);
  a02=(a02-a85);
  a69=(a69*a25);
  a85=(a69*a27);
  a02=(a02-a85);
  a85=(a04*a02);
  a86=arg[4]? arg[4][14] : 0;
  a75=(a75*a19);
  a56=(a56*a17);
  a75=(a75+a56);
  a56=arg[3]? arg[3][3] : 0;
  a56=(a56*a07);
  a75=(a75+a56);
  a56=(a75*a19);
  a10=(a77*a10);
  a56=(a56-a10);
  a34=(a78*a34);
  a56=(a56-a34);
  a38=(a79*a38);
  a56=(a56-a38);
  a73=(a73*a07);
  a56=(a56-a73);
  a36=(a14*a36);
  a36=(a36*a42);
  a56=(a56+a36);
  a40=(a26*a40);
  a40=(a40*a42);
  a56=(a56+a40);
  a30=(a29*a30);
  a30=(a30*a42);
  a56=(a56+a30);
  a30=(a45*a00);
  a30=(a30*a05);
  a56=(a56-a30);
  a30=(a47*a00);
  a30=(a30*a62);
  a56=(a56-a30);
  a30=(a49*a00);
  a30=(a30*a63);
  a56=(a56-a30);
  a30=(a51*a00);
  a30=(a30*a65);
  a56=(a56-a30);
  a30=(a53*a00);
  a30=(a30*a66);
  a56=(a56-a30);
  a30=(a55*a00);
  a30=(a30*a68);
  a56=(a56-a30);
  a12=(a12*a07);
  a30=(a12*a43);
  a30=(a30*a08);
  a56=(a56-a30);
  a30=(a12*a59);
  a30=(a30*a32);
  a56=(a56-a30);
  a30=(a12*a23);
  a30=(a30*a21);
  a56=(a56-a30);
  a30=(a61*a46);
  a30=(a30*a20);
  a56=(a56-a30);
  a30=(a61*a50);
  a30=(a30*a13);
  a56=(a56-a30);
  a61=(a61*a54);
  a61=(a61*a25);
  a56=(a56-a61);
  a61=(a14*a15);
  a61=(a61*a00);
  a30=arg[3]? arg[3][22] : 0;
  a61=(a61*a30);
  a56=(a56+a61);
  a61=(a22*a23);
  a61=(a61*a00);
  a68=arg[3]? arg[3][23] : 0;
  a61=(a61*a68);
  a56=(a56+a61);
  a61=(a26*a27);
  a61=(a61*a00);
  a66=arg[3]? arg[3][24] : 0;
  a61=(a61*a66);
  a56=(a56+a61);
  a61=(a09*a43);
  a61=(a61*a00);
  a65=arg[3]? arg[3][19] : 0;
  a61=(a61*a65);
  a56=(a56+a61);
  a61=(a29*a57);
  a61=(a61*a00);
  a63=arg[3]? arg[3][20] : 0;
  a61=(a61*a63);
  a56=(a56+a61);
  a61=(a33*a59);
  a61=(a61*a00);
  a00=arg[3]? arg[3][21] : 0;
  a61=(a61*a00);
  a56=(a56+a61);
  a61=arg[4]? arg[4][8] : 0;
  a61=(a61*a20);
  a61=(a61*a07);
  a56=(a56+a61);
  a61=arg[4]? arg[4][9] : 0;
  a61=(a61*a13);
  a61=(a61*a07);
  a56=(a56+a61);
  a61=arg[4]? arg[4][10] : 0;
  a61=(a61*a25);
  a61=(a61*a07);
  a56=(a56+a61);
  a61=arg[4]? arg[4][11] : 0;
  a61=(a61*a08);
  a61=(a61*a19);
  a56=(a56+a61);
  a61=arg[4]? arg[4][12] : 0;
  a61=(a61*a32);
  a61=(a61*a19);
  a56=(a56+a61);
  a61=arg[4]? arg[4][13] : 0;
  a61=(a61*a21);
  a61=(a61*a19);
  a56=(a56+a61);
  a61=(a86*a56);
  a85=(a85+a61);
  a45=(a45*a28);
  a47=(a47*a84);
  a45=(a45+a47);
  a49=(a49*a58);
  a45=(a45+a49);
  a51=(a51*a76);
  a45=(a45+a51);
  a53=(a53*a16);
  a45=(a45+a53);
  a55=(a55*a24);
  a45=(a45+a55);
  a74=(a74*a07);
  a45=(a45+a74);
  a57=(a03*a57);
  a45=(a45+a57);
  a15=(a06*a15);
  a45=(a45+a15);
  a27=(a01*a27);
  a45=(a45+a27);
  a80=(a12*a80);
  a45=(a45+a80);
  a81=(a12*a81);
  a45=(a45+a81);
  a82=(a12*a82);
  a45=(a45+a82);
  a83=(a83*a46);
  a45=(a45+a83);
  a60=(a60*a50);
  a45=(a45+a60);
  a69=(a69*a54);
  a45=(a45+a69);
  a75=(a75*a17);
  a45=(a45-a75);
  a43=(a77*a43);
  a45=(a45-a43);
  a59=(a78*a59);
  a45=(a45-a59);
  a23=(a79*a23);
  a45=(a45-a23);
  a18=(a12*a18);
  a45=(a45-a18);
  a64=(a12*a64);
  a45=(a45-a64);
  a12=(a12*a67);
  a45=(a45-a12);
  a11=(a11*a65);
  a45=(a45-a11);
  a31=(a31*a63);
  a45=(a45-a31);
  a35=(a35*a00);
  a45=(a45-a35);
  a37=(a37*a30);
  a45=(a45-a37);
  a39=(a39*a68);
  a45=(a45-a39);
  a41=(a41*a66);
  a45=(a45-a41);
  a70=(a70*a44);
  a45=(a45-a70);
  a71=(a71*a48);
  a45=(a45-a71);
  a72=(a72*a52);
  a45=(a45-a72);
  a72=arg[4]? arg[4][15] : 0;
  a72=(a45*a72);
  a85=(a85+a72);
  a72=arg[4]? arg[4][40] : 0;
  a85=(a85*a72);
  if (res[0]!=0) res[0][10]=a85;
  a86=(a45*a86);
  a85=arg[4]? arg[4][17] : 0;
  a52=(a02*a85);
  a86=(a86+a52);
  a52=arg[4]? arg[4][18] : 0;
  a52=(a56*a52);
  a86=(a86+a52);
  a86=(a86*a72);
  if (res[0]!=0) res[0][11]=a86;
  a45=(a45*a04);
  a56=(a56*a85);
  a45=(a45+a56);
  a56=arg[4]? arg[4][19] : 0;
  a02=(a02*a56);
  a45=(a45+a02);
  a45=(a45*a72);
  if (res[0]!=0) res[0][12]=a45;
  a45=arg[0]? arg[0][19] : 0;
  a72=arg[3]? arg[3][52] : 0;
  a02=(a45*a72);
  a56=arg[3]? arg[3][53] : 0;
  a85=(a56*a08);
  a02=(a02-a85);
  a85=arg[4]? arg[4][20] : 0;
  a85=(a77*a85);
  a02=(a02-a85);
  a85=arg[4]? arg[4][21] : 0;
  a85=(a77*a85);
  a02=(a02-a85);
  a85=arg[4]? arg[4][22] : 0;
  a77=(a77*a85);
  a02=(a02-a77);
  a77=arg[3]? arg[3][54] : 0;
  a85=(a77*a08);
  a04=arg[4]? arg[4][23] : 0;
  a09=(a09+a04);
  a09=sqrt(a09);
  a85=(a85/a09);
  a02=(a02-a85);
  a85=arg[4]? arg[4][41] : 0;
  a02=(a02*a85);
  if (res[0]!=0) res[0][13]=a02;
  a02=arg[0]? arg[0][20] : 0;
  a09=(a02*a72);
  a86=(a56*a20);
  a09=(a09-a86);
  a86=arg[4]? arg[4][24] : 0;
  a86=(a03*a86);
  a09=(a09-a86);
  a86=arg[4]? arg[4][25] : 0;
  a86=(a03*a86);
  a09=(a09-a86);
  a86=arg[4]? arg[4][26] : 0;
  a03=(a03*a86);
  a09=(a09-a03);
  a03=(a77*a20);
  a29=(a29+a04);
  a29=sqrt(a29);
  a03=(a03/a29);
  a09=(a09-a03);
  a09=(a09*a85);
  if (res[0]!=0) res[0][14]=a09;
  a09=arg[0]? arg[0][21] : 0;
  a03=(a09*a72);
  a29=(a56*a32);
  a03=(a03-a29);
  a29=arg[4]? arg[4][27] : 0;
  a29=(a78*a29);
  a03=(a03-a29);
  a29=arg[4]? arg[4][28] : 0;
  a29=(a78*a29);
  a03=(a03-a29);
  a29=arg[4]? arg[4][29] : 0;
  a78=(a78*a29);
  a03=(a03-a78);
  a78=(a77*a32);
  a33=(a33+a04);
  a33=sqrt(a33);
  a78=(a78/a33);
  a03=(a03-a78);
  a03=(a03*a85);
  if (res[0]!=0) res[0][15]=a03;
  a03=arg[0]? arg[0][22] : 0;
  a78=(a03*a72);
  a33=(a56*a13);
  a78=(a78-a33);
  a33=arg[4]? arg[4][30] : 0;
  a33=(a06*a33);
  a78=(a78-a33);
  a33=arg[4]? arg[4][31] : 0;
  a33=(a06*a33);
  a78=(a78-a33);
  a33=arg[4]? arg[4][32] : 0;
  a06=(a06*a33);
  a78=(a78-a06);
  a06=(a77*a13);
  a14=(a14+a04);
  a14=sqrt(a14);
  a06=(a06/a14);
  a78=(a78-a06);
  a78=(a78*a85);
  if (res[0]!=0) res[0][16]=a78;
  a78=arg[0]? arg[0][23] : 0;
  a06=(a78*a72);
  a14=(a56*a21);
  a06=(a06-a14);
  a14=arg[4]? arg[4][33] : 0;
  a14=(a79*a14);
  a06=(a06-a14);
  a14=arg[4]? arg[4][34] : 0;
  a14=(a79*a14);
  a06=(a06-a14);
  a14=arg[4]? arg[4][35] : 0;
  a79=(a79*a14);
  a06=(a06-a79);
  a79=(a77*a21);
  a22=(a22+a04);
  a22=sqrt(a22);
  a79=(a79/a22);
  a06=(a06-a79);
  a06=(a06*a85);
  if (res[0]!=0) res[0][17]=a06;
  a06=arg[0]? arg[0][24] : 0;
  a72=(a06*a72);
  a56=(a56*a25);
  a72=(a72-a56);
  a56=arg[4]? arg[4][36] : 0;
  a56=(a01*a56);
  a72=(a72-a56);
  a56=arg[4]? arg[4][37] : 0;
  a56=(a01*a56);
  a72=(a72-a56);
  a56=arg[4]? arg[4][38] : 0;
  a01=(a01*a56);
  a72=(a72-a01);
  a77=(a77*a25);
  a26=(a26+a04);
  a26=sqrt(a26);
  a77=(a77/a26);
  a72=(a72-a77);
  a72=(a72*a85);
  if (res[0]!=0) res[0][18]=a72;
  a72=arg[0]? arg[0][25] : 0;
  a85=arg[3]? arg[3][49] : 0;
  a45=(a85*a45);
  a45=(a72-a45);
  a77=arg[3]? arg[3][51] : 0;
  a08=(a77*a08);
  a45=(a45-a08);
  a08=arg[4]? arg[4][42] : 0;
  a45=(a45*a08);
  if (res[0]!=0) res[0][19]=a45;
  a45=arg[0]? arg[0][26] : 0;
  a02=(a85*a02);
  a02=(a45-a02);
  a20=(a77*a20);
  a02=(a02-a20);
  a02=(a02*a08);
  if (res[0]!=0) res[0][20]=a02;
  a02=arg[0]? arg[0][27] : 0;
  a09=(a85*a09);
  a09=(a02-a09);
  a32=(a77*a32);
  a09=(a09-a32);
  a09=(a09*a08);
  if (res[0]!=0) res[0][21]=a09;
  a09=arg[0]? arg[0][28] : 0;
  a03=(a85*a03);
  a03=(a09-a03);
  a13=(a77*a13);
  a03=(a03-a13);
  a03=(a03*a08);
  if (res[0]!=0) res[0][22]=a03;
  a03=arg[0]? arg[0][29] : 0;
  a78=(a85*a78);
  a78=(a03-a78);
  a21=(a77*a21);
  a78=(a78-a21);
  a78=(a78*a08);
  if (res[0]!=0) res[0][23]=a78;
  a78=arg[0]? arg[0][30] : 0;
  a85=(a85*a06);
  a85=(a78-a85);
  a77=(a77*a25);
  a85=(a85-a77);
  a85=(a85*a08);
  if (res[0]!=0) res[0][24]=a85;
  a85=arg[3]? arg[3][56] : 0;
  a08=arg[1]? arg[1][0] : 0;
  a08=(a85*a08);
  a08=(a08-a72);
  a72=arg[4]? arg[4][43] : 0;
  a08=(a08*a72);
  if (res[0]!=0) res[0][25]=a08;
  a08=arg[1]? arg[1][1] : 0;
  a08=(a85*a08);
  a08=(a08-a45);
  a08=(a08*a72);
  if (res[0]!=0) res[0][26]=a08;
  a08=arg[1]? arg[1][2] : 0;
  a08=(a85*a08);
  a08=(a08-a02);
  a08=(a08*a72);
  if (res[0]!=0) res[0][27]=a08;
  a08=arg[1]? arg[1][3] : 0;
  a08=(a85*a08);
  a08=(a08-a09);
  a08=(a08*a72);
  if (res[0]!=0) res[0][28]=a08;
  a08=arg[1]? arg[1][4] : 0;
  a08=(a85*a08);
  a08=(a08-a03);
  a08=(a08*a72);
  if (res[0]!=0) res[0][29]=a08;
  a08=arg[1]? arg[1][5] : 0;
  a85=(a85*a08);
  a85=(a85-a78);
  a85=(a85*a72);
  if (res[0]!=0) res[0][30]=a85;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_dynamics_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_dynamics_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_dynamics_fast_checkout(void) {
  return 0;
}

void hexa_tilted_paper_lqr_kernel_dynamics_fast_release(int mem) {
}

void hexa_tilted_paper_lqr_kernel_dynamics_fast_incref(void) {
}

void hexa_tilted_paper_lqr_kernel_dynamics_fast_decref(void) {
}

casadi_int hexa_tilted_paper_lqr_kernel_dynamics_fast_n_in(void) { return 5;}

casadi_int hexa_tilted_paper_lqr_kernel_dynamics_fast_n_out(void) { return 1;}

casadi_real hexa_tilted_paper_lqr_kernel_dynamics_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_dynamics_fast_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_dynamics_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_dynamics_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s6;
    case 2: return casadi_s8;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_dynamics_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_tilted_paper_lqr_kernel_dynamics_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_dynamics_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_paper_lqr_kernel_controller_setup:(i0[59],i1[231],i2)->(o0[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0;
  a0=arg[1]? arg[1][229] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[1]? arg[1][228] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[1]? arg[1][230] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][2]=a0;
  a0=5.0000000000000000e-01;
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_controller_setup_checkout(void) {
  return 0;
}

void hexa_tilted_paper_lqr_kernel_controller_setup_release(int mem) {
}

void hexa_tilted_paper_lqr_kernel_controller_setup_incref(void) {
}

void hexa_tilted_paper_lqr_kernel_controller_setup_decref(void) {
}

casadi_int hexa_tilted_paper_lqr_kernel_controller_setup_n_in(void) { return 3;}

casadi_int hexa_tilted_paper_lqr_kernel_controller_setup_n_out(void) { return 1;}

casadi_real hexa_tilted_paper_lqr_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int hexa_tilted_paper_lqr_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_paper_lqr_kernel_controller_fast:(i0[31],i1[4],i2[14],i3[59],i4[231],i5,i6[4])->(o0[6],o1[4]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=arg[4]? arg[4][204] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[2]? arg[2][12] : 0;
  a03=arg[6]? arg[6][3] : 0;
  a02=(a02*a03);
  a03=cos(a02);
  a04=casadi_sq(a03);
  a02=sin(a02);
  a05=casadi_sq(a02);
  a04=(a04-a05);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[2]? arg[2][0] : 0;
  a05=(a05-a06);
  a06=(a04*a05);
  a07=(2.*a03);
  a07=(a07*a02);
  a08=arg[0]? arg[0][1] : 0;
  a09=arg[2]? arg[2][1] : 0;
  a08=(a08-a09);
  a09=(a07*a08);
  a06=(a06+a09);
  a01=(a01*a06);
  a09=arg[4]? arg[4][1] : 0;
  a08=(a04*a08);
  a05=(a07*a05);
  a08=(a08-a05);
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][2] : 0;
  a05=arg[0]? arg[0][2] : 0;
  a10=arg[2]? arg[2][2] : 0;
  a05=(a05-a10);
  a09=(a09*a05);
  a10=arg[4]? arg[4][3] : 0;
  a11=arg[0]? arg[0][3] : 0;
  a12=arg[2]? arg[2][3] : 0;
  a11=(a11-a12);
  a12=(a04*a11);
  a13=arg[0]? arg[0][4] : 0;
  a14=arg[2]? arg[2][4] : 0;
  a13=(a13-a14);
  a14=(a07*a13);
  a12=(a12+a14);
  a10=(a10*a12);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][4] : 0;
  a04=(a04*a13);
  a07=(a07*a11);
  a04=(a04-a07);
  a09=(a09*a04);
  a07=arg[4]? arg[4][5] : 0;
  a11=arg[0]? arg[0][5] : 0;
  a13=arg[2]? arg[2][5] : 0;
  a11=(a11-a13);
  a07=(a07*a11);
  a09=(a09+a07);
  a07=arg[4]? arg[4][6] : 0;
  a13=arg[0]? arg[0][6] : 0;
  a10=(a03*a13);
  a14=arg[0]? arg[0][9] : 0;
  a15=(a02*a14);
  a10=(a10+a15);
  a15=0.;
  a10=(a10<a15);
  a16=-1.;
  a16=(a10?a16:0);
  a10=(!a10);
  a17=1.;
  a10=(a10?a17:0);
  a16=(a16+a10);
  a16=(2.*a16);
  a10=arg[0]? arg[0][7] : 0;
  a18=(a03*a10);
  a19=arg[0]? arg[0][8] : 0;
  a20=(a02*a19);
  a18=(a18+a20);
  a18=(a16*a18);
  a07=(a07*a18);
  a20=arg[4]? arg[4][7] : 0;
  a19=(a03*a19);
  a10=(a02*a10);
  a19=(a19-a10);
  a19=(a16*a19);
  a20=(a20*a19);
  a07=(a07+a20);
  a09=(a09+a07);
  a01=(a01+a09);
  a09=arg[4]? arg[4][8] : 0;
  a03=(a03*a14);
  a02=(a02*a13);
  a03=(a03-a02);
  a16=(a16*a03);
  a09=(a09*a16);
  a03=arg[4]? arg[4][9] : 0;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03*a02);
  a09=(a09+a03);
  a03=arg[4]? arg[4][10] : 0;
  a13=arg[0]? arg[0][11] : 0;
  a03=(a03*a13);
  a14=arg[4]? arg[4][11] : 0;
  a07=arg[0]? arg[0][12] : 0;
  a14=(a14*a07);
  a03=(a03+a14);
  a09=(a09+a03);
  a03=arg[4]? arg[4][12] : 0;
  a14=arg[0]? arg[0][13] : 0;
  a20=arg[4]? arg[4][210] : 0;
  a14=(a14-a20);
  a03=(a03*a14);
  a20=arg[4]? arg[4][13] : 0;
  a10=arg[0]? arg[0][14] : 0;
  a21=arg[4]? arg[4][211] : 0;
  a10=(a10-a21);
  a20=(a20*a10);
  a03=(a03+a20);
  a20=arg[4]? arg[4][14] : 0;
  a21=arg[0]? arg[0][15] : 0;
  a22=arg[4]? arg[4][212] : 0;
  a21=(a21-a22);
  a20=(a20*a21);
  a22=arg[4]? arg[4][15] : 0;
  a23=arg[0]? arg[0][16] : 0;
  a24=arg[4]? arg[4][213] : 0;
  a23=(a23-a24);
  a22=(a22*a23);
  a24=arg[4]? arg[4][16] : 0;
  a25=arg[0]? arg[0][17] : 0;
  a26=arg[4]? arg[4][214] : 0;
  a25=(a25-a26);
  a24=(a24*a25);
  a22=(a22+a24);
  a20=(a20+a22);
  a03=(a03+a20);
  a09=(a09+a03);
  a01=(a01+a09);
  a09=arg[4]? arg[4][17] : 0;
  a03=arg[0]? arg[0][18] : 0;
  a20=arg[4]? arg[4][215] : 0;
  a03=(a03-a20);
  a09=(a09*a03);
  a20=arg[4]? arg[4][18] : 0;
  a22=arg[0]? arg[0][19] : 0;
  a24=arg[4]? arg[4][216] : 0;
  a22=(a22-a24);
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][19] : 0;
  a24=arg[0]? arg[0][20] : 0;
  a26=arg[4]? arg[4][217] : 0;
  a24=(a24-a26);
  a20=(a20*a24);
  a26=arg[4]? arg[4][20] : 0;
  a27=arg[0]? arg[0][21] : 0;
  a28=arg[4]? arg[4][218] : 0;
  a27=(a27-a28);
  a26=(a26*a27);
  a20=(a20+a26);
  a09=(a09+a20);
  a20=arg[4]? arg[4][21] : 0;
  a26=arg[0]? arg[0][22] : 0;
  a28=arg[4]? arg[4][219] : 0;
  a26=(a26-a28);
  a20=(a20*a26);
  a28=arg[4]? arg[4][22] : 0;
  a29=arg[0]? arg[0][23] : 0;
  a30=arg[4]? arg[4][220] : 0;
  a29=(a29-a30);
  a28=(a28*a29);
  a20=(a20+a28);
  a28=arg[4]? arg[4][23] : 0;
  a30=arg[0]? arg[0][24] : 0;
  a31=arg[4]? arg[4][221] : 0;
  a30=(a30-a31);
  a28=(a28*a30);
  a31=arg[4]? arg[4][24] : 0;
  a32=arg[0]? arg[0][25] : 0;
  a33=arg[4]? arg[4][222] : 0;
  a32=(a32-a33);
  a31=(a31*a32);
  a28=(a28+a31);
  a20=(a20+a28);
  a09=(a09+a20);
  a20=arg[4]? arg[4][25] : 0;
  a28=arg[0]? arg[0][26] : 0;
  a31=arg[4]? arg[4][223] : 0;
  a28=(a28-a31);
  a20=(a20*a28);
  a31=arg[4]? arg[4][26] : 0;
  a33=arg[0]? arg[0][27] : 0;
  a34=arg[4]? arg[4][224] : 0;
  a33=(a33-a34);
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][27] : 0;
  a34=arg[0]? arg[0][28] : 0;
  a35=arg[4]? arg[4][225] : 0;
  a34=(a34-a35);
  a31=(a31*a34);
  a35=arg[4]? arg[4][28] : 0;
  a36=arg[0]? arg[0][29] : 0;
  a37=arg[4]? arg[4][226] : 0;
  a36=(a36-a37);
  a35=(a35*a36);
  a31=(a31+a35);
  a20=(a20+a31);
  a31=arg[4]? arg[4][29] : 0;
  a35=arg[0]? arg[0][30] : 0;
  a37=arg[4]? arg[4][227] : 0;
  a35=(a35-a37);
  a31=(a31*a35);
  a37=arg[4]? arg[4][30] : 0;
  a38=arg[1]? arg[1][0] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][31] : 0;
  a39=arg[1]? arg[1][1] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][32] : 0;
  a41=arg[1]? arg[1][2] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][33] : 0;
  a43=arg[1]? arg[1][3] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][205] : 0;
  a01=arg[4]? arg[4][34] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][35] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][36] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][37] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][38] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][39] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][40] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][41] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][42] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][43] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][44] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][45] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][46] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][47] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][48] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][49] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][50] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][51] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][52] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][53] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][54] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][55] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][56] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][57] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][58] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][59] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][60] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][61] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][62] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][63] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][64] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][65] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][66] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][67] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][206] : 0;
  a01=arg[4]? arg[4][68] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][69] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][70] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][71] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][72] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][73] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][74] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][75] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][76] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][77] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][78] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][79] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][80] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][81] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][82] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][83] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][84] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][85] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][86] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][87] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][88] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][89] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][90] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][91] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][92] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][93] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][94] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][95] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][96] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][97] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][98] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][99] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][100] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][101] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[4]? arg[4][207] : 0;
  a01=arg[4]? arg[4][102] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][103] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][104] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][105] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][106] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][107] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][108] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][109] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][110] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][111] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][112] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][113] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][114] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][115] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][116] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][117] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][118] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][119] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][120] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][121] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][122] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][123] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][124] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][125] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][126] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][127] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][128] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][129] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][130] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][131] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][132] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][133] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][134] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][135] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][3]=a00;
  a00=arg[4]? arg[4][208] : 0;
  a01=arg[4]? arg[4][136] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][137] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][138] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][139] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][140] : 0;
  a09=(a09*a04);
  a20=arg[4]? arg[4][141] : 0;
  a20=(a20*a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][142] : 0;
  a20=(a20*a18);
  a31=arg[4]? arg[4][143] : 0;
  a31=(a31*a19);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][144] : 0;
  a09=(a09*a16);
  a20=arg[4]? arg[4][145] : 0;
  a20=(a20*a02);
  a09=(a09+a20);
  a20=arg[4]? arg[4][146] : 0;
  a20=(a20*a13);
  a31=arg[4]? arg[4][147] : 0;
  a31=(a31*a07);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][148] : 0;
  a20=(a20*a14);
  a31=arg[4]? arg[4][149] : 0;
  a31=(a31*a10);
  a20=(a20+a31);
  a31=arg[4]? arg[4][150] : 0;
  a31=(a31*a21);
  a37=arg[4]? arg[4][151] : 0;
  a37=(a37*a23);
  a40=arg[4]? arg[4][152] : 0;
  a40=(a40*a25);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][153] : 0;
  a09=(a09*a03);
  a20=arg[4]? arg[4][154] : 0;
  a20=(a20*a22);
  a09=(a09+a20);
  a20=arg[4]? arg[4][155] : 0;
  a20=(a20*a24);
  a31=arg[4]? arg[4][156] : 0;
  a31=(a31*a27);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][157] : 0;
  a20=(a20*a26);
  a31=arg[4]? arg[4][158] : 0;
  a31=(a31*a29);
  a20=(a20+a31);
  a31=arg[4]? arg[4][159] : 0;
  a31=(a31*a30);
  a37=arg[4]? arg[4][160] : 0;
  a37=(a37*a32);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a20=arg[4]? arg[4][161] : 0;
  a20=(a20*a28);
  a31=arg[4]? arg[4][162] : 0;
  a31=(a31*a33);
  a20=(a20+a31);
  a31=arg[4]? arg[4][163] : 0;
  a31=(a31*a34);
  a37=arg[4]? arg[4][164] : 0;
  a37=(a37*a36);
  a31=(a31+a37);
  a20=(a20+a31);
  a31=arg[4]? arg[4][165] : 0;
  a31=(a31*a35);
  a37=arg[4]? arg[4][166] : 0;
  a37=(a37*a38);
  a31=(a31+a37);
  a37=arg[4]? arg[4][167] : 0;
  a37=(a37*a39);
  a40=arg[4]? arg[4][168] : 0;
  a40=(a40*a41);
  a42=arg[4]? arg[4][169] : 0;
  a42=(a42*a43);
  a40=(a40+a42);
  a37=(a37+a40);
  a31=(a31+a37);
  a20=(a20+a31);
  a09=(a09+a20);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][4]=a00;
  a00=arg[4]? arg[4][209] : 0;
  a01=arg[4]? arg[4][170] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][171] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][172] : 0;
  a09=(a09*a05);
  a20=arg[4]? arg[4][173] : 0;
  a20=(a20*a12);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][174] : 0;
  a09=(a09*a04);
  a04=arg[4]? arg[4][175] : 0;
  a04=(a04*a11);
  a09=(a09+a04);
  a04=arg[4]? arg[4][176] : 0;
  a04=(a04*a18);
  a18=arg[4]? arg[4][177] : 0;
  a18=(a18*a19);
  a04=(a04+a18);
  a09=(a09+a04);
  a01=(a01+a09);
  a09=arg[4]? arg[4][178] : 0;
  a09=(a09*a16);
  a04=arg[4]? arg[4][179] : 0;
  a04=(a04*a02);
  a09=(a09+a04);
  a04=arg[4]? arg[4][180] : 0;
  a04=(a04*a13);
  a13=arg[4]? arg[4][181] : 0;
  a13=(a13*a07);
  a04=(a04+a13);
  a09=(a09+a04);
  a04=arg[4]? arg[4][182] : 0;
  a04=(a04*a14);
  a14=arg[4]? arg[4][183] : 0;
  a14=(a14*a10);
  a04=(a04+a14);
  a14=arg[4]? arg[4][184] : 0;
  a14=(a14*a21);
  a21=arg[4]? arg[4][185] : 0;
  a21=(a21*a23);
  a23=arg[4]? arg[4][186] : 0;
  a23=(a23*a25);
  a21=(a21+a23);
  a14=(a14+a21);
  a04=(a04+a14);
  a09=(a09+a04);
  a01=(a01+a09);
  a09=arg[4]? arg[4][187] : 0;
  a09=(a09*a03);
  a03=arg[4]? arg[4][188] : 0;
  a03=(a03*a22);
  a09=(a09+a03);
  a03=arg[4]? arg[4][189] : 0;
  a03=(a03*a24);
  a24=arg[4]? arg[4][190] : 0;
  a24=(a24*a27);
  a03=(a03+a24);
  a09=(a09+a03);
  a03=arg[4]? arg[4][191] : 0;
  a03=(a03*a26);
  a26=arg[4]? arg[4][192] : 0;
  a26=(a26*a29);
  a03=(a03+a26);
  a26=arg[4]? arg[4][193] : 0;
  a26=(a26*a30);
  a30=arg[4]? arg[4][194] : 0;
  a30=(a30*a32);
  a26=(a26+a30);
  a03=(a03+a26);
  a09=(a09+a03);
  a03=arg[4]? arg[4][195] : 0;
  a03=(a03*a28);
  a28=arg[4]? arg[4][196] : 0;
  a28=(a28*a33);
  a03=(a03+a28);
  a28=arg[4]? arg[4][197] : 0;
  a28=(a28*a34);
  a34=arg[4]? arg[4][198] : 0;
  a34=(a34*a36);
  a28=(a28+a34);
  a03=(a03+a28);
  a28=arg[4]? arg[4][199] : 0;
  a28=(a28*a35);
  a35=arg[4]? arg[4][200] : 0;
  a35=(a35*a38);
  a28=(a28+a35);
  a35=arg[4]? arg[4][201] : 0;
  a35=(a35*a39);
  a34=arg[4]? arg[4][202] : 0;
  a34=(a34*a41);
  a36=arg[4]? arg[4][203] : 0;
  a36=(a36*a43);
  a34=(a34+a36);
  a35=(a35+a34);
  a28=(a28+a35);
  a03=(a03+a28);
  a09=(a09+a03);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][5]=a00;
  a00=arg[6]? arg[6][0] : 0;
  a06=casadi_fmax(a06,a00);
  a17=arg[4]? arg[4][229] : 0;
  a06=casadi_fmin(a06,a17);
  a15=arg[5]? arg[5][0] : 0;
  a06=(a06*a15);
  a38=(a38+a06);
  a06=arg[6]? arg[6][1] : 0;
  a38=casadi_fmax(a38,a06);
  a01=arg[4]? arg[4][228] : 0;
  a38=casadi_fmin(a38,a01);
  if (res[1]!=0) res[1][0]=a38;
  a08=casadi_fmax(a08,a00);
  a08=casadi_fmin(a08,a17);
  a08=(a08*a15);
  a39=(a39+a08);
  a39=casadi_fmax(a39,a06);
  a39=casadi_fmin(a39,a01);
  if (res[1]!=0) res[1][1]=a39;
  a05=casadi_fmax(a05,a00);
  a05=casadi_fmin(a05,a17);
  a05=(a05*a15);
  a41=(a41+a05);
  a41=casadi_fmax(a41,a06);
  a41=casadi_fmin(a41,a01);
  if (res[1]!=0) res[1][2]=a41;
  a41=arg[6]? arg[6][2] : 0;
  a16=casadi_fmax(a16,a41);
  a41=arg[4]? arg[4][230] : 0;
  a16=casadi_fmin(a16,a41);
  a16=(a16*a15);
  a43=(a43+a16);
  a43=casadi_fmax(a43,a06);
  a43=casadi_fmin(a43,a01);
  if (res[1]!=0) res[1][3]=a43;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_controller_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_controller_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  arg[5] = i5;
  arg[6] = i6;
  res[0] = o0;
  res[1] = o1;
  return casadi_f5(arg, res, iw, w, mem);
}

int hexa_tilted_paper_lqr_kernel_controller_fast_checkout(void) {
  return 0;
}

void hexa_tilted_paper_lqr_kernel_controller_fast_release(int mem) {
}

void hexa_tilted_paper_lqr_kernel_controller_fast_incref(void) {
}

void hexa_tilted_paper_lqr_kernel_controller_fast_decref(void) {
}

casadi_int hexa_tilted_paper_lqr_kernel_controller_fast_n_in(void) { return 7;}

casadi_int hexa_tilted_paper_lqr_kernel_controller_fast_n_out(void) { return 2;}

casadi_real hexa_tilted_paper_lqr_kernel_controller_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_paper_lqr_kernel_controller_fast_name_in(casadi_int i) {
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

const char* hexa_tilted_paper_lqr_kernel_controller_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_controller_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s5;
    case 6: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_paper_lqr_kernel_controller_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_tilted_paper_lqr_kernel_controller_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_paper_lqr_kernel_controller_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


