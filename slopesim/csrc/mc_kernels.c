/* mc_kernels.c -- see mc_kernels.h. */
#include <math.h>
#include <stddef.h>

#include "mc_kernels.h"

typedef char mc_kernels_needs_double[(sizeof(slopesim_real) == sizeof(double)) ? 1 : -1];

#define NQ SLOPESIM_NQ

/* One row's sensing points: R_B^W [x - ox, 0, z - oz] for both pivots, R = R_y(-a) R_x(b).
 * R is the NumPy matmul of the two elementary rotations of slopesim.attitude._rot and the
 * product with v = (dx, 0, dz) is einsum("nij,nj->ni"): every sum in the same order. */
static void world_points(double c, double s, double cb, double sb, double x, double z,
                         double bx, double bz, double swing[3], double pivot[3]) {
  const double Ry[3][3] = {{c, 0.0, s}, {0.0, 1.0, 0.0}, {-s, 0.0, c}};
  const double Rx[3][3] = {{1.0, 0.0, 0.0}, {0.0, cb, -sb}, {0.0, sb, cb}};
  double R[3][3], dx, dz;
  int i, j, k;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      double acc = 0.0;
      for (k = 0; k < 3; ++k) acc += Ry[i][k] * Rx[k][j];
      R[i][j] = acc;
    }
  dx = x - 0.0;
  dz = z - 0.0;
  for (i = 0; i < 3; ++i) swing[i] = R[i][0] * dx + R[i][1] * 0.0 + R[i][2] * dz;
  dx = x - bx;
  dz = z - bz;
  for (i = 0; i < 3; ++i) pivot[i] = R[i][0] * dx + R[i][1] * 0.0 + R[i][2] * dz;
}

/* np.linalg.norm(v, axis=1) of a 3-vector: sqrt of add.reduce(v * v), summed left to right. */
static double norm3(double a, double b, double c) { return sqrt(a * a + b * b + c * c); }
static double norm2(double a, double b) { return sqrt(a * a + b * b); }

int slopesim_mc_evaluate(long n, const double q[SLOPESIM_NQ], const double p_model[SLOPESIM_NP],
                         const double *p, long p_stride, const double *g_s,
                         const double *cos_a, const double *sin_a,
                         const double *cos_b, const double *sin_b,
                         double G_model[3], double world_model[3],
                         double *G_true, double *world_true, double *X) {
  double x_tool[2], J_tool[6], phi, wm_pivot[3], w_swing[3], w_pivot[3], G_mech[3], G_att[3];
  double norm_t, d0, d1, d2;
  long i, r;
  int st, first = SLOPESIM_OK, zero_norm = 0;
  if (n < 1 || p_stride < 0) return SLOPESIM_E_ARG;
  if (!q || !p_model || !p || !g_s || !cos_a || !sin_a || !cos_b || !sin_b || !G_model ||
      !world_model || !G_true || !world_true || !X)
    return SLOPESIM_E_NULL;

  /* row 0: the model */
  st = slopesim_gravity_torque(q, p_model, g_s, G_model);
  if (st && !first) first = st;
  st = slopesim_tool_kinematics(q, p_model, x_tool, J_tool, &phi);
  if (st && !first) first = st;
  world_points(cos_a[0], sin_a[0], cos_b[0], sin_b[0], x_tool[0], x_tool[1],
               p_model[SLOPESIM_P_BX], p_model[SLOPESIM_P_BZ], world_model, wm_pivot);

  for (i = 0; i < n; ++i) {
    const double *pi = p + i * p_stride, *gi = g_s + 3 * (i + 1);
    double *Gt = G_true + 3 * i, *wt = world_true + 3 * i, *xi = X + SLOPESIM_MC_NMETRICS * i;
    r = i + 1;
    st = slopesim_gravity_torque(q, pi, gi, Gt);            /* true arm, true attitude */
    if (st && !first) first = st;
    st = slopesim_gravity_torque(q, pi, g_s, G_mech);       /* true arm, model attitude */
    if (st && !first) first = st;
    st = slopesim_gravity_torque(q, p_model, gi, G_att);    /* model arm, true attitude */
    if (st && !first) first = st;
    st = slopesim_tool_kinematics(q, pi, x_tool, J_tool, &phi);
    if (st && !first) first = st;
    world_points(cos_a[r], sin_a[r], cos_b[r], sin_b[r], x_tool[0], x_tool[1],
                 pi[SLOPESIM_P_BX], pi[SLOPESIM_P_BZ], w_swing, w_pivot);
    wt[0] = w_swing[0];
    wt[1] = w_swing[1];
    wt[2] = w_swing[2];

    /* 100 * ||G_t - G_model|| / ||G_t|| */
    norm_t = norm3(Gt[0], Gt[1], Gt[2]);
    if (norm_t == 0.0) zero_norm = 1;
    xi[0] = 100.0 * norm3(Gt[0] - G_model[0], Gt[1] - G_model[1], Gt[2] - G_model[2]) / norm_t;
    norm_t = norm3(G_mech[0], G_mech[1], G_mech[2]);
    if (norm_t == 0.0) zero_norm = 1;
    xi[1] = 100.0 * norm3(G_mech[0] - G_model[0], G_mech[1] - G_model[1],
                          G_mech[2] - G_model[2]) / norm_t;
    norm_t = norm3(G_att[0], G_att[1], G_att[2]);
    if (norm_t == 0.0) zero_norm = 1;
    xi[2] = 100.0 * norm3(G_att[0] - G_model[0], G_att[1] - G_model[1],
                          G_att[2] - G_model[2]) / norm_t;

    /* tip: 100 * ||world_true - world_model||, 3-D and in-plane (world x, z) */
    d0 = w_swing[0] - world_model[0];
    d1 = w_swing[1] - world_model[1];
    d2 = w_swing[2] - world_model[2];
    xi[3] = 100.0 * norm3(d0, d1, d2);
    xi[4] = 100.0 * norm2(d0, d2);
    d0 = w_pivot[0] - wm_pivot[0];
    d1 = w_pivot[1] - wm_pivot[1];
    d2 = w_pivot[2] - wm_pivot[2];
    xi[5] = 100.0 * norm3(d0, d1, d2);
    xi[6] = 100.0 * norm2(d0, d2);
  }
  if (first) return first;
  return zero_norm ? SLOPESIM_SIM_E_ZERO_NORM : SLOPESIM_OK;
}

