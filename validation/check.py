"""Flies every case the `val_*` tests check with this directory's independent implementations and
compares each number with the test's number and tolerance. The expected numbers are copied from
the tests (each group names its test); a row fails when |ours - test's| > tolerance.

    python3 validation/check.py                  # every group (a few minutes)
    python3 validation/check.py hess inflow      # chosen groups: hess, inflow, rigid, extras

Exits 1 if any row fails. The `extras` group measures the other numbers the tests' comments cite
from an independent implementation (stated to their printed digits) and prints a few section 10
and 11 expectations for reading, without a verdict.
"""

import math
import sys
import time

import numpy as np

from boomerang import PITT_PETERS, Design, initial_state
from hess import Config, Hess, design_path, report
from rigid import Rigid

_designs = {}
failures = []


def design(name):
    if name not in _designs:
        _designs[name] = Design(design_path(name))
    return _designs[name]


def row(case, what, ours, want, tol):
    diff = abs(ours - want)
    ok = diff <= tol
    if not ok:
        failures.append(f"{case}: {what}")
    print(f"  {case:22} {what:22} {ours:20.12f} {want:20.12f} {diff:9.1e} {tol:7.0e}  "
          f"{'ok' if ok else 'FAIL'}")


def claim(case, what, ok, text):
    if not ok:
        failures.append(f"{case}: {what}")
    print(f"  {case:22} {what:22} {text:>41} {'':17}  {'ok' if ok else 'FAIL'}")


def header(title):
    print(f"\n{title}")
    print(f"  {'case':22} {'quantity':22} {'independent':>20} {'test':>20} {'|diff|':>9} {'tol':>7}")


# --- tests/it/flight.rs val_sample_flights_match_the_independent_python_implementation ----------

HESS = [
    ("classic2d", "coarse",
     [17.6551, 2.33, 5.8874, 8.71856, 3.3955, -4.5607, 4.7087, 14.7875, 12.313]),
    ("classic2d", "fine",
     [17.8141, 2.345, 5.8545, 8.56712, 3.0788, -4.8873, 4.8052, 14.5875, 12.744]),
    ("tri3", "coarse",
     [18.641185, 2.33, 4.0276, 5.778553, 0.965287, -2.265477, 1.794589, 13.616740, 28.786200]),
]
HESS_TOL = [1e-4, 5e-3, 1e-4, 1e-5, 1e-4, 1e-4, 1e-4, 1e-4, 1e-3]
HESS_WHAT = ["range", "range time", "greatest height", "flight time", "landing X", "landing Y",
             "catch", "final spin", "least stand-up"]


def check_hess():
    header("Hess, sections 1-9 (tests/it/flight.rs val_sample_flights_...)")
    for name, preset, want in HESS:
        d = design(name)
        r = report(Hess(d, Config(preset)).fly(d.throw))
        ours = [r["range_m"], r["range_t_s"], r["max_height_m"], r["flight_time_s"],
                r["landing_m"][0], r["landing_m"][1], r["catch_m"], r["final_spin_hz"],
                r["min_stand_up_deg"]]
        for what, o, w, tol in zip(HESS_WHAT, ours, want, HESS_TOL):
            row(f"{name} {preset}", what, o, w, tol)


# --- tests/it/inflow.rs val_inflow_three_sample_throws_agree_with_an_independent_implementation --

INFLOW = [
    ("classic2d",
     [(0.5, [0.970211410721, -6.81319398127, 2.6493936435], 42.6518832395, 0.310735138557),
      (1.0, [4.05769418495, -11.464102338, 3.76380629783], 36.4937482954, 0.325206320969),
      (2.0, [10.7220029449, -13.3147830342, 6.45250283336], 37.2585486285, 0.351347132294)],
     6.79204924227, [-0.711485535824, -4.81248231301]),
    ("tri3",
     [(0.5, [1.92379290539, -7.3424701323, 2.50162216548], 46.1777257925, 0.395117405595),
      (1.0, [5.47712499283, -11.9510071923, 3.31705281828], 41.5052285611, 0.425026727202),
      (2.0, [12.3501835519, -13.4310183269, 4.94664935414], 38.8797450149, 0.493847351517)],
     5.48268352881, [8.16364077781, -3.22749364066]),
    ("hex6",
     [(0.5, [1.82835336346, -7.39537544831, 2.4228226888], 43.1072805271, 0.764235277574),
      (1.0, [5.09679631547, -12.2663176534, 3.15321022744], 31.5925518565, 0.880046689919),
      (2.0, [10.8440279293, -15.1967867502, 5.39962336771], 14.3743790607, 1.11517449457)],
     4.11207195368, [8.51387290542, -16.2977095828]),
]
# VAL_TOLERANCES: position (m), stand-up (deg), nu (m/s), flight time (s).
INFLOW_TOL = (1e-9, 1e-8, 1e-9, 1e-9)


