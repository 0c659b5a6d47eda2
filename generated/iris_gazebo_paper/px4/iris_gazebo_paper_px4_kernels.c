/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) iris_gazebo_paper_px4_casadi_ ## ID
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
void iris_gazebo_paper_px4_casadi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
int iris_gazebo_paper_px4_casadi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
int iris_gazebo_paper_px4_casadi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {17, 1, 1};
static const casadi_int casadi_s1[3] = {19, 1, 1};
static const casadi_int casadi_s2[3] = {14, 1, 1};
static const casadi_int casadi_s3[3] = {36, 1, 1};
static const casadi_int casadi_s4[3] = {45, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {4, 1, 1};
static const casadi_int casadi_s7[3] = {13, 1, 1};
static const casadi_int casadi_s8[3] = {121, 1, 1};

/* iris_gazebo_paper_px4_kernel_controller:(i0[17],i1[19],i2[14],i3[36],i4[45],i5,i6[19])->(o0[4],o1[19]) */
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
  a024=casadi_sq(a007);
  a026=casadi_sq(a006);
  a024=(a024+a026);
  a024=(a024+a016);
  a024=sqrt(a024);
  a024=(1./a024);
  a024=casadi_fabs(a024);
  a007=(a007*a024);
  a026=(a007*a012);
  a026=(a017?a026:0);
  a027=(!a017);
  a028=(a007*a005);
  a006=(a006*a024);
  a024=(a006*a010);
  a028=(a028+a024);
  a024=casadi_sq(a028);
  a015=(a015-a013);
  a024=(a024-a015);
  a015=0.;
  a024=casadi_fmax(a024,a015);
  a024=sqrt(a024);
  a024=(a024-a028);
  a007=(a024*a007);
  a005=(a005+a007);
  a005=(a027?a005:0);
  a026=(a026+a005);
  a026=(a025?a026:0);
  a020=(a020+a026);
  a020=(a022?a020:0);
  a021=(a021+a020);
  a021=(a014?a021:0);
  a008=(a008+a021);
  a021=arg[0]? arg[0][3] : 0;
  a008=(a008-a021);
  a020=arg[4]? arg[4][2] : 0;
  a026=(a008*a020);
  a004=(a004+a026);
  a026=arg[1]? arg[1][0] : 0;
  a004=(a004+a026);
  a005=arg[1]? arg[1][3] : 0;
  a007=arg[4]? arg[4][15] : 0;
  a028=(a015<a007);
  a013=arg[5]? arg[5][0] : 0;
  a029=6.2831853071795862e+00;
  a007=casadi_fmax(a007,a016);
  a007=(a029*a007);
  a007=(1./a007);
  a007=(a013+a007);
  a007=(a013/a007);
  a007=(a028?a007:0);
  a028=(!a028);
  a030=1.;
  a028=(a028?a030:0);
  a007=(a007+a028);
  a028=arg[1]? arg[1][6] : 0;
  a028=(a021-a028);
  a028=(a028/a013);
  a028=(a028-a005);
  a028=(a007*a028);
  a005=(a005+a028);
  a028=arg[4]? arg[4][4] : 0;
  a031=(a005*a028);
  a004=(a004-a031);
  a031=casadi_sq(a004);
  a032=arg[2]? arg[2][7] : 0;
  a009=(a009?a011:0);
  a019=(a010*a019);
  a018=(a018?a019:0);
  a023=(a023?a019:0);
  a012=(a006*a012);
  a017=(a017?a012:0);
  a024=(a024*a006);
  a010=(a010+a024);
  a027=(a027?a010:0);
  a017=(a017+a027);
  a025=(a025?a017:0);
  a023=(a023+a025);
  a022=(a022?a023:0);
  a018=(a018+a022);
  a014=(a014?a018:0);
  a009=(a009+a014);
  a014=arg[0]? arg[0][4] : 0;
  a009=(a009-a014);
  a018=(a009*a020);
  a032=(a032+a018);
  a018=arg[1]? arg[1][1] : 0;
  a032=(a032+a018);
  a022=arg[1]? arg[1][4] : 0;
  a023=arg[1]? arg[1][7] : 0;
  a023=(a014-a023);
  a023=(a023/a013);
  a023=(a023-a022);
  a023=(a007*a023);
  a022=(a022+a023);
  a028=(a022*a028);
  a032=(a032-a028);
  a028=casadi_sq(a032);
  a031=(a031+a028);
  a028=9.6170384222499990e+01;
  a028=(a031+a028);
  a028=sqrt(a028);
  a023=(1./a028);
  a023=casadi_fabs(a023);
  a025=(a003*a023);
  a017=(a002<=a025);
  a027=(a004*a023);
  a027=(a017?a027:0);
  a010=(!a017);
  a001=sin(a001);
  a024=9.9999999999999998e-13;
  a006=(a031+a024);
  a006=sqrt(a006);
  a012=(1./a006);
  a012=casadi_fabs(a012);
  a012=(a001*a012);
  a019=(a004*a012);
  a019=(a010?a019:0);
  a027=(a027+a019);
  a019=arg[4]? arg[4][43] : 0;
  a011=arg[2]? arg[2][8] : 0;
  a033=arg[2]? arg[2][5] : 0;
  a034=arg[2]? arg[2][2] : 0;
  a035=arg[0]? arg[0][2] : 0;
  a034=(a034-a035);
  a035=arg[4]? arg[4][1] : 0;
  a034=(a034*a035);
  a033=(a033+a034);
  a034=arg[4]? arg[4][10] : 0;
  a034=(-a034);
  a033=casadi_fmax(a033,a034);
  a034=arg[4]? arg[4][9] : 0;
  a033=casadi_fmin(a033,a034);
  a034=arg[0]? arg[0][5] : 0;
  a033=(a033-a034);
  a035=arg[4]? arg[4][5] : 0;
  a035=(a033*a035);
  a011=(a011+a035);
  a035=arg[1]? arg[1][2] : 0;
  a036=-9.8066499999999994e+00;
  a035=casadi_fmax(a035,a036);
  a035=casadi_fmin(a035,a003);
  a011=(a011+a035);
  a036=arg[1]? arg[1][5] : 0;
  a037=arg[1]? arg[1][8] : 0;
  a037=(a034-a037);
  a037=(a037/a013);
  a037=(a037-a036);
  a007=(a007*a037);
  a036=(a036+a007);
  a007=arg[4]? arg[4][7] : 0;
  a007=(a036*a007);
  a011=(a011-a007);
  a011=(a011*a019);
  a007=arg[6]? arg[6][0] : 0;
  a011=(a011*a007);
  a011=(a019+a011);
  a028=(a028*a007);
  a028=(a017?a028:0);
  a007=(1./a002);
  a007=(a010?a007:0);
  a028=(a028+a007);
  a011=(a011*a028);
  a028=arg[4]? arg[4][12] : 0;
  a011=casadi_fmax(a011,a028);
  a027=(a027*a011);
  a007=arg[4]? arg[4][13] : 0;
  a037=casadi_sq(a007);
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
  a001=(a037-a001);
  a001=casadi_fmax(a001,a015);
  a001=sqrt(a001);
  a001=casadi_fmin(a025,a001);
  a002=casadi_sq(a001);
  a037=(a037-a002);
  a037=casadi_fmax(a037,a015);
  a037=sqrt(a037);
  a038=(a037<a006);
  a006=(1./a006);
  a006=casadi_fabs(a006);
  a037=(a037*a006);
  a037=(a038?a037:0);
  a038=(!a038);
  a038=(a038?a030:0);
  a037=(a037+a038);
  a027=(a027*a037);
  a038=casadi_sq(a027);
  a023=(a032*a023);
  a017=(a017?a023:0);
  a012=(a032*a012);
  a010=(a010?a012:0);
  a017=(a017+a010);
  a017=(a017*a011);
  a017=(a017*a037);
  a037=casadi_sq(a017);
  a038=(a038+a037);
  a038=(a038+a002);
  a038=sqrt(a038);
  a000=(a000*a038);
  a002=arg[4]? arg[4][44] : 0;
  a000=(a000*a002);
  a037=arg[3]? arg[3][11] : 0;
  a011=casadi_sq(a037);
  a011=(a030+a011);
  a010=arg[3]? arg[3][7] : 0;
  a012=casadi_sq(a010);
  a011=(a011+a012);
  a012=arg[3]? arg[3][23] : 0;
  a023=arg[6]? arg[6][1] : 0;
  a006=(a012*a023);
  a039=casadi_sq(a006);
  a011=(a011+a039);
  a011=sqrt(a011);
  a011=(1./a011);
  a039=arg[3]? arg[3][14] : 0;
  a040=arg[6]? arg[6][2] : 0;
  a041=(a037*a040);
  a042=(a039*a041);
  a042=(a011+a042);
  a043=arg[3]? arg[3][10] : 0;
  a044=(a010*a040);
  a045=(a043*a044);
  a042=(a042+a045);
  a045=(a006*a040);
  a046=(a006*a045);
  a042=(a042-a046);
  a047=(a042*a040);
  a047=(a030-a047);
  a048=arg[3]? arg[3][12] : 0;
  a049=(a048*a041);
  a049=(a011+a049);
  a050=arg[3]? arg[3][8] : 0;
  a051=(a050*a044);
  a049=(a049+a051);
  a049=(a049+a046);
  a051=(a049*a040);
  a051=(a030-a051);
  a052=arg[6]? arg[6][3] : 0;
  a051=(a051*a052);
  a053=(a047*a051);
  a054=(a042*a041);
  a054=(a039-a054);
  a055=(a049*a041);
  a055=(a048-a055);
  a055=(a055*a052);
  a056=(a054*a055);
  a053=(a053+a056);
  a056=(a042*a044);
  a056=(a056-a043);
  a057=(a049*a044);
  a057=(a057-a050);
  a057=(a057*a052);
  a058=(a056*a057);
  a053=(a053+a058);
  a058=(a042*a045);
  a058=(a006+a058);
  a059=(a049*a045);
  a059=(a059-a006);
  a059=(a059*a052);
  a060=(a058*a059);
  a053=(a053+a060);
  a060=(a053*a051);
  a047=(a047-a060);
  a060=arg[3]? arg[3][13] : 0;
  a061=(a060*a041);
  a061=(a011+a061);
  a062=arg[3]? arg[3][9] : 0;
  a063=(a062*a044);
  a061=(a061+a063);
  a061=(a061-a046);
  a046=(a061*a040);
  a046=(a030-a046);
  a063=(a046*a051);
  a064=(a061*a041);
  a064=(a060-a064);
  a065=(a064*a055);
  a063=(a063+a065);
  a065=(a061*a044);
  a065=(a065-a062);
  a066=(a065*a057);
  a063=(a063+a066);
  a066=(a061*a045);
  a006=(a006+a066);
  a066=(a006*a059);
  a063=(a063+a066);
  a066=(a063*a051);
  a046=(a046-a066);
  a066=arg[6]? arg[6][4] : 0;
  a046=(a046*a066);
  a067=(a047*a046);
  a068=(a053*a055);
  a054=(a054-a068);
  a068=(a063*a055);
  a064=(a064-a068);
  a064=(a064*a066);
  a068=(a054*a064);
  a067=(a067+a068);
  a068=(a053*a057);
  a056=(a056-a068);
  a068=(a063*a057);
  a065=(a065-a068);
  a065=(a065*a066);
  a068=(a056*a065);
  a067=(a067+a068);
  a068=(a053*a059);
  a058=(a058-a068);
  a068=(a063*a059);
  a006=(a006-a068);
  a006=(a006*a066);
  a068=(a058*a006);
  a067=(a067+a068);
  a068=(a067*a046);
  a047=(a047-a068);
  a068=arg[6]? arg[6][5] : 0;
  a047=(a047*a068);
  a047=(a047*a068);
  a069=(a042*a047);
  a011=(a011-a069);
  a069=(a067*a047);
  a046=(a046-a069);
  a046=(a046*a066);
  a069=(a061*a046);
  a011=(a011-a069);
  a069=(a053*a047);
  a051=(a051-a069);
  a069=(a063*a046);
  a051=(a051-a069);
  a051=(a051*a052);
  a069=(a049*a051);
  a011=(a011-a069);
  a011=(a011*a040);
  a069=(a000*a011);
  a070=arg[4]? arg[4][27] : 0;
  a071=arg[4]? arg[4][23] : 0;
  a072=arg[0]? arg[0][6] : 0;
  a073=casadi_sq(a072);
  a074=arg[0]? arg[0][7] : 0;
  a075=casadi_sq(a074);
  a073=(a073+a075);
  a075=arg[0]? arg[0][8] : 0;
  a076=casadi_sq(a075);
  a073=(a073+a076);
  a076=arg[0]? arg[0][9] : 0;
  a077=casadi_sq(a076);
  a073=(a073+a077);
  a073=sqrt(a073);
  a073=(1./a073);
  a073=casadi_fabs(a073);
  a072=(a072*a073);
  a074=(a074*a073);
  a076=(a076*a073);
  a077=(a074*a076);
  a075=(a075*a073);
  a073=(a072*a075);
  a078=(a077+a073);
  a078=(2.*a078);
  a038=(1./a038);
  a038=casadi_fabs(a038);
  a079=(a027*a038);
  a080=(a078*a079);
  a081=(a075*a076);
  a082=(a072*a074);
  a083=(a081-a082);
  a083=(2.*a083);
  a084=(a017*a038);
  a085=(a083*a084);
  a080=(a080+a085);
  a085=casadi_sq(a072);
  a086=casadi_sq(a074);
  a085=(a085-a086);
  a086=casadi_sq(a075);
  a085=(a085-a086);
  a086=casadi_sq(a076);
  a085=(a085+a086);
  a001=(a001*a038);
  a038=(a085*a001);
  a080=(a080+a038);
  a080=(a030+a080);
  a038=(2.*a080);
  a038=sqrt(a038);
  a038=(1./a038);
  a038=casadi_fabs(a038);
  a080=(a080*a038);
  a086=(a080*a072);
  a087=(a083*a001);
  a088=(a085*a084);
  a087=(a087-a088);
  a087=(a087*a038);
  a088=(a087*a074);
  a089=(a085*a079);
  a090=(a078*a001);
  a089=(a089-a090);
  a089=(a089*a038);
  a090=(a089*a075);
  a088=(a088+a090);
  a078=(a078*a084);
  a083=(a083*a079);
  a078=(a078-a083);
  a078=(a078*a038);
  a038=(a078*a076);
  a088=(a088+a038);
  a086=(a086-a088);
  a088=arg[4]? arg[4][19] : 0;
  a038=(a080*a074);
  a083=(a072*a087);
  a038=(a038+a083);
  a083=(a089*a076);
  a090=(a078*a075);
  a083=(a083-a090);
  a038=(a038+a083);
  a083=(a080*a076);
  a090=(a072*a078);
  a083=(a083+a090);
  a090=(a087*a075);
  a091=(a089*a074);
  a090=(a090-a091);
  a083=(a083+a090);
  a090=(a038*a083);
  a080=(a080*a075);
  a089=(a072*a089);
  a080=(a080+a089);
  a078=(a078*a074);
  a087=(a087*a076);
  a078=(a078-a087);
  a080=(a080+a078);
  a078=(a086*a080);
  a090=(a090-a078);
  a090=(2.*a090);
  a078=arg[2]? arg[2][12] : 0;
  a087=cos(a078);
  a089=(a087*a001);
  a091=casadi_sq(a089);
  a078=sin(a078);
  a092=(a078*a001);
  a093=casadi_sq(a092);
  a091=(a091+a093);
  a078=(a078*a084);
  a087=(a087*a079);
  a078=(a078+a087);
  a087=casadi_sq(a078);
  a091=(a091+a087);
  a091=sqrt(a091);
  a091=(1./a091);
  a091=casadi_fabs(a091);
  a089=(a089*a091);
  a087=(a090*a089);
  a093=casadi_sq(a086);
  a094=casadi_sq(a038);
  a093=(a093+a094);
  a094=casadi_sq(a080);
  a093=(a093-a094);
  a094=casadi_sq(a083);
  a093=(a093-a094);
  a078=(a078*a091);
  a094=(a093*a078);
  a087=(a087+a094);
  a087=(a087*a084);
  a084=(a038*a080);
  a094=(a086*a083);
  a084=(a084+a094);
  a084=(2.*a084);
  a094=(a084*a078);
  a092=(a092*a091);
  a091=(a090*a092);
  a094=(a094+a091);
  a094=(a094*a079);
  a087=(a087-a094);
  a094=(a093*a092);
  a079=(a084*a089);
  a094=(a094-a079);
  a094=(a094*a001);
  a087=(a087+a094);
  a093=(a093*a089);
  a084=(a084*a092);
  a093=(a093+a084);
  a090=(a090*a078);
  a093=(a093-a090);
  a087=atan2(a087,a093);
  a087=(a088*a087);
  a093=arg[6]? arg[6][6] : 0;
  a087=(a087*a093);
  a090=cos(a087);
  a078=(a086*a090);
  a087=sin(a087);
  a084=(a083*a087);
  a078=(a078-a084);
  a084=(a072*a078);
  a092=(a090*a038);
  a089=(a080*a087);
  a092=(a092+a089);
  a089=(a074*a092);
  a080=(a090*a080);
  a038=(a038*a087);
  a080=(a080-a038);
  a038=(a075*a080);
  a089=(a089+a038);
  a086=(a086*a087);
  a090=(a090*a083);
  a086=(a086+a090);
  a090=(a076*a086);
  a089=(a089+a090);
  a084=(a084+a089);
  a084=(a084<a015);
  a089=-1.;
  a089=(a084?a089:0);
  a084=(!a084);
  a084=(a084?a030:0);
  a089=(a089+a084);
  a089=(2.*a089);
  a084=(a072*a092);
  a090=(a078*a074);
  a084=(a084-a090);
  a090=(a076*a080);
  a083=(a075*a086);
  a090=(a090-a083);
  a084=(a084+a090);
  a084=(a089*a084);
  a090=arg[4]? arg[4][16] : 0;
  a084=(a084*a090);
  a077=(a077-a073);
  a077=(2.*a077);
  a073=arg[2]? arg[2][13] : 0;
  a077=(a077*a073);
  a084=(a084+a077);
  a077=arg[4]? arg[4][20] : 0;
  a090=(-a077);
  a084=casadi_fmax(a084,a090);
  a084=casadi_fmin(a084,a077);
  a077=arg[0]? arg[0][10] : 0;
  a090=(a084-a077);
  a071=(a071*a090);
  a083=arg[4]? arg[4][25] : 0;
  a087=arg[1]? arg[1][12] : 0;
  a038=arg[4]? arg[4][42] : 0;
  a094=(a015<a038);
  a038=casadi_fmax(a038,a016);
  a038=(a029*a038);
  a038=(1./a038);
  a038=(a013+a038);
  a038=(a013/a038);
  a038=(a094?a038:0);
  a094=(!a094);
  a094=(a094?a030:0);
  a038=(a038+a094);
  a094=arg[1]? arg[1][15] : 0;
  a094=(a077-a094);
  a094=(a094/a013);
  a094=(a094-a087);
  a094=(a038*a094);
  a087=(a087+a094);
  a083=(a083*a087);
  a071=(a071-a083);
  a071=(a070*a071);
  a083=arg[1]? arg[1][9] : 0;
  a071=(a071+a083);
  a094=arg[4]? arg[4][26] : 0;
  a094=(a094*a084);
  a071=(a071+a094);
  a094=(a067*a064);
  a054=(a054-a094);
  a054=(a054*a068);
  a094=(a054*a068);
  a084=(a042*a094);
  a084=(a041-a084);
  a001=(a067*a094);
  a001=(a064-a001);
  a001=(a001*a066);
  a079=(a061*a001);
  a084=(a084-a079);
  a079=(a053*a094);
  a079=(a055-a079);
  a091=(a063*a001);
  a079=(a079-a091);
  a079=(a079*a052);
  a091=(a049*a079);
  a084=(a084-a091);
  a084=(a084*a040);
  a091=casadi_sq(a084);
  a095=casadi_sq(a079);
  a091=(a091+a095);
  a095=casadi_sq(a001);
  a091=(a091+a095);
  a095=casadi_sq(a094);
  a091=(a091+a095);
  a095=1.0000000000000000e-03;
  a084=casadi_fabs(a084);
  a079=casadi_fabs(a079);
  a096=casadi_fmax(a084,a079);
  a001=casadi_fabs(a001);
  a096=casadi_fmax(a096,a001);
  a094=casadi_fabs(a094);
  a096=casadi_fmax(a096,a094);
  a096=(a095*a096);
  a084=(a096<a084);
  a084=(a084?a030:0);
  a079=(a096<a079);
  a079=(a079?a030:0);
  a084=(a084+a079);
  a001=(a096<a001);
  a001=(a001?a030:0);
  a084=(a084+a001);
  a096=(a096<a094);
  a096=(a096?a030:0);
  a084=(a084+a096);
  a084=(a084*a093);
  a091=(a091/a084);
  a091=sqrt(a091);
  a091=(a002/a091);
  a071=(a071*a091);
  a041=(a041*a071);
  a084=arg[4]? arg[4][32] : 0;
  a096=arg[4]? arg[4][28] : 0;
  a094=(a072*a080);
  a001=(a078*a075);
  a094=(a094-a001);
  a001=(a074*a086);
  a079=(a076*a092);
  a001=(a001-a079);
  a094=(a094+a001);
  a094=(a089*a094);
  a001=arg[4]? arg[4][17] : 0;
  a094=(a094*a001);
  a081=(a081+a082);
  a081=(2.*a081);
  a081=(a081*a073);
  a094=(a094+a081);
  a081=arg[4]? arg[4][21] : 0;
  a082=(-a081);
  a094=casadi_fmax(a094,a082);
  a094=casadi_fmin(a094,a081);
  a081=arg[0]? arg[0][11] : 0;
  a082=(a094-a081);
  a096=(a096*a082);
  a001=arg[4]? arg[4][30] : 0;
  a079=arg[1]? arg[1][13] : 0;
  a097=arg[1]? arg[1][16] : 0;
  a097=(a081-a097);
  a097=(a097/a013);
  a097=(a097-a079);
  a097=(a038*a097);
  a079=(a079+a097);
  a001=(a001*a079);
  a096=(a096-a001);
  a096=(a084*a096);
  a001=arg[1]? arg[1][10] : 0;
  a096=(a096+a001);
  a097=arg[4]? arg[4][31] : 0;
  a097=(a097*a094);
  a096=(a096+a097);
  a097=(a067*a065);
  a056=(a056-a097);
  a056=(a056*a068);
  a097=(a056*a068);
  a094=(a042*a097);
  a094=(a044+a094);
  a098=(a067*a097);
  a098=(a065-a098);
  a098=(a098*a066);
  a099=(a061*a098);
  a094=(a094+a099);
  a099=(a053*a097);
  a099=(a057-a099);
  a100=(a063*a098);
  a099=(a099-a100);
  a099=(a099*a052);
  a100=(a049*a099);
  a094=(a094+a100);
  a094=(a094*a040);
  a100=casadi_sq(a094);
  a101=casadi_sq(a099);
  a100=(a100+a101);
  a101=casadi_sq(a098);
  a100=(a100+a101);
  a101=casadi_sq(a097);
  a100=(a100+a101);
  a094=casadi_fabs(a094);
  a099=casadi_fabs(a099);
  a101=casadi_fmax(a094,a099);
  a098=casadi_fabs(a098);
  a101=casadi_fmax(a101,a098);
  a097=casadi_fabs(a097);
  a101=casadi_fmax(a101,a097);
  a095=(a095*a101);
  a094=(a095<a094);
  a094=(a094?a030:0);
  a099=(a095<a099);
  a099=(a099?a030:0);
  a094=(a094+a099);
  a098=(a095<a098);
  a098=(a098?a030:0);
  a094=(a094+a098);
  a095=(a095<a097);
  a095=(a095?a030:0);
  a094=(a094+a095);
  a094=(a094*a093);
  a100=(a100/a094);
  a100=sqrt(a100);
  a100=(a002/a100);
  a096=(a096*a100);
  a044=(a044*a096);
  a041=(a041-a044);
  a054=(a054*a071);
  a056=(a056*a096);
  a054=(a054+a056);
  a054=(a054*a068);
  a056=(a042*a054);
  a041=(a041-a056);
  a064=(a064*a071);
  a065=(a065*a096);
  a064=(a064+a065);
  a065=(a067*a054);
  a064=(a064-a065);
  a064=(a064*a066);
  a065=(a061*a064);
  a041=(a041-a065);
  a055=(a055*a071);
  a057=(a057*a096);
  a055=(a055+a057);
  a057=(a053*a054);
  a055=(a055-a057);
  a057=(a063*a064);
  a055=(a055-a057);
  a055=(a055*a052);
  a057=(a049*a055);
  a041=(a041-a057);
  a041=(a041*a040);
  a057=casadi_fmax(a011,a024);
  a065=(a041/a057);
  a056=casadi_fmax(a051,a024);
  a044=(a055/a056);
  a094=casadi_fmin(a065,a044);
  a093=casadi_fmax(a046,a024);
  a095=(a064/a093);
  a094=casadi_fmin(a094,a095);
  a097=casadi_fmax(a047,a024);
  a098=(a054/a097);
  a094=casadi_fmin(a094,a098);
  a065=(a065-a094);
  a099=arg[6]? arg[6][7] : 0;
  a057=(a057*a099);
  a065=(a065*a057);
  a065=casadi_fmax(a030,a065);
  a044=(a044-a094);
  a056=(a056*a099);
  a044=(a044*a056);
  a065=casadi_fmax(a065,a044);
  a095=(a095-a094);
  a093=(a093*a099);
  a095=(a095*a093);
  a065=casadi_fmax(a065,a095);
  a098=(a098-a094);
  a097=(a097*a099);
  a098=(a098*a097);
  a065=casadi_fmax(a065,a098);
  a065=(1./a065);
  a065=casadi_fabs(a065);
  a041=(a065*a041);
  a069=(a069+a041);
  a041=-1.0000000000000000e+30;
  a098=casadi_fabs(a011);
  a098=(a024<a098);
  a097=(a015<a011);
  a099=(!a097);
  a094=arg[6]? arg[6][8] : 0;
  a095=(a002*a094);
  a095=(a098?a095:0);
  a099=(a099?a095:0);
  a099=(a098?a099:0);
  a093=(!a098);
  a044=(a093?a041:0);
  a099=(a099+a044);
  a094=(a069*a094);
  a094=(a098?a094:0);
  a099=(a099-a094);
  a099=casadi_fmax(a041,a099);
  a044=casadi_fabs(a051);
  a044=(a024<a044);
  a056=(a015<a051);
  a057=(!a056);
  a101=arg[6]? arg[6][9] : 0;
  a102=(a002*a101);
  a102=(a044?a102:0);
  a057=(a057?a102:0);
  a057=(a044?a057:0);
  a103=(!a044);
  a104=(a103?a041:0);
  a057=(a057+a104);
  a104=(a000*a051);
  a055=(a065*a055);
  a104=(a104+a055);
  a101=(a104*a101);
  a101=(a044?a101:0);
  a057=(a057-a101);
  a099=casadi_fmax(a099,a057);
  a057=casadi_fabs(a046);
  a057=(a024<a057);
  a055=(a015<a046);
  a105=(!a055);
  a106=arg[6]? arg[6][10] : 0;
  a107=(a002*a106);
  a107=(a057?a107:0);
  a105=(a105?a107:0);
  a105=(a057?a105:0);
  a108=(!a057);
  a109=(a108?a041:0);
  a105=(a105+a109);
  a109=(a000*a046);
  a064=(a065*a064);
  a109=(a109+a064);
  a106=(a109*a106);
  a106=(a057?a106:0);
  a105=(a105-a106);
  a099=casadi_fmax(a099,a105);
  a105=casadi_fabs(a047);
  a105=(a024<a105);
  a064=(a015<a047);
  a110=(!a064);
  a111=arg[6]? arg[6][11] : 0;
  a112=(a002*a111);
  a112=(a105?a112:0);
  a110=(a110?a112:0);
  a110=(a105?a110:0);
  a113=(!a105);
  a114=(a113?a041:0);
  a110=(a110+a114);
  a000=(a000*a047);
  a065=(a065*a054);
  a000=(a000+a065);
  a111=(a000*a111);
  a111=(a105?a111:0);
  a110=(a110-a111);
  a099=casadi_fmax(a099,a110);
  a099=casadi_fmax(a015,a099);
  a110=1.0000000000000000e+30;
  a097=(a097?a095:0);
  a098=(a098?a097:0);
  a093=(a093?a110:0);
  a098=(a098+a093);
  a098=(a098-a094);
  a098=casadi_fmin(a110,a098);
  a056=(a056?a102:0);
  a044=(a044?a056:0);
  a103=(a103?a110:0);
  a044=(a044+a103);
  a044=(a044-a101);
  a098=casadi_fmin(a098,a044);
  a055=(a055?a107:0);
  a057=(a057?a055:0);
  a108=(a108?a110:0);
  a057=(a057+a108);
  a057=(a057-a106);
  a098=casadi_fmin(a098,a057);
  a064=(a064?a112:0);
  a105=(a105?a064:0);
  a113=(a113?a110:0);
  a105=(a105+a113);
  a105=(a105-a111);
  a098=casadi_fmin(a098,a105);
  a099=casadi_fmin(a099,a098);
  a011=(a099*a011);
  a069=(a069+a011);
  a011=arg[1]? arg[1][18] : 0;
  a098=arg[4]? arg[4][41] : 0;
  a105=(a015<a098);
  a098=casadi_fmax(a098,a016);
  a029=(a029*a098);
  a029=(1./a029);
  a029=(a013+a029);
  a029=(a013/a029);
  a029=(a105?a029:0);
  a105=(!a105);
  a105=(a105?a030:0);
  a029=(a029+a105);
  a105=arg[4]? arg[4][37] : 0;
  a098=arg[4]? arg[4][33] : 0;
  a072=(a072*a086);
  a078=(a078*a076);
  a072=(a072-a078);
  a075=(a075*a092);
  a074=(a074*a080);
  a075=(a075-a074);
  a072=(a072+a075);
  a089=(a089*a072);
  a072=1.0000000000000000e-04;
  a075=(a072<a088);
  a074=arg[4]? arg[4][18] : 0;
  a088=casadi_fmax(a088,a072);
  a088=(a074/a088);
  a088=(a075?a088:0);
  a075=(!a075);
  a075=(a075?a074:0);
  a088=(a088+a075);
  a089=(a089*a088);
  a085=(a085*a073);
  a089=(a089+a085);
  a085=arg[4]? arg[4][22] : 0;
  a073=(-a085);
  a089=casadi_fmax(a089,a073);
  a089=casadi_fmin(a089,a085);
  a085=arg[0]? arg[0][12] : 0;
  a073=(a089-a085);
  a098=(a098*a073);
  a088=arg[4]? arg[4][35] : 0;
  a075=arg[1]? arg[1][14] : 0;
  a074=arg[1]? arg[1][17] : 0;
  a074=(a085-a074);
  a074=(a074/a013);
  a074=(a074-a075);
  a038=(a038*a074);
  a075=(a075+a038);
  a088=(a088*a075);
  a098=(a098-a088);
  a098=(a105*a098);
  a088=arg[1]? arg[1][11] : 0;
  a098=(a098+a088);
  a038=arg[4]? arg[4][36] : 0;
  a038=(a038*a089);
  a098=(a098+a038);
  a098=(a098-a011);
  a029=(a029*a098);
  a011=(a011+a029);
  a029=(a067*a006);
  a058=(a058-a029);
  a058=(a058*a068);
  a058=(a058*a068);
  a042=(a042*a058);
  a045=(a045+a042);
  a067=(a067*a058);
  a006=(a006-a067);
  a006=(a006*a066);
  a061=(a061*a006);
  a045=(a045+a061);
  a053=(a053*a058);
  a059=(a059-a053);
  a063=(a063*a006);
  a059=(a059-a063);
  a059=(a059*a052);
  a049=(a049*a059);
  a045=(a045+a049);
  a045=(a045*a040);
  a040=casadi_fabs(a045);
  a049=casadi_fabs(a059);
  a052=casadi_fmax(a040,a049);
  a063=casadi_fabs(a006);
  a052=casadi_fmax(a052,a063);
  a053=casadi_fabs(a058);
  a052=casadi_fmax(a052,a053);
  a052=(a002/a052);
  a061=(a011*a052);
  a066=(-a052);
  a066=casadi_fmax(a061,a066);
  a066=casadi_fmin(a066,a052);
  a040=(a024<a040);
  a067=(-a045);
  a067=(a015<a067);
  a042=(!a067);
  a068=arg[6]? arg[6][12] : 0;
  a029=(a002*a068);
  a029=(-a029);
  a029=(a040?a029:0);
  a042=(a042?a029:0);
  a042=(a040?a042:0);
  a098=(!a040);
  a038=(a098?a041:0);
  a042=(a042+a038);
  a068=(a069*a068);
  a068=(-a068);
  a068=(a040?a068:0);
  a042=(a042-a068);
  a042=casadi_fmax(a041,a042);
  a049=(a024<a049);
  a038=(a015<a059);
  a089=(!a038);
  a074=arg[6]? arg[6][13] : 0;
  a072=(a002*a074);
  a072=(a049?a072:0);
  a089=(a089?a072:0);
  a089=(a049?a089:0);
  a080=(!a049);
  a092=(a080?a041:0);
  a089=(a089+a092);
  a051=(a099*a051);
  a104=(a104+a051);
  a074=(a104*a074);
  a074=(a049?a074:0);
  a089=(a089-a074);
  a042=casadi_fmax(a042,a089);
  a063=(a024<a063);
  a089=(a015<a006);
  a051=(!a089);
  a092=arg[6]? arg[6][14] : 0;
  a078=(a002*a092);
  a078=(a063?a078:0);
  a051=(a051?a078:0);
  a051=(a063?a051:0);
  a076=(!a063);
  a086=(a076?a041:0);
  a051=(a051+a086);
  a046=(a099*a046);
  a109=(a109+a046);
  a092=(a109*a092);
  a092=(a063?a092:0);
  a051=(a051-a092);
  a042=casadi_fmax(a042,a051);
  a024=(a024<a053);
  a053=(a015<a058);
  a051=(!a053);
  a046=arg[6]? arg[6][15] : 0;
  a086=(a002*a046);
  a086=(a024?a086:0);
  a051=(a051?a086:0);
  a051=(a024?a051:0);
  a111=(!a024);
  a041=(a111?a041:0);
  a051=(a051+a041);
  a099=(a099*a047);
  a000=(a000+a099);
  a046=(a000*a046);
  a046=(a024?a046:0);
  a051=(a051-a046);
  a042=casadi_fmax(a042,a051);
  a042=casadi_fmin(a042,a015);
  a066=casadi_fmax(a066,a042);
  a067=(a067?a029:0);
  a040=(a040?a067:0);
  a098=(a098?a110:0);
  a040=(a040+a098);
  a040=(a040-a068);
  a040=casadi_fmin(a110,a040);
  a038=(a038?a072:0);
  a049=(a049?a038:0);
  a080=(a080?a110:0);
  a049=(a049+a080);
  a049=(a049-a074);
  a040=casadi_fmin(a040,a049);
  a089=(a089?a078:0);
  a063=(a063?a089:0);
  a076=(a076?a110:0);
  a063=(a063+a076);
  a063=(a063-a092);
  a040=casadi_fmin(a040,a063);
  a053=(a053?a086:0);
  a024=(a024?a053:0);
  a111=(a111?a110:0);
  a024=(a024+a111);
  a024=(a024-a046);
  a040=casadi_fmin(a040,a024);
  a040=casadi_fmax(a040,a015);
  a066=casadi_fmin(a066,a040);
  a045=(a066*a045);
  a069=(a069-a045);
  a069=casadi_fmax(a069,a015);
  a069=casadi_fmin(a069,a002);
  a045=casadi_fmax(a069,a015);
  a045=sqrt(a045);
  a040=arg[6]? arg[6][16] : 0;
  a045=(a045*a040);
  a024=arg[3]? arg[3][26] : 0;
  a045=(a045-a024);
  a046=arg[6]? arg[6][17] : 0;
  a045=(a045*a046);
  a045=casadi_fmax(a045,a015);
  a045=casadi_fmin(a045,a030);
  if (res[0]!=0) res[0][0]=a045;
  a059=(a066*a059);
  a104=(a104+a059);
  a104=casadi_fmax(a104,a015);
  a104=casadi_fmin(a104,a002);
  a059=casadi_fmax(a104,a015);
  a059=sqrt(a059);
  a059=(a059*a040);
  a059=(a059-a024);
  a059=(a059*a046);
  a059=casadi_fmax(a059,a015);
  a059=casadi_fmin(a059,a030);
  if (res[0]!=0) res[0][1]=a059;
  a006=(a066*a006);
  a109=(a109+a006);
  a109=casadi_fmax(a109,a015);
  a109=casadi_fmin(a109,a002);
  a006=casadi_fmax(a109,a015);
  a006=sqrt(a006);
  a006=(a006*a040);
  a006=(a006-a024);
  a006=(a006*a046);
  a006=casadi_fmax(a006,a015);
  a006=casadi_fmin(a006,a030);
  if (res[0]!=0) res[0][2]=a006;
  a066=(a066*a058);
  a000=(a000+a066);
  a000=casadi_fmax(a000,a015);
  a000=casadi_fmin(a000,a002);
  a002=casadi_fmax(a000,a015);
  a002=sqrt(a002);
  a002=(a002*a040);
  a002=(a002-a024);
  a002=(a002*a046);
  a002=casadi_fmax(a002,a015);
  a002=casadi_fmin(a002,a030);
  if (res[0]!=0) res[0][3]=a002;
  a003=(a003/a019);
  a027=(a027*a003);
  a019=casadi_sq(a027);
  a017=(a017*a003);
  a003=casadi_sq(a017);
  a019=(a019+a003);
  a019=(a019<a031);
  a031=2.;
  a031=(a031/a020);
  a004=(a004-a027);
  a004=(a031*a004);
  a004=(a019?a004:0);
  a008=(a008-a004);
  a004=arg[4]? arg[4][3] : 0;
  a008=(a008*a004);
  a008=(a008*a013);
  a026=(a026+a008);
  if (res[1]!=0) res[1][0]=a026;
  a032=(a032-a017);
  a031=(a031*a032);
  a019=(a019?a031:0);
  a009=(a009-a019);
  a009=(a009*a004);
  a009=(a009*a013);
  a018=(a018+a009);
  if (res[1]!=0) res[1][1]=a018;
  a028=(a025<=a028);
  a018=(a033<=a015);
  a028=(a028&&a018);
  a007=(a007<=a025);
  a025=(a015<=a033);
  a007=(a007&&a025);
  a028=(a028||a007);
  a028=(!a028);
  a007=arg[4]? arg[4][6] : 0;
  a033=(a033*a007);
  a033=(a033*a013);
  a028=(a028?a033:0);
  a035=(a035+a028);
  if (res[1]!=0) res[1][2]=a035;
  if (res[1]!=0) res[1][3]=a005;
  if (res[1]!=0) res[1][4]=a022;
  if (res[1]!=0) res[1][5]=a036;
  if (res[1]!=0) res[1][6]=a021;
  if (res[1]!=0) res[1][7]=a014;
  if (res[1]!=0) res[1][8]=a034;
  a034=arg[3]? arg[3][22] : 0;
  a037=(a034*a037);
  a037=(a037*a069);
  a048=(a034*a048);
  a048=(a048*a104);
  a037=(a037+a048);
  a060=(a034*a060);
  a060=(a060*a109);
  a037=(a037+a060);
  a039=(a034*a039);
  a039=(a039*a000);
  a037=(a037+a039);
  a037=(a037*a023);
  a071=(a071-a037);
  a091=(a016*a091);
  a037=(-a091);
  a037=(a071<a037);
  a091=(a091<a071);
  a071=casadi_fmin(a090,a015);
  a071=(a091?a071:0);
  a091=(!a091);
  a091=(a091?a090:0);
  a071=(a071+a091);
  a091=casadi_fmax(a071,a015);
  a091=(a037?a091:0);
  a037=(!a037);
  a037=(a037?a071:0);
  a091=(a091+a037);
  a037=arg[6]? arg[6][18] : 0;
  a071=(a091*a037);
  a071=casadi_sq(a071);
  a071=(a030-a071);
  a071=casadi_fmax(a015,a071);
  a090=arg[4]? arg[4][24] : 0;
  a070=(a070*a090);
  a071=(a071*a070);
  a071=(a071*a091);
  a071=(a071*a013);
  a083=(a083+a071);
  a071=arg[4]? arg[4][38] : 0;
  a091=(-a071);
  a083=casadi_fmax(a083,a091);
  a083=casadi_fmin(a083,a071);
  if (res[1]!=0) res[1][9]=a083;
  a010=(a034*a010);
  a010=(a010*a069);
  a050=(a034*a050);
  a050=(a050*a104);
  a010=(a010+a050);
  a062=(a034*a062);
  a062=(a062*a109);
  a010=(a010+a062);
  a034=(a034*a043);
  a034=(a034*a000);
  a010=(a010+a034);
  a010=(a010*a023);
  a096=(a096+a010);
  a100=(a016*a100);
  a010=(-a100);
  a010=(a096<a010);
  a100=(a100<a096);
  a096=casadi_fmin(a082,a015);
  a096=(a100?a096:0);
  a100=(!a100);
  a100=(a100?a082:0);
  a096=(a096+a100);
  a100=casadi_fmax(a096,a015);
  a100=(a010?a100:0);
  a010=(!a010);
  a010=(a010?a096:0);
  a100=(a100+a010);
  a010=(a100*a037);
  a010=casadi_sq(a010);
  a010=(a030-a010);
  a010=casadi_fmax(a015,a010);
  a096=arg[4]? arg[4][29] : 0;
  a084=(a084*a096);
  a010=(a010*a084);
  a010=(a010*a100);
  a010=(a010*a013);
  a001=(a001+a010);
  a010=arg[4]? arg[4][39] : 0;
  a100=(-a010);
  a001=casadi_fmax(a001,a100);
  a001=casadi_fmin(a001,a010);
  if (res[1]!=0) res[1][10]=a001;
  a109=(a012*a109);
  a069=(a012*a069);
  a104=(a012*a104);
  a069=(a069+a104);
  a109=(a109-a069);
  a012=(a012*a000);
  a109=(a109+a012);
  a109=(a109*a023);
  a061=(a061-a109);
  a016=(a016*a052);
  a052=(-a016);
  a052=(a061<a052);
  a016=(a016<a061);
  a061=casadi_fmin(a073,a015);
  a061=(a016?a061:0);
  a016=(!a016);
  a016=(a016?a073:0);
  a061=(a061+a016);
  a016=casadi_fmax(a061,a015);
  a016=(a052?a016:0);
  a052=(!a052);
  a052=(a052?a061:0);
  a016=(a016+a052);
  a037=(a016*a037);
  a037=casadi_sq(a037);
  a030=(a030-a037);
  a015=casadi_fmax(a015,a030);
  a030=arg[4]? arg[4][34] : 0;
  a105=(a105*a030);
  a015=(a015*a105);
  a015=(a015*a016);
  a015=(a015*a013);
  a088=(a088+a015);
  a015=arg[4]? arg[4][40] : 0;
  a013=(-a015);
  a088=casadi_fmax(a088,a013);
  a088=casadi_fmin(a088,a015);
  if (res[1]!=0) res[1][11]=a088;
  if (res[1]!=0) res[1][12]=a087;
  if (res[1]!=0) res[1][13]=a079;
  if (res[1]!=0) res[1][14]=a075;
  if (res[1]!=0) res[1][15]=a077;
  if (res[1]!=0) res[1][16]=a081;
  if (res[1]!=0) res[1][17]=a085;
  if (res[1]!=0) res[1][18]=a011;
  return 0;
}

