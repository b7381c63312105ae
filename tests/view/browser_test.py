#!/usr/bin/python3
"""The `kerf view` pages in a real browser (Debian's chromium, chromium-driver, python3-selenium).

Plans every sample with the built kerf (`--formats traj,json,html`), writes one more page with
`kerf view --run` over a small run log made here, opens each page in headless Chromium started
by this script, and checks on each:
  - the page loads with no console error;
  - the SVG holds one element per section, link and unreachable stretch of plan.json;
  - hovering a section shows its type and length;
  - the slider at t puts the blade within 0.5 mm of the trajectory's position at t
    (interpolated here from S.traj.csv, every row);
  - a screenshot has each section's colour (exporters/palette.hpp) where plan.json puts it.
Exit 0 pass, 1 fail, 77 skip (no browser here; ctest reports it as skipped).

  browser_test.py --kerf BUILD/src/cli/kerf [--samples DIR] [--keep DIR]
  browser_test.py --kerf ... --screenshot OUT.png SAMPLE   (the docs' picture)
  browser_test.py --kerf ... --bench [--page PAGE]          (10^5-row page: size, load time)
"""
import argparse
import base64
import bisect
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77
BLADE_TOLERANCE_MM = 0.5  # the promise for the blade's position at a time
COLOUR_TOLERANCE = 40  # per channel, 0-255: anti-aliasing at a band's centre stays well inside
MIN_SECTION_PX = 24  # sections shorter than this on screen are too small to sample
COLOUR_SAMPLES = 9  # points sampled along each section
COLOUR_QUORUM = 0.5  # share of them that must show the section's colour (marks cover a few)
HOVER_SECTIONS = 4  # sections hovered per page (the longest of each type first)
SLIDER_TIMES = 9  # times checked per page
WHEEL_TRIES = 6  # wheel zooms towards a section too small to hover at the fitted zoom
BENCH_LOADS = 3  # --bench loads the page this many times (the first pays for warming the browser)
RUN_TIME_SCALE = 4  # the real run's clock: disc.obj's 36 s plan in about 9 s
MIN_DWELL_S = 0.5  # dwells shorter than this are not looked for (the page lists those of 0.1 s and more)
PLAY_WAIT_S = 0.6  # playing this long at 10x must move the slider on
WHEEL_DELTA = 400  # per try: the page zooms by exp(400 * 0.0015), about 1.8 times
WINDOW = (1400, 900)
SAMPLE_EXTS = (".svg", ".dxf", ".stl", ".3mf", ".obj", ".ply")
SAMPLE_ARGS = {"sheet_inches.dxf": ["--layer", "CUT"]}  # as scripts/demo plans it: its NOTES layer is open
TYPE_NAMES = {"O": "Outside", "C": "Convex", "I": "Interior", "S": "Saw-tooth"}


def length_text(mm):
    return "%.3f m" % (mm / 1000) if abs(mm) >= 1000 else "%.1f mm" % mm


class Failures:
    def __init__(self):
        self.items = []

    def check(self, ok, what):
        if not ok:
            self.items.append(what)
            print("  FAIL " + what, flush=True)
        return ok


# ---------- reading kerf's files (independently of the page) ----------

def read_trajectory(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    head, body = rows[0], rows[1:]
    col = {n: i for i, n in enumerate(head)}
    t = [float(r[col["t"]]) for r in body]
    x = [float(r[col["x"]]) for r in body]
    y = [float(r[col["y"]]) for r in body]
    dirs = [int(r[col["dir"]]) for r in body]
    return t, x, y, dirs


def longest_dwell(traj):
    """The longest stretch of still rows between a forward and a reverse move: (t0, t1) or None."""
    t, _, _, dirs = traj
    best, i = None, 0
    while i < len(t):
        if dirs[i] != 0:
            i += 1
            continue
        j = i
        while j < len(t) and dirs[j] == 0:
            j += 1
        if 0 < i and j < len(t) and dirs[i - 1] * dirs[j] < 0 and (best is None or t[j] - t[i] > best[1] - best[0]):
            best = (t[i], t[j])
        i = j
    return best


def position_at(traj, t):
    ts, xs, ys = traj[:3]
    i = max(0, bisect.bisect_right(ts, t) - 1)
    j = min(i + 1, len(ts) - 1)
    span = ts[j] - ts[i]
    u = min(1.0, max(0.0, (t - ts[i]) / span)) if span > 0 else 0.0
    return xs[i] + u * (xs[j] - xs[i]), ys[i] + u * (ys[j] - ys[i])


def loop_points_at(loop, s0, s1, length, fractions):
    """Points of a closed loop at fractions of the stretch s0..s1 (s1 < s0 wraps)."""
    n = len(loop)
    seg = [math.dist(loop[i], loop[(i + 1) % n]) for i in range(n)]
    per = sum(seg)
    span = s1 - s0
    if span < 0 or (span == 0 and length > 0):
        span += per
    out = []
    for f in fractions:
        s = (s0 + f * span) % per
        acc = 0.0
        for i in range(n):
            if acc + seg[i] >= s and seg[i] > 0:
                u = (s - acc) / seg[i]
                a, b = loop[i], loop[(i + 1) % n]
                out.append((a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])))
                break
            acc += seg[i]
    return out


