"""The compiled backend of the interpreter: the IR as generated Python, compiled by numba.

``interp.run(..., backend="numba")`` lands here.  Instead of running each instruction over whole
lane arrays (the numpy backend), this module writes one Python function per program in which
every IR Value component is a float32 scalar variable and every ``If`` / ``Loop`` is a Python
``if`` / ``while``, and lets numba compile it to machine code that runs one 2x2 quad per
iteration of a ``prange`` loop (both cores).  The generated source is kept as a module in the
user's cache folder (:mod:`smcheck.cache`), compiled with numba's ``cache=True``, so a later
process loads the machine code instead of compiling again.  The speed baseline measured such a kernel at about
llvmpipe's speed, where the best hand-written numpy is 5-7x slower.

Semantics are the numpy backend's, lane by lane:

* the four lanes of a quad run the *top-level* code in step (the code is generated once per lane
  and interleaved between derivative instructions), so ``dsx`` / ``dsy`` and the implicit LOD of
  ``texld`` / ``texldb`` / ``texldp`` see the quad's values; inside ``If`` / ``Loop`` each lane
  runs its own control flow (helper lanes too, as on a GPU);
* counters (executed instructions, texture reads), the loop and executed limits, discard and the
  depth clamp follow ``interp.py``; the texture unit is ``sampler.Texture``'s 2D path (footprint
  table, ``lod_model``), written out per lane with the same float32 operations.

What it does not cover falls back to the numpy backend (:func:`unsupported` says why): other
precisions than fp32 (or ``_pp`` rounding), cube / 3D textures, derivatives or implicit-LOD
fetches inside control flow or after a lane may have left, local arrays.

A program of two instructions, as generated (lane 0 of the quad only)::

    %1:2 = input name=uv              v1_0_0 = IN[0, b + 0]; v1_1_0 = IN[1, b + 0]
    %2:1 = add %1.x, %1.y             v2_0_0 = (v1_0_0 + v1_1_0)
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from smcheck.ir import nodes as ir
from smcheck.ir.ops import FLT_MAX, OPS, TEXTURE_OPS
from smcheck.backends.sampler import NONFINITE_TEXEL_LIMIT

_F32 = np.float32
_WRAP_CODE = {"repeat": 0, "clamp": 1, "mirror": 2}
QUADS_PER_TASK = 256  # quads per prange task: small enough to balance two threads
_KERNELS: dict[str, object] = {}  # generated source -> compiled kernel (one compile per program)
_HELPERS: dict[str, object] = {}


def available() -> bool:
    """True when numba can be imported."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


# ================================================================ what the backend covers
def unsupported(program: ir.Program, mode, samplers: Mapping[str, object], quad: int) -> str | None:
    """Why this run cannot use the compiled backend, or None if it can."""
    if mode.dtype is not np.float32 or mode.full is not None:
        return f"precision {mode.name} (the compiled backend computes fp32 only)"
    for inst in ir.instructions(program.body):
        if inst.partial and mode.partial is not None:
            return "_pp results rounded to fp16"
        if inst.op in TEXTURE_OPS:
            tex = samplers.get(inst.attrs.get("sampler"))
            if tex is None:
                return f"no texture bound to sampler '{inst.attrs.get('sampler')}'"
            if tex.dim != "2d":
                return f"{tex.dim} texture"
            if tex.filter != "nearest" and tex.footprint is None:
                return "texture too large for a footprint table"
        if inst.op in ("load", "store") and inst.attrs["local"].array is not None:
            return "local arrays"
        if inst.op not in OPS and inst.op not in ("texkill", "discard"):
            return f"op '{inst.op}'"
        if inst.op in OPS and OPS[inst.op].evaluate is not None and inst.op not in ALU_TEMPLATES:
            return f"op '{inst.op}' has no compiled form (interp_numba.ALU_TEMPLATES)"
    if quad > 1 and not _quad_ops_at_top(program, samplers):
        return "derivatives inside control flow or after a lane may have left"
    return None


def _needs_quad(inst: ir.Inst, samplers) -> bool:
    op = OPS.get(inst.op)
    if op is None:  # "discard", which the numpy backend treats as texkill
        return False
    return op.derivative or op.implicit_lod and samplers[inst.attrs["sampler"]].mipmapped


def _quad_ops_at_top(program: ir.Program, samplers) -> bool:
    """Quad-wide instructions only in top-level code, and none after a possible lane exit."""
    left = False
    for item in program.body.items:
        if isinstance(item, ir.Inst):
            if _needs_quad(item, samplers) and left:
                return False
            left = left or item.op in ("texkill", "discard")
            continue
        if isinstance(item, ir.Return):
            left = True
            continue
        inner = list(ir.walk(ir.Block([item])))
        if any(isinstance(x, ir.Inst) and _needs_quad(x, samplers) for x in inner):
            return False
        left = left or any(isinstance(x, ir.Return) or (isinstance(x, ir.Inst) and x.op in
                                                        ("texkill", "discard")) for x in inner)
    return True