def check_inflow():
    header("Hess with the arm wake, sections 1-9 and 11 (tests/it/inflow.rs val_inflow_...)")
    p_tol, a_tol, nu_tol, t_tol = INFLOW_TOL
    for name, points, time_s, landing in INFLOW:
        d = design(name)
        f = Hess(d, Config("coarse", inflow=True)).fly(d.throw)
        for t, pos, stand, nu in points:
            s = f.at(t)
            for k in range(3):
                row(name, f"X[{k}] at {t} s", s[1 + k], pos[k], p_tol)
            row(name, f"stand-up at {t} s", s[6], stand, a_tol)
            solved = next(x[1] for x in f.solves if abs(x[0] - t) < 1e-9)
            row(name, f"nu at {t} s", solved, nu, nu_tol)
        assert f.stop == "landed", f.stop
        last = f.samples[-1]
        row(name, "flight time", last[0], time_s, t_tol)
        row(name, "landing X", last[1], landing[0], p_tol)
        row(name, "landing Y", last[2], landing[1], p_tol)


# --- tests/it/rigid.rs val_rigid_flights_match_the_independent_python_implementation -----------

RIGID = [
    ("classic2d", 0.0, 1.2, False, 1.37088048014308, [2.18904248720266, -18.6638840680473],
     16.5243501206096, [1.19169732597917, -13.8194475744632, 0.984000706140162]),
    ("tri3", 0.0, 1.2, False, 5.33227608400866, [1.99595012940144, 0.188606579340267],
     13.6541750971285, [6.09846234063779, -11.5759966979546, 3.42001483571961]),
    ("hex6", 0.0, 1.2, False, 5.40438202203547, [1.69954674463349, -0.177238452078004],
     13.6529008794428, [6.10004720435429, -11.5626848478477, 3.44561368861323]),
    ("classic2d", 90.0, 1.2, False, 1.36308956433581, [2.07627797423689, -18.5991116978822],
     16.3493904719444, [1.11592376719748, -13.8481598920994, 0.958214706294745]),
    ("classic2d", 0.0, 0.0, False, 0.926933601891402, [0.238971804134746, -13.6906854897143],
     21.0, None),
    ("classic2d", 0.0, 1.2, True, 1.45572103588546, [5.3740472708974, -18.0194756863493],
     None, [2.61571229756258, -13.1448338325725, 1.5629484884903]),
]
RIGID_TOL = 1e-9


def round_inertia(d):
    return (0.5 * d.i3, 0.5 * d.i3, d.i3)


def check_rigid():
    header("Rigid body, section 10, dt 1e-4 s (tests/it/rigid.rs val_rigid_...)")
    for name, beta, rho, rounded, time_s, landing, spin, one_s in RIGID:
        d = design(name)
        case = name + (" I1=I2" if rounded else "") + (f" b0={beta:g}" if beta else "") + \
            (f" rho={rho:g}" if rho != 1.2 else "")
        started = time.time()
        m = Rigid(d, rho=rho, inertia=round_inertia(d) if rounded else None)
        f = m.fly(d.throw, beta)
        assert f.stop == "landed", f.stop
        last = f.samples[-1]
        row(case, "flight time", last[0], time_s, RIGID_TOL)
        row(case, "landing X", last[1], landing[0], RIGID_TOL)
        row(case, "landing Y", last[2], landing[1], RIGID_TOL)
        if spin is not None:
            row(case, "final spin", last[5], spin, RIGID_TOL)
        if one_s is not None:
            s = f.at(1.0)
            for k in range(3):
                row(case, f"X[{k}] at 1 s", s[1 + k], one_s[k], RIGID_TOL)
        print(f"  ({case}: {len(f.samples)} samples, {time.time() - started:.0f} s)")


