"""Pictures of task structures and schedules.

- :func:`to_dot`: Graphviz DOT source of a structure (no binary needed);
- :func:`render`: SVG or PNG bytes through a Graphviz layout engine;
- :func:`gantt`: an SVG Gantt chart of a schedule, one lane per agent;
- :func:`available_renderer`: which engine :func:`render` would run, or None.
"""

from taems.viz.dot import to_dot
from taems.viz.gantt import gantt
from taems.viz.render import RenderError, available_renderer, render

__all__ = ["to_dot", "render", "gantt", "available_renderer", "RenderError"]
