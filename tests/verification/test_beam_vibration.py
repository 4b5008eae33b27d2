#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Undamped vibration of a slender cantilever after a step tip load (solid dynamics).

Deck: inputs/examples/cantilever_vibration.dat (L = 1 m, H = 0.05 m, L/H = 20, plane strain,
SVK, nu = 0, E = 1e6 Pa, rho = 1000 kg/m^3, mesh 160 x 2, step dead traction on the free end
from t = 0, SCHEME=TRAPEZOIDAL, DT = T1/30, 10 periods). Derived runs: the same deck static
(*STEADY: w_s) and with SCHEME=EULER over 5 periods.
Reference (Euler-Bernoulli): f1 = 1.875104^2 / (2 pi) sqrt(E I / (rho A L^4)), I = H^3/12,
A = H; static w_EB = P L^3 / (3 E I). Undamped step response: x(t) = w(t) - w_s oscillates
about 0, so the peaks of w are ~2 w_s (higher modes add a few %).
Measured: the period from the up-crossings of x(t) (linear interpolation); the first-mode
amplitude A by projecting x(t) on cos and sin of 2 pi t / T over two periods (windows [0, 2T]
and [8T, 10T]: the drift of the energy ~ A^2); for Euler the amplitude ratio of successive
peaks of x against the backward-Euler amplification (1 + (w dt)^2)^(-T / (2 dt)).
Pass: the trapezoidal run reaches END; its period within 2 % of 1/f1; static w_s within 2 % of
w_EB; every peak of w within 5 % of 2 w_s; first-mode amplitude drift over 10 periods < 1 %;
Euler: the peaks of x decay, each successive ratio within 5 % of the backward-Euler factor.
Run time: about 10 s.
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/cantilever_vibration.dat"
TRANSIENT_CARD = "*TRANSIENT, DT=0.130505, END=39.1515, OUTPUT_EVERY=1000, SCHEME=TRAPEZOIDAL"
EULER_CARD = "*TRANSIENT, DT=0.130505, END=19.57575, OUTPUT_EVERY=1000, SCHEME=EULER"
STATIC_CARD = "*STEADY, LOAD_STEPS=1"
DT = 0.130505                                   # s (as in the deck)
END_TRAPEZOIDAL = 39.1515                       # s, 10 periods (as in the deck)
E, RHO, LENGTH, HEIGHT, TRACTION = 1.0e6, 1000.0, 1.0, 0.05, 0.625   # SI, as in the deck
BETA1 = 1.875104068711961                       # first root of cos b cosh b = -1
PERIOD_RTOL = 0.02
STATIC_RTOL = 0.02
PEAK_RTOL = 0.05                                # peaks vs 2 w_s
DRIFT_TOL = 0.01                                # first-mode amplitude change over 10 periods
EULER_DECAY_RTOL = 0.05
PROJECTION_POINTS = 4001


def euler_bernoulli():
    """(first-mode period [s], static tip deflection [m]) of the deck's beam."""
    inertia, area = HEIGHT ** 3 / 12.0, HEIGHT
    f1 = BETA1 ** 2 / (2.0 * math.pi) * math.sqrt(E * inertia / (RHO * area * LENGTH ** 4))
    return 1.0 / f1, TRACTION * HEIGHT * LENGTH ** 3 / (3.0 * E * inertia)


def tip_history(out):
    """(t, w) of the tip deflection w = -uy [m], with the initial state t = 0, w = 0 first."""
    header, rows = pr.load_history(out)
    t = pr.history_column(header, rows, "time")
    w = -pr.history_column(header, rows, "uy_tip")
    return np.concatenate([[0.0], t]), np.concatenate([[0.0], w])


def upcrossing_period(t, x):
    """Mean period [s] between up-crossings of x through 0 (linear interpolation)."""
    idx = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    if idx.size < 2:
        raise pr.TestFailure("upcrossing_period: fewer than 2 up-crossings")
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    return (tc[-1] - tc[0]) / (tc.size - 1)


def peaks(x):
    """Values of the local maxima of a sampled signal (parabola through the 3 samples)."""
    out = []
    for i in range(1, x.size - 1):
        if x[i] >= x[i - 1] and x[i] > x[i + 1]:
            curv = x[i - 1] - 2.0 * x[i] + x[i + 1]
            out.append(x[i] - (x[i - 1] - x[i + 1]) ** 2 / (8.0 * curv))
    return np.array(out)


