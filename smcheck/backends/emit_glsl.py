"""GLSL 3.30 from the IR after the passes, so a real OpenGL driver can check what the passes did.

:func:`emit_glsl` prints the very program that the cost model counts and the interpreter runs as a
``#version 330`` fragment shader with the original interface: ``in`` declarations under the
varyings' own names (the scene's vertex shader binds them by name), uniforms and samplers under
their own names and reconstructed types (render.py sets them by name), and one
``layout(location = N) out`` per colour target (``gl_FragDepth`` for ``depth``).  Rendering it and
the original shader on the same driver then tests the whole compiler: lowering, every pass, and
for ps_2_0 the unrolled, if-converted fallback (tests/test_emit_glsl.py, docs/emit-glsl.md)::

    %1:2 = input name=uv                         in vec2 uv;
    %2:4 = texld dim=2d, sampler=map, %1    ->   uniform sampler2D map;
    %3:3 = mad %2.xyz, 2.0, -1.0                 ...
    output target=color0, %3                     vec4 v2 = texture(map, v1);
                                                 vec3 v3 = v2.xyz * vec3(2.0) + vec3(-1.0);
                                                 o_color0 = v3;

Every op is printed with exactly the meaning ``ops.OPS[op].evaluate`` gives it (D3D9's, not
GLSL's where they differ: ``rsq`` and ``log`` of ``|x|``, ``pow`` of ``|a|`` with ``x^0 = 1``,
``nrm`` of a zero vector = 0, ``cmp`` as a select, ``lrp`` as ``a*b + (1-a)*c``, ``texkill`` on
``.xyz``), one statement per instruction, each followed by its IR line as a comment.  GLSL cannot
be derived from the Python lambdas, so :data:`TEMPLATES` keeps one template per op name; a test
requires a template for every op in ``ops.OPS`` and renders each ALU op against the interpreter.

Types come from the Program tables, which keep widths and register counts only: a uniform of
``registers`` = C·N columns of ``width`` R is ``matCxR name[N]`` (``vecR`` when C = 1; ints and
bools are floats, as in D3D9's constant registers).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError
from smcheck.ir.foldxp import round_float32
from smcheck.ir.nodes import Const, Inst, Src, Value
from smcheck.ir.ops import FLT_MAX, OPS, TEXTURE_OPS

XYZW = "xyzw"
INDENT = "    "
SAMPLER_TYPES = {"2d": "sampler2D", "cube": "samplerCube", "3d": "sampler3D"}
# built-in inputs: (expression, its width)
BUILTIN_INPUTS = {"frag_coord": ("gl_FragCoord", 4), "front_facing": ("(gl_FrontFacing ? 1.0 : 0.0)", 1),
                  "point_coord": ("gl_PointCoord", 2)}
# float32 bit patterns of the values a decimal literal cannot spell (or might fold differently)
SPECIAL_BITS = {"inf": 0x7F800000, "-inf": 0xFF800000, "nan": 0x7FC00000, "-0.0": 0x80000000}


@dataclass(frozen=True)
class Template:
    """One op's GLSL.  ``{0}``.. are its sources (atoms, already widened to the op's width),
    ``{T}`` the GLSL type of that width; plumbing ops fill named fields (``{sampler}``, ``{place}``,
    ``{target}``, ``{all}``).  ``scalar`` is the width-1 form where GLSL's differs (relational
    functions and selects work on vectors only)."""

    vector: str
    scalar: str | None = None

    def text(self, width: int) -> str:
        return self.scalar if width == 1 and self.scalar is not None else self.vector


T = Template
TEMPLATES: dict[str, Template] = {
    # arithmetic
    "mov": T("{0}"),
    "add": T("{0} + {1}"),
    "mul": T("{0} * {1}"),
    "mad": T("{0} * {1} + {2}"),
    "dp2add": T("dot({0}, {1}) + {2}"),
    "dp3": T("dot({0}, {1})"),
    "dp4": T("dot({0}, {1})"),
    "rcp": T("1.0 / {0}"),  # GL division: 1/0 = +inf, as D3D9's rcp
    "rsq": T("1.0 / sqrt(abs({0}))"),
    "exp": T("exp2({0})"),
    "log": T("log2(abs({0}))"),
    # GL leaves pow(0, y) and pow(x, 0) undefined (llvmpipe: pow(0, y) = 0, pow(inf, 0) = NaN); D3D9's follow
    # numpy's power: x^0 = 1, 0^y = +inf for y < 0, 0 for y > 0
    "pow": T("mix(mix(pow(abs({0}), {1}), mix({T}(0.0), {T}({INF}), lessThan({1}, {T}(0.0))), equal({0}, {T}(0.0))),"
             " {T}(1.0), equal({1}, {T}(0.0)))",
             "({1} == 0.0 ? 1.0 : {0} == 0.0 ? ({1} < 0.0 ? {INF} : 0.0) : pow(abs({0}), {1}))"),
    "nrm": T("{0} * min(1.0 / sqrt(dot({0}, {0})), {FLT_MAX})"),  # zero vector: 0 * FLT_MAX = 0
    "sincos": T("vec2(cos({0}), sin({0}))"),
    "frc": T("{0} - floor({0})"),
    "min": T("min({0}, {1})"),
    "max": T("max({0}, {1})"),
    "cmp": T("mix({2}, {1}, greaterThanEqual({0}, {T}(0.0)))", "({0} >= 0.0 ? {1} : {2})"),
    "lrp": T("{0} * {1} + (1.0 - {0}) * {2}"),
    "abs": T("abs({0})"),
    "crs": T("{0}.yzx * {1}.zxy - {0}.zxy * {1}.yzx"),
    "dsx": T("dFdx({0})"),
    "dsy": T("dFdy({0})"),
    # compare helpers: 1.0 / 0.0
    "slt": T("{T}(lessThan({0}, {1}))", "float({0} < {1})"),
    "sge": T("{T}(greaterThanEqual({0}, {1}))", "float({0} >= {1})"),
    "seq": T("{T}(equal({0}, {1}))", "float({0} == {1})"),
    "sne": T("{T}(notEqual({0}, {1}))", "float({0} != {1})"),
    # texture fetches
    "texld": T("texture({sampler}, {0})"),
    "texldb": T("texture({sampler}, {0}, {1})"),
    "texldp": T("textureProj({sampler}, {0})"),
    "texldl": T("textureLod({sampler}, {0}, {1})"),
    "texldd": T("textureGrad({sampler}, {0}, {1}, {2})"),
    "texkill": T("if (any(lessThan({0}, {T}(0.0)))) discard;", "if ({0} < 0.0) discard;"),  # on .xyz only
    # plumbing
    "input": T("{name}"),
    "uniform": T("{place}"),
    "load": T("{place}"),
    "store": T("{place} = {0};"),
    "output": T("{target} = {0};"),
    "vec": T("{T}({all})"),
}
CUBE_PROJECTION = T("texture({sampler}, {0}.xyz / {0}.w)")  # GLSL has no textureProj for cube maps
del T



def emit_glsl(program: ir.Program) -> str:
    """``program`` (after the passes) as a ``#version 330`` fragment shader.

    Raises :class:`SmcheckError` for what GLSL 3.30 cannot declare from the Program tables
    (uniforms of struct type, colour targets other than color0..color3).

        >>> from smcheck.pipeline import compile_program
        >>> from smcheck.frontend.load import compile_source
        >>> fe = compile_source("varying vec2 uv; void main() { gl_FragColor = vec4(inversesqrt(uv.x)); }", "a.frag")
        >>> print(emit_glsl(compile_program(fe, "ps_2_0")))
        #version 330
        // smcheck: a.frag after the ps_2_0 passes
        in vec2 uv;
        layout(location = 0) out vec4 o_color0;
        <BLANKLINE>
        void main()
        {
            o_color0 = vec4(0.0);
            vec2 v1 = uv;  // %1:2 = input name=uv
            float v2 = 1.0 / sqrt(abs(v1.x));  // %2:1 = rsq %1.x
            o_color0 = vec4(v2);  // output target=color0, %2.xxxx
        }
        <BLANKLINE>
    """
    return _Emitter(program).run()


def glsl_type(width: int) -> str:
    """``float`` / ``vec2`` .. ``vec4``."""
    return "float" if width == 1 else f"vec{width}"


def float_literal(value: float) -> str:
    """The shortest decimal that reads back as ``value`` rounded to float32, as a GLSL atom.

        >>> float_literal(0.1), float_literal(-2.0), float_literal(1e-5), float_literal(float("inf"))
        ('0.1', '(-2.0)', '1e-05', 'uintBitsToFloat(0x7f800000u)')
    """
    f = round_float32(value)
    key = "nan" if f != f else "-0.0" if f == 0 and str(f).startswith("-") else repr(f)
    if key in SPECIAL_BITS:
        return f"uintBitsToFloat({SPECIAL_BITS[key]:#010x}u)"
    for digits in range(1, 10):
        text = f"{f:.{digits}g}"
        if round_float32(float(text)) == f:
            break
    if not any(c in text for c in ".e"):
        text += ".0"
    return f"({text})" if text.startswith("-") else text


def _grouped_elements(types: dict[str, str]) -> dict[str, str]:
    """Declarations by name: the elements ``v[0]``, ``v[1]`` … of a sampler array, a varying array or
    a matrix varying's columns (one IR table entry each) become one array ``v[2]``.

        >>> _grouped_elements({"uv": "vec2", "v[0]": "vec4", "v[1]": "vec4"})
        {'uv': 'vec2', 'v[2]': 'vec4'}
    """
    sizes: dict[str, int] = {}
    element_type: dict[str, str] = {}
    for name, ty in types.items():
        base, _, index = name.partition("[")
        sizes[base] = max(sizes.get(base, 0), int(index.rstrip("]")) + 1 if index else 0)
        element_type[base] = ty
    return {f"{base}[{size}]" if size else base: element_type[base] for base, size in sizes.items()}


# ================================================================ the emitter
class _Emitter:
    def __init__(self, program: ir.Program):
        self.program = program
        self.ids: dict = {}  # ir.format_* numbering: v12 in the GLSL is %12 in `smcheck ir`
        self.locals: dict[int, ir.Local] = {}
        self.loop_flags = 0
        reserved = {*program.inputs, *program.uniforms, *program.samplers}
        clash = any(re.fullmatch(r"(v\d+|l\d+_\w*|o_\w+|broke\d+)", name) for name in reserved)
        self.prefix = "smc_" if clash else ""

    # ------------------------------------------------------------ whole program
    def run(self) -> str:
        body = self.block(self.program.body, 1, loop=None)
        lines = [
            "#version 330",
            f"// smcheck: {self.program.file} after the {self.program.profile or 'default'} passes",
            *self.declarations(),
            "",
            "void main()",
            "{",
            *self.prologue(),
            *body,
            "}",
        ]
        return "\n".join(lines) + "\n"

    def declarations(self) -> list[str]:
        p = self.program
        inputs = {name: glsl_type(info.width) for name, info in p.inputs.items() if info.builtin is None}
        lines = [f"in {ty} {name};" for name, ty in _grouped_elements(inputs).items()]
        lines += [self.uniform_declaration(info) for info in p.uniforms.values()]
        lines += self.sampler_declarations()
        for target, width in sorted(p.outputs.items()):
            if target != "depth":
                lines.append(f"layout(location = {self.location(target)}) out {glsl_type(width)} {self.target(target)};")
        return lines

    def sampler_declarations(self) -> list[str]:
        samplers = {name: SAMPLER_TYPES[info.dim] for name, info in self.program.samplers.items()}
        return [f"uniform {ty} {name};" for name, ty in _grouped_elements(samplers).items()]

    def uniform_declaration(self, info: ir.UniformInfo) -> str:
        if "." in info.name or "[" in info.name:
            raise SmcheckError.at(None, f"emit-glsl: struct uniform '{info.name}' cannot be declared from the IR tables",
                                  "E-emit-glsl")
        columns = info.registers // (info.array or 1)
        if columns == 1:
            ty = glsl_type(info.width)
        else:
            ty = f"mat{columns}" if columns == info.width else f"mat{columns}x{info.width}"
        return f"uniform {ty} {info.name}" + (f"[{info.array}]" if info.array else "") + ";"

    def prologue(self) -> list[str]:
        """Locals and outputs start at 0, as in the interpreter (mem2reg: an unwritten slot reads 0)."""
        lines = []
        for local in self.locals.values():
            name, ty = self.local_name(local), glsl_type(local.width)
            if local.array is None:
                lines.append(f"{INDENT}{ty} {name} = {_zero(ty)};")
            else:
                lines.append(f"{INDENT}{ty} {name}[{local.array}];")
                lines.append(f"{INDENT}for (int i = 0; i < {local.array}; ++i) {name}[i] = {_zero(ty)};")
        for target, width in sorted(self.program.outputs.items()):
            lines.append(f"{INDENT}{self.target(target)} = {_zero(glsl_type(1 if target == 'depth' else width))};")
        return lines

    # ------------------------------------------------------------ names
    def value_name(self, value: Value) -> str:
        ir._name(value, self.ids)
        return f"{self.prefix}v{self.ids[id(value)]}"

    def local_name(self, local: ir.Local) -> str:
        ir._name(local, self.ids)
        self.locals.setdefault(id(local), local)
        return f"{self.prefix}l{self.ids[id(local)]}_{re.sub(r'[^A-Za-z0-9]+', '_', local.name).strip('_')}"

    def target(self, target: str) -> str:
        return "gl_FragDepth" if target == "depth" else f"{self.prefix}o_{target}"

    def location(self, target: str) -> int:
        found = re.fullmatch(r"color([0-3])", target)
        if found is None:
            raise SmcheckError.at(None, f"emit-glsl: unknown output target '{target}'", "E-emit-glsl")
        return int(found.group(1))

    # ------------------------------------------------------------ control flow
    def block(self, block: ir.Block, depth: int, loop: "_LoopContext | None") -> list[str]:
        pad = INDENT * depth
        lines: list[str] = []
        for item in block.items:
            if isinstance(item, Inst):
                comment = ir.format_inst(item, self.ids)  # numbers the values before they are named
                lines.append(f"{pad}{self.inst(item)}  // {comment}")
            elif isinstance(item, ir.If):
                lines += self.if_(item, depth, loop)
            elif isinstance(item, ir.Loop):
                lines += self.loop(item, depth)
            elif isinstance(item, ir.Break):
                lines.append(pad + (loop.break_text if loop else "break;"))
            elif isinstance(item, ir.Continue):
                lines.append(pad + (loop.continue_text if loop else "continue;"))
            elif isinstance(item, ir.Return):
                lines.append(pad + "return;")
            else:
                raise SmcheckError.at(getattr(item, "span", None), f"emit-glsl: unknown IR item {type(item).__name__}")
        return lines

    def if_(self, item: ir.If, depth: int, loop) -> list[str]:
        pad = INDENT * depth
        ir.format_src(item.cond, self.ids)
        lines = [f"{pad}if ({self.src(item.cond)} != 0.0) {{"]
        lines += self.block(item.then, depth + 1, loop)
        if item.otherwise.items:
            lines.append(f"{pad}}} else {{")
            lines += self.block(item.otherwise, depth + 1, loop)
        lines.append(pad + "}")
        return lines

    def loop(self, item: ir.Loop, depth: int) -> list[str]:
        """``for (;;) { body continuing }``.  A ``continue`` must still run ``continuing``, so a
        loop that has both wraps its body in ``do { } while (false)``, whose ``break`` is the
        IR's continue, and the IR's break sets a flag that is tested after it."""
        pad = INDENT * depth
        bounds = " ".join(f"{k}={v}" for k, v in (("trips", item.trip_count), ("max", item.max_trips)) if v is not None)
        header = f"{pad}for (;;) {{" + (f"  // loop {bounds}" if bounds else "")
        if not (item.continuing.items and _continues(item.body)):
            lines = [header, *self.block(item.body, depth + 1, None)]
            if item.continuing.items:
                lines.append(f"{pad}{INDENT}// continuing")
                lines += self.block(item.continuing, depth + 1, None)
            return lines + [pad + "}"]
        self.loop_flags += 1
        flag = f"{self.prefix}broke{self.loop_flags}"
        inner = _LoopContext(break_text=f"{{ {flag} = true; break; }}", continue_text="break;  // continue")
        return [
            f"{pad}bool {flag} = false;",
            header,
            f"{pad}{INDENT}do {{",
            *self.block(item.body, depth + 2, inner),
            f"{pad}{INDENT}}} while (false);",
            f"{pad}{INDENT}if ({flag}) break;",
            f"{pad}{INDENT}// continuing",
            *self.block(item.continuing, depth + 1, None),
            pad + "}",
        ]

    # ------------------------------------------------------------ instructions
    def inst(self, inst: Inst) -> str:
        template = TEMPLATES.get(inst.op)
        if template is None:
            raise SmcheckError.at(inst.span, f"emit-glsl: no GLSL template for op '{inst.op}'", "E-emit-glsl")
        width = self.operation_width(inst)
        args = [self.src(a, width if self.widens(inst) else None) for a in self.operands(inst)]
        fields = {"T": glsl_type(width), "FLT_MAX": float_literal(FLT_MAX), "INF": float_literal(float("inf")),
                  "all": ", ".join(args)}
        fields.update(self.plumbing_fields(inst))
        if inst.op == "texldp" and inst.attrs.get("dim") == "cube":
            template = CUBE_PROJECTION
        text = template.text(width).format(*args, **fields)
        if OPS[inst.op].statement:  # its template is a whole statement
            return text
        if inst.sat:  # saturate(NaN) = 0: GLSL's clamp maps NaN to 0 on llvmpipe (tested per op)
            text = f"clamp({text}, 0.0, 1.0)"
        result = inst.result
        return f"{glsl_type(result.width)} {self.value_name(result)} = {text};"

    def operation_width(self, inst: Inst) -> int:
        """The width the template works at: the result's, or (texkill) its .xyz."""
        if inst.op == "texkill":
            return min(inst.args[0].width, 3)
        if inst.op in ("store", "output"):
            return inst.args[0].width
        return inst.result.width if inst.result is not None else 1

    def widens(self, inst: Inst) -> bool:
        """Width-1 sources of per-component ops replicate (ops.py's 'same' rule)."""
        return OPS[inst.op].result == "same"

    def operands(self, inst: Inst) -> tuple[Src, ...]:
        if inst.op == "texkill":  # only .xyz is tested (D3D9 texkill)
            src = inst.args[0]
            return (Src(src.ref, src.components[:3], src.neg, src.abs),)
        if inst.op in ("uniform", "load"):
            return ()  # the index is part of {place}
        if inst.op == "store":
            return inst.args[:1]
        return inst.args

    def plumbing_fields(self, inst: Inst) -> dict[str, str]:
        a, op = inst.attrs, inst.op
        if op in TEXTURE_OPS:
            return {"sampler": a["sampler"]}
        if op == "input":
            builtin = self.program.inputs[a["name"]].builtin
            if builtin is None:
                return {"name": a["name"]}
            name, width = BUILTIN_INPUTS[builtin]
            return {"name": name if inst.result.width == width else f"{name}.{XYZW[:inst.result.width]}"}
        if op == "uniform":
            return {"place": self.uniform_place(inst)}
        if op in ("load", "store"):
            local = a["local"]
            index = inst.args[0] if op == "load" and inst.args else inst.args[1] if op == "store" and len(inst.args) > 1 else None
            place = self.local_name(local) + (self.element(index, local.array) if index is not None else "")
            mask = a.get("mask")
            if op == "store" and mask is not None and tuple(mask) != tuple(range(local.width)):
                place += "." + "".join(XYZW[c] for c in mask)
            return {"place": place}
        if op == "output":
            return {"target": self.target(a["target"])}
        return {}

    def element(self, index: Src, size: int) -> str:
        """``[i]``, rounded half to even and clamped, as the interpreter indexes."""
        if isinstance(index.ref, Const):
            value = _modified(index.ref.values[index.components[0]], index)
            return f"[{min(max(round(value), 0), size - 1)}]"
        return f"[clamp(int(roundEven({self.src(index)})), 0, {size - 1})]"

    def uniform_place(self, inst: Inst) -> str:
        """Register ``r`` of a uniform: the variable, a column, an element or an element's column."""
        info = self.program.uniforms[inst.attrs["name"]]
        base = int(inst.attrs.get("register", 0))
        columns = info.registers // (info.array or 1)
        if inst.args:  # relative addressing: register base + index, rounded and clamped
            offset = f" + {base}" if base else ""
            register = f"clamp(int(roundEven({self.src(inst.args[0])})){offset}, 0, {info.registers - 1})"
        elif info.registers == 1:
            return info.name
        else:
            register = str(base)
        if info.array is None or columns == 1:
            return f"{info.name}[{register}]" if info.registers > 1 else info.name
        if not inst.args:
            return f"{info.name}[{base // columns}][{base % columns}]"
        return f"{info.name}[({register}) / {columns}][({register}) % {columns}]"

    # ------------------------------------------------------------ operands
    def src(self, src: Src, width: int | None = None) -> str:
        """A source as a GLSL atom (safe before a swizzle or an operator), widened to ``width``
        when it is a width-1 source of a wider per-component op."""
        if isinstance(src.ref, Const):
            values = [_modified(src.ref.values[c], src) for c in src.components]
            if width is not None and len(values) == 1 and width > 1:
                values = values * width
            return _vector_literal(values)
        text = self.value_name(src.ref)
        comps = src.components
        if src.ref.width == 1:
            if len(comps) > 1:
                text = f"{glsl_type(len(comps))}({text})"
        elif comps != tuple(range(src.ref.width)):
            text += "." + "".join(XYZW[c] for c in comps)
        if src.abs:
            text = f"abs({text})"
        if src.neg:
            text = f"(-{text})"
        if width is not None and len(comps) == 1 and width > 1:
            text = f"{glsl_type(width)}({text})"
        return text


