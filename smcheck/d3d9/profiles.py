"""Profiles as data: every fact smcheck knows about a D3D9 pixel-shader profile.

The facts live in ``data/profiles.toml`` (the profile names, limits, folder, assembly version,
default precision) and ``data/costs.toml`` (slot costs per IR op, code-generation rules); this
module loads both, checks them and returns frozen :class:`Profile` objects, which every stage
asks instead of testing profile names.  The check is strict because a typo in a data file would
otherwise silently change every budget: a missing or unknown key, a wrong type, a negative
number, an op of ``smcheck.ir.ops.OPS`` without a cost or a cost for an op nobody knows each raise
:class:`ProfileDataError` naming the file and the key.

    >>> names()
    ('ps_2_0', 'ps_2_a', 'ps_2_b', 'ps_3_0')
    >>> p = get_profile("ps_2_0")
    >>> p.limits.arithmetic_slots, p.limits.dependent_read_order, p.cost("lrp").alu
    (64, 3, 2)
    >>> p.flow_control, p.has_abs_modifier, p.default_precision, get_profile("ps_3_0").flow_control
    (False, False, 'fp24', True)
    >>> get_profile("ps_3_0").limits.arithmetic_slots is None   # "unlimited"
    True
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

try:  # Python 3.11+
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib  # type: ignore[no-redef]

from smcheck.diagnostics import Diagnostic, SmcheckError

DATA_DIR = Path(__file__).resolve().parent / "data"
PROFILES_FILE = DATA_DIR / "profiles.toml"
COSTS_FILE = DATA_DIR / "costs.toml"

UNLIMITED = "unlimited"
#: The arithmetic modes a profile may run at (smcheck.backends.precision implements each).
PRECISIONS = ("fp32", "fp24", "fp16", "fp64")
SHADER_MODELS = (2, 3)
#: Top-level keys of profiles.toml that are no profile table.
GLOBAL_KEYS = ("default",)

#: Names the cost model charges for structure rather than for an IR op (see costs.toml).
PSEUDO_OPS = (
    "if", "else", "endif", "loop", "endloop", "break", "break_comp", "continue", "return", "copy",
)


class ProfileDataError(SmcheckError):
    """A data file is malformed; the message names the file and the offending key."""

    def __init__(self, file: Path | str, key: str, problem: str):
        self.file, self.key = str(file), key
        super().__init__(Diagnostic("error", None, f"{file}: {key}: {problem}", code="E-profile-data"))


@dataclass(frozen=True)
class Limits:
    """One profile's limits.  ``None`` = no separate cap ("unlimited" in the data file)."""

    arithmetic_slots: int | None
    texture_slots: int | None
    total_slots: int | None
    executed_max: int | None
    temps: int | None
    float_constants: int | None
    inputs: int | None
    samplers: int | None
    dependent_read_order: int | None
    static_flow_control: bool
    dynamic_flow_control: bool
    loops: bool
    loop_iterations_max: int
    flow_nesting: int
    loop_nesting: int
    gradients: bool
    texldl: bool
    vpos: bool  # the vPos register (gl_FragCoord); without it Microsoft refuses, X4502
    vface: bool  # the vFace register (gl_FrontFacing); likewise
    vpos_zw: bool  # gl_FragCoord.z / .w in vPos (ps_3_0's has .xy only: X5631)
    texture_write_full: bool
    arbitrary_swizzle: bool  # any source swizzle (else only .xyzw, .yzxw, .zxyw, .wzyx, replicates)


@dataclass(frozen=True)
class Cost:
    """Slots one instruction takes: ``alu`` + ``tex``; ``constants`` = extra c# once per shader."""

    alu: int = 0
    tex: int = 0
    constants: int = 0

    @property
    def slots(self) -> int:
        return self.alu + self.tex


@dataclass(frozen=True)
class Rules:
    """Code-generation facts of a profile that change what the counter charges (costs.toml)."""

    abs_modifier: bool
    compare_folds_into_branch: bool
    vectorise: bool


@dataclass(frozen=True)
class Profile:
    name: str
    description: str
    folder: str  # shaders under a folder of this name get this profile by default
    assembly_version: str  # the version line of the assembly listing ('ps_2_x' for ps_2_a/b)
    shader_model: int  # 2 or 3: the register files and operand rules of the listing
    default_precision: str  # one of PRECISIONS
    limits: Limits
    costs: Mapping[str, Cost]
    rules: Rules
    counts: str  # which Microsoft number the costs reproduce: 'validator' | 'comment'

    def cost(self, op: str) -> Cost:
        return self.costs[op]

    @property
    def flow_control(self) -> bool:
        """If and Loop survive the passes (dynamic flow control); without it everything is
        unrolled and if-converted into one straight line."""
        return self.limits.dynamic_flow_control

    @property
    def has_abs_modifier(self) -> bool:
        """The free ``_abs`` source modifier exists."""
        return self.rules.abs_modifier


# ---------------------------------------------------------------- public entry points
@functools.lru_cache(maxsize=None)
def all_profiles() -> dict[str, Profile]:
    """The shipped profiles, loaded and checked once."""
    return load_profiles()


