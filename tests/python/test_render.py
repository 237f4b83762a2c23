"""env.render() with render_mode="rgb_array": H x W x 3 uint8 images from the family's named
cameras, drawn offscreen (render/src/scene_renderer.cpp)."""
import numpy as np
import pytest

import lwm


def test_rgb_array_is_480_square_uint8_by_default_and_shows_the_scene():
    env = lwm.make("metaworld/pick-place", seed=0, render_mode="rgb_array")
    assert "rgb_array" in env.metadata["render_modes"]
    env.reset(seed=0)
    img = env.render()
    assert isinstance(img, np.ndarray) and img.dtype == np.uint8 and img.shape == (480, 480, 3)
    # More than the background: the table, the arm and the puck fill many distinct colours.
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 50
    # The puck's green (engine/src/replay_recorder.cpp gives objects green first) is in the image.
    r, g, b = (img[..., i].astype(float) for i in range(3))
    assert np.count_nonzero((g > 1.8 * r) & (g > 1.8 * b) & (g > 60)) > 20


def test_every_metaworld_camera_gives_its_own_view_and_the_arm_moves_the_picture():
    names = lwm.cameras("metaworld")
    assert names[0] == "corner" and {"corner2", "corner3", "topview", "front"} <= set(names)
    views = {}
    for cam in names:
        env = lwm.make("metaworld/reach", seed=3, render_mode="rgb_array", camera=cam, width=200, height=160)
        env.reset(seed=3)
        views[cam] = env.render()
        assert views[cam].shape == (160, 200, 3)
    assert len({v.tobytes() for v in views.values()}) == len(names)
    env = lwm.make("metaworld/reach", seed=3, render_mode="rgb_array", camera="front")
    env.reset(seed=3)
    before = env.render()
    push = np.zeros(env.action_space.shape)
    push[0] = push[2] = 1.0  # +x and +z
    for _ in range(30):
        env.step(push)
    after = env.render()
    assert np.count_nonzero(np.any(before != after, axis=2)) > 500


def test_without_render_mode_render_is_none_and_bad_arguments_are_value_errors():
    env = lwm.make("metaworld/reach", seed=0)
    env.reset(seed=0)
    assert env.render() is None
    with pytest.raises(ValueError, match="rgb_array"):
        lwm.make("metaworld/reach", render_mode="human")
    with pytest.raises(ValueError, match="known: corner"):
        lwm.make("metaworld/reach", render_mode="rgb_array", camera="nowhere")
    with pytest.raises(ValueError, match="width"):
        lwm.make("metaworld/reach", render_mode="rgb_array", width=4)
