"""The GPU side: render a scene with moderngl on a headless EGL context (Mesa llvmpipe in CI).

What is drawn is exactly what raster.py describes: the vertex shader is fixed and only passes on
the per-vertex values raster.py computed (uploaded as float32 vertex attributes), bound to the
user's varyings by the scene's ``[varyings]`` table; the textures are uploaded level by level from
textures.py's mip chains.  The user's fragment shader is compiled as written; 1.x / ES 1.00
sources go through glsl330.py first.  Driver errors are mapped back to ``file:line:col``.

Target: RGBA32F colour plus a 32-bit float depth buffer (depth test ALWAYS, so gl_FragDepth is
stored as written).  Coverage comes from a second, trivial draw of the same triangles into an R8
target, so it does not depend on what the user's shader writes; colour and depth are NaN where the
quad does not cover (and colour stays NaN where the shader discards).

``GALLIVM_PERF=no_aos_sampling`` is set before the context is made (unless the user set
GALLIVM_PERF): llvmpipe's default 8-bit filtering path differs from exact float filtering by up
to 139/255 on 2-3% of pixels of a parallax march.  One context, its programs, textures and
targets are cached for the life of the process: programs by their vertex and fragment text,
textures by their texels (``textures.chain_key``: generator and parameters, or file and
modification time) with filter and wrap, so scenes that share a texture share its upload.  Only
the textures the linked program really samples are uploaded.  ``gl_context().stats`` counts
builds and cache hits; ``gl_context().clear_cache()`` drops programs and textures (to measure
what a rebuild costs).

    >>> result = render_scene(load_scene("shaders/scenes/normal_map.toml"))   # doctest: +SKIP
    >>> result.color.shape, result.covered.mean()                            # doctest: +SKIP
    ((512, 512, 4), 0.61)
"""

from __future__ import annotations

import ctypes
import os
import re
import statistics
import time
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from smcheck.diagnostics import Diagnostic, SmcheckError, Span
from smcheck.gpu.glsl330 import DEFINES_STRING, SOURCE_STRING, Rewritten, to_glsl330
from smcheck.scene.raster import ATTRIBUTE_WIDTHS, QUAD_TRIANGLES, vertex_attributes
from smcheck.scene.schema import ATTRIBUTE_TYPES, Scene, TextureSpec

INSTALL_HINT = "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri"
_GL_TEXTURE_2D, _GL_TEXTURE_WRAP_S, _GL_TEXTURE_WRAP_T = 0x0DE1, 0x2802, 0x2803
_GL_MIRRORED_REPEAT = 0x8370
_GL_DEPTH_COMPONENT32F, _GL_DEPTH_COMPONENT, _GL_FLOAT = 0x8CAC, 0x1902, 0x1406
_MESA_MESSAGE = re.compile(r"^(\d+):(\d+)\((\d+)\): (error|warning): (.*)$")


@dataclass
class RenderResult:
    color: np.ndarray  # float32 (H, W, 4), row 0 = top, NaN where not covered / discarded
    depth: np.ndarray  # float32 (H, W): window depth, NaN where not covered
    covered: np.ndarray  # bool (H, W)
    renderer: str  # GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    gpu_ms: float | None = None  # median GPU time per frame (timer query), when timed
    wall_ms: float | None = None  # median wall time per frame (draw + finish), when timed
    frames: int = 0


