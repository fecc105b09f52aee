/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) slopesim_arm__ ## ID
#endif

/* sin/cos of the build's precision: sinf/cosf in a float build (C99 <tgmath.h>) */
#if defined(_MSC_VER)
#include <math.h>
#else
#include <tgmath.h>
#endif

/* One precision knob for the whole library: SLOPESIM_REAL (slopesim.h) sets
 * casadi_real here too, so the two files cannot disagree. */
#if defined(SLOPESIM_REAL) && !defined(casadi_real)
#define casadi_real SLOPESIM_REAL
#endif
#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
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
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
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
static const casadi_int casadi_s1[3] = {14, 1, 1};
static const casadi_int casadi_s2[3] = {3, 3, 1};
static const casadi_int casadi_s3[3] = {2, 1, 1};
static const casadi_int casadi_s4[3] = {2, 3, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};

/* slopesim_cg_gravity_torque:(q[3],p[14],g_s[3])->(G[3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=arg[1][6];
  a1=arg[1][1];
  a2=arg[1][2];
  a3=(a1+a2);
  a0=(a0*a3);
  a3=arg[1][3];
  a4=arg[1][0];
  a3=(a3*a4);
  a0=(a0+a3);
  a3=arg[0][0];
  a4=sin(a3);
  a5=arg[2][0];
  a4=(a4*a5);
  a6=cos(a3);
  a7=arg[2][2];
  a6=(a6*a7);
  a4=(a4-a6);
  a0=(a0*a4);
  a4=arg[1][7];
  a4=(a4*a2);
  a6=arg[1][4];
  a6=(a6*a1);
  a4=(a4+a6);
  a6=arg[0][1];
  a3=(a3+a6);
  a6=sin(a3);
  a6=(a6*a5);
  a1=cos(a3);
  a1=(a1*a7);
  a6=(a6-a1);
  a4=(a4*a6);
  a6=arg[1][5];
  a6=(a6*a2);
  a2=arg[0][2];
  a3=(a3+a2);
  a2=sin(a3);
  a2=(a2*a5);
  a3=cos(a3);
  a3=(a3*a7);
  a2=(a2-a3);
  a6=(a6*a2);
  a4=(a4+a6);
  a0=(a0+a4);
  res[0][0]=a0;
  res[0][1]=a4;
  res[0][2]=a6;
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

/* slopesim_cg_inertia_matrix:(q[3],p[14])->(D[3x3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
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
  a05=(a04*a05);
  a05=(a05*a04);
  a00=(a00+a05);
  a05=arg[0][0];
  a04=cos(a05);
  a06=arg[0][1];
  a06=(a05+a06);
  a07=cos(a06);
  a08=(a04*a07);
  a05=sin(a05);
  a09=sin(a06);
  a10=(a05*a09);
  a08=(a08+a10);
  a08=(a08*a01);
  a10=arg[1][7];
  a11=(a10*a03);
  a12=arg[1][4];
  a02=(a12*a02);
  a13=(a11+a02);
  a08=(a08*a13);
  a13=arg[0][2];
  a06=(a06+a13);
  a13=cos(a06);
  a04=(a04*a13);
  a06=sin(a06);
  a05=(a05*a06);
  a04=(a04+a05);
  a04=(a04*a01);
  a01=arg[1][5];
  a03=(a01*a03);
  a04=(a04*a03);
  a05=(a08+a04);
  a00=(a00+a05);
  a05=arg[1][10];
  a11=(a10*a11);
  a05=(a05+a11);
  a02=(a02*a12);
  a05=(a05+a02);
  a07=(a07*a13);
  a09=(a09*a06);
  a07=(a07+a09);
  a07=(a07*a10);
  a07=(a07*a03);
  a05=(a05+a07);
  a08=(a08+a05);
  a10=arg[1][11];
  a03=(a03*a01);
  a10=(a10+a03);
  a07=(a07+a10);
  a04=(a04+a07);
  a08=(a08+a04);
  a00=(a00+a08);
  res[0][0]=a00;
  res[0][1]=a08;
  res[0][2]=a04;
  res[0][3]=a08;
  a05=(a05+a07);
  res[0][4]=a05;
  res[0][5]=a07;
  res[0][6]=a04;
  res[0][7]=a07;
  res[0][8]=a10;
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

/* slopesim_cg_coriolis_vector:(q[3],qd[3],p[14])->(h[3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[2][6];
  a01=arg[0][0];
  a02=arg[0][1];
  a02=(a01+a02);
  a03=sin(a02);
  a04=cos(a01);
  a05=(a03*a04);
  a06=cos(a02);
  a01=sin(a01);
  a07=(a06*a01);
  a05=(a05-a07);
  a05=(a00*a05);
  a07=arg[2][7];
  a08=arg[2][2];
  a09=(a07*a08);
  a10=arg[2][4];
  a11=arg[2][1];
  a10=(a10*a11);
  a09=(a09+a10);
  a05=(a05*a09);
  a09=arg[1][0];
  a10=casadi_sq(a09);
  a11=(a05*a10);
  a12=arg[2][5];
  a12=(a12*a08);
  a08=arg[1][1];
  a09=(a09+a08);
  a08=arg[1][2];
  a08=(a09+a08);
  a08=casadi_sq(a08);
  a08=(a12*a08);
  a13=arg[0][2];
  a02=(a02+a13);
  a13=sin(a02);
  a06=(a13*a06);
  a02=cos(a02);
  a03=(a02*a03);
  a06=(a06-a03);
  a07=(a07*a06);
  a06=(a08*a07);
  a11=(a11-a06);
  a09=casadi_sq(a09);
  a07=(a09*a07);
  a07=(a07*a12);
  a13=(a13*a04);
  a02=(a02*a01);
  a13=(a13-a02);
  a00=(a00*a13);
  a10=(a00*a10);
  a10=(a10*a12);
  a07=(a07+a10);
  a11=(a11+a07);
  a09=(a09*a05);
  a08=(a08*a00);
  a09=(a09+a08);
  a09=(a11-a09);
  res[0][0]=a09;
  res[0][1]=a11;
  res[0][2]=a07;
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

/* slopesim_cg_coriolis_matrix:(q[3],qd[3],p[14])->(C[3x3]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[2][7];
  a01=arg[2][5];
  a02=(a00*a01);
  a03=arg[2][2];
  a02=(a02*a03);
  a04=arg[1][2];
  a05=(a02*a04);
  a06=arg[0][0];
  a07=arg[0][1];
  a07=(a06+a07);
  a08=arg[0][2];
  a08=(a07+a08);
  a09=sin(a08);
  a10=cos(a07);
  a11=(a09*a10);
  a08=cos(a08);
  a07=sin(a07);
  a12=(a08*a07);
  a11=(a11-a12);
  a12=(a05*a11);
  a13=arg[2][6];
  a03=(a13*a03);
  a00=(a03*a00);
  a14=arg[2][4];
  a13=(a13*a14);
  a14=arg[2][1];
  a13=(a13*a14);
  a00=(a00+a13);
  a13=arg[1][1];
  a14=(a00*a13);
  a15=cos(a06);
  a07=(a07*a15);
  a06=sin(a06);
  a10=(a10*a06);
  a07=(a07-a10);
  a10=(a14*a07);
  a10=(a12+a10);
  a03=(a03*a01);
  a01=(a03*a13);
  a04=(a03*a04);
  a01=(a01+a04);
  a09=(a09*a15);
  a08=(a08*a06);
  a09=(a09-a08);
  a08=(a01*a09);
  a10=(a10+a08);
  a10=(-a10);
  res[0][0]=a10;
  a10=arg[1][0];
  a08=(a03*a09);
  a06=(a00*a07);
  a06=(a08+a06);
  a06=(a10*a06);
  a06=(a06-a12);
  res[0][1]=a06;
  a06=(a02*a10);
  a02=(a02*a13);
  a06=(a06+a02);
  a02=(a06*a11);
  a08=(a08*a10);
  a08=(a02+a08);
  res[0][2]=a08;
  a03=(a03*a10);
  a01=(a01+a03);
  a09=(a09*a01);
  a01=(a09+a12);
  a00=(a00*a10);
  a14=(a14+a00);
  a07=(a07*a14);
  a01=(a01+a07);
  a01=(-a01);
  res[0][3]=a01;
  a12=(-a12);
  res[0][4]=a12;
  res[0][5]=a02;
  a05=(a05+a06);
  a11=(a11*a05);
  a09=(a09+a11);
  a09=(-a09);
  res[0][6]=a09;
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

/* slopesim_cg_all_terms:(q[3],qd[3],p[14],g_s[3])->(D[3x3],h[3],G[3]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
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
  a06=(a05*a06);
  a05=(a06*a05);
  a00=(a00+a05);
  a05=arg[2][7];
  a07=(a05*a03);
  a08=arg[2][4];
  a02=(a08*a02);
  a09=(a07+a02);
  a10=(a01*a09);
  a11=arg[0][0];
  a12=cos(a11);
  a13=arg[0][1];
  a13=(a11+a13);
  a14=cos(a13);
  a15=(a12*a14);
  a11=sin(a11);
  a16=sin(a13);
  a17=(a11*a16);
  a15=(a15+a17);
  a15=(a10*a15);
  a17=arg[2][5];
  a03=(a17*a03);
  a01=(a01*a03);
  a18=arg[0][2];
  a13=(a13+a18);
  a18=cos(a13);
  a19=(a12*a18);
  a13=sin(a13);
  a20=(a11*a13);
  a19=(a19+a20);
  a19=(a01*a19);
  a20=(a15+a19);
  a00=(a00+a20);
  a20=arg[2][10];
  a07=(a05*a07);
  a20=(a20+a07);
  a02=(a02*a08);
  a20=(a20+a02);
  a05=(a05*a03);
  a02=(a14*a18);
  a08=(a16*a13);
  a02=(a02+a08);
  a02=(a05*a02);
  a20=(a20+a02);
  a15=(a15+a20);
  a08=arg[2][11];
  a17=(a03*a17);
  a08=(a08+a17);
  a02=(a02+a08);
  a19=(a19+a02);
  a15=(a15+a19);
  a00=(a00+a15);
  res[0][0]=a00;
  res[0][1]=a15;
  res[0][2]=a19;
  res[0][3]=a15;
  a20=(a20+a02);
  res[0][4]=a20;
  res[0][5]=a02;
  res[0][6]=a19;
  res[0][7]=a02;
  res[0][8]=a08;
  a08=arg[1][0];
  a02=casadi_sq(a08);
  a19=(a16*a12);
  a20=(a14*a11);
  a19=(a19-a20);
  a10=(a10*a19);
  a19=(a02*a10);
  a20=(a13*a14);
  a15=(a18*a16);
  a20=(a20-a15);
  a05=(a05*a20);
  a20=arg[1][1];
  a08=(a08+a20);
  a20=arg[1][2];
  a20=(a08+a20);
  a20=casadi_sq(a20);
  a15=(a05*a20);
  a19=(a19-a15);
  a15=(a13*a12);
  a00=(a18*a11);
  a15=(a15-a00);
  a01=(a01*a15);
  a02=(a02*a01);
  a08=casadi_sq(a08);
  a05=(a05*a08);
  a02=(a02+a05);
  a19=(a19+a02);
  a08=(a08*a10);
  a20=(a20*a01);
  a08=(a08+a20);
  a08=(a19-a08);
  res[1][0]=a08;
  res[1][1]=a19;
  res[1][2]=a02;
  a04=(a04+a06);
  a06=arg[3][0];
  a11=(a11*a06);
  a02=arg[3][2];
  a12=(a12*a02);
  a11=(a11-a12);
  a04=(a04*a11);
  a16=(a16*a06);
  a14=(a14*a02);
  a16=(a16-a14);
  a09=(a09*a16);
  a13=(a13*a06);
  a18=(a18*a02);
  a13=(a13-a18);
  a03=(a03*a13);
  a09=(a09+a03);
  a04=(a04+a09);
  res[2][0]=a04;
  res[2][1]=a09;
  res[2][2]=a03;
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

/* slopesim_cg_forward_dynamics:(q[3],qd[3],tau[3],p[14],g_s[3])->(qdd[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27;
  a00=arg[2][0];
  a01=arg[1][0];
  a02=casadi_sq(a01);
  a03=arg[3][6];
  a04=arg[3][7];
  a05=arg[3][2];
  a06=(a04*a05);
  a07=arg[3][4];
  a08=arg[3][1];
  a09=(a07*a08);
  a10=(a06+a09);
  a11=(a03*a10);
  a12=arg[0][0];
  a13=arg[0][1];
  a13=(a12+a13);
  a14=sin(a13);
  a15=cos(a12);
  a16=(a14*a15);
  a17=cos(a13);
  a12=sin(a12);
  a18=(a17*a12);
  a16=(a16-a18);
  a16=(a11*a16);
  a18=(a02*a16);
  a19=arg[3][5];
  a20=(a19*a05);
  a21=(a04*a20);
  a22=arg[0][2];
  a13=(a13+a22);
  a22=sin(a13);
  a23=(a22*a17);
  a13=cos(a13);
  a24=(a13*a14);
  a23=(a23-a24);
  a23=(a21*a23);
  a24=arg[1][1];
  a01=(a01+a24);
  a24=arg[1][2];
  a24=(a01+a24);
  a24=casadi_sq(a24);
  a25=(a23*a24);
  a18=(a18-a25);
  a25=(a03*a20);
  a26=(a22*a15);
  a27=(a13*a12);
  a26=(a26-a27);
  a26=(a25*a26);
  a02=(a02*a26);
  a01=casadi_sq(a01);
  a23=(a23*a01);
  a02=(a02+a23);
  a18=(a18+a02);
  a01=(a01*a16);
  a24=(a24*a26);
  a01=(a01+a24);
  a01=(a18-a01);
  a00=(a00-a01);
  a08=(a08+a05);
  a08=(a03*a08);
  a05=arg[3][3];
  a01=arg[3][0];
  a01=(a05*a01);
  a24=(a08+a01);
  a26=arg[4][0];
  a16=(a12*a26);
  a23=arg[4][2];
  a27=(a15*a23);
  a16=(a16-a27);
  a24=(a24*a16);
  a16=(a14*a26);
  a27=(a17*a23);
  a16=(a16-a27);
  a10=(a10*a16);
  a26=(a22*a26);
  a23=(a13*a23);
  a26=(a26-a23);
  a26=(a20*a26);
  a10=(a10+a26);
  a24=(a24+a10);
  a00=(a00-a24);
  a24=arg[3][9];
  a03=(a03*a08);
  a24=(a24+a03);
  a01=(a01*a05);
  a24=(a24+a01);
  a01=(a15*a17);
  a05=(a12*a14);
  a01=(a01+a05);
  a11=(a11*a01);
  a15=(a15*a13);
  a12=(a12*a22);
  a15=(a15+a12);
  a25=(a25*a15);
  a15=(a11+a25);
  a24=(a24+a15);
  a15=arg[3][10];
  a04=(a04*a06);
  a15=(a15+a04);
  a09=(a09*a07);
  a15=(a15+a09);
  a17=(a17*a13);
  a14=(a14*a22);
  a17=(a17+a14);
  a21=(a21*a17);
  a15=(a15+a21);
  a11=(a11+a15);
  a17=arg[3][11];
  a20=(a20*a19);
  a17=(a17+a20);
  a21=(a21+a17);
  a25=(a25+a21);
  a11=(a11+a25);
  a24=(a24+a11);
  a20=(a00/a24);
  a11=(a11/a24);
  a19=arg[2][1];
  a19=(a19-a18);
  a19=(a19-a10);
  a10=(a11*a00);
  a19=(a19-a10);
  a15=(a15+a21);
  a10=casadi_sq(a11);
  a10=(a10*a24);
  a15=(a15-a10);
  a10=(a19/a15);
  a25=(a25/a24);
  a18=(a25*a11);
  a18=(a18*a24);
  a21=(a21-a18);
  a21=(a21/a15);
  a18=arg[2][2];
  a18=(a18-a02);
  a18=(a18-a26);
  a00=(a25*a00);
  a19=(a21*a19);
  a00=(a00+a19);
  a18=(a18-a00);
  a00=casadi_sq(a25);
  a00=(a00*a24);
  a24=casadi_sq(a21);
  a24=(a24*a15);
  a00=(a00+a24);
  a17=(a17-a00);
  a18=(a18/a17);
  a21=(a21*a18);
  a10=(a10-a21);
  a11=(a11*a10);
  a25=(a25*a18);
  a11=(a11+a25);
  a20=(a20-a11);
  res[0][0]=a20;
  res[0][1]=a10;
  res[0][2]=a18;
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

/* slopesim_cg_com_kinematics:(q[3],p[14])->(p_c[3x3],J_c1[3x3],J_c2[3x3],J_c3[3x3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=arg[0][0];
  a01=cos(a00);
  a02=arg[1][3];
  a03=(a01*a02);
  a04=arg[1][12];
  a05=(a03+a04);
  res[0][0]=a05;
  a05=((casadi_real)0.);
  res[0][1]=a05;
  a06=sin(a00);
  a02=(a06*a02);
  a07=arg[1][13];
  a08=(a02+a07);
  res[0][2]=a08;
  a08=arg[1][6];
  a01=(a01*a08);
  a09=arg[0][1];
  a00=(a00+a09);
  a09=cos(a00);
  a10=arg[1][4];
  a11=(a09*a10);
  a12=(a01+a11);
  a13=(a12+a04);
  res[0][3]=a13;
  res[0][4]=a05;
  a08=(a08*a06);
  a06=sin(a00);
  a10=(a06*a10);
  a13=(a08+a10);
  a14=(a13+a07);
  res[0][5]=a14;
  a14=arg[0][2];
  a00=(a00+a14);
  a14=cos(a00);
  a15=arg[1][5];
  a14=(a14*a15);
  a16=arg[1][7];
  a09=(a09*a16);
  a09=(a14+a09);
  a01=(a01+a09);
  a04=(a01+a04);
  res[0][6]=a04;
  res[0][7]=a05;
  a00=sin(a00);
  a00=(a00*a15);
  a16=(a16*a06);
  a16=(a00+a16);
  a08=(a16+a08);
  a07=(a08+a07);
  res[0][8]=a07;
  a02=(-a02);
  res[1][0]=a02;
  res[1][1]=a05;
  res[1][2]=a03;
  res[1][3]=a05;
  res[1][4]=a05;
  res[1][5]=a05;
  res[1][6]=a05;
  res[1][7]=a05;
  res[1][8]=a05;
  a13=(-a13);
  res[2][0]=a13;
  res[2][1]=a05;
  res[2][2]=a12;
  a10=(-a10);
  res[2][3]=a10;
  res[2][4]=a05;
  res[2][5]=a11;
  res[2][6]=a05;
  res[2][7]=a05;
  res[2][8]=a05;
  a08=(-a08);
  res[3][0]=a08;
  res[3][1]=a05;
  res[3][2]=a01;
  a16=(-a16);
  res[3][3]=a16;
  res[3][4]=a05;
  res[3][5]=a09;
  a00=(-a00);
  res[3][6]=a00;
  res[3][7]=a05;
  res[3][8]=a14;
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

/* slopesim_cg_tool_kinematics:(q[3],p[14])->(x_tool[2],J_tool[2x3],phi_tool) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[0][0];
  a1=arg[0][1];
  a1=(a0+a1);
  a2=arg[0][2];
  a2=(a1+a2);
  a3=cos(a2);
  a4=arg[1][8];
  a3=(a3*a4);
  a5=cos(a1);
  a6=arg[1][7];
  a5=(a5*a6);
  a5=(a3+a5);
  a7=cos(a0);
  a8=arg[1][6];
  a7=(a7*a8);
  a7=(a5+a7);
  a9=arg[1][12];
  a9=(a7+a9);
  res[0][0]=a9;
  a9=sin(a2);
  a4=(a4*a9);
  a1=sin(a1);
  a6=(a6*a1);
  a6=(a4+a6);
  a0=sin(a0);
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

/* slopesim_cg_kinetic_energy:(q[3],qd[3],p[14])->(T) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=((casadi_real)5.0000000000000000e-01);
  a01=arg[2][5];
  a02=casadi_sq(a01);
  a03=arg[2][2];
  a04=(a02*a03);
  a05=(a00*a04);
  a06=arg[2][11];
  a07=(a00*a06);
  a05=(a05+a07);
  a07=arg[2][1];
  a08=arg[2][4];
  a09=casadi_sq(a08);
  a09=(a07*a09);
  a10=(a00*a09);
  a10=(a05+a10);
  a11=arg[2][10];
  a12=(a00*a11);
  a10=(a10+a12);
  a12=arg[2][7];
  a13=casadi_sq(a12);
  a14=(a00*a13);
  a14=(a14*a03);
  a10=(a10+a14);
  a14=arg[1][1];
  a15=casadi_sq(a14);
  a16=(a10*a15);
  a17=arg[1][2];
  a04=(a04*a17);
  a18=(a06*a17);
  a04=(a04+a18);
  a18=(a04*a14);
  a16=(a16+a18);
  a18=casadi_sq(a17);
  a05=(a05*a18);
  a16=(a16+a05);
  a05=arg[1][0];
  a18=casadi_sq(a05);
  a19=arg[2][9];
  a19=(a00*a19);
  a10=(a10+a19);
  a19=arg[2][6];
  a20=casadi_sq(a19);
  a20=(a00*a20);
  a21=(a20*a07);
  a10=(a10+a21);
  a20=(a20*a03);
  a10=(a10+a20);
  a20=arg[2][0];
  a00=(a00*a20);
  a20=arg[2][3];
  a20=casadi_sq(a20);
  a00=(a00*a20);
  a10=(a10+a00);
  a10=(a18*a10);
  a16=(a16+a10);
  a10=arg[0][0];
  a00=cos(a10);
  a20=arg[0][1];
  a20=(a10+a20);
  a21=cos(a20);
  a22=(a00*a21);
  a10=sin(a10);
  a23=sin(a20);
  a24=(a10*a23);
  a22=(a22+a24);
  a24=(a19*a03);
  a25=(a24*a12);
  a19=(a19*a08);
  a19=(a19*a07);
  a07=(a25+a19);
  a07=(a18*a07);
  a25=(a25*a14);
  a19=(a19*a14);
  a25=(a25+a19);
  a25=(a05*a25);
  a07=(a07+a25);
  a22=(a22*a07);
  a16=(a16+a22);
  a22=arg[0][2];
  a20=(a20+a22);
  a22=cos(a20);
  a00=(a00*a22);
  a20=sin(a20);
  a10=(a10*a20);
  a00=(a00+a10);
  a24=(a24*a01);
  a10=(a18*a24);
  a07=(a24*a14);
  a24=(a24*a17);
  a07=(a07+a24);
  a07=(a05*a07);
  a10=(a10+a07);
  a00=(a00*a10);
  a16=(a16+a00);
  a21=(a21*a22);
  a23=(a23*a20);
  a21=(a21+a23);
  a23=(a03*a14);
  a12=(a12*a01);
  a01=(a23*a12);
  a20=(a01*a17);
  a12=(a12*a03);
  a18=(a12*a18);
  a20=(a20+a18);
  a15=(a12*a15);
  a20=(a20+a15);
  a01=(((casadi_real)2.)*a01);
  a12=(a12*a17);
  a01=(a01+a12);
  a01=(a05*a01);
  a20=(a20+a01);
  a21=(a21*a20);
  a16=(a16+a21);
  a02=(a02*a23);
  a04=(a04+a02);
  a09=(a09*a14);
  a04=(a04+a09);
  a13=(a13*a23);
  a04=(a04+a13);
  a11=(a11*a14);
  a04=(a04+a11);
  a06=(a06*a14);
  a04=(a04+a06);
  a05=(a05*a04);
  a16=(a16+a05);
  res[0][0]=a16;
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

/* slopesim_cg_potential_energy:(q[3],p[14],g_s[3])->(V) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) { (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12;
  a00=arg[2][0];
  a01=arg[1][7];
  a02=arg[1][2];
  a01=(a01*a02);
  a03=arg[1][4];
  a04=arg[1][1];
  a03=(a03*a04);
  a01=(a01+a03);
  a03=arg[0][0];
  a05=arg[0][1];
  a05=(a03+a05);
  a06=cos(a05);
  a06=(a01*a06);
  a07=arg[1][6];
  a08=(a07*a04);
  a07=(a07*a02);
  a08=(a08+a07);
  a07=arg[1][3];
  a09=arg[1][0];
  a07=(a07*a09);
  a08=(a08+a07);
  a07=cos(a03);
  a07=(a08*a07);
  a06=(a06+a07);
  a07=arg[1][5];
  a07=(a07*a02);
  a10=arg[0][2];
  a10=(a05+a10);
  a11=cos(a10);
  a11=(a07*a11);
  a06=(a06+a11);
  a11=arg[1][12];
  a12=(a11*a09);
  a06=(a06+a12);
  a12=(a11*a04);
  a06=(a06+a12);
  a11=(a11*a02);
  a06=(a06+a11);
  a00=(a00*a06);
  a06=arg[2][2];
  a05=sin(a05);
  a01=(a01*a05);
  a03=sin(a03);
  a08=(a08*a03);
  a01=(a01+a08);
  a10=sin(a10);
  a07=(a07*a10);
  a01=(a01+a07);
  a07=arg[1][13];
  a09=(a07*a09);
  a01=(a01+a09);
  a04=(a07*a04);
  a01=(a01+a04);
  a07=(a07*a02);
  a01=(a01+a07);
  a06=(a06*a01);
  a00=(a00+a06);
  a00=(-a00);
  res[0][0]=a00;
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
  a1=cos(a0);
  a2=arg[0][2];
  a3=arg[2][0];
  a2=(a2*a3);
  a4=(a1*a2);
  a0=sin(a0);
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
  a1=cos(a0);
  a2=arg[3][0];
  a3=arg[0][0];
  a4=sin(a3);
  a4=(a2*a4);
  a5=(a1*a4);
  a0=sin(a0);
  a3=cos(a3);
  a2=(a2*a3);
  a3=arg[1][0];
  a6=sin(a3);
  a6=(a2*a6);
  a7=(a0*a6);
  a5=(a5+a7);
  a5=(-a5);
  res[0][0]=a5;
  a4=(a4*a0);
  a1=(a1*a6);
  a4=(a4-a1);
  res[0][1]=a4;
  a3=cos(a3);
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


