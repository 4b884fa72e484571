"""The CPU emulator: runs an ``ir.Program`` over pixel lanes with numpy.

:func:`run` executes a fragment program for many pixels at once, the way a GPU's SIMD units do,
with the semantics of a D3D9 profile: float32 (or fp24 / fp16 / fp64, see ``precision.py``)
rounding of every result, ``_sat``, quad derivatives, the texture unit of ``sampler.py`` and the
profile's run-time limits.  docs/interpreter.md explains the design; in short:

* **Lanes** come in 2x2 quads: lanes 4k..4k+3 are (x0,y0), (x1,y0), (x0,y1), (x1,y1) of one quad
  (window coordinates, y up).  Implicit texture LOD uses *coarse* quad differences:
  ddx = v[x1,y0] - v[x0,y0], ddy = v[x0,y1] - v[x0,y0], shared by the four lanes.  ``dsx`` /
  ``dsy`` are *fine* by default, per row / per column (ddx of a lane = the difference along its
  own row), which is what llvmpipe computes for dFdx / dFdy (measured, docs/equivalence.md);
  ``derivatives='coarse'`` makes them one per quad.
* **Backends**: ``backend='numpy'`` (this module) or ``'numba'`` (``interp_numba.py``: the
  program compiled to per-quad machine code, same results bit for bit, falls back to numpy for
  what it does not cover).
* **Frames**: values live in a frame, a set of whole quads of the tile.  An ``If`` runs each side
  in a frame of only the quads that take it (the other lanes of such a quad ride along as
  *passengers*: they compute, for derivatives, but their effects are masked); lanes that leave
  (break / continue / return / texkill) drop out, and a loop or a narrowed block gathers a
  smaller frame only when fewer than half of its quads are still running.  Values from an outer frame are gathered lazily, only when
  an instruction reads them.
* **Closures**: the program is compiled once per :func:`run` into nested Python closures; the
  image is processed in tiles of ``tile_lanes`` lanes (16k: cache-sized temporaries).
* **Limits**: every loop stops after ``max_loop_iterations`` (ps_3_0: 255) and every lane after
  ``max_executed`` executed IR instructions (ps_3_0: 65536); lanes that hit one are reported.

    >>> from smcheck.ir import nodes as ir
    >>> uv = ir.Value(2, "uv"); out = ir.Value(4)
    >>> prog = ir.Program(ir.Block([
    ...     ir.Inst("input", (), uv, attrs={"name": "uv"}),
    ...     ir.Inst("vec", (ir.Src(uv), ir.const(0.0, 1.0)), out),
    ...     ir.Inst("output", (ir.Src(out),), attrs={"target": "color0"})]),
    ...     outputs={"color0": 4})
    >>> res = run(prog, {"uv": np.ones((2, 4), np.float32)}, {}, {})
    >>> res.colors["color0"][:, 0]
    array([1., 1., 0., 1.], dtype=float32)
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Callable, Mapping

import numpy as np

from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError
from smcheck.ir.ops import OPS, TEXTURE_OPS
from smcheck.backends.limits import GUARD_LIMITS, Limits  # noqa: F401  (part of this module's interface)
from smcheck.backends.precision import PrecisionMode, precision_mode

TILE_LANES = 16384
BACKENDS = ("numpy", "numba")
COMPACT_BELOW = 0.5  # a loop re-gathers its frame when fewer than this share of quads still run

# per-lane status codes while a block runs
RUNNING, CONTINUED, BROKE, RETURNED = 0, 1, 2, 3
# RunResult.limit_hit bits
LIMIT_LOOP = 1
LIMIT_EXECUTED = 2


@dataclass(frozen=True)
class Skip:
    """Work the numpy backend leaves out because a scene does not need it (all on by default;
    each can be switched off to measure what it saves; the image is the same either way).

    ``uncovered``: run only quads with a covered pixel (and their helper lanes);
    ``compact``: a loop re-gathers its frame when fewer than half of its quads still run;
    ``early_exit``: a loop stops as soon as no lane is left in it (else it runs to its limit).
    """

    uncovered: bool = True
    compact: bool = True
    early_exit: bool = True


@dataclass
class RunResult:
    """What a run produced, per lane (lanes in the caller's order)."""

    colors: dict[str, np.ndarray]  # 'color0'.. -> (width, lanes)
    depth: np.ndarray | None  # (lanes,), clamped to [0, 1]; None if the program never writes it
    discarded: np.ndarray  # bool (lanes,)
    executed: np.ndarray  # int64 (lanes,): executed IR instructions (not D3D slots)
    texture_reads: np.ndarray  # int64 (lanes,)
    limit_hit: np.ndarray  # uint8 (lanes,): LIMIT_LOOP | LIMIT_EXECUTED bits
    covered: np.ndarray  # bool (lanes,): False for helper lanes (their outputs stay 0)
    precision: str = "fp32"
    limits: Limits = field(default_factory=lambda: GUARD_LIMITS)
    backend: str = "numpy"  # the backend that really ran ('numba' falls back to 'numpy')
    fallback_reason: str | None = None  # why backend='numba' ran on numpy, if it did


# ================================================================ run-time state
class _Tile:
    """Per-tile state that outlives frames: locals, outputs and per-lane counters (views)."""

    __slots__ = ("n", "inputs", "locals", "colors", "depth", "discarded", "executed",
                 "texture_reads", "limit_hit")


class _Frame:
    """A set of whole quads of a tile and the SSA values computed for them."""

    __slots__ = ("tile", "parent", "pidx", "gidx", "n", "vals")

    def __init__(self, tile, parent, pidx, n):
        self.tile = tile
        self.parent = parent
        self.pidx = pidx  # lane -> lane of the parent frame (None for the tile's root frame)
        if parent is None:
            self.gidx = None  # identity: lane -> lane of the tile
        else:
            self.gidx = pidx if parent.gidx is None else parent.gidx[pidx]
        self.n = n
        self.vals: dict[int, np.ndarray] = {}

    def get(self, vid: int) -> np.ndarray:
        try:
            return self.vals[vid]
        except KeyError:
            pass
        if self.parent is None:
            raise KeyError(vid)
        value = self.parent.get(vid)
        if value.shape[1] != 1:  # (w, 1) values are lane-invariant: nothing to gather
            value = value.take(self.pidx, axis=1)
        self.vals[vid] = value
        return value

    def child(self, idx: np.ndarray) -> "_Frame":
        return _Frame(self.tile, self, idx, idx.size)


class _Ctx:
    """A frame, the mask of its lanes that are really running, and their pending counts."""

    __slots__ = ("frame", "live", "count", "n_exec", "n_tex", "_sel", "_lanes")

    def __init__(self, frame: _Frame, live: np.ndarray | None, count: int):
        self.frame = frame
        self.live = live  # bool (n,) or None = all lanes of the frame
        self.count = count  # number of live lanes
        self.n_exec = 0
        self.n_tex = 0
        self._sel = None
        self._lanes = None

    def sel(self):
        """Live lanes as an index into the frame (or a full slice)."""
        if self._sel is None:
            self._sel = slice(None) if self.live is None else np.flatnonzero(self.live)
        return self._sel

    def tile_lanes(self):
        """Live lanes as an index into the tile (or a full slice)."""
        if self._lanes is None:
            g, sel = self.frame.gidx, self.sel()
            if g is None:
                self._lanes = sel
            else:
                self._lanes = g if self.live is None else g[sel]
        return self._lanes

    def flush(self) -> None:
        if self.n_exec or self.n_tex:
            tile, lanes = self.frame.tile, self.tile_lanes()
            tile.executed[lanes] += self.n_exec
            if self.n_tex:
                tile.texture_reads[lanes] += self.n_tex
            self.n_exec = self.n_tex = 0


# ================================================================ compilation
Step = Callable[[_Ctx], "np.ndarray | None"]


#: The conventions for what GLSL leaves undefined (``smcheck run --ub``): "d3d9" runs the op
#: table's ``evaluate`` (D3D9 hardware: rsq, log and pow take |x|, normalize(0) = 0, a NaN goes
#: through min/max); "gpu" its ``evaluate_gpu`` where an op has one (what GL drivers give).
UB_CONVENTIONS = ("d3d9", "gpu")


class _Compiler:
    """Turns IR items into closures; one instance per run (it captures that run's data)."""

    def __init__(self, program: ir.Program, mode: PrecisionMode, quad: int, limits: Limits,
                 uniforms: dict[str, np.ndarray], samplers: Mapping[str, object],
                 derivatives: str, skip: "Skip | None" = None, ub: str = "d3d9"):
        self.program = program
        self.evaluators = ({name: op.evaluate_gpu for name, op in OPS.items() if op.evaluate_gpu is not None}
                           if ub == "gpu" else {})
        self.skip = skip or Skip()
        self.mode = mode
        self.dtype = mode.dtype
        self.quad = quad  # lanes per derivative group: 4 (2x2 quads) or 1 (no derivatives)
        self.limits = limits
        self.uniforms = uniforms
        self.samplers = samplers
        self.difference = _fine_difference if derivatives == "fine" else _quad_difference
        self.local_ids: dict[int, ir.Local] = {}

    # ------------------------------------------------------------ sources
    def reader(self, src: ir.Src) -> Callable[[_Frame], np.ndarray]:
        """A function frame -> the source's value, swizzled and modified, (width, n|1)."""
        if isinstance(src.ref, ir.Const):
            vals = np.array(src.ref.values, self.dtype)[list(src.components)]
            if src.abs:
                vals = np.abs(vals)
            if src.neg:
                vals = -vals
            const = vals[:, None]
            return lambda frame: const
        vid = src.ref.id
        pick = _swizzler(src.swizzle, src.ref.width)
        if src.abs and src.neg:
            return lambda frame: -np.abs(pick(frame.get(vid)))
        if src.abs:
            return lambda frame: np.abs(pick(frame.get(vid)))
        if src.neg:
            return lambda frame: -pick(frame.get(vid))
        if pick is _identity:
            return lambda frame: frame.get(vid)
        return lambda frame: pick(frame.get(vid))

    def finisher(self, inst: ir.Inst) -> Callable[[np.ndarray], np.ndarray]:
        """_sat, then the precision mode's rounding, then the result Value's width and dtype."""
        rounder = self.mode.partial if inst.partial else self.mode.full
        width = inst.result.width if inst.result is not None else None
        sat, dtype = inst.sat, self.dtype
        positive_zero = dtype == np.float64

        def finish(r: np.ndarray) -> np.ndarray:
            if r.dtype != dtype:
                r = r.astype(dtype)
            if width is not None and r.shape[0] != width:
                r = np.broadcast_to(r, (width, r.shape[1])) if r.shape[0] == 1 else r[:width]
            if sat:  # fmax / fmin: saturate(nan) = 0, as D3D10 defines it
                r = np.fmin(np.fmax(r, 0), 1)
                if positive_zero:  # numpy's float64 fmax keeps -0 on short arrays only: make it +0
                    r = r + 0.0
            if rounder is not None:
                r = rounder(r)
            return r

        return finish

    # ------------------------------------------------------------ instructions
    def inst(self, inst: ir.Inst):
        """(closure, is_control): control closures may return a status array."""
        op = inst.op
        if op in ("texkill", "discard"):
            return self.kill(inst), True
        if op not in OPS:
            raise SmcheckError.at(inst.span, f"the interpreter does not know op '{op}'")
        if op in TEXTURE_OPS:
            return self.texture(inst), False
        special = {"dsx": self.derivative, "dsy": self.derivative, "input": self.input,
                   "uniform": self.uniform, "load": self.load, "store": self.store,
                   "output": self.output}.get(op)
        if special is not None:
            return special(inst), False
        evaluate = self.evaluators.get(op, OPS[op].evaluate)
        if evaluate is None:
            raise SmcheckError.at(inst.span, f"the interpreter cannot execute op '{op}'")
        return self.alu(inst, evaluate), False

    def alu(self, inst: ir.Inst, evaluate):
        readers = [self.reader(s) for s in inst.args]
        if OPS[inst.op].transcendental and self.dtype == np.float32:
            # numpy's float32 exp2/log2/sin/cos/power are not correctly rounded (and differ from
            # libm); float64 rounded once is, almost always, so every backend agrees bit for bit
            readers = [_widened(r) for r in readers]
        finish, vid = self.finisher(inst), inst.result.id
        if len(readers) == 1:
            (a,) = readers

            def run1(ctx):
                f = ctx.frame
                f.vals[vid] = finish(evaluate(np, a(f)))
            return run1
        if len(readers) == 2:
            a, b = readers

            def run2(ctx):
                f = ctx.frame
                f.vals[vid] = finish(evaluate(np, a(f), b(f)))
            return run2
        if len(readers) == 3:
            a, b, c = readers

            def run3(ctx):
                f = ctx.frame
                f.vals[vid] = finish(evaluate(np, a(f), b(f), c(f)))
            return run3

        def run_n(ctx):
            f = ctx.frame
            f.vals[vid] = finish(evaluate(np, *(r(f) for r in readers)))
        return run_n

    def derivative(self, inst: ir.Inst):
        (src,) = [self.reader(s) for s in inst.args]
        finish, vid = self.finisher(inst), inst.result.id
        axis = 1 if inst.op == "dsx" else 2  # lane of the quad that differs in x / in y
        quad, difference = self.quad, self.difference

        def run(ctx):
            f = ctx.frame
            f.vals[vid] = finish(difference(src(f), axis, quad))
        return run

    def texture(self, inst: ir.Inst):
        op, name = inst.op, inst.attrs.get("sampler")
        tex = self.samplers.get(name)
        if tex is None:
            raise SmcheckError.at(inst.span, f"no texture bound to sampler '{name}'")
        readers = [self.reader(s) for s in inst.args]
        ncoord = 2 if tex.dim == "2d" else 3
        finish, vid, quad = self.finisher(inst), inst.result.id, self.quad
        implicit = tex.mipmapped and quad > 1

        def gradients(coord):
            if not implicit:
                return None, None
            return _quad_difference(coord, 1, quad), _quad_difference(coord, 2, quad)

        def run(ctx):
            f = ctx.frame
            coord = readers[0](f)
            if op == "texldp":  # projective: divide by the last component (.w)
                coord = coord[:ncoord] / coord[-1:]
            coord = coord[:ncoord]
            n = f.n
            if op == "texldl":
                r = tex.sample(_lanes(coord, n), lod=_lanes(readers[1](f), n)[0])
            elif op == "texldd":
                r = tex.sample(_lanes(coord, n), ddx=_lanes(readers[1](f)[:ncoord], n),
                               ddy=_lanes(readers[2](f)[:ncoord], n))
            else:
                ddx, ddy = gradients(coord)
                bias = _lanes(readers[1](f), n)[0] if op == "texldb" else None
                r = tex.sample(_lanes(coord, n), ddx=ddx, ddy=ddy, bias=bias)
            ctx.n_tex += 1
            f.vals[vid] = finish(r)
        return run

    def input(self, inst: ir.Inst):
        name, vid = inst.attrs["name"], inst.result.id
        width = inst.result.width

        def run(ctx):
            f = ctx.frame
            value = f.tile.inputs[name][:width]
            f.vals[vid] = value if f.gidx is None else value.take(f.gidx, axis=1)
        return run

    def uniform(self, inst: ir.Inst):
        name, vid, width = inst.attrs["name"], inst.result.id, inst.result.width
        registers = self.uniforms.get(name)
        if registers is None:
            raise SmcheckError.at(inst.span, f"no value given for uniform '{name}'")
        base = int(inst.attrs.get("register", 0))
        if not inst.args:
            if base >= registers.shape[0]:
                raise SmcheckError.at(inst.span, f"uniform '{name}' has no register {base}")
            value = np.ascontiguousarray(registers[base, :width, None])
            if value.shape[0] < width:
                raise SmcheckError.at(inst.span, f"uniform '{name}' is narrower than {width}")

            def run_static(ctx):
                ctx.frame.vals[vid] = value
            return run_static
        index = self.reader(inst.args[0])
        last = registers.shape[0] - 1

        def run_dynamic(ctx):  # relative addressing: register base + index, clamped
            f = ctx.frame
            i = np.clip(np.rint(index(f)[0]) + base, 0, last).astype(np.intp)
            f.vals[vid] = np.ascontiguousarray(registers[i, :width].T)
        return run_dynamic

    def _local(self, inst: ir.Inst) -> ir.Local:
        local = inst.attrs["local"]
        self.local_ids[local.id] = local
        return local

    def load(self, inst: ir.Inst):
        local, vid = self._local(inst), inst.result.id
        width, lid = inst.result.width, local.id
        index = self.reader(inst.args[0]) if inst.args else None
        if local.array is not None and index is None:
            raise SmcheckError.at(inst.span, f"load of array '{local.name}' without an index")

        def run(ctx):
            f = ctx.frame
            store = f.tile.locals[lid]
            if index is None:  # a copy either way: later stores write in place
                rows = store[:width]
                f.vals[vid] = rows.copy() if f.gidx is None else rows.take(f.gidx, axis=1)
            else:
                element = _element_index(index(f)[0], local.array, f.n)
                cols = np.arange(f.n) if f.gidx is None else f.gidx
                f.vals[vid] = np.ascontiguousarray(store[element, :width, cols].T)
        return run

    def store(self, inst: ir.Inst):
        local = self._local(inst)
        lid = local.id
        value_reader = self.reader(inst.args[0])
        index = self.reader(inst.args[1]) if len(inst.args) > 1 else None
        mask = inst.attrs.get("mask")
        comps = tuple(range(local.width)) if mask is None else tuple(mask)
        aligned = inst.args[0].width == local.width and len(comps) != local.width

        def run(ctx):
            f = ctx.frame
            value = value_reader(f)
            if aligned:  # value laid out like the local: pick the written components
                value = value[list(comps)]
            elif value.shape[0] > len(comps):
                value = value[:len(comps)]
            store, lanes, sel = f.tile.locals[lid], ctx.tile_lanes(), ctx.sel()
            if value.shape[1] != 1 and ctx.live is not None:
                value = value[:, sel]
            if index is None:
                _write_rows(store, comps, lanes, value)
                return
            element = _element_index(index(f)[0], local.array, f.n)
            if element.shape[0] != 1 and ctx.live is not None:
                element = element[sel]
            cols = np.arange(f.tile.n) if isinstance(lanes, slice) else lanes
            for k, c in enumerate(comps):
                store[element, c, cols] = value[k if value.shape[0] > 1 else 0]
        return run

    def output(self, inst: ir.Inst):
        target = inst.attrs["target"]
        reader = self.reader(inst.args[0])
        is_depth = target == "depth"

        def run(ctx):
            f = ctx.frame
            value = reader(f)
            if is_depth:
                value = np.fmin(np.fmax(value[:1], 0), 1)  # GL clamps gl_FragDepth to [0, 1]
                dest = f.tile.depth
            else:
                dest = f.tile.colors[target]
            if value.shape[1] != 1 and ctx.live is not None:
                value = value[:, ctx.sel()]
            rows = min(value.shape[0], dest.shape[0])
            _write_rows(dest, tuple(range(rows)), ctx.tile_lanes(), value[:rows])
        return run

    def kill(self, inst: ir.Inst):
        reader = self.reader(inst.args[0]) if inst.args else None
        texkill = inst.op == "texkill"

        def run(ctx):
            f = ctx.frame
            ctx.n_exec += 1
            if reader is None:
                kill = np.ones(f.n, bool)
            else:
                v = reader(f)
                kill = (v[:3] < 0).any(axis=0) if texkill else v[0] != 0
                kill = np.broadcast_to(kill, (f.n,))
            if ctx.live is not None:
                kill = kill & ctx.live
            if not kill.any():
                return None
            lanes = np.flatnonzero(kill)
            f.tile.discarded[lanes if f.gidx is None else f.gidx[lanes]] = True
            return np.where(kill, RETURNED, RUNNING).astype(np.int8)
        return run

    # ------------------------------------------------------------ control flow
    def block(self, block: ir.Block) -> Callable[[_Ctx], "np.ndarray | None"]:
        """The block as one closure ctx -> per-lane status (None: every lane fell through)."""
        steps: list[Step] = []
        segment: list = []
        segment_cost = [0]

        def close_segment():
            if segment:
                steps.append(_segment(list(segment), segment_cost[0]))
                segment.clear()
                segment_cost[0] = 0

        for item in block.items:
            if isinstance(item, ir.Inst):
                fn, control = self.inst(item)
                if control:
                    close_segment()
                    steps.append(fn)
                else:
                    segment.append(fn)
                    if item.op in OPS and OPS[item.op].budget != "none":
                        segment_cost[0] += 1
                continue
            close_segment()
            steps.append(self.control(item))
        close_segment()
        return _sequence(steps, self.quad)

    def control(self, item) -> Step:
        if isinstance(item, ir.If):
            return self.if_(item)
        if isinstance(item, ir.Loop):
            return self.loop(item)
        code = {ir.Break: BROKE, ir.Continue: CONTINUED, ir.Return: RETURNED}.get(type(item))
        if code is None:
            raise SmcheckError.at(getattr(item, "span", None),
                                  f"the interpreter cannot execute {type(item).__name__}")

        def leave(ctx):
            ctx.n_exec += 1
            return np.full(ctx.frame.n, code, np.int8)
        return leave

    def if_(self, item: ir.If) -> Step:
        cond = self.reader(item.cond)
        then = self.block(item.then) if item.then.items else None
        other = self.block(item.otherwise) if item.otherwise.items else None
        quad = self.quad

        def run(ctx):
            ctx.n_exec += 1
            taken = cond(ctx.frame)[0] != 0
            if taken.shape[0] == 1:  # uniform condition: the whole frame goes one way
                side = then if taken[0] else other
                return side(ctx) if side is not None else None
            status = None
            for side, mask in ((then, taken), (other, ~taken)):
                if side is None:
                    continue
                if ctx.live is not None:
                    mask = mask & ctx.live
                count = int(np.count_nonzero(mask))
                if count == 0:
                    continue
                if count == ctx.count:
                    return side(ctx)  # every running lane takes this side
                sub = _narrow(ctx, mask, count, quad, COMPACT_BELOW)
                result = side(sub)
                sub.flush()
                if result is not None:
                    if status is None:
                        status = np.zeros(ctx.frame.n, np.int8)
                    _merge(status, ctx.frame, sub, result)
            return status
        return run

    def loop(self, item: ir.Loop) -> Step:
        body = self.block(item.body)
        continuing = self.block(item.continuing) if item.continuing.items else None
        max_iterations = self.limits.max_loop_iterations
        max_executed = self.limits.max_executed
        quad = self.quad
        compact_below = COMPACT_BELOW if self.skip.compact else 0.0
        early_exit = self.skip.early_exit

        def run(ctx):
            outer = ctx.frame
            status = None  # over the outer frame: RETURNED lanes; the rest fall through
            it = _Ctx(outer, ctx.live, ctx.count)
            trips = 0
            while True:
                tile = outer.tile
                if trips == max_iterations:  # the loop counter ran out: leave the loop
                    tile.limit_hit[it.tile_lanes()] |= LIMIT_LOOP
                    break
                trips += 1
                it.n_exec += 1
                st = body(it)
                live = it.live
                if continuing is not None:
                    go_on = np.ones(it.frame.n, bool) if st is None else st <= CONTINUED
                    if live is not None:
                        go_on &= live
                    count = int(np.count_nonzero(go_on))
                    if count:
                        sub = it if count == it.count else _narrow(it, go_on, count, quad, COMPACT_BELOW)
                        st2 = continuing(sub)
                        if sub is not it:
                            sub.flush()
                        if st2 is not None:
                            st = np.zeros(it.frame.n, np.int8) if st is None else st
                            _merge(st, it.frame, sub, st2)
                it.flush()
                nxt, count = live, it.count
                if st is not None:
                    if live is None:
                        live = np.ones(it.frame.n, bool)
                    returned = live & (st == RETURNED)
                    if returned.any():
                        status = _mark_returned(status, outer, it.frame, returned)
                    nxt = live & (st <= CONTINUED)
                    count = int(np.count_nonzero(nxt))
                stopped = _over_executed(it.frame, nxt, max_executed)
                if stopped is not None:
                    tile.limit_hit[_tile_index(it.frame, stopped)] |= LIMIT_EXECUTED
                    status = _mark_returned(status, outer, it.frame, stopped)
                    nxt = (np.ones(it.frame.n, bool) if nxt is None else nxt) & ~stopped
                    count = int(np.count_nonzero(nxt))
                if count == 0 and early_exit:
                    break
                if nxt is None:  # every lane goes round again: same frame, fresh counters
                    it = _Ctx(it.frame, None, count)
                else:
                    it = _next_iteration(outer, it.frame, nxt, count, quad, compact_below)
            return status
        return run


# ================================================================ helpers for the closures
def _identity(a):
    return a


def _widened(reader):
    return lambda frame: reader(frame).astype(np.float64)


def _swizzler(swizzle, width):
    """Fastest way to read these components: identity, a slice view, a broadcast view or a copy."""
    if swizzle is None or tuple(swizzle) == tuple(range(width)):
        return _identity
    comps = tuple(swizzle)
    if len(set(comps)) == 1:  # replicate .xxxx: a read-only broadcast view
        i, k = comps[0], len(comps)
        return lambda a: np.broadcast_to(a[i:i + 1], (k, a.shape[1]))
    if comps == tuple(range(comps[0], comps[0] + len(comps))):
        lo, hi = comps[0], comps[0] + len(comps)
        return lambda a: a[lo:hi]
    idx = list(comps)
    return lambda a: a[idx]


def _lanes(value: np.ndarray, n: int) -> np.ndarray:
    return value if value.shape[1] == n else np.broadcast_to(value, (value.shape[0], n))


def _quad_difference(value: np.ndarray, lane: int, quad: int) -> np.ndarray:
    """Coarse derivative: value[lane of the quad] - value[lane 0], broadcast to the quad."""
    width, n = value.shape
    if n == 1 or quad == 1:
        return np.zeros((width, 1) if n == 1 else (width, n), value.dtype)
    q = value.reshape(width, n // 4, 4)
    d = q[:, :, lane] - q[:, :, 0]
    return np.repeat(d, 4, axis=1)


def _fine_difference(value: np.ndarray, lane: int, quad: int) -> np.ndarray:
    """Fine derivative: along each lane's own row (``lane`` 1, x) or own column (``lane`` 2, y).

        >>> _fine_difference(np.array([[0.0, 1.0, 10.0, 13.0]]), 1, 4).tolist()
        [[1.0, 1.0, 3.0, 3.0]]
        >>> _fine_difference(np.array([[0.0, 1.0, 10.0, 13.0]]), 2, 4).tolist()
        [[10.0, 12.0, 10.0, 12.0]]
    """
    width, n = value.shape
    if n == 1 or quad == 1:
        return np.zeros((width, 1) if n == 1 else (width, n), value.dtype)
    q = value.reshape(width, n // 4, 4)
    if lane == 1:  # rows (x0,y0)-(x1,y0) and (x0,y1)-(x1,y1)
        low, high = q[:, :, 1] - q[:, :, 0], q[:, :, 3] - q[:, :, 2]
        d = np.stack([low, low, high, high], axis=2)
    else:  # columns (x0,y0)-(x0,y1) and (x1,y0)-(x1,y1)
        left, right = q[:, :, 2] - q[:, :, 0], q[:, :, 3] - q[:, :, 1]
        d = np.stack([left, right, left, right], axis=2)
    return d.reshape(width, n)


def _element_index(index: np.ndarray, size: int, n: int) -> np.ndarray:
    """An array index per lane, rounded and clamped (out of range is undefined in GLSL)."""
    return np.clip(np.rint(index), 0, size - 1).astype(np.intp)


def _write_rows(dest: np.ndarray, comps: tuple[int, ...], lanes, value: np.ndarray) -> None:
    """``dest[comps, lanes] = value``; an index ``lanes`` scatters row by row (1D scatters are
    about 2.5x faster than numpy's 2D advanced-index assignment)."""
    if isinstance(lanes, slice) and comps == tuple(range(comps[0], comps[0] + len(comps))):
        dest[comps[0]:comps[0] + len(comps), lanes] = value
        return
    for k, c in enumerate(comps):
        dest[c][lanes] = value[k if value.shape[0] > 1 else 0]


def _tile_index(frame: _Frame, mask: np.ndarray):
    sel = np.flatnonzero(mask)
    return sel if frame.gidx is None else frame.gidx[sel]


def _narrow(ctx: _Ctx, mask: np.ndarray, count: int, quad: int, keep_share: float = 1.0) -> _Ctx:
    """A context for the lanes in ``mask`` (a subset of ctx's live lanes): the same frame with a
    live mask if at least ``keep_share`` of its quads keep a lane (1.0: every quad), else a child
    frame of the quads that do.  Blocks pass COMPACT_BELOW: a child frame costs a gather of every
    outer value it reads, which is worth it only once most quads are idle passengers."""
    frame = ctx.frame
    if quad > 1:
        quads = mask.reshape(-1, quad).any(axis=1)
        kept = int(np.count_nonzero(quads))
        if kept * quad == frame.n or kept * quad >= keep_share * frame.n:
            return _Ctx(frame, None if count == frame.n else mask, count)
        first = np.flatnonzero(quads) * quad
        idx = (first[:, None] + np.arange(quad)).ravel()
        live = mask[idx]
        return _Ctx(frame.child(idx), None if count == idx.size else live, count)
    idx = np.flatnonzero(mask)
    return _Ctx(frame.child(idx), None, count)


def _next_iteration(outer: _Frame, frame: _Frame, nxt: np.ndarray, count: int, quad: int,
                    compact_below: float = COMPACT_BELOW) -> _Ctx:
    """The next loop iteration's context: keep the frame while at least COMPACT_BELOW of its quads
    still run, else compact to a child of the loop's outer frame (short gather chains)."""
    quads = nxt.reshape(-1, quad).any(axis=1) if quad > 1 else nxt
    kept = int(np.count_nonzero(quads))
    if kept * quad >= compact_below * frame.n:
        return _Ctx(frame, None if count == frame.n else nxt, count)
    first = np.flatnonzero(quads) * quad
    idx = (first[:, None] + np.arange(quad)).ravel() if quad > 1 else first
    in_outer = idx if frame is outer else frame.pidx[idx]
    live = nxt[idx]
    return _Ctx(outer.child(in_outer), None if count == idx.size else live, count)


def _merge(status: np.ndarray, frame: _Frame, sub: _Ctx, result: np.ndarray) -> None:
    """Copy the statuses of sub's live lanes into ``status``, which is over ``frame`` (sub's own
    frame or its parent)."""
    sel = sub.sel()
    if sub.frame is frame:
        status[sel] = result[sel]
    else:
        status[sub.frame.pidx[sel]] = result[sel]


def _over_executed(frame: _Frame, running, max_executed: int):
    """Mask (over the frame) of running lanes past the executed-instruction limit, or None."""
    sel = slice(None) if running is None else np.flatnonzero(running)
    lanes = sel if frame.gidx is None else frame.gidx[sel]
    over = frame.tile.executed[lanes] > max_executed
    if not over.any():
        return None
    mask = np.zeros(frame.n, bool)
    mask[np.flatnonzero(over) if running is None else sel[over]] = True
    return mask


def _mark_returned(status, outer: _Frame, frame: _Frame, mask: np.ndarray) -> np.ndarray:
    if status is None:
        status = np.zeros(outer.n, np.int8)
    sel = np.flatnonzero(mask)
    status[sel if frame is outer else frame.pidx[sel]] = RETURNED
    return status


def _segment(fns: list, cost: int) -> Step:
    """Straight-line instructions: run them in order; they never change lane status."""
    def run(ctx):
        ctx.n_exec += cost
        for fn in fns:
            fn(ctx)
        return None
    return run


def _sequence(steps: list[Step], quad: int) -> Callable[[_Ctx], "np.ndarray | None"]:
    """Run steps in order; when some lanes leave, the rest of the block runs on the others."""
    def run_from(k: int, ctx: _Ctx):
        for i in range(k, len(steps)):
            status = steps[i](ctx)
            if status is None:
                continue
            running = status == RUNNING
            if ctx.live is not None:
                running &= ctx.live
            count = int(np.count_nonzero(running))
            if count == ctx.count:
                continue
            if count == 0 or i + 1 == len(steps):
                return status
            sub = _narrow(ctx, running, count, quad, COMPACT_BELOW)
            rest = run_from(i + 1, sub)
            sub.flush()
            if rest is not None:
                _merge(status, ctx.frame, sub, rest)
            return status
        return None

    return lambda ctx: run_from(0, ctx)


# ================================================================ the entry point
def run(program: ir.Program, inputs: Mapping[str, np.ndarray], uniforms: Mapping[str, np.ndarray],
        samplers: Mapping[str, object], *, precision: str = "fp32", quad_layout: bool = True,
        limits: Limits | None = None, covered: np.ndarray | None = None, lanes: int | None = None,
        honour_partial: bool = True, tile_lanes: int = TILE_LANES,
        derivatives: str = "fine", backend: str | None = None, skip: Skip | None = None,
        ub: str = "d3d9") -> RunResult:
    """Run ``program`` for every lane.

    ``inputs`` maps varying names to ``(width, lanes)`` arrays (``(lanes,)`` for scalars) in quad
    order; ``uniforms`` maps names to their registers (a scalar, ``(width,)``, or ``(registers,
    width)``; matrices column by column); ``samplers`` maps names to ``sampler.Texture``.
    ``covered`` (bool, per lane) marks real pixels: the others are helper lanes that only feed
    derivatives.  ``precision`` is a mode of ``precision.py``; ``limits`` defaults to the
    program's profile's (``Limits.for_profile``).  ``derivatives`` ('coarse' | 'fine') is how
    ``dsx`` / ``dsy`` differentiate (implicit texture LOD is always coarse, one per quad).
    ``backend`` is 'numpy' (always available) or 'numba' (``interp_numba.py``: compiled, same
    results; programs or modes it does not cover, or a missing numba, run on numpy and say so in
    ``RunResult.fallback_reason``); None reads ``$SMCHECK_BACKEND``, else 'numpy'.  ``skip``
    switches the numpy backend's work savings off one by one (for benchmarks; results are the
    same either way).  ``ub`` is the convention for undefined results (:data:`UB_CONVENTIONS`;
    "gpu" runs on numpy).
    """
    if ub not in UB_CONVENTIONS:
        raise SmcheckError.at(None, f"ub must be one of {UB_CONVENTIONS}, not {ub!r}")
    if derivatives not in ("coarse", "fine"):
        raise SmcheckError.at(None, f"derivatives must be 'coarse' or 'fine', not {derivatives!r}")
    backend = backend or os.environ.get("SMCHECK_BACKEND") or "numpy"
    if backend not in BACKENDS:
        raise SmcheckError.at(None, f"backend must be one of {BACKENDS}, not {backend!r}")
    mode = precision_mode(precision, honour_partial)
    limits = limits or Limits.for_profile(program.profile)
    quad = 4 if quad_layout else 1
    data = _prepare_inputs(program, inputs, mode)
    n = _lane_count(data, covered, lanes)
    if quad > 1 and n % 4:
        raise SmcheckError.at(None, f"{n} lanes is not a whole number of 2x2 quads")
    covered = np.ones(n, bool) if covered is None else np.asarray(covered, bool).reshape(n)
    compiler = _Compiler(program, mode, quad, limits, _prepare_uniforms(program, uniforms, mode),
                         samplers, derivatives, skip, ub)
    result = _empty_result(program, n, mode, covered, limits)
    if backend == "numba":
        reason = _numba_obstacle(program, mode, samplers, quad) if ub == "d3d9" else "--ub gpu runs on numpy"
        if reason is None:
            from smcheck.backends import interp_numba

            interp_numba.execute(program, data, compiler.uniforms, samplers, result, quad, limits,
                                 derivatives)
            result.backend = "numba"
            return _finish(result, limits)
        result.fallback_reason = reason
    main = compiler.block(program.body)
    tile_lanes = max(quad, tile_lanes - tile_lanes % quad)
    for start in range(0, n, tile_lanes):
        stop = min(n, start + tile_lanes)
        tile = _make_tile(result, data, compiler.local_ids.values(), start, stop, mode.dtype)
        _run_tile(main, tile, covered[start:stop] if compiler.skip.uncovered else None, quad)
    return _finish(result, limits)


def _finish(result: RunResult, limits: Limits) -> RunResult:
    result.limit_hit[result.executed > limits.max_executed] |= LIMIT_EXECUTED
    _silence_helpers(result)
    return result


def _numba_obstacle(program, mode, samplers, quad) -> str | None:
    """Why the numba backend cannot run this (None: it can)."""
    from smcheck.backends import interp_numba

    if not interp_numba.available():
        return "numba is not installed (pip install 'smcheck[fast]')"
    return interp_numba.unsupported(program, mode, samplers, quad)


def _run_tile(main, tile: _Tile, covered: np.ndarray | None, quad: int) -> None:
    """Run the quads of the tile that have a covered lane (every quad if ``covered`` is None).
    Their helper lanes run as real lanes (their own control flow, locals and loop exits, as on a
    GPU, so derivatives see the values a GPU would); :func:`_silence_helpers` drops what they
    wrote afterwards."""
    root = _Frame(tile, None, None, tile.n)
    ctx = _Ctx(root, None, tile.n)
    if covered is None:
        main(ctx)
        ctx.flush()
        return
    running = np.repeat(covered.reshape(-1, quad).any(axis=1), quad) if quad > 1 else covered
    count = int(np.count_nonzero(running))
    if count == 0:
        return
    if count != tile.n:
        ctx = _narrow(ctx, running, count, quad)
    main(ctx)
    ctx.flush()


def _silence_helpers(result: RunResult) -> None:
    """Helper lanes write no outputs and count nothing: reset what they produced."""
    helpers = ~result.covered
    if not helpers.any():
        return
    for values in result.colors.values():
        values[:, helpers] = 0
    if result.depth is not None:
        result.depth[helpers] = 0
    for per_lane in (result.discarded, result.executed, result.texture_reads, result.limit_hit):
        per_lane[helpers] = 0


def _prepare_inputs(program, inputs, mode) -> dict[str, np.ndarray]:
    data = {}
    for name, info in program.inputs.items():
        if name not in inputs:
            raise SmcheckError.at(None, f"no value given for input '{name}'")
    for name, value in inputs.items():
        arr = np.asarray(value, mode.dtype)
        arr = arr[None] if arr.ndim == 1 else arr
        if arr.ndim != 2:
            raise SmcheckError.at(None, f"input '{name}' must be (width, lanes), got {arr.shape}")
        data[name] = mode.full(arr) if mode.full is not None else arr
    return data


def _prepare_uniforms(program, uniforms, mode) -> dict[str, np.ndarray]:
    """Every uniform as (registers, 4) rows of the compute dtype, rounded like a register."""
    prepared = {}
    for name, value in uniforms.items():
        arr = np.asarray(value, np.float64)
        if arr.ndim == 0:
            arr = arr.reshape(1, 1)
        elif arr.ndim == 1:
            arr = arr[None]
        else:
            arr = arr.reshape(-1, arr.shape[-1])
        rows = np.zeros((arr.shape[0], max(4, arr.shape[1])), mode.dtype)
        rows[:, :arr.shape[1]] = arr
        prepared[name] = mode.full(rows) if mode.full is not None else rows
    for name in program.uniforms:
        if name not in prepared:
            raise SmcheckError.at(None, f"no value given for uniform '{name}'")
    return prepared


def _lane_count(data, covered, lanes) -> int:
    counts = {a.shape[1] for a in data.values()}
    if covered is not None:
        counts.add(int(np.asarray(covered).size))
    if lanes is not None:
        counts.add(int(lanes))
    if len(counts) != 1:
        raise SmcheckError.at(None, f"inputs disagree on the lane count: {sorted(counts)}")
    return counts.pop()


def _empty_result(program, n, mode, covered, limits) -> RunResult:
    outputs = dict(program.outputs)
    for inst in ir.instructions(program.body):
        if inst.op == "output":
            outputs.setdefault(inst.attrs["target"], inst.args[0].width)
    colors = {t: np.zeros((w, n), mode.dtype) for t, w in sorted(outputs.items()) if t != "depth"}
    depth = np.zeros(n, mode.dtype) if "depth" in outputs else None
    return RunResult(colors, depth, np.zeros(n, bool), np.zeros(n, np.int64), np.zeros(n, np.int64),
                     np.zeros(n, np.uint8), covered, mode.name, limits)


def _make_tile(result: RunResult, data, locals_, start, stop, dtype) -> _Tile:
    tile = _Tile()
    tile.n = stop - start
    tile.inputs = {k: v[:, start:stop] for k, v in data.items()}
    tile.locals = {}
    for local in locals_:
        shape = (local.width, tile.n) if local.array is None else (local.array, local.width, tile.n)
        tile.locals[local.id] = np.zeros(shape, dtype)
    tile.colors = {k: v[:, start:stop] for k, v in result.colors.items()}
    tile.depth = None if result.depth is None else result.depth[None, start:stop]
    tile.discarded = result.discarded[start:stop]
    tile.executed = result.executed[start:stop]
    tile.texture_reads = result.texture_reads[start:stop]
    tile.limit_hit = result.limit_hit[start:stop]
    return tile
