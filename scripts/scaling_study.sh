#!/usr/bin/env bash
# The simulated scaling study of issue 14 item 5 (docs/scaling.md): `lamas simulate`
# with processing costs modelled (--model-costs) and WAN latencies, against the
# walker count and the store partitions K, plus the COST estimate against
# `lamas train --threads 1` timed on this machine in the same run.
#
#   scripts/scaling_study.sh [--full] [RESULTS_DIR]     (default RESULTS_DIR: out/scaling)
#   scripts/scaling_study.sh --tables-only RESULTS_DIR  (the CSVs and figure again from points.jsonl)
#
# Writes RESULTS_DIR/points.jsonl (one `lamas simulate --json` or `lamas train --json`
# object per point, with its label and arguments), points.csv (one row per point),
# cost.csv (each game's train time against every simulated configuration) and,
# when /usr/bin/python3 has matplotlib, scaling.png. Quick by default (a few
# minutes on an idle 2-core machine); --full adds the 250- and 1,000-walker and
# 64-partition points and the 24x24 grid (an hour or more; a 1,000-walker point,
# 1 episode, peaks at about 0.9 GB and 30 CPU s: docs/scaling.md).
# LAMAS_BIN overrides the binaries' directory (default: build/bin).
set -euo pipefail

usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; }
FULL=0
TABLES_ONLY=0
OUT=""
for arg in "$@"; do
  case "$arg" in
    --full) FULL=1 ;;
    --tables-only) TABLES_ONLY=1 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "scaling_study.sh: unknown flag $arg (known: --full, --tables-only, --help)" >&2; exit 2 ;;
    *) if [[ -n "$OUT" ]]; then echo "scaling_study.sh: one results directory, got $OUT and $arg" >&2; exit 2; fi
       OUT="$arg" ;;
  esac
done
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
OUT="${OUT:-out/scaling}"
B="${LAMAS_BIN:-$ROOT/build/bin}"
if [[ ! -x "$B/lamas" ]]; then
  echo "scaling_study.sh: no $B/lamas; build first (scripts/setup.sh) or set LAMAS_BIN" >&2; exit 2
fi
mkdir -p "$OUT"
POINTS="$OUT/points.jsonl"
if (( TABLES_ONLY )) && [[ ! -s "$POINTS" ]]; then
  echo "scaling_study.sh: --tables-only needs $POINTS from an earlier run" >&2; exit 2
fi
(( TABLES_ONLY )) || : > "$POINTS"
G8="$ROOT/deploy/open8x8.grid"
G16="$ROOT/deploy/open16x16.grid"
G24="$ROOT/deploy/open24x24.grid"
WAN=(--wan-min-ms 20 --wan-max-ms 80)
FAILED=0

# point LABEL SERIES ARGS...: one simulated configuration (one schedule, no faults).
point() {
  local label="$1" series="$2"; shift 2
  local json
  echo "  $label: lamas simulate $*" >&2
  if json=$(nice -n 5 "$B/lamas" simulate --faults none --schedules 1 --model-costs --table-check end --json "$@" \
              2>"$OUT/$label.stderr"); then
    rm -f "$OUT/$label.stderr"
  else
    echo "  $label FAILED (see $OUT/$label.stderr)" >&2
    FAILED=1
    [[ -n "$json" ]] || return 0
  fi
  printf '{"label":"%s","series":"%s","command":"lamas simulate --faults none --schedules 1 --model-costs --table-check end %s","sim":%s}\n' \
    "$label" "$series" "$*" "$json" >> "$POINTS"
}

# train LABEL GAME EPISODES [FLAGS]: the in-process reference, one thread, timed
# here: its wall seconds and its CPU seconds (user + system, what the
# simulated roles' modelled costs compare with on a shared machine).
train() {
  local label="$1" game="$2" episodes="$3"; shift 3
  local json cpu
  echo "  $label: lamas train --game $game --episodes $episodes --runs 1 --threads 1 $*" >&2
  json=$(nice -n 5 /usr/bin/time -o "$OUT/$label.time" -f "%U %S" "$B/lamas" train --game "$game" \
           --episodes "$episodes" --runs 1 --threads 1 --seed 1 --out "$OUT/$label" --json "$@")
  cpu=$(awk '{ print $1 + $2 }' "$OUT/$label.time")
  printf '{"label":"%s","series":"train","command":"lamas train --game %s --episodes %s --runs 1 --threads 1 --seed 1 --json %s","episodes":%s,"cpu_seconds":%s,"train":%s}\n' \
    "$label" "$game" "$episodes" "$*" "$episodes" "$cpu" "$json" >> "$POINTS"
}

