"""Shared checks of the deck-dump tests in tests/deck (test_deck_good.sh, test_deck_solids.sh):
one printed line per check and a failure count. Not a test itself."""
import sys


class DumpChecks:
    """Counts the failed checks of one test; each check prints its reference and measured value."""

    def __init__(self, rtol):
        """rtol: default relative tolerance of check_number [-]."""
        self.rtol = rtol
        self.failures = 0

    def count(self, ok):
        """Count one check outcome (False is a failure); return ok."""
        self.failures += not ok
        return ok

    def check(self, what, measured, reference):
        """Exact equality of a dumped value (string, tuple, count) with its reference."""
        ok = measured == reference
        print(f"check {what}: reference {reference!r}, measured {measured!r}: "
              f"{'ok' if ok else 'FAIL'}")
        return self.count(ok)

    def check_number(self, what, measured, reference, rtol=None):
        """|measured - reference| <= rtol |reference| (rtol: the default unless given)."""
        rtol = self.rtol if rtol is None else rtol
        ok = abs(measured - reference) <= rtol * abs(reference) + 1e-300
        print(f"check {what}: reference {reference:.10g}, measured {measured:.10g}, rtol {rtol}: "
              f"{'ok' if ok else 'FAIL'}")
        return self.count(ok)

    def finish(self):
        """Print the verdict and exit: 0 when every check passed, else 1."""
        print("PASS" if self.failures == 0 else f"FAIL: {self.failures} checks failed")
        sys.exit(1 if self.failures else 0)
