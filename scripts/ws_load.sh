#!/usr/bin/env bash
# WebSocket load of GET /ws on loopback, beside scripts/load.sh: one connection, FK messages
# pipelined (goal >= 50,000/s), then IK tracking at 1 kHz, one in flight (goal: p99 round trip
# <= 1 ms). The load generator is examples/ws_load.rs (tokio-tungstenite); this script starts the
# release server, runs it, and reports the server's CPU time too. Bounded in time.
#
#   scripts/ws_load.sh                                   # 5 s of each, goals reported
#   FK_SECONDS=2 IK_SECONDS=2 GOALS=enforce scripts/ws_load.sh
#
# Needs the release binary and example: cargo build --release --bins --examples (or just
# `cargo build --release --example ws_load` beside the binary).
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
LOADGEN=${LOADGEN:-target/release/examples/ws_load}
PORT=${PORT:-18540}
FK_SECONDS=${FK_SECONDS:-5}
IK_SECONDS=${IK_SECONDS:-5}
IK_HZ=${IK_HZ:-1000}
WINDOW=${WINDOW:-256}
GOALS=${GOALS:-report}
ADDR="127.0.0.1:$PORT"

[ -x "$BIN" ] || { echo "ws_load.sh: $BIN not built (cargo build --release)" >&2; exit 2; }
[ -x "$LOADGEN" ] || { echo "ws_load.sh: $LOADGEN not built (cargo build --release --example ws_load)" >&2; exit 2; }

WORK=$(mktemp -d)
# shellcheck source=scripts/lib/server.sh
. scripts/lib/server.sh
server_start "$BIN" "$ADDR" 10000 "$WORK/server.log"

hz=$(getconf CLK_TCK)
cpu0=$(awk '{print $14 + $15}' "/proc/$SERVER_PID/stat")
"$LOADGEN" --addr "$ADDR" --window "$WINDOW" --fk-seconds "$FK_SECONDS" --ik-seconds "$IK_SECONDS" \
  --ik-hz "$IK_HZ" --goals "$GOALS"
cpu1=$(awk '{print $14 + $15}' "/proc/$SERVER_PID/stat")
awk -v t=$((cpu1 - cpu0)) -v hz="$hz" 'BEGIN { printf "server CPU over the run: %.2f s\n", t / hz }'