def mode_amplitude(t, x, start, period):
    """Amplitude of the component of x at frequency 1/period over [start, start + 2 period]."""
    grid = np.linspace(start, start + 2.0 * period, PROJECTION_POINTS)
    xg = np.interp(grid, t, x)
    omega = 2.0 * math.pi / period
    c = np.trapz(xg * np.cos(omega * grid), grid) / period
    s = np.trapz(xg * np.sin(omega * grid), grid) / period
    return math.hypot(c, s)


def main():
    checks = pr.Checks()
    period_eb, w_eb = euler_bernoulli()
    static = pr.derive_deck(DECK, "static.dat", replace=[(TRANSIENT_CARD, STATIC_CARD)])
    w_s = -pr.run_deck(static, "static")[0]["uy_tip"]
    err = w_s / w_eb - 1.0
    checks.check("static tip deflection within %.0f %% of P L^3 / (3 E I)" % (100 * STATIC_RTOL),
                 abs(err) <= STATIC_RTOL,
                 "w_EB = %.5e m, measured %.5e m (%+.2f %%)" % (w_eb, w_s, 100 * err))

    summary, wall = pr.run_deck(pr.repo_path(DECK), "trapezoidal")
    t, w = tip_history("trapezoidal")
    x = w - w_s
    checks.check("trapezoidal run reached END = 10 T1 = %g s" % END_TRAPEZOIDAL,
                 abs(t[-1] - END_TRAPEZOIDAL) <= 1e-9 * END_TRAPEZOIDAL,
                 "last time %.9g s after %d steps" % (t[-1], t.size - 1))
    period = upcrossing_period(t, x)
    print("trapezoidal: %d steps, %d Newton iterations, %.1f s"
          % (summary["steps"], summary["newton_iterations"], wall))
    err = period / period_eb - 1.0
    checks.check("first-mode period within %.0f %% of Euler-Bernoulli" % (100 * PERIOD_RTOL),
                 abs(err) <= PERIOD_RTOL,
                 "T1 = %.5f s, measured %.5f s (%+.3f %%)" % (period_eb, period, 100 * err))
    pk = peaks(w)
    ratio = pk / (2.0 * w_s)
    print("   peaks / (2 w_s): " + " ".join("%.4f" % r for r in ratio))
    checks.check("%d peaks within %.0f %% of 2 w_s" % (pk.size, 100 * PEAK_RTOL),
                 pk.size >= 9 and np.all(np.abs(ratio - 1.0) <= PEAK_RTOL),
                 "range %.4f .. %.4f" % (ratio.min(), ratio.max()) if pk.size else "no peak")
    a_first = mode_amplitude(t, x, 0.0, period)
    a_last = mode_amplitude(t, x, 8.0 * period, period)
    drift = a_last / a_first - 1.0
    checks.check("first-mode amplitude drift over 10 periods below %.0f %%" % (100 * DRIFT_TOL),
                 abs(drift) < DRIFT_TOL,
                 "A(0-2T) = %.5e m (%.4f w_s), A(8T-10T) = %.5e m, drift %+.3f %%"
                 % (a_first, a_first / w_s, a_last, 100 * drift))

    euler = pr.derive_deck(DECK, "euler.dat", replace=[(TRANSIENT_CARD, EULER_CARD)])
    pr.run_deck(euler, "euler")
    t_e, w_e = tip_history("euler")
    pk_e = peaks(w_e - w_s)
    omega = 2.0 * math.pi / period
    factor = (1.0 + (omega * DT) ** 2) ** (-period / (2.0 * DT))
    decay = pk_e[1:] / pk_e[:-1]
    print("   Euler peaks of x / w_s: " + " ".join("%.4f" % (p / w_s) for p in pk_e))
    print("   Euler decay per period: " + " ".join("%.4f" % d for d in decay)
          + " (backward Euler (1 + (w dt)^2)^(-T/(2 dt)) = %.4f)" % factor)
    checks.check("SCHEME=EULER damps: peaks decay by the backward-Euler factor within %.0f %%"
                 % (100 * EULER_DECAY_RTOL),
                 decay.size >= 3 and np.all(np.abs(decay / factor - 1.0) <= EULER_DECAY_RTOL),
                 "after %d periods the amplitude is %.1f %% of the first peak"
                 % (decay.size, 100 * pk_e[-1] / pk_e[0]) if decay.size else "no peaks")
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
