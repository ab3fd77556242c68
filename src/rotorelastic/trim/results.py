"""Trim results as a labelled xarray Dataset (units in attributes; no file output here)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from rotorelastic.rotor import basis_mode_indices, root_loads
from rotorelastic.trim.solver import INFLOW_NAMES, TrimKind, TrimSolution

_AXES = ("x", "y", "z")


def trim_dataset(solution: TrimSolution, azimuths: int = 72) -> xr.Dataset:
    """Dataset of a trimmed point.

    Parameters
    ----------
    solution : TrimSolution
    azimuths : int
        Points per revolution of the azimuthal results (every 5 deg by default).

    Returns
    -------
    xarray.Dataset
        Coordinates ``azimuth`` (deg), ``mode``, ``dof`` (field name per physical DOF),
        ``axis`` (x, y, z), ``iteration``, ``variable``. Variables carry ``units`` and
        ``long_name`` attributes; global attributes hold the case (kind, mu, C_T/sigma,
        convergence). Nondimensional quantities are by R, Omega and m0 (see
        docs/architecture.md); hub coefficients by rho pi R^2 (Omega R)^2 (R).
    """
    s = solution
    rotor = s.response.rotor
    psi = np.linspace(0.0, 2.0 * np.pi, azimuths, endpoint=False)
    r, rd = s.response.modal(psi)
    state = s.response.state(psi)
    nodal = rotor.beam.nodal_fields(state.q)
    root = root_loads(rotor, s.controls, s.flight, state)
    deg = np.degrees
    inflow = s.inflow
    c = s.hub.coefficients
    hist = np.asarray(s.variable_history)
    hist_deg = hist.copy()
    for j, name in enumerate(s.variable_names):
        if name not in INFLOW_NAMES:
            hist_deg[:, j] = deg(hist[:, j])

    def var(dims, values, units, description):
        return (dims, np.asarray(values, float), {"units": units, "long_name": description})

    data = {
        "collective": var((), deg(s.controls.collective), "degree", "theta_0 at 0.75 R"),
        "cyclic_cosine": var((), deg(s.controls.cosine), "degree", "theta_1c"),
        "cyclic_sine": var((), deg(s.controls.sine), "degree", "theta_1s"),
        "tail_rotor_collective": var((), deg(s.tail_rotor_collective), "degree",
                                     "theta_tr (0 in wind-tunnel trim)"),
        "shaft_tilt": var((), deg(s.shaft_tilt), "degree", "alpha_s, forward (nose down) positive"),
        "lateral_tilt": var((), deg(s.lateral_tilt), "degree",
                            "phi_s, starboard down positive (0 in wind-tunnel trim)"),
        "inflow_induced": var((), inflow.induced, "1", "lambda_0, mean induced inflow by Omega R"),
        "inflow_total": var((), inflow.freestream + inflow.induced, "1",
                            "mu tan(alpha_s) + lambda_0"),
        "inflow_kx": var((), inflow.k_x, "1",
                         "longitudinal gradient k_x (lambda_1c / lambda_0 for Pitt-Peters)"),
        "inflow_ky": var((), inflow.k_y, "1",
                         "lateral gradient k_y (lambda_1s / lambda_0 for Pitt-Peters)"),
        "rotor_advance_ratio": var((), s.flight.advance_ratio, "1", "mu in the disk plane"),
        "thrust_coefficient": var((), c[2], "1", "C_T = C_Z"),
        "ct_sigma_achieved": var((), c[2] / rotor.solidity, "1", "C_T / sigma"),
        "power_coefficient": var((), s.power, "1", "main-rotor shaft power C_P = -C_Mz"),
        "hub_force_coefficient": var(("axis",), c[:3], "1",
                                     "mean hub force on the hub, hub-fixed axes (X aft, Y "
                                     "starboard, Z up), by rho pi R^2 (Omega R)^2"),
        "hub_moment_coefficient": var(("axis",), c[3:], "1",
                                      "mean hub moment about the hub centre, by rho pi R^3 "
                                      "(Omega R)^2"),
        "modal_response": var(("azimuth", "mode"), r, "1", "modal coordinates r"),
        "modal_rate": var(("azimuth", "mode"), rd, "1", "dr / dpsi"),
        "physical_response": var(("azimuth", "dof"), state.q, "1",
                                 "blade DOF q = q0 + Phi r with condensed axial DOF (by R; rad)"),
        "tip_flap": var(("azimuth",), nodal["w"][:, -1], "1", "tip flap deflection w / R"),
        "tip_lag": var(("azimuth",), nodal["v"][:, -1], "1",
                       "tip lead-lag deflection v / R (lead positive)"),
        "tip_torsion": var(("azimuth",), deg(nodal["phi"][:, -1]), "degree",
                           "tip elastic twist, nose up"),
        "root_force": var(("azimuth", "axis"), root.force, "1",
                          "blade on hub, hub-rotating axes, by m0 Omega^2 R^2"),
        "root_moment": var(("azimuth", "axis"), root.moment, "1",
                           "blade on hub about the root, hub-rotating axes, by m0 Omega^2 R^3"),
        "residual_history": var(("iteration",), s.residual_history, "1",
                                "largest trim residual (by weight or thrust) per iteration"),
        "variable_history": var(("iteration", "variable"), hist_deg, "degree",
                                "trim variables per iteration (ct_inflow, cl_inflow, "
                                "cm_inflow: by C_W, -)"),
    }
    if s.kind is TrimKind.PROPULSIVE and s.vehicle_loads is not None:
        v = s.vehicle_loads
        data["tail_rotor_thrust"] = var((), v.tail_rotor.thrust, "1",
                                        "T_tr / (rho pi R^2 (Omega R)^2)")
        data["tail_rotor_power"] = var((), v.tail_rotor.power, "1",
                                       "P_tr / (rho pi R^2 (Omega R)^3)")
        data["fuselage_drag"] = var((), v.fuselage_drag, "1", "D / (rho pi R^2 (Omega R)^2)")
    n_hist = len(s.residual_history)
    coords = {
        "azimuth": ("azimuth", np.degrees(psi), {"units": "degree",
                                                  "long_name": "blade azimuth, 0 over the tail"}),
        "mode": ("mode", np.arange(1, rotor.n_modes + 1),
                 {"units": "1", "long_name": "modal coordinate of the response"}),
        "mode_kind": ("mode", [rotor.modes.kinds[i].value for i in _chosen(rotor)],
                      {"long_name": "kind of the basis mode"}),
        "dof": ("dof", np.arange(state.q.shape[1]),
                {"units": "1", "long_name": "beam degree of freedom"}),
        "dof_field": ("dof", list(rotor.beam.dof_fields),
                      {"long_name": "field of the degree of freedom"}),
        "axis": ("axis", list(_AXES), {"long_name": "hub-fixed axis"}),
        "iteration": ("iteration", np.arange(n_hist),
                      {"units": "1", "long_name": "trim iteration"}),
        "variable": ("variable", list(s.variable_names), {"long_name": "trim variable"}),
    }
    hv = data["variable_history"]
    data["variable_history"] = (hv[0], hv[1][:n_hist], hv[2])
    attrs = {
        "trim": s.kind.value,
        "advance_ratio": s.advance_ratio,
        "ct_sigma_target": s.ct_sigma,
        "converged": int(s.converged),
        "iterations": s.iterations,
        "response_evaluations": s.response_evaluations,
        "time_elements": s.response.solution.mesh.elements,
        "time_order": s.response.solution.mesh.order,
        "n_modes": rotor.n_modes,
        "basis": rotor.basis_description,
        "Conventions": "CF-1.10",
        "frames": "rotorelastic.frames: X_H aft, Y_H starboard, Z_H up; psi = 0 aft",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _chosen(rotor) -> list[int]:
    """Indices of the rotating modes in the basis (matched by shape; modal axial DOF too)."""
    return basis_mode_indices(rotor)
