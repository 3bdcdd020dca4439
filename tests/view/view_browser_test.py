#!/usr/bin/env python3
"""helmsman_view in a real browser (headless chromium driven by selenium).

Starts a real-time run of the default scenario with tools/helmsman-run --view
--allow-control, opens the page and checks, every wait a condition with a
generous deadline (a loaded 2-core CI machine), never a fixed sleep:
  1. the page loads and draws every ship, with no console errors;
  2. the pause button stops the clock: the page reports paused and, while
     three more (paused) world states arrive, the tick does not advance;
  3. each ship is drawn where the log says it is: the page's drawn positions
     of the paused tick equal the logged WORLD_STATE of that tick;
  4. a click on a ship's drawn pixel selects it; "take manual control" and a
     course ordered in the page's helm reach sim_process: the log holds the
     page's CONTROL_HANDOVER and the simulator's "control: manual" event, and
     the ship's logged course turns to the ordered one, then 5 degrees to port
     after one press of the left arrow key; "hand back to autonomy" gives the
     simulator's "control: autonomous" event; another ship selected from the
     list gets a goal by a click on the chart (TASK_<ship> in the log);
  5. it saves a screenshot (--out-dir/screenshot.png);
  6. the log replayed by sim time (tools/helmsman-replay --view): the page
     follows it, its pause button stops the replay clock, and a seek to 5 s
     from the page draws every ship where the log has it at tick 50.
Exit code 0 when every check passed; the first failure is printed.
"""
import argparse
import csv
import glob
import math
import os
import struct
import subprocess
import sys
import time

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
except ImportError as e:  # pragma: no cover
    sys.exit(f"view_browser_test: python3-selenium is missing ({e}); run tools/bootstrap")

DEADLINE_S = 120.0  # per wait; a condition normally holds within a few seconds
ORDERED_COURSE_DEG = 180.0
SHIP = "bravo"  # autonomous, heading west in the middle of the chart at the start
KEY_COURSE_DEG = 175.0  # after one press of the left arrow key
GOAL_SHIP = "alpha"


class Failure(Exception):
    pass


def wait_for(what, condition, deadline_s=DEADLINE_S, poll_s=0.2):
    """Polls condition() until it returns a truthy value; raises Failure naming `what`."""
    end = time.monotonic() + deadline_s
    last_error = None
    while time.monotonic() < end:
        try:
            value = condition()
            if value:
                return value
        except Exception as e:  # the page may be between two updates
            last_error = e
        time.sleep(poll_s)
    raise Failure(f"timed out after {deadline_s:.0f} s waiting for {what}" + (f" (last error: {last_error})" if last_error else ""))


def course_deg(heading_rad):
    c = (90.0 - math.degrees(heading_rad)) % 360.0
    return c


def course_error_deg(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def read_lcm_log(path):
    """(channel, payload) of every event of an LCM log file."""
    out = []
    with open(path, "rb") as f:
        data = f.read()
    pos = 0
    while pos + 28 <= len(data):
        magic, _num, _ts, clen, dlen = struct.unpack(">IqqII", data[pos:pos + 28])
        if magic != 0xEDA1DA01:
            raise Failure(f"{path}: bad LCM event magic at byte {pos}")
        pos += 28
        if pos + clen + dlen > len(data):
            break  # truncated last event
        channel = data[pos:pos + clen].decode()
        out.append((channel, data[pos + clen:pos + clen + dlen]))
        pos += clen + dlen
    return out


def drawn_ships(driver):
    """The page's #drawn list, read in one script call (the page redraws it at 10 Hz)."""
    items = driver.execute_script(
        "return Array.from(document.querySelectorAll('#drawn li')).map((li) => Object.assign({}, li.dataset));")
    return {d["ship"]: {"ship": d["ship"], "tick": d["tick"], "x-m": d["xM"], "y-m": d["yM"],
                        "heading-rad": d["headingRad"], "control": d["control"], "px": d["px"], "py": d["py"]}
            for d in items}


def body(driver, key):
    return driver.find_element(By.TAG_NAME, "body").get_attribute("data-" + key)


def check_http(url):
    """Only the view's own files: a path out of the web folder is not found;
    the control socket only for the view's own page."""
    import urllib.error
    import urllib.request
    for path in ("../CMakeLists.txt", "%2e%2e/CMakeLists.txt", "..%2fview_state.cpp", "view_state.h", "/etc/passwd"):
        try:
            with urllib.request.urlopen(url + path, timeout=30) as r:
                raise Failure(f"GET /{path} served ({r.status}); only the web folder's files may be")
        except urllib.error.HTTPError as e:
            if e.code != 404:
                raise Failure(f"GET /{path}: status {e.code}, expected 404")
    with urllib.request.urlopen(url + "view.js", timeout=30) as r:
        if b"WebSocket" not in r.read():
            raise Failure("GET /view.js did not serve the page's script")
    # A page of another origin may not open the control socket.
    import http.client
    import urllib.parse
    where = urllib.parse.urlparse(url)
    conn = http.client.HTTPConnection(where.hostname, where.port, timeout=30)
    conn.request("GET", "/ws", headers={
        "Connection": "Upgrade", "Upgrade": "websocket", "Sec-WebSocket-Version": "13",
        "Sec-WebSocket-Key": "dGhlIHNhbXBsZSBub25jZQ==", "Origin": "http://elsewhere.example"})
    status = conn.getresponse().status
    conn.close()
    if status != 403:
        raise Failure(f"WebSocket upgrade from another origin: status {status}, expected 403")


def severe_console_entries(driver):
    return [e for e in driver.get_log("browser") if e.get("level") == "SEVERE"]


def open_browser(a, url):
    """Headless chromium as CI runs it: as root (no sandbox), without a GPU."""
    opts = webdriver.ChromeOptions()
    opts.binary_location = a.chromium
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1500,950", "--hide-scrollbars"):
        opts.add_argument(arg)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(a.chromedriver), options=opts)
    driver.set_page_load_timeout(DEADLINE_S)
    driver.get(url)
    return driver


