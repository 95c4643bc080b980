"""The grasp explorer's controls and outputs (ipywidgets), on :mod:`softgrasp.explore.model`.

The page of the chapter ``explore_grasp`` and of ``softgrasp explore`` (served by Voila). Units at
this edge are the paper's: degrees, mm, g. Every control change calls :meth:`Explorer.update`,
which converts to SI, runs :func:`softgrasp.explore.model.evaluate` and redraws the 3D view
(:class:`softgrasp.explore.view.GraspView`: only the contacts and fingers change); an invalid combination shows its one-line message in the page. The
"optimise" button runs :func:`softgrasp.grasp.ga.optimize` (objective ``eta``, the contacts below
the equator, where the fingers reach) with a progress bar and moves the controls to the optimum.
Tests set a control's ``value`` and read :attr:`Explorer.outcome` or the page's HTML; each widget
carries a CSS class ``sg-<name>`` so a browser test can find it.
"""

from __future__ import annotations

import math
from contextlib import contextmanager

import ipywidgets as w
import numpy as np
from IPython.display import display

from softgrasp import validate
from softgrasp.explore import model as explore
from softgrasp.explore.view import GraspView
from softgrasp.grasp import matrix

_DEG = math.pi / 180.0


def _slider(name, description, value, lo, hi, step, fmt=".2f"):
    s = w.FloatSlider(value=value, min=lo, max=hi, step=step, description=description, readout_format=fmt,
                      continuous_update=False, style={"description_width": "9em"},
                      layout=w.Layout(width="30em"))
    s.add_class(f"sg-{name}")
    return s


