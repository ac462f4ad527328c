"""Without the right token nothing is served: pages, assets, the API and both sockets answer
403 (a participant's token opens no experimenter's door), no path leaves the served set, and a
socket from another origin is refused. The right tokens, for contrast, open everything."""

import re
import urllib.parse

import webtest
from webtest import check

WRONG = "0123456789abcdef0123456789abcdef"


def status(server, path):
    code, _, body = webtest.request("GET", server.base + path)
    return code, body


def refused(server, path):
    code, body = status(server, path)
    check(code == 403, "GET %s answered %d, not 403: %r" % (path, code, body[:200]))


def socket_refused(server, path, origin=None):
    raw = webtest.RawSocket(server.base, path, origin)
    if raw.status == 101:
        raw.close()
    check(raw.status == 403, "the socket %s (Origin %s) answered %d, not 403" % (path, origin or "ours", raw.status))


def pages_and_assets(server, invite):
    for path in ("/participant?k=" + WRONG, "/participant", "/participant?k=" + server.exp_token[:-1],
                 "/experimenter?k=" + WRONG, "/experimenter?k=" + invite, "/experimenter",
                 "/watch?k=" + invite + "&session=" + invite, "/watch?k=" + WRONG + "&session=" + invite,
                 "/static/style.css", "/static/style.css?k=" + WRONG, "/static/participant.js?k=" + WRONG,
                 "/api/sessions?k=" + WRONG, "/api/sessions?k=" + invite, "/api/report?k=" + invite,
                 "/api/logs?k=" + invite, "/api/export?k=" + invite + "&invite=" + invite):
        refused(server, path)
    for method, path in (("POST", "/api/invite?k=" + invite + "&label=x"), ("POST", "/api/end?k=" + WRONG +
                         "&invite=" + invite), ("POST", "/api/delete?k=" + invite + "&invite=" + invite)):
        code, _, body = webtest.request(method, server.base + path)
        check(code == 403, "%s %s answered %d, not 403" % (method, path, code))
    # Nothing outside the served set, with a good token or not.
    for path in ("/static/../CMakeLists.txt?k=" + invite, "/static/%2e%2e/webtest.py?k=" + invite,
                 "/static/..%2f..%2fCMakeLists.txt?k=" + invite, "/static/invites.json?k=" + invite,
                 "/sessions/" + invite + ".lcmlog?k=" + server.exp_token, "/static/?k=" + invite):
        code, body = status(server, path)
        check(code in (400, 403, 404), "GET %s answered %d: %r" % (path, code, body[:200]))


def sockets(server, invite):
    socket_refused(server, "/ws/participant?k=" + WRONG)
    socket_refused(server, "/ws/participant?k=" + server.exp_token)
    socket_refused(server, "/ws/participant")
    socket_refused(server, "/ws/watch?k=" + invite + "&session=" + invite)
    socket_refused(server, "/ws/watch?k=" + WRONG + "&session=" + invite)
    socket_refused(server, "/ws/participant?k=" + invite, origin="http://evil.example")
    good = webtest.RawSocket(server.base, "/ws/participant?k=" + invite)
    check(good.status == 101, "the invite's own socket was refused: %d" % good.status)
    good.wait_state("a state on the invite's own socket", lambda s: s["step"] == "consent")
    good.close()


def in_the_browser(server, invite, link, out):
    driver = webtest.browser()
    try:
        driver.get(server.base + "/participant?k=" + WRONG)
        check(not driver.find_elements("id", "consent"), "a wrong token got the participant's page")
        webtest.screenshot(driver, out, "wrong_token", 2)
        driver.get(server.base + "/")
        check("experimenter" in driver.find_element("tag name", "body").text,
              "/ does not say to ask the experimenter for a link")
        driver.get(link)
        webtest.clickable(driver, "consent")
        loaded = driver.execute_script(
            "return typeof KD === 'object' && document.styleSheets.length > 0 && "
            "document.styleSheets[0].cssRules.length > 0;")
        check(loaded, "the participant's page with its token did not load its style sheet and scripts")
    finally:
        driver.quit()


def assets_carry_the_token(server, path, token):
    """A page runs no inline script (the policy allows this origin's scripts only) and asks for
    its style sheet and scripts with its own token, which the server filled in."""
    code, headers, body = webtest.request("GET", server.base + path)
    check(code == 200, "GET %s answered %d" % (path, code))
    policy = {k.lower(): v for k, v in headers.items()}.get("content-security-policy", "")
    check("script-src 'self'" in policy and "unsafe-inline" not in policy and "sha256" not in policy,
          "%s: the policy %r should allow this origin's scripts and nothing else" % (path, policy))
    text = body.decode()
    inline = re.findall(r"<script(?![^>]*\bsrc=)[^>]*>", text)
    check(not inline, "%s has inline scripts: %r" % (path, inline))
    assets = re.findall(r'(?:src|href)="(/static/[^"]*)"', text)
    check(len(assets) >= 3, "%s names %d assets, not its style sheet and two scripts" % (path, len(assets)))
    for asset in assets:
        check(asset.endswith("?k=" + token), "%s asks for %s without its own token" % (path, asset))
    check("{{" not in text, "%s still has an unfilled slot" % path)


def main(args, cleanups):
    server = webtest.start(args, cleanups)
    invite, link = server.invite("token check")
    code, body = status(server, "/")
    check(code == 200 and b"experimenter" in body, "/ answered %d: %r" % (code, body[:200]))
    pages_and_assets(server, invite)
    for path in ("/static/style.css?k=" + invite, "/static/dog.js?k=" + server.exp_token):
        code, _ = status(server, path)
        check(code == 200, "GET %s with its right token answered %d" % (path, code))
    for path, token in (("/participant?k=" + invite, invite), ("/experimenter?k=" + server.exp_token, server.exp_token),
                        ("/watch?" + urllib.parse.urlencode({"k": server.exp_token, "session": invite}),
                         server.exp_token)):
        assets_carry_the_token(server, path, token)
    sockets(server, invite)
    in_the_browser(server, invite, link, args.out)


if __name__ == "__main__":
    webtest.run(main)
