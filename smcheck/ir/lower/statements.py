"""Statements: blocks, local declarations, ``if``, ``switch``, jumps, ``return``, ``discard``.

``if`` becomes an :class:`~smcheck.ir.nodes.If`; ``discard`` is ``texkill -1.0``.  A ``switch``
whose every case ends in ``break`` becomes an if-chain on the selector, as fxc compiles it;
otherwise (fallthrough, a conditional ``break``) its body is a loop run once, left by ``break``,
with a flag saying the case before fell through.  A ``return`` stores the result and sets the
function's "returned" flag (and breaks inside a loop); :meth:`StatementLowering.stmt_list` puts
what follows an ``if`` that returns into the arm that does not (``inlining``).  Loops are in
``loops``.
"""

from __future__ import annotations

from dataclasses import dataclass

from smcheck.diagnostics import Span
from smcheck.frontend import glsl_ast as A
from smcheck.ir import nodes as ir
from smcheck.ir.lower.builder import Builder, _children, _key, _nodes
from smcheck.ir.lower.constants import ConstantScalar
from smcheck.ir.lower.storage import _needs_storage
from smcheck.ir.nodes import Block, Inst, Src
from smcheck.ir.passes.util import const_src, negate


class StatementLowering(Builder):
    """Statements other than loops."""

    def stmt(self, s: A.Stmt) -> None:
        self.span = s.span
        if isinstance(s, A.Block):
            self.stmt_list(s.stmts)
        elif isinstance(s, A.DeclStmt):
            if isinstance(s.decl, A.VarDecl):
                self.local_decl(s.decl)
        elif isinstance(s, A.ExprStmt):
            if s.expr is not None:
                self.rvalue(s.expr)
        elif isinstance(s, A.If):
            self.if_stmt(s)
        elif isinstance(s, A.For):
            self.for_stmt(s)
        elif isinstance(s, A.While):
            self.while_stmt(s.cond, s.body, s, post_test=False)
        elif isinstance(s, A.DoWhile):
            self.while_stmt(s.cond, s.body, s, post_test=True)
        elif isinstance(s, A.Break):
            self.block.items.append(ir.Break(s.span))
        elif isinstance(s, A.Continue):
            self.block.items.append(ir.Continue(s.span))
        elif isinstance(s, A.Discard):
            self.emit("texkill", (const_src([-1.0]),), None)
        elif isinstance(s, A.Return):
            self.return_stmt(s)
        elif isinstance(s, A.Switch):
            self.switch_stmt(s)
        else:
            raise self.fail(f"unsupported statement {type(s).__name__}", s)

    def stmt_list(self, stmts) -> None:
        """Statements in order; after one that may return, the rest runs only where it did not.

        fxc's listings (docs/cost-model.md, "Early returns") show the rest of a block going into
        the arm of an ``if`` that does not return, so a guard clause costs one select per
        result and no "returned" flag::

            if (x < 0.25) return a;          ->   if (x < 0.25) { result = a }
            if (x < 0.5) return b;                else if (x < 0.5) { result = b }
            return c;                             else { result = c }

        Inside a loop of the function a return breaks (``return_stmt``).  At the function's own
        level a statement that returns on some paths only (a loop, a switch, an ``if`` whose arms
        both may fall through) is followed by the rest guarded by the "returned" flag.
        """
        frame = self.frames[-1] if self.frames else None
        for n, s in enumerate(stmts):
            if frame is None or not frame.wrapper or not _returns_inside(s):
                self.stmt(s)
                continue
            rest = list(stmts[n + 1:])
            if isinstance(s, A.If) and (_always_returns(s.then) or _always_returns(s.otherwise)):
                self.if_with_rest(s, rest)
                return
            self.stmt(s)
            if rest and not _always_returns(s) and self.loop_depth == frame.base_depth:
                self.span = s.span
                returned = self.emit("load", (), 1, local=frame.flag)
                otherwise = self.nested(lambda rest=rest: self.stmt_list(rest))
                self.block.items.append(ir.If(returned, Block(), otherwise, s.span))
            return

    def if_with_rest(self, s: A.If, rest: list) -> None:
        """``if (c) {... return} rest`` -> ``if (c) {... return} else {rest}`` (either arm)."""
        cond = self.scalar(self.rvalue(s.cond))

        def arm(body: A.Stmt | None) -> None:
            if body is not None:
                self.stmt(body)
            if body is None or not _always_returns(body):
                self.stmt_list(rest)
        then = self.nested(lambda: arm(s.then))
        otherwise = self.nested(lambda: arm(s.otherwise))
        self.span = s.span
        self.block.items.append(ir.If(cond, then, otherwise, s.span))

    def local_decl(self, decl: A.VarDecl) -> None:
        for d in decl.declarators:
            sym = d.ref
            if sym is None or sym.kind == "const" and not _needs_storage(sym):
                continue
            place = self.new_storage(sym.name, sym.type, d.span)
            self.storage[_key(sym)] = place
            if d.init is not None:
                self.span = d.span
                self.store_tree(place, self.rvalue(d.init), sym.type)

    def if_stmt(self, s: A.If) -> None:
        cond = self.scalar(self.rvalue(s.cond))
        then = self.nested(lambda: self.stmt(s.then))
        otherwise = self.nested(lambda: self.stmt(s.otherwise)) if s.otherwise is not None else Block()
        self.span = s.span
        self.block.items.append(ir.If(cond, then, otherwise, s.span))

    def switch_stmt(self, s: A.Switch) -> None:
        """A switch becomes an if-chain on the selector, as fxc compiles it.

        When every case ends in its one ``break`` (no fallthrough, no other way out)::

            switch (b) { case 0: x = .2; break; case 1: case 2: x = .5; break; default: x = 1.; }
            ->  if (b == 0) {x = .2} else if (b == 1 || b == 2) {x = .5} else {x = 1.}

        Otherwise the body runs inside a loop-once that ``break`` leaves, and a case runs when its
        label matches or the case before it fell through (a flag local).
        """
        selector = self.scalar(self.rvalue(s.selector))
        cases = _switch_cases(s, self.constant_scalar)
        if _breaks_only_at_case_ends(cases):
            self.switch_chain(selector, cases, s)
        else:
            self.switch_fallthrough(selector, cases, s)

    def case_matches(self, selector: Src, case: "_Case", every_value: list[float]) -> Src:
        """1.0 when ``selector`` is one of the case's labels (default: none of the switch's)."""
        values = every_value if case.is_default else case.values
        hit = None
        for v in values:
            eq = self.emit("seq", (selector, const_src([v])), 1)
            hit = eq if hit is None else self.emit("max", (hit, eq), 1)
        if hit is None:  # default of a switch with no case labels
            return const_src([1.0])
        return self.emit("add", (negate(hit), const_src([1.0])), 1) if case.is_default else hit

    def switch_chain(self, selector: Src, cases: list["_Case"], s: A.Switch) -> None:
        default = next((c for c in cases if c.is_default), None)
        chain = [c for c in cases if not c.is_default]
        otherwise = self.nested(lambda: self.case_body(default)) if default is not None else Block()
        every_value = [v for c in cases for v in c.values]
        for case in reversed(chain):  # built inside out: the first case is the outermost If
            then = self.nested(lambda: self.case_body(case))
            items = self.nested(lambda: self.block.items.append(
                ir.If(self.case_matches(selector, case, every_value), then, otherwise, case.span)))
            otherwise = items
        self.span = s.span
        self.block.items.extend(otherwise.items)

    def case_body(self, case: "_Case") -> None:
        self.stmt_list([stmt for stmt in case.stmts if not isinstance(stmt, A.Break)])

    def switch_fallthrough(self, selector: Src, cases: list["_Case"], s: A.Switch) -> None:
        for stmt in _nodes(s):
            if isinstance(stmt, A.Continue) and _binds_to_switch(s, stmt):
                raise self.fail("'continue' inside a switch whose cases fall through is not supported by "
                                "smcheck (only switches whose every case ends in 'break')", stmt)
        fell = self.new_local("switch.fell", 1)
        every_value = [v for c in cases for v in c.values]
        self.block.items.append(Inst("store", (const_src([0.0]),), None, attrs={"local": fell}, span=s.span))

        def body():
            for i, case in enumerate(cases):
                self.span = case.span
                run = self.case_matches(selector, case, every_value)
                if i > 0:
                    run = self.emit("max", (run, self.emit("load", (), 1, local=fell)), 1)
                then = self.nested(lambda: (
                    self.block.items.append(Inst("store", (const_src([1.0]),), None, attrs={"local": fell},
                                                 span=case.span)),
                    [self.stmt(x) for x in case.stmts]))
                self.block.items.append(ir.If(run, then, Block(), case.span))
            self.block.items.append(ir.Break(s.span))

        self.loop(ir.Loop(Block(), Block(), None, 1, s.span), body, lambda: None)

    def return_stmt(self, s: A.Return) -> None:
        frame = self.frames[-1]
        value = self.rvalue(s.value) if s.value is not None else None
        if not frame.wrapper:
            frame.tail_value = value
            return
        if value is not None:
            self.store_tree(frame.ret, value, None)
        frame.returns += 1
        self.block.items.append(Inst("store", (const_src([1.0]),), None, attrs={"local": frame.flag},
                                     span=s.span))  # unread (and removed) unless a guard needs it
        if self.loop_depth > frame.base_depth:
            self.block.items.append(ir.Break(s.span))


