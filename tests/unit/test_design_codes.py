"""Design-code load formulas (tsunamicase_design_codes.formulas) against hand calculations.

Each expected value is worked out in the test with its numbers and units. Unless stated,
rho = 1000 kg/m3, g = 9.81 m/s2, and the loaded width b = 2.0 m.
"""

from __future__ import annotations

import inspect
import math
import warnings

import numpy as np
import pytest

from tsunamicase_design_codes import formulas as dc
from tsunamicase_design_codes.load import _profile_force as profile_force
from tsunamicase_design_codes.formulas import (
    CODES,
    BoreExtractionWarning,
    BoreProperties,
    CodeLoad,
    DesignCodeRangeWarning,
    NoBoreError,
    evaluate,
    extract_bore,
    fema_drag_coefficient,
    flow_focusing_amplification,
)

B = 2.0  # m, loaded width
# Dry-bed bore: h_j = 0.5 m, v_j = 2 m/s, d_s = 0  ->  h_b = 0.5 m, h_j v_j = 1 m2/s
DRY = BoreProperties(h_j=0.5, v_j=2.0)
# Bore over standing water: h_j = 0.5 m above d_s = 0.25 m  ->  h_b = 0.75 m
WET = BoreProperties(h_j=0.5, v_j=2.0, d_s=0.25)


@pytest.fixture
def no_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def _same_profile(got, expected, rel=1e-12) -> bool:
    """Pressure profiles ((z, p), ...) equal vertex by vertex."""
    assert got is not None and len(got) == len(expected), (got, expected)
    for (zg, pg), (ze, pe) in zip(got, expected):
        assert zg == pytest.approx(ze, rel=rel, abs=1e-12) and pg == pytest.approx(pe, rel=rel, abs=1e-9)
    return True


def _check_consistent(load: CodeLoad, width: float = B) -> None:
    """total = per width x width; the pressure profile integrates to the force."""
    assert load.width == width
    assert load.total_force == pytest.approx(load.force_per_width * width, rel=1e-12)
    if load.pressure_profile is not None:
        zs = [z for z, _ in load.pressure_profile]
        assert zs == sorted(zs)
        assert profile_force(load.pressure_profile) == pytest.approx(load.force_per_width, rel=1e-12)


# --------------------------------------------------------------------------------------
# Each formula, in range, against a hand calculation
# --------------------------------------------------------------------------------------


def test_fema_hydrostatic_hand_calc(no_warnings):
    # F_h = 1/2 rho_s g h_max^2 = 0.5 * 1200 kg/m3 * 9.81 m/s2 * (0.5 m)^2 = 1471.5 N/m
    load = CODES["fema_hydrostatic"](DRY, B)
    assert load.force_per_width == pytest.approx(1471.5, rel=1e-12)
    assert load.total_force == pytest.approx(2943.0, rel=1e-12)  # 1471.5 N/m * 2 m
    # base pressure rho_s g h = 1200 * 9.81 * 0.5 = 5886 Pa, zero at z = 0.5 m
    assert _same_profile(load.pressure_profile, ((0.0, 5886.0), (0.5, 0.0)))
    assert load.centroid_height == pytest.approx(0.5 / 3)  # triangle: h/3 above the bed
    _check_consistent(load)


def test_fema_hydrostatic_uses_total_depth_and_rho_s(no_warnings):
    # h_max = h_b = 0.25 + 0.5 = 0.75 m; rho_s = 1100: 0.5 * 1100 * 9.81 * 0.5625 = 3035.0 N/m (3034.96875)
    load = dc.fema_hydrostatic(WET, B, rho_s=1100.0)
    assert load.force_per_width == pytest.approx(0.5 * 1100 * 9.81 * 0.5625, rel=1e-12)
    assert load.force_per_width == pytest.approx(3034.96875, rel=1e-12)


def test_fema_hydrostatic_overtopped_wall(no_warnings):
    # h_max = 0.5 m over a wall h_w = 0.3 m: F = rho_s g (h_max - h_w/2) h_w
    #   = 1200 * 9.81 * (0.5 - 0.15) * 0.3 = 1236.06 N/m
    load = dc.fema_hydrostatic(DRY, B, wall_height=0.3)
    assert load.force_per_width == pytest.approx(1236.06, rel=1e-12)
    # pressure at the crest: 1200 * 9.81 * (0.5 - 0.3) = 2354.4 Pa
    assert load.pressure_profile[-1] == pytest.approx((0.3, 2354.4))
    assert "truncated" in load.note
    _check_consistent(load)


def test_fema_drag_code_velocity(no_warnings):
    # d = h_b = 0.5 m, V = sqrt(g d) -> V^2 = 9.81 * 0.5 = 4.905 m2/s2
    # w/d = 2 m / 0.5 m = 4 -> C_d = 1.25
    # F = 1/2 C_d rho V^2 d = 0.5 * 1.25 * 1000 * 4.905 * 0.5 = 1532.8125 N/m
    load = CODES["fema_drag"](DRY, B)
    assert load.inputs["C_d"] == 1.25
    assert load.inputs["V"] == pytest.approx(math.sqrt(4.905))
    assert load.force_per_width == pytest.approx(1532.8125, rel=1e-12)
    assert load.total_force == pytest.approx(3065.625, rel=1e-12)
    # uniform pressure 1/2 C_d rho V^2 = 3065.625 Pa over 0 <= z <= 0.5 m
    assert _same_profile(load.pressure_profile, ((0.0, 3065.625), (0.5, 3065.625)))
    assert load.centroid_height == pytest.approx(0.25)
    _check_consistent(load)


