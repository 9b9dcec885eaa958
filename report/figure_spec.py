"""A figure before it is drawn, so that a caller can draw, save and close one
at a time: its kind (plot_runs names files after it), its name in the
report, and draw(title), which returns (fig, title, caption, sources,
provenance); title, when given, replaces the figure's own main title."""

from collections import namedtuple

Figure = namedtuple("Figure", "kind name draw")
