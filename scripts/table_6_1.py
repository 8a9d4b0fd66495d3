"""Print the analog of Table 6.1 next to the numbers printed in the chapter.

Usage: python scripts/table_6_1.py
"""

from __future__ import annotations

import pkmkit
from pkmkit.outputs.tables import stiffness_table

# Table 6.1 as printed (Kx, Ky, Kz in N/m; Kθx, Kθy, Kθz in N·m/rad), rigid links row.
PRINTED_RIGID = (7724.76, 7724.76, 21045.4, 37.8818, 37.8818, 43.0695)


def main() -> None:
    table = stiffness_table(pkmkit.load_design("rus6"))
    ours = table.diagonals[-1]
    print(f"{'axis':>5} {'printed':>10} {'pkmkit':>12} {'ratio':>8}")
    for axis, printed, value in zip(table.axes, PRINTED_RIGID, ours):
        print(f"{axis:>5} {printed:>10.6g} {value:>12.6g} {printed / value:>8.5f}")


if __name__ == "__main__":
    main()
