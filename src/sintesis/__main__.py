"""``python -m sintesis``: the command line, as the ``sintesis`` script runs it."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
