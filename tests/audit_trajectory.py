#!/usr/bin/env python3
"""An independent audit of swarmbench episodes from their trajectory CSV alone.

For each episode it runs `swarmbench simulate --trajectory`, then recomputes from the
CSV, with code that shares nothing with core/: path lengths and the ideal pursuer
(hence TPD), UTD(t) and AUTD, the minimum clearances, and every collision by kind, by
re-applying the world's swept rules (docs/protocol.md section 1) to the recorded
positions, decisions and boxes, which must also reproduce every recorded next
position. It compares them with what `simulate` printed (round-trip precision) and
with the CSV's collision rows. Exit 0 when all agree to 1e-9 relative.

    audit_trajectory.py SWARMBENCH_BINARY WORK_DIR
"""
import csv
import math
import os
import subprocess
import sys

EPISODES = [  # (algorithm, problem, run): every registered algorithm
    ("hbmo-tabu", 7, 1), ("hbmo", 8, 2), ("aco", 9, 3), ("aco-tabu", 12, 4), ("pso", 13, 5),
    ("pso-tabu", 4, 1), ("es", 5, 2), ("es-tabu", 14, 3), ("random", 3, 4), ("random-tabu", 10, 5),
    ("greedy", 15, 1), ("oracle", 6, 2), ("orca", 11, 3), ("random", 23, 5),  # the last one meets a wall
]
REL = 1e-9


def number(text):
    return float(text) if text != "" else None


def read_csv(path):
    with open(path, newline="") as f:
        header = f.readline()
        assert header.startswith("# swarmbench trajectory:"), header
        config = dict(item.split("=") for item in header.split(":", 1)[1].split())
        rows = list(csv.DictReader(f))
    world = {k: float(v) for k, v in config.items()}
    frames, collisions = {}, []
    for row in rows:
        t, kind, i = int(row["t"]), row["kind"], int(row["id"])
        if kind == "collision":
            collisions.append((t, i, row["event"], int(row["other"])))
            continue
        frame = frames.setdefault(t, {"robot": {}, "goal": {}, "box": {}})
        frame[kind][i] = {k: number(v) if k not in ("kind", "event") else v for k, v in row.items()}
    return world, [frames[t] for t in sorted(frames)], collisions


# Geometry, written afresh: axis-aligned squares as (xlo, ylo, xhi, yhi).
def square(x, y, side):
    h = side / 2.0
    return (x - h, y - h, x + h, y + h)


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


def segment_meets_box(a, c, b):
    lo, hi = 0.0, 1.0
    for axis in (0, 1):
        d = c[axis] - a[axis]
        if d == 0:
            if a[axis] < b[axis] or a[axis] > b[axis + 2]:
                return False
            continue
        s0, s1 = (b[axis] - a[axis]) / d, (b[axis + 2] - a[axis]) / d
        lo, hi = max(lo, min(s0, s1)), min(hi, max(s0, s1))
        if lo > hi:
            return False
    return True


def segment_box(a, c, b):
    if segment_meets_box(a, c, b):
        return 0.0
    corners = [(b[0], b[1]), (b[2], b[1]), (b[2], b[3]), (b[0], b[3])]
    return min([point_box(a, b), point_box(c, b)] + [point_segment(k, a, c) for k in corners])


def swept_box(p0, p1, before, after):
    """The point's path relative to a box translating from `before` to `after`."""
    shift = (after[0] - before[0], after[1] - before[1])
    return segment_box(p0, (p1[0] - shift[0], p1[1] - shift[1]), before)


def closest_approach(a0, a1, b0, b1):
    return point_segment((0.0, 0.0), (a0[0] - b0[0], a0[1] - b0[1]), (a1[0] - b1[0], a1[1] - b1[1]))