# ---------------------------------------------------------------- the context
class _GL:
    """One headless context and everything uploaded to it, reused across frames."""

    def __init__(self) -> None:
        os.environ.setdefault("GALLIVM_PERF", "no_aos_sampling")  # before the driver starts
        try:
            import moderngl
        except ImportError as exc:
            raise SmcheckError.at(None, f"cannot import moderngl ({exc}); install it: pip install moderngl", "E-gl-missing") from None
        try:
            self.ctx = moderngl.create_standalone_context(backend="egl")
        except Exception as exc:  # glcontext raises plain Exceptions with the loader's message
            raise SmcheckError.at(
                None,
                f"cannot create a headless OpenGL context through EGL ({exc}); install the EGL/GL stack: {INSTALL_HINT}",
                "E-gl-missing",
            ) from None
        self.mgl = moderngl
        self.renderer = self.ctx.info.get("GL_RENDERER", "unknown")
        self.programs: dict[tuple[str, str], Any] = {}
        self.textures: dict[tuple, Any] = {}
        self.targets: dict[tuple[int, int], tuple] = {}
        self._gl_functions: dict[str, Any] = {}
        # builds and hits: program_builds / program_hits, texture_uploads / texture_hits
        self.stats: dict[str, int] = dict.fromkeys(("program_builds", "program_hits", "texture_uploads", "texture_hits"), 0)

    def clear_cache(self) -> None:
        """Release every cached program and texture (the context and targets stay)."""
        for handle in [*self.programs.values(), *self.textures.values()]:
            handle.release()
        self.programs.clear()
        self.textures.clear()

    def gl_function(self, name: str, restype, *argtypes):
        """A raw GL entry point, for the few settings moderngl does not expose."""
        if name not in self._gl_functions:
            egl = ctypes.CDLL("libEGL.so.1")
            egl.eglGetProcAddress.restype = ctypes.c_void_p
            egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
            address = egl.eglGetProcAddress(name.encode())
            if not address:
                raise SmcheckError.at(None, f"the GL driver has no {name}", "E-gl-missing")
            self._gl_functions[name] = ctypes.CFUNCTYPE(restype, *argtypes)(address)
        return self._gl_functions[name]

    def target(self, width: int, height: int) -> tuple:
        """(colour fbo, colour texture, depth texture, coverage fbo, coverage texture), cached."""
        key = (width, height)
        if key not in self.targets:
            ctx = self.ctx
            colour = ctx.texture((width, height), 4, dtype="f4")
            depth = ctx.depth_texture((width, height))
            depth.use(0)  # re-specify its storage as 32-bit float (moderngl allocates 24-bit)
            self.gl_function("glTexImage2D", None, *([ctypes.c_uint, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                                     ctypes.c_int, ctypes.c_uint, ctypes.c_uint, ctypes.c_void_p]))(
                _GL_TEXTURE_2D, 0, _GL_DEPTH_COMPONENT32F, width, height, 0, _GL_DEPTH_COMPONENT, _GL_FLOAT, None)
            coverage = ctx.texture((width, height), 1)
            self.targets[key] = (
                ctx.framebuffer(color_attachments=[colour], depth_attachment=depth),
                colour,
                depth,
                ctx.framebuffer(color_attachments=[coverage]),
                coverage,
            )
        return self.targets[key]

    def texture(self, spec: TextureSpec):
        from smcheck.scene.textures import chain_key

        key = (chain_key(spec), spec.filter, spec.wrap)
        if key in self.textures:
            self.stats["texture_hits"] += 1
        else:
            self.textures[key] = self._upload(spec)
            self.stats["texture_uploads"] += 1
        return self.textures[key]

    def program(self, vertex: str, fragment: str):
        """A linked program, cached by its two sources (raises moderngl.Error)."""
        key = (vertex, fragment)
        if key in self.programs:
            self.stats["program_hits"] += 1
        else:
            self.programs[key] = self.ctx.program(vertex_shader=vertex, fragment_shader=fragment)
            self.stats["program_builds"] += 1
        return self.programs[key]

    def _upload(self, spec: TextureSpec):
        from smcheck.scene.textures import texture_chain

        mgl = self.mgl
        chain = texture_chain(spec)
        base = chain.base
        tex = self.ctx.texture((base.shape[1], base.shape[0]), 4, base.tobytes())
        if spec.needs_mipmaps:
            tex.build_mipmaps(0, chain.count - 1)  # allocate the chain, then overwrite every level
            for index, level in enumerate(chain.levels()):
                tex.write(level.tobytes(), level=index)
            tex.filter = (mgl.LINEAR_MIPMAP_LINEAR, mgl.LINEAR)
        else:
            tex.filter = (mgl.NEAREST, mgl.NEAREST) if spec.filter == "nearest" else (mgl.LINEAR, mgl.LINEAR)
        tex.repeat_x = tex.repeat_y = spec.wrap == "repeat"  # False = CLAMP_TO_EDGE
        if spec.wrap == "mirror":
            tex.use(0)
            set_parameter = self.gl_function("glTexParameteri", None, ctypes.c_uint, ctypes.c_uint, ctypes.c_int)
            set_parameter(_GL_TEXTURE_2D, _GL_TEXTURE_WRAP_S, _GL_MIRRORED_REPEAT)
            set_parameter(_GL_TEXTURE_2D, _GL_TEXTURE_WRAP_T, _GL_MIRRORED_REPEAT)
        return tex