def names() -> tuple[str, ...]:
    """The shipped profiles' names in file order.  Reads only profiles.toml (no op table), so
    argument parsers and the scene loader can ask for them cheaply."""
    return _names_in(_shipped_limit_data(), PROFILES_FILE)


def fallback_profiles() -> tuple[str, ...]:
    """The profiles without loops, which a loop shader needs a fallback for (``smcheck fallback``,
    ``equiv``); as cheap as :func:`names`."""
    data = _shipped_limit_data()
    return tuple(name for name in _names_in(data, PROFILES_FILE) if not data[name].get("loops", True))


def default_profile() -> str:
    """The profile of a shader that no option, comment, scene or folder assigns one."""
    return _default_in(_shipped_limit_data(), PROFILES_FILE)


def get_profile(name: str | Profile) -> Profile:
    """The shipped profile called ``name`` (a Profile is returned as is); an unknown name is a
    diagnostic (E-profile)."""
    if isinstance(name, Profile):
        return name
    try:
        return all_profiles()[name]
    except KeyError:
        raise SmcheckError.at(None, unknown_profile_message(name), code="E-profile") from None


def unknown_profile_message(name: str) -> str:
    return f"unknown profile '{name}' (known: {', '.join(names())})"


def load_profiles(
    profiles_file: Path | str = PROFILES_FILE,
    costs_file: Path | str = COSTS_FILE,
    known_ops: Iterable[str] | None = None,
) -> dict[str, Profile]:
    """Load and cross-check both data files.  ``known_ops`` defaults to ``ops.OPS`` + pseudo-ops."""
    if known_ops is None:
        from smcheck.ir.ops import OPS

        known_ops = OPS
    ops = frozenset(known_ops) | frozenset(PSEUDO_OPS)
    limit_data = _read_toml(profiles_file)
    cost_data = _read_toml(costs_file)
    profile_names = _names_in(limit_data, profiles_file)
    _default_in(limit_data, profiles_file)
    _expect_same_profiles(cost_data, costs_file, profile_names)  # costs only: op facts live in OpDef
    profiles = {}
    for name in profile_names:
        facts, limits = _limits(limit_data[name], profiles_file, name)
        counts, rules, costs = _costs(cost_data, costs_file, name, ops, profile_names)
        profiles[name] = Profile(name, **facts, limits=limits, costs=costs, rules=rules, counts=counts)
    return profiles


