/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) octo_coax_x8_full_paper_casadi_ ## ID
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
void octo_coax_x8_full_paper_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int octo_coax_x8_full_paper_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int octo_coax_x8_full_paper_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {37, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {47, 1, 1};
static const casadi_int casadi_s4[3] = {16, 1, 1};
static const casadi_int casadi_s5[3] = {25, 1, 1};
static const casadi_int casadi_s6[3] = {8, 1, 1};
static const casadi_int casadi_s7[3] = {161, 1, 1};

/* octo_coax_x8_full_paper_kernel_controller:(i0[37],i1,i2[4],i3[47],i4[16],i5,i6[25])->(o0[8],o1) */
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
  a015=arg[3]? arg[3][32] : 0;
  a014=(a014-a015);
  a016=arg[3]? arg[3][35] : 0;
  a017=arg[6]? arg[6][1] : 0;
  a018=(a016*a017);
  a019=(a014*a018);
  a020=arg[3]? arg[3][16] : 0;
  a020=(a020-a015);
  a021=(a020*a018);
  a019=(a019-a021);
  a021=arg[3]? arg[3][17] : 0;
  a021=(a021-a015);
  a022=(a021*a018);
  a019=(a019-a022);
  a022=arg[3]? arg[3][18] : 0;
  a022=(a022-a015);
  a023=(a022*a018);
  a019=(a019+a023);
  a023=arg[3]? arg[3][19] : 0;
  a023=(a023-a015);
  a024=(a023*a018);
  a019=(a019+a024);
  a024=arg[3]? arg[3][20] : 0;
  a024=(a024-a015);
  a025=(a024*a018);
  a019=(a019-a025);
  a025=arg[3]? arg[3][21] : 0;
  a025=(a025-a015);
  a026=(a025*a018);
  a019=(a019-a026);
  a026=arg[3]? arg[3][22] : 0;
  a026=(a026-a015);
  a015=(a026*a018);
  a019=(a019+a015);
  a015=(a014+a020);
  a015=(a015+a021);
  a015=(a015+a022);
  a015=(a015+a023);
  a015=(a015+a024);
  a015=(a015+a025);
  a015=(a015+a026);
  a027=(a015*a013);
  a028=(a019*a027);
  a029=arg[3]? arg[3][31] : 0;
  a030=arg[3]? arg[3][7] : 0;
  a030=(a029-a030);
  a031=(a030*a018);
  a032=arg[3]? arg[3][8] : 0;
  a032=(a029-a032);
  a033=(a032*a018);
  a031=(a031-a033);
  a033=arg[3]? arg[3][9] : 0;
  a033=(a029-a033);
  a034=(a033*a018);
  a031=(a031-a034);
  a034=arg[3]? arg[3][10] : 0;
  a034=(a029-a034);
  a035=(a034*a018);
  a031=(a031+a035);
  a035=arg[3]? arg[3][11] : 0;
  a035=(a029-a035);
  a036=(a035*a018);
  a031=(a031+a036);
  a036=arg[3]? arg[3][12] : 0;
  a036=(a029-a036);
  a037=(a036*a018);
  a031=(a031-a037);
  a037=arg[3]? arg[3][13] : 0;
  a037=(a029-a037);
  a038=(a037*a018);
  a031=(a031-a038);
  a038=arg[3]? arg[3][14] : 0;
  a029=(a029-a038);
  a038=(a029*a018);
  a031=(a031+a038);
  a038=(a030+a032);
  a038=(a038+a033);
  a038=(a038+a034);
  a038=(a038+a035);
  a038=(a038+a036);
  a038=(a038+a037);
  a038=(a038+a029);
  a039=(a038*a013);
  a040=(a031*a039);
  a028=(a028+a040);
  a040=(a028*a010);
  a041=(a028*a027);
  a019=(a019-a041);
  a041=casadi_sq(a014);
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
  a042=casadi_sq(a026);
  a041=(a041+a042);
  a042=(a015*a010);
  a043=(a041*a027);
  a042=(a042+a043);
  a043=(a030*a014);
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
  a044=(a029*a026);
  a043=(a043+a044);
  a044=(a043*a039);
  a042=(a042+a044);
  a044=(a042*a027);
  a041=(a041-a044);
  a044=arg[6]? arg[6][2] : 0;
  a041=(a041*a044);
  a045=(a019*a041);
  a046=(a042*a010);
  a015=(a015-a046);
  a015=(a015*a044);
  a046=(a040*a015);
  a045=(a045-a046);
  a046=(a028*a039);
  a031=(a031-a046);
  a046=(a042*a039);
  a043=(a043-a046);
  a043=(a043*a044);
  a046=(a031*a043);
  a045=(a045+a046);
  a046=3.;
  a047=casadi_sq(a018);
  a046=(a046*a047);
  a046=(a046+a047);
  a046=(a046+a047);
  a046=(a046+a047);
  a046=(a046+a047);
  a046=(a046+a047);
  a047=(a018*a014);
  a048=(a018*a020);
  a047=(a047-a048);
  a048=(a018*a021);
  a047=(a047-a048);
  a048=(a018*a022);
  a047=(a047+a048);
  a048=(a018*a023);
  a047=(a047+a048);
  a048=(a018*a024);
  a047=(a047-a048);
  a048=(a018*a025);
  a047=(a047-a048);
  a048=(a018*a026);
  a047=(a047+a048);
  a047=(a047*a044);
  a048=(a046*a047);
  a045=(a045+a048);
  a048=(a045*a015);
  a040=(a040+a048);
  a048=(a045*a041);
  a019=(a019-a048);
  a048=(a014*a030);
  a049=(a020*a032);
  a048=(a048+a049);
  a049=(a021*a033);
  a048=(a048+a049);
  a049=(a022*a034);
  a048=(a048+a049);
  a049=(a023*a035);
  a048=(a048+a049);
  a049=(a024*a036);
  a048=(a048+a049);
  a049=(a025*a037);
  a048=(a048+a049);
  a049=(a026*a029);
  a048=(a048+a049);
  a049=(a038*a010);
  a050=(a048*a027);
  a049=(a049+a050);
  a050=casadi_sq(a030);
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
  a051=casadi_sq(a029);
  a050=(a050+a051);
  a051=(a050*a039);
  a049=(a049+a051);
  a051=(a049*a027);
  a048=(a048-a051);
  a051=(a049*a010);
  a038=(a038-a051);
  a051=(a038*a015);
  a052=(a048*a041);
  a051=(a051+a052);
  a052=(a049*a039);
  a050=(a050-a052);
  a052=(a050*a043);
  a051=(a051+a052);
  a052=(a018*a030);
  a053=(a018*a032);
  a052=(a052-a053);
  a053=(a018*a033);
  a052=(a052-a053);
  a053=(a018*a034);
  a052=(a052+a053);
  a053=(a018*a035);
  a052=(a052+a053);
  a053=(a018*a036);
  a052=(a052-a053);
  a053=(a018*a037);
  a052=(a052-a053);
  a053=(a018*a029);
  a052=(a052+a053);
  a053=(a052*a047);
  a051=(a051+a053);
  a053=(a051*a041);
  a048=(a048-a053);
  a053=arg[6]? arg[6][3] : 0;
  a048=(a048*a053);
  a054=(a019*a048);
  a055=(a051*a015);
  a038=(a038-a055);
  a038=(a038*a053);
  a055=(a040*a038);
  a054=(a054-a055);
  a055=(a045*a043);
  a031=(a031-a055);
  a055=(a051*a043);
  a050=(a050-a055);
  a050=(a050*a053);
  a055=(a031*a050);
  a054=(a054+a055);
  a055=(a045*a047);
  a046=(a046-a055);
  a055=(a051*a047);
  a052=(a052-a055);
  a052=(a052*a053);
  a055=(a046*a052);
  a054=(a054+a055);
  a055=(a054*a038);
  a040=(a040+a055);
  a055=arg[6]? arg[6][4] : 0;
  a040=(a040*a055);
  a040=(a040*a055);
  a056=(a028*a040);
  a010=(a010+a056);
  a056=(a054*a040);
  a038=(a038+a056);
  a038=(a038*a053);
  a056=(a049*a038);
  a010=(a010-a056);
  a056=(a045*a040);
  a015=(a015+a056);
  a056=(a051*a038);
  a015=(a015-a056);
  a015=(a015*a044);
  a056=(a042*a015);
  a010=(a010-a056);
  a010=(a010*a013);
  a056=(a014*a015);
  a056=(a010+a056);
  a057=(a030*a038);
  a056=(a056+a057);
  a040=(a018*a040);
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
  a027=(a027+a039);
  a039=(a054*a048);
  a019=(a019-a039);
  a019=(a019*a055);
  a019=(a019*a058);
  a039=(a054*a050);
  a031=(a031-a039);
  a031=(a031*a055);
  a031=(a031*a059);
  a019=(a019+a031);
  a019=(a019*a055);
  a031=(a028*a019);
  a027=(a027-a031);
  a048=(a048*a058);
  a050=(a050*a059);
  a048=(a048+a050);
  a050=(a054*a019);
  a048=(a048-a050);
  a048=(a048*a053);
  a050=(a049*a048);
  a027=(a027-a050);
  a041=(a041*a058);
  a043=(a043*a059);
  a041=(a041+a043);
  a043=(a045*a019);
  a041=(a041-a043);
  a043=(a051*a048);
  a041=(a041-a043);
  a041=(a041*a044);
  a043=(a042*a041);
  a027=(a027-a043);
  a027=(a027*a013);
  a043=(a014*a041);
  a043=(a027+a043);
  a059=(a030*a048);
  a043=(a043+a059);
  a019=(a018*a019);
  a043=(a043+a019);
  a059=9.9999999999999998e-13;
  a058=casadi_fmax(a056,a059);
  a050=(a043/a058);
  a031=(a020*a041);
  a031=(a027+a031);
  a039=(a032*a048);
  a031=(a031+a039);
  a031=(a031-a019);
  a039=(a020*a015);
  a039=(a010+a039);
  a007=(a032*a038);
  a039=(a039+a007);
  a039=(a039+a040);
  a007=casadi_fmax(a039,a059);
  a060=(a031/a007);
  a062=casadi_fmin(a050,a060);
  a064=(a021*a041);
  a064=(a027+a064);
  a065=(a033*a048);
  a064=(a064+a065);
  a064=(a064-a019);
  a065=(a021*a015);
  a065=(a010+a065);
  a066=(a033*a038);
  a065=(a065+a066);
  a065=(a065+a040);
  a066=casadi_fmax(a065,a059);
  a067=(a064/a066);
  a062=casadi_fmin(a062,a067);
  a068=(a022*a041);
  a068=(a027+a068);
  a069=(a034*a048);
  a068=(a068+a069);
  a068=(a068+a019);
  a069=(a022*a015);
  a069=(a010+a069);
  a070=(a034*a038);
  a069=(a069+a070);
  a069=(a069-a040);
  a070=casadi_fmax(a069,a059);
  a071=(a068/a070);
  a062=casadi_fmin(a062,a071);
  a072=(a023*a041);
  a072=(a027+a072);
  a073=(a035*a048);
  a072=(a072+a073);
  a072=(a072+a019);
  a073=(a023*a015);
  a073=(a010+a073);
  a074=(a035*a038);
  a073=(a073+a074);
  a073=(a073-a040);
  a074=casadi_fmax(a073,a059);
  a075=(a072/a074);
  a062=casadi_fmin(a062,a075);
  a076=(a024*a041);
  a076=(a027+a076);
  a077=(a036*a048);
  a076=(a076+a077);
  a076=(a076-a019);
  a077=(a024*a015);
  a077=(a010+a077);
  a078=(a036*a038);
  a077=(a077+a078);
  a077=(a077+a040);
  a078=casadi_fmax(a077,a059);
  a079=(a076/a078);
  a062=casadi_fmin(a062,a079);
  a080=(a025*a041);
  a080=(a027+a080);
  a081=(a037*a048);
  a080=(a080+a081);
  a080=(a080-a019);
  a081=(a025*a015);
  a081=(a010+a081);
  a082=(a037*a038);
  a081=(a081+a082);
  a081=(a081+a040);
  a082=casadi_fmax(a081,a059);
  a083=(a080/a082);
  a062=casadi_fmin(a062,a083);
  a041=(a026*a041);
  a027=(a027+a041);
  a048=(a029*a048);
  a027=(a027+a048);
  a027=(a027+a019);
  a015=(a026*a015);
  a010=(a010+a015);
  a038=(a029*a038);
  a010=(a010+a038);
  a010=(a010-a040);
  a040=casadi_fmax(a010,a059);
  a038=(a027/a040);
  a062=casadi_fmin(a062,a038);
  a050=(a050-a062);
  a015=arg[6]? arg[6][5] : 0;
  a058=(a058*a015);
  a050=(a050*a058);
  a050=casadi_fmax(a003,a050);
  a060=(a060-a062);
  a007=(a007*a015);
  a060=(a060*a007);
  a050=casadi_fmax(a050,a060);
  a067=(a067-a062);
  a066=(a066*a015);
  a067=(a067*a066);
  a050=casadi_fmax(a050,a067);
  a071=(a071-a062);
  a070=(a070*a015);
  a071=(a071*a070);
  a050=casadi_fmax(a050,a071);
  a075=(a075-a062);
  a074=(a074*a015);
  a075=(a075*a074);
  a050=casadi_fmax(a050,a075);
  a079=(a079-a062);
  a078=(a078*a015);
  a079=(a079*a078);
  a050=casadi_fmax(a050,a079);
  a083=(a083-a062);
  a082=(a082*a015);
  a083=(a083*a082);
  a050=casadi_fmax(a050,a083);
  a038=(a038-a062);
  a040=(a040*a015);
  a038=(a038*a040);
  a050=casadi_fmax(a050,a038);
  a050=(1./a050);
  a050=casadi_fabs(a050);
  a043=(a050*a043);
  a057=(a057+a043);
  a043=-1.0000000000000000e+30;
  a038=casadi_fabs(a056);
  a038=(a059<a038);
  a040=(a001<a056);
  a015=(!a040);
  a062=arg[6]? arg[6][6] : 0;
  a083=(a011*a062);
  a083=(a038?a083:0);
  a015=(a015?a083:0);
  a015=(a038?a015:0);
  a082=(!a038);
  a079=(a082?a043:0);
  a015=(a015+a079);
  a062=(a057*a062);
  a062=(a038?a062:0);
  a015=(a015-a062);
  a015=casadi_fmax(a043,a015);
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
  a067=(a070?a043:0);
  a075=(a075+a067);
  a067=(a002*a039);
  a031=(a050*a031);
  a067=(a067+a031);
  a074=(a067*a074);
  a074=(a079?a074:0);
  a075=(a075-a074);
  a015=casadi_fmax(a015,a075);
  a075=casadi_fabs(a065);
  a075=(a059<a075);
  a031=(a001<a065);
  a066=(!a031);
  a060=arg[6]? arg[6][8] : 0;
  a007=(a011*a060);
  a007=(a075?a007:0);
  a066=(a066?a007:0);
  a066=(a075?a066:0);
  a058=(!a075);
  a019=(a058?a043:0);
  a066=(a066+a019);
  a019=(a002*a065);
  a064=(a050*a064);
  a019=(a019+a064);
  a060=(a019*a060);
  a060=(a075?a060:0);
  a066=(a066-a060);
  a015=casadi_fmax(a015,a066);
  a066=casadi_fabs(a069);
  a066=(a059<a066);
  a064=(a001<a069);
  a048=(!a064);
  a041=arg[6]? arg[6][9] : 0;
  a084=(a011*a041);
  a084=(a066?a084:0);
  a048=(a048?a084:0);
  a048=(a066?a048:0);
  a085=(!a066);
  a086=(a085?a043:0);
  a048=(a048+a086);
  a086=(a002*a069);
  a068=(a050*a068);
  a086=(a086+a068);
  a041=(a086*a041);
  a041=(a066?a041:0);
  a048=(a048-a041);
  a015=casadi_fmax(a015,a048);
  a048=casadi_fabs(a073);
  a048=(a059<a048);
  a068=(a001<a073);
  a087=(!a068);
  a088=arg[6]? arg[6][10] : 0;
  a089=(a011*a088);
  a089=(a048?a089:0);
  a087=(a087?a089:0);
  a087=(a048?a087:0);
  a090=(!a048);
  a091=(a090?a043:0);
  a087=(a087+a091);
  a091=(a002*a073);
  a072=(a050*a072);
  a091=(a091+a072);
  a088=(a091*a088);
  a088=(a048?a088:0);
  a087=(a087-a088);
  a015=casadi_fmax(a015,a087);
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
  a096=(a095?a043:0);
  a092=(a092+a096);
  a096=(a002*a077);
  a076=(a050*a076);
  a096=(a096+a076);
  a093=(a096*a093);
  a093=(a087?a093:0);
  a092=(a092-a093);
  a015=casadi_fmax(a015,a092);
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
  a101=(a100?a043:0);
  a097=(a097+a101);
  a101=(a002*a081);
  a080=(a050*a080);
  a101=(a101+a080);
  a098=(a101*a098);
  a098=(a092?a098:0);
  a097=(a097-a098);
  a015=casadi_fmax(a015,a097);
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
  a106=(a105?a043:0);
  a102=(a102+a106);
  a106=(a002*a010);
  a050=(a050*a027);
  a106=(a106+a050);
  a103=(a106*a103);
  a103=(a097?a103:0);
  a102=(a102-a103);
  a015=casadi_fmax(a015,a102);
  a015=casadi_fmax(a001,a015);
  a102=1.0000000000000000e+30;
  a040=(a040?a083:0);
  a038=(a038?a040:0);
  a082=(a082?a102:0);
  a038=(a038+a082);
  a038=(a038-a062);
  a038=casadi_fmin(a102,a038);
  a078=(a078?a071:0);
  a079=(a079?a078:0);
  a070=(a070?a102:0);
  a079=(a079+a070);
  a079=(a079-a074);
  a038=casadi_fmin(a038,a079);
  a031=(a031?a007:0);
  a075=(a075?a031:0);
  a058=(a058?a102:0);
  a075=(a075+a058);
  a075=(a075-a060);
  a038=casadi_fmin(a038,a075);
  a064=(a064?a084:0);
  a066=(a066?a064:0);
  a085=(a085?a102:0);
  a066=(a066+a085);
  a066=(a066-a041);
  a038=casadi_fmin(a038,a066);
  a068=(a068?a089:0);
  a048=(a048?a068:0);
  a090=(a090?a102:0);
  a048=(a048+a090);
  a048=(a048-a088);
  a038=casadi_fmin(a038,a048);
  a072=(a072?a094:0);
  a087=(a087?a072:0);
  a095=(a095?a102:0);
  a087=(a087+a095);
  a087=(a087-a093);
  a038=casadi_fmin(a038,a087);
  a076=(a076?a099:0);
  a092=(a092?a076:0);
  a100=(a100?a102:0);
  a092=(a092+a100);
  a092=(a092-a098);
  a038=casadi_fmin(a038,a092);
  a080=(a080?a104:0);
  a097=(a097?a080:0);
  a105=(a105?a102:0);
  a097=(a097+a105);
  a097=(a097-a103);
  a038=casadi_fmin(a038,a097);
  a015=casadi_fmin(a015,a038);
  a056=(a015*a056);
  a057=(a057+a056);
  a056=arg[4]? arg[4][10] : 0;
  a038=arg[4]? arg[4][9] : 0;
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
  a038=(a038*a097);
  a097=arg[4]? arg[4][12] : 0;
  a006=(-a097);
  a038=casadi_fmax(a038,a006);
  a038=casadi_fmin(a038,a097);
  a097=arg[0]? arg[0][12] : 0;
  a038=(a038-a097);
  a056=(a056*a038);
  a038=arg[4]? arg[4][13] : 0;
  a097=(-a038);
  a056=casadi_fmax(a056,a097);
  a056=casadi_fmin(a056,a038);
  a038=(a054*a052);
  a046=(a046-a038);
  a046=(a046*a055);
  a046=(a046*a055);
  a045=(a045*a046);
  a047=(a047-a045);
  a054=(a054*a046);
  a052=(a052-a054);
  a052=(a052*a053);
  a051=(a051*a052);
  a047=(a047-a051);
  a047=(a047*a044);
  a014=(a014*a047);
  a028=(a028*a046);
  a049=(a049*a052);
  a028=(a028+a049);
  a042=(a042*a047);
  a028=(a028+a042);
  a028=(a028*a013);
  a014=(a014-a028);
  a030=(a030*a052);
  a014=(a014+a030);
  a018=(a018*a046);
  a014=(a014+a018);
  a046=casadi_fabs(a014);
  a046=(a059<a046);
  a030=(a001<a014);
  a013=(!a030);
  a042=arg[6]? arg[6][14] : 0;
  a049=(a011*a042);
  a049=(a046?a049:0);
  a013=(a013?a049:0);
  a013=(a046?a013:0);
  a044=(!a046);
  a051=(a044?a043:0);
  a013=(a013+a051);
  a042=(a057*a042);
  a042=(a046?a042:0);
  a013=(a013-a042);
  a013=casadi_fmax(a043,a013);
  a020=(a020*a047);
  a020=(a020-a028);
  a032=(a032*a052);
  a020=(a020+a032);
  a020=(a020-a018);
  a032=casadi_fabs(a020);
  a032=(a059<a032);
  a051=(a001<a020);
  a053=(!a051);
  a054=arg[6]? arg[6][15] : 0;
  a045=(a011*a054);
  a045=(a032?a045:0);
  a053=(a053?a045:0);
  a053=(a032?a053:0);
  a055=(!a032);
  a038=(a055?a043:0);
  a053=(a053+a038);
  a039=(a015*a039);
  a067=(a067+a039);
  a054=(a067*a054);
  a054=(a032?a054:0);
  a053=(a053-a054);
  a013=casadi_fmax(a013,a053);
  a021=(a021*a047);
  a021=(a021-a028);
  a033=(a033*a052);
  a021=(a021+a033);
  a021=(a021-a018);
  a033=casadi_fabs(a021);
  a033=(a059<a033);
  a053=(a001<a021);
  a039=(!a053);
  a038=arg[6]? arg[6][16] : 0;
  a097=(a011*a038);
  a097=(a033?a097:0);
  a039=(a039?a097:0);
  a039=(a033?a039:0);
  a006=(!a033);
  a009=(a006?a043:0);
  a039=(a039+a009);
  a065=(a015*a065);
  a019=(a019+a065);
  a038=(a019*a038);
  a038=(a033?a038:0);
  a039=(a039-a038);
  a013=casadi_fmax(a013,a039);
  a022=(a022*a047);
  a022=(a022-a028);
  a034=(a034*a052);
  a022=(a022+a034);
  a022=(a022+a018);
  a034=casadi_fabs(a022);
  a034=(a059<a034);
  a039=(a001<a022);
  a065=(!a039);
  a009=arg[6]? arg[6][17] : 0;
  a061=(a011*a009);
  a061=(a034?a061:0);
  a065=(a065?a061:0);
  a065=(a034?a065:0);
  a063=(!a034);
  a008=(a063?a043:0);
  a065=(a065+a008);
  a069=(a015*a069);
  a086=(a086+a069);
  a009=(a086*a009);
  a009=(a034?a009:0);
  a065=(a065-a009);
  a013=casadi_fmax(a013,a065);
  a023=(a023*a047);
  a023=(a023-a028);
  a035=(a035*a052);
  a023=(a023+a035);
  a023=(a023+a018);
  a035=casadi_fabs(a023);
  a035=(a059<a035);
  a065=(a001<a023);
  a069=(!a065);
  a008=arg[6]? arg[6][18] : 0;
  a103=(a011*a008);
  a103=(a035?a103:0);
  a069=(a069?a103:0);
  a069=(a035?a069:0);
  a105=(!a035);
  a080=(a105?a043:0);
  a069=(a069+a080);
  a073=(a015*a073);
  a091=(a091+a073);
  a008=(a091*a008);
  a008=(a035?a008:0);
  a069=(a069-a008);
  a013=casadi_fmax(a013,a069);
  a024=(a024*a047);
  a024=(a024-a028);
  a036=(a036*a052);
  a024=(a024+a036);
  a024=(a024-a018);
  a036=casadi_fabs(a024);
  a036=(a059<a036);
  a069=(a001<a024);
  a073=(!a069);
  a080=arg[6]? arg[6][19] : 0;
  a104=(a011*a080);
  a104=(a036?a104:0);
  a073=(a073?a104:0);
  a073=(a036?a073:0);
  a092=(!a036);
  a098=(a092?a043:0);
  a073=(a073+a098);
  a077=(a015*a077);
  a096=(a096+a077);
  a080=(a096*a080);
  a080=(a036?a080:0);
  a073=(a073-a080);
  a013=casadi_fmax(a013,a073);
  a025=(a025*a047);
  a025=(a025-a028);
  a037=(a037*a052);
  a025=(a025+a037);
  a025=(a025-a018);
  a037=casadi_fabs(a025);
  a037=(a059<a037);
  a073=(a001<a025);
  a077=(!a073);
  a098=arg[6]? arg[6][20] : 0;
  a100=(a011*a098);
  a100=(a037?a100:0);
  a077=(a077?a100:0);
  a077=(a037?a077:0);
  a076=(!a037);
  a099=(a076?a043:0);
  a077=(a077+a099);
  a081=(a015*a081);
  a101=(a101+a081);
  a098=(a101*a098);
  a098=(a037?a098:0);
  a077=(a077-a098);
  a013=casadi_fmax(a013,a077);
  a026=(a026*a047);
  a026=(a026-a028);
  a029=(a029*a052);
  a026=(a026+a029);
  a026=(a026+a018);
  a018=casadi_fabs(a026);
  a059=(a059<a018);
  a018=(a001<a026);
  a029=(!a018);
  a052=arg[6]? arg[6][21] : 0;
  a028=(a011*a052);
  a028=(a059?a028:0);
  a029=(a029?a028:0);
  a029=(a059?a029:0);
  a047=(!a059);
  a043=(a047?a043:0);
  a029=(a029+a043);
  a015=(a015*a010);
  a106=(a106+a015);
  a052=(a106*a052);
  a052=(a059?a052:0);
  a029=(a029-a052);
  a013=casadi_fmax(a013,a029);
  a013=casadi_fmin(a013,a001);
  a056=casadi_fmax(a056,a013);
  a030=(a030?a049:0);
  a046=(a046?a030:0);
  a044=(a044?a102:0);
  a046=(a046+a044);
  a046=(a046-a042);
  a046=casadi_fmin(a102,a046);
  a051=(a051?a045:0);
  a032=(a032?a051:0);
  a055=(a055?a102:0);
  a032=(a032+a055);
  a032=(a032-a054);
  a046=casadi_fmin(a046,a032);
  a053=(a053?a097:0);
  a033=(a033?a053:0);
  a006=(a006?a102:0);
  a033=(a033+a006);
  a033=(a033-a038);
  a046=casadi_fmin(a046,a033);
  a039=(a039?a061:0);
  a034=(a034?a039:0);
  a063=(a063?a102:0);
  a034=(a034+a063);
  a034=(a034-a009);
  a046=casadi_fmin(a046,a034);
  a065=(a065?a103:0);
  a035=(a035?a065:0);
  a105=(a105?a102:0);
  a035=(a035+a105);
  a035=(a035-a008);
  a046=casadi_fmin(a046,a035);
  a069=(a069?a104:0);
  a036=(a036?a069:0);
  a092=(a092?a102:0);
  a036=(a036+a092);
  a036=(a036-a080);
  a046=casadi_fmin(a046,a036);
  a073=(a073?a100:0);
  a037=(a037?a073:0);
  a076=(a076?a102:0);
  a037=(a037+a076);
  a037=(a037-a098);
  a046=casadi_fmin(a046,a037);
  a018=(a018?a028:0);
  a059=(a059?a018:0);
  a047=(a047?a102:0);
  a059=(a059+a047);
  a059=(a059-a052);
  a046=casadi_fmin(a046,a059);
  a046=casadi_fmax(a046,a001);
  a056=casadi_fmin(a056,a046);
  a014=(a056*a014);
  a057=(a057+a014);
  a057=casadi_fmax(a057,a001);
  a057=casadi_fmin(a057,a011);
  a057=casadi_fmax(a057,a001);
  a014=sqrt(a057);
  a046=arg[6]? arg[6][22] : 0;
  a059=(a014*a046);
  a052=arg[6]? arg[6][23] : 0;
  a059=(a059*a052);
  a047=arg[3]? arg[3][39] : 0;
  a102=arg[3]? arg[3][37] : 0;
  a018=arg[3]? arg[3][41] : 0;
  a018=(a102*a018);
  a028=arg[6]? arg[6][24] : 0;
  a018=(a018*a028);
  a047=(a047+a018);
  a016=(a102*a016);
  a014=(a016*a014);
  a014=(a014*a046);
  a014=(a014*a028);
  a014=(a047+a014);
  a018=arg[3]? arg[3][42] : 0;
  a018=(a018*a102);
  a018=(a018*a028);
  a102=arg[3]? arg[3][43] : 0;
  a102=casadi_sq(a102);
  a057=(a057*a017);
  a057=(a102+a057);
  a057=sqrt(a057);
  a057=(a018/a057);
  a014=(a014+a057);
  a059=(a059*a014);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][0]=a059;
  a020=(a056*a020);
  a067=(a067+a020);
  a067=casadi_fmax(a067,a001);
  a067=casadi_fmin(a067,a011);
  a067=casadi_fmax(a067,a001);
  a020=sqrt(a067);
  a059=(a020*a046);
  a059=(a059*a052);
  a020=(a016*a020);
  a020=(a020*a046);
  a020=(a020*a028);
  a020=(a047+a020);
  a067=(a067*a017);
  a067=(a102+a067);
  a067=sqrt(a067);
  a067=(a018/a067);
  a020=(a020+a067);
  a059=(a059*a020);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][1]=a059;
  a021=(a056*a021);
  a019=(a019+a021);
  a019=casadi_fmax(a019,a001);
  a019=casadi_fmin(a019,a011);
  a019=casadi_fmax(a019,a001);
  a021=sqrt(a019);
  a059=(a021*a046);
  a059=(a059*a052);
  a021=(a016*a021);
  a021=(a021*a046);
  a021=(a021*a028);
  a021=(a047+a021);
  a019=(a019*a017);
  a019=(a102+a019);
  a019=sqrt(a019);
  a019=(a018/a019);
  a021=(a021+a019);
  a059=(a059*a021);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][2]=a059;
  a022=(a056*a022);
  a086=(a086+a022);
  a086=casadi_fmax(a086,a001);
  a086=casadi_fmin(a086,a011);
  a086=casadi_fmax(a086,a001);
  a022=sqrt(a086);
  a059=(a022*a046);
  a059=(a059*a052);
  a022=(a016*a022);
  a022=(a022*a046);
  a022=(a022*a028);
  a022=(a047+a022);
  a086=(a086*a017);
  a086=(a102+a086);
  a086=sqrt(a086);
  a086=(a018/a086);
  a022=(a022+a086);
  a059=(a059*a022);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][3]=a059;
  a023=(a056*a023);
  a091=(a091+a023);
  a091=casadi_fmax(a091,a001);
  a091=casadi_fmin(a091,a011);
  a091=casadi_fmax(a091,a001);
  a023=sqrt(a091);
  a059=(a023*a046);
  a059=(a059*a052);
  a023=(a016*a023);
  a023=(a023*a046);
  a023=(a023*a028);
  a023=(a047+a023);
  a091=(a091*a017);
  a091=(a102+a091);
  a091=sqrt(a091);
  a091=(a018/a091);
  a023=(a023+a091);
  a059=(a059*a023);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][4]=a059;
  a024=(a056*a024);
  a096=(a096+a024);
  a096=casadi_fmax(a096,a001);
  a096=casadi_fmin(a096,a011);
  a096=casadi_fmax(a096,a001);
  a024=sqrt(a096);
  a059=(a024*a046);
  a059=(a059*a052);
  a024=(a016*a024);
  a024=(a024*a046);
  a024=(a024*a028);
  a024=(a047+a024);
  a096=(a096*a017);
  a096=(a102+a096);
  a096=sqrt(a096);
  a096=(a018/a096);
  a024=(a024+a096);
  a059=(a059*a024);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][5]=a059;
  a025=(a056*a025);
  a101=(a101+a025);
  a101=casadi_fmax(a101,a001);
  a101=casadi_fmin(a101,a011);
  a101=casadi_fmax(a101,a001);
  a025=sqrt(a101);
  a059=(a025*a046);
  a059=(a059*a052);
  a025=(a016*a025);
  a025=(a025*a046);
  a025=(a025*a028);
  a025=(a047+a025);
  a101=(a101*a017);
  a101=(a102+a101);
  a101=sqrt(a101);
  a101=(a018/a101);
  a025=(a025+a101);
  a059=(a059*a025);
  a059=casadi_fmax(a059,a001);
  a059=casadi_fmin(a059,a003);
  if (res[0]!=0) res[0][6]=a059;
  a056=(a056*a026);
  a106=(a106+a056);
  a106=casadi_fmax(a106,a001);
  a106=casadi_fmin(a106,a011);
  a106=casadi_fmax(a106,a001);
  a011=sqrt(a106);
  a056=(a011*a046);
  a056=(a056*a052);
  a016=(a016*a011);
  a016=(a016*a046);
  a016=(a016*a028);
  a047=(a047+a016);
  a106=(a106*a017);
  a102=(a102+a106);
  a102=sqrt(a102);
  a018=(a018/a102);
  a047=(a047+a018);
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

