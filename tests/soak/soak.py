#!/usr/bin/env python3
"""Soak test: seeded random scenes at the edges of every key's range, RUN, and their outputs checked.

    soak.py run --vibrobox BIN --count N --seed S [--corpus DIR] [--timeout 60] [--work DIR] [--keep]
    soak.py gen --seed S --index I [--out FILE]      # one scene of the stream, to reproduce a failure

Scene I of seed S is drawn by random.Random("S/I") alone, so that any scene can be regenerated
without the ones before it. Each scene's cost is bounded by a rough model of the gas (events per
unit of simulated time, events per ball-ball collision), so that a few hundred run in minutes.

A scene passes when `vibrobox run SCENE --out DIR --quiet` ends within the time limit and
- exits 0, and its data files hold finite positions, velocities and observables, every ball inside
  the cell, no two balls overlapping, no frame past the end of the run; or
- exits 2 with one line naming the key at fault (a refusal; a scene drawn to be refused must
  name the key it was drawn for); or
- exits 1 with one line that is a watchdog stop ("stopped ...") or a resource refusal.
Anything else (a signal, a sanitizer report, an internal error, a time-out, several lines) fails.
The closing line is `soak: N passed, M failed`; the exit status is 1 when any failed.
"""
import argparse
import json
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

# --- the scene keys' limits (scenes/README.md, app/scene.cpp) ---------------------------------

LAWS = ["static", "sawtooth", "biparabolic", "sine", "thermal"]
MOVING = {"sawtooth", "biparabolic", "sine"}
SPACING = 1.001          # the initial lattice (sim/initial_state.cpp)
MAX_BALLS = 1 << 24
MIN_CELL = 1.0 + 1e-6    # the kernel's grid (sim/kernel.cpp)
MAX_CELLS = float(1 << 23)

# What one scene may cost, legitimately.
EVENT_BUDGET = 1e5       # kernel events (collisions, wall hits, cell crossings)
STORED_BALLS = 4e5       # frames x N written to the data file
MAX_FRAMES = 500


def capacity(box):
    """sim::max_balls: a simple cubic lattice of spacing 1.001."""
    n = 1
    for length in box:
        n *= max(0, int(math.floor((length - 1.0) / SPACING)) + 1)
    return min(MAX_BALLS, n)


def v_scale(drive):
    return 4.0 * drive["amplitude"] / drive["period"]


def peak_wall_speed(drive):
    """The fastest the z walls move."""
    b, t, a = drive["amplitude"], drive["period"], drive["asymmetry"]
    law = drive["law"]
    if law == "sawtooth":
        return max(2 * b / (a * t), 2 * b / ((1 - a) * t))
    if law == "biparabolic":
        return 8 * b / t
    if law == "sine":
        return 2 * math.pi * b / t
    return 0.0


# --- a rough model of a cell's cost -------------------------------------------------------------


class Cost:
    """Upper estimates of a cell's kernel events per unit of simulated time and per collision."""

    def __init__(self, box, n, gas, drive, gravity=0.0, tones=0):
        vt = math.sqrt(3 * gas["T_init"])
        v = 3 * vt  # the tails of the initial Gaussian
        v = max(v, 3 * math.sqrt(2 * gravity * (box[2] + 2 * drive["amplitude"])))  # a fall through the cell
        if drive["law"] in MOVING:
            # A ball leaves a wall at up to twice its speed (plus the guard's), and is heated on.
            v = max(v, 3 * (2 * peak_wall_speed(drive) + gas["wall_rest_speed"]) + vt)
        if drive["law"] == "thermal":
            v = max(v, 4 * math.sqrt(3 * max(drive["T0"], drive["T1"])))
        self.v = max(v, 1e-300)
        extent = (box[0], box[1], box[2] + 2 * drive["amplitude"])
        cells = max(MAX_CELLS, 8.0 * n)
        size = max(MIN_CELL, (extent[0] * extent[1] * extent[2] / cells) ** (1 / 3))
        # Per ball and unit speed: cell crossings and wall hits along the three axes.
        self.geometric = 3.0 / size + sum(1.0 / max(length - 1.0, 1e-3) for length in box)
        volume = box[0] * box[1] * box[2]
        phi = min(0.6, n * math.pi / 6 / volume)
        chi = (1 - phi / 2) / (1 - phi) ** 3  # Carnahan-Starling contact value
        self.collision_density = math.sqrt(2) * math.pi * (n / volume) * chi if n > 1 else 0.0
        if gravity:
            # Piled on the floor: as dense as a packing, and hops at the guard's speed.
            self.collision_density = max(self.collision_density, 8.0) if n > 1 else 0.0
            v = max(v, gravity / max(gas["wall_rest_speed"], 1e-300))
            self.v = max(v, 1e-300)
        self.n = n
        # Under g-jitter each wall search sums every tone at each of its safe steps: an event costs
        # about as much as a quarter of the tones' events without (50 us a search at 272 tones).
        self.weight = 1.0 + tones / 4.0

    def events_per_time(self):
        return self.weight * self.n * self.v * (self.geometric + self.collision_density)

    def events_per_collision(self):
        """Kernel events per ball-ball collision (independent of the gas's speed)."""
        if self.collision_density == 0:
            return math.inf
        return self.weight * (1.0 + 2.0 * self.geometric / self.collision_density)

    def time_per_collision(self):
        """Simulated time per ball-ball collision at the initial speed (more as the gas cools)."""
        if self.collision_density == 0:
            return math.inf
        return 2.0 / (self.n * self.v / 3 * self.collision_density)


