"""What the web tests share: klopfdog-web started on a free port with its own output folder
and multicast port (stopped at the end however the test ends), the experimenter's API, a
raw WebSocket client written on the socket module (the handshake by hand), headless
Chromium through selenium, and checks of screenshots.

A test that cannot run fails and says why: nothing here skips."""

import argparse
import base64
import hashlib
import io
import json
import os
import queue
import re
import shutil
import socket
import struct
import subprocess
import sys
import threading
import time
import traceback
import urllib.error
import urllib.parse
import urllib.request

WAIT_S = 30.0  # how long a test waits for something it expects, before failing


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def wait_for(what, probe, timeout=WAIT_S, every=0.05):
    """Calls probe until it returns something true; fails naming what it waited for."""
    deadline = time.monotonic() + timeout
    while True:
        value = probe()
        if value:
            return value
        if time.monotonic() > deadline:
            raise Failure("waited %.0f s for %s" % (timeout, what))
        time.sleep(every)


def arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", required=True, help="the test's output folder (emptied first)")
    parser.add_argument("--lcm-port", type=int, required=True, help="this test's own multicast port")
    args = parser.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    return args


def binary(name):
    folder = os.environ.get("KLOPFDOG_BIN_DIR", "")
    path = os.path.join(folder, name)
    check(folder and os.access(path, os.X_OK), "no %s in KLOPFDOG_BIN_DIR=%r: build it first" % (name, folder))
    return path


