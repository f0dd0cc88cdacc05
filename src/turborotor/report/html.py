"""The pieces of the page: escaped text, tables, embedded figures, sections, the page.

Everything the page shows is inside the one file: static figures are PNG data URIs,
interactive figures are plotly divs drawn by the plotly.js bundled once in the page,
tables are HTML, and each table's numbers can be saved as CSV from a data URI. The
page loads nothing from anywhere (no fonts, scripts, styles or images by address).
"""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "Section",
    "figure_from_matplotlib",
    "figure_from_png",
    "interactive_figure",
    "note",
    "page",
    "paragraph",
    "table",
]

_DPI = 110

_STYLE = """
body { font-family: system-ui, sans-serif; margin: 0; color: #222; background: #fafafa; }
header { background: #23395d; color: #fff; padding: 1em 2em; }
header h1 { margin: 0 0 0.3em 0; font-size: 1.5em; }
nav { padding: 0.5em 2em; background: #e8ecf3; position: sticky; top: 0; z-index: 10; }
nav a { margin-right: 1.2em; color: #23395d; text-decoration: none; font-size: 0.95em; }
main { padding: 0 2em 3em 2em; max-width: 1300px; }
section { margin-top: 1.5em; padding: 0.5em 1.2em 1em 1.2em; background: #fff;
  border: 1px solid #dde; border-radius: 6px; }
section h2 { color: #23395d; border-bottom: 2px solid #23395d; padding-bottom: 0.2em; }
section.absent h2 { color: #888; border-color: #bbb; }
figure { display: inline-block; vertical-align: top; margin: 0.5em 1em 1em 0;
  max-width: calc(50% - 1.2em); }
figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 0.85em; color: #555; max-width: 60em; }
figure.interactive { display: block; max-width: none; }
table { border-collapse: collapse; margin: 0.5em 0 1em 0; font-size: 0.85em; }
th, td { border: 1px solid #ccd; padding: 0.2em 0.6em; text-align: right; }
th { background: #eef1f7; }
td.text, th.text { text-align: left; }
caption { caption-side: top; text-align: left; font-weight: 600; padding-bottom: 0.3em; }
p.note { color: #666; font-style: italic; }
a.csv { font-size: 0.8em; margin-left: 0.5em; }
"""


def escape(text: object) -> str:
    """``text`` as HTML (``&``, ``<``, ``>`` and quotes escaped)."""
    return html.escape(str(text), quote=True)


@dataclass(frozen=True, slots=True, kw_only=True)
class Section:
    """One section of the page.

    Parameters
    ----------
    key : str
        The HTML id (also the link in the navigation bar).
    title : str
        Heading.
    body : str
        HTML of its content (built with the functions of this module).
    present : bool
        False where its results were not in the folder: the section says "not run".
    """

    key: str
    title: str
    body: str
    present: bool = True

    def render(self) -> str:
        cls = "" if self.present else ' class="absent"'
        return (
            f'<section id="{escape(self.key)}" data-section="{escape(self.key)}"{cls}>'
            f"<h2>{escape(self.title)}</h2>{self.body}</section>"
        )


def paragraph(text: str) -> str:
    return f"<p>{escape(text)}</p>"


def note(text: str) -> str:
    return f'<p class="note">{escape(text)}</p>'


def _cell(value: object, digits: int) -> tuple[str, str]:
    """(text, class) of one table cell; numbers right-aligned, NaN as a dash."""
    if isinstance(value, bool):
        return ("yes" if value else "no"), "text"
    if isinstance(value, int):
        return f"{value:d}", ""
    if isinstance(value, float):
        if value != value:  # NaN: nothing to show
            return "-", ""
        return f"{value:,.{digits}f}", ""
    return str(value), "text"


