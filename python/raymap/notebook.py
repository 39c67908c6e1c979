"""raymap in Jupyter: the interactive viewer of a map, served from the kernel.

``view(m, where=...)`` starts raymap's own HTTP server (the one ``raymap serve`` runs) on
127.0.0.1 in the kernel's process, once per map, and shows the viewer page in an iframe with
the criterion in its URL. Why an iframe of the served page and not a widget that ships the
viewer's module and the rays to the page: the viewer streams rays, counts and flux lines from
the API as the user edits a criterion or turns the camera, a conversation with the engine
that an iframe keeps as the browser has it with ``raymap serve`` (same code, same tests),
where a widget would have to carry every request over the kernel's comm channel. The cost:
the browser must reach the kernel's 127.0.0.1, so this works where Jupyter runs on the
machine you sit at (or with the port forwarded); docs/python.md says how otherwise.
"""

from __future__ import annotations

import urllib.parse
from typing import Any, Optional

from . import _raymap

_served: dict = {}


def url(m: Any, where: Optional[Any] = None) -> str:
    """The viewer's URL for map ``m`` (a ``raymap.RayMap``), with ``where`` as its criterion;
    the server starts on first use and runs until the kernel exits."""
    from . import _criterion

    base = _served.get(m.path)
    if base is None:
        base = _served[m.path] = _raymap._serve(m.path)
    if where is None:
        return base
    return base + "#" + urllib.parse.urlencode({"c": _criterion(where)})


def view(m: Any, where: Optional[Any] = None, height: int = 600) -> Any:
    """The viewer of map ``m`` in an iframe (IPython's ``IFrame``), showing the rays that
    satisfy ``where``."""
    from IPython.display import IFrame

    return IFrame(url(m, where), width="100%", height=height)
