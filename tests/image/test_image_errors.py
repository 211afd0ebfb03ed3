"""Bad arguments to dump image, dump movie and their dump_modify keywords: LAMMPS and pylmp
stop with the same ERROR text (all decks in one LAMMPS batch). What pylmp does not model says
so instead; PNG, which this LAMMPS build lacks, pylmp writes (test_dump_image)."""

import os
import shutil

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from image_harness import lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

BASE = """atom_style sphere
region b block 0 4 0 4 0 4
create_box 2 b
create_atoms 1 single 1 1 1
create_atoms 2 single 2 2 2
"""
D = "dump 1 all image 10 a.*.ppm "
M = "dump_modify 1 "

DECKS = {
    "no_args": "dump 1 all image 10 a.*.ppm",
    "one_field": D + "type",
    "number_field": D + "type 1.0",
    "three_fields": D + "type type x",
    "bad_compute": D + "c_foo type",
    "filename_percent": "dump 1 all image 10 a%.ppm type type",
    "filename_bin": "dump 1 all image 10 a.*.bin type type",
    "no_star": "dump 1 all image 10 a.ppm type type\nrun 0",
    "sort": D + "type type\n" + M + "sort id\nrun 0",
    "unknown_keyword": D + "type type foo",
    "atom_missing": D + "type type atom",
    "atom_bad": D + "type type atom maybe",
    "adiam_zero": D + "type type adiam 0",
    "adiam_missing": D + "type type adiam",
    "bond": D + "type type bond atom 0.5",
    "bond_missing": D + "type type bond atom",
    "line_type": D + "type type line type 1",
    "line_color": D + "type type line foo 1",
    "tri": D + "type type tri type 1 0.5",
    "body": D + "type type body type 1 2",
    "fix_missing_id": D + "type type fix foo type 1 1",
    "fix_color": D + "type type fix foo bar 1 1",
    "size_missing": D + "type type size 10",
    "size_zero": D + "type type size 0 10",
    "size_text": D + "type type size a 10",
    "view_theta": D + "type type view 200 10",
    "view_theta_negative": D + "type type view -1 10",
    "view_missing": D + "type type view 10",
    "center_flag": D + "type type center x 1 1 1",
    "center_missing": D + "type type center s 1 1",
    "up_missing": D + "type type up 0 0",
    "up_zero": D + "type type up 0 0 0",
    "zoom_zero": D + "type type zoom 0",
    "zoom_missing": D + "type type zoom",
    "box_negative": D + "type type box yes -1",
    "box_missing": D + "type type box yes",
    "axes_negative": D + "type type axes yes -1 0.1",
    "subbox_negative": D + "type type subbox yes -0.1",
    "shiny_big": D + "type type shiny 2",
    "shiny_missing": D + "type type shiny",
    "ssao_seed": D + "type type ssao yes 0 0.5",
    "ssao_strength": D + "type type ssao no 1 1.5",
    "ssao_missing": D + "type type ssao yes 1",
    "fsaa_missing": D + "type type fsaa",
    "theta_variable_missing": D + "type type view v_nope 10\nrun 0",
    "theta_variable_style": "variable t string 5\n" + D + "type type view v_t 10\nrun 0",
    "phi_variable_missing": D + "type type view 10 v_nope\nrun 0",
    "center_variable_missing": D + "type type center s v_nope 0.5 0.5\nrun 0",
    "up_variable_missing": D + "type type up 0 v_nope 1\nrun 0",
    "zoom_variable_missing": D + "type type zoom v_nope\nrun 0",
    "zoom_variable_value": "variable z equal -1\n" + D + "type type zoom v_z\nrun 0",
    "theta_variable_value": "variable t equal 190\n" + D + "type type view v_t 0\nrun 0",
    "element_bad_name": D + "element type\n" + M + "element C Xx\nrun 0",
    "acolor_missing": D + "type type\n" + M + "acolor 1",
    "acolor_bad": D + "type type\n" + M + "acolor 1 foo",
    "acolor_range": D + "type type\n" + M + "acolor 3 red",
    "acolor_list_bad": D + "type type\n" + M + "acolor * red/foo",
    "adiam_modify_range": D + "type type\n" + M + "adiam 3 1.0",
    "adiam_modify_zero": D + "type type\n" + M + "adiam 1 0",
    "adiam_modify_missing": D + "type type\n" + M + "adiam 1",
    "amap_short": D + "type type\n" + M + "amap min max",
    "amap_style": D + "type type\n" + M + "amap min max xx 0.0 2 min blue max red",
    "amap_style_length": D + "type type\n" + M + "amap min max c 0.0 2 min blue max red",
    "amap_entries_missing": D + "type type\n" + M + "amap min max ca 0.0 2 min blue",
    "amap_first_not_min": D + "type type\n" + M + "amap 0 1 ca 0.1 2 0.5 red max blue",
    "amap_color": D + "type type\n" + M + "amap min max cf 0.0 2 min foo max red",
    "amap_lo_hi": D + "type type\n" + M + "amap 2 1 cf 0.0 2 min blue max red",
    "amap_lo_word": D + "type type\n" + M + "amap low max cf 0.0 2 min blue max red",
    "amap_nentry": D + "type type\n" + M + "amap min max cf 0.0 0",
    "amap_discrete_last": D + "type type\n" + M + "amap min max df 0.0 1 0 0.5 red",
    "amap_sequential_bin": D + "type type\n" + M + "amap min max sf 0.0 1 red",
    "gmap_bad": D + "type type\n" + M + "gmap min max xx 0.0 2 min blue max red",
    "bcolor": D + "type type\n" + M + "bcolor 1 red",
    "bdiam": D + "type type\n" + M + "bdiam 1 0.5",
    "backcolor_bad": D + "type type\n" + M + "backcolor foo",
    "backcolor_missing": D + "type type\n" + M + "backcolor",
    "boxcolor_bad": D + "type type\n" + M + "boxcolor foo",
    "color_range": D + "type type\n" + M + "color foo 2 0 0",
    "color_missing": D + "type type\n" + M + "color foo 1 0",
    "framerate_on_image": D + "type type\n" + M + "framerate 2",
    "unknown_modify": D + "type type\n" + M + "foo 2",
    "persp": D + "type type persp 0.5",
    "amap_abs_cross": "dump 1 all image 10 a.*.ppm x type\n" + M
                      + "amap min max ca 0.0 3 min blue 5 white max red\nrun 0",
    "amap_static_map_ok_then_sort": "dump 1 all image 10 a.*.ppm x type\n" + M
                                    + "amap 0 1 cf 0.0 2 min blue max red sort 1\nrun 0",
    "value_map_empty": "group none empty\ndump 1 none image 10 a.*.ppm x type\nrun 0",
    "movie_star": "dump 1 all movie 10 a.*.mp4 type type",
    "movie_percent": "dump 1 all movie 10 a%.mp4 type type",
    "movie_framerate": "dump 1 all movie 10 a.mp4 type type\n" + M + "framerate 30",
    "movie_framerate_missing": "dump 1 all movie 10 a.mp4 type type\n" + M + "framerate",
    "movie_bitrate": "dump 1 all movie 10 a.mp4 type type\n" + M + "bitrate 0",
}
# the ERROR pylmp gives where LAMMPS's is about something pylmp does not model
NOT_MODELLED = {
    "grid": (D + "type type grid c_a:b:c", "dump image grid"),
    "fix_exists": ("fix g all gravity 1.0 vector 0 0 -1\n" + D + "type type fix g type 1 1",
                   "dump image fix"),
}
MOVIE = "dump 1 all movie 10 a.mp4 type type\nrun 0"


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    decks = {name: BASE + deck for name, deck in DECKS.items()}
    decks["movie_run"] = BASE + MOVIE
    return lammps_runs(decks, tmp_path_factory.mktemp("image_errors"))


