"""Loops: ``for``, ``while`` and ``do`` become :class:`~smcheck.ir.nodes.Loop`, with their trip counts.

The exit test stays in the IR (``if (i >= C1) break``), with the compare inverted rather than
negated.  ``for (i = C0; i op C1; i += C2)`` where nothing in the body writes ``i`` gets
``max_trips`` = its iteration count, and so does ``i op C1 && cond`` (any conjunct of that form);
``trip_count`` only when the body also cannot leave early and the condition has no other
conjunct.  ``while`` and ``do`` loops get no count here (the ``loopcount`` pass counts those
whose counter it can follow).  A loop that may have returned from its function is followed, in
an enclosing loop of the same function, by a check of the function's "returned" flag that
leaves that loop too.
"""

from __future__ import annotations

from typing import Callable

from smcheck.frontend import glsl_ast as A
from smcheck.ir import nodes as ir
from smcheck.ir.lower.builder import Builder, _children, _nodes
from smcheck.ir.lower.constants import ConstantScalar
from smcheck.ir.lower.expressions import _FLIP
from smcheck.ir.nodes import Block


class LoopLowering(Builder):
    """``for``, ``while`` and ``do``."""

    def exit_unless(self, cond: A.Expr, node: A.Node) -> None:
        """``if (!cond) break;`` with the compare inverted rather than negated."""
        self.span = cond.span
        leave = self.scalar(self.condition(cond, negated=True))
        self.block.items.append(ir.If(leave, Block([ir.Break(node.span)]), Block(), node.span))

    def for_stmt(self, s: A.For) -> None:
        if s.init is not None:
            self.stmt(s.init)
        trips = _trip_count(s, self.constant_scalar)
        bounded_by = _bounding_conjunct(s, self.constant_scalar) if trips is None else None
        if bounded_by is not None:  # for (...; i < C && cond; ...): at most C trips
            trips = _trip_count(s, self.constant_scalar, bounded_by)
        leaves = _can_leave(s.body) or bounded_by is not None
        loop = ir.Loop(Block(), Block(), None if trips is None or leaves else trips, trips, s.span)

        def body():
            if s.cond is not None:
                self.exit_unless(s.cond, s)
            self.stmt(s.body)

        self.loop(loop, body, lambda: self.rvalue(s.step) if s.step is not None else None)

    def while_stmt(self, cond: A.Expr, body: A.Stmt, node: A.Stmt, post_test: bool) -> None:
        loop = ir.Loop(Block(), Block(), None, None, node.span)
        if post_test:
            self.loop(loop, lambda: self.stmt(body), lambda: self.exit_unless(cond, node))
        else:
            self.loop(loop, lambda: (self.exit_unless(cond, node), self.stmt(body)), lambda: None)

    def loop(self, loop: ir.Loop, body: Callable, continuing: Callable) -> None:
        frame = self.frames[-1] if self.frames else None
        returns_before = frame.returns if frame is not None else 0
        self.loop_depth += 1
        try:
            loop.body = self.nested(body)
            loop.continuing = self.nested(continuing)
        finally:
            self.loop_depth -= 1
        self.span = loop.span
        self.block.items.append(loop)
        if frame is not None and frame.returns > returns_before and self.loop_depth > frame.base_depth:
            flag = self.emit("load", (), 1, local=frame.flag)  # returned inside: leave this loop too
            self.block.items.append(ir.If(flag, Block([ir.Break(loop.span)]), Block(), loop.span))


MAX_COUNTED_TRIPS = 1 << 16


def _bounding_conjunct(s: A.For, value: ConstantScalar) -> A.Expr | None:
    """The conjunct of ``i < C && ...`` (either side, any depth) that alone bounds the loop."""
    pending = [s.cond]
    while pending:
        cond = pending.pop(0)
        if isinstance(cond, A.Binary) and cond.op == "&&":
            pending += [cond.left, cond.right]
        elif cond is not s.cond and _trip_count(s, value, cond) is not None:
            return cond
    return None


def _trip_count(s: A.For, value: ConstantScalar, cond: A.Expr | None = None) -> int | None:
    """Iterations of ``for (i = C0; i <op> C1; i += C2)`` when ``i`` is not written in the body
    (``cond``, if given, stands for the loop's condition)."""
    counter, start = _loop_init(s.init, value)
    cond = s.cond if cond is None else cond
    if counter is None or start is None or not isinstance(cond, A.Binary):
        return None
    if isinstance(cond.left, A.Name) and cond.left.ref is counter:
        op, bound = cond.op, value(cond.right)
    elif isinstance(cond.right, A.Name) and cond.right.ref is counter:
        op, bound = _FLIP.get(cond.op, cond.op), value(cond.left)
    else:
        return None
    step = _loop_step(s.step, counter, value)
    if bound is None or step is None or step == 0 or _writes(s.body, counter):
        return None
    test = {"<": lambda v: v < bound, "<=": lambda v: v <= bound, ">": lambda v: v > bound,
            ">=": lambda v: v >= bound, "!=": lambda v: v != bound}.get(op)
    if test is None:
        return None
    count, v = 0, start
    while test(v):
        count += 1
        v += step
        if count > MAX_COUNTED_TRIPS:
            return None
    return count


def _loop_init(init: A.Stmt | None, value: ConstantScalar) -> tuple[A.Symbol | None, float | None]:
    if isinstance(init, A.DeclStmt) and isinstance(init.decl, A.VarDecl) and len(init.decl.declarators) == 1:
        d = init.decl.declarators[0]
        return d.ref, value(d.init)
    if isinstance(init, A.ExprStmt) and isinstance(init.expr, A.Assign) and init.expr.op == "=" \
            and isinstance(init.expr.target, A.Name):
        return init.expr.target.ref, value(init.expr.value)
    return None, None


def _loop_step(step: A.Expr | None, counter: A.Symbol, value: ConstantScalar) -> float | None:
    if isinstance(step, (A.Postfix, A.Unary)) and step.op in ("++", "--") \
            and isinstance(step.operand, A.Name) and step.operand.ref is counter:
        return 1.0 if step.op == "++" else -1.0
    if isinstance(step, A.Assign) and isinstance(step.target, A.Name) and step.target.ref is counter:
        amount = value(step.value)
        if amount is not None and step.op in ("+=", "-="):
            return amount if step.op == "+=" else -amount
    return None


def _writes(body: A.Stmt, sym: A.Symbol) -> bool:
    for n in _nodes(body):
        target = None
        if isinstance(n, A.Assign):
            target = n.target
        elif isinstance(n, (A.Postfix, A.Unary)) and n.op in ("++", "--"):
            target = n.operand
        elif isinstance(n, A.Call) and n.ref is not None and n.ref.kind == "user" and n.ref.decl is not None:
            for p, a in zip(n.ref.decl.params, n.args):
                if p.direction != "in" and isinstance(a, A.Name) and a.ref is sym:
                    return True
        while isinstance(target, (A.Field, A.Index)):
            target = target.base
        if isinstance(target, A.Name) and target.ref is sym:
            return True
    return False


def _can_leave(body: A.Stmt) -> bool:
    """A break / return in the loop itself (not in a nested loop or switch) can end it early."""
    if isinstance(body, (A.Break, A.Return)):
        return True
    if isinstance(body, (A.For, A.While, A.DoWhile, A.Switch)):
        return any(isinstance(n, A.Return) for n in _nodes(body))
    return any(_can_leave(c) for c in _children(body) if isinstance(c, A.Stmt))