_CONTEXT: _GL | None = None


def gl_context() -> _GL:
    """The process's shared renderer context (created on first use)."""
    global _CONTEXT
    if _CONTEXT is None:
        _CONTEXT = _GL()
    return _CONTEXT


# ---------------------------------------------------------------- shaders
def vertex_shader(varyings: Mapping[str, str], version: str = "330") -> str:
    """The fixed pass-through vertex shader: clip position plus one output per scene varying.

        >>> print(vertex_shader({"texCoord": "texcoord"}).splitlines()[3])
        out vec2 texCoord;
    """
    used = sorted(set(varyings.values()))
    lines = [f"#version {version}", "in vec4 a_clip_position;"]
    lines += [f"in {ATTRIBUTE_TYPES[a]} a_{a};" for a in used if a != "clip_position"]
    lines += [f"out {ATTRIBUTE_TYPES[a]} {name};" for name, a in varyings.items()]
    lines.append("void main() {")
    lines.append("    gl_Position = a_clip_position;")
    lines += [f"    {name} = a_{a};" for name, a in varyings.items()]
    lines.append("}")
    return "\n".join(lines) + "\n"


COVERAGE_FRAGMENT = "#version 330\nlayout(location = 0) out float covered;\nvoid main() { covered = 1.0; }\n"


def map_driver_messages(message: str, rewritten: Rewritten, shader_file: str, scene: Scene) -> list[Diagnostic]:
    """Mesa's ``0:12(5): error: ...`` lines → diagnostics at the user's file:line:col."""
    diagnostics = []
    for line in message.splitlines():
        found = _MESA_MESSAGE.match(line.strip())
        if not found:
            continue
        string, number, column, severity, text = found.groups()
        if int(string) == SOURCE_STRING:
            orig_line, orig_col = rewritten.original_position(int(number), int(column))
            span = Span(shader_file, orig_line, orig_col)
        elif int(string) == DEFINES_STRING:
            span, text = scene.span("defines"), f"in the scene's defines: {text}"
        else:
            span, text = scene.span("shader"), f"in smcheck's generated declarations (a bug?): {text}"
        diagnostics.append(Diagnostic(severity, span, f"GL driver: {text}", "E-gl-compile"))
    if not any(d.severity == "error" for d in diagnostics):
        summary = " ".join(message.split())[:400]
        diagnostics.append(Diagnostic("error", scene.span("shader"), f"GL driver rejected {shader_file}: {summary}", "E-gl-link"))
    return diagnostics


def _program(gl: _GL, scene: Scene, rewritten: Rewritten, shader_file: str):
    version = "300 es" if rewritten.source_version == "300 es" else "330"
    try:
        varyings = {rewritten.name(n): a for n, a in scene.varyings.items()}  # as the rewrite names them
        return gl.program(vertex_shader(varyings, version), rewritten.text)
    except gl.mgl.Error as exc:
        raise SmcheckError(map_driver_messages(str(exc), rewritten, shader_file, scene)) from None


def _coverage_program(gl: _GL):
    return gl.program(vertex_shader({}), COVERAGE_FRAGMENT)


# ---------------------------------------------------------------- drawing
def _vertex_array(gl: _GL, program, scene: Scene):
    """The two triangles, one float32 buffer per attribute (raster.py's bytes)."""
    corners = vertex_attributes(scene)
    order = [i for tri in QUAD_TRIANGLES for i in tri]
    content = []
    for name in sorted({"clip_position", *scene.varyings.values()}):
        data = np.ascontiguousarray(corners[name][order], np.float32)
        content.append((gl.ctx.buffer(data.tobytes()), f"{ATTRIBUTE_WIDTHS[name]}f", f"a_{name}"))
    return gl.ctx.vertex_array(program, content, skip_errors=True), [c[0] for c in content]


