"""The minimal, line-preserving rewrite of GLSL 1.x / ES 1.00 fragment shaders to ``#version 330``.

The GPU renderer runs a core-profile context, which compiles only GLSL >= 1.40 (and ES 3.00), so
older sources are rewritten with a handful of token substitutions.  Every original line keeps its
line number (generated lines are fenced with ``#line``) and a column map undoes the substitutions,
so a driver error ``0:12(5)`` still points at what the user wrote.

Rules (for #version 100/110/120, or no #version):

* ``#version N`` → ``#version 330``;
* ``varying`` → ``in``;
* ``texture2D``, ``texture2DRect``, ``textureCube``, ``texture3D`` → ``texture``;
  the ``…Lod``, ``…Proj``, ``…ProjLod`` and ``…Grad`` forms (also with ``EXT``/``ARB`` suffixes)
  → ``textureLod``, ``textureProj``, ``textureProjLod``, ``textureGrad``;
* ``gl_FragColor`` → ``smcheck_FragColor`` and ``gl_FragData[n]`` → ``smcheck_FragData{n}``,
  declared ``layout(location = n) out vec4 …;`` just before the first line of code;
  ``gl_FragDepthEXT`` → ``gl_FragDepth``;
* names that 330 takes but 1.x leaves to the user (``texture``, ``layout``, ``uint``, …:
  :data:`CAPTURED_BY_330`) → ``smcheck_<name>``;
* ``#extension`` lines for features that are core in 330 (texture_lod, standard_derivatives,
  frag_depth, draw_buffers) become empty lines; ``precision`` statements are kept (330 accepts
  and ignores them).

Sources at #version 300 es / 330 and later are compiled as written.  In every case the scene's
defines follow the ``#version`` line, fenced by ``#line 1 1`` … ``#line N 0`` so driver messages
about them carry source-string number 1 (see :data:`DEFINES_STRING`).

    >>> print(to_glsl330("#version 120\\nvarying vec2 uv;\\nuniform sampler2D t;\\n"
    ...                  "void main() { gl_FragColor = texture2D(t, uv); }\\n").text)
    #version 330
    #line 2 0
    #line 1 2
    layout(location = 0) out vec4 smcheck_FragColor;
    #line 2 0
    in vec2 uv;
    uniform sampler2D t;
    void main() { smcheck_FragColor = texture(t, uv); }
    <BLANKLINE>
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, field
from typing import Mapping

SOURCE_STRING = 0  # the user's lines
DEFINES_STRING = 1  # the scene's #defines
DECLARATIONS_STRING = 2  # generated output declarations

_VERSION = re.compile(r"^\s*#\s*version\s+(\d+)(?:\s+(\w+))?")
_EXTENSION = re.compile(r"^\s*#\s*extension\s+(\w+)")
CORE_IN_330 = re.compile(r"GL_(ARB|EXT)_shader_texture_lod|GL_OES_standard_derivatives|GL_EXT_frag_depth|GL_(ARB|EXT)_draw_buffers")

_RENAMES = {
    "varying": "in",
    "gl_FragDepthEXT": "gl_FragDepth",
    "gl_FragColor": "smcheck_FragColor",
}
for _suffix in ("", "EXT", "ARB"):
    for _old, _new in (
        ("texture2D", "texture"), ("texture2DRect", "texture"), ("textureCube", "texture"), ("texture3D", "texture"),
        ("texture2DLod", "textureLod"), ("textureCubeLod", "textureLod"), ("texture3DLod", "textureLod"),
        ("texture2DProj", "textureProj"), ("texture2DProjLod", "textureProjLod"),
        ("texture2DGrad", "textureGrad"), ("textureCubeGrad", "textureGrad"), ("texture2DProjGrad", "textureProjGrad"),
    ):
        _RENAMES.setdefault(_old + _suffix, _new)


#: Names a 1.x shader may use for its own variables and functions that #version 330 takes: the
#: functions the rewrite itself produces (``texture``: a variable of that name would hide the
#: function every ``texture2D`` becomes) and 330's new keywords.  The rewrite renames them
#: ``smcheck_<name>`` throughout; :attr:`Rewritten.renamed` maps the uniforms and varyings back.
CAPTURED_BY_330 = (
    "texture", "textureLod", "textureProj", "textureProjLod", "textureGrad", "textureProjGrad",
    "layout", "smooth", "flat", "noperspective", "centroid", "invariant", "uint", "uvec2", "uvec3", "uvec4",
    "isampler1D", "isampler2D", "isampler3D", "isamplerCube", "usampler1D", "usampler2D", "usampler3D", "usamplerCube",
    "sampler1DArray", "sampler2DArray", "isampler1DArray", "isampler2DArray", "usampler1DArray", "usampler2DArray",
    "sampler1DArrayShadow", "sampler2DArrayShadow", "samplerCubeShadow", "samplerBuffer", "isamplerBuffer",
    "usamplerBuffer", "isampler2DRect", "usampler2DRect", "sampler2DMS", "isampler2DMS", "usampler2DMS",
    "sampler2DMSArray", "isampler2DMSArray", "usampler2DMSArray",
)
_RENAMES.update((name, f"smcheck_{name}") for name in CAPTURED_BY_330)


def _token_pattern(renames: Mapping[str, str]) -> re.Pattern[str]:
    return re.compile(r"\bgl_FragData\s*\[\s*(\d+)\s*\]|\b(" + "|".join(sorted(renames, key=len, reverse=True)) + r")\b")


_TOKEN = _token_pattern(_RENAMES)


@dataclass
class ColumnMap:
    """Undoes the substitutions of one line: (output start, output end, original start, end)."""

    edits: list[tuple[int, int, int, int]] = field(default_factory=list)  # 0-based, half-open

    def original(self, column: int) -> int:
        """1-based output column → 1-based original column (inside a substitution: its start)."""
        c = column - 1
        starts = [e[0] for e in self.edits]
        i = bisect.bisect_right(starts, c) - 1
        if i < 0:
            return column
        out_start, out_end, orig_start, orig_end = self.edits[i]
        if c < out_end:
            return orig_start + 1
        return orig_end + (c - out_end) + 1


@dataclass(frozen=True)
class Rewritten:
    text: str
    source_version: str  # "110" (also when absent), "100", "120", "330", "300 es", ...
    rewritten: bool  # False when the source was already 330-level and is compiled as written
    lines: Mapping[int, str]  # original line number -> output text of that line (rewritten lines)
    columns: Mapping[int, ColumnMap]  # original line number -> column map (lines with edits)
    renamed: Mapping[str, str] = field(default_factory=dict)  # the source's names the rewrite changed

    def name(self, original: str) -> str:
        """The name a uniform or varying of the source has in :attr:`text`."""
        return self.renamed.get(original, original)

    def original_position(self, line: int, column: int, collapsed: bool = True) -> tuple[int, int]:
        """Original (line, column) of a driver message position in source string 0.

        ``collapsed``: Mesa reports columns on the line with every whitespace run and comment
        shrunk to one space; undo that first.
        """
        text = self.lines.get(line)
        if collapsed and text is not None:
            column = _uncollapse(text, column)
        cmap = self.columns.get(line)
        return line, cmap.original(column) if cmap else column


def to_glsl330(source: str, defines: Mapping[str, str] | None = None) -> Rewritten:
    """Rewrite ``source`` for a GL 3.3 core context (see the module docstring for the rules)."""
    lines = source.split("\n")
    version_index = next((i for i, line in enumerate(lines) if _VERSION.match(line)), None)
    number, profile = ("110", None) if version_index is None else _VERSION.match(lines[version_index]).groups()
    source_version = number + (f" {profile}" if profile else "")
    legacy = int(number) < 140  # 100 (ES), 110, 120, 130; "300 es" and >= 140 compile as written
    header = ["#version 330" if legacy else lines[version_index].strip()]
    renames, token = _RENAMES, _TOKEN
    header_defines = dict(defines or {})
    if legacy:
        gl_macros = _gl_macros(int(number), profile == "es" or number == "100", source, header_defines)
        header_defines = {k: v for k, v in header_defines.items() if k not in gl_macros} | {
            f"smcheck_{k}": v for k, v in gl_macros.items()}
        if gl_macros:
            renames = {**_RENAMES, **{k: f"smcheck_{k}" for k in gl_macros}}
            token = _token_pattern(renames)
    if header_defines:
        header += [f"#line 1 {DEFINES_STRING}"] + [f"#define {k} {_as_front_end_reads(v)}" for k, v in header_defines.items()]
    body_start = 0 if version_index is None else version_index + 1
    header.append(f"#line {body_start + 1} {SOURCE_STRING}")
    body = lines[body_start:]
    columns: dict[int, ColumnMap] = {}
    outputs: set[int] = set()
    if legacy:
        body = [_rewrite_line(line, body_start + i + 1, columns, outputs, renames, token) for i, line in enumerate(body)]
    line_texts = {body_start + i + 1: line for i, line in enumerate(body)}
    if legacy:
        body = _insert_declarations(body, body_start, outputs)
    text = "\n".join(header + body)
    renamed = {n: f"smcheck_{n}" for n in CAPTURED_BY_330 if legacy and re.search(rf"\b{n}\b", source)}
    return Rewritten(text, source_version, legacy, line_texts, columns, renamed)


_COMMENT_OPENING = re.compile(r"/\*|//")


def _as_front_end_reads(value: str) -> str:
    """A define's value as smcheck's preprocessor reads it, for the one-line ``#define`` of the
    header: a line break is white space, and a ``/*`` the value does not close ends the value
    (it must not comment out the user's first lines on the GPU only).

        >>> _as_front_end_reads("1.0 /* one */ + 2.0 /* open"), _as_front_end_reads("a\\nb // c")
        ('1.0 /* one */ + 2.0 ', 'a b // c')
    """
    value = value.replace("\r", " ").replace("\n", " ")
    pos = 0
    while (found := _COMMENT_OPENING.search(value, pos)) is not None:
        if found.group() == "//":
            return value  # runs to the end of the #define line on both sides
        close = value.find("*/", found.end())
        if close < 0:
            return value[:found.start()]
        pos = close + 2
    return value


def _gl_macros(version: int, es: bool, source: str, defines: Mapping[str, str]) -> dict[str, str]:
    """The reserved ``GL_`` macros the source uses that a 330 core context would not define as
    smcheck's front end does (``GL_ES``, the extensions of the source's language, ``-D GL_…``):
    the rewrite renames them ``smcheck_GL_…`` and defines those, since no shader may #define GL_…"""
    from smcheck.frontend.preprocess import predefined_macros

    wanted = {k: v for k, v in predefined_macros(version, es).items() if k.startswith("GL_")}
    wanted.update((k, v) for k, v in defines.items() if k.startswith("GL_"))
    return {k: v for k, v in wanted.items() if re.search(rf"\b{k}\b", source)}


