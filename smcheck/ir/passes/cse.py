"""Common-subexpression elimination over structured code.

Two pure instructions with the same op, sources, modifiers and attributes compute the same value;
the later one is dropped when the earlier one dominates it (same block or an enclosing one).
Sources of commutative ops are compared in a canonical order; texture fetches are pure, so the
same fetch written twice is paid once::

    %3:4 = texld dim=2d sampler=colorMap, %1     ->   %3:4 = texld dim=2d sampler=colorMap, %1
    %4:4 = texld dim=2d sampler=colorMap, %1     ->   (uses of %4 read %3)
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, If, Inst, Local, Loop, Src, Value
from smcheck.ir.ops import OPS
from smcheck.ir.passes.util import PassContext, src_key, substitute

NAME = "cse"


def run(program: ir.Program, ctx: PassContext) -> bool:
    mapping: dict[Value, Src] = {}
    _visit(program.body, {}, mapping)
    return substitute(program, mapping)


def _visit(block: Block, table: dict, mapping: dict[Value, Src]) -> None:
    for item in block.items:
        if isinstance(item, Inst):
            if item.result is None or not OPS[item.op].pure or item.op == "load":
                continue
            key = inst_key(item, mapping)
            earlier = table.get(key)
            if earlier is not None and earlier.width == item.result.width:
                mapping[item.result] = Src(earlier)
            else:
                table[key] = item.result
        elif isinstance(item, If):
            _visit(item.then, dict(table), mapping)
            _visit(item.otherwise, dict(table), mapping)
        elif isinstance(item, Loop):
            _visit(item.body, dict(table), mapping)
            _visit(item.continuing, dict(table), mapping)


def inst_key(inst: Inst, mapping: dict[Value, Src]) -> tuple:
    args = [src_key(_mapped(a, mapping)) for a in inst.args]
    if OPS[inst.op].commutative and len(args) >= 2:
        args[:2] = sorted(args[:2], key=repr)
    attrs = tuple(sorted((k, _attr_key(v)) for k, v in inst.attrs.items()))
    return (inst.op, tuple(args), inst.sat, inst.partial, attrs)


def _mapped(src: Src, mapping: dict[Value, Src]) -> Src:
    if isinstance(src.ref, Value) and src.ref in mapping:
        from smcheck.ir.passes.util import compose

        return compose(src, mapping[src.ref])
    return src


def _attr_key(value):
    if isinstance(value, Local):
        return ("local", value.id)
    if isinstance(value, (list, dict)):
        return repr(value)
    return value
