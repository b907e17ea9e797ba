"""Differential evolution (DE/rand/1/bin, Storn and Price 1997) in NumPy, as an ask/tell
optimizer hosted by swarmbench.AskTell (docs/python.md).

    PYTHONPATH=build/release/python python3 examples/python/de.py

registers `np-de` and plays problem 7, run 2, with it and with the shipped pagmo-de.
"""
import numpy as np

import swarmbench

__version__ = "1.0"


class DifferentialEvolution:
    """DE/rand/1/bin in NumPy: a population evaluated, then a trial per member each generation."""

    def __init__(self, lower, upper, rng, population, f, cr):
        self.lower, self.upper, self.rng = lower, upper, rng
        self.f, self.cr = f, cr
        self.pop = rng.uniform(lower[:, None], upper[:, None], size=(len(lower), population))
        self.fit = np.full(population, np.inf)
        self.pending = None  # what the last ask() handed out: members to evaluate, or trials

    def ask(self):
        unevaluated = np.flatnonzero(np.isinf(self.fit))
        if unevaluated.size:
            self.pending = ("members", unevaluated)
            return self.pop[:, unevaluated]
        d, n = self.pop.shape
        trials = np.empty_like(self.pop)
        for i in range(n):
            r1, r2, r3 = self.rng.choice(np.delete(np.arange(n), i), size=3, replace=False)
            mutant = self.pop[:, r1] + self.f * (self.pop[:, r2] - self.pop[:, r3])
            cross = self.rng.random(d) < self.cr
            cross[self.rng.integers(d)] = True
            trials[:, i] = np.where(cross, mutant, self.pop[:, i])
        self.pending = ("trials", None)
        return np.clip(trials, self.lower[:, None], self.upper[:, None])

    def tell(self, X, f):
        if self.pending is None:  # the warm start: it replaces the first members
            k = min(len(f), self.pop.shape[1])
            self.pop[:, :k], self.fit[:k] = X[:, :k], f[:k]
        elif self.pending[0] == "members":
            idx = self.pending[1][: len(f)]
            self.pop[:, idx], self.fit[idx] = X, f
        else:  # trial i against member i, for the trials the budget paid for
            better = np.flatnonzero(f < self.fit[: len(f)])
            self.pop[:, better], self.fit[better] = X[:, better], f[better]
        self.pending = None


swarmbench.register_algorithm(
    "np-de", swarmbench.AskTell(DifferentialEvolution),
    params={"population": swarmbench.Param(20, range=(4, 1000), description="population size"),
            "f": swarmbench.Param(0.5, range=(0.0, 2.0), description="differential weight F"),
            "cr": swarmbench.Param(0.9, range=(0.0, 1.0), description="crossover rate CR")})


if __name__ == "__main__":
    for algorithm in ("np-de", "pagmo-de"):
        e = swarmbench.simulate(problem=7, run=2, algorithm=algorithm)
        print(f"{algorithm:9} TPD {e.tpd:9.2f}  AUTD {e.autd:8.2f}  evaluations {e.evaluations}")
