"""A seeded, grammar-based generator of random GLSL fragment shaders (docs/generator.md).

``generate(seed, version)`` returns the text of one fragment shader for GLSL 1.10, 1.20, ES 1.00 or
3.30 (``version`` "110", "120", "100", "330").  The same seed and version give the same text on
every run and every Python version: the only source of randomness is ``random.Random(seed).random()``
(whose Mersenne-Twister stream and int seeding are stable), every choice is made from it with the
helpers below, and nothing iterates over a set or formats a computed float.

The programs are typed from the start (no implicit int -> float conversion, which 1.10 and ES 1.00
do not have), every loop terminates (constant trip counts, or counters that move towards a uniform
bound on every path, incremented before any ``continue``), and they stay inside what Direct3D 9 can
express: no unsigned or bitwise integers, no integer division or modulo, no texture size queries.
A few constructs that ps_2_0 refuses (derivatives, explicit LOD and gradients, loops with a uniform
bound, a computed index into a uniform array, gl_FragCoord) are switched on per program with a small
probability, and program sizes are drawn from a distribution skewed towards small shaders, so that
a good share of the programs fit ps_2_0 and most fit ps_3_0.

``generate_with_features(seed, version)`` also returns how often each construct was emitted (the
names in ``CONSTRUCTS`` and ``builtin:<name>``); the tests check that every construct appears.

CLI::

    python -m smcheck.tools.shadergen --seed 0 --count 100 --out gen/               # mixed versions
    python -m smcheck.tools.shadergen --seed 7 --count 1 --version 330 --out -       # print one

Standard library only: this module imports nothing from smcheck.
"""

from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path

#: bump when the generator's output for some seed changes (goldens record it)
GENERATOR_VERSION = 1

#: "100" is GLSL ES 1.00
VERSIONS = ("110", "120", "100", "330")

#: the constructs the generator tracks (besides "builtin:<name>"), see docs/generator.md
CONSTRUCTS = (
    "function", "void_function", "out_param", "inout_param", "early_return", "multi_return",
    "if", "if_else", "else_if", "nested_if", "ternary", "logical_op", "bvec_relational",
    "for_const", "for_uniform", "for_uniform_break", "for_down", "while", "while_uniform", "do_while",
    "nested_loop", "break", "continue", "return_in_loop",
    "const_array", "local_array", "uniform_array", "loop_indexed_array", "computed_index",
    "struct", "struct_constructor", "struct_param",
    "mat2", "mat3", "mat4", "matrix_vector", "vector_matrix", "matrix_product", "transpose",
    "matrix_column", "matrix_comp_mult",
    "swizzle", "swizzle_write", "compound_assign", "increment",
    "texture_2d", "texture_cube", "texture_lod", "texture_grad", "texture_cube_lod", "texture_proj",
    "texture_bias", "dependent_read", "texture_in_loop",
    "dFdx", "dFdy", "fwidth", "discard", "frag_coord", "precision", "precision_qualifier",
    "const_scalar",
)

#: built-in functions the generator calls (each is counted as "builtin:<name>")
BUILTINS = (
    "abs", "sign", "floor", "ceil", "fract", "mod", "min", "max", "clamp", "mix", "step", "smoothstep",
    "length", "distance", "dot", "cross", "normalize", "reflect", "refract", "faceforward",
    "pow", "exp", "exp2", "log", "log2", "sqrt", "inversesqrt",
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "radians", "degrees",
    "any", "all", "lessThan", "greaterThan", "lessThanEqual", "greaterThanEqual", "notEqual",
    "matrixCompMult",
)
#: 1.30+ only (emitted for 3.30)
BUILTINS_330 = ("trunc", "round", "sinh", "cosh", "tanh")

VEC = ("float", "vec2", "vec3", "vec4")
SIZE = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}
MATS = {"mat2": 2, "mat3": 3, "mat4": 4}
COMPONENTS = "xyzw"


def vec_of(n: int) -> str:
    return VEC[n - 1]


class Var:
    __slots__ = ("kind", "length", "name", "reads", "tainted", "type", "writable")

    def __init__(self, name, type_, kind, writable=False, tainted=False, length=0):
        self.name, self.type, self.kind = name, type_, kind
        self.writable, self.tainted, self.length = writable, tainted, length
        self.reads = 0


class Function:
    __slots__ = ("calls", "implicit_gradients", "name", "params", "ret")

    def __init__(self, name, ret, params, implicit_gradients):
        self.name, self.ret, self.params = name, ret, params   # params: [(qualifier, type, name)]
        #: its body samples with implicit derivatives (or takes derivatives): not callable in a dynamic loop
        self.implicit_gradients = implicit_gradients
        self.calls = 0


