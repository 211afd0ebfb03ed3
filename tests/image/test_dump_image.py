"""dump image pictures: the same small scenes rendered by LAMMPS (PPM) and by pylmp, compared
for size, framing, flat colours and the mean absolute pixel difference (image_harness). The
scenes cover the camera keywords (view, zoom, center, up, size, also as variables), the box,
axes and sub-box, colours by type, by element and through every kind of colour map, sizes by
type, value and adiam, thresh/region selections, 2d, several snapshots of a run, write_dump,
and the JPEG and PNG writers."""

import time
from pathlib import Path

import numpy as np
import pytest
from image_harness import assert_pictures_agree, lammps_runs, pylmp_run, read_picture

pytestmark = pytest.mark.lammps

ATOMS = """atom_style sphere
region b block 0 10 0 8 0 6
create_box 3 b
create_atoms 1 random 40 123 b
create_atoms 2 random 25 456 b
create_atoms 3 single 5 4 3
set type 2 diameter 1.5
set type 3 diameter 3.0
velocity all create 1.0 87287 loop geom
"""
IMG = "dump d all image 100 img.*.ppm "
RUN0 = "\nrun 0\n"

SCENES = {
    "default": ATOMS + IMG + "type diameter size 200 160" + RUN0,
    "type_sizes": ATOMS + IMG + "type type size 160 160\n"
                  "dump_modify d adiam 1 0.6 adiam 2*3 1.2 acolor * orange/purple" + RUN0,
    "camera": ATOMS + IMG + "type diameter size 240 180 view 35 110 zoom 1.6 "
              "center s 0.3 0.6 0.4 up 0 1 1 shiny 0.3\ndump_modify d backcolor white "
              "boxcolor red" + RUN0,
    "box_axes_subbox": ATOMS + IMG + "type diameter size 200 200 box yes 0.05 "
                       "axes yes 0.6 0.04 subbox yes 0.01 view 80 -20" + RUN0,
    "no_box_adiam": ATOMS + IMG + "type diameter size 180 150 box no 0.0 adiam 0.8" + RUN0,
    "atom_no": ATOMS + IMG + "type diameter size 120 120 atom no" + RUN0,
    "top_view": ATOMS + IMG + "type diameter size 150 150 view 0 0" + RUN0,
    "bottom_view": ATOMS + IMG + "type diameter size 150 150 view 180 45" + RUN0,
    "value_default_map": ATOMS + IMG + "x diameter size 200 160" + RUN0,
    "value_continuous_abs": ATOMS + IMG + "vx diameter size 200 160\n"
                            "dump_modify d amap -1 1 ca 0.0 3 min blue 0 white max red" + RUN0,
    "value_discrete": ATOMS + IMG + "z diameter size 200 160\ndump_modify d color mine "
                      "0.2 0.7 0.4 amap min max df 0.0 3 0 0.3 mine 0.3 0.6 gold "
                      "min max gray" + RUN0,
    "value_sequential": ATOMS + IMG + "id diameter size 200 160\n"
                        "dump_modify d amap min max sa 10 3 red green blue" + RUN0,
    "value_radius_size": ATOMS + IMG + "type radius size 200 160" + RUN0,
    "element": ATOMS + IMG + "element element size 200 160\n"
               "dump_modify d element C O Fe" + RUN0,
    "element_default_carbon": ATOMS + IMG + "element type size 120 100" + RUN0,
    "thresh_region": ATOMS + "region half block 0 5 INF INF INF INF\n" + IMG
                     + "type diameter size 160 130\ndump_modify d region half thresh "
                     "type < 3" + RUN0,
    "variables": ATOMS + "variable th equal 40+step\nvariable ph equal 20\n"
                 "variable cx equal 0.45\nvariable zm equal 1.3\n" + IMG
                 + "type diameter size 160 140 view v_th v_ph center d v_cx 0.5 0.5 "
                 "zoom v_zm" + RUN0,
    "2d": "atom_style sphere\ndimension 2\nregion b block 0 12 0 8 -0.5 0.5\n"
          "create_box 2 b\ncreate_atoms 1 random 30 99 b\ncreate_atoms 2 random 10 98 b\n"
          "set type 2 diameter 2.0\n" + IMG + "type diameter size 240 160" + RUN0,
    "run": ATOMS + "fix 1 all nve/sphere\n" + IMG.replace("100", "5")
           + "type diameter size 140 120\nrun 10\n",
    "run_dynamic_view": ATOMS + "fix 1 all nve/sphere\nvariable th equal 30+4*step\n"
                        "variable cx equal 0.4+0.01*step\n" + IMG.replace("100", "5")
                        + "type diameter size 140 120 view v_th 60 center d v_cx 0.5 0.5"
                        "\nrun 10\n",
    "compute_colors": ATOMS + "compute ke all ke/atom\n"
                      "compute p all property/atom radius\n" + IMG
                      + "c_ke c_p size 160 130\ndump_modify d amap min max cf 0.0 3 "
                      "min navy 0.5 lime max red" + RUN0,
    "fsaa": ATOMS + IMG + "type diameter fsaa yes size 100 80" + RUN0,
    "fsaa_toggled": ATOMS + IMG + "type diameter size 100 80 fsaa yes fsaa no fsaa yes"
                    + RUN0,
    "zoom_clipped": ATOMS + IMG + "type diameter size 160 120 zoom 4 center s 0.2 0.1 0.6 "
                    "view 70 200\ndump_modify d color pale 0.9 0.9 1.0 acolor 1 pale" + RUN0,
    "ssao": ATOMS + IMG + "type diameter size 160 120 ssao yes 4321 0.6" + RUN0,
    "ssao_run": ATOMS + "fix 1 all nve/sphere\n" + IMG.replace("100", "5")
                + "type diameter size 120 100 ssao yes 77 0.3 zoom 1.5\nrun 10\n",
    "huge_and_tiny": ATOMS + "create_atoms 1 single 2 2 2\nset atom 67 diameter 40.0\n"
                     "set atom 1 diameter 0.01\n" + IMG + "type diameter size 120 100 zoom 4"
                     + RUN0,
    "view_along_up": ATOMS + IMG + "type diameter size 120 100 view 90 0 up 1 0 0" + RUN0,
    "pad_first": ATOMS + "fix 1 all nve/sphere\n" + IMG.replace("100", "7")
                 + "type diameter size 80 60\ndump_modify d pad 4 first yes\nrun 10\n",
    "camera_inside": ATOMS + IMG + "type diameter size 120 100 zoom 9 center s 0.9 0.9 0.9"
                     + RUN0,
    "write_dump": ATOMS + "write_dump all image img.0.ppm type diameter size 150 120 "
                  "modify backcolor navy\n",
    "jpeg": ATOMS + IMG.replace("ppm", "jpg") + "type diameter size 200 160" + RUN0,
}


