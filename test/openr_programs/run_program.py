#!/usr/bin/env python3
"""Builds one of the OPEN-R test programs with its own Makefile through the host SDK,
installs it on its memory-stick tree, runs it on the emulated ERS-7 and checks what it
printed and the joint log. Or (--bad-stick CASE) spoils a built stick and checks that the
emulator refuses it before anything runs, with exit 2 and the file:line.

  run_program.py --program NAME --source DIR --sdk SDK --klopfdog BIN --work DIR
  run_program.py --bad-stick CASE --source DIR --sdk SDK --klopfdog BIN --work DIR
  run_program.py --build STICK --source DIR --sdk SDK --klopfdog BIN --work DIR

Every check that fails is printed; the exit status is 1 when any failed."""

import argparse
import csv
import gzip
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import threading
import time

# The trainer's hands on the pause button (--trainer-stdin lines).
PAUSE_PRESS = "press pause"
PAUSE_RELEASE = "release pause"

FRAME_S = 0.008


class Checks:
    def __init__(self):
        self.failed = []

    def check(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failed.append(what)
        return ok


def run(cmd, cwd=None, timeout=300):
    return subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=timeout)


def build(args, name, scratch_name=None):
    """A scratch copy of the program (symbolic links followed), made and installed."""
    scratch = os.path.join(args.work, scratch_name or name)
    shutil.rmtree(scratch, ignore_errors=True)
    shutil.copytree(os.path.join(args.source, name), scratch, symlinks=False)
    if not os.path.isdir(os.path.join(args.sdk, "OPEN_R", "bin")):
        sys.exit("FAIL the host SDK tree %s is missing (target openr-host-sdk builds it)" % args.sdk)
    for target in ([], ["install"]):
        done = run(["make", "OPENRSDK_ROOT=" + args.sdk] + target, cwd=scratch)
        if done.returncode != 0:
            print(done.stdout)
            sys.exit("FAIL make %s in %s exited %d" % (" ".join(target), scratch, done.returncode))
    stick = os.path.join(scratch, "MS")
    with open(os.path.join(stick, "OPEN-R", "MW", "CONF", "OBJECT.CFG")) as listing:
        for line in listing:
            path = line.strip()
            if not path or path.startswith("#"):
                continue
            local = os.path.join(stick, path[len("/MS/"):])
            if not os.path.isfile(local):
                sys.exit("FAIL make install did not put %s on the stick" % path)
            with open(local, "rb") as f:
                if f.read(2) != b"\x1f\x8b":
                    sys.exit("FAIL %s is not gzipped as the Makefile's install makes it" % path)
    return scratch, stick


class Emulator:
    """klopfdog ers7-emulator on a stick; output collected line by line as it comes."""

    def __init__(self, args, stick, seconds, joint_log, extra=()):
        self.cmd = [args.klopfdog, "ers7-emulator", "--memory-stick", stick, "--seconds", str(seconds),
                    "--port", "0"]
        if joint_log:
            self.cmd += ["--joint-log", joint_log]
        self.cmd += list(extra)
        self.stick = stick
        self.lines = []
        self.lock = threading.Lock()
        self.started = time.monotonic()
        print("run: " + " ".join(self.cmd))
        self.proc = subprocess.Popen(self.cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True, bufsize=1)
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.proc.stdout:
            with self.lock:
                self.lines.append((time.monotonic() - self.started, line.rstrip("\n")))

    def send(self, line):
        print("stdin (%.2f s): %s" % (time.monotonic() - self.started, line))
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()

    def wait_for(self, pattern, timeout):
        end = time.monotonic() + timeout
        regex = re.compile(pattern)
        while time.monotonic() < end:
            with self.lock:
                for _, line in self.lines:
                    if regex.search(line):
                        return True
            if self.proc.poll() is not None:
                self.reader.join(2)
                return any(regex.search(line) for _, line in self.lines)
            time.sleep(0.02)
        return False

    def finish(self, timeout):
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.reader.join(5)
        self.ended = time.monotonic() - self.started
        text = "\n".join(line for _, line in self.lines)
        print("---- emulator output (exit %s, %.1f s) ----" % (self.proc.returncode, self.ended))
        print(text[-20000:])
        print("---- end of output ----")
        return self.proc.returncode


def tagged(lines, obj, tag):
    """The words after TAG on the lines an object printed; each must carry the object's name
    before the tag (the emulator prefixes what an object prints)."""
    found, unprefixed = [], []
    for _, line in lines:
        at = line.find(tag + " ")
        if at < 0:
            continue
        prefix = line[:at].lower()
        if obj.lower() in prefix:
            found.append(line[at + len(tag) + 1:])
        elif not prefix.strip():
            unprefixed.append(line)
    return found, unprefixed


def fields(text):
    """'a 1 b x c 2.5' -> {'a': '1', 'b': 'x', 'c': '2.5'} (the programs print key value pairs)."""
    words = text.split()
    return {words[i]: words[i + 1] for i in range(len(words) - 1)}


def object_lines(checks, emu, obj, tag, minimum=1):
    found, unprefixed = tagged(emu.lines, obj, tag)
    checks.check(not unprefixed, "every '%s' line is prefixed with the object's name %s" % (tag, obj))
    checks.check(len(found) >= minimum, "%s printed at least %d '%s' lines (%d)" % (obj, minimum, tag,
                                                                                   len(found)))
    errors = [t for t in found if t.startswith("error")]
    checks.check(not errors, "%s printed no error (%s)" % (obj, "; ".join(errors[:3])))
    return found


