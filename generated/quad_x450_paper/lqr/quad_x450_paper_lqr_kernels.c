/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) quad_x450_paper_lqr_casadi_ ## ID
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
void quad_x450_paper_lqr_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int quad_x450_paper_lqr_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int quad_x450_paper_lqr_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {25, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {35, 1, 1};
static const casadi_int casadi_s4[3] = {131, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};

/* quad_x450_paper_lqr_kernel_controller:(x[25],xc[4],ref[14],p[35],k[131],dt)->(u[4],xc_next[4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36;
  a00=arg[4]? arg[4][112] : 0;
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
  a05=arg[4]? arg[4][2] : 0;
  a10=arg[0]? arg[0][2] : 0;
  a11=arg[2]? arg[2][2] : 0;
  a10=(a10-a11);
  a05=(a05*a10);
  a09=(a09+a05);
  a01=(a01+a09);
  a09=arg[4]? arg[4][3] : 0;
  a05=arg[0]? arg[0][3] : 0;
  a11=arg[2]? arg[2][3] : 0;
  a05=(a05-a11);
  a11=(a04*a05);
  a12=arg[0]? arg[0][4] : 0;
  a13=arg[2]? arg[2][4] : 0;
  a12=(a12-a13);
  a13=(a07*a12);
  a11=(a11+a13);
  a09=(a09*a11);
  a13=arg[4]? arg[4][4] : 0;
  a04=(a04*a12);
  a07=(a07*a05);
  a04=(a04-a07);
  a13=(a13*a04);
  a09=(a09+a13);
  a13=arg[4]? arg[4][5] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a05=arg[2]? arg[2][5] : 0;
  a07=(a07-a05);
  a13=(a13*a07);
  a05=arg[4]? arg[4][6] : 0;
  a12=arg[0]? arg[0][6] : 0;
  a14=(a03*a12);
  a15=arg[0]? arg[0][9] : 0;
  a16=(a02*a15);
  a14=(a14+a16);
  a16=0.;
  a14=(a14<a16);
  a17=-1.;
  a17=(a14?a17:0);
  a14=(!a14);
  a18=1.;
  a14=(a14?a18:0);
  a17=(a17+a14);
  a17=(2.*a17);
  a14=arg[0]? arg[0][7] : 0;
  a19=(a03*a14);
  a20=arg[0]? arg[0][8] : 0;
  a21=(a02*a20);
  a19=(a19+a21);
  a19=(a17*a19);
  a05=(a05*a19);
  a13=(a13+a05);
  a09=(a09+a13);
  a01=(a01+a09);
  a09=arg[4]? arg[4][7] : 0;
  a20=(a03*a20);
  a14=(a02*a14);
  a20=(a20-a14);
  a20=(a17*a20);
  a09=(a09*a20);
  a14=arg[4]? arg[4][8] : 0;
  a03=(a03*a15);
  a02=(a02*a12);
  a03=(a03-a02);
  a17=(a17*a03);
  a14=(a14*a17);
  a03=arg[4]? arg[4][9] : 0;
  a02=arg[0]? arg[0][10] : 0;
  a03=(a03*a02);
  a14=(a14+a03);
  a09=(a09+a14);
  a14=arg[4]? arg[4][10] : 0;
  a03=arg[0]? arg[0][11] : 0;
  a14=(a14*a03);
  a12=arg[4]? arg[4][11] : 0;
  a15=arg[0]? arg[0][12] : 0;
  a12=(a12*a15);
  a14=(a14+a12);
  a12=arg[4]? arg[4][12] : 0;
  a13=arg[0]? arg[0][13] : 0;
  a05=arg[4]? arg[4][116] : 0;
  a13=(a13-a05);
  a12=(a12*a13);
  a05=arg[4]? arg[4][13] : 0;
  a21=arg[0]? arg[0][14] : 0;
  a22=arg[4]? arg[4][117] : 0;
  a21=(a21-a22);
  a05=(a05*a21);
  a12=(a12+a05);
  a14=(a14+a12);
  a09=(a09+a14);
  a01=(a01+a09);
  a09=arg[4]? arg[4][14] : 0;
  a14=arg[0]? arg[0][15] : 0;
  a12=arg[4]? arg[4][118] : 0;
  a14=(a14-a12);
  a09=(a09*a14);
  a12=arg[4]? arg[4][15] : 0;
  a05=arg[0]? arg[0][16] : 0;
  a22=arg[4]? arg[4][119] : 0;
  a05=(a05-a22);
  a12=(a12*a05);
  a22=arg[4]? arg[4][16] : 0;
  a23=arg[0]? arg[0][17] : 0;
  a24=arg[4]? arg[4][120] : 0;
  a23=(a23-a24);
  a22=(a22*a23);
  a12=(a12+a22);
  a09=(a09+a12);
  a12=arg[4]? arg[4][17] : 0;
  a22=arg[0]? arg[0][18] : 0;
  a24=arg[4]? arg[4][121] : 0;
  a22=(a22-a24);
  a12=(a12*a22);
  a24=arg[4]? arg[4][18] : 0;
  a25=arg[0]? arg[0][19] : 0;
  a26=arg[4]? arg[4][122] : 0;
  a25=(a25-a26);
  a24=(a24*a25);
  a12=(a12+a24);
  a24=arg[4]? arg[4][19] : 0;
  a26=arg[0]? arg[0][20] : 0;
  a27=arg[4]? arg[4][123] : 0;
  a26=(a26-a27);
  a24=(a24*a26);
  a27=arg[4]? arg[4][20] : 0;
  a28=arg[0]? arg[0][21] : 0;
  a29=arg[4]? arg[4][124] : 0;
  a28=(a28-a29);
  a27=(a27*a28);
  a24=(a24+a27);
  a12=(a12+a24);
  a09=(a09+a12);
  a12=arg[4]? arg[4][21] : 0;
  a24=arg[0]? arg[0][22] : 0;
  a27=arg[4]? arg[4][125] : 0;
  a24=(a24-a27);
  a12=(a12*a24);
  a27=arg[4]? arg[4][22] : 0;
  a29=arg[0]? arg[0][23] : 0;
  a30=arg[4]? arg[4][126] : 0;
  a29=(a29-a30);
  a27=(a27*a29);
  a30=arg[4]? arg[4][23] : 0;
  a31=arg[0]? arg[0][24] : 0;
  a32=arg[4]? arg[4][127] : 0;
  a31=(a31-a32);
  a30=(a30*a31);
  a27=(a27+a30);
  a12=(a12+a27);
  a27=arg[4]? arg[4][24] : 0;
  a30=arg[1]? arg[1][0] : 0;
  a27=(a27*a30);
  a32=arg[4]? arg[4][25] : 0;
  a33=arg[1]? arg[1][1] : 0;
  a32=(a32*a33);
  a27=(a27+a32);
  a32=arg[4]? arg[4][26] : 0;
  a34=arg[1]? arg[1][2] : 0;
  a32=(a32*a34);
  a35=arg[4]? arg[4][27] : 0;
  a36=arg[1]? arg[1][3] : 0;
  a35=(a35*a36);
  a32=(a32+a35);
  a27=(a27+a32);
  a12=(a12+a27);
  a09=(a09+a12);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a16);
  a00=casadi_fmin(a00,a18);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[4]? arg[4][113] : 0;
  a01=arg[4]? arg[4][28] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][29] : 0;
  a09=(a09*a08);
  a12=arg[4]? arg[4][30] : 0;
  a12=(a12*a10);
  a09=(a09+a12);
  a01=(a01+a09);
  a09=arg[4]? arg[4][31] : 0;
  a09=(a09*a11);
  a12=arg[4]? arg[4][32] : 0;
  a12=(a12*a04);
  a09=(a09+a12);
  a12=arg[4]? arg[4][33] : 0;
  a12=(a12*a07);
  a27=arg[4]? arg[4][34] : 0;
  a27=(a27*a19);
  a12=(a12+a27);
  a09=(a09+a12);
  a01=(a01+a09);
  a09=arg[4]? arg[4][35] : 0;
  a09=(a09*a20);
  a12=arg[4]? arg[4][36] : 0;
  a12=(a12*a17);
  a27=arg[4]? arg[4][37] : 0;
  a27=(a27*a02);
  a12=(a12+a27);
  a09=(a09+a12);
  a12=arg[4]? arg[4][38] : 0;
  a12=(a12*a03);
  a27=arg[4]? arg[4][39] : 0;
  a27=(a27*a15);
  a12=(a12+a27);
  a27=arg[4]? arg[4][40] : 0;
  a27=(a27*a13);
  a32=arg[4]? arg[4][41] : 0;
  a32=(a32*a21);
  a27=(a27+a32);
  a12=(a12+a27);
  a09=(a09+a12);
  a01=(a01+a09);
  a09=arg[4]? arg[4][42] : 0;
  a09=(a09*a14);
  a12=arg[4]? arg[4][43] : 0;
  a12=(a12*a05);
  a27=arg[4]? arg[4][44] : 0;
  a27=(a27*a23);
  a12=(a12+a27);
  a09=(a09+a12);
  a12=arg[4]? arg[4][45] : 0;
  a12=(a12*a22);
  a27=arg[4]? arg[4][46] : 0;
  a27=(a27*a25);
  a12=(a12+a27);
  a27=arg[4]? arg[4][47] : 0;
  a27=(a27*a26);
  a32=arg[4]? arg[4][48] : 0;
  a32=(a32*a28);
  a27=(a27+a32);
  a12=(a12+a27);
  a09=(a09+a12);
  a12=arg[4]? arg[4][49] : 0;
  a12=(a12*a24);
  a27=arg[4]? arg[4][50] : 0;
  a27=(a27*a29);
  a32=arg[4]? arg[4][51] : 0;
  a32=(a32*a31);
  a27=(a27+a32);
  a12=(a12+a27);
  a27=arg[4]? arg[4][52] : 0;
  a27=(a27*a30);
  a32=arg[4]? arg[4][53] : 0;
  a32=(a32*a33);
  a27=(a27+a32);
  a32=arg[4]? arg[4][54] : 0;
  a32=(a32*a34);
  a35=arg[4]? arg[4][55] : 0;
  a35=(a35*a36);
  a32=(a32+a35);
  a27=(a27+a32);
  a12=(a12+a27);
  a09=(a09+a12);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a16);
  a00=casadi_fmin(a00,a18);
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[4]? arg[4][114] : 0;
  a01=arg[4]? arg[4][56] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][57] : 0;
  a09=(a09*a08);
  a12=arg[4]? arg[4][58] : 0;
  a12=(a12*a10);
  a09=(a09+a12);
  a01=(a01+a09);
  a09=arg[4]? arg[4][59] : 0;
  a09=(a09*a11);
  a12=arg[4]? arg[4][60] : 0;
  a12=(a12*a04);
  a09=(a09+a12);
  a12=arg[4]? arg[4][61] : 0;
  a12=(a12*a07);
  a27=arg[4]? arg[4][62] : 0;
  a27=(a27*a19);
  a12=(a12+a27);
  a09=(a09+a12);
  a01=(a01+a09);
  a09=arg[4]? arg[4][63] : 0;
  a09=(a09*a20);
  a12=arg[4]? arg[4][64] : 0;
  a12=(a12*a17);
  a27=arg[4]? arg[4][65] : 0;
  a27=(a27*a02);
  a12=(a12+a27);
  a09=(a09+a12);
  a12=arg[4]? arg[4][66] : 0;
  a12=(a12*a03);
  a27=arg[4]? arg[4][67] : 0;
  a27=(a27*a15);
  a12=(a12+a27);
  a27=arg[4]? arg[4][68] : 0;
  a27=(a27*a13);
  a32=arg[4]? arg[4][69] : 0;
  a32=(a32*a21);
  a27=(a27+a32);
  a12=(a12+a27);
  a09=(a09+a12);
  a01=(a01+a09);
  a09=arg[4]? arg[4][70] : 0;
  a09=(a09*a14);
  a12=arg[4]? arg[4][71] : 0;
  a12=(a12*a05);
  a27=arg[4]? arg[4][72] : 0;
  a27=(a27*a23);
  a12=(a12+a27);
  a09=(a09+a12);
  a12=arg[4]? arg[4][73] : 0;
  a12=(a12*a22);
  a27=arg[4]? arg[4][74] : 0;
  a27=(a27*a25);
  a12=(a12+a27);
  a27=arg[4]? arg[4][75] : 0;
  a27=(a27*a26);
  a32=arg[4]? arg[4][76] : 0;
  a32=(a32*a28);
  a27=(a27+a32);
  a12=(a12+a27);
  a09=(a09+a12);
  a12=arg[4]? arg[4][77] : 0;
  a12=(a12*a24);
  a27=arg[4]? arg[4][78] : 0;
  a27=(a27*a29);
  a32=arg[4]? arg[4][79] : 0;
  a32=(a32*a31);
  a27=(a27+a32);
  a12=(a12+a27);
  a27=arg[4]? arg[4][80] : 0;
  a27=(a27*a30);
  a32=arg[4]? arg[4][81] : 0;
  a32=(a32*a33);
  a27=(a27+a32);
  a32=arg[4]? arg[4][82] : 0;
  a32=(a32*a34);
  a35=arg[4]? arg[4][83] : 0;
  a35=(a35*a36);
  a32=(a32+a35);
  a27=(a27+a32);
  a12=(a12+a27);
  a09=(a09+a12);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a16);
  a00=casadi_fmin(a00,a18);
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[4]? arg[4][115] : 0;
  a01=arg[4]? arg[4][84] : 0;
  a01=(a01*a06);
  a09=arg[4]? arg[4][85] : 0;
  a09=(a09*a08);
  a12=arg[4]? arg[4][86] : 0;
  a12=(a12*a10);
  a09=(a09+a12);
  a01=(a01+a09);
  a09=arg[4]? arg[4][87] : 0;
  a09=(a09*a11);
  a11=arg[4]? arg[4][88] : 0;
  a11=(a11*a04);
  a09=(a09+a11);
  a11=arg[4]? arg[4][89] : 0;
  a11=(a11*a07);
  a07=arg[4]? arg[4][90] : 0;
  a07=(a07*a19);
  a11=(a11+a07);
  a09=(a09+a11);
  a01=(a01+a09);
  a09=arg[4]? arg[4][91] : 0;
  a09=(a09*a20);
  a20=arg[4]? arg[4][92] : 0;
  a20=(a20*a17);
  a11=arg[4]? arg[4][93] : 0;
  a11=(a11*a02);
  a20=(a20+a11);
  a09=(a09+a20);
  a20=arg[4]? arg[4][94] : 0;
  a20=(a20*a03);
  a03=arg[4]? arg[4][95] : 0;
  a03=(a03*a15);
  a20=(a20+a03);
  a03=arg[4]? arg[4][96] : 0;
  a03=(a03*a13);
  a13=arg[4]? arg[4][97] : 0;
  a13=(a13*a21);
  a03=(a03+a13);
  a20=(a20+a03);
  a09=(a09+a20);
  a01=(a01+a09);
  a09=arg[4]? arg[4][98] : 0;
  a09=(a09*a14);
  a14=arg[4]? arg[4][99] : 0;
  a14=(a14*a05);
  a05=arg[4]? arg[4][100] : 0;
  a05=(a05*a23);
  a14=(a14+a05);
  a09=(a09+a14);
  a14=arg[4]? arg[4][101] : 0;
  a14=(a14*a22);
  a22=arg[4]? arg[4][102] : 0;
  a22=(a22*a25);
  a14=(a14+a22);
  a22=arg[4]? arg[4][103] : 0;
  a22=(a22*a26);
  a26=arg[4]? arg[4][104] : 0;
  a26=(a26*a28);
  a22=(a22+a26);
  a14=(a14+a22);
  a09=(a09+a14);
  a14=arg[4]? arg[4][105] : 0;
  a14=(a14*a24);
  a24=arg[4]? arg[4][106] : 0;
  a24=(a24*a29);
  a29=arg[4]? arg[4][107] : 0;
  a29=(a29*a31);
  a24=(a24+a29);
  a14=(a14+a24);
  a24=arg[4]? arg[4][108] : 0;
  a24=(a24*a30);
  a29=arg[4]? arg[4][109] : 0;
  a29=(a29*a33);
  a24=(a24+a29);
  a29=arg[4]? arg[4][110] : 0;
  a29=(a29*a34);
  a31=arg[4]? arg[4][111] : 0;
  a31=(a31*a36);
  a29=(a29+a31);
  a24=(a24+a29);
  a14=(a14+a24);
  a09=(a09+a14);
  a01=(a01+a09);
  a00=(a00-a01);
  a00=casadi_fmax(a00,a16);
  a00=casadi_fmin(a00,a18);
  if (res[0]!=0) res[0][3]=a00;
  a00=arg[4]? arg[4][129] : 0;
  a18=(-a00);
  a06=casadi_fmax(a06,a18);
  a06=casadi_fmin(a06,a00);
  a16=arg[5]? arg[5][0] : 0;
  a06=(a06*a16);
  a30=(a30+a06);
  a06=arg[4]? arg[4][128] : 0;
  a01=(-a06);
  a30=casadi_fmax(a30,a01);
  a30=casadi_fmin(a30,a06);
  if (res[1]!=0) res[1][0]=a30;
  a08=casadi_fmax(a08,a18);
  a08=casadi_fmin(a08,a00);
  a08=(a08*a16);
  a33=(a33+a08);
  a33=casadi_fmax(a33,a01);
  a33=casadi_fmin(a33,a06);
  if (res[1]!=0) res[1][1]=a33;
  a10=casadi_fmax(a10,a18);
  a10=casadi_fmin(a10,a00);
  a10=(a10*a16);
  a34=(a34+a10);
  a34=casadi_fmax(a34,a01);
  a34=casadi_fmin(a34,a06);
  if (res[1]!=0) res[1][2]=a34;
  a34=arg[4]? arg[4][130] : 0;
  a10=(-a34);
  a17=casadi_fmax(a17,a10);
  a17=casadi_fmin(a17,a34);
  a17=(a17*a16);
  a36=(a36+a17);
  a36=casadi_fmax(a36,a01);
  a36=casadi_fmin(a36,a06);
  if (res[1]!=0) res[1][3]=a36;
  return 0;
}

int quad_x450_paper_lqr_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int quad_x450_paper_lqr_kernel_controller_unrolled(const casadi_real* x, const casadi_real* xc, const casadi_real* ref, const casadi_real* p, const casadi_real* k, const casadi_real* dt, casadi_real* u, casadi_real* xc_next, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int quad_x450_paper_lqr_kernel_controller_checkout(void) {
  return 0;
}

void quad_x450_paper_lqr_kernel_controller_release(int mem) {
}

void quad_x450_paper_lqr_kernel_controller_incref(void) {
}

void quad_x450_paper_lqr_kernel_controller_decref(void) {
}

casadi_int quad_x450_paper_lqr_kernel_controller_n_in(void) { return 6;}

casadi_int quad_x450_paper_lqr_kernel_controller_n_out(void) { return 2;}

casadi_real quad_x450_paper_lqr_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_paper_lqr_kernel_controller_name_in(casadi_int i) {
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

const char* quad_x450_paper_lqr_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "xc_next";
    default: return 0;
  }
}

const casadi_int* quad_x450_paper_lqr_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* quad_x450_paper_lqr_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_paper_lqr_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_paper_lqr_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_paper_lqr_kernel_ground:(x[25])->(x_ground[25]) */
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
  return 0;
}