# ================================================================ scalar helpers (compiled)
def _helpers():
    """The njit helpers the generated kernels call (compiled lazily, once per process)."""
    if _HELPERS:
        return _HELPERS
    from numba import njit

    opts = dict(cache=False, error_model="numpy")

    @njit(**opts)
    def vmax(a, b):  # np.maximum: nan if either is nan
        return a if (a > b or a != a) else b

    @njit(**opts)
    def vmin(a, b):  # np.minimum
        return a if (a < b or a != a) else b

    @njit(**opts)
    def sat(x):  # fmin(fmax(x, 0), 1): nan -> 0
        if x > 0:
            return x if x < 1 else _F32(1)
        return _F32(0)

    @njit(**opts)
    def fast_log2(x):
        if not x > 0:
            return _F32(-np.inf)
        m, e = math.frexp(x)
        return _F32((e - 1) + (2.0 * _F32(m) - 1.0))

    @njit(**opts)
    def lam_of(rho2, llvm):
        if llvm:
            return _F32(0.5) * fast_log2(rho2)
        return np.log2(np.sqrt(rho2))

    @njit(**opts)
    def footprint_start(wrap, i, size):
        if wrap == 0:
            return i - np.floor(i / size) * size
        if wrap == 1:
            return min(max(i, _F32(-1)), size - _F32(1)) + _F32(1)
        two = _F32(2) * size
        return i - np.floor(i / two) * two

    @njit(**opts)
    def wrap_index(wrap, i, size):
        if wrap == 0:
            return i - np.floor(i / size) * size
        if wrap == 1:
            return min(max(i, _F32(0)), size - _F32(1))
        two = _F32(2) * size
        m = i - np.floor(i / two) * two
        return (size - _F32(0.5)) - abs(m - size + _F32(0.5))

    @njit(**opts)
    def row_index(f):  # float texel index -> int64 (nan / huge: 0; the row is clipped later)
        if not (f == f) or f > 4e18 or f < -4e18:
            return np.int64(0)
        return np.int64(f)

    @njit(**opts)
    def finite_texel(x, nan_value):  # sampler._finite_texel: nan -> nan_value, ±inf -> ±2^24
        if not (x == x):
            return nan_value
        if x == np.inf:
            return _F32(NONFINITE_TEXEL_LIMIT)
        if x == -np.inf:
            return _F32(-NONFINITE_TEXEL_LIMIT)
        return x

    @njit(inline="always", **opts)
    def at_level(fp, table, wf, hf, wi, off, fpx, fpoff, wrap, nearest, level, s, t):
        w = wf[level]
        h = hf[level]
        if nearest:
            ix = wrap_index(wrap, np.floor(finite_texel(s * w, _F32(0))), w)
            iy = wrap_index(wrap, np.floor(finite_texel(t * h, _F32(0))), h)
            r = row_index(iy) * wi[level] + row_index(ix) + off[level]
            r = 0 if r < 0 else min(r, table.shape[0] - 1)
            return table[r, 0], table[r, 1], table[r, 2], table[r, 3]
        x = finite_texel(s * w - _F32(0.5), _F32(-0.5))
        y = finite_texel(t * h - _F32(0.5), _F32(-0.5))
        x0 = np.floor(x)
        y0 = np.floor(y)
        ax = x - x0
        ay = y - y0
        fx = footprint_start(wrap, x0, w)
        fy = footprint_start(wrap, y0, h)
        r = row_index(fy) * fpx[level] + row_index(fx) + fpoff[level]
        r = 0 if r < 0 else min(r, fp.shape[0] - 1)
        # element reads, not a row view: a view costs a reference count per fetch
        top0 = fp[r, 0] + ax * (fp[r, 4] - fp[r, 0])
        top1 = fp[r, 1] + ax * (fp[r, 5] - fp[r, 1])
        top2 = fp[r, 2] + ax * (fp[r, 6] - fp[r, 2])
        top3 = fp[r, 3] + ax * (fp[r, 7] - fp[r, 3])
        bot0 = fp[r, 8] + ax * (fp[r, 12] - fp[r, 8])
        bot1 = fp[r, 9] + ax * (fp[r, 13] - fp[r, 9])
        bot2 = fp[r, 10] + ax * (fp[r, 14] - fp[r, 10])
        bot3 = fp[r, 11] + ax * (fp[r, 15] - fp[r, 11])
        return (top0 + ay * (bot0 - top0), top1 + ay * (bot1 - top1),
                top2 + ay * (bot2 - top2), top3 + ay * (bot3 - top3))

    @njit(inline="always", **opts)
    def sample2d(fp, table, wf, hf, wi, off, fpx, fpoff, wrap, nearest, mip, max_level, s, t, lam):
        if not mip:
            return at_level(fp, table, wf, hf, wi, off, fpx, fpoff, wrap, nearest, 0, s, t)
        d = lam if lam > 0 else _F32(0)  # fmax / fmin: nan goes to 0
        d = d if d < max_level else _F32(max_level)
        lower = np.floor(d)
        frac = d - lower
        lv0 = np.int64(lower)
        lv1 = min(lv0 + 1, max_level)
        a0, a1, a2, a3 = at_level(fp, table, wf, hf, wi, off, fpx, fpoff, wrap, nearest, lv0, s, t)
        if max_level == 0:
            return a0, a1, a2, a3
        b0, b1, b2, b3 = at_level(fp, table, wf, hf, wi, off, fpx, fpoff, wrap, nearest, lv1, s, t)
        return (a0 + frac * (b0 - a0), a1 + frac * (b1 - a1),
                a2 + frac * (b2 - a2), a3 + frac * (b3 - a3))

    _HELPERS.update(vmax=vmax, vmin=vmin, sat=sat, fast_log2=fast_log2, lam_of=lam_of,
                    sample2d=sample2d)
    return _HELPERS


