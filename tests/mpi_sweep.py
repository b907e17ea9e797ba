#!/usr/bin/env python3
"""Distributed sweeps on MPI, as a user runs them (Debian's OpenMPI).

1. A small sweep under `mpirun -np 3` (rank 0 stores, 2 workers) gives the same
   database as the local run: every reproducible value of every run, robot and step
   bit for bit, one row per task.
2. kill -9 of a worker, then of rank 0, mid-sweep: the job ends, what was stored stays
   stored and readable, and rerunning the same command completes the sweep with
   nothing lost or duplicated and the values of an uninterrupted local run.
3. `--mpi` on a single rank is refused with a one-line reason.
4. A spec that adds an algorithm and runs grows the MPI-made database: one line says
   so, only the new tasks run, and the values are those of the larger spec run locally
   from scratch.

    mpi_sweep.py SWARMBENCH_BINARY WORK_DIR
"""
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time

SMALL = """name = "mpi-small"
runs = 3
master_seed = 9
[world]
robots = [3, 6]
obstacles = [2, 6]
horizon = 40
[[algorithms]]
name = "hbmo-tabu"
[[algorithms]]
name = "pso"
"""
# SMALL with one more algorithm and one more run.
LARGER = SMALL.replace("runs = 3", "runs = 4") + """[[algorithms]]
name = "random"
"""
# About 6 s of tasks on two workers, so that a kill lands mid-sweep.
KILLABLE = """name = "mpi-killable"
runs = 8
master_seed = 4
[world]
paper_problem = "11..20"
[[algorithms]]
name = "hbmo-tabu"
[[algorithms]]
name = "aco"
"""
MPIRUN = ["mpirun", "--oversubscribe", "--allow-run-as-root", "--mca", "btl", "self,vader", "-np", "3"]

RUN_COLUMNS = ("task_id, tpd, autd, success, captured, robots, steps, collisions_obstacle, collisions_robot, "
               "collisions_box_blocked, collisions_box_swept, collisions_wall, min_clearance_obstacle, "
               "min_clearance_robot, path_length, ideal_path_length, evaluations, screen_calls")
QUERIES = [
    f"SELECT {RUN_COLUMNS} FROM runs ORDER BY task_id",
    "SELECT * FROM robots ORDER BY task_id, robot",
    "SELECT task_id, t, utd, evaluations, screen_calls FROM steps ORDER BY task_id, t",
]


def fail(message):
    print("FAIL " + message)
    sys.exit(1)