class Server:
    """klopfdog-web on port 0; its two start lines give the base URL and the experimenter's link."""

    def __init__(self, out, lcm_port, extra=(), log_name="server.log"):
        self.out = os.path.join(out, "server")
        os.makedirs(self.out, exist_ok=True)
        self.log_path = os.path.join(out, log_name)
        command = [binary("klopfdog-web"), "--port", "0", "--out", self.out,
                   "--lcm-url", "udpm://239.255.76.67:%d?ttl=0" % lcm_port] + list(extra)
        print("starting:", " ".join(command), flush=True)
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=self.log, text=True, bufsize=1)
        self.lines = queue.Queue()
        threading.Thread(target=self._drain, daemon=True).start()
        self.base, self.experimenter = self._read_urls()
        self.exp_token = urllib.parse.parse_qs(urllib.parse.urlparse(self.experimenter).query)["k"][0]
        print("server at", self.base, "experimenter", self.experimenter, flush=True)

    def _drain(self):
        for line in self.process.stdout:
            self.log.write("stdout: " + line)
            self.log.flush()
            self.lines.put(line)
        self.lines.put(None)

    def _read_urls(self):
        base = experimenter = None
        deadline = time.monotonic() + WAIT_S
        while not (base and experimenter):
            try:
                line = self.lines.get(timeout=max(deadline - time.monotonic(), 0.01))
            except queue.Empty:
                raise Failure("klopfdog-web printed no URLs in %.0f s (log: %s)" % (WAIT_S, self.log_path))
            if line is None:
                raise Failure("klopfdog-web ended before printing its URLs, exit %s: %s"
                              % (self.process.wait(), tail(self.log_path)))
            found = re.search(r"listening on (http://\S+)", line)
            if found:
                base = found.group(1).rstrip("/")
            found = re.search(r"experimenter: (http://\S+)", line)
            if found:
                experimenter = found.group(1)
        return base, experimenter

    def stop(self):
        """SIGTERM (every trial ended, every log closed), then SIGKILL if it hangs."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
                raise Failure("klopfdog-web did not end within 15 s of SIGTERM")
        self.log.flush()
        return self.process.returncode

    # The experimenter's API.
    def url(self, path, **query):
        return self.base + path + "?" + urllib.parse.urlencode(query)

    def api(self, method, path, **query):
        query.setdefault("k", self.exp_token)
        status, headers, body = request(method, self.url(path, **query))
        check(status == 200, "%s %s answered %d: %r" % (method, path, status, body[:300]))
        return headers, body

    def api_json(self, method, path, **query):
        return json.loads(self.api(method, path, **query)[1])

    def invite(self, label):
        answer = self.api_json("POST", "/api/invite", label=label)
        check(re.fullmatch(r"[0-9a-f]{32}", answer.get("invite", "")), "not an invite token: %r" % answer)
        check(answer.get("link", "").endswith("/participant?k=" + answer["invite"]), "odd link: %r" % answer)
        return answer["invite"], answer["link"]

    def session(self, invite):
        for row in self.api_json("GET", "/api/sessions")["sessions"]:
            if row["invite"] == invite:
                return row
        return None

    def end(self, invite):
        check(self.api_json("POST", "/api/end", invite=invite).get("ok") is True, "/api/end did not say ok")

    def log_of(self, invite):
        return os.path.join(self.out, "sessions", invite + ".lcmlog")


def tail(path, lines=15):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return "(no log)"


def request(method, url, headers=None):
    """(status, headers, body) of a plain HTTP request; an HTTP error is an answer too."""
    req = urllib.request.Request(url, method=method, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=WAIT_S) as answer:
            return answer.status, dict(answer.headers), answer.read()
    except urllib.error.HTTPError as error:
        return error.code, dict(error.headers), error.read()


class RawSocket:
    """A WebSocket client on the bare socket module: the handshake written out, frames masked
    as a client must, a reader thread that keeps every state message and counts frames."""

    GUID = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"

    def __init__(self, base, path, origin=None):
        host, port = urllib.parse.urlparse(base).netloc.split(":")
        self.sock = socket.create_connection((host, int(port)), timeout=WAIT_S)
        key = base64.b64encode(os.urandom(16)).decode()
        lines = ["GET %s HTTP/1.1" % path, "Host: %s:%s" % (host, port), "Upgrade: websocket",
                 "Connection: Upgrade", "Sec-WebSocket-Key: " + key, "Sec-WebSocket-Version: 13"]
        lines.append("Origin: " + (origin if origin is not None else base))
        self.sock.sendall(("\r\n".join(lines) + "\r\n\r\n").encode())
        self.buffer = b""
        head = self._read_until(b"\r\n\r\n").decode("latin-1")
        self.status = int(head.split(" ", 2)[1])
        self.states, self.frames, self.errors = [], {1: 0, 2: 0}, []
        self.last_frame = b""
        self.received = 0
        self.closed = False
        self.lock = threading.Condition()
        if self.status != 101:
            self.closed = True
            self.sock.close()
            return
        want = base64.b64encode(hashlib.sha1((key + self.GUID).encode()).digest()).decode()
        check(("sec-websocket-accept: " + want.lower()) in head.lower(), "bad Sec-WebSocket-Accept: " + head)
        self.sock.settimeout(None)
        threading.Thread(target=self._read_loop, daemon=True).start()

    def _read_until(self, marker):
        while marker not in self.buffer:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise Failure("the server closed the connection during the handshake")
            self.buffer += chunk
        head, self.buffer = self.buffer.split(marker, 1)
        return head

    def _read_exactly(self, count):
        while len(self.buffer) < count:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise EOFError
            self.buffer += chunk
        data, self.buffer = self.buffer[:count], self.buffer[count:]
        return data

    def _read_frame(self):
        first, second = self._read_exactly(2)
        length = second & 0x7F
        if length == 126:
            length = struct.unpack(">H", self._read_exactly(2))[0]
        elif length == 127:
            length = struct.unpack(">Q", self._read_exactly(8))[0]
        mask = self._read_exactly(4) if second & 0x80 else None
        payload = self._read_exactly(length)
        if mask:
            payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        return bool(first & 0x80), first & 0x0F, payload

    def _read_message(self):
        fin, opcode, payload = self._read_frame()
        while not fin:
            fin, _, more = self._read_frame()
            payload += more
        return opcode, payload

    def _read_loop(self):
        try:
            while True:
                opcode, payload = self._read_message()
                if opcode == 8:
                    break
                if opcode == 9:
                    self.send_frame(10, payload)
                elif opcode == 1:
                    try:
                        self._text(json.loads(payload))
                    except ValueError:
                        self.errors.append("not JSON from the server: %r" % payload[:100])
                elif opcode == 2 and payload:
                    with self.lock:
                        self.frames[payload[0]] = self.frames.get(payload[0], 0) + 1
                        self.last_frame = payload
        except (EOFError, OSError):
            pass
        with self.lock:
            self.closed = True
            self.lock.notify_all()

    def _text(self, message):
        if not isinstance(message, dict):
            message = {"t": "error", "reason": "not a JSON object from the server: %r" % (message,)}
        with self.lock:
            if message.get("t") == "state":
                self.states.append(message)
                self.received += 1
                del self.states[:-500]
            elif message.get("t") == "error":
                self.errors.append(message.get("reason", ""))
            self.lock.notify_all()

    def send_frame(self, opcode, payload):
        mask = os.urandom(4)
        length = len(payload)
        if length < 126:
            head = struct.pack(">BB", 0x80 | opcode, 0x80 | length)
        elif length < 65536:
            head = struct.pack(">BBH", 0x80 | opcode, 0x80 | 126, length)
        else:
            head = struct.pack(">BBQ", 0x80 | opcode, 0x80 | 127, length)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(head + mask + masked)

    def send_text(self, text):
        self.send_frame(1, text.encode() if isinstance(text, str) else text)

    def send(self, message):
        self.send_text(json.dumps(message))

    def state(self):
        with self.lock:
            return self.states[-1] if self.states else None

    def state_count(self):
        with self.lock:
            return self.received

    def since(self, count):
        """The states received after the first `count` (at most the last 500)."""
        with self.lock:
            return self.states[len(self.states) - min(self.received - count, len(self.states)):]

    def wait_state(self, what, predicate, timeout=WAIT_S):
        """The first state from now on (the latest one included) for which predicate holds."""
        def probe():
            state = self.state()
            if self.closed and not (state and predicate(state)):
                raise Failure("the socket closed while waiting for %s (errors: %s)" % (what, self.errors))
            return state if state and predicate(state) else None
        return wait_for(what, probe, timeout)

    def wait_more_states(self, count, what):
        start = self.state_count()

        def probe():
            if self.closed:
                raise Failure("the socket closed %s (errors: %s)" % (what, self.errors))
            return self.state_count() >= start + count
        wait_for("%d more state messages %s" % (count, what), probe)

    def close(self):
        try:
            self.send_frame(8, struct.pack(">H", 1000))
        except OSError:
            pass
        self.sock.close()


def watch(server, invite):
    """The experimenter's read-only socket on one session: the state its participant gets. The
    session starts with its participant's first socket, so until then this one is refused."""
    path = "/ws/watch?" + urllib.parse.urlencode({"k": server.exp_token, "session": invite})

    def attempt():
        raw = RawSocket(server.base, path)
        return raw if raw.status == 101 else None
    raw = wait_for("the watch socket of session %s" % invite, attempt, every=0.2)
    raw.wait_state("a first state on the watch socket", lambda s: True)
    return raw


