/* _slopesim_fast: CPython extension calling the slopesim C API with minimal overhead.
 * Built (cached) and loaded by slopesim/fast.py, build_extension(); see FastArm. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <string.h>

#include "slopesim.h"

#define NOUT 7 /* G, Gt, D, h, Ga, qdd, qik */
static const Py_ssize_t out_len[NOUT] = {3, 3, 9, 3, 3, 3, 3};

typedef struct {
  PyObject_HEAD
  double p[SLOPESIM_NP];
  double swing, g;
  Py_buffer buf[NOUT];
  int nbuf;
  PyObject *ret[5]; /* returned by gravity_update, gravity_torque, all_terms, forward_dynamics, ik */
  PyObject *on_error;
} Arm;

static double *out(Arm *self, int k) { return (double *)self->buf[k].buf; }

/* Arm objects are made by FastArm; one built without __init__ has no buffers. */
static int ready(Arm *self) {
  if (self->nbuf != NOUT || !self->on_error) {
    PyErr_SetString(PyExc_RuntimeError, "_slopesim_fast.Arm is not initialised (use slopesim.fast.FastArm)");
    return 0;
  }
  return 1;
}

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

/* Copy n doubles from a tuple, list, float64 buffer or any sequence of numbers. */
static int vec(PyObject *o, double *x, Py_ssize_t n, const char *name) {
  Py_ssize_t i;
  if (PyTuple_CheckExact(o) || PyList_CheckExact(o)) {
    PyObject **items = PySequence_Fast_ITEMS(o);
    if (PySequence_Fast_GET_SIZE(o) != n) return bad_vector(name, n, o);
    for (i = 0; i < n; ++i) {
      x[i] = PyFloat_AsDouble(items[i]);
      if (x[i] == -1.0 && PyErr_Occurred()) return bad_vector(name, n, o);
    }
    return 0;
  }
  if (PyObject_CheckBuffer(o)) {
    Py_buffer b;
    if (PyObject_GetBuffer(o, &b, PyBUF_ND | PyBUF_FORMAT) == 0) {
      int ok = b.ndim == 1 && b.shape[0] == n && b.itemsize == 8 && b.format &&
               (!strcmp(b.format, "d") || !strcmp(b.format, "<d") || !strcmp(b.format, "=d"));
      if (ok) memcpy(x, b.buf, (size_t)n * sizeof(double));
      PyBuffer_Release(&b);
      if (ok) return 0;
    } else {
      PyErr_Clear();
    }
  }
  {
    PyObject *seq = PySequence_Fast(o, "");
    int st = 0;
    if (!seq) return bad_vector(name, n, o);
    if (PySequence_Fast_GET_SIZE(seq) != n) st = -1;
    for (i = 0; !st && i < n; ++i) {
      x[i] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, i));
      if (x[i] == -1.0 && PyErr_Occurred()) st = -1;
    }
    Py_DECREF(seq);
    return st ? bad_vector(name, n, o) : 0;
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

static PyObject *gravity_update(Arm *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
  static const char *const names[] = {"q", "pitch", "roll"};
  PyObject *a[3];
  double q[3], pitch, roll;
  int st;
  if (!ready(self) || !bind_args("gravity_update", args, nargs, kwnames, names, 3, 3, a) || vec(a[0], q, 3, "q") ||
      num(a[1], &pitch, "pitch") || num(a[2], &roll, "roll"))
    return NULL;
  st = slopesim_gravity_update(q, self->p, pitch, roll, self->swing, self->g, out(self, 0), NULL);
  return st ? fail(self, "slopesim_gravity_update", st) : ret(self, 0);
}

static PyObject *gravity_torque(Arm *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
  static const char *const names[] = {"q", "g_s"};
  PyObject *a[2];
  double q[3], gs[3];
  int st;
  if (!ready(self) || !bind_args("gravity_torque", args, nargs, kwnames, names, 2, 2, a) || vec(a[0], q, 3, "q") || vec(a[1], gs, 3, "g_s"))
    return NULL;
  st = slopesim_gravity_torque(q, self->p, gs, out(self, 1));
  return st ? fail(self, "slopesim_gravity_torque", st) : ret(self, 1);
}

static PyObject *all_terms(Arm *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "g_s"};
  PyObject *a[3];
  double q[3], qd[3], gs[3];
  int st;
  if (!ready(self) || !bind_args("all_terms", args, nargs, kwnames, names, 3, 3, a) || vec(a[0], q, 3, "q") || vec(a[1], qd, 3, "qd") ||
      vec(a[2], gs, 3, "g_s"))
    return NULL;
  st = slopesim_all_terms(q, qd, self->p, gs, out(self, 2), out(self, 3), out(self, 4));
  return st ? fail(self, "slopesim_all_terms", st) : ret(self, 2);
}

