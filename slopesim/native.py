"""The binding of slopesim's compiled core, the extension module ``slopesim._native``.

The extension is built with the package (``pip install``; ``make native`` in a
checkout) from the generated C (``generated/``) and the kernels of
``slopesim/csrc/``.  This is the one module that imports it; the rest of the
package calls the functions here:

- :func:`batch`: the strided ``slopesim_<name>_batch`` functions of the public
  C API (``slopesim/csrc/api/slopesim.h``), behind ``ArmModel(backend="c")``;
- :class:`Arm` (one state per call, behind :class:`slopesim.FastArm`);
- :func:`mc_draw`, :func:`mc_evaluate`, :func:`order_stats_i32`, :func:`order_stats_work`,
  :func:`f64_histogram`, :func:`order_stats_f64`: the Monte Carlo engine
  (:mod:`slopesim.montecarlo`);
- :func:`ctc_simulate`: the computed-torque engine (:mod:`slopesim.tracking`).

Every call checks the length and type of each array it is given (a
``ValueError`` otherwise) and returns the C status; :func:`raise_for_status`
turns a non-zero one into :class:`SlopesimError`.
"""

from . import _native

__all__ = ["Arm", "SlopesimError", "STATUS_NAMES", "batch", "batch_functions", "check_params",
           "ctc_simulate", "f64_histogram", "mc_draw", "mc_evaluate", "order_stats_f64",
           "order_stats_i32", "order_stats_work", "raise_for_status", "status_string",
           "build_info", "DERIVE_SHA256", "F64_BINS"]

#: enum slopesim_status (slopesim/csrc/api/slopesim.h) and enum slopesim_sim_status (csrc/ctc_sim.h).
STATUS_NAMES = {
    0: "SLOPESIM_OK",
    1: "SLOPESIM_E_NULL",
    2: "SLOPESIM_E_NONFINITE",
    3: "SLOPESIM_E_PARAM",
    4: "SLOPESIM_E_RESULT",
    5: "SLOPESIM_E_UNREACHABLE",
    6: "SLOPESIM_E_ARG",
    16: "SLOPESIM_SIM_E_TOO_SMALL_STEP",
    17: "SLOPESIM_SIM_E_ZERO_NORM",
}

Arm = _native.Arm
batch = _native.batch
batch_functions = _native.batch_functions
check_params = _native.check_params
ctc_simulate = _native.ctc_simulate
mc_draw = _native.mc_draw
mc_evaluate = _native.mc_evaluate
f64_histogram = _native.f64_histogram
order_stats_f64 = _native.order_stats_f64
order_stats_i32 = _native.order_stats_i32
order_stats_work = _native.order_stats_work
status_string = _native.status_string
#: Bins of the histograms of :func:`f64_histogram` and :func:`order_stats_f64` (int32 counts).
F64_BINS = _native.F64_BINS
#: sha256 of the derive/ sources the compiled code was generated from.
DERIVE_SHA256 = _native.DERIVE_SHA256


def build_info():
    """What the native module is: its file, the compiler that built it, the derive/ hash."""
    return {"module": _native.__file__, "compiler": _native.COMPILER, "derive_sha256": DERIVE_SHA256}


class SlopesimError(RuntimeError):
    """A slopesim C function returned an error status.

    Attributes
    ----------
    function : str
        The C function, e.g. ``'slopesim_gravity_update'``.
    status : int
        The status code (``enum slopesim_status``).
    name : str
        Its name, e.g. ``'SLOPESIM_E_NONFINITE'``.
    """

    def __init__(self, function, status, description=None):
        self.function = function
        self.status = int(status)
        self.name = STATUS_NAMES.get(self.status, "unknown status")
        if description is None:
            description = status_string(self.status)
        super().__init__(f"{function}: {self.name} ({self.status}): {description}")


def raise_for_status(function, status):
    """Raise :class:`SlopesimError` if ``status`` is not ``SLOPESIM_OK``."""
    if status:
        raise SlopesimError(function, status)
