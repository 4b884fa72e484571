"""GLSL types as the type checker, the lowering and the interpreter see them.

A :class:`Type` is a value: ``Type("float", 3)`` is ``vec3``, ``Type("float", 3, 3)`` is
``mat3`` (3 rows, 3 columns), ``Type("float", 4, array=8)`` is ``vec4[8]``.  Structs carry their
field list.  Use :func:`type_named` to go from a GLSL spelling to a type.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

SCALAR_KINDS = ("float", "int", "uint", "bool")
SAMPLER_KINDS = ("sampler2D", "samplerCube", "sampler3D")


@dataclass(frozen=True)
class StructType:
    name: str
    fields: tuple[tuple[str, "Type"], ...]

    def field(self, name: str) -> "Type | None":
        return next((t for n, t in self.fields if n == name), None)


@dataclass(frozen=True)
class Type:
    """kind: 'float' | 'int' | 'uint' | 'bool' | 'void' | 'sampler2D' | 'samplerCube' | 'sampler3D' | 'struct'.

    ``rows`` is the vector size (1 for scalars); ``cols`` > 1 makes a matrix of ``cols`` column
    vectors of ``rows`` floats.  ``array`` is the array length, or None.
    """

    kind: str
    rows: int = 1
    cols: int = 1
    array: int | None = None
    struct: StructType | None = None

    # -- classification -------------------------------------------------
    @property
    def is_scalar(self) -> bool:
        return self.kind in SCALAR_KINDS and self.rows == 1 and self.cols == 1 and self.array is None

    @property
    def is_vector(self) -> bool:
        return self.kind in SCALAR_KINDS and self.rows > 1 and self.cols == 1 and self.array is None

    @property
    def is_matrix(self) -> bool:
        return self.kind == "float" and self.cols > 1 and self.array is None

    @property
    def is_numeric(self) -> bool:
        return self.kind in ("float", "int", "uint") and self.array is None

    @property
    def is_sampler(self) -> bool:
        return self.kind in SAMPLER_KINDS

    @property
    def is_array(self) -> bool:
        return self.array is not None

    @property
    def components(self) -> int:
        """Number of scalar components of one element (vec3 = 3, mat3 = 9)."""
        return self.rows * self.cols

    def element(self) -> "Type":
        """The element type of an array type."""
        return replace(self, array=None)

    def column(self) -> "Type":
        """The column type of a matrix (or the scalar of a vector)."""
        if self.cols > 1:
            return Type(self.kind, self.rows)
        return Type(self.kind)

    def with_kind(self, kind: str) -> "Type":
        return replace(self, kind=kind)

    def __str__(self) -> str:
        base = _spell(self)
        return f"{base}[{self.array}]" if self.array is not None else base


def _spell(t: Type) -> str:
    if t.kind == "struct" and t.struct is not None:
        return t.struct.name
    if t.kind in ("void",) + SAMPLER_KINDS:
        return t.kind
    if t.cols > 1:
        return f"mat{t.cols}" if t.cols == t.rows else f"mat{t.cols}x{t.rows}"
    if t.rows == 1:
        return t.kind
    prefix = {"float": "", "int": "i", "uint": "u", "bool": "b"}[t.kind]
    return f"{prefix}vec{t.rows}"


VOID = Type("void")
FLOAT = Type("float")
INT = Type("int")
UINT = Type("uint")  # type-checked only: the lowering refuses it (D3D9 has no unsigned integers)
BOOL = Type("bool")


def _builtin_type_names() -> dict[str, Type]:
    names: dict[str, Type] = {"void": VOID, "float": FLOAT, "int": INT, "uint": UINT, "bool": BOOL}
    for n in (2, 3, 4):
        names[f"vec{n}"] = Type("float", n)
        names[f"ivec{n}"] = Type("int", n)
        names[f"uvec{n}"] = Type("uint", n)
        names[f"bvec{n}"] = Type("bool", n)
        names[f"mat{n}"] = Type("float", n, n)
        for r in (2, 3, 4):
            names[f"mat{n}x{r}"] = Type("float", r, n)
    for s in SAMPLER_KINDS:
        names[s] = Type(s)
    return names


BUILTIN_TYPES: dict[str, Type] = _builtin_type_names()


def type_named(name: str) -> Type | None:
    """``type_named('vec3') == Type('float', 3)``; None for names that are not built-in types."""
    return BUILTIN_TYPES.get(name)


def vector(kind: str, size: int) -> Type:
    return Type(kind, size)