# ---------------------------------------------------------------- reading and checking
def _read_toml(path: Path | str) -> dict[str, Any]:
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle)
    except OSError as exc:
        raise ProfileDataError(path, "(file)", f"cannot read: {exc.strerror or exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ProfileDataError(path, "(syntax)", str(exc)) from None


@functools.lru_cache(maxsize=None)
def _shipped_limit_data() -> dict[str, Any]:
    return _read_toml(PROFILES_FILE)


def _names_in(limit_data: Mapping[str, Any], path: Path | str) -> tuple[str, ...]:
    """The profile tables of profiles.toml, in order (every other top-level key is in GLOBAL_KEYS)."""
    for key, value in limit_data.items():
        if key not in GLOBAL_KEYS and not isinstance(value, dict):
            raise ProfileDataError(path, key, f"unknown key (expected a [profile] table or one of: {', '.join(GLOBAL_KEYS)})")
    found = tuple(key for key, value in limit_data.items() if isinstance(value, dict))
    if not found:
        raise ProfileDataError(path, "(file)", "no profile tables")
    return found


def _default_in(limit_data: Mapping[str, Any], path: Path | str) -> str:
    default = limit_data.get("default")
    if default is None:
        raise ProfileDataError(path, "default", "missing")
    known = _names_in(limit_data, path)
    if default not in known:
        raise ProfileDataError(path, "default", f"unknown profile {default!r} (known: {', '.join(known)})")
    return default


def _expect_same_profiles(data: Mapping[str, Any], path: Path | str, profile_names: tuple[str, ...]) -> None:
    for name in data:
        if name not in profile_names:
            raise ProfileDataError(path, f"[{name}]", f"unknown profile (known: {', '.join(profile_names)})")
    for name in profile_names:
        if not isinstance(data.get(name), dict):
            raise ProfileDataError(path, f"[{name}]", "missing profile table")


#: Keys of a profiles.toml table that are no limit: the allowed values (None = any non-empty string).
PROFILE_FACTS: dict[str, tuple | None] = {
    "description": None,
    "folder": None,
    "assembly_version": None,
    "shader_model": SHADER_MODELS,
    "default_precision": PRECISIONS,
}


def _fact_problem(value: Any, allowed: tuple | None) -> str | None:
    if allowed is None:
        return None if isinstance(value, str) and value else f"expected a non-empty string, got {value!r}"
    if isinstance(value, bool) or value not in allowed:
        return f"expected one of {', '.join(map(str, allowed))}, got {value!r}"
    return None


def _limits(table: Mapping[str, Any], path: Path | str, profile: str) -> tuple[dict[str, Any], Limits]:
    """``(facts, limits)`` of one profiles.toml table: the non-limit keys by name, and the limits."""
    fields = {f.name: f.type for f in dataclasses.fields(Limits)}
    _reject_unknown_keys(table, set(fields) | set(PROFILE_FACTS), path, f"[{profile}]")
    for key in [*PROFILE_FACTS, *fields]:
        if key not in table:
            raise ProfileDataError(path, f"[{profile}].{key}", "missing")
    facts = {}
    for key, allowed in PROFILE_FACTS.items():
        problem = _fact_problem(table[key], allowed)
        if problem:
            raise ProfileDataError(path, f"[{profile}].{key}", problem)
        facts[key] = table[key]
    values = {key: _limit_value(table[key], str(type_name), path, f"[{profile}].{key}") for key, type_name in fields.items()}
    return facts, Limits(**values)


def _limit_value(value: Any, type_name: str, path: Path | str, where: str) -> Any:
    if type_name == "bool":
        if not isinstance(value, bool):
            raise ProfileDataError(path, where, f"expected true or false, got {value!r}")
        return value
    if type_name.startswith("int |") and value == UNLIMITED:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        also = f' or "{UNLIMITED}"' if type_name.startswith("int |") else ""
        raise ProfileDataError(path, where, f"expected a non-negative integer{also}, got {value!r}")
    if value < 0:
        raise ProfileDataError(path, where, f"must not be negative, got {value}")
    return value


def _costs(
    data: Mapping[str, Any], path: Path | str, profile: str, ops: frozenset[str], profile_names: tuple[str, ...]
) -> tuple[str, Rules, dict[str, Cost]]:
    chain = _base_chain(data, path, profile, profile_names)
    counts, rules, costs = "", {}, {}
    for name in reversed(chain):  # the base first, then each override
        table = data[name]
        _reject_unknown_keys(table, {"counts", "base", "rules", "ops"}, path, f"[{name}]")
        counts = table.get("counts", counts)
        rules.update(_rules(table.get("rules", {}), path, name))
        ops_table = table.get("ops", {})
        if not isinstance(ops_table, dict):
            raise ProfileDataError(path, f"[{name}.ops]", "expected a table")
        for op, raw in ops_table.items():
            if op not in ops:
                raise ProfileDataError(path, f"[{name}.ops].{op}", "unknown op (not in smcheck.ir.ops.OPS nor a pseudo-op)")
            costs[op] = _cost(raw, path, f"[{name}.ops].{op}")
    if counts not in ("validator", "comment"):
        raise ProfileDataError(path, f"[{profile}].counts", f"expected 'validator' or 'comment', got {counts!r}")
    missing = sorted(ops - set(costs))
    if missing:
        raise ProfileDataError(path, f"[{profile}.ops]", f"no cost for: {', '.join(missing)}")
    for rule in (f.name for f in dataclasses.fields(Rules)):
        if rule not in rules:
            raise ProfileDataError(path, f"[{profile}.rules].{rule}", "missing")
    return counts, Rules(**rules), costs


def _base_chain(data: Mapping[str, Any], path: Path | str, profile: str, profile_names: tuple[str, ...]) -> list[str]:
    """``profile`` followed by the profiles it inherits from, nearest first."""
    chain = [profile]
    while "base" in data[chain[-1]]:
        base = data[chain[-1]]["base"]
        if base not in profile_names:
            raise ProfileDataError(path, f"[{chain[-1]}].base", f"unknown profile {base!r}")
        if base in chain:
            raise ProfileDataError(path, f"[{chain[-1]}].base", "profiles inherit from each other in a cycle")
        chain.append(base)
    return chain


def _rules(table: Any, path: Path | str, profile: str) -> dict[str, bool]:
    if not isinstance(table, dict):
        raise ProfileDataError(path, f"[{profile}.rules]", "expected a table")
    names = {f.name for f in dataclasses.fields(Rules)}
    _reject_unknown_keys(table, names, path, f"[{profile}.rules]")
    for key, value in table.items():
        if not isinstance(value, bool):
            raise ProfileDataError(path, f"[{profile}.rules].{key}", f"expected true or false, got {value!r}")
    return dict(table)


def _cost(raw: Any, path: Path | str, where: str) -> Cost:
    if isinstance(raw, dict):
        _reject_unknown_keys(raw, {"alu", "tex", "constants"}, path, where)
        parts = {k: _count(v, path, f"{where}.{k}") for k, v in raw.items()}
        return Cost(**parts)
    return Cost(alu=_count(raw, path, where))


def _count(value: Any, path: Path | str, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ProfileDataError(path, where, f"expected a non-negative integer, got {value!r}")
    if value < 0:
        raise ProfileDataError(path, where, f"must not be negative, got {value}")
    return value


def _reject_unknown_keys(table: Mapping[str, Any], allowed: set[str], path: Path | str, where: str) -> None:
    for key in table:
        if key not in allowed:
            raise ProfileDataError(path, f"{where}.{key}", f"unknown key (expected one of: {', '.join(sorted(allowed))})")
