"""LAMMPS's image renderer (src/image.cpp, class Image) in vectorised numpy.

The camera looks at the box centre from direction (theta, phi) with an orthographic
projection: Image::view_params sets a negative tanPerPixel, so every object is drawn with one
pixel width, maxdel / height / zoom. Spheres and the cylinders of the box edges and axes are
rasterised pixel by pixel as Image::draw_sphere and draw_cylinder do, into a depth buffer
where the nearest fragment wins and, at equal depth, the one drawn first. Each pixel that an
object covers keeps its camera-space normal and colour; the lights (key, fill and back lights
and the key light's specular highlight, Image::draw_pixel) are applied once at the end, which
gives the same colours because only the winning fragment of a pixel is ever seen. The
arithmetic follows image.cpp operation by operation so that pixels agree with LAMMPS's.
"""

from __future__ import annotations

import math

import numpy as np

from ..engine.random_mars import RanMars
from ..errors import LammpsError

EPSILON = 1.0e-6
FOV = math.pi / 6.0
# light directions relative to the view (Image::Image), colours of the lights
KEY_LIGHT = (-math.pi / 4.0, math.pi / 6.0, 0.9)      # phi, theta, colour
FILL_LIGHT = (math.pi / 6.0, 0.0, 0.45)
BACK_LIGHT = (math.pi, math.pi / 12.0, 0.9)
# how many fragments one batch of spheres may make (bounds the memory of a frame)
_FRAGMENTS_PER_BATCH = 1 << 21
# spheres reaching farther (in pixels) are drawn one by one over the picture's pixels only
_LARGE_REACH = 256


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b) -> list[float]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _norm(a) -> list[float]:
    scale = 1.0 / math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])
    return [a[0] * scale, a[1] * scale, a[2] * scale]


def _light_dir(phi: float, theta: float) -> list[float]:
    return [math.cos(theta) * math.sin(phi), math.sin(theta), math.cos(theta) * math.cos(phi)]


def _saturate(v: np.ndarray) -> np.ndarray:
    return np.minimum(np.maximum(v, 0.0), 1.0)


