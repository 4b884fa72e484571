"""The GLSL built-in functions and variables of a fragment shader, as data.

Signatures are written once, generically, in the spec's own notation and expanded to concrete
overloads when the module loads:

    genType mix(genType, genType, float)
      -> mix(float, float, float), mix(vec2, vec2, float), mix(vec3, vec3, float), ...

Placeholders: ``genType`` / ``genIType`` / ``genUType`` / ``genBType`` run over sizes 1-4 (float..vec4,
int..ivec4, uint..uvec4, bool..bvec4), ``vec`` / ``ivec`` / ``bvec`` over sizes 2-4, all placeholders on one
line moving together.  Each group of lines carries an :class:`Availability` saying which GLSL
versions (desktop 1.10-3.30, or ES 1.00) and extensions provide it; :func:`unavailable_reason`
turns that into the diagnostic text the checker prints.

    >>> [str(f.result) for f in BUILTIN_FUNCTIONS["dot"]]
    ['float', 'float', 'float', 'float']
    >>> unavailable_reason(BUILTIN_FUNCTIONS["texture"][0].availability, 120, False, set())
    'requires GLSL 1.30 (#version 130)'
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from smcheck.frontend.types import BOOL, FLOAT, INT, Type, type_named

CORE_330 = 330  # we treat ``#version 330`` as the core profile: deprecated 1.x features are gone


@dataclass(frozen=True)
class Availability:
    """Where a built-in exists.

    ``since``: first desktop version that has it without an extension.  ``removed``: first desktop
    version that no longer has it (core profile).  ``es``: present in GLSL ES 1.00 without an
    extension.  ``extension``: a desktop extension that provides it below ``since``;
    ``es_extension``: an ES 1.00 extension that provides it.
    """

    since: int = 110
    removed: int | None = None
    es: bool = True
    extension: str | None = None
    es_extension: str | None = None


ALWAYS = Availability()
DESKTOP_ONLY = Availability(es=False)
V120 = Availability(since=120, es=False)
V130 = Availability(since=130, es=False)
V140 = Availability(since=140, es=False)
V150 = Availability(since=150, es=False)
LEGACY_TEXTURE = Availability(removed=CORE_330)  # texture2D & co: gone in 3.30 core
LEGACY_TEXTURE_DESKTOP = Availability(removed=CORE_330, es=False, es_extension="GL_OES_texture_3D")
LEGACY_LOD = Availability(since=130, removed=CORE_330, es=False,
                          extension="GL_ARB_shader_texture_lod", es_extension="GL_EXT_shader_texture_lod")
ARB_GRAD = Availability(since=10_000, es=False, extension="GL_ARB_shader_texture_lod")
EXT_LOD = Availability(since=10_000, es=False, es_extension="GL_EXT_shader_texture_lod")
DERIVATIVES = Availability(es=False, es_extension="GL_OES_standard_derivatives")
LEGACY_NOISE = Availability(removed=CORE_330, es=False)


def unavailable_reason(avail: Availability, version: int, es: bool, extensions: set[str]) -> str | None:
    """None when the built-in exists here, else why not (``'requires GLSL 1.30 (#version 130)'``)."""
    if es:
        if avail.es:
            return None
        if avail.es_extension is not None:
            return None if avail.es_extension in extensions else f"requires #extension {avail.es_extension} : enable"
        return "is not available in GLSL ES 1.00"
    if avail.removed is not None and version >= avail.removed:
        return f"is removed in GLSL {_dotted(avail.removed)} core"
    if version >= avail.since:
        return None
    if avail.extension is not None:
        if avail.extension in extensions:
            return None
        if avail.since >= 10_000:
            return f"requires #extension {avail.extension} : enable"
        return f"requires GLSL {_dotted(avail.since)} or #extension {avail.extension} : enable"
    return f"requires GLSL {_dotted(avail.since)} (#version {avail.since})"


def _dotted(version: int) -> str:
    return f"{version // 100}.{version % 100:02d}"


# ---------------------------------------------------------------- functions
@dataclass(frozen=True)
class BuiltinFunction:
    """One concrete overload.  ``directions`` are 'in' / 'out' per parameter."""

    name: str
    result: Type
    params: tuple[Type, ...]
    directions: tuple[str, ...]
    availability: Availability

    def signature(self) -> str:
        return f"{self.name}({', '.join(map(str, self.params))})"


# (availability, signatures).  'out T' marks an out parameter; '[float]' an optional trailing bias.
_FUNCTION_GROUPS: list[tuple[Availability, str]] = [
    # 8.1 angle and trigonometry
    (ALWAYS, """
        genType radians(genType)        genType degrees(genType)
        genType sin(genType)            genType cos(genType)          genType tan(genType)
        genType asin(genType)           genType acos(genType)
        genType atan(genType, genType)  genType atan(genType)
    """),
    (V130, """
        genType sinh(genType)   genType cosh(genType)   genType tanh(genType)
        genType asinh(genType)  genType acosh(genType)  genType atanh(genType)
    """),
    # 8.2 exponential
    (ALWAYS, """
        genType pow(genType, genType)  genType exp(genType)   genType log(genType)
        genType exp2(genType)          genType log2(genType)  genType sqrt(genType)
        genType inversesqrt(genType)
    """),
    # 8.3 common
    (ALWAYS, """
        genType abs(genType)   genType sign(genType)  genType floor(genType)
        genType ceil(genType)  genType fract(genType)
        genType mod(genType, float)       genType mod(genType, genType)
        genType min(genType, genType)     genType min(genType, float)
        genType max(genType, genType)     genType max(genType, float)
        genType clamp(genType, genType, genType)  genType clamp(genType, float, float)
        genType mix(genType, genType, genType)    genType mix(genType, genType, float)
        genType step(genType, genType)            genType step(float, genType)
        genType smoothstep(genType, genType, genType)  genType smoothstep(float, float, genType)
    """),
    (V130, """
        genIType abs(genIType)  genIType sign(genIType)
        genType trunc(genType)  genType round(genType)  genType roundEven(genType)
        genType modf(genType, out genType)
        genIType min(genIType, genIType)  genIType min(genIType, int)
        genIType max(genIType, genIType)  genIType max(genIType, int)
        genIType clamp(genIType, genIType, genIType)  genIType clamp(genIType, int, int)
        genUType min(genUType, genUType)  genUType min(genUType, uint)
        genUType max(genUType, genUType)  genUType max(genUType, uint)
        genUType clamp(genUType, genUType, genUType)  genUType clamp(genUType, uint, uint)
        genType mix(genType, genType, genBType)
        genBType isnan(genType)  genBType isinf(genType)
    """),
    (Availability(since=330, es=False), """
        genIType floatBitsToInt(genType)  genType intBitsToFloat(genIType)
        genUType floatBitsToUint(genType)  genType uintBitsToFloat(genUType)
    """),
    # 8.4 geometric
    (ALWAYS, """
        float length(genType)  float distance(genType, genType)  float dot(genType, genType)
        vec3 cross(vec3, vec3)  genType normalize(genType)
        genType faceforward(genType, genType, genType)
        genType reflect(genType, genType)  genType refract(genType, genType, float)
    """),
    # 8.6 vector relational
    (ALWAYS, """
        bvec lessThan(vec, vec)            bvec lessThan(ivec, ivec)
        bvec lessThanEqual(vec, vec)       bvec lessThanEqual(ivec, ivec)
        bvec greaterThan(vec, vec)         bvec greaterThan(ivec, ivec)
        bvec greaterThanEqual(vec, vec)    bvec greaterThanEqual(ivec, ivec)
        bvec equal(vec, vec)     bvec equal(ivec, ivec)     bvec equal(bvec, bvec)
        bvec notEqual(vec, vec)  bvec notEqual(ivec, ivec)  bvec notEqual(bvec, bvec)
        bool any(bvec)  bool all(bvec)  bvec not(bvec)
    """),
    # 8.7 texture lookup, the 1.x names
    (LEGACY_TEXTURE, """
        vec4 texture2D(sampler2D, vec2 [float])
        vec4 texture2DProj(sampler2D, vec3 [float])  vec4 texture2DProj(sampler2D, vec4 [float])
        vec4 textureCube(samplerCube, vec3 [float])
    """),
    (LEGACY_TEXTURE_DESKTOP, """
        vec4 texture3D(sampler3D, vec3 [float])  vec4 texture3DProj(sampler3D, vec4 [float])
    """),
    (LEGACY_LOD, """
        vec4 texture2DLod(sampler2D, vec2, float)
        vec4 texture2DProjLod(sampler2D, vec3, float)  vec4 texture2DProjLod(sampler2D, vec4, float)
        vec4 textureCubeLod(samplerCube, vec3, float)
    """),
    (Availability(since=130, removed=CORE_330, es=False, extension="GL_ARB_shader_texture_lod"), """
        vec4 texture3DLod(sampler3D, vec3, float)  vec4 texture3DProjLod(sampler3D, vec4, float)
    """),
    (ARB_GRAD, """
        vec4 texture2DGradARB(sampler2D, vec2, vec2, vec2)
        vec4 texture2DProjGradARB(sampler2D, vec3, vec2, vec2)
        vec4 texture2DProjGradARB(sampler2D, vec4, vec2, vec2)
        vec4 textureCubeGradARB(samplerCube, vec3, vec3, vec3)
    """),
    (EXT_LOD, """
        vec4 texture2DLodEXT(sampler2D, vec2, float)
        vec4 texture2DProjLodEXT(sampler2D, vec3, float)  vec4 texture2DProjLodEXT(sampler2D, vec4, float)
        vec4 textureCubeLodEXT(samplerCube, vec3, float)
        vec4 texture2DGradEXT(sampler2D, vec2, vec2, vec2)
        vec4 texture2DProjGradEXT(sampler2D, vec3, vec2, vec2)
        vec4 texture2DProjGradEXT(sampler2D, vec4, vec2, vec2)
        vec4 textureCubeGradEXT(samplerCube, vec3, vec3, vec3)
    """),
    # 8.7 texture lookup, the 1.30 names
    (V130, """
        vec4 texture(sampler2D, vec2 [float])  vec4 texture(samplerCube, vec3 [float])
        vec4 texture(sampler3D, vec3 [float])
        vec4 textureProj(sampler2D, vec3 [float])  vec4 textureProj(sampler2D, vec4 [float])
        vec4 textureProj(sampler3D, vec4 [float])
        vec4 textureLod(sampler2D, vec2, float)  vec4 textureLod(samplerCube, vec3, float)
        vec4 textureLod(sampler3D, vec3, float)
        vec4 textureProjLod(sampler2D, vec3, float)  vec4 textureProjLod(sampler2D, vec4, float)
        vec4 textureProjLod(sampler3D, vec4, float)
        vec4 textureGrad(sampler2D, vec2, vec2, vec2)  vec4 textureGrad(samplerCube, vec3, vec3, vec3)
        vec4 textureGrad(sampler3D, vec3, vec3, vec3)
        vec4 textureProjGrad(sampler2D, vec3, vec2, vec2)  vec4 textureProjGrad(sampler2D, vec4, vec2, vec2)
        vec4 textureProjGrad(sampler3D, vec4, vec3, vec3)
        ivec2 textureSize(sampler2D, int)  ivec2 textureSize(samplerCube, int)
        ivec3 textureSize(sampler3D, int)
        vec4 texelFetch(sampler2D, ivec2, int)  vec4 texelFetch(sampler3D, ivec3, int)
        vec4 textureOffset(sampler2D, vec2, ivec2 [float])
        vec4 textureLodOffset(sampler2D, vec2, float, ivec2)
    """),
    # 8.8 fragment processing
    (DERIVATIVES, """
        genType dFdx(genType)  genType dFdy(genType)  genType fwidth(genType)
    """),
    # 8.9 noise (never implemented by real drivers; returns 0)
    (LEGACY_NOISE, """
        float noise1(genType)  vec2 noise2(genType)  vec3 noise3(genType)  vec4 noise4(genType)
    """),
]

_SIGNATURE = re.compile(r"(\w+)\s+(\w+)\(([^)]*)\)")
_PLACEHOLDER_SIZES = {"genType": (1, 2, 3, 4), "genIType": (1, 2, 3, 4), "genUType": (1, 2, 3, 4),
                      "genBType": (1, 2, 3, 4), "vec": (2, 3, 4), "ivec": (2, 3, 4), "bvec": (2, 3, 4)}
_PLACEHOLDER_KIND = {"genType": "float", "genIType": "int", "genUType": "uint", "genBType": "bool",
                     "vec": "float", "ivec": "int", "bvec": "bool"}


def _placeholder_type(word: str, size: int) -> Type:
    if word in _PLACEHOLDER_KIND:
        return Type(_PLACEHOLDER_KIND[word], size)
    t = type_named(word)
    if t is None:
        raise ValueError(f"builtins table: unknown type {word!r}")
    return t


def _expand(ret: str, name: str, params: str, avail: Availability) -> list[BuiltinFunction]:
    optional_bias = "[float]" in params
    words = params.replace("[float]", "").replace(",", " ").split()
    param_words: list[tuple[str, str]] = []  # (direction, type word)
    direction = "in"
    for w in words:
        if w == "out":
            direction = "out"
            continue
        param_words.append((direction, w))
        direction = "in"
    used = {w for _, w in param_words} | {ret}
    sizes = next((_PLACEHOLDER_SIZES[w] for w in used if w in _PLACEHOLDER_SIZES), (1,))
    out: list[BuiltinFunction] = []
    for n in sizes:
        types = tuple(_placeholder_type(w, n) for _, w in param_words)
        dirs = tuple(d for d, _ in param_words)
        result = _placeholder_type(ret, n)
        out.append(BuiltinFunction(name, result, types, dirs, avail))
        if optional_bias:
            out.append(BuiltinFunction(name, result, types + (FLOAT,), dirs + ("in",), avail))
    return out


def _matrix_functions() -> list[BuiltinFunction]:
    """matrixCompMult (square at 1.10, all shapes at 1.20), transpose, outerProduct, determinant, inverse."""
    out: list[BuiltinFunction] = []
    for cols in (2, 3, 4):
        for rows in (2, 3, 4):
            m = Type("float", rows, cols)
            square = rows == cols
            out.append(BuiltinFunction("matrixCompMult", m, (m, m), ("in", "in"), ALWAYS if square else V120))
            out.append(BuiltinFunction("transpose", Type("float", cols, rows), (m,), ("in",), V120))
            out.append(BuiltinFunction("outerProduct", m, (Type("float", rows), Type("float", cols)),
                                       ("in", "in"), V120))
            if square:
                out.append(BuiltinFunction("determinant", FLOAT, (m,), ("in",), V150))
                out.append(BuiltinFunction("inverse", m, (m,), ("in",), V140))
    return out


def _build_functions() -> dict[str, tuple[BuiltinFunction, ...]]:
    table: dict[str, list[BuiltinFunction]] = {}
    seen: set[tuple[str, tuple[Type, ...]]] = set()
    expanded: list[BuiltinFunction] = []
    for avail, text in _FUNCTION_GROUPS:
        for ret, name, params in _SIGNATURE.findall(text):
            expanded.extend(_expand(ret, name, params, avail))
    expanded.extend(_matrix_functions())
    for fn in expanded:
        key = (fn.name, fn.params)
        if key in seen:  # min(genType, float) at size 1 repeats min(genType, genType)
            continue
        seen.add(key)
        table.setdefault(fn.name, []).append(fn)
    return {name: tuple(fns) for name, fns in table.items()}


BUILTIN_FUNCTIONS: dict[str, tuple[BuiltinFunction, ...]] = _build_functions()


# ---------------------------------------------------------------- variables
@dataclass(frozen=True)
class BuiltinVariable:
    """A fragment-shader built-in variable or constant.

    ``writable``: an output the shader may assign.  ``value``: the value of a built-in constant.
    ``es_precision``: its precision in GLSL ES 1.00 (desktop GLSL has none).
    """

    name: str
    type: Type
    availability: Availability = ALWAYS
    writable: bool = False
    value: int | None = None
    es_precision: str | None = None

    @property
    def is_constant(self) -> bool:
        return self.value is not None


def _vec(n: int) -> Type:
    return Type("float", n)


_MAX_DRAW_BUFFERS_DESKTOP = 8
_COMPAT = Availability(removed=CORE_330, es=False)  # fixed-function inputs of the compatibility profile

_VARIABLES_DESKTOP_AND_ES = [
    BuiltinVariable("gl_FragCoord", _vec(4), es_precision="mediump"),
    BuiltinVariable("gl_FrontFacing", BOOL),
    BuiltinVariable("gl_PointCoord", _vec(2), Availability(since=120), es_precision="mediump"),
    BuiltinVariable("gl_FragColor", _vec(4), LEGACY_TEXTURE, writable=True, es_precision="mediump"),
    BuiltinVariable("gl_FragDepth", FLOAT, DESKTOP_ONLY, writable=True),
    BuiltinVariable("gl_FragDepthEXT", FLOAT, Availability(since=10_000, es=False, es_extension="GL_EXT_frag_depth"),
                    writable=True, es_precision="highp"),
    BuiltinVariable("gl_TexCoord", Type("float", 4, array=8), _COMPAT),
    BuiltinVariable("gl_Color", _vec(4), _COMPAT),
    BuiltinVariable("gl_SecondaryColor", _vec(4), _COMPAT),
    BuiltinVariable("gl_FogFragCoord", FLOAT, _COMPAT),
]

_CONSTANTS_DESKTOP = {
    "gl_MaxDrawBuffers": _MAX_DRAW_BUFFERS_DESKTOP, "gl_MaxTextureUnits": 2, "gl_MaxTextureCoords": 8,
    "gl_MaxTextureImageUnits": 16, "gl_MaxCombinedTextureImageUnits": 16, "gl_MaxVertexAttribs": 16,
    "gl_MaxFragmentUniformComponents": 1024, "gl_MaxVaryingFloats": 32, "gl_MaxLights": 8,
    "gl_MaxClipPlanes": 8,
}
_CONSTANTS_ES = {
    "gl_MaxDrawBuffers": 1, "gl_MaxTextureImageUnits": 8, "gl_MaxCombinedTextureImageUnits": 8,
    "gl_MaxVertexAttribs": 8, "gl_MaxVertexUniformVectors": 128, "gl_MaxFragmentUniformVectors": 16,
    "gl_MaxVaryingVectors": 8, "gl_MaxVertexTextureImageUnits": 0,
}


def builtin_variables(version: int, es: bool) -> dict[str, BuiltinVariable]:
    """Every built-in variable and constant *declared* for this version, available or not.

    Unavailable ones stay in the table so the checker can say why (``'gl_FragColor' is removed
    in GLSL 3.30 core``) instead of "undeclared identifier".
    """
    constants = _CONSTANTS_ES if es else _CONSTANTS_DESKTOP
    table = {v.name: v for v in _VARIABLES_DESKTOP_AND_ES}
    draw_buffers = constants["gl_MaxDrawBuffers"]
    table["gl_FragData"] = BuiltinVariable("gl_FragData", Type("float", 4, array=draw_buffers), LEGACY_TEXTURE,
                                           writable=True, es_precision="mediump")
    for name, value in constants.items():
        table[name] = BuiltinVariable(name, INT, ALWAYS, value=value, es_precision="mediump")
    return table


# ES 1.00 fragment shader default precisions (section 4.5.3); float has none on purpose.
ES_DEFAULT_PRECISION = {"int": "mediump", "sampler2D": "lowp", "samplerCube": "lowp"}