# ================================================================ code generation
class _Generator:
    """Writes the kernel source for one program (see the module docstring)."""

    def __init__(self, program, samplers, quad, derivatives, limits, input_rows, uniform_rows,
                 outputs):
        self.program, self.samplers, self.quad = program, samplers, quad
        self.fine = derivatives == "fine"
        self.limits = limits
        self.input_rows, self.uniform_rows, self.outputs = input_rows, uniform_rows, outputs
        self.lines: list[str] = []
        self.consts: dict[int, str] = {}  # float32 bits -> name
        self.values: set[tuple[int, int]] = set()
        self.locals: dict[int, int] = {}
        self.tex_index = {name: k for k, name in enumerate(sorted(
            {i.attrs["sampler"] for i in ir.instructions(program.body) if i.op in TEXTURE_OPS}))}
        self.loop_ids = 0
        self.value_ids: dict[int, int] = {}
        self.shared_values: dict[int, tuple] = {}  # renumbered id -> (slot, width, chunk, users)
        self.n_value_slots = 0
        self.local_chunks: dict[int, set] = {}
        self.local_slot: dict[int, int] = {}
        self.n_local_slots = 0
        self.local_ids: dict[int, int] = {}
        self.constant_names: dict[str, object] = {}

    # ------------------------------------------------------------ small pieces
    def emit(self, depth: int, text: str) -> None:
        self.lines.append("    " * depth + text)

    def const(self, x: float) -> str:
        """One name per float32 bit pattern (keyed by the float, 0.0 and -0.0 would share one)."""
        value = np.float32(x)
        key = int(value.view(np.uint32))
        name = self.consts.get(key)
        if name is None:
            name = f"_k{len(self.constant_names)}"
            self.consts[key] = name
            self.constant_names[name] = value
        return name

    def var(self, vid: int, comp: int, lane=None) -> str:
        """Value ids are renumbered by first use, so a recompiled shader reuses its kernel.
        ``lane`` (an expression) reads another lane of the quad from the shared table."""
        vid = self.value_ids.setdefault(vid, len(self.value_ids))
        if lane is not None:
            return f"QV[{self.value_slot(vid) + comp}, {lane}]"
        self.values.add((vid, comp))
        return f"v{vid}_{comp}"

    def value_slot(self, vid: int) -> int:
        return self.shared_values[vid][0]

    def local(self, local: ir.Local) -> int:
        lid = self.local_ids.setdefault(local.id, len(self.local_ids))
        self.locals[lid] = local.width
        if len(self.local_chunks.get(local.id, ())) > 1 and lid not in self.local_slot:
            self.local_slot[lid] = self.n_local_slots
            self.n_local_slots += local.width
        return lid

    def src(self, s: ir.Src, lane=None):
        """A function k -> the expression of the source's component k (width 1 replicates)."""
        comps = s.components
        if isinstance(s.ref, ir.Const):
            vals = np.array(s.ref.values, _F32)[list(comps)]
            if s.abs:
                vals = np.abs(vals)
            if s.neg:
                vals = -vals
            names = [self.const(float(v)) for v in vals]
            return lambda k: names[k if len(names) > 1 else 0]

        def read(k):
            e = self.var(s.ref.id, comps[k if len(comps) > 1 else 0], lane)
            if s.abs:
                e = f"abs({e})"
            return f"(-{e})" if s.neg else e
        return read

    # ------------------------------------------------------------ the kernel
    def _plan_sharing(self, chunks) -> None:
        """Values and locals that cross chunks (or lanes) go through the per-quad tables QV / QL;
        everything else stays in scalar variables."""
        defined, used, local_chunks = {}, {}, {}
        for k, chunk in enumerate(chunks):
            for inst in ir.instructions(ir.Block(chunk)):
                if inst.result is not None:
                    defined[inst.result.id] = (k, inst.result.width)
                for a in inst.args:
                    if isinstance(a.ref, ir.Value):
                        used.setdefault(a.ref.id, set()).add(k)
                if inst.op in ("load", "store"):
                    local_chunks.setdefault(inst.attrs["local"].id, set()).add(k)
            for item in ir.walk(ir.Block(chunk)):
                if isinstance(item, ir.If) and isinstance(item.cond.ref, ir.Value):
                    used.setdefault(item.cond.ref.id, set()).add(k)
            if len(chunk) == 1 and isinstance(chunk[0], ir.Inst) and self.quad > 1 \
                    and _needs_quad(chunk[0], self.samplers):
                for a in chunk[0].args:  # read across the quad's lanes
                    if isinstance(a.ref, ir.Value):
                        used.setdefault(a.ref.id, set()).add(-1)
        slot = 0
        for vid, (k, width) in defined.items():
            if used.get(vid, set()) - {k}:
                renumbered = self.value_ids.setdefault(vid, len(self.value_ids))
                self.shared_values[renumbered] = (slot, width, k, used[vid])
                slot += width
        self.n_value_slots = slot
        self.local_chunks = local_chunks

    def kernel(self) -> str:
        quad = self.quad
        chunks = self._top_chunks()
        self._plan_sharing(chunks)
        body: list[str] = []
        for k, chunk in enumerate(chunks):
            self.lines, self.values = [], set()
            self.locals = {}
            self.block(chunk, None, 4, 0)
            code = self.lines or ["    " * 4 + "pass"]
            body += self._chunk(k, code)
        tex_args = "".join(f", T{k}_{j}" for k in range(max(1, len(self.tex_index))) for j in range(8))
        args = f"IN, U, COV, OUTC, OUTD, DISC, EXE, TEX, LIM{tex_args}"
        cov = " or ".join(f"COV[b + {lane}]" for lane in range(quad))
        head = [f"def kernel(q0, q1, {args}):",
                f"    QV = np.zeros(({max(1, self.n_value_slots)}, {quad}), np.float32)",
                f"    QL = np.zeros(({max(1, self.n_local_slots)}, {quad}), np.float32)",
                f"    ALIVE = np.ones({quad}, np.bool_)",
                "    for q in range(q0, q1):",
                f"        b = q * {quad}",
                f"        if not ({cov}):",
                "            continue",
                "        ALIVE[:] = True",
                "        QL[:] = 0"]
        driver = [f"def drive(nq, chunk, {args}):",
                  "    for c in prange((nq + chunk - 1) // chunk):",
                  f"        kernel(c * chunk, min(nq, c * chunk + chunk), {args})"]
        return "\n".join(head + body) + "\n\n\n" + "\n".join(driver) + "\n"

    def _chunk(self, k: int, code: list[str]) -> list[str]:
        """One top-level chunk for each lane of the quad, with its scalar state around it."""
        out = [f"        for L in range({self.quad}):",
               "            if not ALIVE[L]:",
               "                continue",
               "            alive = True; ex = EXE[b + L]; tx = TEX[b + L]; "
               "lim = np.int64(LIM[b + L]); disc = DISC[b + L]"]
        shared_here = []
        for (vid, comp) in sorted(self.values):
            info = self.shared_values.get(vid)
            if info is not None and info[2] != k:
                out.append(f"            v{vid}_{comp} = QV[{info[0] + comp}, L]")
            else:
                out.append(f"            v{vid}_{comp} = _zero")
                if info is not None:
                    shared_here.append((vid, comp, info[0] + comp))
        local_slots = []
        for lid, width in sorted(self.locals.items()):
            shared = self.local_slot.get(lid)
            for comp in range(width):
                if shared is None:
                    out.append(f"            l{lid}_{comp} = _zero")
                else:
                    out.append(f"            l{lid}_{comp} = QL[{shared + comp}, L]")
                    local_slots.append((lid, comp, shared + comp))
        out.append("            for _once in range(1):")
        out += code
        out.append("            ALIVE[L] = alive; EXE[b + L] = ex; TEX[b + L] = tx; LIM[b + L] = lim; "
                   "DISC[b + L] = disc")
        for vid, comp, slot in shared_here:
            out.append(f"            QV[{slot}, L] = v{vid}_{comp}")
        for lid, comp, slot in local_slots:
            out.append(f"            QL[{slot}, L] = l{lid}_{comp}")
        return out

    def _top_chunks(self) -> list[list]:
        """Top-level items, cut before and after each quad-wide instruction."""
        chunks, current = [], []
        for item in self.program.body.items:
            if isinstance(item, ir.Inst) and self.quad > 1 and _needs_quad(item, self.samplers):
                if current:
                    chunks.append(current)
                chunks.append([item])
                current = []
            else:
                current.append(item)
        if current:
            chunks.append(current)
        return chunks

    # ------------------------------------------------------------ blocks and control flow
    def block(self, items, lane: int, depth: int, loop_depth: int) -> None:
        cost = 0
        pending: list[ir.Inst] = []

        def close():
            nonlocal cost
            if cost:
                self.emit(depth, f"ex += {cost}")
            for inst in pending:
                self.inst(inst, lane, depth)
            pending.clear()
            cost = 0

        for item in items:
            if isinstance(item, ir.Inst) and item.op not in ("texkill", "discard"):
                pending.append(item)
                if OPS[item.op].budget != "none":
                    cost += 1
                continue
            close()
            if isinstance(item, ir.Inst):
                self.kill(item, lane, depth)
            elif isinstance(item, ir.If):
                self.if_(item, lane, depth, loop_depth)
            elif isinstance(item, ir.Loop):
                self.loop(item, lane, depth, loop_depth)
            else:
                self.leave(item, lane, depth, loop_depth)
        close()

    def leave(self, item, lane, depth, loop_depth) -> None:
        self.emit(depth, "ex += 1")
        if isinstance(item, ir.Return):
            self.emit(depth, "alive = False")
        else:
            code = 2 if isinstance(item, ir.Break) else 1
            self.emit(depth, f"st{loop_depth} = {code}")
        self.emit(depth, "break")

    def kill(self, inst: ir.Inst, lane, depth) -> None:
        self.emit(depth, "ex += 1")
        if not inst.args:
            cond = "True"
        else:
            a = self.src(inst.args[0], lane)
            if inst.op == "texkill":
                width = min(3, inst.args[0].width)
                cond = " or ".join(f"{a(k)} < _zero" for k in range(width))
            else:
                cond = f"{a(0)} != _zero"
        self.emit(depth, f"if {cond}:")
        self.emit(depth + 1, "disc = True; alive = False")
        self.emit(depth + 1, "break")

    def if_(self, item: ir.If, lane, depth, loop_depth) -> None:
        self.emit(depth, "ex += 1")
        cond = self.src(item.cond, lane)(0)
        self.emit(depth, f"if {cond} != _zero:")
        mark = len(self.lines)
        self.block(item.then.items, lane, depth + 1, loop_depth)
        if len(self.lines) == mark:
            self.emit(depth + 1, "pass")
        if item.otherwise.items:
            self.emit(depth, "else:")
            mark = len(self.lines)
            self.block(item.otherwise.items, lane, depth + 1, loop_depth)
            if len(self.lines) == mark:
                self.emit(depth + 1, "pass")

    def loop(self, item: ir.Loop, lane, depth, loop_depth) -> None:
        d = loop_depth + 1
        self.loop_ids += 1
        trips, st = f"tr{self.loop_ids}", f"st{d}"
        lim = self.limits
        self.emit(depth, f"{trips} = 0")
        self.emit(depth, "while True:")
        self.emit(depth + 1, f"if {trips} == {lim.max_loop_iterations}:")
        self.emit(depth + 2, "lim |= 1")
        self.emit(depth + 2, "break")
        self.emit(depth + 1, f"{trips} += 1; ex += 1")
        for part in (item.body, item.continuing):
            if part is item.continuing and not part.items:
                continue
            self.emit(depth + 1, f"{st} = 0")
            self.emit(depth + 1, "for _once in range(1):")
            mark = len(self.lines)
            self.block(part.items, lane, depth + 2, d)
            if len(self.lines) == mark:
                self.emit(depth + 2, "pass")
            self.emit(depth + 1, f"if not alive or {st} == 2:")
            self.emit(depth + 2, "break")
        self.emit(depth + 1, f"if ex > {lim.max_executed}:")
        self.emit(depth + 2, "lim |= 2; alive = False")
        self.emit(depth + 2, "break")
        self.emit(depth, "if not alive:")
        self.emit(depth + 1, "break")

    # ------------------------------------------------------------ instructions
    def inst(self, inst: ir.Inst, lane: int, depth: int) -> None:
        op = inst.op
        if op == "input":
            row = self.input_rows[inst.attrs["name"]]
            for c in range(inst.result.width):
                self.emit(depth, f"{self.var(inst.result.id, c, lane)} = IN[{row + c}, b + L]")
            return
        if op == "uniform":
            self.uniform(inst, lane, depth)
            return
        if op == "load":
            lid = self.local(inst.attrs["local"])
            for c in range(inst.result.width):
                self.emit(depth, f"{self.var(inst.result.id, c, lane)} = l{lid}_{c}")
            return
        if op == "store":
            self.store(inst, lane, depth)
            return
        if op == "output":
            self.output(inst, lane, depth)
            return
        if op in TEXTURE_OPS:
            exprs = self.texture(inst, lane, depth)
        elif OPS[op].derivative:
            exprs = self.derivative(inst, lane)
        else:
            exprs = self.alu(inst, lane, depth)
        self.assign(inst, exprs, lane, depth)

    def assign(self, inst: ir.Inst, exprs: list[str], lane: int, depth: int) -> None:
        for c in range(inst.result.width):
            e = exprs[c if len(exprs) > 1 else 0]
            if inst.sat:
                e = f"_sat({e})"
            self.emit(depth, f"{self.var(inst.result.id, c, lane)} = {e}")

    def uniform(self, inst, lane, depth) -> None:
        row = self.uniform_rows[inst.attrs["name"]]
        base = int(inst.attrs.get("register", 0))
        if not inst.args:
            for c in range(inst.result.width):
                self.emit(depth, f"{self.var(inst.result.id, c, lane)} = U[{row[0] + base}, {c}]")
            return
        index = self.src(inst.args[0], lane)(0)
        i = "ui"
        self.emit(depth, f"{i} = np.int64(min(max(np.rint({index}) + {base}, 0), {row[1] - 1}))")
        for c in range(inst.result.width):
            self.emit(depth, f"{self.var(inst.result.id, c, lane)} = U[{row[0]} + {i}, {c}]")

    def store(self, inst, lane, depth) -> None:
        local = inst.attrs["local"]
        lid = self.local(local)
        mask = inst.attrs.get("mask")
        comps = tuple(range(local.width)) if mask is None else tuple(mask)
        src = inst.args[0]
        aligned = src.width == local.width and len(comps) != local.width
        read = self.src(src, lane)
        values = [read(c) if aligned else read(k) for k, c in enumerate(comps)]
        if len(comps) > 1 and src.width > 1:  # read all before writing (a store may read itself)
            tmp = [f"s{k}" for k in range(len(comps))]
            for t, v in zip(tmp, values):
                self.emit(depth, f"{t} = {v}")
            values = tmp
        for c, v in zip(comps, values):
            self.emit(depth, f"l{lid}_{c} = {v}")

    def output(self, inst, lane, depth) -> None:
        target = inst.attrs["target"]
        read = self.src(inst.args[0], lane)
        if target == "depth":
            self.emit(depth, f"OUTD[b + L] = _sat({read(0)})")
            return
        row, width = self.outputs[target]
        for c in range(min(inst.args[0].width, width)):
            self.emit(depth, f"OUTC[{row + c}, b + L] = {read(c)}")

    def derivative(self, inst, lane) -> list[str]:
        if self.quad == 1:
            return ["_zero"] * inst.args[0].width
        x = inst.op == "dsx"
        if self.fine:  # along the lane's own row / column
            a, b = ("L // 2 * 2", "L // 2 * 2 + 1") if x else ("L % 2", "L % 2 + 2")
        else:
            a, b = "0", ("1" if x else "2")
        hi, lo = self.src(inst.args[0], b), self.src(inst.args[0], a)
        return [f"({hi(k)} - {lo(k)})" for k in range(inst.args[0].width)]

    def texture(self, inst, lane, depth) -> list[str]:
        op, name = inst.op, inst.attrs["sampler"]
        tex = self.samplers[name]
        k = self.tex_index[name]
        coord = self.src(inst.args[0], lane)
        s, t = "cs", "ct"
        if op == "texldp":
            w = coord(inst.args[0].width - 1)
            self.emit(depth, f"{s} = {coord(0)} / {w}; {t} = {coord(1)} / {w}")
        else:
            self.emit(depth, f"{s} = {coord(0)}; {t} = {coord(1)}")
        lam = "lam"
        if not tex.mipmapped:
            self.emit(depth, f"{lam} = _zero")
        elif op == "texldl":
            self.emit(depth, f"{lam} = {self.src(inst.args[1], lane)(0)}")
        else:
            if op == "texldd":
                gx, gy = self.src(inst.args[1], lane), self.src(inst.args[2], lane)
                ddx = [gx(0), gx(1)]
                ddy = [gy(0), gy(1)]
            elif self.quad > 1:
                lanes = [self.src(inst.args[0], j) for j in (0, 1, 2)]
                if op == "texldp":
                    w = inst.args[0].width - 1
                    ddx = [f"({lanes[1](c)} / {lanes[1](w)} - {lanes[0](c)} / {lanes[0](w)})"
                           for c in (0, 1)]
                    ddy = [f"({lanes[2](c)} / {lanes[2](w)} - {lanes[0](c)} / {lanes[0](w)})"
                           for c in (0, 1)]
                else:
                    ddx = [f"({lanes[1](c)} - {lanes[0](c)})" for c in (0, 1)]
                    ddy = [f"({lanes[2](c)} - {lanes[0](c)})" for c in (0, 1)]
            else:
                ddx = ddy = None
            if ddx is None:
                self.emit(depth, f"{lam} = _zero")
            else:
                sw, sh = self.const(float(tex.width_f[0])), self.const(float(tex.height_f[0]))
                self.emit(depth, f"gx0 = {ddx[0]} * {sw}; gx1 = {ddx[1]} * {sh}")
                self.emit(depth, f"gy0 = {ddy[0]} * {sw}; gy1 = {ddy[1]} * {sh}")
                self.emit(depth, f"{lam} = _lam(_vmax(gx0 * gx0 + gx1 * "
                                 f"gx1, gy0 * gy0 + gy1 * gy1), "
                                 f"{tex.lod_model == 'llvmpipe'})")
            if op == "texldb":
                self.emit(depth, f"{lam} = {lam} + {self.src(inst.args[1], lane)(0)}")
        out = [f"r{c}" for c in range(4)]
        args = (", ".join(f"T{k}_{j}" for j in range(8)) + f", {_WRAP_CODE[tex.wrap]}, {tex.filter == 'nearest'}, {tex.mipmapped}, "
                f"{tex.max_level}")
        self.emit(depth, f"{', '.join(out)} = _sample2d({args}, {s}, {t}, {lam})")
        self.emit(depth, "tx += 1")
        return out

    def alu(self, inst: ir.Inst, lane: int, depth: int) -> list[str]:
        """The result components of an ALU op, from its template in :data:`ALU_TEMPLATES`."""
        template = ALU_TEMPLATES.get(inst.op)
        if template is None:  # unsupported() sends such programs to numpy first
            raise NotImplementedError(f"no compiled form of op '{inst.op}'")
        return template(self, [self.src(s, lane) for s in inst.args], inst.args, depth)