class Gen:
    """One program: the random choices, the symbols in scope and the emitted lines."""

    def __init__(self, seed: int, version: str):
        if version not in VERSIONS:
            raise ValueError(f"version must be one of {', '.join(VERSIONS)}, not {version!r}")
        self.rng = random.Random(seed)
        self.version = version
        self.es = version == "100"
        self.modern = version == "330"
        self.features: dict[str, int] = {}
        self.counter = 0
        self.used_uniforms: dict[str, str] = {}     # name -> declaration
        self.used_varyings: dict[str, str] = {}
        self.extensions: list[str] = []
        self.scopes: list[list[Var]] = []
        self.functions: list[Function] = []
        self.lines: list[str] = []
        self.indent = 0
        self.tex_left = 0
        self.tainted_expr = False    # the expression being generated reads a texture
        self.in_dynamic_loop = 0
        self.implicit_gradients = 0  # texture reads with implicit derivatives and dFdx/dFdy/fwidth so far
        self.symbol = False          # the expression being generated reads some variable
        self.used_consts: list[str] = []
        self.fn_ret: str | None = None
        self.loop_depth = 0
        self.if_depth = 0
        self._plan()

    # ------------------------------------------------------------ random helpers (random() only)

    def r(self) -> float:
        return self.rng.random()

    def chance(self, p: float) -> bool:
        return self.rng.random() < p

    def randint(self, lo: int, hi: int) -> int:
        return lo + min(int(self.rng.random() * (hi - lo + 1)), hi - lo)

    def pick(self, seq):
        return seq[min(int(self.rng.random() * len(seq)), len(seq) - 1)]

    def weighted(self, pairs):
        """pairs: [(weight, value)]; weights <= 0 are skipped."""
        pairs = [(w, v) for w, v in pairs if w > 0]
        total = sum(w for w, _ in pairs)
        x = self.rng.random() * total
        for w, v in pairs:
            x -= w
            if x < 0:
                return v
        return pairs[-1][1]

    def lit(self, lo: float = 0.05, hi: float = 2.0) -> str:
        """A float literal with two decimals, from integers only (no float formatting)."""
        n = self.randint(int(lo * 100), int(hi * 100))
        return f"{n // 100}.{n % 100:02d}"

    def note(self, name: str, n: int = 1) -> None:
        self.features[name] = self.features.get(name, 0) + n

    def fresh(self, prefix: str) -> str:
        self.counter += 1
        return f"{prefix}{self.counter}"

    # ------------------------------------------------------------ the program's plan

    def _plan(self) -> None:
        """Size and optional features, drawn once; most programs are small."""
        self.size_class = self.weighted([(36, "tiny"), (30, "small"), (22, "medium"), (12, "large")])
        self.n_stmts = {"tiny": (2, 5), "small": (4, 8), "medium": (7, 12), "large": (11, 18)}[self.size_class]
        self.max_depth = {"tiny": 2, "small": 2, "medium": 3, "large": 3}[self.size_class]
        self.tex_left = {"tiny": 2, "small": 3, "medium": 5, "large": 7}[self.size_class]
        self.n_functions = self.weighted([(40, 0), (30, 1), (20, 2), (10, 3)])
        if self.size_class == "tiny":
            self.n_functions = min(self.n_functions, 1)
        self.use_derivs = self.chance(0.10)
        self.use_lod = self.chance(0.10)
        self.use_grad = self.chance(0.06)
        self.use_uniform_loop = self.chance(0.12)
        self.use_computed_index = self.chance(0.05)
        self.use_frag_coord = self.chance(0.04)
        self.const_scalars = [(name, self.lit(0.1, 3.0)) for name in ("K_GAIN", "K_EDGE")
                              if self.chance(0.15)]
        self.use_cube = self.chance(0.25)
        self.use_discard = self.chance(0.18)
        self.use_struct = self.chance(0.25)
        self.use_matrices = self.chance(0.35)
        self.use_const_array = self.chance(0.25)
        self.use_uniform_array = self.chance(0.15) or self.use_computed_index
        self.use_proj = self.chance(0.06)
        self.use_bias = self.chance(0.06)
        self.loop_weight = self.weighted([(45, 0.0), (35, 1.0), (20, 2.0)])
        self.varyings = [("v_uv", "vec2")] + [v for v in (("v_normal", "vec3"), ("v_pos", "vec3"),
                                                          ("v_color", "vec4"), ("v_uv2", "vec2"))
                                              if self.chance(0.45)]
        self.uniforms = [u for u in (("u_time", "float"), ("u_scale", "float"), ("u_bias", "float"),
                                     ("u_tint", "vec4"), ("u_light", "vec3"), ("u_params", "vec4"),
                                     ("u_offset", "vec2"), ("u_color", "vec3"))
                         if self.chance(0.5)] or [("u_tint", "vec4")]
        self.samplers = ["s_tex0"] + (["s_tex1"] if self.chance(0.5) else []) + \
            (["s_tex2"] if self.chance(0.25) else [])
        self.struct_fields = [("albedo", "vec3"), ("roughness", "float"), ("normal", "vec3"),
                              ("weight", "float"), ("tint", "vec4")]
        if self.use_struct:
            n = self.randint(2, 4)
            self.struct_fields = self.struct_fields[:n]
        self.const_arrays: list[Var] = []
        if self.use_const_array and version_has_const_arrays(self.version):
            t = self.pick(("float", "vec2", "vec3", "vec4"))
            self.const_arrays.append(Var("K_WEIGHTS", t, "const", length=self.randint(3, 5)))

    # ------------------------------------------------------------ symbols

    def push(self) -> None:
        self.scopes.append([])

    def pop(self) -> None:
        self.scopes.pop()

    def close_block(self) -> None:
        """Leave an inner block: locals it never read flow into a variable outside it (no dead code)."""
        inner = self.scopes[-1]
        unread = [v for v in inner if v.reads == 0 and v.kind == "local"]
        outer = [v for scope in self.scopes[:-1] for v in scope if v.writable and v.length == 0 and v.type in SIZE]
        for v in unread:
            if not outer:
                break
            target = self.pick(outer)
            self.emit(self.fold_into(target, v))
        self.pop()

    def value_of(self, v: Var) -> str:
        """A float/vecN expression reading `v` (a struct: a field, an array: two elements)."""
        v.reads += 1
        if v.type == "Surface":
            f, _ = self.pick(self.struct_fields)
            return f"{v.name}.{f}"
        if v.length:
            return f"({v.name}[0] + {v.name}[{v.length - 1}])"
        if v.type in MATS:
            return f"{v.name}[{self.randint(0, MATS[v.type] - 1)}]"
        return v.name

    def type_of_value(self, v: Var, value: str) -> str:
        if v.type == "Surface":
            return dict(self.struct_fields)[value.split(".")[1]]
        if v.type in MATS:
            return vec_of(MATS[v.type])
        return v.type

    def convert(self, value: str, have: str, want: str) -> str:
        """`value` of type `have` as type `want` (prefix swizzle, or widened with constructor)."""
        h, w = SIZE[have], SIZE[want]
        if h == w:
            return value
        if h == 1:
            return value if w == 1 else f"{want}({value})"
        if w < h:
            return f"{value}.{COMPONENTS[:w]}"
        return f"{want}({value}, {', '.join(['0.0'] * (w - h))})"

    def fold_into(self, target: Var, v: Var) -> str:
        value = self.value_of(v)
        have = self.type_of_value(v, value)
        if v.tainted:
            target.tainted = True
        return f"{target.name} += {self.convert(value, have, target.type)} * {self.lit(0.1, 0.9)};"

    def declare(self, var: Var) -> Var:
        self.scopes[-1].append(var)
        return var

    def locals(self, pred=lambda v: True) -> list[Var]:
        return [v for scope in self.scopes for v in scope if pred(v)]

    def uniform(self, name: str, type_: str, decl: str | None = None) -> str:
        self.used_uniforms.setdefault(name, decl or f"uniform {type_} {name};")
        return name

    def varying(self, name: str, type_: str) -> str:
        kw = "in" if self.modern else "varying"
        self.used_varyings.setdefault(name, f"{kw} {type_} {name};")
        return name

    # ------------------------------------------------------------ expressions

    def expr(self, t: str, depth: int) -> str:
        """An expression of type `t` (float/vecN/matN)."""
        if t in MATS:
            return self.mat_expr(t, depth)
        if depth <= 0:
            return self.leaf(t)
        n = SIZE[t]
        choice = self.weighted([
            (30, "leaf"), (22, "binop"), (14, "builtin1"), (10, "builtin2"), (6, "builtin3"),
            (5 if n == 1 else 0, "scalar_fn"), (4 if n > 1 else 0, "construct"),
            (3, "ternary"), (7 if self.tex_left > 0 else 0, "texture"),
            (6 if self.use_matrices and n > 1 else 0, "matrix"),
            (6 if self.callable(t) else 0, "call"),
            (4 if self.struct_vars(t) else 0, "field"),
            (4 if self.array_sources(t) else 0, "array"),
            (3 if self.use_derivs and not self.in_dynamic_loop else 0, "deriv"),
            (2 if n == 3 else 0, "vec3_fn"),
            (2 if self.modern else 0, "builtin330"),
        ])
        return getattr(self, "e_" + choice)(t, depth)

    def leaf(self, t: str) -> str:
        n = SIZE[t]
        options = []
        for v in self.locals(lambda v: v.kind in ("local", "param") and v.length == 0 and v.type in SIZE):
            if v.type == t:
                options.append((6, ("var", v)))
            elif SIZE[v.type] > 1:
                options.append((2, ("swz", v)))
        for name, vt in self.varyings:
            if vt == t:
                options.append((3, ("varying", name, vt)))
            elif SIZE[vt] >= 2:
                options.append((1, ("varying_swz", name, vt)))
        for name, ut in self.uniforms:
            if ut == t:
                options.append((3, ("uniform", name, ut)))
            elif SIZE[ut] >= 2:
                options.append((1, ("uniform_swz", name, ut)))
        loops = self.locals(lambda v: v.kind == "loop")
        if t == "float" and loops:
            options.append((3, ("counter", self.pick(loops))))
        for name, _ in self.const_scalars:
            if t == "float":
                options.append((2, ("const", name)))
        options.append((4, ("literal",)))
        what = self.weighted(options)
        kind = what[0]
        if kind != "literal":
            self.symbol = True
        if kind in ("var", "swz"):
            what[1].reads += 1
        if kind == "var":
            if what[1].tainted:
                self.tainted_expr = True
            return what[1].name
        if kind == "swz":
            if what[1].tainted:
                self.tainted_expr = True
            return what[1].name + self.swizzle(SIZE[what[1].type], n)
        if kind == "varying":
            return self.varying(what[1], what[2])
        if kind == "varying_swz":
            return self.varying(what[1], what[2]) + self.swizzle(SIZE[what[2]], n)
        if kind == "uniform":
            return self.uniform(what[1], what[2])
        if kind == "uniform_swz":
            return self.uniform(what[1], what[2]) + self.swizzle(SIZE[what[2]], n)
        if kind == "counter":
            return f"float({what[1].name})"
        if kind == "const":
            self.note("const_scalar")
            if what[1] not in self.used_consts:
                self.used_consts.append(what[1])
            return what[1]

        return self.literal(t)

    def literal(self, t: str) -> str:
        n = SIZE[t]
        if n == 1:
            return self.lit()
        if self.chance(0.5):
            return f"{t}({self.lit()})"
        return f"{t}({', '.join(self.lit(0.0, 1.0) for _ in range(n))})"

    def swizzle(self, have: int, want: int) -> str:
        self.note("swizzle")
        comps = COMPONENTS[:have]
        if want == 1:
            return "." + self.pick(comps)
        return "." + "".join(self.pick(comps) for _ in range(want))

    def e_leaf(self, t, depth):
        return self.leaf(t)

    def e_binop(self, t, depth):
        op = self.weighted([(4, "+"), (3, "-"), (5, "*"), (1, "/")])
        a = self.expr(t, depth - 1)
        if op == "/":
            return f"({a} / {self.lit(0.5, 4.0)})"
        if t != "float" and self.chance(0.3):
            b = self.expr("float", depth - 1)
            if self.chance(0.5) and op in "+*":
                return f"({b} {op} {a})"
        else:
            b = self.expr(t, depth - 1)
        return f"({a} {op} {b})"

    def e_builtin1(self, t, depth):
        name = self.pick(("abs", "sign", "floor", "ceil", "fract", "exp", "exp2", "log", "log2", "sqrt",
                          "inversesqrt", "sin", "cos", "tan", "asin", "acos", "atan", "radians",
                          "degrees", "normalize"))
        if name == "normalize" and t == "float":
            name = "abs"
        self.note("builtin:" + name)
        a = self.expr(t, depth - 1)
        if name in ("log", "log2", "sqrt", "inversesqrt"):
            return f"{name}(abs({a}) + {self.lit(0.1, 1.0)})"      # keep the argument in the domain
        if name in ("asin", "acos"):
            return f"{name}(clamp({a}, -1.0, 1.0))"
        if name == "normalize":
            return f"normalize({a} + {t}({self.lit(0.1, 0.5)}))"
        if name == "exp":
            return f"exp(clamp({a}, -4.0, 4.0))"
        return f"{name}({a})"

    def e_builtin2(self, t, depth):
        name = self.pick(("mod", "min", "max", "pow", "step", "atan2", "reflect", "mix2"))
        if name == "reflect" and t == "float":
            name = "min"
        a = self.expr(t, depth - 1)
        scalar_ok = t != "float" and self.chance(0.35)
        b = self.expr("float" if scalar_ok else t, depth - 1)
        if name == "mod":
            self.note("builtin:mod")
            return f"mod({a}, {self.lit(0.5, 3.0) if self.chance(0.5) else b + ' + ' + self.lit(1.0, 2.0)})"
        if name in ("min", "max"):
            self.note("builtin:" + name)
            return f"{name}({a}, {b})"
        if name == "pow":
            self.note("builtin:pow")
            return f"pow(abs({a}), {t}({self.lit(0.5, 4.0)}))" if t != "float" else \
                f"pow(abs({a}), {self.lit(0.5, 4.0)})"
        if name == "step":
            self.note("builtin:step")
            return f"step({b}, {a})"
        if name == "atan2":
            self.note("builtin:atan2")
            return f"atan({a}, {self.expr(t, depth - 1)} + {t}({self.lit(0.1, 1.0)}))" if t != "float" \
                else f"atan({a}, {self.expr(t, depth - 1)} + {self.lit(0.1, 1.0)})"
        if name == "reflect":
            self.note("builtin:reflect")
            return f"reflect({a}, normalize({self.expr(t, depth - 1)} + {t}({self.lit(0.1, 0.5)})))"
        self.note("builtin:mix")
        return f"mix({a}, {self.expr(t, depth - 1)}, {self.lit(0.0, 1.0)})"

    def e_builtin3(self, t, depth):
        name = self.pick(("clamp", "mix", "smoothstep", "faceforward", "refract"))
        if name in ("faceforward", "refract") and t == "float":
            name = "clamp"
        self.note("builtin:" + name)
        a = self.expr(t, depth - 1)
        if name == "clamp":
            if self.chance(0.5):
                return f"clamp({a}, 0.0, 1.0)"
            lo = self.lit(0.0, 0.5)
            return f"clamp({a}, {lo}, {self.lit(0.6, 2.0)})"
        if name == "mix":
            b = self.expr(t, depth - 1)
            w = self.expr("float" if self.chance(0.6) else t, depth - 1)
            return f"mix({a}, {b}, clamp({w}, 0.0, 1.0))"
        if name == "smoothstep":
            e0 = self.lit(0.0, 0.4)
            return f"smoothstep({e0}, {self.lit(0.5, 1.5)}, {a})"
        n = self.expr(t, depth - 1)
        if name == "faceforward":
            return f"faceforward({a}, {n}, {self.expr(t, depth - 1)})"
        return f"refract(normalize({a} + {t}({self.lit(0.1, 0.5)})), " \
               f"normalize({n} + {t}({self.lit(0.1, 0.5)})), {self.lit(0.5, 0.95)})"

    def e_scalar_fn(self, t, depth):
        name = self.pick(("length", "distance", "dot", "dot", "any", "all"))
        n = self.randint(2, 4)
        v = vec_of(n)
        if name in ("any", "all"):
            self.note("bvec_relational")
            self.note("builtin:" + name)
            rel = self.pick(("lessThan", "greaterThan", "lessThan", "greaterThan", "lessThanEqual",
                             "greaterThanEqual", "notEqual"))
            self.note("builtin:" + rel)
            cond = f"{name}({rel}({self.expr(v, depth - 1)}, {self.literal(v)}))"
            return f"({cond} ? {self.expr('float', depth - 1)} : {self.lit()})"
        self.note("builtin:" + name)
        if name == "length":
            return f"length({self.expr(v, depth - 1)})"
        return f"{name}({self.expr(v, depth - 1)}, {self.expr(v, depth - 1)})"

    def e_vec3_fn(self, t, depth):
        self.note("builtin:cross")
        return f"cross({self.expr('vec3', depth - 1)}, {self.expr('vec3', depth - 1)})"

    def e_builtin330(self, t, depth):
        name = self.pick(BUILTINS_330)
        self.note("builtin:" + name)
        a = self.expr(t, depth - 1)
        if name in ("sinh", "cosh", "tanh"):
            return f"{name}(clamp({a}, -3.0, 3.0))"
        return f"{name}({a})"

    def e_construct(self, t, depth):
        n = SIZE[t]
        parts, left = [], n
        while left > 0:
            k = self.randint(1, left)
            if k == n:
                k = n - 1
            parts.append(self.expr(vec_of(k), depth - 1))
            left -= k
        return f"{t}({', '.join(parts)})"

    def e_ternary(self, t, depth):
        self.note("ternary")
        return f"({self.cond(depth - 1)} ? {self.expr(t, depth - 1)} : {self.expr(t, depth - 1)})"

    def e_field(self, t, depth):
        var, field = self.pick(self.struct_vars(t))
        var.reads += 1
        self.symbol = True
        return f"{var.name}.{field}"

    def e_array(self, t, depth):
        arr = self.pick(self.array_sources(t))
        return self.index(arr)

    def e_deriv(self, t, depth):
        name = self.pick(("dFdx", "dFdy", "fwidth"))
        self.note(name)
        self.implicit_gradients += 1
        return f"{name}({self.expr(t, depth - 1)})"

    def e_call(self, t, depth):
        fn = self.pick(self.callable(t))
        fn.calls += 1
        self.symbol = True
        self.tainted_expr = self.tainted_expr or fn.implicit_gradients > 0
        args = []
        for qual, pt, _ in fn.params:
            if qual == "in":
                args.append(self.expr(pt, depth - 1) if pt != "Surface" else self.struct_value(depth - 1))
        return f"{fn.name}({', '.join(args)})"

    def e_texture(self, t, depth):
        return self.swizzled(self.texture_read(depth), t)

    def e_matrix(self, t, depth):
        n = SIZE[t]
        m = vec_of(n).replace("vec", "mat")
        self.note(m)
        mexpr = self.mat_expr(m, depth - 1)
        v = self.expr(t, depth - 1)
        if self.chance(0.7):
            self.note("matrix_vector")
            return f"({mexpr} * {v})"
        self.note("vector_matrix")
        return f"({v} * {mexpr})"

    def swizzled(self, v4: str, t: str) -> str:
        n = SIZE[t]
        if n == 4:
            return v4
        self.note("swizzle")
        return f"{v4}.{self.pick(('xyz', 'rgb', 'zyx'))[:n] if n == 3 else self.swz_n(n)}"

    def swz_n(self, n):
        return "".join(self.pick(COMPONENTS) for _ in range(n))

    def mat_expr(self, m: str, depth: int) -> str:
        n = MATS[m]
        self.note(m)
        local = self.locals(lambda v: v.type == m)
        options = [(4, "uniform"), (3 if local else 0, "local"), (3, "construct")]
        if depth > 0:
            options += [(2, "product"), (2 if version_has_transpose(self.version) else 0, "transpose"),
                        (1, "compmult")]
        what = self.weighted(options)
        if what == "uniform":
            return self.uniform(f"u_{m}", m)
        if what == "local":
            v = self.pick(local)
            v.reads += 1
            return v.name
        if what == "product":
            self.note("matrix_product")
            return f"({self.mat_expr(m, depth - 1)} * {self.mat_expr(m, depth - 1)})"
        if what == "transpose":
            self.note("transpose")
            return f"transpose({self.mat_expr(m, depth - 1)})"
        if what == "compmult":
            self.note("matrix_comp_mult")
            self.note("builtin:matrixCompMult")
            return f"matrixCompMult({self.mat_expr(m, depth - 1)}, {self.mat_expr(m, depth - 1)})"
        if n == 2 and self.chance(0.5):
            a = self.expr("float", min(depth, 1))
            return f"mat2(cos({a}), sin({a}), -sin({a}), cos({a}))"
        if self.chance(0.4):
            return f"{m}({self.lit(0.5, 2.0)})"
        cols = [self.expr(vec_of(n), min(depth, 1)) for _ in range(n)]
        return f"{m}({', '.join(cols)})"

    def cond(self, depth: int) -> str:
        """A bool expression."""
        kind = self.weighted([(8, "cmp"), (2, "logic"), (1, "not")])
        if kind == "logic":
            self.note("logical_op")
            return f"({self.cmp(depth)} {self.pick(('&&', '||'))} {self.cmp(depth)})"
        if kind == "not":
            self.note("logical_op")
            return f"!{self.cmp(depth)}"
        return self.cmp(depth)

    def cmp(self, depth: int) -> str:
        """A comparison that is not a constant (it reads a variable)."""
        self.symbol = False
        a = self.expr("float", max(depth, 0))
        if not self.symbol:
            a = self.leaf_symbol("float")
        return f"({a} {self.pick(('<', '>', '<=', '>='))} {self.lit(0.0, 1.0)})"

    def leaf_symbol(self, t: str) -> str:
        """A leaf that is a variable, a varying or a uniform (never a literal)."""
        for _ in range(8):
            self.symbol = False
            e = self.leaf(t)
            if self.symbol:
                return e
        name, vt = self.varyings[0]
        return self.varying(name, vt) + (self.swizzle(SIZE[vt], SIZE[t]) if vt != t else "")

    # ------------------------------------------------------------ textures

    def tex_name(self, kind: str) -> str:
        """The texture function of this version for kind 2d/cube/lod/grad/cubelod/proj."""
        if self.modern:
            return {"2d": "texture", "cube": "texture", "lod": "textureLod", "grad": "textureGrad",
                    "cubelod": "textureLod", "proj": "textureProj"}[kind]
        if kind in ("lod", "grad", "cubelod"):
            ext = "GL_EXT_shader_texture_lod" if self.es else "GL_ARB_shader_texture_lod"
            if ext not in self.extensions:
                self.extensions.append(ext)
            suffix = "EXT" if self.es else ""
            return {"lod": "texture2DLod" + suffix, "cubelod": "textureCubeLod" + suffix,
                    "grad": "texture2DGrad" + ("EXT" if self.es else "ARB")}[kind]
        return {"2d": "texture2D", "cube": "textureCube", "proj": "texture2DProj"}[kind]

    def coord(self, depth: int) -> str:
        """A vec2 coordinate: the varying, a scaled/offset one, or a dependent one."""
        base = self.varying("v_uv", "vec2") if self.chance(0.75) or "v_uv2" not in dict(self.varyings) \
            else self.varying("v_uv2", "vec2")
        tainted = [v for v in self.locals(lambda v: v.tainted and v.type in SIZE and v.length == 0)]
        if tainted and self.chance(0.5):
            self.note("dependent_read")
            self.tainted_expr = True
            v = self.pick(tainted)
            part = v.name if v.type == "vec2" else (v.name + (self.swizzle(SIZE[v.type], 2)
                                                             if SIZE[v.type] > 1 else ""))
            return f"{base} + {part} * {self.lit(0.01, 0.2)}"
        k = self.weighted([(5, "plain"), (3, "scaled"), (2, "expr")])
        if k == "plain":
            return base
        if k == "scaled":
            return f"{base} * {self.lit(0.5, 4.0)}"
        return f"{base} + {self.expr('vec2', min(depth, 1))} * {self.lit(0.01, 0.1)}"

    def texture_read(self, depth: int) -> str:
        self.tex_left -= 1
        self.tainted_expr = True
        if self.loop_depth:
            self.note("texture_in_loop")
        # inside a loop with a uniform bound, implicit derivatives are not allowed: explicit LOD
        need_lod = self.in_dynamic_loop > 0
        if need_lod and not (self.use_lod or self.use_grad):
            self.use_lod = True
        kinds = [(10, "2d"), (4 if self.use_cube else 0, "cube"), (4 if self.use_lod else 0, "lod"),
                 (3 if self.use_grad else 0, "grad"), (2 if self.use_cube and self.use_lod else 0, "cubelod"),
                 (2 if self.use_proj else 0, "proj"), (2 if self.use_bias else 0, "bias")]
        if need_lod:
            kinds = [(w, k) for w, k in kinds if k in ("lod", "grad", "cubelod")]
        kind = self.weighted(kinds)
        if kind in ("2d", "cube", "proj", "bias"):
            self.implicit_gradients += 1
        sampler = self.pick(self.samplers)
        if kind in ("cube", "cubelod"):
            self.uniform("s_env", "samplerCube")
            direction = self.pick([n for n, t in self.varyings if t == "vec3"] or ["v_uv"])
            if direction == "v_uv":
                d = f"vec3({self.varying('v_uv', 'vec2')} * 2.0 - 1.0, 1.0)"
            else:
                d = self.varying(direction, "vec3")
                if self.chance(0.4):
                    d = f"reflect({d}, vec3(0.0, 0.0, 1.0))"
                    self.note("builtin:reflect")
            self.note("texture_cube")
            if kind == "cubelod":
                self.note("texture_cube_lod")
                return f"{self.tex_name('cubelod')}(s_env, {d}, {self.lit(0.0, 4.0)})"
            return f"{self.tex_name('cube')}(s_env, {d})"
        self.uniform(sampler, "sampler2D")
        uv = self.coord(depth)
        self.note("texture_2d")
        if kind == "lod":
            self.note("texture_lod")
            return f"{self.tex_name('lod')}({sampler}, {uv}, {self.lit(0.0, 3.0)})"
        if kind == "grad":
            self.note("texture_grad")
            base = self.varying("v_uv", "vec2")
            if self.chance(0.5) and not self.in_dynamic_loop:
                self.implicit_gradients += 1
                self.note("dFdx")
                self.note("dFdy")
                if self.es and "GL_OES_standard_derivatives" not in self.extensions:
                    self.extensions.append("GL_OES_standard_derivatives")
                return f"{self.tex_name('grad')}({sampler}, {uv}, dFdx({base}), dFdy({base}))"
            return f"{self.tex_name('grad')}({sampler}, {uv}, vec2({self.lit(0.0, 0.05)}), " \
                   f"vec2({self.lit(0.0, 0.05)}))"
        if kind == "proj":
            self.note("texture_proj")
            return f"{self.tex_name('proj')}({sampler}, vec3({uv}, {self.lit(1.0, 2.0)}))"
        if kind == "bias":
            self.note("texture_bias")
            return f"{self.tex_name('2d')}({sampler}, {uv}, {self.lit(0.0, 2.0)})"
        return f"{self.tex_name('2d')}({sampler}, {uv})"

    # ------------------------------------------------------------ arrays and structs

    def array_sources(self, t: str) -> list[Var]:
        out = [a for a in self.const_arrays if a.type == t]
        out += self.locals(lambda v: v.length > 0 and v.type == t and v.kind == "local")
        if self.use_uniform_array and t == "vec4":
            out.append(Var("u_weights", "vec4", "uniform", length=4))
        return out

    def index(self, arr: Var) -> str:
        arr.reads += 1
        self.symbol = True
        if arr.tainted:
            self.tainted_expr = True
        if arr.kind == "const":
            self.note("const_array")
        elif arr.kind == "uniform":
            self.note("uniform_array")
            self.uniform("u_weights", "vec4", "uniform vec4 u_weights[4];")
        else:
            self.note("local_array")
        loops = [v for v in self.locals(lambda v: v.kind == "loop" and v.length > 0 and v.length <= arr.length)]
        if loops and self.chance(0.7):
            self.note("loop_indexed_array")
            return f"{arr.name}[{self.pick(loops).name}]"
        if arr.kind == "uniform" and self.use_computed_index and self.chance(0.6):
            self.note("computed_index")
            return f"{arr.name}[int(clamp({self.expr('float', 1)} * {arr.length}.0, 0.0, {arr.length - 1}.0))]"
        return f"{arr.name}[{self.randint(0, arr.length - 1)}]"

    def struct_vars(self, t: str) -> list[tuple[Var, str]]:
        return [(v, f) for v in self.locals(lambda v: v.type == "Surface") for f, ft in self.struct_fields
                if ft == t]

    def struct_value(self, depth: int) -> str:
        local = self.locals(lambda v: v.type == "Surface")
        if local and self.chance(0.7):
            return self.pick(local).name
        self.note("struct_constructor")
        return "Surface(" + ", ".join(self.expr(ft, max(depth, 0)) for _, ft in self.struct_fields) + ")"

    def callable(self, t: str) -> list[Function]:
        return [f for f in self.functions if f.ret == t and all(q == "in" for q, _, _ in f.params)
                and not (self.in_dynamic_loop and f.implicit_gradients)]

    # ------------------------------------------------------------ statements

    def emit(self, line: str) -> None:
        self.lines.append("    " * self.indent + line)

    def new_local(self, t: str | None = None) -> Var:
        t = t or self.weighted([(3, "float"), (2, "vec2"), (4, "vec3"), (4, "vec4")])
        self.tainted_expr = False
        e = self.expr(t, self.randint(1, self.max_depth))
        name = self.fresh("x")
        qualifier = ""
        if self.es and self.chance(0.12):
            self.note("precision_qualifier")
            qualifier = self.pick(("lowp ", "mediump ", "highp "))
        self.emit(f"{qualifier}{t} {name} = {e};")
        return self.declare(Var(name, t, "local", writable=True, tainted=self.tainted_expr))

    def writable(self) -> list[Var]:
        return self.locals(lambda v: v.writable and v.length == 0 and v.type in SIZE)

    def block(self, n: int) -> None:
        for _ in range(n):
            self.statement()

    def statement(self) -> None:
        in_fn = self.fn_ret is not None
        w = self.writable()
        kind = self.weighted([
            (30, "decl"), (16 if w else 0, "assign"), (5 if any(SIZE[v.type] > 1 for v in w) else 0, "swz_write"),
            (12 if self.if_depth < 3 else 2, "if"),
            (8 * self.loop_weight if self.loop_depth < 2 else 0, "loop"),
            (4 if self.loop_depth else 0, "break"), (3 if self.loop_depth else 0, "continue"),
            (5 if in_fn and self.if_depth + self.loop_depth > 0 else 0, "return"),
            (3 if self.use_discard and not in_fn and self.fn_ret is None else 0, "discard"),
            (4 if self.void_functions() and not in_fn else 0, "call_void"),
            (3 if self.use_struct and not self.locals(lambda v: v.type == "Surface") else 0, "struct"),
            (2 if self.use_struct and self.locals(lambda v: v.type == "Surface") else 0, "field_write"),
            (3 if self.use_matrices else 0, "mat_local"),
            (2 if not self.locals(lambda v: v.length > 0) else 0, "local_array"),
        ])
        getattr(self, "s_" + kind)()

    def s_decl(self):
        self.new_local()

    def s_assign(self):
        v = self.pick(self.writable())
        self.tainted_expr = False
        if self.chance(0.15) and v.type == "float":
            self.note("increment")
            self.emit(f"{v.name} += 1.0;" if self.chance(0.5) else f"{v.name}++;")
            return
        op = self.weighted([(4, "="), (3, "+="), (3, "*="), (1, "-=")])
        if op != "=":
            self.note("compound_assign")
        e = self.expr(v.type, self.randint(1, self.max_depth))
        if op == "*=" and self.chance(0.5):
            e = self.lit(0.5, 1.5)
        self.emit(f"{v.name} {op} {e};")
        v.tainted = v.tainted or self.tainted_expr

    def s_swz_write(self):
        v = self.pick([v for v in self.writable() if SIZE[v.type] > 1])
        n = SIZE[v.type]
        k = self.randint(1, n - 1)
        comps = list(COMPONENTS[:n])
        chosen = []
        for _ in range(k):
            c = self.pick(comps)
            comps.remove(c)
            chosen.append(c)
        self.note("swizzle_write")
        self.tainted_expr = False
        self.emit(f"{v.name}.{''.join(chosen)} {self.pick(('=', '+=', '*='))} {self.expr(vec_of(k), 1)};")
        v.tainted = v.tainted or self.tainted_expr

    def s_if(self):
        self.note("if")
        if self.if_depth > 0:
            self.note("nested_if")
        self.emit(f"if {wrap(self.cond(1))} {{")
        self.inner_block()
        shape = self.weighted([(5, "if"), (4, "else"), (2, "elseif")])
        if shape == "else":
            self.note("if_else")
            self.emit("} else {")
            self.inner_block()
        elif shape == "elseif":
            self.note("else_if")
            self.emit(f"}} else if {wrap(self.cond(1))} {{")
            self.inner_block()
            if self.chance(0.5):
                self.emit("} else {")
                self.inner_block()
        self.emit("}")

    def inner_block(self, n: int | None = None) -> None:
        self.indent += 1
        self.if_depth += 1
        self.push()
        self.block(n if n is not None else self.randint(1, 2 if self.size_class in ("tiny", "small") else 3))
        self.close_block()
        self.if_depth -= 1
        self.indent -= 1

    def loop_body(self, counter: Var | None, dynamic: bool, pre: str | None = None) -> None:
        self.indent += 1
        self.loop_depth += 1
        self.in_dynamic_loop += dynamic
        self.push()
        if counter is not None:
            self.declare(counter)
        if pre:
            self.emit(pre)
        n = self.randint(1, 2 if self.loop_depth > 1 or self.size_class == "tiny" else 3)
        self.block(n)
        # something the loop carries out of itself, so that it is not dead code
        targets = [v for v in self.writable() if v not in self.scopes[-1]]
        if targets:
            v = self.pick(targets)
            self.tainted_expr = False
            self.emit(f"{v.name} += {self.expr(v.type, 1)} * {self.lit(0.05, 0.5)};")
            v.tainted = v.tainted or self.tainted_expr
        self.close_block()
        self.in_dynamic_loop -= dynamic
        self.loop_depth -= 1
        self.indent -= 1

    def s_loop(self, kind: str | None = None):
        if self.loop_depth > 0:
            self.note("nested_loop")
        if not self.writable():
            self.new_local()
        nested = self.loop_depth > 0
        kind = kind or self.weighted([
            (6, "for"), (2, "for_down"), (2 if self.use_uniform_loop else 0, "for_uniform"),
            (2, "for_uniform_break"), (3, "while"), (2 if self.use_uniform_loop else 0, "while_uniform"),
            (3, "do_while")])
        trips = self.randint(2, 3 if nested else 6)
        i = self.fresh("i")
        if kind == "for":
            self.note("for_const")
            self.emit(f"for (int {i} = 0; {i} < {trips}; {i}++) {{")
            self.loop_body(Var(i, "int", "loop", length=trips), False)
        elif kind == "for_down":
            self.note("for_const")
            self.note("for_down")
            self.emit(f"for (int {i} = {trips}; {i} > 0; {i}--) {{")
            self.loop_body(Var(i, "int", "loop"), False)
        elif kind == "for_uniform":
            self.note("for_uniform")
            self.uniform("u_count", "int")
            self.emit(f"for (int {i} = 0; {i} < u_count; {i}++) {{")
            self.loop_body(Var(i, "int", "loop"), True)
        elif kind == "for_uniform_break":
            self.note("for_const")
            self.note("for_uniform_break")
            self.note("break")
            self.uniform("u_steps", "float")
            self.emit(f"for (int {i} = 0; {i} < {trips + 2}; {i}++) {{")
            self.loop_body(Var(i, "int", "loop", length=trips + 2), False,
                           pre=f"if (float({i}) >= u_steps) break;")
        elif kind in ("while", "while_uniform"):
            # the counter moves first, so a later continue cannot skip it
            if kind == "while":
                self.note("while")
                self.emit(f"int {i} = 0;")
                self.emit(f"while ({i} < {trips}) {{")
                self.loop_body(Var(i, "int", "loop"), False, pre=f"{i}++;")
            else:
                self.note("while")
                self.note("while_uniform")
                self.uniform("u_steps", "float")
                f = self.fresh("t")
                self.emit(f"float {f} = 0.0;")
                self.emit(f"while ({f} < u_steps) {{")
                self.loop_body(None, True, pre=f"{f} += 1.0;")
            self.emit("}")
            return
        else:
            self.note("do_while")
            self.emit(f"int {i} = 0;")
            self.emit("do {")
            self.loop_body(Var(i, "int", "loop"), False, pre=f"{i}++;")
            self.emit(f"}} while ({i} < {trips});")
            return
        self.emit("}")

    def s_break(self):
        self.note("break")
        self.emit(f"if {wrap(self.cond(1))} break;")

    def s_continue(self):
        self.note("continue")
        self.emit(f"if {wrap(self.cond(1))} continue;")

    def s_return(self):
        self.note("early_return")
        if self.loop_depth:
            self.note("return_in_loop")
        self.returns += 1
        if self.fn_ret == "void":
            self.emit(f"if {wrap(self.cond(1))} return;")
            return
        self.tainted_expr = False
        self.emit(f"if {wrap(self.cond(1))} return {self.expr(self.fn_ret, 1)};")

    def s_discard(self):
        self.note("discard")
        self.emit(f"if {wrap(self.cond(1))} discard;")

    def void_functions(self) -> list[Function]:
        return [f for f in self.functions if f.ret == "void" and not (self.in_dynamic_loop and f.implicit_gradients)]

    def s_call_void(self):
        fn = self.pick(self.void_functions())
        fn.calls += 1
        args = []
        for qual, pt, _ in fn.params:
            if qual == "in":
                args.append(self.expr(pt, 1) if pt != "Surface" else self.struct_value(0))
            else:
                targets = [v for v in self.writable() if v.type == pt]
                v = self.pick(targets) if targets else self.new_local(pt)
                args.append(v.name)
                v.tainted = True   # conservatively: the callee may have read a texture
        self.emit(f"{fn.name}({', '.join(args)});")

    def s_struct(self):
        self.note("struct")
        name = self.fresh("s")
        if self.chance(0.5):
            self.emit(f"Surface {name} = {self.struct_value(1)};")
        else:
            self.emit(f"Surface {name};")
            for f, ft in self.struct_fields:
                self.emit(f"{name}.{f} = {self.expr(ft, 1)};")
        self.declare(Var(name, "Surface", "local"))

    def s_field_write(self):
        v = self.pick(self.locals(lambda v: v.type == "Surface"))
        f, ft = self.pick(self.struct_fields)
        self.emit(f"{v.name}.{f} {self.pick(('=', '+=', '*='))} {self.expr(ft, 1)};")

    def s_mat_local(self):
        m = self.pick(tuple(MATS))
        name = self.fresh("m")
        self.emit(f"{m} {name} = {self.mat_expr(m, 1)};")
        if self.chance(0.4):
            self.note("matrix_column")
            t = vec_of(MATS[m])
            self.tainted_expr = False
            col = self.fresh("x")
            self.emit(f"{t} {col} = {name}[{self.randint(0, MATS[m] - 1)}];")
            self.declare(Var(col, t, "local", writable=True))
        self.declare(Var(name, m, "local"))

    def s_local_array(self):
        t = self.pick(("float", "vec3", "vec4"))
        n = self.randint(2, 4)
        name = self.fresh("a")
        self.emit(f"{t} {name}[{n}];")
        for k in range(n):
            self.emit(f"{name}[{k}] = {self.expr(t, 1)};")
        self.note("local_array")
        self.declare(Var(name, t, "local", length=n, tainted=True))

    # ------------------------------------------------------------ functions and main

    def function(self, k: int) -> None:
        ret = self.weighted([(3, "float"), (2, "vec2"), (4, "vec3"), (4, "vec4"), (3, "void")])
        params = []
        for _ in range(self.randint(1, 3)):
            pt = self.weighted([(3, "float"), (2, "vec2"), (4, "vec3"), (3, "vec4"),
                                (2 if self.use_struct else 0, "Surface")])
            qual = "in"
            if ret == "void" or (self.chance(0.2) and pt != "Surface"):
                qual = self.pick(("out", "inout")) if pt != "Surface" else "in"
            params.append((qual, pt, f"p{len(params)}"))
        if ret == "void" and all(q == "in" for q, _, _ in params):
            params.append(("out", "vec3", f"p{len(params)}"))
        name = f"fn{k}"
        self.note("function")
        if ret == "void":
            self.note("void_function")
        for q, pt, _ in params:
            if q == "out":
                self.note("out_param")
            elif q == "inout":
                self.note("inout_param")
            if pt == "Surface":
                self.note("struct_param")
                self.note("struct")
        sig = ", ".join(f"{q} {t} {n}" if q != "in" else f"{t} {n}" for q, t, n in params)
        self.emit(f"{ret} {name}({sig}) {{")
        self.indent += 1
        self.push()
        self.fn_ret, self.returns = ret, 0
        gradients_before = self.implicit_gradients
        for q, pt, pn in params:
            if pt == "Surface":
                self.declare(Var(pn, pt, "param"))
            elif q == "out":
                self.emit(f"{pn} = {self.literal(pt)};")    # defined on every path
                self.declare(Var(pn, pt, "param", writable=True))
            else:
                self.declare(Var(pn, pt, "param", writable=True))
        lo, hi = self.n_stmts
        # early returns: an if (maybe nested) returning before the end, in most functions
        if self.chance(0.75):
            self.early_return_block()
        self.block(self.randint(max(1, lo // 2), max(2, hi // 2)))
        unread = [v for v in self.scopes[-1] if v.reads == 0 and v.kind == "local"]
        if ret != "void":
            self.tainted_expr = False
            parts = [self.expr(ret, self.max_depth)]
            for v in unread:
                value = self.value_of(v)
                parts.append(self.convert(value, self.type_of_value(v, value), ret))
            self.emit(f"return {' + '.join(parts)};")
            self.returns += 1
        else:
            outs = [Var(pn, pt, "param", writable=True) for q, pt, pn in params if q != "in"]
            for v in unread:
                self.emit(self.fold_into(self.pick(outs), v))
        if self.returns > 1:
            self.note("multi_return")
        self.pop()
        self.fn_ret = None
        self.indent -= 1
        self.emit("}")
        self.emit("")
        self.functions.append(Function(name, ret, params, self.implicit_gradients > gradients_before))

    def early_return_block(self) -> None:
        self.note("if")
        self.note("early_return")
        self.returns += 1
        ret = "return;" if self.fn_ret == "void" else None
        self.emit(f"if {wrap(self.cond(1))} {{")
        self.indent += 1
        if self.chance(0.4):
            self.note("nested_if")
            self.note("if")
            self.emit(f"if {wrap(self.cond(1))} {{")
            self.indent += 1
            self.emit(ret or f"return {self.expr(self.fn_ret, 1)};")
            self.indent -= 1
            self.emit("}")
            self.returns += 1
        self.emit(ret or f"return {self.expr(self.fn_ret, 1)};")
        self.indent -= 1
        self.emit("}")

    def main(self) -> None:
        self.emit("void main() {")
        self.indent += 1
        self.push()
        self.fn_ret = None
        lo, hi = self.n_stmts
        if self.use_frag_coord:
            self.note("frag_coord")
            name = self.fresh("x")
            self.emit(f"vec2 {name} = gl_FragCoord.xy * {self.lit(0.001, 0.01)};")
            self.declare(Var(name, "vec2", "local", writable=True))
        # the colour being built up: a target for the values computed in inner blocks
        if self.tex_left > 0 and self.chance(0.6):
            self.tainted_expr = False
            name = self.fresh("x")
            self.emit(f"vec4 {name} = {self.texture_read(1)};")
            self.declare(Var(name, "vec4", "local", writable=True, tainted=True))
        else:
            self.new_local(self.pick(("vec3", "vec4")))
        self.block(self.randint(lo, hi))
        self.ensure_features()
        for fn in self.functions:      # every function is called at least once
            if fn.calls:
                continue
            fn.calls += 1
            args = []
            for qual, pt, _ in fn.params:
                if qual == "in":
                    args.append(self.expr(pt, 1) if pt != "Surface" else self.struct_value(0))
                else:
                    targets = [v for v in self.writable() if v.type == pt]
                    args.append(self.pick(targets).name if targets else self.new_local(pt).name)
            call = f"{fn.name}({', '.join(args)})"
            if fn.ret == "void":
                self.emit(call + ";")
            else:
                name = self.fresh("x")
                self.emit(f"{fn.ret} {name} = {call};")
                self.declare(Var(name, fn.ret, "local", writable=True))
        out = "fragColor" if self.modern else "gl_FragColor"
        self.tainted_expr = False
        parts = [self.expr("vec4", 1)]
        for v in self.scopes[-1]:
            if v.kind == "local" and (v.reads == 0 or v.type in SIZE and v.length == 0):
                value = self.value_of(v)
                parts.append(self.as_vec4(value, self.type_of_value(v, value)))
        self.emit(f"{out} = {' + '.join(parts)};")
        self.pop()
        self.indent -= 1
        self.emit("}")

    def ensure_features(self) -> None:
        """The optional features this program drew but its random statements did not reach."""
        f = self.features
        if self.use_uniform_loop and not (f.get("for_uniform") or f.get("while_uniform")):
            self.s_loop(self.pick(("for_uniform", "for_uniform", "while_uniform")))
        if self.const_arrays and not f.get("const_array"):
            arr = self.const_arrays[0]
            target = self.pick(self.writable())
            i = self.fresh("i")
            self.note("for_const")
            self.note("const_array")
            self.note("loop_indexed_array")
            self.emit(f"for (int {i} = 0; {i} < {arr.length}; {i}++) {{")
            self.emit(f"    {target.name} += {self.convert(f'{arr.name}[{i}]', arr.type, target.type)} * "
                      f"{self.expr(target.type, 1)};")
            self.emit("}")
        if self.use_derivs and not (f.get("dFdx") or f.get("dFdy") or f.get("fwidth")):
            target = self.pick(self.writable())
            self.emit(f"{target.name} += {self.e_deriv(target.type, 2)};")
        if self.use_discard and not f.get("discard"):
            self.s_discard()

    def as_vec4(self, value: str, t: str) -> str:
        n = SIZE[t]
        if n == 4:
            return value
        if n == 1:
            return f"vec4({value})"
        return f"vec4({value}, {', '.join(['1.0'] * (4 - n))})"

    # ------------------------------------------------------------ the whole text

    def program(self) -> str:
        self.push()          # globals
        body_start = len(self.lines)
        for k in range(self.n_functions):
            self.function(k)
        self.main()
        body = self.lines[body_start:]
        derivs = any(d in line for line in body for d in ("dFdx", "dFdy", "fwidth"))
        if self.es and derivs and "GL_OES_standard_derivatives" not in self.extensions:
            self.extensions.append("GL_OES_standard_derivatives")
        head = [f"#version {self.version}"]
        for ext in self.extensions:
            head.append(f"#extension {ext} : {'enable' if 'derivatives' in ext else 'require'}")
        if self.es:
            self.note("precision")
            head.append(f"precision {self.pick(('mediump', 'highp'))} float;")
        head.append("")
        used = "\n".join(body)
        if self.use_struct and "Surface" in used:
            head.append("struct Surface {")
            head += [f"    {ft} {f};" for f, ft in self.struct_fields]
            head.append("};")
            head.append("")
        for name, value in self.const_scalars:
            if name in self.used_consts:
                head.append(f"const float {name} = {value};")
        head += [decl for name, decl in self.used_uniforms.items() if not decl.startswith("uniform sampler")]
        head += [decl for name, decl in self.used_uniforms.items() if decl.startswith("uniform sampler")]
        head += list(self.used_varyings.values())
        if self.modern:
            head.append("out vec4 fragColor;")
        for arr in self.const_arrays:
            if arr.name in used:
                values = ", ".join(self.literal(arr.type) for _ in range(arr.length))
                head.append(f"const {arr.type} {arr.name}[{arr.length}] = {arr.type}[{arr.length}]({values});")
        head.append("")
        return "\n".join(head + body) + "\n"


def wrap(cond: str) -> str:
    """`if` wants parentheses around its condition; avoid doubling them."""
    if cond.startswith("(") and matching_paren(cond) == len(cond) - 1:
        return cond
    return f"({cond})"


def matching_paren(s: str) -> int:
    depth = 0
    for k, ch in enumerate(s):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return k
    return -1


def version_has_const_arrays(version: str) -> bool:
    return version in ("120", "330")


def version_has_transpose(version: str) -> bool:
    return version in ("120", "330")


def version_for_seed(seed: int) -> str:
    """The version a seed gets in a mixed batch: the four in turn."""
    return VERSIONS[seed % len(VERSIONS)]


def generate_with_features(seed: int, version: str) -> tuple[str, dict[str, int]]:
    """The program for (seed, version) and how often it uses each construct."""
    gen = Gen(seed, version)
    text = gen.program()
    return text, dict(sorted(gen.features.items()))


def generate(seed: int, version: str) -> str:
    """The fragment shader for (seed, version); deterministic."""
    return generate_with_features(seed, version)[0]


def file_name(seed: int, version: str) -> str:
    return f"gen_{seed}_{version}.frag"


def coverage_table(first: int, count: int, version: str = "mixed") -> str:
    """Markdown: per construct, in how many of the programs it appears and how often in all."""
    programs: dict[str, int] = {}
    uses: dict[str, int] = {}
    lines = 0
    for seed in range(first, first + count):
        text, features = generate_with_features(seed, version_for_seed(seed) if version == "mixed" else version)
        lines += len(text.splitlines())
        for name, n in features.items():
            programs[name] = programs.get(name, 0) + 1
            uses[name] = uses.get(name, 0) + n
    names = list(CONSTRUCTS) + [f"builtin:{b}" for b in BUILTINS + BUILTINS_330]
    title = (f"{count} programs (seeds {first}..{first + count - 1}, version {version}), "
             f"{lines / max(count, 1):.0f} lines on average")
    out = [title, "",
           "| construct | programs | % | uses |", "|---|---:|---:|---:|"]
    for name in names:
        n = programs.get(name, 0)
        out.append(f"| {name} | {n} | {100 * n // max(count, 1)} | {uses.get(name, 0)} |")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m smcheck.tools.shadergen",
                                     description="Write random GLSL fragment shaders (seeded, deterministic).")
    parser.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    parser.add_argument("--count", type=int, default=1, help="how many consecutive seeds (default 1)")
    parser.add_argument("--version", default="mixed", choices=("mixed",) + VERSIONS,
                        help="GLSL version: 110, 120, 100 (ES 1.00), 330, or mixed (seed %% 4 picks; default)")
    parser.add_argument("--out", default="-", help="output folder (gen_<seed>_<version>.frag), or - for stdout")
    parser.add_argument("--coverage", action="store_true",
                        help="write nothing; print how many of the programs use each construct (markdown)")
    args = parser.parse_args(argv)
    if args.coverage:
        print(coverage_table(args.seed, args.count, args.version))
        return 0
    out = None if args.out == "-" else Path(args.out)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    for seed in range(args.seed, args.seed + args.count):
        version = version_for_seed(seed) if args.version == "mixed" else args.version
        text = generate(seed, version)
        if out is None:
            sys.stdout.write(f"// seed {seed}, version {version}\n{text}\n")
        else:
            (out / file_name(seed, version)).write_text(text)
    if out is not None:
        print(f"wrote {args.count} shaders to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