def reflect(pos, vel, lo, hi):
    pos, vel = list(pos), list(vel)
    for axis in (0, 1):
        pos[axis] += vel[axis]
        while pos[axis] < lo or pos[axis] > hi:
            pos[axis] = 2 * lo - pos[axis] if pos[axis] < lo else 2 * hi - pos[axis]
            vel[axis] = -vel[axis]
    return tuple(pos), tuple(vel)


def ideal_lengths(world, first):
    w, r, v, horizon = world["width"], world["robot_radius"], world["speed"], int(world["horizon"])
    n = len(first["robot"])
    pos = [(first["robot"][i]["x"], first["robot"][i]["y"]) for i in range(n)]
    goal = [(first["goal"][i]["x"], first["goal"][i]["y"]) for i in range(n)]
    vel = [(first["goal"][i]["vx"], first["goal"][i]["vy"]) for i in range(n)]
    done, length = [False] * n, [0.0] * n
    for _ in range(horizon):
        for i in range(n):
            if done[i]:
                continue
            goal[i], vel[i] = reflect(goal[i], vel[i], 0.0, w)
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


def step_collisions(world, now, nxt, t, blocking):
    """Re-applies the world's rules to one step; returns (collisions, next positions)."""
    w, r = world["width"], world["robot_radius"]
    robots = now["robot"]
    n = len(robots)
    at = {i: (robots[i]["x"], robots[i]["y"]) for i in range(n)}
    active = [i for i in range(n) if robots[i]["captured"] == 0]
    before = {b: square(now["box"][b]["x"], now["box"][b]["y"], now["box"][b]["side"]) for b in now["box"]}
    after = {b: square(nxt["box"][b]["x"], nxt["box"][b]["y"], nxt["box"][b]["side"]) for b in nxt["box"]}
    out, hit, target = [], set(), dict(at)
    for i in active:
        to = (robots[i]["to_x"], robots[i]["to_y"])
        if to == at[i]:
            continue
        stopped = False
        for b in sorted(before):
            if point_box(at[i], before[b]) >= r and swept_box(at[i], to, before[b], after[b]) < r:
                out.append((t + 1, i, "box_blocked", b))
                hit.add(i)
                stopped = True
                break
        if not stopped and not (r <= to[0] <= w - r and r <= to[1] <= w - r):
            out.append((t + 1, i, "wall", -1))
            stopped = True
        if not stopped or not blocking:
            target[i] = to
    counted, changed = set(), True
    while changed:
        changed = False
        for x in active:
            for y in active:
                if y <= x or (target[x] == at[x] and target[y] == at[y]):
                    continue
                if closest_approach(at[x], target[x], at[y], target[y]) >= 2 * r:
                    continue
                if (x, y) not in counted:
                    out.append((t + 1, x, "robot", y))
                    counted.add((x, y))
                if blocking:
                    target[x], target[y], changed = at[x], at[y], True
    for i in active:
        if i in hit:
            continue
        for b in sorted(before):
            reached = point_box(at[i], before[b]) >= r and swept_box(at[i], target[i], before[b], after[b]) < r
            if reached or point_box(target[i], after[b]) < r:
                out.append((t + 1, i, "box_swept", b))
                break
    return out, target


