#!/usr/bin/env python3
"""The viewer in a real browser: headless Chromium (software GL) against a running server.

Usage: test_viewer.py BASE_URL [--screenshot FILE] [--readme-screenshot FILE]

Checks what a user sees: the page loads with no console error and no request to another host;
a slider move makes the hand readout equal POST /fk's answer (in the chosen frame); setTarget to
a reachable pose brings the hand within 1 mm; a drag of the hand's gizmo drives tracking IK; an
unreachable target shows the closest pose and why; the SDK's tucked pose shows a collision (when
the server has POST /collision); obstacles reach /collision; the overlays draw. It measures, at
1280×800: time to ready, slider move to drawn frame (p95), drag-IK updates per second and the
bytes transferred, fails when one misses its goal, and prints them. Ends with
"browser: N passed, M failed".
"""

import argparse
import ipaddress
import json
import math
import os
import shutil
import statistics
import sys
import tempfile
import time
import urllib.parse
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select

GOALS = {"ready_ms": 2000.0, "slider_p95_ms": 50.0, "drag_ik_per_s": 30.0, "transfer_bytes": 8 * 1024 * 1024}
TUCKED = {"left": [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0], "right": [1.0, -2.07, -3.0, 2.55, -0.0, 0.01, 0.0]}
JOINTS = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]

passed, failed = [], []


def check(name, ok, detail=""):
    (passed if ok else failed).append(name)
    print(f"{'ok  ' if ok else 'FAIL'} {name}{': ' + detail if detail else ''}", flush=True)
    return ok


def post(base, path, body):
    req = urllib.request.Request(
        base + path, data=json.dumps(body).encode(), headers={"Content-Type": "application/json"}, method="POST"
    )
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read())


def get(base, path):
    with urllib.request.urlopen(base + path, timeout=30) as r:
        return json.loads(r.read())


def is_loopback(url):
    u = urllib.parse.urlsplit(url)
    if u.scheme in ("data", "blob", "about", "chrome", "devtools", "chrome-extension"):
        return True
    host = u.hostname or ""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def browser(profile):
    opts = Options()
    opts.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for flag in [
        "--headless=new",
        "--no-sandbox",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--disable-default-apps",
        "--disable-extensions",
        "--window-size=1280,800",
        f"--user-data-dir={profile}",
        *os.environ.get("VIEWER_EXTRA_FLAGS", "").split(),
    ]:
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    service = Service(shutil.which("chromedriver") or "/usr/bin/chromedriver")
    return webdriver.Chrome(options=opts, service=service)


class Network:
    """Every request the page makes, from the DevTools performance log."""

    def __init__(self, driver):
        self.driver = driver
        self.urls = []
        self.bytes = 0

    def drain(self):
        for entry in self.driver.get_log("performance"):
            msg = json.loads(entry["message"])["message"]
            m, p = msg.get("method"), msg.get("params", {})
            if m == "Network.requestWillBeSent":
                self.urls.append(p["request"]["url"])
            elif m == "Network.webSocketCreated":
                self.urls.append(p["url"])
            elif m == "Network.loadingFinished":
                self.bytes += p.get("encodedDataLength", 0)
            elif m == "Network.webSocketFrameReceived" or m == "Network.webSocketFrameSent":
                self.bytes += len(p.get("response", {}).get("payloadData", ""))


def js(driver, script, *args):
    """Runs an async script: `done` is its callback; errors come back as failures."""
    wrapped = (
        "const done = arguments[arguments.length - 1];"
        "(async () => {" + script + "})().then((v) => done({ok: v === undefined ? null : v}),"
        " (e) => done({error: String(e && e.stack || e)}));"
    )
    out = driver.execute_async_script(wrapped, *args)
    if "error" in out:
        raise RuntimeError(out["error"])
    return out["ok"]


def pos_err(a, b):
    return math.dist([a["x"], a["y"], a["z"]], [b["x"], b["y"], b["z"]])