def test_fema_drag_bore_velocity_and_pile(no_warnings):
    # V = v_j = 2 m/s: 0.5 * 1.25 * 1000 * 4 * 0.5 = 1250 N/m
    assert dc.fema_drag(DRY, B, velocity="bore").force_per_width == pytest.approx(1250.0)
    # square pile 0.3 m wide, C_d = 2.0: 0.5 * 2.0 * 1000 * 4 * 0.5 = 2000 N/m, total 2000 * 0.3 = 600 N
    pile = dc.fema_drag(DRY, 0.3, velocity="bore", pile="square")
    assert pile.force_per_width == pytest.approx(2000.0)
    assert pile.total_force == pytest.approx(600.0)
    # round pile, C_d = 1.2: 0.5 * 1.2 * 1000 * 4 * 0.5 = 1200 N/m
    assert dc.fema_drag(DRY, 0.3, velocity="bore", pile="round").force_per_width == pytest.approx(1200.0)
    # given C_d = 1.0: 0.5 * 1.0 * 1000 * 4 * 0.5 = 1000 N/m
    assert dc.fema_drag(DRY, B, velocity="bore", drag_coefficient=1.0).force_per_width == pytest.approx(1000.0)


def test_fema_drag_fully_immersed_wall_and_flood_depth(no_warnings):
    # flow depth d = h_b = 0.75 m over a wall 0.5 m high: V^2 = 9.81 * 0.75 = 7.3575 m2/s2,
    # area per width 0.5 m, w/h = 2 / 0.5 = 4 -> C_d = 1.25;
    # F = 0.5 * 1.25 * 1000 * 7.3575 * 0.5 = 2299.21875 N/m
    load = dc.fema_drag(WET, B, wall_height=0.5)
    assert load.force_per_width == pytest.approx(2299.21875, rel=1e-12)
    # explicit flood depth 1.0 m: V^2 = 9.81, w/d = 2 -> 1.25; 0.5 * 1.25 * 1000 * 9.81 * 1.0 = 6131.25 N/m
    assert dc.fema_drag(DRY, B, flood_depth=1.0).force_per_width == pytest.approx(6131.25)


def test_fema_drag_ratio_picks_table_bin(no_warnings):
    # d = 0.5 m: b = 6.0 m -> w/d = 12 -> 1.25; b = 6.25 m -> 12.5 -> 1.30 (between bins: next, higher)
    assert dc.fema_drag(DRY, 6.0).inputs["C_d"] == 1.25
    assert dc.fema_drag(DRY, 6.25).inputs["C_d"] == 1.30
    # b = 61 m -> w/d = 122 -> 2.00:  0.5 * 2.0 * 1000 * 4.905 * 0.5 = 2452.5 N/m
    load = dc.fema_drag(DRY, 61.0)
    assert load.inputs["C_d"] == 2.0
    assert load.force_per_width == pytest.approx(2452.5)


def test_cross_standing_water_hand_calc(no_warnings):
    # H = 0.5 m, h = 0.25 m: H/h = 2; c^2/(g h) = ((2*2 + 3)^2 - 1)/8 = (49 - 1)/8 = 6
    # c^2 = 6 * 9.81 * 0.25 = 14.715 m2/s2
    # F = 1/2 rho g (H+h)^2 + rho H c^2 = 0.5*1000*9.81*0.5625 + 1000*0.5*14.715
    #   = 2759.0625 + 7357.5 = 10116.5625 N/m
    load = CODES["cross"](WET, B)
    assert load.inputs["c"] == pytest.approx(math.sqrt(14.715))
    assert load.force_per_width == pytest.approx(10116.5625, rel=1e-12)
    assert load.total_force == pytest.approx(20233.125, rel=1e-12)
    _check_consistent(load)


def test_cross_celerity_matches_bore_jump_relation(no_warnings):
    # c^2 = g h r (r + 1)/2 with r = (H + h)/h, the momentum jump condition: H = 0.3, h = 0.6 -> r = 1.5
    # c^2 = 9.81 * 0.6 * 1.5 * 2.5 / 2 = 11.03625 m2/s2
    load = dc.cross(BoreProperties(h_j=0.3, v_j=0.0, d_s=0.6), 1.0)
    assert load.inputs["c"] ** 2 == pytest.approx(11.03625, rel=1e-12)


def test_cross_dry_hand_calc(no_warnings):
    # F = 1/2 rho g h_b^2 + rho h_b v_j^2 = 0.5*1000*9.81*0.25 + 1000*0.5*4 = 1226.25 + 2000 = 3226.25 N/m
    load = CODES["cross_dry"](DRY, B)
    assert load.force_per_width == pytest.approx(3226.25, rel=1e-12)
    assert load.total_force == pytest.approx(6452.5, rel=1e-12)


