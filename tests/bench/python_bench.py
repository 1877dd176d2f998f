"""The cost of asr_sim over the C++ it calls (docs/benchmarks.md, "Python").

Google Benchmark times C++ functions; what is measured here is the Python call itself, so this
program is a Python script, run by scripts/bench beside the Google Benchmark programs:

1. Stepping: the same looks made from Python one ep.look() at a time and made from C++ in a loop
   (Episode._time_looks), in episodes of C1 from its start; the difference per look is the
   Python overhead (target: at most 0.1 ms). Twice: with no detector (the episode's bookkeeping
   alone, so that the call's cost is not hidden in the simulation's) and with every detector
   (the look C1's first view makes: one object detected, converted to Python).
2. A batch: C2 constellation 5, family shift, 100 variants with asr (and the oracle every batch
   adds), once through `asr evaluate` in a process of its own and once through asr_sim.evaluate
   (target: at most 1.2 times the CLI's wall time). Best of --repeat each, fresh folders.

    scripts/python tests/bench/python_bench.py [--looks N] [--repeat R] [--out FILE]
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

import asr_sim

REPO = pathlib.Path(__file__).resolve().parents[2]


def stepping(scenario: asr_sim.Scenario, looks: int, repeat: int, types) -> dict:
    python_s, cpp_s = [], []
    for _ in range(repeat):
        ep = asr_sim.Episode(scenario, budget_of="us")  # a budget of 1000 views
        t0 = time.perf_counter()
        for _ in range(looks):
            ep.look(None, types)
        python_s.append(time.perf_counter() - t0)
        ep = asr_sim.Episode(scenario, budget_of="us")
        cpp_s.append(ep._time_looks(looks, None, types))
    python_ms = 1e3 * min(python_s) / looks
    cpp_ms = 1e3 * min(cpp_s) / looks
    return {"looks": looks, "types": "every" if types is None else types,
            "python_ms_per_look": python_ms, "cpp_ms_per_look": cpp_ms,
            "overhead_ms_per_look": python_ms - cpp_ms, "target_ms": 0.1}


def batch(cli: str, runs: int, repeat: int) -> dict:
    c2 = str(REPO / "scenarios" / "C2.yaml")
    args = ["--family", "shift", "--runs", str(runs), "--constellation", "5", "--strategy", "asr"]
    cli_s, python_s = [], []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as d:
            t0 = time.perf_counter()
            subprocess.run([cli, "evaluate", c2, *args, "--out", os.path.join(d, "cli")],
                           check=True, capture_output=True)
            cli_s.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            asr_sim.evaluate(c2, "shift", runs, constellation=5, strategies=["asr"],
                             out=os.path.join(d, "py"), frame=False)
            python_s.append(time.perf_counter() - t0)
    return {"variants": runs, "cli_s": min(cli_s), "python_s": min(python_s),
            "ratio": min(python_s) / min(cli_s), "target_ratio": 1.2,
            "cli_all_s": cli_s, "python_all_s": python_s}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--looks", type=int, default=900)
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--cli", default=str(REPO / "build" / "app" / "asr"))
    parser.add_argument("--out", default=str(REPO / "out" / "bench" / "python_bench.json"))
    args = parser.parse_args()
    c1 = asr_sim.load_scenario(str(REPO / "scenarios" / "C1.yaml"))
    result = {"stepping": stepping(c1, args.looks, args.repeat, []),
              # A detecting look costs C1's detector time (14 s simulated at the start): 200
              # of them stay within the budget's hour.
              "stepping_detecting": stepping(c1, min(args.looks, 200), args.repeat, None),
              "batch": batch(args.cli, args.runs, args.repeat)}
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(result, f, indent=2)
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
