"""Files in and out: the model file and saved results.

================  ============================================================
module            contents
================  ============================================================
``model_file``    :func:`load_model`, :func:`parse_model`,
                  :class:`ModelFileError` (TOML with units -> SI dataclasses)
``results``       :func:`save_dataset`, :func:`open_dataset` (netCDF with the
                  model file and program version in the attributes)
``conventions``   :func:`cf_attributes`: CF-1.10 ``Conventions``, ``long_name``
                  and ``units`` on every saved variable and coordinate
``store``         :class:`DirectoryStore`: a :class:`turborotor.store.Store` of
                  checksummed ``.npz`` files in a folder
================  ============================================================
"""

from typing import TYPE_CHECKING

from turborotor.io._reader import ModelFileError

if TYPE_CHECKING:
    from turborotor.io.conventions import cf_attributes
    from turborotor.io.model_file import load_model, parse_model
    from turborotor.io.results import open_dataset, save_dataset
    from turborotor.io.store import DirectoryStore

__all__ = [
    "DirectoryStore",
    "ModelFileError",
    "cf_attributes",
    "load_model",
    "open_dataset",
    "parse_model",
    "save_dataset",
]

#: names imported on first use: a command checks a model file's text
#: (:func:`turborotor.io._extends.load_toml`) before loading numpy and the model
#: types, and reading a model file needs neither xarray nor the result files
_LAZY = {
    "cf_attributes": "turborotor.io.conventions",
    "load_model": "turborotor.io.model_file",
    "parse_model": "turborotor.io.model_file",
    "open_dataset": "turborotor.io.results",
    "save_dataset": "turborotor.io.results",
    "DirectoryStore": "turborotor.io.store",
}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
