"""asr-sim from Python: scenarios, scene models, next-best views, episodes and strategies."""

# The type stub of the package asr_sim: the extension asr_sim._asr_sim (python/bindings/*.cpp)
# re-exported and the parts written in Python (__init__.py). Units are metres and radians,
# quaternions (w, x, y, z), the world frame throughout. tests/python/test_stub.py checks it
# against the live module.

import os
from typing import Any, Literal, Optional, Sequence, Union, overload

import numpy
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "Answer", "Configuration", "Detection", "Episode", "EpisodeView", "Look", "LookResult",
    "NbvProblem", "SceneAnswer", "SceneModels", "Scenario", "Stop", "Strategy",
    "StrategyContext", "estimate_nbv", "evaluate", "generate_nbv_problem", "learn_models",
    "load_nbv_problem", "load_scenario", "read_image", "register_strategy", "run",
    "step_images", "strategies",
]


class Configuration:
    """A robot configuration: base x, y (m), heading (rad), pan and tilt (rad), world frame."""

    x: float
    """Base position x in metres."""
    y: float
    """Base position y in metres."""
    heading: float
    """Base heading in radians."""
    pan: float
    """Pan of the pan-tilt unit in radians."""
    tilt: float
    """Tilt of the pan-tilt unit in radians."""

    def __init__(self, x: float = 0.0, y: float = 0.0, heading: float = 0.0, pan: float = 0.0,
                 tilt: float = 0.0) -> None:
        """A configuration; ValueError for a NaN or infinite field."""


class Detection:
    """An object (type, id) at a pose in the world frame."""

    def __init__(self, type: str, id: str, position: ArrayLike, quaternion: ArrayLike) -> None:
        """An object at position (3 numbers) and quaternion (w, x, y, z; normalised)."""

    @property
    def type(self) -> str:
        """The object's type name."""

    @property
    def id(self) -> str:
        """The object's instance id."""

    @property
    def position(self) -> NDArray[numpy.float64]:
        """The position in metres, shape (3,)."""

    @property
    def quaternion(self) -> NDArray[numpy.float64]:
        """The orientation as a unit quaternion (w, x, y, z), shape (4,)."""


class SceneAnswer:
    """What a strategy concludes about one scene."""

    def __init__(self, name: str, confidence: float = 0.0, complete: bool = False,
                 presence: Optional[float] = None, asked: bool = True,
                 verdict: Optional[str] = None) -> None:
        """A scene's answer; verdict is 'present', 'absent', 'undecided' or None."""

    @property
    def name(self) -> str:
        """The scene's name."""

    @property
    def confidence(self) -> float:
        """The confidence of the scene's best instance, in [0, 1]."""

    @property
    def complete(self) -> bool:
        """Whether every object of the scene was found."""

    @property
    def presence(self) -> Optional[float]:
        """The belief that the scene is present, in [0, 1]; None when not given."""

    @property
    def asked(self) -> bool:
        """Whether the question asks about this scene."""

    @property
    def verdict(self) -> Optional[str]:
        """'present', 'absent' or 'undecided'; None when the strategy does not say."""


class Answer:
    """A strategy's answer: why it stopped, the objects it found and one SceneAnswer per scene."""

    def __init__(self, reason: str, found: Sequence[Detection] = ...,
                 scenes: Sequence[SceneAnswer] = ...) -> None:
        """An answer; ValueError unless reason is an outcome name of run.json."""

    @property
    def reason(self) -> str:
        """Why it stopped: an outcome name of run.json (e.g. 'predictions_exhausted')."""

    @property
    def found(self) -> list[Detection]:
        """The objects found."""

    @property
    def scenes(self) -> list[SceneAnswer]:
        """One SceneAnswer per scene."""