@dataclass
class _Case:
    """The statements after one run of adjacent labels of a switch (``case 1: case 2: ...``)."""

    span: Span
    values: list[float]
    is_default: bool
    stmts: list[A.Stmt]


def _returns_inside(stmt: A.Stmt) -> bool:
    return any(isinstance(n, A.Return) for n in _nodes(stmt))


def _always_returns(stmt: A.Stmt | None) -> bool:
    """Every path through ``stmt`` ends in a ``return`` (loops and switches are not looked into)."""
    if isinstance(stmt, A.Return):
        return True
    if isinstance(stmt, A.Block):
        for inner in stmt.stmts:
            if _always_returns(inner):
                return True
            if isinstance(inner, (A.Break, A.Continue)):
                return False
        return False
    if isinstance(stmt, A.If):
        return _always_returns(stmt.then) and _always_returns(stmt.otherwise)
    return False


def _switch_cases(s: A.Switch, value: ConstantScalar) -> list[_Case]:
    cases: list[_Case] = []
    for stmt in s.body:
        if isinstance(stmt, A.CaseLabel):
            if not cases or cases[-1].stmts:
                cases.append(_Case(stmt.span, [], False, []))
            if stmt.value is None:
                cases[-1].is_default = True
            else:
                cases[-1].values.append(value(stmt.value))
        elif cases:
            cases[-1].stmts.append(stmt)
    return cases


