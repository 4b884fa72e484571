"""User functions, inlined at every call (D3D9 pixel shaders have no practical calls).

Each parameter gets fresh storage, ``in`` / ``inout`` arguments are stored into it, and ``out`` /
``inout`` ones are copied back after the body.  A body with a ``return`` before its end
(:class:`~smcheck.ir.lower.builder.Frame` ``wrapper``) keeps its result in a local and a
"returned" flag, and the statements after a return are restructured as fxc's listings show
(``statements.StatementLowering.stmt_list``): the rest of a block goes into the arm of an ``if``
that does not return, so guard clauses and nested ifs that return become one select chain.  A
``return`` inside a loop sets the flag and breaks; after a loop that may have returned, an
enclosing loop breaks too and straight code is guarded by the flag.  ``main`` is inlined the
same way.
"""

from __future__ import annotations

from smcheck.diagnostics import Span
from smcheck.frontend import glsl_ast as A
from smcheck.ir import nodes as ir
from smcheck.ir.lower.builder import Builder, Frame, RValue, SamplerRef, _key, _nodes
from smcheck.ir.lower.constants import NotConstant
from smcheck.ir.passes.util import const_src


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
                frame.base_depth = self.loop_depth
                frame.flag = self.new_local(f"{decl.name}.returned", 1)
                self.block.items.append(ir.Inst("store", (const_src([0.0]),), None, attrs={"local": frame.flag},
                                                span=span))  # here, not once: the call may sit in a loop
                self.stmt(decl.body)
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
