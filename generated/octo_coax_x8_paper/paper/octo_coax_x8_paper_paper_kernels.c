/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) octo_coax_x8_paper_paper_casadi_ ## ID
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
void octo_coax_x8_paper_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int octo_coax_x8_paper_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int octo_coax_x8_paper_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {37, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {47, 1, 1};
static const casadi_int casadi_s4[3] = {16, 1, 1};
static const casadi_int casadi_s5[3] = {25, 1, 1};
static const casadi_int casadi_s6[3] = {8, 1, 1};
static const casadi_int casadi_s7[3] = {14, 1, 1};
static const casadi_int casadi_s8[3] = {145, 1, 1};

/* octo_coax_x8_paper_paper_kernel_controller:(i0[37],i1,i2[4],i3[47],i4[16],i5,i6[25])->(o0[8],o1) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106;
  a000=5.0000000000000000e-01;
  a001=arg[4]? arg[4][15] : 0;
  a001=(a000<a001);
  a002=arg[3]? arg[3][0] : 0;
  a003=arg[3]? arg[3][46] : 0;
  a002=(a002*a003);
  a003=arg[4]? arg[4][0] : 0;
  a004=arg[2]? arg[2][0] : 0;
  a005=arg[0]? arg[0][2] : 0;
  a004=(a004-a005);
  a003=(a003*a004);
  a002=(a002+a003);
  a003=arg[4]? arg[4][2] : 0;
  a005=arg[0]? arg[0][5] : 0;
  a003=(a003*a005);
  a002=(a002-a003);
  a003=arg[4]? arg[4][1] : 0;
  a005=arg[1]? arg[1][0] : 0;
  a003=(a003*a005);
  a002=(a002+a003);
  a003=1.;
  a006=arg[0]? arg[0][7] : 0;
  a007=casadi_sq(a006);
  a008=arg[0]? arg[0][8] : 0;
  a009=casadi_sq(a008);
  a007=(a007+a009);
  a007=(2.*a007);
  a007=(a003-a007);
  a000=casadi_fmax(a007,a000);
  a000=(a002/a000);
  a000=(a001?a000:0);
  a001=(!a001);
  a001=(a001?a002:0);
  a000=(a000+a001);
  a001=0.;
  a002=casadi_fmax(a000,a001);
  a010=8.;
  a011=arg[4]? arg[4][14] : 0;
  a012=(a010*a011);
  a002=casadi_fmin(a002,a012);
  a013=arg[6]? arg[6][0] : 0;
  a010=(a010*a013);
  a014=arg[3]? arg[3][15] : 0;
  a015=arg[3]? arg[3][35] : 0;
  a016=arg[6]? arg[6][1] : 0;
  a017=(a015*a016);
  a018=(a014*a017);
  a019=arg[3]? arg[3][16] : 0;
  a020=(a019*a017);
  a018=(a018-a020);
  a020=arg[3]? arg[3][17] : 0;
  a021=(a020*a017);
  a018=(a018-a021);
  a021=arg[3]? arg[3][18] : 0;
  a022=(a021*a017);
  a018=(a018+a022);
  a022=arg[3]? arg[3][19] : 0;
  a023=(a022*a017);
  a018=(a018+a023);
  a023=arg[3]? arg[3][20] : 0;
  a024=(a023*a017);
  a018=(a018-a024);
  a024=arg[3]? arg[3][21] : 0;
  a025=(a024*a017);
  a018=(a018-a025);
  a025=arg[3]? arg[3][22] : 0;
  a026=(a025*a017);
  a018=(a018+a026);
  a026=(a014+a019);
  a026=(a026+a020);
  a026=(a026+a021);
  a026=(a026+a022);
  a026=(a026+a023);
  a026=(a026+a024);
  a026=(a026+a025);
  a027=(a026*a013);
  a028=(a018*a027);
  a029=arg[3]? arg[3][8] : 0;
  a030=(a029*a017);
  a031=arg[3]? arg[3][7] : 0;
  a032=(a031*a017);
  a030=(a030-a032);
  a032=arg[3]? arg[3][9] : 0;
  a033=(a032*a017);
  a030=(a030+a033);
  a033=arg[3]? arg[3][10] : 0;
  a034=(a033*a017);
  a030=(a030-a034);
  a034=arg[3]? arg[3][11] : 0;
  a035=(a034*a017);
  a030=(a030-a035);
  a035=arg[3]? arg[3][12] : 0;
  a036=(a035*a017);
  a030=(a030+a036);
  a036=arg[3]? arg[3][13] : 0;
  a037=(a036*a017);
  a030=(a030+a037);
  a037=arg[3]? arg[3][14] : 0;
  a038=(a037*a017);
  a030=(a030-a038);
  a038=(a031+a029);
  a038=(a038+a032);
  a038=(a038+a033);
  a038=(a038+a034);
  a038=(a038+a035);
  a038=(a038+a036);
  a038=(a038+a037);
  a039=(a038*a013);
  a040=(a030*a039);
  a028=(a028-a040);
  a040=(a028*a010);
  a041=(a028*a027);
  a018=(a018-a041);
  a041=casadi_sq(a014);
  a042=casadi_sq(a019);
  a041=(a041+a042);
  a042=casadi_sq(a020);
  a041=(a041+a042);
  a042=casadi_sq(a021);
  a041=(a041+a042);
  a042=casadi_sq(a022);
  a041=(a041+a042);
  a042=casadi_sq(a023);
  a041=(a041+a042);
  a042=casadi_sq(a024);
  a041=(a041+a042);
  a042=casadi_sq(a025);
  a041=(a041+a042);
  a042=(a026*a010);
  a043=(a041*a027);
  a042=(a042+a043);
  a043=(a031*a014);
  a044=(a029*a019);
  a043=(a043+a044);
  a044=(a032*a020);
  a043=(a043+a044);
  a044=(a033*a021);
  a043=(a043+a044);
  a044=(a034*a022);
  a043=(a043+a044);
  a044=(a035*a023);
  a043=(a043+a044);
  a044=(a036*a024);
  a043=(a043+a044);
  a044=(a037*a025);
  a043=(a043+a044);
  a044=(a043*a039);
  a042=(a042+a044);
  a044=(a042*a027);
  a041=(a041-a044);
  a044=arg[6]? arg[6][2] : 0;
  a041=(a041*a044);
  a045=(a018*a041);
  a046=(a042*a010);
  a026=(a026-a046);
  a026=(a026*a044);
  a046=(a040*a026);
  a045=(a045-a046);
  a046=(a028*a039);
  a030=(a030+a046);
  a046=(a042*a039);
  a046=(a046-a043);
  a046=(a046*a044);
  a043=(a030*a046);
  a045=(a045+a043);
  a043=3.;
  a047=casadi_sq(a017);
  a043=(a043*a047);
  a043=(a043+a047);
  a043=(a043+a047);
  a043=(a043+a047);
  a043=(a043+a047);
  a043=(a043+a047);
  a047=(a017*a014);
  a048=(a017*a019);
  a047=(a047-a048);
  a048=(a017*a020);
  a047=(a047-a048);
  a048=(a017*a021);
  a047=(a047+a048);
  a048=(a017*a022);
  a047=(a047+a048);
  a048=(a017*a023);
  a047=(a047-a048);
  a048=(a017*a024);
  a047=(a047-a048);
  a048=(a017*a025);
  a047=(a047+a048);
  a047=(a047*a044);
  a048=(a043*a047);
  a045=(a045+a048);
  a048=(a045*a026);
  a040=(a040+a048);
  a048=(a045*a041);
  a018=(a018-a048);
  a048=(a038*a010);
  a049=(a014*a031);
  a050=(a019*a029);
  a049=(a049+a050);
  a050=(a020*a032);
  a049=(a049+a050);
  a050=(a021*a033);
  a049=(a049+a050);
  a050=(a022*a034);
  a049=(a049+a050);
  a050=(a023*a035);
  a049=(a049+a050);
  a050=(a024*a036);
  a049=(a049+a050);
  a050=(a025*a037);
  a049=(a049+a050);
  a050=(a049*a027);
  a048=(a048+a050);
  a050=casadi_sq(a031);
  a051=casadi_sq(a029);
  a050=(a050+a051);
  a051=casadi_sq(a032);
  a050=(a050+a051);
  a051=casadi_sq(a033);
  a050=(a050+a051);
  a051=casadi_sq(a034);
  a050=(a050+a051);
  a051=casadi_sq(a035);
  a050=(a050+a051);
  a051=casadi_sq(a036);
  a050=(a050+a051);
  a051=casadi_sq(a037);
  a050=(a050+a051);
  a051=(a050*a039);
  a048=(a048+a051);
  a051=(a048*a027);
  a051=(a051-a049);
  a049=(a048*a010);
  a049=(a049-a038);
  a038=(a049*a026);
  a052=(a051*a041);
  a038=(a038+a052);
  a052=(a048*a039);
  a050=(a050-a052);
  a052=(a050*a046);
  a038=(a038+a052);
  a052=(a017*a029);
  a053=(a017*a031);
  a052=(a052-a053);
  a053=(a017*a032);
  a052=(a052+a053);
  a053=(a017*a033);
  a052=(a052-a053);
  a053=(a017*a034);
  a052=(a052-a053);
  a053=(a017*a035);
  a052=(a052+a053);
  a053=(a017*a036);
  a052=(a052+a053);
  a053=(a017*a037);
  a052=(a052-a053);
  a053=(a052*a047);
  a038=(a038+a053);
  a053=(a038*a041);
  a051=(a051-a053);
  a053=arg[6]? arg[6][3] : 0;
  a051=(a051*a053);
  a054=(a018*a051);
  a055=(a038*a026);
  a049=(a049-a055);
  a049=(a049*a053);
  a055=(a040*a049);
  a054=(a054-a055);
  a055=(a045*a046);
  a030=(a030-a055);
  a055=(a038*a046);
  a050=(a050-a055);
  a050=(a050*a053);
  a055=(a030*a050);
  a054=(a054+a055);
  a055=(a045*a047);
  a043=(a043-a055);
  a055=(a038*a047);
  a052=(a052-a055);
  a052=(a052*a053);
  a055=(a043*a052);
  a054=(a054+a055);
  a055=(a054*a049);
  a040=(a040+a055);
  a055=arg[6]? arg[6][4] : 0;
  a040=(a040*a055);
  a040=(a040*a055);
  a056=(a028*a040);
  a010=(a010+a056);
  a056=(a054*a040);
  a049=(a049+a056);
  a049=(a049*a053);
  a056=(a048*a049);
  a010=(a010+a056);
  a056=(a045*a040);
  a026=(a026+a056);
  a056=(a038*a049);
  a026=(a026-a056);
  a026=(a026*a044);
  a056=(a042*a026);
  a010=(a010-a056);
  a010=(a010*a013);
  a056=(a014*a026);
  a056=(a010+a056);
  a057=(a031*a049);
  a056=(a056-a057);
  a040=(a017*a040);
  a056=(a056-a040);
  a057=(a002*a056);
  a058=arg[4]? arg[4][6] : 0;
  a059=arg[4]? arg[4][5] : 0;
  a060=arg[2]? arg[2][1] : 0;
  a061=arg[0]? arg[0][9] : 0;
  a062=(a008*a061);
  a063=arg[0]? arg[0][6] : 0;
  a064=(a063*a006);
  a062=(a062+a064);
  a062=(2.*a062);
  a062=atan2(a062,a007);
  a060=(a060-a062);
  a059=(a059*a060);
  a060=arg[4]? arg[4][11] : 0;
  a062=(-a060);
  a059=casadi_fmax(a059,a062);
  a059=casadi_fmin(a059,a060);
  a007=arg[0]? arg[0][10] : 0;
  a059=(a059-a007);
  a058=(a058*a059);
  a027=(a027*a058);
  a059=arg[4]? arg[4][8] : 0;
  a007=arg[4]? arg[4][7] : 0;
  a064=arg[2]? arg[2][2] : 0;
  a065=(a063*a008);
  a066=(a006*a061);
  a065=(a065-a066);
  a065=(2.*a065);
  a066=-1.;
  a065=casadi_fmax(a065,a066);
  a065=casadi_fmin(a065,a003);
  a065=asin(a065);
  a064=(a064-a065);
  a007=(a007*a064);
  a007=casadi_fmax(a007,a062);
  a007=casadi_fmin(a007,a060);
  a060=arg[0]? arg[0][11] : 0;
  a007=(a007-a060);
  a059=(a059*a007);
  a039=(a039*a059);
  a027=(a027-a039);
  a039=(a054*a051);
  a018=(a018-a039);
  a018=(a018*a055);
  a018=(a018*a058);
  a039=(a054*a050);
  a030=(a030-a039);
  a030=(a030*a055);
  a030=(a030*a059);
  a018=(a018+a030);
  a018=(a018*a055);
  a030=(a028*a018);
  a027=(a027-a030);
  a051=(a051*a058);
  a050=(a050*a059);
  a051=(a051+a050);
  a050=(a054*a018);
  a051=(a051-a050);
  a051=(a051*a053);
  a050=(a048*a051);
  a027=(a027+a050);
  a041=(a041*a058);
  a046=(a046*a059);
  a041=(a041+a046);
  a046=(a045*a018);
  a041=(a041-a046);
  a046=(a038*a051);
  a041=(a041-a046);
  a041=(a041*a044);
  a046=(a042*a041);
  a027=(a027-a046);
  a027=(a027*a013);
  a046=(a014*a041);
  a046=(a027+a046);
  a059=(a031*a051);
  a046=(a046-a059);
  a018=(a017*a018);
  a046=(a046+a018);
  a059=9.9999999999999998e-13;
  a058=casadi_fmax(a056,a059);
  a050=(a046/a058);
  a030=(a019*a041);
  a030=(a027+a030);
  a039=(a029*a051);
  a030=(a030-a039);
  a030=(a030-a018);
  a039=(a019*a026);
  a039=(a010+a039);
  a007=(a029*a049);
  a039=(a039-a007);
  a039=(a039+a040);
  a007=casadi_fmax(a039,a059);
  a060=(a030/a007);
  a062=casadi_fmin(a050,a060);
  a064=(a020*a041);
  a064=(a027+a064);
  a065=(a032*a051);
  a064=(a064-a065);
  a064=(a064-a018);
  a065=(a020*a026);
  a065=(a010+a065);
  a066=(a032*a049);
  a065=(a065-a066);
  a065=(a065+a040);
  a066=casadi_fmax(a065,a059);
  a067=(a064/a066);
  a062=casadi_fmin(a062,a067);
  a068=(a021*a041);
  a068=(a027+a068);
  a069=(a033*a051);
  a068=(a068-a069);
  a068=(a068+a018);
  a069=(a021*a026);
  a069=(a010+a069);
  a070=(a033*a049);
  a069=(a069-a070);
  a069=(a069-a040);
  a070=casadi_fmax(a069,a059);
  a071=(a068/a070);
  a062=casadi_fmin(a062,a071);
  a072=(a022*a041);
  a072=(a027+a072);
  a073=(a034*a051);
  a072=(a072-a073);
  a072=(a072+a018);
  a073=(a022*a026);
  a073=(a010+a073);
  a074=(a034*a049);
  a073=(a073-a074);
  a073=(a073-a040);
  a074=casadi_fmax(a073,a059);
  a075=(a072/a074);
  a062=casadi_fmin(a062,a075);
  a076=(a023*a041);
  a076=(a027+a076);
  a077=(a035*a051);
  a076=(a076-a077);
  a076=(a076-a018);
  a077=(a023*a026);
  a077=(a010+a077);
  a078=(a035*a049);
  a077=(a077-a078);
  a077=(a077+a040);
  a078=casadi_fmax(a077,a059);
  a079=(a076/a078);
  a062=casadi_fmin(a062,a079);
  a080=(a024*a041);
  a080=(a027+a080);
  a081=(a036*a051);
  a080=(a080-a081);
  a080=(a080-a018);
  a081=(a024*a026);
  a081=(a010+a081);
  a082=(a036*a049);
  a081=(a081-a082);
  a081=(a081+a040);
  a082=casadi_fmax(a081,a059);
  a083=(a080/a082);
  a062=casadi_fmin(a062,a083);
  a041=(a025*a041);
  a027=(a027+a041);
  a051=(a037*a051);
  a027=(a027-a051);
  a027=(a027+a018);
  a026=(a025*a026);
  a010=(a010+a026);
  a049=(a037*a049);
  a010=(a010-a049);
  a010=(a010-a040);
  a040=casadi_fmax(a010,a059);
  a049=(a027/a040);
  a062=casadi_fmin(a062,a049);
  a050=(a050-a062);
  a026=arg[6]? arg[6][5] : 0;
  a058=(a058*a026);
  a050=(a050*a058);
  a050=casadi_fmax(a003,a050);
  a060=(a060-a062);
  a007=(a007*a026);
  a060=(a060*a007);
  a050=casadi_fmax(a050,a060);
  a067=(a067-a062);
  a066=(a066*a026);
  a067=(a067*a066);
  a050=casadi_fmax(a050,a067);
  a071=(a071-a062);
  a070=(a070*a026);
  a071=(a071*a070);
  a050=casadi_fmax(a050,a071);
  a075=(a075-a062);
  a074=(a074*a026);
  a075=(a075*a074);
  a050=casadi_fmax(a050,a075);
  a079=(a079-a062);
  a078=(a078*a026);
  a079=(a079*a078);
  a050=casadi_fmax(a050,a079);
  a083=(a083-a062);
  a082=(a082*a026);
  a083=(a083*a082);
  a050=casadi_fmax(a050,a083);
  a049=(a049-a062);
  a040=(a040*a026);
  a049=(a049*a040);
  a050=casadi_fmax(a050,a049);
  a050=(1./a050);
  a050=casadi_fabs(a050);
  a046=(a050*a046);
  a057=(a057+a046);
  a046=-1.0000000000000000e+30;
  a049=casadi_fabs(a056);
  a049=(a059<a049);
  a040=(a001<a056);
  a026=(!a040);
  a062=arg[6]? arg[6][6] : 0;
  a083=(a011*a062);
  a083=(a049?a083:0);
  a026=(a026?a083:0);
  a026=(a049?a026:0);
  a082=(!a049);
  a079=(a082?a046:0);
  a026=(a026+a079);
  a062=(a057*a062);
  a062=(a049?a062:0);
  a026=(a026-a062);
  a026=casadi_fmax(a046,a026);
  a079=casadi_fabs(a039);
  a079=(a059<a079);
  a078=(a001<a039);
  a075=(!a078);
  a074=arg[6]? arg[6][7] : 0;
  a071=(a011*a074);
  a071=(a079?a071:0);
  a075=(a075?a071:0);
  a075=(a079?a075:0);
  a070=(!a079);
  a067=(a070?a046:0);
  a075=(a075+a067);
  a067=(a002*a039);
  a030=(a050*a030);
  a067=(a067+a030);
  a074=(a067*a074);
  a074=(a079?a074:0);
  a075=(a075-a074);
  a026=casadi_fmax(a026,a075);
  a075=casadi_fabs(a065);
  a075=(a059<a075);
  a030=(a001<a065);
  a066=(!a030);
  a060=arg[6]? arg[6][8] : 0;
  a007=(a011*a060);
  a007=(a075?a007:0);
  a066=(a066?a007:0);
  a066=(a075?a066:0);
  a058=(!a075);
  a018=(a058?a046:0);
  a066=(a066+a018);
  a018=(a002*a065);
  a064=(a050*a064);
  a018=(a018+a064);
  a060=(a018*a060);
  a060=(a075?a060:0);
  a066=(a066-a060);
  a026=casadi_fmax(a026,a066);
  a066=casadi_fabs(a069);
  a066=(a059<a066);
  a064=(a001<a069);
  a051=(!a064);
  a041=arg[6]? arg[6][9] : 0;
  a084=(a011*a041);
  a084=(a066?a084:0);
  a051=(a051?a084:0);
  a051=(a066?a051:0);
  a085=(!a066);
  a086=(a085?a046:0);
  a051=(a051+a086);
  a086=(a002*a069);
  a068=(a050*a068);
  a086=(a086+a068);
  a041=(a086*a041);
  a041=(a066?a041:0);
  a051=(a051-a041);
  a026=casadi_fmax(a026,a051);
  a051=casadi_fabs(a073);
  a051=(a059<a051);
  a068=(a001<a073);
  a087=(!a068);
  a088=arg[6]? arg[6][10] : 0;
  a089=(a011*a088);
  a089=(a051?a089:0);
  a087=(a087?a089:0);
  a087=(a051?a087:0);
  a090=(!a051);
  a091=(a090?a046:0);
  a087=(a087+a091);
  a091=(a002*a073);
  a072=(a050*a072);
  a091=(a091+a072);
  a088=(a091*a088);
  a088=(a051?a088:0);
  a087=(a087-a088);
  a026=casadi_fmax(a026,a087);
  a087=casadi_fabs(a077);
  a087=(a059<a087);
  a072=(a001<a077);
  a092=(!a072);
  a093=arg[6]? arg[6][11] : 0;
  a094=(a011*a093);
  a094=(a087?a094:0);
  a092=(a092?a094:0);
  a092=(a087?a092:0);
  a095=(!a087);
  a096=(a095?a046:0);
  a092=(a092+a096);
  a096=(a002*a077);
  a076=(a050*a076);
  a096=(a096+a076);
  a093=(a096*a093);
  a093=(a087?a093:0);
  a092=(a092-a093);
  a026=casadi_fmax(a026,a092);
  a092=casadi_fabs(a081);
  a092=(a059<a092);
  a076=(a001<a081);
  a097=(!a076);
  a098=arg[6]? arg[6][12] : 0;
  a099=(a011*a098);
  a099=(a092?a099:0);
  a097=(a097?a099:0);
  a097=(a092?a097:0);
  a100=(!a092);
  a101=(a100?a046:0);
  a097=(a097+a101);
  a101=(a002*a081);
  a080=(a050*a080);
  a101=(a101+a080);
  a098=(a101*a098);
  a098=(a092?a098:0);
  a097=(a097-a098);
  a026=casadi_fmax(a026,a097);
  a097=casadi_fabs(a010);
  a097=(a059<a097);
  a080=(a001<a010);
  a102=(!a080);
  a103=arg[6]? arg[6][13] : 0;
  a104=(a011*a103);
  a104=(a097?a104:0);
  a102=(a102?a104:0);
  a102=(a097?a102:0);
  a105=(!a097);
  a106=(a105?a046:0);
  a102=(a102+a106);
  a106=(a002*a010);
  a050=(a050*a027);
  a106=(a106+a050);
  a103=(a106*a103);
  a103=(a097?a103:0);
  a102=(a102-a103);
  a026=casadi_fmax(a026,a102);
  a026=casadi_fmax(a001,a026);
  a102=1.0000000000000000e+30;
  a040=(a040?a083:0);
  a049=(a049?a040:0);
  a082=(a082?a102:0);
  a049=(a049+a082);
  a049=(a049-a062);
  a049=casadi_fmin(a102,a049);
  a078=(a078?a071:0);
  a079=(a079?a078:0);
  a070=(a070?a102:0);
  a079=(a079+a070);
  a079=(a079-a074);
  a049=casadi_fmin(a049,a079);
  a030=(a030?a007:0);
  a075=(a075?a030:0);
  a058=(a058?a102:0);
  a075=(a075+a058);
  a075=(a075-a060);
  a049=casadi_fmin(a049,a075);
  a064=(a064?a084:0);
  a066=(a066?a064:0);
  a085=(a085?a102:0);
  a066=(a066+a085);
  a066=(a066-a041);
  a049=casadi_fmin(a049,a066);
  a068=(a068?a089:0);
  a051=(a051?a068:0);
  a090=(a090?a102:0);
  a051=(a051+a090);
  a051=(a051-a088);
  a049=casadi_fmin(a049,a051);
  a072=(a072?a094:0);
  a087=(a087?a072:0);
  a095=(a095?a102:0);
  a087=(a087+a095);
  a087=(a087-a093);
  a049=casadi_fmin(a049,a087);
  a076=(a076?a099:0);
  a092=(a092?a076:0);
  a100=(a100?a102:0);
  a092=(a092+a100);
  a092=(a092-a098);
  a049=casadi_fmin(a049,a092);
  a080=(a080?a104:0);
  a097=(a097?a080:0);
  a105=(a105?a102:0);
  a097=(a097+a105);
  a097=(a097-a103);
  a049=casadi_fmin(a049,a097);
  a026=casadi_fmin(a026,a049);
  a056=(a026*a056);
  a057=(a057+a056);
  a056=arg[4]? arg[4][10] : 0;
  a049=arg[4]? arg[4][9] : 0;
  a097=arg[2]? arg[2][3] : 0;
  a006=(a006*a008);
  a063=(a063*a061);
  a006=(a006+a063);
  a006=(2.*a006);
  a061=casadi_sq(a061);
  a009=(a009+a061);
  a009=(2.*a009);
  a009=(a003-a009);
  a006=atan2(a006,a009);
  a097=(a097-a006);
  a006=6.2831853071795862e+00;
  a009=3.1415926535897931e+00;
  a009=(a097+a009);
  a009=(a009/a006);
  a009=floor(a009);
  a006=(a006*a009);
  a097=(a097-a006);
  a049=(a049*a097);
  a097=arg[4]? arg[4][12] : 0;
  a006=(-a097);
  a049=casadi_fmax(a049,a006);
  a049=casadi_fmin(a049,a097);
  a097=arg[0]? arg[0][12] : 0;
  a049=(a049-a097);
  a056=(a056*a049);
  a049=arg[4]? arg[4][13] : 0;
  a097=(-a049);
  a056=casadi_fmax(a056,a097);
  a056=casadi_fmin(a056,a049);
  a049=(a054*a052);
  a043=(a043-a049);
  a043=(a043*a055);
  a043=(a043*a055);
  a054=(a054*a043);
  a052=(a052-a054);
  a052=(a052*a053);
  a048=(a048*a052);
  a028=(a028*a043);
  a048=(a048-a028);
  a045=(a045*a043);
  a047=(a047-a045);
  a038=(a038*a052);
  a047=(a047-a038);
  a047=(a047*a044);
  a042=(a042*a047);
  a048=(a048-a042);
  a048=(a048*a013);
  a014=(a014*a047);
  a014=(a048+a014);
  a031=(a031*a052);
  a014=(a014-a031);
  a017=(a017*a043);
  a014=(a014+a017);
  a043=casadi_fabs(a014);
  a043=(a059<a043);
  a031=(a001<a014);
  a013=(!a031);
  a042=arg[6]? arg[6][14] : 0;
  a044=(a011*a042);
  a044=(a043?a044:0);
  a013=(a013?a044:0);
  a013=(a043?a013:0);
  a038=(!a043);
  a045=(a038?a046:0);
  a013=(a013+a045);
  a042=(a057*a042);
  a042=(a043?a042:0);
  a013=(a013-a042);
  a013=casadi_fmax(a046,a013);
  a019=(a019*a047);
  a019=(a048+a019);
  a029=(a029*a052);
  a019=(a019-a029);
  a019=(a019-a017);
  a029=casadi_fabs(a019);
  a029=(a059<a029);
  a045=(a001<a019);
  a028=(!a045);
  a053=arg[6]? arg[6][15] : 0;
  a054=(a011*a053);
  a054=(a029?a054:0);
  a028=(a028?a054:0);
  a028=(a029?a028:0);
  a055=(!a029);
  a049=(a055?a046:0);
  a028=(a028+a049);
  a039=(a026*a039);
  a067=(a067+a039);
  a053=(a067*a053);
  a053=(a029?a053:0);
  a028=(a028-a053);
  a013=casadi_fmax(a013,a028);
  a020=(a020*a047);
  a020=(a048+a020);
  a032=(a032*a052);
  a020=(a020-a032);
  a020=(a020-a017);
  a032=casadi_fabs(a020);
  a032=(a059<a032);
  a028=(a001<a020);
  a039=(!a028);
  a049=arg[6]? arg[6][16] : 0;
  a097=(a011*a049);
  a097=(a032?a097:0);
  a039=(a039?a097:0);
  a039=(a032?a039:0);
  a006=(!a032);
  a009=(a006?a046:0);
  a039=(a039+a009);
  a065=(a026*a065);
  a018=(a018+a065);
  a049=(a018*a049);
  a049=(a032?a049:0);
  a039=(a039-a049);
  a013=casadi_fmax(a013,a039);
  a021=(a021*a047);
  a021=(a048+a021);
  a033=(a033*a052);
  a021=(a021-a033);
  a021=(a021+a017);
  a033=casadi_fabs(a021);
  a033=(a059<a033);
  a039=(a001<a021);
  a065=(!a039);
  a009=arg[6]? arg[6][17] : 0;
  a061=(a011*a009);
  a061=(a033?a061:0);
  a065=(a065?a061:0);
  a065=(a033?a065:0);
  a063=(!a033);
  a008=(a063?a046:0);
  a065=(a065+a008);
  a069=(a026*a069);
  a086=(a086+a069);
  a009=(a086*a009);
  a009=(a033?a009:0);
  a065=(a065-a009);
  a013=casadi_fmax(a013,a065);
  a022=(a022*a047);
  a022=(a048+a022);
  a034=(a034*a052);
  a022=(a022-a034);
  a022=(a022+a017);
  a034=casadi_fabs(a022);
  a034=(a059<a034);
  a065=(a001<a022);
  a069=(!a065);
  a008=arg[6]? arg[6][18] : 0;
  a103=(a011*a008);
  a103=(a034?a103:0);
  a069=(a069?a103:0);
  a069=(a034?a069:0);
  a105=(!a034);
  a080=(a105?a046:0);
  a069=(a069+a080);
  a073=(a026*a073);
  a091=(a091+a073);
  a008=(a091*a008);
  a008=(a034?a008:0);
  a069=(a069-a008);
  a013=casadi_fmax(a013,a069);
  a023=(a023*a047);
  a023=(a048+a023);
  a035=(a035*a052);
  a023=(a023-a035);
  a023=(a023-a017);
  a035=casadi_fabs(a023);
  a035=(a059<a035);
  a069=(a001<a023);
  a073=(!a069);
  a080=arg[6]? arg[6][19] : 0;
  a104=(a011*a080);
  a104=(a035?a104:0);
  a073=(a073?a104:0);
  a073=(a035?a073:0);
  a092=(!a035);
  a098=(a092?a046:0);
  a073=(a073+a098);
  a077=(a026*a077);
  a096=(a096+a077);
  a080=(a096*a080);
  a080=(a035?a080:0);
  a073=(a073-a080);
  a013=casadi_fmax(a013,a073);
  a024=(a024*a047);
  a024=(a048+a024);
  a036=(a036*a052);
  a024=(a024-a036);
  a024=(a024-a017);
  a036=casadi_fabs(a024);
  a036=(a059<a036);
  a073=(a001<a024);
  a077=(!a073);
  a098=arg[6]? arg[6][20] : 0;
  a100=(a011*a098);
  a100=(a036?a100:0);
  a077=(a077?a100:0);
  a077=(a036?a077:0);
  a076=(!a036);
  a099=(a076?a046:0);
  a077=(a077+a099);
  a081=(a026*a081);
  a101=(a101+a081);
  a098=(a101*a098);
  a098=(a036?a098:0);
  a077=(a077-a098);
  a013=casadi_fmax(a013,a077);
  a025=(a025*a047);
  a048=(a048+a025);
  a037=(a037*a052);
  a048=(a048-a037);
  a048=(a048+a017);
  a017=casadi_fabs(a048);
  a059=(a059<a017);
  a017=(a001<a048);
  a037=(!a017);
  a052=arg[6]? arg[6][21] : 0;
  a025=(a011*a052);
  a025=(a059?a025:0);
  a037=(a037?a025:0);
  a037=(a059?a037:0);
  a047=(!a059);
  a046=(a047?a046:0);
  a037=(a037+a046);
  a026=(a026*a010);
  a106=(a106+a026);
  a052=(a106*a052);
  a052=(a059?a052:0);
  a037=(a037-a052);
  a013=casadi_fmax(a013,a037);
  a013=casadi_fmin(a013,a001);
  a056=casadi_fmax(a056,a013);
  a031=(a031?a044:0);
  a043=(a043?a031:0);
  a038=(a038?a102:0);
  a043=(a043+a038);
  a043=(a043-a042);
  a043=casadi_fmin(a102,a043);
  a045=(a045?a054:0);
  a029=(a029?a045:0);
  a055=(a055?a102:0);
  a029=(a029+a055);
  a029=(a029-a053);
  a043=casadi_fmin(a043,a029);
  a028=(a028?a097:0);
  a032=(a032?a028:0);
  a006=(a006?a102:0);
  a032=(a032+a006);
  a032=(a032-a049);
  a043=casadi_fmin(a043,a032);
  a039=(a039?a061:0);
  a033=(a033?a039:0);
  a063=(a063?a102:0);
  a033=(a033+a063);
  a033=(a033-a009);
  a043=casadi_fmin(a043,a033);
  a065=(a065?a103:0);
  a034=(a034?a065:0);
  a105=(a105?a102:0);
  a034=(a034+a105);
  a034=(a034-a008);
  a043=casadi_fmin(a043,a034);
  a069=(a069?a104:0);
  a035=(a035?a069:0);
  a092=(a092?a102:0);
  a035=(a035+a092);
  a035=(a035-a080);
  a043=casadi_fmin(a043,a035);
  a073=(a073?a100:0);
  a036=(a036?a073:0);
  a076=(a076?a102:0);
  a036=(a036+a076);
  a036=(a036-a098);
  a043=casadi_fmin(a043,a036);
  a017=(a017?a025:0);
  a059=(a059?a017:0);
  a047=(a047?a102:0);
  a059=(a059+a047);
  a059=(a059-a052);
  a043=casadi_fmin(a043,a059);
  a043=casadi_fmax(a043,a001);
  a056=casadi_fmin(a056,a043);
  a014=(a056*a014);
  a057=(a057+a014);
  a057=casadi_fmax(a057,a001);
  a057=casadi_fmin(a057,a011);
  a057=casadi_fmax(a057,a001);
  a014=sqrt(a057);
  a043=arg[6]? arg[6][22] : 0;
  a059=(a014*a043);
  a052=arg[6]? arg[6][23] : 0;
  a059=(a059*a052);
  a047=arg[3]? arg[3][39] : 0;
  a102=arg[3]? arg[3][37] : 0;
  a017=arg[3]? arg[3][41] : 0;
  a017=(a102*a017);
  a025=arg[6]? arg[6][24] : 0;
  a017=(a017*a025);
  a047=(a047+a017);
  a015=(a102*a015);
  a014=(a015*a014);
  a014=(a014*a043);
  a014=(a014*a025);
  a014=(a047+a014);
  a017=arg[3]? arg[3][42] : 0;
  a017=(a017*a102);
  a017=(a017*a025);
  a102=arg[3]? arg[3][43] : 0;
  a102=casadi_sq(a102);
  a057=(a057*a016);
  a057=(a102+a057);
  a057=sqrt(a057);
  a057=(a017/a057);
  a014=(a014+a057);
  a059=(a059*a014);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][0]=a059;
  a019=(a056*a019);
  a067=(a067+a019);
  a067=casadi_fmax(a067,a001);
  a067=casadi_fmin(a067,a011);
  a067=casadi_fmax(a067,a001);
  a019=sqrt(a067);
  a059=(a019*a043);
  a059=(a059*a052);
  a019=(a015*a019);
  a019=(a019*a043);
  a019=(a019*a025);
  a019=(a047+a019);
  a067=(a067*a016);
  a067=(a102+a067);
  a067=sqrt(a067);
  a067=(a017/a067);
  a019=(a019+a067);
  a059=(a059*a019);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][1]=a059;
  a020=(a056*a020);
  a018=(a018+a020);
  a018=casadi_fmax(a018,a001);
  a018=casadi_fmin(a018,a011);
  a018=casadi_fmax(a018,a001);
  a020=sqrt(a018);
  a059=(a020*a043);
  a059=(a059*a052);
  a020=(a015*a020);
  a020=(a020*a043);
  a020=(a020*a025);
  a020=(a047+a020);
  a018=(a018*a016);
  a018=(a102+a018);
  a018=sqrt(a018);
  a018=(a017/a018);
  a020=(a020+a018);
  a059=(a059*a020);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][2]=a059;
  a021=(a056*a021);
  a086=(a086+a021);
  a086=casadi_fmax(a086,a001);
  a086=casadi_fmin(a086,a011);
  a086=casadi_fmax(a086,a001);
  a021=sqrt(a086);
  a059=(a021*a043);
  a059=(a059*a052);
  a021=(a015*a021);
  a021=(a021*a043);
  a021=(a021*a025);
  a021=(a047+a021);
  a086=(a086*a016);
  a086=(a102+a086);
  a086=sqrt(a086);
  a086=(a017/a086);
  a021=(a021+a086);
  a059=(a059*a021);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][3]=a059;
  a022=(a056*a022);
  a091=(a091+a022);
  a091=casadi_fmax(a091,a001);
  a091=casadi_fmin(a091,a011);
  a091=casadi_fmax(a091,a001);
  a022=sqrt(a091);
  a059=(a022*a043);
  a059=(a059*a052);
  a022=(a015*a022);
  a022=(a022*a043);
  a022=(a022*a025);
  a022=(a047+a022);
  a091=(a091*a016);
  a091=(a102+a091);
  a091=sqrt(a091);
  a091=(a017/a091);
  a022=(a022+a091);
  a059=(a059*a022);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][4]=a059;
  a023=(a056*a023);
  a096=(a096+a023);
  a096=casadi_fmax(a096,a001);
  a096=casadi_fmin(a096,a011);
  a096=casadi_fmax(a096,a001);
  a023=sqrt(a096);
  a059=(a023*a043);
  a059=(a059*a052);
  a023=(a015*a023);
  a023=(a023*a043);
  a023=(a023*a025);
  a023=(a047+a023);
  a096=(a096*a016);
  a096=(a102+a096);
  a096=sqrt(a096);
  a096=(a017/a096);
  a023=(a023+a096);
  a059=(a059*a023);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][5]=a059;
  a024=(a056*a024);
  a101=(a101+a024);
  a101=casadi_fmax(a101,a001);
  a101=casadi_fmin(a101,a011);
  a101=casadi_fmax(a101,a001);
  a024=sqrt(a101);
  a059=(a024*a043);
  a059=(a059*a052);
  a024=(a015*a024);
  a024=(a024*a043);
  a024=(a024*a025);
  a024=(a047+a024);
  a101=(a101*a016);
  a101=(a102+a101);
  a101=sqrt(a101);
  a101=(a017/a101);
  a024=(a024+a101);
  a059=(a059*a024);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][6]=a059;
  a056=(a056*a048);
  a106=(a106+a056);
  a106=casadi_fmax(a106,a001);
  a106=casadi_fmin(a106,a011);
  a106=casadi_fmax(a106,a001);
  a011=sqrt(a106);
  a056=(a011*a043);
  a056=(a056*a052);
  a015=(a015*a011);
  a015=(a015*a043);
  a015=(a015*a025);
  a047=(a047+a015);
  a106=(a106*a016);
  a102=(a102+a106);
  a102=sqrt(a102);
  a017=(a017/a102);
  a047=(a047+a017);
  a056=(a056*a047);
  a056=casadi_fmax(a056,a001);
  a056=casadi_fmin(a056,a003);
  if (res[0]!=0) res[0][7]=a056;
  a012=(a012<=a000);
  a056=(a000<=a001);
  a012=(a012||a056);
  a000=(a000-a002);
  a000=(a004*a000);
  a001=(a001<a000);
  a012=(a012&&a001);
  a001=arg[4]? arg[4][4] : 0;
  a000=casadi_fabs(a004);
  a001=(a001<=a000);
  a012=(a012||a001);
  a012=(!a012);
  a001=arg[5]? arg[5][0] : 0;
  a004=(a004*a001);
  a012=(a012?a004:0);
  a005=(a005+a012);
  a012=arg[4]? arg[4][3] : 0;
  a004=(-a012);
  a005=casadi_fmax(a005,a004);
  a005=casadi_fmin(a005,a012);
  if (res[1]!=0) res[1][0]=a005;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int octo_coax_x8_paper_paper_kernel_controller_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_controller_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_controller_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_controller_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_controller_n_in(void) { return 7;}

casadi_int octo_coax_x8_paper_paper_kernel_controller_n_out(void) { return 2;}

casadi_real octo_coax_x8_paper_paper_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_name_in(casadi_int i) {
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

const char* octo_coax_x8_paper_paper_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_controller_reciprocals:(i0[47],i1[16])->(o0[25]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39;
  a00=64.;
  a01=arg[0]? arg[0][15] : 0;
  a02=arg[0]? arg[0][16] : 0;
  a03=(a01+a02);
  a04=arg[0]? arg[0][17] : 0;
  a03=(a03+a04);
  a05=arg[0]? arg[0][18] : 0;
  a03=(a03+a05);
  a06=arg[0]? arg[0][19] : 0;
  a03=(a03+a06);
  a07=arg[0]? arg[0][20] : 0;
  a03=(a03+a07);
  a08=arg[0]? arg[0][21] : 0;
  a03=(a03+a08);
  a09=arg[0]? arg[0][22] : 0;
  a03=(a03+a09);
  a10=casadi_sq(a03);
  a00=(a00+a10);
  a10=arg[0]? arg[0][7] : 0;
  a11=arg[0]? arg[0][8] : 0;
  a12=(a10+a11);
  a13=arg[0]? arg[0][9] : 0;
  a12=(a12+a13);
  a14=arg[0]? arg[0][10] : 0;
  a12=(a12+a14);
  a15=arg[0]? arg[0][11] : 0;
  a12=(a12+a15);
  a16=arg[0]? arg[0][12] : 0;
  a12=(a12+a16);
  a17=arg[0]? arg[0][13] : 0;
  a12=(a12+a17);
  a18=arg[0]? arg[0][14] : 0;
  a12=(a12+a18);
  a19=casadi_sq(a12);
  a00=(a00+a19);
  a00=sqrt(a00);
  a19=(1./a00);
  if (res[0]!=0) res[0][0]=a19;
  a19=arg[0]? arg[0][34] : 0;
  a20=(1./a19);
  if (res[0]!=0) res[0][1]=a20;
  a20=8.;
  a20=(a20/a00);
  a21=(a03*a20);
  a22=casadi_sq(a01);
  a23=casadi_sq(a02);
  a22=(a22+a23);
  a23=casadi_sq(a04);
  a22=(a22+a23);
  a23=casadi_sq(a05);
  a22=(a22+a23);
  a23=casadi_sq(a06);
  a22=(a22+a23);
  a23=casadi_sq(a07);
  a22=(a22+a23);
  a23=casadi_sq(a08);
  a22=(a22+a23);
  a23=casadi_sq(a09);
  a22=(a22+a23);
  a23=(a03/a00);
  a24=(a22*a23);
  a21=(a21+a24);
  a24=(a10*a01);
  a25=(a11*a02);
  a24=(a24+a25);
  a25=(a13*a04);
  a24=(a24+a25);
  a25=(a14*a05);
  a24=(a24+a25);
  a25=(a15*a06);
  a24=(a24+a25);
  a25=(a16*a07);
  a24=(a24+a25);
  a25=(a17*a08);
  a24=(a24+a25);
  a25=(a18*a09);
  a24=(a24+a25);
  a25=(a12/a00);
  a26=(a24*a25);
  a21=(a21+a26);
  a26=(a21*a20);
  a03=(a03-a26);
  a26=casadi_sq(a03);
  a27=(a21*a23);
  a22=(a22-a27);
  a27=casadi_sq(a22);
  a26=(a26+a27);
  a27=(a21*a25);
  a27=(a27-a24);
  a24=casadi_sq(a27);
  a26=(a26+a24);
  a24=arg[0]? arg[0][35] : 0;
  a24=(a24/a19);
  a28=(a24*a01);
  a29=(a24*a02);
  a28=(a28-a29);
  a29=(a24*a04);
  a28=(a28-a29);
  a29=(a24*a05);
  a28=(a28+a29);
  a29=(a24*a06);
  a28=(a28+a29);
  a29=(a24*a07);
  a28=(a28-a29);
  a29=(a24*a08);
  a28=(a28-a29);
  a29=(a24*a09);
  a28=(a28+a29);
  a29=casadi_sq(a28);
  a26=(a26+a29);
  a26=sqrt(a26);
  a29=(1./a26);
  if (res[0]!=0) res[0][2]=a29;
  a29=(a12*a20);
  a30=(a01*a10);
  a31=(a02*a11);
  a30=(a30+a31);
  a31=(a04*a13);
  a30=(a30+a31);
  a31=(a05*a14);
  a30=(a30+a31);
  a31=(a06*a15);
  a30=(a30+a31);
  a31=(a07*a16);
  a30=(a30+a31);
  a31=(a08*a17);
  a30=(a30+a31);
  a31=(a09*a18);
  a30=(a30+a31);
  a31=(a30*a23);
  a29=(a29+a31);
  a31=casadi_sq(a10);
  a32=casadi_sq(a11);
  a31=(a31+a32);
  a32=casadi_sq(a13);
  a31=(a31+a32);
  a32=casadi_sq(a14);
  a31=(a31+a32);
  a32=casadi_sq(a15);
  a31=(a31+a32);
  a32=casadi_sq(a16);
  a31=(a31+a32);
  a32=casadi_sq(a17);
  a31=(a31+a32);
  a32=casadi_sq(a18);
  a31=(a31+a32);
  a32=(a31*a25);
  a29=(a29+a32);
  a32=(a29*a20);
  a32=(a32-a12);
  a03=(a03/a26);
  a12=(a32*a03);
  a33=(a29*a23);
  a33=(a33-a30);
  a22=(a22/a26);
  a30=(a33*a22);
  a12=(a12+a30);
  a30=(a29*a25);
  a31=(a31-a30);
  a27=(a27/a26);
  a30=(a31*a27);
  a12=(a12+a30);
  a30=(a24*a11);
  a34=(a24*a10);
  a30=(a30-a34);
  a34=(a24*a13);
  a30=(a30+a34);
  a34=(a24*a14);
  a30=(a30-a34);
  a34=(a24*a15);
  a30=(a30-a34);
  a34=(a24*a16);
  a30=(a30+a34);
  a34=(a24*a17);
  a30=(a30+a34);
  a34=(a24*a18);
  a30=(a30-a34);
  a28=(a28/a26);
  a34=(a30*a28);
  a12=(a12+a34);
  a34=(a12*a03);
  a32=(a32-a34);
  a34=casadi_sq(a32);
  a35=(a12*a22);
  a33=(a33-a35);
  a35=casadi_sq(a33);
  a34=(a34+a35);
  a35=(a12*a27);
  a31=(a31-a35);
  a35=casadi_sq(a31);
  a34=(a34+a35);
  a35=(a12*a28);
  a30=(a30-a35);
  a35=casadi_sq(a30);
  a34=(a34+a35);
  a34=sqrt(a34);
  a35=(1./a34);
  if (res[0]!=0) res[0][3]=a35;
  a35=(a01*a24);
  a36=(a02*a24);
  a35=(a35-a36);
  a36=(a04*a24);
  a35=(a35-a36);
  a36=(a05*a24);
  a35=(a35+a36);
  a36=(a06*a24);
  a35=(a35+a36);
  a36=(a07*a24);
  a35=(a35-a36);
  a36=(a08*a24);
  a35=(a35-a36);
  a36=(a09*a24);
  a35=(a35+a36);
  a36=(a35*a23);
  a37=(a11*a24);
  a38=(a10*a24);
  a37=(a37-a38);
  a38=(a13*a24);
  a37=(a37+a38);
  a38=(a14*a24);
  a37=(a37-a38);
  a38=(a15*a24);
  a37=(a37-a38);
  a38=(a16*a24);
  a37=(a37+a38);
  a38=(a17*a24);
  a37=(a37+a38);
  a38=(a18*a24);
  a37=(a37-a38);
  a38=(a37*a25);
  a36=(a36-a38);
  a38=(a36*a20);
  a23=(a36*a23);
  a35=(a35-a23);
  a23=(a35*a22);
  a39=(a38*a03);
  a23=(a23-a39);
  a25=(a36*a25);
  a37=(a37+a25);
  a25=(a37*a27);
  a23=(a23+a25);
  a25=3.;
  a39=casadi_sq(a24);
  a25=(a25*a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a39=(a25*a28);
  a23=(a23+a39);
  a39=(a23*a03);
  a38=(a38+a39);
  a22=(a23*a22);
  a35=(a35-a22);
  a33=(a33/a34);
  a22=(a35*a33);
  a32=(a32/a34);
  a39=(a38*a32);
  a22=(a22-a39);
  a27=(a23*a27);
  a37=(a37-a27);
  a31=(a31/a34);
  a27=(a37*a31);
  a22=(a22+a27);
  a27=(a23*a28);
  a25=(a25-a27);
  a30=(a30/a34);
  a27=(a25*a30);
  a22=(a22+a27);
  a27=(a22*a32);
  a38=(a38+a27);
  a27=casadi_sq(a38);
  a33=(a22*a33);
  a35=(a35-a33);
  a35=casadi_sq(a35);
  a27=(a27+a35);
  a31=(a22*a31);
  a37=(a37-a31);
  a37=casadi_sq(a37);
  a27=(a27+a37);
  a37=(a22*a30);
  a25=(a25-a37);
  a37=casadi_sq(a25);
  a27=(a27+a37);
  a27=sqrt(a27);
  a37=(1./a27);
  if (res[0]!=0) res[0][4]=a37;
  a37=arg[1]? arg[1][14] : 0;
  a37=(1./a37);
  if (res[0]!=0) res[0][5]=a37;
  a38=(a38/a27);
  a38=(a38/a27);
  a37=(a36*a38);
  a20=(a20+a37);
  a37=(a22*a38);
  a32=(a32+a37);
  a32=(a32/a34);
  a37=(a29*a32);
  a20=(a20+a37);
  a37=(a23*a38);
  a03=(a03+a37);
  a37=(a12*a32);
  a03=(a03-a37);
  a03=(a03/a26);
  a37=(a21*a03);
  a20=(a20-a37);
  a20=(a20/a00);
  a37=(a01*a03);
  a37=(a20+a37);
  a31=(a10*a32);
  a37=(a37-a31);
  a38=(a24*a38);
  a37=(a37-a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][6]=a37;
  a37=(a02*a03);
  a37=(a20+a37);
  a31=(a11*a32);
  a37=(a37-a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][7]=a37;
  a37=(a04*a03);
  a37=(a20+a37);
  a31=(a13*a32);
  a37=(a37-a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][8]=a37;
  a37=(a05*a03);
  a37=(a20+a37);
  a31=(a14*a32);
  a37=(a37-a31);
  a37=(a37-a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][9]=a37;
  a37=(a06*a03);
  a37=(a20+a37);
  a31=(a15*a32);
  a37=(a37-a31);
  a37=(a37-a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][10]=a37;
  a37=(a07*a03);
  a37=(a20+a37);
  a31=(a16*a32);
  a37=(a37-a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][11]=a37;
  a37=(a08*a03);
  a37=(a20+a37);
  a31=(a17*a32);
  a37=(a37-a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][12]=a37;
  a03=(a09*a03);
  a20=(a20+a03);
  a32=(a18*a32);
  a20=(a20-a32);
  a20=(a20-a38);
  a20=(1./a20);
  if (res[0]!=0) res[0][13]=a20;
  a25=(a25/a27);
  a25=(a25/a27);
  a22=(a22*a25);
  a30=(a30-a22);
  a30=(a30/a34);
  a29=(a29*a30);
  a36=(a36*a25);
  a29=(a29-a36);
  a23=(a23*a25);
  a28=(a28-a23);
  a12=(a12*a30);
  a28=(a28-a12);
  a28=(a28/a26);
  a21=(a21*a28);
  a29=(a29-a21);
  a29=(a29/a00);
  a01=(a01*a28);
  a01=(a29+a01);
  a10=(a10*a30);
  a01=(a01-a10);
  a24=(a24*a25);
  a01=(a01+a24);
  a01=(1./a01);
  if (res[0]!=0) res[0][14]=a01;
  a02=(a02*a28);
  a02=(a29+a02);
  a11=(a11*a30);
  a02=(a02-a11);
  a02=(a02-a24);
  a02=(1./a02);
  if (res[0]!=0) res[0][15]=a02;
  a04=(a04*a28);
  a04=(a29+a04);
  a13=(a13*a30);
  a04=(a04-a13);
  a04=(a04-a24);
  a04=(1./a04);
  if (res[0]!=0) res[0][16]=a04;
  a05=(a05*a28);
  a05=(a29+a05);
  a14=(a14*a30);
  a05=(a05-a14);
  a05=(a05+a24);
  a05=(1./a05);
  if (res[0]!=0) res[0][17]=a05;
  a06=(a06*a28);
  a06=(a29+a06);
  a15=(a15*a30);
  a06=(a06-a15);
  a06=(a06+a24);
  a06=(1./a06);
  if (res[0]!=0) res[0][18]=a06;
  a07=(a07*a28);
  a07=(a29+a07);
  a16=(a16*a30);
  a07=(a07-a16);
  a07=(a07-a24);
  a07=(1./a07);
  if (res[0]!=0) res[0][19]=a07;
  a08=(a08*a28);
  a08=(a29+a08);
  a17=(a17*a30);
  a08=(a08-a17);
  a08=(a08-a24);
  a08=(1./a08);
  if (res[0]!=0) res[0][20]=a08;
  a09=(a09*a28);
  a29=(a29+a09);
  a18=(a18*a30);
  a29=(a29-a18);
  a29=(a29+a24);
  a29=(1./a29);
  if (res[0]!=0) res[0][21]=a29;
  a19=sqrt(a19);
  a19=(1./a19);
  if (res[0]!=0) res[0][22]=a19;
  a19=arg[0]? arg[0][44] : 0;
  a19=(1./a19);
  if (res[0]!=0) res[0][23]=a19;
  a19=arg[0]? arg[0][40] : 0;
  a19=(1./a19);
  if (res[0]!=0) res[0][24]=a19;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_controller_reciprocals_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_controller_reciprocals_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_controller_reciprocals_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_paper_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_ground:(x[37])->(x_ground[37]) */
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

int octo_coax_x8_paper_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_ground_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_ground_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_ground_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_ground_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_ground_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_paper_kernel_ground_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_dynamics_setup:(i0[47])->(o0[14]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int octo_coax_x8_paper_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_dynamics_setup_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_dynamics_setup_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_paper_kernel_controller_setup:(i0[47],i1[16],i2)->(o0[145]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][46] : 0;
  a00=(a00*a01);
  if (res[0]!=0) res[0][0]=a00;
  a00=5.0000000000000000e-01;
  a01=arg[1]? arg[1][15] : 0;
  a00=(a00<a01);
  if (res[0]!=0) res[0][1]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][2]=a00;
  a00=8.;
  a01=arg[1]? arg[1][14] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][3]=a02;
  a02=64.;
  a03=arg[0]? arg[0][15] : 0;
  a04=arg[0]? arg[0][16] : 0;
  a05=(a03+a04);
  a06=arg[0]? arg[0][17] : 0;
  a05=(a05+a06);
  a07=arg[0]? arg[0][18] : 0;
  a05=(a05+a07);
  a08=arg[0]? arg[0][19] : 0;
  a05=(a05+a08);
  a09=arg[0]? arg[0][20] : 0;
  a05=(a05+a09);
  a10=arg[0]? arg[0][21] : 0;
  a05=(a05+a10);
  a11=arg[0]? arg[0][22] : 0;
  a05=(a05+a11);
  a12=casadi_sq(a05);
  a02=(a02+a12);
  a12=arg[0]? arg[0][7] : 0;
  a13=arg[0]? arg[0][8] : 0;
  a14=(a12+a13);
  a15=arg[0]? arg[0][9] : 0;
  a14=(a14+a15);
  a16=arg[0]? arg[0][10] : 0;
  a14=(a14+a16);
  a17=arg[0]? arg[0][11] : 0;
  a14=(a14+a17);
  a18=arg[0]? arg[0][12] : 0;
  a14=(a14+a18);
  a19=arg[0]? arg[0][13] : 0;
  a14=(a14+a19);
  a20=arg[0]? arg[0][14] : 0;
  a14=(a14+a20);
  a21=casadi_sq(a14);
  a02=(a02+a21);
  a02=sqrt(a02);
  a00=(a00/a02);
  a21=arg[0]? arg[0][35] : 0;
  a22=arg[0]? arg[0][34] : 0;
  a23=(a21/a22);
  a24=(a03*a23);
  a25=(a04*a23);
  a24=(a24-a25);
  a25=(a06*a23);
  a24=(a24-a25);
  a25=(a07*a23);
  a24=(a24+a25);
  a25=(a08*a23);
  a24=(a24+a25);
  a25=(a09*a23);
  a24=(a24-a25);
  a25=(a10*a23);
  a24=(a24-a25);
  a25=(a11*a23);
  a24=(a24+a25);
  a25=(a05/a02);
  a26=(a24*a25);
  a27=(a13*a23);
  a28=(a12*a23);
  a27=(a27-a28);
  a28=(a15*a23);
  a27=(a27+a28);
  a28=(a16*a23);
  a27=(a27-a28);
  a28=(a17*a23);
  a27=(a27-a28);
  a28=(a18*a23);
  a27=(a27+a28);
  a28=(a19*a23);
  a27=(a27+a28);
  a28=(a20*a23);
  a27=(a27-a28);
  a28=(a14/a02);
  a29=(a27*a28);
  a26=(a26-a29);
  a29=(a26*a00);
  a30=(a26*a25);
  a24=(a24-a30);
  a30=casadi_sq(a03);
  a31=casadi_sq(a04);
  a30=(a30+a31);
  a31=casadi_sq(a06);
  a30=(a30+a31);
  a31=casadi_sq(a07);
  a30=(a30+a31);
  a31=casadi_sq(a08);
  a30=(a30+a31);
  a31=casadi_sq(a09);
  a30=(a30+a31);
  a31=casadi_sq(a10);
  a30=(a30+a31);
  a31=casadi_sq(a11);
  a30=(a30+a31);
  a31=(a05*a00);
  a32=(a30*a25);
  a31=(a31+a32);
  a32=(a12*a03);
  a33=(a13*a04);
  a32=(a32+a33);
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
  a33=(a32*a28);
  a31=(a31+a33);
  a33=(a31*a25);
  a30=(a30-a33);
  a33=(a31*a00);
  a05=(a05-a33);
  a33=casadi_sq(a05);
  a34=casadi_sq(a30);
  a33=(a33+a34);
  a34=(a31*a28);
  a34=(a34-a32);
  a32=casadi_sq(a34);
  a33=(a33+a32);
  a32=(a23*a03);
  a35=(a23*a04);
  a32=(a32-a35);
  a35=(a23*a06);
  a32=(a32-a35);
  a35=(a23*a07);
  a32=(a32+a35);
  a35=(a23*a08);
  a32=(a32+a35);
  a35=(a23*a09);
  a32=(a32-a35);
  a35=(a23*a10);
  a32=(a32-a35);
  a35=(a23*a11);
  a32=(a32+a35);
  a35=casadi_sq(a32);
  a33=(a33+a35);
  a33=sqrt(a33);
  a30=(a30/a33);
  a35=(a24*a30);
  a05=(a05/a33);
  a36=(a29*a05);
  a35=(a35-a36);
  a36=(a26*a28);
  a27=(a27+a36);
  a34=(a34/a33);
  a36=(a27*a34);
  a35=(a35+a36);
  a36=3.;
  a37=casadi_sq(a23);
  a36=(a36*a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a32=(a32/a33);
  a37=(a36*a32);
  a35=(a35+a37);
  a37=(a35*a05);
  a29=(a29+a37);
  a37=(a35*a30);
  a24=(a24-a37);
  a37=(a14*a00);
  a38=(a03*a12);
  a39=(a04*a13);
  a38=(a38+a39);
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
  a39=(a38*a25);
  a37=(a37+a39);
  a39=casadi_sq(a12);
  a40=casadi_sq(a13);
  a39=(a39+a40);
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
  a40=(a39*a28);
  a37=(a37+a40);
  a40=(a37*a25);
  a40=(a40-a38);
  a38=(a37*a00);
  a38=(a38-a14);
  a14=(a38*a05);
  a41=(a40*a30);
  a14=(a14+a41);
  a41=(a37*a28);
  a39=(a39-a41);
  a41=(a39*a34);
  a14=(a14+a41);
  a41=(a23*a13);
  a42=(a23*a12);
  a41=(a41-a42);
  a42=(a23*a15);
  a41=(a41+a42);
  a42=(a23*a16);
  a41=(a41-a42);
  a42=(a23*a17);
  a41=(a41-a42);
  a42=(a23*a18);
  a41=(a41+a42);
  a42=(a23*a19);
  a41=(a41+a42);
  a42=(a23*a20);
  a41=(a41-a42);
  a42=(a41*a32);
  a14=(a14+a42);
  a42=(a14*a30);
  a40=(a40-a42);
  a42=(a14*a05);
  a38=(a38-a42);
  a42=casadi_sq(a38);
  a43=casadi_sq(a40);
  a42=(a42+a43);
  a43=(a14*a34);
  a39=(a39-a43);
  a43=casadi_sq(a39);
  a42=(a42+a43);
  a43=(a14*a32);
  a41=(a41-a43);
  a43=casadi_sq(a41);
  a42=(a42+a43);
  a42=sqrt(a42);
  a40=(a40/a42);
  a43=(a24*a40);
  a38=(a38/a42);
  a44=(a29*a38);
  a43=(a43-a44);
  a44=(a35*a34);
  a27=(a27-a44);
  a39=(a39/a42);
  a44=(a27*a39);
  a43=(a43+a44);
  a44=(a35*a32);
  a36=(a36-a44);
  a41=(a41/a42);
  a44=(a36*a41);
  a43=(a43+a44);
  a44=(a43*a38);
  a29=(a29+a44);
  a44=casadi_sq(a29);
  a45=(a43*a40);
  a24=(a24-a45);
  a45=casadi_sq(a24);
  a44=(a44+a45);
  a45=(a43*a39);
  a27=(a27-a45);
  a45=casadi_sq(a27);
  a44=(a44+a45);
  a45=(a43*a41);
  a36=(a36-a45);
  a45=casadi_sq(a36);
  a44=(a44+a45);
  a44=sqrt(a44);
  a29=(a29/a44);
  a29=(a29/a44);
  a45=(a26*a29);
  a00=(a00+a45);
  a45=(a43*a29);
  a38=(a38+a45);
  a38=(a38/a42);
  a45=(a37*a38);
  a00=(a00+a45);
  a45=(a35*a29);
  a05=(a05+a45);
  a45=(a14*a38);
  a05=(a05-a45);
  a05=(a05/a33);
  a45=(a31*a05);
  a00=(a00-a45);
  a00=(a00/a02);
  a45=(a03*a05);
  a45=(a00+a45);
  a46=(a12*a38);
  a45=(a45-a46);
  a29=(a23*a29);
  a45=(a45-a29);
  if (res[0]!=0) res[0][4]=a45;
  a46=arg[1]? arg[1][11] : 0;
  a46=(-a46);
  if (res[0]!=0) res[0][5]=a46;
  if (res[0]!=0) res[0][6]=a25;
  if (res[0]!=0) res[0][7]=a28;
  a24=(a24/a44);
  if (res[0]!=0) res[0][8]=a24;
  a27=(a27/a44);
  if (res[0]!=0) res[0][9]=a27;
  if (res[0]!=0) res[0][10]=a44;
  if (res[0]!=0) res[0][11]=a26;
  if (res[0]!=0) res[0][12]=a40;
  if (res[0]!=0) res[0][13]=a39;
  if (res[0]!=0) res[0][14]=a43;
  if (res[0]!=0) res[0][15]=a42;
  if (res[0]!=0) res[0][16]=a37;
  if (res[0]!=0) res[0][17]=a30;
  if (res[0]!=0) res[0][18]=a34;
  if (res[0]!=0) res[0][19]=a35;
  if (res[0]!=0) res[0][20]=a14;
  if (res[0]!=0) res[0][21]=a33;
  if (res[0]!=0) res[0][22]=a31;
  if (res[0]!=0) res[0][23]=a02;
  if (res[0]!=0) res[0][24]=a23;
  a34=9.9999999999999998e-13;
  a30=casadi_fmax(a45,a34);
  if (res[0]!=0) res[0][25]=a30;
  a39=(a04*a05);
  a39=(a00+a39);
  a40=(a13*a38);
  a39=(a39-a40);
  a39=(a39+a29);
  a40=casadi_fmax(a39,a34);
  if (res[0]!=0) res[0][26]=a40;
  a27=(a06*a05);
  a27=(a00+a27);
  a24=(a15*a38);
  a27=(a27-a24);
  a27=(a27+a29);
  a24=casadi_fmax(a27,a34);
  if (res[0]!=0) res[0][27]=a24;
  a28=(a07*a05);
  a28=(a00+a28);
  a25=(a16*a38);
  a28=(a28-a25);
  a28=(a28-a29);
  a25=casadi_fmax(a28,a34);
  if (res[0]!=0) res[0][28]=a25;
  a46=(a08*a05);
  a46=(a00+a46);
  a47=(a17*a38);
  a46=(a46-a47);
  a46=(a46-a29);
  a47=casadi_fmax(a46,a34);
  if (res[0]!=0) res[0][29]=a47;
  a48=(a09*a05);
  a48=(a00+a48);
  a49=(a18*a38);
  a48=(a48-a49);
  a48=(a48+a29);
  a49=casadi_fmax(a48,a34);
  if (res[0]!=0) res[0][30]=a49;
  a50=(a10*a05);
  a50=(a00+a50);
  a51=(a19*a38);
  a50=(a50-a51);
  a50=(a50+a29);
  a51=casadi_fmax(a50,a34);
  if (res[0]!=0) res[0][31]=a51;
  a05=(a11*a05);
  a00=(a00+a05);
  a38=(a20*a38);
  a00=(a00-a38);
  a00=(a00-a29);
  a29=casadi_fmax(a00,a34);
  if (res[0]!=0) res[0][32]=a29;
  a38=(a30/a01);
  if (res[0]!=0) res[0][33]=a38;
  a38=(a40/a01);
  if (res[0]!=0) res[0][34]=a38;
  a38=(a24/a01);
  if (res[0]!=0) res[0][35]=a38;
  a38=(a25/a01);
  if (res[0]!=0) res[0][36]=a38;
  a38=(a47/a01);
  if (res[0]!=0) res[0][37]=a38;
  a38=(a49/a01);
  if (res[0]!=0) res[0][38]=a38;
  a38=(a51/a01);
  if (res[0]!=0) res[0][39]=a38;
  a38=(a29/a01);
  if (res[0]!=0) res[0][40]=a38;
  a38=casadi_fabs(a45);
  a38=(a34<a38);
  if (res[0]!=0) res[0][41]=a38;
  a05=0.;
  a52=(a05<a45);
  a53=(!a52);
  a54=(a01/a45);
  a54=(a38?a54:0);
  a53=(a53?a54:0);
  a53=(a38?a53:0);
  a55=(!a38);
  a56=-1.0000000000000000e+30;
  a57=(a55?a56:0);
  a53=(a53+a57);
  if (res[0]!=0) res[0][42]=a53;
  if (res[0]!=0) res[0][43]=a39;
  a53=casadi_fabs(a39);
  a53=(a34<a53);
  if (res[0]!=0) res[0][44]=a53;
  a57=(a05<a39);
  a58=(!a57);
  a59=(a01/a39);
  a59=(a53?a59:0);
  a58=(a58?a59:0);
  a58=(a53?a58:0);
  a60=(!a53);
  a61=(a60?a56:0);
  a58=(a58+a61);
  if (res[0]!=0) res[0][45]=a58;
  if (res[0]!=0) res[0][46]=a27;
  a58=casadi_fabs(a27);
  a58=(a34<a58);
  if (res[0]!=0) res[0][47]=a58;
  a61=(a05<a27);
  a62=(!a61);
  a63=(a01/a27);
  a63=(a58?a63:0);
  a62=(a62?a63:0);
  a62=(a58?a62:0);
  a64=(!a58);
  a65=(a64?a56:0);
  a62=(a62+a65);
  if (res[0]!=0) res[0][48]=a62;
  if (res[0]!=0) res[0][49]=a28;
  a62=casadi_fabs(a28);
  a62=(a34<a62);
  if (res[0]!=0) res[0][50]=a62;
  a65=(a05<a28);
  a66=(!a65);
  a67=(a01/a28);
  a67=(a62?a67:0);
  a66=(a66?a67:0);
  a66=(a62?a66:0);
  a68=(!a62);
  a69=(a68?a56:0);
  a66=(a66+a69);
  if (res[0]!=0) res[0][51]=a66;
  if (res[0]!=0) res[0][52]=a46;
  a66=casadi_fabs(a46);
  a66=(a34<a66);
  if (res[0]!=0) res[0][53]=a66;
  a69=(a05<a46);
  a70=(!a69);
  a71=(a01/a46);
  a71=(a66?a71:0);
  a70=(a70?a71:0);
  a70=(a66?a70:0);
  a72=(!a66);
  a73=(a72?a56:0);
  a70=(a70+a73);
  if (res[0]!=0) res[0][54]=a70;
  if (res[0]!=0) res[0][55]=a48;
  a70=casadi_fabs(a48);
  a70=(a34<a70);
  if (res[0]!=0) res[0][56]=a70;
  a73=(a05<a48);
  a74=(!a73);
  a75=(a01/a48);
  a75=(a70?a75:0);
  a74=(a74?a75:0);
  a74=(a70?a74:0);
  a76=(!a70);
  a77=(a76?a56:0);
  a74=(a74+a77);
  if (res[0]!=0) res[0][57]=a74;
  if (res[0]!=0) res[0][58]=a50;
  a74=casadi_fabs(a50);
  a74=(a34<a74);
  if (res[0]!=0) res[0][59]=a74;
  a77=(a05<a50);
  a78=(!a77);
  a79=(a01/a50);
  a79=(a74?a79:0);
  a78=(a78?a79:0);
  a78=(a74?a78:0);
  a80=(!a74);
  a81=(a80?a56:0);
  a78=(a78+a81);
  if (res[0]!=0) res[0][60]=a78;
  if (res[0]!=0) res[0][61]=a00;
  a78=casadi_fabs(a00);
  a78=(a34<a78);
  if (res[0]!=0) res[0][62]=a78;
  a81=(a05<a00);
  a82=(!a81);
  a83=(a01/a00);
  a83=(a78?a83:0);
  a82=(a82?a83:0);
  a82=(a78?a82:0);
  a84=(!a78);
  a85=(a84?a56:0);
  a82=(a82+a85);
  if (res[0]!=0) res[0][63]=a82;
  a52=(a52?a54:0);
  a38=(a38?a52:0);
  a52=1.0000000000000000e+30;
  a55=(a55?a52:0);
  a38=(a38+a55);
  if (res[0]!=0) res[0][64]=a38;
  a57=(a57?a59:0);
  a53=(a53?a57:0);
  a60=(a60?a52:0);
  a53=(a53+a60);
  if (res[0]!=0) res[0][65]=a53;
  a61=(a61?a63:0);
  a58=(a58?a61:0);
  a64=(a64?a52:0);
  a58=(a58+a64);
  if (res[0]!=0) res[0][66]=a58;
  a65=(a65?a67:0);
  a62=(a62?a65:0);
  a68=(a68?a52:0);
  a62=(a62+a68);
  if (res[0]!=0) res[0][67]=a62;
  a69=(a69?a71:0);
  a66=(a66?a69:0);
  a72=(a72?a52:0);
  a66=(a66+a72);
  if (res[0]!=0) res[0][68]=a66;
  a73=(a73?a75:0);
  a70=(a70?a73:0);
  a76=(a76?a52:0);
  a70=(a70+a76);
  if (res[0]!=0) res[0][69]=a70;
  a77=(a77?a79:0);
  a74=(a74?a77:0);
  a80=(a80?a52:0);
  a74=(a74+a80);
  if (res[0]!=0) res[0][70]=a74;
  a81=(a81?a83:0);
  a78=(a78?a81:0);
  a84=(a84?a52:0);
  a78=(a78+a84);
  if (res[0]!=0) res[0][71]=a78;
  a78=arg[1]? arg[1][12] : 0;
  a78=(-a78);
  if (res[0]!=0) res[0][72]=a78;
  a78=arg[1]? arg[1][13] : 0;
  a78=(-a78);
  if (res[0]!=0) res[0][73]=a78;
  a36=(a36/a44);
  a36=(a36/a44);
  a43=(a43*a36);
  a41=(a41-a43);
  a41=(a41/a42);
  a37=(a37*a41);
  a26=(a26*a36);
  a37=(a37-a26);
  a35=(a35*a36);
  a32=(a32-a35);
  a14=(a14*a41);
  a32=(a32-a14);
  a32=(a32/a33);
  a31=(a31*a32);
  a37=(a37-a31);
  a37=(a37/a02);
  a03=(a03*a32);
  a03=(a37+a03);
  a12=(a12*a41);
  a03=(a03-a12);
  a23=(a23*a36);
  a03=(a03+a23);
  if (res[0]!=0) res[0][74]=a03;
  a36=casadi_fabs(a03);
  a36=(a34<a36);
  if (res[0]!=0) res[0][75]=a36;
  a12=(a05<a03);
  a31=(!a12);
  a14=(a01/a03);
  a14=(a36?a14:0);
  a31=(a31?a14:0);
  a31=(a36?a31:0);
  a35=(!a36);
  a26=(a35?a56:0);
  a31=(a31+a26);
  if (res[0]!=0) res[0][76]=a31;
  a04=(a04*a32);
  a04=(a37+a04);
  a13=(a13*a41);
  a04=(a04-a13);
  a04=(a04-a23);
  if (res[0]!=0) res[0][77]=a04;
  a13=casadi_fabs(a04);
  a13=(a34<a13);
  if (res[0]!=0) res[0][78]=a13;
  a31=(a05<a04);
  a26=(!a31);
  a43=(a01/a04);
  a43=(a13?a43:0);
  a26=(a26?a43:0);
  a26=(a13?a26:0);
  a78=(!a13);
  a84=(a78?a56:0);
  a26=(a26+a84);
  if (res[0]!=0) res[0][79]=a26;
  a06=(a06*a32);
  a06=(a37+a06);
  a15=(a15*a41);
  a06=(a06-a15);
  a06=(a06-a23);
  if (res[0]!=0) res[0][80]=a06;
  a15=casadi_fabs(a06);
  a15=(a34<a15);
  if (res[0]!=0) res[0][81]=a15;
  a26=(a05<a06);
  a84=(!a26);
  a81=(a01/a06);
  a81=(a15?a81:0);
  a84=(a84?a81:0);
  a84=(a15?a84:0);
  a83=(!a15);
  a74=(a83?a56:0);
  a84=(a84+a74);
  if (res[0]!=0) res[0][82]=a84;
  a07=(a07*a32);
  a07=(a37+a07);
  a16=(a16*a41);
  a07=(a07-a16);
  a07=(a07+a23);
  if (res[0]!=0) res[0][83]=a07;
  a16=casadi_fabs(a07);
  a16=(a34<a16);
  if (res[0]!=0) res[0][84]=a16;
  a84=(a05<a07);
  a74=(!a84);
  a80=(a01/a07);
  a80=(a16?a80:0);
  a74=(a74?a80:0);
  a74=(a16?a74:0);
  a77=(!a16);
  a79=(a77?a56:0);
  a74=(a74+a79);
  if (res[0]!=0) res[0][85]=a74;
  a08=(a08*a32);
  a08=(a37+a08);
  a17=(a17*a41);
  a08=(a08-a17);
  a08=(a08+a23);
  if (res[0]!=0) res[0][86]=a08;
  a17=casadi_fabs(a08);
  a17=(a34<a17);
  if (res[0]!=0) res[0][87]=a17;
  a74=(a05<a08);
  a79=(!a74);
  a70=(a01/a08);
  a70=(a17?a70:0);
  a79=(a79?a70:0);
  a79=(a17?a79:0);
  a76=(!a17);
  a73=(a76?a56:0);
  a79=(a79+a73);
  if (res[0]!=0) res[0][88]=a79;
  a09=(a09*a32);
  a09=(a37+a09);
  a18=(a18*a41);
  a09=(a09-a18);
  a09=(a09-a23);
  if (res[0]!=0) res[0][89]=a09;
  a18=casadi_fabs(a09);
  a18=(a34<a18);
  if (res[0]!=0) res[0][90]=a18;
  a79=(a05<a09);
  a73=(!a79);
  a75=(a01/a09);
  a75=(a18?a75:0);
  a73=(a73?a75:0);
  a73=(a18?a73:0);
  a66=(!a18);
  a72=(a66?a56:0);
  a73=(a73+a72);
  if (res[0]!=0) res[0][91]=a73;
  a10=(a10*a32);
  a10=(a37+a10);
  a19=(a19*a41);
  a10=(a10-a19);
  a10=(a10-a23);
  if (res[0]!=0) res[0][92]=a10;
  a19=casadi_fabs(a10);
  a19=(a34<a19);
  if (res[0]!=0) res[0][93]=a19;
  a73=(a05<a10);
  a72=(!a73);
  a69=(a01/a10);
  a69=(a19?a69:0);
  a72=(a72?a69:0);
  a72=(a19?a72:0);
  a71=(!a19);
  a62=(a71?a56:0);
  a72=(a72+a62);
  if (res[0]!=0) res[0][94]=a72;
  a11=(a11*a32);
  a37=(a37+a11);
  a20=(a20*a41);
  a37=(a37-a20);
  a37=(a37+a23);
  if (res[0]!=0) res[0][95]=a37;
  a23=casadi_fabs(a37);
  a34=(a34<a23);
  if (res[0]!=0) res[0][96]=a34;
  a05=(a05<a37);
  a23=(!a05);
  a01=(a01/a37);
  a01=(a34?a01:0);
  a23=(a23?a01:0);
  a23=(a34?a23:0);
  a20=(!a34);
  a56=(a20?a56:0);
  a23=(a23+a56);
  if (res[0]!=0) res[0][97]=a23;
  a12=(a12?a14:0);
  a36=(a36?a12:0);
  a35=(a35?a52:0);
  a36=(a36+a35);
  if (res[0]!=0) res[0][98]=a36;
  a31=(a31?a43:0);
  a13=(a13?a31:0);
  a78=(a78?a52:0);
  a13=(a13+a78);
  if (res[0]!=0) res[0][99]=a13;
  a26=(a26?a81:0);
  a15=(a15?a26:0);
  a83=(a83?a52:0);
  a15=(a15+a83);
  if (res[0]!=0) res[0][100]=a15;
  a84=(a84?a80:0);
  a16=(a16?a84:0);
  a77=(a77?a52:0);
  a16=(a16+a77);
  if (res[0]!=0) res[0][101]=a16;
  a74=(a74?a70:0);
  a17=(a17?a74:0);
  a76=(a76?a52:0);
  a17=(a17+a76);
  if (res[0]!=0) res[0][102]=a17;
  a79=(a79?a75:0);
  a18=(a18?a79:0);
  a66=(a66?a52:0);
  a18=(a18+a66);
  if (res[0]!=0) res[0][103]=a18;
  a73=(a73?a69:0);
  a19=(a19?a73:0);
  a71=(a71?a52:0);
  a19=(a19+a71);
  if (res[0]!=0) res[0][104]=a19;
  a05=(a05?a01:0);
  a34=(a34?a05:0);
  a20=(a20?a52:0);
  a34=(a34+a20);
  if (res[0]!=0) res[0][105]=a34;
  a34=sqrt(a22);
  if (res[0]!=0) res[0][106]=a34;
  a20=arg[0]? arg[0][37] : 0;
  a21=(a20*a21);
  if (res[0]!=0) res[0][107]=a21;
  a21=arg[0]? arg[0][39] : 0;
  a52=arg[0]? arg[0][41] : 0;
  a52=(a20*a52);
  a05=arg[0]? arg[0][40] : 0;
  a52=(a52/a05);
  a21=(a21+a52);
  if (res[0]!=0) res[0][108]=a21;
  a21=arg[0]? arg[0][43] : 0;
  a21=casadi_sq(a21);
  if (res[0]!=0) res[0][109]=a21;
  a21=arg[0]? arg[0][42] : 0;
  a21=(a21*a20);
  a21=(a21/a05);
  if (res[0]!=0) res[0][110]=a21;
  a21=arg[1]? arg[1][3] : 0;
  a21=(-a21);
  if (res[0]!=0) res[0][111]=a21;
  a44=(1./a44);
  if (res[0]!=0) res[0][112]=a44;
  a42=(1./a42);
  if (res[0]!=0) res[0][113]=a42;
  a33=(1./a33);
  if (res[0]!=0) res[0][114]=a33;
  a02=(1./a02);
  if (res[0]!=0) res[0][115]=a02;
  a30=(1./a30);
  if (res[0]!=0) res[0][116]=a30;
  a40=(1./a40);
  if (res[0]!=0) res[0][117]=a40;
  a24=(1./a24);
  if (res[0]!=0) res[0][118]=a24;
  a25=(1./a25);
  if (res[0]!=0) res[0][119]=a25;
  a47=(1./a47);
  if (res[0]!=0) res[0][120]=a47;
  a49=(1./a49);
  if (res[0]!=0) res[0][121]=a49;
  a51=(1./a51);
  if (res[0]!=0) res[0][122]=a51;
  a29=(1./a29);
  if (res[0]!=0) res[0][123]=a29;
  a45=(1./a45);
  if (res[0]!=0) res[0][124]=a45;
  a39=(1./a39);
  if (res[0]!=0) res[0][125]=a39;
  a27=(1./a27);
  if (res[0]!=0) res[0][126]=a27;
  a28=(1./a28);
  if (res[0]!=0) res[0][127]=a28;
  a46=(1./a46);
  if (res[0]!=0) res[0][128]=a46;
  a48=(1./a48);
  if (res[0]!=0) res[0][129]=a48;
  a50=(1./a50);
  if (res[0]!=0) res[0][130]=a50;
  a00=(1./a00);
  if (res[0]!=0) res[0][131]=a00;
  a00=1.5915494309189535e-01;
  if (res[0]!=0) res[0][132]=a00;
  a03=(1./a03);
  if (res[0]!=0) res[0][133]=a03;
  a04=(1./a04);
  if (res[0]!=0) res[0][134]=a04;
  a06=(1./a06);
  if (res[0]!=0) res[0][135]=a06;
  a07=(1./a07);
  if (res[0]!=0) res[0][136]=a07;
  a08=(1./a08);
  if (res[0]!=0) res[0][137]=a08;
  a09=(1./a09);
  if (res[0]!=0) res[0][138]=a09;
  a10=(1./a10);
  if (res[0]!=0) res[0][139]=a10;
  a37=(1./a37);
  if (res[0]!=0) res[0][140]=a37;
  a34=(1./a34);
  if (res[0]!=0) res[0][141]=a34;
  a34=arg[0]? arg[0][44] : 0;
  a34=(1./a34);
  if (res[0]!=0) res[0][142]=a34;
  a05=(1./a05);
  if (res[0]!=0) res[0][143]=a05;
  a22=(1./a22);
  if (res[0]!=0) res[0][144]=a22;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_paper_kernel_controller_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_paper_kernel_controller_setup_release(int mem) {
}

void octo_coax_x8_paper_paper_kernel_controller_setup_incref(void) {
}

void octo_coax_x8_paper_paper_kernel_controller_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_paper_kernel_controller_setup_n_in(void) { return 3;}

casadi_int octo_coax_x8_paper_paper_kernel_controller_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_paper_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_paper_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_paper_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int octo_coax_x8_paper_paper_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_paper_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


