"""sw.batch: the command line's batch runner from Python."""
import os

import swarmanoid as sw
from conftest import experiment, wheels_xml


def test_a_batch_of_two_runs_gives_two_rows(tmp_path):
    rows = sw.batch(experiment("diffusion.xml"), runs=2, out=tmp_path / "sweep", ticks=5, jobs=2,
                    set={"arena/distribute/entity/@quantity": 4})
    assert [r["status"] for r in rows] == ["ok", "ok"]
    assert sorted(r["seed"] for r in rows) == [1, 2]


def test_a_relative_plugin_path_means_the_current_folder_in_every_run(tmp_path, monkeypatch):
    # The runs start in their own folders: a relative SWARMANOID_PLUGIN_PATH entry must still name
    # the folder it named where the batch was started (here: where the test plugins are).
    folders = os.environ["SWARMANOID_PLUGIN_PATH"].split(":")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("SWARMANOID_PLUGIN_PATH", ":".join(os.path.relpath(f, tmp_path) for f in folders))
    assert not os.path.isabs(os.environ["SWARMANOID_PLUGIN_PATH"].split(":")[-1])
    (tmp_path / "wheels.xml").write_text(wheels_xml("cpp", robots=2, length=1))
    rows = sw.batch("wheels.xml", runs=2, out="sweep", ticks=3, jobs=1)
    assert [r["status"] for r in rows] == ["ok", "ok"], rows