def palette_colours(source_dir):
    """The section colours from exporters/palette.hpp, the report's own palette."""
    text = open(os.path.join(source_dir, "exporters", "palette.hpp")).read()
    names = {"O": "kOutside", "C": "kConvex", "I": "kInterior", "S": "kSawTooth"}
    out = {}
    for k, name in names.items():
        m = re.search(r"\b" + name + r"\{([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\}", text)
        out[k] = tuple(round(255 * float(v)) for v in m.groups())
    return out


# ---------- the browser ----------

def find_browser():
    try:
        from selenium import webdriver  # noqa: F401
    except ImportError:
        return None, "python3-selenium is not installed"
    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    driver = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    if not os.path.exists(chromium) or not os.path.exists(driver):
        return None, "chromium or chromium-driver is not installed"
    return (chromium, driver), ""


def start_browser(chromium, driver_path):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    o = webdriver.ChromeOptions()
    o.binary_location = chromium
    for a in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--force-device-scale-factor=1", "--window-size=%d,%d" % WINDOW, "--hide-scrollbars"]:
        o.add_argument(a)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(driver_path), options=o)


def open_page(d, path):
    d.get("file://" + os.path.abspath(path))
    for _ in range(100):
        if d.execute_script("return !!(window.kerfView && window.kerfView.ready)"):
            break
        time.sleep(0.05)
    return d.execute_script("return !!(window.kerfView && window.kerfView.ready)")


def screen_pixels(d, png_b64, points):
    """RGB of a screenshot at page points, decoded by the browser off the page's DOM."""
    return d.execute_async_script("""
      const [b64, pts, done] = arguments;
      const img = new Image();
      img.onload = () => {
        const c = new OffscreenCanvas(img.width, img.height), g = c.getContext('2d');
        g.drawImage(img, 0, 0);
        done(pts.map(p => Array.from(g.getImageData(Math.round(p[0]), Math.round(p[1]), 1, 1).data.slice(0, 3))));
      };
      img.onerror = () => done(null);
      img.src = 'data:image/png;base64,' + b64;""", png_b64, points)


# ---------- the checks ----------

def check_console(d, fails, name):
    errors = [e for e in d.get_log("browser") if e.get("level") == "SEVERE"]
    fails.check(not errors, "%s: console errors: %s" % (name, errors[:3]))


def check_elements(d, plan, fails, name):
    counts = d.execute_script("""return {
      sections: document.querySelectorAll('#map .section').length,
      links: document.querySelectorAll('#map .link').length,
      unreachable: document.querySelectorAll('#map .unreachable').length}""")
    for key in ("sections", "links", "unreachable"):
        fails.check(counts[key] == len(plan[key]),
                    "%s: %d %s elements for %d in plan.json" % (name, counts[key], key, len(plan[key])))


def hover_targets(plan):
    by_type = {}
    for i, s in enumerate(plan["sections"]):
        by_type.setdefault(s["type"], []).append((s["length"], i))
    picks = [max(v)[1] for v in by_type.values()]
    rest = sorted(((s["length"], i) for i, s in enumerate(plan["sections"])), reverse=True)
    for _, i in rest:
        if len(picks) >= HOVER_SECTIONS:
            break
        if i not in picks:
            picks.append(i)
    return picks[:HOVER_SECTIONS]


