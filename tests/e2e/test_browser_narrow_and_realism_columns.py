"""The runs table at 390 px (a phone): the navigation collapses behind a Menu button, the page does not scroll
sideways, nothing reads "null", and the realism columns give their units and "—" where a layer is off; the
gain inputs have names for screen readers."""

from __future__ import annotations

from wmrlab.core import controllers
from wmrlab.scenario import robots

PHONE = {"width": 390, "height": 844}
BURGER = robots.get("turtlebot3_burger")


def cells(page, run_id: int) -> dict[str, str]:
    return page.eval_on_selector_all(
        f"tr[data-run='{run_id}'] [data-layer]",
        "tds => Object.fromEntries(tds.map(td => [td.dataset.layer, td.textContent]))")


def test_the_runs_table_on_a_phone(page, server, screenshot):
    # a horizon no other browser test uses (the paging fixture has 0.25–0.65 s by 0.05): an identical run
    # stored before under another name would not match q
    thesis = server.simulate({"duration": 0.437, "trajectory": {"type": "linear"}, "name": "narrow thesis"},
                             ["bsc"])[0]
    scenario = {"duration": 0.5, "robot": BURGER.name, "as_built": True, "name": "narrow burger",
                "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.2}}
    # compiles the realistic loop on a cold cache
    built = server.simulate(scenario, ["bsc_npid"], timeout=600)[0]
    page.set_viewport_size(PHONE)
    page.goto(server.url("/runs?q=narrow"))
    page.wait_for_selector(f"tr[data-run='{built}']")
    assert page.locator(".mainnav").is_hidden() and page.locator("#nav-toggle").is_visible()
    assert page.evaluate("() => document.documentElement.scrollWidth") <= PHONE["width"]
    text = page.inner_text("main")
    assert "null" not in text and "undefined" not in text and "NaN" not in text
    screenshot(page, "runs-390px", full_page=False)

    assert cells(page, thesis) == {"control": "—", "encoders": "—", "pose_noise": "—", "actuator": "—"}
    assert cells(page, built) == {"control": f"{BURGER.control_rate:g}",
                                  "encoders": str(BURGER.encoder_ticks), "pose_noise": "—",
                                  "actuator": "DC motors"}
    heads = page.eval_on_selector_all("[data-table=runs] th[data-column]",
                                      "ths => ths.map(th => th.textContent)")
    assert {"control rate [Hz]", "encoders [ticks/rev]", "pose noise σ [m, m, rad]"} <= set(heads)

    page.click("#nav-toggle")
    assert page.get_attribute("#nav-toggle", "aria-expanded") == "true"
    assert page.locator(".mainnav").is_visible()
    screenshot(page, "nav-open-390px", full_page=False)
    page.click(".mainnav a[data-section=new]")
    page.wait_for_selector("form.experiment-form")
    assert page.locator(".mainnav").is_hidden()  # picking a view closes the menu
    assert page.evaluate("() => document.documentElement.scrollWidth") <= PHONE["width"]
    screenshot(page, "new-experiment-390px", full_page=False)


def test_every_gain_input_has_a_name_for_screen_readers(page, server):
    page.goto(server.url("/new"))
    page.wait_for_selector("form.experiment-form")
    page.get_by_role("button", name="only BSC", exact=True).click()
    page.check("input[name=tune]")  # the tuning bounds show
    for gain in controllers.get("bsc").gains:
        unit = f" [{gain.unit}]" if gain.unit != "1" else ""
        value = page.get_by_role("textbox", name=f"BSC gain {gain.name}{unit}, blank")
        assert value.count() == 1, gain.name
        upper = page.get_by_role("textbox", name=f"BSC gain {gain.name}{unit}, upper tuning bound")
        assert upper.count() == 1
