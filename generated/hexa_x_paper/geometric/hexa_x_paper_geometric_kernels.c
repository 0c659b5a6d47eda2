/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) hexa_x_paper_geometric_casadi_ ## ID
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
void hexa_x_paper_geometric_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int hexa_x_paper_geometric_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int hexa_x_paper_geometric_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {31, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {41, 1, 1};
static const casadi_int casadi_s4[3] = {13, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {21, 1, 1};
static const casadi_int casadi_s7[3] = {6, 1, 1};
static const casadi_int casadi_s8[3] = {125, 1, 1};

/* hexa_x_paper_geometric_kernel_controller:(i0[31],i1[3],i2[14],i3[41],i4[13],i5,i6[21])->(o0[6],o1[3]) */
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
  a031=arg[3]? arg[3][29] : 0;
  a032=arg[6]? arg[6][1] : 0;
  a033=(a031*a032);
  a034=(a030*a033);
  a035=arg[3]? arg[3][13] : 0;
  a036=(a035*a033);
  a034=(a034-a036);
  a036=arg[3]? arg[3][15] : 0;
  a037=(a036*a033);
  a034=(a034-a037);
  a037=arg[3]? arg[3][16] : 0;
  a038=(a037*a033);
  a034=(a034+a038);
  a038=arg[3]? arg[3][17] : 0;
  a039=(a038*a033);
  a034=(a034-a039);
  a039=arg[3]? arg[3][18] : 0;
  a040=(a039*a033);
  a034=(a034+a040);
  a040=(a035+a030);
  a040=(a040+a036);
  a040=(a040+a037);
  a040=(a040+a038);
  a040=(a040+a039);
  a041=(a040*a029);
  a042=(a034*a041);
  a043=arg[3]? arg[3][7] : 0;
  a044=(a043*a033);
  a045=arg[3]? arg[3][8] : 0;
  a046=(a045*a033);
  a044=(a044-a046);
  a046=arg[3]? arg[3][9] : 0;
  a047=(a046*a033);
  a044=(a044+a047);
  a047=arg[3]? arg[3][10] : 0;
  a048=(a047*a033);
  a044=(a044-a048);
  a048=arg[3]? arg[3][11] : 0;
  a049=(a048*a033);
  a044=(a044+a049);
  a049=arg[3]? arg[3][12] : 0;
  a050=(a049*a033);
  a044=(a044-a050);
  a050=(a043+a045);
  a050=(a050+a046);
  a050=(a050+a047);
  a050=(a050+a048);
  a050=(a050+a049);
  a051=(a050*a029);
  a052=(a044*a051);
  a042=(a042-a052);
  a052=(a042*a027);
  a053=(a042*a041);
  a034=(a034-a053);
  a053=casadi_sq(a035);
  a054=casadi_sq(a030);
  a053=(a053+a054);
  a054=casadi_sq(a036);
  a053=(a053+a054);
  a054=casadi_sq(a037);
  a053=(a053+a054);
  a054=casadi_sq(a038);
  a053=(a053+a054);
  a054=casadi_sq(a039);
  a053=(a053+a054);
  a054=(a040*a027);
  a055=(a053*a041);
  a054=(a054+a055);
  a055=(a043*a035);
  a056=(a045*a030);
  a055=(a055+a056);
  a056=(a046*a036);
  a055=(a055+a056);
  a056=(a047*a037);
  a055=(a055+a056);
  a056=(a048*a038);
  a055=(a055+a056);
  a056=(a049*a039);
  a055=(a055+a056);
  a056=(a055*a051);
  a054=(a054+a056);
  a056=(a054*a041);
  a053=(a053-a056);
  a056=arg[6]? arg[6][2] : 0;
  a053=(a053*a056);
  a057=(a034*a053);
  a058=(a054*a027);
  a040=(a040-a058);
  a040=(a040*a056);
  a058=(a052*a040);
  a057=(a057-a058);
  a058=(a042*a051);
  a044=(a044+a058);
  a058=(a054*a051);
  a058=(a058-a055);
  a058=(a058*a056);
  a055=(a044*a058);
  a057=(a057+a055);
  a055=3.;
  a059=casadi_sq(a033);
  a055=(a055*a059);
  a055=(a055+a059);
  a055=(a055+a059);
  a055=(a055+a059);
  a059=(a033*a030);
  a060=(a033*a035);
  a059=(a059-a060);
  a060=(a033*a036);
  a059=(a059-a060);
  a060=(a033*a037);
  a059=(a059+a060);
  a060=(a033*a038);
  a059=(a059-a060);
  a060=(a033*a039);
  a059=(a059+a060);
  a059=(a059*a056);
  a060=(a055*a059);
  a057=(a057+a060);
  a060=(a057*a040);
  a052=(a052+a060);
  a060=(a057*a053);
  a034=(a034-a060);
  a060=(a050*a027);
  a061=(a035*a043);
  a062=(a030*a045);
  a061=(a061+a062);
  a062=(a036*a046);
  a061=(a061+a062);
  a062=(a037*a047);
  a061=(a061+a062);
  a062=(a038*a048);
  a061=(a061+a062);
  a062=(a039*a049);
  a061=(a061+a062);
  a062=(a061*a041);
  a060=(a060+a062);
  a062=casadi_sq(a043);
  a063=casadi_sq(a045);
  a062=(a062+a063);
  a063=casadi_sq(a046);
  a062=(a062+a063);
  a063=casadi_sq(a047);
  a062=(a062+a063);
  a063=casadi_sq(a048);
  a062=(a062+a063);
  a063=casadi_sq(a049);
  a062=(a062+a063);
  a063=(a062*a051);
  a060=(a060+a063);
  a063=(a060*a041);
  a063=(a063-a061);
  a061=(a060*a027);
  a061=(a061-a050);
  a050=(a061*a040);
  a064=(a063*a053);
  a050=(a050+a064);
  a064=(a060*a051);
  a062=(a062-a064);
  a064=(a062*a058);
  a050=(a050+a064);
  a064=(a033*a043);
  a065=(a033*a045);
  a064=(a064-a065);
  a065=(a033*a046);
  a064=(a064+a065);
  a065=(a033*a047);
  a064=(a064-a065);
  a065=(a033*a048);
  a064=(a064+a065);
  a065=(a033*a049);
  a064=(a064-a065);
  a065=(a064*a059);
  a050=(a050+a065);
  a065=(a050*a053);
  a063=(a063-a065);
  a065=arg[6]? arg[6][3] : 0;
  a063=(a063*a065);
  a066=(a034*a063);
  a067=(a050*a040);
  a061=(a061-a067);
  a061=(a061*a065);
  a067=(a052*a061);
  a066=(a066-a067);
  a067=(a057*a058);
  a044=(a044-a067);
  a067=(a050*a058);
  a062=(a062-a067);
  a062=(a062*a065);
  a067=(a044*a062);
  a066=(a066+a067);
  a067=(a057*a059);
  a055=(a055-a067);
  a067=(a050*a059);
  a064=(a064-a067);
  a064=(a064*a065);
  a067=(a055*a064);
  a066=(a066+a067);
  a067=(a066*a061);
  a052=(a052+a067);
  a067=arg[6]? arg[6][4] : 0;
  a052=(a052*a067);
  a052=(a052*a067);
  a068=(a042*a052);
  a027=(a027+a068);
  a068=(a066*a052);
  a061=(a061+a068);
  a061=(a061*a065);
  a068=(a060*a061);
  a027=(a027+a068);
  a068=(a057*a052);
  a040=(a040+a068);
  a068=(a050*a061);
  a040=(a040-a068);
  a040=(a040*a056);
  a068=(a054*a040);
  a027=(a027-a068);
  a027=(a027*a029);
  a068=(a035*a040);
  a068=(a027+a068);
  a069=(a043*a061);
  a068=(a068-a069);
  a052=(a033*a052);
  a068=(a068+a052);
  a069=(a020*a068);
  a070=arg[0]? arg[0][11] : 0;
  a071=arg[3]? arg[3][5] : 0;
  a072=arg[3]? arg[3][27] : 0;
  a073=arg[3]? arg[3][25] : 0;
  a074=(a072*a073);
  a074=(a000*a074);
  a074=(a071+a074);
  a075=arg[0]? arg[0][10] : 0;
  a074=(a074*a075);
  a076=arg[3]? arg[3][6] : 0;
  a077=arg[3]? arg[3][26] : 0;
  a078=(a072*a077);
  a078=(a000*a078);
  a078=(a076+a078);
  a078=(a078*a070);
  a074=(a074+a078);
  a078=arg[3]? arg[3][3] : 0;
  a079=casadi_sq(a073);
  a080=casadi_sq(a077);
  a081=(a079+a080);
  a082=(a000*a081);
  a078=(a078-a082);
  a082=arg[0]? arg[0][12] : 0;
  a078=(a078*a082);
  a074=(a074+a078);
  a078=(a070*a074);
  a083=arg[3]? arg[3][4] : 0;
  a084=(a077*a073);
  a084=(a000*a084);
  a084=(a083+a084);
  a084=(a084*a075);
  a085=arg[3]? arg[3][2] : 0;
  a086=casadi_sq(a072);
  a081=(a081+a086);
  a080=(a081-a080);
  a080=(a000*a080);
  a085=(a085-a080);
  a085=(a085*a070);
  a084=(a084+a085);
  a085=(a077*a072);
  a085=(a000*a085);
  a076=(a076+a085);
  a076=(a076*a082);
  a084=(a084+a076);
  a076=(a082*a084);
  a078=(a078-a076);
  a076=arg[4]? arg[4][4] : 0;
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
  a076=(a076*a086);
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
  a080=(a075-a080);
  a086=(a086*a080);
  a076=(a076+a086);
  a078=(a078-a076);
  a041=(a041*a078);
  a076=arg[3]? arg[3][1] : 0;
  a081=(a081-a079);
  a081=(a000*a081);
  a076=(a076-a081);
  a076=(a076*a075);
  a077=(a073*a077);
  a077=(a000*a077);
  a083=(a083+a077);
  a083=(a083*a070);
  a076=(a076+a083);
  a073=(a073*a072);
  a000=(a000*a073);
  a071=(a071+a000);
  a071=(a071*a082);
  a076=(a076+a071);
  a071=(a082*a076);
  a074=(a075*a074);
  a071=(a071-a074);
  a074=arg[4]? arg[4][5] : 0;
  a000=(a090*a019);
  a073=(a093*a022);
  a000=(a000+a073);
  a073=(a091*a025);
  a000=(a000-a073);
  a001=(a024*a001);
  a013=(a008*a013);
  a001=(a001+a013);
  a009=(a015*a009);
  a001=(a001+a009);
  a000=(a000-a001);
  a000=(a085*a000);
  a074=(a074*a000);
  a000=arg[4]? arg[4][8] : 0;
  a001=(a017*a087);
  a009=(a023*a016);
  a001=(a001+a009);
  a009=(a011*a095);
  a001=(a001+a009);
  a001=(a070-a001);
  a000=(a000*a001);
  a074=(a074+a000);
  a071=(a071-a074);
  a051=(a051*a071);
  a041=(a041-a051);
  a051=(a066*a063);
  a034=(a034-a051);
  a034=(a034*a067);
  a034=(a034*a078);
  a051=(a066*a062);
  a044=(a044-a051);
  a044=(a044*a067);
  a044=(a044*a071);
  a034=(a034+a044);
  a034=(a034*a067);
  a044=(a042*a034);
  a041=(a041-a044);
  a063=(a063*a078);
  a062=(a062*a071);
  a063=(a063+a062);
  a062=(a066*a034);
  a063=(a063-a062);
  a063=(a063*a065);
  a062=(a060*a063);
  a041=(a041+a062);
  a053=(a053*a078);
  a058=(a058*a071);
  a053=(a053+a058);
  a058=(a057*a034);
  a053=(a053-a058);
  a058=(a050*a063);
  a053=(a053-a058);
  a053=(a053*a056);
  a058=(a054*a053);
  a041=(a041-a058);
  a041=(a041*a029);
  a058=(a035*a053);
  a058=(a041+a058);
  a071=(a043*a063);
  a058=(a058-a071);
  a034=(a033*a034);
  a058=(a058-a034);
  a071=casadi_fmax(a068,a002);
  a078=(a058/a071);
  a062=(a030*a053);
  a062=(a041+a062);
  a044=(a045*a063);
  a062=(a062-a044);
  a062=(a062+a034);
  a044=(a030*a040);
  a044=(a027+a044);
  a051=(a045*a061);
  a044=(a044-a051);
  a044=(a044-a052);
  a051=casadi_fmax(a044,a002);
  a074=(a062/a051);
  a000=casadi_fmin(a078,a074);
  a001=(a036*a053);
  a001=(a041+a001);
  a009=(a046*a063);
  a001=(a001-a009);
  a001=(a001-a034);
  a009=(a036*a040);
  a009=(a027+a009);
  a013=(a046*a061);
  a009=(a009-a013);
  a009=(a009+a052);
  a013=casadi_fmax(a009,a002);
  a073=(a001/a013);
  a000=casadi_fmin(a000,a073);
  a072=(a037*a053);
  a072=(a041+a072);
  a083=(a047*a063);
  a072=(a072-a083);
  a072=(a072+a034);
  a083=(a037*a040);
  a083=(a027+a083);
  a077=(a047*a061);
  a083=(a083-a077);
  a083=(a083-a052);
  a077=casadi_fmax(a083,a002);
  a081=(a072/a077);
  a000=casadi_fmin(a000,a081);
  a079=(a038*a053);
  a079=(a041+a079);
  a086=(a048*a063);
  a079=(a079-a086);
  a079=(a079-a034);
  a086=(a038*a040);
  a086=(a027+a086);
  a080=(a048*a061);
  a086=(a086-a080);
  a086=(a086+a052);
  a080=casadi_fmax(a086,a002);
  a006=(a079/a080);
  a000=casadi_fmin(a000,a006);
  a053=(a039*a053);
  a041=(a041+a053);
  a063=(a049*a063);
  a041=(a041-a063);
  a041=(a041+a034);
  a040=(a039*a040);
  a027=(a027+a040);
  a061=(a049*a061);
  a027=(a027-a061);
  a027=(a027-a052);
  a052=casadi_fmax(a027,a002);
  a061=(a041/a052);
  a000=casadi_fmin(a000,a061);
  a078=(a078-a000);
  a040=arg[6]? arg[6][5] : 0;
  a071=(a071*a040);
  a078=(a078*a071);
  a078=casadi_fmax(a004,a078);
  a074=(a074-a000);
  a051=(a051*a040);
  a074=(a074*a051);
  a078=casadi_fmax(a078,a074);
  a073=(a073-a000);
  a013=(a013*a040);
  a073=(a073*a013);
  a078=casadi_fmax(a078,a073);
  a081=(a081-a000);
  a077=(a077*a040);
  a081=(a081*a077);
  a078=casadi_fmax(a078,a081);
  a006=(a006-a000);
  a080=(a080*a040);
  a006=(a006*a080);
  a078=casadi_fmax(a078,a006);
  a061=(a061-a000);
  a052=(a052*a040);
  a061=(a061*a052);
  a078=casadi_fmax(a078,a061);
  a078=(1./a078);
  a078=casadi_fabs(a078);
  a058=(a078*a058);
  a069=(a069+a058);
  a058=-1.0000000000000000e+30;
  a061=casadi_fabs(a068);
  a061=(a002<a061);
  a052=(a026<a068);
  a040=(!a052);
  a000=arg[6]? arg[6][6] : 0;
  a006=(a028*a000);
  a006=(a061?a006:0);
  a040=(a040?a006:0);
  a040=(a061?a040:0);
  a080=(!a061);
  a081=(a080?a058:0);
  a040=(a040+a081);
  a000=(a069*a000);
  a000=(a061?a000:0);
  a040=(a040-a000);
  a040=casadi_fmax(a058,a040);
  a081=casadi_fabs(a044);
  a081=(a002<a081);
  a077=(a026<a044);
  a073=(!a077);
  a013=arg[6]? arg[6][7] : 0;
  a074=(a028*a013);
  a074=(a081?a074:0);
  a073=(a073?a074:0);
  a073=(a081?a073:0);
  a051=(!a081);
  a071=(a051?a058:0);
  a073=(a073+a071);
  a071=(a020*a044);
  a062=(a078*a062);
  a071=(a071+a062);
  a013=(a071*a013);
  a013=(a081?a013:0);
  a073=(a073-a013);
  a040=casadi_fmax(a040,a073);
  a073=casadi_fabs(a009);
  a073=(a002<a073);
  a062=(a026<a009);
  a034=(!a062);
  a063=arg[6]? arg[6][8] : 0;
  a053=(a028*a063);
  a053=(a073?a053:0);
  a034=(a034?a053:0);
  a034=(a073?a034:0);
  a092=(!a073);
  a018=(a092?a058:0);
  a034=(a034+a018);
  a018=(a020*a009);
  a001=(a078*a001);
  a018=(a018+a001);
  a063=(a018*a063);
  a063=(a073?a063:0);
  a034=(a034-a063);
  a040=casadi_fmax(a040,a034);
  a034=casadi_fabs(a083);
  a034=(a002<a034);
  a001=(a026<a083);
  a094=(!a001);
  a096=arg[6]? arg[6][9] : 0;
  a097=(a028*a096);
  a097=(a034?a097:0);
  a094=(a094?a097:0);
  a094=(a034?a094:0);
  a098=(!a034);
  a099=(a098?a058:0);
  a094=(a094+a099);
  a099=(a020*a083);
  a072=(a078*a072);
  a099=(a099+a072);
  a096=(a099*a096);
  a096=(a034?a096:0);
  a094=(a094-a096);
  a040=casadi_fmax(a040,a094);
  a094=casadi_fabs(a086);
  a094=(a002<a094);
  a072=(a026<a086);
  a100=(!a072);
  a101=arg[6]? arg[6][10] : 0;
  a102=(a028*a101);
  a102=(a094?a102:0);
  a100=(a100?a102:0);
  a100=(a094?a100:0);
  a103=(!a094);
  a104=(a103?a058:0);
  a100=(a100+a104);
  a104=(a020*a086);
  a079=(a078*a079);
  a104=(a104+a079);
  a101=(a104*a101);
  a101=(a094?a101:0);
  a100=(a100-a101);
  a040=casadi_fmax(a040,a100);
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
  a109=(a108?a058:0);
  a105=(a105+a109);
  a020=(a020*a027);
  a078=(a078*a041);
  a020=(a020+a078);
  a106=(a020*a106);
  a106=(a100?a106:0);
  a105=(a105-a106);
  a040=casadi_fmax(a040,a105);
  a040=casadi_fmax(a026,a040);
  a105=1.0000000000000000e+30;
  a052=(a052?a006:0);
  a061=(a061?a052:0);
  a080=(a080?a105:0);
  a061=(a061+a080);
  a061=(a061-a000);
  a061=casadi_fmin(a105,a061);
  a077=(a077?a074:0);
  a081=(a081?a077:0);
  a051=(a051?a105:0);
  a081=(a081+a051);
  a081=(a081-a013);
  a061=casadi_fmin(a061,a081);
  a062=(a062?a053:0);
  a073=(a073?a062:0);
  a092=(a092?a105:0);
  a073=(a073+a092);
  a073=(a073-a063);
  a061=casadi_fmin(a061,a073);
  a001=(a001?a097:0);
  a034=(a034?a001:0);
  a098=(a098?a105:0);
  a034=(a034+a098);
  a034=(a034-a096);
  a061=casadi_fmin(a061,a034);
  a072=(a072?a102:0);
  a094=(a094?a072:0);
  a103=(a103?a105:0);
  a094=(a094+a103);
  a094=(a094-a101);
  a061=casadi_fmin(a061,a094);
  a079=(a079?a107:0);
  a100=(a100?a079:0);
  a108=(a108?a105:0);
  a100=(a100+a108);
  a100=(a100-a106);
  a061=casadi_fmin(a061,a100);
  a040=casadi_fmin(a040,a061);
  a068=(a040*a068);
  a069=(a069+a068);
  a075=(a075*a084);
  a070=(a070*a076);
  a075=(a075-a070);
  a070=arg[4]? arg[4][6] : 0;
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
  a070=(a070*a085);
  a085=arg[4]? arg[4][9] : 0;
  a019=(a019*a087);
  a022=(a022*a016);
  a019=(a019+a022);
  a025=(a025*a095);
  a019=(a019+a025);
  a082=(a082-a019);
  a085=(a085*a082);
  a070=(a070+a085);
  a075=(a075-a070);
  a070=arg[4]? arg[4][11] : 0;
  a085=(-a070);
  a075=casadi_fmax(a075,a085);
  a075=casadi_fmin(a075,a070);
  a070=(a066*a064);
  a055=(a055-a070);
  a055=(a055*a067);
  a055=(a055*a067);
  a066=(a066*a055);
  a064=(a064-a066);
  a064=(a064*a065);
  a060=(a060*a064);
  a042=(a042*a055);
  a060=(a060-a042);
  a057=(a057*a055);
  a059=(a059-a057);
  a050=(a050*a064);
  a059=(a059-a050);
  a059=(a059*a056);
  a054=(a054*a059);
  a060=(a060-a054);
  a060=(a060*a029);
  a035=(a035*a059);
  a035=(a060+a035);
  a043=(a043*a064);
  a035=(a035-a043);
  a033=(a033*a055);
  a035=(a035-a033);
  a055=casadi_fabs(a035);
  a055=(a002<a055);
  a043=(a026<a035);
  a029=(!a043);
  a054=arg[6]? arg[6][12] : 0;
  a056=(a028*a054);
  a056=(a055?a056:0);
  a029=(a029?a056:0);
  a029=(a055?a029:0);
  a050=(!a055);
  a057=(a050?a058:0);
  a029=(a029+a057);
  a054=(a069*a054);
  a054=(a055?a054:0);
  a029=(a029-a054);
  a029=casadi_fmax(a058,a029);
  a030=(a030*a059);
  a030=(a060+a030);
  a045=(a045*a064);
  a030=(a030-a045);
  a030=(a030+a033);
  a045=casadi_fabs(a030);
  a045=(a002<a045);
  a057=(a026<a030);
  a042=(!a057);
  a065=arg[6]? arg[6][13] : 0;
  a066=(a028*a065);
  a066=(a045?a066:0);
  a042=(a042?a066:0);
  a042=(a045?a042:0);
  a067=(!a045);
  a070=(a067?a058:0);
  a042=(a042+a070);
  a044=(a040*a044);
  a071=(a071+a044);
  a065=(a071*a065);
  a065=(a045?a065:0);
  a042=(a042-a065);
  a029=casadi_fmax(a029,a042);
  a036=(a036*a059);
  a036=(a060+a036);
  a046=(a046*a064);
  a036=(a036-a046);
  a036=(a036-a033);
  a046=casadi_fabs(a036);
  a046=(a002<a046);
  a042=(a026<a036);
  a044=(!a042);
  a070=arg[6]? arg[6][14] : 0;
  a085=(a028*a070);
  a085=(a046?a085:0);
  a044=(a044?a085:0);
  a044=(a046?a044:0);
  a082=(!a046);
  a019=(a082?a058:0);
  a044=(a044+a019);
  a009=(a040*a009);
  a018=(a018+a009);
  a070=(a018*a070);
  a070=(a046?a070:0);
  a044=(a044-a070);
  a029=casadi_fmax(a029,a044);
  a037=(a037*a059);
  a037=(a060+a037);
  a047=(a047*a064);
  a037=(a037-a047);
  a037=(a037+a033);
  a047=casadi_fabs(a037);
  a047=(a002<a047);
  a044=(a026<a037);
  a009=(!a044);
  a019=arg[6]? arg[6][15] : 0;
  a025=(a028*a019);
  a025=(a047?a025:0);
  a009=(a009?a025:0);
  a009=(a047?a009:0);
  a095=(!a047);
  a022=(a095?a058:0);
  a009=(a009+a022);
  a083=(a040*a083);
  a099=(a099+a083);
  a019=(a099*a019);
  a019=(a047?a019:0);
  a009=(a009-a019);
  a029=casadi_fmax(a029,a009);
  a038=(a038*a059);
  a038=(a060+a038);
  a048=(a048*a064);
  a038=(a038-a048);
  a038=(a038-a033);
  a048=casadi_fabs(a038);
  a048=(a002<a048);
  a009=(a026<a038);
  a083=(!a009);
  a022=arg[6]? arg[6][16] : 0;
  a016=(a028*a022);
  a016=(a048?a016:0);
  a083=(a083?a016:0);
  a083=(a048?a083:0);
  a087=(!a048);
  a088=(a087?a058:0);
  a083=(a083+a088);
  a086=(a040*a086);
  a104=(a104+a086);
  a022=(a104*a022);
  a022=(a048?a022:0);
  a083=(a083-a022);
  a029=casadi_fmax(a029,a083);
  a039=(a039*a059);
  a060=(a060+a039);
  a049=(a049*a064);
  a060=(a060-a049);
  a060=(a060+a033);
  a033=casadi_fabs(a060);
  a002=(a002<a033);
  a033=(a026<a060);
  a049=(!a033);
  a064=arg[6]? arg[6][17] : 0;
  a039=(a028*a064);
  a039=(a002?a039:0);
  a049=(a049?a039:0);
  a049=(a002?a049:0);
  a059=(!a002);
  a058=(a059?a058:0);
  a049=(a049+a058);
  a040=(a040*a027);
  a020=(a020+a040);
  a064=(a020*a064);
  a064=(a002?a064:0);
  a049=(a049-a064);
  a029=casadi_fmax(a029,a049);
  a029=casadi_fmin(a029,a026);
  a075=casadi_fmax(a075,a029);
  a043=(a043?a056:0);
  a055=(a055?a043:0);
  a050=(a050?a105:0);
  a055=(a055+a050);
  a055=(a055-a054);
  a055=casadi_fmin(a105,a055);
  a057=(a057?a066:0);
  a045=(a045?a057:0);
  a067=(a067?a105:0);
  a045=(a045+a067);
  a045=(a045-a065);
  a055=casadi_fmin(a055,a045);
  a042=(a042?a085:0);
  a046=(a046?a042:0);
  a082=(a082?a105:0);
  a046=(a046+a082);
  a046=(a046-a070);
  a055=casadi_fmin(a055,a046);
  a044=(a044?a025:0);
  a047=(a047?a044:0);
  a095=(a095?a105:0);
  a047=(a047+a095);
  a047=(a047-a019);
  a055=casadi_fmin(a055,a047);
  a009=(a009?a016:0);
  a048=(a048?a009:0);
  a087=(a087?a105:0);
  a048=(a048+a087);
  a048=(a048-a022);
  a055=casadi_fmin(a055,a048);
  a033=(a033?a039:0);
  a002=(a002?a033:0);
  a059=(a059?a105:0);
  a002=(a002+a059);
  a002=(a002-a064);
  a055=casadi_fmin(a055,a002);
  a055=casadi_fmax(a055,a026);
  a075=casadi_fmin(a075,a055);
  a035=(a075*a035);
  a069=(a069+a035);
  a069=casadi_fmax(a069,a026);
  a069=casadi_fmin(a069,a028);
  a069=casadi_fmax(a069,a026);
  a035=sqrt(a069);
  a055=arg[6]? arg[6][18] : 0;
  a002=(a035*a055);
  a064=arg[6]? arg[6][19] : 0;
  a002=(a002*a064);
  a059=arg[3]? arg[3][33] : 0;
  a105=arg[3]? arg[3][31] : 0;
  a033=arg[3]? arg[3][35] : 0;
  a033=(a105*a033);
  a039=arg[6]? arg[6][20] : 0;
  a033=(a033*a039);
  a059=(a059+a033);
  a031=(a105*a031);
  a035=(a031*a035);
  a035=(a035*a055);
  a035=(a035*a039);
  a035=(a059+a035);
  a033=arg[3]? arg[3][36] : 0;
  a033=(a033*a105);
  a033=(a033*a039);
  a105=arg[3]? arg[3][37] : 0;
  a105=casadi_sq(a105);
  a069=(a069*a032);
  a069=(a105+a069);
  a069=sqrt(a069);
  a069=(a033/a069);
  a035=(a035+a069);
  a002=(a002*a035);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][0]=a002;
  a030=(a075*a030);
  a071=(a071+a030);
  a071=casadi_fmax(a071,a026);
  a071=casadi_fmin(a071,a028);
  a071=casadi_fmax(a071,a026);
  a030=sqrt(a071);
  a002=(a030*a055);
  a002=(a002*a064);
  a030=(a031*a030);
  a030=(a030*a055);
  a030=(a030*a039);
  a030=(a059+a030);
  a071=(a071*a032);
  a071=(a105+a071);
  a071=sqrt(a071);
  a071=(a033/a071);
  a030=(a030+a071);
  a002=(a002*a030);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][1]=a002;
  a036=(a075*a036);
  a018=(a018+a036);
  a018=casadi_fmax(a018,a026);
  a018=casadi_fmin(a018,a028);
  a018=casadi_fmax(a018,a026);
  a036=sqrt(a018);
  a002=(a036*a055);
  a002=(a002*a064);
  a036=(a031*a036);
  a036=(a036*a055);
  a036=(a036*a039);
  a036=(a059+a036);
  a018=(a018*a032);
  a018=(a105+a018);
  a018=sqrt(a018);
  a018=(a033/a018);
  a036=(a036+a018);
  a002=(a002*a036);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][2]=a002;
  a037=(a075*a037);
  a099=(a099+a037);
  a099=casadi_fmax(a099,a026);
  a099=casadi_fmin(a099,a028);
  a099=casadi_fmax(a099,a026);
  a037=sqrt(a099);
  a002=(a037*a055);
  a002=(a002*a064);
  a037=(a031*a037);
  a037=(a037*a055);
  a037=(a037*a039);
  a037=(a059+a037);
  a099=(a099*a032);
  a099=(a105+a099);
  a099=sqrt(a099);
  a099=(a033/a099);
  a037=(a037+a099);
  a002=(a002*a037);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][3]=a002;
  a038=(a075*a038);
  a104=(a104+a038);
  a104=casadi_fmax(a104,a026);
  a104=casadi_fmin(a104,a028);
  a104=casadi_fmax(a104,a026);
  a038=sqrt(a104);
  a002=(a038*a055);
  a002=(a002*a064);
  a038=(a031*a038);
  a038=(a038*a055);
  a038=(a038*a039);
  a038=(a059+a038);
  a104=(a104*a032);
  a104=(a105+a104);
  a104=sqrt(a104);
  a104=(a033/a104);
  a038=(a038+a104);
  a002=(a002*a038);
  a002=casadi_fmax(a002,a026);
  a002=casadi_fmin(a002,a004);
  if (res[0]!=0) res[0][4]=a002;
  a075=(a075*a060);
  a020=(a020+a075);
  a020=casadi_fmax(a020,a026);
  a020=casadi_fmin(a020,a028);
  a020=casadi_fmax(a020,a026);
  a028=sqrt(a020);
  a075=(a028*a055);
  a075=(a075*a064);
  a031=(a031*a028);
  a031=(a031*a055);
  a031=(a031*a039);
  a059=(a059+a031);
  a020=(a020*a032);
  a105=(a105+a020);
  a105=sqrt(a105);
  a033=(a033/a105);
  a059=(a059+a033);
  a075=(a075*a059);
  a075=casadi_fmax(a075,a026);
  a075=casadi_fmin(a075,a004);
  if (res[0]!=0) res[0][5]=a075;
  a075=arg[5]? arg[5][0] : 0;
  a003=(a003*a075);
  a007=(a007+a003);
  a003=arg[4]? arg[4][3] : 0;
  a004=(-a003);
  a007=casadi_fmax(a007,a004);
  a007=casadi_fmin(a007,a003);
  if (res[1]!=0) res[1][0]=a007;
  a014=(a014*a075);
  a005=(a005+a014);
  a005=casadi_fmax(a005,a004);
  a005=casadi_fmin(a005,a003);
  if (res[1]!=0) res[1][1]=a005;
  a010=(a010*a075);
  a012=(a012+a010);
  a012=casadi_fmax(a012,a004);
  a012=casadi_fmin(a012,a003);
  if (res[1]!=0) res[1][2]=a012;
  return 0;
}