# --- drawing values -----------------------------------------------------------------------------


def log_uniform(rng, lo, hi):
    return math.exp(rng.uniform(math.log(lo), math.log(hi)))


def pick(rng, *weighted):
    """pick(rng, (w1, f1), (w2, f2), ...): calls one f, chosen with weight w."""
    total = sum(w for w, _ in weighted)
    x = rng.uniform(0, total)
    for w, f in weighted:
        x -= w
        if x <= 0:
            return f()
    return weighted[-1][1]()


def draw_box(rng, huge_ok=True):
    def tiny():
        return [rng.choice([2.0, 2.0, 2.001, 2.002, 2.5, 3.0, 3.003, 4.0]) for _ in range(3)]

    def mixed():
        return [round(log_uniform(rng, 2.0, 100.0), rng.choice([0, 1, 3, 9])) or 2.0 for _ in range(3)]

    def huge():
        return [rng.choice([log_uniform(rng, 100.0, 1e4), 1e4, 20.0, 2.0]) for _ in range(3)]

    def thin():
        axis = rng.randrange(3)
        box = [rng.choice([2.0, 2.001, 3.0]) for _ in range(3)]
        box[axis] = rng.choice([1e4, log_uniform(rng, 50.0, 1e4)])
        return box

    choices = [(35, lambda: [20.0, 20.0, 60.0]), (15, tiny), (25, mixed), (8, thin)]
    if huge_ok:
        choices.append((7, huge))  # slow: the kernel's grid of a huge cell takes a second
    return [min(1e4, max(2.0, x)) for x in pick(rng, *choices)]


def draw_n(rng, cap):
    limit = min(cap, 21299)  # the default cell's capacity: the densest gas a soak scene holds
    if cap > 100000:
        limit = min(limit, 300)  # a huge cell: few balls
    return pick(rng,
                (10, lambda: 1),
                (8, lambda: min(2, limit)),
                (30, lambda: rng.randint(1, min(limit, 50))),
                (25, lambda: int(log_uniform(rng, 1, limit + 0.999))),
                (8, lambda: limit),
                (4, lambda: max(1, limit - 1)),
                (10, lambda: max(1, int(limit * rng.uniform(0.5, 1.0)))))


def draw_restitution(rng):
    return pick(rng,
                (15, lambda: 1.0),
                (10, lambda: 0.01),
                (10, lambda: rng.choice([0.011, 0.05, 0.1, 0.5, 0.7, 0.8, 0.9, 0.99, 0.999999])),
                (20, lambda: log_uniform(rng, 0.01, 1.0)))


def draw_drive(rng, box):
    law = rng.choice(LAWS)
    lz = box[2]
    d = {"law": law}
    d["amplitude"] = pick(rng,
                          (10, lambda: lz / 4),
                          (10, lambda: lz / 4 * (1 - 1e-12)),
                          (10, lambda: lz / 4 * rng.choice([1e-9, 1e-6, 1e-3])),
                          (10, lambda: min(1.0, lz / 4)),
                          (20, lambda: lz / 4 * rng.uniform(1e-3, 1.0)))
    d["period"] = pick(rng,
                       (10, lambda: 1e-3),
                       (10, lambda: 1e4),
                       (10, lambda: 4.0),
                       (30, lambda: log_uniform(rng, 1e-3, 1e4)))
    d["asymmetry"] = pick(rng,
                          (10, lambda: 0.5),
                          (10, lambda: rng.choice([1e-6, 1e-3, 0.01])),
                          (10, lambda: rng.choice([1 - 1e-6, 0.999, 0.99])),
                          (10, lambda: rng.uniform(0.0, 1.0) or 0.5))
    ve2 = v_scale(d) ** 2
    if law == "thermal" or rng.random() < 0.1:
        d["T0"] = ve2 * log_uniform(rng, 1e-3, 1e3)
        d["T1"] = d["T0"] * pick(rng, (10, lambda: 1e-3), (10, lambda: 1e3), (10, lambda: 2.0),
                                 (20, lambda: log_uniform(rng, 1e-3, 1e3)))
    else:
        d["T0"], d["T1"] = ve2, 2 * ve2
    if law == "sine" and rng.random() < 0.5:
        d["tolerance"] = rng.choice([1e-3, 1e-6, 1e-9, 1e-15, 1e-12])
    return d


def draw_gravity(rng, drive, box):
    """A cell's [gravity], or None: g towards either wall at up to a few times the drive's own
    scale V_e^2 / Lz, or through Γ = b ω² / |g| for a moving wall (a bed on the ground at Γ of 1.5
    to 20); and with it, or alone, g-jitter."""
    scale = max(v_scale(drive) ** 2, drive["T0"] if drive["law"] == "thermal" else 0.0) / box[2]
    if rng.random() >= 0.15:
        return {"jitter": draw_jitter(rng, drive, scale)} if rng.random() < 0.05 else None
    if drive["law"] in MOVING and rng.random() < 0.3:
        gravity = {"gamma": log_uniform(rng, 1.5, 20.0)}
    else:
        sign = -1.0 if rng.random() < 0.85 else 1.0
        gravity = {"g": sign * scale * log_uniform(rng, 0.01, 3.0)}
    if rng.random() < 0.3:
        gravity["jitter"] = draw_jitter(rng, drive, scale)
    return gravity


