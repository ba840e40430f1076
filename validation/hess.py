"""Hess's model, written from PHYSICS.md sections 1-9 (and section 11, the arm wake, as an
option) alone: the phase-averaged loads of section 3, the equations of motion of section 4, the
forward Euler of section 5 with its load refresh (or RK4 with loads at every stage), the stops,
samples at every step and the flight's report (section 8).

    python3 validation/hess.py classic2d [--preset coarse|fine] [--inflow] [--rk4 --dt S --phases N]

prints the report and writes nothing.
"""

import argparse
import math
import os
import sys

import numpy as np

from boomerang import (PITT_PETERS, Design, Elements, Oncoming, angles_deg, flight_frame,
                       initial_state)

PRESETS = {"coarse": (0.01, 12, 10), "fine": (0.005, 32, 3)}
HERE = os.path.dirname(os.path.abspath(__file__))


def design_path(name):
    return os.path.join(HERE, "..", "designs", f"{name}.toml")


class Config:
    def __init__(self, preset="coarse", dt=None, phases=None, refresh=None, rk4=False,
                 inflow=False, rho=1.2, g=9.81, t_max=15.0):
        p_dt, p_n, p_r = PRESETS[preset]
        self.dt = dt if dt is not None else p_dt
        self.phases = phases if phases is not None else p_n
        self.refresh = refresh if refresh is not None else p_r
        self.rk4 = rk4
        self.inflow = inflow
        self.rho = rho
        self.g = g
        self.t_max = t_max


class Flight:
    """samples: rows (t, X, Y, Z, Vc, spin_hz, stand_up, elevation, direction, incidence, nu);
    stop: why it stopped; solves: (t, nu, kappa, kappa without chi's limit) at every load
    refresh with the arm wake."""

    COLUMNS = ("t", "X", "Y", "Z", "speed", "spin_hz", "stand_up", "elevation", "direction",
               "incidence", "nu")

    def __init__(self, samples, stop, solves):
        self.samples = samples
        self.stop = stop
        self.solves = solves

    def at(self, t):
        for s in self.samples:
            if abs(s[0] - t) < 1e-9:
                return s
        raise KeyError(t)


