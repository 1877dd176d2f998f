"""Scenarios from Python: loading, validation errors as `asr validate` prints them, variants as
`asr evaluate` draws them, written as the files it writes."""

import pathlib

import pytest

import asr_sim


def test_loads_a_scenario(c1):
    s = asr_sim.load_scenario(c1)
    assert s.name == "C1"
    assert s.scenes == ["S1"]
    assert [c["number"] for c in s.constellations] == [1, 2]
    first = s.constellations[0]["objects"][0]
    assert first["position"].shape == (3,)
    assert abs(sum(q * q for q in first["quaternion"]) - 1) < 1e-9
    assert not s.is_variant


def test_bad_scenario_raises_the_validate_text(tmp_path, c1, cli):
    text = pathlib.Path(c1).read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text + "\nnonsense_key: 1\n")
    with pytest.raises(ValueError) as error:
        asr_sim.load_scenario(str(bad))
    validate = cli("validate", bad, check=False)
    assert validate.returncode == 2
    message = str(error.value)
    assert message.startswith(str(bad) + ":")
    assert message == validate.stderr.strip()


def test_missing_file_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="nothing.yaml"):
        asr_sim.load_scenario(str(tmp_path / "nothing.yaml"))


def test_variant_is_the_one_evaluate_writes(tmp_path, c1, cli):
    evaluated = tmp_path / "evaluated"
    cli("evaluate", c1, "--family", "shift", "--runs", 3, "--seed", 7, "--strategy", "asr",
        "--out", tmp_path / "eval", "--write-scenarios", evaluated)
    s = asr_sim.load_scenario(c1)
    variant = s.variant("shift", 1.0, seed=7, index=2)
    assert variant.is_variant
    assert variant.name == "C1-shift-m1-v0002"
    mine = tmp_path / "mine" / "v.yaml"
    variant.write(str(mine))
    assert mine.read_text() == (evaluated / "C1-shift-m1-v0002.yaml").read_text()
    # The written file is a scenario that loads, with the variant's one constellation.
    again = asr_sim.load_scenario(str(mine))
    assert len(again.constellations) == 1
    assert again.constellations[0]["objects"][0]["position"].tolist() == \
        variant.constellations[0]["objects"][0]["position"].tolist()


def test_variant_arguments_are_checked(c1):
    s = asr_sim.load_scenario(c1)
    with pytest.raises(ValueError, match="--family: unknown family 'twist'"):
        s.variant("twist")
    with pytest.raises(ValueError, match="--magnitude"):
        s.variant("shift", magnitude=9.0)
    with pytest.raises(ValueError, match="index"):
        s.variant("shift", index=-1)
    with pytest.raises(ValueError, match="no constellation 7"):
        s.variant("shift", constellation=7)
    with pytest.raises(ValueError, match="only a variant"):
        s.write("/tmp/never-written.yaml")
