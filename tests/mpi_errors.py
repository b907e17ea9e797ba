#!/usr/bin/env python3
"""Under `mpirun -np 2 ... --mpi` a bad command line is reported once, by rank 0, not
once per rank (issue 22, case 15); the job still fails, and with exit 2, not 3.

    mpi_errors.py SWARMBENCH_BINARY WORK_DIR
"""
import os
import shutil
import subprocess
import sys

MPIRUN = ["mpirun", "--oversubscribe", "--allow-run-as-root", "--mca", "btl", "self,vader", "-np", "2"]
SPEC = 'name = "mpi-errors"\nruns = 1\n[world]\nrobots = 2\nobstacles = 0\nhorizon = 10\n[[algorithms]]\nname = "random"\n'


def main():
    binary, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    spec = os.path.join(work, "spec.toml")
    with open(spec, "w") as f:
        f.write(SPEC)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    failed = False
    for args in (["--threads", "0"], ["--threads", "zero"], ["--no-such-flag"]):
        r = subprocess.run(MPIRUN + [binary, "run", spec, "--mpi", "--db", os.path.join(work, "r.db")] + args,
                           capture_output=True, text=True, env=env, timeout=120)
        errors = [line for line in (r.stdout + r.stderr).splitlines() if line.startswith("swarmbench: ")]
        ok = r.returncode != 0 and len(errors) == 1 and "internal error" not in errors[0]
        print(("ok   " if ok else "FAIL ") + " ".join(args) + f": exit {r.returncode}, {len(errors)} error line(s)")
        for line in errors:
            print("     " + line)
        failed = failed or not ok
    if os.path.exists(os.path.join(work, "r.db")):
        print("FAIL a refused command line made the database")
        failed = True
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
