"""The click command group and its entry point (the exit codes and the guard it shares are in cli.run).

``stabcheck FILE...`` is ``stabcheck check FILE...``; other subcommands stand beside it, and a first
argument that names one is that subcommand (a file of that name is written ``./NAME``; docs/output.md §9).
cli.plain runs the plain form without click and hands everything else to ``main`` here.
"""

from __future__ import annotations

import sys

import click

from stabcheck import __version__
from stabcheck.cli.run import EXIT_INTERRUPTED, EXIT_PIPE, EXIT_USAGE, echo, quiet_pipe

CHECK_EXAMPLES = """\b
Examples:
  stabcheck aircraft/boeing-747-cruise.yaml
  stabcheck --format json aircraft/ | jq '.files[].passed'
  stabcheck --nondimensional aircraft/navion.yaml
  stabcheck --profile mil-f-8785c --class I --category B aircraft/navion.yaml
  stabcheck --format csv -o envelope.csv aircraft/navion-envelope.yaml
  stabcheck --worst-case aircraft/navion-uncertain.yaml

\b
Exit status: 0 every check passed, 1 a check failed,
2 a file could not be checked (or usage error), 3 internal error.
"""


class DefaultGroup(click.Group):
    """A group whose first argument, when it names no subcommand, belongs to ``check``."""

    default_command = "check"

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        group_options = {"--help", "-h", "--version"}
        if not args or (args[0] not in self.commands and args[0] not in group_options):
            args = [self.default_command, *args]
        return super().parse_args(ctx, args)


@click.group(
    "stabcheck", cls=DefaultGroup, epilog=CHECK_EXAMPLES, context_settings={"help_option_names": ["-h", "--help"]}
)
@click.version_option(__version__, prog_name="stabcheck")
def main_group() -> None:
    """Check aircraft files' dynamic modes against handling-qualities rules.

    `stabcheck FILE...` checks files, the same as `stabcheck check FILE...`
    (`stabcheck check --help` lists its options).
    """


def main() -> None:
    """The console script: click's own errors are usage errors (2), Ctrl-C is 130, a closed pipe 141."""
    try:
        main_group.main(prog_name="stabcheck", standalone_mode=False)
    except click.exceptions.Exit as exc:
        sys.exit(exc.exit_code)
    except click.ClickException as exc:
        exc.show()
        sys.exit(EXIT_USAGE)
    except (click.Abort, KeyboardInterrupt):
        echo("stabcheck: interrupted", err=True)
        sys.exit(EXIT_INTERRUPTED)
    except BrokenPipeError:
        quiet_pipe()
        sys.exit(EXIT_PIPE)
