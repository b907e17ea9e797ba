"""A pure-NumPy random search, benchmarked under swarmbench's meter (docs/python.md).

    PYTHONPATH=build/release/python python3 examples/python/random_search.py [OUT]

registers `np-random-search`, runs it beside hbmo-tabu, aco and pso on Table 1's 25
worlds x 2 runs into OUT/random-search.db (default results/), checks every stored
evaluation count against the budget, and writes the report into OUT/random-search-report.
Its registration alone (this file's top level) is what the command line needs:

    PYTHONPATH=build/release/python python3 -m swarmbench --load examples/python/random_search.py \\
        replay results/random-search.db --all
"""
import os
import sqlite3
import sys

import numpy as np

import swarmbench

__version__ = "1.0"


class RandomSearch:
    """Uniform random search in NumPy: the warm start, then batches of uniform draws."""

    def __init__(self, batch):
        self.batch = batch

    def minimize(self, evaluator, warm_start, rng):
        evaluator.evaluate(warm_start)
        lower, upper = evaluator.lower[:, None], evaluator.upper[:, None]
        while evaluator.remaining > 0:
            evaluator.evaluate(rng.uniform(lower, upper, size=(evaluator.dimension, self.batch)))
        # The answer is the Evaluator's best point: nothing to return.


swarmbench.register_algorithm(
    "np-random-search", RandomSearch,
    params={"batch": swarmbench.Param(16, range=(1, 10000), description="candidates drawn per batch")})

SPEC = {
    "name": "random-search",
    "description": "a NumPy random search beside Table 1's algorithms, on Table 1's 25 worlds x 2 runs",
    "runs": 2, "master_seed": 1,
    "world": {"paper_problem": "1..25"},
    "planner": {"mode": "centralized", "budget_per_robot": 80, "screen_cost": 1},
    "algorithms": [{"name": "np-random-search"}, {"name": "hbmo-tabu"}, {"name": "aco"}, {"name": "pso"}],
}


def over_budget(db):
    """Steps whose stored cost exceeds their budget (budget_per_robot per robot still
    planning, at most every robot), and how many steps there are."""
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as c:
        rows = c.execute("SELECT c.budget_per_robot * c.robots, s.evaluations + c.screen_cost * s.screen_calls "
                         "FROM steps s JOIN tasks t USING (task_id) JOIN conditions c ON c.condition = t.condition "
                         "WHERE s.evaluations IS NOT NULL").fetchall()
    return [r for r in rows if r[1] > r[0]], len(rows)


def main(out):
    os.makedirs(out, exist_ok=True)
    db = swarmbench.run(SPEC, db=os.path.join(out, "random-search.db"))
    bad, steps = over_budget(db)
    print(f"{steps} decisions stored; {len(bad)} over their budget")
    if bad:
        sys.exit(f"over budget: {bad[:5]}")
    runs = swarmbench.open(db, pandas=False).runs
    for name in ("np-random-search", "hbmo-tabu", "aco", "pso"):
        mine = runs[runs["algorithm"] == name]
        print(f"{name:18} ATPD {mine['tpd'].mean():8.2f}  AUTD {mine['autd'].mean():8.2f}  ({len(mine)} runs)")
    swarmbench.command("report", db, "-o", os.path.join(out, "random-search-report"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results")