# ================================================================ the ALU ops, spelled out
# Each op's meaning a second time (ops.OPS[op].evaluate is the first): the same float32 operations
# in the same order as the numpy backend, so results are bit-identical
# (tests/test_interp_numba.py runs every op against numpy).  A template gets the generator, one
# reader per source (component k -> expression, width-1 sources replicate), the Srcs and the
# indentation depth, and returns one expression per result component.
_ONE, _ZERO = "_one", "_zero"


def _per_component(fn):
    """A template applying ``fn`` (expressions -> expression) to each component (widest source)."""
    def template(gen, args, srcs, depth):
        width = max(s.width for s in srcs)
        return [fn(*(a(c) for a in args)) for c in range(width)]
    return template


def _dot_product(n: int, a, b) -> str:
    """a.x*b.x + a.y*b.y + ... left to right, starting from +0 like numpy's ``sum`` (so a sum of
    -0 products is +0, not -0)."""
    e = f"({_ZERO} + {a(0)} * {b(0)})"
    for c in range(1, n):
        e = f"({e} + {a(c)} * {b(c)})"
    return e


def _nrm(gen, args, srcs, depth):
    (a,) = args
    gen.emit(depth, f"nf = _vmin({_ONE} / np.sqrt({_dot_product(3, a, a)}), "
                    f"{gen.const(FLT_MAX)})")
    return [f"({a(c)} * nf)" for c in range(3)]


