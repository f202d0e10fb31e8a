"""The `stancelab` command: a Typer app with one thin module per command.

Each command module imports only typer and the standard library at the top and the rest inside
its function, so ``stancelab --help`` loads no numpy and each command loads only what it runs.

Errors are handled here and only here: a :class:`~feasibility.exceptions.StancelabError` (bad
input, IO, a numerical failure we detect) and a usage error print one line on stderr and exit 2;
Ctrl-C prints
one line and exits 130; anything else is a bug in stancelab and exits 101 with its traceback.
"""

from __future__ import annotations

import sys
import traceback
from typing import Any

import typer
from typer._click.exceptions import NoArgsIsHelpError, UsageError
from typer.core import TyperGroup
from typer.exceptions import TyperException

from cli.commands import check, convert, polygon, report, scenes, schema, validate, web
from cli.exit_codes import ExitCode
from feasibility.exceptions import StancelabError

__all__ = ["app", "main"]


def _print_error(message: str) -> None:
    """:func:`cli.console.print_error`, imported when an error is printed (Rich is not light)."""
    from cli.console import print_error

    print_error(message)


def _usage_error(exc: TyperException) -> typer.Exit:
    """Print a usage error (unknown option, missing argument) as one line; the exit to raise."""
    context = getattr(exc, "ctx", None)
    where = context.command_path if context is not None else "stancelab"
    _print_error(f"{where}: {exc.format_message().rstrip('.')} (see '{where} -h')")
    return typer.Exit(getattr(exc, "exit_code", int(ExitCode.BAD_INPUT)))


def _exit_code_of(exc: StancelabError) -> ExitCode:
    """UNREACHABLE for a posture the robot cannot take (valid input), BAD_INPUT otherwise.

    ``balance`` is imported only by the commands that simulate, so an error raised before it
    was imported cannot be balance's ``PostureUnreachable``.
    """
    balance_exceptions = sys.modules.get("balance.exceptions")
    if balance_exceptions is not None and isinstance(exc, balance_exceptions.PostureUnreachable):
        return ExitCode.UNREACHABLE
    return ExitCode.BAD_INPUT


class _StancelabGroup(TyperGroup):
    """Command group that turns our exceptions into exit codes (the single handler)."""

    def make_context(self, info_name: Any, args: Any, parent: Any = None, **extra: Any) -> Any:
        """Parse the top-level arguments; a usage error is one line (exit 2)."""
        try:
            return super().make_context(info_name, args, parent=parent, **extra)
        except NoArgsIsHelpError:
            raise
        except UsageError as exc:
            raise _usage_error(exc) from None

    def invoke(self, ctx: Any) -> Any:
        try:
            return super().invoke(ctx)
        except NoArgsIsHelpError:
            raise
        except UsageError as exc:  # a command's unknown option, missing or bad argument
            raise _usage_error(exc) from None
        except StancelabError as exc:
            _print_error(str(exc))
            raise typer.Exit(int(_exit_code_of(exc))) from None
        except KeyboardInterrupt as exc:  # Ctrl-C; Interrupted says what was kept
            _print_error(str(exc) or "interrupted")
            raise typer.Exit(int(ExitCode.INTERRUPTED)) from None
        except (typer.Exit, typer.Abort, TyperException):  # exits and usage errors (exit 2)
            raise
        except Exception as exc:  # a bug: keep the traceback, distinct exit code
            traceback.print_exc(file=sys.stderr)
            _print_error(f"internal error ({type(exc).__name__}); this is a bug in stancelab")
            raise typer.Exit(int(ExitCode.INTERNAL)) from None


app = typer.Typer(
    name="stancelab",
    cls=_StancelabGroup,
    help="Contact feasibility of multi-contact humanoid stances: support polygons, contact "
    "wrench cones and cddlib conversions, validated in MuJoCo by the thesis's balancing "
    "controllers.\n\nExit status: 0 feasible/ok, 1 infeasible (or validation failed), "
    "2 bad input, 3 posture unreachable, 101 internal error, 130 interrupted (Ctrl-C).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)
app.command("check")(check.check)
app.command("polygon")(polygon.polygon)
app.command("convert")(convert.convert)
app.command("schema")(schema.schema)
app.command("scenes")(scenes.scenes)
app.command("web")(web.web)
app.command("validate")(validate.validate)
app.command("report")(report.report)


def main() -> None:
    """Run the app (``python -m cli.main``)."""
    app()


if __name__ == "__main__":
    main()