int octo_coax_x8_full_paper_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int octo_coax_x8_full_paper_kernel_controller_checkout(void) {
  return 0;
}

void octo_coax_x8_full_paper_kernel_controller_release(int mem) {
}

void octo_coax_x8_full_paper_kernel_controller_incref(void) {
}

void octo_coax_x8_full_paper_kernel_controller_decref(void) {
}

casadi_int octo_coax_x8_full_paper_kernel_controller_n_in(void) { return 7;}

casadi_int octo_coax_x8_full_paper_kernel_controller_n_out(void) { return 2;}

casadi_real octo_coax_x8_full_paper_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_controller_name_in(casadi_int i) {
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

const char* octo_coax_x8_full_paper_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* octo_coax_x8_full_paper_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_full_paper_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_full_paper_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_full_paper_kernel_controller_reciprocals:(i0[47],i1[16])->(o0[25]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39;
  a00=64.;
  a01=arg[0]? arg[0][15] : 0;
  a02=arg[0]? arg[0][32] : 0;
  a01=(a01-a02);
  a03=arg[0]? arg[0][16] : 0;
  a03=(a03-a02);
  a04=(a01+a03);
  a05=arg[0]? arg[0][17] : 0;
  a05=(a05-a02);
  a04=(a04+a05);
  a06=arg[0]? arg[0][18] : 0;
  a06=(a06-a02);
  a04=(a04+a06);
  a07=arg[0]? arg[0][19] : 0;
  a07=(a07-a02);
  a04=(a04+a07);
  a08=arg[0]? arg[0][20] : 0;
  a08=(a08-a02);
  a04=(a04+a08);
  a09=arg[0]? arg[0][21] : 0;
  a09=(a09-a02);
  a04=(a04+a09);
  a10=arg[0]? arg[0][22] : 0;
  a10=(a10-a02);
  a04=(a04+a10);
  a02=casadi_sq(a04);
  a00=(a00+a02);
  a02=arg[0]? arg[0][31] : 0;
  a11=arg[0]? arg[0][7] : 0;
  a11=(a02-a11);
  a12=arg[0]? arg[0][8] : 0;
  a12=(a02-a12);
  a13=(a11+a12);
  a14=arg[0]? arg[0][9] : 0;
  a14=(a02-a14);
  a13=(a13+a14);
  a15=arg[0]? arg[0][10] : 0;
  a15=(a02-a15);
  a13=(a13+a15);
  a16=arg[0]? arg[0][11] : 0;
  a16=(a02-a16);
  a13=(a13+a16);
  a17=arg[0]? arg[0][12] : 0;
  a17=(a02-a17);
  a13=(a13+a17);
  a18=arg[0]? arg[0][13] : 0;
  a18=(a02-a18);
  a13=(a13+a18);
  a19=arg[0]? arg[0][14] : 0;
  a02=(a02-a19);
  a13=(a13+a02);
  a19=casadi_sq(a13);
  a00=(a00+a19);
  a00=sqrt(a00);
  a19=(1./a00);
  if (res[0]!=0) res[0][0]=a19;
  a19=arg[0]? arg[0][34] : 0;
  a20=(1./a19);
  if (res[0]!=0) res[0][1]=a20;
  a20=8.;
  a20=(a20/a00);
  a21=(a04*a20);
  a22=casadi_sq(a01);
  a23=casadi_sq(a03);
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
  a23=casadi_sq(a10);
  a22=(a22+a23);
  a23=(a04/a00);
  a24=(a22*a23);
  a21=(a21+a24);
  a24=(a11*a01);
  a25=(a12*a03);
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
  a25=(a02*a10);
  a24=(a24+a25);
  a25=(a13/a00);
  a26=(a24*a25);
  a21=(a21+a26);
  a26=(a21*a20);
  a04=(a04-a26);
  a26=casadi_sq(a04);
  a27=(a21*a23);
  a22=(a22-a27);
  a27=casadi_sq(a22);
  a26=(a26+a27);
  a27=(a21*a25);
  a24=(a24-a27);
  a27=casadi_sq(a24);
  a26=(a26+a27);
  a27=arg[0]? arg[0][35] : 0;
  a27=(a27/a19);
  a28=(a27*a01);
  a29=(a27*a03);
  a28=(a28-a29);
  a29=(a27*a05);
  a28=(a28-a29);
  a29=(a27*a06);
  a28=(a28+a29);
  a29=(a27*a07);
  a28=(a28+a29);
  a29=(a27*a08);
  a28=(a28-a29);
  a29=(a27*a09);
  a28=(a28-a29);
  a29=(a27*a10);
  a28=(a28+a29);
  a29=casadi_sq(a28);
  a26=(a26+a29);
  a26=sqrt(a26);
  a29=(1./a26);
  if (res[0]!=0) res[0][2]=a29;
  a29=(a13*a20);
  a30=(a01*a11);
  a31=(a03*a12);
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
  a31=(a10*a02);
  a30=(a30+a31);
  a31=(a30*a23);
  a29=(a29+a31);
  a31=casadi_sq(a11);
  a32=casadi_sq(a12);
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
  a32=casadi_sq(a02);
  a31=(a31+a32);
  a32=(a31*a25);
  a29=(a29+a32);
  a32=(a29*a20);
  a13=(a13-a32);
  a04=(a04/a26);
  a32=(a13*a04);
  a33=(a29*a23);
  a30=(a30-a33);
  a22=(a22/a26);
  a33=(a30*a22);
  a32=(a32+a33);
  a33=(a29*a25);
  a31=(a31-a33);
  a24=(a24/a26);
  a33=(a31*a24);
  a32=(a32+a33);
  a33=(a27*a11);
  a34=(a27*a12);
  a33=(a33-a34);
  a34=(a27*a14);
  a33=(a33-a34);
  a34=(a27*a15);
  a33=(a33+a34);
  a34=(a27*a16);
  a33=(a33+a34);
  a34=(a27*a17);
  a33=(a33-a34);
  a34=(a27*a18);
  a33=(a33-a34);
  a34=(a27*a02);
  a33=(a33+a34);
  a28=(a28/a26);
  a34=(a33*a28);
  a32=(a32+a34);
  a34=(a32*a04);
  a13=(a13-a34);
  a34=casadi_sq(a13);
  a35=(a32*a22);
  a30=(a30-a35);
  a35=casadi_sq(a30);
  a34=(a34+a35);
  a35=(a32*a24);
  a31=(a31-a35);
  a35=casadi_sq(a31);
  a34=(a34+a35);
  a35=(a32*a28);
  a33=(a33-a35);
  a35=casadi_sq(a33);
  a34=(a34+a35);
  a34=sqrt(a34);
  a35=(1./a34);
  if (res[0]!=0) res[0][3]=a35;
  a35=(a01*a27);
  a36=(a03*a27);
  a35=(a35-a36);
  a36=(a05*a27);
  a35=(a35-a36);
  a36=(a06*a27);
  a35=(a35+a36);
  a36=(a07*a27);
  a35=(a35+a36);
  a36=(a08*a27);
  a35=(a35-a36);
  a36=(a09*a27);
  a35=(a35-a36);
  a36=(a10*a27);
  a35=(a35+a36);
  a36=(a35*a23);
  a37=(a11*a27);
  a38=(a12*a27);
  a37=(a37-a38);
  a38=(a14*a27);
  a37=(a37-a38);
  a38=(a15*a27);
  a37=(a37+a38);
  a38=(a16*a27);
  a37=(a37+a38);
  a38=(a17*a27);
  a37=(a37-a38);
  a38=(a18*a27);
  a37=(a37-a38);
  a38=(a02*a27);
  a37=(a37+a38);
  a38=(a37*a25);
  a36=(a36+a38);
  a38=(a36*a20);
  a23=(a36*a23);
  a35=(a35-a23);
  a23=(a35*a22);
  a39=(a38*a04);
  a23=(a23-a39);
  a25=(a36*a25);
  a37=(a37-a25);
  a25=(a37*a24);
  a23=(a23+a25);
  a25=3.;
  a39=casadi_sq(a27);
  a25=(a25*a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a25=(a25+a39);
  a39=(a25*a28);
  a23=(a23+a39);
  a39=(a23*a04);
  a38=(a38+a39);
  a22=(a23*a22);
  a35=(a35-a22);
  a30=(a30/a34);
  a22=(a35*a30);
  a13=(a13/a34);
  a39=(a38*a13);
  a22=(a22-a39);
  a24=(a23*a24);
  a37=(a37-a24);
  a31=(a31/a34);
  a24=(a37*a31);
  a22=(a22+a24);
  a24=(a23*a28);
  a25=(a25-a24);
  a33=(a33/a34);
  a24=(a25*a33);
  a22=(a22+a24);
  a24=(a22*a13);
  a38=(a38+a24);
  a24=casadi_sq(a38);
  a30=(a22*a30);
  a35=(a35-a30);
  a35=casadi_sq(a35);
  a24=(a24+a35);
  a31=(a22*a31);
  a37=(a37-a31);
  a37=casadi_sq(a37);
  a24=(a24+a37);
  a37=(a22*a33);
  a25=(a25-a37);
  a37=casadi_sq(a25);
  a24=(a24+a37);
  a24=sqrt(a24);
  a37=(1./a24);
  if (res[0]!=0) res[0][4]=a37;
  a37=arg[1]? arg[1][14] : 0;
  a37=(1./a37);
  if (res[0]!=0) res[0][5]=a37;
  a38=(a38/a24);
  a38=(a38/a24);
  a37=(a36*a38);
  a20=(a20+a37);
  a37=(a22*a38);
  a13=(a13+a37);
  a13=(a13/a34);
  a37=(a29*a13);
  a20=(a20-a37);
  a37=(a23*a38);
  a04=(a04+a37);
  a37=(a32*a13);
  a04=(a04-a37);
  a04=(a04/a26);
  a37=(a21*a04);
  a20=(a20-a37);
  a20=(a20/a00);
  a37=(a01*a04);
  a37=(a20+a37);
  a31=(a11*a13);
  a37=(a37+a31);
  a38=(a27*a38);
  a37=(a37-a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][6]=a37;
  a37=(a03*a04);
  a37=(a20+a37);
  a31=(a12*a13);
  a37=(a37+a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][7]=a37;
  a37=(a05*a04);
  a37=(a20+a37);
  a31=(a14*a13);
  a37=(a37+a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][8]=a37;
  a37=(a06*a04);
  a37=(a20+a37);
  a31=(a15*a13);
  a37=(a37+a31);
  a37=(a37-a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][9]=a37;
  a37=(a07*a04);
  a37=(a20+a37);
  a31=(a16*a13);
  a37=(a37+a31);
  a37=(a37-a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][10]=a37;
  a37=(a08*a04);
  a37=(a20+a37);
  a31=(a17*a13);
  a37=(a37+a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][11]=a37;
  a37=(a09*a04);
  a37=(a20+a37);
  a31=(a18*a13);
  a37=(a37+a31);
  a37=(a37+a38);
  a37=(1./a37);
  if (res[0]!=0) res[0][12]=a37;
  a04=(a10*a04);
  a20=(a20+a04);
  a13=(a02*a13);
  a20=(a20+a13);
  a20=(a20-a38);
  a20=(1./a20);
  if (res[0]!=0) res[0][13]=a20;
  a25=(a25/a24);
  a25=(a25/a24);
  a23=(a23*a25);
  a28=(a28-a23);
  a22=(a22*a25);
  a33=(a33-a22);
  a33=(a33/a34);
  a32=(a32*a33);
  a28=(a28-a32);
  a28=(a28/a26);
  a01=(a01*a28);
  a36=(a36*a25);
  a29=(a29*a33);
  a36=(a36+a29);
  a21=(a21*a28);
  a36=(a36+a21);
  a36=(a36/a00);
  a01=(a01-a36);
  a11=(a11*a33);
  a01=(a01+a11);
  a27=(a27*a25);
  a01=(a01+a27);
  a01=(1./a01);
  if (res[0]!=0) res[0][14]=a01;
  a03=(a03*a28);
  a03=(a03-a36);
  a12=(a12*a33);
  a03=(a03+a12);
  a03=(a03-a27);
  a03=(1./a03);
  if (res[0]!=0) res[0][15]=a03;
  a05=(a05*a28);
  a05=(a05-a36);
  a14=(a14*a33);
  a05=(a05+a14);
  a05=(a05-a27);
  a05=(1./a05);
  if (res[0]!=0) res[0][16]=a05;
  a06=(a06*a28);
  a06=(a06-a36);
  a15=(a15*a33);
  a06=(a06+a15);
  a06=(a06+a27);
  a06=(1./a06);
  if (res[0]!=0) res[0][17]=a06;
  a07=(a07*a28);
  a07=(a07-a36);
  a16=(a16*a33);
  a07=(a07+a16);
  a07=(a07+a27);
  a07=(1./a07);
  if (res[0]!=0) res[0][18]=a07;
  a08=(a08*a28);
  a08=(a08-a36);
  a17=(a17*a33);
  a08=(a08+a17);
  a08=(a08-a27);
  a08=(1./a08);
  if (res[0]!=0) res[0][19]=a08;
  a09=(a09*a28);
  a09=(a09-a36);
  a18=(a18*a33);
  a09=(a09+a18);
  a09=(a09-a27);
  a09=(1./a09);
  if (res[0]!=0) res[0][20]=a09;
  a10=(a10*a28);
  a10=(a10-a36);
  a02=(a02*a33);
  a10=(a10+a02);
  a10=(a10+a27);
  a10=(1./a10);
  if (res[0]!=0) res[0][21]=a10;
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

int octo_coax_x8_full_paper_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void octo_coax_x8_full_paper_kernel_controller_reciprocals_release(int mem) {
}

void octo_coax_x8_full_paper_kernel_controller_reciprocals_incref(void) {
}

void octo_coax_x8_full_paper_kernel_controller_reciprocals_decref(void) {
}

casadi_int octo_coax_x8_full_paper_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int octo_coax_x8_full_paper_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real octo_coax_x8_full_paper_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

int octo_coax_x8_full_paper_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_full_paper_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_full_paper_kernel_ground:(x[37])->(x_ground[37]) */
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

int octo_coax_x8_full_paper_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_ground_checkout(void) {
  return 0;
}

void octo_coax_x8_full_paper_kernel_ground_release(int mem) {
}

void octo_coax_x8_full_paper_kernel_ground_incref(void) {
}

void octo_coax_x8_full_paper_kernel_ground_decref(void) {
}

casadi_int octo_coax_x8_full_paper_kernel_ground_n_in(void) { return 1;}

casadi_int octo_coax_x8_full_paper_kernel_ground_n_out(void) { return 1;}

casadi_real octo_coax_x8_full_paper_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_full_paper_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_full_paper_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_full_paper_kernel_dynamics_setup:(i0[47])->(o0[37]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[0]? arg[0][31] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][33] : 0;
  a05=(a03*a04);
  a00=(a00+a05);
  if (res[0]!=0) res[0][0]=a00;
  a05=arg[0]? arg[0][1] : 0;
  a06=casadi_sq(a04);
  a07=arg[0]? arg[0][32] : 0;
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
  a04=arg[0]? arg[0][43] : 0;
  a04=casadi_sq(a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[0]? arg[0][3] : 0;
  a10=(a10+a08);
  a10=(a02*a10);
  a04=(a04-a10);
  if (res[0]!=0) res[0][7]=a04;
  a10=8.;
  a08=arg[0]? arg[0][36] : 0;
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
  a10=(a01-a10);
  if (res[0]!=0) res[0][14]=a10;
  a10=arg[0]? arg[0][13] : 0;
  a10=(a01-a10);
  if (res[0]!=0) res[0][15]=a10;
  a10=arg[0]? arg[0][14] : 0;
  a01=(a01-a10);
  if (res[0]!=0) res[0][16]=a01;
  a01=(a06*a05);
  a10=(a00*a09);
  a01=(a01-a10);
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
  a01=arg[0]? arg[0][19] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][22]=a01;
  a01=arg[0]? arg[0][20] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][23]=a01;
  a01=arg[0]? arg[0][21] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][24]=a01;
  a01=arg[0]? arg[0][22] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][25]=a01;
  a01=(a06*a09);
  a07=(a00*a03);
  a01=(a01-a07);
  if (res[0]!=0) res[0][26]=a01;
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
  if (res[0]!=0) res[0][27]=a01;
  a00=(a00*a06);
  a09=(a09*a04);
  a00=(a00-a09);
  if (res[0]!=0) res[0][28]=a00;
  a05=(a05*a04);
  a05=(a05-a07);
  if (res[0]!=0) res[0][29]=a05;
  a03=(a03*a04);
  a03=(a03-a12);
  if (res[0]!=0) res[0][30]=a03;
  a03=arg[0]? arg[0][46] : 0;
  a03=(a03*a02);
  if (res[0]!=0) res[0][31]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][32]=a01;
  a02=(1./a02);
  if (res[0]!=0) res[0][33]=a02;
  a08=(1./a08);
  if (res[0]!=0) res[0][34]=a08;
  a08=arg[0]? arg[0][38] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][35]=a08;
  a08=arg[0]? arg[0][45] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][36]=a08;
  return 0;
}

