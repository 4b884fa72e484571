"""What executes an IR program: the numpy interpreter (``interp``) and its compiled twin
(``interp_numba``), their precision model (``precision``) and texture unit (``sampler``), and
the GLSL emitter (``emit_glsl``) whose output the GPU runs."""
