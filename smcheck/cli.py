"""Command-line interface: parses the arguments and hands each sub-command to its stage.

Results go to stdout, diagnostics to stderr.  The stages do the work: ``config`` reads the
project's settings for ``parse`` and ``budget``, ``pipeline.compile_shader`` compiles,
``d3d9.budget`` checks budgets and ``d3d9.report`` reports them (``findings`` in the CI formats),
``scene.run`` / ``gpu.render`` draw, ``tools.bench`` / ``tools.stress`` measure, and every file is
written through ``output`` (temporary name, renamed on success).

Exit codes: 0 success, 1 a shader has errors or does not fit, 2 usage error, 3 internal error.
Sub-commands import their stage lazily so that ``smcheck parse`` / ``smcheck budget`` never load
numpy or moderngl.
"""

from __future__ import annotations

import argparse
import os
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Sequence

from smcheck import __version__

from smcheck.output import FileError, check_writable, finite_or_null, write_images, write_png

if TYPE_CHECKING:  # imported lazily at run time, like every stage
    from smcheck.config import Config

EXIT_OK, EXIT_FAIL, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3
SHADER_SUFFIXES = (".frag", ".fs", ".glsl")
QUOTABLE_SUFFIXES = (*SHADER_SUFFIXES, ".toml")  # files whose lines error excerpts may show


