#!/usr/bin/env python3
"""Issue 12, target 1: `lamas train` end to end against the hand-written LA loop.

Runs, interleaved and repeated in one session (the machine is shared, so only
ratios measured side by side mean anything):
  * BM_HandWrittenLaStep (tests/bench/hand_loop_bench.cpp, -march=native): the
    limit, the step's whole LA work written tight (draws, selection, signal,
    update, entropy; each automaton with GG1's action count in its cell),
    its automata restarted every 13,000 steps (the length
    first assumed for a run) and every 26,500 (the length `lamas train` runs
    actually average here, which reaches subnormal probabilities);
    BM_HandWrittenLaStepExactTiny/26500, the same loop with the engine's exact
    integer arithmetic for subnormals, its portable Log2, its skip of the
    updates proved to change nothing and its L_R-I signal of 0 for a subnormal
    entropy (the engine's very doubles and work: the
    fair limit at the run's length); and
    BM_HandWrittenLaLoop, the update arithmetic alone;
  * `lamas train --game gg1 --algorithm proposed --dummies max --episodes 1000
    --runs 20 --threads 1 --out TMP --json`: the CLI end to end (judging and the
    output files included), rate = la_updates / the child's user+sys CPU seconds;
  * BM_TrainGG1ProposedMaxDummies: the same training in process (no files).
Prints each repetition and the min / median of the ratios to the loops.

Usage: scripts/bench_ratio.py [--build build] [--repetitions 5] [--lamas EXE] [--skip-bench-train]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def child_cpu(cmd):
    """Runs cmd; returns (stdout, user+sys CPU seconds of the child)."""
    before = os.times()
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    after = os.times()
    return out, (after.children_user - before.children_user) + (after.children_system - before.children_system)


def bench_rate(build, name):
    out, _ = child_cpu([f"{build}/bin/lamas_bench", f"--benchmark_filter=^{name}(/|$)",
                        "--benchmark_format=json"])
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return runs[0]["la_updates_per_second"]


def train_rate(lamas, out_dir):
    out, cpu = child_cpu([lamas, "train", "--game", "gg1", "--algorithm", "proposed",
                          "--dummies", "max", "--episodes", "1000", "--runs", "20", "--threads", "1",
                          "--out", out_dir, "--json"])
    summary = json.loads(out)
    return summary["la_updates"] / cpu, summary["table_sha256"]


# The loops `lamas train` is compared with: (benchmark, what the ratio line says).
LOOPS = [
    ("BM_HandWrittenLaStep/13000", "the step loop restarted every 13,000 steps"),
    ("BM_HandWrittenLaStep/26500", "the step loop at the run's own length (26,500 steps)"),
    ("BM_HandWrittenLaStepExactTiny/26500",
     "the step loop at the run's own length with the engine's arithmetic (GG1's action counts, exact subnormals, portable log2, the exact shortcuts)"),
    ("BM_HandWrittenLaLoop", "the update arithmetic alone"),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build")
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--lamas", help="the lamas executable to time (default BUILD/bin/lamas)")
    parser.add_argument("--skip-bench-train", action="store_true", help="only the CLI against the loop")
    args = parser.parse_args()
    ratios = {name: [] for name, _ in LOOPS}
    bench_ratios = []
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(args.repetitions):
            loops = {name: bench_rate(args.build, name) for name, _ in LOOPS}
            rate, sha = train_rate(args.lamas or f"{args.build}/bin/lamas", os.path.join(tmp, "out"))
            for name, loop in loops.items():
                ratios[name].append(rate / loop)
            line = f"rep {rep + 1}: lamas train {rate / 1e6:6.2f} M/s; " + "  ".join(
                f"{name} {loop / 1e6:6.2f}" for name, loop in loops.items())
            if not args.skip_bench_train:
                engine = bench_rate(args.build, "BM_TrainGG1ProposedMaxDummies")
                bench_ratios.append(engine / loops[LOOPS[0][0]])
                line += f"  BM_Train {engine / 1e6:6.2f}"
            print(line + " (M updates/s)", flush=True)
    print(f"table_sha256 {sha}")

    def summary(label, values):
        print(f"{label}: min {min(values):.3f}  median {statistics.median(values):.3f}"
              f"  max {max(values):.3f}  ({len(values)} repetitions)")

    for name, meaning in LOOPS:
        summary(f"lamas train / {name} ({meaning})", ratios[name])
    if bench_ratios:
        summary(f"BM_TrainGG1ProposedMaxDummies / {LOOPS[0][0]}", bench_ratios)
    return 0


if __name__ == "__main__":
    sys.exit(main())