def test_osu_dry_hand_calc(no_warnings):
    # h_b = h_j = 0.5 m, v_j = 2 m/s, h_j v_j = 1 m2/s so (h_j v_j)^(4/3) = 1
    # F = 0.5*1000*9.81*0.25 + 1000*0.5*4 + 1000 * 9.81^(1/3) * 1
    #   = 1226.25 + 2000 + 2140.7026 = 5366.9526 N/m     (9.81^(1/3) = 2.1407026)
    load = CODES["osu"](DRY, B)
    assert 9.81 ** (1 / 3) == pytest.approx(2.1407026, rel=1e-7)
    assert load.force_per_width == pytest.approx(1226.25 + 2000.0 + 1000.0 * 9.81 ** (1 / 3), rel=1e-12)
    assert load.force_per_width == pytest.approx(5366.9526, rel=1e-7)


def test_osu_standing_water_hand_calc(no_warnings):
    # h_b = 0.75 m, h_j = 0.5 m, v_j = 2 m/s:
    # 0.5*1000*9.81*0.5625 + 1000*0.5*4 + 1000*9.81^(1/3)*1 = 2759.0625 + 2000 + 2140.7026 = 6899.7651 N/m
    load = dc.osu(WET, B)
    assert load.force_per_width == pytest.approx(6899.7651, rel=1e-7)
    # h_j v_j = 0.5 * 3 = 1.5 m2/s: third term 1000 * 9.81^(1/3) * 1.5^(4/3) = 2140.7026 * 1.717071 = 3675.74 N/m
    third = dc.osu(BoreProperties(h_j=0.5, v_j=3.0), 1.0).force_per_width - (1226.25 + 1000 * 0.5 * 9)
    assert third == pytest.approx(1000 * 9.81 ** (1 / 3) * 1.5 ** (4 / 3), rel=1e-12)
    assert third == pytest.approx(3675.74, rel=1e-5)


def test_asakura_hand_calc(no_warnings):
    # F = 1/2 rho g (3 h)^2 = 0.5 * 1000 * 9.81 * 1.5^2 = 11036.25 N/m (= 4.5 rho g h^2)
    load = CODES["asakura"](DRY, B)
    assert load.force_per_width == pytest.approx(11036.25, rel=1e-12)
    assert load.total_force == pytest.approx(22072.5, rel=1e-12)
    # p(0) = 3 rho g h = 3 * 9810 * 0.5 = 14715 Pa, zero at 3h = 1.5 m; centroid 3h/3 = 0.5 m
    assert _same_profile(load.pressure_profile, ((0.0, 14715.0), (1.5, 0.0)))
    assert load.centroid_height == pytest.approx(0.5)
    _check_consistent(load)


def test_fujima_hand_calc(no_warnings):
    # F = 1.3 rho h v^2 = 1.3 * 1000 * 0.5 * 2^2 = 2600 N/m
    load = CODES["fujima"](DRY, B)
    assert load.force_per_width == pytest.approx(2600.0, rel=1e-12)
    assert load.total_force == pytest.approx(5200.0, rel=1e-12)
    # rho is used: 1.3 * 1025 * 0.5 * 4 = 2665 N/m
    assert dc.fujima(DRY, B, rho=1025.0).force_per_width == pytest.approx(2665.0)


def test_ocadi_hand_calc(no_warnings):
    # F = 3.3 rho g h_j^2 + 2.2 rho g h_j d_s = 3.3*9810*0.25 + 2.2*9810*0.5*0.25
    #   = 8093.25 + 2697.75 = 10791.0 N/m
    load = CODES["ocadi"](WET, B)
    assert load.force_per_width == pytest.approx(10791.0, rel=1e-12)
    # p1 = 2.2 rho g h_j = 2.2 * 9810 * 0.5 = 10791 Pa uniform over 0..0.25 m, to 0 at 0.25 + 1.5 = 1.75 m
    assert _same_profile(load.pressure_profile, ((0.0, 10791.0), (0.25, 10791.0), (1.75, 0.0)))
    # centroid: (2697.75 N/m * 0.125 m + 8093.25 N/m * 0.75 m) / 10791 N/m = 6407.15625 / 10791 = 0.59375 m
    assert load.centroid_height == pytest.approx(0.59375, rel=1e-12)
    _check_consistent(load)


def test_cch_hand_calc(no_warnings):
    # F_s = 4.5 rho g h^2 b = 4.5 * 1000 * 9.81 * 0.25 * 2 = 22072.5 N (11036.25 N/m)
    load = CODES["cch"](DRY, B)
    assert load.total_force == pytest.approx(22072.5, rel=1e-12)
    assert load.force_per_width == pytest.approx(11036.25, rel=1e-12)
    assert load.centroid_height == pytest.approx(0.5)  # acts h above the base
    assert load.pressure_profile is None
    # a wall 3h = 1.5 m high is in range
    assert dc.cch(DRY, B, wall_height=1.5).in_range


def test_cch_equals_half_plus_four(no_warnings):
    # F_s = 1/2 rho g h^2 + 4 rho g h^2 with h = 0.6 m (the thesis' house, H/h0 = 0.3, prototype)
    #   = 0.5*9810*0.36 + 4*9810*0.36 = 1765.8 + 14126.4 = 15892.2 N/m
    load = dc.cch(BoreProperties(h_j=0.6, v_j=0.0), 3.0)
    assert load.force_per_width == pytest.approx(15892.2, rel=1e-12)
    assert load.total_force == pytest.approx(47676.6, rel=1e-12)  # b = 3 m


