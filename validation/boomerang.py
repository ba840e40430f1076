"""The parts both models share, written from PHYSICS.md alone: a design file read into foil
elements (section 2), its mass properties and principal axes (section 2), the section law of one
element (section 3, steps 1-7, vectorised over elements with numpy), the throw's initial state
(section 6), the reported angles (section 7) and the arm wake's momentum speed and skew gradient
(section 11).

SI inside; the design files' cm, g and degrees are converted when read.
"""

import math
import tomllib

import numpy as np

# The element properties a design file may give in [defaults], per arm or per element (the most
# specific wins), and their values when nowhere given.
_PROPERTIES = {
    "span_cm": None,
    "chord_cm": None,
    "area_cm2": None,
    "mass_g": None,
    "alpha_s_forward_deg": None,
    "alpha_s_backward_deg": None,
    "stall_deg": None,
    "drag_chordwise": None,
    "drag_spanwise": None,
    "spanwise_lift": 0.4,
    "aero_centre": 0.25,
    "dihedral_deg": 0.0,
    "twist_deg": 0.0,
}


class Design:
    """A design file's foil elements in the aligned plan frame (COM at the origin, x_b and y_b the
    principal axes), its mass properties, and its throw."""

    def __init__(self, path):
        with open(path, "rb") as f:
            data = tomllib.load(f)
        self.name = data.get("name", path)
        self.throw = data.get("throw")
        defaults = data.get("defaults", {})
        rows = []
        for arm in data["arm"]:
            if "elements" not in arm:
                raise ValueError(f"{path}: arm {arm.get('name')} has no element list")
            for el in arm["elements"]:
                props = {}
                for key, fallback in _PROPERTIES.items():
                    for level in (el, arm, defaults):
                        if key in level:
                            props[key] = float(level[key])
                            break
                    else:
                        if fallback is None and key != "area_cm2":
                            raise ValueError(f"{path}: no {key} for an element")
                        props[key] = fallback
                props["x_cm"] = float(el["x_cm"])
                props["y_cm"] = float(el["y_cm"])
                props["span_dir_deg"] = float(el["span_dir_deg"])
                rows.append(props)
        self.count = len(rows)
        col = lambda k: np.array([r[k] for r in rows], dtype=float)  # noqa: E731
        x = col("x_cm") * 1e-2
        y = col("y_cm") * 1e-2
        span = col("span_cm") * 1e-2
        chord = col("chord_cm") * 1e-2
        area = np.array(
            [
                r["area_cm2"] * 1e-4 if r["area_cm2"] is not None else 0.0
                for r in rows
            ]
        )
        given = np.array([r["area_cm2"] is not None for r in rows])
        area = np.where(given, area, span * chord)
        mass = col("mass_g") * 1e-3
        sdir = np.radians(col("span_dir_deg"))
        sx, sy = np.cos(sdir), np.sin(sdir)
        self.span_m = span
        self.chord_m = chord
        self.area_m2 = area
        self.mass_each_kg = mass
        self.alpha_fwd = np.radians(col("alpha_s_forward_deg"))
        self.alpha_bwd = np.radians(col("alpha_s_backward_deg"))
        self.stall = np.radians(col("stall_deg"))
        self.drag_c = col("drag_chordwise")
        self.drag_s = col("drag_spanwise")
        self.k = col("spanwise_lift")
        self.f_ac = col("aero_centre")
        self.dihedral = np.radians(col("dihedral_deg"))
        self.twist = np.radians(col("twist_deg"))
        self._mass_properties(x, y, sx, sy)
        self._axes()

    def _mass_properties(self, x, y, sx, sy):
        """Section 2: M, COM, the in-plane inertia tensor of point masses plus each plate's own,
        the rotation of smallest magnitude that makes it diagonal with I1 <= I2 (none when
        I1 = I2 to 1e-9 relative), I3 = I1 + I2, area, Rg and R."""
        m = self.mass_each_kg
        M = m.sum()
        cx, cy = (m * x).sum() / M, (m * y).sum() / M
        px, py = x - cx, y - cy
        # J = sum m (|r|^2 1 - r r^T) + (m span^2/12) c0 c0^T + (m chord^2/12) s0 s0^T,
        # with c0 = (-sy, sx) the chord direction (z cross s0).
        own_c = m * self.span_m**2 / 12.0  # about the chord axis
        own_s = m * self.chord_m**2 / 12.0  # about the span axis
        jxx = (m * py * py + own_c * sy * sy + own_s * sx * sx).sum()
        jyy = (m * px * px + own_c * sx * sx + own_s * sy * sy).sum()
        jxy = (-m * px * py - own_c * sx * sy + own_s * sx * sy).sum()
        mean = 0.5 * (jxx + jyy)
        half = math.hypot(0.5 * (jxx - jyy), jxy)
        i1, i2 = mean - half, mean + half
        if i2 - i1 <= 1e-9 * i2:
            # Not rotated: the diagonal as it stands (the off-diagonal term is rounding).
            theta = 0.0
            i1, i2 = jxx, jyy
        else:
            # The moment about the in-plane axis at angle t is mean + half cos(2t - phi); the
            # least at 2t = phi +- pi. Of the two, the smaller |t|.
            phi = math.atan2(jxy, 0.5 * (jxx - jyy))
            a, b = 0.5 * (phi + math.pi), 0.5 * (phi - math.pi)
            theta = a if abs(a) <= abs(b) else b
        self.principal_angle_rad = theta
        c, s = math.cos(theta), math.sin(theta)
        # Components on the principal axes e1 = (c, s), e2 = (-s, c).
        self.x = c * px + s * py
        self.y = -s * px + c * py
        self.sx = c * sx + s * sy
        self.sy = -s * sx + c * sy
        self.mass_kg = M
        self.com_m = (cx, cy)
        self.i1, self.i2, self.i3 = i1, i2, i1 + i2
        self.area_total_m2 = self.area_m2.sum()
        self.rg_m = math.sqrt(self.i3 / M)
        ends = [
            np.hypot(self.x + k * 0.5 * self.span_m * self.sx, self.y + k * 0.5 * self.span_m * self.sy)
            for k in (1.0, -1.0)
        ]
        self.radius_m = float(np.maximum(*ends).max())

    def _axes(self):
        """Section 2's element axes in the body plan frame: dihedral tilts the span up and the
        normal inward, twist raises the leading edge; r in the plan, r_ac on the chord line."""
        n = self.count
        s0 = np.stack([self.sx, self.sy, np.zeros(n)], axis=1)
        c0 = np.stack([-self.sy, self.sx, np.zeros(n)], axis=1)  # z cross s0
        z = np.tile([0.0, 0.0, 1.0], (n, 1))
        cd, sd = np.cos(self.dihedral)[:, None], np.sin(self.dihedral)[:, None]
        ct, st = np.cos(self.twist)[:, None], np.sin(self.twist)[:, None]
        self.s_hat = cd * s0 + sd * z
        n1 = cd * z - sd * s0
        self.n_hat = ct * n1 - st * c0
        self.c_hat = ct * c0 + st * n1
        self.r = np.stack([self.x, self.y, np.zeros(n)], axis=1)
        self.r_ac = self.r + ((0.5 - self.f_ac) * self.chord_m)[:, None] * self.c_hat


