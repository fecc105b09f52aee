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
#define casadi_f2 CASADI_PREFIX(f2)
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


