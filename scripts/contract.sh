#!/usr/bin/env bash
# Contract fuzzing with schemathesis against /openapi.json of the release binary on loopback.
#
# Two bounded runs (fixed seeds, EXAMPLES test cases per operation and phase, examples + coverage
# + fuzzing phases), every check but one:
#   1. no token configured: no 5xx, status codes, content types, headers and bodies all as the
#      document says, schema-violating requests rejected, unsupported methods answered 405;
#   2. with --auth-token, sending the token (the 401 layer in front of every operation).
# Disabled: positive_data_acceptance. It expects every schema-valid request to be accepted, but
# the schema cannot say everything the service checks: joint values must lie inside the arm's
# limits, exactly one of `joints` / `configurations` must be given, a quaternion must be near unit
# length, a rotation orthonormal. Those requests are schema-valid and correctly answered 422
# (documented on every operation), so this check would report the contract working as designed.
#
# Needs schemathesis (PyPI: pip install schemathesis==4.32.5); SCHEMATHESIS overrides the command.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
PORT=${PORT:-18480}
EXAMPLES=${EXAMPLES:-100}
ST=${SCHEMATHESIS:-schemathesis}
ADDR="127.0.0.1:$PORT"
SERVER_PID=
stop() {
  if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then kill -TERM "$SERVER_PID"; wait "$SERVER_PID" || true; fi
  SERVER_PID=
}
trap stop EXIT

start() {
  RUST_LOG=warn "$BIN" serve --listen "$ADDR" "$@" >"${TMPDIR:-/tmp}/contract-server.log" 2>&1 &
  SERVER_PID=$!
  for _ in $(seq 1 100); do "$BIN" healthcheck --listen "$ADDR" --timeout-ms 200 >/dev/null 2>&1 && return; sleep 0.1; done
  echo "contract: the server did not come up" >&2
  exit 1
}

# One worker: with two, hypothesis describes filter lambdas by `ast.parse` in two threads at once,
# which CPython 3.11 can fail with "AST constructor recursion depth mismatch" (a runtime error of
# the tool, not a finding).
common=(--checks all --exclude-checks positive_data_acceptance --workers 1 --request-timeout 30
        --phases examples,coverage,fuzzing)

echo "== schemathesis 1/2: no token, $EXAMPLES examples per operation"
start
"$ST" --no-color run "http://$ADDR/openapi.json" "${common[@]}" --max-examples "$EXAMPLES" --seed 20261213
stop

echo "== schemathesis 2/2: with a bearer token, $((EXAMPLES / 4)) examples per operation"
start --auth-token contract-token
"$ST" --no-color run "http://$ADDR/openapi.json" "${common[@]}" --max-examples "$((EXAMPLES / 4 + 1))" --seed 7 \
  -H "Authorization: Bearer contract-token"
stop
echo "contract: passed"
