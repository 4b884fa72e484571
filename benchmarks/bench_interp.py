"""Speed of the interpreter on steep parallax mapping (the speed baseline's workload, hand-built IR).

The IR below is what the GLSL of /work/shared/reference/speed-baseline.md lowers to: a
``while (h < layer)`` march with an explicit-LOD read per step (26-47 steps max), then a normal
and an albedo read and N.L shading.  The textures are procedural bricks with a 9-level box-filtered
mip chain, sampled LINEAR_MIPMAP_LINEAR with REPEAT.

    .venv/bin/python benchmarks/bench_interp.py            # 512 and 1024, 5 runs each
    .venv/bin/python benchmarks/bench_interp.py 256 --runs 3
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from smcheck import ir
from smcheck.interp import run
from smcheck.sampler import Texture

TEX = 256
EYE = (0.25, -1.9, 0.85)
LIGHT = (0.5, 0.6, 0.62)
SCALE, REPEAT = 0.06, 3.0


def brick_textures():
    """Height in alpha + normal in rgb, and an albedo map; tileable, RGBA8, with mip chains."""
    y, x = np.mgrid[0:TEX, 0:TEX].astype(np.float64) + 0.5
    row = np.floor(y / 32)
    xo = (x + (row % 2) * 32) % TEX
    edge = np.minimum(np.minimum(xo % 64, 64 - xo % 64), np.minimum(y % 32, 32 - y % 32))
    top = np.clip((edge - 2.5) / 5, 0, 1)
    height = np.clip(0.1 + top * (0.8 + 0.03 * np.sin(2 * np.pi * 5 * x / TEX)), 0, 1)
    gy, gx = np.gradient(height * 12)
    normal = np.stack([-gx, -gy, np.ones_like(gx)], -1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    hm = np.concatenate([(normal * 0.5 + 0.5) * 255, height[..., None] * 255], -1)
    albedo = np.stack([0.6 * top + 0.5 * (1 - top), 0.25 * top + 0.5 * (1 - top),
                       0.15 * top + 0.45 * (1 - top), np.ones_like(top)], -1) * 255
    return [mip_chain(np.round(a).astype(np.uint8)) for a in (hm, albedo)]


def mip_chain(img):
    levels = [img]
    while levels[-1].shape[0] > 1:
        c = levels[-1].astype(np.float64)
        levels.append(np.round((c[0::2, 0::2] + c[1::2, 0::2] + c[0::2, 1::2] + c[1::2, 1::2]) / 4)
                      .astype(np.uint8))
    return levels


class _Builder:
    def __init__(self):
        self.items = []

    def __call__(self, op, *args, width=None, **attrs):
        srcs = tuple(a if isinstance(a, ir.Src) else ir.Src(a) if isinstance(a, ir.Value)
                     else ir.const(*a) if isinstance(a, tuple) else ir.const(a) for a in args)
        value = ir.Value(width) if width else None
        self.items.append(ir.Inst(op, srcs, value, attrs=attrs))
        return value

    def take(self):
        items, self.items = self.items, []
        return ir.Block(items)


def sw(value, comps):
    return ir.Src(value, tuple("xyzw".index(c) for c in comps))


def steep_parallax_program() -> ir.Program:
    b = _Builder()
    fc = b("input", width=2, name="fragCoord")
    res = b("uniform", width=2, name="resolution", register=0)
    p = b("mul", fc, b("rcp", sw(res, "x"), width=1), width=2)  # square image: one reciprocal
    pos = b("mad", p, 2.0, -1.0, width=2)
    eye = b("uniform", width=3, name="eye", register=0)
    to_eye = b("add", eye, ir.Src(b("vec", pos, 0.0, width=3), neg=True), width=3)
    ts_e = b("nrm", to_eye, width=3)
    steps = b("lrp", sw(ts_e, "z"), 10.0, 60.0, width=1)
    step_h = b("rcp", steps, width=1)
    lod = b("mad", sw(ts_e, "z"), -2.0, b("add", b("uniform", width=1, name="lodBias"), 2.0,
                                           width=1), width=1)
    k = b("mul", step_h, -SCALE, width=1)
    duv = b("mul", sw(ts_e, "xy"), b("mul", b("rcp", sw(ts_e, "z"), width=1), k, width=1), width=2)
    uv0 = b("mul", p, REPEAT, width=2)
    layer, uv, h = ir.Local("layer", 1), ir.Local("uv", 2), ir.Local("h", 1)
    b("store", 1.0, local=layer)
    b("store", uv0, local=uv)
    b("store", sw(b("texldl", uv0, lod, width=4, sampler="heightMap", dim="2d"), "w"), local=h)
    entry = b.take().items
    # loop { if (h >= layer) break; layer -= stepH; uv += duv; h = textureLod(...).a }
    cur_h, cur_layer = b("load", width=1, local=h), b("load", width=1, local=layer)
    test = b.take().items
    brk = ir.If(ir.Src(b("sge", cur_h, cur_layer, width=1)), ir.Block([ir.Break()]))
    cond = b.take().items
    new_layer = b("add", cur_layer, ir.Src(step_h, neg=True), width=1)
    b("store", new_layer, local=layer)
    new_uv = b("add", b("load", width=2, local=uv), duv, width=2)
    b("store", new_uv, local=uv)
    b("store", sw(b("texldl", new_uv, lod, width=4, sampler="heightMap", dim="2d"), "w"), local=h)
    body = ir.Block(test + cond + [brk] + b.take().items)
    final_uv = b("load", width=2, local=uv)
    t = b("texldl", final_uv, lod, width=4, sampler="heightMap", dim="2d")
    n = b("nrm", b("mad", sw(t, "xyz"), 2.0, -1.0, width=3), width=3)
    alb = b("texldl", final_uv, lod, width=4, sampler="albedoMap", dim="2d")
    light = b("uniform", width=3, name="light", register=0)
    ndl = b("max", b("dp3", n, light, width=1), 0.0, width=1)
    shade = b("mad", ndl, 0.85, 0.15, width=1)
    col = b("mul", sw(alb, "xyz"), shade, width=3)
    b("output", b("vec", col, 1.0, width=4), target="color0")
    items = entry + [ir.Loop(body)] + b.take().items
    return ir.Program(ir.Block(items), outputs={"color0": 4}, profile="ps_3_0")


def quad_frag_coords(size: int) -> np.ndarray:
    qx, qy = np.meshgrid(np.arange(size // 2), np.arange(size // 2))
    x = (2 * qx.ravel()[:, None] + np.array([0, 1, 0, 1])).ravel() + 0.5
    y = (2 * qy.ravel()[:, None] + np.array([0, 0, 1, 1])).ravel() + 0.5
    return np.stack([x, y]).astype(np.float32)


def bench(size: int, runs: int, textures) -> dict:
    program = steep_parallax_program()
    light = np.array(LIGHT) / np.linalg.norm(LIGHT)
    uniforms = {"resolution": [size, size], "eye": EYE, "light": light,
                "lodBias": np.log2(TEX * REPEAT / size)}
    inputs = {"fragCoord": quad_frag_coords(size)}
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        result = run(program, inputs, uniforms, textures)
        times.append(time.perf_counter() - t0)
    reads = result.texture_reads
    return {"size": size, "median_ms": 1000 * statistics.median(times),
            "min_ms": 1000 * min(times), "max_ms": 1000 * max(times),
            "reads_mean": float(reads.mean()), "reads_max": int(reads.max())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sizes", nargs="*", type=int, default=[512, 1024])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    hm, alb = brick_textures()
    textures = {"heightMap": Texture(hm), "albedoMap": Texture(alb)}
    for size in args.sizes:
        r = bench(size, args.runs, textures)
        print(f"{r['size']:5d}^2: {r['median_ms']:7.1f} ms median ({r['min_ms']:.1f}-{r['max_ms']:.1f}),"
              f" texture reads/pixel mean {r['reads_mean']:.1f} max {r['reads_max']}")


if __name__ == "__main__":
    main()
