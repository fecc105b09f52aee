/* slopesim._native -- the one compiled extension module of slopesim.
 *
 * Built when the package is built (setup.py) from this file, the generated C
 * (slopesim/csrc/api/, generated/) and the simulation kernels
 * (ctc_sim.c, mc_kernels.c, mc_sampling.c; the last with NumPy's libnpyrandom).  Python binds it in one module only,
 * slopesim/native.py; everything here is an implementation detail of that.
 *
 *   Arm                   one-state calls with preallocated outputs (slopesim.fast.FastArm)
 *   batch(name, n, ...)   the strided *_batch functions of the public C API (ArmModel "c")
 *   mc_draw(...)          the Monte Carlo prior samples (slopesim.montecarlo)
 *   mc_evaluate(...)      the Monte Carlo per-sample kernel (slopesim.montecarlo)
 *   order_stats_i32(...)  bootstrap order statistics (slopesim.montecarlo)
 *   f64_histogram(...), order_stats_f64(...)  two order statistics of a float64 array
 *   ctc_simulate(...)     closed-loop computed-torque simulation with RK45 (slopesim.tracking)
 *
 * Every array argument is any C-contiguous buffer of the right item type
 * (float64, or int32 where named) and is checked for length here, so a
 * wrong size is a ValueError, never an out-of-bounds access.  Long-running
 * calls release the GIL. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <limits.h>
#include <string.h>

#include "slopesim.h"
#include "ctc_sim.h"
#include "mc_kernels.h"
#include "mc_sampling.h"

#if defined(__clang__)
#define COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define COMPILER "gcc " __VERSION__
#elif defined(_MSC_VER)
#define STR2(x) #x
#define STR(x) STR2(x)
#define COMPILER "msvc " STR(_MSC_FULL_VER)
#else
#define COMPILER "unknown"
#endif

typedef char native_needs_double[(sizeof(slopesim_real) == sizeof(double)) ? 1 : -1];

/* ------------------------------------------------------------------ buffers */

/* Get a C-contiguous buffer of `need` or more items of type 'd' (float64) or
 * 'i' (int32) from o; on failure set a ValueError naming `name` and return -1. */
static int get_buf(PyObject *o, Py_buffer *b, int writable, char kind, Py_ssize_t need,
                   const char *fn, const char *name) {
  Py_ssize_t itemsize = kind == 'd' ? 8 : 4;
  int ok;
  if (PyObject_GetBuffer(o, b, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0))) {
    PyErr_Clear();
    PyErr_Format(PyExc_ValueError, "%s: %s must be a %sC-contiguous %s array, got %R", fn, name,
                 writable ? "writeable " : "", kind == 'd' ? "float64" : "int32", o);
    return -1;
  }
  ok = b->itemsize == itemsize && b->format && strlen(b->format) <= 2;
  if (ok) {
    char c = b->format[strlen(b->format) - 1];
    ok = kind == 'd' ? c == 'd' : (c == 'i' || (c == 'l' && sizeof(long) == 4));
    if (strlen(b->format) == 2) ok = ok && strchr("<=@", b->format[0]) != NULL;
  }
  if (!ok) {
    PyErr_Format(PyExc_ValueError, "%s: %s must be a %s array, got item format '%s'", fn, name,
                 kind == 'd' ? "float64" : "int32", b->format ? b->format : "B");
    PyBuffer_Release(b);
    return -1;
  }
  if (b->len / itemsize < need) {
    PyErr_Format(PyExc_ValueError, "%s: %s has %zd values, needs at least %zd", fn, name,
                 b->len / itemsize, need);
    PyBuffer_Release(b);
    return -1;
  }
  return 0;
}

static void release_all(Py_buffer *b, int n) {
  int k;
  for (k = 0; k < n; ++k) PyBuffer_Release(&b[k]);
}

/* A Python int as a C long in [lo, LONG_MAX]; -1 with a ValueError otherwise. */
static int as_long(PyObject *o, long lo, long *out, const char *fn, const char *name) {
  long v = PyLong_AsLong(o);
  if (v == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    PyErr_Format(PyExc_ValueError, "%s: %s must be an integer in [%ld, %ld], got %R", fn, name,
                 lo, LONG_MAX, o);
    return -1;
  }
  if (v < lo) {
    PyErr_Format(PyExc_ValueError, "%s: %s must be an integer in [%ld, %ld], got %ld", fn, name,
                 lo, LONG_MAX, v);
    return -1;
  }
  *out = v;
  return 0;
}

/* Items a strided input of n samples spans: (n - 1) * stride + width, or -1 on overflow. */
static Py_ssize_t span(long n, long stride, long width) {
  if (n == 0) return 0;
  if (stride == 0) return width;
  if ((Py_ssize_t)(n - 1) > (PY_SSIZE_T_MAX - width) / stride) return -1;
  return (Py_ssize_t)(n - 1) * stride + width;
}

/* ------------------------------------------------------------------ batch */

typedef int (*batch_call)(long n, const double *const *x, const long *s, double *const *y);

#define CALL_2_1(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], y[0]);                                \
  }
#define CALL_2_3(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], y[0], y[1], y[2]);                    \
  }
#define CALL_2_4(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], y[0], y[1], y[2], y[3]);              \
  }
#define CALL_3_1(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], y[0]);                    \
  }
#define CALL_4_1(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], y[0]);        \
  }
#define CALL_4_3(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], y[0], y[1],  \
                                y[2]);                                                           \
  }
#define CALL_5_1(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], x[4], s[4],  \
                                y[0]);                                                           \
  }

#define CALL_1_2(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], y[0], y[1]);                                      \
  }
#define CALL_4_2(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], y[0], y[1]);  \
  }

#define CALL_2_2(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], y[0], y[1]);                          \
  }
#define CALL_3_2(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], y[0], y[1]);              \
  }
#define CALL_5_3(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], x[4], s[4],  \
                                y[0], y[1], y[2]);                                               \
  }
#define CALL_6_1(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], x[4], s[4],  \
                                x[5], s[5], y[0]);                                               \
  }
#define CALL_7_1(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], x[4], s[4],  \
                                x[5], s[5], x[6], s[6], y[0]);                                   \
  }
#define CALL_8_1(f)                                                                              \
  static int call_##f(long n, const double *const *x, const long *s, double *const *y) {        \
    return slopesim_##f##_batch(n, x[0], s[0], x[1], s[1], x[2], s[2], x[3], s[3], x[4], s[4],  \
                                x[5], s[5], x[6], s[6], x[7], s[7], y[0]);                       \
  }

