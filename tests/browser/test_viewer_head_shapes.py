#!/usr/bin/env python3
"""The viewer's head and collision-shape views in a real browser (headless Chromium, software GL).

Usage: test_viewer_head_shapes.py BASE_URL

Checks what a user sees: a head_pan slider within the URDF's limits turns the head frame about
the head_pan joint and goes to POST /collision (the screen hits a raised arm at one pan and not
at another, as /collision answers directly); a slider move is drawn from the page's local FK,
which agrees with every /fk answer; the slider's readout latency (input to /fk's answer shown)
is printed beside the frame latency. For a robot drawn from its collision shapes
(/?shapes=collision), every box, sphere, cylinder and capsule that GET /robot lists is drawn in
the frame it names, at the pose it gives (checked against POST /fk "links"); without a
"collision" field the stick figure is checked instead, and the skip is said. Ends with
"browser: N passed, M failed".
"""

import json
import math
import os
import shutil
import statistics
import sys
import tempfile
import time
import urllib.request
import xml.etree.ElementTree as ET

from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_viewer import JOINTS, browser, check, failed, get, js, passed, percentile, post  # noqa: E402

URDF = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src", "model", "baxter.urdf")
# A left-arm configuration (inside the limits) whose upper forearm the screen reaches at
# head_pan 1.0 rad and not at 0 (found by sampling POST /collision).
RAISED_LEFT = [-1.39, -1.05, -2.17, 2.52, -1.44, -0.56, 1.73]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def pose_matrix(pose):
    p, q = pose["position"], pose["orientation"]
    x, y, z, w = q["x"], q["y"], q["z"], q["w"]
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), p["x"]],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), p["y"]],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), p["z"]],
        [0, 0, 0, 1],
    ]


def from_column_major(e):
    return [[e[c * 4 + r] for c in range(4)] for r in range(4)]


def max_diff(a, b):
    return max(abs(a[i][j] - b[i][j]) for i in range(4) for j in range(4))


def wait_ready(driver, url):
    driver.get(url)
    deadline = time.time() + 30
    while time.time() < deadline and not driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)"):
        time.sleep(0.05)
    return driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)")


def screen_pairs(collisions):
    return sorted((c["a"], c["b"]) for c in collisions if "screen" in (c["a"], c["b"]))


def head_checks(driver, base):
    joint = ET.parse(URDF).getroot().find("joint[@name='head_pan']")
    limit = joint.find("limit")
    lower, upper = float(limit.get("lower")), float(limit.get("upper"))
    origin = [float(v) for v in joint.find("origin").get("xyz").split()]
    slider = driver.find_element(By.NAME, "head_pan")
    check(
        "a head_pan slider within the URDF's limits",
        float(slider.get_attribute("min")) == lower and float(slider.get_attribute("max")) == upper,
        f"[{slider.get_attribute('min')}, {slider.get_attribute('max')}] vs [{lower}, {upper}]",
    )
    slider.send_keys(Keys.PAGE_UP)
    js(driver, "await baxterViewer.settled(); await baxterViewer.nextFrame();")
    pan = js(driver, "return baxterViewer.state();")["head_pan"]
    m = from_column_major(
        driver.execute_script(
            "const {scene} = baxterViewer._debug(); const g = scene.getObjectByName('head');"
            "g.updateMatrixWorld(true); return Array.from(g.matrixWorld.elements);"
        )
    )
    c, s = math.cos(pan), math.sin(pan)
    want = [[c, -s, 0, origin[0]], [s, c, 0, origin[1]], [0, 0, 1, origin[2]], [0, 0, 0, 1]]
    check(
        "the head_pan slider turns the head frame about the head_pan joint",
        pan > 0.01 and max_diff(m, want) < 1e-12,
        f"head_pan {pan:.4f} rad, frame off by {max_diff(m, want):.2e}",
    )

    # The head goes to /collision: the screen reaches the raised arm at 1.0 rad, not at 0.
    shown = {}
    for pan in (1.0, 0.0):
        js(driver, "await baxterViewer.setJoints('left', arguments[0]);", RAISED_LEFT)
        st = js(driver, "return await baxterViewer.setHeadPan(arguments[0]);", pan)
        right = [st["joints"]["right"][j] for j in JOINTS]
        direct = post(base, "/collision", {"arm": "both", "joints": {"left": RAISED_LEFT, "right": right}, "head_pan": pan})
        shown[pan] = (screen_pairs(st["collisions"]), screen_pairs(direct["colliding"]))
    check(
        "head_pan goes to /collision: the screen hits the raised arm at 1.0 rad and not at 0",
        shown[1.0][0] and shown[1.0][0] == shown[1.0][1] and not shown[0.0][0] and not shown[0.0][1],
        f"page/direct at 1.0: {shown[1.0]}; at 0: {shown[0.0]}",
    )
    js(driver, "await baxterViewer.setHeadPan(0); await baxterViewer.setJoints('left', [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]);")


