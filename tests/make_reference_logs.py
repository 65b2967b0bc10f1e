"""Regenerate tests/data/reference_logs.json: sha256 of log.npz and summary.json for every shipped
scenario at its own duration. Run it only for a deliberate change of behaviour, in its own commit
that says why:  python tests/make_reference_logs.py"""

import hashlib
import json
import tempfile
from pathlib import Path

import cosim

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "tests" / "data" / "reference_logs.json"


def machine() -> str:
    """What the logs' last bits depend on: the CPU (its SIMD paths in BLAS, the solver and torch) and
    the numeric libraries. Logs are byte-identical for a seed on one such machine, not across them."""
    import platform

    import numpy
    import torch

    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.machine()} {model or platform.processor()} numpy {numpy.__version__} torch {torch.__version__}"


def digests(path: Path) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        cosim.run(cosim.load_scenario(path), Path(tmp) / "o")
        log = (Path(tmp) / "o" / "log.npz").read_bytes()
        summary = json.loads((Path(tmp) / "o" / "summary.json").read_text())
    summary.pop("network_path", None)  # an absolute path: differs between clones
    return {"log_sha256": hashlib.sha256(log).hexdigest(),
            "summary_sha256": hashlib.sha256(json.dumps(summary, sort_keys=True).encode()).hexdigest()}


def main() -> None:
    about = json.loads(OUT.read_text())["_about"] if OUT.exists() else ""
    out = {"_about": about, "_machine": machine()}
    for path in sorted((REPO / "scenarios").glob("*.yaml")):
        out[path.name] = digests(path)
        print(path.name, out[path.name]["log_sha256"][:12], flush=True)
    tmp = OUT.with_suffix(".tmp")
    tmp.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    tmp.replace(OUT)


if __name__ == "__main__":
    main()
