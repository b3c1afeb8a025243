#!/usr/bin/env python3
"""The replay page in a real browser: headless Chromium, network off, checked from the page's own state.

Runs `emonav sim SCENARIO --out WORK/out`, opens WORK/out/<name>/replay.html in headless Chromium driven
over the DevTools protocol on a pipe (no port, no network), and checks that:
  - the page loaded every tick of the episode (trajectory.csv counts them independently of the page),
  - rendering every tick puts the robot where the data says (the page's self-test), labels do not overlap,
  - a click on the time slider moves the robot to that tick's pose, Play advances time, Pause stops it,
  - an event on the timeline jumps to its tick,
  - the navigator's parts are drawn (the page `emonav sim` writes records them): the global plan and the
    chosen local trajectory of a tick with as many points as the data holds for it, one predicted path per
    perceived person (a walker's with every predicted point), and the legend lists them with nothing
    "not recorded",
  - no console error, no uncaught exception, no error log entry (a CSP violation or a failed load would be
    one) and no request other than the file itself,
  - a screenshot is not blank (enough non-background pixels and colours); it is written to --screenshot.
With --fixture, a second page with every optional part filled synthetically (global plan, local
trajectory, perceived people with predictions; tests/browser/replay_fixture.cpp) passes the same checks.
The browser runs in a new network namespace (`unshare -n`, or `unshare -rn` without root) so the page
cannot reach any network; where neither works, through a proxy that refuses every connection. The whole
run is bounded by --timeout; the browser is ended in every case.

Exit status: 0 passed, 1 failed, 77 skipped (no Chromium, unless EMONAV_REQUIRE_BROWSER=1).
Standard library only.
"""
import argparse
import base64
import csv
import json
import os
import queue
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib

SKIP = 77
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
                  "--disable-extensions", "--mute-audio", "--remote-debugging-pipe",
                  "--proxy-server=http://127.0.0.1:9", "--proxy-bypass-list=<-loopback>"]
VIEW = [1360, 980]  # [px] the viewport (--viewport)


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


# ---------------------------------------------------------------------------------------------- DevTools
class DevTools:
    """The DevTools protocol over Chromium's --remote-debugging-pipe (fd 3 in, fd 4 out, NUL-separated)."""

    def __init__(self, command, deadline):
        self.deadline = deadline
        to_r, self.to_w = os.pipe()
        self.from_r, from_w = os.pipe()
        launcher = 'exec "$@" 3<&%d 4>&%d' % (to_r, from_w)
        self.stderr = tempfile.TemporaryFile()
        self.proc = subprocess.Popen(["bash", "-c", launcher, "chromium-launcher"] + command, pass_fds=(to_r, from_w),
                                     stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=self.stderr,
                                     start_new_session=True)
        os.close(to_r)
        os.close(from_w)
        self.next_id = 0
        self.replies = {}
        self.events = queue.Queue()
        self.lock = threading.Condition()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        buf = b""
        while True:
            try:
                chunk = os.read(self.from_r, 65536)
            except OSError:
                chunk = b""
            if not chunk:
                with self.lock:
                    self.replies["closed"] = True
                    self.lock.notify_all()
                return
            buf += chunk
            while b"\0" in buf:
                raw, buf = buf.split(b"\0", 1)
                msg = json.loads(raw)
                if "id" in msg:
                    with self.lock:
                        self.replies[msg["id"]] = msg
                        self.lock.notify_all()
                else:
                    self.events.put(msg)

    def remaining(self):
        left = self.deadline - time.monotonic()
        if left <= 0:
            raise Failure("timed out")
        return left

    def send(self, method, params=None, session=None):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.to_w, json.dumps(msg).encode() + b"\0")
        with self.lock:
            while self.next_id not in self.replies:
                if "closed" in self.replies:
                    raise Failure("the browser closed the pipe during " + method)
                self.lock.wait(timeout=min(1.0, self.remaining()))
                self.remaining()
            reply = self.replies.pop(self.next_id)
        if "error" in reply:
            raise Failure("%s failed: %s" % (method, reply["error"]))
        return reply.get("result", {})

    def close(self):
        try:
            if self.proc.poll() is None:
                try:
                    os.write(self.to_w, json.dumps({"id": 0, "method": "Browser.close"}).encode() + b"\0")
                    self.proc.wait(timeout=5)
                except (OSError, subprocess.TimeoutExpired):
                    pass
        finally:
            if self.proc.poll() is None:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
            else:
                try:
                    os.killpg(self.proc.pid, signal.SIGKILL)  # any helper process left in the group
                except ProcessLookupError:
                    pass
            for fd in (self.to_w, self.from_r):
                try:
                    os.close(fd)
                except OSError:
                    pass

    def stderr_text(self):
        self.stderr.seek(0)
        return self.stderr.read().decode(errors="replace")


