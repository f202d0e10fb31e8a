"""A report batch: scene arguments -> jobs -> results (cached, in parallel) -> the report files.

Arguments are scene files, folders (every ``.yaml``, ``.yml`` and ``.json`` inside, recursively),
globs (``scenes/**/*.yaml``) or built-in scene names. A file that cannot be read, or whose sweep
is invalid, is one failed row; a scene whose analysis fails is one failed row; the others are
still done. Results come from the cache when the scene, the options and the code are unchanged.
"""

from __future__ import annotations

import contextlib
import glob
import re
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cli.exceptions import CliInputError
from cli.report.cache import CACHE_DIRNAME, ResultCache, cache_key, code_fingerprint
from cli.report.cache import stancelab_version as _version
from cli.report.executors import ExecutorName, check_executor_options, make_executor
from cli.report.html_report import write_html_report
from cli.report.output_folder import PAGES, ReportFolder, check_report_folder, owned_files
from cli.report.scene_job import JobSettings, SceneJob, SceneOutcome, failed_outcome, run_scene_job
from cli.report.sweeps import load_variants
from cli.report.tables import summarise, write_results_csv, write_results_json
from scenes import scene_to_yaml
from scenes.exceptions import SceneError
from scenes.library import library_path

__all__ = ["BatchOptions", "BatchResult", "check_output_folder", "expand_arguments", "plan_jobs",
           "run_batch"]

_SCENE_SUFFIXES = (".yaml", ".yml", ".json")
_GLOB_CHARS = re.compile(r"[*?\[]")

ProgressCallback = Callable[[int, int, dict[str, Any]], None]


@dataclass(frozen=True, kw_only=True)
class BatchOptions:
    """How to run a batch.

    Attributes:
        output: the report folder (created; an existing one must be an earlier report).
        settings: the per-scene options.
        workers: parallel workers (1: in this process).
        executor: "local" (process pool) or "dask".
        scheduler: Dask scheduler address, or None for a local Dask cluster.
        use_cache: read results from the cache (results are always written to it).
    """

    output: Path
    settings: JobSettings = field(default_factory=JobSettings)
    workers: int = 1
    executor: ExecutorName = "local"
    scheduler: str | None = None
    use_cache: bool = True


@dataclass(frozen=True)
class BatchResult:
    """What a batch wrote.

    Attributes:
        records: one record per scene (variant), in argument order (see scene_job.SceneOutcome).
        summary: the counts of :func:`cli.report.tables.summarise`.
        index: the report's ``index.html``.
    """

    records: tuple[dict[str, Any], ...]
    summary: dict[str, Any]
    index: Path


def expand_arguments(arguments: Sequence[str], *, output: Path | None = None
                     ) -> list[tuple[str, Path | None, str | None]]:
    """Resolve scene arguments into files.

    Args:
        arguments: scene files, folders, globs or built-in names.
        output: the report folder: the files the report wrote there are skipped by folders
            and globs; any other file inside it is refused as an input.

    Returns:
        ``(argument, file, error)`` per file found, in order and without repeats; ``file`` is
        None and ``error`` says why when an argument matched nothing.

    Raises:
        CliInputError: an input file lies inside the report folder.
    """
    found: list[tuple[str, Path | None, str | None]] = []
    seen: set[Path] = set()
    skip = None if output is None else Path(output).resolve()
    written = set() if output is None else owned_files(output)

    def ours(path: Path) -> bool:
        return path.resolve() in written

    def add(argument: str, path: Path) -> None:
        if skip is not None and path.resolve().is_relative_to(skip):
            raise CliInputError(str(path), f"lies inside the report folder {output}; move it "
                                "out or choose another folder (a report never reads its own "
                                "folder)")
        if path.resolve() not in seen:
            seen.add(path.resolve())
            found.append((argument, path, None))

    for argument in arguments:
        path = Path(argument)
        if path.is_dir():
            matches = sorted(p for p in path.rglob("*") if p.suffix.lower() in _SCENE_SUFFIXES
                             and p.is_file() and not ours(p))
            if not matches:
                found.append((argument, None, "folder has no .yaml, .yml or .json scene files"))
            for match in matches:
                add(argument, match)
        elif path.is_file():
            add(argument, path)
        elif _GLOB_CHARS.search(argument):
            matches = sorted(Path(p) for p in glob.glob(argument, recursive=True)
                             if Path(p).is_file() and not ours(Path(p)))
            if not matches:
                found.append((argument, None, "no file matches this pattern"))
            for match in matches:
                add(argument, match)
        else:
            try:
                add(argument, library_path(argument))
            except SceneError:
                found.append((argument, None, "file not found, and no built-in scene has "
                              "that name"))
    return found


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("._") or "scene"


