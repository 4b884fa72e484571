"""Command-line interface.  Results go to stdout, diagnostics to stderr.

Exit codes: 0 success, 1 a shader has errors or does not fit, 2 usage error, 3 internal error.
Sub-commands import their stage lazily so that ``smcheck parse`` / ``smcheck budget`` never load
numpy or moderngl.
"""

from __future__ import annotations

import argparse
import os
import sys
import traceback
from pathlib import Path
from typing import Sequence

EXIT_OK, EXIT_FAIL, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3
SHADER_SUFFIXES = (".frag", ".fs", ".glsl")


class UsageError(Exception):
    """A bad command line (exit 2)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse would exit 2 itself; keep our format
        raise UsageError(message)


def shipped_shader_dir() -> Path:
    return Path(__file__).resolve().parent / "shaders"


def parse_defines(items: Sequence[str] | None) -> dict[str, str]:
    defines: dict[str, str] = {}
    for item in items or ():
        name, _, value = item.partition("=")
        if not name.isidentifier():
            raise UsageError(f"-D {item!r}: expected NAME or NAME=VALUE")
        defines[name] = value if _ else "1"
    return defines


def expand_paths(paths: Sequence[str]) -> list[Path]:
    """Files as given; folders searched recursively for shader files, in sorted order."""
    files: list[Path] = []
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            files += sorted(f for f in p.rglob("*") if f.suffix in SHADER_SUFFIXES and f.is_file())
        elif p.exists():
            files.append(p)
        else:
            raise UsageError(f"{raw}: no such file or directory")
    return files


# ---------------------------------------------------------------- parse
def cmd_parse(args: argparse.Namespace) -> int:
    from .frontend import load_shader
    from .glsl_ast import dump

    files = expand_paths(args.files or [str(shipped_shader_dir())])
    if not files:
        raise UsageError("no shader files found")
    defines = parse_defines(args.define)
    status = EXIT_OK
    for path in files:
        result = load_shader(path, defines)
        if result.sink.items:
            print(result.sink.format(result.sources), file=sys.stderr)
        if not result.ok:
            status = EXIT_FAIL
            continue
        if args.dump == "ast":
            print(f"// {path}")
            print(dump(result.unit, types=args.types))
        elif not args.quiet:
            print(f"{path}: ok (GLSL {result.unit.version}{' es' if result.unit.es else ''})")
    return status


# ---------------------------------------------------------------- budget
PROFILE_CHOICES = ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")


def cmd_budget(args: argparse.Namespace) -> int:
    from . import budget
    from .diagnostics import format_diagnostic

    files = expand_paths(args.paths or [str(shipped_shader_dir())])
    if not files:
        raise UsageError("no shader files found")
    defines = parse_defines(args.define)
    results = [budget.check_file(path, args.profile, defines) for path in files]
    for result in results:
        for diag in result.diagnostics:
            print(format_diagnostic(diag, result.sources), file=sys.stderr)
    render = budget.render_json if args.format == "json" else budget.render_text
    print(render(results))
    return EXIT_OK if all(r.fits for r in results) else EXIT_FAIL


# ---------------------------------------------------------------- wiring
def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="smcheck", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    p = sub.add_parser("parse", help="preprocess, parse and type-check shaders")
    p.add_argument("files", nargs="*", metavar="FILE", help="shader files or folders (default: the shipped shaders)")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.add_argument("--dump", choices=["ast"], help="print the AST")
    p.add_argument("--types", action="store_true", help="with --dump ast: show the checker's types")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing for shaders that are fine")
    p.set_defaults(func=cmd_parse)

    p = sub.add_parser("budget", help="count slots, registers and dependent reads against a D3D9 profile")
    p.add_argument("paths", nargs="*", metavar="PATH", help="shader files or folders (default: the shipped shaders)")
    p.add_argument("--profile", choices=PROFILE_CHOICES, help="profile for every shader (default: comment, folder, ps_3_0)")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.add_argument("--format", choices=("text", "json"), default="text", help="report format (default: text)")
    p.set_defaults(func=cmd_budget)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_help(sys.stderr)
            return EXIT_USAGE
        return args.func(args)
    except UsageError as exc:
        print(f"smcheck: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as exc:  # an smcheck bug, not a user error: say so, distinctly
        print(f"smcheck: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        print("smcheck: this is a bug in smcheck; rerun with SMCHECK_TRACEBACK=1 to see where", file=sys.stderr)
        if os.environ.get("SMCHECK_TRACEBACK"):
            traceback.print_exc(file=sys.stderr)
        return EXIT_INTERNAL