def read_joint_log(checks, path):
    if not checks.check(os.path.isfile(path), "the joint log %s was written" % path):
        return None
    with open(path) as f:
        rows = list(csv.reader(f))
    if not checks.check(len(rows) > 10 and rows[0][0] == "time_s",
                        "the joint log has a header starting with time_s and rows (%d)" % len(rows)):
        return None
    header = rows[0]
    columns = {name: [] for name in header}
    for row in rows[1:]:
        if len(row) != len(header):
            continue
        for name, value in zip(header, row):
            columns[name].append(float(value))
    times = columns["time_s"]
    steps = [b - a for a, b in zip(times, times[1:])]
    checks.check(steps and all(abs(s - FRAME_S) < 1e-4 for s in steps),
                 "the joint log has one row per 8 ms frame (steps %.4f..%.4f s)" %
                 (min(steps) if steps else 0, max(steps) if steps else 0))
    return columns


def joint(checks, log, locator):
    if log is None:
        return None
    if not checks.check(locator in log, "the joint log has the column %s" % locator):
        return None
    return log[locator]


def deg(rad):
    return math.degrees(rad)


def ms_intervals(values):
    return [b - a for a, b in zip(values, values[1:])]


# ---- the programs ----


def check_frames16(checks, emu, log):
    buffers = [fields(t) for t in object_lines(checks, emu, "Sweep16", "SWEEP", 21)]
    done = [b for b in buffers if "done" in b]
    checks.check(len(done) == 1 and done[0].get("done") == "buffers" and done[0].get("buffers") == "20",
                 "Sweep16 sent its 20 buffers of 16 frames")
    ready = [int(b["ready_ms"]) for b in buffers if "buffer" in b and "ready_ms" in b]
    if len(ready) >= 20:
        steady = ms_intervals(ready[8:20])
        mean = statistics.mean(steady)
        checks.check(abs(mean - 128) <= 0.15 * 128,
                     "once the effector's queue is full, Ready comes every 128 ms (buffers 8..19: %.1f ms)" % mean)
    pan = joint(checks, log, "PRM:/r1/c1/c2-Joint2:12")
    if pan is None:
        return
    t, a = log["time_s"], [deg(v) for v in pan]
    checks.check(max(a) >= 37 and min(a) <= -37, "the neck pan reached +40 and -40 degrees (%.1f, %.1f)" %
                 (max(a), min(a)))
    try:
        top = next(i for i, v in enumerate(a) if v >= 35)
        i30 = next(i for i in range(top, len(a)) if a[i] <= 30)
        im30 = next(i for i in range(i30, len(a)) if a[i] <= -30)
    except StopIteration:
        checks.check(False, "the joint log shows the sweep from +30 down to -30 degrees")
        return
    span = t[im30] - t[i30]
    # 60 degrees at 0.5 degree a frame: 120 frames, 0.96 s.
    checks.check(abs(span - 0.96) <= 0.096,
                 "+30 to -30 degrees took 120 frames of 8 ms: %.3f s (expected 0.960 s)" % span)
    middle = [i for i in range(i30, im30) if -20 <= a[i] <= 20]
    deltas = [a[i + 1] - a[i] for i in middle]
    if checks.check(len(deltas) > 20, "the joint log has rows in the sweep's middle (%d)" % len(deltas)):
        median = statistics.median(deltas)
        checks.check(abs(median + 0.5) <= 0.15,
                     "frame by frame the joint moves 0.5 degree per 8 ms row (median %.3f)" % median)
    # A buffer's worth of rows (16 x 8 ms) moves a buffer's worth of sweep (8 degrees), wherever
    # the window starts: no buffer plays faster or slower, none loses frames.
    windows = [a[i + 16] - a[i] for i in middle if i + 16 < len(a) and -20 <= a[i + 16] <= 20]
    if checks.check(len(windows) > 20, "the sweep's middle spans several buffers (%d windows)" % len(windows)):
        checks.check(all(abs(w + 8) <= 2.5 for w in windows),
                     "every 16 rows (128 ms) the joint moves one buffer's 8 degrees (%.2f..%.2f)" %
                     (min(windows), max(windows)))


def check_objcomm(checks, emu, log):
    sent = [fields(t) for t in object_lines(checks, emu, "Talker", "TALK", 11)]
    got = [fields(t) for t in object_lines(checks, emu, "Listener", "LISTEN", 10)]
    sent_ms = {int(s["seq"]): int(s["ms"]) for s in sent if "seq" in s}
    got_seq = [int(g["seq"]) for g in got if "got" in g]
    checks.check(got_seq == list(range(1, 11)), "Listener got notes 1..10 in order (%s)" % got_seq)
    checks.check(not any("OUT-OF-ORDER" in t for t in tagged(emu.lines, "Listener", "LISTEN")[0]),
                 "no note came out of order")
    checks.check(any("done" in s and s.get("sent") == "10" and s.get("observers") == "1" for s in sent),
                 "Talker sent 10 notes to its one observer")
    got_ms = {int(g["seq"]): int(g["ms"]) for g in got if "got" in g}
    for seq in range(2, 11):
        if seq in sent_ms and seq - 1 in got_ms:
            wait = sent_ms[seq] - got_ms[seq - 1]
            # Listener holds its ready back for 4 sensor frames after each note: 3 to 4 periods
            # of 32 ms, as the note comes between two frames. Without flow control: about 0.
            checks.check(64 <= wait <= 400,
                         "note %d was sent %d ms after note %d arrived: Talker waited for AssertReady" %
                         (seq, wait, seq - 1))
    for seq, ms in got_ms.items():
        if seq in sent_ms:
            checks.check(ms >= sent_ms[seq], "note %d arrived after it was sent" % seq)


