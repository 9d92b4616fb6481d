"""``python -m bookkit.grading``: see :mod:`bookkit.grading.cli`."""

import sys

from bookkit.grading.cli import main

if __name__ == "__main__":  # importing this module (e.g. pkgutil.walk_packages) runs nothing
    sys.exit(main())
