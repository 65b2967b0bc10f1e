"""One error hierarchy. The CLI maps user errors to exit code 2 and everything else to 1."""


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
