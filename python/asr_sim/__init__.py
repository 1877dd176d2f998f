"""asr-sim from Python: scenarios, scene models, next-best views, episodes and strategies.

The C++ simulator as a module (docs/python.md). Everything long runs in C++ with the GIL
released; Ctrl-C interrupts it at the next safe point and raises KeyboardInterrupt. Bad input
raises ValueError with the same text the `asr` command prints. Units are metres and radians,
quaternions (w, x, y, z), the world frame throughout.
"""

from __future__ import annotations

import os
import re
from typing import Any, Iterable, Optional, Sequence, Union

from ._asr_sim import (  # noqa: F401  (the public API is re-exported here)
    Answer,
    Configuration,
    Detection,
    Episode,
    EpisodeView,
    Look,
    LookResult,
    NbvProblem,
    SceneAnswer,
    SceneModels,
    Scenario,
    Stop,
    StrategyContext,
    estimate_nbv,
    generate_nbv_problem,
    learn_models,
    load_nbv_problem,
    load_scenario,
    read_image,
    strategies,
)
from . import _asr_sim

__all__ = [
    "Answer", "Configuration", "Detection", "Episode", "EpisodeView", "Look", "LookResult",
    "NbvProblem", "SceneAnswer", "SceneModels", "Scenario", "Stop", "Strategy",
    "StrategyContext", "estimate_nbv", "evaluate", "generate_nbv_problem", "learn_models",
    "load_nbv_problem", "load_scenario", "read_image", "register_strategy", "run",
    "step_images", "strategies",
]

_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]*$")


class Strategy:
    """Base class of a search strategy written in Python (docs/python.md).

    Subclasses set ``name`` (how --strategy, evaluate() and run.json call it) and implement
    ``next(episode)``, returning ``Look(goal, types)`` or ``Stop(answer)``, and
    ``answer_so_far()``, the Answer given when the budget ends the episode first. The
    constructor gets the StrategyContext of the run: the known world, the scene models, the
    seed (draw every random number from it) and helpers; never the ground truth.
    """

    name: str = ""
    description: str = ""

    def __init__(self, context: StrategyContext) -> None:
        self.context = context

    def next(self, episode: EpisodeView) -> Union[Look, Stop]:
        raise NotImplementedError

    def answer_so_far(self) -> Answer:
        raise NotImplementedError


def _strategy_name(strategy: Any) -> str:
    name = getattr(strategy, "name", "") or ""
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(
            f"a strategy needs a `name` of lower-case letters, digits, '-' and '_', got {name!r}")
    return name


def register_strategy(strategy: type) -> str:
    """Registers a Strategy class under its ``name``, so that every run, evaluate() and
    Episode.run() can use it by name, as a built-in one. Returns the name."""
    if not isinstance(strategy, type):
        raise TypeError("register_strategy takes a class (a factory of strategies), got "
                        f"{type(strategy).__name__}")
    for method in ("next", "answer_so_far"):
        if not callable(getattr(strategy, method, None)):
            raise TypeError(f"{strategy.__name__} has no method {method}()")
    name = _strategy_name(strategy)
    doc = (strategy.description or (strategy.__doc__ or "").strip().split("\n")[0]
           or f"a Python strategy ({strategy.__module__}.{strategy.__qualname__})")
    _asr_sim._register_strategy(name, doc, strategy)
    return name


def _names(items: Iterable[Union[str, type]]) -> list:
    names = []
    for item in items:
        if isinstance(item, str):
            names.append(item)
        else:
            names.append(register_strategy(item))
    return names


def _scenario(scenario: Union[str, os.PathLike, Scenario]) -> Scenario:
    if isinstance(scenario, Scenario):
        return scenario
    return load_scenario(os.fspath(scenario))