def browser():
    """Debian's headless Chromium with its chromedriver (as root it needs --no-sandbox)."""
    for path in ("/usr/bin/chromium", "/usr/bin/chromedriver"):
        check(os.access(path, os.X_OK), "%s is missing: apt-get install chromium chromium-driver" % path)
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError as error:
        raise Failure("no selenium for %s (%s): apt-get install python3-selenium" % (sys.executable, error))
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,900",
                     "--disable-dev-shm-usage", "--disable-background-timer-throttling",
                     "--disable-renderer-backgrounding", "--disable-backgrounding-occluded-windows"):
        options.add_argument(argument)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


def element(driver, element_id, timeout=WAIT_S):
    from selenium.webdriver.common.by import By
    return wait_for("#%s on %s" % (element_id, driver.current_url),
                    lambda: first(driver.find_elements(By.ID, element_id)), timeout)


def first(items):
    return items[0] if items else None


def clickable(driver, element_id, timeout=WAIT_S):
    """The element once it is shown and enabled."""
    from selenium.webdriver.common.by import By

    def probe():
        found = driver.find_elements(By.ID, element_id)
        return found[0] if found and found[0].is_displayed() and found[0].is_enabled() else None
    return wait_for("#%s to be shown and enabled" % element_id, probe)


def distinct_colours(png):
    """How many colours a PNG holds (Pillow, python3-pil)."""
    try:
        from PIL import Image
    except ImportError:
        raise Failure("no Pillow for %s: apt-get install python3-pil" % sys.executable)
    image = Image.open(io.BytesIO(png)).convert("RGB")
    colours = image.getcolors(maxcolors=image.width * image.height)
    return len(colours)


