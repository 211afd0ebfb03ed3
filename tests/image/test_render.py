"""The depth test of pylmp.output.render on its own: what Image::draw_pixel decides for one
pixel, whatever order the vectorised batches arrive in."""

import numpy as np

from pylmp.output.render import Image


def _image():
    image = Image()
    image.width = image.height = 4
    image.clear()
    return image


def test_fragment_behind_camera_hides_nothing():
    image = _image()
    won = image._keep(np.array([5, 5, 6]), np.array([-1.0, 2.0, 3.0]), np.array([0, 1, 2]))
    assert won.tolist() == [1, 2]
    assert image.depth[5] == 2.0 and image.depth[6] == 3.0


def test_nearest_wins_and_equal_depth_goes_to_the_first_drawn():
    image = _image()
    image._keep(np.array([3, 7]), np.array([1.0, 1.0]), np.array([5, 5]))
    # a later batch: nearer at pixel 3, equally near at pixel 7 but drawn earlier (order 2)
    won = image._keep(np.array([3, 7, 7]), np.array([0.5, 1.0, 1.0]), np.array([9, 2, 8]))
    assert won.tolist() == [0, 1]
    assert image.order[3] == 9 and image.order[7] == 2
    # drawn later at equal depth: keeps what it has
    assert image._keep(np.array([7]), np.array([1.0]), np.array([3])).tolist() == []
