"""The parking comparison's robustness study, one seeded run at a time.

``polar park --compare --robustness`` drives seven steering laws on four manoeuvres
under five perturbations, 100 seeded runs each. This module runs the same runs, one per
call, so that any scheduler (dask.distributed, a process pool) can spread them; the
seeds, the runs and the statistics are the Rust program's, number for number.

>>> from polar_controller import park
>>> start, goal = park.MANOEUVRES[0]
>>> run = park.outcome("aicardi", start, goal, "gain-0.9", seed=0)
>>> run.time is not None
True
>>> park.summary([run]).success_rate
1.0
"""

import json
from collections import namedtuple

from ._native import (
    _PARK_SUCCESS,
    _park_laws,
    _park_manoeuvres,
    _park_outcome,
    _park_perturbation_key,
    _park_perturbations,
    _park_seeds,
    _park_summary,
    _park_table,
    _park_untuned_gains,
)

__all__ = [
    "LAWS",
    "LAW_NAMES",
    "MANOEUVRES",
    "PERTURBATIONS",
    "SUCCESS",
    "Case",
    "Outcome",
    "Summary",
    "outcome",
    "rows",
    "run_seeds",
    "seeds",
    "study",
    "summary",
    "table",
    "tuned_gains",
    "untuned_gains",
]

#: The laws' keys, in the table's order (the ``law`` of ``--json``).
LAWS = tuple(key for key, _ in _park_laws())
#: Each law's name in tables, by key.
LAW_NAMES = dict(_park_laws())
#: The perturbations' keys: noise, hold, delay, gain-0.9, gain-1.1.
PERTURBATIONS = tuple(_park_perturbations())
#: The comparison's manoeuvres, as (start, goal) poses (x, y, θ).
MANOEUVRES = tuple(_park_manoeuvres())
#: The tolerance of a successful run: the largest of |x − xd|, |y − yd|, |θ ⊖ θd|.
SUCCESS = _PARK_SUCCESS


class Outcome(namedtuple("Outcome", ["time", "path"])):
    """One run: the time from which it stays within :data:`SUCCESS` of the goal (None
    for a failed run) and its path length in metres (None where the law is not defined
    for the manoeuvre, or the run ends in no number)."""

    __slots__ = ()


class Summary(
    namedtuple("Summary", ["runs", "success_rate", "median_time", "p95_time", "path"])
):
    """A study's statistics as ``polar park --robustness`` reports them: the number of
    runs, the share that succeeded, the median and 95th-percentile time of the
    successful runs (nearest rank) and their median path; None where no run
    succeeded."""

    __slots__ = ()


def untuned_gains(law):
    """The gains of ``law`` in the untuned comparison, as a dict by their paper's names."""
    return _park_untuned_gains(law)


def seeds(perturbation, runs):
    """The seeds of a study of ``runs`` runs under ``perturbation``, as a range: 0 …
    runs − 1, or 0 alone for a gain error, which no seed changes."""
    return range(_park_seeds(perturbation, runs))


def outcome(
    law, start, goal, perturbation, seed=0, *, gains=None, horizon=60.0, limits=(1.0, 1.0)
):
    """One seeded run of ``law`` from ``start`` to ``goal`` (each (x, y, θ)) under
    ``perturbation``, within ``limits`` (|v| ≤ limits[0] m/s, |ω| ≤ limits[1] rad/s) for
    ``horizon`` seconds, as an :class:`Outcome`.

    ``gains`` is a dict by the names of :func:`untuned_gains`; the gains not given keep
    their untuned values. A name the law does not have, or gains that break its
    stability conditions, raise :class:`~polar_controller.ConfigError`.
    """
    return Outcome(
        *_park_outcome(law, start, goal, perturbation, seed, gains, horizon, limits)
    )


def summary(outcomes):
    """The :class:`Summary` of a study's :class:`Outcome` s (or (time, path) pairs)."""
    return Summary(**_park_summary([tuple(o) for o in outcomes]))


class Case(
    namedtuple("Case", ["law", "start", "goal", "perturbation", "gains", "limits", "outcomes"])
):
    """One law on one manoeuvre under one perturbation: the gains it ran at (by name;
    empty for its untuned gains), the limits, and its runs (a list of :class:`Outcome`,
    seed 0 first)."""

    __slots__ = ()


def run_seeds(law, start, goal, perturbation, seeds, gains=None, horizon=60.0, limits=(1.0, 1.0)):
    """The :class:`Outcome` of each seed in ``seeds``, in order: one task of a
    :func:`study`, a module-level function so that a worker process imports it."""
    return [
        outcome(law, start, goal, perturbation, seed, gains=gains, horizon=horizon, limits=limits)
        for seed in seeds
    ]


