"""Bundled design files of pkmkit (installed as the package ``pkmkit.models``)."""
