/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) hexa_x_full_geometric_casadi_ ## ID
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
#define casadi_s9 CASADI_PREFIX(s9)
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
void hexa_x_full_geometric_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int hexa_x_full_geometric_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int hexa_x_full_geometric_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {31, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {41, 1, 1};
static const casadi_int casadi_s4[3] = {13, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {21, 1, 1};
static const casadi_int casadi_s7[3] = {6, 1, 1};
static const casadi_int casadi_s8[3] = {33, 1, 1};
static const casadi_int casadi_s9[3] = {137, 1, 1};

/* hexa_x_full_geometric_kernel_controller:(i0[31],i1[3],i2[14],i3[41],i4[13],i5,i6[21])->(o0[6],o1[3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109;
  a000=arg[3]? arg[3][0] : 0;
  a001=arg[2]? arg[2][6] : 0;
  a001=(a000*a001);
  a002=arg[4]? arg[4][0] : 0;
  a003=arg[0]? arg[0][0] : 0;
  a004=arg[2]? arg[2][0] : 0;
  a003=(a003-a004);
  a004=(a002*a003);
  a005=arg[4]? arg[4][1] : 0;
  a006=arg[0]? arg[0][3] : 0;
  a007=arg[2]? arg[2][3] : 0;
  a006=(a006-a007);
  a006=(a005*a006);
  a004=(a004+a006);
  a006=arg[4]? arg[4][2] : 0;
  a007=arg[1]? arg[1][0] : 0;
  a008=(a006*a007);
  a004=(a004+a008);
  a001=(a001-a004);
  a004=1.;
  a008=arg[3]? arg[3][40] : 0;
  a009=(a000*a008);
  a010=arg[0]? arg[0][2] : 0;
  a011=arg[2]? arg[2][2] : 0;
  a010=(a010-a011);
  a011=(a002*a010);
  a012=arg[0]? arg[0][5] : 0;
  a013=arg[2]? arg[2][5] : 0;
  a012=(a012-a013);
  a012=(a005*a012);
  a011=(a011+a012);
  a012=arg[1]? arg[1][2] : 0;
  a013=(a006*a012);
  a011=(a011+a013);
  a009=(a009-a011);
  a011=arg[2]? arg[2][8] : 0;
  a011=(a000*a011);
  a009=(a009+a011);
  a011=1.0000000000000001e-01;
  a011=(a011*a000);
  a011=(a011*a008);
  a009=casadi_fmax(a009,a011);
  a011=arg[4]? arg[4][10] : 0;
  a011=tan(a011);
  a011=(a009*a011);
  a008=casadi_sq(a001);
  a013=arg[2]? arg[2][7] : 0;
  a013=(a000*a013);
  a014=arg[0]? arg[0][1] : 0;
  a015=arg[2]? arg[2][1] : 0;
  a014=(a014-a015);
  a002=(a002*a014);
  a015=arg[0]? arg[0][4] : 0;
  a016=arg[2]? arg[2][4] : 0;
  a015=(a015-a016);
  a005=(a005*a015);
  a002=(a002+a005);
  a005=arg[1]? arg[1][1] : 0;
  a006=(a006*a005);
  a002=(a002+a006);
  a013=(a013-a002);
  a002=casadi_sq(a013);
  a008=(a008+a002);
  a002=9.9999999999999998e-13;
  a008=(a008+a002);
  a008=sqrt(a008);
  a011=(a011/a008);
  a011=casadi_fmin(a004,a011);
  a001=(a001*a011);
  a008=arg[0]? arg[0][7] : 0;
  a006=arg[0]? arg[0][9] : 0;
  a015=(a008*a006);
  a016=arg[0]? arg[0][6] : 0;
  a017=arg[0]? arg[0][8] : 0;
  a018=(a016*a017);
  a019=(a015+a018);
  a019=(2.*a019);
  a020=(a001*a019);
  a013=(a013*a011);
  a011=(a017*a006);
  a021=(a016*a008);
  a022=(a011-a021);
  a022=(2.*a022);
  a023=(a013*a022);
  a020=(a020+a023);
  a023=casadi_sq(a008);
  a024=casadi_sq(a017);
  a025=(a023+a024);
  a025=(2.*a025);
  a025=(a004-a025);
  a026=(a009*a025);
  a020=(a020+a026);
  a026=0.;
  a020=casadi_fmax(a020,a026);
  a027=6.;
  a028=arg[4]? arg[4][12] : 0;
  a029=(a027*a028);
  a020=casadi_fmin(a020,a029);
  a029=arg[6]? arg[6][0] : 0;
  a027=(a027*a029);
  a030=arg[3]? arg[3][14] : 0;
  a031=arg[3]? arg[3][26] : 0;
  a030=(a030-a031);
  a032=arg[3]? arg[3][29] : 0;
  a033=arg[6]? arg[6][1] : 0;
  a034=(a032*a033);
  a035=(a030*a034);
  a036=arg[3]? arg[3][13] : 0;
  a036=(a036-a031);
  a037=(a036*a034);
  a035=(a035-a037);
  a037=arg[3]? arg[3][15] : 0;
  a037=(a037-a031);
  a038=(a037*a034);
  a035=(a035-a038);
  a038=arg[3]? arg[3][16] : 0;
  a038=(a038-a031);
  a039=(a038*a034);
  a035=(a035+a039);
  a039=arg[3]? arg[3][17] : 0;
  a039=(a039-a031);
  a040=(a039*a034);
  a035=(a035-a040);
  a040=arg[3]? arg[3][18] : 0;
  a040=(a040-a031);
  a041=(a040*a034);
  a035=(a035+a041);
  a041=(a036+a030);
  a041=(a041+a037);
  a041=(a041+a038);
  a041=(a041+a039);
  a041=(a041+a040);
  a042=(a041*a029);
  a043=(a035*a042);
  a044=arg[3]? arg[3][25] : 0;
  a045=arg[3]? arg[3][8] : 0;
  a045=(a044-a045);
  a046=(a045*a034);
  a047=arg[3]? arg[3][7] : 0;
  a047=(a044-a047);
  a048=(a047*a034);
  a046=(a046-a048);
  a048=arg[3]? arg[3][9] : 0;
  a048=(a044-a048);
  a049=(a048*a034);
  a046=(a046-a049);
  a049=arg[3]? arg[3][10] : 0;
  a049=(a044-a049);
  a050=(a049*a034);
  a046=(a046+a050);
  a050=arg[3]? arg[3][11] : 0;
  a050=(a044-a050);
  a051=(a050*a034);
  a046=(a046-a051);
  a051=arg[3]? arg[3][12] : 0;
  a051=(a044-a051);
  a052=(a051*a034);
  a046=(a046+a052);
  a052=(a047+a045);
  a052=(a052+a048);
  a052=(a052+a049);
  a052=(a052+a050);
  a052=(a052+a051);
  a053=(a052*a029);
  a054=(a046*a053);
  a043=(a043+a054);
  a054=(a043*a027);
  a055=(a043*a042);
  a035=(a035-a055);
  a055=casadi_sq(a036);
  a056=casadi_sq(a030);
  a055=(a055+a056);
  a056=casadi_sq(a037);
  a055=(a055+a056);
  a056=casadi_sq(a038);
  a055=(a055+a056);
  a056=casadi_sq(a039);
  a055=(a055+a056);
  a056=casadi_sq(a040);
  a055=(a055+a056);
  a056=(a041*a027);
  a057=(a055*a042);
  a056=(a056+a057);
  a057=(a047*a036);
  a058=(a045*a030);
  a057=(a057+a058);
  a058=(a048*a037);
  a057=(a057+a058);
  a058=(a049*a038);
  a057=(a057+a058);
  a058=(a050*a039);
  a057=(a057+a058);
  a058=(a051*a040);
  a057=(a057+a058);
  a058=(a057*a053);
  a056=(a056+a058);
  a058=(a056*a042);
  a055=(a055-a058);
  a058=arg[6]? arg[6][2] : 0;
  a055=(a055*a058);
  a059=(a035*a055);
  a060=(a056*a027);
  a041=(a041-a060);
  a041=(a041*a058);
  a060=(a054*a041);
  a059=(a059-a060);
  a060=(a043*a053);
  a046=(a046-a060);
  a060=(a056*a053);
  a057=(a057-a060);
  a057=(a057*a058);
  a060=(a046*a057);
  a059=(a059+a060);
  a060=3.;
  a061=casadi_sq(a034);
  a060=(a060*a061);
  a060=(a060+a061);
  a060=(a060+a061);
  a060=(a060+a061);
  a061=(a034*a030);
  a062=(a034*a036);
  a061=(a061-a062);
  a062=(a034*a037);
  a061=(a061-a062);
  a062=(a034*a038);
  a061=(a061+a062);
  a062=(a034*a039);
  a061=(a061-a062);
  a062=(a034*a040);
  a061=(a061+a062);
  a061=(a061*a058);
  a062=(a060*a061);
  a059=(a059+a062);
  a062=(a059*a041);
  a054=(a054+a062);
  a062=(a059*a055);
  a035=(a035-a062);
  a062=(a036*a047);
  a063=(a030*a045);
  a062=(a062+a063);
  a063=(a037*a048);
  a062=(a062+a063);
  a063=(a038*a049);
  a062=(a062+a063);
  a063=(a039*a050);
  a062=(a062+a063);
  a063=(a040*a051);
  a062=(a062+a063);
  a063=(a052*a027);
  a064=(a062*a042);
  a063=(a063+a064);
  a064=casadi_sq(a047);
  a065=casadi_sq(a045);
  a064=(a064+a065);
  a065=casadi_sq(a048);
  a064=(a064+a065);
  a065=casadi_sq(a049);
  a064=(a064+a065);
  a065=casadi_sq(a050);
  a064=(a064+a065);
  a065=casadi_sq(a051);
  a064=(a064+a065);
  a065=(a064*a053);
  a063=(a063+a065);
  a065=(a063*a042);
  a062=(a062-a065);
  a065=(a063*a027);
  a052=(a052-a065);
  a065=(a052*a041);
  a066=(a062*a055);
  a065=(a065+a066);
  a066=(a063*a053);
  a064=(a064-a066);
  a066=(a064*a057);
  a065=(a065+a066);
  a066=(a034*a045);
  a067=(a034*a047);
  a066=(a066-a067);
  a067=(a034*a048);
  a066=(a066-a067);
  a067=(a034*a049);
  a066=(a066+a067);
  a067=(a034*a050);
  a066=(a066-a067);
  a067=(a034*a051);
  a066=(a066+a067);
  a067=(a066*a061);
  a065=(a065+a067);
  a067=(a065*a055);
  a062=(a062-a067);
  a067=arg[6]? arg[6][3] : 0;
  a062=(a062*a067);
  a068=(a035*a062);
  a069=(a065*a041);
  a052=(a052-a069);
  a052=(a052*a067);
  a069=(a054*a052);
  a068=(a068-a069);
  a069=(a059*a057);
  a046=(a046-a069);
  a069=(a065*a057);
  a064=(a064-a069);
  a064=(a064*a067);
  a069=(a046*a064);
  a068=(a068+a069);
  a069=(a059*a061);
  a060=(a060-a069);
  a069=(a065*a061);
  a066=(a066-a069);
  a066=(a066*a067);
  a069=(a060*a066);
  a068=(a068+a069);
  a069=(a068*a052);
  a054=(a054+a069);
  a069=arg[6]? arg[6][4] : 0;
  a054=(a054*a069);
  a054=(a054*a069);
  a070=(a043*a054);
  a027=(a027+a070);
  a070=(a068*a054);
  a052=(a052+a070);
  a052=(a052*a067);
  a070=(a063*a052);
  a027=(a027-a070);
  a070=(a059*a054);
  a041=(a041+a070);
  a070=(a065*a052);
  a041=(a041-a070);
  a041=(a041*a058);
  a070=(a056*a041);
  a027=(a027-a070);
  a027=(a027*a029);
  a070=(a036*a041);
  a070=(a027+a070);
  a071=(a047*a052);
  a070=(a070+a071);
  a054=(a034*a054);
  a070=(a070+a054);
  a071=(a020*a070);
  a072=arg[0]? arg[0][11] : 0;
  a073=arg[3]? arg[3][5] : 0;
  a074=arg[3]? arg[3][27] : 0;
  a075=(a074*a044);
  a075=(a000*a075);
  a075=(a073+a075);
  a076=arg[0]? arg[0][10] : 0;
  a075=(a075*a076);
  a077=arg[3]? arg[3][6] : 0;
  a078=(a074*a031);
  a078=(a000*a078);
  a078=(a077+a078);
  a078=(a078*a072);
  a075=(a075+a078);
  a078=arg[3]? arg[3][3] : 0;
  a079=casadi_sq(a044);
  a080=casadi_sq(a031);
  a081=(a079+a080);
  a082=(a000*a081);
  a078=(a078-a082);
  a082=arg[0]? arg[0][12] : 0;
  a078=(a078*a082);
  a075=(a075+a078);
  a078=(a072*a075);
  a083=arg[3]? arg[3][4] : 0;
  a084=(a031*a044);
  a084=(a000*a084);
  a084=(a083+a084);
  a084=(a084*a076);
  a085=arg[3]? arg[3][2] : 0;
  a086=casadi_sq(a074);
  a081=(a081+a086);
  a080=(a081-a080);
  a080=(a000*a080);
  a085=(a085-a080);
  a085=(a085*a072);
  a084=(a084+a085);
  a085=(a031*a074);
  a085=(a000*a085);
  a077=(a077+a085);
  a077=(a077*a082);
  a084=(a084+a077);
  a077=(a082*a084);
  a078=(a078-a077);
  a077=arg[4]? arg[4][4] : 0;
  a085=5.0000000000000000e-01;
  a080=casadi_sq(a001);
  a086=casadi_sq(a013);
  a080=(a080+a086);
  a086=casadi_sq(a009);
  a080=(a080+a086);
  a080=sqrt(a080);
  a080=(1./a080);
  a080=casadi_fabs(a080);
  a001=(a001*a080);
  a008=(a008*a017);
  a016=(a016*a006);
  a017=(a008-a016);
  a017=(2.*a017);
  a086=(a001*a017);
  a013=(a013*a080);
  a006=casadi_sq(a006);
  a023=(a023+a006);
  a023=(2.*a023);
  a023=(a004-a023);
  a087=(a013*a023);
  a086=(a086+a087);
  a009=(a009*a080);
  a011=(a011+a021);
  a011=(2.*a011);
  a021=(a009*a011);
  a086=(a086+a021);
  a021=arg[2]? arg[2][12] : 0;
  a087=cos(a021);
  a088=(a009*a087);
  a021=sin(a021);
  a089=(a009*a021);
  a090=casadi_sq(a089);
  a091=casadi_sq(a088);
  a090=(a090+a091);
  a021=(a001*a021);
  a087=(a013*a087);
  a021=(a021-a087);
  a087=casadi_sq(a021);
  a090=(a090+a087);
  a090=sqrt(a090);
  a090=(1./a090);
  a090=casadi_fabs(a090);
  a088=(a088*a090);
  a087=(a022*a088);
  a089=(a089*a090);
  a091=(a019*a089);
  a087=(a087-a091);
  a021=(a021*a090);
  a090=(a025*a021);
  a087=(a087+a090);
  a086=(a086-a087);
  a086=(a085*a086);
  a077=(a077*a086);
  a086=arg[4]? arg[4][7] : 0;
  a024=(a024+a006);
  a024=(2.*a024);
  a024=(a004-a024);
  a006=arg[2]? arg[2][13] : 0;
  a006=(a006*a009);
  a087=(a001*a006);
  a090=(a088*a009);
  a091=(a021*a013);
  a090=(a090-a091);
  a091=arg[2]? arg[2][10] : 0;
  a091=(a000*a091);
  a092=arg[2]? arg[2][9] : 0;
  a092=(a000*a092);
  a093=(a001*a092);
  a094=(a013*a091);
  a093=(a093+a094);
  a094=arg[2]? arg[2][11] : 0;
  a094=(a000*a094);
  a095=(a009*a094);
  a093=(a093+a095);
  a095=(a093*a013);
  a091=(a091-a095);
  a091=(a091*a080);
  a095=(a091*a088);
  a096=(a093*a001);
  a092=(a092-a096);
  a092=(a092*a080);
  a096=(a092*a089);
  a095=(a095-a096);
  a093=(a093*a009);
  a094=(a094-a093);
  a094=(a094*a080);
  a080=(a094*a021);
  a095=(a095+a080);
  a080=(a090*a095);
  a092=(a092*a090);
  a093=(a021*a001);
  a096=(a089*a009);
  a093=(a093+a096);
  a091=(a091*a093);
  a092=(a092+a091);
  a091=(a089*a013);
  a096=(a088*a001);
  a091=(a091+a096);
  a094=(a094*a091);
  a092=(a092-a094);
  a094=(a089*a092);
  a080=(a080+a094);
  a087=(a087-a080);
  a080=(a024*a087);
  a008=(a008+a016);
  a008=(2.*a008);
  a016=(a088*a092);
  a094=(a093*a095);
  a016=(a016-a094);
  a094=(a013*a006);
  a016=(a016+a094);
  a094=(a008*a016);
  a080=(a080+a094);
  a015=(a015-a018);
  a015=(2.*a015);
  a095=(a091*a095);
  a092=(a021*a092);
  a095=(a095+a092);
  a006=(a009*a006);
  a095=(a095+a006);
  a006=(a015*a095);
  a080=(a080+a006);
  a080=(a076-a080);
  a086=(a086*a080);
  a077=(a077+a086);
  a078=(a078-a077);
  a042=(a042*a078);
  a077=arg[3]? arg[3][1] : 0;
  a081=(a081-a079);
  a081=(a000*a081);
  a077=(a077-a081);
  a077=(a077*a076);
  a031=(a044*a031);
  a031=(a000*a031);
  a083=(a083+a031);
  a083=(a083*a072);
  a077=(a077+a083);
  a044=(a044*a074);
  a000=(a000*a044);
  a073=(a073+a000);
  a073=(a073*a082);
  a077=(a077+a073);
  a073=(a082*a077);
  a075=(a076*a075);
  a073=(a073-a075);
  a075=arg[4]? arg[4][5] : 0;
  a000=(a090*a019);
  a044=(a093*a022);
  a000=(a000+a044);
  a044=(a091*a025);
  a000=(a000-a044);
  a001=(a024*a001);
  a013=(a008*a013);
  a001=(a001+a013);
  a009=(a015*a009);
  a001=(a001+a009);
  a000=(a000-a001);
  a000=(a085*a000);
  a075=(a075*a000);
  a000=arg[4]? arg[4][8] : 0;
  a001=(a017*a087);
  a009=(a023*a016);
  a001=(a001+a009);
  a009=(a011*a095);
  a001=(a001+a009);
  a001=(a072-a001);
  a000=(a000*a001);
  a075=(a075+a000);
  a073=(a073-a075);
  a053=(a053*a073);
  a042=(a042+a053);
  a053=(a068*a062);
  a035=(a035-a053);
  a035=(a035*a069);
  a035=(a035*a078);
  a053=(a068*a064);
  a046=(a046-a053);
  a046=(a046*a069);
  a046=(a046*a073);
  a035=(a035+a046);
  a035=(a035*a069);
  a046=(a043*a035);
  a042=(a042-a046);
  a062=(a062*a078);
  a064=(a064*a073);
  a062=(a062+a064);
  a064=(a068*a035);
  a062=(a062-a064);
  a062=(a062*a067);
  a064=(a063*a062);
  a042=(a042-a064);
  a055=(a055*a078);
  a057=(a057*a073);
  a055=(a055+a057);
  a057=(a059*a035);
  a055=(a055-a057);
  a057=(a065*a062);
  a055=(a055-a057);
  a055=(a055*a058);
  a057=(a056*a055);
  a042=(a042-a057);
  a042=(a042*a029);
  a057=(a036*a055);
  a057=(a042+a057);
  a073=(a047*a062);
  a057=(a057+a073);
  a035=(a034*a035);
  a057=(a057-a035);
  a073=casadi_fmax(a070,a002);
  a078=(a057/a073);
  a064=(a030*a055);
  a064=(a042+a064);
  a046=(a045*a062);
  a064=(a064+a046);
  a064=(a064+a035);
  a046=(a030*a041);
  a046=(a027+a046);
  a053=(a045*a052);
  a046=(a046+a053);
  a046=(a046-a054);
  a053=casadi_fmax(a046,a002);
  a075=(a064/a053);
  a000=casadi_fmin(a078,a075);
  a001=(a037*a055);
  a001=(a042+a001);
  a009=(a048*a062);
  a001=(a001+a009);
  a001=(a001-a035);
  a009=(a037*a041);
  a009=(a027+a009);
  a013=(a048*a052);
  a009=(a009+a013);
  a009=(a009+a054);
  a013=casadi_fmax(a009,a002);
  a044=(a001/a013);
  a000=casadi_fmin(a000,a044);
  a074=(a038*a055);
  a074=(a042+a074);
  a083=(a049*a062);
  a074=(a074+a083);
  a074=(a074+a035);
  a083=(a038*a041);
  a083=(a027+a083);
  a031=(a049*a052);
  a083=(a083+a031);
  a083=(a083-a054);
  a031=casadi_fmax(a083,a002);
  a081=(a074/a031);
  a000=casadi_fmin(a000,a081);
  a079=(a039*a055);
  a079=(a042+a079);
  a086=(a050*a062);
  a079=(a079+a086);
  a079=(a079-a035);
  a086=(a039*a041);
  a086=(a027+a086);
  a080=(a050*a052);
  a086=(a086+a080);
  a086=(a086+a054);
  a080=casadi_fmax(a086,a002);
  a006=(a079/a080);
  a000=casadi_fmin(a000,a006);
  a055=(a040*a055);
  a042=(a042+a055);
  a062=(a051*a062);
  a042=(a042+a062);
  a042=(a042+a035);
  a041=(a040*a041);
  a027=(a027+a041);
  a052=(a051*a052);
  a027=(a027+a052);
  a027=(a027-a054);
  a054=casadi_fmax(a027,a002);
  a052=(a042/a054);
  a000=casadi_fmin(a000,a052);
  a078=(a078-a000);
  a041=arg[6]? arg[6][5] : 0;
  a073=(a073*a041);
  a078=(a078*a073);
  a078=casadi_fmax(a004,a078);
  a075=(a075-a000);
  a053=(a053*a041);
  a075=(a075*a053);
  a078=casadi_fmax(a078,a075);
  a044=(a044-a000);
  a013=(a013*a041);
  a044=(a044*a013);
  a078=casadi_fmax(a078,a044);
  a081=(a081-a000);
  a031=(a031*a041);
  a081=(a081*a031);
  a078=casadi_fmax(a078,a081);
  a006=(a006-a000);
  a080=(a080*a041);
  a006=(a006*a080);
  a078=casadi_fmax(a078,a006);
  a052=(a052-a000);
  a054=(a054*a041);
  a052=(a052*a054);
  a078=casadi_fmax(a078,a052);
  a078=(1./a078);
  a078=casadi_fabs(a078);
  a057=(a078*a057);
  a071=(a071+a057);
  a057=-1.0000000000000000e+30;
  a052=casadi_fabs(a070);
  a052=(a002<a052);
  a054=(a026<a070);
  a041=(!a054);
  a000=arg[6]? arg[6][6] : 0;
  a006=(a028*a000);
  a006=(a052?a006:0);
  a041=(a041?a006:0);
  a041=(a052?a041:0);
  a080=(!a052);
  a081=(a080?a057:0);
  a041=(a041+a081);
  a000=(a071*a000);
  a000=(a052?a000:0);
  a041=(a041-a000);
  a041=casadi_fmax(a057,a041);
  a081=casadi_fabs(a046);
  a081=(a002<a081);
  a031=(a026<a046);
  a044=(!a031);
  a013=arg[6]? arg[6][7] : 0;
  a075=(a028*a013);
  a075=(a081?a075:0);
  a044=(a044?a075:0);
  a044=(a081?a044:0);
  a053=(!a081);
  a073=(a053?a057:0);
  a044=(a044+a073);
  a073=(a020*a046);
  a064=(a078*a064);
  a073=(a073+a064);
  a013=(a073*a013);
  a013=(a081?a013:0);
  a044=(a044-a013);
  a041=casadi_fmax(a041,a044);
  a044=casadi_fabs(a009);
  a044=(a002<a044);
  a064=(a026<a009);
  a035=(!a064);
  a062=arg[6]? arg[6][8] : 0;
  a055=(a028*a062);
  a055=(a044?a055:0);
  a035=(a035?a055:0);
  a035=(a044?a035:0);
  a092=(!a044);
  a018=(a092?a057:0);
  a035=(a035+a018);
  a018=(a020*a009);
  a001=(a078*a001);
  a018=(a018+a001);
  a062=(a018*a062);
  a062=(a044?a062:0);
  a035=(a035-a062);
  a041=casadi_fmax(a041,a035);
  a035=casadi_fabs(a083);
  a035=(a002<a035);
  a001=(a026<a083);
  a094=(!a001);
  a096=arg[6]? arg[6][9] : 0;
  a097=(a028*a096);
  a097=(a035?a097:0);
  a094=(a094?a097:0);
  a094=(a035?a094:0);
  a098=(!a035);
  a099=(a098?a057:0);
  a094=(a094+a099);
  a099=(a020*a083);
  a074=(a078*a074);
  a099=(a099+a074);
  a096=(a099*a096);
  a096=(a035?a096:0);
  a094=(a094-a096);
  a041=casadi_fmax(a041,a094);
  a094=casadi_fabs(a086);
  a094=(a002<a094);
  a074=(a026<a086);
  a100=(!a074);
  a101=arg[6]? arg[6][10] : 0;
  a102=(a028*a101);
  a102=(a094?a102:0);
  a100=(a100?a102:0);
  a100=(a094?a100:0);
  a103=(!a094);
  a104=(a103?a057:0);
  a100=(a100+a104);
  a104=(a020*a086);
  a079=(a078*a079);
  a104=(a104+a079);
  a101=(a104*a101);
  a101=(a094?a101:0);
  a100=(a100-a101);
  a041=casadi_fmax(a041,a100);
  a100=casadi_fabs(a027);
  a100=(a002<a100);
  a079=(a026<a027);
  a105=(!a079);
  a106=arg[6]? arg[6][11] : 0;
  a107=(a028*a106);
  a107=(a100?a107:0);
  a105=(a105?a107:0);
  a105=(a100?a105:0);
  a108=(!a100);
  a109=(a108?a057:0);
  a105=(a105+a109);
  a020=(a020*a027);
  a078=(a078*a042);
  a020=(a020+a078);
  a106=(a020*a106);
  a106=(a100?a106:0);
  a105=(a105-a106);
  a041=casadi_fmax(a041,a105);
  a041=casadi_fmax(a026,a041);
  a105=1.0000000000000000e+30;
  a054=(a054?a006:0);
  a052=(a052?a054:0);
  a080=(a080?a105:0);
  a052=(a052+a080);
  a052=(a052-a000);
  a052=casadi_fmin(a105,a052);
  a031=(a031?a075:0);
  a081=(a081?a031:0);
  a053=(a053?a105:0);
  a081=(a081+a053);
  a081=(a081-a013);
  a052=casadi_fmin(a052,a081);
  a064=(a064?a055:0);
  a044=(a044?a064:0);
  a092=(a092?a105:0);
  a044=(a044+a092);
  a044=(a044-a062);
  a052=casadi_fmin(a052,a044);
  a001=(a001?a097:0);
  a035=(a035?a001:0);
  a098=(a098?a105:0);
  a035=(a035+a098);
  a035=(a035-a096);
  a052=casadi_fmin(a052,a035);
  a074=(a074?a102:0);
  a094=(a094?a074:0);
  a103=(a103?a105:0);
  a094=(a094+a103);
  a094=(a094-a101);
  a052=casadi_fmin(a052,a094);
  a079=(a079?a107:0);
  a100=(a100?a079:0);
  a108=(a108?a105:0);
  a100=(a100+a108);
  a100=(a100-a106);
  a052=casadi_fmin(a052,a100);
  a041=casadi_fmin(a041,a052);
  a070=(a041*a070);
  a071=(a071+a070);
  a076=(a076*a084);
  a072=(a072*a077);
  a076=(a076-a072);
  a072=arg[4]? arg[4][6] : 0;
  a088=(a088*a008);
  a089=(a089*a024);
  a088=(a088-a089);
  a021=(a021*a015);
  a088=(a088+a021);
  a017=(a017*a090);
  a023=(a023*a093);
  a017=(a017+a023);
  a011=(a011*a091);
  a017=(a017-a011);
  a088=(a088-a017);
  a085=(a085*a088);
  a072=(a072*a085);
  a085=arg[4]? arg[4][9] : 0;
  a019=(a019*a087);
  a022=(a022*a016);
  a019=(a019+a022);
  a025=(a025*a095);
  a019=(a019+a025);
  a082=(a082-a019);
  a085=(a085*a082);
  a072=(a072+a085);
  a076=(a076-a072);
  a072=arg[4]? arg[4][11] : 0;
  a085=(-a072);
  a076=casadi_fmax(a076,a085);
  a076=casadi_fmin(a076,a072);
  a072=(a068*a066);
  a060=(a060-a072);
  a060=(a060*a069);
  a060=(a060*a069);
  a059=(a059*a060);
  a061=(a061-a059);
  a068=(a068*a060);
  a066=(a066-a068);
  a066=(a066*a067);
  a065=(a065*a066);
  a061=(a061-a065);
  a061=(a061*a058);
  a036=(a036*a061);
  a043=(a043*a060);
  a063=(a063*a066);
  a043=(a043+a063);
  a056=(a056*a061);
  a043=(a043+a056);
  a043=(a043*a029);
  a036=(a036-a043);
  a047=(a047*a066);
  a036=(a036+a047);
  a034=(a034*a060);
  a036=(a036-a034);
  a060=casadi_fabs(a036);
  a060=(a002<a060);
  a047=(a026<a036);
  a029=(!a047);
  a056=arg[6]? arg[6][12] : 0;
  a063=(a028*a056);
  a063=(a060?a063:0);
  a029=(a029?a063:0);
  a029=(a060?a029:0);
  a058=(!a060);
  a065=(a058?a057:0);
  a029=(a029+a065);
  a056=(a071*a056);
  a056=(a060?a056:0);
  a029=(a029-a056);
  a029=casadi_fmax(a057,a029);
  a030=(a030*a061);
  a030=(a030-a043);
  a045=(a045*a066);
  a030=(a030+a045);
  a030=(a030+a034);
  a045=casadi_fabs(a030);
  a045=(a002<a045);
  a065=(a026<a030);
  a067=(!a065);
  a068=arg[6]? arg[6][13] : 0;
  a059=(a028*a068);
  a059=(a045?a059:0);
  a067=(a067?a059:0);
  a067=(a045?a067:0);
  a069=(!a045);
  a072=(a069?a057:0);
  a067=(a067+a072);
  a046=(a041*a046);
  a073=(a073+a046);
  a068=(a073*a068);
  a068=(a045?a068:0);
  a067=(a067-a068);
  a029=casadi_fmax(a029,a067);
  a037=(a037*a061);
  a037=(a037-a043);
  a048=(a048*a066);
  a037=(a037+a048);
  a037=(a037-a034);
  a048=casadi_fabs(a037);
  a048=(a002<a048);
  a067=(a026<a037);
  a046=(!a067);
  a072=arg[6]? arg[6][14] : 0;
  a085=(a028*a072);
  a085=(a048?a085:0);
  a046=(a046?a085:0);
  a046=(a048?a046:0);
  a082=(!a048);
  a019=(a082?a057:0);
  a046=(a046+a019);
  a009=(a041*a009);
  a018=(a018+a009);
  a072=(a018*a072);
  a072=(a048?a072:0);
  a046=(a046-a072);
  a029=casadi_fmax(a029,a046);
  a038=(a038*a061);
  a038=(a038-a043);
  a049=(a049*a066);
  a038=(a038+a049);
  a038=(a038+a034);
  a049=casadi_fabs(a038);
  a049=(a002<a049);
  a046=(a026<a038);
  a009=(!a046);
  a019=arg[6]? arg[6][15] : 0;
  a025=(a028*a019);
  a025=(a049?a025:0);
  a009=(a009?a025:0);
  a009=(a049?a009:0);
  a095=(!a049);
  a022=(a095?a057:0);
  a009=(a009+a022);
  a083=(a041*a083);
  a099=(a099+a083);
  a019=(a099*a019);
  a019=(a049?a019:0);
  a009=(a009-a019);
  a029=casadi_fmax(a029,a009);
  a039=(a039*a061);
  a039=(a039-a043);
  a050=(a050*a066);
  a039=(a039+a050);
  a039=(a039-a034);
  a050=casadi_fabs(a039);
  a050=(a002<a050);
  a009=(a026<a039);
  a083=(!a009);
  a022=arg[6]? arg[6][16] : 0;
  a016=(a028*a022);
  a016=(a050?a016:0);
  a083=(a083?a016:0);
  a083=(a050?a083:0);
  a087=(!a050);
  a088=(a087?a057:0);
  a083=(a083+a088);
  a086=(a041*a086);
  a104=(a104+a086);
  a022=(a104*a022);
  a022=(a050?a022:0);
  a083=(a083-a022);
  a029=casadi_fmax(a029,a083);
  a040=(a040*a061);
  a040=(a040-a043);
  a051=(a051*a066);
  a040=(a040+a051);
  a040=(a040+a034);
  a034=casadi_fabs(a040);
  a002=(a002<a034);
  a034=(a026<a040);
  a051=(!a034);
  a066=arg[6]? arg[6][17] : 0;
  a043=(a028*a066);
  a043=(a002?a043:0);
  a051=(a051?a043:0);
  a051=(a002?a051:0);
  a061=(!a002);
  a057=(a061?a057:0);
  a051=(a051+a057);
  a041=(a041*a027);
  a020=(a020+a041);
  a066=(a020*a066);
  a066=(a002?a066:0);
  a051=(a051-a066);
  a029=casadi_fmax(a029,a051);
  a029=casadi_fmin(a029,a026);
  a076=casadi_fmax(a076,a029);
  a047=(a047?a063:0);
  a060=(a060?a047:0);
  a058=(a058?a105:0);
  a060=(a060+a058);
  a060=(a060-a056);
  a060=casadi_fmin(a105,a060);
  a065=(a065?a059:0);
  a045=(a045?a065:0);
  a069=(a069?a105:0);
  a045=(a045+a069);
  a045=(a045-a068);
  a060=casadi_fmin(a060,a045);
  a067=(a067?a085:0);
  a048=(a048?a067:0);
  a082=(a082?a105:0);
  a048=(a048+a082);
  a048=(a048-a072);
  a060=casadi_fmin(a060,a048);
  a046=(a046?a025:0);
  a049=(a049?a046:0);
  a095=(a095?a105:0);
  a049=(a049+a095);
  a049=(a049-a019);
  a060=casadi_fmin(a060,a049);
  a009=(a009?a016:0);
  a050=(a050?a009:0);
  a087=(a087?a105:0);
  a050=(a050+a087);
  a050=(a050-a022);
  a060=casadi_fmin(a060,a050);
  a034=(a034?a043:0);
  a002=(a002?a034:0);
  a061=(a061?a105:0);
  a002=(a002+a061);
  a002=(a002-a066);
  a060=casadi_fmin(a060,a002);
  a060=casadi_fmax(a060,a026);
  a076=casadi_fmin(a076,a060);
  a036=(a076*a036);
  a071=(a071+a036);
  a071=casadi_fmax(a071,a026);
  a071=casadi_fmin(a071,a028);
  a071=casadi_fmax(a071,a026);
  a036=sqrt(a071);
  a060=arg[6]? arg[6][18] : 0;
  a002=(a036*a060);
  a066=arg[6]? arg[6][19] : 0;
  a002=(a002*a066);
  a061=arg[3]? arg[3][33] : 0;
  a105=arg[3]? arg[3][31] : 0;
  a034=arg[3]? arg[3][35] : 0;
  a034=(a105*a034);
  a043=arg[6]? arg[6][20] : 0;
  a034=(a034*a043);
  a061=(a061+a034);
  a032=(a105*a032);
  a036=(a032*a036);
  a036=(a036*a060);
  a036=(a036*a043);
  a036=(a061+a036);
  a034=arg[3]? arg[3][36] : 0;
  a034=(a034*a105);
  a034=(a034*a043);
  a105=arg[3]? arg[3][37] : 0;
  a105=casadi_sq(a105);
  a071=(a071*a033);
  a071=(a105+a071);
  a071=sqrt(a071);
  a071=(a034/a071);
  a036=(a036+a071);
  a002=(a002*a036);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][0]=a002;
  a030=(a076*a030);
  a073=(a073+a030);
  a073=casadi_fmax(a073,a026);
  a073=casadi_fmin(a073,a028);
  a073=casadi_fmax(a073,a026);
  a030=sqrt(a073);
  a002=(a030*a060);
  a002=(a002*a066);
  a030=(a032*a030);
  a030=(a030*a060);
  a030=(a030*a043);
  a030=(a061+a030);
  a073=(a073*a033);
  a073=(a105+a073);
  a073=sqrt(a073);
  a073=(a034/a073);
  a030=(a030+a073);
  a002=(a002*a030);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][1]=a002;
  a037=(a076*a037);
  a018=(a018+a037);
  a018=casadi_fmax(a018,a026);
  a018=casadi_fmin(a018,a028);
  a018=casadi_fmax(a018,a026);
  a037=sqrt(a018);
  a002=(a037*a060);
  a002=(a002*a066);
  a037=(a032*a037);
  a037=(a037*a060);
  a037=(a037*a043);
  a037=(a061+a037);
  a018=(a018*a033);
  a018=(a105+a018);
  a018=sqrt(a018);
  a018=(a034/a018);
  a037=(a037+a018);
  a002=(a002*a037);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][2]=a002;
  a038=(a076*a038);
  a099=(a099+a038);
  a099=casadi_fmax(a099,a026);
  a099=casadi_fmin(a099,a028);
  a099=casadi_fmax(a099,a026);
  a038=sqrt(a099);
  a002=(a038*a060);
  a002=(a002*a066);
  a038=(a032*a038);
  a038=(a038*a060);
  a038=(a038*a043);
  a038=(a061+a038);
  a099=(a099*a033);
  a099=(a105+a099);
  a099=sqrt(a099);
  a099=(a034/a099);
  a038=(a038+a099);
  a002=(a002*a038);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][3]=a002;
  a039=(a076*a039);
  a104=(a104+a039);
  a104=casadi_fmax(a104,a026);
  a104=casadi_fmin(a104,a028);
  a104=casadi_fmax(a104,a026);
  a039=sqrt(a104);
  a002=(a039*a060);
  a002=(a002*a066);
  a039=(a032*a039);
  a039=(a039*a060);
  a039=(a039*a043);
  a039=(a061+a039);
  a104=(a104*a033);
  a104=(a105+a104);
  a104=sqrt(a104);
  a104=(a034/a104);
  a039=(a039+a104);
  a002=(a002*a039);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][4]=a002;
  a076=(a076*a040);
  a020=(a020+a076);
  a020=casadi_fmax(a020,a026);
  a020=casadi_fmin(a020,a028);
  a020=casadi_fmax(a020,a026);
  a028=sqrt(a020);
  a076=(a028*a060);
  a076=(a076*a066);
  a032=(a032*a028);
  a032=(a032*a060);
  a032=(a032*a043);
  a061=(a061+a032);
  a020=(a020*a033);
  a105=(a105+a020);
  a105=sqrt(a105);
  a034=(a034/a105);
  a061=(a061+a034);
  a076=(a076*a061);
  a076=casadi_fmax(a076,a026);
  a076=casadi_fmin(a076,a004);
  if (res[0]!=0) res[0][5]=a076;
  a076=arg[5]? arg[5][0] : 0;
  a003=(a003*a076);
  a007=(a007+a003);
  a003=arg[4]? arg[4][3] : 0;
  a004=(-a003);
  a007=casadi_fmax(a007,a004);
  a007=casadi_fmin(a007,a003);
  if (res[1]!=0) res[1][0]=a007;
  a014=(a014*a076);
  a005=(a005+a014);
  a005=casadi_fmax(a005,a004);
  a005=casadi_fmin(a005,a003);
  if (res[1]!=0) res[1][1]=a005;
  a010=(a010*a076);
  a012=(a012+a010);
  a012=casadi_fmax(a012,a004);
  a012=casadi_fmin(a012,a003);
  if (res[1]!=0) res[1][2]=a012;
  return 0;
}

int hexa_x_full_geometric_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int hexa_x_full_geometric_kernel_controller_checkout(void) {
  return 0;
}

void hexa_x_full_geometric_kernel_controller_release(int mem) {
}

void hexa_x_full_geometric_kernel_controller_incref(void) {
}

void hexa_x_full_geometric_kernel_controller_decref(void) {
}

casadi_int hexa_x_full_geometric_kernel_controller_n_in(void) { return 7;}

casadi_int hexa_x_full_geometric_kernel_controller_n_out(void) { return 2;}

casadi_real hexa_x_full_geometric_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_controller_name_in(casadi_int i) {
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

const char* hexa_x_full_geometric_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* hexa_x_full_geometric_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_x_full_geometric_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_geometric_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_geometric_kernel_controller_reciprocals:(i0[41],i1[13])->(o0[21]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  a00=36.;
  a01=arg[0]? arg[0][13] : 0;
  a02=arg[0]? arg[0][26] : 0;
  a01=(a01-a02);
  a03=arg[0]? arg[0][14] : 0;
  a03=(a03-a02);
  a04=(a01+a03);
  a05=arg[0]? arg[0][15] : 0;
  a05=(a05-a02);
  a04=(a04+a05);
  a06=arg[0]? arg[0][16] : 0;
  a06=(a06-a02);
  a04=(a04+a06);
  a07=arg[0]? arg[0][17] : 0;
  a07=(a07-a02);
  a04=(a04+a07);
  a08=arg[0]? arg[0][18] : 0;
  a08=(a08-a02);
  a04=(a04+a08);
  a02=casadi_sq(a04);
  a00=(a00+a02);
  a02=arg[0]? arg[0][25] : 0;
  a09=arg[0]? arg[0][7] : 0;
  a09=(a02-a09);
  a10=arg[0]? arg[0][8] : 0;
  a10=(a02-a10);
  a11=(a09+a10);
  a12=arg[0]? arg[0][9] : 0;
  a12=(a02-a12);
  a11=(a11+a12);
  a13=arg[0]? arg[0][10] : 0;
  a13=(a02-a13);
  a11=(a11+a13);
  a14=arg[0]? arg[0][11] : 0;
  a14=(a02-a14);
  a11=(a11+a14);
  a15=arg[0]? arg[0][12] : 0;
  a02=(a02-a15);
  a11=(a11+a02);
  a15=casadi_sq(a11);
  a00=(a00+a15);
  a00=sqrt(a00);
  a15=(1./a00);
  if (res[0]!=0) res[0][0]=a15;
  a15=arg[0]? arg[0][28] : 0;
  a16=(1./a15);
  if (res[0]!=0) res[0][1]=a16;
  a16=6.;
  a16=(a16/a00);
  a17=(a04*a16);
  a18=casadi_sq(a01);
  a19=casadi_sq(a03);
  a18=(a18+a19);
  a19=casadi_sq(a05);
  a18=(a18+a19);
  a19=casadi_sq(a06);
  a18=(a18+a19);
  a19=casadi_sq(a07);
  a18=(a18+a19);
  a19=casadi_sq(a08);
  a18=(a18+a19);
  a19=(a04/a00);
  a20=(a18*a19);
  a17=(a17+a20);
  a20=(a09*a01);
  a21=(a10*a03);
  a20=(a20+a21);
  a21=(a12*a05);
  a20=(a20+a21);
  a21=(a13*a06);
  a20=(a20+a21);
  a21=(a14*a07);
  a20=(a20+a21);
  a21=(a02*a08);
  a20=(a20+a21);
  a21=(a11/a00);
  a22=(a20*a21);
  a17=(a17+a22);
  a22=(a17*a16);
  a04=(a04-a22);
  a22=casadi_sq(a04);
  a23=(a17*a19);
  a18=(a18-a23);
  a23=casadi_sq(a18);
  a22=(a22+a23);
  a23=(a17*a21);
  a20=(a20-a23);
  a23=casadi_sq(a20);
  a22=(a22+a23);
  a23=arg[0]? arg[0][29] : 0;
  a23=(a23/a15);
  a24=(a23*a03);
  a25=(a23*a01);
  a24=(a24-a25);
  a25=(a23*a05);
  a24=(a24-a25);
  a25=(a23*a06);
  a24=(a24+a25);
  a25=(a23*a07);
  a24=(a24-a25);
  a25=(a23*a08);
  a24=(a24+a25);
  a25=casadi_sq(a24);
  a22=(a22+a25);
  a22=sqrt(a22);
  a25=(1./a22);
  if (res[0]!=0) res[0][2]=a25;
  a25=(a11*a16);
  a26=(a01*a09);
  a27=(a03*a10);
  a26=(a26+a27);
  a27=(a05*a12);
  a26=(a26+a27);
  a27=(a06*a13);
  a26=(a26+a27);
  a27=(a07*a14);
  a26=(a26+a27);
  a27=(a08*a02);
  a26=(a26+a27);
  a27=(a26*a19);
  a25=(a25+a27);
  a27=casadi_sq(a09);
  a28=casadi_sq(a10);
  a27=(a27+a28);
  a28=casadi_sq(a12);
  a27=(a27+a28);
  a28=casadi_sq(a13);
  a27=(a27+a28);
  a28=casadi_sq(a14);
  a27=(a27+a28);
  a28=casadi_sq(a02);
  a27=(a27+a28);
  a28=(a27*a21);
  a25=(a25+a28);
  a28=(a25*a16);
  a11=(a11-a28);
  a04=(a04/a22);
  a28=(a11*a04);
  a29=(a25*a19);
  a26=(a26-a29);
  a18=(a18/a22);
  a29=(a26*a18);
  a28=(a28+a29);
  a29=(a25*a21);
  a27=(a27-a29);
  a20=(a20/a22);
  a29=(a27*a20);
  a28=(a28+a29);
  a29=(a23*a10);
  a30=(a23*a09);
  a29=(a29-a30);
  a30=(a23*a12);
  a29=(a29-a30);
  a30=(a23*a13);
  a29=(a29+a30);
  a30=(a23*a14);
  a29=(a29-a30);
  a30=(a23*a02);
  a29=(a29+a30);
  a24=(a24/a22);
  a30=(a29*a24);
  a28=(a28+a30);
  a30=(a28*a04);
  a11=(a11-a30);
  a30=casadi_sq(a11);
  a31=(a28*a18);
  a26=(a26-a31);
  a31=casadi_sq(a26);
  a30=(a30+a31);
  a31=(a28*a20);
  a27=(a27-a31);
  a31=casadi_sq(a27);
  a30=(a30+a31);
  a31=(a28*a24);
  a29=(a29-a31);
  a31=casadi_sq(a29);
  a30=(a30+a31);
  a30=sqrt(a30);
  a31=(1./a30);
  if (res[0]!=0) res[0][3]=a31;
  a31=(a03*a23);
  a32=(a01*a23);
  a31=(a31-a32);
  a32=(a05*a23);
  a31=(a31-a32);
  a32=(a06*a23);
  a31=(a31+a32);
  a32=(a07*a23);
  a31=(a31-a32);
  a32=(a08*a23);
  a31=(a31+a32);
  a32=(a31*a19);
  a33=(a10*a23);
  a34=(a09*a23);
  a33=(a33-a34);
  a34=(a12*a23);
  a33=(a33-a34);
  a34=(a13*a23);
  a33=(a33+a34);
  a34=(a14*a23);
  a33=(a33-a34);
  a34=(a02*a23);
  a33=(a33+a34);
  a34=(a33*a21);
  a32=(a32+a34);
  a34=(a32*a16);
  a19=(a32*a19);
  a31=(a31-a19);
  a19=(a31*a18);
  a35=(a34*a04);
  a19=(a19-a35);
  a21=(a32*a21);
  a33=(a33-a21);
  a21=(a33*a20);
  a19=(a19+a21);
  a21=3.;
  a35=casadi_sq(a23);
  a21=(a21*a35);
  a21=(a21+a35);
  a21=(a21+a35);
  a21=(a21+a35);
  a35=(a21*a24);
  a19=(a19+a35);
  a35=(a19*a04);
  a34=(a34+a35);
  a18=(a19*a18);
  a31=(a31-a18);
  a26=(a26/a30);
  a18=(a31*a26);
  a11=(a11/a30);
  a35=(a34*a11);
  a18=(a18-a35);
  a20=(a19*a20);
  a33=(a33-a20);
  a27=(a27/a30);
  a20=(a33*a27);
  a18=(a18+a20);
  a20=(a19*a24);
  a21=(a21-a20);
  a29=(a29/a30);
  a20=(a21*a29);
  a18=(a18+a20);
  a20=(a18*a11);
  a34=(a34+a20);
  a20=casadi_sq(a34);
  a26=(a18*a26);
  a31=(a31-a26);
  a31=casadi_sq(a31);
  a20=(a20+a31);
  a27=(a18*a27);
  a33=(a33-a27);
  a33=casadi_sq(a33);
  a20=(a20+a33);
  a33=(a18*a29);
  a21=(a21-a33);
  a33=casadi_sq(a21);
  a20=(a20+a33);
  a20=sqrt(a20);
  a33=(1./a20);
  if (res[0]!=0) res[0][4]=a33;
  a33=arg[1]? arg[1][12] : 0;
  a33=(1./a33);
  if (res[0]!=0) res[0][5]=a33;
  a34=(a34/a20);
  a34=(a34/a20);
  a33=(a32*a34);
  a16=(a16+a33);
  a33=(a18*a34);
  a11=(a11+a33);
  a11=(a11/a30);
  a33=(a25*a11);
  a16=(a16-a33);
  a33=(a19*a34);
  a04=(a04+a33);
  a33=(a28*a11);
  a04=(a04-a33);
  a04=(a04/a22);
  a33=(a17*a04);
  a16=(a16-a33);
  a16=(a16/a00);
  a33=(a01*a04);
  a33=(a16+a33);
  a27=(a09*a11);
  a33=(a33+a27);
  a34=(a23*a34);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][6]=a33;
  a33=(a03*a04);
  a33=(a16+a33);
  a27=(a10*a11);
  a33=(a33+a27);
  a33=(a33-a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][7]=a33;
  a33=(a05*a04);
  a33=(a16+a33);
  a27=(a12*a11);
  a33=(a33+a27);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][8]=a33;
  a33=(a06*a04);
  a33=(a16+a33);
  a27=(a13*a11);
  a33=(a33+a27);
  a33=(a33-a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][9]=a33;
  a33=(a07*a04);
  a33=(a16+a33);
  a27=(a14*a11);
  a33=(a33+a27);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][10]=a33;
  a04=(a08*a04);
  a16=(a16+a04);
  a11=(a02*a11);
  a16=(a16+a11);
  a16=(a16-a34);
  a16=(1./a16);
  if (res[0]!=0) res[0][11]=a16;
  a21=(a21/a20);
  a21=(a21/a20);
  a19=(a19*a21);
  a24=(a24-a19);
  a18=(a18*a21);
  a29=(a29-a18);
  a29=(a29/a30);
  a28=(a28*a29);
  a24=(a24-a28);
  a24=(a24/a22);
  a01=(a01*a24);
  a32=(a32*a21);
  a25=(a25*a29);
  a32=(a32+a25);
  a17=(a17*a24);
  a32=(a32+a17);
  a32=(a32/a00);
  a01=(a01-a32);
  a09=(a09*a29);
  a01=(a01+a09);
  a23=(a23*a21);
  a01=(a01-a23);
  a01=(1./a01);
  if (res[0]!=0) res[0][12]=a01;
  a03=(a03*a24);
  a03=(a03-a32);
  a10=(a10*a29);
  a03=(a03+a10);
  a03=(a03+a23);
  a03=(1./a03);
  if (res[0]!=0) res[0][13]=a03;
  a05=(a05*a24);
  a05=(a05-a32);
  a12=(a12*a29);
  a05=(a05+a12);
  a05=(a05-a23);
  a05=(1./a05);
  if (res[0]!=0) res[0][14]=a05;
  a06=(a06*a24);
  a06=(a06-a32);
  a13=(a13*a29);
  a06=(a06+a13);
  a06=(a06+a23);
  a06=(1./a06);
  if (res[0]!=0) res[0][15]=a06;
  a07=(a07*a24);
  a07=(a07-a32);
  a14=(a14*a29);
  a07=(a07+a14);
  a07=(a07-a23);
  a07=(1./a07);
  if (res[0]!=0) res[0][16]=a07;
  a08=(a08*a24);
  a08=(a08-a32);
  a02=(a02*a29);
  a08=(a08+a02);
  a08=(a08+a23);
  a08=(1./a08);
  if (res[0]!=0) res[0][17]=a08;
  a15=sqrt(a15);
  a15=(1./a15);
  if (res[0]!=0) res[0][18]=a15;
  a15=arg[0]? arg[0][38] : 0;
  a15=(1./a15);
  if (res[0]!=0) res[0][19]=a15;
  a15=arg[0]? arg[0][34] : 0;
  a15=(1./a15);
  if (res[0]!=0) res[0][20]=a15;
  return 0;
}

int hexa_x_full_geometric_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void hexa_x_full_geometric_kernel_controller_reciprocals_release(int mem) {
}

void hexa_x_full_geometric_kernel_controller_reciprocals_incref(void) {
}

void hexa_x_full_geometric_kernel_controller_reciprocals_decref(void) {
}

casadi_int hexa_x_full_geometric_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int hexa_x_full_geometric_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real hexa_x_full_geometric_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int hexa_x_full_geometric_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_geometric_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_geometric_kernel_ground:(x[31])->(x_ground[31]) */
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
  return 0;
}

int hexa_x_full_geometric_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_ground_checkout(void) {
  return 0;
}

void hexa_x_full_geometric_kernel_ground_release(int mem) {
}

void hexa_x_full_geometric_kernel_ground_incref(void) {
}

void hexa_x_full_geometric_kernel_ground_decref(void) {
}

casadi_int hexa_x_full_geometric_kernel_ground_n_in(void) { return 1;}

casadi_int hexa_x_full_geometric_kernel_ground_n_out(void) { return 1;}

casadi_real hexa_x_full_geometric_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_x_full_geometric_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_geometric_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_geometric_kernel_dynamics_setup:(i0[41])->(o0[33]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[0]? arg[0][25] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][27] : 0;
  a05=(a03*a04);
  a00=(a00+a05);
  if (res[0]!=0) res[0][0]=a00;
  a05=arg[0]? arg[0][1] : 0;
  a06=casadi_sq(a04);
  a07=arg[0]? arg[0][26] : 0;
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
  a04=arg[0]? arg[0][37] : 0;
  a04=casadi_sq(a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[0]? arg[0][3] : 0;
  a10=(a10+a08);
  a10=(a02*a10);
  a04=(a04-a10);
  if (res[0]!=0) res[0][7]=a04;
  a10=6.;
  a08=arg[0]? arg[0][30] : 0;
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
  a01=(a01-a10);
  if (res[0]!=0) res[0][14]=a01;
  a01=(a06*a05);
  a10=(a00*a09);
  a01=(a01-a10);
  if (res[0]!=0) res[0][15]=a01;
  a01=arg[0]? arg[0][13] : 0;
  a01=(a01-a07);
  if (res[0]!=0) res[0][16]=a01;
  a01=arg[0]? arg[0][14] : 0;
  a01=(a01-a07);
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
  a01=(a06*a09);
  a07=(a00*a03);
  a01=(a01-a07);
  if (res[0]!=0) res[0][22]=a01;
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
  if (res[0]!=0) res[0][23]=a01;
  a00=(a00*a06);
  a09=(a09*a04);
  a00=(a00-a09);
  if (res[0]!=0) res[0][24]=a00;
  a05=(a05*a04);
  a05=(a05-a07);
  if (res[0]!=0) res[0][25]=a05;
  a03=(a03*a04);
  a03=(a03-a12);
  if (res[0]!=0) res[0][26]=a03;
  a03=arg[0]? arg[0][40] : 0;
  a03=(a03*a02);
  if (res[0]!=0) res[0][27]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][28]=a01;
  a02=(1./a02);
  if (res[0]!=0) res[0][29]=a02;
  a08=(1./a08);
  if (res[0]!=0) res[0][30]=a08;
  a08=arg[0]? arg[0][32] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][31]=a08;
  a08=arg[0]? arg[0][39] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][32]=a08;
  return 0;
}