def period_of(t, values):
    """Mean time between upward crossings of the signal's mean; None with fewer than 3."""
    mean = (max(values) + min(values)) / 2
    ups = [t[i] for i in range(1, len(values)) if values[i - 1] < mean <= values[i]]
    if len(ups) < 3:
        return None
    return (ups[-1] - ups[0]) / (len(ups) - 1)


def check_wave(checks, log, locator, amplitude, period):
    values = joint(checks, log, locator)
    if values is None:
        return
    t = log["time_s"]
    start = next((i for i, x in enumerate(t) if x >= 1.5), len(t))
    tt, vv = t[start:], [deg(v) for v in values[start:]]
    if not checks.check(len(vv) > 200, "the joint log runs past 3 s (%d rows after 1.5 s)" % len(vv)):
        return
    swing = max(vv) - min(vv)
    checks.check(swing >= 0.6 * 2 * amplitude, "%s swings %.1f degrees (commanded %.0f)" %
                 (locator, swing, 2 * amplitude))
    p = period_of(tt, vv)
    checks.check(p is not None and abs(p - period) <= 0.15 * period,
                 "%s moves with the commanded period %.3f s (%s)" % (locator, period,
                                                                      "%.3f s" % p if p else "no period"))


def check_multi_effector(checks, emu, log):
    for obj in ("HeadNod", "TailWag"):
        found = object_lines(checks, emu, obj, "WAVE", 3)
        checks.check(any(t.startswith("buffers 16") for t in found), "%s had 16 buffers played" % obj)
    check_wave(checks, log, "PRM:/r1/c1/c2/c3-Joint2:13", 20.0, 1.024)
    check_wave(checks, log, "PRM:/r6/c2-Joint2:62", 25.0, 0.512)


def check_led_ear(checks, emu, log):
    for obj, tag in (("LedShow", "LED"), ("EarFlick", "EAR")):
        found = [fields(t) for t in object_lines(checks, emu, obj, tag, 6)]
        since = [int(f["since_last_ms"]) for f in found if "since_last_ms" in f and int(f["buffer"]) >= 3]
        if checks.check(len(since) >= 3, "%s had at least 6 buffers played (%d)" % (obj, len(since) + 3)):
            median = statistics.median(since)
            # 4 values x 16 frames (LEDs), 2 values x 32 frames (ears): 512 ms a buffer.
            checks.check(abs(median - 512) <= 0.2 * 512,
                         "%s's buffers play their values' periods: one every %.0f ms (expected 512)" %
                         (obj, median))
    for locator in ("PRM:/r1/c1/c2/c3/e5-Joint4:15", "PRM:/r1/c1/c2/c3/e6-Joint4:16"):
        values = joint(checks, log, locator)
        if values is None:
            continue
        t = log["time_s"]
        start = next((i for i, x in enumerate(t) if x >= 1.5), len(t))
        vv = values[start:]
        if not checks.check(len(vv) > 200, "the joint log runs past 3 s"):
            continue
        swing = max(vv) - min(vv)
        checks.check(swing > 0.05, "the ear %s moves between its two states (%.3f rad)" % (locator, swing))
        p = period_of(t[start:], vv)
        checks.check(p is not None and abs(p - 0.512) <= 0.15 * 0.512,
                     "the ear %s flicks once per 512 ms buffer (%s)" % (locator, "%.3f s" % p if p else "never"))


def check_joint_value(checks, emu, log):
    readings = {}
    for text in object_lines(checks, emu, "Poser", "JV", 12):
        words = text.split()
        f = fields(" ".join(words[2:]))
        if len(words) > 2 and "value_urad" in f:
            readings.setdefault(words[0], {})[words[1]] = f
    for phase in ("start", "held", "again"):
        checks.check(len(readings.get(phase, {})) == 4, "Poser read 4 joints at '%s'" % phase)
    for locator, f in readings.get("held", {}).items():
        target, value = int(f["target_urad"]), int(f["value_urad"])
        checks.check(f["status"] == "0", "GetJointValue(%s) succeeded" % locator)
        checks.check(abs(value - target) <= math.radians(3) * 1e6,
                     "GetJointValue(%s) reads the held pose: %.2f degrees for %.2f" %
                     (locator, math.degrees(value / 1e6), math.degrees(target / 1e6)))
        again = readings.get("again", {}).get(locator)
        if again:
            moved = abs(int(again["value_urad"]) - value) / 1e6
            checks.check(moved <= math.radians(2.5),
                         "GetJointValue(%s) is steady while the pose is held (moved %.2f degrees in 1 s)" %
                         (locator, math.degrees(moved)))
    if log is None:
        return
    for locator, f in readings.get("again", {}).items():
        values = joint(checks, log, locator)
        if values is None:
            continue
        logged = statistics.mean(values[-30:])
        checks.check(abs(logged - int(f["value_urad"]) / 1e6) <= math.radians(1.5),
                     "GetJointValue(%s) agrees with the joint log: %.2f and %.2f degrees" %
                     (locator, math.degrees(int(f["value_urad"]) / 1e6), deg(logged)))
    for locator, f in readings.get("start", {}).items():
        values = joint(checks, log, locator)
        if values is not None:
            checks.check(abs(values[0] - int(f["value_urad"]) / 1e6) <= math.radians(2),
                         "GetJointValue(%s) before moving agrees with the joint log's first row" % locator)


