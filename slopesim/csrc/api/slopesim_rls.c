/* slopesim_rls.c -- online identification of the gravity base parameters by recursive least
 * squares from static holds (slopesim.h: struct slopesim_gravity_rls and its three functions;
 * docs/EMBEDDING.md, "Online gravity identification (RLS)").
 *
 * Hand-written.  Everything is computed in slopesim_rls_real, the state's precision (slopesim.h:
 * slopesim_real unless built with -DSLOPESIM_RLS_REAL=double), on the stack, in fixed-size loops:
 * no allocation, no static or global state; the only library calls are slopesim_gravity_regressor
 * and the square root (sqrtf for a float state: a float build does no double arithmetic).  An
 * update either succeeds and writes the whole new state, or fails and writes nothing.
 */
#include "ss_core.h"

#define NB SLOPESIM_NBASE_G /* 6 parameters */
#define NM SLOPESIM_NQ      /* 3 torques per hold */

/* the square root in the state's precision, chosen by the preprocessor with ss_core.h's
 * precision test (pasted after expansion: SLOPESIM_RLS_REAL may be a chain of macros,
 * SLOPESIM_REAL -> casadi_real -> float) */
#if SS_CAT(SS_PRECISION_, SLOPESIM_RLS_REAL) == 1
#define rls_sqrt sqrtf
#elif SS_CAT(SS_PRECISION_, SLOPESIM_RLS_REAL) == 2
#define rls_sqrt sqrt
#else
#error "slopesim: SLOPESIM_RLS_REAL must be float or double"
#endif

typedef slopesim_rls_real rls_real;
#define RC(x) ((rls_real)(x)) /* a constant in the state's precision (-Wdouble-promotion) */

/* the torques of a hold, the noise scale: explicit conversions from the caller's precision */
static rls_real rls_in(slopesim_real x) { return (rls_real)x; }

static int rls_finite(const rls_real *x, int n) {
  int i, ok = 1;
  for (i = 0; i < n; ++i) ok &= isfinite(x[i]) != 0;
  return ok;
}

/* The state's own checks: finite numbers, lambda in (0, 1], trace_max > 0. */
static int rls_state_status(const struct slopesim_gravity_rls *r) {
  if (!rls_finite(r->beta, NB) || !rls_finite(r->P, NB * NB) || !isfinite(r->lambda) || !isfinite(r->trace_max))
    return SLOPESIM_E_NONFINITE;
  if (!(r->lambda > RC(0) && r->lambda <= RC(1)) || !(r->trace_max > RC(0)) || r->n_updates < 0) return SLOPESIM_E_ARG;
  return SLOPESIM_OK;
}

static void rls_invalidate(struct slopesim_gravity_rls *r) {
  int i;
  for (i = 0; i < NB; ++i) r->beta[i] = RC(NAN);
  for (i = 0; i < NB * NB; ++i) r->P[i] = RC(NAN);
  r->lambda = RC(NAN);
  r->trace_max = RC(NAN);
  r->n_updates = 0;
}

/* 1 if the symmetric n x n A (column-major, n <= NB) is positive definite: an LDL' factorisation
 * whose every pivot is positive and finite (no square roots). */
static int rls_positive_definite(const rls_real *A, int n) {
  rls_real L[NB * NB], d[NB];
  int i, j, k;
  for (j = 0; j < n; ++j) {
    rls_real s = A[j * n + j];
    for (k = 0; k < j; ++k) s -= L[k * n + j] * L[k * n + j] * d[k];
    if (!(s > RC(0)) || !isfinite(s)) return 0;
    d[j] = s;
    for (i = j + 1; i < n; ++i) {
      rls_real t = A[j * n + i];
      for (k = 0; k < j; ++k) t -= L[k * n + i] * L[k * n + j] * d[k];
      L[j * n + i] = t / s;
    }
  }
  return 1;
}

int slopesim_rls_real_size(void) { return (int)sizeof(slopesim_rls_real); }