def _unwrap(atom: str) -> str:
    return atom[1:-1] if atom.startswith("(-") else atom


def _zero(ty: str) -> str:
    return "0.0" if ty == "float" else f"{ty}(0.0)"


@dataclass(frozen=True)
class _LoopContext:
    """How the IR's break / continue are spelled inside a loop whose body runs in a do-while."""

    break_text: str
    continue_text: str


def _continues(block: ir.Block) -> bool:
    """Whether ``block`` has a Continue for its own loop (not one of a nested loop)."""
    for item in block.items:
        if isinstance(item, ir.Continue):
            return True
        if isinstance(item, ir.If) and (_continues(item.then) or _continues(item.otherwise)):
            return True
    return False


def _modified(value: float, src: Src) -> float:
    """A constant component through the source modifiers, in float32 like the interpreter."""
    value = round_float32(value)
    if src.abs:
        value = abs(value)
    return -value if src.neg else value


def _vector_literal(values: list[float]) -> str:
    if len(values) == 1:
        return float_literal(values[0])
    literals = [_unwrap(float_literal(v)) for v in values]  # a constructor argument needs no parentheses
    if len(set(literals)) == 1:
        return f"{glsl_type(len(literals))}({literals[0]})"
    return f"{glsl_type(len(literals))}({', '.join(literals)})"
