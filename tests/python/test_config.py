"""Configs from Python: every bad input of the CLI's config battery (tests/config_load_test.cpp,
config_overrides_test.cpp, config_layout_test.cpp, cli_config_test.cpp) raises ConfigError with
the key, file, line and column the tests there expect, and with the very text `mfswarm config`
prints; a dict config keeps its key and the line of its YAML text; file trouble is an OSError."""
import pathlib

import pytest

import mfswarm
from conftest import QUICK, cli

# (YAML text, the first problem's key, line, column); None: only compared with the CLI.
BATTERY = [
    ("mfg:\n  gama: 1\n", "mfg.gama", 2, 3),
    ("geometry:\n  gamma: 1\n", "geometry.gamma", 2, 3),
    ("mgf:\n  gamma: 1\n", "mgf", 1, 1),
    ("time:\n  zzzzzz: 1\n", "time.zzzzzz", 2, 3),
    ("mfg.gamma: 1\n", "mfg.gamma", 1, 1),
    ("mfg:\n  gamma: 1\n  beta: 0.5\n  gamma: 2\n", "mfg.gamma", 4, 3),
    ("mfg:\n  gamma: 1\nsim:\n  seed: 2\nmfg:\n  beta: 0.5\n", "mfg", 5, 1),
    ("sim: {seed: 1, seed: 2}\n", "sim.seed", 1, 16),
    ("mfg:\n  gamma: abc\n", "mfg.gamma", 2, 10),
    ('mfg:\n  gamma: "10"\n', "mfg.gamma", 2, 10),
    ("mfg:\n  gamma: !!str 10\n", "mfg.gamma", 2, 10),
    ("geometry:\n  num_uavs: 2.5\n", "geometry.num_uavs", 2, 13),
    ("geometry:\n  num_uavs: 1e2\n", "geometry.num_uavs", 2, 13),
    ("mfg:\n  gamma: {a: 1}\n", "mfg.gamma", 2, 10),
    ("mfg:\n  gamma: [1, 2]\n", "mfg.gamma", 2, 10),
    ("mfg:\n  gamma:\n", "mfg.gamma", 2, 3),
    ("output:\n  per_replication: yes\n", "output.per_replication", 2, 20),
    ("sim:\n  control: tabel\n", "sim.control", 2, 12),
    ("channel:\n  shadowing: tgpp\n", "channel.shadowing", 2, 14),
    ("channel:\n  consistency: foo\n", "channel.consistency", 2, 16),
    ("mfg: 3\n", "mfg", 1, 6),
    ("- 1\n- 2\n", "", 1, 1),
    ("mfg:\n  gamma: .inf\n", "mfg.gamma", 2, 10),
    ("mfg:\n  gamma: .nan\n", "mfg.gamma", 2, 10),
    ("mfg:\n  gamma: 1e999\n", "mfg.gamma", 2, 10),
    ("mfg:\n  beta: 0.7\n", "mfg.beta", 2, 9),
    ("mfg:\n  beta: 0\n", "mfg.beta", 2, 9),
    ("geometry:\n  safety_distance: -1\n", "geometry.safety_distance", 2, 20),
    ("geometry:\n  num_uavs: 1\n", "geometry.num_uavs", 2, 13),
    ("sim:\n  seed: -1\n", "sim.seed", 2, 9),
    ("sim:\n  replications: 99999999999999999999999\n", "sim.replications", 2, 17),
    ("mfg:\n  anderson_window: 0\n", "mfg.anderson_window", 2, 20),
    ("sim:\n  collision_every: 0\n", "sim.collision_every", 2, 20),
    ("geometry:\n  x_min: 300\n  x_max: 0\n", "geometry.x_max", 3, 10),
    ("users:\n  center_x: 280\n", "users.center_x", 2, 13),
    ("initial:\n  mean_x: 301\n", "initial.mean_x", 2, 11),
    ("geometry:\n  altitude: 20\n", "geometry.altitude", 2, 13),
    ("geometry:\n  x_min: -4000\n", "geometry.x_min", 2, 10),
    ("channel:\n  scenario: uma_av\ngeometry:\n  altitude: 22.5\n", "geometry.altitude", 4, 13),
    ("channel:\n  scenario: uma_av\ngeometry:\n  x_max: 4200\n", "geometry.x_max", 4, 10),
    ("channel:\n  scenario: rma_av\ngeometry:\n  altitude: 10\n", "geometry.altitude", 4, 13),
    ("channel:\n  scenario: rma_av\ngeometry:\n  altitude: 300.5\n", "geometry.altitude", 4, 13),
    ("channel:\n  scenario: rma_av\ngeometry:\n  x_min: -10000\n", "geometry.x_min", 4, 10),
    ("mfg:\n  dx: 0.7\n", "mfg.dx", 2, 7),
    ("mfg:\n  dx: 50\n", "mfg.dx", 2, 7),
    ("mfg:\n  dx: 0.0001\n", "mfg.dx", 2, 7),
    ("mfg:\n  dt: 50\n", "mfg.dt", 2, 7),
    ("sim:\n  dt: 0.03\n", "sim.dt", 2, 7),
    ("costs:\n  w_e: 0\n  w_f: 0\n", "costs.w_f", 3, 8),
    ("time:\n  horizon: 10\nusers:\n  height: 400\n", "users.height", 4, 11),
    ("geometry:\n  dims: 2\n  y_min: 300\n  y_max: 0\n", "geometry.y_max", 4, 10),
    ("geometry:\n  dims: 2\nusers:\n  center_y: 20\n", "users.center_y", 4, 13),
    ("mfg:\n  table_every: 7\n", "mfg.table_every", 2, 16),
    ("mfg:\n  coarse_grids: 6\n", "mfg.coarse_grids", 2, 17),
    ("mfg:\n  velocity_storage: single\n", "mfg.velocity_storage", 2, 21),
    ("sim:\n  cs_alignment: -1\n", "sim.cs_alignment", 2, 17),
    ("sim:\n  cs_repulsion: -0.5\n", "sim.cs_repulsion", 2, 17),
    ("sim:\n  cs_repulsion_exponent: 1\n", "sim.cs_repulsion_exponent", 2, 26),
    ("sim:\n  control: cucker_smale\n  cs_alignment: -1\n", "sim.cs_alignment", 3, 17),
    ("mfg:\n  gamma: 1\nsim:\n  control: cucker_smale\n  cs_alignment: 30\n", "sim.cs_alignment",
     5, 17),
    ("geometry:\n  num_uavs: 10001\nsim:\n  control: cucker_smale\n  cs_method: exact\n",
     "geometry.num_uavs", None, None),
    ("geometry:\n  dims: 2\n  num_uavs: 10001\nsim:\n  control: cucker_smale\n",
     "sim.cs_method", None, None),
    ("mfg:\n  gamma: [1, 2\nsim:\n  seed: 1\n", "", 3, 4),
    ("mfg:\n  gamma: 1\n---\nsim:\n  seed: 1\n", "", 3, 1),
    (",", "", 1, 1),
    ("users:\n  hotspots:\n    - {center_x: 100, extent: -5}\n", None, None, None),
    ("users:\n  hotspots:\n    - {center_x: 100, extent: 5, colour: 1}\n", None, None, None),
    ("users:\n  hotspots: []\n", None, None, None),
    ("users:\n  map: missing.csv\n", "users.map", 2, 3),
    ("users:\n  center_x: 150\n  hotspots:\n    - {center_x: 100, extent: 10, share: 1}\n",
     "users.center_x", 2, 13),
]


