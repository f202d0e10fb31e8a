"""`stancelab report`: batch analysis of many scenes into a static HTML report.

The pieces, one job each: :mod:`cli.report.sweeps` (scene files with a ``sweep:`` key into
variants), :mod:`cli.report.batch` (inputs -> jobs -> results, failures isolated),
:mod:`cli.report.scene_job` (what a worker does for one scene), :mod:`cli.report.cache`,
:mod:`cli.report.executors` (process pool or Dask), :mod:`cli.report.tables` (results.json and
results.csv) and :mod:`cli.report.html_report` (index and per-scene pages).
"""

from cli.report.batch import BatchOptions, BatchResult, run_batch
from cli.report.scene_job import JobSettings

__all__ = ["BatchOptions", "BatchResult", "JobSettings", "run_batch"]
