/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) octo_coax_x8_paper_geometric_casadi_ ## ID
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
void octo_coax_x8_paper_geometric_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int octo_coax_x8_paper_geometric_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int octo_coax_x8_paper_geometric_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {37, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {47, 1, 1};
static const casadi_int casadi_s4[3] = {13, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {25, 1, 1};
static const casadi_int casadi_s7[3] = {8, 1, 1};
static const casadi_int casadi_s8[3] = {151, 1, 1};

/* octo_coax_x8_paper_geometric_kernel_controller:(i0[37],i1[3],i2[14],i3[47],i4[13],i5,i6[25])->(o0[8],o1[3]) */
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
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127;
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
  a008=arg[3]? arg[3][46] : 0;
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
  a027=8.;
  a028=arg[4]? arg[4][12] : 0;
  a029=(a027*a028);
  a020=casadi_fmin(a020,a029);
  a029=arg[6]? arg[6][0] : 0;
  a027=(a027*a029);
  a030=arg[3]? arg[3][15] : 0;
  a031=arg[3]? arg[3][35] : 0;
  a032=arg[6]? arg[6][1] : 0;
  a033=(a031*a032);
  a034=(a030*a033);
  a035=arg[3]? arg[3][16] : 0;
  a036=(a035*a033);
  a034=(a034-a036);
  a036=arg[3]? arg[3][17] : 0;
  a037=(a036*a033);
  a034=(a034-a037);
  a037=arg[3]? arg[3][18] : 0;
  a038=(a037*a033);
  a034=(a034+a038);
  a038=arg[3]? arg[3][19] : 0;
  a039=(a038*a033);
  a034=(a034+a039);
  a039=arg[3]? arg[3][20] : 0;
  a040=(a039*a033);
  a034=(a034-a040);
  a040=arg[3]? arg[3][21] : 0;
  a041=(a040*a033);
  a034=(a034-a041);
  a041=arg[3]? arg[3][22] : 0;
  a042=(a041*a033);
  a034=(a034+a042);
  a042=(a030+a035);
  a042=(a042+a036);
  a042=(a042+a037);
  a042=(a042+a038);
  a042=(a042+a039);
  a042=(a042+a040);
  a042=(a042+a041);
  a043=(a042*a029);
  a044=(a034*a043);
  a045=arg[3]? arg[3][8] : 0;
  a046=(a045*a033);
  a047=arg[3]? arg[3][7] : 0;
  a048=(a047*a033);
  a046=(a046-a048);
  a048=arg[3]? arg[3][9] : 0;
  a049=(a048*a033);
  a046=(a046+a049);
  a049=arg[3]? arg[3][10] : 0;
  a050=(a049*a033);
  a046=(a046-a050);
  a050=arg[3]? arg[3][11] : 0;
  a051=(a050*a033);
  a046=(a046-a051);
  a051=arg[3]? arg[3][12] : 0;
  a052=(a051*a033);
  a046=(a046+a052);
  a052=arg[3]? arg[3][13] : 0;
  a053=(a052*a033);
  a046=(a046+a053);
  a053=arg[3]? arg[3][14] : 0;
  a054=(a053*a033);
  a046=(a046-a054);
  a054=(a047+a045);
  a054=(a054+a048);
  a054=(a054+a049);
  a054=(a054+a050);
  a054=(a054+a051);
  a054=(a054+a052);
  a054=(a054+a053);
  a055=(a054*a029);
  a056=(a046*a055);
  a044=(a044-a056);
  a056=(a044*a027);
  a057=(a044*a043);
  a034=(a034-a057);
  a057=casadi_sq(a030);
  a058=casadi_sq(a035);
  a057=(a057+a058);
  a058=casadi_sq(a036);
  a057=(a057+a058);
  a058=casadi_sq(a037);
  a057=(a057+a058);
  a058=casadi_sq(a038);
  a057=(a057+a058);
  a058=casadi_sq(a039);
  a057=(a057+a058);
  a058=casadi_sq(a040);
  a057=(a057+a058);
  a058=casadi_sq(a041);
  a057=(a057+a058);
  a058=(a042*a027);
  a059=(a057*a043);
  a058=(a058+a059);
  a059=(a047*a030);
  a060=(a045*a035);
  a059=(a059+a060);
  a060=(a048*a036);
  a059=(a059+a060);
  a060=(a049*a037);
  a059=(a059+a060);
  a060=(a050*a038);
  a059=(a059+a060);
  a060=(a051*a039);
  a059=(a059+a060);
  a060=(a052*a040);
  a059=(a059+a060);
  a060=(a053*a041);
  a059=(a059+a060);
  a060=(a059*a055);
  a058=(a058+a060);
  a060=(a058*a043);
  a057=(a057-a060);
  a060=arg[6]? arg[6][2] : 0;
  a057=(a057*a060);
  a061=(a034*a057);
  a062=(a058*a027);
  a042=(a042-a062);
  a042=(a042*a060);
  a062=(a056*a042);
  a061=(a061-a062);
  a062=(a044*a055);
  a046=(a046+a062);
  a062=(a058*a055);
  a062=(a062-a059);
  a062=(a062*a060);
  a059=(a046*a062);
  a061=(a061+a059);
  a059=3.;
  a063=casadi_sq(a033);
  a059=(a059*a063);
  a059=(a059+a063);
  a059=(a059+a063);
  a059=(a059+a063);
  a059=(a059+a063);
  a059=(a059+a063);
  a063=(a033*a030);
  a064=(a033*a035);
  a063=(a063-a064);
  a064=(a033*a036);
  a063=(a063-a064);
  a064=(a033*a037);
  a063=(a063+a064);
  a064=(a033*a038);
  a063=(a063+a064);
  a064=(a033*a039);
  a063=(a063-a064);
  a064=(a033*a040);
  a063=(a063-a064);
  a064=(a033*a041);
  a063=(a063+a064);
  a063=(a063*a060);
  a064=(a059*a063);
  a061=(a061+a064);
  a064=(a061*a042);
  a056=(a056+a064);
  a064=(a061*a057);
  a034=(a034-a064);
  a064=(a054*a027);
  a065=(a030*a047);
  a066=(a035*a045);
  a065=(a065+a066);
  a066=(a036*a048);
  a065=(a065+a066);
  a066=(a037*a049);
  a065=(a065+a066);
  a066=(a038*a050);
  a065=(a065+a066);
  a066=(a039*a051);
  a065=(a065+a066);
  a066=(a040*a052);
  a065=(a065+a066);
  a066=(a041*a053);
  a065=(a065+a066);
  a066=(a065*a043);
  a064=(a064+a066);
  a066=casadi_sq(a047);
  a067=casadi_sq(a045);
  a066=(a066+a067);
  a067=casadi_sq(a048);
  a066=(a066+a067);
  a067=casadi_sq(a049);
  a066=(a066+a067);
  a067=casadi_sq(a050);
  a066=(a066+a067);
  a067=casadi_sq(a051);
  a066=(a066+a067);
  a067=casadi_sq(a052);
  a066=(a066+a067);
  a067=casadi_sq(a053);
  a066=(a066+a067);
  a067=(a066*a055);
  a064=(a064+a067);
  a067=(a064*a043);
  a067=(a067-a065);
  a065=(a064*a027);
  a065=(a065-a054);
  a054=(a065*a042);
  a068=(a067*a057);
  a054=(a054+a068);
  a068=(a064*a055);
  a066=(a066-a068);
  a068=(a066*a062);
  a054=(a054+a068);
  a068=(a033*a045);
  a069=(a033*a047);
  a068=(a068-a069);
  a069=(a033*a048);
  a068=(a068+a069);
  a069=(a033*a049);
  a068=(a068-a069);
  a069=(a033*a050);
  a068=(a068-a069);
  a069=(a033*a051);
  a068=(a068+a069);
  a069=(a033*a052);
  a068=(a068+a069);
  a069=(a033*a053);
  a068=(a068-a069);
  a069=(a068*a063);
  a054=(a054+a069);
  a069=(a054*a057);
  a067=(a067-a069);
  a069=arg[6]? arg[6][3] : 0;
  a067=(a067*a069);
  a070=(a034*a067);
  a071=(a054*a042);
  a065=(a065-a071);
  a065=(a065*a069);
  a071=(a056*a065);
  a070=(a070-a071);
  a071=(a061*a062);
  a046=(a046-a071);
  a071=(a054*a062);
  a066=(a066-a071);
  a066=(a066*a069);
  a071=(a046*a066);
  a070=(a070+a071);
  a071=(a061*a063);
  a059=(a059-a071);
  a071=(a054*a063);
  a068=(a068-a071);
  a068=(a068*a069);
  a071=(a059*a068);
  a070=(a070+a071);
  a071=(a070*a065);
  a056=(a056+a071);
  a071=arg[6]? arg[6][4] : 0;
  a056=(a056*a071);
  a056=(a056*a071);
  a072=(a044*a056);
  a027=(a027+a072);
  a072=(a070*a056);
  a065=(a065+a072);
  a065=(a065*a069);
  a072=(a064*a065);
  a027=(a027+a072);
  a072=(a061*a056);
  a042=(a042+a072);
  a072=(a054*a065);
  a042=(a042-a072);
  a042=(a042*a060);
  a072=(a058*a042);
  a027=(a027-a072);
  a027=(a027*a029);
  a072=(a030*a042);
  a072=(a027+a072);
  a073=(a047*a065);
  a072=(a072-a073);
  a056=(a033*a056);
  a072=(a072-a056);
  a073=(a020*a072);
  a074=arg[0]? arg[0][11] : 0;
  a075=arg[3]? arg[3][5] : 0;
  a076=arg[3]? arg[3][33] : 0;
  a077=arg[3]? arg[3][31] : 0;
  a078=(a076*a077);
  a078=(a000*a078);
  a078=(a075+a078);
  a079=arg[0]? arg[0][10] : 0;
  a078=(a078*a079);
  a080=arg[3]? arg[3][6] : 0;
  a081=arg[3]? arg[3][32] : 0;
  a082=(a076*a081);
  a082=(a000*a082);
  a082=(a080+a082);
  a082=(a082*a074);
  a078=(a078+a082);
  a082=arg[3]? arg[3][3] : 0;
  a083=casadi_sq(a077);
  a084=casadi_sq(a081);
  a085=(a083+a084);
  a086=(a000*a085);
  a082=(a082-a086);
  a086=arg[0]? arg[0][12] : 0;
  a082=(a082*a086);
  a078=(a078+a082);
  a082=(a074*a078);
  a087=arg[3]? arg[3][4] : 0;
  a088=(a081*a077);
  a088=(a000*a088);
  a088=(a087+a088);
  a088=(a088*a079);
  a089=arg[3]? arg[3][2] : 0;
  a090=casadi_sq(a076);
  a085=(a085+a090);
  a084=(a085-a084);
  a084=(a000*a084);
  a089=(a089-a084);
  a089=(a089*a074);
  a088=(a088+a089);
  a089=(a081*a076);
  a089=(a000*a089);
  a080=(a080+a089);
  a080=(a080*a086);
  a088=(a088+a080);
  a080=(a086*a088);
  a082=(a082-a080);
  a080=arg[4]? arg[4][4] : 0;
  a089=5.0000000000000000e-01;
  a084=casadi_sq(a001);
  a090=casadi_sq(a013);
  a084=(a084+a090);
  a090=casadi_sq(a009);
  a084=(a084+a090);
  a084=sqrt(a084);
  a084=(1./a084);
  a084=casadi_fabs(a084);
  a001=(a001*a084);
  a008=(a008*a017);
  a016=(a016*a006);
  a017=(a008-a016);
  a017=(2.*a017);
  a090=(a001*a017);
  a013=(a013*a084);
  a006=casadi_sq(a006);
  a023=(a023+a006);
  a023=(2.*a023);
  a023=(a004-a023);
  a091=(a013*a023);
  a090=(a090+a091);
  a009=(a009*a084);
  a011=(a011+a021);
  a011=(2.*a011);
  a021=(a009*a011);
  a090=(a090+a021);
  a021=arg[2]? arg[2][12] : 0;
  a091=cos(a021);
  a092=(a009*a091);
  a021=sin(a021);
  a093=(a009*a021);
  a094=casadi_sq(a093);
  a095=casadi_sq(a092);
  a094=(a094+a095);
  a021=(a001*a021);
  a091=(a013*a091);
  a021=(a021-a091);
  a091=casadi_sq(a021);
  a094=(a094+a091);
  a094=sqrt(a094);
  a094=(1./a094);
  a094=casadi_fabs(a094);
  a092=(a092*a094);
  a091=(a022*a092);
  a093=(a093*a094);
  a095=(a019*a093);
  a091=(a091-a095);
  a021=(a021*a094);
  a094=(a025*a021);
  a091=(a091+a094);
  a090=(a090-a091);
  a090=(a089*a090);
  a080=(a080*a090);
  a090=arg[4]? arg[4][7] : 0;
  a024=(a024+a006);
  a024=(2.*a024);
  a024=(a004-a024);
  a006=arg[2]? arg[2][13] : 0;
  a006=(a006*a009);
  a091=(a001*a006);
  a094=(a092*a009);
  a095=(a021*a013);
  a094=(a094-a095);
  a095=arg[2]? arg[2][10] : 0;
  a095=(a000*a095);
  a096=arg[2]? arg[2][9] : 0;
  a096=(a000*a096);
  a097=(a001*a096);
  a098=(a013*a095);
  a097=(a097+a098);
  a098=arg[2]? arg[2][11] : 0;
  a098=(a000*a098);
  a099=(a009*a098);
  a097=(a097+a099);
  a099=(a097*a013);
  a095=(a095-a099);
  a095=(a095*a084);
  a099=(a095*a092);
  a100=(a097*a001);
  a096=(a096-a100);
  a096=(a096*a084);
  a100=(a096*a093);
  a099=(a099-a100);
  a097=(a097*a009);
  a098=(a098-a097);
  a098=(a098*a084);
  a084=(a098*a021);
  a099=(a099+a084);
  a084=(a094*a099);
  a096=(a096*a094);
  a097=(a021*a001);
  a100=(a093*a009);
  a097=(a097+a100);
  a095=(a095*a097);
  a096=(a096+a095);
  a095=(a093*a013);
  a100=(a092*a001);
  a095=(a095+a100);
  a098=(a098*a095);
  a096=(a096-a098);
  a098=(a093*a096);
  a084=(a084+a098);
  a091=(a091-a084);
  a084=(a024*a091);
  a008=(a008+a016);
  a008=(2.*a008);
  a016=(a092*a096);
  a098=(a097*a099);
  a016=(a016-a098);
  a098=(a013*a006);
  a016=(a016+a098);
  a098=(a008*a016);
  a084=(a084+a098);
  a015=(a015-a018);
  a015=(2.*a015);
  a099=(a095*a099);
  a096=(a021*a096);
  a099=(a099+a096);
  a006=(a009*a006);
  a099=(a099+a006);
  a006=(a015*a099);
  a084=(a084+a006);
  a084=(a079-a084);
  a090=(a090*a084);
  a080=(a080+a090);
  a082=(a082-a080);
  a043=(a043*a082);
  a080=arg[3]? arg[3][1] : 0;
  a085=(a085-a083);
  a085=(a000*a085);
  a080=(a080-a085);
  a080=(a080*a079);
  a081=(a077*a081);
  a081=(a000*a081);
  a087=(a087+a081);
  a087=(a087*a074);
  a080=(a080+a087);
  a077=(a077*a076);
  a000=(a000*a077);
  a075=(a075+a000);
  a075=(a075*a086);
  a080=(a080+a075);
  a075=(a086*a080);
  a078=(a079*a078);
  a075=(a075-a078);
  a078=arg[4]? arg[4][5] : 0;
  a000=(a094*a019);
  a077=(a097*a022);
  a000=(a000+a077);
  a077=(a095*a025);
  a000=(a000-a077);
  a001=(a024*a001);
  a013=(a008*a013);
  a001=(a001+a013);
  a009=(a015*a009);
  a001=(a001+a009);
  a000=(a000-a001);
  a000=(a089*a000);
  a078=(a078*a000);
  a000=arg[4]? arg[4][8] : 0;
  a001=(a017*a091);
  a009=(a023*a016);
  a001=(a001+a009);
  a009=(a011*a099);
  a001=(a001+a009);
  a001=(a074-a001);
  a000=(a000*a001);
  a078=(a078+a000);
  a075=(a075-a078);
  a055=(a055*a075);
  a043=(a043-a055);
  a055=(a070*a067);
  a034=(a034-a055);
  a034=(a034*a071);
  a034=(a034*a082);
  a055=(a070*a066);
  a046=(a046-a055);
  a046=(a046*a071);
  a046=(a046*a075);
  a034=(a034+a046);
  a034=(a034*a071);
  a046=(a044*a034);
  a043=(a043-a046);
  a067=(a067*a082);
  a066=(a066*a075);
  a067=(a067+a066);
  a066=(a070*a034);
  a067=(a067-a066);
  a067=(a067*a069);
  a066=(a064*a067);
  a043=(a043+a066);
  a057=(a057*a082);
  a062=(a062*a075);
  a057=(a057+a062);
  a062=(a061*a034);
  a057=(a057-a062);
  a062=(a054*a067);
  a057=(a057-a062);
  a057=(a057*a060);
  a062=(a058*a057);
  a043=(a043-a062);
  a043=(a043*a029);
  a062=(a030*a057);
  a062=(a043+a062);
  a075=(a047*a067);
  a062=(a062-a075);
  a034=(a033*a034);
  a062=(a062+a034);
  a075=casadi_fmax(a072,a002);
  a082=(a062/a075);
  a066=(a035*a057);
  a066=(a043+a066);
  a046=(a045*a067);
  a066=(a066-a046);
  a066=(a066-a034);
  a046=(a035*a042);
  a046=(a027+a046);
  a055=(a045*a065);
  a046=(a046-a055);
  a046=(a046+a056);
  a055=casadi_fmax(a046,a002);
  a078=(a066/a055);
  a000=casadi_fmin(a082,a078);
  a001=(a036*a057);
  a001=(a043+a001);
  a009=(a048*a067);
  a001=(a001-a009);
  a001=(a001-a034);
  a009=(a036*a042);
  a009=(a027+a009);
  a013=(a048*a065);
  a009=(a009-a013);
  a009=(a009+a056);
  a013=casadi_fmax(a009,a002);
  a077=(a001/a013);
  a000=casadi_fmin(a000,a077);
  a076=(a037*a057);
  a076=(a043+a076);
  a087=(a049*a067);
  a076=(a076-a087);
  a076=(a076+a034);
  a087=(a037*a042);
  a087=(a027+a087);
  a081=(a049*a065);
  a087=(a087-a081);
  a087=(a087-a056);
  a081=casadi_fmax(a087,a002);
  a085=(a076/a081);
  a000=casadi_fmin(a000,a085);
  a083=(a038*a057);
  a083=(a043+a083);
  a090=(a050*a067);
  a083=(a083-a090);
  a083=(a083+a034);
  a090=(a038*a042);
  a090=(a027+a090);
  a084=(a050*a065);
  a090=(a090-a084);
  a090=(a090-a056);
  a084=casadi_fmax(a090,a002);
  a006=(a083/a084);
  a000=casadi_fmin(a000,a006);
  a096=(a039*a057);
  a096=(a043+a096);
  a018=(a051*a067);
  a096=(a096-a018);
  a096=(a096-a034);
  a018=(a039*a042);
  a018=(a027+a018);
  a098=(a051*a065);
  a018=(a018-a098);
  a018=(a018+a056);
  a098=casadi_fmax(a018,a002);
  a100=(a096/a098);
  a000=casadi_fmin(a000,a100);
  a101=(a040*a057);
  a101=(a043+a101);
  a102=(a052*a067);
  a101=(a101-a102);
  a101=(a101-a034);
  a102=(a040*a042);
  a102=(a027+a102);
  a103=(a052*a065);
  a102=(a102-a103);
  a102=(a102+a056);
  a103=casadi_fmax(a102,a002);
  a104=(a101/a103);
  a000=casadi_fmin(a000,a104);
  a057=(a041*a057);
  a043=(a043+a057);
  a067=(a053*a067);
  a043=(a043-a067);
  a043=(a043+a034);
  a042=(a041*a042);
  a027=(a027+a042);
  a065=(a053*a065);
  a027=(a027-a065);
  a027=(a027-a056);
  a056=casadi_fmax(a027,a002);
  a065=(a043/a056);
  a000=casadi_fmin(a000,a065);
  a082=(a082-a000);
  a042=arg[6]? arg[6][5] : 0;
  a075=(a075*a042);
  a082=(a082*a075);
  a082=casadi_fmax(a004,a082);
  a078=(a078-a000);
  a055=(a055*a042);
  a078=(a078*a055);
  a082=casadi_fmax(a082,a078);
  a077=(a077-a000);
  a013=(a013*a042);
  a077=(a077*a013);
  a082=casadi_fmax(a082,a077);
  a085=(a085-a000);
  a081=(a081*a042);
  a085=(a085*a081);
  a082=casadi_fmax(a082,a085);
  a006=(a006-a000);
  a084=(a084*a042);
  a006=(a006*a084);
  a082=casadi_fmax(a082,a006);
  a100=(a100-a000);
  a098=(a098*a042);
  a100=(a100*a098);
  a082=casadi_fmax(a082,a100);
  a104=(a104-a000);
  a103=(a103*a042);
  a104=(a104*a103);
  a082=casadi_fmax(a082,a104);
  a065=(a065-a000);
  a056=(a056*a042);
  a065=(a065*a056);
  a082=casadi_fmax(a082,a065);
  a082=(1./a082);
  a082=casadi_fabs(a082);
  a062=(a082*a062);
  a073=(a073+a062);
  a062=-1.0000000000000000e+30;
  a065=casadi_fabs(a072);
  a065=(a002<a065);
  a056=(a026<a072);
  a042=(!a056);
  a000=arg[6]? arg[6][6] : 0;
  a104=(a028*a000);
  a104=(a065?a104:0);
  a042=(a042?a104:0);
  a042=(a065?a042:0);
  a103=(!a065);
  a100=(a103?a062:0);
  a042=(a042+a100);
  a000=(a073*a000);
  a000=(a065?a000:0);
  a042=(a042-a000);
  a042=casadi_fmax(a062,a042);
  a100=casadi_fabs(a046);
  a100=(a002<a100);
  a098=(a026<a046);
  a006=(!a098);
  a084=arg[6]? arg[6][7] : 0;
  a085=(a028*a084);
  a085=(a100?a085:0);
  a006=(a006?a085:0);
  a006=(a100?a006:0);
  a081=(!a100);
  a077=(a081?a062:0);
  a006=(a006+a077);
  a077=(a020*a046);
  a066=(a082*a066);
  a077=(a077+a066);
  a084=(a077*a084);
  a084=(a100?a084:0);
  a006=(a006-a084);
  a042=casadi_fmax(a042,a006);
  a006=casadi_fabs(a009);
  a006=(a002<a006);
  a066=(a026<a009);
  a013=(!a066);
  a078=arg[6]? arg[6][8] : 0;
  a055=(a028*a078);
  a055=(a006?a055:0);
  a013=(a013?a055:0);
  a013=(a006?a013:0);
  a075=(!a006);
  a034=(a075?a062:0);
  a013=(a013+a034);
  a034=(a020*a009);
  a001=(a082*a001);
  a034=(a034+a001);
  a078=(a034*a078);
  a078=(a006?a078:0);
  a013=(a013-a078);
  a042=casadi_fmax(a042,a013);
  a013=casadi_fabs(a087);
  a013=(a002<a013);
  a001=(a026<a087);
  a067=(!a001);
  a057=arg[6]? arg[6][9] : 0;
  a105=(a028*a057);
  a105=(a013?a105:0);
  a067=(a067?a105:0);
  a067=(a013?a067:0);
  a106=(!a013);
  a107=(a106?a062:0);
  a067=(a067+a107);
  a107=(a020*a087);
  a076=(a082*a076);
  a107=(a107+a076);
  a057=(a107*a057);
  a057=(a013?a057:0);
  a067=(a067-a057);
  a042=casadi_fmax(a042,a067);
  a067=casadi_fabs(a090);
  a067=(a002<a067);
  a076=(a026<a090);
  a108=(!a076);
  a109=arg[6]? arg[6][10] : 0;
  a110=(a028*a109);
  a110=(a067?a110:0);
  a108=(a108?a110:0);
  a108=(a067?a108:0);
  a111=(!a067);
  a112=(a111?a062:0);
  a108=(a108+a112);
  a112=(a020*a090);
  a083=(a082*a083);
  a112=(a112+a083);
  a109=(a112*a109);
  a109=(a067?a109:0);
  a108=(a108-a109);
  a042=casadi_fmax(a042,a108);
  a108=casadi_fabs(a018);
  a108=(a002<a108);
  a083=(a026<a018);
  a113=(!a083);
  a114=arg[6]? arg[6][11] : 0;
  a115=(a028*a114);
  a115=(a108?a115:0);
  a113=(a113?a115:0);
  a113=(a108?a113:0);
  a116=(!a108);
  a117=(a116?a062:0);
  a113=(a113+a117);
  a117=(a020*a018);
  a096=(a082*a096);
  a117=(a117+a096);
  a114=(a117*a114);
  a114=(a108?a114:0);
  a113=(a113-a114);
  a042=casadi_fmax(a042,a113);
  a113=casadi_fabs(a102);
  a113=(a002<a113);
  a096=(a026<a102);
  a118=(!a096);
  a119=arg[6]? arg[6][12] : 0;
  a120=(a028*a119);
  a120=(a113?a120:0);
  a118=(a118?a120:0);
  a118=(a113?a118:0);
  a121=(!a113);
  a122=(a121?a062:0);
  a118=(a118+a122);
  a122=(a020*a102);
  a101=(a082*a101);
  a122=(a122+a101);
  a119=(a122*a119);
  a119=(a113?a119:0);
  a118=(a118-a119);
  a042=casadi_fmax(a042,a118);
  a118=casadi_fabs(a027);
  a118=(a002<a118);
  a101=(a026<a027);
  a123=(!a101);
  a124=arg[6]? arg[6][13] : 0;
  a125=(a028*a124);
  a125=(a118?a125:0);
  a123=(a123?a125:0);
  a123=(a118?a123:0);
  a126=(!a118);
  a127=(a126?a062:0);
  a123=(a123+a127);
  a020=(a020*a027);
  a082=(a082*a043);
  a020=(a020+a082);
  a124=(a020*a124);
  a124=(a118?a124:0);
  a123=(a123-a124);
  a042=casadi_fmax(a042,a123);
  a042=casadi_fmax(a026,a042);
  a123=1.0000000000000000e+30;
  a056=(a056?a104:0);
  a065=(a065?a056:0);
  a103=(a103?a123:0);
  a065=(a065+a103);
  a065=(a065-a000);
  a065=casadi_fmin(a123,a065);
  a098=(a098?a085:0);
  a100=(a100?a098:0);
  a081=(a081?a123:0);
  a100=(a100+a081);
  a100=(a100-a084);
  a065=casadi_fmin(a065,a100);
  a066=(a066?a055:0);
  a006=(a006?a066:0);
  a075=(a075?a123:0);
  a006=(a006+a075);
  a006=(a006-a078);
  a065=casadi_fmin(a065,a006);
  a001=(a001?a105:0);
  a013=(a013?a001:0);
  a106=(a106?a123:0);
  a013=(a013+a106);
  a013=(a013-a057);
  a065=casadi_fmin(a065,a013);
  a076=(a076?a110:0);
  a067=(a067?a076:0);
  a111=(a111?a123:0);
  a067=(a067+a111);
  a067=(a067-a109);
  a065=casadi_fmin(a065,a067);
  a083=(a083?a115:0);
  a108=(a108?a083:0);
  a116=(a116?a123:0);
  a108=(a108+a116);
  a108=(a108-a114);
  a065=casadi_fmin(a065,a108);
  a096=(a096?a120:0);
  a113=(a113?a096:0);
  a121=(a121?a123:0);
  a113=(a113+a121);
  a113=(a113-a119);
  a065=casadi_fmin(a065,a113);
  a101=(a101?a125:0);
  a118=(a118?a101:0);
  a126=(a126?a123:0);
  a118=(a118+a126);
  a118=(a118-a124);
  a065=casadi_fmin(a065,a118);
  a042=casadi_fmin(a042,a065);
  a072=(a042*a072);
  a073=(a073+a072);
  a079=(a079*a088);
  a074=(a074*a080);
  a079=(a079-a074);
  a074=arg[4]? arg[4][6] : 0;
  a092=(a092*a008);
  a093=(a093*a024);
  a092=(a092-a093);
  a021=(a021*a015);
  a092=(a092+a021);
  a017=(a017*a094);
  a023=(a023*a097);
  a017=(a017+a023);
  a011=(a011*a095);
  a017=(a017-a011);
  a092=(a092-a017);
  a089=(a089*a092);
  a074=(a074*a089);
  a089=arg[4]? arg[4][9] : 0;
  a019=(a019*a091);
  a022=(a022*a016);
  a019=(a019+a022);
  a025=(a025*a099);
  a019=(a019+a025);
  a086=(a086-a019);
  a089=(a089*a086);
  a074=(a074+a089);
  a079=(a079-a074);
  a074=arg[4]? arg[4][11] : 0;
  a089=(-a074);
  a079=casadi_fmax(a079,a089);
  a079=casadi_fmin(a079,a074);
  a074=(a070*a068);
  a059=(a059-a074);
  a059=(a059*a071);
  a059=(a059*a071);
  a070=(a070*a059);
  a068=(a068-a070);
  a068=(a068*a069);
  a064=(a064*a068);
  a044=(a044*a059);
  a064=(a064-a044);
  a061=(a061*a059);
  a063=(a063-a061);
  a054=(a054*a068);
  a063=(a063-a054);
  a063=(a063*a060);
  a058=(a058*a063);
  a064=(a064-a058);
  a064=(a064*a029);
  a030=(a030*a063);
  a030=(a064+a030);
  a047=(a047*a068);
  a030=(a030-a047);
  a033=(a033*a059);
  a030=(a030+a033);
  a059=casadi_fabs(a030);
  a059=(a002<a059);
  a047=(a026<a030);
  a029=(!a047);
  a058=arg[6]? arg[6][14] : 0;
  a060=(a028*a058);
  a060=(a059?a060:0);
  a029=(a029?a060:0);
  a029=(a059?a029:0);
  a054=(!a059);
  a061=(a054?a062:0);
  a029=(a029+a061);
  a058=(a073*a058);
  a058=(a059?a058:0);
  a029=(a029-a058);
  a029=casadi_fmax(a062,a029);
  a035=(a035*a063);
  a035=(a064+a035);
  a045=(a045*a068);
  a035=(a035-a045);
  a035=(a035-a033);
  a045=casadi_fabs(a035);
  a045=(a002<a045);
  a061=(a026<a035);
  a044=(!a061);
  a069=arg[6]? arg[6][15] : 0;
  a070=(a028*a069);
  a070=(a045?a070:0);
  a044=(a044?a070:0);
  a044=(a045?a044:0);
  a071=(!a045);
  a074=(a071?a062:0);
  a044=(a044+a074);
  a046=(a042*a046);
  a077=(a077+a046);
  a069=(a077*a069);
  a069=(a045?a069:0);
  a044=(a044-a069);
  a029=casadi_fmax(a029,a044);
  a036=(a036*a063);
  a036=(a064+a036);
  a048=(a048*a068);
  a036=(a036-a048);
  a036=(a036-a033);
  a048=casadi_fabs(a036);
  a048=(a002<a048);
  a044=(a026<a036);
  a046=(!a044);
  a074=arg[6]? arg[6][16] : 0;
  a089=(a028*a074);
  a089=(a048?a089:0);
  a046=(a046?a089:0);
  a046=(a048?a046:0);
  a086=(!a048);
  a019=(a086?a062:0);
  a046=(a046+a019);
  a009=(a042*a009);
  a034=(a034+a009);
  a074=(a034*a074);
  a074=(a048?a074:0);
  a046=(a046-a074);
  a029=casadi_fmax(a029,a046);
  a037=(a037*a063);
  a037=(a064+a037);
  a049=(a049*a068);
  a037=(a037-a049);
  a037=(a037+a033);
  a049=casadi_fabs(a037);
  a049=(a002<a049);
  a046=(a026<a037);
  a009=(!a046);
  a019=arg[6]? arg[6][17] : 0;
  a025=(a028*a019);
  a025=(a049?a025:0);
  a009=(a009?a025:0);
  a009=(a049?a009:0);
  a099=(!a049);
  a022=(a099?a062:0);
  a009=(a009+a022);
  a087=(a042*a087);
  a107=(a107+a087);
  a019=(a107*a019);
  a019=(a049?a019:0);
  a009=(a009-a019);
  a029=casadi_fmax(a029,a009);
  a038=(a038*a063);
  a038=(a064+a038);
  a050=(a050*a068);
  a038=(a038-a050);
  a038=(a038+a033);
  a050=casadi_fabs(a038);
  a050=(a002<a050);
  a009=(a026<a038);
  a087=(!a009);
  a022=arg[6]? arg[6][18] : 0;
  a016=(a028*a022);
  a016=(a050?a016:0);
  a087=(a087?a016:0);
  a087=(a050?a087:0);
  a091=(!a050);
  a092=(a091?a062:0);
  a087=(a087+a092);
  a090=(a042*a090);
  a112=(a112+a090);
  a022=(a112*a022);
  a022=(a050?a022:0);
  a087=(a087-a022);
  a029=casadi_fmax(a029,a087);
  a039=(a039*a063);
  a039=(a064+a039);
  a051=(a051*a068);
  a039=(a039-a051);
  a039=(a039-a033);
  a051=casadi_fabs(a039);
  a051=(a002<a051);
  a087=(a026<a039);
  a090=(!a087);
  a092=arg[6]? arg[6][19] : 0;
  a017=(a028*a092);
  a017=(a051?a017:0);
  a090=(a090?a017:0);
  a090=(a051?a090:0);
  a011=(!a051);
  a095=(a011?a062:0);
  a090=(a090+a095);
  a018=(a042*a018);
  a117=(a117+a018);
  a092=(a117*a092);
  a092=(a051?a092:0);
  a090=(a090-a092);
  a029=casadi_fmax(a029,a090);
  a040=(a040*a063);
  a040=(a064+a040);
  a052=(a052*a068);
  a040=(a040-a052);
  a040=(a040-a033);
  a052=casadi_fabs(a040);
  a052=(a002<a052);
  a090=(a026<a040);
  a018=(!a090);
  a095=arg[6]? arg[6][20] : 0;
  a023=(a028*a095);
  a023=(a052?a023:0);
  a018=(a018?a023:0);
  a018=(a052?a018:0);
  a097=(!a052);
  a094=(a097?a062:0);
  a018=(a018+a094);
  a102=(a042*a102);
  a122=(a122+a102);
  a095=(a122*a095);
  a095=(a052?a095:0);
  a018=(a018-a095);
  a029=casadi_fmax(a029,a018);
  a041=(a041*a063);
  a064=(a064+a041);
  a053=(a053*a068);
  a064=(a064-a053);
  a064=(a064+a033);
  a033=casadi_fabs(a064);
  a002=(a002<a033);
  a033=(a026<a064);
  a053=(!a033);
  a068=arg[6]? arg[6][21] : 0;
  a041=(a028*a068);
  a041=(a002?a041:0);
  a053=(a053?a041:0);
  a053=(a002?a053:0);
  a063=(!a002);
  a062=(a063?a062:0);
  a053=(a053+a062);
  a042=(a042*a027);
  a020=(a020+a042);
  a068=(a020*a068);
  a068=(a002?a068:0);
  a053=(a053-a068);
  a029=casadi_fmax(a029,a053);
  a029=casadi_fmin(a029,a026);
  a079=casadi_fmax(a079,a029);
  a047=(a047?a060:0);
  a059=(a059?a047:0);
  a054=(a054?a123:0);
  a059=(a059+a054);
  a059=(a059-a058);
  a059=casadi_fmin(a123,a059);
  a061=(a061?a070:0);
  a045=(a045?a061:0);
  a071=(a071?a123:0);
  a045=(a045+a071);
  a045=(a045-a069);
  a059=casadi_fmin(a059,a045);
  a044=(a044?a089:0);
  a048=(a048?a044:0);
  a086=(a086?a123:0);
  a048=(a048+a086);
  a048=(a048-a074);
  a059=casadi_fmin(a059,a048);
  a046=(a046?a025:0);
  a049=(a049?a046:0);
  a099=(a099?a123:0);
  a049=(a049+a099);
  a049=(a049-a019);
  a059=casadi_fmin(a059,a049);
  a009=(a009?a016:0);
  a050=(a050?a009:0);
  a091=(a091?a123:0);
  a050=(a050+a091);
  a050=(a050-a022);
  a059=casadi_fmin(a059,a050);
  a087=(a087?a017:0);
  a051=(a051?a087:0);
  a011=(a011?a123:0);
  a051=(a051+a011);
  a051=(a051-a092);
  a059=casadi_fmin(a059,a051);
  a090=(a090?a023:0);
  a052=(a052?a090:0);
  a097=(a097?a123:0);
  a052=(a052+a097);
  a052=(a052-a095);
  a059=casadi_fmin(a059,a052);
  a033=(a033?a041:0);
  a002=(a002?a033:0);
  a063=(a063?a123:0);
  a002=(a002+a063);
  a002=(a002-a068);
  a059=casadi_fmin(a059,a002);
  a059=casadi_fmax(a059,a026);
  a079=casadi_fmin(a079,a059);
  a030=(a079*a030);
  a073=(a073+a030);
  a073=casadi_fmax(a073,a026);
  a073=casadi_fmin(a073,a028);
  a073=casadi_fmax(a073,a026);
  a030=sqrt(a073);
  a059=arg[6]? arg[6][22] : 0;
  a002=(a030*a059);
  a068=arg[6]? arg[6][23] : 0;
  a002=(a002*a068);
  a063=arg[3]? arg[3][39] : 0;
  a123=arg[3]? arg[3][37] : 0;
  a033=arg[3]? arg[3][41] : 0;
  a033=(a123*a033);
  a041=arg[6]? arg[6][24] : 0;
  a033=(a033*a041);
  a063=(a063+a033);
  a031=(a123*a031);
  a030=(a031*a030);
  a030=(a030*a059);
  a030=(a030*a041);
  a030=(a063+a030);
  a033=arg[3]? arg[3][42] : 0;
  a033=(a033*a123);
  a033=(a033*a041);
  a123=arg[3]? arg[3][43] : 0;
  a123=casadi_sq(a123);
  a073=(a073*a032);
  a073=(a123+a073);
  a073=sqrt(a073);
  a073=(a033/a073);
  a030=(a030+a073);
  a002=(a002*a030);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][0]=a002;
  a035=(a079*a035);
  a077=(a077+a035);
  a077=casadi_fmax(a077,a026);
  a077=casadi_fmin(a077,a028);
  a077=casadi_fmax(a077,a026);
  a035=sqrt(a077);
  a002=(a035*a059);
  a002=(a002*a068);
  a035=(a031*a035);
  a035=(a035*a059);
  a035=(a035*a041);
  a035=(a063+a035);
  a077=(a077*a032);
  a077=(a123+a077);
  a077=sqrt(a077);
  a077=(a033/a077);
  a035=(a035+a077);
  a002=(a002*a035);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][1]=a002;
  a036=(a079*a036);
  a034=(a034+a036);
  a034=casadi_fmax(a034,a026);
  a034=casadi_fmin(a034,a028);
  a034=casadi_fmax(a034,a026);
  a036=sqrt(a034);
  a002=(a036*a059);
  a002=(a002*a068);
  a036=(a031*a036);
  a036=(a036*a059);
  a036=(a036*a041);
  a036=(a063+a036);
  a034=(a034*a032);
  a034=(a123+a034);
  a034=sqrt(a034);
  a034=(a033/a034);
  a036=(a036+a034);
  a002=(a002*a036);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][2]=a002;
  a037=(a079*a037);
  a107=(a107+a037);
  a107=casadi_fmax(a107,a026);
  a107=casadi_fmin(a107,a028);
  a107=casadi_fmax(a107,a026);
  a037=sqrt(a107);
  a002=(a037*a059);
  a002=(a002*a068);
  a037=(a031*a037);
  a037=(a037*a059);
  a037=(a037*a041);
  a037=(a063+a037);
  a107=(a107*a032);
  a107=(a123+a107);
  a107=sqrt(a107);
  a107=(a033/a107);
  a037=(a037+a107);
  a002=(a002*a037);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][3]=a002;
  a038=(a079*a038);
  a112=(a112+a038);
  a112=casadi_fmax(a112,a026);
  a112=casadi_fmin(a112,a028);
  a112=casadi_fmax(a112,a026);
  a038=sqrt(a112);
  a002=(a038*a059);
  a002=(a002*a068);
  a038=(a031*a038);
  a038=(a038*a059);
  a038=(a038*a041);
  a038=(a063+a038);
  a112=(a112*a032);
  a112=(a123+a112);
  a112=sqrt(a112);
  a112=(a033/a112);
  a038=(a038+a112);
  a002=(a002*a038);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][4]=a002;
  a039=(a079*a039);
  a117=(a117+a039);
  a117=casadi_fmax(a117,a026);
  a117=casadi_fmin(a117,a028);
  a117=casadi_fmax(a117,a026);
  a039=sqrt(a117);
  a002=(a039*a059);
  a002=(a002*a068);
  a039=(a031*a039);
  a039=(a039*a059);
  a039=(a039*a041);
  a039=(a063+a039);
  a117=(a117*a032);
  a117=(a123+a117);
  a117=sqrt(a117);
  a117=(a033/a117);
  a039=(a039+a117);
  a002=(a002*a039);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][5]=a002;
  a040=(a079*a040);
  a122=(a122+a040);
  a122=casadi_fmax(a122,a026);
  a122=casadi_fmin(a122,a028);
  a122=casadi_fmax(a122,a026);
  a040=sqrt(a122);
  a002=(a040*a059);
  a002=(a002*a068);
  a040=(a031*a040);
  a040=(a040*a059);
  a040=(a040*a041);
  a040=(a063+a040);
  a122=(a122*a032);
  a122=(a123+a122);
  a122=sqrt(a122);
  a122=(a033/a122);
  a040=(a040+a122);
  a002=(a002*a040);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][6]=a002;
  a079=(a079*a064);
  a020=(a020+a079);
  a020=casadi_fmax(a020,a026);
  a020=casadi_fmin(a020,a028);
  a020=casadi_fmax(a020,a026);
  a028=sqrt(a020);
  a079=(a028*a059);
  a079=(a079*a068);
  a031=(a031*a028);
  a031=(a031*a059);
  a031=(a031*a041);
  a063=(a063+a031);
  a020=(a020*a032);
  a123=(a123+a020);
  a123=sqrt(a123);
  a033=(a033/a123);
  a063=(a063+a033);
  a079=(a079*a063);
  a079=casadi_fmax(a079,a026);
  a079=casadi_fmin(a079,a004);
  if (res[0]!=0) res[0][7]=a079;
  a079=arg[5]? arg[5][0] : 0;
  a003=(a003*a079);
  a007=(a007+a003);
  a003=arg[4]? arg[4][3] : 0;
  a004=(-a003);
  a007=casadi_fmax(a007,a004);
  a007=casadi_fmin(a007,a003);
  if (res[1]!=0) res[1][0]=a007;
  a014=(a014*a079);
  a005=(a005+a014);
  a005=casadi_fmax(a005,a004);
  a005=casadi_fmin(a005,a003);
  if (res[1]!=0) res[1][1]=a005;
  a010=(a010*a079);
  a012=(a012+a010);
  a012=casadi_fmax(a012,a004);
  a012=casadi_fmin(a012,a003);
  if (res[1]!=0) res[1][2]=a012;
  return 0;
}