CALL_4_3(all_terms)
CALL_8_1(base_terms)
CALL_5_3(swing_all_terms)
CALL_7_1(swing_base_terms)
CALL_3_2(swing_com_kinematics)
CALL_4_1(swing_coriolis_vector)
CALL_6_1(swing_forward_dynamics)
CALL_4_1(swing_gravity_torque)
CALL_3_1(swing_inertia_matrix)
CALL_2_2(swing_tool_kinematics)
CALL_5_1(base_regressor)
CALL_4_2(energy_regressor)
CALL_2_1(gravity_regressor)
CALL_1_2(inertial_parameters)
CALL_5_1(regressor)
CALL_2_4(com_kinematics)
CALL_3_1(coriolis_matrix)
CALL_3_1(coriolis_vector)
CALL_5_1(forward_dynamics)
CALL_4_1(gravity_swing_from_pitch_roll)
CALL_3_1(gravity_swing_from_rotation)
CALL_3_1(gravity_torque)
CALL_2_1(inertia_matrix)
CALL_3_1(kinetic_energy)
CALL_3_1(potential_energy)
CALL_2_3(tool_kinematics)

#define MAX_IN 8
#define MAX_OUT 4
/* One row per *_batch function of slopesim.h: inputs and outputs with their
 * widths (values per sample).  tests/test_native.py checks it against
 * generated/manifest.json. */
static const struct batch_entry {
  const char *name;
  batch_call call;
  int n_in, n_out;
  const char *in_name[MAX_IN];
  long in_width[MAX_IN];
  const char *out_name[MAX_OUT];
  long out_width[MAX_OUT];
} batch_table[] = {
    {"all_terms", call_all_terms, 4, 3, {"q", "qd", "p", "g_s"}, {3, 3, SLOPESIM_NP, 3},
     {"D", "h", "G"}, {9, 3, 3}},
    {"base_regressor", call_base_regressor, 5, 1, {"q", "qd", "qdd", "p", "g_s"},
     {3, 3, 3, SLOPESIM_NP, 3}, {"Y_b"}, {SLOPESIM_NQ * SLOPESIM_NBASE}},
    {"energy_regressor", call_energy_regressor, 4, 2, {"q", "qd", "p", "g_s"}, {3, 3, SLOPESIM_NP, 3},
     {"Y_T", "Y_V"}, {SLOPESIM_NPI, SLOPESIM_NPI}},
    {"gravity_regressor", call_gravity_regressor, 2, 1, {"q", "g_s"}, {3, 3}, {"Y_G"},
     {SLOPESIM_NQ * SLOPESIM_NBASE_G}},
    {"inertial_parameters", call_inertial_parameters, 1, 2, {"p"}, {SLOPESIM_NP}, {"pi", "beta"},
     {SLOPESIM_NPI, SLOPESIM_NBASE}},
    {"regressor", call_regressor, 5, 1, {"q", "qd", "qdd", "p", "g_s"}, {3, 3, 3, SLOPESIM_NP, 3},
     {"Y"}, {SLOPESIM_NQ * SLOPESIM_NPI}},
    {"com_kinematics", call_com_kinematics, 2, 4, {"q", "p"}, {3, SLOPESIM_NP},
     {"p_c", "J_c1", "J_c2", "J_c3"}, {9, 9, 9, 9}},
    {"coriolis_matrix", call_coriolis_matrix, 3, 1, {"q", "qd", "p"}, {3, 3, SLOPESIM_NP},
     {"C"}, {9}},
    {"coriolis_vector", call_coriolis_vector, 3, 1, {"q", "qd", "p"}, {3, 3, SLOPESIM_NP},
     {"h"}, {3}},
    {"forward_dynamics", call_forward_dynamics, 5, 1, {"q", "qd", "tau", "p", "g_s"},
     {3, 3, 3, SLOPESIM_NP, 3}, {"qdd"}, {3}},
    {"gravity_swing_from_pitch_roll", call_gravity_swing_from_pitch_roll, 4, 1,
     {"pitch", "roll", "swing", "g"}, {1, 1, 1, 1}, {"g_s"}, {3}},
    {"gravity_swing_from_rotation", call_gravity_swing_from_rotation, 3, 1,
     {"R_bw", "swing", "g"}, {9, 1, 1}, {"g_s"}, {3}},
    {"gravity_torque", call_gravity_torque, 3, 1, {"q", "p", "g_s"}, {3, SLOPESIM_NP, 3},
     {"G"}, {3}},
    {"inertia_matrix", call_inertia_matrix, 2, 1, {"q", "p"}, {3, SLOPESIM_NP}, {"D"}, {9}},
    {"kinetic_energy", call_kinetic_energy, 3, 1, {"q", "qd", "p"}, {3, 3, SLOPESIM_NP},
     {"T"}, {1}},
    {"potential_energy", call_potential_energy, 3, 1, {"q", "p", "g_s"}, {3, SLOPESIM_NP, 3},
     {"V"}, {1}},
    {"tool_kinematics", call_tool_kinematics, 2, 3, {"q", "p"}, {3, SLOPESIM_NP},
     {"x_tool", "J_tool", "phi_tool"}, {2, 6, 1}},
    /* the swing model and the moving-chassis terms */
    {"base_terms", call_base_terms, 8, 1, {"q", "qd", "p", "ps", "swing", "omega_b", "alpha_b", "a_b"},
     {3, 3, SLOPESIM_NP, SLOPESIM_NPS, 1, 3, 3, 3}, {"tau_base"}, {3}},
    {"swing_all_terms", call_swing_all_terms, 5, 3, {"q", "qd", "p", "ps", "g_b"},
     {4, 4, SLOPESIM_NP, SLOPESIM_NPS, 3}, {"D", "h", "G"}, {16, 4, 4}},
    {"swing_base_terms", call_swing_base_terms, 7, 1, {"q", "qd", "p", "ps", "omega_b", "alpha_b", "a_b"},
     {4, 4, SLOPESIM_NP, SLOPESIM_NPS, 3, 3, 3}, {"tau_base"}, {4}},
    {"swing_com_kinematics", call_swing_com_kinematics, 3, 2, {"q", "p", "ps"}, {4, SLOPESIM_NP, SLOPESIM_NPS},
     {"p_c", "J_c"}, {12, 48}},
    {"swing_coriolis_vector", call_swing_coriolis_vector, 4, 1, {"q", "qd", "p", "ps"},
     {4, 4, SLOPESIM_NP, SLOPESIM_NPS}, {"h"}, {4}},
    {"swing_forward_dynamics", call_swing_forward_dynamics, 6, 1, {"q", "qd", "tau", "p", "ps", "g_b"},
     {4, 4, 4, SLOPESIM_NP, SLOPESIM_NPS, 3}, {"qdd"}, {4}},
    {"swing_gravity_torque", call_swing_gravity_torque, 4, 1, {"q", "p", "ps", "g_b"},
     {4, SLOPESIM_NP, SLOPESIM_NPS, 3}, {"G"}, {4}},
    {"swing_inertia_matrix", call_swing_inertia_matrix, 3, 1, {"q", "p", "ps"}, {4, SLOPESIM_NP, SLOPESIM_NPS},
     {"D"}, {16}},
    {"swing_tool_kinematics", call_swing_tool_kinematics, 2, 2, {"q", "p"}, {4, SLOPESIM_NP},
     {"x_tool", "J_tool"}, {3, 12}},
};
#define N_BATCH ((int)(sizeof batch_table / sizeof batch_table[0]))