def test_usace_hand_calc(no_warnings):
    # F = 4.5 rho g h^2 = 4.5 * 1000 * 9.81 * 0.25 = 11036.25 N/m
    load = CODES["usace"](DRY, B)
    assert load.force_per_width == pytest.approx(11036.25, rel=1e-12)
    assert load.total_force == pytest.approx(22072.5, rel=1e-12)


def test_okada_hand_calc(no_warnings):
    # hydrostatic 1/2 rho g h^2 = 0.5 * 9810 * 0.25 = 1226.25 N/m; three times hydrostatic pressure
    # -> resultant 9 x 1226.25 = 11036.25 N/m, pressure rho g (3h - z) from 14715 Pa at z = 0 to 0 at 1.5 m
    load = CODES["okada"](DRY, B)
    assert load.force_per_width == pytest.approx(9 * 1226.25, rel=1e-12)
    assert load.force_per_width == pytest.approx(11036.25, rel=1e-12)
    assert _same_profile(load.pressure_profile, ((0.0, 14715.0), (1.5, 0.0)))
    _check_consistent(load)


def test_okada_breaking_hand_calc(no_warnings):
    # 11 x 1226.25 = 13488.75 N/m
    load = CODES["okada_breaking"](DRY, B)
    assert load.force_per_width == pytest.approx(13488.75, rel=1e-12)
    assert load.total_force == pytest.approx(26977.5, rel=1e-12)
    assert load.pressure_profile is None


def test_hiroi_hand_calc(no_warnings):
    # H_w = 0.5 m over d_s = 0.25 m: p = 1.3 * 10300 N/m3 * 0.5 m = 6695 Pa, uniform over
    # 0 <= z <= d_s + 1.25 H_w = 0.25 + 0.625 = 0.875 m: F = 6695 * 0.875 = 5858.125 N/m
    load = CODES["hiroi"](WET, B)
    assert load.inputs["p"] == pytest.approx(6695.0)
    assert load.force_per_width == pytest.approx(5858.125, rel=1e-12)
    assert load.total_force == pytest.approx(11716.25, rel=1e-12)
    assert load.centroid_height == pytest.approx(0.4375)  # 0.875 / 2
    _check_consistent(load)
    # gamma = rho g = 9810 N/m3 when gamma=None: 1.3 * 9810 * 0.5 * 0.875 = 5579.4375 N/m
    assert dc.hiroi(WET, B, gamma=None).force_per_width == pytest.approx(5579.4375, rel=1e-12)
    # coefficient 1.5 (Goda's quotation of Hiroi): 1.5 * 10300 * 0.5 * 0.875 = 6759.375 N/m
    assert dc.hiroi(WET, B, coefficient=1.5).force_per_width == pytest.approx(6759.375, rel=1e-12)


def test_equal_formulas_agree(no_warnings):
    # Asakura 1/2 rho g (3h)^2 = CCH 4.5 rho g h^2 = USACE 4.5 rho g h^2 = Okada 9 x 1/2 rho g h^2
    bore = BoreProperties(h_j=0.37, v_j=1.1)
    values = [CODES[c](bore, 1.0).force_per_width for c in ("asakura", "cch", "usace", "okada")]
    assert values == pytest.approx([4.5 * 9810 * 0.37**2] * 4, rel=1e-12)


# --------------------------------------------------------------------------------------
# Walls lower than the loaded height
# --------------------------------------------------------------------------------------


def test_triangular_codes_truncated_at_crest(no_warnings):
    # h = 0.5 m, 3h = 1.5 m, wall 1.0 m high: F = int_0^1 rho g (1.5 - z) dz = 9810 * (1.5 - 0.5) = 9810 N/m
    for code in ("okada", "asakura"):
        load = CODES[code](DRY, B, wall_height=1.0)
        assert load.force_per_width == pytest.approx(9810.0, rel=1e-12)
        assert load.pressure_profile[-1] == pytest.approx((1.0, 4905.0))  # 9810 * (1.5 - 1.0)
        _check_consistent(load)
    # a wall higher than 3h changes nothing
    assert dc.okada(DRY, B, wall_height=2.0).force_per_width == pytest.approx(11036.25)


def test_ocadi_and_hiroi_truncated(no_warnings):
    # OCADI, wall 1.0 m: p(1.0) = 10791 * (1.75 - 1.0)/1.5 = 5395.5 Pa;
    # F = 10791 * 0.25 + 0.5 * (10791 + 5395.5) * 0.75 = 2697.75 + 6069.9375 = 8767.6875 N/m
    assert dc.ocadi(WET, B, wall_height=1.0).force_per_width == pytest.approx(8767.6875, rel=1e-12)
    # Hiroi, wall 0.5 m < 0.875 m: F = 6695 * 0.5 = 3347.5 N/m
    assert dc.hiroi(WET, B, wall_height=0.5).force_per_width == pytest.approx(3347.5, rel=1e-12)


def test_cch_low_wall_warns():
    with pytest.warns(DesignCodeRangeWarning, match="at least 3h"):
        load = dc.cch(DRY, B, wall_height=1.0)
    assert not load.in_range
    assert load.force_per_width == pytest.approx(11036.25)  # computed all the same


