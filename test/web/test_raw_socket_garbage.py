"""A participant's socket written by hand (no browser on it) sends garbage, messages of the
wrong shape, oversized ones and far too many: the server drops each (none of them acts), the
socket and the session stay live (state messages keep coming, a later good message works), and
the experimenter's watch page of that session, in a browser, keeps showing it."""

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


def page_live(driver, what):
    """The watch page's clock moves on."""
    clock = driver.find_element("id", "time").text
    webtest.wait_for("the watch page's clock to move on after %s" % what,
                     lambda: driver.find_element("id", "time").text != clock)


def main(args, cleanups):
    server = webtest.start(args, cleanups)
    invite, _ = server.invite("garbage")
    raw = webtest.RawSocket(server.base, "/ws/participant?k=" + invite)
    check(raw.status == 101, "the participant's socket was refused: %d" % raw.status)
    cleanups.append(raw.close)
    raw.wait_state("the consent step", lambda s: s["step"] == "consent")
    driver = webtest.open_browser(cleanups)
    driver.get(server.url("/watch", k=server.exp_token, session=invite))
    webtest.wait_for("the watch page's clock", lambda: driver.find_element("id", "time").text)

    for text in GARBAGE:
        raw.send_text(text)
    raw.send_frame(2, b"\x01\xff\xd8 not a message")
    still_at_consent(raw, "garbage")
    page_live(driver, "garbage")

    # Over 512 bytes is too long for a message, however well formed.
    for size in (513, 4000):
        raw.send_text(consent_padded(size))
        still_at_consent(raw, "a consent of %d bytes" % size)

    # Far more than 40 a second: the last, a consent, is beyond the limit and dropped.
    for _ in range(100):
        raw.send({"t": "ball", "on": False})
    raw.send({"t": "consent"})
    still_at_consent(raw, "a consent after 100 messages at once")
    page_live(driver, "a flood")

    # A megabyte in one message may cost the socket, never the session.
    seen = raw.state_count()
    try:
        raw.send_text(consent_padded(1 << 20))
    except OSError as error:
        print("sending a megabyte:", error, flush=True)
    webtest.wait_for("5 more states or the socket closed after a megabyte",
                     lambda: raw.closed or raw.state_count() >= seen + 5)
    if raw.closed:
        print("the server closed the socket after a megabyte; rejoining", flush=True)
        raw = webtest.RawSocket(server.base, "/ws/participant?k=" + invite)
        check(raw.status == 101, "rejoining after a megabyte was refused: %d" % raw.status)
        cleanups.append(raw.close)
    still_at_consent(raw, "a consent of a megabyte")

    # The session still answers a good message once the flood is well over a second old.
    time.sleep(1.5)
    raw.send({"t": "consent"})
    state = raw.wait_state("the step after a good consent", lambda s: s["step"] != "consent")
    print("after a good consent:", webtest.brief(state), flush=True)
    page_live(driver, "the good consent")
    webtest.wait_for("the watch page to show the step", lambda: driver.find_element("id", "step").text
                     .startswith(state["step"]))
    webtest.screenshot(driver, args.out, "watch_during_garbage", 100)


if __name__ == "__main__":
    webtest.run(main)