int hexa_x_paper_geometric_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int hexa_x_paper_geometric_kernel_controller_checkout(void) {
  return 0;
}

void hexa_x_paper_geometric_kernel_controller_release(int mem) {
}

void hexa_x_paper_geometric_kernel_controller_incref(void) {
}

void hexa_x_paper_geometric_kernel_controller_decref(void) {
}

casadi_int hexa_x_paper_geometric_kernel_controller_n_in(void) { return 7;}

casadi_int hexa_x_paper_geometric_kernel_controller_n_out(void) { return 2;}

casadi_real hexa_x_paper_geometric_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_controller_name_in(casadi_int i) {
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

const char* hexa_x_paper_geometric_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* hexa_x_paper_geometric_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int hexa_x_paper_geometric_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_paper_geometric_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_paper_geometric_kernel_controller_reciprocals:(i0[41],i1[13])->(o0[21]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  a00=36.;
  a01=arg[0]? arg[0][13] : 0;
  a02=arg[0]? arg[0][14] : 0;
  a03=(a01+a02);
  a04=arg[0]? arg[0][15] : 0;
  a03=(a03+a04);
  a05=arg[0]? arg[0][16] : 0;
  a03=(a03+a05);
  a06=arg[0]? arg[0][17] : 0;
  a03=(a03+a06);
  a07=arg[0]? arg[0][18] : 0;
  a03=(a03+a07);
  a08=casadi_sq(a03);
  a00=(a00+a08);
  a08=arg[0]? arg[0][7] : 0;
  a09=arg[0]? arg[0][8] : 0;
  a10=(a08+a09);
  a11=arg[0]? arg[0][9] : 0;
  a10=(a10+a11);
  a12=arg[0]? arg[0][10] : 0;
  a10=(a10+a12);
  a13=arg[0]? arg[0][11] : 0;
  a10=(a10+a13);
  a14=arg[0]? arg[0][12] : 0;
  a10=(a10+a14);
  a15=casadi_sq(a10);
  a00=(a00+a15);
  a00=sqrt(a00);
  a15=(1./a00);
  if (res[0]!=0) res[0][0]=a15;
  a15=arg[0]? arg[0][28] : 0;
  a16=(1./a15);
  if (res[0]!=0) res[0][1]=a16;
  a16=6.;
  a16=(a16/a00);
  a17=(a03*a16);
  a18=casadi_sq(a01);
  a19=casadi_sq(a02);
  a18=(a18+a19);
  a19=casadi_sq(a04);
  a18=(a18+a19);
  a19=casadi_sq(a05);
  a18=(a18+a19);
  a19=casadi_sq(a06);
  a18=(a18+a19);
  a19=casadi_sq(a07);
  a18=(a18+a19);
  a19=(a03/a00);
  a20=(a18*a19);
  a17=(a17+a20);
  a20=(a08*a01);
  a21=(a09*a02);
  a20=(a20+a21);
  a21=(a11*a04);
  a20=(a20+a21);
  a21=(a12*a05);
  a20=(a20+a21);
  a21=(a13*a06);
  a20=(a20+a21);
  a21=(a14*a07);
  a20=(a20+a21);
  a21=(a10/a00);
  a22=(a20*a21);
  a17=(a17+a22);
  a22=(a17*a16);
  a03=(a03-a22);
  a22=casadi_sq(a03);
  a23=(a17*a19);
  a18=(a18-a23);
  a23=casadi_sq(a18);
  a22=(a22+a23);
  a23=(a17*a21);
  a23=(a23-a20);
  a20=casadi_sq(a23);
  a22=(a22+a20);
  a20=arg[0]? arg[0][29] : 0;
  a20=(a20/a15);
  a24=(a20*a02);
  a25=(a20*a01);
  a24=(a24-a25);
  a25=(a20*a04);
  a24=(a24-a25);
  a25=(a20*a05);
  a24=(a24+a25);
  a25=(a20*a06);
  a24=(a24-a25);
  a25=(a20*a07);
  a24=(a24+a25);
  a25=casadi_sq(a24);
  a22=(a22+a25);
  a22=sqrt(a22);
  a25=(1./a22);
  if (res[0]!=0) res[0][2]=a25;
  a25=(a10*a16);
  a26=(a01*a08);
  a27=(a02*a09);
  a26=(a26+a27);
  a27=(a04*a11);
  a26=(a26+a27);
  a27=(a05*a12);
  a26=(a26+a27);
  a27=(a06*a13);
  a26=(a26+a27);
  a27=(a07*a14);
  a26=(a26+a27);
  a27=(a26*a19);
  a25=(a25+a27);
  a27=casadi_sq(a08);
  a28=casadi_sq(a09);
  a27=(a27+a28);
  a28=casadi_sq(a11);
  a27=(a27+a28);
  a28=casadi_sq(a12);
  a27=(a27+a28);
  a28=casadi_sq(a13);
  a27=(a27+a28);
  a28=casadi_sq(a14);
  a27=(a27+a28);
  a28=(a27*a21);
  a25=(a25+a28);
  a28=(a25*a16);
  a28=(a28-a10);
  a03=(a03/a22);
  a10=(a28*a03);
  a29=(a25*a19);
  a29=(a29-a26);
  a18=(a18/a22);
  a26=(a29*a18);
  a10=(a10+a26);
  a26=(a25*a21);
  a27=(a27-a26);
  a23=(a23/a22);
  a26=(a27*a23);
  a10=(a10+a26);
  a26=(a20*a08);
  a30=(a20*a09);
  a26=(a26-a30);
  a30=(a20*a11);
  a26=(a26+a30);
  a30=(a20*a12);
  a26=(a26-a30);
  a30=(a20*a13);
  a26=(a26+a30);
  a30=(a20*a14);
  a26=(a26-a30);
  a24=(a24/a22);
  a30=(a26*a24);
  a10=(a10+a30);
  a30=(a10*a03);
  a28=(a28-a30);
  a30=casadi_sq(a28);
  a31=(a10*a18);
  a29=(a29-a31);
  a31=casadi_sq(a29);
  a30=(a30+a31);
  a31=(a10*a23);
  a27=(a27-a31);
  a31=casadi_sq(a27);
  a30=(a30+a31);
  a31=(a10*a24);
  a26=(a26-a31);
  a31=casadi_sq(a26);
  a30=(a30+a31);
  a30=sqrt(a30);
  a31=(1./a30);
  if (res[0]!=0) res[0][3]=a31;
  a31=(a02*a20);
  a32=(a01*a20);
  a31=(a31-a32);
  a32=(a04*a20);
  a31=(a31-a32);
  a32=(a05*a20);
  a31=(a31+a32);
  a32=(a06*a20);
  a31=(a31-a32);
  a32=(a07*a20);
  a31=(a31+a32);
  a32=(a31*a19);
  a33=(a08*a20);
  a34=(a09*a20);
  a33=(a33-a34);
  a34=(a11*a20);
  a33=(a33+a34);
  a34=(a12*a20);
  a33=(a33-a34);
  a34=(a13*a20);
  a33=(a33+a34);
  a34=(a14*a20);
  a33=(a33-a34);
  a34=(a33*a21);
  a32=(a32-a34);
  a34=(a32*a16);
  a19=(a32*a19);
  a31=(a31-a19);
  a19=(a31*a18);
  a35=(a34*a03);
  a19=(a19-a35);
  a21=(a32*a21);
  a33=(a33+a21);
  a21=(a33*a23);
  a19=(a19+a21);
  a21=3.;
  a35=casadi_sq(a20);
  a21=(a21*a35);
  a21=(a21+a35);
  a21=(a21+a35);
  a21=(a21+a35);
  a35=(a21*a24);
  a19=(a19+a35);
  a35=(a19*a03);
  a34=(a34+a35);
  a18=(a19*a18);
  a31=(a31-a18);
  a29=(a29/a30);
  a18=(a31*a29);
  a28=(a28/a30);
  a35=(a34*a28);
  a18=(a18-a35);
  a23=(a19*a23);
  a33=(a33-a23);
  a27=(a27/a30);
  a23=(a33*a27);
  a18=(a18+a23);
  a23=(a19*a24);
  a21=(a21-a23);
  a26=(a26/a30);
  a23=(a21*a26);
  a18=(a18+a23);
  a23=(a18*a28);
  a34=(a34+a23);
  a23=casadi_sq(a34);
  a29=(a18*a29);
  a31=(a31-a29);
  a31=casadi_sq(a31);
  a23=(a23+a31);
  a27=(a18*a27);
  a33=(a33-a27);
  a33=casadi_sq(a33);
  a23=(a23+a33);
  a33=(a18*a26);
  a21=(a21-a33);
  a33=casadi_sq(a21);
  a23=(a23+a33);
  a23=sqrt(a23);
  a33=(1./a23);
  if (res[0]!=0) res[0][4]=a33;
  a33=arg[1]? arg[1][12] : 0;
  a33=(1./a33);
  if (res[0]!=0) res[0][5]=a33;
  a34=(a34/a23);
  a34=(a34/a23);
  a33=(a32*a34);
  a16=(a16+a33);
  a33=(a18*a34);
  a28=(a28+a33);
  a28=(a28/a30);
  a33=(a25*a28);
  a16=(a16+a33);
  a33=(a19*a34);
  a03=(a03+a33);
  a33=(a10*a28);
  a03=(a03-a33);
  a03=(a03/a22);
  a33=(a17*a03);
  a16=(a16-a33);
  a16=(a16/a00);
  a33=(a01*a03);
  a33=(a16+a33);
  a27=(a08*a28);
  a33=(a33-a27);
  a34=(a20*a34);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][6]=a33;
  a33=(a02*a03);
  a33=(a16+a33);
  a27=(a09*a28);
  a33=(a33-a27);
  a33=(a33-a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][7]=a33;
  a33=(a04*a03);
  a33=(a16+a33);
  a27=(a11*a28);
  a33=(a33-a27);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][8]=a33;
  a33=(a05*a03);
  a33=(a16+a33);
  a27=(a12*a28);
  a33=(a33-a27);
  a33=(a33-a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][9]=a33;
  a33=(a06*a03);
  a33=(a16+a33);
  a27=(a13*a28);
  a33=(a33-a27);
  a33=(a33+a34);
  a33=(1./a33);
  if (res[0]!=0) res[0][10]=a33;
  a03=(a07*a03);
  a16=(a16+a03);
  a28=(a14*a28);
  a16=(a16-a28);
  a16=(a16-a34);
  a16=(1./a16);
  if (res[0]!=0) res[0][11]=a16;
  a21=(a21/a23);
  a21=(a21/a23);
  a18=(a18*a21);
  a26=(a26-a18);
  a26=(a26/a30);
  a25=(a25*a26);
  a32=(a32*a21);
  a25=(a25-a32);
  a19=(a19*a21);
  a24=(a24-a19);
  a10=(a10*a26);
  a24=(a24-a10);
  a24=(a24/a22);
  a17=(a17*a24);
  a25=(a25-a17);
  a25=(a25/a00);
  a01=(a01*a24);
  a01=(a25+a01);
  a08=(a08*a26);
  a01=(a01-a08);
  a20=(a20*a21);
  a01=(a01-a20);
  a01=(1./a01);
  if (res[0]!=0) res[0][12]=a01;
  a02=(a02*a24);
  a02=(a25+a02);
  a09=(a09*a26);
  a02=(a02-a09);
  a02=(a02+a20);
  a02=(1./a02);
  if (res[0]!=0) res[0][13]=a02;
  a04=(a04*a24);
  a04=(a25+a04);
  a11=(a11*a26);
  a04=(a04-a11);
  a04=(a04-a20);
  a04=(1./a04);
  if (res[0]!=0) res[0][14]=a04;
  a05=(a05*a24);
  a05=(a25+a05);
  a12=(a12*a26);
  a05=(a05-a12);
  a05=(a05+a20);
  a05=(1./a05);
  if (res[0]!=0) res[0][15]=a05;
  a06=(a06*a24);
  a06=(a25+a06);
  a13=(a13*a26);
  a06=(a06-a13);
  a06=(a06-a20);
  a06=(1./a06);
  if (res[0]!=0) res[0][16]=a06;
  a07=(a07*a24);
  a25=(a25+a07);
  a14=(a14*a26);
  a25=(a25-a14);
  a25=(a25+a20);
  a25=(1./a25);
  if (res[0]!=0) res[0][17]=a25;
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

