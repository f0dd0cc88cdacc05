"""What a results folder holds: the result Datasets by stage, the model, the figures.

:func:`read_results` opens the netCDF files that ``turborotor run`` (and the other
commands) write, each under its stage name, and rebuilds the model from the model
file text that every result carries. A file that is absent is simply absent; a file
that cannot be read is noted and left out, so that the rest of the report is still
written.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

    from turborotor.model import Turbocharger

__all__ = ["RESULT_FILES", "Results", "read_results"]

#: result name -> file of the folder (``turborotor run`` and ``turborotor study``)
RESULT_FILES = {
    "modes": "modes.nc",
    "thd": "thd.nc",
    "calibration": "calibration.nc",
    "campbell": "campbell.nc",
    "unbalance": "unbalance.nc",
    "balance": "balance.nc",
    "transient": "transient.nc",
    "spectra": "spectra.nc",
    "study": "study.nc",
}


@dataclass(frozen=True, slots=True, kw_only=True)
class Results:
    """The results of one folder.

    Parameters
    ----------
    folder : Path
        Where they were read.
    datasets : dict of str to xarray.Dataset
        By result name (keys of :data:`RESULT_FILES`); absent results have no key.
    model : Turbocharger or None
        Rebuilt from the model file text stored in the results (None where none
        holds one, or where it no longer reads).
    problems : list of str
        Files that were there but could not be read, with the reason.
    """

    folder: Path
    datasets: dict[str, xr.Dataset]
    model: Turbocharger | None = None
    problems: list[str] = field(default_factory=list)

    def close(self) -> None:
        """Close the files behind the Datasets (they are opened lazily)."""
        for ds in self.datasets.values():
            ds.close()

    def get(self, name: str) -> xr.Dataset | None:
        return self.datasets.get(name)

    def png(self, stem: str, source: str) -> Path | None:
        """``folder/stem.png`` where it is there and not older than the result ``source``
        it was drawn from (a key of :data:`RESULT_FILES`)."""
        path = self.folder / f"{stem}.png"
        data = self.folder / RESULT_FILES[source]
        if not path.is_file() or not data.is_file():
            return None
        # the command line writes a result's figures just after the result itself
        return path if path.stat().st_mtime >= data.stat().st_mtime else None

    def figure(self, stem: str, source: str, draw) -> tuple[Path | None, Figure | None]:
        """The folder's PNG of ``stem`` when it is current, else ``draw()``'s Figure.

        The command line has already drawn the figures of a run with the same
        functions from the same Datasets; they are taken as they are rather than
        drawn twice.
        """
        path = self.png(stem, source)
        return (path, None) if path is not None else (None, draw())


def _model(datasets: dict, problems: list[str]) -> Turbocharger | None:
    from turborotor.io import ModelFileError, parse_model

    for name, ds in datasets.items():
        text = ds.attrs.get("model_file")
        if not text:
            continue
        # the stored text is the file's followed by its extends bases' (each headed
        # "# ---- extends"); the file's own text reads them again from its path
        text = text.split("\n# ---- extends ", 1)[0]
        try:
            return parse_model(text, path=str(ds.attrs.get("model_path", name)))
        except (ModelFileError, ValueError, TypeError) as exc:
            problems.append(f"model file stored in {name}.nc no longer reads: {exc}")
            return None
    return None


def read_results(folder: str | Path) -> Results:
    """Open every result file of ``folder``.

    Parameters
    ----------
    folder : str or Path
        A folder written by ``turborotor run`` (or another command).

    Returns
    -------
    Results
        Its Datasets read the files on demand: call :meth:`Results.close` when done.
    """
    import xarray as xr

    from turborotor.io.results import ENGINE, join_complex

    folder = Path(folder)
    datasets = {}
    problems = []
    for name, file in RESULT_FILES.items():
        path = folder / file
        if not path.is_file():
            continue
        try:
            # lazily: a section reads the few variables it shows, not the THD's maps
            # and the run-up's time series
            datasets[name] = join_complex(xr.open_dataset(path, engine=ENGINE))
        except (OSError, ValueError) as exc:
            problems.append(f"{file}: not readable ({type(exc).__name__}: {exc})")
    return Results(
        folder=folder, datasets=datasets, model=_model(datasets, problems), problems=problems
    )
