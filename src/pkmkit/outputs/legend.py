"""The HTML overlay that makes a 3-D page explain itself: a title (machine and pose), a
legend of colours, and notes on what the drawn quantities mean and their scale."""

from __future__ import annotations

import html

__all__ = ["legend_html", "with_overlay"]


def _css(rgb) -> str:
    return "#" + "".join(f"{round(255 * c):02x}" for c in rgb[:3])


def legend_html(title: str, entries: list[tuple[tuple, str]], notes: list[str]) -> str:
    """A fixed box in the top-left corner: ``title``, one small swatch per entry
    (colour as RGB in 0…1, label), and the ``notes``."""
    rows = "".join(
        f'<div><span style="display:inline-block;width:9px;height:9px;margin-right:6px;'
        f'background:{_css(colour)}"></span>{html.escape(label)}</div>'
        for colour, label in entries
    )
    text = "".join(f'<div style="margin-top:4px">{html.escape(note)}</div>' for note in notes)
    return (
        '<div id="pkmkit-legend" style="position:fixed;top:8px;left:8px;max-width:340px;'
        "font:12px/1.35 sans-serif;color:#222;background:rgba(255,255,255,0.85);"
        'padding:6px 9px;border-radius:4px">'
        f'<div style="font-weight:bold;margin-bottom:3px">{html.escape(title)}</div>'
        f"{rows}{text}</div>"
    )


def with_overlay(page: str, overlay: str, title: str | None = None) -> str:
    """``page`` (a self-contained HTML document) with ``overlay`` at the end of its body
    and, given ``title``, that document title instead of meshcat's."""
    if title is not None:
        page = page.replace("<title>MeshCat</title>", f"<title>{html.escape(title)}</title>", 1)
    at = page.rfind("</body>")
    return page + overlay if at < 0 else page[:at] + overlay + page[at:]
