"""What a scene fixes about its shader, and what specialising on it removed.

``smcheck budget --scene`` compiles a scene's shader twice: generically (only the scene's
``[defines]`` applied, since macros are compile-time anyway) and specialised (every uniform the
scene gives a value becomes a constant, so ``passes/specialise.py``, folding and DCE delete what
the scene cannot reach).  This module holds the scene-side helpers of that comparison; the budget
side lives in :mod:`smcheck.d3d9.budget` (``check_scene``), the driver's side (a scene's
``[defines]`` under the command line's ``-D``) in ``pipeline.compile_shader``.

* :func:`scene_constants` - the ``constants`` for ``compile_shader``: the scene's uniforms, by name.
* :func:`removed_by_specialisation` - the texture reads, samplers, loops, branches and source
  lines present in the generic program but not in the specialised one.
* :func:`sampled_names` - the samplers a compiled program still reads.

    >>> from smcheck.frontend.load import compile_source
    >>> from smcheck.pipeline import compile_program
    >>> src = '''uniform sampler2D glossMap; uniform float gloss; varying vec2 uv;
    ... void main() { gl_FragColor = vec4(0.5) + gloss * texture2D(glossMap, uv); }'''
    >>> generic = compile_program(compile_source(src, "g.frag"), "ps_2_0")
    >>> special = compile_program(compile_source(src, "g.frag"), "ps_2_0", constants={"gloss": 0.0})
    >>> removed_by_specialisation(generic, special)
    ["sampler 'glossMap' is no longer read", '1 texture read of glossMap, line 2']

Nothing here imports numpy.
"""

from __future__ import annotations

from collections import Counter
from typing import Any, Mapping

from smcheck.ir import nodes as ir
from smcheck.ir.ops import TEXTURE_OPS


# ---------------------------------------------------------------- scene -> compile inputs
def scene_constants(scene) -> dict[str, Any]:
    """Every uniform the scene gives a value, by name (booleans, numbers, flat tuples).

    Uniforms the scene leaves out are *not* fixed: the renderer would upload 0 for them, but an
    application may set them, so the specialised budget keeps them as uniforms.  Scene
    quantities (``"camera.near"``, ``"textures.NAME.size"``) were already resolved to numbers
    by the scene loader.
    """
    return dict(scene.uniforms)


# ---------------------------------------------------------------- what went away
def removed_by_specialisation(
    generic: ir.Program,
    specialised: ir.Program,
    generic_lines: Mapping[tuple[str, int], int] | None = None,
    specialised_lines: Mapping[tuple[str, int], int] | None = None,
    sources: Mapping[str, str] | None = None,
) -> list[str]:
    """Human-readable items the generic program has and the specialised one lost.

    In order: samplers no longer read, texture reads (grouped by sampler and source line),
    loops and branches (by the line of their statement), then source lines that cost slots
    generically and none once specialised (``generic_lines`` / ``specialised_lines`` are
    ``Counts.line_slots``; skipped when not given).  ``sources`` adds each line's text.
    """
    main_file = generic.file
    text = _LineText(sources or {})
    removed = [f"sampler '{name}' is no longer read"
               for name in sorted(sampled_names(generic) - sampled_names(specialised))]
    reads = _lost(_texture_reads(generic), _texture_reads(specialised), where_of=lambda key: key[1])
    for (sampler, where), lost in reads:
        noun = "texture read" if lost == 1 else "texture reads"
        removed.append(f"{lost} {noun} of {sampler}, {_where(where, main_file)}{text.of(where)}")
    for kind, flow_type in (("loop", ir.Loop), ("branch", ir.If)):
        for where, lost in _lost(_flow(generic, flow_type), _flow(specialised, flow_type), where_of=lambda key: key):
            count = f"{lost} {kind}s" if lost > 1 else kind
            removed.append(f"{count} at {_where(where, main_file)}{text.of(where)}")
    if generic_lines is not None and specialised_lines is not None:
        for where, slots in sorted(generic_lines.items()):
            left = specialised_lines.get(where, 0)
            if slots > left:
                cost = f"{slots} {'slot' if slots == 1 else 'slots'}" if left == 0 else f"{slots} -> {left} {'slot' if left == 1 else 'slots'}"
                removed.append(f"{_where(where, main_file)} ({cost}){text.of(where)}")
    return removed


def sampled_names(program: ir.Program) -> set[str]:
    """Samplers the program still reads (the passes removed dead fetches)."""
    return {inst.attrs["sampler"] for inst in ir.instructions(program.body) if inst.op in TEXTURE_OPS}


def _texture_reads(program: ir.Program) -> Counter:
    return Counter((inst.attrs["sampler"], _key(inst.span)) for inst in ir.instructions(program.body)
                   if inst.op in TEXTURE_OPS)


def _flow(program: ir.Program, flow_type: type) -> Counter:
    return Counter(_key(item.span) for item in ir.walk(program.body) if isinstance(item, flow_type))


def _lost(before: Counter, after: Counter, where_of) -> list[tuple[Any, int]]:
    """``(key, how many fewer)`` for every key ``after`` has fewer of, in source order."""
    def order(item):
        where = where_of(item[0])
        return (where is None, where or ("", 0), str(item[0]))

    return sorted((before - after).items(), key=order)


def _key(span) -> tuple[str, int] | None:
    return (span.file, span.line) if span is not None else None


def _where(where: tuple[str, int] | None, main_file: str) -> str:
    if where is None:
        return "unknown line"
    file, line = where
    return f"line {line}" if file == main_file else f"{file}:{line}"


class _LineText:
    """``': <source text>'`` of a (file, line), shortened; empty when the text is unknown."""

    def __init__(self, sources: Mapping[str, str]):
        self.lines = {name: text.splitlines() for name, text in sources.items()}

    def of(self, where: tuple[str, int] | None) -> str:
        if where is None:
            return ""
        lines = self.lines.get(where[0], [])
        text = lines[where[1] - 1].strip() if 1 <= where[1] <= len(lines) else ""
        if len(text) > 60:
            text = text[:57] + "..."
        return f": {text}" if text else ""
