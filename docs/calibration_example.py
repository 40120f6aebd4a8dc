"""Calibrate a simulated Baxter arm whose encoders are off by up to 2 mrad.

Run a server first (`baxter-kinematics serve --listen 127.0.0.1:8080`), then
`python3 docs/calibration_example.py`. Only the standard library is needed.
"""
import json
import random
import urllib.request

URL = "http://127.0.0.1:8080"


def post(path, body, accept="application/json"):
    req = urllib.request.Request(URL + path, json.dumps(body).encode(),
                                 {"Content-Type": "application/json", "Accept": accept})
    with urllib.request.urlopen(req) as r:
        data = r.read()
    return json.loads(data) if accept == "application/json" else data


rng = random.Random(1)
joints = json.load(urllib.request.urlopen(URL + "/robot"))["arms"]["left"]["joints"]
offsets = [rng.uniform(-0.002, 0.002) for _ in joints]     # the encoder errors to find [rad]
marker = {"x": 0.01, "y": -0.02, "z": 0.06}                # a tracker marker on the hand [m]

# 80 poses in the middle 80 % of every joint range; the encoders read the true angle minus the
# offset, and the tracker sees the marker with 0.1 mm of noise on each coordinate.
readings = [[j["lower"] + (j["upper"] - j["lower"]) * rng.uniform(0.1, 0.9) for j in joints]
            for _ in range(80)]
true_angles = [[q + o for q, o in zip(r, offsets)] for r in readings]
tool = {"position": marker, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}}
seen = post("/fk", {"configurations": true_angles, "tool": tool, "check_limits": False})
measurements = [{"joints": r, "position": {k: res["pose"]["position"][k] + rng.gauss(0, 1e-4) for k in "xyz"}}
                for r, res in zip(readings, seen["results"])]

# Calibrate: the 7 offsets and the marker's position (not given: estimated), 20 measurements held out.
request = {"arm": "left", "measurements": measurements, "holdout": 0.25, "suggest": 5}
answer = post("/calibrate", request)
print(f"fitted {answer['fitted']} measurements; held out {answer['holdout']['count']}")
print(f"held-out RMS error: {answer['holdout']['rms']['before'] * 1e3:.3f} mm before, "
      f"{answer['holdout']['rms']['after'] * 1e3:.3f} mm after (measurement noise included)")
for p in answer["parameters"]:
    if p["name"].endswith("_offset"):
        k = [j["name"] for j in joints].index(p["joint"])
        se = p["standard_error"]
        print(f"  {p['name']:10s} true {offsets[k] * 1e3:+.3f} mrad, found {p['value'] * 1e3:+.3f} mrad"
              + (f" ± {se * 1e3:.3f}" if se else "  (not identified)"))
for u in answer["unidentifiable"]:
    print("  unidentifiable:", u["reason"])
print("marker found at", {k: round(v * 1e3, 2) for k, v in answer["point"].items()}, "mm")

# The corrected arm, used without a restart: FK with the patch and the found marker.
fk = post("/fk", {"joints": readings[0], "calibration": answer["model_patch"],
                  "tool": {"position": answer["point"], "rpy": {"roll": 0, "pitch": 0, "yaw": 0}}})
print("first pose, calibrated FK:", fk["pose"]["position"])

# The residual of every measurement before and after, as a picture.
with open("calibration_residuals.png", "wb") as f:
    f.write(post("/calibrate", request, accept="image/png"))
