#!/usr/bin/env python3
"""A viewer page that waits says what for, in a real browser (headless Chromium).

Usage: test_viewer_waiting.py BASE_URL

- With GET /robot held back (the DevTools protocol pauses the request and never lets it go), the
  status line says at once that the page is waiting for the model, and after a few seconds says
  so again in words, with what to check, as an error.
- With WebGL turned off (--disable-webgl), the page says that WebGL is not available.
- Under `chromium --headless --virtual-time-budget=8000 --dump-dom` (virtual time, as a screenshot
  tool runs the page), the status line is never the bare "loading…": it is the ready line or says
  what it waits for.
Ends with "browser: N passed, M failed".
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

from selenium.webdriver.common.by import By

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_viewer import browser, check, failed, passed  # noqa: E402


def status(driver):
    el = driver.find_element(By.ID, "status")
    return el.text, "error" in (el.get_attribute("class") or "")


def held_model(base):
    profile = tempfile.mkdtemp(prefix="viewer-wait-")
    driver = browser(profile)
    try:
        # Every request for /robot is paused, and never continued: the model never arrives.
        driver.execute_cdp_cmd("Fetch.enable", {"patterns": [{"urlPattern": "*/robot", "requestStage": "Request"}]})
        driver.get(base + "/")
        early = ""
        deadline = time.time() + 2.5
        while time.time() < deadline:
            early, _ = status(driver)
            if early.startswith("loading: waiting for the model"):
                break
            time.sleep(0.05)
        check(
            "while GET /robot is held back, the page says at once that it waits for the model",
            early.startswith("loading: waiting for the model (GET /robot"),
            repr(early),
        )
        time.sleep(4.0)
        late, bad = status(driver)
        check(
            "after a few seconds it says so in words, how long, and what to check",
            re.match(r"still waiting for the model \(GET /robot.*\((\d+) s\): .*server", late) is not None and bad,
            f"{late!r} (shown as an error: {bad})",
        )
        ready = driver.execute_script("return !!(window.baxterViewer && baxterViewer.ready)")
        check("and it is not ready", not ready)
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def no_webgl(base):
    profile = tempfile.mkdtemp(prefix="viewer-nogl-")
    os.environ["VIEWER_EXTRA_FLAGS"] = (os.environ.get("VIEWER_EXTRA_FLAGS", "") + " --disable-webgl --disable-3d-apis").strip()
    try:
        driver = browser(profile)
    finally:
        os.environ["VIEWER_EXTRA_FLAGS"] = os.environ["VIEWER_EXTRA_FLAGS"].replace("--disable-webgl --disable-3d-apis", "").strip()
    try:
        driver.get(base + "/")
        text, bad = "", False
        deadline = time.time() + 10
        while time.time() < deadline:
            text, bad = status(driver)
            if "WebGL" in text and bad:
                break
            time.sleep(0.1)
        check(
            "with WebGL turned off, the page says that WebGL is not available",
            text.startswith("WebGL is not available") and bad,
            repr(text),
        )
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def virtual_time(base):
    profile = tempfile.mkdtemp(prefix="viewer-vt-")
    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    texts = []
    try:
        for _ in range(3):
            out = subprocess.run(
                [
                    chromium, "--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                    "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
                    f"--user-data-dir={profile}", "--virtual-time-budget=8000", "--dump-dom", base + "/",
                ],
                capture_output=True, text=True, timeout=120,
            ).stdout
            m = re.search(r'<div id="status"[^>]*>(.*?)</div>', out, re.S)
            texts.append(m.group(1).strip() if m else "(no status element)")
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    said = [t for t in texts if t != "loading…" and (t.startswith(("loading: waiting for", "still waiting for")) or "·" in t)]
    check(
        "under --virtual-time-budget=8000 the status line is never the bare 'loading…'",
        len(said) == len(texts),
        "; ".join(repr(t[:120]) for t in texts),
    )


def main():
    base = sys.argv[1].rstrip("/")
    held_model(base)
    no_webgl(base)
    virtual_time(base)


if __name__ == "__main__":
    main()
    print(f"\nbrowser: {len(passed)} passed, {len(failed)} failed")
    sys.exit(1 if failed else 0)
