#!/usr/bin/python3
"""Golden-output regression: run a case deck and compare its outputs with stored references.

  run_golden.py CASE_DIR [CASE_DIR ...] [--update] [--out DIR] [--timeout S]

A case folder holds
  deck.dat          the deck (its header states what the case checks)
  reference/        outputs produced by the code, checked by hand, committed
  tolerances.json   {"<file>": {"rtol": .., "atol": .., "columns": {..}, "keys": {..},
                                "ignore": [..]}, ...,  "cmd_args": ["--np", "2"]}
                    every key but "cmd_args" and "profiles" names an output file to
                    compare (see scripts/numdiff.py for the meaning of the entries);
                    "profiles": ["release"] limits the comparison to those build profiles
                    (other profiles skip the case, exit 77: FSI meshes follow the round-off)
The case runs as   $PAKFSI_BIN/pakfsi CASE_DIR/deck.dat --out OUT [cmd_args...]   (cwd CASE_DIR);
the environment variable PAKFSI_GOLDEN_CMD (a shell-quoted command) replaces the program, for
tests of this driver. OUT is a fresh folder under --out (default $PAKFSI_TMP, else a temporary
folder). Each listed file of OUT is compared with reference/<file> by numdiff.
--update (re)writes reference/ from the run instead of comparing: only for a deliberate
regeneration, committed on its own with the reason.
Exit 0 when every case passes (or was updated), 1 when a case fails (run failed, file missing,
numbers out of tolerance), 2 on a bad case folder or command line, 77 (the test runner's skip)
when no case failed but at least one was skipped; so the worst outcome wins: 2, 1, 77, 0.
"""

import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.dont_write_bytecode = True     # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import numdiff  # noqa: E402  (scripts/numdiff.py)

DECK_NAME = "deck.dat"
REFERENCE_DIR = "reference"
TOLERANCES_NAME = "tolerances.json"
CMD_ARGS_KEY = "cmd_args"
PROFILES_KEY = "profiles"   # optional: the build profiles whose round-off the reference is of
DEFAULT_TIMEOUT_S = 600.0
LOG_TAIL_LINES = 40
EXIT_PASS, EXIT_FAIL, EXIT_BAD_CASE, EXIT_SKIP = 0, 1, 2, 77
EXIT_CODES_BEST_FIRST = (EXIT_PASS, EXIT_SKIP, EXIT_FAIL, EXIT_BAD_CASE)


class BadCase(Exception):
    """A case folder that cannot be run (missing deck, malformed tolerances.json)."""


def load_case(case_dir):
    """Return (deck path, {file: tolerance spec}, cmd_args) of a case folder."""
    deck = os.path.join(case_dir, DECK_NAME)
    tol_path = os.path.join(case_dir, TOLERANCES_NAME)
    if not os.path.isfile(deck):
        raise BadCase(f"{case_dir}: no {DECK_NAME}")
    try:
        with open(tol_path, encoding="utf-8") as handle:
            spec = json.load(handle)
    except (OSError, json.JSONDecodeError) as err:
        raise BadCase(f"{tol_path}: {err}") from err
    if not isinstance(spec, dict):
        raise BadCase(f"{tol_path}: top level must be an object")
    cmd_args = spec.pop(CMD_ARGS_KEY, [])
    profiles = spec.pop(PROFILES_KEY, None)
    if profiles is not None and (not isinstance(profiles, list)
                                 or not all(isinstance(p, str) for p in profiles)):
        raise BadCase(f"{tol_path}: {PROFILES_KEY} must be a list of profile names")
    if not isinstance(cmd_args, list) or not all(isinstance(a, str) for a in cmd_args):
        raise BadCase(f"{tol_path}: {CMD_ARGS_KEY} must be a list of strings")
    if not spec:
        raise BadCase(f"{tol_path}: lists no output file to compare")
    for name, entry in spec.items():
        if not isinstance(entry, dict) or os.path.basename(name) != name:
            raise BadCase(f"{tol_path}: entry {name!r} must be a plain file name -> object")
    return deck, spec, cmd_args, profiles


def program_command():
    """The command that runs a deck: PAKFSI_GOLDEN_CMD, else $PAKFSI_BIN/pakfsi."""
    override = os.environ.get("PAKFSI_GOLDEN_CMD")
    if override:
        return shlex.split(override)
    bin_dir = os.environ.get("PAKFSI_BIN", os.path.join(ROOT, "bin"))
    return [os.path.join(bin_dir, "pakfsi")]


def reproducible_environment():
    """The environment of a case run: one BLAS thread, as in tests/run_tests.py, so a reference
    made with --update from a shell and its comparison under the test runner sum in the same
    order (FSI runs remesh at every step: round-off in the solid positions changes the mesh)."""
    env = dict(os.environ)
    env["OPENBLAS_NUM_THREADS"] = "1"
    return env


