"""``python -m bookkit.grading``: see :mod:`bookkit.grading.cli`."""

import sys

from bookkit.grading.cli import main

sys.exit(main())
