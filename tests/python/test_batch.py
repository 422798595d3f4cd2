"""sw.batch: the command line's batch runner from Python."""
import swarmanoid as sw
from conftest import experiment


def test_a_batch_of_two_runs_gives_two_rows(tmp_path):
    rows = sw.batch(experiment("diffusion.xml"), runs=2, out=tmp_path / "sweep", ticks=5, jobs=2,
                    set={"arena/distribute/entity/@quantity": 4})
    assert [r["status"] for r in rows] == ["ok", "ok"]
    assert sorted(r["seed"] for r in rows) == [1, 2]