def wait_paused_clock(driver):
    """Clicks pause; returns the tick once the page shows paused and three more
    (paused) world states came without the tick moving."""
    driver.find_element(By.ID, "btn-pause").click()
    wait_for("the page to show the clock paused", lambda: body(driver, "paused") == "true")
    paused_tick = int(body(driver, "tick"))
    received = int(body(driver, "world-states"))
    wait_for("three more world states while paused", lambda: int(body(driver, "world-states")) >= received + 3)
    if int(body(driver, "tick")) != paused_tick:
        raise Failure(f"the tick advanced while paused: {paused_tick} -> {body(driver, 'tick')}")
    return paused_tick, int(body(driver, "world-states")) - received


def check_drawn_against_log(drawn, rows, tick, dt_s=0.1):
    """Every drawn ship within 0.01 m of the logged state of `tick`; returns the logged rows."""
    at_tick = {r["ship"]: r for r in rows if round(float(r["t_s"]) / dt_s) == tick}
    for name, d in drawn.items():
        if int(d["tick"]) != tick:
            raise Failure(f"{name} drawn at tick {d['tick']}, expected {tick}")
        r = at_tick.get(name)
        if r is None:
            raise Failure(f"the log has no state of {name} at tick {tick}")
        err = math.hypot(float(r["x_m"]) - float(d["x-m"]), float(r["y_m"]) - float(d["y-m"]))
        if err > 0.01:
            raise Failure(f"{name} drawn at ({d['x-m']}, {d['y-m']}), logged at ({r['x_m']}, {r['y_m']}) at tick {tick}")
    return at_tick


