"""dump ID group movie N file color diameter [keywords]: the pictures of dump image piped as
PPM frames into ffmpeg, which encodes the movie file (src/dump_movie.cpp). ffmpeg must be on
the PATH; without it the dump stops with the error LAMMPS gives when built without movie
support. dump_modify framerate and bitrate set ffmpeg's input frame rate and bit rate."""

from __future__ import annotations

import atexit
import shutil
import subprocess

from ...arguments import Words, option_count
from ...errors import LammpsError
from ...registry import style
from .image import DumpImage


@style("dump", "movie")
class DumpMovie(DumpImage):
    def __init__(self, lmp, dump_id, group, every, filename, args):
        super().__init__(lmp, dump_id, group, every, filename, args)
        if self.multiproc or self.multifile:
            raise LammpsError("Invalid dump movie filename")
        self.file_format = "PPM"
        self.bitrate = 2000
        self.framerate = 24.0
        self.process: subprocess.Popen | None = None

    def style_label(self) -> str:
        return "movie"

    def modify_param(self, args: list[str]) -> int:
        used = super().modify_param(args)
        if used:
            return used
        return option_count(args, {"bitrate": self._modify_bitrate,
                                   "framerate": self._modify_framerate}, "dump_modify")

    def _modify_bitrate(self, words: Words) -> None:
        if not words:
            raise LammpsError("Illegal dump_modify command")
        self.bitrate = words.int()
        if self.bitrate <= 0:
            raise LammpsError("Illegal dump_modify command")

    def _modify_framerate(self, words: Words) -> None:
        if not words:
            raise LammpsError("Illegal dump_modify command")
        self.framerate = words.float()
        if self.framerate <= 0.1 or self.framerate > 24.0:
            raise LammpsError("Illegal dump_modify framerate command")

    def init_style(self) -> None:
        # one movie file takes every snapshot: skip dump image's one-file-per-snapshot check
        self.multifile_override = True
        super().init_style()

    def openfile(self) -> None:
        if self.fp is not None:
            return
        if shutil.which("ffmpeg") is None:
            raise LammpsError("Support for writing movies not included")
        command = ["ffmpeg", "-v", "error", "-y", "-r", f"{self.framerate:.2f}",
                   "-f", "image2pipe", "-c:v", "ppm", "-i", "-", "-r", "24.0",
                   "-b:v", f"{self.bitrate}k", self.filename]
        try:
            self.process = subprocess.Popen(command, stdin=subprocess.PIPE)
        except OSError:
            raise LammpsError(f"Failed to open FFmpeg pipeline to file {self.filename}") from None
        self.fp = self.process.stdin
        atexit.register(self.close)

    def close(self) -> None:
        """Close the pipe and wait for ffmpeg to finish the file."""
        if self.process is not None:
            self.process.stdin.close()
            self.process.wait()
            self.process = None
            atexit.unregister(self.close)
        self.fp = None
