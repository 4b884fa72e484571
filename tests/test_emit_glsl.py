"""emit_glsl: the IR after the passes, printed as GLSL 3.30 and run on the GL driver (llvmpipe in CI).

Three kinds of checks (docs/emit-glsl.md has the measured numbers):

* text: golden listings of two shipped shaders, a template for every op of ``ops.OPS``, and the
  constructs that need care (continue with a continuing block, arrays, matrices, literals);
* per op (``gpu``): a one-instruction IR program per ALU op, drawn as one GL point per input value
  (a point's varyings reach the fragment shader unchanged), against ``interp.run`` on the same
  values, so each GLSL template is held to its op's ``evaluate``;
* per scene (``gpu``): every shipped scene drawn with its original shader and with the GLSL emitted
  from the IR that ps_3_0 and ps_2_0 compile it to (ps_2_0: unrolled and if-converted); the two
  renders must agree as docs/equivalence.md requires of the interpreter.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from irbuild import op_shapes

from smcheck.backends import interp
from smcheck.ir import nodes as ir
from smcheck.backends import sampler
from smcheck.compare import ONE_LSB
from smcheck.pipeline import compile_program
from smcheck.diagnostics import SmcheckError
from smcheck.backends.emit_glsl import TEMPLATES, emit_glsl, float_literal
from smcheck.frontend.load import compile_source, load_shader
from smcheck.ir.nodes import Const, Inst, Src, Value
from smcheck.ir.verify import verify_program
from smcheck.ir.ops import OPS, result_width
from smcheck.gpu.render import gl_context, render_scene
from smcheck.scene.raster import rasterize
from smcheck.scene.run import compile_for_scene, program_inputs, run_scene, with_resolution
from smcheck.scene.schema import load_scene

ROOT = Path(__file__).resolve().parent.parent
SCENES = sorted((ROOT / "shaders" / "scenes").glob("*.toml"))
SIZE = 128
MIN_AGREEMENT = 0.999  # share of covered pixels within 1/255, as in docs/equivalence.md
TIE_DELTA = 1e-4  # the near-tie texel perturbation of docs/equivalence.md
DEPTH_TOLERANCE = 4e-7  # window depth: a few float32 ulps at 0.5..1, as in docs/equivalence.md


# ================================================================ text
def test_every_op_has_a_template():
    """A new op in ops.py cannot be forgotten here, and no template outlives its op."""
    assert set(TEMPLATES) == set(OPS), {"missing": set(OPS) - set(TEMPLATES), "stale": set(TEMPLATES) - set(OPS)}


@pytest.mark.parametrize("shader, profile", [
    ("ps30/relief.frag", "ps_3_0"),  # loops with a continuing block, locals, nrm, cmp selects
    ("ps20/steep_parallax_fallback.frag", "ps_2_0"),  # the unrolled, if-converted fallback
])
def test_golden_glsl(golden, shader, profile):
    program = compile_program(load_shader(ROOT / "shaders" / shader), profile)
    text = emit_glsl(program).replace(str(ROOT) + "/", "")
    golden(f"glsl/{Path(shader).stem}.{profile}.frag", text)


def test_float_literals_read_back_as_the_float32_value():
    for value in (0.1, 1 / 3, -2.5, 1e-30, 3.4028234663852886e38, 16777217.0, 2.0 ** -149):
        text = float_literal(value).strip("()")
        assert np.float32(float(text)) == np.float32(value), (value, text)
    assert float_literal(-0.0) == "uintBitsToFloat(0x80000000u)"
    assert float_literal(1e39) == "uintBitsToFloat(0x7f800000u)"  # beyond float32: +inf, as the interpreter rounds
    assert float_literal(float("nan")) == "uintBitsToFloat(0x7fc00000u)"


def test_continue_runs_the_continuing_block():
    """``continue`` in a for loop must still step the counter: the body runs in a do-while.  (20
    trips: fxc, and so ps_3_0's passes, unroll an arithmetic loop with a break up to 15.)"""
    fe = compile_source(
        "uniform float k; void main() { float s = 0.0;"
        " for (int i = 0; i < 20; i++) { if (k > 0.5) continue; if (k < -1.0) break; s += 1.0; }"
        " gl_FragColor = vec4(s); }", "c.frag")
    text = emit_glsl(compile_program(fe, "ps_3_0"))
    body = text[text.index("do {"):text.index("} while (false);")]
    assert "break;  // continue" in body and re.search(r"\{ broke1 = true; break; \}", body)
    assert text.index("if (broke1) break;") < text.index("// continuing")


def test_uniform_types_come_back_from_registers():
    fe = compile_source(
        "uniform mat3 m; uniform vec4 a[3]; uniform mat2 pair[2]; uniform float f; uniform int n;"
        " void main() { gl_FragColor = vec4(m[1] + a[n].xyz, pair[1][0].y + f); }", "u.frag")
    text = emit_glsl(compile_program(fe, "ps_3_0"))
    for declaration in ("uniform mat3 m;", "uniform vec4 a[3];", "uniform mat2 pair[2];", "uniform float f;",
                        "uniform float n;"):  # ints live in float registers, as in D3D9
        assert declaration in text
    assert "m[1]" in text and "pair[1][0]" in text
    assert re.search(r"a\[clamp\(int\(roundEven\(v\d+\)\), 0, 2\)\]", text)  # relative addressing, clamped


def test_struct_uniforms_are_a_located_refusal():
    fe = compile_source("struct L { vec3 c; }; uniform L light; void main() { gl_FragColor = vec4(light.c, 1.0); }",
                        "s.frag")
    with pytest.raises(SmcheckError, match="struct uniform 'light.c'"):
        emit_glsl(compile_program(fe, "ps_3_0"))


# ================================================================ per op, on the GPU
GRID_WIDTH = 32
LANES = 512  # 32 x 16 points
SPECIALS = (0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, 1e-6, -1e-6, 100.0, float("inf"), float("-inf"))
EVALUATED_OPS = sorted(op for op, d in OPS.items() if d.evaluate is not None)  # the arithmetic ops and vec


# source modifiers to run every op with: as read, all negated (so -0 reaches the op: the points
# deliver +0 only), and the first source reversed and -|x| (swizzles, abs and neg together)
MODIFIERS = ("plain", "negated", "reversed_neg_abs")


def modified_src(value: Value, index: int, modifier: str) -> Src:
    if modifier == "negated":
        return Src(value, neg=True)
    if modifier == "reversed_neg_abs" and index == 0:
        return Src(value, tuple(reversed(range(value.width))) if value.width > 1 else None, neg=True, abs=True)
    return Src(value)


def modified_array(array: np.ndarray, src: Src) -> np.ndarray:
    """What the op sees of ``array`` through ``src``'s swizzle and modifiers (for the tolerances)."""
    array = array[list(src.components)]
    array = np.abs(array) if src.abs else array
    return -array if src.neg else array


def op_program(op: str, widths: tuple[int, ...], sat: bool, modifier: str = "plain") -> ir.Program:
    items, srcs, inputs = [], [], {}
    for index, (name, width) in enumerate(zip("abc", widths)):
        value = Value(width)
        items.append(Inst("input", (), value, attrs={"name": name}))
        inputs[name] = ir.InputInfo(name, width)
        srcs.append(modified_src(value, index, modifier))
    result = Value(result_width(op, widths))
    items.append(Inst(op, tuple(srcs), result, sat=sat))
    out = result
    if result.width < 4:
        out = Value(4)
        items.append(Inst("vec", (Src(result), Src(Const((0.0,) * (4 - result.width)))), out))
    items.append(Inst("output", (Src(out),), attrs={"target": "color0"}))
    program = ir.Program(ir.Block(items), inputs=inputs, outputs={"color0": 4}, file=f"<{op}>", profile="ps_3_0")
    verify_program(program, after="test")
    return program


def operand_values(op: str, index: int, width: int, rng: np.random.Generator) -> np.ndarray:
    """(width, LANES) float32: ordinary values, wide magnitudes and the special ones, per op domain."""
    shape = (width, LANES)
    values = rng.uniform(-4, 4, shape)
    wide = rng.random(shape) < 0.2
    values[wide] = (rng.choice([-1, 1], shape) * 10.0 ** rng.uniform(-6, 6, shape))[wide]
    special = rng.random(shape) < 0.15
    values[special] = rng.choice(SPECIALS, shape)[special]
    # lanes 8..11 make NaN in sums and products (inf - inf, 0 * inf): _sat must turn it into 0
    values[:, 8:12] = [(np.inf, 0.0, np.inf, -np.inf), (0.0, np.inf, -np.inf, np.inf), (1.0, 1.0, -np.inf, np.inf)][index % 3]
    if op == "sincos":  # sincos needs an angle already in [-pi, pi]
        values = np.clip(rng.uniform(-np.pi, np.pi, shape), -np.pi, np.pi)
        values[:, :4] = [[0.0, np.pi, -np.pi, np.pi / 2]]
    if op == "exp":
        values = np.clip(values, -60, 60)
    if op == "pow" and index == 1:  # exponents: moderate, with 0, 1 and 2 (pow(x, 0) = 1)
        values = rng.choice([0.0, 1.0, 2.0, 0.5, -1.0, -0.5, 3.0], shape)
        values[:, ::3] = rng.uniform(-4, 4, (width, LANES))[:, ::3]
    if op == "nrm":
        values[:, :8] = 0.0  # zero vectors: 0, not NaN
    return values.astype(np.float32)


def draw_points(glsl: str, inputs: dict[str, np.ndarray]) -> np.ndarray:
    """The fragment shader run once per lane: lane i is a one-pixel point at (i % 32, i // 32)."""
    gl = gl_context()
    ctx = gl.ctx
    names = sorted(inputs)
    types = {n: "float" if inputs[n].shape[0] == 1 else f"vec{inputs[n].shape[0]}" for n in names}
    vertex = "\n".join(["#version 330", "in vec2 smc_position;",
                        *(f"in {types[n]} a_{n};\nout {types[n]} {n};" for n in names),
                        "void main() {", "    gl_Position = vec4(smc_position, 0.0, 1.0);",
                        *(f"    {n} = a_{n};" for n in names), "}"])
    program = ctx.program(vertex_shader=vertex, fragment_shader=glsl)
    height = LANES // GRID_WIDTH
    lane = np.arange(LANES)
    position = np.stack([(lane % GRID_WIDTH + 0.5) / GRID_WIDTH * 2 - 1, (lane // GRID_WIDTH + 0.5) / height * 2 - 1], 1)
    buffers = [(ctx.buffer(position.astype("f4").tobytes()), "2f", "smc_position")]
    buffers += [(ctx.buffer(np.ascontiguousarray(inputs[n].T, "f4").tobytes()), f"{inputs[n].shape[0]}f", f"a_{n}")
                for n in names]
    target = ctx.texture((GRID_WIDTH, height), 4, dtype="f4")
    fbo = ctx.framebuffer(color_attachments=[target])
    vao = ctx.vertex_array(program, buffers, skip_errors=True)
    try:
        ctx.disable(gl.mgl.DEPTH_TEST)
        ctx.point_size = 1.0
        fbo.use()
        fbo.clear(np.nan, np.nan, np.nan, np.nan)
        vao.render(gl.mgl.POINTS)
        pixels = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(height, GRID_WIDTH, 4)
        return pixels.reshape(LANES, 4).T.copy()
    finally:
        for handle in [vao, fbo, target, program, *(b[0] for b in buffers)]:
            handle.release()


EPS = 2.0 ** -23  # float32 unit roundoff x 2


def allowed_error(op: str, cpu: np.ndarray, srcs: list[np.ndarray]) -> np.ndarray:
    """How far llvmpipe may be from the interpreter: 0 for exactly rounded ops; for sums of
    products a few ulps of the terms' size (the driver may fuse a*b+c); for the transcendental
    ones a few ulps of what their polynomial approximations are relative to."""
    a = [np.abs(s.astype(np.float64)) for s in srcs]
    r = np.abs(cpu.astype(np.float64))
    if op == "mad":
        return 2 * EPS * (a[0] * a[1] + a[2])
    if op == "lrp":
        return 2 * EPS * (a[0] * a[1] + np.abs(1 - srcs[0].astype(np.float64)) * a[2] + a[2])
    if op in ("dp3", "dp4"):
        return 4 * EPS * (a[0] * a[1]).sum(0, keepdims=True)
    if op == "dp2add":
        return 4 * EPS * ((a[0][:2] * a[1][:2]).sum(0, keepdims=True) + a[2])
    if op == "crs":
        x, y = a
        return 2 * EPS * np.concatenate([x[[1]] * y[[2]] + x[[2]] * y[[1]], x[[2]] * y[[0]] + x[[0]] * y[[2]],
                                         x[[0]] * y[[1]] + x[[1]] * y[[0]]])
    if op in ("rsq", "exp"):
        return 4 * EPS * r
    if op == "nrm":  # a dot product, a reciprocal square root and a product
        return 8 * EPS * r + 8 * EPS * np.abs(srcs[0]).max(0, keepdims=True) * np.minimum(
            1 / np.sqrt((a[0] ** 2).sum(0, keepdims=True)), 3.4e38)
    if op in ("log", "sincos"):  # absolute error near zero crossings
        return 4 * EPS * np.maximum(r, 1.0)
    if op == "pow":  # exp2(b * log2 |a|): the error grows with the exponent it computes
        exponent = np.abs(a[1] * np.log2(np.where(a[0] > 0, a[0], 1)))
        return 8 * EPS * r * np.maximum(exponent, 1.0)
    return np.zeros(1)


def disagreement(op: str, cpu: np.ndarray, gpu: np.ndarray, srcs: list[np.ndarray]) -> np.ndarray:
    """Lanes where the GPU is not the interpreter: bit-identical (any NaN matches any NaN, and the
    sign of zero counts), or both finite and within :func:`allowed_error`."""
    identical = (cpu.view(np.uint32) == gpu.view(np.uint32)) | (np.isnan(cpu) & np.isnan(gpu))
    close = np.isfinite(cpu) & np.isfinite(gpu) & (np.abs(cpu.astype(np.float64) - gpu) <= allowed_error(op, cpu, srcs))
    return (~(identical | close)).any(axis=0)


def received(inputs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The values the fragment shader really gets from the points (the driver may, e.g., lose the
    sign of a zero on the way), read back through a shader that only copies them."""
    out = {}
    for name, value in inputs.items():
        v, o = Value(value.shape[0]), Value(4)
        items = [Inst("input", (), v, attrs={"name": name})]
        padded = Src(v) if value.shape[0] == 4 else None
        if padded is None:
            items.append(Inst("vec", (Src(v), Src(Const((0.0,) * (4 - value.shape[0])))), o))
            padded = Src(o)
        items.append(Inst("output", (padded,), attrs={"target": "color0"}))
        program = ir.Program(ir.Block(items), inputs={name: ir.InputInfo(name, value.shape[0])}, outputs={"color0": 4})
        out[name] = draw_points(emit_glsl(program), {name: value})[: value.shape[0]].copy()
    return out


@pytest.mark.gpu
@pytest.mark.parametrize("op", EVALUATED_OPS)
def test_each_op_template_matches_its_evaluate(op):
    """The GLSL template of ``op`` computes what ``OPS[op].evaluate`` computes, on llvmpipe.
    (dsx / dsy and the texture ops have no evaluate: the tests below and the scenes cover them.)"""
    rng = np.random.default_rng(sum(map(ord, op)))
    sat_variants = (False, True) if OPS[op].can_saturate else (False,)
    for widths in op_shapes(op):
        inputs = received(dict(zip("abc", (operand_values(op, k, w, rng) for k, w in enumerate(widths)))))
        for sat in sat_variants:
            for modifier in MODIFIERS:
                program = op_program(op, widths, sat, modifier)
                glsl = emit_glsl(program)
                with np.errstate(all="ignore"):
                    cpu = interp.run(program, inputs, {}, {}, quad_layout=False).colors["color0"]
                gpu = draw_points(glsl, inputs)
                width = result_width(op, widths)
                cpu, gpu = cpu[:width], gpu[:width]
                srcs = [modified_array(inputs[n], s) for n, s in zip("abc", program.body.items[len(widths)].args)]
                with np.errstate(all="ignore"):
                    bad = disagreement(op, cpu, gpu, srcs)
                if bad.any():
                    lanes = np.flatnonzero(bad)[:6]
                    rows = [f"  lane {i}: srcs {[s[:, i].tolist() for s in srcs]} cpu {cpu[:, i].tolist()} "
                            f"gpu {gpu[:, i].tolist()}" for i in lanes]
                    pytest.fail(f"{op}{'_sat' if sat else ''} {widths} {modifier}: {bad.sum()} of {LANES} lanes differ\n"
                                + "\n".join(rows) + "\n" + glsl)


@pytest.mark.gpu
@pytest.mark.parametrize("op", ["dsx", "dsy"])
def test_derivatives_match_the_interpreter(op):
    """dsx / dsy need pixel quads: a scene's quad, d(f(texCoord)), fine derivatives on both sides."""
    scene = with_resolution(load_scene(ROOT / "shaders" / "scenes" / "normal_map.toml"), 64)
    fe = compile_source(
        "#version 330\nin vec2 texCoord; layout(location = 0) out vec4 c;\n"
        f"void main() {{ vec2 t = texCoord * texCoord.yx; c = vec4({'dFdx' if op == 'dsx' else 'dFdy'}(t), t); }}",
        "d.frag")
    program = compile_program(fe, "ps_3_0")
    assert op in {inst.op for inst in ir.instructions(program.body)}
    gpu = render_scene(scene, shader_source_override=emit_glsl(program)).color
    lanes = rasterize(scene)
    run = interp.run(program, program_inputs(program, scene, lanes), {}, {}, covered=lanes.covered, derivatives="fine")
    cpu = lanes.to_image(np.where(lanes.covered, run.colors["color0"], np.nan).T)
    assert (np.isnan(cpu) == np.isnan(gpu)).all()
    with np.errstate(invalid="ignore"):
        input_gap = np.nanmax(np.abs(cpu[..., 2:] - gpu[..., 2:]))  # raster.py vs the driver's interpolation
        derivative_gap = np.nanmax(np.abs(cpu[..., :2] - gpu[..., :2]))
    assert np.nanmax(np.abs(cpu[..., :2])) > 0.1  # the derivatives are not trivially zero
    assert derivative_gap <= 2 * input_gap + 1e-7, (derivative_gap, input_gap)  # a difference of two such values


# ================================================================ constructs the shipped shaders lack, on the GPU
CONSTRUCTS_SHADER = """\
#version 330
// loops with continue and break, a local array read with a dynamic index, matrix and array uniforms, discard
uniform sampler2D normalBumpMap;
uniform mat3 rotate;
uniform mat4 palette;
uniform int count;
in vec2 texCoord;
in vec3 tsE;
layout(location = 0) out vec4 fragColor;

void main()
{
    float weights[4];
    for (int i = 0; i < 4; i++)
        weights[i] = float(i + 1) * 0.25;
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 8; i++) {
        if (i >= count)
            break;
        vec4 t = textureLod(normalBumpMap, texCoord * float(i + 1), 0.0);  // a gradient would unroll it (X3553)
        if (t.a < 0.5)
            continue;
        sum += rotate * t.rgb * weights[int(mod(float(i) + texCoord.y * 4.0, 4.0))];
    }
    int k = int(clamp(texCoord.x * 3.0, 0.0, 2.0));
    if (normalize(tsE).z < 0.45)
        discard;
    fragColor = vec4(sum * 0.25, 1.0) * (k == 2 ? palette[2] : k == 1 ? palette[1] : palette[0]);
}
"""

CONSTRUCTS_SCENE = """\
shader = "constructs.frag"
profile = "ps_3_0"
resolution = [128, 128]
[camera]
eye = [0.25, -1.9, 0.85]
[quad]
uv_scale = [3.0, 3.0]
[textures.normalBumpMap]
generator = "bricks"
size = 64
filter = "trilinear"
[uniforms]
rotate = [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
palette = [1.0, 0.5, 0.25, 1.0, 0.25, 1.0, 0.5, 1.0, 0.5, 0.25, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]
count = 6
[varyings]
texCoord = "texcoord"
tsE = "tangent_eye"
"""


@pytest.mark.gpu
@pytest.mark.parametrize("profile", ["ps_3_0", "ps_2_0"])
def test_loops_arrays_matrices_and_discard_survive(tmp_path, profile):
    """continue + break in a counted loop (ps_3_0: the do-while form), a local array written and read
    with dynamic indices, mat3 / mat4 uniforms and discard: the emitted GLSL draws the same picture."""
    (tmp_path / "constructs.frag").write_text(CONSTRUCTS_SHADER, encoding="utf-8")
    (tmp_path / "scene.toml").write_text(CONSTRUCTS_SCENE, encoding="utf-8")
    scene = load_scene(tmp_path / "scene.toml")
    program = compile_for_scene(scene, profile=profile).program
    glsl = emit_glsl(program)
    assert ("do {" in glsl) == (profile == "ps_3_0") and "roundEven" in glsl
    original, emitted = render_scene(scene), render_scene(scene, shader_source_override=glsl)
    discarded = np.isnan(original.color).any(-1) & original.covered
    assert 0.05 < discarded.mean() < 0.5  # the discard really discards some pixels
    assert (np.isnan(original.color) == np.isnan(emitted.color)).all()
    assert not over_lsb(original.color, emitted.color).any()


# ================================================================ per scene, on the GPU
def scene_cases() -> list[tuple[Path, str, str]]:
    """Every shipped scene x {ps_3_0, ps_2_0} x {generic, specialised on the scene's uniforms}."""
    return [(path, profile, mode) for path in SCENES for profile in ("ps_3_0", "ps_2_0")
            for mode in ("generic", "specialised")]


def compile_for(scene, profile: str, mode: str) -> ir.Program:
    """The program ``smcheck run`` executes (generic), or the one ``budget --scene`` counts."""
    if mode == "generic":
        return compile_for_scene(scene, profile=profile).program
    frontend = load_shader(scene.shader_path, dict(scene.defines))
    return compile_program(frontend, profile, constants=dict(scene.uniforms))


def over_lsb(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pixels covered in both images with some channel more than 1/255 apart."""
    gap = np.abs(a - b)
    return np.where(np.isnan(gap), 0.0, gap).max(axis=-1) > ONE_LSB * 1.0001


def near_ties(scene, profile: str) -> np.ndarray:
    """Pixels (grown to their 2x2 quad) whose interpreted result moves by more than 1/255 when every
    texel read is shifted by +-TIE_DELTA: a march stop or search side within TIE_DELTA of flipping."""
    original = sampler.Texture.sample
    runs = []
    try:
        for delta in (TIE_DELTA, -TIE_DELTA):
            sampler.Texture.sample = lambda self, *a, _d=np.float32(delta), **k: original(self, *a, **k) + _d
            runs.append(run_scene(scene, profile=profile, precision="fp32").color)
    finally:
        sampler.Texture.sample = original
    sensitive = over_lsb(*runs)
    h, w = sensitive.shape
    quads = sensitive[: h - h % 2, : w - w % 2].reshape(h // 2, 2, w // 2, 2).any(axis=(1, 3))
    sensitive[: h - h % 2, : w - w % 2] |= np.repeat(np.repeat(quads, 2, 0), 2, 1)
    return sensitive


@pytest.mark.gpu
@pytest.mark.parametrize("path, profile, mode", scene_cases(), ids=lambda v: v.stem if isinstance(v, Path) else v)
def test_emitted_glsl_draws_what_the_original_draws(path, profile, mode):
    """render(GLSL emitted from the IR after `profile`'s passes) == render(original shader)."""
    scene = with_resolution(load_scene(path), SIZE)
    try:
        program = compile_for(scene, profile, mode)
    except SmcheckError as exc:  # a data-dependent loop has no ps_2_0 form: that must be the reason
        assert profile == "ps_2_0" and scene.profile == "ps_3_0", exc
        assert "unable to unroll loop" in str(exc)
        return
    original = render_scene(scene)
    emitted = render_scene(scene, shader_source_override=emit_glsl(program))
    covered = original.covered
    assert (np.isnan(original.color).any(-1) == np.isnan(emitted.color).any(-1)).all(), "discarded pixels differ"
    depth_gap = np.abs(original.depth - emitted.depth)
    bad = (over_lsb(original.color, emitted.color) | (depth_gap > DEPTH_TOLERANCE)) & covered
    share = 1 - bad.sum() / covered.sum()
    print(f"{path.stem} {profile} {mode}: {share:.4%} of {covered.sum()} covered pixels agree, {bad.sum()} do not; "
          f"colour max {np.nanmax(np.abs(original.color - emitted.color)) * 255:.3f}/255, depth max {np.nanmax(depth_gap):.2e}")
    assert share >= MIN_AGREEMENT
    unexplained = bad & ~near_ties(scene, profile) if bad.any() else bad
    assert not unexplained.any(), f"{unexplained.sum()} pixels over 1/255 are not near-ties: {np.argwhere(unexplained)[:5].tolist()}"
