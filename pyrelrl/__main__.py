"""``python -m pyrelrl``: the ``pyrelrl`` command."""

import sys

from pyrelrl.cli import main

sys.exit(main())
