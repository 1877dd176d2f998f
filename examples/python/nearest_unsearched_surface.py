"""A search strategy written in Python, evaluated beside asr and coverage (docs/python.md).

The strategy: look at the nearest support-surface point no view has covered yet, from a free
base position about a metre away, detecting every type still missing; stop when every object
of every scene is found or no point is left. No relation between objects is used: it is the
Python twin of the built-in `nearest-surface` example (core/strategies/nearest_surface.cpp).

    scripts/python examples/python/nearest_unsearched_surface.py [--runs N] [--jobs J]

runs `--runs` seeded `shift` variants of C1 (or --scenario) with asr, coverage and this
strategy, writes the batch to out/eval/python-example/ (as `asr evaluate` would) and plots the
views each strategy needed per variant into out/eval/python-example/python-example.png.
"""

from __future__ import annotations

import argparse
import math
import os

import asr_sim


class NearestUnsearchedSurface(asr_sim.Strategy):
    """look at the nearest support-surface point no view has covered yet (Python, no relations)"""

    name = "nearest-surface-py"

    def __init__(self, context: asr_sim.StrategyContext) -> None:
        super().__init__(context)
        self.points = context.surface_points  # (N, 3), metres
        self.open = set(range(len(self.points)))  # points no view has covered yet
        self.missing = set(context.scene_objects)  # (type, id) not found yet
        self.found: dict = {}
        self.looked_at = None  # the point the last look was for

    def next(self, episode: asr_sim.EpisodeView):
        last = episode.last_look
        if last is not None:
            self.open.discard(self.looked_at)  # a look that failed gives its point up
            self.open.difference_update(self.context.points_seen(last))
            for d in last.detections:
                if (d.type, d.id) in self.missing:
                    self.missing.discard((d.type, d.id))
                    self.found[(d.type, d.id)] = d
        if not self.missing:
            answer = self.answer_so_far()
            # No outcome claims more than the answer holds (docs/asr-loop.md, "Outcomes").
            recognised = all(s.complete and s.confidence >= self.context.required_confidence
                             for s in answer.scenes)
            reason = "all_scenes_recognized" if recognised else "all_objects_found"
            return asr_sim.Stop(asr_sim.Answer(reason, answer.found, answer.scenes))
        at = episode.configuration
        while self.open:
            point = min(self.open, key=lambda i: (math.hypot(self.points[i][0] - at.x,
                                                             self.points[i][1] - at.y), i))
            self.looked_at = point
            goal = self.context.view_at(self.points[point], episode)
            if goal is not None:
                return asr_sim.Look(goal, sorted({t for t, _ in self.missing}))
            self.open.discard(point)  # no free base position sees it
        return asr_sim.Stop(self.answer_so_far())

    def answer_so_far(self) -> asr_sim.Answer:
        found = list(self.found.values())
        return asr_sim.Answer("surfaces_covered", found, self.context.recognise(found))


def plot(records: list, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    strategies = [s for s in dict.fromkeys(r["strategy"] for r in records)]
    fig, ax = plt.subplots(figsize=(3.5, 2.6), dpi=200)  # one column of a two-column paper
    for k, name in enumerate(strategies):
        views = [r["views"] for r in records if r["strategy"] == name]
        found = [r["objects_found"] == r["objects_total"] for r in records
                 if r["strategy"] == name]
        ax.boxplot(views, positions=[k], widths=0.5, showfliers=False)
        # Each run a dot beside its box, spread sideways so that equal counts stay visible.
        ax.scatter([k + 0.3 + 0.03 * (i % 5) for i in range(len(views))], views, s=6, alpha=0.7,
                   c=["tab:green" if f else "tab:red" for f in found], zorder=3)
    ax.set_xticks(range(len(strategies)), strategies, rotation=20, fontsize=7)
    ax.set_ylabel("views per variant", fontsize=8)
    ax.set_title(f"{len(records) // len(strategies)} variants (green: all found)", fontsize=8)
    ax.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main() -> None:
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default=os.path.join(repo, "scenarios", "C1.yaml"))
    parser.add_argument("--family", default="shift")
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default=os.path.join(repo, "out", "eval", "python-example"))
    args = parser.parse_args()

    records = asr_sim.evaluate(args.scenario, args.family, args.runs, jobs=args.jobs,
                               strategies=["asr", "coverage", NearestUnsearchedSurface],
                               out=args.out, frame=False)
    for name in dict.fromkeys(r["strategy"] for r in records):
        mine = [r for r in records if r["strategy"] == name]
        found = sum(r["objects_found"] == r["objects_total"] for r in mine)
        views = sorted(r["views"] for r in mine)
        print(f"{name:>20}: {found}/{len(mine)} found everything, median "
              f"{views[len(views) // 2]} views")
    path = os.path.join(args.out, "python-example.png")
    plot(records, path)
    print(path)


if __name__ == "__main__":
    main()
