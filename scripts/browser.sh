#!/usr/bin/env bash
# The viewer in a real browser: installs Debian's chromium and chromium-driver when missing and
# selenium (PyPI) into a venv under target/, starts the release binary on loopback and runs
# tests/browser/test_viewer.py against it (checks, performance numbers, a screenshot in
# target/browser/viewer.png), then tests/browser/test_viewer_head_shapes.py (head_pan, the
# collision-shape view), then tests/browser/test_viewer_waiting.py (what a waiting page says). README_SCREENSHOT=docs/viewer.png also refreshes the README's
# picture. GOALS=report prints a missed performance goal instead of failing (a busy host).
# Exit status: non-zero if either test failed.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
PORT=${PORT:-18290}
VENV=target/browser-venv
[ -x "$BIN" ] || { echo "browser: $BIN not built (cargo build --release)" >&2; exit 2; }

if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null
fi
if [ ! -x "$VENV/bin/python" ] || ! "$VENV/bin/python" -c 'import selenium' 2>/dev/null; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet --disable-pip-version-check selenium==4.51.0
fi

WORK=$(mktemp -d)
# shellcheck source=scripts/lib/server.sh
. scripts/lib/server.sh
server_start "$BIN" "127.0.0.1:$PORT" 10000 "$WORK/server.log"
# A second server that wants a bearer token: the page must load and then send it.
AUTH_PORT=$((PORT + 1))
AUTH_TOKEN=browser-test-token
RUST_LOG=warn "$BIN" serve --listen "127.0.0.1:$AUTH_PORT" --auth-token "$AUTH_TOKEN" >"$WORK/auth.log" 2>&1 &
AUTH_PID=$!
trap 'kill -TERM "$AUTH_PID" 2>/dev/null || true; cleanup' EXIT
for _ in $(seq 1 100); do "$BIN" healthcheck --listen "127.0.0.1:$AUTH_PORT" --timeout-ms 200 >/dev/null 2>&1 && break; sleep 0.1; done
mkdir -p target/browser
args=(--screenshot target/browser/viewer.png --auth-base "http://127.0.0.1:$AUTH_PORT" --auth-token "$AUTH_TOKEN")
[ -n "${README_SCREENSHOT:-}" ] && args+=(--readme-screenshot "$README_SCREENSHOT")
status=0
"$VENV/bin/python" tests/browser/test_viewer.py "http://127.0.0.1:$PORT" "${args[@]}" || status=$?
# The head (head_pan) and the collision-shape view; the slider's frame and readout latencies.
"$VENV/bin/python" tests/browser/test_viewer_head_shapes.py "http://127.0.0.1:$PORT" || status=$?
# A page that waits says what for: the model held back, WebGL off, virtual time.
"$VENV/bin/python" tests/browser/test_viewer_waiting.py "http://127.0.0.1:$PORT" || status=$?
if [ "$status" != 0 ]; then
  echo "browser: server log (last lines):" >&2
  tail -n 20 "$WORK/server.log" >&2 || true
fi
exit "$status"