static PyObject *forward_dynamics(Arm *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
  static const char *const names[] = {"q", "qd", "tau", "g_s"};
  PyObject *a[4];
  double q[3], qd[3], tau[3], gs[3];
  int st;
  if (!ready(self) || !bind_args("forward_dynamics", args, nargs, kwnames, names, 4, 4, a) || vec(a[0], q, 3, "q") ||
      vec(a[1], qd, 3, "qd") || vec(a[2], tau, 3, "tau") || vec(a[3], gs, 3, "g_s"))
    return NULL;
  st = slopesim_forward_dynamics(q, qd, tau, self->p, gs, out(self, 5));
  return st ? fail(self, "slopesim_forward_dynamics", st) : ret(self, 3);
}

static PyObject *inverse_kinematics(Arm *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames) {
  static const char *const names[] = {"x", "z", "phi", "branch"};
  PyObject *a[4];
  double x[2], phi;
  int st, branch = SLOPESIM_BRANCH_UP;
  if (!ready(self) || !bind_args("inverse_kinematics", args, nargs, kwnames, names, 4, 3, a) || num(a[0], &x[0], "x") ||
      num(a[1], &x[1], "z") || num(a[2], &phi, "phi"))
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

/* Arm(p: bytes, swing, g, buffers: 7 writable float64 arrays, returns: 5 objects, on_error) */
static int arm_init(Arm *self, PyObject *args, PyObject *kwds) {
  PyObject *pb, *bufs, *rets, *on_error;
  int k;
  (void)kwds;
  if (!PyArg_ParseTuple(args, "SddO!O!O", &pb, &self->swing, &self->g, &PyTuple_Type, &bufs,
                        &PyTuple_Type, &rets, &on_error))
    return -1;
  if (PyBytes_GET_SIZE(pb) != (Py_ssize_t)sizeof self->p || PyTuple_GET_SIZE(bufs) != NOUT ||
      PyTuple_GET_SIZE(rets) != 5) {
    PyErr_SetString(PyExc_ValueError, "Arm: bad construction arguments");
    return -1;
  }
  memcpy(self->p, PyBytes_AS_STRING(pb), sizeof self->p);
  for (k = 0; k < NOUT; ++k) {
    if (PyObject_GetBuffer(PyTuple_GET_ITEM(bufs, k), &self->buf[k], PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS))
      return -1;
    self->nbuf = k + 1;
    if (self->buf[k].len != out_len[k] * (Py_ssize_t)sizeof(double)) {
      PyErr_SetString(PyExc_ValueError, "Arm: output buffer of the wrong size");
      return -1;
    }
  }
  for (k = 0; k < 5; ++k) {
    self->ret[k] = PyTuple_GET_ITEM(rets, k);
    Py_INCREF(self->ret[k]);
  }
  Py_INCREF(on_error);
  self->on_error = on_error;
  return 0;
}

static void arm_dealloc(Arm *self) {
  int k;
  PyTypeObject *tp = Py_TYPE(self);
  for (k = 0; k < self->nbuf; ++k) PyBuffer_Release(&self->buf[k]);
  for (k = 0; k < 5; ++k) Py_XDECREF(self->ret[k]);
  Py_XDECREF(self->on_error);
  tp->tp_free((PyObject *)self);
  Py_DECREF(tp);
}

#define FAST(name) {#name, (PyCFunction)(void (*)(void))name, METH_FASTCALL | METH_KEYWORDS, NULL}
static PyMethodDef arm_methods[] = {
    FAST(gravity_update), FAST(gravity_torque), FAST(all_terms), FAST(forward_dynamics),
    FAST(inverse_kinematics), {NULL, NULL, 0, NULL}};

static PyType_Slot arm_slots[] = {
    {Py_tp_init, (void *)arm_init},
    {Py_tp_dealloc, (void *)arm_dealloc},
    {Py_tp_methods, arm_methods},
    {Py_tp_new, (void *)PyType_GenericNew},
    {0, NULL}};

static PyType_Spec arm_spec = {"_slopesim_fast.Arm", sizeof(Arm), 0, Py_TPFLAGS_DEFAULT, arm_slots};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_slopesim_fast", NULL, -1, NULL,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__slopesim_fast(void) {
  PyObject *m = PyModule_Create(&module), *tp;
  if (!m) return NULL;
  tp = PyType_FromSpec(&arm_spec);
  if (!tp || PyModule_AddObject(m, "Arm", tp)) {
    Py_XDECREF(tp);
    Py_DECREF(m);
    return NULL;
  }
  return m;
}