class Hess:
    def __init__(self, design, config):
        self.d = design
        self.cfg = config
        self.table = Elements(design, config.phases)
        self.n = config.phases
        # z_hat x r for the phase-rotated positions (z_hat = (0, 0, 1) in xyz).
        self.spin_x = -self.table.r_y
        self.spin_y = self.table.r_x.copy()

    def loads_xyz(self, v_xyz, w_xyz, omega, nu=0.0, kappa=0.0, d_hat=None):
        """Section 3's phase mean, in xyz; with the arm wake, every element's velocity relative
        to the air gains nu (1 + kappa (r.d_hat)/R) z_hat."""
        t = self.table
        rel = v_xyz - w_xyz
        ux = rel[0] + omega * self.spin_x
        uy = rel[1] + omega * self.spin_y
        uz = np.full_like(ux, rel[2])
        if nu != 0.0:
            grad = (t.r_x * d_hat[0] + t.r_y * d_hat[1] + t.r_z * d_hat[2]) / self.d.radius_m
            uz = uz + nu * (1.0 + kappa * grad)
        force, torque = t.loads(ux, uy, uz, self.cfg.rho)
        return force / self.n, torque / self.n

    def solve_inflow(self, v_xyz, w_xyz, omega, nu0):
        """Section 11's fixed point nu = G(nu) at one refresh: h(nu) = nu - G(nu) bracketed by
        stepping out from the previous refresh's nu and closed by bisection until the bracket
        cannot shrink (far inside the 1e-9 m/s asked). Returns nu and the loads at nu."""
        on = Oncoming(v_xyz - w_xyz, np.array([0.0, 0.0, 1.0]))
        area = math.pi * self.d.radius_m**2
        rho = self.cfg.rho

        def loads(nu):
            return self.loads_xyz(v_xyz, w_xyz, omega, nu, on.kappa(nu), on.d_hat)

        def h(nu):
            f, _ = loads(nu)
            return nu - on.target(f[2], rho, area)

        h0 = h(nu0)
        if h0 == 0.0:
            return nu0, loads(nu0), on
        step = 1e-3
        direction = 1.0 if h0 < 0.0 else -1.0
        inner = nu0
        while True:
            outer = nu0 + direction * step
            ho = h(outer)
            if (ho >= 0.0) == (direction > 0.0) or ho == 0.0:
                break
            inner = outer
            step *= 2.0
            if step > 1e3:
                raise RuntimeError("inflow root not bracketed")
        lo, hi = (inner, outer) if direction > 0.0 else (outer, inner)
        # h(lo) < 0 <= h(hi)
        while True:
            mid = 0.5 * (lo + hi)
            if mid <= lo or mid >= hi:
                break
            if h(mid) < 0.0:
                lo = mid
            else:
                hi = mid
        nu = 0.5 * (lo + hi)
        return nu, loads(nu), on

    def fly(self, throw):
        cfg, d = self.cfg, self.d
        x, v, z, omega, x_hat = initial_state(throw)
        wind = np.array([-throw["wind_m_s"], 0.0, 0.0])
        gravity = np.array([0.0, 0.0, -d.mass_kg * cfg.g])
        nu = 0.0
        solves = []
        samples = [self._sample(0.0, x, v, z, omega, x_hat, nu, None)]
        held = None
        step = 0
        stop = None
        while True:
            t = step * cfg.dt
            x_hat, y_hat = flight_frame(v, z, x_hat)
            if cfg.rk4:
                x, v, z, omega = self._rk4(x, v, z, omega, x_hat, wind, gravity)
            else:
                if step % cfg.refresh == 0:
                    v_xyz = np.array([v.dot(x_hat), 0.0, v.dot(z)])
                    w_xyz = np.array([wind.dot(x_hat), wind.dot(y_hat), wind.dot(z)])
                    if cfg.inflow:
                        nu, held, on = self.solve_inflow(v_xyz, w_xyz, omega, nu)
                        # kappa as used, and as it would be without chi's limit to 90 degrees.
                        a = (-1.0 if nu < 0.0 else 1.0) * on.un
                        free = PITT_PETERS * math.tan(0.5 * math.atan2(on.vp, a + abs(nu)))
                        solves.append((t, nu, on.kappa(nu), free))
                    else:
                        held = self.loads_xyz(v_xyz, w_xyz, omega)
                f, tq = held
                force = f[0] * x_hat + f[1] * y_hat + f[2] * z + gravity
                dz = (tq[0] * x_hat + tq[1] * y_hat) / (d.i3 * omega)
                x = x + v * cfg.dt
                v = v + force / d.mass_kg * cfg.dt
                omega = omega + tq[2] / d.i3 * cfg.dt
                z = z + dz * cfg.dt
                z = z / np.linalg.norm(z)
            step += 1
            t = step * cfg.dt
            finite = np.all(np.isfinite(x)) and np.all(np.isfinite(v)) and np.all(np.isfinite(z)) \
                and math.isfinite(omega)
            if not finite:
                stop = "non-finite"
                break
            x_hat, _ = flight_frame(v, z, x_hat)
            s = self._sample(t, x, v, z, omega, x_hat, nu, samples[-1])
            if x[2] <= 0.0:
                samples.append(_landing(samples[-1], s))
                stop = "landed"
                break
            samples.append(s)
            if t >= cfg.t_max - 1e-12:
                stop = "time"
                break
            if omega <= 2.0 * math.pi:
                stop = "spin"
                break
            if np.linalg.norm(v) <= 0.1:
                stop = "speed"
                break
        return Flight(samples, stop, solves)

    def _derivative(self, x, v, z, omega, x_prev, wind, gravity):
        d = self.d
        x_hat, y_hat = flight_frame(v, z, x_prev)
        v_xyz = np.array([v.dot(x_hat), 0.0, v.dot(z)])
        w_xyz = np.array([wind.dot(x_hat), wind.dot(y_hat), wind.dot(z)])
        f, tq = self.loads_xyz(v_xyz, w_xyz, omega)
        force = f[0] * x_hat + f[1] * y_hat + f[2] * z + gravity
        return v, force / d.mass_kg, (tq[0] * x_hat + tq[1] * y_hat) / (d.i3 * omega), tq[2] / d.i3

    def _rk4(self, x, v, z, omega, x_hat, wind, gravity):
        h = self.cfg.dt
        k1 = self._derivative(x, v, z, omega, x_hat, wind, gravity)
        s2 = (x + 0.5 * h * k1[0], v + 0.5 * h * k1[1], z + 0.5 * h * k1[2], omega + 0.5 * h * k1[3])
        k2 = self._derivative(*s2, x_hat, wind, gravity)
        s3 = (x + 0.5 * h * k2[0], v + 0.5 * h * k2[1], z + 0.5 * h * k2[2], omega + 0.5 * h * k2[3])
        k3 = self._derivative(*s3, x_hat, wind, gravity)
        s4 = (x + h * k3[0], v + h * k3[1], z + h * k3[2], omega + h * k3[3])
        k4 = self._derivative(*s4, x_hat, wind, gravity)
        nx = x + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        nv = v + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        nz = z + h / 6.0 * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        nw = omega + h / 6.0 * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3])
        return nx, nv, nz / np.linalg.norm(nz), nw

    def _sample(self, t, x, v, z, omega, x_hat, nu, previous):
        return make_sample(t, x, v, z, omega, x_hat, nu, previous)