def _rewrite_line(line: str, number: int, columns: dict[int, ColumnMap], outputs: set[int],
                  renames: Mapping[str, str] = _RENAMES, token: re.Pattern[str] = _TOKEN) -> str:
    extension = _EXTENSION.match(line)
    if extension and CORE_IN_330.fullmatch(extension.group(1)):
        return ""
    cmap = ColumnMap()
    pieces, last, shift = [], 0, 0
    for match in token.finditer(line):
        if match.group(1) is not None:
            outputs.add(int(match.group(1)))
            new = f"smcheck_FragData{match.group(1)}"
        else:
            new = renames[match.group(2)]
            if new == "smcheck_FragColor":
                outputs.add(-1)
        pieces += [line[last:match.start()], new]
        out_start = match.start() + shift
        cmap.edits.append((out_start, out_start + len(new), match.start(), match.end()))
        shift += len(new) - (match.end() - match.start())
        last = match.end()
    if cmap.edits:
        columns[number] = cmap
    return "".join(pieces) + line[last:]


def _insert_declarations(body: list[str], body_start: int, outputs: set[int]) -> list[str]:
    """Declare the fragment outputs before the first top-level line of code."""
    if not outputs:
        return body
    declarations = [
        f"layout(location = {0 if n < 0 else n}) out vec4 {'smcheck_FragColor' if n < 0 else f'smcheck_FragData{n}'};"
        for n in sorted(outputs)
    ]
    at = _first_code_line(body)
    return body[:at] + [f"#line 1 {DECLARATIONS_STRING}"] + declarations + [f"#line {body_start + at + 1} {SOURCE_STRING}"] + body[at:]


