"""One error hierarchy. The CLI maps user errors to exit code 2 and everything else to 1."""

import reprlib

_BRIEF = reprlib.Repr()
_BRIEF.maxlevel, _BRIEF.maxlist, _BRIEF.maxtuple, _BRIEF.maxdict, _BRIEF.maxset = 2, 4, 4, 4, 4
_BRIEF.maxstring, _BRIEF.maxlong, _BRIEF.maxother = 60, 40, 60


def brief(value, limit: int = 80) -> str:
    """repr(value) cut to about `limit` characters, without building the whole repr first.

    Error messages format user values through this: a nested value from a YAML alias bomb has a
    repr of gigabytes."""
    if isinstance(value, str):
        text = repr(value[:limit])
    else:
        try:
            text = _BRIEF.repr(value)
        except ValueError:  # an int beyond Python's 4300-digit repr limit
            text = "<a very large number>"
    text = text.replace("\n", " ")
    return text if len(text) <= limit else text[:limit - 3] + "..."


def brief_key(key, limit: int = 60) -> str:
    """A mapping key for a message: a string as it is (cut to `limit`), anything else via brief."""
    if isinstance(key, str):
        return key if len(key) <= limit else key[:limit - 3] + "..."
    return brief(key, limit)


class CosimError(Exception):
    """Base of every error cosim raises on purpose."""

    exit_code = 1


class UserError(CosimError):
    """Bad input from the user: the CLI prints one line and exits 2."""

    exit_code = 2


class ScenarioError(UserError):
    """A scenario or suite file is malformed, has unknown keys or impossible values."""


class NetworkError(UserError):
    """A network name or file cannot be resolved or is not a SUMO network."""


class RouteError(UserError):
    """A requested route does not exist on the network."""


class OutputError(UserError):
    """The output path cannot be used: it is not a previous result to replace, or cannot be written."""


class SumoError(CosimError):
    """SUMO failed while running (not caused by user input)."""


class ScoringError(CosimError):
    """The episode ran but its metrics could not be computed; the per-step log is kept."""


class SolverError(CosimError):
    """An optimisation solver failed in a way that cannot be recovered."""


class RenderError(CosimError):
    """OpenGL rendering is unavailable or failed."""


class DependencyMissing(UserError):
    """An optional dependency is not installed; the message names the pip extra."""

    def __init__(self, package: str, extra: str, purpose: str = ""):
        why = f" (needed for {purpose})" if purpose else ""
        super().__init__(f"{package} is not installed{why}; install it with: pip install 'cosim[{extra}]'")
        self.package = package
        self.extra = extra


class FieldError(ScenarioError):
    """A value is invalid; `field` is relative to the config object that raised it.

    The loader prefixes the dotted path of that object, so users read e.g. `ego.paper.length_m: ...`.
    """

    def __init__(self, field: str, message: str):
        super().__init__(f"{field}: {message}")
        self.field = field
        self.detail = message
