#!/usr/bin/env bash
# Paired A/B of batch FK throughput: two or more server binaries take turns against one wrk set-up
# on loopback (batches of BATCH configurations, 4 connections, DURATION s), ROUNDS times, so that
# each round compares them under the same conditions of a shared machine. Prints configurations/s
# and the server's CPU time per configuration (user + system, from /proc) per binary and round.
#
#   git worktree add ../before REV && (cd ../before && cargo build --release)
#   scripts/ab_batch.sh ../before/target/release/baxter-kinematics target/release/baxter-kinematics
#
# Needs wrk and python3. Traffic goes to 127.0.0.1 only.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: scripts/ab_batch.sh BINARY [BINARY ...]" >&2; exit 2; }
command -v wrk >/dev/null || { echo "ab_batch.sh: wrk is not installed (apt-get install wrk)" >&2; exit 2; }
PORT=${PORT:-18191}
ROUNDS=${ROUNDS:-4}
DURATION=${DURATION:-6}
BATCH=${BATCH:-10000}
HZ=$(getconf CLK_TCK)
WORK=$(mktemp -d)
# shellcheck source=scripts/lib/server.sh
. scripts/lib/server.sh
start() { server_start "$1" "127.0.0.1:$PORT" "$BATCH" "$WORK/server.log"; }
stop() { server_stop; }

# The batch body of scripts/load.sh: configurations inside the joint limits, fixed seed.
start "$1"
python3 - "http://127.0.0.1:$PORT" "$WORK/fk_batch.json" "$BATCH" <<'PY'
import json, random, sys, urllib.request
url, out, batch = sys.argv[1], sys.argv[2], int(sys.argv[3])
robot = json.load(urllib.request.urlopen(url + "/robot"))
limits = [(j["lower"], j["upper"]) for j in robot["arms"]["left"]["joints"]]
rng = random.Random(7)
json.dump({"configurations": [[round(rng.uniform(lo + 0.01, hi - 0.01), 6) for lo, hi in limits]
                              for _ in range(batch)]}, open(out, "w"))
PY
stop

for round in $(seq 1 "$ROUNDS"); do
  printf "round %d" "$round"
  for bin in "$@"; do
    start "$bin"
    CASE=warmup BODY_FILE="$WORK/fk_batch.json" wrk -t 2 -c 4 -d 1s -s scripts/wrk-report.lua \
      "http://127.0.0.1:$PORT/fk" >/dev/null
    cpu0=$(awk '{print $14 + $15}' "/proc/$SERVER_PID/stat")
    line=$(CASE=batch BODY_FILE="$WORK/fk_batch.json" wrk -t 2 -c 4 -d "${DURATION}s" --timeout 10s \
      -s scripts/wrk-report.lua "http://127.0.0.1:$PORT/fk" | grep '^RESULT')
    cpu1=$(awk '{print $14 + $15}' "/proc/$SERVER_PID/stat")
    stop
    echo "$line" | awk -v bin="$bin" -v ticks=$((cpu1 - cpu0)) -v hz="$HZ" -v batch="$BATCH" \
      '{ configs = $3 * batch; printf " | %s: %d configurations/s, %.2f µs CPU per configuration, %d errors",
         bin, $4 * batch, ticks / hz / configs * 1e6, $7 + $8 }'
  done
  echo
done
