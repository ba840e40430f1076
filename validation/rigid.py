"""The rigid-body model, written from PHYSICS.md section 10 (and section 11's rigid coupling, the
arm wake's lagged inflow, as an option) alone, on the shared pieces of boomerang.py (foil
elements, section law, throw, angles): loads at the instant summed over the elements, Euler's
equations, a unit quaternion, classic RK4 at a fixed step with the quaternion renormalized after
each step, samples every 0.01 s and the last, stops as section 5.

    python3 validation/rigid.py classic2d [--beta DEG] [--rho R] [--round] [--inflow] [--t-max S]
                                          [--raw-stage-rotation]

prints the report (section 8) and the position at 1 s.
"""

import argparse
import math
import sys

import numpy as np

from boomerang import Design, Elements, Oncoming, angles_deg, flight_frame, initial_state
from hess import Flight, _landing, design_path, report


def quaternion_of(m):
    """The unit quaternion (w, x, y, z) of a rotation matrix (columns: body axes in XYZ)."""
    t = m[0, 0] + m[1, 1] + m[2, 2]
    if t > 0.0:
        s = 2.0 * math.sqrt(1.0 + t)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    q = np.array(q)
    return q / np.linalg.norm(q)


def rotation(q):
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


class Rigid:
    """State vector s = (X[3], V[3], q[4], Omega[3], nu)."""

    def __init__(self, design, dt=1e-4, rho=1.2, g=9.81, t_max=15.0, inflow=False,
                 inertia=None, raw_stage_rotation=False):
        self.d = design
        # Section 10 does not say what R(q) is for an RK4 stage's q + h k, which is not unit:
        # R(q/|q|) by default; the unit-quaternion formula applied to q as it stands if asked.
        self.raw_stage_rotation = raw_stage_rotation
        self.dt = dt
        self.rho = rho
        self.g = g
        self.t_max = t_max
        self.inflow = inflow
        self.inertia = np.array(inertia if inertia is not None else (design.i1, design.i2, design.i3))
        self.el = Elements(design)
        self.area = math.pi * design.radius_m**2

    def derivative(self, s, wind):
        e = self.el
        q = s[6:10]
        R = rotation(q if self.raw_stage_rotation else q / math.sqrt(q.dot(q)))
        om = s[10:13]
        nu = s[13]
        b = R.T @ (s[3:6] - wind)  # V - W in body components
        ox, oy, oz = om
        ux = b[0] + (oy * e.r_z - oz * e.r_y)
        uy = b[1] + (oz * e.r_x - ox * e.r_z)
        uz = b[2] + (ox * e.r_y - oy * e.r_x)
        on = None
        if self.inflow:
            # The spin axis R z_b is (0, 0, 1) in body components.
            on = Oncoming(b, np.array([0.0, 0.0, 1.0]))
            kappa = on.kappa(nu)
            grad = (e.r_x * on.d_hat[0] + e.r_y * on.d_hat[1] + e.r_z * on.d_hat[2]) / self.d.radius_m
            uz = uz + nu * (1.0 + kappa * grad)
        force_b, torque_b = e.loads(ux, uy, uz, self.rho)
        ds = np.empty(14)
        ds[0:3] = s[3:6]
        ds[3:6] = R @ force_b / self.d.mass_kg
        ds[5] -= self.g
        w, x, y, z = q
        ds[6] = 0.5 * (-x * ox - y * oy - z * oz)
        ds[7] = 0.5 * (w * ox + y * oz - z * oy)
        ds[8] = 0.5 * (w * oy + z * ox - x * oz)
        ds[9] = 0.5 * (w * oz + x * oy - y * ox)
        inertia = self.inertia
        iom = inertia * om
        gyro = np.array([oy * iom[2] - oz * iom[1], oz * iom[0] - ox * iom[2], ox * iom[1] - oy * iom[0]])
        ds[10:13] = (torque_b - gyro) / inertia
        if self.inflow:
            a = (-1.0 if nu < 0.0 else 1.0) * on.un
            vt = max(0.1, math.sqrt(on.vp**2 + (a + abs(nu)) ** 2))
            tau = 4.0 / (3.0 * math.pi) * self.d.radius_m / vt
            ds[13] = (on.target(force_b[2], self.rho, self.area) - nu) / tau
        else:
            ds[13] = 0.0
        return ds

    def row(self, t, s, x_prev, previous):
        R = rotation(s[6:10])
        z = R[:, 2].copy()
        v = s[3:6]
        x_hat, y_hat = flight_frame(v, z, x_prev)
        stand, elev, direction, inc = angles_deg(v, x_hat, y_hat, z)
        if previous is not None:
            direction += 360.0 * round((previous[8] - direction) / 360.0)
        r = (t, float(s[0]), float(s[1]), float(s[2]), float(np.linalg.norm(v)),
             float(s[12]) / (2.0 * math.pi), stand, elev, direction, inc, float(s[13]))
        return r, x_hat

    def fly(self, throw, release_phase_deg=0.0):
        x, v, z, omega, x_hat = initial_state(throw)
        y_hat = np.cross(z, x_hat)
        b0 = math.radians(release_phase_deg)
        xb = math.cos(b0) * x_hat + math.sin(b0) * y_hat
        yb = -math.sin(b0) * x_hat + math.cos(b0) * y_hat
        s = np.concatenate([x, v, quaternion_of(np.column_stack([xb, yb, z])), [0.0, 0.0, omega], [0.0]])
        wind = np.array([-throw["wind_m_s"], 0.0, 0.0])
        h = self.dt
        every = round(0.01 / h)
        row, xp = self.row(0.0, s, x_hat, None)
        samples = [row]
        step = 0
        stop = None
        while True:
            k1 = self.derivative(s, wind)
            k2 = self.derivative(s + 0.5 * h * k1, wind)
            k3 = self.derivative(s + 0.5 * h * k2, wind)
            k4 = self.derivative(s + h * k3, wind)
            n = s + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            n[6:10] /= np.linalg.norm(n[6:10])
            step += 1
            t = step * h
            if not np.all(np.isfinite(n)):
                stop = "non-finite"
                break
            if n[2] <= 0.0:
                above, _ = self.row(t - h, s, xp, samples[-1])
                below, _ = self.row(t, n, xp, above)
                samples.append(_landing(above, below))
                stop = "landed"
                break
            s = n
            due = step % every == 0
            ended = t >= self.t_max - 1e-12 or s[12] <= 2.0 * math.pi or np.linalg.norm(s[3:6]) <= 0.1
            if due or ended:
                row, xp = self.row(t, s, xp, samples[-1])
                samples.append(row)
            if ended:
                stop = "time" if t >= self.t_max - 1e-12 else ("spin" if s[12] <= 2.0 * math.pi else "speed")
                break
        return Flight(samples, stop, [])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("design")
    p.add_argument("--beta", type=float, default=0.0, help="release phase, degrees")
    p.add_argument("--rho", type=float, default=1.2)
    p.add_argument("--g", type=float, default=9.81)
    p.add_argument("--dt", type=float, default=1e-4)
    p.add_argument("--t-max", type=float, default=15.0)
    p.add_argument("--round", action="store_true", help="I1 = I2 = I3/2")
    p.add_argument("--inflow", action="store_true")
    p.add_argument("--raw-stage-rotation", action="store_true",
                   help="R(q) of an RK4 stage's q + h k as it stands, not of q/|q|")
    a = p.parse_args(argv)
    d = Design(design_path(a.design))
    inertia = (0.5 * d.i3, 0.5 * d.i3, d.i3) if a.round else None
    m = Rigid(d, dt=a.dt, rho=a.rho, g=a.g, t_max=a.t_max, inflow=a.inflow, inertia=inertia,
              raw_stage_rotation=a.raw_stage_rotation)
    f = m.fly(d.throw, a.beta)
    for k, val in report(f).items():
        print(f"{k:20} {val}")
    try:
        print("at 1 s", f.at(1.0)[1:4])
    except KeyError:
        pass


if __name__ == "__main__":
    sys.exit(main())
