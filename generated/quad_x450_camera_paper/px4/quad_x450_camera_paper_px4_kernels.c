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
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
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
static const casadi_int casadi_s6[3] = {4, 1, 1};
static const casadi_int casadi_s7[3] = {3, 1, 1};
static const casadi_int casadi_s8[3] = {125, 1, 1};

/* quad_x450_camera_paper_px4_kernel_controller:(i0[25],i1[19],i2[14],i3[35],i4[45],i5,i6[19])->(o0[4],o1[19]) */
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
  casadi_real a108, a109, a110, a111, a112, a113, a114;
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
  a009=sqrt(a009);
  a012=arg[4]? arg[4][8] : 0;
  a009=(a009<=a012);
  a008=(a009?a008:0);
  a013=(!a009);
  a014=casadi_sq(a005);
  a015=casadi_sq(a010);
  a014=(a014+a015);
  a015=1.0000000000000001e-09;
  a016=(a014+a015);
  a016=sqrt(a016);
  a017=(a012<=a016);
  a018=(a005/a016);
  a018=(a018*a012);
  a019=(a017?a018:0);
  a020=(!a017);
  a021=(a007-a005);
  a021=casadi_sq(a021);
  a022=(a006-a010);
  a022=casadi_sq(a022);
  a021=(a021+a022);
  a021=sqrt(a021);
  a022=1.0000000000000000e-03;
  a021=(a021<a022);
  a018=(a021?a018:0);
  a023=(!a021);
  a024=(a016<a022);
  a025=casadi_sq(a007);
  a026=casadi_sq(a006);
  a025=(a025+a026);
  a025=(a025+a015);
  a025=sqrt(a025);
  a007=(a007/a025);
  a026=(a007*a012);
  a026=(a024?a026:0);
  a027=(!a024);
  a028=(a007*a005);
  a006=(a006/a025);
  a025=(a006*a010);
  a028=(a028+a025);
  a025=casadi_sq(a028);
  a029=casadi_sq(a012);
  a014=(a014-a029);
  a025=(a025-a014);
  a014=0.;
  a025=casadi_fmax(a025,a014);
  a025=sqrt(a025);
  a025=(a025-a028);
  a007=(a025*a007);
  a005=(a005+a007);
  a005=(a027?a005:0);
  a026=(a026+a005);
  a026=(a023?a026:0);
  a018=(a018+a026);
  a018=(a020?a018:0);
  a019=(a019+a018);
  a019=(a013?a019:0);
  a008=(a008+a019);
  a019=arg[0]? arg[0][3] : 0;
  a008=(a008-a019);
  a018=arg[4]? arg[4][2] : 0;
  a026=(a008*a018);
  a004=(a004+a026);
  a026=arg[1]? arg[1][0] : 0;
  a004=(a004+a026);
  a005=arg[1]? arg[1][3] : 0;
  a007=arg[4]? arg[4][15] : 0;
  a028=(a014<a007);
  a029=arg[5]? arg[5][0] : 0;
  a030=6.2831853071795862e+00;
  a007=casadi_fmax(a007,a015);
  a007=(a030*a007);
  a007=(1./a007);
  a007=(a029+a007);
  a007=(a029/a007);
  a007=(a028?a007:0);
  a028=(!a028);
  a031=1.;
  a028=(a028?a031:0);
  a007=(a007+a028);
  a028=arg[1]? arg[1][6] : 0;
  a028=(a019-a028);
  a028=(a028/a029);
  a028=(a028-a005);
  a028=(a007*a028);
  a005=(a005+a028);
  a028=arg[4]? arg[4][4] : 0;
  a032=(a005*a028);
  a004=(a004-a032);
  a032=casadi_sq(a004);
  a033=arg[2]? arg[2][7] : 0;
  a009=(a009?a011:0);
  a016=(a010/a016);
  a016=(a016*a012);
  a017=(a017?a016:0);
  a021=(a021?a016:0);
  a012=(a006*a012);
  a024=(a024?a012:0);
  a025=(a025*a006);
  a010=(a010+a025);
  a027=(a027?a010:0);
  a024=(a024+a027);
  a023=(a023?a024:0);
  a021=(a021+a023);
  a020=(a020?a021:0);
  a017=(a017+a020);
  a013=(a013?a017:0);
  a009=(a009+a013);
  a013=arg[0]? arg[0][4] : 0;
  a009=(a009-a013);
  a017=(a009*a018);
  a033=(a033+a017);
  a017=arg[1]? arg[1][1] : 0;
  a033=(a033+a017);
  a020=arg[1]? arg[1][4] : 0;
  a021=arg[1]? arg[1][7] : 0;
  a021=(a013-a021);
  a021=(a021/a029);
  a021=(a021-a020);
  a021=(a007*a021);
  a020=(a020+a021);
  a028=(a020*a028);
  a033=(a033-a028);
  a028=casadi_sq(a033);
  a032=(a032+a028);
  a028=9.6170384222499990e+01;
  a028=(a032+a028);
  a028=sqrt(a028);
  a021=(a003/a028);
  a023=(a002<=a021);
  a024=(a004/a028);
  a027=(a023?a024:0);
  a010=(!a023);
  a001=sin(a001);
  a025=(a001*a024);
  a024=casadi_sq(a024);
  a028=(a033/a028);
  a006=casadi_sq(a028);
  a024=(a024+a006);
  a006=9.9999999999999998e-13;
  a024=(a024+a006);
  a024=sqrt(a024);
  a025=(a025/a024);
  a025=(a010?a025:0);
  a027=(a027+a025);
  a025=arg[4]? arg[4][43] : 0;
  a012=arg[2]? arg[2][8] : 0;
  a016=arg[2]? arg[2][5] : 0;
  a011=arg[2]? arg[2][2] : 0;
  a034=arg[0]? arg[0][2] : 0;
  a011=(a011-a034);
  a034=arg[4]? arg[4][1] : 0;
  a011=(a011*a034);
  a016=(a016+a011);
  a011=arg[4]? arg[4][10] : 0;
  a011=(-a011);
  a016=casadi_fmax(a016,a011);
  a011=arg[4]? arg[4][9] : 0;
  a016=casadi_fmin(a016,a011);
  a011=arg[0]? arg[0][5] : 0;
  a016=(a016-a011);
  a034=arg[4]? arg[4][5] : 0;
  a034=(a016*a034);
  a012=(a012+a034);
  a034=arg[1]? arg[1][2] : 0;
  a035=-9.8066499999999994e+00;
  a034=casadi_fmax(a034,a035);
  a034=casadi_fmin(a034,a003);
  a012=(a012+a034);
  a035=arg[1]? arg[1][5] : 0;
  a036=arg[1]? arg[1][8] : 0;
  a036=(a011-a036);
  a036=(a036/a029);
  a036=(a036-a035);
  a007=(a007*a036);
  a035=(a035+a007);
  a007=arg[4]? arg[4][7] : 0;
  a007=(a035*a007);
  a012=(a012-a007);
  a012=(a012*a025);
  a012=(a012/a003);
  a012=(a025+a012);
  a021=(a023?a021:0);
  a002=(a010?a002:0);
  a021=(a021+a002);
  a012=(a012/a021);
  a002=arg[4]? arg[4][12] : 0;
  a012=casadi_fmax(a012,a002);
  a027=(a027*a012);
  a007=arg[4]? arg[4][13] : 0;
  a036=casadi_sq(a007);
  a021=(a021*a012);
  a037=casadi_sq(a027);
  a023=(a023?a028:0);
  a001=(a001*a028);
  a001=(a001/a024);
  a010=(a010?a001:0);
  a023=(a023+a010);
  a023=(a023*a012);
  a012=casadi_sq(a023);
  a037=(a037+a012);
  a012=1.0000000000000001e-18;
  a037=(a037+a012);
  a037=sqrt(a037);
  a012=arg[4]? arg[4][14] : 0;
  a012=casadi_fmin(a037,a012);
  a012=casadi_sq(a012);
  a012=(a036-a012);
  a012=casadi_fmax(a012,a014);
  a012=sqrt(a012);
  a012=casadi_fmin(a021,a012);
  a010=casadi_sq(a012);
  a036=(a036-a010);
  a036=casadi_fmax(a036,a014);
  a036=sqrt(a036);
  a001=(a036<a037);
  a036=(a036/a037);
  a036=(a001?a036:0);
  a001=(!a001);
  a001=(a001?a031:0);
  a036=(a036+a001);
  a027=(a027*a036);
  a001=casadi_sq(a027);
  a023=(a023*a036);
  a036=casadi_sq(a023);
  a001=(a001+a036);
  a001=(a001+a010);
  a001=sqrt(a001);
  a000=(a000*a001);
  a010=arg[4]? arg[4][44] : 0;
  a000=(a000*a010);
  a036=arg[3]? arg[3][11] : 0;
  a037=casadi_sq(a036);
  a037=(a031+a037);
  a024=arg[3]? arg[3][7] : 0;
  a028=casadi_sq(a024);
  a037=(a037+a028);
  a028=arg[3]? arg[3][23] : 0;
  a038=arg[6]? arg[6][0] : 0;
  a039=(a028*a038);
  a040=casadi_sq(a039);
  a037=(a037+a040);
  a037=sqrt(a037);
  a037=(1./a037);
  a040=arg[3]? arg[3][14] : 0;
  a041=arg[6]? arg[6][1] : 0;
  a042=(a036*a041);
  a043=(a040*a042);
  a043=(a037+a043);
  a044=arg[3]? arg[3][10] : 0;
  a045=(a024*a041);
  a046=(a044*a045);
  a043=(a043+a046);
  a046=(a039*a041);
  a047=(a039*a046);
  a043=(a043-a047);
  a048=(a043*a041);
  a048=(a031-a048);
  a049=arg[3]? arg[3][12] : 0;
  a050=(a049*a042);
  a050=(a037+a050);
  a051=arg[3]? arg[3][8] : 0;
  a052=(a051*a045);
  a050=(a050+a052);
  a050=(a050+a047);
  a052=(a050*a041);
  a052=(a031-a052);
  a053=arg[6]? arg[6][2] : 0;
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
  a059=(a039+a059);
  a060=(a050*a046);
  a060=(a060-a039);
  a060=(a060*a053);
  a061=(a059*a060);
  a054=(a054+a061);
  a061=(a054*a052);
  a048=(a048-a061);
  a061=arg[3]? arg[3][13] : 0;
  a062=(a061*a042);
  a062=(a037+a062);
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
  a039=(a039+a067);
  a067=(a039*a060);
  a064=(a064+a067);
  a067=(a064*a052);
  a047=(a047-a067);
  a067=arg[6]? arg[6][3] : 0;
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
  a039=(a039-a069);
  a039=(a039*a067);
  a069=(a059*a039);
  a068=(a068+a069);
  a069=(a068*a047);
  a048=(a048-a069);
  a069=arg[6]? arg[6][4] : 0;
  a048=(a048*a069);
  a048=(a048*a069);
  a070=(a043*a048);
  a037=(a037-a070);
  a070=(a068*a048);
  a047=(a047-a070);
  a047=(a047*a067);
  a070=(a062*a047);
  a037=(a037-a070);
  a070=(a054*a048);
  a052=(a052-a070);
  a070=(a064*a047);
  a052=(a052-a070);
  a052=(a052*a053);
  a070=(a050*a052);
  a037=(a037-a070);
  a037=(a037*a041);
  a070=(a000*a037);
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
  a073=(a073/a074);
  a077=(a077/a074);
  a075=(a075/a074);
  a078=(a077*a075);
  a076=(a076/a074);
  a074=(a073*a076);
  a079=(a078+a074);
  a080=(a075*a077);
  a081=(a080+a074);
  a079=(a079+a081);
  a081=(a027/a001);
  a082=(a079*a081);
  a083=(a077*a076);
  a084=(a073*a075);
  a085=(a083-a084);
  a086=(a076*a077);
  a087=(a086-a084);
  a085=(a085+a087);
  a087=(a023/a001);
  a088=(a085*a087);
  a082=(a082+a088);
  a088=casadi_sq(a077);
  a089=casadi_sq(a073);
  a088=(a088+a089);
  a089=casadi_sq(a076);
  a090=casadi_sq(a075);
  a089=(a089+a090);
  a088=(a088-a089);
  a012=(a012/a001);
  a001=(a088*a012);
  a082=(a082+a001);
  a082=(a031+a082);
  a001=casadi_sq(a082);
  a089=(a085*a012);
  a090=(a088*a087);
  a089=(a089-a090);
  a090=casadi_sq(a089);
  a001=(a001+a090);
  a090=(a088*a081);
  a091=(a079*a012);
  a090=(a090-a091);
  a091=casadi_sq(a090);
  a001=(a001+a091);
  a079=(a079*a087);
  a085=(a085*a081);
  a079=(a079-a085);
  a085=casadi_sq(a079);
  a001=(a001+a085);
  a001=sqrt(a001);
  a082=(a082/a001);
  a085=(a082*a073);
  a089=(a089/a001);
  a091=(a089*a075);
  a090=(a090/a001);
  a092=(a090*a076);
  a091=(a091+a092);
  a079=(a079/a001);
  a001=(a079*a077);
  a091=(a091+a001);
  a085=(a085-a091);
  a091=arg[4]? arg[4][19] : 0;
  a001=(a082*a075);
  a092=(a073*a089);
  a001=(a001+a092);
  a092=(a090*a077);
  a093=(a079*a076);
  a092=(a092-a093);
  a001=(a001+a092);
  a092=(a082*a077);
  a093=(a073*a079);
  a092=(a092+a093);
  a093=(a089*a076);
  a094=(a090*a075);
  a093=(a093-a094);
  a092=(a092+a093);
  a093=(a001*a092);
  a082=(a082*a076);
  a090=(a073*a090);
  a082=(a082+a090);
  a079=(a079*a075);
  a089=(a089*a077);
  a079=(a079-a089);
  a082=(a082+a079);
  a079=(a085*a082);
  a093=(a093-a079);
  a089=(a092*a001);
  a089=(a089-a079);
  a093=(a093+a089);
  a089=arg[2]? arg[2][12] : 0;
  a079=cos(a089);
  a090=(a079*a012);
  a094=casadi_sq(a090);
  a089=sin(a089);
  a095=(a089*a012);
  a096=casadi_sq(a095);
  a094=(a094+a096);
  a089=(a089*a087);
  a079=(a079*a081);
  a089=(a089+a079);
  a079=casadi_sq(a089);
  a094=(a094+a079);
  a094=sqrt(a094);
  a090=(a090/a094);
  a079=(a093*a090);
  a096=casadi_sq(a001);
  a097=casadi_sq(a085);
  a096=(a096+a097);
  a097=casadi_sq(a092);
  a098=casadi_sq(a082);
  a097=(a097+a098);
  a096=(a096-a097);
  a089=(a089/a094);
  a097=(a096*a089);
  a079=(a079+a097);
  a079=(a079*a087);
  a087=(a001*a082);
  a097=(a085*a092);
  a087=(a087+a097);
  a098=(a082*a001);
  a098=(a098+a097);
  a087=(a087+a098);
  a098=(a087*a089);
  a095=(a095/a094);
  a094=(a093*a095);
  a098=(a098+a094);
  a098=(a098*a081);
  a079=(a079-a098);
  a098=(a096*a095);
  a081=(a087*a090);
  a098=(a098-a081);
  a098=(a098*a012);
  a079=(a079+a098);
  a096=(a096*a090);
  a087=(a087*a095);
  a096=(a096+a087);
  a093=(a093*a089);
  a096=(a096-a093);
  a079=atan2(a079,a096);
  a079=(a091*a079);
  a096=arg[6]? arg[6][5] : 0;
  a079=(a079*a096);
  a093=cos(a079);
  a089=(a085*a093);
  a079=sin(a079);
  a087=(a092*a079);
  a089=(a089-a087);
  a087=(a073*a089);
  a095=(a093*a001);
  a090=(a082*a079);
  a095=(a095+a090);
  a090=(a075*a095);
  a082=(a093*a082);
  a001=(a001*a079);
  a082=(a082-a001);
  a001=(a076*a082);
  a090=(a090+a001);
  a085=(a085*a079);
  a093=(a093*a092);
  a085=(a085+a093);
  a093=(a077*a085);
  a090=(a090+a093);
  a087=(a087+a090);
  a087=(a087<a014);
  a090=-1.;
  a090=(a087?a090:0);
  a087=(!a087);
  a087=(a087?a031:0);
  a090=(a090+a087);
  a090=(2.*a090);
  a087=(a073*a095);
  a093=(a089*a075);
  a087=(a087-a093);
  a093=(a077*a082);
  a092=(a076*a085);
  a093=(a093-a092);
  a087=(a087+a093);
  a087=(a090*a087);
  a093=arg[4]? arg[4][16] : 0;
  a087=(a087*a093);
  a078=(a078-a074);
  a080=(a080-a074);
  a078=(a078+a080);
  a080=arg[2]? arg[2][13] : 0;
  a078=(a078*a080);
  a087=(a087+a078);
  a078=arg[4]? arg[4][20] : 0;
  a074=(-a078);
  a087=casadi_fmax(a087,a074);
  a087=casadi_fmin(a087,a078);
  a078=arg[0]? arg[0][10] : 0;
  a074=(a087-a078);
  a072=(a072*a074);
  a093=arg[4]? arg[4][25] : 0;
  a092=arg[1]? arg[1][12] : 0;
  a079=arg[4]? arg[4][42] : 0;
  a001=(a014<a079);
  a079=casadi_fmax(a079,a015);
  a079=(a030*a079);
  a079=(1./a079);
  a079=(a029+a079);
  a079=(a029/a079);
  a079=(a001?a079:0);
  a001=(!a001);
  a001=(a001?a031:0);
  a079=(a079+a001);
  a001=arg[1]? arg[1][15] : 0;
  a001=(a078-a001);
  a001=(a001/a029);
  a001=(a001-a092);
  a001=(a079*a001);
  a092=(a092+a001);
  a093=(a093*a092);
  a072=(a072-a093);
  a072=(a071*a072);
  a093=arg[1]? arg[1][9] : 0;
  a072=(a072+a093);
  a001=arg[4]? arg[4][26] : 0;
  a001=(a001*a087);
  a072=(a072+a001);
  a001=(a068*a065);
  a055=(a055-a001);
  a055=(a055*a069);
  a001=(a055*a069);
  a087=(a043*a001);
  a087=(a042-a087);
  a098=(a068*a001);
  a098=(a065-a098);
  a098=(a098*a067);
  a012=(a062*a098);
  a087=(a087-a012);
  a012=(a054*a001);
  a012=(a056-a012);
  a081=(a064*a098);
  a012=(a012-a081);
  a012=(a012*a053);
  a081=(a050*a012);
  a087=(a087-a081);
  a087=(a087*a041);
  a081=casadi_sq(a087);
  a094=casadi_sq(a012);
  a081=(a081+a094);
  a094=casadi_sq(a098);
  a081=(a081+a094);
  a094=casadi_sq(a001);
  a081=(a081+a094);
  a087=casadi_fabs(a087);
  a012=casadi_fabs(a012);
  a094=casadi_fmax(a087,a012);
  a098=casadi_fabs(a098);
  a094=casadi_fmax(a094,a098);
  a001=casadi_fabs(a001);
  a094=casadi_fmax(a094,a001);
  a094=(a022*a094);
  a087=(a094<a087);
  a087=(a087?a031:0);
  a012=(a094<a012);
  a012=(a012?a031:0);
  a087=(a087+a012);
  a098=(a094<a098);
  a098=(a098?a031:0);
  a087=(a087+a098);
  a094=(a094<a001);
  a094=(a094?a031:0);
  a087=(a087+a094);
  a087=(a087*a096);
  a081=(a081/a087);
  a081=sqrt(a081);
  a081=(a010/a081);
  a072=(a072*a081);
  a042=(a042*a072);
  a087=arg[4]? arg[4][32] : 0;
  a094=arg[4]? arg[4][28] : 0;
  a001=(a073*a082);
  a098=(a089*a076);
  a001=(a001-a098);
  a098=(a075*a085);
  a012=(a077*a095);
  a098=(a098-a012);
  a001=(a001+a098);
  a001=(a090*a001);
  a098=arg[4]? arg[4][17] : 0;
  a001=(a001*a098);
  a083=(a083+a084);
  a084=(a084+a086);
  a083=(a083+a084);
  a083=(a083*a080);
  a001=(a001+a083);
  a083=arg[4]? arg[4][21] : 0;
  a084=(-a083);
  a001=casadi_fmax(a001,a084);
  a001=casadi_fmin(a001,a083);
  a083=arg[0]? arg[0][11] : 0;
  a084=(a001-a083);
  a094=(a094*a084);
  a086=arg[4]? arg[4][30] : 0;
  a098=arg[1]? arg[1][13] : 0;
  a012=arg[1]? arg[1][16] : 0;
  a012=(a083-a012);
  a012=(a012/a029);
  a012=(a012-a098);
  a012=(a079*a012);
  a098=(a098+a012);
  a086=(a086*a098);
  a094=(a094-a086);
  a094=(a087*a094);
  a086=arg[1]? arg[1][10] : 0;
  a094=(a094+a086);
  a012=arg[4]? arg[4][31] : 0;
  a012=(a012*a001);
  a094=(a094+a012);
  a012=(a068*a066);
  a057=(a057-a012);
  a057=(a057*a069);
  a012=(a057*a069);
  a001=(a043*a012);
  a001=(a045+a001);
  a097=(a068*a012);
  a097=(a066-a097);
  a097=(a097*a067);
  a099=(a062*a097);
  a001=(a001+a099);
  a099=(a054*a012);
  a099=(a058-a099);
  a100=(a064*a097);
  a099=(a099-a100);
  a099=(a099*a053);
  a100=(a050*a099);
  a001=(a001+a100);
  a001=(a001*a041);
  a100=casadi_sq(a001);
  a101=casadi_sq(a099);
  a100=(a100+a101);
  a101=casadi_sq(a097);
  a100=(a100+a101);
  a101=casadi_sq(a012);
  a100=(a100+a101);
  a001=casadi_fabs(a001);
  a099=casadi_fabs(a099);
  a101=casadi_fmax(a001,a099);
  a097=casadi_fabs(a097);
  a101=casadi_fmax(a101,a097);
  a012=casadi_fabs(a012);
  a101=casadi_fmax(a101,a012);
  a022=(a022*a101);
  a001=(a022<a001);
  a001=(a001?a031:0);
  a099=(a022<a099);
  a099=(a099?a031:0);
  a001=(a001+a099);
  a097=(a022<a097);
  a097=(a097?a031:0);
  a001=(a001+a097);
  a022=(a022<a012);
  a022=(a022?a031:0);
  a001=(a001+a022);
  a001=(a001*a096);
  a100=(a100/a001);
  a100=sqrt(a100);
  a100=(a010/a100);
  a094=(a094*a100);
  a045=(a045*a094);
  a042=(a042-a045);
  a055=(a055*a072);
  a057=(a057*a094);
  a055=(a055+a057);
  a055=(a055*a069);
  a057=(a043*a055);
  a042=(a042-a057);
  a065=(a065*a072);
  a066=(a066*a094);
  a065=(a065+a066);
  a066=(a068*a055);
  a065=(a065-a066);
  a065=(a065*a067);
  a066=(a062*a065);
  a042=(a042-a066);
  a056=(a056*a072);
  a058=(a058*a094);
  a056=(a056+a058);
  a058=(a054*a055);
  a056=(a056-a058);
  a058=(a064*a065);
  a056=(a056-a058);
  a056=(a056*a053);
  a058=(a050*a056);
  a042=(a042-a058);
  a042=(a042*a041);
  a058=casadi_fmax(a037,a006);
  a066=(a042/a058);
  a057=casadi_fmax(a052,a006);
  a045=(a056/a057);
  a001=casadi_fmin(a066,a045);
  a096=casadi_fmax(a047,a006);
  a022=(a065/a096);
  a001=casadi_fmin(a001,a022);
  a012=casadi_fmax(a048,a006);
  a097=(a055/a012);
  a001=casadi_fmin(a001,a097);
  a066=(a066-a001);
  a099=arg[6]? arg[6][6] : 0;
  a058=(a058*a099);
  a066=(a066*a058);
  a066=casadi_fmax(a031,a066);
  a045=(a045-a001);
  a057=(a057*a099);
  a045=(a045*a057);
  a066=casadi_fmax(a066,a045);
  a022=(a022-a001);
  a096=(a096*a099);
  a022=(a022*a096);
  a066=casadi_fmax(a066,a022);
  a097=(a097-a001);
  a012=(a012*a099);
  a097=(a097*a012);
  a066=casadi_fmax(a066,a097);
  a066=(1./a066);
  a066=casadi_fabs(a066);
  a042=(a066*a042);
  a070=(a070+a042);
  a042=-1.0000000000000000e+30;
  a097=casadi_fabs(a037);
  a097=(a006<a097);
  a012=(a014<a037);
  a099=(!a012);
  a001=arg[6]? arg[6][7] : 0;
  a022=(a010*a001);
  a022=(a097?a022:0);
  a099=(a099?a022:0);
  a099=(a097?a099:0);
  a096=(!a097);
  a045=(a096?a042:0);
  a099=(a099+a045);
  a001=(a070*a001);
  a001=(a097?a001:0);
  a099=(a099-a001);
  a099=casadi_fmax(a042,a099);
  a045=casadi_fabs(a052);
  a045=(a006<a045);
  a057=(a014<a052);
  a058=(!a057);
  a101=arg[6]? arg[6][8] : 0;
  a102=(a010*a101);
  a102=(a045?a102:0);
  a058=(a058?a102:0);
  a058=(a045?a058:0);
  a103=(!a045);
  a104=(a103?a042:0);
  a058=(a058+a104);
  a104=(a000*a052);
  a056=(a066*a056);
  a104=(a104+a056);
  a101=(a104*a101);
  a101=(a045?a101:0);
  a058=(a058-a101);
  a099=casadi_fmax(a099,a058);
  a058=casadi_fabs(a047);
  a058=(a006<a058);
  a056=(a014<a047);
  a105=(!a056);
  a106=arg[6]? arg[6][9] : 0;
  a107=(a010*a106);
  a107=(a058?a107:0);
  a105=(a105?a107:0);
  a105=(a058?a105:0);
  a108=(!a058);
  a109=(a108?a042:0);
  a105=(a105+a109);
  a109=(a000*a047);
  a065=(a066*a065);
  a109=(a109+a065);
  a106=(a109*a106);
  a106=(a058?a106:0);
  a105=(a105-a106);
  a099=casadi_fmax(a099,a105);
  a105=casadi_fabs(a048);
  a105=(a006<a105);
  a065=(a014<a048);
  a110=(!a065);
  a111=arg[6]? arg[6][10] : 0;
  a112=(a010*a111);
  a112=(a105?a112:0);
  a110=(a110?a112:0);
  a110=(a105?a110:0);
  a113=(!a105);
  a114=(a113?a042:0);
  a110=(a110+a114);
  a000=(a000*a048);
  a066=(a066*a055);
  a000=(a000+a066);
  a111=(a000*a111);
  a111=(a105?a111:0);
  a110=(a110-a111);
  a099=casadi_fmax(a099,a110);
  a099=casadi_fmax(a014,a099);
  a110=1.0000000000000000e+30;
  a012=(a012?a022:0);
  a097=(a097?a012:0);
  a096=(a096?a110:0);
  a097=(a097+a096);
  a097=(a097-a001);
  a097=casadi_fmin(a110,a097);
  a057=(a057?a102:0);
  a045=(a045?a057:0);
  a103=(a103?a110:0);
  a045=(a045+a103);
  a045=(a045-a101);
  a097=casadi_fmin(a097,a045);
  a056=(a056?a107:0);
  a058=(a058?a056:0);
  a108=(a108?a110:0);
  a058=(a058+a108);
  a058=(a058-a106);
  a097=casadi_fmin(a097,a058);
  a065=(a065?a112:0);
  a105=(a105?a065:0);
  a113=(a113?a110:0);
  a105=(a105+a113);
  a105=(a105-a111);
  a097=casadi_fmin(a097,a105);
  a099=casadi_fmin(a099,a097);
  a037=(a099*a037);
  a070=(a070+a037);
  a037=arg[1]? arg[1][18] : 0;
  a097=arg[4]? arg[4][41] : 0;
  a105=(a014<a097);
  a097=casadi_fmax(a097,a015);
  a030=(a030*a097);
  a030=(1./a030);
  a030=(a029+a030);
  a030=(a029/a030);
  a030=(a105?a030:0);
  a105=(!a105);
  a105=(a105?a031:0);
  a030=(a030+a105);
  a105=arg[4]? arg[4][37] : 0;
  a097=arg[4]? arg[4][33] : 0;
  a073=(a073*a085);
  a089=(a089*a077);
  a073=(a073-a089);
  a076=(a076*a095);
  a075=(a075*a082);
  a076=(a076-a075);
  a073=(a073+a076);
  a090=(a090*a073);
  a073=1.0000000000000000e-04;
  a076=(a073<a091);
  a075=arg[4]? arg[4][18] : 0;
  a091=casadi_fmax(a091,a073);
  a091=(a075/a091);
  a091=(a076?a091:0);
  a076=(!a076);
  a076=(a076?a075:0);
  a091=(a091+a076);
  a090=(a090*a091);
  a088=(a088*a080);
  a090=(a090+a088);
  a088=arg[4]? arg[4][22] : 0;
  a080=(-a088);
  a090=casadi_fmax(a090,a080);
  a090=casadi_fmin(a090,a088);
  a088=arg[0]? arg[0][12] : 0;
  a080=(a090-a088);
  a097=(a097*a080);
  a091=arg[4]? arg[4][35] : 0;
  a076=arg[1]? arg[1][14] : 0;
  a075=arg[1]? arg[1][17] : 0;
  a075=(a088-a075);
  a075=(a075/a029);
  a075=(a075-a076);
  a079=(a079*a075);
  a076=(a076+a079);
  a091=(a091*a076);
  a097=(a097-a091);
  a097=(a105*a097);
  a091=arg[1]? arg[1][11] : 0;
  a097=(a097+a091);
  a079=arg[4]? arg[4][36] : 0;
  a079=(a079*a090);
  a097=(a097+a079);
  a097=(a097-a037);
  a030=(a030*a097);
  a037=(a037+a030);
  a030=(a068*a039);
  a059=(a059-a030);
  a059=(a059*a069);
  a059=(a059*a069);
  a043=(a043*a059);
  a046=(a046+a043);
  a068=(a068*a059);
  a039=(a039-a068);
  a039=(a039*a067);
  a062=(a062*a039);
  a046=(a046+a062);
  a054=(a054*a059);
  a060=(a060-a054);
  a064=(a064*a039);
  a060=(a060-a064);
  a060=(a060*a053);
  a050=(a050*a060);
  a046=(a046+a050);
  a046=(a046*a041);
  a041=casadi_fabs(a046);
  a050=casadi_fabs(a060);
  a053=casadi_fmax(a041,a050);
  a064=casadi_fabs(a039);
  a053=casadi_fmax(a053,a064);
  a054=casadi_fabs(a059);
  a053=casadi_fmax(a053,a054);
  a053=(a010/a053);
  a062=(a037*a053);
  a067=(-a053);
  a067=casadi_fmax(a062,a067);
  a067=casadi_fmin(a067,a053);
  a041=(a006<a041);
  a068=(-a046);
  a068=(a014<a068);
  a043=(!a068);
  a069=arg[6]? arg[6][11] : 0;
  a030=(a010*a069);
  a030=(-a030);
  a030=(a041?a030:0);
  a043=(a043?a030:0);
  a043=(a041?a043:0);
  a097=(!a041);
  a079=(a097?a042:0);
  a043=(a043+a079);
  a069=(a070*a069);
  a069=(-a069);
  a069=(a041?a069:0);
  a043=(a043-a069);
  a043=casadi_fmax(a042,a043);
  a050=(a006<a050);
  a079=(a014<a060);
  a090=(!a079);
  a075=arg[6]? arg[6][12] : 0;
  a073=(a010*a075);
  a073=(a050?a073:0);
  a090=(a090?a073:0);
  a090=(a050?a090:0);
  a082=(!a050);
  a095=(a082?a042:0);
  a090=(a090+a095);
  a052=(a099*a052);
  a104=(a104+a052);
  a075=(a104*a075);
  a075=(a050?a075:0);
  a090=(a090-a075);
  a043=casadi_fmax(a043,a090);
  a064=(a006<a064);
  a090=(a014<a039);
  a052=(!a090);
  a095=arg[6]? arg[6][13] : 0;
  a089=(a010*a095);
  a089=(a064?a089:0);
  a052=(a052?a089:0);
  a052=(a064?a052:0);
  a077=(!a064);
  a085=(a077?a042:0);
  a052=(a052+a085);
  a047=(a099*a047);
  a109=(a109+a047);
  a095=(a109*a095);
  a095=(a064?a095:0);
  a052=(a052-a095);
  a043=casadi_fmax(a043,a052);
  a006=(a006<a054);
  a054=(a014<a059);
  a052=(!a054);
  a047=arg[6]? arg[6][14] : 0;
  a085=(a010*a047);
  a085=(a006?a085:0);
  a052=(a052?a085:0);
  a052=(a006?a052:0);
  a111=(!a006);
  a042=(a111?a042:0);
  a052=(a052+a042);
  a099=(a099*a048);
  a000=(a000+a099);
  a047=(a000*a047);
  a047=(a006?a047:0);
  a052=(a052-a047);
  a043=casadi_fmax(a043,a052);
  a043=casadi_fmin(a043,a014);
  a067=casadi_fmax(a067,a043);
  a068=(a068?a030:0);
  a041=(a041?a068:0);
  a097=(a097?a110:0);
  a041=(a041+a097);
  a041=(a041-a069);
  a041=casadi_fmin(a110,a041);
  a079=(a079?a073:0);
  a050=(a050?a079:0);
  a082=(a082?a110:0);
  a050=(a050+a082);
  a050=(a050-a075);
  a041=casadi_fmin(a041,a050);
  a090=(a090?a089:0);
  a064=(a064?a090:0);
  a077=(a077?a110:0);
  a064=(a064+a077);
  a064=(a064-a095);
  a041=casadi_fmin(a041,a064);
  a054=(a054?a085:0);
  a006=(a006?a054:0);
  a111=(a111?a110:0);
  a006=(a006+a111);
  a006=(a006-a047);
  a041=casadi_fmin(a041,a006);
  a041=casadi_fmax(a041,a014);
  a067=casadi_fmin(a067,a041);
  a046=(a067*a046);
  a070=(a070-a046);
  a070=casadi_fmax(a070,a014);
  a070=casadi_fmin(a070,a010);
  a046=casadi_fmax(a070,a014);
  a041=sqrt(a046);
  a006=arg[6]? arg[6][15] : 0;
  a047=(a041*a006);
  a111=arg[6]? arg[6][16] : 0;
  a047=(a047*a111);
  a110=arg[3]? arg[3][27] : 0;
  a054=arg[3]? arg[3][25] : 0;
  a085=arg[3]? arg[3][29] : 0;
  a085=(a054*a085);
  a064=arg[6]? arg[6][17] : 0;
  a085=(a085*a064);
  a110=(a110+a085);
  a085=(a054*a028);
  a041=(a085*a041);
  a041=(a041*a006);
  a041=(a041*a064);
  a041=(a110+a041);
  a095=arg[3]? arg[3][30] : 0;
  a095=(a095*a054);
  a095=(a095*a064);
  a054=arg[3]? arg[3][31] : 0;
  a054=casadi_sq(a054);
  a046=(a046*a038);
  a046=(a054+a046);
  a046=sqrt(a046);
  a046=(a095/a046);
  a041=(a041+a046);
  a047=(a047*a041);
  a047=casadi_fmax(a047,a014);
  a047=casadi_fmin(a047,a031);
  if (res[0]!=0) res[0][0]=a047;
  a060=(a067*a060);
  a104=(a104+a060);
  a104=casadi_fmax(a104,a014);
  a104=casadi_fmin(a104,a010);
  a060=casadi_fmax(a104,a014);
  a047=sqrt(a060);
  a041=(a047*a006);
  a041=(a041*a111);
  a047=(a085*a047);
  a047=(a047*a006);
  a047=(a047*a064);
  a047=(a110+a047);
  a060=(a060*a038);
  a060=(a054+a060);
  a060=sqrt(a060);
  a060=(a095/a060);
  a047=(a047+a060);
  a041=(a041*a047);
  a041=casadi_fmax(a041,a014);
  a041=casadi_fmin(a041,a031);
  if (res[0]!=0) res[0][1]=a041;
  a039=(a067*a039);
  a109=(a109+a039);
  a109=casadi_fmax(a109,a014);
  a109=casadi_fmin(a109,a010);
  a039=casadi_fmax(a109,a014);
  a041=sqrt(a039);
  a047=(a041*a006);
  a047=(a047*a111);
  a041=(a085*a041);
  a041=(a041*a006);
  a041=(a041*a064);
  a041=(a110+a041);
  a039=(a039*a038);
  a039=(a054+a039);
  a039=sqrt(a039);
  a039=(a095/a039);
  a041=(a041+a039);
  a047=(a047*a041);
  a047=casadi_fmax(a047,a014);
  a047=casadi_fmin(a047,a031);
  if (res[0]!=0) res[0][2]=a047;
  a067=(a067*a059);
  a000=(a000+a067);
  a000=casadi_fmax(a000,a014);
  a000=casadi_fmin(a000,a010);
  a010=casadi_fmax(a000,a014);
  a067=sqrt(a010);
  a059=(a067*a006);
  a059=(a059*a111);
  a085=(a085*a067);
  a085=(a085*a006);
  a085=(a085*a064);
  a110=(a110+a085);
  a010=(a010*a038);
  a054=(a054+a010);
  a054=sqrt(a054);
  a095=(a095/a054);
  a110=(a110+a095);
  a059=(a059*a110);
  a059=casadi_fmax(a059,a014);
  a059=casadi_fmin(a059,a031);
  if (res[0]!=0) res[0][3]=a059;
  a003=(a003/a025);
  a027=(a027*a003);
  a025=casadi_sq(a027);
  a023=(a023*a003);
  a003=casadi_sq(a023);
  a025=(a025+a003);
  a025=(a025<a032);
  a032=2.;
  a032=(a032/a018);
  a004=(a004-a027);
  a004=(a032*a004);
  a004=(a025?a004:0);
  a008=(a008-a004);
  a004=arg[4]? arg[4][3] : 0;
  a008=(a008*a004);
  a008=(a008*a029);
  a026=(a026+a008);
  if (res[1]!=0) res[1][0]=a026;
  a033=(a033-a023);
  a032=(a032*a033);
  a025=(a025?a032:0);
  a009=(a009-a025);
  a009=(a009*a004);
  a009=(a009*a029);
  a017=(a017+a009);
  if (res[1]!=0) res[1][1]=a017;
  a002=(a021<=a002);
  a017=(a016<=a014);
  a002=(a002&&a017);
  a007=(a007<=a021);
  a021=(a014<=a016);
  a007=(a007&&a021);
  a002=(a002||a007);
  a002=(!a002);
  a007=arg[4]? arg[4][6] : 0;
  a016=(a016*a007);
  a016=(a016*a029);
  a002=(a002?a016:0);
  a034=(a034+a002);
  if (res[1]!=0) res[1][2]=a034;
  if (res[1]!=0) res[1][3]=a005;
  if (res[1]!=0) res[1][4]=a020;
  if (res[1]!=0) res[1][5]=a035;
  if (res[1]!=0) res[1][6]=a019;
  if (res[1]!=0) res[1][7]=a013;
  if (res[1]!=0) res[1][8]=a011;
  a011=arg[3]? arg[3][22] : 0;
  a036=(a011*a036);
  a036=(a036*a070);
  a049=(a011*a049);
  a049=(a049*a104);
  a036=(a036+a049);
  a061=(a011*a061);
  a061=(a061*a109);
  a036=(a036+a061);
  a040=(a011*a040);
  a040=(a040*a000);
  a036=(a036+a040);
  a036=(a036*a038);
  a072=(a072-a036);
  a081=(a015*a081);
  a036=(-a081);
  a036=(a072<a036);
  a081=(a081<a072);
  a072=casadi_fmin(a074,a014);
  a072=(a081?a072:0);
  a081=(!a081);
  a081=(a081?a074:0);
  a072=(a072+a081);
  a081=casadi_fmax(a072,a014);
  a081=(a036?a081:0);
  a036=(!a036);
  a036=(a036?a072:0);
  a081=(a081+a036);
  a036=arg[6]? arg[6][18] : 0;
  a072=(a081*a036);
  a072=casadi_sq(a072);
  a072=(a031-a072);
  a072=casadi_fmax(a014,a072);
  a074=arg[4]? arg[4][24] : 0;
  a071=(a071*a074);
  a072=(a072*a071);
  a072=(a072*a081);
  a072=(a072*a029);
  a093=(a093+a072);
  a072=arg[4]? arg[4][38] : 0;
  a081=(-a072);
  a093=casadi_fmax(a093,a081);
  a093=casadi_fmin(a093,a072);
  if (res[1]!=0) res[1][9]=a093;
  a024=(a011*a024);
  a024=(a024*a070);
  a051=(a011*a051);
  a051=(a051*a104);
  a024=(a024+a051);
  a063=(a011*a063);
  a063=(a063*a109);
  a024=(a024+a063);
  a011=(a011*a044);
  a011=(a011*a000);
  a024=(a024+a011);
  a024=(a024*a038);
  a094=(a094+a024);
  a100=(a015*a100);
  a024=(-a100);
  a024=(a094<a024);
  a100=(a100<a094);
  a094=casadi_fmin(a084,a014);
  a094=(a100?a094:0);
  a100=(!a100);
  a100=(a100?a084:0);
  a094=(a094+a100);
  a100=casadi_fmax(a094,a014);
  a100=(a024?a100:0);
  a024=(!a024);
  a024=(a024?a094:0);
  a100=(a100+a024);
  a024=(a100*a036);
  a024=casadi_sq(a024);
  a024=(a031-a024);
  a024=casadi_fmax(a014,a024);
  a094=arg[4]? arg[4][29] : 0;
  a087=(a087*a094);
  a024=(a024*a087);
  a024=(a024*a100);
  a024=(a024*a029);
  a086=(a086+a024);
  a024=arg[4]? arg[4][39] : 0;
  a100=(-a024);
  a086=casadi_fmax(a086,a100);
  a086=casadi_fmin(a086,a024);
  if (res[1]!=0) res[1][10]=a086;
  a109=(a028*a109);
  a070=(a028*a070);
  a104=(a028*a104);
  a070=(a070+a104);
  a109=(a109-a070);
  a028=(a028*a000);
  a109=(a109+a028);
  a109=(a109*a038);
  a062=(a062-a109);
  a015=(a015*a053);
  a053=(-a015);
  a053=(a062<a053);
  a015=(a015<a062);
  a062=casadi_fmin(a080,a014);
  a062=(a015?a062:0);
  a015=(!a015);
  a015=(a015?a080:0);
  a062=(a062+a015);
  a015=casadi_fmax(a062,a014);
  a015=(a053?a015:0);
  a053=(!a053);
  a053=(a053?a062:0);
  a015=(a015+a053);
  a036=(a015*a036);
  a036=casadi_sq(a036);
  a031=(a031-a036);
  a014=casadi_fmax(a014,a031);
  a031=arg[4]? arg[4][34] : 0;
  a105=(a105*a031);
  a014=(a014*a105);
  a014=(a014*a015);
  a014=(a014*a029);
  a091=(a091+a014);
  a014=arg[4]? arg[4][40] : 0;
  a029=(-a014);
  a091=casadi_fmax(a091,a029);
  a091=casadi_fmin(a091,a014);
  if (res[1]!=0) res[1][11]=a091;
  if (res[1]!=0) res[1][12]=a092;
  if (res[1]!=0) res[1][13]=a098;
  if (res[1]!=0) res[1][14]=a076;
  if (res[1]!=0) res[1][15]=a078;
  if (res[1]!=0) res[1][16]=a083;
  if (res[1]!=0) res[1][17]=a088;
  if (res[1]!=0) res[1][18]=a037;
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
    case 6: return casadi_s1;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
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

