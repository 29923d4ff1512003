"""The example notebook (examples/notebook.ipynb) runs from top to bottom (Debian's python3-nbclient,
python3-nbformat, python3-ipykernel), and the result objects' short forms hold."""
import os

import pytest

import liftoff

SOURCE = os.environ.get("LIFTOFF_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def test_example_notebook_runs():
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # the kernel's debugger: no frozen-module note
    path = os.path.join(SOURCE, "examples", "notebook.ipynb")
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": os.path.dirname(path)}})
    client.execute()  # raises CellExecutionError on the first failing cell
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    htmls = [o["data"]["text/html"] for o in outputs if "data" in o and "text/html" in o["data"]]
    assert any("liftoff optimisation: optimal" in h for h in htmls)
    assert any("liftoff_mass_kg" in h for h in htmls)      # the sweep's DataFrame
    assert any("image/png" in o.get("data", {}) for o in outputs)   # the figure


def test_short_forms(tmp_path):
    run = liftoff.optimize(os.path.join(SOURCE, "cases", "kslv2-case1.yaml"), out=str(tmp_path / "c1"))
    assert len(repr(run)) < 2000 and "status='optimal'" in repr(run)
    assert len(repr(run.result)) < 2000 and len(repr(run.trajectory)) < 2000
    assert "<table" in run._repr_html_()
    df = run.trajectory.to_dataframe()
    assert df.shape == (len(run.trajectory.time_s), len(run.trajectory))
    again = liftoff.read_result(str(tmp_path / "c1"))
    assert again.status == "optimal" and again.result.liftoff_mass_kg == pytest.approx(run.result.liftoff_mass_kg)
    m = liftoff.load_mission(os.path.join(SOURCE, "cases", "kslv2-case1.yaml"))
    assert "liftoff mission" in m._repr_html_() and len(repr(m)) < 2000
    with pytest.raises(liftoff.InputError):
        liftoff.read_impacts(str(tmp_path))


def test_sweep_progress(capsys):
    points = liftoff.sweep(os.path.join(SOURCE, "cases", "kslv2-case1.yaml"), {"vehicle.payload_mass_kg": [3000]},
                           progress=True)
    assert len(points) == 1 and "liftoff sweep" in capsys.readouterr().err
