"""The same strategy, scenario and seed give the same views, times and outcome from Python as
from `asr run` (docs/python.md): asr_sim.run, Episode.run and the CLI's run.json agree."""

import json
import math

import pytest

import asr_sim

SAME = ("outcome", "views", "sim_time_s", "distance_m", "found", "scenes", "score", "view_log",
        "seed", "strategy", "constellation", "question")


def same_part(record):
    return {k: record.get(k) for k in SAME}


@pytest.mark.parametrize("scenario, constellation, strategy, seed", [
    ("C1", 1, "asr", 1),
    ("C1", 2, "asr-paper", 5),
    ("C1", 2, "coverage", 2),
    ("C1", 1, "nearest-surface", 1),
    ("C2", 3, "asr", 4),
])
def test_python_and_cli_agree(tmp_path, repo, cli, scenario, constellation, strategy, seed):
    path = repo / "scenarios" / f"{scenario}.yaml"
    cli("run", path, "-c", constellation, "--strategy", strategy, "--seed", seed,
        "--snapshots", "none", "--out", tmp_path / "cli")
    from_cli = json.loads((tmp_path / "cli" / "run.json").read_text())
    assert from_cli["views"] > 0

    s = asr_sim.load_scenario(str(path))
    from_run = asr_sim.run(s, strategy, constellation=constellation, seed=seed,
                           snapshots="none", out=tmp_path / "py")
    assert same_part(from_run) == same_part(from_cli)
    assert json.loads((tmp_path / "py" / "run.json").read_text())["view_log"] == \
        from_cli["view_log"]
    # The replay page is written by the same code too (sim::runIntoFolder).
    assert (tmp_path / "py" / "replay.html").read_bytes() == \
        (tmp_path / "cli" / "replay.html").read_bytes()

    in_memory = asr_sim.run(s, strategy, constellation=constellation, seed=seed)
    assert same_part(in_memory) == same_part(from_cli)

    episode = asr_sim.Episode(s, constellation=constellation, seed=seed, budget_of=strategy)
    assert same_part(episode.run(strategy)) == same_part(from_cli)


def test_a_python_driven_episode_reproduces_the_cli_views(tmp_path, c1, cli):
    """Replaying run.json's goals look by look gives the same detections and times."""
    cli("run", c1, "--snapshots", "none", "--out", tmp_path)
    from_cli = json.loads((tmp_path / "run.json").read_text())
    ep = asr_sim.Episode(asr_sim.load_scenario(c1))
    for k, view in enumerate(from_cli["view_log"]):
        goal = view["goal"]
        # The first view is taken where the robot stands (its goal is the start).
        at = None if k == 0 else asr_sim.Configuration(
            goal["x"], goal["y"], math.radians(goal["heading_deg"]),
            math.radians(goal["pan_deg"]), math.radians(goal["tilt_deg"]))
        look = ep.look(at, view["searched_types"])
        assert sorted(f"{d.type}/{d.id}" for d in look.detections) == \
            sorted(f"{d['type']}/{d['id']}" for d in view["detected"])
        # run.json writes angles in degrees: the goal read back may differ in its last bits.
        assert look.time_after_detection == pytest.approx(view["sim_time_s"], abs=1e-6)
