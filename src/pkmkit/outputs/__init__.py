"""What pkmkit shows: tables, workspace maps, figures, the report and the Meshcat viewer.

Nothing in the computing layers imports this package. Matplotlib and meshcat are
imported where they are used.
"""