class UsageError(Exception):
    """A bad command line (exit 2)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse would exit 2 itself; keep our format
        raise UsageError(message)


def shipped_shader_dir() -> Path:
    """The shipped shaders (reports name them through ``smcheck.shipped.display_path``)."""
    from smcheck.shipped import shipped_dir

    return shipped_dir()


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
    from smcheck.shipped import resolve_name

    files: list[Path] = []
    for raw in paths:
        p = resolve_name(raw)  # 'smcheck:ps30/a.frag' names a shipped file
        if p.is_dir():
            found = sorted(f for f in p.rglob("*") if f.suffix in SHADER_SUFFIXES and f.is_file())
            if not found:
                raise UsageError(f"{raw}: folder holds no shader files ({', '.join(SHADER_SUFFIXES)})")
            files += found
        elif p.exists():
            files.append(p)
        else:
            raise UsageError(f"{raw}: no such file or directory")
    return files


# ---------------------------------------------------------------- configuration (parse, budget)
def load_configuration(args: argparse.Namespace) -> Config | None:
    """The project's configuration (``--config``, ``--no-config``, else found upward from the
    working folder), its warnings printed; None when it is unusable (printed, exit 2)."""
    from smcheck.config import ConfigError, discover

    try:
        config = discover(args.config, args.no_config)
    except ConfigError as exc:
        print_diagnostics(exc.diagnostics)
        return None
    print_warnings(config.warnings)
    return config


def project_files(paths: Sequence[str], config: Config) -> list[Path]:
    """The shader files to check: ``paths``, else the configuration's ``paths``, else the
    shipped shaders; files the configuration excludes are skipped (also when named, as
    pre-commit names them), with a note."""
    if not paths and config.paths:
        try:
            files = expand_paths(config.default_paths())
        except UsageError as exc:
            raise UsageError(f"{exc} ('paths' in {config.shown})") from None
    else:
        files = expand_paths(paths or [str(shipped_shader_dir())])
    kept = [f for f in files if not config.excluded(f)]
    if len(kept) < len(files):
        skipped = len(files) - len(kept)
        print(f"smcheck: note: {skipped} file{'s' if skipped != 1 else ''} skipped by 'exclude' in {config.shown}",
              file=sys.stderr)
    return kept


def report_format(args: argparse.Namespace, config: Config) -> str:
    return args.format or config.format or "text"


# ---------------------------------------------------------------- parse
def cmd_parse(args: argparse.Namespace) -> int:
    from smcheck.cache import turned_off

    with turned_off(args.no_cache):
        return parse_files(args)


def parse_files(args: argparse.Namespace) -> int:
    from smcheck.findings import format_parse_report

    config = load_configuration(args)
    if config is None:
        return EXIT_USAGE
    fmt = report_format(args, config)
    if args.dump and fmt != "text":
        raise UsageError(f"--dump prints the AST as text; it cannot be combined with --format {fmt}")
    defines = parse_defines(args.define)
    status, checked = EXIT_OK, []
    for path in project_files(args.files, config):
        result, kept, ignored = load_and_report(path, defines, config, with_ast=args.dump == "ast")
        checked.append((str(path), result.ok, kept, ignored))
        if not result.ok:
            status = EXIT_FAIL
            continue
        if args.dump == "ast":
            from smcheck.frontend.glsl_ast import dump

            print(f"// {path}")
            print(dump(result.unit, types=args.types))
        elif not args.quiet and fmt == "text":
            print(f"{path}: ok (GLSL {result.version}{' es' if result.es else ''})")
    if fmt != "text":
        sys.stdout.write(format_parse_report(checked, fmt))
    return status


@dataclass
class FrontEnd:
    """What ``smcheck parse`` reports of one shader; ``unit`` (the AST) only when asked for, so
    that the rest can come from the result cache."""

    ok: bool
    sources: dict[str, str]
    diagnostics: list
    version: int | None
    es: bool
    unit: object = None


def front_end(path: Path, defines: dict[str, str], with_ast: bool) -> FrontEnd:
    """The front end on ``path``; without ``with_ast``, from the result cache when unchanged."""
    def compute() -> FrontEnd:
        from smcheck.frontend.load import load_shader

        result = load_shader(path, defines)
        unit = result.unit
        return FrontEnd(result.ok, result.sources, list(result.sink.items), unit and unit.version,
                        bool(unit and unit.es), unit if with_ast else None)

    if with_ast:
        return compute()
    from smcheck.cache import memoised

    return memoised("parse", path, sorted(defines.items()), compute,
                    depends_on=lambda found: [str(path), *found.sources])


def load_and_report(path: Path, defines: dict[str, str], config: Config, with_ast: bool = False):
    """The front end on one shader file with the configuration's defines under ``defines``; the
    diagnostics no suppression ignores, printed to stderr; (result, those diagnostics, ignored)."""
    from smcheck.diagnostics import format_diagnostic
    from smcheck.suppress import Suppressions

    settings = config.settings_for(path)
    result = front_end(path, {**settings.defines, **defines}, with_ast)
    found = Suppressions.collect(result.sources, settings.ignore)
    kept, ignored = found.split(result.diagnostics)
    kept += found.warnings()
    if kept:
        print("\n".join(format_diagnostic(d, result.sources) for d in kept), file=sys.stderr)
    return result, kept, ignored


# ---------------------------------------------------------------- budget
def cmd_budget(args: argparse.Namespace) -> int:
    from smcheck.d3d9 import report

    config = load_configuration(args)
    if config is None:
        return EXIT_USAGE
    fmt = report_format(args, config)
    defines = parse_defines(args.define)
    if args.scene:
        if args.paths:
            raise UsageError("give shader paths or --scene, not both (a scene names its shader)")
        if args.baseline or args.write_baseline:
            raise UsageError("--baseline and --write-baseline check shader files, not --scene")
        text, code = report.cmd_budget_scene(args.scene, args.profile, defines, fmt)
        (sys.stderr if code == EXIT_USAGE else sys.stdout).write(text)
        return code
    if args.write_baseline is not None:
        check_writable(Path(args.write_baseline), args.write_baseline)
    if args.baseline is not None:
        baseline = read_baseline_or_none(args.baseline, "--baseline")
    else:  # --write-baseline reads none
        configured = config.baseline_path() if not args.write_baseline else None
        baseline = read_baseline_or_none(configured, f"baseline (from {config.shown})")
    files = project_files(args.paths, config)
    from smcheck.cache import turned_off

    with turned_off(args.no_cache):
        text, code = report.cmd_budget_files(files, args.profile, defines, fmt, config=config, baseline=baseline,
                                             write_baseline=args.write_baseline)
    sys.stdout.write(text)
    return code


def read_baseline_or_none(path: str | None, asked_by: str):
    """The baseline in ``path`` (None: none asked for); a missing or unreadable one is a usage
    error (exit 2) naming ``asked_by``, located when the file is not a baseline."""
    from smcheck.d3d9.baseline import read_baseline
    from smcheck.diagnostics import SmcheckError

    if path is None:
        return None
    if not Path(path).is_file():
        raise UsageError(f"{asked_by} {path}: no such file (--write-baseline {path} records one)")
    try:
        return read_baseline(path)
    except SmcheckError as exc:
        print_diagnostics(exc.diagnostics)
        raise UsageError(f"{asked_by} {path}: cannot use this file") from None


# ---------------------------------------------------------------- ir
def cmd_ir(args: argparse.Namespace) -> int:
    from smcheck.diagnostics import SmcheckError
    from smcheck.pipeline import CompileError, compile_shader

    defines = parse_defines(args.define)
    status = EXIT_OK
    for path in expand_paths(args.files):
        try:
            compiled = compile_shader(path, args.profile, defines=defines)
        except CompileError as exc:
            print_located(exc.diagnostics, exc.sources)
            status = EXIT_FAIL
            continue
        print_located(compiled.frontend.sink.items, compiled.sources)
        try:
            listing = _listing(compiled, args.emit)
        except SmcheckError as exc:
            print_located(exc.diagnostics, compiled.sources)
            status = EXIT_FAIL
            continue
        print(f"// {path} ({compiled.profile.name}, {args.emit})")
        print(listing)
    return status


def _listing(compiled, emit: str) -> str:
    """The compiled program as IR text, D3D9 assembly or GLSL 330 (all from the same IR)."""
    if emit == "ir":
        from smcheck.pipeline import format_ir

        return format_ir(compiled)
    if emit == "asm":
        from smcheck.d3d9.emit_asm import emit_asm

        return emit_asm(compiled.program, compiled.profile)
    from smcheck.backends.emit_glsl import emit_glsl

    return emit_glsl(compiled.program)


def print_located(diagnostics, sources) -> None:
    """Diagnostics with caret excerpts from ``sources`` (file name -> text), to stderr."""
    from smcheck.diagnostics import format_diagnostic

    for diag in diagnostics:
        print(format_diagnostic(diag, sources), file=sys.stderr)


# ---------------------------------------------------------------- run / render / compare / demo
def print_diagnostics(diagnostics) -> None:
    """Located diagnostics with caret excerpts from the files they name; unlocated ones as
    ``smcheck: error: ...``.  Only shader sources and TOML files are quoted: a "shader" that is
    really some other file (``/etc/passwd``) must not have its lines printed into a CI log."""
    from smcheck.diagnostics import format_diagnostic

    sources: dict[str, str] = {}
    for diag in diagnostics:
        name = diag.span.file if diag.span else None
        if name and (Path(name).suffix not in QUOTABLE_SUFFIXES or not Path(name).is_file()):
            sources[name] = ""
        elif name and name not in sources:
            try:
                sources[name] = Path(name).read_text(encoding="utf-8")
            except (OSError, UnicodeDecodeError):
                sources[name] = ""
    for diag in diagnostics:
        print(format_diagnostic(diag, sources), file=sys.stderr)


def print_warnings(warnings) -> None:
    if warnings:
        print_diagnostics(warnings)


def planned_outputs(args: argparse.Namespace, names: Sequence[str]) -> dict[str, Path]:
    """The output paths asked for, checked before any work (a long run must not end in 'cannot
    write'): the folder must exist and take a new file, the name must not be a folder."""
    outputs = {}
    for name in names:
        value = getattr(args, name, None)
        if value is None:
            continue
        if not value:
            raise UsageError(f"--{name.replace('_', '-')}: expected a file name, got an empty string")
        path = Path(value)
        check_writable(path, value)
        wanted = OUTPUT_SUFFIXES.get(name)
        if wanted is not None and path.suffix.lower() != wanted:
            raise UsageError(f"--{name.replace('_', '-')} {value}: expected a {wanted} file name")
        outputs[name] = path
    return outputs


#: The file type each output option writes (checked before any work is done).
OUTPUT_SUFFIXES = {"output": ".png", "heatmap": ".png", "diff": ".png", "npy": ".npy", "json": ".json"}


def nanmean(values) -> float:
    import numpy as np

    return float(np.nanmean(values)) if (~np.isnan(values)).any() else 0.0


def nanmax(values) -> float:
    import numpy as np

    return float(np.nanmax(values)) if (~np.isnan(values)).any() else 0.0


def load_scene_or_fail(path: str):
    from smcheck.scene.schema import load_scene

    if not path:
        raise UsageError("expected a scene file name, got an empty string")
    from smcheck.shipped import resolve_name

    # A path that names nothing usable is a usage error (exit 2), as for shader paths.
    if resolve_name(path).is_dir():
        raise UsageError(f"{path}: is a folder, expected a scene file (.toml)")
    if not resolve_name(path).is_file():
        raise UsageError(f"{path}: no such scene file")
    return load_scene(path)


def render(scene, defines, shader: str | None = None, time_frames: int = 0):
    from dataclasses import replace

    from smcheck.gpu.render import render_scene

    if shader is not None:
        scene = replace(scene, shader_path=Path(shader))
    check_scene_against_shader(scene, defines)
    return render_scene(scene, defines=defines, time_frames=time_frames)


def check_scene_against_shader(scene, defines) -> None:
    """The checks ``smcheck run`` makes before it runs (shader errors, a uniform the shader lacks,
    a varying with no source), for the GPU path too: render_scene does not make them, and the
    driver would silently ignore an unknown uniform.  Warnings are printed, errors raised."""
    from smcheck.diagnostics import SmcheckError
    from smcheck.frontend.load import shader_interface
    from smcheck.scene.schema import load_scene_shader, validate_against_shader

    frontend = load_scene_shader(scene, defines)
    problems = list(frontend.sink.items)
    if frontend.ok:
        problems += validate_against_shader(scene, *shader_interface(frontend.unit))
    if any(d.severity == "error" for d in problems) or not frontend.ok:
        raise SmcheckError(problems)
    print_warnings(problems)


def image_from_spec(spec: str, defines: dict[str, str], ignore_budget: bool = False, ignored: list | None = None):
    """``run:SCENE[@SHADER]``, ``render:SCENE[@SHADER]`` or a ``.npy`` path -> float32 (H, W, 4).

    A ``run:`` program that does not fit its profile is an error unless ``ignore_budget``; then
    ``{"image": spec, "profile": ..., "errors": [...]}`` is appended to ``ignored``."""
    kind, sep, rest = spec.partition(":")
    if sep and kind in ("run", "render"):
        scene_path, _, shader = rest.partition("@")
        if not scene_path:
            raise UsageError(f"{spec}: expected a scene file after '{kind}:'")
        if shader and Path(shader).is_dir():
            raise FileError(f"{spec}: {shader} is a folder, expected a shader file")
        if shader and not Path(shader).is_file():
            raise FileError(f"{spec}: no such shader file {shader}")
        scene = load_scene_or_fail(scene_path)
        if kind == "render":
            return render(scene, defines, shader or None).color
        from smcheck.scene.run import run_scene

        result = run_scene(scene, shader_override=shader or None, defines=defines,
                           budget="report" if ignore_budget else "enforce")
        print_warnings(result.warnings)
        if not result.fits and ignored is not None:
            ignored.append({"image": spec, "profile": result.profile, "errors": result.budget_errors})
        return result.color
    return load_npy(spec)


#: The largest image ``compare`` reads from an .npy file: 8192 x 8192 RGBA float32 (1 GiB).
MAX_NPY_BYTES = 8192 * 8192 * 4 * 4


def _check_npy_header(path: str) -> None:
    """Read only the header: a malformed one, or one whose array would not fit in memory, is a
    clear error before numpy allocates anything."""
    import numpy as np

    try:
        with open(path, "rb") as f:
            if f.read(4) == b"PK\x03\x04":  # an .npz archive: np.load says so below
                return
            f.seek(0)
            version = np.lib.format.read_magic(f)
            read = np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
            shape, _, dtype = read(f, max_header_size=10_000)
    except Exception as exc:  # numpy raises ValueError, SyntaxError, TokenError, ... for a bad header
        raise FileError(f"{path}: not a readable .npy file (bad header: {type(exc).__name__})") from None
    size = dtype.itemsize
    for n in shape:
        size *= n
    if size > MAX_NPY_BYTES:
        raise FileError(f"{path}: the array {tuple(shape)} {dtype} would need {size / 2**30:.1f} GiB; "
                        f"compare reads images up to {MAX_NPY_BYTES / 2**30:.0f} GiB")


def load_npy(path: str):
    import numpy as np

    if Path(path).is_dir():
        raise FileError(f"{path}: is a folder, expected an .npy file")
    if not Path(path).is_file():
        raise FileError(f"{path}: no such file (expected run:SCENE, render:SCENE[@SHADER] or an .npy file)")
    _check_npy_header(path)
    try:
        image = np.load(path, allow_pickle=False)  # never unpickle a file someone handed us
    except (ValueError, OSError, EOFError) as exc:
        raise FileError(f"{path}: not a readable .npy file ({exc})") from None
    if not isinstance(image, np.ndarray):  # an .npz archive under another name
        image.close()
        raise FileError(f"{path}: is an .npz archive, expected one array saved with numpy.save")
    if image.ndim == 2:
        image = image[..., None]
    if image.ndim != 3 or not 1 <= image.shape[2] <= 4 or not np.issubdtype(image.dtype, np.floating):
        raise FileError(f"{path}: expected a float (height, width, 4) image, got {image.dtype} {image.shape}")
    if image.size == 0:
        raise FileError(f"{path}: the image has no pixels ({image.shape[1]}x{image.shape[0]})")
    if np.isinf(image).any():
        row, col = (int(i) for i in np.argwhere(np.isinf(image))[0][:2])
        raise FileError(f"{path}: holds an infinite value at row {row} col {col} (images hold finite values, NaN off the quad)")
    return image.astype(np.float32, copy=False)


def comparison_text(name_a: str, name_b: str, result) -> str:
    lines = [f"{name_a} vs {name_b}: {result.pixels} pixels compared",
             f"  max_abs {result.max_abs:.6g} ({result.max_abs * 255:.2f}/255), rmse {result.rmse:.3g}, "
             f"PSNR {result.psnr_db:.1f} dB, over 1/255: {result.frac_over_1_255 * 100:.3f}%"]
    if result.coverage_mismatch:
        lines.append(f"  coverage differs at {result.coverage_mismatch} pixels")
    for w in result.worst[:5]:
        lines.append(f"  row {w['row']} col {w['col']}: |d| {w['abs']:.4g}  A {_rgba(w['a'])}  B {_rgba(w['b'])}")
    return "\n".join(lines)


def _rgba(values) -> str:
    return "(" + ", ".join(f"{v:.4f}" for v in values) + ")"


def cmd_run(args: argparse.Namespace) -> int:
    from smcheck.scene import run as runscene

    outputs = planned_outputs(args, ("output", "npy", "heatmap"))
    scene = load_scene_or_fail(args.scene)
    result = runscene.run_scene(scene, profile=args.profile, precision=args.precision,
                                defines=parse_defines(args.define), specialise=args.specialise, ub=args.ub,
                                budget="report" if args.ignore_budget else "enforce")
    print_warnings(result.warnings)
    write_images(outputs, result.color, heat=(result.executed, result.texture_reads))
    if not result.fits:
        print(ignored_budget_line(args.scene, result.profile, result.budget_errors))
    print(f"{args.scene}: ran {scene.shader_path.name} as {result.profile} ({result.profile_reason}), "
          f"{result.precision}{', specialised' if result.specialised else ''}, {scene.width}x{scene.height}, {int(result.covered.sum())} pixels in "
          f"{result.seconds * 1e3:.0f} ms; executed per pixel mean {nanmean(result.executed):.1f}, "
          f"texture reads mean {nanmean(result.texture_reads):.1f} (max {nanmax(result.texture_reads):.0f})")
    if result.limited_pixels:
        print(f"{args.scene}: warning: {result.limited_pixels} pixels hit the {result.profile} loop or "
              f"executed-instruction limit", file=sys.stderr)
    return EXIT_OK


def ignored_budget_line(image: str, profile: str, errors: Sequence[str]) -> str:
    """The first line of a run that did not fit its profile (``--ignore-budget``)."""
    return f"{image}: warning: does not fit {profile}, ran anyway (--ignore-budget): {'; '.join(errors)}"


def cmd_render(args: argparse.Namespace) -> int:
    outputs = planned_outputs(args, ("output", "npy"))
    scene = load_scene_or_fail(args.scene)
    result = render(scene, parse_defines(args.define), time_frames=20 if args.time else 0)
    write_images(outputs, result.color)
    line = f"{args.scene}: rendered {scene.shader_path.name} on {result.renderer}, {scene.width}x{scene.height}"
    if args.time:
        gpu = "n/a" if result.gpu_ms is None else f"{result.gpu_ms:.2f} ms"
        line += f"; median of {result.frames} frames: wall {result.wall_ms:.2f} ms, GPU timer {gpu}"
    print(line)
    return EXIT_OK


def cmd_compare(args: argparse.Namespace) -> int:
    import json

    from smcheck.compare import compare_images, difference_image

    outputs = planned_outputs(args, ("diff",))
    if args.tolerance is not None and not args.tolerance >= 0:
        raise UsageError(f"--tolerance {args.tolerance}: expected a number >= 0")
    min_within = within_share(args.min_within)
    ignored: list[dict] = []
    a = image_from_spec(args.a, parse_defines(args.define), args.ignore_budget, ignored)
    b = image_from_spec(args.b, parse_defines(args.define), args.ignore_budget, ignored)
    if a.shape[:2] != b.shape[:2]:
        raise FileError(f"image sizes differ: {args.a} is {a.shape[1]}x{a.shape[0]}, "
                       f"{args.b} is {b.shape[1]}x{b.shape[0]}")
    result = compare_images(a, b)
    if outputs.get("diff"):
        write_png(outputs["diff"], difference_image(a, b))
    if args.format == "json":
        data = result.to_json()
        data = {k: data[k] for k in ("pixels", "max_abs", "rmse", "psnr_db", "frac_over_1_255", "coverage_mismatch", "worst")}
        data["ignored_budget"] = ignored  # run: programs that do not fit their profile (--ignore-budget)
        print(json.dumps(finite_or_null(data), indent=2, allow_nan=False))
    else:
        for item in ignored:
            print(ignored_budget_line(item["image"], item["profile"], item["errors"]))
        print(comparison_text(args.a, args.b, result))
    failed = []
    if args.tolerance is not None and result.max_abs > args.tolerance:
        failed.append(f"max_abs {result.max_abs:.6g} exceeds --tolerance {args.tolerance:g}")
    if args.min_psnr is not None and not result.psnr_db >= args.min_psnr:
        failed.append(f"PSNR {result.psnr_db:.1f} dB is below --min-psnr {args.min_psnr:g}")
    if min_within is not None and not 1.0 - result.frac_over_1_255 >= min_within:
        failed.append(f"{(1 - result.frac_over_1_255) * 100:.3f} % within 1/255 is below --min-within {args.min_within:g} %")
    for failure in failed:
        print(f"smcheck: {failure}", file=sys.stderr)
    return EXIT_FAIL if failed else EXIT_OK


def cmd_demo(args: argparse.Namespace) -> int:
    from smcheck.tools import demo

    if not 16 <= args.size <= 2048:
        raise UsageError(f"--size {args.size}: expected a panel size from 16 to 2048 pixels")
    outputs = planned_outputs(args, ("output",))
    figure = demo.figure1(size=args.size)
    write_png(outputs["output"], figure)
    print(f"wrote {outputs['output']}")
    return EXIT_OK


# ---------------------------------------------------------------- fallback
def cmd_fallback(args: argparse.Namespace) -> int:
    import json

    from smcheck import fallback
    from smcheck.output import replace_files, text_writer

    outputs = {name: Path(value) for name, value in (("output", args.output), ("asm", args.asm)) if value is not None}
    wanted = {"output": SHADER_SUFFIXES, "asm": (".asm",)}
    for name, path in outputs.items():
        if not str(path) or str(path) == ".":
            raise UsageError(f"--{name}: expected a file name, got an empty string")
        check_writable(path, str(path))
        if path.suffix.lower() not in wanted[name]:
            raise UsageError(f"--{name} {path}: expected a {' or '.join(wanted[name])} file name")
    shader = expand_paths([args.shader])[0]
    scene = load_scene_or_fail(args.scene) if args.scene else fallback.shipped_scene_of(shader)
    result = fallback.derive_fallback(shader, args.profile, parse_defines(args.define), scene=scene)
    writers = [(outputs["output"], text_writer(result.text))] if "output" in outputs else []
    writers += [(outputs["asm"], text_writer(result.asm() + "\n"))] if "asm" in outputs else []
    replace_files(writers)
    if args.format == "json":
        data = {**fallback.to_json(result, str(shader)), "outputs": [str(p) for p in outputs.values()]}
        print(json.dumps(finite_or_null(data), indent=2, allow_nan=False))
    else:
        print("\n".join(fallback.summary(result, str(shader))))
        for path in outputs.values():
            print(f"wrote {path}")
        if not outputs:
            print(result.text, end="")
    return EXIT_OK if result.fits else EXIT_FAIL


# ---------------------------------------------------------------- equiv
def cmd_equiv(args: argparse.Namespace) -> int:
    import json

    from smcheck import equiv

    outputs = planned_outputs(args, ("diff",))
    gates = equiv.Gates(args.min_psnr, within_share(args.min_within), args.max_hit_texels)
    scene = load_scene_or_fail(args.scene)
    if args.fallback is not None and not Path(args.fallback).is_file():
        raise UsageError(f"--fallback {args.fallback}: no such shader file")
    verdict = equiv.judge(scene, args.profile, args.fallback, parse_defines(args.define), gates)
    if outputs.get("diff"):
        from smcheck.compare import difference_image

        write_png(outputs["diff"], difference_image(verdict.emulated, verdict.native))
    if args.format == "json":
        print(json.dumps(finite_or_null(equiv.to_json(verdict)), indent=2, allow_nan=False))
    else:
        print("\n".join(equiv.report_lines(verdict)))
    return EXIT_OK if verdict.passed else EXIT_FAIL


def within_share(percent: float | None) -> float | None:
    """``--min-within`` is a percentage of pixels."""
    if percent is not None and not 0.0 <= percent <= 100.0:
        raise UsageError(f"--min-within {percent:g}: expected a percentage from 0 to 100")
    return None if percent is None else percent / 100.0


def add_gate_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--min-psnr", type=float, metavar="DB", help="exit 1 when the PSNR is below DB")
    p.add_argument("--min-within", type=float, metavar="PERCENT",
                   help="exit 1 when fewer than PERCENT %% of the pixels are within 1/255 on every channel")


# ---------------------------------------------------------------- wiring
def cmd_bench(args: argparse.Namespace) -> int:
    from smcheck.tools import bench

    planned_outputs(args, ("json", "markdown"))
    if args.plots:
        check_writable(Path(args.plots), args.plots, folder_ok=True)
    return _reporting_errors(bench.main_bench, args)


def cmd_stress(args: argparse.Namespace) -> int:
    from smcheck.tools import stress

    if args.json not in (None, "-"):
        planned_outputs(args, ("json",))
    if args.plots:
        check_writable(Path(args.plots), args.plots, folder_ok=True)
    return _reporting_errors(stress.main, args)


def _reporting_errors(command, args: argparse.Namespace) -> int:
    """Run a sub-command whose user errors arrive as SmcheckError: print them, exit 1 (2 when
    every one is a bad option, code ``E-usage``)."""
    from smcheck.diagnostics import SmcheckError

    try:
        return command(args)
    except SmcheckError as exc:
        print_diagnostics(exc.diagnostics)
        usage = exc.diagnostics and all(d.code == "E-usage" for d in exc.diagnostics)
        return EXIT_USAGE if usage else EXIT_FAIL


DESCRIPTION = """\
smcheck tells you, before you ship, whether a GLSL fragment shader fits a Direct3D 9 pixel-shader
profile (ps_2_0, ps_2_a, ps_2_b, ps_3_0), counting slots, registers and dependent texture reads the
way Microsoft's compiler does; runs the shader on the CPU with the profile's precision and control
flow; and renders it on a real OpenGL driver to prove that a fallback and the native loop path
draw the same picture."""

EPILOG = """\
exit codes:
  0  success (every shader fits, every gate passed)
  1  a shader has errors or does not fit, or a comparison gate failed
  2  usage error (bad option, missing file, impossible value)
  3  internal error (a bug in smcheck; SMCHECK_TRACEBACK=1 shows where)

'smcheck COMMAND --help' describes each command; docs/ has the details."""


def build_parser() -> argparse.ArgumentParser:
    from smcheck.d3d9.profiles import PRECISIONS, fallback_profiles, names

    profile_choices = names()
    parser = _Parser(prog="smcheck", description=DESCRIPTION, epilog=EPILOG,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"smcheck {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    p = sub.add_parser("parse", help="preprocess, parse and type-check shaders")
    p.add_argument("files", nargs="*", metavar="FILE",
                   help="shader files or folders (default: the configuration's paths, else the shipped shaders)")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.add_argument("--dump", choices=["ast"], help="print the AST")
    p.add_argument("--types", action="store_true", help="with --dump ast: show the checker's types")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing for shaders that are fine")
    p.add_argument("--no-cache", action="store_true",
                   help="check every shader again instead of reusing unchanged results (also SMCHECK_NO_CACHE=1)")
    _ci_arguments(p)
    p.set_defaults(func=cmd_parse)

    p = sub.add_parser("budget", help="count slots, registers and dependent reads against a D3D9 profile")
    p.add_argument("paths", nargs="*", metavar="PATH",
                   help="shader files or folders (default: the configuration's paths, else the shipped shaders)")
    p.add_argument("--profile", choices=profile_choices,
                   help="profile for every shader (default: configuration override, comment, folder, configuration, ps_3_0)")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.add_argument("--scene", metavar="SCENE", help="also count the shader specialised on the scene's uniforms")
    _allow_path_argument(p)
    _ci_arguments(p)
    p.add_argument("--no-cache", action="store_true",
                   help="compile every shader again instead of reusing unchanged results (also SMCHECK_NO_CACHE=1)")
    known = p.add_mutually_exclusive_group()
    known.add_argument("--baseline", metavar="JSON",
                       help="accept the overruns recorded in this file while their counts do not grow "
                            "(default: the configuration's baseline)")
    known.add_argument("--write-baseline", metavar="JSON", help="record this run's overruns in this file and exit 0")
    p.set_defaults(func=cmd_budget)

    p = sub.add_parser("bench", help="run time against error for every technique and quality setting")
    from smcheck.tools.bench import add_arguments as bench_arguments  # numpy-free at import

    bench_arguments(p)
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("stress", help="numerical stability stress suite (fp32/fp24/fp16 against fp64)")
    _stress_arguments(p)
    p.set_defaults(func=cmd_stress)

    p = sub.add_parser("ir", help="print the IR after the profile's passes (the program that is counted and run)")
    p.add_argument("files", nargs="+", metavar="FILE", help="shader files or folders")
    p.add_argument("--profile", choices=profile_choices, help="profile (default: comment, folder, ps_3_0)")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.add_argument("--emit", choices=("ir", "asm", "glsl"), default="ir",
                   help="print the IR (default), D3D9 assembly, or GLSL 330 of the same program")
    p.set_defaults(func=cmd_ir)

    p = sub.add_parser("run", help="run a scene's shader in the CPU interpreter with D3D9 semantics")
    p.add_argument("--max-pixels", type=int, metavar="N", help="allow scenes with more pixels than the default limit (2048x4096; about 150 bytes each in the interpreter)")
    _allow_path_argument(p)
    p.add_argument("scene", metavar="SCENE", help="scene file (.toml)")
    p.add_argument("-o", "--output", metavar="PNG", help="write the image as PNG")
    p.add_argument("--npy", metavar="NPY", help="write float32 RGBA (H, W, 4), NaN off the quad")
    p.add_argument("--profile", choices=profile_choices, help="profile to compile and run for (default: scene, comment, folder)")
    p.add_argument("--precision", choices=PRECISIONS, help="arithmetic (default: ps_3_0 fp32, ps_2_x fp24)")
    p.add_argument("--heatmap", metavar="PNG", help="write executed instructions (left) and texture reads (right) per pixel")
    p.add_argument("--specialise", action="store_true",
                   help="run the program specialised on the scene's uniforms (as budget --scene counts it); "
                        "it draws the same pixels")
    p.add_argument("--ub", choices=("d3d9", "gpu"), default="d3d9",
                   help="results GLSL leaves undefined: d3d9 (default: sqrt/log/pow of |x|, normalize(0) = 0, "
                        "NaN through min/max) or gpu (llvmpipe: NaN, and min/max drop a NaN); budget warns where they occur")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.add_argument("--ignore-budget", action="store_true",
                   help="run a program that does not fit its profile (an error otherwise); the output says so")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("render", help="render a scene with OpenGL (moderngl, headless EGL)")
    p.add_argument("--max-pixels", type=int, metavar="N", help="allow scenes with more pixels than the default limit (2048x4096; about 150 bytes each in the interpreter)")
    _allow_path_argument(p)
    p.add_argument("scene", metavar="SCENE", help="scene file (.toml)")
    p.add_argument("-o", "--output", metavar="PNG", help="write the image as PNG")
    p.add_argument("--npy", metavar="NPY", help="write float32 RGBA (H, W, 4), NaN off the quad")
    p.add_argument("--time", action="store_true", help="draw 20 more frames and print the median frame time")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.set_defaults(func=cmd_render)

    p = sub.add_parser("compare", help="compare two images: run:SCENE, render:SCENE[@SHADER] or a .npy file")
    p.add_argument("--max-pixels", type=int, metavar="N", help="allow scenes with more pixels than the default limit (2048x4096; about 150 bytes each in the interpreter)")
    _allow_path_argument(p)
    p.add_argument("a", metavar="A")
    p.add_argument("b", metavar="B")
    p.add_argument("--format", choices=("text", "json"), default="text", help="report format (default: text)")
    p.add_argument("--diff", metavar="PNG", help="write |A - B| x16 as PNG (magenta: coverage differs)")
    p.add_argument("--tolerance", type=float, metavar="X", help="exit 1 when max_abs > X")
    add_gate_arguments(p)
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro for both sides")
    p.add_argument("--ignore-budget", action="store_true",
                   help="let run: images come from programs that do not fit their profile (an error otherwise); "
                        "the output and the JSON say which")
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("fallback", help="derive a ps_3_0 shader's ps_2_x fallback: constant trip counts that fit, as GLSL 1.20 and assembly")
    p.add_argument("shader", metavar="SHADER", help="a ps_3_0 shader with loops")
    p.add_argument("--profile", choices=fallback_profiles(), default="ps_2_0", help="target profile (default: ps_2_0)")
    p.add_argument("-o", "--output", metavar="OUT.frag", help="write the fallback's GLSL (default: print it)")
    p.add_argument("--asm", metavar="OUT.asm", help="write its D3D9 assembly")
    p.add_argument("--scene", metavar="SCENE", help="with several loops, rank the splits by image error on this scene "
                   "(default: the shipped scene of the shader, if any)")
    p.add_argument("--format", choices=("text", "json"), default="text", help="report format (default: text)")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro")
    p.set_defaults(func=cmd_fallback)

    p = sub.add_parser("equiv", help="one verdict: the emulated fallback (interpreter, ps_2_x) against the native loop (GPU)")
    p.add_argument("--max-pixels", type=int, metavar="N", help="allow scenes with more pixels than the default limit (2048x4096; about 150 bytes each in the interpreter)")
    p.add_argument("scene", metavar="LOOP_SCENE", help="a scene whose shader is the ps_3_0 loop")
    p.add_argument("--fallback", metavar="FRAG", help="the fallback to judge (default: the one smcheck fallback derives)")
    p.add_argument("--profile", choices=fallback_profiles(), default="ps_2_0", help="the fallback's profile (default: ps_2_0)")
    add_gate_arguments(p)
    p.add_argument("--max-hit-texels", type=float, metavar="T", help="exit 1 when a hit uv differs by more than T texels")
    p.add_argument("--diff", metavar="PNG", help="write |emulated - native| x16 as PNG (magenta: coverage differs)")
    p.add_argument("--format", choices=("text", "json"), default="text", help="report format (default: text)")
    p.add_argument("-D", dest="define", action="append", metavar="NAME[=VALUE]", help="predefine a macro for both sides")
    p.set_defaults(func=cmd_equiv)

    p = sub.add_parser("demo", help="Figure 1: normal, parallax, steep parallax (ps30) and its ps_2_0 fallback")
    p.add_argument("-o", "--output", metavar="PNG", default="figure1.png", help="output PNG (default: figure1.png)")
    p.add_argument("--size", type=int, default=256, metavar="N", help="panel size in pixels (default: 256)")
    p.set_defaults(func=cmd_demo)
    return parser


def _user_error(exc: Exception) -> int | None:
    """Print a user error from the image sub-commands (diagnostics, bad files); None if not one."""
    from smcheck.diagnostics import SmcheckError

    if isinstance(exc, SmcheckError):
        print_diagnostics(exc.diagnostics)
        return EXIT_FAIL
    if isinstance(exc, FileError):
        print(f"smcheck: error: {exc}", file=sys.stderr)
        return EXIT_FAIL
    return None


def _ci_arguments(p: argparse.ArgumentParser) -> None:
    """The report format and configuration options of ``parse`` and ``budget`` (docs/ci.md)."""
    from smcheck.findings import FORMATS

    p.add_argument("--format", choices=FORMATS,
                   help="report format: text, json, sarif (SARIF 2.1.0), github (Actions annotations), "
                        "markdown (a pull-request comment); default: the configuration's, else text")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--config", metavar="TOML", help="read this smcheck.toml or pyproject.toml instead of searching upward")
    where.add_argument("--no-config", action="store_true", help="read no configuration file")


def _allow_path_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument("--allow-path", action="append", metavar="DIR",
                   help="let scenes read shaders and textures under DIR too (repeatable; by default only "
                        "the scene's folder and the shipped shaders)")


def _stress_arguments(p: argparse.ArgumentParser) -> None:
    # Family and mode names are checked by stress.main, so building this parser imports no numpy.
    p.add_argument("--shader", action="append", metavar="NAME",
                   help="only shaders whose name contains NAME (repeatable; default: every shipped shader)")
    p.add_argument("--family", action="append", metavar="FAMILY",
                   help="only these probe families: view light bump length degenerate uniform uv lod (repeatable)")
    p.add_argument("--precision", action="append", metavar="MODE",
                   help="only these modes: fp32 fp24 fp16 (repeatable; fp64 is the reference)")
    p.add_argument("--quads", type=int, default=16, help="2x2 quads per probe (default 16)")
    p.add_argument("--json", metavar="PATH", help="write the full report as JSON ('-' = stdout, no table)")
    p.add_argument("--plots", metavar="DIR", help="write the docs/stability.md figures (PNG) into DIR")
    p.add_argument("--all", action="store_true", help="also print the full per-case table, stable cases included")


def _run_with_limits(args: argparse.Namespace) -> int:
    """Run the verb under the resource limits and file access its options set (checked when a
    scene loads).

    Both are restored afterwards, so one in-process call (tests, the API) never leaks its
    ``--max-pixels`` or ``--allow-path`` into the next.
    """
    max_pixels = getattr(args, "max_pixels", None)
    if max_pixels is not None and max_pixels < 1:
        raise UsageError(f"--max-pixels {max_pixels}: expected a whole number >= 1")
    from smcheck.scene import schema

    roots = _allowed_roots(args) if hasattr(args, "allow_path") else []
    saved = schema.max_pixels, schema.allowed_roots
    schema.max_pixels = max_pixels if max_pixels is not None else schema.max_pixels
    schema.allowed_roots = tuple(roots)
    try:
        return args.func(args)
    finally:
        schema.max_pixels, schema.allowed_roots = saved


def _allowed_roots(args: argparse.Namespace) -> list[Path]:
    """The folders scenes may read besides their own: ``--allow-path`` and the configuration's
    ``allow_paths`` (an unusable configuration adds none here; parse and budget report it)."""
    from smcheck.config import ConfigError, discover

    roots = []
    for raw in args.allow_path or ():
        if not Path(raw).is_dir():
            raise UsageError(f"--allow-path {raw}: no such folder")
        roots.append(Path(raw))
    try:
        config = discover(getattr(args, "config", None), getattr(args, "no_config", False))
    except ConfigError:
        return roots
    return roots + config.allowed_roots()


def main(argv: Sequence[str] | None = None) -> int:
    from smcheck.output import ascii_fallback_for_unencodable_text

    ascii_fallback_for_unencodable_text()
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_usage(sys.stderr)
            print("smcheck: error: no command given (smcheck --help lists them)", file=sys.stderr)
            return EXIT_USAGE
        return _run_with_limits(args)
    except UsageError as exc:
        print(f"smcheck: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except SystemExit as exc:  # --help, --version: argparse has printed; return, do not exit
        return exc.code if isinstance(exc.code, int) else EXIT_OK
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as exc:  # a user error of the image commands, else an smcheck bug: say so
        handled = _user_error(exc)
        if handled is not None:
            return handled
        print(f"smcheck: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        print("smcheck: this is a bug in smcheck; rerun with SMCHECK_TRACEBACK=1 to see where", file=sys.stderr)
        if os.environ.get("SMCHECK_TRACEBACK", "0") not in ("", "0"):
            traceback.print_exc(file=sys.stderr)
        return EXIT_INTERNAL