class Page:
    """One tab: evaluates expressions, collects console errors, exceptions, error logs and requests."""

    def __init__(self, tools):
        self.tools = tools
        target = tools.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = tools.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        self.problems = []
        self.requests = []
        self.loaded = False
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(domain + ".enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": VIEW[0], "height": VIEW[1], "deviceScaleFactor": 1, "mobile": False})

    def call(self, method, params=None):
        result = self.tools.send(method, params, self.session)
        self.drain()
        return result

    def drain(self):
        while True:
            try:
                ev = self.tools.events.get_nowait()
            except queue.Empty:
                return
            self.observe(ev)

    def observe(self, ev):
        method, p = ev.get("method"), ev.get("params", {})
        if method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            self.problems.append("console.%s: %s" % (p["type"], " ".join(str(a.get("value", a.get("description")))
                                                                        for a in p.get("args", []))))
        elif method == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            self.problems.append("exception: %s %s" % (d.get("text"), d.get("exception", {}).get("description", "")))
        elif method == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            e = p["entry"]
            self.problems.append("log error (%s): %s %s" % (e.get("source"), e.get("text"), e.get("url", "")))
        elif method == "Network.requestWillBeSent":
            self.requests.append(p.get("request", {}).get("url", ""))
        elif method == "Page.loadEventFired":
            self.loaded = True

    def wait_for(self, predicate, what, limit=20.0):
        end = time.monotonic() + limit
        while not predicate():
            if time.monotonic() > end:
                raise Failure("waiting for " + what + ": timed out")
            try:
                self.observe(self.tools.events.get(timeout=min(0.2, self.tools.remaining())))
            except queue.Empty:
                pass

    def eval(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in r:
            raise Failure("evaluating %r: %s" % (expression, r["exceptionDetails"].get("exception", {}).get("description")))
        return r["result"].get("value")

    def click(self, x, y):
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})

    def sleep(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            try:
                self.observe(self.tools.events.get(timeout=max(0.01, min(0.1, end - time.monotonic()))))
            except queue.Empty:
                pass


# ---------------------------------------------------------------------------------------------- PNG
def png_pixels(png):
    """(width, height, rows of RGB(A) tuples as bytes) of an 8-bit RGB or RGBA PNG."""
    check(png[:8] == b"\x89PNG\r\n\x1a\n", "screenshot is not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(png):
        length, kind = struct.unpack(">I4s", png[pos:pos + 8])
        body = png[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            check(depth == 8 and colour in (2, 6), "unexpected PNG format %d/%d" % (depth, colour))
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b, c = prev[x], prev[x - channels] if x >= channels else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + ((a + b) >> 1)) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def screenshot_stats(png):
    width, height, channels, rows = png_pixels(png)
    counts = {}
    for row in rows[::2]:
        for x in range(0, width * channels, channels * 2):
            key = row[x:x + 3]
            counts[key] = counts.get(key, 0) + 1
    total = sum(counts.values())
    background = max(counts.values())
    return {"width": width, "height": height, "colours": len(counts), "non_background": 1.0 - background / total}


# ---------------------------------------------------------------------------------------------- the test
def network_wrapper():
    """The command prefix that gives the browser no network, and its name."""
    for prefix in (["unshare", "-n"], ["unshare", "-rn"]):
        if shutil.which(prefix[0]) and subprocess.run(prefix + ["true"], stdout=subprocess.DEVNULL,
                                                      stderr=subprocess.DEVNULL).returncode == 0:
            return prefix, " ".join(prefix) + " (a new network namespace without interfaces)"
    return [], "no namespace available: only the refusing proxy keeps the browser off the network"


def ticks_in_trajectory(path):
    with open(path, newline="") as f:
        return len({row["t"] for row in csv.DictReader(f)})


def page_data(path):
    """The JSON a replay page embeds."""
    text = open(path, encoding="utf-8").read()
    begin = text.index('<script type="application/json" id="replay-data">') + len('<script type="application/json" id="replay-data">')
    return json.loads(text[begin:text.index("</script>", begin)])


def check_page(tools, path, poses, screenshot=None):
    """Opens `path` in a new tab and checks it; `poses` are the robot's (x, y) per tick, from outside the page."""
    page = Page(tools)
    url = "file://" + os.path.abspath(path)
    page.call("Page.navigate", {"url": url})
    page.wait_for(lambda: page.loaded, "the load event")
    page.wait_for(lambda: page.eval("document.getElementById('replay-state').dataset.ready === 'true'"),
                  "the page to be ready")
    state = lambda key: page.eval("document.getElementById('replay-state').dataset.%s" % key)
    n = len(poses)
    print("page:", os.path.basename(os.path.dirname(path)) + "/" + os.path.basename(path))

    # Every tick loaded and drawn where the data says.
    loaded = int(state("ticksLoaded"))
    check(loaded == n, "page loaded %d ticks, expected %d" % (loaded, n))
    result = page.eval("window.emonavReplay.selfTest()")
    print("  self-test:", result)
    check(result["rendered"] == n and result["misplaced"] == 0, "self-test: %s" % result)
    check(result["label_overlaps"] == 0, "labels overlap at %d tick-pairs" % result["label_overlaps"])

    # A click on the slider moves the robot to that tick's pose.
    page.eval("window.scrollTo(0, 0)")
    box = page.eval("(function(){const r=document.getElementById('slider').getBoundingClientRect();"
                    "return [r.left, r.top, r.width, r.height];})()")
    before = page.eval("window.emonavReplay.robotPixel()")
    page.click(box[0] + 0.75 * box[2], box[1] + box[3] / 2)
    tick = int(state("tick"))
    check(abs(tick - 0.75 * (n - 1)) <= 0.05 * n, "a click at 75 %% of the slider went to tick %d of %d" % (tick, n))
    after = page.eval("window.emonavReplay.robotPixel()")
    want = page.eval("window.emonavReplay.mapPixel(%r, %r)" % poses[tick])
    check(abs(after[0] - want[0]) < 0.6 and abs(after[1] - want[1]) < 0.6,
          "robot drawn at %s, its pose at tick %d is at %s" % (after, tick, want))
    check(abs(after[0] - before[0]) + abs(after[1] - before[1]) > 5, "the slider did not move the robot")
    print("  slider: tick 0 -> %d, robot %s -> %s px" % (tick, before, after))

    # Play advances time, Pause stops it.
    page.eval("window.emonavReplay.seek(0)")
    play = page.eval("(function(){const r=document.getElementById('play').getBoundingClientRect();"
                     "return [r.left + r.width / 2, r.top + r.height / 2];})()")
    page.click(play[0], play[1])
    page.sleep(1.5)
    playing_tick = int(state("tick"))
    check(state("playing") == "true" and playing_tick > 0, "Play did not advance (tick %d)" % playing_tick)
    page.click(play[0], play[1])
    paused = int(state("tick"))
    page.sleep(0.5)
    check(state("playing") == "false" and int(state("tick")) == paused, "Pause did not stop the replay")
    print("  play: 1.5 s at 1x reached tick %d; paused at %d" % (playing_tick, paused))

    # Every event mark on the timeline jumps to its tick.
    events = int(state("events"))
    for i in range(events):
        target = page.eval("(function(){const m=document.querySelector('#event-marks [data-event=\"%d\"]');"
                           "const r=m.getBoundingClientRect();return [r.left+r.width/2, r.top+r.height/2,"
                           " JSON.parse(document.getElementById('replay-data').textContent).events[%d].tick];})()" % (i, i))
        page.click(target[0], target[1])
        check(int(state("tick")) == target[2], "event mark %d went to tick %s, not %s" % (i, state("tick"), target[2]))
    print("  event marks: %d, each jumps to its tick" % events)

    # The navigator's parts are drawn at a tick a third of the way: the global plan and the local trajectory
    # with the points the data holds for that tick, a predicted path per perceived person, all in the legend.
    drawn = page.eval("""(function(){
      const R = window.emonavReplay, d = JSON.parse(document.getElementById('replay-data').textContent);
      const k = Math.floor(R.tickCount / 3);
      R.seek(k);
      const lines = document.querySelectorAll('#plans > polyline');
      const count = function (line) { const p = line.getAttribute('points').trim(); return p ? p.split(' ').length : 0; };
      const gp = d.global_plans.tick_path[k], lt = d.local_trajectories.tick_path[k];
      const legend = document.getElementById('legend').textContent;
      return {tick: k, plan: count(lines[0]), plan_data: gp >= 0 ? d.global_plans.paths[gp].length / 2 : 0,
              local: count(lines[1]), local_data: lt >= 0 ? d.local_trajectories.paths[lt].length / 3 : 0,
              predicted: document.querySelectorAll('#predicted polyline[visibility="visible"]').length,
              tracks: d.tracks.length ? d.tracks[k].length : 0,
              legend: ['global plan', 'chosen local trajectory', 'as perceived'].every(function (s) { return legend.indexOf(s) >= 0; }),
              not_recorded: legend.indexOf('not recorded') >= 0};
    })()""")
    # A walker's predicted path (where the episode has one) is drawn from its track with every predicted point.
    walker = page.eval("""(function(){
      const R = window.emonavReplay, d = JSON.parse(document.getElementById('replay-data').textContent);
      for (let k = 0; k < d.tracks.length; ++k)
        for (let j = 0; j < d.tracks[k].length; ++j)
          if (d.tracks[k][j][3].length > 0) {
            R.seek(k);
            const line = document.querySelectorAll('#predicted polyline')[j];
            return {tick: k, drawn: line.getAttribute('visibility') === 'visible' ? line.getAttribute('points').trim().split(' ').length : 0,
                    data: 1 + d.tracks[k][j][3].length / 2, legend: document.getElementById('legend').textContent.indexOf('predicted path of') >= 0};
          }
      return null;
    })()""")
    if walker is not None:
        check(walker["drawn"] == walker["data"] and walker["legend"], "a walker's predicted path is not drawn: %s" % walker)
    check(drawn["plan"] >= 2 and drawn["plan"] == drawn["plan_data"], "global plan not drawn as recorded: %s" % drawn)
    check(drawn["local"] >= 2 and drawn["local"] == drawn["local_data"], "local trajectory not drawn as recorded: %s" % drawn)
    check(drawn["predicted"] > 0 and drawn["predicted"] == drawn["tracks"], "predicted paths not drawn: %s" % drawn)
    check(drawn["legend"] and not drawn["not_recorded"], "the legend does not list the navigator's parts: %s" % drawn)
    print("  navigator's parts at tick %d: plan %d points, local trajectory %d, %d predicted paths; %s"
          % (drawn["tick"], drawn["plan"], drawn["local"], drawn["predicted"],
             "a walker's predicted path of %d points at tick %d" % (walker["drawn"], walker["tick"]) if walker else "nobody walked"))

    # A screenshot at the moment of the highest SII.
    page.eval("(function(){const d=JSON.parse(document.getElementById('replay-data').textContent);"
              "let k=0;d.sii.forEach(function(v,i){if(v>d.sii[k])k=i;});window.emonavReplay.seek(k);})()")
    shot = base64.b64decode(page.call("Page.captureScreenshot", {"format": "png"})["data"])
    if screenshot:
        with open(screenshot, "wb") as f:
            f.write(shot)
    stats = screenshot_stats(shot)
    print("  screenshot:", stats)
    check(stats["non_background"] > 0.05 and stats["colours"] >= 8, "the screenshot looks blank: %s" % stats)

    page.drain()
    check(not page.problems, "the page reported errors:\n  " + "\n  ".join(page.problems))
    foreign = [u for u in page.requests if not (u.startswith("file://") or u.startswith("data:") or u == "about:blank")]
    check(not foreign, "the page requested %s" % foreign)
    check(page.requests.count(url) == 1 and len(page.requests) == 1, "requests: %s" % page.requests)


def run(args):
    deadline = time.monotonic() + args.timeout
    out = os.path.join(args.work, "out")
    shutil.rmtree(out, ignore_errors=True)
    sim = subprocess.run([args.emonav, "sim", args.scenario, "--out", out], capture_output=True, text=True,
                         timeout=max(1.0, deadline - time.monotonic()))
    check(sim.returncode == 0, "emonav sim failed: " + sim.stderr)
    index = open(os.path.join(out, "index.html"), encoding="utf-8").read()
    names = [d for d in sorted(os.listdir(out)) if os.path.isdir(os.path.join(out, d))]
    check(len(names) == 1, "expected one episode folder, found %s" % names)
    name = names[0]
    check('href="%s/replay.html"' % name in index, "index.html does not link %s/replay.html" % name)
    # The robot's pose per tick from trajectory.csv, independently of the page.
    poses = {}
    with open(os.path.join(out, name, "trajectory.csv"), newline="") as f:
        for row in csv.DictReader(f):
            poses.setdefault(float(row["t"]), (float(row["robot_x"]), float(row["robot_y"])))
    poses = [poses[t] for t in sorted(poses)]
    pages = [(os.path.join(out, name, "replay.html"), poses, args.screenshot)]
    if args.fixture:
        full = os.path.join(args.work, "navigator_fixture.html")
        fx = subprocess.run([args.fixture, args.scenario, full], capture_output=True, text=True,
                            timeout=max(1.0, deadline - time.monotonic()))
        check(fx.returncode == 0, "the fixture failed: " + fx.stderr)
        d = page_data(full)
        shot = os.path.splitext(args.screenshot)[0] + "_navigator.png" if args.screenshot else None
        pages.append((full, list(zip(d["robot"]["x"], d["robot"]["y"])), shot))

    chromium = args.chromium or shutil.which("chromium")
    wrapper, isolation = network_wrapper()
    profile = tempfile.mkdtemp(prefix="emonav-chromium-")
    print("browser: %s; network: %s" % (chromium, isolation))
    tools = DevTools(wrapper + [chromium] + CHROMIUM_FLAGS + ["--user-data-dir=" + profile,
                                                             "--window-size=%d,%d" % tuple(VIEW)], deadline)
    try:
        for path, page_poses, shot in pages:
            check_page(tools, path, page_poses, shot)
    except Failure:
        sys.stderr.write(tools.stderr_text()[-4000:])
        raise
    finally:
        tools.close()
        shutil.rmtree(profile, ignore_errors=True)
    print("replay pages: passed")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--emonav", required=True, help="the emonav CLI")
    ap.add_argument("--scenario", required=True, help="scenario YAML to replay")
    ap.add_argument("--work", required=True, help="work folder (outputs, screenshot)")
    ap.add_argument("--screenshot", help="write the screenshot of the episode's page (PNG) here")
    ap.add_argument("--fixture", help="replay_fixture binary: also check a page with every optional part filled")
    ap.add_argument("--chromium", help="Chromium binary (default: chromium on PATH)")
    ap.add_argument("--timeout", type=float, default=120.0, help="bound on the whole run [s]")
    ap.add_argument("--viewport", default="%dx%d" % tuple(VIEW), help="viewport WIDTHxHEIGHT [px]")
    args = ap.parse_args()
    VIEW[:] = [int(v) for v in args.viewport.lower().split("x")]
    if not (args.chromium or shutil.which("chromium")):
        if os.environ.get("EMONAV_REQUIRE_BROWSER") == "1":
            print("FAILED: chromium is not installed (EMONAV_REQUIRE_BROWSER=1)")
            return 1
        print("skipped: chromium is not installed")
        return SKIP
    os.makedirs(args.work, exist_ok=True)
    # Terminated (e.g. by a test driver's timeout): unwind, so that the browser is ended too.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("FAILED: terminated"))
    try:
        run(args)
    except (Failure, subprocess.TimeoutExpired, OSError) as e:
        print("FAILED:", e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
