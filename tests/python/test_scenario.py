# carry.load, carry.Scenario: read, change and write scenarios; errors as the CLI gives them.
import pytest

import carry
from conftest import N6, carry_cli


def test_version_is_the_programs():
    assert carry.__version__ == carry_cli("--version").stdout.split()[-1]


def test_load_applies_overrides_as_set_does():
    sc = carry.load(N6, set={"controller.k": 0.3, "simulation.duration": 12.5})
    d = sc.to_dict()
    assert d["controller"]["k"] == 0.3
    assert d["simulation"]["duration"] == 12.5
    assert sc.duration == 12.5
    assert sc.robots == 6
    assert sc.overrides == ["controller.k=0.3", "simulation.duration=12.5"]
    # A block as a value replaces it whole, as --set does; strings stay strings.
    sc = carry.load(N6, set={"avoidance": {"enabled": True, "law": "gap"}})
    assert sc.avoidance == "gap"


def test_bad_keys_and_values_raise_input_error_with_the_cli_message():
    with pytest.raises(carry.InputError) as e:
        carry.load(N6, set={"controller.kk": 0.3})
    cli = carry_cli("validate", N6, "--set", "controller.kk=0.3", check=False)
    assert cli.returncode == 2
    assert cli.stderr.strip() == "error: " + str(e.value)
    with pytest.raises(carry.InputError, match=r"<dict>:\d+:\d+: robots.count: must be in \[1, 10000\], got -1"):
        carry.Scenario.from_dict({"robots": {"count": -1}})
    with pytest.raises(carry.InputError, match="nope.yaml: cannot open"):
        carry.load("nope.yaml")
    with pytest.raises(carry.InputError, match=r"<text>:2:\d+: controller.k"):
        carry.Scenario.from_yaml("controller:\n  k: -1\n")
    assert issubclass(carry.InputError, ValueError)


def test_to_yaml_is_what_carry_run_accepts_and_runs_the_same(tmp_path):
    sc = carry.load(N6, set={"simulation.duration": 10})
    path = tmp_path / "written.yaml"
    sc.save(path)
    assert carry_cli("validate", path).returncode == 0
    again = carry.load(path)
    assert again.to_yaml() == sc.to_yaml()
    assert carry.Scenario.from_yaml(sc.to_yaml()).to_yaml() == sc.to_yaml()


def test_from_dict_round_trips_to_dict():
    sc = carry.load(N6, set={"robots": {"count": 4, "placement": "random"}})
    back = carry.Scenario.from_dict(sc.to_dict())
    assert back.to_yaml() == sc.to_yaml()
    assert back.robots == 4


def test_with_set_leaves_the_original_alone():
    sc = carry.load(N6)
    k = sc.to_dict()["controller"]["k"]
    changed = sc.with_set({"controller.k": 2 * k})
    assert changed.to_dict()["controller"]["k"] == 2 * k
    assert sc.to_dict()["controller"]["k"] == k
    assert changed.overrides == [f"controller.k={2 * k}"]
