"""User functions, inlined at every call (D3D9 pixel shaders have no practical calls).

Each parameter gets fresh storage, ``in`` / ``inout`` arguments are stored into it, and ``out`` /
``inout`` ones are copied back after the body.  A body whose ``return`` is not its last statement
runs inside a loop-once left by ``break`` (:class:`~smcheck.ir.lower.builder.Frame` ``wrapper``),
its result in a local; a ``return`` inside an inner loop also sets a flag that the code after
each inner loop checks.  ``main`` is inlined the same way.
"""

from __future__ import annotations

from smcheck.diagnostics import Span
from smcheck.frontend import glsl_ast as A
from smcheck.ir import nodes as ir
from smcheck.ir.lower.builder import Builder, Frame, RValue, SamplerRef, _key, _nodes
from smcheck.ir.lower.constants import NotConstant
from smcheck.ir.nodes import Block


class InliningLowering(Builder):
    """User function calls, inlined."""

    def inline_body(self, decl: A.FunctionDecl, args: list, span: Span) -> RValue | None:
        if len(self.frames) > 32:
            raise self.fail(f"recursion in '{decl.name}'", decl, code="E-recursion")
        wrapper = _has_early_return(decl.body)
        frame = Frame(decl.name, wrapper)
        ret_ty = decl.ref.result if decl.ref is not None else None
        if wrapper and ret_ty is not None and ret_ty.kind != "void":
            frame.ret = self.new_storage(f"{decl.name}.result", ret_ty)
        saved = {}
        for param, arg in zip(decl.params, args):
            if param.ref is None:
                continue
            key = _key(param.ref)
            saved[key] = self.storage.get(key)
            if isinstance(arg, SamplerRef):
                self.storage[key] = arg
                continue
            place = self.new_storage(param.name or "arg", param.ref.type)
            self.storage[key] = place
            if param.direction in ("in", "inout") and arg is not None:
                self.store_tree(place, arg, param.ref.type)
        self.frames.append(frame)
        try:
            if wrapper:
                loop = ir.Loop(Block(), Block(), None, 1, span)
                self.loop_depth += 1
                frame.base_depth = self.loop_depth
                try:
                    loop.body = self.nested(lambda: (self.stmt(decl.body), self.block.items.append(ir.Break(span))))
                finally:
                    self.loop_depth -= 1
                self.block.items.append(loop)
                result = self.read_place(frame.ret) if frame.ret is not None else None
            else:
                self.stmt(decl.body)
                result = frame.tail_value
        finally:
            self.frames.pop()
        outs = {p.ref: self.storage[_key(p.ref)] for p in decl.params if p.ref is not None}
        for key, value in saved.items():
            if value is None:
                self.storage.pop(key, None)
            else:
                self.storage[key] = value
        self._last_params = outs
        return result

    def call_user(self, call: A.Call) -> RValue | None:
        if self.constants_only:
            raise NotConstant(call.callee)
        decl = call.ref.decl
        if decl is None or decl.body is None:
            raise self.fail(f"function '{call.callee}' has no definition", call, code="E-undefined")
        args: list = []
        for param, arg in zip(decl.params, call.args):
            args.append(self.rvalue(arg) if param.direction != "out" else None)
        result = self.inline_body(decl, args, call.span)
        self.span = call.span
        params = self._last_params
        for param, arg in zip(decl.params, call.args):
            if param.direction in ("out", "inout") and param.ref is not None:
                self.store_tree(self.lvalue(arg), self.read_place(params[param.ref]), param.ref.type)
        return result


def _has_early_return(body: A.Block) -> bool:
    stmts = body.stmts
    for i, s in enumerate(stmts):
        last = i == len(stmts) - 1
        for n in _nodes(s):
            if isinstance(n, A.Return) and not (last and n is s):
                return True
    return False