class Elements:
    """A flat set of foil elements (position, axes, section data) on which loads are evaluated:
    one design's elements, or all of them at N spin phases (section 3)."""

    def __init__(self, design, phases=None):
        d = design
        if phases is None:
            rot = [np.eye(3)]
        else:
            rot = []
            for k in range(phases):
                b = 2.0 * math.pi * k / phases
                c, s = math.cos(b), math.sin(b)
                rot.append(np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]))
        turn = lambda v: np.concatenate([v @ q.T for q in rot])  # noqa: E731
        rep = lambda v: np.tile(v, len(rot))  # noqa: E731
        for name in ("r", "r_ac", "c_hat", "s_hat", "n_hat"):
            setattr(self, name, turn(getattr(d, name)))
        self.area = rep(d.area_m2)
        for name in ("alpha_fwd", "alpha_bwd", "stall", "drag_c", "drag_s", "k"):
            setattr(self, name, rep(getattr(d, name)))
        # Columns, for speed.
        for name in ("r", "r_ac", "c_hat", "s_hat", "n_hat"):
            v = getattr(self, name)
            for i, axis in enumerate("xyz"):
                setattr(self, f"{name}_{axis}", np.ascontiguousarray(v[:, i]))

    def forces(self, ux, uy, uz, rho):
        """Section 3 steps 2-7: each element's force (fx, fy, fz) for its velocity relative to
        the air u (columns, the same frame as the element axes). Elements with U^2 or u_p below
        1e-12 carry no load."""
        nx, ny, nz = self.n_hat_x, self.n_hat_y, self.n_hat_z
        un = ux * nx + uy * ny + uz * nz
        uc = ux * self.c_hat_x + uy * self.c_hat_y + uz * self.c_hat_z
        us = ux * self.s_hat_x + uy * self.s_hat_y + uz * self.s_hat_z
        up = np.sqrt(uc * uc + us * us)
        u2 = ux * ux + uy * uy + uz * uz
        live = (u2 >= 1e-12) & (up >= 1e-12)
        if not live.all():
            up = np.where(live, up, 1.0)
            u2 = np.where(live, u2, 1.0)
        cos_l = uc / up
        sin_l = us / up
        alpha_s = np.where(uc >= 0.0, self.alpha_fwd, self.alpha_bwd)
        alpha = np.arctan2(-un, up) + alpha_s * np.abs(cos_l)
        mag = np.abs(alpha)
        s = self.stall
        saw = np.where(mag <= s, alpha, np.where(mag <= 2.0 * s, np.sign(alpha) * (2.0 * s - mag), 0.0))
        c2, s2 = cos_l * cos_l, sin_l * sin_l
        q = rho * u2 * self.area
        lift = math.pi * q * saw * (c2 + self.k * s2)
        drag = q * (self.drag_c * c2 + self.drag_s * s2)
        speed = np.sqrt(u2)
        hx, hy, hz = ux / speed, uy / speed, uz / speed
        nu = nx * hx + ny * hy + nz * hz
        lx, ly, lz = nx - nu * hx, ny - nu * hy, nz - nu * hz
        ln = np.sqrt(lx * lx + ly * ly + lz * lz)
        ln = np.where(ln > 0.0, ln, 1.0)
        fx = lift * lx / ln - drag * hx
        fy = lift * ly / ln - drag * hy
        fz = lift * lz / ln - drag * hz
        if not live.all():
            fx, fy, fz = (np.where(live, f, 0.0) for f in (fx, fy, fz))
        return fx, fy, fz

    def loads(self, ux, uy, uz, rho):
        """The sums over the elements of f and of r_ac x f."""
        fx, fy, fz = self.forces(ux, uy, uz, rho)
        ax, ay, az = self.r_ac_x, self.r_ac_y, self.r_ac_z
        force = np.array([fx.sum(), fy.sum(), fz.sum()])
        torque = np.array(
            [
                (ay * fz - az * fy).sum(),
                (az * fx - ax * fz).sum(),
                (ax * fy - ay * fx).sum(),
            ]
        )
        return force, torque