# --------------------------------------------------------------------------------------
# FEMA P-55 C_d table
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("ratio", "cd"),
    [
        (1.0, 1.25), (6.0, 1.25), (12.0, 1.25),
        (12.0001, 1.30), (12.5, 1.30), (13.0, 1.30), (20.0, 1.30),
        (20.5, 1.40), (21.0, 1.40), (32.0, 1.40),
        (32.5, 1.50), (33.0, 1.50), (40.0, 1.50),
        (40.5, 1.75), (41.0, 1.75), (80.0, 1.75),
        (80.5, 1.80), (81.0, 1.80), (120.0, 1.80),
        (120.0001, 2.00), (120.5, 2.00), (121.0, 2.00), (1e4, 2.00),
    ],
)
def test_fema_cd_table_boundaries(ratio, cd, no_warnings):
    # integer bins 1-12, 13-20, 21-32, 33-40, 41-80, 81-120, > 120; read as (lo, hi]:
    # a ratio between bins (12 < r < 13) takes the next bin's, higher, coefficient
    assert fema_drag_coefficient(ratio) == cd


@pytest.mark.parametrize("ratio", [13, 20, 21, 32, 33, 40, 41, 80, 81, 120, 121])
def test_fema_cd_every_integer_in_its_bin(ratio, no_warnings):
    bins = [(1, 12, 1.25), (13, 20, 1.30), (21, 32, 1.40), (33, 40, 1.50), (41, 80, 1.75), (81, 120, 1.80)]
    expected = next((cd for lo, hi, cd in bins if lo <= ratio <= hi), 2.00)
    assert fema_drag_coefficient(ratio) == expected


def test_fema_cd_below_table_warns():
    with pytest.warns(DesignCodeRangeWarning, match="below the FEMA P-55 C_d table") as rec:
        assert fema_drag_coefficient(0.5) == 1.25
    assert rec[0].filename == __file__  # attributed to the caller, not to the design-code modules


def test_fema_drag_narrow_face_warns_and_records():
    # w/d = 0.2 m / 0.5 m = 0.4 < 1
    with pytest.warns(DesignCodeRangeWarning):
        load = dc.fema_drag(DRY, 0.2)
    assert load.inputs["C_d"] == 1.25
    assert load.range_warnings and "below the FEMA P-55" in load.range_warnings[0]


def test_fema_cd_piles(no_warnings):
    assert fema_drag_coefficient(pile="square") == 2.0
    assert fema_drag_coefficient(pile="round") == 1.2
    assert fema_drag_coefficient(50.0, pile="Round") == 1.2  # the ratio is ignored for piles
    with pytest.raises(ValueError):
        fema_drag_coefficient(pile="hexagonal")
    with pytest.raises(ValueError):
        fema_drag_coefficient()


# --------------------------------------------------------------------------------------
# Robertson et al. flow-focusing amplification
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("theta", "sym", "nonsym"),
    [
        (0.0, 1.0, 1.0),
        (5.0, 1.0, 1.0),
        (10.0, 1.0, 1.0),
        (15.0, 1.125, 1.075),  # halfway 10 -> 20: (1.0 + 1.25)/2, (1.0 + 1.15)/2
        (20.0, 1.25, 1.15),
        (27.5, 1.25, 1.15),
        (35.0, 1.25, 1.15),
        (45.0, 1.125, 1.075),  # halfway 35 -> 55
        (50.0, 1.0625, 1.0375),  # three quarters: 1.25 - 0.75 * 0.25, 1.15 - 0.75 * 0.15
        (55.0, 1.0, 1.0),
        (70.0, 1.0, 1.0),
        (90.0, 1.0, 1.0),
    ],
)
def test_flow_focusing_table(theta, sym, nonsym):
    assert flow_focusing_amplification(theta) == pytest.approx(sym, rel=1e-12)
    assert flow_focusing_amplification(theta, symmetric=True) == pytest.approx(sym, rel=1e-12)
    assert flow_focusing_amplification(theta, symmetric=False) == pytest.approx(nonsym, rel=1e-12)


@pytest.mark.parametrize("theta", [-1.0, 90.5, float("nan"), float("inf")])
def test_flow_focusing_rejects_bad_angles(theta):
    with pytest.raises(ValueError):
        flow_focusing_amplification(theta)


def test_scaled_load_applies_amplification(no_warnings):
    load = dc.asakura(DRY, B)
    amp = flow_focusing_amplification(20.0)  # 1.25
    up = load.scaled(amp, "flow focusing, wake angle 20 deg")
    assert up.force_per_width == pytest.approx(1.25 * 11036.25)
    assert up.total_force == pytest.approx(1.25 * 22072.5)
    assert up.pressure_profile[0][1] == pytest.approx(1.25 * 14715.0)
    assert "flow focusing" in up.note
    assert load.force_per_width == pytest.approx(11036.25)  # the original is unchanged (frozen)


# --------------------------------------------------------------------------------------
# Range of validity: warnings, recorded reasons, NaN where undefined
# --------------------------------------------------------------------------------------


def test_cross_on_dry_bed_is_nan_with_warning():
    with pytest.warns(DesignCodeRangeWarning, match="cross_dry") as rec:
        load = dc.cross(DRY, B)
    assert rec[0].filename == __file__
    assert math.isnan(load.force_per_width) and math.isnan(load.total_force)
    assert not load.in_range


@pytest.mark.parametrize("code", ["asakura", "fujima", "cch", "usace", "okada", "okada_breaking", "cross_dry"])
def test_dry_bed_formulas_warn_with_standing_water(code):
    with pytest.warns(DesignCodeRangeWarning, match="standing water"):
        load = CODES[code](WET, B)
    assert load.range_warnings and load.range_warnings[0].startswith(code + ":")
    assert math.isfinite(load.force_per_width)


