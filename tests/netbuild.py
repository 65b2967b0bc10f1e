"""Tiny networks built with the real netconvert, shared by the tests."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import sumo

NETCONVERT = Path(sumo.SUMO_HOME) / "bin" / "netconvert"


def build_net(directory: Path, name: str, nodes: str, edges: str, keep_offsets: bool = True) -> Path:
    """Write plain-XML nodes/edges and run netconvert; coordinates are kept as given unless
    keep_offsets is False (then netconvert shifts the network to start at the origin)."""
    nod, edg, out = directory / f"{name}.nod.xml", directory / f"{name}.edg.xml", directory / f"{name}.net.xml"
    nod.write_text(f"<nodes>{nodes}</nodes>")
    edg.write_text(f"<edges>{edges}</edges>")
    subprocess.run([str(NETCONVERT), "--node-files", str(nod), "--edge-files", str(edg), "-o", str(out),
                    *(["--offset.disable-normalization"] if keep_offsets else []), "--no-turnarounds", "--no-warnings"],
                   check=True, capture_output=True, env={**os.environ, "SUMO_HOME": sumo.SUMO_HOME})
    return out
