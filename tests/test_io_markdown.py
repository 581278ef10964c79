"""Markdown number formatting."""

from clothwild.io.markdown import number, plus_minus


def test_number_and_plus_minus():
    assert number(0.83254) == "0.833" and number(40.61, 1) == "40.6"
    assert number(None) == "n/a"
    assert plus_minus(0.0046) == " +- 0.005" and plus_minus(None) == ""
