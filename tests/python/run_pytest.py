"""The module's tests under ctest: pytest on this folder, exit 77 (skip)
where pytest or the module's build is missing."""

import importlib.util
import os
import sys

SKIP = 77

if importlib.util.find_spec("pytest") is None:
    print("python tests: skipped, no pytest (apt-get install python3-pytest)")
    sys.exit(SKIP)
import pytest  # noqa: E402

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", os.path.dirname(os.path.abspath(__file__)),
                      *sys.argv[1:]]))
