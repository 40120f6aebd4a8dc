#!/usr/bin/env bash
# The typed Python client: regenerate it from openapi/openapi.json, check that the committed
# clients/python is what the generator makes, then call every operation of the document through
# it against the release binary on loopback (clients/tests/test_python_client.py, pytest).
#
#   scripts/client.sh            # check and test (CI)
#   scripts/client.sh --update   # after the document changed: rewrite clients/python, then test
#
# Tools (clients/requirements.txt, PyPI: openapi-python-client, pytest, websocket-client) go into
# a venv under target/. The server is started with a bearer token, so the client's
# authentication is exercised too. Traffic goes to 127.0.0.1 only. Prints the time of each stage.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
PORT=${PORT:-18530}
VENV=${VENV:-target/client-venv}
TOKEN=client-test-token
UPDATE=no
[ "${1:-}" = "--update" ] && UPDATE=yes
[ -x "$BIN" ] || { echo "client.sh: $BIN not built (cargo build --release)" >&2; exit 2; }

t0=$EPOCHREALTIME
stage() { awk -v a="$t0" -v b="$EPOCHREALTIME" -v s="$1" 'BEGIN { printf "== %s (%.1f s so far)\n", s, b - a }'; }

WORK=$(mktemp -d)
SERVER_PID=
cleanup() {
  if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then kill -TERM "$SERVER_PID"; wait "$SERVER_PID" || true; fi
  rm -rf "$WORK"
}
trap cleanup EXIT

stage "tools: $VENV from clients/requirements.txt"
want=$(sha256sum clients/requirements.txt | cut -d' ' -f1)
if [ "$(cat "$VENV/.requirements" 2>/dev/null)" != "$want" ]; then
  rm -rf "$VENV"
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet --disable-pip-version-check -r clients/requirements.txt
  echo "$want" >"$VENV/.requirements"
fi

stage "generate the client from openapi/openapi.json"
# The generator's formatting hooks call ruff from PATH: the venv's pinned one.
PATH="$PWD/$VENV/bin:$PATH" "$VENV/bin/openapi-python-client" generate --path openapi/openapi.json \
  --config clients/openapi-python-client.yaml --meta setup --fail-on-warning --output-path "$WORK/python" >"$WORK/generate.log" 2>&1 \
  || { cat "$WORK/generate.log" >&2; echo "client.sh: generation failed (or warned)" >&2; exit 1; }
rm -rf "$WORK/python/.ruff_cache"
"$VENV/bin/python" clients/fix_generated.py "$WORK/python/baxter_kinematics_client"

if [ "$UPDATE" = yes ]; then
  rm -rf clients/python
  cp -r "$WORK/python" clients/python
  echo "client.sh: clients/python rewritten"
elif ! diff -r -q clients/python "$WORK/python" >"$WORK/diff" 2>&1; then
  cat "$WORK/diff" >&2
  echo "client.sh: clients/python is not what openapi/openapi.json generates: run scripts/client.sh --update and commit it" >&2
  exit 1
fi

stage "start $BIN on 127.0.0.1:$PORT"
RUST_LOG=warn "$BIN" serve --listen "127.0.0.1:$PORT" --auth-token "$TOKEN" >"$WORK/server.log" 2>&1 &
SERVER_PID=$!
for _ in $(seq 1 100); do "$BIN" healthcheck --listen "127.0.0.1:$PORT" --timeout-ms 200 >/dev/null 2>&1 && break; sleep 0.1; done
"$BIN" healthcheck --listen "127.0.0.1:$PORT" >/dev/null

stage "every operation through the typed client (pytest)"
status=0
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH="$PWD/clients/python" BAXTER_URL="http://127.0.0.1:$PORT" BAXTER_TOKEN="$TOKEN" \
  "$VENV/bin/python" -m pytest -q -p no:cacheprovider clients/tests || status=$?
[ "$status" -eq 0 ] || { tail -20 "$WORK/server.log" >&2; }
stage "done"
exit "$status"