# --- Section 6: the throw -------------------------------------------------------------------


def initial_state(throw):
    """Position, velocity, spin axis and spin rate (rad/s) at release, and x_hat."""
    h_t = -math.radians(throw["wind_angle_deg"])
    e = math.radians(throw["aim_deg"])
    phi0 = math.radians(90.0 - throw["layover_deg"])
    a0 = math.radians(throw["incidence_deg"])
    t = np.array([math.cos(h_t) * math.cos(e), math.sin(h_t) * math.cos(e), math.sin(e)])
    x_hat = -t
    ell = np.cross([0.0, 0.0, 1.0], t)
    ell /= np.linalg.norm(ell)
    u = np.cross(t, ell)
    z_hat = math.cos(phi0) * u + math.sin(phi0) * ell
    v = throw["speed_m_s"] * (-math.cos(a0) * x_hat - math.sin(a0) * z_hat)
    x = np.array([0.0, 0.0, throw["height_m"]])
    return x, v, z_hat, 2.0 * math.pi * throw["spin_hz"], x_hat


# --- Sections 1 and 7: the flight frame and the reported angles --------------------------------


def flight_frame(v, z_hat, previous_x=None):
    """x_hat = -normalize(V - (V.z)z), y_hat = z x x_hat; the previous x_hat projected and
    renormalized when the in-plane part of V vanishes (below 1e-9 Vc)."""
    vp = v - v.dot(z_hat) * z_hat
    n = np.linalg.norm(vp)
    if n > 1e-9 * np.linalg.norm(v) or previous_x is None:
        x_hat = -vp / n
    else:
        p = previous_x - previous_x.dot(z_hat) * z_hat
        x_hat = p / np.linalg.norm(p)
    return x_hat, np.cross(z_hat, x_hat)