/* batch(name, n, inputs, strides, outputs) -> status of slopesim_<name>_batch. */
static PyObject *batch(PyObject *self, PyObject *args) {
  const char *name;
  PyObject *n_obj, *ins, *strides, *outs;
  const struct batch_entry *e = NULL;
  Py_buffer b[MAX_IN + MAX_OUT];
  const double *x[MAX_IN];
  double *y[MAX_OUT];
  long s[MAX_IN], n;
  int k, held = 0, st;
  char fn[64];
  (void)self;
  if (!PyArg_ParseTuple(args, "sOO!O!O!", &name, &n_obj, &PyTuple_Type, &ins, &PyTuple_Type,
                        &strides, &PyTuple_Type, &outs))
    return NULL;
  for (k = 0; k < N_BATCH; ++k)
    if (!strcmp(batch_table[k].name, name)) e = &batch_table[k];
  if (!e) {
    PyErr_Format(PyExc_ValueError, "batch: no function %R", PyTuple_GET_ITEM(args, 0));
    return NULL;
  }
  PyOS_snprintf(fn, sizeof fn, "slopesim_%s_batch", e->name);
  if (as_long(n_obj, 0, &n, fn, "n")) return NULL;
  if (PyTuple_GET_SIZE(ins) != e->n_in || PyTuple_GET_SIZE(strides) != e->n_in ||
      PyTuple_GET_SIZE(outs) != e->n_out) {
    PyErr_Format(PyExc_ValueError, "%s: expected %d inputs, %d strides and %d outputs", fn,
                 e->n_in, e->n_in, e->n_out);
    return NULL;
  }
  for (k = 0; k < e->n_in; ++k) {
    Py_ssize_t need;
    if (as_long(PyTuple_GET_ITEM(strides, k), 0, &s[k], fn, "stride")) goto fail;
    need = span(n, s[k], e->in_width[k]);
    if (need < 0) {
      PyErr_Format(PyExc_ValueError, "%s: %s: n * stride overflows", fn, e->in_name[k]);
      goto fail;
    }
    if (get_buf(PyTuple_GET_ITEM(ins, k), &b[held], 0, 'd', need, fn, e->in_name[k])) goto fail;
    x[k] = (const double *)b[held++].buf;
  }
  for (k = 0; k < e->n_out; ++k) {
    if (n > PY_SSIZE_T_MAX / e->out_width[k]) {
      PyErr_Format(PyExc_ValueError, "%s: n = %ld is too large", fn, n);
      goto fail;
    }
    if (get_buf(PyTuple_GET_ITEM(outs, k), &b[held], 1, 'd', (Py_ssize_t)n * e->out_width[k], fn,
                e->out_name[k]))
      goto fail;
    y[k] = (double *)b[held++].buf;
  }
  Py_BEGIN_ALLOW_THREADS
  st = e->call(n, x, s, y);
  Py_END_ALLOW_THREADS
  release_all(b, held);
  return PyLong_FromLong(st);
fail:
  release_all(b, held);
  return NULL;
}

/* batch_functions() -> {name: ((input names), (input widths), (output names), (output widths))} */
static PyObject *batch_functions(PyObject *self, PyObject *unused) {
  PyObject *d = PyDict_New();
  int k, j;
  (void)self;
  (void)unused;
  if (!d) return NULL;
  for (k = 0; k < N_BATCH; ++k) {
    const struct batch_entry *e = &batch_table[k];
    PyObject *in_n = PyTuple_New(e->n_in), *in_w = PyTuple_New(e->n_in);
    PyObject *out_n = PyTuple_New(e->n_out), *out_w = PyTuple_New(e->n_out), *row;
    if (!in_n || !in_w || !out_n || !out_w) goto fail_row;
    for (j = 0; j < e->n_in; ++j) {
      PyTuple_SET_ITEM(in_n, j, PyUnicode_FromString(e->in_name[j]));
      PyTuple_SET_ITEM(in_w, j, PyLong_FromLong(e->in_width[j]));
    }
    for (j = 0; j < e->n_out; ++j) {
      PyTuple_SET_ITEM(out_n, j, PyUnicode_FromString(e->out_name[j]));
      PyTuple_SET_ITEM(out_w, j, PyLong_FromLong(e->out_width[j]));
    }
    row = PyTuple_Pack(4, in_n, in_w, out_n, out_w);
    Py_DECREF(in_n);
    Py_DECREF(in_w);
    Py_DECREF(out_n);
    Py_DECREF(out_w);
    if (!row || PyDict_SetItemString(d, e->name, row)) {
      Py_XDECREF(row);
      Py_DECREF(d);
      return NULL;
    }
    Py_DECREF(row);
    continue;
  fail_row:
    Py_XDECREF(in_n);
    Py_XDECREF(in_w);
    Py_XDECREF(out_n);
    Py_XDECREF(out_w);
    Py_DECREF(d);
    return NULL;
  }
  return d;
}

/* ------------------------------------------------------------------ small calls */

static PyObject *status_string(PyObject *self, PyObject *arg) {
  long st = PyLong_AsLong(arg);
  (void)self;
  if (st == -1 && PyErr_Occurred()) return NULL;
  if (st < INT_MIN || st > INT_MAX) st = INT_MAX;
  return PyUnicode_FromString(slopesim_sim_status_string((int)st));
}

static PyObject *check_params(PyObject *self, PyObject *arg) {
  Py_buffer b;
  int st;
  (void)self;
  if (get_buf(arg, &b, 0, 'd', SLOPESIM_NP, "slopesim_check_params", "p")) return NULL;
  st = slopesim_check_params((const double *)b.buf);
  PyBuffer_Release(&b);
  return PyLong_FromLong(st);
}

static PyObject *real_size(PyObject *self, PyObject *unused) {
  (void)self;
  (void)unused;
  return PyLong_FromLong(slopesim_real_size());
}

/* ------------------------------------------------------------------ Monte Carlo */

/* The bit generator inside a numpy BitGenerator's capsule (BitGenerator.capsule). */
static bitgen_t *bit_generator(PyObject *capsule, const char *fn, const char *name) {
  bitgen_t *bg;
  if (!PyCapsule_IsValid(capsule, "BitGenerator")) {
    PyErr_Format(PyExc_ValueError, "%s: %s must be the capsule of a numpy.random BitGenerator "
                 "(its .capsule, named \"BitGenerator\"), got %R", fn, name, capsule);
    return NULL;
  }
  bg = (bitgen_t *)PyCapsule_GetPointer(capsule, "BitGenerator");
  if (!bg || !bg->state || !bg->next_uint64 || !bg->next_double) {
    PyErr_Clear();
    PyErr_Format(PyExc_ValueError, "%s: %s: the BitGenerator capsule holds no generator", fn, name);
    return NULL;
  }
  return bg;
}

