#!/usr/bin/env bash
# Batch POST /collision on loopback: configurations checked per second, end to end, and the
# server's CPU time per configuration.
#
# One release server; a Python client (standard library only) posts bodies of BATCH
# configurations of both arms drawn uniformly inside the joint limits (fixed seed, NBODIES
# distinct bodies, sent in turn) over CONNS keep-alive connections for SECONDS, reads every
# answer in full and checks it (one result per configuration, in_collision a boolean). Yes/no
# answers: when the server's OpenAPI document has the request field `first_contact_only`, it is
# set (the check stops at the first contact and lists that pair only); otherwise the server
# answers every colliding pair, and the script says so.
#
#   scripts/collision_load.sh                  # 10,000 configurations per body, 2 connections, 15 s
#   BATCH=1000 SECONDS_=5 scripts/collision_load.sh
#
# Prints: requests, configurations/s (wall clock), server CPU µs per configuration (user +
# system ticks of the server process over the run), the share of configurations in collision,
# client-side latency p50/p99 per request, and PASS/FAIL against GOAL configurations/s
# (default 200000; GOALS=report only prints). Traffic goes to 127.0.0.1 only.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
PORT=${PORT:-18191}
BATCH=${BATCH:-10000}
NBODIES=${NBODIES:-4}
CONNS=${CONNS:-2}
SECONDS_=${SECONDS_:-15}
GOAL=${GOAL:-200000}
GOALS=${GOALS:-enforce}
ADDR="127.0.0.1:$PORT"

[ -x "$BIN" ] || { echo "collision_load.sh: $BIN not built (cargo build --release)" >&2; exit 2; }
WORK=$(mktemp -d)
# shellcheck source=scripts/lib/server.sh
. scripts/lib/server.sh
server_start "$BIN" "$ADDR" "$BATCH" "$WORK/server.log"

python3 - "$ADDR" "$SERVER_PID" "$BATCH" "$NBODIES" "$CONNS" "$SECONDS_" "$GOAL" "$GOALS" <<'PY'
import http.client, json, os, random, statistics, sys, threading, time

addr, pid, batch, nbodies, conns, seconds, goal, goals = sys.argv[1:]
pid, batch, nbodies, conns, seconds, goal = int(pid), int(batch), int(nbodies), int(conns), float(seconds), float(goal)
host, port = addr.split(":")
port = int(port)

def get(path):
    c = http.client.HTTPConnection(host, port, timeout=30)
    c.request("GET", path)
    r = c.getresponse()
    body = r.read()
    c.close()
    return json.loads(body)

robot = get("/robot")
limits = {side: [(j["lower"], j["upper"]) for j in robot["arms"][side]["joints"]] for side in ("left", "right")}
doc = get("/openapi.json")
schemas = doc["components"]["schemas"]

def properties(schema):
    """The fields of a schema, through $ref and allOf."""
    if "$ref" in schema:
        return properties(schemas.get(schema["$ref"].rsplit("/", 1)[-1], {}))
    out = set(schema.get("properties", {}))
    for part in schema.get("allOf", []):
        out |= properties(part)
    return out

yes_no = "first_contact_only" in properties(schemas.get("CollisionRequest", {}))
rng = random.Random(13)

def q(side):
    return [round(rng.uniform(lo, hi), 6) for lo, hi in limits[side]]

bodies = []
for _ in range(nbodies):
    body = {"arm": "both", "configurations": [{"left": q("left"), "right": q("right")} for _ in range(batch)]}
    if yes_no:
        body["first_contact_only"] = True
    bodies.append(json.dumps(body, separators=(",", ":")).encode())

def ticks():
    f = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return int(f[11]) + int(f[12])  # utime + stime

hz = os.sysconf("SC_CLK_TCK")
lat, errors, counted = [], [], [0]
lock = threading.Lock()

def post(c, body):
    c.request("POST", "/collision", body=body, headers={"content-type": "application/json"})
    r = c.getresponse()
    data = r.read()
    return r.status, data

def check(status, data):
    if status != 200:
        raise RuntimeError(f"status {status}: {data[:300]!r}")
    results = json.loads(data)["results"]
    if len(results) != batch or not all(isinstance(x["in_collision"], bool) for x in results):
        raise RuntimeError("a malformed answer")
    return sum(x["in_collision"] for x in results)

# Warm-up (one request per body), which checks every answer in full; the timed requests then
# check the status and read the whole body only (parsing 10,000 results would take the client
# more CPU than the server spends).
c = http.client.HTTPConnection(host, port, timeout=60)
colliding = sum(check(*post(c, b)) for b in bodies)
c.close()

stop_at = None
def worker(k):
    c = http.client.HTTPConnection(host, port, timeout=60)
    i = k
    while time.monotonic() < stop_at:
        t0 = time.monotonic()
        status, data = post(c, bodies[i % nbodies])
        dt = time.monotonic() - t0
        if status != 200 or not data.startswith(b"{"):
            with lock:
                errors.append(f"status {status}: {data[:300]!r}")
            break
        with lock:
            lat.append(dt)
            counted[0] += 1
        i += conns
    c.close()

cpu0, t0 = ticks(), time.monotonic()
stop_at = t0 + seconds
threads = [threading.Thread(target=worker, args=(k,)) for k in range(conns)]
for t in threads:
    t.start()
for t in threads:
    t.join()
wall, cpu = time.monotonic() - t0, (ticks() - cpu0) / hz
reqs = counted[0]
configs = reqs * batch
rate = configs / wall
lat.sort()
p = lambda f: lat[min(len(lat) - 1, int(f * len(lat)))] * 1e3
print(f"== collision load: batch {batch}, {conns} connections, {wall:.1f} s, answers: "
      + ("yes/no (first_contact_only)" if yes_no else "every colliding pair (the server has no first_contact_only)"))
print(f"requests {reqs}, errors {len(errors)}")
print(f"configurations/s {rate:,.0f}")
print(f"server CPU per configuration {cpu / max(configs, 1) * 1e6:.2f} µs ({cpu:.2f} s CPU over {wall:.2f} s wall)")
print(f"in collision: {colliding / (nbodies * batch):.1%} of the configurations")
print(f"request latency p50 {p(0.5):.1f} ms, p99 {p(0.99):.1f} ms")
for e in errors[:3]:
    print("error:", e)
ok = not errors and rate >= goal
print(("PASS" if ok else "FAIL") + f": {rate:,.0f} configurations/s against the goal {goal:,.0f}")
if goals == "enforce" and not ok:
    sys.exit(1)
PY
