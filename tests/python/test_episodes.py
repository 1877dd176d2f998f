"""Episodes stepped from Python: look and stop, the record, clock and score, the budget, and
every kind of bad argument as a Python exception."""

import math

import pytest

import asr_sim


@pytest.fixture(scope="module")
def c1_scenario(c1):
    return asr_sim.load_scenario(c1)


def test_look_stop_and_record(c1_scenario):
    ep = asr_sim.Episode(c1_scenario, constellation=1, seed=3)
    assert ep.time == 0 and ep.views == 0 and ep.last_look is None and not ep.ended
    start = ep.configuration
    first = ep.look()  # where it stands, every type
    assert first.detected and first.move_status == "reached" and first.distance == 0
    assert [d.type for d in first.detections] == ["box_purple"]
    assert ep.views == 1 and ep.time == pytest.approx(first.time_after_detection)
    goal = asr_sim.Configuration(start.x + 0.5, start.y, start.heading, 0.3, start.tilt)
    second = ep.look(goal, ["box_yellow"])
    assert second.types == ["box_yellow"]
    assert second.distance > 0.3 and ep.distance == pytest.approx(second.distance)
    assert ep.time > first.time_after_detection
    assert len(ep.looks) == 2 and ep.last_look.goal.x == pytest.approx(goal.x)
    found = ep.world_model
    scenes = [asr_sim.SceneAnswer("S1", 0.5, False)]
    ep.stop(asr_sim.Answer("predictions_exhausted", found, scenes))
    assert ep.ended and ep.outcome == "predictions_exhausted"
    record = ep.record()
    assert record["views"] == 2 and record["strategy"] == "python"
    assert record["score"]["objects_found"] == len(found) and ep.score == record["score"]
    assert record["sim_time_s"] == pytest.approx(ep.time)
    with pytest.raises(RuntimeError, match="has ended"):
        ep.look()
    with pytest.raises(ValueError):
        ep.stop(asr_sim.Answer("predictions_exhausted"))


def test_the_budget_ends_an_episode(c1_scenario):
    ep = asr_sim.Episode(c1_scenario)
    looks = 0
    while ep.look(types=[]) is not None:
        looks += 1
        assert looks <= ep.max_views
    assert looks == ep.max_views and ep.outcome == "view_limit"
    with pytest.raises(RuntimeError, match="not ended with an answer"):
        ep.record()
    ep.stop(asr_sim.Answer("view_limit"))  # the answer of an episode the budget ended
    assert ep.outcome == "view_limit" and ep.record()["views"] == ep.max_views


def test_a_false_claim_is_refused(c1_scenario):
    ep = asr_sim.Episode(c1_scenario)
    ep.look()
    with pytest.raises(ValueError, match="incomplete"):
        ep.stop(asr_sim.Answer("all_scenes_recognized", [], [asr_sim.SceneAnswer("S1")]))


@pytest.mark.parametrize("call, error, message", [
    (lambda ep: ep.look(types=["teapot"]), ValueError, "unknown object type 'teapot'"),
    (lambda ep: ep.look(asr_sim.Configuration(math.nan, 0, 0, 0, 0)), ValueError, "finite"),
    (lambda ep: ep.look("here"), TypeError, ""),
    (lambda ep: ep.look(types="box_purple"), TypeError, ""),
    (lambda ep: ep.stop(asr_sim.Answer("won")), ValueError, "unknown outcome 'won'"),
    (lambda ep: ep.stop(asr_sim.Answer("view_limit", [asr_sim.Detection(
        "box_purple", "9", [0, 0, 0], [1, 0, 0, 0])])), ValueError, "no object box_purple/9"),
    (lambda ep: ep.stop(asr_sim.Answer("view_limit", [], [asr_sim.SceneAnswer(
        "S1", confidence=2.0)])), ValueError, "confidence must be in"),
    (lambda ep: asr_sim.SceneAnswer("S1", verdict="maybe"), ValueError, "verdict"),
    (lambda ep: asr_sim.Detection("a", "1", [0, 0], [1, 0, 0, 0]), ValueError, "3 numbers"),
    (lambda ep: ep.run("greedy-nonexistent"), ValueError, "unknown strategy"),
])
def test_bad_arguments_raise(c1_scenario, call, error, message):
    ep = asr_sim.Episode(c1_scenario)
    with pytest.raises(error, match=message):
        call(ep)


def test_bad_episode_arguments(c1_scenario):
    with pytest.raises(ValueError, match="no constellation 5"):
        asr_sim.Episode(c1_scenario, constellation=5)
    with pytest.raises(ValueError, match="has no scene 'S9'"):
        asr_sim.Episode(c1_scenario, find=["S9"])
    with pytest.raises(ValueError, match="detection"):
        asr_sim.Episode(c1_scenario, detection="perfect")
    with pytest.raises(ValueError, match="unknown strategy"):
        asr_sim.Episode(c1_scenario, budget_of="nothing")


def test_run_needs_a_fresh_episode(c1_scenario):
    ep = asr_sim.Episode(c1_scenario)
    ep.look()
    with pytest.raises(RuntimeError, match="has not looked yet"):
        ep.run("asr")
