"""swarmbench from Python: episodes, experiments, result databases, and optimizers of
one's own under the framework's meter (docs/python.md).

    import swarmbench
    episode = swarmbench.simulate(problem=7, run=2, algorithm="hbmo-tabu")
    print(episode.tpd, episode.autd)
"""
from ._core import BudgetExhausted, Episode, Error, Evaluator, __version__, algorithms, simulate
from ._algorithms import AskTell, Param, register_algorithm
from ._results import Results, command, open, replay, run

__all__ = [
    "AskTell", "BudgetExhausted", "Episode", "Error", "Evaluator", "Param", "Results", "__version__", "algorithms",
    "command", "open", "register_algorithm", "replay", "run", "simulate",
]
