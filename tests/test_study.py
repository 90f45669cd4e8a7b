"""Study files: parsing, one-line errors, stable run ids, demand scaling."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from sumo_apf.cli import main
from sumo_apf.errors import InputError
from sumo_apf.study import load_study, write_scaled_sumocfg

NETWORKS = Path(__file__).resolve().parents[1] / "networks"
STRAIGHT = NETWORKS / "straight.sumocfg"


def write(tmp_path: Path, body: str, name: str = "study.toml") -> Path:
    path = tmp_path / name
    path.write_text(f'[study]\nname = "t"\nbase = "{STRAIGHT}"\nend = 5.0\n' + body)
    return path


def test_cartesian_product_and_seed_range(tmp_path):
    study = load_study(
        write(
            tmp_path,
            "[sweep]\nseed = { start = 3, count = 2 }\n"
            'planner = ["sumo", "apf"]\nscale = [0.5, 1.0]\n'
            '"apf.step_length" = [0.5, 1.0]\n',
        )
    )
    assert len(study.runs) == 16
    assert {r.seed for r in study.runs} == {3, 4}
    assert {r.overrides["apf.step_length"] for r in study.runs} == {0.5, 1.0}
    assert len({r.run_id for r in study.runs}) == 16  # distinct
    assert all(len(r.run_id) == 12 for r in study.runs)


def test_run_ids_are_stable_and_follow_the_inputs(tmp_path):
    body = '[sweep]\nseed = [1, 2]\nplanner = ["sumo"]\n'
    a = [r.run_id for r in load_study(write(tmp_path, body)).runs]
    b = [r.run_id for r in load_study(write(tmp_path, body, "other.toml")).runs]
    assert a == b  # same inputs, same ids, whatever the study file is called
    c = [
        r.run_id
        for r in load_study(
            write(tmp_path, body.replace("[sweep]", '[sweep]\n"ego.desired_speed" = 15.0'))
        ).runs
    ]
    assert set(a).isdisjoint(c)
    p = tmp_path / "end.toml"
    p.write_text(f'[study]\nbase = "{STRAIGHT}"\nend = 6.0\n' + body)
    assert set(a).isdisjoint(r.run_id for r in load_study(p).runs)


@pytest.mark.parametrize(
    ("body", "expected"),
    [
        ("[sweep]\nfoo = [1]\n", "unknown sweep key 'foo'"),
        ('[sweep]\n"apf.nope" = [1.0]\n', "unknown configuration key 'apf.nope'"),
        ('[sweep]\n"nosection.x" = [1.0]\n', "unknown configuration section 'nosection'"),
        ('[sweep]\n"apf.step_length" = ["big"]\n', "apf.step_length = 'big': expected a number"),
        ('[sweep]\n"apf.step_length" = [-1.0]\n', "expected a value >= 0"),
        ('[sweep]\nplanner = ["magic"]\n', "sweep.planner value 'magic'"),
        ("[sweep]\nscale = [0]\n", "sweep.scale value 0: expected a number > 0"),
        ('[sweep]\n"timing.planner_dt" = [0.055]\n', "is not a whole multiple of timing.plant_dt"),
        ("[sweep]\nseed = { start = 1 }\n", "sweep.seed"),
        ("[sweep]\nseed = [1.5]\n", "sweep.seed value 1.5"),
        ("[sweep]\nseed = [1, 1]\n", "repeated values"),
        ("[other]\nx = 1\n", "unknown table [other]"),
    ],
)
def test_errors_are_one_line_naming_the_key(tmp_path, body, expected):
    with pytest.raises(InputError) as err:
        load_study(write(tmp_path, body))
    assert expected in str(err.value)
    assert "\n" not in str(err.value)
    assert str(tmp_path / "study.toml") in str(err.value)


def test_unknown_study_key_and_missing_base(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[study]\nbase = "nope.sumocfg"\n')
    with pytest.raises(InputError, match="study.base 'nope.sumocfg' does not exist"):
        load_study(p)
    p.write_text(f'[study]\nbase = "{STRAIGHT}"\nsteps = 3\n')
    with pytest.raises(InputError, match="unknown key study.steps"):
        load_study(p)


def test_cli_prints_the_error_and_exits_2(tmp_path, capsys):
    path = write(tmp_path, '[sweep]\n"apf.nope" = [1.0]\n')
    assert main(["batch", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("sumo-apf: error:") and "apf.nope" in err and "\n" not in err


def test_scaled_sumocfg_scales_every_type_but_the_egos(tmp_path):
    cfg = write_scaled_sumocfg(NETWORKS / "curve_dense.sumocfg", 0.5, tmp_path)
    root = ET.parse(cfg).getroot()
    net = root.find("input/net-file").get("value")
    assert Path(net).is_absolute() and Path(net).is_file()
    routes = ET.parse(root.find("input/route-files").get("value")).getroot()
    scales = {vt.get("id"): vt.get("scale") for vt in routes.iter("vType")}
    assert scales == {"ego_type": None, "car": "0.5", "truck": "0.5"}


def test_scaled_demand_from_gzipped_routes_is_plain_xml(tmp_path):
    import gzip

    src = ET.parse(NETWORKS / "curve_dense.sumocfg").getroot()
    for name in ("curve.net.xml", "curve_dense.rou.xml"):
        (tmp_path / f"{name}.gz").write_bytes(gzip.compress((NETWORKS / name).read_bytes()))
    src.find("input/net-file").set("value", "curve.net.xml.gz")
    src.find("input/route-files").set("value", "curve_dense.rou.xml.gz")
    ET.ElementTree(src).write(tmp_path / "gz.sumocfg")
    cfg = write_scaled_sumocfg(tmp_path / "gz.sumocfg", 0.5, tmp_path / "out")
    route_file = Path(ET.parse(cfg).getroot().find("input/route-files").get("value"))
    assert route_file.suffix == ".xml"  # a plain copy, named so
    scales = {vt.get("id"): vt.get("scale") for vt in ET.parse(route_file).getroot().iter("vType")}
    assert scales == {"ego_type": None, "car": "0.5", "truck": "0.5"}


def test_penetration_is_a_sweep_key_with_its_own_run_ids(tmp_path):
    study = load_study(write(tmp_path, "ssm = true\n[sweep]\nseed = [1, 2]\n"
                                       "penetration = [0.0, 0.25]\n"))  # fmt: skip
    assert [(r.seed, r.penetration, r.ssm) for r in study.runs] == [
        (1, 0.0, True), (1, 0.25, True), (2, 0.0, True), (2, 0.25, True)]  # fmt: skip
    assert study.runs[1].sweep_values()["penetration"] == 0.25
    assert len({r.run_id for r in study.runs}) == 4
    # a one-ego study's ids are what they were before penetration existed
    plain = load_study(write(tmp_path, "[sweep]\nseed = [1]\n", "plain.toml"))
    assert "penetration" not in plain.runs[0].sweep_values()
    with pytest.raises(InputError, match=r"sweep.penetration value 1.5: expected a share"):
        load_study(write(tmp_path, "[sweep]\npenetration = [0.5, 1.5]\n", "bad.toml"))
    with pytest.raises(InputError, match="study.ssm"):
        load_study(write(tmp_path, 'ssm = "yes"\n', "bad2.toml"))


def test_sumo_home_in_the_base_names_sumos_own_scenarios(tmp_path, monkeypatch):
    import sumo

    monkeypatch.delenv("SUMO_HOME", raising=False)
    path = tmp_path / "s.toml"
    path.write_text('[study]\nbase = "${SUMO_HOME}/tools/game/ramp.sumocfg"\nend = 5.0\n')
    assert load_study(path).base == (Path(sumo.SUMO_HOME) / "tools/game/ramp.sumocfg").resolve()


def test_the_copied_sumocfg_still_finds_every_file_it_reads(tmp_path):
    """SUMO's shipped ramp names a gui-settings-file; SUMO refuses to start a copy that
    cannot find it (every batch run of the shipped ramp failed so)."""
    import sumo

    from sumo_apf.sumo.session import SumoSession, read_sumocfg

    shipped = Path(sumo.SUMO_HOME) / "tools" / "game" / "ramp.sumocfg"
    copy = write_scaled_sumocfg(shipped, 1.0, tmp_path / "sumo")
    root = ET.parse(copy).getroot()
    files = [el.get("value") for el in root.iter() if el.tag.endswith(("-file", "-files"))]
    assert files and all(Path(f).is_absolute() and Path(f).is_file() for f in files)
    with SumoSession(read_sumocfg(copy), seed=1) as session:
        session.api.simulationStep()