def run(scenario: Union[str, os.PathLike, Scenario], strategy: Union[str, type] = "asr", *,
        constellation: Optional[int] = None, seed: Optional[int] = None,
        find: Optional[Sequence[str]] = None, detection: Optional[str] = None,
        out: Union[str, os.PathLike, None] = None, snapshots: str = "all",
        nbv_problems: bool = False, replay: bool = True, aggregation: Optional[str] = None,
        force: bool = False, formats: str = "png") -> dict:
    """One run, as ``asr run`` makes it: returns run.json's dict. With ``out`` the folder gets
    the same files as ``asr run --out`` (run.json, log.jsonl, pictures, replay.html unless
    ``replay=False``, summary.json) and the dict lists them under "files"; without it nothing is
    written and no picture drawn. ``formats`` ("png,svg,pdf") are the pictures' file formats, as
    ``asr run --format``. A folder holding another run raises FileExistsError unless ``force``
    (which clears its outputs first); one that cannot be written raises PermissionError, before
    the search."""
    name = _names([strategy])[0]
    return _asr_sim._run(_scenario(scenario), name, constellation, seed,
                         list(find) if find is not None else None, detection,
                         os.fspath(out) if out is not None else None, snapshots, nbv_problems,
                         force, replay, aggregation, formats)


def evaluate(scenario: Union[str, os.PathLike], family: str, runs: int, *,
             magnitudes: Union[float, Sequence[float], None] = None, seed: Optional[int] = None,
             strategies: Sequence[Union[str, type]] = ("asr", "coverage"),
             constellation: Optional[int] = None, detection: Optional[str] = None, jobs: int = 1,
             out: Union[str, os.PathLike, None] = None,
             write_scenarios: Union[str, os.PathLike, None] = None, shard: str = "0/1",
             formats: str = "png", frame: Optional[bool] = None):
    """A batch of seeded variants, as ``asr evaluate`` runs it (docs/evaluation.md), writing
    the same folder (default out/eval/<scenario>-<family>; a folder of the same batch is
    resumed). Strategies are names or Strategy classes (registered by their name); the oracle
    is always added. Returns the runs as runs.jsonl holds them: a pandas DataFrame when pandas
    is installed (``frame=False``: a list of dicts; ``frame=True``: a DataFrame or ImportError).
    ``formats`` ("png,svg,pdf") are the plots' file formats, as ``asr evaluate --format``.
    Ctrl-C stops it after the variants running, as the CLI does, and raises KeyboardInterrupt."""
    if isinstance(scenario, Scenario):
        scenario = scenario.path
    if magnitudes is None:
        magnitudes = []
    elif isinstance(magnitudes, (int, float)):
        magnitudes = [float(magnitudes)]
    if isinstance(strategies, str):
        strategies = [strategies]
    result = _asr_sim._evaluate(os.fspath(scenario), family, [float(m) for m in magnitudes],
                                int(runs), seed, _names(strategies), constellation, detection,
                                int(jobs), os.fspath(out) if out is not None else None,
                                os.fspath(write_scenarios) if write_scenarios is not None
                                else None, shard, formats)
    records = result["records"]
    if frame is False:
        return records
    try:
        import pandas
    except ImportError:
        if frame:
            raise
        return records
    table = pandas.DataFrame.from_records(records)
    table.attrs["dir"] = result["dir"]
    table.attrs["files"] = result["files"]
    return table


def step_images(run_dir: Union[str, os.PathLike], step: int) -> dict:
    """The pictures of step ``step`` of a run folder (``run(..., out=...)`` or ``asr run``) as
    numpy RGBA arrays: overview, top, left and right (docs/rendering.md)."""
    folder = os.path.join(os.fspath(run_dir), "snapshots")
    digits = max(2, len(str(step)))
    images = {}
    for kind in ("overview", "top", "left", "right"):
        path = os.path.join(folder, f"step-{step:0{digits}d}-{kind}.png")
        if not os.path.exists(path):
            raise FileNotFoundError(f"{path}: no such picture (did the run draw step {step}?)")
        images[kind] = read_image(path)
    return images