# --- The other numbers the tests' comments cite -------------------------------------------------


def separation(a, b, t_end):
    """The largest distance between two flights' positions at their common sample times up to
    t_end, and when (as tests/it/rigid.rs `separation`)."""
    times = {round(s[0] * 1e6): s for s in b.samples}
    worst = (0.0, 0.0)
    for s in a.samples:
        if s[0] > t_end + 1e-9:
            continue
        o = times.get(round(s[0] * 1e6))
        if o is None or abs(o[0] - s[0]) >= 1e-9:
            continue
        d = math.dist(s[1:4], o[1:4])
        if d > worst[0]:
            worst = (d, s[0])
    return worst


def converged_hess(d, inflow=False, t_max=1.0):
    return Hess(d, Config("coarse", dt=1e-3, phases=96, rk4=True, inflow=inflow, t_max=t_max)).fly(
        d.throw)


def phase_ripple(d, n=360):
    """At the release state: |F(beta) - mean| / |mean| at body phase 0 (the release attitude)
    and the largest over n phases, for the force and the torque (one phase's loads against
    section 3's mean)."""
    x, v, z, omega, x_hat = initial_state(d.throw)
    y_hat = np.cross(z, x_hat)
    wind = np.array([-d.throw["wind_m_s"], 0.0, 0.0])
    h = Hess(d, Config("coarse", phases=n))
    v_xyz = np.array([v.dot(x_hat), 0.0, v.dot(z)])
    w_xyz = np.array([wind.dot(x_hat), wind.dot(y_hat), wind.dot(z)])
    t = h.table
    rel = v_xyz - w_xyz
    ux = rel[0] + omega * h.spin_x
    uy = rel[1] + omega * h.spin_y
    uz = np.full_like(ux, rel[2])
    fx, fy, fz = t.forces(ux, uy, uz, 1.2)
    m = d.count
    ax, ay, az = t.r_ac_x, t.r_ac_y, t.r_ac_z
    per_f = np.stack([fx, fy, fz], axis=1).reshape(n, m, 3).sum(axis=1)
    per_t = np.stack([ay * fz - az * fy, az * fx - ax * fz, ax * fy - ay * fx],
                     axis=1).reshape(n, m, 3).sum(axis=1)
    out = []
    for per in (per_f, per_t):
        mean = per.mean(axis=0)
        dev = np.linalg.norm(per - mean, axis=1) / np.linalg.norm(mean)
        out.append((float(dev[0]), float(dev.max())))
    return out


def info(what, text):
    print(f"  {what:45} {text}")


