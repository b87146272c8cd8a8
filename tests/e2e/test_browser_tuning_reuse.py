"""A tuning's page: "use these gains on another scenario" on a robot preset as built; the run is labelled with
the tuning it came from."""

from __future__ import annotations

from wmrlab.scenario import robots

TUNE = {"controller": "bsc_npid", "population": 4, "generations": 1, "seed": 5,
        "scenario": {"duration": 1.0, "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.2}}}


def test_the_tuned_gains_run_on_the_turtlebot3_as_built(page, server, screenshot):
    tuning = server.tuning(server.tune(TUNE)["tuning_id"])
    page.goto(server.url(f"/tunings/{tuning['id']}"))
    page.wait_for_selector("[data-part=reuse] [data-action=reuse-gains]")
    page.select_option("select[name=reuse-robot]", "turtlebot3_burger")
    screenshot(page, "tuning-reuse-gains")
    _, run = server.submit_from(page, "[data-action=reuse-gains]", timeout=120_000)
    assert run["tuning_id"] == tuning["id"] and run["gains"] == tuning["best_gains"]
    assert run["scenario"]["control"]["rate"] == robots.get("turtlebot3_burger").control_rate
    assert run["name"].endswith(f"gains of tuning {tuning['id']}")

    page.goto(server.url(f"/compare?runs={run['id']}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    chip = f".chip[data-run='{run['id']}'] [data-run-tuning]"
    assert page.get_attribute(chip, "data-run-tuning") == str(tuning["id"])
    assert "custom gains" not in page.inner_text("main")
