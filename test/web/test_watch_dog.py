"""Any dog on the LCM channels watched by its name: a web session's dog (its name from its own
state), watched through /ws/watch?dog=NAME, sends states and its camera's pictures; the wrong
token, a participant's token or another origin is refused."""

import urllib.parse

import webtest
from webtest import check

WRONG = "0123456789abcdef0123456789abcdef"


def by_name(server, token, dog, origin=None):
    return webtest.RawSocket(server.base, "/ws/watch?" + urllib.parse.urlencode({"k": token, "dog": dog}), origin)


def main(args, cleanups):
    server = webtest.start(args, cleanups)
    invite, _ = server.invite("watched by name")
    raw = webtest.RawSocket(server.base, "/ws/participant?k=" + invite)
    check(raw.status == 101, "the participant's socket was refused: HTTP %d" % raw.status)
    cleanups.append(raw.close)
    dog = raw.wait_state("the session's dog's name", lambda s: s.get("dog"))["dog"]
    print("the session's dog:", dog, flush=True)

    for token, origin in ((WRONG, None), (invite, None), ("", None), (server.exp_token, "http://evil.example")):
        refused = by_name(server, token, dog, origin)
        if refused.status == 101:
            refused.close()
        check(refused.status == 403, "watching %s with k=%r, Origin %s answered %d, not 403"
              % (dog, token, origin or "ours", refused.status))

    watcher = by_name(server, server.exp_token, dog)
    check(watcher.status == 101, "watching %s by name was refused: HTTP %d" % (dog, watcher.status))
    cleanups.append(watcher.close)
    state = watcher.wait_state("a state of %s" % dog, lambda s: s.get("dog") == dog)
    print("watched:", webtest.brief(state), flush=True)
    for key in ("time_s", "action", "posture", "stimuli", "inputs", "actions", "weights", "activity"):
        check(key in state, "the watched state has no %s: %r" % (key, sorted(state)))
    watcher.wait_more_states(5, "watching %s" % dog)
    webtest.wait_for("pictures of %s's camera" % dog, lambda: watcher.frames.get(1, 0) >= 2)
    check(watcher.last_frame[1:3] == b"\xff\xd8", "a camera picture is not a JPEG: %r" % watcher.last_frame[:8])

    # What the participant does shows on the dog watched by name.
    raw.send({"t": "consent"})
    raw.wait_state("the instructions", lambda s: s["step"] == "instructions")
    raw.send({"t": "press", "s": "head"})
    watcher.wait_state("%s's head stimulus on" % dog, lambda s: s["stimuli"].get("head", 0) > 0)


if __name__ == "__main__":
    webtest.run(main)
