# shellcheck shell=bash
# Shared by scripts/load.sh and scripts/ab_batch.sh: a server on loopback set up for large
# batches, stopped again on exit. Source it after setting WORK (a scratch directory).
SERVER_PID=

server_start() { # binary address max-batch log-file
  RUST_LOG=warn "$1" serve --listen "$2" --max-batch "$3" --body-limit 67108864 \
    --max-concurrency 4096 >"$4" 2>&1 &
  SERVER_PID=$!
  for _ in $(seq 1 100); do "$1" healthcheck --listen "$2" --timeout-ms 200 >/dev/null 2>&1 && return 0; sleep 0.1; done
  "$1" healthcheck --listen "$2" >/dev/null
}

server_stop() {
  if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then kill -TERM "$SERVER_PID"; wait "$SERVER_PID" || true; fi
  SERVER_PID=
}

cleanup() {
  server_stop
  rm -rf "$WORK"
}
trap cleanup EXIT
