/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) slopesim_arm__ ## ID
#endif

#include <math.h>

/* One precision knob for the whole library: SLOPESIM_REAL (slopesim.h) sets
 * casadi_real here too, so the two files cannot disagree. */
#if defined(SLOPESIM_REAL) && !defined(casadi_real)
#define casadi_real SLOPESIM_REAL
#endif
#ifndef casadi_real
#define casadi_real double
#endif

/* sin/cos in the build's precision: sinf/cosf when casadi_real is float (`make lib
 * PRECISION=float`), so a float build calls no double libm function.  Chosen by the
 * preprocessor, not by <tgmath.h>: GCC's <tgmath.h> needs the long double complex functions
 * (csinl, ...), which newlib (arm-none-eabi) does not declare. */
#define SLOPESIM_ARM_PRECISION_float 1
#define SLOPESIM_ARM_PRECISION_double 2
#define SLOPESIM_ARM_CAT_(a, b) a##b
#define SLOPESIM_ARM_CAT(a, b) SLOPESIM_ARM_CAT_(a, b)
#if SLOPESIM_ARM_CAT(SLOPESIM_ARM_PRECISION_, casadi_real) == 1
#define slopesim_arm_sin sinf
#define slopesim_arm_cos cosf
#elif SLOPESIM_ARM_CAT(SLOPESIM_ARM_PRECISION_, casadi_real) == 2
#define slopesim_arm_sin sin
#define slopesim_arm_cos cos
#else
#error "slopesim: casadi_real (SLOPESIM_REAL) must be float or double"
#endif

#ifndef casadi_int
#define casadi_int int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f14 CASADI_PREFIX(f14)
#define casadi_f15 CASADI_PREFIX(f15)
#define casadi_f16 CASADI_PREFIX(f16)
#define casadi_f17 CASADI_PREFIX(f17)
#define casadi_f18 CASADI_PREFIX(f18)
#define casadi_f19 CASADI_PREFIX(f19)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f20 CASADI_PREFIX(f20)
#define casadi_f21 CASADI_PREFIX(f21)
#define casadi_f22 CASADI_PREFIX(f22)
#define casadi_f23 CASADI_PREFIX(f23)
#define casadi_f24 CASADI_PREFIX(f24)
#define casadi_f25 CASADI_PREFIX(f25)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s11 CASADI_PREFIX(s11)
#define casadi_s12 CASADI_PREFIX(s12)
#define casadi_s13 CASADI_PREFIX(s13)
#define casadi_s14 CASADI_PREFIX(s14)
#define casadi_s15 CASADI_PREFIX(s15)
#define casadi_s16 CASADI_PREFIX(s16)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sq CASADI_PREFIX(sq)

/* its own prototypes (-Wmissing-prototypes); tests/c/double_api.h compiles a
 * static copy of this file and skips them */
#ifndef SLOPESIM_ARM_STATIC_COPY
#include "slopesim_arm.h"
#endif

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

