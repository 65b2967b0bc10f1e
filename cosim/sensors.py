"""Sensors in the loop: the ego cameras (render/, imported lazily when a scenario asks for them)."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .interfaces import BuildContext, Sensor
from .world import WorldSnapshot


class CameraSensor(Sensor):
    """Renders the scenario's camera views each step: `<view>` RGB (uint8 H×W×3) and `<view>_depth`.

    Only the views listed in `sensors.camera.views` are rendered (plus `main` when a video is
    written, which needs it)."""

    def __init__(self, config, net_path, seed: int, extra_views: Sequence[str] = ()):
        from .render.session import RenderSession

        self.config = config
        self.views = tuple(dict.fromkeys((*config.views, *extra_views)))
        self.names = tuple(n for v in self.views for n in (v, f"{v}_depth"))
        self.session = RenderSession(net_path, config, seed)
        self.last_frames: dict = {}  # view -> cosim.render.frame.Frame of the last capture

    def capture(self, world: WorldSnapshot) -> Mapping[str, np.ndarray]:
        self.last_frames = self.session.render_rig(world, self.views)
        data: dict[str, np.ndarray] = {}
        for view, frame in self.last_frames.items():
            data[view] = frame.rgb
            data[f"{view}_depth"] = frame.depth
        return data

    def close(self) -> None:
        self.session.close()


def make_camera(config, context: BuildContext) -> CameraSensor:
    """Registry factory for `sensors.camera` (built when it is enabled or a video is asked for)."""
    return CameraSensor(config, context.net_path, context.seed, extra_views=("main",) if context.video else ())