def screenshot(driver, out, name, least_colours):
    """The whole window saved as OUT/NAME.png, failing if it is about blank."""
    png = driver.get_screenshot_as_png()
    path = os.path.join(out, name + ".png")
    with open(path, "wb") as f:
        f.write(png)
    colours = distinct_colours(png)
    print("screenshot %s: %d colours" % (path, colours), flush=True)
    check(colours >= least_colours, "%s looks blank: %d colours (at least %d)" % (path, colours, least_colours))
    return path


def live_view(driver, out, element_id, least_colours=64, name=None):
    """A live view shown (a decoded JPEG) and not uniform, saved as OUT/NAME.png (NAME: the id)."""
    view = element(driver, element_id)
    wait_for("#%s to show a decoded frame" % element_id,
             lambda: driver.execute_script("const i = arguments[0]; return i.complete && i.naturalWidth > 0;", view))
    png = view.screenshot_as_png
    path = os.path.join(out, (name or element_id) + ".png")
    with open(path, "wb") as f:
        f.write(png)
    colours = distinct_colours(png)
    print("view %s: %d colours" % (path, colours), flush=True)
    check(colours >= least_colours, "the view #%s is about uniform: %d colours" % (element_id, colours))
    return path


def run(main):
    """Runs main(args, cleanup) and fails with the reason; cleanup callbacks run whatever happens."""
    args = arguments()
    cleanups = []
    status = 0
    try:
        main(args, cleanups)
        print("PASS", flush=True)
    except Failure as failure:
        print("FAIL:", failure, flush=True)
        status = 1
    except Exception:
        traceback.print_exc()
        print("FAIL: the test broke (traceback above)", flush=True)
        status = 1
    for cleanup in reversed(cleanups):
        try:
            cleanup()
        except Exception as error:
            print("cleanup:", error, flush=True)
            status = 1
    sys.exit(status)


def start(args, cleanups, extra=(), log_name="server.log"):
    server = Server(args.out, args.lcm_port, extra, log_name)
    cleanups.append(server.stop)
    return server


def open_browser(cleanups):
    driver = browser()
    cleanups.append(driver.quit)
    return driver


def study_report(log, out):
    """klopfdog-study-report over one session log; its trials.csv rows as dicts."""
    import csv
    check(os.path.isfile(log), "no session log %s" % log)
    check(not os.path.exists(log + ".partial"), "%s.partial is still there" % log)
    answer = subprocess.run([binary("klopfdog-study-report"), "--out", out, log], capture_output=True, text=True,
                            timeout=120)
    print("study-report:", answer.stdout.strip(), answer.stderr.strip(), flush=True)
    check(answer.returncode == 0, "klopfdog-study-report refused %s (exit %d): %s"
          % (log, answer.returncode, answer.stderr))
    with open(os.path.join(out, "trials.csv")) as f:
        return list(csv.DictReader(f))


# The study as a participant does it, on the page.

KEYS = {"head": "h", "back_front": "1", "back_middle": "2", "back_rear": "3", "chin": "c", "chest": "x"}


def config_dir():
    folder = os.environ.get("KLOPFDOG_CONFIG_DIR", "")
    check(os.path.isfile(os.path.join(folder, "study-sets.yaml")),
          "no study-sets.yaml in KLOPFDOG_CONFIG_DIR=%r" % folder)
    return folder


def study_sets():
    """{set: {phase: (inputs, actions, {action: us})}} from config/study-sets.yaml and its configs,
    phase being finding_us or training."""
    import yaml
    folder = config_dir()
    with open(os.path.join(folder, "study-sets.yaml")) as f:
        sets = yaml.safe_load(f)["sets"]
    table = {}
    for name, files in sets.items():
        table[name] = {}
        for phase in ("finding_us", "training"):
            with open(os.path.join(folder, files[phase])) as f:
                config = yaml.safe_load(f)
            neurons = config["neurons"]
            table[name][phase] = (config["inputs"], [n["action"] for n in neurons],
                                  {n["action"]: n["us"] for n in neurons})
    return table


def words(state):
    return re.findall(r"[a-z]+", (state.get("title", "") + " " + state.get("instruction", "")).lower())


