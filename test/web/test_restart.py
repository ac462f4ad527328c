"""klopfdog web stopped by SIGTERM in the middle of a trial and started again on the same
--out: the running trial was ended and its log closed whole (study-report reads it), the same
experimenter's link works, the invites are listed with their states, a finished participant's
link says the session is over, and an invite not yet used (and a new one) still works."""

import os

import webtest
from webtest import check


def participant(server, invite):
    raw = webtest.RawSocket(server.base, "/ws/participant?k=" + invite)
    check(raw.status == 101, "the participant's socket was refused: HTTP %d" % raw.status)
    return raw


def into_a_trial(server, invite):
    """Consent, leave the instructions, begin the first finding trial."""
    raw = participant(server, invite)
    raw.wait_state("the consent step", lambda s: s["step"] == "consent")
    raw.send({"t": "consent"})
    raw.wait_state("the instructions", lambda s: s["step"] == "instructions")
    raw.send({"t": "begin"})
    raw.wait_state("the first finding trial's page", lambda s: s["step"] == "finding")
    raw.send({"t": "begin"})
    state = raw.wait_state("a finding trial running", lambda s: "give_up" in s["buttons"])
    return raw, state


def main(args, cleanups):
    first = webtest.start(args, cleanups)
    running, _ = first.invite("running at the stop")
    unused, _ = first.invite("not yet used")
    raw, state = into_a_trial(first, running)
    print("trial running at the stop:", webtest.brief(state), flush=True)
    code = first.stop()
    check(code == 0, "klopfdog-web exited %d on SIGTERM" % code)
    raw.close()
    rows = webtest.study_report(first.log_of(running), os.path.join(args.out, "report"))
    check(len(rows) == 1 and rows[0]["phase"] == "finding_us" and rows[0]["success"] == "0",
          "the stopped session's log should hold its one trial, failed: %r" % rows)
    check(rows[0]["action"] == state["goal"] and rows[0]["set"] == state["set"],
          "the log's trial is %s/%s, the page's was %s/%s" % (rows[0]["set"], rows[0]["action"], state["set"],
                                                             state["goal"]))

    second = webtest.start(args, cleanups, log_name="server-again.log")
    check(second.exp_token == first.exp_token, "the experimenter's link changed with the restart")
    states = {row["invite"]: row["state"] for row in second.api_json("GET", "/api/sessions")["sessions"]}
    print("after the restart:", states, flush=True)
    check(states.get(running) in ("finished", "ended"), "the stopped session is %r" % states.get(running))
    check(states.get(unused) == "invited", "the unused invite is %r" % states.get(unused))
    code, _, _ = webtest.request("GET", second.base + "/participant?k=" + running)
    check(code == 410, "a finished participant's page answered %d, not 410" % code)
    code, _, _ = webtest.request("GET", second.base + "/experimenter?k=" + second.exp_token)
    check(code == 200, "the experimenter's page answered %d" % code)
    fresh, _ = second.invite("after the restart")
    for invite in (unused, fresh):
        raw = participant(second, invite)
        cleanups.append(raw.close)
        raw.wait_state("the consent step of %s" % invite, lambda s: s["step"] == "consent")


if __name__ == "__main__":
    webtest.run(main)