def _crs(gen, args, srcs, depth):
    a, b = args
    return [f"({a(1)} * {b(2)} - {a(2)} * {b(1)})", f"({a(2)} * {b(0)} - {a(0)} * {b(2)})",
            f"({a(0)} * {b(1)} - {a(1)} * {b(0)})"]


def _float64_once(call: str):
    """A transcendental in float64, rounded once to float32 (interp.py does the same)."""
    return lambda *xs: f"np.float32({call.format(*(f'np.float64({x})' for x in xs))})"


ALU_TEMPLATES = {
    **{op: _per_component(fn) for op, fn in {
        "mov": lambda a: a,
        "abs": lambda a: f"abs({a})",
        "add": lambda a, b: f"({a} + {b})",
        "mul": lambda a, b: f"({a} * {b})",
        "mad": lambda a, b, c: f"({a} * {b} + {c})",  # not fused: numpy rounds the product
        "rcp": lambda a: f"({_ONE} / {a})",
        "rsq": lambda a: f"({_ONE} / np.sqrt(abs({a})))",
        "exp": _float64_once("np.exp2({0})"),
        "log": _float64_once("np.log2(abs({0}))"),
        "pow": _float64_once("np.power(abs({0}), {1})"),
        "frc": lambda a: f"({a} - np.floor({a}))",
        "min": lambda a, b: f"_vmin({a}, {b})",
        "max": lambda a, b: f"_vmax({a}, {b})",
        "cmp": lambda a, b, c: f"({b} if {a} >= {_ZERO} else {c})",
        "lrp": lambda a, b, c: f"({a} * {b} + ({_ONE} - {a}) * {c})",
        # a bool converted to 1.0 / 0.0: no branch, so fewer blocks for numba to compile
        "slt": lambda a, b: f"np.float32({a} < {b})",
        "sge": lambda a, b: f"np.float32({a} >= {b})",
        "seq": lambda a, b: f"np.float32({a} == {b})",
        "sne": lambda a, b: f"np.float32({a} != {b})",
    }.items()},
    "dp3": lambda gen, args, srcs, depth: [_dot_product(3, *args)],
    "dp4": lambda gen, args, srcs, depth: [_dot_product(4, *args)],
    "dp2add": lambda gen, args, srcs, depth: [f"({_dot_product(2, args[0], args[1])} + {args[2](0)})"],
    "nrm": _nrm,
    "sincos": lambda gen, args, srcs, depth: [_float64_once("np.cos({0})")(args[0](0)),
                                              _float64_once("np.sin({0})")(args[0](0))],
    "crs": _crs,
    "vec": lambda gen, args, srcs, depth: [a(c) for a, s in zip(args, srcs) for c in range(s.width)],
}


