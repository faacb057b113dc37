"""The explorer's inputs: the seven parameters' sliders, the reading drawn, the heatmap.

A slider's range is fixed: typing a value outside it (valid or not) never widens it (Panel's
editable slider widens its range in the browser; that link is removed). A typed value the
toolkit rejects is put back to the value drawn, and the message bar says what was rejected
(:meth:`Controls.restore`), so that the value shown is always the value drawn.
"""

from __future__ import annotations

import panel as pn
from panel.links import Callback

from reach.game.readings import HEAD_ON, READINGS
from reach.params import GameParams

__all__ = ["HEAT_CHOICES", "SLIDERS", "Controls"]

SLIDERS = {  # name: (label, start, end, step): ranges fixed; typed entry goes beyond
    "r_T": ("r_T (target radius)", 1.0, 30.0, 0.5),
    "rho_T": ("rho_T (TSR width)", 1.0, 50.0, 0.5),
    "rho_A": ("rho_A (intruder sensing radius)", 0.5, 20.0, 0.1),
    "nu": ("nu (intruder speed)", 0.05, 0.99, 0.01),
    "omega_A": ("omega_A (intruder turn rate)", 0.1, 5.0, 0.05),
    "omega_D": ("omega_D (defender turn rate)", 0.05, 3.0, 0.05),
    "capture_radius": ("eps (capture radius; 0: point)", 0.0, 2.0, 0.01),
}
"""The parameters' sliders, in the CLI's order (the fields of :class:`GameParams`)."""

HEAT_CHOICES = ("none", "defender", "intruder", "margin")
"""The time-field heatmaps (``margin``: t_D - t_A)."""


def fixed_range_slider(name: str, value: float) -> pn.widgets.EditableFloatSlider:
    """One parameter's editable slider whose range typing never changes.

    Parameters
    ----------
    name : str
        A key of :data:`SLIDERS`.
    value : float
        Its first value.

    Returns
    -------
    panel.widgets.EditableFloatSlider
        With the CSS class ``param-NAME``.
    """
    label, lo, hi, step = SLIDERS[name]
    w = pn.widgets.EditableFloatSlider(name=label, start=lo, end=hi, step=step, value=value,
                                       format="0[.]000", css_classes=[f"param-{name}"],
                                       width=260)
    # Panel links the typed box to the slider in the browser: a value past an end becomes
    # the new end. That link is the only Callback on the box; its code is made a no-op.
    for box in w.select(pn.widgets.FloatInput):
        for link in Callback.registry.get(box, []):
            link.code = dict.fromkeys(link.code, "")
    return w


class Controls:
    """The inputs of one session's page.

    Attributes
    ----------
    sliders : dict of str to EditableFloatSlider
        One per parameter of :data:`SLIDERS`.
    reading : RadioButtonGroup
        The reading drawn, one of :data:`READINGS`.
    heat : Select
        The heatmap, one of :data:`HEAT_CHOICES`.
    batch : bool
        True while several values are set at once (one redraw afterwards, not one each).
    """

    def __init__(self) -> None:
        paper = GameParams.paper().as_dict()
        self.sliders = {k: fixed_range_slider(k, paper[k]) for k in SLIDERS}
        self.reading = pn.widgets.RadioButtonGroup(name="reading", options=list(READINGS),
                                                   value=HEAD_ON, css_classes=["reading"])
        self.heat = pn.widgets.Select(name="time field (heatmap)", value="none",
                                      options=list(HEAT_CHOICES), css_classes=["heat"],
                                      width=260)
        self.batch = False

    def values(self) -> dict[str, float]:
        """The parameters as shown (not yet validated)."""
        return {k: w.value for k, w in self.sliders.items()}

    def set_values(self, values: dict[str, float]) -> None:
        """Set several parameters at once (the caller redraws once afterwards).

        Parameters
        ----------
        values : dict of str to float
            Values by parameter name (names not in :data:`SLIDERS` are ignored).
        """
        self.batch = True
        try:
            for k, v in values.items():
                if k in self.sliders and self.sliders[k].value != v:
                    self.sliders[k].value = v
        finally:
            self.batch = False

    def restore(self, drawn: GameParams | None) -> list[str]:
        """Put the sliders back to the values drawn, after a rejected input.

        Parameters
        ----------
        drawn : GameParams or None
            The parameters of the picture (None: nothing drawn yet, nothing restored).

        Returns
        -------
        list of str
            ``name = typed`` for each value put back.
        """
        if drawn is None:
            return []
        shown, want = self.values(), drawn.as_dict()
        rejected = [f"{k} = {shown[k]!r}" for k in SLIDERS if shown[k] != want[k]]
        self.set_values(want)
        return rejected

    def widgets(self) -> list:
        """The parameter sliders, then the reading and the heatmap, for the layout."""
        return [*self.sliders.values(), pn.pane.HTML("<b>reading drawn</b>"), self.reading,
                self.heat]
