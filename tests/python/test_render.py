# SPDX-License-Identifier: Apache-2.0
# ghpf.draw_plan and write_png: the picture of `ghpf plan --png`, north up, as an array and a file.
import subprocess

import numpy as np
import pytest

import ghpf
from conftest import wall_with_gap


def test_picture_is_north_up_and_sized():
    # P = 0 on the three southern rows, 1 elsewhere: the bottom of the image is black.
    p = np.ones((20, 40))
    p[:3, :] = 0.0
    image = ghpf.draw_plan(p, size=200)
    assert image.dtype == np.uint8 and image.shape == (100, 200, 3)
    assert image[-5:, :].max() == 0 and image[:80, :].min() == 255
    assert image.flags.writeable  # a new array, owned by NumPy's side


def test_plan_picture_draws_the_field_and_path():
    p = wall_with_gap()
    r = ghpf.plan(p, (3.5, 3.5), (36.5, 3.5))
    plain = ghpf.draw_plan(p, size=240)
    full = ghpf.draw_plan(p, r, size=240)
    assert full.shape == plain.shape == (144, 240, 3)
    # V tints the admissible cells: the picture differs where P = 1 (mostly not grey any more).
    colour = np.ptp(full.astype(int), axis=2) > 10
    assert colour.mean() > 0.5 and not (np.ptp(plain.astype(int), axis=2) > 0).any()
    # No colour, no iso-lines, no arrows and no path: the plain map again, but for the markers.
    bare = ghpf.draw_plan(p, r.potential, size=240, contours=0, arrows=False, colour=False)
    assert np.mean(np.any(bare != plain, axis=2)) < 0.01
    with pytest.raises(ghpf.UsageError, match="size"):
        ghpf.draw_plan(p, size=0)
    with pytest.raises(ghpf.UsageError, match="contours"):
        ghpf.draw_plan(p, r, contours=-1)
    with pytest.raises(ghpf.UsageError, match="does not match"):
        ghpf.draw_plan(np.ones((5, 5)), r)
    with pytest.raises(ghpf.UsageError, match="drift"):
        ghpf.draw_plan(p, r, drift=np.zeros((3, 3, 2)))
    extra = ghpf.draw_plan(p, r, size=240, paths=[[[0.5, 23.5], [39.5, 23.5]]],
                           drift=np.ones((24, 40, 2)))
    assert extra.shape == full.shape and not np.array_equal(extra, full)


def test_same_png_as_the_cli(tmp_path, cli, wall_gap_yaml):
    cli_png = tmp_path / "cli.png"
    subprocess.run([cli, "plan", "--map", str(wall_gap_yaml), "--start", "-0.75,-0.35", "--goal",
                    "0.75,-0.35", "--png", str(cli_png), "--png-size", "300", "--quiet"],
                   check=True, capture_output=True, timeout=60)
    world = ghpf.load_map(wall_gap_yaml)
    r = ghpf.plan(world, (-0.75, -0.35), (0.75, -0.35))
    ours = tmp_path / "py.png"
    ghpf.write_png(ours, ghpf.draw_plan(world, r, size=300))
    assert ours.read_bytes() == cli_png.read_bytes()


def test_write_png_round_trip(tmp_path):
    rng = np.random.default_rng(3)
    image = rng.integers(0, 256, (7, 11, 3), dtype=np.uint8)
    out = tmp_path / "x.png"
    ghpf.write_png(out, image)
    # Read back as a map: P = mean of R, G, B / 255, rows flipped (row 0 south).
    p = ghpf.load_map(out, resolution=1.0).p
    np.testing.assert_allclose(p, image.mean(axis=2)[::-1] / 255.0, atol=1e-12)
    # Any layout of uint8 works; other dtypes and shapes do not.
    ghpf.write_png(out, np.asfortranarray(image))
    np.testing.assert_allclose(ghpf.load_map(out, resolution=1.0).p, p, atol=1e-12)
    with pytest.raises(ghpf.UsageError, match="uint8"):
        ghpf.write_png(out, image.astype(float))
    with pytest.raises(ghpf.UsageError, match=r"\.png"):
        ghpf.write_png(tmp_path / "x.jpg", image)
    with pytest.raises(ghpf.IoError):
        ghpf.write_png(tmp_path / "no" / "such" / "x.png", image)