class Image:
    """One picture: camera settings, the depth buffer and what each pixel shows."""

    def __init__(self):
        self.width = self.height = 512
        self.theta = 60.0 * math.pi / 180.0
        self.phi = 30.0 * math.pi / 180.0
        self.zoom = 1.0
        self.shiny = 1.0
        self.ssao = False          # screen-space ambient occlusion
        self.ssao_seed = 0
        self.ssao_strength = 0.0
        self.random = None         # its generator, made once (at the first view_params)
        self.up = [0.0, 0.0, 1.0]
        self.background = (0, 0, 0)
        self.center = [0.0, 0.0, 0.0]
        self.fsaa = False   # width and height are then twice the written picture's

    # -- camera -----------------------------------------------------------------------------
    def view_params(self, lo, hi) -> None:
        """Image::view_params for the box lo..hi: the camera frame, its distance, the light
        directions, the specular settings and the pixel width."""
        theta, phi = self.theta, self.phi
        cam_dir = [math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi),
                   math.cos(theta)]
        if self.up == [0.0, 0.0, 0.0]:
            raise LammpsError("Invalid image up vector")
        up = _norm(self.up)
        if abs(_dot(up, cam_dir)) > 1.0 - EPSILON:
            # view along up: tilt the view direction, not up, so views stay continuous
            if theta == 0.0:
                tilted = EPSILON
            elif theta == math.pi:
                tilted = theta - EPSILON
            else:
                tilted = theta + EPSILON
            cam_dir = [math.sin(tilted) * math.cos(phi), math.sin(tilted) * math.sin(phi),
                       math.cos(tilted)]
        right = _norm(_cross(up, cam_dir))
        cam_up = _cross(cam_dir, right)
        if cam_up == [0.0, 0.0, 0.0]:
            raise LammpsError("Invalid image up vector")
        cam_up = _norm(cam_up)
        delx, dely, delz = (2.0 * (hi[0] - lo[0]), 2.0 * (hi[1] - lo[1]),
                            2.0 * (hi[2] - lo[2]))
        maxdel = max(max(delx, dely), delz)
        zdist = maxdel
        zdist /= math.tan(FOV)
        zdist += 0.5 * (delx * cam_dir[0] + dely * cam_dir[1] + delz * cam_dir[2])
        zdist /= self.zoom
        cam_pos = [cam_dir[0] * zdist, cam_dir[1] * zdist, cam_dir[2] * zdist]
        self.cam_dir, self.cam_right, self.cam_up = cam_dir, right, cam_up
        self.cam_pos_dot_dir = _dot(cam_pos, cam_dir)
        self.key_dir = _light_dir(KEY_LIGHT[0], KEY_LIGHT[1])
        self.fill_dir = _light_dir(FILL_LIGHT[0], FILL_LIGHT[1])
        self.back_dir = _light_dir(BACK_LIGHT[0], BACK_LIGHT[1])
        self.key_half = _norm([self.key_dir[0], self.key_dir[1], 1 + self.key_dir[2]])
        self.specular_hardness = 16.0 * self.shiny
        self.specular_intensity = self.shiny
        # tanPerPixel is negative: every object is drawn with the same pixel width
        if self.ssao:
            if self.random is None:
                self.random = RanMars(self.ssao_seed)   # seed + rank, rank 0
            self.ssao_radius = maxdel * 0.05 * self.ssao_strength
            self.ssao_samples = int(8.0 + 32.0 * self.ssao_strength)
        tan_per_pixel = -(maxdel / float(self.height))
        self.pixel_width = -tan_per_pixel / self.zoom

    # -- the frame --------------------------------------------------------------------------
    def clear(self) -> None:
        npixels = self.width * self.height
        self.depth = np.full(npixels, np.inf)
        self.order = np.full(npixels, np.iinfo(np.int64).max, dtype=np.int64)
        self.normal = np.zeros((npixels, 3))
        self.color = np.zeros((npixels, 3))
        self._best = np.empty(npixels)
        self._first = np.empty(npixels, dtype=np.int64)
        self.drawn = 0   # objects drawn so far: the draw order that breaks depth ties

    def _project(self, x: np.ndarray):
        """Screen position of points x (n, 3) relative to the centre: xmap, ymap and the
        distance from the camera, as each draw_* of image.cpp computes them."""
        xl = [x[:, 0] - self.center[0], x[:, 1] - self.center[1], x[:, 2] - self.center[2]]
        right, up, cam_dir = self.cam_right, self.cam_up, self.cam_dir
        xmap = right[0] * xl[0] + right[1] * xl[1] + right[2] * xl[2]
        ymap = up[0] * xl[0] + up[1] * xl[1] + up[2] * xl[2]
        dist = self.cam_pos_dot_dir - (xl[0] * cam_dir[0] + xl[1] * cam_dir[1]
                                       + xl[2] * cam_dir[2])
        return xmap, ymap, dist

    def _pixel_centre(self, xmap, ymap):
        """The pixel an object is centred on and the fractions it is off that pixel."""
        pw = self.pixel_width
        xf = xmap / pw
        yf = ymap / pw
        xc = np.trunc(xf)
        yc = np.trunc(yf)
        return (xc.astype(np.int64) + self.width // 2, yc.astype(np.int64) + self.height // 2,
                xf - xc, yf - yc)

    def _keep(self, pixel, depth, order) -> np.ndarray:
        """Merge fragments into the depth buffer: a pixel takes the nearest fragment in front
        of the camera, or at equal depth the one drawn first (Image::draw_pixel's test, in
        draw order). Returns the indices of the fragments that won their pixel, whose
        normals and colours the caller stores. The scratch buffers are touched only at the
        fragments' pixels."""
        front = np.flatnonzero(depth >= 0.0)
        pixel, depth, order = pixel[front], depth[front], order[front]
        held_depth = self.depth[pixel]
        best = self._best
        best[pixel] = held_depth
        np.minimum.at(best, pixel, depth)
        best_here = best[pixel]
        nearest = np.flatnonzero(depth == best_here)
        first = self._first
        first[pixel] = np.where(held_depth == best_here, self.order[pixel],
                                np.iinfo(np.int64).max)
        pixel_n, order_n = pixel[nearest], order[nearest]
        np.minimum.at(first, pixel_n, order_n)
        win = nearest[order_n == first[pixel_n]]
        self.depth[pixel[win]] = depth[win]
        self.order[pixel[win]] = order[win]
        return front[win]

    def draw_spheres(self, x: np.ndarray, colors: np.ndarray, diameters: np.ndarray,
                     orders: np.ndarray | None = None) -> None:
        """Image::draw_sphere for many spheres: centres x (n, 3), colours (n, 3), diameters
        (n,); drawn in the order given unless ``orders`` says otherwise."""
        n = len(x)
        if n == 0:
            return
        if orders is None:
            orders = self.drawn + np.arange(n, dtype=np.int64)
            self.drawn += n
        x = np.asarray(x, dtype=np.float64)
        diameters = np.asarray(diameters, dtype=np.float64)
        xmap, ymap, dist = self._project(x)
        radius = 0.5 * diameters
        radsq = radius * radius
        pw = self.pixel_width
        with np.errstate(invalid="ignore"):
            reach_f = np.trunc(radius / pw + 0.5)
        # a sphere of no size, or of none a number can hold, covers no pixel
        drawable = np.isfinite(reach_f) & (reach_f >= 0.0) & np.isfinite(xmap) \
            & np.isfinite(ymap)
        reach = np.where(drawable, reach_f, -2.0).astype(np.int64) + 1
        xc, yc, werr, herr = self._pixel_centre(np.where(drawable, xmap, 0.0),
                                                np.where(drawable, ymap, 0.0))
        # spheres larger than the picture: only the pixels on the picture
        for i in np.flatnonzero(reach > _LARGE_REACH):
            r = int(reach[i])
            dx_range = np.arange(max(-r, -int(xc[i])), min(r, self.width - 1 - int(xc[i])) + 1)
            dy_range = np.arange(max(-r, -int(yc[i])), min(r, self.height - 1 - int(yc[i])) + 1)
            if len(dx_range) and len(dy_range):
                dy, dx = (a.ravel() for a in np.meshgrid(dy_range, dx_range, indexing="ij"))
                self._sphere_fragments(np.array([i]), dx, dy, xc, yc, werr, herr, dist,
                                       radius, radsq, colors, orders)
        # spheres of one pixel reach share one stencil of pixel offsets
        for r in np.unique(reach[(reach >= 0) & (reach <= _LARGE_REACH)]):
            group = np.flatnonzero(reach == r)
            offsets = np.arange(-r, r + 1)
            dy, dx = (a.ravel() for a in np.meshgrid(offsets, offsets, indexing="ij"))
            # a sphere is off its pixel by less than one pixel and reaches less than r - 0.5
            gap_x = np.maximum(np.abs(dx) - 1, 0)
            gap_y = np.maximum(np.abs(dy) - 1, 0)
            reachable = gap_x * gap_x + gap_y * gap_y <= (r - 0.5) ** 2
            dx, dy = dx[reachable], dy[reachable]
            batch = max(1, _FRAGMENTS_PER_BATCH // len(dx))
            for start in range(0, len(group), batch):
                self._sphere_fragments(group[start:start + batch], dx, dy, xc, yc, werr, herr,
                                       dist, radius, radsq, colors, orders)

    def _sphere_fragments(self, idx, dx, dy, xc, yc, werr, herr, dist, radius, radsq, colors,
                          orders) -> None:
        pw = self.pixel_width
        s0 = (dx[None, :] - werr[idx, None]) * pw
        s1 = (dy[None, :] - herr[idx, None]) * pw
        proj = s0 * s0
        proj += s1 * s1
        flat = np.flatnonzero(proj <= radsq[idx, None])
        sphere = flat // len(dx)
        cell = flat - sphere * len(dx)
        atom = idx[sphere]
        ix = xc[atom] + dx[cell]
        iy = yc[atom] + dy[cell]
        on_screen = np.flatnonzero((iy >= 0) & (iy < self.height) & (ix >= 0)
                                   & (ix < self.width))
        flat, atom = flat[on_screen], atom[on_screen]
        s0, s1, proj = s0.ravel()[flat], s1.ravel()[flat], proj.ravel()[flat]
        s2 = np.sqrt(radsq[atom] - proj)
        depth = dist[atom] - s2
        pixel = ix[on_screen] + iy[on_screen] * self.width
        win = self._keep(pixel, depth, orders[atom])
        r = radius[atom[win]]
        self.normal[pixel[win]] = np.stack([s0[win] / r, s1[win] / r, s2[win] / r], axis=1)
        self.color[pixel[win]] = colors[atom[win]]

    def draw_cylinder(self, a, b, color, diameter: float, sflag: int = 3) -> None:
        """Image::draw_cylinder from a to b, with the end spheres sflag asks for (1 the
        first, 2 the second, 3 both)."""
        a = np.asarray(a, dtype=np.float64)
        b = np.asarray(b, dtype=np.float64)
        color = np.asarray(color, dtype=np.float64)
        if sflag % 2:
            self.draw_spheres(a[None, :], color[None, :], np.array([diameter]))
        if sflag // 2:
            self.draw_spheres(b[None, :], color[None, :], np.array([diameter]))
        order = self.drawn
        self.drawn += 1
        radius = 0.5 * diameter
        radsq = radius * radius
        zaxis = [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
        right, up, cam_dir = self.cam_right, self.cam_up, self.cam_dir
        raster_width = abs(_dot(zaxis, right)) + diameter
        raster_height = abs(_dot(zaxis, up)) + diameter
        mid = [(b[0] + a[0]) * 0.5 - self.center[0], (b[1] + a[1]) * 0.5 - self.center[1],
               (b[2] + a[2]) * 0.5 - self.center[2]]
        length = math.sqrt(_dot(zaxis, zaxis))
        zaxis = [v * (1.0 / length) for v in zaxis]
        zmax = length * 0.5
        zmin = -zmax
        xmap = _dot(right, mid)
        ymap = _dot(up, mid)
        dist = self.cam_pos_dot_dir - _dot(mid, cam_dir)
        pw = self.pixel_width
        xf, yf = xmap / pw, ymap / pw
        xc, yc = int(xf), int(yf)
        werr, herr = xf - xc, yf - yc
        xc += self.width // 2
        yc += self.height // 2
        half_w = int((raster_width * 0.5) / pw + 0.5)
        half_h = int((raster_height * 0.5) / pw + 0.5)
        if zaxis == cam_dir or zaxis == [-cam_dir[0], -cam_dir[1], -cam_dir[2]]:
            return
        yaxis = _norm(_cross(zaxis, cam_dir))
        xaxis = _norm(_cross(yaxis, zaxis))
        ldir = [_dot(cam_dir, xaxis), 0.0, _dot(cam_dir, zaxis)]
        lright = _norm([_dot(right, xaxis), _dot(right, yaxis), _dot(right, zaxis)])
        lup = _norm([_dot(up, xaxis), _dot(up, yaxis), _dot(up, zaxis)])
        qa = ldir[0] * ldir[0]
        if qa == 0.0:
            return
        iy, ix = np.meshgrid(np.arange(max(yc - half_h, 0), min(yc + half_h, self.height - 1) + 1),
                             np.arange(max(xc - half_w, 0), min(xc + half_w, self.width - 1) + 1),
                             indexing="ij")
        ix, iy = ix.ravel(), iy.ravel()
        sy = ((iy - yc) - herr) * pw
        sx = ((ix - xc) - werr) * pw
        s0 = lright[0] * sx + lup[0] * sy
        s1 = lright[1] * sx + lup[1] * sy
        s2 = lright[2] * sx + lup[2] * sy
        qb = 2 * ldir[0] * s0
        qc = s0 * s0 + s1 * s1 - radsq
        partial = qb * qb - 4 * qa * qc
        hit = partial >= 0.0
        ix, iy, s0, s1, s2, qb, partial = (v[hit] for v in (ix, iy, s0, s1, s2, qb, partial))
        partial = np.sqrt(partial)
        t = np.maximum((-qb + partial) / (2 * qa), (-qb - partial) / (2 * qa))
        s0 = s0 + t * ldir[0]
        s1 = s1 + t * ldir[1]
        s2 = s2 + t * ldir[2]
        within = (s2 <= zmax) & (s2 >= zmin)
        ix, iy, s0, s1, t = (v[within] for v in (ix, iy, s0, s1, t))
        n0, n1 = s0 / radius, s1 / radius
        # the normal (n0, n1, 0) in camera space
        normal = np.stack([n0 * lright[0] + n1 * lright[1] + 0.0 * lright[2],
                           n0 * lup[0] + n1 * lup[1] + 0.0 * lup[2],
                           n0 * ldir[0] + n1 * ldir[1] + 0.0 * ldir[2]], axis=1)
        depth = dist - t
        pixel = ix + iy * self.width
        win = self._keep(pixel, depth, np.full(len(ix), order, dtype=np.int64))
        self.normal[pixel[win]] = normal[win]
        self.color[pixel[win]] = color

    def draw_box(self, corners, color, diameter: float) -> None:
        """Image::draw_box: the 12 edges of a box from its 8 corners, each a cylinder with
        its end spheres (the 24 spheres drawn in one batch, in their places in the order)."""
        edges = ((0, 1), (2, 3), (0, 2), (1, 3), (0, 4), (1, 5), (2, 6), (3, 7), (4, 5),
                 (6, 7), (4, 6), (5, 7))
        ends = np.array([corners[k] for edge in edges for k in edge], dtype=np.float64)
        start = self.drawn
        sphere_orders = start + np.array([3 * e + k for e in range(12) for k in (0, 1)])
        self.draw_spheres(ends, np.tile(np.asarray(color, dtype=np.float64), (24, 1)),
                          np.full(24, diameter), sphere_orders)
        for e, (i, j) in enumerate(edges):
            self.drawn = start + 3 * e + 2
            self.draw_cylinder(corners[i], corners[j], color, diameter, 0)
        self.drawn = start + 36

    # -- lighting and output ----------------------------------------------------------------
    def pixels(self) -> np.ndarray:
        """The shaded picture as (height, width, 3) bytes, top row first (as written)."""
        out = np.empty((self.width * self.height, 3), dtype=np.uint8)
        out[:] = self.background
        drawn = np.isfinite(self.depth)
        n = self.normal[drawn]
        col = self.color[drawn]

        def lit(direction):
            return _saturate(n[:, 0] * direction[0] + n[:, 1] * direction[1]
                             + n[:, 2] * direction[2])

        key, fill, back = lit(self.key_dir), lit(self.fill_dir), lit(self.back_dir)
        specular = np.power(lit(self.key_half), self.specular_hardness) \
            * self.specular_intensity
        c = col * (0.5 if self.ssao else 0.0)   # ambient light: grey with SSAO, else black
        c = c + col * KEY_LIGHT[2] * key[:, None]
        c = c + KEY_LIGHT[2] * specular[:, None]
        c = c + col * FILL_LIGHT[2] * fill[:, None]
        c = c + col * BACK_LIGHT[2] * back[:, None]
        out[drawn] = (_saturate(c) * 255.0).astype(np.int64).astype(np.uint8)
        if self.ssao:
            self._occlude(out)
        # row 0 of the buffer is the bottom of the picture
        picture = out.reshape(self.height, self.width, 3)[::-1]
        if self.fsaa:
            blocks = picture.reshape(self.height // 2, 2, self.width // 2, 2, 3)
            picture = (blocks.sum(axis=(1, 3), dtype=np.int64) // 4).astype(np.uint8)
        return np.ascontiguousarray(picture)

    def _occlude(self, out: np.ndarray) -> None:
        """Image::compute_SSAO on the shaded pixels ``out`` (buffer order): each drawn pixel
        marches the depth buffer along SSAOSamples directions (jittered by one random number
        per pixel, in pixel order) for the highest horizon within the SSAO radius, and is
        darkened by the mean occlusion. All pixels march together, one step at a time."""
        width, height = self.width, self.height
        npixels = width * height
        depth = np.where(np.isfinite(self.depth), self.depth, -1.0)
        index = np.flatnonzero(depth >= 0.0)
        if len(index) == 0:
            return
        pw = self.pixel_width
        radius = math.trunc(self.ssao_radius / pw + 0.5)
        samples = self.ssao_samples
        del_theta = 2.0 * math.pi / samples
        x, y = index % width, index // width
        cdepth = depth[index]
        # the surface tangent draw_pixel keeps: (normal y, -normal x)
        sx, sy = self.normal[index, 1], -self.normal[index, 0]
        sin_t = -np.sqrt(sx * sx + sy * sy)
        # LAMMPS 22 Jul 2025 draws a jitter for every pixel, drawn or not, in pixel order
        uniform = self.random.uniform
        theta = np.array([uniform() for _ in range(npixels)])[index] * (math.pi / 12.0)
        ao = np.zeros(len(index))
        for _ in range(samples):
            hx, hy = np.cos(theta), np.sin(theta)
            theta = theta + del_theta
            scaled_sin_t = sin_t * (hx * sy + hy * sx)
            ex = np.clip(x + np.trunc(hx * radius).astype(np.int64), 0, width - 1)
            ey = np.clip(y + np.trunc(hy * radius).astype(np.int64), 0, height - 1)
            along_x = np.abs(hx) > np.abs(hy)
            step_x = np.where(hx > 0, 1, -1)
            step_y = np.where(hy > 0, width, -width)
            small = np.where(along_x, step_x, step_y)
            large = np.where(along_x, step_y, step_x)
            with np.errstate(divide="ignore"):   # the other branch's ratio may divide by 0
                delta = np.where(along_x, np.abs(hy / hx), np.abs(hx / hy))
            len_incr = np.sqrt(1 + delta * delta) * pw
            end = ex + ey * width
            ind = index + small
            length = len_incr.copy()
            err = delta.copy()
            over = err >= 1.0
            ind[over] += large[over]
            err[over] -= 1.0
            min_peak = np.full(len(index), -1.0)
            peak_len = np.zeros(len(index))
            active = np.flatnonzero(((small > 0) & (ind <= end)) | ((small < 0) & (ind >= end)))
            while len(active):
                i = ind[active]
                inside = (i >= 0) & (i < npixels)
                active, i = active[inside], i[inside]
                here = depth[i]
                lower = (min_peak[active] < 0) | ((here >= 0) & (here < min_peak[active]))
                min_peak[active[lower]] = here[lower]
                peak_len[active[lower]] = length[active[lower]]
                ind[active] += small[active]
                length[active] += len_incr[active]
                err[active] += delta[active]
                over = active[err[active] >= 1.0]
                ind[over] += large[over]
                err[over] -= 1.0
                s_ = small[active]
                e_ = end[active]
                i = ind[active]
                active = active[((s_ > 0) & (i <= e_)) | ((s_ < 0) & (i >= e_))]
            horizon = np.arctan((cdepth - min_peak) / np.where(peak_len > 0, peak_len, 1.0))
            ao += np.where(peak_len > 0, _saturate(np.sin(horizon) - scaled_sin_t),
                           _saturate(-scaled_sin_t))
        ao /= float(samples)
        shade = out[index].astype(np.float64) * (1.0 - ao)[:, None]
        out[index] = shade.astype(np.int64).astype(np.uint8)

