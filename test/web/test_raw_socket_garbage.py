"""A participant's socket written by hand sends garbage, messages of the wrong shape, oversized
ones and far too many: the server drops each (none of them acts), the socket and the session
stay live (state messages keep coming, a later good message works), and the experimenter's
watch socket of that session keeps getting its state and pictures. No browser: this one also
runs against the sanitized server."""

import json
import time

import webtest
from webtest import check

GARBAGE = [
    "hello", "{", "[]", "null", "42", '"consent"', "{}", '{"t":5}', '{"t":"nonsense"}',
    '{"t":"press"}', '{"t":"press","s":"tail"}', '{"t":"press","s":5}', '{"t":"release","s":["head"]}',
    '{"t":"chest","on":"yes"}', '{"t":"ball","on":true,"ahead":"far","left":0}',
    '{"t":"ball","on":true,"ahead":1e309,"left":0}', '{"t":"ball","on":true}', '{"t":"consent"',
    "\u00e9\u00e8\u4e2d\u6587", '{"t":"\u0000consent"}',
]


def consent_padded(size):
    """A consent message padded out to `size` bytes: applied, it would move the step on."""
    text = json.dumps({"t": "consent", "pad": ""})
    return text.replace('"pad": ""', '"pad": "%s"' % ("x" * (size - len(text))))


def still_at_consent(raw, what):
    raw.wait_more_states(5, "after " + what)
    check(raw.state()["step"] == "consent", "%s moved the session on: %r" % (what, webtest.brief(raw.state())))


def watch_live(watcher, what):
    """The watch socket gets states and pictures of both views still."""
    frames = dict(watcher.frames)
    watcher.wait_more_states(5, "on the watch socket after " + what)
    webtest.wait_for("pictures of both views on the watch socket after " + what,
                     lambda: all(watcher.frames[kind] > frames[kind] for kind in (1, 2)))


def main(args, cleanups):
    server = webtest.start(args, cleanups)
    invite, _ = server.invite("garbage")
    raw = webtest.RawSocket(server.base, "/ws/participant?k=" + invite)
    check(raw.status == 101, "the participant's socket was refused: %d" % raw.status)
    cleanups.append(raw.close)
    raw.wait_state("the consent step", lambda s: s["step"] == "consent")
    watcher = webtest.watch(server, invite)
    cleanups.append(watcher.close)

    for text in GARBAGE:
        raw.send_text(text)
    raw.send_frame(2, b"\x01\xff\xd8 not a message")
    still_at_consent(raw, "garbage")
    watch_live(watcher, "garbage")

    # Over 512 bytes is too long for a message, however well formed.
    for size in (513, 4000):
        raw.send_text(consent_padded(size))
        still_at_consent(raw, "a consent of %d bytes" % size)

    # Far more than 40 a second: the last, a consent, is beyond the limit and dropped.
    for _ in range(100):
        raw.send({"t": "ball", "on": False})
    raw.send({"t": "consent"})
    still_at_consent(raw, "a consent after 100 messages at once")
    watch_live(watcher, "a flood")

    # A megabyte in one message may cost the socket, never the session. A press sent after it
    # shows which: held, the socket lived; or the socket closes.
    try:
        raw.send_text(consent_padded(1 << 20))
        raw.send({"t": "press", "s": "head"})
    except OSError as error:
        print("sending a megabyte:", error, flush=True)
    webtest.wait_for("the socket closed, or the press after a megabyte held",
                     lambda: raw.closed or raw.state()["held"]["head"])
    if raw.closed:
        print("the server closed the socket after a megabyte; rejoining", flush=True)
        raw = webtest.RawSocket(server.base, "/ws/participant?k=" + invite)
        check(raw.status == 101, "rejoining after a megabyte was refused: %d" % raw.status)
        cleanups.append(raw.close)
    else:
        raw.send({"t": "release", "s": "head"})
    still_at_consent(raw, "a consent of a megabyte")

    # The session still answers a good message once the flood is well over a second old.
    time.sleep(1.5)
    raw.send({"t": "consent"})
    state = raw.wait_state("the step after a good consent", lambda s: s["step"] != "consent")
    print("after a good consent:", webtest.brief(state), flush=True)
    watch_live(watcher, "the good consent")
    watcher.wait_state("the watch socket to show the step", lambda s: s["step"] == state["step"])

if __name__ == "__main__":
    webtest.run(main)