int octo_coax_x8_paper_geometric_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int octo_coax_x8_paper_geometric_kernel_controller_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_geometric_kernel_controller_release(int mem) {
}

void octo_coax_x8_paper_geometric_kernel_controller_incref(void) {
}

void octo_coax_x8_paper_geometric_kernel_controller_decref(void) {
}

casadi_int octo_coax_x8_paper_geometric_kernel_controller_n_in(void) { return 7;}

casadi_int octo_coax_x8_paper_geometric_kernel_controller_n_out(void) { return 2;}

casadi_real octo_coax_x8_paper_geometric_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_controller_name_in(casadi_int i) {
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

const char* octo_coax_x8_paper_geometric_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* octo_coax_x8_paper_geometric_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int octo_coax_x8_paper_geometric_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_geometric_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_geometric_kernel_controller_reciprocals:(i0[47],i1[13])->(o0[25]) */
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
  a37=arg[1]? arg[1][12] : 0;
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

int octo_coax_x8_paper_geometric_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_geometric_kernel_controller_reciprocals_release(int mem) {
}

void octo_coax_x8_paper_geometric_kernel_controller_reciprocals_incref(void) {
}

void octo_coax_x8_paper_geometric_kernel_controller_reciprocals_decref(void) {
}

casadi_int octo_coax_x8_paper_geometric_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int octo_coax_x8_paper_geometric_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_geometric_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int octo_coax_x8_paper_geometric_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_geometric_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_geometric_kernel_ground:(x[37])->(x_ground[37]) */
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

int octo_coax_x8_paper_geometric_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_ground_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_geometric_kernel_ground_release(int mem) {
}

void octo_coax_x8_paper_geometric_kernel_ground_incref(void) {
}

void octo_coax_x8_paper_geometric_kernel_ground_decref(void) {
}

casadi_int octo_coax_x8_paper_geometric_kernel_ground_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_geometric_kernel_ground_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_geometric_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int octo_coax_x8_paper_geometric_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_geometric_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_geometric_kernel_dynamics_setup:(i0[47])->(o0[14]) */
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

int octo_coax_x8_paper_geometric_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_geometric_kernel_dynamics_setup_release(int mem) {
}

void octo_coax_x8_paper_geometric_kernel_dynamics_setup_incref(void) {
}

void octo_coax_x8_paper_geometric_kernel_dynamics_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_geometric_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int octo_coax_x8_paper_geometric_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_geometric_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int octo_coax_x8_paper_geometric_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_geometric_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* octo_coax_x8_paper_geometric_kernel_controller_setup:(i0[47],i1[13],i2)->(o0[151]) */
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
  a02=(a00*a01);
  if (res[0]!=0) res[0][0]=a02;
  a02=1.0000000000000001e-01;
  a02=(a02*a00);
  a02=(a02*a01);
  if (res[0]!=0) res[0][1]=a02;
  a02=arg[1]? arg[1][10] : 0;
  a02=tan(a02);
  if (res[0]!=0) res[0][2]=a02;
  a02=8.;
  a01=arg[1]? arg[1][12] : 0;
  a03=(a02*a01);
  if (res[0]!=0) res[0][3]=a03;
  a03=64.;
  a04=arg[0]? arg[0][15] : 0;
  a05=arg[0]? arg[0][16] : 0;
  a06=(a04+a05);
  a07=arg[0]? arg[0][17] : 0;
  a06=(a06+a07);
  a08=arg[0]? arg[0][18] : 0;
  a06=(a06+a08);
  a09=arg[0]? arg[0][19] : 0;
  a06=(a06+a09);
  a10=arg[0]? arg[0][20] : 0;
  a06=(a06+a10);
  a11=arg[0]? arg[0][21] : 0;
  a06=(a06+a11);
  a12=arg[0]? arg[0][22] : 0;
  a06=(a06+a12);
  a13=casadi_sq(a06);
  a03=(a03+a13);
  a13=arg[0]? arg[0][7] : 0;
  a14=arg[0]? arg[0][8] : 0;
  a15=(a13+a14);
  a16=arg[0]? arg[0][9] : 0;
  a15=(a15+a16);
  a17=arg[0]? arg[0][10] : 0;
  a15=(a15+a17);
  a18=arg[0]? arg[0][11] : 0;
  a15=(a15+a18);
  a19=arg[0]? arg[0][12] : 0;
  a15=(a15+a19);
  a20=arg[0]? arg[0][13] : 0;
  a15=(a15+a20);
  a21=arg[0]? arg[0][14] : 0;
  a15=(a15+a21);
  a22=casadi_sq(a15);
  a03=(a03+a22);
  a03=sqrt(a03);
  a02=(a02/a03);
  a22=arg[0]? arg[0][35] : 0;
  a23=arg[0]? arg[0][34] : 0;
  a24=(a22/a23);
  a25=(a04*a24);
  a26=(a05*a24);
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
  a26=(a06/a03);
  a27=(a25*a26);
  a28=(a14*a24);
  a29=(a13*a24);
  a28=(a28-a29);
  a29=(a16*a24);
  a28=(a28+a29);
  a29=(a17*a24);
  a28=(a28-a29);
  a29=(a18*a24);
  a28=(a28-a29);
  a29=(a19*a24);
  a28=(a28+a29);
  a29=(a20*a24);
  a28=(a28+a29);
  a29=(a21*a24);
  a28=(a28-a29);
  a29=(a15/a03);
  a30=(a28*a29);
  a27=(a27-a30);
  a30=(a27*a02);
  a31=(a27*a26);
  a25=(a25-a31);
  a31=casadi_sq(a04);
  a32=casadi_sq(a05);
  a31=(a31+a32);
  a32=casadi_sq(a07);
  a31=(a31+a32);
  a32=casadi_sq(a08);
  a31=(a31+a32);
  a32=casadi_sq(a09);
  a31=(a31+a32);
  a32=casadi_sq(a10);
  a31=(a31+a32);
  a32=casadi_sq(a11);
  a31=(a31+a32);
  a32=casadi_sq(a12);
  a31=(a31+a32);
  a32=(a06*a02);
  a33=(a31*a26);
  a32=(a32+a33);
  a33=(a13*a04);
  a34=(a14*a05);
  a33=(a33+a34);
  a34=(a16*a07);
  a33=(a33+a34);
  a34=(a17*a08);
  a33=(a33+a34);
  a34=(a18*a09);
  a33=(a33+a34);
  a34=(a19*a10);
  a33=(a33+a34);
  a34=(a20*a11);
  a33=(a33+a34);
  a34=(a21*a12);
  a33=(a33+a34);
  a34=(a33*a29);
  a32=(a32+a34);
  a34=(a32*a26);
  a31=(a31-a34);
  a34=(a32*a02);
  a06=(a06-a34);
  a34=casadi_sq(a06);
  a35=casadi_sq(a31);
  a34=(a34+a35);
  a35=(a32*a29);
  a35=(a35-a33);
  a33=casadi_sq(a35);
  a34=(a34+a33);
  a33=(a24*a04);
  a36=(a24*a05);
  a33=(a33-a36);
  a36=(a24*a07);
  a33=(a33-a36);
  a36=(a24*a08);
  a33=(a33+a36);
  a36=(a24*a09);
  a33=(a33+a36);
  a36=(a24*a10);
  a33=(a33-a36);
  a36=(a24*a11);
  a33=(a33-a36);
  a36=(a24*a12);
  a33=(a33+a36);
  a36=casadi_sq(a33);
  a34=(a34+a36);
  a34=sqrt(a34);
  a31=(a31/a34);
  a36=(a25*a31);
  a06=(a06/a34);
  a37=(a30*a06);
  a36=(a36-a37);
  a37=(a27*a29);
  a28=(a28+a37);
  a35=(a35/a34);
  a37=(a28*a35);
  a36=(a36+a37);
  a37=3.;
  a38=casadi_sq(a24);
  a37=(a37*a38);
  a37=(a37+a38);
  a37=(a37+a38);
  a37=(a37+a38);
  a37=(a37+a38);
  a37=(a37+a38);
  a33=(a33/a34);
  a38=(a37*a33);
  a36=(a36+a38);
  a38=(a36*a06);
  a30=(a30+a38);
  a38=(a36*a31);
  a25=(a25-a38);
  a38=(a15*a02);
  a39=(a04*a13);
  a40=(a05*a14);
  a39=(a39+a40);
  a40=(a07*a16);
  a39=(a39+a40);
  a40=(a08*a17);
  a39=(a39+a40);
  a40=(a09*a18);
  a39=(a39+a40);
  a40=(a10*a19);
  a39=(a39+a40);
  a40=(a11*a20);
  a39=(a39+a40);
  a40=(a12*a21);
  a39=(a39+a40);
  a40=(a39*a26);
  a38=(a38+a40);
  a40=casadi_sq(a13);
  a41=casadi_sq(a14);
  a40=(a40+a41);
  a41=casadi_sq(a16);
  a40=(a40+a41);
  a41=casadi_sq(a17);
  a40=(a40+a41);
  a41=casadi_sq(a18);
  a40=(a40+a41);
  a41=casadi_sq(a19);
  a40=(a40+a41);
  a41=casadi_sq(a20);
  a40=(a40+a41);
  a41=casadi_sq(a21);
  a40=(a40+a41);
  a41=(a40*a29);
  a38=(a38+a41);
  a41=(a38*a26);
  a41=(a41-a39);
  a39=(a38*a02);
  a39=(a39-a15);
  a15=(a39*a06);
  a42=(a41*a31);
  a15=(a15+a42);
  a42=(a38*a29);
  a40=(a40-a42);
  a42=(a40*a35);
  a15=(a15+a42);
  a42=(a24*a14);
  a43=(a24*a13);
  a42=(a42-a43);
  a43=(a24*a16);
  a42=(a42+a43);
  a43=(a24*a17);
  a42=(a42-a43);
  a43=(a24*a18);
  a42=(a42-a43);
  a43=(a24*a19);
  a42=(a42+a43);
  a43=(a24*a20);
  a42=(a42+a43);
  a43=(a24*a21);
  a42=(a42-a43);
  a43=(a42*a33);
  a15=(a15+a43);
  a43=(a15*a31);
  a41=(a41-a43);
  a43=(a15*a06);
  a39=(a39-a43);
  a43=casadi_sq(a39);
  a44=casadi_sq(a41);
  a43=(a43+a44);
  a44=(a15*a35);
  a40=(a40-a44);
  a44=casadi_sq(a40);
  a43=(a43+a44);
  a44=(a15*a33);
  a42=(a42-a44);
  a44=casadi_sq(a42);
  a43=(a43+a44);
  a43=sqrt(a43);
  a41=(a41/a43);
  a44=(a25*a41);
  a39=(a39/a43);
  a45=(a30*a39);
  a44=(a44-a45);
  a45=(a36*a35);
  a28=(a28-a45);
  a40=(a40/a43);
  a45=(a28*a40);
  a44=(a44+a45);
  a45=(a36*a33);
  a37=(a37-a45);
  a42=(a42/a43);
  a45=(a37*a42);
  a44=(a44+a45);
  a45=(a44*a39);
  a30=(a30+a45);
  a45=casadi_sq(a30);
  a46=(a44*a41);
  a25=(a25-a46);
  a46=casadi_sq(a25);
  a45=(a45+a46);
  a46=(a44*a40);
  a28=(a28-a46);
  a46=casadi_sq(a28);
  a45=(a45+a46);
  a46=(a44*a42);
  a37=(a37-a46);
  a46=casadi_sq(a37);
  a45=(a45+a46);
  a45=sqrt(a45);
  a30=(a30/a45);
  a30=(a30/a45);
  a46=(a27*a30);
  a02=(a02+a46);
  a46=(a44*a30);
  a39=(a39+a46);
  a39=(a39/a43);
  a46=(a38*a39);
  a02=(a02+a46);
  a46=(a36*a30);
  a06=(a06+a46);
  a46=(a15*a39);
  a06=(a06-a46);
  a06=(a06/a34);
  a46=(a32*a06);
  a02=(a02-a46);
  a02=(a02/a03);
  a46=(a04*a06);
  a46=(a02+a46);
  a47=(a13*a39);
  a46=(a46-a47);
  a30=(a24*a30);
  a46=(a46-a30);
  if (res[0]!=0) res[0][4]=a46;
  a47=arg[0]? arg[0][5] : 0;
  a48=arg[0]? arg[0][33] : 0;
  a49=arg[0]? arg[0][31] : 0;
  a50=(a48*a49);
  a50=(a00*a50);
  a50=(a47+a50);
  if (res[0]!=0) res[0][5]=a50;
  a50=arg[0]? arg[0][6] : 0;
  a51=arg[0]? arg[0][32] : 0;
  a52=(a48*a51);
  a52=(a00*a52);
  a52=(a50+a52);
  if (res[0]!=0) res[0][6]=a52;
  a52=arg[0]? arg[0][3] : 0;
  a53=casadi_sq(a49);
  a54=casadi_sq(a51);
  a55=(a53+a54);
  a56=(a00*a55);
  a52=(a52-a56);
  if (res[0]!=0) res[0][7]=a52;
  a52=arg[0]? arg[0][4] : 0;
  a56=(a51*a49);
  a56=(a00*a56);
  a56=(a52+a56);
  if (res[0]!=0) res[0][8]=a56;
  a56=arg[0]? arg[0][2] : 0;
  a57=casadi_sq(a48);
  a55=(a55+a57);
  a54=(a55-a54);
  a54=(a00*a54);
  a56=(a56-a54);
  if (res[0]!=0) res[0][9]=a56;
  a56=(a51*a48);
  a56=(a00*a56);
  a50=(a50+a56);
  if (res[0]!=0) res[0][10]=a50;
  if (res[0]!=0) res[0][11]=a26;
  a26=arg[0]? arg[0][1] : 0;
  a55=(a55-a53);
  a55=(a00*a55);
  a26=(a26-a55);
  if (res[0]!=0) res[0][12]=a26;
  a51=(a49*a51);
  a51=(a00*a51);
  a52=(a52+a51);
  if (res[0]!=0) res[0][13]=a52;
  a49=(a49*a48);
  a00=(a00*a49);
  a47=(a47+a00);
  if (res[0]!=0) res[0][14]=a47;
  if (res[0]!=0) res[0][15]=a29;
  a25=(a25/a45);
  if (res[0]!=0) res[0][16]=a25;
  a28=(a28/a45);
  if (res[0]!=0) res[0][17]=a28;
  if (res[0]!=0) res[0][18]=a45;
  if (res[0]!=0) res[0][19]=a27;
  if (res[0]!=0) res[0][20]=a41;
  if (res[0]!=0) res[0][21]=a40;
  if (res[0]!=0) res[0][22]=a44;
  if (res[0]!=0) res[0][23]=a43;
  if (res[0]!=0) res[0][24]=a38;
  if (res[0]!=0) res[0][25]=a31;
  if (res[0]!=0) res[0][26]=a35;
  if (res[0]!=0) res[0][27]=a36;
  if (res[0]!=0) res[0][28]=a15;
  if (res[0]!=0) res[0][29]=a34;
  if (res[0]!=0) res[0][30]=a32;
  if (res[0]!=0) res[0][31]=a03;
  if (res[0]!=0) res[0][32]=a24;
  a35=9.9999999999999998e-13;
  a31=casadi_fmax(a46,a35);
  if (res[0]!=0) res[0][33]=a31;
  a40=(a05*a06);
  a40=(a02+a40);
  a41=(a14*a39);
  a40=(a40-a41);
  a40=(a40+a30);
  a41=casadi_fmax(a40,a35);
  if (res[0]!=0) res[0][34]=a41;
  a28=(a07*a06);
  a28=(a02+a28);
  a25=(a16*a39);
  a28=(a28-a25);
  a28=(a28+a30);
  a25=casadi_fmax(a28,a35);
  if (res[0]!=0) res[0][35]=a25;
  a29=(a08*a06);
  a29=(a02+a29);
  a47=(a17*a39);
  a29=(a29-a47);
  a29=(a29-a30);
  a47=casadi_fmax(a29,a35);
  if (res[0]!=0) res[0][36]=a47;
  a00=(a09*a06);
  a00=(a02+a00);
  a49=(a18*a39);
  a00=(a00-a49);
  a00=(a00-a30);
  a49=casadi_fmax(a00,a35);
  if (res[0]!=0) res[0][37]=a49;
  a48=(a10*a06);
  a48=(a02+a48);
  a52=(a19*a39);
  a48=(a48-a52);
  a48=(a48+a30);
  a52=casadi_fmax(a48,a35);
  if (res[0]!=0) res[0][38]=a52;
  a51=(a11*a06);
  a51=(a02+a51);
  a26=(a20*a39);
  a51=(a51-a26);
  a51=(a51+a30);
  a26=casadi_fmax(a51,a35);
  if (res[0]!=0) res[0][39]=a26;
  a06=(a12*a06);
  a02=(a02+a06);
  a39=(a21*a39);
  a02=(a02-a39);
  a02=(a02-a30);
  a30=casadi_fmax(a02,a35);
  if (res[0]!=0) res[0][40]=a30;
  a39=(a31/a01);
  if (res[0]!=0) res[0][41]=a39;
  a39=(a41/a01);
  if (res[0]!=0) res[0][42]=a39;
  a39=(a25/a01);
  if (res[0]!=0) res[0][43]=a39;
  a39=(a47/a01);
  if (res[0]!=0) res[0][44]=a39;
  a39=(a49/a01);
  if (res[0]!=0) res[0][45]=a39;
  a39=(a52/a01);
  if (res[0]!=0) res[0][46]=a39;
  a39=(a26/a01);
  if (res[0]!=0) res[0][47]=a39;
  a39=(a30/a01);
  if (res[0]!=0) res[0][48]=a39;
  a39=casadi_fabs(a46);
  a39=(a35<a39);
  if (res[0]!=0) res[0][49]=a39;
  a06=0.;
  a55=(a06<a46);
  a53=(!a55);
  a50=(a01/a46);
  a50=(a39?a50:0);
  a53=(a53?a50:0);
  a53=(a39?a53:0);
  a56=(!a39);
  a54=-1.0000000000000000e+30;
  a57=(a56?a54:0);
  a53=(a53+a57);
  if (res[0]!=0) res[0][50]=a53;
  if (res[0]!=0) res[0][51]=a40;
  a53=casadi_fabs(a40);
  a53=(a35<a53);
  if (res[0]!=0) res[0][52]=a53;
  a57=(a06<a40);
  a58=(!a57);
  a59=(a01/a40);
  a59=(a53?a59:0);
  a58=(a58?a59:0);
  a58=(a53?a58:0);
  a60=(!a53);
  a61=(a60?a54:0);
  a58=(a58+a61);
  if (res[0]!=0) res[0][53]=a58;
  if (res[0]!=0) res[0][54]=a28;
  a58=casadi_fabs(a28);
  a58=(a35<a58);
  if (res[0]!=0) res[0][55]=a58;
  a61=(a06<a28);
  a62=(!a61);
  a63=(a01/a28);
  a63=(a58?a63:0);
  a62=(a62?a63:0);
  a62=(a58?a62:0);
  a64=(!a58);
  a65=(a64?a54:0);
  a62=(a62+a65);
  if (res[0]!=0) res[0][56]=a62;
  if (res[0]!=0) res[0][57]=a29;
  a62=casadi_fabs(a29);
  a62=(a35<a62);
  if (res[0]!=0) res[0][58]=a62;
  a65=(a06<a29);
  a66=(!a65);
  a67=(a01/a29);
  a67=(a62?a67:0);
  a66=(a66?a67:0);
  a66=(a62?a66:0);
  a68=(!a62);
  a69=(a68?a54:0);
  a66=(a66+a69);
  if (res[0]!=0) res[0][59]=a66;
  if (res[0]!=0) res[0][60]=a00;
  a66=casadi_fabs(a00);
  a66=(a35<a66);
  if (res[0]!=0) res[0][61]=a66;
  a69=(a06<a00);
  a70=(!a69);
  a71=(a01/a00);
  a71=(a66?a71:0);
  a70=(a70?a71:0);
  a70=(a66?a70:0);
  a72=(!a66);
  a73=(a72?a54:0);
  a70=(a70+a73);
  if (res[0]!=0) res[0][62]=a70;
  if (res[0]!=0) res[0][63]=a48;
  a70=casadi_fabs(a48);
  a70=(a35<a70);
  if (res[0]!=0) res[0][64]=a70;
  a73=(a06<a48);
  a74=(!a73);
  a75=(a01/a48);
  a75=(a70?a75:0);
  a74=(a74?a75:0);
  a74=(a70?a74:0);
  a76=(!a70);
  a77=(a76?a54:0);
  a74=(a74+a77);
  if (res[0]!=0) res[0][65]=a74;
  if (res[0]!=0) res[0][66]=a51;
  a74=casadi_fabs(a51);
  a74=(a35<a74);
  if (res[0]!=0) res[0][67]=a74;
  a77=(a06<a51);
  a78=(!a77);
  a79=(a01/a51);
  a79=(a74?a79:0);
  a78=(a78?a79:0);
  a78=(a74?a78:0);
  a80=(!a74);
  a81=(a80?a54:0);
  a78=(a78+a81);
  if (res[0]!=0) res[0][68]=a78;
  if (res[0]!=0) res[0][69]=a02;
  a78=casadi_fabs(a02);
  a78=(a35<a78);
  if (res[0]!=0) res[0][70]=a78;
  a81=(a06<a02);
  a82=(!a81);
  a83=(a01/a02);
  a83=(a78?a83:0);
  a82=(a82?a83:0);
  a82=(a78?a82:0);
  a84=(!a78);
  a85=(a84?a54:0);
  a82=(a82+a85);
  if (res[0]!=0) res[0][71]=a82;
  a55=(a55?a50:0);
  a39=(a39?a55:0);
  a55=1.0000000000000000e+30;
  a56=(a56?a55:0);
  a39=(a39+a56);
  if (res[0]!=0) res[0][72]=a39;
  a57=(a57?a59:0);
  a53=(a53?a57:0);
  a60=(a60?a55:0);
  a53=(a53+a60);
  if (res[0]!=0) res[0][73]=a53;
  a61=(a61?a63:0);
  a58=(a58?a61:0);
  a64=(a64?a55:0);
  a58=(a58+a64);
  if (res[0]!=0) res[0][74]=a58;
  a65=(a65?a67:0);
  a62=(a62?a65:0);
  a68=(a68?a55:0);
  a62=(a62+a68);
  if (res[0]!=0) res[0][75]=a62;
  a69=(a69?a71:0);
  a66=(a66?a69:0);
  a72=(a72?a55:0);
  a66=(a66+a72);
  if (res[0]!=0) res[0][76]=a66;
  a73=(a73?a75:0);
  a70=(a70?a73:0);
  a76=(a76?a55:0);
  a70=(a70+a76);
  if (res[0]!=0) res[0][77]=a70;
  a77=(a77?a79:0);
  a74=(a74?a77:0);
  a80=(a80?a55:0);
  a74=(a74+a80);
  if (res[0]!=0) res[0][78]=a74;
  a81=(a81?a83:0);
  a78=(a78?a81:0);
  a84=(a84?a55:0);
  a78=(a78+a84);
  if (res[0]!=0) res[0][79]=a78;
  a78=arg[1]? arg[1][11] : 0;
  a78=(-a78);
  if (res[0]!=0) res[0][80]=a78;
  a37=(a37/a45);
  a37=(a37/a45);
  a44=(a44*a37);
  a42=(a42-a44);
  a42=(a42/a43);
  a38=(a38*a42);
  a27=(a27*a37);
  a38=(a38-a27);
  a36=(a36*a37);
  a33=(a33-a36);
  a15=(a15*a42);
  a33=(a33-a15);
  a33=(a33/a34);
  a32=(a32*a33);
  a38=(a38-a32);
  a38=(a38/a03);
  a04=(a04*a33);
  a04=(a38+a04);
  a13=(a13*a42);
  a04=(a04-a13);
  a24=(a24*a37);
  a04=(a04+a24);
  if (res[0]!=0) res[0][81]=a04;
  a37=casadi_fabs(a04);
  a37=(a35<a37);
  if (res[0]!=0) res[0][82]=a37;
  a13=(a06<a04);
  a32=(!a13);
  a15=(a01/a04);
  a15=(a37?a15:0);
  a32=(a32?a15:0);
  a32=(a37?a32:0);
  a36=(!a37);
  a27=(a36?a54:0);
  a32=(a32+a27);
  if (res[0]!=0) res[0][83]=a32;
  a05=(a05*a33);
  a05=(a38+a05);
  a14=(a14*a42);
  a05=(a05-a14);
  a05=(a05-a24);
  if (res[0]!=0) res[0][84]=a05;
  a14=casadi_fabs(a05);
  a14=(a35<a14);
  if (res[0]!=0) res[0][85]=a14;
  a32=(a06<a05);
  a27=(!a32);
  a44=(a01/a05);
  a44=(a14?a44:0);
  a27=(a27?a44:0);
  a27=(a14?a27:0);
  a78=(!a14);
  a84=(a78?a54:0);
  a27=(a27+a84);
  if (res[0]!=0) res[0][86]=a27;
  a07=(a07*a33);
  a07=(a38+a07);
  a16=(a16*a42);
  a07=(a07-a16);
  a07=(a07-a24);
  if (res[0]!=0) res[0][87]=a07;
  a16=casadi_fabs(a07);
  a16=(a35<a16);
  if (res[0]!=0) res[0][88]=a16;
  a27=(a06<a07);
  a84=(!a27);
  a81=(a01/a07);
  a81=(a16?a81:0);
  a84=(a84?a81:0);
  a84=(a16?a84:0);
  a83=(!a16);
  a74=(a83?a54:0);
  a84=(a84+a74);
  if (res[0]!=0) res[0][89]=a84;
  a08=(a08*a33);
  a08=(a38+a08);
  a17=(a17*a42);
  a08=(a08-a17);
  a08=(a08+a24);
  if (res[0]!=0) res[0][90]=a08;
  a17=casadi_fabs(a08);
  a17=(a35<a17);
  if (res[0]!=0) res[0][91]=a17;
  a84=(a06<a08);
  a74=(!a84);
  a80=(a01/a08);
  a80=(a17?a80:0);
  a74=(a74?a80:0);
  a74=(a17?a74:0);
  a77=(!a17);
  a79=(a77?a54:0);
  a74=(a74+a79);
  if (res[0]!=0) res[0][92]=a74;
  a09=(a09*a33);
  a09=(a38+a09);
  a18=(a18*a42);
  a09=(a09-a18);
  a09=(a09+a24);
  if (res[0]!=0) res[0][93]=a09;
  a18=casadi_fabs(a09);
  a18=(a35<a18);
  if (res[0]!=0) res[0][94]=a18;
  a74=(a06<a09);
  a79=(!a74);
  a70=(a01/a09);
  a70=(a18?a70:0);
  a79=(a79?a70:0);
  a79=(a18?a79:0);
  a76=(!a18);
  a73=(a76?a54:0);
  a79=(a79+a73);
  if (res[0]!=0) res[0][95]=a79;
  a10=(a10*a33);
  a10=(a38+a10);
  a19=(a19*a42);
  a10=(a10-a19);
  a10=(a10-a24);
  if (res[0]!=0) res[0][96]=a10;
  a19=casadi_fabs(a10);
  a19=(a35<a19);
  if (res[0]!=0) res[0][97]=a19;
  a79=(a06<a10);
  a73=(!a79);
  a75=(a01/a10);
  a75=(a19?a75:0);
  a73=(a73?a75:0);
  a73=(a19?a73:0);
  a66=(!a19);
  a72=(a66?a54:0);
  a73=(a73+a72);
  if (res[0]!=0) res[0][98]=a73;
  a11=(a11*a33);
  a11=(a38+a11);
  a20=(a20*a42);
  a11=(a11-a20);
  a11=(a11-a24);
  if (res[0]!=0) res[0][99]=a11;
  a20=casadi_fabs(a11);
  a20=(a35<a20);
  if (res[0]!=0) res[0][100]=a20;
  a73=(a06<a11);
  a72=(!a73);
  a69=(a01/a11);
  a69=(a20?a69:0);
  a72=(a72?a69:0);
  a72=(a20?a72:0);
  a71=(!a20);
  a62=(a71?a54:0);
  a72=(a72+a62);
  if (res[0]!=0) res[0][101]=a72;
  a12=(a12*a33);
  a38=(a38+a12);
  a21=(a21*a42);
  a38=(a38-a21);
  a38=(a38+a24);
  if (res[0]!=0) res[0][102]=a38;
  a24=casadi_fabs(a38);
  a35=(a35<a24);
  if (res[0]!=0) res[0][103]=a35;
  a06=(a06<a38);
  a24=(!a06);
  a01=(a01/a38);
  a01=(a35?a01:0);
  a24=(a24?a01:0);
  a24=(a35?a24:0);
  a21=(!a35);
  a54=(a21?a54:0);
  a24=(a24+a54);
  if (res[0]!=0) res[0][104]=a24;
  a13=(a13?a15:0);
  a37=(a37?a13:0);
  a36=(a36?a55:0);
  a37=(a37+a36);
  if (res[0]!=0) res[0][105]=a37;
  a32=(a32?a44:0);
  a14=(a14?a32:0);
  a78=(a78?a55:0);
  a14=(a14+a78);
  if (res[0]!=0) res[0][106]=a14;
  a27=(a27?a81:0);
  a16=(a16?a27:0);
  a83=(a83?a55:0);
  a16=(a16+a83);
  if (res[0]!=0) res[0][107]=a16;
  a84=(a84?a80:0);
  a17=(a17?a84:0);
  a77=(a77?a55:0);
  a17=(a17+a77);
  if (res[0]!=0) res[0][108]=a17;
  a74=(a74?a70:0);
  a18=(a18?a74:0);
  a76=(a76?a55:0);
  a18=(a18+a76);
  if (res[0]!=0) res[0][109]=a18;
  a79=(a79?a75:0);
  a19=(a19?a79:0);
  a66=(a66?a55:0);
  a19=(a19+a66);
  if (res[0]!=0) res[0][110]=a19;
  a73=(a73?a69:0);
  a20=(a20?a73:0);
  a71=(a71?a55:0);
  a20=(a20+a71);
  if (res[0]!=0) res[0][111]=a20;
  a06=(a06?a01:0);
  a35=(a35?a06:0);
  a21=(a21?a55:0);
  a35=(a35+a21);
  if (res[0]!=0) res[0][112]=a35;
  a35=sqrt(a23);
  if (res[0]!=0) res[0][113]=a35;
  a21=arg[0]? arg[0][37] : 0;
  a22=(a21*a22);
  if (res[0]!=0) res[0][114]=a22;
  a22=arg[0]? arg[0][39] : 0;
  a55=arg[0]? arg[0][41] : 0;
  a55=(a21*a55);
  a06=arg[0]? arg[0][40] : 0;
  a55=(a55/a06);
  a22=(a22+a55);
  if (res[0]!=0) res[0][115]=a22;
  a22=arg[0]? arg[0][43] : 0;
  a22=casadi_sq(a22);
  if (res[0]!=0) res[0][116]=a22;
  a22=arg[0]? arg[0][42] : 0;
  a22=(a22*a21);
  a22=(a22/a06);
  if (res[0]!=0) res[0][117]=a22;
  a22=arg[1]? arg[1][3] : 0;
  a22=(-a22);
  if (res[0]!=0) res[0][118]=a22;
  a45=(1./a45);
  if (res[0]!=0) res[0][119]=a45;
  a43=(1./a43);
  if (res[0]!=0) res[0][120]=a43;
  a34=(1./a34);
  if (res[0]!=0) res[0][121]=a34;
  a03=(1./a03);
  if (res[0]!=0) res[0][122]=a03;
  a31=(1./a31);
  if (res[0]!=0) res[0][123]=a31;
  a41=(1./a41);
  if (res[0]!=0) res[0][124]=a41;
  a25=(1./a25);
  if (res[0]!=0) res[0][125]=a25;
  a47=(1./a47);
  if (res[0]!=0) res[0][126]=a47;
  a49=(1./a49);
  if (res[0]!=0) res[0][127]=a49;
  a52=(1./a52);
  if (res[0]!=0) res[0][128]=a52;
  a26=(1./a26);
  if (res[0]!=0) res[0][129]=a26;
  a30=(1./a30);
  if (res[0]!=0) res[0][130]=a30;
  a46=(1./a46);
  if (res[0]!=0) res[0][131]=a46;
  a40=(1./a40);
  if (res[0]!=0) res[0][132]=a40;
  a28=(1./a28);
  if (res[0]!=0) res[0][133]=a28;
  a29=(1./a29);
  if (res[0]!=0) res[0][134]=a29;
  a00=(1./a00);
  if (res[0]!=0) res[0][135]=a00;
  a48=(1./a48);
  if (res[0]!=0) res[0][136]=a48;
  a51=(1./a51);
  if (res[0]!=0) res[0][137]=a51;
  a02=(1./a02);
  if (res[0]!=0) res[0][138]=a02;
  a04=(1./a04);
  if (res[0]!=0) res[0][139]=a04;
  a05=(1./a05);
  if (res[0]!=0) res[0][140]=a05;
  a07=(1./a07);
  if (res[0]!=0) res[0][141]=a07;
  a08=(1./a08);
  if (res[0]!=0) res[0][142]=a08;
  a09=(1./a09);
  if (res[0]!=0) res[0][143]=a09;
  a10=(1./a10);
  if (res[0]!=0) res[0][144]=a10;
  a11=(1./a11);
  if (res[0]!=0) res[0][145]=a11;
  a38=(1./a38);
  if (res[0]!=0) res[0][146]=a38;
  a35=(1./a35);
  if (res[0]!=0) res[0][147]=a35;
  a35=arg[0]? arg[0][44] : 0;
  a35=(1./a35);
  if (res[0]!=0) res[0][148]=a35;
  a06=(1./a06);
  if (res[0]!=0) res[0][149]=a06;
  a23=(1./a23);
  if (res[0]!=0) res[0][150]=a23;
  return 0;
}

int octo_coax_x8_paper_geometric_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int octo_coax_x8_paper_geometric_kernel_controller_setup_checkout(void) {
  return 0;
}

void octo_coax_x8_paper_geometric_kernel_controller_setup_release(int mem) {
}

void octo_coax_x8_paper_geometric_kernel_controller_setup_incref(void) {
}

void octo_coax_x8_paper_geometric_kernel_controller_setup_decref(void) {
}

casadi_int octo_coax_x8_paper_geometric_kernel_controller_setup_n_in(void) { return 3;}

casadi_int octo_coax_x8_paper_geometric_kernel_controller_setup_n_out(void) { return 1;}

casadi_real octo_coax_x8_paper_geometric_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* octo_coax_x8_paper_geometric_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* octo_coax_x8_paper_geometric_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int octo_coax_x8_paper_geometric_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int octo_coax_x8_paper_geometric_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


