"""lwm.run runs a unit as the CLI does; lwm.load_result reads result files."""
import json

import pytest

import lwm
from conftest import cli_run


def test_run_returns_the_result_the_cli_writes(tmp_path):
    r = lwm.run("metaworld/reach", pipeline="lwm", seed=1, episodes=2, out=tmp_path / "py",
                overrides={"upsample.max_step": 0.02, "action": {"iterations": 8}})
    assert r["format"] == "lwm-result-1" and r["unit"] == {"task": "metaworld/reach", "pipeline": "lwm", "seed": 1}
    assert len(r["episodes"]) == 2 and (tmp_path / "py" / "pipeline.xml").exists()
    assert r == {**lwm.load_result(tmp_path / "py"), "result_file": r["result_file"]}
    c = cli_run("metaworld/reach", "lwm", seed=1, episodes=2, out=tmp_path / "cli",
                sets=("upsample.max_step=0.02", "action.iterations=8"))
    for a, b in zip(r["episodes"], c["episodes"]):
        assert (a["seed"], a["length"], a["return"], a["executed"]) == (b["seed"], b["length"], b["return"],
                                                                      b["executed"])
    assert r["effective_pipeline"] == c["effective_pipeline"]


def test_run_refuses_bad_configuration(tmp_path):
    with pytest.raises(ValueError, match="max_stepp"):
        lwm.run("metaworld/reach", episodes=1, out=tmp_path, overrides={"upsample.max_stepp": 1})
    with pytest.raises(ValueError, match="newtno"):
        lwm.run("metaworld/reach", episodes=1, out=tmp_path, overrides={"action": "newtno"})
    with pytest.raises(ValueError, match="unknown setting"):
        lwm.run("metaworld/reach", episodes=1, out=tmp_path, overrides={"upsampler.max_step": 1})
    with pytest.raises(ValueError, match="no-such"):
        lwm.run("metaworld/reach", pipeline="no-such", out=tmp_path)
    with pytest.raises(ValueError, match="episodes"):
        lwm.run("metaworld/reach", episodes=-2, out=tmp_path)


def test_load_result_refuses_other_files(tmp_path):
    (tmp_path / "a.json").write_text(json.dumps({"format": "something-else"}))
    with pytest.raises(ValueError, match="not an lwm result"):
        lwm.load_result(tmp_path / "a.json")
    (tmp_path / "b.json").write_text("{not json")
    with pytest.raises(ValueError, match="not JSON"):
        lwm.load_result(tmp_path / "b.json")
    with pytest.raises(FileNotFoundError):
        lwm.load_result(tmp_path / "missing")
