#!/usr/bin/env bash
# Performance guard: the server's CPU time per item of every hot path, each as a ratio to the
# CPU time of a fixed reference workload measured in the same round, against the committed
# baseline (scripts/perf_baseline.json). Fails when a path's median ratio is more than TOLERANCE
# (default the baseline's, 25 %) slower than its baseline: its cost ratio above
# baseline / (1 - 0.25).
#
# Each of ROUNDS short rounds (default 4) runs, as they are and one after the other, each after
# a measurement of the reference:
# - scripts/load.sh: single POST /fk, batch POST /fk (and /healthz, reported);
# - scripts/collision_load.sh: batch POST /collision, yes/no (first_contact_only);
# - scripts/ws_load.sh: FK messages pipelined over GET /ws (and a short IK tracking part);
# and the median over the rounds of each ratio is compared. The reference is code the project
# does not change: python3's json.loads of a fixed document of 20,000 joint vectors (numbers
# parsed and objects allocated, as a request's body is), its CPU time the median of 5 runs. A
# ratio measured within one round cancels what a slow or loaded machine does to every workload
# alike; the median drops a round that a neighbour's build disturbed. (/healthz is not the
# reference: its CPU time per request moves with the load of the machine far more than the
# paths' does.)
#
#   scripts/perf_guard.sh                          # check against scripts/perf_baseline.json
#   ROUNDS=6 UPDATE=1 scripts/perf_guard.sh        # measure and write the baseline
#   BIN=../old/target/release/baxter-kinematics scripts/perf_guard.sh   # another server binary
#
# Needs the release binary and example (cargo build --release; cargo build --release --example
# ws_load), wrk and python3. Traffic goes to 127.0.0.1 only; every run is bounded in time.
set -euo pipefail
cd "$(dirname "$0")/.."

ROUNDS=${ROUNDS:-4}
BASELINE=${BASELINE:-scripts/perf_baseline.json}
UPDATE=${UPDATE:-0}
export BIN=${BIN:-target/release/baxter-kinematics}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

# The reference: ms of CPU time of one json.loads of a fixed document (median of 5 runs).
reference() {
  python3 - <<'PY'
import json, random, statistics, time
rng = random.Random(1)
doc = json.dumps({"configurations": [{"left": [round(rng.uniform(-3, 3), 6) for _ in range(7)]} for _ in range(20000)]})
def once():
    t = time.process_time()
    json.loads(doc)
    return time.process_time() - t
once()
print(f"{statistics.median(once() for _ in range(5)) * 1e3:.3f}")
PY
}

echo "== perf guard: $ROUNDS rounds, server $BIN, baseline $BASELINE"
for round in $(seq 1 "$ROUNDS"); do
  reference >"$OUT/reference.$round"
  DURATION=2 SOAK=1 GOALS=report scripts/load.sh >"$OUT/load.$round" 2>&1 ||
    { cat "$OUT/load.$round"; echo "perf_guard: scripts/load.sh failed" >&2; exit 1; }
  reference >>"$OUT/reference.$round"
  BATCH=10000 SECONDS_=3 GOALS=report scripts/collision_load.sh >"$OUT/collision.$round" 2>&1 ||
    { cat "$OUT/collision.$round"; echo "perf_guard: scripts/collision_load.sh failed" >&2; exit 1; }
  reference >>"$OUT/reference.$round"
  FK_SECONDS=2 IK_SECONDS=0.3 GOALS=report scripts/ws_load.sh >"$OUT/ws.$round" 2>&1 ||
    { cat "$OUT/ws.$round"; echo "perf_guard: scripts/ws_load.sh failed" >&2; exit 1; }
  echo "round $round done"
done

python3 - "$OUT" "$ROUNDS" "$BASELINE" "$UPDATE" "${TOLERANCE:-}" <<'PY'
import json, re, statistics, sys

out, rounds, baseline_path, update, tolerance = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4] == "1", sys.argv[5]

def text(name, r):
    return open(f"{out}/{name}.{r}").read()

