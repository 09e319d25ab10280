"""The lubricant meniscus from Python: its keywords, its column (only with
meniscus=True), its refusals (the library's one-line messages)."""

import gwimpact
import pytest


def test_the_meniscus_work_column_appears_only_with_the_meniscus():
    dry = gwimpact.simulate("smooth", 0.2)
    wet = gwimpact.simulate("smooth", 0.2, meniscus=True)
    assert "meniscus_work" not in dry
    assert "lubricant_tension" not in dry
    assert wet["meniscus_work"] > 0.0
    assert wet["lubricant_tension"] == 0.024
    assert wet["e"] < dry["e"]


def test_no_tension_is_no_meniscus():
    dry = gwimpact.simulate("smooth", 0.2)
    zero = gwimpact.simulate("smooth", 0.2, meniscus=True, lubricant_tension=0.0)
    assert zero["meniscus_work"] == 0.0
    assert zero["e"] == dry["e"] and zero["h_min"] == dry["h_min"]


@pytest.mark.parametrize(
    "keywords, says",
    [
        ({"meniscus": True, "lubricant_tension": -1.0}, "lubricant_tension"),
        ({"meniscus": True, "contact_angle": 90.0}, "[0, 90)"),
        ({"meniscus": True, "mobile_fraction": 2.0}, "mobile_fraction"),
        ({"lubricant_tension": 0.03}, "meniscus"),
        ({"meniscus": True, "asperity": "kogut-etsion"}, "not combined"),
    ],
)
def test_bad_meniscus_input_is_refused(keywords, says):
    with pytest.raises(ValueError, match=None) as err:
        gwimpact.simulate("smooth", 0.2, **keywords)
    assert says in str(err.value)
    assert "\n" not in str(err.value)
