#!/usr/bin/env python3
"""An independent audit of swarmbench's world, from a results database alone.

It runs experiments with `swarmbench run SPEC --trajectories`, then reads each database
with nothing but Python's standard library and code that shares nothing with core/:

  * re-applies the world's rules (docs/protocol.md section 1) to every stored step, from
    the stored positions, velocities, box sides and proposed moves, and must reproduce
    every stored next position and every stored collision event (robot, kind, box or
    robot, blocked), exactly;
  * resolves every step again with the robots in reversed order: the same outcome;
  * samples every step at 100 points (--full: 1000) along the robot's and the box's true paths
    (the box's reflections unfolded, not split into pieces as the world does) and checks
    that no robot's own move takes it deeper into a box or within r of a box it was
    clear of (so no centre ever enters a box), and that every box a robot comes within
    r of, or ends within r of, has its own event;
  * recomputes TPD, AUTD, clearances and the collision counts per run and per robot and
    compares them with the stored runs, robots and steps rows (1e-9 relative).

    audit_trajectory.py SWARMBENCH WORK_DIR          the stress spec and a sample of the
                                                     paper's problems, every algorithm
    audit_trajectory.py SWARMBENCH WORK_DIR --full   the paper's 25 problems x every
                                                     registered algorithm x 2 runs, and stress
    audit_trajectory.py --db FILE [FILE ...]         databases made with --trajectories

Exit 0 when everything agrees and every kind of event was seen.
"""
import argparse
import math
import multiprocessing
import os
import re
import sqlite3
import subprocess
import sys

REL = 1e-9
SUBSTEPS = 100  # --substeps; --full takes 1000
KINDS = ("box_blocked", "box_swept", "robot", "wall")
HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)


# Geometry, written afresh: axis-aligned squares as (xlo, ylo, xhi, yhi).
def square(c, side):
    h = side / 2.0
    return (c[0] - h, c[1] - h, c[0] + h, c[1] + h)


def point_box(p, b):
    dx = max(b[0] - p[0], 0.0, p[0] - b[2])
    dy = max(b[1] - p[1], 0.0, p[1] - b[3])
    return math.hypot(dx, dy)


def signed_point_box(p, b):
    if b[0] <= p[0] <= b[2] and b[1] <= p[1] <= b[3]:
        return -min(p[0] - b[0], b[2] - p[0], p[1] - b[1], b[3] - p[1])
    return point_box(p, b)