def percentile(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, max(0, math.ceil(q * len(xs)) - 1))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("base")
    ap.add_argument("--screenshot", default="target/browser/viewer.png")
    ap.add_argument("--readme-screenshot", default=None)
    ap.add_argument("--auth-base", default=None, help="a server started with --auth-token")
    ap.add_argument("--auth-token", default=None)
    ap.add_argument(
        "--goals",
        choices=["enforce", "report"],
        default=os.environ.get("GOALS", "enforce"),
        help="enforce: a missed performance goal fails; report: it is printed as MISS (a busy host)",
    )
    args = ap.parse_args()
    base = args.base.rstrip("/")
    os.makedirs(os.path.dirname(args.screenshot) or ".", exist_ok=True)

    features = get(base, "/openapi.json")["paths"]
    has_collision = "/collision" in features
    profile = tempfile.mkdtemp(prefix="viewer-profile-")
    driver = browser(profile)
    driver.set_script_timeout(60)
    numbers = {}
    try:
        driver.execute_cdp_cmd(
            "Emulation.setDeviceMetricsOverride", {"width": 1280, "height": 800, "deviceScaleFactor": 1, "mobile": False}
        )
        net = Network(driver)
        driver.get(base + "/")
        deadline = time.time() + 30
        while time.time() < deadline and not driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)"):
            time.sleep(0.05)
        ready = driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)")
        check("page becomes ready", ready)
        if not ready:
            print(driver.find_element(By.ID, "status").text)
            return
        numbers["ready_ms"] = driver.execute_script("return baxterViewer.metrics.t_ready_ms")
        marks = driver.execute_script("return baxterViewer.metrics.marks")
        print("     start: " + ", ".join(f"{k} {v:.0f} ms" for k, v in marks.items()))
        time.sleep(0.5)
        net.drain()
        numbers["transfer_bytes"] = net.bytes
        state = js(driver, "return baxterViewer.state();")
        gl = driver.execute_script(
            "const c = document.createElement('canvas').getContext('webgl2');"
            "const d = c && c.getExtension('WEBGL_debug_renderer_info');"
            "return d ? c.getParameter(d.UNMASKED_RENDERER_WEBGL) : 'unknown';"
        )
        viewport = driver.execute_script("return [innerWidth, innerHeight]")
        print(f"     renderer: {gl}; viewport {viewport[0]}x{viewport[1]}; {state['triangles']} triangles; features {state['features']}")
        check("the robot is drawn from its meshes", (state["triangles"] or 0) > 20_000, f"{state['triangles']} triangles")
        sliders = driver.find_elements(By.CSS_SELECTOR, "input[type=range][name]")
        names = sorted(s.get_attribute("name") for s in sliders if s.get_attribute("name").startswith(("left_", "right_")))
        want = sorted(f"{a}_{j}" for a in ("left", "right") for j in JOINTS)
        check("a slider per joint, named by full joint name", names == want, f"{names}")
        robot = get(base, "/robot")
        inside = all(
            float(driver.find_element(By.NAME, j["full_name"]).get_attribute("min")) == j["lower"]
            and float(driver.find_element(By.NAME, j["full_name"]).get_attribute("max")) == j["upper"]
            for a in ("left", "right")
            for j in robot["arms"][a]["joints"]
        )
        check("slider ranges are the joint limits of /robot", inside)

        # A user's slider move (keyboard on the focused slider), then the readout against /fk.
        for frame in ("base", "shoulder"):
            Select(driver.find_element(By.ID, "frame")).select_by_value(frame)
            js(driver, "await baxterViewer.settled();")
            before = js(driver, "return baxterViewer.state();")["joints"]["left"]["e1"]
            slider = driver.find_element(By.NAME, "left_e1")
            slider.send_keys(Keys.PAGE_DOWN)
            js(driver, "await baxterViewer.settled(); await baxterViewer.nextFrame();")
            st = js(driver, "return baxterViewer.state();")
            q = [st["joints"]["left"][j] for j in JOINTS]
            fk = post(base, "/fk", {"arm": "left", "joints": q, "frame": frame})
            shown = json.loads(driver.find_element(By.ID, "pose-left").get_attribute("data-pose"))
            text = driver.find_element(By.ID, "pose-left").text
            p = fk["pose"]["position"]
            want_text = f"xyz  {p['x']:.5f} {p['y']:.5f} {p['z']:.5f} m"
            check(
                f"slider move: readout equals /fk in frame {frame}",
                st["joints"]["left"]["e1"] != before
                and pos_err(shown["position"], p) < 1e-12
                and all(abs(shown["orientation"][k] - fk["pose"]["orientation"][k]) < 1e-12 for k in "xyzw")
                and want_text.replace("-0.00000", "0.00000") in text.replace("-0.00000", "0.00000"),
                f"e1 {before:.4f} -> {st['joints']['left']['e1']:.4f}; shown {text.splitlines()[1]!r}, /fk {want_text!r}",
            )
        Select(driver.find_element(By.ID, "frame")).select_by_value("base")
        js(driver, "await baxterViewer.settled();")

        # Slider move to drawn frame, 60 moves.
        driver.execute_script("baxterViewer.metrics.slider_ms.length = 0")
        for i in range(60):
            js(
                driver,
                "const el = document.querySelector('input[name=right_s0]');"
                "const n = baxterViewer.metrics.slider_ms.length;"
                "el.value = String(-0.6 + 0.02 * arguments[0]); el.dispatchEvent(new Event('input', {bubbles: true}));"
                "while (baxterViewer.metrics.slider_ms.length === n) await new Promise((r) => setTimeout(r, 1));",
                i,
            )
        lat = driver.execute_script("return baxterViewer.metrics.slider_ms")
        numbers["slider_p50_ms"] = statistics.median(lat)
        numbers["slider_p95_ms"] = percentile(lat, 0.95)
        js(driver, "await baxterViewer.settled(); await baxterViewer.nextFrame();")
        # Dynamic resolution: once the moves stop, a frame at the full pixel ratio follows.
        rest = js(
            driver,
            "const M = baxterViewer.metrics; const n = M.rest_frames; const t0 = performance.now();"
            "await baxterViewer.rested(); const c = document.getElementById('canvas');"
            "return {ms: performance.now() - t0, ratio: baxterViewer.pixelRatio(), width: c.width, css: c.clientWidth, dpr: devicePixelRatio, rest: M.rest_frames - n};",
        )
        check(
            "after the slider moves stop, a frame is drawn at full resolution",
            rest["ratio"] == min(rest["dpr"], 2) and rest["width"] == int(rest["css"] * rest["ratio"]) and (rest["rest"] == 1 or rest["ms"] < 1),
            f"{rest}",
        )
        readout = driver.execute_script("return baxterViewer.metrics.slider_fk_ms || []")
        if readout:
            numbers["slider_readout_p50_ms"] = statistics.median(readout)
            numbers["slider_readout_p95_ms"] = percentile(readout, 0.95)

        # Partial redraw (software GL): each frame drawn after a slider move, as it is in the drawing
        # buffer, against a full redraw of the scene at that moment, pixel for pixel.
        cmp = js(
            driver,
            """
            await baxterViewer.settled();
            const before = baxterViewer.state();
            const names = ['right_s0', 'right_s1', 'right_e1', 'left_s0', 'left_s1', 'left_w1', 'head_pan', 'right_w2'];
            const r = {compared: 0, partial: 0, differing: 0, worst: null};
            const one = () => {
              const c = baxterViewer._compareFullRedraw();
              r.compared++; if (c.partial) r.partial++;
              if (c.differing) { r.differing++; r.worst = c; }
            };
            for (let i = 0; i < 24; i++) {
              const el = document.querySelector(`input[name=${names[i % names.length]}]`);
              if (!el) continue;
              const lo = Number(el.min), hi = Number(el.max);
              el.value = String(lo + (hi - lo) * ((i * 0.37) % 1)); el.dispatchEvent(new Event('input', {bubbles: true}));
              await baxterViewer.nextFrame(); one();
              if (i % 3 === 0) { await baxterViewer.settled(); await baxterViewer.nextFrame(); one(); }
            }
            await baxterViewer.settled();
            for (const arm of ['left', 'right']) await baxterViewer.setJoints(arm, before.joints[arm]);
            if (document.querySelector('input[name=head_pan]')) await baxterViewer.setHeadPan(before.head_pan);
            return r;
            """,
        )
        if cmp["partial"]:
            check("a partial redraw equals a full redraw, pixel for pixel", cmp["differing"] == 0, f"{cmp}")
        else:
            print(f"     no partial redraw on this GL (a full redraw every frame): {cmp}")

        # setTarget to a reachable pose (the hand pose of another configuration).
        js(driver, "await baxterViewer.setJoints('left', [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]);")
        q_goal = [0.2, -0.8, -1.0, 1.7, 0.5, 1.2, -0.3]
        goal = post(base, "/fk", {"arm": "left", "joints": q_goal})["pose"]
        target = {"position": goal["position"], "orientation": goal["orientation"]}
        st = js(driver, "return await baxterViewer.setTarget('left', arguments[0]);", target)
        q = [st["joints"]["left"][j] for j in JOINTS]
        reached = post(base, "/fk", {"arm": "left", "joints": q})["pose"]
        err = pos_err(reached["position"], goal["position"])
        check("setTarget to a reachable pose: the hand within 1 mm", err < 1e-3 and st["ik"]["left"]["status"] == "solved", f"{err * 1000:.4f} mm, ik {st['ik']['left']}")
        check("state().pose is the hand's /fk pose", pos_err(st["pose"]["left"]["position"], reached["position"]) < 1e-12)

        # An unreachable target: the closest pose, and why.
        far = {"position": {"x": 2.0, "y": 1.5, "z": 0.3}, "orientation": goal["orientation"]}
        st = js(driver, "return await baxterViewer.setTarget('left', arguments[0]);", far)
        msg = driver.find_element(By.ID, "ik-left").text
        check("unreachable target: closest pose shown with the reason", st["ik"]["left"]["status"] != "solved" and "unreachable" in msg and "closest pose" in msg, msg)
        js(driver, "await baxterViewer.setJoints('left', [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]);")

        # A drag of the left hand's gizmo by the browser's own input (WebDriver actions): its
        # centre handle moves the target in the view plane, and the arm follows.
        px = js(driver, "return baxterViewer._project('left');")
        box = driver.execute_script("const r = document.getElementById('canvas').getBoundingClientRect(); return [r.width, r.height];")
        canvas = driver.find_element(By.ID, "canvas")
        before = js(driver, "return baxterViewer.state();")["pose"]["left"]["position"]
        driver.execute_script("baxterViewer.metrics.ik_updates.length = 0")
        chain = ActionChains(driver, duration=0)
        chain.move_to_element_with_offset(canvas, int(px[0] - box[0] / 2), int(px[1] - box[1] / 2)).click_and_hold()
        for _ in range(8):
            chain.move_by_offset(0, -4)
        chain.release().perform()
        js(driver, "await baxterViewer.settled();")
        st = js(driver, "return baxterViewer.state();")
        moved = pos_err(before, st["pose"]["left"]["position"])
        n_real = len(driver.execute_script("return baxterViewer.metrics.ik_updates"))
        check(
            "dragging the hand gizmo moves the arm by tracking IK",
            n_real >= 1 and moved > 0.005 and st["ik"]["left"]["status"] == "solved",
            f"{n_real} IK updates, hand moved {moved * 1000:.1f} mm",
        )

        # The drag-IK loop's rate: pointer events at 60 Hz for 3 s on the gizmo's centre handle,
        # as a mouse drag sends them; each IK answer applied (and drawn) counts once.
        js(driver, "await baxterViewer.setJoints('left', [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]);")
        px = js(driver, "return baxterViewer._project('left');")
        rate = js(
            driver,
            """
            const [x0, y0] = arguments[0];
            const c = document.getElementById('canvas');
            const r = c.getBoundingClientRect();
            const ev = (type, x, y) => c.dispatchEvent(new PointerEvent(type, {clientX: r.left + x, clientY: r.top + y,
              pointerId: 1, pointerType: 'mouse', isPrimary: true, button: type === 'pointermove' ? -1 : 0, buttons: type === 'pointerup' ? 0 : 1, bubbles: true}));
            baxterViewer.metrics.ik_updates.length = 0;
            ev('pointermove', x0, y0);
            ev('pointerdown', x0, y0);
            const t0 = performance.now();
            let sent = 0;
            while (performance.now() - t0 < 3000) {
              const t = (performance.now() - t0) / 1000;
              ev('pointermove', x0 + 40 * Math.sin(2 * t), y0 - 30 * Math.sin(3 * t));
              sent++;
              await new Promise((res) => setTimeout(res, 16));
            }
            ev('pointerup', x0, y0);
            const ups = baxterViewer.metrics.ik_updates.filter((t) => t >= t0);
            await baxterViewer.settled();
            return {sent, updates: ups.length, per_s: ups.length / ((performance.now() - t0) / 1000), status: baxterViewer.state().ik.left};
            """,
            px,
        )
        numbers["drag_ik_per_s"] = rate["per_s"]
        numbers["drag_ik_updates"] = rate["updates"]
        check("a 3 s gizmo drag keeps tracking IK running", rate["updates"] > 10, f"{rate}")

        # Collisions.
        if has_collision:
            st = js(driver, "await baxterViewer.setJoints('left', arguments[0]); return await baxterViewer.setJoints('right', arguments[1]);", TUCKED["left"], TUCKED["right"])
            check("the tucked pose shows a collision", len(st["collisions"]) > 0, f"{st['collisions'][:3]}")
            st = js(driver, "await baxterViewer.setJoints('left', [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]); return await baxterViewer.setJoints('right', [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5]);")
            hand = st["pose"]["left"]["position"]
            st2 = js(
                driver,
                "return await baxterViewer.addObstacle({name: 'probe', size: {x: 0.15, y: 0.15, z: 0.15}, pose: {position: arguments[0]}});",
                hand,
            )
            names = {n for c in st2["collisions"] for n in (c["a"], c["b"])}
            check("an obstacle at the hand collides with the arm", "probe" in names, f"{st2['collisions'][:3]}")
            js(driver, "await baxterViewer.clearObstacles();")
        else:
            print("skip the tucked-pose and obstacle collision checks: this server has no POST /collision")

        # Overlays.
        driver.find_element(By.ID, "show-ellipsoid").click()
        driver.find_element(By.ID, "show-workspace").click()
        deadline = time.time() + 20
        while time.time() < deadline and "workspace (left)" not in driver.find_element(By.ID, "overlay-info").text:
            time.sleep(0.1)
        info = driver.find_element(By.ID, "overlay-info").text
        check("workspace cloud drawn", "voxels" in info, info)
        js(driver, "await baxterViewer.settled();")
        check("manipulability ellipsoid drawn", driver.execute_script("return baxterViewer._overlays().ellipsoid"))
        driver.find_element(By.ID, "show-workspace").click()
        for q in ([-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5], [0.5, -0.6, -1.0, 1.5, 0.3, 1.2, 0.0], [0.7, -0.2, -0.5, 1.0, 0.0, 1.0, 0.4]):
            js(driver, "await baxterViewer.setJoints('left', arguments[0]);", q)
            driver.find_element(By.ID, "wp-add").click()
        driver.find_element(By.ID, "traj-plan").click()
        deadline = time.time() + 20
        while time.time() < deadline and "waypoints" not in driver.find_element(By.ID, "traj-info").text:
            time.sleep(0.1)
        info = driver.find_element(By.ID, "traj-info").text
        slider = driver.find_element(By.ID, "traj-time")
        ok = "3 waypoints" in info and slider.is_enabled()
        if ok:
            dur = float(slider.get_attribute("max"))
            driver.execute_script("const s = document.getElementById('traj-time'); s.value = arguments[0] / 2; s.dispatchEvent(new Event('input'));", dur)
            js(driver, "await baxterViewer.settled();")
            mid = js(driver, "return baxterViewer.state();")["joints"]["left"]
            ok = abs(mid["s0"] - 0.5) < 0.45 and mid["s0"] not in (-0.08, 0.7)
        check("trajectory through 3 waypoints, scrubbed with the time slider", ok, info)

        # The picture for the README: an obstacle, the ellipsoid, the trajectory path.
        js(driver, "await baxterViewer.setJoints('left', [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]);")
        js(driver, "await baxterViewer.setJoints('right', [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5]);")
        if has_collision:
            js(driver, "await baxterViewer.addObstacle({name: 'table', size: {x: 0.7, y: 1.3, z: 0.04}, pose: {position: {x: 0.95, y: 0, z: -0.25}}});")
        js(driver, "await baxterViewer.settled(); await baxterViewer.nextFrame();")
        driver.save_screenshot(args.screenshot)
        if args.readme_screenshot:
            shutil.copy(args.screenshot, args.readme_screenshot)
        check("screenshot saved", os.path.getsize(args.screenshot) > 10_000, args.screenshot)

        # Nothing went wrong on the way, and nothing left this machine.
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
        check("no console error", not errors, "; ".join(e["message"][:200] for e in errors[:5]))
        net.drain()
        foreign = [u for u in net.urls if not is_loopback(u)]
        check("no request to another host", not foreign and len(net.urls) > 10, f"{len(net.urls)} requests, foreign: {foreign[:5]}")
        numbers["session_transfer_bytes"] = net.bytes

        # A robot without meshes: the collision-shape (or stick-figure) view loads too.
        driver.get(base + "/?shapes=collision")
        deadline = time.time() + 30
        while time.time() < deadline and not driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)"):
            time.sleep(0.05)
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
        check("the shapes view (a robot without meshes) loads without error", driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)") and not errors, "; ".join(e["message"][:200] for e in errors[:3]))

        # A server with a bearer token: the page loads without it and asks for it; with
        # /#token=... it sends it on every API call (and drops it from the address bar).
        if args.auth_base:
            driver.get(args.auth_base.rstrip("/") + "/")
            deadline = time.time() + 15
            while time.time() < deadline and "token" not in driver.find_element(By.ID, "status").text:
                time.sleep(0.1)
            msg = driver.find_element(By.ID, "status").text
            driver.get_log("browser")  # the refused calls are logged as errors: expected here
            check("with --auth-token and no token, the page says how to give one", "#token=" in msg, msg)
            driver.get(args.auth_base.rstrip("/") + "/#token=" + urllib.parse.quote(args.auth_token))
            deadline = time.time() + 30
            while time.time() < deadline and not driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)"):
                time.sleep(0.05)
            ok = driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)")
            errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
            check(
                "with /#token=..., the page works against a server that wants a token",
                ok and not errors and "token" not in driver.current_url,
                f"url {driver.current_url}; " + "; ".join(e["message"][:160] for e in errors[:3]),
            )
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)

    print("\nperformance (headless Chromium, SwiftShader software GL, 1280x800, loopback):")
    rows = [
        ("ready", "ready_ms", "ms", "<=", GOALS["ready_ms"]),
        ("slider move to drawn frame, p50", "slider_p50_ms", "ms", None, None),
        ("slider move to drawn frame, p95", "slider_p95_ms", "ms", "<=", GOALS["slider_p95_ms"]),
        ("slider move to /fk's readout on the page, p50", "slider_readout_p50_ms", "ms", None, None),
        ("slider move to /fk's readout on the page, p95", "slider_readout_p95_ms", "ms", None, None),
        ("drag-IK loop", "drag_ik_per_s", "updates/s", ">=", GOALS["drag_ik_per_s"]),
        ("total transfer of the page load", "transfer_bytes", "bytes", "<=", GOALS["transfer_bytes"]),
        ("transfer of the whole session (two page loads, workspace cloud)", "session_transfer_bytes", "bytes", None, None),
    ]
    load = os.getloadavg()
    print(f"     host load average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} on {os.cpu_count()} CPUs")
    for label, key, unit, op, goal in rows:
        v = numbers.get(key)
        if v is None:
            check(label, False, "not measured")
            continue
        line = f"{label}: {v:,.1f} {unit}"
        if op:
            ok = v <= goal if op == "<=" else v >= goal
            if ok or args.goals == "enforce":
                check(f"{label} {op} {goal:,.0f} {unit}", ok, line)
            else:
                print(f"MISS {label} {op} {goal:,.0f} {unit}: {line} (reported, not enforced)")
        else:
            print(f"     {line}")
    print(json.dumps({"numbers": numbers}))


if __name__ == "__main__":
    main()
    print(f"\nbrowser: {len(passed)} passed, {len(failed)} failed")
    sys.exit(1 if failed else 0)