class LookResult:
    """One look: the move and what the detectors saw."""

    @property
    def goal(self) -> Optional[Configuration]:
        """The configuration asked for; None when the robot stayed."""

    @property
    def types(self) -> list[str]:
        """The object types the look detected, by name."""

    @property
    def before(self) -> Configuration:
        """The configuration before the move."""

    @property
    def reached(self) -> Configuration:
        """The configuration the move reached."""

    @property
    def move_status(self) -> str:
        """'reached', 'unreachable' or 'aborted'."""

    @property
    def move_message(self) -> str:
        """Why the move did not reach its goal ('' when it did)."""

    @property
    def distance(self) -> float:
        """Metres the base drove in the move."""

    @property
    def move_duration(self) -> float:
        """Simulated seconds the move took."""

    @property
    def detected(self) -> bool:
        """Whether the detection ran."""

    @property
    def detections(self) -> list[Detection]:
        """The objects the detectors saw."""

    @property
    def detection_duration(self) -> float:
        """Simulated seconds the detection took."""

    @property
    def time_after_move(self) -> float:
        """Simulated seconds since the episode's start after the move."""

    @property
    def time_after_detection(self) -> float:
        """Simulated seconds since the episode's start after the detection."""

    @property
    def cameras(self) -> dict[str, tuple[NDArray[numpy.float64], NDArray[numpy.float64]]]:
        """Camera poses after the look: pivot, left, right as (position, quaternion w x y z)."""


class EpisodeView:
    """A running episode as a strategy's next() sees it (read-only, valid during that call)."""

    @property
    def configuration(self) -> Configuration:
        """The robot's configuration now (x, y, heading, pan, tilt; m and rad)."""

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""

    @property
    def views(self) -> int:
        """Looks whose detection ran."""

    @property
    def distance(self) -> float:
        """Metres driven by the base."""

    @property
    def max_views(self) -> int:
        """The budget's views."""

    @property
    def time_limit(self) -> float:
        """The budget's simulated seconds."""

    @property
    def ended(self) -> bool:
        """Whether the episode has ended."""

    @property
    def outcome(self) -> Optional[str]:
        """Why it ended (run.json's outcome names), None while it runs."""

    @property
    def types(self) -> list[str]:
        """The object types a look can detect, by name."""

    @property
    def looks(self) -> list[LookResult]:
        """Every look so far, oldest first."""

    @property
    def last_look(self) -> Optional[LookResult]:
        """The last look, None before the first."""

    @property
    def world_model(self) -> list[Detection]:
        """Every object detected so far, repeated detections merged."""

    @property
    def answer(self) -> Optional[Answer]:
        """The answer it ended with, None before."""


class Look:
    """A strategy's next action: move to `goal` (None: stay) and detect `types` (None: all)."""

    def __init__(self, goal: Optional[Configuration] = None,
                 types: Optional[Sequence[str]] = None) -> None:
        """A look; ValueError for a NaN or infinite goal."""

    @property
    def goal(self) -> Optional[Configuration]:
        """Where to move; None: stay."""

    @property
    def types(self) -> Optional[list[str]]:
        """The object types to detect; None: every type."""


class Stop:
    """A strategy's last action: stop with `answer`."""

    def __init__(self, answer: Answer) -> None:
        """Stops with `answer`."""

    @property
    def answer(self) -> Answer:
        """The answer to stop with."""


class StrategyContext:
    """What a strategy is made from: the known world, scene models, seed, parameters, helpers."""

    @property
    def seed(self) -> int:
        """The run's seed: draw every random number from it."""

    @property
    def required_confidence(self) -> float:
        """The confidence a scene needs to count as recognised."""

    @property
    def types(self) -> list[str]:
        """The object types of the episode, by name."""

    @property
    def scenes(self) -> list[str]:
        """The scene models' scenes, by name."""

    @property
    def scene_objects(self) -> list[tuple[str, str]]:
        """Every object of every scene model, as (type, id)."""

    @property
    def surface_points(self) -> NDArray[numpy.float64]:
        """Points spread over every support surface, (N, 3) in metres, world frame."""

    def view_at(self, point: ArrayLike, episode: EpisodeView) -> Optional[Configuration]:
        """A configuration looking straight at `point` from about a metre; None when none can."""

    def points_seen(self, look: LookResult) -> list[int]:
        """Indices of the surface_points the look's cameras saw (none when it did not detect)."""

    def recognise(self, found: Sequence[Detection]) -> list[SceneAnswer]:
        """The scenes recognised in `found` (one SceneAnswer per scene model, in model order)."""


class Strategy:
    """Base class of a search strategy written in Python (docs/python.md)."""

    name: str
    """How --strategy, evaluate() and run.json call it."""
    description: str
    """One line for the strategy list (default: the class docstring's first line)."""
    context: StrategyContext
    """The StrategyContext the strategy was made with."""

    def __init__(self, context: StrategyContext) -> None:
        """A strategy for the run of `context`."""

    def next(self, episode: EpisodeView) -> Union[Look, Stop]:
        """The next action: Look(goal, types) or Stop(answer)."""

    def answer_so_far(self) -> Answer:
        """The Answer given when the budget ends the episode first."""


