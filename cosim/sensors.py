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
        wanted = tuple(dict.fromkeys((*config.views, *extra_views)))
        self.names = tuple(n for v in wanted for n in (v, f"{v}_depth"))
        self.policy_from_main = config.policy_from_main and "policy" in wanted
        if self.policy_from_main:  # render main, crop and area-resize it: the training images' look
            wanted = tuple(dict.fromkeys("main" if v == "policy" else v for v in wanted))
        self.views = wanted
        self._keep_main = "main" in config.views or "main" in extra_views
        self.session = RenderSession(net_path, config, seed)
        self.last_frames: dict = {}  # view -> cosim.render.frame.Frame of the last capture

    def capture(self, world: WorldSnapshot) -> Mapping[str, np.ndarray]:
        self.last_frames = self.session.render_rig(world, self.views)
        data: dict[str, np.ndarray] = {}
        for view, frame in self.last_frames.items():
            data[view] = frame.rgb
            data[f"{view}_depth"] = frame.depth
        if self.policy_from_main:
            from .render.camera import crop_resize

            cfg = self.config
            size = (cfg.policy_width_px, cfg.policy_height_px)
            data["policy"] = crop_resize(data["main"], *cfg.policy_crop_px, size_px=size)
            data["policy_depth"] = crop_resize(data["main_depth"], *cfg.policy_crop_px, size_px=size)
            if not self._keep_main:
                del data["main"], data["main_depth"]
        return data

    def close(self) -> None:
        self.session.close()


def make_camera(config, context: BuildContext) -> CameraSensor:
    """Registry factory for `sensors.camera` (built when it is enabled or a video is asked for)."""
    return CameraSensor(config, context.net_path, context.seed, extra_views=("main",) if context.video else ())