def values(db):
    """Every reproducible value, with floats as their exact bits (repr round-trips)."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    out = [[tuple(repr(v) for v in row) for row in con.execute(q)] for q in QUERIES]
    tasks = con.execute("SELECT count(*) FROM tasks").fetchone()[0]
    con.close()
    return out, tasks


def stored(db):
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=1)
        n = con.execute("SELECT count(*), count(DISTINCT task_id) FROM runs").fetchone()
        con.close()
        if n[0] != n[1]:
            fail(f"{db}: a task stored twice")
        return n[0]
    except sqlite3.Error:
        return -1


def run(command, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, timeout=600, **kwargs)


def same_as(db, reference, what):
    got, tasks = values(db)
    want, _ = values(reference)
    if len(got[0]) != tasks:
        fail(f"{what}: {len(got[0])} runs stored for {tasks} tasks")
    for name, g, w in zip(("runs", "robots", "steps"), got, want):
        if g != w:
            differing = sum(1 for a, b in zip(g, w) if a != b) + abs(len(g) - len(w))
            fail(f"{what}: {name} differ from the local run in {differing} rows")


def rank_pids(mpirun_pid):
    """{rank: pid} of the processes mpirun started."""
    ranks = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{entry}/environ", "rb") as f:
                env = dict(kv.split(b"=", 1) for kv in f.read().split(b"\0") if b"=" in kv)
        except (OSError, ValueError):
            continue
        if parent == mpirun_pid and b"OMPI_COMM_WORLD_RANK" in env:
            ranks[int(env[b"OMPI_COMM_WORLD_RANK"])] = int(entry)
    return ranks


def kill_mid_sweep(binary, spec, db, rank):
    command = MPIRUN + [binary, "run", spec, "--db", db, "--mpi", "--quiet"]
    job = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while stored(db) < 8 and job.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    if job.poll() is not None:
        fail(f"the sweep ended before rank {rank} could be killed (make the spec longer)")
    pids = rank_pids(job.pid)
    if rank not in pids:
        job.kill()
        fail(f"no process of rank {rank} under mpirun {job.pid} (found {pids})")
    os.kill(pids[rank], signal.SIGKILL)
    _, err = job.communicate(timeout=120)
    at_kill = stored(db)
    if job.returncode == 0:
        fail(f"mpirun exited 0 after rank {rank} was killed")
    if at_kill < 8:
        fail(f"after killing rank {rank}, {at_kill} runs are readable; at least 8 were stored before")
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    check = con.execute("PRAGMA quick_check").fetchone()[0]
    con.close()
    if check != "ok":
        fail(f"after killing rank {rank} the database is damaged: {check}")
    resumed = run(command)
    if resumed.returncode != 0:
        fail(f"the rerun after killing rank {rank} failed: {resumed.stderr.strip()}")
    return at_kill


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    binary, work = os.path.abspath(sys.argv[1]), sys.argv[2]
    if shutil.which("mpirun") is None:
        fail("no mpirun on PATH; install Debian's openmpi-bin (scripts/install-deps)")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    specs = {}
    for name, text in (("small", SMALL), ("larger", LARGER), ("killable", KILLABLE)):
        specs[name] = os.path.join(work, name + ".toml")
        with open(specs[name], "w") as f:
            f.write(text)

    # 1. the same values as a local run
    local = os.path.join(work, "small-local.db")
    distributed = os.path.join(work, "small-mpi.db")
    for command in ([binary, "run", specs["small"], "--db", local, "--threads", "2", "--quiet"],
                    MPIRUN + [binary, "run", specs["small"], "--db", distributed, "--mpi", "--quiet"]):
        done = run(command)
        if done.returncode != 0:
            fail(f"{' '.join(command)}: {done.stderr.strip()}")
    if "on 3 MPI ranks (rank 0 stores, 2 run tasks)" not in done.stdout:
        fail(f"the MPI run does not say how it ran: {done.stdout[:500]}")
    same_as(distributed, local, "mpirun -np 3")
    print("mpi_sweep: 24 tasks on 3 ranks, bit for bit the local run's")

    # 2. kill -9 a worker, then rank 0; each time the rerun completes the sweep
    local = os.path.join(work, "killable-local.db")
    done = run([binary, "run", specs["killable"], "--db", local, "--threads", "2", "--quiet"])
    if done.returncode != 0:
        fail(done.stderr.strip())
    for rank in (2, 0):
        db = os.path.join(work, f"killable-{rank}.db")
        at_kill = kill_mid_sweep(binary, specs["killable"], db, rank)
        same_as(db, local, f"killed rank {rank}, then rerun")
        print(f"mpi_sweep: rank {rank} killed with {at_kill} of 160 runs stored; the rerun completed them, "
              "each stored once, bit for bit the local run's")

    # 3. one rank is no job
    single = run(["mpirun", "--allow-run-as-root", "-np", "1", binary, "run", specs["small"], "--db",
                  os.path.join(work, "single.db"), "--mpi"])
    if single.returncode == 0 or "--mpi: this job has 1 rank; allowed 2 or more" not in single.stderr:
        fail(f"a single rank was not refused clearly: {single.stderr.strip()}")
    if os.path.exists(os.path.join(work, "single.db")):
        fail("a refused single-rank job left a database behind")
    print("mpi_sweep: a single rank is refused")

    # 4. the database of step 1 grows to the larger spec
    stored_before = values(distributed)[1]
    grown = run(MPIRUN + [binary, "run", specs["larger"], "--db", distributed, "--mpi", "--quiet"])
    if grown.returncode != 0:
        fail(f"growing under mpirun: {grown.stderr.strip()}")
    local = os.path.join(work, "larger-local.db")
    done = run([binary, "run", specs["larger"], "--db", local, "--threads", "2", "--quiet"])
    if done.returncode != 0:
        fail(done.stderr.strip())
    added = values(local)[1] - stored_before
    line = f"extending experiment mpi-small: {added} new tasks"
    if grown.stdout.count("extending experiment") != 1 or line not in grown.stdout.splitlines():
        fail(f"growing under mpirun does not say '{line}' once: {grown.stdout[:500]}")
    if f"{stored_before} runs stored before, {added} now" not in grown.stdout:
        fail(f"growing under mpirun ran more than the {added} new tasks: {grown.stdout[:500]}")
    same_as(distributed, local, "grown under mpirun")
    print(f"mpi_sweep: grown by {added} tasks on 3 ranks, bit for bit the larger spec's local run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
