"""Next-best-view estimation from Python gives what `asr nbv --json` prints."""

import json

import pytest

import asr_sim


def without_timing(d):
    return {k: v for k, v in d.items() if k not in ("median_ms", "index_ms", "timing")}


def test_estimate_matches_the_cli(tmp_path, cli):
    problem = tmp_path / "problem.yaml"
    cli("nbv", "--generate", "c2-like", "--seed", 4, "-o", problem)
    from_cli = json.loads(cli("nbv", problem, "--json").stdout)
    loaded = asr_sim.load_nbv_problem(str(problem))
    assert loaded.predicted_poses > 0
    mine = asr_sim.estimate_nbv(loaded)
    assert mine["found"] is True
    assert without_timing(mine) == without_timing(from_cli)
    assert asr_sim.estimate_nbv(loaded, threads=2) == mine


def test_generated_problem_round_trips(tmp_path):
    p = asr_sim.generate_nbv_problem(seed=4)
    path = tmp_path / "p.yaml"
    p.save(str(path))
    assert asr_sim.estimate_nbv(asr_sim.load_nbv_problem(str(path))) == asr_sim.estimate_nbv(p)


def test_bad_problem_file_names_the_file(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("poses: [1, 2\n")
    with pytest.raises(ValueError, match="broken.yaml:"):
        asr_sim.load_nbv_problem(str(path))
    with pytest.raises(ValueError, match="threads"):
        asr_sim.estimate_nbv(asr_sim.generate_nbv_problem(), threads=0)
