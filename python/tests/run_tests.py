"""ctest entry point: runs the package's unittests; exit 77 (ctest: skipped)
when pandas is missing, with the package to install."""

import os
import sys
import unittest

try:
    import pandas  # noqa: F401
except ImportError:
    print("skipped: pandas is missing (Debian: apt-get install python3-pandas; tools/bootstrap installs it)")
    sys.exit(77)

suite = unittest.defaultTestLoader.discover(os.path.dirname(os.path.abspath(__file__)), pattern="test_*.py")
result = unittest.TextTestRunner(verbosity=2).run(suite)
sys.exit(0 if result.wasSuccessful() else 1)