@pytest.mark.parametrize("name", list(DECKS))
def test_same_error(name, reference, tmp_path):
    ref = reference[name]
    assert ref.error is not None, "LAMMPS accepted the deck"
    got = pylmp_run(BASE + DECKS[name], tmp_path)
    assert got.error == ref.error


@pytest.mark.parametrize("name", list(NOT_MODELLED))
def test_not_modelled(name, tmp_path):
    deck, what = NOT_MODELLED[name]
    got = pylmp_run(BASE + deck, tmp_path)
    assert got.error is not None and got.error.startswith(what)
    assert got.error.endswith("exists in LAMMPS but is not modelled by pylmp")


def test_movie_without_ffmpeg(reference, tmp_path, monkeypatch):
    """This LAMMPS has no movie support; pylmp says the same when ffmpeg is not on PATH."""
    monkeypatch.setattr(shutil, "which", lambda name: None)
    got = pylmp_run(BASE + MOVIE, tmp_path)
    assert reference["movie_run"].error == "Support for writing movies not included"
    assert got.error == reference["movie_run"].error


def test_movie_pipes_ppm_frames(tmp_path, monkeypatch):
    """With an ffmpeg on PATH, dump movie starts it with LAMMPS's command line and writes
    one PPM frame per snapshot into its input. A stand-in ffmpeg records both."""
    fake = tmp_path / "bin" / "ffmpeg"
    fake.parent.mkdir()
    fake.write_text('#!/bin/sh\necho "$@" > args.txt\ncat > frames.ppm\n')
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{fake.parent}:{os.environ['PATH']}")
    deck = BASE + ("velocity all set 1 0 0\nfix 1 all nve/sphere\n"
                   "dump 1 all movie 1 a.mp4 type type size 64 48\n"
                   "dump_modify 1 framerate 12 bitrate 500\n"
                   "dump 2 all image 1 f.*.ppm type type size 64 48\nrun 3\nundump 1\n")
    got = pylmp_run(deck, tmp_path / "run")
    assert got.error is None, got.error
    args = (tmp_path / "run" / "args.txt").read_text().split()
    assert args == ["-v", "error", "-y", "-r", "12.00", "-f", "image2pipe", "-c:v", "ppm",
                    "-i", "-", "-r", "24.0", "-b:v", "500k", "a.mp4"]
    frames = (tmp_path / "run" / "frames.ppm").read_bytes()
    pictures = b"".join((tmp_path / "run" / f"f.{step}.ppm").read_bytes() for step in range(4))
    assert frames == pictures