def study(
    gains=None,
    *,
    runs=100,
    laws=LAWS,
    manoeuvres=MANOEUVRES,
    perturbations=PERTURBATIONS,
    horizon=60.0,
    limits=(1.0, 1.0),
    executor=None,
    batch=25,
):
    """Every law in ``laws`` at ``gains[law]`` (a dict by name, as :func:`tuned_gains`
    reads them; the untuned gains where ``gains`` has no entry) on every manoeuvre under
    every perturbation, ``runs`` seeds each (from 1 to 10⁴; one for a gain error), as a
    list of :class:`Case` in the order of ``polar park --robustness``.

    ``executor`` runs the tasks, ``batch`` seeds each: anything with ``submit(fn, *args)``
    returning futures with ``result()``, such as a ``concurrent.futures`` executor or a
    ``dask.distributed.Client``; None runs them here, one after another.
    """
    if isinstance(batch, bool) or not isinstance(batch, int):
        raise TypeError(f"batch must be an integer, got {type(batch).__name__}")
    if batch < 1:
        raise ValueError(f"batch must be at least 1, got {batch}")
    gains = dict(gains or {})
    limits = tuple(float(limit) for limit in limits)
    keys = [
        (law, (tuple(map(float, start)), tuple(map(float, goal))), _park_perturbation_key(p))
        for law in laws
        for start, goal in manoeuvres
        for p in perturbations
    ]
    tasks = []
    for law, (start, goal), perturbation in keys:
        every = list(seeds(perturbation, runs))
        chunks = [every[i : i + batch] for i in range(0, len(every), batch)]
        args = [(law, start, goal, perturbation, chunk, gains.get(law), horizon, limits) for chunk in chunks]
        if executor is None:
            tasks.append([run_seeds(*a) for a in args])
        else:
            tasks.append([executor.submit(run_seeds, *a) for a in args])
    cases = []
    for (law, (start, goal), perturbation), chunks in zip(keys, tasks):
        outcomes = []
        for chunk in chunks:
            outcomes.extend(chunk if executor is None else chunk.result())
        cases.append(Case(law, start, goal, perturbation, dict(gains.get(law) or {}), limits, outcomes))
    return cases


def table(cases):
    """The study's table as ``polar park --robustness`` prints it (Markdown): one row
    per law and perturbation, the runs of every manoeuvre pooled."""
    return _park_table([(c.law, c.start, c.goal, c.perturbation, [tuple(o) for o in c.outcomes]) for c in cases])


def rows(cases):
    """The study's rows in the schema of ``polar park --robustness --json``, one per
    case, with the gains each law ran at."""
    result = []
    for case in cases:
        stats = summary(case.outcomes)
        gains = {**untuned_gains(case.law), **case.gains}
        result.append(
            {
                "law": case.law,
                "from": [float(v) for v in case.start],
                "to": [float(v) for v in case.goal],
                "gains": {name: float(value) for name, value in gains.items()},
                "tuned": bool(case.gains),
                "limits": [float(v) for v in case.limits],
                "perturbation": case.perturbation,
                "runs": stats.runs,
                "success_rate": stats.success_rate,
                "median_time_to_1e-2": stats.median_time,
                "p95_time_to_1e-2": stats.p95_time,
                "path": stats.path,
            }
        )
    return result


def tuned_gains(path):
    """Every law's tuned gains from the ``--json`` file of ``polar park --compare
    --tune`` (or ``--robustness``): the gains of its first row with ``"tuned": true``,
    as ``{law: {name: value}}``. A file with no ``rows``, or no tuned row, raises
    ``ValueError``; a law without a tuned row is left out (it then runs untuned)."""
    with open(path, encoding="utf-8") as file:
        document = json.load(file)
    all_rows = document.get("rows") if isinstance(document, dict) else None
    if not isinstance(all_rows, list):
        raise ValueError(f"{path}: no \"rows\" array")
    found = {}
    for row in all_rows:
        if isinstance(row, dict) and row.get("tuned") is True and row.get("law") not in found:
            if not isinstance(row.get("gains"), dict):
                raise ValueError(f"{path}: the tuned gains of {row.get('law')!r} are not an object")
            found[row["law"]] = row["gains"]
    if not found:
        raise ValueError(f"{path}: no row has \"tuned\": true (write it with polar park --compare --tune --json)")
    return found
