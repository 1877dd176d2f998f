"""Scene models from Python: learnt from a scenario and from an original recording, recognition
and pose prediction as numpy arrays, bad objects as ValueError."""

import math

import numpy
import pytest

import asr_sim


def objects_of(scenario, number=1):
    c = next(c for c in scenario.constellations if c["number"] == number)
    return [{"type": o["type"], "id": o["id"], "position": o["position"],
             "quaternion": o["quaternion"]} for o in c["objects"]]


def test_recognises_the_demonstrated_scene(c1):
    s = asr_sim.load_scenario(c1)
    models = s.models()
    assert models.scenes == ["S1"]
    instances = models.recognise(objects_of(s))
    assert instances[0]["scene"] == "S1"
    assert instances[0]["confidence"] == pytest.approx(1.0)
    assert instances[0]["missing"] == []


def test_predicts_the_missing_objects(c1):
    s = asr_sim.load_scenario(c1)
    objects = objects_of(s)
    predictions = s.models().predict(objects[:1], poses=50, seed=3)
    p = predictions[0]
    assert p["positions"].shape == (len(p["types"]), 3)
    assert p["quaternions"].shape == (len(p["types"]), 4)
    assert numpy.allclose(numpy.linalg.norm(p["quaternions"], axis=1), 1.0)
    missing = {(o["type"], o["id"]) for o in objects[1:]}
    assert set(zip(p["types"], p["ids"])) == missing
    # Every missing object's predictions gather around where it was demonstrated.
    for o in objects[1:]:
        mine = p["positions"][[t == o["type"] for t in p["types"]]]
        assert numpy.linalg.norm(mine.mean(axis=0) - o["position"]) < 0.2
    again = s.models().predict(objects[:1], poses=50, seed=3)[0]
    assert numpy.array_equal(again["positions"], p["positions"])


def test_learns_from_a_recording(repo):
    recording = repo / "tests" / "data" / "asr-recordings" / "story_1" / "story_1.sqlite"
    models = asr_sim.learn_models(str(recording))
    assert len(models.scenes) >= 1
    one = asr_sim.learn_models(str(recording), scene=models.scenes[0])
    assert one.scenes == models.scenes[:1]
    with pytest.raises(ValueError, match="no scene 'nothing'"):
        asr_sim.learn_models(str(recording), scene="nothing")


@pytest.mark.parametrize("change, message", [
    (lambda o: o.update(position=[1.0, 2.0]), "position must be 3 numbers"),
    (lambda o: o.update(position=[math.nan, 0.0, 0.0]), "must be finite"),
    (lambda o: o.update(quaternion=[0.0, 0.0, 0.0, 0.0]), "is zero"),
    (lambda o: o.update(quaternion="abcd"), "quaternion"),
    (lambda o: o.update(type="Teapot"), "type 'Teapot' is in no scene model"),
    (lambda o: o.update(id="99"), "has no instance '99'"),
    (lambda o: o.pop("position"), "needs 'position'"),
])
def test_bad_objects_are_value_errors(c1, change, message):
    s = asr_sim.load_scenario(c1)
    objects = objects_of(s)
    change(objects[0])
    with pytest.raises(ValueError, match=message):
        s.models().recognise(objects)


def test_bad_parameters_are_value_errors(c1):
    s = asr_sim.load_scenario(c1)
    with pytest.raises(ValueError, match="sensitivity"):
        s.models().recognise(objects_of(s), sensitivity=-1)
    with pytest.raises(ValueError, match="predictor"):
        s.models().predict(objects_of(s), predictor="guess")
    with pytest.raises(ValueError, match="poses"):
        s.models().predict(objects_of(s), poses=0)
    with pytest.raises(ValueError, match="must be a dict"):
        s.models().recognise([42])