int hexa_x_full_geometric_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void hexa_x_full_geometric_kernel_dynamics_setup_release(int mem) {
}

void hexa_x_full_geometric_kernel_dynamics_setup_incref(void) {
}

void hexa_x_full_geometric_kernel_dynamics_setup_decref(void) {
}

casadi_int hexa_x_full_geometric_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int hexa_x_full_geometric_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real hexa_x_full_geometric_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int hexa_x_full_geometric_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_geometric_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_full_geometric_kernel_controller_setup:(i0[41],i1[13],i2)->(o0[137]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][40] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][0]=a02;
  a02=1.0000000000000001e-01;
  a02=(a02*a00);
  a02=(a02*a01);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[1]? arg[1][10] : 0;
  a02=tan(a02);
  if (res[0]!=0) res[0][2]=a02;
  a02=6.;
  a01=arg[1]? arg[1][12] : 0;
  a03=(a02*a01);
  if (res[0]!=0) res[0][3]=a03;
  a03=36.;
  a04=arg[0]? arg[0][13] : 0;
  a05=arg[0]? arg[0][26] : 0;
  a04=(a04-a05);
  a06=arg[0]? arg[0][14] : 0;
  a06=(a06-a05);
  a07=(a04+a06);
  a08=arg[0]? arg[0][15] : 0;
  a08=(a08-a05);
  a07=(a07+a08);
  a09=arg[0]? arg[0][16] : 0;
  a09=(a09-a05);
  a07=(a07+a09);
  a10=arg[0]? arg[0][17] : 0;
  a10=(a10-a05);
  a07=(a07+a10);
  a11=arg[0]? arg[0][18] : 0;
  a11=(a11-a05);
  a07=(a07+a11);
  a12=casadi_sq(a07);
  a03=(a03+a12);
  a12=arg[0]? arg[0][25] : 0;
  a13=arg[0]? arg[0][7] : 0;
  a13=(a12-a13);
  a14=arg[0]? arg[0][8] : 0;
  a14=(a12-a14);
  a15=(a13+a14);
  a16=arg[0]? arg[0][9] : 0;
  a16=(a12-a16);
  a15=(a15+a16);
  a17=arg[0]? arg[0][10] : 0;
  a17=(a12-a17);
  a15=(a15+a17);
  a18=arg[0]? arg[0][11] : 0;
  a18=(a12-a18);
  a15=(a15+a18);
  a19=arg[0]? arg[0][12] : 0;
  a19=(a12-a19);
  a15=(a15+a19);
  a20=casadi_sq(a15);
  a03=(a03+a20);
  a03=sqrt(a03);
  a02=(a02/a03);
  a20=arg[0]? arg[0][29] : 0;
  a21=arg[0]? arg[0][28] : 0;
  a22=(a20/a21);
  a23=(a06*a22);
  a24=(a04*a22);
  a23=(a23-a24);
  a24=(a08*a22);
  a23=(a23-a24);
  a24=(a09*a22);
  a23=(a23+a24);
  a24=(a10*a22);
  a23=(a23-a24);
  a24=(a11*a22);
  a23=(a23+a24);
  a24=(a07/a03);
  a25=(a23*a24);
  a26=(a14*a22);
  a27=(a13*a22);
  a26=(a26-a27);
  a27=(a16*a22);
  a26=(a26-a27);
  a27=(a17*a22);
  a26=(a26+a27);
  a27=(a18*a22);
  a26=(a26-a27);
  a27=(a19*a22);
  a26=(a26+a27);
  a27=(a15/a03);
  a28=(a26*a27);
  a25=(a25+a28);
  a28=(a25*a02);
  a29=(a25*a24);
  a23=(a23-a29);
  a29=casadi_sq(a04);
  a30=casadi_sq(a06);
  a29=(a29+a30);
  a30=casadi_sq(a08);
  a29=(a29+a30);
  a30=casadi_sq(a09);
  a29=(a29+a30);
  a30=casadi_sq(a10);
  a29=(a29+a30);
  a30=casadi_sq(a11);
  a29=(a29+a30);
  a30=(a07*a02);
  a31=(a29*a24);
  a30=(a30+a31);
  a31=(a13*a04);
  a32=(a14*a06);
  a31=(a31+a32);
  a32=(a16*a08);
  a31=(a31+a32);
  a32=(a17*a09);
  a31=(a31+a32);
  a32=(a18*a10);
  a31=(a31+a32);
  a32=(a19*a11);
  a31=(a31+a32);
  a32=(a31*a27);
  a30=(a30+a32);
  a32=(a30*a24);
  a29=(a29-a32);
  a32=(a30*a02);
  a07=(a07-a32);
  a32=casadi_sq(a07);
  a33=casadi_sq(a29);
  a32=(a32+a33);
  a33=(a30*a27);
  a31=(a31-a33);
  a33=casadi_sq(a31);
  a32=(a32+a33);
  a33=(a22*a06);
  a34=(a22*a04);
  a33=(a33-a34);
  a34=(a22*a08);
  a33=(a33-a34);
  a34=(a22*a09);
  a33=(a33+a34);
  a34=(a22*a10);
  a33=(a33-a34);
  a34=(a22*a11);
  a33=(a33+a34);
  a34=casadi_sq(a33);
  a32=(a32+a34);
  a32=sqrt(a32);
  a29=(a29/a32);
  a34=(a23*a29);
  a07=(a07/a32);
  a35=(a28*a07);
  a34=(a34-a35);
  a35=(a25*a27);
  a26=(a26-a35);
  a31=(a31/a32);
  a35=(a26*a31);
  a34=(a34+a35);
  a35=3.;
  a36=casadi_sq(a22);
  a35=(a35*a36);
  a35=(a35+a36);
  a35=(a35+a36);
  a35=(a35+a36);
  a33=(a33/a32);
  a36=(a35*a33);
  a34=(a34+a36);
  a36=(a34*a07);
  a28=(a28+a36);
  a36=(a34*a29);
  a23=(a23-a36);
  a36=(a04*a13);
  a37=(a06*a14);
  a36=(a36+a37);
  a37=(a08*a16);
  a36=(a36+a37);
  a37=(a09*a17);
  a36=(a36+a37);
  a37=(a10*a18);
  a36=(a36+a37);
  a37=(a11*a19);
  a36=(a36+a37);
  a37=(a15*a02);
  a38=(a36*a24);
  a37=(a37+a38);
  a38=casadi_sq(a13);
  a39=casadi_sq(a14);
  a38=(a38+a39);
  a39=casadi_sq(a16);
  a38=(a38+a39);
  a39=casadi_sq(a17);
  a38=(a38+a39);
  a39=casadi_sq(a18);
  a38=(a38+a39);
  a39=casadi_sq(a19);
  a38=(a38+a39);
  a39=(a38*a27);
  a37=(a37+a39);
  a39=(a37*a24);
  a36=(a36-a39);
  a39=(a37*a02);
  a15=(a15-a39);
  a39=(a15*a07);
  a40=(a36*a29);
  a39=(a39+a40);
  a40=(a37*a27);
  a38=(a38-a40);
  a40=(a38*a31);
  a39=(a39+a40);
  a40=(a22*a14);
  a41=(a22*a13);
  a40=(a40-a41);
  a41=(a22*a16);
  a40=(a40-a41);
  a41=(a22*a17);
  a40=(a40+a41);
  a41=(a22*a18);
  a40=(a40-a41);
  a41=(a22*a19);
  a40=(a40+a41);
  a41=(a40*a33);
  a39=(a39+a41);
  a41=(a39*a29);
  a36=(a36-a41);
  a41=(a39*a07);
  a15=(a15-a41);
  a41=casadi_sq(a15);
  a42=casadi_sq(a36);
  a41=(a41+a42);
  a42=(a39*a31);
  a38=(a38-a42);
  a42=casadi_sq(a38);
  a41=(a41+a42);
  a42=(a39*a33);
  a40=(a40-a42);
  a42=casadi_sq(a40);
  a41=(a41+a42);
  a41=sqrt(a41);
  a36=(a36/a41);
  a42=(a23*a36);
  a15=(a15/a41);
  a43=(a28*a15);
  a42=(a42-a43);
  a43=(a34*a31);
  a26=(a26-a43);
  a38=(a38/a41);
  a43=(a26*a38);
  a42=(a42+a43);
  a43=(a34*a33);
  a35=(a35-a43);
  a40=(a40/a41);
  a43=(a35*a40);
  a42=(a42+a43);
  a43=(a42*a15);
  a28=(a28+a43);
  a43=casadi_sq(a28);
  a44=(a42*a36);
  a23=(a23-a44);
  a44=casadi_sq(a23);
  a43=(a43+a44);
  a44=(a42*a38);
  a26=(a26-a44);
  a44=casadi_sq(a26);
  a43=(a43+a44);
  a44=(a42*a40);
  a35=(a35-a44);
  a44=casadi_sq(a35);
  a43=(a43+a44);
  a43=sqrt(a43);
  a28=(a28/a43);
  a28=(a28/a43);
  a44=(a25*a28);
  a02=(a02+a44);
  a44=(a42*a28);
  a15=(a15+a44);
  a15=(a15/a41);
  a44=(a37*a15);
  a02=(a02-a44);
  a44=(a34*a28);
  a07=(a07+a44);
  a44=(a39*a15);
  a07=(a07-a44);
  a07=(a07/a32);
  a44=(a30*a07);
  a02=(a02-a44);
  a02=(a02/a03);
  a44=(a04*a07);
  a44=(a02+a44);
  a45=(a13*a15);
  a44=(a44+a45);
  a28=(a22*a28);
  a44=(a44+a28);
  if (res[0]!=0) res[0][4]=a44;
  a45=arg[0]? arg[0][5] : 0;
  a46=arg[0]? arg[0][27] : 0;
  a47=(a46*a12);
  a47=(a00*a47);
  a47=(a45+a47);
  if (res[0]!=0) res[0][5]=a47;
  a47=arg[0]? arg[0][6] : 0;
  a48=(a46*a05);
  a48=(a00*a48);
  a48=(a47+a48);
  if (res[0]!=0) res[0][6]=a48;
  a48=arg[0]? arg[0][3] : 0;
  a49=casadi_sq(a12);
  a50=casadi_sq(a05);
  a51=(a49+a50);
  a52=(a00*a51);
  a48=(a48-a52);
  if (res[0]!=0) res[0][7]=a48;
  a48=arg[0]? arg[0][4] : 0;
  a52=(a05*a12);
  a52=(a00*a52);
  a52=(a48+a52);
  if (res[0]!=0) res[0][8]=a52;
  a52=arg[0]? arg[0][2] : 0;
  a53=casadi_sq(a46);
  a51=(a51+a53);
  a50=(a51-a50);
  a50=(a00*a50);
  a52=(a52-a50);
  if (res[0]!=0) res[0][9]=a52;
  a52=(a05*a46);
  a52=(a00*a52);
  a47=(a47+a52);
  if (res[0]!=0) res[0][10]=a47;
  if (res[0]!=0) res[0][11]=a24;
  a24=arg[0]? arg[0][1] : 0;
  a51=(a51-a49);
  a51=(a00*a51);
  a24=(a24-a51);
  if (res[0]!=0) res[0][12]=a24;
  a05=(a12*a05);
  a05=(a00*a05);
  a48=(a48+a05);
  if (res[0]!=0) res[0][13]=a48;
  a12=(a12*a46);
  a00=(a00*a12);
  a45=(a45+a00);
  if (res[0]!=0) res[0][14]=a45;
  if (res[0]!=0) res[0][15]=a27;
  a23=(a23/a43);
  if (res[0]!=0) res[0][16]=a23;
  a26=(a26/a43);
  if (res[0]!=0) res[0][17]=a26;
  if (res[0]!=0) res[0][18]=a43;
  if (res[0]!=0) res[0][19]=a25;
  if (res[0]!=0) res[0][20]=a36;
  if (res[0]!=0) res[0][21]=a38;
  if (res[0]!=0) res[0][22]=a42;
  if (res[0]!=0) res[0][23]=a41;
  if (res[0]!=0) res[0][24]=a37;
  if (res[0]!=0) res[0][25]=a29;
  if (res[0]!=0) res[0][26]=a31;
  if (res[0]!=0) res[0][27]=a34;
  if (res[0]!=0) res[0][28]=a39;
  if (res[0]!=0) res[0][29]=a32;
  if (res[0]!=0) res[0][30]=a30;
  if (res[0]!=0) res[0][31]=a03;
  if (res[0]!=0) res[0][32]=a04;
  if (res[0]!=0) res[0][33]=a13;
  if (res[0]!=0) res[0][34]=a22;
  a31=9.9999999999999998e-13;
  a29=casadi_fmax(a44,a31);
  if (res[0]!=0) res[0][35]=a29;
  if (res[0]!=0) res[0][36]=a06;
  if (res[0]!=0) res[0][37]=a14;
  a38=(a06*a07);
  a38=(a02+a38);
  a36=(a14*a15);
  a38=(a38+a36);
  a38=(a38-a28);
  a36=casadi_fmax(a38,a31);
  if (res[0]!=0) res[0][38]=a36;
  if (res[0]!=0) res[0][39]=a08;
  if (res[0]!=0) res[0][40]=a16;
  a26=(a08*a07);
  a26=(a02+a26);
  a23=(a16*a15);
  a26=(a26+a23);
  a26=(a26+a28);
  a23=casadi_fmax(a26,a31);
  if (res[0]!=0) res[0][41]=a23;
  if (res[0]!=0) res[0][42]=a09;
  if (res[0]!=0) res[0][43]=a17;
  a27=(a09*a07);
  a27=(a02+a27);
  a45=(a17*a15);
  a27=(a27+a45);
  a27=(a27-a28);
  a45=casadi_fmax(a27,a31);
  if (res[0]!=0) res[0][44]=a45;
  if (res[0]!=0) res[0][45]=a10;
  if (res[0]!=0) res[0][46]=a18;
  a00=(a10*a07);
  a00=(a02+a00);
  a12=(a18*a15);
  a00=(a00+a12);
  a00=(a00+a28);
  a12=casadi_fmax(a00,a31);
  if (res[0]!=0) res[0][47]=a12;
  if (res[0]!=0) res[0][48]=a11;
  if (res[0]!=0) res[0][49]=a19;
  a07=(a11*a07);
  a02=(a02+a07);
  a15=(a19*a15);
  a02=(a02+a15);
  a02=(a02-a28);
  a28=casadi_fmax(a02,a31);
  if (res[0]!=0) res[0][50]=a28;
  a15=(a29/a01);
  if (res[0]!=0) res[0][51]=a15;
  a15=(a36/a01);
  if (res[0]!=0) res[0][52]=a15;
  a15=(a23/a01);
  if (res[0]!=0) res[0][53]=a15;
  a15=(a45/a01);
  if (res[0]!=0) res[0][54]=a15;
  a15=(a12/a01);
  if (res[0]!=0) res[0][55]=a15;
  a15=(a28/a01);
  if (res[0]!=0) res[0][56]=a15;
  a15=casadi_fabs(a44);
  a15=(a31<a15);
  if (res[0]!=0) res[0][57]=a15;
  a07=0.;
  a46=(a07<a44);
  a48=(!a46);
  a05=(a01/a44);
  a05=(a15?a05:0);
  a48=(a48?a05:0);
  a48=(a15?a48:0);
  a24=(!a15);
  a51=-1.0000000000000000e+30;
  a49=(a24?a51:0);
  a48=(a48+a49);
  if (res[0]!=0) res[0][58]=a48;
  if (res[0]!=0) res[0][59]=a38;
  a48=casadi_fabs(a38);
  a48=(a31<a48);
  if (res[0]!=0) res[0][60]=a48;
  a49=(a07<a38);
  a47=(!a49);
  a52=(a01/a38);
  a52=(a48?a52:0);
  a47=(a47?a52:0);
  a47=(a48?a47:0);
  a50=(!a48);
  a53=(a50?a51:0);
  a47=(a47+a53);
  if (res[0]!=0) res[0][61]=a47;
  if (res[0]!=0) res[0][62]=a26;
  a47=casadi_fabs(a26);
  a47=(a31<a47);
  if (res[0]!=0) res[0][63]=a47;
  a53=(a07<a26);
  a54=(!a53);
  a55=(a01/a26);
  a55=(a47?a55:0);
  a54=(a54?a55:0);
  a54=(a47?a54:0);
  a56=(!a47);
  a57=(a56?a51:0);
  a54=(a54+a57);
  if (res[0]!=0) res[0][64]=a54;
  if (res[0]!=0) res[0][65]=a27;
  a54=casadi_fabs(a27);
  a54=(a31<a54);
  if (res[0]!=0) res[0][66]=a54;
  a57=(a07<a27);
  a58=(!a57);
  a59=(a01/a27);
  a59=(a54?a59:0);
  a58=(a58?a59:0);
  a58=(a54?a58:0);
  a60=(!a54);
  a61=(a60?a51:0);
  a58=(a58+a61);
  if (res[0]!=0) res[0][67]=a58;
  if (res[0]!=0) res[0][68]=a00;
  a58=casadi_fabs(a00);
  a58=(a31<a58);
  if (res[0]!=0) res[0][69]=a58;
  a61=(a07<a00);
  a62=(!a61);
  a63=(a01/a00);
  a63=(a58?a63:0);
  a62=(a62?a63:0);
  a62=(a58?a62:0);
  a64=(!a58);
  a65=(a64?a51:0);
  a62=(a62+a65);
  if (res[0]!=0) res[0][70]=a62;
  if (res[0]!=0) res[0][71]=a02;
  a62=casadi_fabs(a02);
  a62=(a31<a62);
  if (res[0]!=0) res[0][72]=a62;
  a65=(a07<a02);
  a66=(!a65);
  a67=(a01/a02);
  a67=(a62?a67:0);
  a66=(a66?a67:0);
  a66=(a62?a66:0);
  a68=(!a62);
  a69=(a68?a51:0);
  a66=(a66+a69);
  if (res[0]!=0) res[0][73]=a66;
  a46=(a46?a05:0);
  a15=(a15?a46:0);
  a46=1.0000000000000000e+30;
  a24=(a24?a46:0);
  a15=(a15+a24);
  if (res[0]!=0) res[0][74]=a15;
  a49=(a49?a52:0);
  a48=(a48?a49:0);
  a50=(a50?a46:0);
  a48=(a48+a50);
  if (res[0]!=0) res[0][75]=a48;
  a53=(a53?a55:0);
  a47=(a47?a53:0);
  a56=(a56?a46:0);
  a47=(a47+a56);
  if (res[0]!=0) res[0][76]=a47;
  a57=(a57?a59:0);
  a54=(a54?a57:0);
  a60=(a60?a46:0);
  a54=(a54+a60);
  if (res[0]!=0) res[0][77]=a54;
  a61=(a61?a63:0);
  a58=(a58?a61:0);
  a64=(a64?a46:0);
  a58=(a58+a64);
  if (res[0]!=0) res[0][78]=a58;
  a65=(a65?a67:0);
  a62=(a62?a65:0);
  a68=(a68?a46:0);
  a62=(a62+a68);
  if (res[0]!=0) res[0][79]=a62;
  a62=arg[1]? arg[1][11] : 0;
  a62=(-a62);
  if (res[0]!=0) res[0][80]=a62;
  a35=(a35/a43);
  a35=(a35/a43);
  a34=(a34*a35);
  a33=(a33-a34);
  a42=(a42*a35);
  a40=(a40-a42);
  a40=(a40/a41);
  a39=(a39*a40);
  a33=(a33-a39);
  a33=(a33/a32);
  a04=(a04*a33);
  a25=(a25*a35);
  a37=(a37*a40);
  a25=(a25+a37);
  a30=(a30*a33);
  a25=(a25+a30);
  a25=(a25/a03);
  a04=(a04-a25);
  a13=(a13*a40);
  a04=(a04+a13);
  a22=(a22*a35);
  a04=(a04-a22);
  if (res[0]!=0) res[0][81]=a04;
  a35=casadi_fabs(a04);
  a35=(a31<a35);
  if (res[0]!=0) res[0][82]=a35;
  a13=(a07<a04);
  a30=(!a13);
  a37=(a01/a04);
  a37=(a35?a37:0);
  a30=(a30?a37:0);
  a30=(a35?a30:0);
  a39=(!a35);
  a42=(a39?a51:0);
  a30=(a30+a42);
  if (res[0]!=0) res[0][83]=a30;
  a06=(a06*a33);
  a06=(a06-a25);
  a14=(a14*a40);
  a06=(a06+a14);
  a06=(a06+a22);
  if (res[0]!=0) res[0][84]=a06;
  a14=casadi_fabs(a06);
  a14=(a31<a14);
  if (res[0]!=0) res[0][85]=a14;
  a30=(a07<a06);
  a42=(!a30);
  a34=(a01/a06);
  a34=(a14?a34:0);
  a42=(a42?a34:0);
  a42=(a14?a42:0);
  a62=(!a14);
  a68=(a62?a51:0);
  a42=(a42+a68);
  if (res[0]!=0) res[0][86]=a42;
  a08=(a08*a33);
  a08=(a08-a25);
  a16=(a16*a40);
  a08=(a08+a16);
  a08=(a08-a22);
  if (res[0]!=0) res[0][87]=a08;
  a16=casadi_fabs(a08);
  a16=(a31<a16);
  if (res[0]!=0) res[0][88]=a16;
  a42=(a07<a08);
  a68=(!a42);
  a65=(a01/a08);
  a65=(a16?a65:0);
  a68=(a68?a65:0);
  a68=(a16?a68:0);
  a67=(!a16);
  a58=(a67?a51:0);
  a68=(a68+a58);
  if (res[0]!=0) res[0][89]=a68;
  a09=(a09*a33);
  a09=(a09-a25);
  a17=(a17*a40);
  a09=(a09+a17);
  a09=(a09+a22);
  if (res[0]!=0) res[0][90]=a09;
  a17=casadi_fabs(a09);
  a17=(a31<a17);
  if (res[0]!=0) res[0][91]=a17;
  a68=(a07<a09);
  a58=(!a68);
  a64=(a01/a09);
  a64=(a17?a64:0);
  a58=(a58?a64:0);
  a58=(a17?a58:0);
  a61=(!a17);
  a63=(a61?a51:0);
  a58=(a58+a63);
  if (res[0]!=0) res[0][92]=a58;
  a10=(a10*a33);
  a10=(a10-a25);
  a18=(a18*a40);
  a10=(a10+a18);
  a10=(a10-a22);
  if (res[0]!=0) res[0][93]=a10;
  a18=casadi_fabs(a10);
  a18=(a31<a18);
  if (res[0]!=0) res[0][94]=a18;
  a58=(a07<a10);
  a63=(!a58);
  a54=(a01/a10);
  a54=(a18?a54:0);
  a63=(a63?a54:0);
  a63=(a18?a63:0);
  a60=(!a18);
  a57=(a60?a51:0);
  a63=(a63+a57);
  if (res[0]!=0) res[0][95]=a63;
  a11=(a11*a33);
  a11=(a11-a25);
  a19=(a19*a40);
  a11=(a11+a19);
  a11=(a11+a22);
  if (res[0]!=0) res[0][96]=a11;
  a22=casadi_fabs(a11);
  a31=(a31<a22);
  if (res[0]!=0) res[0][97]=a31;
  a07=(a07<a11);
  a22=(!a07);
  a01=(a01/a11);
  a01=(a31?a01:0);
  a22=(a22?a01:0);
  a22=(a31?a22:0);
  a19=(!a31);
  a51=(a19?a51:0);
  a22=(a22+a51);
  if (res[0]!=0) res[0][98]=a22;
  a13=(a13?a37:0);
  a35=(a35?a13:0);
  a39=(a39?a46:0);
  a35=(a35+a39);
  if (res[0]!=0) res[0][99]=a35;
  a30=(a30?a34:0);
  a14=(a14?a30:0);
  a62=(a62?a46:0);
  a14=(a14+a62);
  if (res[0]!=0) res[0][100]=a14;
  a42=(a42?a65:0);
  a16=(a16?a42:0);
  a67=(a67?a46:0);
  a16=(a16+a67);
  if (res[0]!=0) res[0][101]=a16;
  a68=(a68?a64:0);
  a17=(a17?a68:0);
  a61=(a61?a46:0);
  a17=(a17+a61);
  if (res[0]!=0) res[0][102]=a17;
  a58=(a58?a54:0);
  a18=(a18?a58:0);
  a60=(a60?a46:0);
  a18=(a18+a60);
  if (res[0]!=0) res[0][103]=a18;
  a07=(a07?a01:0);
  a31=(a31?a07:0);
  a19=(a19?a46:0);
  a31=(a31+a19);
  if (res[0]!=0) res[0][104]=a31;
  a31=sqrt(a21);
  if (res[0]!=0) res[0][105]=a31;
  a19=arg[0]? arg[0][31] : 0;
  a20=(a19*a20);
  if (res[0]!=0) res[0][106]=a20;
  a20=arg[0]? arg[0][33] : 0;
  a46=arg[0]? arg[0][35] : 0;
  a46=(a19*a46);
  a07=arg[0]? arg[0][34] : 0;
  a46=(a46/a07);
  a20=(a20+a46);
  if (res[0]!=0) res[0][107]=a20;
  a20=arg[0]? arg[0][37] : 0;
  a20=casadi_sq(a20);
  if (res[0]!=0) res[0][108]=a20;
  a20=arg[0]? arg[0][36] : 0;
  a20=(a20*a19);
  a20=(a20/a07);
  if (res[0]!=0) res[0][109]=a20;
  a20=arg[1]? arg[1][3] : 0;
  a20=(-a20);
  if (res[0]!=0) res[0][110]=a20;
  a43=(1./a43);
  if (res[0]!=0) res[0][111]=a43;
  a41=(1./a41);
  if (res[0]!=0) res[0][112]=a41;
  a32=(1./a32);
  if (res[0]!=0) res[0][113]=a32;
  a03=(1./a03);
  if (res[0]!=0) res[0][114]=a03;
  a29=(1./a29);
  if (res[0]!=0) res[0][115]=a29;
  a36=(1./a36);
  if (res[0]!=0) res[0][116]=a36;
  a23=(1./a23);
  if (res[0]!=0) res[0][117]=a23;
  a45=(1./a45);
  if (res[0]!=0) res[0][118]=a45;
  a12=(1./a12);
  if (res[0]!=0) res[0][119]=a12;
  a28=(1./a28);
  if (res[0]!=0) res[0][120]=a28;
  a44=(1./a44);
  if (res[0]!=0) res[0][121]=a44;
  a38=(1./a38);
  if (res[0]!=0) res[0][122]=a38;
  a26=(1./a26);
  if (res[0]!=0) res[0][123]=a26;
  a27=(1./a27);
  if (res[0]!=0) res[0][124]=a27;
  a00=(1./a00);
  if (res[0]!=0) res[0][125]=a00;
  a02=(1./a02);
  if (res[0]!=0) res[0][126]=a02;
  a04=(1./a04);
  if (res[0]!=0) res[0][127]=a04;
  a06=(1./a06);
  if (res[0]!=0) res[0][128]=a06;
  a08=(1./a08);
  if (res[0]!=0) res[0][129]=a08;
  a09=(1./a09);
  if (res[0]!=0) res[0][130]=a09;
  a10=(1./a10);
  if (res[0]!=0) res[0][131]=a10;
  a11=(1./a11);
  if (res[0]!=0) res[0][132]=a11;
  a31=(1./a31);
  if (res[0]!=0) res[0][133]=a31;
  a31=arg[0]? arg[0][38] : 0;
  a31=(1./a31);
  if (res[0]!=0) res[0][134]=a31;
  a07=(1./a07);
  if (res[0]!=0) res[0][135]=a07;
  a21=(1./a21);
  if (res[0]!=0) res[0][136]=a21;
  return 0;
}

int hexa_x_full_geometric_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_x_full_geometric_kernel_controller_setup_checkout(void) {
  return 0;
}

void hexa_x_full_geometric_kernel_controller_setup_release(int mem) {
}

void hexa_x_full_geometric_kernel_controller_setup_incref(void) {
}

void hexa_x_full_geometric_kernel_controller_setup_decref(void) {
}

casadi_int hexa_x_full_geometric_kernel_controller_setup_n_in(void) { return 3;}

casadi_int hexa_x_full_geometric_kernel_controller_setup_n_out(void) { return 1;}

casadi_real hexa_x_full_geometric_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* hexa_x_full_geometric_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* hexa_x_full_geometric_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

int hexa_x_full_geometric_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_full_geometric_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


