"""--max-sessions is enforced with a clear page: with room for one participant, a second
invite's page answers 503 saying every place is taken and its socket is refused while the
first session runs; once the experimenter ends the first, the second gets in."""

import webtest
from webtest import check


def main(args, cleanups):
    server = webtest.start(args, cleanups, ["--max-sessions", "1"])
    first, _ = server.invite("first")
    second, _ = server.invite("second")
    raw = webtest.RawSocket(server.base, "/ws/participant?k=" + first)
    cleanups.append(raw.close)
    check(raw.status == 101, "the first participant's socket was refused: HTTP %d" % raw.status)
    raw.wait_state("the first session's consent step", lambda s: s["step"] == "consent")

    code, _, body = webtest.request("GET", server.base + "/participant?k=" + second)
    text = body.decode(errors="replace") if isinstance(body, bytes) else str(body)
    check(code == 503, "a second participant's page answered %d, not 503" % code)
    check("taken" in text, "the full page does not say the places are taken: %r" % text[:300])
    refused = webtest.RawSocket(server.base, "/ws/participant?k=" + second)
    check(refused.status == 503, "a second participant's socket answered HTTP %d, not 503" % refused.status)

    server.end(first)
    code, _, _ = webtest.request("GET", server.base + "/participant?k=" + second)
    check(code == 200, "with the first session ended the second's page answered %d" % code)
    admitted = webtest.RawSocket(server.base, "/ws/participant?k=" + second)
    cleanups.append(admitted.close)
    check(admitted.status == 101, "with the first session ended the second's socket answered %d" % admitted.status)
    admitted.wait_state("the second session's consent step", lambda s: s["step"] == "consent")


if __name__ == "__main__":
    webtest.run(main)
