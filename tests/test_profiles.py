"""Profiles as data: the shipped files load, agree with the op table, and bad data is refused."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from smcheck.d3d9 import profiles
from smcheck.diagnostics import SmcheckError
from smcheck.ir.ops import OPS
from smcheck.d3d9.profiles import COSTS_FILE, PROFILES_FILE, ProfileDataError, get_profile, load_profiles


def test_every_op_has_a_cost_in_every_profile():
    for profile in load_profiles().values():
        for op in [*OPS, *profiles.PSEUDO_OPS]:
            assert profile.cost(op).slots >= 0
        assert set(profile.costs) == set(OPS) | set(profiles.PSEUDO_OPS)


def test_limits_of_section_1a():
    p20, p2a, p2b, p30 = (get_profile(n).limits for n in ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0"))
    assert (p20.arithmetic_slots, p20.texture_slots, p20.total_slots, p20.temps) == (64, 32, 96, 12)
    assert (p2a.temps, p2b.temps, p30.temps) == (22, 32, 32)
    assert [p.dependent_read_order for p in (p20, p2a, p2b, p30)] == [3, None, 3, None]
    assert (p30.float_constants, p30.executed_max, p30.loop_iterations_max) == (224, 65536, 255)
    assert [p.gradients for p in (p20, p2a, p2b, p30)] == [False, True, False, True]
    assert not any(p.loops or p.dynamic_flow_control for p in (p20, p2a, p2b))
    assert p2a.arithmetic_slots is None and p30.texture_slots is None


def test_microsoft_cost_differences_between_validator_and_comment_line():
    p20, p30 = get_profile("ps_2_0"), get_profile("ps_3_0")
    assert (p20.cost("lrp").alu, p30.cost("lrp").alu) == (2, 1)
    assert (p20.cost("texkill").tex, p30.cost("texkill").alu) == (1, 1)
    assert (p20.cost("output").alu, p30.cost("output").alu) == (1, 0)
    assert (p30.cost("texldd").tex, p30.cost("texldd").alu, p30.cost("texldl").tex) == (1, 2, 2)
    assert p30.cost("if").slots + p30.cost("endif").slots == 4
    assert p30.cost("loop").slots + p30.cost("endloop").slots == 5
    assert get_profile("ps_2_b").costs == p20.costs  # inherits the ps_2_0 table


def test_profile_names_and_facts_come_from_the_data():
    assert profiles.names() == tuple(load_profiles()) == ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")
    assert profiles.default_profile() == "ps_3_0"
    by_name = {name: get_profile(name) for name in profiles.names()}
    assert [p.folder for p in by_name.values()] == ["ps20", "ps2a", "ps2b", "ps30"]
    assert [p.assembly_version for p in by_name.values()] == ["ps_2_0", "ps_2_x", "ps_2_x", "ps_3_0"]
    assert [p.default_precision for p in by_name.values()] == ["fp24", "fp24", "fp24", "fp32"]
    assert [p.flow_control for p in by_name.values()] == [False, False, False, True]
    assert [p.has_abs_modifier for p in by_name.values()] == [False, False, False, True]
    assert [p.rules.vectorise for p in by_name.values()] == [False, False, False, True]
    assert [p.limits.arbitrary_swizzle for p in by_name.values()] == [False, True, False, True]
    assert get_profile(by_name["ps_2_a"]) is by_name["ps_2_a"]  # a Profile passes through


def test_precision_names_are_the_interpreter_modes():
    from smcheck.backends.precision import ROUNDERS

    assert set(profiles.PRECISIONS) == set(ROUNDERS)


def test_unknown_profile_name_is_a_diagnostic():
    with pytest.raises(SmcheckError, match="unknown profile 'ps_1_4'"):
        get_profile("ps_1_4")


# ---------------------------------------------------------------- bad data
def _load_edited(tmp_path: Path, which: str, old: str, new: str) -> None:
    source = PROFILES_FILE if which == "profiles" else COSTS_FILE
    text = source.read_text(encoding="utf-8")
    assert re.search(old, text, flags=re.M), old
    edited = tmp_path / source.name
    edited.write_text(re.sub(old, new, text, count=1, flags=re.M), encoding="utf-8")
    args = {"profiles_file": edited} if which == "profiles" else {"costs_file": edited}
    load_profiles(**args)


@pytest.mark.parametrize(
    "which, old, new, key, problem",
    [
        ("profiles", r"^temps = 12 ", "temps = -1 ", "[ps_2_0].temps", "must not be negative"),
        ("profiles", r"^temps = 12 ", 'temps = "twelve" ', "[ps_2_0].temps", "expected a non-negative integer"),
        ("profiles", r"^loops = false", "loops = 0", "[ps_2_0].loops", "expected true or false"),
        ("profiles", r"^temps = 12 ", "tmeps = 12 ", "[ps_2_0].tmeps", "unknown key"),
        ("profiles", r"^loop_iterations_max = 255", 'loop_iterations_max = "unlimited"',
         "[ps_3_0].loop_iterations_max", "expected a non-negative integer"),
        ("costs", r"^\[ps_2_b\]", "[ps_2_c]", "[ps_2_c]", "unknown profile"),
        ("profiles", r'^default_precision = "fp24"', 'default_precision = "fp12"', "[ps_2_0].default_precision",
         "expected one of fp32, fp24, fp16, fp64"),
        ("profiles", r"^default_precision = .*\n", "", "[ps_2_0].default_precision", "missing"),
        ("profiles", r"^shader_model = 2", "shader_model = 4", "[ps_2_0].shader_model", "expected one of 2, 3"),
        ("profiles", r'^folder = "ps20"', "folder = 20", "[ps_2_0].folder", "expected a non-empty string"),
        ("profiles", r"^arbitrary_swizzle = false.*\n", "", "[ps_2_0].arbitrary_swizzle", "missing"),
        ("profiles", r'^default = "ps_3_0"', 'default = "ps_4_0"', "default", "unknown profile 'ps_4_0'"),
        ("profiles", r'^default = "ps_3_0".*\n', "", "default", "missing"),
        ("profiles", r'^default = "ps_3_0"', 'defualt = "ps_3_0"', "defualt", "unknown key"),
        ("costs", r"^vectorise = false.*\n", "", "[ps_2_0.rules].vectorise", "missing"),
        ("costs", r"^mad = 1", "mad = -1", "[ps_2_0.ops].mad", "must not be negative"),
        ("costs", r"^mad = 1", "mad = 1.5", "[ps_2_0.ops].mad", "expected a non-negative integer"),
        ("costs", r"^mad = 1", "mad = 1\nmadd = 1", "[ps_2_0.ops].madd", "unknown op"),
        ("costs", r"^mad = 1\n", "", "[ps_2_0.ops]", "no cost for: mad"),
        ("costs", r"^texld = \{ tex = 1 \}", "texld = { tex = 1, slow = 2 }", "[ps_2_0.ops].texld.slow", "unknown key"),
        ("costs", r'^base = "ps_2_0"', 'base = "ps_9_9"', "[ps_2_a].base", "unknown profile"),
        ("costs", r"^lrp = 1 ", "lrp = true ", "[ps_3_0.ops].lrp", "expected a non-negative integer"),
        ("costs", r"^abs_modifier = true", "abs_modifier = 1", "[ps_3_0.rules].abs_modifier", "expected true or false"),
        # costs only: an op fact in costs.toml is refused (it is a field of OpDef)
        ("costs", r"^\[ps_2_0\]\n", 'per_component = ["rcp"]\n[ps_2_0]\n', "[per_component]", "unknown profile"),
    ],
)
def test_bad_data_names_file_and_key(tmp_path, which, old, new, key, problem):
    with pytest.raises(ProfileDataError) as info:
        _load_edited(tmp_path, which, old, new)
    message = info.value.diagnostics[0].message
    assert info.value.key == key
    assert message.startswith(str(tmp_path)) and problem in message


def test_toml_syntax_errors_are_reported_with_the_file(tmp_path):
    bad = tmp_path / "profiles.toml"
    bad.write_text("[ps_2_0\n", encoding="utf-8")
    with pytest.raises(ProfileDataError, match=re.escape(str(bad))):
        load_profiles(profiles_file=bad)


def test_an_op_added_to_the_table_must_get_costs():
    with pytest.raises(ProfileDataError, match="no cost for: fancy_new_op"):
        load_profiles(known_ops=[*OPS, "fancy_new_op"])


def _profile_name_uses(tree: ast.AST, known: set[str]):
    """(line, what) for each literal collection of two or more profile names, and for each
    comparison with a profile name, in ``tree``."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.Tuple, ast.List, ast.Set, ast.Dict)):
            items = node.keys if isinstance(node, ast.Dict) else node.elts
            named = [i.value for i in items if isinstance(i, ast.Constant) and i.value in known]
            if len(named) >= 2:
                yield node.lineno, f"a collection of profile names {named}"
        elif isinstance(node, ast.Compare):
            for side in (node.left, *node.comparators):
                if isinstance(side, ast.Constant) and side.value in known:
                    yield node.lineno, f"a comparison with {side.value!r}"


def test_no_stage_spells_out_profile_names_or_tests_one():
    """Profile facts are asked of the Profile: no module lists the profiles or compares with a
    profile's name (the measurement tools name the profile each configuration is built for)."""
    package = Path(profiles.__file__).resolve().parents[1]
    known = set(profiles.names())
    found = []
    for path in sorted(package.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        uses = list(_profile_name_uses(tree, known))
        if path.parent.name == "tools":
            uses = [(line, what) for line, what in uses if what.startswith("a collection")]
        found += [f"{path.relative_to(package.parent)}:{line}: {what}" for line, what in uses]
    assert not found, "\n".join(found)