int quad_x450_paper_lqr_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_paper_lqr_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_paper_lqr_kernel_ground_checkout(void) {
  return 0;
}

void quad_x450_paper_lqr_kernel_ground_release(int mem) {
}

void quad_x450_paper_lqr_kernel_ground_incref(void) {
}

void quad_x450_paper_lqr_kernel_ground_decref(void) {
}

casadi_int quad_x450_paper_lqr_kernel_ground_n_in(void) { return 1;}

casadi_int quad_x450_paper_lqr_kernel_ground_n_out(void) { return 1;}

casadi_real quad_x450_paper_lqr_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_paper_lqr_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* quad_x450_paper_lqr_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* quad_x450_paper_lqr_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* quad_x450_paper_lqr_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int quad_x450_paper_lqr_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_paper_lqr_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_paper_lqr_kernel_dynamics_setup:(i0[35])->(o0[14]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int quad_x450_paper_lqr_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_paper_lqr_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_paper_lqr_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void quad_x450_paper_lqr_kernel_dynamics_setup_release(int mem) {
}

void quad_x450_paper_lqr_kernel_dynamics_setup_incref(void) {
}

void quad_x450_paper_lqr_kernel_dynamics_setup_decref(void) {
}

casadi_int quad_x450_paper_lqr_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int quad_x450_paper_lqr_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real quad_x450_paper_lqr_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_paper_lqr_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* quad_x450_paper_lqr_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_paper_lqr_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_paper_lqr_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int quad_x450_paper_lqr_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_paper_lqr_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_paper_lqr_kernel_controller_setup:(i0[35],i1[131],i2)->(o0[4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0;
  a0=arg[1]? arg[1][129] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[1]? arg[1][128] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][1]=a0;
  a0=arg[1]? arg[1][130] : 0;
  a0=(-a0);
  if (res[0]!=0) res[0][2]=a0;
  a0=5.0000000000000000e-01;
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

int quad_x450_paper_lqr_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_paper_lqr_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_paper_lqr_kernel_controller_setup_checkout(void) {
  return 0;
}

void quad_x450_paper_lqr_kernel_controller_setup_release(int mem) {
}

void quad_x450_paper_lqr_kernel_controller_setup_incref(void) {
}

void quad_x450_paper_lqr_kernel_controller_setup_decref(void) {
}

casadi_int quad_x450_paper_lqr_kernel_controller_setup_n_in(void) { return 3;}

casadi_int quad_x450_paper_lqr_kernel_controller_setup_n_out(void) { return 1;}

casadi_real quad_x450_paper_lqr_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_paper_lqr_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* quad_x450_paper_lqr_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_paper_lqr_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* quad_x450_paper_lqr_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_paper_lqr_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_paper_lqr_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


