#!/usr/bin/env python3
"""Paired A/B of two versions of the viewer's page against one server, in headless Chromium.

Usage (from the repository root, after `cargo build --release` and scripts/browser.sh's venv):

  target/browser-venv/bin/python scripts/viewer_ab.py REV [--pairs 3]

Serves the page and assets of git revision REV (`git archive REV src/viewer/assets`) and those of
the working tree, each through its own loopback proxy that forwards the API (and GET /ws) to one
release binary, and runs the browser test's slider measurement (60 moves of right_s0, each to
the frame that shows it) on each page in turn, alternating (A B, B A, ...): both see the same host
load. Prints per run the p50/p95 of slider move to drawn frame and the CPU time Chromium's
processes spent per move (from /proc), then the medians. Loopback only.

  target/browser-venv/bin/python scripts/viewer_ab.py --tests

runs the browser checks (tests/browser/test_viewer.py, with a second server that wants a token,
and tests/browser/test_viewer_head_shapes.py) on the working tree's page the same way, through
proxies to the release binary: the binary embeds the page it was built with, so this tests an
edited page without a rebuild. Exit status: non-zero if a check failed.
"""

import argparse
import http.server
import os
import re
import shutil
import socket
import statistics
import subprocess
import sys
import tarfile
import tempfile
import threading
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "browser"))
from test_viewer import browser, js, percentile  # noqa: E402

TYPES = {".js": "text/javascript", ".html": "text/html", ".css": "text/css", ".glb": "model/gltf-binary", ".json": "application/json"}
SLIDER = """
const M = baxterViewer.metrics;
await baxterViewer.settled();
M.slider_ms.length = 0;
for (let i = 0; i < 60; i++) {
  const el = document.querySelector('input[name=right_s0]');
  const n = M.slider_ms.length;
  el.value = String(-0.6 + 0.02 * i); el.dispatchEvent(new Event('input', {bubbles: true}));
  while (M.slider_ms.length === n) await new Promise((r) => setTimeout(r, 1));
}
await baxterViewer.settled();
return M.slider_ms;
"""