def plan_jobs(arguments: Sequence[str], settings: JobSettings, *, output: Path | None = None
              ) -> tuple[list[SceneJob | SceneOutcome], list[str]]:
    """Load every scene (sweeps expanded) into jobs; unloadable inputs become failed outcomes.

    `output` is passed to :func:`expand_arguments`.

    Returns:
        (entries in argument order: a job, or the failed outcome of an input; their ids).
    """
    entries: list[SceneJob | SceneOutcome] = []
    ids: list[str] = []
    used: set[str] = set()

    def new_id(base: str) -> str:
        candidate, n = base, 2
        while candidate in used:
            candidate, n = f"{base}-{n}", n + 1
        used.add(candidate)
        ids.append(candidate)
        return candidate

    for argument, path, error in expand_arguments(arguments, output=output):
        if path is None:
            entries.append(failed_outcome(new_id(_slug(argument)), argument,
                                          f"{argument}: {error}"))
            continue
        try:
            variants = load_variants(path)
        except SceneError as exc:
            entries.append(failed_outcome(new_id(_slug(path.stem)), str(path), str(exc)))
            continue
        for variant in variants:
            suffix = f"--{variant.index + 1:03d}" if variant.parameters else ""
            entries.append(SceneJob(new_id(_slug(path.stem) + suffix), str(path),
                                    variant.parameters, variant.scene, settings))
    return entries, ids


def check_output_folder(output: Path) -> None:
    """Refuse a report folder that is a file, a folder that is not empty and not a report.

    Also a report whose own folders are symbolic links (see :mod:`cli.report.output_folder`).

    Raises:
        CliInputError: naming the folder and the problem.
    """
    check_report_folder(output)


_FIGURE_ORDER = ("polygon", "posture", "validation", "margins")


def _figure_rank(name: str) -> tuple[int, str]:
    stem = name.rsplit(".", 1)[0]
    return (_FIGURE_ORDER.index(stem) if stem in _FIGURE_ORDER else len(_FIGURE_ORDER), name)


def _write_figures(folder: ReportFolder, outcome: SceneOutcome) -> dict[str, str]:
    paths = {}
    for name, data in sorted(outcome.figures.items(), key=lambda item: _figure_rank(item[0])):
        relative = f"figures/{outcome.record['id']}-{name}"
        folder.write_bytes(relative, data)
        paths[name.rsplit(".", 1)[0]] = relative
    return paths


def _write_pages(folder: ReportFolder, records: list[dict[str, Any]]) -> Path:
    """Write the scene pages, the tables and the index (each atomically, after the figures)."""
    scene_pages = [f"scenes/{record['id']}.html" for record in records]
    folder.claim([*scene_pages, *PAGES])
    summary = summarise(records)
    output = folder.root
    write_results_csv(output / "results.csv", records)
    write_results_json(output / "results.json", records, version=_version())
    index = write_html_report(output, records, summary)
    figures = [path for record in records for path in record["figures"].values()]
    folder.remove_stale([*figures, *scene_pages], under=("figures", "scenes"))
    return index


