"""The examples under examples/python run on the package and say what they find."""
import subprocess
import sys

from conftest import EXAMPLE, SOURCE_DIR


def test_tour_runs_cell_by_cell_as_a_script(tmp_path):
    p = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python" / "tour.py"), str(EXAMPLE)],
                       capture_output=True, text=True, env={**__import__("os").environ, "TMPDIR": str(tmp_path)})
    assert p.returncode == 0, p.stderr
    assert "1124 frames at 120 fps" in p.stdout
    assert "<dancecut.Segmentation dancecut:" in p.stdout