def _all_elements() -> str:
    """One atom of each of the 109 elements LAMMPS colours and sizes, in a grid seen from
    above: every element colour and diameter, and the default colours of 109 types."""
    from pylmp.output.colors import ELEMENTS
    lines = ["atom_style sphere", "region b block 0 11 0 10 -1 1", "create_box 109 b"]
    lines += [f"create_atoms {i + 1} single {0.5 + i % 11} {0.5 + i // 11} 0"
              for i in range(len(ELEMENTS))]
    view = "size 220 200 view 0 0 box no 0.0 zoom 1.9"
    lines += [f"dump d all image 100 img.*.ppm element element {view}",
              "dump_modify d element " + " ".join(ELEMENTS),
              f"dump t all image 100 types.*.ppm type type {view}", "run 0"]
    return "\n".join(lines) + "\n"


SCENES["all_elements"] = _all_elements()



def _pour() -> str:
    """LAMMPS's pour example, shortened: pictures of the pour and of the chute flow."""
    deck = (Path(__file__).parents[2] / "inputs" / "in.pour").read_text()
    deck = deck.replace("variable\tsteps index 25000", "variable\tsteps index 800")
    first_run = "run\t\t${steps}\n"
    assert first_run in deck
    return deck.replace(first_run, "dump img all image 800 img.*.ppm type diameter "
                        "size 200 200 zoom 1.3\n" + first_run, 1)


SCENES["pour"] = _pour()

# pictures each scene writes
FILES = {name: ["img.0.ppm"] for name in SCENES}
for name in ("run", "run_dynamic_view", "ssao_run"):
    FILES[name] = ["img.0.ppm", "img.5.ppm", "img.10.ppm"]
FILES["jpeg"] = ["img.0.jpg"]
FILES["pad_first"] = ["img.0000.ppm", "img.0007.ppm"]
FILES["pour"] = ["img.0.ppm", "img.800.ppm", "img.1600.ppm"]
FILES["all_elements"] = ["img.0.ppm", "types.0.ppm"]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs(SCENES, tmp_path_factory.mktemp("image"))


@pytest.mark.parametrize("name", list(SCENES))
def test_pictures_agree(name, reference, tmp_path):
    ref = reference[name]
    assert ref.error is None, ref.error
    got = pylmp_run(SCENES[name], tmp_path)
    assert got.error is None, got.error
    for fname in FILES[name]:
        if fname.endswith(".jpg"):
            # both lossy at quality 85, by different encoders: close, not equal
            assert_pictures_agree(ref.workdir / fname, got.workdir / fname, mean_abs=2.0,
                                  differing=1.0)
        else:
            assert_pictures_agree(ref.workdir / fname, got.workdir / fname, mean_abs=0.0,
                                  differing=0.0)


def test_png_is_the_ppm_picture(tmp_path):
    deck = ATOMS + "dump p all image 100 img.*.png type diameter size 120 100\n" \
        + IMG + "type diameter size 120 100" + RUN0
    got = pylmp_run(deck, tmp_path)
    assert got.error is None, got.error
    png = read_picture(tmp_path / "img.0.png")
    assert png.shape == (100, 120, 3)
    assert np.array_equal(png, read_picture(tmp_path / "img.0.ppm"))


def test_render_speed(tmp_path):
    """A few thousand atoms at 512x512 render well under a second (on an idle core)."""
    deck = """atom_style sphere
region b block 0 20 0 20 0 20
create_box 2 b
create_atoms 1 random 2000 1 b
create_atoms 2 random 500 2 b
set type 2 diameter 2.0
dump d all image 100 img.*.ppm type diameter
"""
    got = pylmp_run(deck, tmp_path)
    snapshot = got.lmp.schedule.find_dump("d")
    snapshot.init()
    snapshot.render()   # first call: imports, allocations
    start = time.perf_counter()
    snapshot.render()
    snapshot.image.pixels()
    assert time.perf_counter() - start < 1.5
