"""``armillary.tour``: the lecture's worked examples render, every section."""

from __future__ import annotations


def test_tour_renders_every_section():
    from armillary import tour

    text = tour.render()
    assert text.count("\n== ") == len(tour.SECTIONS)
    assert "(0.5, 0.5, -0.5, 0.5)" in text  # a quaternion section always runs