def check_limp(checks, emu, log):
    texts = object_lines(checks, emu, "LimpNeck", "LIMP", 40)
    found = [fields(t) for t in texts]
    checks.check(any(f.get("disable") == "status" and f.get("status") == "0" for f in found),
                 "DisableJointGain succeeded")
    checks.check("done" in [t.strip() for t in texts], "LimpNeck went through all its phases")
    by_phase = {}
    for f in found:
        if "phase" in f:
            by_phase.setdefault(f["phase"], []).append(float(f["value_deg"]))
    held, limp, again = by_phase.get("held", []), by_phase.get("limp", []), by_phase.get("again", [])
    if not checks.check(len(held) >= 6 and len(limp) >= 6 and len(again) >= 6, "LimpNeck read every phase"):
        return
    checks.check(all(abs(v + 10) <= 4 for v in held[-3:]), "with its gain the neck holds -10 degrees (%s)" %
                 held[-3:])
    away = max(abs(v + 10) for v in limp)
    checks.check(away >= 8, "with its gain disabled the neck goes limp: %.1f degrees from the command" % away)
    checks.check(all(abs(v + 10) <= 4 for v in again[-3:]), "with its gain enabled again it holds -10 (%s)" %
                 again[-3:])
    tilt = joint(checks, log, "PRM:/r1/c1-Joint2:11")
    if tilt is not None:
        logged_away = max(abs(deg(v) + 10) for v in tilt[len(tilt) // 4:])
        checks.check(logged_away >= 8, "the joint log shows the limp neck (%.1f degrees away)" % logged_away)
        checks.check(abs(deg(tilt[-1]) + 10) <= 4, "the joint log ends with the neck held again (%.1f)" %
                     deg(tilt[-1]))


def check_camera_bands(checks, emu, log):
    lines = object_lines(checks, emu, "BandStats", "CAM", 10)
    bands = {}
    timing = []
    for text in lines:
        f = fields(text)
        frame = int(text.split()[1]) if text.startswith("frame ") else -1
        if "band" in f and "invalid" in text:
            checks.check(False, "OFbkImage of frame %d layer %s band %s is valid" % (frame, f["layer"], f["band"]))
        elif "band" in f:
            bands[(frame, f["layer"], f["band"])] = f
        elif "ms" in f:
            timing.append((frame, int(f["ms"])))
    for frame in (0, 1, 2):
        for layer, names in (("H", ("Y", "Cr", "Cb", "Y_LH", "Y_HL", "Y_HH")), ("M", ("Y", "Cr", "Cb"))):
            for name in names:
                f = bands.get((frame, layer, name))
                if not checks.check(f is not None, "frame %d layer %s band %s printed" % (frame, layer, name)):
                    continue
                mean, least, most = float(f["mean"]), int(f["min"]), int(f["max"])
                checks.check(0 <= least <= mean <= most <= 255,
                             "frame %d %s/%s: min %d mean %.1f max %d" % (frame, layer, name, least, mean, most))
                if name == "Y":
                    checks.check(most - least >= 16, "frame %d %s/Y shows a scene, not a flat image" % (frame, layer))
                if name.startswith("Y_"):
                    checks.check(abs(mean - 128) <= 48, "frame %d H/%s: a high-frequency band centred near 128"
                                 " (mean %.1f)" % (frame, name, mean))
        h, m = bands.get((frame, "H", "Y")), bands.get((frame, "M", "Y"))
        if h and m:
            checks.check(int(h["width"]) == 2 * int(m["width"]) and int(h["height"]) == 2 * int(m["height"]),
                         "layer H is twice layer M (%sx%s, %sx%s)" % (h["width"], h["height"], m["width"],
                                                                      m["height"]))
            checks.check(abs(float(h["mean"]) - float(m["mean"])) <= 12,
                         "layers H and M see the same scene (Y means %s, %s)" % (h["mean"], m["mean"]))
            checks.check(h["field"] == m["field"], "one field counter for both layers of a frame")
    fields0 = [bands.get((i, "H", "Y")) for i in (0, 1, 2)]
    if all(fields0):
        counters = [int(f["field"]) for f in fields0]
        checks.check(all((b - a) % 65536 == 1 for a, b in zip(counters, counters[1:])),
                     "the tag row's field counter counts each image (%s)" % counters)
    later = [(f, ms) for f, ms in timing if f >= 10 and ms > 0]
    if checks.check(bool(later), "BandStats saw at least 11 frames"):
        frame, ms = later[-1]
        fps = frame * 1000.0 / ms
        checks.check(15 <= fps <= 35, "the camera delivers about 30 frames a second (%.1f)" % fps)


def run_power_button(args, stick, joint_log, checks):
    seconds = PROGRAMS["power_button"][0]
    emu = Emulator(args, stick, seconds, joint_log, ["--trainer-stdin"])
    if not checks.check(emu.wait_for(r"HOLD buffer 8 ", 20), "Holder runs"):
        emu.finish(5)
        return emu
    emu.send(PAUSE_PRESS)
    time.sleep(0.4)
    emu.send(PAUSE_RELEASE)
    time.sleep(1.5)
    emu.send(PAUSE_PRESS)
    time.sleep(2.6)
    emu.send(PAUSE_RELEASE)
    released_at = time.monotonic() - emu.started
    # Without a shutdown the run ends at --seconds, the joint log written either way.
    code = emu.finish(seconds + 20 - released_at)
    checks.check(code == 0, "the emulator ended normally (exit %s)" % code)
    checks.check(emu.ended - released_at <= 4,
                 "OPENR::Shutdown ended the run (%.1f s after the long press; --seconds %d)" %
                 (emu.ended - released_at, seconds))
    return emu


def check_power_button(checks, emu, log):
    power = object_lines(checks, emu, "PowerMonitor", "POWER", 5)
    start = [p for p in power if p.startswith("start:")]
    if checks.check(len(start) == 1, "PowerMonitor printed the power status at start"):
        m = re.search(r"battery (\d+) % temperature (-?[\d.]+) C \((\d+) x 0.1 K\)", start[0])
        if checks.check(m is not None, "the start line gives battery and temperature (%s)" % start[0]):
            checks.check(0 <= int(m.group(1)) <= 100, "battery %s %% is a percentage" % m.group(1))
            checks.check(2732 <= int(m.group(3)) <= 3332,
                         "the temperature is in 0.1 K: %s (0..60 degrees C)" % m.group(3))
    pressed = [i for i, p in enumerate(power) if p.startswith("pause pressed: motor power off (status 0)")]
    released = [int(re.search(r"after (\d+) ms", p).group(1)) for p in power if p.startswith("pause released")]
    checks.check(len(pressed) == 2, "both presses cut motor power (%d)" % len(pressed))
    checks.check(len(released) == 2 and released[0] < 2000 <= released[1],
                 "a short and a long press were measured (%s ms)" % released)
    shutdowns = [p for p in power if p.startswith("shutdown")]
    checks.check(len(shutdowns) == 1 and "long press" in shutdowns[0] and "0x0004" in shutdowns[0],
                 "the long press, and only it, shut the dog down to boot on the pause button (%s)" % shutdowns)
    checks.check(not any("failed" in p for p in power), "OPENR::Shutdown succeeded")
    # What Holder read before and after the first press (the emulator's output is in order).
    order = [line for _, line in emu.lines]
    first_press = next((i for i, line in enumerate(order) if "pause pressed" in line), None)
    holds = [(i, fields(line[line.find("HOLD ") + 5:])) for i, line in enumerate(order) if "HOLD buffer" in line]
    if first_press is None or not holds:
        checks.check(False, "Holder's readings around the first press")
        return
    before = [f for i, f in holds if i < first_press]
    after = [f for i, f in holds if i > first_press]
    checks.check(before and all(f["motor_power"] == "1" for f in before[-3:]), "motors powered before the press")
    checks.check(before and all(abs(float(f["value_deg"]) + 10) <= 4 for f in before[-3:]),
                 "the head held at -10 degrees before the press")
    checks.check(after and all(f["motor_power"] == "0" for f in after[2:]), "motor power off after the press")
    away = max((abs(float(f["value_deg"]) + 10) for f in after), default=0)
    checks.check(away >= 5, "without motor power the head sinks (%.1f degrees from -10)" % away)


def run_power_battery(args, stick, joint_log, checks):
    seconds = PROGRAMS["power_battery"][0]
    emu = Emulator(args, stick, seconds, joint_log, ["--trainer-stdin"])
    if not checks.check(emu.wait_for(r"HOLD buffer 8 ", 20), "Holder runs"):
        emu.finish(5)
        return emu
    emu.send("battery 40")
    time.sleep(1.0)
    emu.low_at = time.monotonic() - emu.started
    emu.send("battery 3")
    code = emu.finish(seconds + 20 - emu.low_at)
    checks.check(code == 0, "the emulator ended normally (exit %s)" % code)
    checks.check(0 < emu.ended - emu.low_at <= 4,
                 "OPENR::Shutdown ended the run %.1f s after the battery went low (--seconds %d)" %
                 (emu.ended - emu.low_at, seconds))
    return emu


def check_power_battery(checks, emu, log):
    power = object_lines(checks, emu, "PowerMonitor", "POWER", 3)
    checks.check(not any(p.startswith("pause") for p in power), "nobody pressed the pause button")
    low = [p for p in power if p.startswith("battery low:")]
    checks.check(len(low) == 1 and re.search(r"battery [0-9] %", low[0]) is not None,
                 "the monitor saw the battery low at 3 %%, not at 40 %% (%s)" % low)
    shutdowns = [p for p in power if p.startswith("shutdown")]
    checks.check(len(shutdowns) == 1 and "battery low" in shutdowns[0] and "0x000c" in shutdowns[0],
                 "a low battery shuts the dog down to boot on the pause button or the station (%s)" % shutdowns)


# Seconds of the dog's time to run, the checks, whether they read the joint log. --seconds
# counts 32 ms cycles, and the programs act on the cycle's events, so what a check reads
# happens at the same dog time on a loaded machine too: each run lasts until the last of it
# (measured, in brackets) and about a second more.
def check_gcc33(checks, emu, log, args):
    got = [fields(t) for t in object_lines(checks, emu, "OldStyle", "GCC33", 3)]
    merged = {}
    for g in got:
        merged.update(g)
    text = "\n".join(line for _, line in emu.lines)
    checks.check("[OldStyle] GCC33 file_first_line Words read from the stick by fopen" in text,
                 "fopen, fgets, malloc and memcpy with only <string> included read the stick's file")
    checks.check(merged.get("sscanf_number") == "42" and merged.get("sscanf_word") == "gcc33" and
                 merged.get("length") == "5", "sscanf and strlen read '42 gcc33' (%s)" % merged)
    checks.check("OLDSTYLE printf reached standard output" in text, "printf reached standard output")
    checks.check(merged.get("sensor_frames") == "10",
                 "the observer of the CRLF stub.cfg (tabs, comments) got sensor frames through a CRLF CONNECT.CFG")
    component = os.path.join(args.work, "gcc33", "OldStyle")
    gxx = os.path.join(args.sdk, "bin", "mipsel-linux-g++")
    include = os.path.join(args.sdk, "OPEN_R", "include")
    flags = ["-I.", "-I" + os.path.join(include, "R4000"), "-I" + include, "-fsyntax-only", "OldStyle.cc"]
    # klopfdog's own Makefiles add -pedantic -Werror: the relaxations are errors again.
    strict = run([gxx, "-pedantic", "-Werror"] + flags, cwd=component)
    checks.check(strict.returncode != 0 and "extra qualification" in strict.stdout and
                 "-Werror=permissive" in strict.stdout,
                 "with -pedantic -Werror the SDK's compiler refuses the extra qualification again (exit %d)" %
                 strict.returncode)
    # Without the SDK's forced <stdio.h>, <stdlib.h>, <string.h> the same source does not compile:
    # the program shows the forced include, not some header that happens to bring them in.
    bare = run(["g++", "-std=c++98", "-fpermissive"] + flags, cwd=component)
    checks.check(bare.returncode != 0 and "'malloc' was not declared" in bare.stdout.replace("\u2018", "'").replace(
        "\u2019", "'"), "plain g++ -fpermissive, without the SDK's forced include, does not know malloc (exit %d)" %
                 bare.returncode)
    check_ocf_forms(checks, args, component)


def oda_bytes(files):
    """An .ODA archive in the ERS-7's layout: a 64-byte header ("ODAR", version, count, entry
    size 144), 144-byte entries (kind, 128-byte name, offset, size, reserved), the data."""
    header = b"ODAR" + (0x30000).to_bytes(4, "little") + len(files).to_bytes(4, "little") + \
        (144).to_bytes(4, "little") + bytes(48)
    offset = 64 + 144 * len(files)
    entries, data = b"", b""
    for kind, name, payload in files:
        entries += kind.ljust(4, b"\0") + name.ljust(128, b"\0") + (offset + len(data)).to_bytes(4, "little") + \
            len(payload).to_bytes(4, "little") + bytes(4)
        data += payload
    return header + entries + data


TEST_ODA = [(b"WAVE", b"hello", b"RIFF-not-really"), (b"OMTN", b"walk", b"motion-bytes")]
SAVED_ODA = [(b"WAVE", b"hello", b"RIFF-not-really"), (b"OMTN", b"walk", b"MOTION-BYTES")]


def check_sdk_headers(checks, emu, log):
    got = {}
    for t in object_lines(checks, emu, "Headers", "HEADERS", 10):
        words = t.split(None, 1)
        got[words[0]] = words[1] if len(words) > 1 else ""
    expect = {
        "list": "3,1,2 size 3 max 4",
        "list_inserted": "3,9,1,2 overflow 1",
        "list_erased": "1 front 1 back 1",
        "list_empty": "size 0 underflow 1",
        "calendar_rfc2822": "Thu, 06 May 2004 16:08:09 +0900",
        "calendar": "year 4 month 5 day 6 hour 16 dow 4 proper 1",
        "calendar_back": "1083827289 zone 9",
        "calendar_leap": "dow 0 feb30_proper 0 later 1",
        "archive": None,
        "entry_undef": "1",
        "dns": "name aibo.example error_fail 1 operations 9",
    }
    for key, value in expect.items():
        if value is not None:
            checks.check(got.get(key) == value, "HEADERS %s: %r (expected %r)" % (key, got.get(key), value))
    archive = [t for t in tagged(emu.lines, "Headers", "HEADERS")[0] if t.startswith("archive ")]
    for want in ("archive files 2 hello 0 walk 1 wave_walk -1",
                 "archive walk_data motion-bytes size 12 magic_omtn 1 name walk",
                 "archive saved 1 deleted_files -1"):
        checks.check(want in archive, "ODataArchive: %r (%s)" % (want, archive))
    saved = os.path.join(emu.stick, "OPEN-R", "MW", "DATA", "P", "SAVED.ODA")
    data = open(saved, "rb").read() if os.path.isfile(saved) else b""
    checks.check(data == oda_bytes(SAVED_ODA), "ODataArchive::Save wrote the changed archive to the stick (%d bytes)" %
                 len(data))
    text = "\n".join(line for _, line in emu.lines)
    checks.check("HEADERS_PRINTF 7" in text, "ODebug's PRINTF printed")
    checks.check("HEADERS_DPRINTF" not in text and "HEADERS_ODEBUG" not in text,
                 "DPRINTF and ODEBUG print nothing without OPENR_DEBUG")


# .ocf files as Sony's gensnap reads them: what mkbin links and what it refuses, with file:line.
OCF_CASES = (
    ("crlf_tabs_two_lines", "# c\r\nobject\tx 3072\r\n 16K 128 cache tlb user\r\n", None),
    ("long_form", "object x x mCOOP pic pid none 3072 16384 none -1 128 nocache notlb kernel\n", None),
    ("bad_heap_on_line_3", "# c\r\nobject x 3072\r\n 0K 128 cache tlb user\r\n", ":3: heap size"),
    ("bad_mode_crlf", "object x 3072 16384 128 cache tlb root\r\n", ":1: \"root\": expected user or kernel"),
    ("six_words", "object x 3072 16384 128 cache tlb\n", ":1: an object line has 7 words"),
    ("not_object", "\n\nobjekt x 3072 16384 128 cache tlb user\n", ":3: expected \"object"),
    ("only_comments", "# object x 3072 16384 128 cache tlb user\r\n", ": no object line"),
)


def check_ocf_forms(checks, args, component):
    mkbin = os.path.join(args.sdk, "OPEN_R", "bin", "mkbin")
    objects = [os.path.join(component, o) for o in ("OldStyleStub.o", "OldStyle.o")]
    for name, text, error in OCF_CASES:
        ocf = os.path.join(component, name + ".ocf")
        target = os.path.join(component, name + ".bin")
        write(ocf, text)
        done = run([mkbin, "-p", args.sdk, "-o", target] + objects + [ocf, "-lObjectComm", "-lOPENR"])
        if error is None:
            checks.check(done.returncode == 0 and os.path.isfile(target),
                         "mkbin links with the .ocf %s (exit %d: %s)" % (name, done.returncode, done.stdout.strip()))
        else:
            checks.check(done.returncode != 0 and (ocf + error) in done.stdout,
                         "mkbin refuses the .ocf %s naming %s%s (%s)" % (name, os.path.basename(ocf), error,
                                                                        done.stdout.strip()))


PROGRAMS = {
    "frames16": (3.5, check_frames16, True),  # [2.6 s: the sweep's last buffer and "done"]
    "objcomm": (2.5, check_objcomm, False),  # [1.3 s: the tenth note and "done"]
    "multi_effector": (5, check_multi_effector, True),  # three periods of 1.024 s after 1.5 s
    "led_ear": (4, check_led_ear, True),  # 200 joint-log rows after 1.5 s, and a view a second
    "joint_value": (5, check_joint_value, True),  # the joint log's last rows against the "again" readings
    "limp": (6.5, check_limp, True),  # [5.3 s: "done"]
    "camera_bands": (2.5, check_camera_bands, False),  # [0.1 s: three frames' bands; the rate over 2 s]
    "power_button": (12, check_power_button, True),  # an upper bound: the long press shuts the dog down
    "power_battery": (12, check_power_battery, False),  # likewise the low battery
    "gcc33": (1.5, check_gcc33, False),  # [0.4 s: the tenth sensor frame]
    "sdk_headers": (1, check_sdk_headers, False),  # everything in DoStart
}

# The sticks built once, by a test of their own (openr_programs.build_STICK, a fixture of the
# tests that run them): the programs that run them, and the bad-stick tests (objcomm's).
SHARED_STICKS = {"objcomm": "objcomm", "power_button": "power_button", "power_battery": "power_button"}


def shared_stick(args, name):
    return os.path.join(args.work, "stick_" + name)


def built_stick(args, name):
    """A shared stick's tree as its build test left it."""
    stick = os.path.join(shared_stick(args, name), "MS")
    if not os.path.isdir(stick):
        sys.exit("FAIL %s's stick %s is not built (test openr_programs.build_%s)" % (name, stick, name))
    return stick


def run_program(args):
    checks = Checks()
    if args.program in SHARED_STICKS:
        stick = built_stick(args, SHARED_STICKS[args.program])
        scratch = os.path.join(args.work, args.program)
        shutil.rmtree(scratch, ignore_errors=True)
        os.makedirs(scratch)
    else:
        scratch, stick = build(args, args.program)
    if args.program == "sdk_headers":
        data = os.path.join(stick, "OPEN-R", "MW", "DATA", "P")
        os.makedirs(data, exist_ok=True)
        with open(os.path.join(data, "TEST.ODA"), "wb") as f:
            f.write(oda_bytes(TEST_ODA))
    seconds, checker, logged = PROGRAMS[args.program]
    joint_log = os.path.join(scratch, "joints.csv") if logged else None
    if args.program == "power_button":
        emu = run_power_button(args, stick, joint_log, checks)
    elif args.program == "power_battery":
        emu = run_power_battery(args, stick, joint_log, checks)
    else:
        # led_ear also has the third-person pictures (--png-dir) drawn with its LEDs and ears.
        views = os.path.join(scratch, "views") if args.program == "led_ear" else None
        extra = ["--png-dir", views, "--png-every", "1"] if views else []
        emu = Emulator(args, stick, seconds, joint_log, extra)
        code = emu.finish(seconds + 30)
        checks.check(code == 0, "the emulator ran the stick for %g s and exited 0 (exit %s)" % (seconds, code))
        if views:
            check_views(checks, views, seconds)
    log = read_joint_log(checks, joint_log) if logged else None
    if args.program == "gcc33":
        check_gcc33(checks, emu, log, args)
    else:
        checker(checks, emu, log)
    return checks


def check_views(checks, views, seconds):
    pictures = sorted(os.listdir(views)) if os.path.isdir(views) else []
    checks.check(len(pictures) >= seconds, "--png-dir saved a view a second (%d in %g s)" % (len(pictures), seconds))
    for name in pictures:
        with open(os.path.join(views, name), "rb") as f:
            data = f.read()
        checks.check(name.startswith("view-") and data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 2000,
                     "%s is a PNG picture (%d bytes)" % (name, len(data)))


# ---- bad sticks: objcomm's stick, spoilt one way each ----


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def gzip_bytes(path, data):
    with gzip.open(path, "wb") as f:
        f.write(data)


def spoil(case, stick, work):
    conf = os.path.join(stick, "OPEN-R", "MW", "CONF")
    objs = os.path.join(stick, "OPEN-R", "MW", "OBJS")
    listener = os.path.join(objs, "LISTENER.BIN")
    objects = "/MS/OPEN-R/MW/OBJS/TALKER.BIN\n/MS/OPEN-R/MW/OBJS/LISTENER.BIN\n"
    if case == "missing_object":
        write(os.path.join(conf, "OBJECT.CFG"), objects + "/MS/OPEN-R/MW/OBJS/NOSUCH.BIN\n")
        return "OBJECT.CFG:3"
    if case == "corrupt_object":
        gzip_bytes(listener, bytes((i * 73 + 11) % 256 for i in range(4096)))
        return "OBJECT.CFG:2"
    if case == "truncated_gzip":
        with open(listener, "rb") as f:
            data = f.read()
        with open(listener, "wb") as f:
            f.write(data[:len(data) // 2])
        return "OBJECT.CFG:2"
    if case == "other_abi":
        source = os.path.join(work, "other_abi.c")
        shared = os.path.join(work, "other_abi.so")
        write(source, "int klopfdog_other_abi(void) { return 32; }\n")
        done = run(["gcc", "-m32", "-shared", "-fPIC", "-o", shared, source])
        if done.returncode != 0:
            print(done.stdout)
            sys.exit("FAIL gcc -m32 cannot make a 32-bit shared object (g++-multilib, tools/install-deps.sh)")
        with open(shared, "rb") as f:
            gzip_bytes(listener, f.read())
        return "OBJECT.CFG:2"
    if case == "unknown_service":
        write(os.path.join(conf, "CONNECT.CFG"),
              "Talker.Words.TalkNote.S Listener.Nope.TalkNote.O\n"
              "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S Listener.Tick.OSensorFrameVectorData.O\n")
        return "CONNECT.CFG:1"
    if case == "unknown_system_service":
        write(os.path.join(conf, "CONNECT.CFG"),
              "Talker.Words.TalkNote.S Listener.Words.TalkNote.O\n"
              "OVirtualRobotComm.Nose.OSensorFrameVectorData.S Listener.Tick.OSensorFrameVectorData.O\n")
        return "CONNECT.CFG:2"
    if case == "malformed_connect":
        write(os.path.join(conf, "CONNECT.CFG"),
              "Talker.Words.TalkNote.S Listener.Words.TalkNote.O\nTalker.Words.TalkNote.S\n")
        return "CONNECT.CFG:2"
    if case == "malformed_object_cfg":
        write(os.path.join(conf, "OBJECT.CFG"), "/MS/OPEN-R/MW/OBJS/TALKER.BIN /MS/OPEN-R/MW/OBJS/LISTENER.BIN\n")
        return "OBJECT.CFG:1"
    sys.exit("unknown bad-stick case " + case)


BAD_STICKS = ("missing_object", "corrupt_object", "truncated_gzip", "other_abi", "unknown_service",
              "unknown_system_service", "malformed_connect", "malformed_object_cfg")


def run_bad_stick(args):
    checks = Checks()
    base = built_stick(args, "objcomm")
    work = os.path.join(args.work, "bad_" + args.bad_stick)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    stick = os.path.join(work, "MS")
    shutil.copytree(base, stick)
    where = spoil(args.bad_stick, stick, work)
    begun = time.monotonic()
    done = run([args.klopfdog, "ers7-emulator", "--memory-stick", stick, "--seconds", "5", "--port", "0"],
               timeout=60)
    took = time.monotonic() - begun
    print(done.stdout)
    checks.check(done.returncode == 2, "the emulator refused the stick with exit 2 (exit %d)" % done.returncode)
    checks.check(where in done.stdout, "the message names %s" % where)
    checks.check("TALK " not in done.stdout and "LISTEN " not in done.stdout, "no object ran")
    checks.check(took < 4, "refused before running (%.1f s)" % took)
    return checks


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    which = parser.add_mutually_exclusive_group(required=True)
    which.add_argument("--program", choices=sorted(PROGRAMS))
    which.add_argument("--build", choices=sorted(set(SHARED_STICKS.values())),
                       help="build a stick that several tests run")
    which.add_argument("--bad-stick", choices=BAD_STICKS)
    parser.add_argument("--source", required=True, help="test/openr_programs")
    parser.add_argument("--sdk", required=True, help="the host SDK tree (build/<preset>/openr-host-sdk)")
    parser.add_argument("--klopfdog", required=True)
    parser.add_argument("--work", required=True, help="scratch directory under the build tree")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    if args.build:
        build(args, args.build, os.path.basename(shared_stick(args, args.build)))
        print("ok   %s built and installed for the tests that run its stick" % args.build)
        return 0
    checks = run_program(args) if args.program else run_bad_stick(args)
    if checks.failed:
        print("%d check(s) failed" % len(checks.failed))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
