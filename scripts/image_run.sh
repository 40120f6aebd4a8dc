#!/usr/bin/env bash
# Runs the image written by scripts/image.sh as a container runtime would, without one (no Docker
# engine here, and podman's crun cannot set rlimits in this sandbox): the archive is unpacked by
# buildah into a working container whose root filesystem is mounted, and the image's ENTRYPOINT +
# CMD are started in a chroot of it as the image's USER, with exactly the image's environment
# (`env -i`), all read from `buildah inspect` (not from the Dockerfile). One deviation:
# BAXTER_LISTEN is 127.0.0.1:PORT instead of the image's 0.0.0.0:8080 (a container has its own
# network namespace; this shares the host's, so it stays on loopback).
#
# Then: the image's configuration is compared with docker/Dockerfile's runtime stage
# (scripts/check_deploy.py --image), /readyz must answer, a /fk answer must match the Pinocchio
# reference, the image's HEALTHCHECK command must pass when run inside the chroot, and SIGTERM
# with a request in flight must let that request finish (200, complete body) before the process
# exits 0. Reports the image's size (archive and unpacked; goal <= 25 MB). Needs root and python3.
set -euo pipefail
cd "$(dirname "$0")/.."

ARCHIVE=${ARCHIVE:-target/image/baxter-kinematics.oci.tar}
PORT=${PORT:-18290}
GOAL_MB=${GOAL_MB:-25}
[ -f "$ARCHIVE" ] || { echo "image-run: $ARCHIVE missing (scripts/image.sh)" >&2; exit 2; }

WORK=$(mktemp -d)
CTR=
SERVER_PID=
cleanup() {
  if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then kill -KILL "$SERVER_PID" || true; fi
  if [ -n "$CTR" ]; then
    buildah umount "$CTR" >/dev/null 2>&1 || true
    buildah rm "$CTR" >/dev/null 2>&1 || true
  fi
  rm -rf "$WORK"
}
trap cleanup EXIT

CTR=$(buildah from --quiet --pull-always "oci-archive:$ARCHIVE")
MNT=$(buildah mount "$CTR")
buildah inspect --type container "$CTR" >"$WORK/inspect.json"

# The image's own configuration: entrypoint + cmd, user, environment, health check.
python3 - "$WORK/inspect.json" "$WORK" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
oci, docker = d["OCIv1"]["config"], d["Docker"]["config"]
health = (docker.get("Healthcheck") or {}).get("Test") or []
assert health[:1] == ["CMD"], f"the image has no exec-form HEALTHCHECK: {health}"
out = sys.argv[2]
for name, words in [("argv", oci["Entrypoint"] + (oci.get("Cmd") or [])), ("env", oci["Env"]),
                    ("health", health[1:])]:
    with open(f"{out}/{name}", "w") as f:
        f.write("".join(w + "\0" for w in words))
open(f"{out}/user", "w").write(oci["User"])
PY
mapfile -d '' -t ARGV <"$WORK/argv"
mapfile -d '' -t ENVS <"$WORK/env"
mapfile -d '' -t HEALTH <"$WORK/health"
USER_SPEC=$(cat "$WORK/user")
[ "$USER_SPEC" = "65532:65532" ] || { echo "image-run: the image's user is '$USER_SPEC', not 65532:65532" >&2; exit 1; }
for i in "${!ENVS[@]}"; do [[ ${ENVS[$i]} == BAXTER_LISTEN=* ]] && unset "ENVS[$i]"; done
ENVS=("${ENVS[@]}" "BAXTER_LISTEN=127.0.0.1:$PORT")
run_in_image() { env -i "${ENVS[@]}" chroot --userspec="$USER_SPEC" "$MNT" "$@"; }

python3 scripts/check_deploy.py --image "$WORK/inspect.json" --rootfs "$MNT"

echo "image-run: env -i ${ENVS[*]} chroot --userspec=$USER_SPEC <rootfs> ${ARGV[*]}"
(cd / && exec env -i "${ENVS[@]}" chroot --userspec="$USER_SPEC" "$MNT" "${ARGV[@]}") 2>"$WORK/stderr.log" &
SERVER_PID=$!

ok=
for _ in $(seq 1 100); do
  if run_in_image "${HEALTH[@]}" >/dev/null 2>&1; then ok=1; break; fi
  kill -0 "$SERVER_PID" 2>/dev/null || { cat "$WORK/stderr.log" >&2; echo "image-run: the server exited" >&2; exit 1; }
  sleep 0.1
