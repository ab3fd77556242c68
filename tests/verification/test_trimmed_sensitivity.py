"""Total derivatives of a stability point through the trim by the implicit function
theorem (``stability.sensitivity.trimmed_sensitivity``, ``trim.derivative``) against the
derivatives of re-trimmed points (``retrimmed_sensitivity``: two converged trims and two
Floquet analyses per parameter, central differences at 1e-3 of the parameter's scale).

Source: an exact identity, not a published table. At a converged trim the total
derivative of the trimmed equilibrium is -J^-1 dR/dp (implicit function theorem), so the
eigenvalue derivative formed from it must equal the difference of re-solved trims up to
the latter's truncation and the trim tolerance. The model rotor (the seed's Table 1,
baseline layup, kim shear), propulsively trimmed at C_W/sigma = 0.08, mu = 0.35, 8 modes.

Tolerance: 1e-4 of each derivative plus 1e-6 /rev on the normalized sensitivity
(scale * d/dp). Measured: at most 1.3e-6 relative on lag 1 (K[3,5]), 9.7e-7 /rev on any
frequency. The flap 1 pair sits on real multipliers, where the eigenvalues curve
strongly with the parameter and the re-trimmed central difference carries its own
truncation (measured up to 2.5e-5 /rev on 0.89 /rev, Lock number): that pair is held to
1e-4 of its larger derivative.
"""

from __future__ import annotations

import numpy as np
import pytest
from margins import within

from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.errors import InputError
from rotorelastic.models import FlightCondition
from rotorelastic.section import ShearModel
from rotorelastic.stability import analyse
from rotorelastic.stability.sensitivity import (
    Held,
    LockNumber,
    Precone,
    StiffnessEntry,
    point_sensitivity,
    retrimmed_sensitivity,
    trimmed_sensitivity,
)
from rotorelastic.study.advance import stability_rotor
from rotorelastic.threads import one_blas_thread
from rotorelastic.trim import PropulsiveTrim, WindTunnelTrim, trim

RELATIVE, FLOOR = 1e-4, 1e-6
PARAMETERS = [LockNumber(), StiffnessEntry(3, 5), StiffnessEntry(4, 4), StiffnessEntry(0, 0),
              StiffnessEntry(3, 3), Precone()]


@pytest.fixture(scope="module")
def point():
    case = load_case_data({"preset": "model_rotor"})
    rotor = stability_rotor(case, ShearModel(case.shear))

    @one_blas_thread
    def run():
        pt = analyse(rotor, trim(rotor, FlightCondition(0.35, 0.08),
                                 PropulsiveTrim(build_vehicle(case))))
        return pt, trimmed_sensitivity(rotor, pt, PARAMETERS), retrimmed_sensitivity(
            rotor, pt, PARAMETERS)

    return (rotor, *run())


def test_total_derivative_equals_retrimmed_differences(point):
    _, pt, got, want = point
    assert got.held is Held.TRIM
    labels = pt.result.labels
    pair = [i for i, name in enumerate(labels) if name.startswith("flap 1")]
    for k, p in enumerate(PARAMETERS):
        scale = abs(got.scales[k])
        for a, b in ((got.d_damping[k], want.d_damping[k]),
                     (got.d_frequency[k], want.d_frequency[k])):
            bound = RELATIVE * np.abs(b) * scale + FLOOR
            bound[pair] = RELATIVE * np.abs(b[pair]).max() * scale + FLOOR
            within(np.abs(a - b) * scale, bound, f"{p.name} (modes {labels})")


def test_total_derivative_differs_from_frozen(point):
    """The trim moves with these parameters: the frozen-equilibrium derivative of the lag
    damping differs from the total one (by 20 times for the Lock number, 40 for the
    precone), so the comparison above is not one of two frozen derivatives."""
    rotor, pt, got, _ = point
    frozen = point_sensitivity(rotor, pt, [LockNumber(), Precone()])
    lag = pt.result.index("lag 1")
    for k in range(2):
        assert abs(frozen.d_damping[k, lag] - got.d_damping[k, lag]) > 0.5 * abs(
            got.d_damping[k, lag])


def test_hover_wind_tunnel_trim():
    """The wind-tunnel (hover) trim has three variables: the same identity holds."""
    case = load_case_data({"preset": "model_rotor"})
    rotor = stability_rotor(case, ShearModel(case.shear))
    params = [StiffnessEntry(3, 5), LockNumber()]

    @one_blas_thread
    def run():
        pt = analyse(rotor, trim(rotor, FlightCondition(0.0, 0.08), WindTunnelTrim()))
        return pt, trimmed_sensitivity(rotor, pt, params), retrimmed_sensitivity(
            rotor, pt, params)

    pt, got, want = run()
    lag = pt.result.index("lag 1")
    for k in range(len(params)):
        scale = abs(got.scales[k])
        within(abs(got.d_damping[k, lag] - want.d_damping[k, lag]) * scale,
               RELATIVE * abs(want.d_damping[k, lag]) * scale + FLOOR, params[k].name)


def test_iterated_trim_is_refused(point):
    """A trim iterated around the Newton trim (here the Peters–He inflow's) has no
    derivative here: refused, naming the models."""
    import dataclasses

    from rotorelastic.models import Models, SteadyInflow

    rotor, pt, _, _ = point
    other = dataclasses.replace(pt.trim, models=Models(inflow=SteadyInflow.PETERS_HE))
    with pytest.raises(InputError, match="quasi-steady Newton trim"):
        trimmed_sensitivity(rotor, dataclasses.replace(pt, trim=other), [LockNumber()])


def test_chosen_modes_alone(point):
    """``modes=``: the Magnus weights of the chosen modes alone give their derivatives as
    all modes' weights do (to 1e-12 relative on one BLAS thread; across thread counts the
    aerodynamic difference quotients move them by 2e-7); the others are NaN."""
    rotor, pt, got, _ = point
    lag = pt.result.index("lag 1")
    one = one_blas_thread(trimmed_sensitivity)(rotor, pt, PARAMETERS[:2], modes=["lag 1"])
    np.testing.assert_allclose(one.d_damping[:, lag], got.d_damping[:2, lag], rtol=1e-12)
    others = np.delete(one.d_damping, lag, axis=1)
    assert np.isnan(others).all()


def test_pitt_peters_steady_inflow_trim():
    """With the steady Pitt–Peters inflow the trim carries the hub moments of the inflow
    as two more unknowns: the same identity holds through them."""
    from rotorelastic.config.build import case_models

    case = load_case_data({"preset": "model_rotor", "flight": {"inflow": "pitt-peters"}})
    rotor = stability_rotor(case, ShearModel(case.shear))
    params = [StiffnessEntry(3, 5), LockNumber()]
    models = case_models(case)

    @one_blas_thread
    def run():
        tr = trim(rotor, FlightCondition(0.25, 0.08), PropulsiveTrim(build_vehicle(case)),
                  models)
        pt = analyse(rotor, tr, models)
        return pt, trimmed_sensitivity(rotor, pt, params), retrimmed_sensitivity(
            rotor, pt, params)

    pt, got, want = run()
    assert len(pt.trim.variable_names) == 9
    lag = pt.result.index("lag 1")
    for k in range(len(params)):
        scale = abs(got.scales[k])
        within(abs(got.d_damping[k, lag] - want.d_damping[k, lag]) * scale,
               RELATIVE * abs(want.d_damping[k, lag]) * scale + FLOOR, params[k].name)
