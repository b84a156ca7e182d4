"""The exceptions of vgas, one per kind of failure (the CLI's exit codes, docs/errors.md).

InputError     bad input: a scene value, a --set, a level name, a file that is not a vgas file.
               Names the file (or "--set", "<dict>", "<string>"), the key, the line and the allowed
               range, in the words of the CLI's `vgas: error: ...` (its exit 2).
RuntimeFailure a run or a write that could not finish (no convergence, a broken invariant, a full
               disk): the CLI's `vgas: failed: ...` (its exit 1).
Interrupted    Ctrl-C (or SIGTERM) stopped a run, scan or comparison; `.result` holds what was
               measured until then, flagged incomplete.
"""


class VgasError(Exception):
    """Any failure vgas reports (InputError or RuntimeFailure)."""


class InputError(VgasError, ValueError):
    """Bad input, named as the CLI names it (file, key, line, problem)."""

    file = ""
    key = ""
    line = 0
    problem = ""


class RuntimeFailure(VgasError, RuntimeError):
    """A run or a write that could not finish."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM stopped the call; `result` is the partial result (flagged incomplete)."""

    def __init__(self, result, message):
        super().__init__(message)
        self.result = result


def input_error(file, key, problem):
    """An InputError worded as core/scene/errors.cpp words one ("FILE: KEY: PROBLEM")."""
    error = InputError(f"{file}: {key}: {problem}" if key else f"{file}: {problem}")
    error.file, error.key, error.problem = file, key, problem
    return error