/* mc_draw(mech, att, m, p_model, mass_rel, com_rel, payload_mean, payload_sd, pitch_sd,
 *         roll_sd, p, d_pitch, d_roll)
 *   -> (status, payload masses <= 0, max c1, max c2, max c3)
 * mech, att: BitGenerator capsules; the caller holds both generators' locks. */
static PyObject *mc_draw(PyObject *self, PyObject *args) {
  static const char fn[] = "slopesim_mc_draw";
  static const char *const names[4] = {"p_model", "p", "d_pitch", "d_roll"};
  PyObject *mech_o, *att_o, *m_obj, *o[4];
  struct slopesim_mc_priors pr;
  struct slopesim_mc_draw_check check;
  bitgen_t *mech, *att;
  Py_buffer b[4];
  Py_ssize_t need[4];
  long m;
  int k, held = 0, st;
  (void)self;
  if (!PyArg_ParseTuple(args, "OOOOddddddOOO", &mech_o, &att_o, &m_obj, &o[0], &pr.mass_rel,
                        &pr.com_rel, &pr.payload_mean, &pr.payload_sd, &pr.pitch_sd, &pr.roll_sd,
                        &o[1], &o[2], &o[3]))
    return NULL;
  if (!(mech = bit_generator(mech_o, fn, "mech")) || !(att = bit_generator(att_o, fn, "att")) ||
      as_long(m_obj, 0, &m, fn, "m"))
    return NULL;
  if (mech == att) {
    PyErr_Format(PyExc_ValueError, "%s: mech and att must be two different bit generators", fn);
    return NULL;
  }
  if (m > PY_SSIZE_T_MAX / SLOPESIM_NP) {
    PyErr_Format(PyExc_ValueError, "%s: m = %ld is too large", fn, m);
    return NULL;
  }
  need[0] = SLOPESIM_NP;
  need[1] = SLOPESIM_NP * (Py_ssize_t)m;
  need[2] = need[3] = m;
  for (k = 0; k < 4; ++k) {
    if (get_buf(o[k], &b[k], k >= 1, 'd', need[k], fn, names[k])) goto fail;
    held = k + 1;
  }
  Py_BEGIN_ALLOW_THREADS
  st = slopesim_mc_draw(mech, att, m, b[0].buf, &pr, b[1].buf, b[2].buf, b[3].buf, &check);
  Py_END_ALLOW_THREADS
  release_all(b, held);
  if (st) return Py_BuildValue("ilddd", st, 0L, 0.0, 0.0, 0.0);
  return Py_BuildValue("ilddd", st, check.payload_nonpositive, check.com_max[0], check.com_max[1],
                       check.com_max[2]);
fail:
  release_all(b, held);
  return NULL;
}

/* mc_evaluate(n, q, p_model, p, p_stride, alpha0, d_pitch, d_roll, g,
 *             G_model, world_model, G_true, world_true, X, hist[, roll0]) -> status
 * hist: None, or an int32 array of MC_NMETRICS * F64_BINS counts (n < 2^31).
 * roll0: the nominal roll [rad], 0.0 if omitted (last, so that the older calls stand). */
static PyObject *mc_evaluate(PyObject *self, PyObject *args) {
  static const char fn[] = "slopesim_mc_evaluate";
  static const char *const names[11] = {"q", "p_model", "p", "d_pitch", "d_roll", "G_model",
                                        "world_model", "G_true", "world_true", "X", "hist"};
  PyObject *n_obj, *stride_obj, *o[11];
  Py_buffer b[11];
  Py_ssize_t need[11];
  double alpha0, g, roll0 = 0.0;
  long n, p_stride;
  int k, held = 0, st;
  (void)self;
  if (!PyArg_ParseTuple(args, "OOOOOdOOdOOOOOO|d", &n_obj, &o[0], &o[1], &o[2], &stride_obj,
                        &alpha0, &o[3], &o[4], &g, &o[5], &o[6], &o[7], &o[8], &o[9], &o[10],
                        &roll0))
    return NULL;
  if (as_long(n_obj, 1, &n, fn, "n") || as_long(stride_obj, 0, &p_stride, fn, "p_stride"))
    return NULL;
  if (n > (PY_SSIZE_T_MAX - 1) / SLOPESIM_MC_NMETRICS) {
    PyErr_Format(PyExc_ValueError, "%s: n = %ld is too large", fn, n);
    return NULL;
  }
  need[0] = SLOPESIM_NQ;
  need[1] = SLOPESIM_NP;
  need[2] = span(n, p_stride, SLOPESIM_NP);
  need[3] = need[4] = n;
  need[5] = need[6] = 3;
  need[7] = need[8] = 3 * (Py_ssize_t)n;
  need[9] = SLOPESIM_MC_NMETRICS * (Py_ssize_t)n;
  need[10] = SLOPESIM_MC_NMETRICS * SLOPESIM_F64_BINS;
  if (o[10] != Py_None && n > 2147483647L) {
    PyErr_Format(PyExc_ValueError, "%s: hist: n = %ld exceeds the int32 counts", fn, n);
    return NULL;
  }
  if (need[2] < 0) {
    PyErr_Format(PyExc_ValueError, "%s: p: n * p_stride overflows", fn);
    return NULL;
  }
  for (k = 0; k < 11; ++k) {
    if (k == 10 && o[k] == Py_None) break;
    if (get_buf(o[k], &b[k], k >= 5, k == 10 ? 'i' : 'd', need[k], fn, names[k])) goto fail;
    held = k + 1;
  }
  Py_BEGIN_ALLOW_THREADS
  st = slopesim_mc_evaluate(n, b[0].buf, b[1].buf, b[2].buf, p_stride, alpha0, roll0, b[3].buf,
                            b[4].buf, g, b[5].buf, b[6].buf, b[7].buf, b[8].buf, b[9].buf,
                            held == 11 ? b[10].buf : NULL);
  Py_END_ALLOW_THREADS
  release_all(b, held);
  return PyLong_FromLong(st);
fail:
  release_all(b, held);
  return NULL;
}

static PyObject *order_stats_work(PyObject *self, PyObject *arg) {
  long n;
  (void)self;
  if (as_long(arg, 1, &n, "slopesim_order_stats_work", "n")) return NULL;
  return PyLong_FromLong(slopesim_order_stats_work(n));
}