def check_replay(a, log, rows):
    """6. the log replayed by sim time, paused and seeked from the page."""
    rep_out_path = os.path.join(a.out_dir, "helmsman-replay.out")
    rep_out = open(rep_out_path, "w")
    rep = subprocess.Popen([os.path.join(a.source_dir, "tools", "helmsman-replay"), log, "--speed", "1", "--view",
                            "--view-port", "0", "--build-dir", a.build_dir],
                           stdout=rep_out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, start_new_session=True)
    driver = None
    try:
        def url():
            if rep.poll() is not None:
                raise Failure(f"helmsman-replay exited with {rep.returncode} before the view started")
            for line in open(rep_out_path):
                if line.startswith("view: "):
                    return line.split()[1]
            return None
        driver = open_browser(a, wait_for("the replay's view URL", url))
        wait_for("the page to see a replay with five ships",
                 lambda: body(driver, "replay") == "true" and len(drawn_ships(driver)) == 5)
        first = int(body(driver, "tick"))
        wait_for("the replay to advance", lambda: int(body(driver, "tick")) > first)
        paused_tick, _ = wait_paused_clock(driver)
        seek_s = driver.find_element(By.ID, "seek-s")
        seek_s.clear()
        seek_s.send_keys("5\t")
        driver.find_element(By.ID, "btn-seek").click()
        wait_for("the page to show tick 50 after the seek to 5 s",
                 lambda: int(body(driver, "tick")) == 50 and all(int(d["tick"]) == 50 for d in drawn_ships(driver).values()))
        check_drawn_against_log(drawn_ships(driver), rows, 50)
        severe = severe_console_entries(driver)
        if severe:
            raise Failure(f"console errors in the replay: {severe}")
        print(f"6. replay: advanced from tick {first}, paused at {paused_tick}, seeked to 5 s: "
              "all ships drawn where the log has them at tick 50")
    finally:
        if driver is not None:
            driver.quit()
        if rep.poll() is None:
            os.killpg(rep.pid, 15)  # the script's own group: replayer and view
        rep.wait(timeout=60)
        rep_out.close()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--chromedriver", default="/usr/bin/chromedriver")
    a = ap.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    runs_dir = os.path.join(a.out_dir, f"runs-{os.getpid()}")
    for exe in (a.chromium, a.chromedriver):
        if not os.access(exe, os.X_OK):
            raise Failure(f"{exe} is missing: tools/bootstrap installs chromium and chromium-driver")

    run_out = open(os.path.join(a.out_dir, "helmsman-run.out"), "w")
    run = subprocess.Popen(
        [os.path.join(a.source_dir, "tools", "helmsman-run"), "--build-dir", a.build_dir, "--runs-dir", runs_dir,
         "--realtime", "--duration-s", "900", "--view", "--view-port", "0", "--allow-control",
         os.path.join(a.source_dir, "scenarios", "default.yaml")],
        stdout=run_out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    driver = None
    run_dir = None
    try:
        def view_url():
            urls = glob.glob(os.path.join(runs_dir, "*", "view.url"))
            if run.poll() is not None:
                raise Failure(f"helmsman-run exited with {run.returncode} before the view started")
            return open(urls[0]).read().strip() if urls else None
        url = wait_for("helmsman_view's URL", view_url)
        run_dir = os.path.dirname(glob.glob(os.path.join(runs_dir, "*", "view.url"))[0])
        print(f"view at {url}, run {run_dir}")
        check_http(url)

        driver = open_browser(a, url)

        # 1. page loaded, every ship drawn
        wait_for("the WebSocket to open", lambda: body(driver, "ws") == "open")
        wait_for("five ships drawn at a tick > 0",
                 lambda: len(drawn_ships(driver)) == 5 and int(body(driver, "tick")) > 0)
        severe = severe_console_entries(driver)
        if severe:
            raise Failure(f"console errors after loading: {severe}")
        print("1. page loaded: 5 ships drawn, no console errors")

        # 2. pause stops the clock
        paused_tick, more = wait_paused_clock(driver)
        drawn = drawn_ships(driver)
        if any(int(d["tick"]) != paused_tick for d in drawn.values()):
            raise Failure(f"drawn ships of another tick than {paused_tick}: {drawn}")
        print(f"2. paused at tick {paused_tick}: still there after {more} more world states")

        # 4. click the ship on the chart, take it, order a course
        canvas = driver.find_element(By.ID, "chart")
        size = canvas.size
        target = drawn[SHIP]
        ActionChains(driver).move_to_element_with_offset(
            canvas, int(round(float(target["px"]) - size["width"] / 2)),
            int(round(float(target["py"]) - size["height"] / 2))).click().perform()
        wait_for(f"{SHIP} selected by the click", lambda: body(driver, "selected") == SHIP)
        driver.find_element(By.ID, "btn-take").click()
        wait_for("the take acknowledged", lambda: (body(driver, "last-ack") or "").startswith("ok: take " + SHIP))
        course_input = driver.find_element(By.ID, "course-deg")
        course_input.clear()
        course_input.send_keys(f"{ORDERED_COURSE_DEG:.0f}\t")
        driver.find_element(By.ID, "btn-order").click()
        wait_for("the course order acknowledged",
                 lambda: (body(driver, "last-ack") or "").startswith(f"ok: manual {SHIP} course {ORDERED_COURSE_DEG:.0f} deg"))
        driver.find_element(By.ID, "btn-resume").click()
        wait_for("the page to show the run running", lambda: body(driver, "paused") == "false")

        def turned():
            d = drawn_ships(driver).get(SHIP)
            return d and d["control"] == "manual" and course_error_deg(course_deg(float(d["heading-rad"])), ORDERED_COURSE_DEG) < 2.0
        wait_for(f"{SHIP} drawn in manual control on course {ORDERED_COURSE_DEG:.0f}", turned)
        print(f"4. {SHIP} selected by a click at its pixel, taken and steered to {ORDERED_COURSE_DEG:.0f} deg")

        # the arrow keys steer the taken ship: 5 degrees to port
        ActionChains(driver).send_keys(Keys.ARROW_LEFT).perform()
        wait_for("the key order acknowledged",
                 lambda: (body(driver, "last-ack") or "").startswith(f"ok: manual {SHIP} course {KEY_COURSE_DEG:.0f} deg"))

        def turned_by_key():
            d = drawn_ships(driver).get(SHIP)
            return d and course_error_deg(course_deg(float(d["heading-rad"])), KEY_COURSE_DEG) < 1.0
        wait_for(f"{SHIP} drawn on course {KEY_COURSE_DEG:.0f} after the key", turned_by_key)
        driver.save_screenshot(os.path.join(a.out_dir, "screenshot.png"))
        # hand it back to the autonomy
        driver.find_element(By.ID, "btn-auto").click()
        wait_for("the handover acknowledged",
                 lambda: (body(driver, "last-ack") or "").startswith(f"ok: handover {SHIP} to autonomous"))
        wait_for(f"{SHIP} drawn in autonomous control", lambda: drawn_ships(driver)[SHIP]["control"] == "autonomous")
        print(f"4. arrow key: {SHIP} on {KEY_COURSE_DEG:.0f} deg; handed back to autonomous control")
        # select another ship from the list and give it a goal by a click on the chart
        driver.find_element(By.CSS_SELECTOR, f"#ship-list tr[data-ship='{GOAL_SHIP}']").click()
        wait_for(f"{GOAL_SHIP} selected from the list", lambda: body(driver, "selected") == GOAL_SHIP)
        driver.find_element(By.ID, "btn-goal").click()
        ActionChains(driver).move_to_element_with_offset(canvas, 0, 0).click().perform()
        wait_for("the goal acknowledged", lambda: (body(driver, "last-ack") or "").startswith(f"ok: goal {GOAL_SHIP} ("))
        print(f"4. {GOAL_SHIP} selected from the list, goal set by a click: {body(driver, 'last-ack')}")
        severe = severe_console_entries(driver)
        if severe:
            raise Failure(f"console errors: {severe}")
        print("5. screenshot saved; still no console errors")
    finally:
        if driver is not None:
            driver.quit()
        if run_dir is not None:
            subprocess.run([os.path.join(a.build_dir, "bin", "helmsman_ctl"), "--run", run_dir, "stop"], check=False)
        try:
            run.wait(timeout=DEADLINE_S)
        except subprocess.TimeoutExpired:
            run.terminate()
            run.wait(timeout=30)
        run_out.close()

    # 3. and 4. against the log
    log = os.path.join(run_dir, "run.lcmlog")
    events = read_lcm_log(log)
    handovers = [p for c, p in events if c == "CONTROL_HANDOVER" and SHIP.encode() in p]
    if len(handovers) < 4:
        raise Failure(f"the log has {len(handovers)} CONTROL_HANDOVER messages for {SHIP}, expected the take, "
                      "the order, the key and the hand-back")
    if not any(c == "EVENTS" and SHIP.encode() in p and b"control: manual" in p for c, p in events):
        raise Failure(f"the log has no 'control: manual' event of sim_process for {SHIP}")
    csv_path = os.path.join(a.out_dir, "trajectories.csv")
    subprocess.run([os.path.join(a.build_dir, "bin", "helmsman_export_csv"), log, "-o", csv_path], check=True)
    rows = list(csv.DictReader(open(csv_path)))
    at_tick = check_drawn_against_log(drawn, rows, paused_tick)
    print(f"3. all {len(drawn)} ships drawn where the log has them at tick {paused_tick} (within 0.01 m)")
    ship_rows = [r for r in rows if r["ship"] == SHIP]
    courses = [course_deg(float(r["heading_rad"])) for r in ship_rows]
    c_paused = course_deg(float(at_tick[SHIP]["heading_rad"]))
    reached = [i for i, c in enumerate(courses) if course_error_deg(c, ORDERED_COURSE_DEG) < 0.5]
    by_key = [i for i, c in enumerate(courses) if course_error_deg(c, KEY_COURSE_DEG) < 0.5]
    if course_error_deg(c_paused, ORDERED_COURSE_DEG) < 20.0 or not reached or not by_key or by_key[0] < reached[0]:
        raise Failure(f"{SHIP}'s logged course: {c_paused:.1f} deg at the pause, never {ORDERED_COURSE_DEG:.0f} "
                      f"then {KEY_COURSE_DEG:.0f} deg")
    if not any(c == "EVENTS" and SHIP.encode() in p and b"control: autonomous" in p for c, p in events):
        raise Failure(f"the log has no 'control: autonomous' event for {SHIP} after the hand-back")
    if not any(c == "TASK_" + GOAL_SHIP for c, _ in events):
        raise Failure(f"the log has no TASK_{GOAL_SHIP} from the goal click")
    print(f"4. log: {len(handovers)} handovers of {SHIP} with 'control: manual' and 'control: autonomous' events; "
          f"course {c_paused:.1f} deg at the pause, {ORDERED_COURSE_DEG:.0f} at t = {float(ship_rows[reached[0]]['t_s']):.1f} s, "
          f"{KEY_COURSE_DEG:.0f} at t = {float(ship_rows[by_key[0]]['t_s']):.1f} s; TASK_{GOAL_SHIP} sent")
    check_replay(a, log, rows)
    print("view_browser_test: all checks passed")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Failure as e:
        print(f"view_browser_test: FAILED: {e}", file=sys.stderr)
        sys.exit(1)
