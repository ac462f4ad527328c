"""Two participants at once, in two windows of one browser: what one presses shows in its own
session's state and page only, never in the other's."""

import time

import webtest
from webtest import brief, check


def held_parts(state):
    return sorted(name for name, on in state["held"].items() if on)


def press_in_one(pressing, other, part):
    """Holds a part in one window; the other session's states meanwhile hold nothing."""
    seen_before = other.watch.state_count()
    pressing.hold(part)
    state = pressing.wait("%s held in its own session" % part, lambda s: s["held"][part])
    check(held_parts(state) == [part], "its own session holds %r, not just %s" % (held_parts(state), part))
    webtest.wait_for("its page to show %s held" % part,
                     lambda: pressing.page_text("held") == part.replace("_", " "))
    time.sleep(1.0)  # a second of the other session's states, pressed or not, to look at
    meanwhile = other.watch.since(seen_before)
    check(len(meanwhile) >= 5, "the other session sent only %d states in that second" % len(meanwhile))
    crossed = [brief(s) for s in meanwhile if any(s["held"].values())]
    check(not crossed, "a press of %s showed in the other session: %r" % (part, crossed[:2]))
    other.focus()
    check(other.page_text("held") == "nothing", "the other page shows %r held" % other.page_text("held"))
    pressing.let_go()
    pressing.wait("%s let go" % part, lambda s: not any(s["held"].values()))


def main(args, cleanups):
    server = webtest.start(args, cleanups)
    first_invite, first_link = server.invite("A")
    second_invite, second_link = server.invite("B")
    driver = webtest.open_browser(cleanups)
    first = webtest.Participant(server, driver, first_invite, first_link, cleanups)
    driver.switch_to.new_window("window")
    second = webtest.Participant(server, driver, second_invite, second_link, cleanups)
    for person in (first, second):
        person.consent()
        check(person.start_trial()["step"] == "finding", "not a finding trial: %r" % brief(person.state()))
    check(first.state()["dog"] != second.state()["dog"], "both sessions drive the dog %s" % first.state()["dog"])
    press_in_one(first, second, "head")
    press_in_one(second, first, "chin")
    press_in_one(first, second, "back_rear")
    for invite in (first_invite, second_invite):
        check(server.session(invite)["connected"], "session %s shows not connected" % invite)
    webtest.screenshot(driver, args.out, "second_participant", 100)


if __name__ == "__main__":
    webtest.run(main)