def check_extras():
    header("Other numbers cited from the independent implementation (to their printed digits)")
    first_second = {}
    for name, want in (("tri3", 0.097), ("hex6", 0.081)):
        # tests/it/rigid.rs three_bladers_follow_hess_over_the_first_second
        d = design(name)
        rigid = Rigid(d, t_max=1.0).fly(d.throw)
        first_second[name] = rigid
        sep, at = separation(rigid, converged_hess(d), 1.0)
        row(name, f"rigid-Hess RK4 @{at:.2f}s", sep, want, 5e-4)
    d = design("classic2d")
    hess = converged_hess(d)
    # tests/it/rigid.rs classic2d_lays_over_far_faster_than_hess: 3.57 m for I1 = I2 = I3/2.
    rounded = Rigid(d, t_max=1.0, inertia=round_inertia(d)).fly(d.throw)
    sep, at = separation(rounded, hess, 1.0)
    row("classic2d I1=I2", f"rigid-Hess RK4 @{at:.2f}s", sep, 3.57, 0.005)
    # tests/it/rigid.rs rigid_flight_converges_as_the_step_halves: "the independent
    # implementation sees the same" (the test: gaps fall >= 3x a halving; < 3e-6 m at 1e-4 s).
    flights = [Rigid(d, dt=dt, t_max=1.0).fly(d.throw) for dt in (4e-4, 2e-4, 1e-4, 5e-5)]
    gaps = [separation(a, b, 1.0)[0] for a, b in zip(flights, flights[1:])]
    for (dt, g), want in zip(zip((4e-4, 2e-4, 1e-4), gaps), (2.4e-5, 5.9e-6, 1.4e-6)):
        row("classic2d", f"gap dt {dt:g} vs dt/2", g, want, 0.05e-5 if want > 1e-5 else 0.05e-6)
    ratios = [a / b for a, b in zip(gaps, gaps[1:])]
    claim("classic2d", "gap ratios >= 3", min(ratios) >= 3.0, " ".join(f"{r:.2f}" for r in ratios))
    claim("classic2d", "gap at 1e-4 s < 3e-6 m", gaps[2] < 3e-6, f"{gaps[2]:.3e} m")

    print("\n  For reading (section 10 and 11's 'what to expect', and this code's own figures):")
    own = flights[2]
    info("classic2d rigid own inertia vs Hess RK4", "%.3f m at %.2f s" % separation(own, hess, 1.0))
    full = Rigid(d).fly(d.throw)
    info("classic2d rigid flight time", f"{full.samples[-1][0]:.4f} s ({full.stop})")
    for name in ("tri3", "hex6"):
        dn = design(name)
        coarse = Hess(dn, Config("coarse")).fly(dn.throw)
        info(f"{name} rigid vs Hess coarse, first second", "%.4f m at %.2f s"
             % separation(first_second[name], coarse, 1.0))
    for name in ("classic2d", "tri3", "hex6"):
        dn = design(name)
        f = Hess(dn, Config("coarse", inflow=True, t_max=1.0)).fly(dn.throw)
        nus = [abs(x[1]) for x in f.solves]
        info(f"{name} Hess arm wake |nu|, first second", f"{min(nus):.3f} .. {max(nus):.3f} m/s")
    for name in ("classic2d", "tri3", "hex6"):
        dn = design(name)
        f = Hess(dn, Config("coarse", inflow=True)).fly(dn.throw)
        limited = sum(1 for x in f.solves if x[2] >= PITT_PETERS * (1.0 - 1e-12))
        free = [x[3] for x in f.solves if x[0] <= 2.0]
        info(f"{name} Hess arm wake, whole flight", f"kappa at 15pi/32 in {limited} of "
             f"{len(f.solves)} refreshes; without the limit {min(free):.2f} .. {max(free):.2f} "
             "over the first 2 s")
    for name in ("tri3", "classic2d"):
        dn = design(name)
        (f0, fmax), (t0, tmax) = phase_ripple(dn)
        info(f"{name} |one phase - mean|/|mean| at release", f"phase 0: force {f0:.3f}, torque "
             f"{t0:.3f}; largest of 360 phases: force {fmax:.3f}, torque {tmax:.3f}")
    dn = design("tri3")
    hess_in = Hess(dn, Config("coarse", inflow=True, t_max=1.0)).fly(dn.throw)
    rigid_in = Rigid(dn, t_max=1.0, inflow=True).fly(dn.throw)
    hess_plain = Hess(dn, Config("coarse", t_max=1.0)).fly(dn.throw)
    info("tri3 rigid vs Hess coarse, arm wake, 1st s", "%.4f m at %.2f s"
         % separation(rigid_in, hess_in, 1.0))
    info("tri3 rigid vs Hess coarse, no wake, 1st s", "%.4f m at %.2f s"
         % separation(first_second["tri3"], hess_plain, 1.0))
    info("tri3 nu at 1 s: Hess, rigid", f"{hess_in.samples[-1][10]:.4f}, {rigid_in.samples[-1][10]:.4f} m/s")


GROUPS = {"hess": check_hess, "inflow": check_inflow, "rigid": check_rigid, "extras": check_extras}


def main(argv):
    chosen = argv or list(GROUPS)
    for g in chosen:
        if g not in GROUPS:
            sys.exit(f"unknown group {g!r}: choose from {', '.join(GROUPS)}")
    started = time.time()
    for g in chosen:
        t0 = time.time()
        GROUPS[g]()
        print(f"  ({g}: {time.time() - t0:.0f} s)")
    print(f"\n{len(failures)} failed" + (": " + "; ".join(failures) if failures else "")
          + f" ({time.time() - started:.0f} s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