WORDS = ["type", "element", "diameter", "x", "c_ke", "v_t", "atom", "adiam", "size", "view",
         "center", "up", "zoom", "box", "axes", "subbox", "shiny", "fsaa", "ssao", "bond",
         "acolor", "amap", "color", "backcolor", "boxcolor", "min", "max", "ca", "cf", "df",
         "sa", "red", "blue", "white", "/", "red/", "*", "1*2", "yes", "no", "s", "d", "0", "1",
         "2", "-1", "0.5", "180", "1e300", "nan", "inf", "-inf", "3"]


@given(image=st.lists(st.sampled_from(WORDS), max_size=8),
       modify=st.lists(st.sampled_from(WORDS), max_size=8))
@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
def test_random_keywords_only_raise_pylmp_errors(image, modify, tmp_path):
    """Any words after dump image and dump_modify: a picture or LAMMPS-style ERROR, never a
    Python exception (pylmp_run lets only LammpsError through)."""
    deck = (BASE + "compute ke all ke/atom\nvariable t equal 10\n"
            + "dump 1 all image 1 a.*.ppm " + " ".join(["type", "type"] + image) + "\n")
    if modify:
        deck += "dump_modify 1 " + " ".join(modify) + "\n"
    pylmp_run(deck + "run 0\n", tmp_path)
