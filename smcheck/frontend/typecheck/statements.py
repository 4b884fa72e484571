"""Statements: blocks and their scopes, conditions, loops, switch, jumps and returns.

Every sub-statement gets a scope of its own, a condition must be a scalar ``bool``, ``break`` and
``continue`` need an enclosing loop (``break`` also a switch), a ``return`` value must convert to
the function's return type.  A switch selector is a scalar ``int`` and its labels distinct
constant ints with at most one ``default``.  An ``else if`` chain is checked link by link in a
loop, so its length costs no recursion.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

from smcheck.diagnostics import Span
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.typecheck.checker import CheckerBase, is_error
from smcheck.frontend.typecheck.constants import fold, is_constant
from smcheck.frontend.types import BOOL, INT, VOID


class StatementChecker(CheckerBase):
    """Every statement kind, one ``_stmt_<Node>`` method each."""

    def stmt(self, s: A.Stmt) -> A.Stmt:
        method: Callable = getattr(self, f"_stmt_{type(s).__name__}")
        return method(s)

    def _stmt_Block(self, s: A.Block) -> A.Block:
        self.push_scope()
        stmts = tuple(self.stmt(x) for x in s.stmts)
        self.pop_scope()
        return replace(s, stmts=stmts)

    def _stmt_DeclStmt(self, s: A.DeclStmt) -> A.DeclStmt:
        d = s.decl
        if isinstance(d, A.VarDecl):
            return replace(s, decl=self._var_decl(d, is_global=False))
        if isinstance(d, A.StructDecl):
            return replace(s, decl=self._struct_decl(d)[1])
        if isinstance(d, A.InterfaceBlock):
            return replace(s, decl=self._interface_block(d))
        return replace(s, decl=self._precision_decl(d))

    def _stmt_ExprStmt(self, s: A.ExprStmt) -> A.ExprStmt:
        return s if s.expr is None else replace(s, expr=self.expr(s.expr))

    def _stmt_If(self, s: A.If) -> A.If:
        """An ``if / else if / ... / else`` chain is checked link by link in a loop, so its length
        costs no recursion.  An ``else if`` needs no scope of its own: an ``if`` declares nothing."""
        links: list[tuple[A.If, A.Expr, A.Stmt]] = []
        while True:
            links.append((s, self.condition(s.cond, "if"), self._nested(s.then)))
            if not isinstance(s.otherwise, A.If):
                break
            s = s.otherwise
        typed = self._nested(s.otherwise) if s.otherwise is not None else None
        for link, cond, then in reversed(links):
            typed = replace(link, cond=cond, then=then, otherwise=typed)
        return typed

    def _nested(self, s: A.Stmt) -> A.Stmt:
        """A sub-statement that is not a block still gets its own scope (``if (c) float x;``)."""
        if isinstance(s, A.Block):
            return self.stmt(s)
        self.push_scope()
        out = self.stmt(s)
        self.pop_scope()
        return out

    def _loop_body(self, s: A.Stmt) -> A.Stmt:
        self.loop_depth += 1
        body = self._nested(s)
        self.loop_depth -= 1
        return body

    def _stmt_For(self, s: A.For) -> A.For:
        self.push_scope()
        init = self.stmt(s.init) if s.init is not None else None
        cond = self.condition(s.cond, "for") if s.cond is not None else None
        step = self.expr(s.step) if s.step is not None else None
        body = self._loop_body(s.body)
        self.pop_scope()
        return replace(s, init=init, cond=cond, step=step, body=body)

    def _stmt_While(self, s: A.While) -> A.While:
        cond = self.condition(s.cond, "while")
        return replace(s, cond=cond, body=self._loop_body(s.body))

    def _stmt_DoWhile(self, s: A.DoWhile) -> A.DoWhile:
        body = self._loop_body(s.body)
        return replace(s, body=body, cond=self.condition(s.cond, "do-while"))

    def _stmt_Break(self, s: A.Break) -> A.Break:
        if self.loop_depth == 0 and self.switch_depth == 0:
            self.error(s.span, "'break' outside a loop or switch")
        return s

    def _stmt_Switch(self, s: A.Switch) -> A.Switch:
        """The selector is a scalar int; labels are distinct constant ints; one default at most;
        no statement comes before the first label.  The body is one scope."""
        selector = self.expr(s.selector)
        if not is_error(selector.ty) and selector.ty != INT:
            self.error(selector.span, f"switch selector must be a scalar integer, not '{selector.ty}'")
        if s.body and not isinstance(s.body[0], A.CaseLabel):
            self.error(s.body[0].span, "statement before the first 'case' or 'default' label of a switch",
                       "E-syntax")
        self.push_scope()
        self.switch_depth += 1
        seen: dict[Any, Span] = {}
        body = []
        for stmt in s.body:
            body.append(self._case_label(stmt, seen) if isinstance(stmt, A.CaseLabel) else self.stmt(stmt))
        self.switch_depth -= 1
        self.pop_scope()
        return replace(s, selector=selector, body=tuple(body))

    def _case_label(self, label: A.CaseLabel, seen: dict) -> A.CaseLabel:
        """``seen`` maps each label value checked so far (None for default) to its span."""
        if label.value is None:
            if None in seen:
                self.error(label.span, "more than one 'default' label in a switch", "E-switch")
            seen.setdefault(None, label.span)
            return label
        value = self.expr(label.value)
        if is_error(value.ty):
            return replace(label, value=value)
        if value.ty != INT:
            self.error(value.span, f"case label must be a scalar integer, not '{value.ty}'", "E-switch")
        elif not is_constant(value) or fold(value) is None:
            self.error(value.span, "case label must be a constant integer expression", "E-switch")
        else:
            number = fold(value)
            if number in seen:
                first = seen[number]
                self.error(value.span, f"duplicate case label '{number}' (first used at line {first.line})",
                           "E-switch")
            seen.setdefault(number, label.span)
        return replace(label, value=value)

    def _stmt_CaseLabel(self, s: A.CaseLabel) -> A.CaseLabel:
        self.error(s.span, "'case' or 'default' label outside a switch statement", "E-syntax")
        return s

    def _stmt_Continue(self, s: A.Continue) -> A.Continue:
        if self.loop_depth == 0:
            self.error(s.span, "'continue' outside a loop")
        return s

    def _stmt_Discard(self, s: A.Discard) -> A.Discard:
        return s  # smcheck only checks fragment shaders, where discard is always allowed

    def _stmt_Return(self, s: A.Return) -> A.Return:
        value = self.expr(s.value) if s.value is not None else None
        expected = self.return_type
        if expected is None or is_error(expected):
            return replace(s, value=value)
        if value is None:
            if expected != VOID:
                self.error(s.span, f"'return' without a value in a function returning '{expected}'", "E-return")
        elif expected == VOID:
            self.error(s.span, "'return' with a value in a function returning 'void'", "E-return")
        elif not is_error(value.ty) and not self.convertible(value.ty, expected):
            self.error(value.span, f"cannot convert return value from '{value.ty}' to '{expected}'", "E-return")
        return replace(s, value=value)

    def condition(self, cond: A.Expr, what: str) -> A.Expr:
        typed = self.expr(cond)
        if not is_error(typed.ty) and typed.ty != BOOL:
            self.error(typed.span, f"'{what}' condition must be a scalar bool, not '{typed.ty}'")
        return typed
