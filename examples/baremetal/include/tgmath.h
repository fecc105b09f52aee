/* tgmath.h -- a real-only <tgmath.h> for arm-none-eabi-gcc + newlib (examples/baremetal only).
 *
 * Why: generated/slopesim_arm.c includes <tgmath.h> so that a float build calls sinf/cosf.
 * GCC's own <tgmath.h> expands sin(x) to __builtin_tgmath(sinf, sin, sinl, csinf, csin, csinl, x)
 * and so needs the long double complex functions (csinl, ccosl, ...), which newlib's <complex.h>
 * declares only for Cygwin: with arm-none-eabi-gcc 12.2 / newlib 3.3 the library does not
 * compile ("'csinl' undeclared", "argument 6 of '__builtin_tgmath' is not a function pointer").
 * This header, found first on the include path (-Iexamples/baremetal/include), gives the same
 * type-generic choice for the real functions the library uses, with GCC's __builtin_tgmath
 * (GCC >= 8).  It is a workaround for the embedded build, not part of the library; issue 15
 * item 1 / 2 is to make the library itself build on newlib. */
#ifndef SLOPESIM_BAREMETAL_TGMATH_H
#define SLOPESIM_BAREMETAL_TGMATH_H
#include <math.h>
#define sin(x)      __builtin_tgmath(sinf, sin, sinl, (x))
#define cos(x)      __builtin_tgmath(cosf, cos, cosl, (x))
#define tan(x)      __builtin_tgmath(tanf, tan, tanl, (x))
#define atan2(y, x) __builtin_tgmath(atan2f, atan2, atan2l, (y), (x))
#define sqrt(x)     __builtin_tgmath(sqrtf, sqrt, sqrtl, (x))
#define fabs(x)     __builtin_tgmath(fabsf, fabs, fabsl, (x))
#define round(x)    __builtin_tgmath(roundf, round, roundl, (x))
#define fmax(x, y)  __builtin_tgmath(fmaxf, fmax, fmaxl, (x), (y))
#define fmin(x, y)  __builtin_tgmath(fminf, fmin, fminl, (x), (y))
#endif