int slopesim_gravity_rls_init(struct slopesim_gravity_rls *rls, const slopesim_real beta0[SLOPESIM_NBASE_G],
                              const slopesim_real P0_diag[SLOPESIM_NBASE_G], slopesim_real lambda) {
  int i, st = SLOPESIM_OK;
  rls_real tr = RC(0);
  if (!rls) return SLOPESIM_E_NULL;
  if (!P0_diag) st = SLOPESIM_E_NULL;
  else if ((beta0 && !ss_finite(beta0, NB)) || !ss_finite(P0_diag, NB) || !ss_finite(&lambda, 1))
    st = SLOPESIM_E_NONFINITE;
  else if (!(lambda > 0 && lambda <= 1)) st = SLOPESIM_E_ARG;
  else
    for (i = 0; i < NB; ++i)
      if (!(P0_diag[i] > 0)) st = SLOPESIM_E_ARG;
  if (!st) /* the sum of six finite variances can still overflow */
    for (i = 0; i < NB; ++i) tr += rls_in(P0_diag[i]);
  if (!st && !isfinite(tr)) st = SLOPESIM_E_ARG;
  if (st) {
    rls_invalidate(rls);
    return st;
  }
  for (i = 0; i < NB * NB; ++i) rls->P[i] = RC(0);
  for (i = 0; i < NB; ++i) {
    rls->beta[i] = beta0 ? rls_in(beta0[i]) : RC(0);
    rls->P[i * NB + i] = rls_in(P0_diag[i]);
  }
  rls->lambda = rls_in(lambda);
  rls->trace_max = tr;
  rls->n_updates = 0;
  return SLOPESIM_OK;
}

int slopesim_gravity_rls_update(struct slopesim_gravity_rls *rls, const slopesim_real q[SLOPESIM_NQ],
                                const slopesim_real g_s[3], const slopesim_real tau[SLOPESIM_NQ],
                                const slopesim_real noise_sd[SLOPESIM_NQ]) {
  slopesim_real Yg[NM * NB];
  rls_real H[NM][NB], e[NM], PHt[NB][NM], S[NM][NM], L[NM][NM], K[NB][NM], A[NB][NB], M[NB][NB];
  rls_real Pn[NB * NB], bn[NB], w[NM], tr = RC(0), lam, inv_lam;
  int i, j, a, b, st;
  if (!rls || !q || !g_s || !tau) return SLOPESIM_E_NULL;
  if (!ss_finite(q, NM) || !ss_finite(g_s, 3) || !ss_finite(tau, NM) || (noise_sd && !ss_finite(noise_sd, NM)))
    return SLOPESIM_E_NONFINITE;
  st = rls_state_status(rls);
  if (st) return st;
  for (i = 0; i < NM; ++i) {
    if (noise_sd && !(noise_sd[i] > 0)) return SLOPESIM_E_ARG;
    w[i] = noise_sd ? RC(1) / rls_in(noise_sd[i]) : RC(1);
    if (!isfinite(w[i])) return SLOPESIM_E_RESULT; /* a subnormal sd */
  }
  st = slopesim_gravity_regressor(q, g_s, Yg);
  if (st) return st;

  /* whitened measurement rows H = W Y_G and the a-priori residual e = W (tau - Y_G beta) */
  for (i = 0; i < NM; ++i) {
    rls_real r = rls_in(tau[i]);
    for (j = 0; j < NB; ++j) {
      const rls_real y = rls_in(Yg[j * NM + i]);
      H[i][j] = w[i] * y;
      r -= y * rls->beta[j];
    }
    e[i] = w[i] * r;
  }
  /* forgetting, capped: trace(P / lambda_eff) <= trace_max */
  for (a = 0; a < NB; ++a) tr += rls->P[a * NB + a];
  lam = rls->lambda;
  if (tr > lam * rls->trace_max) lam = tr / rls->trace_max;
  if (!(lam < RC(1))) lam = RC(1);
  inv_lam = RC(1) / lam;
  /* P- H' (P- = P / lambda_eff) and S = H P- H' + I */
  for (a = 0; a < NB; ++a)
    for (i = 0; i < NM; ++i) {
      rls_real s = RC(0);
      for (b = 0; b < NB; ++b) s += rls->P[b * NB + a] * H[i][b];
      PHt[a][i] = s * inv_lam;
    }
  for (i = 0; i < NM; ++i)
    for (j = 0; j <= i; ++j) {
      rls_real s = i == j ? RC(1) : RC(0);
      for (a = 0; a < NB; ++a) s += H[i][a] * PHt[a][j];
      S[i][j] = S[j][i] = s;
    }
  /* S = L L' (S >= I in exact arithmetic; a failure means overflow or a corrupt P) */
  for (j = 0; j < NM; ++j) {
    rls_real s = S[j][j];
    for (a = 0; a < j; ++a) s -= L[j][a] * L[j][a];
    if (!(s > RC(0)) || !isfinite(s)) return SLOPESIM_E_RESULT;
    L[j][j] = rls_sqrt(s);
    for (i = j + 1; i < NM; ++i) {
      rls_real t = S[i][j];
      for (a = 0; a < j; ++a) t -= L[i][a] * L[j][a];
      L[i][j] = t / L[j][j];
    }
  }
  /* K = P- H' S^-1: row a of K solves S k = (P- H')[a] */
  for (a = 0; a < NB; ++a) {
    rls_real y[NM];
    for (i = 0; i < NM; ++i) {
      rls_real t = PHt[a][i];
      for (j = 0; j < i; ++j) t -= L[i][j] * y[j];
      y[i] = t / L[i][i];
    }
    for (i = NM - 1; i >= 0; --i) {
      rls_real t = y[i];
      for (j = i + 1; j < NM; ++j) t -= L[j][i] * K[a][j];
      K[a][i] = t / L[i][i];
    }
  }
  /* beta + K e */
  for (a = 0; a < NB; ++a) {
    rls_real s = rls->beta[a];
    for (i = 0; i < NM; ++i) s += K[a][i] * e[i];
    bn[a] = s;
  }
  /* Joseph form: P = A P- A' + K K', A = I - K H; the upper triangle, mirrored */
  for (a = 0; a < NB; ++a)
    for (b = 0; b < NB; ++b) {
      rls_real s = a == b ? RC(1) : RC(0);
      for (i = 0; i < NM; ++i) s -= K[a][i] * H[i][b];
      A[a][b] = s;
    }
  for (a = 0; a < NB; ++a)
    for (b = 0; b < NB; ++b) {
      rls_real s = RC(0);
      for (j = 0; j < NB; ++j) s += A[a][j] * rls->P[b * NB + j];
      M[a][b] = s * inv_lam; /* (A P-)[a][b]; P symmetric */
    }
  for (a = 0; a < NB; ++a)
    for (b = a; b < NB; ++b) {
      rls_real s = RC(0);
      for (j = 0; j < NB; ++j) s += M[a][j] * A[b][j];
      for (i = 0; i < NM; ++i) s += K[a][i] * K[b][i];
      Pn[b * NB + a] = Pn[a * NB + b] = s;
    }
  if (!rls_finite(bn, NB) || !rls_finite(Pn, NB * NB) || !rls_positive_definite(Pn, NB)) return SLOPESIM_E_RESULT;
  memcpy(rls->beta, bn, sizeof bn);
  memcpy(rls->P, Pn, sizeof Pn);
  if (rls->n_updates < LONG_MAX) ++rls->n_updates;
  return SLOPESIM_OK;
}

