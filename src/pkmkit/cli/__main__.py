"""``python -m pkmkit.cli``: the same as the ``pkmkit`` command."""

import sys

from .parser import main

sys.exit(main())