done
[ -n "$ok" ] || { cat "$WORK/stderr.log" >&2; echo "image-run: the HEALTHCHECK never passed" >&2; exit 1; }
echo "image-run: HEALTHCHECK inside the image (${HEALTH[*]}) as $USER_SPEC: $(run_in_image "${HEALTH[@]}")"
owner=$(awk '/^Uid:/ {print $2 ":" $3}' "/proc/$SERVER_PID/status")
[ "$owner" = "65532:65532" ] || { echo "image-run: the server runs as uid $owner" >&2; exit 1; }

# /readyz, a /fk answer against the reference, then SIGTERM while a request is half sent.
python3 - "127.0.0.1:$PORT" tests/fixtures/vectors/baxter_left_arm_ref.json "$SERVER_PID" <<'PY'
import json, os, signal, socket, sys, time, urllib.request
addr, ref, pid = sys.argv[1], json.load(open(sys.argv[2])), int(sys.argv[3])
base = "http://" + addr
def call(path, body=None):
    req = urllib.request.Request(base + path, data=None if body is None else json.dumps(body).encode(),
                                 headers={"content-type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:
        return r.status, r.read()
status, body = call("/readyz")
assert status == 200 and json.loads(body)["status"] == "ok", body
sample = ref["samples"][0]
status, body = call("/fk", {"arm": "left", "joints": sample["q"], "check_limits": False})
assert status == 200, status
pose, t = json.loads(body)["pose"], sample["T_torso_hand"]
err = max(abs(pose["position"][k] - t[i][3]) for i, k in enumerate("xyz"))
err = max(err, max(abs(pose["rotation"][i][j] - t[i][j]) for i in range(3) for j in range(3)))
assert err < 1e-9, f"/fk differs from the reference by {err}"
print(f"image-run: /readyz ok; /fk matches the Pinocchio reference to {err:.1e}")

# In flight: the head and half the body of a batch are sent, then SIGTERM, then the rest.
configs = [[0.0, -0.5, 0.0, 1.0, 0.0, (i % 100) * 0.01, 0.0] for i in range(2000)]
payload = json.dumps({"configurations": configs}).encode()
host, port = addr.split(":")
s = socket.create_connection((host, int(port)), timeout=20)
s.sendall(f"POST /fk HTTP/1.1\r\nHost: {addr}\r\ncontent-type: application/json\r\n"
          f"content-length: {len(payload)}\r\nconnection: close\r\n\r\n".encode() + payload[:len(payload) // 2])
time.sleep(0.3)
os.kill(pid, signal.SIGTERM)
time.sleep(0.3)
alive = os.path.exists(f"/proc/{pid}") and open(f"/proc/{pid}/stat").read().split()[2] != "Z"
assert alive, "the server exited before finishing the in-flight request"
refused = False
try:
    socket.create_connection((host, int(port)), timeout=2).close()
except OSError:
    refused = True
assert refused, "the listener still accepts connections after SIGTERM"
s.sendall(payload[len(payload) // 2:])
answer = b""
while chunk := s.recv(65536):
    answer += chunk
head, _, body = answer.partition(b"\r\n\r\n")
assert head.startswith(b"HTTP/1.1 200"), head[:200]
if b"transfer-encoding: chunked" in head.lower():
    raw, body = body, b""
    while raw:
        size, _, raw = raw.partition(b"\r\n")
        n = int(size, 16)
        if n == 0:
            break
        body, raw = body + raw[:n], raw[n + 2:]
results = json.loads(body)["results"]
assert len(results) == 2000, len(results)
print("image-run: SIGTERM with a request in flight: no new connections, the request answered 200 with all 2000 results")
PY

set +e
wait "$SERVER_PID"
code=$?
set -e
SERVER_PID=
python3 - "$WORK/stderr.log" "$code" <<'PY'
import json, sys
logs = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
msgs = [l["fields"].get("message") for l in logs]
assert "serving" in msgs and "stopped" in msgs, msgs
assert sys.argv[2] == "0", f"exit status {sys.argv[2]} after SIGTERM"
print(f"image-run: {len(logs)} JSON log lines; exit status 0 after SIGTERM")
PY

archive=$(stat -c %s "$ARCHIVE")
unpacked=$(du -sb "$MNT" | awk '{print $1}')
python3 - "$archive" "$unpacked" "$GOAL_MB" <<'PY'
import sys
archive, unpacked, goal = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
mb = lambda b: b / 1e6
verdict = "within" if mb(unpacked) <= goal else "OVER"
print(f"image-run: image size {mb(archive):.1f} MB compressed (archive), {mb(unpacked):.1f} MB unpacked: {verdict} the {goal:g} MB goal")
PY
echo "image-run: passed"