int hexa_x_paper_geometric_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void hexa_x_paper_geometric_kernel_controller_reciprocals_release(int mem) {
}

void hexa_x_paper_geometric_kernel_controller_reciprocals_incref(void) {
}

void hexa_x_paper_geometric_kernel_controller_reciprocals_decref(void) {
}

casadi_int hexa_x_paper_geometric_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int hexa_x_paper_geometric_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real hexa_x_paper_geometric_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int hexa_x_paper_geometric_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_paper_geometric_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_paper_geometric_kernel_ground:(x[31])->(x_ground[31]) */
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

int hexa_x_paper_geometric_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_ground_checkout(void) {
  return 0;
}

void hexa_x_paper_geometric_kernel_ground_release(int mem) {
}

void hexa_x_paper_geometric_kernel_ground_incref(void) {
}

void hexa_x_paper_geometric_kernel_ground_decref(void) {
}

casadi_int hexa_x_paper_geometric_kernel_ground_n_in(void) { return 1;}

casadi_int hexa_x_paper_geometric_kernel_ground_n_out(void) { return 1;}

casadi_real hexa_x_paper_geometric_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int hexa_x_paper_geometric_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_paper_geometric_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_paper_geometric_kernel_dynamics_setup:(i0[41])->(o0[14]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][40] : 0;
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
  a03=arg[0]? arg[0][37] : 0;
  a03=casadi_sq(a03);
  if (res[0]!=0) res[0][8]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][9]=a01;
  a08=(1./a08);
  if (res[0]!=0) res[0][10]=a08;
  a08=arg[0]? arg[0][30] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][11]=a08;
  a08=arg[0]? arg[0][32] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][12]=a08;
  a08=arg[0]? arg[0][39] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][13]=a08;
  return 0;
}

