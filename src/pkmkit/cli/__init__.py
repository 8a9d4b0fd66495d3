"""The ``pkmkit`` command line: the parser (:mod:`~pkmkit.cli.main`) and the commands
(:mod:`~pkmkit.cli.commands`)."""

from .main import main

__all__ = ["main"]
