"""Benchmark of klopfdog web: participants at once on this machine, each session's pictures
a second and its dog's pace against real time, measured with raw WebSocket clients (not
browser tabs); and on loopback the latency from a press to the first state that shows the
sensor pressed, and from a US to the first state that shows the dog's new action.

  /usr/bin/python3 test/bench/bench_web.py --out /tmp/bench-web --lcm-port 7795 [--clients 8] [--seconds 20]

Figures only: nothing here is asserted against a speed. --smoke (ctest) runs two clients
briefly and fails only when a figure is missing."""

import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "web"))
import webtest  # noqa: E402
from webtest import RawSocket, check, wait_for  # noqa: E402


def join(server, invite):
    client = RawSocket(server.base, "/ws/participant?k=" + invite)
    check(client.status == 101, "the participant socket was refused: HTTP %d" % client.status)
    client.wait_state("the consent page", lambda s: s["step"] == "consent")
    client.send({"t": "consent"})
    client.wait_state("the instructions", lambda s: s["step"] == "instructions")
    client.send({"t": "begin"})
    client.wait_state("the first finding trial", lambda s: s["step"] == "finding")
    return client


def into_training(client):
    """Gives up on the six finding trials and begins the first training."""
    for trial in range(1, 7):
        client.wait_state("finding trial %d" % trial, lambda s, t=trial: s["step"] == "finding" and s["trial"] == t)
        client.send({"t": "begin"})
        client.wait_state("trial %d running" % trial, lambda s: "give_up" in s["buttons"])
        client.send({"t": "give_up"})
    client.wait_state("the first training", lambda s: s["step"] == "training")
    client.send({"t": "begin"})
    client.wait_state("the training running", lambda s: "task" in s["buttons"])


def pace(clients, seconds):
    """Each client's states and pictures a second, and its dog's seconds per real second."""
    start = [(c.state_count(), dict(c.frames), c.state()["time_s"]) for c in clients]
    began = time.monotonic()
    time.sleep(seconds)
    wall = time.monotonic() - began
    rows = []
    for c, (states, frames, dog_s) in zip(clients, start):
        rows.append(((c.state_count() - states) / wall, (c.frames[1] - frames[1]) / wall,
                     (c.frames[2] - frames[2]) / wall, (c.state()["time_s"] - dog_s) / wall))
    return rows


def latency(client, send_on, send_off, shows, reps, rest_s):
    """Median and range, ms, from sending send_on to the first state for which shows holds."""
    times = []
    for _ in range(reps):
        count = client.state_count()
        sent = time.monotonic()
        client.send(send_on)
        wait_for("the state to show it", lambda: any(shows(s) for s in client.since(count)), timeout=10, every=0.002)
        times.append((time.monotonic() - sent) * 1e3)
        client.send(send_off)
        time.sleep(rest_s)
    return statistics.median(times), min(times), max(times)


def main(args, cleanups):
    smoke = OPTIONS.smoke
    clients_n = 2 if smoke else OPTIONS.clients
    seconds = 3.0 if smoke else OPTIONS.seconds
    server = webtest.start(args, cleanups, ["--max-sessions", str(clients_n)])
    clients = []
    for n in range(clients_n):
        clients.append(join(server, server.invite("bench %d" % n)[0]))
        cleanups.append(clients[-1].close)
    rows = pace(clients, seconds)
    print("%d sessions at once, %.0f s:" % (clients_n, seconds))
    for n, (states, camera, outside, rate) in enumerate(rows):
        print("  session %d: %.1f states/s, %.1f camera and %.1f third-person pictures/s, dog at %.3fx real time"
              % (n + 1, states, camera, outside, rate))
    print("  least: %.1f states/s, %.1f pictures/s, %.3fx real time" % (
        min(r[0] for r in rows), min(min(r[1], r[2]) for r in rows), min(r[3] for r in rows)))
    check(all(r[0] > 0 and r[3] > 0 for r in rows), "a session sent no states")
    first = clients[0]
    into_training(first)
    reps = 3 if smoke else 15
    press = latency(first, {"t": "press", "s": "back_front"}, {"t": "release", "s": "back_front"},
                    lambda s: s["stimuli"]["back_front"] > 0.5, reps, 0.4)
    print("press to a state showing back_front pressed: median %.0f ms (%.0f..%.0f, %d presses)" % (press + (reps,)))
    us = latency(first, {"t": "chest", "on": True}, {"t": "chest", "on": False},
                 lambda s: s["action"] == "backward", reps, 2.5)
    print("hand at the chest (natural backward US) to a state showing backward: median %.0f ms (%.0f..%.0f, %d)"
          % (us + (reps,)))


def own_options():
    """This benchmark's options; the rest (--out, --lcm-port) are webtest's."""
    parser = argparse.ArgumentParser(add_help=False)
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--smoke", action="store_true")
    mine, rest = parser.parse_known_args()
    sys.argv = [sys.argv[0]] + rest
    return mine


if __name__ == "__main__":
    OPTIONS = own_options()
    webtest.run(main)