class SceneModels:
    """ISM trees, one per scene (docs/scene-models.md)."""

    @property
    def scenes(self) -> list[str]:
        """The scenes' names, one per tree."""

    @property
    def types(self) -> list[str]:
        """The object types the models know, by name."""

    def recognise(self, objects: Sequence[dict[str, Any]], sensitivity: float = 0.1,
                  max_angle: float = 0.5235987755982988,
                  rater: str = "simple") -> list[dict[str, Any]]:
        """Scene instances of `objects` (dicts: type, id, position, quaternion), best first."""

    def predict(self, objects: Sequence[dict[str, Any]], poses: int = 100,
                predictor: str = "shortest_path", seed: int = 1, sensitivity: float = 0.1,
                max_angle: float = 0.5235987755982988,
                rater: str = "simple") -> list[dict[str, Any]]:
        """Per scene's best instance, its dict with `poses` predicted poses of missing objects."""


class NbvProblem:
    """One next-best-view problem: predicted poses, robot state, map and NBV parameters."""

    @property
    def predicted_poses(self) -> int:
        """The number of predicted object poses."""

    def save(self, path: str) -> None:
        """Writes it as a problem file `asr nbv` reads."""


class Scenario:
    """A scenario file, loaded and checked as `asr validate` checks it."""

    @property
    def name(self) -> str:
        """The scenario's name."""

    @property
    def path(self) -> str:
        """The file it was loaded from."""

    @property
    def seed(self) -> int:
        """The scenario's seed."""

    @property
    def scenes(self) -> list[str]:
        """The scenes' names."""

    @property
    def object_types(self) -> list[str]:
        """The object types' names."""

    @property
    def constellations(self) -> list[dict[str, Any]]:
        """Dicts of number, description, robot_start, objects and present_scenes."""

    @property
    def is_variant(self) -> bool:
        """Whether it is a variant made by variant()."""

    def models(self) -> SceneModels:
        """The scene models learnt from the scenario's demonstrations (learnt once, cached)."""

    def variant(self, family: str, magnitude: float = 1.0, seed: Optional[int] = None,
                index: int = 0, constellation: Optional[int] = None) -> Scenario:
        """Variant `index` by `family` at `magnitude`, as `asr evaluate` runs it."""

    def write(self, path: Union[str, os.PathLike[str]]) -> None:
        """Writes a variant as a scenario file that `asr run` replays exactly."""


class Episode:
    """One search episode in a constellation with a fresh simulated robot, stepped or run."""

    def __init__(self, scenario: Scenario, constellation: Optional[int] = None,
                 seed: Optional[int] = None, budget_of: str = "asr",
                 find: Optional[Sequence[str]] = None, detection: Optional[str] = None) -> None:
        """An episode at the constellation's start, with the budget of strategy `budget_of`."""

    @property
    def configuration(self) -> Configuration:
        """The robot's configuration now (x, y, heading, pan, tilt; m and rad)."""

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""

    @property
    def views(self) -> int:
        """Looks whose detection ran."""

    @property
    def distance(self) -> float:
        """Metres driven by the base."""

    @property
    def max_views(self) -> int:
        """The budget's views."""

    @property
    def time_limit(self) -> float:
        """The budget's simulated seconds."""

    @property
    def ended(self) -> bool:
        """Whether the episode has ended."""

    @property
    def outcome(self) -> Optional[str]:
        """Why it ended (run.json's outcome names), None while it runs."""

    @property
    def types(self) -> list[str]:
        """The object types a look can detect, by name."""

    @property
    def looks(self) -> list[LookResult]:
        """Every look so far, oldest first."""

    @property
    def last_look(self) -> Optional[LookResult]:
        """The last look, None before the first."""

    @property
    def world_model(self) -> list[Detection]:
        """Every object detected so far, repeated detections merged."""

    @property
    def answer(self) -> Optional[Answer]:
        """The answer it ended with, None before."""

    @property
    def score(self) -> dict[str, int]:
        """The answer scored against the ground truth (after the end)."""

    @property
    def error(self) -> Optional[str]:
        """The exception that ended the episode, None otherwise."""

    @property
    def view(self) -> EpisodeView:
        """This episode as a strategy's next() sees it."""

    @property
    def context(self) -> StrategyContext:
        """The StrategyContext of this episode (to make and call a strategy by hand)."""

    def look(self, goal: Optional[Configuration] = None,
             types: Optional[Sequence[str]] = None) -> Optional[LookResult]:
        """Moves to `goal` and detects `types` (None: stay, every type); None: budget spent."""

    def stop(self, answer: Answer) -> None:
        """Ends the episode with `answer`."""

    def run(self, strategy: Union[str, type, Strategy]) -> dict[str, Any]:
        """Runs a strategy (a name, a Strategy class or object) from the start; run.json's dict."""

    def record(self) -> dict[str, Any]:
        """run.json's dict of the ended episode (score included)."""