/* order_stats_i32(b, n, pos, k0, k1, out0, out1, work) -> status */
static PyObject *order_stats_i32(PyObject *self, PyObject *args) {
  static const char fn[] = "slopesim_order_stats_i32";
  PyObject *ob, *on, *ok0, *ok1, *o[4];
  Py_buffer b[4];
  long nb, n, k0, k1;
  int held = 0, st;
  (void)self;
  if (!PyArg_ParseTuple(args, "OOOOOOOO", &ob, &on, &o[0], &ok0, &ok1, &o[1], &o[2], &o[3]))
    return NULL;
  if (as_long(ob, 0, &nb, fn, "b") || as_long(on, 1, &n, fn, "n") ||
      as_long(ok0, 0, &k0, fn, "k0") || as_long(ok1, 0, &k1, fn, "k1"))
    return NULL;
  if (nb > 0 && n > PY_SSIZE_T_MAX / nb) {
    PyErr_Format(PyExc_ValueError, "%s: b * n overflows", fn);
    return NULL;
  }
  if (get_buf(o[0], &b[0], 0, 'i', (Py_ssize_t)nb * n, fn, "pos")) return NULL;
  held = 1;
  if (get_buf(o[1], &b[1], 1, 'i', nb, fn, "out0")) goto fail;
  held = 2;
  if (get_buf(o[2], &b[2], 1, 'i', nb, fn, "out1")) goto fail;
  held = 3;
  if (get_buf(o[3], &b[3], 1, 'i', slopesim_order_stats_work(n), fn, "work")) goto fail;
  held = 4;
  Py_BEGIN_ALLOW_THREADS
  st = slopesim_order_stats_i32(nb, n, b[0].buf, k0, k1, b[1].buf, b[2].buf, b[3].buf,
                                (long)(b[3].len / 4));
  Py_END_ALLOW_THREADS
  release_all(b, held);
  return PyLong_FromLong(st);
fail:
  release_all(b, held);
  return NULL;
}

/* f64_histogram(n, x, hist) -> status */
static PyObject *f64_histogram(PyObject *self, PyObject *args) {
  static const char fn[] = "slopesim_f64_histogram";
  PyObject *on, *o[2];
  Py_buffer b[2];
  long n;
  int held = 0, st;
  (void)self;
  if (!PyArg_ParseTuple(args, "OOO", &on, &o[0], &o[1])) return NULL;
  if (as_long(on, 0, &n, fn, "n")) return NULL;
  if (get_buf(o[0], &b[0], 0, 'd', n, fn, "x")) return NULL;
  held = 1;
  if (get_buf(o[1], &b[1], 1, 'i', SLOPESIM_F64_BINS, fn, "hist")) goto fail;
  held = 2;
  Py_BEGIN_ALLOW_THREADS
  st = slopesim_f64_histogram(n, b[0].buf, b[1].buf);
  Py_END_ALLOW_THREADS
  release_all(b, held);
  return PyLong_FromLong(st);
fail:
  release_all(b, held);
  return NULL;
}

/* order_stats_f64(n, x, k0, k1, hist, work, out) -> status */
static PyObject *order_stats_f64(PyObject *self, PyObject *args) {
  static const char fn[] = "slopesim_order_stats_f64";
  PyObject *on, *ok0, *ok1, *o[4];
  Py_buffer b[4];
  long n, k0, k1;
  int held = 0, st;
  (void)self;
  if (!PyArg_ParseTuple(args, "OOOOOOO", &on, &o[0], &ok0, &ok1, &o[1], &o[2], &o[3])) return NULL;
  if (as_long(on, 1, &n, fn, "n") || as_long(ok0, 0, &k0, fn, "k0") || as_long(ok1, 0, &k1, fn, "k1"))
    return NULL;
  if (get_buf(o[0], &b[0], 0, 'd', n, fn, "x")) return NULL;
  held = 1;
  if (get_buf(o[1], &b[1], 0, 'i', SLOPESIM_F64_BINS, fn, "hist")) goto fail;
  held = 2;
  if (get_buf(o[2], &b[2], 1, 'd', n, fn, "work")) goto fail;
  held = 3;
  if (get_buf(o[3], &b[3], 1, 'd', 2, fn, "out")) goto fail;
  held = 4;
  Py_BEGIN_ALLOW_THREADS
  st = slopesim_order_stats_f64(n, b[0].buf, k0, k1, b[1].buf, b[2].buf, b[3].buf);
  Py_END_ALLOW_THREADS
  release_all(b, held);
  return PyLong_FromLong(st);
fail:
  release_all(b, held);
  return NULL;
}

/* ------------------------------------------------------------------ computed torque */

/* ctc_simulate(q_start, q_end, T, Kp, Kd, p_model, g_model, p_plant, g_plant, t0, t_final, y0,
 *              rtol, atol, max_step, t_eval, y_eval, t_steps)
 *   -> (status, accepted steps, rejected steps, right-hand-side calls)
 * n_eval is the length of t_eval (y_eval holds 6 per time), max_record the length of t_steps. */
static PyObject *ctc_simulate(PyObject *self, PyObject *args) {
  static const char fn[] = "slopesim_ctc_simulate";
  static const char *const names[11] = {"q_start", "q_end", "Kp", "Kd", "p_model", "g_model",
                                        "p_plant", "g_plant", "y0", "t_eval", "y_eval"};
  static const Py_ssize_t width[9] = {3, 3, 9, 9, SLOPESIM_NP, 3, SLOPESIM_NP, 3, 6};
  PyObject *o[12];
  Py_buffer b[12];
  double T, t0, t_final, rtol, atol, max_step;
  long stats[3] = {0, 0, 0}, n_eval, max_record;
  int k, held = 0, st;
  (void)self;
  if (!PyArg_ParseTuple(args, "OOdOOOOOOddOdddOOO", &o[0], &o[1], &T, &o[2], &o[3], &o[4], &o[5],
                        &o[6], &o[7], &t0, &t_final, &o[8], &rtol, &atol, &max_step, &o[9],
                        &o[10], &o[11]))
    return NULL;
  for (k = 0; k < 10; ++k) {
    if (get_buf(o[k], &b[k], 0, 'd', k < 9 ? width[k] : 0, fn, names[k])) goto fail;
    held = k + 1;
  }
  n_eval = (long)(b[9].len / 8);
  if (get_buf(o[10], &b[10], 1, 'd', 6 * (Py_ssize_t)n_eval, fn, names[10])) goto fail;
  held = 11;
  if (get_buf(o[11], &b[11], 1, 'd', 0, fn, "t_steps")) goto fail;
  held = 12;
  max_record = (long)(b[11].len / 8);
  Py_BEGIN_ALLOW_THREADS
  st = slopesim_ctc_simulate(b[0].buf, b[1].buf, T, b[2].buf, b[3].buf, b[4].buf, b[5].buf,
                             b[6].buf, b[7].buf, t0, t_final, b[8].buf, rtol, atol, max_step,
                             n_eval, b[9].buf, b[10].buf, max_record,
                             max_record ? (double *)b[11].buf : NULL, stats);
  Py_END_ALLOW_THREADS
  release_all(b, held);
  return Py_BuildValue("illl", st, stats[0], stats[1], stats[2]);
fail:
  release_all(b, held);
  return NULL;
}

