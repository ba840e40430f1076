"""Compares whole flights: boomsim's `simulate --format json` output against the same throw and
settings flown by this directory's independent implementations, sample by sample.

    boomsim simulate --design tri3 --model rigid --format json > tri3-rigid.json
    python3 validation/paths.py tri3-rigid.json [more.json ...]

For each file it prints the number of samples of each side and the largest differences over the
common samples: position (m), speed (m/s), spin (Hz), the four angles (degrees) and the inflow
(m/s). The design is the file's `design_source` (a built-in name is read from designs/NAME.toml).
Only what the JSON's `config` and `throw` say is used; a setting this implementation does not
know stops the script with its name.
"""

import json
import math
import os
import sys

from boomerang import Design
from hess import Config, Hess, design_path
from rigid import Rigid

KNOWN_CONFIG = {"dt_s", "phases", "refresh", "t_max_s", "integrator", "gravity_m_s2",
                "air_density_kg_m3", "min_range_m", "model", "inflow"}


def fly_like(doc):
    cfg = doc["config"]
    unknown = set(cfg) - KNOWN_CONFIG
    if unknown:
        sys.exit(f"settings this implementation does not know: {', '.join(sorted(unknown))}")
    source = doc["design_source"]
    path = source if os.path.exists(source) else design_path(source)
    d = Design(path)
    t = doc["throw"]
    throw = dict(t)
    throw["layover_deg"] = 90.0 - t["stand_up_deg"]
    inflow = cfg.get("inflow", "none") == "momentum"
    if cfg["model"] == "rigid":
        m = Rigid(d, dt=cfg["dt_s"], rho=cfg["air_density_kg_m3"], g=cfg["gravity_m_s2"],
                  t_max=cfg["t_max_s"], inflow=inflow)
        return m.fly(throw, t.get("release_phase_deg", 0.0))
    c = Config(dt=cfg["dt_s"], phases=cfg["phases"], refresh=cfg["refresh"],
               rk4=cfg["integrator"] == "rk4", inflow=inflow, rho=cfg["air_density_kg_m3"],
               g=cfg["gravity_m_s2"], t_max=cfg["t_max_s"])
    return Hess(d, c).fly(throw)


def compare(path):
    with open(path) as f:
        doc = json.load(f)
    ours = fly_like(doc).samples
    theirs = doc["samples"]
    worst = {k: 0.0 for k in ("position", "speed", "spin", "stand-up", "elevation", "direction",
                              "incidence", "inflow")}
    for a, b in zip(ours, theirs):
        if abs(a[0] - b["t_s"]) > 1e-9:
            sys.exit(f"{path}: sample times part at {a[0]} / {b['t_s']}")
        pairs = {
            "position": math.dist(a[1:4], b["position_m"]),
            "speed": abs(a[4] - b["speed_m_s"]),
            "spin": abs(a[5] - b["spin_hz"]),
            "stand-up": abs(a[6] - b["stand_up_deg"]),
            "elevation": abs(a[7] - b["elevation_deg"]),
            "direction": abs(a[8] - b["direction_deg"]),
            "incidence": abs(a[9] - b["incidence_deg"]),
            "inflow": abs(a[10] - b.get("inflow_m_s", 0.0)),
        }
        for k, v in pairs.items():
            worst[k] = max(worst[k], v)
    print(f"{path}: {len(ours)} samples here, {len(theirs)} there; largest differences:")
    print("  " + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    return len(ours) == len(theirs)


def main(argv):
    if not argv:
        sys.exit(__doc__)
    same = [compare(p) for p in argv]
    return 0 if all(same) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