def local_fk_checks(driver):
    m = "baxterViewer.metrics"
    driver.execute_script(f"{m}.slider_ms.length = 0; {m}.slider_fk_ms.length = 0")
    for i in range(60):
        js(
            driver,
            "const el = document.querySelector('input[name=left_s0]');"
            "const n = baxterViewer.metrics.slider_fk_ms.length;"
            "el.value = String(-0.5 + 0.015 * arguments[0]); el.dispatchEvent(new Event('input', {bubbles: true}));"
            "while (baxterViewer.metrics.slider_fk_ms.length === n) await new Promise((r) => setTimeout(r, 1));"
            "await baxterViewer.settled();",
            i,
        )
    st = js(driver, "return baxterViewer.state();")
    frame = driver.execute_script(f"return {m}.slider_ms")
    readout = driver.execute_script(f"return {m}.slider_fk_ms")
    check(
        "slider moves are drawn from the local FK, which agrees with every /fk answer",
        st["local_fk"] == {"left": True, "right": True} and len(frame) == 60,
        f"{st['local_fk']}, {len(frame)} frames",
    )
    print(
        f"     slider move (left_s0, 60 moves): to the drawn frame p50 {statistics.median(frame):.1f} / p95 {percentile(frame, 0.95):.1f} ms;"
        f" to /fk's readout p50 {statistics.median(readout):.1f} / p95 {percentile(readout, 0.95):.1f} ms"
    )


def shapes_checks(driver, base):
    robot = get(base, "/robot")
    ok = wait_ready(driver, base + "/?shapes=collision")
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    st = js(driver, "return baxterViewer.state();") if ok else {}
    if not isinstance(robot.get("collision"), dict):
        print("skip the collision-shape checks: GET /robot lists no \"collision\" (the page draws a stick figure)")
        check("without collision shapes, the stick figure loads", ok and not errors and (st.get("shapes") or {}).get("drawn") == 0)
        return
    drawable = [
        (link["name"], link["frame"], s)
        for link in robot["collision"]["links"]
        for s in link["shapes"]
        if s["shape"] in ("box", "sphere", "cylinder", "capsule")
    ]
    shapes = st.get("shapes") or {}
    unknown = [x for x in shapes.get("skipped", []) if "unknown frame" in x]
    check(
        "every box, sphere, cylinder and capsule of GET /robot is drawn, in a frame the page knows",
        ok and not errors and shapes.get("drawn") == len(drawable) and not unknown,
        f"drawn {shapes.get('drawn')} of {len(drawable)}; unknown frames {unknown[:3]}; errors {[e['message'][:120] for e in errors[:2]]}",
    )
    # Each drawn shape sits at (its frame's pose) · (its pose in the frame); the arm frames are
    # /fk's "links" at the page's joints, "base" is the identity.
    fk = {}
    for arm in ("left", "right"):
        q = [st["joints"][arm][j] for j in JOINTS]
        answer = post(base, "/fk", {"arm": arm, "joints": q, "links": True})
        for link in answer["links"]:
            fk[f"{arm}_{link['name']}"] = pose_matrix(link["pose"])
    fk["base"] = [[1 if i == j else 0 for j in range(4)] for i in range(4)]
    # The head frame at the page's head_pan (0 here): the head_pan joint's origin.
    origin = [float(v) for v in ET.parse(URDF).getroot().find("joint[@name='head_pan']/origin").get("xyz").split()]
    if st.get("head_pan") == 0:
        fk["head"] = [[1, 0, 0, origin[0]], [0, 1, 0, origin[1]], [0, 0, 1, origin[2]], [0, 0, 0, 1]]
    worst, compared = 0.0, 0
    drawn = driver.execute_script(
        "const {scene} = baxterViewer._debug(); scene.updateMatrixWorld(true); const out = [];"
        "scene.traverse((o) => { if (o.isMesh && o.parent && o.parent.name) out.push([o.name, o.parent.name, Array.from(o.matrixWorld.elements)]); });"
        "return out;"
    )
    by_link = {}
    for name, parent, e in drawn:
        by_link.setdefault(name, []).append((parent, from_column_major(e)))
    for link, frame, s in drawable:
        if frame not in fk:
            continue
        want = matmul(fk[frame], pose_matrix(s["pose"]))
        cands = by_link.get(link, [])
        if not cands:
            worst = math.inf
            continue
        best = min(max_diff(m, want) for _, m in cands)
        worst = max(worst, best)
        compared += 1
    check(
        "each collision shape is drawn at its frame's /fk pose times its pose",
        compared > 0 and worst < 1e-6,
        f"{compared} shapes compared, worst {worst:.2e}",
    )


def main():
    base = sys.argv[1].rstrip("/")
    profile = tempfile.mkdtemp(prefix="viewer-profile-")
    driver = browser(profile)
    driver.set_script_timeout(60)
    try:
        driver.execute_cdp_cmd(
            "Emulation.setDeviceMetricsOverride", {"width": 1280, "height": 800, "deviceScaleFactor": 1, "mobile": False}
        )
        if not check("page becomes ready", wait_ready(driver, base + "/")):
            return
        has_collision = "/collision" in get(base, "/openapi.json")["paths"]
        if has_collision:
            head_checks(driver, base)
        else:
            print("skip the head_pan checks: this server has no POST /collision")
        local_fk_checks(driver)
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
        check("no console error", not errors, "; ".join(e["message"][:200] for e in errors[:5]))
        shapes_checks(driver, base)
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    main()
    print(f"\nbrowser: {len(passed)} passed, {len(failed)} failed")
    sys.exit(1 if failed else 0)