def generated_ops() -> frozenset[str]:
    """The ops the generator can compile from a template (every op with an ``evaluate``)."""
    return frozenset(ALU_TEMPLATES)


# ================================================================ entry point
def execute(program: ir.Program, data: dict, uniforms: dict, samplers: Mapping[str, object],
            result, quad: int, limits, derivatives: str) -> None:
    """Run ``program`` over every lane of ``result`` (an ``interp.RunResult`` of zeros) in place."""
    n = result.covered.size
    input_rows, rows = {}, []
    for name, arr in data.items():
        input_rows[name] = sum(r.shape[0] for r in rows)
        rows.append(arr)
    IN = np.ascontiguousarray(np.concatenate(rows) if rows else np.zeros((1, n), _F32), _F32)
    uniform_rows, regs = {}, []
    for name, arr in uniforms.items():
        uniform_rows[name] = (sum(r.shape[0] for r in regs), arr.shape[0])
        regs.append(arr[:, :4] if arr.shape[1] >= 4 else np.pad(arr, ((0, 0), (0, 4 - arr.shape[1]))))
    U = np.ascontiguousarray(np.concatenate(regs) if regs else np.zeros((1, 4), _F32), _F32)
    outputs, total = {}, 0
    for target, values in result.colors.items():
        outputs[target] = (total, values.shape[0])
        total += values.shape[0]
    gen = _Generator(program, samplers, quad, derivatives, limits, input_rows, uniform_rows, outputs)
    source = gen.kernel()
    kernel = _compile(source, gen.constant_names)
    OUTC = np.zeros((max(total, 1), n), _F32)
    OUTD = np.zeros(n, _F32)
    tables = tuple(_texture_arrays(samplers[name]) for name in sorted(gen.tex_index, key=gen.tex_index.get))
    if not tables:  # numba needs a typed tuple: a dummy texture nobody reads
        tables = (_texture_arrays(None),)
    kernel(n // quad, QUADS_PER_TASK, IN, U, np.ascontiguousarray(result.covered), OUTC, OUTD, result.discarded,
           result.executed, result.texture_reads, result.limit_hit,
           *(array for table in tables for array in table))
    for target, (row, width) in outputs.items():
        result.colors[target][:] = OUTC[row:row + width]
    if result.depth is not None:
        result.depth[:] = OUTD


