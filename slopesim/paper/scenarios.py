"""The computed-torque scenarios of the paper: Table 6 rows and the flat-ground model of Figure 5.

Every scenario perturbs the *plant* of :func:`slopesim.tracking.simulate_tracking`;
the internal model keeps the nominal parameters and, except for the IMU row
and the flat-ground comparison, the true slope gravity.
"""

import math
from dataclasses import dataclass

import numpy as np

from .._validate import as_finite_array
from ..attitude import gravity_swing_from_pitch_roll
from ..model import ArmModel
from ..params import LINKS
from ..tracking import PAPER_PITCH_DEG, perturbed_params, simulate_tracking

__all__ = ["SCENARIO_NAMES", "Scenario", "table6_scenarios", "run_scenarios"]

SCENARIO_NAMES = (
    "nominal",
    "flat_ground",
    "mass_plus_5pct",
    "mass_plus_5pct_payload_plus_2kg",
    "mass_plus_5pct_payload_plus_2kg_imu_pitch_1deg",
)
"""Keys of :func:`table6_scenarios` (Table 6 rows plus the flat-ground model of Table 4 / Figure 5)."""


@dataclass(frozen=True)
class Scenario:
    """One tracking case: the plant (true arm) and the controller's internal model.

    Attributes
    ----------
    name, description : str
    p_plant, p_model : ndarray, shape (14,)
        Parameter vectors of the plant and of the internal model.
    g_plant, g_model : ndarray, shape (3,)
        True gravity and the gravity the model uses, swing frame [m/s^2].
    plant_pitch_deg, model_pitch_deg : float
        Chassis pitch behind ``g_plant`` and ``g_model`` [deg].
    """

    name: str
    description: str
    p_plant: np.ndarray
    p_model: np.ndarray
    g_plant: np.ndarray
    g_model: np.ndarray
    plant_pitch_deg: float
    model_pitch_deg: float


def table6_scenarios(params, pitch_deg=PAPER_PITCH_DEG, mass_links=LINKS,
                     scale_inertia=True, imu_pitch_error_deg=1.0):
    """The Table 6 scenarios plus the flat-ground model of Table 4 / Figure 5.

    All perturbations are applied to the PLANT (the true arm); the internal
    model always keeps the nominal parameters ``params``:

    - ``nominal``: nominal plant on the slope, slope-aware nominal model.
    - ``flat_ground``: nominal plant on the slope, model with level-ground
      gravity (pitch 0).
    - ``mass_plus_5pct``: plant masses of ``mass_links`` +5 % (default all
      three, m1, m2 and m3: "Mass +5 percent" read literally), slope-aware model.
    - ``mass_plus_5pct_payload_plus_2kg``: as above and then plant payload
      m3 + 2 kg (default m3 = 1.05 * 15 + 2 = 17.75 kg).
    - ``mass_plus_5pct_payload_plus_2kg_imu_pitch_1deg``: as above and the
      model's gravity from pitch ``pitch_deg + imu_pitch_error_deg`` (the key
      keeps its name whatever ``imu_pitch_error_deg`` is; the description and
      ``model_pitch_deg`` say what was used).

    Parameters
    ----------
    params : ArmParams
        Nominal parameters (model, and plant before perturbation).
    pitch_deg : float
        True chassis pitch [deg].
    mass_links : sequence of {'boom', 'stick', 'tool'}
        Links whose plant mass gets the +5 %.  The default (all three) is the
        reading under which our Table 6 rows agree with the paper's (within
        ~6 %); ``('boom', 'stick')`` -- only the "mechanical masses" m1, m2 of
        Sec. 2.5 -- gives a mass +5 % tip error ~40 % below the paper's and a
        joint error that *drops* when the +2 kg payload error is added.
    scale_inertia : bool
        Whether the plant inertias scale with the perturbed masses
        (see :func:`perturbed_params`).
    imu_pitch_error_deg : float
        Pitch error of the IMU row [deg] (model pitch = true + error).

    Returns
    -------
    dict of str -> Scenario
        Keyed by :data:`SCENARIO_NAMES`, in that order.
    """
    pitch_deg = float(as_finite_array("pitch_deg", pitch_deg))
    imu_pitch_error_deg = float(as_finite_array("imu_pitch_error_deg", imu_pitch_error_deg))
    p_nom = params.vector()

    def g(pitch):
        return gravity_swing_from_pitch_roll(math.radians(pitch), 0.0, 0.0, params.g)

    mass5 = perturbed_params(params, 1.05, mass_links, 0.0, scale_inertia).vector()
    mass5_2kg = perturbed_params(params, 1.05, mass_links, 2.0, scale_inertia).vector()
    which = "+".join(f"m{LINKS.index(k) + 1}" for k in mass_links)
    inertia = "inertias scaled with masses" if scale_inertia else "inertias nominal"
    imu_pitch = pitch_deg + imu_pitch_error_deg
    rows = [
        ("nominal", "nominal plant, slope-aware nominal model", p_nom, pitch_deg),
        ("flat_ground", "nominal plant, model with level-ground gravity (pitch 0)", p_nom, 0.0),
        ("mass_plus_5pct", f"plant {which} +5 % ({inertia}), slope-aware nominal model",
         mass5, pitch_deg),
        ("mass_plus_5pct_payload_plus_2kg",
         f"plant {which} +5 % and m3 + 2 kg ({inertia}), slope-aware nominal model",
         mass5_2kg, pitch_deg),
        ("mass_plus_5pct_payload_plus_2kg_imu_pitch_1deg",
         f"plant {which} +5 % and m3 + 2 kg ({inertia}), nominal model with gravity from "
         f"pitch {imu_pitch:g} deg (IMU error {imu_pitch_error_deg:+g} deg)", mass5_2kg, imu_pitch),
    ]
    g_true = g(pitch_deg)
    return {name: Scenario(name=name, description=desc, p_plant=p_plant, p_model=p_nom.copy(),
                           g_plant=g_true, g_model=g(model_pitch), plant_pitch_deg=pitch_deg,
                           model_pitch_deg=model_pitch)
            for name, desc, p_plant, model_pitch in rows}


def run_scenarios(arm=None, scenarios=None, **simulate_kw):
    """Simulate every scenario; the Table 6 / Figure 5 numbers and time series.

    Parameters
    ----------
    arm : ArmModel, optional
        Default: the E20 model (``ArmModel()``).
    scenarios : dict of str -> Scenario, optional
        Default ``table6_scenarios(arm.params)``.
    **simulate_kw
        Passed to :func:`simulate_tracking` (gains, horizon, tolerances, ``backend``...).

    Returns
    -------
    dict of str -> TrackingResult
        Same keys as ``scenarios``; ``result.metrics`` holds the Table 6
        columns, ``result.t`` / ``result.errors`` the series for Figure 5.
    """
    if arm is None:
        arm = ArmModel()
    if scenarios is None:
        scenarios = table6_scenarios(arm.params)
    return {name: simulate_tracking(arm, p_plant=sc.p_plant, g_plant=sc.g_plant,
                                    p_model=sc.p_model, g_model=sc.g_model, **simulate_kw)
            for name, sc in scenarios.items()}