def cli_problems(path):
    """The problems `mfswarm config` prints for a file, without the leading "error: "."""
    r = cli("config", "--config", path, check=False)
    assert r.returncode == 2, r.stderr
    return [line[len("error: "):] for line in r.stderr.splitlines() if line.startswith("error: ")]


@pytest.mark.parametrize("yaml,key,line,column", BATTERY)
def test_every_bad_input_raises_config_error_with_its_key_and_line(tmp, yaml, key, line, column):
    path = tmp / "bad.yaml"
    path.write_text(yaml)
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.load_config(path)
    err = e.value
    assert isinstance(err, ValueError)
    assert [p.text for p in err.problems] == cli_problems(path)  # the CLI's very messages
    assert str(err) == "\n".join(cli_problems(path))
    if key is not None:
        assert err.key == key
    if line is not None:
        assert (err.file, err.line, err.column) == (str(path), line, column)
    assert err.key == err.problems[0].key and err.message == err.problems[0].message


def test_every_problem_of_one_input_is_reported_together(tmp):
    path = tmp / "bad.yaml"
    path.write_text("mfg:\n  gama: 1\n  beta: 0.9\nsim:\n  replications: many\n")
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.load_config(path)
    assert [(p.key, p.line) for p in e.value.problems] == [
        ("mfg.gama", 2), ("sim.replications", 5), ("mfg.beta", 3)]
    assert e.value.problems[1].text.endswith("sim.replications: expected an integer, got 'many'")


# Overrides as the CLI's --set: a dict of key and value (a string goes in as written).
OVERRIDES = [
    ({"mfg.gama": 1}, ["mfg.gama=1"], "mfg.gama"),
    ({"gamma": 1}, ["gamma=1"], "gamma"),
    ({"mfg.gamma": "abc"}, ["mfg.gamma=abc"], "mfg.gamma"),
    ({"mfg.gamma": ""}, ["mfg.gamma="], "mfg.gamma"),
    ({"sim.replications": 2.5}, ["sim.replications=2.5"], "sim.replications"),
    ({"mfg.gamma": "[1"}, ["mfg.gamma=[1"], "mfg.gamma"),
    ({"mfg.beta": 0.6}, ["mfg.beta=0.6"], "mfg.beta"),
    ({"geometry.x_max": 200}, ["geometry.x_max=200"], None),
    ({"users.hotspots": [{"center_x": 100, "extent": -5}]},
     ["users.hotspots=[{center_x: 100, extent: -5}]"], None),
]


