#!/usr/bin/python3
"""fake_pakfsi: a stand-in for bin/pakfsi in the tests of scripts/critical_pressure and sweep.

  fake_pakfsi.py DECK --out DIR [--quiet] [--np N] [--restart] [--set NAME=VALUE ...]

Writes DIR/summary.json {"complete": true, "passed": P >= THRESHOLD, "parameters": {...},
"restarted": bool} with P and THRESHOLD (default 3.7) from --set, and appends one line per call
to DIR/calls.txt ('P=<value> restart=<0|1>'). Other --set switches: UNDECIDED=1 leaves "passed"
out (an undecided run), CRASH=1 exits 3 with an *ERROR line, SLEEP=S sleeps S seconds first,
INTERRUPT=V: at P = V a call without --restart writes DIR/checkpoint.bin and kills itself
(SIGTERM: a run stopped from outside); --restart without DIR/checkpoint.bin exits 2.
A missing DECK or --out exits 2. Not a test itself.
"""

import json
import os
import signal
import sys
import time

DEFAULT_THRESHOLD = 3.7
EXIT_BAD_INPUT, EXIT_NUMERICAL = 2, 3


def main(argv):
    """Parse the pakfsi-like command line, write summary.json; return the exit code."""
    deck, out, settings, restart = None, None, {}, False
    i = 0
    while i < len(argv):
        arg = argv[i]
        if arg in ("--out", "--np", "--set"):
            if i + 1 >= len(argv):
                print(f"*ERROR in fake_pakfsi: {arg} needs a value", file=sys.stderr)
                return EXIT_BAD_INPUT
            if arg == "--out":
                out = argv[i + 1]
            elif arg == "--set":
                name, _, value = argv[i + 1].partition("=")
                settings[name] = value
            i += 2
            continue
        if arg == "--restart":
            restart = True
        elif arg != "--quiet":
            deck = arg
        i += 1
    if deck is None or out is None or not os.path.isfile(deck):
        print("*ERROR in fake_pakfsi: usage: fake_pakfsi.py DECK --out DIR", file=sys.stderr)
        return EXIT_BAD_INPUT
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "calls.txt"), "a", encoding="utf-8") as handle:
        handle.write(f"P={settings.get('P')} restart={int(restart)}\n")
    checkpoint = os.path.join(out, "checkpoint.bin")
    if restart and not os.path.isfile(checkpoint):
        print(f"*ERROR in fake_pakfsi: --restart: no {checkpoint}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not restart and settings.get("INTERRUPT") == settings.get("P"):
        with open(checkpoint, "w", encoding="utf-8") as handle:
            handle.write("step 7\n")
        os.kill(os.getpid(), signal.SIGTERM)
    time.sleep(float(settings.get("SLEEP", "0")))
    if settings.get("CRASH") == "1":
        print("*ERROR in fake_pakfsi: Newton failed at step 3 (a crash on purpose)",
              file=sys.stderr)
        return EXIT_NUMERICAL
    summary = {"complete": True, "parameters": settings, "restarted": restart}
    if settings.get("UNDECIDED") != "1":
        summary["passed"] = float(settings["P"]) >= float(settings.get("THRESHOLD",
                                                                       DEFAULT_THRESHOLD))
    with open(os.path.join(out, "summary.json"), "w", encoding="utf-8") as handle:
        json.dump(summary, handle)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