def run_case(case_dir, deck, cmd_args, out_dir, timeout):
    """Run the deck into out_dir; return (ok, text describing a failure)."""
    cmd = program_command() + [os.path.abspath(deck), "--out", out_dir] + cmd_args
    print(f"run_golden: running {' '.join(shlex.quote(c) for c in cmd)}", flush=True)
    log_path = os.path.join(out_dir, "run.log")
    try:
        with open(log_path, "wb") as log:
            proc = subprocess.run(cmd, cwd=case_dir, stdout=log, stderr=subprocess.STDOUT,
                                  stdin=subprocess.DEVNULL, timeout=timeout, check=False,
                                  env=reproducible_environment())
    except FileNotFoundError:
        return False, f"program not found: {cmd[0]}"
    except subprocess.TimeoutExpired:
        return False, f"run exceeded {timeout:g} s"
    if proc.returncode != 0:
        with open(log_path, encoding="utf-8", errors="replace") as handle:
            tail = "".join(handle.readlines()[-LOG_TAIL_LINES:])
        return False, f"run exited with {proc.returncode}; last lines of its log:\n{tail}"
    return True, ""


def update_reference(case_dir, files, out_dir):
    """Copy the listed outputs of a run into reference/; return the exit code."""
    ref_dir = os.path.join(case_dir, REFERENCE_DIR)
    missing = [f for f in files if not os.path.isfile(os.path.join(out_dir, f))]
    if missing:
        print(f"run_golden: FAIL {case_dir}: run wrote no {', '.join(missing)}; "
              "reference not updated")
        return EXIT_FAIL
    os.makedirs(ref_dir, exist_ok=True)
    for name in files:
        shutil.copyfile(os.path.join(out_dir, name), os.path.join(ref_dir, name))
        print(f"run_golden: updated {os.path.join(ref_dir, name)}")
    return EXIT_PASS


def compare_outputs(case_dir, spec, out_dir):
    """Compare every listed output with its reference; return the exit code."""
    failed = []
    for name, entry in spec.items():
        ref = os.path.join(case_dir, REFERENCE_DIR, name)
        out = os.path.join(out_dir, name)
        try:
            options = numdiff.options_from_dict(entry)
        except (TypeError, ValueError) as err:
            print(f"*ERROR in run_golden: {case_dir}/{TOLERANCES_NAME}: {name}: {err}")
            return EXIT_BAD_CASE
        if numdiff.report(ref, out, numdiff.compare_files(ref, out, options)) != 0:
            failed.append(name)
    if failed:
        print(f"run_golden: FAIL {case_dir}: {', '.join(failed)}")
        return EXIT_FAIL
    print(f"run_golden: PASS {case_dir} ({len(spec)} file(s))")
    return EXIT_PASS


def golden_case(case_dir, update, out_root, timeout):
    """Run one case and compare (or update) its outputs; return the exit code."""
    try:
        deck, spec, cmd_args, profiles = load_case(case_dir)
    except BadCase as err:
        print(f"*ERROR in run_golden: {err}")
        return EXIT_BAD_CASE
    profile = os.environ.get("PAKFSI_PROFILE", "release")
    if profiles is not None and profile not in profiles and not update:
        # An FSI case that remeshes every step: -O0 round-off in the solid positions gives the
        # mesh generator other input bits, hence another mesh; the reference is of its profile.
        print(f"run_golden: SKIP {case_dir}: reference made with the {', '.join(profiles)} "
              f"build, this is {profile}")
        return EXIT_SKIP
    out_dir = tempfile.mkdtemp(prefix=os.path.basename(os.path.abspath(case_dir)) + "-",
                               dir=out_root)
    ok, why = run_case(case_dir, deck, cmd_args, out_dir, timeout)
    if not ok:
        print(f"run_golden: FAIL {case_dir}: {why}")
        return EXIT_FAIL
    if update:
        return update_reference(case_dir, list(spec), out_dir)
    return compare_outputs(case_dir, spec, out_dir)


def main(argv):
    """Run every case given on the command line; return the worst exit code."""
    parser = argparse.ArgumentParser(description="Golden-output regression of pakfsi decks.")
    parser.add_argument("cases", nargs="+", metavar="CASE_DIR")
    parser.add_argument("--update", action="store_true",
                        help="rewrite reference/ from this run (deliberate regeneration)")
    parser.add_argument("--out", default=os.environ.get("PAKFSI_TMP"),
                        help="folder for the run outputs (default $PAKFSI_TMP or a temp dir)")
    parser.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S)
    args = parser.parse_args(argv)
    if args.out:
        os.makedirs(args.out, exist_ok=True)
    codes = [golden_case(case, args.update, args.out, args.timeout) for case in args.cases]
    return max(codes, key=EXIT_CODES_BEST_FIRST.index)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
