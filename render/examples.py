"""The two example images of docs/rendering.md (reproducible: `python -m render.examples docs/images`)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

from cosim.world import VehicleState, WorldSnapshot


def _ring_car(vid: str, angle: float, radius: float = 22.0, colour=(200, 200, 200)) -> VehicleState:
    """A car circulating counter-clockwise on the built-in roundabout (centre 250, 250)."""
    return VehicleState(vid, 250 + radius * math.cos(angle), 250 + radius * math.sin(angle), angle + math.pi / 2,
                        6.0, 4.4, 1.8, color=colour)


def roundabout_snapshot() -> WorldSnapshot:
    """The ego approaching the roundabout from the south behind the target entering it."""
    ego = VehicleState("ego", 251.6, 207.0, math.pi / 2, 6.0, 4.5, 1.8, role="ego")
    # the target is turning right into the ring, braking for the car coming round
    target = VehicleState("target", 252.6, 223.5, math.pi / 2 - 0.35, 4.0, 4.5, 1.8, role="target", braking=True)
    others = (_ring_car("ring1", math.radians(-15.0), colour=(40, 90, 200)),
              _ring_car("ring2", math.radians(130.0), colour=(235, 235, 235)),
              VehicleState("out", 248.4, 170.0, -math.pi / 2, 8.0, 4.3, 1.7, color=(40, 40, 40)))
    return WorldSnapshot(0, 0.0, ego, target, others)


def write_example_images(out_dir: Path) -> list[Path]:
    import cv2

    from cosim.scenario import CameraConfig

    from .bench import drive_along_lanes, resolve_net_path
    from .session import RenderSession

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    camera = CameraConfig()
    written = []
    shots = [("roundabout", roundabout_snapshot(), "first_person_roundabout.png")]
    a10kw = drive_along_lanes(resolve_net_path("sumo:A10KW"), 80, step_m=2.0, gap_m=14.0)
    shots.append(("sumo:A10KW", a10kw[60], "first_person_a10kw.png"))
    for network, snapshot, name in shots:
        with RenderSession(resolve_net_path(network), camera, seed=0) as session:
            frame = session.render(snapshot)
        path = out_dir / name
        ok, data = cv2.imencode(".png", frame.rgb[..., ::-1], [cv2.IMWRITE_PNG_COMPRESSION, 9])
        if not ok:
            raise OSError(f"PNG encoding failed for {path}")
        path.write_bytes(data.tobytes())
        written.append(path)
    return written


if __name__ == "__main__":
    for p in write_example_images(Path(sys.argv[1] if len(sys.argv) > 1 else "docs/images")):
        print(p, p.stat().st_size // 1024, "KB")