int hexa_x_paper_geometric_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void hexa_x_paper_geometric_kernel_dynamics_setup_release(int mem) {
}

void hexa_x_paper_geometric_kernel_dynamics_setup_incref(void) {
}

void hexa_x_paper_geometric_kernel_dynamics_setup_decref(void) {
}

casadi_int hexa_x_paper_geometric_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int hexa_x_paper_geometric_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real hexa_x_paper_geometric_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int hexa_x_paper_geometric_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_paper_geometric_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* hexa_x_paper_geometric_kernel_controller_setup:(i0[41],i1[13],i2)->(o0[125]) */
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
  a05=arg[0]? arg[0][14] : 0;
  a06=(a04+a05);
  a07=arg[0]? arg[0][15] : 0;
  a06=(a06+a07);
  a08=arg[0]? arg[0][16] : 0;
  a06=(a06+a08);
  a09=arg[0]? arg[0][17] : 0;
  a06=(a06+a09);
  a10=arg[0]? arg[0][18] : 0;
  a06=(a06+a10);
  a11=casadi_sq(a06);
  a03=(a03+a11);
  a11=arg[0]? arg[0][7] : 0;
  a12=arg[0]? arg[0][8] : 0;
  a13=(a11+a12);
  a14=arg[0]? arg[0][9] : 0;
  a13=(a13+a14);
  a15=arg[0]? arg[0][10] : 0;
  a13=(a13+a15);
  a16=arg[0]? arg[0][11] : 0;
  a13=(a13+a16);
  a17=arg[0]? arg[0][12] : 0;
  a13=(a13+a17);
  a18=casadi_sq(a13);
  a03=(a03+a18);
  a03=sqrt(a03);
  a02=(a02/a03);
  a18=arg[0]? arg[0][29] : 0;
  a19=arg[0]? arg[0][28] : 0;
  a20=(a18/a19);
  a21=(a05*a20);
  a22=(a04*a20);
  a21=(a21-a22);
  a22=(a07*a20);
  a21=(a21-a22);
  a22=(a08*a20);
  a21=(a21+a22);
  a22=(a09*a20);
  a21=(a21-a22);
  a22=(a10*a20);
  a21=(a21+a22);
  a22=(a06/a03);
  a23=(a21*a22);
  a24=(a11*a20);
  a25=(a12*a20);
  a24=(a24-a25);
  a25=(a14*a20);
  a24=(a24+a25);
  a25=(a15*a20);
  a24=(a24-a25);
  a25=(a16*a20);
  a24=(a24+a25);
  a25=(a17*a20);
  a24=(a24-a25);
  a25=(a13/a03);
  a26=(a24*a25);
  a23=(a23-a26);
  a26=(a23*a02);
  a27=(a23*a22);
  a21=(a21-a27);
  a27=casadi_sq(a04);
  a28=casadi_sq(a05);
  a27=(a27+a28);
  a28=casadi_sq(a07);
  a27=(a27+a28);
  a28=casadi_sq(a08);
  a27=(a27+a28);
  a28=casadi_sq(a09);
  a27=(a27+a28);
  a28=casadi_sq(a10);
  a27=(a27+a28);
  a28=(a06*a02);
  a29=(a27*a22);
  a28=(a28+a29);
  a29=(a11*a04);
  a30=(a12*a05);
  a29=(a29+a30);
  a30=(a14*a07);
  a29=(a29+a30);
  a30=(a15*a08);
  a29=(a29+a30);
  a30=(a16*a09);
  a29=(a29+a30);
  a30=(a17*a10);
  a29=(a29+a30);
  a30=(a29*a25);
  a28=(a28+a30);
  a30=(a28*a22);
  a27=(a27-a30);
  a30=(a28*a02);
  a06=(a06-a30);
  a30=casadi_sq(a06);
  a31=casadi_sq(a27);
  a30=(a30+a31);
  a31=(a28*a25);
  a31=(a31-a29);
  a29=casadi_sq(a31);
  a30=(a30+a29);
  a29=(a20*a05);
  a32=(a20*a04);
  a29=(a29-a32);
  a32=(a20*a07);
  a29=(a29-a32);
  a32=(a20*a08);
  a29=(a29+a32);
  a32=(a20*a09);
  a29=(a29-a32);
  a32=(a20*a10);
  a29=(a29+a32);
  a32=casadi_sq(a29);
  a30=(a30+a32);
  a30=sqrt(a30);
  a27=(a27/a30);
  a32=(a21*a27);
  a06=(a06/a30);
  a33=(a26*a06);
  a32=(a32-a33);
  a33=(a23*a25);
  a24=(a24+a33);
  a31=(a31/a30);
  a33=(a24*a31);
  a32=(a32+a33);
  a33=3.;
  a34=casadi_sq(a20);
  a33=(a33*a34);
  a33=(a33+a34);
  a33=(a33+a34);
  a33=(a33+a34);
  a29=(a29/a30);
  a34=(a33*a29);
  a32=(a32+a34);
  a34=(a32*a06);
  a26=(a26+a34);
  a34=(a32*a27);
  a21=(a21-a34);
  a34=(a13*a02);
  a35=(a04*a11);
  a36=(a05*a12);
  a35=(a35+a36);
  a36=(a07*a14);
  a35=(a35+a36);
  a36=(a08*a15);
  a35=(a35+a36);
  a36=(a09*a16);
  a35=(a35+a36);
  a36=(a10*a17);
  a35=(a35+a36);
  a36=(a35*a22);
  a34=(a34+a36);
  a36=casadi_sq(a11);
  a37=casadi_sq(a12);
  a36=(a36+a37);
  a37=casadi_sq(a14);
  a36=(a36+a37);
  a37=casadi_sq(a15);
  a36=(a36+a37);
  a37=casadi_sq(a16);
  a36=(a36+a37);
  a37=casadi_sq(a17);
  a36=(a36+a37);
  a37=(a36*a25);
  a34=(a34+a37);
  a37=(a34*a22);
  a37=(a37-a35);
  a35=(a34*a02);
  a35=(a35-a13);
  a13=(a35*a06);
  a38=(a37*a27);
  a13=(a13+a38);
  a38=(a34*a25);
  a36=(a36-a38);
  a38=(a36*a31);
  a13=(a13+a38);
  a38=(a20*a11);
  a39=(a20*a12);
  a38=(a38-a39);
  a39=(a20*a14);
  a38=(a38+a39);
  a39=(a20*a15);
  a38=(a38-a39);
  a39=(a20*a16);
  a38=(a38+a39);
  a39=(a20*a17);
  a38=(a38-a39);
  a39=(a38*a29);
  a13=(a13+a39);
  a39=(a13*a27);
  a37=(a37-a39);
  a39=(a13*a06);
  a35=(a35-a39);
  a39=casadi_sq(a35);
  a40=casadi_sq(a37);
  a39=(a39+a40);
  a40=(a13*a31);
  a36=(a36-a40);
  a40=casadi_sq(a36);
  a39=(a39+a40);
  a40=(a13*a29);
  a38=(a38-a40);
  a40=casadi_sq(a38);
  a39=(a39+a40);
  a39=sqrt(a39);
  a37=(a37/a39);
  a40=(a21*a37);
  a35=(a35/a39);
  a41=(a26*a35);
  a40=(a40-a41);
  a41=(a32*a31);
  a24=(a24-a41);
  a36=(a36/a39);
  a41=(a24*a36);
  a40=(a40+a41);
  a41=(a32*a29);
  a33=(a33-a41);
  a38=(a38/a39);
  a41=(a33*a38);
  a40=(a40+a41);
  a41=(a40*a35);
  a26=(a26+a41);
  a41=casadi_sq(a26);
  a42=(a40*a37);
  a21=(a21-a42);
  a42=casadi_sq(a21);
  a41=(a41+a42);
  a42=(a40*a36);
  a24=(a24-a42);
  a42=casadi_sq(a24);
  a41=(a41+a42);
  a42=(a40*a38);
  a33=(a33-a42);
  a42=casadi_sq(a33);
  a41=(a41+a42);
  a41=sqrt(a41);
  a26=(a26/a41);
  a26=(a26/a41);
  a42=(a23*a26);
  a02=(a02+a42);
  a42=(a40*a26);
  a35=(a35+a42);
  a35=(a35/a39);
  a42=(a34*a35);
  a02=(a02+a42);
  a42=(a32*a26);
  a06=(a06+a42);
  a42=(a13*a35);
  a06=(a06-a42);
  a06=(a06/a30);
  a42=(a28*a06);
  a02=(a02-a42);
  a02=(a02/a03);
  a42=(a04*a06);
  a42=(a02+a42);
  a43=(a11*a35);
  a42=(a42-a43);
  a26=(a20*a26);
  a42=(a42+a26);
  if (res[0]!=0) res[0][4]=a42;
  a43=arg[0]? arg[0][5] : 0;
  a44=arg[0]? arg[0][27] : 0;
  a45=arg[0]? arg[0][25] : 0;
  a46=(a44*a45);
  a46=(a00*a46);
  a46=(a43+a46);
  if (res[0]!=0) res[0][5]=a46;
  a46=arg[0]? arg[0][6] : 0;
  a47=arg[0]? arg[0][26] : 0;
  a48=(a44*a47);
  a48=(a00*a48);
  a48=(a46+a48);
  if (res[0]!=0) res[0][6]=a48;
  a48=arg[0]? arg[0][3] : 0;
  a49=casadi_sq(a45);
  a50=casadi_sq(a47);
  a51=(a49+a50);
  a52=(a00*a51);
  a48=(a48-a52);
  if (res[0]!=0) res[0][7]=a48;
  a48=arg[0]? arg[0][4] : 0;
  a52=(a47*a45);
  a52=(a00*a52);
  a52=(a48+a52);
  if (res[0]!=0) res[0][8]=a52;
  a52=arg[0]? arg[0][2] : 0;
  a53=casadi_sq(a44);
  a51=(a51+a53);
  a50=(a51-a50);
  a50=(a00*a50);
  a52=(a52-a50);
  if (res[0]!=0) res[0][9]=a52;
  a52=(a47*a44);
  a52=(a00*a52);
  a46=(a46+a52);
  if (res[0]!=0) res[0][10]=a46;
  if (res[0]!=0) res[0][11]=a22;
  a22=arg[0]? arg[0][1] : 0;
  a51=(a51-a49);
  a51=(a00*a51);
  a22=(a22-a51);
  if (res[0]!=0) res[0][12]=a22;
  a47=(a45*a47);
  a47=(a00*a47);
  a48=(a48+a47);
  if (res[0]!=0) res[0][13]=a48;
  a45=(a45*a44);
  a00=(a00*a45);
  a43=(a43+a00);
  if (res[0]!=0) res[0][14]=a43;
  if (res[0]!=0) res[0][15]=a25;
  a21=(a21/a41);
  if (res[0]!=0) res[0][16]=a21;
  a24=(a24/a41);
  if (res[0]!=0) res[0][17]=a24;
  if (res[0]!=0) res[0][18]=a41;
  if (res[0]!=0) res[0][19]=a23;
  if (res[0]!=0) res[0][20]=a37;
  if (res[0]!=0) res[0][21]=a36;
  if (res[0]!=0) res[0][22]=a40;
  if (res[0]!=0) res[0][23]=a39;
  if (res[0]!=0) res[0][24]=a34;
  if (res[0]!=0) res[0][25]=a27;
  if (res[0]!=0) res[0][26]=a31;
  if (res[0]!=0) res[0][27]=a32;
  if (res[0]!=0) res[0][28]=a13;
  if (res[0]!=0) res[0][29]=a30;
  if (res[0]!=0) res[0][30]=a28;
  if (res[0]!=0) res[0][31]=a03;
  if (res[0]!=0) res[0][32]=a20;
  a31=9.9999999999999998e-13;
  a27=casadi_fmax(a42,a31);
  if (res[0]!=0) res[0][33]=a27;
  a36=(a05*a06);
  a36=(a02+a36);
  a37=(a12*a35);
  a36=(a36-a37);
  a36=(a36-a26);
  a37=casadi_fmax(a36,a31);
  if (res[0]!=0) res[0][34]=a37;
  a24=(a07*a06);
  a24=(a02+a24);
  a21=(a14*a35);
  a24=(a24-a21);
  a24=(a24+a26);
  a21=casadi_fmax(a24,a31);
  if (res[0]!=0) res[0][35]=a21;
  a25=(a08*a06);
  a25=(a02+a25);
  a43=(a15*a35);
  a25=(a25-a43);
  a25=(a25-a26);
  a43=casadi_fmax(a25,a31);
  if (res[0]!=0) res[0][36]=a43;
  a00=(a09*a06);
  a00=(a02+a00);
  a45=(a16*a35);
  a00=(a00-a45);
  a00=(a00+a26);
  a45=casadi_fmax(a00,a31);
  if (res[0]!=0) res[0][37]=a45;
  a06=(a10*a06);
  a02=(a02+a06);
  a35=(a17*a35);
  a02=(a02-a35);
  a02=(a02-a26);
  a26=casadi_fmax(a02,a31);
  if (res[0]!=0) res[0][38]=a26;
  a35=(a27/a01);
  if (res[0]!=0) res[0][39]=a35;
  a35=(a37/a01);
  if (res[0]!=0) res[0][40]=a35;
  a35=(a21/a01);
  if (res[0]!=0) res[0][41]=a35;
  a35=(a43/a01);
  if (res[0]!=0) res[0][42]=a35;
  a35=(a45/a01);
  if (res[0]!=0) res[0][43]=a35;
  a35=(a26/a01);
  if (res[0]!=0) res[0][44]=a35;
  a35=casadi_fabs(a42);
  a35=(a31<a35);
  if (res[0]!=0) res[0][45]=a35;
  a06=0.;
  a44=(a06<a42);
  a48=(!a44);
  a47=(a01/a42);
  a47=(a35?a47:0);
  a48=(a48?a47:0);
  a48=(a35?a48:0);
  a22=(!a35);
  a51=-1.0000000000000000e+30;
  a49=(a22?a51:0);
  a48=(a48+a49);
  if (res[0]!=0) res[0][46]=a48;
  if (res[0]!=0) res[0][47]=a36;
  a48=casadi_fabs(a36);
  a48=(a31<a48);
  if (res[0]!=0) res[0][48]=a48;
  a49=(a06<a36);
  a46=(!a49);
  a52=(a01/a36);
  a52=(a48?a52:0);
  a46=(a46?a52:0);
  a46=(a48?a46:0);
  a50=(!a48);
  a53=(a50?a51:0);
  a46=(a46+a53);
  if (res[0]!=0) res[0][49]=a46;
  if (res[0]!=0) res[0][50]=a24;
  a46=casadi_fabs(a24);
  a46=(a31<a46);
  if (res[0]!=0) res[0][51]=a46;
  a53=(a06<a24);
  a54=(!a53);
  a55=(a01/a24);
  a55=(a46?a55:0);
  a54=(a54?a55:0);
  a54=(a46?a54:0);
  a56=(!a46);
  a57=(a56?a51:0);
  a54=(a54+a57);
  if (res[0]!=0) res[0][52]=a54;
  if (res[0]!=0) res[0][53]=a25;
  a54=casadi_fabs(a25);
  a54=(a31<a54);
  if (res[0]!=0) res[0][54]=a54;
  a57=(a06<a25);
  a58=(!a57);
  a59=(a01/a25);
  a59=(a54?a59:0);
  a58=(a58?a59:0);
  a58=(a54?a58:0);
  a60=(!a54);
  a61=(a60?a51:0);
  a58=(a58+a61);
  if (res[0]!=0) res[0][55]=a58;
  if (res[0]!=0) res[0][56]=a00;
  a58=casadi_fabs(a00);
  a58=(a31<a58);
  if (res[0]!=0) res[0][57]=a58;
  a61=(a06<a00);
  a62=(!a61);
  a63=(a01/a00);
  a63=(a58?a63:0);
  a62=(a62?a63:0);
  a62=(a58?a62:0);
  a64=(!a58);
  a65=(a64?a51:0);
  a62=(a62+a65);
  if (res[0]!=0) res[0][58]=a62;
  if (res[0]!=0) res[0][59]=a02;
  a62=casadi_fabs(a02);
  a62=(a31<a62);
  if (res[0]!=0) res[0][60]=a62;
  a65=(a06<a02);
  a66=(!a65);
  a67=(a01/a02);
  a67=(a62?a67:0);
  a66=(a66?a67:0);
  a66=(a62?a66:0);
  a68=(!a62);
  a69=(a68?a51:0);
  a66=(a66+a69);
  if (res[0]!=0) res[0][61]=a66;
  a44=(a44?a47:0);
  a35=(a35?a44:0);
  a44=1.0000000000000000e+30;
  a22=(a22?a44:0);
  a35=(a35+a22);
  if (res[0]!=0) res[0][62]=a35;
  a49=(a49?a52:0);
  a48=(a48?a49:0);
  a50=(a50?a44:0);
  a48=(a48+a50);
  if (res[0]!=0) res[0][63]=a48;
  a53=(a53?a55:0);
  a46=(a46?a53:0);
  a56=(a56?a44:0);
  a46=(a46+a56);
  if (res[0]!=0) res[0][64]=a46;
  a57=(a57?a59:0);
  a54=(a54?a57:0);
  a60=(a60?a44:0);
  a54=(a54+a60);
  if (res[0]!=0) res[0][65]=a54;
  a61=(a61?a63:0);
  a58=(a58?a61:0);
  a64=(a64?a44:0);
  a58=(a58+a64);
  if (res[0]!=0) res[0][66]=a58;
  a65=(a65?a67:0);
  a62=(a62?a65:0);
  a68=(a68?a44:0);
  a62=(a62+a68);
  if (res[0]!=0) res[0][67]=a62;
  a62=arg[1]? arg[1][11] : 0;
  a62=(-a62);
  if (res[0]!=0) res[0][68]=a62;
  a33=(a33/a41);
  a33=(a33/a41);
  a40=(a40*a33);
  a38=(a38-a40);
  a38=(a38/a39);
  a34=(a34*a38);
  a23=(a23*a33);
  a34=(a34-a23);
  a32=(a32*a33);
  a29=(a29-a32);
  a13=(a13*a38);
  a29=(a29-a13);
  a29=(a29/a30);
  a28=(a28*a29);
  a34=(a34-a28);
  a34=(a34/a03);
  a04=(a04*a29);
  a04=(a34+a04);
  a11=(a11*a38);
  a04=(a04-a11);
  a20=(a20*a33);
  a04=(a04-a20);
  if (res[0]!=0) res[0][69]=a04;
  a33=casadi_fabs(a04);
  a33=(a31<a33);
  if (res[0]!=0) res[0][70]=a33;
  a11=(a06<a04);
  a28=(!a11);
  a13=(a01/a04);
  a13=(a33?a13:0);
  a28=(a28?a13:0);
  a28=(a33?a28:0);
  a32=(!a33);
  a23=(a32?a51:0);
  a28=(a28+a23);
  if (res[0]!=0) res[0][71]=a28;
  a05=(a05*a29);
  a05=(a34+a05);
  a12=(a12*a38);
  a05=(a05-a12);
  a05=(a05+a20);
  if (res[0]!=0) res[0][72]=a05;
  a12=casadi_fabs(a05);
  a12=(a31<a12);
  if (res[0]!=0) res[0][73]=a12;
  a28=(a06<a05);
  a23=(!a28);
  a40=(a01/a05);
  a40=(a12?a40:0);
  a23=(a23?a40:0);
  a23=(a12?a23:0);
  a62=(!a12);
  a68=(a62?a51:0);
  a23=(a23+a68);
  if (res[0]!=0) res[0][74]=a23;
  a07=(a07*a29);
  a07=(a34+a07);
  a14=(a14*a38);
  a07=(a07-a14);
  a07=(a07-a20);
  if (res[0]!=0) res[0][75]=a07;
  a14=casadi_fabs(a07);
  a14=(a31<a14);
  if (res[0]!=0) res[0][76]=a14;
  a23=(a06<a07);
  a68=(!a23);
  a65=(a01/a07);
  a65=(a14?a65:0);
  a68=(a68?a65:0);
  a68=(a14?a68:0);
  a67=(!a14);
  a58=(a67?a51:0);
  a68=(a68+a58);
  if (res[0]!=0) res[0][77]=a68;
  a08=(a08*a29);
  a08=(a34+a08);
  a15=(a15*a38);
  a08=(a08-a15);
  a08=(a08+a20);
  if (res[0]!=0) res[0][78]=a08;
  a15=casadi_fabs(a08);
  a15=(a31<a15);
  if (res[0]!=0) res[0][79]=a15;
  a68=(a06<a08);
  a58=(!a68);
  a64=(a01/a08);
  a64=(a15?a64:0);
  a58=(a58?a64:0);
  a58=(a15?a58:0);
  a61=(!a15);
  a63=(a61?a51:0);
  a58=(a58+a63);
  if (res[0]!=0) res[0][80]=a58;
  a09=(a09*a29);
  a09=(a34+a09);
  a16=(a16*a38);
  a09=(a09-a16);
  a09=(a09-a20);
  if (res[0]!=0) res[0][81]=a09;
  a16=casadi_fabs(a09);
  a16=(a31<a16);
  if (res[0]!=0) res[0][82]=a16;
  a58=(a06<a09);
  a63=(!a58);
  a54=(a01/a09);
  a54=(a16?a54:0);
  a63=(a63?a54:0);
  a63=(a16?a63:0);
  a60=(!a16);
  a57=(a60?a51:0);
  a63=(a63+a57);
  if (res[0]!=0) res[0][83]=a63;
  a10=(a10*a29);
  a34=(a34+a10);
  a17=(a17*a38);
  a34=(a34-a17);
  a34=(a34+a20);
  if (res[0]!=0) res[0][84]=a34;
  a20=casadi_fabs(a34);
  a31=(a31<a20);
  if (res[0]!=0) res[0][85]=a31;
  a06=(a06<a34);
  a20=(!a06);
  a01=(a01/a34);
  a01=(a31?a01:0);
  a20=(a20?a01:0);
  a20=(a31?a20:0);
  a17=(!a31);
  a51=(a17?a51:0);
  a20=(a20+a51);
  if (res[0]!=0) res[0][86]=a20;
  a11=(a11?a13:0);
  a33=(a33?a11:0);
  a32=(a32?a44:0);
  a33=(a33+a32);
  if (res[0]!=0) res[0][87]=a33;
  a28=(a28?a40:0);
  a12=(a12?a28:0);
  a62=(a62?a44:0);
  a12=(a12+a62);
  if (res[0]!=0) res[0][88]=a12;
  a23=(a23?a65:0);
  a14=(a14?a23:0);
  a67=(a67?a44:0);
  a14=(a14+a67);
  if (res[0]!=0) res[0][89]=a14;
  a68=(a68?a64:0);
  a15=(a15?a68:0);
  a61=(a61?a44:0);
  a15=(a15+a61);
  if (res[0]!=0) res[0][90]=a15;
  a58=(a58?a54:0);
  a16=(a16?a58:0);
  a60=(a60?a44:0);
  a16=(a16+a60);
  if (res[0]!=0) res[0][91]=a16;
  a06=(a06?a01:0);
  a31=(a31?a06:0);
  a17=(a17?a44:0);
  a31=(a31+a17);
  if (res[0]!=0) res[0][92]=a31;
  a31=sqrt(a19);
  if (res[0]!=0) res[0][93]=a31;
  a17=arg[0]? arg[0][31] : 0;
  a18=(a17*a18);
  if (res[0]!=0) res[0][94]=a18;
  a18=arg[0]? arg[0][33] : 0;
  a44=arg[0]? arg[0][35] : 0;
  a44=(a17*a44);
  a06=arg[0]? arg[0][34] : 0;
  a44=(a44/a06);
  a18=(a18+a44);
  if (res[0]!=0) res[0][95]=a18;
  a18=arg[0]? arg[0][37] : 0;
  a18=casadi_sq(a18);
  if (res[0]!=0) res[0][96]=a18;
  a18=arg[0]? arg[0][36] : 0;
  a18=(a18*a17);
  a18=(a18/a06);
  if (res[0]!=0) res[0][97]=a18;
  a18=arg[1]? arg[1][3] : 0;
  a18=(-a18);
  if (res[0]!=0) res[0][98]=a18;
  a41=(1./a41);
  if (res[0]!=0) res[0][99]=a41;
  a39=(1./a39);
  if (res[0]!=0) res[0][100]=a39;
  a30=(1./a30);
  if (res[0]!=0) res[0][101]=a30;
  a03=(1./a03);
  if (res[0]!=0) res[0][102]=a03;
  a27=(1./a27);
  if (res[0]!=0) res[0][103]=a27;
  a37=(1./a37);
  if (res[0]!=0) res[0][104]=a37;
  a21=(1./a21);
  if (res[0]!=0) res[0][105]=a21;
  a43=(1./a43);
  if (res[0]!=0) res[0][106]=a43;
  a45=(1./a45);
  if (res[0]!=0) res[0][107]=a45;
  a26=(1./a26);
  if (res[0]!=0) res[0][108]=a26;
  a42=(1./a42);
  if (res[0]!=0) res[0][109]=a42;
  a36=(1./a36);
  if (res[0]!=0) res[0][110]=a36;
  a24=(1./a24);
  if (res[0]!=0) res[0][111]=a24;
  a25=(1./a25);
  if (res[0]!=0) res[0][112]=a25;
  a00=(1./a00);
  if (res[0]!=0) res[0][113]=a00;
  a02=(1./a02);
  if (res[0]!=0) res[0][114]=a02;
  a04=(1./a04);
  if (res[0]!=0) res[0][115]=a04;
  a05=(1./a05);
  if (res[0]!=0) res[0][116]=a05;
  a07=(1./a07);
  if (res[0]!=0) res[0][117]=a07;
  a08=(1./a08);
  if (res[0]!=0) res[0][118]=a08;
  a09=(1./a09);
  if (res[0]!=0) res[0][119]=a09;
  a34=(1./a34);
  if (res[0]!=0) res[0][120]=a34;
  a31=(1./a31);
  if (res[0]!=0) res[0][121]=a31;
  a31=arg[0]? arg[0][38] : 0;
  a31=(1./a31);
  if (res[0]!=0) res[0][122]=a31;
  a06=(1./a06);
  if (res[0]!=0) res[0][123]=a06;
  a19=(1./a19);
  if (res[0]!=0) res[0][124]=a19;
  return 0;
}

int hexa_x_paper_geometric_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int hexa_x_paper_geometric_kernel_controller_setup_checkout(void) {
  return 0;
}

void hexa_x_paper_geometric_kernel_controller_setup_release(int mem) {
}

void hexa_x_paper_geometric_kernel_controller_setup_incref(void) {
}

void hexa_x_paper_geometric_kernel_controller_setup_decref(void) {
}

casadi_int hexa_x_paper_geometric_kernel_controller_setup_n_in(void) { return 3;}

casadi_int hexa_x_paper_geometric_kernel_controller_setup_n_out(void) { return 1;}

casadi_real hexa_x_paper_geometric_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* hexa_x_paper_geometric_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* hexa_x_paper_geometric_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int hexa_x_paper_geometric_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int hexa_x_paper_geometric_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