def _first_code_line(body: list[str]) -> int:
    """Index of the first line holding code outside any #if block (comments skipped)."""
    depth, in_comment = 0, False
    for index, line in enumerate(body):
        code, in_comment = _strip_comments(line, in_comment)
        stripped = code.strip()
        if stripped.startswith("#"):
            directive = stripped[1:].strip().split(" ")[0]
            depth += directive in ("if", "ifdef", "ifndef")
            depth -= directive == "endif"
        elif stripped and depth == 0:
            return index
    return len(body)


def _strip_comments(line: str, in_comment: bool) -> tuple[str, bool]:
    out, i = [], 0
    while i < len(line):
        if in_comment:
            end = line.find("*/", i)
            if end < 0:
                return "".join(out), True
            i, in_comment = end + 2, False
            out.append(" ")
        elif line.startswith("//", i):
            break
        elif line.startswith("/*", i):
            in_comment, i = True, i + 2
        else:
            out.append(line[i])
            i += 1
    return "".join(out), in_comment


def _uncollapse(line: str, column: int) -> int:
    """Column in ``line`` of 1-based ``column`` counted with whitespace runs/comments as one space."""
    collapsed = 0
    i = 0
    while i < len(line):
        start = i
        if line[i] in " \t" or line.startswith("/*", i):
            while i < len(line) and (line[i] in " \t" or line.startswith("/*", i)):
                if line.startswith("/*", i):
                    end = line.find("*/", i + 2)
                    i = len(line) if end < 0 else end + 2
                else:
                    i += 1
        else:
            i += 1
        collapsed += 1
        if collapsed == column:
            return start + 1
    return column - collapsed + len(line)
