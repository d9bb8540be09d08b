"""The piston paddle of boundary particles: its motion comes from tsunamicase.waves."""

from __future__ import annotations


def make_motion(wave, scene):
    """(X(t), U(t)) callable for the paddle particles; the scene already built and checked it."""
    if scene.paddle_motion is not None:
        return scene.paddle_motion
    from tsunamicase.waves import motion_for

    return motion_for(wave, scene.g, scene.case.base_dir, scene.t_end)
