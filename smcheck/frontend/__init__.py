"""Stages 1-3: shader text -> preprocessed text -> AST -> typed AST.

``preprocess`` (directives, macros, a line map back to the source) -> ``parse`` + ``glsl.lark``
(lark LALR into ``glsl_ast`` nodes) -> ``typecheck`` (types, overloads from ``builtins``) ;
``load`` chains them (``load_shader``, ``compile_source``).
"""