def draw_jitter(rng, drive, scale):
    """[[gravity.jitter]]: one to three entries, tones and random bands, from a thousandth of the
    drive's scale of acceleration to the scale itself, at 0.01 to 10 cycles a period. At most 24
    tones in all: each event costs about 1 + tones/4 times as much, and a gas whose balls no longer
    meet is stopped by the watchdog only after 2^24 events (12 s without jitter on this machine)."""
    period = drive["period"]
    entries = []
    budget = 24
    for _ in range(rng.choice([1, 1, 2, 3])):
        if budget < 1:
            break
        size = scale * log_uniform(rng, 1e-3, 1.0)
        if rng.random() < 0.5:
            e = {"amplitude": size, "frequency": log_uniform(rng, 0.01, 10.0) / period}
            if rng.random() < 0.5:
                e["phase"] = rng.uniform(-10.0, 10.0)
        else:
            lo = log_uniform(rng, 0.01, 5.0) / period
            e = {"rms": size, "band": [lo, lo * log_uniform(rng, 1.01, 20.0)],
                 "tones": min(budget, rng.choice([1, 4, 8, 16]))}
            if rng.random() < 0.5:
                e["seed"] = rng.randrange(2**63)
        budget -= e.get("tones", 1)
        entries.append(e)
    return entries


def jitter_of(gravity):
    """The most a drawn jitter's acceleration reaches: the sum of its amplitudes (0 without)."""
    total = 0.0
    for e in (gravity or {}).get("jitter", []):
        total += e["amplitude"] if "amplitude" in e else e["rms"] * math.sqrt(2.0 * e["tones"])
    return total


def tones_of(gravity):
    """How many tones a drawn jitter sums (0 without)."""
    return sum(e.get("tones", 1) for e in (gravity or {}).get("jitter", []))


def gravity_of(gravity, drive):
    """|g| of a drawn [gravity], and its jitter's reach (0 without)."""
    if not gravity:
        return 0.0
    if "gamma" in gravity:
        return drive["amplitude"] * (2 * math.pi / drive["period"]) ** 2 / gravity["gamma"] + jitter_of(gravity)
    return abs(gravity.get("g", 0.0)) + jitter_of(gravity)


def draw_gas(rng, n, drive, gravity=None):
    ve = v_scale(drive)
    g = {"N": n}
    g["e"] = draw_restitution(rng)
    g["e_wall"] = draw_restitution(rng)
    g["seed"] = rng.choice([0, 1, 2**63 - 1, rng.randrange(2**31), rng.randrange(2**63)])
    g["T_init"] = pick(rng,
                       (30, lambda: ve * ve),
                       (20, lambda: ve * ve * rng.choice([1e-12, 1e-6, 1e6, 1e12])),
                       (5, lambda: rng.choice([1e-30, 1e30, 1e-300 * 1e200])),
                       (20, lambda: ve * ve * log_uniform(rng, 1e-6, 1e6)))
    guarded = drive["law"] in MOVING or (drive["law"] == "static" and gravity)  # gravity or jitter
    moving_inelastic = guarded and g["e_wall"] < 1
    if gravity:
        # Under gravity the guard sets the hops of balls at rest on one another: at a tiny guard
        # they come a million times more often than the cost model allows for (left out here).
        g["wall_rest_speed"] = 1e-3 * ve * pick(rng, (10, lambda: 1.0), (10, lambda: log_uniform(rng, 1.0, 1e3)))
        g["tc"] = 1e-6
        return g
    g["wall_rest_speed"] = pick(rng,
                                (10 if not moving_inelastic else 0, lambda: 0.0),
                                (20, lambda: 1e-3 * ve),
                                (10, lambda: ve * rng.choice([1e-12, 1e-9, 1e-6])),
                                (10, lambda: ve * rng.choice([1.0, 10.0, 1e3])))
    g["tc"] = pick(rng,
                   (20, lambda: 1e-6),
                   (15, lambda: 0.0),
                   (10, lambda: rng.choice([1e-12, 1e-9])),
                   (10, lambda: rng.choice([1.0, 1e3, 1e9]) * drive["period"]))
    return g


# --- a cell's run: bounded by the cost model -----------------------------------------------------