/* quad_x450_camera_paper_px4_kernel_controller_reciprocals:(i0[35],i1[45])->(o0[19]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=arg[0]? arg[0][22] : 0;
  a01=(1./a00);
  if (res[0]!=0) res[0][0]=a01;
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
  if (res[0]!=0) res[0][1]=a06;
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
  if (res[0]!=0) res[0][2]=a15;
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
  if (res[0]!=0) res[0][3]=a22;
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
  if (res[0]!=0) res[0][4]=a04;
  a04=5.0000000000000000e-01;
  if (res[0]!=0) res[0][5]=a04;
  a04=arg[1]? arg[1][44] : 0;
  a04=(1./a04);
  if (res[0]!=0) res[0][6]=a04;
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
  if (res[0]!=0) res[0][7]=a06;
  a12=(1./a12);
  if (res[0]!=0) res[0][8]=a12;
  a18=(1./a18);
  if (res[0]!=0) res[0][9]=a18;
  a01=(1./a01);
  if (res[0]!=0) res[0][10]=a01;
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
  if (res[0]!=0) res[0][11]=a10;
  a09=(1./a09);
  if (res[0]!=0) res[0][12]=a09;
  a17=(1./a17);
  if (res[0]!=0) res[0][13]=a17;
  a05=(1./a05);
  if (res[0]!=0) res[0][14]=a05;
  a00=sqrt(a00);
  a00=(1./a00);
  if (res[0]!=0) res[0][15]=a00;
  a00=arg[0]? arg[0][32] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][16]=a00;
  a00=arg[0]? arg[0][28] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][17]=a00;
  a00=1.4323944878270581e-01;
  if (res[0]!=0) res[0][18]=a00;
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
    case 0: return casadi_s1;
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

/* quad_x450_camera_paper_px4_kernel_dynamics_fast:(i0[25],i1[4],i2[3],i3[35],i4[14])->(o0[25]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[0]? arg[0][13] : 0;
  a01=casadi_sq(a00);
  a02=arg[3]? arg[3][22] : 0;
  a03=arg[0]? arg[0][6] : 0;
  a04=(2.*a03);
  a05=arg[0]? arg[0][8] : 0;
  a06=(a04*a05);
  a07=arg[0]? arg[0][7] : 0;
  a08=(2.*a07);
  a09=arg[0]? arg[0][9] : 0;
  a08=(a08*a09);
  a06=(a06+a08);
  a06=(a02*a06);
  a08=(a01*a06);
  a10=arg[0]? arg[0][14] : 0;
  a11=casadi_sq(a10);
  a12=(a06*a11);
  a08=(a08+a12);
  a12=arg[0]? arg[0][15] : 0;
  a13=casadi_sq(a12);
  a14=(a06*a13);
  a08=(a08+a14);
  a14=arg[0]? arg[0][16] : 0;
  a15=casadi_sq(a14);
  a06=(a06*a15);
  a08=(a08+a06);
  a06=arg[4]? arg[4][9] : 0;
  a08=(a08*a06);
  if (res[0]!=0) res[0][3]=a08;
  a08=(2.*a05);
  a08=(a08*a09);
  a04=(a04*a07);
  a08=(a08-a04);
  a08=(a02*a08);
  a04=(a01*a08);
  a16=(a11*a08);
  a04=(a04+a16);
  a16=(a13*a08);
  a04=(a04+a16);
  a08=(a15*a08);
  a04=(a04+a08);
  a04=(a04*a06);
  if (res[0]!=0) res[0][4]=a04;
  a04=1.;
  a08=-2.;
  a16=casadi_sq(a07);
  a16=(a08*a16);
  a04=(a04+a16);
  a16=casadi_sq(a05);
  a08=(a08*a16);
  a04=(a04+a08);
  a04=(a02*a04);
  a08=(a01*a04);
  a16=(a11*a04);
  a08=(a08+a16);
  a16=(a13*a04);
  a08=(a08+a16);
  a04=(a15*a04);
  a08=(a08+a04);
  a04=arg[4]? arg[4][0] : 0;
  a08=(a08-a04);
  a08=(a08*a06);
  if (res[0]!=0) res[0][5]=a08;
  a08=5.0000000000000000e-01;
  a06=(a08*a05);
  a04=arg[0]? arg[0][11] : 0;
  a16=(a06*a04);
  a17=(a08*a09);
  a18=arg[0]? arg[0][12] : 0;
  a19=(a17*a18);
  a16=(a16+a19);
  a19=arg[0]? arg[0][10] : 0;
  a20=(a08*a19);
  a21=(a20*a07);
  a16=(a16+a21);
  a16=(-a16);
  if (res[0]!=0) res[0][6]=a16;
  a06=(a06*a18);
  a16=(a20*a03);
  a06=(a06+a16);
  a17=(a17*a04);
  a06=(a06-a17);
  if (res[0]!=0) res[0][7]=a06;
  a03=(a08*a03);
  a06=(a03*a04);
  a09=(a20*a09);
  a06=(a06+a09);
  a08=(a08*a07);
  a07=(a08*a18);
  a06=(a06-a07);
  if (res[0]!=0) res[0][8]=a06;
  a03=(a03*a18);
  a08=(a08*a04);
  a03=(a03+a08);
  a20=(a20*a05);
  a03=(a03-a20);
  if (res[0]!=0) res[0][9]=a03;
  a03=arg[4]? arg[4][1] : 0;
  a20=arg[3]? arg[3][23] : 0;
  a05=(a13*a20);
  a08=(a15*a20);
  a06=(a05+a08);
  a07=(a01*a20);
  a06=(a06-a07);
  a20=(a11*a20);
  a06=(a06-a20);
  a09=arg[3]? arg[3][1] : 0;
  a09=(a09*a19);
  a17=arg[3]? arg[3][4] : 0;
  a16=(a17*a04);
  a09=(a09+a16);
  a16=arg[3]? arg[3][5] : 0;
  a21=(a16*a18);
  a09=(a09+a21);
  a21=(a09*a04);
  a06=(a06+a21);
  a17=(a17*a19);
  a21=arg[3]? arg[3][2] : 0;
  a21=(a21*a04);
  a17=(a17+a21);
  a21=arg[3]? arg[3][6] : 0;
  a22=(a21*a18);
  a17=(a17+a22);
  a22=(a17*a19);
  a06=(a06-a22);
  a22=(a03*a06);
  a23=arg[4]? arg[4][2] : 0;
  a16=(a16*a19);
  a21=(a21*a04);
  a16=(a16+a21);
  a21=arg[3]? arg[3][3] : 0;
  a21=(a21*a18);
  a16=(a16+a21);
  a21=(a16*a19);
  a24=(a01*a02);
  a25=arg[3]? arg[3][7] : 0;
  a25=(a24*a25);
  a21=(a21-a25);
  a25=(a11*a02);
  a26=arg[3]? arg[3][8] : 0;
  a26=(a25*a26);
  a21=(a21-a26);
  a26=(a13*a02);
  a27=arg[3]? arg[3][9] : 0;
  a27=(a26*a27);
  a21=(a21-a27);
  a02=(a15*a02);
  a27=arg[3]? arg[3][10] : 0;
  a27=(a02*a27);
  a21=(a21-a27);
  a09=(a09*a18);
  a21=(a21-a09);
  a09=arg[3]? arg[3][24] : 0;
  a27=(a09*a19);
  a28=(a27*a12);
  a21=(a21-a28);
  a27=(a27*a14);
  a21=(a21-a27);
  a27=(a09*a00);
  a27=(a27*a19);
  a21=(a21+a27);
  a27=(a09*a10);
  a27=(a27*a19);
  a21=(a21+a27);
  a27=(a23*a21);
  a22=(a22+a27);
  a17=(a17*a18);
  a09=(a09*a04);
  a18=(a09*a12);
  a17=(a17+a18);
  a18=(a09*a14);
  a17=(a17+a18);
  a18=arg[3]? arg[3][11] : 0;
  a24=(a24*a18);
  a17=(a17+a24);
  a24=arg[3]? arg[3][12] : 0;
  a25=(a25*a24);
  a17=(a17+a25);
  a25=arg[3]? arg[3][13] : 0;
  a26=(a26*a25);
  a17=(a17+a26);
  a26=arg[3]? arg[3][14] : 0;
  a02=(a02*a26);
  a17=(a17+a02);
  a16=(a16*a04);
  a17=(a17-a16);
  a16=(a09*a00);
  a17=(a17-a16);
  a09=(a09*a10);
  a17=(a17-a09);
  a09=arg[4]? arg[4][3] : 0;
  a09=(a17*a09);
  a22=(a22+a09);
  a09=arg[4]? arg[4][10] : 0;
  a22=(a22*a09);
  if (res[0]!=0) res[0][10]=a22;
  a23=(a17*a23);
  a22=arg[4]? arg[4][5] : 0;
  a16=(a06*a22);
  a23=(a23+a16);
  a16=arg[4]? arg[4][6] : 0;
  a16=(a21*a16);
  a23=(a23+a16);
  a23=(a23*a09);
  if (res[0]!=0) res[0][11]=a23;
  a17=(a17*a03);
  a21=(a21*a22);
  a17=(a17+a21);
  a21=arg[4]? arg[4][7] : 0;
  a06=(a06*a21);
  a17=(a17+a06);
  a17=(a17*a09);
  if (res[0]!=0) res[0][12]=a17;
  a17=arg[0]? arg[0][17] : 0;
  a09=arg[3]? arg[3][28] : 0;
  a06=(a17*a09);
  a06=(a06-a07);
  a07=arg[3]? arg[3][29] : 0;
  a21=(a07*a00);
  a06=(a06-a21);
  a21=arg[3]? arg[3][30] : 0;
  a22=(a21*a00);
  a03=arg[4]? arg[4][8] : 0;
  a01=(a01+a03);
  a01=sqrt(a01);
  a22=(a22/a01);
  a06=(a06-a22);
  a22=arg[4]? arg[4][11] : 0;
  a06=(a06*a22);
  if (res[0]!=0) res[0][13]=a06;
  a06=arg[0]? arg[0][18] : 0;
  a01=(a06*a09);
  a01=(a01-a20);
  a20=(a07*a10);
  a01=(a01-a20);
  a20=(a21*a10);
  a11=(a03+a11);
  a11=sqrt(a11);
  a20=(a20/a11);
  a01=(a01-a20);
  a01=(a01*a22);
  if (res[0]!=0) res[0][14]=a01;
  a01=arg[0]? arg[0][19] : 0;
  a20=(a01*a09);
  a20=(a20-a05);
  a05=(a07*a12);
  a20=(a20-a05);
  a05=(a21*a12);
  a13=(a03+a13);
  a13=sqrt(a13);
  a05=(a05/a13);
  a20=(a20-a05);
  a20=(a20*a22);
  if (res[0]!=0) res[0][15]=a20;
  a20=arg[0]? arg[0][20] : 0;
  a09=(a20*a09);
  a09=(a09-a08);
  a07=(a07*a14);
  a09=(a09-a07);
  a21=(a21*a14);
  a03=(a03+a15);
  a03=sqrt(a03);
  a21=(a21/a03);
  a09=(a09-a21);
  a09=(a09*a22);
  if (res[0]!=0) res[0][16]=a09;
  a09=arg[0]? arg[0][21] : 0;
  a22=arg[3]? arg[3][25] : 0;
  a17=(a22*a17);
  a17=(a09-a17);
  a21=arg[3]? arg[3][27] : 0;
  a00=(a21*a00);
  a17=(a17-a00);
  a00=arg[4]? arg[4][12] : 0;
  a17=(a17*a00);
  if (res[0]!=0) res[0][17]=a17;
  a17=arg[0]? arg[0][22] : 0;
  a06=(a22*a06);
  a06=(a17-a06);
  a10=(a21*a10);
  a06=(a06-a10);
  a06=(a06*a00);
  if (res[0]!=0) res[0][18]=a06;
  a06=arg[0]? arg[0][23] : 0;
  a01=(a22*a01);
  a01=(a06-a01);
  a12=(a21*a12);
  a01=(a01-a12);
  a01=(a01*a00);
  if (res[0]!=0) res[0][19]=a01;
  a01=arg[0]? arg[0][24] : 0;
  a22=(a22*a20);
  a22=(a01-a22);
  a21=(a21*a14);
  a22=(a22-a21);
  a22=(a22*a00);
  if (res[0]!=0) res[0][20]=a22;
  a22=arg[3]? arg[3][32] : 0;
  a00=arg[1]? arg[1][0] : 0;
  a00=(a22*a00);
  a00=(a00-a09);
  a09=arg[4]? arg[4][13] : 0;
  a00=(a00*a09);
  if (res[0]!=0) res[0][21]=a00;
  a00=arg[1]? arg[1][1] : 0;
  a00=(a22*a00);
  a00=(a00-a17);
  a00=(a00*a09);
  if (res[0]!=0) res[0][22]=a00;
  a00=arg[1]? arg[1][2] : 0;
  a00=(a22*a00);
  a00=(a00-a06);
  a00=(a00*a09);
  if (res[0]!=0) res[0][23]=a00;
  a00=arg[1]? arg[1][3] : 0;
  a22=(a22*a00);
  a22=(a22-a01);
  a22=(a22*a09);
  if (res[0]!=0) res[0][24]=a22;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_dynamics_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_dynamics_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_dynamics_fast_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_px4_kernel_dynamics_fast_release(int mem) {
}

void quad_x450_camera_paper_px4_kernel_dynamics_fast_incref(void) {
}

void quad_x450_camera_paper_px4_kernel_dynamics_fast_decref(void) {
}

casadi_int quad_x450_camera_paper_px4_kernel_dynamics_fast_n_in(void) { return 5;}

casadi_int quad_x450_camera_paper_px4_kernel_dynamics_fast_n_out(void) { return 1;}

casadi_real quad_x450_camera_paper_px4_kernel_dynamics_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_dynamics_fast_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    case 3: return "i3";
    case 4: return "i4";
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_dynamics_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_dynamics_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s6;
    case 2: return casadi_s7;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_dynamics_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int quad_x450_camera_paper_px4_kernel_dynamics_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_dynamics_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* quad_x450_camera_paper_px4_kernel_controller_setup:(i0[35],i1[45],i2)->(o0[125]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  a01=arg[1]? arg[1][13] : 0;
  a01=casadi_sq(a01);
  if (res[0]!=0) res[0][5]=a01;
  a01=arg[0]? arg[0][11] : 0;
  a02=casadi_sq(a01);
  a02=(a06+a02);
  a07=arg[0]? arg[0][7] : 0;
  a08=casadi_sq(a07);
  a02=(a02+a08);
  a08=arg[0]? arg[0][23] : 0;
  a09=arg[0]? arg[0][22] : 0;
  a10=(a08/a09);
  a11=casadi_sq(a10);
  a02=(a02+a11);
  a02=sqrt(a02);
  a11=(1./a02);
  a12=arg[0]? arg[0][14] : 0;
  a13=(a01/a02);
  a14=(a12*a13);
  a14=(a11+a14);
  a15=arg[0]? arg[0][10] : 0;
  a16=(a07/a02);
  a17=(a15*a16);
  a14=(a14+a17);
  a17=(a10/a02);
  a18=(a10*a17);
  a14=(a14-a18);
  a19=(a14/a02);
  a19=(a06-a19);
  a20=arg[0]? arg[0][12] : 0;
  a21=(a20*a13);
  a21=(a11+a21);
  a22=arg[0]? arg[0][8] : 0;
  a23=(a22*a16);
  a21=(a21+a23);
  a21=(a21+a18);
  a23=(a21/a02);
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
  a18=(a33/a02);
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
  a11=(a11/a02);
  if (res[0]!=0) res[0][6]=a11;
  a41=arg[1]? arg[1][20] : 0;
  a41=(-a41);
  if (res[0]!=0) res[0][7]=a41;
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
  if (res[0]!=0) res[0][8]=a41;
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
  a43=(a43/a02);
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
  if (res[0]!=0) res[0][9]=a46;
  if (res[0]!=0) res[0][10]=a13;
  a13=arg[1]? arg[1][21] : 0;
  a13=(-a13);
  if (res[0]!=0) res[0][11]=a13;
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
  a43=(a43/a02);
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
  if (res[0]!=0) res[0][12]=a45;
  if (res[0]!=0) res[0][13]=a16;
  if (res[0]!=0) res[0][14]=a29;
  if (res[0]!=0) res[0][15]=a30;
  if (res[0]!=0) res[0][16]=a40;
  if (res[0]!=0) res[0][17]=a14;
  if (res[0]!=0) res[0][18]=a36;
  if (res[0]!=0) res[0][19]=a37;
  if (res[0]!=0) res[0][20]=a39;
  if (res[0]!=0) res[0][21]=a38;
  if (res[0]!=0) res[0][22]=a33;
  if (res[0]!=0) res[0][23]=a25;
  if (res[0]!=0) res[0][24]=a26;
  if (res[0]!=0) res[0][25]=a28;
  if (res[0]!=0) res[0][26]=a35;
  if (res[0]!=0) res[0][27]=a24;
  if (res[0]!=0) res[0][28]=a21;
  if (res[0]!=0) res[0][29]=a02;
  a26=9.9999999999999998e-13;
  a25=casadi_fmax(a11,a26);
  if (res[0]!=0) res[0][30]=a25;
  a37=casadi_fmax(a23,a26);
  if (res[0]!=0) res[0][31]=a37;
  a36=casadi_fmax(a18,a26);
  if (res[0]!=0) res[0][32]=a36;
  a30=casadi_fmax(a19,a26);
  if (res[0]!=0) res[0][33]=a30;
  a29=(a25/a41);
  if (res[0]!=0) res[0][34]=a29;
  a29=(a37/a41);
  if (res[0]!=0) res[0][35]=a29;
  a29=(a36/a41);
  if (res[0]!=0) res[0][36]=a29;
  a29=(a30/a41);
  if (res[0]!=0) res[0][37]=a29;
  a29=casadi_fabs(a11);
  a29=(a26<a29);
  if (res[0]!=0) res[0][38]=a29;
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
  if (res[0]!=0) res[0][39]=a43;
  if (res[0]!=0) res[0][40]=a23;
  a43=casadi_fabs(a23);
  a43=(a26<a43);
  if (res[0]!=0) res[0][41]=a43;
  a44=(a00<a23);
  a49=(!a44);
  a50=(a41/a23);
  a50=(a43?a50:0);
  a49=(a49?a50:0);
  a49=(a43?a49:0);
  a51=(!a43);
  a52=(a51?a42:0);
  a49=(a49+a52);
  if (res[0]!=0) res[0][42]=a49;
  if (res[0]!=0) res[0][43]=a18;
  a49=casadi_fabs(a18);
  a49=(a26<a49);
  if (res[0]!=0) res[0][44]=a49;
  a52=(a00<a18);
  a53=(!a52);
  a54=(a41/a18);
  a54=(a49?a54:0);
  a53=(a53?a54:0);
  a53=(a49?a53:0);
  a55=(!a49);
  a56=(a55?a42:0);
  a53=(a53+a56);
  if (res[0]!=0) res[0][45]=a53;
  if (res[0]!=0) res[0][46]=a19;
  a53=casadi_fabs(a19);
  a53=(a26<a53);
  if (res[0]!=0) res[0][47]=a53;
  a56=(a00<a19);
  a57=(!a56);
  a58=(a41/a19);
  a58=(a53?a58:0);
  a57=(a57?a58:0);
  a57=(a53?a57:0);
  a59=(!a53);
  a60=(a59?a42:0);
  a57=(a57+a60);
  if (res[0]!=0) res[0][48]=a57;
  a16=(a16?a47:0);
  a29=(a29?a16:0);
  a16=1.0000000000000000e+30;
  a13=(a13?a16:0);
  a29=(a29+a13);
  if (res[0]!=0) res[0][49]=a29;
  a44=(a44?a50:0);
  a43=(a43?a44:0);
  a51=(a51?a16:0);
  a43=(a43+a51);
  if (res[0]!=0) res[0][50]=a43;
  a52=(a52?a54:0);
  a49=(a49?a52:0);
  a55=(a55?a16:0);
  a49=(a49+a55);
  if (res[0]!=0) res[0][51]=a49;
  a56=(a56?a58:0);
  a53=(a53?a56:0);
  a59=(a59?a16:0);
  a53=(a53+a59);
  if (res[0]!=0) res[0][52]=a53;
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
  if (res[0]!=0) res[0][53]=a59;
  a59=arg[1]? arg[1][22] : 0;
  a59=(-a59);
  if (res[0]!=0) res[0][54]=a59;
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
  if (res[0]!=0) res[0][55]=a04;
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
  a17=(a17/a02);
  a21=casadi_fabs(a17);
  a35=casadi_fabs(a27);
  a28=casadi_fmax(a21,a35);
  a33=casadi_fabs(a10);
  a28=casadi_fmax(a28,a33);
  a39=casadi_fabs(a31);
  a28=casadi_fmax(a28,a39);
  a28=(a41/a28);
  if (res[0]!=0) res[0][56]=a28;
  a14=(-a28);
  if (res[0]!=0) res[0][57]=a14;
  if (res[0]!=0) res[0][58]=a17;
  a21=(a26<a21);
  if (res[0]!=0) res[0][59]=a21;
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
  if (res[0]!=0) res[0][60]=a04;
  if (res[0]!=0) res[0][61]=a27;
  a35=(a26<a35);
  if (res[0]!=0) res[0][62]=a35;
  a04=(a00<a27);
  a59=(!a04);
  a58=(a41/a27);
  a58=(a35?a58:0);
  a59=(a59?a58:0);
  a59=(a35?a59:0);
  a53=(!a35);
  a49=(a53?a42:0);
  a59=(a59+a49);
  if (res[0]!=0) res[0][63]=a59;
  if (res[0]!=0) res[0][64]=a10;
  a33=(a26<a33);
  if (res[0]!=0) res[0][65]=a33;
  a59=(a00<a10);
  a49=(!a59);
  a55=(a41/a10);
  a55=(a33?a55:0);
  a49=(a49?a55:0);
  a49=(a33?a49:0);
  a52=(!a33);
  a54=(a52?a42:0);
  a49=(a49+a54);
  if (res[0]!=0) res[0][66]=a49;
  if (res[0]!=0) res[0][67]=a31;
  a26=(a26<a39);
  if (res[0]!=0) res[0][68]=a26;
  a00=(a00<a31);
  a39=(!a00);
  a41=(a41/a31);
  a41=(a26?a41:0);
  a39=(a39?a41:0);
  a39=(a26?a39:0);
  a49=(!a26);
  a42=(a49?a42:0);
  a39=(a39+a42);
  if (res[0]!=0) res[0][69]=a39;
  a14=(a14?a56:0);
  a21=(a21?a14:0);
  a06=(a06?a16:0);
  a21=(a21+a06);
  if (res[0]!=0) res[0][70]=a21;
  a04=(a04?a58:0);
  a35=(a35?a04:0);
  a53=(a53?a16:0);
  a35=(a35+a53);
  if (res[0]!=0) res[0][71]=a35;
  a59=(a59?a55:0);
  a33=(a33?a59:0);
  a52=(a52?a16:0);
  a33=(a33+a52);
  if (res[0]!=0) res[0][72]=a33;
  a00=(a00?a41:0);
  a26=(a26?a00:0);
  a49=(a49?a16:0);
  a26=(a26+a49);
  if (res[0]!=0) res[0][73]=a26;
  a26=sqrt(a09);
  if (res[0]!=0) res[0][74]=a26;
  a49=arg[0]? arg[0][25] : 0;
  a08=(a49*a08);
  if (res[0]!=0) res[0][75]=a08;
  a08=arg[0]? arg[0][27] : 0;
  a16=arg[0]? arg[0][29] : 0;
  a16=(a49*a16);
  a00=arg[0]? arg[0][28] : 0;
  a16=(a16/a00);
  a08=(a08+a16);
  if (res[0]!=0) res[0][76]=a08;
  a08=arg[0]? arg[0][31] : 0;
  a08=casadi_sq(a08);
  if (res[0]!=0) res[0][77]=a08;
  a08=arg[0]? arg[0][30] : 0;
  a08=(a08*a49);
  a08=(a08/a00);
  if (res[0]!=0) res[0][78]=a08;
  a08=9.8066499999999994e+00;
  a49=arg[1]? arg[1][43] : 0;
  a08=(a08/a49);
  if (res[0]!=0) res[0][79]=a08;
  a08=arg[1]? arg[1][2] : 0;
  a48=(a48/a08);
  if (res[0]!=0) res[0][80]=a48;
  a01=(a09*a01);
  if (res[0]!=0) res[0][81]=a01;
  a20=(a09*a20);
  if (res[0]!=0) res[0][82]=a20;
  a32=(a09*a32);
  if (res[0]!=0) res[0][83]=a32;
  a12=(a09*a12);
  if (res[0]!=0) res[0][84]=a12;
  a46=(a05*a46);
  a12=(-a46);
  if (res[0]!=0) res[0][85]=a12;
  if (res[0]!=0) res[0][86]=a46;
  a46=arg[1]? arg[1][27] : 0;
  a12=arg[1]? arg[1][24] : 0;
  a46=(a46*a12);
  if (res[0]!=0) res[0][87]=a46;
  a46=arg[1]? arg[1][38] : 0;
  a46=(-a46);
  if (res[0]!=0) res[0][88]=a46;
  a07=(a09*a07);
  if (res[0]!=0) res[0][89]=a07;
  a22=(a09*a22);
  if (res[0]!=0) res[0][90]=a22;
  a34=(a09*a34);
  if (res[0]!=0) res[0][91]=a34;
  a15=(a09*a15);
  if (res[0]!=0) res[0][92]=a15;
  a45=(a05*a45);
  a15=(-a45);
  if (res[0]!=0) res[0][93]=a15;
  if (res[0]!=0) res[0][94]=a45;
  a45=arg[1]? arg[1][32] : 0;
  a15=arg[1]? arg[1][29] : 0;
  a45=(a45*a15);
  if (res[0]!=0) res[0][95]=a45;
  a45=arg[1]? arg[1][39] : 0;
  a45=(-a45);
  if (res[0]!=0) res[0][96]=a45;
  a05=(a05*a28);
  a28=(-a05);
  if (res[0]!=0) res[0][97]=a28;
  if (res[0]!=0) res[0][98]=a05;
  a05=arg[1]? arg[1][37] : 0;
  a28=arg[1]? arg[1][34] : 0;
  a05=(a05*a28);
  if (res[0]!=0) res[0][99]=a05;
  a05=arg[1]? arg[1][40] : 0;
  a05=(-a05);
  if (res[0]!=0) res[0][100]=a05;
  a03=(1./a03);
  if (res[0]!=0) res[0][101]=a03;
  a03=1.0197162129779283e-01;
  if (res[0]!=0) res[0][102]=a03;
  a03=5.0000000000000000e-01;
  if (res[0]!=0) res[0][103]=a03;
  a40=(1./a40);
  if (res[0]!=0) res[0][104]=a40;
  a38=(1./a38);
  if (res[0]!=0) res[0][105]=a38;
  a24=(1./a24);
  if (res[0]!=0) res[0][106]=a24;
  a02=(1./a02);
  if (res[0]!=0) res[0][107]=a02;
  a25=(1./a25);
  if (res[0]!=0) res[0][108]=a25;
  a37=(1./a37);
  if (res[0]!=0) res[0][109]=a37;
  a36=(1./a36);
  if (res[0]!=0) res[0][110]=a36;
  a30=(1./a30);
  if (res[0]!=0) res[0][111]=a30;
  a11=(1./a11);
  if (res[0]!=0) res[0][112]=a11;
  a23=(1./a23);
  if (res[0]!=0) res[0][113]=a23;
  a18=(1./a18);
  if (res[0]!=0) res[0][114]=a18;
  a19=(1./a19);
  if (res[0]!=0) res[0][115]=a19;
  a17=(1./a17);
  if (res[0]!=0) res[0][116]=a17;
  a27=(1./a27);
  if (res[0]!=0) res[0][117]=a27;
  a10=(1./a10);
  if (res[0]!=0) res[0][118]=a10;
  a31=(1./a31);
  if (res[0]!=0) res[0][119]=a31;
  a26=(1./a26);
  if (res[0]!=0) res[0][120]=a26;
  a26=arg[0]? arg[0][32] : 0;
  a26=(1./a26);
  if (res[0]!=0) res[0][121]=a26;
  a00=(1./a00);
  if (res[0]!=0) res[0][122]=a00;
  a09=(1./a09);
  if (res[0]!=0) res[0][123]=a09;
  a09=1.4323944878270581e-01;
  if (res[0]!=0) res[0][124]=a09;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f5(arg, res, iw, w, mem);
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

/* quad_x450_camera_paper_px4_kernel_controller_fast:(i0[25],i1[19],i2[14],i3[35],i4[45],i5,i6[125])->(o0[4],o1[19]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61;
  a00=4.;
  a01=arg[6]? arg[6][2] : 0;
  a02=9.8066499999999994e+00;
  a03=arg[2]? arg[2][6] : 0;
  a04=arg[2]? arg[2][0] : 0;
  a05=arg[0]? arg[0][0] : 0;
  a04=(a04-a05);
  a05=arg[4]? arg[4][0] : 0;
  a04=(a04*a05);
  a06=arg[2]? arg[2][3] : 0;
  a07=(a04+a06);
  a08=casadi_sq(a07);
  a09=arg[2]? arg[2][1] : 0;
  a10=arg[0]? arg[0][1] : 0;
  a09=(a09-a10);
  a09=(a09*a05);
  a05=arg[2]? arg[2][4] : 0;
  a10=(a09+a05);
  a11=casadi_sq(a10);
  a08=(a08+a11);
  a08=sqrt(a08);
  a11=arg[4]? arg[4][8] : 0;
  a08=(a08<=a11);
  a07=(a08?a07:0);
  a12=(!a08);
  a13=casadi_sq(a04);
  a14=casadi_sq(a09);
  a13=(a13+a14);
  a14=1.0000000000000001e-09;
  a15=(a13+a14);
  a15=sqrt(a15);
  a16=(a11<=a15);
  a17=(a04/a15);
  a17=(a17*a11);
  a18=(a16?a17:0);
  a19=(!a16);
  a20=(a06-a04);
  a20=casadi_sq(a20);
  a21=(a05-a09);
  a21=casadi_sq(a21);
  a20=(a20+a21);
  a20=sqrt(a20);
  a21=1.0000000000000000e-03;
  a20=(a20<a21);
  a17=(a20?a17:0);
  a22=(!a20);
  a21=(a15<a21);
  a23=casadi_sq(a06);
  a24=casadi_sq(a05);
  a23=(a23+a24);
  a23=(a23+a14);
  a23=sqrt(a23);
  a06=(a06/a23);
  a14=(a06*a11);
  a14=(a21?a14:0);
  a24=(!a21);
  a25=(a06*a04);
  a05=(a05/a23);
  a23=(a05*a09);
  a25=(a25+a23);
  a23=casadi_sq(a25);
  a26=arg[6]? arg[6][0] : 0;
  a13=(a13-a26);
  a23=(a23-a13);
  a13=0.;
  a23=casadi_fmax(a23,a13);
  a23=sqrt(a23);
  a23=(a23-a25);
  a06=(a23*a06);
  a04=(a04+a06);
  a04=(a24?a04:0);
  a14=(a14+a04);
  a14=(a22?a14:0);
  a17=(a17+a14);
  a17=(a19?a17:0);
  a18=(a18+a17);
  a18=(a12?a18:0);
  a07=(a07+a18);
  a18=arg[0]? arg[0][3] : 0;
  a07=(a07-a18);
  a17=arg[4]? arg[4][2] : 0;
  a14=(a07*a17);
  a03=(a03+a14);
  a14=arg[1]? arg[1][0] : 0;
  a03=(a03+a14);
  a04=arg[1]? arg[1][3] : 0;
  a06=arg[6]? arg[6][1] : 0;
  a25=arg[1]? arg[1][6] : 0;
  a25=(a18-a25);
  a26=arg[6]? arg[6][101] : 0;
  a25=(a25*a26);
  a25=(a25-a04);
  a25=(a06*a25);
  a04=(a04+a25);
  a25=arg[4]? arg[4][4] : 0;
  a27=(a04*a25);
  a03=(a03-a27);
  a27=casadi_sq(a03);
  a28=arg[2]? arg[2][7] : 0;
  a08=(a08?a10:0);
  a15=(a09/a15);
  a15=(a15*a11);
  a16=(a16?a15:0);
  a20=(a20?a15:0);
  a11=(a05*a11);
  a21=(a21?a11:0);
  a23=(a23*a05);
  a09=(a09+a23);
  a24=(a24?a09:0);
  a21=(a21+a24);
  a22=(a22?a21:0);
  a20=(a20+a22);
  a19=(a19?a20:0);
  a16=(a16+a19);
  a12=(a12?a16:0);
  a08=(a08+a12);
  a12=arg[0]? arg[0][4] : 0;
  a08=(a08-a12);
  a17=(a08*a17);
  a28=(a28+a17);
  a17=arg[1]? arg[1][1] : 0;
  a28=(a28+a17);
  a16=arg[1]? arg[1][4] : 0;
  a19=arg[1]? arg[1][7] : 0;
  a19=(a12-a19);
  a19=(a19*a26);
  a19=(a19-a16);
  a19=(a06*a19);
  a16=(a16+a19);
  a25=(a16*a25);
  a28=(a28-a25);
  a25=casadi_sq(a28);
  a27=(a27+a25);
  a25=9.6170384222499990e+01;
  a25=(a27+a25);
  a25=sqrt(a25);
  a19=(a02/a25);
  a20=(a01<=a19);
  a22=(a03/a25);
  a21=(a20?a22:0);
  a24=(!a20);
  a09=arg[6]? arg[6][3] : 0;
  a23=(a09*a22);
  a22=casadi_sq(a22);
  a25=(a28/a25);
  a05=casadi_sq(a25);
  a22=(a22+a05);
  a05=9.9999999999999998e-13;
  a22=(a22+a05);
  a22=sqrt(a22);
  a23=(a23/a22);
  a23=(a24?a23:0);
  a21=(a21+a23);
  a23=arg[4]? arg[4][43] : 0;
  a05=arg[2]? arg[2][8] : 0;
  a11=arg[2]? arg[2][5] : 0;
  a15=arg[2]? arg[2][2] : 0;
  a10=arg[0]? arg[0][2] : 0;
  a15=(a15-a10);
  a10=arg[4]? arg[4][1] : 0;
  a15=(a15*a10);
  a11=(a11+a15);
  a15=arg[6]? arg[6][4] : 0;
  a11=casadi_fmax(a11,a15);
  a15=arg[4]? arg[4][9] : 0;
  a11=casadi_fmin(a11,a15);
  a15=arg[0]? arg[0][5] : 0;
  a11=(a11-a15);
  a10=arg[4]? arg[4][5] : 0;
  a10=(a11*a10);
  a05=(a05+a10);
  a10=arg[1]? arg[1][2] : 0;
  a29=-9.8066499999999994e+00;
  a10=casadi_fmax(a10,a29);
  a10=casadi_fmin(a10,a02);
  a05=(a05+a10);
  a02=arg[1]? arg[1][5] : 0;
  a29=arg[1]? arg[1][8] : 0;
  a29=(a15-a29);
  a29=(a29*a26);
  a29=(a29-a02);
  a06=(a06*a29);
  a02=(a02+a06);
  a06=arg[4]? arg[4][7] : 0;
  a06=(a02*a06);
  a05=(a05-a06);
  a05=(a05*a23);
  a06=arg[6]? arg[6][102] : 0;
  a05=(a05*a06);
  a23=(a23+a05);
  a19=(a20?a19:0);
  a01=(a24?a01:0);
  a19=(a19+a01);
  a23=(a23/a19);
  a01=arg[4]? arg[4][12] : 0;
  a23=casadi_fmax(a23,a01);
  a21=(a21*a23);
  a05=arg[6]? arg[6][5] : 0;
  a19=(a19*a23);
  a06=casadi_sq(a21);
  a20=(a20?a25:0);
  a09=(a09*a25);
  a09=(a09/a22);
  a24=(a24?a09:0);
  a20=(a20+a24);
  a20=(a20*a23);
  a23=casadi_sq(a20);
  a06=(a06+a23);
  a23=1.0000000000000001e-18;
  a06=(a06+a23);
  a06=sqrt(a06);
  a23=arg[4]? arg[4][14] : 0;
  a23=casadi_fmin(a06,a23);
  a23=casadi_sq(a23);
  a23=(a05-a23);
  a23=casadi_fmax(a23,a13);
  a23=sqrt(a23);
  a23=casadi_fmin(a19,a23);
  a24=casadi_sq(a23);
  a05=(a05-a24);
  a05=casadi_fmax(a05,a13);
  a05=sqrt(a05);
  a09=(a05<a06);
  a05=(a05/a06);
  a05=(a09?a05:0);
  a09=(!a09);
  a06=1.;
  a09=(a09?a06:0);
  a05=(a05+a09);
  a21=(a21*a05);
  a09=casadi_sq(a21);
  a20=(a20*a05);
  a05=casadi_sq(a20);
  a09=(a09+a05);
  a09=(a09+a24);
  a09=sqrt(a09);
  a00=(a00*a09);
  a24=arg[4]? arg[4][44] : 0;
  a00=(a00*a24);
  a05=arg[6]? arg[6][6] : 0;
  a22=(a00*a05);
  a25=arg[6]? arg[6][10] : 0;
  a29=arg[4]? arg[4][27] : 0;
  a30=arg[4]? arg[4][23] : 0;
  a31=arg[0]? arg[0][6] : 0;
  a32=casadi_sq(a31);
  a33=arg[0]? arg[0][7] : 0;
  a34=casadi_sq(a33);
  a32=(a32+a34);
  a34=arg[0]? arg[0][8] : 0;
  a35=casadi_sq(a34);
  a32=(a32+a35);
  a35=arg[0]? arg[0][9] : 0;
  a36=casadi_sq(a35);
  a32=(a32+a36);
  a32=sqrt(a32);
  a31=(a31/a32);
  a35=(a35/a32);
  a33=(a33/a32);
  a36=(a35*a33);
  a34=(a34/a32);
  a32=(a31*a34);
  a37=(a36+a32);
  a38=(a33*a35);
  a39=(a38+a32);
  a37=(a37+a39);
  a39=(a21/a09);
  a40=(a37*a39);
  a41=(a35*a34);
  a42=(a31*a33);
  a43=(a41-a42);
  a44=(a34*a35);
  a45=(a44-a42);
  a43=(a43+a45);
  a45=(a20/a09);
  a46=(a43*a45);
  a40=(a40+a46);
  a46=casadi_sq(a35);
  a47=casadi_sq(a31);
  a46=(a46+a47);
  a47=casadi_sq(a34);
  a48=casadi_sq(a33);
  a47=(a47+a48);
  a46=(a46-a47);
  a23=(a23/a09);
  a09=(a46*a23);
  a40=(a40+a09);
  a40=(a06+a40);
  a09=casadi_sq(a40);
  a47=(a43*a23);
  a48=(a46*a45);
  a47=(a47-a48);
  a48=casadi_sq(a47);
  a09=(a09+a48);
  a48=(a46*a39);
  a49=(a37*a23);
  a48=(a48-a49);
  a49=casadi_sq(a48);
  a09=(a09+a49);
  a37=(a37*a45);
  a43=(a43*a39);
  a37=(a37-a43);
  a43=casadi_sq(a37);
  a09=(a09+a43);
  a09=sqrt(a09);
  a40=(a40/a09);
  a43=(a40*a31);
  a47=(a47/a09);
  a49=(a47*a33);
  a48=(a48/a09);
  a50=(a48*a34);
  a49=(a49+a50);
  a37=(a37/a09);
  a09=(a37*a35);
  a49=(a49+a09);
  a43=(a43-a49);
  a49=arg[4]? arg[4][19] : 0;
  a09=(a40*a33);
  a50=(a31*a47);
  a09=(a09+a50);
  a50=(a48*a35);
  a51=(a37*a34);
  a50=(a50-a51);
  a09=(a09+a50);
  a50=(a40*a35);
  a51=(a31*a37);
  a50=(a50+a51);
  a51=(a47*a34);
  a52=(a48*a33);
  a51=(a51-a52);
  a50=(a50+a51);
  a51=(a09*a50);
  a40=(a40*a34);
  a48=(a31*a48);
  a40=(a40+a48);
  a37=(a37*a33);
  a47=(a47*a35);
  a37=(a37-a47);
  a40=(a40+a37);
  a37=(a43*a40);
  a51=(a51-a37);
  a47=(a50*a09);
  a47=(a47-a37);
  a51=(a51+a47);
  a47=arg[2]? arg[2][12] : 0;
  a37=cos(a47);
  a48=(a37*a23);
  a52=casadi_sq(a48);
  a47=sin(a47);
  a53=(a47*a23);
  a54=casadi_sq(a53);
  a52=(a52+a54);
  a47=(a47*a45);
  a37=(a37*a39);
  a47=(a47+a37);
  a37=casadi_sq(a47);
  a52=(a52+a37);
  a52=sqrt(a52);
  a48=(a48/a52);
  a37=(a51*a48);
  a54=casadi_sq(a09);
  a55=casadi_sq(a43);
  a54=(a54+a55);
  a55=casadi_sq(a50);
  a56=casadi_sq(a40);
  a55=(a55+a56);
  a54=(a54-a55);
  a47=(a47/a52);
  a55=(a54*a47);
  a37=(a37+a55);
  a37=(a37*a45);
  a45=(a09*a40);
  a55=(a43*a50);
  a45=(a45+a55);
  a56=(a40*a09);
  a56=(a56+a55);
  a45=(a45+a56);
  a56=(a45*a47);
  a53=(a53/a52);
  a52=(a51*a53);
  a56=(a56+a52);
  a56=(a56*a39);
  a37=(a37-a56);
  a56=(a54*a53);
  a39=(a45*a48);
  a56=(a56-a39);
  a56=(a56*a23);
  a37=(a37+a56);
  a54=(a54*a48);
  a45=(a45*a53);
  a54=(a54+a45);
  a51=(a51*a47);
  a54=(a54-a51);
  a37=atan2(a37,a54);
  a49=(a49*a37);
  a37=arg[6]? arg[6][103] : 0;
  a49=(a49*a37);
  a37=cos(a49);
  a54=(a43*a37);
  a49=sin(a49);
  a51=(a50*a49);
  a54=(a54-a51);
  a51=(a31*a54);
  a47=(a37*a09);
  a45=(a40*a49);
  a47=(a47+a45);
  a45=(a33*a47);
  a40=(a37*a40);
  a09=(a09*a49);
  a40=(a40-a09);
  a09=(a34*a40);
  a45=(a45+a09);
  a43=(a43*a49);
  a37=(a37*a50);
  a43=(a43+a37);
  a37=(a35*a43);
  a45=(a45+a37);
  a51=(a51+a45);
  a51=(a51<a13);
  a45=-1.;
  a45=(a51?a45:0);
  a51=(!a51);
  a51=(a51?a06:0);
  a45=(a45+a51);
  a45=(2.*a45);
  a51=(a31*a47);
  a37=(a54*a33);
  a51=(a51-a37);
  a37=(a35*a40);
  a50=(a34*a43);
  a37=(a37-a50);
  a51=(a51+a37);
  a51=(a45*a51);
  a37=arg[4]? arg[4][16] : 0;
  a51=(a51*a37);
  a36=(a36-a32);
  a38=(a38-a32);
  a36=(a36+a38);
  a38=arg[2]? arg[2][13] : 0;
  a36=(a36*a38);
  a51=(a51+a36);
  a36=arg[6]? arg[6][7] : 0;
  a51=casadi_fmax(a51,a36);
  a36=arg[4]? arg[4][20] : 0;
  a51=casadi_fmin(a51,a36);
  a36=arg[0]? arg[0][10] : 0;
  a32=(a51-a36);
  a30=(a30*a32);
  a37=arg[4]? arg[4][25] : 0;
  a50=arg[1]? arg[1][12] : 0;
  a49=arg[6]? arg[6][8] : 0;
  a09=arg[1]? arg[1][15] : 0;
  a09=(a36-a09);
  a09=(a09*a26);
  a09=(a09-a50);
  a09=(a49*a09);
  a50=(a50+a09);
  a37=(a37*a50);
  a30=(a30-a37);
  a29=(a29*a30);
  a30=arg[1]? arg[1][9] : 0;
  a29=(a29+a30);
  a37=arg[4]? arg[4][26] : 0;
  a37=(a37*a51);
  a29=(a29+a37);
  a37=arg[6]? arg[6][9] : 0;
  a29=(a29*a37);
  a25=(a25*a29);
  a37=arg[6]? arg[6][13] : 0;
  a51=arg[4]? arg[4][32] : 0;
  a09=arg[4]? arg[4][28] : 0;
  a53=(a31*a40);
  a48=(a54*a34);
  a53=(a53-a48);
  a48=(a33*a43);
  a56=(a35*a47);
  a48=(a48-a56);
  a53=(a53+a48);
  a53=(a45*a53);
  a48=arg[4]? arg[4][17] : 0;
  a53=(a53*a48);
  a41=(a41+a42);
  a42=(a42+a44);
  a41=(a41+a42);
  a41=(a41*a38);
  a53=(a53+a41);
  a41=arg[6]? arg[6][11] : 0;
  a53=casadi_fmax(a53,a41);
  a41=arg[4]? arg[4][21] : 0;
  a53=casadi_fmin(a53,a41);
  a41=arg[0]? arg[0][11] : 0;
  a42=(a53-a41);
  a09=(a09*a42);
  a44=arg[4]? arg[4][30] : 0;
  a48=arg[1]? arg[1][13] : 0;
  a56=arg[1]? arg[1][16] : 0;
  a56=(a41-a56);
  a56=(a56*a26);
  a56=(a56-a48);
  a56=(a49*a56);
  a48=(a48+a56);
  a44=(a44*a48);
  a09=(a09-a44);
  a51=(a51*a09);
  a09=arg[1]? arg[1][10] : 0;
  a51=(a51+a09);
  a44=arg[4]? arg[4][31] : 0;
  a44=(a44*a53);
  a51=(a51+a44);
  a44=arg[6]? arg[6][12] : 0;
  a51=(a51*a44);
  a37=(a37*a51);
  a25=(a25-a37);
  a37=arg[6]? arg[6][17] : 0;
  a44=arg[6]? arg[6][14] : 0;
  a44=(a44*a29);
  a53=arg[6]? arg[6][15] : 0;
  a53=(a53*a51);
  a44=(a44+a53);
  a53=arg[6]? arg[6][104] : 0;
  a44=(a44*a53);
  a37=(a37*a44);
  a25=(a25-a37);
  a37=arg[6]? arg[6][22] : 0;
  a53=arg[6]? arg[6][18] : 0;
  a53=(a53*a29);
  a56=arg[6]? arg[6][19] : 0;
  a56=(a56*a51);
  a53=(a53+a56);
  a56=arg[6]? arg[6][20] : 0;
  a56=(a56*a44);
  a53=(a53-a56);
  a56=arg[6]? arg[6][105] : 0;
  a53=(a53*a56);
  a37=(a37*a53);
  a25=(a25-a37);
  a37=arg[6]? arg[6][28] : 0;
  a56=arg[6]? arg[6][23] : 0;
  a56=(a56*a29);
  a23=arg[6]? arg[6][24] : 0;
  a23=(a23*a51);
  a56=(a56+a23);
  a23=arg[6]? arg[6][25] : 0;
  a23=(a23*a44);
  a56=(a56-a23);
  a23=arg[6]? arg[6][26] : 0;
  a23=(a23*a53);
  a56=(a56-a23);
  a23=arg[6]? arg[6][106] : 0;
  a56=(a56*a23);
  a37=(a37*a56);
  a25=(a25-a37);
  a37=arg[6]? arg[6][107] : 0;
  a25=(a25*a37);
  a37=arg[6]? arg[6][108] : 0;
  a37=(a25*a37);
  a23=arg[6]? arg[6][109] : 0;
  a23=(a56*a23);
  a39=casadi_fmin(a37,a23);
  a52=arg[6]? arg[6][110] : 0;
  a52=(a53*a52);
  a39=casadi_fmin(a39,a52);
  a55=arg[6]? arg[6][111] : 0;
  a55=(a44*a55);
  a39=casadi_fmin(a39,a55);
  a37=(a37-a39);
  a57=arg[6]? arg[6][34] : 0;
  a37=(a37*a57);
  a37=casadi_fmax(a06,a37);
  a23=(a23-a39);
  a57=arg[6]? arg[6][35] : 0;
  a23=(a23*a57);
  a37=casadi_fmax(a37,a23);
  a52=(a52-a39);
  a23=arg[6]? arg[6][36] : 0;
  a52=(a52*a23);
  a37=casadi_fmax(a37,a52);
  a55=(a55-a39);
  a39=arg[6]? arg[6][37] : 0;
  a55=(a55*a39);
  a37=casadi_fmax(a37,a55);
  a37=(1./a37);
  a37=casadi_fabs(a37);
  a25=(a37*a25);
  a22=(a22+a25);
  a25=-1.0000000000000000e+30;
  a55=arg[6]? arg[6][39] : 0;
  a39=arg[6]? arg[6][38] : 0;
  a52=arg[6]? arg[6][112] : 0;
  a52=(a22*a52);
  a39=(a39?a52:0);
  a55=(a55-a39);
  a55=casadi_fmax(a25,a55);
  a52=arg[6]? arg[6][42] : 0;
  a23=arg[6]? arg[6][41] : 0;
  a57=arg[6]? arg[6][40] : 0;
  a58=(a00*a57);
  a56=(a37*a56);
  a58=(a58+a56);
  a56=arg[6]? arg[6][113] : 0;
  a56=(a58*a56);
  a23=(a23?a56:0);
  a52=(a52-a23);
  a55=casadi_fmax(a55,a52);
  a52=arg[6]? arg[6][45] : 0;
  a56=arg[6]? arg[6][44] : 0;
  a59=arg[6]? arg[6][43] : 0;
  a60=(a00*a59);
  a53=(a37*a53);
  a60=(a60+a53);
  a53=arg[6]? arg[6][114] : 0;
  a53=(a60*a53);
  a56=(a56?a53:0);
  a52=(a52-a56);
  a55=casadi_fmax(a55,a52);
  a52=arg[6]? arg[6][48] : 0;
  a53=arg[6]? arg[6][47] : 0;
  a61=arg[6]? arg[6][46] : 0;
  a00=(a00*a61);
  a37=(a37*a44);
  a00=(a00+a37);
  a37=arg[6]? arg[6][115] : 0;
  a37=(a00*a37);
  a53=(a53?a37:0);
  a52=(a52-a53);
  a55=casadi_fmax(a55,a52);
  a55=casadi_fmax(a13,a55);
  a52=1.0000000000000000e+30;
  a37=arg[6]? arg[6][49] : 0;
  a37=(a37-a39);
  a37=casadi_fmin(a52,a37);
  a39=arg[6]? arg[6][50] : 0;
  a39=(a39-a23);
  a37=casadi_fmin(a37,a39);
  a39=arg[6]? arg[6][51] : 0;
  a39=(a39-a56);
  a37=casadi_fmin(a37,a39);
  a39=arg[6]? arg[6][52] : 0;
  a39=(a39-a53);
  a37=casadi_fmin(a37,a39);
  a55=casadi_fmin(a55,a37);
  a05=(a55*a05);
  a22=(a22+a05);
  a05=arg[1]? arg[1][18] : 0;
  a37=arg[6]? arg[6][55] : 0;
  a39=arg[4]? arg[4][37] : 0;
  a53=arg[4]? arg[4][33] : 0;
  a31=(a31*a43);
  a54=(a54*a35);
  a31=(a31-a54);
  a34=(a34*a47);
  a33=(a33*a40);
  a34=(a34-a33);
  a31=(a31+a34);
  a45=(a45*a31);
  a31=arg[6]? arg[6][53] : 0;
  a45=(a45*a31);
  a46=(a46*a38);
  a45=(a45+a46);
  a46=arg[6]? arg[6][54] : 0;
  a45=casadi_fmax(a45,a46);
  a46=arg[4]? arg[4][22] : 0;
  a45=casadi_fmin(a45,a46);
  a46=arg[0]? arg[0][12] : 0;
  a38=(a45-a46);
  a53=(a53*a38);
  a31=arg[4]? arg[4][35] : 0;
  a34=arg[1]? arg[1][14] : 0;
  a33=arg[1]? arg[1][17] : 0;
  a33=(a46-a33);
  a33=(a33*a26);
  a33=(a33-a34);
  a49=(a49*a33);
  a34=(a34+a49);
  a31=(a31*a34);
  a53=(a53-a31);
  a39=(a39*a53);
  a53=arg[1]? arg[1][11] : 0;
  a39=(a39+a53);
  a31=arg[4]? arg[4][36] : 0;
  a31=(a31*a45);
  a39=(a39+a31);
  a39=(a39-a05);
  a37=(a37*a39);
  a05=(a05+a37);
  a37=arg[6]? arg[6][56] : 0;
  a39=(a05*a37);
  a31=arg[6]? arg[6][57] : 0;
  a31=casadi_fmax(a39,a31);
  a31=casadi_fmin(a31,a37);
  a37=arg[6]? arg[6][60] : 0;
  a45=arg[6]? arg[6][59] : 0;
  a49=arg[6]? arg[6][116] : 0;
  a49=(a22*a49);
  a49=(-a49);
  a45=(a45?a49:0);
  a37=(a37-a45);
  a25=casadi_fmax(a25,a37);
  a37=arg[6]? arg[6][63] : 0;
  a49=arg[6]? arg[6][62] : 0;
  a57=(a55*a57);
  a58=(a58+a57);
  a57=arg[6]? arg[6][117] : 0;
  a57=(a58*a57);
  a49=(a49?a57:0);
  a37=(a37-a49);
  a25=casadi_fmax(a25,a37);
  a37=arg[6]? arg[6][66] : 0;
  a57=arg[6]? arg[6][65] : 0;
  a59=(a55*a59);
  a60=(a60+a59);
  a59=arg[6]? arg[6][118] : 0;
  a59=(a60*a59);
  a57=(a57?a59:0);
  a37=(a37-a57);
  a25=casadi_fmax(a25,a37);
  a37=arg[6]? arg[6][69] : 0;
  a59=arg[6]? arg[6][68] : 0;
  a55=(a55*a61);
  a00=(a00+a55);
  a55=arg[6]? arg[6][119] : 0;
  a55=(a00*a55);
  a59=(a59?a55:0);
  a37=(a37-a59);
  a25=casadi_fmax(a25,a37);
  a25=casadi_fmin(a25,a13);
  a31=casadi_fmax(a31,a25);
  a25=arg[6]? arg[6][70] : 0;
  a25=(a25-a45);
  a52=casadi_fmin(a52,a25);
  a25=arg[6]? arg[6][71] : 0;
  a25=(a25-a49);
  a52=casadi_fmin(a52,a25);
  a25=arg[6]? arg[6][72] : 0;
  a25=(a25-a57);
  a52=casadi_fmin(a52,a25);
  a25=arg[6]? arg[6][73] : 0;
  a25=(a25-a59);
  a52=casadi_fmin(a52,a25);
  a52=casadi_fmax(a52,a13);
  a31=casadi_fmin(a31,a52);
  a52=arg[6]? arg[6][58] : 0;
  a52=(a31*a52);
  a22=(a22-a52);
  a22=casadi_fmax(a22,a13);
  a22=casadi_fmin(a22,a24);
  a52=casadi_fmax(a22,a13);
  a25=sqrt(a52);
  a59=arg[6]? arg[6][120] : 0;
  a57=(a25*a59);
  a49=arg[6]? arg[6][121] : 0;
  a57=(a57*a49);
  a45=arg[6]? arg[6][76] : 0;
  a37=arg[6]? arg[6][75] : 0;
  a25=(a37*a25);
  a25=(a25*a59);
  a55=arg[6]? arg[6][122] : 0;
  a25=(a25*a55);
  a25=(a45+a25);
  a61=arg[6]? arg[6][78] : 0;
  a33=arg[6]? arg[6][77] : 0;
  a26=arg[6]? arg[6][123] : 0;
  a52=(a52*a26);
  a52=(a33+a52);
  a52=sqrt(a52);
  a52=(a61/a52);
  a25=(a25+a52);
  a57=(a57*a25);
  a57=casadi_fmax(a57,a13);
  a57=casadi_fmin(a57,a06);
  if (res[0]!=0) res[0][0]=a57;
  a57=arg[6]? arg[6][61] : 0;
  a57=(a31*a57);
  a58=(a58+a57);
  a58=casadi_fmax(a58,a13);
  a58=casadi_fmin(a58,a24);
  a57=casadi_fmax(a58,a13);
  a25=sqrt(a57);
  a52=(a25*a59);
  a52=(a52*a49);
  a25=(a37*a25);
  a25=(a25*a59);
  a25=(a25*a55);
  a25=(a45+a25);
  a57=(a57*a26);
  a57=(a33+a57);
  a57=sqrt(a57);
  a57=(a61/a57);
  a25=(a25+a57);
  a52=(a52*a25);
  a52=casadi_fmax(a52,a13);
  a52=casadi_fmin(a52,a06);
  if (res[0]!=0) res[0][1]=a52;
  a52=arg[6]? arg[6][64] : 0;
  a52=(a31*a52);
  a60=(a60+a52);
  a60=casadi_fmax(a60,a13);
  a60=casadi_fmin(a60,a24);
  a52=casadi_fmax(a60,a13);
  a25=sqrt(a52);
  a57=(a25*a59);
  a57=(a57*a49);
  a25=(a37*a25);
  a25=(a25*a59);
  a25=(a25*a55);
  a25=(a45+a25);
  a52=(a52*a26);
  a52=(a33+a52);
  a52=sqrt(a52);
  a52=(a61/a52);
  a25=(a25+a52);
  a57=(a57*a25);
  a57=casadi_fmax(a57,a13);
  a57=casadi_fmin(a57,a06);
  if (res[0]!=0) res[0][2]=a57;
  a57=arg[6]? arg[6][67] : 0;
  a31=(a31*a57);
  a00=(a00+a31);
  a00=casadi_fmax(a00,a13);
  a00=casadi_fmin(a00,a24);
  a24=casadi_fmax(a00,a13);
  a31=sqrt(a24);
  a57=(a31*a59);
  a57=(a57*a49);
  a37=(a37*a31);
  a37=(a37*a59);
  a37=(a37*a55);
  a45=(a45+a37);
  a24=(a24*a26);
  a33=(a33+a24);
  a33=sqrt(a33);
  a61=(a61/a33);
  a45=(a45+a61);
  a57=(a57*a45);
  a57=casadi_fmax(a57,a13);
  a57=casadi_fmin(a57,a06);
  if (res[0]!=0) res[0][3]=a57;
  a57=arg[6]? arg[6][79] : 0;
  a21=(a21*a57);
  a45=casadi_sq(a21);
  a20=(a20*a57);
  a57=casadi_sq(a20);
  a45=(a45+a57);
  a45=(a45<a27);
  a27=arg[6]? arg[6][80] : 0;
  a03=(a03-a21);
  a03=(a27*a03);
  a03=(a45?a03:0);
  a07=(a07-a03);
  a03=arg[4]? arg[4][3] : 0;
  a07=(a07*a03);
  a21=arg[5]? arg[5][0] : 0;
  a07=(a07*a21);
  a14=(a14+a07);
  if (res[1]!=0) res[1][0]=a14;
  a28=(a28-a20);
  a27=(a27*a28);
  a45=(a45?a27:0);
  a08=(a08-a45);
  a08=(a08*a03);
  a08=(a08*a21);
  a17=(a17+a08);
  if (res[1]!=0) res[1][1]=a17;
  a01=(a19<=a01);
  a17=(a11<=a13);
  a01=(a01&&a17);
  a17=arg[4]? arg[4][13] : 0;
  a17=(a17<=a19);
  a19=(a13<=a11);
  a17=(a17&&a19);
  a01=(a01||a17);
  a01=(!a01);
  a17=arg[4]? arg[4][6] : 0;
  a11=(a11*a17);
  a11=(a11*a21);
  a01=(a01?a11:0);
  a10=(a10+a01);
  if (res[1]!=0) res[1][2]=a10;
  if (res[1]!=0) res[1][3]=a04;
  if (res[1]!=0) res[1][4]=a16;
  if (res[1]!=0) res[1][5]=a02;
  if (res[1]!=0) res[1][6]=a18;
  if (res[1]!=0) res[1][7]=a12;
  if (res[1]!=0) res[1][8]=a15;
  a15=arg[6]? arg[6][81] : 0;
  a15=(a15*a22);
  a12=arg[6]? arg[6][82] : 0;
  a12=(a12*a58);
  a15=(a15+a12);
  a12=arg[6]? arg[6][83] : 0;
  a12=(a12*a60);
  a15=(a15+a12);
  a12=arg[6]? arg[6][84] : 0;
  a12=(a12*a00);
  a15=(a15+a12);
  a15=(a15*a26);
  a29=(a29-a15);
  a15=arg[6]? arg[6][85] : 0;
  a15=(a29<a15);
  a12=arg[6]? arg[6][86] : 0;
  a12=(a12<a29);
  a29=casadi_fmin(a32,a13);
  a29=(a12?a29:0);
  a12=(!a12);
  a12=(a12?a32:0);
  a29=(a29+a12);
  a12=casadi_fmax(a29,a13);
  a12=(a15?a12:0);
  a15=(!a15);
  a15=(a15?a29:0);
  a12=(a12+a15);
  a15=arg[6]? arg[6][124] : 0;
  a29=(a12*a15);
  a29=casadi_sq(a29);
  a29=(a06-a29);
  a29=casadi_fmax(a13,a29);
  a32=arg[6]? arg[6][87] : 0;
  a29=(a29*a32);
  a29=(a29*a12);
  a29=(a29*a21);
  a30=(a30+a29);
  a29=arg[6]? arg[6][88] : 0;
  a30=casadi_fmax(a30,a29);
  a29=arg[4]? arg[4][38] : 0;
  a30=casadi_fmin(a30,a29);
  if (res[1]!=0) res[1][9]=a30;
  a30=arg[6]? arg[6][89] : 0;
  a30=(a30*a22);
  a29=arg[6]? arg[6][90] : 0;
  a29=(a29*a58);
  a30=(a30+a29);
  a29=arg[6]? arg[6][91] : 0;
  a29=(a29*a60);
  a30=(a30+a29);
  a29=arg[6]? arg[6][92] : 0;
  a29=(a29*a00);
  a30=(a30+a29);
  a30=(a30*a26);
  a51=(a51+a30);
  a30=arg[6]? arg[6][93] : 0;
  a30=(a51<a30);
  a29=arg[6]? arg[6][94] : 0;
  a29=(a29<a51);
  a51=casadi_fmin(a42,a13);
  a51=(a29?a51:0);
  a29=(!a29);
  a29=(a29?a42:0);
  a51=(a51+a29);
  a29=casadi_fmax(a51,a13);
  a29=(a30?a29:0);
  a30=(!a30);
  a30=(a30?a51:0);
  a29=(a29+a30);
  a30=(a29*a15);
  a30=casadi_sq(a30);
  a30=(a06-a30);
  a30=casadi_fmax(a13,a30);
  a51=arg[6]? arg[6][95] : 0;
  a30=(a30*a51);
  a30=(a30*a29);
  a30=(a30*a21);
  a09=(a09+a30);
  a30=arg[6]? arg[6][96] : 0;
  a09=casadi_fmax(a09,a30);
  a30=arg[4]? arg[4][39] : 0;
  a09=casadi_fmin(a09,a30);
  if (res[1]!=0) res[1][10]=a09;
  a09=arg[3]? arg[3][23] : 0;
  a60=(a09*a60);
  a22=(a09*a22);
  a58=(a09*a58);
  a22=(a22+a58);
  a60=(a60-a22);
  a09=(a09*a00);
  a60=(a60+a09);
  a60=(a60*a26);
  a39=(a39-a60);
  a60=arg[6]? arg[6][97] : 0;
  a60=(a39<a60);
  a26=arg[6]? arg[6][98] : 0;
  a26=(a26<a39);
  a39=casadi_fmin(a38,a13);
  a39=(a26?a39:0);
  a26=(!a26);
  a26=(a26?a38:0);
  a39=(a39+a26);
  a26=casadi_fmax(a39,a13);
  a26=(a60?a26:0);
  a60=(!a60);
  a60=(a60?a39:0);
  a26=(a26+a60);
  a15=(a26*a15);
  a15=casadi_sq(a15);
  a06=(a06-a15);
  a13=casadi_fmax(a13,a06);
  a06=arg[6]? arg[6][99] : 0;
  a13=(a13*a06);
  a13=(a13*a26);
  a13=(a13*a21);
  a53=(a53+a13);
  a13=arg[6]? arg[6][100] : 0;
  a53=casadi_fmax(a53,a13);
  a13=arg[4]? arg[4][40] : 0;
  a53=casadi_fmin(a53,a13);
  if (res[1]!=0) res[1][11]=a53;
  if (res[1]!=0) res[1][12]=a50;
  if (res[1]!=0) res[1][13]=a48;
  if (res[1]!=0) res[1][14]=a34;
  if (res[1]!=0) res[1][15]=a36;
  if (res[1]!=0) res[1][16]=a41;
  if (res[1]!=0) res[1][17]=a46;
  if (res[1]!=0) res[1][18]=a05;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_fast(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_fast_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  arg[3] = i3;
  arg[4] = i4;
  arg[5] = i5;
  arg[6] = i6;
  res[0] = o0;
  res[1] = o1;
  return casadi_f6(arg, res, iw, w, mem);
}

int quad_x450_camera_paper_px4_kernel_controller_fast_checkout(void) {
  return 0;
}

void quad_x450_camera_paper_px4_kernel_controller_fast_release(int mem) {
}

void quad_x450_camera_paper_px4_kernel_controller_fast_incref(void) {
}

void quad_x450_camera_paper_px4_kernel_controller_fast_decref(void) {
}

casadi_int quad_x450_camera_paper_px4_kernel_controller_fast_n_in(void) { return 7;}

casadi_int quad_x450_camera_paper_px4_kernel_controller_fast_n_out(void) { return 2;}

casadi_real quad_x450_camera_paper_px4_kernel_controller_fast_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* quad_x450_camera_paper_px4_kernel_controller_fast_name_in(casadi_int i) {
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

const char* quad_x450_camera_paper_px4_kernel_controller_fast_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_fast_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s5;
    case 6: return casadi_s8;
    default: return 0;
  }
}

const casadi_int* quad_x450_camera_paper_px4_kernel_controller_fast_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int quad_x450_camera_paper_px4_kernel_controller_fast_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int quad_x450_camera_paper_px4_kernel_controller_fast_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


