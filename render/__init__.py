"""The ego's cameras: SUMO networks and traffic drawn with pyrender, headless, on a CPU or GPU.

Importing `cosim.render` (or any of its modules) starts no OpenGL: the platform is chosen and pyrender
imported the first time a RenderSession is created (see render.gl).

    from cosim.render.session import RenderSession   # cameras over a network
    from cosim.render.video import EpisodeVideo       # first-person + map MP4
    from cosim.render.io import write_frame_images    # PNG / depth .npy of one frame
    from cosim.render.camera import crop_resize       # the paper's 600x350 -> 128x128 network input
    from cosim.render.bench import bench_render       # ms per frame
"""

from __future__ import annotations

import importlib

_LAZY = {
    "RenderSession": "cosim.render.session",
    "Frame": "cosim.render.frame",
    "EpisodeVideo": "cosim.render.video",
    "write_frame_images": "cosim.render.io",
    "crop_resize": "cosim.render.camera",
    "Intrinsics": "cosim.render.camera",
    "bench_render": "cosim.render.bench",
}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'cosim.render' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