@pytest.mark.parametrize("code", ["ocadi", "hiroi"])
def test_still_water_formulas_warn_on_dry_bed(code):
    with pytest.warns(DesignCodeRangeWarning, match="dry bed"):
        load = CODES[code](DRY, B)
    assert not load.in_range
    assert math.isfinite(load.force_per_width)


def test_ocadi_dry_bed_value():
    # d_s = 0: 3.3 rho g h_j^2 = 3.3 * 9810 * 0.25 = 8093.25 N/m
    with pytest.warns(DesignCodeRangeWarning):
        assert dc.ocadi(DRY, B).force_per_width == pytest.approx(8093.25)


@pytest.mark.parametrize(
    ("code", "bore"),
    [
        ("fema_hydrostatic", DRY), ("fema_hydrostatic", WET), ("fema_drag", DRY), ("fema_drag", WET),
        ("cross", WET), ("cross_dry", DRY), ("osu", DRY), ("osu", WET), ("asakura", DRY),
        ("fujima", DRY), ("ocadi", WET), ("cch", DRY), ("usace", DRY), ("okada", DRY),
        ("okada_breaking", DRY), ("hiroi", WET),
    ],
)
def test_in_range_evaluations_do_not_warn(code, bore, no_warnings):
    load = CODES[code](bore, B)
    assert load.in_range
    assert load.range_warnings == ()


def test_invalid_inputs_raise():
    with pytest.raises(ValueError):
        BoreProperties(h_j=-0.1, v_j=1.0)
    with pytest.raises(ValueError):
        BoreProperties(h_j=0.1, v_j=-1.0)
    with pytest.raises(ValueError):
        BoreProperties(h_j=0.1, v_j=1.0, d_s=float("nan"))
    with pytest.raises(ValueError):
        dc.osu(DRY, 0.0)
    with pytest.raises(ValueError):
        dc.osu(DRY, B, rho=-1.0)
    with pytest.raises(ValueError):
        dc.okada(DRY, B, wall_height=0.0)
    with pytest.raises(ValueError):
        dc.fema_drag(DRY, B, velocity="fast")
    with pytest.raises(TypeError):
        dc.osu({"h_j": 0.5, "v_j": 2.0}, B)


def test_zero_bore_gives_zero_force(no_warnings):
    calm = BoreProperties(h_j=0.0, v_j=0.0)
    for code in ("fema_hydrostatic", "fema_drag", "cross_dry", "osu", "asakura", "fujima", "cch",
                 "usace", "okada", "okada_breaking"):
        assert CODES[code](calm, B).force_per_width == 0.0


# --------------------------------------------------------------------------------------
# Data classes and registry
# --------------------------------------------------------------------------------------


def test_bore_properties_derived_values():
    assert WET.h_b == pytest.approx(0.75)
    assert DRY.dry_bed and not WET.dry_bed
    b = BoreProperties.from_depth(0.75, 2.0, d_s=0.25)
    assert b.h_j == pytest.approx(0.5) and b.h_b == pytest.approx(0.75)
    with pytest.raises(ValueError):
        BoreProperties.from_depth(0.2, 1.0, d_s=0.25)
    # Fr = v / sqrt(g h_b) = 2 / sqrt(9.81 * 0.5) = 2 / 2.21472 = 0.90305
    assert DRY.froude() == pytest.approx(0.903047, rel=1e-5)
    with pytest.raises(Exception):
        DRY.h_j = 1.0  # frozen


def test_pressure_at():
    load = dc.okada(DRY, B)
    # rho g (1.5 - z): z = 0.5 -> 9810 Pa; zero above 1.5 m and below the bed
    assert load.pressure_at(0.5) == pytest.approx(9810.0)
    np.testing.assert_allclose(load.pressure_at(np.array([-0.1, 0.0, 1.5, 2.0])), [0.0, 14715.0, 0.0, 0.0])
    with pytest.raises(ValueError):
        dc.osu(DRY, B).pressure_at(0.1)
    hiroi = dc.hiroi(WET, B)
    assert hiroi.pressure_at(0.875) == pytest.approx(6695.0)  # uniform up to and at the top
    assert hiroi.pressure_at(0.88) == 0.0


def test_registry_keys_and_uniform_signature():
    # the names a case may request are the formulas table's, listed nowhere else
    from typing import get_args

    from tsunamicase_design_codes.options import CodeName
    assert list(get_args(CodeName)) == list(CODES) and len(CODES) == 13
    for key, fn in CODES.items():
        params = list(inspect.signature(fn).parameters.values())
        assert [p.name for p in params[:4]] == ["bore", "width", "rho", "g"], key
        assert params[2].default == 1000.0 and params[3].default == 9.81, key
        assert all(p.kind is inspect.Parameter.KEYWORD_ONLY for p in params[4:]), key
        assert fn.__doc__ and "Validity" in fn.__doc__, key
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DesignCodeRangeWarning)
            positional = fn(WET, B, 1025.0, 9.80665)
            keyword = fn(bore=WET, width=B, rho=1025.0, g=9.80665)
        assert isinstance(positional, CodeLoad) and positional.code == key
        assert positional.force_per_width == keyword.force_per_width
        _check_consistent(positional)


