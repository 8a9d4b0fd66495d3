"""Spatial quantities: poses, rotations, axis orders, and moving K and C to another
reference point."""
