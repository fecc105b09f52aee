/* mc_kernels.c -- see mc_kernels.h. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "mc_kernels.h"

typedef char mc_kernels_needs_double[(sizeof(slopesim_real) == sizeof(double)) ? 1 : -1];

#define NQ SLOPESIM_NQ

/* Samples per block: the batch calls' outputs and the block's attitude rows stay on the
 * stack and in cache (about 26 kB). */
#define MC_BLOCK 256

/* One row's sensing points: R_B^W [x - ox, 0, z - oz] for both pivots, R = R_y(-a) R_x(b),
 * c = cos(-a), s = sin(-a), cb = cos(b), sb = sin(b).  R is NumPy's matmul of the two
 * elementary rotations of slopesim.attitude._rot: R[i][j] = ((0 + Ry[i][0] Rx[0][j]) +
 * Ry[i][1] Rx[1][j]) + Ry[i][2] Rx[2][j] with Ry = [[c, 0, s], [0, 1, 0], [-s, 0, c]] and
 * Rx = [[1, 0, 0], [0, cb, -sb], [0, sb, cb]].  Written out below without the products by an
 * exact 0 or 1, which change no bit: x * 1 = x; a product with 0 is a zero, and adding a zero
 * to a partial sum leaves it unless the sum is a zero itself, where the IEEE sign rules give
 * +0 (the sum starts at +0; -0 results only from -0 + -0); so R[i][j] is "0.0 + t" for its one
 * remaining product t (0.0 + t = t but turns -0 into +0), and c, cb (cosines of finite
 * angles) are never zero.  The product with v = (dx, 0, dz) is einsum("nij,nj->ni"), its
 * terms summed in the same order. */