def test_evaluate_maps_case_requests(no_warnings):
    out = evaluate(["osu", "cross", "ocadi", "fema_drag"], WET, B, wall_height=1.0,
                   options={"fema_drag": {"velocity": "bore"}})
    assert list(out) == ["osu", "cross", "ocadi", "fema_drag"]
    assert out["cross"].force_per_width == pytest.approx(10116.5625)
    assert out["ocadi"].force_per_width == pytest.approx(8767.6875)  # wall_height passed on (truncated)
    # fema_drag, V = v_j = 2 m/s: the 1.0 m wall is above d = 0.75 m, so immersed 0.75 m,
    # w/d = 2 / 0.75 = 2.67 -> C_d = 1.25; 0.5 * 1.25 * 1000 * 4 * 0.75 = 1875 N/m
    assert out["fema_drag"].force_per_width == pytest.approx(1875.0)
    with pytest.raises(KeyError, match="known"):
        evaluate(["osu", "goda"], WET, B)


# --------------------------------------------------------------------------------------
# Bore extraction from a synthetic gauge and velocity probe
# --------------------------------------------------------------------------------------

T = np.linspace(0.0, 10.0, 1001)  # dt = 0.01 s


def _synthetic_rise(t):
    """Bore height above the standing water [m]: 0 until 2 s, rising 0.8 m/s to 0.4 m at
    2.5 s, falling linearly to 0 at 6 s; then a later, larger wave (0.6 m at 7.5 s) that
    the first-impact window must exclude."""
    r = np.zeros_like(t)
    up = (t >= 2.0) & (t <= 2.5)
    r[up] = 0.8 * (t[up] - 2.0)
    down = (t > 2.5) & (t <= 6.0)
    r[down] = 0.4 * (6.0 - t[down]) / 3.5
    late = (t > 7.0) & (t < 8.0)
    r[late] = 0.6 - 1.2 * np.abs(t[late] - 7.5)
    return r


def _synthetic_velocity(t):
    """Velocity towards the face [m/s]: NaN while dry; 2 m/s at arrival rising 2 m/s^2 to
    3.5 m/s at 2.75 s (after the height peak), down to 1 m/s at 6 s; a 10 m/s spray spike
    at 1 s (before arrival) and 5 m/s in the later wave, both outside the window."""
    u = np.full_like(t, np.nan)
    a = (t >= 2.0) & (t <= 2.75)
    u[a] = 2.0 + 2.0 * (t[a] - 2.0)
    b = (t > 2.75) & (t <= 6.0)
    u[b] = 3.5 - 2.5 * (t[b] - 2.75) / 3.25
    u[np.isclose(t, 1.0)] = 10.0
    u[(t > 7.0) & (t < 8.0)] = 5.0
    return u


def test_extract_max_method_dry_bed(no_warnings):
    eta = _synthetic_rise(T)  # dry bed at the still-water level: bed_level = 0, eta = depth
    bore = extract_bore(T, eta, _synthetic_velocity(T), method="max")
    # threshold 5 % of max rise: the max over the whole record is the later 0.6 m wave -> 0.03 m;
    # first sample with 0.8 (t - 2) > 0.03: t > 2.0375 -> t = 2.04 s
    assert bore.t_arrival == pytest.approx(2.04)
    # window: until the last sample above 0.03 m: 0.4 (6 - t)/3.5 > 0.03 -> t < 5.7375 -> 5.73 s
    assert bore.window == pytest.approx((2.04, 5.73))
    assert bore.h_j == pytest.approx(0.4)  # at t = 2.5 s
    assert bore.t_h == pytest.approx(2.5)
    assert bore.v_j == pytest.approx(3.5)  # at t = 2.75 s; the 10 m/s spike and 5 m/s late wave excluded
    assert bore.t_v == pytest.approx(2.75)
    assert bore.d_s == 0.0 and bore.h_b == pytest.approx(0.4)
    assert bore.method == "max"


def test_extract_front_method(no_warnings):
    bore = extract_bore(T, _synthetic_rise(T), _synthetic_velocity(T), method="front")
    # max velocity on the rising limb 2.04 s .. 2.5 s: u(2.5) = 2 + 2 * 0.5 = 3.0 m/s
    assert bore.h_j == pytest.approx(0.4)
    assert bore.v_j == pytest.approx(3.0)
    assert bore.t_v == pytest.approx(2.5)


def test_extract_momentum_method(no_warnings):
    bore = extract_bore(T, _synthetic_rise(T), _synthetic_velocity(T), method="momentum")
    # h u^2 rises until the velocity peak at 2.75 s (d/dt > 0 there), then both fall:
    # h(2.75) = 0.4 * (6 - 2.75)/3.5 = 0.371429 m, u = 3.5 m/s, h u^2 = 4.55 m3/s2
    assert bore.t_v == pytest.approx(2.75) and bore.t_h == pytest.approx(2.75)
    assert bore.h_j == pytest.approx(0.4 * 3.25 / 3.5)
    assert bore.v_j == pytest.approx(3.5)