def point_segment(p, a, c):
    ux, uy = c[0] - a[0], c[1] - a[1]
    n2 = ux * ux + uy * uy
    s = 0.0 if n2 == 0 else min(1.0, max(0.0, ((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / n2))
    return math.hypot(p[0] - a[0] - s * ux, p[1] - a[1] - s * uy)


def clip(a, c, b):
    """The part [lo, hi] of segment a-c inside box b, or None."""
    lo, hi = 0.0, 1.0
    for axis in (0, 1):
        d = c[axis] - a[axis]
        if d == 0:
            if a[axis] < b[axis] or a[axis] > b[axis + 2]:
                return None
            continue
        s0, s1 = (b[axis] - a[axis]) / d, (b[axis + 2] - a[axis]) / d
        lo, hi = max(lo, min(s0, s1)), min(hi, max(s0, s1))
        if lo > hi:
            return None
    return lo, hi


def segment_box(a, c, b):
    if clip(a, c, b) is not None:
        return 0.0
    corners = [(b[0], b[1]), (b[2], b[1]), (b[2], b[3]), (b[0], b[3])]
    return min([point_box(a, b), point_box(c, b)] + [point_segment(k, a, c) for k in corners])


def least_signed(a, c, b):
    """The least signed distance to box b along segment a-c."""
    part = clip(a, c, b)
    if part is None:
        return segment_box(a, c, b)
    d = (c[0] - a[0], c[1] - a[1])
    # Inside, minus the depth is the largest of four affine functions of s.
    lines = [(b[0] - a[0], -d[0]), (a[0] - b[2], d[0]), (b[1] - a[1], -d[1]), (a[1] - b[3], d[1])]
    at = lambda s: max(k + s * m for k, m in lines)
    best = min(at(part[0]), at(part[1]))
    for i, (k1, m1) in enumerate(lines):
        for k2, m2 in lines[i + 1:]:
            if m1 != m2:
                s = (k2 - k1) / (m1 - m2)
                if part[0] < s < part[1]:
                    best = min(best, at(s))
    return best


def slope(p, b, d):
    """Sign-carrying rate of change of the signed distance to b as p moves along d."""
    if not (b[0] <= p[0] <= b[2] and b[1] <= p[1] <= b[3]):
        nx, ny = min(max(p[0], b[0]), b[2]), min(max(p[1], b[1]), b[3])
        return (p[0] - nx) * d[0] + (p[1] - ny) * d[1]
    depth = [p[0] - b[0], b[2] - p[0], p[1] - b[1], b[3] - p[1]]
    rate = [-d[0], d[0], -d[1], d[1]]
    near = min(depth)
    return max(r for r, k in zip(rate, depth) if k == near)


def closest_approach(a0, a1, b0, b1):
    return point_segment((0.0, 0.0), (a0[0] - b0[0], a0[1] - b0[1]), (a1[0] - b1[0], a1[1] - b1[1]))


def fold(u, lo, hi):
    """A coordinate moving freely, reflected into [lo, hi]."""
    span = hi - lo
    if span <= 0:
        return lo
    x = (u - lo) % (2 * span)
    return lo + (x if x <= span else 2 * span - x)


def box_at(box, width, s):
    """The box's centre at fraction s of the step: its free motion, reflected."""
    h = box["side"] / 2.0
    return (fold(box["x"] + s * box["vx"], h, width - h), fold(box["y"] + s * box["vy"], h, width - h))


def bounces(box, width):
    """The fractions of the step in (0, 1) at which the box meets a wall."""
    h = box["side"] / 2.0
    lo, hi = h, width - h
    out = set()
    for c, v in ((box["x"], box["vx"]), (box["y"], box["vy"])):
        if v == 0 or hi <= lo:
            continue
        u0, u1 = sorted((c - lo, c + v - lo))
        for k in range(math.floor(u0 / (hi - lo)), math.ceil(u1 / (hi - lo)) + 1):
            s = (lo + k * (hi - lo) - c) / v
            if 0.0 < s < 1.0:
                out.add(s)
    return sorted(out)


def at(p0, p1, s):
    if s == 0.0:
        return p0
    if s == 1.0:
        return p1
    return (p0[0] + s * (p1[0] - p0[0]), p0[1] + s * (p1[1] - p0[1]))


class Sweep:
    """One box over one step: its true path, split where it meets a wall."""

    def __init__(self, box, after, width):
        self.side = box["side"]
        self.before = square((box["x"], box["y"]), self.side)
        self.after = square(after, self.side)
        cuts = bounces(box, width)
        times = [0.0] + cuts + [1.0]
        centres = [(box["x"], box["y"])] + [box_at(box, width, s) for s in cuts] + [after]
        self.pieces = list(zip(times, times[1:], centres, centres[1:]))
        self.reach = math.hypot(box["vx"], box["vy"])  # no point of it moves further in a step

    def relative(self, p0, p1, piece):
        s0, s1, c0, c1 = piece
        a, e = at(p0, p1, s0), at(p0, p1, s1)
        return a, (e[0] - (c1[0] - c0[0]), e[1] - (c1[1] - c0[1])), square(c0, self.side)

    def distance(self, p0, p1):
        return min(segment_box(*self.relative(p0, p1, k)) for k in self.pieces)

    def deepens(self, p0, p1):
        start = signed_point_box(p0, self.before)
        for k in self.pieces:
            a, e, b = self.relative(p0, p1, k)
            if k[0] == 0.0:
                if slope(a, b, (e[0] - a[0], e[1] - a[1])) < 0:
                    return True
            elif least_signed(a, e, b) < start:
                return True
        return False


def resolve(world, now, nxt, order, blocking):
    """The rules of one step with robots taken in `order`; (events, next positions)."""
    r, w = world["r"], world["width"]
    robots = now["robot"]
    pos = {i: (robots[i]["x"], robots[i]["y"]) for i in robots}
    active = [i for i in order if robots[i]["captured"] == 0]
    boxes = sorted(now["box"])
    sweeps = {b: Sweep(now["box"][b], (nxt["box"][b]["x"], nxt["box"][b]["y"]), w) for b in boxes}
    near = lambda i, b, move: point_box(pos[i], sweeps[b].before) - move - sweeps[b].reach <= r + 1e-6
    events, blocked_by, target = set(), set(), dict(pos)
    for i in active:
        to = (robots[i]["to_x"], robots[i]["to_y"])
        if to == pos[i]:
            continue
        move = math.hypot(to[0] - pos[i][0], to[1] - pos[i][1])
        stopped = False
        for b in boxes:
            if not near(i, b, move):
                continue
            s = sweeps[b]
            if (s.distance(pos[i], to) < r) if point_box(pos[i], s.before) >= r else s.deepens(pos[i], to):
                events.add((i, "box_blocked", b, blocking))
                blocked_by.add((i, b))
                stopped = True
        if not stopped and not (r <= to[0] <= w - r and r <= to[1] <= w - r):
            events.add((i, "wall", -1, blocking))
            stopped = True
        if not stopped or not blocking:
            target[i] = to
    while True:
        conflicts = []
        for x in active:
            for y in active:
                if order.index(y) <= order.index(x) or (target[x] == pos[x] and target[y] == pos[y]):
                    continue
                if closest_approach(pos[x], target[x], pos[y], target[y]) < 2 * r:
                    conflicts.append((x, y))
        for x, y in conflicts:
            events.add((min(x, y), "robot", max(x, y), blocking))
        if not blocking or not conflicts:
            break
        for x, y in conflicts:
            target[x], target[y] = pos[x], pos[y]
    for i in active:
        move = math.hypot(target[i][0] - pos[i][0], target[i][1] - pos[i][1])
        for b in boxes:
            if (i, b) in blocked_by or not near(i, b, move):
                continue
            s = sweeps[b]
            reached = point_box(pos[i], s.before) >= r and s.distance(pos[i], target[i]) < r
            if reached or point_box(target[i], s.after) < r:
                events.add((i, "box_swept", b, False))
    return events, target, sweeps


def sampled(world, now, nxt, sweeps, events, blocking, tally):
    """The checks by sub-steps of what was stored: the robots' paths from one frame to
    the next and the boxes' true paths, against the stored events; the failures."""
    r, w = world["r"], world["width"]
    bad = []
    touched = {(e[1], e[3]) for e in events if e[2] in ("box_blocked", "box_swept")}
    for i, rob in now["robot"].items():
        if rob["captured"] != 0:
            continue
        p0, p1 = (rob["x"], rob["y"]), (nxt["robot"][i]["x"], nxt["robot"][i]["y"])
        moved = p0 != p1
        for b, box in now["box"].items():
            s = sweeps[b]
            if point_box(p0, s.before) - math.hypot(p1[0] - p0[0], p1[1] - p0[1]) - s.reach > r + 1e-6:
                continue
            start = signed_point_box(p0, s.before)
            least = min(signed_point_box(at(p0, p1, k / SUBSTEPS), square(box_at(box, w, k / SUBSTEPS), box["side"]))
                        for k in range(1, SUBSTEPS + 1))
            end = point_box(p1, s.after)
            tally["pairs"] += 1
            if moved and blocking:
                tally["moved"] += 1
                if least < min(start, r) - 1e-9:
                    bad.append(f"robot {i} moved {'deeper into' if start < r else 'within r of'} box {b}: "
                               f"signed distance {start:.6g} -> {least:.6g}")
                if start >= 0 and least < 0:
                    bad.append(f"robot {i}'s centre entered box {b}")
            contact = (start >= r and least < r - 1e-9) or end < r
            if contact and (i, b) not in touched:
                bad.append(f"robot {i} touched box {b} without an event")
            tally["contacts"] += 1 if contact else 0
    return bad


def world_of(conn, task):
    q = conn.execute("SELECT c.width, c.speed, c.horizon, c.canonical, c.mode, v.algorithm FROM tasks t "
                     "JOIN conditions c ON c.condition = t.condition JOIN variants v ON v.variant = t.variant "
                     "WHERE t.task_id = ?", (task,)).fetchone()
    radius = float(re.search(r"robot_radius=(\S+)", q[3]).group(1))
    return {"width": q[0], "speed": q[1], "horizon": q[2], "r": radius, "mode": q[4], "algorithm": q[5]}


def frames_of(conn, task):
    frames = {}
    for t, kind, k, x, y, cap, vx, vy, side, heading, delta, to_x, to_y in conn.execute(
            "SELECT t, kind, id, x, y, captured, vx, vy, side, heading, delta, to_x, to_y FROM trajectories "
            "WHERE task_id = ? ORDER BY t, kind, id", (task,)):
        f = frames.setdefault(t, {"robot": {}, "goal": {}, "box": {}})
        f[kind][k] = {"x": x, "y": y, "captured": cap, "vx": vx, "vy": vy, "side": side, "to_x": to_x, "to_y": to_y}
    return [frames[t] for t in sorted(frames)]


def ideal_lengths(world, first):
    w, r, v, horizon = world["width"], world["r"], world["speed"], int(world["horizon"])
    n = len(first["robot"])
    pos = [(first["robot"][i]["x"], first["robot"][i]["y"]) for i in range(n)]
    goal = [[first["goal"][i]["x"], first["goal"][i]["y"]] for i in range(n)]
    vel = [[first["goal"][i]["vx"], first["goal"][i]["vy"]] for i in range(n)]
    done, length = [False] * n, [0.0] * n
    for _ in range(horizon):
        for i in range(n):
            if done[i]:
                continue
            for axis in (0, 1):  # a goal reflects off the walls of [0, W]
                goal[i][axis] += vel[i][axis]
                while goal[i][axis] < 0 or goal[i][axis] > w:
                    goal[i][axis] = -goal[i][axis] if goal[i][axis] < 0 else 2 * w - goal[i][axis]
                    vel[i][axis] = -vel[i][axis]
            dx, dy = goal[i][0] - pos[i][0], goal[i][1] - pos[i][1]
            dist = math.hypot(dx, dy)
            speed = min(v, dist)
            angle = math.atan2(dy, dx) if dist > 0 else 0.0
            new = (pos[i][0] + speed * math.cos(angle), pos[i][1] + speed * math.sin(angle))
            length[i] += math.hypot(new[0] - pos[i][0], new[1] - pos[i][1])
            pos[i] = new
            done[i] = math.hypot(goal[i][0] - new[0], goal[i][1] - new[1]) <= r
        if all(done):
            break
    return length


def metrics(world, frames, events):
    """TPD, AUTD, clearances and counts, as protocol section 5 defines them."""
    r, horizon = world["r"], int(world["horizon"])
    n = len(frames[0]["robot"])
    pos = lambda f, i: (f["robot"][i]["x"], f["robot"][i]["y"])
    length, utd = [0.0] * n, [0.0] * (horizon + 1)
    clear_box = clear_robot = math.inf
    for t, f in enumerate(frames):
        shown = []
        for i in range(n):
            was_active = t == 0 or frames[t - 1]["robot"][i]["captured"] == 0
            if t > 0 and was_active:
                p, q = pos(frames[t - 1], i), pos(f, i)
                length[i] += math.hypot(q[0] - p[0], q[1] - p[1])
            landing = t > 0 and was_active and f["robot"][i]["captured"] == 1
            if f["robot"][i]["captured"] == 1 and not landing:
                continue
            shown.append(i)
            if not landing:
                g = f["goal"][i]
                utd[t] += math.hypot(g["x"] - pos(f, i)[0], g["y"] - pos(f, i)[1])
            for b in f["box"].values():
                clear_box = min(clear_box, signed_point_box(pos(f, i), square((b["x"], b["y"]), b["side"])) - r)
        for a in shown:
            for c in shown:
                if c > a:
                    clear_robot = min(clear_robot, math.dist(pos(f, a), pos(f, c)) - 2 * r)
    ideal = ideal_lengths(world, frames[0])
    per_robot = [dict.fromkeys(KINDS, 0) for _ in range(n)]
    for _, i, kind, other, _ in events:
        per_robot[i][kind] += 1
        if kind == "robot":
            per_robot[other][kind] += 1
    run = {"tpd": sum(abs(length[i] - ideal[i]) for i in range(n)), "autd": sum(utd[1:]) / horizon,
           "min_clearance_obstacle": clear_box, "min_clearance_robot": clear_robot}
    for k in KINDS:
        run["collisions_" + k] = sum(1 for e in events if e[2] == k)
    return run, per_robot, length, ideal, utd


def close(a, b):
    if a is None or b is None:
        return a is b
    if math.isinf(a) or math.isinf(b):
        return a == b
    return math.isclose(a, b, rel_tol=REL, abs_tol=1e-12)


def audit_task(args):
    path, task = args
    conn = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    world = world_of(conn, task)
    frames = frames_of(conn, task)
    blocking = world["algorithm"] != "oracle"  # the ideal pursuer moves in a ghost world
    stored = sorted(conn.execute("SELECT step, robot, kind, other, blocked FROM collisions WHERE task_id = ?",
                                 (task,)).fetchall())
    by_step = {}
    for e in stored:
        by_step.setdefault(e[0], []).append(e)
    bad, found = [], []
    tally = {"steps": 0, "pairs": 0, "moved": 0, "contacts": 0, "reversed": 0}
    for t in range(len(frames) - 1):
        now, nxt = frames[t], frames[t + 1]
        order = sorted(now["robot"])
        events, target, sweeps = resolve(world, now, nxt, order, blocking)
        events_r, target_r, _ = resolve(world, now, nxt, order[::-1], blocking)
        tally["steps"] += 1
        tally["reversed"] += 1
        if events_r != events or target_r != target:
            bad.append(f"step {t + 1}: the rules give another outcome with the robots in reversed order")
        for i in order:
            got = (nxt["robot"][i]["x"], nxt["robot"][i]["y"])
            if got != target[i]:
                bad.append(f"step {t + 1}: robot {i} is stored at {got}, the rules put it at {target[i]}")
        found += [(t + 1, i, kind, other, int(blk)) for i, kind, other, blk in events]
        bad += [f"step {t + 1}: {m}" for m in sampled(world, now, nxt, sweeps, by_step.get(t + 1, []), blocking, tally)]
    found.sort()
    if found != stored:
        extra, missing = sorted(set(stored) - set(found)), sorted(set(found) - set(stored))
        bad.append(f"stored collision events differ from the rules': {len(extra)} not recomputed (first {extra[:3]}),"
                   f" {len(missing)} not stored (first {missing[:3]})")
    run, per_robot, length, ideal, utd = metrics(world, frames, found)
    cols = list(run)
    row = conn.execute(f"SELECT {', '.join(cols)} FROM runs WHERE task_id = ?", (task,)).fetchone()
    bad += [f"runs.{c}: stored {v!r}, recomputed {run[c]!r}" for c, v in zip(cols, row) if not close(v, run[c])]
    for i, pl, ipl, *kinds in conn.execute(
            "SELECT robot, path_length, ideal_path_length, collisions_box_blocked, collisions_box_swept, "
            "collisions_robot, collisions_wall FROM robots WHERE task_id = ? ORDER BY robot", (task,)):
        mine = [length[i], ideal[i]] + [per_robot[i][k] for k in KINDS]
        bad += [f"robots[{i}]: stored {v!r}, recomputed {m!r}" for v, m in zip([pl, ipl] + kinds, mine)
                if not close(v, m)]
    for t, u in conn.execute("SELECT t, utd FROM steps WHERE task_id = ? ORDER BY t", (task,)):
        if not close(u, utd[t]):
            bad.append(f"steps[{t}].utd: stored {u!r}, recomputed {utd[t]!r}")
    kinds = {k: sum(1 for e in found if e[2] == k) for k in KINDS}
    conn.close()
    return task, world, tally, kinds, bad


def use_substeps(n):
    global SUBSTEPS
    SUBSTEPS = n


def audit_db(path, jobs):
    conn = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    tasks = [t for (t,) in conn.execute("SELECT DISTINCT task_id FROM trajectories ORDER BY task_id")]
    conn.close()
    if not tasks:
        print(f"audit: {path} holds no trajectories (run with --trajectories)")
        return 1, {}, set()
    totals = dict.fromkeys(KINDS, 0)
    tally = {"steps": 0, "pairs": 0, "moved": 0, "contacts": 0, "reversed": 0}
    modes, failures = set(), 0
    with multiprocessing.Pool(jobs, initializer=use_substeps, initargs=(SUBSTEPS,)) as pool:
        for task, world, t, kinds, bad in pool.imap(audit_task, [(path, t) for t in tasks], chunksize=4):
            modes.add(world["mode"])
            for k in tally:
                tally[k] += t[k]
            for k in KINDS:
                totals[k] += kinds[k]
            for message in bad[:5]:
                print(f"  task {task} ({world['algorithm']}): {message}")
            failures += 1 if bad else 0
    print(f"audit: {os.path.basename(path)}: {len(tasks)} episodes, {tally['steps']} steps; events "
          + ", ".join(f"{k} {totals[k]}" for k in KINDS))
    print(f"  rules re-applied: next positions and events {'reproduced' if not failures else 'DIFFER'}; "
          f"every step resolved again in reversed robot order ({tally['reversed']} steps)")
    print(f"  {tally['pairs']} robot-box pairs within reach sampled at {SUBSTEPS} sub-steps ({tally['moved']} moved, "
          f"{tally['contacts']} contacts): {'no centre entered a box, none went deeper, every contact has its event' if not failures else str(failures) + ' episodes fail'}")
    return failures, totals, modes


def registered(binary):
    out = subprocess.run([binary, "algorithms"], check=True, capture_output=True, text=True).stdout
    return [m.group(1) for m in re.finditer(r"^(\S+)  \((?:searcher|local policy|ideal pursuer)\)", out, re.M)]


def paper_spec(name, algorithms, runs, modes):
    blocks = "".join(f'\n[[algorithms]]\nname = "{a}"\n' for a in algorithms)
    mode = modes[0] if len(modes) == 1 else "[" + ", ".join(f'"{m}"' for m in modes) + "]"
    mode = mode if mode.startswith("[") else f'"{mode}"'
    return (f'name = "{name}"\ndescription = "the world audit: the paper\'s problems"\nruns = {runs}\n'
            f'master_seed = 1\n\n[world]\npaper_problem = "1..25"\n\n[planner]\nmode = {mode}\n'
            f'budget_per_robot = 80\nscreen_cost = 1\n{blocks}')


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("binary", nargs="?")
    parser.add_argument("work", nargs="?")
    parser.add_argument("--full", action="store_true", help="25 problems x every algorithm x 2 runs")
    parser.add_argument("--db", nargs="+", help="audit these databases instead of running")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--substeps", type=int, help="sub-steps per step of the sampled checks (100; --full: 1000)")
    a = parser.parse_args()
    use_substeps(a.substeps or (1000 if a.full else 100))
    if a.db:
        dbs = a.db
    else:
        if not (a.binary and a.work):
            parser.error("give SWARMBENCH WORK_DIR, or --db FILE")
        os.makedirs(a.work, exist_ok=True)
        algorithms = registered(a.binary)
        specs = [os.path.join(SOURCE, "experiments", "specs", "stress.toml")]
        if a.full:
            text = paper_spec("audit-full", algorithms, 2, ["centralized"])
        else:  # every algorithm on the paper's problems, both modes, one run: a sample
            text = paper_spec("audit-sample", [x for x in algorithms if not x.startswith("pagmo-")] +
                              ["pagmo-sade", "pagmo-cmaes"], 1, ["centralized", "decentralized"])
            text = text.replace('paper_problem = "1..25"', 'paper_problem = [3, 12, 18]')
        spec = os.path.join(a.work, "audit.toml")
        with open(spec, "w") as f:
            f.write(text)
        specs.append(spec)
        dbs = []
        for s in specs:
            db = os.path.join(a.work, os.path.basename(s).replace(".toml", ".db"))
            for suffix in ("", "-wal", "-shm"):
                if os.path.exists(db + suffix):
                    os.remove(db + suffix)
            subprocess.run([a.binary, "run", s, "--db", db, "--trajectories", "--threads", str(a.jobs)], check=True,
                           stdout=subprocess.DEVNULL)
            dbs.append(db)
    failures, seen, modes = 0, dict.fromkeys(KINDS, 0), set()
    for db in dbs:
        f, totals, m = audit_db(db, a.jobs)
        failures += f
        modes |= m
        for k in totals:
            seen[k] += totals[k]
    unseen = [k for k in KINDS if seen[k] == 0] + [m for m in ("centralized", "decentralized") if m not in modes]
    if unseen:
        print(f"audit: no episode has {', '.join(unseen)}: the audit does not cover it")
        failures += len(unseen)
    print(f"audit: {'all agree' if failures == 0 else str(failures) + ' failures'}")
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