@pytest.mark.parametrize("overrides,set_texts,key", OVERRIDES)
def test_overrides_fail_as_the_clis_set(overrides, set_texts, key):
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.load_config(None, overrides)
    r = cli("config", *[a for s in set_texts for a in ("--set", s)], check=False)
    assert r.returncode == 2
    expected = [x[len("error: "):] for x in r.stderr.splitlines() if x.startswith("error: ")]
    assert [p.text for p in e.value.problems] == expected
    if key is not None:
        assert e.value.key == key and e.value.file == "--set" and e.value.line == 0


# A dict config: file "<dict>", and the line of its YAML text (mfswarm.config_yaml(d)).
DICTS = [
    ({"mfg": {"gama": 1}}, "mfg.gama", 2),
    ({"mfg": {"gamma": "10"}}, "mfg.gamma", 2),  # a string is a string, not a number
    ({"geometry": {"num_uavs": 2.5}}, "geometry.num_uavs", 2),
    ({"sim": {"control": "tabel"}}, "sim.control", 2),
    ({"mfg": {"dx": 0.5, "beta": 0.7}}, "mfg.beta", 3),
    ({"geometry": {"x_min": 300.0, "x_max": 0.0}}, "geometry.x_max", 3),
    ({"mgf": {"gamma": 1}}, "mgf", 1),
    ({"users": {"hotspots": [{"center_x": 100, "extent": -5}]}}, "users.hotspots[0].extent", 3),
]


@pytest.mark.parametrize("config,key,line", DICTS)
def test_a_dict_config_keeps_key_and_line(tmp, config, key, line):
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.load_config(config)
    err = e.value
    assert err.file == "<dict>" and err.line == line
    if key is not None:
        assert err.key == key
    text = mfswarm.config_yaml(config)
    assert err.yaml == text
    assert err.key.split(".")[-1].split("[")[0] in text.splitlines()[err.line - 1]
    # The CLI reads the same text with the same problems (only the file's name differs).
    (tmp / "d.yaml").write_text(text)
    assert [p.text.replace("<dict>", str(tmp / "d.yaml")) for p in err.problems] == \
        cli_problems(tmp / "d.yaml")


def test_file_trouble_is_an_os_error(tmp):
    with pytest.raises(FileNotFoundError):
        mfswarm.load_config(tmp / "missing.yaml")
    with pytest.raises(IsADirectoryError):
        mfswarm.load_config(tmp)
    with pytest.raises(OSError):
        mfswarm.load_policy(tmp / "missing.h5")
    (tmp / "noise.h5").write_bytes(b"not hdf5 at all" * 100)
    with pytest.raises(mfswarm.FileError) as e:  # an OSError and a ConfigError
        mfswarm.load_policy(tmp / "noise.h5")
    assert isinstance(e.value, OSError) and isinstance(e.value, ValueError)
    assert "is not an HDF5 file" in str(e.value)
    policy = mfswarm.solve(QUICK)
    with pytest.raises(OSError):
        policy.save(tmp / "no such folder" / "p.h5")
    with pytest.raises(mfswarm.FileError) as e:
        mfswarm.nash(QUICK, [4], replications=2, output=tmp / "no such folder" / "n.h5")
    assert e.value.errno == 2 and "does not exist" in str(e.value)


def test_an_empty_file_is_refused_as_by_the_cli(tmp):
    (tmp / "empty.yaml").write_text("# nothing yet\n")
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.load_config(tmp / "empty.yaml")
    assert "empty" in str(e.value) and e.value.file == str(tmp / "empty.yaml")


def test_dict_and_dump_round_trip_and_equal_the_cli():
    c = mfswarm.load_config(QUICK, {"mfg.gamma": 1, "wind.model": "ou"})
    out = cli("config", "--config", QUICK, "--set", "mfg.gamma=1", "--set", "wind.model=ou").stdout
    # the CLI's YAML, then the airframe's figures as comment lines after it
    assert out.startswith(c.dump()) and out[len(c.dump()):].startswith("# airframe:")
    d = c.to_dict()
    assert d["mfg"]["gamma"] == 1.0 and d["wind"]["model"] == "ou"
    assert isinstance(d["geometry"]["num_uavs"], int) and d["geometry"]["num_uavs"] == 20
    assert isinstance(d["output"]["per_replication"], bool)
    assert c["mfg.gamma"] == 1.0 and c["sim.seed"] == d["sim"]["seed"]
    again = mfswarm.load_config(d)
    assert again == c and again.dump() == c.dump()  # bit for bit
    assert again.source is None or again.source == "<dict>"
    assert c.with_overrides({"mfg.gamma": 2}).differing_keys(c) == ["mfg.gamma"]
    assert mfswarm.load_config(c, {"mfg.gamma": 1}) == c
    with pytest.raises(KeyError):
        c["mfg.gama"]
    # Every key of the field table is in the dict: new keys need no change in the module.
    for key in c.keys():
        section, name = key.split(".")
        assert name in d[section], key


def test_a_layout_round_trips_through_a_dict():
    path = pathlib.Path(QUICK).parent / "two_hotspots_plane.yaml"
    c = mfswarm.load_config(path)
    hotspots = c["users.hotspots"]
    assert len(hotspots) == 2 and hotspots[0]["shape"] == "uniform"
    assert mfswarm.load_config(c.to_dict()) == c
