"""GET /api/controllers: the gains the dashboard's forms show, with the thesis's values and Table 4.1's bounds."""

from __future__ import annotations


def test_every_controller_lists_its_gains_with_the_thesis_values_and_bounds(queue_only):
    response = queue_only.get("/api/controllers")
    assert response.status_code == 200
    by_name = {c["name"]: c for c in response.json()}
    assert {n: c["label"] for n, c in by_name.items()} == {"bsc": "BSC", "bsc_pid": "BSC+PID", "bsc_npid": "BSC+NPID"}
    npid = {g["name"]: g for g in by_name["bsc_npid"]["gains"]}
    assert list(npid) == ["kx", "ky", "kth", "kp1", "ki1", "kd1", "kp2", "ki2", "kd2"]
    # Table 5.1 (BSC+NPID) and Table 5.9 (BSC) as printed in the thesis
    assert (npid["kx"]["thesis"], npid["kp1"]["thesis"], npid["kd2"]["thesis"]) == (33.3095, 71.4881, 0.1802)
    bsc = {g["name"]: g["thesis"] for g in by_name["bsc"]["gains"]}
    assert bsc == {"kx": 9.7540, "ky": 79.0517, "kth": 24.5095, "k1": 35.1660, "k2": 87.0829}
    # Table 4.1: [0, 100] for the proportional-type gains, [0, 1] for the integral and derivative gains
    assert npid["kp2"]["bounds"] == [0.0, 100.0] and npid["ki1"]["bounds"] == [0.0, 1.0]