int octo_coax_x8_full_paper_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_full_paper_kernel_dynamics_setup_release(int mem) {
}

void octo_coax_x8_full_paper_kernel_dynamics_setup_incref(void) {
}

void octo_coax_x8_full_paper_kernel_dynamics_setup_decref(void) {
}

casadi_int octo_coax_x8_full_paper_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int octo_coax_x8_full_paper_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_full_paper_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_full_paper_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_full_paper_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_full_paper_kernel_controller_setup:(i0[47],i1[16],i2)->(o0[161]) */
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
  a04=arg[0]? arg[0][32] : 0;
  a03=(a03-a04);
  a05=arg[0]? arg[0][16] : 0;
  a05=(a05-a04);
  a06=(a03+a05);
  a07=arg[0]? arg[0][17] : 0;
  a07=(a07-a04);
  a06=(a06+a07);
  a08=arg[0]? arg[0][18] : 0;
  a08=(a08-a04);
  a06=(a06+a08);
  a09=arg[0]? arg[0][19] : 0;
  a09=(a09-a04);
  a06=(a06+a09);
  a10=arg[0]? arg[0][20] : 0;
  a10=(a10-a04);
  a06=(a06+a10);
  a11=arg[0]? arg[0][21] : 0;
  a11=(a11-a04);
  a06=(a06+a11);
  a12=arg[0]? arg[0][22] : 0;
  a12=(a12-a04);
  a06=(a06+a12);
  a04=casadi_sq(a06);
  a02=(a02+a04);
  a04=arg[0]? arg[0][31] : 0;
  a13=arg[0]? arg[0][7] : 0;
  a13=(a04-a13);
  a14=arg[0]? arg[0][8] : 0;
  a14=(a04-a14);
  a15=(a13+a14);
  a16=arg[0]? arg[0][9] : 0;
  a16=(a04-a16);
  a15=(a15+a16);
  a17=arg[0]? arg[0][10] : 0;
  a17=(a04-a17);
  a15=(a15+a17);
  a18=arg[0]? arg[0][11] : 0;
  a18=(a04-a18);
  a15=(a15+a18);
  a19=arg[0]? arg[0][12] : 0;
  a19=(a04-a19);
  a15=(a15+a19);
  a20=arg[0]? arg[0][13] : 0;
  a20=(a04-a20);
  a15=(a15+a20);
  a21=arg[0]? arg[0][14] : 0;
  a04=(a04-a21);
  a15=(a15+a04);
  a21=casadi_sq(a15);
  a02=(a02+a21);
  a02=sqrt(a02);
  a00=(a00/a02);
  a21=arg[0]? arg[0][35] : 0;
  a22=arg[0]? arg[0][34] : 0;
  a23=(a21/a22);
  a24=(a03*a23);
  a25=(a05*a23);
  a24=(a24-a25);
  a25=(a07*a23);
  a24=(a24-a25);
  a25=(a08*a23);
  a24=(a24+a25);
  a25=(a09*a23);
  a24=(a24+a25);
  a25=(a10*a23);
  a24=(a24-a25);
  a25=(a11*a23);
  a24=(a24-a25);
  a25=(a12*a23);
  a24=(a24+a25);
  a25=(a06/a02);
  a26=(a24*a25);
  a27=(a13*a23);
  a28=(a14*a23);
  a27=(a27-a28);
  a28=(a16*a23);
  a27=(a27-a28);
  a28=(a17*a23);
  a27=(a27+a28);
  a28=(a18*a23);
  a27=(a27+a28);
  a28=(a19*a23);
  a27=(a27-a28);
  a28=(a20*a23);
  a27=(a27-a28);
  a28=(a04*a23);
  a27=(a27+a28);
  a28=(a15/a02);
  a29=(a27*a28);
  a26=(a26+a29);
  a29=(a26*a00);
  a30=(a26*a25);
  a24=(a24-a30);
  a30=casadi_sq(a03);
  a31=casadi_sq(a05);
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
  a31=casadi_sq(a12);
  a30=(a30+a31);
  a31=(a06*a00);
  a32=(a30*a25);
  a31=(a31+a32);
  a32=(a13*a03);
  a33=(a14*a05);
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
  a33=(a04*a12);
  a32=(a32+a33);
  a33=(a32*a28);
  a31=(a31+a33);
  a33=(a31*a25);
  a30=(a30-a33);
  a33=(a31*a00);
  a06=(a06-a33);
  a33=casadi_sq(a06);
  a34=casadi_sq(a30);
  a33=(a33+a34);
  a34=(a31*a28);
  a32=(a32-a34);
  a34=casadi_sq(a32);
  a33=(a33+a34);
  a34=(a23*a03);
  a35=(a23*a05);
  a34=(a34-a35);
  a35=(a23*a07);
  a34=(a34-a35);
  a35=(a23*a08);
  a34=(a34+a35);
  a35=(a23*a09);
  a34=(a34+a35);
  a35=(a23*a10);
  a34=(a34-a35);
  a35=(a23*a11);
  a34=(a34-a35);
  a35=(a23*a12);
  a34=(a34+a35);
  a35=casadi_sq(a34);
  a33=(a33+a35);
  a33=sqrt(a33);
  a30=(a30/a33);
  a35=(a24*a30);
  a06=(a06/a33);
  a36=(a29*a06);
  a35=(a35-a36);
  a36=(a26*a28);
  a27=(a27-a36);
  a32=(a32/a33);
  a36=(a27*a32);
  a35=(a35+a36);
  a36=3.;
  a37=casadi_sq(a23);
  a36=(a36*a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a36=(a36+a37);
  a34=(a34/a33);
  a37=(a36*a34);
  a35=(a35+a37);
  a37=(a35*a06);
  a29=(a29+a37);
  a37=(a35*a30);
  a24=(a24-a37);
  a37=(a03*a13);
  a38=(a05*a14);
  a37=(a37+a38);
  a38=(a07*a16);
  a37=(a37+a38);
  a38=(a08*a17);
  a37=(a37+a38);
  a38=(a09*a18);
  a37=(a37+a38);
  a38=(a10*a19);
  a37=(a37+a38);
  a38=(a11*a20);
  a37=(a37+a38);
  a38=(a12*a04);
  a37=(a37+a38);
  a38=(a15*a00);
  a39=(a37*a25);
  a38=(a38+a39);
  a39=casadi_sq(a13);
  a40=casadi_sq(a14);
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
  a40=casadi_sq(a04);
  a39=(a39+a40);
  a40=(a39*a28);
  a38=(a38+a40);
  a40=(a38*a25);
  a37=(a37-a40);
  a40=(a38*a00);
  a15=(a15-a40);
  a40=(a15*a06);
  a41=(a37*a30);
  a40=(a40+a41);
  a41=(a38*a28);
  a39=(a39-a41);
  a41=(a39*a32);
  a40=(a40+a41);
  a41=(a23*a13);
  a42=(a23*a14);
  a41=(a41-a42);
  a42=(a23*a16);
  a41=(a41-a42);
  a42=(a23*a17);
  a41=(a41+a42);
  a42=(a23*a18);
  a41=(a41+a42);
  a42=(a23*a19);
  a41=(a41-a42);
  a42=(a23*a20);
  a41=(a41-a42);
  a42=(a23*a04);
  a41=(a41+a42);
  a42=(a41*a34);
  a40=(a40+a42);
  a42=(a40*a30);
  a37=(a37-a42);
  a42=(a40*a06);
  a15=(a15-a42);
  a42=casadi_sq(a15);
  a43=casadi_sq(a37);
  a42=(a42+a43);
  a43=(a40*a32);
  a39=(a39-a43);
  a43=casadi_sq(a39);
  a42=(a42+a43);
  a43=(a40*a34);
  a41=(a41-a43);
  a43=casadi_sq(a41);
  a42=(a42+a43);
  a42=sqrt(a42);
  a37=(a37/a42);
  a43=(a24*a37);
  a15=(a15/a42);
  a44=(a29*a15);
  a43=(a43-a44);
  a44=(a35*a32);
  a27=(a27-a44);
  a39=(a39/a42);
  a44=(a27*a39);
  a43=(a43+a44);
  a44=(a35*a34);
  a36=(a36-a44);
  a41=(a41/a42);
  a44=(a36*a41);
  a43=(a43+a44);
  a44=(a43*a15);
  a29=(a29+a44);
  a44=casadi_sq(a29);
  a45=(a43*a37);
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
  a15=(a15+a45);
  a15=(a15/a42);
  a45=(a38*a15);
  a00=(a00-a45);
  a45=(a35*a29);
  a06=(a06+a45);
  a45=(a40*a15);
  a06=(a06-a45);
  a06=(a06/a33);
  a45=(a31*a06);
  a00=(a00-a45);
  a00=(a00/a02);
  a45=(a03*a06);
  a45=(a00+a45);
  a46=(a13*a15);
  a45=(a45+a46);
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
  if (res[0]!=0) res[0][12]=a37;
  if (res[0]!=0) res[0][13]=a39;
  if (res[0]!=0) res[0][14]=a43;
  if (res[0]!=0) res[0][15]=a42;
  if (res[0]!=0) res[0][16]=a38;
  if (res[0]!=0) res[0][17]=a30;
  if (res[0]!=0) res[0][18]=a32;
  if (res[0]!=0) res[0][19]=a35;
  if (res[0]!=0) res[0][20]=a40;
  if (res[0]!=0) res[0][21]=a33;
  if (res[0]!=0) res[0][22]=a31;
  if (res[0]!=0) res[0][23]=a02;
  if (res[0]!=0) res[0][24]=a03;
  if (res[0]!=0) res[0][25]=a13;
  if (res[0]!=0) res[0][26]=a23;
  a32=9.9999999999999998e-13;
  a30=casadi_fmax(a45,a32);
  if (res[0]!=0) res[0][27]=a30;
  if (res[0]!=0) res[0][28]=a05;
  if (res[0]!=0) res[0][29]=a14;
  a39=(a05*a06);
  a39=(a00+a39);
  a37=(a14*a15);
  a39=(a39+a37);
  a39=(a39+a29);
  a37=casadi_fmax(a39,a32);
  if (res[0]!=0) res[0][30]=a37;
  if (res[0]!=0) res[0][31]=a07;
  if (res[0]!=0) res[0][32]=a16;
  a27=(a07*a06);
  a27=(a00+a27);
  a24=(a16*a15);
  a27=(a27+a24);
  a27=(a27+a29);
  a24=casadi_fmax(a27,a32);
  if (res[0]!=0) res[0][33]=a24;
  if (res[0]!=0) res[0][34]=a08;
  if (res[0]!=0) res[0][35]=a17;
  a28=(a08*a06);
  a28=(a00+a28);
  a25=(a17*a15);
  a28=(a28+a25);
  a28=(a28-a29);
  a25=casadi_fmax(a28,a32);
  if (res[0]!=0) res[0][36]=a25;
  if (res[0]!=0) res[0][37]=a09;
  if (res[0]!=0) res[0][38]=a18;
  a46=(a09*a06);
  a46=(a00+a46);
  a47=(a18*a15);
  a46=(a46+a47);
  a46=(a46-a29);
  a47=casadi_fmax(a46,a32);
  if (res[0]!=0) res[0][39]=a47;
  if (res[0]!=0) res[0][40]=a10;
  if (res[0]!=0) res[0][41]=a19;
  a48=(a10*a06);
  a48=(a00+a48);
  a49=(a19*a15);
  a48=(a48+a49);
  a48=(a48+a29);
  a49=casadi_fmax(a48,a32);
  if (res[0]!=0) res[0][42]=a49;
  if (res[0]!=0) res[0][43]=a11;
  if (res[0]!=0) res[0][44]=a20;
  a50=(a11*a06);
  a50=(a00+a50);
  a51=(a20*a15);
  a50=(a50+a51);
  a50=(a50+a29);
  a51=casadi_fmax(a50,a32);
  if (res[0]!=0) res[0][45]=a51;
  if (res[0]!=0) res[0][46]=a12;
  if (res[0]!=0) res[0][47]=a04;
  a06=(a12*a06);
  a00=(a00+a06);
  a15=(a04*a15);
  a00=(a00+a15);
  a00=(a00-a29);
  a29=casadi_fmax(a00,a32);
  if (res[0]!=0) res[0][48]=a29;
  a15=(a30/a01);
  if (res[0]!=0) res[0][49]=a15;
  a15=(a37/a01);
  if (res[0]!=0) res[0][50]=a15;
  a15=(a24/a01);
  if (res[0]!=0) res[0][51]=a15;
  a15=(a25/a01);
  if (res[0]!=0) res[0][52]=a15;
  a15=(a47/a01);
  if (res[0]!=0) res[0][53]=a15;
  a15=(a49/a01);
  if (res[0]!=0) res[0][54]=a15;
  a15=(a51/a01);
  if (res[0]!=0) res[0][55]=a15;
  a15=(a29/a01);
  if (res[0]!=0) res[0][56]=a15;
  a15=casadi_fabs(a45);
  a15=(a32<a15);
  if (res[0]!=0) res[0][57]=a15;
  a06=0.;
  a52=(a06<a45);
  a53=(!a52);
  a54=(a01/a45);
  a54=(a15?a54:0);
  a53=(a53?a54:0);
  a53=(a15?a53:0);
  a55=(!a15);
  a56=-1.0000000000000000e+30;
  a57=(a55?a56:0);
  a53=(a53+a57);
  if (res[0]!=0) res[0][58]=a53;
  if (res[0]!=0) res[0][59]=a39;
  a53=casadi_fabs(a39);
  a53=(a32<a53);
  if (res[0]!=0) res[0][60]=a53;
  a57=(a06<a39);
  a58=(!a57);
  a59=(a01/a39);
  a59=(a53?a59:0);
  a58=(a58?a59:0);
  a58=(a53?a58:0);
  a60=(!a53);
  a61=(a60?a56:0);
  a58=(a58+a61);
  if (res[0]!=0) res[0][61]=a58;
  if (res[0]!=0) res[0][62]=a27;
  a58=casadi_fabs(a27);
  a58=(a32<a58);
  if (res[0]!=0) res[0][63]=a58;
  a61=(a06<a27);
  a62=(!a61);
  a63=(a01/a27);
  a63=(a58?a63:0);
  a62=(a62?a63:0);
  a62=(a58?a62:0);
  a64=(!a58);
  a65=(a64?a56:0);
  a62=(a62+a65);
  if (res[0]!=0) res[0][64]=a62;
  if (res[0]!=0) res[0][65]=a28;
  a62=casadi_fabs(a28);
  a62=(a32<a62);
  if (res[0]!=0) res[0][66]=a62;
  a65=(a06<a28);
  a66=(!a65);
  a67=(a01/a28);
  a67=(a62?a67:0);
  a66=(a66?a67:0);
  a66=(a62?a66:0);
  a68=(!a62);
  a69=(a68?a56:0);
  a66=(a66+a69);
  if (res[0]!=0) res[0][67]=a66;
  if (res[0]!=0) res[0][68]=a46;
  a66=casadi_fabs(a46);
  a66=(a32<a66);
  if (res[0]!=0) res[0][69]=a66;
  a69=(a06<a46);
  a70=(!a69);
  a71=(a01/a46);
  a71=(a66?a71:0);
  a70=(a70?a71:0);
  a70=(a66?a70:0);
  a72=(!a66);
  a73=(a72?a56:0);
  a70=(a70+a73);
  if (res[0]!=0) res[0][70]=a70;
  if (res[0]!=0) res[0][71]=a48;
  a70=casadi_fabs(a48);
  a70=(a32<a70);
  if (res[0]!=0) res[0][72]=a70;
  a73=(a06<a48);
  a74=(!a73);
  a75=(a01/a48);
  a75=(a70?a75:0);
  a74=(a74?a75:0);
  a74=(a70?a74:0);
  a76=(!a70);
  a77=(a76?a56:0);
  a74=(a74+a77);
  if (res[0]!=0) res[0][73]=a74;
  if (res[0]!=0) res[0][74]=a50;
  a74=casadi_fabs(a50);
  a74=(a32<a74);
  if (res[0]!=0) res[0][75]=a74;
  a77=(a06<a50);
  a78=(!a77);
  a79=(a01/a50);
  a79=(a74?a79:0);
  a78=(a78?a79:0);
  a78=(a74?a78:0);
  a80=(!a74);
  a81=(a80?a56:0);
  a78=(a78+a81);
  if (res[0]!=0) res[0][76]=a78;
  if (res[0]!=0) res[0][77]=a00;
  a78=casadi_fabs(a00);
  a78=(a32<a78);
  if (res[0]!=0) res[0][78]=a78;
  a81=(a06<a00);
  a82=(!a81);
  a83=(a01/a00);
  a83=(a78?a83:0);
  a82=(a82?a83:0);
  a82=(a78?a82:0);
  a84=(!a78);
  a85=(a84?a56:0);
  a82=(a82+a85);
  if (res[0]!=0) res[0][79]=a82;
  a52=(a52?a54:0);
  a15=(a15?a52:0);
  a52=1.0000000000000000e+30;
  a55=(a55?a52:0);
  a15=(a15+a55);
  if (res[0]!=0) res[0][80]=a15;
  a57=(a57?a59:0);
  a53=(a53?a57:0);
  a60=(a60?a52:0);
  a53=(a53+a60);
  if (res[0]!=0) res[0][81]=a53;
  a61=(a61?a63:0);
  a58=(a58?a61:0);
  a64=(a64?a52:0);
  a58=(a58+a64);
  if (res[0]!=0) res[0][82]=a58;
  a65=(a65?a67:0);
  a62=(a62?a65:0);
  a68=(a68?a52:0);
  a62=(a62+a68);
  if (res[0]!=0) res[0][83]=a62;
  a69=(a69?a71:0);
  a66=(a66?a69:0);
  a72=(a72?a52:0);
  a66=(a66+a72);
  if (res[0]!=0) res[0][84]=a66;
  a73=(a73?a75:0);
  a70=(a70?a73:0);
  a76=(a76?a52:0);
  a70=(a70+a76);
  if (res[0]!=0) res[0][85]=a70;
  a77=(a77?a79:0);
  a74=(a74?a77:0);
  a80=(a80?a52:0);
  a74=(a74+a80);
  if (res[0]!=0) res[0][86]=a74;
  a81=(a81?a83:0);
  a78=(a78?a81:0);
  a84=(a84?a52:0);
  a78=(a78+a84);
  if (res[0]!=0) res[0][87]=a78;
  a78=arg[1]? arg[1][12] : 0;
  a78=(-a78);
  if (res[0]!=0) res[0][88]=a78;
  a78=arg[1]? arg[1][13] : 0;
  a78=(-a78);
  if (res[0]!=0) res[0][89]=a78;
  a36=(a36/a44);
  a36=(a36/a44);
  a35=(a35*a36);
  a34=(a34-a35);
  a43=(a43*a36);
  a41=(a41-a43);
  a41=(a41/a42);
  a40=(a40*a41);
  a34=(a34-a40);
  a34=(a34/a33);
  a03=(a03*a34);
  a26=(a26*a36);
  a38=(a38*a41);
  a26=(a26+a38);
  a31=(a31*a34);
  a26=(a26+a31);
  a26=(a26/a02);
  a03=(a03-a26);
  a13=(a13*a41);
  a03=(a03+a13);
  a23=(a23*a36);
  a03=(a03+a23);
  if (res[0]!=0) res[0][90]=a03;
  a36=casadi_fabs(a03);
  a36=(a32<a36);
  if (res[0]!=0) res[0][91]=a36;
  a13=(a06<a03);
  a31=(!a13);
  a38=(a01/a03);
  a38=(a36?a38:0);
  a31=(a31?a38:0);
  a31=(a36?a31:0);
  a40=(!a36);
  a43=(a40?a56:0);
  a31=(a31+a43);
  if (res[0]!=0) res[0][92]=a31;
  a05=(a05*a34);
  a05=(a05-a26);
  a14=(a14*a41);
  a05=(a05+a14);
  a05=(a05-a23);
  if (res[0]!=0) res[0][93]=a05;
  a14=casadi_fabs(a05);
  a14=(a32<a14);
  if (res[0]!=0) res[0][94]=a14;
  a31=(a06<a05);
  a43=(!a31);
  a35=(a01/a05);
  a35=(a14?a35:0);
  a43=(a43?a35:0);
  a43=(a14?a43:0);
  a78=(!a14);
  a84=(a78?a56:0);
  a43=(a43+a84);
  if (res[0]!=0) res[0][95]=a43;
  a07=(a07*a34);
  a07=(a07-a26);
  a16=(a16*a41);
  a07=(a07+a16);
  a07=(a07-a23);
  if (res[0]!=0) res[0][96]=a07;
  a16=casadi_fabs(a07);
  a16=(a32<a16);
  if (res[0]!=0) res[0][97]=a16;
  a43=(a06<a07);
  a84=(!a43);
  a81=(a01/a07);
  a81=(a16?a81:0);
  a84=(a84?a81:0);
  a84=(a16?a84:0);
  a83=(!a16);
  a74=(a83?a56:0);
  a84=(a84+a74);
  if (res[0]!=0) res[0][98]=a84;
  a08=(a08*a34);
  a08=(a08-a26);
  a17=(a17*a41);
  a08=(a08+a17);
  a08=(a08+a23);
  if (res[0]!=0) res[0][99]=a08;
  a17=casadi_fabs(a08);
  a17=(a32<a17);
  if (res[0]!=0) res[0][100]=a17;
  a84=(a06<a08);
  a74=(!a84);
  a80=(a01/a08);
  a80=(a17?a80:0);
  a74=(a74?a80:0);
  a74=(a17?a74:0);
  a77=(!a17);
  a79=(a77?a56:0);
  a74=(a74+a79);
  if (res[0]!=0) res[0][101]=a74;
  a09=(a09*a34);
  a09=(a09-a26);
  a18=(a18*a41);
  a09=(a09+a18);
  a09=(a09+a23);
  if (res[0]!=0) res[0][102]=a09;
  a18=casadi_fabs(a09);
  a18=(a32<a18);
  if (res[0]!=0) res[0][103]=a18;
  a74=(a06<a09);
  a79=(!a74);
  a70=(a01/a09);
  a70=(a18?a70:0);
  a79=(a79?a70:0);
  a79=(a18?a79:0);
  a76=(!a18);
  a73=(a76?a56:0);
  a79=(a79+a73);
  if (res[0]!=0) res[0][104]=a79;
  a10=(a10*a34);
  a10=(a10-a26);
  a19=(a19*a41);
  a10=(a10+a19);
  a10=(a10-a23);
  if (res[0]!=0) res[0][105]=a10;
  a19=casadi_fabs(a10);
  a19=(a32<a19);
  if (res[0]!=0) res[0][106]=a19;
  a79=(a06<a10);
  a73=(!a79);
  a75=(a01/a10);
  a75=(a19?a75:0);
  a73=(a73?a75:0);
  a73=(a19?a73:0);
  a66=(!a19);
  a72=(a66?a56:0);
  a73=(a73+a72);
  if (res[0]!=0) res[0][107]=a73;
  a11=(a11*a34);
  a11=(a11-a26);
  a20=(a20*a41);
  a11=(a11+a20);
  a11=(a11-a23);
  if (res[0]!=0) res[0][108]=a11;
  a20=casadi_fabs(a11);
  a20=(a32<a20);
  if (res[0]!=0) res[0][109]=a20;
  a73=(a06<a11);
  a72=(!a73);
  a69=(a01/a11);
  a69=(a20?a69:0);
  a72=(a72?a69:0);
  a72=(a20?a72:0);
  a71=(!a20);
  a62=(a71?a56:0);
  a72=(a72+a62);
  if (res[0]!=0) res[0][110]=a72;
  a12=(a12*a34);
  a12=(a12-a26);
  a04=(a04*a41);
  a12=(a12+a04);
  a12=(a12+a23);
  if (res[0]!=0) res[0][111]=a12;
  a23=casadi_fabs(a12);
  a32=(a32<a23);
  if (res[0]!=0) res[0][112]=a32;
  a06=(a06<a12);
  a23=(!a06);
  a01=(a01/a12);
  a01=(a32?a01:0);
  a23=(a23?a01:0);
  a23=(a32?a23:0);
  a04=(!a32);
  a56=(a04?a56:0);
  a23=(a23+a56);
  if (res[0]!=0) res[0][113]=a23;
  a13=(a13?a38:0);
  a36=(a36?a13:0);
  a40=(a40?a52:0);
  a36=(a36+a40);
  if (res[0]!=0) res[0][114]=a36;
  a31=(a31?a35:0);
  a14=(a14?a31:0);
  a78=(a78?a52:0);
  a14=(a14+a78);
  if (res[0]!=0) res[0][115]=a14;
  a43=(a43?a81:0);
  a16=(a16?a43:0);
  a83=(a83?a52:0);
  a16=(a16+a83);
  if (res[0]!=0) res[0][116]=a16;
  a84=(a84?a80:0);
  a17=(a17?a84:0);
  a77=(a77?a52:0);
  a17=(a17+a77);
  if (res[0]!=0) res[0][117]=a17;
  a74=(a74?a70:0);
  a18=(a18?a74:0);
  a76=(a76?a52:0);
  a18=(a18+a76);
  if (res[0]!=0) res[0][118]=a18;
  a79=(a79?a75:0);
  a19=(a19?a79:0);
  a66=(a66?a52:0);
  a19=(a19+a66);
  if (res[0]!=0) res[0][119]=a19;
  a73=(a73?a69:0);
  a20=(a20?a73:0);
  a71=(a71?a52:0);
  a20=(a20+a71);
  if (res[0]!=0) res[0][120]=a20;
  a06=(a06?a01:0);
  a32=(a32?a06:0);
  a04=(a04?a52:0);
  a32=(a32+a04);
  if (res[0]!=0) res[0][121]=a32;
  a32=sqrt(a22);
  if (res[0]!=0) res[0][122]=a32;
  a04=arg[0]? arg[0][37] : 0;
  a21=(a04*a21);
  if (res[0]!=0) res[0][123]=a21;
  a21=arg[0]? arg[0][39] : 0;
  a52=arg[0]? arg[0][41] : 0;
  a52=(a04*a52);
  a06=arg[0]? arg[0][40] : 0;
  a52=(a52/a06);
  a21=(a21+a52);
  if (res[0]!=0) res[0][124]=a21;
  a21=arg[0]? arg[0][43] : 0;
  a21=casadi_sq(a21);
  if (res[0]!=0) res[0][125]=a21;
  a21=arg[0]? arg[0][42] : 0;
  a21=(a21*a04);
  a21=(a21/a06);
  if (res[0]!=0) res[0][126]=a21;
  a21=arg[1]? arg[1][3] : 0;
  a21=(-a21);
  if (res[0]!=0) res[0][127]=a21;
  a44=(1./a44);
  if (res[0]!=0) res[0][128]=a44;
  a42=(1./a42);
  if (res[0]!=0) res[0][129]=a42;
  a33=(1./a33);
  if (res[0]!=0) res[0][130]=a33;
  a02=(1./a02);
  if (res[0]!=0) res[0][131]=a02;
  a30=(1./a30);
  if (res[0]!=0) res[0][132]=a30;
  a37=(1./a37);
  if (res[0]!=0) res[0][133]=a37;
  a24=(1./a24);
  if (res[0]!=0) res[0][134]=a24;
  a25=(1./a25);
  if (res[0]!=0) res[0][135]=a25;
  a47=(1./a47);
  if (res[0]!=0) res[0][136]=a47;
  a49=(1./a49);
  if (res[0]!=0) res[0][137]=a49;
  a51=(1./a51);
  if (res[0]!=0) res[0][138]=a51;
  a29=(1./a29);
  if (res[0]!=0) res[0][139]=a29;
  a45=(1./a45);
  if (res[0]!=0) res[0][140]=a45;
  a39=(1./a39);
  if (res[0]!=0) res[0][141]=a39;
  a27=(1./a27);
  if (res[0]!=0) res[0][142]=a27;
  a28=(1./a28);
  if (res[0]!=0) res[0][143]=a28;
  a46=(1./a46);
  if (res[0]!=0) res[0][144]=a46;
  a48=(1./a48);
  if (res[0]!=0) res[0][145]=a48;
  a50=(1./a50);
  if (res[0]!=0) res[0][146]=a50;
  a00=(1./a00);
  if (res[0]!=0) res[0][147]=a00;
  a00=1.5915494309189535e-01;
  if (res[0]!=0) res[0][148]=a00;
  a03=(1./a03);
  if (res[0]!=0) res[0][149]=a03;
  a05=(1./a05);
  if (res[0]!=0) res[0][150]=a05;
  a07=(1./a07);
  if (res[0]!=0) res[0][151]=a07;
  a08=(1./a08);
  if (res[0]!=0) res[0][152]=a08;
  a09=(1./a09);
  if (res[0]!=0) res[0][153]=a09;
  a10=(1./a10);
  if (res[0]!=0) res[0][154]=a10;
  a11=(1./a11);
  if (res[0]!=0) res[0][155]=a11;
  a12=(1./a12);
  if (res[0]!=0) res[0][156]=a12;
  a32=(1./a32);
  if (res[0]!=0) res[0][157]=a32;
  a32=arg[0]? arg[0][44] : 0;
  a32=(1./a32);
  if (res[0]!=0) res[0][158]=a32;
  a06=(1./a06);
  if (res[0]!=0) res[0][159]=a06;
  a22=(1./a22);
  if (res[0]!=0) res[0][160]=a22;
  return 0;
}

int octo_coax_x8_full_paper_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_full_paper_kernel_controller_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_full_paper_kernel_controller_setup_release(int mem) {
}

void octo_coax_x8_full_paper_kernel_controller_setup_incref(void) {
}

void octo_coax_x8_full_paper_kernel_controller_setup_decref(void) {
}

casadi_int octo_coax_x8_full_paper_kernel_controller_setup_n_in(void) { return 3;}

casadi_int octo_coax_x8_full_paper_kernel_controller_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_full_paper_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* octo_coax_x8_full_paper_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_full_paper_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int octo_coax_x8_full_paper_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_full_paper_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


