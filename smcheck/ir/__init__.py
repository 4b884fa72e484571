"""Stages 4-5: the one IR (``nodes``), what each op means (``ops``), the lowering from the typed
AST (``lower``), the well-formedness check (``verify``) and the passes (``passes``)."""
