"""A participant's tab closed in the middle of a trial: the trial ends, the session waits for
the participant to rejoin (the same link in a new tab picks it up where it was), and once the
experimenter ends it, its log is complete (no .partial left) and study-report reads it."""

import os

import webtest
from webtest import brief, check


def main(args, cleanups):
    server = webtest.start(args, cleanups)
    invite, link = server.invite("closes the tab")
    driver = webtest.open_browser(cleanups)
    blank = driver.current_window_handle
    driver.switch_to.new_window("window")
    person = webtest.Participant(server, driver, invite, link, cleanups)
    person.consent()
    check(person.start_trial()["step"] == "finding", "not a finding trial: %r" % brief(person.state()))
    person.click("give_up")
    state = person.start_trial()
    check(state["step"] == "finding", "not a finding trial: %r" % brief(state))
    trial = state["trial"]
    # The chin is no finding trial's US, so holding it cannot end the trial by itself.
    person.hold("chin")
    person.wait("the chin held", lambda s: s["held"]["chin"])
    driver.close()  # the tab goes with the chin still held
    driver.switch_to.window(blank)
    webtest.wait_for("the session to show the participant gone",
                     lambda: not server.session(invite)["connected"])
    after = person.wait("the trial ended and nothing held",
                        lambda s: not any(s["held"].values()) and
                        (s["trial"] != trial or "begin" in s["buttons"] or s["step"] != "finding"))
    print("after the tab closed:", brief(after), flush=True)

    driver.get(link)  # the same link again, within the minute
    rejoined = person.wait("the participant back", lambda s: server.session(invite)["connected"])
    check(rejoined["step"] != "consent", "rejoining started over at consent: %r" % brief(rejoined))
    webtest.clickable(driver, "begin")
    check(not driver.find_element("id", "consent").is_displayed(), "the rejoined page shows the consent page")
    driver.get("about:blank")

    server.end(invite)
    webtest.wait_for("the session to be ended", lambda: server.session(invite)["state"] in ("ended", "finished"))
    rows = webtest.study_report(server.log_of(invite), os.path.join(args.out, "report"))
    finding = [r for r in rows if r["phase"] == "finding_us"]
    for row in finding:
        print("trial:", row["trial"], row["set"], row["action"], "success", row["success"], row["time_s"], flush=True)
    check(len(finding) == 2, "the log holds %d finding trials, not the 2 begun (trial %d cut short)"
          % (len(finding), trial))
    check(all(r["success"] == "0" for r in finding), "a trial given up or cut short counted as found")


if __name__ == "__main__":
    webtest.run(main)
