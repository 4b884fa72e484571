"""Direct3D 9 back end: profiles and slot costs as data (``profiles``, ``data/``), the cost model
and register allocation (``cost``, ``regalloc``), the budget report (``budget``, ``scene_budget``)
and the assembly emitter (``emit_asm``)."""
