"""OpenGL backend selection and the one offscreen renderer of a process.

Nothing here touches OpenGL at import time. `load_pyrender()` picks a headless platform the first
time it is called, before PyOpenGL is imported, because PyOpenGL fixes its platform on first import:

1. `PYOPENGL_PLATFORM` set by the user: respected as is.
2. EGL (GPU when a vendor driver is installed, Mesa llvmpipe otherwise), if libEGL loads and a
   display initialises; probed with ctypes, which does not bind PyOpenGL.
3. OSMesa, if libOSMesa loads.
4. Otherwise `RenderError` naming the packages to install.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
import threading
from typing import Optional

import numpy as np

from cosim.errors import RenderError

_INSTALL_HINT = (
    "install an OpenGL driver, e.g. `apt-get install libegl1 libgl1-mesa-dri` (EGL, preferred) "
    "or `apt-get install libosmesa6` and set PYOPENGL_PLATFORM=osmesa"
)

_lock = threading.RLock()
_pyrender = None
_platform: Optional[str] = None


def _load_library(names: tuple[str, ...]):
    for name in names:
        try:
            return ctypes.CDLL(name)
        except OSError:
            continue
    found = ctypes.util.find_library(names[0].split(".")[0].removeprefix("lib"))
    if found:
        try:
            return ctypes.CDLL(found)
        except OSError:
            return None
    return None


def egl_display_works() -> bool:
    """Can libEGL initialise a display (device platform, else default)? Leaves PyOpenGL unbound."""
    lib = _load_library(("libEGL.so.1", "libEGL.so"))
    if lib is None:
        return False
    try:
        get_proc = lib.eglGetProcAddress
        get_proc.restype = ctypes.c_void_p
        get_proc.argtypes = [ctypes.c_char_p]
        initialise = lib.eglInitialize
        initialise.restype = ctypes.c_uint
        initialise.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_int)]
        terminate = lib.eglTerminate
        terminate.argtypes = [ctypes.c_void_p]
        major, minor = ctypes.c_int(), ctypes.c_int()

        # pyrender opens device 0 via EGL_EXT_platform_device: probe the same path.
        query_addr = get_proc(b"eglQueryDevicesEXT")
        platform_addr = get_proc(b"eglGetPlatformDisplayEXT")
        if query_addr and platform_addr:
            query = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                                     ctypes.POINTER(ctypes.c_int))(query_addr)
            get_display = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p,
                                           ctypes.c_void_p)(platform_addr)
            count = ctypes.c_int(0)
            devices = (ctypes.c_void_p * 16)()
            if query(16, devices, ctypes.byref(count)) and count.value > 0:
                device_id = int(os.environ.get("EGL_DEVICE_ID", "0"))
                if device_id >= count.value:
                    return False
                display = get_display(0x313F, devices[device_id], None)  # EGL_PLATFORM_DEVICE_EXT
                if display and initialise(display, ctypes.byref(major), ctypes.byref(minor)):
                    terminate(display)
                    return True
                return False
        get_default = lib.eglGetDisplay
        get_default.restype = ctypes.c_void_p
        get_default.argtypes = [ctypes.c_void_p]
        display = get_default(None)
        if display and initialise(display, ctypes.byref(major), ctypes.byref(minor)):
            terminate(display)
            return True
    except (AttributeError, OSError):
        return False
    return False


def osmesa_available() -> bool:
    return _load_library(("libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so")) is not None


def select_platform() -> str:
    """The PyOpenGL platform this process will use ('egl' or 'osmesa'); sets PYOPENGL_PLATFORM."""
    chosen = os.environ.get("PYOPENGL_PLATFORM")
    if chosen:
        return chosen
    if "OpenGL" in sys.modules:
        # PyOpenGL is already bound to a platform we cannot change; EGL is its headless default.
        os.environ["PYOPENGL_PLATFORM"] = "egl"
        return "egl"
    if egl_display_works():
        chosen = "egl"
    elif osmesa_available():
        chosen = "osmesa"
    else:
        raise RenderError(f"no headless OpenGL found (EGL and OSMesa both missing); {_INSTALL_HINT}")
    os.environ.setdefault("PYOPENGL_PLATFORM", chosen)
    return os.environ["PYOPENGL_PLATFORM"]


def load_pyrender():
    """Import pyrender on a headless platform (once per process) and return the module."""
    global _pyrender, _platform
    with _lock:
        if _pyrender is not None:
            return _pyrender
        # Mesa's llvmpipe rasterises with one thread per core by default; on a small machine shared
        # with SUMO, the MPC and other episodes, one thread is faster for 128 px frames and far
        # steadier for 1200 px ones (docs/rendering.md). Set LP_NUM_THREADS to override.
        os.environ.setdefault("LP_NUM_THREADS", "1")
        _platform = select_platform()
        if not hasattr(np, "infty"):  # removed in numpy 2; pyrender's Mesh.bounds still uses it
            np.infty = np.inf
        try:
            import pyrender
        except Exception as exc:  # ImportError, or PyOpenGL failing to bind its platform
            raise RenderError(f"cannot import pyrender on PYOPENGL_PLATFORM={_platform}: {exc}; "
                              f"{_INSTALL_HINT}") from exc
        _pyrender = pyrender
        return pyrender


def platform_name() -> Optional[str]:
    return _platform


class _Framebuffer:
    __slots__ = ("fbo", "renderbuffers")

    def __init__(self, fbo, renderbuffers):
        self.fbo, self.renderbuffers = fbo, renderbuffers


_VERTEX_SHADER = """#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color_0;
uniform mat4 M;
uniform mat4 VP;
uniform vec2 cam_xy;
uniform float radial_far;
flat out vec4 color;
void main() {
    vec4 world = M * vec4(position, 1.0);
    gl_Position = VP * world;
    // the draw distance is a radius on the ground, like the tile culling: nothing beyond it shows
    gl_ClipDistance[0] = radial_far - length(world.xy - cam_xy);
    color = color_0;
}
"""

# Attachment 1 receives the metric z-depth directly: 1 / gl_FragCoord.w is the clip-space w,
# i.e. the distance along the optical axis, in float32 (no 24-bit depth decoding on the CPU).
_FRAGMENT_SHADER = """#version 330 core
flat in vec4 color;
layout(location = 0) out vec4 frag_color;
layout(location = 1) out float z_depth;
void main() {
    frag_color = color;
    z_depth = 1.0 / gl_FragCoord.w;
}
"""

_FLIP_Y = np.diag([1.0, -1.0, 1.0, 1.0])


def _fast_renderer_class():
    """A pyrender Renderer specialised for cosim's unlit, vertex-coloured, opaque scenes.

    Differences from pyrender's:
    - no 4x MSAA (pyrender always renders 4 samples and resolves: 4x the fragment work on a CPU
      rasteriser, and blended depth at edges); one framebuffer per image size, kept;
    - one tiny shader for every primitive, bound once per frame (pyrender's flat shader inverts a
      4x4 matrix per vertex and its pass sets ~15 uniforms and states per primitive);
    - metric z-depth written by the shader into a float attachment, cleared to +inf where nothing
      is hit (pyrender reads the 24-bit depth buffer, decodes it on the CPU and writes 0 there);
    - the image is rendered upside down (flipped projection, clockwise front faces) so that
      glReadPixels returns rows top first: no flip copies;
    - uploads tracked per scene, so several sessions can share this one context.
    """
    pyrender = load_pyrender()
    from OpenGL import GL

    class FastRenderer(pyrender.Renderer):
        def _configure_main_framebuffer(self):
            cache = self.__dict__.setdefault("_cosim_fbos", {})
            size = (self.viewport_width, self.viewport_height)
            fb = cache.get(size)
            if fb is None:
                color_rb, zdepth_rb, depth_rb = GL.glGenRenderbuffers(3)
                fbo = GL.glGenFramebuffers(1)
                GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, fbo)
                for rb, fmt, attachment in ((color_rb, GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                                            (zdepth_rb, GL.GL_R32F, GL.GL_COLOR_ATTACHMENT1),
                                            (depth_rb, GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_ATTACHMENT)):
                    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
                    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, fmt, *size)
                    GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, rb)
                GL.glDrawBuffers(2, [GL.GL_COLOR_ATTACHMENT0, GL.GL_COLOR_ATTACHMENT1])
                status = GL.glCheckFramebufferStatus(GL.GL_DRAW_FRAMEBUFFER)
                if status != GL.GL_FRAMEBUFFER_COMPLETE:
                    raise RenderError(f"offscreen framebuffer {size} incomplete (status {status:#x})")
                fb = cache[size] = _Framebuffer(fbo, (color_rb, zdepth_rb, depth_rb))
            # pyrender binds _main_fb_ms for drawing: point both names at the single-sample buffer
            self._main_fb = self._main_fb_ms = fb.fbo
            self._main_cb = self._main_cb_ms = fb.renderbuffers[0]
            self._main_db = self._main_db_ms = fb.renderbuffers[2]
            self._main_fb_dims = size

        def _delete_main_framebuffer(self):
            for fb in self.__dict__.pop("_cosim_fbos", {}).values():
                GL.glDeleteFramebuffers(1, [fb.fbo])
                GL.glDeleteRenderbuffers(len(fb.renderbuffers), list(fb.renderbuffers))
            self._main_fb = self._main_cb = self._main_db = None
            self._main_fb_ms = self._main_cb_ms = self._main_db_ms = None
            self._main_fb_dims = (None, None)

        def _read_main_framebuffer(self, scene, flags):
            width, height = self._main_fb_dims
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._main_fb)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            depth = np.empty((height, width), np.float32)
            GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT1)
            GL.glReadPixels(0, 0, width, height, GL.GL_RED, GL.GL_FLOAT, depth)
            if flags & pyrender.RenderFlags.DEPTH_ONLY:
                return depth
            color = np.empty((height, width, 3), np.uint8)
            GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0)
            GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, color)
            return color, depth

        def _update_context(self, scene, flags):
            # pyrender rescans every mesh and material texture each frame (tens of ms with a
            # thousand tiles) and assumes one scene per renderer. Ours only add untextured meshes,
            # and several sessions (scenes) share this renderer: track uploads per scene, and diff
            # only when that scene's node count changes.
            uploaded = self.__dict__.setdefault("_cosim_uploaded", {})
            nodes = scene.mesh_nodes
            count, old = uploaded.get(id(scene), (-1, set()))
            if count == len(nodes):
                return
            meshes = {n.mesh for n in nodes}
            for mesh in meshes - old:
                for primitive in mesh.primitives:
                    if not primitive._in_context():
                        primitive._add_to_context()
            for mesh in old - meshes:
                for primitive in mesh.primitives:
                    primitive.delete()
            uploaded[id(scene)] = (len(nodes), meshes)

        def cosim_release_scene(self, scene):
            """Free the GL buffers of a scene's meshes (the context must be current)."""
            _, meshes = self.__dict__.setdefault("_cosim_uploaded", {}).pop(id(scene), (0, set()))
            for mesh in meshes:
                for primitive in mesh.primitives:
                    primitive.delete()

        def _cosim_program(self):
            program = self.__dict__.get("_cosim_program_id")
            if program is None:
                from OpenGL.GL import shaders

                program = shaders.compileProgram(
                    shaders.compileShader(_VERTEX_SHADER, GL.GL_VERTEX_SHADER),
                    shaders.compileShader(_FRAGMENT_SHADER, GL.GL_FRAGMENT_SHADER),
                    validate=False)  # validation needs a bound VAO in a core profile
                self._cosim_program_id = program
                self._cosim_locations = {name: GL.glGetUniformLocation(program, name)
                                         for name in ("M", "VP", "cam_xy", "radial_far")}
            return program

        def _forward_pass(self, scene, flags, seg_node_map=None):
            self._configure_forward_pass_viewport(flags)
            GL.glClearBufferfv(GL.GL_COLOR, 0, np.asarray(scene.bg_color, np.float32))
            GL.glClearBufferfv(GL.GL_COLOR, 1, np.array([np.inf, 0.0, 0.0, 0.0], np.float32))
            GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
            GL.glDisable(GL.GL_MULTISAMPLE)
            GL.glDisable(GL.GL_BLEND)
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(GL.GL_BACK)
            GL.glFrontFace(GL.GL_CW)  # the flipped projection mirrors every triangle
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
            GL.glEnable(GL.GL_CLIP_DISTANCE0)
            V, P = self._get_camera_matrices(scene)
            program = self._cosim_program()
            loc = self._cosim_locations
            GL.glUseProgram(program)
            GL.glUniformMatrix4fv(loc["VP"], 1, GL.GL_TRUE, np.ascontiguousarray(_FLIP_Y @ P @ V, np.float32))
            cam_pose = scene.get_pose(scene.main_camera_node)
            GL.glUniform2f(loc["cam_xy"], float(cam_pose[0, 3]), float(cam_pose[1, 3]))
            radial_far = float(self.__dict__.get("cosim_radial_far") or 1e9)
            current_far = None
            try:
                for node in self._sorted_mesh_nodes(scene):
                    mesh = node.mesh
                    if not mesh.is_visible:
                        continue
                    far = 1e9 if getattr(node, "cosim_unclipped", False) else radial_far
                    if far != current_far:
                        GL.glUniform1f(loc["radial_far"], far)
                        current_far = far
                    GL.glUniformMatrix4fv(loc["M"], 1, GL.GL_TRUE,
                                          np.ascontiguousarray(scene.get_pose(node), np.float32))
                    for primitive in mesh.primitives:
                        if (primitive.normals is not None or primitive.color_0 is None
                                or primitive.texcoord_0 is not None):
                            raise RenderError("cosim's renderer draws only untextured, vertex-coloured meshes "
                                              "without normals (see render.vehicles.to_pyrender_mesh)")
                        GL.glBindVertexArray(primitive._vaid)
                        if primitive.indices is not None:
                            GL.glDrawElements(primitive.mode, primitive.indices.size, GL.GL_UNSIGNED_INT,
                                              ctypes.c_void_p(0))
                        else:
                            GL.glDrawArrays(primitive.mode, 0, len(primitive.positions))
            finally:
                GL.glBindVertexArray(0)
                GL.glUseProgram(0)
                GL.glDisable(GL.GL_CLIP_DISTANCE0)
                GL.glFrontFace(GL.GL_CCW)
            return self._read_main_framebuffer(scene, flags)

        def _sorted_mesh_nodes(self, scene):
            # The session hands over the culled list, near to far (early depth rejection then skips
            # hidden fragments); otherwise every visible node in a stable order (deterministic).
            draw_list = self.__dict__.get("cosim_draw_list")
            if draw_list is not None:
                return draw_list
            return sorted((n for n in scene.mesh_nodes if n.mesh.is_visible), key=lambda n: n.name or "")

    return FastRenderer