def load_scenario(path: str) -> Scenario:
    """Loads and checks a scenario file; ValueError with `asr validate`'s messages."""


def learn_models(path: str, scene: str = "", flat: bool = False) -> SceneModels:
    """Scene models learnt from a scenario file or a .sqlite recording (only `scene` if given)."""


def load_nbv_problem(path: str) -> NbvProblem:
    """Reads a problem file (asr run --nbv-problems writes one per estimate)."""


def generate_nbv_problem(seed: int = 1) -> NbvProblem:
    """A reproducible C2-like problem (`asr nbv --generate c2-like`)."""


def estimate_nbv(problem: NbvProblem, exhaustive: bool = False,
                 threads: int = 1) -> dict[str, Any]:
    """The next-best view of `problem`, the dict `asr nbv --json` prints."""


def read_image(path: str) -> NDArray[numpy.uint8]:
    """A PNG file as a (height, width, 4) uint8 RGBA array."""


def strategies() -> list[str]:
    """Every strategy a run can use by name: the built-in ones, then those registered."""


def register_strategy(strategy: type) -> str:
    """Registers a Strategy class under its `name` for every run; returns the name."""


def run(scenario: Union[str, os.PathLike[str], Scenario], strategy: Union[str, type] = "asr", *,
        constellation: Optional[int] = None, seed: Optional[int] = None,
        find: Optional[Sequence[str]] = None, detection: Optional[str] = None,
        out: Union[str, os.PathLike[str], None] = None, snapshots: str = "all",
        nbv_problems: bool = False, replay: bool = True, aggregation: Optional[str] = None,
        force: bool = False, formats: str = "png") -> dict[str, Any]:
    """One run, as `asr run` makes it: run.json's dict (with `out`, the files written too,
    replay.html unless `replay=False`, pictures in every one of `formats`)."""


@overload
def evaluate(scenario: Union[str, os.PathLike[str], Scenario], family: str, runs: int, *,
             magnitudes: Union[float, Sequence[float], None] = None, seed: Optional[int] = None,
             strategies: Union[str, Sequence[Union[str, type]]] = ("asr", "coverage"),
             constellation: Optional[int] = None, detection: Optional[str] = None, jobs: int = 1,
             out: Union[str, os.PathLike[str], None] = None,
             write_scenarios: Union[str, os.PathLike[str], None] = None, shard: str = "0/1",
             formats: str = "png", frame: Literal[False]) -> list[dict[str, Any]]:
    """A batch of seeded variants, as `asr evaluate` runs it: runs.jsonl's records."""


@overload
def evaluate(scenario: Union[str, os.PathLike[str], Scenario], family: str, runs: int, *,
             magnitudes: Union[float, Sequence[float], None] = None, seed: Optional[int] = None,
             strategies: Union[str, Sequence[Union[str, type]]] = ("asr", "coverage"),
             constellation: Optional[int] = None, detection: Optional[str] = None, jobs: int = 1,
             out: Union[str, os.PathLike[str], None] = None,
             write_scenarios: Union[str, os.PathLike[str], None] = None, shard: str = "0/1",
             formats: str = "png", frame: Optional[bool] = None) -> Any:
    """A batch as `asr evaluate` runs it: a pandas DataFrame (a list of dicts without pandas)."""


def step_images(run_dir: Union[str, os.PathLike[str]],
                step: int) -> dict[str, NDArray[numpy.uint8]]:
    """The RGBA pictures of step `step` of a run folder: overview, top, left and right."""
