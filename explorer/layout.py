"""The page's layout: on a laptop screen (1280 x 720) the inputs on the left (scrolling on
their own), the engagement figure and every number of the main view beside it, nothing
below the fold; on a narrow screen (a phone, 390 px wide) the same blocks stacked, the
figure in a box of the screen's width (it pans there), the page never wider than the screen.
"""

from __future__ import annotations

import panel as pn

__all__ = ["NARROW", "page_layout"]

NARROW = 700  #: px: below this viewport width the inputs scroll with the page

INPUTS_CSS = (f":host {{ max-height: calc(100vh - 8px); overflow-y: auto; }} "
              f"@media (max-width: {NARROW}px) {{ :host {{ max-height: none; }} }}")


def page_layout(ex) -> pn.viewable.Viewable:
    """The page of ``ex`` (an :class:`explorer.app.Explorer`): inputs, then the tabs.

    Parameters
    ----------
    ex : explorer.app.Explorer
        The page's widgets and figures.

    Returns
    -------
    panel.viewable.Viewable
    """
    inputs = pn.Column(
        pn.pane.HTML("<h3 style='margin:4px 0'>dubins-defense explorer</h3>"),
        *ex.controls.widgets(),
        pn.pane.HTML("<b>params file</b> (TOML, as <code>--params</code>)"), ex.upload,
        pn.pane.HTML("<b>export this view</b> (its URL reproduces it too)"),
        pn.Row(*ex.exports),
        pn.pane.HTML("<b>command line</b>"), ex.command,
        width=280, styles={"max-height": "100vh", "overflow-y": "auto"}, css_classes=["inputs"])
    numbers = pn.Column(ex.message, ex.readings, ex.view.legend, ex.on_demand.controls(),
                        ex.paths,
                        width=350, css_classes=["numbers"])
    # on a narrow screen the figure keeps its size (equal axes) and pans in its own box;
    # the page itself never scrolls sideways
    ex.fig.styles = {"max-width": "100vw", "overflow-x": "auto", "overflow-y": "hidden"}
    figure = pn.pane.Bokeh(ex.fig, css_classes=["engagement-fig"])
    engagement = pn.FlexBox(figure, numbers, flex_wrap="wrap", sizing_mode="stretch_width",
                            styles={"max-width": "100vw"})
    tabs = pn.Tabs(("Engagement", engagement),
                   ("Chain", pn.Column(ex.view.chain_fig, pn.pane.HTML(
                       "percentage(n): the expected capture percentage after n games "
                       "(start-of-game indexing); dashed: the limit n &rarr; &infin;."))),
                   ("Game", ex.game.layout()), dynamic=True,  # hidden tabs: no height
                   styles={"flex": "1 1 560px", "min-width": "0"})
    return pn.FlexBox(inputs, tabs, flex_wrap="wrap", sizing_mode="stretch_width")