static void world_points(double c, double s, double cb, double sb, double x, double z,
                         double bx, double bz, double swing[3], double pivot[3]) {
  const double R[3][3] = {{c, 0.0 + s * sb, 0.0 + s * cb},
                          {0.0, cb, 0.0 + -sb},
                          {0.0 + -s, 0.0 + c * sb, 0.0 + c * cb}};
  double dx, dz;
  int i;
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

/* Histogram key of a float64 (slopesim_f64_histogram): its top 16 bits, made monotonic in x:
 * the bit pattern with the sign bit set for x >= +0.0, all bits flipped for x <= -0.0 (so -0.0
 * falls just below +0.0, an order consistent with the values'). */
#define F64_KEY_SHIFT 48

static long f64_bin(double x) {
  uint64_t u;
  memcpy(&u, &x, sizeof u);
  u ^= (uint64_t)(-(int64_t)(u >> 63)) | ((uint64_t)1 << 63);
  return (long)(u >> F64_KEY_SHIFT);
}

/* The entries of p the tool point reads (with q): the lengths and the boom-pivot offset. */
static int same_geometry(const double *a, const double *b) {
  return a[SLOPESIM_P_L1] == b[SLOPESIM_P_L1] && a[SLOPESIM_P_L2] == b[SLOPESIM_P_L2] &&
         a[SLOPESIM_P_L3] == b[SLOPESIM_P_L3] && a[SLOPESIM_P_BX] == b[SLOPESIM_P_BX] &&
         a[SLOPESIM_P_BZ] == b[SLOPESIM_P_BZ];
}

/* Row 0: what every sample is compared with. */
struct mc_model {
  const double *q, *p;
  double g_s[3], G[3], x_tool[2], world[3], pivot[3];
  int tool_status;
};

static void set_first(int *first, int st) {
  if (st && !*first) *first = st;
}

static int model_row(struct mc_model *mdl, const double *q, const double *p_model, const double g_s[3],
                     double c, double s, double cb, double sb) {
  double J_tool[6], phi;
  int first = SLOPESIM_OK;
  mdl->q = q;
  mdl->p = p_model;
  memcpy(mdl->g_s, g_s, sizeof mdl->g_s);
  set_first(&first, slopesim_gravity_torque(q, p_model, g_s, mdl->G));
  mdl->tool_status = slopesim_tool_kinematics(q, p_model, mdl->x_tool, J_tool, &phi);
  set_first(&first, mdl->tool_status);
  world_points(c, s, cb, sb, mdl->x_tool[0], mdl->x_tool[1], p_model[SLOPESIM_P_BX],
               p_model[SLOPESIM_P_BZ], mdl->world, mdl->pivot);
  return first;
}

/* Samples i0 .. i0 + b - 1 (b <= MC_BLOCK) of n: the three gravity torques in one batch
 * call each, then per sample the tool point, the sensing points and the seven metrics.
 * g_s, c, s, cb, sb hold the block's own attitude rows (entry k: sample i0 + k). */
static int eval_block(const struct mc_model *mdl, long n, long i0, long b, const double *p,
                      long p_stride, const double *g_s, const double *c, const double *s,
                      const double *cb, const double *sb, double *G_true, double *world_true,
                      double *X, uint32_t *hist, int *zero_norm) {
  double G_mech[3 * MC_BLOCK], G_att[3 * MC_BLOCK];
  const double *pb = p + i0 * p_stride, *G_model = mdl->G;
  double *Gt_b = G_true + 3 * i0;
  int first = SLOPESIM_OK, st_mech;
  long k;
  /* true arm at the true attitude, true arm at the model attitude, model arm at the true one */
  set_first(&first, slopesim_gravity_torque_batch(b, mdl->q, 0, pb, p_stride, g_s, 3, Gt_b));
  st_mech = slopesim_gravity_torque_batch(b, mdl->q, 0, pb, p_stride, mdl->g_s, 0, G_mech);
  set_first(&first, st_mech);
  set_first(&first, slopesim_gravity_torque_batch(b, mdl->q, 0, mdl->p, 0, g_s, 3, G_att));
  for (k = 0; k < b; ++k) {
    const double *pi = pb + k * p_stride, *Gt = Gt_b + 3 * k, *Gm = G_mech + 3 * k,
                 *Ga = G_att + 3 * k;
    const double *x_tool = mdl->x_tool;
    double own_x[2], J_tool[6], phi, w_swing[3], w_pivot[3], norm_t, d0, d1, d2;
    double *wt = world_true + 3 * (i0 + k), *xi = X + i0 + k;
    /* The tool point is a function of q and the geometry only (tests/test_montecarlo.py
     * checks it bit for bit): a valid row with the model's geometry has the model's.  The
     * block's rows are valid if the mechanical-only batch (their p, the model's g^S) passed. */
    if (mdl->tool_status || !same_geometry(pi, mdl->p) ||
        (st_mech && slopesim_check_params(pi))) {
      set_first(&first, slopesim_tool_kinematics(mdl->q, pi, own_x, J_tool, &phi));
      x_tool = own_x;
    }
    world_points(c[k], s[k], cb[k], sb[k], x_tool[0], x_tool[1], pi[SLOPESIM_P_BX],
                 pi[SLOPESIM_P_BZ], w_swing, w_pivot);
    wt[0] = w_swing[0];
    wt[1] = w_swing[1];
    wt[2] = w_swing[2];

    /* 100 * ||G_t - G_model|| / ||G_t|| */
    norm_t = norm3(Gt[0], Gt[1], Gt[2]);
    if (norm_t == 0.0) *zero_norm = 1;
    xi[0] = 100.0 * norm3(Gt[0] - G_model[0], Gt[1] - G_model[1], Gt[2] - G_model[2]) / norm_t;
    norm_t = norm3(Gm[0], Gm[1], Gm[2]);
    if (norm_t == 0.0) *zero_norm = 1;
    xi[n] = 100.0 * norm3(Gm[0] - G_model[0], Gm[1] - G_model[1], Gm[2] - G_model[2]) / norm_t;
    norm_t = norm3(Ga[0], Ga[1], Ga[2]);
    if (norm_t == 0.0) *zero_norm = 1;
    xi[2 * n] = 100.0 * norm3(Ga[0] - G_model[0], Ga[1] - G_model[1], Ga[2] - G_model[2]) / norm_t;

    /* tip: 100 * ||world_true - world_model||, 3-D and in-plane (world x, z) */
    d0 = w_swing[0] - mdl->world[0];
    d1 = w_swing[1] - mdl->world[1];
    d2 = w_swing[2] - mdl->world[2];
    xi[3 * n] = 100.0 * norm3(d0, d1, d2);
    xi[4 * n] = 100.0 * norm2(d0, d2);
    d0 = w_pivot[0] - mdl->pivot[0];
    d1 = w_pivot[1] - mdl->pivot[1];
    d2 = w_pivot[2] - mdl->pivot[2];
    xi[5 * n] = 100.0 * norm3(d0, d1, d2);
    xi[6 * n] = 100.0 * norm2(d0, d2);
    if (hist) {
      int j;
      for (j = 0; j < SLOPESIM_MC_NMETRICS; ++j) hist[j * SLOPESIM_F64_BINS + f64_bin(xi[j * n])]++;
    }
  }
  return first;
}

static int finish(int first, int zero_norm) {
  if (first) return first;
  return zero_norm ? SLOPESIM_SIM_E_ZERO_NORM : SLOPESIM_OK;
}

/* g^S, cos(-pitch), sin(-pitch), cos(roll), sin(roll) of one attitude, each operation as
 * the reference computes it: g^S as slopesim.attitude._g_swing_components with swing 0,
 * the rotation's as slopesim.attitude._rot.  cos(-pitch) and sin(-pitch) are taken as
 * cos(pitch) and -sin(pitch), which the C library gives exactly (cos even, sin odd). */
static void attitude_row(double pitch, double roll, double g, double g_s[3], double *c,
                         double *s, double *cb, double *sb) {
  const double sp = sin(0.0), cp = cos(0.0); /* swing 0 */
  const double ca = cos(pitch), sa = sin(pitch), sr = sin(roll), cr = cos(roll);
  const double b0 = -g * sa, b1 = -g * ca * sr, b2 = -g * ca * cr;
  g_s[0] = cp * b0 + sp * b1;
  g_s[1] = -sp * b0 + cp * b1;
  g_s[2] = b2;
  *c = ca;
  *s = -sa;
  *cb = cr;
  *sb = sr;
}

int slopesim_mc_evaluate(long n, const double q[SLOPESIM_NQ], const double p_model[SLOPESIM_NP],
                         const double *p, long p_stride, double alpha0, double roll0,
                         const double *d_pitch, const double *d_roll, double g, double G_model[3],
                         double world_model[3], double *G_true, double *world_true, double *X,
                         int32_t *hist) {
  double g_s[3 * MC_BLOCK], c[MC_BLOCK], s[MC_BLOCK], cb[MC_BLOCK], sb[MC_BLOCK];
  struct mc_model mdl;
  long i0, k;
  int first, zero_norm = 0;
  if (n < 1 || p_stride < 0) return SLOPESIM_E_ARG;
  if (!q || !p_model || !p || !d_pitch || !d_roll || !G_model || !world_model || !G_true ||
      !world_true || !X)
    return SLOPESIM_E_NULL;
  if (hist) memset(hist, 0, SLOPESIM_MC_NMETRICS * SLOPESIM_F64_BINS * sizeof *hist);
  attitude_row(alpha0, roll0, g, g_s, c, s, cb, sb);
  first = model_row(&mdl, q, p_model, g_s, c[0], s[0], cb[0], sb[0]);
  memcpy(G_model, mdl.G, sizeof mdl.G);
  memcpy(world_model, mdl.world, sizeof mdl.world);
  for (i0 = 0; i0 < n; i0 += MC_BLOCK) {
    const long b = n - i0 < MC_BLOCK ? n - i0 : MC_BLOCK;
    for (k = 0; k < b; ++k)  /* alpha0 + d_pitch, roll0 + d_roll, as the reference adds them */
      attitude_row(alpha0 + d_pitch[i0 + k], roll0 + d_roll[i0 + k], g, g_s + 3 * k, c + k,
                   s + k, cb + k, sb + k);
    set_first(&first, eval_block(&mdl, n, i0, b, p, p_stride, g_s, c, s, cb, sb, G_true,
                                 world_true, X, (uint32_t *)hist, &zero_norm));
  }
  return finish(first, zero_norm);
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

/* ------------------------------------------------------------------ order statistics of float64 */
/* Selection by counting, as for the integers above: a histogram of the values' keys
 * (f64_bin: slopesim_f64_histogram, or slopesim_mc_evaluate while it computes the metrics),
 * the bin holding each requested rank from the cumulative counts, one pass gathering only
 * that bin's values (or the two bins') and a quickselect among them.  The k-th smallest value is unique as a number, so the result is
 * numpy.partition's (where -0.0 and +0.0 are both in x, a zero may come back with either
 * sign, as numpy's may). */
static int cmp_f64(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void swap_f64(double *a, double *b) {
  const double t = *a;
  *a = *b;
  *b = t;
}

/* Rearrange a[0..n) so that a[k] is its k-th smallest value (no NaN): Hoare partitions
 * around a median of three; after 2 log2(n) + 8 rounds (never reached on samples of a
 * distribution, only on adversarial orders) the remaining range is sorted instead. */
static double select_f64(double *a, long n, long k) {
  long lo = 0, hi = n - 1, rounds = 8, m;
  for (m = n; m > 1; m >>= 1) rounds += 2;
  while (hi > lo) {
    const long mid = lo + (hi - lo) / 2;
    long i = lo, j = hi;
    double pivot;
    if (--rounds < 0) {
      qsort(a + lo, (size_t)(hi - lo + 1), sizeof *a, cmp_f64);
      break;
    }
    if (a[mid] < a[lo]) swap_f64(&a[mid], &a[lo]);
    if (a[hi] < a[lo]) swap_f64(&a[hi], &a[lo]);
    if (a[hi] < a[mid]) swap_f64(&a[hi], &a[mid]);
    pivot = a[mid];
    for (;;) { /* a[lo] <= pivot <= a[hi] stop both scans inside [lo, hi] */
      while (a[i] < pivot) ++i;
      while (pivot < a[j]) --j;
      if (i >= j) break;
      swap_f64(&a[i], &a[j]);
      ++i;
      --j;
    }
    if (k <= j) hi = j; /* a[lo..j] <= pivot <= a[j+1..hi] */
    else lo = j + 1;
  }
  return a[k];
}

/* Bin b of the first cumulative count > k, with k's rank inside it. */
static long f64_find_rank(const int32_t *count, long k, long *rank_in_bin) {
  long c, cum = 0;
  for (c = 0; c < SLOPESIM_F64_BINS; ++c) {
    if (cum + (uint32_t)count[c] > k) break;
    cum += (uint32_t)count[c];
  }
  *rank_in_bin = k - cum;
  return c;
}

int slopesim_f64_histogram(long n, const double *x, int32_t *hist) {
  uint32_t *count = (uint32_t *)hist;
  long i;
  int nan = 0;
  if (n < 0 || n > 2147483647L) return SLOPESIM_E_ARG;
  if (!x || !hist) return SLOPESIM_E_NULL;
  memset(count, 0, SLOPESIM_F64_BINS * sizeof *count);
  for (i = 0; i < n; ++i) {
    nan |= x[i] != x[i];
    count[f64_bin(x[i])]++;
  }
  return nan ? SLOPESIM_E_NONFINITE : SLOPESIM_OK; /* a NaN has no rank */
}

int slopesim_order_stats_f64(long n, const double *x, long k0, long k1, const int32_t *hist,
                             double *work, double out[2]) {
  long i, b0, b1, r0, r1, c0 = 0, c1 = 0, total = 0;
  if (n < 1 || n > 2147483647L || k0 < 0 || k0 >= n || k1 < 0 || k1 >= n) return SLOPESIM_E_ARG;
  if (!x || !work || !hist || !out) return SLOPESIM_E_NULL;
  for (i = 0; i < SLOPESIM_F64_BINS; ++i) total += (uint32_t)hist[i];
  if (total != n) return SLOPESIM_E_ARG;  /* not a histogram of n values */
  b0 = f64_find_rank(hist, k0, &r0);
  b1 = f64_find_rank(hist, k1, &r1);
  for (i = 0; i < n; ++i) /* the values of bin b0 into work[0..c0) */
    if (f64_bin(x[i]) == b0) work[c0++] = x[i];
  if (c0 != (uint32_t)hist[b0]) return SLOPESIM_E_ARG;  /* not the histogram of x */
  out[0] = select_f64(work, c0, r0);
  if (b1 == b0) {
    if (r1 == r0) out[1] = out[0];
    else if (r1 > r0) out[1] = select_f64(work + r0 + 1, c0 - r0 - 1, r1 - r0 - 1);
    else out[1] = select_f64(work, r0, r1);
    return SLOPESIM_OK;
  }
  for (i = 0; i < n; ++i)
    if (f64_bin(x[i]) == b1) work[c1++] = x[i];
  if (c1 != (uint32_t)hist[b1]) return SLOPESIM_E_ARG;
  out[1] = select_f64(work, c1, r1);
  return SLOPESIM_OK;
}
