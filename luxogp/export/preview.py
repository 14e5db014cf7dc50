"""Previews a person can look at without a DCC, rendered on the CPU with pybullet's TinyRenderer.

* ``gif_bytes``: the clips one after the other, each frame captioned with the
  clip and the time; frame delays keep the GIF's clock on the motion's.
* ``filmstrip_bytes``: per clip, poses at even intervals overlaid on one
  side view (older poses fainter), drawn on axes in metres with
  the goal marked: the stroboscopic figure of the paper (GP-97, Figure 3).

The renderer needs no display and no GPU: a DIRECT client holds one
visual-only body per URDF visual, posed from the recorded link transforms.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence

import numpy as np

from luxogp.export.environment import GROUND_RGBA, MARKER_RGBA, MARKER_SIZE, ground_square
from luxogp.export.formats import ExportOptions
from luxogp.export.motion import Motion
from luxogp.export.transforms import compose, quat_from_rpy

FOV = 35.0  # degrees, vertical
TELEPHOTO = 40.0  # m from the camera to the side view's target
BACKGROUND = (235, 238, 242)
CLIP_PAUSE = 0.5  # s the GIF holds the last frame of each clip


class _Scene:
    """A pybullet DIRECT client with the character's visuals, a floor and a goal marker."""

    def __init__(self, motions: Sequence[Motion], ground: bool = True, marker: bool = True) -> None:
        from luxogp.sim.bullet import pb

        self.pb = pb
        self.cid = pb.connect(pb.DIRECT)
        try:
            self._build(motions, ground, marker)
        except Exception:
            self.close()
            raise

    def _build(self, motions: Sequence[Motion], ground: bool, marker: bool) -> None:
        pb, cid = self.pb, self.cid
        ch = motions[0].character
        self.visual_bodies: list[tuple[int, int]] = []  # (link index, body)
        self._offsets: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # body -> visual origin in its link
        for i, link in enumerate(motions[0].links):
            for v in ch.links[link].visuals:
                self.visual_bodies.append((i, self._body(self._shape(v), v.xyz, quat_from_rpy(v.rpy))))
        self.character_ids = {b for _, b in self.visual_bodies}
        self.prop_ids: dict[str, int] = {}  # the task's props (limbo's pole), placed per clip
        for placed in motions[0].props:
            prop = placed.prop
            if prop.shape == "cylinder":
                shape = pb.createVisualShape(pb.GEOM_CYLINDER, radius=prop.size[0], length=prop.size[1],
                                             rgbaColor=prop.rgba, physicsClientId=cid)
            else:
                shape = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[v / 2 for v in prop.size],
                                             rgbaColor=prop.rgba, physicsClientId=cid)
            self.prop_ids[prop.name] = self._body(shape)
        self.marker_ids: list[int] = []
        if ground:
            cx, cy, half = ground_square(motions)
            shape = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[half, half, 0.005], rgbaColor=GROUND_RGBA,
                                         physicsClientId=cid)
            pb.resetBasePositionAndOrientation(self._body(shape), (cx, cy, -0.005), (0, 0, 0, 1),
                                               physicsClientId=cid)
        if marker:
            for angle in (math.pi / 4, -math.pi / 4):
                shape = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[s / 2 for s in MARKER_SIZE],
                                             rgbaColor=MARKER_RGBA, visualFramePosition=(0, 0, MARKER_SIZE[2] / 2),
                                             visualFrameOrientation=pb.getQuaternionFromEuler((0, 0, angle)),
                                             physicsClientId=cid)
                self.marker_ids.append(self._body(shape))

    def _shape(self, v) -> int:
        pb, cid = self.pb, self.cid
        common = dict(rgbaColor=v.rgba, physicsClientId=cid)
        if v.kind == "box":
            return pb.createVisualShape(pb.GEOM_BOX, halfExtents=[s / 2 for s in v.size], **common)
        if v.kind == "cylinder":
            return pb.createVisualShape(pb.GEOM_CYLINDER, radius=v.size[0], length=v.size[1], **common)
        if v.kind == "sphere":
            return pb.createVisualShape(pb.GEOM_SPHERE, radius=v.size[0], **common)
        return pb.createVisualShape(pb.GEOM_MESH, fileName=str(v.mesh), meshScale=list(v.scale), **common)

    def _body(self, shape: int, offset=(0.0, 0.0, 0.0), rotation=(0.0, 0.0, 0.0, 1.0)) -> int:
        body = self.pb.createMultiBody(0, -1, shape, physicsClientId=self.cid)
        self._offsets[body] = (np.asarray(offset, dtype=float), np.asarray(rotation, dtype=float))
        return body

    def pose(self, motion: Motion, frame: int) -> None:
        """Put every visual where its link is at ``frame`` (and the marker at the goal)."""
        self.pose_links(motion.world_pos[frame], motion.world_quat[frame])
        self.place_surroundings(motion)

    def pose_links(self, world_pos: np.ndarray, world_quat: np.ndarray) -> None:
        """Put every visual where its link is, from the link frames (``[link]``) of one pose."""
        pb, cid = self.pb, self.cid
        for link, body in self.visual_bodies:
            # The visual's URDF origin is applied here, so that every pose comes from one place.
            offset, rotation = self._offsets[body]
            pos, quat = compose(world_pos[link], world_quat[link], offset, rotation)
            pb.resetBasePositionAndOrientation(body, pos.tolist(), quat.tolist(), physicsClientId=cid)

    def place_surroundings(self, motion: Motion) -> None:
        """The goal marker at the clip's goal, and the task's props where its case put them."""
        pb, cid = self.pb, self.cid
        for placed in motion.props:
            if placed.prop.name in self.prop_ids:
                pb.resetBasePositionAndOrientation(self.prop_ids[placed.prop.name], list(placed.position),
                                                   list(placed.quaternion), physicsClientId=cid)
        for body in self.marker_ids:
            pb.resetBasePositionAndOrientation(body, motion.goal_point, (0, 0, 0, 1), physicsClientId=cid)

    def hide_character(self) -> None:
        for _, body in self.visual_bodies:
            self.pb.resetBasePositionAndOrientation(body, (0, 0, -100.0), (0, 0, 0, 1), physicsClientId=self.cid)

    def render(self, view: list[float], projection: list[float], width: int, height: int,
               segmentation: bool = False, shadow: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
        pb = self.pb
        flags = 0 if segmentation else pb.ER_NO_SEGMENTATION_MASK
        _, _, rgba, _, seg = pb.getCameraImage(width, height, view, projection, renderer=pb.ER_TINY_RENDERER,
                                               shadow=int(shadow), lightDirection=(0.4, -0.6, 1.0), flags=flags,
                                               physicsClientId=self.cid)
        image = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[..., :3]
        mask = np.asarray(seg, dtype=np.int64).reshape(height, width) if segmentation else None
        return image, mask

    def close(self) -> None:
        if self.cid is not None and self.pb.isConnected(self.cid):
            self.pb.disconnect(self.cid)
        self.cid = None


# --------------------------------------------------------------------------- cameras


def _frame_of(motions: Sequence[Motion], headings: Sequence[np.ndarray] | None = None):
    """Heading, side and the bounds of everything shown, in heading/side/up coordinates
    (with ``headings``, one per motion: each motion's along its own)."""
    ch = motions[0].character
    heading = _start_heading(motions[0])
    side = np.array([-heading[1], heading[0], 0.0])
    origin = np.array([ch.start_position[0], ch.start_position[1], 0.0])
    headings = headings if headings is not None else [heading] * len(motions)
    pts = [np.vstack([m.world_pos.reshape(-1, 3), np.array([m.goal_point])]) for m in motions]
    along = np.concatenate([(p - origin) @ h for p, h in zip(pts, headings, strict=True)])
    up = max(float(p[:, 2].max()) for p in pts)
    lo = np.array([along.min() - 0.12, 0.0])
    hi = np.array([along.max() + 0.12, max(0.3, up + 0.08)])
    return origin, heading, side, lo, hi


def _start_heading(motion: Motion) -> np.ndarray:
    """The unit vector the character faces at the start, on the floor."""
    return np.array([math.cos(motion.character.start_yaw), math.sin(motion.character.start_yaw), 0.0])


def goal_heading(motion: Motion) -> np.ndarray:
    """The direction from the start to the clip's goal, or the start heading for a goal straight ahead."""
    ch = motion.character
    heading = _start_heading(motion)
    to_goal = np.array([*motion.goal_point[:2], 0.0]) - np.array([*ch.start_position[:2], 0.0])
    norm = float(np.linalg.norm(to_goal))
    if norm == 0.0 or abs(heading[0] * to_goal[1] - heading[1] * to_goal[0]) <= 1e-9 * norm:
        return heading  # on the heading's line: the same camera as ever
    return to_goal / norm


def perspective_camera(motions: Sequence[Motion], width: int, height: int):
    from luxogp.sim.bullet import pb

    origin, heading, side, lo, hi = _frame_of(motions)
    centre = (lo + hi) / 2
    target = origin + heading * centre[0] + np.array([0.0, 0.0, centre[1] * 0.8])
    half_v = math.tan(math.radians(FOV) / 2)
    span_w, span_h = (hi - lo) * 1.15
    distance = max(span_h / 2 / half_v, span_w / 2 / (half_v * width / height)) + 0.15
    direction = -side + 0.3 * heading + 0.35 * np.array([0.0, 0.0, 1.0])
    eye = target + distance * direction / np.linalg.norm(direction)
    view = pb.computeViewMatrix(eye.tolist(), target.tolist(), [0, 0, 1])
    projection = pb.computeProjectionMatrixFOV(FOV, width / height, 0.02, 20.0)
    return view, projection


def side_camera(motions: Sequence[Motion], width: int, headings: Sequence[np.ndarray] | None = None):
    """Near-side views, one per clip across the way to its goal (a telephoto lens far away:
    TinyRenderer draws nothing through a true orthographic matrix); returns (views, projection,
    height, extent in metres along the way and up), the extent the same for every clip."""
    from luxogp.sim.bullet import pb

    headings = headings if headings is not None else [goal_heading(m) for m in motions]
    origin, _, _, lo, hi = _frame_of(motions, headings)
    height = max(48, round(width * (hi[1] - lo[1]) / (hi[0] - lo[0])))
    centre = (lo + hi) / 2
    views = []
    for heading in headings:
        side = np.array([-heading[1], heading[0], 0.0])
        target = origin + heading * centre[0] + np.array([0.0, 0.0, centre[1]])
        eye = target - TELEPHOTO * side
        views.append(pb.computeViewMatrix(eye.tolist(), target.tolist(), [0, 0, 1]))
    fov = math.degrees(2 * math.atan((hi[1] - lo[1]) / 2 / TELEPHOTO))
    projection = pb.computeProjectionMatrixFOV(fov, width / height, TELEPHOTO - 2.0, TELEPHOTO + 2.0)
    return views, projection, height, (lo[0], hi[0], lo[1], hi[1])


# --------------------------------------------------------------------------- GIF


#: pixels a GIF preview may hold over all its frames (500 frames of 480 x 320: six 3 s clips at 24 fps fit): past
#: it, every k-th frame is kept, each shown for k frames' time, so that a large or long preview stays within
#: memory and time (pybullet's CPU renderer takes about 0.3-0.7 us a pixel: under a minute)
MAX_GIF_PIXELS = 500 * 480 * 320


def frame_stride(motions: Sequence[Motion], width: int, height: int) -> int:
    """Every how many frames the GIF keeps one: 1 unless the frames would exceed :data:`MAX_GIF_PIXELS`."""
    pixels = sum(m.n_frames for m in motions) * width * height
    return max(1, math.ceil(pixels / MAX_GIF_PIXELS))


#: frames a preview must have before it is rendered on several processes (starting them costs about a second)
PARALLEL_FRAMES = 96

_renderer: tuple[_Scene, Sequence[Motion]] | None = None  # a rendering process's scene (_start_renderer)


def _start_renderer(motions: Sequence[Motion], ground: bool, marker: bool) -> None:
    global _renderer
    _renderer = (_Scene(motions, ground, marker), motions)


def _render_frame(item: tuple) -> np.ndarray:
    """One GIF frame in a rendering process: (clip, frame, view, projection, width, height) -> RGB pixels."""
    assert _renderer is not None
    scene, motions = _renderer
    clip, frame, view, projection, width, height = item
    scene.pose(motions[clip], frame)
    return scene.render(view, projection, width, height)[0]


def _not_rendered(item: tuple, reason: str) -> None:
    return None


def render_frames(motions: Sequence[Motion], frames: Sequence[tuple[int, int]], view, projection, width: int,
                  height: int, ground: bool, marker: bool, workers: int = 1) -> list[np.ndarray]:
    """The pixels of ``frames`` ((clip, frame) pairs), on ``workers`` processes when there are enough frames to
    be worth it: the same pixels either way (a frame a process failed to render is rendered here)."""
    items = [(c, f, view, projection, width, height) for c, f in frames]
    out: list[np.ndarray | None] = [None] * len(items)
    if workers > 1 and len(items) >= PARALLEL_FRAMES:
        from luxogp.search.pool import SupervisedPool, WorkerError

        try:
            pool = SupervisedPool(workers, _render_frame, _not_rendered, init=_start_renderer,
                                  init_args=(list(motions), ground, marker), time_limit=120.0, retries=1)
        except (WorkerError, OSError):
            pool = None
        if pool is not None:
            try:
                size = math.ceil(len(items) / workers)
                out = pool.map(items, [list(range(i, min(i + size, len(items)))) for i in range(0, len(items), size)])
            except WorkerError:
                out = [None] * len(items)
            finally:
                pool.close()
    missing = [i for i, image in enumerate(out) if image is None]
    if missing:
        scene = _Scene(motions, ground, marker)
        try:
            for i in missing:
                clip, frame = frames[i]
                scene.pose(motions[clip], frame)
                out[i] = scene.render(view, projection, width, height)[0]
        finally:
            scene.close()
    return out  # type: ignore[return-value]


def gif_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    """An animated GIF of every clip in turn, captioned, looping (every k-th frame past :data:`MAX_GIF_PIXELS`);
    its frames rendered on ``options.workers`` processes."""
    from PIL import Image, ImageDraw

    width, height = options.width, options.height
    stride = frame_stride(motions, width, height)
    view, projection = perspective_camera(motions, width, height)
    font = _font(max(11, height // 22))
    wanted = [(c, f) for c, motion in enumerate(motions) for f in range(0, motion.n_frames, stride)]
    pixels = render_frames(motions, wanted, view, projection, width, height, options.ground, options.goal_marker,
                           options.workers)
    frames: list[Image.Image] = []
    for (c, f), rgb in zip(wanted, pixels, strict=True):
        image = Image.fromarray(rgb)
        ImageDraw.Draw(image).text((8, 6), f"{motions[c].name}   t = {motions[c].times[f]:.2f} s",
                                   fill=(30, 30, 30), font=font)
        frames.append(image)
    delays: list[int] = []
    for motion in motions:
        delays += _delays(motion.n_frames, motion.fps, stride)
        delays[-1] += round(CLIP_PAUSE * 100) * 10
    # One palette for the whole animation, from frames sampled across it: no colour flicker
    # between frames, and mapping a frame onto a given palette is ~50x cheaper than a median cut.
    sample = frames[:: max(1, len(frames) // 16)]
    strip = Image.new("RGB", (width, height * len(sample)))
    for i, frame in enumerate(sample):
        strip.paste(frame, (0, i * height))
    shared = strip.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
    palette = [frame.quantize(palette=shared, dither=Image.Dither.NONE) for frame in frames]
    out = io.BytesIO()
    palette[0].save(out, format="GIF", save_all=True, append_images=palette[1:], duration=delays, loop=0,
                    disposal=1, optimize=False)
    return out.getvalue()


def _delays(n_frames: int, fps: float, stride: int = 1) -> list[int]:
    """Per-frame delays in ms (GIF counts in centiseconds) that add up to the clip's real time: each kept frame
    (every ``stride``-th) is shown until the next one, the last until the clip's end."""
    ticks = [round(100 * f / fps) for f in (*range(0, n_frames, stride), n_frames)]
    return [10 * max(1, b - a) for a, b in zip(ticks, ticks[1:])]


def _font(size: int):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1 has only the small bitmap font
        return ImageFont.load_default()


# --------------------------------------------------------------------------- filmstrip


def pose_interval(motion: Motion, max_poses: int = 10) -> int:
    """Frames between overlaid poses: a round time (0.1, 0.125, 0.2, 0.25, 0.5, 1 s...) giving at most ``max_poses``."""
    for whole in (True, False):  # prefer a time that is a whole number of frames
        for seconds in (0.1, 0.125, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 60.0):
            frames = max(1, round(seconds * motion.fps))
            if whole and abs(frames - seconds * motion.fps) > 1e-6:
                continue
            if (motion.n_frames - 1) / frames + 1 <= max_poses:
                return frames
    return max(1, (motion.n_frames - 1) // (max_poses - 1))


APEX_RISE = 0.01  # m: a flight whose base rises this much above its start height gets a pose at its apex
MAX_APEXES = 8


def apex_frames(motion: Motion, rise: float = APEX_RISE, limit: int = MAX_APEXES) -> list[int]:
    """The frames at which the base is highest in each of its flights (each time it rises past ``rise`` above
    its start height, one still up at the clip's end included): poses at a round interval miss the hops, these
    show them (the ``limit`` highest, in time order)."""
    z = motion.world_pos[:, 0, 2]  # the root link: the base
    up = z > z[0] + rise
    apexes: list[int] = []
    k = 0
    while k < len(z):
        if up[k]:
            end = k
            while end < len(z) and up[end]:
                end += 1
            apexes.append(k + int(np.argmax(z[k:end])))
            k = end
        k += 1
    return sorted(sorted(apexes, key=lambda f: -z[f])[:limit])


def pose_frames(motion: Motion, max_poses: int = 10) -> list[int]:
    """The frames overlaid in a filmstrip: every ``pose_interval`` frames, the last, and each flight's apex."""
    frames = list(range(0, motion.n_frames, pose_interval(motion, max_poses)))
    if frames[-1] != motion.n_frames - 1:
        frames.append(motion.n_frames - 1)
    return sorted(set(frames) | set(apex_frames(motion)))


GHOST_RGB = np.array([40.0, 110.0, 230.0])  # the tint of a key pose drawn over the motion
GHOST_ALPHA = 0.45


def filmstrip_image(scene: _Scene, motion: Motion, view, projection, width: int, height: int) -> np.ndarray:
    """Poses of one clip overlaid on its background, the oldest faintest; its ghosts (key poses) tinted on top."""
    frames = pose_frames(motion)
    scene.pose(motion, 0)
    scene.hide_character()
    background, _ = scene.render(view, projection, width, height, shadow=False)  # the floor is edge-on
    out = background.astype(float)
    ids = np.array(sorted(scene.character_ids))
    for k, f in enumerate(frames):
        scene.pose(motion, f)
        image, mask = scene.render(view, projection, width, height, segmentation=True, shadow=False)
        on = np.isin(mask & ((1 << 24) - 1), ids)
        alpha = 0.25 + 0.75 * (k / max(1, len(frames) - 1)) ** 1.5
        out[on] = alpha * image[on] + (1 - alpha) * out[on]
    for ghost in motion.ghosts:
        scene.pose_links(ghost.world_pos, ghost.world_quat)
        image, mask = scene.render(view, projection, width, height, segmentation=True, shadow=False)
        on = np.isin(mask & ((1 << 24) - 1), ids)
        shade = image[on].mean(axis=1, keepdims=True) / 255.0  # keep the shading, in the ghost's tint
        out[on] = GHOST_ALPHA * (0.5 + 0.5 * shade) * GHOST_RGB + (1 - GHOST_ALPHA) * out[on]
    return out.round().astype(np.uint8)


def filmstrip_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    """A PNG with one strip of overlaid poses per clip, on axes in metres."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    width = min(max(round(1.6 * options.width), 480), 2000)  # the figure is 1,000 px wide: more would be lost
    headings = [goal_heading(m) for m in motions]
    views, projection, height, extent = side_camera(motions, width, headings)
    scene = _Scene(motions, options.ground, options.goal_marker)
    try:
        strips = [filmstrip_image(scene, m, view, projection, width, height)
                  for m, view in zip(motions, views, strict=True)]
    finally:
        scene.close()
    aspect = height / width
    fig, axes = plt.subplots(len(motions), 1, figsize=(10, 10 * aspect * len(motions) + 0.9 * len(motions)),
                             squeeze=False, constrained_layout=True)
    origin = np.array(motions[0].character.start_position[:2])
    for ax, motion, strip, heading in zip(axes[:, 0], motions, strips, headings, strict=True):
        ax.imshow(strip, extent=extent, origin="upper", interpolation="lanczos")
        heading = heading[:2]
        goal = float((np.array(motion.goal_point[:2]) - origin) @ heading)
        ax.axvline(goal, color="tab:red", lw=0.8, ls="--")
        for ghost in motion.ghosts:  # label each key pose above its highest point
            top = int(np.argmax(ghost.world_pos[:, 2]))
            along = float((ghost.world_pos[top, :2] - origin) @ heading)
            ax.annotate(ghost.label, (along, float(ghost.world_pos[top, 2])), xytext=(0, 6),
                        textcoords="offset points", ha="center", fontsize=8, color=GHOST_RGB / 255.0)
        ax.set_ylabel("height (m)")
        step = pose_interval(motion) / motion.fps
        s = motion.summary
        result = f", final distance {100 * s['final_distance']:.1f} cm" if s.get("final_distance") is not None else ""
        keys = ", key poses in blue" if motion.ghosts else ""
        apexes = " and at each hop's apex" if apex_frames(motion) else ""
        ax.set_title(f"{motion.name}: goal {motion.goal:.3f} m (dashed), poses every {step:.3g} s{apexes}{keys}"
                     f"{result}", fontsize=10)
    turned = any(not np.array_equal(h, _start_heading(m)) for m, h in zip(motions, headings, strict=True))
    axes[-1, 0].set_xlabel("distance toward the goal (m)" if turned else "distance along the start heading (m)")
    out = io.BytesIO()
    fig.savefig(out, format="png", dpi=100)
    plt.close(fig)
    return out.getvalue()
