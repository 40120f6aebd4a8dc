#!/usr/bin/env bash
# HTTP load test of the release binary on loopback, with wrk, bounded in time.
#
# In one run, against one server: GET /healthz (the baseline), single POST /fk, POST /fk batches,
# POST /ik (skipped when the route is absent), then a soak (single and batch /fk at once) with the
# server's RSS before and after. Prints a table (throughput, p50/p99 latency, errors) and checks:
# zero errors and non-2xx answers, RSS growth within RSS_SLACK_KB, and with GOALS=enforce (the
# default) single /fk >= 0.8x /healthz and batch FK >= 1,000,000 configurations/s.
#
#   scripts/load.sh                       # 10 s per case, 60 s soak
#   DURATION=3 SOAK=10 GOALS=report scripts/load.sh   # the short CI run
#
# Needs wrk (Debian: apt-get install wrk) and python3. Traffic goes to 127.0.0.1 only.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
PORT=${PORT:-18190}
DURATION=${DURATION:-10}
SOAK=${SOAK:-60}
CONNS=${CONNS:-64}
THREADS=${THREADS:-2}
BATCH=${BATCH:-10000}
BATCH_CONNS=${BATCH_CONNS:-4}
GOALS=${GOALS:-enforce}
RSS_SLACK_KB=${RSS_SLACK_KB:-16384}
ADDR="127.0.0.1:$PORT"
URL="http://$ADDR"

command -v wrk >/dev/null || { echo "load.sh: wrk is not installed (apt-get install wrk)" >&2; exit 2; }
[ -x "$BIN" ] || { echo "load.sh: $BIN not built (cargo build --release)" >&2; exit 2; }

WORK=$(mktemp -d)
# shellcheck source=scripts/lib/server.sh
. scripts/lib/server.sh

# Request bodies: configurations inside the joint limits (from /robot), fixed seed.
server_start "$BIN" "$ADDR" "$BATCH" "$WORK/server.log"

python3 - "$URL" "$WORK" "$BATCH" <<'PY'
import json, random, sys, urllib.request
url, work, batch = sys.argv[1], sys.argv[2], int(sys.argv[3])
robot = json.load(urllib.request.urlopen(url + "/robot"))
limits = [(j["lower"], j["upper"]) for j in robot["arms"]["left"]["joints"]]
rng = random.Random(7)
def q():
    return [round(rng.uniform(lo + 0.01, hi - 0.01), 6) for lo, hi in limits]
json.dump({"joints": q()}, open(f"{work}/fk.json", "w"))
json.dump({"configurations": [q() for _ in range(batch)]}, open(f"{work}/fk_batch.json", "w"))
# An IK target: the FK pose of a configuration, so it is reachable.
req = urllib.request.Request(url + "/fk", data=json.dumps({"joints": q()}).encode(), headers={"content-type": "application/json"})
pose = json.load(urllib.request.urlopen(req))["pose"]
json.dump({"target": {"position": pose["position"], "orientation": pose["orientation"]}}, open(f"{work}/ik.json", "w"))
doc = json.load(urllib.request.urlopen(url + "/openapi.json"))
open(f"{work}/has_ik", "w").write("yes" if "/ik" in doc["paths"] else "no")
PY

rss_kb() { awk '/^VmRSS/ {print $2}' "/proc/$SERVER_PID/status"; }

# The server's CPU time (user + system, clock ticks) and the machine's stolen time (ticks of all
# CPUs: time a virtual machine's CPUs waited for the host), so that a case can be judged by the
# CPU it cost as well as by its throughput on a shared machine.
server_ticks() { awk '{print $14 + $15}' "/proc/$SERVER_PID/stat"; }
steal_ticks() { awk '/^cpu / {print $9}' /proc/stat; }
all_ticks() { awk '/^cpu / {s = 0; for (i = 2; i <= NF; i++) s += $i; print s}' /proc/stat; }

run() { # name path body-file connections seconds
  local name=$1 path=$2 body=$3 conns=$4 secs=$5
  local cpu0 st0 all0 line
  cpu0=$(server_ticks) st0=$(steal_ticks) all0=$(all_ticks)
  line=$(CASE=$name BODY_FILE=$body wrk -t "$THREADS" -c "$conns" -d "${secs}s" --timeout 10s \
    -s scripts/wrk-report.lua "$URL$path" | grep '^RESULT')
  echo "$line $(( $(server_ticks) - cpu0 )) $(( $(steal_ticks) - st0 )) $(( $(all_ticks) - all0 ))" \
    | tee -a "$WORK/results"
}

