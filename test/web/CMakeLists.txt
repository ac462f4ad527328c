# The web study: in a real browser (Debian's headless Chromium driven by selenium, which
# bookworm installs for /usr/bin/python3 only) and over raw sockets. Each test starts its own
# klopfdog-web on a free port with its own multicast port (the session dogs' LCM) and output
# folder, and fails saying why when something it needs is missing. Label 'browser' marks the
# ones with Chromium; label 'socket' the ones without (they run under the sanitizers too).
set(KLOPFDOG_WEB_PYTHON /usr/bin/python3)

# klopfdog_web_test(NAME SCRIPT MULTICAST_PORT LABELS)
function(klopfdog_web_test name script port labels)
  add_test(NAME web.${name}
           COMMAND ${KLOPFDOG_WEB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/${name} --lcm-port ${port})
  set_tests_properties(web.${name} PROPERTIES
    LABELS "${labels}"
    TIMEOUT 180
    FIXTURES_REQUIRED multicast_route
    ENVIRONMENT "KLOPFDOG_BIN_DIR=${CMAKE_BINARY_DIR}/bin;KLOPFDOG_CONFIG_DIR=${CMAKE_SOURCE_DIR}/config;PYTHONDONTWRITEBYTECODE=1")
endfunction()

klopfdog_web_test(browser_participant test_participant.py 7761 "web;browser")
klopfdog_web_test(browser_two_participants test_two_participants.py 7762 "web;browser")
klopfdog_web_test(browser_closed_tab test_closed_tab.py 7763 "web;browser")
klopfdog_web_test(browser_wrong_token test_wrong_token.py 7764 "web;browser")
klopfdog_web_test(raw_socket_garbage test_raw_socket_garbage.py 7765 "web;socket")
klopfdog_web_test(restart test_restart.py 7766 "web;socket")
klopfdog_web_test(watch_dog test_watch_dog.py 7767 "web;socket")
klopfdog_web_test(max_sessions test_max_sessions.py 7768 "web;socket")
