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

_lock = threading.Lock()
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
        _platform = select_platform()
        if not hasattr(np, "infty"):  # removed in numpy 2; pyrender's Mesh.bounds still uses it
            np.infty = np.inf
        try:
            import pyrender
        except ImportError as exc:
            raise RenderError(f"cannot import pyrender on PYOPENGL_PLATFORM={_platform}: {exc}; "
                              f"{_INSTALL_HINT}") from exc
        _pyrender = pyrender
        return pyrender


def platform_name() -> Optional[str]:
    return _platform


class _Framebuffer:
    __slots__ = ("fbo", "color_rb", "depth_rb")

    def __init__(self, fbo, color_rb, depth_rb):
        self.fbo, self.color_rb, self.depth_rb = fbo, color_rb, depth_rb


_VERTEX_SHADER = """#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color_0;
uniform mat4 M;
uniform mat4 VP;
flat out vec4 color;
void main() {
    gl_Position = VP * (M * vec4(position, 1.0));
    color = color_0;
}
"""

_FRAGMENT_SHADER = """#version 330 core
flat in vec4 color;
out vec4 frag_color;
void main() {
    frag_color = color;
}
"""


def _fast_renderer_class():
    """A pyrender Renderer without 4x MSAA, one framebuffer per size, and a cheaper readback.

    pyrender always renders into a 4-sample buffer and resolves it; on a CPU rasteriser that
    quadruples the fragment work and blurs depth edges. Depth is converted with inf where nothing
    was hit (pyrender writes 0 there).
    """
    pyrender = load_pyrender()
    from OpenGL import GL

    class FastRenderer(pyrender.Renderer):
        def _configure_main_framebuffer(self):
            cache = self.__dict__.setdefault("_cosim_fbos", {})
            size = (self.viewport_width, self.viewport_height)
            fb = cache.get(size)
            if fb is None:
                color_rb, depth_rb = GL.glGenRenderbuffers(2)
                GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, color_rb)
                GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, *size)
                GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth_rb)
                GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, *size)
                fbo = GL.glGenFramebuffers(1)
                GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, fbo)
                GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                             GL.GL_RENDERBUFFER, color_rb)
                GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT,
                                             GL.GL_RENDERBUFFER, depth_rb)
                status = GL.glCheckFramebufferStatus(GL.GL_DRAW_FRAMEBUFFER)
                if status != GL.GL_FRAMEBUFFER_COMPLETE:
                    raise RenderError(f"offscreen framebuffer {size} incomplete (status {status:#x})")
                fb = cache[size] = _Framebuffer(fbo, color_rb, depth_rb)
            # pyrender binds _main_fb_ms for drawing: point both names at the single-sample buffer.
            self._main_fb = self._main_fb_ms = fb.fbo
            self._main_cb = self._main_cb_ms = fb.color_rb
            self._main_db = self._main_db_ms = fb.depth_rb
            self._main_fb_dims = size

        def _delete_main_framebuffer(self):
            for fb in self.__dict__.pop("_cosim_fbos", {}).values():
                GL.glDeleteFramebuffers(1, [fb.fbo])
                GL.glDeleteRenderbuffers(2, [fb.color_rb, fb.depth_rb])
            self._main_fb = self._main_cb = self._main_db = None
            self._main_fb_ms = self._main_cb_ms = self._main_db_ms = None
            self._main_fb_dims = (None, None)

        def _read_main_framebuffer(self, scene, flags):
            width, height = self._main_fb_dims
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._main_fb)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            raw = GL.glReadPixels(0, 0, width, height, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT)
            window_depth = np.frombuffer(raw, dtype=np.float32).reshape(height, width)[::-1]
            camera = scene.main_camera_node.camera
            near, far = float(camera.znear), float(camera.zfar)
            # window depth d in [0, 1] -> eye-space z for a perspective projection
            with np.errstate(divide="ignore"):
                depth = (near * far) / (far - window_depth * (far - near))
            depth[window_depth >= 1.0] = np.inf
            depth = depth.astype(np.float32, copy=False)
            if flags & pyrender.RenderFlags.DEPTH_ONLY:
                return depth
            raw = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
            color = np.frombuffer(raw, dtype=np.uint8).reshape(height, width, 3)[::-1].copy()
            return color, depth

        def _update_context(self, scene, flags):
            # pyrender rescans every mesh and material texture each frame (tens of ms with a
            # thousand tiles). Our scenes only ever add untextured meshes: diff when the count changes.
            nodes = scene.mesh_nodes
            if len(nodes) == self.__dict__.get("_cosim_mesh_count"):
                return
            meshes = {n.mesh for n in nodes}
            for mesh in meshes - self._meshes:
                for primitive in mesh.primitives:
                    primitive._add_to_context()
            for mesh in self._meshes - meshes:
                for primitive in mesh.primitives:
                    primitive.delete()
            self._meshes = meshes
            self._cosim_mesh_count = len(nodes)

        def _cosim_program(self):
            program = self.__dict__.get("_cosim_program_id")
            if program is None:
                from OpenGL.GL import shaders

                program = shaders.compileProgram(
                    shaders.compileShader(_VERTEX_SHADER, GL.GL_VERTEX_SHADER),
                    shaders.compileShader(_FRAGMENT_SHADER, GL.GL_FRAGMENT_SHADER),
                    validate=False)  # validation needs a bound VAO in a core profile
                self._cosim_program_id = program
                self._cosim_m_loc = GL.glGetUniformLocation(program, "M")
                self._cosim_vp_loc = GL.glGetUniformLocation(program, "VP")
            return program

        def _forward_pass(self, scene, flags, seg_node_map=None):
            # One tiny unlit program for every primitive (positions at location 0, RGBA at 1):
            # pyrender's flat shader inverts a 4x4 matrix per vertex and its pass sets ~15
            # uniforms and states per primitive, which dominates on a CPU rasteriser.
            self._configure_forward_pass_viewport(flags)
            GL.glClearColor(*scene.bg_color)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            GL.glDisable(GL.GL_MULTISAMPLE)
            GL.glDisable(GL.GL_BLEND)
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(GL.GL_BACK)
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
            V, P = self._get_camera_matrices(scene)
            program = self._cosim_program()
            GL.glUseProgram(program)
            GL.glUniformMatrix4fv(self._cosim_vp_loc, 1, GL.GL_TRUE, np.ascontiguousarray(P @ V, np.float32))
            for node in self._sorted_mesh_nodes(scene):
                mesh = node.mesh
                if not mesh.is_visible:
                    continue
                GL.glUniformMatrix4fv(self._cosim_m_loc, 1, GL.GL_TRUE,
                                      np.ascontiguousarray(scene.get_pose(node), np.float32))
                for primitive in mesh.primitives:
                    if primitive.normals is not None or primitive.color_0 is None or primitive.texcoord_0 is not None:
                        raise RenderError("cosim's renderer draws only untextured, vertex-coloured meshes "
                                          "without normals (see render.vehicles.to_pyrender_mesh)")
                    GL.glBindVertexArray(primitive._vaid)
                    if primitive.indices is not None:
                        GL.glDrawElements(primitive.mode, primitive.indices.size, GL.GL_UNSIGNED_INT,
                                          ctypes.c_void_p(0))
                    else:
                        GL.glDrawArrays(primitive.mode, 0, len(primitive.positions))
            GL.glBindVertexArray(0)
            GL.glUseProgram(0)
            GL.glFlush()
            return self._read_main_framebuffer(scene, flags)

        def _sorted_mesh_nodes(self, scene):
            # The session hands over the culled list, near to far (early depth rejection then skips
            # hidden fragments); otherwise every visible node in a stable order (deterministic).
            draw_list = self.__dict__.get("cosim_draw_list")
            if draw_list is not None:
                return draw_list
            return sorted((n for n in scene.mesh_nodes if n.mesh.is_visible), key=lambda n: n.name or "")

    return FastRenderer


def create_renderer(width_px: int, height_px: int):
    """An OffscreenRenderer using FastRenderer; raises RenderError with the fix if GL fails."""
    pyrender = load_pyrender()
    try:
        renderer = pyrender.OffscreenRenderer(width_px, height_px)
    except Exception as exc:  # PyOpenGL/EGL raise many unrelated types
        raise RenderError(
            f"cannot create an OpenGL context on PYOPENGL_PLATFORM={_platform}: "
            f"{type(exc).__name__}: {exc}; {_INSTALL_HINT}") from exc
    renderer._renderer.__class__ = _fast_renderer_class()
    return renderer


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