int iris_gazebo_paper_px4_kernel_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_controller_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, const casadi_real* i3, const casadi_real* i4, const casadi_real* i5, const casadi_real* i6, casadi_real* o0, casadi_real* o1, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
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

int iris_gazebo_paper_px4_kernel_controller_checkout(void) {
  return 0;
}

void iris_gazebo_paper_px4_kernel_controller_release(int mem) {
}

void iris_gazebo_paper_px4_kernel_controller_incref(void) {
}

void iris_gazebo_paper_px4_kernel_controller_decref(void) {
}

casadi_int iris_gazebo_paper_px4_kernel_controller_n_in(void) { return 7;}

casadi_int iris_gazebo_paper_px4_kernel_controller_n_out(void) { return 2;}

casadi_real iris_gazebo_paper_px4_kernel_controller_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_controller_name_in(casadi_int i) {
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

const char* iris_gazebo_paper_px4_kernel_controller_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    case 1: return "o1";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_controller_sparsity_in(casadi_int i) {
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

const casadi_int* iris_gazebo_paper_px4_kernel_controller_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_px4_kernel_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_px4_kernel_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_px4_kernel_controller_reciprocals:(i0[36],i1[45])->(o0[19]) */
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
  a00=arg[0]? arg[0][25] : 0;
  a00=(1./a00);
  if (res[0]!=0) res[0][17]=a00;
  a00=1.4323944878270581e-01;
  if (res[0]!=0) res[0][18]=a00;
  return 0;
}

int iris_gazebo_paper_px4_kernel_controller_reciprocals(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_controller_reciprocals_unrolled(const casadi_real* i0, const casadi_real* i1, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  res[0] = o0;
  return casadi_f1(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_controller_reciprocals_checkout(void) {
  return 0;
}

void iris_gazebo_paper_px4_kernel_controller_reciprocals_release(int mem) {
}

void iris_gazebo_paper_px4_kernel_controller_reciprocals_incref(void) {
}

void iris_gazebo_paper_px4_kernel_controller_reciprocals_decref(void) {
}

casadi_int iris_gazebo_paper_px4_kernel_controller_reciprocals_n_in(void) { return 2;}

casadi_int iris_gazebo_paper_px4_kernel_controller_reciprocals_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_px4_kernel_controller_reciprocals_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_controller_reciprocals_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_controller_reciprocals_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_controller_reciprocals_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_controller_reciprocals_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

int iris_gazebo_paper_px4_kernel_controller_reciprocals_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_px4_kernel_controller_reciprocals_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_px4_kernel_ground:(x[17])->(x_ground[17]) */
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
  return 0;
}

int iris_gazebo_paper_px4_kernel_ground(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_ground_unrolled(const casadi_real* x, casadi_real* x_ground, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = x;
  res[0] = x_ground;
  return casadi_f2(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_ground_checkout(void) {
  return 0;
}

void iris_gazebo_paper_px4_kernel_ground_release(int mem) {
}

void iris_gazebo_paper_px4_kernel_ground_incref(void) {
}

void iris_gazebo_paper_px4_kernel_ground_decref(void) {
}

casadi_int iris_gazebo_paper_px4_kernel_ground_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_px4_kernel_ground_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_px4_kernel_ground_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_ground_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_ground_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x_ground";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_ground_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_ground_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

int iris_gazebo_paper_px4_kernel_ground_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_px4_kernel_ground_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_px4_kernel_dynamics_setup:(i0[36])->(o0[13]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][30] : 0;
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
  a03=arg[0]? arg[0][29] : 0;
  a03=(1./a03);
  if (res[0]!=0) res[0][8]=a03;
  a01=(1./a01);
  if (res[0]!=0) res[0][9]=a01;
  a08=(1./a08);
  if (res[0]!=0) res[0][10]=a08;
  a08=arg[0]? arg[0][28] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][11]=a08;
  a08=arg[0]? arg[0][27] : 0;
  a08=(1./a08);
  if (res[0]!=0) res[0][12]=a08;
  return 0;
}

int iris_gazebo_paper_px4_kernel_dynamics_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_dynamics_setup_unrolled(const casadi_real* i0, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  res[0] = o0;
  return casadi_f3(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_dynamics_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_px4_kernel_dynamics_setup_release(int mem) {
}

void iris_gazebo_paper_px4_kernel_dynamics_setup_incref(void) {
}

void iris_gazebo_paper_px4_kernel_dynamics_setup_decref(void) {
}

casadi_int iris_gazebo_paper_px4_kernel_dynamics_setup_n_in(void) { return 1;}

casadi_int iris_gazebo_paper_px4_kernel_dynamics_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_px4_kernel_dynamics_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_dynamics_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_dynamics_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_dynamics_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_dynamics_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

int iris_gazebo_paper_px4_kernel_dynamics_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_px4_kernel_dynamics_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* iris_gazebo_paper_px4_kernel_controller_setup:(i0[36],i1[45],i2)->(o0[121]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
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
  a08=(a08/a09);
  a10=casadi_sq(a08);
  a01=(a01+a10);
  a01=sqrt(a01);
  a10=(1./a01);
  a11=arg[0]? arg[0][14] : 0;
  a12=(a02/a01);
  a13=(a11*a12);
  a13=(a10+a13);
  a14=arg[0]? arg[0][10] : 0;
  a15=(a07/a01);
  a16=(a14*a15);
  a13=(a13+a16);
  a16=(a08/a01);
  a17=(a08*a16);
  a13=(a13-a17);
  a18=(a13/a01);
  a18=(a06-a18);
  a19=arg[0]? arg[0][12] : 0;
  a20=(a19*a12);
  a20=(a10+a20);
  a21=arg[0]? arg[0][8] : 0;
  a22=(a21*a15);
  a20=(a20+a22);
  a20=(a20+a17);
  a22=(a20/a01);
  a22=(a06-a22);
  a23=casadi_sq(a22);
  a24=(a20*a12);
  a24=(a19-a24);
  a25=casadi_sq(a24);
  a23=(a23+a25);
  a25=(a20*a15);
  a25=(a25-a21);
  a26=casadi_sq(a25);
  a23=(a23+a26);
  a26=(a20*a16);
  a26=(a26-a08);
  a27=casadi_sq(a26);
  a23=(a23+a27);
  a23=sqrt(a23);
  a22=(a22/a23);
  a27=(a18*a22);
  a28=(a13*a12);
  a28=(a11-a28);
  a24=(a24/a23);
  a29=(a28*a24);
  a27=(a27+a29);
  a29=(a13*a15);
  a29=(a29-a14);
  a25=(a25/a23);
  a30=(a29*a25);
  a27=(a27+a30);
  a30=(a13*a16);
  a30=(a08+a30);
  a26=(a26/a23);
  a31=(a30*a26);
  a27=(a27+a31);
  a31=(a27*a22);
  a18=(a18-a31);
  a31=arg[0]? arg[0][13] : 0;
  a32=(a31*a12);
  a32=(a10+a32);
  a33=arg[0]? arg[0][9] : 0;
  a34=(a33*a15);
  a32=(a32+a34);
  a32=(a32-a17);
  a17=(a32/a01);
  a17=(a06-a17);
  a34=(a17*a22);
  a35=(a32*a12);
  a35=(a31-a35);
  a36=(a35*a24);
  a34=(a34+a36);
  a36=(a32*a15);
  a36=(a36-a33);
  a37=(a36*a25);
  a34=(a34+a37);
  a37=(a32*a16);
  a08=(a08+a37);
  a37=(a08*a26);
  a34=(a34+a37);
  a37=(a34*a22);
  a17=(a17-a37);
  a37=casadi_sq(a17);
  a38=(a34*a24);
  a35=(a35-a38);
  a38=casadi_sq(a35);
  a37=(a37+a38);
  a38=(a34*a25);
  a36=(a36-a38);
  a38=casadi_sq(a36);
  a37=(a37+a38);
  a38=(a34*a26);
  a08=(a08-a38);
  a38=casadi_sq(a08);
  a37=(a37+a38);
  a37=sqrt(a37);
  a17=(a17/a37);
  a38=(a18*a17);
  a39=(a27*a24);
  a28=(a28-a39);
  a35=(a35/a37);
  a39=(a28*a35);
  a38=(a38+a39);
  a39=(a27*a25);
  a29=(a29-a39);
  a36=(a36/a37);
  a39=(a29*a36);
  a38=(a38+a39);
  a39=(a27*a26);
  a30=(a30-a39);
  a08=(a08/a37);
  a39=(a30*a08);
  a38=(a38+a39);
  a39=(a38*a17);
  a18=(a18-a39);
  a39=casadi_sq(a18);
  a40=(a38*a35);
  a28=(a28-a40);
  a40=casadi_sq(a28);
  a39=(a39+a40);
  a40=(a38*a36);
  a29=(a29-a40);
  a40=casadi_sq(a29);
  a39=(a39+a40);
  a40=(a38*a08);
  a30=(a30-a40);
  a40=casadi_sq(a30);
  a39=(a39+a40);
  a39=sqrt(a39);
  a18=(a18/a39);
  a18=(a18/a39);
  a40=(a13*a18);
  a10=(a10-a40);
  a40=(a38*a18);
  a17=(a17-a40);
  a17=(a17/a37);
  a40=(a32*a17);
  a10=(a10-a40);
  a40=(a27*a18);
  a22=(a22-a40);
  a40=(a34*a17);
  a22=(a22-a40);
  a22=(a22/a23);
  a40=(a20*a22);
  a10=(a10-a40);
  a10=(a10/a01);
  if (res[0]!=0) res[0][7]=a10;
  a40=arg[1]? arg[1][20] : 0;
  a40=(-a40);
  if (res[0]!=0) res[0][8]=a40;
  a40=arg[1]? arg[1][42] : 0;
  a41=(a00<a40);
  a40=casadi_fmax(a40,a05);
  a40=(a04*a40);
  a40=(1./a40);
  a40=(a03+a40);
  a40=(a03/a40);
  a40=(a41?a40:0);
  a41=(!a41);
  a41=(a41?a06:0);
  a40=(a40+a41);
  if (res[0]!=0) res[0][9]=a40;
  a40=arg[1]? arg[1][44] : 0;
  a28=(a28/a39);
  a41=(a28/a39);
  a42=(a13*a41);
  a42=(a12-a42);
  a43=(a38*a41);
  a43=(a35-a43);
  a43=(a43/a37);
  a44=(a32*a43);
  a42=(a42-a44);
  a44=(a27*a41);
  a44=(a24-a44);
  a45=(a34*a43);
  a44=(a44-a45);
  a44=(a44/a23);
  a45=(a20*a44);
  a42=(a42-a45);
  a42=(a42/a01);
  a45=casadi_sq(a42);
  a46=casadi_sq(a44);
  a45=(a45+a46);
  a46=casadi_sq(a43);
  a45=(a45+a46);
  a46=casadi_sq(a41);
  a45=(a45+a46);
  a46=1.0000000000000000e-03;
  a42=casadi_fabs(a42);
  a44=casadi_fabs(a44);
  a47=casadi_fmax(a42,a44);
  a43=casadi_fabs(a43);
  a47=casadi_fmax(a47,a43);
  a41=casadi_fabs(a41);
  a47=casadi_fmax(a47,a41);
  a47=(a46*a47);
  a42=(a47<a42);
  a42=(a42?a06:0);
  a44=(a47<a44);
  a44=(a44?a06:0);
  a42=(a42+a44);
  a43=(a47<a43);
  a43=(a43?a06:0);
  a42=(a42+a43);
  a47=(a47<a41);
  a47=(a47?a06:0);
  a42=(a42+a47);
  a47=2.;
  a42=(a42/a47);
  a45=(a45/a42);
  a45=sqrt(a45);
  a45=(a40/a45);
  if (res[0]!=0) res[0][10]=a45;
  if (res[0]!=0) res[0][11]=a12;
  a12=arg[1]? arg[1][21] : 0;
  a12=(-a12);
  if (res[0]!=0) res[0][12]=a12;
  a29=(a29/a39);
  a12=(a29/a39);
  a42=(a13*a12);
  a42=(a15+a42);
  a41=(a38*a12);
  a41=(a36-a41);
  a41=(a41/a37);
  a43=(a32*a41);
  a42=(a42+a43);
  a43=(a27*a12);
  a43=(a25-a43);
  a44=(a34*a41);
  a43=(a43-a44);
  a43=(a43/a23);
  a44=(a20*a43);
  a42=(a42+a44);
  a42=(a42/a01);
  a44=casadi_sq(a42);
  a48=casadi_sq(a43);
  a44=(a44+a48);
  a48=casadi_sq(a41);
  a44=(a44+a48);
  a48=casadi_sq(a12);
  a44=(a44+a48);
  a42=casadi_fabs(a42);
  a43=casadi_fabs(a43);
  a48=casadi_fmax(a42,a43);
  a41=casadi_fabs(a41);
  a48=casadi_fmax(a48,a41);
  a12=casadi_fabs(a12);
  a48=casadi_fmax(a48,a12);
  a46=(a46*a48);
  a42=(a46<a42);
  a42=(a42?a06:0);
  a43=(a46<a43);
  a43=(a43?a06:0);
  a42=(a42+a43);
  a41=(a46<a41);
  a41=(a41?a06:0);
  a42=(a42+a41);
  a46=(a46<a12);
  a46=(a46?a06:0);
  a42=(a42+a46);
  a42=(a42/a47);
  a44=(a44/a42);
  a44=sqrt(a44);
  a44=(a40/a44);
  if (res[0]!=0) res[0][13]=a44;
  if (res[0]!=0) res[0][14]=a15;
  if (res[0]!=0) res[0][15]=a28;
  if (res[0]!=0) res[0][16]=a29;
  if (res[0]!=0) res[0][17]=a39;
  if (res[0]!=0) res[0][18]=a13;
  if (res[0]!=0) res[0][19]=a35;
  if (res[0]!=0) res[0][20]=a36;
  if (res[0]!=0) res[0][21]=a38;
  if (res[0]!=0) res[0][22]=a37;
  if (res[0]!=0) res[0][23]=a32;
  if (res[0]!=0) res[0][24]=a24;
  if (res[0]!=0) res[0][25]=a25;
  if (res[0]!=0) res[0][26]=a27;
  if (res[0]!=0) res[0][27]=a34;
  if (res[0]!=0) res[0][28]=a23;
  if (res[0]!=0) res[0][29]=a20;
  if (res[0]!=0) res[0][30]=a01;
  a25=9.9999999999999998e-13;
  a24=casadi_fmax(a10,a25);
  if (res[0]!=0) res[0][31]=a24;
  a36=casadi_fmax(a22,a25);
  if (res[0]!=0) res[0][32]=a36;
  a35=casadi_fmax(a17,a25);
  if (res[0]!=0) res[0][33]=a35;
  a29=casadi_fmax(a18,a25);
  if (res[0]!=0) res[0][34]=a29;
  a28=(a24/a40);
  if (res[0]!=0) res[0][35]=a28;
  a28=(a36/a40);
  if (res[0]!=0) res[0][36]=a28;
  a28=(a35/a40);
  if (res[0]!=0) res[0][37]=a28;
  a28=(a29/a40);
  if (res[0]!=0) res[0][38]=a28;
  a28=casadi_fabs(a10);
  a28=(a25<a28);
  if (res[0]!=0) res[0][39]=a28;
  a15=(a00<a10);
  a42=(!a15);
  a46=(a40/a10);
  a46=(a28?a46:0);
  a42=(a42?a46:0);
  a42=(a28?a42:0);
  a12=(!a28);
  a41=-1.0000000000000000e+30;
  a43=(a12?a41:0);
  a42=(a42+a43);
  if (res[0]!=0) res[0][40]=a42;
  if (res[0]!=0) res[0][41]=a22;
  a42=casadi_fabs(a22);
  a42=(a25<a42);
  if (res[0]!=0) res[0][42]=a42;
  a43=(a00<a22);
  a48=(!a43);
  a49=(a40/a22);
  a49=(a42?a49:0);
  a48=(a48?a49:0);
  a48=(a42?a48:0);
  a50=(!a42);
  a51=(a50?a41:0);
  a48=(a48+a51);
  if (res[0]!=0) res[0][43]=a48;
  if (res[0]!=0) res[0][44]=a17;
  a48=casadi_fabs(a17);
  a48=(a25<a48);
  if (res[0]!=0) res[0][45]=a48;
  a51=(a00<a17);
  a52=(!a51);
  a53=(a40/a17);
  a53=(a48?a53:0);
  a52=(a52?a53:0);
  a52=(a48?a52:0);
  a54=(!a48);
  a55=(a54?a41:0);
  a52=(a52+a55);
  if (res[0]!=0) res[0][46]=a52;
  if (res[0]!=0) res[0][47]=a18;
  a52=casadi_fabs(a18);
  a52=(a25<a52);
  if (res[0]!=0) res[0][48]=a52;
  a55=(a00<a18);
  a56=(!a55);
  a57=(a40/a18);
  a57=(a52?a57:0);
  a56=(a56?a57:0);
  a56=(a52?a56:0);
  a58=(!a52);
  a59=(a58?a41:0);
  a56=(a56+a59);
  if (res[0]!=0) res[0][49]=a56;
  a15=(a15?a46:0);
  a28=(a28?a15:0);
  a15=1.0000000000000000e+30;
  a12=(a12?a15:0);
  a28=(a28+a12);
  if (res[0]!=0) res[0][50]=a28;
  a43=(a43?a49:0);
  a42=(a42?a43:0);
  a50=(a50?a15:0);
  a42=(a42+a50);
  if (res[0]!=0) res[0][51]=a42;
  a51=(a51?a53:0);
  a48=(a48?a51:0);
  a54=(a54?a15:0);
  a48=(a48+a54);
  if (res[0]!=0) res[0][52]=a48;
  a55=(a55?a57:0);
  a52=(a52?a55:0);
  a58=(a58?a15:0);
  a52=(a52+a58);
  if (res[0]!=0) res[0][53]=a52;
  a52=1.0000000000000000e-04;
  a58=arg[1]? arg[1][19] : 0;
  a55=(a52<a58);
  a57=arg[1]? arg[1][18] : 0;
  a58=casadi_fmax(a58,a52);
  a58=(a57/a58);
  a58=(a55?a58:0);
  a55=(!a55);
  a55=(a55?a57:0);
  a58=(a58+a55);
  if (res[0]!=0) res[0][54]=a58;
  a58=arg[1]? arg[1][22] : 0;
  a58=(-a58);
  if (res[0]!=0) res[0][55]=a58;
  a58=arg[1]? arg[1][41] : 0;
  a55=(a00<a58);
  a58=casadi_fmax(a58,a05);
  a04=(a04*a58);
  a04=(1./a04);
  a04=(a03+a04);
  a04=(a03/a04);
  a04=(a55?a04:0);
  a55=(!a55);
  a55=(a55?a06:0);
  a04=(a04+a55);
  if (res[0]!=0) res[0][56]=a04;
  a30=(a30/a39);
  a30=(a30/a39);
  a13=(a13*a30);
  a16=(a16+a13);
  a38=(a38*a30);
  a08=(a08-a38);
  a08=(a08/a37);
  a32=(a32*a08);
  a16=(a16+a32);
  a27=(a27*a30);
  a26=(a26-a27);
  a34=(a34*a08);
  a26=(a26-a34);
  a26=(a26/a23);
  a20=(a20*a26);
  a16=(a16+a20);
  a16=(a16/a01);
  a20=casadi_fabs(a16);
  a34=casadi_fabs(a26);
  a27=casadi_fmax(a20,a34);
  a32=casadi_fabs(a08);
  a27=casadi_fmax(a27,a32);
  a38=casadi_fabs(a30);
  a27=casadi_fmax(a27,a38);
  a27=(a40/a27);
  if (res[0]!=0) res[0][57]=a27;
  a13=(-a27);
  if (res[0]!=0) res[0][58]=a13;
  if (res[0]!=0) res[0][59]=a16;
  a20=(a25<a20);
  if (res[0]!=0) res[0][60]=a20;
  a13=(-a16);
  a13=(a00<a13);
  a04=(!a13);
  a55=(a40/a16);
  a55=(-a55);
  a55=(a20?a55:0);
  a04=(a04?a55:0);
  a04=(a20?a04:0);
  a06=(!a20);
  a58=(a06?a41:0);
  a04=(a04+a58);
  if (res[0]!=0) res[0][61]=a04;
  if (res[0]!=0) res[0][62]=a26;
  a34=(a25<a34);
  if (res[0]!=0) res[0][63]=a34;
  a04=(a00<a26);
  a58=(!a04);
  a57=(a40/a26);
  a57=(a34?a57:0);
  a58=(a58?a57:0);
  a58=(a34?a58:0);
  a52=(!a34);
  a48=(a52?a41:0);
  a58=(a58+a48);
  if (res[0]!=0) res[0][64]=a58;
  if (res[0]!=0) res[0][65]=a08;
  a32=(a25<a32);
  if (res[0]!=0) res[0][66]=a32;
  a58=(a00<a08);
  a48=(!a58);
  a54=(a40/a08);
  a54=(a32?a54:0);
  a48=(a48?a54:0);
  a48=(a32?a48:0);
  a51=(!a32);
  a53=(a51?a41:0);
  a48=(a48+a53);
  if (res[0]!=0) res[0][67]=a48;
  if (res[0]!=0) res[0][68]=a30;
  a25=(a25<a38);
  if (res[0]!=0) res[0][69]=a25;
  a00=(a00<a30);
  a38=(!a00);
  a40=(a40/a30);
  a40=(a25?a40:0);
  a38=(a38?a40:0);
  a38=(a25?a38:0);
  a48=(!a25);
  a41=(a48?a41:0);
  a38=(a38+a41);
  if (res[0]!=0) res[0][70]=a38;
  a13=(a13?a55:0);
  a20=(a20?a13:0);
  a06=(a06?a15:0);
  a20=(a20+a06);
  if (res[0]!=0) res[0][71]=a20;
  a04=(a04?a57:0);
  a34=(a34?a04:0);
  a52=(a52?a15:0);
  a34=(a34+a52);
  if (res[0]!=0) res[0][72]=a34;
  a58=(a58?a54:0);
  a32=(a32?a58:0);
  a51=(a51?a15:0);
  a32=(a32+a51);
  if (res[0]!=0) res[0][73]=a32;
  a00=(a00?a40:0);
  a25=(a25?a00:0);
  a48=(a48?a15:0);
  a25=(a25+a48);
  if (res[0]!=0) res[0][74]=a25;
  a25=sqrt(a09);
  if (res[0]!=0) res[0][75]=a25;
  a48=9.8066499999999994e+00;
  a15=arg[1]? arg[1][43] : 0;
  a48=(a48/a15);
  if (res[0]!=0) res[0][76]=a48;
  a48=arg[1]? arg[1][2] : 0;
  a47=(a47/a48);
  if (res[0]!=0) res[0][77]=a47;
  a02=(a09*a02);
  if (res[0]!=0) res[0][78]=a02;
  a19=(a09*a19);
  if (res[0]!=0) res[0][79]=a19;
  a31=(a09*a31);
  if (res[0]!=0) res[0][80]=a31;
  a11=(a09*a11);
  if (res[0]!=0) res[0][81]=a11;
  a45=(a05*a45);
  a11=(-a45);
  if (res[0]!=0) res[0][82]=a11;
  if (res[0]!=0) res[0][83]=a45;
  a45=arg[1]? arg[1][27] : 0;
  a11=arg[1]? arg[1][24] : 0;
  a45=(a45*a11);
  if (res[0]!=0) res[0][84]=a45;
  a45=arg[1]? arg[1][38] : 0;
  a45=(-a45);
  if (res[0]!=0) res[0][85]=a45;
  a07=(a09*a07);
  if (res[0]!=0) res[0][86]=a07;
  a21=(a09*a21);
  if (res[0]!=0) res[0][87]=a21;
  a33=(a09*a33);
  if (res[0]!=0) res[0][88]=a33;
  a14=(a09*a14);
  if (res[0]!=0) res[0][89]=a14;
  a44=(a05*a44);
  a14=(-a44);
  if (res[0]!=0) res[0][90]=a14;
  if (res[0]!=0) res[0][91]=a44;
  a44=arg[1]? arg[1][32] : 0;
  a14=arg[1]? arg[1][29] : 0;
  a44=(a44*a14);
  if (res[0]!=0) res[0][92]=a44;
  a44=arg[1]? arg[1][39] : 0;
  a44=(-a44);
  if (res[0]!=0) res[0][93]=a44;
  a05=(a05*a27);
  a27=(-a05);
  if (res[0]!=0) res[0][94]=a27;
  if (res[0]!=0) res[0][95]=a05;
  a05=arg[1]? arg[1][37] : 0;
  a27=arg[1]? arg[1][34] : 0;
  a05=(a05*a27);
  if (res[0]!=0) res[0][96]=a05;
  a05=arg[1]? arg[1][40] : 0;
  a05=(-a05);
  if (res[0]!=0) res[0][97]=a05;
  a03=(1./a03);
  if (res[0]!=0) res[0][98]=a03;
  a03=1.0197162129779283e-01;
  if (res[0]!=0) res[0][99]=a03;
  a03=5.0000000000000000e-01;
  if (res[0]!=0) res[0][100]=a03;
  a39=(1./a39);
  if (res[0]!=0) res[0][101]=a39;
  a37=(1./a37);
  if (res[0]!=0) res[0][102]=a37;
  a23=(1./a23);
  if (res[0]!=0) res[0][103]=a23;
  a01=(1./a01);
  if (res[0]!=0) res[0][104]=a01;
  a24=(1./a24);
  if (res[0]!=0) res[0][105]=a24;
  a36=(1./a36);
  if (res[0]!=0) res[0][106]=a36;
  a35=(1./a35);
  if (res[0]!=0) res[0][107]=a35;
  a29=(1./a29);
  if (res[0]!=0) res[0][108]=a29;
  a10=(1./a10);
  if (res[0]!=0) res[0][109]=a10;
  a22=(1./a22);
  if (res[0]!=0) res[0][110]=a22;
  a17=(1./a17);
  if (res[0]!=0) res[0][111]=a17;
  a18=(1./a18);
  if (res[0]!=0) res[0][112]=a18;
  a16=(1./a16);
  if (res[0]!=0) res[0][113]=a16;
  a26=(1./a26);
  if (res[0]!=0) res[0][114]=a26;
  a08=(1./a08);
  if (res[0]!=0) res[0][115]=a08;
  a30=(1./a30);
  if (res[0]!=0) res[0][116]=a30;
  a25=(1./a25);
  if (res[0]!=0) res[0][117]=a25;
  a25=arg[0]? arg[0][25] : 0;
  a25=(1./a25);
  if (res[0]!=0) res[0][118]=a25;
  a09=(1./a09);
  if (res[0]!=0) res[0][119]=a09;
  a09=1.4323944878270581e-01;
  if (res[0]!=0) res[0][120]=a09;
  return 0;
}

int iris_gazebo_paper_px4_kernel_controller_setup(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_controller_setup_unrolled(const casadi_real* i0, const casadi_real* i1, const casadi_real* i2, casadi_real* o0, const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  arg[0] = i0;
  arg[1] = i1;
  arg[2] = i2;
  res[0] = o0;
  return casadi_f4(arg, res, iw, w, mem);
}

int iris_gazebo_paper_px4_kernel_controller_setup_checkout(void) {
  return 0;
}

void iris_gazebo_paper_px4_kernel_controller_setup_release(int mem) {
}

void iris_gazebo_paper_px4_kernel_controller_setup_incref(void) {
}

void iris_gazebo_paper_px4_kernel_controller_setup_decref(void) {
}

casadi_int iris_gazebo_paper_px4_kernel_controller_setup_n_in(void) { return 3;}

casadi_int iris_gazebo_paper_px4_kernel_controller_setup_n_out(void) { return 1;}

casadi_real iris_gazebo_paper_px4_kernel_controller_setup_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_controller_setup_name_in(casadi_int i) {
  switch (i) {
    case 0: return "i0";
    case 1: return "i1";
    case 2: return "i2";
    default: return 0;
  }
}

const char* iris_gazebo_paper_px4_kernel_controller_setup_name_out(casadi_int i) {
  switch (i) {
    case 0: return "o0";
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_controller_setup_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

const casadi_int* iris_gazebo_paper_px4_kernel_controller_setup_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

int iris_gazebo_paper_px4_kernel_controller_setup_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

int iris_gazebo_paper_px4_kernel_controller_setup_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


