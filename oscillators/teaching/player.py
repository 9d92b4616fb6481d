"""A sweep shown with matplotlib's own HTML animation player (``to_jshtml``).

Each frame of a :class:`~oscillators.teaching.sweep.Sweep` is the explorer's figure,
rendered once at a small resolution. The frames become an
:class:`~matplotlib.animation.ArtistAnimation` of ``figimage`` artists, which place the
rendered pixels unresampled in a figure of exactly their size, and matplotlib's
:class:`~matplotlib.animation.HTMLWriter` (what ``Animation.to_jshtml`` uses; called
directly here to pass the JPEG quality) writes its self-contained player: the frames
embedded as JPEG, a slider and buttons, a few lines of JavaScript, nothing to fetch. JPEG
because the frames are large: a PNG frame of a streamline plot at 60 dpi is about 70 kB, a
JPEG one 35 kB, and a page with two players must stay below 3 MB. Three things are changed in
its HTML, and checked to be there so that a new matplotlib cannot slip past: the ``<link>``
to Font Awesome on a CDN is removed (the book theme serves Font Awesome itself, and the
pages must not leave the machine), the frame ``<img>`` gets alt text and the slider a label
(an accessibility audit requires both).

Examples
--------
>>> import ipywidgets as w
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import matplotlib.pyplot as plt
>>> from oscillators.teaching.sweep import sweep
>>> def draw(a):
...     fig, ax = plt.subplots(figsize=(2, 1))
...     ax.plot([0, 1], [0, a])
...     return fig
>>> p = player(sweep(draw, [w.FloatSlider(min=0, max=1, step=0.5, description="a")]),
...            alt="a line of slope a")
>>> p.values, p.size, "cdn" in p.html, 'alt="a line of slope a' in p.html
((0.0, 0.5, 1.0), (120, 60), False, True)
>>> 'aria-label="a: the frame shown' in p.html
True
"""

from __future__ import annotations

import html
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import ArtistAnimation, HTMLWriter
from matplotlib.figure import Figure

from oscillators.teaching.sweep import FAILURE, Sweep

__all__ = ["Player", "player", "render"]

_FONT_AWESOME = re.compile(r'<link rel="stylesheet"\s+href="https://[^"]*font-awesome[^"]*">')
_FRAME_IMG = '<img id="_anim_img'
_SLIDER = '<input id="_anim_slider'
# what to_jshtml must not depend on: a tight bbox or another dpi would change the frame size
_RC = {"savefig.dpi": "figure", "savefig.bbox": "standard", "savefig.pad_inches": 0.0,
       "savefig.transparent": False, "animation.embed_limit": 8.0,
       "animation.frame_format": "jpeg"}
_JPEG_QUALITY = 85


@dataclass(frozen=True)
class Player:
    """matplotlib's HTML player of a sweep; shown as HTML in a notebook or a page.

    Attributes
    ----------
    label : str
        The parameter the slider moves.
    values : tuple
        Its value in each frame, in order.
    size : (int, int)
        Width and height of a frame in pixels.
    alt : str
        The alt text of the frame image.
    html : str
        The player: frames, slider, script and style, self-contained.
    """

    label: str
    values: tuple
    size: tuple[int, int]
    alt: str
    html: str = field(repr=False)

    def _repr_html_(self) -> str:
        return self.html


def render(sweep: Sweep, *, dpi: float = 60.0) -> list[np.ndarray]:
    """The frames of ``sweep`` as RGBA pixel arrays, all of one size.

    A message frame (a value the drawing fails for) is given the size of the others.

    Parameters
    ----------
    sweep : Sweep
        What to draw.
    dpi : float
        Resolution of the frames, > 0.
    """
    if not isinstance(dpi, int | float) or not np.isfinite(dpi) or dpi <= 0:
        raise ValueError(f"dpi must be a finite number > 0, got {dpi!r}")
    frames: list[np.ndarray | None] = []
    size = None
    for value in sweep.values:  # one figure open at a time
        fig = sweep.frame(value)
        try:
            if any(t.get_gid() == FAILURE for t in fig.texts):
                frames.append(None)  # drawn below, at the size of the others
                continue
            size = size if size is not None else fig.get_size_inches()
            frames.append(_pixels(fig, dpi))
        finally:
            plt.close(fig)
    if size is None:
        raise ValueError(f"no value of the sweep over {sweep.label} could be drawn")
    for k, value in enumerate(sweep.values):
        if frames[k] is None:
            fig = sweep.frame(value)
            fig.set_size_inches(size)
            frames[k] = _pixels(fig, dpi)
            plt.close(fig)
    shapes = {f.shape for f in frames}
    if len(shapes) != 1:
        raise ValueError(f"the frames over {sweep.label} differ in size: {sorted(shapes)}")
    return frames


def _pixels(fig: Figure, dpi: float) -> np.ndarray:
    fig.set_dpi(dpi)
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


def player(sweep: Sweep, *, alt: str, dpi: float = 60.0, fps: float = 4.0) -> Player:
    """matplotlib's HTML player of the frames of ``sweep``.

    Parameters
    ----------
    sweep : Sweep
        The frames.
    alt : str
        What the figure shows (non-empty); the frame image's alt text adds the range of
        the parameter.
    dpi : float
        Resolution of the frames.
    fps : float
        Frames per second when the reader presses play, > 0.
    """
    if not isinstance(alt, str) or not alt.strip():
        raise ValueError(f"alt must be a non-empty text saying what the figure shows, got {alt!r}")
    if not isinstance(fps, int | float) or not np.isfinite(fps) or fps <= 0:
        raise ValueError(f"fps must be a finite number > 0, got {fps!r}")
    frames = render(sweep, dpi=dpi)
    height, width = frames[0].shape[:2]
    with mpl.rc_context(_RC):
        fig = plt.figure(figsize=(width / dpi, height / dpi), dpi=dpi)
        try:
            images = [[fig.figimage(f, origin="upper", resize=False)] for f in frames]
            animation = ArtistAnimation(fig, images, interval=1000 / fps, repeat=False)
            with tempfile.TemporaryDirectory() as tmp:
                out = Path(tmp, "player.html")
                animation.save(out, writer=HTMLWriter(fps=fps, embed_frames=True,
                                                      default_mode="once"),
                               savefig_kwargs={"pil_kwargs": {"quality": _JPEG_QUALITY}})
                page = out.read_text()
        finally:
            plt.close(fig)
    if not _FONT_AWESOME.search(page) or _FRAME_IMG not in page or _SLIDER not in page:
        raise RuntimeError("matplotlib's jshtml player changed: check oscillators.teaching.player")
    first, last = sweep.readout(sweep.values[0]), sweep.readout(sweep.values[-1])
    full_alt = (f"{alt.strip().rstrip('.')}; {len(frames)} frames from {first} to {last}, "
                "chosen with the slider below")
    slider = f"{sweep.label}: the frame shown, from {first} to {last}"
    page = (_FONT_AWESOME.sub("", page)
            .replace(_FRAME_IMG, f'<img alt="{html.escape(full_alt)}" id="_anim_img', 1)
            .replace(_SLIDER, f'<input aria-label="{html.escape(slider)}" id="_anim_slider', 1))
    return Player(label=sweep.label, values=sweep.values, size=(width, height), alt=full_alt,
                  html=page)