def proxy(port, upstream, assets):
    """A loopback server: / and /viewer/* from `assets`, anything else (and /ws) from `upstream`."""

    class Handler(http.server.BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def log_message(self, *args):
            pass

        def local(self):
            path = self.path.split("?")[0]
            rel = "index.html" if path == "/" else path[len("/viewer/") :] if path.startswith("/viewer/") else None
            f = rel and os.path.join(assets, rel)
            if not f or not os.path.isfile(f):
                return False
            body = open(f, "rb").read()
            self.send_response(200)
            self.send_header("Content-Type", TYPES.get(os.path.splitext(f)[1], "text/plain"))
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            self.end_headers()
            self.wfile.write(body)
            return True

        def tunnel(self):
            up = socket.create_connection(upstream)
            head = f"{self.command} {self.path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in self.headers.items())
            up.sendall((head + "\r\n").encode())

            def pump(a, b):
                try:
                    while data := a.recv(65536):
                        b.sendall(data)
                except OSError:
                    pass
                for s in (a, b):
                    try:
                        s.shutdown(socket.SHUT_RDWR)
                    except OSError:
                        pass

            t = threading.Thread(target=pump, args=(up, self.connection), daemon=True)
            t.start()
            pump(self.connection, up)
            t.join()
            self.close_connection = True

        def forward(self):
            n = int(self.headers.get("Content-Length") or 0)
            skip = ("host", "connection", "content-length")
            req = urllib.request.Request(
                f"http://{upstream[0]}:{upstream[1]}{self.path}",
                data=self.rfile.read(n) if n else None,
                method=self.command,
                headers={k: v for k, v in self.headers.items() if k.lower() not in skip},
            )
            try:
                r = urllib.request.urlopen(req, timeout=60)
            except urllib.error.HTTPError as e:
                r = e
            body = r.read()
            self.send_response(r.status if hasattr(r, "status") else r.code)
            for k, v in r.headers.items():
                if k.lower() not in ("content-length", "transfer-encoding", "connection"):
                    self.send_header(k, v)
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def do_GET(self):
            if self.headers.get("Upgrade", "").lower() == "websocket":
                return self.tunnel()
            if not self.local():
                self.forward()

        def do_POST(self):
            self.forward()

    server = http.server.ThreadingHTTPServer(("127.0.0.1", port), Handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def cpu_ms(profile):
    """CPU time [ms] of every process of the browser using `profile`."""
    hz = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            if profile.encode() not in open(f"/proc/{pid}/cmdline", "rb").read():
                continue
            f = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
            total += (int(f[11]) + int(f[12])) * 1000 / hz
        except OSError:
            pass
    return total


def run(url):
    profile = tempfile.mkdtemp(prefix="viewer-ab-")
    driver = browser(profile)
    driver.set_script_timeout(120)
    try:
        driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", {"width": 1280, "height": 800, "deviceScaleFactor": 1, "mobile": False})
        driver.get(url)
        deadline = time.time() + 30
        while time.time() < deadline and not driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)"):
            time.sleep(0.05)
        time.sleep(0.5)
        c0 = cpu_ms(profile)
        lat = js(driver, SLIDER)
        return statistics.median(lat), percentile(lat, 0.95), (cpu_ms(profile) - c0) / len(lat)
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def healthy(port):
    for _ in range(100):
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/healthz", timeout=1)
            return
        except OSError:
            time.sleep(0.1)


def tests(port):
    """The browser checks on the working tree's page; returns the exit status."""
    token = "browser-test-token"
    servers = [
        subprocess.Popen(["target/release/baxter-kinematics", "serve", "--listen", f"127.0.0.1:{port}"], env={**os.environ, "RUST_LOG": "warn"}),
        subprocess.Popen(
            ["target/release/baxter-kinematics", "serve", "--listen", f"127.0.0.1:{port + 1}", "--auth-token", token],
            env={**os.environ, "RUST_LOG": "warn"},
        ),
    ]
    try:
        healthy(port)
        healthy(port + 1)
        plain = proxy(port + 2, ("127.0.0.1", port), "src/viewer/assets")
        auth = proxy(port + 3, ("127.0.0.1", port + 1), "src/viewer/assets")
        base = f"http://127.0.0.1:{plain.server_address[1]}"
        os.makedirs("target/browser", exist_ok=True)
        here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "browser")
        status = 0
        for cmd in (
            [os.path.join(here, "test_viewer.py"), base, "--screenshot", "target/browser/viewer.png",
             "--auth-base", f"http://127.0.0.1:{auth.server_address[1]}", "--auth-token", token],
            [os.path.join(here, "test_viewer_head_shapes.py"), base],
        ):
            status = subprocess.run([sys.executable, *cmd]).returncode or status
        return status
    finally:
        for s in servers:
            s.terminate()
            s.wait()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rev", nargs="?", help="the git revision to compare the working tree's page with")
    ap.add_argument("--pairs", type=int, default=3)
    ap.add_argument("--port", type=int, default=18490)
    ap.add_argument("--tests", action="store_true", help="run the browser checks on the working tree's page instead")
    args = ap.parse_args()
    if args.tests:
        sys.exit(tests(args.port))
    if not args.rev:
        ap.error("a revision to compare with, or --tests")
    work = tempfile.mkdtemp(prefix="viewer-ab-")
    archive = subprocess.run(["git", "archive", args.rev, "src/viewer/assets"], check=True, capture_output=True).stdout
    with open(os.path.join(work, "a.tar"), "wb") as f:
        f.write(archive)
    with tarfile.open(os.path.join(work, "a.tar")) as t:
        t.extractall(work, filter="data")
    server = subprocess.Popen(
        ["target/release/baxter-kinematics", "serve", "--listen", f"127.0.0.1:{args.port}"],
        env={**os.environ, "RUST_LOG": "warn"},
    )
    try:
        healthy(args.port)
        pages = {args.rev: os.path.join(work, "src", "viewer", "assets"), "working tree": "src/viewer/assets"}
        proxies = {name: proxy(args.port + 1 + i, ("127.0.0.1", args.port), d) for i, (name, d) in enumerate(pages.items())}
        results = {name: [] for name in pages}
        for i in range(args.pairs):
            # ABBA: the order flips every pair (the run that goes first in a pair tends to be faster).
            for name, p in list(proxies.items())[:: 1 if i % 2 == 0 else -1]:
                r = run(f"http://127.0.0.1:{p.server_address[1]}/")
                results[name].append(r)
                print(f"{name:14s} load {os.getloadavg()[0]:4.1f}: slider move to drawn frame p50 {r[0]:6.1f} / p95 {r[1]:6.1f} ms; browser CPU {r[2]:5.1f} ms per move", flush=True)
        for name, rs in results.items():
            med = [statistics.median(x[k] for x in rs) for k in range(3)]
            print(f"{name:14s} medians of {len(rs)}: p50 {med[0]:.1f} ms, p95 {med[1]:.1f} ms, browser CPU {med[2]:.1f} ms per move")
    finally:
        server.terminate()
        server.wait()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
