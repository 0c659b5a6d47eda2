/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) quad_x450_camera_paper_px4_casadi_ ## ID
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

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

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
void quad_x450_camera_paper_px4_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int quad_x450_camera_paper_px4_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int quad_x450_camera_paper_px4_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {25, 1, 1};
static const casadi_int casadi_s1[3] = {19, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {35, 1, 1};
static const casadi_int casadi_s4[3] = {45, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {20, 1, 1};
static const casadi_int casadi_s7[3] = {4, 1, 1};
static const casadi_int casadi_s8[3] = {123, 1, 1};

/* quad_x450_camera_paper_px4_kernel_controller:(i0[25],i1[19],i2[14],i3[35],i4[45],i5,i6[20])->(o0[4],o1[19]) */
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
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115;
  a000=4.;
  a001=arg[4]? arg[4][11] : 0;
  a002=cos(a001);
  a003=9.8066499999999994e+00;
  a004=arg[2]? arg[2][6] : 0;
  a005=arg[2]? arg[2][0] : 0;
  a006=arg[0]? arg[0][0] : 0;
  a005=(a005-a006);
  a006=arg[4]? arg[4][0] : 0;
  a005=(a005*a006);
  a007=arg[2]? arg[2][3] : 0;
  a008=(a005+a007);
  a009=casadi_sq(a008);
  a010=arg[2]? arg[2][1] : 0;
  a011=arg[0]? arg[0][1] : 0;
  a010=(a010-a011);
  a010=(a010*a006);
  a006=arg[2]? arg[2][4] : 0;
  a011=(a010+a006);
  a012=casadi_sq(a011);
  a009=(a009+a012);
  a012=arg[4]? arg[4][8] : 0;
  a013=casadi_sq(a012);
  a009=(a009<=a013);
  a008=(a009?a008:0);
  a014=(!a009);
  a015=casadi_sq(a005);
  a016=casadi_sq(a010);
  a015=(a015+a016);
  a016=1.0000000000000001e-09;
  a017=(a015+a016);
  a018=(a013<=a017);
  a019=sqrt(a017);
  a019=(1./a019);
  a019=casadi_fabs(a019);
  a019=(a019*a012);
  a020=(a005*a019);
  a021=(a018?a020:0);
  a022=(!a018);
  a023=(a007-a005);
  a023=casadi_sq(a023);
  a024=(a006-a010);
  a024=casadi_sq(a024);
  a023=(a023+a024);
  a024=9.9999999999999995e-07;
  a023=(a023<a024);
  a020=(a023?a020:0);
  a025=(!a023);
  a017=(a017<a024);
  a026=casadi_sq(a007);
  a027=casadi_sq(a006);
  a026=(a026+a027);
  a026=(a026+a016);
  a026=sqrt(a026);
  a026=(1./a026);
  a026=casadi_fabs(a026);
  a007=(a007*a026);
  a027=(a007*a012);
  a027=(a017?a027:0);
  a028=(!a017);
  a029=(a007*a005);
  a006=(a006*a026);
  a026=(a006*a010);
  a029=(a029+a026);
  a026=casadi_sq(a029);
  a015=(a015-a013);
  a026=(a026-a015);
  a015=0.;
  a026=casadi_fmax(a026,a015);
  a026=sqrt(a026);
  a026=(a026-a029);
  a007=(a026*a007);
  a005=(a005+a007);
  a005=(a028?a005:0);
  a027=(a027+a005);
  a027=(a025?a027:0);
  a020=(a020+a027);
  a020=(a022?a020:0);
  a021=(a021+a020);
  a021=(a014?a021:0);
  a008=(a008+a021);
  a021=arg[0]? arg[0][3] : 0;
  a008=(a008-a021);
  a020=arg[4]? arg[4][2] : 0;
  a027=(a008*a020);
  a004=(a004+a027);
  a027=arg[1]? arg[1][0] : 0;
  a004=(a004+a027);
  a005=arg[1]? arg[1][3] : 0;
  a007=arg[4]? arg[4][15] : 0;
  a029=(a015<a007);
  a013=arg[5]? arg[5][0] : 0;
  a030=6.2831853071795862e+00;
  a007=casadi_fmax(a007,a016);
  a007=(a030*a007);
  a007=(1./a007);
  a007=(a013+a007);
  a007=(a013/a007);
  a007=(a029?a007:0);
  a029=(!a029);
  a031=1.;
  a029=(a029?a031:0);
  a007=(a007+a029);
  a029=arg[1]? arg[1][6] : 0;
  a029=(a021-a029);
  a029=(a029/a013);
  a029=(a029-a005);
  a029=(a007*a029);
  a005=(a005+a029);
  a029=arg[4]? arg[4][4] : 0;
  a032=(a005*a029);
  a004=(a004-a032);
  a032=casadi_sq(a004);
  a033=arg[2]? arg[2][7] : 0;
  a009=(a009?a011:0);
  a019=(a010*a019);
  a018=(a018?a019:0);
  a023=(a023?a019:0);
  a012=(a006*a012);
  a017=(a017?a012:0);
  a026=(a026*a006);
  a010=(a010+a026);
  a028=(a028?a010:0);
  a017=(a017+a028);
  a025=(a025?a017:0);
  a023=(a023+a025);
  a022=(a022?a023:0);
  a018=(a018+a022);
  a014=(a014?a018:0);
  a009=(a009+a014);
  a014=arg[0]? arg[0][4] : 0;
  a009=(a009-a014);
  a018=(a009*a020);
  a033=(a033+a018);
  a018=arg[1]? arg[1][1] : 0;
  a033=(a033+a018);
  a022=arg[1]? arg[1][4] : 0;
  a023=arg[1]? arg[1][7] : 0;
  a023=(a014-a023);
  a023=(a023/a013);
  a023=(a023-a022);
  a023=(a007*a023);
  a022=(a022+a023);
  a029=(a022*a029);
  a033=(a033-a029);
  a029=casadi_sq(a033);
  a032=(a032+a029);
  a029=9.6170384222499990e+01;
  a029=(a032+a029);
  a029=sqrt(a029);
  a023=(1./a029);
  a023=casadi_fabs(a023);
  a025=(a003*a023);
  a017=(a002<=a025);
  a028=(a004*a023);
  a028=(a017?a028:0);
  a010=(!a017);
  a001=sin(a001);
  a026=9.9999999999999998e-13;
  a006=(a032+a026);
  a006=sqrt(a006);
  a012=(1./a006);
  a012=casadi_fabs(a012);
  a012=(a001*a012);
  a019=(a004*a012);
  a019=(a010?a019:0);
  a028=(a028+a019);
  a019=arg[4]? arg[4][43] : 0;
  a011=arg[2]? arg[2][8] : 0;
  a034=arg[2]? arg[2][5] : 0;
  a035=arg[2]? arg[2][2] : 0;
  a036=arg[0]? arg[0][2] : 0;
  a035=(a035-a036);
  a036=arg[4]? arg[4][1] : 0;
  a035=(a035*a036);
  a034=(a034+a035);
  a035=arg[4]? arg[4][10] : 0;
  a035=(-a035);
  a034=casadi_fmax(a034,a035);
  a035=arg[4]? arg[4][9] : 0;
  a034=casadi_fmin(a034,a035);
  a035=arg[0]? arg[0][5] : 0;
  a034=(a034-a035);
  a036=arg[4]? arg[4][5] : 0;
  a036=(a034*a036);
  a011=(a011+a036);
  a036=arg[1]? arg[1][2] : 0;
  a037=-9.8066499999999994e+00;
  a036=casadi_fmax(a036,a037);
  a036=casadi_fmin(a036,a003);
  a011=(a011+a036);
  a037=arg[1]? arg[1][5] : 0;
  a038=arg[1]? arg[1][8] : 0;
  a038=(a035-a038);
  a038=(a038/a013);
  a038=(a038-a037);
  a007=(a007*a038);
  a037=(a037+a007);
  a007=arg[4]? arg[4][7] : 0;
  a007=(a037*a007);
  a011=(a011-a007);
  a011=(a011*a019);
  a007=arg[6]? arg[6][0] : 0;
  a011=(a011*a007);
  a011=(a019+a011);
  a029=(a029*a007);
  a029=(a017?a029:0);
  a007=(1./a002);
  a007=(a010?a007:0);
  a029=(a029+a007);
  a011=(a011*a029);
  a029=arg[4]? arg[4][12] : 0;
  a011=casadi_fmax(a011,a029);
  a028=(a028*a011);
  a007=arg[4]? arg[4][13] : 0;
  a038=casadi_sq(a007);
  a025=(a017?a025:0);
  a002=(a010?a002:0);
  a025=(a025+a002);
  a025=(a025*a011);
  a006=(a006*a023);
  a006=(a017?a006:0);
  a001=(a010?a001:0);
  a006=(a006+a001);
  a006=(a011*a006);
  a001=arg[4]? arg[4][14] : 0;
  a001=casadi_fmin(a006,a001);
  a001=casadi_sq(a001);
  a001=(a038-a001);
  a001=casadi_fmax(a001,a015);
  a001=sqrt(a001);
  a001=casadi_fmin(a025,a001);
  a002=casadi_sq(a001);
  a038=(a038-a002);
  a038=casadi_fmax(a038,a015);
  a038=sqrt(a038);
  a039=(a038<a006);
  a006=(1./a006);
  a006=casadi_fabs(a006);
  a038=(a038*a006);
  a038=(a039?a038:0);
  a039=(!a039);
  a039=(a039?a031:0);
  a038=(a038+a039);
  a028=(a028*a038);
  a039=casadi_sq(a028);
  a023=(a033*a023);
  a017=(a017?a023:0);
  a012=(a033*a012);
  a010=(a010?a012:0);
  a017=(a017+a010);
  a017=(a017*a011);
  a017=(a017*a038);
  a038=casadi_sq(a017);
  a039=(a039+a038);
  a039=(a039+a002);
  a039=sqrt(a039);
  a000=(a000*a039);
  a002=arg[4]? arg[4][44] : 0;
  a000=(a000*a002);
  a038=arg[3]? arg[3][11] : 0;
  a011=casadi_sq(a038);
  a011=(a031+a011);
  a010=arg[3]? arg[3][7] : 0;
  a012=casadi_sq(a010);
  a011=(a011+a012);
  a012=arg[3]? arg[3][23] : 0;
  a023=arg[6]? arg[6][1] : 0;
  a006=(a012*a023);
  a040=casadi_sq(a006);
  a011=(a011+a040);
  a011=sqrt(a011);
  a011=(1./a011);
  a040=arg[3]? arg[3][14] : 0;
  a041=arg[6]? arg[6][2] : 0;
  a042=(a038*a041);
  a043=(a040*a042);
  a043=(a011+a043);
  a044=arg[3]? arg[3][10] : 0;
  a045=(a010*a041);
  a046=(a044*a045);
  a043=(a043+a046);
  a046=(a006*a041);
  a047=(a006*a046);
  a043=(a043-a047);
  a048=(a043*a041);
  a048=(a031-a048);
  a049=arg[3]? arg[3][12] : 0;
  a050=(a049*a042);
  a050=(a011+a050);
  a051=arg[3]? arg[3][8] : 0;
  a052=(a051*a045);
  a050=(a050+a052);
  a050=(a050+a047);
  a052=(a050*a041);
  a052=(a031-a052);
  a053=arg[6]? arg[6][3] : 0;
  a052=(a052*a053);
  a054=(a048*a052);
  a055=(a043*a042);
  a055=(a040-a055);
  a056=(a050*a042);
  a056=(a049-a056);
  a056=(a056*a053);
  a057=(a055*a056);
  a054=(a054+a057);
  a057=(a043*a045);
  a057=(a057-a044);
  a058=(a050*a045);
  a058=(a058-a051);
  a058=(a058*a053);
  a059=(a057*a058);
  a054=(a054+a059);
  a059=(a043*a046);
  a059=(a006+a059);
  a060=(a050*a046);
  a060=(a060-a006);
  a060=(a060*a053);
  a061=(a059*a060);
  a054=(a054+a061);
  a061=(a054*a052);
  a048=(a048-a061);
  a061=arg[3]? arg[3][13] : 0;
  a062=(a061*a042);
  a062=(a011+a062);
  a063=arg[3]? arg[3][9] : 0;
  a064=(a063*a045);
  a062=(a062+a064);
  a062=(a062-a047);
  a047=(a062*a041);
  a047=(a031-a047);
  a064=(a047*a052);
  a065=(a062*a042);
  a065=(a061-a065);
  a066=(a065*a056);
  a064=(a064+a066);
  a066=(a062*a045);
  a066=(a066-a063);
  a067=(a066*a058);
  a064=(a064+a067);
  a067=(a062*a046);
  a006=(a006+a067);
  a067=(a006*a060);
  a064=(a064+a067);
  a067=(a064*a052);
  a047=(a047-a067);
  a067=arg[6]? arg[6][4] : 0;
  a047=(a047*a067);
  a068=(a048*a047);
  a069=(a054*a056);
  a055=(a055-a069);
  a069=(a064*a056);
  a065=(a065-a069);
  a065=(a065*a067);
  a069=(a055*a065);
  a068=(a068+a069);
  a069=(a054*a058);
  a057=(a057-a069);
  a069=(a064*a058);
  a066=(a066-a069);
  a066=(a066*a067);
  a069=(a057*a066);
  a068=(a068+a069);
  a069=(a054*a060);
  a059=(a059-a069);
  a069=(a064*a060);
  a006=(a006-a069);
  a006=(a006*a067);
  a069=(a059*a006);
  a068=(a068+a069);
  a069=(a068*a047);
  a048=(a048-a069);
  a069=arg[6]? arg[6][5] : 0;
  a048=(a048*a069);
  a048=(a048*a069);
  a070=(a043*a048);
  a011=(a011-a070);
  a070=(a068*a048);
  a047=(a047-a070);
  a047=(a047*a067);
  a070=(a062*a047);
  a011=(a011-a070);
  a070=(a054*a048);
  a052=(a052-a070);
  a070=(a064*a047);
  a052=(a052-a070);
  a052=(a052*a053);
  a070=(a050*a052);
  a011=(a011-a070);
  a011=(a011*a041);
  a070=(a000*a011);
  a071=arg[4]? arg[4][27] : 0;
  a072=arg[4]? arg[4][23] : 0;
  a073=arg[0]? arg[0][6] : 0;
  a074=casadi_sq(a073);
  a075=arg[0]? arg[0][7] : 0;
  a076=casadi_sq(a075);
  a074=(a074+a076);
  a076=arg[0]? arg[0][8] : 0;
  a077=casadi_sq(a076);
  a074=(a074+a077);
  a077=arg[0]? arg[0][9] : 0;
  a078=casadi_sq(a077);
  a074=(a074+a078);
  a074=sqrt(a074);
  a074=(1./a074);
  a074=casadi_fabs(a074);
  a073=(a073*a074);
  a075=(a075*a074);
  a077=(a077*a074);
  a078=(a075*a077);
  a076=(a076*a074);
  a074=(a073*a076);
  a079=(a078+a074);
  a079=(2.*a079);
  a039=(1./a039);
  a039=casadi_fabs(a039);
  a080=(a028*a039);
  a081=(a079*a080);
  a082=(a076*a077);
  a083=(a073*a075);
  a084=(a082-a083);
  a084=(2.*a084);
  a085=(a017*a039);
  a086=(a084*a085);
  a081=(a081+a086);
  a086=casadi_sq(a073);
  a087=casadi_sq(a075);
  a086=(a086-a087);
  a087=casadi_sq(a076);
  a086=(a086-a087);
  a087=casadi_sq(a077);
  a086=(a086+a087);
  a001=(a001*a039);
  a039=(a086*a001);
  a081=(a081+a039);
  a081=(a031+a081);
  a039=(2.*a081);
  a039=sqrt(a039);
  a039=(1./a039);
  a039=casadi_fabs(a039);
  a081=(a081*a039);
  a087=(a081*a073);
  a088=(a084*a001);
  a089=(a086*a085);
  a088=(a088-a089);
  a088=(a088*a039);
  a089=(a088*a075);
  a090=(a086*a080);
  a091=(a079*a001);
  a090=(a090-a091);
  a090=(a090*a039);
  a091=(a090*a076);
  a089=(a089+a091);
  a079=(a079*a085);
  a084=(a084*a080);
  a079=(a079-a084);
  a079=(a079*a039);
  a039=(a079*a077);
  a089=(a089+a039);
  a087=(a087-a089);
  a089=arg[4]? arg[4][19] : 0;
  a039=(a081*a075);
  a084=(a073*a088);
  a039=(a039+a084);
  a084=(a090*a077);
  a091=(a079*a076);
  a084=(a084-a091);
  a039=(a039+a084);
  a084=(a081*a077);
  a091=(a073*a079);
  a084=(a084+a091);
  a091=(a088*a076);
  a092=(a090*a075);
  a091=(a091-a092);
  a084=(a084+a091);
  a091=(a039*a084);
  a081=(a081*a076);
  a090=(a073*a090);
  a081=(a081+a090);
  a079=(a079*a075);
  a088=(a088*a077);
  a079=(a079-a088);
  a081=(a081+a079);
  a079=(a087*a081);
  a091=(a091-a079);
  a091=(2.*a091);
  a079=arg[2]? arg[2][12] : 0;
  a088=cos(a079);
  a090=(a088*a001);
  a092=casadi_sq(a090);
  a079=sin(a079);
  a093=(a079*a001);
  a094=casadi_sq(a093);
  a092=(a092+a094);
  a079=(a079*a085);
  a088=(a088*a080);
  a079=(a079+a088);
  a088=casadi_sq(a079);
  a092=(a092+a088);
  a092=sqrt(a092);
  a092=(1./a092);
  a092=casadi_fabs(a092);
  a090=(a090*a092);
  a088=(a091*a090);
  a094=casadi_sq(a087);
  a095=casadi_sq(a039);
  a094=(a094+a095);
  a095=casadi_sq(a081);
  a094=(a094-a095);
  a095=casadi_sq(a084);
  a094=(a094-a095);
  a079=(a079*a092);
  a095=(a094*a079);
  a088=(a088+a095);
  a088=(a088*a085);
  a085=(a039*a081);
  a095=(a087*a084);
  a085=(a085+a095);
  a085=(2.*a085);
  a095=(a085*a079);
  a093=(a093*a092);
  a092=(a091*a093);
  a095=(a095+a092);
  a095=(a095*a080);
  a088=(a088-a095);
  a095=(a094*a093);
  a080=(a085*a090);
  a095=(a095-a080);
  a095=(a095*a001);
  a088=(a088+a095);
  a094=(a094*a090);
  a085=(a085*a093);
  a094=(a094+a085);
  a091=(a091*a079);
  a094=(a094-a091);
  a088=atan2(a088,a094);
  a088=(a089*a088);
  a094=arg[6]? arg[6][6] : 0;
  a088=(a088*a094);
  a091=cos(a088);
  a079=(a087*a091);
  a088=sin(a088);
  a085=(a084*a088);
  a079=(a079-a085);
  a085=(a073*a079);
  a093=(a091*a039);
  a090=(a081*a088);
  a093=(a093+a090);
  a090=(a075*a093);
  a081=(a091*a081);
  a039=(a039*a088);
  a081=(a081-a039);
  a039=(a076*a081);
  a090=(a090+a039);
  a087=(a087*a088);
  a091=(a091*a084);
  a087=(a087+a091);
  a091=(a077*a087);
  a090=(a090+a091);
  a085=(a085+a090);
  a085=(a085<a015);
  a090=-1.;
  a090=(a085?a090:0);
  a085=(!a085);
  a085=(a085?a031:0);
  a090=(a090+a085);
  a090=(2.*a090);
  a085=(a073*a093);
  a091=(a079*a075);
  a085=(a085-a091);
  a091=(a077*a081);
  a084=(a076*a087);
  a091=(a091-a084);
  a085=(a085+a091);
  a085=(a090*a085);
  a091=arg[4]? arg[4][16] : 0;
  a085=(a085*a091);
  a078=(a078-a074);
  a078=(2.*a078);
  a074=arg[2]? arg[2][13] : 0;
  a078=(a078*a074);
  a085=(a085+a078);
  a078=arg[4]? arg[4][20] : 0;
  a091=(-a078);
  a085=casadi_fmax(a085,a091);
  a085=casadi_fmin(a085,a078);
  a078=arg[0]? arg[0][10] : 0;
  a091=(a085-a078);
  a072=(a072*a091);
  a084=arg[4]? arg[4][25] : 0;
  a088=arg[1]? arg[1][12] : 0;
  a039=arg[4]? arg[4][42] : 0;
  a095=(a015<a039);
  a039=casadi_fmax(a039,a016);
  a039=(a030*a039);
  a039=(1./a039);
  a039=(a013+a039);
  a039=(a013/a039);
  a039=(a095?a039:0);
  a095=(!a095);
  a095=(a095?a031:0);
  a039=(a039+a095);
  a095=arg[1]? arg[1][15] : 0;
  a095=(a078-a095);
  a095=(a095/a013);
  a095=(a095-a088);
  a095=(a039*a095);
  a088=(a088+a095);
  a084=(a084*a088);
  a072=(a072-a084);
  a072=(a071*a072);
  a084=arg[1]? arg[1][9] : 0;
  a072=(a072+a084);
  a095=arg[4]? arg[4][26] : 0;
  a095=(a095*a085);
  a072=(a072+a095);
  a095=(a068*a065);
  a055=(a055-a095);
  a055=(a055*a069);
  a095=(a055*a069);
  a085=(a043*a095);
  a085=(a042-a085);
  a001=(a068*a095);
  a001=(a065-a001);
  a001=(a001*a067);
  a080=(a062*a001);
  a085=(a085-a080);
  a080=(a054*a095);
  a080=(a056-a080);
  a092=(a064*a001);
  a080=(a080-a092);
  a080=(a080*a053);
  a092=(a050*a080);
  a085=(a085-a092);
  a085=(a085*a041);
  a092=casadi_sq(a085);
  a096=casadi_sq(a080);
  a092=(a092+a096);
  a096=casadi_sq(a001);
  a092=(a092+a096);
  a096=casadi_sq(a095);
  a092=(a092+a096);
  a096=1.0000000000000000e-03;
  a085=casadi_fabs(a085);
  a080=casadi_fabs(a080);
  a097=casadi_fmax(a085,a080);
  a001=casadi_fabs(a001);
  a097=casadi_fmax(a097,a001);
  a095=casadi_fabs(a095);
  a097=casadi_fmax(a097,a095);
  a097=(a096*a097);
  a085=(a097<a085);
  a085=(a085?a031:0);
  a080=(a097<a080);
  a080=(a080?a031:0);
  a085=(a085+a080);
  a001=(a097<a001);
  a001=(a001?a031:0);
  a085=(a085+a001);
  a097=(a097<a095);
  a097=(a097?a031:0);
  a085=(a085+a097);
  a085=(a085*a094);
  a092=(a092/a085);
  a092=sqrt(a092);
  a092=(a002/a092);
  a072=(a072*a092);
  a042=(a042*a072);
  a085=arg[4]? arg[4][32] : 0;
  a097=arg[4]? arg[4][28] : 0;
  a095=(a073*a081);
  a001=(a079*a076);
  a095=(a095-a001);
  a001=(a075*a087);
  a080=(a077*a093);
  a001=(a001-a080);
  a095=(a095+a001);
  a095=(a090*a095);
  a001=arg[4]? arg[4][17] : 0;
  a095=(a095*a001);
  a082=(a082+a083);
  a082=(2.*a082);
  a082=(a082*a074);
  a095=(a095+a082);
  a082=arg[4]? arg[4][21] : 0;
  a083=(-a082);
  a095=casadi_fmax(a095,a083);
  a095=casadi_fmin(a095,a082);
  a082=arg[0]? arg[0][11] : 0;
  a083=(a095-a082);
  a097=(a097*a083);
  a001=arg[4]? arg[4][30] : 0;
  a080=arg[1]? arg[1][13] : 0;
  a098=arg[1]? arg[1][16] : 0;
  a098=(a082-a098);
  a098=(a098/a013);
  a098=(a098-a080);
  a098=(a039*a098);
  a080=(a080+a098);
  a001=(a001*a080);
  a097=(a097-a001);
  a097=(a085*a097);
  a001=arg[1]? arg[1][10] : 0;
  a097=(a097+a001);
  a098=arg[4]? arg[4][31] : 0;
  a098=(a098*a095);
  a097=(a097+a098);
  a098=(a068*a066);
  a057=(a057-a098);
  a057=(a057*a069);
  a098=(a057*a069);
  a095=(a043*a098);
  a095=(a045+a095);
  a099=(a068*a098);
  a099=(a066-a099);
  a099=(a099*a067);
  a100=(a062*a099);
  a095=(a095+a100);
  a100=(a054*a098);
  a100=(a058-a100);
  a101=(a064*a099);
  a100=(a100-a101);
  a100=(a100*a053);
  a101=(a050*a100);
  a095=(a095+a101);
  a095=(a095*a041);
  a101=casadi_sq(a095);
  a102=casadi_sq(a100);
  a101=(a101+a102);
  a102=casadi_sq(a099);
  a101=(a101+a102);
  a102=casadi_sq(a098);
  a101=(a101+a102);
  a095=casadi_fabs(a095);
  a100=casadi_fabs(a100);
  a102=casadi_fmax(a095,a100);
  a099=casadi_fabs(a099);
  a102=casadi_fmax(a102,a099);
  a098=casadi_fabs(a098);
  a102=casadi_fmax(a102,a098);
  a096=(a096*a102);
  a095=(a096<a095);
  a095=(a095?a031:0);
  a100=(a096<a100);
  a100=(a100?a031:0);
  a095=(a095+a100);
  a099=(a096<a099);
  a099=(a099?a031:0);
  a095=(a095+a099);
  a096=(a096<a098);
  a096=(a096?a031:0);
  a095=(a095+a096);
  a095=(a095*a094);
  a101=(a101/a095);
  a101=sqrt(a101);
  a101=(a002/a101);
  a097=(a097*a101);
  a045=(a045*a097);
  a042=(a042-a045);
  a055=(a055*a072);
  a057=(a057*a097);
  a055=(a055+a057);
  a055=(a055*a069);
  a057=(a043*a055);
  a042=(a042-a057);
  a065=(a065*a072);
  a066=(a066*a097);
  a065=(a065+a066);
  a066=(a068*a055);
  a065=(a065-a066);
  a065=(a065*a067);
  a066=(a062*a065);
  a042=(a042-a066);
  a056=(a056*a072);
  a058=(a058*a097);
  a056=(a056+a058);
  a058=(a054*a055);
  a056=(a056-a058);
  a058=(a064*a065);
  a056=(a056-a058);
  a056=(a056*a053);
  a058=(a050*a056);
  a042=(a042-a058);
  a042=(a042*a041);
  a058=casadi_fmax(a011,a026);
  a066=(a042/a058);
  a057=casadi_fmax(a052,a026);
  a045=(a056/a057);
  a095=casadi_fmin(a066,a045);
  a094=casadi_fmax(a047,a026);
  a096=(a065/a094);
  a095=casadi_fmin(a095,a096);
  a098=casadi_fmax(a048,a026);
  a099=(a055/a098);
  a095=casadi_fmin(a095,a099);
  a066=(a066-a095);
  a100=arg[6]? arg[6][7] : 0;
  a058=(a058*a100);
  a066=(a066*a058);
  a066=casadi_fmax(a031,a066);
  a045=(a045-a095);
  a057=(a057*a100);
  a045=(a045*a057);
  a066=casadi_fmax(a066,a045);
  a096=(a096-a095);
  a094=(a094*a100);
  a096=(a096*a094);
  a066=casadi_fmax(a066,a096);
  a099=(a099-a095);
  a098=(a098*a100);
  a099=(a099*a098);
  a066=casadi_fmax(a066,a099);
  a066=(1./a066);
  a066=casadi_fabs(a066);
  a042=(a066*a042);
  a070=(a070+a042);
  a042=-1.0000000000000000e+30;
  a099=casadi_fabs(a011);
  a099=(a026<a099);
  a098=(a015<a011);
  a100=(!a098);
  a095=arg[6]? arg[6][8] : 0;
  a096=(a002*a095);
  a096=(a099?a096:0);
  a100=(a100?a096:0);
  a100=(a099?a100:0);
  a094=(!a099);
  a045=(a094?a042:0);
  a100=(a100+a045);
  a095=(a070*a095);
  a095=(a099?a095:0);
  a100=(a100-a095);
  a100=casadi_fmax(a042,a100);
  a045=casadi_fabs(a052);
  a045=(a026<a045);
  a057=(a015<a052);
  a058=(!a057);
  a102=arg[6]? arg[6][9] : 0;
  a103=(a002*a102);
  a103=(a045?a103:0);
  a058=(a058?a103:0);
  a058=(a045?a058:0);
  a104=(!a045);
  a105=(a104?a042:0);
  a058=(a058+a105);
  a105=(a000*a052);
  a056=(a066*a056);
  a105=(a105+a056);
  a102=(a105*a102);
  a102=(a045?a102:0);
  a058=(a058-a102);
  a100=casadi_fmax(a100,a058);
  a058=casadi_fabs(a047);
  a058=(a026<a058);
  a056=(a015<a047);
  a106=(!a056);
  a107=arg[6]? arg[6][10] : 0;
  a108=(a002*a107);
  a108=(a058?a108:0);
  a106=(a106?a108:0);
  a106=(a058?a106:0);
  a109=(!a058);
  a110=(a109?a042:0);
  a106=(a106+a110);
  a110=(a000*a047);
  a065=(a066*a065);
  a110=(a110+a065);
  a107=(a110*a107);
  a107=(a058?a107:0);
  a106=(a106-a107);
  a100=casadi_fmax(a100,a106);
  a106=casadi_fabs(a048);
  a106=(a026<a106);
  a065=(a015<a048);
  a111=(!a065);
  a112=arg[6]? arg[6][11] : 0;
  a113=(a002*a112);
  a113=(a106?a113:0);
  a111=(a111?a113:0);
  a111=(a106?a111:0);
  a114=(!a106);
  a115=(a114?a042:0);
  a111=(a111+a115);
  a000=(a000*a048);
  a066=(a066*a055);
  a000=(a000+a066);
  a112=(a000*a112);
  a112=(a106?a112:0);
  a111=(a111-a112);
  a100=casadi_fmax(a100,a111);
  a100=casadi_fmax(a015,a100);
  a111=1.0000000000000000e+30;
  a098=(a098?a096:0);
  a099=(a099?a098:0);
  a094=(a094?a111:0);
  a099=(a099+a094);
  a099=(a099-a095);
  a099=casadi_fmin(a111,a099);
  a057=(a057?a103:0);
  a045=(a045?a057:0);
  a104=(a104?a111:0);
  a045=(a045+a104);
  a045=(a045-a102);
  a099=casadi_fmin(a099,a045);
  a056=(a056?a108:0);
  a058=(a058?a056:0);
  a109=(a109?a111:0);
  a058=(a058+a109);
  a058=(a058-a107);
  a099=casadi_fmin(a099,a058);
  a065=(a065?a113:0);
  a106=(a106?a065:0);
  a114=(a114?a111:0);
  a106=(a106+a114);
  a106=(a106-a112);
  a099=casadi_fmin(a099,a106);
  a100=casadi_fmin(a100,a099);
  a011=(a100*a011);
  a070=(a070+a011);
  a011=arg[1]? arg[1][18] : 0;
  a099=arg[4]? arg[4][41] : 0;
  a106=(a015<a099);
  a099=casadi_fmax(a099,a016);
  a030=(a030*a099);
  a030=(1./a030);
  a030=(a013+a030);
  a030=(a013/a030);
  a030=(a106?a030:0);
  a106=(!a106);
  a106=(a106?a031:0);
  a030=(a030+a106);
  a106=arg[4]? arg[4][37] : 0;
  a099=arg[4]? arg[4][33] : 0;
  a073=(a073*a087);
  a079=(a079*a077);
  a073=(a073-a079);
  a076=(a076*a093);
  a075=(a075*a081);
  a076=(a076-a075);
  a073=(a073+a076);
  a090=(a090*a073);
  a073=1.0000000000000000e-04;
  a076=(a073<a089);
  a075=arg[4]? arg[4][18] : 0;
  a089=casadi_fmax(a089,a073);
  a089=(a075/a089);
  a089=(a076?a089:0);
  a076=(!a076);
  a076=(a076?a075:0);
  a089=(a089+a076);
  a090=(a090*a089);
  a086=(a086*a074);
  a090=(a090+a086);
  a086=arg[4]? arg[4][22] : 0;
  a074=(-a086);
  a090=casadi_fmax(a090,a074);
  a090=casadi_fmin(a090,a086);
  a086=arg[0]? arg[0][12] : 0;
  a074=(a090-a086);
  a099=(a099*a074);
  a089=arg[4]? arg[4][35] : 0;
  a076=arg[1]? arg[1][14] : 0;
  a075=arg[1]? arg[1][17] : 0;
  a075=(a086-a075);
  a075=(a075/a013);
  a075=(a075-a076);
  a039=(a039*a075);
  a076=(a076+a039);
  a089=(a089*a076);
  a099=(a099-a089);
  a099=(a106*a099);
  a089=arg[1]? arg[1][11] : 0;
  a099=(a099+a089);
  a039=arg[4]? arg[4][36] : 0;
  a039=(a039*a090);
  a099=(a099+a039);
  a099=(a099-a011);
  a030=(a030*a099);
  a011=(a011+a030);
  a030=(a068*a006);
  a059=(a059-a030);
  a059=(a059*a069);
  a059=(a059*a069);
  a043=(a043*a059);
  a046=(a046+a043);
  a068=(a068*a059);
  a006=(a006-a068);
  a006=(a006*a067);
  a062=(a062*a006);
  a046=(a046+a062);
  a054=(a054*a059);
  a060=(a060-a054);
  a064=(a064*a006);
  a060=(a060-a064);
  a060=(a060*a053);
  a050=(a050*a060);
  a046=(a046+a050);
  a046=(a046*a041);
  a041=casadi_fabs(a046);
  a050=casadi_fabs(a060);
  a053=casadi_fmax(a041,a050);
  a064=casadi_fabs(a006);
  a053=casadi_fmax(a053,a064);
  a054=casadi_fabs(a059);
  a053=casadi_fmax(a053,a054);
  a053=(a002/a053);
  a062=(a011*a053);
  a067=(-a053);
  a067=casadi_fmax(a062,a067);
  a067=casadi_fmin(a067,a053);
  a041=(a026<a041);
  a068=(-a046);
  a068=(a015<a068);
  a043=(!a068);
  a069=arg[6]? arg[6][12] : 0;
  a030=(a002*a069);
  a030=(-a030);
  a030=(a041?a030:0);
  a043=(a043?a030:0);
  a043=(a041?a043:0);
  a099=(!a041);
  a039=(a099?a042:0);
  a043=(a043+a039);
  a069=(a070*a069);
  a069=(-a069);
  a069=(a041?a069:0);
  a043=(a043-a069);
  a043=casadi_fmax(a042,a043);
  a050=(a026<a050);
  a039=(a015<a060);
  a090=(!a039);
  a075=arg[6]? arg[6][13] : 0;
  a073=(a002*a075);
  a073=(a050?a073:0);
  a090=(a090?a073:0);
  a090=(a050?a090:0);
  a081=(!a050);
  a093=(a081?a042:0);
  a090=(a090+a093);
  a052=(a100*a052);
  a105=(a105+a052);
  a075=(a105*a075);
  a075=(a050?a075:0);
  a090=(a090-a075);
  a043=casadi_fmax(a043,a090);
  a064=(a026<a064);
  a090=(a015<a006);
  a052=(!a090);
  a093=arg[6]? arg[6][14] : 0;
  a079=(a002*a093);
  a079=(a064?a079:0);
  a052=(a052?a079:0);
  a052=(a064?a052:0);
  a077=(!a064);
  a087=(a077?a042:0);
  a052=(a052+a087);
  a047=(a100*a047);
  a110=(a110+a047);
  a093=(a110*a093);
  a093=(a064?a093:0);
  a052=(a052-a093);
  a043=casadi_fmax(a043,a052);
  a026=(a026<a054);
  a054=(a015<a059);
  a052=(!a054);
  a047=arg[6]? arg[6][15] : 0;
  a087=(a002*a047);
  a087=(a026?a087:0);
  a052=(a052?a087:0);
  a052=(a026?a052:0);
  a016=(!a026);
  a042=(a016?a042:0);
  a052=(a052+a042);
  a100=(a100*a048);
  a000=(a000+a100);
  a047=(a000*a047);
  a047=(a026?a047:0);
  a052=(a052-a047);
  a043=casadi_fmax(a043,a052);
  a043=casadi_fmin(a043,a015);
  a067=casadi_fmax(a067,a043);
  a068=(a068?a030:0);
  a041=(a041?a068:0);
  a099=(a099?a111:0);
  a041=(a041+a099);
  a041=(a041-a069);
  a041=casadi_fmin(a111,a041);
  a039=(a039?a073:0);
  a050=(a050?a039:0);
  a081=(a081?a111:0);
  a050=(a050+a081);
  a050=(a050-a075);
  a041=casadi_fmin(a041,a050);
  a090=(a090?a079:0);
  a064=(a064?a090:0);
  a077=(a077?a111:0);
  a064=(a064+a077);
  a064=(a064-a093);
  a041=casadi_fmin(a041,a064);
  a054=(a054?a087:0);
  a026=(a026?a054:0);
  a016=(a016?a111:0);
  a026=(a026+a016);
  a026=(a026-a047);
  a041=casadi_fmin(a041,a026);
  a041=casadi_fmax(a041,a015);
  a067=casadi_fmin(a067,a041);
  a046=(a067*a046);
  a070=(a070-a046);
  a070=casadi_fmax(a070,a015);
  a070=casadi_fmin(a070,a002);
  a046=casadi_fmax(a070,a015);
  a041=sqrt(a046);
  a026=arg[6]? arg[6][16] : 0;
  a047=(a041*a026);
  a016=arg[6]? arg[6][17] : 0;
  a047=(a047*a016);
  a111=arg[3]? arg[3][27] : 0;
  a054=arg[3]? arg[3][25] : 0;
  a087=arg[3]? arg[3][29] : 0;
  a087=(a054*a087);
  a064=arg[6]? arg[6][18] : 0;
  a087=(a087*a064);
  a111=(a111+a087);
  a087=(a054*a012);
  a041=(a087*a041);
  a041=(a041*a026);
  a041=(a041*a064);
  a041=(a111+a041);
  a093=arg[3]? arg[3][30] : 0;
  a093=(a093*a054);
  a093=(a093*a064);
  a054=arg[3]? arg[3][31] : 0;
  a054=casadi_sq(a054);
  a046=(a046*a023);
  a046=(a054+a046);
  a046=sqrt(a046);
  a046=(a093/a046);
  a041=(a041+a046);
  a047=(a047*a041);
  a047=casadi_fmax(a047,a015);
  a047=casadi_fmin(a047,a031);
  if (res[0]!=0) res[0][0]=a047;
  a060=(a067*a060);
  a105=(a105+a060);
  a105=casadi_fmax(a105,a015);
  a105=casadi_fmin(a105,a002);
  a060=casadi_fmax(a105,a015);
  a047=sqrt(a060);
  a041=(a047*a026);
  a041=(a041*a016);
  a047=(a087*a047);
  a047=(a047*a026);
  a047=(a047*a064);
  a047=(a111+a047);
  a060=(a060*a023);
  a060=(a054+a060);
  a060=sqrt(a060);
  a060=(a093/a060);
  a047=(a047+a060);
  a041=(a041*a047);
  a041=casadi_fmax(a041,a015);
  a041=casadi_fmin(a041,a031);
  if (res[0]!=0) res[0][1]=a041;
  a006=(a067*a006);
  a110=(a110+a006);
  a110=casadi_fmax(a110,a015);
  a110=casadi_fmin(a110,a002);
  a006=casadi_fmax(a110,a015);
  a041=sqrt(a006);
  a047=(a041*a026);
  a047=(a047*a016);
  a041=(a087*a041);
  a041=(a041*a026);
  a041=(a041*a064);
  a041=(a111+a041);
  a006=(a006*a023);
  a006=(a054+a006);
  a006=sqrt(a006);
  a006=(a093/a006);
  a041=(a041+a006);
  a047=(a047*a041);
  a047=casadi_fmax(a047,a015);
  a047=casadi_fmin(a047,a031);
  if (res[0]!=0) res[0][2]=a047;
  a067=(a067*a059);
  a000=(a000+a067);
  a000=casadi_fmax(a000,a015);
  a000=casadi_fmin(a000,a002);
  a002=casadi_fmax(a000,a015);
  a067=sqrt(a002);
  a059=(a067*a026);
  a059=(a059*a016);
  a087=(a087*a067);
  a087=(a087*a026);
  a087=(a087*a064);
  a111=(a111+a087);
  a002=(a002*a023);
  a054=(a054+a002);
  a054=sqrt(a054);
  a093=(a093/a054);
  a111=(a111+a093);
  a059=(a059*a111);
  a059=casadi_fmax(a059,a015);
  a059=casadi_fmin(a059,a031);
  if (res[0]!=0) res[0][3]=a059;
  a003=(a003/a019);
  a028=(a028*a003);
  a019=casadi_sq(a028);
  a017=(a017*a003);
  a003=casadi_sq(a017);
  a019=(a019+a003);
  a019=(a019<a032);
  a032=2.;
  a032=(a032/a020);
  a004=(a004-a028);
  a004=(a032*a004);
  a004=(a019?a004:0);
  a008=(a008-a004);
  a004=arg[4]? arg[4][3] : 0;
  a008=(a008*a004);
  a008=(a008*a013);
  a027=(a027+a008);
  if (res[1]!=0) res[1][0]=a027;
  a033=(a033-a017);
  a032=(a032*a033);
  a019=(a019?a032:0);
  a009=(a009-a019);
  a009=(a009*a004);
  a009=(a009*a013);
  a018=(a018+a009);
  if (res[1]!=0) res[1][1]=a018;
  a029=(a025<=a029);
  a018=(a034<=a015);
  a029=(a029&&a018);
  a007=(a007<=a025);
  a025=(a015<=a034);
  a007=(a007&&a025);
  a029=(a029||a007);
  a029=(!a029);
  a007=arg[4]? arg[4][6] : 0;
  a034=(a034*a007);
  a034=(a034*a013);
  a029=(a029?a034:0);
  a036=(a036+a029);
  if (res[1]!=0) res[1][2]=a036;
  if (res[1]!=0) res[1][3]=a005;
  if (res[1]!=0) res[1][4]=a022;
  if (res[1]!=0) res[1][5]=a037;
  if (res[1]!=0) res[1][6]=a021;
  if (res[1]!=0) res[1][7]=a014;
  if (res[1]!=0) res[1][8]=a035;
  a035=arg[3]? arg[3][22] : 0;
  a038=(a035*a038);
  a038=(a038*a070);
  a049=(a035*a049);
  a049=(a049*a105);
  a038=(a038+a049);
  a061=(a035*a061);
  a061=(a061*a110);
  a038=(a038+a061);
  a040=(a035*a040);
  a040=(a040*a000);
  a038=(a038+a040);
  a038=(a038*a023);
  a072=(a072-a038);
  a072=(a072/a092);
  a092=casadi_sq(a072);
  a010=(a035*a010);
  a010=(a010*a070);
  a051=(a035*a051);
  a051=(a051*a105);
  a010=(a010+a051);
  a063=(a035*a063);
  a063=(a063*a110);
  a010=(a010+a063);
  a035=(a035*a044);
  a035=(a035*a000);
  a010=(a010+a035);
  a010=(a010*a023);
  a097=(a097+a010);
  a097=(a097/a101);
  a101=casadi_sq(a097);
  a092=(a092+a101);
  a110=(a012*a110);
  a070=(a012*a070);
  a105=(a012*a105);
  a070=(a070+a105);
  a110=(a110-a070);
  a012=(a012*a000);
  a110=(a110+a012);
  a110=(a110*a023);
  a062=(a062-a110);
  a062=(a062/a053);
  a053=casadi_sq(a062);
  a092=(a092+a053);
  a024=(a024<=a092);
  a092=1.1920929000000001e-07;
  a053=(a092<a072);
  a110=casadi_fmin(a091,a015);
  a110=(a053?a110:0);
  a053=(!a053);
  a023=-1.1920929000000001e-07;
  a072=(a072<a023);
  a012=casadi_fmax(a091,a015);
  a012=(a072?a012:0);
  a072=(!a072);
  a072=(a072?a091:0);
  a012=(a012+a072);
  a053=(a053?a012:0);
  a110=(a110+a053);
  a110=(a024?a110:0);
  a053=(!a024);
  a091=(a053?a091:0);
  a110=(a110+a091);
  a091=arg[6]? arg[6][19] : 0;
  a012=(a110*a091);
  a012=casadi_sq(a012);
  a012=(a031-a012);
  a012=casadi_fmax(a015,a012);
  a072=arg[4]? arg[4][24] : 0;
  a071=(a071*a072);
  a012=(a012*a071);
  a012=(a012*a110);
  a012=(a012*a013);
  a084=(a084+a012);
  a012=arg[4]? arg[4][38] : 0;
  a110=(-a012);
  a084=casadi_fmax(a084,a110);
  a084=casadi_fmin(a084,a012);
  if (res[1]!=0) res[1][9]=a084;
  a084=(a092<a097);
  a012=casadi_fmin(a083,a015);
  a012=(a084?a012:0);
  a084=(!a084);
  a097=(a097<a023);
  a110=casadi_fmax(a083,a015);
  a110=(a097?a110:0);
  a097=(!a097);
  a097=(a097?a083:0);
  a110=(a110+a097);
  a084=(a084?a110:0);
  a012=(a012+a084);
  a012=(a024?a012:0);
  a083=(a053?a083:0);
  a012=(a012+a083);
  a083=(a012*a091);
  a083=casadi_sq(a083);
  a083=(a031-a083);
  a083=casadi_fmax(a015,a083);
  a084=arg[4]? arg[4][29] : 0;
  a085=(a085*a084);
  a083=(a083*a085);
  a083=(a083*a012);
  a083=(a083*a013);
  a001=(a001+a083);
  a083=arg[4]? arg[4][39] : 0;
  a012=(-a083);
  a001=casadi_fmax(a001,a012);
  a001=casadi_fmin(a001,a083);
  if (res[1]!=0) res[1][10]=a001;
  a092=(a092<a062);
  a001=casadi_fmin(a074,a015);
  a001=(a092?a001:0);
  a092=(!a092);
  a062=(a062<a023);
  a023=casadi_fmax(a074,a015);
  a023=(a062?a023:0);
  a062=(!a062);
  a062=(a062?a074:0);
  a023=(a023+a062);
  a092=(a092?a023:0);
  a001=(a001+a092);
  a024=(a024?a001:0);
  a053=(a053?a074:0);
  a024=(a024+a053);
  a091=(a024*a091);
  a091=casadi_sq(a091);
  a031=(a031-a091);
  a015=casadi_fmax(a015,a031);
  a031=arg[4]? arg[4][34] : 0;
  a106=(a106*a031);
  a015=(a015*a106);
  a015=(a015*a024);
  a015=(a015*a013);
  a089=(a089+a015);
  a015=arg[4]? arg[4][40] : 0;
  a013=(-a015);
  a089=casadi_fmax(a089,a013);
  a089=casadi_fmin(a089,a015);
  if (res[1]!=0) res[1][11]=a089;
  if (res[1]!=0) res[1][12]=a088;
  if (res[1]!=0) res[1][13]=a080;
  if (res[1]!=0) res[1][14]=a076;
  if (res[1]!=0) res[1][15]=a078;
  if (res[1]!=0) res[1][16]=a082;
  if (res[1]!=0) res[1][17]=a086;
  if (res[1]!=0) res[1][18]=a011;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int quad_x450_camera_paper_px4_kernel_controller_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_px4_kernel_controller_release(int mem) {
}

void quad_x450_camera_paper_px4_kernel_controller_incref(void) {
}

void quad_x450_camera_paper_px4_kernel_controller_decref(void) {
}

casadi_int quad_x450_camera_paper_px4_kernel_controller_n_in(void) { return 7;}

casadi_int quad_x450_camera_paper_px4_kernel_controller_n_out(void) { return 2;}

casadi_real quad_x450_camera_paper_px4_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_controller_name_in(casadi_int i) {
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

const char* quad_x450_camera_paper_px4_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_camera_paper_px4_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_px4_kernel_controller_reciprocals:(i0[35],i1[45])->(o0[20]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=1.0197162129779283e-01;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][22] : 0;
  a01=(1./a00);
  if (res[0]!=0) res[0][1]=a01;
  a01=1.;
  a02=arg[0]? arg[0][11] : 0;
  a03=casadi_sq(a02);
  a03=(a01+a03);
  a04=arg[0]? arg[0][7] : 0;
  a05=casadi_sq(a04);
  a03=(a03+a05);
  a05=arg[0]? arg[0][23] : 0;
  a05=(a05/a00);
  a06=casadi_sq(a05);
  a03=(a03+a06);
  a03=sqrt(a03);
  a06=(1./a03);
  if (res[0]!=0) res[0][2]=a06;
  a06=(1./a03);
  a07=arg[0]? arg[0][12] : 0;
  a02=(a02/a03);
  a08=(a07*a02);
  a08=(a06+a08);
  a09=arg[0]? arg[0][8] : 0;
  a04=(a04/a03);
  a10=(a09*a04);
  a08=(a08+a10);
  a10=(a05/a03);
  a11=(a05*a10);
  a08=(a08+a11);
  a12=(a08/a03);
  a12=(a01-a12);
  a13=casadi_sq(a12);
  a14=(a08*a02);
  a07=(a07-a14);
  a14=casadi_sq(a07);
  a13=(a13+a14);
  a14=(a08*a04);
  a14=(a14-a09);
  a09=casadi_sq(a14);
  a13=(a13+a09);
  a09=(a08*a10);
  a09=(a09-a05);
  a15=casadi_sq(a09);
  a13=(a13+a15);
  a13=sqrt(a13);
  a15=(1./a13);
  if (res[0]!=0) res[0][3]=a15;
  a15=arg[0]? arg[0][13] : 0;
  a16=(a15*a02);
  a16=(a06+a16);
  a17=arg[0]? arg[0][9] : 0;
  a18=(a17*a04);
  a16=(a16+a18);
  a16=(a16-a11);
  a18=(a16/a03);
  a18=(a01-a18);
  a12=(a12/a13);
  a19=(a18*a12);
  a20=(a16*a02);
  a15=(a15-a20);
  a07=(a07/a13);
  a20=(a15*a07);
  a19=(a19+a20);
  a20=(a16*a04);
  a20=(a20-a17);
  a14=(a14/a13);
  a17=(a20*a14);
  a19=(a19+a17);
  a17=(a16*a10);
  a17=(a05+a17);
  a09=(a09/a13);
  a21=(a17*a09);
  a19=(a19+a21);
  a21=(a19*a12);
  a18=(a18-a21);
  a21=casadi_sq(a18);
  a22=(a19*a07);
  a15=(a15-a22);
  a22=casadi_sq(a15);
  a21=(a21+a22);
  a22=(a19*a14);
  a20=(a20-a22);
  a22=casadi_sq(a20);
  a21=(a21+a22);
  a22=(a19*a09);
  a17=(a17-a22);
  a22=casadi_sq(a17);
  a21=(a21+a22);
  a21=sqrt(a21);
  a22=(1./a21);
  if (res[0]!=0) res[0][4]=a22;
  a22=arg[0]? arg[0][14] : 0;
  a23=(a22*a02);
  a23=(a06+a23);
  a24=arg[0]? arg[0][10] : 0;
  a25=(a24*a04);
  a23=(a23+a25);
  a23=(a23-a11);
  a11=(a23/a03);
  a01=(a01-a11);
  a11=(a01*a12);
  a02=(a23*a02);
  a22=(a22-a02);
  a02=(a22*a07);
  a11=(a11+a02);
  a04=(a23*a04);
  a04=(a04-a24);
  a24=(a04*a14);
  a11=(a11+a24);
  a24=(a23*a10);
  a05=(a05+a24);
  a24=(a05*a09);
  a11=(a11+a24);
  a24=(a11*a12);
  a01=(a01-a24);
  a18=(a18/a21);
  a24=(a01*a18);
  a07=(a11*a07);
  a22=(a22-a07);
  a15=(a15/a21);
  a07=(a22*a15);
  a24=(a24+a07);
  a14=(a11*a14);
  a04=(a04-a14);
  a20=(a20/a21);
  a14=(a04*a20);
  a24=(a24+a14);
  a14=(a11*a09);
  a05=(a05-a14);
  a17=(a17/a21);
  a14=(a05*a17);
  a24=(a24+a14);
  a14=(a24*a18);
  a01=(a01-a14);
  a14=casadi_sq(a01);
  a15=(a24*a15);
  a22=(a22-a15);
  a22=casadi_sq(a22);
  a14=(a14+a22);
  a20=(a24*a20);
  a04=(a04-a20);
  a04=casadi_sq(a04);
  a14=(a14+a04);
  a04=(a24*a17);
  a05=(a05-a04);
  a04=casadi_sq(a05);
  a14=(a14+a04);
  a14=sqrt(a14);
  a04=(1./a14);
  if (res[0]!=0) res[0][5]=a04;
  a04=5.0000000000000000e-01;
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[1]? arg[1][44] : 0;
  a04=(1./a04);
  if (res[0]!=0) res[0][7]=a04;
  a01=(a01/a14);
  a01=(a01/a14);
  a04=(a23*a01);
  a06=(a06-a04);
  a04=(a24*a01);
  a18=(a18-a04);
  a18=(a18/a21);
  a04=(a16*a18);
  a06=(a06-a04);
  a04=(a11*a01);
  a12=(a12-a04);
  a04=(a19*a18);
  a12=(a12-a04);
  a12=(a12/a13);
  a04=(a08*a12);
  a06=(a06-a04);
  a06=(a06/a03);
  a06=(1./a06);
  if (res[0]!=0) res[0][8]=a06;
  a12=(1./a12);
  if (res[0]!=0) res[0][9]=a12;
  a18=(1./a18);
  if (res[0]!=0) res[0][10]=a18;
  a01=(1./a01);
  if (res[0]!=0) res[0][11]=a01;
  a05=(a05/a14);
  a05=(a05/a14);
  a23=(a23*a05);
  a10=(a10+a23);
  a24=(a24*a05);
  a17=(a17-a24);
  a17=(a17/a21);
  a16=(a16*a17);
  a10=(a10+a16);
  a11=(a11*a05);
  a09=(a09-a11);
  a19=(a19*a17);
  a09=(a09-a19);
  a09=(a09/a13);
  a08=(a08*a09);
  a10=(a10+a08);
  a10=(a10/a03);
  a10=(1./a10);
  if (res[0]!=0) res[0][12]=a10;
  a09=(1./a09);
  if (res[0]!=0) res[0][13]=a09;
  a17=(1./a17);
  if (res[0]!=0) res[0][14]=a17;
  a05=(1./a05);
  if (res[0]!=0) res[0][15]=a05;
  a00=sqrt(a00);
  a00=(1./a00);
  if (res[0]!=0) res[0][16]=a00;
  a00=arg[0]? arg[0][32] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][17]=a00;
  a00=arg[0]? arg[0][28] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][18]=a00;
  a00=1.4323944878270581e-01;
  if (res[0]!=0) res[0][19]=a00;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_px4_kernel_controller_reciprocals_release(int mem) {
}

void quad_x450_camera_paper_px4_kernel_controller_reciprocals_incref(void) {
}

void quad_x450_camera_paper_px4_kernel_controller_reciprocals_decref(void) {
}

casadi_int quad_x450_camera_paper_px4_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int quad_x450_camera_paper_px4_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_px4_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

int quad_x450_camera_paper_px4_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_px4_kernel_ground:(x[25])->(x_ground[25]) */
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
  return 0;
}