echo "== load: $DURATION s per case, $CONNS connections, $THREADS wrk threads, batch $BATCH; server $BIN"
run warmup /fk "$WORK/fk.json" "$CONNS" 2 >/dev/null
run healthz /healthz "" "$CONNS" "$DURATION"
run fk_single /fk "$WORK/fk.json" "$CONNS" "$DURATION"
run fk_batch /fk "$WORK/fk_batch.json" "$BATCH_CONNS" "$DURATION"
if [ "$(cat "$WORK/has_ik")" = yes ]; then
  run ik_single /ik "$WORK/ik.json" "$CONNS" "$DURATION"
else
  echo "(POST /ik is not routed: skipped)"
fi

RSS_BEFORE=$(rss_kb)
echo "== soak: $SOAK s of single and batch /fk at once; RSS before ${RSS_BEFORE} kB"
CASE=soak_single BODY_FILE="$WORK/fk.json" wrk -t 1 -c "$CONNS" -d "${SOAK}s" --timeout 10s \
  -s scripts/wrk-report.lua "$URL/fk" | grep '^RESULT' >"$WORK/soak1" &
SOAK1=$!
CASE=soak_batch BODY_FILE="$WORK/fk_batch.json" wrk -t 1 -c 2 -d "${SOAK}s" --timeout 10s \
  -s scripts/wrk-report.lua "$URL/fk" | grep '^RESULT' >"$WORK/soak2"
wait "$SOAK1"
# (The two soak clients share the server: no CPU split between them.)
sed 's/$/ 0 0 0/' "$WORK/soak1" "$WORK/soak2" | tee -a "$WORK/results"
sleep 6 # one metrics upkeep period
RSS_AFTER=$(rss_kb)

python3 - "$WORK/results" "$BATCH" "$RSS_BEFORE" "$RSS_AFTER" "$RSS_SLACK_KB" "$GOALS" <<'PY'
import sys
path, batch, before, after, slack, goals = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]), sys.argv[6]
import os
hz = os.sysconf("SC_CLK_TCK")
rows = {}
for line in open(path):
    _, name, n, rps, p50, p99, errors, non2xx, cpu, steal, total = line.split()
    rows[name] = dict(n=int(n), rps=float(rps), p50=float(p50), p99=float(p99), errors=int(errors),
                      non2xx=int(non2xx), cpu=int(cpu) / hz, steal=int(steal) / max(int(total), 1))
print()
print("| case | requests | requests/s | configurations/s | p50 ms | p99 ms | errors | non-2xx | server CPU µs per configuration | CPU stolen by the host |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for name, r in rows.items():
    per = batch if "batch" in name else 1
    cost = f"{r['cpu'] / (r['n'] * per) * 1e6:.2f}" if r["cpu"] else "-"
    stolen = f"{100 * r['steal']:.0f} %" if r["cpu"] else "-"
    print(f"| {name} | {r['n']} | {r['rps']:.0f} | {r['rps'] * per:.0f} | {r['p50']:.2f} | {r['p99']:.2f} | {r['errors']} | {r['non2xx']} | {cost} | {stolen} |")
growth = after - before
print(f"\nRSS before the soak {before} kB, after {after} kB (growth {growth:+d} kB, allowed {slack} kB)")
ratio = rows["fk_single"]["rps"] / rows["healthz"]["rps"]
configs = rows["fk_batch"]["rps"] * batch
print(f"single /fk / /healthz = {ratio:.2f} (goal >= 0.80); batch FK = {configs:,.0f} configurations/s (goal >= 1,000,000)")
b = rows["fk_batch"]
if b["cpu"]:
    per_core = b["n"] * batch / b["cpu"]
    print(f"batch FK cost the server {b['cpu'] / (b['n'] * batch) * 1e6:.2f} µs of CPU per configuration "
          f"({per_core:,.0f} configurations per CPU-second); the host stole {100 * b['steal']:.0f} % of the CPU time")
failed = []
if any(r["errors"] or r["non2xx"] for r in rows.values()):
    failed.append("errors or non-2xx answers")
if growth > slack:
    failed.append("RSS grew during the soak")
if goals == "enforce":
    if ratio < 0.8:
        failed.append("single /fk below 0.8x /healthz")
    if configs < 1_000_000:
        failed.append("batch FK below 1,000,000 configurations/s")
if failed:
    print("FAIL: " + "; ".join(failed))
    sys.exit(1)
print("load: all checks passed")
PY
