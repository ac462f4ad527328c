"""A scripted participant in a real browser: the experimenter invites, the participant consents,
finds the US of one behaviour by pressing on the page, gives up the other finding trials,
trains one back button by pairing it with the US on the page until the button alone makes the
dog act, and the session's log makes a report with those trials. Screenshots of every page
are saved and checked not blank."""

import os
import time

import webtest
from webtest import Failure, brief, check


def find_one_us(person, table):
    """The first finding trial: begin, then the US of its wanted action, held until it is found."""
    state = person.start_trial()
    check(state["step"] == "finding", "begin did not start a finding trial: %r" % brief(state))
    chosen = webtest.set_of(state, "finding_us", table)
    goal = webtest.goal_of(state, table[chosen]["finding_us"][1])
    us = table[chosen]["finding_us"][2][goal]
    print("finding trial: set %s, wants %s, US %s" % (chosen, goal, us), flush=True)
    trial = state["trial"]
    if us == "ball":
        person.show_ball()
        person.wait("the ball shown", lambda s: s["held"]["ball"])
    else:
        part = "back_middle" if us == "back" else us
        person.hold(part)
        person.wait("%s held" % part, lambda s: s["held"][part])
        webtest.wait_for("the page to show %s held" % part,
                         lambda: part.replace("_", " ") in person.page_text("held"))
    found = person.wait("the dog to %s (Found it!)" % goal,
                        lambda s: "found" in s.get("message", "").lower() or s["trial"] != trial or
                        s["step"] != "finding")
    print("found:", brief(found), flush=True)
    if us == "ball":
        # The trial's end takes the ball away (a drag's last move may bring it back): once the
        # page shows what the server says, a shown ball is hidden on the page.
        shown = webtest.wait_for("the page to show the ball as the server has it", lambda: [
            person.driver.find_element("id", "ball").is_displayed()] == [person.state()["held"]["ball"]] and
            [person.state()["held"]["ball"]])[0]
        if shown:
            person.toggle_ball()
        person.wait("the ball hidden", lambda s: not s["held"]["ball"])
    else:
        person.let_go()
        person.wait("nothing held", lambda s: not any(s["held"].values()))
    return chosen, goal


def pair(person, button, us):
    """The button, ~0.2 s later the US (its key), both held ~1 s, then both let go, and a second
    before the next."""
    person.actions().click_and_hold(person.part(button)).pause(0.2).key_down(webtest.KEYS[us]).pause(1.0) \
        .key_up(webtest.KEYS[us]).release().perform()
    time.sleep(1.0)


def move_off(person, doing):
    """A sitting dog stays sitting until it does something else: the ball (forward or backward in
    either set) gets it going, then the ball is hidden again."""
    person.toggle_ball()
    person.wait("the dog to stop doing %s for the ball" % doing, lambda s: s["action"] != doing)
    person.toggle_ball()
    person.wait("the ball hidden", lambda s: not s["held"]["ball"])


def button_alone_works(person, button, wanted):
    """Presses the button alone (the dog first doing something else) and sees whether it acts."""
    if person.state()["action"] == wanted:
        move_off(person, wanted)
    person.hold(button)
    try:
        person.wait("the dog to %s on %s alone" % (wanted, button), lambda s: s["action"] == wanted, timeout=4)
        return True
    except Failure as failure:
        print("not yet:", failure, flush=True)
        return False
    finally:
        person.let_go()


def train_one_button(person, table, out):
    state = person.start_trial()
    check(state["step"] == "training", "begin did not start a training trial: %r" % brief(state))
    chosen = webtest.set_of(state, "training", table)
    us_of = table[chosen]["training"][2]
    wanted = "sit"
    us = us_of[wanted]
    check(us in webtest.KEYS, "the %s set's sit has US %s, not a touch" % (chosen, us))
    button = "back_middle"  # the instructions' button for sit
    print("training: set %s, %s paired with %s (%s)" % (chosen, button, us, wanted), flush=True)
    webtest.live_view(person.driver, out, "camera", name="participant_camera")
    webtest.live_view(person.driver, out, "outside", name="participant_outside")
    webtest.screenshot(person.driver, out, "participant", 200)
    for rounds in range(1, 5):
        for _ in range(3):
            pair(person, button, us)
        if button_alone_works(person, button, wanted):
            print("%s alone makes the dog %s after %d pairings" % (button, wanted, 3 * rounds), flush=True)
            return chosen
    raise Failure("%s alone never made the dog %s in 12 pairings with %s" % (button, wanted, us))


def watch_page(server, driver, invite, out):
    """The experimenter's watch page of this session in a window of its own, then closed."""
    here = driver.current_window_handle
    driver.switch_to.new_window("window")
    driver.get(server.url("/watch", k=server.exp_token, session=invite))
    webtest.live_view(driver, out, "outside", name="watch_outside")
    webtest.wait_for("the plots to be drawn", lambda: driver.execute_script(
        "const c = document.getElementById('plot-activity');"
        "const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;"
        "for (let i = 3; i < d.length; i += 4) if (d[i]) return true; return false;"))
    webtest.screenshot(driver, out, "watch", 200)
    driver.close()
    driver.switch_to.window(here)


def experimenter_page(server, driver, invite, out):
    driver.get(server.experimenter)
    webtest.element(driver, "sessions")
    webtest.wait_for("the invite's row on the experimenter's page", lambda: driver.execute_script(
        "return !!document.querySelector('#sessions tr[data-invite=\"%s\"]');" % invite))
    webtest.screenshot(driver, out, "experimenter", 40)


def check_report(server, invite, found, out):
    server.end(invite)
    webtest.wait_for("the session to be ended", lambda: server.session(invite)["state"] in ("ended", "finished"))
    rows = webtest.study_report(server.log_of(invite), os.path.join(out, "report"))
    for row in rows:
        print("trial:", row["phase"], row["set"], row["action"], row["us"], "success", row["success"], flush=True)
    chosen, goal = found
    check(any(r["phase"] == "finding_us" and r["set"] == chosen and r["action"] == goal and r["success"] == "1"
              for r in rows), "the report has no successful finding trial %s/%s" % (chosen, goal))
    check(sum(r["phase"] == "finding_us" for r in rows) == 6, "the report has not 6 finding trials")
    check(any(r["phase"] == "training" for r in rows), "the report has no training trial")
    check(os.path.getsize(os.path.join(out, "report", "report.md")) > 0, "empty report.md")
    _, body = server.api("GET", "/api/report")
    check(b"Finding" in body or b"finding" in body, "/api/report does not report the finding trials")


def main(args, cleanups):
    table = webtest.study_sets()
    server = webtest.start(args, cleanups)
    invite, link = server.invite("P1")
    driver = webtest.open_browser(cleanups)
    experimenter_page(server, driver, invite, args.out)
    person = webtest.Participant(server, driver, invite, link, cleanups)
    webtest.clickable(driver, "consent")
    webtest.screenshot(driver, args.out, "consent", 20)
    person.consent()
    found = find_one_us(person, table)
    for _ in range(5):
        check(person.start_trial()["step"] == "finding", "not a finding trial: %r" % brief(person.state()))
        person.click("give_up")
    train_one_button(person, table, args.out)
    watch_page(server, driver, invite, args.out)
    person.click("task")
    person.wait("the task step", lambda s: s["step"] == "task")
    person.give_up_until(lambda s: s["step"] == "done")
    check_report(server, invite, found, args.out)


if __name__ == "__main__":
    webtest.run(main)