def _csv(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    lines = [",".join(f'"{h}"' for h in header)]
    for row in rows:
        lines.append(",".join(f'"{v}"' if isinstance(v, str) else repr(v) for v in row))
    data = base64.b64encode("\n".join(lines).encode()).decode()
    return f"data:text/csv;base64,{data}"


def table(
    header: Sequence[str],
    rows: Sequence[Sequence[object]],
    *,
    caption: str = "",
    digits: Sequence[int] | int = 3,
    name: str = "table",
) -> str:
    """An HTML table with a link that saves its numbers (full precision) as CSV.

    Parameters
    ----------
    header : sequence of str
        Column headings, units included ("flow, l/min").
    rows : sequence of rows
        Cells: str (left-aligned), int, float (NaN shown as "-") or bool (yes/no).
    caption : str
        Title above the table.
    digits : int or sequence of int
        Decimals of the float cells, per column or for all.
    name : str
        File name of the CSV (without ``.csv``).
    """
    per_column = [digits] * len(header) if isinstance(digits, int) else list(digits)
    head = "".join(f"<th>{escape(h)}</th>" for h in header)
    body = []
    for row in rows:
        cells = []
        for value, d in zip(row, per_column, strict=True):
            text, cls = _cell(value, d)
            cells.append(f'<td class="{cls}">{escape(text)}</td>' if cls else f"<td>{text}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    link = f'<a class="csv" download="{escape(name)}.csv" href="{_csv(header, rows)}">CSV</a>'
    cap = f"<caption>{escape(caption)}{link}</caption>"
    return f'<table data-table="{escape(name)}">{cap}<tr>{head}</tr>{"".join(body)}</table>'


def _png_figure(png: bytes, name: str, caption: str) -> str:
    data = base64.b64encode(png).decode()
    return (
        f'<figure data-figure="{escape(name)}"><img alt="{escape(caption or name)}" '
        f'src="data:image/png;base64,{data}"><figcaption>{escape(caption)}</figcaption></figure>'
    )


def figure_from_matplotlib(fig: Figure, name: str, caption: str = "") -> str:
    """A matplotlib Figure as an embedded PNG (the Figure is rendered with Agg)."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=_DPI)
    return _png_figure(buffer.getvalue(), name, caption)


def figure_from_png(path: Path, name: str, caption: str = "") -> str:
    """A PNG file of the results folder, embedded."""
    return _png_figure(Path(path).read_bytes(), name, caption)


def interactive_figure(fig, name: str, caption: str = "") -> str:
    """A plotly figure as a div; its data travel in the page, plotly.js once in the head."""
    div = fig.to_html(
        full_html=False,
        include_plotlyjs=False,
        include_mathjax=False,
        config={"displaylogo": False, "responsive": True},
        div_id=f"plot-{name}",
    )
    return (
        f'<figure class="interactive" data-figure="{escape(name)}" data-interactive="plotly">'
        f"{div}<figcaption>{escape(caption)}</figcaption></figure>"
    )


def _plotly_js() -> str:
    from plotly.offline import get_plotlyjs

    # a literal "</script>" inside the bundle would end the element early
    return get_plotlyjs().replace("</script>", "<\\/script>")


def page(title: str, lines: Sequence[str], sections: Sequence[Section]) -> str:
    """The whole HTML document: header lines, navigation, sections, plotly.js inline."""
    nav = "".join(f'<a href="#{escape(s.key)}">{escape(s.title)}</a>' for s in sections)
    header = "".join(f"<div>{escape(line)}</div>" for line in lines)
    needs_plotly = any('data-interactive="plotly"' in s.body for s in sections)
    script = f"<script>{_plotly_js()}</script>" if needs_plotly else ""
    return (
        "<!DOCTYPE html>\n"
        '<html lang="en"><head><meta charset="utf-8">'
        # nothing may come from the network, whatever a figure's library might try
        '<meta http-equiv="Content-Security-Policy" content="default-src \'none\'; '
        "img-src data:; style-src 'unsafe-inline'; script-src 'unsafe-inline' 'unsafe-eval'; "
        'font-src data:">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>{escape(title)}</title><style>{_STYLE}</style>{script}</head>"
        f"<body><header><h1>{escape(title)}</h1>{header}</header><nav>{nav}</nav><main>"
        + "".join(s.render() for s in sections)
        + "</main></body></html>\n"
    )
