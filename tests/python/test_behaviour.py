"""asr_sim behaves like a good Python library: long calls release the GIL, Ctrl-C interrupts
them, and the pictures of a run come as files and numpy images."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy
import pytest

import asr_sim


def test_long_calls_release_the_gil(tmp_path, c2):
    """A Python thread keeps counting while a batch of C2 variants works in C++."""
    counted = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counted[0] += 1

    t = threading.Thread(target=count)
    t.start()
    start = time.perf_counter()
    try:
        asr_sim.evaluate(c2, "shift", 4, strategies=["asr"], out=tmp_path, frame=False)
    finally:
        stop.set()
        t.join()
    elapsed = time.perf_counter() - start
    # Holding the GIL the whole time, the counter would barely move (a switch every 5 ms at
    # most, each a few increments); released, it counts at full speed.
    assert elapsed > 0.2
    assert counted[0] > 20000 * elapsed


SLOW_BATCH = textwrap.dedent("""
    import sys, asr_sim
    print("started", flush=True)
    asr_sim.evaluate(sys.argv[1], "shift", 200, strategies=["asr", "coverage"], out=sys.argv[2],
                     jobs=int(sys.argv[3]))
    print("finished", flush=True)
""")


@pytest.mark.parametrize("jobs", [1, 2])
def test_ctrl_c_interrupts_a_batch(tmp_path, c2, jobs):
    env = dict(os.environ)
    proc = subprocess.Popen([sys.executable, "-c", SLOW_BATCH, c2, str(tmp_path / "batch"),
                             str(jobs)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    assert proc.stdout.readline().strip() == "started"
    time.sleep(3.0)  # the batch is running its variants
    sent = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    took = time.perf_counter() - sent
    assert "KeyboardInterrupt" in err, err
    assert "finished" not in out
    assert proc.returncode != 0
    assert took < 60  # it stops after the variants running, not after 200 of them
    # Whole variants were kept: the same call resumes the batch (docs/evaluation.md).
    lines = (tmp_path / "batch" / "runs.jsonl").read_text().splitlines()
    assert len(lines) % 3 == 0 and len(lines) < 600


def test_ctrl_c_interrupts_a_run(tmp_path, c2):
    script = textwrap.dedent("""
        import sys, asr_sim
        s = asr_sim.load_scenario(sys.argv[1])
        s.models()
        print("started", flush=True)
        for seed in range(1000):
            asr_sim.run(s, "asr", constellation=5, seed=seed)
        print("finished", flush=True)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script, c2], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "started"
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert "KeyboardInterrupt" in err and "finished" not in out


def test_pictures_of_a_run(tmp_path, c1):
    record = asr_sim.run(c1, "asr", out=tmp_path)
    files = [os.path.basename(f) for f in record["files"]]
    assert files[:2] == ["run.json", "log.jsonl"]
    assert "overview.png" in files and "contact-sheet-1.png" in files and "replay.html" in files
    steps = record["pictures"]["steps"]
    assert steps >= 1
    images = asr_sim.step_images(tmp_path, 1)
    assert set(images) == {"overview", "top", "left", "right"}
    for image in images.values():
        assert image.dtype == numpy.uint8 and image.ndim == 3 and image.shape[2] == 4
        assert image[..., :3].std() > 10  # a picture, not a blank canvas
    overview = asr_sim.read_image(str(tmp_path / "overview.png"))
    assert overview.shape[2] == 4
    with pytest.raises(FileNotFoundError):
        asr_sim.step_images(tmp_path, steps + 1)
    without = asr_sim.run(c1, "asr", snapshots="none", replay=False, out=tmp_path / "plain")
    assert not (tmp_path / "plain" / "replay.html").exists()
    assert all(not f.endswith("replay.html") for f in without["files"])
    with pytest.raises(ValueError, match="snapshots"):
        asr_sim.run(c1, "asr", snapshots="some", out=tmp_path / "x")
    vector = asr_sim.run(c1, "asr", replay=False, formats="svg,pdf", out=tmp_path / "vector")
    names = [os.path.basename(f) for f in vector["files"]]
    assert "overview.svg" in names and "contact-sheet-1.svg" in names
    assert "contact-sheet.pdf" in names  # every page in one PDF
    assert "overview.png" not in names
    assert (tmp_path / "vector" / "snapshots" / "step-01-top.svg").read_text().startswith("<?xml")
    with pytest.raises(ValueError, match="formats"):
        asr_sim.run(c1, "asr", formats="tiff", out=tmp_path / "y")
    with pytest.raises(ValueError):
        asr_sim.read_image(str(tmp_path / "run.json"))


def test_the_example_runs_and_plots(tmp_path, repo):
    done = subprocess.run([sys.executable, str(repo / "examples" / "python" /
                                               "nearest_unsearched_surface.py"),
                           "--runs", "3", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert "nearest-surface-py" in done.stdout
    plot = asr_sim.read_image(str(tmp_path / "python-example.png"))
    assert plot.shape[0] > 300 and plot[..., :3].std() > 10


def test_output_folders_follow_the_cli_rules(tmp_path, c1):
    asr_sim.run(c1, "asr", out=tmp_path / "a", snapshots="none")
    with pytest.raises(FileExistsError, match="holds another run"):
        asr_sim.run(c1, "asr", out=tmp_path / "a", snapshots="none")
    again = asr_sim.run(c1, "asr", out=tmp_path / "a", snapshots="none", force=True)
    assert again["views"] > 0
    (tmp_path / "file").write_text("x")
    with pytest.raises(PermissionError, match="cannot create"):
        asr_sim.run(c1, "asr", out=tmp_path / "file" / "out")
