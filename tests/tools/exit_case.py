"""Shared check of the tool tests in tests/tools (test_numdiff.py, test_run_golden.py): one run of a
command-line tool against its expected exit code and the text it must print. Not a test itself."""


def check_exit_case(what, code, out, expected_code, must_contain, failures):
    """Print 'ok'/'FAIL' for one run (exit code `code`, printed text `out`) against the expected
    exit code and the strings it must contain, followed by the run's text; on a mismatch append
    `what` to the list `failures`. Returns True when the case passed."""
    missing = [s for s in must_contain if s not in out]
    ok = code == expected_code and not missing
    print(f"{'ok  ' if ok else 'FAIL'} {what}: expected exit {expected_code}"
          + (f" and {list(must_contain)}" if must_contain else "")
          + f", measured exit {code}" + (f", missing {missing}" if missing else ""))
    print("     | " + out.strip().replace("\n", "\n     | "))
    if not ok:
        failures.append(what)
    return ok