def _set_uniforms(program, scene: Scene, rewritten: Rewritten) -> list[Diagnostic]:
    problems = []
    for name, value in scene.uniforms.items():
        if rewritten.name(name) not in program:
            continue  # not declared, or optimised away by the driver
        try:
            program[rewritten.name(name)].value = value
        except Exception as exc:  # moderngl raises struct/Type errors for a wrong shape
            problems.append(Diagnostic("error", scene.span("uniforms", name), f"uniforms.{name}: cannot set it: {exc}", "E-scene-type"))
    return problems


def render_scene(
    scene: Scene,
    shader_source_override: str | None = None,
    *,
    defines: Mapping[str, str] | None = None,
    time_frames: int = 0,
) -> RenderResult:
    """Render ``scene`` (optionally with another fragment source or extra defines) on the GPU.

    ``time_frames`` > 0 draws that many more frames and reports the median GPU time (timer
    query) and wall time per frame.  Raises :class:`SmcheckError` with located diagnostics.
    """
    gl = gl_context()
    shader_file = str(scene.shader_path)
    source = shader_source_override if shader_source_override is not None else _read_shader(scene)
    rewritten = to_glsl330(source, {**scene.defines, **(defines or {})})
    program = _program(gl, scene, rewritten, shader_file)
    problems = _set_uniforms(program, scene, rewritten)
    if problems:
        raise SmcheckError(problems)
    textures = []
    for unit, (name, spec) in enumerate(sorted(scene.textures.items())):
        if rewritten.name(name) not in program:
            continue  # the driver found the sampler unused: nothing to upload or bind
        program[rewritten.name(name)].value = unit
        textures.append((gl.texture(spec), unit))
    fbo, colour, depth, coverage_fbo, coverage = gl.target(scene.width, scene.height)
    vao, buffers = _vertex_array(gl, program, scene)
    coverage_vao, coverage_buffers = _vertex_array(gl, _coverage_program(gl), scene)
    try:
        def draw() -> None:
            for tex, unit in textures:
                tex.use(unit)
            vao.render(gl.mgl.TRIANGLES)

        gl.ctx.enable(gl.mgl.DEPTH_TEST)
        gl.ctx.depth_func = "1"  # ALWAYS: store every fragment's depth as written
        fbo.use()
        nan = float("nan")
        fbo.clear(nan, nan, nan, nan, depth=1.0)
        draw()
        coverage_fbo.use()
        coverage_fbo.clear(0.0, 0.0, 0.0, 0.0)
        gl.ctx.disable(gl.mgl.DEPTH_TEST)
        coverage_vao.render(gl.mgl.TRIANGLES)
        result = _read_back(gl, scene, fbo, depth, coverage)
        if time_frames > 0:
            gl.ctx.enable(gl.mgl.DEPTH_TEST)
            fbo.use()
            result.gpu_ms, result.wall_ms = _time_frames(gl, draw, time_frames)
            result.frames = time_frames
        return result
    finally:
        for handle in [vao, coverage_vao, *buffers, *coverage_buffers]:
            handle.release()


def _read_shader(scene: Scene) -> str:
    try:
        return scene.shader_path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SmcheckError.at(scene.span("shader"), f"shader: cannot read {scene.shader_path}: {exc}", "E-io") from None


def _read_back(gl: _GL, scene: Scene, fbo, depth, coverage) -> RenderResult:
    h, w = scene.height, scene.width
    color = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(h, w, 4)[::-1].copy()
    depth_values = np.frombuffer(depth.read(), np.float32).reshape(h, w)[::-1].copy()
    covered = np.frombuffer(coverage.read(), np.uint8).reshape(h, w)[::-1] > 0
    color[~covered] = np.nan
    depth_values[~covered] = np.nan
    return RenderResult(color, depth_values, covered.copy(), gl.renderer)


def _time_frames(gl: _GL, draw, frames: int) -> tuple[float | None, float]:
    gpu, wall = [], []
    for _ in range(frames):
        query = gl.ctx.query(time=True)
        start = time.perf_counter()
        with query:
            draw()
        gl.ctx.finish()
        wall.append((time.perf_counter() - start) * 1e3)
        gpu.append(query.elapsed / 1e6)
    gpu_ms = statistics.median(gpu) if any(gpu) else None
    return gpu_ms, statistics.median(wall)
