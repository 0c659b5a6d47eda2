/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) hexa_tilted_full_lqr_casadi_ ## ID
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
void hexa_tilted_full_lqr_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int hexa_tilted_full_lqr_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int hexa_tilted_full_lqr_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {31, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {59, 1, 1};
static const casadi_int casadi_s4[3] = {231, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {6, 1, 1};
static const casadi_int casadi_s7[3] = {74, 1, 1};
static const casadi_int casadi_s8[3] = {3, 1, 1};

/* hexa_tilted_full_lqr_kernel_controller:(x[31],xc[4],ref[14],p[59],k[231],dt)->(u[6],xc_next[4]) */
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

int hexa_tilted_full_lqr_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_controller_unrolled(const casadi_real* x, const casadi_real* xc, const casadi_real* ref, const casadi_real* p, const casadi_real* k, const casadi_real* dt, casadi_real* u, casadi_real* xc_next, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int hexa_tilted_full_lqr_kernel_controller_checkout(void) {
  return 0;
}

void hexa_tilted_full_lqr_kernel_controller_release(int mem) {
}

void hexa_tilted_full_lqr_kernel_controller_incref(void) {
}

void hexa_tilted_full_lqr_kernel_controller_decref(void) {
}

casadi_int hexa_tilted_full_lqr_kernel_controller_n_in(void) { return 6;}

casadi_int hexa_tilted_full_lqr_kernel_controller_n_out(void) { return 2;}

casadi_real hexa_tilted_full_lqr_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_controller_name_in(casadi_int i) {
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

const char* hexa_tilted_full_lqr_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "xc_next";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* hexa_tilted_full_lqr_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_tilted_full_lqr_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_full_lqr_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_full_lqr_kernel_ground:(x[31])->(x_ground[31]) */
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

int hexa_tilted_full_lqr_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_ground_checkout(void) {
  return 0;
}

void hexa_tilted_full_lqr_kernel_ground_release(int mem) {
}

void hexa_tilted_full_lqr_kernel_ground_incref(void) {
}

void hexa_tilted_full_lqr_kernel_ground_decref(void) {
}

casadi_int hexa_tilted_full_lqr_kernel_ground_n_in(void) { return 1;}

casadi_int hexa_tilted_full_lqr_kernel_ground_n_out(void) { return 1;}

casadi_real hexa_tilted_full_lqr_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_tilted_full_lqr_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_full_lqr_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_full_lqr_kernel_dynamics_setup:(i0[59])->(o0[74]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36;
  a00=arg[0]? arg[0][43] : 0;
  a01=arg[0]? arg[0][7] : 0;
  a01=(a00-a01);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][8] : 0;
  a01=(a00-a01);
  if (res[0]!=0) res[0][1]=a01;
  a01=arg[0]? arg[0][9] : 0;
  a01=(a00-a01);
  if (res[0]!=0) res[0][2]=a01;
  a01=arg[0]? arg[0][10] : 0;
  a01=(a00-a01);
  if (res[0]!=0) res[0][3]=a01;
  a01=arg[0]? arg[0][11] : 0;
  a01=(a00-a01);
  if (res[0]!=0) res[0][4]=a01;
  a01=arg[0]? arg[0][12] : 0;
  a01=(a00-a01);
  if (res[0]!=0) res[0][5]=a01;
  a01=arg[0]? arg[0][3] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=casadi_sq(a00);
  a04=arg[0]? arg[0][44] : 0;
  a05=casadi_sq(a04);
  a06=(a03+a05);
  a06=(a02*a06);
  a01=(a01-a06);
  if (res[0]!=0) res[0][6]=a01;
  a06=arg[0]? arg[0][5] : 0;
  a00=(a00*a02);
  a07=arg[0]? arg[0][45] : 0;
  a08=(a00*a07);
  a06=(a06+a08);
  if (res[0]!=0) res[0][7]=a06;
  a08=arg[0]? arg[0][6] : 0;
  a09=(a04*a07);
  a09=(a09*a02);
  a08=(a08+a09);
  if (res[0]!=0) res[0][8]=a08;
  a09=arg[0]? arg[0][24] : 0;
  a09=(a07-a09);
  if (res[0]!=0) res[0][9]=a09;
  a09=arg[0]? arg[0][1] : 0;
  a10=casadi_sq(a07);
  a05=(a10+a05);
  a05=(a02*a05);
  a09=(a09-a05);
  if (res[0]!=0) res[0][10]=a09;
  a05=arg[0]? arg[0][4] : 0;
  a00=(a00*a04);
  a05=(a05+a00);
  if (res[0]!=0) res[0][11]=a05;
  a00=arg[0]? arg[0][19] : 0;
  a00=(a07-a00);
  if (res[0]!=0) res[0][12]=a00;
  a00=arg[0]? arg[0][20] : 0;
  a00=(a07-a00);
  if (res[0]!=0) res[0][13]=a00;
  a00=arg[0]? arg[0][21] : 0;
  a00=(a07-a00);
  if (res[0]!=0) res[0][14]=a00;
  a00=arg[0]? arg[0][22] : 0;
  a00=(a07-a00);
  if (res[0]!=0) res[0][15]=a00;
  a00=arg[0]? arg[0][23] : 0;
  a07=(a07-a00);
  if (res[0]!=0) res[0][16]=a07;
  a07=(a06*a05);
  a00=(a08*a09);
  a11=(a07-a00);
  if (res[0]!=0) res[0][17]=a11;
  a11=arg[0]? arg[0][2] : 0;
  a10=(a10+a03);
  a10=(a02*a10);
  a11=(a11-a10);
  if (res[0]!=0) res[0][18]=a11;
  a10=arg[0]? arg[0][13] : 0;
  a10=(a04-a10);
  if (res[0]!=0) res[0][19]=a10;
  a10=arg[0]? arg[0][14] : 0;
  a10=(a04-a10);
  if (res[0]!=0) res[0][20]=a10;
  a10=arg[0]? arg[0][15] : 0;
  a10=(a04-a10);
  if (res[0]!=0) res[0][21]=a10;
  a10=arg[0]? arg[0][16] : 0;
  a10=(a04-a10);
  if (res[0]!=0) res[0][22]=a10;
  a10=arg[0]? arg[0][17] : 0;
  a10=(a04-a10);
  if (res[0]!=0) res[0][23]=a10;
  a10=arg[0]? arg[0][18] : 0;
  a04=(a04-a10);
  if (res[0]!=0) res[0][24]=a04;
  a04=(a08*a05);
  a10=(a06*a11);
  a03=(a04-a10);
  if (res[0]!=0) res[0][25]=a03;
  a03=(a11*a09);
  a12=casadi_sq(a05);
  a13=(a03-a12);
  if (res[0]!=0) res[0][26]=a13;
  a13=arg[0]? arg[0][26] : 0;
  a14=casadi_sq(a13);
  if (res[0]!=0) res[0][27]=a14;
  a14=arg[0]? arg[0][32] : 0;
  a15=casadi_sq(a14);
  if (res[0]!=0) res[0][28]=a15;
  a15=arg[0]? arg[0][38] : 0;
  a16=casadi_sq(a15);
  if (res[0]!=0) res[0][29]=a16;
  a16=arg[0]? arg[0][55] : 0;
  a16=casadi_sq(a16);
  if (res[0]!=0) res[0][30]=a16;
  a16=(a04*a13);
  a17=(a07*a14);
  a16=(a16+a17);
  a17=(a03*a15);
  a16=(a16+a17);
  a17=(a10*a13);
  a16=(a16-a17);
  a17=(a12*a15);
  a16=(a16-a17);
  a17=(a00*a14);
  a16=(a16-a17);
  if (res[0]!=0) res[0][31]=a16;
  a16=arg[0]? arg[0][28] : 0;
  a17=casadi_sq(a16);
  if (res[0]!=0) res[0][32]=a17;
  a17=arg[0]? arg[0][34] : 0;
  a18=casadi_sq(a17);
  if (res[0]!=0) res[0][33]=a18;
  a18=arg[0]? arg[0][40] : 0;
  a19=casadi_sq(a18);
  if (res[0]!=0) res[0][34]=a19;
  a19=(a04*a16);
  a20=(a07*a17);
  a19=(a19+a20);
  a20=(a03*a18);
  a19=(a19+a20);
  a20=(a10*a16);
  a19=(a19-a20);
  a20=(a12*a18);
  a19=(a19-a20);
  a20=(a00*a17);
  a19=(a19-a20);
  if (res[0]!=0) res[0][35]=a19;
  a19=arg[0]? arg[0][30] : 0;
  a20=casadi_sq(a19);
  if (res[0]!=0) res[0][36]=a20;
  a20=arg[0]? arg[0][36] : 0;
  a21=casadi_sq(a20);
  if (res[0]!=0) res[0][37]=a21;
  a21=arg[0]? arg[0][42] : 0;
  a22=casadi_sq(a21);
  if (res[0]!=0) res[0][38]=a22;
  a22=(a04*a19);
  a23=(a07*a20);
  a22=(a22+a23);
  a23=(a03*a21);
  a22=(a22+a23);
  a23=(a10*a19);
  a22=(a22-a23);
  a23=(a12*a21);
  a22=(a22-a23);
  a23=(a00*a20);
  a22=(a22-a23);
  if (res[0]!=0) res[0][39]=a22;
  a22=arg[0]? arg[0][25] : 0;
  a23=casadi_sq(a22);
  if (res[0]!=0) res[0][40]=a23;
  a23=arg[0]? arg[0][31] : 0;
  a24=casadi_sq(a23);
  if (res[0]!=0) res[0][41]=a24;
  a24=arg[0]? arg[0][37] : 0;
  a25=casadi_sq(a24);
  if (res[0]!=0) res[0][42]=a25;
  a25=(a12*a24);
  a26=(a04*a22);
  a25=(a25-a26);
  a26=(a07*a23);
  a25=(a25-a26);
  a26=(a03*a24);
  a25=(a25-a26);
  a26=(a06*a11);
  a26=(a26*a22);
  a25=(a25+a26);
  a26=(a08*a09);
  a26=(a26*a23);
  a25=(a25+a26);
  if (res[0]!=0) res[0][43]=a25;
  a25=arg[0]? arg[0][27] : 0;
  a26=casadi_sq(a25);
  if (res[0]!=0) res[0][44]=a26;
  a26=arg[0]? arg[0][33] : 0;
  a27=casadi_sq(a26);
  if (res[0]!=0) res[0][45]=a27;
  a27=arg[0]? arg[0][39] : 0;
  a28=casadi_sq(a27);
  if (res[0]!=0) res[0][46]=a28;
  a28=(a12*a27);
  a29=(a04*a25);
  a28=(a28-a29);
  a29=(a07*a26);
  a28=(a28-a29);
  a29=(a03*a27);
  a28=(a28-a29);
  a29=(a06*a11);
  a29=(a29*a25);
  a28=(a28+a29);
  a29=(a08*a09);
  a29=(a29*a26);
  a28=(a28+a29);
  if (res[0]!=0) res[0][47]=a28;
  a28=arg[0]? arg[0][29] : 0;
  a29=casadi_sq(a28);
  if (res[0]!=0) res[0][48]=a29;
  a29=arg[0]? arg[0][35] : 0;
  a30=casadi_sq(a29);
  if (res[0]!=0) res[0][49]=a30;
  a30=arg[0]? arg[0][41] : 0;
  a31=casadi_sq(a30);
  if (res[0]!=0) res[0][50]=a31;
  a31=(a12*a30);
  a32=(a04*a28);
  a31=(a31-a32);
  a32=(a07*a29);
  a31=(a31-a32);
  a03=(a03*a30);
  a31=(a31-a03);
  a03=(a06*a11);
  a03=(a03*a28);
  a31=(a31+a03);
  a03=(a08*a09);
  a03=(a03*a29);
  a31=(a31+a03);
  if (res[0]!=0) res[0][51]=a31;
  a31=(a01*a11);
  a31=(a31*a09);
  a12=(a01*a12);
  a03=casadi_sq(a06);
  a32=(a03*a11);
  a12=(a12+a32);
  a32=casadi_sq(a08);
  a33=(a32*a09);
  a12=(a12+a33);
  a31=(a31-a12);
  a12=(2.*a06);
  a12=(a12*a08);
  a12=(a12*a05);
  a31=(a31+a12);
  if (res[0]!=0) res[0][52]=a31;
  a12=(a06*a08);
  a33=(a01*a05);
  a34=(a12-a33);
  if (res[0]!=0) res[0][53]=a34;
  a34=(a01*a09);
  a35=(a34-a03);
  if (res[0]!=0) res[0][54]=a35;
  a35=(a03*a23);
  a36=(a33*a22);
  a35=(a35+a36);
  a36=(a00*a24);
  a35=(a35+a36);
  a36=(a07*a24);
  a35=(a35-a36);
  a36=(a12*a22);
  a35=(a35-a36);
  a36=(a34*a23);
  a35=(a35-a36);
  if (res[0]!=0) res[0][55]=a35;
  a35=(a03*a26);
  a36=(a33*a25);
  a35=(a35+a36);
  a36=(a00*a27);
  a35=(a35+a36);
  a36=(a07*a27);
  a35=(a35-a36);
  a36=(a12*a25);
  a35=(a35-a36);
  a36=(a34*a26);
  a35=(a35-a36);
  if (res[0]!=0) res[0][56]=a35;
  a35=(a03*a29);
  a36=(a33*a28);
  a35=(a35+a36);
  a36=(a00*a30);
  a35=(a35+a36);
  a07=(a07*a30);
  a35=(a35-a07);
  a07=(a12*a28);
  a35=(a35-a07);
  a34=(a34*a29);
  a35=(a35-a34);
  if (res[0]!=0) res[0][57]=a35;
  a35=(a01*a09);
  a35=(a35*a14);
  a34=(a03*a14);
  a07=(a33*a13);
  a34=(a34+a07);
  a07=(a00*a15);
  a34=(a34+a07);
  a35=(a35-a34);
  a34=(a06*a08);
  a34=(a34*a13);
  a35=(a35+a34);
  a34=(a06*a05);
  a34=(a34*a15);
  a35=(a35+a34);
  if (res[0]!=0) res[0][58]=a35;
  a35=(a01*a09);
  a35=(a35*a17);
  a34=(a03*a17);
  a07=(a33*a16);
  a34=(a34+a07);
  a07=(a00*a18);
  a34=(a34+a07);
  a35=(a35-a34);
  a34=(a06*a08);
  a34=(a34*a16);
  a35=(a35+a34);
  a34=(a06*a05);
  a34=(a34*a18);
  a35=(a35+a34);
  if (res[0]!=0) res[0][59]=a35;
  a09=(a01*a09);
  a09=(a09*a20);
  a03=(a03*a20);
  a35=(a33*a19);
  a03=(a03+a35);
  a00=(a00*a21);
  a03=(a03+a00);
  a09=(a09-a03);
  a08=(a06*a08);
  a08=(a08*a19);
  a09=(a09+a08);
  a08=(a06*a05);
  a08=(a08*a21);
  a09=(a09+a08);
  if (res[0]!=0) res[0][60]=a09;
  a09=(a01*a11);
  a08=(a09-a32);
  if (res[0]!=0) res[0][61]=a08;
  a08=(a04*a15);
  a03=(a09*a13);
  a08=(a08+a03);
  a03=(a12*a14);
  a08=(a08+a03);
  a15=(a10*a15);
  a08=(a08-a15);
  a14=(a33*a14);
  a08=(a08-a14);
  a13=(a32*a13);
  a08=(a08-a13);
  if (res[0]!=0) res[0][62]=a08;
  a08=(a04*a18);
  a13=(a09*a16);
  a08=(a08+a13);
  a13=(a12*a17);
  a08=(a08+a13);
  a18=(a10*a18);
  a08=(a08-a18);
  a17=(a33*a17);
  a08=(a08-a17);
  a16=(a32*a16);
  a08=(a08-a16);
  if (res[0]!=0) res[0][63]=a08;
  a08=(a04*a21);
  a16=(a09*a19);
  a08=(a08+a16);
  a16=(a12*a20);
  a08=(a08+a16);
  a10=(a10*a21);
  a08=(a08-a10);
  a33=(a33*a20);
  a08=(a08-a33);
  a19=(a32*a19);
  a08=(a08-a19);
  if (res[0]!=0) res[0][64]=a08;
  a08=(a32*a22);
  a19=(a04*a24);
  a08=(a08-a19);
  a22=(a09*a22);
  a08=(a08-a22);
  a22=(a12*a23);
  a08=(a08-a22);
  a22=(a01*a05);
  a22=(a22*a23);
  a08=(a08+a22);
  a22=(a06*a11);
  a22=(a22*a24);
  a08=(a08+a22);
  if (res[0]!=0) res[0][65]=a08;
  a08=(a32*a25);
  a22=(a04*a27);
  a08=(a08-a22);
  a25=(a09*a25);
  a08=(a08-a25);
  a25=(a12*a26);
  a08=(a08-a25);
  a25=(a01*a05);
  a25=(a25*a26);
  a08=(a08+a25);
  a25=(a06*a11);
  a25=(a25*a27);
  a08=(a08+a25);
  if (res[0]!=0) res[0][66]=a08;
  a32=(a32*a28);
  a04=(a04*a30);
  a32=(a32-a04);
  a09=(a09*a28);
  a32=(a32-a09);
  a12=(a12*a29);
  a32=(a32-a12);
  a01=(a01*a05);
  a01=(a01*a29);
  a32=(a32+a01);
  a06=(a06*a11);
  a06=(a06*a30);
  a32=(a32+a06);
  if (res[0]!=0) res[0][67]=a32;
  a32=arg[0]? arg[0][58] : 0;
  a32=(a32*a02);
  if (res[0]!=0) res[0][68]=a32;
  a31=(1./a31);
  if (res[0]!=0) res[0][69]=a31;
  a02=(1./a02);
  if (res[0]!=0) res[0][70]=a02;
  a02=arg[0]? arg[0][48] : 0;
  a02=(1./a02);
  if (res[0]!=0) res[0][71]=a02;
  a02=arg[0]? arg[0][50] : 0;
  a02=(1./a02);
  if (res[0]!=0) res[0][72]=a02;
  a02=arg[0]? arg[0][57] : 0;
  a02=(1./a02);
  if (res[0]!=0) res[0][73]=a02;
  return 0;
}

int hexa_tilted_full_lqr_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void hexa_tilted_full_lqr_kernel_dynamics_setup_release(int mem) {
}

void hexa_tilted_full_lqr_kernel_dynamics_setup_incref(void) {
}

void hexa_tilted_full_lqr_kernel_dynamics_setup_decref(void) {
}

casadi_int hexa_tilted_full_lqr_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int hexa_tilted_full_lqr_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real hexa_tilted_full_lqr_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int hexa_tilted_full_lqr_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_full_lqr_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_full_lqr_kernel_dynamics_fast:(i0[31],i1[6],i2[3],i3[59],i4[74])->(o0[31]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  a000=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a000;
  a000=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a000;
  a000=arg[0]? arg[0][5] : 0;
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
  a005=arg[3]? arg[3][44] : 0;
  a006=arg[0]? arg[0][10] : 0;
  a007=(a005*a006);
  a008=arg[3]? arg[3][43] : 0;
  a009=arg[0]? arg[0][11] : 0;
  a010=(a008*a009);
  a007=(a007-a010);
  a010=(a007*a009);
  a011=arg[0]? arg[0][13] : 0;
  a012=casadi_sq(a011);
  a013=arg[3]? arg[3][37] : 0;
  a014=(a012*a013);
  a015=arg[3]? arg[3][46] : 0;
  a016=(a014*a015);
  a017=arg[4]? arg[4][0] : 0;
  a018=(a016*a017);
  a019=arg[0]? arg[0][14] : 0;
  a020=casadi_sq(a019);
  a021=arg[3]? arg[3][38] : 0;
  a022=(a020*a021);
  a023=(a022*a015);
  a024=arg[4]? arg[4][1] : 0;
  a025=(a023*a024);
  a018=(a018+a025);
  a025=arg[0]? arg[0][15] : 0;
  a026=casadi_sq(a025);
  a027=arg[3]? arg[3][39] : 0;
  a028=(a026*a027);
  a029=(a028*a015);
  a030=arg[4]? arg[4][2] : 0;
  a031=(a029*a030);
  a018=(a018+a031);
  a031=arg[0]? arg[0][16] : 0;
  a032=casadi_sq(a031);
  a033=arg[3]? arg[3][40] : 0;
  a034=(a032*a033);
  a035=(a034*a015);
  a036=arg[4]? arg[4][3] : 0;
  a037=(a035*a036);
  a018=(a018+a037);
  a037=arg[0]? arg[0][17] : 0;
  a038=casadi_sq(a037);
  a039=arg[3]? arg[3][41] : 0;
  a040=(a038*a039);
  a041=(a040*a015);
  a042=arg[4]? arg[4][4] : 0;
  a043=(a041*a042);
  a018=(a018+a043);
  a043=arg[0]? arg[0][18] : 0;
  a044=casadi_sq(a043);
  a045=arg[3]? arg[3][42] : 0;
  a046=(a044*a045);
  a047=(a046*a015);
  a048=arg[4]? arg[4][5] : 0;
  a049=(a047*a048);
  a018=(a018+a049);
  a049=arg[3]? arg[3][47] : 0;
  a050=(a020*a049);
  a051=arg[3]? arg[3][32] : 0;
  a052=(a050*a051);
  a018=(a018+a052);
  a052=(a032*a049);
  a053=arg[3]? arg[3][34] : 0;
  a054=(a052*a053);
  a018=(a018+a054);
  a054=(a044*a049);
  a055=arg[3]? arg[3][36] : 0;
  a056=(a054*a055);
  a018=(a018+a056);
  a056=arg[3]? arg[3][26] : 0;
  a057=(a056*a019);
  a058=arg[3]? arg[3][48] : 0;
  a059=arg[0]? arg[0][12] : 0;
  a060=(a058*a059);
  a061=(a057*a060);
  a018=(a018+a061);
  a061=arg[3]? arg[3][28] : 0;
  a062=(a061*a031);
  a063=(a062*a060);
  a018=(a018+a063);
  a063=arg[3]? arg[3][30] : 0;
  a064=(a063*a043);
  a065=(a064*a060);
  a018=(a018+a065);
  a065=(a058*a006);
  a066=(a065*a011);
  a067=(a066*a013);
  a018=(a018+a067);
  a067=(a065*a025);
  a068=(a067*a027);
  a018=(a018+a068);
  a068=(a065*a037);
  a069=(a068*a039);
  a018=(a018+a069);
  a069=arg[4]? arg[4][6] : 0;
  a069=(a069*a059);
  a070=arg[4]? arg[4][7] : 0;
  a071=(a070*a006);
  a069=(a069+a071);
  a071=arg[4]? arg[4][8] : 0;
  a072=(a071*a009);
  a069=(a069+a072);
  a072=arg[3]? arg[3][25] : 0;
  a073=(a072*a006);
  a074=arg[3]? arg[3][31] : 0;
  a075=(a074*a009);
  a073=(a073+a075);
  a075=(a013*a059);
  a073=(a073+a075);
  a073=(a058*a073);
  a075=(a073*a013);
  a069=(a069+a075);
  a075=(a056*a006);
  a076=(a051*a009);
  a075=(a075+a076);
  a076=(a021*a059);
  a075=(a075+a076);
  a075=(a058*a075);
  a076=(a075*a021);
  a069=(a069+a076);
  a076=arg[3]? arg[3][27] : 0;
  a077=(a076*a006);
  a078=arg[3]? arg[3][33] : 0;
  a079=(a078*a009);
  a077=(a077+a079);
  a079=(a027*a059);
  a077=(a077+a079);
  a077=(a058*a077);
  a079=(a077*a027);
  a069=(a069+a079);
  a079=(a061*a006);
  a080=(a053*a009);
  a079=(a079+a080);
  a080=(a033*a059);
  a079=(a079+a080);
  a079=(a058*a079);
  a080=(a079*a033);
  a069=(a069+a080);
  a080=arg[3]? arg[3][29] : 0;
  a081=(a080*a006);
  a082=arg[3]? arg[3][35] : 0;
  a083=(a082*a009);
  a081=(a081+a083);
  a083=(a039*a059);
  a081=(a081+a083);
  a081=(a058*a081);
  a083=(a081*a039);
  a069=(a069+a083);
  a083=(a063*a006);
  a084=(a055*a009);
  a083=(a083+a084);
  a084=(a045*a059);
  a083=(a083+a084);
  a083=(a058*a083);
  a084=(a083*a045);
  a069=(a069+a084);
  a084=(a069*a006);
  a018=(a018+a084);
  a084=arg[4]? arg[4][9] : 0;
  a085=(a044*a063);
  a086=(a085*a015);
  a087=(a084*a086);
  a018=(a018-a087);
  a070=(a070*a059);
  a087=arg[4]? arg[4][10] : 0;
  a087=(a087*a006);
  a070=(a070+a087);
  a087=(a073*a072);
  a070=(a070+a087);
  a087=(a075*a056);
  a070=(a070+a087);
  a087=(a077*a076);
  a070=(a070+a087);
  a087=(a079*a061);
  a070=(a070+a087);
  a087=(a081*a080);
  a070=(a070+a087);
  a087=(a083*a063);
  a070=(a070+a087);
  a087=arg[4]? arg[4][11] : 0;
  a088=(a087*a009);
  a070=(a070+a088);
  a088=(a070*a059);
  a018=(a018-a088);
  a088=(a012*a049);
  a089=(a088*a074);
  a018=(a018-a089);
  a089=(a026*a049);
  a090=(a089*a078);
  a018=(a018-a090);
  a049=(a038*a049);
  a090=(a049*a082);
  a018=(a018-a090);
  a090=(a072*a011);
  a091=(a090*a060);
  a018=(a018-a091);
  a091=(a012*a072);
  a092=(a091*a015);
  a093=arg[4]? arg[4][12] : 0;
  a094=(a092*a093);
  a018=(a018-a094);
  a094=(a020*a056);
  a095=(a094*a015);
  a096=arg[4]? arg[4][13] : 0;
  a097=(a095*a096);
  a018=(a018-a097);
  a097=(a076*a025);
  a098=(a097*a060);
  a018=(a018-a098);
  a098=(a026*a076);
  a099=(a098*a015);
  a100=arg[4]? arg[4][14] : 0;
  a101=(a099*a100);
  a018=(a018-a101);
  a101=(a032*a061);
  a102=(a101*a015);
  a103=arg[4]? arg[4][15] : 0;
  a104=(a102*a103);
  a018=(a018-a104);
  a104=(a080*a037);
  a105=(a104*a060);
  a018=(a018-a105);
  a105=(a038*a080);
  a106=(a105*a015);
  a107=arg[4]? arg[4][16] : 0;
  a108=(a106*a107);
  a018=(a018-a108);
  a108=(a065*a019);
  a109=(a108*a021);
  a018=(a018-a109);
  a109=(a065*a031);
  a110=(a109*a033);
  a018=(a018-a110);
  a065=(a065*a043);
  a110=(a065*a045);
  a018=(a018-a110);
  a110=arg[4]? arg[4][17] : 0;
  a111=(a018*a110);
  a112=arg[4]? arg[4][25] : 0;
  a113=(a044*a055);
  a114=(a113*a015);
  a084=(a084*a114);
  a115=arg[4]? arg[4][18] : 0;
  a115=(a115*a009);
  a071=(a071*a059);
  a115=(a115+a071);
  a073=(a073*a074);
  a115=(a115+a073);
  a075=(a075*a051);
  a115=(a115+a075);
  a077=(a077*a078);
  a115=(a115+a077);
  a079=(a079*a053);
  a115=(a115+a079);
  a081=(a081*a082);
  a115=(a115+a081);
  a083=(a083*a055);
  a115=(a115+a083);
  a087=(a087*a006);
  a115=(a115+a087);
  a087=(a115*a059);
  a084=(a084+a087);
  a087=(a050*a056);
  a084=(a084+a087);
  a087=(a052*a061);
  a084=(a084+a087);
  a087=(a054*a063);
  a084=(a084+a087);
  a087=(a012*a074);
  a083=(a087*a015);
  a093=(a083*a093);
  a084=(a084+a093);
  a093=(a020*a051);
  a081=(a093*a015);
  a096=(a081*a096);
  a084=(a084+a096);
  a096=(a026*a078);
  a079=(a096*a015);
  a100=(a079*a100);
  a084=(a084+a100);
  a100=(a032*a053);
  a077=(a100*a015);
  a103=(a077*a103);
  a084=(a084+a103);
  a103=(a038*a082);
  a075=(a103*a015);
  a107=(a075*a107);
  a084=(a084+a107);
  a107=arg[4]? arg[4][19] : 0;
  a073=(a016*a107);
  a084=(a084-a073);
  a073=arg[4]? arg[4][20] : 0;
  a071=(a023*a073);
  a084=(a084-a071);
  a071=arg[4]? arg[4][21] : 0;
  a116=(a029*a071);
  a084=(a084-a116);
  a116=arg[4]? arg[4][22] : 0;
  a117=(a035*a116);
  a084=(a084-a117);
  a117=arg[4]? arg[4][23] : 0;
  a118=(a041*a117);
  a084=(a084-a118);
  a118=arg[4]? arg[4][24] : 0;
  a119=(a047*a118);
  a084=(a084-a119);
  a119=(a088*a072);
  a084=(a084-a119);
  a119=(a089*a076);
  a084=(a084-a119);
  a119=(a049*a080);
  a084=(a084-a119);
  a069=(a069*a009);
  a084=(a084-a069);
  a069=(a058*a009);
  a119=(a069*a021);
  a119=(a119*a019);
  a084=(a084+a119);
  a119=(a069*a033);
  a119=(a119*a031);
  a084=(a084+a119);
  a119=(a069*a045);
  a119=(a119*a043);
  a084=(a084+a119);
  a119=(a060*a074);
  a119=(a119*a011);
  a084=(a084+a119);
  a119=(a060*a078);
  a119=(a119*a025);
  a084=(a084+a119);
  a119=(a060*a082);
  a119=(a119*a037);
  a084=(a084+a119);
  a119=(a069*a013);
  a119=(a119*a011);
  a084=(a084-a119);
  a119=(a069*a027);
  a119=(a119*a025);
  a084=(a084-a119);
  a119=(a069*a039);
  a119=(a119*a037);
  a084=(a084-a119);
  a119=(a060*a051);
  a119=(a119*a019);
  a084=(a084-a119);
  a119=(a060*a053);
  a119=(a119*a031);
  a084=(a084-a119);
  a060=(a060*a055);
  a060=(a060*a043);
  a084=(a084-a060);
  a060=(a112*a084);
  a111=(a111+a060);
  a070=(a070*a009);
  a060=(a050*a021);
  a070=(a070+a060);
  a060=(a052*a033);
  a070=(a070+a060);
  a060=(a054*a045);
  a070=(a070+a060);
  a090=(a069*a090);
  a070=(a070+a090);
  a097=(a069*a097);
  a070=(a070+a097);
  a104=(a069*a104);
  a070=(a070+a104);
  a107=(a107*a092);
  a070=(a070+a107);
  a073=(a073*a095);
  a070=(a070+a073);
  a071=(a071*a099);
  a070=(a070+a071);
  a116=(a116*a102);
  a070=(a070+a116);
  a117=(a117*a106);
  a070=(a070+a117);
  a118=(a118*a086);
  a070=(a070+a118);
  a108=(a108*a051);
  a070=(a070+a108);
  a109=(a109*a053);
  a070=(a070+a109);
  a065=(a065*a055);
  a070=(a070+a065);
  a115=(a115*a006);
  a070=(a070-a115);
  a115=(a088*a013);
  a070=(a070-a115);
  a115=(a089*a027);
  a070=(a070-a115);
  a115=(a049*a039);
  a070=(a070-a115);
  a057=(a069*a057);
  a070=(a070-a057);
  a062=(a069*a062);
  a070=(a070-a062);
  a069=(a069*a064);
  a070=(a070-a069);
  a017=(a017*a083);
  a070=(a070-a017);
  a024=(a024*a081);
  a070=(a070-a024);
  a030=(a030*a079);
  a070=(a070-a030);
  a036=(a036*a077);
  a070=(a070-a036);
  a042=(a042*a075);
  a070=(a070-a042);
  a048=(a048*a114);
  a070=(a070-a048);
  a066=(a066*a074);
  a070=(a070-a066);
  a067=(a067*a078);
  a070=(a070-a067);
  a068=(a068*a082);
  a070=(a070-a068);
  a068=arg[4]? arg[4][26] : 0;
  a068=(a070*a068);
  a111=(a111+a068);
  a068=arg[3]? arg[3][53] : 0;
  a067=(a068*a019);
  a066=arg[0]? arg[0][20] : 0;
  a048=arg[3]? arg[3][52] : 0;
  a042=(a066*a048);
  a067=(a067-a042);
  a042=arg[4]? arg[4][27] : 0;
  a042=(a050*a042);
  a067=(a067+a042);
  a042=arg[4]? arg[4][28] : 0;
  a042=(a050*a042);
  a067=(a067+a042);
  a042=arg[4]? arg[4][29] : 0;
  a050=(a050*a042);
  a067=(a067+a050);
  a050=arg[3]? arg[3][54] : 0;
  a042=(a050*a019);
  a036=arg[4]? arg[4][30] : 0;
  a020=(a036+a020);
  a020=sqrt(a020);
  a042=(a042/a020);
  a067=(a067+a042);
  a042=arg[4]? arg[4][31] : 0;
  a042=(a067*a042);
  a111=(a111-a042);
  a042=(a068*a031);
  a020=arg[0]? arg[0][22] : 0;
  a030=(a020*a048);
  a042=(a042-a030);
  a030=arg[4]? arg[4][32] : 0;
  a030=(a052*a030);
  a042=(a042+a030);
  a030=arg[4]? arg[4][33] : 0;
  a030=(a052*a030);
  a042=(a042+a030);
  a030=arg[4]? arg[4][34] : 0;
  a052=(a052*a030);
  a042=(a042+a052);
  a052=(a050*a031);
  a032=(a036+a032);
  a032=sqrt(a032);
  a052=(a052/a032);
  a042=(a042+a052);
  a052=arg[4]? arg[4][35] : 0;
  a052=(a042*a052);
  a111=(a111-a052);
  a052=(a068*a043);
  a032=arg[0]? arg[0][24] : 0;
  a030=(a032*a048);
  a052=(a052-a030);
  a030=arg[4]? arg[4][36] : 0;
  a030=(a054*a030);
  a052=(a052+a030);
  a030=arg[4]? arg[4][37] : 0;
  a030=(a054*a030);
  a052=(a052+a030);
  a030=arg[4]? arg[4][38] : 0;
  a054=(a054*a030);
  a052=(a052+a054);
  a054=(a050*a043);
  a044=(a036+a044);
  a044=sqrt(a044);
  a054=(a054/a044);
  a052=(a052+a054);
  a054=arg[4]? arg[4][39] : 0;
  a054=(a052*a054);
  a111=(a111-a054);
  a054=(a068*a011);
  a044=arg[0]? arg[0][19] : 0;
  a030=(a044*a048);
  a054=(a054-a030);
  a030=arg[4]? arg[4][40] : 0;
  a030=(a088*a030);
  a054=(a054+a030);
  a030=arg[4]? arg[4][41] : 0;
  a030=(a088*a030);
  a054=(a054+a030);
  a030=arg[4]? arg[4][42] : 0;
  a088=(a088*a030);
  a054=(a054+a088);
  a088=(a050*a011);
  a012=(a036+a012);
  a012=sqrt(a012);
  a088=(a088/a012);
  a054=(a054+a088);
  a088=arg[4]? arg[4][43] : 0;
  a088=(a054*a088);
  a111=(a111-a088);
  a088=(a068*a025);
  a012=arg[0]? arg[0][21] : 0;
  a030=(a012*a048);
  a088=(a088-a030);
  a030=arg[4]? arg[4][44] : 0;
  a030=(a089*a030);
  a088=(a088+a030);
  a030=arg[4]? arg[4][45] : 0;
  a030=(a089*a030);
  a088=(a088+a030);
  a030=arg[4]? arg[4][46] : 0;
  a089=(a089*a030);
  a088=(a088+a089);
  a089=(a050*a025);
  a026=(a036+a026);
  a026=sqrt(a026);
  a089=(a089/a026);
  a088=(a088+a089);
  a089=arg[4]? arg[4][47] : 0;
  a089=(a088*a089);
  a111=(a111-a089);
  a068=(a068*a037);
  a089=arg[0]? arg[0][23] : 0;
  a048=(a089*a048);
  a068=(a068-a048);
  a048=arg[4]? arg[4][48] : 0;
  a048=(a049*a048);
  a068=(a068+a048);
  a048=arg[4]? arg[4][49] : 0;
  a048=(a049*a048);
  a068=(a068+a048);
  a048=arg[4]? arg[4][50] : 0;
  a049=(a049*a048);
  a068=(a068+a049);
  a050=(a050*a037);
  a036=(a036+a038);
  a036=sqrt(a036);
  a050=(a050/a036);
  a068=(a068+a050);
  a050=arg[4]? arg[4][51] : 0;
  a050=(a068*a050);
  a111=(a111-a050);
  a050=arg[4]? arg[4][69] : 0;
  a036=(a111*a050);
  a038=(a036*a005);
  a010=(a010-a038);
  a038=(a008*a059);
  a049=arg[3]? arg[3][45] : 0;
  a048=(a049*a006);
  a038=(a038-a048);
  a048=(a038*a059);
  a010=(a010-a048);
  a048=arg[4]? arg[4][53] : 0;
  a026=(a084*a048);
  a110=(a070*a110);
  a026=(a026+a110);
  a110=arg[4]? arg[4][54] : 0;
  a110=(a018*a110);
  a026=(a026+a110);
  a110=arg[4]? arg[4][55] : 0;
  a110=(a054*a110);
  a026=(a026-a110);
  a110=arg[4]? arg[4][56] : 0;
  a110=(a088*a110);
  a026=(a026-a110);
  a110=arg[4]? arg[4][57] : 0;
  a110=(a068*a110);
  a026=(a026-a110);
  a110=arg[4]? arg[4][58] : 0;
  a110=(a067*a110);
  a026=(a026-a110);
  a110=arg[4]? arg[4][59] : 0;
  a110=(a042*a110);
  a026=(a026-a110);
  a110=arg[4]? arg[4][60] : 0;
  a110=(a052*a110);
  a026=(a026-a110);
  a110=(a026*a050);
  a110=(a110*a049);
  a010=(a010+a110);
  a110=(a004*a010);
  a030=(a036*a008);
  a024=(a049*a009);
  a017=(a005*a059);
  a024=(a024-a017);
  a017=(a024*a059);
  a030=(a030+a017);
  a018=(a018*a048);
  a112=(a112*a070);
  a018=(a018+a112);
  a112=arg[4]? arg[4][61] : 0;
  a084=(a084*a112);
  a018=(a018+a084);
  a084=arg[4]? arg[4][62] : 0;
  a084=(a067*a084);
  a018=(a018-a084);
  a084=arg[4]? arg[4][63] : 0;
  a084=(a042*a084);
  a018=(a018-a084);
  a084=arg[4]? arg[4][64] : 0;
  a084=(a052*a084);
  a018=(a018-a084);
  a084=arg[4]? arg[4][65] : 0;
  a084=(a054*a084);
  a018=(a018-a084);
  a084=arg[4]? arg[4][66] : 0;
  a084=(a088*a084);
  a018=(a018-a084);
  a084=arg[4]? arg[4][67] : 0;
  a084=(a068*a084);
  a018=(a018-a084);
  a084=(a018*a050);
  a049=(a084*a049);
  a030=(a030-a049);
  a007=(a007*a006);
  a030=(a030-a007);
  a007=arg[0]? arg[0][7] : 0;
  a049=(2.*a007);
  a049=(a049*a000);
  a112=arg[0]? arg[0][6] : 0;
  a070=(2.*a112);
  a048=(a070*a003);
  a049=(a049-a048);
  a017=(a030*a049);
  a069=(a070*a000);
  a064=(2.*a007);
  a062=(a064*a003);
  a062=(a069+a062);
  a038=(a038*a006);
  a057=(a026*a050);
  a008=(a057*a008);
  a038=(a038-a008);
  a024=(a024*a009);
  a038=(a038-a024);
  a024=(a018*a050);
  a024=(a024*a005);
  a038=(a038+a024);
  a024=(a062*a038);
  a017=(a017+a024);
  a110=(a110-a017);
  a062=(a062*a015);
  a014=(a014*a062);
  a022=(a022*a062);
  a014=(a014+a022);
  a028=(a028*a062);
  a014=(a014+a028);
  a034=(a034*a062);
  a014=(a014+a034);
  a040=(a040*a062);
  a014=(a014+a040);
  a046=(a046*a062);
  a014=(a014+a046);
  a004=(a004*a015);
  a091=(a004*a091);
  a014=(a014-a091);
  a094=(a004*a094);
  a014=(a014-a094);
  a098=(a004*a098);
  a014=(a014-a098);
  a101=(a004*a101);
  a014=(a014-a101);
  a105=(a004*a105);
  a014=(a014-a105);
  a004=(a004*a085);
  a014=(a014-a004);
  a049=(a049*a015);
  a087=(a049*a087);
  a014=(a014+a087);
  a093=(a049*a093);
  a014=(a014+a093);
  a096=(a049*a096);
  a014=(a014+a096);
  a100=(a049*a100);
  a014=(a014+a100);
  a103=(a049*a103);
  a014=(a014+a103);
  a049=(a049*a113);
  a014=(a014+a049);
  a049=arg[4]? arg[4][70] : 0;
  a014=(a014*a049);
  a110=(a110+a014);
  if (res[0]!=0) res[0][3]=a110;
  a110=casadi_sq(a007);
  a110=(2.*a110);
  a002=(a002+a110);
  a014=(a030*a002);
  a113=(2.*a000);
  a113=(a113*a003);
  a070=(a070*a007);
  a103=(a113-a070);
  a100=(a038*a103);
  a014=(a014-a100);
  a064=(a064*a000);
  a048=(a048+a064);
  a064=(a010*a048);
  a014=(a014-a064);
  a064=(a016*a103);
  a100=(a023*a103);
  a064=(a064+a100);
  a100=(a029*a103);
  a064=(a064+a100);
  a100=(a035*a103);
  a064=(a064+a100);
  a100=(a041*a103);
  a064=(a064+a100);
  a103=(a047*a103);
  a064=(a064+a103);
  a103=(a048*a092);
  a064=(a064+a103);
  a103=(a048*a095);
  a064=(a064+a103);
  a103=(a048*a099);
  a064=(a064+a103);
  a103=(a048*a102);
  a064=(a064+a103);
  a103=(a048*a106);
  a064=(a064+a103);
  a048=(a048*a086);
  a064=(a064+a048);
  a048=(a002*a083);
  a064=(a064-a048);
  a048=(a002*a081);
  a064=(a064-a048);
  a048=(a002*a079);
  a064=(a064-a048);
  a048=(a002*a077);
  a064=(a064-a048);
  a048=(a002*a075);
  a064=(a064-a048);
  a002=(a002*a114);
  a064=(a064-a002);
  a064=(a064*a049);
  a014=(a014+a064);
  if (res[0]!=0) res[0][4]=a014;
  a014=1.;
  a014=(a014-a001);
  a014=(a014-a110);
  a016=(a016*a014);
  a023=(a023*a014);
  a016=(a016+a023);
  a029=(a029*a014);
  a016=(a016+a029);
  a035=(a035*a014);
  a016=(a016+a035);
  a041=(a041*a014);
  a016=(a016+a041);
  a047=(a047*a014);
  a016=(a016+a047);
  a047=(2.*a007);
  a047=(a047*a003);
  a047=(a047-a069);
  a092=(a047*a092);
  a016=(a016+a092);
  a095=(a047*a095);
  a016=(a016+a095);
  a099=(a047*a099);
  a016=(a016+a099);
  a102=(a047*a102);
  a016=(a016+a102);
  a106=(a047*a106);
  a016=(a016+a106);
  a086=(a047*a086);
  a016=(a016+a086);
  a070=(a070+a113);
  a083=(a070*a083);
  a016=(a016+a083);
  a081=(a070*a081);
  a016=(a016+a081);
  a079=(a070*a079);
  a016=(a016+a079);
  a077=(a070*a077);
  a016=(a016+a077);
  a075=(a070*a075);
  a016=(a016+a075);
  a114=(a070*a114);
  a016=(a016+a114);
  a114=arg[4]? arg[4][68] : 0;
  a016=(a016-a114);
  a016=(a016*a049);
  a030=(a030*a070);
  a038=(a038*a014);
  a030=(a030+a038);
  a010=(a010*a047);
  a030=(a030+a010);
  a016=(a016-a030);
  if (res[0]!=0) res[0][5]=a016;
  a016=5.0000000000000000e-01;
  a006=(a016*a006);
  a030=(a006*a007);
  a010=(a016*a000);
  a047=(a010*a009);
  a030=(a030+a047);
  a047=(a016*a003);
  a038=(a047*a059);
  a030=(a030+a038);
  a030=(-a030);
  if (res[0]!=0) res[0][6]=a030;
  a030=(a006*a112);
  a010=(a010*a059);
  a030=(a030+a010);
  a047=(a047*a009);
  a030=(a030-a047);
  if (res[0]!=0) res[0][7]=a030;
  a003=(a006*a003);
  a112=(a016*a112);
  a030=(a112*a009);
  a003=(a003+a030);
  a016=(a016*a007);
  a007=(a016*a059);
  a003=(a003-a007);
  if (res[0]!=0) res[0][8]=a003;
  a112=(a112*a059);
  a016=(a016*a009);
  a112=(a112+a016);
  a006=(a006*a000);
  a112=(a112-a006);
  if (res[0]!=0) res[0][9]=a112;
  if (res[0]!=0) res[0][10]=a084;
  if (res[0]!=0) res[0][11]=a057;
  if (res[0]!=0) res[0][12]=a036;
  a084=(a084*a058);
  a072=(a084*a072);
  a054=(a054+a072);
  a057=(a057*a058);
  a074=(a057*a074);
  a054=(a054+a074);
  a036=(a036*a058);
  a013=(a036*a013);
  a054=(a054+a013);
  a013=arg[4]? arg[4][71] : 0;
  a054=(a054*a013);
  a054=(-a054);
  if (res[0]!=0) res[0][13]=a054;
  a054=(a111*a050);
  a054=(a054*a058);
  a054=(a054*a021);
  a054=(a054-a067);
  a067=(a018*a050);
  a067=(a067*a058);
  a067=(a067*a056);
  a054=(a054+a067);
  a067=(a026*a050);
  a067=(a067*a058);
  a067=(a067*a051);
  a054=(a054+a067);
  a054=(a054*a013);
  if (res[0]!=0) res[0][14]=a054;
  a076=(a084*a076);
  a088=(a088+a076);
  a078=(a057*a078);
  a088=(a088+a078);
  a027=(a036*a027);
  a088=(a088+a027);
  a088=(a088*a013);
  a088=(-a088);
  if (res[0]!=0) res[0][15]=a088;
  a088=(a111*a050);
  a088=(a088*a058);
  a088=(a088*a033);
  a088=(a088-a042);
  a042=(a018*a050);
  a042=(a042*a058);
  a042=(a042*a061);
  a088=(a088+a042);
  a042=(a026*a050);
  a042=(a042*a058);
  a042=(a042*a053);
  a088=(a088+a042);
  a088=(a088*a013);
  if (res[0]!=0) res[0][16]=a088;
  a084=(a084*a080);
  a068=(a068+a084);
  a057=(a057*a082);
  a068=(a068+a057);
  a036=(a036*a039);
  a068=(a068+a036);
  a068=(a068*a013);
  a068=(-a068);
  if (res[0]!=0) res[0][17]=a068;
  a111=(a111*a050);
  a111=(a111*a058);
  a111=(a111*a045);
  a111=(a111-a052);
  a018=(a018*a050);
  a018=(a018*a058);
  a018=(a018*a063);
  a111=(a111+a018);
  a026=(a026*a050);
  a026=(a026*a058);
  a026=(a026*a055);
  a111=(a111+a026);
  a111=(a111*a013);
  if (res[0]!=0) res[0][18]=a111;
  a111=arg[0]? arg[0][25] : 0;
  a013=arg[3]? arg[3][49] : 0;
  a044=(a013*a044);
  a044=(a111-a044);
  a026=arg[3]? arg[3][51] : 0;
  a011=(a026*a011);
  a044=(a044-a011);
  a011=arg[4]? arg[4][72] : 0;
  a044=(a044*a011);
  if (res[0]!=0) res[0][19]=a044;
  a044=arg[0]? arg[0][26] : 0;
  a066=(a013*a066);
  a066=(a044-a066);
  a019=(a026*a019);
  a066=(a066-a019);
  a066=(a066*a011);
  if (res[0]!=0) res[0][20]=a066;
  a066=arg[0]? arg[0][27] : 0;
  a012=(a013*a012);
  a012=(a066-a012);
  a025=(a026*a025);
  a012=(a012-a025);
  a012=(a012*a011);
  if (res[0]!=0) res[0][21]=a012;
  a012=arg[0]? arg[0][28] : 0;
  a020=(a013*a020);
  a020=(a012-a020);
  a031=(a026*a031);
  a020=(a020-a031);
  a020=(a020*a011);
  if (res[0]!=0) res[0][22]=a020;
  a020=arg[0]? arg[0][29] : 0;
  a089=(a013*a089);
  a089=(a020-a089);
  a037=(a026*a037);
  a089=(a089-a037);
  a089=(a089*a011);
  if (res[0]!=0) res[0][23]=a089;
  a089=arg[0]? arg[0][30] : 0;
  a013=(a013*a032);
  a013=(a089-a013);
  a026=(a026*a043);
  a013=(a013-a026);
  a013=(a013*a011);
  if (res[0]!=0) res[0][24]=a013;
  a013=arg[3]? arg[3][56] : 0;
  a011=arg[1]? arg[1][0] : 0;
  a011=(a013*a011);
  a011=(a011-a111);
  a111=arg[4]? arg[4][73] : 0;
  a011=(a011*a111);
  if (res[0]!=0) res[0][25]=a011;
  a011=arg[1]? arg[1][1] : 0;
  a011=(a013*a011);
  a011=(a011-a044);
  a011=(a011*a111);
  if (res[0]!=0) res[0][26]=a011;
  a011=arg[1]? arg[1][2] : 0;
  a011=(a013*a011);
  a011=(a011-a066);
  a011=(a011*a111);
  if (res[0]!=0) res[0][27]=a011;
  a011=arg[1]? arg[1][3] : 0;
  a011=(a013*a011);
  a011=(a011-a012);
  a011=(a011*a111);
  if (res[0]!=0) res[0][28]=a011;
  a011=arg[1]? arg[1][4] : 0;
  a011=(a013*a011);
  a011=(a011-a020);
  a011=(a011*a111);
  if (res[0]!=0) res[0][29]=a011;
  a011=arg[1]? arg[1][5] : 0;
  a013=(a013*a011);
  a013=(a013-a089);
  a013=(a013*a111);
  if (res[0]!=0) res[0][30]=a013;
  return 0;
}

int hexa_tilted_full_lqr_kernel_dynamics_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_dynamics_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_dynamics_fast_checkout(void) {
  return 0;
}

void hexa_tilted_full_lqr_kernel_dynamics_fast_release(int mem) {
}

void hexa_tilted_full_lqr_kernel_dynamics_fast_incref(void) {
}

void hexa_tilted_full_lqr_kernel_dynamics_fast_decref(void) {
}

casadi_int hexa_tilted_full_lqr_kernel_dynamics_fast_n_in(void) { return 5;}

casadi_int hexa_tilted_full_lqr_kernel_dynamics_fast_n_out(void) { return 1;}

casadi_real hexa_tilted_full_lqr_kernel_dynamics_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_dynamics_fast_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_dynamics_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_dynamics_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s6;
    case 2: return casadi_s8;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_dynamics_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_tilted_full_lqr_kernel_dynamics_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_full_lqr_kernel_dynamics_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_full_lqr_kernel_controller_setup:(i0[59],i1[231],i2)->(o0[4]) */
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

int hexa_tilted_full_lqr_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_controller_setup_checkout(void) {
  return 0;
}

void hexa_tilted_full_lqr_kernel_controller_setup_release(int mem) {
}

void hexa_tilted_full_lqr_kernel_controller_setup_incref(void) {
}

void hexa_tilted_full_lqr_kernel_controller_setup_decref(void) {
}

casadi_int hexa_tilted_full_lqr_kernel_controller_setup_n_in(void) { return 3;}

casadi_int hexa_tilted_full_lqr_kernel_controller_setup_n_out(void) { return 1;}

casadi_real hexa_tilted_full_lqr_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int hexa_tilted_full_lqr_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_full_lqr_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_tilted_full_lqr_kernel_controller_fast:(i0[31],i1[4],i2[14],i3[59],i4[231],i5,i6[4])->(o0[6],o1[4]) */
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

int hexa_tilted_full_lqr_kernel_controller_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int hexa_tilted_full_lqr_kernel_controller_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int hexa_tilted_full_lqr_kernel_controller_fast_checkout(void) {
  return 0;
}

void hexa_tilted_full_lqr_kernel_controller_fast_release(int mem) {
}

void hexa_tilted_full_lqr_kernel_controller_fast_incref(void) {
}

void hexa_tilted_full_lqr_kernel_controller_fast_decref(void) {
}

casadi_int hexa_tilted_full_lqr_kernel_controller_fast_n_in(void) { return 7;}

casadi_int hexa_tilted_full_lqr_kernel_controller_fast_n_out(void) { return 2;}

casadi_real hexa_tilted_full_lqr_kernel_controller_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_tilted_full_lqr_kernel_controller_fast_name_in(casadi_int i) {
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

const char* hexa_tilted_full_lqr_kernel_controller_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* hexa_tilted_full_lqr_kernel_controller_fast_sparsity_in(casadi_int i) {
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

const casadi_int* hexa_tilted_full_lqr_kernel_controller_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_tilted_full_lqr_kernel_controller_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_tilted_full_lqr_kernel_controller_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