_shared_renderer = None


def shared_renderer(width_px: int, height_px: int):
    """The process's one OffscreenRenderer (one OpenGL context), created on first use.

    pyrender binds meshes to the context that uploaded them, and deleting an EGL renderer
    terminates the EGL display under every other context of the process; so every session draws
    with this one renderer (its own scene, its own uploads) and it lives until the process exits.
    Raises RenderError naming the fix when no context can be created.
    """
    global _shared_renderer
    with _lock:
        if _shared_renderer is not None:
            return _shared_renderer
    pyrender = load_pyrender()
    with _lock:
        if _shared_renderer is None:
            try:
                renderer = pyrender.OffscreenRenderer(width_px, height_px)
            except Exception as exc:  # PyOpenGL/EGL raise many unrelated types
                raise RenderError(
                    f"cannot create an OpenGL context on PYOPENGL_PLATFORM={_platform}: "
                    f"{type(exc).__name__}: {exc}; {_INSTALL_HINT}") from exc
            renderer._renderer.__class__ = _fast_renderer_class()
            _shared_renderer = renderer
        return _shared_renderer


def release_scene(renderer, scene) -> None:
    """Free a scene's meshes from the shared context (a closed session's)."""
    renderer._platform.make_current()
    try:
        renderer._renderer.cosim_release_scene(scene)
    finally:
        renderer._platform.make_uncurrent()


def gl_info(renderer) -> dict:
    """Vendor, renderer and version strings of the renderer's context."""
    from OpenGL import GL
    renderer._platform.make_current()
    try:
        return {
            "platform": _platform,
            "vendor": GL.glGetString(GL.GL_VENDOR).decode(),
            "renderer": GL.glGetString(GL.GL_RENDERER).decode(),
            "version": GL.glGetString(GL.GL_VERSION).decode(),
        }
    finally:
        renderer._platform.make_uncurrent()
