"""smcheck: fit GLSL fragment shaders to Direct3D 9 pixel-shader profiles, run them on the CPU with
the profile's semantics, and compare with a real OpenGL driver.

Stages, in data-flow order (docs/architecture.md): preprocess -> parse -> typecheck -> lower (IR)
-> passes -> cost / interpreter / emitters.  Heavy dependencies (numpy, moderngl) are imported only
by the stages that need them, so ``smcheck parse`` and ``smcheck budget`` start fast.

The public API is :mod:`smcheck.api` (docs/api.md): ``check``, ``run``, ``render``, ``compare``,
``fallback``.  ``check``, ``run`` and ``render`` are also here, imported on first use so that
``import smcheck`` stays cheap (``smcheck.compare`` and ``smcheck.fallback`` name the stage
modules, so those two are reached as ``smcheck.api.compare`` and ``smcheck.api.fallback``):

    >>> import smcheck
    >>> smcheck.check("smcheck:ps30/relief.frag", "ps_3_0").fits
    True
"""

__version__ = "0.1.0"

#: names of :mod:`smcheck.api` re-exported here (the rest collide with stage modules)
_API_NAMES = ("check", "run", "render", "ImageMetrics", "FallbackResult")

__all__ = ["api", "check", "run", "render", "ImageMetrics", "FallbackResult", "__version__"]


def __getattr__(name: str):
    """``smcheck.check``, ``smcheck.run``, ``smcheck.render`` (and ``smcheck.api``), imported when
    first asked for."""
    if name == "api" or name in _API_NAMES:
        import smcheck.api as api  # not "from smcheck import api": that would ask __getattr__ again

        return api if name == "api" else getattr(api, name)
    raise AttributeError(f"module 'smcheck' has no attribute {name!r}")
