"""Front-end driver: source text -> preprocessed text -> AST -> typed AST.

This is the one place that chains the front-end stages; the CLI and the later stages call
:func:`load_shader` / :func:`compile_source` instead of wiring the stages themselves.

    >>> result = compile_source("void main() { gl_FragColor = vec4(1.0); }", "a.frag")
    >>> result.ok
    True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from smcheck.diagnostics import DiagnosticSink, SmcheckError, Span
from smcheck.frontend import glsl_ast as A


@dataclass
class FrontendResult:
    filename: str
    sources: dict[str, str]  # original texts by file name, for caret excerpts
    unit: A.TranslationUnit | None  # typed when ``ok``
    sink: DiagnosticSink = field(default_factory=DiagnosticSink)
    preprocessed: object | None = None  # preprocess.PreprocessedSource

    @property
    def ok(self) -> bool:
        return self.unit is not None and not self.sink.has_errors


def compile_source(
    text: str,
    filename: str,
    defines: Mapping[str, str] | None = None,
    *,
    typecheck: bool = True,
) -> FrontendResult:
    from smcheck.frontend.preprocess import preprocess
    from smcheck.frontend.parse import parse

    sink = DiagnosticSink()
    result = FrontendResult(filename, {filename: text}, None, sink)
    try:
        pre = preprocess(text, filename, defines or {}, sink)
        result.preprocessed = pre
        result.sources.update(pre.sources)
        unit = parse(pre, sink)
        if unit is not None and typecheck:
            from smcheck.frontend.typecheck import check

            unit = check(unit, sink)
        result.unit = unit
    except SmcheckError as exc:
        sink.extend(exc.diagnostics)
    return result


def load_shader(path: str | Path, defines: Mapping[str, str] | None = None) -> FrontendResult:
    """Read and compile a shader file; unreadable files become diagnostics, not exceptions."""
    path = Path(path)
    try:
        text = read_text_file(path, "shader")
    except SmcheckError as exc:
        return FrontendResult(str(path), {}, None, DiagnosticSink(list(exc.diagnostics)))
    return compile_source(text, str(path), defines)


def read_text_file(path: str | Path, what: str) -> str:
    r"""The UTF-8 text of a shader or scene file, else :class:`SmcheckError`: an unreadable file
    names the reason, bytes that are not UTF-8 are located at their line and column.

        >>> import os, tempfile
        >>> with tempfile.NamedTemporaryFile("wb", suffix=".frag", delete=False) as f:
        ...     _ = f.write(b"void main() {}\n// caf\xe9\n")
        >>> try: read_text_file(f.name, "shader")
        ... except SmcheckError as exc: print(exc.diagnostics[0].headline().replace(f.name, "x.frag"))
        x.frag:2:7: error: not UTF-8 text: byte 0xe9 cannot be decoded (save the shader as UTF-8)
        >>> os.unlink(f.name)
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except IsADirectoryError:
        raise SmcheckError.at(None, f"{path}: is a folder, expected a {what} file", code="E-io") from None
    except OSError as exc:
        raise SmcheckError.at(None, f"{path}: cannot read {what}: {exc.strerror or exc}", code="E-io") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[: exc.start]
        line = before.count(b"\n") + 1
        column = len(before[before.rfind(b"\n") + 1:].decode("utf-8", "replace")) + 1
        message = f"not UTF-8 text: byte 0x{data[exc.start]:02x} cannot be decoded (save the {what} as UTF-8)"
        raise SmcheckError.at(Span(str(path), line, column), message, code="E-encoding") from None


def _struct_members(name: str, ty) -> dict[str, str]:
    """``light`` of ``struct { vec3 color; }`` -> ``{"light.color": "vec3"}`` (nested structs too)."""
    members: dict[str, str] = {}
    for field_name, field_type in ty.struct.fields:
        if field_type.kind == "struct" and not field_type.is_array:
            members.update(_struct_members(f"{name}.{field_name}", field_type))
        else:
            members[f"{name}.{field_name}"] = str(field_type)
    return members


def shader_interface(unit) -> tuple[dict[str, str], dict[str, str], dict[str, str]]:
    """(uniforms, varyings, samplers) of a typed TranslationUnit, name -> GLSL type string; a struct
    uniform is listed member by member (``light.color``)."""
    uniforms: dict[str, str] = {}
    varyings: dict[str, str] = {}
    samplers: dict[str, str] = {}
    for decl in unit.decls:
        if not isinstance(decl, (A.VarDecl, A.InterfaceBlock)):
            continue
        for declarator in decl.declarators:
            sym = declarator.ref
            if sym is None:
                continue
            if sym.kind == "uniform" and sym.type.kind == "struct" and not sym.type.is_array:
                uniforms.update(_struct_members(sym.name, sym.type))  # set member by member, as GL does
            elif sym.kind == "uniform":
                (samplers if sym.type.is_sampler else uniforms)[sym.name] = str(sym.type)
            elif sym.kind == "input":
                varyings[sym.name] = str(sym.type)
    return uniforms, varyings, samplers