def _texture_arrays(tex):
    if tex is None:
        z = np.zeros(1, _F32)
        zi = np.zeros(1, np.int64)
        return (np.zeros((1, 16), _F32), np.zeros((1, 4), _F32), z, z, zi, zi, zi, zi)
    fp = tex.footprint if tex.footprint is not None else np.zeros((1, 16), _F32)
    fpx = getattr(tex, "fp_extent_x", np.zeros(1, np.int64))
    fpoff = getattr(tex, "fp_offset", np.zeros(1, np.int64))
    return (fp, tex.table, tex.width_f.astype(_F32), tex.height_f.astype(_F32),
            tex.width_i.astype(np.int64), tex.offset.astype(np.int64), fpx.astype(np.int64),
            fpoff.astype(np.int64))


def _compile(source: str, constants: dict):
    key = source + repr(sorted((k, float(v)) for k, v in constants.items()))
    kernel = _KERNELS.get(key)
    if kernel is not None:
        return kernel
    module = _kernel_module(source, constants)
    if module is not None:
        kernel = module.drive
    else:
        kernel = _compile_in_memory(source, constants)
    _KERNELS[key] = kernel
    return kernel


def _namespace(constants: dict) -> dict:
    """The globals a generated kernel reads: numpy, prange, the helpers, its constants."""
    from numba import prange

    helpers = _helpers()
    return {"np": np, "prange": prange, "_one": _F32(1), "_zero": _F32(0),
            "_vmax": helpers["vmax"], "_vmin": helpers["vmin"], "_sat": helpers["sat"],
            "_lam": helpers["lam_of"], "_sample2d": helpers["sample2d"], **constants}


