#!/usr/bin/env bash
# Smoke test of the release binary exactly as the container image runs it.
#
# docker/Dockerfile's runtime stage is read by scripts/image_config.py (ENV, USER, ENTRYPOINT,
# CMD, HEALTHCHECK), so this cannot drift from the image. The binary is copied to the image's
# path under a scratch root and started with only the image's environment (env -i), as the
# image's user when this runs as root and setpriv exists, from /. One deviation: BAXTER_LISTEN is
# 127.0.0.1:PORT instead of the image's 0.0.0.0:8080 (inside a container that is its own network;
# here we stay on loopback). Then: wait for /readyz, run the image's HEALTHCHECK command, check a
# /fk answer against the Pinocchio reference, the request id and JSON logs, /metrics, and that
# SIGTERM ends the process cleanly (exit 0). Needs python3.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
PORT=${PORT:-18280}
[ -x "$BIN" ] || { echo "smoke: $BIN not built (cargo build --release)" >&2; exit 2; }
eval "$(python3 scripts/image_config.py docker/Dockerfile)"

ROOT=$(mktemp -d)
SERVER_PID=
cleanup() {
  if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then kill -KILL "$SERVER_PID" || true; fi
  rm -rf "$ROOT"
}
trap cleanup EXIT
chmod 755 "$ROOT"

ENTRY=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])[0])' "$IMAGE_ENTRYPOINT")
mkdir -p "$ROOT$(dirname "$ENTRY")"
install -m 0755 "$BIN" "$ROOT$ENTRY"
mapfile -t CMD < <(python3 -c 'import json,sys; [print(w) for w in json.loads(sys.argv[1])]' "$IMAGE_CMD")
mapfile -t HEALTH < <(python3 -c 'import json,sys; [print(w) for w in json.loads(sys.argv[1])]' "$IMAGE_HEALTHCHECK")
[ "${HEALTH[0]}" = "$ENTRY" ] || { echo "smoke: HEALTHCHECK does not run the image's binary" >&2; exit 1; }
HEALTH[0]="$ROOT$ENTRY"
read -r -a ENVS <<<"$IMAGE_ENV"
ENVS+=("BAXTER_LISTEN=127.0.0.1:$PORT")
AS_USER=()
if [ "$(id -u)" = 0 ] && command -v setpriv >/dev/null && [ -n "$IMAGE_USER" ]; then
  AS_USER=(setpriv --reuid "${IMAGE_USER%%:*}" --regid "${IMAGE_USER##*:}" --clear-groups)
fi
echo "smoke: ${AS_USER[*]:+${AS_USER[*]} }env -i ${ENVS[*]} $ENTRY ${CMD[*]}"

(cd / && exec "${AS_USER[@]}" env -i "${ENVS[@]}" "$ROOT$ENTRY" "${CMD[@]}") 2>"$ROOT/stderr.log" &
SERVER_PID=$!

ok=
for _ in $(seq 1 100); do
  if env -i "${ENVS[@]}" "${HEALTH[@]}" >/dev/null 2>&1; then ok=1; break; fi
  kill -0 "$SERVER_PID" 2>/dev/null || { cat "$ROOT/stderr.log" >&2; echo "smoke: the server exited" >&2; exit 1; }
  sleep 0.1
done
[ -n "$ok" ] || { cat "$ROOT/stderr.log" >&2; echo "smoke: the HEALTHCHECK never passed" >&2; exit 1; }
echo "smoke: HEALTHCHECK passes: $(env -i "${ENVS[@]}" "${HEALTH[@]}")"

python3 - "http://127.0.0.1:$PORT" tests/fixtures/vectors/baxter_left_arm_ref.json <<'PY'
import json, sys, urllib.request
base, ref = sys.argv[1], json.load(open(sys.argv[2]))
def call(path, body=None, headers={}):
    req = urllib.request.Request(base + path, data=None if body is None else json.dumps(body).encode(),
                                 headers={"content-type": "application/json", **headers})
    with urllib.request.urlopen(req, timeout=10) as r:
        return r.status, dict(r.headers), r.read()
status, _, body = call("/readyz")
assert status == 200 and json.loads(body)["status"] == "ok", body
sample = ref["samples"][0]
status, headers, body = call("/fk", {"arm": "left", "joints": sample["q"], "check_limits": False}, {"x-request-id": "smoke-1"})
assert status == 200, status
assert headers.get("x-request-id") == "smoke-1", headers
pose = json.loads(body)["pose"]
t = sample["T_torso_hand"]
err = max(abs(pose["position"][k] - t[i][3]) for i, k in enumerate("xyz"))
err = max(err, max(abs(pose["rotation"][i][j] - t[i][j]) for i in range(3) for j in range(3)))
assert err < 1e-9, f"/fk differs from the reference by {err}"
status, _, metrics = call("/metrics")
assert b'http_requests_total{method="POST",route="/fk",status="200"} 1' in metrics, metrics[:500]
print(f"smoke: /readyz ok; /fk matches the reference to {err:.1e}; request id echoed; /metrics counts it")
PY

kill -TERM "$SERVER_PID"
set +e
wait "$SERVER_PID"
code=$?
set -e
SERVER_PID=
python3 - "$ROOT/stderr.log" "$code" <<'PY'
import json, sys
lines = [l for l in open(sys.argv[1]) if l.strip()]
logs = [json.loads(l) for l in lines]  # every line is JSON (BAXTER_LOG_FORMAT=json)
msgs = [l["fields"].get("message") for l in logs]
assert "serving" in msgs and "stopped" in msgs, msgs
assert any(l.get("span", {}).get("request_id") == "smoke-1" for l in logs), "no log line with the request id"
assert sys.argv[2] == "0", f"exit status {sys.argv[2]} after SIGTERM"
print(f"smoke: {len(logs)} JSON log lines; SIGTERM -> clean exit 0")
PY
echo "smoke: passed"
