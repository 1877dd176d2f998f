#!/usr/bin/env python3
"""The replay page of real runs in a real browser (docs/rendering.md, "Replay"), run by CTest.

`asr run` writes replay.html for ASR in C2 constellation 5 and for coverage in C1; headless
Chromium (Debian's) opens each from disk, and the test checks that the page logs no console
error and throws nothing, that its picture is not blank, and that moving the slider to another
view changes what the canvas shows. A copy of the page with an error planted in it must fail
the same checks, so a browser that stopped reporting errors cannot pass it silently.

Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe: JSON messages
ending in NUL, read by Chromium from fd 3 and written to fd 4), so no npm package is needed.
--measure prints the C2 page's size and load time for docs/benchmarks.md instead of testing.
"""

import argparse
import base64
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

from PIL import Image, ImageChops, ImageStat

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WIDTH, HEIGHT = 1280, 720
LOAD_TIMEOUT_S = 30


class Chromium:
    def __init__(self, binary, profile, log):
        to_chrome, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome = os.pipe()
        args = ["--headless=new", "--no-sandbox", "--remote-debugging-pipe",
                f"--user-data-dir={profile}", f"--window-size={WIDTH},{HEIGHT}",
                # WebGL on the CPU: there is no GPU here, and Chromium no longer falls back
                # to SwiftShader silently.
                "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                "--no-first-run", "--no-default-browser-check", "--hide-scrollbars",
                "--mute-audio", "about:blank"]
        # The shell puts the pipe's ends on fds 3 and 4, where Chromium expects them (bash:
        # dash takes no fd above 9).
        self.proc = subprocess.Popen(
            ["/bin/bash", "-c", f'exec "$0" "$@" 3<&{to_chrome} 4>&{from_chrome}', binary, *args],
            pass_fds=(to_chrome, from_chrome), stdin=subprocess.DEVNULL,
            stdout=log, stderr=log)
        os.close(to_chrome)
        os.close(from_chrome)
        self._buffer = b""
        self._next_id = 0
        self.events = []
        self.session = None

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("Chromium did not answer")
            chunk = os.read(self._from_chrome, 1 << 16)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, timeout_s=LOAD_TIMEOUT_S, session=True):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self._to_chrome, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout_s
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def open_page(self):
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)
        self.session = self.send("Target.attachToTarget",
                                 {"targetId": target["targetId"], "flatten": True},
                                 session=False)["sessionId"]
        for domain in ("Runtime", "Log", "Page"):
            self.send(f"{domain}.enable")
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False})

    def evaluate(self, expression):
        result = self.send("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                                "returnByValue": True})
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def errors(self):
        """The page's console errors, uncaught exceptions and error log entries so far."""
        out = []
        for e in self.events:
            p = e.get("params", {})
            if e["method"] == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
                out.append("console.error: " + " ".join(str(a.get("value", a.get("description")))
                                                        for a in p["args"]))
            elif e["method"] == "Runtime.exceptionThrown":
                d = p["exceptionDetails"]
                out.append("uncaught: " + d.get("exception", {}).get("description", d["text"]))
            elif e["method"] == "Log.entryAdded" and p["entry"]["level"] == "error":
                out.append("log: " + p["entry"]["text"])
        return out

    def load(self, path, fragment):
        """Opens the file and waits until the page says it has drawn (body[data-ready], the ms
        since navigation) or an error shows; returns the wall seconds it took and the page's ms."""
        self.send("Page.navigate", {"url": "about:blank"})  # a new document, not a new fragment
        self.events.clear()
        t0 = time.monotonic()
        self.send("Page.navigate", {"url": f"file://{path}#{fragment}"})
        while time.monotonic() - t0 < LOAD_TIMEOUT_S:
            ready = self.evaluate("document.body ? document.body.dataset.ready || '' : ''")
            if ready or self.errors():
                return time.monotonic() - t0, float(ready) if ready else None
            time.sleep(0.05)
        raise TimeoutError(f"{path}: not drawn after {LOAD_TIMEOUT_S} s")

    def canvas(self):
        """A screenshot of the page's canvas alone (the caption beside it changes too)."""
        self.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        box = self.evaluate("(() => { const r = document.querySelector('#view canvas')"
                            ".getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; })()")
        shot = self.send("Page.captureScreenshot", {"format": "png", "clip": {
            "x": box[0], "y": box[1], "width": box[2], "height": box[3], "scale": 1}})
        return Image.open(io.BytesIO(base64.b64decode(shot["data"]))).convert("RGB")

    def close(self):
        try:
            self.send("Browser.close", session=False, timeout_s=5)
        except (RuntimeError, TimeoutError, OSError):
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._to_chrome)
        os.close(self._from_chrome)