def check_hover(d, plan, fails, name):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
    loops = plan["geometry"]["loops"]
    for i in hover_targets(plan):
        s = plan["sections"][i]
        pts = loop_points_at(loops[s["loop"]], s["s0"], s["s1"], s["length"], [k / 20 for k in range(1, 20)])
        spot = reachable_point(d, pts, i)
        for _ in range(WHEEL_TRIES):
            if spot is not None:
                break
            # Too small at this zoom: zoom in on it with the mouse wheel, as a person would.
            mid = d.execute_script("const q = kerfView.toScreen(arguments[0], arguments[1]); return [q.x, q.y]", *pts[len(pts) // 2])
            ActionChains(d).scroll_from_origin(ScrollOrigin.from_viewport(int(mid[0]), int(mid[1])), 0, -WHEEL_DELTA).perform()
            spot = reachable_point(d, pts, i)
        if not fails.check(spot is not None, "%s: section %d cannot be reached by the pointer anywhere" % (name, s["id"])):
            continue
        ab = ActionBuilder(d)
        ab.pointer_action.move_to_location(spot[0], spot[1])
        ab.perform()
        text = d.execute_script("return document.getElementById('info-body').textContent")
        want_type, want_len = TYPE_NAMES[s["type"]], length_text(s["length"])
        fails.check(want_type in text and want_len in text,
                    "%s: hovering section %d shows %r, not its type %s and length %s" % (name, s["id"], text, want_type, want_len))
        d.execute_script("kerfView.fit()")


def reachable_point(d, pts, i):
    """A point of section i's band the pointer can reach (not under a link or a mark)."""
    return d.execute_script("""
          const [pts, i] = arguments;
          for (const p of pts) {
            const q = kerfView.toScreen(p[0], p[1]), x = Math.round(q.x), y = Math.round(q.y);
            const e = document.elementFromPoint(x, y);
            if (e && e.getAttribute('data-kind') === 'section' && Number(e.getAttribute('data-index')) === i) return [x, y];
          }
          return null;""", pts, i)


def check_slider(d, traj, fails, name):
    duration = d.execute_script("return kerfView.duration")
    fails.check(abs(duration - traj[0][-1]) < 1e-3, "%s: slider ends at %.3f s, trajectory at %.3f s" % (name, duration, traj[0][-1]))
    worst = 0.0
    for k in range(SLIDER_TIMES):
        want_t = duration * (k + 0.37) / SLIDER_TIMES  # off the row grid on purpose
        # Through the slider itself, as a person drags it.
        t = d.execute_script("""
          const s = document.getElementById('slider');
          s.value = String(arguments[0]);
          s.dispatchEvent(new Event('input', {bubbles: true}));
          return kerfView.time();""", want_t)
        m = re.match(r"translate\(([-0-9.e]+) ([-0-9.e]+)\)", d.find_element("id", "blade").get_attribute("transform"))
        bx, by = float(m.group(1)), -float(m.group(2))
        ex, ey = position_at(traj, t)
        err = math.hypot(bx - ex, by - ey)
        worst = max(worst, err)
        fails.check(err <= BLADE_TOLERANCE_MM,
                    "%s: at t %.3f s the blade is drawn at (%.3f, %.3f), the trajectory is at (%.3f, %.3f): %.3f mm" %
                    (name, t, bx, by, ex, ey, err))
    # A dwell before reversing shows as it happens: in the readout and as a ring at the blade.
    dwell = longest_dwell(traj)
    if dwell and dwell[1] - dwell[0] >= MIN_DWELL_S:
        state = d.execute_script("""kerfView.setTime(arguments[0]);
          return [document.getElementById('readout').textContent, getComputedStyle(document.querySelector('#blade .stop-ring')).display]""",
                                 (dwell[0] + dwell[1]) / 2)
        fails.check("dwell before reversing" in state[0] and state[1] != "none",
                    "%s: in the dwell at %.2f-%.2f s the page shows %r, ring %s" % (name, dwell[0], dwell[1], state[0], state[1]))
    # The keyboard steps it too.
    from selenium.webdriver.common.keys import Keys
    before = d.execute_script("return kerfView.time()")
    d.find_element("tag name", "body").send_keys(Keys.ARROW_LEFT)
    after = d.execute_script("return kerfView.time()")
    fails.check(after < before or before == 0, "%s: the left arrow did not step the slider back (%.3f -> %.3f)" % (name, before, after))
    d.execute_script("kerfView.setTime(kerfView.duration)")
    return worst


def sample_section_colours(d, plan, indices, colours):
    """For each section, (points showing its colour, points sampled) in a screenshot."""
    loops = plan["geometry"]["loops"]
    probes, owners = [], []
    fr = [(k + 0.5) / COLOUR_SAMPLES for k in range(COLOUR_SAMPLES)]
    for i in indices:
        s = plan["sections"][i]
        pts = loop_points_at(loops[s["loop"]], s["s0"], s["s1"], s["length"], fr)
        scr = d.execute_script("return arguments[0].map(p => { const q = kerfView.toScreen(p[0], p[1]); return [q.x, q.y]; })", pts)
        on_screen = sum(math.dist(scr[k], scr[k + 1]) for k in range(len(scr) - 1)) if len(scr) > 1 else 0
        if on_screen < MIN_SECTION_PX:
            continue
        for q in scr:
            if 0 <= q[0] < WINDOW[0] and 0 <= q[1] < WINDOW[1]:
                probes.append(q)
                owners.append(i)
    rgb = screen_pixels(d, d.get_screenshot_as_base64(), probes) if probes else []
    counts = {}
    for i, c in zip(owners, rgb or []):
        want = colours[plan["sections"][i]["type"]]
        hit, n = counts.get(i, (0, 0))
        counts[i] = (hit + all(abs(a - b) <= COLOUR_TOLERANCE for a, b in zip(c, want)), n + 1)
    return counts


def check_colours(d, plan, colours, fails, name):
    """Every section big enough to see shows its colour along its stretch: at the fitted zoom,
    or, where marks at their fixed pixel size cover it there, once the side list has zoomed to it."""
    d.execute_script("kerfView.fit(); kerfView.setTime(kerfView.duration)")
    counts = sample_section_colours(d, plan, range(len(plan["sections"])), colours)
    for i, (hit, n) in sorted(counts.items()):
        if hit >= COLOUR_QUORUM * n:
            continue
        d.execute_script("document.querySelector('#list-sections li[data-index=\"' + arguments[0] + '\"]').click()", i)
        hit, n = sample_section_colours(d, plan, [i], colours).get(i, (hit, n))
        s = plan["sections"][i]
        fails.check(hit >= COLOUR_QUORUM * n, "%s: section %d (%s) shows its colour %s at %d of %d points, zoomed to it" %
                    (name, s["id"], s["type"], colours[s["type"]], hit, n))
        d.execute_script("kerfView.fit()")
    return len(counts)


def view_box(d):
    return d.execute_script("""
      const b = document.getElementById('map').viewBox.baseVal, w = document.getElementById('map').clientWidth;
      const bar = document.getElementById('scalebar-bar').getBoundingClientRect().width;
      const label = document.getElementById('scalebar-label').textContent;
      return {x: b.x, y: b.y, w: b.width, h: b.height, px: w, bar: bar, label: label};""")


def check_scale_bar(v, fails, name, when):
    m = re.match(r"([0-9.e+-]+) (mm|m)$", v["label"])
    if not fails.check(m is not None, "%s: scale bar label %r" % (name, v["label"])):
        return
    mm = float(m.group(1)) * (1000 if m.group(2) == "m" else 1)
    true_px = mm * v["px"] / v["w"]
    fails.check(abs(v["bar"] - true_px) <= 1.0, "%s: %s the %s scale bar is %.1f px long, %s is %.1f px on the map" %
                (name, when, v["label"], v["bar"], v["label"], true_px))


def check_controls(d, plan, fails, name):
    """Pan and zoom with the wheel, a drag and a pinch; the scale bar; f, space, zoom to selection."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions import interaction
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
    from selenium.webdriver.common.keys import Keys
    body = d.find_element("tag name", "body")
    d.execute_script("kerfView.fit()")
    fit = view_box(d)
    check_scale_bar(fit, fails, name, "fitted,")
    rect = d.execute_script("const r = document.getElementById('map').getBoundingClientRect(); return [r.left, r.top, r.width, r.height]")
    cx, cy = int(rect[0] + rect[2] / 2), int(rect[1] + rect[3] / 2)
    ActionChains(d).scroll_from_origin(ScrollOrigin.from_viewport(cx, cy), 0, -WHEEL_DELTA).perform()
    wheel = view_box(d)
    fails.check(abs(wheel["w"] / fit["w"] - math.exp(-WHEEL_DELTA * 0.0015)) < 0.02,
                "%s: the wheel zoomed by %.3f" % (name, fit["w"] / wheel["w"]))
    check_scale_bar(wheel, fails, name, "after the wheel,")
    ab = ActionBuilder(d)
    ab.pointer_action.move_to_location(cx, cy).pointer_down()
    for step in range(1, 5):
        ab.pointer_action.move_to_location(cx + 30 * step, cy + 15 * step)
    ab.pointer_action.pointer_up()
    ab.perform()
    drag = view_box(d)
    fails.check(abs((wheel["x"] - drag["x"]) - 120 * wheel["w"] / wheel["px"]) < 0.02 * wheel["w"],
                "%s: a 120 px drag moved the view by %.2f mm, not %.2f" % (name, wheel["x"] - drag["x"], 120 * wheel["w"] / wheel["px"]))
    ab = ActionBuilder(d)
    fingers = [ab.add_pointer_input(interaction.POINTER_TOUCH, "finger%d" % k) for k in (1, 2)]
    for k, f in enumerate(fingers):
        side = -1 if k == 0 else 1
        f.create_pointer_move(x=cx + side * 40, y=cy)
        f.create_pointer_down(button=0)
        for step in range(1, 5):
            f.create_pointer_move(duration=20, x=cx + side * (40 + 10 * step), y=cy)
        f.create_pointer_up(button=0)
    ab.perform()
    pinch = view_box(d)
    fails.check(abs(drag["w"] / pinch["w"] - 2.0) < 0.1, "%s: spreading two fingers from 80 to 160 px zoomed by %.3f" %
                (name, drag["w"] / pinch["w"]))
    check_scale_bar(pinch, fails, name, "after a pinch,")
    body.send_keys("f")
    again = view_box(d)
    fails.check(abs(again["w"] - fit["w"]) < 1e-6 * fit["w"] and abs(again["x"] - fit["x"]) < 1e-6 * fit["w"],
                "%s: f did not fit the drawing again" % name)
    smallest = min(range(len(plan["sections"])), key=lambda i: plan["sections"][i]["length"])
    d.execute_script("document.querySelector('#list-sections li[data-index=\"' + arguments[0] + '\"]').click(); kerfView.fit()", smallest)
    d.find_element("id", "zoom-sel").click()
    fails.check(view_box(d)["w"] < fit["w"], "%s: zoom to selection did not zoom in" % name)
    # Space plays and pauses; zoomed in on a selection the page must still animate.
    d.execute_script("kerfView.setTime(0)")
    body.send_keys(Keys.SPACE)
    time.sleep(PLAY_WAIT_S)
    body.send_keys(Keys.SPACE)
    played = d.execute_script("return kerfView.time()")
    time.sleep(PLAY_WAIT_S / 2)
    fails.check(played > 0 and d.execute_script("return kerfView.time()") == played,
                "%s: space did not play and pause (t %.3f s)" % (name, played))
    d.execute_script("kerfView.fit(); kerfView.setTime(kerfView.duration)")


# ---------- making the pages ----------

def plan_samples(kerf, samples_dir, out, fails):
    """Plans every sample into out/ (a second file with the same stem, e.g. cardioid.dxf
    beside cardioid.svg, into out/2/); returns the (folder, stem) of each page."""
    inputs = sorted(f for f in os.listdir(samples_dir) if f.endswith(SAMPLE_EXTS))
    groups = {}  # (folder, extra args) -> files
    seen = set()
    for f in inputs:
        stem = os.path.splitext(f)[0]
        folder = out if stem not in seen else os.path.join(out, "2")
        seen.add(stem)
        groups.setdefault((folder, tuple(SAMPLE_ARGS.get(f, ()))), []).append(f)
    pages = []
    for (folder, extra), files in sorted(groups.items()):
        r = subprocess.run([kerf, "plan", "-q", "-j", "2", "--formats", "traj,json,html", "-o", folder, *extra] +
                           [os.path.join(samples_dir, f) for f in files], capture_output=True, text=True)
        fails.check(r.returncode in (0, 3), "kerf plan %s: status %d: %s" % (" ".join(files), r.returncode, r.stderr[-400:]))
        for f in files:
            stem = os.path.splitext(f)[0]
            fails.check(os.path.exists(os.path.join(folder, stem + ".html")), "kerf plan wrote no %s.html for %s" % (stem, f))
            pages.append((folder, stem, f))
    return pages


def write_run_log(traj_path, log_path):
    """A small kerf-run log: the plan's own rows with a known sideways offset on a stretch."""
    t, x, y, _ = read_trajectory(traj_path)
    with open(log_path, "w") as f:
        f.write("# kerf-run-log 1\n# program test sha256 0\n")
        f.write("t,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status,progress,section,kind\n")
        step = max(1, len(t) // 400)
        for i in range(0, len(t), step):
            off = 2.0 if len(t) // 3 < i < len(t) // 2 else 0.0
            f.write("%.3f,%.3f,%.3f,0,%.3f,%.3f,0,0,0,0,0,%.3f,1.0,ok,%.3f,0,O\n" % (1.1 * t[i], x[i], y[i], x[i], y[i] + off, off, t[i]))


def check_page(d, out, stem, colours, fails, expect_run=False, label=None):
    html = os.path.join(out, stem + ".html")
    name = label or stem
    plan = json.load(open(os.path.join(out, stem.replace(".view", "") + ".plan.json")))
    traj = read_trajectory(os.path.join(out, stem.replace(".view", "") + ".traj.csv"))
    t0 = time.time()
    if not fails.check(open_page(d, html), "%s: the page never became ready" % name):
        check_console(d, fails, name)
        return
    load = time.time() - t0
    check_console(d, fails, name)
    check_elements(d, plan, fails, name)
    check_hover(d, plan, fails, name)
    worst = check_slider(d, traj, fails, name)
    if expect_run:
        segs = d.execute_script("return document.querySelectorAll('#map .runseg').length")
        worst_items = d.execute_script("return document.querySelectorAll('#worst li').length")
        fails.check(segs > 1 and worst_items >= 1, "%s: the run overlay has %d segments, %d worst spots" % (name, segs, worst_items))
        d.find_element("id", "show-run").click()  # the run hides the bands it follows
    n = check_colours(d, plan, colours, fails, name)
    check_console(d, fails, name)
    print("  %-22s %6.2f s load, %7d bytes, %d sections (%d colour-checked), %d links, blade error <= %.3f mm" %
          (name, load, os.path.getsize(html), len(plan["sections"]), n, len(plan["links"]), worst), flush=True)


def bench(d, kerf, samples_dir, out, page=None):
    """The issue's size and load-time figures for a 10^5-row trajectory (not a pass/fail test):
    cardioid.svg planned at --dt 0.0035 s, or a page given (e.g. the one kerf_bench writes)."""
    if page:
        html, r = page, subprocess.CompletedProcess([], 0)
        summary = json.loads(re.search(r'id="kerf-data">(.*?)</script>', open(html).read(), re.S).group(1))["summary"]
        rows = summary["rows"]
    else:
        r = subprocess.run([kerf, "plan", "-q", "--dt", "0.0035", "--formats", "traj,json,html", "-o", out,
                            os.path.join(samples_dir, "cardioid.svg")], capture_output=True, text=True)
        html = os.path.join(out, "cardioid.html")
        rows = sum(1 for line in open(os.path.join(out, "cardioid.traj.csv")) if line[0].isdigit())
    t0 = time.time()
    ready = open_page(d, html)
    wall = time.time() - t0
    ready_ms = d.execute_script("return kerfView.readyMs")
    # Interactive: a hover and a slider move answered, timed in the page.
    react_ms = d.execute_script("""
      const t0 = performance.now();
      kerfView.setTime(kerfView.duration / 2);
      document.querySelector('#map .section').dispatchEvent(new MouseEvent('mouseover', {bubbles: true}));
      return performance.now() - t0;""")
    shown = json.loads(re.search(r'id="kerf-data">(.*?)</script>', open(html).read(), re.S).group(1))["summary"]["rows_shown"]
    print("bench: %d trajectory rows (%d drawn), page %.2f MB, interactive %.0f ms after navigation start "
          "(%.2f s wall for get()), a slider move and a hover answered in %.1f ms (plan status %d)" %
          (rows, shown, os.path.getsize(html) / 1e6, ready_ms, wall, react_ms, r.returncode))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--kerf", required=True)
    ap.add_argument("--source", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    ap.add_argument("--samples")
    ap.add_argument("--keep", help="write the pages here and keep them")
    ap.add_argument("--screenshot", nargs=2, metavar=("OUT_PNG", "SAMPLE"))
    ap.add_argument("--bench", action="store_true")
    ap.add_argument("--page", help="with --bench: time this page instead of planning one")
    a = ap.parse_args()
    samples = a.samples or os.path.join(a.source, "samples")
    found, why = find_browser()
    if not found:
        print("browser_test: skipped: " + why)
        return SKIP
    out = a.keep or tempfile.mkdtemp(prefix="kerf-view-test-")
    os.makedirs(out, exist_ok=True)
    d = start_browser(*found)
    try:
        if a.bench:
            for _ in range(BENCH_LOADS):
                bench(d, a.kerf, samples, out, a.page)
            return 0
        if a.screenshot:
            return screenshot(d, a, out)
        fails = Failures()
        colours = palette_colours(a.source)
        pages = plan_samples(a.kerf, samples, out, fails)
        print("browser_test: %d sample pages in %s" % (len(pages), out), flush=True)
        for folder, stem, f in pages:
            if os.path.exists(os.path.join(folder, stem + ".html")):
                check_page(d, folder, stem, colours, fails, label=f)
        # `kerf view` itself, with a run overlaid.
        write_run_log(os.path.join(out, "cardioid.traj.csv"), os.path.join(out, "run.log.csv"))
        v = subprocess.run([a.kerf, "view", os.path.join(out, "cardioid.plan.json"), "--run", os.path.join(out, "run.log.csv"),
                            "-o", os.path.join(out, "cardioid.view.html")], capture_output=True, text=True)
        if fails.check(v.returncode == 0, "kerf view --run failed: " + v.stderr):
            check_page(d, out, "cardioid.view", colours, fails, expect_run=True)
            check_controls(d, json.load(open(os.path.join(out, "cardioid.plan.json"))), fails, "cardioid.view")
        check_without_trajectory(d, a.kerf, samples, os.path.join(out, "notraj"), fails)
        check_real_run(d, a.kerf, out, colours, fails)
        print("browser_test: %s" % ("PASS" if not fails.items else "%d FAILURES" % len(fails.items)))
        return 0 if not fails.items else 1
    finally:
        d.quit()
        if not a.keep:
            shutil.rmtree(out, ignore_errors=True)


def read_log(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return rows


def pose_at_progress(rows, t):
    """A kerf-run log's pose at plan time t: interpolated by `progress` between the rows either side."""
    p = [float(q["progress"]) for q in rows]
    i = max(0, bisect.bisect_right(p, t) - 1)
    j = min(i + 1, len(rows) - 1)
    u = min(1.0, (t - p[i]) / (p[j] - p[i])) if p[j] > p[i] and t > p[i] else 0.0
    x0, y0, x1, y1 = (float(rows[k][c]) for k, c in ((i, "x"), (i, "y"), (j, "x"), (j, "y")))
    return x0 + u * (x1 - x0), y0 + u * (y1 - y0)


def marker_at(d, element_id):
    m = re.match(r"translate\(([-0-9.e]+) ([-0-9.e]+)\)", d.find_element("id", element_id).get_attribute("transform"))
    return float(m.group(1)), -float(m.group(2))


def check_real_run(d, kerf, out, colours, fails):
    """A real run: kerf-run --sim drives kerf-sim through disc.obj's plan; both logs overlaid."""
    run_exe = os.path.join(os.path.dirname(kerf), "kerf-run")
    if not (os.path.exists(run_exe) and os.path.exists(os.path.join(os.path.dirname(kerf), "kerf-sim"))):
        print("  (no kerf-run and kerf-sim beside kerf: the real run is not checked)")
        return
    log = os.path.join(out, "disc.log.csv")
    r = subprocess.run([run_exe, os.path.join(out, "disc.traj.csv"), "--log", log, "--sim", "--time-scale", str(RUN_TIME_SCALE)],
                       capture_output=True, text=True, timeout=120)
    truth = os.path.join(out, "disc.truth.csv")
    # A run that stopped early (status 1) still leaves its log, and the viewer must show it.
    if not fails.check(r.returncode in (0, 1) and os.path.exists(log) and len(read_log(log)) >= 2,
                       "kerf-run --sim left no log: %s" % r.stderr[-400:]):
        return
    rows = read_log(log)
    print("  real run: %s" % (r.stderr.strip().splitlines() or ["?"])[-2 if r.returncode else -1][:150], flush=True)
    for which, path in (("run", log), ("truth", truth)):
        if not os.path.exists(path):
            print("  (kerf-run wrote no %s: not checked)" % path)
            continue
        page = os.path.join(out, "disc.%s.html" % which)
        v = subprocess.run([kerf, "view", os.path.join(out, "disc.plan.json"), "--run", path, "-o", page], capture_output=True, text=True)
        if not fails.check(v.returncode == 0, "kerf view --run %s: %s" % (path, v.stderr)):
            continue
        name = "disc.obj, %s log" % which
        fails.check(open_page(d, page), "%s: the page never became ready" % name)
        check_console(d, fails, name)
        duration = d.execute_script("return kerfView.duration")
        worst = 0.0
        for k in range(SLIDER_TIMES):
            t = d.execute_script("kerfView.setTime(arguments[0]); return kerfView.time()", duration * (k + 0.5) / SLIDER_TIMES)
            rx, ry = marker_at(d, "robot")
            if which == "run":  # the logged pose at plan time t, from every row of the log
                ex, ey = pose_at_progress(rows, t)
                err = math.hypot(rx - ex, ry - ey)
            else:  # on the logged path
                pts = [(float(q["x"]), float(q["y"])) for q in read_log(path)]
                err = min(math.hypot(rx - x, ry - y) for x, y in pts)
            worst = max(worst, err)
        fails.check(worst <= BLADE_TOLERANCE_MM, "%s: the robot is drawn %.3f mm from its logged pose" % (name, worst))
        fails.check(d.execute_script("return document.querySelectorAll('#worst li').length") >= 1, "%s: no worst spots" % name)
        print("  %-22s robot within %.3f mm of the log" % (name, worst), flush=True)


def check_without_trajectory(d, kerf, samples, out, fails):
    """A plan.json alone: the plan is drawn and explained, without the player."""
    r = subprocess.run([kerf, "plan", "-q", "--formats", "json", "-o", out, os.path.join(samples, "square_in_square.svg")],
                       capture_output=True, text=True)
    v = subprocess.run([kerf, "view", os.path.join(out, "square_in_square.plan.json")], capture_output=True, text=True)
    if not fails.check(r.returncode in (0, 3) and v.returncode == 0, "no-trajectory page: %s %s" % (r.stderr, v.stderr)):
        return
    name = "square_in_square (no trajectory)"
    fails.check(open_page(d, os.path.join(out, "square_in_square.html")), "%s: the page never became ready" % name)
    check_console(d, fails, name)
    plan = json.load(open(os.path.join(out, "square_in_square.plan.json")))
    check_elements(d, plan, fails, name)
    check_hover(d, plan, fails, name)
    fails.check(not d.find_element("id", "player").is_displayed(), "%s: the player is shown with nothing to play" % name)
    print("  %-22s checked" % name, flush=True)


def screenshot(d, a, out):
    """The docs' picture: a sample's page, mid-cut, with one section selected."""
    path, sample = a.screenshot
    r = subprocess.run([a.kerf, "plan", "-q", "--formats", "traj,json,html", "-o", out, sample], capture_output=True, text=True)
    stem = os.path.splitext(os.path.basename(sample))[0]
    open_page(d, os.path.join(out, stem + ".html"))
    d.execute_script("""
      kerfView.setTime(kerfView.duration * 0.62);
      const items = document.querySelectorAll('#list-unreach li');
      const e = items.length ? items[0] : document.querySelector('#list-sections li');
      e.click(); kerfView.fit();""")
    d.save_screenshot(path)
    print("browser_test: wrote %s (%s)" % (path, r.returncode))
    return 0


if __name__ == "__main__":
    sys.exit(main())