/* ------------------------------------------------------------------ Arm: one state per call */

/* G, Gt, D, h, Ga, qdd, qik; the swing model's D, h, G, qdd, its base terms, the planar base terms */
#define NOUT 13
static const Py_ssize_t out_len[NOUT] = {3, 3, 9, 3, 3, 3, 3, 16, 4, 4, 4, 4, 3};
#define NRET 9

typedef struct {
  PyObject_HEAD
  double p[SLOPESIM_NP];
  double ps[SLOPESIM_NPS];
  double swing, g;
  Py_buffer buf[NOUT];
  int nbuf;
  /* returned by gravity_update, gravity_torque, all_terms, forward_dynamics, ik, swing_all_terms,
   * swing_forward_dynamics, swing_base_terms, base_terms */
  PyObject *ret[NRET];
  PyObject *on_error;
  unsigned long owner; /* the thread that made it: the result buffers are per object */
} Arm;

static double *out(Arm *self, int k) { return (double *)self->buf[k].buf; }

/* Arm objects are made by FastArm; one built without __init__ has no buffers.  The results
 * are views of the object's buffers, so a call from another thread than the creator's would
 * overwrite what that thread is reading: refused, at the cost of one thread-id read. */
static int ready(Arm *self) {
  unsigned long me;
  if (self->nbuf != NOUT || !self->on_error) {
    PyErr_SetString(PyExc_RuntimeError, "slopesim._native.Arm is not initialised (use slopesim.FastArm)");
    return 0;
  }
  me = PyThread_get_thread_ident();
  if (me != self->owner) {
    PyErr_Format(PyExc_RuntimeError,
                 "FastArm: created in thread %lu, called from thread %lu; its results are views of "
                 "per-object buffers, so give each thread its own FastArm", self->owner, me);
    return 0;
  }
  return 1;
}

/* on_error(function, status) raises the Python exception (SlopesimError). */
static PyObject *fail(Arm *self, const char *function, int status) {
  PyObject *r = PyObject_CallFunction(self->on_error, "si", function, status);
  if (r) {
    Py_DECREF(r);
    PyErr_Format(PyExc_RuntimeError, "%s: status %d", function, status);
  }
  return NULL;
}

static int bad_vector(const char *name, Py_ssize_t n, PyObject *o) {
  if (!PyErr_Occurred() || PyErr_ExceptionMatches(PyExc_TypeError) ||
      PyErr_ExceptionMatches(PyExc_ValueError)) {
    PyErr_Clear();
    PyErr_Format(PyExc_ValueError, "%s: expected %zd numbers, got %R", name, n, o);
  }
  return -1;
}

/* Not a real number, even if float() would take it: a bool, a complex, a string or bytes, a sequence with
 * a length (a 1-element array or list).  0-d arrays (len() raises) and numbers pass. */
static int not_a_number(PyObject *item) {
  Py_ssize_t len;
  if (PyFloat_CheckExact(item) || (PyLong_CheckExact(item))) return 0;
  if (PyBool_Check(item) || PyComplex_Check(item) || PyUnicode_Check(item) || PyBytes_Check(item) ||
      PyByteArray_Check(item) || strstr(Py_TYPE(item)->tp_name, "bool")) /* numpy.bool(_) too */
    return 1;
  if (PyFloat_Check(item) || PyLong_Check(item) || !PySequence_Check(item)) return 0;
  len = PySequence_Size(item);
  if (len < 0) {
    PyErr_Clear();
    return 0;
  }
  return 1;
}

/* n doubles from the items of a tuple.  The tuple is immutable and the caller holds it, so the
 * items stay alive even if an item's __float__ runs code (which could empty a list: lists are
 * copied into a tuple first). */
static int from_tuple(PyObject *t, double *x, Py_ssize_t n, const char *name, PyObject *o) {
  Py_ssize_t i;
  if (PyTuple_GET_SIZE(t) != n) return bad_vector(name, n, o);
  for (i = 0; i < n; ++i) {
    PyObject *item = PyTuple_GET_ITEM(t, i);
    if (not_a_number(item)) return bad_vector(name, n, o);
    x[i] = PyFloat_AsDouble(item);
    if (x[i] == -1.0 && PyErr_Occurred()) return bad_vector(name, n, o);
  }
  return 0;
}

/* Copy n doubles from a tuple, list, float64 buffer or any sequence of numbers. */
static int vec(PyObject *o, double *x, Py_ssize_t n, const char *name) {
  if (PyTuple_CheckExact(o)) return from_tuple(o, x, n, name, o);
  if (PyUnicode_Check(o) || PyBytes_Check(o) || PyByteArray_Check(o)) return bad_vector(name, n, o);
  if (!PyList_CheckExact(o) && PyObject_CheckBuffer(o)) {
    Py_buffer b;
    if (PyObject_GetBuffer(o, &b, PyBUF_ND | PyBUF_FORMAT) == 0) {
      int shape_ok = b.ndim == 1 && b.shape[0] == n; /* e.g. (3, 1) is not a vector of 3 */
      int ok = shape_ok && b.itemsize == 8 && b.format &&
               (!strcmp(b.format, "d") || !strcmp(b.format, "<d") || !strcmp(b.format, "=d"));
      if (ok) memcpy(x, b.buf, (size_t)n * sizeof(double));
      PyBuffer_Release(&b);
      if (ok) return 0;
      if (!shape_ok) return bad_vector(name, n, o);
    } else {
      PyErr_Clear();
    }
  }
  if (!PySequence_Check(o)) return bad_vector(name, n, o); /* no dicts, sets, iterators */
  {
    PyObject *t = PySequence_Tuple(o); /* a snapshot: lists, arrays of other dtypes, sequences */
    int st;
    if (!t) return bad_vector(name, n, o);
    st = from_tuple(t, x, n, name, o);
    Py_DECREF(t);
    return st;
  }
}

static int num(PyObject *o, double *x, const char *name) {
  *x = PyFloat_AsDouble(o);
  if (*x == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    PyErr_Format(PyExc_TypeError, "%s: expected a number, got %R", name, o);
    return -1;
  }
  return 0;
}

/* Positional and keyword arguments (METH_FASTCALL | METH_KEYWORDS) into a[0..n)
 * by parameter name, as a Python signature f(names[0], ..., names[n-1]) whose
 * first `required` parameters have no default; missing optional ones are NULL. */