/* ------------------------------------------------------------------ order statistics */
/* Each row is a resample of n positions drawn uniformly from [0, n), so its k-th smallest
 * value lies within a few sqrt(n) of k.  The fast path counts, in one pass, the values
 * below a window around the requested ranks and histograms the values inside it; if
 * both ranks fall in the window (all but astronomically rarely) that is the answer.
 * Otherwise (or for ranks far apart) the general path: a coarse histogram (bins of 64)
 * locates the bin holding each rank, a second pass histograms those bins.  Both are
 * exact for any input; the window only decides which one does the work. */
#define OS_SHIFT 6
#define OS_FINE (1L << OS_SHIFT)

static long os_halfwidth(long n) { return 4 * (long)sqrt((double)n) + 64; }

long slopesim_order_stats_work(long n) {
  if (n < 1) return 0;
  return ((n + OS_FINE - 1) >> OS_SHIFT) + 2 * OS_FINE + 2 * os_halfwidth(n) + 2;
}

/* Index c of the first bin with count[0] + ... + count[c] > k, and k minus the counts
 * before it (the rank inside that bin).  Returns -1 if the total is <= k. */
static long find_rank(const int32_t *count, long nbins, long k, long *rank_in_bin) {
  long c, cum = 0;
  for (c = 0; c < nbins; ++c) {
    if (cum + count[c] > k) {
      *rank_in_bin = k - cum;
      return c;
    }
    cum += count[c];
  }
  return -1;
}

int slopesim_order_stats_i32(long b, long n, const int32_t *pos, long k0, long k1,
                             int32_t *out0, int32_t *out1, int32_t *work, long work_len) {
  long nbins, r, i, c0, c1, rank0 = 0, rank1 = 0, unused, lo, hi, width, below, kmin, kmax;
  int32_t *coarse, *fine0, *fine1, *win;
  if (b < 0 || n < 1 || n > 2147483647L || k0 < 0 || k0 >= n || k1 < 0 || k1 >= n)
    return SLOPESIM_E_ARG;
  if (b == 0) return SLOPESIM_OK;
  if (!pos || !out0 || !out1 || !work) return SLOPESIM_E_NULL;
  if (work_len < slopesim_order_stats_work(n)) return SLOPESIM_E_ARG;
  nbins = (n + OS_FINE - 1) >> OS_SHIFT;
  coarse = work;
  fine0 = work + nbins;
  fine1 = fine0 + OS_FINE;
  win = fine1 + OS_FINE;
  kmin = k0 < k1 ? k0 : k1;
  kmax = k0 < k1 ? k1 : k0;
  lo = kmin - os_halfwidth(n);
  if (lo < 0) lo = 0;
  hi = kmax + 1 + os_halfwidth(n);
  if (hi > n) hi = n;
  width = hi - lo;                                     /* <= 2 halfwidth + 2 when kmax - kmin <= 1 */
  for (r = 0; r < b; ++r) {
    const int32_t *row = pos + r * n;
    if (kmax - kmin <= 1) {                            /* fast path: one pass, a window */
      const uint32_t un = (uint32_t)n, ulo = (uint32_t)lo, uw = (uint32_t)width;
      below = 0;
      for (i = 0; i < width; ++i) win[i] = 0;
      for (i = 0; i < n; ++i) {
        const uint32_t v = (uint32_t)row[i], d = v - ulo;
        if (v >= un) return SLOPESIM_E_ARG;
        below += v < ulo;
        if (d < uw) win[d]++;
      }
      if (k0 >= below && k1 >= below) {
        c0 = find_rank(win, width, k0 - below, &rank0);
        c1 = find_rank(win, width, k1 - below, &rank1);
        if (c0 >= 0 && c1 >= 0) {
          out0[r] = (int32_t)(lo + c0);
          out1[r] = (int32_t)(lo + c1);
          continue;
        }
      }
    }
    /* general path */
    for (i = 0; i < nbins; ++i) coarse[i] = 0;
    for (i = 0; i < n; ++i) {
      if (row[i] < 0 || row[i] >= n) return SLOPESIM_E_ARG;
      coarse[row[i] >> OS_SHIFT]++;
    }
    c0 = find_rank(coarse, nbins, k0, &rank0);   /* >= 0: the counts sum to n > k */
    c1 = find_rank(coarse, nbins, k1, &rank1);
    for (i = 0; i < OS_FINE; ++i) fine0[i] = fine1[i] = 0;
    for (i = 0; i < n; ++i) {
      const long c = row[i] >> OS_SHIFT;
      if (c == c0) fine0[row[i] & (OS_FINE - 1)]++;
      if (c == c1) fine1[row[i] & (OS_FINE - 1)]++;
    }
    out0[r] = (int32_t)((c0 << OS_SHIFT) + find_rank(fine0, OS_FINE, rank0, &unused));
    out1[r] = (int32_t)((c1 << OS_SHIFT) + find_rank(fine1, OS_FINE, rank1, &unused));
  }
  return SLOPESIM_OK;
}
