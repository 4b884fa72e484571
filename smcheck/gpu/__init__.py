"""The real OpenGL driver: moderngl over headless EGL (``render``) and the minimal rewrite of
1.x / ES shaders to #version 330 (``glsl330``)."""
