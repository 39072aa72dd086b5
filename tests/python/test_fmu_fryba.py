"""Acceptance 3 of issue 3, the physics through fmpy: a constant force crossing one simply
supported, undamped span (vehicle_model moving_force, track_model direct). Independent reference:
Frýba's closed-form series for the moving force on a simply supported beam (Frýba, Vibration of
Solids and Structures under Moving Loads, 1972, ch. 1):

    w(x, t) = w0 sum_j sin(j pi x / L) [sin(j w t) - (alpha / j) sin(j^2 w1 t)] / (j^2 (j^2 - alpha^2))

with w0 = 2 P L^3 / (pi^4 E I), w = pi v / L, w1 = (pi / L)^2 sqrt(E I / m), alpha = w / w1,
t counted from the force's arrival on the span. The FMU's midspan deflection agrees within 1 %
of the peak while the force is on the span."""

import numpy as np
import pytest
from fmpy import simulate_fmu

P = 5.39e5
E, I, M = 40.52e9, 3.81, 3.4188e4
L = 129.0


def fryba_midspan(t, v, terms=60):
    w0 = 2 * P * L**3 / (np.pi**4 * E * I)
    omega = np.pi * v / L
    omega1 = (np.pi / L) ** 2 * np.sqrt(E * I / M)
    alpha = omega / omega1
    w = np.zeros_like(t)
    for j in range(1, terms + 1):
        shape = np.sin(j * np.pi / 2)
        if shape == 0.0:
            continue
        w += shape * (np.sin(j * omega * t) - alpha / j * np.sin(j**2 * omega1 * t)) / (j**2 * (j**2 - alpha**2))
    return w0 * w


@pytest.mark.parametrize("speed_kmh", [100.0, 220.0])
def test_moving_force_on_a_simple_span_matches_fryba(train_track_bridge_fmu, speed_kmh):
    v = speed_kmh / 3.6
    approach = 10.0
    result = simulate_fmu(
        str(train_track_bridge_fmu),
        start_values={
            "vehicle_model": 1, "track_model": 1, "spans": "129", "continuous": False, "P": P,
            "E_b": E, "I_be": I, "m_be": M, "xi_b": 0.0, "l_be": 5.16, "speed": speed_kmh,
            "approach_length": approach,
        },
        stop_time=(approach + L) / v,
        output_interval=0.01,
        output=["front_x", "deck_w[1]", "contact_force[1]", "train_speed"],
    )
    x = result["front_x"]
    on_span = (x >= 0.0) & (x <= L)
    assert on_span.sum() > 100
    t_on = x[on_span] / v
    reference = fryba_midspan(t_on, v)
    got = result["deck_w[1]"][on_span]
    peak = np.max(np.abs(reference))
    assert peak > 0.1, "the static midspan deflection P L^3 / 48 E I alone is 0.156 m"
    error = np.max(np.abs(got - reference))
    print(f"\nFryba at {speed_kmh} km/h: peak {peak * 1e3:.2f} mm, max deviation {error / peak:.3%} of it")
    assert error <= 0.01 * peak
    # The force is the load, downward positive, while on the span.
    np.testing.assert_allclose(result["contact_force[1]"][on_span], P, rtol=1e-12)