def load_costs(r):
    """µs of server CPU per request (healthz, fk_single) or per configuration (fk_batch)."""
    costs = {}
    for line in text("load", r).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 10 and cells[0] in ("healthz", "fk_single", "fk_batch"):
            costs[cells[0]] = float(cells[8])
    return costs

def collision_cost(r):
    m = re.search(r"server CPU per configuration ([0-9.]+) µs", text("collision", r))
    return float(m.group(1))

def ws_cost(r):
    """µs of server CPU per message over the whole ws run (FK pipelined, then IK at 1 kHz)."""
    t = text("ws", r)
    messages = sum(int(m) for m in re.findall(r"^\| (?:fk pipelined|ik tracking)[^|]*\| (\d+) \|", t, re.M))
    cpu = float(re.search(r"server CPU over the run: ([0-9.]+) s", t).group(1))
    return cpu / messages * 1e6

PATHS = {
    "fk_single": "single POST /fk, CPU per request",
    "fk_batch": "batch POST /fk (10,000), CPU per configuration",
    "collision_batch": "batch POST /collision yes/no (10,000), CPU per configuration",
    "ws_fk": "GET /ws FK messages, CPU per message",
}
ratios = {p: [] for p in PATHS}
absolute = {p: [] for p in list(PATHS) + ["healthz", "reference"]}
for r in range(1, rounds + 1):
    ref = statistics.median(float(x) for x in text("reference", r).split())
    c = load_costs(r)
    costs = {"healthz": c["healthz"], "fk_single": c["fk_single"], "fk_batch": c["fk_batch"],
             "collision_batch": collision_cost(r), "ws_fk": ws_cost(r), "reference": ref}
    for p, v in costs.items():
        absolute[p].append(v)
    for p in PATHS:
        ratios[p].append(costs[p] / ref)
median = {p: statistics.median(v) for p, v in ratios.items()}

if update:
    doc = {
        "about": "Server CPU µs per item of each hot path divided by the CPU ms of the fixed reference "
                 "workload in the same round (medians over rounds), as scripts/perf_guard.sh measures "
                 "them; the guard fails when a path's ratio grows past baseline / (1 - tolerance).",
        "tolerance": 0.25,
        "rounds": rounds,
        "ratios": {p: round(v, 5) for p, v in median.items()},
        "reference_ms_when_measured": round(statistics.median(absolute["reference"]), 3),
        "cpu_us_per_item_when_measured": {p: round(statistics.median(absolute[p]), 3) for p in PATHS},
    }
    open(baseline_path, "w").write(json.dumps(doc, indent=2) + "\n")
    print(f"wrote {baseline_path}")

base = json.load(open(baseline_path))
tol = float(tolerance) if tolerance else base["tolerance"]
print()
print(f"reference: {statistics.median(absolute['reference']):.3f} ms of CPU (median over rounds); "
      f"GET /healthz (64 connections): {statistics.median(absolute['healthz']):.2f} µs of server CPU per request")
print()
print(f"| path | CPU µs per item (median) | ratio to the reference per round | median | baseline | limit | speed vs baseline |")
print("| --- | ---: | --- | ---: | ---: | ---: | ---: |")
failed = []
for p, what in PATHS.items():
    b = base["ratios"][p]
    limit = b / (1 - tol)
    speed = b / median[p]
    per_round = " ".join(f"{x:.4f}" for x in ratios[p])
    print(f"| {what} | {statistics.median(absolute[p]):.3f} | {per_round} | {median[p]:.4f} | {b:.4f} | {limit:.4f} | {speed:.0%} |")
    if median[p] > limit:
        failed.append(f"{p} is {1 - speed:.0%} slower than its baseline (ratio {median[p]:.4f} > {limit:.4f})")
print("\nCPU µs per item in each round: " + "; ".join(
    f"{p} " + " ".join(f"{x:.3f}" for x in v) for p, v in absolute.items()))
if failed:
    print("FAIL: " + "; ".join(failed))
    sys.exit(1)
print(f"perf guard: every hot path within {tol:.0%} of its baseline")
PY