def angles_deg(v, x_hat, y_hat, z_hat):
    """Stand-up, elevation, direction (not yet unwrapped) and incidence, in degrees."""
    stand = math.degrees(math.atan2(y_hat[2], z_hat[2]))
    elev = math.degrees(math.asin(max(-1.0, min(1.0, x_hat[2]))))
    direction = math.degrees(math.atan2(-x_hat[1], -x_hat[0]))
    vc = np.linalg.norm(v)
    inc = math.degrees(math.asin(max(-1.0, min(1.0, -v.dot(z_hat) / vc))))
    return stand, elev, direction, inc


# --- Section 11: the arm wake ----------------------------------------------------------------

PITT_PETERS = 15.0 * math.pi / 32.0


def sign1(x):
    """sign with sign(0) = 1."""
    return -1.0 if x < 0.0 else 1.0


def momentum_speed(thrust, rho, area, vp, a):
    """The smallest root v >= 0 of v sqrt(V_p^2 + (a + v)^2) = |T|/(2 rho A), by bisection to
    rounding (well within section 11's 1e-12 m/s). g(v) = v sqrt(...) rises from 0; it has a
    local maximum only when a < 0 and a^2 > 8 V_p^2, at v1 = (-3a - sqrt(a^2 - 8V_p^2))/4 (and
    a local minimum at v2 with the + sign): if g(v1) reaches c the smallest root is below v1,
    otherwise above v2."""
    if thrust == 0.0 or rho == 0.0:
        return 0.0
    c = abs(thrust) / (2.0 * rho * area)
    g = lambda v: v * math.sqrt(vp * vp + (a + v) ** 2)  # noqa: E731
    lo, hi = 0.0, math.sqrt(c) + abs(a)
    disc = a * a - 8.0 * vp * vp
    if a < 0.0 and disc > 0.0:
        v1 = (-3.0 * a - math.sqrt(disc)) / 4.0
        v2 = (-3.0 * a + math.sqrt(disc)) / 4.0
        if g(v1) >= c:
            hi = v1
        else:
            lo = v2
    while True:
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi:
            return hi if abs(g(hi) - c) < abs(g(lo) - c) else lo
        if g(mid) < c:
            lo = mid
        else:
            hi = mid


def skew_gradient(vp, a, v):
    """chi = atan2(V_p, a + v) limited to [0, 90 deg], kappa = (15 pi/32) tan(chi/2)."""
    chi = math.atan2(vp, a + v)
    chi = min(max(chi, 0.0), 0.5 * math.pi)
    return chi, PITT_PETERS * math.tan(0.5 * chi)


class Oncoming:
    """Section 11's oncoming air for the COM velocity relative to the air u0 = V - W and the
    spin axis z (both in one frame): u0_n, V_p and the downstream direction d_hat."""

    def __init__(self, u0, z_hat):
        self.un = float(u0.dot(z_hat))
        p = u0 - self.un * z_hat
        self.vp = float(np.linalg.norm(p))
        self.d_hat = -p / self.vp if self.vp >= 1e-9 else np.zeros(3)

    def kappa(self, nu):
        """kappa(nu) with v = |nu|, a = sign(nu) u0_n."""
        return skew_gradient(self.vp, sign1(nu) * self.un, abs(nu))[1]

    def target(self, thrust, rho, area):
        """G: sign(T_n) times the momentum speed for T_n, with a = sign(T_n) u0_n."""
        s = sign1(thrust)
        return s * momentum_speed(thrust, rho, area, self.vp, s * self.un)
