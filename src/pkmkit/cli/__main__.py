"""``python -m pkmkit.cli``: the same as the ``pkmkit`` command."""

import sys

from .main import main

sys.exit(main())