def _compile_in_memory(source: str, constants: dict):
    from numba import njit

    namespace = _namespace(constants)
    exec(compile(source, "<smcheck numba kernel>", "exec"), namespace)
    namespace["kernel"] = njit(error_model="numpy", cache=False)(namespace["kernel"])
    return njit(parallel=True, error_model="numpy", cache=False)(namespace["drive"])


# ---------------------------------------------------------------- kernels kept on disk
#: The generated module's header: the globals come from :func:`_namespace` (set before the
#: kernel is first called); numba caches the compiled code next to the file (``cache=True``).
_MODULE_HEADER = """\
# Generated by smcheck.backends.interp_numba for one program; safe to delete.
from numba import njit

from smcheck.backends.interp_numba import _module_globals

globals().update(_module_globals(__name__))
"""


def _kernel_module(source: str, constants: dict):
    """The kernel as an importable module in the user's cache folder, so that numba's on-disk
    cache (which needs a source file) compiles each program once, not once per process; None
    when the cache is off or the folder is unusable (then the kernel is compiled in memory)."""
    import hashlib
    import importlib.util
    import sys

    from smcheck import cache

    if not cache.enabled():
        return None
    import numba

    text = _MODULE_HEADER + "\n\n" + _decorated(source)
    digest = hashlib.sha256("\0".join((cache.tool_fingerprint(), numba.__version__, text,
                                        _constants_text(constants))).encode()).hexdigest()[:32]
    name = f"smcheck_kernel_{digest}"
    path = cache.cache_dir() / "numba" / f"{name}.py"
    _PENDING[name] = constants
    try:
        if not path.is_file():
            cache.write_atomically(path, text.encode())
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    except Exception:  # unwritable folder, a broken file: compile in memory instead
        sys.modules.pop(name, None)
        return None
    finally:
        _PENDING.pop(name, None)
    return module


_PENDING: dict[str, dict] = {}  # module name -> its constants, while the module is imported


def _module_globals(name: str) -> dict:
    """What a generated module needs besides numba: called by the module itself on import."""
    return _namespace(_PENDING[name])


def _decorated(source: str) -> str:
    """The generated functions with numba's decorators, cached on disk."""
    return (source.replace("def kernel(", '@njit(error_model="numpy", cache=True)\ndef kernel(', 1)
                  .replace("def drive(", '@njit(parallel=True, error_model="numpy", cache=True)\ndef drive(', 1))


def _constants_text(constants: dict) -> str:
    """The constants' exact bit patterns (their values are not in the source, only their names)."""
    return " ".join(f"{k}={np.float32(v).view(np.uint32):08x}" for k, v in sorted(constants.items()))


def kernel_source(program: ir.Program, samplers, *, quad: int = 4, derivatives: str = "fine",
                  limits=None) -> str:
    """The generated source for ``program`` (for reading and debugging)."""
    from smcheck.backends.limits import Limits

    limits = limits or Limits.for_profile(program.profile)
    rows = {name: 4 * k for k, name in enumerate(program.inputs)}
    urows = {name: (k, 1) for k, name in enumerate(program.uniforms)}
    outs = {t: (4 * k, w) for k, (t, w) in enumerate(program.outputs.items())}
    return _Generator(program, samplers, quad, derivatives, limits, rows, urows, outs).kernel()