def set_of(state, phase, table):
    """The behaviour set of the current trial: the state's own word if it has one, else the set
    whose config has the state's inputs and actions, else the set its text names."""
    if state.get("set") in table:
        return state["set"]
    same = [name for name, phases in table.items()
            if list(phases[phase][0]) == list(state.get("inputs", [])) and
            list(phases[phase][1]) == list(state.get("actions", []))]
    if len(same) == 1:
        return same[0]
    said = [name for name in table if name in words(state)]
    check(len(said) == 1, "cannot tell the %s trial's set from the state: %r" % (phase, brief(state)))
    return said[0]


def goal_of(state, actions):
    """The action the current finding trial wants: the state's own word, else the one its text names."""
    if state.get("goal") in actions:
        return state["goal"]
    said = {a for a in actions for w in words(state) if w == a or (w.startswith(a) and a == "sit")}
    check(len(said) == 1, "cannot tell the trial's wanted action from %r" % brief(state))
    return said.pop()


def brief(state):
    if not state:
        return state
    keys = ("step", "title", "instruction", "trial", "trials", "buttons", "action", "posture", "held", "message",
            "inputs", "actions", "set", "goal")
    return {k: state[k] for k in keys if k in state}


def progress(state):
    return (state.get("step"), state.get("trial"), tuple(state.get("buttons", [])), state.get("title"))


class Participant:
    """A browser window on one invite link, with the experimenter's watch socket on the same
    session to read the server's state (what the page is told)."""

    def __init__(self, server, driver, invite, link, cleanups):
        self.server, self.driver, self.invite = server, driver, invite
        driver.get(link)
        self.window = driver.current_window_handle
        self.watch = watch(server, invite)
        cleanups.append(self.watch.close)

    def focus(self):
        if self.driver.current_window_handle != self.window:
            self.driver.switch_to.window(self.window)

    def state(self):
        return self.watch.state()

    def wait(self, what, predicate, timeout=WAIT_S):
        return self.watch.wait_state(what, predicate, timeout)

    def consent(self):
        self.focus()
        self.wait("the consent step", lambda s: s["step"] == "consent")
        clickable(self.driver, "consent").click()
        return self.wait("the step after consent", lambda s: s["step"] != "consent")

    def click(self, name):
        """Clicks a step button the state offers and waits for the state to move on."""
        self.focus()
        before = progress(self.wait("the button %s offered" % name, lambda s: name in s.get("buttons", [])))
        clickable(self.driver, name).click()
        return self.wait("the state to move on after %s (was %r)" % (name, before), lambda s: progress(s) != before)

    def start_trial(self):
        """Begin, as often as it takes (leaving the instructions is the first), until a trial runs."""
        for _ in range(3):
            state = self.click("begin")
            if "give_up" in state["buttons"]:
                return state
        raise Failure("Begin never started a trial: %r" % brief(self.state()))

    def part(self, name):
        return element(self.driver, "touch-" + name)

    def actions(self):
        from selenium.webdriver.common.action_chains import ActionChains
        self.focus()
        return ActionChains(self.driver)

    def hold(self, name):
        self.actions().click_and_hold(self.part(name)).perform()

    def let_go(self):
        self.actions().release().perform()

    def show_ball(self, ahead_fraction=0.5):
        """Drags in the ball's field (the ball appears under the pointer) to the middle line."""
        area = element(self.driver, "ball-area")
        size = area.size
        x, y = 0, int(size["height"] * (0.5 - ahead_fraction))
        self.actions().move_to_element_with_offset(area, x, y + 20).click_and_hold().move_by_offset(0, -20) \
            .release().perform()

    def toggle_ball(self):
        clickable(self.driver, "ball-toggle").click()

    def page_text(self, element_id):
        return element(self.driver, element_id).text

    def give_up_until(self, done, limit=40):
        """Begins and gives up trials (and starts tasks) until done(state)."""
        for _ in range(limit):
            state = self.wait("a button to press or the end", lambda s: done(s) or s.get("buttons"))
            if done(state):
                return state
            buttons = state["buttons"]
            self.click("begin" if "begin" in buttons else "give_up" if "give_up" in buttons else buttons[0])
        raise Failure("still not there after %d buttons: %r" % (limit, brief(self.state())))
