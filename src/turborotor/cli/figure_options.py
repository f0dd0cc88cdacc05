"""The command-line options of the figures, light enough to import before any analysis.

``--format`` (png, pdf, svg; several comma-separated) and ``--dpi`` for every
command that draws, ``--max-frequency`` and ``--orders`` where a Campbell diagram
is drawn. :func:`figure_options` adds them to a command without changing its
signature: the values are kept in the click context as a :class:`FigureOptions`,
where :func:`current_options` finds them when the figures are saved.
"""

from __future__ import annotations

import enum
import functools
from collections.abc import Callable
from dataclasses import dataclass

import click

__all__ = ["DEFAULT_DPI", "FigureFormat", "FigureOptions", "current_options", "figure_options"]

#: raster resolution of the figures: 150 dpi keeps text sharp at a screen's full width
DEFAULT_DPI = 150


class FigureFormat(enum.Enum):
    """File formats of the figures."""

    PNG = "png"
    PDF = "pdf"
    SVG = "svg"


@dataclass(frozen=True, slots=True, kw_only=True)
class FigureOptions:
    """How figures are drawn and saved: formats, resolution, Campbell axis and orders."""

    formats: tuple[FigureFormat, ...] = (FigureFormat.PNG,)
    dpi: int = DEFAULT_DPI
    max_frequency: float | None = None
    orders: tuple[float, ...] = (1.0,)

    def __post_init__(self) -> None:
        if not self.formats:
            raise ValueError("at least one figure format is needed")
        if not 20 <= self.dpi <= 1200:
            raise ValueError(f"dpi must be within 20..1200, got {self.dpi}")
        if self.max_frequency is not None and not self.max_frequency > 0:
            raise ValueError(f"max_frequency must be > 0 Hz, got {self.max_frequency}")
        if not self.orders or not all(o > 0 for o in self.orders):
            raise ValueError(f"orders must be positive, got {self.orders}")


_META_KEY = "turborotor.figure_options"


def _formats(ctx, param, value: str) -> tuple[FigureFormat, ...]:
    names = [v.strip().lower() for v in value.split(",") if v.strip()]
    known = ", ".join(f.value for f in FigureFormat)
    try:
        return tuple(dict.fromkeys(FigureFormat(n) for n in names)) or (FigureFormat.PNG,)
    except ValueError:
        raise click.BadParameter(
            f"{value!r}: use one or more of {known}, comma-separated"
        ) from None


def _orders(ctx, param, value: str) -> tuple[float, ...]:
    try:
        orders = tuple(float(v.replace("X", "").replace("x", "")) for v in value.split(","))
    except ValueError:
        raise click.BadParameter(
            f"{value!r}: give multiples of the shaft speed, e.g. 0.5,1,2"
        ) from None
    if not orders or not all(0 < o < 1e3 for o in orders):
        raise click.BadParameter(f"{value!r}: orders must be positive, e.g. 0.5,1,2")
    return orders


def figure_options(*, campbell: bool = False) -> Callable:
    """Click options of the figures for a command that draws (kept out of its signature).

    ``--format`` and ``--dpi`` always; ``--max-frequency`` and ``--orders`` with
    ``campbell``. The values are kept in the click context, where
    :func:`save_figures` finds them.
    """

    def decorate(command: Callable) -> Callable:
        @functools.wraps(command)
        def wrapper(*args, fig_format, dpi, max_frequency=None, orders=(1.0,), **kwargs):
            options = FigureOptions(
                formats=fig_format, dpi=dpi, max_frequency=max_frequency, orders=orders
            )
            click.get_current_context().meta[_META_KEY] = options
            return command(*args, **kwargs)

        wrapped = wrapper
        if campbell:
            wrapped = click.option(
                "--orders",
                "orders",
                default="1",
                show_default=True,
                callback=_orders,
                help="Order lines of the Campbell diagram (multiples of the shaft speed), "
                "e.g. 0.5,1,2; their crossings are marked.",
            )(wrapped)
            wrapped = click.option(
                "--max-frequency",
                "max_frequency",
                type=click.FloatRange(min=0.0, min_open=True),
                default=None,
                help="Top of the Campbell frequency axis, Hz (default: 1.3 x the highest "
                "order line at the top speed).",
            )(wrapped)
        wrapped = click.option(
            "--dpi",
            "dpi",
            type=click.IntRange(20, 1200),
            default=DEFAULT_DPI,
            show_default=True,
            help="Resolution of raster figures (png), dots per inch.",
        )(wrapped)
        return click.option(
            "--format",
            "fig_format",
            default="png",
            show_default=True,
            callback=_formats,
            help="Figure file formats, comma-separated: png, pdf, svg.",
        )(wrapped)

    return decorate


def current_options() -> FigureOptions:
    """The figure options of the running command (defaults outside a command)."""
    ctx = click.get_current_context(silent=True)
    if ctx is None:
        return FigureOptions()
    return ctx.find_root().meta.get(_META_KEY, FigureOptions())
