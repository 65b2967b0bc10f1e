"""Build the built-in SUMO networks from their plain-XML sources with netconvert.

    python networks/build.py                      # all built-ins, next to their sources
    python networks/build.py town grid            # only these
    python networks/build.py --out-dir /tmp/nets  # write <out>/<name>/<name>.net.xml instead

Each network folder holds <name>.nod.xml and <name>.edg.xml, optionally <name>.con.xml
(connections) and <name>.tll.xml (traffic-light programs); all share ../common.typ.xml.
netconvert's header comment (timestamp and the absolute paths it was called with) is replaced by
a fixed one, so a rebuild with the same SUMO version reproduces the committed file byte for byte.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
TYPES_FILE = HERE / "common.typ.xml"

# Options shared by every built-in; listed in the header of each .net.xml.
NETCONVERT_OPTIONS = (
    "--no-internal-links", "false",     # junction internal lanes: vehicles drive through junctions
    "--roundabouts.guess", "false",     # roundabouts are declared explicitly in the .edg.xml
    "--no-turnarounds", "true",         # no U-turns: random routes must continue, not turn back
    "--junctions.corner-detail", "5",   # rounded junction corners
    "--tls.default-type", "static",
    "--lefthand", "false",
    "--precision", "2",
)

_HEADER = re.compile(r"<!-- generated on .*?-->\n", re.DOTALL)


class BuildError(RuntimeError):
    pass


def builtin_names() -> list[str]:
    """Folders of networks/ that hold <name>.nod.xml."""
    return sorted(p.parent.name for p in HERE.glob("*/*.nod.xml") if p.stem.removesuffix(".nod") == p.parent.name)


def netconvert_binary() -> Path:
    import sumo  # the eclipse-sumo wheel; found by import, not through $SUMO_HOME

    binary = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
    if not binary.exists():
        raise BuildError(f"netconvert not found at {binary}")
    return binary


def netconvert_version(binary: Path) -> str:
    out = subprocess.run([str(binary), "--version"], capture_output=True, text=True, check=True).stdout
    return out.splitlines()[0].strip()


def _options_for_comment() -> str:
    # "--" is not allowed inside an XML comment, so options are written as name=value.
    pairs = zip(NETCONVERT_OPTIONS[0::2], NETCONVERT_OPTIONS[1::2])
    return " ".join(f"{opt.removeprefix('--')}={value}" for opt, value in pairs)


def _inputs(src: Path, name: str) -> list[str]:
    args = ["--node-files", f"{name}.nod.xml", "--edge-files", f"{name}.edg.xml",
            "--type-files", os.path.relpath(TYPES_FILE, src)]
    if (src / f"{name}.con.xml").exists():
        args += ["--connection-files", f"{name}.con.xml"]
    if (src / f"{name}.tll.xml").exists():
        args += ["--tllogic-files", f"{name}.tll.xml"]
    return args


def build_network(name: str, out_dir: Path | None = None) -> Path:
    """Run netconvert for one built-in; returns the written .net.xml path."""
    src = HERE / name
    if not (src / f"{name}.nod.xml").exists() or not (src / f"{name}.edg.xml").exists():
        raise BuildError(f"unknown network {name!r}: no {name}.nod.xml/.edg.xml in {src}; "
                         f"known: {', '.join(builtin_names())}")
    dest_dir = (out_dir / name) if out_dir is not None else src
    dest_dir.mkdir(parents=True, exist_ok=True)
    dest = dest_dir / f"{name}.net.xml"
    binary = netconvert_binary()
    import sumo

    inputs = _inputs(src, name)
    # SUMO_HOME only for the child, so netconvert can validate the sources against its schemas.
    env = dict(os.environ, SUMO_HOME=str(sumo.SUMO_HOME))
    fd, tmp_name = tempfile.mkstemp(prefix=f".{name}.", suffix=".net.xml", dir=dest_dir)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        proc = subprocess.run([str(binary), *inputs, "--output-file", str(tmp), *NETCONVERT_OPTIONS],
                              cwd=src, env=env, capture_output=True, text=True)
        if proc.returncode != 0:
            raise BuildError(f"netconvert failed for {name} (exit {proc.returncode}):\n{proc.stderr.strip()}")
        for line in proc.stderr.splitlines():
            if line.strip():
                print(f"{name}: {line}", file=sys.stderr)
        text = tmp.read_text(encoding="utf-8")
        header = (f"<!-- Built by networks/build.py with {netconvert_version(binary)}\n"
                  f"     inputs: {' '.join(inputs[1::2])}\n"
                  f"     options: {_options_for_comment()} -->\n")
        text, n = _HEADER.subn(lambda _m: header, text, count=1)
        if n != 1:
            raise BuildError(f"netconvert output for {name} has no header comment to replace")
        tmp.write_text(text, encoding="utf-8")
        tmp.chmod(0o644)  # mkstemp creates 0600; the result is an ordinary repository file
        tmp.replace(dest)
    finally:
        tmp.unlink(missing_ok=True)
    return dest


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Build the built-in SUMO networks with netconvert.")
    parser.add_argument("names", nargs="*", help=f"networks to build (default: all of {', '.join(builtin_names())})")
    parser.add_argument("--out-dir", type=Path, default=None,
                        help="write <out-dir>/<name>/<name>.net.xml instead of next to the sources")
    args = parser.parse_args(argv)
    names = args.names or builtin_names()
    try:
        for name in names:
            path = build_network(name, args.out_dir.resolve() if args.out_dir else None)
            print(f"built {name}: {path}")
    except BuildError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