# Every process on its own host. --placement datacenter: the referee and the
# agents share host 0 and the K stores have hosts in its site (no WAN between
# them: an agent waits for its own update's shard every async step), the
# walkers and the monitor are each on a host of their own, WAN away.
hosts_for() { echo $(( 1 + $1 + $2 + 1 )); }  # the game's host, K stores, W walkers, the monitor

E8=5     # episodes on open8x8
E16=1    # episodes on open16x16 (quick); 2 with --full
E24=1
if (( FULL )); then E16=2; fi

run_points() {
echo "open8x8, async, WAN 20-80 ms, game and stores in one site: walkers at K = 4" >&2
WALKERS=(1 4 16 64)
(( FULL )) && WALKERS+=(250 1000)
for w in "${WALKERS[@]}"; do
  point "g8-async-k4-w$w" walkers --game "$G8" --mode async --episodes $E8 --walkers "$w" --stores 4 \
    --hosts "$(hosts_for 4 "$w")" --placement datacenter "${WAN[@]}"
done
echo "open8x8, async, WAN: store partitions K at 16 walkers (1,000 with --full)" >&2
KS=(1 2 4 8 16)
KW=16
if (( FULL )); then KS=(1 4 16 64); KW=1000; fi
for k in "${KS[@]}"; do
  point "g8-async-w$KW-k$k" partitions --game "$G8" --mode async --episodes $E8 --walkers $KW --stores "$k" \
    --hosts "$(hosts_for "$k" $KW)" --placement datacenter "${WAN[@]}"
done
echo "open8x8: placement and mode at 16 walkers, K = 4" >&2
for pl in spread game-host datacenter; do
  point "g8-async-w16-k4-$pl" placement --game "$G8" --mode async --episodes $E8 --walkers 16 --stores 4 \
    --hosts "$(hosts_for 4 16)" --placement "$pl" "${WAN[@]}"
done
point "g8-async-w16-k4-lan" placement --game "$G8" --mode async --episodes $E8 --walkers 16 --stores 4
point "g8-lockstep-w16-k4-datacenter" lockstep --game "$G8" --mode lockstep --episodes $E8 --walkers 16 --stores 4 \
  --hosts "$(hosts_for 4 16)" --placement datacenter "${WAN[@]}"
point "g8-lockstep-w16-k4-lan" lockstep --game "$G8" --mode lockstep --episodes $E8 --walkers 16 --stores 4
train "train-g8" "$G8" $E8
train "train-g8-nojudge" "$G8" $E8 --no-track-nash

echo "open16x16 (COST): LAN and WAN" >&2
train "train-g16" "$G16" $E16
train "train-g16-nojudge" "$G16" $E16 --no-track-nash
C16=("2 1" "8 4")
(( FULL )) && C16=("2 1" "4 2" "8 4" "16 8" "32 8")
for c in "${C16[@]}"; do
  read -r w k <<< "$c"
  point "g16-async-w$w-k$k-lan" cost16 --game "$G16" --mode async --episodes $E16 --walkers "$w" --stores "$k"
  point "g16-async-w$w-k$k-wan" cost16 --game "$G16" --mode async --episodes $E16 --walkers "$w" --stores "$k" \
    --hosts "$(hosts_for "$k" "$w")" --placement datacenter "${WAN[@]}"
done
point "g16-async-w8-k4-lan-ddsstore" cost16 --game "$G16" --mode async --episodes $E16 --walkers 8 --stores 4 \
  --store-update-ns 560

if (( FULL )); then
  echo "open24x24 (COST, larger grid)" >&2
  train "train-g24" "$G24" $E24
  train "train-g24-nojudge" "$G24" $E24 --no-track-nash
  point "g24-async-w8-k4-lan" cost24 --game "$G24" --mode async --episodes $E24 --walkers 8 --stores 4
  point "g24-async-w16-k8-wan" cost24 --game "$G24" --mode async --episodes $E24 --walkers 16 --stores 8 \
    --hosts "$(hosts_for 8 16)" --placement datacenter "${WAN[@]}"
fi

}
(( TABLES_ONLY )) || run_points

# The tables: plain Python, no third-party modules.
python3 - "$OUT" <<'EOF'
import csv, json, sys
out = sys.argv[1]
points = [json.loads(line) for line in open(f"{out}/points.jsonl")]
cols = ["label", "series", "game", "mode", "walkers", "stores", "hosts", "placement", "wan_max_ms", "episodes",
        "passed", "steps", "simulated_run_seconds", "simulated_steps_per_second", "busy_referee", "busy_store_max",
        "busy_agent_max", "busy_walker_max", "busy_walker_mean", "cross_partition_fraction", "walker_updates",
        "events", "sim_wall_seconds", "sim_cpu_seconds"]
