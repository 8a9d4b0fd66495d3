"""The ``pkmkit`` command line: the parser (:mod:`~pkmkit.cli.parser`) and the commands
(:mod:`~pkmkit.cli.commands`)."""

from .parser import main

__all__ = ["main"]
