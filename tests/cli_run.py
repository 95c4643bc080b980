"""Run the ``softgrasp`` command line in-process, for the command-line tests."""

from softgrasp.cli import main


def run(capsys, *argv):
    """``(exit status, stdout, stderr)`` of ``softgrasp argv...``."""
    try:
        code = main(list(argv))
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err
