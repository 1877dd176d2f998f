"""Strategies written in Python run wherever a built-in one does: on an episode, in asr_sim.run
and in asr_sim.evaluate beside asr and coverage; their exceptions end the episode and reach the
caller with their traceback."""

import json
import pathlib
import sys
import traceback

import pytest

import asr_sim

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))
from nearest_unsearched_surface import NearestUnsearchedSurface  # noqa: E402


class Exploding(NearestUnsearchedSurface):
    name = "exploding-py"

    def next(self, episode):
        if episode.views >= 2:
            raise ZeroDivisionError("strategy blew up on purpose")
        return super().next(episode)


@pytest.mark.parametrize("constellation, seed", [(1, 1), (2, 1), (2, 2)])
def test_the_python_twin_looks_as_the_builtin_example(c1, constellation, seed):
    s = asr_sim.load_scenario(c1)
    builtin = asr_sim.run(s, "nearest-surface", constellation=constellation, seed=seed)
    mine = asr_sim.run(s, NearestUnsearchedSurface, constellation=constellation, seed=seed)
    assert mine["strategy"] == "nearest-surface-py"
    for key in ("view_log", "outcome", "sim_time_s", "score", "scenes"):
        assert mine[key] == builtin[key], key


def test_a_registered_strategy_is_known_by_name(c1):
    name = asr_sim.register_strategy(NearestUnsearchedSurface)
    assert name in asr_sim.strategies()
    ep = asr_sim.Episode(asr_sim.load_scenario(c1))
    assert ep.run(name)["strategy"] == name
    with pytest.raises(ValueError, match="built in"):
        class Asr(NearestUnsearchedSurface):
            name = "asr"
        asr_sim.register_strategy(Asr)
    with pytest.raises(ValueError, match="needs a `name`"):
        class Nameless(asr_sim.Strategy):
            pass
        asr_sim.register_strategy(Nameless)
    with pytest.raises(TypeError, match="takes a class"):
        asr_sim.register_strategy(NearestUnsearchedSurface(ep.context))


def test_evaluate_runs_python_beside_builtin_strategies(tmp_path, c1, cli):
    records = asr_sim.evaluate(c1, "shift", 3, seed=11, jobs=2, out=tmp_path / "py",
                               strategies=["asr", "coverage", NearestUnsearchedSurface],
                               frame=False)
    assert [r["strategy"] for r in records[:4]] == \
        ["asr", "coverage", "nearest-surface-py", "oracle"]
    assert len(records) == 12
    written = [json.loads(line) for line in (tmp_path / "py" / "runs.jsonl").read_text().split()]
    assert sorted(map(json.dumps, written)) == sorted(map(json.dumps, records))
    for name in ("summary.json", "report.md", "views.png", "batch.json"):
        assert (tmp_path / "py" / name).exists(), name
    # The same batch from the CLI gives the same runs for the built-in strategies.
    cli("evaluate", c1, "--family", "shift", "--runs", 3, "--seed", 11, "--strategy",
        "asr,coverage", "--out", tmp_path / "cli")
    from_cli = [json.loads(line) for line in (tmp_path / "cli" / "runs.jsonl").read_text().split()]

    def key(r):
        return (r["variant"], r["strategy"], r["views"], r["outcome"], r["sim_time_s"])
    assert {key(r) for r in from_cli} == {key(r) for r in records if r["strategy"] != "nearest-surface-py"}


def test_evaluate_writes_the_plots_in_every_format_asked(tmp_path, c1):
    asr_sim.evaluate(c1, "start", 2, strategies=["coverage"], out=tmp_path, formats="svg,pdf",
                     frame=False)
    assert (tmp_path / "views.svg").exists() and (tmp_path / "views.pdf").exists()
    assert not (tmp_path / "views.png").exists()
    with pytest.raises(ValueError, match="unknown figure format 'tiff'"):
        asr_sim.evaluate(c1, "start", 2, strategies=["coverage"], out=tmp_path / "x",
                         formats="tiff")


def test_evaluate_gives_a_data_frame(tmp_path, c1):
    table = asr_sim.evaluate(c1, "start", 2, strategies=["coverage"], out=tmp_path)
    assert list(table["strategy"]) == ["coverage", "oracle"] * 2
    assert table.attrs["dir"] == str(tmp_path)
    assert asr_sim.evaluate(c1, "start", 2, strategies=["coverage"], out=tmp_path,
                            frame=False) == table.to_dict("records")


def test_an_exception_in_a_strategy_ends_the_episode(c1):
    ep = asr_sim.Episode(asr_sim.load_scenario(c1))
    with pytest.raises(ZeroDivisionError, match="on purpose") as error:
        ep.run(Exploding)
    frames = [f.name for f in traceback.extract_tb(error.value.__traceback__)]
    assert "next" in frames
    assert "on purpose" in ep.error
    with pytest.raises(RuntimeError, match="ended by an exception"):
        ep.look()


@pytest.mark.parametrize("jobs", [1, 2])
def test_an_exception_in_a_strategy_stops_a_batch(tmp_path, c1, jobs):
    with pytest.raises(ZeroDivisionError, match="on purpose"):
        asr_sim.evaluate(c1, "shift", 3, jobs=jobs, out=tmp_path, strategies=[Exploding])


class Wrong(NearestUnsearchedSurface):
    name = "wrong-py"

    def next(self, episode):
        return "look over there"


def test_a_wrong_action_is_a_type_error(c1):
    with pytest.raises(TypeError, match="must return asr_sim.Look or asr_sim.Stop"):
        asr_sim.run(c1, Wrong)


def test_an_episode_view_is_valid_during_next_only(c1):
    kept = []

    class Keeper(NearestUnsearchedSurface):
        name = "keeper-py"

        def next(self, episode):
            kept.append(episode)
            return super().next(episode)

    asr_sim.run(c1, Keeper)
    with pytest.raises(RuntimeError, match="no longer valid"):
        kept[0].views