def _breaks_only_at_case_ends(cases: list[_Case]) -> bool:
    """Every case but the last ends in ``break`` (or another jump) and none breaks anywhere else."""
    for i, case in enumerate(cases):
        ends_in_break = bool(case.stmts) and isinstance(case.stmts[-1], A.Break)
        jumps = bool(case.stmts) and isinstance(case.stmts[-1], (A.Break, A.Return, A.Continue))
        if not jumps and i < len(cases) - 1:
            return False
        inner = case.stmts[:-1] if ends_in_break else case.stmts
        if any(_leaves_switch(x) for x in inner):
            return False
    return True


def _leaves_switch(stmt: A.Stmt) -> bool:
    """A ``break`` in ``stmt`` that would leave the enclosing switch."""
    if isinstance(stmt, A.Break):
        return True
    if isinstance(stmt, (A.For, A.While, A.DoWhile, A.Switch)):
        return False
    return any(_leaves_switch(c) for c in _children(stmt) if isinstance(c, A.Stmt))


def _binds_to_switch(s: A.Switch, target: A.Continue) -> bool:
    """``target`` is a continue in ``s`` that no loop inside ``s`` takes first."""
    def search(node) -> bool:
        if node is target:
            return True
        if isinstance(node, (A.For, A.While, A.DoWhile)):
            return False
        return any(search(c) for c in _children(node))
    return any(search(x) for x in s.body)
