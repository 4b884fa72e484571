"""Profiles as data: the limits and slot costs of each D3D9 pixel-shader profile.

The numbers live in ``data/profiles.toml`` (limits) and ``data/costs.toml`` (slot costs per IR op);
this module loads both, checks them and returns frozen :class:`Profile` objects.  The check is
strict because a typo in a data file would otherwise silently change every budget: an unknown
key, a wrong type, a negative number, an op of ``smcheck.ir.ops.OPS`` without a cost or a cost for
an op nobody knows each raise :class:`ProfileDataError` naming the file and the key.

    >>> p = get_profile("ps_2_0")
    >>> p.limits.arithmetic_slots, p.limits.dependent_read_order, p.cost("lrp").alu
    (64, 3, 2)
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

PROFILE_NAMES = ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")
UNLIMITED = "unlimited"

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
    position_inputs: bool
    texture_write_full: bool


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


@dataclass(frozen=True)
class Profile:
    name: str
    description: str
    limits: Limits
    costs: Mapping[str, Cost]
    rules: Rules
    counts: str  # which Microsoft number the costs reproduce: 'validator' | 'comment'
    per_component: frozenset[str]

    def cost(self, op: str) -> Cost:
        return self.costs[op]


# ---------------------------------------------------------------- public entry points
@functools.lru_cache(maxsize=None)
def all_profiles() -> dict[str, Profile]:
    """The shipped profiles, loaded and checked once."""
    return load_profiles()


def get_profile(name: str) -> Profile:
    try:
        return all_profiles()[name]
    except KeyError:
        known = ", ".join(PROFILE_NAMES)
        raise SmcheckError.at(None, f"unknown profile '{name}' (known: {known})", code="E-profile") from None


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
    per_component = _per_component(cost_data, costs_file, ops)
    _expect_same_profiles(limit_data, profiles_file)
    _expect_same_profiles({k: v for k, v in cost_data.items() if k != "per_component"}, costs_file)
    profiles = {}
    for name in PROFILE_NAMES:
        description, limits = _limits(limit_data[name], profiles_file, name)
        counts, rules, costs = _costs(cost_data, costs_file, name, ops)
        profiles[name] = Profile(name, description, limits, costs, rules, counts, per_component)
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


def _expect_same_profiles(data: Mapping[str, Any], path: Path | str) -> None:
    for name in data:
        if name not in PROFILE_NAMES:
            raise ProfileDataError(path, f"[{name}]", f"unknown profile (known: {', '.join(PROFILE_NAMES)})")
    for name in PROFILE_NAMES:
        if not isinstance(data.get(name), dict):
            raise ProfileDataError(path, f"[{name}]", "missing profile table")


def _limits(table: Mapping[str, Any], path: Path | str, profile: str) -> tuple[str, Limits]:
    fields = {f.name: f.type for f in dataclasses.fields(Limits)}
    allowed = set(fields) | {"description"}
    _reject_unknown_keys(table, allowed, path, f"[{profile}]")
    description = table.get("description", "")
    if not isinstance(description, str):
        raise ProfileDataError(path, f"[{profile}].description", "expected a string")
    values = {}
    for key, type_name in fields.items():
        where = f"[{profile}].{key}"
        if key not in table:
            raise ProfileDataError(path, where, "missing")
        values[key] = _limit_value(table[key], str(type_name), path, where)
    return description, Limits(**values)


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


def _per_component(data: Mapping[str, Any], path: Path | str, ops: frozenset[str]) -> frozenset[str]:
    names = data.get("per_component", [])
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise ProfileDataError(path, "per_component", "expected a list of op names")
    for name in names:
        if name not in ops:
            raise ProfileDataError(path, "per_component", f"unknown op '{name}'")
    return frozenset(names)


def _costs(
    data: Mapping[str, Any], path: Path | str, profile: str, ops: frozenset[str]
) -> tuple[str, Rules, dict[str, Cost]]:
    chain = _base_chain(data, path, profile)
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
    for rule in ("abs_modifier", "compare_folds_into_branch"):
        if rule not in rules:
            raise ProfileDataError(path, f"[{profile}.rules].{rule}", "missing")
    return counts, Rules(**rules), costs


def _base_chain(data: Mapping[str, Any], path: Path | str, profile: str) -> list[str]:
    """``profile`` followed by the profiles it inherits from, nearest first."""
    chain = [profile]
    while "base" in data[chain[-1]]:
        base = data[chain[-1]]["base"]
        if base not in PROFILE_NAMES:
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
