"""The ego's cameras: SUMO networks and traffic drawn with pyrender, headless, on a CPU or GPU.

Importing `render` (or any of its modules) starts no OpenGL: the platform is chosen and pyrender
imported the first time a RenderSession is created (see render.gl).

    from render.session import RenderSession   # cameras over a network
    from render.video import EpisodeVideo       # first-person + map MP4
    from render.io import write_frame_images    # PNG / depth .npy of one frame
    from render.camera import crop_resize       # the paper's 600x350 -> 128x128 network input
    from render.bench import bench_render       # ms per frame
"""

from __future__ import annotations

import importlib

_LAZY = {
    "RenderSession": "render.session",
    "Frame": "render.frame",
    "EpisodeVideo": "render.video",
    "write_frame_images": "render.io",
    "crop_resize": "render.camera",
    "Intrinsics": "render.camera",
    "bench_render": "render.bench",
}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'render' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
