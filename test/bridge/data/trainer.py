"""Scripted trainer hands for record_session.sh: back_front, then chin 0.2 s later, four times."""
import sys
import time

import lcm

sys.path.insert(0, sys.argv[2])
from klopfdog import lcmt_trainer_command  # noqa: E402


def send(link, kind, sensor, note):
    m = lcmt_trainer_command()
    m.utime = int(time.monotonic() * 1e6)
    m.schema_version = lcmt_trainer_command.SCHEMA_VERSION
    m.kind = kind
    m.sensor = sensor
    m.ball_position = [0.0, 0.0, 0.0]
    m.note = note
    link.publish("TRAINER_COMMAND", m.encode())


link = lcm.LCM(sys.argv[1])
for pairing in range(4):
    send(link, lcmt_trainer_command.KIND_PRESS, "back_front", "pairing %d" % pairing)
    time.sleep(0.2)
    send(link, lcmt_trainer_command.KIND_PRESS, "chin", "")
    time.sleep(0.3)
    send(link, lcmt_trainer_command.KIND_RELEASE, "back_front", "")
    send(link, lcmt_trainer_command.KIND_RELEASE, "chin", "")
    time.sleep(0.5)
