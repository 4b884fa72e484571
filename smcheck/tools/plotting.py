"""matplotlib for the ``--plots`` options of ``smcheck bench`` and ``smcheck stress``.

matplotlib is an optional dependency (``pip install 'smcheck[bench]'``): without it the commands
still run and only ``--plots`` fails, with a message that says what to install.
"""

from __future__ import annotations

from smcheck.diagnostics import SmcheckError


def pyplot():
    """``matplotlib.pyplot`` on the headless Agg backend, or a clear error if it is missing."""
    try:
        import matplotlib
    except ImportError:
        raise SmcheckError.at(None, "--plots needs matplotlib: pip install 'smcheck[bench]'", "E-missing-dependency") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
