#!/usr/bin/env python3
"""klopfdog experiment --resume: a study killed (SIGKILL) once its progress file
holds a subject and resumed gives the trials.csv of a run without interruption, byte
for byte, without running again the subjects it had finished. Also: --resume with
other options is refused (exit 2, naming the file), a half-written last line and a
subject half written are ignored (that subject is run again), the progress log is
written when stderr is no terminal (and not on a terminal, where the bar is drawn),
and a run without --resume replaces the file.

Usage: resume.py KLOPFDOG"""
import os
import pty
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

KLOPFDOG = sys.argv[1]
STUDY = {"--subjects": "4", "--seed": "11", "--phases": "finding"}
ALL = {0, 1, 2, 3}


def fail(message):
    print("study.resume: " + message)
    sys.exit(1)


def command(out, extra):
    """The study's command line; an option in `extra` replaces the study's own."""
    options = dict(STUDY)
    rest = list(extra)
    for name in STUDY:
        if name in rest:
            at = rest.index(name)
            options[name] = rest[at + 1]
            del rest[at:at + 2]
    return [KLOPFDOG, "experiment", *[word for pair in options.items() for word in pair], "--out", out, *rest]


def run(out, *extra, expect=0):
    """klopfdog experiment into `out`, stderr a pipe (no terminal): (stdout, stderr)."""
    done = subprocess.run(command(out, extra), capture_output=True, text=True)
    if done.returncode != expect:
        fail(f"{' '.join(extra)} into {out}: exit {done.returncode}, expected {expect}\n{done.stdout}{done.stderr}")
    return done.stdout, done.stderr


def read(path):
    with open(path, "rb") as f:
        return f.read()


def journal_done(path):
    """The subjects the progress file says are finished, in its order."""
    return [int(line.split()[1]) for line in read(path).decode().splitlines() if line.startswith("done ")]


def ran_after_last_start(out):
    """The subjects progress.log says the last run (fresh or resumed) finished."""
    lines = read(os.path.join(out, "progress.log")).decode().splitlines()
    starts = [i for i, line in enumerate(lines) if " started: " in line or " resumed" in line]
    if not starts:
        fail(f"{out}/progress.log says no run started:\n" + "\n".join(lines))
    ran = [int(m.group(1)) for line in lines[starts[-1] + 1:] if (m := re.search(r" subject (\d+) done: ", line))]
    if len(ran) != len(set(ran)):
        fail(f"{out}/progress.log has a subject twice: {ran}")
    return set(ran)


def check_finished(out, reference, kept, what):
    """trials.csv equals the reference, only the subjects not kept ran, no progress file is left."""
    if read(os.path.join(out, "trials.csv")) != read(os.path.join(reference, "trials.csv")):
        fail(f"{what}: trials.csv differs from the run without interruption")
    ran = ran_after_last_start(out)
    if ran != ALL - set(kept):
        fail(f"{what}: ran subjects {sorted(ran)}, expected {sorted(ALL - set(kept))} (kept {sorted(kept)})")
    for leftover in ("trials.csv.partial", "trials.csv.tmp"):
        if os.path.exists(os.path.join(out, leftover)):
            fail(f"{what}: {leftover} left behind")


def reference_run(work):
    """Without interruption, two workers: the trials every other run must give."""
    out = os.path.join(work, "reference")
    run(out, "--jobs", "2")
    ran = ran_after_last_start(out)
    if ran != ALL:
        fail(f"progress.log of a run without a terminal lists subjects {sorted(ran)}, not all four")
    lines = read(os.path.join(out, "progress.log")).decode().splitlines()
    if not re.search(r" 4/4 subjects, \d+ s elapsed, \d+ subjects/hour", lines[-1]):
        fail("progress.log's last line is not done/total, elapsed, subjects per hour: " + lines[-1])
    check_finished(out, out, [], "the run without interruption")
    return out