with open(f"{out}/points.csv", "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(cols)
    for p in points:
        if "train" in p:
            continue
        s, b = p["sim"], p["sim"]["busy_fraction"]
        w.writerow([p["label"], p["series"], s["game"].split("/")[-1], s["mode"], s["walkers"], s["stores"], s["hosts"],
                    s["placement"], s["wan_max_ms"], s["episodes"], s["passed"], s["steps"], s["simulated_run_seconds"],
                    s["simulated_steps_per_second"], b["referee"]["max"], b["store"]["max"], b["agent"]["max"],
                    b["walker"]["max"], b["walker"]["mean"], s["cross_partition_fraction"], s["walker_updates"],
                    s["events"], s["wall_seconds"], s["cpu_seconds"]])
trains = [p for p in points if "train" in p]
with open(f"{out}/cost.csv", "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["game", "episodes", "train", "train_wall_seconds", "train_cpu_seconds", "label", "processes", "hosts",
                "placement", "wan_max_ms", "simulated_run_seconds", "work_fraction", "speedup_over_train_cpu",
                "beats_train_cpu"])
    for t in trains:
        game = t["command"].split("--game ")[1].split()[0].split("/")[-1]
        wall, cpu = t["train"]["wall_seconds"], t["cpu_seconds"]
        rows = []
        for p in points:
            s = p.get("sim")
            if s is None or s["game"].split("/")[-1] != game or s["episodes"] != t["episodes"]:
                continue
            processes = 1 + 2 + s["stores"] + s["walkers"]  # referee, two agents, stores, walkers
            run = s["simulated_run_seconds"]
            # The walkers' updates against train's: async walkers that lag behind
            # (WAN) skip steps, so the same episodes may carry less dummy work.
            work = s["walker_updates"] / t["train"]["la_updates"]
            rows.append([game, s["episodes"], t["label"], wall, cpu, p["label"], processes, s["hosts"], s["placement"],
                         s["wan_max_ms"], run, round(work, 3), round(cpu / run, 3) if run > 0 else 0,
                         int(0 < run < cpu and work > 0.9)])
        for r in sorted(rows, key=lambda r: (r[6], r[10])):
            w.writerow(r)
print(open(f"{out}/cost.csv").read(), end="")
EOF

# The figure, if the system Python has matplotlib (pyenv's does not).
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  /usr/bin/python3 - "$OUT" <<'EOF'
import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/points.csv")))
def series(name, x):
    r = sorted((row for row in rows if row["series"] == name), key=lambda row: int(row[x]))
    return r, [int(row[x]) for row in r]
fig, axes = plt.subplots(2, 2, figsize=(11, 8))
for col, (name, x, title) in enumerate([("walkers", "walkers", "open8x8, async, datacenter, K = 4, WAN 20-80 ms"),
                                        ("partitions", "stores", "open8x8, async, datacenter, WAN 20-80 ms, K partitions")]):
    r, xs = series(name, x)
    if not r:
        continue
    if name == "partitions":
        title += f", {r[0]['walkers']} walkers"
    ax = axes[0][col]
    ax.plot(xs, [float(row["simulated_steps_per_second"]) for row in r], "o-", label="steps/s")
    ax.set_xscale("log", base=2); ax.set_xlabel(x); ax.set_ylabel("simulated steps/s"); ax.set_title(title, fontsize=9)
    ax2 = ax.twinx()
    ax2.plot(xs, [float(row["simulated_run_seconds"]) for row in r], "s--", color="tab:gray", label="s to run")
    ax2.set_ylabel(f"simulated s to {r[0]['episodes']} episodes", color="tab:gray")
    ax.set_ylim(bottom=0); ax2.set_ylim(bottom=0)
    ax.legend(handles=ax.get_lines() + ax2.get_lines(), fontsize=8, loc="lower right")
    ax = axes[1][col]
    for key, label in [("busy_referee", "referee"), ("busy_store_max", "busiest store"),
                       ("busy_agent_max", "busiest agent"), ("busy_walker_max", "busiest walker")]:
        ax.plot(xs, [float(row[key]) for row in r], "o-", label=label)
    ax.set_xscale("log", base=2); ax.set_yscale("log"); ax.set_xlabel(x); ax.set_ylabel("busy fraction of run time")
    ax.legend(fontsize=8, loc="best")
fig.tight_layout()
fig.savefig(f"{out}/scaling.png", dpi=110)
print(f"wrote {out}/scaling.png")
EOF
fi
echo "wrote $OUT/points.jsonl, $OUT/points.csv, $OUT/cost.csv" >&2
exit $FAILED