def run_asr(asr, out, *args):
    subprocess.run([asr, "run", *args, "--snapshots", "none", "--out", out], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
    page = os.path.join(out, "replay.html")
    assert os.path.isfile(page), f"asr run wrote no {page}"
    return page


def views_of(page):
    """The number of views the page's data holds."""
    with open(page, encoding="utf-8") as f:
        text = f.read()
    start = text.index('<script type="application/json" id="replay-data">')
    data = text[text.index(">", start) + 1:text.index("</script>", start)]
    return len(json.loads(data)["views"])


def not_blank(image):
    """Pixels vary: more than a background with a few specks."""
    stat = ImageStat.Stat(image)
    colours = image.quantize(colors=64).getcolors()
    return max(stat.stddev) > 10 and len(colours) >= 8


def differing_share(a, b):
    diff = ImageChops.difference(a, b).convert("L").point(lambda v: 255 if v > 24 else 0)
    return sum(diff.histogram()[255:]) / (a.width * a.height)


class Failures:
    def __init__(self):
        self.lines = []
        self.passed = 0

    def check(self, ok, what):
        print(("ok      " if ok else "FAILED  ") + what)
        if ok:
            self.passed += 1
        else:
            self.lines.append(what)


def check_page(browser, page, name, failures):
    """Loads the page at view 1, then moves the slider to the last view; keeps both pictures
    beside the page."""
    views = views_of(page)
    wall_s, page_ms = browser.load(page, "step=1")
    failures.check(not browser.errors(), f"{name}: no console error on load {browser.errors()}")
    failures.check(page_ms is not None, f"{name}: drawn ({wall_s:.2f} s, page {page_ms} ms)")
    first = browser.canvas()
    failures.check(not_blank(first), f"{name}: the first view is drawn (not blank)")
    failures.check(views >= 2, f"{name}: {views} views")
    browser.evaluate(f"(() => {{ const s = document.getElementById('slider'); s.value = '{views}';"
                     " s.dispatchEvent(new Event('input')); })()")
    last = browser.canvas()
    first.save(page.replace(".html", "-first.png"))
    last.save(page.replace(".html", "-last.png"))
    share = differing_share(first, last)
    failures.check(share > 0.002, f"{name}: the slider at view {views} changes the picture "
                                  f"({100 * share:.2f} % of the pixels)")
    failures.check(browser.evaluate("location.hash") == f"#step={views}",
                   f"{name}: the fragment follows the slider")
    # "Save glTF": the view's scene as binary glTF 2.0, its header and JSON chunk read back.
    glb = browser.evaluate(
        "window.replaySceneAsGlb().then((b) => { const v = new DataView(b);"
        " const magic = String.fromCharCode(...new Uint8Array(b, 0, 4));"
        " const json = JSON.parse(new TextDecoder().decode(new Uint8Array(b, 20, v.getUint32(12, true))));"
        " return { bytes: b.byteLength, magic, version: v.getUint32(4, true),"
        " length: v.getUint32(8, true), nodes: json.nodes.length, meshes: json.meshes.length,"
        " lines: json.meshes.flatMap((m) => m.primitives).filter((p) => p.mode === 1).length }; })")
    failures.check(glb["magic"] == "glTF" and glb["version"] == 2 and glb["length"] == glb["bytes"],
                   f"{name}: the view saves as binary glTF 2.0 ({glb})")
    failures.check(glb["meshes"] >= 10 and glb["lines"] >= 1 and glb["nodes"] >= glb["meshes"],
                   f"{name}: the glTF holds the world's meshes and the view's lines ({glb})")
    failures.check(not browser.errors(), f"{name}: no console error after stepping "
                                         f"{browser.errors()}")


def check_broken_page(browser, page, failures):
    """The negative control: errors planted in a copy of the page are seen."""
    with open(page, encoding="utf-8") as f:
        text = f.read()
    broken = page.replace(".html", "-broken.html")
    planted = ('<script>console.error("planted error");</script>'
               '<script>undefinedFunctionOfTheBrokenPage();</script>')
    with open(broken, "w", encoding="utf-8") as f:
        f.write(text.replace("<body>", "<body>" + planted, 1))
    browser.load(broken, "step=1")
    seen = browser.errors()
    failures.check(any("planted error" in e for e in seen) and
                   any("undefinedFunctionOfTheBrokenPage" in e for e in seen),
                   f"a page with planted errors is caught ({seen})")


def measure(chromium, page, work, log, loads=5):
    """The page's size, and the time from navigation until it has drawn, each load in a browser
    of its own (cold: a new profile, the GPU process and shaders started anew), then once more
    in the same browser (warm)."""
    print(f"size {os.path.getsize(page)} bytes, {views_of(page)} views")
    for k in range(loads):
        browser = Chromium(chromium, os.path.join(work, f"profile-{k}"), log)
        try:
            browser.open_page()
            cold_s, cold_ms = browser.load(page, "step=1")
            warm_s, warm_ms = browser.load(page, "step=1")
            print(f"load {k + 1}: cold {cold_s:.2f} s (page {cold_ms:.0f} ms), "
                  f"warm {warm_s:.2f} s (page {warm_ms:.0f} ms), errors {browser.errors()}")
        finally:
            browser.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--asr", required=True, help="the asr program")
    parser.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    parser.add_argument("--measure", action="store_true",
                        help="print the C2 page's size and load times (docs/benchmarks.md)")
    parser.add_argument("--keep", action="store_true", help="keep the work folder")
    options = parser.parse_args()
    if not shutil.which(options.chromium):
        print(f"no Chromium at '{options.chromium}': scripts/setup installs Debian's chromium")
        return 1

    work = tempfile.mkdtemp(prefix="asr-replay-test-")
    log_path = os.path.join(work, "chromium.log")
    failures = Failures()
    with open(log_path, "w") as log:
        c2 = run_asr(options.asr, os.path.join(work, "c2"),
                     os.path.join(REPO, "scenarios", "C2.yaml"), "-c", "5")
        if options.measure:
            measure(options.chromium, c2, work, log)
            return 0
        browser = Chromium(options.chromium, os.path.join(work, "profile"), log)
        try:
            browser.open_page()
            check_page(browser, c2, "C2 constellation 5, asr", failures)
            coverage = run_asr(options.asr, os.path.join(work, "c1-coverage"),
                               os.path.join(REPO, "scenarios", "C1.yaml"), "--strategy",
                               "coverage")
            check_page(browser, coverage, "C1, coverage (no step records)", failures)
            check_broken_page(browser, c2, failures)
        finally:
            browser.close()
    print(f"{failures.passed} passed, {len(failures.lines)} failed")
    if failures.lines or options.keep:
        print(f"pages, screenshots and Chromium's log kept in {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures.lines else 0


if __name__ == "__main__":
    sys.exit(main())