def draw_run(rng, cost, n, drive, budget):
    """The [run] keys of one cell, and what they imply for the frames and the simulated time."""
    r = {}
    rate = cost.events_per_time()
    epc = cost.events_per_collision()
    # The longest the run may last in simulated time within the budget.
    t_budget = budget / rate
    c_cap = max(1, min(2000, 20 * n))
    if n == 1:
        r["time"] = t_budget * log_uniform(rng, 1e-3, 1.0)
        r["sampling"] = "time"
    else:
        r["collisions"] = pick(rng, (10, lambda: 1), (10, lambda: c_cap),
                               (30, lambda: rng.randint(1, c_cap)))
        # Collisions alone when they are cheap enough; else time too (whichever comes first).
        warm_cap = int(min(1000, 10 * n, budget / 4 / epc)) if epc < math.inf else 0
        # A warm-up of a few collisions, the automatic one under a cap its budget holds, or none
        # (the default of a driven cell is "auto", up to 1000 collisions a ball: never left out).
        if warm_cap >= 1 and rng.random() < 0.4:
            r["warmup"] = rng.choice([1, warm_cap, rng.randint(1, warm_cap)])
        elif warm_cap >= n and drive["law"] != "static" and rng.random() < 0.3:
            r["warmup"] = "auto"
            r["warmup_cap"] = rng.randint(1, max(1, warm_cap // n))
        else:
            r["warmup"] = 0
        warm = r["warmup_cap"] * n if r["warmup"] == "auto" else r["warmup"]
        on_collisions = (r["collisions"] + warm) * epc <= budget
        if not on_collisions or rng.random() < 0.5:
            r["time"] = t_budget * log_uniform(rng, 1e-3, 1.0)
        r["sampling"] = "time" if "time" in r and rng.random() < 0.5 else "collisions"
        if rng.random() < 0.1:
            r["until_converged"] = rng.choice([1e-300, 1.0, 3.0, 1e300])
    frames = max(1, min(MAX_FRAMES, int(STORED_BALLS / n)))
    if r["sampling"] == "time":
        k = rng.choice([1, frames, rng.randint(1, frames)])
        # Odd spacings: not a whole fraction of the run, sometimes a hair under the whole run.
        r["snapshot_dt"] = r["time"] / (k + rng.choice([0.0, 0.37, 1e-9, 0.999]))
        if k == 1 and rng.random() < 0.3:
            r["snapshot_dt"] = r["time"]
    else:
        c = r["collisions"]
        least = max(1, -(-c // frames))
        r["snapshot_every"] = rng.choice([c, least, rng.randint(least, c)])
    return r


def simulated_span(run):
    """The most simulated time a run may last, when bounded (None: it runs until its collisions)."""
    return run.get("time")


# --- deliberately refused scenes ------------------------------------------------------------------

# (section, key, value maker): each is just outside the key's range; the refusal must name the key.
def refusals(box, cap):
    lz = box[2]
    return [
        ("gas", "N", lambda rng: cap + 1),
        ("gas", "N", lambda rng: 0),
        ("gas", "e", lambda rng: rng.choice([0.0, 1.0000001, -0.5, math.nan])),
        ("gas", "e_wall", lambda rng: rng.choice([0.0, 1.0 + 1e-12])),
        ("gas", "T_init", lambda rng: rng.choice([0.0, -1.0, math.inf])),
        ("gas", "tc", lambda rng: rng.choice([-1e-300, -math.inf])),
        ("gas", "seed", lambda rng: -1),
        ("drive", "amplitude", lambda rng: rng.choice([lz / 4 * (1 + 1e-9), 0.0, -1.0])),
        ("drive", "period", lambda rng: rng.choice([0.0, -4.0, math.inf])),
        ("drive", "asymmetry", lambda rng: rng.choice([0.0, 1.0])),
        ("drive", "T0", lambda rng: 0.0),
        ("drive", "tolerance", lambda rng: rng.choice([0.0, 1.1e-3])),
        ("drive", "law", lambda rng: "sinus"),
        ("stats", "bins", lambda rng: rng.choice([1, 10001])),
        ("stats", "pdf_bins", lambda rng: rng.choice([1, 65536])),
        ("stats", "phase_bins", lambda rng: rng.choice([-1, 1001])),
        ("stats", "blocks", lambda rng: rng.choice([1, 1001])),
        ("stats", "pdf_vmax", lambda rng: 0.0),
        ("stats", "pdf_z", lambda rng: [0.5 - 1e-9] if rng.random() < 0.5 else [lz - 0.5 + 1e-9]),
        ("stats", "frame", lambda rng: "wall"),
        ("run", "snapshot_every", lambda rng: 0),
        ("run", "warmup", lambda rng: -1),
        ("run", "until_converged", lambda rng: 0.0),
    ]


# --- whole scenes ---------------------------------------------------------------------------------

def applicable(section, table, law, gravity=None):
    """The keys of a cell's table that its law reads (scenes/README.md): a key that does not apply
    is refused, so the scenes write only these; the cost model keeps every drawn value."""
    drop = set()
    if section == "drive":
        if law not in ("sawtooth", "biparabolic"):
            drop.add("asymmetry")
        if law != "thermal":
            drop |= {"T0", "T1"}
        if law != "sine":
            drop.add("tolerance")
    if section == "gas":
        if law == "thermal":
            drop.add("e_wall")
        if law not in MOVING and not (law == "static" and gravity):
            drop.add("wall_rest_speed")
    return {k: v for k, v in table.items() if k not in drop}


def draw_cell(rng, budget, huge_ok=True):
    """One cell: size, gas, drive, run, and its cost model."""
    box = draw_box(rng, huge_ok)
    cap = capacity(box)
    n = draw_n(rng, cap)
    drive = draw_drive(rng, box)
    gravity = draw_gravity(rng, drive, box)
    gas = draw_gas(rng, n, drive, gravity)
    cost = Cost(box, n, gas, drive, gravity_of(gravity, drive), tones_of(gravity))
    run = draw_run(rng, cost, n, drive, budget)
    return {"size": box, "gas": gas, "drive": drive, "run": run, "cost": cost, "gravity": gravity}


def frames_of(run):
    """The snapshots a run takes at most (its collisions or its time over the sampling's step)."""
    if run["sampling"] == "time":
        return run["time"] / run["snapshot_dt"] + 1
    return run["collisions"] / run["snapshot_every"] + 1


def draw_stats(rng, heights, runs, periods, ns):
    """[stats]: its keys apply to every cell (an explicit pdf_z must lie in every one)."""
    st = {}
    lz = min(heights)
    frames = max(frames_of(r) for r in runs)
    # The accumulator keeps 9 sums per bin and snapshot: at most a few million numbers.
    most_bins = max(2, min(10000, int(5e5 / frames)))
    if rng.random() < 0.3 or max(heights) - 1 > most_bins:  # the default, Lz - 1, may be too many
        st["bins"] = rng.choice([2, 3, most_bins, min(most_bins, max(2, int(round(lz - 1)))),
                                 rng.randint(2, most_bins)])
    positions = 10
    if rng.random() < 0.2:
        lo, hi = 0.5, lz - 0.5
        st["pdf_z"] = sorted({lo, hi, rng.uniform(lo, hi), (lo + hi) / 2}) if rng.random() < 0.7 else [lo]
        positions = len(st["pdf_z"])
    if rng.random() < 0.2:
        st["pdf_bins"] = rng.choice([2, 3, 1000, 65535])
        if st["pdf_bins"] == 65535:
            st["pdf_z"] = [rng.uniform(0.5, lz - 0.5)]  # 3 x 5 x 65535 numbers per position
            positions = 1
    if rng.random() < 0.2:
        st["pdf_vmax"] = rng.choice([1e-12, 1e-3, 1e3, 1e12])
    if rng.random() < 0.2:
        st["blocks"] = rng.choice([2, 3, 1000])
    if rng.random() < 0.5:
        st["frame"] = rng.choice(["lab", "cell"])
    # Phase-resolved profiles: one frame per bin and period, so only for runs bounded in time.
    if rng.random() < 0.3 and all(r.get("time") for r in runs):
        per_phase = st.get("bins", max(heights) - 1) + positions * st.get("pdf_bins", 2000)
        most = min(1000, int(2e6 / per_phase))
        for r, t, n in zip(runs, periods, ns):
            per_bin = r["time"] / t + 1  # frames of one bin over the run
            most = min(most, int(2000 / per_bin), int(2e6 / (per_bin * n)))
        if most >= 1:
            st["phase_bins"] = rng.choice([1, most, rng.randint(1, most)])
    return st


def add_pictures(rng, scene, cells, name):
    """Rarely a 64x64 image or a 2-frame 64x64 movie, when running on to its moment is cheap."""
    rate = sum(c["cost"].events_per_time() for c in cells)
    period = cells[0]["drive"]["period"]
    warm = any(c["run"].get("warmup") for c in cells)
    look = lambda: {"size": [64, 64], "camera": rng.choice(["front", "side", "oblique"]),
                    "color": rng.choice(["vz", "speed", "uniform"]), "samples": rng.choice([1, 1, 4])}
    if rng.random() < 0.04:
        im = dict(look(), name=name + "-im")
        if rate * period <= EVENT_BUDGET:
            im["phases"] = rng.choice([["perigee"], ["apogee"], ["perigee", "apogee"]])
        elif not warm:
            span = min([c["run"].get("time", 0.0) for c in cells] + [EVENT_BUDGET / rate])
            im["times"] = [span * rng.uniform(0, 1)]
        else:
            im = None
        if im:
            scene["image"] = [im]
    if rng.random() < 0.02:
        mv = dict(look(), name=name + "-mv", duration=0.2, fps=10, preset="ultrafast",
                  crf=rng.choice([0, 23, 51]))
        if rate * 2 * period <= EVENT_BUDGET and rng.random() < 0.5:
            mv["frames"] = "stroboscopic"
            mv["phase"] = rng.choice([0.0, 0.5, 0.999])
        else:
            mv["time_per_second"] = min(period, EVENT_BUDGET / (rate * 0.2)) * rng.uniform(1e-3, 1.0)
        scene["movie"] = [mv]


def make_scene(seed, index):
    """Scene `index` of the stream `seed`: (its tables, what the soak expects of it)."""
    rng = random.Random(f"{seed}/{index}")
    name = f"soak-{seed}-{index}"
    two = rng.random() < 0.08
    budget = EVENT_BUDGET / (2 if two else 1)
    cells = [draw_cell(rng, budget, huge_ok=not two) for _ in range(2 if two else 1)]
    scene = {"name": name}
    expect = {"refuse": None}
    if two:
        scene["cell"] = []
        for k, c in enumerate(cells):
            t = {"size": c["size"], "label": f"cell {k + 1}"}
            for section in ("gas", "drive", "run"):
                t[section] = applicable(section, c[section], c["drive"]["law"], c["gravity"])
            if c["gravity"]:
                t["gravity"] = c["gravity"]
            scene["cell"].append(t)
        # Keys both cells share go to the scene's own tables (the cells inherit them).
        for section in ("gas", "drive", "run"):
            written = [t[section] for t in scene["cell"]]
            common = {k: v for k, v in written[0].items() if all(k in w and w[k] == v for w in written)}
            if common and rng.random() < 0.7:
                scene[section] = common
                for t in scene["cell"]:
                    for k in common:
                        del t[section][k]
    else:
        c = cells[0]
        scene["cell"] = {"size": c["size"]}
        for section in ("gas", "drive", "run"):
            scene[section] = applicable(section, c[section], c["drive"]["law"], c["gravity"])
        if c["gravity"]:
            scene["gravity"] = c["gravity"]
    runs = [c["run"] for c in cells]
    stats = draw_stats(rng, [c["size"][2] for c in cells], runs, [c["drive"]["period"] for c in cells],
                       [c["gas"]["N"] for c in cells])
    if stats:
        scene["stats"] = stats
    data = {}
    if rng.random() < 0.1:
        data["trajectory"] = False
    if rng.random() < 0.05:
        data["stats"] = False
    if data:
        scene["data"] = data
    if data.get("stats") is False:
        tables = [scene.get("run", {})] + ([t.get("run", {}) for t in scene["cell"]] if two else [])
        for r in tables:
            r.pop("until_converged", None)
    if rng.random() < 0.2:
        scene["checkpoint"] = {"minutes": rng.choice([0.0, 10.0, 1e6]),
                               "every": rng.choice([0, 1, 100, 2**53])}
    if rng.random() < 0.05:  # the scene's own [run] only: it sets the defaults of every cell
        scene.setdefault("run", {})["quality"] = rng.choice(["draft", "paper"])
    add_pictures(rng, scene, cells, name)
    # A few scenes are drawn just outside one key's range: they must be refused, naming it.
    if not two and rng.random() < 0.05:
        section, key, value = rng.choice(refusals(cells[0]["size"], capacity(cells[0]["size"])))
        scene.setdefault(section, {})[key] = value(rng)
        expect["refuse"] = f"{section}.{key}"
    expect["cells"] = [{"size": c["size"], "N": c["gas"]["N"], "run": dict(c["run"])} for c in cells]
    expect["pictures"] = [f"{im['name']}-{p}.png" for im in scene.get("image", []) for p in im.get("phases", [])]
    expect["pictures"] += [f"{im['name']}-t{'%g' % t}.png" for im in scene.get("image", []) for t in im.get("times", [])]
    expect["pictures"] += [f"{mv['name']}.mp4" for mv in scene.get("movie", [])]
    # A scene that makes pictures keeps no trajectory unless it asks (scenes/README.md).
    pictures = bool(scene.get("image")) or bool(scene.get("movie"))
    expect["trajectory"] = scene.get("data", {}).get("trajectory", not pictures)
    expect["stats"] = scene.get("data", {}).get("stats", True)
    return scene, expect


# --- TOML ---------------------------------------------------------------------------------------


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise TypeError(v)


def is_tables(v):
    return isinstance(v, list) and v and all(isinstance(x, dict) for x in v)


def toml_table(lines, header, table, array=False):
    """A table (or one entry of an array of tables) and its sub-tables and arrays of tables."""
    plain = {k: v for k, v in table.items() if not isinstance(v, dict) and not is_tables(v)}
    subs = {k: v for k, v in table.items() if isinstance(v, dict)}
    if array or plain or not subs:
        lines.append(f"[[{header}]]" if array else f"[{header}]")
        lines += [f"{k} = {toml_value(v)}" for k, v in plain.items()]
    for k, v in subs.items():
        toml_table(lines, f"{header}.{k}", v)
    for k, v in table.items():
        if is_tables(v):
            for entry in v:
                toml_table(lines, f"{header}.{k}", entry, array=True)


def scene_toml(scene, expect, comment):
    lines = [f"# {line}" for line in comment.splitlines()]
    lines.append(f"# soak-expect: {json.dumps(expect)}")
    lines.append(f"name = {toml_value(scene['name'])}")
    for key, value in scene.items():
        if key == "name":
            continue
        if isinstance(value, list):
            for t in value:
                lines.append(f"[[{key}]]")
                plain = {k: v for k, v in t.items() if not isinstance(v, dict)}
                lines += [f"{k} = {toml_value(v)}" for k, v in plain.items()]
                for sub, table in t.items():
                    if isinstance(table, dict) and table:
                        toml_table(lines, f"{key}.{sub}", table)
        else:
            toml_table(lines, key, value)
    return "\n".join(lines) + "\n"


def read_expect(path):
    """The expectations a scene file carries (soak-expect), or those of any scene."""
    with open(path) as f:
        for line in f:
            if line.startswith("# soak-expect: "):
                expect = json.loads(line[len("# soak-expect: "):])
                # Written before scenes of pictures kept no trajectory by default: said again
                # from the scene itself.
                import tomllib
                with open(path, "rb") as g:
                    scene = tomllib.load(g)
                pictures = bool(scene.get("image")) or bool(scene.get("movie"))
                expect["trajectory"] = scene.get("data", {}).get("trajectory", not pictures)
                return expect
    return None


# --- running and checking -----------------------------------------------------------------------

# Scene keys, to recognise a refusal naming one (the last component of the dotted key).
KNOWN_KEYS = set("""name size label N e e_wall seed T_init wall_rest_speed tc law amplitude period asymmetry T0 T1 g gamma
tolerance mode collisions time warmup warmup_cap sampling snapshot_every snapshot_dt until_converged quality bins pdf_z
pdf_bins pdf_vmax phase_bins blocks frame trajectory stats every minutes cell image movie phases times camera
projection color color_range samples duration fps frames time_per_second phase crf preset""".split())
REFUSAL = re.compile(r"^vibrobox: (?:--set \S+|\S+?)(?::\d+:\d+)?: (?:unknown key )?([A-Za-z_][\w.]*)(?: = .*?)?[: ].+$")
FORBIDDEN = re.compile(r"Sanitizer|runtime error|std::|logic|overlap|in the past|Assertion|terminate|"
                       r"Segmentation|core dumped|Traceback")


def classify(rc, stderr, expect):
    """None when the outcome is allowed, else why it is not. Also returns a short outcome label."""
    lines = [l for l in stderr.splitlines() if l.strip()]
    bad = [l for l in lines if FORBIDDEN.search(l)]
    if bad:
        return f"exit {rc}, forbidden output: {bad[0][:300]}", "bad"
    if rc < 0:
        return f"killed by signal {-rc}", "signal"
    if expect and expect.get("refuse") and rc != 2:
        return f"exit {rc}, expected a refusal of {expect['refuse']}", "bad"
    if rc == 0:
        odd = [l for l in lines if not l.startswith("vibrobox: ") or l.startswith("vibrobox: error")]
        if odd:
            return f"exit 0 with output: {odd[0][:300]}", "bad"
        return None, "ok"
    lines = [l for l in lines if not l.startswith("vibrobox: warning: ")]
    if len(lines) != 1:
        return f"exit {rc} with {len(lines)} lines: {' | '.join(lines)[:400]}", "bad"
    line = lines[0]
    if rc == 2:
        m = REFUSAL.match(line)
        if not m or m.group(1).split(".")[-1] not in KNOWN_KEYS:
            return f"exit 2 without a key: {line[:300]}", "bad"
        want = expect.get("refuse") if expect else None
        if want and not m.group(1).endswith(want):
            return f"refused {m.group(1)}, expected {want}: {line[:300]}", "bad"
        return None, "refused" if want else "refused-unexpected"
    if rc == 1:
        if line.startswith("vibrobox: error: stopped "):
            return None, "stopped"
        if re.match(r"^vibrobox: error: .*(would need about|would hold about)", line):
            return None, "resources"
        return f"exit 1, not a watchdog stop nor a resource refusal: {line[:300]}", "bad"
    return f"exit {rc}: {line[:300]}", "bad"


def check_data(out_dir, name, expect):
    """Problems in the data files of a run that exited 0 (an empty list when none)."""
    import h5py
    import numpy as np
    problems = []
    cells = expect["cells"]
    keeps = expect["trajectory"] or expect["stats"]
    for k, cell in enumerate(cells):
        stem = name + (f"-cell{k + 1}" if len(cells) > 1 else "")
        path = os.path.join(out_dir, stem + ".h5")
        if not keeps:
            if os.path.exists(path):
                problems.append(f"{stem}.h5 written although data.trajectory = data.stats = false")
            continue
        if not os.path.exists(path):
            problems.append(f"{stem}.h5 missing")
            continue
        with h5py.File(path, "r") as f:
            problems += [f"{stem}: {p}" for p in check_file(f, cell, expect, np)]
    return problems


def check_file(f, cell, expect, np):
    problems = []
    for group in f.get("observables", {}).values():
        v = group["value"][()]
        if not np.all(np.isfinite(v)):
            problems.append(f"non-finite /observables/{group.name}")
    if not expect["trajectory"]:
        return problems
    pos = f["particles/all/position/value"][()]
    vel = f["particles/all/velocity/value"][()]
    times = f["particles/all/position/time"][()]
    if pos.shape[1:] != (cell["N"], 3) or vel.shape != pos.shape:
        return problems + [f"positions {pos.shape}, velocities {vel.shape}, N = {cell['N']}"]
    if not np.all(np.isfinite(pos)) or not np.all(np.isfinite(vel)):
        problems.append("non-finite positions or velocities")
        return problems
    if len(times) > 1 and np.any(np.diff(times) < 0):
        problems.append("frame times go back")
    # No frame past the end of the run (run.time after the warm-up; run.collisions).
    run = cell["run"]
    obs = f["observables"]
    if len(times):
        collisions = obs["collisions"]["value"][()]
        # The warm-up as run: "auto" ends when it ends, /run says after how many collisions.
        warm = int(f["run"].attrs["warmup_collisions"]) if "run" in f else run.get("warmup", 0)
        if run.get("warmup") == "auto" and warm > run["warmup_cap"] * cell["N"]:
            problems.append(f"an automatic warm-up of {warm} collisions, over its cap")
        if run.get("collisions") and collisions[-1] > warm + run["collisions"]:
            problems.append(f"a frame after {collisions[-1]} collisions, the run ends at {warm + run['collisions']}")
        if run.get("time") and run.get("sampling") == "time":
            most = math.floor(run["time"] / run["snapshot_dt"] * (1 + 1e-12)) + 1
            if len(times) > most:
                problems.append(f"{len(times)} frames every {run['snapshot_dt']:g} in a run of {run['time']:g}")
        if run.get("time") and len(times) > 1 and times[-1] - times[0] > run["time"] * (1 + 1e-9):
            problems.append(f"frames span {times[-1] - times[0]:g}, longer than run.time = {run['time']:g}")
    offset = obs["wall_offset"]["value"][()] if "wall_offset" in obs else np.zeros(len(times))
    lx, ly, lz = cell["size"]
    tol = 1e-6
    z = pos[:, :, 2] - offset[:, None]
    for axis, coord, length in (("x", pos[:, :, 0], lx), ("y", pos[:, :, 1], ly), ("z (cell frame)", z, lz)):
        lo, hi = coord.min(initial=0.5), coord.max(initial=0.5)
        if lo < 0.5 - tol or hi > length - 0.5 + tol:
            problems.append(f"a ball outside the cell along {axis}: [{lo!r}, {hi!r}] not in [0.5, {length - 0.5!r}]")
    if cell["N"] > 1:
        worst = min_distance(pos, np)
        if worst < 1 - 1e-6:
            problems.append(f"balls overlap: a centre distance of {worst!r}")
    return problems


def min_distance(pos, np):
    """The smallest centre distance over the stored frames (only pairs closer than 1 looked at)."""
    try:
        from scipy.spatial import cKDTree
    except ImportError:
        cKDTree = None
    worst = math.inf
    for frame in pos:
        if cKDTree is not None:
            pairs = cKDTree(frame).query_pairs(1.0 - 1e-6, output_type="ndarray")
            if len(pairs):
                d = np.linalg.norm(frame[pairs[:, 0]] - frame[pairs[:, 1]], axis=1)
                worst = min(worst, float(d.min()))
            continue
        # numpy cell list: unit cells, each ball against the balls of its own and later cells.
        cells = np.floor(frame).astype(np.int64)
        cells -= cells.min(axis=0)
        dims = cells.max(axis=0) + 1
        key = (cells[:, 0] * dims[1] + cells[:, 1]) * dims[2] + cells[:, 2]
        order = np.argsort(key)
        sk = key[order]
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    shifted = ((cells[:, 0] + dx) * dims[1] + cells[:, 1] + dy) * dims[2] + cells[:, 2] + dz
                    lo = np.searchsorted(sk, shifted, "left")
                    hi = np.searchsorted(sk, shifted, "right")
                    for i in np.nonzero(hi > lo)[0]:
                        js = order[lo[i]:hi[i]]
                        js = js[js > i]
                        if len(js):
                            d = np.linalg.norm(frame[js] - frame[i], axis=1)
                            worst = min(worst, float(d.min()))
    return worst


def run_scene(vibrobox, path, out_dir, timeout):
    """Runs one scene; returns (exit code, stderr, seconds); exit code None on a time-out."""
    start = time.monotonic()
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.Popen([vibrobox, "run", path, "--out", out_dir, "--quiet"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env, start_new_session=True)
    try:
        _, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        _, err = proc.communicate()
        return None, err, time.monotonic() - start
    return proc.returncode, err, time.monotonic() - start


def soak_one(vibrobox, path, work, timeout, expect, keep):
    """Runs and checks one scene: (failure or None, outcome label, seconds)."""
    with open(path) as f:
        text = f.read()
    m = re.search(r'^name = "([^"]+)"', text, re.M)
    name = m.group(1) if m else os.path.splitext(os.path.basename(path))[0]
    out_dir = os.path.join(work, name + ".out")
    shutil.rmtree(out_dir, ignore_errors=True)
    rc, err, seconds = run_scene(vibrobox, path, out_dir, timeout)
    if rc is None:
        return f"no end within {timeout} s (killed)", "timeout", seconds
    why, outcome = classify(rc, err, expect)
    if why is None and rc == 0 and expect:
        problems = check_data(out_dir, name, expect)
        if problems:
            why, outcome = "; ".join(problems)[:600], "bad"
        missing = [p for p in expect.get("pictures", []) if not os.path.exists(os.path.join(out_dir, p))]
        if missing and why is None:
            why, outcome = f"missing outputs: {', '.join(missing)}", "bad"
    if why is None and not keep:
        shutil.rmtree(out_dir, ignore_errors=True)
    return why, outcome, seconds


def corpus_scenes(corpus):
    if not corpus or not os.path.isdir(corpus):
        return []
    return sorted(os.path.join(corpus, n) for n in os.listdir(corpus) if n.endswith(".toml"))


def main_run(args):
    work = args.work or tempfile.mkdtemp(prefix="vibrobox-soak-")
    os.makedirs(work, exist_ok=True)
    passed = failed = 0
    outcomes = {}
    slowest = (0.0, "")
    started = time.monotonic()
    jobs = [(p, None) for p in corpus_scenes(args.corpus)]
    jobs += [(None, i) for i in range(args.first, args.first + args.count)]
    for path, index in jobs:
        if index is not None:
            scene, expect = make_scene(args.seed, index)
            path = os.path.join(work, f"{scene['name']}.toml")
            with open(path, "w") as f:
                f.write(scene_toml(scene, expect, f"soak scene {index} of seed {args.seed}"))
            label = f"seed {args.seed} index {index}"
        else:
            expect = read_expect(path)
            label = "corpus"
        why, outcome, seconds = soak_one(args.vibrobox, path, work, args.timeout, expect, args.keep)
        outcomes[outcome] = outcomes.get(outcome, 0) + 1
        if seconds > slowest[0]:
            slowest = (seconds, path)
        if why is None:
            passed += 1
        else:
            failed += 1
            print(f"soak: FAIL {label}: {path}: {why}", flush=True)
        if args.verbose:
            print(f"soak: {label}: {outcome} in {seconds:.2f} s: {path}", flush=True)
    elapsed = time.monotonic() - started
    summary = ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
    print(f"soak: outcomes: {summary}; {elapsed:.0f} s in all, slowest {slowest[0]:.1f} s ({slowest[1]})")
    print(f"soak: {passed} passed, {failed} failed")
    if not args.work and failed == 0 and not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    elif failed:
        print(f"soak: scenes and outputs of the failures kept in {work}")
    return 1 if failed else 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run", help="generate, run and check scenes")
    r.add_argument("--vibrobox", required=True)
    r.add_argument("--count", type=int, default=int(os.environ.get("SOAK_COUNT", "300")))
    r.add_argument("--seed", type=int, default=1)
    r.add_argument("--first", type=int, default=0, help="index of the first scene (to run a stream in chunks)")
    r.add_argument("--corpus", help="folder of regression scenes run first (tests/data/soak)")
    r.add_argument("--timeout", type=float, default=float(os.environ.get("SOAK_TIMEOUT", "60")))
    r.add_argument("--work", help="scratch folder (default: a new temporary one)")
    r.add_argument("--keep", action="store_true", help="keep every output")
    r.add_argument("--verbose", action="store_true")
    g = sub.add_parser("gen", help="write one scene of a stream")
    g.add_argument("--seed", type=int, required=True)
    g.add_argument("--index", type=int, required=True)
    g.add_argument("--out")
    args = p.parse_args()
    if args.what == "gen":
        scene, expect = make_scene(args.seed, args.index)
        text = scene_toml(scene, expect, f"soak scene {args.index} of seed {args.seed}")
        if args.out:
            with open(args.out, "w") as f:
                f.write(text)
        else:
            sys.stdout.write(text)
        return 0
    return main_run(args)


if __name__ == "__main__":
    sys.exit(main())