def killed_run(out, extra=(), kept_before=0):
    """One worker, SIGKILL once the progress file holds more finished subjects than
    `kept_before`; the subjects it holds then."""
    journal = os.path.join(out, "trials.csv.partial")
    child = subprocess.Popen(command(out, ["--jobs", "1", *extra]), stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
    while not (os.path.exists(journal) and len(journal_done(journal)) > kept_before):
        if child.poll() is not None:
            fail(f"the run ended (exit {child.returncode}) before its progress file held another subject")
        time.sleep(0.01)
    # The workers stopped first: left alone they would end soon anyway (writing to a
    # closed pipe), stopped only their death with the parent can end them.
    for worker in living_in_group(child.pid):
        if worker != child.pid:
            os.kill(worker, signal.SIGSTOP)
    os.kill(child.pid, signal.SIGKILL)
    child.wait()
    if os.path.exists(os.path.join(out, "trials.csv")):
        fail("the run finished before it was killed: nothing left to resume")
    wait_for_workers(child.pid)
    kept = journal_done(journal)
    if not kept_before < len(kept) < 4:
        fail(f"the killed run kept subjects {kept}")
    return kept


def living_in_group(group):
    """Processes of the process group not yet dead (a zombie waits only to be reaped)."""
    living = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == group and fields[0] != "Z":
            living.append(int(pid))
    return living


def wait_for_workers(group):
    """The workers die with their parent (else they would race the resumed run)."""
    for _ in range(300):
        if not living_in_group(group):
            return
        time.sleep(0.1)
    fail(f"the workers outlived their killed parent: {living_in_group(group)}")


def copy(killed, work, name):
    out = os.path.join(work, name)
    shutil.copytree(killed, out)
    return out, os.path.join(out, "trials.csv.partial")


def check_refusals(killed, work):
    """Other options than the progress file's: exit 2, the file named, nothing changed."""
    out, journal = copy(killed, work, "refused")
    before = read(journal)
    for other in (["--seed", "12"], ["--subjects", "5"], ["--phases", "both"], ["--set", "natural"],
                  ["--param", "think_mean_s=2"], ["--shard", "1/2"]):
        _, err = run(out, "--resume", *other, expect=2)
        if journal not in err or "other options" not in err:
            fail(f"--resume {' '.join(other)}: the refusal does not name {journal}: {err}")
        if read(journal) != before or os.path.exists(os.path.join(out, "trials.csv")):
            fail(f"--resume {' '.join(other)} was refused but changed the folder")
    header, rest = before.split(b"\n", 1)
    with open(journal, "wb") as f:  # as if written by another klopfdog
        f.write(re.sub(rb"\tversion=[^\t]*", b"\tversion=0.0.0-other", header) + b"\n" + rest)
    _, err = run(out, "--resume", expect=2)
    if "version=0.0.0-other there" not in err:
        fail("a progress file of another version is not refused for its version: " + err)


def check_cut_short(killed, kept, work, reference):
    """A half-written last line is ignored, and cut off before more is appended (a
    resumed run killed in turn keeps what it added); a subject without its done line
    is run again."""
    out, journal = copy(killed, work, "truncated")
    lines = read(journal).split(b"\n")
    with open(journal, "ab") as f:
        f.write(lines[1][: len(lines[1]) // 2])  # a row cut short, no newline
    kept_twice = killed_run(out, ["--resume"], len(kept))
    if kept_twice[: len(kept)] != kept:
        fail(f"resumed and killed again, the progress file lost subjects: {kept} then {kept_twice}")
    run(out, "--resume", "--shard", "1/1")
    check_finished(out, reference, kept_twice, "a half-written last line, resumed, killed and resumed")

    out, journal = copy(killed, work, "half")
    text = read(journal)
    last_done = text.rstrip(b"\n").rsplit(b"\n", 1)
    with open(journal, "wb") as f:
        f.write(last_done[0] + b"\n" + lines[1][:10])  # its rows without "done": half done
    run(out, "--resume", "--shard", "1/1")
    check_finished(out, reference, kept[:-1], "a subject without its done line")


def check_terminal(work, reference):
    """stderr a terminal: the progress bar is drawn there and no progress.log is written."""
    out = os.path.join(work, "terminal")
    master, slave = pty.openpty()
    child = subprocess.Popen(command(out, ["--shard", "1/1"]), stdin=subprocess.DEVNULL,
                             stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    seen = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # EIO: the child has closed the terminal
            break
        if not chunk:
            break
        seen += chunk
    os.close(master)
    if child.wait() != 0:
        fail(f"on a terminal: exit {child.returncode}: {seen.decode(errors='replace')}")
    if b"klopfdog experiment: subjects [" not in seen or b"4/4" not in seen:
        fail("on a terminal, no progress bar: " + seen.decode(errors="replace"))
    if os.path.exists(os.path.join(out, "progress.log")):
        fail("on a terminal, progress.log was written")
    if read(os.path.join(out, "trials.csv")) != read(os.path.join(reference, "trials.csv")):
        fail("on a terminal: trials.csv differs")


def main():
    work = tempfile.mkdtemp()
    try:
        reference = reference_run(work)
        check_terminal(work, reference)
        killed = os.path.join(work, "killed")
        kept = killed_run(killed)
        check_refusals(killed, work)
        check_cut_short(killed, kept, work, reference)

        out, _ = copy(killed, work, "replaced")
        run(out, "--shard", "1/1")  # no --resume: the progress file is replaced, every subject runs
        check_finished(out, reference, [], "a run without --resume over a progress file")

        stdout, _ = run(killed, "--resume", "--jobs", "2")
        expected = f"{len(kept)}/4 subjects done, running {4 - len(kept)}"
        if expected not in stdout:
            fail(f"the resumed run does not say '{expected}': {stdout}")
        check_finished(killed, reference, kept, "the resumed run")
        for f in ("report.md", "figures.json"):
            if read(os.path.join(killed, f)) != read(os.path.join(reference, f)):
                fail(f"the resumed run's {f} differs")
        print(f"study.resume: ok (killed after subjects {kept}, resumed the others)")
    finally:
        shutil.rmtree(work)


main()