def make_sample(t, x, v, z, omega, x_hat, nu, previous):
    """One row of section 7's reported quantities; the direction unwrapped against the
    previous row."""
    y_hat = np.cross(z, x_hat)
    stand, elev, direction, inc = angles_deg(v, x_hat, y_hat, z)
    if previous is not None:
        last = previous[8]
        direction += 360.0 * round((last - direction) / 360.0)
    return (t, float(x[0]), float(x[1]), float(x[2]), float(np.linalg.norm(v)),
            omega / (2.0 * math.pi), stand, elev, direction, inc, nu)


def _landing(above, below):
    """The sample interpolated linearly to Z = 0 between the last step above the ground and the
    first at or below it."""
    f = above[3] / (above[3] - below[3])
    row = tuple(a + f * (b - a) for a, b in zip(above, below))
    return row[:3] + (0.0,) + row[4:]


def report(flight):
    """Section 8's report."""
    s = flight.samples
    dist = [math.hypot(r[1], r[2]) for r in s]
    k = max(range(len(s)), key=lambda i: dist[i])
    catch = None
    for i in range(k + 1, len(s)):
        if 0.5 <= s[i][3] <= 2.5 and (catch is None or dist[i] < catch[0]):
            catch = (dist[i], s[i][0])
    last = s[-1]
    return {
        "range_m": dist[k],
        "range_t_s": s[k][0],
        "max_height_m": max(r[3] for r in s),
        "flight_time_s": last[0],
        "stop": flight.stop,
        "landing_m": (float(last[1]), float(last[2])) if flight.stop == "landed" else None,
        "landing_distance_m": math.hypot(last[1], last[2]),
        "catch_m": catch[0] if catch else None,
        "catch_t_s": catch[1] if catch else None,
        "final_spin_hz": last[5],
        "final_speed_m_s": last[4],
        "min_stand_up_deg": min(r[6] for r in s),
    }


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("design")
    p.add_argument("--preset", default="coarse", choices=PRESETS)
    p.add_argument("--inflow", action="store_true")
    p.add_argument("--rk4", action="store_true")
    p.add_argument("--dt", type=float)
    p.add_argument("--phases", type=int)
    a = p.parse_args(argv)
    d = Design(design_path(a.design))
    cfg = Config(a.preset, dt=a.dt, phases=a.phases, rk4=a.rk4, inflow=a.inflow)
    f = Hess(d, cfg).fly(d.throw)
    for k, val in report(f).items():
        print(f"{k:20} {val}")


if __name__ == "__main__":
    sys.exit(main())
