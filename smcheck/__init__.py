"""smcheck: fit GLSL fragment shaders to Direct3D 9 pixel-shader profiles, run them on the CPU with
the profile's semantics, and compare with a real OpenGL driver.

Stages, in data-flow order (docs/architecture.md): preprocess -> parse -> typecheck -> lower (IR)
-> passes -> cost / interpreter / emitters.  Heavy dependencies (numpy, moderngl) are imported only
by the stages that need them, so ``smcheck parse`` and ``smcheck budget`` start fast.
"""

__version__ = "0.1.0"
