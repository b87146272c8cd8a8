"""GET /api/controllers: the registry as the dashboard reads it: gains with the thesis's values, Table 4.1's bounds,
symbols and units, and each controller's colour, equations and source."""

from __future__ import annotations


def test_every_controller_lists_its_gains_with_the_thesis_values_and_bounds(queue_only):
    response = queue_only.get("/api/controllers")
    assert response.status_code == 200
    by_name = {c["name"]: c for c in response.json()}
    labels = {n: c["label"] for n, c in by_name.items()}
    assert labels.items() >= {"bsc": "BSC", "bsc_pid": "BSC+PID", "bsc_npid": "BSC+NPID",
                              "feedback_linearization": "Feedback linearization", "sliding_mode": "Sliding mode",
                              "linear_feedback": "Linear feedback"}.items()
    npid = {g["name"]: g for g in by_name["bsc_npid"]["gains"]}
    assert list(npid) == ["kx", "ky", "kth", "kp1", "ki1", "kd1", "kp2", "ki2", "kd2"]
    # Table 5.1 (BSC+NPID) and Table 5.9 (BSC) as printed in the thesis
    assert (npid["kx"]["thesis"], npid["kp1"]["thesis"], npid["kd2"]["thesis"]) == (33.3095, 71.4881, 0.1802)
    bsc = {g["name"]: g["thesis"] for g in by_name["bsc"]["gains"]}
    assert bsc == {"kx": 9.7540, "ky": 79.0517, "kth": 24.5095, "k1": 35.1660, "k2": 87.0829}
    # Table 4.1: [0, 100] for the proportional-type gains, [0, 1] for the integral and derivative gains
    assert npid["kp2"]["bounds"] == [0.0, 100.0] and npid["ki1"]["bounds"] == [0.0, 1.0]


def test_each_controller_carries_its_colour_symbols_units_equations_and_source(queue_only):
    from tests import throwaway_controller
    from wmrlab.core import controllers

    with throwaway_controller.registered() as mine:
        listed = queue_only.get("/api/controllers").json()
        registered = list(controllers.names())
    assert [c["name"] for c in listed] == registered and registered[-1] == mine.name
    by_name = {c["name"]: c for c in listed}
    npid = by_name["bsc_npid"]
    assert npid["colour"].startswith("#") and len({c["colour"] for c in listed}) == len(listed)
    assert "eq. 4.68" in npid["equations"] and npid["options"] == ["npid_delta", "derivative_filter"]
    kp1 = next(g for g in npid["gains"] if g["name"] == "kp1")
    assert (kp1["symbol"], kp1["unit"], kp1["default"]) == ("K_{p1}", "1/s", 71.4881)
    assert by_name["bsc"]["source"] == "wmrlab" and by_name[mine.name]["source"] == "tests"
    assert [g["name"] for g in by_name[mine.name]["gains"]] == [g.name for g in mine.gains]
