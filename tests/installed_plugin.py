#!/usr/bin/env python3
"""An optimizer of one's own, as a user brings it (issue 19; docs/extending.md).

1. `cmake --install` into a staging prefix; examples/custom-optimizer, an out-of-tree
   CMake project, finds it with find_package(swarmbench) and builds its DE plugin.
2. The installed swarmbench lists the plugin's algorithm, passes it through `check`,
   runs the example's spec on Table 1's worlds, records the plugin in every run of it,
   and replays its runs bit for bit with --plugin; without the plugin, replay and report
   fail with one line that names it.
3. Plugins that break a rule are caught: `check` fails the clause each breaks (warm
   start, determinism), and the loader refuses a taken name and another ABI.

    installed_plugin.py BUILD_DIR SOURCE_DIR WORK_DIR TEST_PLUGIN_DIR
"""
import hashlib
import os
import shutil
import sqlite3
import subprocess
import sys


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def expect(cond, what, result=None):
    if not cond:
        detail = f"\n--- stdout\n{result.stdout}\n--- stderr\n{result.stderr}" if result is not None else ""
        sys.exit(f"FAIL: {what}{detail}")
    print(f"ok: {what}")


def main():
    build, source, work, test_plugins = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    stage = os.path.join(work, "stage")
    r = run(["cmake", "--install", build, "--prefix", stage])
    expect(r.returncode == 0, "cmake --install into a staging prefix", r)
    exe = os.path.join(stage, "bin", "swarmbench")
    expect(os.path.isfile(os.path.join(stage, "lib", "cmake", "swarmbench", "swarmbenchConfig.cmake")),
           "the install holds swarmbenchConfig.cmake")

    # The Python package, where the build made one, imports from the staged prefix alone.
    packages = [d for d, _, fs in os.walk(stage) if os.path.basename(d) == "swarmbench" and "__init__.py" in fs
                and any(f.startswith("_core.cpython") for f in fs)]
    if os.path.isdir(os.path.join(build, "python", "swarmbench")):
        expect(len(packages) == 1, "the install holds the Python package (swarmbench/ with _core)")
        r = run(["/usr/bin/python3", "-c", "import swarmbench; e = swarmbench.simulate(problem=2, run=1, algorithm='pso');"
                 " print(swarmbench.__file__); print(repr(e.tpd))"],
                env=dict(os.environ, PYTHONPATH=os.path.dirname(packages[0])), cwd=work)
        expect(r.returncode == 0 and r.stdout.startswith(stage), "the staged Python module imports and runs", r)
        cli = run([exe, "simulate", "--problem", "2", "--run", "1", "--algorithm", "pso"])
        expect(r.stdout.split()[1] in cli.stdout, "the staged module's TPD is the staged CLI's", cli)

    example = os.path.join(work, "example")
    shutil.copytree(os.path.join(source, "examples", "custom-optimizer"), example)
    r = run(["cmake", "-S", example, "-B", os.path.join(example, "build"), "-G", "Ninja",
             "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={stage}"])
    expect(r.returncode == 0, "the example configures with find_package(swarmbench)", r)
    r = run(["cmake", "--build", os.path.join(example, "build")])
    expect(r.returncode == 0, "the example's plugin builds against the install", r)
    plugin = os.path.join(example, "build", "libcustom_de.so")

    r = run([exe, "algorithms", "--plugin", plugin])
    expect(r.returncode == 0 and "de  (searcher, plugin custom-de 1.0)" in r.stdout, "algorithms lists the plugin's de", r)
    r = run([exe, "check", "de", "--plugin", plugin])
    expect(r.returncode == 0 and "check: 5 of 5 checks passed over 1 algorithm" in r.stdout, "the plugin's de passes check", r)

    db = os.path.join(work, "de.db")
    r = run([exe, "run", os.path.join(example, "table1-de.toml"), "--db", db])
    expect(r.returncode == 0, "the example's spec runs on Table 1's worlds (plugin found beside the spec)", r)
    con = sqlite3.connect(db)
    runs = con.execute("SELECT count(*) FROM runs").fetchone()[0]
    rows = con.execute("SELECT DISTINCT p.plugin, p.version, p.sha256 FROM plugin_runs p").fetchall()
    de_runs = con.execute("SELECT count(*) FROM runs JOIN tasks USING (task_id) JOIN variants USING (variant) "
                          "WHERE algorithm = 'de'").fetchone()[0]
    recorded = con.execute("SELECT count(*) FROM plugin_runs").fetchone()[0]
    de_task = con.execute("SELECT task_id FROM tasks JOIN variants USING (variant) WHERE algorithm = 'de' "
                          "ORDER BY task_id LIMIT 1 OFFSET 60").fetchone()[0]
    con.close()
    sha = hashlib.sha256(open(plugin, "rb").read()).hexdigest()
    expect(runs == 500 and de_runs == 125, f"500 runs stored, 125 of de ({runs}, {de_runs})")
    expect(rows == [("custom-de", "1.0", sha)] and recorded == 125,
           "every run of de records the plugin's name, version and file hash")

    r = run([exe, "replay", db, str(de_task), "--plugin", plugin])
    expect(r.returncode == 0 and "values bitwise equal" in r.stdout, "a run of de replays bit for bit with --plugin", r)
    for command in (["replay", db, str(de_task)], ["report", db, "-o", os.path.join(work, "report")]):
        r = run([exe] + command)
        lines = r.stderr.strip().splitlines()
        expect(r.returncode == 1 and len(lines) == 1 and "needs plugin 'custom-de' 1.0" in lines[0],
               f"{command[0]} without the plugin fails with one line naming it", r)
    expect(not os.path.exists(os.path.join(work, "report")), "report without the plugin writes nothing")

    r = run([exe, "algorithms", "--plugin", os.path.join(example, "build")])
    expect(r.returncode == 1 and r.stderr.strip().endswith("is not a file; give the plugin's shared library (.so)")
           and len(r.stderr.strip().splitlines()) == 1, "a folder given as a plugin is refused in one line", r)
    r = run([exe, "algorithms", "--plugin", "libcustom_de.so"], cwd=os.path.join(example, "build"))
    expect(r.returncode == 0 and "plugin custom-de 1.0" in r.stdout, "a bare file name is the file in this folder", r)
    moved = os.path.join(work, "moved")
    os.makedirs(moved)
    with open(os.path.join(moved, "small.toml"), "w") as f:
        f.write('name = "small"\nplugins = ["build/libcustom_de.so"]\nruns = 1\n[world]\npaper_problem = [1]\n'
                '[[algorithms]]\nname = "de"\n')
    r = run([exe, "run", os.path.join(moved, "small.toml"), "--db", os.path.join(moved, "small.db"), "--plugin", plugin])
    expect(r.returncode == 0 and "using the plugins given with --plugin" in r.stderr,
           "--plugin stands in for a spec's plugin that is not where it says", r)
    r = run([exe, "run", os.path.join(moved, "small.toml"), "--db", os.path.join(moved, "other.db")])
    expect(r.returncode == 1 and "plugins[0]: cannot read" in r.stderr and len(r.stderr.strip().splitlines()) == 1,
           "without --plugin, a spec's missing plugin is refused with its line", r)

    breakers = os.path.join(test_plugins, "test_plugin_contract_breakers.so")
    for algorithm, clause in (("skips-warm-start", "FAIL  warm start"), ("uses-the-clock", "FAIL  determinism")):
        r = run([exe, "check", algorithm, "--plugin", breakers])
        expect(r.returncode == 1 and clause in r.stdout, f"check catches {algorithm}", r)
    r = run([exe, "algorithms", "--plugin", os.path.join(test_plugins, "test_plugin_takes_a_name.so")])
    expect(r.returncode == 1 and "algorithm 'pso' is already registered (by swarmbench)" in r.stderr,
           "a plugin registering a taken name is refused", r)
    r = run([exe, "algorithms", "--plugin", os.path.join(test_plugins, "test_plugin_other_abi.so")])
    expect(r.returncode == 1 and "was built for another swarmbench or C++ ABI" in r.stderr
           and len(r.stderr.strip().splitlines()) == 1, "a plugin of another ABI is refused in one line", r)
    r = run([exe, "algorithms", "--plugin", plugin, "--plugin", plugin])
    expect(r.returncode == 0, "loading the same plugin twice is harmless", r)


if __name__ == "__main__":
    main()