int quad_x450_camera_paper_px4_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_ground_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_px4_kernel_ground_release(int mem) {
}

void quad_x450_camera_paper_px4_kernel_ground_incref(void) {
}

void quad_x450_camera_paper_px4_kernel_ground_decref(void) {
}

casadi_int quad_x450_camera_paper_px4_kernel_ground_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_px4_kernel_ground_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_px4_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int quad_x450_camera_paper_px4_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_px4_kernel_dynamics_setup:(i0[35])->(o0[14]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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

int quad_x450_camera_paper_px4_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_px4_kernel_dynamics_setup_release(int mem) {
}

void quad_x450_camera_paper_px4_kernel_dynamics_setup_incref(void) {
}

void quad_x450_camera_paper_px4_kernel_dynamics_setup_decref(void) {
}

casadi_int quad_x450_camera_paper_px4_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int quad_x450_camera_paper_px4_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_px4_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

int quad_x450_camera_paper_px4_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_px4_kernel_controller_setup:(i0[35],i1[45],i2)->(o0[123]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60;
  a00=arg[1]? arg[1][8] : 0;
  a00=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a00;
  a00=0.;
  a01=arg[1]? arg[1][15] : 0;
  a02=(a00<a01);
  a03=arg[2]? arg[2][0] : 0;
  a04=6.2831853071795862e+00;
  a05=1.0000000000000001e-09;
  a01=casadi_fmax(a01,a05);
  a01=(a04*a01);
  a01=(1./a01);
  a01=(a03+a01);
  a01=(a03/a01);
  a01=(a02?a01:0);
  a02=(!a02);
  a06=1.;
  a02=(a02?a06:0);
  a01=(a01+a02);
  if (res[0]!=0) res[0][1]=a01;
  a01=arg[1]? arg[1][11] : 0;
  a02=cos(a01);
  if (res[0]!=0) res[0][2]=a02;
  a01=sin(a01);
  if (res[0]!=0) res[0][3]=a01;
  a01=arg[1]? arg[1][10] : 0;
  a01=(-a01);
  if (res[0]!=0) res[0][4]=a01;
  a02=(1./a02);
  if (res[0]!=0) res[0][5]=a02;
  a02=arg[1]? arg[1][13] : 0;
  a02=casadi_sq(a02);
  if (res[0]!=0) res[0][6]=a02;
  a02=arg[0]? arg[0][11] : 0;
  a01=casadi_sq(a02);
  a01=(a06+a01);
  a07=arg[0]? arg[0][7] : 0;
  a08=casadi_sq(a07);
  a01=(a01+a08);
  a08=arg[0]? arg[0][23] : 0;
  a09=arg[0]? arg[0][22] : 0;
  a10=(a08/a09);
  a11=casadi_sq(a10);
  a01=(a01+a11);
  a01=sqrt(a01);
  a11=(1./a01);
  a12=arg[0]? arg[0][14] : 0;
  a13=(a02/a01);
  a14=(a12*a13);
  a14=(a11+a14);
  a15=arg[0]? arg[0][10] : 0;
  a16=(a07/a01);
  a17=(a15*a16);
  a14=(a14+a17);
  a17=(a10/a01);
  a18=(a10*a17);
  a14=(a14-a18);
  a19=(a14/a01);
  a19=(a06-a19);
  a20=arg[0]? arg[0][12] : 0;
  a21=(a20*a13);
  a21=(a11+a21);
  a22=arg[0]? arg[0][8] : 0;
  a23=(a22*a16);
  a21=(a21+a23);
  a21=(a21+a18);
  a23=(a21/a01);
  a23=(a06-a23);
  a24=casadi_sq(a23);
  a25=(a21*a13);
  a25=(a20-a25);
  a26=casadi_sq(a25);
  a24=(a24+a26);
  a26=(a21*a16);
  a26=(a26-a22);
  a27=casadi_sq(a26);
  a24=(a24+a27);
  a27=(a21*a17);
  a27=(a27-a10);
  a28=casadi_sq(a27);
  a24=(a24+a28);
  a24=sqrt(a24);
  a23=(a23/a24);
  a28=(a19*a23);
  a29=(a14*a13);
  a29=(a12-a29);
  a25=(a25/a24);
  a30=(a29*a25);
  a28=(a28+a30);
  a30=(a14*a16);
  a30=(a30-a15);
  a26=(a26/a24);
  a31=(a30*a26);
  a28=(a28+a31);
  a31=(a14*a17);
  a31=(a10+a31);
  a27=(a27/a24);
  a32=(a31*a27);
  a28=(a28+a32);
  a32=(a28*a23);
  a19=(a19-a32);
  a32=arg[0]? arg[0][13] : 0;
  a33=(a32*a13);
  a33=(a11+a33);
  a34=arg[0]? arg[0][9] : 0;
  a35=(a34*a16);
  a33=(a33+a35);
  a33=(a33-a18);
  a18=(a33/a01);
  a18=(a06-a18);
  a35=(a18*a23);
  a36=(a33*a13);
  a36=(a32-a36);
  a37=(a36*a25);
  a35=(a35+a37);
  a37=(a33*a16);
  a37=(a37-a34);
  a38=(a37*a26);
  a35=(a35+a38);
  a38=(a33*a17);
  a10=(a10+a38);
  a38=(a10*a27);
  a35=(a35+a38);
  a38=(a35*a23);
  a18=(a18-a38);
  a38=casadi_sq(a18);
  a39=(a35*a25);
  a36=(a36-a39);
  a39=casadi_sq(a36);
  a38=(a38+a39);
  a39=(a35*a26);
  a37=(a37-a39);
  a39=casadi_sq(a37);
  a38=(a38+a39);
  a39=(a35*a27);
  a10=(a10-a39);
  a39=casadi_sq(a10);
  a38=(a38+a39);
  a38=sqrt(a38);
  a18=(a18/a38);
  a39=(a19*a18);
  a40=(a28*a25);
  a29=(a29-a40);
  a36=(a36/a38);
  a40=(a29*a36);
  a39=(a39+a40);
  a40=(a28*a26);
  a30=(a30-a40);
  a37=(a37/a38);
  a40=(a30*a37);
  a39=(a39+a40);
  a40=(a28*a27);
  a31=(a31-a40);
  a10=(a10/a38);
  a40=(a31*a10);
  a39=(a39+a40);
  a40=(a39*a18);
  a19=(a19-a40);
  a40=casadi_sq(a19);
  a41=(a39*a36);
  a29=(a29-a41);
  a41=casadi_sq(a29);
  a40=(a40+a41);
  a41=(a39*a37);
  a30=(a30-a41);
  a41=casadi_sq(a30);
  a40=(a40+a41);
  a41=(a39*a10);
  a31=(a31-a41);
  a41=casadi_sq(a31);
  a40=(a40+a41);
  a40=sqrt(a40);
  a19=(a19/a40);
  a19=(a19/a40);
  a41=(a14*a19);
  a11=(a11-a41);
  a41=(a39*a19);
  a18=(a18-a41);
  a18=(a18/a38);
  a41=(a33*a18);
  a11=(a11-a41);
  a41=(a28*a19);
  a23=(a23-a41);
  a41=(a35*a18);
  a23=(a23-a41);
  a23=(a23/a24);
  a41=(a21*a23);
  a11=(a11-a41);
  a11=(a11/a01);
  if (res[0]!=0) res[0][7]=a11;
  a41=arg[1]? arg[1][20] : 0;
  a41=(-a41);
  if (res[0]!=0) res[0][8]=a41;
  a41=arg[1]? arg[1][42] : 0;
  a42=(a00<a41);
  a41=casadi_fmax(a41,a05);
  a41=(a04*a41);
  a41=(1./a41);
  a41=(a03+a41);
  a41=(a03/a41);
  a41=(a42?a41:0);
  a42=(!a42);
  a42=(a42?a06:0);
  a41=(a41+a42);
  if (res[0]!=0) res[0][9]=a41;
  a41=arg[1]? arg[1][44] : 0;
  a29=(a29/a40);
  a42=(a29/a40);
  a43=(a14*a42);
  a43=(a13-a43);
  a44=(a39*a42);
  a44=(a36-a44);
  a44=(a44/a38);
  a45=(a33*a44);
  a43=(a43-a45);
  a45=(a28*a42);
  a45=(a25-a45);
  a46=(a35*a44);
  a45=(a45-a46);
  a45=(a45/a24);
  a46=(a21*a45);
  a43=(a43-a46);
  a43=(a43/a01);
  a46=casadi_sq(a43);
  a47=casadi_sq(a45);
  a46=(a46+a47);
  a47=casadi_sq(a44);
  a46=(a46+a47);
  a47=casadi_sq(a42);
  a46=(a46+a47);
  a47=1.0000000000000000e-03;
  a43=casadi_fabs(a43);
  a45=casadi_fabs(a45);
  a48=casadi_fmax(a43,a45);
  a44=casadi_fabs(a44);
  a48=casadi_fmax(a48,a44);
  a42=casadi_fabs(a42);
  a48=casadi_fmax(a48,a42);
  a48=(a47*a48);
  a43=(a48<a43);
  a43=(a43?a06:0);
  a45=(a48<a45);
  a45=(a45?a06:0);
  a43=(a43+a45);
  a44=(a48<a44);
  a44=(a44?a06:0);
  a43=(a43+a44);
  a48=(a48<a42);
  a48=(a48?a06:0);
  a43=(a43+a48);
  a48=2.;
  a43=(a43/a48);
  a46=(a46/a43);
  a46=sqrt(a46);
  a46=(a41/a46);
  if (res[0]!=0) res[0][10]=a46;
  if (res[0]!=0) res[0][11]=a13;
  a13=arg[1]? arg[1][21] : 0;
  a13=(-a13);
  if (res[0]!=0) res[0][12]=a13;
  a30=(a30/a40);
  a13=(a30/a40);
  a43=(a14*a13);
  a43=(a16+a43);
  a42=(a39*a13);
  a42=(a37-a42);
  a42=(a42/a38);
  a44=(a33*a42);
  a43=(a43+a44);
  a44=(a28*a13);
  a44=(a26-a44);
  a45=(a35*a42);
  a44=(a44-a45);
  a44=(a44/a24);
  a45=(a21*a44);
  a43=(a43+a45);
  a43=(a43/a01);
  a45=casadi_sq(a43);
  a49=casadi_sq(a44);
  a45=(a45+a49);
  a49=casadi_sq(a42);
  a45=(a45+a49);
  a49=casadi_sq(a13);
  a45=(a45+a49);
  a43=casadi_fabs(a43);
  a44=casadi_fabs(a44);
  a49=casadi_fmax(a43,a44);
  a42=casadi_fabs(a42);
  a49=casadi_fmax(a49,a42);
  a13=casadi_fabs(a13);
  a49=casadi_fmax(a49,a13);
  a47=(a47*a49);
  a43=(a47<a43);
  a43=(a43?a06:0);
  a44=(a47<a44);
  a44=(a44?a06:0);
  a43=(a43+a44);
  a42=(a47<a42);
  a42=(a42?a06:0);
  a43=(a43+a42);
  a47=(a47<a13);
  a47=(a47?a06:0);
  a43=(a43+a47);
  a43=(a43/a48);
  a45=(a45/a43);
  a45=sqrt(a45);
  a45=(a41/a45);
  if (res[0]!=0) res[0][13]=a45;
  if (res[0]!=0) res[0][14]=a16;
  if (res[0]!=0) res[0][15]=a29;
  if (res[0]!=0) res[0][16]=a30;
  if (res[0]!=0) res[0][17]=a40;
  if (res[0]!=0) res[0][18]=a14;
  if (res[0]!=0) res[0][19]=a36;
  if (res[0]!=0) res[0][20]=a37;
  if (res[0]!=0) res[0][21]=a39;
  if (res[0]!=0) res[0][22]=a38;
  if (res[0]!=0) res[0][23]=a33;
  if (res[0]!=0) res[0][24]=a25;
  if (res[0]!=0) res[0][25]=a26;
  if (res[0]!=0) res[0][26]=a28;
  if (res[0]!=0) res[0][27]=a35;
  if (res[0]!=0) res[0][28]=a24;
  if (res[0]!=0) res[0][29]=a21;
  if (res[0]!=0) res[0][30]=a01;
  a26=9.9999999999999998e-13;
  a25=casadi_fmax(a11,a26);
  if (res[0]!=0) res[0][31]=a25;
  a37=casadi_fmax(a23,a26);
  if (res[0]!=0) res[0][32]=a37;
  a36=casadi_fmax(a18,a26);
  if (res[0]!=0) res[0][33]=a36;
  a30=casadi_fmax(a19,a26);
  if (res[0]!=0) res[0][34]=a30;
  a29=(a25/a41);
  if (res[0]!=0) res[0][35]=a29;
  a29=(a37/a41);
  if (res[0]!=0) res[0][36]=a29;
  a29=(a36/a41);
  if (res[0]!=0) res[0][37]=a29;
  a29=(a30/a41);
  if (res[0]!=0) res[0][38]=a29;
  a29=casadi_fabs(a11);
  a29=(a26<a29);
  if (res[0]!=0) res[0][39]=a29;
  a16=(a00<a11);
  a43=(!a16);
  a47=(a41/a11);
  a47=(a29?a47:0);
  a43=(a43?a47:0);
  a43=(a29?a43:0);
  a13=(!a29);
  a42=-1.0000000000000000e+30;
  a44=(a13?a42:0);
  a43=(a43+a44);
  if (res[0]!=0) res[0][40]=a43;
  if (res[0]!=0) res[0][41]=a23;
  a43=casadi_fabs(a23);
  a43=(a26<a43);
  if (res[0]!=0) res[0][42]=a43;
  a44=(a00<a23);
  a49=(!a44);
  a50=(a41/a23);
  a50=(a43?a50:0);
  a49=(a49?a50:0);
  a49=(a43?a49:0);
  a51=(!a43);
  a52=(a51?a42:0);
  a49=(a49+a52);
  if (res[0]!=0) res[0][43]=a49;
  if (res[0]!=0) res[0][44]=a18;
  a49=casadi_fabs(a18);
  a49=(a26<a49);
  if (res[0]!=0) res[0][45]=a49;
  a52=(a00<a18);
  a53=(!a52);
  a54=(a41/a18);
  a54=(a49?a54:0);
  a53=(a53?a54:0);
  a53=(a49?a53:0);
  a55=(!a49);
  a56=(a55?a42:0);
  a53=(a53+a56);
  if (res[0]!=0) res[0][46]=a53;
  if (res[0]!=0) res[0][47]=a19;
  a53=casadi_fabs(a19);
  a53=(a26<a53);
  if (res[0]!=0) res[0][48]=a53;
  a56=(a00<a19);
  a57=(!a56);
  a58=(a41/a19);
  a58=(a53?a58:0);
  a57=(a57?a58:0);
  a57=(a53?a57:0);
  a59=(!a53);
  a60=(a59?a42:0);
  a57=(a57+a60);
  if (res[0]!=0) res[0][49]=a57;
  a16=(a16?a47:0);
  a29=(a29?a16:0);
  a16=1.0000000000000000e+30;
  a13=(a13?a16:0);
  a29=(a29+a13);
  if (res[0]!=0) res[0][50]=a29;
  a44=(a44?a50:0);
  a43=(a43?a44:0);
  a51=(a51?a16:0);
  a43=(a43+a51);
  if (res[0]!=0) res[0][51]=a43;
  a52=(a52?a54:0);
  a49=(a49?a52:0);
  a55=(a55?a16:0);
  a49=(a49+a55);
  if (res[0]!=0) res[0][52]=a49;
  a56=(a56?a58:0);
  a53=(a53?a56:0);
  a59=(a59?a16:0);
  a53=(a53+a59);
  if (res[0]!=0) res[0][53]=a53;
  a53=1.0000000000000000e-04;
  a59=arg[1]? arg[1][19] : 0;
  a56=(a53<a59);
  a58=arg[1]? arg[1][18] : 0;
  a59=casadi_fmax(a59,a53);
  a59=(a58/a59);
  a59=(a56?a59:0);
  a56=(!a56);
  a56=(a56?a58:0);
  a59=(a59+a56);
  if (res[0]!=0) res[0][54]=a59;
  a59=arg[1]? arg[1][22] : 0;
  a59=(-a59);
  if (res[0]!=0) res[0][55]=a59;
  a59=arg[1]? arg[1][41] : 0;
  a56=(a00<a59);
  a59=casadi_fmax(a59,a05);
  a04=(a04*a59);
  a04=(1./a04);
  a04=(a03+a04);
  a04=(a03/a04);
  a04=(a56?a04:0);
  a56=(!a56);
  a56=(a56?a06:0);
  a04=(a04+a56);
  if (res[0]!=0) res[0][56]=a04;
  a31=(a31/a40);
  a31=(a31/a40);
  a14=(a14*a31);
  a17=(a17+a14);
  a39=(a39*a31);
  a10=(a10-a39);
  a10=(a10/a38);
  a33=(a33*a10);
  a17=(a17+a33);
  a28=(a28*a31);
  a27=(a27-a28);
  a35=(a35*a10);
  a27=(a27-a35);
  a27=(a27/a24);
  a21=(a21*a27);
  a17=(a17+a21);
  a17=(a17/a01);
  a21=casadi_fabs(a17);
  a35=casadi_fabs(a27);
  a28=casadi_fmax(a21,a35);
  a33=casadi_fabs(a10);
  a28=casadi_fmax(a28,a33);
  a39=casadi_fabs(a31);
  a28=casadi_fmax(a28,a39);
  a28=(a41/a28);
  if (res[0]!=0) res[0][57]=a28;
  a14=(-a28);
  if (res[0]!=0) res[0][58]=a14;
  if (res[0]!=0) res[0][59]=a17;
  a21=(a26<a21);
  if (res[0]!=0) res[0][60]=a21;
  a14=(-a17);
  a14=(a00<a14);
  a04=(!a14);
  a56=(a41/a17);
  a56=(-a56);
  a56=(a21?a56:0);
  a04=(a04?a56:0);
  a04=(a21?a04:0);
  a06=(!a21);
  a59=(a06?a42:0);
  a04=(a04+a59);
  if (res[0]!=0) res[0][61]=a04;
  if (res[0]!=0) res[0][62]=a27;
  a35=(a26<a35);
  if (res[0]!=0) res[0][63]=a35;
  a04=(a00<a27);
  a59=(!a04);
  a05=(a41/a27);
  a05=(a35?a05:0);
  a59=(a59?a05:0);
  a59=(a35?a59:0);
  a58=(!a35);
  a53=(a58?a42:0);
  a59=(a59+a53);
  if (res[0]!=0) res[0][64]=a59;
  if (res[0]!=0) res[0][65]=a10;
  a33=(a26<a33);
  if (res[0]!=0) res[0][66]=a33;
  a59=(a00<a10);
  a53=(!a59);
  a49=(a41/a10);
  a49=(a33?a49:0);
  a53=(a53?a49:0);
  a53=(a33?a53:0);
  a55=(!a33);
  a52=(a55?a42:0);
  a53=(a53+a52);
  if (res[0]!=0) res[0][67]=a53;
  if (res[0]!=0) res[0][68]=a31;
  a26=(a26<a39);
  if (res[0]!=0) res[0][69]=a26;
  a00=(a00<a31);
  a39=(!a00);
  a41=(a41/a31);
  a41=(a26?a41:0);
  a39=(a39?a41:0);
  a39=(a26?a39:0);
  a53=(!a26);
  a42=(a53?a42:0);
  a39=(a39+a42);
  if (res[0]!=0) res[0][70]=a39;
  a14=(a14?a56:0);
  a21=(a21?a14:0);
  a06=(a06?a16:0);
  a21=(a21+a06);
  if (res[0]!=0) res[0][71]=a21;
  a04=(a04?a05:0);
  a35=(a35?a04:0);
  a58=(a58?a16:0);
  a35=(a35+a58);
  if (res[0]!=0) res[0][72]=a35;
  a59=(a59?a49:0);
  a33=(a33?a59:0);
  a55=(a55?a16:0);
  a33=(a33+a55);
  if (res[0]!=0) res[0][73]=a33;
  a00=(a00?a41:0);
  a26=(a26?a00:0);
  a53=(a53?a16:0);
  a26=(a26+a53);
  if (res[0]!=0) res[0][74]=a26;
  a26=sqrt(a09);
  if (res[0]!=0) res[0][75]=a26;
  a53=arg[0]? arg[0][25] : 0;
  a08=(a53*a08);
  if (res[0]!=0) res[0][76]=a08;
  a08=arg[0]? arg[0][27] : 0;
  a16=arg[0]? arg[0][29] : 0;
  a16=(a53*a16);
  a00=arg[0]? arg[0][28] : 0;
  a16=(a16/a00);
  a08=(a08+a16);
  if (res[0]!=0) res[0][77]=a08;
  a08=arg[0]? arg[0][31] : 0;
  a08=casadi_sq(a08);
  if (res[0]!=0) res[0][78]=a08;
  a08=arg[0]? arg[0][30] : 0;
  a08=(a08*a53);
  a08=(a08/a00);
  if (res[0]!=0) res[0][79]=a08;
  a08=9.8066499999999994e+00;
  a53=arg[1]? arg[1][43] : 0;
  a08=(a08/a53);
  if (res[0]!=0) res[0][80]=a08;
  a08=arg[1]? arg[1][2] : 0;
  a48=(a48/a08);
  if (res[0]!=0) res[0][81]=a48;
  a02=(a09*a02);
  if (res[0]!=0) res[0][82]=a02;
  a20=(a09*a20);
  if (res[0]!=0) res[0][83]=a20;
  a32=(a09*a32);
  if (res[0]!=0) res[0][84]=a32;
  a12=(a09*a12);
  if (res[0]!=0) res[0][85]=a12;
  a07=(a09*a07);
  if (res[0]!=0) res[0][86]=a07;
  a22=(a09*a22);
  if (res[0]!=0) res[0][87]=a22;
  a34=(a09*a34);
  if (res[0]!=0) res[0][88]=a34;
  a15=(a09*a15);
  if (res[0]!=0) res[0][89]=a15;
  a15=arg[1]? arg[1][27] : 0;
  a34=arg[1]? arg[1][24] : 0;
  a15=(a15*a34);
  if (res[0]!=0) res[0][90]=a15;
  a15=arg[1]? arg[1][38] : 0;
  a15=(-a15);
  if (res[0]!=0) res[0][91]=a15;
  a15=arg[1]? arg[1][32] : 0;
  a34=arg[1]? arg[1][29] : 0;
  a15=(a15*a34);
  if (res[0]!=0) res[0][92]=a15;
  a15=arg[1]? arg[1][39] : 0;
  a15=(-a15);
  if (res[0]!=0) res[0][93]=a15;
  a15=arg[1]? arg[1][37] : 0;
  a34=arg[1]? arg[1][34] : 0;
  a15=(a15*a34);
  if (res[0]!=0) res[0][94]=a15;
  a15=arg[1]? arg[1][40] : 0;
  a15=(-a15);
  if (res[0]!=0) res[0][95]=a15;
  a03=(1./a03);
  if (res[0]!=0) res[0][96]=a03;
  a03=1.0197162129779283e-01;
  if (res[0]!=0) res[0][97]=a03;
  a03=5.0000000000000000e-01;
  if (res[0]!=0) res[0][98]=a03;
  a40=(1./a40);
  if (res[0]!=0) res[0][99]=a40;
  a38=(1./a38);
  if (res[0]!=0) res[0][100]=a38;
  a24=(1./a24);
  if (res[0]!=0) res[0][101]=a24;
  a01=(1./a01);
  if (res[0]!=0) res[0][102]=a01;
  a25=(1./a25);
  if (res[0]!=0) res[0][103]=a25;
  a37=(1./a37);
  if (res[0]!=0) res[0][104]=a37;
  a36=(1./a36);
  if (res[0]!=0) res[0][105]=a36;
  a30=(1./a30);
  if (res[0]!=0) res[0][106]=a30;
  a11=(1./a11);
  if (res[0]!=0) res[0][107]=a11;
  a23=(1./a23);
  if (res[0]!=0) res[0][108]=a23;
  a18=(1./a18);
  if (res[0]!=0) res[0][109]=a18;
  a19=(1./a19);
  if (res[0]!=0) res[0][110]=a19;
  a17=(1./a17);
  if (res[0]!=0) res[0][111]=a17;
  a27=(1./a27);
  if (res[0]!=0) res[0][112]=a27;
  a10=(1./a10);
  if (res[0]!=0) res[0][113]=a10;
  a31=(1./a31);
  if (res[0]!=0) res[0][114]=a31;
  a26=(1./a26);
  if (res[0]!=0) res[0][115]=a26;
  a26=arg[0]? arg[0][32] : 0;
  a26=(1./a26);
  if (res[0]!=0) res[0][116]=a26;
  a00=(1./a00);
  if (res[0]!=0) res[0][117]=a00;
  a09=(1./a09);
  if (res[0]!=0) res[0][118]=a09;
  a46=(1./a46);
  if (res[0]!=0) res[0][119]=a46;
  a45=(1./a45);
  if (res[0]!=0) res[0][120]=a45;
  a28=(1./a28);
  if (res[0]!=0) res[0][121]=a28;
  a28=1.4323944878270581e-01;
  if (res[0]!=0) res[0][122]=a28;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_setup_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_px4_kernel_controller_setup_release(int mem) {
}

void quad_x450_camera_paper_px4_kernel_controller_setup_incref(void) {
}

void quad_x450_camera_paper_px4_kernel_controller_setup_decref(void) {
}

casadi_int quad_x450_camera_paper_px4_kernel_controller_setup_n_in(void) { return 3;}

casadi_int quad_x450_camera_paper_px4_kernel_controller_setup_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_px4_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int quad_x450_camera_paper_px4_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