static casadi_real casadi_sq(casadi_real x) { return x*x;}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void slopesim_arm__casadi_version(int* major, int* minor, int* patch) { (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int slopesim_arm__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int slopesim_arm__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {3, 1, 1};
static const casadi_int casadi_s1[3] = {17, 1, 1};
static const casadi_int casadi_s2[3] = {3, 3, 1};
static const casadi_int casadi_s3[3] = {2, 1, 1};
static const casadi_int casadi_s4[3] = {2, 3, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {3, 12, 1};
static const casadi_int casadi_s7[3] = {3, 9, 1};
static const casadi_int casadi_s8[3] = {3, 6, 1};
static const casadi_int casadi_s9[3] = {1, 12, 1};
static const casadi_int casadi_s10[3] = {12, 1, 1};
static const casadi_int casadi_s11[3] = {9, 1, 1};
static const casadi_int casadi_s12[3] = {4, 1, 1};
static const casadi_int casadi_s13[3] = {10, 1, 1};
static const casadi_int casadi_s14[3] = {4, 4, 1};
static const casadi_int casadi_s15[3] = {3, 4, 1};
static const casadi_int casadi_s16[3] = {3, 16, 1};

/* slopesim_cg_gravity_torque:(q[3],p[17],g_s[3])->(G[3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[1][6];
  a01=arg[1][1];
  a02=arg[1][2];
  a03=(a01+a02);
  a00=(a00*a03);
  a03=arg[1][3];
  a04=arg[1][0];
  a03=(a03*a04);
  a00=(a00+a03);
  a03=arg[0][0];
  a05=slopesim_arm_sin(a03);
  a06=arg[2][0];
  a07=(a05*a06);
  a08=slopesim_arm_cos(a03);
  a09=arg[2][2];
  a10=(a08*a09);
  a07=(a07-a10);
  a00=(a00*a07);
  a07=arg[1][14];
  a07=(a07*a04);
  a08=(a08*a06);
  a05=(a05*a09);
  a08=(a08+a05);
  a07=(a07*a08);
  a00=(a00+a07);
  a07=arg[1][7];
  a07=(a07*a02);
  a08=arg[1][4];
  a08=(a08*a01);
  a07=(a07+a08);
  a08=arg[0][1];
  a03=(a03+a08);
  a08=slopesim_arm_sin(a03);
  a05=(a08*a06);
  a04=slopesim_arm_cos(a03);
  a10=(a04*a09);
  a05=(a05-a10);
  a07=(a07*a05);
  a05=arg[1][15];
  a05=(a05*a01);
  a04=(a04*a06);
  a08=(a08*a09);
  a04=(a04+a08);
  a05=(a05*a04);
  a07=(a07+a05);
  a05=arg[1][5];
  a05=(a05*a02);
  a04=arg[0][2];
  a03=(a03+a04);
  a04=slopesim_arm_sin(a03);
  a08=(a04*a06);
  a03=slopesim_arm_cos(a03);
  a01=(a03*a09);
  a08=(a08-a01);
  a05=(a05*a08);
  a08=arg[1][16];
  a08=(a08*a02);
  a03=(a03*a06);
  a04=(a04*a09);
  a03=(a03+a04);
  a08=(a08*a03);
  a05=(a05+a08);
  a07=(a07+a05);
  a00=(a00+a07);
  res[0][0]=a00;
  res[0][1]=a07;
  res[0][2]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_torque_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_torque_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_gravity_torque_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_torque_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    case 2: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_torque_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "G";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_torque_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_torque_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_inertia_matrix:(q[3],p[17])->(D[3x3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[1][9];
  a01=arg[1][6];
  a02=arg[1][1];
  a03=arg[1][2];
  a04=(a02+a03);
  a04=(a01*a04);
  a04=(a01*a04);
  a00=(a00+a04);
  a04=arg[1][3];
  a05=arg[1][0];
  a06=(a04*a05);
  a06=(a06*a04);
  a00=(a00+a06);
  a06=arg[1][14];
  a06=casadi_sq(a06);
  a05=(a05*a06);
  a00=(a00+a05);
  a05=arg[0][0];
  a06=slopesim_arm_cos(a05);
  a04=arg[0][1];
  a04=(a05+a04);
  a07=slopesim_arm_cos(a04);
  a08=(a06*a07);
  a05=slopesim_arm_sin(a05);
  a09=slopesim_arm_sin(a04);
  a10=(a05*a09);
  a08=(a08+a10);
  a08=(a08*a01);
  a10=arg[1][7];
  a11=(a10*a03);
  a12=arg[1][4];
  a13=(a12*a02);
  a14=(a11+a13);
  a08=(a08*a14);
  a14=(a09*a06);
  a15=(a07*a05);
  a14=(a14-a15);
  a14=(a01*a14);
  a15=arg[1][15];
  a14=(a14*a15);
  a14=(a14*a02);
  a08=(a08-a14);
  a14=arg[0][2];
  a04=(a04+a14);
  a14=slopesim_arm_cos(a04);
  a16=(a06*a14);
  a04=slopesim_arm_sin(a04);
  a17=(a05*a04);
  a16=(a16+a17);
  a16=(a16*a01);
  a17=arg[1][5];
  a18=(a17*a03);
  a16=(a16*a18);
  a06=(a04*a06);
  a05=(a14*a05);
  a06=(a06-a05);
  a01=(a01*a06);
  a06=arg[1][16];
  a01=(a01*a06);
  a01=(a01*a03);
  a16=(a16-a01);
  a01=(a08+a16);
  a00=(a00+a01);
  a01=arg[1][10];
  a05=(a10*a11);
  a01=(a01+a05);
  a13=(a13*a12);
  a01=(a01+a13);
  a15=casadi_sq(a15);
  a02=(a02*a15);
  a01=(a01+a02);
  a02=(a07*a14);
  a15=(a09*a04);
  a02=(a02+a15);
  a02=(a02*a10);
  a02=(a02*a18);
  a04=(a04*a07);
  a14=(a14*a09);
  a04=(a04-a14);
  a04=(a04*a11);
  a04=(a04*a06);
  a02=(a02-a04);
  a01=(a01+a02);
  a08=(a08+a01);
  a04=arg[1][11];
  a18=(a18*a17);
  a04=(a04+a18);
  a06=casadi_sq(a06);
  a03=(a03*a06);
  a04=(a04+a03);
  a02=(a02+a04);
  a16=(a16+a02);
  a08=(a08+a16);
  a00=(a00+a08);
  res[0][0]=a00;
  res[0][1]=a08;
  res[0][2]=a16;
  res[0][3]=a08;
  a01=(a01+a02);
  res[0][4]=a01;
  res[0][5]=a02;
  res[0][6]=a16;
  res[0][7]=a02;
  res[0][8]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertia_matrix(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertia_matrix_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_inertia_matrix_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_inertia_matrix_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_inertia_matrix_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_inertia_matrix_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_inertia_matrix_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_inertia_matrix_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_inertia_matrix_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_inertia_matrix_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "D";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_inertia_matrix_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_inertia_matrix_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertia_matrix_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertia_matrix_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_coriolis_vector:(q[3],qd[3],p[17])->(h[3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[1][0];
  a01=casadi_sq(a00);
  a02=arg[2][6];
  a03=(a01*a02);
  a04=arg[0][0];
  a05=arg[0][1];
  a05=(a04+a05);
  a06=slopesim_arm_sin(a05);
  a07=slopesim_arm_cos(a04);
  a08=(a06*a07);
  a09=slopesim_arm_cos(a05);
  a04=slopesim_arm_sin(a04);
  a10=(a09*a04);
  a08=(a08-a10);
  a10=arg[2][7];
  a11=arg[2][2];
  a12=(a10*a11);
  a13=arg[2][4];
  a14=arg[2][1];
  a13=(a13*a14);
  a13=(a12+a13);
  a08=(a08*a13);
  a13=(a03*a08);
  a15=(a07*a09);
  a16=(a04*a06);
  a15=(a15+a16);
  a16=arg[2][15];
  a15=(a15*a16);
  a15=(a15*a14);
  a14=(a03*a15);
  a13=(a13+a14);
  a14=arg[0][2];
  a05=(a05+a14);
  a14=slopesim_arm_cos(a05);
  a16=(a09*a14);
  a05=slopesim_arm_sin(a05);
  a17=(a06*a05);
  a16=(a16+a17);
  a16=(a16*a12);
  a12=arg[1][1];
  a00=(a00+a12);
  a12=arg[1][2];
  a12=(a00+a12);
  a12=casadi_sq(a12);
  a17=arg[2][16];
  a18=(a12*a17);
  a19=(a16*a18);
  a13=(a13-a19);
  a09=(a05*a09);
  a06=(a14*a06);
  a09=(a09-a06);
  a10=(a10*a09);
  a09=arg[2][5];
  a09=(a09*a11);
  a12=(a12*a09);
  a06=(a10*a12);
  a13=(a13-a06);
  a00=casadi_sq(a00);
  a16=(a00*a16);
  a16=(a16*a17);
  a10=(a00*a10);
  a10=(a10*a09);
  a16=(a16+a10);
  a10=(a07*a14);
  a06=(a04*a05);
  a10=(a10+a06);
  a10=(a10*a11);
  a03=(a03*a10);
  a03=(a03*a17);
  a16=(a16+a03);
  a05=(a05*a07);
  a14=(a14*a04);
  a05=(a05-a14);
  a05=(a02*a05);
  a01=(a05*a01);
  a01=(a01*a09);
  a16=(a16+a01);
  a13=(a13+a16);
  a00=(a00*a02);
  a08=(a00*a08);
  a00=(a00*a15);
  a08=(a08+a00);
  a12=(a12*a05);
  a08=(a08+a12);
  a18=(a18*a10);
  a18=(a18*a02);
  a08=(a08+a18);
  a08=(a13-a08);
  res[0][0]=a08;
  res[0][1]=a13;
  res[0][2]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_vector(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_vector_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_coriolis_vector_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_coriolis_vector_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_coriolis_vector_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_coriolis_vector_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_coriolis_vector_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_coriolis_vector_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_coriolis_vector_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_coriolis_vector_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_coriolis_vector_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_coriolis_vector_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_vector_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_vector_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_coriolis_matrix:(q[3],qd[3],p[17])->(C[3x3]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[1][2];
  a01=arg[2][7];
  a02=arg[2][2];
  a03=(a01*a02);
  a04=arg[2][16];
  a05=(a03*a04);
  a06=arg[0][0];
  a07=arg[0][1];
  a07=(a06+a07);
  a08=slopesim_arm_cos(a07);
  a09=arg[0][2];
  a09=(a07+a09);
  a10=slopesim_arm_cos(a09);
  a11=(a08*a10);
  a07=slopesim_arm_sin(a07);
  a09=slopesim_arm_sin(a09);
  a12=(a07*a09);
  a11=(a11+a12);
  a12=(a05*a11);
  a13=arg[2][5];
  a03=(a03*a13);
  a14=(a09*a08);
  a15=(a10*a07);
  a14=(a14-a15);
  a15=(a03*a14);
  a12=(a12+a15);
  a12=(a00*a12);
  a15=arg[1][1];
  a16=arg[2][6];
  a17=arg[2][1];
  a17=(a16*a17);
  a18=arg[2][15];
  a18=(a17*a18);
  a19=slopesim_arm_cos(a06);
  a20=(a19*a08);
  a06=slopesim_arm_sin(a06);
  a21=(a06*a07);
  a20=(a20+a21);
  a21=(a18*a20);
  a16=(a16*a02);
  a01=(a16*a01);
  a02=arg[2][4];
  a17=(a17*a02);
  a01=(a01+a17);
  a07=(a07*a19);
  a08=(a08*a06);
  a07=(a07-a08);
  a08=(a01*a07);
  a08=(a21+a08);
  a08=(a15*a08);
  a08=(a12+a08);
  a04=(a16*a04);
  a17=(a04*a15);
  a02=(a04*a00);
  a17=(a17+a02);
  a02=(a19*a10);
  a22=(a06*a09);
  a02=(a02+a22);
  a22=(a17*a02);
  a08=(a08+a22);
  a16=(a16*a13);
  a13=(a16*a15);
  a22=(a16*a00);
  a13=(a13+a22);
  a09=(a09*a19);
  a10=(a10*a06);
  a09=(a09-a10);
  a10=(a13*a09);
  a08=(a08+a10);
  a08=(-a08);
  res[0][0]=a08;
  a08=arg[1][0];
  a10=(a04*a02);
  a06=(a16*a09);
  a10=(a10+a06);
  a21=(a21+a10);
  a06=(a01*a07);
  a21=(a21+a06);
  a21=(a08*a21);
  a21=(a21-a12);
  res[0][1]=a21;
  a21=(a05*a08);
  a06=(a05*a15);
  a21=(a21+a06);
  a06=(a21*a11);
  a19=(a03*a08);
  a22=(a03*a15);
  a19=(a19+a22);
  a22=(a19*a14);
  a06=(a06+a22);
  a10=(a10*a08);
  a10=(a06+a10);
  res[0][2]=a10;
  a04=(a04*a08);
  a17=(a17+a04);
  a02=(a02*a17);
  a16=(a16*a08);
  a13=(a13+a16);
  a09=(a09*a13);
  a02=(a02+a09);
  a09=(a02+a12);
  a13=(a18*a08);
  a18=(a18*a15);
  a13=(a13+a18);
  a20=(a20*a13);
  a09=(a09+a20);
  a08=(a01*a08);
  a01=(a01*a15);
  a08=(a08+a01);
  a07=(a07*a08);
  a09=(a09+a07);
  a09=(-a09);
  res[0][3]=a09;
  a12=(-a12);
  res[0][4]=a12;
  res[0][5]=a06;
  a05=(a05*a00);
  a21=(a21+a05);
  a11=(a11*a21);
  a03=(a03*a00);
  a19=(a19+a03);
  a14=(a14*a19);
  a11=(a11+a14);
  a02=(a02+a11);
  a02=(-a02);
  res[0][6]=a02;
  a11=(-a11);
  res[0][7]=a11;
  a11=((casadi_real)0.);
  res[0][8]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_matrix(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_matrix_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_coriolis_matrix_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_coriolis_matrix_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_coriolis_matrix_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_coriolis_matrix_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_coriolis_matrix_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_coriolis_matrix_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_coriolis_matrix_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_coriolis_matrix_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "C";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_coriolis_matrix_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_coriolis_matrix_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_matrix_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_coriolis_matrix_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_all_terms:(q[3],qd[3],p[17],g_s[3])->(D[3x3],h[3],G[3]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  a00=arg[2][9];
  a01=arg[2][6];
  a02=arg[2][1];
  a03=arg[2][2];
  a04=(a02+a03);
  a04=(a01*a04);
  a05=(a01*a04);
  a00=(a00+a05);
  a05=arg[2][3];
  a06=arg[2][0];
  a07=(a05*a06);
  a05=(a07*a05);
  a00=(a00+a05);
  a05=arg[2][14];
  a08=casadi_sq(a05);
  a08=(a06*a08);
  a00=(a00+a08);
  a08=arg[2][7];
  a09=(a08*a03);
  a10=arg[2][4];
  a11=(a10*a02);
  a12=(a09+a11);
  a13=(a01*a12);
  a14=arg[0][0];
  a15=slopesim_arm_cos(a14);
  a16=arg[0][1];
  a16=(a14+a16);
  a17=slopesim_arm_cos(a16);
  a18=(a15*a17);
  a14=slopesim_arm_sin(a14);
  a19=slopesim_arm_sin(a16);
  a20=(a14*a19);
  a18=(a18+a20);
  a20=(a13*a18);
  a21=arg[2][15];
  a22=(a21*a02);
  a23=(a22*a01);
  a24=(a19*a15);
  a25=(a17*a14);
  a24=(a24-a25);
  a25=(a23*a24);
  a20=(a20-a25);
  a25=arg[2][5];
  a26=(a25*a03);
  a27=(a01*a26);
  a28=arg[0][2];
  a16=(a16+a28);
  a28=slopesim_arm_cos(a16);
  a29=(a15*a28);
  a16=slopesim_arm_sin(a16);
  a30=(a14*a16);
  a29=(a29+a30);
  a30=(a27*a29);
  a31=arg[2][16];
  a32=(a31*a03);
  a01=(a32*a01);
  a33=(a16*a15);
  a34=(a28*a14);
  a33=(a33-a34);
  a34=(a01*a33);
  a30=(a30-a34);
  a34=(a20+a30);
  a00=(a00+a34);
  a34=arg[2][10];
  a35=(a08*a09);
  a34=(a34+a35);
  a11=(a11*a10);
  a34=(a34+a11);
  a21=casadi_sq(a21);
  a02=(a02*a21);
  a34=(a34+a02);
  a08=(a08*a26);
  a02=(a17*a28);
  a21=(a19*a16);
  a02=(a02+a21);
  a21=(a08*a02);
  a09=(a09*a31);
  a11=(a16*a17);
  a10=(a28*a19);
  a11=(a11-a10);
  a10=(a09*a11);
  a21=(a21-a10);
  a34=(a34+a21);
  a20=(a20+a34);
  a10=arg[2][11];
  a25=(a26*a25);
  a10=(a10+a25);
  a31=casadi_sq(a31);
  a03=(a03*a31);
  a10=(a10+a03);
  a21=(a21+a10);
  a30=(a30+a21);
  a20=(a20+a30);
  a00=(a00+a20);
  res[0][0]=a00;
  res[0][1]=a20;
  res[0][2]=a30;
  res[0][3]=a20;
  a34=(a34+a21);
  res[0][4]=a34;
  res[0][5]=a21;
  res[0][6]=a30;
  res[0][7]=a21;
  res[0][8]=a10;
  a13=(a13*a24);
  a24=arg[1][0];
  a10=casadi_sq(a24);
  a21=(a13*a10);
  a23=(a23*a18);
  a18=(a23*a10);
  a21=(a21+a18);
  a18=arg[1][1];
  a24=(a24+a18);
  a18=arg[1][2];
  a18=(a24+a18);
  a18=casadi_sq(a18);
  a09=(a09*a02);
  a02=(a18*a09);
  a21=(a21-a02);
  a08=(a08*a11);
  a11=(a18*a08);
  a21=(a21-a11);
  a24=casadi_sq(a24);
  a09=(a24*a09);
  a08=(a24*a08);
  a09=(a09+a08);
  a27=(a27*a33);
  a33=(a27*a10);
  a09=(a09+a33);
  a01=(a01*a29);
  a10=(a01*a10);
  a09=(a09+a10);
  a21=(a21+a09);
  a13=(a24*a13);
  a24=(a24*a23);
  a13=(a13+a24);
  a27=(a18*a27);
  a13=(a13+a27);
  a18=(a18*a01);
  a13=(a13+a18);
  a13=(a21-a13);
  res[1][0]=a13;
  res[1][1]=a21;
  res[1][2]=a09;
  a04=(a04+a07);
  a07=arg[3][0];
  a09=(a14*a07);
  a21=arg[3][2];
  a13=(a15*a21);
  a09=(a09-a13);
  a04=(a04*a09);
  a05=(a05*a06);
  a15=(a15*a07);
  a14=(a14*a21);
  a15=(a15+a14);
  a05=(a05*a15);
  a04=(a04+a05);
  a05=(a17*a07);
  a15=(a19*a21);
  a05=(a05+a15);
  a22=(a22*a05);
  a19=(a19*a07);
  a17=(a17*a21);
  a19=(a19-a17);
  a12=(a12*a19);
  a22=(a22+a12);
  a12=(a28*a07);
  a19=(a16*a21);
  a12=(a12+a19);
  a32=(a32*a12);
  a16=(a16*a07);
  a28=(a28*a21);
  a16=(a16-a28);
  a26=(a26*a16);
  a32=(a32+a26);
  a22=(a22+a32);
  a04=(a04+a22);
  res[2][0]=a04;
  res[2][1]=a22;
  res[2][2]=a32;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_all_terms(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_all_terms_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_all_terms_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_all_terms_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_all_terms_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_all_terms_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_all_terms_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_all_terms_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_all_terms_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    case 3: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_all_terms_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "D";
    case 1: return "h";
    case 2: return "G";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_all_terms_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_all_terms_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_all_terms_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_all_terms_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_forward_dynamics:(q[3],qd[3],tau[3],p[17],g_s[3])->(qdd[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=arg[2][0];
  a01=arg[3][6];
  a02=arg[3][7];
  a03=arg[3][2];
  a04=(a02*a03);
  a05=arg[3][4];
  a06=arg[3][1];
  a07=(a05*a06);
  a08=(a04+a07);
  a09=(a01*a08);
  a10=arg[0][0];
  a11=arg[0][1];
  a11=(a10+a11);
  a12=slopesim_arm_sin(a11);
  a13=slopesim_arm_cos(a10);
  a14=(a12*a13);
  a15=slopesim_arm_cos(a11);
  a10=slopesim_arm_sin(a10);
  a16=(a15*a10);
  a14=(a14-a16);
  a16=(a09*a14);
  a17=arg[1][0];
  a18=casadi_sq(a17);
  a19=(a16*a18);
  a20=arg[3][15];
  a21=(a20*a06);
  a22=(a21*a01);
  a23=(a13*a15);
  a24=(a10*a12);
  a23=(a23+a24);
  a24=(a22*a23);
  a25=(a24*a18);
  a19=(a19+a25);
  a25=arg[1][1];
  a17=(a17+a25);
  a25=arg[1][2];
  a25=(a17+a25);
  a25=casadi_sq(a25);
  a26=arg[3][16];
  a27=(a04*a26);
  a28=arg[0][2];
  a11=(a11+a28);
  a28=slopesim_arm_cos(a11);
  a29=(a15*a28);
  a11=slopesim_arm_sin(a11);
  a30=(a12*a11);
  a29=(a29+a30);
  a30=(a27*a29);
  a31=(a25*a30);
  a19=(a19-a31);
  a31=arg[3][5];
  a32=(a31*a03);
  a33=(a02*a32);
  a34=(a11*a15);
  a35=(a28*a12);
  a34=(a34-a35);
  a35=(a33*a34);
  a36=(a25*a35);
  a19=(a19-a36);
  a17=casadi_sq(a17);
  a30=(a17*a30);
  a35=(a17*a35);
  a30=(a30+a35);
  a35=(a01*a32);
  a36=(a11*a13);
  a37=(a28*a10);
  a36=(a36-a37);
  a37=(a35*a36);
  a38=(a37*a18);
  a30=(a30+a38);
  a38=(a26*a03);
  a39=(a38*a01);
  a40=(a13*a28);
  a41=(a10*a11);
  a40=(a40+a41);
  a41=(a39*a40);
  a18=(a41*a18);
  a30=(a30+a18);
  a19=(a19+a30);
  a16=(a17*a16);
  a17=(a17*a24);
  a16=(a16+a17);
  a37=(a25*a37);
  a16=(a16+a37);
  a25=(a25*a41);
  a16=(a16+a25);
  a16=(a19-a16);
  a00=(a00-a16);
  a16=(a06+a03);
  a16=(a01*a16);
  a25=arg[3][3];
  a41=arg[3][0];
  a37=(a25*a41);
  a17=(a16+a37);
  a24=arg[4][0];
  a18=(a10*a24);
  a42=arg[4][2];
  a43=(a13*a42);
  a18=(a18-a43);
  a17=(a17*a18);
  a18=arg[3][14];
  a43=(a18*a41);
  a13=(a13*a24);
  a10=(a10*a42);
  a13=(a13+a10);
  a43=(a43*a13);
  a17=(a17+a43);
  a43=(a15*a24);
  a13=(a12*a42);
  a43=(a43+a13);
  a21=(a21*a43);
  a12=(a12*a24);
  a15=(a15*a42);
  a12=(a12-a15);
  a08=(a08*a12);
  a21=(a21+a08);
  a08=(a28*a24);
  a12=(a11*a42);
  a08=(a08+a12);
  a38=(a38*a08);
  a11=(a11*a24);
  a28=(a28*a42);
  a11=(a11-a28);
  a11=(a32*a11);
  a38=(a38+a11);
  a21=(a21+a38);
  a17=(a17+a21);
  a00=(a00-a17);
  a17=arg[3][9];
  a01=(a01*a16);
  a17=(a17+a01);
  a37=(a37*a25);
  a17=(a17+a37);
  a18=casadi_sq(a18);
  a41=(a41*a18);
  a17=(a17+a41);
  a09=(a09*a23);
  a22=(a22*a14);
  a09=(a09-a22);
  a35=(a35*a40);
  a39=(a39*a36);
  a35=(a35-a39);
  a39=(a09+a35);
  a17=(a17+a39);
  a39=arg[3][10];
  a02=(a02*a04);
  a39=(a39+a02);
  a07=(a07*a05);
  a39=(a39+a07);
  a20=casadi_sq(a20);
  a06=(a06*a20);
  a39=(a39+a06);
  a33=(a33*a29);
  a27=(a27*a34);
  a33=(a33-a27);
  a39=(a39+a33);
  a09=(a09+a39);
  a27=arg[3][11];
  a32=(a32*a31);
  a27=(a27+a32);
  a26=casadi_sq(a26);
  a03=(a03*a26);
  a27=(a27+a03);
  a33=(a33+a27);
  a35=(a35+a33);
  a09=(a09+a35);
  a17=(a17+a09);
  a03=(a00/a17);
  a09=(a09/a17);
  a26=arg[2][1];
  a26=(a26-a19);
  a26=(a26-a21);
  a21=(a09*a00);
  a26=(a26-a21);
  a39=(a39+a33);
  a21=casadi_sq(a09);
  a21=(a21*a17);
  a39=(a39-a21);
  a21=(a26/a39);
  a35=(a35/a17);
  a19=(a35*a09);
  a19=(a19*a17);
  a33=(a33-a19);
  a33=(a33/a39);
  a19=arg[2][2];
  a19=(a19-a30);
  a19=(a19-a38);
  a00=(a35*a00);
  a26=(a33*a26);
  a00=(a00+a26);
  a19=(a19-a00);
  a00=casadi_sq(a35);
  a00=(a00*a17);
  a17=casadi_sq(a33);
  a17=(a17*a39);
  a00=(a00+a17);
  a27=(a27-a00);
  a19=(a19/a27);
  a33=(a33*a19);
  a21=(a21-a33);
  a09=(a09*a21);
  a35=(a35*a19);
  a09=(a09+a35);
  a03=(a03-a09);
  res[0][0]=a03;
  res[0][1]=a21;
  res[0][2]=a19;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_forward_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_forward_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_forward_dynamics_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_forward_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_forward_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_forward_dynamics_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_forward_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_forward_dynamics_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_forward_dynamics_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "tau";
    case 3: return "p";
    case 4: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_forward_dynamics_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_forward_dynamics_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s1;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_forward_dynamics_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_forward_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_forward_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_com_kinematics:(q[3],p[17])->(p_c[3x3],J_c1[3x3],J_c2[3x3],J_c3[3x3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[0][0];
  a01=slopesim_arm_cos(a00);
  a02=arg[1][3];
  a03=(a01*a02);
  a04=slopesim_arm_sin(a00);
  a05=arg[1][14];
  a06=(a04*a05);
  a03=(a03-a06);
  a06=arg[1][12];
  a07=(a03+a06);
  res[0][0]=a07;
  a07=((casadi_real)0.);
  res[0][1]=a07;
  a05=(a01*a05);
  a02=(a04*a02);
  a05=(a05+a02);
  a02=arg[1][13];
  a08=(a05+a02);
  res[0][2]=a08;
  a08=arg[1][6];
  a01=(a01*a08);
  a09=arg[0][1];
  a00=(a00+a09);
  a09=slopesim_arm_cos(a00);
  a10=arg[1][4];
  a11=(a09*a10);
  a12=slopesim_arm_sin(a00);
  a13=arg[1][15];
  a14=(a12*a13);
  a11=(a11-a14);
  a14=(a01+a11);
  a15=(a14+a06);
  res[0][3]=a15;
  res[0][4]=a07;
  a08=(a08*a04);
  a13=(a09*a13);
  a10=(a12*a10);
  a13=(a13+a10);
  a10=(a08+a13);
  a04=(a10+a02);
  res[0][5]=a04;
  a04=arg[0][2];
  a00=(a00+a04);
  a04=slopesim_arm_cos(a00);
  a15=arg[1][5];
  a16=(a04*a15);
  a00=slopesim_arm_sin(a00);
  a17=arg[1][16];
  a18=(a00*a17);
  a16=(a16-a18);
  a18=arg[1][7];
  a09=(a09*a18);
  a09=(a16+a09);
  a01=(a01+a09);
  a06=(a01+a06);
  res[0][6]=a06;
  res[0][7]=a07;
  a04=(a04*a17);
  a00=(a00*a15);
  a04=(a04+a00);
  a18=(a18*a12);
  a18=(a04+a18);
  a08=(a18+a08);
  a02=(a08+a02);
  res[0][8]=a02;
  a05=(-a05);
  res[1][0]=a05;
  res[1][1]=a07;
  res[1][2]=a03;
  res[1][3]=a07;
  res[1][4]=a07;
  res[1][5]=a07;
  res[1][6]=a07;
  res[1][7]=a07;
  res[1][8]=a07;
  a10=(-a10);
  res[2][0]=a10;
  res[2][1]=a07;
  res[2][2]=a14;
  a13=(-a13);
  res[2][3]=a13;
  res[2][4]=a07;
  res[2][5]=a11;
  res[2][6]=a07;
  res[2][7]=a07;
  res[2][8]=a07;
  a08=(-a08);
  res[3][0]=a08;
  res[3][1]=a07;
  res[3][2]=a01;
  a18=(-a18);
  res[3][3]=a18;
  res[3][4]=a07;
  res[3][5]=a09;
  a04=(-a04);
  res[3][6]=a04;
  res[3][7]=a07;
  res[3][8]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_com_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_com_kinematics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_com_kinematics_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_com_kinematics_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_com_kinematics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_com_kinematics_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_com_kinematics_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_com_kinematics_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_com_kinematics_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_com_kinematics_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "p_c";
    case 1: return "J_c1";
    case 2: return "J_c2";
    case 3: return "J_c3";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_com_kinematics_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_com_kinematics_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s2;
    case 2: return casadi_s2;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_com_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_com_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_tool_kinematics:(q[3],p[17])->(x_tool[2],J_tool[2x3],phi_tool) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[0][0];
  a1=arg[0][1];
  a1=(a0+a1);
  a2=arg[0][2];
  a2=(a1+a2);
  a3=slopesim_arm_cos(a2);
  a4=arg[1][8];
  a3=(a3*a4);
  a5=slopesim_arm_cos(a1);
  a6=arg[1][7];
  a5=(a5*a6);
  a5=(a3+a5);
  a7=slopesim_arm_cos(a0);
  a8=arg[1][6];
  a7=(a7*a8);
  a7=(a5+a7);
  a9=arg[1][12];
  a9=(a7+a9);
  res[0][0]=a9;
  a9=slopesim_arm_sin(a2);
  a4=(a4*a9);
  a1=slopesim_arm_sin(a1);
  a6=(a6*a1);
  a6=(a4+a6);
  a0=slopesim_arm_sin(a0);
  a8=(a8*a0);
  a8=(a6+a8);
  a0=arg[1][13];
  a0=(a8+a0);
  res[0][1]=a0;
  a8=(-a8);
  res[1][0]=a8;
  res[1][1]=a7;
  a6=(-a6);
  res[1][2]=a6;
  res[1][3]=a5;
  a4=(-a4);
  res[1][4]=a4;
  res[1][5]=a3;
  res[2][0]=a2;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_tool_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_tool_kinematics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_tool_kinematics_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_tool_kinematics_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_tool_kinematics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_tool_kinematics_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_tool_kinematics_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_tool_kinematics_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_tool_kinematics_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_tool_kinematics_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "x_tool";
    case 1: return "J_tool";
    case 2: return "phi_tool";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_tool_kinematics_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_tool_kinematics_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_tool_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_tool_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_kinetic_energy:(q[3],qd[3],p[17])->(T) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[1][1];
  a01=casadi_sq(a00);
  a02=((casadi_real)5.0000000000000000e-01);
  a03=arg[2][11];
  a04=(a02*a03);
  a05=arg[2][5];
  a06=casadi_sq(a05);
  a07=arg[2][2];
  a08=(a02*a07);
  a09=(a06*a08);
  a04=(a04+a09);
  a09=arg[2][16];
  a10=casadi_sq(a09);
  a11=(a10*a08);
  a04=(a04+a11);
  a11=arg[2][10];
  a12=(a02*a11);
  a12=(a04+a12);
  a13=arg[2][4];
  a14=casadi_sq(a13);
  a15=arg[2][1];
  a16=(a02*a15);
  a17=(a14*a16);
  a12=(a12+a17);
  a17=arg[2][15];
  a18=casadi_sq(a17);
  a19=(a16*a18);
  a12=(a12+a19);
  a19=arg[2][7];
  a20=casadi_sq(a19);
  a21=(a20*a08);
  a12=(a12+a21);
  a21=(a01*a12);
  a22=arg[1][0];
  a23=casadi_sq(a22);
  a24=arg[2][9];
  a24=(a02*a24);
  a12=(a12+a24);
  a24=arg[2][6];
  a25=casadi_sq(a24);
  a16=(a16*a25);
  a12=(a12+a16);
  a16=arg[2][0];
  a02=(a02*a16);
  a16=arg[2][3];
  a16=casadi_sq(a16);
  a16=(a02*a16);
  a12=(a12+a16);
  a16=arg[2][14];
  a16=casadi_sq(a16);
  a02=(a02*a16);
  a12=(a12+a02);
  a25=(a25*a08);
  a12=(a12+a25);
  a12=(a23*a12);
  a21=(a21+a12);
  a12=arg[1][2];
  a25=(a07*a12);
  a08=(a06*a25);
  a02=(a25*a10);
  a08=(a08+a02);
  a02=(a03*a12);
  a08=(a08+a02);
  a02=(a08*a00);
  a21=(a21+a02);
  a02=casadi_sq(a12);
  a04=(a04*a02);
  a21=(a21+a04);
  a04=arg[0][0];
  a02=slopesim_arm_cos(a04);
  a16=arg[0][1];
  a16=(a04+a16);
  a26=slopesim_arm_cos(a16);
  a27=(a02*a26);
  a04=slopesim_arm_sin(a04);
  a28=slopesim_arm_sin(a16);
  a29=(a04*a28);
  a27=(a27+a29);
  a29=(a24*a07);
  a30=(a29*a19);
  a24=(a24*a15);
  a13=(a24*a13);
  a31=(a30+a13);
  a31=(a23*a31);
  a30=(a30*a00);
  a13=(a13*a00);
  a30=(a30+a13);
  a30=(a22*a30);
  a31=(a31+a30);
  a27=(a27*a31);
  a21=(a21+a27);
  a27=arg[0][2];
  a16=(a16+a27);
  a27=slopesim_arm_cos(a16);
  a31=(a02*a27);
  a16=slopesim_arm_sin(a16);
  a30=(a04*a16);
  a31=(a31+a30);
  a30=(a29*a05);
  a13=(a30*a23);
  a32=(a30*a00);
  a30=(a30*a12);
  a32=(a32+a30);
  a32=(a22*a32);
  a13=(a13+a32);
  a31=(a31*a13);
  a21=(a21+a31);
  a31=(a26*a27);
  a13=(a28*a16);
  a31=(a31+a13);
  a13=(a07*a00);
  a05=(a19*a05);
  a32=(a13*a05);
  a30=(a32*a12);
  a33=(a05*a07);
  a34=(a33*a01);
  a30=(a30+a34);
  a33=(a33*a23);
  a30=(a30+a33);
  a32=(((casadi_real)2.)*a32);
  a05=(a05*a25);
  a32=(a32+a05);
  a32=(a22*a32);
  a30=(a30+a32);
  a31=(a31*a30);
  a21=(a21+a31);
  a31=(a28*a02);
  a30=(a26*a04);
  a31=(a31-a30);
  a24=(a24*a17);
  a17=(a24*a23);
  a24=(a24*a22);
  a24=(a24*a00);
  a17=(a17+a24);
  a31=(a31*a17);
  a21=(a21-a31);
  a02=(a16*a02);
  a04=(a27*a04);
  a02=(a02-a04);
  a29=(a29*a09);
  a04=(a29*a00);
  a31=(a29*a12);
  a04=(a04+a31);
  a04=(a22*a04);
  a29=(a29*a23);
  a04=(a04+a29);
  a02=(a02*a04);
  a21=(a21-a02);
  a16=(a16*a26);
  a27=(a27*a28);
  a16=(a16-a27);
  a27=-((casadi_real)2.);
  a19=(a19*a09);
  a09=(a13*a19);
  a27=(a27*a09);
  a25=(a19*a25);
  a27=(a27-a25);
  a27=(a22*a27);
  a19=(a19*a07);
  a01=(a01*a19);
  a27=(a27-a01);
  a23=(a23*a19);
  a27=(a27-a23);
  a09=(a09*a12);
  a27=(a27-a09);
  a16=(a16*a27);
  a21=(a21+a16);
  a20=(a13*a20);
  a08=(a08+a20);
  a06=(a13*a06);
  a08=(a08+a06);
  a13=(a13*a10);
  a08=(a08+a13);
  a15=(a15*a00);
  a14=(a14*a15);
  a08=(a08+a14);
  a18=(a18*a15);
  a08=(a08+a18);
  a11=(a11*a00);
  a08=(a08+a11);
  a03=(a03*a00);
  a08=(a08+a03);
  a22=(a22*a08);
  a21=(a21+a22);
  res[0][0]=a21;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_kinetic_energy(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_kinetic_energy_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_kinetic_energy_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_kinetic_energy_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_kinetic_energy_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_kinetic_energy_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_kinetic_energy_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_kinetic_energy_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_kinetic_energy_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_kinetic_energy_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_kinetic_energy_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_kinetic_energy_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_kinetic_energy_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_kinetic_energy_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_potential_energy:(q[3],p[17],g_s[3])->(V) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=arg[0][0];
  a01=slopesim_arm_sin(a00);
  a02=arg[1][14];
  a03=arg[1][0];
  a02=(a02*a03);
  a04=arg[2][0];
  a05=(a02*a04);
  a06=arg[1][6];
  a07=arg[1][1];
  a08=(a06*a07);
  a09=arg[1][2];
  a06=(a06*a09);
  a08=(a08+a06);
  a06=arg[1][3];
  a06=(a06*a03);
  a08=(a08+a06);
  a06=arg[2][2];
  a10=(a08*a06);
  a05=(a05-a10);
  a01=(a01*a05);
  a05=slopesim_arm_cos(a00);
  a08=(a08*a04);
  a02=(a02*a06);
  a08=(a08+a02);
  a05=(a05*a08);
  a08=arg[0][1];
  a00=(a00+a08);
  a08=slopesim_arm_cos(a00);
  a02=arg[1][7];
  a02=(a02*a09);
  a10=arg[1][4];
  a10=(a10*a07);
  a02=(a02+a10);
  a10=(a02*a04);
  a11=arg[1][15];
  a11=(a11*a07);
  a12=(a11*a06);
  a10=(a10+a12);
  a08=(a08*a10);
  a05=(a05+a08);
  a08=arg[0][2];
  a08=(a00+a08);
  a10=slopesim_arm_cos(a08);
  a12=(a06*a09);
  a13=arg[1][16];
  a14=(a12*a13);
  a15=arg[1][5];
  a16=(a15*a04);
  a16=(a16*a09);
  a14=(a14+a16);
  a10=(a10*a14);
  a05=(a05+a10);
  a01=(a01-a05);
  a00=slopesim_arm_sin(a00);
  a11=(a11*a04);
  a02=(a02*a06);
  a11=(a11-a02);
  a00=(a00*a11);
  a01=(a01+a00);
  a08=slopesim_arm_sin(a08);
  a13=(a13*a04);
  a13=(a13*a09);
  a12=(a12*a15);
  a13=(a13-a12);
  a08=(a08*a13);
  a01=(a01+a08);
  a08=arg[1][12];
  a13=(a08*a03);
  a12=(a08*a07);
  a13=(a13+a12);
  a08=(a08*a09);
  a13=(a13+a08);
  a04=(a04*a13);
  a01=(a01-a04);
  a04=arg[1][13];
  a03=(a04*a03);
  a07=(a04*a07);
  a03=(a03+a07);
  a04=(a04*a09);
  a03=(a03+a04);
  a06=(a06*a03);
  a01=(a01-a06);
  res[0][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_potential_energy(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_potential_energy_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_potential_energy_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_potential_energy_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_potential_energy_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_potential_energy_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_potential_energy_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_potential_energy_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_potential_energy_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    case 2: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_potential_energy_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "V";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_potential_energy_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_potential_energy_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_potential_energy_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_potential_energy_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_gravity_swing_from_rotation:(R_bw[3x3],swing,g)->(g_s[3]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[1][0];
  a1=slopesim_arm_cos(a0);
  a2=arg[0][2];
  a3=arg[2][0];
  a2=(a2*a3);
  a4=(a1*a2);
  a0=slopesim_arm_sin(a0);
  a5=arg[0][5];
  a5=(a5*a3);
  a6=(a0*a5);
  a4=(a4+a6);
  a4=(-a4);
  res[0][0]=a4;
  a2=(a2*a0);
  a1=(a1*a5);
  a2=(a2-a1);
  res[0][1]=a2;
  a2=arg[0][8];
  a2=(a2*a3);
  a2=(-a2);
  res[0][2]=a2;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_rotation(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_rotation_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_swing_from_rotation_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_swing_from_rotation_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_swing_from_rotation_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_swing_from_rotation_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_swing_from_rotation_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_gravity_swing_from_rotation_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_swing_from_rotation_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "R_bw";
    case 1: return "swing";
    case 2: return "g";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_swing_from_rotation_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_swing_from_rotation_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s5;
    case 2: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_swing_from_rotation_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_rotation_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_rotation_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_gravity_swing_from_pitch_roll:(pitch,roll,swing,g)->(g_s[3]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=arg[2][0];
  a1=slopesim_arm_cos(a0);
  a2=arg[3][0];
  a3=arg[0][0];
  a4=slopesim_arm_sin(a3);
  a4=(a2*a4);
  a5=(a1*a4);
  a0=slopesim_arm_sin(a0);
  a3=slopesim_arm_cos(a3);
  a2=(a2*a3);
  a3=arg[1][0];
  a6=slopesim_arm_sin(a3);
  a6=(a2*a6);
  a7=(a0*a6);
  a5=(a5+a7);
  a5=(-a5);
  res[0][0]=a5;
  a4=(a4*a0);
  a1=(a1*a6);
  a4=(a4-a1);
  res[0][1]=a4;
  a3=slopesim_arm_cos(a3);
  a2=(a2*a3);
  a2=(-a2);
  res[0][2]=a2;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_pitch_roll(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_pitch_roll_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_swing_from_pitch_roll_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_swing_from_pitch_roll_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_swing_from_pitch_roll_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_swing_from_pitch_roll_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_swing_from_pitch_roll_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_gravity_swing_from_pitch_roll_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_swing_from_pitch_roll_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "pitch";
    case 1: return "roll";
    case 2: return "swing";
    case 3: return "g";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_swing_from_pitch_roll_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_swing_from_pitch_roll_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s5;
    case 2: return casadi_s5;
    case 3: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_swing_from_pitch_roll_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_pitch_roll_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_swing_from_pitch_roll_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_regressor:(q[3],qd[3],qdd[3],p[17],g_s[3])->(Y[3x12]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27;
  a00=((casadi_real)0.);
  res[0][0]=a00;
  res[0][1]=a00;
  res[0][2]=a00;
  a01=arg[0][0];
  a02=slopesim_arm_sin(a01);
  a03=arg[4][0];
  a04=(a02*a03);
  a05=slopesim_arm_cos(a01);
  a06=arg[4][2];
  a07=(a05*a06);
  a04=(a04-a07);
  res[0][3]=a04;
  res[0][4]=a00;
  res[0][5]=a00;
  a04=(a05*a03);
  a08=(a02*a06);
  a04=(a04+a08);
  res[0][6]=a04;
  res[0][7]=a00;
  res[0][8]=a00;
  a04=arg[2][0];
  res[0][9]=a04;
  res[0][10]=a00;
  res[0][11]=a00;
  a08=arg[3][6];
  a09=casadi_sq(a08);
  a09=(a04*a09);
  a07=(a07*a08);
  a09=(a09-a07);
  a07=(a08*a02);
  a07=(a07*a03);
  a09=(a09+a07);
  res[0][12]=a09;
  res[0][13]=a00;
  res[0][14]=a00;
  a07=arg[1][0];
  a10=casadi_sq(a07);
  a11=arg[0][1];
  a01=(a01+a11);
  a11=slopesim_arm_sin(a01);
  a12=(a11*a05);
  a13=slopesim_arm_cos(a01);
  a14=(a13*a02);
  a12=(a12-a14);
  a12=(a08*a12);
  a14=(a10*a12);
  a15=(a11*a03);
  a16=(a14+a15);
  a17=(a13*a06);
  a16=(a16-a17);
  a18=(a05*a13);
  a19=(a02*a11);
  a18=(a18+a19);
  a18=(a18*a08);
  a19=arg[2][1];
  a20=(a18*a19);
  a21=(a16+a20);
  a22=(a18*a04);
  a23=(((casadi_real)2.)*a22);
  a21=(a21+a23);
  a24=arg[1][1];
  a07=(a07+a24);
  a24=casadi_sq(a07);
  a25=(a24*a12);
  a21=(a21-a25);
  res[0][15]=a21;
  a16=(a16+a22);
  res[0][16]=a16;
  res[0][17]=a00;
  a16=(a10*a18);
  a21=(a13*a03);
  a16=(a16+a21);
  a21=(a11*a06);
  a16=(a16+a21);
  a21=-((casadi_real)2.);
  a26=(a12*a04);
  a27=(a21*a26);
  a27=(a16+a27);
  a18=(a18*a24);
  a27=(a27-a18);
  a12=(a12*a19);
  a27=(a27-a12);
  res[0][18]=a27;
  a16=(a16-a26);
  res[0][19]=a16;
  res[0][20]=a00;
  a16=(a04+a19);
  res[0][21]=a16;
  res[0][22]=a16;
  res[0][23]=a00;
  a26=arg[3][7];
  a14=(a14*a26);
  a27=casadi_sq(a26);
  a12=(a27*a04);
  a14=(a14+a12);
  a27=(a27*a19);
  a14=(a14+a27);
  a15=(a15*a26);
  a14=(a14+a15);
  a17=(a17*a26);
  a14=(a14-a17);
  a09=(a09+a14);
  a20=(a20*a26);
  a09=(a09+a20);
  a23=(a23*a26);
  a09=(a09+a23);
  a25=(a25*a26);
  a09=(a09-a25);
  res[0][24]=a09;
  a22=(a22*a26);
  a14=(a14+a22);
  res[0][25]=a14;
  res[0][26]=a00;
  a00=arg[0][2];
  a01=(a01+a00);
  a00=slopesim_arm_sin(a01);
  a14=(a00*a05);
  a01=slopesim_arm_cos(a01);
  a22=(a01*a02);
  a14=(a14-a22);
  a14=(a08*a14);
  a22=(a10*a14);
  a09=(a00*a13);
  a25=(a01*a11);
  a09=(a09-a25);
  a09=(a26*a09);
  a25=(a09*a24);
  a22=(a22+a25);
  a25=(a00*a03);
  a22=(a22+a25);
  a25=(a01*a06);
  a22=(a22-a25);
  a13=(a13*a01);
  a11=(a11*a00);
  a13=(a13+a11);
  a11=(a13*a26);
  a25=(a11*a04);
  a23=(((casadi_real)2.)*a25);
  a20=(a11*a19);
  a17=(((casadi_real)2.)*a20);
  a23=(a23+a17);
  a17=arg[2][2];
  a15=(a11*a17);
  a23=(a23+a15);
  a15=arg[1][2];
  a07=(a07+a15);
  a07=casadi_sq(a07);
  a15=(a07*a09);
  a23=(a23-a15);
  a15=(a22+a23);
  a05=(a05*a01);
  a02=(a02*a00);
  a05=(a05+a02);
  a02=(a05*a08);
  a27=(a02*a04);
  a12=(((casadi_real)2.)*a27);
  a15=(a15+a12);
  a12=(a02*a19);
  a15=(a15+a12);
  a12=(a02*a17);
  a15=(a15+a12);
  a12=(a07*a14);
  a15=(a15-a12);
  res[0][27]=a15;
  a27=(a27+a22);
  a23=(a23+a27);
  res[0][28]=a23;
  a25=(a25+a20);
  a25=(a25+a27);
  res[0][29]=a25;
  a25=(a14*a04);
  a21=(a21*a25);
  a04=(a09*a04);
  a27=(((casadi_real)2.)*a04);
  a20=(a09*a19);
  a23=(((casadi_real)2.)*a20);
  a27=(a27+a23);
  a23=(a07*a11);
  a27=(a27+a23);
  a09=(a09*a17);
  a27=(a27+a09);
  a09=(a01*a03);
  a27=(a27-a09);
  a09=(a00*a06);
  a27=(a27-a09);
  a05=(a10*a05);
  a05=(a05*a08);
  a27=(a27-a05);
  a13=(a24*a13);
  a13=(a13*a26);
  a27=(a27-a13);
  a21=(a21-a27);
  a07=(a02*a07);
  a21=(a21-a07);
  a19=(a14*a19);
  a21=(a21-a19);
  a14=(a14*a17);
  a21=(a21-a14);
  res[0][30]=a21;
  a27=(a25+a27);
  a27=(-a27);
  res[0][31]=a27;
  a10=(a10*a02);
  a25=(a25+a04);
  a25=(a25+a20);
  a10=(a10-a25);
  a11=(a11*a24);
  a10=(a10+a11);
  a01=(a01*a03);
  a10=(a10+a01);
  a00=(a00*a06);
  a10=(a10+a00);
  res[0][32]=a10;
  a16=(a16+a17);
  res[0][33]=a16;
  res[0][34]=a16;
  res[0][35]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_regressor(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_regressor_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_regressor_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_regressor_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_regressor_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_regressor_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_regressor_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_regressor_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_regressor_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "qdd";
    case 3: return "p";
    case 4: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_regressor_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "Y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_regressor_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s1;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_regressor_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_regressor_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_regressor_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_base_regressor:(q[3],qd[3],qdd[3],p[17],g_s[3])->(Y_b[3x9]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26;
  a00=arg[0][0];
  a01=slopesim_arm_sin(a00);
  a02=arg[4][0];
  a03=(a01*a02);
  a04=slopesim_arm_cos(a00);
  a05=arg[4][2];
  a06=(a04*a05);
  a03=(a03-a06);
  res[0][0]=a03;
  a03=((casadi_real)0.);
  res[0][1]=a03;
  res[0][2]=a03;
  a06=(a04*a02);
  a07=(a01*a05);
  a06=(a06+a07);
  res[0][3]=a06;
  res[0][4]=a03;
  res[0][5]=a03;
  a06=arg[2][0];
  res[0][6]=a06;
  res[0][7]=a03;
  res[0][8]=a03;
  a07=arg[3][6];
  a08=arg[0][1];
  a00=(a00+a08);
  a08=slopesim_arm_sin(a00);
  a09=(a08*a04);
  a10=slopesim_arm_cos(a00);
  a11=(a10*a01);
  a09=(a09-a11);
  a09=(a07*a09);
  a11=arg[1][0];
  a12=casadi_sq(a11);
  a13=(a09*a12);
  a14=(a08*a02);
  a13=(a13+a14);
  a14=(a10*a05);
  a13=(a13-a14);
  a14=(a04*a10);
  a15=(a01*a08);
  a14=(a14+a15);
  a14=(a14*a07);
  a15=(a14*a06);
  a16=(((casadi_real)2.)*a15);
  a16=(a13+a16);
  a17=arg[2][1];
  a18=(a14*a17);
  a16=(a16+a18);
  a18=arg[1][1];
  a11=(a11+a18);
  a18=casadi_sq(a11);
  a19=(a18*a09);
  a16=(a16-a19);
  res[0][9]=a16;
  a15=(a15+a13);
  res[0][10]=a15;
  res[0][11]=a03;
  a15=(a14*a12);
  a13=(a10*a02);
  a15=(a15+a13);
  a13=(a08*a05);
  a15=(a15+a13);
  a13=-((casadi_real)2.);
  a16=(a09*a06);
  a19=(a13*a16);
  a19=(a15+a19);
  a14=(a14*a18);
  a19=(a19-a14);
  a09=(a09*a17);
  a19=(a19-a09);
  res[0][12]=a19;
  a15=(a15-a16);
  res[0][13]=a15;
  res[0][14]=a03;
  a15=(a06+a17);
  res[0][15]=a15;
  res[0][16]=a15;
  res[0][17]=a03;
  a03=arg[3][7];
  a16=arg[0][2];
  a00=(a00+a16);
  a16=slopesim_arm_sin(a00);
  a19=(a16*a10);
  a00=slopesim_arm_cos(a00);
  a09=(a00*a08);
  a19=(a19-a09);
  a19=(a03*a19);
  a09=(a18*a19);
  a14=(a16*a04);
  a20=(a00*a01);
  a14=(a14-a20);
  a14=(a07*a14);
  a20=(a14*a12);
  a09=(a09+a20);
  a20=(a16*a02);
  a09=(a09+a20);
  a20=(a00*a05);
  a09=(a09-a20);
  a10=(a10*a00);
  a08=(a08*a16);
  a10=(a10+a08);
  a08=(a10*a03);
  a20=(a08*a06);
  a21=(((casadi_real)2.)*a20);
  a22=(a08*a17);
  a23=(((casadi_real)2.)*a22);
  a21=(a21+a23);
  a23=arg[2][2];
  a24=(a08*a23);
  a21=(a21+a24);
  a24=arg[1][2];
  a11=(a11+a24);
  a11=casadi_sq(a11);
  a24=(a11*a19);
  a21=(a21-a24);
  a24=(a09+a21);
  a04=(a04*a00);
  a01=(a01*a16);
  a04=(a04+a01);
  a01=(a04*a07);
  a25=(a01*a06);
  a26=(((casadi_real)2.)*a25);
  a24=(a24+a26);
  a26=(a01*a17);
  a24=(a24+a26);
  a26=(a01*a23);
  a24=(a24+a26);
  a26=(a11*a14);
  a24=(a24-a26);
  res[0][18]=a24;
  a25=(a25+a09);
  a21=(a21+a25);
  res[0][19]=a21;
  a20=(a20+a22);
  a20=(a20+a25);
  res[0][20]=a20;
  a20=(a14*a06);
  a13=(a13*a20);
  a06=(a19*a06);
  a25=(((casadi_real)2.)*a06);
  a22=(a19*a17);
  a21=(((casadi_real)2.)*a22);
  a25=(a25+a21);
  a21=(a11*a08);
  a25=(a25+a21);
  a19=(a19*a23);
  a25=(a25+a19);
  a19=(a00*a02);
  a25=(a25-a19);
  a19=(a16*a05);
  a25=(a25-a19);
  a10=(a18*a10);
  a10=(a10*a03);
  a25=(a25-a10);
  a04=(a12*a04);
  a04=(a04*a07);
  a25=(a25-a04);
  a13=(a13-a25);
  a11=(a11*a01);
  a13=(a13-a11);
  a17=(a14*a17);
  a13=(a13-a17);
  a14=(a14*a23);
  a13=(a13-a14);
  res[0][21]=a13;
  a25=(a20+a25);
  a25=(-a25);
  res[0][22]=a25;
  a18=(a18*a08);
  a20=(a20+a06);
  a20=(a20+a22);
  a18=(a18-a20);
  a12=(a12*a01);
  a18=(a18+a12);
  a00=(a00*a02);
  a18=(a18+a00);
  a16=(a16*a05);
  a18=(a18+a16);
  res[0][23]=a18;
  a15=(a15+a23);
  res[0][24]=a15;
  res[0][25]=a15;
  res[0][26]=a15;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_regressor(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_regressor_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_base_regressor_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_base_regressor_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_base_regressor_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_base_regressor_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_base_regressor_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_base_regressor_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_base_regressor_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "qdd";
    case 3: return "p";
    case 4: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_base_regressor_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "Y_b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_base_regressor_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s1;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_base_regressor_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_regressor_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_regressor_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_gravity_regressor:(q[3],g_s[3])->(Y_G[3x6]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=arg[0][0];
  a1=slopesim_arm_sin(a0);
  a2=arg[1][0];
  a3=(a1*a2);
  a4=slopesim_arm_cos(a0);
  a5=arg[1][2];
  a6=(a4*a5);
  a3=(a3-a6);
  res[0][0]=a3;
  a3=((casadi_real)0.);
  res[0][1]=a3;
  res[0][2]=a3;
  a4=(a4*a2);
  a1=(a1*a5);
  a4=(a4+a1);
  res[0][3]=a4;
  res[0][4]=a3;
  res[0][5]=a3;
  a4=arg[0][1];
  a0=(a0+a4);
  a4=slopesim_arm_sin(a0);
  a1=(a4*a2);
  a6=slopesim_arm_cos(a0);
  a7=(a6*a5);
  a1=(a1-a7);
  res[0][6]=a1;
  res[0][7]=a1;
  res[0][8]=a3;
  a6=(a6*a2);
  a4=(a4*a5);
  a6=(a6+a4);
  res[0][9]=a6;
  res[0][10]=a6;
  res[0][11]=a3;
  a3=arg[0][2];
  a0=(a0+a3);
  a3=slopesim_arm_sin(a0);
  a6=(a3*a2);
  a0=slopesim_arm_cos(a0);
  a4=(a0*a5);
  a6=(a6-a4);
  res[0][12]=a6;
  res[0][13]=a6;
  res[0][14]=a6;
  a0=(a0*a2);
  a3=(a3*a5);
  a0=(a0+a3);
  res[0][15]=a0;
  res[0][16]=a0;
  res[0][17]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_regressor(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f14(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_regressor_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_regressor_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_regressor_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_gravity_regressor_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_regressor_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_gravity_regressor_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_gravity_regressor_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_regressor_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_gravity_regressor_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "Y_G";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_regressor_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_gravity_regressor_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s8;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_regressor_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_gravity_regressor_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_energy_regressor:(q[3],qd[3],p[17],g_s[3])->(Y_T[1x12],Y_V[1x12]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=((casadi_real)0.);
  res[0][0]=a00;
  res[0][1]=a00;
  res[0][2]=a00;
  a01=((casadi_real)5.0000000000000000e-01);
  a02=arg[1][0];
  a03=casadi_sq(a02);
  a03=(a01*a03);
  res[0][3]=a03;
  a04=arg[2][6];
  a05=casadi_sq(a04);
  a03=(a03*a05);
  res[0][4]=a03;
  a05=(a04*a02);
  a06=arg[1][1];
  a02=(a02+a06);
  a06=(a05*a02);
  a07=arg[0][0];
  a08=slopesim_arm_cos(a07);
  a09=arg[0][1];
  a09=(a07+a09);
  a10=slopesim_arm_cos(a09);
  a11=(a08*a10);
  a07=slopesim_arm_sin(a07);
  a12=slopesim_arm_sin(a09);
  a13=(a07*a12);
  a11=(a11+a13);
  a11=(a06*a11);
  res[0][5]=a11;
  a13=(a12*a08);
  a14=(a10*a07);
  a13=(a13-a14);
  a06=(a06*a13);
  a06=(-a06);
  res[0][6]=a06;
  a06=casadi_sq(a02);
  a06=(a01*a06);
  res[0][7]=a06;
  a13=arg[2][7];
  a11=(a11*a13);
  a03=(a03+a11);
  a11=casadi_sq(a13);
  a06=(a06*a11);
  a03=(a03+a06);
  res[0][8]=a03;
  a03=arg[1][2];
  a03=(a02+a03);
  a05=(a05*a03);
  a06=arg[0][2];
  a09=(a09+a06);
  a06=slopesim_arm_cos(a09);
  a11=(a08*a06);
  a09=slopesim_arm_sin(a09);
  a14=(a07*a09);
  a11=(a11+a14);
  a11=(a05*a11);
  a02=(a13*a02);
  a02=(a02*a03);
  a14=(a10*a06);
  a15=(a12*a09);
  a14=(a14+a15);
  a14=(a02*a14);
  a11=(a11+a14);
  res[0][9]=a11;
  a11=(a09*a08);
  a14=(a06*a07);
  a11=(a11-a14);
  a05=(a05*a11);
  a11=(a09*a10);
  a14=(a06*a12);
  a11=(a11-a14);
  a02=(a02*a11);
  a05=(a05+a02);
  a05=(-a05);
  res[0][10]=a05;
  a03=casadi_sq(a03);
  a01=(a01*a03);
  res[0][11]=a01;
  a01=arg[2][12];
  a03=arg[3][0];
  a01=(a01*a03);
  a05=arg[2][13];
  a02=arg[3][2];
  a05=(a05*a02);
  a01=(a01+a05);
  a05=(-a01);
  res[1][0]=a05;
  a05=(a07*a02);
  a11=(a08*a03);
  a14=(a05+a11);
  a14=(-a14);
  res[1][1]=a14;
  a07=(a07*a03);
  a08=(a08*a02);
  a07=(a07-a08);
  res[1][2]=a07;
  res[1][3]=a00;
  a05=(a05*a04);
  a01=(a01+a05);
  a11=(a11*a04);
  a01=(a01+a11);
  a11=(-a01);
  res[1][4]=a11;
  a11=(a10*a03);
  a04=(a12*a02);
  a05=(a11+a04);
  a05=(-a05);
  res[1][5]=a05;
  a12=(a12*a03);
  a10=(a10*a02);
  a12=(a12-a10);
  res[1][6]=a12;
  res[1][7]=a00;
  a11=(a11*a13);
  a01=(a01+a11);
  a04=(a04*a13);
  a01=(a01+a04);
  a01=(-a01);
  res[1][8]=a01;
  a01=(a06*a03);
  a04=(a09*a02);
  a01=(a01+a04);
  a01=(-a01);
  res[1][9]=a01;
  a09=(a09*a03);
  a06=(a06*a02);
  a09=(a09-a06);
  res[1][10]=a09;
  res[1][11]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_energy_regressor(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f15(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_energy_regressor_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_energy_regressor_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_energy_regressor_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_energy_regressor_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_energy_regressor_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_energy_regressor_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_energy_regressor_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_energy_regressor_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    case 3: return "g_s";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_energy_regressor_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "Y_T";
    case 1: return "Y_V";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_energy_regressor_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_energy_regressor_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_energy_regressor_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_energy_regressor_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_inertial_parameters:(p[17])->(pi[12],beta[9]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12;
  a00=arg[0][0];
  res[0][0]=a00;
  a01=arg[0][3];
  a02=(a01*a00);
  res[0][1]=a02;
  a03=arg[0][14];
  a04=(a03*a00);
  res[0][2]=a04;
  a05=arg[0][9];
  a01=casadi_sq(a01);
  a03=casadi_sq(a03);
  a01=(a01+a03);
  a00=(a00*a01);
  a05=(a05+a00);
  res[0][3]=a05;
  a00=arg[0][1];
  res[0][4]=a00;
  a01=arg[0][4];
  a03=(a01*a00);
  res[0][5]=a03;
  a06=arg[0][15];
  a07=(a06*a00);
  res[0][6]=a07;
  a08=arg[0][10];
  a01=casadi_sq(a01);
  a06=casadi_sq(a06);
  a01=(a01+a06);
  a01=(a00*a01);
  a08=(a08+a01);
  res[0][7]=a08;
  a01=arg[0][2];
  res[0][8]=a01;
  a06=arg[0][5];
  a09=(a06*a01);
  res[0][9]=a09;
  a10=arg[0][16];
  a11=(a10*a01);
  res[0][10]=a11;
  a12=arg[0][11];
  a06=casadi_sq(a06);
  a10=casadi_sq(a10);
  a06=(a06+a10);
  a06=(a01*a06);
  a12=(a12+a06);
  res[0][11]=a12;
  a00=(a00+a01);
  a06=arg[0][6];
  a10=(a00*a06);
  a02=(a02+a10);
  res[1][0]=a02;
  res[1][1]=a04;
  a06=casadi_sq(a06);
  a00=(a00*a06);
  a05=(a05+a00);
  res[1][2]=a05;
  a05=arg[0][7];
  a00=(a05*a01);
  a03=(a03+a00);
  res[1][3]=a03;
  res[1][4]=a07;
  a05=casadi_sq(a05);
  a01=(a01*a05);
  a08=(a08+a01);
  res[1][5]=a08;
  res[1][6]=a09;
  res[1][7]=a11;
  res[1][8]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertial_parameters(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f16(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertial_parameters_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_inertial_parameters_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_inertial_parameters_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_inertial_parameters_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_inertial_parameters_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_inertial_parameters_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_inertial_parameters_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_inertial_parameters_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_inertial_parameters_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "pi";
    case 1: return "beta";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_inertial_parameters_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_inertial_parameters_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s10;
    case 1: return casadi_s11;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertial_parameters_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_inertial_parameters_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_gravity_torque:(q[4],p[17],ps[10],g_b[3])->(G[4]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32;
  a00=arg[0][0];
  a01=slopesim_arm_sin(a00);
  a02=arg[3][0];
  a03=(a01*a02);
  a04=arg[1][1];
  a05=arg[0][1];
  a06=arg[0][2];
  a06=(a05+a06);
  a07=slopesim_arm_cos(a06);
  a08=arg[1][4];
  a09=(a07*a08);
  a10=slopesim_arm_sin(a06);
  a11=arg[1][15];
  a12=(a10*a11);
  a09=(a09-a12);
  a12=slopesim_arm_cos(a05);
  a13=arg[1][6];
  a14=(a12*a13);
  a15=(a09+a14);
  a16=arg[1][12];
  a17=(a15+a16);
  a17=(a04*a17);
  a18=(a03*a17);
  a19=arg[2][6];
  a20=arg[2][7];
  a19=(a19*a20);
  a20=(a03*a19);
  a18=(a18+a20);
  a20=arg[1][2];
  a21=arg[0][3];
  a06=(a06+a21);
  a21=slopesim_arm_cos(a06);
  a22=arg[1][5];
  a23=(a21*a22);
  a06=slopesim_arm_sin(a06);
  a24=arg[1][16];
  a25=(a06*a24);
  a23=(a23-a25);
  a25=arg[1][7];
  a26=(a07*a25);
  a26=(a23+a26);
  a14=(a26+a14);
  a27=(a14+a16);
  a27=(a20*a27);
  a28=(a03*a27);
  a18=(a18+a28);
  a28=arg[1][0];
  a29=arg[1][3];
  a30=(a12*a29);
  a05=slopesim_arm_sin(a05);
  a31=arg[1][14];
  a32=(a05*a31);
  a30=(a30-a32);
  a16=(a30+a16);
  a16=(a28*a16);
  a03=(a03*a16);
  a18=(a18+a03);
  a00=slopesim_arm_cos(a00);
  a03=arg[3][1];
  a32=(a00*a03);
  a17=(a17*a32);
  a18=(a18-a17);
  a19=(a19*a32);
  a18=(a18-a19);
  a27=(a27*a32);
  a18=(a18-a27);
  a32=(a32*a16);
  a18=(a18-a32);
  res[0][0]=a18;
  a00=(a00*a02);
  a12=(a12*a31);
  a29=(a05*a29);
  a12=(a12+a29);
  a12=(a28*a12);
  a29=(a00*a12);
  a31=arg[3][2];
  a02=(a31*a04);
  a15=(a15*a02);
  a18=(a31*a20);
  a14=(a14*a18);
  a15=(a15+a14);
  a29=(a29-a15);
  a05=(a05*a13);
  a07=(a07*a11);
  a08=(a10*a08);
  a07=(a07+a08);
  a08=(a05+a07);
  a08=(a04*a08);
  a11=(a00*a08);
  a29=(a29+a11);
  a21=(a21*a24);
  a06=(a06*a22);
  a21=(a21+a06);
  a10=(a10*a25);
  a10=(a21+a10);
  a05=(a05+a10);
  a05=(a20*a05);
  a25=(a00*a05);
  a29=(a29+a25);
  a01=(a01*a03);
  a12=(a12*a01);
  a29=(a29+a12);
  a08=(a01*a08);
  a29=(a29+a08);
  a05=(a01*a05);
  a29=(a29+a05);
  a30=(a30*a31);
  a30=(a30*a28);
  a29=(a29-a30);
  res[0][1]=a29;
  a07=(a07*a04);
  a04=(a00*a07);
  a09=(a09*a02);
  a26=(a26*a18);
  a09=(a09+a26);
  a04=(a04-a09);
  a10=(a10*a20);
  a09=(a00*a10);
  a04=(a04+a09);
  a07=(a01*a07);
  a04=(a04+a07);
  a10=(a01*a10);
  a04=(a04+a10);
  res[0][2]=a04;
  a21=(a21*a20);
  a00=(a00*a21);
  a23=(a23*a18);
  a00=(a00-a23);
  a01=(a01*a21);
  a00=(a00+a01);
  res[0][3]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_gravity_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f17(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_gravity_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_gravity_torque_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_gravity_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_gravity_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_gravity_torque_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_gravity_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_gravity_torque_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_gravity_torque_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    case 2: return "ps";
    case 3: return "g_b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_gravity_torque_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "G";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_gravity_torque_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s1;
    case 2: return casadi_s13;
    case 3: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_gravity_torque_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_gravity_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_gravity_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_inertia_matrix:(q[4],p[17],ps[10])->(D[4x4]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=arg[2][9];
  a01=arg[0][1];
  a02=slopesim_arm_sin(a01);
  a03=casadi_sq(a02);
  a04=arg[2][0];
  a05=(a03*a04);
  a00=(a00+a05);
  a05=arg[0][2];
  a05=(a01+a05);
  a06=arg[0][3];
  a06=(a05+a06);
  a07=slopesim_arm_sin(a06);
  a08=casadi_sq(a07);
  a09=arg[2][2];
  a10=(a08*a09);
  a00=(a00+a10);
  a06=slopesim_arm_cos(a06);
  a10=casadi_sq(a06);
  a11=arg[2][5];
  a12=(a10*a11);
  a00=(a00+a12);
  a12=arg[0][0];
  a13=slopesim_arm_sin(a12);
  a14=casadi_sq(a13);
  a15=arg[2][6];
  a16=arg[2][7];
  a16=casadi_sq(a16);
  a15=(a15*a16);
  a16=(a14*a15);
  a00=(a00+a16);
  a16=arg[1][0];
  a01=slopesim_arm_cos(a01);
  a17=arg[1][3];
  a18=(a01*a17);
  a19=arg[1][14];
  a20=(a02*a19);
  a18=(a18-a20);
  a20=arg[1][12];
  a21=(a18+a20);
  a21=casadi_sq(a21);
  a21=(a16*a21);
  a22=(a14*a21);
  a00=(a00+a22);
  a22=arg[1][1];
  a23=arg[1][6];
  a24=(a01*a23);
  a25=slopesim_arm_cos(a05);
  a26=arg[1][4];
  a27=(a25*a26);
  a05=slopesim_arm_sin(a05);
  a28=arg[1][15];
  a29=(a05*a28);
  a27=(a27-a29);
  a29=(a24+a27);
  a30=(a29+a20);
  a30=casadi_sq(a30);
  a30=(a22*a30);
  a31=(a14*a30);
  a00=(a00+a31);
  a31=arg[1][2];
  a32=arg[1][5];
  a33=(a06*a32);
  a34=arg[1][16];
  a35=(a07*a34);
  a33=(a33-a35);
  a35=arg[1][7];
  a36=(a25*a35);
  a36=(a33+a36);
  a24=(a24+a36);
  a20=(a24+a20);
  a20=casadi_sq(a20);
  a20=(a31*a20);
  a37=(a14*a20);
  a00=(a00+a37);
  a12=slopesim_arm_cos(a12);
  a37=casadi_sq(a12);
  a15=(a15*a37);
  a00=(a00+a15);
  a21=(a37*a21);
  a00=(a00+a21);
  a30=(a37*a30);
  a00=(a00+a30);
  a20=(a37*a20);
  a00=(a00+a20);
  a20=casadi_sq(a01);
  a30=arg[2][3];
  a21=(a20*a30);
  a00=(a00+a21);
  a21=casadi_sq(a05);
  a15=arg[2][1];
  a38=(a21*a15);
  a00=(a00+a38);
  a38=casadi_sq(a25);
  a39=arg[2][4];
  a40=(a38*a39);
  a00=(a00+a40);
  res[0][0]=a00;
  a00=(a02*a01);
  a40=(a12*a00);
  a41=(a40*a04);
  a40=(a40*a30);
  a41=(a41-a40);
  a41=(a13*a41);
  a40=(a07*a06);
  a42=(a13*a40);
  a43=(a42*a09);
  a42=(a42*a11);
  a43=(a43-a42);
  a43=(a12*a43);
  a40=(a12*a40);
  a42=(a40*a09);
  a40=(a40*a11);
  a42=(a42-a40);
  a42=(a13*a42);
  a43=(a43-a42);
  a42=(a05*a25);
  a40=(a13*a42);
  a44=(a40*a15);
  a40=(a40*a39);
  a44=(a44-a40);
  a44=(a12*a44);
  a44=(a43+a44);
  a42=(a12*a42);
  a40=(a42*a15);
  a42=(a42*a39);
  a40=(a40-a42);
  a40=(a13*a40);
  a44=(a44-a40);
  a41=(a41-a44);
  a00=(a13*a00);
  a40=(a00*a04);
  a00=(a00*a30);
  a40=(a40-a00);
  a40=(a12*a40);
  a41=(a41-a40);
  res[0][1]=a41;
  a44=(-a44);
  res[0][2]=a44;
  a43=(-a43);
  res[0][3]=a43;
  res[0][4]=a41;
  a41=arg[1][11];
  a40=(a14*a41);
  a10=(a10*a09);
  a09=(a37*a10);
  a40=(a40+a09);
  a08=(a08*a11);
  a11=(a37*a08);
  a40=(a40+a11);
  a40=(a13*a40);
  a11=(a13*a12);
  a09=(a11*a10);
  a00=(a11*a08);
  a09=(a09+a00);
  a00=(a11*a41);
  a09=(a09-a00);
  a00=(a12*a09);
  a40=(a40-a00);
  a40=(a13*a40);
  a09=(a13*a09);
  a10=(a14*a10);
  a08=(a14*a08);
  a10=(a10+a08);
  a41=(a37*a41);
  a10=(a10+a41);
  a10=(a12*a10);
  a09=(a09-a10);
  a09=(a12*a09);
  a40=(a40-a09);
  a09=arg[1][10];
  a10=(a14*a09);
  a38=(a38*a15);
  a15=(a37*a38);
  a10=(a10+a15);
  a21=(a21*a39);
  a39=(a37*a21);
  a10=(a10+a39);
  a10=(a13*a10);
  a39=(a11*a38);
  a15=(a11*a21);
  a39=(a39+a15);
  a15=(a11*a09);
  a39=(a39-a15);
  a15=(a12*a39);
  a10=(a10-a15);
  a10=(a13*a10);
  a10=(a40+a10);
  a39=(a13*a39);
  a38=(a14*a38);
  a21=(a14*a21);
  a38=(a38+a21);
  a09=(a37*a09);
  a38=(a38+a09);
  a38=(a12*a38);
  a39=(a39-a38);
  a39=(a12*a39);
  a10=(a10-a39);
  a39=arg[1][9];
  a38=(a14*a39);
  a20=(a20*a04);
  a04=(a37*a20);
  a38=(a38+a04);
  a03=(a03*a30);
  a30=(a37*a03);
  a38=(a38+a30);
  a38=(a13*a38);
  a30=(a20*a11);
  a04=(a03*a11);
  a30=(a30+a04);
  a11=(a11*a39);
  a30=(a30-a11);
  a11=(a12*a30);
  a38=(a38-a11);
  a38=(a13*a38);
  a38=(a10+a38);
  a17=(a02*a17);
  a01=(a01*a19);
  a17=(a17+a01);
  a17=casadi_sq(a17);
  a17=(a16*a17);
  a01=(a14*a17);
  a38=(a38+a01);
  a02=(a02*a23);
  a26=(a05*a26);
  a25=(a25*a28);
  a26=(a26+a25);
  a25=(a02+a26);
  a28=casadi_sq(a25);
  a28=(a22*a28);
  a23=(a14*a28);
  a38=(a38+a23);
  a07=(a07*a32);
  a06=(a06*a34);
  a07=(a07+a06);
  a05=(a05*a35);
  a05=(a07+a05);
  a02=(a02+a05);
  a35=casadi_sq(a02);
  a35=(a31*a35);
  a06=(a14*a35);
  a38=(a38+a06);
  a17=(a37*a17);
  a38=(a38+a17);
  a28=(a37*a28);
  a38=(a38+a28);
  a35=(a37*a35);
  a38=(a38+a35);
  a18=casadi_sq(a18);
  a16=(a16*a18);
  a38=(a38+a16);
  a16=casadi_sq(a29);
  a16=(a22*a16);
  a38=(a38+a16);
  a16=casadi_sq(a24);
  a16=(a31*a16);
  a38=(a38+a16);
  a13=(a13*a30);
  a20=(a14*a20);
  a03=(a14*a03);
  a20=(a20+a03);
  a39=(a37*a39);
  a20=(a20+a39);
  a20=(a12*a20);
  a13=(a13-a20);
  a12=(a12*a13);
  a38=(a38-a12);
  res[0][5]=a38;
  a25=(a25*a26);
  a25=(a25*a22);
  a38=(a14*a25);
  a38=(a10+a38);
  a02=(a02*a31);
  a12=(a05*a02);
  a13=(a14*a12);
  a38=(a38+a13);
  a25=(a37*a25);
  a38=(a38+a25);
  a12=(a37*a12);
  a38=(a38+a12);
  a24=(a24*a31);
  a12=(a36*a24);
  a38=(a38+a12);
  a29=(a27*a29);
  a29=(a29*a22);
  a38=(a38+a29);
  res[0][6]=a38;
  a02=(a02*a07);
  a29=(a14*a02);
  a29=(a40+a29);
  a02=(a37*a02);
  a29=(a29+a02);
  a24=(a33*a24);
  a29=(a29+a24);
  res[0][7]=a29;
  res[0][8]=a44;
  res[0][9]=a38;
  a26=casadi_sq(a26);
  a26=(a22*a26);
  a38=(a14*a26);
  a10=(a10+a38);
  a38=casadi_sq(a05);
  a38=(a31*a38);
  a44=(a14*a38);
  a10=(a10+a44);
  a26=(a37*a26);
  a10=(a10+a26);
  a38=(a37*a38);
  a10=(a10+a38);
  a27=casadi_sq(a27);
  a22=(a22*a27);
  a10=(a10+a22);
  a22=casadi_sq(a36);
  a22=(a31*a22);
  a10=(a10+a22);
  res[0][10]=a10;
  a05=(a05*a07);
  a05=(a05*a31);
  a10=(a14*a05);
  a10=(a40+a10);
  a05=(a37*a05);
  a10=(a10+a05);
  a36=(a33*a36);
  a36=(a36*a31);
  a10=(a10+a36);
  res[0][11]=a10;
  res[0][12]=a43;
  res[0][13]=a29;
  res[0][14]=a10;
  a07=casadi_sq(a07);
  a07=(a31*a07);
  a14=(a14*a07);
  a40=(a40+a14);
  a37=(a37*a07);
  a40=(a40+a37);
  a33=casadi_sq(a33);
  a31=(a31*a33);
  a40=(a40+a31);
  res[0][15]=a40;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_inertia_matrix(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f18(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_inertia_matrix_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_inertia_matrix_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_inertia_matrix_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_inertia_matrix_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_inertia_matrix_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_inertia_matrix_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_inertia_matrix_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_inertia_matrix_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    case 2: return "ps";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_inertia_matrix_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "D";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_inertia_matrix_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s1;
    case 2: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_inertia_matrix_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s14;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_inertia_matrix_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_inertia_matrix_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_coriolis_vector:(q[4],qd[4],p[17],ps[10])->(h[4]) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81;
  a00=arg[0][0];
  a01=slopesim_arm_sin(a00);
  a02=arg[1][1];
  a03=(a01*a02);
  a04=arg[0][1];
  a05=slopesim_arm_cos(a04);
  a06=casadi_sq(a05);
  a07=arg[3][0];
  a08=(a06*a07);
  a00=slopesim_arm_cos(a00);
  a09=(a01*a00);
  a10=(a08*a09);
  a11=slopesim_arm_sin(a04);
  a12=casadi_sq(a11);
  a13=arg[3][3];
  a14=(a12*a13);
  a15=(a14*a09);
  a10=(a10+a15);
  a15=arg[2][9];
  a16=(a09*a15);
  a10=(a10-a16);
  a16=(a03*a10);
  a17=(a11*a05);
  a18=(a01*a17);
  a19=(a18*a07);
  a18=(a18*a13);
  a19=(a19-a18);
  a18=arg[1][0];
  a20=(a19*a18);
  a21=(a16+a20);
  a22=casadi_sq(a00);
  a23=(a22*a15);
  a24=casadi_sq(a01);
  a25=(a24*a08);
  a23=(a23+a25);
  a25=(a24*a14);
  a23=(a23+a25);
  a25=(a00*a02);
  a26=(a23*a25);
  a21=(a21-a26);
  a26=(a03*a21);
  a20=(a03*a20);
  a26=(a26+a20);
  a17=(a17*a00);
  a20=(a17*a07);
  a17=(a17*a13);
  a20=(a20-a17);
  a17=(a20*a18);
  a27=(a17*a25);
  a26=(a26+a27);
  a27=arg[1][2];
  a28=(a01*a27);
  a29=(a03+a28);
  a30=arg[0][2];
  a04=(a04+a30);
  a30=slopesim_arm_sin(a04);
  a31=slopesim_arm_cos(a04);
  a32=(a30*a31);
  a33=(a01*a32);
  a34=arg[3][1];
  a35=(a33*a34);
  a36=arg[3][4];
  a33=(a33*a36);
  a35=(a35-a33);
  a33=(a35*a18);
  a37=(a29*a33);
  a26=(a26+a37);
  a37=casadi_sq(a31);
  a38=(a37*a34);
  a39=(a09*a38);
  a40=casadi_sq(a30);
  a41=(a40*a36);
  a42=(a09*a41);
  a39=(a39+a42);
  a42=arg[2][10];
  a43=(a09*a42);
  a39=(a39-a43);
  a43=(a29*a39);
  a33=(a33+a43);
  a44=(a00*a27);
  a45=(a44+a25);
  a46=(a22*a42);
  a47=(a24*a38);
  a46=(a46+a47);
  a47=(a24*a41);
  a46=(a46+a47);
  a47=(a45*a46);
  a33=(a33-a47);
  a47=(a29*a33);
  a26=(a26+a47);
  a32=(a32*a00);
  a47=(a32*a34);
  a32=(a32*a36);
  a47=(a47-a32);
  a32=(a47*a18);
  a48=(a45*a32);
  a26=(a26+a48);
  a48=arg[1][3];
  a49=(a01*a48);
  a50=(a29+a49);
  a51=arg[0][3];
  a04=(a04+a51);
  a51=slopesim_arm_sin(a04);
  a04=slopesim_arm_cos(a04);
  a52=(a51*a04);
  a53=(a01*a52);
  a54=arg[3][2];
  a55=(a53*a54);
  a56=arg[3][5];
  a53=(a53*a56);
  a55=(a55-a53);
  a53=(a55*a18);
  a57=(a50*a53);
  a26=(a26+a57);
  a57=casadi_sq(a04);
  a58=(a57*a54);
  a59=(a09*a58);
  a60=casadi_sq(a51);
  a61=(a60*a56);
  a62=(a09*a61);
  a59=(a59+a62);
  a62=arg[2][11];
  a09=(a09*a62);
  a59=(a59-a09);
  a09=(a50*a59);
  a53=(a53+a09);
  a63=(a00*a48);
  a64=(a45+a63);
  a65=(a22*a62);
  a66=(a24*a58);
  a65=(a65+a66);
  a66=(a24*a61);
  a65=(a65+a66);
  a66=(a64*a65);
  a53=(a53-a66);
  a66=(a50*a53);
  a26=(a26+a66);
  a52=(a52*a00);
  a66=(a52*a54);
  a52=(a52*a56);
  a66=(a66-a52);
  a52=(a66*a18);
  a67=(a64*a52);
  a26=(a26+a67);
  a10=(a10*a25);
  a17=(a17-a10);
  a08=(a22*a08);
  a14=(a22*a14);
  a08=(a08+a14);
  a15=(a24*a15);
  a08=(a08+a15);
  a15=(a03*a08);
  a17=(a17+a15);
  a15=(a17*a25);
  a26=(a26+a15);
  a38=(a22*a38);
  a41=(a22*a41);
  a38=(a38+a41);
  a42=(a24*a42);
  a38=(a38+a42);
  a42=(a29*a38);
  a32=(a32+a42);
  a42=(a39*a45);
  a32=(a32-a42);
  a42=(a45*a32);
  a26=(a26+a42);
  a58=(a22*a58);
  a22=(a22*a61);
  a58=(a58+a22);
  a24=(a24*a62);
  a58=(a58+a24);
  a24=(a50*a58);
  a52=(a52+a24);
  a24=(a59*a64);
  a52=(a52-a24);
  a24=(a64*a52);
  a26=(a26+a24);
  a24=arg[2][5];
  a62=(a51*a24);
  a22=arg[2][16];
  a61=(a04*a22);
  a62=(a62+a61);
  a61=(a62*a63);
  a42=arg[2][7];
  a41=(a30*a42);
  a41=(a62+a41);
  a15=(a41*a44);
  a61=(a61+a15);
  a15=arg[2][6];
  a14=(a11*a15);
  a67=(a41+a14);
  a68=(a67*a25);
  a61=(a61+a68);
  a04=(a04*a24);
  a51=(a51*a22);
  a04=(a04-a51);
  a42=(a31*a42);
  a42=(a04+a42);
  a15=(a05*a15);
  a51=(a42+a15);
  a22=arg[2][12];
  a24=(a51+a22);
  a68=(a01*a18);
  a69=(a24*a68);
  a61=(a61+a69);
  a61=(a18*a61);
  a69=(a04*a49);
  a70=(a42*a28);
  a70=(a69+a70);
  a71=(a03*a51);
  a71=(a70+a71);
  a72=(a00*a18);
  a73=(a67*a72);
  a71=(a71+a73);
  a71=(a02*a71);
  a61=(a61+a71);
  a71=(a03*a42);
  a70=(a70+a71);
  a71=(a41*a72);
  a70=(a70+a71);
  a70=(a27*a70);
  a61=(a61+a70);
  a70=(a03*a04);
  a69=(a69+a70);
  a70=(a04*a28);
  a69=(a69+a70);
  a70=(a62*a72);
  a69=(a69+a70);
  a69=(a48*a69);
  a61=(a61+a69);
  a69=arg[2][2];
  a70=(a24*a69);
  a71=(a61*a70);
  a71=(a71*a00);
  a26=(a26-a71);
  a71=arg[2][3];
  a73=(a05*a71);
  a74=arg[2][14];
  a75=(a11*a74);
  a73=(a73-a75);
  a75=(a73+a22);
  a76=(a75*a68);
  a11=(a11*a71);
  a05=(a05*a74);
  a11=(a11+a05);
  a05=(a11*a00);
  a05=(a05*a02);
  a76=(a76+a05);
  a76=(a18*a76);
  a05=(a03*a73);
  a74=(a11*a72);
  a05=(a05+a74);
  a05=(a02*a05);
  a76=(a76+a05);
  a05=arg[2][0];
  a74=(a75*a05);
  a71=(a76*a74);
  a71=(a71*a00);
  a26=(a26-a71);
  a71=arg[2][4];
  a77=(a30*a71);
  a78=arg[2][15];
  a79=(a31*a78);
  a77=(a77+a79);
  a79=(a44*a77);
  a14=(a77+a14);
  a80=(a25*a14);
  a79=(a79+a80);
  a31=(a31*a71);
  a30=(a30*a78);
  a31=(a31-a30);
  a15=(a31+a15);
  a22=(a15+a22);
  a30=(a68*a22);
  a79=(a79+a30);
  a79=(a18*a79);
  a30=(a28*a31);
  a78=(a03*a15);
  a78=(a30+a78);
  a71=(a72*a14);
  a78=(a78+a71);
  a78=(a02*a78);
  a79=(a79+a78);
  a78=(a03*a31);
  a30=(a30+a78);
  a78=(a72*a77);
  a30=(a30+a78);
  a30=(a27*a30);
  a79=(a79+a30);
  a30=(a00*a79);
  a78=arg[2][1];
  a71=(a22*a78);
  a30=(a30*a71);
  a26=(a26-a30);
  a30=(a03*a14);
  a80=(a28*a77);
  a30=(a30+a80);
  a22=(a72*a22);
  a30=(a30-a22);
  a30=(a18*a30);
  a22=(a68*a14);
  a80=(a44*a31);
  a81=(a25*a15);
  a81=(a80+a81);
  a22=(a22-a81);
  a22=(a02*a22);
  a30=(a30+a22);
  a22=(a68*a77);
  a81=(a31*a25);
  a80=(a80+a81);
  a22=(a22-a80);
  a22=(a27*a22);
  a30=(a30+a22);
  a22=(a01*a30);
  a22=(a22*a71);
  a26=(a26-a22);
  a70=(a01*a70);
  a22=(a03*a67);
  a49=(a62*a49);
  a22=(a22+a49);
  a28=(a41*a28);
  a22=(a22+a28);
  a24=(a24*a72);
  a22=(a22-a24);
  a22=(a18*a22);
  a24=(a67*a68);
  a63=(a04*a63);
  a28=(a42*a44);
  a28=(a63+a28);
  a49=(a51*a25);
  a49=(a28+a49);
  a24=(a24-a49);
  a24=(a02*a24);
  a22=(a22+a24);
  a24=(a41*a68);
  a49=(a42*a25);
  a28=(a28+a49);
  a24=(a24-a28);
  a24=(a27*a24);
  a22=(a22+a24);
  a24=(a62*a68);
  a44=(a04*a44);
  a63=(a63+a44);
  a44=(a04*a25);
  a63=(a63+a44);
  a24=(a24-a63);
  a24=(a48*a24);
  a22=(a22+a24);
  a70=(a70*a22);
  a26=(a26-a70);
  a74=(a01*a74);
  a70=(a03*a11);
  a72=(a72*a75);
  a70=(a70-a72);
  a70=(a18*a70);
  a68=(a11*a68);
  a72=(a73*a00);
  a72=(a72*a02);
  a68=(a68-a72);
  a68=(a02*a68);
  a70=(a70+a68);
  a74=(a74*a70);
  a26=(a26-a74);
  res[0][0]=a26;
  a26=(a64*a18);
  a58=(a26*a58);
  a66=(a50*a66);
  a55=(a55*a64);
  a66=(a66-a55);
  a57=(a57*a56);
  a60=(a60*a54);
  a57=(a57+a60);
  a57=(a18*a57);
  a66=(a66+a57);
  a64=(a66*a64);
  a58=(a58-a64);
  a09=(a09*a18);
  a58=(a58+a09);
  a53=(a53*a18);
  a58=(a58-a53);
  a58=(a01*a58);
  a26=(a26*a59);
  a52=(a52*a18);
  a26=(a26+a52);
  a66=(a66*a50);
  a26=(a26-a66);
  a50=(a50*a65);
  a50=(a50*a18);
  a26=(a26+a50);
  a26=(a00*a26);
  a58=(a58-a26);
  a26=(a45*a18);
  a38=(a26*a38);
  a47=(a29*a47);
  a35=(a35*a45);
  a47=(a47-a35);
  a37=(a37*a36);
  a40=(a40*a34);
  a37=(a37+a40);
  a37=(a18*a37);
  a47=(a47+a37);
  a45=(a47*a45);
  a38=(a38-a45);
  a43=(a43*a18);
  a38=(a38+a43);
  a33=(a33*a18);
  a38=(a38-a33);
  a38=(a01*a38);
  a38=(a58+a38);
  a26=(a26*a39);
  a32=(a32*a18);
  a26=(a26+a32);
  a47=(a47*a29);
  a26=(a26-a47);
  a29=(a29*a46);
  a29=(a29*a18);
  a26=(a26+a29);
  a26=(a00*a26);
  a38=(a38-a26);
  a16=(a16*a18);
  a20=(a03*a20);
  a06=(a06*a13);
  a12=(a12*a07);
  a06=(a06+a12);
  a06=(a18*a06);
  a20=(a20+a06);
  a19=(a19*a25);
  a20=(a20-a19);
  a19=(a20*a25);
  a16=(a16-a19);
  a21=(a21*a18);
  a16=(a16-a21);
  a08=(a08*a25);
  a08=(a08*a18);
  a16=(a16+a08);
  a16=(a01*a16);
  a16=(a38+a16);
  a08=(a62*a48);
  a25=(a41*a27);
  a25=(a08+a25);
  a21=(a67*a02);
  a21=(a25+a21);
  a21=(a02*a21);
  a19=(a41*a02);
  a25=(a25+a19);
  a25=(a27*a25);
  a21=(a21+a25);
  a25=(a62*a02);
  a08=(a08+a25);
  a25=(a62*a27);
  a08=(a08+a25);
  a48=(a48*a08);
  a21=(a21+a48);
  a21=(a69*a21);
  a51=(a51*a21);
  a16=(a16-a51);
  a51=(a77*a27);
  a48=(a14*a02);
  a48=(a51+a48);
  a48=(a02*a48);
  a08=(a77*a02);
  a51=(a51+a08);
  a27=(a27*a51);
  a48=(a48+a27);
  a48=(a78*a48);
  a15=(a48*a15);
  a16=(a16-a15);
  a14=(a14*a78);
  a79=(a01*a79);
  a15=(a14*a79);
  a16=(a16+a15);
  a30=(a30*a00);
  a14=(a14*a30);
  a16=(a16-a14);
  a67=(a67*a69);
  a61=(a01*a61);
  a14=(a67*a61);
  a16=(a16+a14);
  a22=(a22*a00);
  a67=(a67*a22);
  a16=(a16-a67);
  a10=(a10*a18);
  a17=(a17*a18);
  a10=(a10+a17);
  a20=(a03*a20);
  a10=(a10-a20);
  a03=(a03*a23);
  a03=(a03*a18);
  a10=(a10+a03);
  a10=(a00*a10);
  a16=(a16-a10);
  a11=(a11*a05);
  a01=(a01*a11);
  a01=(a01*a76);
  a16=(a16+a01);
  a73=(a11*a73);
  a02=casadi_sq(a02);
  a73=(a73*a02);
  a16=(a16-a73);
  a11=(a11*a70);
  a11=(a11*a00);
  a16=(a16-a11);
  res[0][1]=a16;
  a42=(a42*a21);
  a38=(a38-a42);
  a48=(a48*a31);
  a38=(a38-a48);
  a77=(a77*a78);
  a79=(a79*a77);
  a38=(a38+a79);
  a30=(a30*a77);
  a38=(a38-a30);
  a41=(a41*a69);
  a30=(a61*a41);
  a38=(a38+a30);
  a41=(a22*a41);
  a38=(a38-a41);
  res[0][2]=a38;
  a04=(a04*a21);
  a58=(a58-a04);
  a62=(a62*a69);
  a61=(a61*a62);
  a58=(a58+a61);
  a22=(a22*a62);
  a58=(a58-a22);
  res[0][3]=a58;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_coriolis_vector(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f19(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_coriolis_vector_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_coriolis_vector_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_coriolis_vector_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_coriolis_vector_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_coriolis_vector_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_coriolis_vector_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_coriolis_vector_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_coriolis_vector_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    case 3: return "ps";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_coriolis_vector_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_coriolis_vector_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s1;
    case 3: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_coriolis_vector_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_coriolis_vector_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_coriolis_vector_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_all_terms:(q[4],qd[4],p[17],ps[10],g_b[3])->(D[4x4],h[4],G[4]) */
static int casadi_f20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82;
  a00=arg[0][1];
  a01=arg[0][2];
  a01=(a00+a01);
  a02=slopesim_arm_sin(a01);
  a03=casadi_sq(a02);
  a04=arg[3][1];
  a05=(a03*a04);
  a06=slopesim_arm_cos(a01);
  a07=casadi_sq(a06);
  a08=arg[3][4];
  a09=(a07*a08);
  a05=(a05+a09);
  a09=arg[0][3];
  a01=(a01+a09);
  a09=slopesim_arm_sin(a01);
  a10=casadi_sq(a09);
  a11=arg[3][2];
  a12=(a10*a11);
  a01=slopesim_arm_cos(a01);
  a13=casadi_sq(a01);
  a14=arg[3][5];
  a15=(a13*a14);
  a12=(a12+a15);
  a15=(a05+a12);
  a16=slopesim_arm_sin(a00);
  a17=casadi_sq(a16);
  a18=arg[3][0];
  a19=(a17*a18);
  a00=slopesim_arm_cos(a00);
  a20=casadi_sq(a00);
  a21=arg[3][3];
  a22=(a20*a21);
  a19=(a19+a22);
  a15=(a15+a19);
  a22=arg[3][9];
  a15=(a15+a22);
  a22=arg[0][0];
  a23=slopesim_arm_cos(a22);
  a24=casadi_sq(a23);
  a25=arg[2][1];
  a26=arg[2][6];
  a27=(a00*a26);
  a28=arg[2][4];
  a29=(a06*a28);
  a30=arg[2][15];
  a31=(a02*a30);
  a29=(a29-a31);
  a31=(a27+a29);
  a32=arg[2][12];
  a33=(a31+a32);
  a34=casadi_sq(a33);
  a34=(a25*a34);
  a35=(a24*a34);
  a15=(a15+a35);
  a35=arg[3][6];
  a36=arg[3][7];
  a37=casadi_sq(a36);
  a37=(a35*a37);
  a38=(a24*a37);
  a15=(a15+a38);
  a38=arg[2][2];
  a39=arg[2][5];
  a40=(a01*a39);
  a41=arg[2][16];
  a42=(a09*a41);
  a40=(a40-a42);
  a42=arg[2][7];
  a43=(a06*a42);
  a43=(a40+a43);
  a27=(a27+a43);
  a44=(a27+a32);
  a45=casadi_sq(a44);
  a45=(a38*a45);
  a46=(a24*a45);
  a15=(a15+a46);
  a46=arg[2][0];
  a47=arg[2][3];
  a48=(a00*a47);
  a49=arg[2][14];
  a50=(a16*a49);
  a48=(a48-a50);
  a32=(a48+a32);
  a50=casadi_sq(a32);
  a50=(a46*a50);
  a51=(a24*a50);
  a15=(a15+a51);
  a22=slopesim_arm_sin(a22);
  a51=casadi_sq(a22);
  a34=(a34*a51);
  a15=(a15+a34);
  a37=(a37*a51);
  a15=(a15+a37);
  a45=(a45*a51);
  a15=(a15+a45);
  a50=(a51*a50);
  a15=(a15+a50);
  res[0][0]=a15;
  a15=(a00*a16);
  a50=(a23*a15);
  a45=(a50*a18);
  a50=(a50*a21);
  a45=(a45-a50);
  a50=(a22*a45);
  a15=(a22*a15);
  a37=(a15*a18);
  a15=(a15*a21);
  a37=(a37-a15);
  a15=(a23*a37);
  a34=(a01*a09);
  a52=(a22*a34);
  a53=(a52*a11);
  a52=(a52*a14);
  a53=(a53-a52);
  a52=(a23*a53);
  a34=(a23*a34);
  a54=(a34*a11);
  a34=(a34*a14);
  a54=(a54-a34);
  a34=(a22*a54);
  a52=(a52-a34);
  a34=(a06*a02);
  a55=(a22*a34);
  a56=(a55*a04);
  a55=(a55*a08);
  a56=(a56-a55);
  a55=(a23*a56);
  a55=(a52+a55);
  a34=(a23*a34);
  a57=(a34*a04);
  a34=(a34*a08);
  a57=(a57-a34);
  a34=(a22*a57);
  a55=(a55-a34);
  a34=(a15+a55);
  a50=(a50-a34);
  res[0][1]=a50;
  a55=(-a55);
  res[0][2]=a55;
  a52=(-a52);
  res[0][3]=a52;
  res[0][4]=a50;
  a13=(a13*a11);
  a11=(a24*a13);
  a10=(a10*a14);
  a14=(a24*a10);
  a11=(a11+a14);
  a14=arg[2][11];
  a50=(a51*a14);
  a11=(a11+a50);
  a50=(a22*a11);
  a34=(a23*a22);
  a58=(a34*a13);
  a59=(a34*a10);
  a58=(a58+a59);
  a59=(a34*a14);
  a58=(a58-a59);
  a59=(a23*a58);
  a50=(a50-a59);
  a50=(a22*a50);
  a59=(a22*a58);
  a14=(a24*a14);
  a13=(a51*a13);
  a14=(a14+a13);
  a10=(a51*a10);
  a14=(a14+a10);
  a10=(a23*a14);
  a59=(a59-a10);
  a59=(a23*a59);
  a50=(a50-a59);
  a07=(a07*a04);
  a04=(a24*a07);
  a03=(a03*a08);
  a08=(a24*a03);
  a04=(a04+a08);
  a08=arg[2][10];
  a59=(a51*a08);
  a04=(a04+a59);
  a59=(a22*a04);
  a10=(a34*a07);
  a13=(a34*a03);
  a10=(a10+a13);
  a13=(a34*a08);
  a10=(a10-a13);
  a13=(a23*a10);
  a59=(a59-a13);
  a59=(a22*a59);
  a59=(a50+a59);
  a13=(a22*a10);
  a08=(a24*a08);
  a07=(a51*a07);
  a08=(a08+a07);
  a03=(a51*a03);
  a08=(a08+a03);
  a03=(a23*a08);
  a13=(a13-a03);
  a13=(a23*a13);
  a59=(a59-a13);
  a00=(a00*a49);
  a47=(a16*a47);
  a00=(a00+a47);
  a47=casadi_sq(a00);
  a47=(a46*a47);
  a49=(a24*a47);
  a49=(a59+a49);
  a16=(a16*a26);
  a06=(a06*a30);
  a28=(a02*a28);
  a06=(a06+a28);
  a28=(a16+a06);
  a30=casadi_sq(a28);
  a30=(a25*a30);
  a26=(a24*a30);
  a49=(a49+a26);
  a01=(a01*a41);
  a09=(a09*a39);
  a01=(a01+a09);
  a02=(a02*a42);
  a02=(a01+a02);
  a16=(a16+a02);
  a42=casadi_sq(a16);
  a42=(a38*a42);
  a09=(a24*a42);
  a49=(a49+a09);
  a20=(a20*a18);
  a18=(a24*a20);
  a17=(a17*a21);
  a21=(a24*a17);
  a18=(a18+a21);
  a21=arg[2][9];
  a09=(a51*a21);
  a18=(a18+a09);
  a09=(a22*a18);
  a39=(a20*a34);
  a41=(a17*a34);
  a39=(a39+a41);
  a34=(a34*a21);
  a39=(a39-a34);
  a34=(a23*a39);
  a41=(a09-a34);
  a41=(a22*a41);
  a49=(a49+a41);
  a47=(a51*a47);
  a49=(a49+a47);
  a30=(a51*a30);
  a49=(a49+a30);
  a42=(a51*a42);
  a49=(a49+a42);
  a42=casadi_sq(a48);
  a42=(a46*a42);
  a49=(a49+a42);
  a42=casadi_sq(a31);
  a42=(a25*a42);
  a49=(a49+a42);
  a42=casadi_sq(a27);
  a42=(a38*a42);
  a49=(a49+a42);
  a42=(a22*a39);
  a21=(a24*a21);
  a20=(a51*a20);
  a21=(a21+a20);
  a17=(a51*a17);
  a21=(a21+a17);
  a17=(a23*a21);
  a42=(a42-a17);
  a42=(a23*a42);
  a49=(a49-a42);
  res[0][5]=a49;
  a49=(a28*a25);
  a42=(a06*a49);
  a20=(a24*a42);
  a20=(a59+a20);
  a30=(a16*a38);
  a47=(a02*a30);
  a41=(a24*a47);
  a20=(a20+a41);
  a41=(a31*a25);
  a26=(a29*a41);
  a20=(a20+a26);
  a26=(a27*a38);
  a13=(a43*a26);
  a20=(a20+a13);
  a42=(a51*a42);
  a20=(a20+a42);
  a47=(a51*a47);
  a20=(a20+a47);
  res[0][6]=a20;
  a47=(a30*a01);
  a42=(a24*a47);
  a42=(a50+a42);
  a13=(a40*a26);
  a42=(a42+a13);
  a47=(a51*a47);
  a42=(a42+a47);
  res[0][7]=a42;
  res[0][8]=a55;
  res[0][9]=a20;
  a20=casadi_sq(a02);
  a20=(a38*a20);
  a55=(a24*a20);
  a59=(a59+a55);
  a55=casadi_sq(a06);
  a55=(a25*a55);
  a47=(a24*a55);
  a59=(a59+a47);
  a20=(a20*a51);
  a59=(a59+a20);
  a55=(a51*a55);
  a59=(a59+a55);
  a55=casadi_sq(a29);
  a55=(a25*a55);
  a59=(a59+a55);
  a55=casadi_sq(a43);
  a55=(a38*a55);
  a59=(a59+a55);
  res[0][10]=a59;
  a59=(a02*a38);
  a55=(a59*a01);
  a20=(a24*a55);
  a20=(a50+a20);
  a47=(a43*a38);
  a13=(a47*a40);
  a20=(a20+a13);
  a55=(a55*a51);
  a20=(a20+a55);
  res[0][11]=a20;
  res[0][12]=a52;
  res[0][13]=a42;
  res[0][14]=a20;
  a20=casadi_sq(a01);
  a20=(a38*a20);
  a24=(a24*a20);
  a50=(a50+a24);
  a20=(a20*a51);
  a50=(a50+a20);
  a20=casadi_sq(a40);
  a20=(a38*a20);
  a50=(a50+a20);
  res[0][15]=a50;
  a50=arg[1][1];
  a20=(a22*a50);
  a51=arg[1][0];
  a37=(a37*a51);
  a24=(a20*a37);
  a39=(a22*a39);
  a39=(a39*a50);
  a37=(a37+a39);
  a17=(a17*a50);
  a37=(a37-a17);
  a17=(a20*a37);
  a24=(a24+a17);
  a17=(a23*a50);
  a42=(a45*a51);
  a52=(a17*a42);
  a24=(a24+a52);
  a34=(a34*a50);
  a42=(a42-a34);
  a09=(a09*a50);
  a42=(a42+a09);
  a09=(a17*a42);
  a24=(a24+a09);
  a09=arg[1][2];
  a52=(a22*a09);
  a55=(a20+a52);
  a13=(a56*a51);
  a03=(a55*a13);
  a24=(a24+a03);
  a03=(a55*a10);
  a13=(a13+a03);
  a07=(a23*a09);
  a60=(a17+a07);
  a61=(a60*a08);
  a13=(a13-a61);
  a61=(a55*a13);
  a24=(a24+a61);
  a61=(a57*a51);
  a62=(a60*a61);
  a24=(a24+a62);
  a62=arg[1][3];
  a63=(a22*a62);
  a64=(a55+a63);
  a65=(a53*a51);
  a66=(a64*a65);
  a24=(a24+a66);
  a66=(a64*a58);
  a65=(a65+a66);
  a67=(a23*a62);
  a68=(a60+a67);
  a69=(a68*a14);
  a65=(a65-a69);
  a69=(a64*a65);
  a24=(a24+a69);
  a69=(a54*a51);
  a70=(a68*a69);
  a24=(a24+a70);
  a70=(a22*a51);
  a71=(a70*a32);
  a72=(a23*a00);
  a72=(a72*a50);
  a71=(a71+a72);
  a71=(a51*a71);
  a72=(a20*a48);
  a73=(a23*a51);
  a74=(a73*a00);
  a72=(a72+a74);
  a72=(a50*a72);
  a71=(a71+a72);
  a72=(a32*a46);
  a74=(a23*a72);
  a75=(a71*a74);
  a24=(a24-a75);
  a75=(a17*a28);
  a76=(a07*a06);
  a75=(a75+a76);
  a76=(a70*a33);
  a75=(a75+a76);
  a75=(a51*a75);
  a76=(a52*a29);
  a77=(a20*a31);
  a77=(a76+a77);
  a78=(a73*a28);
  a77=(a77+a78);
  a77=(a50*a77);
  a75=(a75+a77);
  a77=(a20*a29);
  a76=(a76+a77);
  a77=(a73*a06);
  a76=(a76+a77);
  a76=(a09*a76);
  a75=(a75+a76);
  a76=(a33*a25);
  a77=(a23*a76);
  a78=(a75*a77);
  a24=(a24-a78);
  a78=(a17*a16);
  a79=(a07*a02);
  a78=(a78+a79);
  a79=(a67*a01);
  a78=(a78+a79);
  a79=(a70*a44);
  a78=(a78+a79);
  a78=(a51*a78);
  a79=(a63*a40);
  a80=(a52*a43);
  a80=(a79+a80);
  a81=(a20*a27);
  a81=(a80+a81);
  a82=(a73*a16);
  a81=(a81+a82);
  a81=(a50*a81);
  a78=(a78+a81);
  a81=(a20*a43);
  a80=(a80+a81);
  a81=(a73*a02);
  a80=(a80+a81);
  a80=(a09*a80);
  a78=(a78+a80);
  a80=(a20*a40);
  a79=(a79+a80);
  a80=(a52*a40);
  a79=(a79+a80);
  a80=(a73*a01);
  a79=(a79+a80);
  a79=(a62*a79);
  a78=(a78+a79);
  a79=(a44*a38);
  a80=(a23*a79);
  a81=(a78*a80);
  a24=(a24-a81);
  a81=(a20*a00);
  a32=(a73*a32);
  a81=(a81-a32);
  a81=(a51*a81);
  a32=(a70*a00);
  a82=(a23*a48);
  a82=(a82*a50);
  a32=(a32-a82);
  a32=(a50*a32);
  a81=(a81+a32);
  a72=(a72*a22);
  a32=(a81*a72);
  a24=(a24-a32);
  a32=(a55*a04);
  a61=(a61+a32);
  a32=(a60*a10);
  a61=(a61-a32);
  a32=(a60*a61);
  a24=(a24+a32);
  a32=(a64*a11);
  a69=(a69+a32);
  a32=(a68*a58);
  a69=(a69-a32);
  a32=(a68*a69);
  a24=(a24+a32);
  a32=(a20*a28);
  a82=(a52*a06);
  a32=(a32+a82);
  a33=(a73*a33);
  a32=(a32-a33);
  a32=(a51*a32);
  a33=(a70*a28);
  a82=(a07*a29);
  a31=(a17*a31);
  a31=(a82+a31);
  a33=(a33-a31);
  a33=(a50*a33);
  a32=(a32+a33);
  a33=(a70*a06);
  a31=(a17*a29);
  a82=(a82+a31);
  a33=(a33-a82);
  a33=(a09*a33);
  a32=(a32+a33);
  a76=(a76*a22);
  a33=(a32*a76);
  a24=(a24-a33);
  a33=(a20*a16);
  a52=(a52*a02);
  a33=(a33+a52);
  a63=(a63*a01);
  a33=(a33+a63);
  a73=(a73*a44);
  a33=(a33-a73);
  a33=(a51*a33);
  a73=(a70*a16);
  a67=(a67*a40);
  a44=(a07*a43);
  a44=(a67+a44);
  a27=(a17*a27);
  a27=(a44+a27);
  a73=(a73-a27);
  a73=(a50*a73);
  a33=(a33+a73);
  a73=(a70*a02);
  a43=(a17*a43);
  a44=(a44+a43);
  a73=(a73-a44);
  a73=(a09*a73);
  a33=(a33+a73);
  a70=(a70*a01);
  a73=(a17*a40);
  a67=(a67+a73);
  a07=(a07*a40);
  a67=(a67+a07);
  a70=(a70-a67);
  a70=(a62*a70);
  a33=(a33+a70);
  a79=(a79*a22);
  a70=(a33*a79);
  a24=(a24-a70);
  res[1][0]=a24;
  a66=(a66*a51);
  a54=(a64*a54);
  a53=(a68*a53);
  a54=(a54-a53);
  a12=(a12*a51);
  a54=(a54+a12);
  a12=(a68*a54);
  a66=(a66-a12);
  a68=(a68*a51);
  a11=(a68*a11);
  a66=(a66+a11);
  a65=(a65*a51);
  a66=(a66-a65);
  a66=(a22*a66);
  a69=(a69*a51);
  a68=(a68*a58);
  a69=(a69+a68);
  a54=(a64*a54);
  a69=(a69-a54);
  a64=(a64*a14);
  a64=(a64*a51);
  a69=(a69+a64);
  a69=(a23*a69);
  a66=(a66-a69);
  a03=(a03*a51);
  a57=(a55*a57);
  a56=(a60*a56);
  a57=(a57-a56);
  a05=(a05*a51);
  a57=(a57+a05);
  a05=(a60*a57);
  a03=(a03-a05);
  a60=(a60*a51);
  a04=(a60*a04);
  a03=(a03+a04);
  a13=(a13*a51);
  a03=(a03-a13);
  a03=(a22*a03);
  a03=(a66+a03);
  a61=(a61*a51);
  a60=(a60*a10);
  a61=(a61+a60);
  a57=(a55*a57);
  a61=(a61-a57);
  a55=(a55*a08);
  a55=(a55*a51);
  a61=(a61+a55);
  a61=(a23*a61);
  a03=(a03-a61);
  a61=(a00*a46);
  a55=(a61*a22);
  a71=(a71*a55);
  a71=(a03+a71);
  a61=(a23*a61);
  a81=(a81*a61);
  a71=(a71-a81);
  a81=(a06*a09);
  a28=(a28*a50);
  a28=(a81+a28);
  a28=(a50*a28);
  a08=(a06*a50);
  a81=(a81+a08);
  a81=(a09*a81);
  a28=(a28+a81);
  a81=(a28*a41);
  a71=(a71-a81);
  a81=(a01*a62);
  a08=(a02*a09);
  a08=(a81+a08);
  a16=(a16*a50);
  a16=(a08+a16);
  a16=(a50*a16);
  a02=(a02*a50);
  a08=(a08+a02);
  a08=(a09*a08);
  a16=(a16+a08);
  a08=(a01*a50);
  a81=(a81+a08);
  a09=(a01*a09);
  a81=(a81+a09);
  a62=(a62*a81);
  a16=(a16+a62);
  a62=(a16*a26);
  a71=(a71-a62);
  a75=(a75*a22);
  a62=(a75*a49);
  a71=(a71+a62);
  a32=(a23*a32);
  a62=(a32*a49);
  a71=(a71-a62);
  a78=(a78*a22);
  a62=(a78*a30);
  a71=(a71+a62);
  a33=(a23*a33);
  a62=(a33*a30);
  a71=(a71-a62);
  a39=(a39*a51);
  a19=(a19*a51);
  a15=(a15*a50);
  a19=(a19-a15);
  a45=(a22*a45);
  a45=(a45*a50);
  a19=(a19+a45);
  a45=(a17*a19);
  a39=(a39-a45);
  a37=(a37*a51);
  a39=(a39-a37);
  a17=(a17*a18);
  a17=(a17*a51);
  a39=(a39+a17);
  a39=(a22*a39);
  a71=(a71+a39);
  a34=(a34*a51);
  a42=(a42*a51);
  a34=(a34+a42);
  a19=(a20*a19);
  a34=(a34-a19);
  a20=(a20*a21);
  a20=(a20*a51);
  a34=(a34+a20);
  a34=(a23*a34);
  a71=(a71-a34);
  a48=(a48*a46);
  a00=(a48*a00);
  a50=casadi_sq(a50);
  a00=(a00*a50);
  a71=(a71-a00);
  res[1][1]=a71;
  a71=(a47*a16);
  a03=(a03-a71);
  a71=(a59*a78);
  a03=(a03+a71);
  a71=(a59*a33);
  a03=(a03-a71);
  a29=(a29*a25);
  a28=(a28*a29);
  a03=(a03-a28);
  a06=(a06*a25);
  a75=(a75*a06);
  a03=(a03+a75);
  a32=(a32*a06);
  a03=(a03-a32);
  res[1][2]=a03;
  a40=(a40*a38);
  a16=(a16*a40);
  a66=(a66-a16);
  a01=(a01*a38);
  a78=(a78*a01);
  a66=(a66+a78);
  a33=(a33*a01);
  a66=(a66-a33);
  res[1][3]=a66;
  a66=arg[4][0];
  a72=(a72*a66);
  a76=(a76*a66);
  a72=(a72+a76);
  a79=(a79*a66);
  a72=(a72+a79);
  a79=arg[4][1];
  a74=(a74*a79);
  a72=(a72-a74);
  a77=(a77*a79);
  a72=(a72-a77);
  a80=(a80*a79);
  a72=(a72-a80);
  a35=(a35*a36);
  a36=(a35*a22);
  a36=(a36*a66);
  a72=(a72+a36);
  a35=(a23*a35);
  a35=(a35*a79);
  a72=(a72-a35);
  res[2][0]=a72;
  a55=(a55*a79);
  a72=arg[4][2];
  a48=(a48*a72);
  a55=(a55-a48);
  a61=(a61*a66);
  a55=(a55+a61);
  a23=(a23*a66);
  a66=(a23*a49);
  a55=(a55+a66);
  a66=(a23*a30);
  a55=(a55+a66);
  a22=(a22*a79);
  a49=(a22*a49);
  a55=(a55+a49);
  a30=(a22*a30);
  a55=(a55+a30);
  a41=(a41*a72);
  a55=(a55-a41);
  a26=(a26*a72);
  a55=(a55-a26);
  res[2][1]=a55;
  a55=(a59*a23);
  a47=(a47*a72);
  a55=(a55-a47);
  a59=(a59*a22);
  a55=(a55+a59);
  a29=(a29*a72);
  a55=(a55-a29);
  a29=(a06*a23);
  a55=(a55+a29);
  a06=(a06*a22);
  a55=(a55+a06);
  res[2][2]=a55;
  a23=(a01*a23);
  a40=(a40*a72);
  a23=(a23-a40);
  a01=(a01*a22);
  a23=(a23+a01);
  res[2][3]=a23;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_all_terms(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f20(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_all_terms_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_all_terms_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_all_terms_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_all_terms_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_all_terms_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_all_terms_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_all_terms_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_all_terms_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    case 3: return "ps";
    case 4: return "g_b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_all_terms_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "D";
    case 1: return "h";
    case 2: return "G";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_all_terms_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s1;
    case 3: return casadi_s13;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_all_terms_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s14;
    case 1: return casadi_s12;
    case 2: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_all_terms_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_all_terms_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_forward_dynamics:(q[4],qd[4],tau[4],p[17],ps[10],g_b[3])->(qdd[4]) */
static int casadi_f21(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  a00=arg[2][0];
  a01=arg[0][0];
  a02=slopesim_arm_sin(a01);
  a03=arg[1][1];
  a04=(a02*a03);
  a05=arg[0][1];
  a06=slopesim_arm_cos(a05);
  a07=slopesim_arm_sin(a05);
  a08=(a06*a07);
  a09=(a02*a08);
  a10=arg[4][0];
  a11=(a09*a10);
  a12=arg[4][3];
  a09=(a09*a12);
  a11=(a11-a09);
  a09=arg[1][0];
  a13=(a11*a09);
  a14=(a04*a13);
  a15=casadi_sq(a06);
  a16=(a15*a10);
  a01=slopesim_arm_cos(a01);
  a17=(a01*a02);
  a18=(a16*a17);
  a19=casadi_sq(a07);
  a20=(a19*a12);
  a21=(a20*a17);
  a18=(a18+a21);
  a21=arg[3][9];
  a22=(a17*a21);
  a18=(a18-a22);
  a22=(a02*a18);
  a22=(a22*a03);
  a13=(a13+a22);
  a23=casadi_sq(a01);
  a24=(a23*a21);
  a25=casadi_sq(a02);
  a26=(a25*a16);
  a24=(a24+a26);
  a26=(a25*a20);
  a24=(a24+a26);
  a26=(a01*a24);
  a27=(a26*a03);
  a13=(a13-a27);
  a27=(a04*a13);
  a14=(a14+a27);
  a27=(a01*a03);
  a08=(a01*a08);
  a28=(a08*a10);
  a08=(a08*a12);
  a28=(a28-a08);
  a08=(a28*a09);
  a29=(a27*a08);
  a14=(a14+a29);
  a29=(a01*a18);
  a30=(a29*a03);
  a08=(a08-a30);
  a16=(a23*a16);
  a20=(a23*a20);
  a16=(a16+a20);
  a21=(a25*a21);
  a16=(a16+a21);
  a21=(a02*a16);
  a20=(a21*a03);
  a08=(a08+a20);
  a20=(a27*a08);
  a14=(a14+a20);
  a20=arg[1][2];
  a31=(a02*a20);
  a32=(a04+a31);
  a33=arg[0][2];
  a05=(a05+a33);
  a33=slopesim_arm_cos(a05);
  a34=slopesim_arm_sin(a05);
  a35=(a33*a34);
  a36=(a02*a35);
  a37=arg[4][1];
  a38=(a36*a37);
  a39=arg[4][4];
  a36=(a36*a39);
  a38=(a38-a36);
  a36=(a38*a09);
  a40=(a32*a36);
  a14=(a14+a40);
  a40=casadi_sq(a33);
  a41=(a40*a37);
  a42=(a17*a41);
  a43=casadi_sq(a34);
  a44=(a43*a39);
  a45=(a17*a44);
  a42=(a42+a45);
  a45=arg[3][10];
  a46=(a17*a45);
  a42=(a42-a46);
  a46=(a32*a42);
  a36=(a36+a46);
  a47=(a01*a20);
  a48=(a27+a47);
  a49=(a23*a45);
  a50=(a25*a41);
  a49=(a49+a50);
  a50=(a25*a44);
  a49=(a49+a50);
  a50=(a48*a49);
  a36=(a36-a50);
  a50=(a32*a36);
  a14=(a14+a50);
  a35=(a01*a35);
  a50=(a35*a37);
  a35=(a35*a39);
  a50=(a50-a35);
  a35=(a50*a09);
  a51=(a48*a35);
  a14=(a14+a51);
  a51=arg[1][3];
  a52=(a02*a51);
  a53=(a32+a52);
  a54=arg[0][3];
  a05=(a05+a54);
  a54=slopesim_arm_cos(a05);
  a05=slopesim_arm_sin(a05);
  a55=(a54*a05);
  a56=(a02*a55);
  a57=arg[4][2];
  a58=(a56*a57);
  a59=arg[4][5];
  a56=(a56*a59);
  a58=(a58-a56);
  a56=(a58*a09);
  a60=(a53*a56);
  a14=(a14+a60);
  a60=casadi_sq(a54);
  a61=(a60*a57);
  a62=(a17*a61);
  a63=casadi_sq(a05);
  a64=(a63*a59);
  a65=(a17*a64);
  a62=(a62+a65);
  a65=arg[3][11];
  a17=(a17*a65);
  a62=(a62-a17);
  a17=(a53*a62);
  a56=(a56+a17);
  a66=(a01*a51);
  a67=(a48+a66);
  a68=(a23*a65);
  a69=(a25*a61);
  a68=(a68+a69);
  a69=(a25*a64);
  a68=(a68+a69);
  a69=(a67*a68);
  a56=(a56-a69);
  a69=(a53*a56);
  a14=(a14+a69);
  a55=(a01*a55);
  a69=(a55*a57);
  a55=(a55*a59);
  a69=(a69-a55);
  a55=(a69*a09);
  a70=(a67*a55);
  a14=(a14+a70);
  a70=(a02*a09);
  a71=arg[3][3];
  a72=(a06*a71);
  a73=arg[3][14];
  a74=(a07*a73);
  a72=(a72-a74);
  a74=arg[3][12];
  a75=(a72+a74);
  a76=(a70*a75);
  a73=(a06*a73);
  a71=(a07*a71);
  a73=(a73+a71);
  a71=(a01*a73);
  a71=(a71*a03);
  a76=(a76+a71);
  a76=(a09*a76);
  a71=(a04*a72);
  a77=(a01*a09);
  a78=(a77*a73);
  a71=(a71+a78);
  a71=(a03*a71);
  a76=(a76+a71);
  a71=arg[3][0];
  a78=(a75*a71);
  a79=(a01*a78);
  a80=(a76*a79);
  a14=(a14-a80);
  a80=arg[3][6];
  a07=(a07*a80);
  a81=arg[3][15];
  a82=(a33*a81);
  a83=arg[3][4];
  a84=(a34*a83);
  a82=(a82+a84);
  a84=(a07+a82);
  a85=(a27*a84);
  a86=(a47*a82);
  a85=(a85+a86);
  a06=(a06*a80);
  a83=(a33*a83);
  a81=(a34*a81);
  a83=(a83-a81);
  a81=(a06+a83);
  a80=(a81+a74);
  a86=(a70*a80);
  a85=(a85+a86);
  a85=(a09*a85);
  a86=(a31*a83);
  a87=(a04*a81);
  a87=(a86+a87);
  a88=(a77*a84);
  a87=(a87+a88);
  a87=(a03*a87);
  a85=(a85+a87);
  a87=(a04*a83);
  a86=(a86+a87);
  a87=(a77*a82);
  a86=(a86+a87);
  a86=(a20*a86);
  a85=(a85+a86);
  a86=arg[3][1];
  a87=(a80*a86);
  a88=(a01*a87);
  a89=(a85*a88);
  a14=(a14-a89);
  a89=arg[3][16];
  a90=(a54*a89);
  a91=arg[3][5];
  a92=(a05*a91);
  a90=(a90+a92);
  a92=arg[3][7];
  a34=(a34*a92);
  a34=(a90+a34);
  a07=(a07+a34);
  a93=(a27*a07);
  a94=(a47*a34);
  a93=(a93+a94);
  a94=(a66*a90);
  a93=(a93+a94);
  a54=(a54*a91);
  a05=(a05*a89);
  a54=(a54-a05);
  a33=(a33*a92);
  a33=(a54+a33);
  a06=(a06+a33);
  a74=(a06+a74);
  a92=(a70*a74);
  a93=(a93+a92);
  a93=(a09*a93);
  a92=(a52*a54);
  a05=(a31*a33);
  a05=(a92+a05);
  a89=(a04*a06);
  a89=(a05+a89);
  a91=(a77*a07);
  a89=(a89+a91);
  a89=(a03*a89);
  a93=(a93+a89);
  a89=(a04*a33);
  a05=(a05+a89);
  a89=(a77*a34);
  a05=(a05+a89);
  a05=(a20*a05);
  a93=(a93+a05);
  a05=(a04*a54);
  a92=(a92+a05);
  a05=(a31*a54);
  a92=(a92+a05);
  a05=(a77*a90);
  a92=(a92+a05);
  a92=(a51*a92);
  a93=(a93+a92);
  a92=arg[3][2];
  a05=(a74*a92);
  a89=(a01*a05);
  a91=(a93*a89);
  a14=(a14-a91);
  a91=(a04*a73);
  a94=(a77*a75);
  a91=(a91-a94);
  a91=(a09*a91);
  a94=(a70*a73);
  a95=(a01*a72);
  a95=(a95*a03);
  a94=(a94-a95);
  a94=(a03*a94);
  a91=(a91+a94);
  a78=(a78*a02);
  a94=(a91*a78);
  a14=(a14-a94);
  a41=(a23*a41);
  a44=(a23*a44);
  a41=(a41+a44);
  a45=(a25*a45);
  a41=(a41+a45);
  a45=(a32*a41);
  a35=(a35+a45);
  a45=(a48*a42);
  a35=(a35-a45);
  a45=(a48*a35);
  a14=(a14+a45);
  a61=(a23*a61);
  a64=(a23*a64);
  a61=(a61+a64);
  a65=(a25*a65);
  a61=(a61+a65);
  a65=(a53*a61);
  a55=(a55+a65);
  a65=(a67*a62);
  a55=(a55-a65);
  a65=(a67*a55);
  a14=(a14+a65);
  a65=(a04*a84);
  a64=(a31*a82);
  a65=(a65+a64);
  a64=(a77*a80);
  a65=(a65-a64);
  a65=(a09*a65);
  a64=(a70*a84);
  a45=(a47*a83);
  a44=(a27*a81);
  a44=(a45+a44);
  a64=(a64-a44);
  a64=(a03*a64);
  a65=(a65+a64);
  a64=(a70*a82);
  a44=(a27*a83);
  a45=(a45+a44);
  a64=(a64-a45);
  a64=(a20*a64);
  a65=(a65+a64);
  a87=(a87*a02);
  a64=(a65*a87);
  a14=(a14-a64);
  a64=(a04*a07);
  a31=(a31*a34);
  a64=(a64+a31);
  a52=(a52*a90);
  a64=(a64+a52);
  a77=(a77*a74);
  a64=(a64-a77);
  a64=(a09*a64);
  a77=(a70*a07);
  a66=(a66*a54);
  a52=(a47*a33);
  a52=(a66+a52);
  a31=(a27*a06);
  a31=(a52+a31);
  a77=(a77-a31);
  a77=(a03*a77);
  a64=(a64+a77);
  a77=(a70*a34);
  a31=(a27*a33);
  a52=(a52+a31);
  a77=(a77-a52);
  a77=(a20*a77);
  a64=(a64+a77);
  a70=(a70*a90);
  a77=(a27*a54);
  a66=(a66+a77);
  a47=(a47*a54);
  a66=(a66+a47);
  a70=(a70-a66);
  a70=(a51*a70);
  a64=(a64+a70);
  a05=(a05*a02);
  a70=(a64*a05);
  a14=(a14-a70);
  a00=(a00-a14);
  a14=arg[5][0];
  a78=(a78*a14);
  a87=(a87*a14);
  a78=(a78+a87);
  a05=(a05*a14);
  a78=(a78+a05);
  a05=arg[5][1];
  a79=(a79*a05);
  a78=(a78-a79);
  a88=(a88*a05);
  a78=(a78-a88);
  a89=(a89*a05);
  a78=(a78-a89);
  a89=arg[4][6];
  a88=arg[4][7];
  a79=(a89*a88);
  a87=(a79*a02);
  a87=(a87*a14);
  a78=(a78+a87);
  a79=(a01*a79);
  a79=(a79*a05);
  a78=(a78-a79);
  a00=(a00-a78);
  a43=(a43*a37);
  a40=(a40*a39);
  a43=(a43+a40);
  a63=(a63*a57);
  a60=(a60*a59);
  a63=(a63+a60);
  a60=(a43+a63);
  a19=(a19*a10);
  a15=(a15*a12);
  a19=(a19+a15);
  a60=(a60+a19);
  a15=arg[4][9];
  a60=(a60+a15);
  a80=casadi_sq(a80);
  a80=(a86*a80);
  a15=(a23*a80);
  a60=(a60+a15);
  a88=casadi_sq(a88);
  a89=(a89*a88);
  a88=(a23*a89);
  a60=(a60+a88);
  a74=casadi_sq(a74);
  a74=(a92*a74);
  a88=(a23*a74);
  a60=(a60+a88);
  a75=casadi_sq(a75);
  a75=(a71*a75);
  a88=(a23*a75);
  a60=(a60+a88);
  a80=(a80*a25);
  a60=(a60+a80);
  a89=(a89*a25);
  a60=(a60+a89);
  a74=(a74*a25);
  a60=(a60+a74);
  a75=(a25*a75);
  a60=(a60+a75);
  a75=(a00/a60);
  a74=(a02*a28);
  a11=(a01*a11);
  a89=(a01*a58);
  a80=(a02*a69);
  a89=(a89-a80);
  a80=(a01*a38);
  a80=(a89+a80);
  a88=(a02*a50);
  a80=(a80-a88);
  a88=(a11+a80);
  a74=(a74-a88);
  a74=(a74/a60);
  a88=arg[2][1];
  a17=(a17*a09);
  a69=(a53*a69);
  a58=(a67*a58);
  a69=(a69-a58);
  a63=(a63*a09);
  a69=(a69+a63);
  a63=(a67*a69);
  a17=(a17-a63);
  a67=(a67*a09);
  a63=(a67*a61);
  a17=(a17+a63);
  a56=(a56*a09);
  a17=(a17-a56);
  a17=(a02*a17);
  a55=(a55*a09);
  a67=(a67*a62);
  a55=(a55+a67);
  a69=(a53*a69);
  a55=(a55-a69);
  a53=(a53*a68);
  a53=(a53*a09);
  a55=(a55+a53);
  a55=(a01*a55);
  a17=(a17-a55);
  a46=(a46*a09);
  a50=(a32*a50);
  a38=(a48*a38);
  a50=(a50-a38);
  a43=(a43*a09);
  a50=(a50+a43);
  a43=(a48*a50);
  a46=(a46-a43);
  a48=(a48*a09);
  a43=(a48*a41);
  a46=(a46+a43);
  a36=(a36*a09);
  a46=(a46-a36);
  a46=(a02*a46);
  a46=(a17+a46);
  a35=(a35*a09);
  a48=(a48*a42);
  a35=(a35+a48);
  a50=(a32*a50);
  a35=(a35-a50);
  a32=(a32*a49);
  a32=(a32*a09);
  a35=(a35+a32);
  a35=(a01*a35);
  a46=(a46-a35);
  a35=(a73*a71);
  a32=(a35*a02);
  a76=(a76*a32);
  a76=(a46+a76);
  a35=(a01*a35);
  a91=(a91*a35);
  a76=(a76-a91);
  a91=(a82*a20);
  a50=(a84*a03);
  a50=(a91+a50);
  a50=(a03*a50);
  a48=(a82*a03);
  a91=(a91+a48);
  a91=(a20*a91);
  a50=(a50+a91);
  a91=(a81*a86);
  a48=(a50*a91);
  a76=(a76-a48);
  a48=(a90*a51);
  a36=(a34*a20);
  a36=(a48+a36);
  a43=(a07*a03);
  a43=(a36+a43);
  a43=(a03*a43);
  a38=(a34*a03);
  a36=(a36+a38);
  a36=(a20*a36);
  a43=(a43+a36);
  a36=(a90*a03);
  a48=(a48+a36);
  a20=(a90*a20);
  a48=(a48+a20);
  a51=(a51*a48);
  a43=(a43+a51);
  a51=(a06*a92);
  a48=(a43*a51);
  a76=(a76-a48);
  a85=(a85*a02);
  a48=(a84*a86);
  a20=(a85*a48);
  a76=(a76+a20);
  a65=(a01*a65);
  a20=(a65*a48);
  a76=(a76-a20);
  a93=(a93*a02);
  a20=(a07*a92);
  a36=(a93*a20);
  a76=(a76+a36);
  a64=(a01*a64);
  a36=(a64*a20);
  a76=(a76-a36);
  a22=(a22*a09);
  a19=(a19*a09);
  a11=(a11*a03);
  a19=(a19-a11);
  a28=(a02*a28);
  a28=(a28*a03);
  a19=(a19+a28);
  a28=(a27*a19);
  a22=(a22-a28);
  a13=(a13*a09);
  a22=(a22-a13);
  a27=(a27*a16);
  a27=(a27*a09);
  a22=(a22+a27);
  a22=(a02*a22);
  a76=(a76+a22);
  a30=(a30*a09);
  a08=(a08*a09);
  a30=(a30+a08);
  a19=(a04*a19);
  a30=(a30-a19);
  a04=(a04*a24);
  a04=(a04*a09);
  a30=(a30+a04);
  a30=(a01*a30);
  a76=(a76-a30);
  a30=(a72*a71);
  a04=(a30*a73);
  a03=casadi_sq(a03);
  a04=(a04*a03);
  a76=(a76-a04);
  a88=(a88-a76);
  a32=(a32*a05);
  a76=arg[5][2];
  a30=(a30*a76);
  a32=(a32-a30);
  a35=(a35*a14);
  a32=(a32+a35);
  a14=(a01*a14);
  a35=(a14*a48);
  a32=(a32+a35);
  a35=(a14*a20);
  a32=(a32+a35);
  a05=(a02*a05);
  a35=(a05*a48);
  a32=(a32+a35);
  a35=(a05*a20);
  a32=(a32+a35);
  a35=(a91*a76);
  a32=(a32-a35);
  a35=(a51*a76);
  a32=(a32-a35);
  a88=(a88-a32);
  a32=(a74*a00);
  a88=(a88-a32);
  a61=(a02*a61);
  a32=(a01*a62);
  a61=(a61-a32);
  a61=(a02*a61);
  a62=(a02*a62);
  a68=(a01*a68);
  a62=(a62-a68);
  a62=(a01*a62);
  a61=(a61-a62);
  a41=(a02*a41);
  a62=(a01*a42);
  a41=(a41-a62);
  a41=(a02*a41);
  a41=(a61+a41);
  a42=(a02*a42);
  a49=(a01*a49);
  a42=(a42-a49);
  a42=(a01*a42);
  a41=(a41-a42);
  a73=casadi_sq(a73);
  a73=(a71*a73);
  a42=(a23*a73);
  a42=(a41+a42);
  a84=casadi_sq(a84);
  a84=(a86*a84);
  a49=(a23*a84);
  a42=(a42+a49);
  a07=casadi_sq(a07);
  a07=(a92*a07);
  a49=(a23*a07);
  a42=(a42+a49);
  a21=(a21-a29);
  a21=(a02*a21);
  a42=(a42+a21);
  a73=(a25*a73);
  a42=(a42+a73);
  a84=(a25*a84);
  a42=(a42+a84);
  a07=(a25*a07);
  a42=(a42+a07);
  a72=casadi_sq(a72);
  a71=(a71*a72);
  a42=(a42+a71);
  a81=casadi_sq(a81);
  a81=(a86*a81);
  a42=(a42+a81);
  a06=casadi_sq(a06);
  a06=(a92*a06);
  a42=(a42+a06);
  a02=(a02*a18);
  a02=(a02-a26);
  a01=(a01*a02);
  a42=(a42-a01);
  a01=casadi_sq(a74);
  a01=(a01*a60);
  a42=(a42-a01);
  a01=(a88/a42);
  a48=(a82*a48);
  a02=(a23*a48);
  a02=(a41+a02);
  a26=(a34*a20);
  a18=(a23*a26);
  a02=(a02+a18);
  a91=(a83*a91);
  a02=(a02+a91);
  a91=(a33*a51);
  a02=(a02+a91);
  a48=(a25*a48);
  a02=(a02+a48);
  a26=(a25*a26);
  a02=(a02+a26);
  a80=(a80/a60);
  a26=(a80*a74);
  a26=(a26*a60);
  a02=(a02+a26);
  a02=(a02/a42);
  a26=arg[2][2];
  a48=(a33*a92);
  a91=(a48*a43);
  a46=(a46-a91);
  a91=(a34*a92);
  a18=(a91*a93);
  a46=(a46+a18);
  a18=(a91*a64);
  a46=(a46-a18);
  a18=(a83*a86);
  a50=(a50*a18);
  a46=(a46-a50);
  a50=(a82*a86);
  a85=(a85*a50);
  a46=(a46+a85);
  a65=(a65*a50);
  a46=(a46-a65);
  a26=(a26-a46);
  a46=(a91*a14);
  a65=(a48*a76);
  a46=(a46-a65);
  a65=(a91*a05);
  a46=(a46+a65);
  a18=(a18*a76);
  a46=(a46-a18);
  a18=(a50*a14);
  a46=(a46+a18);
  a50=(a50*a05);
  a46=(a46+a50);
  a26=(a26-a46);
  a46=(a02*a88);
  a50=(a80*a00);
  a46=(a46-a50);
  a26=(a26-a46);
  a34=casadi_sq(a34);
  a34=(a92*a34);
  a46=(a23*a34);
  a41=(a41+a46);
  a82=casadi_sq(a82);
  a82=(a86*a82);
  a46=(a23*a82);
  a41=(a41+a46);
  a34=(a34*a25);
  a41=(a41+a34);
  a82=(a25*a82);
  a41=(a41+a82);
  a83=casadi_sq(a83);
  a86=(a86*a83);
  a41=(a41+a86);
  a33=casadi_sq(a33);
  a33=(a92*a33);
  a41=(a41+a33);
  a33=casadi_sq(a80);
  a33=(a33*a60);
  a86=casadi_sq(a02);
  a86=(a86*a42);
  a33=(a33+a86);
  a41=(a41-a33);
  a33=(a26/a41);
  a91=(a91*a90);
  a86=(a23*a91);
  a86=(a61+a86);
  a48=(a48*a54);
  a86=(a86+a48);
  a91=(a91*a25);
  a86=(a86+a91);
  a89=(a89/a60);
  a91=(a89*a80);
  a91=(a91*a60);
  a20=(a20*a90);
  a48=(a23*a20);
  a48=(a61+a48);
  a51=(a54*a51);
  a48=(a48+a51);
  a20=(a25*a20);
  a48=(a48+a20);
  a20=(a89*a74);
  a20=(a20*a60);
  a48=(a48+a20);
  a48=(a48/a42);
  a20=(a48*a02);
  a20=(a20*a42);
  a91=(a91+a20);
  a86=(a86-a91);
  a86=(a86/a41);
  a91=arg[2][3];
  a20=(a54*a92);
  a43=(a43*a20);
  a17=(a17-a43);
  a43=(a90*a92);
  a93=(a93*a43);
  a17=(a17+a93);
  a64=(a64*a43);
  a17=(a17-a64);
  a91=(a91-a17);
  a14=(a43*a14);
  a20=(a20*a76);
  a14=(a14-a20);
  a43=(a43*a05);
  a14=(a14+a43);
  a91=(a91-a14);
  a88=(a48*a88);
  a00=(a89*a00);
  a88=(a88-a00);
  a26=(a86*a26);
  a88=(a88+a26);
  a91=(a91-a88);
  a90=casadi_sq(a90);
  a90=(a92*a90);
  a23=(a23*a90);
  a61=(a61+a23);
  a90=(a90*a25);
  a61=(a61+a90);
  a54=casadi_sq(a54);
  a92=(a92*a54);
  a61=(a61+a92);
  a92=casadi_sq(a89);
  a92=(a92*a60);
  a60=casadi_sq(a48);
  a60=(a60*a42);
  a92=(a92+a60);
  a60=casadi_sq(a86);
  a60=(a60*a41);
  a92=(a92+a60);
  a61=(a61-a92);
  a91=(a91/a61);
  a86=(a86*a91);
  a33=(a33-a86);
  a02=(a02*a33);
  a48=(a48*a91);
  a02=(a02+a48);
  a01=(a01-a02);
  a74=(a74*a01);
  a80=(a80*a33);
  a74=(a74-a80);
  a89=(a89*a91);
  a74=(a74-a89);
  a75=(a75-a74);
  res[0][0]=a75;
  res[0][1]=a01;
  res[0][2]=a33;
  res[0][3]=a91;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_forward_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f21(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_forward_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_forward_dynamics_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_forward_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_forward_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_forward_dynamics_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_forward_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_forward_dynamics_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_forward_dynamics_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "tau";
    case 3: return "p";
    case 4: return "ps";
    case 5: return "g_b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_forward_dynamics_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_forward_dynamics_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s12;
    case 3: return casadi_s1;
    case 4: return casadi_s13;
    case 5: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_forward_dynamics_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_forward_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_forward_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_base_terms:(q[4],qd[4],p[17],ps[10],omega_b[3],alpha_b[3],a_b[3])->(tau_base[4]) */
static int casadi_f22(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  a000=arg[2][0];
  a001=arg[6][1];
  a002=arg[0][0];
  a003=slopesim_arm_sin(a002);
  a004=arg[0][1];
  a005=slopesim_arm_cos(a004);
  a006=arg[2][3];
  a007=(a005*a006);
  a008=slopesim_arm_sin(a004);
  a009=arg[2][14];
  a010=(a008*a009);
  a007=(a007-a010);
  a010=arg[2][12];
  a011=(a007+a010);
  a012=(a003*a011);
  a013=arg[1][0];
  a014=(a012*a013);
  a006=(a008*a006);
  a009=(a005*a009);
  a006=(a006+a009);
  a002=slopesim_arm_cos(a002);
  a009=(a006*a002);
  a015=arg[1][1];
  a009=(a009*a015);
  a014=(a014+a009);
  a009=arg[4][2];
  a016=(((casadi_real)2.)*a009);
  a017=(a014*a016);
  a017=(a001-a017);
  a018=(a002*a011);
  a019=arg[5][2];
  a020=(a018*a019);
  a017=(a017+a020);
  a020=arg[2][13];
  a021=(a006+a020);
  a022=arg[4][1];
  a023=(a021*a022);
  a024=(a012*a009);
  a023=(a023-a024);
  a024=(a023*a009);
  a017=(a017+a024);
  a024=arg[4][0];
  a025=(a012*a024);
  a026=(a018*a022);
  a025=(a025-a026);
  a026=(a025*a024);
  a017=(a017-a026);
  a026=arg[5][0];
  a027=(a021*a026);
  a017=(a017-a027);
  a027=(((casadi_real)2.)*a024);
  a028=(a007*a015);
  a029=(a027*a028);
  a017=(a017-a029);
  a017=(a000*a017);
  a029=(a017*a018);
  a030=(a013*a022);
  a030=(a026+a030);
  a031=(a002*a015);
  a032=(a031*a009);
  a032=(a030+a032);
  a033=(a008*a005);
  a034=(a033*a002);
  a035=arg[3][0];
  a036=(a034*a035);
  a037=arg[3][3];
  a034=(a034*a037);
  a036=(a036-a034);
  a034=(a032*a036);
  a029=(a029+a034);
  a034=arg[2][6];
  a038=(a005*a034);
  a039=arg[0][2];
  a004=(a004+a039);
  a039=slopesim_arm_cos(a004);
  a040=arg[2][4];
  a041=(a039*a040);
  a042=slopesim_arm_sin(a004);
  a043=arg[2][15];
  a044=(a042*a043);
  a041=(a041-a044);
  a044=(a038+a041);
  a045=(a044+a010);
  a046=(a045*a002);
  a047=arg[2][1];
  a048=(a046*a019);
  a048=(a001+a048);
  a034=(a008*a034);
  a043=(a039*a043);
  a040=(a042*a040);
  a043=(a043+a040);
  a040=(a034+a043);
  a049=(a040+a020);
  a050=(a049*a022);
  a051=(a045*a003);
  a052=(a051*a009);
  a050=(a050-a052);
  a052=(a050*a009);
  a048=(a048+a052);
  a052=arg[1][2];
  a053=(a002*a052);
  a054=(a043*a053);
  a055=(a040*a031);
  a054=(a054+a055);
  a055=(a051*a013);
  a054=(a054+a055);
  a055=(a054*a016);
  a048=(a048-a055);
  a055=(a049*a026);
  a048=(a048-a055);
  a055=(a041*a052);
  a056=(a044*a015);
  a055=(a055+a056);
  a056=(a055*a027);
  a048=(a048-a056);
  a056=(a051*a024);
  a057=(a046*a022);
  a056=(a056-a057);
  a057=(a056*a024);
  a048=(a048-a057);
  a048=(a047*a048);
  a057=(a046*a048);
  a029=(a029+a057);
  a057=arg[0][3];
  a004=(a004+a057);
  a057=slopesim_arm_cos(a004);
  a058=arg[2][5];
  a059=(a057*a058);
  a004=slopesim_arm_sin(a004);
  a060=arg[2][16];
  a061=(a004*a060);
  a059=(a059-a061);
  a061=arg[2][7];
  a062=(a039*a061);
  a062=(a059+a062);
  a038=(a038+a062);
  a010=(a038+a010);
  a063=(a010*a002);
  a064=arg[2][2];
  a065=(a063*a019);
  a065=(a001+a065);
  a060=(a057*a060);
  a058=(a004*a058);
  a060=(a060+a058);
  a061=(a042*a061);
  a061=(a060+a061);
  a034=(a034+a061);
  a020=(a034+a020);
  a058=(a020*a022);
  a066=(a010*a003);
  a067=(a066*a009);
  a058=(a058-a067);
  a067=(a058*a009);
  a065=(a065+a067);
  a067=arg[1][3];
  a068=(a002*a067);
  a069=(a060*a068);
  a070=(a061*a053);
  a069=(a069+a070);
  a070=(a034*a031);
  a069=(a069+a070);
  a070=(a066*a013);
  a069=(a069+a070);
  a070=(a069*a016);
  a065=(a065-a070);
  a070=(a020*a026);
  a065=(a065-a070);
  a070=(a066*a024);
  a071=(a063*a022);
  a070=(a070-a071);
  a071=(a070*a024);
  a065=(a065-a071);
  a071=(a059*a067);
  a072=(a062*a052);
  a071=(a071+a072);
  a072=(a038*a015);
  a071=(a071+a072);
  a072=(a071*a027);
  a065=(a065-a072);
  a065=(a064*a065);
  a072=(a063*a065);
  a029=(a029+a072);
  a072=arg[5][1];
  a073=(a013*a024);
  a073=(a072-a073);
  a015=(a003*a015);
  a074=(a015*a009);
  a074=(a073+a074);
  a033=(a033*a003);
  a075=(a033*a035);
  a033=(a033*a037);
  a075=(a075-a033);
  a033=(a074*a075);
  a029=(a029+a033);
  a052=(a003*a052);
  a033=(a052+a015);
  a076=(a039*a042);
  a077=(a076*a003);
  a078=arg[3][1];
  a079=(a077*a078);
  a080=arg[3][4];
  a077=(a077*a080);
  a079=(a079-a077);
  a077=(a079*a009);
  a081=casadi_sq(a002);
  a082=arg[2][10];
  a083=(a081*a082);
  a084=casadi_sq(a003);
  a039=casadi_sq(a039);
  a085=(a039*a078);
  a086=(a084*a085);
  a083=(a083+a086);
  a042=casadi_sq(a042);
  a086=(a042*a080);
  a087=(a084*a086);
  a083=(a083+a087);
  a087=(a083*a022);
  a077=(a077+a087);
  a087=(a002*a003);
  a088=(a087*a085);
  a089=(a087*a086);
  a088=(a088+a089);
  a089=(a087*a082);
  a088=(a088-a089);
  a089=(a088*a024);
  a077=(a077+a089);
  a089=(a033*a077);
  a029=(a029+a089);
  a089=(a033*a009);
  a089=(a073+a089);
  a090=(a089*a079);
  a029=(a029+a090);
  a042=(a042*a078);
  a039=(a039*a080);
  a042=(a042+a039);
  a053=(a053+a031);
  a039=(a053*a024);
  a039=(a019-a039);
  a090=(a033*a022);
  a039=(a039-a090);
  a090=(a042*a039);
  a029=(a029+a090);
  a090=(a053*a009);
  a090=(a030+a090);
  a076=(a076*a002);
  a078=(a076*a078);
  a076=(a076*a080);
  a078=(a078-a076);
  a076=(a090*a078);
  a029=(a029+a076);
  a008=casadi_sq(a008);
  a076=(a008*a035);
  a005=casadi_sq(a005);
  a080=(a005*a037);
  a076=(a076+a080);
  a080=(a031*a024);
  a080=(a019-a080);
  a091=(a015*a022);
  a080=(a080-a091);
  a091=(a076*a080);
  a029=(a029+a091);
  a067=(a003*a067);
  a091=(a033+a067);
  a092=(a057*a004);
  a093=(a092*a003);
  a094=arg[3][2];
  a095=(a093*a094);
  a096=arg[3][5];
  a093=(a093*a096);
  a095=(a095-a093);
  a093=(a095*a009);
  a097=arg[2][11];
  a098=(a081*a097);
  a057=casadi_sq(a057);
  a099=(a057*a094);
  a100=(a084*a099);
  a098=(a098+a100);
  a004=casadi_sq(a004);
  a100=(a004*a096);
  a101=(a084*a100);
  a098=(a098+a101);
  a101=(a098*a022);
  a093=(a093+a101);
  a101=(a087*a099);
  a102=(a087*a100);
  a101=(a101+a102);
  a102=(a087*a097);
  a101=(a101-a102);
  a102=(a101*a024);
  a093=(a093+a102);
  a102=(a091*a093);
  a029=(a029+a102);
  a102=(a091*a009);
  a073=(a073+a102);
  a102=(a073*a095);
  a029=(a029+a102);
  a068=(a053+a068);
  a102=(a068*a009);
  a030=(a030+a102);
  a092=(a092*a002);
  a102=(a092*a094);
  a092=(a092*a096);
  a102=(a102-a092);
  a092=(a030*a102);
  a029=(a029+a092);
  a004=(a004*a094);
  a057=(a057*a096);
  a004=(a004+a057);
  a057=(a068*a024);
  a057=(a019-a057);
  a096=(a091*a022);
  a057=(a057-a096);
  a096=(a004*a057);
  a029=(a029+a096);
  a096=(a036*a009);
  a005=(a005*a035);
  a035=(a005*a087);
  a008=(a008*a037);
  a037=(a008*a087);
  a035=(a035+a037);
  a037=arg[2][9];
  a087=(a087*a037);
  a035=(a035-a087);
  a087=(a035*a022);
  a096=(a096+a087);
  a087=(a081*a005);
  a094=(a081*a008);
  a087=(a087+a094);
  a094=(a084*a037);
  a087=(a087+a094);
  a094=(a087*a024);
  a096=(a096+a094);
  a094=(a031*a096);
  a029=(a029+a094);
  a094=(a075*a009);
  a037=(a081*a037);
  a005=(a084*a005);
  a037=(a037+a005);
  a008=(a084*a008);
  a037=(a037+a008);
  a008=(a037*a022);
  a094=(a094+a008);
  a008=(a035*a024);
  a094=(a094+a008);
  a008=(a094*a015);
  a029=(a029+a008);
  a008=(a094*a024);
  a029=(a029+a008);
  a008=(a075*a013);
  a005=(a035*a015);
  a008=(a008+a005);
  a005=(a031*a037);
  a008=(a008-a005);
  a005=(a008*a024);
  a029=(a029+a005);
  a005=(a077*a024);
  a029=(a029+a005);
  a005=(a093*a024);
  a029=(a029+a005);
  a005=(a033*a088);
  a092=(a079*a013);
  a005=(a005+a092);
  a092=(a053*a083);
  a005=(a005-a092);
  a092=(a005*a024);
  a029=(a029+a092);
  a092=(a091*a101);
  a103=(a095*a013);
  a092=(a092+a103);
  a103=(a068*a098);
  a092=(a092-a103);
  a103=(a092*a024);
  a029=(a029+a103);
  a103=arg[3][9];
  a103=(a103*a019);
  a029=(a029+a103);
  a103=arg[6][0];
  a025=(a025*a022);
  a025=(a103+a025);
  a104=(((casadi_real)2.)*a022);
  a028=(a104*a028);
  a025=(a025+a028);
  a028=(a021*a072);
  a025=(a025+a028);
  a011=(a002*a011);
  a011=(a011*a009);
  a021=(a021*a024);
  a011=(a011-a021);
  a021=(a011*a009);
  a025=(a025-a021);
  a021=(a018*a013);
  a028=(a006*a015);
  a021=(a021-a028);
  a028=(a021*a016);
  a025=(a025-a028);
  a028=(a012*a019);
  a025=(a025-a028);
  a025=(a000*a025);
  a028=(a025*a012);
  a029=(a029-a028);
  a055=(a104*a055);
  a055=(a103+a055);
  a028=(a049*a072);
  a055=(a055+a028);
  a056=(a056*a022);
  a055=(a055+a056);
  a056=(a051*a019);
  a055=(a055-a056);
  a045=(a045*a002);
  a045=(a045*a009);
  a049=(a049*a024);
  a045=(a045-a049);
  a049=(a045*a009);
  a055=(a055-a049);
  a049=(a046*a013);
  a056=(a043*a052);
  a049=(a049-a056);
  a056=(a040*a015);
  a049=(a049-a056);
  a056=(a049*a016);
  a055=(a055-a056);
  a055=(a047*a055);
  a056=(a051*a055);
  a029=(a029-a056);
  a071=(a104*a071);
  a071=(a103+a071);
  a056=(a020*a072);
  a071=(a071+a056);
  a070=(a070*a022);
  a071=(a071+a070);
  a070=(a066*a019);
  a071=(a071-a070);
  a010=(a010*a002);
  a010=(a010*a009);
  a020=(a020*a024);
  a010=(a010-a020);
  a020=(a010*a009);
  a071=(a071-a020);
  a020=(a063*a013);
  a067=(a060*a067);
  a020=(a020-a067);
  a052=(a061*a052);
  a020=(a020-a052);
  a052=(a034*a015);
  a020=(a020-a052);
  a052=(a020*a016);
  a071=(a071-a052);
  a071=(a064*a071);
  a052=(a066*a071);
  a029=(a029-a052);
  a052=(a078*a009);
  a067=(a088*a022);
  a052=(a052+a067);
  a085=(a081*a085);
  a086=(a081*a086);
  a085=(a085+a086);
  a082=(a084*a082);
  a085=(a085+a082);
  a082=(a085*a024);
  a052=(a052+a082);
  a082=(a053*a052);
  a029=(a029+a082);
  a082=(a102*a009);
  a086=(a101*a022);
  a082=(a082+a086);
  a099=(a081*a099);
  a081=(a081*a100);
  a099=(a099+a081);
  a084=(a084*a097);
  a099=(a099+a084);
  a084=(a099*a024);
  a082=(a082+a084);
  a084=(a068*a082);
  a029=(a029+a084);
  a084=(a096*a022);
  a029=(a029-a084);
  a084=(a036*a013);
  a097=(a087*a015);
  a084=(a084+a097);
  a097=(a031*a035);
  a084=(a084-a097);
  a097=(a084*a022);
  a029=(a029-a097);
  a097=(a052*a022);
  a029=(a029-a097);
  a097=(a082*a022);
  a029=(a029-a097);
  a097=(a033*a085);
  a081=(a053*a088);
  a097=(a097-a081);
  a081=(a078*a013);
  a097=(a097+a081);
  a081=(a097*a022);
  a029=(a029-a081);
  a081=(a091*a099);
  a100=(a068*a101);
  a081=(a081-a100);
  a100=(a102*a013);
  a081=(a081+a100);
  a100=(a081*a022);
  a029=(a029-a100);
  a100=arg[3][7];
  a086=(a002*a100);
  a067=arg[3][6];
  a070=(a086*a067);
  a056=arg[3][8];
  a028=(a022*a056);
  a105=(a003*a100);
  a106=(a105*a009);
  a028=(a028-a106);
  a028=(a009*a028);
  a001=(a001+a028);
  a028=(a105*a024);
  a107=(a086*a022);
  a028=(a028-a107);
  a107=(a028*a024);
  a001=(a001-a107);
  a107=(a026*a056);
  a001=(a001-a107);
  a107=-((casadi_real)2.);
  a107=(a107*a106);
  a107=(a107*a013);
  a001=(a001+a107);
  a107=(a002*a019);
  a107=(a107*a100);
  a001=(a001+a107);
  a070=(a070*a001);
  a029=(a029+a070);
  a067=(a105*a067);
  a028=(a028*a022);
  a103=(a103+a028);
  a028=(a072*a056);
  a103=(a103+a028);
  a105=(a105*a019);
  a103=(a103-a105);
  a105=(a002*a009);
  a105=(a105*a100);
  a056=(a024*a056);
  a105=(a105-a056);
  a105=(a009*a105);
  a103=(a103-a105);
  a086=(a086*a016);
  a086=(a086*a013);
  a103=(a103-a086);
  a067=(a067*a103);
  a029=(a029-a067);
  res[0][0]=a029;
  a029=(a095*a022);
  a067=(a102*a024);
  a029=(a029+a067);
  a067=(a004*a009);
  a029=(a029+a067);
  a067=(a029*a022);
  a103=(a029*a068);
  a067=(a067-a103);
  a103=(a091*a102);
  a068=(a095*a068);
  a103=(a103-a068);
  a004=(a004*a013);
  a103=(a103+a004);
  a004=(a103*a022);
  a067=(a067+a004);
  a004=(a073*a101);
  a067=(a067+a004);
  a099=(a030*a099);
  a067=(a067+a099);
  a102=(a102*a057);
  a067=(a067+a102);
  a102=(a093*a013);
  a067=(a067-a102);
  a093=(a093*a009);
  a067=(a067-a093);
  a092=(a092*a009);
  a067=(a067-a092);
  a067=(a003*a067);
  a073=(a073*a098);
  a095=(a095*a057);
  a073=(a073+a095);
  a030=(a030*a101);
  a073=(a073+a030);
  a030=(a082*a013);
  a073=(a073+a030);
  a082=(a082*a009);
  a073=(a073+a082);
  a081=(a081*a009);
  a073=(a073+a081);
  a091=(a029*a091);
  a073=(a073-a091);
  a029=(a029*a024);
  a073=(a073-a029);
  a103=(a103*a024);
  a073=(a073-a103);
  a073=(a002*a073);
  a067=(a067-a073);
  a073=(a079*a022);
  a103=(a042*a009);
  a073=(a073+a103);
  a103=(a078*a024);
  a073=(a073+a103);
  a103=(a073*a022);
  a029=(a073*a053);
  a103=(a103-a029);
  a029=(a033*a078);
  a053=(a079*a053);
  a029=(a029-a053);
  a042=(a042*a013);
  a029=(a029+a042);
  a042=(a029*a022);
  a103=(a103+a042);
  a042=(a089*a088);
  a103=(a103+a042);
  a078=(a039*a078);
  a103=(a103+a078);
  a085=(a090*a085);
  a103=(a103+a085);
  a085=(a077*a013);
  a103=(a103-a085);
  a077=(a077*a009);
  a103=(a103-a077);
  a005=(a005*a009);
  a103=(a103-a005);
  a103=(a003*a103);
  a103=(a067+a103);
  a089=(a089*a083);
  a079=(a079*a039);
  a089=(a089+a079);
  a090=(a090*a088);
  a089=(a089+a090);
  a090=(a052*a013);
  a089=(a089+a090);
  a052=(a052*a009);
  a089=(a089+a052);
  a097=(a097*a009);
  a089=(a089+a097);
  a033=(a073*a033);
  a089=(a089-a033);
  a073=(a073*a024);
  a089=(a089-a073);
  a029=(a029*a024);
  a089=(a089-a029);
  a089=(a002*a089);
  a103=(a103-a089);
  a089=arg[6][2];
  a051=(a051*a026);
  a051=(a089+a051);
  a045=(a045*a024);
  a051=(a051+a045);
  a049=(a049*a027);
  a051=(a051+a049);
  a054=(a104*a054);
  a051=(a051+a054);
  a046=(a046*a072);
  a051=(a051-a046);
  a050=(a050*a022);
  a051=(a051-a050);
  a047=(a047*a051);
  a044=(a044*a047);
  a044=(a103+a044);
  a055=(a055*a002);
  a051=(a040*a055);
  a044=(a044-a051);
  a048=(a048*a003);
  a040=(a040*a048);
  a044=(a044-a040);
  a066=(a066*a026);
  a066=(a089+a066);
  a010=(a010*a024);
  a066=(a066+a010);
  a020=(a020*a027);
  a066=(a066+a020);
  a069=(a104*a069);
  a066=(a066+a069);
  a063=(a063*a072);
  a066=(a066-a063);
  a058=(a058*a022);
  a066=(a066-a058);
  a064=(a064*a066);
  a038=(a038*a064);
  a044=(a044+a038);
  a071=(a071*a002);
  a038=(a034*a071);
  a044=(a044-a038);
  a065=(a065*a003);
  a034=(a034*a065);
  a044=(a044-a034);
  a087=(a032*a087);
  a034=(a036*a080);
  a087=(a087+a034);
  a034=(a036*a024);
  a038=(a075*a022);
  a034=(a034+a038);
  a038=(a076*a009);
  a034=(a034+a038);
  a038=(a034*a022);
  a087=(a087+a038);
  a036=(a036*a015);
  a076=(a076*a013);
  a036=(a036+a076);
  a076=(a075*a031);
  a036=(a036-a076);
  a076=(a036*a022);
  a087=(a087+a076);
  a076=(a074*a035);
  a087=(a087+a076);
  a031=(a034*a031);
  a087=(a087-a031);
  a031=(a094*a013);
  a087=(a087-a031);
  a094=(a094*a009);
  a087=(a087-a094);
  a008=(a008*a009);
  a087=(a087-a008);
  a087=(a003*a087);
  a044=(a044+a087);
  a032=(a032*a035);
  a074=(a074*a037);
  a032=(a032+a074);
  a075=(a075*a080);
  a032=(a032+a075);
  a013=(a096*a013);
  a032=(a032+a013);
  a096=(a096*a009);
  a032=(a032+a096);
  a084=(a084*a009);
  a032=(a032+a084);
  a015=(a034*a015);
  a032=(a032-a015);
  a034=(a034*a024);
  a032=(a032-a034);
  a036=(a036*a024);
  a032=(a032-a036);
  a032=(a002*a032);
  a044=(a044-a032);
  a017=(a006*a017);
  a017=(a017*a003);
  a044=(a044-a017);
  a006=(a006*a025);
  a006=(a006*a002);
  a044=(a044-a006);
  a007=(a007*a000);
  a011=(a011*a024);
  a089=(a089+a011);
  a021=(a021*a027);
  a089=(a089+a021);
  a012=(a012*a026);
  a089=(a089+a012);
  a014=(a014*a104);
  a089=(a089+a014);
  a018=(a018*a072);
  a089=(a089-a018);
  a023=(a023*a022);
  a089=(a089-a023);
  a007=(a007*a089);
  a044=(a044+a007);
  res[0][1]=a044;
  a041=(a041*a047);
  a103=(a103+a041);
  a055=(a043*a055);
  a103=(a103-a055);
  a043=(a043*a048);
  a103=(a103-a043);
  a062=(a062*a064);
  a103=(a103+a062);
  a062=(a061*a071);
  a103=(a103-a062);
  a061=(a061*a065);
  a103=(a103-a061);
  res[0][2]=a103;
  a059=(a059*a064);
  a067=(a067+a059);
  a071=(a060*a071);
  a067=(a067-a071);
  a060=(a060*a065);
  a067=(a067-a060);
  res[0][3]=a067;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_base_terms(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f22(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_base_terms_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_base_terms_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_base_terms_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_base_terms_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_base_terms_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_base_terms_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_base_terms_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_base_terms_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    case 3: return "ps";
    case 4: return "omega_b";
    case 5: return "alpha_b";
    case 6: return "a_b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_base_terms_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "tau_base";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_base_terms_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s1;
    case 3: return casadi_s13;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_base_terms_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_base_terms_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_base_terms_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_com_kinematics:(q[4],p[17],ps[10])->(p_c[3x4],J_c[3x16]) */
static int casadi_f23(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26;
  a00=arg[0][0];
  a01=slopesim_arm_cos(a00);
  a02=arg[2][7];
  a03=(a01*a02);
  res[0][0]=a03;
  a00=slopesim_arm_sin(a00);
  a02=(a00*a02);
  res[0][1]=a02;
  a04=arg[2][8];
  res[0][2]=a04;
  a04=arg[0][1];
  a05=slopesim_arm_cos(a04);
  a06=arg[1][3];
  a07=(a05*a06);
  a08=slopesim_arm_sin(a04);
  a09=arg[1][14];
  a10=(a08*a09);
  a07=(a07-a10);
  a10=arg[1][12];
  a11=(a07+a10);
  a12=(a01*a11);
  res[0][3]=a12;
  a11=(a00*a11);
  res[0][4]=a11;
  a09=(a05*a09);
  a06=(a08*a06);
  a09=(a09+a06);
  a06=arg[1][13];
  a13=(a09+a06);
  res[0][5]=a13;
  a13=arg[1][6];
  a05=(a05*a13);
  a14=arg[0][2];
  a04=(a04+a14);
  a14=slopesim_arm_cos(a04);
  a15=arg[1][4];
  a16=(a14*a15);
  a17=slopesim_arm_sin(a04);
  a18=arg[1][15];
  a19=(a17*a18);
  a16=(a16-a19);
  a19=(a05+a16);
  a20=(a19+a10);
  a21=(a01*a20);
  res[0][6]=a21;
  a20=(a20*a00);
  res[0][7]=a20;
  a08=(a08*a13);
  a18=(a14*a18);
  a15=(a17*a15);
  a18=(a18+a15);
  a15=(a08+a18);
  a13=(a15+a06);
  res[0][8]=a13;
  a13=arg[0][3];
  a04=(a04+a13);
  a13=slopesim_arm_cos(a04);
  a22=arg[1][5];
  a23=(a13*a22);
  a04=slopesim_arm_sin(a04);
  a24=arg[1][16];
  a25=(a04*a24);
  a23=(a23-a25);
  a25=arg[1][7];
  a14=(a14*a25);
  a14=(a23+a14);
  a05=(a05+a14);
  a10=(a05+a10);
  a26=(a01*a10);
  res[0][9]=a26;
  a10=(a00*a10);
  res[0][10]=a10;
  a13=(a13*a24);
  a04=(a04*a22);
  a13=(a13+a04);
  a17=(a17*a25);
  a17=(a13+a17);
  a08=(a08+a17);
  a06=(a08+a06);
  res[0][11]=a06;
  a02=(-a02);
  res[1][0]=a02;
  res[1][1]=a03;
  a03=((casadi_real)0.);
  res[1][2]=a03;
  res[1][3]=a03;
  res[1][4]=a03;
  res[1][5]=a03;
  res[1][6]=a03;
  res[1][7]=a03;
  res[1][8]=a03;
  res[1][9]=a03;
  res[1][10]=a03;
  res[1][11]=a03;
  a11=(-a11);
  res[1][12]=a11;
  res[1][13]=a12;
  res[1][14]=a03;
  a12=(a01*a09);
  a12=(-a12);
  res[1][15]=a12;
  a09=(a00*a09);
  a09=(-a09);
  res[1][16]=a09;
  res[1][17]=a07;
  res[1][18]=a03;
  res[1][19]=a03;
  res[1][20]=a03;
  res[1][21]=a03;
  res[1][22]=a03;
  res[1][23]=a03;
  a20=(-a20);
  res[1][24]=a20;
  res[1][25]=a21;
  res[1][26]=a03;
  a21=(a01*a15);
  a21=(-a21);
  res[1][27]=a21;
  a15=(a00*a15);
  a15=(-a15);
  res[1][28]=a15;
  res[1][29]=a19;
  a19=(a01*a18);
  a19=(-a19);
  res[1][30]=a19;
  a18=(a00*a18);
  a18=(-a18);
  res[1][31]=a18;
  res[1][32]=a16;
  res[1][33]=a03;
  res[1][34]=a03;
  res[1][35]=a03;
  a10=(-a10);
  res[1][36]=a10;
  res[1][37]=a26;
  res[1][38]=a03;
  a03=(a01*a08);
  a03=(-a03);
  res[1][39]=a03;
  a08=(a00*a08);
  a08=(-a08);
  res[1][40]=a08;
  res[1][41]=a05;
  a05=(a01*a17);
  a05=(-a05);
  res[1][42]=a05;
  a17=(a00*a17);
  a17=(-a17);
  res[1][43]=a17;
  res[1][44]=a14;
  a01=(a01*a13);
  a01=(-a01);
  res[1][45]=a01;
  a00=(a00*a13);
  a00=(-a00);
  res[1][46]=a00;
  res[1][47]=a23;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_com_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f23(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_com_kinematics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_com_kinematics_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_com_kinematics_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_com_kinematics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_com_kinematics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_com_kinematics_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_com_kinematics_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_com_kinematics_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    case 2: return "ps";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_com_kinematics_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "p_c";
    case 1: return "J_c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_com_kinematics_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s1;
    case 2: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_com_kinematics_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s15;
    case 1: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_com_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_com_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_swing_tool_kinematics:(q[4],p[17])->(x_tool[3],J_tool[3x4]) */
static int casadi_f24(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12;
  a00=arg[0][0];
  a01=slopesim_arm_cos(a00);
  a02=arg[1][8];
  a03=arg[0][1];
  a04=arg[0][2];
  a04=(a03+a04);
  a05=arg[0][3];
  a05=(a04+a05);
  a06=slopesim_arm_cos(a05);
  a06=(a02*a06);
  a07=arg[1][7];
  a08=slopesim_arm_cos(a04);
  a08=(a07*a08);
  a08=(a06+a08);
  a09=arg[1][6];
  a10=slopesim_arm_cos(a03);
  a10=(a09*a10);
  a10=(a08+a10);
  a11=arg[1][12];
  a11=(a10+a11);
  a12=(a01*a11);
  res[0][0]=a12;
  a00=slopesim_arm_sin(a00);
  a11=(a11*a00);
  res[0][1]=a11;
  a05=slopesim_arm_sin(a05);
  a02=(a02*a05);
  a04=slopesim_arm_sin(a04);
  a07=(a07*a04);
  a07=(a02+a07);
  a03=slopesim_arm_sin(a03);
  a09=(a09*a03);
  a09=(a07+a09);
  a03=arg[1][13];
  a03=(a09+a03);
  res[0][2]=a03;
  a11=(-a11);
  res[1][0]=a11;
  res[1][1]=a12;
  a12=((casadi_real)0.);
  res[1][2]=a12;
  a12=(a01*a09);
  a12=(-a12);
  res[1][3]=a12;
  a09=(a09*a00);
  a09=(-a09);
  res[1][4]=a09;
  res[1][5]=a10;
  a10=(a01*a07);
  a10=(-a10);
  res[1][6]=a10;
  a07=(a07*a00);
  a07=(-a07);
  res[1][7]=a07;
  res[1][8]=a08;
  a01=(a01*a02);
  a01=(-a01);
  res[1][9]=a01;
  a02=(a02*a00);
  a02=(-a02);
  res[1][10]=a02;
  res[1][11]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_tool_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f24(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_tool_kinematics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_tool_kinematics_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_tool_kinematics_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_swing_tool_kinematics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_tool_kinematics_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_swing_tool_kinematics_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_swing_tool_kinematics_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_tool_kinematics_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_swing_tool_kinematics_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "x_tool";
    case 1: return "J_tool";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_tool_kinematics_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_swing_tool_kinematics_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_tool_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_swing_tool_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* slopesim_cg_base_terms:(q[3],qd[3],p[17],ps[10],swing,omega_b[3],alpha_b[3],a_b[3])->(tau_base[3]) */
static int casadi_f25(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68;
  a00=arg[4][0];
  a01=slopesim_arm_sin(a00);
  a02=arg[6][1];
  a03=arg[1][0];
  a04=(a01*a03);
  a05=arg[1][1];
  a06=(a01*a05);
  a07=(a04+a06);
  a08=arg[1][2];
  a09=(a01*a08);
  a10=(a07+a09);
  a11=arg[5][2];
  a12=(a10*a11);
  a12=(a02+a12);
  a13=arg[0][0];
  a14=arg[0][1];
  a14=(a13+a14);
  a15=arg[0][2];
  a15=(a14+a15);
  a16=slopesim_arm_cos(a15);
  a17=casadi_sq(a16);
  a18=arg[3][2];
  a19=(a17*a18);
  a00=slopesim_arm_cos(a00);
  a20=(a01*a00);
  a21=(a19*a20);
  a15=slopesim_arm_sin(a15);
  a22=casadi_sq(a15);
  a23=arg[3][5];
  a24=(a22*a23);
  a25=(a24*a20);
  a21=(a21+a25);
  a25=arg[2][11];
  a26=(a20*a25);
  a21=(a21-a26);
  a26=(a12*a21);
  a27=(a00*a03);
  a28=(a00*a05);
  a29=(a27+a28);
  a30=(a00*a08);
  a31=(a29+a30);
  a32=(a16*a15);
  a33=(a00*a32);
  a34=(a33*a18);
  a33=(a33*a23);
  a34=(a34-a33);
  a33=arg[5][0];
  a35=(a34*a33);
  a32=(a01*a32);
  a36=(a32*a18);
  a32=(a32*a23);
  a36=(a36-a32);
  a32=arg[5][1];
  a37=(a36*a32);
  a35=(a35+a37);
  a17=(a17*a23);
  a22=(a22*a18);
  a17=(a17+a22);
  a17=(a11*a17);
  a35=(a35+a17);
  a17=(a31*a35);
  a26=(a26-a17);
  a17=arg[6][0];
  a22=(a31*a11);
  a22=(a17+a22);
  a18=casadi_sq(a01);
  a23=(a18*a25);
  a37=casadi_sq(a00);
  a38=(a19*a37);
  a23=(a23+a38);
  a38=(a24*a37);
  a23=(a23+a38);
  a38=(a22*a23);
  a26=(a26+a38);
  a38=arg[6][2];
  a39=(a31*a33);
  a39=(a38-a39);
  a40=(a10*a32);
  a39=(a39-a40);
  a40=(a34*a39);
  a26=(a26+a40);
  a40=(a35*a32);
  a26=(a26+a40);
  a40=(a10*a34);
  a41=(a31*a36);
  a40=(a40-a41);
  a41=(a40*a32);
  a26=(a26+a41);
  a41=(a10*a21);
  a19=(a18*a19);
  a24=(a18*a24);
  a19=(a19+a24);
  a25=(a37*a25);
  a19=(a19+a25);
  a25=(a31*a19);
  a41=(a41-a25);
  a41=(a11*a41);
  a26=(a26-a41);
  a41=(a21*a33);
  a25=(a36*a11);
  a41=(a41+a25);
  a25=(a19*a32);
  a41=(a41+a25);
  a41=(a11*a41);
  a26=(a26-a41);
  a26=(a01*a26);
  a12=(a12*a19);
  a22=(a21*a22);
  a12=(a12+a22);
  a39=(a39*a36);
  a12=(a12+a39);
  a39=(a10*a23);
  a31=(a21*a31);
  a39=(a39-a31);
  a39=(a11*a39);
  a12=(a12+a39);
  a21=(a21*a32);
  a23=(a23*a33);
  a21=(a21+a23);
  a34=(a34*a11);
  a21=(a21+a34);
  a21=(a11*a21);
  a12=(a12+a21);
  a10=(a10*a35);
  a12=(a12-a10);
  a35=(a35*a33);
  a12=(a12-a35);
  a40=(a40*a33);
  a12=(a12-a40);
  a12=(a00*a12);
  a26=(a26-a12);
  a12=(a07*a11);
  a12=(a02+a12);
  a40=slopesim_arm_cos(a14);
  a35=casadi_sq(a40);
  a10=arg[3][1];
  a21=(a35*a10);
  a34=(a21*a20);
  a14=slopesim_arm_sin(a14);
  a23=casadi_sq(a14);
  a39=arg[3][4];
  a31=(a23*a39);
  a36=(a31*a20);
  a34=(a34+a36);
  a36=arg[2][10];
  a22=(a20*a36);
  a34=(a34-a22);
  a22=(a12*a34);
  a19=(a40*a14);
  a41=(a00*a19);
  a25=(a41*a10);
  a41=(a41*a39);
  a25=(a25-a41);
  a41=(a25*a33);
  a19=(a01*a19);
  a24=(a19*a10);
  a19=(a19*a39);
  a24=(a24-a19);
  a19=(a24*a32);
  a41=(a41+a19);
  a35=(a35*a39);
  a23=(a23*a10);
  a35=(a35+a23);
  a35=(a11*a35);
  a41=(a41+a35);
  a35=(a29*a41);
  a22=(a22-a35);
  a35=(a29*a11);
  a35=(a17+a35);
  a23=(a21*a37);
  a10=(a31*a37);
  a23=(a23+a10);
  a10=(a18*a36);
  a23=(a23+a10);
  a10=(a35*a23);
  a22=(a22+a10);
  a10=(a29*a33);
  a10=(a38-a10);
  a39=(a07*a32);
  a10=(a10-a39);
  a39=(a25*a10);
  a22=(a22+a39);
  a39=(a07*a25);
  a19=(a29*a24);
  a39=(a39-a19);
  a19=(a39*a32);
  a22=(a22+a19);
  a19=(a41*a32);
  a22=(a22+a19);
  a19=(a07*a34);
  a21=(a21*a18);
  a31=(a31*a18);
  a21=(a21+a31);
  a36=(a37*a36);
  a21=(a21+a36);
  a36=(a29*a21);
  a19=(a19-a36);
  a19=(a11*a19);
  a22=(a22-a19);
  a19=(a34*a33);
  a36=(a24*a11);
  a19=(a19+a36);
  a36=(a21*a32);
  a19=(a19+a36);
  a19=(a11*a19);
  a22=(a22-a19);
  a22=(a01*a22);
  a22=(a26+a22);
  a12=(a12*a21);
  a35=(a34*a35);
  a12=(a12+a35);
  a10=(a10*a24);
  a12=(a12+a10);
  a10=(a07*a23);
  a29=(a34*a29);
  a10=(a10-a29);
  a10=(a11*a10);
  a12=(a12+a10);
  a34=(a34*a32);
  a23=(a23*a33);
  a34=(a34+a23);
  a25=(a25*a11);
  a34=(a34+a25);
  a34=(a11*a34);
  a12=(a12+a34);
  a07=(a07*a41);
  a12=(a12-a07);
  a39=(a39*a33);
  a12=(a12-a39);
  a41=(a41*a33);
  a12=(a12-a41);
  a12=(a00*a12);
  a22=(a22-a12);
  a12=(a27*a11);
  a41=(a12+a17);
  a39=arg[2][9];
  a07=(a18*a39);
  a34=slopesim_arm_cos(a13);
  a25=casadi_sq(a34);
  a23=arg[3][0];
  a10=(a25*a23);
  a29=(a37*a10);
  a07=(a07+a29);
  a13=slopesim_arm_sin(a13);
  a29=casadi_sq(a13);
  a24=arg[3][3];
  a35=(a29*a24);
  a21=(a37*a35);
  a07=(a07+a21);
  a21=(a41*a07);
  a19=(a04*a11);
  a36=(a19+a02);
  a31=(a10*a20);
  a42=(a35*a20);
  a31=(a31+a42);
  a20=(a20*a39);
  a31=(a31-a20);
  a20=(a36*a31);
  a21=(a21+a20);
  a20=(a34*a13);
  a42=(a00*a20);
  a43=(a42*a23);
  a42=(a42*a24);
  a43=(a43-a42);
  a42=(a01*a43);
  a42=(a42*a03);
  a20=(a01*a20);
  a44=(a20*a23);
  a20=(a20*a24);
  a44=(a44-a20);
  a20=(a27*a44);
  a42=(a42-a20);
  a20=(a42*a32);
  a21=(a21+a20);
  a20=(a44*a32);
  a45=(a43*a33);
  a20=(a20+a45);
  a25=(a25*a24);
  a29=(a29*a23);
  a25=(a25+a29);
  a25=(a11*a25);
  a20=(a20+a25);
  a25=(a20*a32);
  a21=(a21+a25);
  a25=(a27*a33);
  a25=(a38-a25);
  a29=(a04*a32);
  a25=(a25-a29);
  a29=(a25*a43);
  a21=(a21+a29);
  a29=(a27*a20);
  a21=(a21-a29);
  a29=(a01*a31);
  a29=(a29*a03);
  a10=(a18*a10);
  a18=(a18*a35);
  a10=(a10+a18);
  a37=(a37*a39);
  a10=(a10+a37);
  a37=(a27*a10);
  a29=(a29-a37);
  a29=(a11*a29);
  a21=(a21-a29);
  a29=(a31*a33);
  a37=(a44*a11);
  a29=(a29+a37);
  a37=(a10*a32);
  a29=(a29+a37);
  a29=(a11*a29);
  a21=(a21-a29);
  a21=(a01*a21);
  a21=(a22+a21);
  a29=arg[7][1];
  a37=arg[2][6];
  a39=(a13*a37);
  a18=arg[2][16];
  a35=(a16*a18);
  a23=arg[2][5];
  a24=(a15*a23);
  a35=(a35+a24);
  a24=arg[2][7];
  a45=(a14*a24);
  a45=(a35+a45);
  a46=(a39+a45);
  a47=arg[2][13];
  a48=(a46+a47);
  a49=(a48*a32);
  a37=(a34*a37);
  a16=(a16*a23);
  a15=(a15*a18);
  a16=(a16-a15);
  a24=(a40*a24);
  a24=(a16+a24);
  a15=(a37+a24);
  a18=arg[2][12];
  a23=(a15+a18);
  a50=(a01*a23);
  a50=(a50*a11);
  a49=(a49-a50);
  a50=(a49*a11);
  a50=(a29+a50);
  a51=(a27*a46);
  a52=(a28*a45);
  a51=(a51+a52);
  a30=(a35*a30);
  a51=(a51+a30);
  a30=(((casadi_real)2.)*a11);
  a52=(a51*a30);
  a50=(a50-a52);
  a52=(a00*a23);
  a53=(a52*a38);
  a50=(a50+a53);
  a53=(((casadi_real)2.)*a33);
  a08=(a16*a08);
  a54=(a24*a05);
  a08=(a08+a54);
  a54=(a15*a03);
  a08=(a08+a54);
  a54=(a53*a08);
  a50=(a50-a54);
  a54=(a48*a17);
  a50=(a50-a54);
  a54=(a01*a23);
  a55=(a54*a33);
  a52=(a52*a32);
  a55=(a55-a52);
  a52=(a55*a33);
  a50=(a50-a52);
  a50=(a01*a50);
  a52=arg[2][2];
  a56=(a46*a52);
  a57=(a50*a56);
  a21=(a21-a57);
  a57=arg[2][4];
  a58=(a40*a57);
  a59=arg[2][15];
  a60=(a14*a59);
  a58=(a58-a60);
  a37=(a37+a58);
  a60=arg[2][1];
  a61=arg[7][2];
  a62=(a01*a17);
  a63=(a37+a18);
  a64=(a62*a63);
  a64=(a61+a64);
  a40=(a40*a59);
  a14=(a14*a57);
  a40=(a40+a14);
  a39=(a39+a40);
  a14=(a04*a39);
  a57=(a40*a06);
  a14=(a14+a57);
  a57=(a53*a14);
  a64=(a64-a57);
  a57=(a00*a63);
  a57=(a57*a11);
  a59=(a39+a47);
  a65=(a59*a33);
  a57=(a57-a65);
  a65=(a57*a33);
  a64=(a64+a65);
  a65=(a00*a02);
  a66=(a65*a63);
  a64=(a64-a66);
  a66=(((casadi_real)2.)*a32);
  a67=(a27*a39);
  a28=(a40*a28);
  a67=(a67+a28);
  a28=(a66*a67);
  a64=(a64+a28);
  a28=(a59*a32);
  a68=(a01*a63);
  a68=(a68*a11);
  a28=(a28-a68);
  a68=(a28*a32);
  a64=(a64-a68);
  a64=(a60*a64);
  a68=(a37*a64);
  a21=(a21+a68);
  a68=(a62*a23);
  a68=(a61+a68);
  a46=(a04*a46);
  a06=(a06*a45);
  a46=(a46+a06);
  a09=(a35*a09);
  a46=(a46+a09);
  a09=(a53*a46);
  a68=(a68-a09);
  a09=(a00*a23);
  a09=(a09*a11);
  a06=(a48*a33);
  a09=(a09-a06);
  a06=(a09*a33);
  a68=(a68+a06);
  a23=(a65*a23);
  a68=(a68-a23);
  a51=(a66*a51);
  a68=(a68+a51);
  a49=(a49*a32);
  a68=(a68-a49);
  a68=(a52*a68);
  a15=(a15*a68);
  a21=(a21+a15);
  a39=(a39*a60);
  a15=arg[7][0];
  a05=(a58*a05);
  a37=(a37*a03);
  a05=(a05+a37);
  a37=(a66*a05);
  a37=(a15+a37);
  a49=(a59*a02);
  a37=(a37+a49);
  a49=(a01*a63);
  a51=(a49*a33);
  a63=(a00*a63);
  a23=(a63*a32);
  a51=(a51-a23);
  a23=(a51*a32);
  a37=(a37+a23);
  a57=(a57*a11);
  a37=(a37-a57);
  a14=(a14*a30);
  a37=(a37+a14);
  a49=(a49*a38);
  a37=(a37-a49);
  a37=(a00*a37);
  a49=(a39*a37);
  a21=(a21-a49);
  a67=(a67*a30);
  a67=(a29-a67);
  a28=(a28*a11);
  a67=(a67+a28);
  a63=(a63*a38);
  a67=(a67+a63);
  a05=(a53*a05);
  a67=(a67-a05);
  a59=(a59*a17);
  a67=(a67-a59);
  a51=(a51*a33);
  a67=(a67-a51);
  a67=(a01*a67);
  a39=(a39*a67);
  a21=(a21-a39);
  a08=(a66*a08);
  a08=(a15+a08);
  a48=(a48*a02);
  a08=(a08+a48);
  a55=(a55*a32);
  a08=(a08+a55);
  a09=(a09*a11);
  a08=(a08-a09);
  a46=(a46*a30);
  a08=(a08+a46);
  a54=(a54*a38);
  a08=(a08-a54);
  a08=(a00*a08);
  a56=(a56*a08);
  a21=(a21-a56);
  a41=(a41*a31);
  a36=(a36*a10);
  a41=(a41+a36);
  a44=(a44*a25);
  a41=(a41+a44);
  a44=(a07*a04);
  a25=(a27*a31);
  a44=(a44-a25);
  a44=(a11*a44);
  a41=(a41+a44);
  a07=(a07*a33);
  a31=(a31*a32);
  a07=(a07+a31);
  a43=(a43*a11);
  a07=(a07+a43);
  a07=(a11*a07);
  a41=(a41+a07);
  a42=(a42*a33);
  a41=(a41-a42);
  a42=(a20*a04);
  a41=(a41-a42);
  a20=(a20*a33);
  a41=(a41-a20);
  a41=(a00*a41);
  a21=(a21-a41);
  a41=arg[2][14];
  a20=(a34*a41);
  a42=arg[2][3];
  a07=(a13*a42);
  a20=(a20+a07);
  a07=arg[2][0];
  a43=(a20*a07);
  a31=(a01*a43);
  a44=(-a20);
  a44=(((casadi_real)2.)*a44);
  a12=(a12*a44);
  a29=(a29+a12);
  a47=(a20+a47);
  a12=(a47*a32);
  a34=(a34*a42);
  a13=(a13*a41);
  a34=(a34-a13);
  a18=(a34+a18);
  a13=(a01*a18);
  a13=(a13*a11);
  a12=(a12-a13);
  a13=(a12*a11);
  a29=(a29+a13);
  a13=(a00*a18);
  a41=(a13*a38);
  a29=(a29+a41);
  a03=(a34*a03);
  a41=(a53*a03);
  a29=(a29-a41);
  a17=(a47*a17);
  a29=(a29-a17);
  a01=(a01*a18);
  a17=(a01*a33);
  a13=(a13*a32);
  a17=(a17-a13);
  a13=(a17*a33);
  a29=(a29-a13);
  a31=(a31*a29);
  a21=(a21-a31);
  a43=(a00*a43);
  a03=(a66*a03);
  a15=(a15+a03);
  a02=(a47*a02);
  a15=(a15+a02);
  a17=(a17*a32);
  a15=(a15+a17);
  a19=(a19*a44);
  a15=(a15-a19);
  a00=(a00*a18);
  a00=(a00*a11);
  a47=(a47*a33);
  a00=(a00-a47);
  a11=(a00*a11);
  a15=(a15-a11);
  a01=(a01*a38);
  a15=(a15-a01);
  a43=(a43*a15);
  a21=(a21-a43);
  a34=(a34*a07);
  a62=(a18*a62);
  a61=(a61+a62);
  a00=(a00*a33);
  a61=(a61+a00);
  a18=(a18*a65);
  a61=(a61-a18);
  a12=(a12*a32);
  a61=(a61-a12);
  a04=(a04*a20);
  a04=(a04*a53);
  a61=(a61-a04);
  a27=(a27*a20);
  a27=(a27*a66);
  a61=(a61+a27);
  a34=(a34*a61);
  a21=(a21+a34);
  res[0][0]=a21;
  a45=(a45*a52);
  a21=(a50*a45);
  a22=(a22-a21);
  a40=(a40*a60);
  a37=(a40*a37);
  a22=(a22-a37);
  a40=(a40*a67);
  a22=(a22-a40);
  a45=(a45*a08);
  a22=(a22-a45);
  a58=(a58*a64);
  a22=(a22+a58);
  a24=(a24*a68);
  a22=(a22+a24);
  res[0][1]=a22;
  a35=(a35*a52);
  a50=(a50*a35);
  a26=(a26-a50);
  a35=(a35*a08);
  a26=(a26-a35);
  a16=(a16*a68);
  a26=(a26+a16);
  res[0][2]=a26;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_terms(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f25(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_terms_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_base_terms_release(int mem) { (void)mem;
}

CASADI_SYMBOL_EXPORT void slopesim_cg_base_terms_incref(void) {
}

CASADI_SYMBOL_EXPORT void slopesim_cg_base_terms_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_base_terms_n_in(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_int slopesim_cg_base_terms_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real slopesim_cg_base_terms_default_in(casadi_int i) { (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_base_terms_name_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "p";
    case 3: return "ps";
    case 4: return "swing";
    case 5: return "omega_b";
    case 6: return "alpha_b";
    case 7: return "a_b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* slopesim_cg_base_terms_name_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return "tau_base";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_base_terms_sparsity_in(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s13;
    case 4: return casadi_s5;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* slopesim_cg_base_terms_sparsity_out(casadi_int i) { (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_terms_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int slopesim_cg_base_terms_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) { (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


