"""unittest's main for ctest: the tests of a module, optionally only those whose
name a predicate accepts, and exit status 77 (ctest's SKIP_RETURN_CODE) when
every test that ran was skipped, so a skip shows as skipped, not passed."""
import sys
import unittest


def main(module, accept=lambda name: True):
    loader = unittest.TestLoader()
    suite = unittest.TestSuite(t for t in _flatten(loader.loadTestsFromModule(module)) if accept(t.id()))
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    if not result.wasSuccessful():
        sys.exit(1)
    if result.testsRun and len(result.skipped) == result.testsRun:
        print(f"all {result.testsRun} tests skipped")
        sys.exit(77)
    sys.exit(0)


def _flatten(suite):
    for item in suite:
        if isinstance(item, unittest.TestSuite):
            yield from _flatten(item)
        else:
            yield item