static int bind_args(const char *fn, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                     const char *const *names, Py_ssize_t n, Py_ssize_t required, PyObject **a) {
  Py_ssize_t i, j, nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  if (nargs > n) {
    PyErr_Format(PyExc_TypeError, "%s() takes at most %zd arguments (%zd given)", fn, n, nargs);
    return 0;
  }
  for (i = 0; i < n; ++i) a[i] = i < nargs ? args[i] : NULL;
  for (j = 0; j < nkw; ++j) {
    PyObject *key = PyTuple_GET_ITEM(kwnames, j);
    for (i = 0; i < n; ++i)
      if (!PyUnicode_CompareWithASCIIString(key, names[i])) break;
    if (i == n) {
      PyErr_Format(PyExc_TypeError, "%s() got an unexpected keyword argument %R", fn, key);
      return 0;
    }
    if (a[i]) {
      PyErr_Format(PyExc_TypeError, "%s() got multiple values for argument '%s'", fn, names[i]);
      return 0;
    }
    a[i] = args[nargs + j];
  }
  for (i = 0; i < required; ++i)
    if (!a[i]) {
      PyErr_Format(PyExc_TypeError, "%s() missing required argument '%s'", fn, names[i]);
      return 0;
    }
  return 1;
}

static PyObject *ret(Arm *self, int k) {
  Py_INCREF(self->ret[k]);
  return self->ret[k];
}

static PyObject *arm_gravity_update(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                                    PyObject *kwnames) {
  static const char *const names[] = {"q", "pitch", "roll"};
  PyObject *a[3];
  double q[3], pitch, roll;
  int st;
  if (!ready(self) || !bind_args("gravity_update", args, nargs, kwnames, names, 3, 3, a) ||
      vec(a[0], q, 3, "q") || num(a[1], &pitch, "pitch") || num(a[2], &roll, "roll"))
    return NULL;
  st = slopesim_gravity_update(q, self->p, pitch, roll, self->swing, self->g, out(self, 0), NULL);
  return st ? fail(self, "slopesim_gravity_update", st) : ret(self, 0);
}

static PyObject *arm_gravity_torque(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                                    PyObject *kwnames) {
  static const char *const names[] = {"q", "g_s"};
  PyObject *a[2];
  double q[3], gs[3];
  int st;
  if (!ready(self) || !bind_args("gravity_torque", args, nargs, kwnames, names, 2, 2, a) ||
      vec(a[0], q, 3, "q") || vec(a[1], gs, 3, "g_s"))
    return NULL;
  st = slopesim_gravity_torque(q, self->p, gs, out(self, 1));
  return st ? fail(self, "slopesim_gravity_torque", st) : ret(self, 1);
}

static PyObject *arm_all_terms(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                               PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "g_s"};
  PyObject *a[3];
  double q[3], qd[3], gs[3];
  int st;
  if (!ready(self) || !bind_args("all_terms", args, nargs, kwnames, names, 3, 3, a) ||
      vec(a[0], q, 3, "q") || vec(a[1], qd, 3, "qd") || vec(a[2], gs, 3, "g_s"))
    return NULL;
  st = slopesim_all_terms(q, qd, self->p, gs, out(self, 2), out(self, 3), out(self, 4));
  return st ? fail(self, "slopesim_all_terms", st) : ret(self, 2);
}

static PyObject *arm_forward_dynamics(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                                      PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "tau", "g_s"};
  PyObject *a[4];
  double q[3], qd[3], tau[3], gs[3];
  int st;
  if (!ready(self) || !bind_args("forward_dynamics", args, nargs, kwnames, names, 4, 4, a) ||
      vec(a[0], q, 3, "q") || vec(a[1], qd, 3, "qd") || vec(a[2], tau, 3, "tau") ||
      vec(a[3], gs, 3, "g_s"))
    return NULL;
  st = slopesim_forward_dynamics(q, qd, tau, self->p, gs, out(self, 5));
  return st ? fail(self, "slopesim_forward_dynamics", st) : ret(self, 3);
}

static PyObject *arm_inverse_kinematics(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                                        PyObject *kwnames) {
  static const char *const names[] = {"x", "z", "phi", "branch"};
  PyObject *a[4];
  double x[2], phi;
  int st, branch = SLOPESIM_BRANCH_UP;
  if (!ready(self) || !bind_args("inverse_kinematics", args, nargs, kwnames, names, 4, 3, a) ||
      num(a[0], &x[0], "x") || num(a[1], &x[1], "z") || num(a[2], &phi, "phi"))
    return NULL;
  if (a[3]) {
    if (PyUnicode_Check(a[3]) && !PyUnicode_CompareWithASCIIString(a[3], "up")) {
      branch = SLOPESIM_BRANCH_UP;
    } else if (PyUnicode_Check(a[3]) && !PyUnicode_CompareWithASCIIString(a[3], "down")) {
      branch = SLOPESIM_BRANCH_DOWN;
    } else {
      PyErr_Format(PyExc_ValueError, "branch: expected 'up' or 'down', got %R", a[3]);
      return NULL;
    }
  }
  st = slopesim_inverse_kinematics(x, phi, self->p, branch, out(self, 6));
  return st ? fail(self, "slopesim_inverse_kinematics", st) : ret(self, 4);
}

static PyObject *arm_swing_all_terms(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                                     PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "g_b"};
  PyObject *a[3];
  double q[4], qd[4], gb[3];
  int st;
  if (!ready(self) || !bind_args("swing_all_terms", args, nargs, kwnames, names, 3, 3, a) ||
      vec(a[0], q, 4, "q") || vec(a[1], qd, 4, "qd") || vec(a[2], gb, 3, "g_b"))
    return NULL;
  st = slopesim_swing_all_terms(q, qd, self->p, self->ps, gb, out(self, 7), out(self, 8), out(self, 9));
  return st ? fail(self, "slopesim_swing_all_terms", st) : ret(self, 5);
}

static PyObject *arm_swing_forward_dynamics(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                                            PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "tau", "g_b"};
  PyObject *a[4];
  double q[4], qd[4], tau[4], gb[3];
  int st;
  if (!ready(self) || !bind_args("swing_forward_dynamics", args, nargs, kwnames, names, 4, 4, a) ||
      vec(a[0], q, 4, "q") || vec(a[1], qd, 4, "qd") || vec(a[2], tau, 4, "tau") || vec(a[3], gb, 3, "g_b"))
    return NULL;
  st = slopesim_swing_forward_dynamics(q, qd, tau, self->p, self->ps, gb, out(self, 10));
  return st ? fail(self, "slopesim_swing_forward_dynamics", st) : ret(self, 6);
}

/* The chassis motion of the base-term methods: omega_b, alpha_b, a_b from a[2..4]. */
static int base_motion(PyObject *const *a, double w[3], double al[3], double lb[3]) {
  return vec(a[2], w, 3, "omega_b") || vec(a[3], al, 3, "alpha_b") || vec(a[4], lb, 3, "a_b");
}

static PyObject *arm_swing_base_terms(Arm *self, PyObject *const *args, Py_ssize_t nargs,
                                      PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "omega_b", "alpha_b", "a_b"};
  PyObject *a[5];
  double q[4], qd[4], w[3], al[3], lb[3];
  int st;
  if (!ready(self) || !bind_args("swing_base_terms", args, nargs, kwnames, names, 5, 5, a) ||
      vec(a[0], q, 4, "q") || vec(a[1], qd, 4, "qd") || base_motion(a, w, al, lb))
    return NULL;
  st = slopesim_swing_base_terms(q, qd, self->p, self->ps, w, al, lb, out(self, 11));
  return st ? fail(self, "slopesim_swing_base_terms", st) : ret(self, 7);
}

