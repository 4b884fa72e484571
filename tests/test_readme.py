"""The README's two opening commands are the contract with a newcomer and with CI."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    return re.findall(r"```sh\n(.+?)\n```", text)


def test_readme_opens_with_install_and_run_then_install_and_test():
    commands = _readme_commands()
    assert len(commands) >= 2
    run, test = commands[0], commands[1]
    assert "pip install" in run and "smcheck" in run.split("&&")[-1]
    assert "pip install" in test and "pytest" in test


def test_ci_runs_exactly_the_readme_test_command():
    test_command = _readme_commands()[1]
    ci_lines = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    assert test_command in ci_lines


def test_readme_names_the_system_packages_ci_installs():
    text = (ROOT / "README.md").read_text()
    apt = next(line for line in text.splitlines() if "apt-get install" in line)
    ci = (ROOT / ".ci" / "run").read_text()
    wanted = re.search(r"for pkg in ([^;]+);", ci).group(1).split()
    assert text.index(apt) < text.index("```sh") and all(pkg in apt for pkg in wanted)