def test_extract_standing_water_with_window(no_warnings):
    # bed 0.2 m below still water (d_s = 0.2 m); eta above still water = the rise; the gauge stays wet
    # and a reflected bore adds 0.5 m (triangle, peak at 4.5 s) while the first wave recedes
    eta = _synthetic_rise(T)
    eta[T > 6.5] = 0.0
    refl = (T > 4.0) & (T < 5.0)
    eta[refl] += 0.5 - 1.0 * np.abs(T[refl] - 4.5)
    u = np.nan_to_num(_synthetic_velocity(T), nan=0.0)
    # without a window the reflected bore's 0.4 * 1.5/3.5 + 0.5 = 0.671429 m is taken
    whole = extract_bore(T, eta, u, bed_level=-0.2)
    assert whole.h_j == pytest.approx(0.4 * 1.5 / 3.5 + 0.5)
    # window 1.505 s after arrival (not 1.5, to keep clear of a sample): threshold 5 % of
    # 0.671429 = 0.033571 m -> arrival 2.05 s, window to 3.55 s, before the reflection at 4 s
    bore = extract_bore(T, eta, u, bed_level=-0.2, window=1.505)
    assert bore.t_arrival == pytest.approx(2.05)
    assert bore.window == pytest.approx((2.05, 3.55))
    assert bore.h_j == pytest.approx(0.4)
    assert bore.d_s == pytest.approx(0.2) and bore.h_b == pytest.approx(0.6)
    assert bore.v_j == pytest.approx(3.5)


def test_extract_short_window_and_threshold(no_warnings):
    # threshold 0.1 m: 0.8 (t - 2) > 0.1 -> t > 2.125 -> 2.13 s; window 0.205 s -> to 2.33 s
    bore = extract_bore(T, _synthetic_rise(T), _synthetic_velocity(T), wet_threshold=0.1, window=0.205)
    assert bore.t_arrival == pytest.approx(2.13)
    assert bore.h_j == pytest.approx(0.8 * 0.33)  # 0.264 m at 2.33 s
    assert bore.v_j == pytest.approx(2.0 + 2.0 * 0.33)  # 2.66 m/s


def test_extract_dry_land_gauge_and_nan_elevation(no_warnings):
    # gauge on land 0.1 m above still water; the plugin reports NaN while dry, eta = 0.1 + depth when wet
    r = _synthetic_rise(T)
    eta = np.where(r > 0, 0.1 + r, np.nan)
    bore = extract_bore(T, eta, _synthetic_velocity(T), bed_level=0.1)
    assert bore.d_s == 0.0
    assert bore.h_j == pytest.approx(0.4)
    assert bore.v_j == pytest.approx(3.5)


def test_extract_vector_velocity_and_direction(no_warnings):
    u = np.nan_to_num(_synthetic_velocity(T))
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    vel = np.column_stack([u * c, u * s, np.zeros_like(u)])
    along = extract_bore(T, _synthetic_rise(T), vel, direction=(c, s, 0.0))
    assert along.v_j == pytest.approx(3.5)
    x_only = extract_bore(T, _synthetic_rise(T), vel)  # default +x: 3.5 cos 30 = 3.0311 m/s
    assert x_only.v_j == pytest.approx(3.5 * c)
    scaled = extract_bore(T, _synthetic_rise(T), vel, direction=(2 * c, 2 * s, 0.0))  # normalised
    assert scaled.v_j == pytest.approx(3.5)


def test_extract_then_evaluate(no_warnings):
    bore = extract_bore(T, _synthetic_rise(T), _synthetic_velocity(T))
    # OSU with h = 0.4 m, v = 3.5 m/s: 0.5*9810*0.16 + 1000*0.4*12.25 + 1000*9.81^(1/3)*(1.4)^(4/3)
    #   = 784.8 + 4900 + 2140.7026 * 1.566165 = 784.8 + 4900 + 3352.69 = 9037.49 N/m
    load = dc.osu(bore, 1.0)
    expected = 784.8 + 4900.0 + 1000.0 * 9.81 ** (1 / 3) * 1.4 ** (4 / 3)
    assert load.force_per_width == pytest.approx(expected, rel=1e-9)
    assert load.force_per_width == pytest.approx(9037.49, rel=1e-5)


def test_extract_no_bore_and_bad_inputs():
    with pytest.raises(NoBoreError):
        extract_bore(T, np.zeros_like(T), np.ones_like(T))
    with pytest.raises(NoBoreError):
        extract_bore(T, np.full_like(T, -0.1), np.ones_like(T), bed_level=-0.5)  # only a drawdown
    with pytest.raises(NoBoreError):
        extract_bore(T, _synthetic_rise(T), np.ones_like(T), wet_threshold=1.0)
    with pytest.raises(ValueError):
        extract_bore(T[::-1], _synthetic_rise(T), np.ones_like(T))
    with pytest.raises(ValueError):
        extract_bore(T, _synthetic_rise(T)[:-1], np.ones_like(T))
    with pytest.raises(ValueError):
        extract_bore(T, _synthetic_rise(T), np.ones_like(T), method="mean")
    with pytest.raises(ValueError):
        extract_bore(T, _synthetic_rise(T), np.full_like(T, np.nan))
    with pytest.raises(ValueError):
        extract_bore(T, _synthetic_rise(T), np.ones_like(T), direction=(1.0, 0.0))


def test_extract_negative_velocity_warns():
    with pytest.warns(BoreExtractionWarning, match="direction"):
        bore = extract_bore(T, _synthetic_rise(T), np.full_like(T, -1.0))
    assert bore.v_j == 0.0