static PyObject *arm_base_terms(Arm *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "omega_b", "alpha_b", "a_b"};
  PyObject *a[5];
  double q[3], qd[3], w[3], al[3], lb[3];
  int st;
  if (!ready(self) || !bind_args("base_terms", args, nargs, kwnames, names, 5, 5, a) ||
      vec(a[0], q, 3, "q") || vec(a[1], qd, 3, "qd") || base_motion(a, w, al, lb))
    return NULL;
  st = slopesim_base_terms(q, qd, self->p, self->ps, self->swing, w, al, lb, out(self, 12));
  return st ? fail(self, "slopesim_base_terms", st) : ret(self, 8);
}

/* Arm(p: NP float64, ps: NPS float64, swing, g, buffers: NOUT writeable float64 arrays,
 *     returns: NRET objects, on_error) */
static int arm_init(Arm *self, PyObject *args, PyObject *kwds) {
  PyObject *po, *pso, *bufs, *rets, *on_error;
  Py_buffer pb;
  int k;
  (void)kwds;
  if (self->nbuf || self->on_error) {
    PyErr_SetString(PyExc_RuntimeError, "Arm: already initialised");
    return -1;
  }
  if (!PyArg_ParseTuple(args, "OOddO!O!O", &po, &pso, &self->swing, &self->g, &PyTuple_Type, &bufs,
                        &PyTuple_Type, &rets, &on_error))
    return -1;
  if (PyTuple_GET_SIZE(bufs) != NOUT || PyTuple_GET_SIZE(rets) != NRET || !PyCallable_Check(on_error)) {
    PyErr_SetString(PyExc_ValueError, "Arm: bad construction arguments");
    return -1;
  }
  if (get_buf(po, &pb, 0, 'd', SLOPESIM_NP, "Arm", "p")) return -1;
  memcpy(self->p, pb.buf, sizeof self->p);
  PyBuffer_Release(&pb);
  if (get_buf(pso, &pb, 0, 'd', SLOPESIM_NPS, "Arm", "ps")) return -1;
  memcpy(self->ps, pb.buf, sizeof self->ps);
  PyBuffer_Release(&pb);
  for (k = 0; k < NOUT; ++k) {
    if (get_buf(PyTuple_GET_ITEM(bufs, k), &self->buf[k], 1, 'd', out_len[k], "Arm", "buffer"))
      return -1;
    self->nbuf = k + 1;
  }
  for (k = 0; k < NRET; ++k) {
    self->ret[k] = PyTuple_GET_ITEM(rets, k);
    Py_INCREF(self->ret[k]);
  }
  Py_INCREF(on_error);
  self->on_error = on_error;
  self->owner = PyThread_get_thread_ident();
  return 0;
}

static void arm_dealloc(Arm *self) {
  int k;
  PyTypeObject *tp = Py_TYPE(self);
  for (k = 0; k < self->nbuf; ++k) PyBuffer_Release(&self->buf[k]);
  for (k = 0; k < NRET; ++k) Py_XDECREF(self->ret[k]);
  Py_XDECREF(self->on_error);
  tp->tp_free((PyObject *)self);
  Py_DECREF(tp);
}

#define FAST(name) \
  {#name, (PyCFunction)(void (*)(void))arm_##name, METH_FASTCALL | METH_KEYWORDS, NULL}
static PyMethodDef arm_methods[] = {FAST(gravity_update),   FAST(gravity_torque),
                                    FAST(all_terms),        FAST(forward_dynamics),
                                    FAST(inverse_kinematics), FAST(swing_all_terms),
                                    FAST(swing_forward_dynamics), FAST(swing_base_terms),
                                    FAST(base_terms),       {NULL, NULL, 0, NULL}};

static PyType_Slot arm_slots[] = {{Py_tp_init, (void *)arm_init},
                                  {Py_tp_dealloc, (void *)arm_dealloc},
                                  {Py_tp_methods, arm_methods},
                                  {Py_tp_new, (void *)PyType_GenericNew},
                                  {0, NULL}};

static PyType_Spec arm_spec = {"slopesim._native.Arm", sizeof(Arm), 0, Py_TPFLAGS_DEFAULT,
                               arm_slots};

/* ------------------------------------------------------------------ module */

static PyMethodDef module_methods[] = {
    {"batch", batch, METH_VARARGS, "batch(name, n, inputs, strides, outputs) -> status"},
    {"batch_functions", batch_functions, METH_NOARGS, "{name: (in names, in widths, out names, out widths)}"},
    {"status_string", status_string, METH_O, "status_string(status) -> str"},
    {"check_params", check_params, METH_O, "check_params(p) -> status"},
    {"real_size", real_size, METH_NOARGS, "sizeof(slopesim_real)"},
    {"mc_draw", mc_draw, METH_VARARGS, "Monte Carlo prior samples -> (status, checks)"},
    {"mc_evaluate", mc_evaluate, METH_VARARGS, "Monte Carlo per-sample kernel -> status"},
    {"order_stats_work", order_stats_work, METH_O, "work size of order_stats_i32"},
    {"order_stats_i32", order_stats_i32, METH_VARARGS, "bootstrap order statistics -> status"},
    {"f64_histogram", f64_histogram, METH_VARARGS, "histogram of order_stats_f64 -> status"},
    {"order_stats_f64", order_stats_f64, METH_VARARGS, "two order statistics of float64 -> status"},
    {"ctc_simulate", ctc_simulate, METH_VARARGS, "computed-torque simulation -> (status, accepted, rejected, nfev)"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "slopesim._native",
                                    "The compiled core of slopesim (bound by slopesim.native).", -1,
                                    module_methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__native(void) {
  PyObject *m = PyModule_Create(&module), *tp;
  if (!m) return NULL;
  tp = PyType_FromSpec(&arm_spec);
  if (!tp || PyModule_AddObject(m, "Arm", tp)) {
    Py_XDECREF(tp);
    Py_DECREF(m);
    return NULL;
  }
  if (PyModule_AddStringConstant(m, "DERIVE_SHA256", SLOPESIM_DERIVE_SHA256) ||
      PyModule_AddStringConstant(m, "COMPILER", COMPILER) ||
      PyModule_AddIntConstant(m, "NP", SLOPESIM_NP) || PyModule_AddIntConstant(m, "NQ", SLOPESIM_NQ) ||
      PyModule_AddIntConstant(m, "MC_NMETRICS", SLOPESIM_MC_NMETRICS) ||
      PyModule_AddIntConstant(m, "F64_BINS", SLOPESIM_F64_BINS)) {
    Py_DECREF(m);
    return NULL;
  }
  return m;
}