int slopesim_gravity_rls_predict(const struct slopesim_gravity_rls *rls, const slopesim_real q[SLOPESIM_NQ],
                                 const slopesim_real g_s[3], slopesim_real G[SLOPESIM_NQ],
                                 slopesim_real G_sd[SLOPESIM_NQ]) {
  slopesim_real Yg[NM * NB];
  int i, a, b, st = SLOPESIM_OK;
  if (!rls || !q || !g_s || !G) st = SLOPESIM_E_NULL;
  else if (!ss_finite(q, NM) || !ss_finite(g_s, 3)) st = SLOPESIM_E_NONFINITE;
  else st = rls_state_status(rls);
  if (!st) st = slopesim_gravity_regressor(q, g_s, Yg);
  if (!st) {
    for (i = 0; i < NM; ++i) {
      rls_real g = RC(0), v = RC(0);
      for (a = 0; a < NB; ++a) {
        const rls_real ya = rls_in(Yg[a * NM + i]);
        rls_real s = RC(0);
        g += ya * rls->beta[a];
        for (b = 0; b < NB; ++b) s += rls->P[b * NB + a] * rls_in(Yg[b * NM + i]);
        v += ya * s;
      }
      G[i] = (slopesim_real)g;
      if (G_sd) G_sd[i] = (slopesim_real)rls_sqrt(v > RC(0) ? v : RC(0));
    }
    if (!ss_finite(G, NM) || (G_sd && !ss_finite(G_sd, NM))) st = SLOPESIM_E_RESULT;
  }
  if (st) {
    ss_nan(G, NM);
    ss_nan(G_sd, NM);
  }
  return st;
}
