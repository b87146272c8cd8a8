""""Export controller" on the compare page: a run's C export (.zip of the two files), ROS 2 parameters and JSON
download as `/api/export/controller` serves them."""

from __future__ import annotations

import json
import zipfile

import yaml

LINEAR = {"duration": 0.5, "trajectory": {"type": "linear"}}


def test_a_runs_controller_downloads_from_the_compare_page(page, server):
    run = server.simulate({**LINEAR, "name": "export controller"}, ["bsc_npid"])[0]
    page.goto(server.url(f"/compare?runs={run}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    with page.expect_download() as info:
        page.click(f"[data-download=controller-c-run-{run}]")
    assert sorted(zipfile.ZipFile(info.value.path()).namelist()) == ["wmr_controller.c", "wmr_controller.h"]
    with page.expect_download() as info:
        page.click(f"[data-download=controller-ros2-params-run-{run}]")
    gains = yaml.safe_load(open(info.value.path(), encoding="utf-8"))["wmr_controller"]["ros__parameters"]["gains"]
    with page.expect_download() as info:
        page.click(f"[data-download=controller-json-run-{run}]")
    assert json.load(open(info.value.path(), encoding="utf-8"))["gains"] == gains
    assert gains == server.run(run)["gains"]