def _from_cache(entries: Sequence[SceneJob | SceneOutcome], cache: ResultCache, *,
                use_cache: bool) -> tuple[dict[int, SceneOutcome], dict[int, str], list[int]]:
    """(outcomes known now: failed inputs and cache hits; cache key per job; jobs to run)."""
    fingerprint = code_fingerprint()
    outcomes: dict[int, SceneOutcome] = {}
    keys: dict[int, str] = {}
    to_run: list[int] = []
    for position, entry in enumerate(entries):
        if isinstance(entry, SceneOutcome):
            outcomes[position] = entry
            continue
        keys[position] = cache_key(scene_to_yaml(entry.scene), entry.settings,
                                   fingerprint=fingerprint)
        hit = cache.get(keys[position]) if use_cache else None
        if hit is not None:
            hit.record.update(id=entry.id, file=entry.file, cached=True)
            outcomes[position] = hit
        else:
            to_run.append(position)
    return outcomes, keys, to_run


def _run_jobs(jobs: Sequence[SceneJob], options: BatchOptions
              ) -> Iterator[tuple[int, SceneOutcome]]:
    """Yield (index into jobs, outcome) as the executor finishes them; a lost job fails."""
    executor = make_executor(options.executor, workers=min(options.workers, len(jobs)),
                             scheduler=options.scheduler)
    try:
        for index, result in executor.map_unordered(run_scene_job, jobs):
            job = jobs[index]
            if isinstance(result, BaseException):
                result = failed_outcome(job.id, job.file, f"worker lost: {result!r}",
                                        scene=job.scene.name, parameters=job.parameters)
            yield index, result
    except (KeyboardInterrupt, GeneratorExit):  # Ctrl-C, or the caller stopped early
        executor.abort()
        raise
    finally:
        executor.close()


def run_batch(arguments: Sequence[str], options: BatchOptions, *,
              on_progress: ProgressCallback | None = None) -> BatchResult:
    """Run the report over `arguments` and write it under ``options.output``.

    Writes the marker and manifest first (:mod:`cli.report.output_folder`), the cache
    ``.cache/`` as scenes finish, then ``figures/<id>-<name>``, ``scenes/<id>.html``,
    ``results.csv``, ``results.json`` and ``index.html`` last, each atomically, and only then
    deletes its own figures and pages of an earlier run that are no longer named. An
    interrupted run leaves the earlier report readable and its finished scenes in the cache: a
    rerun resumes from them.

    Args:
        arguments: scene files, folders, globs or built-in names.
        options: see :class:`BatchOptions`.
        on_progress: called as ``on_progress(done, total, record)`` after each scene.

    Raises:
        CliInputError: no arguments, an unusable output folder or executor.
    """
    if not arguments:
        raise CliInputError("SCENES", "give at least one scene file, folder, glob or name")
    output = Path(options.output)
    check_output_folder(output)
    check_executor_options(options.executor, workers=options.workers,
                           scheduler=options.scheduler)
    entries, _ = plan_jobs(arguments, options.settings, output=output)
    folder = ReportFolder.open(output, version=_version())
    cache = ResultCache(output / CACHE_DIRNAME, folder=folder)
    outcomes, keys, to_run = _from_cache(entries, cache, use_cache=options.use_cache)
    total, done = len(entries), 0
    for position in sorted(outcomes):
        done += 1
        if on_progress is not None:
            on_progress(done, total, outcomes[position].record)
    jobs = [entries[p] for p in to_run]
    with contextlib.closing(_run_jobs(jobs, options)) as finished:  # closing stops the workers
        for index, result in finished if jobs else ():
            position = to_run[index]
            if result.record["status"] == "ok" and not result.record["validation_error"]:
                cache.put(keys[position], result)
            outcomes[position] = result
            done += 1
            if on_progress is not None:
                on_progress(done, total, result.record)
    records = []
    for position in range(total):
        outcome = outcomes[position]
        outcome.record["figures"] = _write_figures(folder, outcome)
        records.append(outcome.record)
    index = _write_pages(folder, records)
    return BatchResult(tuple(records), summarise(records), index)