def audit(world, frames, collisions, blocking):
    r, horizon = world["robot_radius"], int(world["horizon"])
    n = len(frames[0]["robot"])
    pos = lambda f, i: (f["robot"][i]["x"], f["robot"][i]["y"])
    length = [0.0] * n
    utd = [0.0] * (horizon + 1)
    clear_box = clear_robot = math.inf
    found = []
    for t, f in enumerate(frames):
        shown = []
        for i in range(n):
            cap = f["robot"][i]["captured"]
            was_active = t == 0 or frames[t - 1]["robot"][i]["captured"] == 0
            if t > 0 and was_active:
                p, q = pos(frames[t - 1], i), pos(f, i)
                length[i] += math.hypot(q[0] - p[0], q[1] - p[1])
            landing = t > 0 and was_active and cap == 1
            if cap == 1 and not landing:
                continue
            shown.append(i)
            if not landing:
                g = (f["goal"][i]["x"], f["goal"][i]["y"])
                utd[t] += math.hypot(g[0] - pos(f, i)[0], g[1] - pos(f, i)[1])
            for b in f["box"].values():
                clear_box = min(clear_box, signed_point_box(pos(f, i), square(b["x"], b["y"], b["side"])) - r)
        for a in shown:
            for c in shown:
                if c > a:
                    pa, pc = pos(f, a), pos(f, c)
                    clear_robot = min(clear_robot, math.hypot(pa[0] - pc[0], pa[1] - pc[1]) - 2 * r)
        if t + 1 < len(frames):
            events, target = step_collisions(world, f, frames[t + 1], t, blocking)
            found += events
            for i in range(n):
                got = pos(frames[t + 1], i)
                assert math.isclose(got[0], target[i][0], abs_tol=1e-9) and \
                    math.isclose(got[1], target[i][1], abs_tol=1e-9), (t, i, got, target[i])
    ideal = ideal_lengths(world, frames[0])
    tpd = sum(abs(length[i] - ideal[i]) for i in range(n))
    autd = sum(utd[1:]) / horizon
    kinds = {k: sum(1 for e in found if e[2] == k) for k in ("box_blocked", "box_swept", "robot", "wall")}
    assert sorted(found) == sorted(collisions), "recomputed collision events differ from the CSV's rows"
    return {"tpd": tpd, "autd": autd, "clearance_box": clear_box, "clearance_robot": clear_robot, **kinds}


def printed(summary):
    out = {}
    for line in summary.splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "TPD":
            out["tpd"] = float(words[1])
        elif words[0] == "AUTD":
            out["autd"] = float(words[1])
        elif words[0] == "clearance":
            out["clearance_box"], out["clearance_robot"] = float(words[1]), float(words[4])
        elif words[0] == "collisions":
            counts = line.split(":", 1)[1].split(",")
            for k, part in zip(("box_blocked", "box_swept", "robot", "wall"), counts):
                out[k] = int(part.split()[0])
    return out


def main():
    binary, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    failures = 0
    seen = {"box_blocked": 0, "box_swept": 0, "robot": 0, "wall": 0}
    for algorithm, problem, run in EPISODES:
        path = os.path.join(work, f"{algorithm}-{problem}-{run}.csv")
        summary = subprocess.run([binary, "simulate", "--problem", str(problem), "--run", str(run), "--algorithm",
                                  algorithm, "--trajectory", path], check=True, capture_output=True, text=True).stdout
        world, frames, collisions = read_csv(path)
        ours = audit(world, frames, collisions, blocking=algorithm != "oracle")
        theirs = printed(summary)
        bad = [k for k in ours if not math.isclose(ours[k], theirs[k], rel_tol=REL, abs_tol=1e-12)]
        kinds = ", ".join(f"{k} {ours[k]}" for k in ("box_blocked", "box_swept", "robot", "wall"))
        print(f"{algorithm:<12} problem {problem:>2} run {run}: {len(frames) - 1:>3} steps, TPD {ours['tpd']:.6f}, "
              f"AUTD {ours['autd']:.6f}, {kinds}: {'agree' if not bad else 'DIFFER ' + ', '.join(bad)}")
        for k in bad:
            print(f"  {k}: recomputed {ours[k]!r}, swarmbench {theirs[k]!r}")
        failures += len(bad)
        for k in seen:
            seen[k] += ours[k]
    unseen = [k for k, count in seen.items() if count == 0]
    if unseen:
        print(f"audit: no episode has a collision of kind {', '.join(unseen)}: the audit does not cover it")
        failures += len(unseen)
    print(f"audit: {len(EPISODES)} episodes, {'all agree' if failures == 0 else str(failures) + ' values differ'}")
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
