"""A still 3D image of a scene's posture: MuJoCo's offscreen renderer on EGL, as PNG bytes.

The posture and world are the ones validation would simulate
(:func:`balance.validate.prepare_validation`: the posture QP, the surfaces under the contacts).
This is the adapter for MuJoCo's renderer: a missing OpenGL context, or a posture that cannot be
solved, comes back as :class:`PostureImageUnavailable` with a one-line reason, and the report
shows the scene without the image.
"""

from __future__ import annotations

import io
import os

from feasibility.exceptions import StancelabError
from scenes.scene import Scene

__all__ = ["PostureImageUnavailable", "render_posture_png"]


class PostureImageUnavailable(StancelabError):
    """No posture image can be made here (no OpenGL context, or no posture for the scene)."""


def render_posture_png(scene: Scene, *, width: int = 480, height: int = 360) -> bytes:
    """Render the scene's initial posture, seen from the front-left, and return PNG bytes.

    Args:
        scene: the scene (robot: the scene's, else the validation default).
        width: image width [pixels].
        height: image height [pixels].

    Returns:
        A PNG file's bytes (RGB, `height` x `width`).

    Raises:
        PostureImageUnavailable: no OpenGL context, or the posture cannot be solved (reason in
            the message).
    """
    os.environ.setdefault("MUJOCO_GL", "egl")
    import mujoco
    from matplotlib.image import imsave

    from balance.validate import ValidationSettings, prepare_validation

    try:
        prepared = prepare_validation(scene, ValidationSettings())
    except StancelabError as exc:
        raise PostureImageUnavailable(f"no posture: {exc}") from exc
    model, data = prepared.world.model, prepared.world.data
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except (mujoco.FatalError, RuntimeError) as exc:  # no GL context (mjr_makeContext, EGL)
        raise PostureImageUnavailable(f"cannot create an OpenGL context ({exc})") from exc
    try:
        mujoco.mj_forward(model, data)
        camera = mujoco.MjvCamera()
        camera.distance, camera.azimuth, camera.elevation = 2.6, 140.0, -15.0
        camera.lookat[:] = data.subtree_com[1] if model.nbody > 1 else data.subtree_com[0]
        renderer.update_scene(data, camera)
        pixels = renderer.render()
    except (mujoco.FatalError, RuntimeError, ValueError) as exc:  # MuJoCo's render errors
        raise PostureImageUnavailable(f"rendering failed ({exc})") from exc
    finally:
        renderer.close()
    buffer = io.BytesIO()
    imsave(buffer, pixels, format="png")
    return buffer.getvalue()
