"""Ctrl-C: SIGINT stops a run, a scan or a comparison through the CLI's cancellation; the partial
result comes back flagged, and Python's own Ctrl-C works again afterwards."""
import signal
import time

import pytest

from conftest import python_child

# A child that starts a run far too long to finish, says so, and reports what Ctrl-C gave it.
RUN = """
import sys, time, vgas
print("started", flush=True)
try:
    vgas.run(vgas.Scene(overrides={"run.cycles": 10**7, "run.transient": 0}))
    print("finished")
except vgas.Interrupted as e:
    r = e.result
    print("interrupted", r.complete, r.messages.get("interrupted"), r.cost.events > 0, r["T_total"].value > 0, flush=True)
try:  # Python's handler is back: the next Ctrl-C is a plain KeyboardInterrupt
    print("sleeping", flush=True)
    time.sleep(60)
except KeyboardInterrupt as e:
    print("keyboard interrupt", type(e).__name__, flush=True)
"""


def wait_for(child, line):
    got = child.stdout.readline().strip()
    assert got == line, (got, child.stderr.read() if got == "" else "")


def test_sigint_stops_a_run_with_a_partial_result_flagged():
    child = python_child(RUN)
    wait_for(child, "started")
    time.sleep(1.5)  # into the measured cycles
    child.send_signal(signal.SIGINT)
    out = child.stdout.readline().split(maxsplit=1)
    assert out[0] == "interrupted", out
    assert out[1].strip() == "False stopped by SIGINT or SIGTERM; what was measured until then is kept True True"
    wait_for(child, "sleeping")
    time.sleep(0.3)
    child.send_signal(signal.SIGINT)
    wait_for(child, "keyboard interrupt KeyboardInterrupt")
    assert child.wait(timeout=30) == 0


def test_an_uncaught_interrupt_ends_the_script_as_ctrl_c_does():
    child = python_child("import vgas; print('started', flush=True); vgas.run(vgas.Scene(overrides={'run.cycles': 10**7}))")
    wait_for(child, "started")
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    code = child.wait(timeout=30)
    err = child.stderr.read()
    assert "vgas.errors.Interrupted: the particles run was interrupted by SIGINT or SIGTERM" in err
    assert code in (-signal.SIGINT, 128 + signal.SIGINT, 1), code
