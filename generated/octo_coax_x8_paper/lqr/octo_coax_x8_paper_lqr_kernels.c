/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) octo_coax_x8_paper_lqr_casadi_ ## ID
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
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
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
void octo_coax_x8_paper_lqr_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int octo_coax_x8_paper_lqr_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int octo_coax_x8_paper_lqr_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {37, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {47, 1, 1};
static const casadi_int casadi_s4[3] = {355, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {8, 1, 1};

/* octo_coax_x8_paper_lqr_kernel_controller:(x[37],xc[4],ref[14],p[47],k[355],dt)->(u[8],xc_next[4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49;
  a00=arg[4]? arg[4][320] : 0;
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
  a14=arg[4]? arg[4][4] : 0;
  a04=(a04*a13);
  a07=(a07*a11);
  a04=(a04-a07);
  a14=(a14*a04);
  a10=(a10+a14);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][5] : 0;
  a10=arg[0]? arg[0][5] : 0;
  a14=arg[2]? arg[2][5] : 0;
  a10=(a10-a14);
  a09=(a09*a10);
  a14=arg[4]? arg[4][6] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a11=(a03*a07);
  a13=arg[0]? arg[0][9] : 0;
  a15=(a02*a13);
  a11=(a11+a15);
  a15=0.;
  a11=(a11<a15);
  a16=-1.;
  a16=(a11?a16:0);
  a11=(!a11);
  a17=1.;
  a11=(a11?a17:0);
  a16=(a16+a11);
  a16=(2.*a16);
  a11=arg[0]? arg[0][7] : 0;
  a18=(a03*a11);
  a19=arg[0]? arg[0][8] : 0;
  a20=(a02*a19);
  a18=(a18+a20);
  a18=(a16*a18);
  a14=(a14*a18);
  a09=(a09+a14);
  a14=arg[4]? arg[4][7] : 0;
  a19=(a03*a19);
  a11=(a02*a11);
  a19=(a19-a11);
  a19=(a16*a19);
  a14=(a14*a19);
  a11=arg[4]? arg[4][8] : 0;
  a03=(a03*a13);
  a02=(a02*a07);
  a03=(a03-a02);
  a16=(a16*a03);
  a11=(a11*a16);
  a03=arg[4]? arg[4][9] : 0;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03*a02);
  a11=(a11+a03);
  a14=(a14+a11);
  a09=(a09+a14);
  a01=(a01+a09);
  a09=arg[4]? arg[4][10] : 0;
  a14=arg[0]? arg[0][11] : 0;
  a09=(a09*a14);
  a11=arg[4]? arg[4][11] : 0;
  a03=arg[0]? arg[0][12] : 0;
  a11=(a11*a03);
  a09=(a09+a11);
  a11=arg[4]? arg[4][12] : 0;
  a07=arg[0]? arg[0][13] : 0;
  a13=arg[4]? arg[4][328] : 0;
  a07=(a07-a13);
  a11=(a11*a07);
  a13=arg[4]? arg[4][13] : 0;
  a20=arg[0]? arg[0][14] : 0;
  a21=arg[4]? arg[4][329] : 0;
  a20=(a20-a21);
  a13=(a13*a20);
  a21=arg[4]? arg[4][14] : 0;
  a22=arg[0]? arg[0][15] : 0;
  a23=arg[4]? arg[4][330] : 0;
  a22=(a22-a23);
  a21=(a21*a22);
  a13=(a13+a21);
  a11=(a11+a13);
  a09=(a09+a11);
  a11=arg[4]? arg[4][15] : 0;
  a13=arg[0]? arg[0][16] : 0;
  a21=arg[4]? arg[4][331] : 0;
  a13=(a13-a21);
  a11=(a11*a13);
  a21=arg[4]? arg[4][16] : 0;
  a23=arg[0]? arg[0][17] : 0;
  a24=arg[4]? arg[4][332] : 0;
  a23=(a23-a24);
  a21=(a21*a23);
  a11=(a11+a21);
  a21=arg[4]? arg[4][17] : 0;
  a24=arg[0]? arg[0][18] : 0;
  a25=arg[4]? arg[4][333] : 0;
  a24=(a24-a25);
  a21=(a21*a24);
  a25=arg[4]? arg[4][18] : 0;
  a26=arg[0]? arg[0][19] : 0;
  a27=arg[4]? arg[4][334] : 0;
  a26=(a26-a27);
  a25=(a25*a26);
  a27=arg[4]? arg[4][19] : 0;
  a28=arg[0]? arg[0][20] : 0;
  a29=arg[4]? arg[4][335] : 0;
  a28=(a28-a29);
  a27=(a27*a28);
  a25=(a25+a27);
  a21=(a21+a25);
  a11=(a11+a21);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][20] : 0;
  a11=arg[0]? arg[0][21] : 0;
  a21=arg[4]? arg[4][336] : 0;
  a11=(a11-a21);
  a09=(a09*a11);
  a21=arg[4]? arg[4][21] : 0;
  a25=arg[0]? arg[0][22] : 0;
  a27=arg[4]? arg[4][337] : 0;
  a25=(a25-a27);
  a21=(a21*a25);
  a09=(a09+a21);
  a21=arg[4]? arg[4][22] : 0;
  a27=arg[0]? arg[0][23] : 0;
  a29=arg[4]? arg[4][338] : 0;
  a27=(a27-a29);
  a21=(a21*a27);
  a29=arg[4]? arg[4][23] : 0;
  a30=arg[0]? arg[0][24] : 0;
  a31=arg[4]? arg[4][339] : 0;
  a30=(a30-a31);
  a29=(a29*a30);
  a31=arg[4]? arg[4][24] : 0;
  a32=arg[0]? arg[0][25] : 0;
  a33=arg[4]? arg[4][340] : 0;
  a32=(a32-a33);
  a31=(a31*a32);
  a29=(a29+a31);
  a21=(a21+a29);
  a09=(a09+a21);
  a21=arg[4]? arg[4][25] : 0;
  a29=arg[0]? arg[0][26] : 0;
  a31=arg[4]? arg[4][341] : 0;
  a29=(a29-a31);
  a21=(a21*a29);
  a31=arg[4]? arg[4][26] : 0;
  a33=arg[0]? arg[0][27] : 0;
  a34=arg[4]? arg[4][342] : 0;
  a33=(a33-a34);
  a31=(a31*a33);
  a21=(a21+a31);
  a31=arg[4]? arg[4][27] : 0;
  a34=arg[0]? arg[0][28] : 0;
  a35=arg[4]? arg[4][343] : 0;
  a34=(a34-a35);
  a31=(a31*a34);
  a35=arg[4]? arg[4][28] : 0;
  a36=arg[0]? arg[0][29] : 0;
  a37=arg[4]? arg[4][344] : 0;
  a36=(a36-a37);
  a35=(a35*a36);
  a37=arg[4]? arg[4][29] : 0;
  a38=arg[0]? arg[0][30] : 0;
  a39=arg[4]? arg[4][345] : 0;
  a38=(a38-a39);
  a37=(a37*a38);
  a35=(a35+a37);
  a31=(a31+a35);
  a21=(a21+a31);
  a09=(a09+a21);
  a21=arg[4]? arg[4][30] : 0;
  a31=arg[0]? arg[0][31] : 0;
  a35=arg[4]? arg[4][346] : 0;
  a31=(a31-a35);
  a21=(a21*a31);
  a35=arg[4]? arg[4][31] : 0;
  a37=arg[0]? arg[0][32] : 0;
  a39=arg[4]? arg[4][347] : 0;
  a37=(a37-a39);
  a35=(a35*a37);
  a21=(a21+a35);
  a35=arg[4]? arg[4][32] : 0;
  a39=arg[0]? arg[0][33] : 0;
  a40=arg[4]? arg[4][348] : 0;
  a39=(a39-a40);
  a35=(a35*a39);
  a40=arg[4]? arg[4][33] : 0;
  a41=arg[0]? arg[0][34] : 0;
  a42=arg[4]? arg[4][349] : 0;
  a41=(a41-a42);
  a40=(a40*a41);
  a42=arg[4]? arg[4][34] : 0;
  a43=arg[0]? arg[0][35] : 0;
  a44=arg[4]? arg[4][350] : 0;
  a43=(a43-a44);
  a42=(a42*a43);
  a40=(a40+a42);
  a35=(a35+a40);
  a21=(a21+a35);
  a35=arg[4]? arg[4][35] : 0;
  a40=arg[0]? arg[0][36] : 0;
  a42=arg[4]? arg[4][351] : 0;
  a40=(a40-a42);
  a35=(a35*a40);
  a42=arg[4]? arg[4][36] : 0;
  a44=arg[1]? arg[1][0] : 0;
  a42=(a42*a44);
  a35=(a35+a42);
  a42=arg[4]? arg[4][37] : 0;
  a45=arg[1]? arg[1][1] : 0;
  a42=(a42*a45);
  a46=arg[4]? arg[4][38] : 0;
  a47=arg[1]? arg[1][2] : 0;
  a46=(a46*a47);
  a48=arg[4]? arg[4][39] : 0;
  a49=arg[1]? arg[1][3] : 0;
  a48=(a48*a49);
  a46=(a46+a48);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][321] : 0;
  a01=arg[4]? arg[4][40] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][41] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][42] : 0;
  a09=(a09*a05);
  a21=arg[4]? arg[4][43] : 0;
  a21=(a21*a12);
  a35=arg[4]? arg[4][44] : 0;
  a35=(a35*a04);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][45] : 0;
  a09=(a09*a10);
  a21=arg[4]? arg[4][46] : 0;
  a21=(a21*a18);
  a09=(a09+a21);
  a21=arg[4]? arg[4][47] : 0;
  a21=(a21*a19);
  a35=arg[4]? arg[4][48] : 0;
  a35=(a35*a16);
  a42=arg[4]? arg[4][49] : 0;
  a42=(a42*a02);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][50] : 0;
  a09=(a09*a14);
  a21=arg[4]? arg[4][51] : 0;
  a21=(a21*a03);
  a09=(a09+a21);
  a21=arg[4]? arg[4][52] : 0;
  a21=(a21*a07);
  a35=arg[4]? arg[4][53] : 0;
  a35=(a35*a20);
  a42=arg[4]? arg[4][54] : 0;
  a42=(a42*a22);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][55] : 0;
  a21=(a21*a13);
  a35=arg[4]? arg[4][56] : 0;
  a35=(a35*a23);
  a21=(a21+a35);
  a35=arg[4]? arg[4][57] : 0;
  a35=(a35*a24);
  a42=arg[4]? arg[4][58] : 0;
  a42=(a42*a26);
  a46=arg[4]? arg[4][59] : 0;
  a46=(a46*a28);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][60] : 0;
  a09=(a09*a11);
  a21=arg[4]? arg[4][61] : 0;
  a21=(a21*a25);
  a09=(a09+a21);
  a21=arg[4]? arg[4][62] : 0;
  a21=(a21*a27);
  a35=arg[4]? arg[4][63] : 0;
  a35=(a35*a30);
  a42=arg[4]? arg[4][64] : 0;
  a42=(a42*a32);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][65] : 0;
  a21=(a21*a29);
  a35=arg[4]? arg[4][66] : 0;
  a35=(a35*a33);
  a21=(a21+a35);
  a35=arg[4]? arg[4][67] : 0;
  a35=(a35*a34);
  a42=arg[4]? arg[4][68] : 0;
  a42=(a42*a36);
  a46=arg[4]? arg[4][69] : 0;
  a46=(a46*a38);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][70] : 0;
  a21=(a21*a31);
  a35=arg[4]? arg[4][71] : 0;
  a35=(a35*a37);
  a21=(a21+a35);
  a35=arg[4]? arg[4][72] : 0;
  a35=(a35*a39);
  a42=arg[4]? arg[4][73] : 0;
  a42=(a42*a41);
  a46=arg[4]? arg[4][74] : 0;
  a46=(a46*a43);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a35=arg[4]? arg[4][75] : 0;
  a35=(a35*a40);
  a42=arg[4]? arg[4][76] : 0;
  a42=(a42*a44);
  a35=(a35+a42);
  a42=arg[4]? arg[4][77] : 0;
  a42=(a42*a45);
  a46=arg[4]? arg[4][78] : 0;
  a46=(a46*a47);
  a48=arg[4]? arg[4][79] : 0;
  a48=(a48*a49);
  a46=(a46+a48);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][322] : 0;
  a01=arg[4]? arg[4][80] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][81] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][82] : 0;
  a09=(a09*a05);
  a21=arg[4]? arg[4][83] : 0;
  a21=(a21*a12);
  a35=arg[4]? arg[4][84] : 0;
  a35=(a35*a04);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][85] : 0;
  a09=(a09*a10);
  a21=arg[4]? arg[4][86] : 0;
  a21=(a21*a18);
  a09=(a09+a21);
  a21=arg[4]? arg[4][87] : 0;
  a21=(a21*a19);
  a35=arg[4]? arg[4][88] : 0;
  a35=(a35*a16);
  a42=arg[4]? arg[4][89] : 0;
  a42=(a42*a02);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][90] : 0;
  a09=(a09*a14);
  a21=arg[4]? arg[4][91] : 0;
  a21=(a21*a03);
  a09=(a09+a21);
  a21=arg[4]? arg[4][92] : 0;
  a21=(a21*a07);
  a35=arg[4]? arg[4][93] : 0;
  a35=(a35*a20);
  a42=arg[4]? arg[4][94] : 0;
  a42=(a42*a22);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][95] : 0;
  a21=(a21*a13);
  a35=arg[4]? arg[4][96] : 0;
  a35=(a35*a23);
  a21=(a21+a35);
  a35=arg[4]? arg[4][97] : 0;
  a35=(a35*a24);
  a42=arg[4]? arg[4][98] : 0;
  a42=(a42*a26);
  a46=arg[4]? arg[4][99] : 0;
  a46=(a46*a28);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][100] : 0;
  a09=(a09*a11);
  a21=arg[4]? arg[4][101] : 0;
  a21=(a21*a25);
  a09=(a09+a21);
  a21=arg[4]? arg[4][102] : 0;
  a21=(a21*a27);
  a35=arg[4]? arg[4][103] : 0;
  a35=(a35*a30);
  a42=arg[4]? arg[4][104] : 0;
  a42=(a42*a32);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][105] : 0;
  a21=(a21*a29);
  a35=arg[4]? arg[4][106] : 0;
  a35=(a35*a33);
  a21=(a21+a35);
  a35=arg[4]? arg[4][107] : 0;
  a35=(a35*a34);
  a42=arg[4]? arg[4][108] : 0;
  a42=(a42*a36);
  a46=arg[4]? arg[4][109] : 0;
  a46=(a46*a38);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][110] : 0;
  a21=(a21*a31);
  a35=arg[4]? arg[4][111] : 0;
  a35=(a35*a37);
  a21=(a21+a35);
  a35=arg[4]? arg[4][112] : 0;
  a35=(a35*a39);
  a42=arg[4]? arg[4][113] : 0;
  a42=(a42*a41);
  a46=arg[4]? arg[4][114] : 0;
  a46=(a46*a43);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a35=arg[4]? arg[4][115] : 0;
  a35=(a35*a40);
  a42=arg[4]? arg[4][116] : 0;
  a42=(a42*a44);
  a35=(a35+a42);
  a42=arg[4]? arg[4][117] : 0;
  a42=(a42*a45);
  a46=arg[4]? arg[4][118] : 0;
  a46=(a46*a47);
  a48=arg[4]? arg[4][119] : 0;
  a48=(a48*a49);
  a46=(a46+a48);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[4]? arg[4][323] : 0;
  a01=arg[4]? arg[4][120] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][121] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][122] : 0;
  a09=(a09*a05);
  a21=arg[4]? arg[4][123] : 0;
  a21=(a21*a12);
  a35=arg[4]? arg[4][124] : 0;
  a35=(a35*a04);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][125] : 0;
  a09=(a09*a10);
  a21=arg[4]? arg[4][126] : 0;
  a21=(a21*a18);
  a09=(a09+a21);
  a21=arg[4]? arg[4][127] : 0;
  a21=(a21*a19);
  a35=arg[4]? arg[4][128] : 0;
  a35=(a35*a16);
  a42=arg[4]? arg[4][129] : 0;
  a42=(a42*a02);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][130] : 0;
  a09=(a09*a14);
  a21=arg[4]? arg[4][131] : 0;
  a21=(a21*a03);
  a09=(a09+a21);
  a21=arg[4]? arg[4][132] : 0;
  a21=(a21*a07);
  a35=arg[4]? arg[4][133] : 0;
  a35=(a35*a20);
  a42=arg[4]? arg[4][134] : 0;
  a42=(a42*a22);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][135] : 0;
  a21=(a21*a13);
  a35=arg[4]? arg[4][136] : 0;
  a35=(a35*a23);
  a21=(a21+a35);
  a35=arg[4]? arg[4][137] : 0;
  a35=(a35*a24);
  a42=arg[4]? arg[4][138] : 0;
  a42=(a42*a26);
  a46=arg[4]? arg[4][139] : 0;
  a46=(a46*a28);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][140] : 0;
  a09=(a09*a11);
  a21=arg[4]? arg[4][141] : 0;
  a21=(a21*a25);
  a09=(a09+a21);
  a21=arg[4]? arg[4][142] : 0;
  a21=(a21*a27);
  a35=arg[4]? arg[4][143] : 0;
  a35=(a35*a30);
  a42=arg[4]? arg[4][144] : 0;
  a42=(a42*a32);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][145] : 0;
  a21=(a21*a29);
  a35=arg[4]? arg[4][146] : 0;
  a35=(a35*a33);
  a21=(a21+a35);
  a35=arg[4]? arg[4][147] : 0;
  a35=(a35*a34);
  a42=arg[4]? arg[4][148] : 0;
  a42=(a42*a36);
  a46=arg[4]? arg[4][149] : 0;
  a46=(a46*a38);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][150] : 0;
  a21=(a21*a31);
  a35=arg[4]? arg[4][151] : 0;
  a35=(a35*a37);
  a21=(a21+a35);
  a35=arg[4]? arg[4][152] : 0;
  a35=(a35*a39);
  a42=arg[4]? arg[4][153] : 0;
  a42=(a42*a41);
  a46=arg[4]? arg[4][154] : 0;
  a46=(a46*a43);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a35=arg[4]? arg[4][155] : 0;
  a35=(a35*a40);
  a42=arg[4]? arg[4][156] : 0;
  a42=(a42*a44);
  a35=(a35+a42);
  a42=arg[4]? arg[4][157] : 0;
  a42=(a42*a45);
  a46=arg[4]? arg[4][158] : 0;
  a46=(a46*a47);
  a48=arg[4]? arg[4][159] : 0;
  a48=(a48*a49);
  a46=(a46+a48);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][3]=a00;
  a00=arg[4]? arg[4][324] : 0;
  a01=arg[4]? arg[4][160] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][161] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][162] : 0;
  a09=(a09*a05);
  a21=arg[4]? arg[4][163] : 0;
  a21=(a21*a12);
  a35=arg[4]? arg[4][164] : 0;
  a35=(a35*a04);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][165] : 0;
  a09=(a09*a10);
  a21=arg[4]? arg[4][166] : 0;
  a21=(a21*a18);
  a09=(a09+a21);
  a21=arg[4]? arg[4][167] : 0;
  a21=(a21*a19);
  a35=arg[4]? arg[4][168] : 0;
  a35=(a35*a16);
  a42=arg[4]? arg[4][169] : 0;
  a42=(a42*a02);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][170] : 0;
  a09=(a09*a14);
  a21=arg[4]? arg[4][171] : 0;
  a21=(a21*a03);
  a09=(a09+a21);
  a21=arg[4]? arg[4][172] : 0;
  a21=(a21*a07);
  a35=arg[4]? arg[4][173] : 0;
  a35=(a35*a20);
  a42=arg[4]? arg[4][174] : 0;
  a42=(a42*a22);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][175] : 0;
  a21=(a21*a13);
  a35=arg[4]? arg[4][176] : 0;
  a35=(a35*a23);
  a21=(a21+a35);
  a35=arg[4]? arg[4][177] : 0;
  a35=(a35*a24);
  a42=arg[4]? arg[4][178] : 0;
  a42=(a42*a26);
  a46=arg[4]? arg[4][179] : 0;
  a46=(a46*a28);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][180] : 0;
  a09=(a09*a11);
  a21=arg[4]? arg[4][181] : 0;
  a21=(a21*a25);
  a09=(a09+a21);
  a21=arg[4]? arg[4][182] : 0;
  a21=(a21*a27);
  a35=arg[4]? arg[4][183] : 0;
  a35=(a35*a30);
  a42=arg[4]? arg[4][184] : 0;
  a42=(a42*a32);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][185] : 0;
  a21=(a21*a29);
  a35=arg[4]? arg[4][186] : 0;
  a35=(a35*a33);
  a21=(a21+a35);
  a35=arg[4]? arg[4][187] : 0;
  a35=(a35*a34);
  a42=arg[4]? arg[4][188] : 0;
  a42=(a42*a36);
  a46=arg[4]? arg[4][189] : 0;
  a46=(a46*a38);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][190] : 0;
  a21=(a21*a31);
  a35=arg[4]? arg[4][191] : 0;
  a35=(a35*a37);
  a21=(a21+a35);
  a35=arg[4]? arg[4][192] : 0;
  a35=(a35*a39);
  a42=arg[4]? arg[4][193] : 0;
  a42=(a42*a41);
  a46=arg[4]? arg[4][194] : 0;
  a46=(a46*a43);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a35=arg[4]? arg[4][195] : 0;
  a35=(a35*a40);
  a42=arg[4]? arg[4][196] : 0;
  a42=(a42*a44);
  a35=(a35+a42);
  a42=arg[4]? arg[4][197] : 0;
  a42=(a42*a45);
  a46=arg[4]? arg[4][198] : 0;
  a46=(a46*a47);
  a48=arg[4]? arg[4][199] : 0;
  a48=(a48*a49);
  a46=(a46+a48);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][4]=a00;
  a00=arg[4]? arg[4][325] : 0;
  a01=arg[4]? arg[4][200] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][201] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][202] : 0;
  a09=(a09*a05);
  a21=arg[4]? arg[4][203] : 0;
  a21=(a21*a12);
  a35=arg[4]? arg[4][204] : 0;
  a35=(a35*a04);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][205] : 0;
  a09=(a09*a10);
  a21=arg[4]? arg[4][206] : 0;
  a21=(a21*a18);
  a09=(a09+a21);
  a21=arg[4]? arg[4][207] : 0;
  a21=(a21*a19);
  a35=arg[4]? arg[4][208] : 0;
  a35=(a35*a16);
  a42=arg[4]? arg[4][209] : 0;
  a42=(a42*a02);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][210] : 0;
  a09=(a09*a14);
  a21=arg[4]? arg[4][211] : 0;
  a21=(a21*a03);
  a09=(a09+a21);
  a21=arg[4]? arg[4][212] : 0;
  a21=(a21*a07);
  a35=arg[4]? arg[4][213] : 0;
  a35=(a35*a20);
  a42=arg[4]? arg[4][214] : 0;
  a42=(a42*a22);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][215] : 0;
  a21=(a21*a13);
  a35=arg[4]? arg[4][216] : 0;
  a35=(a35*a23);
  a21=(a21+a35);
  a35=arg[4]? arg[4][217] : 0;
  a35=(a35*a24);
  a42=arg[4]? arg[4][218] : 0;
  a42=(a42*a26);
  a46=arg[4]? arg[4][219] : 0;
  a46=(a46*a28);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][220] : 0;
  a09=(a09*a11);
  a21=arg[4]? arg[4][221] : 0;
  a21=(a21*a25);
  a09=(a09+a21);
  a21=arg[4]? arg[4][222] : 0;
  a21=(a21*a27);
  a35=arg[4]? arg[4][223] : 0;
  a35=(a35*a30);
  a42=arg[4]? arg[4][224] : 0;
  a42=(a42*a32);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][225] : 0;
  a21=(a21*a29);
  a35=arg[4]? arg[4][226] : 0;
  a35=(a35*a33);
  a21=(a21+a35);
  a35=arg[4]? arg[4][227] : 0;
  a35=(a35*a34);
  a42=arg[4]? arg[4][228] : 0;
  a42=(a42*a36);
  a46=arg[4]? arg[4][229] : 0;
  a46=(a46*a38);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][230] : 0;
  a21=(a21*a31);
  a35=arg[4]? arg[4][231] : 0;
  a35=(a35*a37);
  a21=(a21+a35);
  a35=arg[4]? arg[4][232] : 0;
  a35=(a35*a39);
  a42=arg[4]? arg[4][233] : 0;
  a42=(a42*a41);
  a46=arg[4]? arg[4][234] : 0;
  a46=(a46*a43);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a35=arg[4]? arg[4][235] : 0;
  a35=(a35*a40);
  a42=arg[4]? arg[4][236] : 0;
  a42=(a42*a44);
  a35=(a35+a42);
  a42=arg[4]? arg[4][237] : 0;
  a42=(a42*a45);
  a46=arg[4]? arg[4][238] : 0;
  a46=(a46*a47);
  a48=arg[4]? arg[4][239] : 0;
  a48=(a48*a49);
  a46=(a46+a48);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][5]=a00;
  a00=arg[4]? arg[4][326] : 0;
  a01=arg[4]? arg[4][240] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][241] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][242] : 0;
  a09=(a09*a05);
  a21=arg[4]? arg[4][243] : 0;
  a21=(a21*a12);
  a35=arg[4]? arg[4][244] : 0;
  a35=(a35*a04);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][245] : 0;
  a09=(a09*a10);
  a21=arg[4]? arg[4][246] : 0;
  a21=(a21*a18);
  a09=(a09+a21);
  a21=arg[4]? arg[4][247] : 0;
  a21=(a21*a19);
  a35=arg[4]? arg[4][248] : 0;
  a35=(a35*a16);
  a42=arg[4]? arg[4][249] : 0;
  a42=(a42*a02);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][250] : 0;
  a09=(a09*a14);
  a21=arg[4]? arg[4][251] : 0;
  a21=(a21*a03);
  a09=(a09+a21);
  a21=arg[4]? arg[4][252] : 0;
  a21=(a21*a07);
  a35=arg[4]? arg[4][253] : 0;
  a35=(a35*a20);
  a42=arg[4]? arg[4][254] : 0;
  a42=(a42*a22);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][255] : 0;
  a21=(a21*a13);
  a35=arg[4]? arg[4][256] : 0;
  a35=(a35*a23);
  a21=(a21+a35);
  a35=arg[4]? arg[4][257] : 0;
  a35=(a35*a24);
  a42=arg[4]? arg[4][258] : 0;
  a42=(a42*a26);
  a46=arg[4]? arg[4][259] : 0;
  a46=(a46*a28);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][260] : 0;
  a09=(a09*a11);
  a21=arg[4]? arg[4][261] : 0;
  a21=(a21*a25);
  a09=(a09+a21);
  a21=arg[4]? arg[4][262] : 0;
  a21=(a21*a27);
  a35=arg[4]? arg[4][263] : 0;
  a35=(a35*a30);
  a42=arg[4]? arg[4][264] : 0;
  a42=(a42*a32);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][265] : 0;
  a21=(a21*a29);
  a35=arg[4]? arg[4][266] : 0;
  a35=(a35*a33);
  a21=(a21+a35);
  a35=arg[4]? arg[4][267] : 0;
  a35=(a35*a34);
  a42=arg[4]? arg[4][268] : 0;
  a42=(a42*a36);
  a46=arg[4]? arg[4][269] : 0;
  a46=(a46*a38);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a21=arg[4]? arg[4][270] : 0;
  a21=(a21*a31);
  a35=arg[4]? arg[4][271] : 0;
  a35=(a35*a37);
  a21=(a21+a35);
  a35=arg[4]? arg[4][272] : 0;
  a35=(a35*a39);
  a42=arg[4]? arg[4][273] : 0;
  a42=(a42*a41);
  a46=arg[4]? arg[4][274] : 0;
  a46=(a46*a43);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a35=arg[4]? arg[4][275] : 0;
  a35=(a35*a40);
  a42=arg[4]? arg[4][276] : 0;
  a42=(a42*a44);
  a35=(a35+a42);
  a42=arg[4]? arg[4][277] : 0;
  a42=(a42*a45);
  a46=arg[4]? arg[4][278] : 0;
  a46=(a46*a47);
  a48=arg[4]? arg[4][279] : 0;
  a48=(a48*a49);
  a46=(a46+a48);
  a42=(a42+a46);
  a35=(a35+a42);
  a21=(a21+a35);
  a09=(a09+a21);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][6]=a00;
  a00=arg[4]? arg[4][327] : 0;
  a01=arg[4]? arg[4][280] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][281] : 0;
  a09=(a09*a08);
  a01=(a01+a09);
  a09=arg[4]? arg[4][282] : 0;
  a09=(a09*a05);
  a21=arg[4]? arg[4][283] : 0;
  a21=(a21*a12);
  a12=arg[4]? arg[4][284] : 0;
  a12=(a12*a04);
  a21=(a21+a12);
  a09=(a09+a21);
  a01=(a01+a09);
  a09=arg[4]? arg[4][285] : 0;
  a09=(a09*a10);
  a10=arg[4]? arg[4][286] : 0;
  a10=(a10*a18);
  a09=(a09+a10);
  a10=arg[4]? arg[4][287] : 0;
  a10=(a10*a19);
  a19=arg[4]? arg[4][288] : 0;
  a19=(a19*a16);
  a18=arg[4]? arg[4][289] : 0;
  a18=(a18*a02);
  a19=(a19+a18);
  a10=(a10+a19);
  a09=(a09+a10);
  a01=(a01+a09);
  a09=arg[4]? arg[4][290] : 0;
  a09=(a09*a14);
  a14=arg[4]? arg[4][291] : 0;
  a14=(a14*a03);
  a09=(a09+a14);
  a14=arg[4]? arg[4][292] : 0;
  a14=(a14*a07);
  a07=arg[4]? arg[4][293] : 0;
  a07=(a07*a20);
  a20=arg[4]? arg[4][294] : 0;
  a20=(a20*a22);
  a07=(a07+a20);
  a14=(a14+a07);
  a09=(a09+a14);
  a14=arg[4]? arg[4][295] : 0;
  a14=(a14*a13);
  a13=arg[4]? arg[4][296] : 0;
  a13=(a13*a23);
  a14=(a14+a13);
  a13=arg[4]? arg[4][297] : 0;
  a13=(a13*a24);
  a24=arg[4]? arg[4][298] : 0;
  a24=(a24*a26);
  a26=arg[4]? arg[4][299] : 0;
  a26=(a26*a28);
  a24=(a24+a26);
  a13=(a13+a24);
  a14=(a14+a13);
  a09=(a09+a14);
  a01=(a01+a09);
  a09=arg[4]? arg[4][300] : 0;
  a09=(a09*a11);
  a11=arg[4]? arg[4][301] : 0;
  a11=(a11*a25);
  a09=(a09+a11);
  a11=arg[4]? arg[4][302] : 0;
  a11=(a11*a27);
  a27=arg[4]? arg[4][303] : 0;
  a27=(a27*a30);
  a30=arg[4]? arg[4][304] : 0;
  a30=(a30*a32);
  a27=(a27+a30);
  a11=(a11+a27);
  a09=(a09+a11);
  a11=arg[4]? arg[4][305] : 0;
  a11=(a11*a29);
  a29=arg[4]? arg[4][306] : 0;
  a29=(a29*a33);
  a11=(a11+a29);
  a29=arg[4]? arg[4][307] : 0;
  a29=(a29*a34);
  a34=arg[4]? arg[4][308] : 0;
  a34=(a34*a36);
  a36=arg[4]? arg[4][309] : 0;
  a36=(a36*a38);
  a34=(a34+a36);
  a29=(a29+a34);
  a11=(a11+a29);
  a09=(a09+a11);
  a11=arg[4]? arg[4][310] : 0;
  a11=(a11*a31);
  a31=arg[4]? arg[4][311] : 0;
  a31=(a31*a37);
  a11=(a11+a31);
  a31=arg[4]? arg[4][312] : 0;
  a31=(a31*a39);
  a39=arg[4]? arg[4][313] : 0;
  a39=(a39*a41);
  a41=arg[4]? arg[4][314] : 0;
  a41=(a41*a43);
  a39=(a39+a41);
  a31=(a31+a39);
  a11=(a11+a31);
  a31=arg[4]? arg[4][315] : 0;
  a31=(a31*a40);
  a40=arg[4]? arg[4][316] : 0;
  a40=(a40*a44);
  a31=(a31+a40);
  a40=arg[4]? arg[4][317] : 0;
  a40=(a40*a45);
  a39=arg[4]? arg[4][318] : 0;
  a39=(a39*a47);
  a41=arg[4]? arg[4][319] : 0;
  a41=(a41*a49);
  a39=(a39+a41);
  a40=(a40+a39);
  a31=(a31+a40);
  a11=(a11+a31);
  a09=(a09+a11);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a15);
  a00=casadi_fmin(a00,a17);
  if (res[0]!=0) res[0][7]=a00;
  a00=arg[4]? arg[4][353] : 0;
  a17=(-a00);
  a06=casadi_fmax(a06,a17);
  a06=casadi_fmin(a06,a00);
  a15=arg[5]? arg[5][0] : 0;
  a06=(a06*a15);
  a44=(a44+a06);
  a06=arg[4]? arg[4][352] : 0;
  a01=(-a06);
  a44=casadi_fmax(a44,a01);
  a44=casadi_fmin(a44,a06);
  if (res[1]!=0) res[1][0]=a44;
  a08=casadi_fmax(a08,a17);
  a08=casadi_fmin(a08,a00);
  a08=(a08*a15);
  a45=(a45+a08);
  a45=casadi_fmax(a45,a01);
  a45=casadi_fmin(a45,a06);
  if (res[1]!=0) res[1][1]=a45;
  a05=casadi_fmax(a05,a17);
  a05=casadi_fmin(a05,a00);
  a05=(a05*a15);
  a47=(a47+a05);
  a47=casadi_fmax(a47,a01);
  a47=casadi_fmin(a47,a06);
  if (res[1]!=0) res[1][2]=a47;
  a47=arg[4]? arg[4][354] : 0;
  a05=(-a47);
  a16=casadi_fmax(a16,a05);
  a16=casadi_fmin(a16,a47);
  a16=(a16*a15);
  a49=(a49+a16);
  a49=casadi_fmax(a49,a01);
  a49=casadi_fmin(a49,a06);
  if (res[1]!=0) res[1][3]=a49;
  return 0;
}

int octo_coax_x8_paper_lqr_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_lqr_kernel_controller_unrolled(const casadi_real* x, const casadi_real* xc, const casadi_real* ref, const casadi_real* p, const casadi_real* k, const casadi_real* dt, casadi_real* u, casadi_real* xc_next, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int octo_coax_x8_paper_lqr_kernel_controller_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_lqr_kernel_controller_release(int mem) {
}

void octo_coax_x8_paper_lqr_kernel_controller_incref(void) {
}

void octo_coax_x8_paper_lqr_kernel_controller_decref(void) {
}

casadi_int octo_coax_x8_paper_lqr_kernel_controller_n_in(void) { return 6;}

casadi_int octo_coax_x8_paper_lqr_kernel_controller_n_out(void) { return 2;}

casadi_real octo_coax_x8_paper_lqr_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_lqr_kernel_controller_name_in(casadi_int i) {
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

const char* octo_coax_x8_paper_lqr_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "xc_next";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_lqr_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* octo_coax_x8_paper_lqr_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_lqr_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_lqr_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_lqr_kernel_ground:(x[37])->(x_ground[37]) */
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

int octo_coax_x8_paper_lqr_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_lqr_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_lqr_kernel_ground_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_lqr_kernel_ground_release(int mem) {
}

void octo_coax_x8_paper_lqr_kernel_ground_incref(void) {
}

void octo_coax_x8_paper_lqr_kernel_ground_decref(void) {
}

casadi_int octo_coax_x8_paper_lqr_kernel_ground_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_lqr_kernel_ground_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_lqr_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_lqr_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_lqr_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_lqr_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_lqr_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_lqr_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_lqr_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_lqr_kernel_dynamics_setup:(i0[47])->(o0[14]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int octo_coax_x8_paper_lqr_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_lqr_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_lqr_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_lqr_kernel_dynamics_setup_release(int mem) {
}

void octo_coax_x8_paper_lqr_kernel_dynamics_setup_incref(void) {
}

void octo_coax_x8_paper_lqr_kernel_dynamics_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_lqr_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_lqr_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_lqr_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_lqr_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_lqr_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_lqr_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_lqr_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int octo_coax_x8_paper_lqr_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_lqr_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_lqr_kernel_controller_setup:(i0[47],i1[355],i2)->(o0[4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0;
  a0=arg[1]? arg[1][353] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[1]? arg[1][352] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[1]? arg[1][354] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][2]=a0;
  a0=5.0000000000000000e-01;
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

int octo_coax_x8_paper_lqr_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_lqr_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_lqr_kernel_controller_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_lqr_kernel_controller_setup_release(int mem) {
}

void octo_coax_x8_paper_lqr_kernel_controller_setup_incref(void) {
}

void octo_coax_x8_paper_lqr_kernel_controller_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_lqr_kernel_controller_setup_n_in(void) { return 3;}

casadi_int octo_coax_x8_paper_lqr_kernel_controller_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_lqr_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_lqr_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_lqr_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_lqr_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_lqr_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_lqr_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_lqr_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


