"""Shared check lines and verdict of the script tests in tests/scripts (test_critical_pressure.py,
test_sweep.py, test_deck_parameters.py). Not a test itself."""


class ScriptChecks:
    """The failed checks of one test; each check prints one 'ok'/'FAIL' line."""

    def __init__(self):
        self.failures = []

    def check(self, condition, label, detail=""):
        """Print one check and count it."""
        print(f"  {'ok  ' if condition else 'FAIL'} {label}" + (f": {detail}" if detail else ""))
        if not condition:
            self.failures.append(label)

    def verdict(self):
        """Print the number of failed checks and PASS/FAIL; return the exit code (0 all passed)."""
        print(f"{len(self.failures)} failed check(s)" if self.failures else "all checks passed")
        print("FAIL" if self.failures else "PASS")
        return 1 if self.failures else 0
