#!/usr/bin/env python3
"""Opens an HTML page in a real browser (Debian's chromium-headless-shell) and reports what a reader would see.

Speaks the Chrome DevTools Protocol over a pipe (--remote-debugging-pipe: fd 3 carries commands in, fd 4 replies
out, each message JSON ended by a NUL byte), so nothing listens on a port. Reports the console errors, uncaught
exceptions and failed loads the page logged; each <video>'s metadata (duration, size) or its error; each <img>'s
natural size; and a full-page screenshot.

Usage: browser_check.py PAGE.html SCREENSHOT.png   (prints the findings as JSON; exit 1 when any check fails)
"""
import base64
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

BROWSER = shutil.which("chromium-headless-shell") or "/usr/lib/chromium/chromium-headless-shell"
TIMEOUT_S = 90

VIDEO_METADATA = """
Promise.all(Array.from(document.querySelectorAll('video')).map(v => new Promise(resolve => {
  const done = () => resolve({src: v.getAttribute('src'), duration: v.duration, width: v.videoWidth,
                              height: v.videoHeight, error: v.error ? v.error.code : null});
  if (v.readyState >= 1 || v.error) return done();
  v.addEventListener('loadedmetadata', done);
  v.addEventListener('error', done);
  setTimeout(done, 30000);
})))
"""
IMAGES = "Array.from(document.images).map(i => ({src: i.getAttribute('src'), complete: i.complete, width: i.naturalWidth, height: i.naturalHeight}))"


class Browser:
    """One headless browser with one page, driven over the DevTools pipe."""

    def __init__(self):
        self.profile = tempfile.mkdtemp(prefix="parkstack_chromium_")
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        # The browser reads fd 3 and writes fd 4: move our pipe ends there in the child.
        def wire():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)
        self.process = subprocess.Popen(
            [BROWSER, "--remote-debugging-pipe", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--disable-extensions", "--mute-audio", f"--user-data-dir={self.profile}", "about:blank"],
            pass_fds=(3, 4), preexec_fn=wire,  # wire() runs before the unlisted fds are closed stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.session = None

    def close(self):
        try:
            self.send("Browser.close", session=False)
        except (OSError, RuntimeError, TimeoutError):
            pass
        try:
            self.process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self.to_browser)
        os.close(self.from_browser)
        shutil.rmtree(self.profile, ignore_errors=True)

    def read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("the browser did not answer")
            chunk = os.read(self.from_browser, 1 << 16)
            if not chunk:
                raise RuntimeError("the browser closed the pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=True):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            reply = self.read_message(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method):
        deadline = time.monotonic() + TIMEOUT_S
        while not any(e.get("method") == method for e in self.events):
            self.events.append(self.read_message(deadline))

    def open(self, url, width=1280, height=900):
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True}, session=False)["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.send(f"{domain}.enable")
        self.send("Emulation.setDeviceMetricsOverride", {"width": width, "height": height, "deviceScaleFactor": 1,
                                                         "mobile": False})
        self.send("Page.navigate", {"url": url})
        self.wait_for("Page.loadEventFired")

    def evaluate(self, expression):
        result = self.send("Runtime.evaluate", {"expression": expression, "awaitPromise": True, "returnByValue": True})
        if "exceptionDetails" in result:
            raise RuntimeError(f"evaluate: {result['exceptionDetails']}")
        return result["result"]["value"]

    def screenshot(self):
        return base64.b64decode(self.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True})["data"])

    def errors(self):
        """What the page logged as an error: console.error, uncaught exceptions, failed loads."""
        found = []
        for e in self.events:
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                found.append("console: " + " ".join(str(a.get("value", a.get("description"))) for a in params["args"]))
            elif method == "Runtime.exceptionThrown":
                found.append("exception: " + params["exceptionDetails"].get("text", ""))
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                found.append(f"log: {params['entry'].get('text')} ({params['entry'].get('url', '')})")
        return found


def check_page(page, screenshot_file):
    """Findings of one page: errors, videos, images, the screenshot file; and the problems among them."""
    browser = Browser()
    try:
        browser.open(pathlib.Path(page).resolve().as_uri())
        findings = {"videos": browser.evaluate(VIDEO_METADATA), "images": browser.evaluate(IMAGES)}
        pathlib.Path(screenshot_file).write_bytes(browser.screenshot())
        findings["errors"] = browser.errors()
    finally:
        browser.close()
    problems = list(findings["errors"])
    for v in findings["videos"]:
        if v["error"] is not None or not v["duration"] or v["duration"] <= 0 or not v["width"] or not v["height"]:
            problems.append(f"video {v['src']}: no metadata ({v})")
    for i in findings["images"]:
        if not i["complete"] or i["width"] <= 0:
            problems.append(f"image {i['src']}: not decoded")
    findings["problems"] = problems
    return findings


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    findings = check_page(argv[1], argv[2])
    print(json.dumps(findings, indent=1))
    return 1 if findings["problems"] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
