"""`stancelab`, the command line (Typer + Rich): the app is :data:`cli.main.app`.

- ``cli.commands``: one module per command: ``check`` and ``polygon`` (both run
  :func:`scenes.evaluation.analyse`), ``convert`` (cddlib files), ``scenes``, ``schema``,
  ``validate`` (:func:`balance.validate.validate_scene`), ``report`` and ``web``;
- ``cli.report``: the batch report (jobs, executors, cache, HTML and tables);
- ``cli.figures``: the top-view polygon figure; ``cli.text_output`` / ``cli.json_output``: what
  ``check`` prints; ``cli.exit_codes``: 0 feasible/ok, 1 infeasible, 2 bad input, 101 a bug.

Nothing is imported here, so ``stancelab --help`` loads no solver.
"""