class Explorer:
    """The live explorer: ``Explorer().widget`` is the whole page (``display`` it, or :meth:`show`)."""

    def __init__(self, settings: explore.Settings | None = None, seed: int = 1):
        s = settings or explore.Settings()
        self.outcome = explore.Outcome()
        self.view3d = GraspView()
        self._hold = False
        n = s.fingers
        self.fingers = w.IntSlider(value=n, min=validate.RANGES["fingers"].lo, max=validate.RANGES["fingers"].hi, description="fingers",
                                   continuous_update=False, style={"description_width": "9em"})
        self.layout = w.ToggleButtons(options=explore.LAYOUTS, value=s.layout, description="layout",
                                      style={"description_width": "9em", "button_width": "7em"})
        self.tilt = _slider("tilt", "tilt alpha (deg)", math.degrees(s.tilt), 0.0, 180.0, 0.05)
        self.spread = _slider("spread", "spread (deg)", math.degrees(s.spread), 0.0, 360.0 / (n - 1), 0.05)
        a0, b0 = explore.symmetric_layout(n, s.tilt, s.spread) if s.layout == "symmetric" else (s.alpha, s.beta)
        self.alphas = [_slider(f"alpha-{i}", f"alpha {i + 1} (deg)", 90.0, 0.0, 180.0, 0.05)
                       for i in range(validate.RANGES["fingers"].hi)]
        self.betas = [_slider(f"beta-{i}", f"beta {i + 1} (deg)", 0.0, -180.0, 180.0, 0.05)
                      for i in range(validate.RANGES["fingers"].hi)]
        self._set_free(a0, b0)
        self.shape = w.Dropdown(options=explore.SHAPES, value=s.shape, description="object",
                                style={"description_width": "9em"})
        self.radius = w.FloatText(value=round(s.radius * 1e3, 6), description="radius (mm)",
                                  style={"description_width": "9em"})
        self.mass = w.FloatText(value=round(s.mass * 1e3, 6), description="mass (g)",
                                style={"description_width": "9em"})
        self.mu = _slider("mu", "friction mu", s.mu, 0.05, 1.5, 0.01)
        self.variant = w.Dropdown(options=matrix.VARIANTS, value=s.variant, description="G variant",
                                  style={"description_width": "9em"})
        self.epsilon = w.Dropdown(options=explore.EPSILON_NORMS, value=s.epsilon, description="epsilon",
                                  style={"description_width": "9em"})
        self.seed = w.IntText(value=seed, description="GA seed", style={"description_width": "9em"})
        self.optimise_button = w.Button(description="optimise", button_style="primary", icon="cogs")
        self.progress = w.IntProgress(value=0, min=0, max=1, description="GA", style={"description_width": "3em"})
        self.view = w.Image(format="png", layout=w.Layout(width="430px"))
        self.summary = w.HTML()
        for name in ("fingers", "layout", "shape", "radius", "mass", "variant", "epsilon", "seed",
                     "optimise_button", "progress", "view", "summary"):
            getattr(self, name).add_class(f"sg-{name.replace('_', '-')}")
        self.free_box = w.VBox([w.HBox([a, b]) for a, b in zip(self.alphas, self.betas)])
        for c in self._controls():
            c.observe(self._changed, names="value")
        self.optimise_button.on_click(lambda _: self.optimise())
        self._show_controls()
        self.update()

    # ------------------------------------------------------------------ state
    def _controls(self):
        return [self.fingers, self.layout, self.tilt, self.spread, *self.alphas, *self.betas, self.shape,
                self.radius, self.mass, self.mu, self.variant, self.epsilon]

    @contextmanager
    def hold(self):
        """Change several controls and update once at the end."""
        self._hold = True
        try:
            yield
        finally:
            self._hold = False
        self._show_controls()
        self.update()

    def settings(self) -> explore.Settings:
        """The controls' values in SI units."""
        n = self.fingers.value
        return explore.Settings(
            fingers=n, layout=self.layout.value, tilt=self.tilt.value * _DEG, spread=self.spread.value * _DEG,
            alpha=tuple(s.value * _DEG for s in self.alphas[:n]), beta=tuple(s.value * _DEG for s in self.betas[:n]),
            shape=self.shape.value, radius=self.radius.value * 1e-3, mass=self.mass.value * 1e-3,
            mu=self.mu.value, variant=self.variant.value, epsilon=self.epsilon.value)

    def _set_free(self, alpha, beta):
        for s, a in zip(self.alphas, alpha):
            s.value = round(math.degrees(a), 4)
        for s, b in zip(self.betas, beta):
            s.value = round(math.degrees(math.remainder(b, 2 * math.pi)), 4)

    def _changed(self, change):
        if self._hold:
            return
        owner = change["owner"]
        if owner is self.layout and change["new"] == "free":  # start the free layout where we are
            try:
                a, b = explore.symmetric_layout(self.fingers.value, self.tilt.value * _DEG, self.spread.value * _DEG)
            except ValueError:
                a, b = [], []
            with self.hold():
                self._set_free(a, b)
            return
        if owner is self.fingers:
            self.spread.max = 360.0 / (self.fingers.value - 1)
        self._show_controls()
        self.update()

    def _show_controls(self):
        free = self.layout.value == "free"
        self.tilt.layout.display = "none" if free else None
        self.spread.layout.display = "none" if free else None
        self.free_box.layout.display = None if free else "none"
        for i, row in enumerate(self.free_box.children):
            row.layout.display = None if i < self.fingers.value else "none"

    # ------------------------------------------------------------------ outputs
    def update(self) -> explore.Outcome:
        """Recompute and redraw from the controls; returns the new :class:`~softgrasp.explore.model.Outcome`."""
        try:
            settings = self.settings()
        except ValueError as exc:
            self.outcome = explore.Outcome(message=str(exc))
        else:
            self.outcome = explore.evaluate(settings)
        self.summary.value = explore.summary_html(self.outcome)
        png = self.view3d.png(self.outcome, self.radius.value * 1e-3)
        self.view.value = png
        self.view.layout.display = None if png else "none"
        return self.outcome

    def optimise(self) -> explore.Outcome:
        """Run the GA (eta, contacts below the equator) and move the controls to its optimum."""
        def step(done, total):
            self.progress.max, self.progress.value = total, done

        try:
            best = explore.optimise(self.settings(), seed=self.seed.value, on_generation=step)
        except ValueError as exc:
            self.outcome = explore.Outcome(message=str(exc))
            self.summary.value = explore.summary_html(self.outcome)
            return self.outcome
        with self.hold():
            self.layout.value = "free"
            self._set_free(best.alpha, best.beta)
        return self.outcome

    @property
    def widget(self) -> w.Widget:
        """The page: controls on the left, the 3D view and the numbers on the right."""
        left = w.VBox([self.fingers, self.layout, self.tilt, self.spread, self.free_box, self.shape, self.radius,
                       self.mass, self.mu, self.variant, self.epsilon,
                       w.HBox([self.seed, self.optimise_button]), self.progress])
        return w.HBox([left, w.VBox([self.view, self.summary])])

    def show(self):
        """Display the page (in a notebook or under Voila)."""
        display(self.widget)
